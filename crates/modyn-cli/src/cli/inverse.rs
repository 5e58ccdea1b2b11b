//! `modyn inverse MODEL --task FILE [--sample-dt-s DT] [--format csv|json|text] [--out DIR]`.
//! The tables and plots come from `report::inverse`.

use std::path::PathBuf;

use clap::ValueEnum;

use super::UserError;
use modyn::math::sampling::DEFAULT_SAMPLE_DT_S;
use modyn::model::ChainModel;
use modyn::model::Model;
use modyn::motion::inverse::inverse;
use modyn::report::inverse::{plot_paths, run_csv, run_json, summary_text, write_plots};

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

/// The flags of `modyn inverse`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML, kind = "chain").
    pub model: PathBuf,
    /// Task file (TOML): one motion law per module (docs/model-format.md, "Task files").
    #[arg(long)]
    pub task: PathBuf,
    /// Output sample spacing [s] (default 0.01 s).
    #[arg(long, allow_negative_numbers = true)]
    pub sample_dt_s: Option<f64>,
    /// Output format on standard output (with --out: a summary, and both CSV and JSON files).
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Write the CSV, the JSON and the plots into this directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(a: &Args) -> anyhow::Result<()> {
    super::check_sample_dt(a.sample_dt_s)?;
    let (model_path, task_path, sample_dt_s, format) = (a.model.as_path(), a.task.as_path(), a.sample_dt_s, a.format);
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
    let Some(dir) = a.out.as_deref() else {
        let text = match format {
            Format::Csv => run_csv(&run),
            Format::Json => modyn::report::table::json_text(&run_json(&chain, &task, &run)),
            Format::Text => summary_text(&chain, &task, &run),
        };
        return super::emit(&text);
    };
    let stem = &task.name; // a plain file name, checked when the task was read
    let staged = modyn::io::OutputDir::begin(dir)?;
    modyn::io::write_atomic(&staged.path().join(format!("{stem}.csv")), run_csv(&run).as_bytes())?;
    let json = modyn::report::table::json_text(&run_json(&chain, &task, &run));
    modyn::io::write_atomic(&staged.path().join(format!("{stem}.json")), json.as_bytes())?;
    write_plots(&plot_paths(staged.path(), stem), &task, &run)?;
    let mut report = summary_text(&chain, &task, &run);
    for p in staged.commit(&[model_path, task_path])? {
        report += &format!("wrote {}\n", p.display());
    }
    super::warn_if_png_lacks_text();
    super::emit(&report)
}
