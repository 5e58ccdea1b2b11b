//! Longitudinal climbing of seed 001's robot in a straight pipe inclined at γ, with wheel slip,
//! the spring wall press driven by a lead-screw actuator, and a sampled controller: fixed
//! preload, or the force feedback that the paper's section 7 proposes (load cells and slip
//! estimation regulating the normal force and the wheel torque). `docs/climbing.md` explains
//! the model and compares the controllers.
//!
//! - The plant ([`plant`]): body position and speed, the spin of each leg's wheel group, the
//!   press actuator's travel; the normal forces are the statics of `sizing::traction` at the
//!   press force F_n = c k (x₀ + p) per leg (E001-10, E001-11), x₀ the preload compression the
//!   scenario asks for; rolling resistance C_rr N as a moment on each wheel (E001-12); gravity
//!   m g sin γ; the wheels' spin and drive inertia I_w; the motor's linear torque–speed line.
//! - The friction law ([`friction`]): a regularised Coulomb law μ(s) of the slip velocity
//!   s = ω r − v, peaking at `friction_peak`, decaying to `friction_sliding`; a wet patch
//!   switches the curve at `wet_from_m` (an event of the integration).
//! - The integrator: the linearly implicit ROS34PW2 (`sim::integrator::rosenbrock`), since the
//!   slip relaxes 10⁴–10⁵ times faster than the climb.
//! - The controllers ([`controller`]), at `sample_rate_hz` with a zero-order hold.
//! - The energy ledger: motor and press work, and slip, rolling and bearing dissipation, are
//!   states of the ODE, so the audit W_m + W_p = ΔT + ΔV + D closes to the integration error.

pub mod controller;
pub mod friction;
pub mod plant;

use std::time::Instant as Clock;

use nalgebra::SVector;

use crate::math::sampling::{SampleGrid, SamplingError, sample_capacity};
use crate::model::{DrivenWheels, Vehicle, WallPress};
use crate::sim::integrator::rosenbrock::Rosenbrock;
use crate::sim::integrator::{DenseOutput, Ending, Event, IntegrationError, Stats, Tolerances};

use controller::ControllerState;
use friction::SlipCurve;
use plant::{ClimbOde, Commands, GROUPS, Plant, STATE_LEN};

/// The pipe and its wall.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Pipe {
    /// γ [rad], 0 (horizontal) to π/2 (vertical).
    pub incline_rad: f64,
    /// Inner diameter [m] (for the record: the press's preload is the scenario's).
    pub diameter_m: f64,
    /// C_rr [1].
    pub rolling_resistance_coefficient: f64,
    /// The dry wall's slip curve.
    pub dry: SlipCurve,
    /// The wet patch: from this position on [m], this curve.
    pub wet: Option<(f64, SlipCurve)>,
}

/// The wheel motors, at the wheel shaft.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WheelMotor {
    /// The catalogue motor, if the figures came from one.
    pub name: Option<String>,
    /// Wheels each motor drives (their torques add up to the motor's).
    pub wheels_per_motor: u32,
    /// The motor's stall torque shared by its wheels: τ_s / wheels [N·m].
    pub stall_torque_per_wheel_nm: f64,
    /// The wheel speed at zero torque ω₀ [rad/s].
    pub no_load_speed_rad_s: f64,
    /// R · wheels / k_T² [W/(N·m)²]: copper loss per wheel = this × τ_wheel², if the catalogue
    /// gives k_T and R; the electrical power is the shaft power alone otherwise.
    pub copper_loss_per_wheel_w_per_nm2: Option<f64>,
}

impl WheelMotor {
    /// The command cut to the torque–speed line: τ ≤ τ_s min(1, 1 − ω/ω₀) and
    /// τ ≥ −τ_s min(1, 1 + ω/ω₀), per wheel [N·m].
    #[inline]
    pub fn limit_nm(&self, command_nm: f64, omega_rad_s: f64) -> f64 {
        let (ts, w0) = (self.stall_torque_per_wheel_nm, self.no_load_speed_rad_s);
        let hi = ts * (1.0 - omega_rad_s / w0).min(1.0);
        let lo = -ts * (1.0 + omega_rad_s / w0).min(1.0);
        command_nm.min(hi).max(lo)
    }

    /// d(limit_nm)/dω at a command and speed [N·m·s/rad]: −τ_s/ω₀ where the command is cut to
    /// the sloped part of the line, 0 elsewhere.
    #[inline]
    pub fn limit_slope(&self, command_nm: f64, omega_rad_s: f64) -> f64 {
        let (ts, w0) = (self.stall_torque_per_wheel_nm, self.no_load_speed_rad_s);
        let hi = ts * (1.0 - omega_rad_s / w0).min(1.0);
        let lo = -ts * (1.0 + omega_rad_s / w0).min(1.0);
        if (command_nm >= hi && omega_rad_s > 0.0) || (command_nm <= lo && omega_rad_s < 0.0) { -ts / w0 } else { 0.0 }
    }

    /// Electrical power per wheel at torque τ and speed ω: τ ω plus the copper loss [W].
    #[inline]
    pub fn electrical_power_w(&self, torque_nm: f64, omega_rad_s: f64) -> f64 {
        torque_nm * omega_rad_s + self.copper_loss_per_wheel_w_per_nm2.map_or(0.0, |k| k * torque_nm * torque_nm)
    }
}

/// The press's lead-screw actuator: first order, rate-limited (smoothly: ṗ = u tanh(e / (T u))).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PressActuator {
    /// T: time constant for small moves [s].
    pub time_constant_s: f64,
    /// u: the largest nut speed [m/s].
    pub max_rate_m_s: f64,
    /// The least travel (negative: releases the preload) [m].
    pub min_travel_m: f64,
    /// The most travel [m].
    pub max_travel_m: f64,
}

/// The force-feedback controller's settings (`controller` module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ForceFeedback {
    /// μ_a: the friction the controller assumes [1].
    pub assumed_friction: f64,
    /// m_t: margin on the press the torque demand needs [1] ≥ 1.
    pub traction_margin: f64,
    /// F_min: the least press force per leg [N].
    pub min_force_per_leg_n: f64,
    /// F_max: the most [N].
    pub max_force_per_leg_n: f64,
    /// Slip beyond which the press is raised [m/s].
    pub slip_threshold_m_s: f64,
    /// Press force added per metre of slip beyond the threshold [N/m].
    pub slip_gain_n_per_m: f64,
    /// Time constant of the slip term's release [s].
    pub release_s: f64,
    /// Time constant of the slip estimate's low-pass [s].
    pub slip_filter_s: f64,
    /// Integral gain from force error to actuator travel [m/(N·s)].
    pub force_gain_m_per_n_s: f64,
    /// σ of the load cell [N].
    pub load_cell_noise_n: f64,
    /// σ of the body-speed estimate [m/s].
    pub speed_noise_m_s: f64,
    /// Seed of the noise (SplitMix64).
    pub seed: u64,
}

/// Which controller.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ControllerKind {
    /// Constant preload; the wheel-speed PI alone.
    Fixed,
    /// Section 7's force feedback.
    ForceFeedback(ForceFeedback),
}

impl ControllerKind {
    /// The name in files (`fixed`, `force-feedback`).
    pub fn name(&self) -> &'static str {
        match self {
            ControllerKind::Fixed => "fixed",
            ControllerKind::ForceFeedback(_) => "force-feedback",
        }
    }
}

/// The controller (`[controller]`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ClimbController {
    /// Which (serialised as the table's `kind` and, for force feedback, its keys beside it).
    #[serde(flatten)]
    pub kind: ControllerKind,
    /// Sample rate [Hz].
    pub sample_rate_hz: f64,
    /// v_ref after the ramp [m/s].
    pub speed_m_s: f64,
    /// Ramp time of v_ref from 0 [s].
    pub ramp_s: f64,
    /// Proportional gain [N·m/(rad/s)] per wheel.
    pub speed_kp: f64,
    /// Integral gain [N·m/rad] per wheel.
    pub speed_ki: f64,
    /// The press force per leg at zero actuator travel [N]: sets x₀ = F / (c k).
    pub preload_force_per_leg_n: f64,
}

/// A validated climb scenario (the file format is `input::climb_scenario`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ClimbScenario {
    /// Name (file stem unless given).
    pub name: String,
    /// Free text.
    pub description: String,
    /// The pipe.
    pub pipe: Pipe,
    /// The wheel motors.
    pub motor: WheelMotor,
    /// The press actuator.
    pub actuator: PressActuator,
    /// The controller.
    pub controller: ClimbController,
    /// The model's wall press (its compression is replaced by the preload's).
    pub wall_press: WallPress,
    /// Which wheels drive (the model's `[traction] driven`, else all).
    pub driven: DrivenWheels,
    /// Viscous damping of each wheel's bearing b [N·m·s/rad].
    pub bearing_damping_nms: f64,
    /// End [s].
    pub t_end_s: f64,
    /// Tolerances of the integrator.
    pub tolerances: Tolerances,
    /// Output sample spacing [s].
    pub sample_dt_s: f64,
}

/// The CSV's columns, in order.
pub const COLUMNS: [&str; 10] = [
    "t_s",
    "position_m",
    "speed_m_s",
    "wheel_speed_rad_s",
    "slip_velocity_m_s",
    "normal_force_n",
    "wheel_torque_nm",
    "press_actuator_m",
    "electrical_power_w",
    "energy_j",
];

/// The energy balance at the end: W_m + W_p = ΔT + ΔV_g + ΔV_spring + D_s + D_r + D_d.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ClimbAudit {
    /// W_m: work of the wheel motors [J].
    pub motor_work_j: f64,
    /// W_p: work of the press actuator [J].
    pub press_work_j: f64,
    /// ΔT [J].
    pub kinetic_j: f64,
    /// ΔV_g [J].
    pub gravity_j: f64,
    /// ΔV_spring [J].
    pub spring_j: f64,
    /// D_s: slip [J].
    pub slip_j: f64,
    /// D_r: rolling resistance [J].
    pub rolling_j: f64,
    /// D_d: bearing damping [J].
    pub damping_j: f64,
    /// Inputs less everything else, at the end [J].
    pub residual_j: f64,
    /// The largest |residual| at any output sample [J].
    pub max_abs_residual_j: f64,
    /// That divided by the largest term [1].
    pub max_relative_residual: f64,
}

/// What a climb comes to.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ClimbSummary {
    /// x(end) − x(0) [m].
    pub climbed_m: f64,
    /// ∫ mean |s| dt over the driven groups [m].
    pub slip_distance_m: f64,
    /// Electrical energy (wheel motors, press) [J].
    pub electrical_energy_j: f64,
    /// That per metre climbed; infinite if the robot did not climb [J/m].
    pub energy_per_metre_j_m: f64,
    /// The largest press force per leg [N].
    pub peak_normal_force_n: f64,
    /// The largest applied torque per driven wheel [N·m].
    pub peak_wheel_torque_nm: f64,
    /// Speed at the end [m/s].
    pub final_speed_m_s: f64,
    /// The energy balance.
    pub energy_audit: ClimbAudit,
}

/// A finished climb.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ClimbRun {
    /// The samples, each in [`COLUMNS`] order.
    pub rows: Vec<[f64; 10]>,
    /// The summary.
    pub summary: ClimbSummary,
    /// Integrator work.
    pub stats: Stats,
    /// Jacobian evaluations.
    pub jacobian_evaluations: u64,
    /// Wall time of the integration [s].
    pub wall_time_s: f64,
}

impl ClimbRun {
    /// Column `name` of [`COLUMNS`] over the samples (panics on another name: a programmer error).
    pub fn column(&self, name: &str) -> Vec<f64> {
        let c = COLUMNS.iter().position(|n| *n == name).unwrap_or_else(|| panic!("no column {name}"));
        self.rows.iter().map(|r| r[c]).collect()
    }
}

/// The climb could not be simulated.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ClimbError {
    /// The sample spacing does not fit the run.
    #[error(transparent)]
    Sampling(#[from] SamplingError),
    /// The integrator failed.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
}

/// Hysteresis of the wet patch's edge [m], so that a restart on the edge does not cross it again.
const EDGE_HYSTERESIS_M: f64 = 1e-9;

/// The wet patch's edge: positive while the zone the integration is in holds.
struct Edge {
    from_m: f64,
    wet: bool,
}

impl Event<STATE_LEN> for Edge {
    fn value(&self, _: f64, y: &SVector<f64, STATE_LEN>) -> f64 {
        if self.wet { y[0] - self.from_m + EDGE_HYSTERESIS_M } else { self.from_m - y[0] }
    }
}

/// The output row at state `y` under `cmd` in zone `wet`.
fn row(plant: &Plant, t: f64, y: &SVector<f64, STATE_LEN>, cmd: &Commands, wet: bool) -> [f64; 10] {
    let inst = plant.instant(y, cmd, wet);
    let (mut omega, mut slip, mut torque, mut n) = (0.0, 0.0, 0.0, 0.0);
    for g in 0..GROUPS {
        if plant.driven[g] {
            omega += y[2 + g];
            slip += inst.slip_m_s[g];
            torque += inst.torque_nm[g];
            n += 1.0;
        }
    }
    [t, y[0], y[1], omega / n, slip / n, inst.press_force_n, torque / n, y[6], inst.electrical_power_w, y[12]]
}

/// W_m + W_p − (ΔT + ΔV + D) at `y` [J], and the terms.
fn audit_terms(plant: &Plant, y0: &SVector<f64, STATE_LEN>, y: &SVector<f64, STATE_LEN>) -> ClimbAudit {
    let kinetic = plant.kinetic_energy_j(y) - plant.kinetic_energy_j(y0);
    let gravity = plant.gravity_energy_j(y) - plant.gravity_energy_j(y0);
    let spring = plant.spring_energy_j(y) - plant.spring_energy_j(y0);
    let residual = y[7] + y[8] - (kinetic + gravity + spring + y[9] + y[10] + y[11]);
    ClimbAudit {
        motor_work_j: y[7],
        press_work_j: y[8],
        kinetic_j: kinetic,
        gravity_j: gravity,
        spring_j: spring,
        slip_j: y[9],
        rolling_j: y[10],
        damping_j: y[11],
        residual_j: residual,
        max_abs_residual_j: residual.abs(),
        max_relative_residual: 0.0,
    }
}

/// Simulates `scenario` on `vehicle` (which must have a `[wall_press]`: the loader checks it),
/// sampling every `sample_dt_s` (the scenario's if `None`).
///
/// ```
/// use modyn::input::{builtin, climb_scenario};
/// let robot = builtin::articulated_inspection();
/// let s = climb_scenario::parse(&builtin::climb("scenarios/climb-vertical-feedback.toml"), &robot).unwrap();
/// let run = modyn::sim::climb::simulate(&robot, &s, Some(0.5)).unwrap();
/// assert!(run.summary.climbed_m > 1.0);
/// assert!(run.summary.energy_audit.max_relative_residual < 1e-5);
/// ```
pub fn simulate(vehicle: &Vehicle, scenario: &ClimbScenario, sample_dt_s: Option<f64>) -> Result<ClimbRun, ClimbError> {
    let plant = Plant::new(vehicle, scenario);
    let dt = sample_dt_s.unwrap_or(scenario.sample_dt_s);
    let t_end = scenario.t_end_s;
    let grid = SampleGrid::new(dt);
    let mut rows: Vec<[f64; 10]> = Vec::with_capacity(sample_capacity(t_end, dt)?);
    let controller = &scenario.controller;
    let mut state = ControllerState::new(&plant, controller);
    let y0 = SVector::<f64, STATE_LEN>::zeros();
    let mut y = y0;
    let mut wet = plant.is_wet(0.0);
    let from_m = plant.wet.map_or(f64::INFINITY, |(from, _)| from);
    let mut method = Rosenbrock::new(scenario.tolerances);
    let mut stats = Stats::default();
    let period = 1.0 / controller.sample_rate_hz;
    let (mut peak_force, mut peak_torque, mut max_residual) = (0.0f64, 0.0f64, 0.0f64);
    let mut next_sample = 0usize;
    let started = Clock::now();
    let mut t = 0.0;
    let mut k = 0u64;
    let mut cmd = Commands::default();
    while t < t_end {
        cmd = state.update(&plant, controller, t, &y);
        let t_next = ((k + 1) as f64 * period).min(t_end);
        if k == 0 {
            let r = row(&plant, 0.0, &y, &cmd, wet);
            peak_force = peak_force.max(r[5]);
            peak_torque = peak_torque.max(r[6]);
            rows.push(r);
            next_sample = 1;
        }
        loop {
            let mut ode = ClimbOde { plant: &plant, commands: cmd, wet };
            let (zone, plant_ref) = (wet, &plant);
            let mut observe = |step: &dyn DenseOutput<STATE_LEN>| {
                while grid.time(next_sample) <= step.t1() && grid.time(next_sample) <= t_end {
                    let ts = grid.time(next_sample);
                    let ys = step.eval(ts);
                    let r = row(plant_ref, ts, &ys, &cmd, zone);
                    peak_force = peak_force.max(r[5]);
                    peak_torque = peak_torque.max(r[6]);
                    max_residual = max_residual.max(audit_terms(plant_ref, &y0, &ys).residual_j.abs());
                    rows.push(r);
                    next_sample += 1;
                }
            };
            let (ending, s) = method.integrate(&mut ode, t, y, t_next, &Edge { from_m, wet }, &mut observe)?;
            stats += s;
            match ending {
                Ending::End { y: y1 } => {
                    y = y1;
                    break;
                }
                Ending::Event { t: te, y: ye } => {
                    (t, y, wet) = (te, ye, !wet);
                    if te >= t_next {
                        break;
                    }
                }
            }
        }
        let r = row(&plant, t_next, &y, &cmd, wet);
        peak_force = peak_force.max(r[5]);
        peak_torque = peak_torque.max(r[6]);
        t = t_next;
        k += 1;
    }
    if rows.last().is_some_and(|r| r[0] < t_end) {
        let r = row(&plant, t_end, &y, &cmd, wet);
        rows.push(r);
    }
    let wall_time_s = started.elapsed().as_secs_f64();
    if rows.iter().any(|r| r.iter().any(|x| !x.is_finite())) {
        return Err(ClimbError::Integration(IntegrationError::NonFinite { t_s: t_end }));
    }
    let mut audit = audit_terms(&plant, &y0, &y);
    audit.max_abs_residual_j = max_residual.max(audit.residual_j.abs());
    let scale = [
        audit.motor_work_j,
        audit.press_work_j,
        audit.kinetic_j,
        audit.gravity_j,
        audit.spring_j,
        audit.slip_j,
        audit.rolling_j,
        audit.damping_j,
    ]
    .iter()
    .fold(0.0f64, |m, x| m.max(x.abs()));
    audit.max_relative_residual = if scale > 0.0 { audit.max_abs_residual_j / scale } else { 0.0 };
    let climbed = y[0];
    let summary = ClimbSummary {
        climbed_m: climbed,
        slip_distance_m: y[13],
        electrical_energy_j: y[12],
        energy_per_metre_j_m: if climbed > 0.0 { y[12] / climbed } else { f64::INFINITY },
        peak_normal_force_n: peak_force,
        peak_wheel_torque_nm: peak_torque,
        final_speed_m_s: y[1],
        energy_audit: audit,
    };
    Ok(ClimbRun { rows, summary, stats, jacobian_evaluations: method.jacobian_evaluations, wall_time_s })
}
