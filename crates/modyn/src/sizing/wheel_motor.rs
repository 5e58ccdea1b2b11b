//! The wheel motor of seed 001's center-articulated robot, per motor: one motor turns
//! `[traction] wheels_per_motor` wheels (section 5.1: a leg's two omniwheels on one shaft), so its
//! load is that many wheels' torque. The load is that of a vertical climb, the worst inclination
//! (the weight's whole component along the pipe), with the model's wall press (its rolling
//! resistance grows with the press) — or, where that press lets the wheels slip, at the least
//! press that holds, and the result says which. RMS torque: climbing at constant speed; peak:
//! accelerating at `[traction] acceleration_m_s2` (the same when it is 0). Checked against the
//! catalogue ([`super::traction`], [`super::selection`]); the paper gives no design speed, so
//! there is no speed requirement.

use super::catalogue::Catalogue;
use super::selection::{Limits, Requirements, Selection, SelectionError, select};
use super::traction::{TractionError, TractionInputs};
use crate::model::Vehicle;

/// The inclination the wheel motor is sized for: a vertical pipe [deg].
pub const SIZING_INCLINE_DEG: f64 = 90.0;

/// Which press the load was computed with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PressUsed {
    /// The model's `[wall_press]` (c k x), which holds the robot.
    Model,
    /// The least press that holds it: the model's lets the wheels slip.
    LeastThatHolds,
}

/// The wheel motor's requirement and the catalogue's answer.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WheelMotorSizing<'c> {
    /// The model's name.
    pub model: String,
    /// Wheels one motor turns.
    pub wheels_per_motor: u32,
    /// Torque per driven wheel climbing a vertical pipe at constant speed [N·m].
    pub wheel_torque_nm: f64,
    /// RMS load of one motor: `wheels_per_motor` × `wheel_torque_nm` [N·m].
    pub motor_rms_torque_nm: f64,
    /// Peak load of one motor, accelerating at `acceleration_m_s2` [N·m].
    pub motor_peak_torque_nm: f64,
    /// The acceleration of the peak [m/s²].
    pub acceleration_m_s2: f64,
    /// The press per leg of the load [N].
    pub press_force_per_leg_n: f64,
    /// Whose press that is.
    pub press: PressUsed,
    /// Every catalogue motor against the motor's load.
    pub selection: Selection<'c>,
}

/// Why the wheel motor could not be sized.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WheelMotorError {
    /// The model lacks the tables the traction calculation needs.
    #[error("sizing the wheel motors needs the model's [wall_press] and [traction] tables (docs/model-format.md)")]
    NoTractionTables,
    /// No press holds the robot in a vertical pipe.
    #[error("no press holds this robot in a vertical pipe (friction too low)")]
    NoPressHolds,
    /// The traction calculation refused its inputs.
    #[error(transparent)]
    Traction(#[from] TractionError),
    /// The selection refused its inputs.
    #[error(transparent)]
    Selection(#[from] SelectionError),
}

impl WheelMotorSizing<'_> {
    /// What does not fit, one line each (no catalogue motor holds the torque); empty when it
    /// fits (`modyn size` exits 0 then, else 3).
    pub fn shortfalls(&self) -> Vec<String> {
        self.selection.best().err().map(|e| format!("wheel motor: {e}")).into_iter().collect()
    }
}

/// Sizes `vehicle`'s wheel motor for a vertical climb, per motor.
///
/// ```
/// use modyn::sizing::{selection::Limits, wheel_motor::size_wheel_motor};
/// let robot = modyn::input::builtin::articulated_inspection();
/// let catalogue = modyn::input::builtin::catalogue();
/// let sizing = size_wheel_motor(&robot, &catalogue, &Limits::default()).unwrap();
/// assert_eq!(sizing.motor_rms_torque_nm, 2.0 * sizing.wheel_torque_nm);
/// ```
pub fn size_wheel_motor<'c>(
    vehicle: &Vehicle,
    catalogue: &'c Catalogue,
    limits: &Limits,
) -> Result<WheelMotorSizing<'c>, WheelMotorError> {
    let inputs = TractionInputs::from_vehicle(vehicle).ok_or(WheelMotorError::NoTractionTables)?;
    let acceleration_m_s2 = inputs.conditions.acceleration_m_s2;
    let at = |a: f64| {
        let mut i = inputs;
        i.conditions.acceleration_m_s2 = a;
        // no torque cap: the load is what the wheels need, whatever the motor gives
        i.max_wheel_torque_nm = f64::INFINITY;
        i.row(SIZING_INCLINE_DEG)
    };
    let (steady, accelerating) = (at(0.0)?, at(acceleration_m_s2)?);
    let (press, press_force_per_leg_n, wheel_torque_nm, peak_wheel_torque_nm) =
        match (steady.wheel_torque_nm, accelerating.wheel_torque_nm) {
            (Some(t), Some(p)) => (PressUsed::Model, steady.press_force_per_leg_n, t, p),
            _ => match (
                accelerating.min_press_force_per_leg_n,
                accelerating.min_press_wheel_torque_nm,
                steady.min_press_wheel_torque_nm,
            ) {
                (Some(f), Some(p), Some(t)) => (PressUsed::LeastThatHolds, f, t, p),
                _ => return Err(WheelMotorError::NoPressHolds),
            },
        };
    let n = f64::from(inputs.wheels_per_motor);
    let (rms, peak) = (n * wheel_torque_nm, n * peak_wheel_torque_nm);
    Ok(WheelMotorSizing {
        model: vehicle.name.clone(),
        wheels_per_motor: inputs.wheels_per_motor,
        wheel_torque_nm,
        motor_rms_torque_nm: rms,
        motor_peak_torque_nm: peak,
        acceleration_m_s2,
        press_force_per_leg_n,
        press,
        selection: selection(peak, rms, catalogue, limits)?,
    })
}

/// Every catalogue motor against a motor load of `peak_torque_nm` and `rms_torque_nm` with
/// `limits`, with no speed requirement.
pub fn selection<'c>(
    peak_torque_nm: f64,
    rms_torque_nm: f64,
    catalogue: &'c Catalogue,
    limits: &Limits,
) -> Result<Selection<'c>, SelectionError> {
    let requirements = Requirements {
        peak_torque_nm,
        rms_torque_nm,
        peak_speed_rad_s: 0.0,
        mean_speed_rad_s: None,
        load_inertia_kg_m2: None,
    };
    select(catalogue, &requirements, limits)
}
