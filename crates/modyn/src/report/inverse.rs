//! Tables, summaries and plots of inverse dynamics along a task (`modyn inverse`).

use crate::math::units::shortest;
use std::path::{Path, PathBuf};

use super::plot::{Figure, Panel, PlotError, Series, write_svg_and_png};
use crate::model::{Chain, JointKind};
use crate::motion::inverse::{InverseRun, ModuleRun};
use crate::motion::laws::Task;

/// Unit suffixes of a module's columns: (position, velocity, acceleration, force).
fn suffixes(kind: JointKind) -> [&'static str; 4] {
    match kind {
        JointKind::Translation => ["m", "m_s", "m_s2", "n"],
        JointKind::Rotation => ["rad", "rad_s", "rad_s2", "nm"],
    }
}

/// Units for people: (position, velocity, acceleration, force).
fn units(kind: JointKind) -> [&'static str; 4] {
    match kind {
        JointKind::Translation => ["m", "m/s", "m/s²", "N"],
        JointKind::Rotation => ["rad", "rad/s", "rad/s²", "N·m"],
    }
}

/// The CSV columns: `t_s`, then per module `NAME_pos_{m|rad}`, `NAME_vel_{m_s|rad_s}`,
/// `NAME_acc_{m_s2|rad_s2}`, `NAME_force_{n|nm}`, `NAME_power_w` (docs/model-format.md).
pub fn columns(run: &InverseRun) -> Vec<String> {
    let mut cols = vec!["t_s".to_string()];
    for m in &run.modules {
        let [p, v, a, f] = suffixes(m.kind);
        let n = &m.name;
        cols.extend([
            format!("{n}_pos_{p}"),
            format!("{n}_vel_{v}"),
            format!("{n}_acc_{a}"),
            format!("{n}_force_{f}"),
            format!("{n}_power_w"),
        ]);
    }
    cols
}

/// The series of one module in column order.
fn module_series(m: &ModuleRun) -> [&[f64]; 5] {
    [&m.position, &m.velocity, &m.acceleration, &m.force, &m.power]
}

/// The run as CSV (columns [`columns`]), numbers in shortest round-trip form.
pub fn run_csv(run: &InverseRun) -> String {
    let mut out = columns(run).join(",");
    out.push('\n');
    for (k, t) in run.t_s.iter().enumerate() {
        out += &shortest(*t);
        for m in &run.modules {
            for s in module_series(m) {
                out.push(',');
                out += &shortest(s[k]);
            }
        }
        out.push('\n');
    }
    out
}

/// The run as JSON: the task, the series by column, each module's summary (keys with units,
/// "force" for the generalized force as in the CSV: `peak_abs_force_n` or `peak_abs_force_nm`)
/// and the energy audit.
pub fn run_json(chain: &Chain, task: &Task, run: &InverseRun) -> serde_json::Value {
    let cols = columns(run);
    let mut series = serde_json::Map::new();
    series.insert(cols[0].clone(), run.t_s.clone().into());
    let mut c = 1;
    for m in &run.modules {
        for s in module_series(m) {
            series.insert(cols[c].clone(), s.to_vec().into());
            c += 1;
        }
    }
    let summary: Vec<serde_json::Value> = run
        .modules
        .iter()
        .map(|m| {
            let s = &m.summary;
            let [_, v, _, f] = suffixes(m.kind);
            serde_json::json!({
                "module": m.name,
                "kind": m.kind,
                format!("peak_abs_force_{f}"): s.peak_abs_force,
                format!("rms_force_{f}"): s.rms_force,
                format!("peak_abs_speed_{v}"): s.peak_abs_speed,
                "peak_abs_power_w": s.peak_abs_power_w,
                "positive_work_j": s.positive_work_j,
                "net_work_j": s.net_work_j,
            })
        })
        .collect();
    serde_json::json!({
        "model": chain.name,
        "task": task,
        "sample_dt_s": run.sample_dt_s,
        "samples": run.t_s.len(),
        "columns": cols,
        "series": series,
        "summary": summary,
        "energy_audit": run.energy,
        "quadrature": {
            "rule": "6-point Gauss–Lobatto on pieces between samples and law breakpoints, split at zeros of the power",
            "pieces": run.quadrature_pieces,
        },
    })
}

/// A number with 4 significant digits, in fixed or scientific notation as fits.
fn num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if (1e-3..1e5).contains(&x.abs()) {
        let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    } else {
        format!("{x:.3e}")
    }
}

/// `x`, or 0 if it is rounding noise next to `scale` (a net work of 1e-15 J after equal
/// positive and negative parts).
fn denoise(x: f64, scale: f64) -> f64 {
    if x.abs() <= 1e-12 * scale { 0.0 } else { x }
}

/// The per-module summary as an aligned table, with the energy audit.
pub fn summary_text(chain: &Chain, task: &Task, run: &InverseRun) -> String {
    let moving = task.motions.len();
    let mut out = format!(
        "model `{}`, task `{}`: {} s, {} samples every {} s; {moving} of {} modules move\n\n",
        chain.name,
        task.name,
        task.duration_s,
        run.t_s.len(),
        run.sample_dt_s,
        chain.dof(),
    );
    let header = ["module", "kind", "peak |F|", "RMS F", "peak |v|", "peak |P|", "positive work", "net work"];
    let mut rows: Vec<[String; 8]> = vec![header.map(String::from)];
    for m in &run.modules {
        let s = &m.summary;
        let [_, v, _, f] = units(m.kind);
        rows.push([
            m.name.clone(),
            kind_name(m.kind).to_string(),
            format!("{} {f}", num(s.peak_abs_force)),
            format!("{} {f}", num(s.rms_force)),
            format!("{} {v}", num(s.peak_abs_speed)),
            format!("{} W", num(s.peak_abs_power_w)),
            format!("{} J", num(s.positive_work_j)),
            format!("{} J", num(denoise(s.net_work_j, s.positive_work_j))),
        ]);
    }
    let mut width = [0usize; 8];
    for r in &rows {
        for (w, cell) in width.iter_mut().zip(r) {
            *w = (*w).max(cell.chars().count());
        }
    }
    for r in &rows {
        let mut line = String::new();
        for (j, (cell, w)) in r.iter().zip(width).enumerate() {
            let pad = w - cell.chars().count();
            if j < 2 {
                line += &format!("{cell}{}  ", " ".repeat(pad));
            } else {
                line += &format!("{}{cell}  ", " ".repeat(pad));
            }
        }
        out += line.trim_end();
        out.push('\n');
    }
    let e = &run.energy;
    let (dt, dv) = (e.kinetic_end_j - e.kinetic_start_j, e.potential_end_j - e.potential_start_j);
    out += &format!(
        "\nF is the drive's force [N] or torque [N·m], P = F q̇; positive work counts only P > 0 \
         (a drive that cannot recover energy).\nenergy audit: Σ net work = {} J against ΔT = {} J plus ΔV = {} J; \
         residual {:.2e} J at the end, {:.2e} J at most along the task ({:.1e} of the positive work)\n",
        num(e.net_work_j),
        num(dt),
        num(dv),
        e.residual_j,
        e.audit.max_abs_residual_j,
        e.audit.max_relative_residual
    );
    out
}

fn kind_name(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Translation => "translation",
        JointKind::Rotation => "rotation",
    }
}

/// The SVG plots `write_plots` writes for the task file stem `stem`: `{stem}-force.svg`,
/// `{stem}-power.svg` and `{stem}-profile.svg` (the motion itself); each gets a PNG beside it
/// ([`super::plot::png_path`]).
pub fn plot_paths(dir: &Path, stem: &str) -> Vec<PathBuf> {
    ["force", "power", "profile"].iter().map(|name| dir.join(format!("{stem}-{name}.svg"))).collect()
}

/// Writes the force/torque figure (one panel per module) and the power figure (one line per
/// module; below it the total, for more than one module) and the motion profile to the SVGs
/// `paths` (from [`plot_paths`]) and their PNGs; returns the paths written, each SVG followed by
/// its PNG.
pub fn write_plots(paths: &[PathBuf], task: &Task, run: &InverseRun) -> Result<Vec<PathBuf>, PlotError> {
    let titles: Vec<String> = run
        .modules
        .iter()
        .map(|m| {
            let what = if m.kind == JointKind::Rotation { "torque" } else { "force" };
            format!("{}: {what} of module `{}` ({})", task.name, m.name, kind_name(m.kind))
        })
        .collect();
    let y_labels: Vec<&str> =
        run.modules.iter().map(|m| if m.kind == JointKind::Rotation { "torque [N·m]" } else { "force [N]" }).collect();
    let force = Figure {
        panels: run
            .modules
            .iter()
            .zip(&titles)
            .zip(&y_labels)
            .map(|((m, title), y_label)| Panel {
                title,
                x_label: "time [s]",
                y_label,
                series: vec![Series { label: &m.name, x: &run.t_s, y: &m.force }],
                equal_axes: false,
            })
            .collect(),
        width_px: 900,
        // 280 px leave room for at least two y tick labels on a symmetric range (±38 N, say);
        // at 240 px plot.rs's tick choice can fall back to a single label
        panel_height_px: 280,
    };
    let total: Vec<f64> = (0..run.t_s.len()).map(|k| run.modules.iter().map(|m| m.power[k]).sum()).collect();
    let lines: Vec<Series> = run.modules.iter().map(|m| Series { label: &m.name, x: &run.t_s, y: &m.power }).collect();
    let (each_title, total_title) = (
        format!("{}: mechanical power F q̇ of each drive", task.name),
        format!("{}: total power Σ F q̇ = d(T + V)/dt", task.name),
    );
    let mut panels =
        vec![Panel { title: &each_title, x_label: "time [s]", y_label: "power [W]", series: lines, equal_axes: false }];
    if run.modules.len() > 1 {
        panels.push(Panel {
            title: &total_title,
            x_label: "time [s]",
            y_label: "power [W]",
            series: vec![Series { label: "total", x: &run.t_s, y: &total }],
            equal_axes: false,
        });
    }
    let power = Figure { panels, width_px: 900, panel_height_px: 360 };
    let positions: Vec<Series> =
        run.modules.iter().map(|m| Series { label: &m.name, x: &run.t_s, y: &m.position }).collect();
    let velocities: Vec<Series> =
        run.modules.iter().map(|m| Series { label: &m.name, x: &run.t_s, y: &m.velocity }).collect();
    let (pos_title, vel_title) = (format!("{}: positions q(t)", task.name), format!("{}: speeds q̇(t)", task.name));
    let profile = Figure {
        panels: vec![
            Panel {
                title: &pos_title,
                x_label: "time [s]",
                y_label: "q [m | rad]",
                series: positions,
                equal_axes: false,
            },
            Panel {
                title: &vel_title,
                x_label: "time [s]",
                y_label: "q̇ [m/s | rad/s]",
                series: velocities,
                equal_axes: false,
            },
        ],
        width_px: 900,
        panel_height_px: 320,
    };
    let mut written = Vec::with_capacity(2 * paths.len());
    for (path, figure) in paths.iter().zip([&force, &power, &profile]) {
        written.extend(write_svg_and_png(path, figure)?);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_four_significant_digits() {
        assert_eq!(num(123.456), "123.5");
        assert_eq!(num(0.012345), "0.01235");
        assert_eq!(num(-4.0), "-4.000");
        assert_eq!(num(1.5e-7), "1.500e-7");
    }
}
