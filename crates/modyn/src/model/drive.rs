//! A module's drive as the model file describes it: the transmission between its motor and its
//! joint. Plain data; `sizing` computes with it (`sizing::ball_screw`, `sizing::transmission`).

/// Young's modulus of screw steel, as THK, MISUMI and HIWIN print it (2.06·10⁵ N/mm²) [Pa].
pub const STEEL_YOUNGS_MODULUS_PA: f64 = 206e9;

/// Density of screw steel, as THK prints it (7.85·10⁻⁶ kg/mm³) [kg/m³].
pub const STEEL_DENSITY_KG_M3: f64 = 7850.0;

/// How the screw shaft is held at its two ends (for critical speed and buckling).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EndFixity {
    /// One end fixed (clamped, a pair of angular-contact bearings), the other free.
    FixedFree,
    /// Both ends supported (pinned: a single bearing each, free to tilt).
    SupportedSupported,
    /// One end fixed, the other supported.
    FixedSupported,
    /// Both ends fixed.
    FixedFixed,
}

impl EndFixity {
    /// All four, from the least to the most rigid.
    pub const ALL: [EndFixity; 4] =
        [EndFixity::FixedFree, EndFixity::SupportedSupported, EndFixity::FixedSupported, EndFixity::FixedFixed];

    /// Short name ("fixed-free", …).
    pub fn name(self) -> &'static str {
        match self {
            EndFixity::FixedFree => "fixed-free",
            EndFixity::SupportedSupported => "supported-supported",
            EndFixity::FixedSupported => "fixed-supported",
            EndFixity::FixedFixed => "fixed-fixed",
        }
    }
}

/// The geometry and friction of a ball screw: what eqs 25-31 need. Validated by
/// `sizing::ball_screw::BallScrew::new`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScrewGeometry {
    /// Lead p_h: axial travel per revolution (the paper's "feed screw twist") [m].
    pub lead_m: f64,
    /// Ball-centre (pitch) diameter d0 [m].
    pub pitch_diameter_m: f64,
    /// Ball diameter d_b [m].
    pub ball_diameter_m: f64,
    /// Contact angle β between ball and raceway, in (0, π/2) [rad].
    pub contact_angle_rad: f64,
    /// Rolling-friction coefficient k (lever arm of rolling resistance), ≥ 0 [m].
    pub rolling_friction_m: f64,
    /// Efficiency η_r of the screw's bearing pair (eq 27), in (0, 1] [-].
    pub bearing_efficiency: f64,
}

/// Catalogue data for the vendor checks. Every check that lacks one of these reports which
/// (see `sizing::ball_screw::NotChecked`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VendorData {
    /// Root (thread minor) diameter d_r of the shaft [m].
    pub root_diameter_m: Option<f64>,
    /// Unsupported length L between the bearings (THK's distance between mounting surfaces);
    /// also the length for the screw's inertia [m].
    pub unsupported_length_m: Option<f64>,
    /// How the shaft ends are held.
    pub end_fixity: Option<EndFixity>,
    /// Basic dynamic load rating C_a [N].
    pub dynamic_load_rating_n: Option<f64>,
    /// Basic static load rating C_0a [N].
    pub static_load_rating_n: Option<f64>,
    /// Young's modulus of the shaft (default [`STEEL_YOUNGS_MODULUS_PA`]) [Pa].
    pub youngs_modulus_pa: f64,
    /// Density of the shaft (default [`STEEL_DENSITY_KG_M3`]) [kg/m³].
    pub density_kg_m3: f64,
    /// DN limit: the largest d0 · n the ball return allows, d0 in mm and n in rpm (THK: 70 000
    /// to 210 000 by model) [mm·rpm].
    pub dn_limit_mm_rpm: Option<f64>,
}

impl Default for VendorData {
    /// No catalogue data, a steel shaft.
    fn default() -> Self {
        VendorData {
            root_diameter_m: None,
            unsupported_length_m: None,
            end_fixity: None,
            dynamic_load_rating_n: None,
            static_load_rating_n: None,
            youngs_modulus_pa: STEEL_YOUNGS_MODULUS_PA,
            density_kg_m3: STEEL_DENSITY_KG_M3,
            dn_limit_mm_rpm: None,
        }
    }
}

/// The transmission between a module's motor and its joint, as the model file gives it
/// (`[modules.drive]`, docs/model-format.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drive {
    /// The motor shaft is the joint (a rotation module).
    Direct,
    /// A gearbox: the motor turns `ratio` times for one joint revolution (a rotation module).
    Gearbox {
        /// Reduction ratio i, > 0 [-].
        ratio: f64,
        /// Efficiency, in (0, 1] [-].
        efficiency: f64,
    },
    /// A ball screw turns the motor's rotation into the joint's translation, the nut riding on
    /// guides (seed 000's MTB SIL base module).
    BallScrew {
        /// Lead, ball and raceway geometry, friction, bearing efficiency.
        geometry: ScrewGeometry,
        /// Catalogue data for the vendor checks (what is unknown stays `None`).
        vendor: VendorData,
        /// Coulomb friction coefficient μ of the guides carrying the moved mass (eq 30), ≥ 0 [-].
        guide_friction: f64,
    },
}

impl Drive {
    /// The name the model file gives it (`direct`, `gearbox`, `ball-screw`).
    pub fn name(&self) -> &'static str {
        match self {
            Drive::Direct => "direct",
            Drive::Gearbox { .. } => "gearbox",
            Drive::BallScrew { .. } => "ball-screw",
        }
    }
}
