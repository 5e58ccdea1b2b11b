//! Input programs: a generalized force as a function of time (constant, step, ramp, sine), and
//! their TOML form.
//!
//! In a scenario file a program is either a number (constant) or an inline table with a `kind`:
//! ```toml
//! wheel_torque_nm = 1.0
//! joint_torque_nm = { kind = "step", at_s = 2.0, before = 0.0, after = 0.1 }
//! joint_torque_nm = { kind = "ramp", start_s = 0.0, end_s = 5.0, from = 0.0, to = 0.1 }
//! joint_torque_nm = { kind = "sine", amplitude = 0.1, frequency_hz = 0.5, phase_deg = 0.0, offset = 0.0 }
//! ```
//! Values are in the unit of the key they are given for.

use serde::Deserialize;
use std::f64::consts::TAU;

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

/// A program as written in a file: a bare number (constant) or a table with `kind`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProgramSpec(pub Program);

impl<'de> Deserialize<'de> for ProgramSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = ProgramSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number, or a table with kind = \"constant\" | \"step\" | \"ramp\" | \"sine\"")
            }
            fn visit_f64<E>(self, value: f64) -> Result<ProgramSpec, E> {
                Ok(ProgramSpec(Program::Constant { value }))
            }
            fn visit_i64<E>(self, value: i64) -> Result<ProgramSpec, E> {
                Ok(ProgramSpec(Program::Constant { value: value as f64 }))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<ProgramSpec, A::Error> {
                Program::deserialize(serde::de::value::MapAccessDeserializer::new(map)).map(ProgramSpec)
            }
        }
        d.deserialize_any(Visitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize)]
    struct Holder {
        u: ProgramSpec,
    }

    fn parse(text: &str) -> Result<Program, toml::de::Error> {
        toml::from_str::<Holder>(text).map(|h| h.u.0)
    }

    #[test]
    fn every_form_parses_and_evaluates() {
        assert_eq!(parse("u = 2").unwrap().value(5.0), 2.0);
        let step = parse("u = { kind = \"step\", at_s = 1.0, before = 0.0, after = 3.0 }").unwrap();
        assert_eq!((step.value(0.999), step.value(1.0)), (0.0, 3.0));
        assert_eq!(step.breakpoints(), vec![1.0]);
        let ramp = parse("u = { kind = \"ramp\", start_s = 1.0, end_s = 3.0, from = 0.0, to = 4.0 }").unwrap();
        assert_eq!((ramp.value(0.0), ramp.value(2.0), ramp.value(9.0)), (0.0, 2.0, 4.0));
        let sine = parse("u = { kind = \"sine\", amplitude = 2.0, frequency_hz = 0.25, phase_deg = 90.0 }").unwrap();
        assert!((sine.value(0.0) - 2.0).abs() < 1e-15 && (sine.value(2.0) + 2.0).abs() < 1e-14);
    }

    #[test]
    fn a_bad_program_is_a_clear_error() {
        let e = parse("u = { kind = \"pulse\", at_s = 1.0 }").unwrap_err();
        assert!(e.message().contains("pulse"), "{e}");
        let e = parse("u = \"one\"").unwrap_err();
        assert!(e.message().contains("a number, or a table"), "{e}");
        let ramp = parse("u = { kind = \"ramp\", start_s = 3.0, end_s = 1.0, from = 0.0, to = 4.0 }").unwrap();
        assert!(ramp.problem().unwrap().contains("end_s"));
    }
}
