//! `modyn size MODEL [--task FILE] [--catalogue FILE] [--safety-factor S] [--max-inertia-ratio R]
//! [--format text|json]`.

use std::path::PathBuf;

use super::{TextOrJson, UserError};
use modyn::math::sampling::DEFAULT_SAMPLE_DT_S;
use modyn::model::{ChainModel, Model};
use modyn::motion::inverse::inverse;
use modyn::report::sizing::{chain_json, chain_text, vehicle_shortfalls, wheel_motor_json, wheel_motor_text};
use modyn::sizing::chain::size_chain;
use modyn::sizing::joint_pitch::size_joint_pitch;
use modyn::sizing::selection::Limits;
use modyn::sizing::wheel_motor::size_wheel_motor;

/// The flags of `modyn size`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML: a chain with [modules.drive] tables, or the vehicle with wall-press
    /// and traction tables).
    pub model: PathBuf,
    /// Task file (TOML): size every drive along it.
    #[arg(long)]
    pub task: Option<PathBuf>,
    /// Motor catalogue (TOML, the format of catalogues/motors.toml); default: the built-in one.
    #[arg(long)]
    pub catalogue: Option<PathBuf>,
    /// Torque safety factor ≥ 1 (default 1.5).
    #[arg(long, allow_negative_numbers = true)]
    pub safety_factor: Option<f64>,
    /// Largest load-to-rotor inertia ratio (default 10).
    #[arg(long, allow_negative_numbers = true)]
    pub max_inertia_ratio: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
    pub format: TextOrJson,
}

pub fn run(o: &Args) -> anyhow::Result<()> {
    let model = super::load_model(&o.model)?;
    let cat = match o.catalogue.as_deref() {
        Some(path) => modyn::input::catalogue::load(path)?,
        None => modyn::input::builtin::catalogue(),
    };
    let defaults = Limits::default();
    let limits = Limits {
        safety_factor: o.safety_factor.unwrap_or(defaults.safety_factor),
        max_inertia_ratio: o.max_inertia_ratio.unwrap_or(defaults.max_inertia_ratio),
    };
    if let Err(modyn::sizing::selection::SelectionError::Limit { name, value, expected }) = limits.validate() {
        let value = modyn::math::units::shortest(value);
        return Err(UserError(format!("--{} {value}: expected {expected}", name.replace('_', "-"))).into());
    }
    let at = |e: &dyn std::fmt::Display| UserError(format!("{}: {e}", o.model.display()));
    let (text, shortfalls, nothing) = match model {
        Model::Chain(chain) => {
            let compiled = ChainModel::compile(&chain); // one model for the task and the sizing
            let run = match o.task.as_deref() {
                Some(path) => {
                    let task = modyn::input::task::load(path, &chain)?;
                    Some(inverse(&compiled, &task, DEFAULT_SAMPLE_DT_S)?)
                }
                None => None,
            };
            let sizing = size_chain(&compiled, run.as_ref(), &cat, &limits).map_err(|e| UserError(e.to_string()))?;
            let text = match o.format {
                TextOrJson::Text => chain_text(&chain, &sizing),
                TextOrJson::Json => modyn::report::table::json_text(&chain_json(&chain, &sizing)),
            };
            let nothing = sizing.at_point.is_none() && sizing.along_task.is_empty();
            (text, sizing.shortfalls(), nothing)
        }
        Model::Vehicle(v) => {
            if o.task.is_some() {
                return Err(at(&"--task is for serial chains (a motion task per module)").into());
            }
            let sizing = size_wheel_motor(&v, &cat, &limits).map_err(|e| at(&e))?;
            let joint = size_joint_pitch(&v, &cat, &limits).map_err(|e| at(&e))?;
            let text = match o.format {
                TextOrJson::Text => wheel_motor_text(&sizing, joint.as_ref()),
                TextOrJson::Json => modyn::report::table::json_text(&wheel_motor_json(&sizing, joint.as_ref())),
            };
            (text, vehicle_shortfalls(&sizing, joint.as_ref()), false)
        }
    };
    if nothing {
        let what = if o.task.is_some() {
            "no module has a [modules.drive] table (docs/model-format.md, \"Drives\")"
        } else {
            "give --task, or a ball-screw drive and an [operating_point] in the model"
        };
        return Err(UserError(format!("{}: nothing to size: {what}", o.model.display())).into());
    }
    super::emit(&text)?;
    if shortfalls.is_empty() {
        return Ok(());
    }
    Err(super::DoesNotFit(shortfalls.join("; ")).into())
}
