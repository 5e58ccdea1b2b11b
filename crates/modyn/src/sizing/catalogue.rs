//! Motor catalogues: real motors with the source of every figure (the file format is
//! `input::catalogue`). The shipped catalogue's figures come from the project's research notes on
//! vendor documents; a figure the sources do not give is absent (`None`), never estimated.

use crate::math::units::rad_s_to_rpm;
use std::collections::BTreeMap;
use std::fmt;
use std::path::PathBuf;

/// What kind of motor it is; it decides which published figures make sense together.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MotorKind {
    /// Synchronous AC servomotor (Siemens 1FT6/1FT7 class), run from a servo drive.
    AcServo,
    /// Brushed DC motor.
    Dc,
    /// Brushless DC (electronically commutated) motor.
    Bldc,
    /// Geared servo with built-in controller (hobby / robot serial-bus servos); its figures are
    /// at the gearbox output.
    SmartServo,
}

impl MotorKind {
    /// The name used in catalogue files (`"ac-servo"`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            MotorKind::AcServo => "ac-servo",
            MotorKind::Dc => "dc",
            MotorKind::Bldc => "bldc",
            MotorKind::SmartServo => "smart-servo",
        }
    }

    /// Every kind, in the order the catalogue format lists them.
    pub const ALL: [MotorKind; 4] = [MotorKind::AcServo, MotorKind::Dc, MotorKind::Bldc, MotorKind::SmartServo];
}

impl fmt::Display for MotorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One catalogue motor. Every figure is as published (converted to SI); `None` means the
/// sources give no value.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Motor {
    /// Model designation, unique in its catalogue.
    pub name: String,
    /// Manufacturer.
    pub maker: String,
    /// Motor type.
    pub kind: MotorKind,
    /// Continuous (S1) torque at the rated speed [N·m].
    pub rated_torque_nm: Option<f64>,
    /// Continuous torque at standstill (Siemens M0) [N·m].
    pub static_torque_nm: Option<f64>,
    /// Short-duration maximum torque (Siemens M_max) [N·m].
    pub peak_torque_nm: Option<f64>,
    /// Torque at zero speed and nominal voltage, a short-duration limit [N·m].
    pub stall_torque_nm: Option<f64>,
    /// Speed at the rated point [rad/s].
    pub rated_speed_rad_s: Option<f64>,
    /// Highest permitted speed [rad/s].
    pub max_speed_rad_s: Option<f64>,
    /// Speed at zero torque and nominal voltage [rad/s].
    pub no_load_speed_rad_s: Option<f64>,
    /// Continuous output power at the rated point, as published [W].
    pub rated_power_w: Option<f64>,
    /// Highest output power [W].
    pub peak_power_w: Option<f64>,
    /// Rotor moment of inertia [kg·m²].
    pub rotor_inertia_kg_m2: Option<f64>,
    /// Mass [kg].
    pub mass_kg: Option<f64>,
    /// Nominal supply or DC-link voltage [V].
    pub voltage_v: Option<f64>,
    /// Torque constant k_T (maxon and Faulhaber k_M) [N·m/A].
    pub torque_constant_nm_a: Option<f64>,
    /// Winding resistance, in its maker's convention.
    pub winding: Option<Winding>,
    /// The motor's own friction torque [N·m].
    pub friction_torque_nm: Option<f64>,
    /// Current at no load and nominal voltage [A].
    pub no_load_current_a: Option<f64>,
    /// Where the figures come from (document, page or URL).
    pub source: String,
    /// A figure's own source or rating condition, by its key in the catalogue file
    /// (`peak_torque_nm`, `stall_torque_kgcm`, `max_speed_rpm`, ...).
    pub sources: BTreeMap<String, String>,
    /// Free text (other data, caveats).
    pub notes: String,
}

/// A winding resistance as its maker publishes it [Ω] (the catalogue format's three keys).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "convention", content = "ohm", rename_all = "kebab-case")]
pub enum Winding {
    /// Between the terminals (DC; BLDC "phase to phase" with k_T per DC-equivalent current).
    Terminal(f64),
    /// One phase of a star-connected three-phase winding, k_T per rms phase current.
    Phase(f64),
    /// Line to line of a three-phase winding, k_T per rms current.
    Line(f64),
}

impl Winding {
    /// R in P_copper = R I², I = τ / k_T: R, 3 R_phase or 1.5 R_line [Ω].
    pub fn copper_loss_ohm(self) -> f64 {
        match self {
            Winding::Terminal(r) => r,
            Winding::Phase(r) => 3.0 * r,
            Winding::Line(r) => 1.5 * r,
        }
    }
}

impl Motor {
    /// Copper loss (τ / k_T)² R [W] at motor torque `torque_nm`, if the catalogue gives k_T and
    /// the resistance; None otherwise (never estimated).
    pub fn copper_loss_w(&self, torque_nm: f64) -> Option<f64> {
        let (k_t, winding) = (self.torque_constant_nm_a?, self.winding?);
        let current = torque_nm / k_t;
        Some(winding.copper_loss_ohm() * current * current)
    }

    /// The source of the figure written under `key` in the catalogue file: its own entry in
    /// `[motor.sources]` followed by the motor's `source`, or the motor's `source` alone.
    pub fn source_of(&self, key: &str) -> String {
        match self.sources.get(key) {
            Some(s) => format!("{s} ({})", self.source),
            None => self.source.clone(),
        }
    }
}

/// A validated set of motors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Catalogue {
    /// The file it was read from.
    pub file: PathBuf,
    /// The motors, in file order.
    pub motors: Vec<Motor>,
}

impl Catalogue {
    /// The motor called `name` (ignoring ASCII case), if there is one.
    pub fn get(&self, name: &str) -> Option<&Motor> {
        self.motors.iter().find(|m| m.name.eq_ignore_ascii_case(name))
    }

    /// [`consistency_warnings`] of every motor, in file order.
    pub fn consistency_warnings(&self) -> Vec<Inconsistency> {
        self.motors.iter().flat_map(consistency_warnings).collect()
    }
}

/// Published figures of one motor that contradict each other (legal, but worth a look).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Inconsistency {
    /// The motor.
    pub motor: String,
    /// The figures involved, by their [`Motor`] field names.
    pub figures: Vec<&'static str>,
    /// What disagrees, with the numbers.
    pub message: String,
}

impl fmt::Display for Inconsistency {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "motor `{}`: {}", self.motor, self.message)
    }
}

/// Two published figures that should agree may differ by this fraction of the larger before
/// they are reported: catalogue figures are rounded, and an assigned power class (maxon's
/// "70 W" for 66.7 W at the nominal point) is rounded up by a few per cent.
pub const CONSISTENCY_TOLERANCE: f64 = 0.05;

/// |a − b| / max(|a|, |b|).
fn relative_difference(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

/// Figures of `motor` that contradict each other:
/// - rated power vs rated torque × rated speed (P = T ω);
/// - for DC and BLDC motors, peak power vs stall torque × no-load speed / 4 (the maximum of
///   P = T ω on the linear characteristic T = T_stall (1 − ω/ω₀), at half the stall torque and
///   half the no-load speed);
/// - for DC and BLDC motors with a terminal resistance, stall torque vs k_T U / R (the stall
///   current is U / R at standstill, where no back-EMF opposes the supply);
/// - rated speed above the no-load speed; static torque below the rated torque.
///
/// Figures that should agree are compared with [`CONSISTENCY_TOLERANCE`].
pub fn consistency_warnings(motor: &Motor) -> Vec<Inconsistency> {
    let mut out = Vec::new();
    let mut warn = |figures: Vec<&'static str>, message: String| {
        out.push(Inconsistency { motor: motor.name.clone(), figures, message })
    };
    let m = motor;
    if let (Some(p), Some(t), Some(w)) = (m.rated_power_w, m.rated_torque_nm, m.rated_speed_rad_s) {
        let tw = t * w;
        if relative_difference(p, tw) > CONSISTENCY_TOLERANCE {
            warn(
                vec!["rated_power_w", "rated_torque_nm", "rated_speed_rad_s"],
                format!(
                    "rated power {p} W disagrees with rated torque × rated speed = {t} N·m × {} rpm = {tw:.1} W \
                     ({:.1} % apart); one figure may belong to another rating point",
                    rad_s_to_rpm(w),
                    100.0 * relative_difference(p, tw)
                ),
            );
        }
    }
    if matches!(m.kind, MotorKind::Dc | MotorKind::Bldc)
        && let (Some(p), Some(t), Some(w)) = (m.peak_power_w, m.stall_torque_nm, m.no_load_speed_rad_s)
    {
        let linear = t * w / 4.0;
        if relative_difference(p, linear) > CONSISTENCY_TOLERANCE {
            warn(
                vec!["peak_power_w", "stall_torque_nm", "no_load_speed_rad_s"],
                format!(
                    "peak power {p} W disagrees with stall torque × no-load speed / 4 = {t} N·m × {} rpm / 4 = \
                     {linear:.1} W ({:.1} % apart), the maximum power of a linear torque-speed line",
                    rad_s_to_rpm(w),
                    100.0 * relative_difference(p, linear)
                ),
            );
        }
    }
    if matches!(m.kind, MotorKind::Dc | MotorKind::Bldc)
        && let (Some(stall), Some(k_t), Some(Winding::Terminal(r)), Some(u)) =
            (m.stall_torque_nm, m.torque_constant_nm_a, m.winding, m.voltage_v)
    {
        let electrical = k_t * u / r;
        if relative_difference(stall, electrical) > CONSISTENCY_TOLERANCE {
            warn(
                vec!["stall_torque_nm", "torque_constant_nm_a", "terminal_resistance_ohm", "voltage_v"],
                format!(
                    "stall torque {stall} N·m disagrees with k_T × U / R = {k_t} N·m/A × {u} V / {r} Ω = \
                     {electrical:.3} N·m ({:.1} % apart); a rounded resistance is the usual cause",
                    100.0 * relative_difference(stall, electrical)
                ),
            );
        }
    }
    if let (Some(rated), Some(free)) = (m.rated_speed_rad_s, m.no_load_speed_rad_s)
        && rated > free
    {
        warn(
            vec!["rated_speed_rad_s", "no_load_speed_rad_s"],
            format!("rated speed {} rpm is above the no-load speed {} rpm", rad_s_to_rpm(rated), rad_s_to_rpm(free)),
        );
    }
    if let (Some(rated), Some(static_)) = (m.rated_torque_nm, m.static_torque_nm)
        && static_ < rated
    {
        warn(
            vec!["static_torque_nm", "rated_torque_nm"],
            format!("static torque {static_} N·m is below the rated torque {rated} N·m"),
        );
    }
    out
}
