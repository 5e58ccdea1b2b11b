//! Hairer's step-size control, shared by the Runge–Kutta methods (Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, II.4 and IV.2; their codes DOPRI5 and DOP853).

use nalgebra::SVector;

use super::{IntegrationError, Stats, Tolerances};

/// Mean of (x_i / (atol + rtol max(|a_i|, |b_i|)))²: the square of the root-mean-square error
/// norm of ode45 and DOPRI5.
pub(crate) fn mean_square_error<const N: usize>(
    x: &SVector<f64, N>,
    a: &SVector<f64, N>,
    b: &SVector<f64, N>,
    tol: Tolerances,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..N {
        let scale = tol.atol + tol.rtol * a[i].abs().max(b[i].abs());
        sum += (x[i] / scale).powi(2);
    }
    sum / N as f64
}

/// The constants of a method's controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// The exponent of the error (1 / order − 0.75 β in Hairer's codes).
    pub expo: f64,
    /// Lund's stabilisation β (0: none).
    pub beta: f64,
    /// Safety factor on the step the error asks for.
    pub safety: f64,
    /// The least factor a step may shrink by.
    pub fac_min: f64,
    /// The most factor a step may grow by.
    pub fac_max: f64,
}

/// After an accepted step h_new = h safety err_old^β / err^expo, kept within
/// [fac_min, fac_max] · h and not above h right after a rejection; after a rejection
/// h_new = h max(safety / err^expo, fac_min); after non-finite numbers h_new = fac_min h.
///
/// It takes the *square* of the scaled error, err² (what the methods compute before a square
/// root), and raises that to half the exponents.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StepControl {
    control: Control,
    /// err_old^β of the last accepted step (err_old at least 1e-4, DOPRI5's FACOLD).
    err_old_beta: f64,
    last_rejected: bool,
}

/// The smallest err_old the stabilisation uses, squared.
const MIN_ERR_OLD_SQ: f64 = 1e-8;

impl StepControl {
    pub(crate) fn new(control: Control) -> StepControl {
        StepControl { control, err_old_beta: MIN_ERR_OLD_SQ.powf(0.5 * control.beta), last_rejected: false }
    }

    /// The next step size after accepting step `h` with squared scaled error `err_sq` ≤ 1.
    pub(crate) fn accepted(&mut self, err_sq: f64, h: f64) -> f64 {
        let c = self.control;
        let fac = (c.safety * self.err_old_beta / err_sq.powf(0.5 * c.expo)).clamp(c.fac_min, c.fac_max);
        self.err_old_beta = err_sq.max(MIN_ERR_OLD_SQ).powf(0.5 * c.beta);
        let h_new = h * fac;
        let h_new = if self.last_rejected { h_new.min(h) } else { h_new };
        self.last_rejected = false;
        h_new
    }

    /// The retry after rejecting step `h` with squared scaled error `err_sq` > 1.
    pub(crate) fn rejected(&mut self, err_sq: f64, h: f64) -> f64 {
        let c = self.control;
        self.last_rejected = true;
        h * (c.safety / err_sq.powf(0.5 * c.expo)).max(c.fac_min)
    }

    /// The retry after a step that produced NaN or infinity, or `NonFinite` once that retry
    /// would be below what time `t` can resolve.
    pub(crate) fn failed(&mut self, t: f64, h: f64, stats: &mut Stats) -> Result<f64, IntegrationError> {
        self.last_rejected = true;
        stats.rejected_steps += 1;
        let h = h * self.control.fac_min;
        if h < 10.0 * f64::EPSILON * t.abs().max(1e-300) { Err(IntegrationError::NonFinite { t_s: t }) } else { Ok(h) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The factors are Hairer's formulas, including the clamps at both ends and the
    /// stabilisation's memory of err_old.
    #[test]
    fn factors_follow_hairers_formulas() {
        let control = Control { expo: 0.17, beta: 0.04, safety: 0.9, fac_min: 0.2, fac_max: 10.0 };
        let mut step = StepControl::new(control);
        let mut err_old: f64 = 1e-4;
        for err in [0.5f64, 1e-12, 0.0, 0.999, 3e-3, 0.7, 1e-20, 0.3] {
            let expect = (0.9 * err_old.powf(0.04) / err.powf(0.17)).clamp(0.2, 10.0);
            let got = step.accepted(err * err, 1.0);
            assert!((got / expect - 1.0).abs() < 1e-14, "err {err}: {got} vs {expect}");
            err_old = err.max(1e-4);
        }
        for err in [1.0001f64, 2.5, 30.0, 1e6] {
            let expect = (0.9 / err.powf(0.17)).max(0.2);
            let got = step.rejected(err * err, 1.0);
            assert!((got / expect - 1.0).abs() < 1e-14, "err {err}: {got} vs {expect}");
        }
        // right after a rejection the step may not grow
        assert_eq!(step.accepted(1e-10, 1.0), 1.0);
    }
}
