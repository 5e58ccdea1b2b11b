//! Chain model files (`kind = "chain"`): the shipped models load, bad input is refused clearly,
//! the rpy convention is URDF's, the benchmark chains equal the performance anchors' tables and
//! seed 000's model reproduces the paper's eq 7.

mod common;

use common::{modyn, root, stderr};

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, Vector3};

use modyn::input::SourceFile;
use modyn::input::builtin;
use modyn::model::{Chain, JointKind, Model};

fn load_chain(path: &Path) -> Chain {
    match modyn::input::model::load(path) {
        Ok((Model::Chain(c), _)) => c,
        Ok((Model::Vehicle(_), _)) => panic!("{} is not a chain", path.display()),
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

fn parse_chain(text: &str) -> Chain {
    match modyn::input::model::parse(&SourceFile::from_text("t.toml", text)) {
        Ok((Model::Chain(c), _)) => c,
        Ok(_) => panic!("not a chain"),
        Err(e) => panic!("{e}"),
    }
}

const DEMINING: &str = "models/trttr-demining.toml";

fn demining_text() -> String {
    std::fs::read_to_string(root().join(DEMINING)).unwrap()
}

/// The chain models in `models/` (every file there whose kind is "chain").
fn shipped_chain_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("models"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .filter(|p| std::fs::read_to_string(p).unwrap().lines().any(|l| l.trim() == "kind = \"chain\""))
        .collect();
    files.sort();
    files
}

#[test]
fn every_shipped_chain_model_loads_and_checks() {
    let files = shipped_chain_files();
    let names: Vec<String> = files.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    for expected in [
        "trttr.toml",
        "trttrr.toml",
        "r6.toml",
        "planar-2link.toml",
        "pendulum.toml",
        "trttr-demining.toml",
        "six-module.toml",
    ] {
        assert!(names.iter().any(|n| n == expected), "{expected} not shipped: {names:?}");
    }
    for (path, name) in files.iter().zip(&names) {
        let (model, warnings) = modyn::input::model::load(path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(warnings.is_empty(), "{name}: {warnings:?}");
        let Model::Chain(c) = model else { panic!("{name} is not a chain") };
        assert_eq!(c.name, name.trim_end_matches(".toml"), "the name key matches the file name");
        for m in &c.modules {
            assert!((m.axis.norm() - 1.0).abs() < 1e-15, "{name}: {} axis not unit", m.name);
        }
        // the built-in copy is the file
        assert_eq!(builtin::chain(name).as_ref(), Some(&c), "{name}: builtin::CHAINS is out of date");
        let o = modyn(&["check", path.to_str().unwrap()]);
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        assert!(
            out.contains("ok — serial chain")
                && out.contains(&format!("`{}`", c.name))
                && out.contains(&format!(" {} ", c.kinds()))
                && out.contains(&format!("total mass {} kg", c.total_mass_kg())),
            "{name}: {out}"
        );
    }
    assert_eq!(builtin::CHAINS.len(), files.len(), "builtin::CHAINS lists every shipped chain");
}

#[test]
fn check_summarises_seed_000s_robot() {
    let o = modyn(&["check", DEMINING]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.contains("`trttr-demining`: 5 modules TRTTR (v1, q1, v2, v3, q2), total mass 166.88 kg"), "{out}");
}

#[test]
fn a_vehicle_scenario_on_a_chain_is_refused_with_the_key() {
    for verb in ["simulate", "check"] {
        let o = modyn(&[verb, DEMINING, "--scenario", "scenarios/case1.toml"]);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(stderr(&o).contains("scenarios/case1.toml:") && stderr(&o).contains("unknown field"), "{}", stderr(&o));
    }
    let o = modyn(&["check", DEMINING, "--scenario", "scenarios/trttr-free.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("chain scenario `trttr-free`"));
}

/// 1-based number of the first line of `text` containing `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap_or_else(|| panic!("`{needle}` not in the file")) + 1
}

/// Each bad chain gives exit code 1 and one message with file, line, key, value and expectation.
#[test]
fn check_reports_every_kind_of_bad_chain_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let good = demining_text();
    let first_module = good.find("[[modules]]").unwrap();
    let m4_header = "[[modules]]                              # module 4";
    // (file name, content, text on the offending line (None: line 1), needles in the message)
    let edit = |from: &str, to: &str| {
        assert!(good.contains(from), "`{from}` not in {DEMINING}");
        good.replacen(from, to, 1)
    };
    let q1_axis = "axis = [0.0, 0.0, 1.0]                   # vertical, counter-clockwise seen from above";
    let cases: Vec<(&str, String, Option<&str>, Vec<&str>)> = vec![
        (
            "zero_axis",
            edit(q1_axis, "axis = [0.0, 0.0, 0.0]"),
            Some("axis = [0.0, 0.0, 0.0]"),
            vec!["key `modules[1].axis` = [0.0, 0.0, 0.0]", "non-zero joint axis"],
        ),
        (
            "tiny_axis",
            edit(q1_axis, "axis = [0.0, 1e-13, 0.0]"),
            Some("axis = [0.0, 1e-13, 0.0]"),
            vec!["key `modules[1].axis` = [0.0, 1e-13, 0.0]", "non-zero joint axis"],
        ),
        (
            "zero_mass",
            edit("mass_kg = 43.0", "mass_kg = 0.0"),
            Some("mass_kg = 0.0"),
            vec!["key `modules[2].mass_kg` = 0.0", "positive mass"],
        ),
        (
            "negative_mass",
            edit("mass_kg = 7.72", "mass_kg = -7.72"),
            Some("mass_kg = -7.72"),
            vec!["key `modules[4].mass_kg` = -7.72", "positive mass"],
        ),
        (
            "nan_mass",
            edit("mass_kg = 41.0", "mass_kg = nan"),
            Some("mass_kg = nan"),
            vec!["key `modules[0].mass_kg` = nan", "finite"],
        ),
        (
            "indefinite",
            edit("inertia_kg_m2 = [1.342, 0.103, 1.342]", "inertia_kg_m2 = [1.342, -0.103, 1.342]"),
            Some("inertia_kg_m2 = [1.342, -0.103"),
            vec!["key `modules[2].inertia_kg_m2` = [1.342, -0.103, 1.342]", "positive definite"],
        ),
        (
            "zero_inertia",
            edit("inertia_kg_m2 = [0.0322, 0.0402, 0.0209]", "inertia_kg_m2 = [0.0322, 0.0, 0.0209]"),
            Some("inertia_kg_m2 = [0.0322, 0.0,"),
            vec!["key `modules[4].inertia_kg_m2`", "positive definite"],
        ),
        (
            "triangle",
            edit("inertia_kg_m2 = [1.342, 0.103, 1.342]", "inertia_kg_m2 = [1.342, 0.103, 3.342]"),
            Some("inertia_kg_m2 = [1.342, 0.103, 3.342]"),
            vec!["key `modules[2].inertia_kg_m2` = [1.342, 0.103, 3.342]", "triangle inequality"],
        ),
        (
            "products",
            edit(
                "inertia_kg_m2 = [0.659, 0.659, 0.0507]",
                "inertia_kg_m2 = [0.659, 0.659, 0.0507]\ninertia_products_kg_m2 = [0.0, 0.3, 0.0]",
            ),
            Some("inertia_products_kg_m2"),
            vec!["key `modules[3].inertia_products_kg_m2` = [0.0, 0.3, 0.0]", "positive definite"],
        ),
        (
            "nan_com",
            edit("com_m = [0.0, 0.0, -0.10]", "com_m = [0.0, nan, -0.10]"),
            Some("com_m = [0.0, nan"),
            vec!["key `modules[4].com_m[1]` = nan", "finite"],
        ),
        (
            "inf_gravity",
            edit("gravity_m_s2 = [0.0, 0.0, -9.81]", "gravity_m_s2 = [0.0, 0.0, -inf]"),
            Some("= [0.0, 0.0, -inf]"),
            vec!["key `gravity_m_s2[2]` = -inf", "finite"],
        ),
        (
            "inf_placement",
            edit("placement_m = [0.0, 0.30, 0.0]", "placement_m = [0.0, inf, 0.0]"),
            Some("placement_m = [0.0, inf"),
            vec!["key `modules[3].placement_m[1]` = inf", "finite"],
        ),
        (
            "nan_rpy",
            edit(
                "placement_m = [0.0, 0.30, 0.0]",
                "placement_m = [0.0, 0.30, 0.0]\nplacement_rpy_deg = [nan, 0.0, 0.0]",
            ),
            Some("placement_rpy_deg"),
            vec!["key `modules[3].placement_rpy_deg[0]` = nan", "finite"],
        ),
        (
            "short_placement",
            edit("placement_m = [0.0, 0.04, 0.25]", "placement_m = [0.04, 0.25]"),
            Some("[0.04, 0.25]"),
            vec!["key `modules[2].placement_m` = [0.04, 0.25]", "expected 3 numbers", "got 2"],
        ),
        (
            "long_axis",
            edit(q1_axis, "axis = [0.0, 0.0, 1.0, 0.0]"),
            Some("axis = [0.0, 0.0, 1.0, 0.0]"),
            vec!["key `modules[1].axis` = [0.0, 0.0, 1.0, 0.0]", "expected 3 numbers", "got 4"],
        ),
        (
            "short_inertia",
            edit("inertia_kg_m2 = [0.931, 0.624, 1.401]", "inertia_kg_m2 = [0.931, 0.624]"),
            Some("inertia_kg_m2 = [0.931, 0.624]"),
            vec!["key `modules[0].inertia_kg_m2` = [0.931, 0.624]", "expected 3 numbers"],
        ),
        (
            "short_products",
            edit(
                "inertia_kg_m2 = [0.931, 0.624, 1.401]",
                "inertia_kg_m2 = [0.931, 0.624, 1.401]\ninertia_products_kg_m2 = [0.0]",
            ),
            Some("inertia_products_kg_m2"),
            vec!["key `modules[0].inertia_products_kg_m2` = [0.0]", "expected 3 numbers"],
        ),
        (
            "short_gravity",
            edit("gravity_m_s2 = [0.0, 0.0, -9.81]", "gravity_m_s2 = [-9.81]"),
            Some("gravity_m_s2"),
            vec!["key `gravity_m_s2` = [-9.81]", "expected 3 numbers"],
        ),
        (
            "duplicate_name",
            edit("name = \"v3\"", "name = \"v2\" # again"),
            Some("# again"),
            vec!["key `modules[3].name` = \"v2\"", "unique", "modules[2]"],
        ),
        (
            "digit_name",
            edit("name = \"v3\"", "name = \"3v\""),
            Some("name = \"3v\""),
            vec!["key `modules[3].name` = \"3v\"", "identifier"],
        ),
        (
            "dash_name",
            edit("name = \"q2\"", "name = \"q-2\""),
            Some("name = \"q-2\""),
            vec!["key `modules[4].name` = \"q-2\"", "identifier"],
        ),
        (
            "empty_name",
            edit("name = \"q2\"", "name = \"\""),
            Some("name = \"\""),
            vec!["key `modules[4].name` = \"\"", "non-empty"],
        ),
        (
            "dot_name",
            edit("name = \"v3\"", "name = \"v3_dot\""),
            Some("v3_dot"),
            vec!["key `modules[3].name` = \"v3_dot\"", "_dot"],
        ),
        (
            "ddot_name",
            edit("name = \"v1\"", "name = \"v1_ddot\""),
            Some("v1_ddot"),
            vec!["key `modules[0].name` = \"v1_ddot\"", "_ddot"],
        ),
        (
            "unknown_module_key",
            edit("name = \"v3\"", "name = \"v3\"\nmass_g = 3"),
            Some("mass_g"),
            vec!["key `modules[3].mass_g`", "unknown field"],
        ),
        (
            "unknown_top_key",
            edit("kind = \"chain\"", "kind = \"chain\"\ngravity = 9.81"),
            Some("gravity = 9.81"),
            vec!["key `gravity`", "unknown field"],
        ),
        (
            "missing_module_key",
            edit("mass_kg = 30.41", ""),
            Some(m4_header),
            vec!["key `modules[3]`", "missing field `mass_kg`"],
        ),
        (
            "bad_joint_kind",
            edit("kind = \"translation\"", "kind = \"prismatic\""),
            Some("kind = \"prismatic\""),
            vec!["key `modules[0].kind` = \"prismatic\"", "rotation", "translation"],
        ),
        (
            "wrong_type",
            edit("mass_kg = 43.0", "mass_kg = \"43 kg\""),
            Some("43 kg"),
            vec!["modules[2].mass_kg", "\"43 kg\"", "expected"],
        ),
        (
            "no_modules",
            good[..first_module].to_string() + "modules = []\n",
            Some("modules = []"),
            vec!["key `modules` = []", "at least one module"],
        ),
        ("missing_modules", good[..first_module].to_string(), None, vec!["key `modules`", "at least one module"]),
        // [modules.drive]
        (
            "unknown_transmission",
            edit("transmission = \"gearbox\"", "transmission = \"belt\""),
            Some("transmission = \"belt\""),
            vec!["key `modules[1].drive.transmission` = \"belt\"", "unknown transmission `belt`"],
        ),
        (
            "screw_on_a_rotation",
            edit("transmission = \"gearbox\"\nratio = 100.0\nefficiency = 0.9", "transmission = \"ball-screw\" # q1"),
            Some("transmission = \"ball-screw\" # q1"),
            vec!["key `modules[1].drive.transmission`", "drives a translation module, but this module is a rotation"],
        ),
        (
            "setting_of_another_transmission",
            edit("ratio = 100.0", "ratio = 100.0\nlead_m = 0.01"),
            Some("lead_m = 0.01"),
            vec!["key `modules[1].drive.lead_m` = 0.01", "not a setting of a `gearbox` transmission"],
        ),
        (
            "missing_setting",
            edit("ratio = 100.0\n", ""),
            Some("transmission = \"gearbox\""),
            vec!["key `modules[1].drive.ratio`", "needs `ratio`"],
        ),
        (
            "efficiency_above_one",
            edit("\nefficiency = 0.9", "\nefficiency = 1.2"),
            Some("efficiency = 1.2"),
            vec!["key `modules[1].drive.efficiency` = 1.2", "(0, 1]"],
        ),
        (
            "negative_lead",
            edit("lead_m = 0.008", "lead_m = -0.008"),
            Some("lead_m = -0.008"),
            vec!["key `modules[0].drive.lead_m` = -0.008", "positive"],
        ),
        (
            "ball_larger_than_the_screw",
            edit("ball_diameter_m = 0.0055", "ball_diameter_m = 0.05"),
            Some("ball_diameter_m = 0.05"),
            vec!["key `modules[0].drive.ball_diameter_m` = 0.05", "below `pitch_diameter_m`"],
        ),
        (
            "contact_angle_90",
            edit("contact_angle_deg = 30.0", "contact_angle_deg = 90.0"),
            Some("contact_angle_deg = 90.0"),
            vec!["key `modules[0].drive.contact_angle_deg` = 90.0", "(0°, 90°)"],
        ),
        (
            "bad_fixity",
            edit("end_fixity = \"fixed-supported\"", "end_fixity = \"clamped\""),
            Some("end_fixity = \"clamped\""),
            vec!["key `modules[0].drive.end_fixity` = \"clamped\"", "`fixed-free`"],
        ),
        // [operating_point]
        (
            "unknown_state_variable",
            edit("v1_ddot = 1.0", "v9_ddot = 1.0"),
            Some("v9_ddot = 1.0"),
            vec!["key `operating_point.v9_ddot`", "not a state variable", "v1_ddot"],
        ),
        (
            "nan_state_variable",
            edit("v2_dot = 0.4", "v2_dot = nan"),
            Some("v2_dot = nan"),
            vec!["key `operating_point.v2_dot` = nan", "finite"],
        ),
    ];
    for (name, content, line_text, needles) in &cases {
        assert_ne!(content, &good, "{name}: the replacement did not apply");
        let path = dir.path().join(format!("{name}.toml"));
        std::fs::write(&path, content).unwrap();
        let o = modyn(&["check", path.to_str().unwrap()]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        let line = line_text.map_or(1, |t| line_of(content, t));
        assert!(err.contains(&format!("{name}.toml:{line}:")), "{name}: no file name and line {line} in {err}");
        for n in needles {
            assert!(err.contains(n), "{name}: `{n}` missing from: {err}");
        }
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert_eq!(err.lines().filter(|l| l.starts_with("error:")).count(), 1, "{name}: one error: {err}");
    }
}

/// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll) (rotations about the fixed axes x, then y, then z).
#[test]
fn placement_rpy_is_urdfs_rz_ry_rx() {
    let rx = |a: f64| Matrix3::new(1.0, 0.0, 0.0, 0.0, a.cos(), -a.sin(), 0.0, a.sin(), a.cos());
    let ry = |a: f64| Matrix3::new(a.cos(), 0.0, a.sin(), 0.0, 1.0, 0.0, -a.sin(), 0.0, a.cos());
    let rz = |a: f64| Matrix3::new(a.cos(), -a.sin(), 0.0, a.sin(), a.cos(), 0.0, 0.0, 0.0, 1.0);
    let model = |rpy: [f64; 3]| {
        parse_chain(&format!(
            "kind = \"chain\"\ngravity_m_s2 = [0.0, 0.0, -9.81]\n[[modules]]\nname = \"a\"\nkind = \"rotation\"\n\
             axis = [0.0, 0.0, 1.0]\nplacement_m = [0.0, 0.0, 0.0]\nplacement_rpy_deg = [{}, {}, {}]\nmass_kg = 1.0\n\
             com_m = [0.0, 0.0, 0.0]\ninertia_kg_m2 = [1.0, 1.0, 1.0]\n",
            rpy[0], rpy[1], rpy[2]
        ))
        .modules[0]
            .placement_rotation
    };
    for rpy in [[30.0, 0.0, 0.0], [0.0, 40.0, 0.0], [0.0, 0.0, 50.0], [10.0, -20.0, 30.0], [170.0, 80.0, -135.0]] {
        let [r, p, y] = rpy.map(f64::to_radians);
        let urdf = rz(y) * ry(p) * rx(r);
        let got = model(rpy);
        assert!((got.matrix() - urdf).abs().max() < 1e-15, "rpy {rpy:?}: {got} vs {urdf}");
        // nalgebra's own reading of the same angles
        assert!((got.matrix() - Rotation3::from_euler_angles(r, p, y).matrix()).abs().max() < 1e-15);
    }
    // the order, by hand: roll 90° then yaw 90° (about the fixed axes) takes x to y and z to x
    let r = model([90.0, 0.0, 90.0]);
    assert!((r * Vector3::x() - Vector3::y()).norm() < 1e-15);
    assert!((r * Vector3::z() - Vector3::x()).norm() < 1e-15);
    // no rpy: identity
    assert_eq!(load_chain(&root().join("models/trttr.toml")).modules[1].placement_rotation, Rotation3::identity());
}

#[test]
fn axes_are_normalised_and_inertia_products_placed() {
    let c = load_chain(&root().join("models/six-module.toml"));
    let boom = &c.modules[3];
    assert_eq!(boom.axis, Vector3::x(), "[2, 0, 0] normalised");
    assert!((c.modules[4].axis - Vector3::new(0.0, 0.6, 0.8)).norm() < 1e-15);
    let i = c.modules[0].body.inertia_kg_m2;
    assert_eq!(i, Matrix3::new(0.08, 0.002, -0.001, 0.002, 0.07, 0.0015, -0.001, 0.0015, 0.05));
    assert_eq!(c.modules.iter().map(|m| m.kind).filter(|k| *k == JointKind::Translation).count(), 2);
    assert!(c.modules.iter().filter(|m| m.placement_rotation != Rotation3::identity()).count() >= 4);
}

#[test]
fn textbook_models_have_their_stated_numbers() {
    let p = load_chain(&root().join("models/planar-2link.toml"));
    assert_eq!(p.gravity_m_s2, Vector3::new(0.0, -9.81, 0.0));
    let [l1, l2] = [&p.modules[0], &p.modules[1]];
    assert_eq!((l1.body.mass_kg, l2.body.mass_kg), (2.0, 1.5));
    assert_eq!((l1.body.com_m, l2.body.com_m), (Vector3::new(0.5, 0.0, 0.0), Vector3::new(0.4, 0.0, 0.0)));
    assert_eq!(l2.placement_m, Vector3::new(1.0, 0.0, 0.0));
    assert!((l1.body.inertia_kg_m2[(2, 2)] - 2.0 * 1.0 / 12.0).abs() < 1e-16);
    assert!((l2.body.inertia_kg_m2[(2, 2)] - 1.5 * 0.8 * 0.8 / 12.0).abs() < 1e-16);
    assert!(p.modules.iter().all(|m| m.kind == JointKind::Rotation && m.axis == Vector3::z()));
    let q = load_chain(&root().join("models/pendulum.toml"));
    assert_eq!((q.dof(), q.modules[0].body.mass_kg, q.modules[0].body.com_m.norm()), (1, 1.0, 0.5));
    assert!(q.modules[0].body.inertia_kg_m2.max() <= 1e-6);
}

/// Every number of `../shared/bench/anchors/models/NAME.txt` equals `models/NAME.toml`'s. The
/// anchors are outside the repository (read-only, absent in CI): skipped silently without them.
#[test]
fn benchmark_chains_equal_the_performance_anchors_tables() {
    let dir = root().join("../shared/bench/anchors/models");
    let Ok(entries) = std::fs::read_dir(&dir) else { return };
    let mut tables: Vec<PathBuf> =
        entries.map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "txt")).collect();
    tables.sort();
    for table in &tables {
        let name = table.file_stem().unwrap().to_string_lossy().into_owned();
        let c = load_chain(&root().join(format!("models/{name}.toml")));
        assert_eq!(c.name, name);
        assert_eq!(c.gravity_m_s2, Vector3::new(0.0, 0.0, -9.81), "{name}");
        let text = std::fs::read_to_string(table).unwrap();
        let mut lines = text.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
        let count: usize = lines.next().unwrap().trim().parse().unwrap();
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split_whitespace().collect()).collect();
        assert_eq!((rows.len(), c.dof()), (count, count), "{name}: number of modules");
        for (i, (row, m)) in rows.iter().zip(&c.modules).enumerate() {
            let at = format!("{name} module {i}");
            assert_eq!(row.len(), 12, "{at}: type axis px py pz mass cx cy cz ixx iyy izz");
            let n: Vec<f64> = row[2..].iter().map(|s| s.parse().unwrap()).collect();
            let kind = match row[0] {
                "P" => JointKind::Translation,
                "R" => JointKind::Rotation,
                t => panic!("{at}: type {t}"),
            };
            let axis = match row[1] {
                "x" => Vector3::x(),
                "y" => Vector3::y(),
                "z" => Vector3::z(),
                a => panic!("{at}: axis {a}"),
            };
            assert_eq!(m.name, format!("q{}", i + 1), "{at}");
            assert_eq!(m.kind, kind, "{at}");
            assert_eq!(m.axis, axis, "{at}");
            assert_eq!(m.placement_m, Vector3::new(n[0], n[1], n[2]), "{at}: placement");
            assert_eq!(m.placement_rotation, Rotation3::identity(), "{at}: translation-only placement");
            assert_eq!(m.body.mass_kg, n[3], "{at}: mass");
            assert_eq!(m.body.com_m, Vector3::new(n[4], n[5], n[6]), "{at}: com");
            assert_eq!(m.body.inertia_kg_m2, Matrix3::from_diagonal(&Vector3::new(n[7], n[8], n[9])), "{at}: inertia");
        }
    }
}

/// World pose of each module's frame at q (the file format's convention, independently of the
/// dynamics engine): T_i = T_{i−1} · placement_i · joint_i(q_i).
fn module_frames(chain: &Chain, q: &[f64]) -> Vec<Isometry3<f64>> {
    let mut t = Isometry3::identity();
    let mut frames = Vec::new();
    for (m, &qi) in chain.modules.iter().zip(q) {
        let placement = Isometry3::from_parts(Translation3::from(m.placement_m), m.placement_rotation.into());
        let joint = match m.kind {
            JointKind::Rotation => Isometry3::from_parts(
                Translation3::identity(),
                Rotation3::from_axis_angle(&Unit::new_normalize(m.axis), qi).into(),
            ),
            JointKind::Translation => Isometry3::translation(qi * m.axis.x, qi * m.axis.y, qi * m.axis.z),
        };
        t = t * placement * joint;
        frames.push(t);
    }
    frames
}

fn com_world(chain: &Chain, q: &[f64], i: usize) -> Vector3<f64> {
    (module_frames(chain, q)[i] * Point3::from(chain.modules[i].body.com_m)).coords
}

/// Seed 000's eq 7: the speed of module 3's centre of mass, with l3 = 0.04 m, at many states.
#[test]
fn trttr_demining_reproduces_eq_7() {
    let c = builtin::trttr_demining();
    assert_eq!(c.coordinate_names(), ["v1", "q1", "v2", "v3", "q2"]);
    assert_eq!(c.kinds(), "TRTTR");
    let masses: Vec<f64> = c.modules.iter().map(|m| m.body.mass_kg).collect();
    assert_eq!(masses, [41.0, 44.75, 43.0, 30.41, 7.72], "section 4's m1..m5");
    assert_eq!(c.modules[0].axis, Vector3::y(), "v1 along y0");
    assert_eq!(c.modules[1].axis, Vector3::z(), "q1 about the vertical");
    let l3 = 0.04;
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = |lo: f64, hi: f64| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        lo + (hi - lo) * (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..200 {
        let q: Vec<f64> = (0..5).map(|_| uniform(-3.0, 3.0)).collect();
        let qd: Vec<f64> = (0..5).map(|_| uniform(-2.0, 2.0)).collect();
        // velocity of module 3's centre of mass by central differences along q̇
        let h = 1e-5;
        let at = |s: f64| com_world(&c, &q.iter().zip(&qd).map(|(q, qd)| q + s * qd).collect::<Vec<_>>(), 2);
        let v03 = (at(h) - at(-h)) / (2.0 * h);
        let [v1d, q1d, v2d] = [qd[0], qd[1], qd[2]];
        let (q1, v2) = (q[1], q[2]);
        let eq7 = v1d.powi(2) + v2d.powi(2) + q1d.powi(2) * (l3 + v2).powi(2) + 2.0 * v1d * v2d * q1.cos()
            - 2.0 * v1d * q1d * (l3 + v2) * q1.sin();
        assert!(
            (v03.norm_squared() - eq7).abs() < 1e-8 * (1.0 + eq7),
            "q {q:?} q̇ {qd:?}: {} vs {eq7}",
            v03.norm_squared()
        );
        // and the geometry behind it: module 3's centre of mass is l3 + v2 from the q1 axis
        let frames = module_frames(&c, &q);
        let axis_point = frames[1].translation.vector;
        let r = com_world(&c, &q, 2) - axis_point;
        assert!((Vector3::new(r.x, r.y, 0.0).norm() - (l3 + v2).abs()).abs() < 1e-12);
    }
}
