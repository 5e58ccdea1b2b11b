//! Inverse kinematics of a serial chain: joint positions that put the tool frame at a target
//! position, optionally with one of its axes along a target direction, by damped least squares
//! (Levenberg–Marquardt) from several deterministic starts, within the modules' travel.

use nalgebra::{DMatrix, DVector, Vector3};

use super::forward::cholesky_solve_in_place;
use super::{Workspace, tool_jacobian};
use crate::model::{ChainModel, JointKind};
use crate::samples::SplitMix64;

/// Where the tool frame ([`tool_pose`](super::tool_pose)) should be.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ToolTarget {
    /// The tool frame's origin in the world [m].
    pub position_m: Vector3<f64>,
    /// Optionally, a direction the tool should point along; None: position only.
    pub direction: Option<ToolDirection>,
}

/// A direction fixed in the tool frame and the world direction it should take (e.g. the last
/// joint's axis, pointing down). Neither needs unit length; both must be non-zero.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ToolDirection {
    /// The direction in the tool frame's coordinates.
    pub tool_axis: Vector3<f64>,
    /// The direction it should point along, in world coordinates.
    pub world: Vector3<f64>,
}

/// How hard [`inverse_kinematics`] tries.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkSettings {
    /// Converged when the tool's origin is this close to the target [m].
    pub tolerance_m: f64,
    /// … and, with a direction target, the angle between the directions is at most this [rad].
    pub tolerance_rad: f64,
    /// Iterations (accepted and rejected steps) per start.
    pub max_iterations: usize,
    /// Seeded starts tried after the zero configuration and the travel's midpoints.
    pub seeded_starts: usize,
}

impl Default for IkSettings {
    /// 1e-10 m and 1e-10 rad (well below any machining tolerance, ~1e6 ulps above the
    /// rounding of the forward kinematics), 100 iterations per start, 48 seeded starts. The
    /// starts are what position-and-direction targets need: damped least squares settles in
    /// local minima (r6's 5 constraints on 6 rotations), and from 2000 random reachable targets
    /// on each of trttr-demining, r6 and six-module, with and without the last axis' direction,
    /// 16 seeded starts left 4 of r6's unsolved, 32 left 2, 48 none. They cost only when no start
    /// converges (the first that does is returned): 50 × 100 iterations, a few ms.
    fn default() -> Self {
        IkSettings { tolerance_m: 1e-10, tolerance_rad: 1e-10, max_iterations: 100, seeded_starts: 48 }
    }
}

/// The best joint positions found, and how far their tool pose is from the target.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct IkSolution {
    /// q [rad | m], one per module, within each module's travel; unlimited rotations in (−π, π].
    pub q: Vec<f64>,
    /// |p_target − p_tool(q)| [m].
    pub position_error_m: f64,
    /// The angle between the target direction and the tool axis' direction at q [rad]; None
    /// without a direction target.
    pub direction_error_rad: Option<f64>,
    /// Both errors within the settings' tolerances.
    pub converged: bool,
}

/// Weight of the direction residual against the position residual [m/rad]: one radian of
/// direction error costs as much as one metre of position error (the size of the shipped arms).
const DIRECTION_WEIGHT_M: f64 = 1.0;
/// The Levenberg–Marquardt damping λ [m] (in the units of the Jacobian's entries, m/rad for a
/// rotation's column, 1 for a translation's): it starts at 0.1, divides by 10 after a step that
/// lowers the residual and multiplies by 10 after one that does not (Marquardt 1963), within
/// [1e-6, 1e4]. Its floor keeps Jᵀ J + λ² 1 invertible where J loses rank (a redundant chain, a
/// singular configuration, the direction rows' rank 2) at 1e-12 against J's squared singular
/// values of 1e-2-1; past its ceiling no step helps and the start is abandoned.
const DAMPING_START_M: f64 = 0.1;
const DAMPING_MIN_M: f64 = 1e-6;
const DAMPING_MAX_M: f64 = 1e4;
/// The seed of the seeded starts' splitmix64 stream.
const SEED: u64 = 0x1c_2024;

/// Joint positions that put the tool frame ([`tool_pose`](super::tool_pose)) at `target`, by
/// damped least squares (Levenberg–Marquardt: Wampler, "Manipulator inverse kinematic solutions
/// based on vector formulations and damped least-squares methods", IEEE Trans. SMC 16, 1986;
/// Buss, "Introduction to inverse kinematics with Jacobian transpose, pseudoinverse and damped
/// least squares methods", 2004, § 5).
///
/// The residual is e = [p* − p(q); w (d* − R(q) a)] (w = 1 m/rad, a the tool axis and d* the
/// world direction, both made unit), and A = −∂e/∂q = [J_v; w (J_ω × R a)] from the tool
/// Jacobian ([`tool_jacobian`]). Each step solves (AᵀA + λ² 1) Δq = Aᵀ e and is kept only if
/// it lowers |e|; λ adapts as [`DAMPING_START_M`] says. A module with a travel stays in it: the
/// step is clamped to it, and a joint at a bound that the step would push beyond is held there
/// for the step (its column left out). (A ball screw's unsupported length limits a motion's span,
/// not positions; it does not enter.)
///
/// Starts, in order: the zero configuration and the travels' midpoints (0 without a travel),
/// each clamped into the travel, then `settings.seeded_starts` points drawn uniformly (splitmix64,
/// a fixed seed): in the travel, or in [−π, π) for a rotation and ±|p*| for a translation without
/// one. The first start that converges is returned; if none does, the one with the least
/// residual. Never panics on an unreachable target: it returns the nearest pose found, its
/// residual and `converged: false`. Panics if the target is not finite, a direction is zero,
/// or the chain has no modules.
///
/// ```
/// use modyn::dynamics::chain::{IkSettings, ToolTarget, Workspace, inverse_kinematics};
/// use modyn::model::ChainModel;
/// let arm = ChainModel::compile(&modyn::input::builtin::chain("planar-2link.toml").unwrap());
/// let mut ws = Workspace::new(&arm);
/// // the elbow (the last joint's frame) 1 m from the shoulder, at 45°
/// let r = 0.5_f64.sqrt();
/// let target = ToolTarget { position_m: nalgebra::Vector3::new(r, r, 0.0), direction: None };
/// let ik = inverse_kinematics(&arm, &mut ws, &target, &IkSettings::default());
/// assert!(ik.converged && ik.position_error_m < 1e-10);
/// assert!((ik.q[0] - std::f64::consts::FRAC_PI_4).abs() < 1e-9);
/// ```
pub fn inverse_kinematics(
    model: &ChainModel,
    ws: &mut Workspace,
    target: &ToolTarget,
    settings: &IkSettings,
) -> IkSolution {
    solve(model, ws, target, settings, None)
}

/// [`inverse_kinematics`] trying `near` (one q per module, clamped into the travels) before
/// its own starts: where the target has several solutions, the one this start descends to —
/// for a move's goal, the solution nearest its start pose is the one a controller reaches.
pub fn inverse_kinematics_near(
    model: &ChainModel,
    ws: &mut Workspace,
    target: &ToolTarget,
    settings: &IkSettings,
    near: &[f64],
) -> IkSolution {
    solve(model, ws, target, settings, Some(near))
}

fn solve(
    model: &ChainModel,
    ws: &mut Workspace,
    target: &ToolTarget,
    settings: &IkSettings,
    near: Option<&[f64]>,
) -> IkSolution {
    let goal = Goal::of(target);
    let travel = Travel::of(model);
    let mut best: Option<(f64, IkSolution)> = None;
    let first = near.map(|q| q.iter().enumerate().map(|(j, &v)| travel.clamped(j, v)).collect::<Vec<f64>>());
    for start in first.into_iter().chain(travel.starts(target, settings.seeded_starts)) {
        let q = descend(model, ws, &goal, &travel, start, settings);
        let (residual, solution) = goal.solution(model, ws, travel.wrapped(q), settings);
        if solution.converged {
            return solution;
        }
        if best.as_ref().is_none_or(|(r, _)| residual < *r) {
            best = Some((residual, solution));
        }
    }
    best.expect("at least the zero configuration is tried").1
}

/// The target with its directions made unit.
struct Goal {
    position_m: Vector3<f64>,
    /// (tool axis, world direction), both unit.
    direction: Option<(Vector3<f64>, Vector3<f64>)>,
}

impl Goal {
    fn of(target: &ToolTarget) -> Goal {
        let unit = |v: Vector3<f64>, what: &str| {
            assert!(
                v.iter().all(|x| x.is_finite()) && v.norm() > 0.0,
                "inverse kinematics: {what} must be finite and non-zero, got {v:?}"
            );
            v.normalize()
        };
        assert!(
            target.position_m.iter().all(|x| x.is_finite()),
            "inverse kinematics: the target position must be finite"
        );
        Goal {
            position_m: target.position_m,
            direction: target
                .direction
                .map(|d| (unit(d.tool_axis, "the tool axis"), unit(d.world, "the target direction"))),
        }
    }

    /// The residual e at q (3 or 6 rows) and A = −∂e/∂q.
    fn linearised(&self, model: &ChainModel, ws: &mut Workspace, q: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
        tool_jacobian(model, ws, q);
        let (jacobian, x) = (&ws.jacobian, ws.world_from_body[model.dof() - 1]);
        let n = model.dof();
        let rows = if self.direction.is_some() { 6 } else { 3 };
        let mut e = DVector::zeros(rows);
        let mut a = DMatrix::zeros(rows, n);
        e.fixed_rows_mut::<3>(0).copy_from(&(self.position_m - x.translation));
        a.rows_mut(0, 3).copy_from(&jacobian.rows(0, 3));
        if let Some((axis, world)) = self.direction {
            let u = x.rotation * axis;
            e.fixed_rows_mut::<3>(3).copy_from(&((world - u) * DIRECTION_WEIGHT_M));
            for j in 0..n {
                let omega = Vector3::new(jacobian[(3, j)], jacobian[(4, j)], jacobian[(5, j)]);
                a.fixed_view_mut::<3, 1>(3, j).copy_from(&(omega.cross(&u) * DIRECTION_WEIGHT_M));
            }
        }
        (e, a)
    }

    /// The position error [m] and the direction error [rad] a residual e says: |e_p|, and the
    /// angle θ between d* and R a from |d* − R a| = 2 sin(θ/2).
    fn errors(&self, e: &DVector<f64>) -> (f64, Option<f64>) {
        let position = e.rows(0, 3).norm();
        let direction =
            self.direction.map(|_| 2.0 * (e.rows(3, 3).norm() / (2.0 * DIRECTION_WEIGHT_M)).min(1.0).asin());
        (position, direction)
    }

    fn converged(&self, e: &DVector<f64>, settings: &IkSettings) -> bool {
        let (position, direction) = self.errors(e);
        position <= settings.tolerance_m && direction.is_none_or(|angle| angle <= settings.tolerance_rad)
    }

    /// |e| at q, and q with its errors.
    fn solution(
        &self,
        model: &ChainModel,
        ws: &mut Workspace,
        q: Vec<f64>,
        settings: &IkSettings,
    ) -> (f64, IkSolution) {
        let e = self.linearised(model, ws, &q).0;
        let (position_error_m, direction_error_rad) = self.errors(&e);
        let converged = self.converged(&e, settings);
        (e.norm(), IkSolution { q, position_error_m, direction_error_rad, converged })
    }
}

/// Each module's travel [lowest, highest] [m | rad], None where it has none, and its kind.
struct Travel(Vec<(JointKind, Option<[f64; 2]>)>);

impl Travel {
    fn of(model: &ChainModel) -> Travel {
        Travel(model.chain().modules.iter().map(|m| (m.kind, m.travel)).collect())
    }

    fn clamped(&self, j: usize, x: f64) -> f64 {
        match self.0[j].1 {
            Some([lo, hi]) => x.clamp(lo, hi),
            None => x,
        }
    }

    /// True if q_j sits at a bound and `step` points beyond it.
    fn blocks(&self, j: usize, q: f64, step: f64) -> bool {
        self.0[j].1.is_some_and(|[lo, hi]| (q <= lo && step < 0.0) || (q >= hi && step > 0.0))
    }

    /// q with the rotations that have no travel brought into (−π, π] (the same pose).
    fn wrapped(&self, mut q: Vec<f64>) -> Vec<f64> {
        use std::f64::consts::{PI, TAU};
        for (x, (kind, travel)) in q.iter_mut().zip(&self.0) {
            if *kind == JointKind::Rotation && travel.is_none() && !(-PI < *x && *x <= PI) {
                *x = PI - (PI - *x).rem_euclid(TAU);
            }
        }
        q
    }

    /// The starting points: zero, the midpoints, then `seeded` draws (see [`inverse_kinematics`]).
    fn starts(&self, target: &ToolTarget, seeded: usize) -> Vec<Vec<f64>> {
        let n = self.0.len();
        let zero: Vec<f64> = (0..n).map(|j| self.clamped(j, 0.0)).collect();
        let middle: Vec<f64> = self.0.iter().map(|(_, t)| t.map_or(0.0, |[lo, hi]| 0.5 * (lo + hi))).collect();
        let mut starts = vec![zero];
        if middle != starts[0] {
            starts.push(middle);
        }
        let mut rng = SplitMix64(SEED);
        let reach = target.position_m.norm();
        for _ in 0..seeded {
            let point = self
                .0
                .iter()
                .map(|(kind, travel)| {
                    let s = rng.sym();
                    match (travel, kind) {
                        (Some([lo, hi]), _) => lo + 0.5 * (s + 1.0) * (hi - lo),
                        (None, JointKind::Rotation) => std::f64::consts::PI * s,
                        (None, JointKind::Translation) => reach * s,
                    }
                })
                .collect();
            starts.push(point);
        }
        starts
    }
}

/// Levenberg–Marquardt from `q` (see [`inverse_kinematics`]): the q it stops at.
fn descend(
    model: &ChainModel,
    ws: &mut Workspace,
    goal: &Goal,
    travel: &Travel,
    mut q: Vec<f64>,
    settings: &IkSettings,
) -> Vec<f64> {
    let n = model.dof();
    let (mut e, mut a) = goal.linearised(model, ws, &q);
    let mut lambda = DAMPING_START_M;
    for _ in 0..settings.max_iterations {
        if goal.converged(&e, settings) {
            break;
        }
        // the step with every joint free, then with the joints it would push past a bound held
        let mut held = vec![false; n];
        let mut step = damped_step(&a, &e, lambda, &held);
        if let Some(dq) = &step {
            for (j, h) in held.iter_mut().enumerate() {
                *h = travel.blocks(j, q[j], dq[j]);
            }
            if held.iter().any(|&h| h) {
                step = damped_step(&a, &e, lambda, &held);
            }
        }
        let trial: Option<Vec<f64>> =
            step.map(|dq| (0..n).map(|j| if held[j] { q[j] } else { travel.clamped(j, q[j] + dq[j]) }).collect());
        match trial {
            Some(trial) if trial.iter().all(|x| x.is_finite()) => {
                let (e_trial, a_trial) = goal.linearised(model, ws, &trial);
                if e_trial.norm() < e.norm() {
                    (q, e, a) = (trial, e_trial, a_trial);
                    lambda = (lambda / 10.0).max(DAMPING_MIN_M);
                    continue;
                }
            }
            _ => {}
        }
        if lambda >= DAMPING_MAX_M {
            break; // no step lowers the residual: a local minimum (or the target is out of reach)
        }
        lambda *= 10.0;
    }
    q
}

/// Δq solving (AᵀA + λ² 1) Δq = Aᵀ e with the columns of the `held` joints left out (their Δq
/// is 0); None if the system is not positive definite (a non-finite entry).
fn damped_step(a: &DMatrix<f64>, e: &DVector<f64>, lambda: f64, held: &[bool]) -> Option<DVector<f64>> {
    let mut a = a.clone();
    for (j, _) in held.iter().enumerate().filter(|(_, h)| **h) {
        a.column_mut(j).fill(0.0);
    }
    let mut h = a.transpose() * &a;
    for j in 0..h.nrows() {
        h[(j, j)] += lambda * lambda;
    }
    let mut g = a.transpose() * e;
    cholesky_solve_in_place(&mut h, &mut g).ok()?;
    Some(g)
}
