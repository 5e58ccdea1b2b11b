//! `modyn traction MODEL [--incline-deg DEG] [--step-deg S] [--friction MU]
//! [--rolling-resistance CRR] [--acceleration-m-s2 A] [--driven all|base|trailer]
//! [--max-motor-torque-nm T] [--wheels-per-motor N] [--format text|json]`.
//!
//! The model must be a center-articulated vehicle with a `[wall_press]` table. The `[traction]`
//! table gives μ, C_rr, a, the driven wheels and τ_max; each flag overrides its value, and without
//! the table the flags `--friction`, `--rolling-resistance` and `--max-motor-torque-nm`, `--wheels-per-motor` must all
//! be given (a = 0 and all wheels driven unless the flags say otherwise). No fallback to assumed
//! values: a missing table is an error that says what to add.

use std::path::{Path, PathBuf};

use clap::ValueEnum;

use super::{TextOrJson, UserError};
use modyn::model::{DrivenWheels, Model};
use modyn::report::traction::{verb_json, verb_text};
use modyn::sizing::traction::{TractionError, TractionInputs, TractionOverrides};

/// Which wheels the motors drive (`--driven`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Driven {
    /// Every wheel of both modules.
    All,
    /// The base module's wheels only.
    Base,
    /// The trailer module's wheels only.
    Trailer,
}

impl From<Driven> for DrivenWheels {
    fn from(d: Driven) -> DrivenWheels {
        match d {
            Driven::All => DrivenWheels::All,
            Driven::Base => DrivenWheels::Base,
            Driven::Trailer => DrivenWheels::Trailer,
        }
    }
}

/// The flags of `modyn traction`.
#[derive(Debug, Clone, clap::Args)]
pub struct Flags {
    /// One inclination γ [deg], 0 (horizontal) to 90 (vertical); without it, a table over 0…90°.
    #[arg(long, allow_negative_numbers = true)]
    pub incline_deg: Option<f64>,
    /// Step of the table [deg].
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    pub step_deg: f64,
    /// Wheel-wall friction coefficient μ [1], >= 0 (overrides `[traction]`).
    #[arg(long, allow_negative_numbers = true)]
    pub friction: Option<f64>,
    /// Rolling-resistance coefficient C_rr [1], 0 <= C_rr < 1 (overrides `[traction]`).
    #[arg(long, allow_negative_numbers = true)]
    pub rolling_resistance: Option<f64>,
    /// Uphill acceleration a [m/s²], >= 0 (overrides `[traction]`; default 0).
    #[arg(long, allow_negative_numbers = true)]
    pub acceleration_m_s2: Option<f64>,
    /// Which wheels drive (overrides `[traction]`; default all).
    #[arg(long, value_enum)]
    pub driven: Option<Driven>,
    /// Torque of one wheel motor τ_max [N·m], >= 0, `inf` for friction only (overrides
    /// `[traction]`); each wheel it turns gets an equal share.
    #[arg(long, allow_negative_numbers = true)]
    pub max_motor_torque_nm: Option<f64>,
    /// How many wheels one motor turns, >= 1 (overrides `[traction]`).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub wheels_per_motor: Option<u32>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
    pub format: TextOrJson,
}

/// The flag that sets each checked quantity, so that a bad value names what the user typed.
const FLAG_OF_FIELD: [(&str, &str); 6] = [
    ("friction_coefficient", "--friction"),
    ("rolling_resistance_coefficient", "--rolling-resistance"),
    ("acceleration_m_s2", "--acceleration-m-s2"),
    ("max_wheel_torque_nm", "--max-motor-torque-nm"),
    ("incline_deg", "--incline-deg"),
    ("step_deg", "--step-deg"),
];

/// A refusal of the traction calculation as a user error: a flag's value (the file's were
/// checked on loading) or, otherwise, the model's.
fn refused(model_path: &Path, e: TractionError) -> UserError {
    if let TractionError::OutOfRange { field, value, expected } = e
        && let Some((_, flag)) = FLAG_OF_FIELD.iter().find(|(f, _)| *f == field)
    {
        return UserError(format!("{flag} {}: expected {expected}", modyn::math::units::shortest(value)));
    }
    UserError(format!("{}: {e}", model_path.display()))
}

/// The flags of `modyn traction`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML, kind = "center-articulated").
    pub model: PathBuf,
    /// Inclination, conditions and output format.
    #[command(flatten)]
    pub flags: Flags,
}

pub fn run(a: &Args) -> anyhow::Result<()> {
    let (model_path, flags) = (a.model.as_path(), &a.flags);
    let vehicle = match super::load_model(model_path)? {
        Model::Vehicle(v) => v,
        Model::Chain(c) => {
            return Err(UserError(format!(
                "{}: `modyn traction` is for the wheeled center-articulated vehicle (kind = \"center-articulated\"); \
                 `{}` is a serial chain (kind = \"chain\"), which has no wheels",
                model_path.display(),
                c.name
            ))
            .into());
        }
    };
    let overrides = TractionOverrides {
        friction_coefficient: flags.friction,
        rolling_resistance_coefficient: flags.rolling_resistance,
        acceleration_m_s2: flags.acceleration_m_s2,
        driven: flags.driven.map(DrivenWheels::from),
        max_motor_torque_nm: flags.max_motor_torque_nm,
        wheels_per_motor: flags.wheels_per_motor,
    };
    let inputs = TractionInputs::with_overrides(&vehicle, &overrides)
        .map_err(|e| UserError(format!("{}: {e}", model_path.display())))?;
    let refused = |e| refused(model_path, e);
    let table = inputs.table(flags.step_deg).map_err(refused)?;
    let row = flags.incline_deg.map(|d| inputs.row(d)).transpose().map_err(refused)?;
    super::emit(&match flags.format {
        TextOrJson::Json => modyn::report::table::json_text(&verb_json(&vehicle, &table, row.as_ref())),
        TextOrJson::Text => verb_text(&vehicle, &table, row.as_ref()),
    })
}
