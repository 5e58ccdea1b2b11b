//! Seed 000's TRTTR arm at the paper's operating point: the generalized forces of the exact
//! model beside the left-hand sides of the paper's eq 23.
//!
//! The paper's eq 23 is [`crate::papers::seed000`]'s transcription — the thing being checked, never
//! a source of results (docs/errata.md, E000-1 … E000-3 explain every difference).

use std::path::Path;

use super::inverse::{plot_paths, write_plots};
use super::vehicle::ReportError;
use crate::dynamics::chain::{Workspace, rnea};
use crate::input::SourceFile;
use crate::input::builtin::TASKS;
use crate::model::{Chain, ChainModel, ChainState, JointKind};
use crate::motion::inverse::inverse;
use crate::papers::seed000::eq23;
use crate::sim::sampling::DEFAULT_SAMPLE_DT_S;

/// One row of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Coordinate name.
    pub coordinate: String,
    /// Generalized force of the exact model, RNEA [N | N·m].
    pub exact: f64,
    /// The paper's eq 23 (its left-hand side; for v1 plus Σ P_i, i.e. the F1 it implies) [N | N·m].
    pub paper: f64,
}

/// The exact model's generalized forces beside eq 23's, at `point`.
pub fn compare(chain: &Chain, point: &ChainState) -> Vec<Row> {
    assert_eq!(chain.dof(), 5, "the TRTTR comparison needs the five-module chain");
    assert_eq!(point.q.len(), 5, "a state of the five-module chain");
    let model = ChainModel::compile(chain);
    let mut ws = Workspace::new(&model);
    let tau = rnea(&model, &mut ws, &point.q, &point.qd, &point.qdd).clone();
    let paper = eq23(chain, point);
    chain
        .modules
        .iter()
        .enumerate()
        .map(|(i, m)| Row { coordinate: m.name.clone(), exact: tau[i], paper: paper[i] })
        .collect()
}

/// The report's inverse-dynamics part: the two shipped TRTTR tasks (all modules together, as
/// eq 23 assumes, and one after another), their force and power plots in `dir`, and a table of
/// what each drive must deliver.
fn tasks_section(dir: &Path, chain: &Chain) -> Result<String, ReportError> {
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
        let run = inverse(&ChainModel::compile(chain), &task, DEFAULT_SAMPLE_DT_S)
            .map_err(|e| ReportError::Task(e.to_string()))?;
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
    let rows: Vec<Vec<String>> = compare(chain, p)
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
    md += &tasks_section(dir, chain)?;
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::builtin;
    use crate::papers::seed000::PAPER_G;

    /// v1 translates the whole arm along the horizontal y0 from a base fixed in the world, so the
    /// force it needs is Newton's law for the arm as one system: Q1 = d²/dt² Σ m_i y_i (the
    /// first moment of mass along y0), with no weight in it. That first moment is the potential
    /// energy of the same chain under a unit "gravity" along −y0, V = Σ m_i y_i, differentiated
    /// twice along q(t) = q + q̇ t + ½ q̈ t² by central differences: h = 1e-3 s leaves a truncation
    /// of h² V⁗ / 12 ≈ 2e-6 N and rounding of ε V / h² ≈ 2e-8 N, so 1e-6 relative.
    #[test]
    fn exact_q1_has_no_gravity_for_the_horizontal_base_translation() {
        let c = builtin::trttr_demining();
        let point = c.operating_point.clone().expect("the shipped model has one");
        let rows = compare(&c, &point);
        // gravity acts along z, v1 along y: a static chain needs no force on v1
        let still = ChainState { q: point.q.clone(), ..ChainState::zero(5) };
        assert!(compare(&c, &still)[0].exact.abs() < 1e-12);
        // and eq 23 still charges it with the weights
        let weights: f64 = c.modules.iter().map(|m| m.body.mass_kg).sum::<f64>() * PAPER_G;
        assert!((compare(&c, &still)[0].paper - weights).abs() < 1e-9);
        // the exact Q1 is the rate of the arm's momentum along y0
        let mut along_y = c.clone();
        along_y.gravity_m_s2 = -nalgebra::Vector3::y();
        let model = ChainModel::compile(&along_y);
        let first_moment = |t: f64| {
            let q: Vec<f64> = (0..5).map(|i| point.q[i] + point.qd[i] * t + 0.5 * point.qdd[i] * t * t).collect();
            crate::dynamics::chain::potential_energy(&model, &q)
        };
        let h = 1e-3;
        let momentum_rate = (first_moment(h) - 2.0 * first_moment(0.0) + first_moment(-h)) / (h * h);
        assert!((rows[0].exact - momentum_rate).abs() < 1e-6 * momentum_rate.abs(), "{:?} vs {momentum_rate}", rows[0]);
    }
}
