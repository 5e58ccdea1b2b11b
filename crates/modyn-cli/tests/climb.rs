//! `modyn simulate` on a climb scenario (a `[pipe]` table): the documented CSV columns and JSON
//! keys, `--out` all or nothing, and a bad key named with its file and line (exit 1).

mod common;

use common::{modyn, text, write};

const MODEL: &str = "models/articulated-inspection.toml";
const SCENARIO: &str = "scenarios/climb-vertical-feedback.toml";

#[test]
fn climb_csv_has_exactly_the_documented_columns() {
    let o = modyn(&["simulate", MODEL, "--scenario", SCENARIO, "--sample-dt-s", "0.5"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,position_m,speed_m_s,wheel_speed_rad_s,slip_velocity_m_s,normal_force_n,wheel_torque_nm,\
         press_actuator_m,electrical_power_w,energy_j"
    );
    assert_eq!(lines.count(), 41);
    assert!(err.contains("force-feedback controller") && err.contains("energy audit"), "{err}");
}

#[test]
fn check_validates_a_climb_scenario() {
    let o = modyn(&["check", MODEL, "--scenario", "scenarios/climb-wet-fixed.toml"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(out.contains("climb scenario `climb-wet-fixed`, 20 s"), "{out}");
}

#[test]
fn climb_json_leads_with_the_summary_and_the_audit() {
    let o = modyn(&["simulate", MODEL, "--scenario", SCENARIO, "--format", "json", "--sample-dt-s", "1"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in ["climbed_m", "slip_distance_m", "energy_per_metre_j_m", "peak_normal_force_n", "peak_wheel_torque_nm"] {
        assert!(doc[key].as_f64().is_some_and(|x| x > 0.0), "{key}: {}", doc[key]);
    }
    let audit = &doc["energy_audit"];
    for key in
        ["motor_work_j", "press_work_j", "kinetic_j", "gravity_j", "spring_j", "slip_j", "rolling_j", "damping_j"]
    {
        assert!(audit[key].is_number(), "{key}");
    }
    assert!(audit["max_relative_residual"].as_f64().unwrap() < 1e-6);
    assert_eq!(doc["series"]["t_s"].as_array().unwrap().len(), 21);
    assert_eq!(doc["scenario"]["controller"]["kind"], "force-feedback");
    assert_eq!(doc["scenario"]["controller"]["assumed_friction"], 0.5);
}

#[test]
fn climb_out_is_all_or_nothing_and_bad_input_names_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let o = modyn(&["simulate", MODEL, "--scenario", "scenarios/climb-wet-fixed.toml", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o).1);
    assert!(out.join("climb-wet-fixed.csv").is_file());
    assert!(text(&o).0.contains("climb-wet-fixed.csv"));
    // a directory where the CSV would go: refused, nothing left behind
    let blocked = dir.path().join("blocked");
    std::fs::create_dir_all(blocked.join("climb-wet-fixed.csv")).unwrap();
    let o =
        modyn(&["simulate", MODEL, "--scenario", "scenarios/climb-wet-fixed.toml", "--out", blocked.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o).1);
    assert_eq!(std::fs::read_dir(&blocked).unwrap().count(), 1);
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2, "no staging directory left");
    // a bad value: exit 1, file:line and key
    let shipped = std::fs::read_to_string(common::root().join(SCENARIO)).unwrap();
    let bad = write(dir.path(), "bad.toml", &shipped.replace("friction_sliding = 0.4", "friction_sliding = 0.7"));
    let o = modyn(&["simulate", MODEL, "--scenario", bad.to_str().unwrap()]);
    let err = text(&o).1;
    assert_eq!(o.status.code(), Some(1), "{err}");
    let line = shipped.lines().position(|l| l.starts_with("friction_sliding")).unwrap() + 1;
    assert!(err.contains(&format!("bad.toml:{line}:")) && err.contains("pipe.friction_sliding"), "{err}");
}
