//! Inverse dynamics along motion tasks (`sim::task`, `sim::inverse`, `modyn inverse`): closed
//! forms for a lift and a pendulum, the energy balance on every shipped task, the accuracy of
//! the totals, clear errors for bad task files, and the command end to end.

mod common;

use common::{modyn, rel, root, text};

use std::path::PathBuf;

use modyn::dynamics::chain::{Workspace, rnea};
use modyn::input::SourceFile;
use modyn::input::builtin;
use modyn::math::sampling::SamplingError;
use modyn::model::Chain;
use modyn::model::ChainModel;
use modyn::motion::inverse::{InverseError, InverseRun, TaskForces, inverse};
use modyn::motion::laws::Task;

const G: f64 = 9.81;

fn chain(file: &str) -> Chain {
    builtin::chain(file).unwrap_or_else(|| panic!("no shipped chain {file}"))
}

fn task_for(chain: &Chain, text: &str) -> Task {
    modyn::input::task::parse(&SourceFile::from_text("t.toml", text), chain).unwrap_or_else(|e| panic!("{e}"))
}

fn shipped_task(path: &str, chain: &Chain) -> Task {
    modyn::input::task::load(&root().join(path), chain).unwrap_or_else(|e| panic!("{e}"))
}

/// A one-module lift of `models/lift.toml` with a trapezoid.
fn lift_task(to: f64, move_s: f64, f: f64, duration_s: f64) -> String {
    format!(
        "duration_s = {duration_s}\n[[motions]]\nmodule = \"z\"\nlaw = \"trapezoid\"\nfrom = 0.0\nto = {to}\n\
         start_s = 0.0\nmove_s = {move_s}\naccel_fraction = {f}\n"
    )
}

#[test]
fn lifting_a_mass_takes_m_g_dh_and_the_forces_are_m_g_plus_m_a() {
    let c = chain("lift.toml");
    let m = c.modules[0].body.mass_kg;
    let t = shipped_task("tasks/lift.toml", &c);
    let r = inverse(&ChainModel::compile(&c), &t, 0.01).unwrap();
    let s = r.modules[0].summary;
    let (dh, big_t, f, hold) = (0.5, 2.0, 0.25, 0.5);
    assert!(rel(s.net_work_j, m * G * dh) < 1e-12, "net work {} vs m g Δh {}", s.net_work_j, m * G * dh);
    assert!(s.positive_work_j >= s.net_work_j);
    // g > a: the drive pushes throughout, so all the work is positive
    assert!(rel(s.positive_work_j, m * G * dh) < 1e-12);
    let v_max = dh / (big_t * (1.0 - f));
    let a = v_max / (f * big_t);
    assert!(rel(s.peak_abs_speed, v_max) < 1e-15);
    assert!(rel(s.peak_abs_force, m * (G + a)) < 1e-14);
    assert!(rel(s.peak_abs_power_w, m * (G + a) * v_max) < 1e-14, "at the end of the acceleration");
    // RMS: m (g + a) for fT, m g for (1 − 2f) T and the hold, m (g − a) for fT
    let mean_square =
        m * m * ((G + a).powi(2) * f * big_t + G * G * ((1.0 - 2.0 * f) * big_t + hold) + (G - a).powi(2) * f * big_t);
    assert!(rel(s.rms_force, (mean_square / (big_t + hold)).sqrt()) < 1e-13);
    // the samples: F = m (g + q̈) with the task's q̈
    for (k, &time) in r.t_s.iter().enumerate() {
        let expected = if time < f * big_t {
            m * (G + a)
        } else if time < (1.0 - f) * big_t {
            m * G
        } else if time < big_t {
            m * (G - a)
        } else {
            m * G
        };
        assert!((r.modules[0].force[k] - expected).abs() < 1e-12, "t = {time}");
    }
    assert!(r.energy.residual_j.abs() < 1e-11 && r.energy.kinetic_end_j == 0.0);
}

/// Decelerating faster than g, the drive pulls while the load still rises: that part of the
/// power is negative and positive work exceeds net work by exactly the braking energy.
#[test]
fn braking_faster_than_gravity_is_negative_power() {
    let c = chain("lift.toml");
    let m = c.modules[0].body.mass_kg;
    let (dh, big_t, f) = (0.5, 0.3, 0.25);
    let r = inverse(&ChainModel::compile(&c), &task_for(&c, &lift_task(dh, big_t, f, 0.4)), 0.01).unwrap();
    let s = r.modules[0].summary;
    let v_max = dh / (big_t * (1.0 - f));
    let a = v_max / (f * big_t);
    assert!(a > G);
    let positive = m * (G + a) * v_max * f * big_t / 2.0 + m * G * v_max * (1.0 - 2.0 * f) * big_t;
    assert!(rel(s.net_work_j, m * G * dh) < 1e-12, "{}", s.net_work_j);
    assert!(rel(s.positive_work_j, positive) < 1e-12, "{} vs {positive}", s.positive_work_j);
    assert!(s.positive_work_j > s.net_work_j);
    assert!(rel(s.peak_abs_force, m * (a + G)) < 1e-14);
}

/// Simpson's rule for ∫ f over [a, b] on n (even) panels.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for k in 1..n {
        s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(a + k as f64 * h);
    }
    s * h / 3.0
}

/// A pendulum (1 kg at 0.5 m) swung up by a quarter turn with a quintic: τ = I q̈ + m g l sin q.
/// Fast enough (0.5 s) that the drive must brake the swing at the end (negative power).
#[test]
fn pendulum_swing_up_against_the_closed_forms() {
    let c = chain("pendulum.toml");
    let (m, l) = (1.0, 0.5);
    let inertia = m * l * l + 1e-6;
    let (dq, big_t) = (std::f64::consts::FRAC_PI_2, 0.5);
    let t = task_for(
        &c,
        &format!(
            "duration_s = 1.2\n[[motions]]\nmodule = \"q\"\nlaw = \"quintic\"\nfrom = 0.0\nto = {dq}\nstart_s = 0.1\nmove_s = {big_t}\n"
        ),
    );
    let r = inverse(&ChainModel::compile(&c), &t, 0.01).unwrap();
    let closed = |time: f64| {
        let k = t.kinematics(0, time);
        (inertia * k.qdd + m * G * l * k.q.sin(), k.qd)
    };
    for (k, &time) in r.t_s.iter().enumerate() {
        let (tau, qd) = closed(time);
        assert!((r.modules[0].force[k] - tau).abs() < 1e-12, "t = {time}");
        assert!((r.modules[0].power[k] - tau * qd).abs() < 1e-12);
    }
    let s = r.modules[0].summary;
    assert!(rel(s.net_work_j, m * G * l) < 1e-12, "{} vs m g l", s.net_work_j);
    let n = 200_000;
    let rms = (simpson(|x| closed(x).0.powi(2), 0.0, 1.2, n) / 1.2).sqrt();
    assert!(rel(s.rms_force, rms) < 1e-10, "{} vs {rms}", s.rms_force);
    // max(P, 0) has kinks: Simpson is only second order there, so compare to 1e-8
    let positive = simpson(|x| (closed(x).0 * closed(x).1).max(0.0), 0.0, 1.2, n);
    assert!(rel(s.positive_work_j, positive) < 1e-8, "{} vs {positive}", s.positive_work_j);
    assert!(s.positive_work_j > s.net_work_j, "the drive brakes the swing at the end");
    let peak = (0..=n).map(|k| closed(1.2 * k as f64 / n as f64).0.abs()).fold(0.0, f64::max);
    // the peaks are refined between the nodes: at least as high as a dense sampling (which
    // misses the top by ~(spacing / 2)² × curvature, ~1e-9 here), and not much higher
    let peak_speed = (0..=n).map(|k| closed(1.2 * k as f64 / n as f64).1.abs()).fold(0.0, f64::max);
    let peak_power = (0..=n).map(|k| closed(1.2 * k as f64 / n as f64)).map(|(f, v)| (f * v).abs()).fold(0.0, f64::max);
    for (what, got, dense) in [
        ("force", s.peak_abs_force, peak),
        ("speed", s.peak_abs_speed, peak_speed),
        ("power", s.peak_abs_power_w, peak_power),
    ] {
        assert!(got >= dense * (1.0 - 1e-15) && rel(got, dense) < 1e-8, "peak {what} {got} vs {dense}");
    }
    assert!(rel(s.peak_abs_speed, 15.0 * dq / (8.0 * big_t)) < 1e-15);
}

/// A move that ends with the task: the holding torque after the last corner is seen only by
/// the last sample (the pieces see the decelerating side), and it is the peak.
#[test]
fn the_peak_can_be_the_holding_torque_at_the_very_end() {
    let c = chain("pendulum.toml");
    let t = task_for(
        &c,
        "duration_s = 2.0\n[[motions]]\nmodule = \"q\"\nlaw = \"trapezoid\"\nfrom = 0.0\n\
         to = 1.5707963267948966\nstart_s = 0.0\nmove_s = 2.0\naccel_fraction = 0.25\n",
    );
    let r = inverse(&ChainModel::compile(&c), &t, 0.1).unwrap();
    let hold = 1.0 * G * 0.5;
    assert!(rel(*r.modules[0].force.last().unwrap(), hold) < 1e-15);
    assert!(rel(r.modules[0].summary.peak_abs_force, hold) < 1e-15, "{:?}", r.modules[0].summary);
}

fn assert_energy_balance(name: &str, r: &InverseRun) {
    let e = &r.energy;
    let scale: f64 = r.modules.iter().map(|m| m.summary.positive_work_j).sum();
    let change = e.kinetic_end_j - e.kinetic_start_j + e.potential_end_j - e.potential_start_j;
    let sum: f64 = r.modules.iter().map(|m| m.summary.net_work_j).sum();
    assert!((sum - change).abs() <= 1e-10 * scale, "{name}: Σ W = {sum} J vs ΔT + ΔV = {change} J");
    assert!(e.audit.max_relative_residual < 1e-10, "{name}: along the task {e:?}");
    for m in &r.modules {
        assert!(m.summary.positive_work_j >= m.summary.net_work_j - 1e-12 * scale, "{name}/{}", m.name);
        assert!(m.summary.positive_work_j >= 0.0);
    }
}

/// Σ work = ΔT + ΔV on every shipped task and on a made-up one that overlaps all three laws
/// on the six-module arm (rotated frames, inertia products, ends not at rest).
#[test]
fn the_work_of_the_drives_is_the_change_in_energy() {
    for (path, model, _) in modyn::input::builtin::TASKS {
        let c = chain(model);
        let r = inverse(&ChainModel::compile(&c), &shipped_task(path, &c), 0.01).unwrap();
        assert_energy_balance(path, &r);
    }
    let c = chain("six-module.toml");
    let names = c.coordinate_names();
    let laws = [
        "law = \"trapezoid\"\naccel_fraction = 0.2",
        "law = \"s-curve\"\naccel_fraction = 0.4\njerk_fraction = 0.3",
        "law = \"quintic\"",
    ];
    let mut text = String::from("duration_s = 2.0\n");
    for (i, name) in names.iter().enumerate() {
        let (start, len) = (0.1 * i as f64, 1.9 - 0.2 * i as f64);
        text += &format!(
            "[[motions]]\nmodule = \"{name}\"\n{}\nfrom = {}\nto = {}\nstart_s = {start}\nmove_s = {len}\n",
            laws[i % 3],
            0.1 * i as f64 - 0.2,
            0.7 - 0.3 * i as f64
        );
    }
    let r = inverse(&ChainModel::compile(&c), &task_for(&c, &text), 0.01).unwrap();
    assert_energy_balance("six-module", &r);
}

/// The totals are integrated exactly between breakpoints, so the sample spacing (which also
/// cuts the quadrature pieces) does not change them beyond rounding.
#[test]
fn the_totals_do_not_depend_on_the_sample_spacing() {
    let c = chain("trttr-demining.toml");
    let t = shipped_task("tasks/trttr-demining.toml", &c);
    let base = inverse(&ChainModel::compile(&c), &t, 0.01).unwrap();
    for dt in [0.1, 0.0037, 1.0] {
        let r = inverse(&ChainModel::compile(&c), &t, dt).unwrap();
        assert!(r.quadrature_pieces != base.quadrature_pieces);
        for (a, b) in r.modules.iter().zip(&base.modules) {
            let (sa, sb) = (a.summary, b.summary);
            let scale = sb.positive_work_j.max(1.0);
            assert!((sa.net_work_j - sb.net_work_j).abs() < 1e-12 * scale, "{} dt {dt}", a.name);
            assert!((sa.positive_work_j - sb.positive_work_j).abs() < 1e-12 * scale, "{} dt {dt}", a.name);
            assert!(rel(sa.rms_force, sb.rms_force) < 1e-12, "{} dt {dt}", a.name);
            // the peaks are refined between the quadrature nodes, not taken from the samples
            assert!(rel(sa.peak_abs_force, sb.peak_abs_force) < 1e-12, "{} dt {dt}", a.name);
            assert!(rel(sa.peak_abs_power_w, sb.peak_abs_power_w) < 1e-12, "{} dt {dt}", a.name);
        }
    }
}

#[test]
fn the_samples_are_rnea_at_the_tasks_state() {
    let c = chain("trttr-demining.toml");
    let t = shipped_task("tasks/trttr-demining.toml", &c);
    let r = inverse(&ChainModel::compile(&c), &t, 0.05).unwrap();
    assert_eq!(r.t_s.len(), 65);
    assert_eq!((r.t_s[0], *r.t_s.last().unwrap()), (0.0, 3.2));
    let model = ChainModel::compile(&c);
    let mut ws = Workspace::new(&model);
    let (mut q, mut qd, mut qdd) = ([0.0; 5], [0.0; 5], [0.0; 5]);
    for (k, &time) in r.t_s.iter().enumerate() {
        t.state(time, &mut q, &mut qd, &mut qdd);
        let tau = rnea(&model, &mut ws, &q, &qd, &qdd);
        for (i, m) in r.modules.iter().enumerate() {
            assert_eq!((m.position[k], m.velocity[k], m.acceleration[k]), (q[i], qd[i], qdd[i]));
            assert_eq!(m.force[k], tau[i]);
            assert_eq!(m.power[k], tau[i] * qd[i]);
            assert!(m.summary.peak_abs_force >= tau[i].abs() && m.summary.peak_abs_speed >= qd[i].abs());
        }
    }
    // the fast path gives the same numbers, bit for bit (the same two computations)
    let mut fast = TaskForces::new(&c, &t).unwrap();
    let mut tau = vec![0.0; r.t_s.len() * 5];
    fast.forces(&r.t_s, &mut tau);
    for (k, row) in tau.chunks_exact(5).enumerate() {
        for (i, m) in r.modules.iter().enumerate() {
            assert_eq!(row[i], m.force[k]);
        }
    }
    // every module ends where its motion goes, at rest
    for (m, motion) in r.modules.iter().zip(&t.motions) {
        assert_eq!(*m.position.last().unwrap(), motion.to);
        assert_eq!(*m.velocity.last().unwrap(), 0.0);
        assert!(rel(m.summary.peak_abs_speed, motion.peak_speed()) < 1e-12, "{}", m.name);
    }
}

/// One after another: a module does no work outside its own move; the coupling changes the
/// forces of the others (the same moves together need more force on the base).
#[test]
fn in_the_sequential_task_each_module_works_only_during_its_move() {
    let c = chain("trttr-demining.toml");
    let seq = shipped_task("tasks/trttr-demining-sequential.toml", &c);
    let r = inverse(&ChainModel::compile(&c), &seq, 0.01).unwrap();
    for (i, m) in r.modules.iter().enumerate() {
        let motion = seq.motion_of(i).unwrap();
        for (k, &time) in r.t_s.iter().enumerate() {
            if time < motion.start_s || time > motion.end_s() {
                assert_eq!((m.velocity[k], m.power[k]), (0.0, 0.0), "{} at {time}", m.name);
            }
        }
    }
    let together = inverse(&ChainModel::compile(&c), &shipped_task("tasks/trttr-demining.toml", &c), 0.01).unwrap();
    assert!(together.modules[0].summary.peak_abs_force > r.modules[0].summary.peak_abs_force);
    // the same start and end pose: the same total work
    assert!((together.energy.net_work_j - r.energy.net_work_j).abs() < 1e-10);
}

/// Without motions the drives hold the pose against gravity: planar two-link closed forms.
#[test]
fn holding_a_pose_costs_no_work() {
    let c = chain("planar-2link.toml");
    let (q1, q2) = (0.3f64, -0.7f64);
    let t = task_for(&c, &format!("duration_s = 1.0\n[initial]\nq1 = {q1}\nq2 = {q2}\n"));
    let r = inverse(&ChainModel::compile(&c), &t, 0.1).unwrap();
    let (m1, m2, l1, lc1, lc2) = (2.0, 1.5, 1.0, 0.5, 0.4);
    let g2 = m2 * lc2 * G * (q1 + q2).cos();
    let g1 = (m1 * lc1 + m2 * l1) * G * q1.cos() + g2;
    for (m, g) in r.modules.iter().zip([g1, g2]) {
        assert!(m.force.iter().all(|f| (f - g).abs() < 1e-12), "{}", m.name);
        let s = m.summary;
        assert_eq!((s.net_work_j, s.positive_work_j, s.peak_abs_speed), (0.0, 0.0, 0.0));
        assert!(rel(s.rms_force, g.abs()) < 1e-12 && rel(s.peak_abs_force, g.abs()) < 1e-14);
    }
}

#[test]
fn bad_spacing_and_a_task_for_another_chain_are_refused() {
    let c = chain("lift.toml");
    let t = shipped_task("tasks/lift.toml", &c);
    assert!(matches!(
        inverse(&ChainModel::compile(&c), &t, 0.0),
        Err(InverseError::Sampling(SamplingError::Spacing(_)))
    ));
    assert!(matches!(
        inverse(&ChainModel::compile(&c), &t, -1.0),
        Err(InverseError::Sampling(SamplingError::Spacing(_)))
    ));
    assert!(matches!(
        inverse(&ChainModel::compile(&c), &t, 1e-9),
        Err(InverseError::Sampling(SamplingError::TooMany { .. }))
    ));
    let err = inverse(&ChainModel::compile(&chain("pendulum.toml")), &t, 0.01).unwrap_err();
    assert!(matches!(err, InverseError::WrongChain { .. }), "{err}");
    assert!(matches!(TaskForces::new(&chain("pendulum.toml"), &t), Err(InverseError::WrongChain { .. })));
}

/// Each bad task file is refused with one message naming file, line, key, value, expectation.
#[test]
fn bad_task_files_are_refused_clearly() {
    let c = chain("trttr-demining.toml");
    let good = std::fs::read_to_string(root().join("tasks/trttr-demining.toml")).unwrap();
    let v1 = "module = \"v1\"";
    let cases: &[(&str, String, &[&str])] = &[
        (
            "unknown module",
            good.replacen(v1, "module = \"v9\"", 1),
            &["t.toml:13:10:", "motions[0].module", "\"v9\"", "v1, q1, v2, v3, q2"],
        ),
        (
            "duplicate module",
            good.replacen("module = \"q1\"", v1, 1),
            &["motions[1].module", "already moves in motions[0]"],
        ),
        (
            "bad law",
            good.replacen("law = \"s-curve\"", "law = \"cubic\"", 1),
            &["motions[0].law", "\"cubic\"", "trapezoid", "s-curve", "quintic"],
        ),
        (
            "zero move",
            good.replacen("move_s = 2.8", "move_s = 0.0", 1),
            &["motions[0].move_s", "0.0", "positive move duration"],
        ),
        (
            "negative start",
            good.replacen("start_s = 0.0", "start_s = -1.0", 1),
            &["motions[0].start_s", "-1.0", "non-negative start time"],
        ),
        (
            "zero duration",
            good.replacen("duration_s = 3.2 ", "duration_s = 0.0 ", 1),
            &["duration_s", "0.0", "positive duration"],
        ),
        (
            "late",
            good.replacen("move_s = 2.8", "move_s = 3.5", 1),
            &["motions[0].move_s", "3.5", "ends at start_s + move_s = 3.5 s", "duration_s = 3.2"],
        ),
        (
            "accel too big",
            good.replacen("accel_fraction = 0.25", "accel_fraction = 0.6", 1),
            &["motions[0].accel_fraction", "0.6", "0 < accel_fraction <= 0.5"],
        ),
        (
            "accel zero",
            good.replacen("accel_fraction = 0.25", "accel_fraction = 0.0", 1),
            &["motions[0].accel_fraction", "0 < accel_fraction"],
        ),
        (
            "jerk too big",
            good.replacen("jerk_fraction = 0.5", "jerk_fraction = 1.5", 1),
            &["motions[0].jerk_fraction", "1.5", "0 < jerk_fraction <= 1"],
        ),
        (
            "missing accel",
            good.replacen("accel_fraction = 0.25\njerk", "jerk", 1),
            &["motions[0].accel_fraction", "s-curve needs `accel_fraction`"],
        ),
        (
            "accel on quintic",
            good.replacen("law = \"quintic\"", "law = \"quintic\"\naccel_fraction = 0.2", 1),
            &["motions[3].accel_fraction", "applies only to laws \"trapezoid\" and \"s-curve\""],
        ),
        (
            "jerk on trapezoid",
            good.replacen("law = \"trapezoid\"", "law = \"trapezoid\"\njerk_fraction = 0.2", 1),
            &["motions[1].jerk_fraction", "applies only to law \"s-curve\""],
        ),
        ("nan", good.replacen("to = 0.5 ", "to = nan ", 1), &["motions[0].to", "nan", "finite end position [m]"]),
        (
            "nan rotation",
            good.replacen("from = 0.0", "from = nan", 2),
            &["motions[0].from", "nan", "finite start position [m]"],
        ),
        ("inf start", good.replacen("start_s = 0.0", "start_s = inf", 1), &["motions[0].start_s", "inf", "finite"]),
        (
            "unknown key",
            good.replacen("law = \"trapezoid\"", "law = \"trapezoid\"\nspeed = 1.0", 1),
            &["motions[1].speed", "unknown field"],
        ),
        ("missing to", good.replacen("to = 0.5 ", "# ", 1), &["motions[0]", "missing field `to`"]),
        (
            "initial unknown",
            good.replacen("[[motions]]", "[initial]\nq7 = 1.0\n\n[[motions]]", 1),
            &["initial.q7", "1.0", "unknown module `q7`"],
        ),
        (
            "initial moving",
            good.replacen("[[motions]]", "[initial]\nq1 = 1.0\n\n[[motions]]", 1),
            &["initial.q1", "moves in motions[1]"],
        ),
        ("initial nan", good.replacen("[[motions]]", "[initial]\nnope = 1\n[[motions]]", 1), &["initial.nope"]),
    ];
    for (name, text, needles) in cases {
        assert_ne!(text, &good, "{name}: the replacement did not apply");
        let err =
            modyn::input::task::parse(&SourceFile::from_text("t.toml", text.clone()), &c).unwrap_err().to_string();
        for needle in *needles {
            assert!(err.contains(needle), "{name}: `{needle}` not in:\n{err}");
        }
        assert!(err.contains(" | "), "{name}: the line is quoted:\n{err}");
    }
}

// ---------------------------------------------------------------------------------------------
// The command.

const DEMINING: [&str; 4] = ["inverse", "models/trttr-demining.toml", "--task", "tasks/trttr-demining.toml"];

#[test]
fn inverse_csv_has_the_documented_columns() {
    let o = modyn(&DEMINING);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let mut lines = out.lines();
    let mut expected = vec!["t_s".to_string()];
    for (name, [p, v, a, f]) in [
        ("v1", ["m", "m_s", "m_s2", "n"]),
        ("q1", ["rad", "rad_s", "rad_s2", "nm"]),
        ("v2", ["m", "m_s", "m_s2", "n"]),
        ("v3", ["m", "m_s", "m_s2", "n"]),
        ("q2", ["rad", "rad_s", "rad_s2", "nm"]),
    ] {
        expected.extend([
            format!("{name}_pos_{p}"),
            format!("{name}_vel_{v}"),
            format!("{name}_acc_{a}"),
            format!("{name}_force_{f}"),
            format!("{name}_power_w"),
        ]);
    }
    assert_eq!(lines.next().unwrap(), expected.join(","));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 321, "0, 0.01, …, 3.2 s");
    assert!(rows.iter().all(|r| r.len() == 26));
    assert_eq!(rows[320][0], 3.2);
    assert_eq!(rows[320][6], std::f64::consts::FRAC_PI_2, "q1 ends at π/2");
}

#[test]
fn inverse_json_and_text_have_the_summary() {
    let o = modyn(&[DEMINING.as_slice(), &["--format", "json", "--sample-dt-s", "0.1"]].concat());
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(doc["model"], "trttr-demining");
    assert_eq!(doc["task"]["motions"][1]["law"], "trapezoid");
    assert_eq!(doc["series"]["t_s"].as_array().unwrap().len(), 33);
    assert_eq!(doc["series"]["q1_force_nm"].as_array().unwrap().len(), 33);
    let q1 = &doc["summary"][1];
    assert_eq!(q1["module"], "q1");
    for key in [
        "peak_abs_force_nm",
        "rms_force_nm",
        "peak_abs_speed_rad_s",
        "peak_abs_power_w",
        "positive_work_j",
        "net_work_j",
    ] {
        assert!(q1[key].is_number(), "{key} in {q1}");
    }
    assert!(doc["summary"][0]["peak_abs_force_n"].is_number());
    assert!(doc["energy_audit"]["residual_j"].as_f64().unwrap().abs() < 1e-9);

    let o = modyn(&[DEMINING.as_slice(), &["--format", "text"]].concat());
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    for needle in
        ["task `trttr-demining`", "peak |F|", "positive work", "N·m", "rad/s", "energy audit", "ΔT = ", "ΔV = "]
    {
        assert!(out.contains(needle), "`{needle}` not in\n{out}");
    }
    assert_eq!(out.lines().filter(|l| l.starts_with("v1 ") || l.starts_with("q2 ")).count(), 2, "{out}");
}

#[test]
fn inverse_out_writes_csv_json_and_plots_and_never_an_input() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let o = modyn(&["inverse", "models/lift.toml", "--task", "tasks/lift.toml", "--out", d]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    for name in ["lift.csv", "lift.json", "lift-force.svg", "lift-force.png", "lift-power.svg", "lift-power.png"] {
        let p = dir.path().join(name);
        assert!(p.is_file() && out.contains(&p.display().to_string()), "{name}: {out}");
    }
    assert!(out.contains("49.05 J"), "m g Δh in the summary: {out}");
    let svg = std::fs::read_to_string(dir.path().join("lift-force.svg")).unwrap();
    assert!(svg.contains("force [N]") && svg.contains("time [s]"));
    assert!(std::fs::read_to_string(dir.path().join("lift-power.svg")).unwrap().contains("power [W]"));

    // a task file that happens to sit where an output would go is not overwritten
    let task: PathBuf = dir.path().join("lift.csv");
    std::fs::copy(root().join("tasks/lift.toml"), &task).unwrap();
    let before = std::fs::read_to_string(&task).unwrap();
    let o = modyn(&["inverse", "models/lift.toml", "--task", task.to_str().unwrap(), "--out", d]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("input"), "{}", text(&o).1);
    assert_eq!(std::fs::read_to_string(&task).unwrap(), before);
}

#[test]
fn inverse_refuses_vehicles_bad_tasks_and_bad_spacings_with_exit_code_1() {
    let o = modyn(&["inverse", "models/articulated-inspection.toml", "--task", "tasks/lift.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("serial-chain models"), "{}", text(&o).1);

    let o = modyn(&["inverse", "models/pendulum.toml", "--task", "tasks/lift.toml"]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o).1;
    assert!(err.contains("tasks/lift.toml:11:10:") && err.contains("motions[0].module"), "{err}");

    let o = modyn(&["inverse", "models/lift.toml", "--task", "tasks/none.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("tasks/none.toml"));

    for dt in ["0", "-0.1", "nan"] {
        let arg = format!("--sample-dt-s={dt}");
        let o = modyn(&["inverse", "models/lift.toml", "--task", "tasks/lift.toml", &arg]);
        assert_eq!(o.status.code(), Some(1), "dt {dt}");
        assert!(text(&o).1.contains("--sample-dt-s"), "{}", text(&o).1);
    }
    let o = modyn(&["inverse", "models/lift.toml", "--task", "tasks/lift.toml", "--sample-dt-s", "1e-9"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("more than"), "{}", text(&o).1);
}
