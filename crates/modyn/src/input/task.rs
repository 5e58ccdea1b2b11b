//! Task files: one motion law per module of a serial chain (docs/model-format.md, "Task
//! files"); the laws themselves are `sim::task`'s.
//!
//! ```toml
//! name = "pick"                 # optional; default: the file name
//! description = "..."           # optional
//! duration_s = 4.0              # > 0: the task spans 0 .. duration_s; every move ends by then
//! [initial]                     # optional: positions of modules without a motion (default 0)
//! v3 = 0.1                      # [m or rad, the module's unit]
//! [[motions]]                   # one table per moving module (at most one per module)
//! module = "v1"                 # a module of the model
//! law = "trapezoid"             # "trapezoid" | "s-curve" | "quintic"
//! from = 0.0                    # start position [m or rad]
//! to = 0.5                      # end position [m or rad]
//! start_s = 0.0                 # >= 0: when this module starts moving
//! move_s = 2.0                  # > 0: how long the move takes
//! accel_fraction = 0.25         # trapezoid, s-curve: 0 < f <= 0.5
//! jerk_fraction = 0.5           # s-curve only: 0 < j <= 1
//! [tool]                        # optional: a point-to-point task for the tool (modyn arrange)
//! start_position_m = [0.0, 0.4, 0.3]   # the last module's frame origin at the start, world [m]
//! goal_position_m = [0.5, 0.2, 0.1]    # ... and at the goal
//! start_direction = [0.0, 0.0, -1.0]   # optional: world direction of the last joint's axis
//! goal_direction = [0.0, 0.0, -1.0]    # optional, each on its own
//! ```
//!

use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::source::{InputError, LoadError, SourceFile};
use super::values::{Expect, checked, number};
use crate::dynamics::chain::{ToolDirection, ToolTarget};
use crate::model::Chain;
use crate::motion::laws::{Law, Motion, Task, ToolMove};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TaskFile {
    name: Option<Spanned<String>>,
    description: Option<String>,
    duration_s: Spanned<f64>,
    initial: Option<BTreeMap<String, Spanned<f64>>>,
    motions: Option<Vec<MotionFile>>,
    tool: Option<ToolFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ToolFile {
    start_position_m: Spanned<Vec<f64>>,
    goal_position_m: Spanned<Vec<f64>>,
    start_direction: Option<Spanned<Vec<f64>>>,
    goal_direction: Option<Spanned<Vec<f64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MotionFile {
    module: Spanned<String>,
    law: Spanned<String>,
    from: Spanned<f64>,
    to: Spanned<f64>,
    start_s: Spanned<f64>,
    move_s: Spanned<f64>,
    accel_fraction: Option<Spanned<f64>>,
    jerk_fraction: Option<Spanned<f64>>,
}

/// Reads a task for `chain`.
///
/// ```
/// let arm = modyn::input::builtin::trttr_demining();
/// let task = modyn::input::task::load("../../tasks/trttr-demining.toml".as_ref(), &arm).unwrap();
/// assert_eq!(task.motions.len(), 5);
/// ```
pub fn load(path: &Path, chain: &Chain) -> Result<Task, LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse(&source, chain)?)
}

const LAWS: &str = "\"trapezoid\", \"s-curve\", \"quintic\"";

/// A move may end this much (relative to the duration) after `duration_s` and still count as
/// ending at it, so that sums like 0.1 + 0.2 against 0.3 are not refused for their rounding.
const END_SLACK: f64 = 1e-12;

/// Validates a task for `chain` from its text.
///
/// ```
/// use modyn::input::SourceFile;
/// let lift = modyn::input::builtin::chain("lift.toml").unwrap();
/// let text = "duration_s = 2.0\n[[motions]]\nmodule = \"z\"\nlaw = \"quintic\"\nfrom = 0.0\nto = 0.3\nstart_s = 0.0\nmove_s = 2.0\n";
/// let task = modyn::input::task::parse(&SourceFile::from_text("up.toml", text), &lift).unwrap();
/// assert_eq!(task.duration_s, 2.0);
/// ```
pub fn parse(source: &SourceFile, chain: &Chain) -> Result<Task, InputError> {
    let file: TaskFile = source.parse()?;
    let names = chain.coordinate_names();
    let module_list = || format!("model `{}` has {}", chain.name, names.join(", "));
    let duration_s = checked(source, "duration_s", "duration [s]", &file.duration_s, Expect::Positive)?;
    let finite = |key: &str, what: &str, v: &Spanned<f64>| number(source, key, what, v);
    let n = chain.dof();
    let mut motions: Vec<Motion> = Vec::new();
    let mut motion_of: Vec<Option<usize>> = vec![None; n];
    for (k, m) in file.motions.iter().flatten().enumerate() {
        let key = |field: &str| format!("motions[{k}].{field}");
        let name = m.module.get_ref();
        let Some(index) = names.iter().position(|n| n == name) else {
            return Err(source.value_error(
                m.module.span(),
                &key("module"),
                format!("expected the name of a module; {}", module_list()),
            ));
        };
        if let Some(j) = motion_of[index] {
            return Err(source.value_error(
                m.module.span(),
                &key("module"),
                format!("module `{name}` already moves in motions[{j}]; a task has at most one motion per module"),
            ));
        }
        let unit = chain.modules[index].kind.unit();
        let fraction = |field: &str, v: &Option<Spanned<f64>>, max: f64, meaning: &str| -> Result<f64, InputError> {
            let Some(v) = v else {
                return Err(source.error_at(
                    m.law.span().start,
                    Some(&key(field)),
                    format!("law {} needs `{field}` ({meaning}, 0 < {field} <= {max})", m.law.get_ref()),
                ));
            };
            let x = finite(&key(field), "number", v)?;
            if !(x > 0.0 && x <= max) {
                return Err(source.value_error(
                    v.span(),
                    &key(field),
                    format!("expected {meaning}, 0 < {field} <= {max}"),
                ));
            }
            Ok(x)
        };
        let refuse = |field: &str, v: &Option<Spanned<f64>>, laws: &str| -> Result<(), InputError> {
            match v {
                Some(v) => Err(source.value_error(
                    v.span(),
                    &key(field),
                    format!("`{field}` applies only to {laws}, not to law {}", m.law.get_ref()),
                )),
                None => Ok(()),
            }
        };
        const ACCEL: &str = "the fraction of move_s spent accelerating, and as much decelerating";
        const JERK: &str = "the fraction of the acceleration phase spent ramping the acceleration up and down";
        let law = match m.law.get_ref().as_str() {
            "trapezoid" => {
                refuse("jerk_fraction", &m.jerk_fraction, "law \"s-curve\"")?;
                Law::Trapezoid { accel_fraction: fraction("accel_fraction", &m.accel_fraction, 0.5, ACCEL)? }
            }
            "s-curve" => Law::SCurve {
                accel_fraction: fraction("accel_fraction", &m.accel_fraction, 0.5, ACCEL)?,
                jerk_fraction: fraction("jerk_fraction", &m.jerk_fraction, 1.0, JERK)?,
            },
            "quintic" => {
                refuse("accel_fraction", &m.accel_fraction, "laws \"trapezoid\" and \"s-curve\"")?;
                refuse("jerk_fraction", &m.jerk_fraction, "law \"s-curve\"")?;
                Law::Quintic
            }
            _ => {
                return Err(source.value_error(
                    m.law.span(),
                    &key("law"),
                    format!("unknown motion law; expected one of {LAWS}"),
                ));
            }
        };
        let from = finite(&key("from"), &format!("start position [{unit}]"), &m.from)?;
        let to = finite(&key("to"), &format!("end position [{unit}]"), &m.to)?;
        let start_s = checked(source, &key("start_s"), "start time [s]", &m.start_s, Expect::NonNegative)?;
        let move_s = checked(source, &key("move_s"), "move duration [s]", &m.move_s, Expect::Positive)?;
        let end = start_s + move_s;
        if end > duration_s * (1.0 + END_SLACK) {
            return Err(source.value_error(
                m.move_s.span(),
                &key("move_s"),
                format!(
                    "the move ends at start_s + move_s = {end} s, after the task's duration_s = {duration_s} s; \
                     expected start_s + move_s <= duration_s"
                ),
            ));
        }
        motion_of[index] = Some(motions.len());
        motions.push(Motion { module: name.clone(), index, law, from, to, start_s, move_s });
    }
    // a module rests at its motion's `from` before it moves, else at its `[initial]` value or 0
    let mut initial = vec![0.0; n];
    for m in &motions {
        initial[m.index] = m.from;
    }
    for (name, value) in file.initial.iter().flatten() {
        let key = format!("initial.{name}");
        let Some(index) = names.iter().position(|n| n == name) else {
            return Err(source.value_error(value.span(), &key, format!("unknown module `{name}`; {}", module_list())));
        };
        let unit = chain.modules[index].kind.unit();
        let x = finite(&key, &format!("position [{unit}]"), value)?;
        if let Some(j) = motion_of[index] {
            return Err(source.value_error(
                value.span(),
                &key,
                format!(
                    "module `{name}` moves in motions[{j}], which starts at its `from`; give its start position there"
                ),
            ));
        }
        initial[index] = x;
    }
    for (index, module) in chain.modules.iter().enumerate() {
        let (lowest, highest, span, key) = match motion_of[index] {
            Some(k) => {
                let (m, f) = (&motions[k], file.motions.as_ref().map(|ms| &ms[k]));
                (m.from.min(m.to), m.from.max(m.to), f.map(|f| f.to.span()), format!("motions[{k}].to"))
            }
            None => {
                let given = file.initial.as_ref().and_then(|i| i.get(&module.name));
                (initial[index], initial[index], given.map(|v| v.span()), format!("initial.{}", module.name))
            }
        };
        if let Some(problem) = module.travel_problem(lowest, highest) {
            let message = format!("{problem}; keep the task inside the module's travel (or change the model's)");
            return Err(match span {
                Some(span) => source.value_error(span, &key, message),
                None => source.error_at(0, None, message),
            });
        }
    }
    let tool = file.tool.as_ref().map(|t| tool_move(source, chain, t)).transpose()?;
    Ok(Task {
        name: source.output_name(file.name, "task")?,
        description: file.description.unwrap_or_default(),
        duration_s,
        modules: names.iter().map(|s| s.to_string()).collect(),
        initial,
        motions,
        motion_of,
        tool,
    })
}

/// The `[tool]` table: two positions, each with an optional direction for the last module's
/// joint axis (its tool-frame axis is that of the chain's last module as written; an order
/// with another module last points that one's axis).
fn tool_move(source: &SourceFile, chain: &Chain, t: &ToolFile) -> Result<ToolMove, InputError> {
    let vector = |key: &str, v: &Spanned<Vec<f64>>, nonzero: bool| -> Result<nalgebra::Vector3<f64>, InputError> {
        let x = v.get_ref();
        if x.len() != 3 || x.iter().any(|c| !c.is_finite()) {
            return Err(source.value_error(
                v.span(),
                &format!("tool.{key}"),
                "expected [x, y, z]: three finite numbers",
            ));
        }
        let x = nalgebra::Vector3::new(x[0], x[1], x[2]);
        if nonzero && x.norm() == 0.0 {
            return Err(source.value_error(v.span(), &format!("tool.{key}"), "expected a non-zero direction"));
        }
        Ok(x)
    };
    let axis = chain.modules.last().expect("a chain has modules").axis;
    let target = |position: (&str, &Spanned<Vec<f64>>), direction: (&str, &Option<Spanned<Vec<f64>>>)| {
        Ok::<_, InputError>(ToolTarget {
            position_m: vector(position.0, position.1, false)?,
            direction: match direction.1 {
                Some(d) => Some(ToolDirection { tool_axis: axis, world: vector(direction.0, d, true)? }),
                None => None,
            },
        })
    };
    Ok(ToolMove {
        start: target(("start_position_m", &t.start_position_m), ("start_direction", &t.start_direction))?,
        goal: target(("goal_position_m", &t.goal_position_m), ("goal_direction", &t.goal_direction))?,
    })
}
