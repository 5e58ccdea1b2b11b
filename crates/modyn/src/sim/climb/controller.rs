//! The climb's sampled controllers (`[controller] kind`), run at `sample_rate_hz` with a
//! zero-order hold: at each sample they read the sensors, and their commands (torque per driven
//! wheel, press actuator travel) hold until the next one, so the ODE between samples is smooth.
//!
//! Both share a wheel-speed loop: a PI on the mean driven wheel speed (encoders, exact) toward
//! ω_ref = v_ref(t) / r, v_ref ramping from 0 to `speed_m_s` over `ramp_s`, with the holding
//! torque r (m g sin γ + C_rr Σ N₀) / n_driven as feedforward (Σ N₀ at the preload) and
//! conditional integration (no integration while the command is beyond the stall torque).
//!
//! - `fixed`: the press stays at its preload (actuator at 0 travel); the torque is the PI's.
//! - `force-feedback` (seed 001, section 7): the load cell measures the press force per leg
//!   (F̂ = F_n + Gaussian noise of σ `load_cell_noise_n`, fixed seed) and a body-speed estimate
//!   v̂ = v + noise (σ `speed_noise_m_s`) gives the slip estimate ŝ = r ω̄ − v̂, low-passed with
//!   time constant `slip_filter_s`. The press force setpoint per leg is
//!   F* = clamp(F_demand + F_slip, F_min, F_max), where F_demand = w m_t τ_PI / (r μ_a) is what
//!   the PI's torque needs at the assumed friction μ_a (`assumed_friction`) with the margin m_t
//!   (`traction_margin`), and F_slip integrates the filtered slip beyond `slip_threshold_m_s` with
//!   gain `slip_gain_n_per_m` (N per metre of excess slip) and decays with `release_s` once the
//!   slip is back under the threshold. The actuator is commanded to the travel the spring model
//!   gives for F*, corrected by the integral of F* − F̂ (gain `force_gain_m_per_n_s`). The
//!   wheel torque is limited to what the measured force carries at μ_a, r μ_a F̂ / w, so that
//!   the wheels do not spin up while the press catches up.

use super::plant::{Plant, STATE_LEN};
use super::{ClimbController, ControllerKind, ForceFeedback};
use crate::samples::SplitMix64;
use nalgebra::SVector;

/// While slipping, the setpoint leads the measured force by at most this factor.
const SLIP_LEAD: f64 = 1.1;

/// How close the press nut must be to its last command for the force integral to run [m].
const ARRIVED_M: f64 = 2e-4;

/// A controller's memory between samples.
#[derive(Debug, Clone)]
pub struct ControllerState {
    integral_rad: f64,
    feedforward_nm: f64,
    slip_filtered_m_s: f64,
    slip_force_n: f64,
    force_integral_m: f64,
    learned_force_n: f64,
    slipping: bool,
    last_travel_m: f64,
    rng: SplitMix64,
}

/// One standard normal number from two uniform ones (Box–Muller).
fn gaussian(rng: &mut SplitMix64) -> f64 {
    let u1 = 0.5 * (1.0 - rng.sym()); // (0, 1]
    let u2 = 0.5 * (rng.sym() + 1.0);
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

impl ControllerState {
    /// The state at t = 0 for `plant` under `controller`.
    pub fn new(plant: &Plant, controller: &ClimbController) -> ControllerState {
        let normals = plant.wheel_normals_n(0.0);
        let sum_n: f64 = normals.iter().sum::<f64>() * plant.wheels_per_leg;
        let driven = plant.driven.iter().filter(|&&d| d).count() as f64 * plant.wheels_per_leg;
        let hold = plant.mass_kg * plant.gravity_m_s2 * plant.sin_incline + plant.rolling_resistance * sum_n;
        let seed = match &controller.kind {
            ControllerKind::ForceFeedback(f) => f.seed,
            ControllerKind::Fixed => 0,
        };
        ControllerState {
            integral_rad: 0.0,
            feedforward_nm: plant.radius_m * hold / driven,
            slip_filtered_m_s: 0.0,
            slip_force_n: 0.0,
            force_integral_m: 0.0,
            learned_force_n: 0.0,
            slipping: false,
            last_travel_m: 0.0,
            rng: SplitMix64(seed),
        }
    }

    /// The commands for the next period, from the state `y` sampled at `t`.
    pub fn update(
        &mut self,
        plant: &Plant,
        controller: &ClimbController,
        t: f64,
        y: &SVector<f64, STATE_LEN>,
    ) -> super::plant::Commands {
        let dt = 1.0 / controller.sample_rate_hz;
        let r = plant.radius_m;
        let (mut omega_sum, mut count) = (0.0, 0.0);
        for g in 0..plant.driven.len() {
            if plant.driven[g] {
                omega_sum += y[2 + g];
                count += 1.0;
            }
        }
        let omega = omega_sum / count;
        let v_ref = controller.speed_m_s * if controller.ramp_s > 0.0 { (t / controller.ramp_s).min(1.0) } else { 1.0 };
        let error = v_ref / r - omega;
        let stall = plant.motor.stall_torque_per_wheel_nm;
        let unlimited = self.feedforward_nm + controller.speed_kp * error + controller.speed_ki * self.integral_rad;
        if unlimited.abs() < stall || unlimited.signum() != error.signum() {
            self.integral_rad += error * dt;
        }
        let torque = self.feedforward_nm + controller.speed_kp * error + controller.speed_ki * self.integral_rad;
        match &controller.kind {
            ControllerKind::Fixed => super::plant::Commands { wheel_torque_nm: torque, press_travel_m: 0.0 },
            ControllerKind::ForceFeedback(f) => self.force_feedback(plant, f, dt, torque, omega, y),
        }
    }

    fn force_feedback(
        &mut self,
        plant: &Plant,
        f: &ForceFeedback,
        dt: f64,
        torque_nm: f64,
        omega: f64,
        y: &SVector<f64, STATE_LEN>,
    ) -> super::plant::Commands {
        let r = plant.radius_m;
        let w = plant.wheels_per_leg;
        let measured_force = plant.press_force_n(y[6]) + f.load_cell_noise_n * gaussian(&mut self.rng);
        let speed_estimate = y[1] + f.speed_noise_m_s * gaussian(&mut self.rng);
        let slip = r * omega - speed_estimate;
        let a = if f.slip_filter_s > 0.0 { (dt / f.slip_filter_s).min(1.0) } else { 1.0 };
        self.slip_filtered_m_s += a * (slip - self.slip_filtered_m_s);
        let excess = self.slip_filtered_m_s.abs() - f.slip_threshold_m_s;
        let demand = f.traction_margin * w * torque_nm.max(0.0) / (r * f.assumed_friction);
        if excess > 0.0 {
            // raise the press while slipping, but lead the measured force by at most 10 %: the
            // nut is rate-limited, and a setpoint far ahead of it would overshoot once it grips
            self.slip_force_n += f.slip_gain_n_per_m * excess * dt;
            self.slip_force_n = self.slip_force_n.min((SLIP_LEAD * measured_force - demand).max(0.0));
            self.slipping = true;
        } else {
            if self.slipping {
                // the force that ended the slip, with the margin, stays the least press
                self.learned_force_n = self.learned_force_n.max(f.traction_margin * measured_force);
                self.slipping = false;
            }
            self.slip_force_n -= self.slip_force_n * (dt / f.release_s).min(1.0);
        }
        let setpoint =
            (demand + self.slip_force_n).max(self.learned_force_n).clamp(f.min_force_per_leg_n, f.max_force_per_leg_n);
        let model_travel = setpoint / plant.press_rate_n_per_m - plant.preload_compression_m;
        let travel = model_travel + self.force_integral_m;
        let (lo, hi) = plant.actuator_travel_m;
        // integrate the force error only once the nut has arrived where it was sent (its encoder,
        // section 5.2), so that the actuator's slew does not wind the integral up
        let arrived = (y[6] - self.last_travel_m).abs() < ARRIVED_M;
        if arrived && (lo..=hi).contains(&travel) {
            self.force_integral_m += f.force_gain_m_per_n_s * (setpoint - measured_force) * dt;
        }
        self.last_travel_m = travel.clamp(lo, hi);
        let limit = r * f.assumed_friction * measured_force.max(0.0) / w;
        super::plant::Commands { wheel_torque_nm: torque_nm.min(limit), press_travel_m: travel.clamp(lo, hi) }
    }
}
