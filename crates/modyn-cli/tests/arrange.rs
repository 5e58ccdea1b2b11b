//! `modyn arrange`: every allowed order of a chain's modules, ranked by the work its drives do
//! along a task. Checked against `modyn inverse` on the chain written out in each order (a model
//! file whose `[[modules]]` blocks are permuted), independent of the thread count, and its bad
//! input refused with the key.

mod common;

use common::{modyn, shipped, text, write};

const DEMINING: &str = "models/trttr-demining.toml";
const TASK: &str = "tasks/trttr-demining.toml";

/// The model file with its `[[modules]]` blocks (each with its `[modules.drive]`) in `order`.
fn written_out(model: &str, order: &[&str]) -> String {
    let start = model.find("[[modules]]").unwrap();
    let end = model.find("\n[arrangement]").unwrap();
    let blocks: Vec<&str> = model[start..end].split("[[modules]]").skip(1).collect();
    let named = |name: &str| {
        *blocks.iter().find(|b| b.contains(&format!("\nname = \"{name}\""))).unwrap_or_else(|| panic!("{name}"))
    };
    let body: String = order.iter().map(|n| format!("[[modules]]{}\n", named(n).trim_end())).collect();
    // the operating point belongs to the file's order, and [arrangement] is not needed here
    let tail = &model[end..];
    let tail = &tail[tail.find("[operating_point]").unwrap()..];
    format!("{}{body}\n{tail}", &model[..start])
}

fn search(extra_env: Option<(&str, &str)>) -> serde_json::Value {
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_modyn"));
    cmd.args(["arrange", DEMINING, "--task", TASK, "--format", "json"]).current_dir(common::root());
    if let Some((k, v)) = extra_env {
        cmd.env(k, v);
    }
    let o = cmd.output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// An order's mechanical work is the sum of `positive_work_j` that `modyn inverse` reports for
/// the chain written out in that order. Both are exact integrals to rounding, over different
/// cuts of the time axis (inverse also cuts at its samples, the search does not:
/// `motion::work`), which changes them by < 1e-12 relative (`motion::inverse`'s docs); a
/// wrong integral or a wrong order of the modules changes them by far more.
#[test]
fn an_orders_work_is_what_inverse_reports_for_the_chain_in_that_order() {
    let found = search(None);
    assert_eq!((found["orders_total"].as_u64(), found["orders_evaluated"].as_u64()), (Some(120), Some(24)));
    let ranking = found["ranking"].as_array().unwrap();
    let works: Vec<f64> = ranking.iter().map(|r| r["mechanical_work_j"].as_f64().unwrap()).collect();
    assert!(works.windows(2).all(|w| w[0] <= w[1]), "ranked best first");
    let dir = tempfile::tempdir().unwrap();
    let model = shipped(DEMINING);
    for r in [&ranking[0], &ranking[11], &ranking[23]] {
        let order: Vec<&str> = r["order"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
        assert_eq!(order[0], "v1", "v1 is pinned to the base");
        let file = write(dir.path(), "ordered.toml", &written_out(&model, &order));
        let o = modyn(&["inverse", file.to_str().unwrap(), "--task", TASK, "--format", "json"]);
        assert!(o.status.success(), "{order:?}: {}", text(&o).1);
        let run: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let sum: f64 = run["summary"]
            .as_array()
            .unwrap_or_else(|| panic!("{run}"))
            .iter()
            .map(|m| m["positive_work_j"].as_f64().unwrap())
            .sum();
        let want = r["mechanical_work_j"].as_f64().unwrap();
        assert!((sum - want).abs() <= 1e-12 * want.abs(), "{order:?}: inverse {sum} J, arrange {want} J");
        eprintln!("{order:?}: inverse {sum} J, arrange {want} J, relative {:.1e}", (sum - want).abs() / want);
    }
}

/// The ranking is a total order (ties broken by the order's names): one thread or many, the same.
#[test]
fn the_ranking_does_not_depend_on_the_thread_count() {
    let (one, two) = (search(Some(("RAYON_NUM_THREADS", "1"))), search(Some(("RAYON_NUM_THREADS", "2"))));
    assert_eq!(one["ranking"], two["ranking"]);
}

#[test]
fn bad_arrangements_are_refused_with_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let model = shipped(DEMINING);
    for (rules, want) in [
        ("fixed = { v9 = 1 }", "arrangement.fixed.v9"),
        ("fixed = { v1 = 7 }", "expected a position 1 ..= 5"),
        ("fixed = { v1 = 1, q1 = 1 }", "already"),
        ("adjacent = [[\"v2\"]]", "arrangement.adjacent[0]"),
        ("size = [0, 9]", "expected 1 <= k_min <= k_max <= 5"),
        ("axes = { q9 = [[1.0, 0.0, 0.0]] }", "arrangement.axes.q9"),
        ("axes = { q2 = [[0.0, 0.0, 0.0]] }", "expected a non-zero axis"),
        ("axes = { q2 = [[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]] }", "listed twice"),
        ("fixed = { v1 = 1, q1 = 3 }\nsize = [2, 5]", "does not have"),
    ] {
        let f = write(dir.path(), "bad.toml", &model.replace("fixed = { v1 = 1 }", rules));
        let o = modyn(&["arrange", f.to_str().unwrap(), "--task", TASK]);
        let err = text(&o).1;
        assert_eq!(o.status.code(), Some(1), "{rules}: {err}");
        assert!(err.contains("bad.toml:") && err.contains(want), "{rules}: {err}");
    }
    // rules no order keeps: v1 on the base and next to q2, q2 next to q1, and q1 pinned at 4
    let f = write(
        dir.path(),
        "none.toml",
        &model.replace(
            "fixed = { v1 = 1 }",
            "fixed = { v1 = 1, q1 = 4 }\nadjacent = [[\"v1\", \"q2\"], [\"q2\", \"q1\"]]",
        ),
    );
    let o = modyn(&["arrange", f.to_str().unwrap(), "--task", TASK]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("no order of the 5 modules keeps"), "{}", text(&o).1);
}

/// What docs/errata.md (E000-9) says of the shipped arm and task: the paper's order v1 q1 v2 v3
/// q2 ranks 8th of 24 by mechanical work, and the best order, v1 v3 v2 q2 q1, needs 47 % less.
#[test]
fn the_errata_figures_are_what_the_search_finds() {
    let found = search(None);
    let ranking = found["ranking"].as_array().unwrap();
    let names = |r: &serde_json::Value| {
        r["order"].as_array().unwrap().iter().map(|n| n.as_str().unwrap().to_string()).collect::<Vec<_>>().join(" ")
    };
    let rank = ranking.iter().position(|r| names(r) == "v1 q1 v2 v3 q2").unwrap() + 1;
    assert_eq!(rank, 8);
    assert_eq!(names(&ranking[0]), "v1 v3 v2 q2 q1");
    let work = |k: usize| ranking[k]["mechanical_work_j"].as_f64().unwrap();
    let saving = 1.0 - work(0) / work(rank - 1);
    assert!((0.465..0.475).contains(&saving), "{saving}");
    assert!((work(0) - 9.35).abs() < 0.01 && (work(rank - 1) - 17.65).abs() < 0.01, "{} {}", work(0), work(rank - 1));
}

/// A search split in three parts (`--shard K/3`, as a Slurm job array would run it) and merged
/// (`--merge`) ranks the best orders as one run does, with the same energies and motors; the
/// merged counts add up; a part given twice, or a missing part, is refused and nothing is
/// written under --out.
#[test]
fn sharded_and_merged_is_one_search() {
    let dir = tempfile::tempdir().unwrap();
    let args = ["arrange", DEMINING, "--task", TASK, "--objective", "energy", "--top", "4", "--format", "json"];
    let whole = modyn(&args);
    assert!(whole.status.success(), "{}", text(&whole).1);
    let whole: serde_json::Value = serde_json::from_slice(&whole.stdout).unwrap();
    let mut parts = Vec::new();
    for k in 1..=3 {
        let shard = format!("{k}/3");
        let o = modyn(&[&args[..], &["--shard", &shard]].concat());
        assert!(o.status.success(), "{}", text(&o).1);
        let part: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(part["shard"], serde_json::json!({ "index": k, "count": 3 }));
        parts.push(write(dir.path(), &format!("part{k}.json"), std::str::from_utf8(&o.stdout).unwrap()));
    }
    let files: Vec<&str> = parts.iter().map(|p| p.to_str().unwrap()).collect();
    let out = dir.path().join("merged");
    let o = modyn(&[&args[..], &["--merge"], &files[..], &["--out", out.to_str().unwrap()]].concat());
    assert!(o.status.success(), "{}", text(&o).1);
    assert!(text(&o).0.contains("wrote ") && out.join("arrangement.txt").is_file(), "{}", text(&o).0);
    let merged: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("arrangement.json")).unwrap()).unwrap();
    assert_eq!(merged["orders_evaluated"], whole["orders_evaluated"]);
    let best = |v: &serde_json::Value| {
        v["ranking"].as_array().unwrap()[..4]
            .iter()
            .map(|r| (r["order"].clone(), r["electrical_energy_j"].clone(), r["motors"].clone()))
            .collect::<Vec<_>>()
    };
    assert_eq!(best(&merged), best(&whole));
    assert!(merged["ranking"][0]["electrical_energy_j"].is_f64());
    assert_eq!(merged["pareto"][0], whole["pareto"][0], "the lowest-energy design is on both fronts");
    // a part twice (and so one missing): refused, --out left alone
    let again = dir.path().join("again");
    let o = modyn(&[&args[..], &["--merge", files[0], files[0], files[2], "--out", again.to_str().unwrap()]].concat());
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("part 1 is given twice"), "{}", text(&o).1);
    assert!(!again.exists());
    let o = modyn(&[&args[..], &["--merge", files[0], files[1]]].concat());
    assert!(text(&o).1.contains("part 3 is missing"), "{}", text(&o).1);
    let o = modyn(&[&args[..], &["--shard", "4/3"]].concat());
    assert_ne!(o.status.code(), Some(0));
    assert!(text(&o).1.contains("expected K/N"), "{}", text(&o).1);
}

/// A catalogue without any motor that fits the drives: ranked by energy, no order has a
/// design; the ranking is printed and the exit code is 3 (the design does not fit), with the
/// reason on stderr. A --cartesian search of the shipped task runs (the tool's poses from the
/// file's order) and the file's order keeps its own motions.
#[test]
fn no_motor_fits_exits_3_and_the_tool_task_runs() {
    let dir = tempfile::tempdir().unwrap();
    let weak = write(
        dir.path(),
        "weak.toml",
        "[[motor]]\nname = \"tiny\"\nmaker = \"x\"\nkind = \"dc\"\nrated_torque_nm = 0.001\nstall_torque_nm = 0.002\n\
         no_load_speed_rpm = 100\nrotor_inertia_kg_m2 = 1e-8\nmass_kg = 0.01\ntorque_constant_nm_a = 0.001\n\
         terminal_resistance_ohm = 10\nsource = \"made up\"\n",
    );
    let o =
        modyn(&["arrange", DEMINING, "--task", TASK, "--objective", "energy", "--catalogue", weak.to_str().unwrap()]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(out.contains("ranked by the motors' electrical energy"), "{out}");
    assert!(err.contains("no order has a catalogue motor that passes every check"), "{err}");
    let o = modyn(&["arrange", DEMINING, "--task", TASK, "--cartesian", "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let found: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let own = found["ranking"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["order"] == serde_json::json!(["v1", "q1", "v2", "v3", "q2"]));
    let own = own.unwrap();
    assert!((own["mechanical_work_j"].as_f64().unwrap() - 17.6477).abs() < 1e-3, "{own}");
    assert!(own["tool_position_error_m"].as_f64().unwrap() < 1e-9);
}

/// A task file's `[tool]` table states the tool's poses: with the poses `--cartesian` takes from
/// the file's order, written out in full precision, the search is the same to the last bit; a
/// goal no order reaches exits 3; a malformed pose names its key and line.
#[test]
fn a_tool_table_in_the_task_file_is_a_tool_task() {
    let o = modyn(&["arrange", DEMINING, "--task", TASK, "--cartesian", "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let derived: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let tool = &derived["tool"];
    let v = |x: &serde_json::Value| {
        let c: Vec<String> = x.as_array().unwrap().iter().map(|c| format!("{:?}", c.as_f64().unwrap())).collect();
        format!("[{}]", c.join(", "))
    };
    let table = |goal_m: &str| {
        format!(
            "\n[tool]\nstart_position_m = {}\nstart_direction = {}\ngoal_position_m = {goal_m}\ngoal_direction = {}\n",
            v(&tool["start"]["position_m"]),
            v(&tool["start"]["direction"]["world"]),
            v(&tool["goal"]["direction"]["world"])
        )
    };
    let dir = tempfile::tempdir().unwrap();
    let task = shipped(TASK);
    let file = write(dir.path(), "tool.toml", &(task.clone() + &table(&v(&tool["goal"]["position_m"]))));
    let o = modyn(&["arrange", DEMINING, "--task", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let stated: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(stated["tool"], derived["tool"]);
    assert!(stated["ranking"] == derived["ranking"], "the same tool task from the file and from --cartesian");
    let far = write(dir.path(), "far.toml", &(task.clone() + &table("[5.0, 5.0, 5.0]")));
    let o = modyn(&["arrange", DEMINING, "--task", far.to_str().unwrap()]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(err.contains("no order of the modules can do the task"), "{err}");
    let bad = write(
        dir.path(),
        "bad.toml",
        &(task + "\n[tool]\nstart_position_m = [0.0, 0.4]\ngoal_position_m = [0.0, 0.4, 0.1]\n"),
    );
    let o = modyn(&["arrange", DEMINING, "--task", bad.to_str().unwrap()]);
    let (_, err) = text(&o);
    assert_ne!(o.status.code(), Some(0));
    assert!(err.contains("key `tool.start_position_m` = [0.0, 0.4]: expected [x, y, z]"), "{err}");
}

/// What docs/errata.md (E000-9) says of the energy and the tool task: by electrical energy the
/// best order is v1 v3 q1 v2 q2 (40.1 J) and the paper's ranks 3rd (43.5 J, 7.8 % more); as a
/// tool task 11 of the 24 orders cannot do it (out of reach), and the same best order saves 16 % of the
/// mechanical work and 34.5 % of the electrical energy.
#[test]
fn the_errata_energy_figures_are_what_the_search_finds() {
    let run = |extra: &[&str]| -> Vec<serde_json::Value> {
        let o = modyn(&[&["arrange", DEMINING, "--task", TASK, "--top", "3", "--format", "json"], extra].concat());
        assert!(o.status.success(), "{}", text(&o).1);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["ranking"].as_array().unwrap().clone()
    };
    let names = |r: &serde_json::Value| {
        r["order"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect::<Vec<_>>().join(" ")
    };
    let find = |ranking: &[serde_json::Value], order: &str| ranking.iter().position(|r| names(r) == order).unwrap();
    let f = |r: &serde_json::Value, key: &str| r[key].as_f64().unwrap();
    let energy = run(&["--objective", "energy"]);
    let paper = find(&energy, "v1 q1 v2 v3 q2");
    assert_eq!((names(&energy[0]).as_str(), paper + 1), ("v1 v3 q1 v2 q2", 3));
    let (best, own) = (f(&energy[0], "electrical_energy_j"), f(&energy[paper], "electrical_energy_j"));
    assert!((best - 40.1).abs() < 0.05 && (own - 43.5).abs() < 0.05, "{best} {own}");
    assert!((1.0 - best / own - 0.078).abs() < 0.001, "{}", 1.0 - best / own);
    let tool = run(&["--objective", "energy", "--cartesian"]);
    let out_of_reach =
        |r: &&serde_json::Value| r["infeasible_reason"].as_str().is_some_and(|s| s.contains("cannot reach"));
    assert_eq!(tool.iter().filter(|r| r["infeasible_reason"].is_string()).count(), 11);
    assert_eq!(tool.iter().filter(out_of_reach).count(), 11);
    let paper = find(&tool, "v1 q1 v2 v3 q2");
    assert_eq!(names(&tool[0]), "v1 v3 q1 v2 q2");
    let saving = |key: &str| 1.0 - f(&tool[0], key) / f(&tool[paper], key);
    assert!((saving("mechanical_work_j") - 0.162).abs() < 0.001, "{}", saving("mechanical_work_j"));
    assert!((saving("electrical_energy_j") - 0.345).abs() < 0.001, "{}", saving("electrical_energy_j"));
}

/// `[arrangement] axes`: q2 may be mounted about x (its own axis) or y. The search ranks both
/// mountings of every order (48); those with q2 about x have exactly the figures of the search
/// without the rule, and the JSON gives each order's axes.
#[test]
fn a_module_with_a_choice_of_axes_is_searched_on_each() {
    let dir = tempfile::tempdir().unwrap();
    let model = shipped(DEMINING)
        .replace("fixed = { v1 = 1 }", "fixed = { v1 = 1 }\naxes = { q2 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] }");
    let f = write(dir.path(), "axes.toml", &model);
    let o = modyn(&["arrange", f.to_str().unwrap(), "--task", TASK, "--top", "1", "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let both: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!((both["orders_total"].as_u64(), both["orders_evaluated"].as_u64()), (Some(240), Some(48)));
    let plain = search(None);
    let q2_axis = |r: &serde_json::Value| {
        let k = r["order"].as_array().unwrap().iter().position(|n| n == "q2").unwrap();
        r["axes"][k].clone()
    };
    let own: Vec<_> = both["ranking"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| q2_axis(r) == serde_json::json!([1.0, 0.0, 0.0]))
        .collect();
    assert_eq!(own.len(), 24);
    for r in plain["ranking"].as_array().unwrap() {
        let same = own.iter().find(|o| o["order"] == r["order"]).unwrap();
        assert_eq!(same["mechanical_work_j"], r["mechanical_work_j"], "{}", r["order"]);
    }
    assert!(both["ranking"].as_array().unwrap().iter().any(|r| q2_axis(r) == serde_json::json!([0.0, 1.0, 0.0])));
}
