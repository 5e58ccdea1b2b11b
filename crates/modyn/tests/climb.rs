//! The climb simulation (`sim::climb`): two closed forms (steady rolling with ample friction;
//! a body sliding on spinning wheels), the energy audit at tight tolerance, bad input named by
//! file, line and key, and the fixed-vs-feedback comparison that docs/climbing.md states.

#![allow(clippy::result_large_err)] // as the library: an input error carries its location

use modyn::input::{InputError, SourceFile, builtin, climb_scenario};
use modyn::sim::climb::{ClimbRun, ClimbScenario, ClimbSummary, simulate};
use modyn::sizing::traction::STANDARD_GRAVITY_M_S2;

const FIXED_VERTICAL: &str = "scenarios/climb-vertical-fixed.toml";

fn text(path: &str) -> String {
    builtin::climb(path).text
}

fn parse(name: &str, text: &str) -> Result<ClimbScenario, InputError> {
    climb_scenario::parse(&SourceFile::from_text(name, text), &builtin::articulated_inspection())
}

fn shipped(path: &str) -> ClimbScenario {
    parse(path, &text(path)).unwrap()
}

fn run(s: &ClimbScenario, dt: f64) -> ClimbRun {
    simulate(&builtin::articulated_inspection(), s, Some(dt)).unwrap()
}

/// `text` with the line that starts with `key =` replaced by `key = value`.
fn with(text: &str, key: &str, value: &str) -> String {
    let mut found = false;
    let out: Vec<String> = text
        .lines()
        .map(|l| {
            if l.starts_with(&format!("{key} =")) {
                found = true;
                format!("{key} = {value}")
            } else {
                l.to_string()
            }
        })
        .collect();
    assert!(found, "no key {key}");
    out.join("\n") + "\n"
}

/// With friction far above what the climb needs, the wheels roll: at the steady speed the
/// torque per wheel is r (m g sin γ + C_rr Σ N) / n, Σ N = 4 F_n while all wheels touch
/// (E001-11), and the body moves at the wheel speed the PI holds, less a creep below v_ε.
#[test]
fn ample_friction_rolls_at_the_closed_form_torque() {
    let robot = builtin::articulated_inspection();
    let m = robot.base.mass_kg + robot.trailer.mass_kg;
    let r = robot.wheels.radius_m;
    for (incline, press) in [("90.0", 66.0), ("30.0", 60.0)] {
        let mut t = text(FIXED_VERTICAL);
        t = with(&t, "incline_deg", incline);
        t = with(&t, "friction_peak", "2.0");
        t = with(&t, "friction_sliding", "2.0");
        t = with(&t, "bearing_damping_nms", "0.0");
        t = with(&t, "preload_force_per_leg_n", &press.to_string());
        t = with(&t, "rtol", "1e-9");
        t = with(&t, "atol", "1e-12");
        let s = parse("ample.toml", &t).unwrap();
        let out = run(&s, 0.5);
        let last = out.rows.last().unwrap();
        let gamma = s.pipe.incline_rad;
        let crr = s.pipe.rolling_resistance_coefficient;
        let expect = r * (m * STANDARD_GRAVITY_M_S2 * gamma.sin() + crr * 4.0 * press) / 8.0;
        let (speed, wheel_speed, slip, torque) = (last[2], last[3], last[4], last[6]);
        assert!((torque / expect - 1.0).abs() < 1e-6, "γ {incline}: {torque} vs {expect}");
        assert!((wheel_speed * r / 0.1 - 1.0).abs() < 1e-6, "γ {incline}: ω = {wheel_speed}");
        assert!(slip > 0.0 && slip < s.pipe.dry.regularisation_velocity_m_s, "γ {incline}: creep {slip}");
        assert!((speed + slip - wheel_speed * r).abs() < 1e-12);
        assert_eq!(last[5], press, "the fixed press stays at its preload");
    }
}

/// With the press too weak to hold, the wheels spin up toward the motor's line and the body
/// slides down on them: with μ_k = μ_p the slip curve is μ_p s / √(s² + v_ε²), within
/// (v_ε / s)² ≈ 1e-8 of μ_p, so the body falls at the constant a = (μ_p 4 F_n − m g) / m.
#[test]
fn a_weak_press_slides_down_at_the_closed_form_acceleration() {
    let robot = builtin::articulated_inspection();
    let m = robot.base.mass_kg + robot.trailer.mass_kg;
    let (mu, press) = (0.5, 30.0);
    let mut t = text(FIXED_VERTICAL);
    t = with(&t, "friction_peak", &mu.to_string());
    t = with(&t, "friction_sliding", &mu.to_string());
    t = with(&t, "preload_force_per_leg_n", &press.to_string());
    t = with(&t, "t_end_s", "2.0");
    t = with(&t, "rtol", "1e-10");
    t = with(&t, "atol", "1e-12");
    let s = parse("slide.toml", &t).unwrap();
    let out = run(&s, 0.5);
    let a = (mu * 4.0 * press - m * STANDARD_GRAVITY_M_S2) / m;
    let (x, v) = (out.column("position_m"), out.column("speed_m_s"));
    let (t1, t2) = (out.rows[2][0], out.rows[4][0]);
    assert_eq!((t1, t2), (1.0, 2.0));
    assert!(out.column("slip_velocity_m_s")[2] > 1.0, "sliding fast");
    assert!(((v[4] - v[2]) / (a * (t2 - t1)) - 1.0).abs() < 1e-6, "{} vs {a}", (v[4] - v[2]) / (t2 - t1));
    let x2 = x[2] + v[2] * (t2 - t1) + 0.5 * a * (t2 - t1) * (t2 - t1);
    assert!((x[4] - x2).abs() < 1e-6, "{} vs {x2}", x[4]);
}

/// Motor and press work equal ΔT + ΔV_g + ΔV_spring + the slip, rolling and bearing losses to
/// 1e-8 of the largest term at rtol 1e-10, on a smooth climb and on the wet patch's stick–slip
/// with its events and the feedback's press moves; and the terms are what they say.
#[test]
fn the_energy_audit_closes_at_tight_tolerance() {
    let robot = builtin::articulated_inspection();
    let m = robot.base.mass_kg + robot.trailer.mass_kg;
    for (path, t_end) in [("scenarios/climb-vertical-feedback.toml", "4.0"), ("scenarios/climb-wet-fixed.toml", "13.0")]
    {
        let mut t = text(path);
        t = with(&t, "t_end_s", t_end);
        t = with(&t, "rtol", "1e-10");
        t = with(&t, "atol", "1e-13");
        let s = parse(path, &t).unwrap();
        let out = run(&s, 0.1);
        let a = out.summary.energy_audit;
        assert!(a.max_relative_residual < 1e-8, "{path}: {a:?}");
        assert!((a.gravity_j - m * STANDARD_GRAVITY_M_S2 * out.summary.climbed_m).abs() < 1e-9 * a.gravity_j.abs());
        assert!(a.slip_j > 0.0 && a.rolling_j > 0.0 && a.damping_j > 0.0, "{path}: {a:?}");
        // the press work is the springs' energy (no other sink on the nut)
        assert!((a.press_work_j - a.spring_j).abs() < 1e-8 * a.motor_work_j, "{path}: {a:?}");
    }
}

#[test]
fn bad_input_names_its_file_line_and_key() {
    let t = text(FIXED_VERTICAL);
    let line_of = |key: &str| t.lines().position(|l| l.starts_with(&format!("{key} ="))).unwrap() + 1;
    let cases: [(&str, String, &str, &str); 8] = [
        ("friction_sliding", with(&t, "friction_sliding", "0.6"), "pipe.friction_sliding", "peak"),
        ("incline_deg", with(&t, "incline_deg", "95.0"), "pipe.incline_deg", "90"),
        ("kind", with(&t, "kind", "\"pid\""), "controller.kind", "force-feedback"),
        ("motor", with(&t, "motor", "\"Waveshare 40 kg·cm serial bus servo\""), "drive.motor", "no-load speed"),
        ("speed_m_s", with(&t, "speed_m_s", "0.5"), "controller.speed_m_s", "no-load speed"),
        ("wheels_per_motor", with(&t, "wheels_per_motor", "0"), "drive.wheels_per_motor", "one leg"),
        ("max_travel_m", with(&t, "max_travel_m", "-0.02"), "press.max_travel_m", "above min_travel_m"),
        ("rtol", with(&t, "rtol", "2.0"), "solver.rtol", "between"),
    ];
    for (line_key, bad, key, words) in cases {
        let e = parse("bad.toml", &bad).unwrap_err();
        assert_eq!(e.key.as_deref(), Some(key), "{e}");
        assert_eq!(e.location.line, line_of(line_key), "{e}");
        assert!(e.message.contains(words) && e.to_string().starts_with("bad.toml:"), "{e}");
    }
    // a key of the other controller, a half-given wet patch, an unknown key
    let e = parse("bad.toml", &t.replace("speed_ki = 0.4", "speed_ki = 0.4\nassumed_friction = 0.5")).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("controller.assumed_friction"), "{e}");
    let e = parse("bad.toml", &t.replace("diameter_mm = 400.0", "diameter_mm = 400.0\nwet_from_m = 1.0")).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("pipe.wet_from_m"), "{e}");
    assert!(e.message.contains("all three"), "{e}");
    let e = parse("bad.toml", &t.replace("[press]", "[press]\nlead_m = 0.002")).unwrap_err();
    assert!(e.message.contains("unknown field `lead_m`"), "{e}");
    // a force-feedback controller missing one of its keys
    let fb = text("scenarios/climb-vertical-feedback.toml");
    let e = parse("bad.toml", &fb.replace("release_s = 5.0\n", "")).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("controller.release_s"), "{e}");
    // a model without a wall press
    let mut bare = builtin::articulated_inspection();
    bare.wall_press = None;
    let e = climb_scenario::parse(&SourceFile::from_text("c.toml", t.clone()), &bare).unwrap_err();
    assert!(e.message.contains("[wall_press]"), "{e}");
    // the dispatch: a climb has a [pipe] table, a vehicle scenario has not
    assert!(climb_scenario::is_climb(&t));
    assert!(!climb_scenario::is_climb(builtin::CASES[1].1));
}

/// The four shipped climbs, as docs/climbing.md's table prints them.
fn table() -> (String, [ClimbSummary; 4]) {
    let names = modyn::report::climb::COMPARED;
    let robot = builtin::articulated_inspection();
    let summaries = names.map(|n| simulate(&robot, &shipped(&format!("scenarios/{n}.toml")), None).unwrap().summary);
    (modyn::report::climb::comparison_table(&names, &summaries), summaries)
}

/// docs/climbing.md's comparison: force feedback beats the fixed preload on two of slip
/// distance, energy per metre and peak press in both pipes, and loses the third by less than
/// half: in the dry pipe it presses 15 % less and spends less energy for under 1 mm more slip
/// (creep at a higher share of the friction); on the wet patch the fixed preload loses its grip
/// and stalls at the edge, while the feedback presses up to what the wet wall needs.
#[test]
fn force_feedback_beats_the_fixed_preload_as_the_docs_state() {
    let (rendered, [vf, vb, wf, wb]) = table();
    println!("{rendered}");
    // dry: less press, less energy; the slip a little more
    assert!(vb.peak_normal_force_n < 0.9 * vf.peak_normal_force_n);
    assert!(vb.energy_per_metre_j_m < vf.energy_per_metre_j_m);
    assert!(vb.slip_distance_m < 1.5 * vf.slip_distance_m && vb.slip_distance_m - vf.slip_distance_m < 1e-3);
    // wet: far less slip and energy, climbs past the patch; the press higher, but by under half
    assert!(wb.slip_distance_m < wf.slip_distance_m / 5.0);
    assert!(wb.energy_per_metre_j_m < 0.7 * wf.energy_per_metre_j_m);
    assert!(wf.climbed_m < 1.05 && wb.climbed_m > 1.5, "fixed stalls at the wet edge (1 m), feedback climbs on");
    assert!(wb.peak_normal_force_n < 1.5 * wf.peak_normal_force_n);
    // and the docs quote exactly these numbers
    let docs = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/climbing.md")).unwrap();
    assert!(docs.contains(&rendered), "docs/climbing.md's table is stale; it should read:\n{rendered}");
}

/// The sensors' noise comes from the scenario's seed: the same seed gives the same run bit for
/// bit, another seed another run (the noise reaches the press), with the same outcome.
#[test]
fn the_noise_is_seeded() {
    let base = with(&text("scenarios/climb-wet-feedback.toml"), "t_end_s", "13.0");
    let a = run(&parse("a.toml", &base).unwrap(), 0.5);
    let b = run(&parse("b.toml", &base).unwrap(), 0.5);
    assert_eq!(a.rows, b.rows);
    let c = run(&parse("c.toml", &with(&base, "seed", "2")).unwrap(), 0.5);
    assert_ne!(a.rows, c.rows);
    assert!(
        (a.summary.climbed_m - c.summary.climbed_m).abs() < 0.02,
        "{} vs {}",
        a.summary.climbed_m,
        c.summary.climbed_m
    );
}
