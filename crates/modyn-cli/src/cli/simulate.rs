//! `modyn simulate MODEL --scenario FILE [--sample-dt-s DT] [--format csv|json] [--out DIR]`.

use std::path::{Path, PathBuf};

use super::CsvOrJson;
use modyn::model::Model;
use modyn::report::run::{run_csv, run_summary};
use modyn::report::vehicle::{Labelled, run_json, write_plots};
use modyn::sim::vehicle::simulate;

/// The flags of `modyn simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML).
    pub model: PathBuf,
    /// Scenario file (TOML): initial state, inputs, span, tolerances.
    #[arg(long)]
    pub scenario: PathBuf,
    /// Output sample spacing [s] (default: the scenario's, else 0.01 s).
    #[arg(long, allow_negative_numbers = true)]
    pub sample_dt_s: Option<f64>,
    /// Output format of the time series.
    #[arg(long, value_enum, default_value_t = CsvOrJson::Csv)]
    pub format: CsvOrJson,
    /// Write the series and the plots into this directory instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(a: &Args) -> anyhow::Result<()> {
    super::check_sample_dt(a.sample_dt_s)?;
    let (model_path, scenario_path, sample_dt_s, format, out) =
        (a.model.as_path(), a.scenario.as_path(), a.sample_dt_s, a.format, a.out.as_deref());
    let v = match super::load_model(model_path)? {
        Model::Vehicle(v) => v,
        Model::Chain(c) => return chain(&c, model_path, scenario_path, sample_dt_s, format, out),
    };
    let source = modyn::input::SourceFile::load(scenario_path)?;
    if modyn::input::climb_scenario::is_climb(&source.text) {
        return climb(&v, &source, model_path, sample_dt_s, format, out);
    }
    let scenario = modyn::input::scenario::load(scenario_path, &v)?;
    let run = simulate(&v, &scenario, sample_dt_s)?;
    let text = match format {
        CsvOrJson::Csv => run_csv(&run),
        CsvOrJson::Json => modyn::report::table::json_text(&run_json(&v, &scenario, &run)),
    };
    let summary = run_summary(&scenario.name, scenario.t_end_s, &run);
    deliver(out, &scenario.name, format, &text, &summary, &[model_path, scenario_path], |dir| {
        write_plots(dir, &scenario.name, &scenario.name, &[Labelled { label: &v.name, vehicle: &v, run: &run }])
    })
}

/// Sends a run's outputs where they go: without `--out`, the data to standard output and the
/// summary to standard error; with it, `{name}.{csv|json}` and the plots `plots` writes into the
/// directory, all or nothing ([`modyn::io::OutputDir`]), none of them over one of `inputs`.
fn deliver(
    out: Option<&Path>,
    name: &str,
    format: CsvOrJson,
    text: &str,
    summary: &str,
    inputs: &[&Path],
    plots: impl FnOnce(&Path) -> Result<Vec<std::path::PathBuf>, modyn::report::plot::PlotError>,
) -> anyhow::Result<()> {
    let Some(dir) = out else {
        super::emit(text)?;
        eprintln!("{summary}");
        return Ok(());
    };
    let ext = if format == CsvOrJson::Csv { "csv" } else { "json" };
    let staged = modyn::io::OutputDir::begin(dir)?;
    modyn::io::write_atomic(&staged.path().join(format!("{name}.{ext}")), text.as_bytes())?;
    plots(staged.path())?;
    let mut report = format!("{summary}\n");
    for p in staged.commit(inputs)? {
        report += &format!("wrote {}\n", p.display());
    }
    super::warn_if_png_lacks_text();
    super::emit(&report)
}

/// `simulate` for a serial chain: forward dynamics under the scenario's forces and damping.
fn chain(
    c: &modyn::model::Chain,
    model_path: &Path,
    scenario_path: &Path,
    sample_dt_s: Option<f64>,
    format: CsvOrJson,
    out: Option<&Path>,
) -> anyhow::Result<()> {
    use modyn::report::chain::{run_json, write_plots};
    let scenario = modyn::input::scenario::load_chain(scenario_path, c)?;
    let run = modyn::sim::chain::simulate(&modyn::model::ChainModel::compile(c), &scenario, sample_dt_s)?;
    let text = match format {
        CsvOrJson::Csv => run_csv(&run),
        CsvOrJson::Json => modyn::report::table::json_text(&run_json(c, &run)),
    };
    let summary = run_summary(&scenario.name, scenario.t_end_s, &run);
    deliver(out, &scenario.name, format, &text, &summary, &[model_path, scenario_path], |dir| {
        write_plots(dir, &scenario.name, c, &run)
    })
}

/// `simulate` with a climb scenario (a `[pipe]` table): seed 001's robot climbing a pipe with
/// slip (`modyn::sim::climb`). No plots: the series go to the CSV or JSON.
fn climb(
    v: &modyn::model::Vehicle,
    source: &modyn::input::SourceFile,
    model_path: &Path,
    sample_dt_s: Option<f64>,
    format: CsvOrJson,
    out: Option<&Path>,
) -> anyhow::Result<()> {
    use modyn::report::climb::{climb_csv, climb_json, climb_summary};
    let scenario = modyn::input::climb_scenario::parse(source, v)?;
    let run = modyn::sim::climb::simulate(v, &scenario, sample_dt_s)?;
    let text = match format {
        CsvOrJson::Csv => climb_csv(&run),
        CsvOrJson::Json => modyn::report::table::json_text(&climb_json(v, &scenario, &run)),
    };
    let summary = climb_summary(&scenario, &run);
    deliver(out, &scenario.name, format, &text, &summary, &[model_path, source.path.as_path()], |_| Ok(Vec::new()))
}
