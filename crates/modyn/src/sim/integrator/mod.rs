//! Adaptive explicit Runge–Kutta integration with dense output and a terminal event, for the
//! simulators: one generic method over a coefficient table ([`RungeKutta`], [`runge_kutta`]),
//! the tables of Dormand–Prince 5(4) ([`Dopri5`]: MATLAB's ode45, SciPy's RK45) and 8(5,3)
//! ([`Dop853`]) ([`tableaus`]), the adaptive loop ([`driver`]), step-size control
//! ([`step_control`]) and event location ([`events`]). [`Solver`] picks a method at run time.
//!
//! Written here rather than taken from a crate: the candidates either lag on nalgebra
//! (ode_solvers), pull a CLI framework into the library (russell_ode) or are young
//! single-maintainer APIs (differential-equations); these files are small, allocation-free on
//! fixed-size states and tested against closed forms.

use nalgebra::SVector;

mod driver;
mod events;
pub mod rosenbrock;
pub mod runge_kutta;
mod step_control;
pub mod tableaus;
#[cfg(test)]
mod tests;

pub use runge_kutta::RungeKutta;
pub use tableaus::{Dop853, Dopri5};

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
    #[error("the state became non-finite at t = {} s", crate::math::units::shortest(*t_s))]
    NonFinite {
        /// Time of the last good state [s].
        t_s: f64,
    },
    /// The step size fell below what floating point can resolve at this time.
    #[error(
        "step size underflow at t = {} s (h = {h_s:.3e} s): the motion changes faster than a step can \
         follow — the problem is stiff or singular here; look for an input (force, torque, damping) far too \
         large for the model's masses and inertias, or a configuration where the mass matrix is singular",
        crate::math::units::shortest(*t_s)
    )]
    StepSizeUnderflow {
        /// Time [s].
        t_s: f64,
        /// Step size [s].
        h_s: f64,
    },
    /// More steps than allowed.
    #[error(
        "gave up after {steps} steps at t = {} s: the motion needs more steps than allowed; shorten \
         t_end_s, loosen rtol / atol, or look for an input that makes the motion oscillate very fast",
        crate::math::units::shortest(*t_s)
    )]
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
