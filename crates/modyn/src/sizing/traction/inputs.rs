//! What the traction calculation takes, gathered in one value from a vehicle file (and, on the
//! command line, flags that override it).

use super::{
    TractionConditions, TractionError, TractionRobot, TractionRow, TractionTable, WallPress, traction_row,
    traction_table,
};
use crate::model::Vehicle;

/// The robot, the conditions, one leg's wall press and the motors' torque.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TractionInputs {
    /// The robot's masses, wheel radius and wheel count.
    pub robot: TractionRobot,
    /// Contact and motion conditions.
    pub conditions: TractionConditions,
    /// One leg's wall press.
    pub wall_press: WallPress,
    /// Motor torque available per driven wheel [N·m].
    pub max_wheel_torque_nm: f64,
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
            max_wheel_torque_nm: setup.max_wheel_torque_nm,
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
