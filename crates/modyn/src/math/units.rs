//! Unit conversions and the display of numbers — used at I/O only; everything inside is SI with
//! radians.
//!
//! [`shortest`] is how every number reaches a reader (fix 4 of issue 15): the shortest decimal
//! that reads back to the same `f64` (Rust's `Display`, which is round-trip exact), in
//! scientific notation outside [1e-4, 1e15) so that a 309-digit mass prints as `1e308`; an exact
//! zero prints `0` whatever its sign.

use std::f64::consts::PI;

/// Radians per second in one rpm (2π / 60) [rad/s].
pub const RAD_S_PER_RPM: f64 = 2.0 * PI / 60.0;

/// Exact factor of M [N·m] = K · P [kW] / n [rpm]: K = 60 000 / (2π) = 9549.297 [N·m·rpm/kW].
pub const NM_PER_KW_PER_RPM: f64 = 60_000.0 / (2.0 * PI);

/// 1 kg·cm (kilogram-force centimetre) in N·m: g_n × 0.01 m with the standard gravity
/// g_n = 9.80665 m/s² (exact by definition).
pub const NM_PER_KGCM: f64 = 0.0980665;

/// Speed in rad/s from rpm: ω = 2π n / 60.
pub fn rpm_to_rad_s(rpm: f64) -> f64 {
    rpm * PI / 30.0
}

/// Speed in rpm from rad/s: n = 60 ω / (2π).
pub fn rad_s_to_rpm(rad_s: f64) -> f64 {
    rad_s * 30.0 / PI
}

/// `x` as the shortest decimal that reads back to it: positional in [1e-4, 1e15) (by
/// magnitude), else `d.ddde±N`; `0` for ±0; `NaN`, `inf`, `-inf` as Rust writes them.
///
/// ```
/// use modyn::math::units::shortest;
/// assert_eq!(shortest(0.1 + 0.2), "0.30000000000000004");
/// assert_eq!(shortest(1e308), "1e308");
/// assert_eq!(shortest(2.5e-7), "2.5e-7");
/// assert_eq!(shortest(-0.0), "0");
/// assert_eq!(shortest(41.0), "41");
/// ```
pub fn shortest(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if !x.is_finite() || (1e-4..1e15).contains(&a) { format!("{x}") } else { format!("{x:e}") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shortest_reads_back_exactly_and_stays_short() {
        for x in [1e-4, 9.999e-5, 1e15, 999_999_999_999_999.9, -3.25, 1e-300, f64::MAX, f64::MIN_POSITIVE, 0.15] {
            let s = shortest(x);
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        assert_eq!(shortest(1e15), "1e15");
        assert_eq!(shortest(0.0001), "0.0001");
        assert_eq!(shortest(f64::NAN), "NaN");
    }

    #[test]
    fn rpm_round_trips() {
        assert!((rad_s_to_rpm(rpm_to_rad_s(3000.0)) - 3000.0).abs() < 1e-12);
        assert!((rpm_to_rad_s(60.0) - 2.0 * PI).abs() < 1e-15);
        assert_eq!(RAD_S_PER_RPM, rpm_to_rad_s(1.0));
    }
}
