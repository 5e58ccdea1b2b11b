//! Seed 001's simulation cases (section 4): energy balance, singularity handling.

use modyn::input::SourceFile;
use modyn::input::builtin;
use modyn::model::{Vehicle, WheelEnergy};
use modyn::sim::integrator::Tolerances;
use modyn::sim::scenario::Scenario;
use modyn::sim::vehicle::{SimError, simulate};

fn case(n: u32, v: &Vehicle) -> Scenario {
    let path = format!("{}/scenarios/case{n}.toml", concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    modyn::input::scenario::load(path.as_ref(), v).unwrap()
}

/// Energy audit bound at rtol 1e-10 (the requirement): the residual is the integrator's
/// global error in E and W, ~ 1e-10 relative over 20 s.
const AUDIT_TOL: f64 = 1e-8;

#[test]
fn energy_balance_holds_to_1e_8_at_tight_tolerance_in_all_four_cases() {
    for v in
        [builtin::articulated_inspection(), builtin::articulated_inspection().with_wheel_energy(WheelEnergy::Appendix)]
    {
        for n in 1..=4 {
            let mut s = case(n, &v);
            s.tolerances = Tolerances { rtol: 1e-10, atol: 1e-12 };
            let run = simulate(&v, &s, None).unwrap();
            let a = run.energy_audit;
            assert!(a.max_relative_residual < AUDIT_TOL, "case {n}, {:?}: {a:?}", v.wheel_energy);
            assert!(a.scale_j > 0.0 && a.scale_j == run.kinetic_energy_j.iter().copied().fold(0.0, f64::max));
        }
    }
}

#[test]
fn energy_balance_holds_with_the_eighth_order_method_too() {
    let v = builtin::articulated_inspection();
    for n in 1..=4 {
        let mut s = case(n, &v);
        s.method = modyn::sim::integrator::Method::Dop853;
        s.tolerances = Tolerances { rtol: 1e-10, atol: 1e-12 };
        let run = simulate(&v, &s, None).unwrap();
        assert!(run.energy_audit.max_relative_residual < AUDIT_TOL, "case {n}: {:?}", run.energy_audit);
    }
}

#[test]
fn both_methods_agree_at_tight_tolerance() {
    let v = builtin::articulated_inspection();
    let mut s = case(4, &v);
    s.tolerances = Tolerances { rtol: 1e-11, atol: 1e-13 };
    let last = |run: modyn::sim::run::Run| run.row(run.len() - 1).to_vec();
    let a = last(simulate(&v, &s, None).unwrap());
    s.method = modyn::sim::integrator::Method::Dop853;
    let b = last(simulate(&v, &s, None).unwrap());
    // two methods' global errors, each ~1e-9 relative after 20 s of turning
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-7 * y.abs().max(1.0), "{x} vs {y}");
    }
}

#[test]
fn scenario_method_key_is_checked() {
    let v = builtin::articulated_inspection();
    let text = modyn::input::builtin::CASES[0].1.replace("atol = 1e-8", "atol = 1e-8\nmethod = \"dop853\"");
    let s = modyn::input::scenario::parse(&SourceFile::from_text("m.toml", text.clone()), &v).unwrap();
    assert_eq!(s.method, modyn::sim::integrator::Method::Dop853);
    let bad = text.replace("\"dop853\"", "\"euler\"");
    let err = modyn::input::scenario::parse(&SourceFile::from_text("m.toml", bad), &v).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("solver.method"));
    assert!(err.message.contains("dopri5") && err.message.contains("dop853"), "{err}");
}

#[test]
fn free_response_conserves_energy_and_undamped_work_is_zero() {
    let v = builtin::articulated_inspection();
    let mut s = case(1, &v);
    s.tolerances = Tolerances { rtol: 1e-10, atol: 1e-12 };
    let run = simulate(&v, &s, None).unwrap();
    let e0 = run.kinetic_energy_j[0];
    for (e, w) in run.kinetic_energy_j.iter().zip(&run.input_work_j) {
        assert_eq!(*w, 0.0);
        assert!((e - e0).abs() < 1e-9 * e0);
    }
}

/// With a constant wheel torque τ and a joint damper c, the input work integrated in the ODE is
/// τ φ_b − ∫ c θ̇² dt; the integral is taken here by Simpson's rule over 1 ms samples of the
/// dense output (error ~ (ω dt)⁴ / 180 of it, < 1e-9 for θ's few-rad/s swing); the run at rtol
/// 1e-11 leaves ~1e-11 × τ φ_b in τ φ_b − W. They agree to 2e-9 of the 0.021 J the damper takes;
/// 1e-7 leaves fifty times that.
#[test]
fn damping_dissipates_what_the_joint_damper_takes() {
    let v = builtin::articulated_inspection();
    let mut s = case(3, &v);
    s.tolerances = Tolerances { rtol: 1e-11, atol: 1e-13 };
    let (tau, c) = (s.inputs.wheel_torque_nm.value(0.0), s.inputs.joint_damping_nms);
    assert!(c > 0.0 && s.inputs.wheel_damping_nms == 0.0 && s.inputs.joint_torque_nm.value(7.0) == 0.0);
    let run = simulate(&v, &s, Some(1e-3)).unwrap();
    let n = run.len() - 1;
    assert_eq!(n % 2, 0, "Simpson's rule wants an even number of intervals");
    let theta_dot = run.column("theta_dot_rad_s");
    let power = |k: usize| c * theta_dot[k].powi(2);
    let dt = run.t_s[1] - run.t_s[0];
    let dissipated =
        dt / 3.0 * (power(0) + power(n) + (1..n).map(|k| if k % 2 == 1 { 4.0 } else { 2.0 } * power(k)).sum::<f64>());
    let taken = tau * run.column("phi_b_rad")[n] - run.input_work_j[n];
    assert!(dissipated > 0.0 && (taken - dissipated).abs() < 1e-7 * dissipated, "{taken} J vs {dissipated} J");
}

#[test]
fn samples_are_every_dt_and_end_at_t_end() {
    let v = builtin::articulated_inspection();
    let run = simulate(&v, &case(2, &v), Some(0.3)).unwrap();
    let t = &run.t_s;
    assert_eq!(t.len(), 68); // 0, 0.3, ..., 19.8, then 20
    assert!(t.windows(2).all(|w| w[1] > w[0]));
    assert_eq!(*t.last().unwrap(), 20.0);
}

#[test]
fn starting_at_180_degrees_with_equal_lengths_is_rejected() {
    let v = builtin::articulated_inspection();
    let text =
        std::fs::read_to_string(format!("{}/scenarios/case1.toml", concat!(env!("CARGO_MANIFEST_DIR"), "/../..")))
            .unwrap();
    let text = text.replace("theta_deg = 10.0", "theta_deg = 180.0");
    let err = modyn::input::scenario::parse(&SourceFile::from_text("bad.toml", text), &v).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("initial.theta_deg"));
    assert!(err.message.contains("singular"), "{err}");
}

#[test]
fn reaching_the_singularity_stops_with_time_and_angle() {
    // A strong joint torque folds the trailer onto the base: θ heads for 180°.
    let v = builtin::articulated_inspection();
    let mut s = case(1, &v);
    s.inputs.joint_torque_nm = modyn::sim::inputs::Program::Constant { value: 5.0 };
    match simulate(&v, &s, None) {
        Err(SimError::Singular { time_s, theta_deg }) => {
            assert!(time_s > 0.0 && time_s < s.t_end_s);
            assert!((theta_deg.abs() - 180.0).abs() < 0.5, "{theta_deg}");
        }
        other => panic!("expected a singularity, got {other:?}"),
    }
}

#[test]
fn energy_balance_holds_with_step_ramp_and_sine_inputs_and_unequal_lengths() {
    use modyn::sim::inputs::Program;
    let mut v = builtin::articulated_inspection();
    v.base.joint_to_axle_m = 0.35;
    v.trailer.joint_to_axle_m = 0.2;
    let mut s = case(3, &v);
    s.tolerances = Tolerances { rtol: 1e-10, atol: 1e-12 };
    s.inputs.wheel_torque_nm = Program::Step { at_s: 2.5, before: 0.0, after: 0.8 };
    s.inputs.joint_torque_nm = Program::Sine { amplitude: 0.05, frequency_hz: 0.4, phase_deg: 30.0, offset: 0.01 };
    s.inputs.wheel_damping_nms = 0.01;
    let run = simulate(&v, &s, None).unwrap();
    assert!(run.energy_audit.max_relative_residual < AUDIT_TOL, "{:?}", run.energy_audit);
    // nothing moves the wheels before the step: φ̇_b stays what the joint motion makes of it
    let at = |t: f64| run.t_s.iter().position(|&s| s >= t).unwrap();
    let phi_b_dot = run.column("phi_b_dot_rad_s");
    assert!(phi_b_dot[at(5.0)] > 10.0 * phi_b_dot[at(2.4)].abs());
    s.inputs.joint_torque_nm = Program::Ramp { start_s: 1.0, end_s: 4.0, from: 0.0, to: 0.05 };
    let run = simulate(&v, &s, None).unwrap();
    assert!(run.energy_audit.max_relative_residual < AUDIT_TOL, "{:?}", run.energy_audit);
}
