//! The wheel motor of seed 001's center-articulated robot: the torque per driven wheel that holds
//! it in a vertical pipe at the least wall press that holds it (the model's `[wall_press]` and
//! `[traction]`, [`super::traction`]), against the catalogue. The vertical pipe is the worst
//! inclination (the weight's whole component along the pipe); the paper gives no design speed,
//! so there is no speed requirement.

use super::catalogue::Catalogue;
use super::selection::{Limits, Requirements, Selection, SelectionError, select};
use super::traction::{TractionError, TractionInputs};
use crate::model::Vehicle;

/// The inclination the wheel motor is sized for: a vertical pipe [deg].
pub const SIZING_INCLINE_DEG: f64 = 90.0;

/// The wheel motor's requirement and the catalogue's answer.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WheelMotorSizing<'c> {
    /// The model's name.
    pub model: String,
    /// Torque per driven wheel that holds the robot in a vertical pipe [N·m].
    pub wheel_torque_nm: f64,
    /// The least press per leg that holds it there [N].
    pub press_force_per_leg_n: f64,
    /// Every catalogue motor against holding that torque (peak = RMS).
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

/// Sizes `vehicle`'s wheel motor for a vertical pipe.
///
/// ```
/// use modyn::sizing::{selection::Limits, wheel_motor::size_wheel_motor};
/// let robot = modyn::input::builtin::articulated_inspection();
/// let catalogue = modyn::input::builtin::catalogue();
/// let sizing = size_wheel_motor(&robot, &catalogue, &Limits::default()).unwrap();
/// assert!(sizing.wheel_torque_nm > 0.0 && sizing.selection.best().is_ok());
/// ```
pub fn size_wheel_motor<'c>(
    vehicle: &Vehicle,
    catalogue: &'c Catalogue,
    limits: &Limits,
) -> Result<WheelMotorSizing<'c>, WheelMotorError> {
    let inputs = TractionInputs::from_vehicle(vehicle).ok_or(WheelMotorError::NoTractionTables)?;
    let row = inputs.row(SIZING_INCLINE_DEG)?;
    let (Some(wheel_torque_nm), Some(press_force_per_leg_n)) =
        (row.min_press_wheel_torque_nm, row.min_press_force_per_leg_n)
    else {
        return Err(WheelMotorError::NoPressHolds);
    };
    Ok(WheelMotorSizing {
        model: vehicle.name.clone(),
        wheel_torque_nm,
        press_force_per_leg_n,
        selection: selection(wheel_torque_nm, catalogue, limits)?,
    })
}

/// Every catalogue motor against holding `torque_nm` per wheel (peak = RMS) with `limits`, with
/// no speed requirement.
pub fn selection<'c>(
    torque_nm: f64,
    catalogue: &'c Catalogue,
    limits: &Limits,
) -> Result<Selection<'c>, SelectionError> {
    let requirements = Requirements {
        peak_torque_nm: torque_nm,
        rms_torque_nm: torque_nm,
        peak_speed_rad_s: 0.0,
        mean_speed_rad_s: None,
        load_inertia_kg_m2: None,
    };
    select(catalogue, &requirements, limits)
}
