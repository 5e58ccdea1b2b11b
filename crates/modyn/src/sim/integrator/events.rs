//! Terminal events: after every accepted step, a sign change of the event function across the
//! step stops the integration at its zero, located on the step's dense output.

use super::{DenseOutput, Ending, Event};
use crate::math::roots::illinois;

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
    fn eval(&self, t: f64) -> nalgebra::SVector<f64, N> {
        self.step.eval(t)
    }
}

/// What every method does with an accepted step ending at `y1`: look for a sign change of the
/// event function across it (`g_prev` is its value at the step's start, updated here), and show the
/// step to the observer — cut at the event if there is one, located to a few ulp of the step's
/// end time. Returns the ending when the event fired.
pub(crate) fn accept_step<const N: usize, D, E, O>(
    step: &D,
    y1: &nalgebra::SVector<f64, N>,
    event: &E,
    g_prev: &mut f64,
    observer: &mut O,
) -> Option<Ending<N>>
where
    D: DenseOutput<N>,
    E: Event<N>,
    O: FnMut(&dyn DenseOutput<N>),
{
    let (t0, t1) = (step.t0(), step.t1());
    let g1 = event.value(t1, y1);
    if (g1 > 0.0) != (*g_prev > 0.0) || g1 == 0.0 {
        let tol = 4.0 * f64::EPSILON * t1.abs().max(1.0);
        let te = illinois(|t| event.value(t, &step.eval(t)), [t0, t1], [*g_prev, g1], tol);
        observer(&Truncated { step, t1: te });
        return Some(Ending::Event { t: te, y: step.eval(te) });
    }
    observer(step);
    *g_prev = g1;
    None
}
