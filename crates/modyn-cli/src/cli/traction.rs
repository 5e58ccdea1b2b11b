//! `modyn traction MODEL [--incline-deg DEG] [--step-deg S] [--friction MU]
//! [--rolling-resistance CRR] [--acceleration-m-s2 A] [--driven all|base|trailer]
//! [--max-wheel-torque-nm T] [--format text|json]`.
//!
//! The model must be a center-articulated vehicle with a `[wall_press]` table. The `[traction]`
//! table gives μ, C_rr, a, the driven wheels and τ_max; each flag overrides its value, and without
//! the table the flags `--friction`, `--rolling-resistance` and `--max-wheel-torque-nm` must all
//! be given (a = 0 and all wheels driven unless the flags say otherwise). No fallback to assumed
//! values: a missing table is an error that says what to add.

use std::path::Path;

use clap::ValueEnum;

use super::{TextOrJson, UserError};
use modyn::model::{DrivenWheels, Model, TractionSetup, Vehicle};
use modyn::papers::seed001::{PAPER_001_WHEEL_TORQUE_NM, paper_001_vertical_pipe};
use modyn::report::table::{fmt, text_table};
use modyn::report::traction::{HEADER, LEGEND, row_cells, steepest_sentence, vertical_pipe_sentences};
use modyn::sizing::traction::{TractionError, TractionInputs, TractionRobot};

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
    /// Motor torque per driven wheel τ_max [N·m], >= 0, `inf` for friction only (overrides
    /// `[traction]`).
    #[arg(long, allow_negative_numbers = true)]
    pub max_wheel_torque_nm: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
    pub format: TextOrJson,
}

/// The flag that sets each checked quantity, so that a bad value names what the user typed.
const FLAG_OF_FIELD: [(&str, &str); 6] = [
    ("friction_coefficient", "--friction"),
    ("rolling_resistance_coefficient", "--rolling-resistance"),
    ("acceleration_m_s2", "--acceleration-m-s2"),
    ("max_wheel_torque_nm", "--max-wheel-torque-nm"),
    ("incline_deg", "--incline-deg"),
    ("step_deg", "--step-deg"),
];

/// A refusal of the traction calculation as a user error: a flag's value (the file's were
/// checked on loading) or, otherwise, the model's.
fn refused(model_path: &Path, e: TractionError) -> UserError {
    let flag = match e {
        TractionError::OutOfRange { field, .. } => FLAG_OF_FIELD.iter().find(|(f, _)| *f == field).map(|(_, f)| *f),
        TractionError::WheelCount { .. } => None,
    };
    match flag {
        Some(flag) => UserError(format!("{flag}: {e}")),
        None => UserError(format!("{}: {e}", model_path.display())),
    }
}

/// The model's tables with the flags' overrides.
fn inputs(model_path: &Path, vehicle: &Vehicle, flags: &Flags) -> Result<TractionInputs, UserError> {
    let Some(wall_press) = vehicle.wall_press else {
        return Err(UserError(format!(
            "{}: no `[wall_press]` table; add one with spring_stiffness_n_per_m, spring_compression_m, \
             pivot_to_rod_joint_m, rod_joint_to_wheel_m, arm_angle_deg, rod_angle_deg and \
             slider_friction_coefficient (docs/model-format.md, \"Wall press and traction\")",
            model_path.display()
        )));
    };
    let setup = vehicle.traction;
    let friction = flags.friction.or(setup.map(|s| s.friction_coefficient));
    let rolling = flags.rolling_resistance.or(setup.map(|s| s.rolling_resistance_coefficient));
    let torque = flags.max_wheel_torque_nm.or(setup.map(|s| s.max_wheel_torque_nm));
    let (Some(friction), Some(rolling), Some(torque)) = (friction, rolling, torque) else {
        return Err(UserError(format!(
            "{}: no `[traction]` table; add one with friction_coefficient, rolling_resistance_coefficient and \
             max_wheel_torque_nm (optional: acceleration_m_s2, driven; docs/model-format.md, \"Wall press and \
             traction\"), or give --friction, --rolling-resistance and --max-wheel-torque-nm",
            model_path.display()
        )));
    };
    let setup = TractionSetup {
        friction_coefficient: friction,
        rolling_resistance_coefficient: rolling,
        acceleration_m_s2: flags.acceleration_m_s2.or(setup.map(|s| s.acceleration_m_s2)).unwrap_or(0.0),
        driven: flags.driven.map(DrivenWheels::from).or(setup.map(|s| s.driven)).unwrap_or(DrivenWheels::All),
        max_wheel_torque_nm: torque,
    };
    Ok(TractionInputs {
        robot: TractionRobot::from_vehicle(vehicle),
        conditions: setup.conditions(),
        wall_press,
        max_wheel_torque_nm: torque,
    })
}

pub fn run(model_path: &Path, flags: &Flags) -> anyhow::Result<()> {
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
    let inputs = inputs(model_path, &vehicle, flags)?;
    let refused = |e| refused(model_path, e);
    let table = inputs.table(flags.step_deg).map_err(refused)?;
    let row = flags.incline_deg.map(|d| inputs.row(d)).transpose().map_err(refused)?;
    let vertical = table.rows.last().expect("the table ends at 90°");
    match flags.format {
        TextOrJson::Json => {
            let mut doc = serde_json::to_value(&table)?;
            let obj = doc.as_object_mut().expect("a struct serializes to an object");
            if let Some(row) = row {
                obj.remove("rows");
                obj.remove("step_deg");
                obj.insert("row".into(), serde_json::to_value(row)?);
            }
            obj.insert("model".into(), vehicle.name.clone().into());
            obj.insert("steepest_incline_deg".into(), serde_json::to_value(table.incline_limit.steepest_deg())?);
            obj.insert("limited_by".into(), serde_json::to_value(table.incline_limit.limited_by())?);
            obj.insert(
                "vertical_pipe".into(),
                serde_json::json!({
                    "min_press_force_per_leg_n": vertical.min_press_force_per_leg_n,
                    "min_press_wheel_torque_nm": vertical.min_press_wheel_torque_nm,
                    "paper_wheel_torque_nm": PAPER_001_WHEEL_TORQUE_NM,
                    "paper_robot_modyn_wheel_torque_nm": paper_001_vertical_pipe().all_driven.wheel_torque_nm,
                }),
            );
            super::emit(&(serde_json::to_string_pretty(&doc)? + "\n"))
        }
        TextOrJson::Text => {
            let (r, c, p) = (&table.robot, &table.conditions, &table.wall_press);
            let mut text = format!(
                "model `{}`: wheel traction in a pipe inclined at γ (seed 001, section 3.3)\n\
                 m = {} kg (m_b = {} kg, m_t = {} kg), r = {} m, {} wheels per module on two legs\n\
                 μ = {}, C_rr = {}, a = {} m/s², driven: {}, τ_max = {} N·m per driven wheel\n\
                 wall press per leg: F_n = c k x = {} N, c = {} (k = {} N/m, x = {} m)\n\n",
                vehicle.name,
                r.mass_kg(),
                r.base_mass_kg,
                r.trailer_mass_kg,
                r.wheel_radius_m,
                r.wheels_per_module,
                c.friction_coefficient,
                c.rolling_resistance_coefficient,
                c.acceleration_m_s2,
                c.driven.name(),
                table.max_wheel_torque_nm,
                fmt(p.press_force_n()),
                fmt(table.mechanism_constant),
                p.spring_stiffness_n_per_m,
                p.spring_compression_m,
            );
            let rows: Vec<Vec<String>> = match &row {
                Some(row) => vec![row_cells(row)],
                None => table.rows.iter().map(row_cells).collect(),
            };
            text += &text_table(&HEADER, &rows);
            text += &format!("\n{LEGEND}\n\n{}\n\n{}\n", steepest_sentence(&table), vertical_pipe_sentences(vertical));
            super::emit(&text)
        }
    }
}
