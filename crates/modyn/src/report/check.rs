//! `modyn check`'s report: what a valid model, scenario or catalogue holds, in one line or two.

use std::path::Path;

use crate::math::units::shortest;
use crate::model::Model;
use crate::sim::integrator::Tolerances;
use crate::sizing::catalogue::Catalogue;

/// A loaded scenario, for its one-line summary.
#[derive(Debug, Clone, Copy)]
pub struct ScenarioSummary<'a> {
    /// The file.
    pub path: &'a Path,
    /// `scenario` (the vehicle's) or `chain scenario`.
    pub kind: &'static str,
    /// Its name.
    pub name: &'a str,
    /// Its span [s].
    pub t_end_s: f64,
    /// Its tolerances.
    pub tolerances: Tolerances,
}

/// `PATH: ok — …` for a model (and its scenario, if one was checked).
pub fn model_text(path: &Path, model: &Model, scenario: Option<ScenarioSummary>) -> String {
    let mut report = match model {
        Model::Chain(c) => {
            let mut t = format!(
                "{}: ok — serial chain `{}`: {} module{} {} ({}), total mass {} kg, gravity {:?} m/s²\n",
                path.display(),
                c.name,
                c.dof(),
                if c.dof() == 1 { "" } else { "s" },
                c.kinds(),
                c.coordinate_names().join(", "),
                shortest(c.total_mass_kg()),
                c.gravity_m_s2.as_slice(),
            );
            let drives: Vec<String> =
                c.modules.iter().filter_map(|m| m.drive.map(|d| format!("{} ({})", m.name, d.name()))).collect();
            if !drives.is_empty() || c.operating_point.is_some() {
                t += &format!(
                    "  for sizing: drives {}; operating point {}\n",
                    if drives.is_empty() { "none".to_string() } else { drives.join(", ") },
                    if c.operating_point.is_some() { "given" } else { "none" }
                );
            }
            t
        }
        Model::Vehicle(v) => {
            let mut t = format!(
                "{}: ok — center-articulated vehicle `{}`: L1 = {} m, L2 = {} m, r = {} m, {} wheels per module, \
                 wheel energy \"{}\"{}\n",
                path.display(),
                v.name,
                shortest(v.l1()),
                shortest(v.l2()),
                shortest(v.wheels.radius_m),
                v.wheels.count_per_module,
                v.wheel_energy.key(),
                match v.constraint_rate {
                    crate::model::ConstraintRate::Exact => "",
                    crate::model::ConstraintRate::Appendix => ", constraint rate \"appendix\" (J̇ as printed)",
                },
            );
            if v.wall_press.is_some() || v.traction.is_some() {
                let given = |b: bool| if b { "given" } else { "none" };
                t += &format!(
                    "  for traction and sizing: [wall_press] {}, [traction] {}\n",
                    given(v.wall_press.is_some()),
                    given(v.traction.is_some())
                );
            }
            t
        }
    };
    if let Some(s) = scenario {
        report += &format!(
            "{}: ok — {} `{}`, {} s, rtol {:e}, atol {:e}\n",
            s.path.display(),
            s.kind,
            s.name,
            shortest(s.t_end_s),
            s.tolerances.rtol,
            s.tolerances.atol
        );
    }
    report
}

/// `PATH: ok — N motors …` for a catalogue, with how many have figures that disagree.
pub fn catalogue_text(path: &Path, catalogue: &Catalogue) -> String {
    let doubts = catalogue.consistency_warnings();
    let mut motors: Vec<&str> = doubts.iter().map(|d| d.motor.as_str()).collect();
    motors.dedup();
    format!(
        "{}: ok — motor catalogue, {} motors; {} with figures that disagree{}\n",
        path.display(),
        catalogue.motors.len(),
        motors.len(),
        if motors.is_empty() { String::new() } else { format!(" ({})", motors.join(", ")) }
    )
}
