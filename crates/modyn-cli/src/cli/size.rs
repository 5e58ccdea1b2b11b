//! `modyn size MODEL [--task FILE] [--catalogue FILE] [--safety-factor S] [--max-inertia-ratio R]
//! [--format text|json]`.

use std::path::Path;

use super::{TextOrJson, UserError};
use modyn::model::{ChainModel, Model};
use modyn::motion::inverse::inverse;
use modyn::report::sizing::{chain_json, chain_text, wheel_motor_json, wheel_motor_text};
use modyn::sim::sampling::DEFAULT_SAMPLE_DT_S;
use modyn::sizing::chain::size_chain;
use modyn::sizing::selection::Limits;
use modyn::sizing::wheel_motor::size_wheel_motor;

/// What `modyn size` was asked.
pub struct Options<'a> {
    pub model: &'a Path,
    pub task: Option<&'a Path>,
    pub catalogue: Option<&'a Path>,
    pub safety_factor: Option<f64>,
    pub max_inertia_ratio: Option<f64>,
    pub format: TextOrJson,
}

pub fn run(o: &Options) -> anyhow::Result<()> {
    let model = super::load_model(o.model)?;
    let cat = match o.catalogue {
        Some(path) => modyn::input::catalogue::load(path)?,
        None => modyn::input::builtin::catalogue(),
    };
    for w in cat.consistency_warnings() {
        eprintln!("warning: catalogue: {w}");
    }
    let defaults = Limits::default();
    let limits = Limits {
        safety_factor: o.safety_factor.unwrap_or(defaults.safety_factor),
        max_inertia_ratio: o.max_inertia_ratio.unwrap_or(defaults.max_inertia_ratio),
    };
    let at = |e: &dyn std::fmt::Display| UserError(format!("{}: {e}", o.model.display()));
    let text = match model {
        Model::Chain(chain) => {
            let run = match o.task {
                Some(path) => {
                    let task = modyn::input::task::load(path, &chain)?;
                    Some(inverse(&ChainModel::compile(&chain), &task, DEFAULT_SAMPLE_DT_S)?)
                }
                None => None,
            };
            let sizing = size_chain(&chain, run.as_ref(), &cat, &limits).map_err(|e| UserError(e.to_string()))?;
            match o.format {
                TextOrJson::Text => chain_text(&chain, &sizing),
                TextOrJson::Json => serde_json::to_string_pretty(&chain_json(&chain, &sizing))? + "\n",
            }
        }
        Model::Vehicle(v) => {
            if o.task.is_some() {
                return Err(at(&"--task is for serial chains (a motion task per module)").into());
            }
            let sizing = size_wheel_motor(&v, &cat, &limits).map_err(|e| at(&e))?;
            match o.format {
                TextOrJson::Text => wheel_motor_text(&sizing),
                TextOrJson::Json => serde_json::to_string_pretty(&wheel_motor_json(&sizing))? + "\n",
            }
        }
    };
    super::emit(&text)
}
