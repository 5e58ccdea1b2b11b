//! Motion tasks for serial chains: one motion law per module, each with its own start time, so
//! that modules move together (seed 000's eq 23 assumes all movements occur simultaneously) or
//! one after another. A task gives exact q(t), q̇(t), q̈(t) in closed form, for inverse dynamics
//! ([`crate::motion::inverse`]).
//!
//! ```toml
//! name = "pick"                 # optional; default: the file name
//! description = "..."           # optional
//! duration_s = 4.0              # > 0: the task spans 0 .. duration_s; every move ends by then
//! [initial]                     # optional: positions of modules without a motion (default 0)
//! v3 = 0.1                      # [m or rad, the module's unit]
//! [[motions]]                   # one table per moving module (at most one per module)
//! module = "v1"                 # a module of the model
//! law = "trapezoid"             # "trapezoid" | "s-curve" | "quintic"
//! from = 0.0                    # start position [m or rad]
//! to = 0.5                      # end position [m or rad]
//! start_s = 0.0                 # >= 0: when this module starts moving
//! move_s = 2.0                  # > 0: how long the move takes
//! accel_fraction = 0.25         # trapezoid, s-curve: 0 < f <= 0.5
//! jerk_fraction = 0.5           # s-curve only: 0 < j <= 1
//! ```
//!
//! A module rests at `from` until `start_s`, moves, and rests at `to` from `start_s + move_s`
//! on. With Δ = to − from, T = move_s, f = accel_fraction, j = jerk_fraction:
//!
//! - **trapezoid** (velocity profile): constant acceleration a for fT, cruise at v_max, constant
//!   deceleration for fT; v_max = Δ / (T (1 − f)), a = v_max / (f T). f = 0.5 is the triangle
//!   (bang-bang) profile. q̈ jumps at the four corners.
//! - **s-curve**: the 7-segment jerk-limited profile, symmetric: the acceleration phase (fT) ramps
//!   the acceleration up at constant jerk for t_j = j f T / 2, holds a_max, ramps it down for t_j;
//!   then cruise, then the mirror image. v_max = Δ / (T (1 − f)) as for the trapezoid,
//!   a_max = v_max / (f T (1 − j/2)), jerk = a_max / t_j. j = 1 leaves no constant-acceleration
//!   segment; j → 0 tends to the trapezoid. q̈ is continuous; the jerk jumps.
//! - **quintic**: q = from + Δ (10 s³ − 15 s⁴ + 6 s⁵), s = (t − start_s)/T: zero velocity and
//!   acceleration at both ends; v_max = 15 Δ / (8 T) at s = ½, a_max = 10 Δ / (√3 T²) at
//!   s = (3 ∓ √3)/6.
//!
//! At a time where q̈ jumps, [`Task::state`] gives the value just after it (the segment that
//! starts there); [`Task::state_on_piece`] picks the segment explicitly, for one-sided limits.

use crate::dynamics::chain::ToolTarget;

/// A motion law: the shape of a move from `from` to `to` in `move_s`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum Law {
    /// Trapezoidal velocity: constant acceleration, cruise, constant deceleration.
    Trapezoid {
        /// Fraction of the move spent accelerating (and as much decelerating), 0 < f ≤ 0.5.
        accel_fraction: f64,
    },
    /// 7-segment jerk-limited profile, symmetric.
    SCurve {
        /// Fraction of the move spent accelerating (and as much decelerating), 0 < f ≤ 0.5.
        accel_fraction: f64,
        /// Fraction of the acceleration phase spent ramping the acceleration up and down (each
        /// ramp takes half of it), 0 < j ≤ 1.
        jerk_fraction: f64,
    },
    /// Quintic polynomial with zero velocity and acceleration at both ends.
    Quintic,
}

/// Position, velocity and acceleration of one coordinate [m, m/s, m/s² | rad, rad/s, rad/s²].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    /// q.
    pub q: f64,
    /// q̇.
    pub qd: f64,
    /// q̈.
    pub qdd: f64,
}

/// One module's move.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Motion {
    /// The module's name.
    pub module: String,
    /// The module's index in the chain.
    pub index: usize,
    /// The law.
    #[serde(flatten)]
    pub law: Law,
    /// Start position [m | rad].
    pub from: f64,
    /// End position [m | rad].
    pub to: f64,
    /// When the move starts [s].
    pub start_s: f64,
    /// How long it takes [s], > 0.
    pub move_s: f64,
}

/// Segment numbers: 0 before the move, 1..=7 the law's segments (a quintic has only 1), 8 after.
const BEFORE: usize = 0;
const AFTER: usize = 8;

impl Motion {
    fn delta(&self) -> f64 {
        self.to - self.from
    }

    /// End of the move [s].
    pub fn end_s(&self) -> f64 {
        self.start_s + self.move_s
    }

    /// (t_j, t_a): jerk-ramp and acceleration-phase durations of a trapezoid (t_j = 0) or
    /// s-curve [s]; `None` for a quintic.
    fn phases(&self) -> Option<(f64, f64)> {
        let t = self.move_s;
        match self.law {
            Law::Trapezoid { accel_fraction } => Some((0.0, accel_fraction * t)),
            Law::SCurve { accel_fraction, jerk_fraction } => {
                Some((0.5 * jerk_fraction * accel_fraction * t, accel_fraction * t))
            }
            Law::Quintic => None,
        }
    }

    /// Largest |q̇| during the move, closed form [m/s | rad/s].
    pub fn peak_speed(&self) -> f64 {
        let d = self.delta().abs();
        match self.law {
            Law::Trapezoid { accel_fraction: f } | Law::SCurve { accel_fraction: f, .. } => {
                d / (self.move_s * (1.0 - f))
            }
            Law::Quintic => 15.0 * d / (8.0 * self.move_s),
        }
    }

    /// Largest |q̈| during the move, closed form [m/s² | rad/s²].
    pub fn peak_acceleration(&self) -> f64 {
        let t = self.move_s;
        match self.phases() {
            Some((tj, ta)) => self.peak_speed() / (ta - tj),
            None => 10.0 * self.delta().abs() / (3f64.sqrt() * t * t),
        }
    }

    /// Largest |d³q/dt³| during the move, closed form [m/s³ | rad/s³]; infinite for a
    /// trapezoid (its acceleration jumps).
    pub fn peak_jerk(&self) -> f64 {
        match self.phases() {
            Some((tj, _)) if tj > 0.0 => self.peak_acceleration() / tj,
            Some(_) => f64::INFINITY,
            // 60 Δ/T³ (1 − 6 s + 6 s²) is largest in magnitude at s = 0 and 1
            None => 60.0 * self.delta().abs() / self.move_s.powi(3),
        }
    }

    /// The times where a derivative of the law jumps (start, end, segment corners), in
    /// increasing order, without repetitions [s].
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut out: Vec<f64> = Vec::with_capacity(8);
        for b in self.profile().bounds {
            let t = self.start_s + b;
            if out.last() != Some(&t) {
                out.push(t);
            }
        }
        out
    }

    /// The segment that contains time `t`; at a boundary, the one that starts there.
    pub fn segment(&self, t: f64) -> usize {
        self.profile().segment(t)
    }

    /// q, q̇, q̈ at time t, evaluated with the closed form of the segment that contains t.
    pub fn at(&self, t: f64) -> Kinematics {
        let p = self.profile();
        p.on_segment(p.segment(t), t)
    }

    /// q, q̇, q̈ at time t with the closed form of segment `segment` (from [`Motion::segment`]),
    /// also just outside it: at a segment's boundary, this gives the one-sided limit from that
    /// segment's side.
    pub fn on_segment(&self, segment: usize, t: f64) -> Kinematics {
        self.profile().on_segment(segment, t)
    }

    /// The law with its constants (segment boundaries, v_max, a_max) computed, for evaluating
    /// it at many times.
    pub fn profile(&self) -> Profile {
        let t = self.move_s;
        let d = self.delta();
        let shape = match self.phases() {
            Some((tj, ta)) => {
                let v_max = d / (t - ta); // Δ / (T (1 − f))
                let a_max = v_max / (ta - tj);
                Shape::Phased(Phases {
                    tj,
                    ta,
                    v_max,
                    a_max,
                    jerk: a_max / tj, // infinite for a trapezoid, whose jerk segments are empty
                    v1: 0.5 * a_max * tj,
                    p1: a_max * tj * tj / 6.0,
                    p_ta: 0.5 * v_max * ta,
                })
            }
            None => Shape::Quintic { d30_t: d / t * 30.0, d60_t2: d / (t * t) * 60.0 },
        };
        let bounds = match shape {
            Shape::Phased(Phases { tj, ta, .. }) => [0.0, tj, ta - tj, ta, t - ta, t - ta + tj, t - tj, t],
            Shape::Quintic { .. } => [0.0, t, t, t, t, t, t, t],
        };
        Profile { from: self.from, to: self.to, start_s: self.start_s, move_s: t, bounds, shape }
    }
}

/// A trapezoid's or s-curve's phase durations [s], peaks [m/s, m/s², m/s³ | rad/s, …] and the
/// state at the ends of its first segments.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Phases {
    /// Each jerk ramp (0 for a trapezoid).
    tj: f64,
    /// The acceleration phase.
    ta: f64,
    v_max: f64,
    a_max: f64,
    jerk: f64,
    /// Speed and displacement at the end of the first jerk ramp.
    v1: f64,
    p1: f64,
    /// Displacement at the end of the acceleration phase, v_max t_a / 2.
    p_ta: f64,
}

impl Phases {
    /// Displacement, velocity and acceleration on segment 1..=4 (jerk up, constant
    /// acceleration, jerk down, cruise; for a trapezoid t_j = 0, and segments 1 and 3 are empty
    /// and never asked for), at local time tau.
    #[inline]
    fn accel_half(&self, segment: usize, tau: f64) -> (f64, f64, f64) {
        let Phases { tj, ta, v_max, a_max, jerk, v1, p1, p_ta } = *self;
        match segment {
            1 => (jerk * tau * tau * tau / 6.0, 0.5 * jerk * tau * tau, jerk * tau),
            2 => {
                let u = tau - tj;
                (p1 + v1 * u + 0.5 * a_max * u * u, v1 + a_max * u, a_max)
            }
            3 => {
                // the acceleration phase is symmetric about its middle: with s = t_a − tau,
                // v = v_max − v₁(s) and p = v_max t_a / 2 − v_max s + p₁(s)
                let s = ta - tau;
                (p_ta - v_max * s + jerk * s * s * s / 6.0, v_max - 0.5 * jerk * s * s, jerk * s)
            }
            _ => (p_ta + v_max * (tau - ta), v_max, 0.0),
        }
    }
}

/// A law's constants.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Shape {
    /// 30 Δ / T and 60 Δ / T².
    Quintic {
        d30_t: f64,
        d60_t2: f64,
    },
    Phased(Phases),
}

/// A [`Motion`]'s law with its constants computed once ([`Motion::profile`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Profile {
    from: f64,
    to: f64,
    start_s: f64,
    move_s: f64,
    /// Segment k = 1..=7 spans `[bounds[k − 1], bounds[k]]` in local time (from the start of
    /// the move); some may be empty.
    bounds: [f64; 8],
    shape: Shape,
}

impl Profile {
    /// The segment that contains time `t`; at a boundary, the one that starts there.
    #[inline]
    pub fn segment(&self, t: f64) -> usize {
        let tau = t - self.start_s;
        if tau < 0.0 {
            return BEFORE;
        }
        (1..=7).find(|&k| tau < self.bounds[k]).unwrap_or(AFTER)
    }

    /// q, q̇, q̈ at time t with the closed form of segment `segment` (see
    /// [`Motion::on_segment`]).
    #[inline]
    pub fn on_segment(&self, segment: usize, t: f64) -> Kinematics {
        let tau = t - self.start_s;
        let d = self.to - self.from;
        let (p, v, a) = match segment {
            BEFORE => return Kinematics { q: self.from, qd: 0.0, qdd: 0.0 },
            AFTER => return Kinematics { q: self.to, qd: 0.0, qdd: 0.0 },
            _ => match self.shape {
                Shape::Quintic { d30_t, d60_t2 } => {
                    let s = tau / self.move_s;
                    (
                        d * s * s * s * (10.0 + s * (-15.0 + 6.0 * s)),
                        d30_t * s * s * (1.0 - s) * (1.0 - s),
                        d60_t2 * s * (1.0 - s) * (1.0 - 2.0 * s),
                    )
                }
                Shape::Phased(phases) => {
                    if segment <= 4 {
                        phases.accel_half(segment, tau)
                    } else {
                        // the deceleration is the acceleration run backwards in time
                        let (p, v, a) = phases.accel_half(8 - segment, self.move_s - tau);
                        (d - p, v, -a)
                    }
                }
            },
        };
        Kinematics { q: self.from + p, qd: v, qdd: a }
    }

    /// q, q̇, q̈ at time t.
    #[inline]
    pub fn at(&self, t: f64) -> Kinematics {
        self.on_segment(self.segment(t), t)
    }
}

/// A task's laws with their constants computed once ([`Task::profile`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TaskProfile {
    modules: Vec<ModuleLaw>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum ModuleLaw {
    /// At rest at this position throughout [m | rad].
    Rests(f64),
    Moves(Profile),
}

impl TaskProfile {
    /// Calls `f(i, q, q̇, q̈ of module i)` at time t for every module, in order: the numbers
    /// of [`Task::state`].
    #[inline]
    pub fn each_module(&self, t: f64, mut f: impl FnMut(usize, Kinematics)) {
        for (i, law) in self.modules.iter().enumerate() {
            f(
                i,
                match law {
                    ModuleLaw::Moves(p) => p.at(t),
                    ModuleLaw::Rests(x) => Kinematics { q: *x, qd: 0.0, qdd: 0.0 },
                },
            );
        }
    }
}

/// A validated task for one chain.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Task {
    /// Name (file stem unless given).
    pub name: String,
    /// Free text.
    pub description: String,
    /// The task spans 0 .. duration_s [s].
    pub duration_s: f64,
    /// Names of the chain's modules, in order (the task is for this chain).
    pub modules: Vec<String>,
    /// Each module's position while it does not move (before its motion, or throughout if it
    /// has none) [m | rad].
    pub initial: Vec<f64>,
    /// The motions, in file order.
    pub motions: Vec<Motion>,
    /// For each module, the index of its motion in `motions`.
    #[serde(skip)]
    pub(crate) motion_of: Vec<Option<usize>>,
    /// The task file's `[tool]` poses, if it states them: a point-to-point task for the tool
    /// (`modyn arrange` gives each order its own joint goals for it; [`crate::design::cartesian`]).
    #[serde(skip)]
    pub tool: Option<ToolMove>,
}

/// The tool's start and goal.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ToolMove {
    /// Where the tool starts.
    pub start: ToolTarget,
    /// Where it ends.
    pub goal: ToolTarget,
}

impl Task {
    /// The same task for the chain with its modules in `order` (distinct indices, base first;
    /// all the modules or some, as `Chain::reordered` takes them): every motion moves with its
    /// module, and the motions of modules left out are dropped.
    pub fn reordered(&self, order: &[usize]) -> Task {
        let new_index = |old: usize| order.iter().position(|&o| o == old);
        let motions: Vec<Motion> =
            self.motions.iter().filter_map(|m| Some(Motion { index: new_index(m.index)?, ..m.clone() })).collect();
        Task {
            name: self.name.clone(),
            description: self.description.clone(),
            duration_s: self.duration_s,
            modules: order.iter().map(|&i| self.modules[i].clone()).collect(),
            initial: order.iter().map(|&i| self.initial[i]).collect(),
            motion_of: (0..order.len()).map(|j| motions.iter().position(|m| m.index == j)).collect(),
            motions,
            tool: self.tool,
        }
    }

    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.modules.len()
    }

    /// The motion of module `i`, if it moves.
    pub fn motion_of(&self, i: usize) -> Option<&Motion> {
        self.motion_of[i].map(|k| &self.motions[k])
    }

    /// Module i's q, q̇, q̈ at time t; at a time where q̈ jumps, the value just after.
    pub fn kinematics(&self, i: usize, t: f64) -> Kinematics {
        self.kinematics_on_piece(i, t, t)
    }

    /// Module i's q, q̇, q̈ at time t with the closed form that holds at time `probe`: on a piece
    /// between two consecutive [`Task::breakpoints`], pass a probe inside the piece to get
    /// one-sided limits at its ends.
    pub fn kinematics_on_piece(&self, i: usize, t: f64, probe: f64) -> Kinematics {
        match self.motion_of(i) {
            Some(m) => {
                let p = m.profile();
                p.on_segment(p.segment(probe), t)
            }
            None => Kinematics { q: self.initial[i], qd: 0.0, qdd: 0.0 },
        }
    }

    /// Fills q, q̇, q̈ (one value per module) at time t; at a time where q̈ jumps, the value
    /// just after. Allocates nothing.
    pub fn state(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        self.state_on_piece(t, t, q, qd, qdd);
    }

    /// As [`Task::state`], with every module's closed form chosen at time `probe` (see
    /// [`Task::kinematics_on_piece`]).
    pub fn state_on_piece(&self, t: f64, probe: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) {
        for i in 0..self.dof() {
            let k = self.kinematics_on_piece(i, t, probe);
            (q[i], qd[i], qdd[i]) = (k.q, k.qd, k.qdd);
        }
    }

    /// Every module's law with its constants computed once, for [`TaskProfile::each_module`] at
    /// many times.
    pub fn profile(&self) -> TaskProfile {
        let modules = (0..self.dof())
            .map(|i| match self.motion_of(i) {
                Some(m) => ModuleLaw::Moves(m.profile()),
                None => ModuleLaw::Rests(self.initial[i]),
            })
            .collect();
        TaskProfile { modules }
    }

    /// Every time in [0, duration_s] where some module's law has a corner (including the
    /// starts and ends of moves, 0 and duration_s), sorted, without repetitions [s]. Between
    /// two consecutive ones every q(t) is a polynomial.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut out = vec![0.0, self.duration_s];
        for m in &self.motions {
            out.extend(m.breakpoints().into_iter().filter(|t| (0.0..=self.duration_s).contains(t)));
        }
        out.sort_by(f64::total_cmp);
        out.dedup();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::builtin::{self, trttr_demining};
    use crate::input::task::parse;
    use crate::input::{InputError, SourceFile};

    fn motion(law: Law, from: f64, to: f64, start_s: f64, move_s: f64) -> Motion {
        Motion { module: "x".into(), index: 0, law, from, to, start_s, move_s }
    }

    fn laws() -> Vec<Motion> {
        vec![
            motion(Law::Trapezoid { accel_fraction: 0.25 }, 0.2, 0.7, 0.5, 2.0),
            motion(Law::Trapezoid { accel_fraction: 0.5 }, 1.0, -0.5, 0.0, 1.5),
            motion(Law::SCurve { accel_fraction: 0.3, jerk_fraction: 0.5 }, -0.1, 1.2, 1.0, 3.0),
            motion(Law::SCurve { accel_fraction: 0.5, jerk_fraction: 1.0 }, 0.0, 2.0, 0.0, 2.0),
            motion(Law::SCurve { accel_fraction: 0.1, jerk_fraction: 0.05 }, 3.0, 2.0, 0.2, 1.0),
            motion(Law::Quintic, 0.3, -0.9, 0.25, 1.75),
        ]
    }

    #[test]
    fn every_law_starts_and_ends_at_rest_at_the_right_positions() {
        for m in laws() {
            for t in [m.start_s - 0.1, m.start_s] {
                let k = m.at(t);
                assert_eq!((k.q, k.qd), (m.from, 0.0), "{m:?} at {t}");
            }
            assert_eq!(m.at(m.end_s() + 0.1), Kinematics { q: m.to, qd: 0.0, qdd: 0.0 });
            // the last segment's closed form reaches `to` at rest (exactly up to rounding)
            let last = m.segment(m.end_s() - 1e-9);
            let k = m.on_segment(last, m.end_s());
            assert!((k.q - m.to).abs() < 1e-14 && k.qd.abs() < 1e-14, "{m:?}: {k:?}");
            if !matches!(m.law, Law::Trapezoid { .. }) {
                assert!(k.qdd.abs() < 1e-12 && m.at(m.start_s).qdd.abs() < 1e-12, "{m:?}");
            }
        }
    }

    #[test]
    fn the_closed_forms_are_continuous_at_every_corner() {
        for m in laws() {
            for b in m.breakpoints() {
                let (left, right) = (m.on_segment(m.segment(b - 1e-9), b), m.on_segment(m.segment(b), b));
                let scale = m.delta().abs();
                assert!((left.q - right.q).abs() < 1e-14 * scale.max(1.0), "{m:?} q at {b}");
                assert!((left.qd - right.qd).abs() < 1e-13 * m.peak_speed(), "{m:?} q̇ at {b}");
                if !matches!(m.law, Law::Trapezoid { .. }) {
                    assert!((left.qdd - right.qdd).abs() < 1e-12 * m.peak_acceleration(), "{m:?} q̈ at {b}");
                }
            }
        }
    }

    /// 3-point Gauss–Legendre on 50 panels inside each segment (exact to degree 5; the
    /// integrands are polynomials of degree ≤ 4): q̇ is the integral of q̈, and q that of q̇.
    #[test]
    fn velocity_integrates_acceleration_and_position_integrates_velocity() {
        let gauss = [(-(0.6f64.sqrt()), 5.0 / 9.0), (0.0, 8.0 / 9.0), (0.6f64.sqrt(), 5.0 / 9.0)];
        for m in laws() {
            let bps = m.breakpoints();
            let (mut q, mut v) = (m.from, 0.0);
            for w in bps.windows(2) {
                let (a, b) = (w[0], w[1]);
                let seg = m.segment(0.5 * (a + b));
                let panels = 50;
                let h = (b - a) / panels as f64;
                let (mut iv, mut ia) = (0.0, 0.0);
                for k in 0..panels {
                    let mid = a + (k as f64 + 0.5) * h;
                    for (x, wgt) in gauss {
                        let s = m.on_segment(seg, mid + 0.5 * h * x);
                        iv += wgt * 0.5 * h * s.qd;
                        ia += wgt * 0.5 * h * s.qdd;
                    }
                }
                q += iv;
                v += ia;
                let end = m.on_segment(seg, b);
                assert!((end.q - q).abs() < 1e-13, "{m:?} on [{a}, {b}]: q {} vs ∫q̇ {q}", end.q);
                assert!((end.qd - v).abs() < 1e-12, "{m:?} on [{a}, {b}]: q̇ {} vs ∫q̈ {v}", end.qd);
            }
            assert!((q - m.to).abs() < 1e-13 && v.abs() < 1e-12);
        }
    }

    #[test]
    fn the_peaks_have_their_closed_forms() {
        let fine = |m: &Motion, f: fn(&Kinematics) -> f64| {
            (0..=200_000).map(|k| f(&m.at(m.start_s + m.move_s * k as f64 / 200_000.0)).abs()).fold(0.0, f64::max)
        };
        // trapezoid: v_max = Δ/(T(1 − f)), a = v_max/(fT)
        let m = motion(Law::Trapezoid { accel_fraction: 0.25 }, 0.2, 0.7, 0.5, 2.0);
        let v_max = 0.5 / (2.0 * 0.75);
        assert!((m.peak_speed() - v_max).abs() < 1e-15);
        assert!((m.peak_acceleration() - v_max / (0.25 * 2.0)).abs() < 1e-15);
        for m in laws() {
            let (v, a) = (fine(&m, |k| k.qd), fine(&m, |k| k.qdd));
            assert!((v - m.peak_speed()).abs() < 1e-9 * m.peak_speed(), "{m:?}: {v} vs {}", m.peak_speed());
            // nowhere above the closed form, and equal to it where the law peaks: the middle of
            // the constant-acceleration phase [tj, ta − tj] (one instant when jerk_fraction = 1),
            // or s = ½ − √3/6 for the quintic, where d³q/dt³ = 60 Δ/T³ (1 − 6 s + 6 s²) vanishes
            assert!(a <= m.peak_acceleration() * (1.0 + 1e-12), "{m:?}: {a} vs {}", m.peak_acceleration());
            let peak_at = match m.phases() {
                Some((_, ta)) => m.start_s + 0.5 * ta,
                None => m.start_s + m.move_s * (0.5 - 3f64.sqrt() / 6.0),
            };
            let at_peak = m.at(peak_at).qdd.abs();
            assert!((at_peak - m.peak_acceleration()).abs() < 1e-12 * m.peak_acceleration(), "{m:?}: {at_peak}");
        }
        // s-curve: a_max = v_max/(fT(1 − j/2)), jerk = a_max/(j f T/2)
        let s = motion(Law::SCurve { accel_fraction: 0.3, jerk_fraction: 0.5 }, 0.0, 1.0, 0.0, 2.0);
        let v_max = 1.0 / (2.0 * 0.7);
        let a_max = v_max / (0.6 * 0.75);
        assert!((s.peak_acceleration() - a_max).abs() < 1e-14);
        assert!((s.peak_jerk() - a_max / 0.15).abs() < 1e-12);
        let k = s.at(0.1);
        assert!((k.qdd - a_max / 0.15 * 0.1).abs() < 1e-12, "constant jerk in the first segment");
    }

    #[test]
    fn breakpoints_are_the_corners() {
        let m = motion(Law::SCurve { accel_fraction: 0.25, jerk_fraction: 0.5 }, 0.0, 1.0, 1.0, 4.0);
        assert_eq!(m.breakpoints(), vec![1.0, 1.25, 1.75, 2.0, 4.0, 4.25, 4.75, 5.0]);
        let t = motion(Law::Trapezoid { accel_fraction: 0.5 }, 0.0, 1.0, 0.0, 2.0);
        assert_eq!(t.breakpoints(), vec![0.0, 1.0, 2.0]);
        assert_eq!(motion(Law::Quintic, 0.0, 1.0, 0.5, 1.0).breakpoints(), vec![0.5, 1.5]);
    }

    fn task(text: &str) -> Result<Task, InputError> {
        parse(&SourceFile::from_text("t.toml", text), &trttr_demining())
    }

    #[test]
    fn a_task_places_modules_that_do_not_move() {
        let t = task(
            "duration_s = 3.0\n[initial]\nv3 = 0.1\n[[motions]]\nmodule = \"q1\"\nlaw = \"quintic\"\n\
             from = 0.5\nto = 1.0\nstart_s = 1.0\nmove_s = 2\n",
        )
        .unwrap();
        assert_eq!(t.name, "t");
        assert_eq!(t.initial, vec![0.0, 0.5, 0.0, 0.1, 0.0]);
        let (mut q, mut qd, mut qdd) = ([9.0; 5], [9.0; 5], [9.0; 5]);
        t.state(0.5, &mut q, &mut qd, &mut qdd);
        assert_eq!((q, qd, qdd), ([0.0, 0.5, 0.0, 0.1, 0.0], [0.0; 5], [0.0; 5]));
        t.state(2.0, &mut q, &mut qd, &mut qdd);
        assert!((q[1] - 0.75).abs() < 1e-15 && (qd[1] - 15.0 * 0.5 / 16.0).abs() < 1e-15);
        assert_eq!(t.breakpoints(), vec![0.0, 1.0, 3.0]);
    }

    #[test]
    fn the_shipped_tasks_are_valid() {
        for (path, model, text) in builtin::TASKS {
            let chain = crate::input::builtin::chain(model).unwrap();
            let t = parse(&SourceFile::from_text(path, text), &chain).unwrap_or_else(|e| panic!("{e}"));
            assert!(!t.motions.is_empty(), "{path}");
        }
    }
}
