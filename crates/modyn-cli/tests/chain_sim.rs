//! Forward simulation of serial chains: energy conservation, a closed form, bad scenarios.

use modyn::input::SourceFile;
use modyn::input::builtin;
use modyn::model::ChainModel;
use modyn::sim::chain::{self, ChainScenario, simulate};
use modyn::sim::inputs::Program;
use modyn::sim::integrator::{Method, Tolerances};

fn scenario(chain: &modyn::model::Chain, text: &str) -> ChainScenario {
    modyn::input::scenario::parse_chain(&SourceFile::from_text("s.toml", text), chain).unwrap()
}

const FREE: &str = "[solver]\nt_end_s = 3.0\nrtol = 1e-12\natol = 1e-14\nmethod = \"dop853\"\n";

/// Free motion under gravity conserves T + V: the drift is the integrator's global error at
/// rtol 1e-12 over a few seconds, ~1e-11; 1e-9 is the bound.
#[test]
fn free_motion_conserves_energy_on_every_shipped_chain() {
    for name in ["trttr.toml", "trttrr.toml", "r6.toml", "planar-2link.toml", "six-module.toml", "trttr-demining.toml"]
    {
        let mut c = builtin::chain(name).unwrap();
        // free motion for 3 s runs past the demining arm's stroke: the energy balance needs no end stops
        c.modules.iter_mut().for_each(|m| m.travel = None);
        let mut s = scenario(&c, FREE);
        // start away from rest so that every coordinate moves
        for i in 0..c.dof() {
            s.position[i] = 0.1 * (i as f64 + 1.0);
            s.velocity[i] = 0.3 * (-1f64).powi(i as i32);
        }
        let run = simulate(&ChainModel::compile(&c), &s, Some(0.05)).unwrap();
        assert!(run.energy_audit.max_relative_residual < 1e-9, "{name}: {:?}", run.energy_audit);
        assert!(run.input_work_j.iter().all(|&w| w == 0.0));
    }
}

#[test]
fn damping_and_forces_balance_the_energy_too() {
    let c = builtin::chain("six-module.toml").unwrap();
    let mut s = scenario(&c, FREE);
    s.force[1] = Program::Sine { amplitude: 0.5, frequency_hz: 0.7, phase_deg: 0.0, offset: 0.0 };
    s.force[2] = Program::Step { at_s: 1.0, before: 0.0, after: 0.2 };
    s.damping = vec![0.05; c.dof()];
    let run = simulate(&ChainModel::compile(&c), &s, None).unwrap();
    assert!(run.energy_audit.max_relative_residual < 1e-9, "{:?}", run.energy_audit);
    assert!(run.input_work_j.last().unwrap().abs() > 1e-3);
}

#[test]
fn small_pendulum_swings_with_the_textbook_period() {
    // T = 2π sqrt(I_pivot / (m g l)) for small amplitude; the model's bob hangs at q = 0
    let c = builtin::chain("pendulum.toml").unwrap();
    let m = &c.modules[0].body;
    let l = m.com_m.norm();
    let i_pivot = m.inertia_kg_m2[(2, 2)] + m.mass_kg * l * l;
    let period = 2.0 * std::f64::consts::PI * (i_pivot / (m.mass_kg * 9.81 * l)).sqrt();
    let mut s = scenario(&c, FREE);
    s.position[0] = 1e-4; // amplitude small enough that the period's correction (θ²/16) is 6e-10
    s.t_end_s = 2.0 * period;
    s.tolerances = Tolerances { rtol: 1e-12, atol: 1e-16 };
    s.method = Method::Dop853;
    let run = simulate(&ChainModel::compile(&c), &s, Some(period / 200.0)).unwrap();
    // q = A cos ωt and q̇ = −A ω sin ωt at every sample over two periods. The linearisation's own
    // error is the period's θ²/16 = 6e-10, a phase lag of 2·2π·6e-10 ≈ 8e-9 rad after two
    // periods (the third harmonic, A³/192, is smaller still); the integrator's, ~1e-12. 1e-7 of
    // the amplitude leaves ten times the first: a 1e-7 error in the pivot inertia would fail.
    let (a, omega) = (1e-4, 2.0 * std::f64::consts::PI / period);
    assert_eq!(run.t_s.len(), 401);
    for (k, &t) in run.t_s.iter().enumerate() {
        let (q, qd) = (run.row(k)[0], run.row(k)[1]);
        assert!((q - a * (omega * t).cos()).abs() < 1e-7 * a, "t = {t}: q = {q}");
        assert!((qd + a * omega * (omega * t).sin()).abs() < 1e-7 * a * omega, "t = {t}: q̇ = {qd}");
    }
}

#[test]
fn bad_scenarios_name_the_key() {
    let c = builtin::chain("trttr.toml").unwrap();
    let err = modyn::input::scenario::parse_chain(
        &SourceFile::from_text("s.toml", format!("[initial.position]\nq9 = 1.0\n{FREE}")),
        &c,
    )
    .unwrap_err();
    assert_eq!(err.key.as_deref(), Some("initial.position.q9"));
    assert!(err.message.contains("unknown module") && err.message.contains("q1"), "{err}");
    let err = modyn::input::scenario::parse_chain(
        &SourceFile::from_text("s.toml", format!("[inputs.damping]\nq2 = -1.0\n{FREE}")),
        &c,
    )
    .unwrap_err();
    assert!(err.message.contains("non-negative"), "{err}");
    // one module past the simulator's compiled state lengths: the model is named, not the scenario
    let long = modyn::samples::serial_chain(chain::MAX_MODULES + 1);
    let err = modyn::input::scenario::parse_chain(&SourceFile::from_text("s.toml", FREE), &long).unwrap_err();
    assert!(err.message.contains("`serial-13` has 13 modules") && err.message.contains("up to 12"), "{err}");
}

#[test]
fn modyn_simulate_runs_a_chain_scenario() {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_modyn"))
        .args([
            "simulate",
            "models/trttr-demining.toml",
            "--scenario",
            "scenarios/trttr-free.toml",
            "--sample-dt-s",
            "0.5",
        ])
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,v1_pos_m,q1_pos_rad,v2_pos_m,v3_pos_m,q2_pos_rad,v1_vel_m_s,q1_vel_rad_s,v2_vel_m_s,v3_vel_m_s,q2_vel_rad_s,\
         kinetic_energy_j,potential_energy_j,input_work_j"
    );
    assert_eq!(lines.count(), 7); // 0, 0.5, ..., 3.0
    assert!(String::from_utf8_lossy(&o.stderr).contains("energy audit"));
}
