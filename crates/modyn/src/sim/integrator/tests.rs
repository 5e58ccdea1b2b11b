//! The methods against closed forms: the harmonic oscillator, a blow-up, an event, the Arenstorf
//! orbit; and the tables' own consistency.

use std::f64::consts::PI;

use nalgebra::SVector;

use super::runge_kutta::{ErrorEstimate, Tableau};
use super::tableaus::{DormandPrince54, DormandPrince853};
use super::*;

/// x'' = −x as (x, v); exact x = cos t, v = −sin t from (1, 0).
struct Oscillator;
impl OdeSystem<2> for Oscillator {
    fn rhs(&mut self, _: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::from([y[1], -y[0]])
    }
}

fn exact(t: f64) -> SVector<f64, 2> {
    SVector::from([t.cos(), -t.sin()])
}

fn tolerances(rtol: f64) -> Tolerances {
    Tolerances { rtol, atol: rtol * 1e-2 }
}

/// The oscillator over [0, 10] s: (final error, stats, worst dense-output error at seven
/// interior points of every step).
fn oscillator(method: &mut impl Integrator<2>) -> (f64, Stats, f64) {
    let mut worst_dense = 0.0f64;
    let (end, stats) = method
        .integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 10.0, &NoEvent, |step| {
            for k in 1..8 {
                let t = step.t0() + (step.t1() - step.t0()) * k as f64 / 8.0;
                worst_dense = worst_dense.max((step.eval(t) - exact(t)).amax());
            }
        })
        .unwrap();
    let Ending::End { y } = end else { panic!("no event here") };
    ((y - exact(10.0)).norm(), stats, worst_dense)
}

#[test]
fn oscillator_is_accurate_to_about_the_tolerance_in_fewer_steps_than_dopri5() {
    for rtol in [1e-6, 1e-10] {
        let (e, s, _) = oscillator(&mut Dop853::new(tolerances(rtol)));
        assert!(e < 10.0 * rtol && e > rtol / 100.0, "rtol {rtol}: error {e}");
        // eleven new stages per attempt, four more per accepted step, two to start
        assert_eq!(s.rhs_evaluations, 2 + 11 * (s.accepted_steps + s.rejected_steps) + 4 * s.accepted_steps);
        let (e5, s5, _) = oscillator(&mut Dopri5::new(tolerances(rtol)));
        assert!(e5 < 10.0 * rtol);
        assert!(4 * s.accepted_steps < s5.accepted_steps, "rtol {rtol}: {s:?} vs Dopri5 {s5:?}");
        assert!(s.rhs_evaluations < s5.rhs_evaluations, "rtol {rtol}: {s:?} vs Dopri5 {s5:?}");
    }
    let (e6, _, _) = oscillator(&mut Dop853::new(tolerances(1e-6)));
    let (e10, _, _) = oscillator(&mut Dop853::new(tolerances(1e-10)));
    assert!(e10 < e6 / 1000.0, "{e6} {e10}");
}

#[test]
fn error_falls_with_work_like_an_eighth_order_method() {
    // error ∝ work^(−p): the exponent measured between rtol 1e-9 and 1e-12 is the order
    fn measured_order(mut run: impl FnMut(Tolerances) -> (f64, Stats, f64)) -> f64 {
        let ((e9, s9, _), (e12, s12, _)) = (run(tolerances(1e-9)), run(tolerances(1e-12)));
        (e9 / e12).ln() / (s12.rhs_evaluations as f64 / s9.rhs_evaluations as f64).ln()
    }
    let p8 = measured_order(|tol| oscillator(&mut Dop853::new(tol)));
    let p5 = measured_order(|tol| oscillator(&mut Dopri5::new(tol)));
    assert!((7.0..10.0).contains(&p8), "Dop853: {p8}");
    assert!((4.0..6.5).contains(&p5), "Dopri5: {p5}");
}

#[test]
fn fixed_step_global_error_is_eighth_order() {
    // tolerances too loose to matter: every step is h_max
    let run = |h: f64| {
        let mut int = Dop853::new(Tolerances { rtol: 1.0, atol: 1.0 });
        int.max_step_s = Some(h);
        let mut uniform = true;
        let (end, stats) = int
            .integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 10.0, &NoEvent, |s| {
                uniform &= (s.t1() - s.t0() - h).abs() < 1e-12;
            })
            .unwrap();
        let Ending::End { y } = end else { panic!("no event here") };
        assert!(uniform && stats.rejected_steps == 0, "{stats:?}");
        (y - exact(10.0)).norm()
    };
    let (e1, e2) = (run(0.5), run(0.25));
    let p = (e1 / e2).log2();
    assert!((7.5..8.5).contains(&p), "{e1} {e2}: order {p}");
}

#[test]
fn dense_output_is_seventh_order_accurate_inside_steps() {
    let (_, _, d6) = oscillator(&mut Dop853::new(tolerances(1e-6)));
    let (_, _, d10) = oscillator(&mut Dop853::new(tolerances(1e-10)));
    assert!(d6 < 1e-5 && d10 < 1e-9, "{d6} {d10}");
    // the interpolant runs through both ends of the step
    let mut worst_join = 0.0f64;
    let mut previous_end: Option<SVector<f64, 2>> = None;
    Dop853::new(tolerances(1e-10))
        .integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 10.0, &NoEvent, |s| {
            if let Some(p) = previous_end {
                worst_join = worst_join.max((s.eval(s.t0()) - p).amax());
            }
            previous_end = Some(s.eval(s.t1()));
        })
        .unwrap();
    assert!(worst_join < 1e-15, "{worst_join}");
}

/// g = x: the oscillator's x = cos t first crosses zero at π/2.
struct FirstZero;
impl Event<2> for FirstZero {
    fn value(&self, _: f64, y: &SVector<f64, 2>) -> f64 {
        y[0]
    }
}

#[test]
fn terminal_event_is_located_on_the_dense_output() {
    let mut int = Dop853::new(Tolerances { rtol: 1e-10, atol: 1e-12 });
    let mut last_t1 = 0.0;
    let (end, _) =
        int.integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 10.0, &FirstZero, |s| last_t1 = s.t1()).unwrap();
    let Ending::Event { t, y } = end else { panic!("expected the event") };
    assert!((t - PI / 2.0).abs() < 1e-9, "{t}");
    assert!(y[0].abs() < 1e-12 && (y[1] + 1.0).abs() < 1e-9, "{y:?}");
    assert_eq!(last_t1, t);
}

/// y' = y²: blows up at t = 1 from y(0) = 1.
struct BlowUp;
impl OdeSystem<1> for BlowUp {
    fn rhs(&mut self, _: f64, y: &SVector<f64, 1>) -> SVector<f64, 1> {
        y.map(|x| x * x)
    }
}

#[test]
fn blow_up_is_an_error_not_nan() {
    let mut int = Dop853::new(Tolerances { rtol: 1e-8, atol: 1e-8 });
    let err = int.integrate(&mut BlowUp, 0.0, SVector::from([1.0]), 2.0, &NoEvent, |_| {}).unwrap_err();
    match err {
        IntegrationError::StepSizeUnderflow { t_s, .. } | IntegrationError::NonFinite { t_s } => {
            assert!((t_s - 1.0).abs() < 1e-3, "{err}")
        }
        e => panic!("{e}"),
    }
}

/// y' = 1 up to t = 1 and NaN beyond: the steps shrink onto t = 1, then give up.
struct NanAfterOne;
impl OdeSystem<1> for NanAfterOne {
    fn rhs(&mut self, t: f64, _: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::from([if t <= 1.0 { 1.0 } else { f64::NAN }])
    }
}

#[test]
fn a_non_finite_rate_shrinks_the_step_then_is_an_error() {
    let mut int = Dop853::new(Tolerances { rtol: 1e-8, atol: 1e-8 });
    let mut last_t1 = 0.0;
    let err = int.integrate(&mut NanAfterOne, 0.0, SVector::from([0.0]), 2.0, &NoEvent, |s| {
        assert!(s.eval(s.t1())[0].is_finite());
        last_t1 = s.t1();
    });
    let Err(IntegrationError::NonFinite { t_s }) = err else { panic!("{err:?}") };
    assert!(t_s <= 1.0 && t_s > 1.0 - 1e-12 && last_t1 == t_s, "{t_s}");
}

#[test]
fn the_step_budget_is_enforced() {
    let mut int = Dop853::new(tolerances(1e-10));
    int.max_steps = 5;
    let err = int.integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 10.0, &NoEvent, |_| {});
    assert!(matches!(err, Err(IntegrationError::TooManySteps { steps: 5, .. })), "{err:?}");
}

/// The Arenstorf orbit (Hairer, Nørsett & Wanner, section II.0): a satellite in the restricted
/// three-body problem, periodic with period `T`; close approaches to the Earth make the step
/// size vary by orders of magnitude. State (y1, y2, y1', y2').
struct Arenstorf;
const MU: f64 = 0.012277471;
const T: f64 = 17.0652165601579625588917206249;
impl OdeSystem<4> for Arenstorf {
    fn rhs(&mut self, _: f64, y: &SVector<f64, 4>) -> SVector<f64, 4> {
        let m = 1.0 - MU;
        let d1 = ((y[0] + MU).powi(2) + y[1] * y[1]).powf(1.5);
        let d2 = ((y[0] - m).powi(2) + y[1] * y[1]).powf(1.5);
        SVector::from([
            y[2],
            y[3],
            y[0] + 2.0 * y[3] - m * (y[0] + MU) / d1 - MU * (y[0] - m) / d2,
            y[1] - 2.0 * y[2] - m * y[1] / d1 - MU * y[1] / d2,
        ])
    }
}

#[test]
#[allow(clippy::excessive_precision)] // the published digits
fn arenstorf_orbit_agrees_with_a_tight_dopri5_reference() {
    let y0 = SVector::from([0.994, 0.0, 0.0, -2.00158510637908252240537862224]);
    let run = |method: &mut dyn FnMut(&mut Arenstorf) -> (Ending<4>, Stats)| {
        let (end, stats) = method(&mut Arenstorf);
        let Ending::End { y } = end else { panic!("no event here") };
        (y, stats)
    };
    let (reference, s_ref) = run(&mut |a| {
        Dopri5::new(Tolerances { rtol: 1e-13, atol: 1e-15 }).integrate(a, 0.0, y0, T, &NoEvent, |_| {}).unwrap()
    });
    // the orbit closes: the reference is good to ~1e-9
    // (Hairer's dop853.f, given the same initial step, takes the same steps as Dop853 here: 210
    // accepted and 64 rejected at rtol 1e-10, 360 and 60 at 1e-12)
    assert!((reference - y0).norm() < 1e-8, "{reference:?} after {s_ref:?}");
    for (rtol, agree) in [(1e-10, 1e-5), (1e-12, 1e-7)] {
        let (y, s) = run(&mut |a| Dop853::new(tolerances(rtol)).integrate(a, 0.0, y0, T, &NoEvent, |_| {}).unwrap());
        let e = (y - reference).norm();
        assert!(e < agree, "rtol {rtol}: {e}, {s:?}");
        let (_, s5) = run(&mut |a| Dopri5::new(tolerances(rtol)).integrate(a, 0.0, y0, T, &NoEvent, |_| {}).unwrap());
        assert!(s.rhs_evaluations < s5.rhs_evaluations, "rtol {rtol}: {s:?} vs Dopri5 {s5:?}");
    }
}

/// Every row of both tables sums to its node (Σ_j a_ij = c_i, the FSAL row's weights to 1),
/// the weights satisfy the quadrature conditions Σ b_j c_j^q = 1 / (q + 1) of their order,
/// and the error weights sum to zero: catches a mistyped coefficient.
#[test]
fn tableau_rows_sum_to_the_nodes_and_the_weights_have_their_order() {
    fn check<T: Tableau<K, D>, const K: usize, const D: usize>(name: &str) {
        for i in 1..K {
            let row = if i == T::FSAL { &T::B } else { &T::A[i] };
            let scale = row.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            let sum: f64 = row.iter().sum();
            assert!((sum - T::C[i]).abs() < 1e-15 * scale * K as f64, "{name} row {i}: {sum} vs {}", T::C[i]);
            assert!(row[i..].iter().all(|&a| a == 0.0), "{name} row {i} is explicit");
        }
        for q in 0..T::ORDER as i32 {
            let s: f64 = T::B.iter().zip(&T::C).map(|(b, c)| b * c.powi(q)).sum();
            assert!((s - 1.0 / f64::from(q + 1)).abs() < 1e-14, "{name} q = {q}: {s}");
        }
        let sums: Vec<f64> = match T::ERROR {
            ErrorEstimate::Embedded(e) => vec![e.iter().sum()],
            ErrorEstimate::Stretched { e5, e3 } => vec![e5.iter().sum(), e3.iter().sum()],
        };
        assert!(sums.iter().all(|s| s.abs() < 1e-14), "{name}: {sums:?}");
    }
    check::<DormandPrince54, 7, 1>("Dopri5");
    check::<DormandPrince853, 16, 4>("Dop853");
}

#[test]
fn dopri5_is_accurate_to_about_the_tolerance_and_its_error_falls_with_it() {
    let exact = exact(10.0);
    let run = |rtol: f64| {
        let mut worst_dense = 0.0f64;
        let (end, stats) = Dopri5::new(Tolerances { rtol, atol: rtol * 1e-2 })
            .integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 10.0, &NoEvent, |step| {
                for k in 1..4 {
                    let t = step.t0() + (step.t1() - step.t0()) * k as f64 / 4.0;
                    worst_dense = worst_dense.max((step.eval(t)[0] - t.cos()).abs());
                }
            })
            .unwrap();
        let Ending::End { y } = end else { panic!("no event here") };
        ((y - exact).norm(), stats, worst_dense)
    };
    let ((e6, s6, d6), (e9, s9, d9)) = (run(1e-6), run(1e-9));
    assert!(e6 < 1e-5 && e9 < 1e-8, "{e6} {e9}");
    assert!(e9 < e6 / 100.0);
    // 5th order: steps grow like tol^(-1/5): 1000× tighter ⇒ about 4× the steps
    let ratio = s9.accepted_steps as f64 / s6.accepted_steps as f64;
    assert!((3.0..6.0).contains(&ratio), "{ratio}");
    // dense output is 4th order, so somewhat less accurate than the steps, never wildly
    assert!(d6 < 1e-4 && d9 < 1e-7, "{d6} {d9}");
    assert_eq!(s6.rhs_evaluations, 6 * (s6.accepted_steps + s6.rejected_steps) + 2);
}

#[test]
fn dopri5_locates_the_terminal_event_and_refuses_a_blow_up() {
    let mut int = Dopri5::new(Tolerances { rtol: 1e-10, atol: 1e-12 });
    let mut last_t1 = 0.0;
    let (end, _) =
        int.integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 10.0, &FirstZero, |s| last_t1 = s.t1()).unwrap();
    let Ending::Event { t, y } = end else { panic!("expected the event") };
    // the event error is the dense output's error, ~ tolerance
    assert!((t - PI / 2.0).abs() < 1e-9 && y[0].abs() < 1e-9, "{t}");
    assert_eq!(last_t1, t);
    let mut int = Dopri5::new(Tolerances { rtol: 1e-8, atol: 1e-8 });
    let err = int.integrate(&mut BlowUp, 0.0, SVector::from([1.0]), 2.0, &NoEvent, |_| {}).unwrap_err();
    match err {
        IntegrationError::StepSizeUnderflow { t_s, .. } | IntegrationError::NonFinite { t_s } => {
            assert!((t_s - 1.0).abs() < 1e-3, "{err}")
        }
        e => panic!("{e}"),
    }
}
