//! The files shipped in `models/`, `scenarios/`, `tasks/` and `catalogues/`, built into the
//! library so that `modyn report`, the examples and the tests need no files on disk. Each is
//! read by the same loader as a file the user gives; a shipped file that does not load is a bug,
//! so these functions panic on one.

use super::source::SourceFile;
use crate::model::{Chain, Model, Vehicle};
use crate::motion::laws::Task;
use crate::sim::scenario::Scenario;
use crate::sizing::catalogue::Catalogue;

/// `models/articulated-inspection.toml`: seed 001's robot with the paper's parameters.
pub const ARTICULATED_INSPECTION: &str = include_str!("../../../../models/articulated-inspection.toml");

/// The chain models shipped in `models/`: (file name, text).
pub const CHAINS: [(&str, &str); 9] = [
    ("trttr-demining.toml", include_str!("../../../../models/trttr-demining.toml")),
    ("trttr.toml", include_str!("../../../../models/trttr.toml")),
    ("trttrr.toml", include_str!("../../../../models/trttrr.toml")),
    ("r6.toml", include_str!("../../../../models/r6.toml")),
    ("planar-2link.toml", include_str!("../../../../models/planar-2link.toml")),
    ("pendulum.toml", include_str!("../../../../models/pendulum.toml")),
    ("six-module.toml", include_str!("../../../../models/six-module.toml")),
    ("lift.toml", include_str!("../../../../models/lift.toml")),
    ("modular-kit.toml", include_str!("../../../../models/modular-kit.toml")),
];

/// Seed 001's four simulation cases (section 4), as (file name, text).
pub const CASES: [(&str, &str); 4] = [
    ("scenarios/case1.toml", include_str!("../../../../scenarios/case1.toml")),
    ("scenarios/case2.toml", include_str!("../../../../scenarios/case2.toml")),
    ("scenarios/case3.toml", include_str!("../../../../scenarios/case3.toml")),
    ("scenarios/case4.toml", include_str!("../../../../scenarios/case4.toml")),
];

/// The shipped tasks and the model file each is for: (task file, model file, text).
pub const TASKS: [(&str, &str, &str); 4] = [
    ("tasks/trttr-demining.toml", "trttr-demining.toml", include_str!("../../../../tasks/trttr-demining.toml")),
    (
        "tasks/trttr-demining-sequential.toml",
        "trttr-demining.toml",
        include_str!("../../../../tasks/trttr-demining-sequential.toml"),
    ),
    ("tasks/lift.toml", "lift.toml", include_str!("../../../../tasks/lift.toml")),
    ("tasks/modular-kit-reach.toml", "modular-kit.toml", include_str!("../../../../tasks/modular-kit-reach.toml")),
];

/// The climb scenarios (`sim::climb`), as (file name, text).
pub const CLIMBS: [(&str, &str); 4] = [
    ("scenarios/climb-vertical-fixed.toml", include_str!("../../../../scenarios/climb-vertical-fixed.toml")),
    ("scenarios/climb-vertical-feedback.toml", include_str!("../../../../scenarios/climb-vertical-feedback.toml")),
    ("scenarios/climb-wet-fixed.toml", include_str!("../../../../scenarios/climb-wet-fixed.toml")),
    ("scenarios/climb-wet-feedback.toml", include_str!("../../../../scenarios/climb-wet-feedback.toml")),
];

/// A shipped climb scenario by file name (`"scenarios/climb-wet-fixed.toml"`), as a source to
/// parse with `input::climb_scenario::parse` (panics on a name not shipped: a programmer error).
pub fn climb(path: &str) -> SourceFile {
    let (file, text) =
        CLIMBS.iter().find(|(file, _)| *file == path).unwrap_or_else(|| panic!("no shipped climb {path}"));
    SourceFile::from_text(*file, *text)
}

/// `catalogues/motors.toml`, as text.
pub const CATALOGUE: &str = include_str!("../../../../catalogues/motors.toml");

/// Seed 001's vehicle as shipped.
pub fn articulated_inspection() -> Vehicle {
    let source = SourceFile::from_text("models/articulated-inspection.toml", ARTICULATED_INSPECTION);
    match super::model::parse(&source) {
        Ok((Model::Vehicle(v), _)) => v,
        Ok((Model::Chain(_), _)) => panic!("the built-in model is not a vehicle"),
        Err(e) => panic!("the built-in model is invalid: {e}"),
    }
}

/// A shipped chain model by file name (`"trttr-demining.toml"`), if there is one.
pub fn chain(file_name: &str) -> Option<Chain> {
    let (name, text) = CHAINS.iter().find(|(name, _)| *name == file_name)?;
    let source = SourceFile::from_text(format!("models/{name}"), *text);
    match super::model::parse(&source) {
        Ok((Model::Chain(c), _)) => Some(c),
        Ok((Model::Vehicle(_), _)) => panic!("the built-in model {name} is not a chain"),
        Err(e) => panic!("the built-in model is invalid: {e}"),
    }
}

/// Seed 000's TRTTR demining robot as shipped (`models/trttr-demining.toml`).
pub fn trttr_demining() -> Chain {
    chain("trttr-demining.toml").expect("shipped")
}

/// Seed 001's case `n` (1-4) for `vehicle`.
pub fn case(n: usize, vehicle: &Vehicle) -> Scenario {
    let (path, text) = CASES[n - 1];
    super::scenario::parse(&SourceFile::from_text(path, text), vehicle)
        .unwrap_or_else(|e| panic!("the built-in scenario is invalid for `{}`: {e}", vehicle.name))
}

/// A shipped task by file name (`"tasks/lift.toml"`) for `chain`, if there is one.
pub fn task(path: &str, chain: &Chain) -> Option<Task> {
    let (file, _, text) = TASKS.iter().find(|(file, _, _)| *file == path)?;
    Some(
        super::task::parse(&SourceFile::from_text(*file, *text), chain)
            .unwrap_or_else(|e| panic!("the built-in task is invalid for `{}`: {e}", chain.name)),
    )
}

/// The shipped motor catalogue.
pub fn catalogue() -> Catalogue {
    super::catalogue::parse(&SourceFile::from_text("catalogues/motors.toml", CATALOGUE))
        .unwrap_or_else(|e| panic!("the built-in catalogue is invalid: {e}"))
}
