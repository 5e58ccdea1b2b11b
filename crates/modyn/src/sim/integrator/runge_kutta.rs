//! Explicit Runge–Kutta methods over a coefficient table: one generic implementation of a step
//! (its stages, its embedded error estimate, its continuous extension) that every method shares,
//! each method being a [`Tableau`] (see [`super::tableaus`]).
//!
//! A table has K stages: the first `STEP_STAGES` are evaluated by every attempt; the one at
//! `FSAL` is f(t + h, y1), the next step's first stage (first same as last); the rest are
//! evaluated only for an accepted step's dense output. The continuous extension is Hairer's
//! (CONTD5, CONTD8): with Δ = y1 − y0, r2 = h k1 − Δ, r3 = Δ − h k_FSAL − r2 and
//! p_d = h Σ_j DENSE[d][j] k_j,
//!   y(t0 + s h) = y0 + s (Δ + (1 − s)(r2 + s (r3 + (1 − s) p(s)))),
//!   p(s) = p_0 + s (p_1 + (1 − s)(p_2 + s (p_3 + …))).
//! Zero coefficients cost nothing: they are constants, and every loop over a table's row is
//! unrolled, so the terms they multiply are never formed.

// A table's row and the stages are indexed by the same j, as the tableau is written.
#![allow(clippy::needless_range_loop)]

use std::marker::PhantomData;

use nalgebra::SVector;

use super::step_control::{Control, mean_square_error};
use super::{DenseOutput, OdeSystem, Stats, Tolerances};

/// How a method estimates the local error of a step from its stages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ErrorEstimate<const K: usize> {
    /// An embedded lower-order solution: err = h Σ e_j k_j (Dormand–Prince 5(4)).
    Embedded([f64; K]),
    /// DOP853's "stretched" estimate from a 5th-order (e5) and a 3rd-order (e3) difference:
    /// err = h |e5|² / √(|e5|² + 0.01 |e3|²) in the root-mean-square norm (Hairer, Nørsett &
    /// Wanner, II.10).
    Stretched {
        /// Weights of the 5th-order difference.
        e5: [f64; K],
        /// Weights of the 3rd-order difference.
        e3: [f64; K],
    },
}

/// The coefficients of an explicit Runge–Kutta pair with K stages and a continuous extension of
/// D rows (see the module docs).
pub trait Tableau<const K: usize, const D: usize> {
    /// Order of the propagated solution (for the initial step).
    const ORDER: u32;
    /// Stages every attempt evaluates (stage 0 is the previous step's FSAL stage).
    const STEP_STAGES: usize;
    /// The stage f(t + h, y1), reused as the next step's first.
    const FSAL: usize;
    /// Nodes c_i.
    const C: [f64; K];
    /// Coefficients a_ij, j < i (row i builds stage i's argument; the FSAL row is unused).
    const A: [[f64; K]; K];
    /// Weights b_j of y1 = y + h Σ b_j k_j.
    const B: [f64; K];
    /// The local error estimate.
    const ERROR: ErrorEstimate<K>;
    /// The continuous extension's rows p_d (weights over the K stages).
    const DENSE_ROWS: [[f64; K]; D];
    /// The step-size controller's constants.
    const CONTROL: Control;
}

/// An explicit Runge–Kutta method with its tolerances and limits; [`Dopri5`] and [`Dop853`]
/// are its two instances.
///
/// ```
/// use modyn::sim::integrator::{Dopri5, Ending, Integrator, NoEvent, OdeSystem, Tolerances};
/// use nalgebra::SVector;
/// // ẍ = −x from (1, 0): x(t) = cos t
/// struct Oscillator;
/// impl OdeSystem<2> for Oscillator {
///     fn rhs(&mut self, _: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
///         SVector::from([y[1], -y[0]])
///     }
/// }
/// let mut method = Dopri5::new(Tolerances { rtol: 1e-10, atol: 1e-12 });
/// let y0 = SVector::from([1.0, 0.0]);
/// let (end, _) = method.integrate(&mut Oscillator, 0.0, y0, 3.0, &NoEvent, |_| {}).unwrap();
/// let Ending::End { y } = end else { unreachable!() };
/// assert!((y[0] - 3f64.cos()).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct RungeKutta<T, const K: usize, const D: usize> {
    /// Tolerances.
    pub tolerances: Tolerances,
    /// Largest step [s]; `None` means the whole span.
    pub max_step_s: Option<f64>,
    /// Step budget.
    pub max_steps: u64,
    tableau: PhantomData<T>,
}

impl<T, const K: usize, const D: usize> RungeKutta<T, K, D> {
    /// With default limits: no largest step, ten million steps.
    pub fn new(tolerances: Tolerances) -> Self {
        RungeKutta { tolerances, max_step_s: None, max_steps: 10_000_000, tableau: PhantomData }
    }
}

/// A step's stage derivatives k_0 … k_{K−1}, from an attempt to its acceptance.
pub(crate) struct Stages<T, const K: usize, const D: usize, const N: usize> {
    k: [SVector<f64, N>; K],
    tableau: PhantomData<T>,
}

impl<T: Tableau<K, D>, const K: usize, const D: usize, const N: usize> Stages<T, K, D, N> {
    pub(crate) fn new() -> Self {
        Stages { k: [SVector::zeros(); K], tableau: PhantomData }
    }

    /// y + h Σ_{j<i} a_ij k_j, the newest stage added last, h folded into each coefficient so
    /// that a stage waits on the one before it for one multiply-add.
    #[inline(always)]
    fn argument(&self, i: usize, y: &SVector<f64, N>, h: f64, weights: &[f64; K]) -> SVector<f64, N> {
        let mut arg = *y;
        for j in 0..i {
            if weights[j] != 0.0 {
                arg += self.k[j] * (h * weights[j]);
            }
        }
        arg
    }

    /// Σ_j w_j k_j over the first `stages` stages.
    #[inline(always)]
    fn combination(&self, weights: &[f64; K], stages: usize) -> SVector<f64, N> {
        let mut sum = SVector::zeros();
        for j in 0..stages {
            if weights[j] != 0.0 {
                sum += self.k[j] * weights[j];
            }
        }
        sum
    }

    /// Evaluates stages `from..to` of the step (t, y, h) ending at `y1` (computed when the FSAL
    /// stage needs it, if it is `None`).
    #[inline(always)]
    fn evaluate<S: OdeSystem<N>>(
        &mut self,
        system: &mut S,
        (t, y, h): (f64, &SVector<f64, N>, f64),
        y1: &mut Option<SVector<f64, N>>,
        stages: std::ops::Range<usize>,
    ) {
        for i in stages {
            let arg = if i == T::FSAL {
                *y1.get_or_insert_with(|| self.argument(T::STEP_STAGES, y, h, &T::B))
            } else {
                self.argument(i, y, h, &T::A[i])
            };
            self.k[i] = system.rhs(t + T::C[i] * h, &arg);
        }
    }

    /// A step of size `h` from (t, y), with k1 = f(t, y): the new state and the square of its
    /// scaled error (accepted if ≤ 1), or `None` if a number came out NaN or infinite.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn attempt<S: OdeSystem<N>>(
        &mut self,
        system: &mut S,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        tol: Tolerances,
        stats: &mut Stats,
    ) -> Option<(SVector<f64, N>, f64)> {
        self.k[0] = *k1;
        let mut y1 = None;
        self.evaluate(system, (t, y, h), &mut y1, 1..T::STEP_STAGES);
        stats.rhs_evaluations += T::STEP_STAGES as u64 - 1;
        let y1 = y1.unwrap_or_else(|| self.argument(T::STEP_STAGES, y, h, &T::B));
        let err_sq = match T::ERROR {
            ErrorEstimate::Embedded(e) => mean_square_error(&(self.combination(&e, T::STEP_STAGES) * h), y, &y1, tol),
            ErrorEstimate::Stretched { e5, e3 } => {
                let e5_sq = mean_square_error(&self.combination(&e5, T::STEP_STAGES), y, &y1, tol);
                let e3_sq = mean_square_error(&self.combination(&e3, T::STEP_STAGES), y, &y1, tol);
                let deno = e5_sq + 0.01 * e3_sq;
                if deno > 0.0 { h * h * e5_sq * e5_sq / deno } else { deno }
            }
        };
        // a NaN or infinity in any stage reaches the error estimate (every stage feeds a later
        // one or the estimate); an overflow of y1 shows in its sum
        (err_sq.is_finite() && y1.sum().is_finite()).then_some((y1, err_sq))
    }

    /// The attempted step is accepted: the remaining stages and the step's continuous
    /// extension, or `None` if one of them came out NaN or infinite.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn accept<'a, S: OdeSystem<N>>(
        &'a mut self,
        system: &mut S,
        t: f64,
        y: &'a SVector<f64, N>,
        y1: &'a SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        stats: &mut Stats,
    ) -> Option<Step<'a, T, K, D, N>> {
        debug_assert_eq!(self.k[0], *k1);
        if T::STEP_STAGES < K {
            self.evaluate(system, (t, y, h), &mut Some(*y1), T::STEP_STAGES..K);
            stats.rhs_evaluations += (K - T::STEP_STAGES) as u64;
            if !self.k[T::STEP_STAGES..].iter().all(|k| k.iter().all(|x| x.is_finite())) {
                return None;
            }
        }
        Some(Step { t0: t, h, y0: y, y1, k: &self.k, tableau: PhantomData })
    }
}

/// One accepted step: its ends and stages, borrowed; the continuous extension is formed when a
/// value is asked for, so that a run nobody samples pays nothing for it.
pub(crate) struct Step<'a, T, const K: usize, const D: usize, const N: usize> {
    t0: f64,
    h: f64,
    y0: &'a SVector<f64, N>,
    y1: &'a SVector<f64, N>,
    k: &'a [SVector<f64, N>; K],
    tableau: PhantomData<T>,
}

impl<T: Tableau<K, D>, const K: usize, const D: usize, const N: usize> Step<'_, T, K, D, N> {
    /// f(t0 + h, y1): the next step's first stage.
    pub(crate) fn fsal(&self) -> SVector<f64, N> {
        self.k[T::FSAL]
    }
}

impl<T: Tableau<K, D>, const K: usize, const D: usize, const N: usize> DenseOutput<N> for Step<'_, T, K, D, N> {
    fn t0(&self) -> f64 {
        self.t0
    }
    fn t1(&self) -> f64 {
        self.t0 + self.h
    }
    #[inline]
    fn eval(&self, t: f64) -> SVector<f64, N> {
        let (y, k, h) = (self.y0, self.k, self.h);
        let delta = self.y1 - y;
        let r2 = k[0] * h - delta;
        let r3 = delta - k[T::FSAL] * h - r2;
        let s = (t - self.t0) / h;
        let s1 = 1.0 - s;
        let row = |d: usize| {
            let mut p = SVector::<f64, N>::zeros();
            for j in 0..K {
                if T::DENSE_ROWS[d][j] != 0.0 {
                    p += k[j] * T::DENSE_ROWS[d][j];
                }
            }
            p * h
        };
        // p(s), innermost first: p_{D−1}, then p_d + (s or 1 − s) · p, alternating
        let mut p = row(D - 1);
        for d in (0..D - 1).rev() {
            p = row(d) + p * if d % 2 == 0 { s } else { s1 };
        }
        y + (delta + (r2 + (r3 + p * s1) * s) * s1) * s
    }
}
