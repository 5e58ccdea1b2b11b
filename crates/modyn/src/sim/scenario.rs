//! Scenario files: initial state, inputs, time span and tolerances of a vehicle simulation.
//!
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

use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::inputs::{Program, ProgramSpec};
use super::integrator::{Method, Tolerances};
use super::sampling::DEFAULT_SAMPLE_DT_S;
use crate::model::Vehicle;
use crate::model::file::{Expect, checked};
use crate::source::{InputError, LoadError, SourceFile};

/// Initial state of the vehicle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Initial {
    /// φ_b [rad].
    pub phi_b_rad: f64,
    /// θ [rad].
    pub theta_rad: f64,
    /// φ̇_b [rad/s].
    pub phi_b_dot_rad_s: f64,
    /// θ̇ [rad/s].
    pub theta_dot_rad_s: f64,
    /// x_b [m].
    pub x_m: f64,
    /// y_b [m].
    pub y_m: f64,
    /// ψ_b [rad].
    pub psi_rad: f64,
}

/// Generalized forces on η = [φ_b, θ]: Γ̄ = [τ_w(t) − b_w φ̇_b, τ_j(t) − b_j θ̇].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Inputs {
    /// τ_w(t), on the base wheels [N·m].
    pub wheel_torque_nm: Program,
    /// τ_j(t), on the articulation joint [N·m].
    pub joint_torque_nm: Program,
    /// b_w [N·m·s/rad].
    pub wheel_damping_nms: f64,
    /// b_j [N·m·s/rad].
    pub joint_damping_nms: f64,
}

impl Inputs {
    /// Γ̄ at time t and rates η̇ [N·m].
    #[inline]
    pub fn generalized_force(&self, t: f64, phi_b_dot: f64, theta_dot: f64) -> [f64; 2] {
        [
            self.wheel_torque_nm.value(t) - self.wheel_damping_nms * phi_b_dot,
            self.joint_torque_nm.value(t) - self.joint_damping_nms * theta_dot,
        ]
    }
}

/// A validated scenario.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Scenario {
    /// Name (file stem unless given).
    pub name: String,
    /// Free text.
    pub description: String,
    /// Initial state.
    pub initial: Initial,
    /// Inputs.
    pub inputs: Inputs,
    /// End of the simulation [s] (it starts at 0).
    pub t_end_s: f64,
    /// Integrator tolerances.
    pub tolerances: Tolerances,
    /// Integration method.
    pub method: Method,
    /// Output sample spacing [s].
    pub sample_dt_s: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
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
pub(crate) struct SolverFile {
    t_end_s: Spanned<f64>,
    rtol: Spanned<f64>,
    atol: Spanned<f64>,
    sample_dt_s: Option<Spanned<f64>>,
    method: Option<Method>,
}

/// What a `[solver]` table says, validated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SolverSettings {
    pub(crate) t_end_s: f64,
    pub(crate) tolerances: Tolerances,
    pub(crate) method: Method,
    pub(crate) sample_dt_s: f64,
}

impl SolverFile {
    /// Checks the table: positive span and tolerances, rtol in [1e-14, 1).
    pub(crate) fn validate(&self, source: &SourceFile) -> Result<SolverSettings, InputError> {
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
pub fn load(path: &Path, vehicle: &Vehicle) -> Result<Scenario, LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse(&source, vehicle)?)
}

/// Validates a scenario from its text.
pub fn parse(source: &SourceFile, vehicle: &Vehicle) -> Result<Scenario, InputError> {
    let file: ScenarioFile = source.parse()?;
    let finite = |key: &str, v: &Spanned<f64>| -> Result<f64, InputError> {
        if v.get_ref().is_finite() {
            Ok(*v.get_ref())
        } else {
            Err(source.value_error(v.span(), key, "expected a finite number"))
        }
    };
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

/// The scenarios shipped in `scenarios/`, built into the binary.
pub mod builtin {
    use super::*;

    /// Seed 001's four simulation cases (section 4), as (file name, text).
    pub const CASES: [(&str, &str); 4] = [
        ("scenarios/case1.toml", include_str!("../../../../scenarios/case1.toml")),
        ("scenarios/case2.toml", include_str!("../../../../scenarios/case2.toml")),
        ("scenarios/case3.toml", include_str!("../../../../scenarios/case3.toml")),
        ("scenarios/case4.toml", include_str!("../../../../scenarios/case4.toml")),
    ];

    /// Case `n` (1-4) for `vehicle`.
    pub fn case(n: usize, vehicle: &Vehicle) -> Result<Scenario, InputError> {
        let (path, text) = CASES[n - 1];
        parse(&SourceFile::from_text(path, text), vehicle)
    }
}
