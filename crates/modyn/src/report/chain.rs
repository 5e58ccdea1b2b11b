//! Tables and plots of serial-chain simulations.

use std::path::{Path, PathBuf};

use super::plot::{Figure, Panel, PlotError, Series, write_figures};
use crate::model::Chain;
use crate::sim::run::Run;

/// The run as JSON ([`super::run::run_json`]) with the model and its coordinates.
pub fn run_json(chain: &Chain, run: &Run) -> serde_json::Value {
    super::run::run_json(run, serde_json::json!({ "model": chain.name, "coordinates": chain.coordinate_names() }))
}

/// Writes `{stem}-motion.svg` (positions and velocities) and `{stem}-energy.svg` into `dir`,
/// each with its PNG, and returns their paths.
pub fn write_plots(dir: &Path, stem: &str, chain: &Chain, run: &Run) -> Result<Vec<PathBuf>, PlotError> {
    let n = chain.dof();
    let pick = |f: &dyn Fn(usize) -> f64| (0..run.len()).map(f).collect::<Vec<f64>>();
    let pos: Vec<Vec<f64>> = (0..n).map(|i| pick(&|k| run.row(k)[i])).collect();
    let vel: Vec<Vec<f64>> = (0..n).map(|i| pick(&|k| run.row(k)[n + i])).collect();
    let energy = run.energy_j();
    let e0 = energy[0];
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
