//! Speed of the chain algorithms, measured the way `../shared/bench/anchors` measures Pinocchio
//! and MuJoCo: the same 1000 pseudo-random states (splitmix64, seed 42; q in ±π rad or ±0.5 m,
//! q̇ in ±2, q̈ in ±5, τ in ±10), cycled through; 7 repetitions of 10⁶ calls, repetitions
//! interleaved across algorithms; median ns per call (wall clock). Then the cost growth with
//! the number of modules (2 to 64), and inverse dynamics along a 1000-sample task. Prints one
//! `modyn/MODEL/ALGORITHM ns_per_call` line each, the anchors' format, and writes them to
//! `target/modyn-bench/dynamics.txt`.
//!
//! For paired runs beside the anchors' binaries (`bench/pair_anchors.sh`), environment
//! variables narrow a run to the anchors' models and shorten it: `MODYN_BENCH_MODEL` (one of
//! trttr, trttrr, r6, exactly), `MODYN_BENCH_ONLY` (algorithms, comma-separated),
//! `MODYN_BENCH_CALLS` and `MODYN_BENCH_REPS`. Nothing is written to `dynamics.txt` then.

use std::hint::black_box;
use std::time::Instant;

use modyn::dynamics::chain::{
    Workspace, bias, coriolis_matrix, crba, forward, gravity, kinetic_energy, potential_energy, rnea,
};
use modyn::model::{Chain, ChainModel, JointKind, Model};
use modyn::motion::inverse::{TaskForces, inverse};
use modyn::samples::SplitMix64;
use modyn::symbolic::tape::InverseTape;

struct Samples {
    q: Vec<Vec<f64>>,
    v: Vec<Vec<f64>>,
    a: Vec<Vec<f64>>,
    tau: Vec<Vec<f64>>,
}

fn samples(chain: &Chain, count: usize) -> Samples {
    let mut r = SplitMix64(42);
    let mut s = Samples { q: vec![], v: vec![], a: vec![], tau: vec![] };
    for _ in 0..count {
        let mut draw =
            |scale: &dyn Fn(usize) -> f64| (0..chain.dof()).map(|i| r.sym() * scale(i)).collect::<Vec<f64>>();
        let q = draw(&|i| if chain.modules[i].kind == JointKind::Translation { 0.5 } else { std::f64::consts::PI });
        let v = draw(&|_| 2.0);
        let a = draw(&|_| 5.0);
        let tau = draw(&|_| 10.0);
        s.q.push(q);
        s.v.push(v);
        s.a.push(a);
        s.tau.push(tau);
    }
    s
}

type Algorithm<'a> = (&'static str, Box<dyn FnMut(usize) + 'a>);

/// Median ns per call of each algorithm: `reps` rounds of `calls` calls, interleaved.
fn time(algorithms: &mut [Algorithm], reps: usize, calls: usize) -> Vec<f64> {
    let mut times = vec![Vec::new(); algorithms.len()];
    for rep in 0..reps {
        for k in 0..algorithms.len() {
            let idx = (k + rep) % algorithms.len(); // rotate the order each round
            let f = &mut algorithms[idx].1;
            let t0 = Instant::now();
            for c in 0..calls {
                f(c % 1000);
            }
            times[idx].push(t0.elapsed().as_secs_f64() * 1e9 / calls as f64);
        }
    }
    times
        .into_iter()
        .map(|mut t| {
            t.sort_by(f64::total_cmp);
            t[t.len() / 2]
        })
        .collect()
}

fn algorithms<'a>(model: &'a ChainModel, s: &'a Samples, only_scaling: bool) -> Vec<Algorithm<'a>> {
    let mut ws = Workspace::new(model);
    let mut ws2 = ws.clone();
    let mut out: Vec<Algorithm> = vec![
        (
            "rnea",
            Box::new(move |j| {
                black_box(rnea(model, &mut ws, black_box(&s.q[j]), &s.v[j], &s.a[j]));
            }),
        ),
        (
            "crba",
            Box::new(move |j| {
                black_box(crba(model, &mut ws2, black_box(&s.q[j])));
            }),
        ),
    ];
    if only_scaling {
        return out;
    }
    let (mut w3, mut w4, mut w5, mut w6) =
        (Workspace::new(model), Workspace::new(model), Workspace::new(model), Workspace::new(model));
    let mut cw = Workspace::new(model);
    out.push((
        "forward",
        Box::new(move |j| {
            black_box(forward(model, &mut w3, black_box(&s.q[j]), &s.v[j], &s.tau[j]).expect("SPD"));
        }),
    ));
    out.push((
        "coriolis_matrix",
        Box::new(move |j| {
            black_box(coriolis_matrix(model, &mut cw, black_box(&s.q[j]), &s.v[j]));
        }),
    ));
    out.push((
        "nle",
        Box::new(move |j| {
            black_box(bias(model, &mut w4, black_box(&s.q[j]), &s.v[j]));
        }),
    ));
    out.push((
        "gravity",
        Box::new(move |j| {
            black_box(gravity(model, &mut w5, black_box(&s.q[j])));
        }),
    ));
    out.push((
        "kinetic_energy",
        Box::new(move |j| {
            black_box(kinetic_energy(model, &mut w6, black_box(&s.q[j]), &s.v[j]));
        }),
    ));
    out.push((
        "potential_energy",
        Box::new(move |j| {
            black_box(potential_energy(model, black_box(&s.q[j])));
        }),
    ));
    out
}

/// Inverse dynamics of `models/trttr-demining.toml` along `tasks/trttr-demining.toml` at 1000
/// evenly spaced times, ns per 1000-sample run: the fast sampled path ([`TaskForces`]: task
/// states and the compiled RNEA), the compiled RNEA alone on the 1000 states computed
/// beforehand ([`InverseTape`]), the generic RNEA on the same states, and the full analysis
/// ([`inverse`]: totals integrated exactly, peaks refined, energy audit).
fn along_task(root: &std::path::Path, reps: usize, calls: usize) -> Vec<String> {
    let (Model::Chain(chain), _) =
        modyn::input::model::load(&root.join("models/trttr-demining.toml")).expect("shipped model")
    else {
        panic!("trttr-demining is a chain model");
    };
    let task = modyn::input::task::load(&root.join("tasks/trttr-demining.toml"), &chain).expect("shipped task");
    let times: Vec<f64> = (0..1000).map(|k| task.duration_s * k as f64 / 999.0).collect();
    let mut tau = vec![0.0; times.len() * chain.dof()];
    let mut fast = TaskForces::new(&chain, &task).expect("task fits");
    let dt = task.duration_s / 999.0;
    let n = chain.dof();
    let (mut q, mut qd, mut qdd) = (vec![0.0; 1000 * n], vec![0.0; 1000 * n], vec![0.0; 1000 * n]);
    for (k, &t) in times.iter().enumerate() {
        let row = k * n..(k + 1) * n;
        task.state(t, &mut q[row.clone()], &mut qd[row.clone()], &mut qdd[row]);
    }
    let mut tape = InverseTape::new(&chain);
    let mut tau_tape = vec![0.0; 1000 * n];
    let mut tau_rnea = vec![0.0; 1000 * n];
    let model = ChainModel::compile(&chain);
    let mut ws = Workspace::new(&model);
    let mut algs: Vec<Algorithm> = vec![
        (
            "inverse_along_task_1000_samples",
            Box::new(|_| {
                fast.forces(black_box(&times), &mut tau);
                black_box(&tau);
            }),
        ),
        (
            "inverse_tape_1000_states",
            Box::new(|_| {
                tape.forces(black_box(&q), &qd, &qdd, &mut tau_tape);
                black_box(&tau_tape);
            }),
        ),
        (
            "rnea_1000_states",
            Box::new(|_| {
                for (k, out) in tau_rnea.chunks_exact_mut(n).enumerate() {
                    let row = k * n..(k + 1) * n;
                    out.copy_from_slice(
                        rnea(&model, &mut ws, black_box(&q[row.clone()]), &qd[row.clone()], &qdd[row]).as_slice(),
                    );
                }
                black_box(&tau_rnea);
            }),
        ),
        (
            "inverse_analysis_1000_samples",
            Box::new(|_| {
                black_box(inverse(&model, &task, dt).expect("runs"));
            }),
        ),
    ];
    let names: Vec<&str> = algs.iter().map(|a| a.0).collect();
    let ns = time(&mut algs, reps, calls);
    names.iter().zip(ns).map(|(alg, ns)| format!("modyn/trttr-demining/{alg} {ns:.1}")).collect()
}

fn main() {
    // `cargo test --benches` runs this without `--bench`: a smoke test only
    let quick = !std::env::args().any(|a| a == "--bench");
    // `cargo bench --bench dynamics -- NAME` times only the models whose name contains NAME
    let only = std::env::args().skip(1).find(|a| !a.starts_with("--")).unwrap_or_default();
    let env = |name: &str| std::env::var(name).ok();
    let number = |name: &str, default: usize| env(name).map_or(default, |v| v.parse().expect("a whole number"));
    let paired = env("MODYN_BENCH_MODEL");
    let algorithms_wanted = env("MODYN_BENCH_ONLY");
    let (reps, calls) =
        if quick { (1, 100) } else { (number("MODYN_BENCH_REPS", 7), number("MODYN_BENCH_CALLS", 1_000_000)) };
    let mut lines = Vec::new();
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let models = ["trttr", "trttrr", "r6"].into_iter().filter(|m| match &paired {
        Some(model) => m == model,
        None => m.contains(only.as_str()),
    });
    for name in models {
        let (Model::Chain(chain), _) =
            modyn::input::model::load(&root.join(format!("models/{name}.toml"))).expect("shipped model")
        else {
            panic!("{name} is a chain model");
        };
        let s = samples(&chain, 1000);
        let model = ChainModel::compile(&chain);
        let mut algs = algorithms(&model, &s, false);
        if let Some(wanted) = &algorithms_wanted {
            algs.retain(|(alg, _)| wanted.split(',').any(|w| w == *alg));
        }
        let names: Vec<&str> = algs.iter().map(|a| a.0).collect();
        for (alg, ns) in names.iter().zip(time(&mut algs, reps, calls)) {
            lines.push(format!("modyn/{name}/{alg} {ns:.1}"));
        }
    }
    if paired.is_some() {
        print!("{}", lines.join("\n") + "\n");
        return;
    }
    let growth = if "serial".contains(only.as_str()) { vec![2, 4, 8, 16, 32, 64] } else { vec![] };
    for n in growth {
        let chain = modyn::samples::serial_chain(n);
        let s = samples(&chain, 1000);
        let model = ChainModel::compile(&chain);
        let mut algs = algorithms(&model, &s, true);
        let calls = if quick { 100 } else { (200_000_000 / (n * n * 10)).clamp(10_000, 1_000_000) };
        let names: Vec<&str> = algs.iter().map(|a| a.0).collect();
        for (alg, ns) in names.iter().zip(time(&mut algs, reps, calls)) {
            lines.push(format!("modyn/serial-{n}/{alg} {ns:.1}"));
        }
    }
    if "trttr-demining".contains(only.as_str()) {
        lines.extend(along_task(root, reps, if quick { 2 } else { 400 }));
    }
    let text = lines.join("\n") + "\n";
    print!("{text}");
    if !quick && only.is_empty() {
        modyn::io::write_atomic(&root.join("target/modyn-bench/dynamics.txt"), text.as_bytes())
            .expect("writes results");
    }
}
