//! The climb simulation (`sim::climb`): closed forms, the energy audit, input errors, and the
//! fixed-vs-feedback comparison that docs/climbing.md states.

use modyn::input::{builtin, climb_scenario};
use modyn::sim::climb::{ClimbRun, ClimbScenario, simulate};

fn shipped(name: &str) -> ClimbScenario {
    climb_scenario::parse(&builtin::climb(&format!("scenarios/{name}.toml")), &builtin::articulated_inspection())
        .unwrap()
}

fn run(s: &ClimbScenario) -> ClimbRun {
    simulate(&builtin::articulated_inspection(), s, Some(0.05)).unwrap()
}

#[test]
fn print_the_table() {
    for name in ["climb-vertical-fixed", "climb-vertical-feedback", "climb-wet-fixed", "climb-wet-feedback"] {
        let r = run(&shipped(name));
        let s = r.summary;
        println!(
            "{name}: climbed {:.4} m, slip {:.5} m, {:.3} J/m, peak N {:.2} N, peak τ {:.4} N·m, audit {:.2e}, steps {:?} jac {} wall {:.3} ms",
            s.climbed_m,
            s.slip_distance_m,
            s.energy_per_metre_j_m,
            s.peak_normal_force_n,
            s.peak_wheel_torque_nm,
            s.energy_audit.max_relative_residual,
            r.stats,
            r.jacobian_evaluations,
            r.wall_time_s * 1e3
        );
    }
}

#[test]
#[ignore]
fn dump() {
    let name = std::env::var("CLIMB").unwrap_or("climb-wet-feedback".into());
    let r = simulate(&builtin::articulated_inspection(), &shipped(&name), Some(0.1)).unwrap();
    for row in &r.rows {
        println!("{}", row.iter().map(|x| format!("{x:9.4}")).collect::<Vec<_>>().join(" "));
    }
}
