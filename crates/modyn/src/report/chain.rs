//! Tables and plots of serial-chain simulations.

use std::path::{Path, PathBuf};

use super::plot::{Figure, Panel, PlotError, Series, write_figures};
use crate::model::{Chain, JointKind};
use crate::sim::chain::ChainRun;

/// The CSV columns of a chain run: `t_s`, each module's `NAME_pos_{m|rad}`, then
/// `NAME_vel_{m_s|rad_s}`, then `kinetic_energy_j,potential_energy_j,input_work_j`.
pub fn columns(chain: &Chain) -> Vec<String> {
    let unit = |k: JointKind, lin: &str, ang: &str| {
        if k == JointKind::Translation { lin.to_string() } else { ang.to_string() }
    };
    let mut cols = vec!["t_s".to_string()];
    cols.extend(chain.modules.iter().map(|m| format!("{}_pos_{}", m.name, unit(m.kind, "m", "rad"))));
    cols.extend(chain.modules.iter().map(|m| format!("{}_vel_{}", m.name, unit(m.kind, "m_s", "rad_s"))));
    cols.extend(["kinetic_energy_j", "potential_energy_j", "input_work_j"].map(String::from));
    cols
}

/// The row of sample k, in [`columns`] order.
fn row(run: &ChainRun, k: usize) -> Vec<f64> {
    let mut r = vec![run.t_s[k]];
    r.extend_from_slice(run.position_at(k));
    r.extend_from_slice(run.velocity_at(k));
    r.extend([run.kinetic_energy_j[k], run.potential_energy_j[k], run.input_work_j[k]]);
    r
}

/// The run as CSV.
pub fn run_csv(chain: &Chain, run: &ChainRun) -> String {
    let mut out = columns(chain).join(",") + "\n";
    for k in 0..run.t_s.len() {
        out += &row(run, k).iter().map(|&x| crate::math::units::shortest(x)).collect::<Vec<_>>().join(",");
        out.push('\n');
    }
    out
}

/// The run as JSON: the series by column, the solver's statistics, the energy audit.
pub fn run_json(chain: &Chain, run: &ChainRun) -> serde_json::Value {
    let cols = columns(chain);
    let series: serde_json::Map<String, serde_json::Value> = cols
        .iter()
        .enumerate()
        .map(|(c, name)| (name.clone(), (0..run.t_s.len()).map(|k| row(run, k)[c]).collect::<Vec<f64>>().into()))
        .collect();
    serde_json::json!({
        "model": chain.name,
        "coordinates": chain.coordinate_names(),
        "series": series,
        "stats": {
            "rhs_evaluations": run.stats.rhs_evaluations,
            "accepted_steps": run.stats.accepted_steps,
            "rejected_steps": run.stats.rejected_steps,
            "wall_time_s": run.wall_time_s,
        },
        "energy_drift": run.energy_drift,
    })
}

/// Writes `{stem}-motion.svg` (positions and velocities) and `{stem}-energy.svg` into `dir`,
/// each with its PNG, and returns their paths.
pub fn write_plots(dir: &Path, stem: &str, chain: &Chain, run: &ChainRun) -> Result<Vec<PathBuf>, PlotError> {
    let n = chain.dof();
    let pick = |f: &dyn Fn(usize) -> f64| (0..run.t_s.len()).map(f).collect::<Vec<f64>>();
    let pos: Vec<Vec<f64>> = (0..n).map(|i| pick(&|k| run.position_at(k)[i])).collect();
    let vel: Vec<Vec<f64>> = (0..n).map(|i| pick(&|k| run.velocity_at(k)[i])).collect();
    let e0 = run.kinetic_energy_j[0] + run.potential_energy_j[0];
    let energy = pick(&|k| run.kinetic_energy_j[k] + run.potential_energy_j[k]);
    let budget = pick(&|k| e0 + run.input_work_j[k]);
    let residual: Vec<f64> = energy.iter().zip(&budget).map(|(e, b)| e - b).collect();
    let names: Vec<String> = chain.modules.iter().map(|m| m.name.clone()).collect();
    fn lines<'a>(names: &'a [String], t: &'a [f64], data: &'a [Vec<f64>]) -> Vec<Series<'a>> {
        names.iter().zip(data).map(|(n, y)| Series { label: n, x: t, y }).collect()
    }
    let panel = |title, y_label, series| Panel { title, x_label: "time [s]", y_label, series, equal_axes: false };
    let figures = [
        (
            "motion",
            Figure {
                panels: vec![
                    panel("positions", "q [m | rad]", lines(&names, &run.t_s, &pos)),
                    panel("velocities", "q̇ [m/s | rad/s]", lines(&names, &run.t_s, &vel)),
                ],
                width_px: 900,
                panel_height_px: 320,
            },
        ),
        (
            "energy",
            Figure {
                panels: vec![
                    panel(
                        "energy T + V and E(0) + input work: they must coincide",
                        "energy [J]",
                        vec![
                            Series { label: "T + V", x: &run.t_s, y: &energy },
                            Series { label: "E(0) + W", x: &run.t_s, y: &budget },
                        ],
                    ),
                    panel(
                        "energy balance residual",
                        "residual [J]",
                        vec![Series { label: "residual", x: &run.t_s, y: &residual }],
                    ),
                ],
                width_px: 900,
                panel_height_px: 320,
            },
        ),
    ];
    write_figures(dir, stem, &figures)
}
