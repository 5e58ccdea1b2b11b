//! Command-line interface: argument parsing and one small function per verb. No physics here;
//! each verb loads its inputs, makes one library call and writes what it got.
//!
//! Exit codes: 0 done (and, for `size`, everything fits); 1 bad input (a file, a flag, or
//! physics the input leads to, such as a singular pose); 2 an internal error (a bug); 3 the
//! result is complete but the design does not hold (`size`: no motor fits or a check fails).

mod arrange;
mod check;
mod design_press;
mod eom;
mod errors;
mod inverse;
mod progress;
mod report;
mod simulate;
mod size;
mod traction;

use clap::{Parser, Subcommand, ValueEnum};

pub use errors::{DoesNotFit, UserError, exit_code};

/// modyn: equations of motion, simulation and drive sizing for modular mobile robots.
#[derive(Debug, Parser)]
#[command(name = "modyn", version, about, long_about = None)]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The verbs.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a model file (and optionally a scenario for it), or a motor catalogue.
    Check(check::Args),
    /// Print the equations of motion (mass and Coriolis matrices) at a state.
    Eom(eom::Args),
    /// Simulate a scenario: a time series to standard output, or files in --out.
    Simulate(simulate::Args),
    /// Inverse dynamics of a serial chain along a motion task: each drive's force or torque,
    /// power and work.
    Inverse(inverse::Args),
    /// Size the drives: for a serial chain, Table 1's figures at the model's [operating_point]
    /// for a ball-screw module and every drive's duty cycle along a task; for the vehicle, the
    /// wheel motor that holds it in a vertical pipe. Each with a motor choice from the catalogue.
    /// Exits 3 when no motor fits or a check fails.
    Size(size::Args),
    /// Wheel traction and wall press of the center-articulated vehicle in a pipe inclined at γ
    /// (seed 001, section 3.3): the least press force per leg, the torque per driven wheel, and
    /// the steepest climbable inclination. Needs the model's `[wall_press]` table and its
    /// `[traction]` table (or the flags --friction, --rolling-resistance, --max-motor-torque-nm,
    /// --wheels-per-motor).
    Traction(traction::Args),
    /// Design the wall press for a range of pipes (seed 001): spring stiffness, preload and
    /// lead-screw travel so that the robot holds in the largest pipe and no wheel is overloaded;
    /// the margins across the range and the press motor's check. Exits 3 when none can.
    DesignPress(design_press::Args),
    /// Rank every order of a chain's modules (its `[arrangement]` rules allowing) by the energy
    /// its drives spend along a task.
    Arrange(arrange::Args),
    /// Run everything on the built-in models and write a report.
    Report(report::Args),
}

impl Command {
    /// True if the user asked for JSON: errors are then JSON too.
    pub fn wants_json(&self) -> bool {
        match self {
            Command::Check(a) => a.format == TextOrJson::Json,
            Command::Eom(a) => a.format == TextOrJson::Json,
            Command::Simulate(a) => a.format == CsvOrJson::Json,
            Command::Inverse(a) => a.format == inverse::Format::Json,
            Command::Size(a) => a.format == TextOrJson::Json,
            Command::Traction(a) => a.flags.format == TextOrJson::Json,
            Command::DesignPress(a) => a.format == TextOrJson::Json,
            Command::Arrange(a) => a.format == TextOrJson::Json,
            Command::Report(_) => false,
        }
    }
}

/// True if the raw arguments ask for `--format json` (for a usage error, before they parse).
pub fn asks_for_json(args: impl Iterator<Item = String>) -> bool {
    let args: Vec<String> = args.collect();
    args.windows(2).any(|w| w[0] == "--format" && w[1] == "json") || args.iter().any(|a| a == "--format=json")
}

/// Text or JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TextOrJson {
    /// A readable table.
    Text,
    /// Machine-readable JSON.
    Json,
}

/// CSV or JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CsvOrJson {
    /// Comma-separated values, one row per sample.
    Csv,
    /// JSON with the series and the solver's statistics.
    Json,
}

/// Runs one command.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Check(a) => check::run(&a),
        Command::Eom(a) => eom::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Inverse(a) => inverse::run(&a),
        Command::Size(a) => size::run(&a),
        Command::Traction(a) => traction::run(&a),
        Command::DesignPress(a) => design_press::run(&a),
        Command::Arrange(a) => arrange::run(&a),
        Command::Report(a) => report::run(&a),
    }
}

/// Writes `text` to standard output. A closed pipe (`modyn ... | head`) is not an error: the
/// reader has what it wanted.
fn emit(text: &str) -> anyhow::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

/// Prints to standard error that the PNG plots just written have no text, if no system font
/// was found (the SVGs are complete either way).
fn warn_if_png_lacks_text() {
    if let Some(w) = modyn::report::plot::png_font_warning() {
        eprintln!("warning: {w}");
    }
}

/// Loads a model and prints its warnings to standard error.
fn load_model(path: &std::path::Path) -> anyhow::Result<modyn::model::Model> {
    let (model, warnings) = modyn::input::model::load(path)?;
    for w in warnings {
        eprintln!("warning: {}: {}", path.display(), w.0);
    }
    Ok(model)
}

/// Refuses a sample spacing that is not a positive number of seconds.
fn check_sample_dt(sample_dt_s: Option<f64>) -> Result<(), UserError> {
    match sample_dt_s.filter(|dt| !(dt.is_finite() && *dt > 0.0)) {
        Some(dt) => Err(UserError(format!("--sample-dt-s {dt}: expected a positive number of seconds"))),
        None => Ok(()),
    }
}
