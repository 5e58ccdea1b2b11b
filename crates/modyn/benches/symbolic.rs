//! Speed of the symbolic layer: the full derivation and simplification of a chain's equations
//! of motion (kinematics, T, V, M = ∂²T/∂q̇², C by Christoffel symbols, g = ∂V/∂q, τ, all in
//! canonical form) for the anchors' TRTTR (`models/trttr.toml`) and seed 000's demining arm
//! (`models/trttr-demining.toml`), plus the planar arm, the 6-rotation `r6` and the six-module
//! example for scale (the last takes seconds: its rotated placements become independent
//! constants, docs/derivations.md "Limits"). Median wall time of repetitions after a warm-up; prints one `modyn/symbolic/MODEL/derive_ms VALUE` line each and
//! writes them to `target/modyn-bench/symbolic.txt`. Target (issue 5): TRTTR under 20 ms.

use std::hint::black_box;
use std::time::Instant;

use modyn::input::model::load;
use modyn::model::Model;
use modyn::symbolic::derive_chain;

fn median_ms(chain: &modyn::model::Chain, reps: usize) -> f64 {
    derive_chain(chain).expect("the shipped chains derive"); // warm-up
    let mut times: Vec<f64> = (0..reps)
        .map(|_| {
            let start = Instant::now();
            black_box(derive_chain(black_box(chain)).expect("derives"));
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[reps / 2]
}

fn main() {
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let mut text = String::new();
    for (name, reps) in [("trttr", 51), ("trttr-demining", 51), ("planar-2link", 51), ("r6", 11), ("six-module", 5)] {
        let Model::Chain(chain) = load(&root.join(format!("models/{name}.toml"))).expect("model loads").0 else {
            panic!("{name} is a chain")
        };
        let line = format!("modyn/symbolic/{name}/derive_ms {:.3}", median_ms(&chain, reps));
        println!("{line}");
        text.push_str(&line);
        text.push('\n');
    }
    modyn::io::write_atomic(&root.join("target/modyn-bench/symbolic.txt"), text.as_bytes())
        .expect("writes target/modyn-bench/symbolic.txt");
}
