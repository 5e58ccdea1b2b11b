//! The adaptive loop of Hairer's codes (Hairer, Nørsett & Wanner, *Solving ODEs I*, II.4), for
//! any [`RungeKutta`] method: the initial step, the last step cut to end on `t_end`, rejection
//! and retry under the step-size control, NaN and infinity treated as a failed step, dense
//! output and the terminal event after every accepted step, first-same-as-last.

use multiversion::multiversion;
use nalgebra::SVector;

use super::events::accept_step;
use super::runge_kutta::{RungeKutta, Stages, Tableau};
use super::step_control::{StepControl, mean_square_error};
use super::{DenseOutput, Ending, Event, IntegrationError, Integrator, OdeSystem, Stats, Tolerances};

/// Initial step size for a method of the given order (Hairer & Wanner, section II.4, "starting
/// step size", their HINIT): an explicit Euler step of 1 % of |y0| / |f0| estimates the second
/// derivative, then h^order · max(|f0|, |y''|) = 0.01, at most 100 times the Euler step and
/// `h_max`. Makes one evaluation of f, which the caller counts.
fn initial_step<S: OdeSystem<N>, const N: usize>(
    system: &mut S,
    t0: f64,
    y0: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    h_max: f64,
    tol: Tolerances,
    order: u32,
) -> f64 {
    let norm = |x: &SVector<f64, N>| mean_square_error(x, y0, y0, tol).sqrt();
    let (d0, d1) = (norm(y0), norm(f0));
    let h0 = if d0 < 1e-10 || d1 < 1e-10 { 1e-6 } else { 0.01 * d0 / d1 }.min(h_max);
    let f1 = system.rhs(t0 + h0, &(y0 + f0 * h0));
    let d2 = norm(&(f1 - f0)) / h0;
    let dmax = d1.max(d2);
    let h1 = if dmax <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / dmax).powf(1.0 / f64::from(order)) };
    (100.0 * h0).min(h1).min(h_max)
}

/// Integrates with `method` from (t0, y0) to `t_end`, or to the event (see
/// [`Integrator::integrate`](super::Integrator::integrate)).
///
/// On a CPU with AVX the loop runs compiled for it (`multiversion` dispatches at run time),
/// with the stages and the right-hand side inlined: its three-operand instructions spare most
/// of the register copies SSE2's two-operand ones need around every stage, 10-14 % of case 2's
/// time (0.350 → 0.305 ms median, paired rounds, `cargo bench --bench sim`, 2026-12-20). Rust
/// fuses no multiply with an add, so both copies compute the same numbers.
#[multiversion(targets("x86_64+avx"))]
pub(crate) fn drive<T, S, E, O, const K: usize, const D: usize, const N: usize>(
    method: &RungeKutta<T, K, D>,
    system: &mut S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    event: &E,
    mut observer: O,
) -> Result<(Ending<N>, Stats), IntegrationError>
where
    T: Tableau<K, D>,
    S: OdeSystem<N>,
    E: Event<N>,
    O: FnMut(&dyn DenseOutput<N>),
{
    let tol = method.tolerances;
    let mut control = StepControl::new(T::CONTROL);
    let mut stages = Stages::<T, K, D, N>::new();
    let mut stats = Stats::default();
    let h_max = method.max_step_s.unwrap_or(t_end - t0).min(t_end - t0);
    let (mut t, mut y) = (t0, y0);
    let mut k1 = system.rhs(t, &y);
    stats.rhs_evaluations += 1;
    if !k1.iter().all(|x| x.is_finite()) {
        return Err(IntegrationError::NonFinite { t_s: t });
    }
    let mut g_prev = event.value(t, &y);
    let mut h = initial_step(system, t, &y, &k1, h_max, tol, T::ORDER);
    stats.rhs_evaluations += 1;
    loop {
        if stats.accepted_steps + stats.rejected_steps >= method.max_steps {
            return Err(IntegrationError::TooManySteps { t_s: t, steps: method.max_steps });
        }
        if h < 10.0 * f64::EPSILON * t.abs().max(1e-300) {
            return Err(IntegrationError::StepSizeUnderflow { t_s: t, h_s: h });
        }
        let last = t + 1.01 * h >= t_end;
        if last {
            h = t_end - t;
        }
        let Some((y1, err_sq)) = stages.attempt(system, t, &y, &k1, h, tol, &mut stats) else {
            h = control.failed(t, h, &mut stats)?;
            continue;
        };
        if err_sq > 1.0 {
            stats.rejected_steps += 1;
            h = control.rejected(err_sq, h);
            continue;
        }
        let Some(step) = stages.accept(system, t, &y, &y1, &k1, h, &mut stats) else {
            h = control.failed(t, h, &mut stats)?;
            continue;
        };
        stats.accepted_steps += 1;
        if let Some(ending) = accept_step(&step, &y1, event, &mut g_prev, &mut observer) {
            return Ok((ending, stats));
        }
        let k_next = step.fsal();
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

/// Every [`RungeKutta`] method integrates by [`drive`].
impl<T: Tableau<K, D>, const K: usize, const D: usize, const N: usize> Integrator<N> for RungeKutta<T, K, D> {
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
        drive(self, system, t0, y0, t_end, event, observer)
    }
}
