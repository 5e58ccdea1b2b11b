//! Hairer's step-size control, shared by the Runge–Kutta methods, with the powers of the error
//! it needs evaluated inline.
//!
//! The controller's err^−expo · err_old^β is one exponential of logarithms per step, and a
//! rejection needs one power. With the C library's `log`, `exp` and `pow` those calls held about
//! a tenth of a case-2 simulation's profile samples, though the out-of-order core hides most of
//! their latency: inline, the simulation needs 2.3 % fewer instructions and runs 1-2 % faster.
//! No crate offers an inlinable f64 log2 / exp2 of bounded error (`libm`'s are calls like the C
//! library's; `fast-math`'s are f32 and good to about 1e-2), so [`log2`] and [`exp2`] here are
//! exponent-bit splits with short polynomials: ≤ 5e-8 absolute error in log2 and ≤ 3e-9
//! relative in exp2, hence a step factor within about 6e-9 of the exact one (against the 10 %
//! that the safety factor 0.9 gives away; case 2 takes the same steps). Rounding to an
//! integer is done by the 1.5·2⁵² trick, since without SSE4.1 `f64::round` is itself a call.

use super::integrator::{IntegrationError, Stats};

/// After an accepted step h_new = h safety err_old^β / err^expo, kept within
/// [fac_min, fac_max] · h and not above h right after a rejection (β > 0 is Lund's
/// stabilisation); after a rejection h_new = h max(safety / err^expo, fac_min); after
/// non-finite numbers h_new = fac_min h (Hairer, Nørsett & Wanner, *Solving ODEs I*, II.4 and
/// IV.2; their codes DOPRI5 and DOP853).
///
/// It takes the *square* of the scaled error, err² (what the methods compute before a square
/// root), and works in base-2 logarithms: err_old^β / err^expo = 2^(β log₂ err_old −
/// (expo/2) log₂ err²), no root, no division.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StepControl {
    /// expo / 2, the exponent of err².
    half_expo: f64,
    beta: f64,
    /// log₂ of the safety factor.
    log2_safety: f64,
    fac_min: f64,
    fac_max: f64,
    /// β log₂(err_old) of the last accepted step (err_old at least 1e-4).
    beta_log2_err_old: f64,
    last_rejected: bool,
}

/// log₂ 1e-4: the smallest err_old the stabilisation uses (DOPRI5's FACOLD = 1e-4).
const LOG2_MIN_ERR_OLD: f64 = -13.287_712_379_549_449;

impl StepControl {
    /// A controller with exponent `expo` (1 / order − 0.75 β for Hairer's codes), stabilisation
    /// `beta`, `safety` factor and step ratio limits.
    pub(crate) fn new(expo: f64, beta: f64, safety: f64, fac_min: f64, fac_max: f64) -> StepControl {
        StepControl {
            half_expo: 0.5 * expo,
            beta,
            log2_safety: safety.log2(),
            fac_min,
            fac_max,
            beta_log2_err_old: beta * LOG2_MIN_ERR_OLD,
            last_rejected: false,
        }
    }

    /// The next step size after accepting step `h` with squared scaled error `err_sq` ≤ 1.
    pub(crate) fn accepted(&mut self, err_sq: f64, h: f64) -> f64 {
        let log2_err_sq = log2(err_sq);
        let fac = self.factor(self.beta_log2_err_old - self.half_expo * log2_err_sq);
        self.beta_log2_err_old = self.beta * (0.5 * log2_err_sq).max(LOG2_MIN_ERR_OLD);
        let h_new = h * fac;
        let h_new = if self.last_rejected { h_new.min(h) } else { h_new };
        self.last_rejected = false;
        h_new
    }

    /// The retry after rejecting step `h` with squared scaled error `err_sq` > 1.
    pub(crate) fn rejected(&mut self, err_sq: f64, h: f64) -> f64 {
        self.last_rejected = true;
        h * self.factor(-self.half_expo * log2(err_sq))
    }

    /// The retry after a step that produced NaN or infinity, or `NonFinite` once that retry
    /// would be below what time `t` can resolve.
    pub(crate) fn failed(&mut self, t: f64, h: f64, stats: &mut Stats) -> Result<f64, IntegrationError> {
        self.last_rejected = true;
        stats.rejected_steps += 1;
        let h = h * self.fac_min;
        if h < 10.0 * f64::EPSILON * t.abs().max(1e-300) { Err(IntegrationError::NonFinite { t_s: t }) } else { Ok(h) }
    }

    /// safety · 2^log2_ratio within [fac_min, fac_max]; the exponent is cut to ±64 first (far
    /// beyond either limit), so that exp2 never leaves the normal range.
    fn factor(&self, log2_ratio: f64) -> f64 {
        exp2((self.log2_safety + log2_ratio).clamp(-64.0, 64.0)).clamp(self.fac_min, self.fac_max)
    }
}

/// Bits of √½: x = 2^k z with z in [√½, √2) is split off at this mantissa (musl's `log2`).
const SQRT_HALF_BITS: u64 = 0x3FE6_A09E_667F_3BCD;

// log₂(1 + t) on t ∈ [√½ − 1, √2 − 1], degree 8, least squares on Chebyshev nodes (near-minimax;
// error ≤ 5e-8, see the tests)
const L: [f64; 9] = [
    4.127_695_668_598_719e-8,
    1.442_694_834_814_358,
    -0.721_361_158_024_302_1,
    0.480_932_631_227_551_37,
    -0.359_983_120_289_115_3,
    0.286_848_207_019_248_74,
    -0.251_114_226_824_894_3,
    0.236_109_738_504_724,
    -0.141_995_146_408_087_75,
];

// 2^f on f ∈ [−½, ½], degree 6, fitted the same way (relative error ≤ 3e-9)
const E: [f64; 7] = [
    0.999_999_999_959_548_5,
    0.693_147_206_710_621_6,
    0.240_226_512_135_950_86,
    0.055_503_272_142_077_54,
    0.009_618_025_602_947_586,
    0.001_340_043_216_582_913_7,
    0.000_154_697_319_815_204_8,
];

/// log₂ x to within 5e-8 for x ≥ the smallest normal number (smaller x, zero included, count as
/// that number: about −1022).
#[inline(always)]
fn log2(x: f64) -> f64 {
    let bits = x.max(f64::MIN_POSITIVE).to_bits();
    let tmp = bits.wrapping_sub(SQRT_HALF_BITS);
    let k = (tmp as i64 >> 52) as f64;
    let z = f64::from_bits(bits.wrapping_sub(tmp & (0xFFF << 52)));
    let t = z - 1.0;
    let t2 = t * t;
    let t4 = t2 * t2;
    // Estrin's scheme: pairs, then pairs of pairs
    let p = ((L[0] + t * L[1]) + t2 * (L[2] + t * L[3]))
        + t4 * ((L[4] + t * L[5]) + t2 * (L[6] + t * L[7]))
        + (t4 * t4) * L[8];
    k + p
}

/// 1.5·2⁵²: adding and subtracting it rounds |x| < 2⁵¹ to the nearest integer.
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// 2^x to within 3e-9 relative for |x| ≤ 1000.
#[inline(always)]
fn exp2(x: f64) -> f64 {
    let n = (x + ROUNDER) - ROUNDER;
    let f = x - n;
    let f2 = f * f;
    let p = ((E[0] + f * E[1]) + f2 * (E[2] + f * E[3])) + (f2 * f2) * ((E[4] + f * E[5]) + f2 * E[6]);
    f64::from_bits(p.to_bits().wrapping_add(((n as i64) << 52) as u64))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the C library's log2 on a dense geometric sweep, powers of two and their
    /// neighbours included: the bound the fit promises (5e-8), with the fit's own error
    /// 4.9e-8 measured on 200 001 points of the reduced interval.
    #[test]
    fn log2_is_within_its_bound() {
        let mut worst = 0.0f64;
        for i in 0..200_000 {
            let x = 1e-30 * 10f64.powf(i as f64 * 60.0 / 200_000.0);
            worst = worst.max((log2(x) - x.log2()).abs());
        }
        for k in -1020..1020 {
            for x in [2f64.powi(k), 2f64.powi(k) * (1.0 + 1e-15), 2f64.powi(k) * std::f64::consts::SQRT_2] {
                worst = worst.max((log2(x) - x.log2()).abs());
            }
        }
        assert!(worst < 5e-8, "{worst:e}");
        for tiny in [0.0, f64::MIN_POSITIVE / 4.0] {
            assert!((log2(tiny) + 1022.0).abs() < 5e-8);
        }
    }

    #[test]
    fn exp2_is_within_its_bound() {
        let mut worst = 0.0f64;
        for i in 0..=200_000 {
            let x = -80.0 + i as f64 * 160.0 / 200_000.0;
            worst = worst.max((exp2(x) / x.exp2() - 1.0).abs());
        }
        assert!(worst < 3e-9, "{worst:e}");
        assert_eq!(exp2(0.0).to_bits(), E[0].to_bits());
        assert!((exp2(-1000.0) / 2f64.powi(-1000) - 1.0).abs() < 3e-9);
        assert!((exp2(1000.0) / 2f64.powi(1000) - 1.0).abs() < 3e-9);
    }

    /// The factors agree with Hairer's formulas evaluated with the C library's `powf` to 1e-8
    /// relative (the inline powers' bounds, 5e-8 · 0.085 · ln 2 + 3e-9, with margin), including
    /// the clamps at both ends and the stabilisation's memory of err_old.
    #[test]
    fn factors_follow_hairers_formulas() {
        let (expo, beta, safety, fac_min, fac_max) = (0.17, 0.04, 0.9, 0.2, 10.0);
        let mut control = StepControl::new(expo, beta, safety, fac_min, fac_max);
        let mut err_old: f64 = 1e-4;
        for err in [0.5f64, 1e-12, 0.0, 0.999, 3e-3, 0.7, 1e-20, 0.3] {
            let expect = (safety * err_old.powf(beta) / err.powf(expo)).clamp(fac_min, fac_max);
            let got = control.accepted(err * err, 1.0);
            assert!((got / expect - 1.0).abs() < 1e-8, "err {err}: {got} vs {expect}");
            err_old = err.max(1e-4);
        }
        for err in [1.0001f64, 2.5, 30.0, 1e6] {
            let expect = (safety / err.powf(expo)).max(fac_min);
            let got = control.rejected(err * err, 1.0);
            assert!((got / expect - 1.0).abs() < 1e-8, "err {err}: {got} vs {expect}");
        }
        // right after a rejection the step may not grow
        assert_eq!(control.accepted(1e-10, 1.0), 1.0);
    }
}
