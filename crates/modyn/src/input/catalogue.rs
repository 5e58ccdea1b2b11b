//! Motor catalogues (TOML): real motors with the source of every figure; the shipped one is
//! `catalogues/motors.toml` ([`builtin`](super::builtin::catalogue)). Schema, one table per motor:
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
//! torque_constant_nm_a = 0.88    # k_T: torque per ampere (maxon, Faulhaber k_M) [N·m/A]
//! phase_resistance_ohm = 0.61    # winding resistance, one of three conventions (below) [Ω]
//! friction_torque_nm = 0.011     # the motor's own friction torque, where published [N·m]
//! no_load_current_a = 0.073      # current at no load and nominal voltage [A]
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
//!
//! The winding resistance is written in the convention its maker publishes, at most one of:
//! `terminal_resistance_ohm` (between the terminals: DC motors, and maxon / Faulhaber BLDC
//! motors' "phase to phase" with k_T per DC-equivalent current), copper loss P = R I²;
//! `phase_resistance_ohm` (one phase of a star-connected AC servo, k_T per rms phase current:
//! Siemens), P = 3 R I²; `line_resistance_ohm` (line to line, k_T per rms current: Kollmorgen,
//! Beckhoff), P = 1.5 R I². In every case I = τ / k_T.

use std::collections::BTreeMap;
use std::ops::Range;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::source::{InputError, LoadError, SourceFile};
use super::values::{Expect, checked};
use crate::math::units::{NM_PER_KGCM, rpm_to_rad_s};
use crate::sizing::catalogue::{Catalogue, Motor, MotorKind, Winding};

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
    torque_constant_nm_a: Option<Spanned<f64>>,
    terminal_resistance_ohm: Option<Spanned<f64>>,
    phase_resistance_ohm: Option<Spanned<f64>>,
    line_resistance_ohm: Option<Spanned<f64>>,
    friction_torque_nm: Option<Spanned<f64>>,
    no_load_current_a: Option<Spanned<f64>>,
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
///
/// ```
/// let catalogue = modyn::input::catalogue::load("../../catalogues/motors.toml".as_ref()).unwrap();
/// assert!(catalogue.motors.len() > 10);
/// ```
pub fn load(path: &Path) -> Result<Catalogue, LoadError> {
    let source = SourceFile::load(path)?;
    Ok(parse(&source)?)
}

/// Validates a catalogue from its text.
///
/// ```
/// use modyn::input::SourceFile;
/// let text = std::fs::read_to_string("../../catalogues/motors.toml").unwrap();
/// let catalogue = modyn::input::catalogue::parse(&SourceFile::from_text("motors.toml", text)).unwrap();
/// assert!(!catalogue.motors.is_empty());
/// ```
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
    let torque_constant = figure("torque_constant_nm_a", "torque constant [N·m/A]", &m.torque_constant_nm_a, 1.0)?;
    let resistances = [
        (
            figure("terminal_resistance_ohm", "resistance [Ω]", &m.terminal_resistance_ohm, 1.0)?,
            Winding::Terminal as fn(f64) -> Winding,
        ),
        (figure("phase_resistance_ohm", "resistance [Ω]", &m.phase_resistance_ohm, 1.0)?, Winding::Phase),
        (figure("line_resistance_ohm", "resistance [Ω]", &m.line_resistance_ohm, 1.0)?, Winding::Line),
    ];
    let mut given_resistances = resistances.iter().filter_map(|(f, w)| f.as_ref().map(|f| (f, w)));
    let winding = given_resistances.next().map(|(f, w)| (f, w(f.value)));
    if let (Some((first, _)), Some((second, _))) = (&winding, given_resistances.next()) {
        return Err(source.value_error(
            second.span.clone(),
            &key(&second.key),
            format!(
                "`{}` is given too; expected one winding resistance, in the convention its maker publishes",
                first.key
            ),
        ));
    }
    let winding_figure =
        winding.as_ref().map(|(f, _)| Figure { value: f.value, key: f.key.clone(), span: f.span.clone() });
    let winding = winding.map(|(_, w)| w);
    let friction_torque = figure("friction_torque_nm", "friction torque [N·m]", &m.friction_torque_nm, 1.0)?;
    let no_load_current = figure("no_load_current_a", "no-load current [A]", &m.no_load_current_a, 1.0)?;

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
        &torque_constant,
        &winding_figure,
        &friction_torque,
        &no_load_current,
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
        torque_constant_nm_a: si(torque_constant),
        winding,
        friction_torque_nm: si(friction_torque),
        no_load_current_a: si(no_load_current),
        source: text(source, &key("source"), &m.source, "source (document, page or URL)")?,
        sources,
        notes: m.notes.as_deref().unwrap_or("").trim().to_string(),
    })
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;
    use crate::sizing::catalogue::consistency_warnings;

    fn parse_text(text: &str) -> Result<Catalogue, InputError> {
        parse(&SourceFile::from_text("c.toml", text))
    }

    const ONE: &str = "[[motor]]\nname = \"M\"\nmaker = \"X\"\nkind = \"dc\"\nrated_torque_nm = 1.0\n\
                       peak_torque_nm = 3.0\nrated_speed_rpm = 1000\nsource = \"test\"\n";

    #[test]
    fn the_builtin_catalogue_is_valid_and_keeps_the_papers_figures() {
        let c = super::super::builtin::catalogue();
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
        let c = super::super::builtin::catalogue();
        let w = consistency_warnings(c.get("Siemens 1FT6061-1AF71").unwrap());
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].figures.contains(&"rated_power_w"));
        assert!(w[0].message.contains("1099.6 W"), "{}", w[0]);
        // figures that agree within 5 % are not flagged: Faulhaber 0.050 N·m × 8400 rpm = 44.0 W
        assert!(consistency_warnings(c.get("Faulhaber 3564K024B CS").unwrap()).is_empty());
        // Falcon 500: 4.69 N·m × 6380 rpm / 4 = 783.4 W against 783 W published
        assert!(consistency_warnings(c.get("VEX Falcon 500").unwrap()).is_empty());
    }

    /// Issue 16 asks for at least ten motors with k_T, winding resistance and rotor inertia from
    /// datasheets. Each is cross-checked where its figures allow: the stall torque against
    /// k_T U / R. The Faulhaber 3564K024B prints R = 1.2 Ω rounded to one decimal; its own stall
    /// torque and k_M give 24 × 20.12 / 371 = 1.30 Ω, so it is the one motor flagged.
    #[test]
    fn ten_motors_are_documented_for_copper_loss_and_their_figures_agree() {
        let c = super::super::builtin::catalogue();
        let documented: Vec<_> = c
            .motors
            .iter()
            .filter(|m| m.torque_constant_nm_a.is_some() && m.winding.is_some() && m.rotor_inertia_kg_m2.is_some())
            .collect();
        assert!(documented.len() >= 10, "{:?}", documented.iter().map(|m| &m.name).collect::<Vec<_>>());
        let flagged: Vec<_> = documented
            .iter()
            .filter(|m| consistency_warnings(m).iter().any(|w| w.figures.contains(&"terminal_resistance_ohm")))
            .map(|m| m.name.as_str())
            .collect();
        assert_eq!(flagged, ["Faulhaber 3564K024B"]);
        let w = consistency_warnings(c.get("Faulhaber 3564K024B").unwrap());
        assert!(w[0].message.contains("0.402 N·m"), "{}", w[0]);
        // their rated torques span 0.023 N·m (small wrist drives) to 2 N·m (the arm's base screw)
        let rated: Vec<f64> = documented.iter().filter_map(|m| m.rated_torque_nm).collect();
        assert!(rated.iter().cloned().fold(f64::INFINITY, f64::min) <= 0.025, "{rated:?}");
        assert!(rated.iter().cloned().fold(0.0, f64::max) >= 2.0, "{rated:?}");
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
