//! The designed wall press for people: the text of `modyn design-press` (its JSON is the
//! design's serde form, [`crate::design::press::PressDesign`]).

use super::table::{fmt, text_table};
use crate::design::press::PressDesign;

/// `modyn design-press` as text: the design, the lead screw and its motor, and the margins
/// across the diameters.
pub fn press_text(d: &PressDesign) -> String {
    let r = &d.request;
    let mut t = format!(
        "wall press of `{}` for pipes of {} … {} mm at {}° … {}°, μ ≥ {}, margin {} ({}× friction to spare, wheels \
         below 1/{} of their limit)\n\n",
        d.model,
        fmt(r.pipe_diameter_m[0] * 1e3),
        fmt(r.pipe_diameter_m[1] * 1e3),
        r.incline_deg[0],
        r.incline_deg[1],
        r.friction_coefficient,
        r.margin,
        1.0 + r.margin,
        1.0 + r.margin
    );
    let mut line = |label: &str, value: String| t += &format!("  {label:<40} {value}\n");
    line("spring stiffness k", format!("{} N/m", fmt(d.spring_stiffness_n_per_m)));
    line(
        &format!("preload: x at {} mm", fmt(r.pipe_diameter_m[1] * 1e3)),
        format!("{} m", fmt(d.preload_compression_m)),
    );
    line(
        &format!("x at the model's {} mm", fmt(d.design_pipe_diameter_mm)),
        format!("{} m ([wall_press] spring_compression_m)", fmt(d.design_pipe_compression_m)),
    );
    line("press per leg that holds (largest pipe)", format!("{} N", fmt(d.hold_press_per_leg_n)));
    line("press per leg the wheels take", format!("{} N (where the press peaks)", fmt(d.cap_press_per_leg_n)));
    line("lead-screw travel", format!("{} m (spring free at the smallest pipe → preload)", fmt(d.lead_screw_travel_m)));
    line("lead-screw force, torque", format!("{} N, {} N·m", fmt(d.lead_screw_force_n), fmt(d.lead_screw_torque_nm)));
    if let Some(m) = &d.press_motor {
        line(
            "press motor",
            format!(
                "{} N·m available, utilisation {:.1} %: {}",
                fmt(m.available_nm),
                m.utilisation_percent,
                if m.passes { "Pass" } else { "Fail" }
            ),
        );
    }
    let rows: Vec<Vec<String>> = d
        .points
        .iter()
        .map(|p| {
            vec![
                fmt(p.pipe_diameter_mm),
                format!("{:.2}", p.arm_angle_deg),
                format!("{:.2}", p.rod_angle_deg),
                fmt(p.mechanism_constant),
                fmt(p.spring_compression_m),
                fmt(p.press_force_per_leg_n),
                format!("{} at {}°", fmt(p.least_slip_margin), p.least_slip_margin_incline_deg),
                fmt(p.most_wheel_normal_n),
                format!("{:.1}", p.normal_force_utilisation_percent),
            ]
        })
        .collect();
    t += "\n";
    t += &text_table(
        &["D [mm]", "α [°]", "β [°]", "c", "x [m]", "F [N/leg]", "least slip margin", "most N [N]", "N use [%]"],
        &rows,
    );
    t
}

/// The pipes the report designs the shipped press for: the paper's 400 mm test pipe (section
/// 5.3) with ±10 mm of tolerance and weld beads — the range the shipped model's spring is
/// designed for (its file says so).
pub const REPORT_PIPE_DIAMETER_MM: [f64; 2] = [390.0, 410.0];

/// The report's in-pipe section: the wall press designed across the diameters (`press.svg`) and
/// the 2-DoF joint's pitch torque per servo beside the paper's ~60 kg·cm (`joint.svg`).
pub fn section(dir: &std::path::Path, vehicle: &crate::model::Vehicle) -> Result<String, super::vehicle::ReportError> {
    use super::plot::{Figure, Panel, Series, write_svg_and_png};
    use super::vehicle::ReportError;
    use crate::design::press::{PressRequest, design_press};
    let mut md = String::from("## In the pipe: the wall press and the joint (seed 001, sections 2.3, 3.3)\n\n");
    let Some(traction) = vehicle.traction else { return Ok(String::new()) };
    let request = PressRequest {
        pipe_diameter_m: REPORT_PIPE_DIAMETER_MM.map(|d| d * 1e-3),
        incline_deg: [0.0, 90.0],
        friction_coefficient: traction.friction_coefficient,
        margin: 0.3,
    };
    let d = design_press(vehicle, &request).map_err(|e| ReportError::Task(e.to_string()))?;
    md += &format!(
        "`modyn design-press models/{}.toml --pipe-diameter-mm {}:{}` (0–90°, μ = {}, margin 0.3): k = {} N/m, \
         x = {} m at {} mm (the shipped model's values), press per leg {} … {} N; lead screw travel {} m, force {} \
         N, torque {} N·m{}.\n\n```text\n{}```\n\n![press.svg](press.svg)\n\n",
        vehicle.name,
        REPORT_PIPE_DIAMETER_MM[0],
        REPORT_PIPE_DIAMETER_MM[1],
        request.friction_coefficient,
        fmt(d.spring_stiffness_n_per_m),
        fmt(d.design_pipe_compression_m),
        fmt(d.design_pipe_diameter_mm),
        fmt(d.points.iter().map(|p| p.press_force_per_leg_n).fold(f64::INFINITY, f64::min)),
        fmt(d.points.iter().map(|p| p.press_force_per_leg_n).fold(0.0, f64::max)),
        fmt(d.lead_screw_travel_m),
        fmt(d.lead_screw_force_n),
        fmt(d.lead_screw_torque_nm),
        d.press_motor
            .map(|m| format!(", {:.1} % of the 140 kg·cm press motor", m.utilisation_percent))
            .unwrap_or_default(),
        press_text(&d)
    );
    let diameter: Vec<f64> = d.points.iter().map(|p| p.pipe_diameter_mm).collect();
    let pick = |f: fn(&crate::design::press::PressPoint) -> f64| d.points.iter().map(f).collect::<Vec<f64>>();
    let (force, margin, wheel) =
        (pick(|p| p.press_force_per_leg_n), pick(|p| p.least_slip_margin), pick(|p| p.most_wheel_normal_n));
    let ends = vec![diameter[0], diameter[diameter.len() - 1]];
    let (hold, cap) = (vec![d.hold_press_per_leg_n; 2], vec![d.cap_press_per_leg_n; 2]);
    let (needed, limit) =
        (vec![1.0 + request.margin; 2], vec![vehicle.press_design.map_or(0.0, |p| p.max_normal_force_per_wheel_n); 2]);
    let x_label = "pipe inner diameter D [mm]";
    let figure = Figure {
        panels: vec![
            Panel {
                title: "press force per leg c k x across the pipes, with what holding needs and the wheels take",
                x_label,
                y_label: "force per leg [N]",
                series: vec![
                    Series { label: "press c k x", x: &diameter, y: &force },
                    Series { label: "least that holds (margin)", x: &ends, y: &hold },
                    Series { label: "most wheels take (margin)", x: &ends, y: &cap },
                ],
                equal_axes: false,
            },
            Panel {
                title: "least slip margin over 0-90° (available friction / required traction)",
                x_label,
                y_label: "slip margin [1]",
                series: vec![
                    Series { label: "least slip margin", x: &diameter, y: &margin },
                    Series { label: "1 + m", x: &ends, y: &needed },
                ],
                equal_axes: false,
            },
            Panel {
                title: "largest wheel normal force over 0-90°, and the wheel's limit",
                x_label,
                y_label: "normal force [N]",
                series: vec![
                    Series { label: "largest wheel force", x: &diameter, y: &wheel },
                    Series { label: "wheel limit", x: &ends, y: &limit },
                ],
                equal_axes: false,
            },
        ],
        width_px: 900,
        panel_height_px: 300,
    };
    write_svg_and_png(&dir.join("press.svg"), &figure)?;
    let catalogue = crate::input::builtin::catalogue();
    let limits = crate::sizing::selection::Limits::default();
    if let Some(j) = crate::sizing::joint_pitch::size_joint_pitch(vehicle, &catalogue, &limits)
        .map_err(|e| ReportError::Task(e.to_string()))?
    {
        let choice = match j.selection.best() {
            Ok(c) => format!("the lightest servo that passes every check is `{}`", c.motor.name),
            Err(no) => no.to_string(),
        };
        md += &format!(
            "**Joint servos.** {}. From the catalogue: {choice}. docs/errata.md E001-16.\n\n![joint.svg](joint.svg)\n\n",
            super::sizing::joint_sentence(&j)
        );
        let along = crate::sizing::joint_pitch::pitch_torque_along(vehicle, &j.setup, j.module);
        let n = f64::from(j.setup.servos);
        let t: Vec<f64> = along.iter().map(|a| a.0).collect();
        let per_servo: Vec<f64> = along.iter().map(|a| a.1 / n / crate::sizing::joint_pitch::KGCM_NM).collect();
        let ends = vec![0.0, j.setup.pitch_move_s];
        let paper = vec![crate::sizing::joint_pitch::PAPER_PEAK_TORQUE_KGCM; 2];
        let level = vec![j.static_torque_nm / n / crate::sizing::joint_pitch::KGCM_NM; 2];
        let figure = Figure {
            panels: vec![Panel {
                title: "pitch torque per joint servo along the swing, beside the paper's ~60 kg·cm",
                x_label: "time [s]",
                y_label: "torque per servo [kg·cm]",
                series: vec![
                    Series { label: "modyn", x: &t, y: &per_servo },
                    Series { label: "m g d (level)", x: &ends, y: &level },
                    Series { label: "paper (~60)", x: &ends, y: &paper },
                ],
                equal_axes: false,
            }],
            width_px: 900,
            panel_height_px: 360,
        };
        write_svg_and_png(&dir.join("joint.svg"), &figure)?;
    }
    Ok(md)
}
