//! `modyn arrange`'s text (the ranking of a chain's module orders, `design::arrangement`) and the
//! report's section on seed 000's arrangement.

use std::path::Path;

use super::plot::{Figure, Panel, Series, write_svg_and_png};
use super::vehicle::ReportError;
use crate::design::arrangement::{ArrangementSearch, Objective, Ranked, SearchOptions, search};
use crate::math::units::shortest;
use crate::model::Chain;
use crate::sizing::catalogue::Catalogue;
use crate::sizing::transmission::Transmission;

use super::table::{fmt, text_table};

/// The search as text: counts, the `top` best orders with their motors' energy and mass, where
/// the file's own order ranks, the Pareto front.
pub fn search_text(chain: &Chain, found: &ArrangementSearch, top: usize) -> String {
    let by = match found.objective {
        Objective::Energy => "the motors' electrical energy",
        Objective::MechanicalWork => "mechanical work Σ ∫ max(P, 0) dt",
        Objective::PeakPower => "peak power",
        Objective::MotorMass => "the motors' total mass",
    };
    let mut t = format!(
        "arrangements of `{}`: {} orders allowed of {}, {} with their drives designed, {} pruned ({:.3} ms), \
         ranked by {by}\n\n",
        chain.name,
        found.orders_evaluated,
        found.orders_total,
        found.orders_designed,
        found.orders_pruned,
        found.wall_time_s * 1e3
    );
    if let Some(tool) = &found.tool {
        let pose = |p: &crate::dynamics::chain::ToolTarget| {
            let v = |x: &nalgebra::Vector3<f64>| format!("({:.4}, {:.4}, {:.4})", x.x, x.y, x.z);
            match &p.direction {
                Some(d) => format!("{} m, last axis along {}", v(&p.position_m), v(&d.world)),
                None => format!("{} m", v(&p.position_m)),
            }
        };
        t += &format!(
            "tool task: the last module's frame from {} to {}; each order's joint goals from inverse kinematics\n\n",
            pose(&tool.start),
            pose(&tool.goal)
        );
    }
    let own: Vec<String> = chain.coordinate_names().iter().map(|s| s.to_string()).collect();
    let optional = |v: Option<f64>, designed: bool| match v {
        Some(v) => fmt(v),
        None if designed => "n/a".into(),
        None => String::new(),
    };
    let rows: Vec<Vec<String>> = found
        .ranking
        .iter()
        .enumerate()
        .take(top)
        .map(|(k, r)| {
            let designed = r.motors.is_some();
            let finite = |v: f64| if v.is_finite() { fmt(v) } else { "-".into() };
            vec![
                (k + 1).to_string(),
                label(chain, r),
                finite(r.mechanical_work_j),
                finite(r.abs_work_j),
                finite(r.peak_power_w),
                optional(r.electrical_energy_j, designed),
                optional(r.motor_mass_kg, designed),
                note(r, &own),
            ]
        })
        .collect();
    t += &text_table(
        &["rank", "order (base first)", "work [J]", "∫|P| [J]", "peak P [W]", "E_el [J]", "motors [kg]", "note"],
        &rows,
    );
    let why: Vec<String> = found
        .ranking
        .iter()
        .enumerate()
        .take(top)
        .filter_map(|(k, r)| {
            r.infeasible_reason.as_ref().map(|why| format!("  {} ({}): {why}\n", k + 1, label(chain, r)))
        })
        .collect();
    if !why.is_empty() {
        t += &format!("\ninfeasible:\n{}", why.concat());
    }
    if let Some(best) = found.ranking.first().and_then(|r| r.motors.as_ref().map(|m| (r, m))) {
        t += &format!("\nmotors of the best order ({}):\n", label(chain, best.0));
        for d in best.1 {
            let energy =
                d.electrical.map_or("electrical energy not computed (k_T or R not in the catalogue)".into(), |e| {
                    format!("{} J drawn, {} J copper loss", fmt(e.drawn_j), fmt(e.copper_loss_j))
                });
            let through = match d.transmission {
                Some(Transmission::Gearbox { ratio, .. }) => format!(" through a {} : 1 gearbox", shortest(ratio)),
                Some(Transmission::Screw { lead_m, .. }) => format!(" on a {} mm lead screw", shortest(lead_m * 1e3)),
                _ => String::new(),
            };
            t += &match &d.motor {
                Some(m) => format!(
                    "  {}: {m}{through} ({} kg, utilisation {}%), {energy}\n",
                    d.module,
                    d.motor_mass_kg.map_or("?".into(), fmt),
                    d.utilisation_percent.map_or("?".into(), |u| format!("{u:.0} ")),
                ),
                None => format!("  {}: no motor: {}\n", d.module, d.infeasible_reason.as_deref().unwrap_or("")),
            };
        }
    }
    if let Some(k) = found.ranking.iter().position(|r| r.order == own) {
        let (best, mine) = (&found.ranking[0], &found.ranking[k]);
        let (b, m, what, unit) = match found.objective {
            Objective::MechanicalWork => {
                (Some(best.mechanical_work_j), Some(mine.mechanical_work_j), "mechanical work", "J")
            }
            Objective::PeakPower => (Some(best.peak_power_w), Some(mine.peak_power_w), "peak power", "W"),
            Objective::Energy => (best.electrical_energy_j, mine.electrical_energy_j, "electrical energy", "J"),
            Objective::MotorMass => (best.motor_mass_kg, mine.motor_mass_kg, "motor mass", "kg"),
        };
        t += &format!("\nthe file's order ({}) ranks {} of {}", own.join(" "), k + 1, found.ranking.len());
        t += &match (b, m) {
            (Some(b), Some(m)) if m > 0.0 => {
                format!("; the best saves {} {unit} ({:.1} %) of its {what}\n", fmt(m - b), 100.0 * (m - b) / m)
            }
            _ => "\n".into(),
        };
    }
    if !found.pareto.is_empty() {
        t += &format!(
            "\nPareto front, electrical energy against motor mass, over the {} designed orders:\n",
            found.orders_designed
        );
        for p in &found.pareto {
            t += &format!(
                "  {} J, {} kg: {}\n",
                fmt(p.design.electrical_energy_j),
                fmt(p.design.motor_mass_kg),
                p.order.join(" ")
            );
        }
    }
    t
}

/// An order's module names, base first; a module mounted with another axis than its own
/// (`[arrangement] axes`) has the axis appended, `q2@(0,1,0)`.
fn label(chain: &Chain, r: &Ranked) -> String {
    let names = r.order.iter().enumerate().map(|(j, name)| {
        let own = chain.modules.iter().find(|m| &m.name == name).map(|m| m.axis);
        match (r.axes.as_ref().map(|a| a[j]), own) {
            (Some(a), Some(o)) if (nalgebra::Vector3::from(a) - o).norm() > 1e-12 => {
                format!("{name}@({},{},{})", shortest(a[0]), shortest(a[1]), shortest(a[2]))
            }
            _ => name.clone(),
        }
    });
    names.collect::<Vec<_>>().join(" ")
}

/// The note column: that an order cannot do the task (why: below the table), has no feasible
/// motor, reaches the tool's positions only, or is the file's.
fn note(r: &Ranked, own: &[String]) -> String {
    if r.infeasible_reason.is_some() {
        return "infeasible (below)".into();
    }
    if r.feasible == Some(false) {
        return "no feasible motor for a drive".into();
    }
    let mut notes = Vec::new();
    if r.tool_position_error_m.is_some() && r.tool_direction_error_rad.is_none() {
        notes.push("tool positions only");
    }
    if r.order == own {
        notes.push("the file's order");
    }
    notes.join("; ")
}

/// The report's section on seed 000's stated aim: the demining arm's orders ranked by the
/// electrical energy of their motors along the shipped task (every order designed, so that the
/// Pareto front is exact), the energy per drive of the best order beside the paper's, and the
/// Pareto front of energy against motor mass as a plot (`arrangement-pareto.svg`).
pub fn section(dir: &Path, chain: &Chain, catalogue: &Catalogue) -> Result<String, ReportError> {
    let task = crate::input::builtin::task("tasks/trttr-demining.toml", chain)
        .ok_or_else(|| ReportError::Task("no shipped task for trttr-demining".into()))?;
    let options = SearchOptions { exhaustive: true, ..SearchOptions::new(Objective::Energy, catalogue) };
    let found = search(chain, &task, &options).map_err(|e| ReportError::Task(e.to_string()))?;
    let own: Vec<String> = chain.coordinate_names().iter().map(|s| s.to_string()).collect();
    let mut md = String::from("## Seed 000: the arrangement of the modules\n\n");
    md += &format!(
        "The paper's aim is \"an optimal arrangement of the modules\" for the least energy, and it shows none \
         (`docs/errata.md`, E000-9). `modyn arrange` ranks the {} orders the model allows (v1 on the base) along \
         `tasks/trttr-demining.toml`, each module keeping its geometry, motion and drive, each drive with the \
         catalogue motor and transmission that spend the least electrical energy (`docs/arrangement.md`; the drives \
         of v2, v3, q2 and the transmission choices are the model's assumptions):\n\n",
        found.orders_evaluated
    );
    let optional = |v: Option<f64>| v.map_or_else(|| "n/a".to_string(), fmt);
    let rows: Vec<Vec<String>> = found
        .ranking
        .iter()
        .take(10)
        .enumerate()
        .map(|(k, r)| {
            vec![
                (k + 1).to_string(),
                format!("{}{}", r.order.join(" "), if r.order == own { " (the paper's)" } else { "" }),
                fmt(r.mechanical_work_j),
                optional(r.electrical_energy_j),
                optional(r.motor_mass_kg),
            ]
        })
        .collect();
    md += &super::table::markdown(
        &["rank", "order", "mechanical work [J]", "electrical energy [J]", "motors [kg]"],
        &rows,
    );
    let best = &found.ranking[0];
    if let Some(paper) = found.ranking.iter().find(|r| r.order == own) {
        md += &format!("\n**Energy per drive**, the best order ({}) beside the paper's:\n\n", best.order.join(" "));
        let drive = |r: &Ranked, module: &str| -> String {
            let d = r.motors.as_ref().and_then(|m| m.iter().find(|d| d.module == module));
            match d.and_then(|d| d.motor.as_ref().map(|m| (d, m))) {
                Some((d, m)) => format!("{} J: {m}", optional(d.electrical.map(|e| e.net_j))),
                None => "no feasible motor".into(),
            }
        };
        let rows: Vec<Vec<String>> =
            own.iter().map(|m| vec![format!("`{m}`"), drive(best, m), drive(paper, m)]).collect();
        md += &super::table::markdown(&["drive", "best order", "the paper's order"], &rows);
    }
    // the front as the staircase that bounds what the designs attain: each design at a corner
    let mut corners: Vec<(f64, f64)> =
        found.pareto.iter().map(|p| (p.design.motor_mass_kg, p.design.electrical_energy_j)).collect();
    corners.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut mass, mut energy) = (Vec::new(), Vec::new());
    for (k, &(m, e)) in corners.iter().enumerate() {
        if k > 0 {
            mass.push(m);
            energy.push(corners[k - 1].1);
        }
        mass.push(m);
        energy.push(e);
    }
    let label = format!("Pareto front: {} designs, at the corners", corners.len());
    let figure = Figure {
        panels: vec![Panel {
            title: "demining arm: designs no other beats in both electrical energy and motor mass",
            x_label: "total motor mass [kg]",
            y_label: "electrical energy along the task [J]",
            series: vec![Series { label: &label, x: &mass, y: &energy }],
            equal_axes: false,
        }],
        width_px: 900,
        panel_height_px: 420,
    };
    write_svg_and_png(&dir.join("arrangement-pareto.svg"), &figure)?;
    md += "\n![arrangement-pareto.svg](arrangement-pareto.svg)\n\n";
    for p in &found.pareto {
        md += &format!(
            "- {} J, {} kg: {} with {}\n",
            fmt(p.design.electrical_energy_j),
            fmt(p.design.motor_mass_kg),
            p.order.join(" "),
            p.design.motors.join(", ")
        );
    }
    md.push('\n');
    Ok(md)
}
