//! Motor catalogues (TOML): real motors with the source of every figure.
//!
//! The shipped catalogue is `catalogues/motors.toml` ([`builtin`]). Its figures come from the
//! project's research notes on vendor documents; a figure the sources do not give is absent
//! (`None`), never estimated. Schema, one table per motor:
//!
//! ```toml
//! [[motor]]
//! name = "Siemens 1FT7044-AK7"   # unique in the catalogue (ignoring ASCII case)
//! maker = "Siemens"
//! kind = "ac-servo"              # "ac-servo" | "dc" | "bldc" | "smart-servo"
//! rated_torque_nm = 2.0          # continuous (S1) torque at rated_speed_rpm [N·m]
//! static_torque_nm = 5.0         # continuous torque at standstill (Siemens M0) [N·m]
//! peak_torque_nm = 23            # short-duration maximum (Siemens M_max) [N·m]
//! stall_torque_nm = 1.69         # torque at zero speed and nominal voltage (DC, servos) [N·m]
//! rated_speed_rpm = 6000
//! max_speed_rpm = 9000           # highest permitted speed
//! no_load_speed_rpm = 5600       # speed at zero torque and nominal voltage
//! rated_power_w = 1300           # continuous output power at the rated point
//! peak_power_w = 540             # highest output power
//! rotor_inertia_kg_m2 = 5.43e-4
//! mass_kg = 7.2
//! voltage_v = 600                # nominal supply / DC-link voltage
//! source = "document, table/page, URL"   # required: where the figures come from
//! notes = "..."                  # optional free text
//! [motor.sources]                # optional: a figure's own source or rating condition
//! peak_torque_nm = "Table 4-8: M_max"
//! ```
//!
//! Every figure is optional and must be finite and positive. A torque may be given in kg·cm
//! instead (`rated_torque_kgcm`, `peak_torque_kgcm`, `stall_torque_kgcm`, as hobby-servo makers
//! publish it; 1 kg·cm = 0.0980665 N·m), not both. A motor needs at least one torque figure;
//! peak and stall torque may not be below the rated torque, nor the maximum speed below the
//! rated speed. Internally everything is SI: speeds in rad/s, torques in N·m.

use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::model::file::{Expect, checked};
use crate::source::{InputError, LoadError, SourceFile};

/// 1 kg·cm (kilogram-force centimetre) in N·m: g_n × 0.01 m with the standard gravity
/// g_n = 9.80665 m/s² (exact by definition).
pub const NM_PER_KGCM: f64 = 0.0980665;

/// Speed in rad/s from rpm: ω = 2π n / 60.
pub fn rpm_to_rad_s(rpm: f64) -> f64 {
    rpm * PI / 30.0
}

/// Speed in rpm from rad/s: n = 60 ω / (2π).
pub fn rad_s_to_rpm(rad_s: f64) -> f64 {
    rad_s * 30.0 / PI
}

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

    const ALL: [MotorKind; 4] = [MotorKind::AcServo, MotorKind::Dc, MotorKind::Bldc, MotorKind::SmartServo];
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
    /// Where the figures come from (document, page or URL).
    pub source: String,
    /// A figure's own source or rating condition, by its key in the catalogue file
    /// (`peak_torque_nm`, `stall_torque_kgcm`, `max_speed_rpm`, ...).
    pub sources: BTreeMap<String, String>,
    /// Free text (other data, caveats).
    pub notes: String,
}

impl Motor {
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

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CatalogueFile {
    #[allow(dead_code)] // free text for the reader of the file
    description: Option<String>,
    motor: Option<Vec<MotorFile>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MotorFile {
    name: Spanned<String>,
    maker: Spanned<String>,
    kind: Spanned<String>,
    rated_torque_nm: Option<Spanned<f64>>,
    rated_torque_kgcm: Option<Spanned<f64>>,
    static_torque_nm: Option<Spanned<f64>>,
    peak_torque_nm: Option<Spanned<f64>>,
    peak_torque_kgcm: Option<Spanned<f64>>,
    stall_torque_nm: Option<Spanned<f64>>,
    stall_torque_kgcm: Option<Spanned<f64>>,
    rated_speed_rpm: Option<Spanned<f64>>,
    max_speed_rpm: Option<Spanned<f64>>,
    no_load_speed_rpm: Option<Spanned<f64>>,
    rated_power_w: Option<Spanned<f64>>,
    peak_power_w: Option<Spanned<f64>>,
    rotor_inertia_kg_m2: Option<Spanned<f64>>,
    mass_kg: Option<Spanned<f64>>,
    voltage_v: Option<Spanned<f64>>,
    source: Spanned<String>,
    sources: Option<BTreeMap<String, Spanned<String>>>,
    notes: Option<String>,
}

/// A validated figure: its SI value, and where it was written (for later comparisons).
struct Figure {
    value: f64,
    key: String,
    span: Range<usize>,
}

/// Reads and validates a catalogue file.
pub fn load(path: &Path) -> Result<Catalogue, LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse(&source)?)
}

/// The catalogue shipped in `catalogues/motors.toml`, as text.
pub const BUILTIN: &str = include_str!("../../../../catalogues/motors.toml");

/// The shipped catalogue (`catalogues/motors.toml`), built into the binary.
pub fn builtin() -> Catalogue {
    parse(&SourceFile::from_text("catalogues/motors.toml", BUILTIN))
        .unwrap_or_else(|e| panic!("the built-in catalogue is invalid: {e}"))
}

/// Validates a catalogue from its text.
pub fn parse(source: &SourceFile) -> Result<Catalogue, InputError> {
    let file: CatalogueFile = source.parse()?;
    let entries = file.motor.unwrap_or_default();
    if entries.is_empty() {
        return Err(source.error_at(0, Some("motor"), "expected at least one motor (a table `[[motor]]` per motor)"));
    }
    let mut motors: Vec<Motor> = Vec::with_capacity(entries.len());
    for (i, entry) in entries.iter().enumerate() {
        let motor = motor(source, i, entry)?;
        if let Some(j) = motors.iter().position(|other| other.name.eq_ignore_ascii_case(&motor.name)) {
            return Err(source.value_error(
                entry.name.span(),
                &format!("motor[{i}].name"),
                format!("motor names must be unique (ignoring case); motor[{j}] is already `{}`", motors[j].name),
            ));
        }
        motors.push(motor);
    }
    Ok(Catalogue { file: source.path.clone(), motors })
}

/// A required, non-empty (after trimming) string.
fn text(source: &SourceFile, key: &str, value: &Spanned<String>, what: &str) -> Result<String, InputError> {
    let s = value.get_ref().trim();
    if s.is_empty() {
        return Err(source.value_error(value.span(), key, format!("expected a non-empty {what}")));
    }
    Ok(s.to_string())
}

fn motor(source: &SourceFile, i: usize, m: &MotorFile) -> Result<Motor, InputError> {
    let key = |field: &str| format!("motor[{i}].{field}");
    let name = text(source, &key("name"), &m.name, "motor name")?;
    let maker = text(source, &key("maker"), &m.maker, "maker name")?;
    let Some(kind) = MotorKind::ALL.into_iter().find(|k| k.as_str() == m.kind.get_ref()) else {
        let names: Vec<String> = MotorKind::ALL.iter().map(|k| format!("\"{k}\"")).collect();
        return Err(source.value_error(
            m.kind.span(),
            &key("kind"),
            format!("unknown motor kind; expected one of {}", names.join(", ")),
        ));
    };
    // a positive, finite figure, multiplied by `scale` into SI
    let figure =
        |field: &str, what: &str, v: &Option<Spanned<f64>>, scale: f64| -> Result<Option<Figure>, InputError> {
            v.as_ref()
                .map(|v| {
                    let value = checked(source, &key(field), what, v, Expect::Positive)?;
                    Ok(Figure { value: value * scale, key: field.to_string(), span: v.span() })
                })
                .transpose()
        };
    // a torque written either in N·m (`{base}_nm`) or in kg·cm (`{base}_kgcm`)
    let torque = |base: &str, nm: &Option<Spanned<f64>>, kgcm: &Option<Spanned<f64>>| {
        if let (Some(_), Some(k)) = (nm, kgcm) {
            return Err(source.value_error(
                k.span(),
                &key(&format!("{base}_kgcm")),
                format!("`{base}_nm` is given too; expected one of `{base}_nm` and `{base}_kgcm`, not both"),
            ));
        }
        let what = format!("{} [N·m or kg·cm]", base.replace('_', " "));
        Ok(figure(&format!("{base}_nm"), &what, nm, 1.0)?.or(figure(
            &format!("{base}_kgcm"),
            &what,
            kgcm,
            NM_PER_KGCM,
        )?))
    };
    let rpm = rpm_to_rad_s(1.0);
    let rated_torque = torque("rated_torque", &m.rated_torque_nm, &m.rated_torque_kgcm)?;
    let static_torque = figure("static_torque_nm", "static torque [N·m]", &m.static_torque_nm, 1.0)?;
    let peak_torque = torque("peak_torque", &m.peak_torque_nm, &m.peak_torque_kgcm)?;
    let stall_torque = torque("stall_torque", &m.stall_torque_nm, &m.stall_torque_kgcm)?;
    let rated_speed = figure("rated_speed_rpm", "rated speed [rpm]", &m.rated_speed_rpm, rpm)?;
    let max_speed = figure("max_speed_rpm", "maximum speed [rpm]", &m.max_speed_rpm, rpm)?;
    let no_load_speed = figure("no_load_speed_rpm", "no-load speed [rpm]", &m.no_load_speed_rpm, rpm)?;
    let rated_power = figure("rated_power_w", "rated power [W]", &m.rated_power_w, 1.0)?;
    let peak_power = figure("peak_power_w", "peak power [W]", &m.peak_power_w, 1.0)?;
    let rotor_inertia = figure("rotor_inertia_kg_m2", "rotor inertia [kg·m²]", &m.rotor_inertia_kg_m2, 1.0)?;
    let mass = figure("mass_kg", "mass [kg]", &m.mass_kg, 1.0)?;
    let voltage = figure("voltage_v", "voltage [V]", &m.voltage_v, 1.0)?;

    if rated_torque.is_none() && peak_torque.is_none() && stall_torque.is_none() && static_torque.is_none() {
        return Err(source.error_at(
            m.name.span().start,
            Some(&format!("motor[{i}]")),
            format!(
                "motor `{name}` has no torque figure; expected at least one of rated_torque_nm, peak_torque_nm, \
                 stall_torque_nm, static_torque_nm (or a _kgcm form)"
            ),
        ));
    }
    // a maximum below the continuous value contradicts its meaning
    let at_least = |upper: &Option<Figure>, lower: &Option<Figure>, unit: &str| -> Result<(), InputError> {
        if let (Some(u), Some(l)) = (upper, lower)
            && u.value < l.value
        {
            return Err(source.value_error(
                u.span.clone(),
                &key(&u.key),
                format!(
                    "expected at least `{}` = {} ({} {unit} in SI): a maximum cannot be below the continuous rating",
                    l.key,
                    source.text[l.span.clone()].trim(),
                    l.value
                ),
            ));
        }
        Ok(())
    };
    at_least(&peak_torque, &rated_torque, "N·m")?;
    at_least(&stall_torque, &rated_torque, "N·m")?;
    at_least(&max_speed, &rated_speed, "rad/s")?;

    // every `[motor.sources]` entry names a figure this motor gives
    let given: Vec<&str> = [
        &rated_torque,
        &static_torque,
        &peak_torque,
        &stall_torque,
        &rated_speed,
        &max_speed,
        &no_load_speed,
        &rated_power,
        &peak_power,
        &rotor_inertia,
        &mass,
        &voltage,
    ]
    .into_iter()
    .flatten()
    .map(|f| f.key.as_str())
    .collect();
    let mut sources = BTreeMap::new();
    for (figure_key, text_value) in m.sources.iter().flatten() {
        let k = key(&format!("sources.{figure_key}"));
        if !given.contains(&figure_key.as_str()) {
            return Err(source.value_error(
                text_value.span(),
                &k,
                format!(
                    "`{figure_key}` is not a figure of this motor; expected one of the keys it gives: {}",
                    given.join(", ")
                ),
            ));
        }
        sources.insert(figure_key.clone(), text(source, &k, text_value, "source")?);
    }
    let si = |f: Option<Figure>| f.map(|f| f.value);
    Ok(Motor {
        name,
        maker,
        kind,
        rated_torque_nm: si(rated_torque),
        static_torque_nm: si(static_torque),
        peak_torque_nm: si(peak_torque),
        stall_torque_nm: si(stall_torque),
        rated_speed_rad_s: si(rated_speed),
        max_speed_rad_s: si(max_speed),
        no_load_speed_rad_s: si(no_load_speed),
        rated_power_w: si(rated_power),
        peak_power_w: si(peak_power),
        rotor_inertia_kg_m2: si(rotor_inertia),
        mass_kg: si(mass),
        voltage_v: si(voltage),
        source: text(source, &key("source"), &m.source, "source (document, page or URL)")?,
        sources,
        notes: m.notes.as_deref().unwrap_or("").trim().to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_text(text: &str) -> Result<Catalogue, InputError> {
        parse(&SourceFile::from_text("c.toml", text))
    }

    const ONE: &str = "[[motor]]\nname = \"M\"\nmaker = \"X\"\nkind = \"dc\"\nrated_torque_nm = 1.0\n\
                       peak_torque_nm = 3.0\nrated_speed_rpm = 1000\nsource = \"test\"\n";

    #[test]
    fn the_builtin_catalogue_is_valid_and_keeps_the_papers_figures() {
        let c = builtin();
        let m = c.get("siemens 1ft6061-1af71").expect("the paper's motor is in the catalogue");
        assert_eq!((m.rated_torque_nm, m.rated_power_w, m.mass_kg), (Some(3.5), Some(1300.0), Some(8.3)));
        assert_eq!(m.rated_speed_rad_s, Some(3000.0 * PI / 30.0));
        // unknown figures stay unknown
        assert_eq!((m.peak_torque_nm, m.max_speed_rad_s, m.rotor_inertia_kg_m2), (None, None, None));
        // kg·cm figures are converted: 120 kg·cm = 11.76798 N·m
        let r = c.get("Waveshare RSBL120-24").unwrap();
        assert!((r.stall_torque_nm.unwrap() - 11.76798).abs() < 1e-12);
        assert_eq!(r.rated_torque_nm, None);
        assert!(c.get("Siemens 1FT7044-AK7").unwrap().source_of("peak_torque_nm").contains("M_max"));
    }

    /// The paper's 1FT6061: 3.5 N·m × 3000 rpm = 3.5 × 100π W = 1099.6 W against the published
    /// 1.3 kW, 15 % apart.
    #[test]
    fn the_1ft6061_power_inconsistency_is_flagged() {
        let c = builtin();
        let w = consistency_warnings(c.get("Siemens 1FT6061-1AF71").unwrap());
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].figures.contains(&"rated_power_w"));
        assert!(w[0].message.contains("1099.6 W"), "{}", w[0]);
        // figures that agree within 5 % are not flagged: Faulhaber 0.050 N·m × 8400 rpm = 44.0 W
        assert!(consistency_warnings(c.get("Faulhaber 3564K024B CS").unwrap()).is_empty());
        // Falcon 500: 4.69 N·m × 6380 rpm / 4 = 783.4 W against 783 W published
        assert!(consistency_warnings(c.get("VEX Falcon 500").unwrap()).is_empty());
    }

    #[test]
    fn negative_figure_names_line_key_and_value() {
        let text = ONE.replace("peak_torque_nm = 3.0", "peak_torque_nm = -3.0");
        let err = parse_text(&text).unwrap_err();
        assert_eq!((err.key.as_deref(), err.value.as_deref()), (Some("motor[0].peak_torque_nm"), Some("-3.0")));
        assert_eq!(err.location.line, 6);
        assert!(err.message.contains("positive"), "{err}");
        let err = parse_text(&ONE.replace("= 1000", "= nan")).unwrap_err();
        assert_eq!(err.key.as_deref(), Some("motor[0].rated_speed_rpm"));
        assert!(err.message.contains("finite"), "{err}");
    }

    #[test]
    fn peak_below_rated_is_refused() {
        let err = parse_text(&ONE.replace("peak_torque_nm = 3.0", "peak_torque_kgcm = 5")).unwrap_err();
        assert_eq!((err.key.as_deref(), err.value.as_deref()), (Some("motor[0].peak_torque_kgcm"), Some("5")));
        assert!(err.message.contains("rated_torque_nm"), "{err}");
    }

    #[test]
    fn duplicate_names_unknown_keys_and_kinds_are_refused() {
        let err = parse_text(&format!("{ONE}{}", ONE.replace("\"M\"", "\"m\""))).unwrap_err();
        assert_eq!((err.key.as_deref(), err.value.as_deref()), (Some("motor[1].name"), Some("\"m\"")));
        assert!(err.message.contains("motor[0]"), "{err}");
        let err = parse_text(&ONE.replace("maker", "make")).unwrap_err();
        assert!(err.message.contains("make"), "{err}");
        assert_eq!(err.location.line, 3);
        let err = parse_text(&ONE.replace("\"dc\"", "\"stepper\"")).unwrap_err();
        assert_eq!((err.key.as_deref(), err.value.as_deref()), (Some("motor[0].kind"), Some("\"stepper\"")));
        assert!(err.message.contains("\"smart-servo\""), "{err}");
    }

    #[test]
    fn missing_name_and_empty_catalogue_are_refused() {
        let err = parse_text(&ONE.replace("name = \"M\"\n", "")).unwrap_err();
        assert!(err.message.contains("name"), "{err}");
        assert_eq!(err.key.as_deref(), Some("motor[0]"));
        let err = parse_text(&ONE.replace("\"M\"", "\"  \"")).unwrap_err();
        assert_eq!(err.key.as_deref(), Some("motor[0].name"));
        let err = parse_text("description = \"none\"\n").unwrap_err();
        assert_eq!(err.key.as_deref(), Some("motor"));
    }

    #[test]
    fn torque_units_and_figure_sources_are_checked() {
        let both = ONE.replace("rated_torque_nm = 1.0", "rated_torque_nm = 1.0\nrated_torque_kgcm = 10");
        let err = parse_text(&both).unwrap_err();
        assert_eq!(err.key.as_deref(), Some("motor[0].rated_torque_kgcm"));
        let stray = format!("{ONE}[motor.sources]\nmass_kg = \"datasheet\"\n");
        let err = parse_text(&stray).unwrap_err();
        assert_eq!(
            (err.key.as_deref(), err.value.as_deref()),
            (Some("motor[0].sources.mass_kg"), Some("\"datasheet\""))
        );
        assert!(err.message.contains("peak_torque_nm"), "{err}");
        let ok = parse_text(&format!("{ONE}[motor.sources]\npeak_torque_nm = \"table 2\"\n")).unwrap();
        assert_eq!(ok.motors[0].source_of("peak_torque_nm"), "table 2 (test)");
        let none = ONE.replace("rated_torque_nm = 1.0\npeak_torque_nm = 3.0\n", "");
        assert!(parse_text(&none).unwrap_err().message.contains("no torque figure"));
    }
}
