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
