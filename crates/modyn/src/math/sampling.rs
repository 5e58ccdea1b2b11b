//! Output sampling, shared by the simulators and inverse dynamics: the default spacing, and the
//! bound on how many samples one run may hold, checked before anything is allocated.

/// Output spacing when none is given [s].
pub const DEFAULT_SAMPLE_DT_S: f64 = 0.01;

/// Most samples a run may have (about 250 MB of inverse-dynamics output for a six-module chain;
/// 80 MB of a vehicle simulation).
pub const MAX_SAMPLES: usize = 1_000_000;

/// The spacing cannot be used over the run.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SamplingError {
    /// Zero, negative, NaN or infinite.
    #[error("sample spacing {0:?} s: expected a positive number of seconds")]
    Spacing(f64),
    /// The spacing would give more than [`MAX_SAMPLES`] samples.
    #[error(
        "sample spacing {dt_s:?} s over {duration_s:?} s gives {samples:.3e} samples, more than the {max} allowed; \
         use a larger spacing (or a shorter run)"
    )]
    TooMany {
        /// The spacing [s].
        dt_s: f64,
        /// The run's duration [s].
        duration_s: f64,
        /// How many samples that would be.
        samples: f64,
        /// [`MAX_SAMPLES`].
        max: usize,
    },
}

/// Room for the samples at 0, dt, 2 dt, … within `duration_s` plus the end, ⌈duration / dt⌉ + 1,
/// and one more: k·dt and duration / dt round independently, so a run may fit one sample more
/// below the end than the quotient says. An error if `dt_s` is not a positive number or the
/// count exceeds [`MAX_SAMPLES`].
pub fn sample_capacity(duration_s: f64, dt_s: f64) -> Result<usize, SamplingError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(SamplingError::Spacing(dt_s));
    }
    let samples = (duration_s / dt_s).ceil() + 1.0;
    if samples.is_nan() || samples > MAX_SAMPLES as f64 {
        return Err(SamplingError::TooMany { dt_s, duration_s, samples, max: MAX_SAMPLES });
    }
    Ok(samples as usize + 1)
}

/// The sample times 0, dt, 2 dt, … as the decimals a person means (fix 4 of issue 15): with
/// dt = m / 10^d its shortest decimal (0.05 = 5 / 10²), sample k is the double nearest to the
/// decimal k·m / 10^d, one correctly rounded division of two exact integers — so 3 × 0.05 is
/// 0.15, not k·dt = 0.15000000000000002. A dt with more digits than a double holds exactly
/// falls back to k·dt.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleGrid {
    dt_s: f64,
    /// (m, 10^d), both exact in f64, if dt = m / 10^d exactly as decimals.
    decimal: Option<(f64, f64)>,
}

impl SampleGrid {
    /// The grid of spacing `dt_s` (> 0, finite).
    pub fn new(dt_s: f64) -> SampleGrid {
        // "5e-2" → mantissa digits after the point and the exponent give d
        let sci = format!("{dt_s:e}");
        let (mantissa, exponent) = sci.split_once('e').expect("`{:e}` writes an exponent");
        let fraction_digits = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i32;
        let d = fraction_digits - exponent.parse::<i32>().expect("an integer exponent");
        let decimal = (0..=22).contains(&d).then(|| {
            let scale = 10f64.powi(d);
            ((dt_s * scale).round(), scale)
        });
        let decimal = decimal.filter(|&(m, scale)| m < 2f64.powi(53) && m / scale == dt_s);
        SampleGrid { dt_s, decimal }
    }

    /// Sample k's time [s].
    pub fn time(&self, k: usize) -> f64 {
        match self.decimal {
            Some((m, scale)) if (k as f64) * m < 2f64.powi(53) => (k as f64 * m) / scale,
            _ => k as f64 * self.dt_s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_times_are_the_decimals_asked_for() {
        let grid = SampleGrid::new(0.05);
        assert_eq!(grid.time(3), 0.15);
        assert_ne!(3.0 * 0.05, 0.15, "k·dt is not");
        for (dt, k, want) in [(0.01, 7, 0.07), (0.1, 3, 0.3), (0.0125, 9, 0.1125), (2.5, 3, 7.5), (1e-3, 1001, 1.001)] {
            assert_eq!(SampleGrid::new(dt).time(k), want, "{k} × {dt}");
        }
        // every time is the shortest decimal k·m / 10^d
        let grid = SampleGrid::new(0.01);
        for k in 0..100_000 {
            let t = grid.time(k);
            assert_eq!(t, format!("{}.{:02}", k / 100, k % 100).parse::<f64>().unwrap(), "{k}");
        }
        // a spacing with no short decimal keeps k·dt
        let third = 1.0 / 3.0;
        assert_eq!(SampleGrid::new(third).time(3), 3.0 * third);
        assert_eq!(SampleGrid::new(1e-300).time(2), 2e-300);
    }

    #[test]
    fn the_bound_counts_both_ends_and_refuses_what_would_not_fit() {
        // the count, and one to spare
        assert_eq!(sample_capacity(1.0, 0.25), Ok(5 + 1));
        assert_eq!(sample_capacity(1.0, 0.3), Ok(5 + 1)); // 0, 0.3, 0.6, 0.9 and 1.0
        assert_eq!(sample_capacity(0.0, 0.01), Ok(1 + 1));
        assert_eq!(sample_capacity(999_999.0, 1.0), Ok(MAX_SAMPLES + 1));
        assert!(sample_capacity(1_000_000.0, 1.0).is_err());
        for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(sample_capacity(1.0, dt), Err(SamplingError::Spacing(_))), "{dt}");
        }
        for (duration, dt) in [(20.0, 1e-9), (20.0, 1e-300), (1e12, 0.01), (f64::INFINITY, 0.01)] {
            assert!(matches!(sample_capacity(duration, dt), Err(SamplingError::TooMany { .. })), "{duration} {dt}");
        }
        let message = sample_capacity(20.0, 1e-300).unwrap_err().to_string();
        assert!(
            message.contains("1e-300 s") && message.contains("2.000e301 samples") && message.len() < 200,
            "{message}"
        );
    }
}
