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

#[cfg(test)]
mod tests {
    use super::*;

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
