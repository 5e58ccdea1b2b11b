//! Tables and plots of vehicle simulations (seed 001, Figures 4.1-4.12), and the report's
//! section that runs the four cases.

use std::path::{Path, PathBuf};

use super::plot::{Figure, Panel, PlotError, Series, write_figures};
use super::table::{fmt, markdown};
use crate::model::{ConstraintRate, Vehicle, WheelEnergy};
use crate::sim::integrator::Tolerances;
use crate::sim::run::Run;
use crate::sim::scenario::Scenario;
use crate::sim::vehicle::{SimError, simulate, trailer_path};

/// The run as JSON ([`super::run::run_json`]) with the model and the scenario.
pub fn run_json(vehicle: &Vehicle, scenario: &Scenario, run: &Run) -> serde_json::Value {
    let head = serde_json::json!({
        "model": vehicle.name,
        "wheel_energy": vehicle.wheel_energy,
        "constraint_rate": vehicle.constraint_rate,
        "scenario": scenario,
    });
    super::run::run_json(run, head)
}

/// One run to plot, with its legend label.
pub struct Labelled<'a> {
    /// Legend text.
    pub label: &'a str,
    /// The vehicle it ran on.
    pub vehicle: &'a Vehicle,
    /// The run.
    pub run: &'a Run,
}

struct Columns {
    t: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    x_t: Vec<f64>,
    y_t: Vec<f64>,
    phi_deg: Vec<f64>,
    phi_dot: Vec<f64>,
    theta_deg: Vec<f64>,
    theta_dot: Vec<f64>,
    energy: Vec<f64>,
    energy_budget: Vec<f64>,
    residual: Vec<f64>,
}

fn columns(v: &Vehicle, run: &Run) -> Columns {
    let e = &run.kinetic_energy_j;
    let e0 = e.first().copied().unwrap_or(0.0);
    let (x, y, theta) = (run.column("x_m"), run.column("y_m"), run.column("theta_rad"));
    let trailer = trailer_path(v, run);
    let degrees = |c: Vec<f64>| c.into_iter().map(f64::to_degrees).collect();
    Columns {
        t: run.t_s.clone(),
        x_t: trailer.iter().map(|p| p[0]).collect(),
        y_t: trailer.iter().map(|p| p[1]).collect(),
        phi_deg: degrees(run.column("phi_b_rad")),
        phi_dot: run.column("phi_b_dot_rad_s"),
        theta_deg: degrees(theta),
        theta_dot: run.column("theta_dot_rad_s"),
        energy: e.clone(),
        energy_budget: run.input_work_j.iter().map(|w| e0 + w).collect(),
        residual: e.iter().zip(&run.input_work_j).map(|(e, w)| e - e0 - w).collect(),
        x,
        y,
    }
}

/// One series per run, with (x, y) picked from its columns.
fn series_of<'a>(cols: &'a [Columns], names: &'a [String], pick: fn(&Columns) -> (&[f64], &[f64])) -> Vec<Series<'a>> {
    cols.iter()
        .zip(names)
        .map(|(c, n)| {
            let (x, y) = pick(c);
            Series { label: n.as_str(), x, y }
        })
        .collect()
}

/// Writes `{stem}-trajectory.svg`, `{stem}-angles.svg` and `{stem}-energy.svg` into `dir`
/// (like Figures 4.1-4.3), each with its PNG, and returns their paths.
pub fn write_plots(dir: &Path, stem: &str, title: &str, runs: &[Labelled]) -> Result<Vec<PathBuf>, PlotError> {
    let cols: Vec<Columns> = runs.iter().map(|r| columns(r.vehicle, r.run)).collect();
    let named = |prefix: &str| -> Vec<String> {
        runs.iter()
            .map(|r| if prefix.is_empty() { r.label.to_string() } else { format!("{prefix}, {}", r.label) })
            .collect()
    };
    let (plain, base, trailer, energy, budget) =
        (named(""), named("base"), named("trailer"), named("E"), named("E(0) + W"));
    let series = |pick, names| series_of(&cols, names, pick);
    let time_panel = |title, y_label, series| Panel { title, x_label: "time [s]", y_label, series, equal_axes: false };
    let traj_title = format!("{title}: trajectory of the axle centres");
    let mut trajectory = series(|c| (&c.x, &c.y), &base);
    trajectory.extend(series(|c| (&c.x_t, &c.y_t), &trailer));
    let mut energies = series(|c| (&c.t, &c.energy), &energy);
    energies.extend(series(|c| (&c.t, &c.energy_budget), &budget));
    let figures = [
        (
            "trajectory",
            Figure {
                panels: vec![Panel {
                    title: &traj_title,
                    x_label: "x [m]",
                    y_label: "y [m]",
                    series: trajectory,
                    equal_axes: true,
                }],
                width_px: 900,
                panel_height_px: 640,
            },
        ),
        (
            "angles",
            Figure {
                panels: vec![
                    time_panel("wheel angle φ_b", "φ_b [deg]", series(|c| (&c.t, &c.phi_deg), &plain)),
                    time_panel("wheel rate φ̇_b", "φ̇_b [rad/s]", series(|c| (&c.t, &c.phi_dot), &plain)),
                    time_panel("joint angle θ", "θ [deg]", series(|c| (&c.t, &c.theta_deg), &plain)),
                    time_panel("joint rate θ̇", "θ̇ [rad/s]", series(|c| (&c.t, &c.theta_dot), &plain)),
                ],
                width_px: 900,
                panel_height_px: 300,
            },
        ),
        (
            "energy",
            Figure {
                panels: vec![
                    time_panel(
                        "kinetic energy E(t) and E(0) + input work W(t): they must coincide",
                        "energy [J]",
                        energies,
                    ),
                    time_panel(
                        "energy balance residual E(t) − E(0) − W(t)",
                        "residual [J]",
                        series(|c| (&c.t, &c.residual), &plain),
                    ),
                ],
                width_px: 900,
                panel_height_px: 340,
            },
        ),
    ];
    write_figures(dir, stem, &figures)
}

/// Writes `{stem}-jdot.svg` (and its PNG) into `dir`: the paper's model with the exact J̇ beside
/// the same model with the J̇ its appendix prints (docs/errata.md, E001-4) — the base's path,
/// θ(t), E(t) and the energy balance E(t) − E(0) − W(t).
pub fn write_jdot_plots(
    dir: &Path,
    stem: &str,
    title: &str,
    exact: &Labelled,
    printed: &Labelled,
) -> Result<Vec<PathBuf>, PlotError> {
    let cols = [columns(exact.vehicle, exact.run), columns(printed.vehicle, printed.run)];
    let names = [exact.label.to_string(), printed.label.to_string()];
    let series = |pick| series_of(&cols, &names, pick);
    let time_panel = |title, y_label, series| Panel { title, x_label: "time [s]", y_label, series, equal_axes: false };
    let traj_title = format!("{title}, appendix's wheel term: base axle centre");
    let figure = Figure {
        panels: vec![
            Panel {
                title: &traj_title,
                x_label: "x [m]",
                y_label: "y [m]",
                series: series(|c| (&c.x, &c.y)),
                equal_axes: true,
            },
            time_panel("joint angle θ", "θ [deg]", series(|c| (&c.t, &c.theta_deg))),
            time_panel("kinetic energy E(t)", "energy [J]", series(|c| (&c.t, &c.energy))),
            time_panel(
                "energy balance E(t) − E(0) − W(t): zero for the exact J̇, not for the printed one",
                "residual [J]",
                series(|c| (&c.t, &c.residual)),
            ),
        ],
        width_px: 900,
        panel_height_px: 360,
    };
    write_figures(dir, stem, &[("jdot", figure)])
}

/// The report's vehicle section could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A built-in input is invalid (a bug).
    #[error("built-in input: {0}")]
    Input(#[from] crate::input::InputError),
    /// A simulation failed.
    #[error("simulating {case}: {source}")]
    Sim {
        /// Which case.
        case: String,
        /// Why.
        source: SimError,
    },
    /// A plot failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// Inverse dynamics along a built-in task failed (a bug).
    #[error("built-in task: {0}")]
    Task(String),
    /// A file could not be written.
    #[error(transparent)]
    Output(#[from] crate::io::OutputError),
    /// The traction calculation refused a built-in model's values.
    #[error("traction: {0}")]
    Traction(#[from] crate::sizing::traction::TractionError),
}

/// Tolerances of the tight-tolerance energy audit in the report.
const AUDIT_TOLERANCES: Tolerances = Tolerances { rtol: 1e-10, atol: 1e-12 };

/// Runs seed 001's four cases on `vehicle` with both wheel-energy terms, and with the paper's
/// model as printed (the appendix's wheel term and J̇), writes CSVs and plots into `dir`, and
/// returns the Markdown section (image links relative to `dir`).
pub fn cases_section(dir: &Path, vehicle: &Vehicle) -> Result<String, ReportError> {
    let exact = vehicle.with_constraint_rate(ConstraintRate::Exact);
    let default = exact.with_wheel_energy(WheelEnergy::Inertia);
    let appendix = exact.with_wheel_energy(WheelEnergy::Appendix);
    let printed = appendix.with_constraint_rate(ConstraintRate::Appendix);
    let mut md = String::from("## Seed 001: center-articulated inspection robot, simulation cases (section 4)\n\n");
    md += &format!(
        "Model `{}`: L1 = {} m, L2 = {} m, r = {} m, m_b = {} kg, m_t = {} kg, I_b = {} kg·m², I_t = {} kg·m², \
         m_w = {} kg, I_w = {} kg·m², {} wheels per module. Each case runs with two wheel terms, the physically right \
         ½ I_w φ̇² per wheel (**inertia**, the default) and the appendix's m_w (φ̇_b² + φ̇_t²) \
         (**appendix**, which reproduces the paper's figures; see docs/errata.md, E001-1). A third run is the \
         paper's model as printed: the appendix's wheel term with the J̇ of its derivation listing, whose first \
         two rows are zero (**appendix, printed J̇**; E001-4); its energy audit shows that it does not conserve \
         energy. Solver: Dormand–Prince 5(4) at each case's tolerances; the last columns repeat the energy \
         audit at rtol 1e-10.\n\n",
        vehicle.name,
        vehicle.l1(),
        vehicle.l2(),
        vehicle.wheels.radius_m,
        vehicle.base.mass_kg,
        vehicle.trailer.mass_kg,
        vehicle.base.yaw_inertia_kg_m2,
        vehicle.trailer.yaw_inertia_kg_m2,
        vehicle.wheels.mass_kg,
        vehicle.wheels.axle_inertia_kg_m2,
        vehicle.wheels.count_per_module
    );
    let header = [
        "case",
        "model",
        "φ_b(end) [rad]",
        "θ(end) [deg]",
        "φ̇_b(end) [rad/s]",
        "θ̇(end) [rad/s]",
        "x(end) [m]",
        "y(end) [m]",
        "ψ(end) [deg]",
        "E(0) [J]",
        "E(end) [J]",
        "W(end) [J]",
        "RHS evals",
        "steps (rejected)",
        "audit (case tol.)",
        "audit (rtol 1e-10)",
    ];
    let mut rows = Vec::new();
    let mut figures = String::new();
    for n in 1..=4 {
        let scenario = crate::input::builtin::case(n, vehicle);
        let mut runs = Vec::new();
        for (v, mode) in [(&default, "inertia"), (&appendix, "appendix"), (&printed, "appendix, printed J̇")] {
            let sim_err = |source| ReportError::Sim { case: scenario.name.clone(), source };
            let run = simulate(v, &scenario, None).map_err(sim_err)?;
            let tight =
                simulate(v, &Scenario { tolerances: AUDIT_TOLERANCES, ..scenario.clone() }, None).map_err(sim_err)?;
            let file = match v.constraint_rate {
                ConstraintRate::Exact => v.wheel_energy.key().to_string(),
                ConstraintRate::Appendix => format!("{}-printed-jdot", v.wheel_energy.key()),
            };
            let csv = super::run::run_csv(&run);
            crate::io::write_atomic(&dir.join(format!("{}-{file}.csv", scenario.name)), csv.as_bytes())?;
            let last = run.row(run.len() - 1); // phi_b, θ, φ̇_b, θ̇, x, y, ψ
            let energy = |e: &[f64]| (e[0], e[e.len() - 1]);
            let (e_first, e_last) = energy(&run.kinetic_energy_j);
            rows.push(vec![
                scenario.name.clone(),
                mode.into(),
                fmt(last[0]),
                fmt(last[1].to_degrees()),
                fmt(last[2]),
                fmt(last[3]),
                fmt(last[4]),
                fmt(last[5]),
                fmt(last[6].to_degrees()),
                fmt(e_first),
                fmt(e_last),
                fmt(run.input_work_j[run.len() - 1]),
                run.stats.rhs_evaluations.to_string(),
                format!("{} ({})", run.stats.accepted_steps, run.stats.rejected_steps),
                format!("{:.1e}", run.energy_audit.max_relative_residual),
                format!("{:.1e}", tight.energy_audit.max_relative_residual),
            ]);
            runs.push((mode, v, run));
        }
        let labelled: Vec<Labelled> =
            runs.iter().map(|(mode, v, run)| Labelled { label: mode, vehicle: v, run }).collect();
        let title = format!("{} ({})", scenario.name, scenario.description);
        let mut paths = write_plots(dir, &scenario.name, &scenario.name, &labelled[..2])?;
        let exact_label = Labelled { label: "exact J̇", ..labelled[1] };
        let printed_label = Labelled { label: "printed J̇", ..labelled[2] };
        paths.extend(write_jdot_plots(dir, &scenario.name, &scenario.name, &exact_label, &printed_label)?);
        figures += &format!("### {title}\n\n");
        for p in paths {
            let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            figures += &format!("![{name}]({name})\n\n");
        }
        figures += &format!(
            "Series: [{0}-inertia.csv]({0}-inertia.csv), [{0}-appendix.csv]({0}-appendix.csv), \
             [{0}-appendix-printed-jdot.csv]({0}-appendix-printed-jdot.csv).\n\n",
            scenario.name
        );
    }
    md += "### Final states and energy audit\n\n";
    md += "The audit is max |E(t) − E(0) − W(t)| / max E over the samples: zero for exact dynamics, so it measures \
           the model's consistency and the integrator's error together.\n\n";
    md += &markdown(&header, &rows);
    md.push('\n');
    md += &figures;
    Ok(md)
}
