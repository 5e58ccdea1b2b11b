//! The writers of a climb ([`ClimbRun`], `sim::climb`): CSV with the columns of
//! [`COLUMNS`](crate::sim::climb::COLUMNS), JSON with the summary's keys at the top level
//! (`climbed_m`, `slip_distance_m`, `energy_per_metre_j_m`, `peak_normal_force_n`,
//! `peak_wheel_torque_nm`, `energy_audit`) beside the scenario and the series, and a one-line
//! summary for standard error.

use serde_json::{Map, Value, json};

use super::table::csv;
use crate::model::Vehicle;
use crate::sim::climb::{COLUMNS, ClimbRun, ClimbScenario};

/// The run as CSV, numbers in shortest round-trip form.
pub fn climb_csv(run: &ClimbRun) -> String {
    csv(&COLUMNS, run.rows.iter().map(|r| r.map(Some)))
}

/// The run as JSON: the summary's keys, `model`, `scenario`, `series` (each column as an
/// array) and `stats`. An energy per metre of a robot that did not climb is `null`.
pub fn climb_json(vehicle: &Vehicle, scenario: &ClimbScenario, run: &ClimbRun) -> Value {
    let mut doc = match json!(run.summary) {
        Value::Object(m) => m,
        _ => Map::new(),
    };
    doc.insert("model".into(), json!(vehicle.name));
    doc.insert("scenario".into(), json!(scenario));
    let series: Map<String, Value> = COLUMNS
        .iter()
        .enumerate()
        .map(|(c, name)| (name.to_string(), run.rows.iter().map(|r| r[c]).collect()))
        .collect();
    doc.insert("series".into(), Value::Object(series));
    doc.insert(
        "stats".into(),
        json!({
            "rhs_evaluations": run.stats.rhs_evaluations,
            "accepted_steps": run.stats.accepted_steps,
            "rejected_steps": run.stats.rejected_steps,
            "jacobian_evaluations": run.jacobian_evaluations,
            "wall_time_s": run.wall_time_s,
        }),
    );
    Value::Object(doc)
}

/// One line: what the climb came to and how well its energy balance closed.
pub fn climb_summary(scenario: &ClimbScenario, run: &ClimbRun) -> String {
    let s = &run.summary;
    format!(
        "{}: {} controller, {} s: climbed {:.4} m, slip distance {:.4} m, {:.2} J/m, peak press {:.2} N per leg, \
         peak torque {:.4} N·m per wheel; {} steps ({} rejected), {:.3} ms; energy audit residual {:.3e} J ({:.2e} \
         of the largest term)",
        scenario.name,
        scenario.controller.kind.name(),
        scenario.t_end_s,
        s.climbed_m,
        s.slip_distance_m,
        s.energy_per_metre_j_m,
        s.peak_normal_force_n,
        s.peak_wheel_torque_nm,
        run.stats.accepted_steps,
        run.stats.rejected_steps,
        run.wall_time_s * 1e3,
        s.energy_audit.max_abs_residual_j,
        s.energy_audit.max_relative_residual
    )
}
