//! `modyn design-press MODEL --pipe-diameter-mm MIN:MAX [--incline-deg MIN:MAX] [--friction MU]
//! [--margin M] [--format text|json]`: the wall press's spring, preload and lead-screw travel for
//! a range of pipes ([`modyn::design::press`]). Needs the model's `[wall_press]`, `[traction]`
//! and `[press_design]`; exits 3 when no press can do it (or the press motor is too weak).

use std::path::PathBuf;

use super::{TextOrJson, UserError};
use modyn::design::press::{PressDesignError, PressRequest, design_press};
use modyn::model::Model;

/// A range `MIN:MAX`.
fn range(text: &str) -> Result<[f64; 2], String> {
    let (a, b) = text.split_once(':').ok_or_else(|| format!("`{text}`: expected MIN:MAX, e.g. 390:410"))?;
    let number = |s: &str| s.trim().parse::<f64>().map_err(|_| format!("`{s}` in `{text}`: expected a number"));
    Ok([number(a)?, number(b)?])
}

/// The flags of `modyn design-press`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML, kind = "center-articulated").
    pub model: PathBuf,
    /// The pipes the press must serve: smallest and largest inner diameter [mm].
    #[arg(long, value_parser = range)]
    pub pipe_diameter_mm: [f64; 2],
    /// The inclinations: least and steepest [deg], 0 … 90.
    #[arg(long, value_parser = range, default_value = "0:90")]
    pub incline_deg: [f64; 2],
    /// The lowest wheel-wall friction coefficient (default: the model's [traction]).
    #[arg(long)]
    pub friction: Option<f64>,
    /// Margin m: friction to spare by 1 + m, wheels below 1/(1 + m) of their limit.
    #[arg(long, default_value_t = 0.3)]
    pub margin: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
    pub format: TextOrJson,
}

pub fn run(a: &Args) -> anyhow::Result<()> {
    let vehicle = match super::load_model(&a.model)? {
        Model::Vehicle(v) => v,
        Model::Chain(c) => {
            return Err(UserError(format!(
                "{}: `modyn design-press` is for the center-articulated pipe robot; `{}` is a serial chain",
                a.model.display(),
                c.name
            ))
            .into());
        }
    };
    let friction = a.friction.or(vehicle.traction.map(|t| t.friction_coefficient));
    let Some(friction_coefficient) = friction else {
        return Err(UserError(format!("{}: {}", a.model.display(), PressDesignError::MissingTables)).into());
    };
    let request = PressRequest {
        pipe_diameter_m: a.pipe_diameter_mm.map(|d| d * 1e-3),
        incline_deg: a.incline_deg,
        friction_coefficient,
        margin: a.margin,
    };
    let design = match design_press(&vehicle, &request) {
        Ok(d) => d,
        Err(e @ (PressDesignError::MissingTables | PressDesignError::Request(_) | PressDesignError::Traction(_))) => {
            return Err(UserError(format!("{}: {e}", a.model.display())).into());
        }
        Err(e) => return Err(super::DoesNotFit(format!("{}: {e}", a.model.display())).into()),
    };
    super::emit(&match a.format {
        TextOrJson::Json => modyn::report::table::json_text(&serde_json::to_value(&design)?),
        TextOrJson::Text => modyn::report::press::press_text(&design),
    })?;
    match design.press_motor.filter(|m| !m.passes) {
        Some(m) => Err(super::DoesNotFit(format!(
            "the press motor's {} N·m is short of the lead screw's {:.3} N·m",
            m.available_nm, m.required_nm
        ))
        .into()),
        None => Ok(()),
    }
}
