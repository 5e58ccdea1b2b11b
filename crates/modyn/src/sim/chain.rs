//! Forward simulation of a serial chain: M(q) q̈ + C(q, q̇) q̇ + g(q) = τ(t) − b q̇, with the
//! work of the inputs integrated in the same ODE, so that T + V − W stays constant.
//! The scenario's file format is `input::scenario`.
//!
//! The integrators work on fixed-size states (no allocation in the loop), so the simulator is
//! instantiated for chains of 1 to [`MAX_MODULES`] modules.

use std::time::Instant;

use nalgebra::SVector;

use super::inputs::Program;
use super::integrator::{
    DenseOutput, Ending, IntegrationError, Integrator, Method, NoEvent, OdeSystem, Solver, Tolerances,
};
use super::run::Run;
use crate::dynamics::chain::{Workspace, forward, kinetic_energy, potential_energy};
use crate::math::sampling::{SampleGrid, SamplingError, sample_capacity};
use crate::model::ChainModel;

/// The longest chain [`simulate`] takes.
pub const MAX_MODULES: usize = 12;

/// A validated chain scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainScenario {
    /// Name (file stem unless given).
    pub name: String,
    /// Initial positions [m | rad], one per module.
    pub position: Vec<f64>,
    /// Initial velocities [m/s | rad/s].
    pub velocity: Vec<f64>,
    /// Force or torque programs [N | N·m].
    pub force: Vec<Program>,
    /// Viscous damping [N·s/m | N·m·s/rad].
    pub damping: Vec<f64>,
    /// End time [s].
    pub t_end_s: f64,
    /// Tolerances.
    pub tolerances: Tolerances,
    /// Method.
    pub method: Method,
    /// Output spacing [s].
    pub sample_dt_s: f64,
}

/// The simulation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChainSimError {
    /// The sample spacing does not fit the run.
    #[error(transparent)]
    Sampling(#[from] SamplingError),
    /// The integrator failed.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
    /// The mass matrix lost positive definiteness along the motion.
    #[error("the mass matrix is not positive definite at t = {time_s} s: the model is unphysical there")]
    Singular {
        /// Time [s].
        time_s: f64,
    },
    /// A module left its travel (`travel_m` / `travel_deg`): the simulated arm would pass
    /// through its end stop, which the model does not have.
    #[error(
        "at t = {} s {problem}; the model has no end stops, so the motion past them is not simulated: \
         change the scenario's inputs or the module's travel",
        crate::math::units::shortest(*time_s)
    )]
    OutOfTravel {
        /// First sample outside [s].
        time_s: f64,
        /// Which module, where (`ChainModule::travel_problem`).
        problem: String,
    },
}

/// The ODE y = [q, q̇, W] (length S = 2n + 1).
struct ChainOde<'a> {
    model: &'a ChainModel,
    ws: Workspace<f64>,
    scenario: &'a ChainScenario,
    n: usize,
    q: Vec<f64>,
    qd: Vec<f64>,
    tau: Vec<f64>,
    failed_at: Option<f64>,
}

impl<const S: usize> OdeSystem<S> for ChainOde<'_> {
    fn rhs(&mut self, t: f64, y: &SVector<f64, S>) -> SVector<f64, S> {
        let n = self.n;
        let mut dy = SVector::<f64, S>::zeros();
        let mut power = 0.0;
        for i in 0..n {
            self.q[i] = y[i];
            self.qd[i] = y[n + i];
            // τ_i(t) − b_i q̇_i
            self.tau[i] = self.scenario.force[i].value(t) - self.scenario.damping[i] * y[n + i];
            power += self.tau[i] * y[n + i];
            dy[i] = y[n + i];
        }
        match forward(self.model, &mut self.ws, &self.q, &self.qd, &self.tau) {
            Ok(qdd) => {
                for i in 0..n {
                    dy[n + i] = qdd[i];
                }
            }
            Err(_) => {
                self.failed_at.get_or_insert(t);
                dy.fill(f64::NAN); // the integrator rejects the step, then reports NonFinite
            }
        }
        dy[2 * n] = power;
        dy
    }
}

/// The state columns of a chain run: each module's `NAME_pos_{m|rad}`, then its
/// `NAME_vel_{m_s|rad_s}`.
pub fn state_columns(chain: &crate::model::Chain) -> Vec<String> {
    let unit = |m: &crate::model::ChainModule, lin: &str, ang: &str| {
        if m.kind == crate::model::JointKind::Translation { lin.to_string() } else { ang.to_string() }
    };
    let pos = chain.modules.iter().map(|m| format!("{}_pos_{}", m.name, unit(m, "m", "rad")));
    let vel = chain.modules.iter().map(|m| format!("{}_vel_{}", m.name, unit(m, "m_s", "rad_s")));
    pos.chain(vel).collect()
}

/// Simulates `scenario` on `model`, sampling every `sample_dt_s` (the scenario's if `None`).
///
/// ```
/// use modyn::input::{SourceFile, builtin};
/// use modyn::model::ChainModel;
/// let pendulum = builtin::chain("pendulum.toml").unwrap();
/// let text = "[initial.position]\nq = 0.2\n[solver]\nt_end_s = 2.0\nrtol = 1e-10\natol = 1e-12\n";
/// let swing = modyn::input::scenario::parse_chain(&SourceFile::from_text("swing.toml", text), &pendulum).unwrap();
/// let run = modyn::sim::chain::simulate(&ChainModel::compile(&pendulum), &swing, Some(0.1)).unwrap();
/// assert!(run.energy_audit.max_relative_residual < 1e-8); // no input: T + V is constant
/// ```
pub fn simulate(model: &ChainModel, scenario: &ChainScenario, sample_dt_s: Option<f64>) -> Result<Run, ChainSimError> {
    macro_rules! dispatch {
        ($($n:literal => $s:literal),*) => {
            match model.dof() {
                $($n => run::<$s>(model, scenario, sample_dt_s),)*
                n => panic!("simulate takes 1 to {MAX_MODULES} modules, got {n} (checked when the scenario is read)"),
            }
        };
    }
    dispatch!(1 => 3, 2 => 5, 3 => 7, 4 => 9, 5 => 11, 6 => 13, 7 => 15, 8 => 17, 9 => 19, 10 => 21, 11 => 23, 12 => 25)
}

fn run<const S: usize>(
    model: &ChainModel,
    scenario: &ChainScenario,
    sample_dt_s: Option<f64>,
) -> Result<Run, ChainSimError> {
    let n = model.dof();
    let dt = sample_dt_s.unwrap_or(scenario.sample_dt_s);
    let mut y0 = SVector::<f64, S>::zeros();
    for i in 0..n {
        y0[i] = scenario.position[i];
        y0[n + i] = scenario.velocity[i];
    }
    let mut ode = ChainOde {
        model,
        ws: Workspace::new(model),
        scenario,
        n,
        q: vec![0.0; n],
        qd: vec![0.0; n],
        tau: vec![0.0; n],
        failed_at: None,
    };
    let mut energy_ws = Workspace::new(model);
    let capacity = sample_capacity(scenario.t_end_s, dt)?;
    let mut out = Run::with_columns(state_columns(model.chain()), capacity, true);
    // samples go into buffers sized up front: nothing allocates while integrating
    let mut record = |out: &mut Run, t: f64, y: &SVector<f64, S>| {
        let (q, qd) = (&y.as_slice()[..n], &y.as_slice()[n..2 * n]);
        let (kinetic, potential) = (kinetic_energy(model, &mut energy_ws, q, qd), potential_energy(model, q));
        out.push(t, &y.as_slice()[..2 * n], kinetic, potential, y[2 * n]);
    };
    record(&mut out, 0.0, &y0);
    let mut breaks: Vec<f64> =
        scenario.force.iter().flat_map(|p| p.breakpoints()).filter(|&b| b > 0.0 && b < scenario.t_end_s).collect();
    breaks.push(scenario.t_end_s);
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    let mut solver = Solver { method: scenario.method, tolerances: scenario.tolerances };
    let (mut t0, mut y, mut next) = (0.0, y0, 1usize);
    let grid = SampleGrid::new(dt);
    let started = Instant::now();
    for &t1 in &breaks {
        let result = solver.integrate(&mut ode, t0, y, t1, &NoEvent, |step: &dyn DenseOutput<S>| {
            while grid.time(next) <= step.t1() {
                let t = grid.time(next);
                record(&mut out, t, &step.eval(t));
                next += 1;
            }
        });
        let (ending, stats) = match (result, ode.failed_at) {
            (_, Some(time_s)) => return Err(ChainSimError::Singular { time_s }),
            (r, None) => r?,
        };
        out.stats += stats;
        let Ending::End { y: y1 } = ending else { unreachable!("no event is set") };
        (t0, y) = (t1, y1);
    }
    if out.t_s.last().is_some_and(|&t| t < scenario.t_end_s) {
        record(&mut out, scenario.t_end_s, &y);
    }
    out.wall_time_s = started.elapsed().as_secs_f64();
    // the travel, checked at the samples (the dense output between them is not searched)
    for (i, module) in model.chain().modules.iter().enumerate().filter(|(_, m)| m.travel.is_some()) {
        for k in 0..out.len() {
            let q = out.row(k)[i];
            if let Some(problem) = module.travel_problem(q, q) {
                return Err(ChainSimError::OutOfTravel { time_s: out.t_s[k], problem });
            }
        }
    }
    // energy balance: E = T + V changes by the work W
    out.audit();
    Ok(out)
}
