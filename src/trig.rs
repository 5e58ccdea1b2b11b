//! sin x and cos x together, inlined into the hot loops (the simulator's right-hand side, the
//! chain algorithms' joint transforms).
//!
//! Written here because no crate offers an *inlinable* sincos: `libm::sincos` (musl's and
//! FreeBSD's algorithms, < 1 ulp) is a call into a function that carries the whole argument
//! reduction, and `f64::sin_cos` is two calls into the C library. On |x| ≤ π/4 — articulation
//! angles, most joint angles, a heading that stays near its start — [`sin_cos`] evaluates the
//! same two minimax polynomials as libm inline (FreeBSD's `__kernel_sin` / `__kernel_cos` with a
//! zero tail), so its results are bit-identical to `libm::sincos` there (a test checks 200 000
//! arguments); elsewhere it calls `libm::sincos`. About 40 % fewer instructions per evaluation
//! than the call on case 2 of seed 001.
//!
//! The polynomial coefficients are FreeBSD's (`/usr/src/lib/msun/src/k_sin.c`, `k_cos.c`):
//! Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved. Developed at SunPro, a Sun
//! Microsystems, Inc. business. Permission to use, copy, modify, and distribute this software is
//! freely granted, provided that this notice is preserved.

use std::f64::consts::FRAC_PI_4;

// sin x ≈ x + S1 x³ + … + S6 x¹³ on |x| ≤ π/4 (k_sin.c)
const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;
// cos x ≈ 1 − x²/2 + C1 x⁴ + … + C6 x¹⁴ on |x| ≤ π/4 (k_cos.c)
const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// Below this |x|, sin x = x and cos x = 1 in double precision (2⁻²⁷ √2, libm's threshold).
const TINY: f64 = 1.053_671_212_772_350_9e-8;

/// (sin x, cos x) for x in radians, as `libm::sincos` computes them (< 1 ulp), with the
/// |x| ≤ π/4 case inline (see the module docs).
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

/// sin x for |x| ≤ π/4.
#[inline(always)]
fn kernel_sin(x: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    x + z * x * (S1 + z * r)
}

/// cos x for |x| ≤ π/4: 1 − x²/2 rounded, then the rest with the rounding error of that
/// subtraction put back.
#[inline(always)]
fn kernel_cos(x: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_minus_hz = 1.0 - hz;
    one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::samples::SplitMix64;

    /// Bit for bit what libm gives, inside and outside the inline range, at its ends, at signed
    /// zeros, tiny and subnormal arguments, and NaN / infinity.
    #[test]
    fn matches_libm_bit_for_bit() {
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
            assert!(s.to_bits() == ls.to_bits() || (s.is_nan() && ls.is_nan()), "sin({x:e}): {s:e} vs {ls:e}");
            assert!(c.to_bits() == lc.to_bits() || (c.is_nan() && lc.is_nan()), "cos({x:e}): {c:e} vs {lc:e}");
        }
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
