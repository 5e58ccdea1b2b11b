//! The `[wall_press]` and `[traction]` tables of a vehicle file: their schema and validation,
//! with the file, line, key and value in every complaint.

use serde::Deserialize;
use toml::Spanned;

use super::source::{InputError, SourceFile};
use super::values::{Expect, bounded, checked};
use crate::model::{DrivenWheels, JointSetup, PressDesignSetup, TractionSetup, WallPress};

/// `[wall_press]` as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct WallPressFile {
    spring_stiffness_n_per_m: Spanned<f64>,
    spring_compression_m: Spanned<f64>,
    pivot_to_rod_joint_m: Spanned<f64>,
    rod_joint_to_wheel_m: Spanned<f64>,
    arm_angle_deg: Spanned<f64>,
    rod_angle_deg: Spanned<f64>,
    slider_friction_coefficient: Spanned<f64>,
}

/// `[traction]` as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct TractionFile {
    friction_coefficient: Spanned<f64>,
    rolling_resistance_coefficient: Spanned<f64>,
    acceleration_m_s2: Option<Spanned<f64>>,
    driven: Option<Spanned<String>>,
    max_motor_torque_nm: Spanned<f64>,
    wheels_per_motor: Spanned<i64>,
}

/// `[press_design]` as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PressDesignFile {
    pipe_diameter_mm: Spanned<f64>,
    max_normal_force_per_wheel_n: Spanned<f64>,
    lead_screw_lead_m: Spanned<f64>,
    lead_screw_efficiency: Spanned<f64>,
    press_motor_torque_nm: Option<Spanned<f64>>,
}

/// `[joint]` as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct JointFile {
    servos: Spanned<i64>,
    pitch_swing_deg: Spanned<f64>,
    pitch_move_s: Spanned<f64>,
}

/// Validates `[joint]`.
pub(crate) fn joint(source: &SourceFile, file: &JointFile) -> Result<JointSetup, InputError> {
    let servos = match u32::try_from(*file.servos.get_ref()) {
        Ok(n) if n >= 1 => n,
        _ => {
            return Err(source.value_error(
                file.servos.span(),
                "joint.servos",
                "expected how many servos drive the joint's pitch together: a whole number >= 1",
            ));
        }
    };
    Ok(JointSetup {
        servos,
        pitch_swing_deg: bounded(
            source,
            "joint.pitch_swing_deg",
            &file.pitch_swing_deg,
            |v| v > 0.0 && v <= 180.0,
            "a swing 0 < Δ <= 180 [deg] from level",
        )?,
        pitch_move_s: checked(source, "joint.pitch_move_s", "duration [s]", &file.pitch_move_s, Expect::Positive)?,
    })
}

/// Validates `[press_design]`.
pub(crate) fn press_design(source: &SourceFile, file: &PressDesignFile) -> Result<PressDesignSetup, InputError> {
    let key = |field: &str| format!("press_design.{field}");
    let positive = |field: &str, what: &str, v: &Spanned<f64>| checked(source, &key(field), what, v, Expect::Positive);
    Ok(PressDesignSetup {
        pipe_diameter_m: positive("pipe_diameter_mm", "pipe diameter [mm]", &file.pipe_diameter_mm)? * 1e-3,
        max_normal_force_per_wheel_n: positive(
            "max_normal_force_per_wheel_n",
            "force [N] one wheel may take",
            &file.max_normal_force_per_wheel_n,
        )?,
        lead_screw_lead_m: positive("lead_screw_lead_m", "lead [m] per turn", &file.lead_screw_lead_m)?,
        lead_screw_efficiency: bounded(
            source,
            &key("lead_screw_efficiency"),
            &file.lead_screw_efficiency,
            |v| v > 0.0 && v <= 1.0,
            "an efficiency 0 < η <= 1",
        )?,
        press_motor_torque_nm: file
            .press_motor_torque_nm
            .as_ref()
            .map(|v| positive("press_motor_torque_nm", "torque [N·m]", v))
            .transpose()?,
    })
}

/// An angle strictly between 0° and 90°, in radians.
fn acute_angle_rad(source: &SourceFile, key: &str, value: &Spanned<f64>, what: &str) -> Result<f64, InputError> {
    let deg = bounded(source, key, value, |v| v > 0.0 && v < 90.0, &format!("an angle 0 < {what} < 90 [deg]"))?;
    Ok(deg.to_radians())
}

/// Validates `[wall_press]`.
pub(crate) fn wall_press(source: &SourceFile, file: &WallPressFile) -> Result<WallPress, InputError> {
    let key = |field: &str| format!("wall_press.{field}");
    Ok(WallPress {
        spring_stiffness_n_per_m: checked(
            source,
            &key("spring_stiffness_n_per_m"),
            "spring stiffness [N/m]",
            &file.spring_stiffness_n_per_m,
            Expect::Positive,
        )?,
        spring_compression_m: checked(
            source,
            &key("spring_compression_m"),
            "spring compression [m]",
            &file.spring_compression_m,
            Expect::NonNegative,
        )?,
        pivot_to_rod_joint_m: checked(
            source,
            &key("pivot_to_rod_joint_m"),
            "length [m] (arm pivot to rod joint)",
            &file.pivot_to_rod_joint_m,
            Expect::Positive,
        )?,
        rod_joint_to_wheel_m: checked(
            source,
            &key("rod_joint_to_wheel_m"),
            "length [m] (rod joint to wheel axle)",
            &file.rod_joint_to_wheel_m,
            Expect::NonNegative,
        )?,
        arm_angle_rad: acute_angle_rad(source, &key("arm_angle_deg"), &file.arm_angle_deg, "α")?,
        rod_angle_rad: acute_angle_rad(source, &key("rod_angle_deg"), &file.rod_angle_deg, "β")?,
        slider_friction_coefficient: checked(
            source,
            &key("slider_friction_coefficient"),
            "friction coefficient",
            &file.slider_friction_coefficient,
            Expect::NonNegative,
        )?,
    })
}

/// Validates `[traction]`.
/// Validates `[traction]` for a vehicle with `wheels_per_leg` wheels on each leg.
pub(crate) fn traction(
    source: &SourceFile,
    file: &TractionFile,
    wheels_per_leg: u32,
) -> Result<TractionSetup, InputError> {
    let key = |field: &str| format!("traction.{field}");
    let driven = match &file.driven {
        None => DrivenWheels::All,
        Some(v) => DrivenWheels::ALL.into_iter().find(|d| d.name() == v.get_ref()).ok_or_else(|| {
            let names: Vec<String> = DrivenWheels::ALL.iter().map(|d| format!("\"{}\"", d.name())).collect();
            source.value_error(v.span(), &key("driven"), format!("expected one of {}", names.join(", ")))
        })?,
    };
    Ok(TractionSetup {
        friction_coefficient: checked(
            source,
            &key("friction_coefficient"),
            "friction coefficient",
            &file.friction_coefficient,
            Expect::NonNegative,
        )?,
        rolling_resistance_coefficient: bounded(
            source,
            &key("rolling_resistance_coefficient"),
            &file.rolling_resistance_coefficient,
            |v| (0.0..1.0).contains(&v),
            "a rolling-resistance coefficient 0 <= C_rr < 1 (a ratio, not a percentage)",
        )?,
        acceleration_m_s2: match &file.acceleration_m_s2 {
            None => 0.0,
            Some(a) => checked(
                source,
                &key("acceleration_m_s2"),
                "uphill acceleration [m/s²] (deceleration needs less traction: use 0)",
                a,
                Expect::NonNegative,
            )?,
        },
        driven,
        max_motor_torque_nm: checked(
            source,
            &key("max_motor_torque_nm"),
            "torque [N·m] of one wheel motor",
            &file.max_motor_torque_nm,
            Expect::Positive,
        )?,
        wheels_per_motor: wheels_per_motor(source, &file.wheels_per_motor, wheels_per_leg)?,
    })
}

/// How many wheels a motor turns: 1 up to the wheels of one leg, dividing them (a motor turns
/// wheels of one leg only: the legs press differently, and a shaft does not cross them).
fn wheels_per_motor(source: &SourceFile, value: &Spanned<i64>, wheels_per_leg: u32) -> Result<u32, InputError> {
    let n = *value.get_ref();
    match u32::try_from(n) {
        Ok(n) if n >= 1 && wheels_per_leg.is_multiple_of(n) => Ok(n),
        _ => Err(source.value_error(
            value.span(),
            "traction.wheels_per_motor",
            format!(
                "expected how many wheels one motor turns: a whole number from 1 to the {wheels_per_leg} wheels of a \
                 leg that divides them (wheels.count_per_module = {} on two legs)",
                2 * wheels_per_leg
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use crate::input::builtin;
    use crate::input::model::parse;
    use crate::input::{InputError, SourceFile};
    use crate::model::{DrivenWheels, Model, TractionSetup, WallPress};

    fn parse_shipped_with(from: &str, to: &str) -> Result<Model, InputError> {
        let text = builtin::ARTICULATED_INSPECTION.replacen(from, to, 1);
        assert_ne!(text, builtin::ARTICULATED_INSPECTION, "`{from}` is not in the shipped model");
        parse(&SourceFile::from_text("m.toml", text)).map(|(m, _)| m)
    }

    #[test]
    fn shipped_model_has_both_tables() {
        let v = builtin::articulated_inspection();
        assert_eq!(
            v.wall_press,
            Some(WallPress {
                spring_stiffness_n_per_m: 7889.0,
                spring_compression_m: 0.0169,
                pivot_to_rod_joint_m: 0.04,
                rod_joint_to_wheel_m: 0.06,
                arm_angle_rad: 30f64.to_radians(),
                rod_angle_rad: 40f64.to_radians(),
                slider_friction_coefficient: 0.1,
            })
        );
        assert_eq!(
            v.traction,
            Some(TractionSetup {
                friction_coefficient: 0.5,
                rolling_resistance_coefficient: 0.05,
                acceleration_m_s2: 0.0,
                driven: DrivenWheels::All,
                max_motor_torque_nm: 3.92,
                wheels_per_motor: 2,
            })
        );
    }

    #[test]
    fn both_tables_are_optional_and_defaults_apply() {
        let text = builtin::ARTICULATED_INSPECTION;
        let cut = text.find("\n# Wall press").unwrap();
        let Ok((Model::Vehicle(v), _)) = parse(&SourceFile::from_text("m.toml", &text[..cut])) else { panic!() };
        assert_eq!((v.wall_press, v.traction), (None, None));
        let Model::Vehicle(v) = parse_shipped_with("acceleration_m_s2 = 0.0", "").unwrap() else { panic!() };
        assert_eq!(v.traction.unwrap().acceleration_m_s2, 0.0);
        let Model::Vehicle(v) = parse_shipped_with("driven = \"all\"", "driven = \"trailer\"").unwrap() else {
            panic!()
        };
        assert_eq!(v.traction.unwrap().driven, DrivenWheels::Trailer);
    }

    #[test]
    fn bad_values_name_key_value_and_line() {
        let cases = [
            ("arm_angle_deg = 30.0", "arm_angle_deg = 90.0", "wall_press.arm_angle_deg", "0 < α < 90"),
            ("rod_angle_deg = 40.0", "rod_angle_deg = 0.0", "wall_press.rod_angle_deg", "0 < β < 90"),
            (
                "spring_stiffness_n_per_m = 7889.0",
                "spring_stiffness_n_per_m = 0.0",
                "wall_press.spring_stiffness_n_per_m",
                "positive",
            ),
            (
                "spring_compression_m = 0.0169",
                "spring_compression_m = -0.02",
                "wall_press.spring_compression_m",
                "non-negative",
            ),
            (
                "slider_friction_coefficient = 0.1",
                "slider_friction_coefficient = nan",
                "wall_press.slider_friction_coefficient",
                "finite",
            ),
            (
                "friction_coefficient = 0.5",
                "friction_coefficient = -0.5",
                "traction.friction_coefficient",
                "non-negative",
            ),
            (
                "rolling_resistance_coefficient = 0.05",
                "rolling_resistance_coefficient = 5.0",
                "traction.rolling_resistance_coefficient",
                "not a percentage",
            ),
            ("acceleration_m_s2 = 0.0", "acceleration_m_s2 = -1.0", "traction.acceleration_m_s2", "non-negative"),
            ("driven = \"all\"", "driven = \"front\"", "traction.driven", "\"all\", \"base\", \"trailer\""),
            ("max_motor_torque_nm = 3.92", "max_motor_torque_nm = 0.0", "traction.max_motor_torque_nm", "positive"),
            ("wheels_per_motor = 2", "wheels_per_motor = 3", "traction.wheels_per_motor", "divides them"),
            ("wheels_per_motor = 2", "wheels_per_motor = 0", "traction.wheels_per_motor", "from 1 to the 2 wheels"),
        ];
        for (from, to, key, expected) in cases {
            let err = parse_shipped_with(from, to).unwrap_err();
            assert_eq!(err.key.as_deref(), Some(key), "{err}");
            assert_eq!(err.value.as_deref(), Some(to.split(" = ").nth(1).unwrap()), "{err}");
            assert!(err.message.contains(expected), "{err}");
            let text = builtin::ARTICULATED_INSPECTION.replacen(from, to, 1);
            assert_eq!(err.location.line, text.lines().position(|l| l.starts_with(to)).unwrap() + 1, "{err}");
        }
    }

    #[test]
    fn unknown_and_missing_keys_are_named() {
        let err = parse_shipped_with("[traction]", "[traction]\nfriction = 0.5").unwrap_err();
        assert_eq!(err.key.as_deref(), Some("traction.friction"), "{err}");
        let err = parse_shipped_with("rod_angle_deg = 40.0", "").unwrap_err();
        assert!(err.message.contains("rod_angle_deg") && err.key.as_deref() == Some("wall_press"), "{err}");
    }
}
