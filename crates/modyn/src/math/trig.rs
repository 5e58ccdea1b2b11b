//! sin x and cos x together, inlined into the hot loops (the simulator's right-hand side, the
//! chain algorithms' joint transforms).
//!
//! Written here because no crate offers an *inlinable* sincos: `libm::sincos` (musl's and
//! FreeBSD's algorithms, < 1 ulp) is a call into a function that carries the whole argument
//! reduction, and `f64::sin_cos` is two calls into the C library. On |x| ≤ π/4 — articulation
//! angles, most joint angles, a heading that stays near its start — [`sin_cos`] evaluates
//! libm's two minimax polynomials (FreeBSD's `__kernel_sin` / `__kernel_cos` with a zero tail)
//! inline; elsewhere it calls `libm::sincos`. About 40 % fewer instructions per evaluation than
//! the call on case 2 of seed 001.
//!
//! The polynomials are evaluated by Estrin's scheme, in pairs of terms, rather than libm's
//! nested Horner form: the same coefficients, three multiply-adds deep instead of six, which
//! shortens the simulator's step (each stage waits on the sine and cosine of the one before;
//! 2 % of case 2's time). The price is that about 1 % of sines and 0.3 % of cosines round to
//! the other neighbour of libm's result: both stay below one ulp from the true value (tests
//! against a double-double reference and against libm).
//!
//! The polynomial coefficients are FreeBSD's (`/usr/src/lib/msun/src/k_sin.c`, `k_cos.c`):
//! Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved. Developed at SunPro, a Sun
//! Microsystems, Inc. business. Permission to use, copy, modify, and distribute this software is
//! freely granted, provided that this notice is preserved.

use std::f64::consts::FRAC_PI_4;

// sin x ≈ x + S1 x³ + … + S6 x¹³ on |x| ≤ π/4 (k_sin.c; the bit patterns it gives)
const S1: f64 = f64::from_bits(0xBFC55555_55555549); // -0.16666666666666632
const S2: f64 = f64::from_bits(0x3F811111_1110F8A6); // 0.00833333333332249
const S3: f64 = f64::from_bits(0xBF2A01A0_19C161D5); // -0.0001984126982985795
const S4: f64 = f64::from_bits(0x3EC71DE3_57B1FE7D); // 2.7557313707070068e-06
const S5: f64 = f64::from_bits(0xBE5AE5E6_8A2B9CEB); // -2.5050760253406863e-08
const S6: f64 = f64::from_bits(0x3DE5D93A_5ACFD57C); // 1.58969099521155e-10
// cos x ≈ 1 − x²/2 + C1 x⁴ + … + C6 x¹⁴ on |x| ≤ π/4 (k_cos.c; the bit patterns it gives)
const C1: f64 = f64::from_bits(0x3FA55555_5555554C); // 0.0416666666666666
const C2: f64 = f64::from_bits(0xBF56C16C_16C15177); // -0.001388888888887411
const C3: f64 = f64::from_bits(0x3EFA01A0_19CB1590); // 2.480158728947673e-05
const C4: f64 = f64::from_bits(0xBE927E4F_809C52AD); // -2.7557314351390663e-07
const C5: f64 = f64::from_bits(0x3E21EE9E_BDB4B1C4); // 2.087572321298175e-09
const C6: f64 = f64::from_bits(0xBDA8FAE9_BE8838D4); // -1.1359647557788195e-11

/// Below this |x|, sin x = x and cos x = 1 in double precision (2⁻²⁷ √2, libm's threshold).
const TINY: f64 = 1.053_671_212_772_350_9e-8;

/// (sin x, cos x) for x in radians, below one ulp from the true values as `libm::sincos`
/// (within one ulp of it on |x| ≤ π/4, its very results beyond), the |x| ≤ π/4 case inline
/// (see the module docs).
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let a = x.abs();
    if a < TINY {
        (x, 1.0) // also keeps the sign of −0
    } else if a <= FRAC_PI_4 {
        (kernel_sin(x), kernel_cos(x))
    } else {
        libm::sincos(x)
    }
}

/// sin x for |x| ≤ π/4: x + x z P(z) with z = x² and P of degree 5 (FreeBSD's coefficients).
#[inline(always)]
fn kernel_sin(x: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let p = ((S1 + z * S2) + w * (S3 + z * S4)) + (w * w) * (S5 + z * S6);
    x + (z * x) * p
}

/// cos x for |x| ≤ π/4: 1 − z/2 + z² Q(z) with z = x² and Q of degree 5 (FreeBSD's
/// coefficients); 1 − z/2 is rounded, then the rest is added with the rounding error of that
/// subtraction put back.
#[inline(always)]
fn kernel_cos(x: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let q = ((C1 + z * C2) + w * (C3 + z * C4)) + (w * w) * (C5 + z * C6);
    let hz = 0.5 * z;
    let one_minus_hz = 1.0 - hz;
    one_minus_hz + (((1.0 - one_minus_hz) - hz) + w * q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::samples::SplitMix64;

    /// sin x and cos x to double-double precision (≈ 1e-32 relative) on |x| ≤ π/4: their Taylor
    /// series summed in (hi, lo) pairs with exact products (fused multiply-add) and sums.
    fn reference(x: f64) -> ((f64, f64), (f64, f64)) {
        fn two_sum(a: f64, b: f64) -> (f64, f64) {
            let s = a + b;
            let v = s - a;
            (s, (a - (s - v)) + (b - v))
        }
        fn add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
            let (s, e) = two_sum(a.0, b.0);
            two_sum(s, e + a.1 + b.1)
        }
        fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
            let p = a.0 * b.0;
            two_sum(p, a.0.mul_add(b.0, -p) + a.0 * b.1 + a.1 * b.0)
        }
        fn div(a: (f64, f64), k: f64) -> (f64, f64) {
            let q = a.0 / k;
            let r = add(a, mul((q, 0.0), (-k, 0.0)));
            two_sum(q, r.0 / k)
        }
        let x2 = mul((x, 0.0), (x, 0.0));
        let (mut sin, mut cos) = ((x, 0.0), (1.0, 0.0));
        let (mut ts, mut tc) = ((x, 0.0), (1.0, 0.0));
        for n in 1..=14 {
            let n = f64::from(n);
            ts = div(mul(ts, (-x2.0, -x2.1)), 2.0 * n * (2.0 * n + 1.0));
            tc = div(mul(tc, (-x2.0, -x2.1)), (2.0 * n - 1.0) * (2.0 * n));
            sin = add(sin, ts);
            cos = add(cos, tc);
        }
        (sin, cos)
    }

    /// The error of `got` from the double-double `truth`, in units of the last place of `got`.
    fn ulps(got: f64, truth: (f64, f64)) -> f64 {
        ((got - truth.0) - truth.1).abs() / (got.abs().next_up() - got.abs())
    }

    /// Below one ulp from the true value on the inline range (Estrin's scheme keeps libm's
    /// accuracy; the measured worst is about 0.75 ulp), including its ends and tiny arguments.
    #[test]
    fn inline_range_is_within_one_ulp_of_the_true_value() {
        let mut rng = SplitMix64(7);
        let special = [1e-9, 2e-8, 1e-4, 0.5, FRAC_PI_4, -FRAC_PI_4];
        let random = (0..100_000).map(|_| FRAC_PI_4 * rng.sym());
        let (mut worst_sin, mut worst_cos) = (0.0f64, 0.0f64);
        for x in special.into_iter().chain(random) {
            let (s, c) = sin_cos(x);
            let (rs, rc) = reference(x);
            worst_sin = worst_sin.max(ulps(s, rs));
            worst_cos = worst_cos.max(ulps(c, rc));
        }
        assert!(worst_sin < 1.0 && worst_cos < 1.0, "worst sin {worst_sin} ulp, cos {worst_cos} ulp");
    }

    /// libm's results to one ulp inside the inline range and bit for bit outside it (the call
    /// itself), at its ends, at signed zeros, tiny and subnormal arguments, and NaN / infinity.
    #[test]
    fn matches_libm() {
        let mut rng = SplitMix64(7);
        let mut special = vec![0.0, -0.0, 1e-300, -5e-324, 1e-9, FRAC_PI_4, -FRAC_PI_4, FRAC_PI_4.next_up(), 1e6];
        special.extend([f64::INFINITY, f64::NEG_INFINITY]);
        let random = (0..200_000).map(|k| {
            let scale = if k % 2 == 0 { FRAC_PI_4 } else { 20.0 };
            scale * rng.sym()
        });
        for x in special.into_iter().chain(random) {
            let (s, c) = sin_cos(x);
            let (ls, lc) = libm::sincos(x);
            let apart = |a: f64, b: f64| a.to_bits().abs_diff(b.to_bits());
            let allowed = if x.abs() <= FRAC_PI_4 { 1 } else { 0 };
            assert!(apart(s, ls) <= allowed || (s.is_nan() && ls.is_nan()), "sin({x:e}): {s:e} vs {ls:e}");
            assert!(apart(c, lc) <= allowed || (c.is_nan() && lc.is_nan()), "cos({x:e}): {c:e} vs {lc:e}");
        }
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
    }

    /// An independent route: the C library's sin and cos, to 1 ulp (both are < 1 ulp from the
    /// true value, so they may round differently by one).
    #[test]
    fn agrees_with_the_c_library_to_one_ulp() {
        let mut rng = SplitMix64(11);
        for _ in 0..100_000 {
            let x = 10.0 * rng.sym();
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() <= x.sin().abs().max(1e-300) * f64::EPSILON, "sin({x})");
            assert!((c - x.cos()).abs() <= x.cos().abs().max(1e-300) * f64::EPSILON, "cos({x})");
        }
        // identities at the ends of the inline range
        let (s, c) = sin_cos(FRAC_PI_4);
        assert!((s - c).abs() <= f64::EPSILON && (s * s + c * c - 1.0).abs() <= 2.0 * f64::EPSILON);
    }
}
