//! The 2-DoF joint's servos of seed 001's robot in a vertical bend (section 2.3.3): one module
//! pitches about the joint, lifting its own weight, while the other holds in the pipe.
//!
//! # Model
//!
//! - The pitching module's mass m sits at its axle, a lever d = `joint_to_axle_m` from the joint
//!   (where eq 13's kinetic energy places it; the paper gives no other centre of mass), with its
//!   own inertia I about its centre (the model's `yaw_inertia_kg_m2`, taken for pitch too: the
//!   paper gives one inertia per module). About the joint J = I + m d².
//! - A pitch move from horizontal (θ = 0) through `pitch_swing_deg` in `pitch_move_s` by the
//!   quintic law (zero rate and acceleration at both ends; [`crate::motion::laws`]).
//! - Torque about the joint, statics plus the pitch motion: τ(t) = J θ̈ + m g d cos θ — the
//!   module cantilevered from the joint, no wheel touching while it swings (the worst case of
//!   a bend: the whole weight on the joint).
//! - Two servos drive the joint through bevel gears on a central gear (section 5.3: yaw, roll
//!   and pitch from two actuators); for pitch both turn the central gear together, so each gives
//!   τ / `servos` (an equal share, gear losses not counted: the paper gives none).
//!
//! Peak and RMS per servo over the move are checked against the catalogue (no speed
//! requirement: the servos' speed figures are mostly unpublished, and the move's peak rate
//! 15 Δ / (8 T) is reported).

use super::catalogue::Catalogue;
use super::selection::{Limits, Requirements, Selection, SelectionError, select};
use super::traction::STANDARD_GRAVITY_M_S2;
use crate::model::{JointSetup, Vehicle};
use crate::motion::laws::{Law, Motion};

/// The paper's figure: "peak torque requirements of approximately 60 kg·cm for each motor"
/// (section 2.3.3) [kg·cm].
pub const PAPER_PEAK_TORQUE_KGCM: f64 = 60.0;

/// 1 kg·cm in N·m (kilogram-force × cm, standard gravity).
pub const KGCM_NM: f64 = 0.0980665;

/// Samples of the move for the peak and the RMS (the quintic's torque is smooth: the RMS by the
/// trapezoidal rule on 2001 samples is exact to ~1e-7).
const SAMPLES: usize = 2001;

/// The joint servos' load and the catalogue's answer.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JointPitchSizing<'c> {
    /// The pitching module (the heavier, or the base if equal): "base" or "trailer".
    pub module: &'static str,
    /// m [kg].
    pub mass_kg: f64,
    /// d [m].
    pub lever_m: f64,
    /// J = I + m d² [kg·m²].
    pub inertia_about_joint_kg_m2: f64,
    /// The move.
    pub setup: JointSetup,
    /// m g d: the torque to hold the module level [N·m].
    pub static_torque_nm: f64,
    /// The largest |τ| along the move, all servos together [N·m].
    pub peak_torque_nm: f64,
    /// … per servo [N·m].
    pub peak_torque_per_servo_nm: f64,
    /// … in kg·cm, beside the paper's ~60.
    pub peak_torque_per_servo_kgcm: f64,
    /// RMS per servo over the move [N·m].
    pub rms_torque_per_servo_nm: f64,
    /// The move's peak rate 15 Δ / (8 T) [rad/s].
    pub peak_rate_rad_s: f64,
    /// Every catalogue motor against one servo's load.
    pub selection: Selection<'c>,
}

/// Sizes the joint servos of `vehicle` for the `[joint]` pitch move, or None if it has no
/// `[joint]` table.
///
/// ```
/// use modyn::sizing::{joint_pitch::size_joint_pitch, selection::Limits};
/// let robot = modyn::input::builtin::articulated_inspection();
/// let catalogue = modyn::input::builtin::catalogue();
/// let s = size_joint_pitch(&robot, &catalogue, &Limits::default()).unwrap().unwrap();
/// assert!(s.peak_torque_nm >= s.static_torque_nm); // level at the start, at rest
/// ```
pub fn size_joint_pitch<'c>(
    vehicle: &Vehicle,
    catalogue: &'c Catalogue,
    limits: &Limits,
) -> Result<Option<JointPitchSizing<'c>>, SelectionError> {
    let Some(setup) = vehicle.joint else { return Ok(None) };
    let (module, m) = if vehicle.trailer.mass_kg > vehicle.base.mass_kg {
        ("trailer", &vehicle.trailer)
    } else {
        ("base", &vehicle.base)
    };
    let (mass, d) = (m.mass_kg, m.joint_to_axle_m);
    let j = m.yaw_inertia_kg_m2 + mass * d * d;
    let swing = setup.pitch_swing_deg.to_radians();
    let n = f64::from(setup.servos);
    let torque = pitch_torque_along(vehicle, &setup, module);
    let peak = torque.iter().fold(0.0_f64, |p, &(_, tau)| p.max(tau.abs()));
    let dt = setup.pitch_move_s / (SAMPLES - 1) as f64;
    let sum_sq_dt: f64 = torque
        .iter()
        .enumerate()
        .map(|(k, &(_, tau))| if k == 0 || k == SAMPLES - 1 { 0.5 } else { 1.0 } * (tau / n).powi(2) * dt)
        .sum();
    let weight_moment = mass * STANDARD_GRAVITY_M_S2 * d;
    let rms = (sum_sq_dt / setup.pitch_move_s).sqrt();
    let requirements = Requirements {
        peak_torque_nm: peak / n,
        rms_torque_nm: rms,
        peak_speed_rad_s: 0.0,
        mean_speed_rad_s: None,
        load_inertia_kg_m2: None,
    };
    Ok(Some(JointPitchSizing {
        module,
        mass_kg: mass,
        lever_m: d,
        inertia_about_joint_kg_m2: j,
        setup,
        static_torque_nm: weight_moment,
        peak_torque_nm: peak,
        peak_torque_per_servo_nm: peak / n,
        peak_torque_per_servo_kgcm: peak / n / KGCM_NM,
        rms_torque_per_servo_nm: rms,
        peak_rate_rad_s: 15.0 * swing / (8.0 * setup.pitch_move_s),
        selection: select(catalogue, &requirements, limits)?,
    }))
}

/// (t [s], τ [N·m]) about the joint, all servos together, at the move's samples: the pitching
/// `module`'s m g d cos θ + J θ̈ along the quintic swing of `setup`.
pub fn pitch_torque_along(vehicle: &Vehicle, setup: &JointSetup, module: &str) -> Vec<(f64, f64)> {
    let m = if module == "trailer" { &vehicle.trailer } else { &vehicle.base };
    let (mass, d) = (m.mass_kg, m.joint_to_axle_m);
    let j = m.yaw_inertia_kg_m2 + mass * d * d;
    let motion = Motion {
        module: module.into(),
        index: 0,
        law: Law::Quintic,
        from: 0.0,
        to: setup.pitch_swing_deg.to_radians(),
        start_s: 0.0,
        move_s: setup.pitch_move_s,
    };
    let profile = motion.profile();
    let dt = setup.pitch_move_s / (SAMPLES - 1) as f64;
    (0..SAMPLES)
        .map(|k| {
            let t = k as f64 * dt;
            let s = profile.at(t);
            (t, j * s.qdd + mass * STANDARD_GRAVITY_M_S2 * d * s.q.cos())
        })
        .collect()
}

/// The paper's ~60 kg·cm against modyn's peak per servo: (modyn − paper) / paper [1].
pub fn against_paper(s: &JointPitchSizing) -> f64 {
    s.peak_torque_per_servo_kgcm / PAPER_PEAK_TORQUE_KGCM - 1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Limiting case: an infinitely slow move is statics, peak = m g d (at θ = 0), and the RMS
    /// of m g d cos θ(t) / 2 over the quintic tends to that of the static profile; an
    /// independent route for the dynamic part: for a 90° swing the inertial torque at the
    /// quintic's peak acceleration instant s = (3 − √3)/6 adds J · 10 Δ / (√3 T²) to the weight
    /// moment there, a lower bound on the peak.
    #[test]
    fn the_pitch_torque_is_statics_plus_the_moves_inertia() {
        let robot = crate::input::builtin::articulated_inspection();
        let catalogue = crate::input::builtin::catalogue();
        let slow = Vehicle { joint: Some(JointSetup { pitch_move_s: 1e4, ..robot.joint.unwrap() }), ..robot.clone() };
        let s = size_joint_pitch(&slow, &catalogue, &Limits::default()).unwrap().unwrap();
        let mgd = 4.5 * STANDARD_GRAVITY_M_S2 * 0.28;
        assert!((s.static_torque_nm - mgd).abs() < 1e-12);
        assert!((s.peak_torque_nm - mgd).abs() < 1e-9 * mgd, "{}", s.peak_torque_nm);
        let fast = size_joint_pitch(&robot, &catalogue, &Limits::default()).unwrap().unwrap();
        let setup = robot.joint.unwrap();
        let (delta, t) = (setup.pitch_swing_deg.to_radians(), setup.pitch_move_s);
        let sigma = (3.0 - 3f64.sqrt()) / 6.0;
        let q = delta * (10.0 * sigma.powi(3) - 15.0 * sigma.powi(4) + 6.0 * sigma.powi(5));
        let at_peak_accel = fast.inertia_about_joint_kg_m2 * 10.0 * delta / (3f64.sqrt() * t * t) + mgd * q.cos();
        assert!(fast.peak_torque_nm >= at_peak_accel - 1e-9, "{} < {at_peak_accel}", fast.peak_torque_nm);
        assert!(fast.peak_torque_nm < mgd + fast.inertia_about_joint_kg_m2 * 10.0 * delta / (3f64.sqrt() * t * t));
    }
}
