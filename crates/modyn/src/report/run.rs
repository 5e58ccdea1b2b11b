//! The one writer of a simulation [`Run`], the vehicle's or a chain's: CSV with a column per
//! series, and the same as JSON with the solver's statistics and the energy audit.

use serde_json::{Map, Value, json};

use super::table::csv;
use crate::sim::run::Run;

/// The CSV header: `t_s`, the state's columns, `kinetic_energy_j`, `potential_energy_j` (if the
/// run has one), `input_work_j`.
pub fn header(run: &Run) -> Vec<String> {
    let mut cols = vec!["t_s".to_string()];
    cols.extend(run.columns.iter().cloned());
    cols.push("kinetic_energy_j".into());
    if run.potential_energy_j.is_some() {
        cols.push("potential_energy_j".into());
    }
    cols.push("input_work_j".into());
    cols
}

/// Sample k in [`header`] order.
fn row(run: &Run, k: usize) -> Vec<f64> {
    let mut r = vec![run.t_s[k]];
    r.extend_from_slice(run.row(k));
    r.push(run.kinetic_energy_j[k]);
    if let Some(v) = &run.potential_energy_j {
        r.push(v[k]);
    }
    r.push(run.input_work_j[k]);
    r
}

/// The run as CSV, numbers in shortest round-trip form.
pub fn run_csv(run: &Run) -> String {
    csv(&header(run), (0..run.len()).map(|k| row(run, k).into_iter().map(Some).collect::<Vec<_>>()))
}

/// The run as JSON: `series` (each column of [`header`] as an array), `stats` and
/// `energy_audit`; `extra` (model, scenario) goes first.
pub fn run_json(run: &Run, extra: Value) -> Value {
    let header = header(run);
    let rows: Vec<Vec<f64>> = (0..run.len()).map(|k| row(run, k)).collect();
    let series: Map<String, Value> =
        header.iter().enumerate().map(|(c, name)| (name.clone(), rows.iter().map(|r| r[c]).collect())).collect();
    let mut doc = extra;
    let obj = doc.as_object_mut().expect("extra is an object");
    obj.insert("series".into(), Value::Object(series));
    obj.insert(
        "stats".into(),
        json!({
            "rhs_evaluations": run.stats.rhs_evaluations,
            "accepted_steps": run.stats.accepted_steps,
            "rejected_steps": run.stats.rejected_steps,
            "wall_time_s": run.wall_time_s,
        }),
    );
    obj.insert("energy_audit".into(), json!(run.energy_audit));
    doc
}

/// One line on a finished run: span, integrator work, wall time and the energy audit.
pub fn run_summary(name: &str, t_end_s: f64, run: &Run) -> String {
    format!(
        "{name}: {t_end_s} s simulated, {} RHS evaluations, {} steps ({} rejected), {:.3} ms; energy audit max \
         |E − E(0) − W| = {:.3e} J ({:.2e} of max E)",
        run.stats.rhs_evaluations,
        run.stats.accepted_steps,
        run.stats.rejected_steps,
        run.wall_time_s * 1e3,
        run.energy_audit.max_abs_residual_j,
        run.energy_audit.max_relative_residual
    )
}
