//! What every verb prints on the shipped models, held as snapshots (`insta`): the guard of the
//! library split (issue 15). A change here is a change a user sees; each one is named in the
//! session note that makes it. `INSTA_UPDATE=always cargo test --test snapshots` rewrites them.
//!
//! Each snapshot is one command: its arguments, exit code, standard output and standard error,
//! with the run's wall time and the temporary output directory masked.

mod common;

use common::root;

use std::path::Path;
use std::process::Command;

/// Runs `modyn args` from the repository root; `out` (a temporary directory) is masked as `<OUT>`.
fn run(args: &[&str], out: Option<&Path>) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_modyn")).args(args).current_dir(root()).output().unwrap();
    let mut text = format!(
        "$ modyn {}\nexit: {}\n--- stdout\n{}--- stderr\n{}",
        args.join(" "),
        o.status.code().map_or("signal".into(), |c| c.to_string()),
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    if let Some(dir) = out {
        text = text.replace(dir.to_str().unwrap(), "<OUT>");
    }
    text
}

/// The run's own wall time is the one figure that changes from run to run.
fn check(name: &str, args: &[&str], out: Option<&Path>) {
    let text = run(args, out);
    insta::with_settings!({
        filters => vec![
            (r"\d+\.\d{3} ms", "<wall> ms"),
            (r#""wall_time_s": [0-9.e+-]+"#, r#""wall_time_s": <wall>"#),
        ],
        omit_expression => true,
    }, {
        insta::assert_snapshot!(name, text);
    });
}

const VEHICLE: &str = "models/articulated-inspection.toml";
const CHAINS: [&str; 8] = ["lift", "pendulum", "planar-2link", "r6", "six-module", "trttr-demining", "trttr", "trttrr"];

#[test]
fn check_verb() {
    check("check-vehicle", &["check", VEHICLE], None);
    for case in ["case1", "case2", "case3", "case4"] {
        check(
            &format!("check-vehicle-{case}"),
            &["check", VEHICLE, "--scenario", &format!("scenarios/{case}.toml")],
            None,
        );
    }
    for chain in CHAINS {
        check(&format!("check-{chain}"), &["check", &format!("models/{chain}.toml")], None);
    }
    check(
        "check-trttr-free",
        &["check", "models/trttr-demining.toml", "--scenario", "scenarios/trttr-free.toml"],
        None,
    );
}

#[test]
fn eom_verb_at_a_state() {
    let at = "phi_b=0.3,theta=0.17,phi_b_dot=1,theta_dot=-0.2,psi_b=0.1";
    for format in ["text", "json"] {
        check(&format!("eom-vehicle-{format}"), &["eom", VEHICLE, "--at", at, "--format", format], None);
        check(&format!("eom-vehicle-zero-{format}"), &["eom", VEHICLE, "--format", format], None);
    }
    let chain_states: [(&str, &str); 8] = [
        ("lift", "z=0.1,z_dot=0.5,z_ddot=1"),
        ("pendulum", "q=0.4,q_dot=1.5,q_ddot=-2"),
        ("planar-2link", "q1=0.3,q2=-0.7,q1_dot=1,q2_dot=0.5,q1_ddot=0.2,q2_ddot=-0.1"),
        ("r6", "q1=0.1,q2=0.2,q3=0.3,q4=0.4,q5=0.5,q6=0.6,q1_dot=1,q3_dot=-1,q6_ddot=2"),
        ("six-module", "rail=0.2,turret=0.5,shoulder=-0.3,boom=0.1,rail_dot=0.4,turret_dot=1,boom_ddot=0.5"),
        ("trttr-demining", "q1=0.785,v2=0.25,v1_dot=0.5,q1_dot=0.75,v2_dot=0.4,v1_ddot=1"),
        ("trttr", "q1=0.1,q2=0.5,q3=0.2,q4=0.3,q5=-0.4,q2_dot=1,q4_dot=0.3,q5_ddot=1"),
        ("trttrr", "q2=0.5,q5=-0.4,q6=0.9,q1_dot=0.2,q6_dot=1,q3_ddot=0.5"),
    ];
    for (chain, at) in chain_states {
        let model = format!("models/{chain}.toml");
        for format in ["text", "json"] {
            check(&format!("eom-{chain}-{format}"), &["eom", &model, "--at", at, "--format", format], None);
        }
    }
}

#[test]
fn eom_verb_in_closed_form() {
    check("eom-symbolic-vehicle", &["eom", VEHICLE, "--symbolic"], None);
    check("eom-symbolic-vehicle-numeric", &["eom", VEHICLE, "--symbolic", "--numeric-params"], None);
    check("eom-symbolic-vehicle-latex", &["eom", VEHICLE, "--symbolic", "--latex"], None);
    for chain in ["lift", "pendulum", "planar-2link", "trttr-demining", "trttr"] {
        let model = format!("models/{chain}.toml");
        check(&format!("eom-symbolic-{chain}"), &["eom", &model, "--symbolic"], None);
        check(&format!("eom-symbolic-{chain}-numeric"), &["eom", &model, "--symbolic", "--numeric-params"], None);
    }
    check("eom-symbolic-trttr-demining-latex", &["eom", "models/trttr-demining.toml", "--symbolic", "--latex"], None);
    for lang in ["rust", "c", "python", "matlab"] {
        check(&format!("eom-emit-vehicle-{lang}"), &["eom", VEHICLE, "--emit", lang], None);
        check(&format!("eom-emit-planar-2link-{lang}"), &["eom", "models/planar-2link.toml", "--emit", lang], None);
        check(
            &format!("eom-emit-planar-2link-{lang}-numeric"),
            &["eom", "models/planar-2link.toml", "--emit", lang, "--numeric-params"],
            None,
        );
    }
    check("eom-emit-trttr-demining-c", &["eom", "models/trttr-demining.toml", "--emit", "c", "--numeric-params"], None);
}

#[test]
fn simulate_verb() {
    for case in ["case1", "case2", "case3", "case4"] {
        let scenario = format!("scenarios/{case}.toml");
        check(
            &format!("simulate-{case}-csv"),
            &["simulate", VEHICLE, "--scenario", &scenario, "--sample-dt-s", "0.5"],
            None,
        );
    }
    check(
        "simulate-case2-json",
        &["simulate", VEHICLE, "--scenario", "scenarios/case2.toml", "--sample-dt-s", "2", "--format", "json"],
        None,
    );
    let chain = ["simulate", "models/trttr-demining.toml", "--scenario", "scenarios/trttr-free.toml"];
    check("simulate-trttr-free-csv", &[&chain[..], &["--sample-dt-s", "0.25"]].concat(), None);
    check("simulate-trttr-free-json", &[&chain[..], &["--sample-dt-s", "1", "--format", "json"]].concat(), None);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    check(
        "simulate-case4-out",
        &["simulate", VEHICLE, "--scenario", "scenarios/case4.toml", "--sample-dt-s", "1", "--out", out],
        Some(dir.path()),
    );
    check("simulate-trttr-free-out", &[&chain[..], &["--sample-dt-s", "1", "--out", out]].concat(), Some(dir.path()));
    insta::assert_snapshot!("simulate-out-files", listing(dir.path()));
}

#[test]
fn inverse_verb() {
    let tasks =
        [("trttr-demining", "trttr-demining"), ("trttr-demining", "trttr-demining-sequential"), ("lift", "lift")];
    for (model, task) in tasks {
        let model = format!("models/{model}.toml");
        let task_file = format!("tasks/{task}.toml");
        for format in ["text", "csv", "json"] {
            check(
                &format!("inverse-{task}-{format}"),
                &["inverse", &model, "--task", &task_file, "--sample-dt-s", "0.25", "--format", format],
                None,
            );
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    check(
        "inverse-trttr-demining-out",
        &[
            "inverse",
            "models/trttr-demining.toml",
            "--task",
            "tasks/trttr-demining.toml",
            "--sample-dt-s",
            "0.5",
            "--out",
            out,
        ],
        Some(dir.path()),
    );
    insta::assert_snapshot!("inverse-out-files", listing(dir.path()));
}

#[test]
fn arrange_verb() {
    for format in ["text", "json"] {
        check(
            &format!("arrange-trttr-demining-{format}"),
            &["arrange", "models/trttr-demining.toml", "--task", "tasks/trttr-demining.toml", "--format", format],
            None,
        );
    }
}

#[test]
fn size_verb() {
    for format in ["text", "json"] {
        check(&format!("size-vehicle-{format}"), &["size", VEHICLE, "--format", format], None);
        check(
            &format!("size-trttr-demining-{format}"),
            &["size", "models/trttr-demining.toml", "--format", format],
            None,
        );
        check(
            &format!("size-trttr-demining-task-{format}"),
            &["size", "models/trttr-demining.toml", "--task", "tasks/trttr-demining.toml", "--format", format],
            None,
        );
        check(
            &format!("size-lift-task-{format}"),
            &["size", "models/lift.toml", "--task", "tasks/lift.toml", "--format", format],
            None,
        );
    }
    check(
        "size-trttr-demining-flags",
        &[
            "size",
            "models/trttr-demining.toml",
            "--task",
            "tasks/trttr-demining-sequential.toml",
            "--safety-factor",
            "1.8",
            "--max-inertia-ratio",
            "5",
            "--catalogue",
            "catalogues/motors.toml",
        ],
        None,
    );
}

#[test]
fn traction_verb() {
    for format in ["text", "json"] {
        check(&format!("traction-{format}"), &["traction", VEHICLE, "--format", format], None);
        check(
            &format!("traction-vertical-{format}"),
            &["traction", VEHICLE, "--incline-deg", "90", "--format", format],
            None,
        );
    }
    check(
        "traction-flags",
        &["traction", VEHICLE, "--incline-deg", "30", "--friction", "0.4", "--driven", "base", "--format", "json"],
        None,
    );
    check(
        "traction-table-flags",
        &["traction", VEHICLE, "--step-deg", "15", "--rolling-resistance", "0.05", "--acceleration-m-s2", "0.2"],
        None,
    );
}

#[test]
fn report_verb() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    check("report", &["report", "--out", out.to_str().unwrap()], Some(dir.path()));
    insta::assert_snapshot!("report-files", listing(&out));
    let index = std::fs::read_to_string(out.join("index.md")).unwrap();
    insta::with_settings!({ filters => vec![(r"\d+\.\d{3} ms", "<wall> ms")] }, {
        insta::assert_snapshot!("report-index", index);
    });
}

/// The files under `dir`, relative and sorted, one a line.
fn listing(dir: &Path) -> String {
    fn walk(dir: &Path, base: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                walk(&p, base, out);
            } else {
                out.push(p.strip_prefix(base).unwrap().display().to_string());
            }
        }
    }
    let mut names = Vec::new();
    walk(dir, dir, &mut names);
    names.sort();
    names.join("\n") + "\n"
}
