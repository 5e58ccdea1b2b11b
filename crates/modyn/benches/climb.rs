//! Speed of the climb simulation (`sim::climb`): seed 001's robot climbing the vertical pipe for
//! 20 s under the force-feedback controller (100 Hz, rtol 1e-6, atol 1e-9), with the shipped
//! scenario's 10 ms output samples, and the same without output (one sample at the end); and
//! the wet patch's stick–slip under the fixed preload. Besides criterion's report (whose
//! middle figure is a mean), prints the median of 31 runs of each, with its integrator work.

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use modyn::input::{builtin, climb_scenario};
use modyn::sim::climb::simulate;

fn benches(c: &mut Criterion) {
    let robot = builtin::articulated_inspection();
    for name in ["climb-vertical-feedback", "climb-wet-fixed"] {
        let s = climb_scenario::parse(&builtin::climb(&format!("scenarios/{name}.toml")), &robot).expect("shipped");
        c.bench_function(&format!("climb/{name}_20s/simulate_with_10ms_samples"), |b| {
            b.iter(|| simulate(black_box(&robot), black_box(&s), None).expect("runs"))
        });
        c.bench_function(&format!("climb/{name}_20s/simulate_end_only"), |b| {
            b.iter(|| simulate(black_box(&robot), black_box(&s), Some(20.0)).expect("runs"))
        });
    }
}

/// The median wall time of 31 runs of each shipped climb [ms], printed.
fn medians() {
    let robot = builtin::articulated_inspection();
    for name in ["climb-vertical-feedback", "climb-wet-fixed"] {
        let s = climb_scenario::parse(&builtin::climb(&format!("scenarios/{name}.toml")), &robot).expect("shipped");
        let mut times: Vec<f64> = (0..31)
            .map(|_| {
                let t0 = Instant::now();
                black_box(simulate(&robot, &s, None).expect("runs"));
                t0.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        times.sort_by(f64::total_cmp);
        let run = simulate(&robot, &s, None).expect("runs");
        println!(
            "climb {name} 20 s, 10 ms samples: median {:.2} ms (min {:.2} ms) over 31 runs; {} steps ({} rejected), {} \
             Jacobians, {} further RHS evaluations",
            times[15],
            times[0],
            run.stats.accepted_steps,
            run.stats.rejected_steps,
            run.jacobian_evaluations,
            run.stats.rhs_evaluations
        );
    }
}

fn all(c: &mut Criterion) {
    medians();
    benches(c);
}

criterion_group! {
    name = climb;
    config = Criterion::default().sample_size(20);
    targets = all
}
criterion_main!(climb);
