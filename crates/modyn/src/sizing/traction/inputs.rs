//! What the traction calculation takes, gathered in one value from a vehicle file (and, on the
//! command line, flags that override it).

use super::{
    TractionConditions, TractionError, TractionRobot, TractionRow, TractionTable, WallPress, traction_row,
    traction_table,
};
use crate::model::{DrivenWheels, TractionSetup, Vehicle};

/// Values that replace the `[traction]` table's (`modyn traction`'s flags); each `None` keeps
/// the file's.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TractionOverrides {
    /// μ.
    pub friction_coefficient: Option<f64>,
    /// C_rr.
    pub rolling_resistance_coefficient: Option<f64>,
    /// a [m/s²].
    pub acceleration_m_s2: Option<f64>,
    /// Which wheels drive.
    pub driven: Option<DrivenWheels>,
    /// τ_max of one wheel motor [N·m].
    pub max_motor_torque_nm: Option<f64>,
    /// Wheels one motor turns.
    pub wheels_per_motor: Option<u32>,
}

/// A table the traction calculation needs and the vehicle lacks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum MissingTable {
    /// No `[wall_press]`.
    #[error(
        "no `[wall_press]` table; add one with spring_stiffness_n_per_m, spring_compression_m, \
         pivot_to_rod_joint_m, rod_joint_to_wheel_m, arm_angle_deg, rod_angle_deg and \
         slider_friction_coefficient (docs/model-format.md, \"Wall press and traction\")"
    )]
    WallPress,
    /// No `[traction]` and not all of μ, C_rr and τ_max overridden.
    #[error(
        "no `[traction]` table; add one with friction_coefficient, rolling_resistance_coefficient and \
         max_motor_torque_nm, wheels_per_motor (optional: acceleration_m_s2, driven; docs/model-format.md, \
         \"Wall press and traction\"), or give --friction, --rolling-resistance, --max-motor-torque-nm and \
         --wheels-per-motor"
    )]
    Traction,
}

/// The robot, the conditions, one leg's wall press and the motors' torque.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TractionInputs {
    /// The robot's masses, wheel radius and wheel count.
    pub robot: TractionRobot,
    /// Contact and motion conditions.
    pub conditions: TractionConditions,
    /// One leg's wall press.
    pub wall_press: WallPress,
    /// Motor torque available per driven wheel: a motor's, over the wheels it turns [N·m].
    pub max_wheel_torque_nm: f64,
    /// Wheels one motor turns.
    pub wheels_per_motor: u32,
}

impl TractionInputs {
    /// The inputs a vehicle file gives, if it has both `[wall_press]` and `[traction]`.
    ///
    /// ```
    /// use modyn::sizing::traction::TractionInputs;
    /// let robot = modyn::input::builtin::articulated_inspection();
    /// let inputs = TractionInputs::from_vehicle(&robot).expect("the shipped model has both tables");
    /// let vertical = inputs.row(90.0).unwrap();
    /// assert!(vertical.min_press_wheel_torque_nm.unwrap() > 0.0);
    /// ```
    pub fn from_vehicle(vehicle: &Vehicle) -> Option<TractionInputs> {
        let (wall_press, setup) = (vehicle.wall_press?, vehicle.traction?);
        Some(TractionInputs {
            robot: TractionRobot::from_vehicle(vehicle),
            conditions: setup.conditions(),
            wall_press,
            max_wheel_torque_nm: setup.max_wheel_torque_nm(),
            wheels_per_motor: setup.wheels_per_motor,
        })
    }

    /// The inputs of `vehicle` with `overrides` in place of its `[traction]` values (a = 0 and
    /// all wheels driven where neither gives them); the vehicle must have a `[wall_press]`,
    /// and μ, C_rr and τ_max must come from one or the other.
    pub fn with_overrides(vehicle: &Vehicle, overrides: &TractionOverrides) -> Result<TractionInputs, MissingTable> {
        let wall_press = vehicle.wall_press.ok_or(MissingTable::WallPress)?;
        let (o, file) = (overrides, vehicle.traction);
        let friction = o.friction_coefficient.or(file.map(|s| s.friction_coefficient));
        let rolling = o.rolling_resistance_coefficient.or(file.map(|s| s.rolling_resistance_coefficient));
        let torque = o.max_motor_torque_nm.or(file.map(|s| s.max_motor_torque_nm));
        let per_motor = o.wheels_per_motor.or(file.map(|s| s.wheels_per_motor));
        let (Some(friction), Some(rolling), Some(torque), Some(per_motor)) = (friction, rolling, torque, per_motor)
        else {
            return Err(MissingTable::Traction);
        };
        let setup = TractionSetup {
            friction_coefficient: friction,
            rolling_resistance_coefficient: rolling,
            acceleration_m_s2: o.acceleration_m_s2.or(file.map(|s| s.acceleration_m_s2)).unwrap_or(0.0),
            driven: o.driven.or(file.map(|s| s.driven)).unwrap_or(DrivenWheels::All),
            max_motor_torque_nm: torque,
            wheels_per_motor: per_motor,
        };
        Ok(TractionInputs {
            robot: TractionRobot::from_vehicle(vehicle),
            conditions: setup.conditions(),
            wall_press,
            max_wheel_torque_nm: setup.max_wheel_torque_nm(),
            wheels_per_motor: per_motor,
        })
    }

    /// The table over γ = 0°, `step_deg`, …, 90°.
    pub fn table(&self, step_deg: f64) -> Result<TractionTable, TractionError> {
        traction_table(&self.robot, &self.conditions, &self.wall_press, self.max_wheel_torque_nm, step_deg)
    }

    /// The row at `incline_deg`.
    pub fn row(&self, incline_deg: f64) -> Result<TractionRow, TractionError> {
        traction_row(&self.robot, &self.conditions, &self.wall_press, self.max_wheel_torque_nm, incline_deg)
    }
}
