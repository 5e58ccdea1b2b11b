//! `modyn traction` end to end: its numbers are the library's, its tables cover 0…90°, and bad
//! models and flags are refused clearly with exit code 1.

mod common;

use common::{modyn, stderr, stdout, write};

use modyn::input::builtin;
use modyn::sizing::traction::{TractionRobot, traction_row};

const MODEL: &str = "models/articulated-inspection.toml";

fn json(args: &[&str]) -> serde_json::Value {
    let o = modyn(args);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Equal but for serde_json's parser, which without its `float_roundtrip` feature may read a
/// printed f64 back one or two ulps off.
fn same(got: f64, want: f64) -> bool {
    (got - want).abs() <= 4.0 * f64::EPSILON * want.abs()
}

#[test]
fn vertical_row_equals_the_librarys() {
    let doc = json(&["traction", MODEL, "--incline-deg", "90", "--format", "json"]);
    let v = builtin::articulated_inspection();
    let setup = v.traction.unwrap();
    let expect = traction_row(
        &TractionRobot::from_vehicle(&v),
        &setup.conditions(),
        &v.wall_press.unwrap(),
        setup.max_wheel_torque_nm(),
        90.0,
    )
    .unwrap();
    let row = doc["row"].as_object().unwrap();
    assert_eq!(row["incline_deg"].as_f64(), Some(90.0));
    let torque = row["min_press_wheel_torque_nm"].as_f64().unwrap();
    assert!(same(torque, expect.min_press_wheel_torque_nm.unwrap()), "{torque}");
    assert_eq!(doc["vertical_pipe"]["min_press_wheel_torque_nm"].as_f64(), Some(torque));
    // every field, including the ones that are null (the spring's press slips at 90°)
    let expect = serde_json::to_value(expect).unwrap();
    let expect = expect.as_object().unwrap();
    assert_eq!(row.len(), expect.len());
    for (key, want) in expect {
        let got = &row[key];
        match (got.as_f64(), want.as_f64()) {
            (Some(g), Some(w)) => assert!(same(g, w), "{key}: {g} vs {w}"),
            _ => assert_eq!(got, want, "{key}"),
        }
    }
    assert_eq!(doc["vertical_pipe"]["paper_wheel_torque_nm"].as_f64(), Some(2.0));
    assert!(doc["rows"].is_null());
    // the designed press holds the robot in a vertical pipe
    assert_eq!(doc["limited_by"], serde_json::Value::Null);
    assert_eq!(doc["steepest_incline_deg"].as_f64(), Some(90.0));
}

#[test]
fn flags_override_the_model() {
    let doc = json(&[
        "traction",
        MODEL,
        "--incline-deg",
        "30",
        "--friction",
        "0.8",
        "--rolling-resistance",
        "0.02",
        "--acceleration-m-s2",
        "0.5",
        "--driven",
        "base",
        "--max-motor-torque-nm",
        "3.0",
        "--wheels-per-motor",
        "2",
        "--format",
        "json",
    ]);
    let c = &doc["conditions"];
    assert_eq!(c["friction_coefficient"].as_f64(), Some(0.8));
    assert_eq!(c["rolling_resistance_coefficient"].as_f64(), Some(0.02));
    assert_eq!(c["acceleration_m_s2"].as_f64(), Some(0.5));
    assert_eq!(c["driven"].as_str(), Some("base"));
    assert_eq!(doc["max_wheel_torque_nm"].as_f64(), Some(1.5));
}

#[test]
fn table_has_rows_zero_to_ninety() {
    let doc = json(&["traction", MODEL, "--format", "json"]);
    let deg: Vec<f64> = doc["rows"].as_array().unwrap().iter().map(|r| r["incline_deg"].as_f64().unwrap()).collect();
    assert_eq!(deg, (0..=18).map(|k| f64::from(k) * 5.0).collect::<Vec<_>>());
    let doc = json(&["traction", MODEL, "--step-deg", "7", "--format", "json"]);
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 14);
    assert_eq!((rows[0]["incline_deg"].as_f64(), rows[13]["incline_deg"].as_f64()), (Some(0.0), Some(90.0)));
    // text: a header with units, one line per inclination, the limit and the paper's figure
    let o = modyn(&["traction", MODEL]);
    let out = stdout(&o);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.contains("γ [deg]") && out.contains("τ_min [N·m]"), "{out}");
    assert_eq!(out.lines().filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit())).count(), 19, "{out}");
    assert!(out.contains("Steepest climbable inclination") && out.contains("~2 N·m"), "{out}");
}

#[test]
fn bad_flags_are_refused_naming_the_flag() {
    for (args, needle) in [
        (&["--friction", "-0.5"][..], "--friction"),
        (&["--incline-deg", "91"], "--incline-deg"),
        (&["--rolling-resistance", "5"], "--rolling-resistance"),
        (&["--step-deg", "0"], "--step-deg"),
        (&["--step-deg", "1e-300"], "--step-deg"),
        (&["--driven", "front"], "--driven"),
    ] {
        let o = modyn(&[&["traction", MODEL][..], args].concat());
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
}

#[test]
fn bad_model_tables_are_refused_with_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let good = builtin::ARTICULATED_INSPECTION;
    let cases = [
        ("angle", "arm_angle_deg = 30.0", "arm_angle_deg = 95.0", "wall_press.arm_angle_deg"),
        (
            "stiffness",
            "spring_stiffness_n_per_m = 7889.0",
            "spring_stiffness_n_per_m = -1.0",
            "wall_press.spring_stiffness_n_per_m",
        ),
        ("mu", "friction_coefficient = 0.5", "friction_coefficient = -0.5", "traction.friction_coefficient"),
        ("driven", "driven = \"all\"", "driven = \"front\"", "traction.driven"),
        ("unknown", "[traction]", "[traction]\nfriction = 0.5", "traction.friction"),
        ("lead", "lead_screw_lead_m = 0.002", "lead_screw_lead_m = 0.0", "press_design.lead_screw_lead_m"),
    ];
    for (name, from, to, key) in cases {
        let text = good.replacen(from, to, 1);
        assert_ne!(text, good, "{name}");
        let path = write(dir.path(), &format!("{name}.toml"), &text);
        let o = modyn(&["traction", path.to_str().unwrap()]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        let line = text.lines().position(|l| l.starts_with(to.lines().last().unwrap())).unwrap() + 1;
        assert!(err.contains(&format!("{name}.toml:{line}:")), "{name}: no file:line in {err}");
        assert!(err.contains(&format!("`{key}`")), "{name}: no key in {err}");
    }
}

#[test]
fn missing_tables_and_chain_models_are_refused_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let good = builtin::ARTICULATED_INSPECTION;
    let cut = good.find("\n# Wall press").unwrap();
    let bare = write(dir.path(), "bare.toml", &good[..cut]);
    let o = modyn(&["traction", bare.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("bare.toml") && stderr(&o).contains("no `[wall_press]` table"), "{}", stderr(&o));
    // [wall_press] but no [traction]: an error, unless the flags give what the table would
    let traction_at = good.find("\n# Wheel-wall contact").unwrap();
    let press_only = write(dir.path(), "press.toml", &good[..traction_at]);
    let o = modyn(&["traction", press_only.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("no `[traction]` table") && stderr(&o).contains("--friction"), "{}", stderr(&o));
    let doc = json(&[
        "traction",
        press_only.to_str().unwrap(),
        "--friction",
        "0.5",
        "--rolling-resistance",
        "0.05",
        "--max-motor-torque-nm",
        "3.92",
        "--wheels-per-motor",
        "2",
        "--format",
        "json",
    ]);
    assert_eq!(doc["rows"], json(&["traction", MODEL, "--format", "json"])["rows"]);
    // a chain
    let o = modyn(&["traction", "models/pendulum.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("serial chain") && stderr(&o).contains("center-articulated"), "{}", stderr(&o));
}

/// `modyn design-press`: the shipped model's spring is the design for 390 … 410 mm (its file
/// says so: k and x at 400 mm agree with the design to the digits written), the design holds
/// with the margin in the largest pipe, an impossible margin exits 3 and a bad range names the
/// flag.
#[test]
fn design_press_designs_the_shipped_spring() {
    let doc = json(&["design-press", MODEL, "--pipe-diameter-mm", "390:410", "--format", "json"]);
    let v = builtin::articulated_inspection();
    let press = v.wall_press.unwrap();
    let k = doc["spring_stiffness_n_per_m"].as_f64().unwrap();
    let x = doc["design_pipe_compression_m"].as_f64().unwrap();
    assert!((k - press.spring_stiffness_n_per_m).abs() < 0.5, "{k}");
    assert!((x - press.spring_compression_m).abs() < 5e-5, "{x}");
    let points = doc["points"].as_array().unwrap();
    assert!((points.last().unwrap()["least_slip_margin"].as_f64().unwrap() - 1.3).abs() < 1e-9);
    assert_eq!(doc["press_motor"]["passes"].as_bool(), Some(true));
    let o = modyn(&["design-press", MODEL, "--pipe-diameter-mm", "390:410", "--margin", "5"]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("wheels take at most"), "{}", stderr(&o));
    let o = modyn(&["design-press", MODEL, "--pipe-diameter-mm", "410"]);
    assert_ne!(o.status.code(), Some(0));
    assert!(stderr(&o).contains("expected MIN:MAX"), "{}", stderr(&o));
    let o = modyn(&["design-press", "models/pendulum.toml", "--pipe-diameter-mm", "390:410"]);
    assert!(stderr(&o).contains("serial chain"), "{}", stderr(&o));
}
