//! The center-articulated two-module vehicle of seed 001 (section 3, Figure 3.1).
//!
//! Two rigid modules — the *base* (front) and the *trailer* — joined by a vertical revolute
//! joint. Each module rolls on wheels whose axle passes through the module's centre of mass,
//! at `joint_to_axle_m` from the joint (L1 for the base, L2 for the trailer). The wheels do not
//! slip sideways nor along their rolling direction (eqs 1, 8, 9).

use super::wall_press::{JointSetup, PressDesignSetup, TractionSetup, WallPress};

/// Relative distance from the singular configuration L2 + L1 cos θ = 0 below which the
/// reduced model is refused: there the constraint Jacobian's entries grow like 1 / (L2 + L1 cos θ)
/// and at 1e-6 they are already a million times their size at θ = 0.
pub const SINGULARITY_MARGIN: f64 = 1e-6;

/// How the wheels' kinetic energy is counted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum WheelEnergy {
    /// ½ I_w φ̇² for every wheel: `count_per_module` wheels spin at φ̇_b on the base and as many
    /// at φ̇_t on the trailer. Physically right; the default.
    Inertia,
    /// The appendix's `m_w (φ̇_b² + φ̇_t²)` (seed 001, eq 15 and the MATLAB listing): a mass
    /// times an angular rate squared, I_w unused. Kept so that the paper's figures can be
    /// reproduced; see docs/errata.md.
    Appendix,
}

impl WheelEnergy {
    /// The value of the model key `wheel_energy` that selects this term.
    pub fn key(self) -> &'static str {
        match self {
            WheelEnergy::Inertia => "inertia",
            WheelEnergy::Appendix => "appendix",
        }
    }
}

/// Which J̇ (the rate of the constraint Jacobian J of eq 23) enters C̄ = JᵀMJ̇ + JᵀCJ (eq 27).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ConstraintRate {
    /// The exact time derivative of J along the motion; the default.
    #[default]
    Exact,
    /// The appendix's J̇ as printed (seed 001, derivation listing lines 80-87): its first two
    /// rows are zero where d/dt (r cos ψ_b, r sin ψ_b) = r ψ̇_b (−sin ψ_b, cos ψ_b). Kept so that
    /// the paper's figures can be reproduced; the energy is then not conserved (docs/errata.md,
    /// E001-4).
    Appendix,
}

impl ConstraintRate {
    /// The value of the model key `constraint_rate` that selects this J̇.
    pub fn key(self) -> &'static str {
        match self {
            ConstraintRate::Exact => "exact",
            ConstraintRate::Appendix => "appendix",
        }
    }
}

/// One module's rigid body and where its axle sits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Module {
    /// Mass of the module with everything it carries, wheels included [kg].
    pub mass_kg: f64,
    /// Moment of inertia about the vertical axis through the centre of mass [kg·m²].
    pub yaw_inertia_kg_m2: f64,
    /// Distance from the articulation joint to the module's wheel axle (= its centre of mass) [m].
    pub joint_to_axle_m: f64,
}

/// The wheels (the same on both modules).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheels {
    /// Rolling radius [m].
    pub radius_m: f64,
    /// Mass of one wheel [kg]; enters the dynamics only with [`WheelEnergy::Appendix`].
    pub mass_kg: f64,
    /// Moment of inertia about one wheel's axle of everything spinning with it: the wheel
    /// (`[wheels] spin_inertia_kg_m2`, at most m r²) plus its drive's rotor and gearing
    /// reflected to the axle (`drive_inertia_kg_m2`) — the paper's I_w [kg·m²].
    pub axle_inertia_kg_m2: f64,
    /// Wheels on each module, all spinning at the module's wheel rate.
    pub count_per_module: u32,
}

/// A validated center-articulated vehicle. Immutable; share it freely.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Model name, for reports.
    pub name: String,
    /// Front module (subscript b in the paper).
    pub base: Module,
    /// Rear module (subscript t).
    pub trailer: Module,
    /// Wheels.
    pub wheels: Wheels,
    /// Which wheel kinetic-energy term to use.
    pub wheel_energy: WheelEnergy,
    /// Which J̇ enters C̄ (model key `constraint_rate`).
    pub constraint_rate: ConstraintRate,
    /// The legs' spring wall press (`[wall_press]`), for traction in pipes.
    pub wall_press: Option<WallPress>,
    /// Wheel-wall contact, motion and motors (`[traction]`), for traction in pipes.
    pub traction: Option<TractionSetup>,
    /// What designing the wall press needs (`[press_design]`), if given.
    pub press_design: Option<PressDesignSetup>,
    /// The 2-DoF joint's pitch move (`[joint]`), if given, for sizing its servos.
    pub joint: Option<JointSetup>,
}

impl Vehicle {
    /// L1: joint to base axle [m].
    pub fn l1(&self) -> f64 {
        self.base.joint_to_axle_m
    }

    /// L2: joint to trailer axle [m].
    pub fn l2(&self) -> f64 {
        self.trailer.joint_to_axle_m
    }

    /// Coefficient k_w of ½ k_w (φ̇_b² + φ̇_t²), the wheels' kinetic energy [kg·m²].
    pub fn wheel_energy_coefficient(&self) -> f64 {
        match self.wheel_energy {
            WheelEnergy::Inertia => f64::from(self.wheels.count_per_module) * self.wheels.axle_inertia_kg_m2,
            WheelEnergy::Appendix => 2.0 * self.wheels.mass_kg,
        }
    }

    /// L2 + L1 cos θ: the denominator of eqs 10-12 and 23. The reduced model holds only while
    /// it stays away from zero.
    pub fn singularity_distance_m(&self, theta_rad: f64) -> f64 {
        self.l2() + self.l1() * theta_rad.cos()
    }

    /// True where the reduced model holds: |L2 + L1 cos θ| > [`SINGULARITY_MARGIN`] (L1 + L2).
    pub fn is_regular(&self, theta_rad: f64) -> bool {
        self.singularity_distance_m(theta_rad).abs() > SINGULARITY_MARGIN * (self.l1() + self.l2())
    }

    /// The same vehicle with the other wheel-energy term.
    pub fn with_wheel_energy(&self, wheel_energy: WheelEnergy) -> Vehicle {
        Vehicle { wheel_energy, ..self.clone() }
    }

    /// The same vehicle with the other J̇.
    pub fn with_constraint_rate(&self, constraint_rate: ConstraintRate) -> Vehicle {
        Vehicle { constraint_rate, ..self.clone() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `key` and serde spell the model file's `wheel_energy` values once each: they must agree.
    #[test]
    fn wheel_energy_keys_are_the_file_values() {
        for mode in [WheelEnergy::Inertia, WheelEnergy::Appendix] {
            assert_eq!(serde_json::to_value(mode).unwrap(), mode.key());
        }
        for mode in [ConstraintRate::Exact, ConstraintRate::Appendix] {
            assert_eq!(serde_json::to_value(mode).unwrap(), mode.key());
        }
    }
}
