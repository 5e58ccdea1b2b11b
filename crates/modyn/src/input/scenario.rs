//! Scenario files: the initial state, inputs, time span and tolerances of a simulation — of the
//! center-articulated vehicle ([`load`]) or of a serial chain ([`load_chain`]); both share the
//! `[solver]` table.
//!
//! Vehicle scenario:
//! ```toml
//! [initial]          # required: phi_b_rad, theta_deg, phi_b_dot_rad_s, theta_dot_rad_s
//! phi_b_rad = 0.0    # optional: x_m, y_m, psi_rad (pose; 0 if absent)
//! theta_deg = 10.0
//! phi_b_dot_rad_s = 0.0
//! theta_dot_rad_s = 0.0
//! [inputs]           # torques are programs (see sim::inputs); damping is viscous
//! wheel_torque_nm = 1.0
//! joint_torque_nm = 0.0
//! wheel_damping_nms = 0.0
//! joint_damping_nms = 0.0
//! [solver]           # optional: sample_dt_s (output spacing, default 0.01 s),
//!                    #           method = "dopri5" (default) | "dop853"
//! t_end_s = 20.0
//! rtol = 1e-6
//! atol = 1e-8
//! ```
//!
//! Chain scenario (values in each module's unit: m or rad, N or N·m, N·s/m or N·m·s/rad):
//! ```toml
//! [initial.position]      # per module; missing ones are 0
//! q1 = 0.5
//! [initial.velocity]
//! q1 = 0.0
//! [inputs.force]          # a number or a program (see sim::inputs); missing ones are 0
//! q1 = { kind = "sine", amplitude = 0.5, frequency_hz = 1.0 }
//! [inputs.damping]        # viscous, >= 0
//! q1 = 0.1
//! [solver]
//! t_end_s = 5.0
//! rtol = 1e-8
//! atol = 1e-10
//! ```
//!
//! A program is a bare number (constant) or an inline table with a `kind`:
//! ```toml
//! wheel_torque_nm = 1.0
//! joint_torque_nm = { kind = "step", at_s = 2.0, before = 0.0, after = 0.1 }
//! joint_torque_nm = { kind = "ramp", start_s = 0.0, end_s = 5.0, from = 0.0, to = 0.1 }
//! joint_torque_nm = { kind = "sine", amplitude = 0.1, frequency_hz = 0.5, phase_deg = 0.0, offset = 0.0 }
//! ```

use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::source::{InputError, LoadError, SourceFile};
use super::values::{Expect, checked, number};
use crate::math::sampling::DEFAULT_SAMPLE_DT_S;
use crate::model::{Chain, Vehicle};
use crate::sim::chain::{ChainScenario, MAX_MODULES};
use crate::sim::inputs::Program;
use crate::sim::integrator::{Method, Tolerances};
use crate::sim::scenario::{Initial, Inputs, Scenario};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleScenarioFile {
    name: Option<Spanned<String>>,
    description: Option<String>,
    initial: InitialFile,
    inputs: InputsFile,
    solver: SolverFile,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InitialFile {
    phi_b_rad: Spanned<f64>,
    theta_deg: Spanned<f64>,
    phi_b_dot_rad_s: Spanned<f64>,
    theta_dot_rad_s: Spanned<f64>,
    x_m: Option<Spanned<f64>>,
    y_m: Option<Spanned<f64>>,
    psi_rad: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InputsFile {
    wheel_torque_nm: Spanned<ProgramSpec>,
    joint_torque_nm: Spanned<ProgramSpec>,
    wheel_damping_nms: Spanned<f64>,
    joint_damping_nms: Spanned<f64>,
}

/// A scenario's `[solver]` table, shared by vehicle and chain scenarios.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SolverFile {
    t_end_s: Spanned<f64>,
    rtol: Spanned<f64>,
    atol: Spanned<f64>,
    sample_dt_s: Option<Spanned<f64>>,
    method: Option<Method>,
}

/// What a `[solver]` table says, validated.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SolverSettings {
    t_end_s: f64,
    tolerances: Tolerances,
    method: Method,
    sample_dt_s: f64,
}

impl SolverFile {
    /// Checks the table: positive span and tolerances, rtol in [1e-14, 1).
    fn validate(&self, source: &SourceFile) -> Result<SolverSettings, InputError> {
        let t_end_s = checked(source, "solver.t_end_s", "duration [s]", &self.t_end_s, Expect::Positive)?;
        let rtol = checked(source, "solver.rtol", "relative tolerance", &self.rtol, Expect::Positive)?;
        if !(1e-14..1.0).contains(&rtol) {
            return Err(source.value_error(
                self.rtol.span(),
                "solver.rtol",
                "expected a relative tolerance between 1e-14 and 1",
            ));
        }
        let atol = checked(source, "solver.atol", "absolute tolerance", &self.atol, Expect::Positive)?;
        let sample_dt_s = match &self.sample_dt_s {
            Some(dt) => checked(source, "solver.sample_dt_s", "sample spacing [s]", dt, Expect::Positive)?,
            None => DEFAULT_SAMPLE_DT_S,
        };
        Ok(SolverSettings {
            t_end_s,
            tolerances: Tolerances { rtol, atol },
            method: self.method.unwrap_or_default(),
            sample_dt_s,
        })
    }
}

/// Reads a scenario for `vehicle` (the initial θ must be a regular configuration of it).
///
/// ```
/// let robot = modyn::input::builtin::articulated_inspection();
/// let case2 = modyn::input::scenario::load("../../scenarios/case2.toml".as_ref(), &robot).unwrap();
/// assert_eq!((case2.name.as_str(), case2.t_end_s), ("case2", 20.0));
/// ```
pub fn load(path: &Path, vehicle: &Vehicle) -> Result<Scenario, LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse(&source, vehicle)?)
}

/// Validates a scenario from its text.
///
/// ```
/// use modyn::input::SourceFile;
/// let robot = modyn::input::builtin::articulated_inspection();
/// let text = std::fs::read_to_string("../../scenarios/case1.toml").unwrap();
/// let s = modyn::input::scenario::parse(&SourceFile::from_text("case1.toml", text), &robot).unwrap();
/// assert_eq!(s.name, "case1");
/// ```
pub fn parse(source: &SourceFile, vehicle: &Vehicle) -> Result<Scenario, InputError> {
    let file: VehicleScenarioFile = source.parse()?;
    let finite = |key: &str, v: &Spanned<f64>| number(source, key, "number", v);
    let optional = |key: &str, v: &Option<Spanned<f64>>| v.as_ref().map_or(Ok(0.0), |v| finite(key, v));
    let i = &file.initial;
    let theta_rad = finite("initial.theta_deg", &i.theta_deg)?.to_radians();
    if !vehicle.is_regular(theta_rad) {
        return Err(source.value_error(
            i.theta_deg.span(),
            "initial.theta_deg",
            format!(
                "singular configuration for model `{}`: L2 + L1 cos θ = {:.3e} m; the reduced model needs \
                 L2 + L1 cos θ ≠ 0 (with L1 = L2 that is |θ| < 180°)",
                vehicle.name,
                vehicle.singularity_distance_m(theta_rad)
            ),
        ));
    }
    let initial = Initial {
        phi_b_rad: finite("initial.phi_b_rad", &i.phi_b_rad)?,
        theta_rad,
        phi_b_dot_rad_s: finite("initial.phi_b_dot_rad_s", &i.phi_b_dot_rad_s)?,
        theta_dot_rad_s: finite("initial.theta_dot_rad_s", &i.theta_dot_rad_s)?,
        x_m: optional("initial.x_m", &i.x_m)?,
        y_m: optional("initial.y_m", &i.y_m)?,
        psi_rad: optional("initial.psi_rad", &i.psi_rad)?,
    };
    let program = |key: &str, p: &Spanned<ProgramSpec>| -> Result<Program, InputError> {
        let ProgramSpec(program) = *p.get_ref();
        match program.problem() {
            Some(problem) => Err(source.value_error(p.span(), key, problem)),
            None => Ok(program),
        }
    };
    let inp = &file.inputs;
    let inputs = Inputs {
        wheel_torque_nm: program("inputs.wheel_torque_nm", &inp.wheel_torque_nm)?,
        joint_torque_nm: program("inputs.joint_torque_nm", &inp.joint_torque_nm)?,
        wheel_damping_nms: checked(
            source,
            "inputs.wheel_damping_nms",
            "damping [N·m·s/rad]",
            &inp.wheel_damping_nms,
            Expect::NonNegative,
        )?,
        joint_damping_nms: checked(
            source,
            "inputs.joint_damping_nms",
            "damping [N·m·s/rad]",
            &inp.joint_damping_nms,
            Expect::NonNegative,
        )?,
    };
    let SolverSettings { t_end_s, tolerances, method, sample_dt_s } = file.solver.validate(source)?;
    Ok(Scenario {
        name: source.output_name(file.name, "scenario")?,
        description: file.description.unwrap_or_default(),
        initial,
        inputs,
        t_end_s,
        tolerances,
        method,
        sample_dt_s,
    })
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ChainScenarioFile {
    name: Option<Spanned<String>>,
    #[allow(dead_code)] // free text for the reader of the file
    description: Option<String>,
    #[serde(default)]
    initial: ChainInitialFile,
    #[serde(default)]
    inputs: ChainInputsFile,
    solver: SolverFile,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ChainInitialFile {
    #[serde(default)]
    position: BTreeMap<String, Spanned<f64>>,
    #[serde(default)]
    velocity: BTreeMap<String, Spanned<f64>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ChainInputsFile {
    #[serde(default)]
    force: BTreeMap<String, Spanned<ProgramSpec>>,
    #[serde(default)]
    damping: BTreeMap<String, Spanned<f64>>,
}

/// Reads a chain scenario for `chain`.
///
/// ```
/// let arm = modyn::input::builtin::trttr_demining();
/// let free = modyn::input::scenario::load_chain("../../scenarios/trttr-free.toml".as_ref(), &arm).unwrap();
/// assert!(free.t_end_s > 0.0);
/// ```
pub fn load_chain(path: &Path, chain: &Chain) -> Result<ChainScenario, LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse_chain(&source, chain)?)
}

/// Validates a chain scenario from its text.
///
/// ```
/// use modyn::input::SourceFile;
/// let arm = modyn::input::builtin::chain("pendulum.toml").unwrap();
/// let text = "[initial.position]\nq = 0.1\n[solver]\nt_end_s = 1.0\nrtol = 1e-8\natol = 1e-10\n";
/// let s = modyn::input::scenario::parse_chain(&SourceFile::from_text("swing.toml", text), &arm).unwrap();
/// assert_eq!(s.position, [0.1]);
/// ```
pub fn parse_chain(source: &SourceFile, chain: &Chain) -> Result<ChainScenario, InputError> {
    let file: ChainScenarioFile = source.parse()?;
    let names = chain.coordinate_names();
    if chain.dof() > MAX_MODULES {
        return Err(source.error_at(
            0,
            None,
            format!(
                "the model `{}` has {} modules; simulation takes chains of up to {MAX_MODULES}",
                chain.name,
                chain.dof()
            ),
        ));
    }
    // a per-module table: every key a module, every value checked by `value`
    fn per_module<V: Clone, F>(
        source: &SourceFile,
        names: &[&str],
        table: &str,
        map: &BTreeMap<String, Spanned<V>>,
        default: V,
        value: F,
    ) -> Result<Vec<V>, InputError>
    where
        F: Fn(&str, &Spanned<V>) -> Result<V, InputError>,
    {
        let mut out = vec![default; names.len()];
        for (key, v) in map {
            let full = format!("{table}.{key}");
            let Some(i) = names.iter().position(|n| n == key) else {
                return Err(source.value_error(
                    v.span(),
                    &full,
                    format!("unknown module `{key}`; the model's modules are {}", names.join(", ")),
                ));
            };
            out[i] = value(&full, v)?;
        }
        Ok(out)
    }
    let finite = |key: &str, v: &Spanned<f64>| number(source, key, "number", v);
    let position = per_module(source, &names, "initial.position", &file.initial.position, 0.0, finite)?;
    let velocity = per_module(source, &names, "initial.velocity", &file.initial.velocity, 0.0, finite)?;
    let force = per_module(
        source,
        &names,
        "inputs.force",
        &file.inputs.force,
        ProgramSpec(Program::Constant { value: 0.0 }),
        |key, p| match p.get_ref().0.problem() {
            Some(problem) => Err(source.value_error(p.span(), key, problem)),
            None => Ok(*p.get_ref()),
        },
    )?
    .into_iter()
    .map(|p| p.0)
    .collect();
    let damping = per_module(source, &names, "inputs.damping", &file.inputs.damping, 0.0, |key, v| {
        checked(source, key, "damping", v, Expect::NonNegative)
    })?;
    let solver = file.solver.validate(source)?;
    Ok(ChainScenario {
        name: source.output_name(file.name, "scenario")?,
        position,
        velocity,
        force,
        damping,
        t_end_s: solver.t_end_s,
        tolerances: solver.tolerances,
        method: solver.method,
        sample_dt_s: solver.sample_dt_s,
    })
}

/// A program as written in a file: a bare number (constant) or a table with `kind`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ProgramSpec(Program);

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

    fn program(text: &str) -> Result<Program, toml::de::Error> {
        toml::from_str::<Holder>(text).map(|h| h.u.0)
    }

    #[test]
    fn every_form_parses_and_evaluates() {
        assert_eq!(program("u = 2").unwrap().value(5.0), 2.0);
        let step = program("u = { kind = \"step\", at_s = 1.0, before = 0.0, after = 3.0 }").unwrap();
        assert_eq!((step.value(0.999), step.value(1.0)), (0.0, 3.0));
        assert_eq!(step.breakpoints(), vec![1.0]);
        let ramp = program("u = { kind = \"ramp\", start_s = 1.0, end_s = 3.0, from = 0.0, to = 4.0 }").unwrap();
        assert_eq!((ramp.value(0.0), ramp.value(2.0), ramp.value(9.0)), (0.0, 2.0, 4.0));
        let sine = program("u = { kind = \"sine\", amplitude = 2.0, frequency_hz = 0.25, phase_deg = 90.0 }").unwrap();
        assert!((sine.value(0.0) - 2.0).abs() < 1e-15 && (sine.value(2.0) + 2.0).abs() < 1e-14);
    }

    #[test]
    fn a_bad_program_is_a_clear_error() {
        let e = program("u = { kind = \"pulse\", at_s = 1.0 }").unwrap_err();
        assert!(e.message().contains("pulse"), "{e}");
        let e = program("u = \"one\"").unwrap_err();
        assert!(e.message().contains("a number, or a table"), "{e}");
        let ramp = program("u = { kind = \"ramp\", start_s = 3.0, end_s = 1.0, from = 0.0, to = 4.0 }").unwrap();
        assert!(ramp.problem().unwrap().contains("end_s"));
    }
}
