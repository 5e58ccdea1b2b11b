//! Drive sizing of a serial chain from its exact dynamics (`sizing::chain`): seed 000's base
//! ball screw at the paper's operating point, and every drive along a task — checked against
//! the vendor torque formula and against power conservation through lossless transmissions.

mod common;

use common::{modyn, rel};

use std::f64::consts::PI;

use modyn::input::builtin;
use modyn::model::ChainModel;
use modyn::model::drive::Drive;
use modyn::motion::inverse::inverse;
use modyn::sizing::chain::{drives_along, guide_friction_n, screw_at_state, select_at_state};
use modyn::sizing::selection::Limits;

/// Rounding of a few dozen operations on O(1-100) values: 1e-12 relative leaves 100× room.
const TOL: f64 = 1e-12;

/// Inverse dynamics of `chain` along `tasks/trttr-demining.toml`, every 10 ms.
fn shipped_task_run(chain: &modyn::model::Chain) -> modyn::motion::inverse::InverseRun {
    let path = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join("tasks/trttr-demining.toml");
    inverse(&ChainModel::compile(chain), &modyn::input::task::load(&path, chain).unwrap(), 0.01).unwrap()
}

#[test]
fn base_screw_at_the_operating_point_follows_the_vendor_formula() {
    let c = builtin::trttr_demining();
    let point = c.operating_point.clone().expect("shipped with section 4's point");
    let s = screw_at_state(&ChainModel::compile(&c), 0, &point).unwrap();
    // eq 30 with the model's masses (166.88 kg) and |g| = 9.81, not the paper's 9.8
    assert!(rel(s.friction_force_n, 0.02 * 166.88 * 9.81) < TOL);
    assert!(rel(guide_friction_n(&c, 0, 0.02), s.friction_force_n) < TOL);
    // moving forward (v̇1 = 0.5 m/s): friction adds to the exact joint force
    assert!(rel(s.axial_force_n, s.joint_force_n + s.friction_force_n) < TOL);
    // eq 31 from the file's lead and ball-centre diameter
    assert!(rel(s.dwell_angle_deg, (0.008 / (PI * 0.03)).atan().to_degrees()) < TOL);
    // the vendor form T = F p_h / (2π η η_r), η = tan φ / tan(φ + ρ): an independent route to
    // eqs 25-27's F d0 tan(φ + ρ) / (2 η_r)
    let phi = (0.008 / (PI * 0.03)).atan();
    let rho = (1e-5 / (0.0055 * 30f64.to_radians().sin())).atan();
    let eta = phi.tan() / (phi + rho).tan();
    assert!(rel(s.driving_moment_nm, s.axial_force_n * 0.008 / (2.0 * PI * eta * 0.95)) < TOL);
    // eq 32's ratio is the moment over 60 000/2π
    assert!(rel(s.power_speed_ratio_kw_min_per_rev, s.driving_moment_nm * 2.0 * PI / 60_000.0) < TOL);
    // 0.5 m/s on an 8 mm lead: 62.5 rev/s
    assert!(rel(s.motor_speed_rpm, 3750.0) < TOL);
}

#[test]
fn at_the_operating_point_every_motor_is_judged_against_the_points_own_requirements() {
    use modyn::sizing::selection::{CheckKind, Verdict};
    let c = builtin::trttr_demining();
    let s = screw_at_state(&ChainModel::compile(&c), 0, c.operating_point.as_ref().unwrap()).unwrap();
    let cat = modyn::input::builtin::catalogue();
    let limits = Limits::default();
    let sel = select_at_state(&cat, &s, &limits).unwrap();
    assert_eq!(
        sel.feasible.len() + sel.unchecked.len() + sel.rejected.len(),
        cat.motors.len(),
        "every motor is judged once"
    );
    // the requirements are the point's: the driving moment times the safety factor (peak and
    // RMS alike, a state has no cycle), the screw's motor speed, and the reflected inertia over
    // the largest allowed ratio
    let expected = |kind: CheckKind| match kind {
        CheckKind::PeakTorque | CheckKind::RmsTorque => s.driving_moment_nm * limits.safety_factor,
        CheckKind::Speed => s.motor_speed_rpm * PI / 30.0,
        CheckKind::InertiaRatio => s.reflected_inertia_kg_m2 / limits.max_inertia_ratio,
    };
    for cand in sel.feasible.iter().chain(&sel.unchecked).chain(&sel.rejected) {
        assert_eq!(cand.checks.len(), 4, "{}: peak, RMS, speed and inertia ratio", cand.motor.name);
        for check in &cand.checks {
            assert!(rel(check.required, expected(check.kind)) < TOL, "{}: {check}", cand.motor.name);
        }
        let failed = cand.checks.iter().any(|c| c.verdict == Verdict::Fail);
        assert_eq!(failed, sel.rejected.iter().any(|r| std::ptr::eq(r.motor, cand.motor)), "{}", cand.motor.name);
    }
    // the torque is small (no weights on a horizontal axis, E000-2), the speed is not: 3750 rpm
    // turns away motors whose torque would do
    let verdict = |c: &modyn::sizing::selection::Candidate, kind| c.check(kind).map(|k| k.verdict);
    assert!(sel.rejected.iter().any(|r| verdict(r, CheckKind::Speed) == Some(Verdict::Fail)
        && verdict(r, CheckKind::PeakTorque) == Some(Verdict::Pass)));
    assert!(sel.best().is_ok(), "a catalogue motor fits");
}

/// The shipped model with efficiency-free drives: no rolling friction, bearings and gearbox at
/// η = 1; with `guides_and_shaft` false also no guide friction and no shaft length (so no shaft
/// inertia).
fn without_losses(guides_and_shaft: bool) -> modyn::model::Chain {
    let mut c = builtin::trttr_demining();
    for m in &mut c.modules {
        m.drive = match m.drive {
            Some(Drive::BallScrew { mut geometry, mut vendor, guide_friction }) => {
                geometry.rolling_friction_m = 0.0;
                geometry.bearing_efficiency = 1.0;
                if !guides_and_shaft {
                    vendor.unsupported_length_m = None;
                }
                Some(Drive::BallScrew {
                    geometry,
                    vendor,
                    guide_friction: if guides_and_shaft { guide_friction } else { 0.0 },
                })
            }
            Some(Drive::Gearbox { ratio, .. }) => Some(Drive::Gearbox { ratio, efficiency: 1.0 }),
            other => other,
        };
    }
    c
}

/// max_s |F v| of module `i` along `run`: the scale of its power [W].
fn power_scale(run: &modyn::motion::inverse::InverseRun, i: usize) -> f64 {
    let m = &run.modules[i];
    m.force.iter().zip(&m.velocity).map(|(f, v)| (f * v).abs()).fold(0.0, f64::max)
}

#[test]
fn lossless_drives_pass_the_joint_power_to_the_motor_unchanged() {
    let c = without_losses(false);
    let run = shipped_task_run(&c);
    let cat = modyn::input::builtin::catalogue();
    let drives = drives_along(&ChainModel::compile(&c), &run, &cat, &Limits::default()).unwrap();
    assert_eq!(drives.iter().map(|d| d.module.as_str()).collect::<Vec<_>>(), ["v1", "q1", "v2", "v3", "q2"]);
    for d in &drives {
        let i = c.modules.iter().position(|m| m.name == d.module).unwrap();
        let scale = power_scale(&run, i);
        for (s, sample) in d.cycle.samples().iter().enumerate() {
            let joint_power = run.modules[i].power[s];
            let motor_power = sample.torque_nm * sample.speed_rad_s;
            assert!((motor_power - joint_power).abs() <= TOL * scale, "{} at t = {}", d.module, sample.t_s);
        }
    }
}

/// With the guides' friction and the screw shaft kept, the motor's power exceeds the joint's by
/// exactly what they take: μ m g |v| (eq 30, m the 166.88 kg the base carries) and d/dt of the
/// shaft's kinetic energy, J ω ω̇ with J = π ρ L d0⁴ / 32 (a steel cylinder of the ball-centre
/// diameter) and ω = 2π v / p_h.
#[test]
fn guide_friction_and_the_screw_shaft_take_their_power_at_every_sample() {
    let c = without_losses(true);
    let run = shipped_task_run(&c);
    let cat = modyn::input::builtin::catalogue();
    let drives = drives_along(&ChainModel::compile(&c), &run, &cat, &Limits::default()).unwrap();
    let v1 = &run.modules[0];
    let (friction_n, lead_m) = (0.02 * 166.88 * 9.81, 0.008);
    let shaft_kg_m2 = PI * 7850.0 * 1.0 * 0.03f64.powi(4) / 32.0;
    let scale = power_scale(&run, 0);
    let mut moving = 0;
    for (s, sample) in drives[0].cycle.samples().iter().enumerate() {
        let (omega, omega_dot) = (2.0 * PI * v1.velocity[s] / lead_m, 2.0 * PI * v1.acceleration[s] / lead_m);
        let taken = friction_n * v1.velocity[s].abs() + shaft_kg_m2 * omega * omega_dot;
        let motor_power = sample.torque_nm * sample.speed_rad_s;
        assert!((motor_power - v1.power[s] - taken).abs() <= TOL * scale, "v1 at t = {}", sample.t_s);
        moving += usize::from(v1.velocity[s].abs() > 1e-3);
    }
    assert!(moving > 100, "the base moves for most of the task ({moving} samples)");
}

#[test]
fn the_screw_checks_run_on_the_shipped_model() {
    let c = builtin::trttr_demining();
    let run = shipped_task_run(&c);
    let cat = modyn::input::builtin::catalogue();
    let drives = drives_along(&ChainModel::compile(&c), &run, &cat, &Limits::default()).unwrap();
    let screw = drives[0].screw.as_ref().expect("v1 is a ball screw");
    // the model gives root diameter, length and fixity: critical speed and buckling are checked
    assert!(screw.critical_speed.is_ok() && screw.buckling.is_ok());
    // no load rating in the model: the life is not checked, and says why
    assert!(screw.life.is_err());
    // the peak motor speed is the task's peak base speed over the lead
    let peak_v = run.modules[0].summary.peak_abs_speed;
    assert!(rel(drives[0].duty.peak_speed_rad_s, peak_v * 2.0 * PI / 0.008) < TOL);
}

#[test]
fn size_prints_table_1s_keys_and_a_motor_as_json() {
    let out = modyn(&["size", "models/trttr-demining.toml", "--task", "tasks/trttr-demining.toml", "--format", "json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let c = builtin::trttr_demining();
    let s = screw_at_state(&ChainModel::compile(&c), 0, c.operating_point.as_ref().unwrap()).unwrap();
    // the command prints what the library computes (1e-15: serde_json's float parsing may be
    // off by an ulp)
    for (key, value) in [
        ("friction_force_n", s.friction_force_n),
        ("dwell_angle_deg", s.dwell_angle_deg),
        ("power_speed_ratio_kw_min_per_rev", s.power_speed_ratio_kw_min_per_rev),
        ("driving_moment_nm", s.driving_moment_nm),
    ] {
        assert!(rel(v[key].as_f64().unwrap(), value) < 1e-15, "{key}");
    }
    let cat = modyn::input::builtin::catalogue();
    let best = select_at_state(&cat, &s, &Limits::default()).unwrap().best().unwrap().motor.name.clone();
    assert_eq!(v["selected_motor"].as_str(), Some(best.as_str()));
    // every drive sized along the task, each with a choice or the nearest miss
    let drives = v["drives"].as_array().unwrap();
    assert_eq!(drives.len(), 5);
    for d in drives {
        assert!(d["selection"]["selected_motor"].is_string() || d["selection"]["no_fit"].is_object());
    }
}

#[test]
fn size_refuses_what_it_cannot_size() {
    let out = modyn(&["size", "models/articulated-inspection.toml", "--task", "tasks/trttr-demining.toml"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--task is for serial chains"));
    let out = modyn(&["size", "models/trttr-demining.toml", "--catalogue", "no-such-catalogue.toml"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such-catalogue.toml"));
    // a safety factor below 1 is refused, naming it
    let out = modyn(&["size", "models/trttr-demining.toml", "--safety-factor", "0.5"]);
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--safety-factor 0.5"));
}

/// The vehicle's wheel motor, per motor: in a vertical pipe the weight is all along the axis,
/// each of the 8 wheels presses the wall with F/2 of its leg's press F = c k x (so ΣN = 4F),
/// and the required traction m g + C_rr ΣN is shared by the 8 driven wheels; one motor turns
/// 2 of them: T_motor = 2 r (m g + 4 C_rr F) / 8 (closed form; 1e-12 for the rounding of c).
#[test]
fn size_on_the_vehicle_picks_a_motor_for_two_wheels_in_the_vertical_pipe() {
    let out = modyn(&["size", "models/articulated-inspection.toml", "--format", "json"]);
    // exit 3: the joint's servos (below) have no catalogue servo shown to fit
    assert_eq!(out.status.code(), Some(3), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let shortfalls = v["shortfalls"].as_array().unwrap();
    assert_eq!(shortfalls.len(), 1, "the wheel motor fits: {shortfalls:?}");
    assert!(shortfalls[0].as_str().unwrap().starts_with("joint servo:"));
    assert!(String::from_utf8_lossy(&out.stderr).contains("joint servo: no catalogue motor is shown"));
    // the joint: m g d per two servos to hold the module level
    let mgd = 4.5 * modyn::sizing::traction::STANDARD_GRAVITY_M_S2 * 0.28;
    assert!(rel(v["joint"]["static_torque_nm"].as_f64().unwrap(), mgd) < 1e-15);
    let vehicle = builtin::articulated_inspection();
    let (press, traction) = (vehicle.wall_press.unwrap(), vehicle.traction.unwrap());
    let f = press.press_force_n();
    let m = vehicle.base.mass_kg + vehicle.trailer.mass_kg;
    let weight = m * modyn::sizing::traction::STANDARD_GRAVITY_M_S2;
    let motor = 2.0 * vehicle.wheels.radius_m * (weight + 4.0 * traction.rolling_resistance_coefficient * f) / 8.0;
    assert_eq!(v["wheels_per_motor"].as_u64(), Some(2));
    assert_eq!(v["press"].as_str(), Some("model"));
    assert!(rel(v["motor_rms_torque_nm"].as_f64().unwrap(), motor) < 1e-12, "{} vs {motor}", v["motor_rms_torque_nm"]);
    assert!(rel(v["wheel_torque_nm"].as_f64().unwrap(), motor / 2.0) < 1e-12);
    // the per-wheel sizing chose the STS3046 (1.30 N·m continuous): per motor it is too weak
    let sts = v["selection"]["rejected"].as_array().unwrap().iter().find(|c| c["motor"] == "Feetech STS3046");
    assert!(sts.is_some(), "{}", v["selection"]);
    let cat = modyn::input::builtin::catalogue();
    let best = modyn::sizing::wheel_motor::selection(motor, motor, &cat, &Limits::default()).unwrap();
    assert_eq!(v["selected_motor"].as_str(), Some(best.best().unwrap().motor.name.as_str()));
}

/// A joint's own friction (`[modules.drive] coulomb_friction`, `viscous_friction`): on a
/// direct-drive turntable (no gravity about its vertical axis) turning 1 rad in 1 s by the
/// quintic law, the motor's net energy grows by exactly F_c Δq + b ∫ q̇² dt = F_c + b · 10/7
/// (∫ q̇² dt = 900 ∫ (s² − 2s³ + s⁴)² ds = 10/7), whatever the split of the cycle into motoring
/// and regenerating; the joint friction is also in the drive's peak torque.
#[test]
fn joint_friction_costs_its_work() {
    let dir = tempfile::tempdir().unwrap();
    let model = |friction: &str| {
        format!(
            "kind = \"chain\"\nname = \"turntable\"\ngravity_m_s2 = [0.0, 0.0, -9.81]\n[[modules]]\nname = \"q\"\n\
             kind = \"rotation\"\naxis = [0.0, 0.0, 1.0]\nplacement_m = [0.0, 0.0, 0.0]\nmass_kg = 1.0\n\
             com_m = [0.0, 0.0, 0.0]\ninertia_kg_m2 = [0.02, 0.02, 0.01]\n[modules.drive]\ntransmission = \"direct\"\n{friction}"
        )
    };
    let task = "duration_s = 1.0\n[[motions]]\nmodule = \"q\"\nlaw = \"quintic\"\nfrom = 0.0\nto = 1.0\nstart_s = 0.0\nmove_s = 1.0\n";
    let task = common::write(dir.path(), "turn.toml", task);
    let net = |friction: &str, name: &str| {
        let m = common::write(dir.path(), name, &model(friction));
        let o = modyn(&["size", m.to_str().unwrap(), "--task", task.to_str().unwrap(), "--format", "json"]);
        assert!(o.status.code().is_some_and(|c| c == 0 || c == 3), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let duty = &v["drives"][0]["duty"];
        (
            duty["energy_motoring_j"].as_f64().unwrap() - duty["energy_regenerated_j"].as_f64().unwrap(),
            duty["peak_torque_nm"].as_f64().unwrap(),
        )
    };
    let (plain, plain_peak) = net("", "plain.toml");
    let (rubbing, rubbing_peak) = net("coulomb_friction = 0.3\nviscous_friction = 0.05\n", "rubbing.toml");
    let want = 0.3 + 0.05 * 10.0 / 7.0;
    // exact quadrature of polynomials of degree ≤ 8 by Gauss–Lobatto (degree 9): rounding only
    assert!(rel(rubbing - plain, want) < 1e-12, "{} against {want}", rubbing - plain);
    assert!(plain.abs() < 1e-12, "a rest-to-rest turn of a pure inertia costs nothing net: {plain}");
    assert!(rubbing_peak > plain_peak + 0.3 - 1e-12);
}
