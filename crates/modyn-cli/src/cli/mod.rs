//! Command-line interface: argument parsing and one small function per verb. No physics here;
//! each verb loads its inputs, makes one library call and writes what it got.

mod check;
mod eom;
mod inverse;
mod report;
mod simulate;
mod size;
mod traction;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

/// modyn: equations of motion, simulation and drive sizing for modular mobile robots.
#[derive(Debug, Parser)]
#[command(version, about, long_about = None)]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The verbs.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a model file (and optionally a scenario for it).
    Check {
        /// Model file (TOML).
        model: PathBuf,
        /// Also validate this scenario file against the model.
        #[arg(long)]
        scenario: Option<PathBuf>,
    },
    /// Print the equations of motion (mass and Coriolis matrices) at a state.
    Eom {
        /// Model file (TOML).
        model: PathBuf,
        /// State as NAME=VALUE pairs in SI units (rad, rad/s, m), comma-separated; for the
        /// vehicle: phi_b, theta, phi_b_dot, theta_dot, and optionally x_b, y_b, psi_b.
        /// Missing ones are 0.
        #[arg(long, default_value = "")]
        at: String,
        /// Output format.
        #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
        format: TextOrJson,
        /// Print the equations of motion in closed form, one per coordinate (a chain's: inertia
        /// terms, velocity products, gravity, = generalized force; the vehicle's reduced M̄, C̄).
        #[arg(long)]
        symbolic: bool,
        /// With --symbolic: LaTeX (an align* environment) instead of plain text.
        #[arg(long, requires = "symbolic")]
        latex: bool,
        /// With --symbolic or --emit: substitute the model's parameter values.
        #[arg(long)]
        numeric_params: bool,
        /// Write functions `mass_matrix(q)`, `coriolis_matrix(q, qd)`, `gravity(q)` evaluating
        /// the closed forms, in this language, to standard output.
        #[arg(long, value_enum, conflicts_with_all = ["symbolic", "at"])]
        emit: Option<EmitLanguage>,
    },
    /// Simulate a scenario: a time series to standard output, or files in --out.
    Simulate {
        /// Model file (TOML).
        model: PathBuf,
        /// Scenario file (TOML): initial state, inputs, span, tolerances.
        #[arg(long)]
        scenario: PathBuf,
        /// Output sample spacing [s] (default: the scenario's, else 0.01 s).
        #[arg(long)]
        sample_dt_s: Option<f64>,
        /// Output format of the time series.
        #[arg(long, value_enum, default_value_t = CsvOrJson::Csv)]
        format: CsvOrJson,
        /// Write the series and the plots into this directory instead of standard output.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Inverse dynamics of a serial chain along a motion task: each drive's force or torque,
    /// power and work.
    Inverse {
        /// Model file (TOML, kind = "chain").
        model: PathBuf,
        /// Task file (TOML): one motion law per module (docs/model-format.md, "Task files").
        #[arg(long)]
        task: PathBuf,
        /// Output sample spacing [s] (default 0.01 s).
        #[arg(long)]
        sample_dt_s: Option<f64>,
        /// Output format on standard output (with --out: a summary, and both CSV and JSON files).
        #[arg(long, value_enum, default_value_t = inverse::Format::Csv)]
        format: inverse::Format,
        /// Write the CSV, the JSON and the plots into this directory.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Size the drives: for a serial chain, Table 1's figures at the model's [operating_point]
    /// for a ball-screw module and every drive's duty cycle along a task; for the vehicle, the
    /// wheel motor that holds it in a vertical pipe. Each with a motor choice from the catalogue.
    Size {
        /// Model file (TOML: a chain with [modules.drive] tables, or the vehicle with wall-press
        /// and traction tables).
        model: PathBuf,
        /// Task file (TOML): size every drive along it.
        #[arg(long)]
        task: Option<PathBuf>,
        /// Motor catalogue (TOML, the format of catalogues/motors.toml); default: the built-in one.
        #[arg(long)]
        catalogue: Option<PathBuf>,
        /// Torque safety factor ≥ 1 (default 1.5).
        #[arg(long)]
        safety_factor: Option<f64>,
        /// Largest load-to-rotor inertia ratio (default 10).
        #[arg(long)]
        max_inertia_ratio: Option<f64>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
        format: TextOrJson,
    },
    /// Wheel traction and wall press of the center-articulated vehicle in a pipe inclined at γ
    /// (seed 001, section 3.3): the least press force per leg, the torque per driven wheel, and
    /// the steepest climbable inclination. Needs the model's `[wall_press]` table and its
    /// `[traction]` table (or the flags --friction, --rolling-resistance, --max-wheel-torque-nm).
    Traction {
        /// Model file (TOML, kind = "center-articulated").
        model: PathBuf,
        /// Inclination, conditions and output format.
        #[command(flatten)]
        flags: traction::Flags,
    },
    /// Run everything on the built-in models and write a report.
    Report {
        /// Output directory.
        #[arg(long, default_value = "modyn-report")]
        out: PathBuf,
    },
}

/// Text or JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TextOrJson {
    /// A readable table.
    Text,
    /// Machine-readable JSON.
    Json,
}

/// A language `eom --emit` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EmitLanguage {
    /// Rust items (a `Params` struct unless --numeric-params, three functions).
    Rust,
    /// C99 (`struct modyn_params` unless --numeric-params, three functions writing `out`).
    C,
    /// Python 3 (three functions returning nested lists).
    Python,
    /// MATLAB / Octave (a function file returning [M, C, G]).
    Matlab,
}

/// CSV or JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CsvOrJson {
    /// Comma-separated values, one row per sample.
    Csv,
    /// JSON with the series and the solver's statistics.
    Json,
}

/// A user error (bad input, exit code 1) as opposed to an internal one (exit code 2).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UserError(pub String);

/// Runs one command.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Check { model, scenario } => check::run(&model, scenario.as_deref()),
        Command::Eom { model, at, format, symbolic, latex, numeric_params, emit } => {
            if let Some(lang) = emit {
                eom::run_emit(&model, format, lang, numeric_params)
            } else if symbolic {
                eom::run_symbolic(&model, &at, format, latex, numeric_params)
            } else if numeric_params {
                Err(UserError("--numeric-params goes with --symbolic or --emit".into()).into())
            } else {
                eom::run(&model, &at, format)
            }
        }
        Command::Simulate { model, scenario, sample_dt_s, format, out } => {
            simulate::run(&model, &scenario, sample_dt_s, format, out.as_deref())
        }
        Command::Inverse { model, task, sample_dt_s, format, out } => {
            inverse::run(&model, &task, sample_dt_s, format, out.as_deref())
        }
        Command::Size { model, task, catalogue, safety_factor, max_inertia_ratio, format } => {
            size::run(&size::Options {
                model: &model,
                task: task.as_deref(),
                catalogue: catalogue.as_deref(),
                safety_factor,
                max_inertia_ratio,
                format,
            })
        }
        Command::Traction { model, flags } => traction::run(&model, &flags),
        Command::Report { out } => report::run(&out),
    }
}

/// 1 for errors in the user's input (files, arguments, physics the input leads to), 2 for
/// anything else.
pub fn exit_code_for(err: &anyhow::Error) -> ExitCode {
    let user = err.chain().any(|e| {
        e.is::<UserError>()
            || e.is::<modyn::input::LoadError>()
            || e.is::<modyn::sim::vehicle::SimError>()
            || e.is::<modyn::sim::chain::ChainSimError>()
            || e.is::<modyn::dynamics::vehicle::Singular>()
            || e.is::<modyn::io::OutputError>()
            || e.is::<modyn::motion::inverse::InverseError>()
            || e.is::<modyn::symbolic::SymbolicError>()
            // the report's other failures are the built-in models' (bugs); its output is the user's
            || e.downcast_ref::<modyn::report::vehicle::ReportError>()
                .is_some_and(|r| matches!(r, modyn::report::vehicle::ReportError::Output(_)))
    });
    if user { ExitCode::from(1) } else { ExitCode::from(2) }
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
