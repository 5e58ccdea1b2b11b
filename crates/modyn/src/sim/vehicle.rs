//! Simulation of the center-articulated vehicle: the reduced equations (eq 27) with the pose
//! and the input work integrated in the same ODE.
//!
//! State y = [φ_b, θ, φ̇_b, θ̇, x_b, y_b, ψ_b, W] with
//!   η̈ = M̄(θ)⁻¹ (Γ̄(t, η̇) − C̄ η̇)          (eq 27, body-speed route of dynamics::vehicle)
//!   ẋ_b = r φ̇_b cos ψ_b, ẏ_b = r φ̇_b sin ψ_b  (eqs 1, 18)
//!   ψ̇_b = eq 10
//!   Ẇ = Γ̄ · η̇                                (work of the inputs and the damping)
//! so that E(t) − E(0) − W(t) = 0 along an exact solution: the energy audit.

use std::time::Instant;

use nalgebra::{SVector, Vector2};

use super::integrator::{DenseOutput, Ending, Event, IntegrationError, Integrator, OdeSystem, Solver, Stats};
use super::run::Run;
use super::scenario::Scenario;
use crate::dynamics::vehicle::BodySpeeds;
use crate::math::sampling::{SampleGrid, SamplingError, sample_capacity};
use crate::model::{SINGULARITY_MARGIN, Vehicle};

/// Length of the simulation state.
pub const STATE_LEN: usize = 8;

/// The simulator's ODE (public for benchmarks): the vehicle's compiled body-speed rows and the
/// scenario's inputs.
pub struct VehicleOde {
    kernel: BodySpeeds,
    radius_m: f64,
    /// A copy, next to the kernel's constants.
    inputs: super::scenario::Inputs,
}

impl VehicleOde {
    /// The ODE of `vehicle` driven by `inputs`.
    pub fn new(vehicle: &Vehicle, inputs: &super::scenario::Inputs) -> VehicleOde {
        VehicleOde { kernel: BodySpeeds::new(vehicle), radius_m: vehicle.wheels.radius_m, inputs: *inputs }
    }
}

impl OdeSystem<STATE_LEN> for VehicleOde {
    #[inline(always)]
    fn rhs(&mut self, t: f64, y: &SVector<f64, STATE_LEN>) -> SVector<f64, STATE_LEN> {
        let eta_dot = Vector2::new(y[2], y[3]);
        let force = Vector2::from(self.inputs.generalized_force(t, y[2], y[3]));
        let (eta_ddot, yaw_rate) = self.kernel.accelerations(y[1], &eta_dot, &force);
        let v = self.radius_m * y[2];
        let (s, c) = crate::math::trig::sin_cos(y[6]);
        SVector::from([y[2], y[3], eta_ddot[0], eta_ddot[1], v * c, v * s, yaw_rate, force.dot(&eta_dot)])
    }
}

/// Stops the integration before L2 + L1 cos θ reaches zero.
struct SingularityEvent<'a> {
    vehicle: &'a Vehicle,
    side: f64,
}

impl Event<STATE_LEN> for SingularityEvent<'_> {
    fn value(&self, _: f64, y: &SVector<f64, STATE_LEN>) -> f64 {
        let v = self.vehicle;
        self.side * v.singularity_distance_m(y[1]) / (v.l1() + v.l2()) - SINGULARITY_MARGIN
    }
}

/// The run's state columns: y without the work, which is the run's `input_work_j`.
pub const STATE_COLUMNS: [&str; 7] =
    ["phi_b_rad", "theta_rad", "phi_b_dot_rad_s", "theta_dot_rad_s", "x_m", "y_m", "psi_rad"];

/// The trailer's axle centre at each sample of `run` (eq 5) [m].
pub fn trailer_path(vehicle: &Vehicle, run: &Run) -> Vec<[f64; 2]> {
    let (x, y, psi, theta) = (run.column("x_m"), run.column("y_m"), run.column("psi_rad"), run.column("theta_rad"));
    (0..run.len())
        .map(|k| {
            let q = SVector::from([x[k], y[k], psi[k], theta[k], 0.0, 0.0]);
            crate::dynamics::vehicle::trailer_position(vehicle, &q)
        })
        .collect()
}

/// Appends the sample of state `y` at `t`: its columns, ½ η̇ᵀ M̄ η̇ and the work.
fn record(run: &mut Run, vehicle: &Vehicle, t: f64, y: &SVector<f64, STATE_LEN>) {
    let eta_dot = Vector2::new(y[2], y[3]);
    let kinetic = crate::dynamics::vehicle::reduced_kinetic_energy(vehicle, y[1], &eta_dot);
    run.push(t, &y.as_slice()[..7], kinetic, 0.0, y[7]);
}

/// The simulation could not be completed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The motion reached L2 + L1 cos θ → 0, where the reduced model breaks down.
    #[error(
        "the motion reached a singular configuration at t = {time_s:.6} s, θ = {theta_deg:.4}°: \
         L2 + L1 cos θ → 0 there, so the no-slip constraints cannot hold (eq 10 divides by it)"
    )]
    Singular {
        /// Time [s].
        time_s: f64,
        /// θ [deg].
        theta_deg: f64,
    },
    /// The sample spacing does not fit the run.
    #[error(transparent)]
    Sampling(#[from] SamplingError),
    /// The integrator failed.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
}

/// Simulates `scenario` on `vehicle`, sampling every `sample_dt_s` (the scenario's if `None`).
///
/// ```
/// use modyn::input::builtin;
/// let robot = builtin::articulated_inspection();
/// let run = modyn::sim::vehicle::simulate(&robot, &builtin::case(2, &robot), Some(1.0)).unwrap();
/// assert_eq!(run.t_s.last(), Some(&20.0));
/// assert!(run.energy_audit.max_relative_residual < 1e-6); // E − E(0) − W stays at round-off
/// ```
pub fn simulate(vehicle: &Vehicle, scenario: &Scenario, sample_dt_s: Option<f64>) -> Result<Run, SimError> {
    let dt = sample_dt_s.unwrap_or(scenario.sample_dt_s);
    let t_end = scenario.t_end_s;
    let init = &scenario.initial;
    let mut y = SVector::from([
        init.phi_b_rad,
        init.theta_rad,
        init.phi_b_dot_rad_s,
        init.theta_dot_rad_s,
        init.x_m,
        init.y_m,
        init.psi_rad,
        0.0,
    ]);
    let columns = STATE_COLUMNS.map(String::from).to_vec();
    let mut run = Run::with_columns(columns, sample_capacity(t_end, dt)?, false);
    record(&mut run, vehicle, 0.0, &y);
    // pieces between the inputs' discontinuities, so that no step straddles one
    let mut breaks: Vec<f64> = [scenario.inputs.wheel_torque_nm, scenario.inputs.joint_torque_nm]
        .iter()
        .flat_map(|p| p.breakpoints())
        .filter(|&b| b > 0.0 && b < t_end)
        .collect();
    breaks.push(t_end);
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    let event = SingularityEvent { vehicle, side: vehicle.singularity_distance_m(init.theta_rad).signum() };
    let mut ode = VehicleOde::new(vehicle, &scenario.inputs);
    let mut integrator = Solver { method: scenario.method, tolerances: scenario.tolerances };
    let mut stats = Stats::default();
    let mut next_sample = 1usize;
    let grid = SampleGrid::new(dt);
    let mut t0 = 0.0;
    let started = Instant::now();
    let mut wall = 0.0;
    for &t1 in &breaks {
        let (ending, piece_stats) =
            integrator.integrate(&mut ode, t0, y, t1, &event, |step: &dyn DenseOutput<STATE_LEN>| {
                while grid.time(next_sample) <= step.t1() {
                    let t = grid.time(next_sample);
                    record(&mut run, vehicle, t, &step.eval(t));
                    next_sample += 1;
                }
            })?;
        stats += piece_stats;
        match ending {
            Ending::End { y: y1 } => y = y1,
            Ending::Event { t, y: ye } => {
                return Err(SimError::Singular { time_s: t, theta_deg: ye[1].to_degrees() });
            }
        }
        t0 = t1;
        wall = started.elapsed().as_secs_f64();
    }
    if run.t_s.last().is_some_and(|&t| t < t_end) {
        record(&mut run, vehicle, t_end, &y);
    }
    if run.first_non_finite().is_some() || run.kinetic_energy_j.iter().any(|e| !e.is_finite()) {
        return Err(SimError::Integration(IntegrationError::NonFinite { t_s: t_end }));
    }
    (run.stats, run.wall_time_s) = (stats, wall);
    run.audit();
    Ok(run)
}
