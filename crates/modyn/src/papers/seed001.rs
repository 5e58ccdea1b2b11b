//! Seed 001's robot in a vertical pipe against the paper's ~2 N·m per wheel (section 2.3.1):
//! its masses and wheels, the conditions assumed where the paper gives none, and modyn's figure
//! beside the paper's (docs/errata.md E001-13).

use std::f64::consts::FRAC_PI_2;

use crate::sizing::traction::*;

/// Wheel torque the paper reports for a vertical pipe (section 2.3.1, SolidWorks Motion study):
/// "approximately 2 Nm" [N·m]. The paper does not say per wheel, per motor or in total.
pub const PAPER_001_WHEEL_TORQUE_NM: f64 = 2.0;

/// Seed 001's robot for traction: m_b = m_t = 4.5 kg plus four m_w = 0.12 kg wheels each
/// (the appendix lists m_w apart from m_b, m_t), so 4.98 kg per module and 9.96 kg in all;
/// r = 0.05 m; 4 wheels per module, two per leg (sections 2.2, 5.1).
pub fn paper_001_robot() -> TractionRobot {
    let module = 4.5 + 4.0 * 0.12;
    TractionRobot { base_mass_kg: module, trailer_mass_kg: module, wheel_radius_m: 0.05, wheels_per_module: 4 }
}

/// The conditions modyn assumes for the paper's vertical-pipe figure. The paper gives none of
/// them: μ = 0.5 (assumed; no sourced value for the omniwheels' rollers on a pipe wall),
/// C_rr = 0.05 (assumed; inside the 0.005–0.09 range measured for omniwheels, Duda et al.,
/// Sensors 25:5026, 2025), a = 0 (holding or climbing slowly), g = g_n, all wheels driven (each
/// of the four legs "housing an independent locomotion mechanism", section 2.2, with a motor,
/// section 5.1).
pub fn paper_001_assumed_conditions() -> TractionConditions {
    TractionConditions {
        friction_coefficient: 0.5,
        rolling_resistance_coefficient: 0.05,
        acceleration_m_s2: 0.0,
        gravity_m_s2: STANDARD_GRAVITY_M_S2,
        driven: DrivenWheels::All,
    }
}

/// Vertical-pipe figures at the least press that holds the robot.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct VerticalPipeFigures {
    /// Which wheels drive.
    pub driven: DrivenWheels,
    /// Least press force per leg [N].
    pub press_force_per_leg_n: f64,
    /// Normal force on each wheel [N] (all equal in a vertical pipe).
    pub wheel_normal_n: f64,
    /// Required traction m (g + a) + C_rr Σ N [N].
    pub required_traction_n: f64,
    /// Torque per driven wheel [N·m].
    pub wheel_torque_nm: f64,
    /// Torque on each driven leg's shaft, which carries that leg's wheels and one motor
    /// (section 5.1) [N·m].
    pub leg_shaft_torque_nm: f64,
}

/// modyn's vertical-pipe figures for the paper's robot beside the paper's ~2 N·m.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PaperVerticalPipe {
    /// The paper's figure [N·m] ([`PAPER_001_WHEEL_TORQUE_NM`]).
    pub paper_wheel_torque_nm: f64,
    /// The robot ([`paper_001_robot`]).
    pub robot: TractionRobot,
    /// The assumed conditions ([`paper_001_assumed_conditions`]; all wheels driven).
    pub conditions: TractionConditions,
    /// All wheels driven (the assumed reading).
    pub all_driven: VerticalPipeFigures,
    /// Only the base module's wheels driven (an alternative reading).
    pub one_module_driven: VerticalPipeFigures,
    /// paper's figure / modyn's torque per wheel, all driven [1].
    pub paper_over_modyn: f64,
}

fn vertical_figures(robot: &TractionRobot, cond: &TractionConditions) -> VerticalPipeFigures {
    let s = match climb_requirement(robot, cond, FRAC_PI_2).expect("the paper's inputs are valid") {
        ClimbRequirement::Possible(s) => *s,
        ClimbRequirement::FrictionTooLow { .. } => unreachable!("μ = 0.5 > 2 C_rr = 0.1"),
    };
    let wheel_torque = s.wheel_torque_nm.expect("at the least press the wheels are at, not beyond, the slip limit");
    VerticalPipeFigures {
        driven: cond.driven,
        press_force_per_leg_n: s.press_force_per_leg_n,
        wheel_normal_n: s.base.upper_wheel_normal_n,
        required_traction_n: s.required_traction_n,
        wheel_torque_nm: wheel_torque,
        leg_shaft_torque_nm: f64::from(robot.wheels_per_leg()) * wheel_torque,
    }
}

/// modyn's torque per wheel for seed 001's robot in a vertical pipe, at the least press that
/// holds it, under the documented assumptions, beside the paper's ~2 N·m (section 2.3.1).
/// Closed form (all driven, n wheels): τ = r m (g + a) μ / (n (μ − C_rr)) = 0.678 N·m.
pub fn paper_001_vertical_pipe() -> PaperVerticalPipe {
    let robot = paper_001_robot();
    let conditions = paper_001_assumed_conditions();
    let all_driven = vertical_figures(&robot, &conditions);
    let one_module_driven = vertical_figures(&robot, &TractionConditions { driven: DrivenWheels::Base, ..conditions });
    PaperVerticalPipe {
        paper_wheel_torque_nm: PAPER_001_WHEEL_TORQUE_NM,
        robot,
        conditions,
        all_driven,
        one_module_driven,
        paper_over_modyn: PAPER_001_WHEEL_TORQUE_NM / all_driven.wheel_torque_nm,
    }
}
