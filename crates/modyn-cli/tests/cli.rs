//! The `modyn` command end to end: exit codes, messages, output formats.

mod common;

use common::{modyn, text, write};

use std::path::Path;

const MODEL: &str = "models/articulated-inspection.toml";

fn shipped_model() -> String {
    std::fs::read_to_string(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join(MODEL)).unwrap()
}

/// Fix 6: the shipped model gives no warning (the paper's I_w is the wheel plus its drive's
/// reflected inertia, each a key); a wheel heavier than m r² alone still warns.
#[test]
fn check_accepts_the_shipped_model_quietly_and_warns_about_an_impossible_wheel() {
    let o = modyn(&["check", MODEL, "--scenario", "scenarios/case2.toml"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(out.contains("ok") && out.contains("case2"), "{out}");
    assert_eq!(err, "", "the shipped model warns about nothing");
    let dir = tempfile::tempdir().unwrap();
    let heavy = write(
        dir.path(),
        "heavy.toml",
        &shipped_model().replace("spin_inertia_kg_m2 = 0.00015", "spin_inertia_kg_m2 = 0.01"),
    );
    let o = modyn(&["check", heavy.to_str().unwrap()]);
    let err = text(&o).1;
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("warning") && err.contains("spin_inertia_kg_m2") && err.contains("drive_inertia_kg_m2"),
        "{err}"
    );
}

/// Each bad model gives exit code 1 and one message with file, line, key, value, expectation.
#[test]
fn check_reports_every_kind_of_bad_model_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let good = shipped_model();
    let cases: &[(&str, String, &[&str])] = &[
        (
            "syntax",
            good.replace("mass_kg = 4.5", "mass_kg = = 4.5"),
            &[":14:11:", "extra `=`", "14 | mass_kg = = 4.5", "\n       |           ^"],
        ),
        ("unknown", good.replace("[wheels]", "[wheels]\nradius_mm = 50"), &[":", "wheels.radius_mm", "unknown field"]),
        ("missing", good.replace("radius_m = 0.05", ""), &["wheels", "missing field `radius_m`"]),
        (
            "nonpositive",
            good.replace("mass_kg = 4.5 ", "mass_kg = 0.0 "),
            &[":14:11:", "key `base.mass_kg` = 0.0", "positive mass"],
        ),
        (
            "negative_inertia",
            good.replace("yaw_inertia_kg_m2 = 0.012   # I_t", "yaw_inertia_kg_m2 = -0.012"),
            &["trailer.yaw_inertia_kg_m2", "-0.012", "non-negative"],
        ),
        (
            "nan",
            good.replace("joint_to_axle_m = 0.28      # L2", "joint_to_axle_m = nan"),
            &["trailer.joint_to_axle_m", "nan", "finite"],
        ),
        ("inf", good.replace("radius_m = 0.05", "radius_m = inf"), &["wheels.radius_m", "inf", "finite"]),
        ("type", good.replace("radius_m = 0.05", "radius_m = \"5 cm\""), &["wheels.radius_m", "\"5 cm\"", "expected"]),
        (
            "bad_mode",
            good.replace("wheel_energy = \"inertia\"", "wheel_energy = \"exact\""),
            &["wheel_energy", "exact", "inertia", "appendix"],
        ),
        (
            "bad_rate",
            good.replace("wheel_energy = \"inertia\"", "wheel_energy = \"inertia\"\nconstraint_rate = \"printed\""),
            &["constraint_rate", "printed", "exact", "appendix"],
        ),
        (
            "bad_kind",
            good.replace("kind = \"center-articulated\"", "kind = \"hexapod\""),
            &["kind", "hexapod", "center-articulated"],
        ),
    ];
    for (name, content, needles) in cases {
        assert_ne!(content, &good, "{name}: the replacement did not apply");
        let path = write(dir.path(), &format!("{name}.toml"), content);
        let o = modyn(&["check", path.to_str().unwrap()]);
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        assert!(err.contains(&format!("{name}.toml:")), "{name}: no file name in {err}");
        for n in *needles {
            assert!(err.contains(n), "{name}: `{n}` missing from: {err}");
        }
        assert!(!err.contains("panicked"), "{name}: {err}");
    }
}

#[test]
fn missing_file_is_an_error() {
    let o = modyn(&["check", "models/none.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("models/none.toml"));
}

#[test]
fn eom_json_has_the_reduced_and_full_matrices() {
    let o = modyn(&["eom", MODEL, "--at", "phi_b=0.1,theta=0.3,phi_b_dot=1.5,theta_dot=-0.2", "--format", "json"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in ["reduced_mass_matrix", "reduced_coriolis_matrix", "mass_matrix", "coriolis_matrix"] {
        assert!(doc[key].is_array(), "{key}");
    }
    assert_eq!(doc["mass_matrix"].as_array().unwrap().len(), 6);
    let mbar: Vec<Vec<f64>> = serde_json::from_value(doc["reduced_mass_matrix"].clone()).unwrap();
    // the same numbers as the library gives
    let v = modyn::input::builtin::articulated_inspection();
    let q = nalgebra::SVector::from([0.0, 0.0, 0.0, 0.3, 0.1, 0.0]);
    let e = modyn::dynamics::vehicle::eom(&v, &q, &nalgebra::Vector2::new(1.5, -0.2)).unwrap();
    assert_eq!(mbar[0][1], e.reduced_mass_matrix[(0, 1)]);
}

#[test]
fn eom_text_and_bad_state() {
    let o = modyn(&["eom", MODEL, "--at", "theta=0.2"]);
    assert!(o.status.success());
    assert!(text(&o).0.contains("M̄ = JᵀMJ"));
    let o = modyn(&["eom", MODEL, "--at", "gamma=0.2"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("unknown coordinate `gamma`"));
    let o = modyn(&["eom", MODEL, "--at", "theta=3.141592653589793"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("singular"), "{}", text(&o).1);
    // rates so large that the bias overflows: refused, not printed as NaN
    let o = modyn(&["eom", "models/planar-2link.toml", "--at", "q1_dot=1e200"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("not a finite number") && !out.contains("NaN"), "{err}");
}

#[test]
fn simulate_csv_has_exactly_the_documented_columns() {
    let o = modyn(&["simulate", MODEL, "--scenario", "scenarios/case2.toml", "--sample-dt-s", "0.5"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,phi_b_rad,theta_rad,phi_b_dot_rad_s,theta_dot_rad_s,x_m,y_m,psi_rad,kinetic_energy_j,input_work_j"
    );
    assert_eq!(lines.count(), 41);
    assert!(err.contains("energy audit"), "{err}");
}

#[test]
fn simulate_json_has_the_series_and_the_solver_statistics() {
    let o = modyn(&["simulate", MODEL, "--scenario", "scenarios/case3.toml", "--format", "json"]);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in ["rhs_evaluations", "accepted_steps", "rejected_steps", "wall_time_s"] {
        assert!(doc["stats"][key].is_number(), "{key}");
    }
    assert_eq!(doc["series"]["t_s"].as_array().unwrap().len(), 2001);
    assert!(doc["energy_audit"]["max_relative_residual"].as_f64().unwrap() < 1e-6);
}

#[test]
fn simulate_out_writes_data_and_plots_and_never_an_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let o = modyn(&["simulate", MODEL, "--scenario", "scenarios/case4.toml", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o).1);
    for f in ["case4.csv", "case4-trajectory.svg", "case4-angles.svg", "case4-energy.svg"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    for f in ["case4-trajectory.png", "case4-angles.png", "case4-energy.png"] {
        assert!(std::fs::read(out.join(f)).unwrap().starts_with(b"\x89PNG"), "{f}");
        assert!(text(&o).0.contains(f), "{f} is named among the files written");
    }
    // a scenario whose output would land on the scenario file itself is refused
    let scenario =
        std::fs::read_to_string(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("scenarios/case4.toml"))
            .unwrap();
    let trap = write(dir.path(), "trap.csv", &scenario.replace("name = \"case4\"", "name = \"trap\""));
    let o = modyn(&["simulate", MODEL, "--scenario", trap.to_str().unwrap(), "--out", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("input"), "{}", text(&o).1);
    assert!(std::fs::read_to_string(&trap).unwrap().contains("[initial]"), "the input survived");
}

/// Fix 2: a run that fails half-way leaves the output directory as it was (here a directory
/// stands where the CSV would go, so the plots are written and then must not appear), and the
/// message says the path once.
#[test]
fn a_failed_out_leaves_nothing_behind_and_says_why_once() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    std::fs::create_dir_all(out.join("case2.csv")).unwrap();
    let o = modyn(&["simulate", MODEL, "--scenario", "scenarios/case2.toml", "--out", out.to_str().unwrap()]);
    let err = text(&o).1;
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.matches("case2.csv").count(), 1, "{err}");
    let left: Vec<_> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(left, ["case2.csv"], "nothing new in --out");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1, "no staging directory left beside it");
    // the same for inverse, whose CSV is its first file
    std::fs::create_dir_all(out.join("trttr-demining.json")).unwrap();
    let o = modyn(&[
        "inverse",
        "models/trttr-demining.toml",
        "--task",
        "tasks/trttr-demining.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o).1);
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 2, "nothing new in --out");
}

/// Found by a review: each of these once aborted, hung, or wrote outside `--out`.
#[test]
fn simulate_refuses_what_it_cannot_hold_or_name() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    for dt in ["1e-9", "1e-300"] {
        let o = modyn(&["simulate", MODEL, "--scenario", "scenarios/case2.toml", "--sample-dt-s", dt]);
        let err = text(&o).1;
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(
            err.contains(&format!("sample spacing {dt} s")) && err.contains("more than the 1000000 allowed"),
            "{err}"
        );
    }
    let o = modyn(&[
        "simulate",
        "models/trttr-demining.toml",
        "--scenario",
        "scenarios/trttr-free.toml",
        "--sample-dt-s",
        "1e-9",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o).1);
    let scenario =
        std::fs::read_to_string(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("scenarios/case4.toml"))
            .unwrap();
    let long = write(dir.path(), "long.toml", &scenario.replace("t_end_s = 20.0", "t_end_s = 1e12"));
    let o = modyn(&["simulate", MODEL, "--scenario", long.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o).1);
    let escape = write(dir.path(), "escape.toml", &scenario.replace("name = \"case4\"", "name = \"../escaped\""));
    let o = modyn(&["simulate", MODEL, "--scenario", escape.to_str().unwrap(), "--out", &format!("{d}/sub")]);
    let err = text(&o).1;
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("escape.toml:") && err.contains("key `name`") && err.contains("plain file name"), "{err}");
    assert!(!dir.path().join("escaped.csv").exists());
    // `--out` naming a file: said plainly, exit 1, the file kept
    let file = write(dir.path(), "notes.txt", "keep");
    for args in [&["simulate", MODEL, "--scenario", "scenarios/case4.toml", "--out"][..], &["report", "--out"]] {
        let o = modyn(&[args, &[file.to_str().unwrap()]].concat());
        let err = text(&o).1;
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains("notes.txt is a file, not a directory"), "{err}");
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep");
}

#[test]
fn simulate_rejects_a_singular_start_and_reports_a_singular_motion() {
    let dir = tempfile::tempdir().unwrap();
    let scenario =
        std::fs::read_to_string(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("scenarios/case1.toml"))
            .unwrap();
    let start = write(dir.path(), "start.toml", &scenario.replace("theta_deg = 10.0", "theta_deg = 180.0"));
    let o = modyn(&["simulate", MODEL, "--scenario", start.to_str().unwrap()]);
    let err = text(&o).1;
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("start.toml:9:") && err.contains("initial.theta_deg") && err.contains("singular"), "{err}");
    let fold = write(dir.path(), "fold.toml", &scenario.replace("joint_torque_nm = 0.0", "joint_torque_nm = 5.0"));
    let o = modyn(&["simulate", MODEL, "--scenario", fold.to_str().unwrap()]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("singular configuration at t =") && err.contains("θ ="), "{err}");
    assert!(!out.contains("NaN"));
}

#[test]
fn report_writes_an_index_with_the_four_cases() {
    let dir = tempfile::tempdir().unwrap();
    let o = modyn(&["report", "--out", dir.path().to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o).1);
    let index = std::fs::read_to_string(dir.path().join("index.md")).unwrap();
    for n in 1..=4 {
        assert!(index.contains(&format!("case{n}-trajectory.svg")));
        assert!(index.contains(&format!("case{n}-jdot.svg")));
        assert!(dir.path().join(format!("case{n}-appendix-printed-jdot.csv")).is_file());
        assert!(dir.path().join(format!("case{n}-inertia.csv")).is_file());
    }
    assert!(index.contains("traction.svg") && index.contains("Steepest climbable inclination"));
    assert!(dir.path().join("traction.csv").is_file() && dir.path().join("traction.svg").is_file());
    // every SVG has its PNG
    for entry in std::fs::read_dir(dir.path()).unwrap() {
        let svg = entry.unwrap().path();
        if svg.extension().is_some_and(|e| e == "svg") {
            assert!(svg.with_extension("png").is_file(), "no PNG beside {}", svg.display());
        }
    }
}

#[test]
fn usage_errors_exit_1_and_help_exits_0() {
    let o = modyn(&["simulate", MODEL, "--no-such-flag"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("--no-such-flag"));
    assert_eq!(modyn(&["--help"]).status.code(), Some(0));
    assert!(text(&modyn(&["--version"])).0.starts_with("modyn 0."), "the command's name, not the crate's");
}
