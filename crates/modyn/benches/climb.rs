//! Speed of the climb simulation (`sim::climb`): seed 001's robot climbing the vertical pipe for
//! 20 s under the force-feedback controller (100 Hz, rtol 1e-6, atol 1e-9), with the shipped
//! scenario's 10 ms output samples, and the same without output (one sample at the end).

use std::hint::black_box;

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

criterion_group! {
    name = climb;
    config = Criterion::default().sample_size(20);
    targets = benches
}
criterion_main!(climb);
