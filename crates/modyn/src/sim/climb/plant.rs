//! The climbing robot's longitudinal dynamics: body, wheel groups, press actuator, and the energy
//! ledger integrated with them (the model is in `sim::climb`'s module docs).
//!
//! State y (length [`STATE_LEN`]):
//!
//! | index | symbol | meaning |
//! |---|---|---|
//! | 0 | x | position along the pipe axis, uphill [m] |
//! | 1 | v | speed ẋ [m/s] |
//! | 2-5 | ω_g | spin of wheel group g: base upper, base lower, trailer upper, trailer lower legs [rad/s] |
//! | 6 | p | press actuator (lead-screw nut) travel, added to the springs' compression [m] |
//! | 7 | W_m | work of the wheel motors, ∫ Σ τ_g ω_g dt [J] |
//! | 8 | W_p | work of the press actuator, ∫ n_legs k (x₀ + p) ṗ dt [J] |
//! | 9 | D_s | dissipated in slip, ∫ Σ F_g s_g dt [J] |
//! | 10 | D_r | dissipated in rolling resistance, ∫ Σ M_g ω_g dt [J] |
//! | 11 | D_d | dissipated in the wheel bearings' viscous damping, ∫ Σ b_g ω_g² dt [J] |
//! | 12 | E_el | electrical energy, ∫ P_el dt [J] |
//! | 13 | S | slip distance, ∫ mean_g |s_g| dt over the driven groups [m] |
//!
//! Equations (g over the four leg groups, w wheels each, N_g the normal force per wheel from
//! `sizing::traction::module_contacts` at the press force F_n = c k (x₀ + p)):
//!
//! ```text
//!     s_g = r ω_g − v,   F_g = w μ(s_g) N_g,   M_g = w C_rr N_g r σ(r ω_g),   σ(u) = u / √(u² + v_ε²)
//!     m v̇   = Σ F_g − m g sin γ
//!     J_g ω̇_g = w τ_g − r F_g − M_g − w b ω_g,        J_g = w I_w
//!     ṗ     = u_max tanh((p_cmd − p) / (T_a u_max))
//! ```
//!
//! τ_g is the commanded torque per wheel of a driven group, cut to the motor's torque–speed line
//! (`WheelMotor::limit_nm`); undriven groups have τ_g = 0. Along any solution
//! W_m + W_p = ΔT + ΔV_g + ΔV_spring + D_s + D_r + D_d exactly, with T = ½ m v² + ½ Σ J_g ω_g²,
//! V_g = m g sin γ x and V_spring = n_legs ½ k (x₀ + p)²: the energy audit.

use nalgebra::{SMatrix, SVector};

use crate::model::Vehicle;
use crate::sim::integrator::OdeSystem;
use crate::sim::integrator::rosenbrock::StiffSystem;
use crate::sizing::traction::{ModuleContact, TractionConditions, TractionRobot, module_contacts};

use super::friction::SlipCurve;
use super::{ClimbScenario, WheelMotor};

/// Length of the state.
pub const STATE_LEN: usize = 14;
/// Leg groups (two modules × upper and lower leg).
pub const GROUPS: usize = 4;

/// The constants of the plant, from the model and the scenario.
#[derive(Debug, Clone)]
pub struct Plant {
    pub(crate) robot: TractionRobot,
    pub(crate) conditions: TractionConditions,
    pub(crate) incline_rad: f64,
    pub(crate) sin_incline: f64,
    pub(crate) mass_kg: f64,
    pub(crate) gravity_m_s2: f64,
    pub(crate) radius_m: f64,
    pub(crate) wheels_per_leg: f64,
    pub(crate) group_inertia_kg_m2: f64,
    pub(crate) driven: [bool; GROUPS],
    pub(crate) rolling_resistance: f64,
    pub(crate) bearing_damping_nms: f64,
    /// c k [N/m]: press force per leg per metre of compression.
    pub(crate) press_rate_n_per_m: f64,
    pub(crate) spring_stiffness_n_per_m: f64,
    /// x₀: the spring compression at zero actuator travel [m].
    pub(crate) preload_compression_m: f64,
    pub(crate) actuator_time_constant_s: f64,
    pub(crate) actuator_max_rate_m_s: f64,
    /// The actuator's travel limits (least, most) [m].
    pub(crate) actuator_travel_m: (f64, f64),
    pub(crate) motor: WheelMotor,
    pub(crate) dry: SlipCurve,
    pub(crate) wet: Option<(f64, SlipCurve)>,
}

/// Legs in all: two per module.
pub const LEGS: f64 = 4.0;

impl Plant {
    /// The plant of `vehicle` (which has a `[wall_press]`, checked by the loader) in `scenario`.
    pub fn new(vehicle: &Vehicle, scenario: &ClimbScenario) -> Plant {
        let press = scenario.wall_press;
        let robot = TractionRobot::from_vehicle(vehicle);
        let conditions = TractionConditions {
            friction_coefficient: scenario.pipe.dry.peak,
            rolling_resistance_coefficient: scenario.pipe.rolling_resistance_coefficient,
            acceleration_m_s2: 0.0,
            gravity_m_s2: crate::sizing::traction::STANDARD_GRAVITY_M_S2,
            driven: scenario.driven,
        };
        let [db, dt] = match scenario.driven {
            crate::model::DrivenWheels::All => [true, true],
            crate::model::DrivenWheels::Base => [true, false],
            crate::model::DrivenWheels::Trailer => [false, true],
        };
        let press_rate = press.mechanism_constant() * press.spring_stiffness_n_per_m;
        let w = f64::from(robot.wheels_per_leg());
        Plant {
            robot,
            conditions,
            incline_rad: scenario.pipe.incline_rad,
            sin_incline: scenario.pipe.incline_rad.sin(),
            mass_kg: robot.mass_kg(),
            gravity_m_s2: conditions.gravity_m_s2,
            radius_m: robot.wheel_radius_m,
            wheels_per_leg: w,
            group_inertia_kg_m2: w * vehicle.wheels.axle_inertia_kg_m2,
            driven: [db, db, dt, dt],
            rolling_resistance: scenario.pipe.rolling_resistance_coefficient,
            bearing_damping_nms: scenario.bearing_damping_nms,
            press_rate_n_per_m: press_rate,
            spring_stiffness_n_per_m: press.spring_stiffness_n_per_m,
            preload_compression_m: scenario.controller.preload_force_per_leg_n / press_rate,
            actuator_time_constant_s: scenario.actuator.time_constant_s,
            actuator_max_rate_m_s: scenario.actuator.max_rate_m_s,
            actuator_travel_m: (scenario.actuator.min_travel_m, scenario.actuator.max_travel_m),
            motor: scenario.motor.clone(),
            dry: scenario.pipe.dry,
            wet: scenario.pipe.wet,
        }
    }

    /// Press force per leg F_n = c k (x₀ + p) [N] at actuator travel `p_m`, never below 0.
    #[inline]
    pub fn press_force_n(&self, p_m: f64) -> f64 {
        (self.press_rate_n_per_m * (self.preload_compression_m + p_m)).max(0.0)
    }

    /// Normal force per wheel of each group [N].
    #[inline]
    pub fn wheel_normals_n(&self, p_m: f64) -> [f64; GROUPS] {
        let [b, t]: [ModuleContact; 2] =
            module_contacts(&self.robot, &self.conditions, self.incline_rad, self.press_force_n(p_m));
        [b.upper_wheel_normal_n, b.lower_wheel_normal_n, t.upper_wheel_normal_n, t.lower_wheel_normal_n]
    }

    /// The curve at friction zone `wet`.
    #[inline]
    pub fn curve(&self, wet: bool) -> &SlipCurve {
        match (&self.wet, wet) {
            (Some((_, c)), true) => c,
            _ => &self.dry,
        }
    }

    /// Whether position `x_m` is on the wet patch.
    pub fn is_wet(&self, x_m: f64) -> bool {
        self.wet.is_some_and(|(from, _)| x_m >= from)
    }

    /// The applied torque per wheel of a driven group spinning at `omega_rad_s` under command
    /// `command_nm` [N·m].
    #[inline]
    pub fn applied_torque_nm(&self, command_nm: f64, omega_rad_s: f64) -> f64 {
        self.motor.limit_nm(command_nm, omega_rad_s)
    }
}

/// What the controller holds between two samples.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Commands {
    /// Torque per driven wheel asked of the motors [N·m].
    pub wheel_torque_nm: f64,
    /// Press actuator travel asked for [m].
    pub press_travel_m: f64,
}

/// Everything the state implies at one instant, for the ODE and for the output alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instant {
    /// Normal force per wheel of each group [N].
    pub wheel_normal_n: [f64; GROUPS],
    /// Press force per leg [N].
    pub press_force_n: f64,
    /// Slip velocity of each group [m/s].
    pub slip_m_s: [f64; GROUPS],
    /// Friction force of each group on the body, uphill [N].
    pub traction_n: [f64; GROUPS],
    /// Applied torque per wheel of each group [N·m].
    pub torque_nm: [f64; GROUPS],
    /// Rolling-resistance moment of each group [N·m].
    pub rolling_moment_nm: [f64; GROUPS],
    /// ṗ [m/s].
    pub press_rate_m_s: f64,
    /// Electrical power: the wheel motors' shaft power and copper loss, and the press
    /// actuator's positive mechanical power [W].
    pub electrical_power_w: f64,
    /// The rates of the whole state.
    pub rates: SVector<f64, STATE_LEN>,
}

impl Plant {
    /// The instant at state `y` under `cmd` in friction zone `wet`.
    #[inline]
    pub fn instant(&self, y: &SVector<f64, STATE_LEN>, cmd: &Commands, wet: bool) -> Instant {
        let (v, p) = (y[1], y[6]);
        let curve = self.curve(wet);
        let r = self.radius_m;
        let w = self.wheels_per_leg;
        let normal = self.wheel_normals_n(p);
        let mut rates = SVector::<f64, STATE_LEN>::zeros();
        let (mut slip, mut traction, mut torque, mut rolling) =
            ([0.0; GROUPS], [0.0; GROUPS], [0.0; GROUPS], [0.0; GROUPS]);
        let (mut force_sum, mut motor_power, mut slip_power, mut roll_power, mut damp_power) =
            (0.0, 0.0, 0.0, 0.0, 0.0);
        let mut electrical = 0.0;
        let (mut slip_abs, mut driven_groups) = (0.0, 0.0);
        let eps = curve.regularisation_velocity_m_s;
        for g in 0..GROUPS {
            let omega = y[2 + g];
            let s = r * omega - v;
            let n = normal[g];
            let f = w * curve.mu(s) * n;
            let u = r * omega;
            let m_rr = w * self.rolling_resistance * n * r * u / (u * u + eps * eps).sqrt();
            let tau = if self.driven[g] { self.applied_torque_nm(cmd.wheel_torque_nm, omega) } else { 0.0 };
            let damping = w * self.bearing_damping_nms * omega;
            rates[2 + g] = (w * tau - r * f - m_rr - damping) / self.group_inertia_kg_m2;
            force_sum += f;
            motor_power += w * tau * omega;
            slip_power += f * s;
            roll_power += m_rr * omega;
            damp_power += damping * omega;
            if self.driven[g] {
                electrical += w * self.motor.electrical_power_w(tau, omega);
                slip_abs += s.abs();
                driven_groups += 1.0;
            }
            (slip[g], traction[g], torque[g], rolling[g]) = (s, f, tau, m_rr);
        }
        let u_max = self.actuator_max_rate_m_s;
        let p_rate = u_max * ((cmd.press_travel_m - p) / (self.actuator_time_constant_s * u_max)).tanh();
        let press_power = LEGS * self.spring_stiffness_n_per_m * (self.preload_compression_m + p) * p_rate;
        electrical += press_power.max(0.0);
        rates[0] = v;
        rates[1] = (force_sum - self.mass_kg * self.gravity_m_s2 * self.sin_incline) / self.mass_kg;
        rates[6] = p_rate;
        rates[7] = motor_power;
        rates[8] = press_power;
        rates[9] = slip_power;
        rates[10] = roll_power;
        rates[11] = damp_power;
        rates[12] = electrical;
        rates[13] = if driven_groups > 0.0 { slip_abs / driven_groups } else { 0.0 };
        Instant {
            wheel_normal_n: normal,
            press_force_n: self.press_force_n(p),
            slip_m_s: slip,
            traction_n: traction,
            torque_nm: torque,
            rolling_moment_nm: rolling,
            press_rate_m_s: p_rate,
            electrical_power_w: electrical,
            rates,
        }
    }

    /// T = ½ m v² + ½ Σ J_g ω_g² [J].
    pub fn kinetic_energy_j(&self, y: &SVector<f64, STATE_LEN>) -> f64 {
        let spin: f64 = (0..GROUPS).map(|g| y[2 + g] * y[2 + g]).sum();
        0.5 * self.mass_kg * y[1] * y[1] + 0.5 * self.group_inertia_kg_m2 * spin
    }

    /// V_g = m g sin γ x [J].
    pub fn gravity_energy_j(&self, y: &SVector<f64, STATE_LEN>) -> f64 {
        self.mass_kg * self.gravity_m_s2 * self.sin_incline * y[0]
    }

    /// V_spring = n_legs ½ k (x₀ + p)² [J].
    pub fn spring_energy_j(&self, y: &SVector<f64, STATE_LEN>) -> f64 {
        let x = self.preload_compression_m + y[6];
        0.5 * LEGS * self.spring_stiffness_n_per_m * x * x
    }
}

/// The ODE between two controller samples: the plant under held commands in one friction zone.
pub struct ClimbOde<'a> {
    /// The plant.
    pub plant: &'a Plant,
    /// The held commands.
    pub commands: Commands,
    /// Whether the robot is on the wet patch.
    pub wet: bool,
}

impl OdeSystem<STATE_LEN> for ClimbOde<'_> {
    #[inline]
    fn rhs(&mut self, _: f64, y: &SVector<f64, STATE_LEN>) -> SVector<f64, STATE_LEN> {
        self.plant.instant(y, &self.commands, self.wet).rates
    }
}

impl Plant {
    /// ∂f/∂y in closed form: the dynamic states' rows (x, v, ω_g, p) and the energy audit's
    /// (W_m, W_p, D_s, D_r, D_d), so that the ledger is integrated as consistently as the
    /// motion it accounts for; E_el's and S's rows are left 0, which a W-method allows (its
    /// order holds for any matrix, and they feed back into nothing). ∂N/∂p is a difference of
    /// the piecewise-linear split (exact on each piece).
    pub fn jacobian(
        &self,
        y: &SVector<f64, STATE_LEN>,
        cmd: &Commands,
        wet: bool,
    ) -> SMatrix<f64, STATE_LEN, STATE_LEN> {
        let (v, p) = (y[1], y[6]);
        let curve = self.curve(wet);
        let (r, w, j) = (self.radius_m, self.wheels_per_leg, self.group_inertia_kg_m2);
        let eps = curve.regularisation_velocity_m_s;
        let normal = self.wheel_normals_n(p);
        let dp = 1e-6;
        let normal_up = self.wheel_normals_n(p + dp);
        let mut jac = SMatrix::<f64, STATE_LEN, STATE_LEN>::zeros();
        jac[(0, 1)] = 1.0;
        for g in 0..GROUPS {
            let (omega, n) = (y[2 + g], normal[g]);
            let dn_dp = (normal_up[g] - n) / dp;
            let (mu, slope) = curve.mu_and_slope(r * omega - v);
            let u = r * omega;
            let root = (u * u + eps * eps).sqrt();
            let sigma = u / root;
            let dsigma = eps * eps / (root * root * root);
            // traction F = w μ n and rolling moment M = w C_rr n r σ
            let (df_dv, df_dw, df_dp) = (-w * slope * n, w * slope * n * r, w * mu * dn_dp);
            let (dm_dw, dm_dp) =
                (w * self.rolling_resistance * n * r * r * dsigma, w * self.rolling_resistance * r * sigma * dn_dp);
            let (tau, dtau) = if self.driven[g] {
                (self.applied_torque_nm(cmd.wheel_torque_nm, omega), self.motor.limit_slope(cmd.wheel_torque_nm, omega))
            } else {
                (0.0, 0.0)
            };
            let (slip, f, m) = (r * omega - v, w * mu * n, w * self.rolling_resistance * n * r * sigma);
            let b = w * self.bearing_damping_nms;
            jac[(7, 2 + g)] = w * (dtau * omega + tau);
            jac[(9, 1)] += df_dv * slip - f;
            jac[(9, 2 + g)] = df_dw * slip + f * r;
            jac[(9, 6)] += df_dp * slip;
            jac[(10, 2 + g)] = dm_dw * omega + m;
            jac[(10, 6)] += dm_dp * omega;
            jac[(11, 2 + g)] = 2.0 * b * omega;
            jac[(1, 1)] += df_dv / self.mass_kg;
            jac[(1, 2 + g)] = df_dw / self.mass_kg;
            jac[(1, 6)] += df_dp / self.mass_kg;
            jac[(2 + g, 1)] = -r * df_dv / j;
            jac[(2 + g, 2 + g)] = (w * dtau - r * df_dw - dm_dw - w * self.bearing_damping_nms) / j;
            jac[(2 + g, 6)] = (-r * df_dp - dm_dp) / j;
        }
        let (u_max, t_a) = (self.actuator_max_rate_m_s, self.actuator_time_constant_s);
        let th = ((cmd.press_travel_m - p) / (t_a * u_max)).tanh();
        jac[(6, 6)] = -(1.0 - th * th) / t_a;
        let spring = LEGS * self.spring_stiffness_n_per_m;
        jac[(8, 6)] = spring * u_max * th + spring * (self.preload_compression_m + p) * jac[(6, 6)];
        jac
    }
}

impl StiffSystem<STATE_LEN> for ClimbOde<'_> {
    /// The closed form of [`Plant::jacobian`].
    fn jacobian(
        &mut self,
        _: f64,
        y: &SVector<f64, STATE_LEN>,
        _: &SVector<f64, STATE_LEN>,
    ) -> SMatrix<f64, STATE_LEN, STATE_LEN> {
        self.plant.jacobian(y, &self.commands, self.wet)
    }

    fn autonomous(&self) -> bool {
        true
    }

    /// The ledger, y[7..]: nothing depends on it.
    fn quadratures(&self) -> usize {
        STATE_LEN - 7
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::{builtin, climb_scenario};
    use crate::samples::SplitMix64;

    /// The ledger's rates close the energy balance exactly at any state: the audit's residual
    /// is integration error alone.
    #[test]
    fn the_ledger_rates_balance_the_energy_rates_at_random_states() {
        let robot = builtin::articulated_inspection();
        for path in ["scenarios/climb-wet-feedback.toml", "scenarios/climb-vertical-fixed.toml"] {
            let mut s = climb_scenario::parse(&builtin::climb(path), &robot).unwrap();
            s.pipe.incline_rad = 0.4; // upper and lower legs loaded differently
            let plant = Plant::new(&robot, &s);
            let mut rng = SplitMix64(7);
            for _ in 0..200 {
                let mut y = SVector::<f64, STATE_LEN>::zeros();
                y[0] = 2.0 * rng.sym();
                y[1] = 0.3 * rng.sym();
                for g in 0..GROUPS {
                    y[2 + g] = 5.0 * rng.sym();
                }
                y[6] = 0.01 * rng.sym();
                let cmd = Commands { wheel_torque_nm: 2.0 * rng.sym(), press_travel_m: 0.02 * rng.sym() };
                let wet = rng.sym() > 0.0;
                let f = plant.instant(&y, &cmd, wet).rates;
                let spin: f64 = (0..GROUPS).map(|g| y[2 + g] * f[2 + g]).sum();
                let kinetic = plant.mass_kg * y[1] * f[1] + plant.group_inertia_kg_m2 * spin;
                let gravity = plant.mass_kg * plant.gravity_m_s2 * plant.sin_incline * f[0];
                let spring = LEGS * plant.spring_stiffness_n_per_m * (plant.preload_compression_m + y[6]) * f[6];
                let balance = f[7] + f[8] - (kinetic + gravity + spring + f[9] + f[10] + f[11]);
                let scale = f[7].abs() + f[8].abs() + kinetic.abs() + gravity.abs() + f[9] + f[10] + f[11];
                assert!(balance.abs() <= 1e-12 * scale, "{path}: {balance} of {scale} at {y}");
                assert!(f[9] >= 0.0 && f[10] >= 0.0 && f[11] >= 0.0, "dissipation is never negative");
                // the closed-form Jacobian's dynamic block against central differences
                let jac = plant.jacobian(&y, &cmd, wet);
                // h = 1e-7 max(|y|, 0.1): round-off ε |f| / h stays ~1e-6 for rates of ~100 (a
                // floor of 1e-3 let h fall to 1e-10 m/s at a slow state, and round-off to 2e-4),
                // and the truncation (h / v_reg)² ~ 1e-8 against the slip curve's 0.2 mm/s scale
                for c in 1..7 {
                    let h = 1e-7 * y[c].abs().max(0.1);
                    let (mut yp, mut ym) = (y, y);
                    yp[c] += h;
                    ym[c] -= h;
                    let fd = (plant.instant(&yp, &cmd, wet).rates - plant.instant(&ym, &cmd, wet).rates) / (2.0 * h);
                    for row in 0..12 {
                        let scale = fd[row].abs().max(1.0);
                        assert!(
                            (jac[(row, c)] - fd[row]).abs() < 1e-4 * scale,
                            "{path} ∂f{row}/∂y{c}: {} vs {}",
                            jac[(row, c)],
                            fd[row]
                        );
                    }
                }
            }
        }
    }
}
