//! A linearly implicit (Rosenbrock-W) method with step-size control, for stiff systems of a few
//! components: ROS34PW2 of Rang & Angermann (BIT 45:761, 2005), 4 stages, order 3 with an
//! embedded order-2 solution, L-stable and stiffly accurate. As a W-method it keeps its order
//! with an approximate Jacobian (a finite difference, or one held over a step's retries).
//!
//! One step from (t, y) with h, J ≈ ∂f/∂y(t, y), f_t ≈ ∂f/∂t(t, y):
//!
//! ```text
//!     (I − h γ J) k_i = h f(t + c_i h, y + Σ_{j<i} a_ij k_j) + h J Σ_{j<i} g_ij k_j + h² γ_i f_t
//!     y1 = y + Σ b_i k_i,   ŷ1 = y + Σ b̂_i k_i,   err = y1 − ŷ1,   γ_i = γ + Σ_{j<i} g_ij
//! ```
//!
//! (Hairer & Wanner, *Solving ODEs II*, IV.7, eq 7.4, with their γ_ij = g_ij). One LU
//! factorisation of I − h γ J per attempt; four evaluations of f, the first being f(t, y),
//! which the previous step's dense output already needed. The dense output is the cubic Hermite
//! interpolant of y0, y1, f(t0, y0), f(t1, y1), third order like the method. Step control is
//! the explicit methods' ([`super::step_control`]) with the exponent 1/3 of the embedded order 2.
//!
//! Written for `sim::climb`, whose regularised friction law makes the slip velocity relax
//! 10⁴–10⁵ times faster than the climb itself.

use nalgebra::{SMatrix, SVector};

use super::events::accept_step;
use super::step_control::{Control, StepControl, mean_square_error};
use super::{DenseOutput, Ending, Event, IntegrationError, OdeSystem, Stats, Tolerances};

/// An ODE with (approximate) derivatives for a linearly implicit method.
pub trait StiffSystem<const N: usize>: OdeSystem<N> {
    /// ∂f/∂y at (t, y), where `f` = f(t, y). Default: forward differences, one evaluation of f
    /// per column, increment √ε · max(|y_j|, 1e-5).
    fn jacobian(&mut self, t: f64, y: &SVector<f64, N>, f: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        forward_difference_jacobian(self, t, y, f, 0..N)
    }

    /// Whether f does not depend on t explicitly (then ∂f/∂t is not formed). Default: false.
    fn autonomous(&self) -> bool {
        false
    }

    /// How many trailing components are quadratures, ∫ g(t, y) dt, that no component of f
    /// depends on (their columns of ∂f/∂y are zero). Default: 0. The linear system is then
    /// block triangular, and only its leading (N − Q) × (N − Q) block is factorised: the
    /// quadratures' increments follow by a product (an energy ledger costs next to nothing).
    fn quadratures(&self) -> usize {
        0
    }
}

/// Forward-difference columns `columns` of ∂f/∂y (the others are zero), `f` = f(t, y).
pub fn forward_difference_jacobian<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &mut S,
    t: f64,
    y: &SVector<f64, N>,
    f: &SVector<f64, N>,
    columns: std::ops::Range<usize>,
) -> SMatrix<f64, N, N> {
    let mut jac = SMatrix::<f64, N, N>::zeros();
    for j in columns {
        let delta = f64::EPSILON.sqrt() * y[j].abs().max(1e-5);
        let mut yp = *y;
        yp[j] += delta;
        let delta = yp[j] - y[j]; // the increment actually represented
        let fp = system.rhs(t, &yp);
        jac.set_column(j, &((fp - f) / delta));
    }
    jac
}

/// ROS34PW2's coefficients (Rang & Angermann 2005, table 3.3), as printed to 17 digits.
#[allow(clippy::excessive_precision)] // as printed
mod ros34pw2 {
    pub const GAMMA: f64 = 4.3586652150845900e-1;
    pub const C: [f64; 4] = [0.0, 8.7173304301691801e-1, 7.3157995778885237e-1, 1.0];
    pub const A: [[f64; 4]; 4] = [
        [0.0; 4],
        [8.7173304301691801e-1, 0.0, 0.0, 0.0],
        [8.4457060015369423e-1, -1.1299064236484185e-1, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ];
    pub const G: [[f64; 4]; 4] = [
        [0.0; 4],
        [-8.7173304301691801e-1, 0.0, 0.0, 0.0],
        [-9.0338057013044082e-1, 5.4180672388095326e-2, 0.0, 0.0],
        [2.4212380706095346e-1, -1.2232505839045147, 5.4526025533510214e-1, 0.0],
    ];
    pub const B: [f64; 4] = [2.4212380706095346e-1, -1.2232505839045147, 1.5452602553351020, 4.3586652150845900e-1];
    pub const B_HAT: [f64; 4] = [3.7810903145819369e-1, -9.6042292212423178e-2, 0.5, 2.1793326075422950e-1];
}

/// Hairer's controller constants for an embedded order 2 (error ∝ h³).
const CONTROL: Control = Control { expo: 1.0 / 3.0, beta: 0.0, safety: 0.9, fac_min: 0.2, fac_max: 6.0 };

/// The Rosenbrock-W method ROS34PW2 with its tolerances and limits.
///
/// ```
/// use modyn::sim::integrator::rosenbrock::{Rosenbrock, StiffSystem};
/// use modyn::sim::integrator::{Ending, NoEvent, OdeSystem, Tolerances};
/// use nalgebra::SVector;
/// // y' = −1e6 (y − cos t) − sin t: stiff, with the solution y = cos t from y(0) = 1
/// struct ProtheroRobinson;
/// impl OdeSystem<1> for ProtheroRobinson {
///     fn rhs(&mut self, t: f64, y: &SVector<f64, 1>) -> SVector<f64, 1> {
///         SVector::from([-1e6 * (y[0] - t.cos()) - t.sin()])
///     }
/// }
/// impl StiffSystem<1> for ProtheroRobinson {}
/// let mut method = Rosenbrock::new(Tolerances { rtol: 1e-8, atol: 1e-10 });
/// let (end, stats) = method.integrate(&mut ProtheroRobinson, 0.0, SVector::from([1.0]), 2.0, &NoEvent, |_| {}).unwrap();
/// let Ending::End { y } = end else { unreachable!() };
/// assert!((y[0] - 2f64.cos()).abs() < 1e-8);
/// assert!(stats.accepted_steps < 2_000); // an explicit method would need about 2e6
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Rosenbrock {
    /// Tolerances.
    pub tolerances: Tolerances,
    /// Largest step [s]; `None` means the whole span.
    pub max_step_s: Option<f64>,
    /// Step budget per call.
    pub max_steps: u64,
    /// First step to try [s]; `None`: estimated (and after each call, the step the last one
    /// would have continued with, so that a caller integrating piece after piece does not
    /// start each piece from scratch).
    pub next_step_s: Option<f64>,
    /// Jacobian evaluations so far (over all calls).
    pub jacobian_evaluations: u64,
}

impl Rosenbrock {
    /// With default limits: no largest step, ten million steps, the first step estimated.
    pub fn new(tolerances: Tolerances) -> Rosenbrock {
        Rosenbrock { tolerances, max_step_s: None, max_steps: 10_000_000, next_step_s: None, jacobian_evaluations: 0 }
    }

    /// Integrates from (t0, y0) to `t_end` (> t0), or until `event` changes sign, showing every
    /// accepted step's dense output to `observer` (as [`super::Integrator::integrate`]).
    pub fn integrate<S, E, O, const N: usize>(
        &mut self,
        system: &mut S,
        t0: f64,
        y0: SVector<f64, N>,
        t_end: f64,
        event: &E,
        mut observer: O,
    ) -> Result<(Ending<N>, Stats), IntegrationError>
    where
        S: StiffSystem<N>,
        E: Event<N>,
        O: FnMut(&dyn DenseOutput<N>),
    {
        use ros34pw2::*;
        let tol = self.tolerances;
        let mut control = StepControl::new(CONTROL);
        let mut stats = Stats::default();
        let span = t_end - t0;
        let h_max = self.max_step_s.unwrap_or(span).min(span);
        let (mut t, mut y) = (t0, y0);
        let mut f0 = system.rhs(t, &y);
        stats.rhs_evaluations += 1;
        if !f0.iter().all(|x| x.is_finite()) {
            return Err(IntegrationError::NonFinite { t_s: t });
        }
        let mut g_prev = event.value(t, &y);
        let mut h = match self.next_step_s {
            Some(h) if h > 0.0 => h.min(h_max),
            _ => {
                // h |f| ≈ 1e-3 of the tolerance scale's inverse: a cautious start the control corrects
                let norm = mean_square_error(&f0, &y, &y, tol).sqrt();
                if norm > 0.0 { (1e-3 / norm).min(h_max) } else { 1e-3 * h_max }
            }
        };
        let mut steps = 0u64;
        loop {
            let jac = system.jacobian(t, &y, &f0);
            self.jacobian_evaluations += 1;
            let f_t = if system.autonomous() {
                SVector::<f64, N>::zeros()
            } else {
                let dt = f64::EPSILON.sqrt() * t.abs().max(1e-5);
                let t1 = t + dt;
                stats.rhs_evaluations += 1;
                (system.rhs(t1, &y) - f0) / (t1 - t)
            };
            // retries at this point reuse J and f_t
            let (y1, err_sq, h_used, last) = loop {
                if steps >= self.max_steps {
                    return Err(IntegrationError::TooManySteps { t_s: t, steps: self.max_steps });
                }
                if h < 10.0 * f64::EPSILON * t.abs().max(1e-300) {
                    return Err(IntegrationError::StepSizeUnderflow { t_s: t, h_s: h });
                }
                steps += 1;
                let last = t + 1.01 * h >= t_end;
                if last {
                    h = t_end - t;
                }
                let matrix = SMatrix::<f64, N, N>::identity() - jac * (h * GAMMA);
                let Some(lu) = Lu::factor(matrix, N - system.quadratures().min(N)) else {
                    h = control.failed(t, h, &mut stats)?;
                    continue;
                };
                let mut k = [SVector::<f64, N>::zeros(); 4];
                let mut finite = true;
                for i in 0..4 {
                    let mut arg = y;
                    let mut coupling = SVector::<f64, N>::zeros();
                    for j in 0..i {
                        if A[i][j] != 0.0 {
                            arg += k[j] * A[i][j];
                        }
                        coupling += k[j] * G[i][j];
                    }
                    let fi = if i == 0 {
                        f0
                    } else {
                        stats.rhs_evaluations += 1;
                        system.rhs(t + C[i] * h, &arg)
                    };
                    let gamma_i = GAMMA + G[i].iter().sum::<f64>();
                    let rhs = fi * h + jac * coupling * h + f_t * (h * h * gamma_i);
                    k[i] = lu.solve(rhs);
                    finite &= k[i].iter().all(|x| x.is_finite());
                }
                if !finite {
                    h = control.failed(t, h, &mut stats)?;
                    continue;
                }
                let mut y1 = y;
                let mut err = SVector::<f64, N>::zeros();
                for i in 0..4 {
                    y1 += k[i] * B[i];
                    err += k[i] * (B[i] - B_HAT[i]);
                }
                let err_sq = mean_square_error(&err, &y, &y1, tol);
                if !err_sq.is_finite() {
                    h = control.failed(t, h, &mut stats)?;
                    continue;
                }
                if err_sq > 1.0 {
                    stats.rejected_steps += 1;
                    h = control.rejected(err_sq, h);
                    continue;
                }
                break (y1, err_sq, h, last);
            };
            let f1 = system.rhs(t + h_used, &y1);
            stats.rhs_evaluations += 1;
            if !f1.iter().all(|x| x.is_finite()) {
                h = control.failed(t, h_used, &mut stats)?;
                continue;
            }
            stats.accepted_steps += 1;
            let step = Hermite { t0: t, h: h_used, y0: y, y1, f0, f1 };
            let h_new = control.accepted(err_sq, h_used).min(h_max);
            self.next_step_s = Some(if last { h_new.max(h_used) } else { h_new });
            if let Some(ending) = accept_step(&step, &y1, event, &mut g_prev, &mut observer) {
                return Ok((ending, stats));
            }
            t += h_used;
            y = y1;
            f0 = f1;
            if last {
                return Ok((Ending::End { y }, stats));
            }
            h = h_new;
        }
    }
}

/// An LU factorisation with partial pivoting of a small matrix, on the stack (nalgebra's
/// needs trait bounds a const-generic N cannot state); of its leading d × d block when the
/// matrix is [[A, 0], [B, I]] (d leading rows and columns).
struct Lu<const N: usize> {
    lu: SMatrix<f64, N, N>,
    pivot: [usize; N],
    d: usize,
}

impl<const N: usize> Lu<N> {
    /// P A = L U of the leading d × d block (the rest being [B, I] below it and 0 beside it),
    /// or `None` when a pivot is zero or not finite (singular to working precision).
    fn factor(mut a: SMatrix<f64, N, N>, d: usize) -> Option<Lu<N>> {
        let mut pivot = [0usize; N];
        for (k, p) in pivot.iter_mut().enumerate().skip(d) {
            *p = k;
        }
        for k in 0..d {
            let (p, max) = (k..d).map(|i| (i, a[(i, k)].abs())).fold((k, -1.0), |b, c| if c.1 > b.1 { c } else { b });
            if !(max > 0.0 && max.is_finite()) {
                return None;
            }
            pivot[k] = p;
            if p != k {
                a.swap_rows(k, p);
            }
            let pivot_value = a[(k, k)];
            for i in k + 1..d {
                let l = a[(i, k)] / pivot_value;
                a[(i, k)] = l;
                if l != 0.0 {
                    for j in k + 1..d {
                        a[(i, j)] -= l * a[(k, j)];
                    }
                }
            }
        }
        Some(Lu { lu: a, pivot, d })
    }

    /// x with A x = b.
    fn solve(&self, mut b: SVector<f64, N>) -> SVector<f64, N> {
        let d = self.d;
        for k in 0..d {
            b.swap_rows(k, self.pivot[k]);
        }
        for i in 0..d {
            let mut s = b[i];
            for j in 0..i {
                s -= self.lu[(i, j)] * b[j];
            }
            b[i] = s;
        }
        for i in (0..d).rev() {
            let mut s = b[i];
            for j in i + 1..d {
                s -= self.lu[(i, j)] * b[j];
            }
            b[i] = s / self.lu[(i, i)];
        }
        // the rows below: B x_d + x_q = b_q (B untouched by the factorisation)
        for i in d..N {
            let mut s = b[i];
            for j in 0..d {
                s -= self.lu[(i, j)] * b[j];
            }
            b[i] = s;
        }
        b
    }
}

/// The cubic Hermite interpolant of an accepted step.
struct Hermite<const N: usize> {
    t0: f64,
    h: f64,
    y0: SVector<f64, N>,
    y1: SVector<f64, N>,
    f0: SVector<f64, N>,
    f1: SVector<f64, N>,
}

impl<const N: usize> DenseOutput<N> for Hermite<N> {
    fn t0(&self) -> f64 {
        self.t0
    }
    fn t1(&self) -> f64 {
        self.t0 + self.h
    }
    fn eval(&self, t: f64) -> SVector<f64, N> {
        let s = (t - self.t0) / self.h;
        let (s2, s3) = (s * s, s * s * s);
        let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
        let h10 = s3 - 2.0 * s2 + s;
        let h01 = -2.0 * s3 + 3.0 * s2;
        let h11 = s3 - s2;
        self.y0 * h00 + self.f0 * (h10 * self.h) + self.y1 * h01 + self.f1 * (h11 * self.h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::integrator::NoEvent;

    /// y' = −λ (y − cos t) − sin t, exact y = cos t from y(0) = 1 (Prothero & Robinson 1974).
    struct ProtheroRobinson(f64);
    impl OdeSystem<1> for ProtheroRobinson {
        fn rhs(&mut self, t: f64, y: &SVector<f64, 1>) -> SVector<f64, 1> {
            SVector::from([-self.0 * (y[0] - t.cos()) - t.sin()])
        }
    }
    impl StiffSystem<1> for ProtheroRobinson {}

    /// x'' = −x as (x, v), with the exact Jacobian.
    struct Oscillator;
    impl OdeSystem<2> for Oscillator {
        fn rhs(&mut self, _: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
            SVector::from([y[1], -y[0]])
        }
    }
    impl StiffSystem<2> for Oscillator {
        fn jacobian(&mut self, _: f64, _: &SVector<f64, 2>, _: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
            SMatrix::<f64, 2, 2>::new(0.0, 1.0, -1.0, 0.0)
        }
        fn autonomous(&self) -> bool {
            true
        }
    }

    fn end<const N: usize>(r: Result<(Ending<N>, Stats), IntegrationError>) -> (SVector<f64, N>, Stats) {
        let (e, s) = r.unwrap();
        let Ending::End { y } = e else { panic!("no event") };
        (y, s)
    }

    #[test]
    fn lu_solves_with_pivoting() {
        let a = SMatrix::<f64, 3, 3>::new(0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 4.0);
        let x = SVector::from([1.0, -2.0, 0.5]);
        let got = Lu::factor(a, 3).unwrap().solve(a * x);
        assert!((got - x).norm() < 1e-14, "{got}");
        assert!(Lu::factor(SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 4.0), 2).is_none());
        // block triangular [[A, 0], [B, I]]: the leading block alone is factorised
        let b = SMatrix::<f64, 3, 3>::new(0.0, 2.0, 0.0, 1.0, 1.0, 0.0, 3.0, -1.0, 1.0);
        let got = Lu::factor(b, 2).unwrap().solve(b * x);
        assert!((got - x).norm() < 1e-14, "{got}");
    }

    #[test]
    fn the_coefficients_are_consistent() {
        use ros34pw2::*;
        assert!((B.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!((B_HAT.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        for i in 0..4 {
            assert!((A[i].iter().sum::<f64>() - C[i]).abs() < 1e-15, "row {i}");
        }
        // stiffly accurate: the last stage's argument plus its increment is y1
        assert_eq!(A[3], [0.0, 0.0, 1.0, 0.0]);
    }

    #[test]
    fn oscillator_converges_at_third_order_with_a_fixed_step() {
        let run = |h: f64| {
            let mut m = Rosenbrock::new(Tolerances { rtol: 1.0, atol: 1.0 });
            m.max_step_s = Some(h);
            m.next_step_s = Some(h);
            let (y, _) = end(m.integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 2.0, &NoEvent, |_| {}));
            (y - SVector::from([2f64.cos(), -2f64.sin()])).norm()
        };
        let (e1, e2) = (run(0.02), run(0.01));
        let order = (e1 / e2).log2();
        assert!((2.8..3.3).contains(&order), "order {order}: {e1} {e2}");
    }

    #[test]
    fn a_stiff_non_autonomous_problem_is_accurate_in_few_steps() {
        for (lambda, rtol) in [(1e3, 1e-6), (1e6, 1e-6), (1e9, 1e-9)] {
            let mut m = Rosenbrock::new(Tolerances { rtol, atol: rtol * 1e-2 });
            let mut worst = 0.0f64;
            let (y, stats) =
                end(m.integrate(&mut ProtheroRobinson(lambda), 0.0, SVector::from([1.0]), 10.0, &NoEvent, |s| {
                    for k in 1..4 {
                        let t = s.t0() + (s.t1() - s.t0()) * k as f64 / 4.0;
                        worst = worst.max((s.eval(t)[0] - t.cos()).abs());
                    }
                }));
            assert!((y[0] - 10f64.cos()).abs() < 20.0 * rtol, "λ {lambda}: {}", y[0] - 10f64.cos());
            assert!(worst < 100.0 * rtol, "λ {lambda}: dense output off by {worst}");
            // the steps follow cos t, not the stiffness
            assert!(stats.accepted_steps < 3_000, "λ {lambda}: {stats:?}");
        }
    }

    #[test]
    fn error_falls_with_the_tolerance_and_steps_carry_over() {
        let mut errs = Vec::new();
        for rtol in [1e-5, 1e-8, 1e-11] {
            let mut m = Rosenbrock::new(Tolerances { rtol, atol: rtol });
            let (y, _) = end(m.integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 5.0, &NoEvent, |_| {}));
            errs.push((y - SVector::from([5f64.cos(), -5f64.sin()])).norm());
        }
        assert!(errs[0] > 100.0 * errs[1] && errs[1] > 100.0 * errs[2] && errs[2] < 1e-9, "{errs:?}");
        // piecewise integration with the carried-over step: same accuracy, no restart cost
        let mut m = Rosenbrock::new(Tolerances { rtol: 1e-8, atol: 1e-8 });
        let mut y = SVector::from([1.0, 0.0]);
        let mut total = Stats::default();
        for k in 0..50 {
            let (y1, s) = end(m.integrate(&mut Oscillator, 0.1 * k as f64, y, 0.1 * (k + 1) as f64, &NoEvent, |_| {}));
            (y, total) = (y1, Stats { accepted_steps: total.accepted_steps + s.accepted_steps, ..total });
        }
        assert!((y - SVector::from([5f64.cos(), -5f64.sin()])).norm() < 1e-6);
        let mut whole = Rosenbrock::new(Tolerances { rtol: 1e-8, atol: 1e-8 });
        let (_, one) = end(whole.integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 5.0, &NoEvent, |_| {}));
        assert!(total.accepted_steps < one.accepted_steps + 60, "{total:?} vs {one:?} in one piece");
    }

    #[test]
    fn an_event_stops_at_its_zero() {
        struct Crossing;
        impl Event<2> for Crossing {
            fn value(&self, _: f64, y: &SVector<f64, 2>) -> f64 {
                y[0]
            }
        }
        let mut m = Rosenbrock::new(Tolerances { rtol: 1e-10, atol: 1e-12 });
        let (e, _) = m.integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 5.0, &Crossing, |_| {}).unwrap();
        let Ending::Event { t, .. } = e else { panic!("crosses at π/2") };
        assert!((t - std::f64::consts::FRAC_PI_2).abs() < 1e-8, "{t}");
    }
}
