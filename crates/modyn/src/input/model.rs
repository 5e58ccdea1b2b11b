//! Model files: a file's top-level `kind` says which robot it describes (docs/model-format.md);
//! [`load`] reads one and hands it to the format of that kind.

use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::source::{InputError, LoadError, SourceFile, Warning};
use crate::model::Model;

/// Reads and validates a model file.
///
/// ```
/// use modyn::model::Model;
/// let (model, warnings) = modyn::input::model::load("../../models/trttr-demining.toml".as_ref()).unwrap();
/// assert!(warnings.is_empty() && matches!(model, Model::Chain(c) if c.dof() == 5));
/// let err = modyn::input::model::load("no-such-file.toml".as_ref()).unwrap_err();
/// assert!(err.to_string().contains("no-such-file.toml"));
/// ```
pub fn load(path: &Path) -> Result<(Model, Vec<Warning>), LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse(&source)?)
}

/// Validates a model from its text.
///
/// ```
/// use modyn::input::SourceFile;
/// let text = modyn::input::builtin::ARTICULATED_INSPECTION.replace("mass_kg = 4.5 ", "mass_kg = -4.5 ");
/// let err = modyn::input::model::parse(&SourceFile::from_text("robot.toml", text)).unwrap_err();
/// assert_eq!(err.key.as_deref(), Some("base.mass_kg")); // with the line, column and value
/// ```
pub fn parse(source: &SourceFile) -> Result<(Model, Vec<Warning>), InputError> {
    #[derive(Deserialize)]
    struct Kind {
        kind: Option<Spanned<String>>,
        // what other files have, to say what this one is when it is not a model
        solver: Option<toml::Value>,
        motions: Option<toml::Value>,
        motor: Option<toml::Value>,
    }
    // Peek at `kind` only (other keys ignored); the full schema of that kind is checked next.
    let kind: Kind = source.parse()?;
    let Some(kind) = kind.kind else {
        let looks_like = match (&kind.solver, &kind.motions, &kind.motor) {
            (Some(_), _, _) => " (this looks like a scenario: give it with --scenario)",
            (_, Some(_), _) => " (this looks like a task: give it with --task)",
            (_, _, Some(_)) => " (this looks like a motor catalogue: give it with --catalogue)",
            _ => "",
        };
        return Err(source.error_at(
            0,
            Some("kind"),
            format!("missing key `kind`; expected one of {KINDS}{looks_like}"),
        ));
    };
    match kind.get_ref().as_str() {
        "center-articulated" => super::vehicle::parse(source).map(|(v, w)| (Model::Vehicle(v), w)),
        "chain" => super::chain::parse(source).map(|(c, w)| (Model::Chain(c), w)),
        _ => Err(source.value_error(kind.span(), "kind", format!("unknown model kind; expected one of {KINDS}"))),
    }
}

const KINDS: &str = "\"center-articulated\", \"chain\"";

#[cfg(test)]
mod tests {
    use nalgebra::{Rotation3, Vector3};

    use super::*;
    use crate::input::builtin;
    use crate::model::WheelEnergy;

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

    /// An axis whose length would overflow f64 (found by tests/fuzz_loaders.rs, where it once
    /// normalised to zero) is refused with its component's key; a large one still normalises.
    #[test]
    fn a_huge_axis_is_refused_and_a_large_one_normalised() {
        let text = PENDULUM.replacen("axis = [0.0, 0.0, 1.0]", "axis = [-1e308, 0.0, 0.0]", 1);
        let err = parse_text(&text).unwrap_err();
        assert_eq!((err.key.as_deref(), err.value.as_deref()), (Some("modules[0].axis[0]"), Some("-1e308")));
        let text = PENDULUM.replacen("axis = [0.0, 0.0, 1.0]", "axis = [0.0, 1.2e99, 1.6e99]", 1);
        let Ok((Model::Chain(c), _)) = parse_text(&text) else { panic!("a large axis loads") };
        assert!((c.modules[0].axis - Vector3::new(0.0, 0.6, 0.8)).norm() < 1e-15, "{}", c.modules[0].axis);
    }

    #[test]
    fn unknown_key_is_named() {
        let text = builtin::ARTICULATED_INSPECTION.replacen("[base]", "[base]\nmas_kg = 1.0", 1);
        let err = parse_text(&text).unwrap_err();
        assert!(err.message.contains("mas_kg"), "{err}");
        assert_eq!(err.key.as_deref(), Some("base.mas_kg"));
    }
}
