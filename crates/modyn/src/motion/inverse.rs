//! Inverse dynamics along a task: the generalized forces a serial chain's drives must supply
//! to follow a [`Task`], the mechanical power and work of each drive, and an energy audit.
//!
//! This lives in `sim`, not `dynamics`, because it is the time-domain counterpart of the vehicle
//! simulator: it takes a task (a time program read from a file, like a scenario) and returns a
//! sampled run with per-module totals and an energy audit, like [`crate::sim::vehicle::Run`].
//! `dynamics` stays what it is — state in, quantity out (here one RNEA per time), with no notion
//! of time, files or sampling.
//!
//! **Samples.** t = 0, dt, 2 dt, … while below `duration_s`, then `duration_s` itself. At each
//! sample: q, q̇, q̈ from the task's closed forms, τ = RNEA(q, q̇, q̈) [N | N·m] and P_i = τ_i q̇_i
//! [W]. Where q̈ jumps (a trapezoid's corners), a sample shows the value just after the jump.
//!
//! **Totals.** Work ∫ P dt, positive work ∫ max(P, 0) dt and ∫ τ² dt (for the RMS) are not
//! taken from the samples (the trapezoid rule would be only first-order accurate across the
//! jumps in τ): the time axis is cut at every sample and at every breakpoint of every law, so
//! that q(t) is a polynomial on each piece and τ(t), P(t) are smooth (analytic) there; pieces
//! longer than `duration_s / MIN_PIECES` are split evenly; each piece is integrated with the
//! 6-point Gauss–Lobatto rule (exact for polynomials of degree 9), evaluating the piece's own
//! closed form at its ends (one-sided limits). For the positive work the piece is also cut where
//! P changes sign: where τ does (found by regula falsi between two nodes of opposite sign) when
//! q̇ keeps one sign on the piece, as it does during every move — τ is seen by the nodes even
//! where q̇ = 0 at a move's start — and where P does otherwise. The totals are exact to
//! rounding on the shipped tasks: changing the sample spacing from 0.0037 s to 1 s, which
//! changes every piece, changes them by less than 1e-12 relative, and Σ work = ΔT + ΔV holds
//! to ~1e-13 (`tests/inverse.rs`). Not seen: two sign changes of τ between neighbouring nodes
//! (a wiggle faster than a tenth of a piece).
//!
//! **Peaks** (|τ|, |q̇|, |P|) are the largest values at the samples and the quadrature nodes —
//! which include both one-sided limits at every breakpoint — refined by a golden-section
//! search between the best node's neighbours, on the closed form of its piece. The result is a
//! value the function takes (never an extrapolation), to rounding for a smooth maximum or one
//! at a breakpoint; it can miss a higher maximum elsewhere only if that one falls between
//! nodes in a piece where the nodes saw lower values.
//!
//! Allocation: the outputs are sized once; the loop over samples and pieces allocates nothing.

use crate::dynamics::chain::{Workspace, kinetic_energy, potential_energy, rnea};
use crate::math::quadrature::{Node, integral, lobatto6, root_mean_square};
use crate::math::roots::illinois;
use crate::model::{Chain, ChainModel, JointKind};
use crate::symbolic::tape::{InverseTape, LANES};

use super::laws::{Task, TaskProfile};
use crate::math::energy_audit::EnergyAudit;
use crate::math::sampling::{SampleGrid, SamplingError, sample_capacity};

/// Quadrature pieces are at most `duration_s / MIN_PIECES` long.
pub const MIN_PIECES: usize = 200;

/// One module's time series (one value per sample) and totals.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ModuleRun {
    /// The module's name.
    pub name: String,
    /// Rotation or translation (which fixes the units below).
    pub kind: JointKind,
    /// q [m | rad].
    pub position: Vec<f64>,
    /// q̇ [m/s | rad/s].
    pub velocity: Vec<f64>,
    /// q̈ [m/s² | rad/s²].
    pub acceleration: Vec<f64>,
    /// Generalized force τ: the drive's force [N] or torque [N·m].
    pub force: Vec<f64>,
    /// Mechanical power τ q̇ [W].
    pub power: Vec<f64>,
    /// The load at the nodes the totals are integrated over: every integral of a function of
    /// (τ, q̇, q̈) along the task — the work, the RMS force, a motor's RMS torque through its
    /// transmission — is Σ weight · f at these nodes, exact for such functions on the task's
    /// pieces (which are cut where this module's power changes sign). Not serialized: the
    /// totals are, and the nodes are an integration detail.
    #[serde(skip)]
    pub quadrature: Vec<LoadNode>,
    /// Totals over the task.
    pub summary: ModuleSummary,
}

/// A drive's load at one quadrature node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadNode {
    /// Time and weight.
    pub node: Node,
    /// τ [N | N·m].
    pub force: f64,
    /// q̇ [m/s | rad/s].
    pub speed: f64,
    /// q̈ [m/s² | rad/s²].
    pub acceleration: f64,
}

impl Default for LoadNode {
    fn default() -> Self {
        LoadNode { node: Node { t_s: 0.0, weight_s: 0.0 }, force: 0.0, speed: 0.0, acceleration: 0.0 }
    }
}

impl LoadNode {
    /// τ q̇ [W].
    pub fn power_w(&self) -> f64 {
        self.force * self.speed
    }
}

/// One module's totals over the task.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct ModuleSummary {
    /// max |τ| [N | N·m].
    pub peak_abs_force: f64,
    /// √(∫ τ² dt / duration) [N | N·m].
    pub rms_force: f64,
    /// max |q̇| [m/s | rad/s].
    pub peak_abs_speed: f64,
    /// max |τ q̇| [W].
    pub peak_abs_power_w: f64,
    /// ∫ max(τ q̇, 0) dt: what the drive must deliver if it cannot recover energy [J].
    pub positive_work_j: f64,
    /// ∫ τ q̇ dt [J].
    pub net_work_j: f64,
}

/// The energy balance of a task: the drives' total work equals the change in kinetic plus
/// potential energy, at the end and (the audit) all along.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EnergyBalance {
    /// T at t = 0 [J].
    pub kinetic_start_j: f64,
    /// T at the end [J].
    pub kinetic_end_j: f64,
    /// V at t = 0 (dynamics::chain::potential_energy's reference) [J].
    pub potential_start_j: f64,
    /// V at the end [J].
    pub potential_end_j: f64,
    /// Σ_i ∫ τ_i q̇_i dt [J].
    pub net_work_j: f64,
    /// Σ work − (ΔT + ΔV) at the end [J].
    pub residual_j: f64,
    /// max over the samples of |T + V − (T + V)(0) − W(t)|, against the total positive work.
    #[serde(flatten)]
    pub audit: EnergyAudit,
}

/// Inverse dynamics of a chain along a task, sampled.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct InverseRun {
    /// Sample spacing [s].
    pub sample_dt_s: f64,
    /// Sample times [s].
    pub t_s: Vec<f64>,
    /// One entry per module, base first.
    pub modules: Vec<ModuleRun>,
    /// The energy balance and its audit.
    pub energy: EnergyBalance,
    /// Number of quadrature pieces the totals were integrated over.
    pub quadrature_pieces: usize,
}

/// Inverse dynamics could not be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InverseError {
    /// The sample spacing is not a positive number.
    #[error(transparent)]
    Sampling(#[from] SamplingError),
    /// The task was loaded for another chain.
    #[error("task `{task}` is for modules {task_modules:?}, but the chain `{chain}` has {chain_modules:?}")]
    WrongChain {
        /// The task's name.
        task: String,
        /// Its modules.
        task_modules: Vec<String>,
        /// The chain's name.
        chain: String,
        /// Its modules.
        chain_modules: Vec<String>,
    },
    /// A module's motion leaves its travel.
    #[error("task `{task}`: {problem}")]
    OutOfTravel {
        /// The task's name.
        task: String,
        /// Which module, and how far.
        problem: String,
    },
}

/// The state, the forces and the power at one time, for one chain; allocates nothing per call.
pub(super) struct Evaluator<'a> {
    task: &'a Task,
    model: &'a ChainModel,
    ws: Workspace,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
}

impl<'a> Evaluator<'a> {
    /// An evaluator of `task` on `model` (the task's modules are the model's).
    pub fn new(task: &'a Task, model: &'a ChainModel) -> Evaluator<'a> {
        let n = model.dof();
        Evaluator { task, model, ws: Workspace::new(model), q: vec![0.0; n], qd: vec![0.0; n], qdd: vec![0.0; n] }
    }

    /// Evaluates at `t` with the closed forms that hold at `probe`; τ is in `self.ws.tau`.
    fn at(&mut self, t: f64, probe: f64) {
        self.task.state_on_piece(t, probe, &mut self.q, &mut self.qd, &mut self.qdd);
        rnea(self.model, &mut self.ws, &self.q, &self.qd, &self.qdd);
    }

    fn power(&self, i: usize) -> f64 {
        self.ws.tau[i] * self.qd[i]
    }

    /// σ τ_i(t), or P_i(t) if σ = 0: positive exactly where P_i is, if q̇_i has the sign σ.
    fn sign_function(&mut self, i: usize, sigma: f64, t: f64, probe: f64) -> f64 {
        self.at(t, probe);
        if sigma == 0.0 { self.power(i) } else { sigma * self.ws.tau[i] }
    }

    /// A zero of g(t) = σ τ_i(t) (σ = ±1), or of P_i(t) if σ = 0, in [a, b], where g(a) = ga
    /// and g(b) = gb have opposite signs, to about 1e-13 of the bracket.
    fn sign_root(&mut self, i: usize, sigma: f64, bracket: [f64; 2], values: [f64; 2], probe: f64) -> f64 {
        let tol = 1e-13 * (bracket[1] - bracket[0]);
        illinois(|t| self.sign_function(i, sigma, t, probe), bracket, values, tol)
    }

    /// Module i's load at `node` (closed forms of `probe`'s piece).
    fn load_at(&mut self, i: usize, node: Node, probe: f64) -> LoadNode {
        self.at(node.t_s, probe);
        LoadNode { node, force: self.ws.tau[i], speed: self.qd[i], acceleration: self.qdd[i] }
    }
}

/// One module's load at the nodes of a piece.
#[derive(Debug, Clone, Copy, Default)]
struct NodeValues {
    values: [LoadNode; 6],
}

/// The quantities whose peaks are tracked.
#[derive(Debug, Clone, Copy)]
enum Quantity {
    Force,
    Speed,
    Power,
}

impl Evaluator<'_> {
    /// |quantity| of module i at t (closed forms of `probe`'s piece).
    fn magnitude(&mut self, quantity: Quantity, i: usize, t: f64, probe: f64) -> f64 {
        self.at(t, probe);
        match quantity {
            Quantity::Force => self.ws.tau[i].abs(),
            Quantity::Speed => self.qd[i].abs(),
            Quantity::Power => self.power(i).abs(),
        }
    }
}

/// The largest |value| seen so far and where to look for a larger one nearby.
#[derive(Debug, Clone, Copy, Default)]
struct Peak {
    value: f64,
    /// The bracket [lo, hi] around the best node, inside one smooth interval (lo = hi: none).
    lo: f64,
    hi: f64,
    probe: f64,
}

impl Peak {
    /// A value at a quadrature node, with the bracket to refine it in; it wins ties, so that
    /// a node replaces a sample at the same time.
    #[inline]
    fn see(&mut self, value: f64, lo: f64, hi: f64, probe: f64) {
        if value.abs() >= self.value {
            *self = Peak { value: value.abs(), lo, hi, probe };
        }
    }

    /// A value at a sample (which a node has not seen only at a breakpoint where q̈ jumps: the
    /// end of the task when a move ends there).
    #[inline]
    fn see_sample(&mut self, value: f64, t: f64) {
        if value.abs() > self.value {
            *self = Peak { value: value.abs(), lo: t, hi: t, probe: t };
        }
    }

    /// Golden-section search for the maximum of |quantity| in the bracket of the best node;
    /// the result is a value the function takes, never an extrapolation.
    fn refined(&self, ev: &mut Evaluator, quantity: Quantity, i: usize) -> f64 {
        const INV_PHI: f64 = 0.618_033_988_749_894_8;
        let (mut a, mut b) = (self.lo, self.hi);
        if b <= a {
            return self.value;
        }
        let mut best = self.value;
        let mut x1 = b - INV_PHI * (b - a);
        let mut x2 = a + INV_PHI * (b - a);
        let mut f1 = ev.magnitude(quantity, i, x1, self.probe);
        let mut f2 = ev.magnitude(quantity, i, x2, self.probe);
        for _ in 0..60 {
            best = best.max(f1).max(f2);
            if f1 >= f2 {
                b = x2;
                (x2, f2) = (x1, f1);
                x1 = b - INV_PHI * (b - a);
                f1 = ev.magnitude(quantity, i, x1, self.probe);
            } else {
                a = x1;
                (x1, f1) = (x2, f2);
                x2 = a + INV_PHI * (b - a);
                f2 = ev.magnitude(quantity, i, x2, self.probe);
            }
            if b - a <= 1e-15 * b.abs().max(1.0) {
                break;
            }
        }
        best.max(f1).max(f2)
    }
}

/// Running totals of one module.
#[derive(Debug, Clone, Copy, Default)]
struct Totals {
    force: Peak,
    speed: Peak,
    power: Peak,
    /// ∫ P dt so far, for the energy audit at the samples [J].
    net_work: f64,
}

impl Totals {
    /// Records the values at a sample t.
    #[inline]
    fn sample(&mut self, force: f64, speed: f64, power: f64, t: f64) {
        self.force.see_sample(force, t);
        self.speed.see_sample(speed, t);
        self.power.see_sample(power, t);
    }

    /// Records the values at a node; a larger maximum may lie in [lo, hi].
    #[inline]
    fn peaks(&mut self, force: f64, speed: f64, power: f64, lo: f64, hi: f64, probe: f64) {
        self.force.see(force, lo, hi, probe);
        self.speed.see(speed, lo, hi, probe);
        self.power.see(power, lo, hi, probe);
    }
}

/// The sample times: 0, dt, … while below `duration` (less a rounding margin), then
/// `duration`.
fn sample_times(duration: f64, dt: f64) -> Result<Vec<f64>, InverseError> {
    let mut times = Vec::with_capacity(sample_capacity(duration, dt)?);
    let below = duration * (1.0 - 1e-12);
    let grid = SampleGrid::new(dt);
    let mut k = 0usize;
    loop {
        let t = grid.time(k);
        if t >= below {
            break;
        }
        times.push(t);
        k += 1;
    }
    times.push(duration);
    Ok(times)
}

/// Refuses a task that was loaded for another chain.
pub(super) fn check_task_fits(chain: &Chain, task: &Task) -> Result<(), InverseError> {
    let names = chain.coordinate_names();
    if task.modules.len() != names.len() || task.modules.iter().zip(&names).any(|(a, b)| a != b) {
        return Err(InverseError::WrongChain {
            task: task.name.clone(),
            task_modules: task.modules.clone(),
            chain: chain.name.clone(),
            chain_modules: names.iter().map(|s| s.to_string()).collect(),
        });
    }
    for (i, module) in chain.modules.iter().enumerate() {
        let (lowest, highest) = match task.motion_of(i) {
            Some(m) => (m.from.min(m.to), m.from.max(m.to)),
            None => (task.initial[i], task.initial[i]),
        };
        if let Some(problem) = module.travel_problem(lowest, highest) {
            return Err(InverseError::OutOfTravel { task: task.name.clone(), problem });
        }
    }
    Ok(())
}

/// The fast path for many evaluations along a task (design search, duty cycles, benchmarks):
/// τ at given times — the closed-form task states, then RNEA compiled for the chain
/// ([`InverseTape`]: the same numbers as [`rnea`], to the bit) over blocks of samples; no
/// totals, no allocation per call. [`inverse`] is the full analysis (totals integrated exactly,
/// peaks refined, energy audit) and costs several evaluations per sample.
pub struct TaskForces {
    task: TaskProfile,
    tape: InverseTape,
}

impl TaskForces {
    /// Buffers for `task` on `chain`; refuses a task loaded for another chain.
    pub fn new(chain: &Chain, task: &Task) -> Result<TaskForces, InverseError> {
        check_task_fits(chain, task)?;
        Ok(TaskForces { task: task.profile(), tape: InverseTape::new(chain) })
    }

    /// τ(t) for each t of `times`, row after row: `tau[k n + i]` is module i's force [N] or
    /// torque [N·m] at `times[k]` (at a time where q̈ jumps, the value just after).
    /// Panics if `tau.len() != times.len() · n`.
    pub fn forces(&mut self, times: &[f64], tau: &mut [f64]) {
        let n = self.tape.dof();
        assert_eq!(
            tau.len(),
            times.len() * n,
            "tau: expected {} values ({} times x {n} modules)",
            times.len() * n,
            times.len()
        );
        for (block, tau_block) in times.chunks(LANES).zip(tau.chunks_mut(LANES * n)) {
            for (lane, &t) in block.iter().enumerate() {
                let tape = &mut self.tape;
                self.task.each_module(t, |i, k| tape.set_coordinate(lane, i, k.q, k.qd, k.qdd));
            }
            self.tape.run(block.len(), tau_block);
        }
    }
}

/// Inverse dynamics of `model` along `task`, sampled every `sample_dt_s` (see the module
/// documentation for what is computed and how accurately).
///
/// ```
/// use modyn::model::ChainModel;
/// let arm = modyn::input::builtin::trttr_demining();
/// let task = modyn::input::task::load("../../tasks/trttr-demining.toml".as_ref(), &arm).unwrap();
/// let run = modyn::motion::inverse::inverse(&ChainModel::compile(&arm), &task, 0.01).unwrap();
/// // the drives' work is the change in energy
/// assert!(run.energy.audit.max_relative_residual < 1e-10);
/// assert!(run.modules[0].summary.peak_abs_force > 0.0);
/// ```
pub fn inverse(model: &ChainModel, task: &Task, sample_dt_s: f64) -> Result<InverseRun, InverseError> {
    let chain = model.chain();
    check_task_fits(chain, task)?;
    let times = sample_times(task.duration_s, sample_dt_s)?;
    let breakpoints = task.breakpoints();
    let (n, samples) = (chain.dof(), times.len());
    let mut modules: Vec<ModuleRun> = chain
        .modules
        .iter()
        .map(|m| ModuleRun {
            name: m.name.clone(),
            kind: m.kind,
            position: Vec::with_capacity(samples),
            velocity: Vec::with_capacity(samples),
            acceleration: Vec::with_capacity(samples),
            force: Vec::with_capacity(samples),
            power: Vec::with_capacity(samples),
            quadrature: Vec::with_capacity(6 * (samples + breakpoints.len() + MIN_PIECES)),
            summary: ModuleSummary::default(),
        })
        .collect();
    let mut totals = vec![Totals::default(); n];
    let mut nodes = vec![NodeValues::default(); n];
    let mut roots: Vec<f64> = Vec::with_capacity(8);
    let mut ev = Evaluator::new(task, model);
    let h_max = task.duration_s / MIN_PIECES as f64;
    let mut pieces = 0usize;
    let mut next_bp = 0usize; // first breakpoint not yet passed
    let mut energy_start = 0.0;
    let (mut kinetic_start, mut potential_start) = (0.0, 0.0);
    let (mut kinetic_end, mut potential_end) = (0.0, 0.0);
    let mut max_residual = 0.0f64;

    for (k, &t) in times.iter().enumerate() {
        // the sample
        ev.at(t, t);
        for (i, m) in modules.iter_mut().enumerate() {
            let (tau, qd) = (ev.ws.tau[i], ev.qd[i]);
            m.position.push(ev.q[i]);
            m.velocity.push(qd);
            m.acceleration.push(ev.qdd[i]);
            m.force.push(tau);
            let p = tau * qd + 0.0; // + 0.0: no −0 in the output
            m.power.push(p);
            totals[i].sample(tau, qd, p, t);
        }
        let kinetic = kinetic_energy(model, &mut ev.ws, &ev.q, &ev.qd);
        let potential = potential_energy(model, &ev.q);
        let work: f64 = totals.iter().map(|s| s.net_work).sum();
        if k == 0 {
            (kinetic_start, potential_start, energy_start) = (kinetic, potential, kinetic + potential);
        }
        (kinetic_end, potential_end) = (kinetic, potential);
        max_residual = max_residual.max((kinetic + potential - energy_start - work).abs());
        let Some(&t_next) = times.get(k + 1) else { break };

        // the totals over [t, t_next], cut at the breakpoints inside
        for_each_piece([t, t_next], &breakpoints, &mut next_bp, h_max, |piece| {
            integrate_piece(&mut ev, &mut totals, &mut modules, &mut nodes, &mut roots, piece);
            pieces += 1;
        });
    }

    let duration = task.duration_s;
    let mut positive_total = 0.0;
    for (i, (m, s)) in modules.iter_mut().zip(&totals).enumerate() {
        let nodes = &m.quadrature;
        let positive_work_j = integral(nodes.iter().map(|n| (n.node.weight_s, n.power_w().max(0.0))));
        m.summary = ModuleSummary {
            peak_abs_force: s.force.refined(&mut ev, Quantity::Force, i),
            rms_force: root_mean_square(nodes.iter().map(|n| (n.node.weight_s, n.force)), duration),
            peak_abs_speed: s.speed.refined(&mut ev, Quantity::Speed, i),
            peak_abs_power_w: s.power.refined(&mut ev, Quantity::Power, i),
            positive_work_j,
            net_work_j: integral(nodes.iter().map(|n| (n.node.weight_s, n.power_w()))),
        };
        positive_total += positive_work_j;
    }
    let net_work: f64 = modules.iter().map(|m| m.summary.net_work_j).sum();
    let residual = net_work - (kinetic_end + potential_end - energy_start);
    Ok(InverseRun {
        sample_dt_s,
        t_s: times,
        modules,
        energy: EnergyBalance {
            kinetic_start_j: kinetic_start,
            kinetic_end_j: kinetic_end,
            potential_start_j: potential_start,
            potential_end_j: potential_end,
            net_work_j: net_work,
            residual_j: residual,
            audit: EnergyAudit::from_residual(max_residual, positive_total),
        },
        quadrature_pieces: pieces,
    })
}

/// One piece of the time axis: every law is one closed form on it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Piece {
    /// [c, d], the piece itself [s].
    pub span: [f64; 2],
    /// [a, b], the interval between consecutive samples or breakpoints it was cut from [s].
    pub between: [f64; 2],
    /// The interval between breakpoints that contains it (one closed form holds on it) [s].
    pub smooth: [f64; 2],
}

impl Piece {
    /// A time inside the piece's closed form: the middle of `between`.
    pub fn probe(&self) -> f64 {
        0.5 * (self.between[0] + self.between[1])
    }
}

/// Calls `f` on each piece of [t, t_next] in time order: the interval is cut at the
/// breakpoints inside it (`next_bp`, the first breakpoint not yet passed, advances), and each
/// part is split evenly into pieces no longer than `h_max`.
pub(super) fn for_each_piece(
    [t, t_next]: [f64; 2],
    breakpoints: &[f64],
    next_bp: &mut usize,
    h_max: f64,
    mut f: impl FnMut(Piece),
) {
    while *next_bp < breakpoints.len() && breakpoints[*next_bp] <= t {
        *next_bp += 1;
    }
    let mut a = t;
    loop {
        let b = match breakpoints.get(*next_bp) {
            Some(&bp) if bp < t_next => {
                *next_bp += 1;
                bp
            }
            _ => t_next,
        };
        if b > a {
            let parts = ((b - a) / h_max).ceil().max(1.0) as usize;
            let k = breakpoints.partition_point(|&bp| bp <= a);
            let smooth = [breakpoints[k.saturating_sub(1)], breakpoints.get(k).copied().unwrap_or(b).max(b)];
            for p in 0..parts {
                let c = a + (b - a) * p as f64 / parts as f64;
                let d = if p + 1 == parts { b } else { a + (b - a) * (p + 1) as f64 / parts as f64 };
                f(Piece { span: [c, d], between: [a, b], smooth });
            }
        }
        if b >= t_next {
            return;
        }
        a = b;
    }
}

/// Adds one piece to every module's quadrature (cut where its power changes sign) and peaks.
fn integrate_piece(
    ev: &mut Evaluator,
    totals: &mut [Totals],
    modules: &mut [ModuleRun],
    nodes: &mut [NodeValues],
    roots: &mut Vec<f64>,
    piece: Piece,
) {
    let probe = piece.probe();
    let [c, d] = piece.span;
    // a maximum larger than the best node's lies between that node's neighbours, which are
    // less than half a piece away (the widest gap between nodes is 0.29 of a piece)
    let reach = 0.5 * (d - c);
    let [lo, hi] = piece.smooth;
    let lobatto = lobatto6(c, d);
    for (j, node) in lobatto.iter().enumerate() {
        let t = node.t_s;
        ev.at(t, probe);
        for (i, s) in totals.iter_mut().enumerate() {
            let (tau, qd) = (ev.ws.tau[i], ev.qd[i]);
            s.peaks(tau, qd, tau * qd, (t - reach).max(lo), (t + reach).min(hi), probe);
            nodes[i].values[j] = LoadNode { node: *node, force: tau, speed: qd, acceleration: ev.qdd[i] };
        }
    }
    for i in 0..totals.len() {
        let quadrature = &mut modules[i].quadrature;
        let start = quadrature.len();
        append_split(ev, i, &nodes[i].values, piece, roots, quadrature);
        totals[i].net_work += integral(quadrature[start..].iter().map(|n| (n.node.weight_s, n.power_w())));
    }
}

/// Appends module i's quadrature over `piece` to `quadrature`, given its load at the piece's
/// six Lobatto nodes: those nodes if its power keeps one sign on the piece, else Lobatto nodes
/// on each part between the sign changes (found with `ev`, which evaluates the same chain and
/// task).
pub(super) fn append_split(
    ev: &mut Evaluator,
    i: usize,
    values: &[LoadNode; 6],
    piece: Piece,
    roots: &mut Vec<f64>,
    quadrature: &mut Vec<LoadNode>,
) {
    let probe = piece.probe();
    let [c, d] = piece.span;
    let (p, speed): ([f64; 6], [f64; 6]) =
        (std::array::from_fn(|j| values[j].power_w()), std::array::from_fn(|j| values[j].speed));
    // P = τ q̇ changes sign where τ does if q̇ keeps one sign on the piece (every law does
    // within a move): find τ's zeros then, which the nodes see even where q̇ = 0 at a
    // piece's end (a move starting from rest); otherwise P's.
    let sigma = if speed.iter().all(|&v| v >= 0.0) {
        1.0
    } else if speed.iter().all(|&v| v <= 0.0) {
        -1.0
    } else {
        0.0
    };
    let g: [f64; 6] = std::array::from_fn(|j| if sigma == 0.0 { p[j] } else { sigma * values[j].force });
    // split [c, d] where g changes sign: between two nodes of opposite signs at the zero
    // between them, or at the node(s) where g = 0 between them (at rest, P = 0: no split)
    roots.clear();
    roots.push(c);
    let mut last: Option<usize> = None; // the last node with g ≠ 0
    for j in 0..6 {
        if g[j] == 0.0 || speed.iter().all(|&v| v == 0.0) {
            continue;
        }
        if let Some(l) = last.filter(|&l| (g[l] > 0.0) != (g[j] > 0.0)) {
            let r = if j == l + 1 {
                ev.sign_root(i, sigma, [values[l].node.t_s, values[j].node.t_s], [g[l], g[j]], probe)
            } else {
                values[l + 1].node.t_s
            };
            if r > *roots.last().expect("starts with c") && r < d {
                roots.push(r);
            }
        }
        last = Some(j);
    }
    if roots.len() == 1 {
        // one sign throughout (zeros at nodes at most): the piece's nodes suffice
        quadrature.extend_from_slice(values);
    } else {
        roots.push(d);
        for w in 0..roots.len() - 1 {
            let (a, b) = (roots[w], roots[w + 1]);
            if b > a {
                for node in lobatto6(a, b) {
                    quadrature.push(ev.load_at(i, node, probe));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The result is a `Serialize` struct, as every verb's is (for JSON and, later, Python):
    /// its series and totals, not its quadrature nodes.
    #[test]
    fn the_run_serializes_with_its_series_and_totals() {
        let lift = crate::input::builtin::chain("lift.toml").unwrap();
        let (_, _, text) = crate::input::builtin::TASKS.iter().find(|(p, _, _)| p.ends_with("lift.toml")).unwrap();
        let task = crate::input::task::parse(&crate::input::SourceFile::from_text("lift.toml", *text), &lift).unwrap();
        let run = inverse(&ChainModel::compile(&lift), &task, 0.1).unwrap();
        let v = serde_json::to_value(&run).unwrap();
        assert_eq!(v["modules"][0]["force"].as_array().unwrap().len(), run.t_s.len());
        assert_eq!(v["modules"][0]["summary"]["net_work_j"], serde_json::json!(run.modules[0].summary.net_work_j));
        assert!(v["modules"][0].get("quadrature").is_none());
        assert!(v["energy"]["max_relative_residual"].is_number());
    }

    #[test]
    fn samples_run_from_zero_to_the_duration() {
        assert_eq!(sample_times(1.0, 0.25).unwrap(), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(sample_times(1.0, 0.3).unwrap(), vec![0.0, 0.3, 0.6, 0.9, 1.0]); // 3 × 0.3 is the decimal 0.9
        let t = sample_times(3.2, 0.01).unwrap();
        assert_eq!((t.len(), t[t.len() - 1]), (321, 3.2));
        assert!(t.windows(2).all(|w| w[1] - w[0] > 0.009));
        assert_eq!(sample_times(0.5, 2.0).unwrap(), vec![0.0, 0.5]);
        assert!(matches!(sample_times(1.0, 0.0), Err(InverseError::Sampling(SamplingError::Spacing(_)))));
        assert!(matches!(sample_times(1.0, f64::NAN), Err(InverseError::Sampling(SamplingError::Spacing(_)))));
        assert!(matches!(sample_times(10.0, 1e-6), Err(InverseError::Sampling(SamplingError::TooMany { .. }))));
    }
}
