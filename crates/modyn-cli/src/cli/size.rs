//! `modyn size MODEL [--task FILE] [--catalogue FILE] [--safety-factor S] [--max-inertia-ratio R]
//! [--format text|json]`.

use std::path::Path;

use super::{TextOrJson, UserError};
use modyn::model::ChainModel;
use modyn::model::{Model, Vehicle};
use modyn::motion::inverse::inverse;
use modyn::report::sizing::{chain_json, chain_text, choice_text, selection_json, size_chain};
use modyn::report::traction::{TractionInputs, wheel_motor_selection};
use modyn::sim::sampling::DEFAULT_SAMPLE_DT_S;
use modyn::sizing::catalogue::Catalogue;
use modyn::sizing::selection::Limits;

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
    let chain = match model {
        Model::Chain(c) => c,
        Model::Vehicle(v) => return vehicle(o, &v, &cat, &limits),
    };
    let run = match o.task {
        Some(path) => {
            let task = modyn::input::task::load(path, &chain)?;
            Some(inverse(&ChainModel::compile(&chain), &task, DEFAULT_SAMPLE_DT_S)?)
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

/// The wheel motor of the center-articulated vehicle: the torque per driven wheel that holds it in
/// a vertical pipe at the least press (the model's `[wall_press]` and `[traction]`), against the
/// catalogue.
fn vehicle(o: &Options, v: &Vehicle, cat: &Catalogue, limits: &Limits) -> anyhow::Result<()> {
    if o.task.is_some() {
        return Err(UserError(format!(
            "{}: --task is for serial chains (a motion task per module)",
            o.model.display()
        ))
        .into());
    }
    let inputs = TractionInputs::from_vehicle(v).ok_or_else(|| {
        UserError(format!(
            "{}: sizing the wheel motors needs the model's [wall_press] and [traction] tables (docs/model-format.md)",
            o.model.display()
        ))
    })?;
    let row = inputs.row(90.0).map_err(|e| UserError(e.to_string()))?;
    let torque = row.min_press_wheel_torque_nm.ok_or_else(|| {
        UserError(format!("{}: no press holds this robot in a vertical pipe (friction too low)", o.model.display()))
    })?;
    let sel = wheel_motor_selection(torque, cat, limits).map_err(|e| UserError(e.to_string()))?;
    let text = match o.format {
        TextOrJson::Text => {
            let mut t = format!(
                "wheel motor of `{}`: {torque:.4} N·m per driven wheel holds it in a vertical pipe at the least press \
                 ({:.2} N per leg); no speed requirement (none given)\n  torque safety factor {}\n",
                v.name,
                row.min_press_force_per_leg_n.unwrap_or(0.0),
                limits.safety_factor
            );
            t += &choice_text(&sel);
            t
        }
        TextOrJson::Json => {
            let json = serde_json::json!({
                "model": v.name,
                "wheel_torque_nm": torque,
                "press_force_per_leg_n": row.min_press_force_per_leg_n,
                "selected_motor": sel.best().ok().map(|c| c.motor.name.clone()),
                "selection": selection_json(&sel),
            });
            serde_json::to_string_pretty(&json)? + "\n"
        }
    };
    super::emit(&text)
}
