//! `modyn inverse MODEL --task FILE [--sample-dt-s DT] [--format csv|json|text] [--out DIR]`.
//! The tables and plots come from `report::inverse`.

use std::path::Path;

use clap::ValueEnum;

use super::UserError;
use modyn::model::ChainModel;
use modyn::model::Model;
use modyn::motion::inverse::inverse;
use modyn::report::inverse::{plot_paths, run_csv, run_json, summary_text, write_plots};
use modyn::report::plot::png_path;
use modyn::sim::sampling::DEFAULT_SAMPLE_DT_S;

/// Output format of `modyn inverse`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Comma-separated values, one row per sample.
    Csv,
    /// JSON: the series, the per-module summary and the energy audit.
    Json,
    /// A summary table.
    Text,
}

pub fn run(
    model_path: &Path,
    task_path: &Path,
    sample_dt_s: Option<f64>,
    format: Format,
    out: Option<&Path>,
) -> anyhow::Result<()> {
    if let Some(dt) = sample_dt_s.filter(|dt| !(dt.is_finite() && *dt > 0.0)) {
        return Err(UserError(format!("--sample-dt-s {dt}: expected a positive number of seconds")).into());
    }
    let chain = match super::load_model(model_path)? {
        Model::Chain(c) => c,
        Model::Vehicle(v) => {
            return Err(UserError(format!(
                "{}: `modyn inverse` takes serial-chain models (kind = \"chain\"); `{}` is a center-articulated vehicle",
                model_path.display(),
                v.name
            ))
            .into());
        }
    };
    let task = modyn::input::task::load(task_path, &chain)?;
    let run = inverse(&ChainModel::compile(&chain), &task, sample_dt_s.unwrap_or(DEFAULT_SAMPLE_DT_S))?;
    let Some(dir) = out else {
        let text = match format {
            Format::Csv => run_csv(&run),
            Format::Json => serde_json::to_string_pretty(&run_json(&chain, &task, &run))? + "\n",
            Format::Text => summary_text(&chain, &task, &run),
        };
        return super::emit(&text);
    };
    let stem = &task.name; // a plain file name, checked when the task was read
    let csv_path = dir.join(format!("{stem}.csv"));
    let json_path = dir.join(format!("{stem}.json"));
    let plots = plot_paths(dir, stem);
    let pngs: Vec<_> = plots.iter().map(|p| png_path(p)).collect();
    let inputs = [model_path, task_path];
    for p in [&csv_path, &json_path].into_iter().chain(&plots).chain(&pngs) {
        modyn::io::ensure_not_input(p, &inputs)?;
    }
    modyn::io::write_atomic(&csv_path, run_csv(&run).as_bytes())?;
    let json = serde_json::to_string_pretty(&run_json(&chain, &task, &run))? + "\n";
    modyn::io::write_atomic(&json_path, json.as_bytes())?;
    let written = write_plots(&plots, &task, &run)?;
    super::warn_if_png_lacks_text();
    let mut report = summary_text(&chain, &task, &run);
    for p in [&csv_path, &json_path].into_iter().chain(&written) {
        report += &format!("wrote {}\n", p.display());
    }
    super::emit(&report)
}
