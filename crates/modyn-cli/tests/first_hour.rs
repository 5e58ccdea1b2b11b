//! What a new user tripped over in their first hour (issue 15's list), one test each: exit
//! codes, travel ranges, machine-readable errors, the symbolic size limit, the catalogue check.

mod common;

use common::{modyn, shipped, text, write};

const DEMINING: &str = "models/trttr-demining.toml";
const TASK: &str = "tasks/trttr-demining.toml";

/// Fix 7: `size` exits 0 when everything fits and 3 when no motor fits (or a check fails),
/// after printing the whole result; the error names each shortfall once.
#[test]
fn size_exits_3_when_the_design_does_not_fit() {
    let o = modyn(&["size", DEMINING, "--task", TASK]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o).1);
    let o = modyn(&["size", DEMINING, "--task", TASK, "--safety-factor", "50"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(out.contains("drive `v1` (ball-screw) along the task"), "the result is printed: {out}");
    assert!(err.contains("does not fit") && err.contains("drive `v1` along the task"), "{err}");
    let o = modyn(&["size", DEMINING, "--task", TASK, "--safety-factor", "50", "--format", "json"]);
    assert_eq!(o.status.code(), Some(3));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // the five drives along the task, and v1 at the operating point, where only servos without
    // a continuous rating pass the peak: unchecked, never feasible
    assert_eq!(doc["shortfalls"].as_array().map(Vec::len), Some(6), "{}", doc["shortfalls"]);
    assert!(doc["shortfalls"][0].as_str().unwrap().contains("Unchecked"), "{}", doc["shortfalls"]);
    // a screw check that fails is a shortfall too: a screw 10 m long whirls at the task's speed
    let dir = tempfile::tempdir().unwrap();
    let long = write(
        dir.path(),
        "long.toml",
        &shipped(DEMINING).replace("unsupported_length_m = 1.0 ", "unsupported_length_m = 10.0"),
    );
    let o = modyn(&["size", long.to_str().unwrap(), "--task", TASK]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(out.contains("FAIL") && err.contains("screw critical speed"), "{out}\n{err}");
}

/// Fix 7: a move beyond a module's travel — its `travel_m` / `travel_deg`, or a ball screw's
/// length — is refused by every verb that reads a task, at the task's line.
#[test]
fn a_task_beyond_the_travel_is_refused_where_it_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let far = write(dir.path(), "far.toml", &shipped(TASK).replacen("to = 0.5  ", "to = 50.0 ", 1));
    for verb in ["inverse", "size"] {
        let o = modyn(&[verb, DEMINING, "--task", far.to_str().unwrap()]);
        let err = text(&o).1;
        assert_eq!(o.status.code(), Some(1), "{verb}: {err}");
        assert!(
            err.contains("far.toml:16:6: key `motions[0].to` = 50.0")
                && err.contains("module `v1` moves over 0 m .. 50 m, outside its travel 0 m .. 0.9 m"),
            "{verb}: {err}"
        );
    }
    // without a stroke, the ball screw's length bounds the move
    let no_stroke = shipped(DEMINING).lines().filter(|l| !l.starts_with("travel_m")).collect::<Vec<_>>().join("\n");
    let free = write(dir.path(), "free.toml", &no_stroke);
    let o = modyn(&["inverse", free.to_str().unwrap(), "--task", far.to_str().unwrap()]);
    let err = text(&o).1;
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("module `v1` moves 50 m on a ball screw of unsupported length 1 m"), "{err}");
    // an explicit joint range: q1 limited to ±45° refuses the quarter turn
    let limited = write(
        dir.path(),
        "limited.toml",
        &shipped(DEMINING).replace("name = \"q1\"\n", "name = \"q1\"\ntravel_deg = [-45.0, 45.0]\n"),
    );
    let o = modyn(&["inverse", limited.to_str().unwrap(), "--task", TASK]);
    let err = text(&o).1;
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("module `q1` moves over 0° .. 90°, outside its travel -45° .. 45°"), "{err}");
    // the wrong unit for the kind, and an empty range, are refused in the model
    for (bad, key) in [
        ("name = \"q1\"\ntravel_m = [0.0, 1.0]\n", "modules[1].travel_m"),
        ("name = \"q1\"\ntravel_deg = [45.0, -45.0]\n", "modules[1].travel_deg"),
    ] {
        let f = write(dir.path(), "bad.toml", &shipped(DEMINING).replace("name = \"q1\"\n", bad));
        let o = modyn(&["check", f.to_str().unwrap()]);
        let err = text(&o).1;
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains(&format!("key `{key}`")), "{err}");
    }
}

/// Fix 9: with `--format json`, an error is one JSON object on standard error with the file,
/// line, column, key path, value and what was expected.
#[test]
fn errors_are_json_under_format_json() {
    let dir = tempfile::tempdir().unwrap();
    let bad = write(
        dir.path(),
        "bad.toml",
        &shipped("models/articulated-inspection.toml").replace("mass_kg = 4.5 ", "mass_kg = -4.5 "),
    );
    for args in [
        &["check", bad.to_str().unwrap(), "--format", "json"][..],
        &["eom", bad.to_str().unwrap(), "--format", "json"],
        &["simulate", bad.to_str().unwrap(), "--scenario", "scenarios/case2.toml", "--format", "json"],
    ] {
        let o = modyn(args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        let err: serde_json::Value = serde_json::from_slice(&o.stderr)
            .unwrap_or_else(|e| panic!("{args:?}: {e}: {}", String::from_utf8_lossy(&o.stderr)));
        assert_eq!(err["exit_code"], 1);
        assert!(err["file"].as_str().unwrap().ends_with("bad.toml"), "{err}");
        assert!(err["line"].as_u64().unwrap() > 1 && err["column"].as_u64().unwrap() >= 1, "{err}");
        assert_eq!(err["key"], "base.mass_kg");
        assert_eq!(err["value"], "-4.5");
        assert!(err["expected"].as_str().unwrap().contains("positive"), "{err}");
    }
    // a file that cannot be read, and a usage error, under --format json
    let o = modyn(&["check", "no-such-model.toml", "--format", "json"]);
    let err: serde_json::Value = serde_json::from_slice(&o.stderr).unwrap();
    assert_eq!((err["exit_code"].as_u64(), err["file"].as_str()), (Some(1), Some("no-such-model.toml")), "{err}");
    let o =
        modyn(&["simulate", "models/pendulum.toml", "--scenario", "x.toml", "--format", "json", "--sample-dt-s", "x"]);
    let err: serde_json::Value = serde_json::from_slice(&o.stderr).unwrap();
    assert!(err["error"].as_str().unwrap().contains("--sample-dt-s"), "{err}");
    // an error that is not about a file's content still is JSON, with the message and the code
    let o = modyn(&["size", DEMINING, "--task", TASK, "--safety-factor", "50", "--format", "json"]);
    let err: serde_json::Value = serde_json::from_slice(&o.stderr).unwrap();
    assert_eq!(err["exit_code"], 3);
    assert!(err["error"].as_str().unwrap().contains("does not fit"));
}

/// Fix 1: closed forms too long to print are refused at once with the way out; the limit is a
/// flag.
#[test]
fn huge_closed_forms_are_refused_with_the_way_out() {
    let o = modyn(&["eom", "models/six-module.toml", "--symbolic"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(out.is_empty());
    assert!(err.contains("terms") && err.contains("--emit") && err.contains("--max-terms"), "{err}");
    let o = modyn(&["eom", "models/trttr.toml", "--symbolic", "--max-terms", "100"]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o).1);
    let o = modyn(&["eom", "models/trttr.toml", "--symbolic", "--max-terms", "100000"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o).1);
}

/// Fix 6: the catalogue's doubts are for `check --catalogue` and for the motors a result
/// shows, not for every run.
#[test]
fn catalogue_doubts_go_to_check_and_to_the_motors_shown() {
    let o = modyn(&["check", "--catalogue", "catalogues/motors.toml"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(out.contains("motor catalogue") && out.contains("3 with figures that disagree"), "{out}");
    assert_eq!(err.matches("warning:").count(), 3, "{err}");
    let o = modyn(&["size", DEMINING]);
    let (out, err) = text(&o);
    assert_eq!(err, "", "no warnings on a plain run");
    for line in out.lines().filter(|l| l.contains("note: motor")) {
        let motor = line.split('`').nth(1).unwrap();
        assert!(out.lines().any(|l| !l.contains("note:") && l.contains(motor)), "{motor} is shown");
    }
}

/// Fix 3: a value whose derived quantities would overflow (or vanish) is refused on loading,
/// with its key, by every verb — never a contradictory result downstream.
#[test]
fn values_beyond_double_precision_are_refused_with_their_key() {
    let dir = tempfile::tempdir().unwrap();
    let vehicle = shipped("models/articulated-inspection.toml");
    for (from, to, key) in [
        ("mass_kg = 4.5 ", "mass_kg = 1e308 ", "base.mass_kg"),
        ("mass_kg = 4.5 ", "mass_kg = 1e-200 ", "base.mass_kg"),
        ("radius_m = 0.05", "radius_m = 1e150", "wheels.radius_m"),
    ] {
        let f = write(dir.path(), "huge.toml", &vehicle.replacen(from, to, 1));
        for args in [&["check", f.to_str().unwrap()][..], &["traction", f.to_str().unwrap(), "--incline-deg", "45"]] {
            let o = modyn(args);
            let (out, err) = text(&o);
            assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
            assert!(out.is_empty(), "{args:?}: nothing printed as a result");
            assert!(err.contains(&format!("key `{key}`")) && err.contains("magnitude"), "{args:?}: {err}");
        }
    }
    let chain = write(dir.path(), "chain.toml", &shipped(DEMINING).replacen("mass_kg = 41.0", "mass_kg = 1e300", 1));
    let err = text(&modyn(&["size", chain.to_str().unwrap()])).1;
    assert!(err.contains("key `modules[0].mass_kg`"), "{err}");
}

/// Fix 8: one style for a bad flag or key — the flag (or key) with the value, then what to
/// change — whether clap or modyn refuses it, and hints where the solver gives up.
#[test]
fn messages_name_the_flag_or_key_the_value_and_what_to_change() {
    for (args, want) in [
        (&["size", DEMINING, "--safety-factor", "0.5"][..], "--safety-factor 0.5: expected a factor 1 <= f <= 100"),
        (&["traction", "models/articulated-inspection.toml", "--incline-deg", "-10"], "--incline-deg -10: expected 0"),
        (
            &[
                "simulate",
                "models/articulated-inspection.toml",
                "--scenario",
                "scenarios/case2.toml",
                "--sample-dt-s",
                "-1",
            ],
            "--sample-dt-s -1: expected a positive number of seconds",
        ),
    ] {
        let o = modyn(args);
        let err = text(&o).1;
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(want) && !err.contains("module `v1`"), "{args:?}: {err}");
    }
    let dir = tempfile::tempdir().unwrap();
    let op = write(
        dir.path(),
        "op.toml",
        &shipped(DEMINING).replace("[operating_point]", "[operating_point]\nv9_ddot = 1.0"),
    );
    let err = text(&modyn(&["check", op.to_str().unwrap()])).1;
    assert!(err.contains("key `operating_point.v9_ddot`: `v9_ddot` is not a state variable"), "{err}");
    assert!(!err.contains("= v9_ddot"), "the name is not shown as the value: {err}");
    let g = write(
        dir.path(),
        "g.toml",
        &shipped(DEMINING).replace("gravity_m_s2 = [0.0, 0.0, -9.81]", "gravity_m_s2 = -9.81"),
    );
    let err = text(&modyn(&["check", g.to_str().unwrap()])).1;
    assert!(err.contains("key `gravity_m_s2` = -9.81") && err.contains("expected an array"), "{err}");
    assert!(!err.contains("sequence"), "{err}");
}

/// Found by the new-user test: a move shorter than the sample spacing is still sized (the screw
/// checks integrate at the quadrature nodes, not over samples), and a simulated chain that leaves
/// a module's travel stops with the time and the module.
#[test]
fn short_moves_are_sized_and_simulations_keep_the_travel() {
    let dir = tempfile::tempdir().unwrap();
    let fast = write(dir.path(), "fast.toml", &shipped(TASK).replacen("move_s = 2.8", "move_s = 0.01", 1));
    let o = modyn(&["size", DEMINING, "--task", fast.to_str().unwrap()]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(out.contains("peak 500000 rpm") && err.contains("screw critical speed"), "{out}\n{err}");
    // the pendulum released at 11.5°, limited to -10° .. 30°: it swings past -10°
    let limited = write(
        dir.path(),
        "pendulum.toml",
        &shipped("models/pendulum.toml").replacen(
            "kind = \"rotation\"",
            "kind = \"rotation\"\ntravel_deg = [-10.0, 30.0]",
            1,
        ),
    );
    let scenario = write(
        dir.path(),
        "swing.toml",
        "[initial.position]\nq = 0.2\n[solver]\nt_end_s = 2.0\nrtol = 1e-8\natol = 1e-10\n",
    );
    let o = modyn(&["simulate", limited.to_str().unwrap(), "--scenario", scenario.to_str().unwrap()]);
    let err = text(&o).1;
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("module `q` is at") && err.contains("outside its travel -10° .. 30°"), "{err}");
}

/// Fix 4, the vehicle's C̄ at θ̇ = 0: exactly 0 in the closed form, rounding residue of 1e-20
/// once; printed 0 (chopped against M̄ times the largest rate, the size C̄'s entries have).
#[test]
fn the_vehicle_coriolis_matrix_at_rest_in_theta_prints_zeros() {
    let o = modyn(&["eom", "models/articulated-inspection.toml", "--at", "theta=0.17,phi_b_dot=1", "--format", "json"]);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let cbar: Vec<f64> = doc["reduced_coriolis_matrix"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect::<Vec<_>>())
        .collect();
    assert_eq!(cbar, [0.0; 4], "{}", doc["reduced_coriolis_matrix"]);
    // and where it is not zero, it is printed
    let o = modyn(&[
        "eom",
        "models/articulated-inspection.toml",
        "--at",
        "theta=0.17,phi_b_dot=1,theta_dot=0.5",
        "--format",
        "json",
    ]);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(doc["reduced_coriolis_matrix"][0][1].as_f64().unwrap().abs() > 1e-6, "{}", doc["reduced_coriolis_matrix"]);
}

/// Found by the new-user test: a scenario or task given as the model says what it is, and a
/// `size` with nothing to size is an error (exit 1), said once.
#[test]
fn the_wrong_file_or_nothing_to_do_is_said_plainly() {
    for (file, hint) in [("scenarios/case2.toml", "--scenario"), ("tasks/lift.toml", "--task")] {
        let o = modyn(&["check", file]);
        let err = text(&o).1;
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains("missing key `kind`") && err.contains(hint), "{err}");
    }
    let o = modyn(&["size", "models/planar-2link.toml"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(out.is_empty() && err.matches("nothing to size").count() == 1, "{out}\n{err}");
}
