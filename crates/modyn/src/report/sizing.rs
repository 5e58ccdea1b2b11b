//! Drive sizing of a serial chain for people: the text and JSON of `modyn size`, the report's
//! sizing section for seed 000's arm (Table 1 beside modyn's figures, the motor choices, and
//! the torque plots against the chosen motors' limits).

use std::path::Path;

use serde_json::{Value, json};

use super::plot::{Figure, Panel, Series, write_svg_and_png};
use super::vehicle::ReportError;
use crate::input::SourceFile;
use crate::input::builtin::TASKS;
use crate::math::sampling::DEFAULT_SAMPLE_DT_S;
use crate::math::units::rad_s_to_rpm;
use crate::model::{Chain, ChainModel};
use crate::motion::inverse::{InverseRun, inverse};
use crate::papers::seed000::table1 as paper000;
use crate::sizing::catalogue::{Catalogue, Motor, consistency_warnings};
use crate::sizing::chain::{ChainSizing, DriveDuty, SizingError, screw_axial_force_along, size_chain};
use crate::sizing::joint_pitch::{JointPitchSizing, PAPER_PEAK_TORQUE_KGCM, against_paper};
use crate::sizing::selection::{Candidate, Limits, Requirements, Selection, select};
use crate::sizing::wheel_motor::WheelMotorSizing;

fn candidate_json(c: &Candidate) -> Value {
    json!({ "motor": c.motor.name, "fit": c.fit(), "mass_kg": c.motor.mass_kg, "checks": c.checks })
}

/// The choice as JSON: the best motor, or none and the nearest with the limit it fails.
pub fn selection_json(s: &Selection) -> Value {
    let (selected, nearest) = match s.best() {
        Ok(best) => (json!(best.motor.name), Value::Null),
        Err(no) => (Value::Null, json!({ "motor": no.motor, "fails": no.check, "message": no.to_string() })),
    };
    json!({
        "selected_motor": selected,
        "no_fit": nearest,
        "limits": s.limits,
        "feasible": s.feasible.iter().map(candidate_json).collect::<Vec<_>>(),
        "unchecked": s.unchecked.iter().map(candidate_json).collect::<Vec<_>>(),
        "rejected": s.rejected.iter().map(candidate_json).collect::<Vec<_>>(),
    })
}

/// `modyn size --format json`. For a ball-screw chain with an operating point the top level has
/// Table 1's keys (`friction_force_n`, `dwell_angle_deg`, `power_speed_ratio_kw_min_per_rev`,
/// `driving_moment_nm`) and `selected_motor`.
pub fn chain_json(chain: &Chain, sizing: &ChainSizing) -> Value {
    let mut out = json!({ "model": chain.name, "shortfalls": sizing.shortfalls() });
    if let Some((p, sel)) = &sizing.at_point {
        let s = selection_json(sel);
        out["friction_force_n"] = json!(p.friction_force_n);
        out["dwell_angle_deg"] = json!(p.dwell_angle_deg);
        out["power_speed_ratio_kw_min_per_rev"] = json!(p.power_speed_ratio_kw_min_per_rev);
        out["driving_moment_nm"] = json!(p.driving_moment_nm);
        out["selected_motor"] = s["selected_motor"].clone();
        out["operating_point"] = json!({ "state": chain.operating_point, "screw": p, "selection": s });
    }
    out["drives"] = sizing
        .along_task
        .iter()
        .map(|d| {
            json!({
                "module": d.module,
                "drive": d.drive,
                "transmission": d.transmission,
                "duty": d.duty,
                "screw_checks": d.screw,
                "selection": selection_json(&d.selection),
            })
        })
        .collect();
    out
}

/// One line per check of the chosen (or nearest) motor.
pub fn choice_text(s: &Selection) -> String {
    match s.best() {
        Ok(best) => {
            let mut t = format!("  selected motor: {}\n", best.motor.name);
            for c in &best.checks {
                t += &format!("    {c}\n");
            }
            let shown = &s.feasible[..s.feasible.len().min(5)];
            let others: Vec<&str> = shown[1..].iter().map(|c| c.motor.name.as_str()).collect();
            if !others.is_empty() {
                t += &format!("  also feasible: {}\n", others.join(", "));
            }
            t += &unchecked_text(s);
            // the catalogue's doubts about the motors shown, and only those (fix 6)
            for c in shown {
                for w in consistency_warnings(c.motor) {
                    t += &format!("  note: {w}\n");
                }
            }
            t
        }
        Err(no) => format!("  {no}\n{}", unchecked_text(s)),
    }
}

/// The motors that might fit but lack a figure to show it, with the figure, on one line (the
/// first five).
fn unchecked_text(s: &Selection) -> String {
    if s.unchecked.is_empty() {
        return String::new();
    }
    let named: Vec<String> = s.unchecked[..s.unchecked.len().min(5)]
        .iter()
        .map(|c| {
            let missing: Vec<String> = c.unchecked().map(|k| k.kind.to_string()).collect();
            format!("{} ({} unchecked)", c.motor.name, missing.join(", "))
        })
        .collect();
    let more = s.unchecked.len().saturating_sub(5);
    let more = if more > 0 { format!(" and {more} more") } else { String::new() };
    format!("  unchecked (a figure is missing from the catalogue): {}{more}\n", named.join(", "))
}

/// `modyn size` as text.
pub fn chain_text(chain: &Chain, sizing: &ChainSizing) -> String {
    let mut t = format!("drive sizing of `{}`\n", chain.name);
    if let Some((p, sel)) = &sizing.at_point {
        t += &format!(
            "\nball screw `{}` at the model's [operating_point] (exact dynamics):\n  joint force {:.3} N, guide \
             friction (eq 30) {:.3} N, axial force F_sb {:.3} N\n  dwell angle (eq 31) {:.3}°, friction angle {:.4}°, \
             efficiency {:.4}\n  P_m/n_m (eq 32) {:.5e} kW·min/rev, driving moment M_m {:.4} N·m at {:.0} rpm\n",
            p.module,
            p.joint_force_n,
            p.friction_force_n,
            p.axial_force_n,
            p.dwell_angle_deg,
            p.friction_angle_deg,
            p.forward_efficiency,
            p.power_speed_ratio_kw_min_per_rev,
            p.driving_moment_nm,
            p.motor_speed_rpm
        );
        t += &format!("  torque safety factor {}\n", sel.limits.safety_factor);
        t += &choice_text(sel);
    }
    for d in &sizing.along_task {
        t += &format!(
            "\ndrive `{}` ({}) along the task: peak {:.4} N·m, RMS {:.4} N·m, peak {:.0} rpm, mean {:.0} rpm, \
             load inertia at the motor {:.3e} kg·m²\n",
            d.module,
            d.drive,
            d.duty.peak_torque_nm,
            d.duty.rms_torque_nm,
            d.duty.peak_speed_rpm(),
            d.duty.mean_speed_rpm(),
            d.duty.reflected_inertia_kg_m2
        );
        t += &choice_text(&d.selection);
        if let Some(s) = &d.screw {
            for (name, check) in s.all() {
                match check {
                    Ok(c) => t += &format!("    screw {name}: {c}\n"),
                    Err(e) => t += &format!("    screw {name}: {e}\n"),
                }
            }
        }
    }
    if sizing.at_point.is_none() && sizing.along_task.is_empty() {
        t += "\nnothing to size: give --task, or a ball-screw drive and an [operating_point] in the model\n";
    }
    t
}

/// `modyn size` of a vehicle as text: the wheel motor, and the joint's servos if the model has
/// a `[joint]` table.
pub fn wheel_motor_text(w: &WheelMotorSizing, joint: Option<&JointPitchSizing>) -> String {
    let press = match w.press {
        crate::sizing::wheel_motor::PressUsed::Model => "the model's press",
        crate::sizing::wheel_motor::PressUsed::LeastThatHolds => "the least press that holds (the model's slips)",
    };
    let mut t = format!(
        "wheel motor of `{}`, per motor (one turns {} wheels): {:.4} N·m RMS climbing a vertical pipe, {:.4} N·m \
         peak accelerating at {} m/s² ({:.4} N·m per wheel, {press}: {:.2} N per leg); no speed requirement \
         (none given)\n  torque safety factor {}\n",
        w.model,
        w.wheels_per_motor,
        w.motor_rms_torque_nm,
        w.motor_peak_torque_nm,
        w.acceleration_m_s2,
        w.wheel_torque_nm,
        w.press_force_per_leg_n,
        w.selection.limits.safety_factor
    );
    t += &choice_text(&w.selection);
    if let Some(j) = joint {
        t += &format!("\n{}\n", joint_sentence(j));
        t += &choice_text(&j.selection);
    }
    if !t.ends_with('\n') {
        t.push('\n');
    }
    t
}

/// The joint servos' load in one sentence, beside the paper's ~60 kg·cm.
pub fn joint_sentence(j: &JointPitchSizing) -> String {
    format!(
        "2-DoF joint servos ({} together): the {} module ({} kg, lever {} m) pitching {}° in {} s from level, \
         cantilevered from the joint: {:.4} N·m to hold it level, {:.4} N·m peak with the swing's inertia, so \
         {:.4} N·m = {:.1} kg·cm peak and {:.4} N·m RMS per servo; the paper's ~{} kg·cm per motor (section \
         2.3.3) is {:.1} % below modyn's",
        j.setup.servos,
        j.module,
        j.mass_kg,
        j.lever_m,
        j.setup.pitch_swing_deg,
        j.setup.pitch_move_s,
        j.static_torque_nm,
        j.peak_torque_nm,
        j.peak_torque_per_servo_nm,
        j.peak_torque_per_servo_kgcm,
        j.rms_torque_per_servo_nm,
        PAPER_PEAK_TORQUE_KGCM,
        100.0 * against_paper(j) / (1.0 + against_paper(j)),
    )
}

/// What does not fit on the vehicle, one line each: the wheel motor's and the joint servo's.
pub fn vehicle_shortfalls(w: &WheelMotorSizing, joint: Option<&JointPitchSizing>) -> Vec<String> {
    let mut out = w.shortfalls();
    if let Some(Err(e)) = joint.map(|j| j.selection.best()) {
        out.push(format!("joint servo: {e}"));
    }
    out
}

/// `modyn size --format json` of a vehicle.
pub fn wheel_motor_json(w: &WheelMotorSizing, joint: Option<&JointPitchSizing>) -> Value {
    json!({
        "model": w.model,
        "shortfalls": vehicle_shortfalls(w, joint),
        "wheels_per_motor": w.wheels_per_motor,
        "wheel_torque_nm": w.wheel_torque_nm,
        "motor_rms_torque_nm": w.motor_rms_torque_nm,
        "motor_peak_torque_nm": w.motor_peak_torque_nm,
        "acceleration_m_s2": w.acceleration_m_s2,
        "press_force_per_leg_n": w.press_force_per_leg_n,
        "press": w.press,
        "selected_motor": w.selection.best().ok().map(|c| c.motor.name.clone()),
        "selection": selection_json(&w.selection),
        "joint": joint.map(|j| json!({
            "module": j.module,
            "servos": j.setup.servos,
            "pitch_swing_deg": j.setup.pitch_swing_deg,
            "pitch_move_s": j.setup.pitch_move_s,
            "lever_m": j.lever_m,
            "inertia_about_joint_kg_m2": j.inertia_about_joint_kg_m2,
            "static_torque_nm": j.static_torque_nm,
            "peak_torque_nm": j.peak_torque_nm,
            "peak_torque_per_servo_nm": j.peak_torque_per_servo_nm,
            "peak_torque_per_servo_kgcm": j.peak_torque_per_servo_kgcm,
            "rms_torque_per_servo_nm": j.rms_torque_per_servo_nm,
            "peak_rate_rad_s": j.peak_rate_rad_s,
            "paper_peak_torque_per_servo_kgcm": PAPER_PEAK_TORQUE_KGCM,
            "selected_servo": j.selection.best().ok().map(|c| c.motor.name.clone()),
            "selection": selection_json(&j.selection),
        })),
    })
}

/// The paper's requirement (Table 1's M_m = 1.93 N·m at the chosen motor's 3000 rpm) with the
/// margin its choice implies: 3.5 / 1.93 = 1.81, taken as 1.8.
pub const PAPER_SAFETY_FACTOR: f64 = 1.8;

/// The paper's own requirement at its motor's speed.
fn paper_requirement() -> Requirements {
    let speed = 3000.0 * std::f64::consts::PI / 30.0;
    let m = paper000::PRINTED.driving_moment_nm;
    Requirements {
        peak_torque_nm: m,
        rms_torque_nm: m,
        peak_speed_rad_s: speed,
        mean_speed_rad_s: Some(speed),
        load_inertia_kg_m2: None,
    }
}

/// A torque–time figure against the motor's rated and peak torque, and the torque–speed path
/// over its limits, each as SVG and PNG; returns the SVGs' file names.
fn duty_figures(dir: &Path, d: &DriveDuty, motor: &Motor) -> Result<Vec<String>, ReportError> {
    let t: Vec<f64> = d.cycle.samples().iter().map(|s| s.t_s).collect();
    let torque: Vec<f64> = d.cycle.samples().iter().map(|s| s.torque_nm).collect();
    let rpm: Vec<f64> = d.cycle.samples().iter().map(|s| rad_s_to_rpm(s.speed_rad_s.abs())).collect();
    let abs_torque: Vec<f64> = torque.iter().map(|x| x.abs()).collect();
    let ends = [t[0], *t.last().expect("two samples")];
    let rated = motor.rated_torque_nm.map(|x| [x, x]);
    let peak = motor.peak_torque_nm.map(|x| [x, x]);
    let mut series = vec![Series { label: "motor torque", x: &t, y: &torque }];
    if let Some(r) = &rated {
        series.push(Series { label: "rated (continuous)", x: &ends, y: r });
    }
    if let Some(p) = &peak {
        series.push(Series { label: "peak", x: &ends, y: p });
    }
    let title = format!("{}: motor torque vs {}'s limits", d.module, motor.name);
    let time = Figure {
        panels: vec![Panel { title: &title, x_label: "time [s]", y_label: "torque [N·m]", series, equal_axes: false }],
        width_px: 900,
        panel_height_px: 380,
    };
    // the envelope: rated torque to rated speed, peak torque to the largest speed known
    let top_speed = motor.max_speed_rad_s.or(motor.rated_speed_rad_s).map(rad_s_to_rpm);
    let rated_env = match (motor.rated_torque_nm, motor.rated_speed_rad_s) {
        (Some(tq), Some(w)) => Some(([0.0, rad_s_to_rpm(w), rad_s_to_rpm(w)], [tq, tq, 0.0])),
        _ => None,
    };
    let peak_env = match (motor.peak_torque_nm, top_speed) {
        (Some(tq), Some(w)) => Some(([0.0, w, w], [tq, tq, 0.0])),
        _ => None,
    };
    let mut series = vec![Series { label: "operating points |T|(n)", x: &rpm, y: &abs_torque }];
    if let Some((x, y)) = &rated_env {
        series.push(Series { label: "continuous limit", x, y });
    }
    if let Some((x, y)) = &peak_env {
        series.push(Series { label: "peak limit", x, y });
    }
    let title2 = format!("{}: torque–speed points over {}'s limits", d.module, motor.name);
    let speed = Figure {
        panels: vec![Panel {
            title: &title2,
            x_label: "motor speed [rpm]",
            y_label: "|torque| [N·m]",
            series,
            equal_axes: false,
        }],
        width_px: 900,
        panel_height_px: 380,
    };
    let names = [format!("sizing-{}-torque.svg", d.module), format!("sizing-{}-torque-speed.svg", d.module)];
    write_svg_and_png(&dir.join(&names[0]), &time)?;
    write_svg_and_png(&dir.join(&names[1]), &speed)?;
    Ok(names.to_vec())
}

/// The report's sizing section for seed 000's arm (the model must carry the ball screw and the
/// operating point, as `models/trttr-demining.toml` does).
pub fn section(dir: &Path, chain: &Chain, catalogue: &Catalogue) -> Result<String, ReportError> {
    let sizing_err = |e: SizingError| ReportError::Task(e.to_string());
    let (path, _, text) = TASKS
        .iter()
        .find(|(_, model, _)| *model == "trttr-demining.toml")
        .ok_or_else(|| ReportError::Task("no shipped task for trttr-demining".into()))?;
    let task = crate::input::task::parse(&SourceFile::from_text(*path, *text), chain)?;
    let model = ChainModel::compile(chain);
    let run = inverse(&model, &task, DEFAULT_SAMPLE_DT_S).map_err(|e| ReportError::Task(e.to_string()))?;
    let limits = Limits::default();
    let sizing = size_chain(&model, Some(&run), catalogue, &limits).map_err(sizing_err)?;
    let Some((p, sel)) = &sizing.at_point else {
        return Err(ReportError::Task("the model has no ball screw or no [operating_point]".into()));
    };
    let paper = paper000::implications(&paper000::INPUTS, &[0.90, 0.95, 0.98], &[0.0, 0.5])
        .map_err(|e| ReportError::Task(e.to_string()))?;
    let printed = paper000::PRINTED;
    let mut md = String::from("## Seed 000: sizing the base ball-screw module (eqs 24-32, Table 1)\n\n");
    md += &format!(
        "Computed from the printed inputs (g = 9.8 m/s², μ = 0.02): F_f = {:.3} N (printed {}), dwell angle \
         {:.3}° (printed {}). The printed P_m/n_m = {:.5e} kW·min/rev and M_m = {} N·m do not follow from the \
         printed inputs: with the weights that eq 29 charges to the horizontal axis, eq 32 gives {:.3e} … {:.3e}; \
         without them {:.3e} … {:.3e} (η_r 0.90-0.98, v̇1 0-0.5 m/s). The printed ratio would need F_sb/η_r = \
         {:.1} N (docs/errata.md E000-4 … E000-7).\n\n",
        paper.friction_force_n,
        printed.friction_force_n,
        paper.dwell_angle_deg,
        printed.dwell_angle_deg,
        printed.power_speed_ratio_kw_min_per_rev,
        printed.driving_moment_nm,
        min_ratio(&paper, paper000::Weights::Included),
        max_ratio(&paper, paper000::Weights::Included),
        min_ratio(&paper, paper000::Weights::Excluded),
        max_ratio(&paper, paper000::Weights::Excluded),
        paper.implied_force_over_efficiency_n,
    );
    let rows = vec![
        vec!["F_f [N]".into(), format!("{}", printed.friction_force_n), format!("{:.3}", p.friction_force_n)],
        vec!["dwell angle [°]".into(), format!("{}", printed.dwell_angle_deg), format!("{:.3}", p.dwell_angle_deg)],
        vec![
            "P_m/n_m [kW·min/rev]".into(),
            format!("{:e}", printed.power_speed_ratio_kw_min_per_rev),
            format!("{:.4e}", p.power_speed_ratio_kw_min_per_rev),
        ],
        vec!["M_m [N·m]".into(), format!("{}", printed.driving_moment_nm), format!("{:.4}", p.driving_moment_nm)],
        vec!["motor speed [rpm]".into(), "3000 (the chosen motor)".into(), format!("{:.0}", p.motor_speed_rpm)],
    ];
    md += &format!(
        "modyn's figures for `{}` at its `[operating_point]` (section 4's, with v̇1 = 0.5 m/s assumed): the axial \
         force is the exact joint force {:.2} N plus the guides' friction (eq 30 with g = 9.81), no weights on the \
         horizontal axis.\n\n",
        chain.name, p.joint_force_n
    );
    md += &super::table::markdown(&["quantity", "paper (Table 1)", "modyn (exact model)"], &rows);
    let paper_sel = select(catalogue, &paper_requirement(), &Limits { safety_factor: PAPER_SAFETY_FACTOR, ..limits })
        .map_err(|e| ReportError::Task(e.to_string()))?;
    let verdict = |s: &Selection, name: &str| {
        let named = |list: &[crate::sizing::selection::Candidate]| list.iter().any(|c| c.motor.name.contains(name));
        if named(&s.feasible) {
            "acceptable"
        } else if named(&s.unchecked) {
            "not shown acceptable (a figure is missing from the catalogue)"
        } else {
            "not acceptable"
        }
    };
    md += &format!(
        "\n**Motor for the paper's requirement** (M_m = 1.93 N·m at 3000 rpm, safety factor {PAPER_SAFETY_FACTOR} \
         = the paper's 3.5 / 1.93): the Siemens 1FT6061 is {}; the catalogue's best choice is {}.\n\n",
        verdict(&paper_sel, "1FT6061"),
        paper_sel.best().map(|c| format!("`{}`", c.motor.name)).unwrap_or_else(|e| e.to_string())
    );
    md += &smaller_motor(catalogue, &paper_sel, &limits)?;
    md += &format!(
        "**Motor for modyn's requirement** at the operating point ({:.3} N·m at {:.0} rpm, safety factor {}): {}.\n\n",
        p.driving_moment_nm,
        p.motor_speed_rpm,
        limits.safety_factor,
        sel.best()
            .map(|c| format!("`{}` (lightest that passes every check)", c.motor.name))
            .unwrap_or_else(|e| e.to_string())
    );
    md += &base_force_figure(dir, chain, &run)?;
    md += "### Drives along `tasks/trttr-demining.toml`\n\n";
    let mut rows = Vec::new();
    let mut figures = String::new();
    for d in &sizing.along_task {
        let choice = d.selection.best().map(|c| c.motor).ok();
        rows.push(vec![
            format!("`{}` ({})", d.module, d.drive),
            format!("{:.3}", d.duty.peak_torque_nm),
            format!("{:.3}", d.duty.rms_torque_nm),
            format!("{:.0}", d.duty.peak_speed_rpm()),
            format!("{:.2e}", d.duty.reflected_inertia_kg_m2),
            choice.map_or_else(|| "none".into(), |m| format!("`{}`", m.name)),
        ]);
        if let Some(m) = choice {
            for f in duty_figures(dir, d, m)? {
                figures += &format!("![{f}]({f})\n\n");
            }
        }
    }
    md += &super::table::markdown(
        &["drive", "peak torque [N·m]", "RMS torque [N·m]", "peak speed [rpm]", "load inertia [kg·m²]", "motor"],
        &rows,
    );
    md.push('\n');
    md += &figures;
    Ok(md)
}

/// Which lighter motor than the paper's would also meet the paper's requirement: at its safety
/// factor if one does, else at the bare requirement (factor 1).
fn smaller_motor(catalogue: &Catalogue, paper_sel: &Selection, limits: &Limits) -> Result<String, ReportError> {
    let chosen = catalogue.motors.iter().find(|m| m.name.contains("1FT6061")).and_then(|m| m.mass_kg);
    let lighter = |s: &Selection| -> Option<String> {
        s.feasible
            .iter()
            .find(|c| matches!((c.motor.mass_kg, chosen), (Some(m), Some(c0)) if m < c0))
            .map(|c| format!("`{}` ({} kg)", c.motor.name, c.motor.mass_kg.unwrap_or(f64::NAN)))
    };
    if let Some(name) = lighter(paper_sel) {
        return Ok(format!("A lighter motor that also passes every check at that factor: {name}.\n\n"));
    }
    let bare = select(catalogue, &paper_requirement(), &Limits { safety_factor: 1.0, ..*limits })
        .map_err(|e| ReportError::Task(e.to_string()))?;
    Ok(match lighter(&bare) {
        Some(name) => format!(
            "No lighter catalogue motor passes every check at factor {PAPER_SAFETY_FACTOR}; at the bare 1.93 N·m \
             (factor 1) {name} would also do.\n\n"
        ),
        None => "No lighter catalogue motor meets the paper's requirement.\n\n".into(),
    })
}

/// The base screw's axial force along the task: the exact joint force plus the guides' friction,
/// beside eq 29's F_sb (eq 23's first row with the weights, plus F_f), as a plot.
fn base_force_figure(dir: &Path, chain: &Chain, run: &InverseRun) -> Result<String, ReportError> {
    let Some(exact) = screw_axial_force_along(chain, run, 0) else {
        return Ok(String::new());
    };
    let paper = crate::papers::seed000::eq29_along(chain, run);
    let figure = Figure {
        panels: vec![Panel {
            title: "base screw: axial force along the task, exact model vs eq 29",
            x_label: "time [s]",
            y_label: "axial force F_sb [N]",
            series: vec![
                Series { label: "exact: τ1 + F_f sign(v̇1)", x: &run.t_s, y: &exact },
                Series { label: "eq 29 as printed", x: &run.t_s, y: &paper },
            ],
            equal_axes: false,
        }],
        width_px: 900,
        panel_height_px: 380,
    };
    write_svg_and_png(&dir.join("sizing-base-force.svg"), &figure)?;
    let peak = |x: &[f64]| x.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    Ok(format!(
        "Along the task the exact axial force peaks at {:.1} N; eq 29 as printed asks for {:.1} N, almost all of it \
         the weights (Σ m g = {:.1} N) that a horizontal axis does not carry (E000-2).\n\n\
         ![sizing-base-force.svg](sizing-base-force.svg)\n\n",
        peak(&exact),
        peak(&paper),
        chain.total_mass_kg() * paper000::INPUTS.g_m_s2
    ))
}

fn ratios(p: &paper000::Implications, w: paper000::Weights) -> impl Iterator<Item = f64> + '_ {
    p.evaluations.iter().filter(move |e| e.weights == w).map(|e| e.power_speed_ratio_kw_min_per_rev)
}

fn min_ratio(p: &paper000::Implications, w: paper000::Weights) -> f64 {
    ratios(p, w).fold(f64::INFINITY, f64::min)
}

fn max_ratio(p: &paper000::Implications, w: paper000::Weights) -> f64 {
    ratios(p, w).fold(f64::NEG_INFINITY, f64::max)
}
