//! Seed 000's TRTTR arm at the paper's operating point: the report's table of the exact model's
//! generalized forces beside the left-hand sides of the paper's eq 23
//! ([`crate::papers::seed000::beside_exact`]), and the drives along the shipped tasks.
//!
//! The paper's eq 23 is [`crate::papers::seed000`]'s transcription — the thing being checked, never
//! a source of results (docs/errata.md, E000-1 … E000-3 explain every difference).

use std::path::Path;

use super::inverse::{plot_paths, write_plots};
use super::vehicle::ReportError;
use crate::input::SourceFile;
use crate::input::builtin::TASKS;
use crate::math::sampling::DEFAULT_SAMPLE_DT_S;
use crate::model::{Chain, ChainModel, JointKind};
use crate::motion::inverse::inverse;
use crate::papers::seed000::beside_exact;

/// The report's inverse-dynamics part: the two shipped TRTTR tasks (all modules together, as
/// eq 23 assumes, and one after another), their force and power plots in `dir`, and a table of
/// what each drive must deliver.
fn tasks_section(dir: &Path, model: &ChainModel) -> Result<String, ReportError> {
    let chain = model.chain();
    let mut md = String::from(
        "### Drives along a task\n\nInverse dynamics along `tasks/trttr-demining.toml` (all five modules move \
         together, as eq 23 assumes) and `tasks/trttr-demining-sequential.toml` (the same moves one after \
         another). Work is integrated exactly between the motion laws' corners; the last column is the \
         energy balance Σ net work − ΔT − ΔV.\n\n",
    );
    let mut rows = Vec::new();
    let mut figures = String::new();
    for (path, _, text) in TASKS.iter().filter(|(_, model, _)| *model == "trttr-demining.toml") {
        let task = crate::input::task::parse(&SourceFile::from_text(*path, *text), chain)?;
        let run = inverse(model, &task, DEFAULT_SAMPLE_DT_S).map_err(|e| ReportError::Task(e.to_string()))?;
        let plots = plot_paths(dir, &task.name);
        write_plots(&plots, &task, &run)?;
        for m in &run.modules {
            let unit = if m.kind == JointKind::Translation { "N" } else { "N·m" };
            rows.push(vec![
                format!("`{}`", task.name),
                format!("`{}`", m.name),
                format!("{:.2} {unit}", m.summary.peak_abs_force),
                format!("{:.2} {unit}", m.summary.rms_force),
                format!("{:.3}", m.summary.peak_abs_speed),
                format!("{:.2}", m.summary.positive_work_j),
                format!("{:.2}", m.summary.net_work_j + 0.0).replace("-0.00", "0.00"),
                if m.name == run.modules[0].name { format!("{:.1e} J", run.energy.residual_j) } else { String::new() },
            ]);
        }
        for p in &plots {
            let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            figures += &format!("![{name}]({name})\n\n");
        }
    }
    md += &super::table::markdown(
        &[
            "task",
            "drive",
            "peak |force|",
            "RMS force",
            "peak |speed| [m/s, rad/s]",
            "positive work [J]",
            "net work [J]",
            "energy balance",
        ],
        &rows,
    );
    md.push('\n');
    md += &figures;
    Ok(md)
}

/// The report's section for seed 000's arm at its file's `[operating_point]` (section 4's),
/// writing its plots into `dir`.
pub fn section(dir: &Path, chain: &Chain) -> Result<String, ReportError> {
    let p = chain.operating_point.as_ref().ok_or_else(|| {
        ReportError::Task(format!("model `{}` has no [operating_point] to compare eq 23 at", chain.name))
    })?;
    let rows: Vec<Vec<String>> = beside_exact(&ChainModel::compile(chain), p)
        .iter()
        .map(|r| {
            vec![
                format!("`{}`", r.coordinate),
                format!("{:.4}", r.exact),
                format!("{:.4}", r.paper),
                format!("{:+.4}", r.paper - r.exact),
            ]
        })
        .collect();
    let mut md = String::from("## Seed 000: TRTTR arm at the paper's operating point (eq 23)\n\n");
    md += &format!(
        "Model `{}` (`models/trttr-demining.toml`: the paper's masses and l3, the rest assumed). Operating point \
         (section 4): q1 = π/4, v2 = 0.25 m, q̇1 = 0.75 rad/s, v̈1 = 1 m/s², v̇2 = 0.4 m/s; assumed: v̇1 = 0.5 m/s, \
         all else 0. *Exact* is inverse dynamics (RNEA, checked against Lagrange's equations by automatic \
         differentiation and against Pinocchio); *paper* is eq 23 as printed, with F1 = LHS + Σ m_i g as eq 22 \
         says. docs/errata.md (E000-1 … E000-3) explains each difference.\n\n",
        chain.name
    );
    md += &super::table::markdown(&["coordinate", "exact Q [N, N·m]", "paper eq 23 [N, N·m]", "paper − exact"], &rows);
    md.push('\n');
    md += &tasks_section(dir, &ChainModel::compile(chain))?;
    Ok(md)
}
