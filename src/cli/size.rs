//! `modyn size MODEL [--task FILE] [--catalogue FILE] [--safety-factor S] [--max-inertia-ratio R]
//! [--format text|json]`.

use std::path::Path;

use super::{TextOrJson, UserError};
use crate::model::Model;
use crate::report::sizing::{chain_json, chain_text, size_chain};
use crate::sim::inverse::{DEFAULT_SAMPLE_DT_S, inverse};
use crate::sizing::catalogue;
use crate::sizing::selection::Limits;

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
    let chain = match super::load_model(o.model)? {
        Model::Chain(c) => c,
        Model::Vehicle(_) => {
            return Err(UserError(format!(
                "{}: `modyn size` sizes the drives of a serial chain; for the wheeled vehicle's wheel torque, \
                 wall press and slip limits use `modyn traction {}`",
                o.model.display(),
                o.model.display()
            ))
            .into());
        }
    };
    let cat = match o.catalogue {
        Some(path) => catalogue::load(path)?,
        None => catalogue::builtin(),
    };
    for w in cat.consistency_warnings() {
        eprintln!("warning: catalogue: {w}");
    }
    let defaults = Limits::default();
    let limits = Limits {
        safety_factor: o.safety_factor.unwrap_or(defaults.safety_factor),
        max_inertia_ratio: o.max_inertia_ratio.unwrap_or(defaults.max_inertia_ratio),
    };
    let run = match o.task {
        Some(path) => {
            let task = crate::sim::task::load(path, &chain)?;
            Some(inverse(&chain, &task, DEFAULT_SAMPLE_DT_S)?)
        }
        None => None,
    };
    let sizing = size_chain(&chain, run.as_ref(), &cat, &limits).map_err(|e| UserError(e.to_string()))?;
    let text = match o.format {
        TextOrJson::Text => chain_text(&chain, &sizing),
        TextOrJson::Json => serde_json::to_string_pretty(&chain_json(&chain, &sizing))? + "\n",
    };
    super::emit(&text)
}
