//! Adaptive explicit Runge–Kutta integration with dense output and a terminal event: the
//! [`Integrator`] trait the simulator uses, and what every method shares (error norm, event
//! location, the adaptive loop; step-size control in `step_control`). Methods: [`Dopri5`] (Dormand–Prince 5(4), MATLAB's ode45 and SciPy's RK45) and
//! [`Dop853`] (Dormand–Prince 8(5,3)); [`Solver`] picks one at run time.
//!
//! Written here rather than taken from a crate: the candidates either lag on nalgebra
//! (ode_solvers), pull a CLI framework into the library (russell_ode) or are young
//! single-maintainer APIs (differential-equations); these files are small, allocation-free on
//! fixed-size states and tested against closed forms.

use nalgebra::SVector;

pub use super::dop853::Dop853;
pub use super::dopri5::Dopri5;
pub(crate) use super::step_control::StepControl;

/// dy/dt = f(t, y) for a state of N components.
pub trait OdeSystem<const N: usize> {
    /// f(t, y).
    fn rhs(&mut self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;
}

/// Error tolerances: a step is accepted when every component's local error is at most about
/// `atol + rtol |y|` (root-mean-square over components, as ode45 and DOPRI5 do).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, in the state's units.
    pub atol: f64,
}

/// Work done by the integrator (as ode45's 'Stats').
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct Stats {
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Steps accepted.
    pub accepted_steps: u64,
    /// Steps rejected by the error test.
    pub rejected_steps: u64,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.rhs_evaluations += o.rhs_evaluations;
        self.accepted_steps += o.accepted_steps;
        self.rejected_steps += o.rejected_steps;
    }
}

/// An accepted step [t0, t1] and its interpolant.
pub trait DenseOutput<const N: usize> {
    /// Start of the step [s].
    fn t0(&self) -> f64;
    /// End of the step [s].
    fn t1(&self) -> f64;
    /// The state at `t` in [t0, t1].
    fn eval(&self, t: f64) -> SVector<f64, N>;
}

/// g(t, y): the integration stops where it changes sign.
pub trait Event<const N: usize> {
    /// The event function; its sign at the start is the "inside" sign.
    fn value(&self, t: f64, y: &SVector<f64, N>) -> f64;
}

/// No event: run to the end.
pub struct NoEvent;

impl<const N: usize> Event<N> for NoEvent {
    fn value(&self, _: f64, _: &SVector<f64, N>) -> f64 {
        1.0
    }
}

/// How an integration ended normally.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ending<const N: usize> {
    /// Reached the requested end time.
    End {
        /// Final state.
        y: SVector<f64, N>,
    },
    /// The event function crossed zero.
    Event {
        /// Time of the crossing [s], located on the dense output.
        t: f64,
        /// State there.
        y: SVector<f64, N>,
    },
}

/// The integration could not go on.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum IntegrationError {
    /// The state or its rate became NaN or infinite.
    #[error("the state became non-finite at t = {t_s} s")]
    NonFinite {
        /// Time of the last good state [s].
        t_s: f64,
    },
    /// The step size fell below what floating point can resolve at this time.
    #[error("step size underflow at t = {t_s} s (h = {h_s:.3e} s): the problem is stiff or singular here")]
    StepSizeUnderflow {
        /// Time [s].
        t_s: f64,
        /// Step size [s].
        h_s: f64,
    },
    /// More steps than allowed.
    #[error("gave up after {steps} steps at t = {t_s} s")]
    TooManySteps {
        /// Time reached [s].
        t_s: f64,
        /// Steps taken.
        steps: u64,
    },
}

/// An adaptive integrator.
pub trait Integrator<const N: usize> {
    /// Integrates from (t0, y0) to `t_end` (> t0), or until `event` changes sign. `observer`
    /// sees every accepted step's dense output, in order, before the next step is taken.
    fn integrate<S, E, O>(
        &mut self,
        system: &mut S,
        t0: f64,
        y0: SVector<f64, N>,
        t_end: f64,
        event: &E,
        observer: O,
    ) -> Result<(Ending<N>, Stats), IntegrationError>
    where
        S: OdeSystem<N>,
        E: Event<N>,
        O: FnMut(&dyn DenseOutput<N>);
}

/// Mean of (x_i / (atol + rtol max(|a_i|, |b_i|)))²: the square of the scaled error norm.
/// Summed in four interleaved partial sums, not one running sum, so that the step-size control
/// that waits on it (on the critical path of every step) waits for three additions, not N.
pub(crate) fn mean_square_error<const N: usize>(
    x: &SVector<f64, N>,
    a: &SVector<f64, N>,
    b: &SVector<f64, N>,
    tol: Tolerances,
) -> f64 {
    let mut partial = [0.0; 4];
    for i in 0..N {
        let sk = tol.atol + tol.rtol * a[i].abs().max(b[i].abs());
        partial[i % 4] += (x[i] / sk).powi(2);
    }
    ((partial[0] + partial[2]) + (partial[1] + partial[3])) / N as f64
}

/// Root-mean-square of x_i / (atol + rtol max(|a_i|, |b_i|)).
pub(crate) fn error_norm<const N: usize>(
    x: &SVector<f64, N>,
    a: &SVector<f64, N>,
    b: &SVector<f64, N>,
    tol: Tolerances,
) -> f64 {
    mean_square_error(x, a, b, tol).sqrt()
}

/// Initial step size for a method of the given order (Hairer & Wanner, section II.4, "starting
/// step size", their HINIT): an explicit Euler step of 1 % of |y0| / |f0| estimates the second
/// derivative, then h^order · max(|f0|, |y''|) = 0.01, at most 100 times the Euler step and
/// `h_max`. Makes one evaluation of f, which the caller counts.
pub(crate) fn initial_step<S: OdeSystem<N>, const N: usize>(
    system: &mut S,
    t0: f64,
    y0: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    h_max: f64,
    tol: Tolerances,
    order: u32,
) -> f64 {
    let d0 = error_norm(y0, y0, y0, tol);
    let d1 = error_norm(f0, y0, y0, tol);
    let h0 = if d0 < 1e-10 || d1 < 1e-10 { 1e-6 } else { 0.01 * d0 / d1 }.min(h_max);
    let y1 = y0 + f0 * h0;
    let f1 = system.rhs(t0 + h0, &y1);
    let d2 = error_norm(&(f1 - f0), y0, y0, tol) / h0;
    let dmax = d1.max(d2);
    let h1 = if dmax <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / dmax).powf(1.0 / f64::from(order)) };
    (100.0 * h0).min(h1).min(h_max)
}

/// Locates the zero of g between the ends of an accepted step (Illinois false position on the
/// dense output), returning a time within 4 ulp-ish of the root.
fn locate_event<const N: usize, E: Event<N>>(step: &dyn DenseOutput<N>, event: &E, g0: f64, g1: f64) -> f64 {
    let (mut a, mut b, mut ga, mut gb) = (step.t0(), step.t1(), g0, g1);
    let mut side = 0i8;
    for _ in 0..100 {
        let t = (a * gb - b * ga) / (gb - ga);
        let t = if t.is_finite() && t > a && t < b { t } else { 0.5 * (a + b) };
        let g = event.value(t, &step.eval(t));
        if g == 0.0 {
            return t;
        }
        if (g > 0.0) == (ga > 0.0) {
            (a, ga) = (t, g);
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            (b, gb) = (t, g);
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
        if (b - a) <= 4.0 * f64::EPSILON * b.abs().max(1.0) {
            break;
        }
    }
    if ga.abs() < gb.abs() { a } else { b }
}

/// A step's dense output cut short at an event.
struct Truncated<'a, D> {
    step: &'a D,
    t1: f64,
}

impl<const N: usize, D: DenseOutput<N>> DenseOutput<N> for Truncated<'_, D> {
    fn t0(&self) -> f64 {
        self.step.t0()
    }
    fn t1(&self) -> f64 {
        self.t1
    }
    fn eval(&self, t: f64) -> SVector<f64, N> {
        self.step.eval(t)
    }
}

/// What every method does with an accepted step ending at `y1`: look for a sign change of the
/// event function across it (`g_prev` is its value at the step's start, updated here), and show
/// the step to the observer — cut at the event if there is one. Returns the ending when the
/// event fired.
pub(crate) fn accept_step<const N: usize, D, E, O>(
    step: &D,
    y1: &SVector<f64, N>,
    event: &E,
    g_prev: &mut f64,
    observer: &mut O,
) -> Option<Ending<N>>
where
    D: DenseOutput<N>,
    E: Event<N>,
    O: FnMut(&dyn DenseOutput<N>),
{
    let t1 = step.t1();
    let g1 = event.value(t1, y1);
    if (g1 > 0.0) != (*g_prev > 0.0) || g1 == 0.0 {
        let te = if g1 == 0.0 { t1 } else { locate_event(step, event, *g_prev, g1) };
        observer(&Truncated { step, t1: te });
        return Some(Ending::Event { t: te, y: step.eval(te) });
    }
    observer(step);
    *g_prev = g1;
    None
}

/// The stages of one explicit Runge–Kutta pair, as the adaptive driver [`drive`] shared by
/// [`Dopri5`] and [`Dop853`] calls them. The method keeps its stage derivatives between
/// [`attempt`](Stages::attempt) and [`accept`](Stages::accept).
pub(crate) trait Stages<const N: usize> {
    /// The continuous extension of an accepted step; it may borrow the method's stages and the
    /// step's ends, and build its interpolant only when asked for a value.
    type Step<'a>: DenseOutput<N>
    where
        Self: 'a;
    /// Order, for the initial step size.
    const ORDER: u32;

    /// A step of size `h` from (t, y), with k1 = f(t, y): the new state and the square of its
    /// scaled error (accepted if ≤ 1), or `None` if a number came out NaN or infinite. Counts
    /// its evaluations.
    #[allow(clippy::too_many_arguments)]
    fn attempt<S: OdeSystem<N>>(
        &mut self,
        system: &mut S,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        tol: Tolerances,
        stats: &mut Stats,
    ) -> Option<(SVector<f64, N>, f64)>;

    /// The attempted step is accepted: its continuous extension and f(t + h, y1) (the next step's
    /// k1), or `None` if a number came out NaN or infinite. Counts its evaluations.
    #[allow(clippy::too_many_arguments)]
    fn accept<'a, S: OdeSystem<N>>(
        &'a mut self,
        system: &mut S,
        t: f64,
        y: &'a SVector<f64, N>,
        y1: &'a SVector<f64, N>,
        k1: &'a SVector<f64, N>,
        h: f64,
        stats: &mut Stats,
    ) -> Option<(Self::Step<'a>, SVector<f64, N>)>;
}

/// The limits of one integration: tolerances, largest step [s] (`None`: the whole span) and
/// step budget.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Limits {
    pub(crate) tolerances: Tolerances,
    pub(crate) max_step_s: Option<f64>,
    pub(crate) max_steps: u64,
}

/// The adaptive loop of Hairer's codes, for any [`Stages`]: initial step, the last step cut to
/// end on `t_end`, rejection and retry under `control`, NaN and infinity treated as a failed
/// step, dense output and the terminal event after every accepted step, FSAL.
///
/// On a CPU with AVX the loop runs compiled for it ([`drive_avx`]), the stages and the
/// right-hand side inlined into it; elsewhere as SSE2 code.
#[allow(clippy::too_many_arguments)]
pub(crate) fn drive<M, S, E, O, const N: usize>(
    method: &mut M,
    control: StepControl,
    limits: Limits,
    system: &mut S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    event: &E,
    observer: O,
) -> Result<(Ending<N>, Stats), IntegrationError>
where
    M: Stages<N>,
    S: OdeSystem<N>,
    E: Event<N>,
    O: FnMut(&dyn DenseOutput<N>),
{
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX (just checked), all `drive_avx` requires
        return unsafe { drive_avx(method, control, limits, system, t0, y0, t_end, event, observer) };
    }
    drive_loop(method, control, limits, system, t0, y0, t_end, event, observer)
}

/// [`drive_loop`] compiled for AVX. Its three-operand instructions spare most of the register
/// copies that SSE2's two-operand ones need around every stage (case 2 of seed 001: 17 % fewer
/// instructions, 1-9 % faster). Rust fuses no multiply with an add, so the results are the same
/// bits as SSE2's.
///
/// It takes the references as arguments, as [`drive`] and [`drive_loop`] do, rather than one
/// struct of them: that was tried and took 4 % more instructions in the right-hand side, most
/// likely because references read from fields lose the compiler's knowledge that `system`
/// aliases nothing.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[allow(clippy::too_many_arguments)]
fn drive_avx<M, S, E, O, const N: usize>(
    method: &mut M,
    control: StepControl,
    limits: Limits,
    system: &mut S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    event: &E,
    observer: O,
) -> Result<(Ending<N>, Stats), IntegrationError>
where
    M: Stages<N>,
    S: OdeSystem<N>,
    E: Event<N>,
    O: FnMut(&dyn DenseOutput<N>),
{
    drive_loop(method, control, limits, system, t0, y0, t_end, event, observer)
}

/// The body of [`drive`], inlined into each instruction set's copy (SSE2 code where the caller
/// is, as in the test that holds the AVX copy to its bits).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn drive_loop<M, S, E, O, const N: usize>(
    method: &mut M,
    mut control: StepControl,
    limits: Limits,
    system: &mut S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    event: &E,
    mut observer: O,
) -> Result<(Ending<N>, Stats), IntegrationError>
where
    M: Stages<N>,
    S: OdeSystem<N>,
    E: Event<N>,
    O: FnMut(&dyn DenseOutput<N>),
{
    let tol = limits.tolerances;
    let mut stats = Stats::default();
    let h_max = limits.max_step_s.unwrap_or(t_end - t0).min(t_end - t0);
    let (mut t, mut y) = (t0, y0);
    let mut k1 = system.rhs(t, &y);
    stats.rhs_evaluations += 1;
    if !k1.iter().all(|x| x.is_finite()) {
        return Err(IntegrationError::NonFinite { t_s: t });
    }
    let mut g_prev = event.value(t, &y);
    let mut h = initial_step(system, t, &y, &k1, h_max, tol, M::ORDER);
    stats.rhs_evaluations += 1;
    loop {
        if stats.accepted_steps + stats.rejected_steps >= limits.max_steps {
            return Err(IntegrationError::TooManySteps { t_s: t, steps: limits.max_steps });
        }
        if h < 10.0 * f64::EPSILON * t.abs().max(1e-300) {
            return Err(IntegrationError::StepSizeUnderflow { t_s: t, h_s: h });
        }
        let last = t + 1.01 * h >= t_end;
        if last {
            h = t_end - t;
        }
        let Some((y1, err_sq)) = method.attempt(system, t, &y, &k1, h, tol, &mut stats) else {
            h = control.failed(t, h, &mut stats)?;
            continue;
        };
        if err_sq > 1.0 {
            stats.rejected_steps += 1;
            h = control.rejected(err_sq, h);
            continue;
        }
        let k_next = {
            let Some((step, k_next)) = method.accept(system, t, &y, &y1, &k1, h, &mut stats) else {
                h = control.failed(t, h, &mut stats)?;
                continue;
            };
            stats.accepted_steps += 1;
            if let Some(ending) = accept_step(&step, &y1, event, &mut g_prev, &mut observer) {
                return Ok((ending, stats));
            }
            k_next
        };
        let h_new = control.accepted(err_sq, h);
        t += h;
        y = y1;
        k1 = k_next;
        if last {
            return Ok((Ending::End { y }, stats));
        }
        h = h_new.min(h_max);
    }
}

/// The integration methods a scenario can ask for.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Dormand–Prince 5(4) ([`Dopri5`]): ode45's and RK45's method; the default.
    #[default]
    Dopri5,
    /// Dormand–Prince 8(5,3) ([`Dop853`]): fewer steps at tight tolerances on smooth problems.
    Dop853,
}

/// A method with its tolerances, chosen at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solver {
    /// Which method.
    pub method: Method,
    /// Its tolerances.
    pub tolerances: Tolerances,
}

impl<const N: usize> Integrator<N> for Solver {
    fn integrate<S, E, O>(
        &mut self,
        system: &mut S,
        t0: f64,
        y0: SVector<f64, N>,
        t_end: f64,
        event: &E,
        observer: O,
    ) -> Result<(Ending<N>, Stats), IntegrationError>
    where
        S: OdeSystem<N>,
        E: Event<N>,
        O: FnMut(&dyn DenseOutput<N>),
    {
        match self.method {
            Method::Dopri5 => Dopri5::new(self.tolerances).integrate(system, t0, y0, t_end, event, observer),
            Method::Dop853 => Dop853::new(self.tolerances).integrate(system, t0, y0, t_end, event, observer),
        }
    }
}
