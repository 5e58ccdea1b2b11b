//! `eom --emit`: the generated Python, Rust and C, run by their own toolchains, evaluate to what
//! the numeric engine computes (CRBA, the Christoffel Coriolis matrix, the gravity vector) at
//! pseudo-random states, for every shipped chain; the MATLAB too, in GNU Octave. A missing
//! toolchain skips its language with a note on stderr.
//!
//! The generated code is the engine's recursions traced, so this checks the tracer and the
//! writers; that the recursions are the Lagrange equations is checked against the independently
//! derived closed forms in tests/symbolic_chain.rs (and against AD and Pinocchio elsewhere).

mod common;

use common::tool_available;

use std::path::Path;
use std::process::Command;

use modyn::dynamics::chain::{Workspace, coriolis_matrix, crba, gravity};
use modyn::input::model::load;
use modyn::model::ChainModel;
use modyn::model::{Chain, JointKind, Model};
use modyn::samples::SplitMix64;
use modyn::symbolic::{Language, chain_code, emit};

/// The generated code does the engine's arithmetic with the model's numbers folded in (or passed
/// as parameters) and exact identities such as x · 1 = x applied, and its literals are printed
/// round-trip exact, so it agrees with the engine to a few ulps; 1e-12 relative to the
/// quantity's largest entry is far above that while any wrong term is O(1) off.
const TOL: f64 = 1e-12;

/// Every shipped chain.
const MODELS: [&str; 8] = ["pendulum", "planar-2link", "lift", "trttr", "trttr-demining", "trttrr", "r6", "six-module"];

fn chains() -> Vec<Chain> {
    MODELS
        .iter()
        .map(|m| {
            let path =
                Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("models").join(format!("{m}.toml"));
            match load(&path).unwrap().0 {
                Model::Chain(c) => c,
                Model::Vehicle(_) => panic!("{m} is not a chain"),
            }
        })
        .collect()
}

/// A few states of `c`: (q, q̇).
fn states(c: &Chain) -> Vec<(Vec<f64>, Vec<f64>)> {
    let mut rng = SplitMix64(11);
    (0..4)
        .map(|_| {
            let q = c
                .modules
                .iter()
                .map(|m| if m.kind == JointKind::Rotation { 3.0 * rng.sym() } else { 0.5 * rng.sym() })
                .collect();
            let qd = (0..c.dof()).map(|_| 2.0 * rng.sym()).collect();
            (q, qd)
        })
        .collect()
}

/// M (row-major), C (row-major), g at each state by the numeric engine, concatenated.
fn numeric(c: &Chain) -> Vec<Vec<f64>> {
    let model = ChainModel::compile(c);
    let mut ws = Workspace::new(&model);
    let mut cw = Workspace::new(&model);
    states(c)
        .iter()
        .map(|(q, qd)| {
            let mut out: Vec<f64> = crba(&model, &mut ws, q).transpose().as_slice().to_vec();
            out.extend_from_slice(coriolis_matrix(&model, &mut cw, q, qd).transpose().as_slice());
            out.extend_from_slice(gravity(&model, &mut ws, q).as_slice());
            out
        })
        .collect()
}

/// Compares the printed numbers (one per line, states in order, each M, C, g) with [`numeric`].
fn compare(what: &str, c: &Chain, printed: &str) {
    let got: Vec<f64> = printed.split_whitespace().map(|x| x.parse().unwrap()).collect();
    let expect = numeric(c);
    let n = c.dof();
    assert_eq!(got.len(), expect.len() * (2 * n * n + n), "{what} {}: count", c.name);
    for (s, (chunk, want)) in got.chunks(2 * n * n + n).zip(&expect).enumerate() {
        for (range, part) in [(0..n * n, "M"), (n * n..2 * n * n, "C"), (2 * n * n..2 * n * n + n, "g")] {
            let scale = want[range.clone()].iter().fold(1e-300f64, |a, x| a.max(x.abs()));
            for k in range {
                assert!(
                    (chunk[k] - want[k]).abs() <= TOL * scale,
                    "{what} {} state {s}: {part} entry {k}: generated {} vs numeric {} (scale {scale})",
                    c.name,
                    chunk[k],
                    want[k]
                );
            }
        }
    }
}

/// Whether `tool` runs. A missing tool skips its check with a note, unless the space-separated
/// list in `MODYN_REQUIRE_TOOLS` names it (`.ci/run` names the ones every Rust build has), so
/// that a check cannot pass unseen where it was meant to run.
fn run(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(out.status.success(), "{cmd:?} failed:\n{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn list(x: &[f64], open: &str, close: &str) -> String {
    let items: Vec<String> = x.iter().map(|v| format!("{v:?}")).collect();
    format!("{open}{}{close}", items.join(", "))
}

#[test]
fn generated_python_equals_the_numeric_engine() {
    if !tool_available("python3") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for c in chains() {
        for numeric_params in [false, true] {
            let module = format!("eom_{}_{numeric_params}", c.name.replace('-', "_"));
            std::fs::write(
                dir.path().join(format!("{module}.py")),
                emit(&chain_code(&c, numeric_params).unwrap(), Language::Python).unwrap(),
            )
            .unwrap();
            let mut driver = format!("import {module} as e\n");
            for (q, qd) in states(&c) {
                let (q, qd) = (list(&q, "[", "]"), list(&qd, "[", "]"));
                driver.push_str(&format!(
                    "for x in [v for r in e.mass_matrix({q}) for v in r] + [v for r in e.coriolis_matrix({q}, {qd}) \
                     for v in r] + e.gravity({q}):\n    print(repr(float(x)))\n"
                ));
            }
            let printed = run(Command::new("python3").arg("-c").arg(&driver).current_dir(dir.path()));
            compare(&format!("python (numeric params {numeric_params})"), &c, &printed);
        }
    }
}

#[test]
fn generated_rust_compiles_and_equals_the_numeric_engine() {
    if !tool_available("rustc") {
        return;
    }
    // one file, one module per model and variant, one rustc run
    let dir = tempfile::tempdir().unwrap();
    let cs = chains();
    let mut src = String::new();
    let mut main = String::from("fn main() {\n    let show = |x: &[f64]| for v in x { println!(\"{v:?}\"); };\n");
    for (k, c) in cs.iter().enumerate() {
        for numeric_params in [false, true] {
            let m = format!("m{k}_{numeric_params}");
            src.push_str(&format!(
                "#[allow(dead_code)]\nmod {m} {{\n{}}}\n",
                emit(&chain_code(c, numeric_params).unwrap(), Language::Rust).unwrap()
            ));
            let p = if numeric_params { String::new() } else { format!(", &{m}::Params::default()") };
            for (q, qd) in states(c) {
                let (q, qd) = (list(&q, "[", "]"), list(&qd, "[", "]"));
                main.push_str(&format!(
                    "    show({m}::mass_matrix(&{q}{p}).as_flattened());\n    show({m}::coriolis_matrix(&{q}, \
                     &{qd}{p}).as_flattened());\n    show(&{m}::gravity(&{q}{p}));\n"
                ));
            }
        }
    }
    src.push_str(&main);
    src.push_str("}\n");
    let file = dir.path().join("emitted.rs");
    std::fs::write(&file, &src).unwrap();
    let exe = dir.path().join("emitted");
    run(Command::new("rustc").args(["--edition", "2021", "-C", "opt-level=0", "-o"]).arg(&exe).arg(&file));
    let printed = run(&mut Command::new(&exe));
    // split the output by model and variant: each prints states × (2n² + n) numbers
    let mut numbers = printed.lines();
    for c in &cs {
        let n = c.dof();
        let per = states(c).len() * (2 * n * n + n);
        for numeric_params in [false, true] {
            let chunk: Vec<&str> = numbers.by_ref().take(per).collect();
            compare(&format!("rust (numeric params {numeric_params})"), c, &chunk.join("\n"));
        }
    }
}

#[test]
fn generated_c_compiles_and_equals_the_numeric_engine() {
    if !tool_available("cc") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for c in chains() {
        let n = c.dof();
        for numeric_params in [false, true] {
            let mut src = emit(&chain_code(&c, numeric_params).unwrap(), Language::C).unwrap();
            src.push_str(&format!(
                "#include <stdio.h>\nstatic void show(const double *x, int k) {{ for (int i = 0; i < k; ++i) \
                 printf(\"%.17g\\n\", x[i]); }}\nint main(void) {{\n    double m[{n}][{n}], c[{n}][{n}], g[{n}];\n"
            ));
            let p = if numeric_params { "" } else { ", &modyn_default_params" };
            for (q, qd) in states(&c) {
                let (q, qd) = (list(&q, "{", "}"), list(&qd, "{", "}"));
                src.push_str(&format!(
                    "    {{ const double q[{n}] = {q}, qd[{n}] = {qd};\n      mass_matrix(q{p}, m); \
                     coriolis_matrix(q, qd{p}, c); gravity(q{p}, g);\n      show(&m[0][0], {nn}); show(&c[0][0], \
                     {nn}); show(g, {n}); }}\n",
                    nn = n * n
                ));
            }
            src.push_str("    return 0;\n}\n");
            let file = dir.path().join(format!("{}_{numeric_params}.c", c.name));
            std::fs::write(&file, &src).unwrap();
            let exe = dir.path().join(format!("{}_{numeric_params}", c.name));
            run(Command::new("cc")
                .args(["-std=c99", "-Wall", "-Werror", "-Wno-unused", "-o"])
                .arg(&exe)
                .arg(&file)
                .arg("-lm"));
            compare(&format!("c (numeric params {numeric_params})"), &c, &run(&mut Command::new(&exe)));
        }
    }
}

#[test]
fn generated_matlab_has_the_three_functions_and_one_based_indices() {
    let path = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("models/planar-2link.toml");
    let Model::Chain(c) = load(&path).unwrap().0 else { panic!() };
    let text = emit(&chain_code(&c, false).unwrap(), Language::Matlab).unwrap();
    assert!(text.starts_with("function [M, C, G] = planar_2link_eom(q, qd, p)\n"), "{text}");
    for f in
        ["function out = mass_matrix(q, p)", "function out = coriolis_matrix(q, qd, p)", "function out = gravity(q, p)"]
    {
        assert!(text.contains(f), "{f}\n{text}");
    }
    assert!(text.contains("cos_q2 = cos(q(2));") && !text.contains("q[") && !text.contains("q(0)"), "{text}");
}

#[test]
fn generated_matlab_runs_in_octave_and_equals_the_numeric_engine() {
    if !tool_available("octave-cli") {
        return;
    }
    // one directory and one Octave run per parameter mode: both variants' functions share a name
    for numeric_params in [false, true] {
        let dir = tempfile::tempdir().unwrap();
        let mut driver = String::new();
        for c in chains() {
            let text = emit(&chain_code(&c, numeric_params).unwrap(), Language::Matlab).unwrap();
            let name = text["function [M, C, G] = ".len()..text.find('(').unwrap()].to_string();
            std::fs::write(dir.path().join(format!("{name}.m")), &text).unwrap();
            for (q, qd) in states(&c) {
                let (q, qd) = (list(&q, "[", "]'"), list(&qd, "[", "]'"));
                // M' and C' flatten column-major into M's and C's rows; the defaults of p apply
                driver.push_str(&format!("[M, C, G] = {name}({q}, {qd}); printf('%.17g\\n', M', C', G);\n"));
            }
        }
        let printed = run(Command::new("octave-cli")
            .args(["--no-gui", "--quiet", "--norc", "--eval", &driver])
            .current_dir(dir.path()));
        let mut numbers = printed.lines();
        for c in chains() {
            let n = c.dof();
            let chunk: Vec<&str> = numbers.by_ref().take(states(&c).len() * (2 * n * n + n)).collect();
            compare(&format!("octave (numeric params {numeric_params})"), &c, &chunk.join("\n"));
        }
    }
}

#[test]
fn cli_emits_python_with_numeric_params() {
    let out = Command::new(env!("CARGO_BIN_EXE_modyn"))
        .args(["eom", "models/pendulum.toml", "--emit", "python", "--numeric-params"])
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("def mass_matrix(q):") && text.contains("def coriolis_matrix(q, qd):"), "{text}");
    assert!(text.contains("def gravity(q):"), "{text}");
    // --numeric-params alone is a user error, not a silent no-op
    let out = Command::new(env!("CARGO_BIN_EXE_modyn"))
        .args(["eom", "models/pendulum.toml", "--numeric-params"])
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn generated_code_grows_like_the_recursions_not_like_the_closed_forms() {
    // serial_chain uses rotated frames, full inertia tensors and all three axes: the case whose
    // expanded closed forms explode (the six-module chain's were 297 MB of Rust). Traced, C is
    // the costliest function at O(n²) spatial operations, so doubling n should about quadruple
    // the text, never more than 5×.
    let bytes = |n: usize| {
        let chain = modyn::samples::serial_chain(n);
        [false, true].map(|numeric| emit(&chain_code(&chain, numeric).unwrap(), Language::Rust).unwrap().len())
    };
    let (b8, b16) = (bytes(8), bytes(16));
    for k in 0..2 {
        let growth = b16[k] as f64 / b8[k] as f64;
        assert!((2.0..5.0).contains(&growth), "numeric {}: {} → {} bytes ({growth:.2}×)", k == 1, b8[k], b16[k]);
    }
    let six = chains().into_iter().find(|c| c.name == "six-module").unwrap();
    let text = emit(&chain_code(&six, false).unwrap(), Language::Rust).unwrap();
    assert!(text.len() < 100_000, "six-module: {} bytes", text.len());
}

/// Fix 11: generated names follow the model's coordinate names (in planar-2link `cos_q1` once
/// held the cosine of the coordinate named q2), and 1 − (1 − cos q) folds to cos q.
#[test]
fn generated_names_follow_the_coordinates_and_identities_fold() {
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let Model::Chain(c) = load(&root.join("models/planar-2link.toml")).unwrap().0 else { panic!() };
    let text = emit(&chain_code(&c, false).unwrap(), Language::Python).unwrap();
    let mass = text.split("def mass_matrix").nth(1).unwrap().split("def coriolis_matrix").next().unwrap();
    assert!(mass.contains("cos_q2 = math.cos(q[1])") && !mass.contains("cos_q1"), "M depends on q2 only: {mass}");
    for name in ["planar-2link", "trttr", "r6", "trttr-demining", "six-module"] {
        let Model::Chain(c) = load(&root.join(format!("models/{name}.toml"))).unwrap().0 else { panic!() };
        for numeric in [false, true] {
            let text = emit(&chain_code(&c, numeric).unwrap(), Language::C).unwrap();
            assert!(!text.contains("1.0 - (1.0 -"), "{name}: {text}");
            for m in &c.modules {
                if m.kind == modyn::model::JointKind::Rotation && text.contains(&format!("cos_{} ", m.name)) {
                    let k = c.modules.iter().position(|o| o.name == m.name).unwrap();
                    assert!(text.contains(&format!("cos_{} = cos(q[{k}])", m.name)), "{name}: {}", m.name);
                }
            }
        }
    }
}
