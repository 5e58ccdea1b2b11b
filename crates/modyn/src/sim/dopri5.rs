//! Dormand–Prince 5(4) with its 4th-order continuous extension and the step-size controller of
//! Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I* (2nd ed., 1993),
//! sections II.4-II.6, and their code DOPRI5: the method of MATLAB's ode45 and SciPy's RK45.

use nalgebra::SVector;

use super::integrator::{
    DenseOutput, Ending, Event, IntegrationError, Integrator, Limits, OdeSystem, Stages, Stats, StepControl,
    Tolerances, drive, mean_square_error,
};

/// Dormand–Prince 5(4), FSAL, with dense output (see the module docs).
#[derive(Debug, Clone, Copy)]
pub struct Dopri5 {
    /// Tolerances.
    pub tolerances: Tolerances,
    /// Largest step [s]; `None` means the whole span.
    pub max_step_s: Option<f64>,
    /// Step budget.
    pub max_steps: u64,
}

impl Dopri5 {
    /// With default limits.
    pub fn new(tolerances: Tolerances) -> Dopri5 {
        Dopri5 { tolerances, max_step_s: None, max_steps: 10_000_000 }
    }
}

// Butcher tableau (Hairer & Wanner, Table II.5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// error estimate: y5 − y4 = h Σ E_i k_i
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// dense output (Hairer's DOPRI5, subroutine CONTD5)
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;
// step-size control (DOPRI5 defaults)
const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
const EXPO: f64 = 0.2 - BETA * 0.75;
const FAC_MIN: f64 = 0.2; // new h ≥ 0.2 h
const FAC_MAX: f64 = 10.0; // new h ≤ 10 h

/// One accepted Dopri5 step: its ends and stages, borrowed; the continuous extension is formed
/// when a value is asked for (Hairer's CONTD5 coefficients), so that a run nobody samples pays
/// nothing for it.
struct Dopri5Step<'a, const N: usize> {
    t0: f64,
    h: f64,
    y0: &'a SVector<f64, N>,
    y1: &'a SVector<f64, N>,
    k1: &'a SVector<f64, N>,
    /// k2 … k7.
    k: &'a [SVector<f64, N>; 6],
}

impl<const N: usize> DenseOutput<N> for Dopri5Step<'_, N> {
    fn t0(&self) -> f64 {
        self.t0
    }
    fn t1(&self) -> f64 {
        self.t0 + self.h
    }
    fn eval(&self, t: f64) -> SVector<f64, N> {
        // y(t0 + s h) = y0 + s (Δ + (1 − s)(r3 + s (r4 + (1 − s) r5)))
        let (y, k1, h) = (self.y0, self.k1, self.h);
        let [_, k3, k4, k5, k6, k7] = self.k;
        let delta = self.y1 - y;
        let r3 = k1 * h - delta;
        let r4 = delta - k7 * h - r3;
        let r5 = (k1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * h;
        let s = (t - self.t0) / h;
        let s1 = 1.0 - s;
        y + (delta + (r3 + (r4 + r5 * s1) * s) * s1) * s
    }
}

/// Dopri5's stage derivatives k2 … k7, from an attempt to its acceptance.
struct Dopri5Stages<const N: usize> {
    k: [SVector<f64, N>; 6],
}

impl<const N: usize> Stages<N> for Dopri5Stages<N> {
    type Step<'a> = Dopri5Step<'a, N>;
    const ORDER: u32 = 5;

    #[inline(always)]
    fn attempt<S: OdeSystem<N>>(
        &mut self,
        system: &mut S,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        tol: Tolerances,
        stats: &mut Stats,
    ) -> Option<(SVector<f64, N>, f64)> {
        let (y, k1) = (*y, *k1);
        // the seven stages; each sum adds its newest stage last, with h folded into the
        // coefficients, so that a stage waits on the one before it for one multiply-add only
        let k2 = system.rhs(t + C2 * h, &(y + k1 * (h * A21)));
        let k3 = system.rhs(t + C3 * h, &(y + k1 * (h * A31) + k2 * (h * A32)));
        let k4 = system.rhs(t + C4 * h, &(y + k1 * (h * A41) + k2 * (h * A42) + k3 * (h * A43)));
        let k5 = system.rhs(t + C5 * h, &(y + k1 * (h * A51) + k2 * (h * A52) + k3 * (h * A53) + k4 * (h * A54)));
        let y6 = y + k1 * (h * A61) + k2 * (h * A62) + k3 * (h * A63) + k4 * (h * A64) + k5 * (h * A65);
        let k6 = system.rhs(t + h, &y6);
        let y1 = y + k1 * (h * A71) + k3 * (h * A73) + k4 * (h * A74) + k5 * (h * A75) + k6 * (h * A76);
        let k7 = system.rhs(t + h, &y1);
        stats.rhs_evaluations += 6;
        let err_vec = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
        let err_sq = mean_square_error(&err_vec, &y, &y1, tol);
        self.k = [k2, k3, k4, k5, k6, k7];
        // every stage enters err_vec with a non-zero weight, so a NaN or infinity in any of them
        // makes err_sq non-finite; y1 (an overflow) is checked by its sum
        (err_sq.is_finite() && y1.sum().is_finite()).then_some((y1, err_sq))
    }

    #[inline(always)]
    fn accept<'a, S: OdeSystem<N>>(
        &'a mut self,
        _: &mut S,
        t: f64,
        y: &'a SVector<f64, N>,
        y1: &'a SVector<f64, N>,
        k1: &'a SVector<f64, N>,
        h: f64,
        _: &mut Stats,
    ) -> Option<(Dopri5Step<'a, N>, SVector<f64, N>)> {
        let k7 = self.k[5];
        Some((Dopri5Step { t0: t, h, y0: y, y1, k1, k: &self.k }, k7))
    }
}

impl<const N: usize> Integrator<N> for Dopri5 {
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
        let limits = Limits { tolerances: self.tolerances, max_step_s: self.max_step_s, max_steps: self.max_steps };
        let control = StepControl::new(EXPO, BETA, SAFETY, FAC_MIN, FAC_MAX);
        let mut stages = Dopri5Stages { k: [SVector::zeros(); 6] };
        drive(&mut stages, control, limits, system, t0, y0, t_end, event, observer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::integrator::NoEvent;
    use std::f64::consts::PI;

    /// x'' = −x as (x, v); exact x = cos t, v = −sin t from (1, 0).
    struct Oscillator;
    impl OdeSystem<2> for Oscillator {
        fn rhs(&mut self, _: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
            SVector::from([y[1], -y[0]])
        }
    }

    fn run(rtol: f64, t_end: f64) -> (SVector<f64, 2>, Stats, f64) {
        let mut worst_dense = 0.0f64;
        let mut int = Dopri5::new(Tolerances { rtol, atol: rtol * 1e-2 });
        let (end, stats) = int
            .integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), t_end, &NoEvent, |step| {
                for k in 1..4 {
                    let t = step.t0() + (step.t1() - step.t0()) * k as f64 / 4.0;
                    worst_dense = worst_dense.max((step.eval(t)[0] - t.cos()).abs());
                }
            })
            .unwrap();
        let Ending::End { y } = end else { panic!("no event here") };
        (y, stats, worst_dense)
    }

    #[test]
    fn oscillator_is_accurate_to_about_the_tolerance_and_error_falls_with_it() {
        let exact = SVector::from([(10.0f64).cos(), -(10.0f64).sin()]);
        let (y6, s6, d6) = run(1e-6, 10.0);
        let (y9, s9, d9) = run(1e-9, 10.0);
        let (e6, e9) = ((y6 - exact).norm(), (y9 - exact).norm());
        assert!(e6 < 1e-5 && e9 < 1e-8, "{e6} {e9}");
        assert!(e9 < e6 / 100.0);
        // 5th order: steps grow like tol^(-1/5): 1000× tighter ⇒ about 4× the steps
        let ratio = s9.accepted_steps as f64 / s6.accepted_steps as f64;
        assert!((3.0..6.0).contains(&ratio), "{ratio}");
        // dense output is 4th order, so somewhat less accurate than the steps, never wildly
        assert!(d6 < 1e-4 && d9 < 1e-7, "{d6} {d9}");
        assert_eq!(s6.rhs_evaluations, 6 * (s6.accepted_steps + s6.rejected_steps) + 2);
    }

    /// The AVX copy of the adaptive loop (which `integrate` runs on this machine if it has AVX)
    /// gives the SSE2 copy's bits: steps, final state and dense output, on case 2 of seed 001
    /// (sine and cosine, a division, 1500 steps with rejections).
    #[test]
    fn avx_and_sse2_loops_give_the_same_bits() {
        use crate::input::builtin;
        use crate::sim::integrator::drive_loop;
        use crate::sim::vehicle::{STATE_LEN, VehicleOde};
        let v = builtin::articulated_inspection();
        let s = crate::input::builtin::case(2, &v);
        let i = &s.initial;
        let y0 = SVector::from([
            i.phi_b_rad,
            i.theta_rad,
            i.phi_b_dot_rad_s,
            i.theta_dot_rad_s,
            i.x_m,
            i.y_m,
            i.psi_rad,
            0.0,
        ]);
        let run = |baseline: bool| {
            let mut ode = VehicleOde::new(&v, &s.inputs);
            let mut dense = Vec::new();
            let observer = |step: &dyn DenseOutput<STATE_LEN>| dense.push(step.eval(0.5 * (step.t0() + step.t1())));
            let (end, stats) = if baseline {
                let limits = Limits { tolerances: s.tolerances, max_step_s: None, max_steps: 10_000_000 };
                let control = StepControl::new(EXPO, BETA, SAFETY, FAC_MIN, FAC_MAX);
                let mut stages = Dopri5Stages { k: [SVector::zeros(); 6] };
                drive_loop(&mut stages, control, limits, &mut ode, 0.0, y0, s.t_end_s, &NoEvent, observer)
            } else {
                Dopri5::new(s.tolerances).integrate(&mut ode, 0.0, y0, s.t_end_s, &NoEvent, observer)
            }
            .unwrap();
            let Ending::End { y } = end else { panic!("no event here") };
            (y, stats, dense)
        };
        let (sse2, avx) = (run(true), run(false));
        assert_eq!((sse2.1.accepted_steps, sse2.1.rejected_steps), (avx.1.accepted_steps, avx.1.rejected_steps));
        assert!(sse2.1.rejected_steps > 100);
        let bits =
            |ys: &[SVector<f64, STATE_LEN>]| ys.iter().flat_map(|y| y.iter().map(|x| x.to_bits())).collect::<Vec<_>>();
        assert_eq!(bits(&[sse2.0]), bits(&[avx.0]));
        assert_eq!(bits(&sse2.2), bits(&avx.2));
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
        let mut int = Dopri5::new(Tolerances { rtol: 1e-10, atol: 1e-12 });
        let mut last_t1 = 0.0;
        let (end, _) = int
            .integrate(&mut Oscillator, 0.0, SVector::from([1.0, 0.0]), 10.0, &FirstZero, |s| last_t1 = s.t1())
            .unwrap();
        let Ending::Event { t, y } = end else { panic!("expected the event") };
        // the event error is the dense output's error, ~ tolerance
        assert!((t - PI / 2.0).abs() < 1e-9, "{t}");
        assert!(y[0].abs() < 1e-9);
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
        let mut int = Dopri5::new(Tolerances { rtol: 1e-8, atol: 1e-8 });
        let err = int.integrate(&mut BlowUp, 0.0, SVector::from([1.0]), 2.0, &NoEvent, |_| {}).unwrap_err();
        match err {
            IntegrationError::StepSizeUnderflow { t_s, .. } | IntegrationError::NonFinite { t_s } => {
                assert!((t_s - 1.0).abs() < 1e-3, "{err}")
            }
            e => panic!("{e}"),
        }
    }
}
