//! Climb scenario files: seed 001's robot climbing a straight pipe with slip (`sim::climb`). A
//! scenario with a `[pipe]` table is a climb; `modyn simulate` dispatches on it
//! ([`is_climb`]). docs/model-format.md describes every key; in short:
//!
//! ```toml
//! [pipe]
//! incline_deg = 90.0                  # γ, 0 (horizontal) to 90 (vertical)
//! diameter_mm = 400.0
//! friction_peak = 0.5                 # μ_p of the slip curve
//! friction_sliding = 0.4              # μ_k, 0 < μ_k <= μ_p
//! regularisation_velocity_m_s = 0.001 # optional, default 0.001
//! rolling_resistance_coefficient = 0.05  # optional: the model's [traction] value otherwise
//! wet_from_m = 1.0                    # optional, all three or none: the wet patch
//! wet_friction_peak = 0.3
//! wet_friction_sliding = 0.25
//! [drive]
//! motor = "Feetech STS3046"           # a catalogue motor with stall torque and no-load speed,
//! # or: max_wheel_torque_nm = 1.96 and no_load_speed_rad_s = 4.76 (at the wheel)
//! wheels_per_motor = 2
//! bearing_damping_nms = 0.0           # optional
//! [press]                             # the lead-screw actuator
//! time_constant_s = 0.05
//! max_rate_m_s = 0.005
//! min_travel_m = -0.01
//! max_travel_m = 0.03
//! [controller]
//! kind = "fixed"                      # or "force-feedback" (its keys: docs/model-format.md)
//! sample_rate_hz = 100.0
//! speed_m_s = 0.1
//! ramp_s = 1.0
//! speed_kp = 0.5
//! speed_ki = 2.0
//! preload_force_per_leg_n = 70.0
//! [solver]
//! t_end_s = 20.0
//! rtol = 1e-6
//! atol = 1e-9
//! sample_dt_s = 0.01                  # optional
//! ```

use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::source::{InputError, LoadError, SourceFile};
use super::values::{Expect, bounded, checked};
use crate::math::sampling::DEFAULT_SAMPLE_DT_S;
use crate::model::{DrivenWheels, Vehicle};
use crate::sim::climb::friction::SlipCurve;
use crate::sim::climb::{
    ClimbController, ClimbScenario, ControllerKind, ForceFeedback, Pipe, PressActuator, WheelMotor,
};
use crate::sim::integrator::Tolerances;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ClimbFile {
    name: Option<Spanned<String>>,
    description: Option<String>,
    pipe: PipeFile,
    drive: DriveFile,
    press: PressFile,
    controller: Spanned<ControllerFile>,
    solver: SolverFile,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PipeFile {
    incline_deg: Spanned<f64>,
    diameter_mm: Spanned<f64>,
    friction_peak: Spanned<f64>,
    friction_sliding: Spanned<f64>,
    regularisation_velocity_m_s: Option<Spanned<f64>>,
    rolling_resistance_coefficient: Option<Spanned<f64>>,
    wet_from_m: Option<Spanned<f64>>,
    wet_friction_peak: Option<Spanned<f64>>,
    wet_friction_sliding: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DriveFile {
    motor: Option<Spanned<String>>,
    max_wheel_torque_nm: Option<Spanned<f64>>,
    no_load_speed_rad_s: Option<Spanned<f64>>,
    wheels_per_motor: Spanned<i64>,
    bearing_damping_nms: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PressFile {
    time_constant_s: Spanned<f64>,
    max_rate_m_s: Spanned<f64>,
    min_travel_m: Spanned<f64>,
    max_travel_m: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ControllerFile {
    kind: Spanned<String>,
    sample_rate_hz: Spanned<f64>,
    speed_m_s: Spanned<f64>,
    ramp_s: Spanned<f64>,
    speed_kp: Spanned<f64>,
    speed_ki: Spanned<f64>,
    preload_force_per_leg_n: Spanned<f64>,
    assumed_friction: Option<Spanned<f64>>,
    traction_margin: Option<Spanned<f64>>,
    min_force_per_leg_n: Option<Spanned<f64>>,
    max_force_per_leg_n: Option<Spanned<f64>>,
    slip_threshold_m_s: Option<Spanned<f64>>,
    slip_gain_n_per_m: Option<Spanned<f64>>,
    release_s: Option<Spanned<f64>>,
    slip_filter_s: Option<Spanned<f64>>,
    force_gain_m_per_n_s: Option<Spanned<f64>>,
    load_cell_noise_n: Option<Spanned<f64>>,
    speed_noise_m_s: Option<Spanned<f64>>,
    seed: Option<Spanned<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SolverFile {
    t_end_s: Spanned<f64>,
    rtol: Spanned<f64>,
    atol: Spanned<f64>,
    sample_dt_s: Option<Spanned<f64>>,
}

/// Default v_ε of the slip curve [m/s].
pub const DEFAULT_REGULARISATION_VELOCITY_M_S: f64 = 1e-3;

/// Whether the TOML text is a climb scenario: it has a top-level `[pipe]` table. Text that is
/// not TOML is not (the scenario loader that reads it will say why).
pub fn is_climb(text: &str) -> bool {
    text.parse::<toml::Table>().is_ok_and(|t| t.get("pipe").is_some_and(toml::Value::is_table))
}

/// Reads a climb scenario for `vehicle`.
pub fn load(path: &Path, vehicle: &Vehicle) -> Result<ClimbScenario, LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse(&source, vehicle)?)
}

/// Validates a climb scenario from its text, for `vehicle` (which must have a `[wall_press]`).
///
/// ```
/// use modyn::input::{builtin, climb_scenario};
/// let robot = builtin::articulated_inspection();
/// let s = climb_scenario::parse(&builtin::climb("scenarios/climb-wet-fixed.toml"), &robot).unwrap();
/// assert_eq!(s.controller.kind.name(), "fixed");
/// assert!(s.pipe.wet.is_some());
/// ```
pub fn parse(source: &SourceFile, vehicle: &Vehicle) -> Result<ClimbScenario, InputError> {
    let file: ClimbFile = source.parse()?;
    let Some(wall_press) = vehicle.wall_press else {
        return Err(source.error_at(
            0,
            None,
            format!(
                "the model `{}` has no [wall_press] table: a climb needs its mechanism constant and spring stiffness",
                vehicle.name
            ),
        ));
    };
    let pipe = pipe(source, &file.pipe, vehicle)?;
    let (motor, bearing_damping_nms) = drive(source, &file.drive, vehicle.wheels.count_per_module / 2)?;
    let actuator = press(source, &file.press)?;
    let controller = controller(source, &file.controller, &motor, vehicle.wheels.radius_m)?;
    let s = &file.solver;
    let t_end_s = checked(source, "solver.t_end_s", "duration [s]", &s.t_end_s, Expect::Positive)?;
    let rtol = bounded(
        source,
        "solver.rtol",
        &s.rtol,
        |v| (1e-14..1.0).contains(&v),
        "a relative tolerance between 1e-14 and 1",
    )?;
    let atol = checked(source, "solver.atol", "absolute tolerance", &s.atol, Expect::Positive)?;
    let sample_dt_s = match &s.sample_dt_s {
        Some(dt) => checked(source, "solver.sample_dt_s", "sample spacing [s]", dt, Expect::Positive)?,
        None => DEFAULT_SAMPLE_DT_S,
    };
    let periods = t_end_s * controller.sample_rate_hz;
    if periods > 1e7 {
        return Err(source.value_error(
            file.controller.get_ref().sample_rate_hz.span(),
            "controller.sample_rate_hz",
            format!("{periods:.3e} controller periods over solver.t_end_s: expected at most 1e7"),
        ));
    }
    Ok(ClimbScenario {
        name: source.output_name(file.name, "climb")?,
        description: file.description.unwrap_or_default(),
        pipe,
        motor,
        actuator,
        controller,
        wall_press,
        driven: vehicle.traction.map_or(DrivenWheels::All, |t| t.driven),
        bearing_damping_nms,
        t_end_s,
        tolerances: Tolerances { rtol, atol },
        sample_dt_s,
    })
}

fn pipe(source: &SourceFile, p: &PipeFile, vehicle: &Vehicle) -> Result<Pipe, InputError> {
    let incline_deg = bounded(
        source,
        "pipe.incline_deg",
        &p.incline_deg,
        |v| (0.0..=90.0).contains(&v),
        "0 <= γ <= 90 [deg] (horizontal to vertical, climbing)",
    )?;
    let incline_rad = if incline_deg == 90.0 { std::f64::consts::FRAC_PI_2 } else { incline_deg.to_radians() };
    let diameter_mm = checked(source, "pipe.diameter_mm", "diameter [mm]", &p.diameter_mm, Expect::Positive)?;
    let v_eps = match &p.regularisation_velocity_m_s {
        Some(v) => checked(source, "pipe.regularisation_velocity_m_s", "velocity [m/s]", v, Expect::Positive)?,
        None => DEFAULT_REGULARISATION_VELOCITY_M_S,
    };
    let curve = |peak_key: &str, peak: &Spanned<f64>, sliding_key: &str, sliding: &Spanned<f64>| {
        let mu_p = bounded(source, peak_key, peak, |v| v > 0.0 && v <= 5.0, "a friction coefficient 0 < μ_p <= 5")?;
        let mu_k = bounded(
            source,
            sliding_key,
            sliding,
            |v| v > 0.0 && v <= mu_p,
            &format!("a sliding coefficient 0 < μ_k <= the peak {mu_p}"),
        )?;
        Ok::<_, InputError>(SlipCurve::new(mu_p, mu_k, v_eps))
    };
    let dry = curve("pipe.friction_peak", &p.friction_peak, "pipe.friction_sliding", &p.friction_sliding)?;
    let wet = match (&p.wet_from_m, &p.wet_friction_peak, &p.wet_friction_sliding) {
        (None, None, None) => None,
        (Some(from), Some(peak), Some(sliding)) => {
            let from_m = checked(source, "pipe.wet_from_m", "position [m]", from, Expect::Positive)?;
            Some((from_m, curve("pipe.wet_friction_peak", peak, "pipe.wet_friction_sliding", sliding)?))
        }
        _ => {
            let given = [&p.wet_from_m, &p.wet_friction_peak, &p.wet_friction_sliding];
            let span = given.iter().find_map(|v| v.as_ref().map(|v| v.span())).unwrap_or(0..0);
            let key = ["pipe.wet_from_m", "pipe.wet_friction_peak", "pipe.wet_friction_sliding"]
                [given.iter().position(|v| v.is_some()).unwrap_or(0)];
            return Err(source.value_error(
                span,
                key,
                "a wet patch needs all three of wet_from_m, wet_friction_peak and wet_friction_sliding",
            ));
        }
    };
    let rolling_resistance_coefficient = match (&p.rolling_resistance_coefficient, vehicle.traction) {
        (Some(c), _) => bounded(
            source,
            "pipe.rolling_resistance_coefficient",
            c,
            |v| (0.0..1.0).contains(&v),
            "0 <= C_rr < 1 (a ratio, not a percentage)",
        )?,
        (None, Some(t)) => t.rolling_resistance_coefficient,
        (None, None) => {
            return Err(source.error_at(
                0,
                Some("pipe.rolling_resistance_coefficient"),
                format!("missing: the model `{}` has no [traction] table to take C_rr from", vehicle.name),
            ));
        }
    };
    Ok(Pipe { incline_rad, diameter_m: diameter_mm * 1e-3, rolling_resistance_coefficient, dry, wet })
}

fn drive(source: &SourceFile, d: &DriveFile, wheels_per_leg: u32) -> Result<(WheelMotor, f64), InputError> {
    let wpm = *d.wheels_per_motor.get_ref();
    if !(1..=i64::from(wheels_per_leg)).contains(&wpm) {
        return Err(source.value_error(
            d.wheels_per_motor.span(),
            "drive.wheels_per_motor",
            format!(
                "expected a whole number of wheels, 1 to {wheels_per_leg}: a motor turns wheels of one leg (the \
                 climb has one wheel spin per leg, and the model has {wheels_per_leg} wheels per leg)"
            ),
        ));
    }
    let wheels = wpm as f64;
    let motor = match (&d.motor, &d.max_wheel_torque_nm, &d.no_load_speed_rad_s) {
        (Some(name), None, None) => {
            let catalogue = super::builtin::catalogue();
            let Some(m) = catalogue.get(name.get_ref()) else {
                return Err(source.value_error(
                    name.span(),
                    "drive.motor",
                    "no motor of that name in the built-in catalogue (catalogues/motors.toml)",
                ));
            };
            let (Some(stall), Some(w0)) = (m.stall_torque_nm, m.no_load_speed_rad_s) else {
                return Err(source.value_error(name.span(), "drive.motor", "the catalogue gives no stall torque or no no-load speed for this motor: a climb needs its torque-speed line"));
            };
            WheelMotor {
                name: Some(m.name.clone()),
                wheels_per_motor: wpm as u32,
                stall_torque_per_wheel_nm: stall / wheels,
                no_load_speed_rad_s: w0,
                copper_loss_per_wheel_w_per_nm2: m
                    .torque_constant_nm_a
                    .zip(m.winding)
                    .map(|(k, w)| w.copper_loss_ohm() * wheels / (k * k)),
            }
        }
        (None, Some(t), Some(w0)) => WheelMotor {
            name: None,
            wheels_per_motor: wpm as u32,
            stall_torque_per_wheel_nm: checked(
                source,
                "drive.max_wheel_torque_nm",
                "torque [N·m] per wheel",
                t,
                Expect::Positive,
            )?,
            no_load_speed_rad_s: checked(
                source,
                "drive.no_load_speed_rad_s",
                "wheel speed [rad/s]",
                w0,
                Expect::Positive,
            )?,
            copper_loss_per_wheel_w_per_nm2: None,
        },
        _ => {
            let span = d
                .motor
                .as_ref()
                .map(|m| m.span())
                .or(d.max_wheel_torque_nm.as_ref().map(|m| m.span()))
                .or(d.no_load_speed_rad_s.as_ref().map(|m| m.span()))
                .unwrap_or(0..0);
            return Err(source.value_error(
                span,
                "drive",
                "expected either `motor` (a catalogue name) or both `max_wheel_torque_nm` and `no_load_speed_rad_s`",
            ));
        }
    };
    let damping = match &d.bearing_damping_nms {
        Some(b) => checked(source, "drive.bearing_damping_nms", "damping [N·m·s/rad]", b, Expect::NonNegative)?,
        None => 0.0,
    };
    Ok((motor, damping))
}

fn press(source: &SourceFile, p: &PressFile) -> Result<PressActuator, InputError> {
    let time_constant_s =
        checked(source, "press.time_constant_s", "time constant [s]", &p.time_constant_s, Expect::Positive)?;
    let max_rate_m_s = checked(source, "press.max_rate_m_s", "speed [m/s]", &p.max_rate_m_s, Expect::Positive)?;
    let min_travel_m = bounded(
        source,
        "press.min_travel_m",
        &p.min_travel_m,
        |v| v <= 0.0,
        "a travel <= 0 m (the actuator starts at 0)",
    )?;
    let max_travel_m = bounded(
        source,
        "press.max_travel_m",
        &p.max_travel_m,
        |v| v >= 0.0 && v > min_travel_m,
        "a travel >= 0 m, above min_travel_m",
    )?;
    Ok(PressActuator { time_constant_s, max_rate_m_s, min_travel_m, max_travel_m })
}

fn controller(
    source: &SourceFile,
    c: &Spanned<ControllerFile>,
    motor: &WheelMotor,
    radius_m: f64,
) -> Result<ClimbController, InputError> {
    let table_span = c.span();
    let c = c.get_ref();
    let key = |k: &str| format!("controller.{k}");
    let sample_rate_hz = bounded(
        source,
        &key("sample_rate_hz"),
        &c.sample_rate_hz,
        |v| v > 0.0 && v <= 1e5,
        "a sample rate 0 < f <= 1e5 [Hz]",
    )?;
    let top = motor.no_load_speed_rad_s * radius_m;
    let speed_m_s = bounded(
        source,
        &key("speed_m_s"),
        &c.speed_m_s,
        |v| v >= 0.0 && v < top,
        &format!("a speed >= 0 below the motor's no-load speed at the wheel, {top:.4} m/s"),
    )?;
    let ramp_s = checked(source, &key("ramp_s"), "ramp time [s]", &c.ramp_s, Expect::NonNegative)?;
    let speed_kp = checked(source, &key("speed_kp"), "gain [N·m/(rad/s)]", &c.speed_kp, Expect::NonNegative)?;
    let speed_ki = checked(source, &key("speed_ki"), "gain [N·m/rad]", &c.speed_ki, Expect::NonNegative)?;
    let preload =
        checked(source, &key("preload_force_per_leg_n"), "force [N]", &c.preload_force_per_leg_n, Expect::NonNegative)?;
    let feedback_keys: [(&str, bool); 12] = [
        ("assumed_friction", c.assumed_friction.is_some()),
        ("traction_margin", c.traction_margin.is_some()),
        ("min_force_per_leg_n", c.min_force_per_leg_n.is_some()),
        ("max_force_per_leg_n", c.max_force_per_leg_n.is_some()),
        ("slip_threshold_m_s", c.slip_threshold_m_s.is_some()),
        ("slip_gain_n_per_m", c.slip_gain_n_per_m.is_some()),
        ("release_s", c.release_s.is_some()),
        ("slip_filter_s", c.slip_filter_s.is_some()),
        ("force_gain_m_per_n_s", c.force_gain_m_per_n_s.is_some()),
        ("load_cell_noise_n", c.load_cell_noise_n.is_some()),
        ("speed_noise_m_s", c.speed_noise_m_s.is_some()),
        ("seed", c.seed.is_some()),
    ];
    let kind = match c.kind.get_ref().as_str() {
        "fixed" => {
            if let Some((k, _)) = feedback_keys.iter().find(|(_, given)| *given) {
                return Err(source.error_at(
                    table_span.start,
                    Some(&key(k)),
                    format!("`{k}` is a key of kind = \"force-feedback\", not of \"fixed\""),
                ));
            }
            ControllerKind::Fixed
        }
        "force-feedback" => {
            let need = |k: &str, v: &Option<Spanned<f64>>, expect: Expect, what: &str| match v {
                Some(v) => checked(source, &key(k), what, v, expect),
                None => Err(source.error_at(
                    table_span.start,
                    Some(&key(k)),
                    format!("missing field `{k}` (kind = \"force-feedback\")"),
                )),
            };
            let assumed_friction =
                need("assumed_friction", &c.assumed_friction, Expect::Positive, "friction coefficient")?;
            let traction_margin = need("traction_margin", &c.traction_margin, Expect::Positive, "margin")?;
            if traction_margin < 1.0 {
                return Err(source.value_error(
                    c.traction_margin.as_ref().map_or(0..0, |v| v.span()),
                    &key("traction_margin"),
                    "expected a margin >= 1",
                ));
            }
            let min_force = need("min_force_per_leg_n", &c.min_force_per_leg_n, Expect::NonNegative, "force [N]")?;
            let max_force = need("max_force_per_leg_n", &c.max_force_per_leg_n, Expect::Positive, "force [N]")?;
            if max_force < min_force {
                return Err(source.value_error(
                    c.max_force_per_leg_n.as_ref().map_or(0..0, |v| v.span()),
                    &key("max_force_per_leg_n"),
                    format!("expected a force >= min_force_per_leg_n = {min_force}"),
                ));
            }
            let seed = match &c.seed {
                Some(s) if *s.get_ref() >= 0 => *s.get_ref() as u64,
                Some(s) => return Err(source.value_error(s.span(), &key("seed"), "expected a non-negative integer")),
                None => {
                    return Err(source.error_at(
                        table_span.start,
                        Some(&key("seed")),
                        "missing field `seed` (kind = \"force-feedback\")",
                    ));
                }
            };
            ControllerKind::ForceFeedback(ForceFeedback {
                assumed_friction,
                traction_margin,
                min_force_per_leg_n: min_force,
                max_force_per_leg_n: max_force,
                slip_threshold_m_s: need("slip_threshold_m_s", &c.slip_threshold_m_s, Expect::Positive, "slip [m/s]")?,
                slip_gain_n_per_m: need("slip_gain_n_per_m", &c.slip_gain_n_per_m, Expect::NonNegative, "gain [N/m]")?,
                release_s: need("release_s", &c.release_s, Expect::Positive, "time constant [s]")?,
                slip_filter_s: need("slip_filter_s", &c.slip_filter_s, Expect::NonNegative, "time constant [s]")?,
                force_gain_m_per_n_s: need(
                    "force_gain_m_per_n_s",
                    &c.force_gain_m_per_n_s,
                    Expect::NonNegative,
                    "gain [m/(N·s)]",
                )?,
                load_cell_noise_n: need("load_cell_noise_n", &c.load_cell_noise_n, Expect::NonNegative, "noise σ [N]")?,
                speed_noise_m_s: need("speed_noise_m_s", &c.speed_noise_m_s, Expect::NonNegative, "noise σ [m/s]")?,
                seed,
            })
        }
        _ => return Err(source.value_error(c.kind.span(), &key("kind"), "expected \"fixed\" or \"force-feedback\"")),
    };
    Ok(ClimbController {
        kind,
        sample_rate_hz,
        speed_m_s,
        ramp_s,
        speed_kp,
        speed_ki,
        preload_force_per_leg_n: preload,
    })
}
