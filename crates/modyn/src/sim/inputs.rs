//! Input programs: a generalized force as a function of time (constant, step, ramp, sine).
//! Scenario files write them as a number or an inline table (`input::scenario`); values are in
//! the unit of the key they are given for.

use std::f64::consts::TAU;

use serde::Deserialize;

/// A force or torque program u(t), in the unit of the quantity it drives.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum Program {
    /// u = value.
    Constant {
        /// The value.
        value: f64,
    },
    /// u = before for t < at_s, after from then on.
    Step {
        /// Switching time [s].
        at_s: f64,
        /// Value before.
        before: f64,
        /// Value after.
        after: f64,
    },
    /// u = from until start_s, linear to `to` at end_s, then `to`.
    Ramp {
        /// Start of the ramp [s].
        start_s: f64,
        /// End of the ramp [s].
        end_s: f64,
        /// Value before.
        from: f64,
        /// Value after.
        to: f64,
    },
    /// u = offset + amplitude sin(2π f t + phase).
    Sine {
        /// Amplitude.
        amplitude: f64,
        /// Frequency [Hz].
        frequency_hz: f64,
        /// Phase [deg].
        #[serde(default)]
        phase_deg: f64,
        /// Mean value.
        #[serde(default)]
        offset: f64,
    },
}

impl Program {
    /// u(t).
    #[inline]
    pub fn value(&self, t: f64) -> f64 {
        match *self {
            Program::Constant { value } => value,
            Program::Step { at_s, before, after } => {
                if t < at_s {
                    before
                } else {
                    after
                }
            }
            Program::Ramp { start_s, end_s, from, to } => {
                let s = ((t - start_s) / (end_s - start_s)).clamp(0.0, 1.0);
                from + (to - from) * s
            }
            Program::Sine { amplitude, frequency_hz, phase_deg, offset } => {
                offset + amplitude * (TAU * frequency_hz * t + phase_deg.to_radians()).sin()
            }
        }
    }

    /// Times where u or its slope jumps; the integrator restarts there so that no step straddles
    /// a discontinuity.
    pub fn breakpoints(&self) -> Vec<f64> {
        match *self {
            Program::Step { at_s, .. } => vec![at_s],
            Program::Ramp { start_s, end_s, .. } => vec![start_s, end_s],
            Program::Constant { .. } | Program::Sine { .. } => Vec::new(),
        }
    }

    /// The numbers that must be finite, by name, and a complaint about the program as a whole.
    pub fn problem(&self) -> Option<String> {
        let numbers: Vec<f64> = match *self {
            Program::Constant { value } => vec![value],
            Program::Step { at_s, before, after } => vec![at_s, before, after],
            Program::Ramp { start_s, end_s, from, to } => vec![start_s, end_s, from, to],
            Program::Sine { amplitude, frequency_hz, phase_deg, offset } => {
                vec![amplitude, frequency_hz, phase_deg, offset]
            }
        };
        if numbers.iter().any(|x| !x.is_finite()) {
            return Some("expected finite numbers".into());
        }
        match *self {
            Program::Ramp { start_s, end_s, .. } if end_s <= start_s => Some("expected end_s > start_s".into()),
            Program::Sine { frequency_hz, .. } if frequency_hz < 0.0 => Some("expected frequency_hz >= 0".into()),
            _ => None,
        }
    }
}
