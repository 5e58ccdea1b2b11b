//! Vehicle files (`kind = "center-articulated"`, seed 001's robot): schema and validation.

use serde::Deserialize;
use toml::Spanned;

use super::source::{InputError, SourceFile, Warning};
use super::traction::{
    JointFile, PressDesignFile, TractionFile, WallPressFile, joint, press_design, traction, wall_press,
};
use super::values::{Expect, checked, file_stem};
use crate::model::{ConstraintRate, Module, Vehicle, WheelEnergy, Wheels};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleFile {
    #[allow(dead_code)] // checked by `parse` before this schema is used
    kind: String,
    name: Option<String>,
    #[allow(dead_code)] // free text for the reader of the file
    description: Option<String>,
    wheel_energy: Option<WheelEnergy>,
    constraint_rate: Option<ConstraintRate>,
    base: ModuleFile,
    trailer: ModuleFile,
    wheels: WheelsFile,
    wall_press: Option<WallPressFile>,
    traction: Option<TractionFile>,
    press_design: Option<PressDesignFile>,
    joint: Option<JointFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ModuleFile {
    mass_kg: Spanned<f64>,
    yaw_inertia_kg_m2: Spanned<f64>,
    joint_to_axle_m: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WheelsFile {
    radius_m: Spanned<f64>,
    mass_kg: Spanned<f64>,
    spin_inertia_kg_m2: Spanned<f64>,
    drive_inertia_kg_m2: Option<Spanned<f64>>,
    count_per_module: Spanned<i64>,
}

/// Validates a vehicle file.
pub(crate) fn parse(source: &SourceFile) -> Result<(Vehicle, Vec<Warning>), InputError> {
    let file: VehicleFile = source.parse()?;
    let module = |name: &str, m: &ModuleFile| -> Result<Module, InputError> {
        Ok(Module {
            mass_kg: checked(source, &format!("{name}.mass_kg"), "mass [kg]", &m.mass_kg, Expect::Positive)?,
            yaw_inertia_kg_m2: checked(
                source,
                &format!("{name}.yaw_inertia_kg_m2"),
                "moment of inertia [kg·m²]",
                &m.yaw_inertia_kg_m2,
                Expect::NonNegative,
            )?,
            joint_to_axle_m: checked(
                source,
                &format!("{name}.joint_to_axle_m"),
                "length [m]",
                &m.joint_to_axle_m,
                Expect::Positive,
            )?,
        })
    };
    let base = module("base", &file.base)?;
    let trailer = module("trailer", &file.trailer)?;
    let w = &file.wheels;
    let count = *w.count_per_module.get_ref();
    if !(1..=64).contains(&count) {
        return Err(source.value_error(
            w.count_per_module.span(),
            "wheels.count_per_module",
            "expected a whole number of wheels per module between 1 and 64",
        ));
    }
    let inertia = |key: &str, v: &Spanned<f64>| {
        checked(source, &format!("wheels.{key}"), "moment of inertia [kg·m²]", v, Expect::NonNegative)
    };
    let radius_m = checked(source, "wheels.radius_m", "radius [m]", &w.radius_m, Expect::Positive)?;
    let mass_kg = checked(source, "wheels.mass_kg", "mass [kg]", &w.mass_kg, Expect::Positive)?;
    let spin = inertia("spin_inertia_kg_m2", &w.spin_inertia_kg_m2)?;
    let drive = w.drive_inertia_kg_m2.as_ref().map(|v| inertia("drive_inertia_kg_m2", v)).transpose()?;
    let mut warnings = Vec::new();
    // A wheel of mass m and radius r has I ≤ m r² (all mass on the rim).
    let rim = mass_kg * radius_m.powi(2);
    if spin > rim {
        warnings.push(Warning(format!(
            "wheels.spin_inertia_kg_m2 = {spin} exceeds m r² = {rim:.3e} kg·m², the most a wheel of {mass_kg} kg and \
             radius {radius_m} m can have; if it includes the drive's reflected inertia, give that part as \
             wheels.drive_inertia_kg_m2"
        )));
    }
    let wheels =
        Wheels { radius_m, mass_kg, axle_inertia_kg_m2: spin + drive.unwrap_or(0.0), count_per_module: count as u32 };
    let vehicle = Vehicle {
        name: file.name.unwrap_or_else(|| file_stem(source, "model")),
        base,
        trailer,
        wheels,
        wheel_energy: file.wheel_energy.unwrap_or(WheelEnergy::Inertia),
        constraint_rate: file.constraint_rate.unwrap_or_default(),
        wall_press: file.wall_press.as_ref().map(|w| wall_press(source, w)).transpose()?,
        traction: file.traction.as_ref().map(|t| traction(source, t, (count as u32 / 2).max(1))).transpose()?,
        press_design: file.press_design.as_ref().map(|p| press_design(source, p)).transpose()?,
        joint: file.joint.as_ref().map(|j| joint(source, j)).transpose()?,
    };
    Ok((vehicle, warnings))
}
