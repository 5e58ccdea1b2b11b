//! Model files (TOML): schema, loading and validation.
//!
//! A file's top-level `kind` says which robot it describes. Every problem is reported as one
//! [`InputError`] naming the file, line, key, value and what was expected.

use std::path::Path;

use nalgebra::{Matrix3, Rotation3, Vector3};
use serde::Deserialize;
use toml::Spanned;

use super::chain::{Body, Chain, ChainModule, ChainState, JointKind, inertia_problem};
use super::drive_file::{DriveFile, drive};
use super::traction_file::{TractionFile, WallPressFile, traction, wall_press};
use super::vehicle::{Module, Vehicle, WheelEnergy, Wheels};
use crate::source::{InputError, LoadError, SourceFile};

/// A validated robot model.
#[derive(Debug, Clone, PartialEq)]
pub enum Model {
    /// A center-articulated two-module vehicle (seed 001).
    Vehicle(Vehicle),
    /// A serial chain of translation and rotation modules on a fixed base (seed 000's arm).
    Chain(Chain),
}

/// Something legal but suspicious in a model file.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning(pub String);

/// Reads and validates a model file.
pub fn load(path: &Path) -> Result<(Model, Vec<Warning>), LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse(&source)?)
}

/// Validates a model from its text.
pub fn parse(source: &SourceFile) -> Result<(Model, Vec<Warning>), InputError> {
    #[derive(Deserialize)]
    struct Kind {
        kind: Option<Spanned<String>>,
    }
    // Peek at `kind` only (other keys ignored); the full schema of that kind is checked next.
    let kind: Kind = source.parse()?;
    let Some(kind) = kind.kind else {
        return Err(source.error_at(0, Some("kind"), format!("missing key `kind`; expected one of {KINDS}")));
    };
    match kind.get_ref().as_str() {
        "center-articulated" => vehicle(source).map(|(v, w)| (Model::Vehicle(v), w)),
        "chain" => chain(source).map(|(c, w)| (Model::Chain(c), w)),
        _ => Err(source.value_error(kind.span(), "kind", format!("unknown model kind; expected one of {KINDS}"))),
    }
}

const KINDS: &str = "\"center-articulated\", \"chain\"";

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleFile {
    #[allow(dead_code)] // checked by `parse` before this schema is used
    kind: String,
    name: Option<String>,
    #[allow(dead_code)] // free text for the reader of the file
    description: Option<String>,
    wheel_energy: Option<WheelEnergy>,
    base: ModuleFile,
    trailer: ModuleFile,
    wheels: WheelsFile,
    wall_press: Option<WallPressFile>,
    traction: Option<TractionFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ModuleFile {
    mass_kg: Spanned<f64>,
    yaw_inertia_kg_m2: Spanned<f64>,
    joint_to_axle_m: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WheelsFile {
    radius_m: Spanned<f64>,
    mass_kg: Spanned<f64>,
    spin_inertia_kg_m2: Spanned<f64>,
    count_per_module: Spanned<i64>,
}

/// What a number in a model file must be.
#[derive(Clone, Copy)]
pub(crate) enum Expect {
    Positive,
    NonNegative,
}

/// Checks a spanned number: finite, and positive or non-negative as `expect` says.
pub(crate) fn checked(
    source: &SourceFile,
    key: &str,
    what: &str,
    value: &Spanned<f64>,
    expect: Expect,
) -> Result<f64, InputError> {
    let v = *value.get_ref();
    let fail = |m: String| Err(source.value_error(value.span(), key, m));
    if !v.is_finite() {
        return fail(format!("expected a finite {what}"));
    }
    match expect {
        Expect::Positive if v <= 0.0 => fail(format!("expected a positive {what}")),
        Expect::NonNegative if v < 0.0 => fail(format!("expected a non-negative {what}")),
        _ => Ok(v),
    }
}

fn vehicle(source: &SourceFile) -> Result<(Vehicle, Vec<Warning>), InputError> {
    let file: VehicleFile = source.parse()?;
    let module = |name: &str, m: &ModuleFile| -> Result<Module, InputError> {
        Ok(Module {
            mass_kg: checked(source, &format!("{name}.mass_kg"), "mass [kg]", &m.mass_kg, Expect::Positive)?,
            yaw_inertia_kg_m2: checked(
                source,
                &format!("{name}.yaw_inertia_kg_m2"),
                "moment of inertia [kg·m²]",
                &m.yaw_inertia_kg_m2,
                Expect::NonNegative,
            )?,
            joint_to_axle_m: checked(
                source,
                &format!("{name}.joint_to_axle_m"),
                "length [m]",
                &m.joint_to_axle_m,
                Expect::Positive,
            )?,
        })
    };
    let base = module("base", &file.base)?;
    let trailer = module("trailer", &file.trailer)?;
    let w = &file.wheels;
    let count = *w.count_per_module.get_ref();
    if !(1..=64).contains(&count) {
        return Err(source.value_error(
            w.count_per_module.span(),
            "wheels.count_per_module",
            "expected a whole number of wheels per module between 1 and 64",
        ));
    }
    let wheels = Wheels {
        radius_m: checked(source, "wheels.radius_m", "radius [m]", &w.radius_m, Expect::Positive)?,
        mass_kg: checked(source, "wheels.mass_kg", "mass [kg]", &w.mass_kg, Expect::Positive)?,
        spin_inertia_kg_m2: checked(
            source,
            "wheels.spin_inertia_kg_m2",
            "moment of inertia [kg·m²]",
            &w.spin_inertia_kg_m2,
            Expect::NonNegative,
        )?,
        count_per_module: count as u32,
    };
    let mut warnings = Vec::new();
    // A wheel of mass m and radius r has I ≤ m r² (all mass on the rim).
    let rim = wheels.mass_kg * wheels.radius_m.powi(2);
    if wheels.spin_inertia_kg_m2 > rim {
        warnings.push(Warning(format!(
            "wheels.spin_inertia_kg_m2 = {} exceeds m r² = {rim:.3e} kg·m², the most a wheel of {} kg and \
             radius {} m can have; physical only if it includes the reflected inertia of the drive",
            wheels.spin_inertia_kg_m2, wheels.mass_kg, wheels.radius_m
        )));
    }
    let vehicle = Vehicle {
        name: file.name.unwrap_or_else(|| file_stem(source)),
        base,
        trailer,
        wheels,
        wheel_energy: file.wheel_energy.unwrap_or(WheelEnergy::Inertia),
        wall_press: file.wall_press.as_ref().map(|w| wall_press(source, w)).transpose()?,
        traction: file.traction.as_ref().map(|t| traction(source, t)).transpose()?,
    };
    Ok((vehicle, warnings))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ChainFile {
    #[allow(dead_code)] // checked by `parse` before this schema is used
    kind: String,
    name: Option<String>,
    #[allow(dead_code)] // free text for the reader of the file
    description: Option<String>,
    gravity_m_s2: Spanned<Vec<Spanned<f64>>>,
    modules: Option<Spanned<Vec<ChainModuleFile>>>,
    operating_point: Option<std::collections::BTreeMap<Spanned<String>, Spanned<f64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ChainModuleFile {
    name: Spanned<String>,
    kind: JointKind,
    axis: Spanned<Vec<Spanned<f64>>>,
    placement_m: Spanned<Vec<Spanned<f64>>>,
    placement_rpy_deg: Option<Spanned<Vec<Spanned<f64>>>>,
    mass_kg: Spanned<f64>,
    com_m: Spanned<Vec<Spanned<f64>>>,
    inertia_kg_m2: Spanned<Vec<Spanned<f64>>>,
    inertia_products_kg_m2: Option<Spanned<Vec<Spanned<f64>>>>,
    drive: Option<DriveFile>,
}

/// An axis shorter than this is refused (it has no direction to normalise).
const MIN_AXIS_NORM: f64 = 1e-12;

/// Checks a spanned array of three finite numbers; `what` names them in the message, e.g.
/// "coordinates [x, y, z] in metres".
fn vec3(
    source: &SourceFile,
    key: &str,
    what: &str,
    value: &Spanned<Vec<Spanned<f64>>>,
) -> Result<Vector3<f64>, InputError> {
    let items = value.get_ref();
    if items.len() != 3 {
        return Err(source.value_error(value.span(), key, format!("expected 3 numbers ({what}), got {}", items.len())));
    }
    let mut out = Vector3::zeros();
    for (i, item) in items.iter().enumerate() {
        if !item.get_ref().is_finite() {
            return Err(source.value_error(
                item.span(),
                &format!("{key}[{i}]"),
                format!("expected a finite number ({what})"),
            ));
        }
        out[i] = *item.get_ref();
    }
    Ok(out)
}

/// A valid coordinate name: `[A-Za-z_][A-Za-z0-9_]*`, not ending in a rate suffix.
fn name_problem(name: &str) -> Option<&'static str> {
    let mut chars = name.chars();
    let Some(first) = chars.next() else {
        return Some("expected a non-empty name");
    };
    if !(first.is_ascii_alphabetic() || first == '_') || !chars.all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Some(
            "expected an identifier (a letter or `_`, then letters, digits or `_`): it names the coordinate on the command line",
        );
    }
    if name.ends_with("_dot") || name.ends_with("_ddot") {
        return Some("a module name must not end in `_dot` or `_ddot`: those suffixes name its coordinate's rates");
    }
    None
}

fn chain(source: &SourceFile) -> Result<(Chain, Vec<Warning>), InputError> {
    let file: ChainFile = source.parse()?;
    let gravity_m_s2 = vec3(source, "gravity_m_s2", "[gx, gy, gz] in m/s² in the world frame", &file.gravity_m_s2)?;
    let Some(modules_file) = file.modules else {
        return Err(source.error_at(
            0,
            Some("modules"),
            "missing `[[modules]]`: expected at least one module (a table `[[modules]]` per module, base first)",
        ));
    };
    if modules_file.get_ref().is_empty() {
        return Err(source.value_error(
            modules_file.span(),
            "modules",
            "expected at least one module (a table `[[modules]]` per module, base first)",
        ));
    }
    let mut modules: Vec<ChainModule> = Vec::with_capacity(modules_file.get_ref().len());
    for (i, m) in modules_file.get_ref().iter().enumerate() {
        let key = |field: &str| format!("modules[{i}].{field}");
        let name = m.name.get_ref();
        if let Some(problem) = name_problem(name) {
            return Err(source.value_error(m.name.span(), &key("name"), problem));
        }
        if let Some(j) = modules.iter().position(|other| other.name == *name) {
            return Err(source.value_error(
                m.name.span(),
                &key("name"),
                format!("module names must be unique; `{name}` is already the name of modules[{j}]"),
            ));
        }
        let axis = vec3(source, &key("axis"), "a direction [x, y, z] in the joint frame", &m.axis)?;
        let norm = axis.norm();
        if norm < MIN_AXIS_NORM {
            return Err(source.value_error(
                m.axis.span(),
                &key("axis"),
                format!("expected a non-zero joint axis (its length is {norm:e})"),
            ));
        }
        let placement_m =
            vec3(source, &key("placement_m"), "[x, y, z] in metres in the previous module's frame", &m.placement_m)?;
        let placement_rotation = match &m.placement_rpy_deg {
            None => Rotation3::identity(),
            Some(rpy) => {
                let rpy =
                    vec3(source, &key("placement_rpy_deg"), "[roll, pitch, yaw] in degrees", rpy)?.map(f64::to_radians);
                // URDF: R = Rz(yaw) Ry(pitch) Rx(roll), which is nalgebra's roll-pitch-yaw
                Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2])
            }
        };
        let mass_kg = checked(source, &key("mass_kg"), "mass [kg]", &m.mass_kg, Expect::Positive)?;
        let com_m = vec3(source, &key("com_m"), "[x, y, z] in metres in the module frame", &m.com_m)?;
        let diagonal =
            vec3(source, &key("inertia_kg_m2"), "[Ixx, Iyy, Izz] in kg·m² about the centre of mass", &m.inertia_kg_m2)?;
        let mut inertia = Matrix3::from_diagonal(&diagonal);
        if let Some(problem) = inertia_problem(&inertia) {
            return Err(source.value_error(m.inertia_kg_m2.span(), &key("inertia_kg_m2"), problem));
        }
        if let Some(products) = &m.inertia_products_kg_m2 {
            let p = vec3(source, &key("inertia_products_kg_m2"), "[Ixy, Ixz, Iyz] in kg·m²", products)?;
            inertia[(0, 1)] = p[0];
            inertia[(1, 0)] = p[0];
            inertia[(0, 2)] = p[1];
            inertia[(2, 0)] = p[1];
            inertia[(1, 2)] = p[2];
            inertia[(2, 1)] = p[2];
            if let Some(problem) = inertia_problem(&inertia) {
                return Err(source.value_error(
                    products.span(),
                    &key("inertia_products_kg_m2"),
                    format!("with inertia_kg_m2 = {}, {problem}", source.text[m.inertia_kg_m2.span()].trim()),
                ));
            }
        }
        let drive = m.drive.as_ref().map(|d| drive(source, &format!("modules[{i}]"), m.kind, d)).transpose()?;
        modules.push(ChainModule {
            name: name.clone(),
            kind: m.kind,
            axis: axis / norm,
            placement_m,
            placement_rotation,
            body: Body { mass_kg, com_m, inertia_kg_m2: inertia },
            drive,
        });
    }
    let mut warnings = Vec::new();
    let g = gravity_m_s2.norm();
    if g != 0.0 && !(9.7..=9.9).contains(&g) {
        warnings.push(Warning(format!(
            "gravity_m_s2 has magnitude {g} m/s², not Earth's 9.81 (Earth's ranges over 9.78 .. 9.83); \
             intended, or a unit slip?"
        )));
    }
    let mut chain =
        Chain { name: file.name.unwrap_or_else(|| file_stem(source)), modules, gravity_m_s2, operating_point: None };
    if let Some(point) = &file.operating_point {
        let names = chain.state_names();
        let mut state = ChainState::zero(chain.dof());
        for (name, value) in point {
            let key = format!("operating_point.{}", name.get_ref());
            let Some(k) = names.iter().position(|n| n == name.get_ref()) else {
                return Err(source.value_error(
                    name.span(),
                    &key,
                    format!(
                        "`{}` is not a state variable of this chain; expected one of {}",
                        name.get_ref(),
                        names.join(", ")
                    ),
                ));
            };
            let v = *value.get_ref();
            if !v.is_finite() {
                return Err(source.value_error(
                    value.span(),
                    &key,
                    "expected a finite number (SI: m, rad, per s, per s²)",
                ));
            }
            Chain::assign(&mut state, k, v);
        }
        chain.operating_point = Some(state);
    }
    Ok((chain, warnings))
}

fn file_stem(source: &SourceFile) -> String {
    source.path.file_stem().map_or_else(|| "model".into(), |s| s.to_string_lossy().into_owned())
}

/// The models shipped in `models/`, built into the binary so `modyn report` needs no files.
pub mod builtin {
    use super::*;

    /// `models/articulated-inspection.toml`: seed 001's robot with the paper's parameters.
    pub const ARTICULATED_INSPECTION: &str = include_str!("../../../../models/articulated-inspection.toml");

    /// Seed 001's vehicle as shipped.
    pub fn articulated_inspection() -> Vehicle {
        let source = SourceFile::from_text("models/articulated-inspection.toml", ARTICULATED_INSPECTION);
        match parse(&source) {
            Ok((Model::Vehicle(v), _)) => v,
            Ok((Model::Chain(_), _)) => panic!("the built-in model is not a vehicle"),
            Err(e) => panic!("the built-in model is invalid: {e}"),
        }
    }

    /// The chain models shipped in `models/`: (file name, text).
    pub const CHAINS: [(&str, &str); 8] = [
        ("trttr-demining.toml", include_str!("../../../../models/trttr-demining.toml")),
        ("trttr.toml", include_str!("../../../../models/trttr.toml")),
        ("trttrr.toml", include_str!("../../../../models/trttrr.toml")),
        ("r6.toml", include_str!("../../../../models/r6.toml")),
        ("planar-2link.toml", include_str!("../../../../models/planar-2link.toml")),
        ("pendulum.toml", include_str!("../../../../models/pendulum.toml")),
        ("six-module.toml", include_str!("../../../../models/six-module.toml")),
        ("lift.toml", include_str!("../../../../models/lift.toml")),
    ];

    /// A shipped chain model by file name (`"trttr-demining.toml"`), if there is one.
    pub fn chain(file_name: &str) -> Option<Chain> {
        let (name, text) = CHAINS.iter().find(|(name, _)| *name == file_name)?;
        let source = SourceFile::from_text(format!("models/{name}"), *text);
        match parse(&source) {
            Ok((Model::Chain(c), _)) => Some(c),
            Ok((Model::Vehicle(_), _)) => panic!("the built-in model {name} is not a chain"),
            Err(e) => panic!("the built-in model is invalid: {e}"),
        }
    }

    /// Seed 000's TRTTR demining robot as shipped (`models/trttr-demining.toml`).
    pub fn trttr_demining() -> Chain {
        chain("trttr-demining.toml").expect("shipped")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_text(text: &str) -> Result<(Model, Vec<Warning>), InputError> {
        parse(&SourceFile::from_text("m.toml", text))
    }

    #[test]
    fn builtin_model_has_the_papers_parameters() {
        let v = builtin::articulated_inspection();
        assert_eq!((v.l1(), v.l2(), v.wheels.radius_m), (0.28, 0.28, 0.05));
        assert_eq!((v.base.mass_kg, v.trailer.mass_kg, v.wheels.mass_kg), (4.5, 4.5, 0.12));
        assert_eq!(v.wheel_energy, WheelEnergy::Inertia);
    }

    #[test]
    fn negative_mass_names_line_key_and_value() {
        let text = builtin::ARTICULATED_INSPECTION.replacen("mass_kg = 4.5", "mass_kg = -4.5", 1);
        let err = parse_text(&text).unwrap_err();
        assert_eq!(err.key.as_deref(), Some("base.mass_kg"));
        assert_eq!(err.value.as_deref(), Some("-4.5"));
        assert!(err.message.contains("positive mass"), "{err}");
        let line = text.lines().position(|l| l.contains("-4.5")).unwrap() + 1;
        assert_eq!(err.location.line, line);
    }

    const PENDULUM: &str = include_str!("../../../../models/pendulum.toml");

    #[test]
    fn chain_name_defaults_to_the_file_stem_and_rpy_to_identity() {
        let text = PENDULUM.replacen("name = \"pendulum\"", "", 1);
        let Ok((Model::Chain(c), warnings)) = parse(&SourceFile::from_text("dir/swing.toml", text)) else {
            panic!("the pendulum is a chain")
        };
        assert_eq!(c.name, "swing");
        assert!(warnings.is_empty());
        assert_eq!(c.modules[0].placement_rotation, Rotation3::identity());
        assert_eq!(c.modules[0].body.com_m, Vector3::new(0.0, -0.5, 0.0));
    }

    #[test]
    fn chain_with_odd_gravity_warns() {
        let text = PENDULUM.replacen("-9.81", "-98.1", 1);
        let (_, warnings) = parse_text(&text).unwrap();
        assert!(warnings.iter().any(|w| w.0.contains("gravity_m_s2")), "{warnings:?}");
    }

    #[test]
    fn chain_errors_name_the_module_by_index() {
        let text = PENDULUM.replacen("mass_kg = 1.0", "mass_kg = -1.0", 1);
        let err = parse_text(&text).unwrap_err();
        assert_eq!((err.key.as_deref(), err.value.as_deref()), (Some("modules[0].mass_kg"), Some("-1.0")));
    }

    #[test]
    fn unknown_key_is_named() {
        let text = builtin::ARTICULATED_INSPECTION.replacen("[base]", "[base]\nmas_kg = 1.0", 1);
        let err = parse_text(&text).unwrap_err();
        assert!(err.message.contains("mas_kg"), "{err}");
        assert_eq!(err.key.as_deref(), Some("base.mas_kg"));
    }
}
