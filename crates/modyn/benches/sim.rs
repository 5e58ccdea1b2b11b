//! Speed of the vehicle simulation (seed 001, case 2: wheel torque 1 N·m, 20 s, rtol 1e-6,
//! atol 1e-8), and of one right-hand-side evaluation.
//!
//! Besides criterion's report, prints the integrator's statistics, the accuracy against a
//! tight-tolerance reference, and a median over repetitions, and writes them to
//! `target/modyn-bench/case2.json` for `bench/compare_scipy.sh`, which puts SciPy beside it
//! (`bench/pair_scipy.sh` in alternating rounds; with `MODYN_BENCH_SUMMARY_ONLY` set, only that
//! summary runs).

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group};
use modyn::input::builtin;
use modyn::input::builtin::case;
use modyn::model::{Vehicle, WheelEnergy};
use modyn::sim::integrator::{Dop853, Dopri5, Ending, Integrator, NoEvent, OdeSystem, Tolerances};
use modyn::sim::scenario::Scenario;
use modyn::sim::vehicle::{STATE_LEN, VehicleOde, simulate};
use nalgebra::SVector;

fn setup(mode: WheelEnergy) -> (Vehicle, Scenario) {
    let v = builtin::articulated_inspection().with_wheel_energy(mode);
    let s = case(2, &v);
    (v, s)
}

fn initial(s: &Scenario) -> SVector<f64, STATE_LEN> {
    let i = &s.initial;
    SVector::from([i.phi_b_rad, i.theta_rad, i.phi_b_dot_rad_s, i.theta_dot_rad_s, i.x_m, i.y_m, i.psi_rad, 0.0])
}

/// The integration alone with `method`: no sampling, no output.
fn integrate_with(
    method: &mut impl Integrator<STATE_LEN>,
    v: &Vehicle,
    s: &Scenario,
) -> (SVector<f64, STATE_LEN>, modyn::sim::integrator::Stats) {
    let mut ode = VehicleOde::new(v, &s.inputs);
    let (end, stats) = method.integrate(&mut ode, 0.0, initial(s), s.t_end_s, &NoEvent, |_| {}).expect("case 2 runs");
    let Ending::End { y } = end else { unreachable!("no event") };
    (y, stats)
}

/// The integration alone with Dormand–Prince 5(4) at `tol`.
fn integrate(v: &Vehicle, s: &Scenario, tol: Tolerances) -> (SVector<f64, STATE_LEN>, modyn::sim::integrator::Stats) {
    integrate_with(&mut Dopri5::new(tol), v, s)
}

fn benches(c: &mut Criterion) {
    let (v, s) = setup(WheelEnergy::Inertia);
    c.bench_function("case2_20s_rtol1e-6/integrate", |b| {
        b.iter(|| integrate(black_box(&v), black_box(&s), s.tolerances))
    });
    c.bench_function("case2_20s_rtol1e-6/simulate_with_10ms_samples", |b| {
        b.iter(|| simulate(black_box(&v), black_box(&s), None).expect("runs"))
    });
    let mut ode = VehicleOde::new(&v, &s.inputs);
    let y = SVector::from([3.0, 0.15, 20.0, -1.2, 0.5, 0.1, 0.3, 2.0]);
    c.bench_function("vehicle_rhs", |b| b.iter(|| ode.rhs(black_box(1.0), black_box(&y))));
}

/// Median over `reps` repetitions of the mean time of `inner` calls [s].
fn median_time(reps: usize, inner: usize, mut f: impl FnMut()) -> (f64, f64) {
    let mut times: Vec<f64> = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..inner {
                f();
            }
            t0.elapsed().as_secs_f64() / inner as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (times[reps / 2], times[0])
}

/// Times one method on case 2 and measures its final-state error against `reference`.
fn measure(
    name: &str,
    mode: &str,
    method: &mut impl Integrator<STATE_LEN>,
    v: &Vehicle,
    s: &Scenario,
    reference: &SVector<f64, STATE_LEN>,
) -> serde_json::Value {
    let (y, stats) = integrate_with(method, v, s);
    let rel = (0..7).map(|i| (y[i] - reference[i]).abs() / reference[i].abs().max(1.0)).fold(0.0, f64::max);
    let (median_s, min_s) = median_time(9, 200, || {
        black_box(integrate_with(method, black_box(v), black_box(s)));
    });
    eprintln!(
        "modyn {name} case 2 ({mode}): median {:.1} µs per 20 s simulation (min {:.1}), {} RHS evaluations, \
         {} accepted / {} rejected steps; final state max rel. error vs rtol 1e-12 reference {:.2e}",
        median_s * 1e6,
        min_s * 1e6,
        stats.rhs_evaluations,
        stats.accepted_steps,
        stats.rejected_steps,
        rel
    );
    serde_json::json!({
        "median_s": median_s,
        "min_s": min_s,
        "rhs_evaluations": stats.rhs_evaluations,
        "accepted_steps": stats.accepted_steps,
        "rejected_steps": stats.rejected_steps,
        "final_state": y.as_slice(),
        "final_state_max_rel_error": rel,
    })
}

fn summary() {
    let mut out = serde_json::Map::new();
    for mode in [WheelEnergy::Inertia, WheelEnergy::Appendix] {
        let (v, s) = setup(mode);
        let name = mode.key().to_string();
        let (reference, _) = integrate(&v, &s, Tolerances { rtol: 1e-12, atol: 1e-14 });
        let mut methods = serde_json::Map::new();
        methods.insert("dopri5".into(), measure("dopri5", &name, &mut Dopri5::new(s.tolerances), &v, &s, &reference));
        methods.insert("dop853".into(), measure("dop853", &name, &mut Dop853::new(s.tolerances), &v, &s, &reference));
        let mut ode = VehicleOde::new(&v, &s.inputs);
        let ys = SVector::from([3.0, 0.15, 20.0, -1.2, 0.5, 0.1, 0.3, 2.0]);
        let (rhs_s, _) = median_time(9, 1_000_000, || {
            black_box(ode.rhs(black_box(1.0), black_box(&ys)));
        });
        eprintln!("modyn case 2 ({name}): {:.1} ns per RHS evaluation", rhs_s * 1e9);
        out.insert(
            name,
            serde_json::json!({ "methods": methods, "rhs_median_s": rhs_s, "reference_final_state": reference.as_slice() }),
        );
    }
    let dir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("target/modyn-bench");
    let text = serde_json::to_string_pretty(&serde_json::Value::Object(out)).expect("serializes");
    modyn::io::write_atomic(&dir.join("case2.json"), text.as_bytes()).expect("writes the summary");
}

criterion_group!(sim, benches);

fn main() {
    // `cargo test --benches` runs this with `--bench` absent: keep that quick.
    if std::env::args().any(|a| a == "--bench") {
        summary();
        // bench/pair_scipy.sh wants the summary alone, round after round
        if std::env::var_os("MODYN_BENCH_SUMMARY_ONLY").is_some() {
            return;
        }
    }
    sim();
    Criterion::default().configure_from_args().final_summary();
}
