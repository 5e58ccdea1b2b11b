//! `modyn eom MODEL [--at NAME=VALUE,...] [--format text|json]`,
//! `modyn eom MODEL --symbolic [--latex] [--numeric-params] [--max-terms N]` and
//! `modyn eom MODEL --emit LANG [--numeric-params]`.

use std::path::PathBuf;

use anyhow::Context;
use clap::ValueEnum;

use super::{TextOrJson, UserError};
use modyn::dynamics::chain::{Workspace, equations_at};
use modyn::dynamics::vehicle::{STATE_NAMES, eom, state_from};
use modyn::model::{Chain, ChainModel, Model, Vehicle};
use modyn::report::eom::{chain_json, chain_text, vehicle_json, vehicle_text};
use modyn::report::table::json_text;
use modyn::symbolic;

/// The flags of `modyn eom`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML).
    pub model: PathBuf,
    /// State as NAME=VALUE pairs, SI (m, rad, per s), comma-separated, missing ones 0: a chain's
    /// module names with _dot, _ddot (q1=0.5,q1_dot=1); the vehicle's phi_b, theta, phi_b_dot,
    /// theta_dot, and optionally x_b, y_b, psi_b.
    #[arg(long, default_value = "")]
    pub at: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
    pub format: TextOrJson,
    /// Print the equations of motion in closed form, one per coordinate (a chain's: inertia
    /// terms, velocity products, gravity, = generalized force; the vehicle's reduced M̄, C̄).
    #[arg(long, conflicts_with_all = ["at", "format"])]
    pub symbolic: bool,
    /// With --symbolic: LaTeX (an align* environment) instead of plain text.
    #[arg(long, requires = "symbolic")]
    pub latex: bool,
    /// With --symbolic or --emit: substitute the model's parameter values.
    #[arg(long)]
    pub numeric_params: bool,
    /// With --symbolic: the most terms a chain's closed forms may have (an estimate made
    /// before expanding them; about 150 bytes of text each).
    #[arg(long, requires = "symbolic", default_value_t = symbolic::DEFAULT_MAX_TERMS)]
    pub max_terms: usize,
    /// Write functions `mass_matrix(q)`, `coriolis_matrix(q, qd)`, `gravity(q)` evaluating
    /// the closed forms, in this language, to standard output.
    #[arg(long, value_enum, conflicts_with_all = ["symbolic", "at", "format"])]
    pub emit: Option<EmitLanguage>,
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

pub fn run(a: &Args) -> anyhow::Result<()> {
    if a.numeric_params && !a.symbolic && a.emit.is_none() {
        return Err(UserError("--numeric-params goes with --symbolic or --emit".into()).into());
    }
    let model = super::load_model(&a.model)?;
    let text = match (a.emit, a.symbolic, &model) {
        (Some(lang), _, _) => emit(&model, lang, a.numeric_params)?,
        (None, true, _) => closed_forms(&model, a)?,
        (None, false, Model::Chain(c)) => chain(c, a)?,
        (None, false, Model::Vehicle(v)) => vehicle(v, a)?,
    };
    super::emit(&text)
}

/// `--symbolic`: the equations of motion in closed form, as text or LaTeX.
fn closed_forms(model: &Model, a: &Args) -> anyhow::Result<String> {
    let notation = if a.latex { symbolic::Notation::Latex } else { symbolic::Notation::Text };
    Ok(match model {
        Model::Chain(chain) => {
            let eq = symbolic::derive_chain_within(chain, a.max_terms)
                .with_context(|| format!("deriving the equations of `{}`", chain.name))?;
            symbolic::format_equations(&eq, notation, a.numeric_params)
        }
        Model::Vehicle(v) => {
            let eq = symbolic::derive_vehicle(v).with_context(|| format!("deriving the equations of `{}`", v.name))?;
            symbolic::format_vehicle(&eq, notation, a.numeric_params)
        }
    })
}

/// `--emit LANG`: code evaluating M, C and g (a chain's recursions traced, the vehicle's
/// closed forms).
fn emit(model: &Model, lang: EmitLanguage, numeric_params: bool) -> anyhow::Result<String> {
    let lang = match lang {
        EmitLanguage::Rust => symbolic::Language::Rust,
        EmitLanguage::C => symbolic::Language::C,
        EmitLanguage::Python => symbolic::Language::Python,
        EmitLanguage::Matlab => symbolic::Language::Matlab,
    };
    let code = match model {
        Model::Chain(chain) => symbolic::chain_code(chain, numeric_params)
            .with_context(|| format!("tracing the equations of `{}`", chain.name))?,
        Model::Vehicle(v) => symbolic::derive_vehicle(v)
            .with_context(|| format!("deriving the equations of `{}`", v.name))?
            .code(numeric_params),
    };
    Ok(symbolic::emit(&code, lang).map_err(|e| UserError(e.to_string()))?)
}

/// The `--at` pairs, names from `allowed`.
fn at(a: &Args, allowed: &[&str]) -> Result<Vec<(String, f64)>, UserError> {
    modyn::input::assignments::parse(&a.at, allowed).map_err(|e| UserError(format!("--at: {e}")))
}

/// Refuses a result that overflowed (values in `--at` so large, 1e200 rad/s, that a product
/// of them leaves double precision).
fn overflowed(a: &Args, term: &str) -> anyhow::Error {
    UserError(format!("--at {:?}: {term} is not a finite number at this state; the values are too large", a.at)).into()
}

/// A serial chain's M, C, g, b = C q̇ + g and τ = M q̈ + b at the state.
fn chain(c: &Chain, a: &Args) -> anyhow::Result<String> {
    let names = c.state_names();
    let state = c.state_from(&at(a, &names.iter().map(String::as_str).collect::<Vec<_>>())?);
    let model = ChainModel::compile(c);
    let eq = equations_at(&model, &mut Workspace::new(&model), &state);
    if let Some(term) = eq.first_non_finite() {
        return Err(overflowed(a, term));
    }
    Ok(match a.format {
        TextOrJson::Json => json_text(&chain_json(c, &eq)),
        TextOrJson::Text => chain_text(c, &eq),
    })
}

/// The vehicle's full and reduced equations at the state.
fn vehicle(v: &Vehicle, a: &Args) -> anyhow::Result<String> {
    let (q, eta_dot) = state_from(&at(a, &STATE_NAMES)?);
    let e = eom(v, &q, &eta_dot).with_context(|| format!("at the state --at {:?}", a.at))?;
    if let Some(term) = e.first_non_finite() {
        return Err(overflowed(a, term));
    }
    Ok(match a.format {
        TextOrJson::Json => json_text(&vehicle_json(v, &e)),
        TextOrJson::Text => vehicle_text(v, &e),
    })
}
