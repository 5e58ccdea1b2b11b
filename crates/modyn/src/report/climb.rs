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

/// The shipped climbs the report compares, fixed preload beside force feedback in each pipe.
pub const COMPARED: [&str; 4] =
    ["climb-vertical-fixed", "climb-vertical-feedback", "climb-wet-fixed", "climb-wet-feedback"];

/// The comparison as a Markdown table, one row per named climb (docs/climbing.md quotes it).
pub fn comparison_table(names: &[&str], summaries: &[crate::sim::climb::ClimbSummary]) -> String {
    let mut out = String::from(
        "| scenario | climbed [m] | slip distance [m] | energy per metre [J/m] | peak press per leg [N] | peak torque per wheel [N·m] |\n\
         |---|---|---|---|---|---|\n",
    );
    for (n, s) in names.iter().zip(summaries) {
        out += &format!(
            "| {n} | {:.3} | {:.4} | {:.1} | {:.1} | {:.3} |\n",
            s.climbed_m, s.slip_distance_m, s.energy_per_metre_j_m, s.peak_normal_force_n, s.peak_wheel_torque_nm
        );
    }
    out
}

/// The report's climbing comparison: the four shipped climbs, the table, and per pipe a figure
/// of distance climbed, press per leg, slip velocity and electrical energy against time, fixed beside feedback
/// (`climb-vertical.svg`, `climb-wet.svg`).
pub fn section(dir: &std::path::Path, vehicle: &Vehicle) -> Result<String, super::vehicle::ReportError> {
    use super::plot::{Figure, Panel, Series, write_svg_and_png};
    use super::vehicle::ReportError;
    let mut runs = Vec::with_capacity(COMPARED.len());
    for name in COMPARED {
        let source = crate::input::builtin::climb(&format!("scenarios/{name}.toml"));
        let scenario = crate::input::climb_scenario::parse(&source, vehicle)?;
        let run = crate::sim::climb::simulate(vehicle, &scenario, None)
            .map_err(|e| ReportError::Task(format!("{name}: {e}")))?;
        runs.push(run);
    }
    let summaries: Vec<_> = runs.iter().map(|r| r.summary).collect();
    let mut md = format!(
        "### Climbing with slip: fixed preload against force feedback (section 7)\n\n\
         The longitudinal climb of `sim::climb` (docs/climbing.md: regularised friction, the press's lead screw, \
         the motors' torque-speed line, a Rosenbrock integrator) on the shipped scenarios `scenarios/climb-*.toml`: \
         a dry vertical pipe, and one whose friction drops from 1 m on (a wet patch).\n\n{}\n\
         ![climb-vertical.svg](climb-vertical.svg)\n\n![climb-wet.svg](climb-wet.svg)\n\n",
        comparison_table(&COMPARED, &summaries)
    );
    for (pipe, pair) in [("vertical", [0, 1]), ("wet", [2, 3])] {
        let cols = |k: usize, name: &str| (runs[k].column("t_s"), runs[k].column(name));
        let (fixed, feedback) = (pair[0], pair[1]);
        let panels_of = [
            ("distance climbed", "position_m", "position along the pipe [m]"),
            ("press per leg", "normal_force_n", "force per leg [N]"),
            ("slip velocity ω r − v of the wheels", "slip_velocity_m_s", "slip velocity [m/s]"),
            ("electrical energy drawn", "energy_j", "energy [J]"),
        ];
        let data: Vec<[(Vec<f64>, Vec<f64>); 2]> =
            panels_of.iter().map(|(_, c, _)| [cols(fixed, c), cols(feedback, c)]).collect();
        let panels = panels_of
            .iter()
            .zip(&data)
            .map(|((title, _, y_label), [f, b])| Panel {
                title,
                x_label: "time [s]",
                y_label,
                series: vec![
                    Series { label: "fixed preload", x: &f.0, y: &f.1 },
                    Series { label: "force feedback", x: &b.0, y: &b.1 },
                ],
                equal_axes: false,
            })
            .collect();
        let figure = Figure { panels, width_px: 900, panel_height_px: 280 };
        write_svg_and_png(&dir.join(format!("climb-{pipe}.svg")), &figure)?;
    }
    md += "Force feedback presses less in the dry pipe for the same climb, and on the wet patch raises the press \
           until the wheels grip again and climbs on, where the fixed preload stalls at the wet edge \
           (docs/climbing.md has the reading of each figure).\n\n";
    Ok(md)
}
