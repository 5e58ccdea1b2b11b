//! Wheel traction and wall press of seed 001's robot in an inclined pipe (section 3.3, eqs
//! 28-32): the tables, plot and summary lines that `modyn traction` and the report share, and the
//! report's section.

use std::path::Path;

use super::plot::{Figure, Panel, PlotError, Series, write_svg_and_png};
use super::table::{csv, fmt, markdown};
use super::vehicle::ReportError;
use crate::model::Vehicle;
use crate::papers::seed001::{PAPER_001_WHEEL_TORQUE_NM, paper_001_vertical_pipe};
use crate::sizing::catalogue::Catalogue;
use crate::sizing::selection::Limits;
use crate::sizing::traction::{InclineLimit, Limit, TractionInputs, TractionRow, TractionTable};

fn limit_words(limit: Limit) -> &'static str {
    match limit {
        Limit::Slip => "the wheels slip (every driven wheel at its friction limit μ N: more press or grip helps)",
        Limit::Torque => "the motors' torque (every driven wheel at τ_max: stronger motors help)",
        Limit::SlipAndTorque => "slip on some wheels and the motors' torque on the others",
    }
}

/// One sentence: the steepest inclination the spring's press and the motors climb, and what
/// limits it.
pub fn steepest_sentence(table: &TractionTable) -> String {
    let press = format!(
        "with the spring's press F_n = c k x = {} N per leg (c = {}) and τ_max = {} N·m per driven wheel",
        fmt(table.wall_press.press_force_n()),
        fmt(table.mechanism_constant),
        table.max_wheel_torque_nm
    );
    match table.incline_limit {
        InclineLimit::UpToVertical => format!("Steepest climbable inclination: 90° (vertical), {press}."),
        InclineLimit::UpTo { incline_rad, limited_by } => format!(
            "Steepest climbable inclination: {:.2}°, {press}; beyond it the limit is {}.",
            incline_rad.to_degrees(),
            limit_words(limited_by)
        ),
        InclineLimit::NotEvenHorizontal { limited_by } => {
            format!("Not even a horizontal pipe is climbable {press}: the limit is {}.", limit_words(limited_by))
        }
    }
}

/// modyn's vertical-pipe torque per wheel for this model beside the paper's ~2 N·m (section
/// 2.3.1) and modyn's figure for the paper's robot (docs/errata.md E001-13). `vertical` is the
/// 90° row.
pub fn vertical_pipe_sentences(vertical: &TractionRow) -> String {
    let paper = paper_001_vertical_pipe();
    let this = match (vertical.min_press_force_per_leg_n, vertical.min_press_wheel_torque_nm) {
        (Some(f), Some(t)) => format!(
            "Vertical pipe (γ = 90°), at the least press that holds the robot ({} N per leg): {} N·m per driven \
             wheel for this model and these conditions (a motor turning several wheels carries their sum: \
             `modyn size`).",
            fmt(f),
            fmt(t)
        ),
        _ => "Vertical pipe (γ = 90°): no press holds the robot with these conditions (μ too low against C_rr)."
            .to_string(),
    };
    format!(
        "{this} The paper (section 2.3.1): ~{} N·m, per wheel, motor or in total unsaid. modyn for the paper's \
         robot ({} kg with the wheels counted apart, μ = {}, C_rr = {}, a = 0, all wheels driven; all assumed, \
         docs/errata.md E001-13): {} N·m per wheel, the paper's figure being {:.2} times that.",
        paper.paper_wheel_torque_nm,
        fmt(paper.robot.mass_kg()),
        paper.conditions.friction_coefficient,
        paper.conditions.rolling_resistance_coefficient,
        fmt(paper.all_driven.wheel_torque_nm),
        paper.paper_over_modyn,
    )
}

/// Column headings of [`row_cells`], units in brackets.
pub const HEADER: [&str; 12] = [
    "γ [deg]",
    "F_n,min [N]",
    "x_min [m]",
    "τ_min [N·m]",
    "F_n [N]",
    "N_least [N]",
    "F_req [N]",
    "μΣN [N]",
    "slip margin [1]",
    "τ [N·m]",
    "τ margin [1]",
    "climbs",
];

/// What the columns of [`HEADER`] mean.
pub const LEGEND: &str = "F_n,min: least press force per leg that avoids slip; x_min: the spring compression giving \
     it; τ_min: torque per driven wheel at that press. With the spring's press F_n = c k x: N_least, the least \
     wheel normal force (0: upper wheels lifted); F_req, the required traction m g sin γ + C_rr ΣN + m a; μΣN, \
     the friction the driven wheels can give; slip margin = μΣN / F_req (≥ 1: no slip); τ, torque per driven \
     wheel; τ margin = τ_max / τ; climbs: no slip and τ ≤ τ_max. — : none (no press avoids slip, or the wheels slip).";

/// One row as table cells (see [`HEADER`]).
pub fn row_cells(row: &TractionRow) -> Vec<String> {
    let opt = |x: Option<f64>| x.map_or_else(|| "—".to_string(), fmt);
    let ratio = |x: f64| if x.is_finite() { fmt(x) } else { "∞".to_string() };
    vec![
        row.incline_deg.to_string(),
        opt(row.min_press_force_per_leg_n),
        opt(row.min_spring_compression_m),
        opt(row.min_press_wheel_torque_nm),
        fmt(row.press_force_per_leg_n),
        fmt(row.least_wheel_normal_n),
        fmt(row.required_traction_n),
        fmt(row.available_friction_n),
        ratio(row.slip_margin),
        opt(row.wheel_torque_nm),
        row.torque_margin.map_or_else(|| "—".to_string(), ratio),
        if row.climbs { "yes" } else { "no" }.to_string(),
    ]
}

/// Columns of [`table_csv`]: the [`TractionRow`] fields, `climbs` as 1 or 0.
pub const CSV_COLUMNS: [&str; 17] = [
    "incline_deg",
    "min_press_force_per_leg_n",
    "min_spring_compression_m",
    "min_press_least_wheel_normal_n",
    "min_press_most_wheel_normal_n",
    "min_press_required_traction_n",
    "min_press_wheel_torque_nm",
    "press_force_per_leg_n",
    "least_wheel_normal_n",
    "most_wheel_normal_n",
    "rolling_resistance_n",
    "required_traction_n",
    "available_friction_n",
    "slip_margin",
    "wheel_torque_nm",
    "torque_margin",
    "climbs",
];

/// The table as CSV ([`CSV_COLUMNS`]); an empty field is a missing value (no press avoids slip,
/// the wheels slip, or an infinite margin).
pub fn table_csv(table: &TractionTable) -> String {
    let finite = |x: f64| Some(x).filter(|x| x.is_finite());
    csv(
        &CSV_COLUMNS,
        table.rows.iter().map(|r| {
            [
                Some(r.incline_deg),
                r.min_press_force_per_leg_n,
                r.min_spring_compression_m,
                r.min_press_least_wheel_normal_n,
                r.min_press_most_wheel_normal_n,
                r.min_press_required_traction_n,
                r.min_press_wheel_torque_nm,
                Some(r.press_force_per_leg_n),
                Some(r.least_wheel_normal_n),
                Some(r.most_wheel_normal_n),
                Some(r.rolling_resistance_n),
                Some(r.required_traction_n),
                Some(r.available_friction_n),
                finite(r.slip_margin),
                r.wheel_torque_nm,
                r.torque_margin.and_then(finite),
                Some(if r.climbs { 1.0 } else { 0.0 }),
            ]
        }),
    )
}

/// Abscissae and ordinates of a line.
type Points = (Vec<f64>, Vec<f64>);

/// (γ, value) of the rows where `pick` gives a value.
fn points(table: &TractionTable, pick: fn(&TractionRow) -> Option<f64>) -> Points {
    table.rows.iter().filter_map(|r| pick(r).map(|v| (r.incline_deg, v))).unzip()
}

/// The non-empty ones of `list` as plot series.
fn series<'a>(list: &[(&'a str, &'a Points)]) -> Vec<Series<'a>> {
    list.iter()
        .filter(|(_, (x, _))| !x.is_empty())
        .map(|&(label, (x, y))| Series { label, x: x.as_slice(), y: y.as_slice() })
        .collect()
}

/// Writes the plot to the SVG `path` and its PNG beside it: least press force per leg and the
/// spring's press, torque per driven wheel (at the least press and with the spring's press) and
/// the motor limit, against γ.
pub fn write_plot(path: &Path, table: &TractionTable) -> Result<(), PlotError> {
    let min_press = points(table, |r| r.min_press_force_per_leg_n);
    let spring_press = points(table, |r| Some(r.press_force_per_leg_n));
    let min_torque = points(table, |r| r.min_press_wheel_torque_nm);
    let torque = points(table, |r| r.wheel_torque_nm);
    let motor = (vec![0.0, 90.0], vec![table.max_wheel_torque_nm; 2]);
    let gamma = "pipe inclination γ [deg]";
    let figure = Figure {
        panels: vec![
            Panel {
                title: "press force per leg: least that avoids slip, and the spring's c k x",
                x_label: gamma,
                y_label: "force per leg [N]",
                series: series(&[("least press F_n,min", &min_press), ("spring press c k x", &spring_press)]),
                equal_axes: false,
            },
            Panel {
                title: "torque per driven wheel, and the motor's limit",
                x_label: gamma,
                y_label: "torque per wheel [N·m]",
                series: series(&[
                    ("at the least press", &min_torque),
                    ("with the spring's press", &torque),
                    ("motor limit τ_max", &motor),
                ]),
                equal_axes: false,
            },
        ],
        width_px: 900,
        panel_height_px: 360,
    };
    write_svg_and_png(path, &figure).map(|_| ())
}

/// Degrees between the points of the report's plot.
const PLOT_STEP_DEG: f64 = 1.0;

/// Degrees between the rows of the report's Markdown table.
const MARKDOWN_STEP_DEG: f64 = 15.0;

/// Writes `traction.csv` (γ = 0..90° every 5°), `traction.svg` and `traction.png` into `dir` and
/// returns the Markdown section. A vehicle without `[wall_press]` or `[traction]` gets a short note
/// instead.
pub fn section(dir: &Path, vehicle: &Vehicle) -> Result<String, ReportError> {
    let mut md = String::from("## Seed 001: wheel traction and wall press in an inclined pipe (section 3.3)\n\n");
    let Some(inputs) = TractionInputs::from_vehicle(vehicle) else {
        md += &format!(
            "Model `{}` lacks a `[wall_press]` or a `[traction]` table: nothing to compute.\n\n",
            vehicle.name
        );
        return Ok(md);
    };
    let table = inputs.table(5.0)?;
    crate::io::write_atomic(&dir.join("traction.csv"), table_csv(&table).as_bytes())?;
    // the plot every degree: the least press jumps where the upper wheels must start to grip
    write_plot(&dir.join("traction.svg"), &inputs.table(PLOT_STEP_DEG)?)?;
    let (c, p) = (&table.conditions, &table.wall_press);
    md += &format!(
        "Model `{}`: m = {} kg (m_b = {} kg, m_t = {} kg, wheels included), r = {} m, {} wheels per module \
         (two legs, upper and lower). Assumed (the model's `[traction]`): μ = {}, C_rr = {}, a = {} m/s², \
         driven: {}, τ_max = {} N·m per driven wheel (the 40 kg·cm Waveshare servo of section 2.3.1 over the {} \
         wheels it turns). Wall press \
         (the model's `[wall_press]`: assumed geometry, the paper gives none; k and x designed by `modyn design-press`, below): k = {} N/m, x = {} m, \
         L1 = {} m, L2 = {} m, α = {:.4}°, β = {:.4}°, μ_s = {}; c = {} (modyn's, normal to the wall; the paper's c \
         lacks 1/cos α). Each module carries its own weight; the press holds it between its legs. The model, its \
         assumptions and the paper's problems: `src/sizing/traction.rs` and docs/errata.md, E001-10 … E001-13.\n\n",
        vehicle.name,
        table.robot.mass_kg(),
        table.robot.base_mass_kg,
        table.robot.trailer_mass_kg,
        table.robot.wheel_radius_m,
        table.robot.wheels_per_module,
        c.friction_coefficient,
        c.rolling_resistance_coefficient,
        c.acceleration_m_s2,
        c.driven.name(),
        table.max_wheel_torque_nm,
        inputs.wheels_per_motor,
        p.spring_stiffness_n_per_m,
        p.spring_compression_m,
        p.pivot_to_rod_joint_m,
        p.rod_joint_to_wheel_m,
        p.arm_angle_rad.to_degrees(),
        p.rod_angle_rad.to_degrees(),
        p.slider_friction_coefficient,
        fmt(table.mechanism_constant),
    );
    let rows: Vec<Vec<String>> =
        table.rows.iter().filter(|r| (r.incline_deg / MARKDOWN_STEP_DEG).fract() == 0.0).map(row_cells).collect();
    md += &markdown(&HEADER, &rows);
    md += &format!("\n{LEGEND}\n\n{}\n\n", steepest_sentence(&table));
    let vertical = table.rows.last().expect("the table ends at 90°");
    md += &format!("{}\n\n", vertical_pipe_sentences(vertical));
    let catalogue = crate::input::builtin::catalogue();
    if vertical.min_press_wheel_torque_nm.is_some() {
        md += &wheel_motor_sentence(vehicle, &catalogue)?;
    }

    md += "![traction.svg](traction.svg)\n\nEvery 5°: [traction.csv](traction.csv).\n\n";
    Ok(md)
}

/// The report's sentence on the wheel motor for a vertical climb, per motor, with the default
/// limits, and how the paper's own servo fares.
fn wheel_motor_sentence(vehicle: &Vehicle, catalogue: &Catalogue) -> Result<String, ReportError> {
    let limits = Limits::default();
    let w = crate::sizing::wheel_motor::size_wheel_motor(vehicle, catalogue, &limits)
        .map_err(|e| ReportError::Task(e.to_string()))?;
    let sel = &w.selection;
    let best = match sel.best() {
        Ok(c) => format!("the lightest that passes every check is `{}`", c.motor.name),
        Err(no) => no.to_string(),
    };
    let paper = sel
        .feasible
        .iter()
        .chain(&sel.unchecked)
        .chain(&sel.rejected)
        .find(|c| c.motor.name.contains("40 kg"))
        .map(|c| format!("; the paper's Waveshare 40 kg·cm servo: {:?}", c.fit()))
        .unwrap_or_default();
    Ok(format!(
        "**Wheel motor** for a vertical climb, per motor (one turns {} wheels): {:.3} N·m RMS, {:.3} N·m peak \
         ({:.3} N·m per wheel, with {} press of {:.2} N per leg; safety factor {}; no speed requirement, as the \
         paper gives no design speed): {best}{paper}.\n\n",
        w.wheels_per_motor,
        w.motor_rms_torque_nm,
        w.motor_peak_torque_nm,
        w.wheel_torque_nm,
        match w.press {
            crate::sizing::wheel_motor::PressUsed::Model => "the model's",
            crate::sizing::wheel_motor::PressUsed::LeastThatHolds => "the least",
        },
        w.press_force_per_leg_n,
        limits.safety_factor
    ))
}

/// `modyn traction` as JSON: the table (or the one row at `row`'s inclination), the steepest
/// inclination and the vertical pipe beside the paper's figure.
pub fn verb_json(vehicle: &Vehicle, table: &TractionTable, row: Option<&TractionRow>) -> serde_json::Value {
    let vertical = table.rows.last().expect("the table ends at 90°");
    let mut doc = serde_json::to_value(table).expect("a table serializes");
    let obj = doc.as_object_mut().expect("a struct serializes to an object");
    if let Some(row) = row {
        obj.remove("rows");
        obj.remove("step_deg");
        obj.insert("row".into(), serde_json::to_value(row).expect("a row serializes"));
    }
    obj.insert("model".into(), vehicle.name.clone().into());
    obj.insert("steepest_incline_deg".into(), serde_json::json!(table.incline_limit.steepest_deg()));
    obj.insert("limited_by".into(), serde_json::to_value(table.incline_limit.limited_by()).expect("serializes"));
    obj.insert(
        "vertical_pipe".into(),
        serde_json::json!({
            "min_press_force_per_leg_n": vertical.min_press_force_per_leg_n,
            "min_press_wheel_torque_nm": vertical.min_press_wheel_torque_nm,
            "paper_wheel_torque_nm": PAPER_001_WHEEL_TORQUE_NM,
            "paper_robot_modyn_wheel_torque_nm": paper_001_vertical_pipe().all_driven.wheel_torque_nm,
        }),
    );
    doc
}

/// `modyn traction` as text: the inputs, the table (or the one row), the legend, the steepest
/// inclination and the vertical pipe.
pub fn verb_text(vehicle: &Vehicle, table: &TractionTable, row: Option<&TractionRow>) -> String {
    let (r, c, p) = (&table.robot, &table.conditions, &table.wall_press);
    let vertical = table.rows.last().expect("the table ends at 90°");
    let mut text = format!(
        "model `{}`: wheel traction in a pipe inclined at γ (seed 001, section 3.3)\n\
         m = {} kg (m_b = {} kg, m_t = {} kg), r = {} m, {} wheels per module on two legs\n\
         μ = {}, C_rr = {}, a = {} m/s², driven: {}, τ_max = {} N·m per driven wheel\n\
         wall press per leg: F_n = c k x = {} N, c = {} (k = {} N/m, x = {} m)\n\n",
        vehicle.name,
        r.mass_kg(),
        r.base_mass_kg,
        r.trailer_mass_kg,
        r.wheel_radius_m,
        r.wheels_per_module,
        c.friction_coefficient,
        c.rolling_resistance_coefficient,
        c.acceleration_m_s2,
        c.driven.name(),
        table.max_wheel_torque_nm,
        fmt(p.press_force_n()),
        fmt(table.mechanism_constant),
        p.spring_stiffness_n_per_m,
        p.spring_compression_m,
    );
    let rows: Vec<Vec<String>> = match row {
        Some(row) => vec![row_cells(row)],
        None => table.rows.iter().map(row_cells).collect(),
    };
    text += &super::table::text_table(&HEADER, &rows);
    text += &format!("\n{LEGEND}\n\n{}\n\n{}\n", steepest_sentence(table), vertical_pipe_sentences(vertical));
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::builtin;

    #[test]
    fn section_writes_the_csv_and_plot_and_names_the_limit() {
        let dir = tempfile::tempdir().unwrap();
        let v = builtin::articulated_inspection();
        let md = section(dir.path(), &v).unwrap();
        let csv = std::fs::read_to_string(dir.path().join("traction.csv")).unwrap();
        assert_eq!(csv.lines().count(), 1 + 19, "header and γ = 0, 5, …, 90");
        assert!(csv.starts_with("incline_deg,min_press_force_per_leg_n,"));
        assert!(dir.path().join("traction.svg").is_file() && dir.path().join("traction.png").is_file());
        assert_eq!(md.matches("\n| ").count(), 1 + 7, "the header and γ = 0, 15, …, 90");
        assert!(md.contains("Steepest climbable inclination") && md.contains("E001-13"), "{md}");
        let table = TractionInputs::from_vehicle(&v).unwrap().table(5.0).unwrap();
        let t = table.rows.last().unwrap().min_press_wheel_torque_nm.unwrap();
        assert!(md.contains(&format!("{} N·m per driven wheel for this model", fmt(t))), "{md}");
    }

    #[test]
    fn vehicle_without_the_tables_gets_a_note() {
        let dir = tempfile::tempdir().unwrap();
        let v = Vehicle { traction: None, ..builtin::articulated_inspection() };
        let md = section(dir.path(), &v).unwrap();
        assert!(md.contains("lacks a `[wall_press]` or a `[traction]` table"));
        assert!(!dir.path().join("traction.csv").exists());
    }
}
