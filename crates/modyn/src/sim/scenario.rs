//! A vehicle simulation's scenario: initial state, inputs, time span and tolerances, validated
//! (the file format is `input::scenario`).

use super::inputs::Program;
use super::integrator::{Method, Tolerances};

/// Initial state of the vehicle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Initial {
    /// φ_b [rad].
    pub phi_b_rad: f64,
    /// θ [rad].
    pub theta_rad: f64,
    /// φ̇_b [rad/s].
    pub phi_b_dot_rad_s: f64,
    /// θ̇ [rad/s].
    pub theta_dot_rad_s: f64,
    /// x_b [m].
    pub x_m: f64,
    /// y_b [m].
    pub y_m: f64,
    /// ψ_b [rad].
    pub psi_rad: f64,
}

/// Generalized forces on η = [φ_b, θ]: Γ̄ = [τ_w(t) − b_w φ̇_b, τ_j(t) − b_j θ̇].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Inputs {
    /// τ_w(t), on the base wheels [N·m].
    pub wheel_torque_nm: Program,
    /// τ_j(t), on the articulation joint [N·m].
    pub joint_torque_nm: Program,
    /// b_w [N·m·s/rad].
    pub wheel_damping_nms: f64,
    /// b_j [N·m·s/rad].
    pub joint_damping_nms: f64,
}

impl Inputs {
    /// Γ̄ at time t and rates η̇ [N·m].
    #[inline]
    pub fn generalized_force(&self, t: f64, phi_b_dot: f64, theta_dot: f64) -> [f64; 2] {
        [
            self.wheel_torque_nm.value(t) - self.wheel_damping_nms * phi_b_dot,
            self.joint_torque_nm.value(t) - self.joint_damping_nms * theta_dot,
        ]
    }
}

/// A validated scenario.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Scenario {
    /// Name (file stem unless given).
    pub name: String,
    /// Free text.
    pub description: String,
    /// Initial state.
    pub initial: Initial,
    /// Inputs.
    pub inputs: Inputs,
    /// End of the simulation [s] (it starts at 0).
    pub t_end_s: f64,
    /// Integrator tolerances.
    pub tolerances: Tolerances,
    /// Integration method.
    pub method: Method,
    /// Output sample spacing [s].
    pub sample_dt_s: f64,
}
