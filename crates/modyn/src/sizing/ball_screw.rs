//! Ball-screw translation drive: seed 000's MTB SIL module (section 3.2, eqs 24-32, Table 1) and
//! the vendor checks a ball screw is selected by (critical speed, buckling, DN value, L10 life,
//! static load, reflected inertia).
//!
//! Symbols (seed 000 section 3.2): p_h lead, d0 ball-centre (pitch) diameter, d_b ball diameter,
//! β contact angle between ball and raceway (the paper writes φ for it as well as for the helix
//! angle), k rolling-friction coefficient, η_r efficiency of the bearing pair, φ helix ("dwell")
//! angle, ρ friction angle. The paper's chain of equations, as implemented here:
//!
//! ```text
//! eq 31      φ = atan(p_h / (π d0))
//! eq 25      F_sb = 2 M_s / (d0 tan(φ + ρ)),      ρ = atan(k / (d_b sin β))
//! eq 26      M_s = 9550 P_s / n_s                 [N·m; kW, rpm]
//! eq 27      P_s = η_r P_m                        (and n_s = n_m: the motor drives the screw directly)
//! eq 28      F_sb = 191·10² P_m η_r / (n_m d0 tan(φ + ρ))
//! eq 24, 30  F_a = F_sb − F_f,                    F_f = (Σ m) g μ
//! eq 32      P_m / n_m = F_sb d0 tan(φ + ρ) / (191·10² η_r)    (eqs 25-28 solved for P_m / n_m;
//!            printed with a second P_m, see docs/drafts/ball-screw-errata.md)
//! ```
//!
//! Eq 25 is the vendors' torque formula T = F p_h / (2π η) with the forward efficiency
//! η = tan φ / tan(φ + ρ), rearranged: tan φ = p_h / (π d0) turns one into the other.
//!
//! Everything is SI (m, N, N·m, rad, rad/s, kg, Pa); the conventional units of catalogues (rpm,
//! mm·rpm, kW·min/rev, hours) appear only in names that say so. [`BallScrew::new`] validates a
//! screw once; the physics after it never fails.

use std::f64::consts::PI;

use crate::math::units::{NM_PER_KW_PER_RPM, RAD_S_PER_RPM};
pub use crate::model::drive::{EndFixity, STEEL_DENSITY_KG_M3, STEEL_YOUNGS_MODULUS_PA, ScrewGeometry, VendorData};

/// Permissible fraction of the critical (whirl) speed: 80 % (THK eq 7, HSK, MISUMI,
/// Schneeberger) [-].
pub const PERMISSIBLE_SPEED_FACTOR: f64 = 0.8;

/// Safety factor α on the Euler buckling load: 0.5 (THK eq 5, HSK) [-].
pub const BUCKLING_SAFETY_FACTOR: f64 = 0.5;

/// The paper's rounded K of eq 26 (9550; 7.4·10⁻⁵ above [`NM_PER_KW_PER_RPM`](crate::math::units::NM_PER_KW_PER_RPM)) [N·m·rpm/kW].
pub const PAPER_NM_PER_KW_PER_RPM: f64 = 9550.0;

/// The beam and column constants of each end fixity.
impl EndFixity {
    /// First eigenvalue λ1 = β1 L of an Euler–Bernoulli beam with these ends: the first root of
    /// cos x cosh x = −1 (fixed-free), sin x = 0 (supported-supported), tan x = tanh x
    /// (fixed-supported), cos x cosh x = 1 (fixed-fixed). Source: Blevins, *Formulas for Natural
    /// Frequency and Mode Shape* (1979), table 8-1; THK eq 7 prints them to 4 digits [-].
    pub fn bending_eigenvalue(self) -> f64 {
        match self {
            EndFixity::FixedFree => 1.875_104_068_711_961,
            EndFixity::SupportedSupported => PI,
            EndFixity::FixedSupported => 3.926_602_312_047_919,
            EndFixity::FixedFixed => 4.730_040_744_862_704,
        }
    }

    /// The vendor factor λ2 of n = λ2 d_r / L² · 10⁷ [rpm; mm] (THK eq 7): 3.4, 9.7, 15.1, 21.9.
    /// It contains the 80 % permissible factor already (THK: "a safety factor of 0.8 is
    /// multiplied to the result"); it is 0.8 · 60 λ1² / (2π) · √(E / (16 ρ)) · 10⁻⁴ (E [Pa], ρ
    /// [kg/m³]) for steel, rounded [-].
    pub fn vendor_speed_factor(self) -> f64 {
        match self {
            EndFixity::FixedFree => 3.4,
            EndFixity::SupportedSupported => 9.7,
            EndFixity::FixedSupported => 15.1,
            EndFixity::FixedFixed => 21.9,
        }
    }

    /// End-fixity factor N of the Euler column load P = π² E I N / L²: 1/4, 1, 2, 4 (THK η1, HSK
    /// N). Fixed-supported is exactly (4.4934 / π)² = 2.046; vendors round it to 2 [-].
    pub fn buckling_coefficient(self) -> f64 {
        match self {
            EndFixity::FixedFree => 0.25,
            EndFixity::SupportedSupported => 1.0,
            EndFixity::FixedSupported => 2.0,
            EndFixity::FixedFixed => 4.0,
        }
    }

    /// The vendor factor m of the compact permissible buckling load P = m d_r⁴ / L² · 10⁴
    /// [N; mm] (HSK; THK's η2 = 1.3, 10, 20 for three of them): 1.3, 5.1, 10.2, 20.3. They are
    /// α π² E (π/64) N · 10⁻⁴ with α = 0.5 and E = 2.1·10⁵ N/mm², rounded [-].
    pub fn vendor_buckling_factor(self) -> f64 {
        match self {
            EndFixity::FixedFree => 1.3,
            EndFixity::SupportedSupported => 5.1,
            EndFixity::FixedSupported => 10.2,
            EndFixity::FixedFixed => 20.3,
        }
    }
}

/// An input to the ball-screw computations is invalid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BallScrewError {
    /// A number is outside its valid range.
    #[error("`{field}` = {value}: expected {expected}")]
    OutOfRange {
        /// The field's name (with its index for a duty-cycle segment).
        field: String,
        /// The value given.
        value: f64,
        /// What the field must be.
        expected: &'static str,
    },
    /// φ + ρ ≥ 90°: tan(φ + ρ) in eq 25 is not positive, no torque pushes the nut.
    #[error(
        "helix angle {:.4}° + friction angle {:.4}° is not below 90°: the screw cannot drive the nut \
         (eq 25); use a smaller lead or less friction",
        .helix_angle_rad.to_degrees(),
        .friction_angle_rad.to_degrees()
    )]
    CannotDrive {
        /// φ [rad].
        helix_angle_rad: f64,
        /// ρ [rad].
        friction_angle_rad: f64,
    },
    /// The duty cycle has no segments or never turns the screw, so it has no mean load.
    #[error("the duty cycle turns the screw by no revolution (no segment with speed and duration): no mean load")]
    NoRevolutions,
}

pub(crate) fn out_of_range(field: impl Into<String>, value: f64, expected: &'static str) -> BallScrewError {
    BallScrewError::OutOfRange { field: field.into(), value, expected }
}

/// `value` if finite and > 0.
fn positive(field: &str, value: f64) -> Result<f64, BallScrewError> {
    if value.is_finite() && value > 0.0 { Ok(value) } else { Err(out_of_range(field, value, "a finite number > 0")) }
}

/// `value` if Some and finite and > 0; None passes.
fn positive_opt(field: &str, value: Option<f64>) -> Result<(), BallScrewError> {
    value.map_or(Ok(()), |v| positive(field, v).map(|_| ()))
}

/// A validated ball screw with its helix and friction angles. Build it with [`BallScrew::new`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallScrew {
    geometry: ScrewGeometry,
    vendor: VendorData,
    helix_angle_rad: f64,
    friction_angle_rad: f64,
}

impl BallScrew {
    /// Validates the geometry and the catalogue data and computes φ (eq 31) and ρ (eq 25).
    ///
    /// Errors ([`BallScrewError::OutOfRange`] names the field): a length, rating, modulus or
    /// density that is not a finite positive number; d_b or d_r not below d0; β outside (0, π/2);
    /// k negative; η_r outside (0, 1]; and [`BallScrewError::CannotDrive`] if φ + ρ ≥ 90°.
    /// ```
    /// use modyn::sizing::ball_screw::{BallScrew, ScrewGeometry, VendorData};
    /// // seed 000's screw: p_h = 8 mm on d0 = 30 mm, so tan φ = 0.008 / (π 0.03) = 0.0849
    /// let g = ScrewGeometry { lead_m: 0.008, pitch_diameter_m: 0.03, ball_diameter_m: 0.0055,
    ///     contact_angle_rad: 30f64.to_radians(), rolling_friction_m: 1e-5, bearing_efficiency: 0.95 };
    /// let s = BallScrew::new(g, VendorData::default()).unwrap();
    /// assert!((s.helix_angle_rad().tan() - 0.008 / (std::f64::consts::PI * 0.03)).abs() < 1e-15);
    /// ```
    pub fn new(geometry: ScrewGeometry, vendor: VendorData) -> Result<Self, BallScrewError> {
        let g = &geometry;
        positive("lead_m", g.lead_m)?;
        positive("pitch_diameter_m", g.pitch_diameter_m)?;
        if !(g.ball_diameter_m.is_finite() && g.ball_diameter_m > 0.0 && g.ball_diameter_m < g.pitch_diameter_m) {
            return Err(out_of_range(
                "ball_diameter_m",
                g.ball_diameter_m,
                "a length > 0 and below `pitch_diameter_m`",
            ));
        }
        if !(g.contact_angle_rad > 0.0 && g.contact_angle_rad < PI / 2.0) {
            return Err(out_of_range(
                "contact_angle_rad",
                g.contact_angle_rad,
                "an angle in (0, π/2) rad, i.e. (0°, 90°)",
            ));
        }
        if !(g.rolling_friction_m.is_finite() && g.rolling_friction_m >= 0.0) {
            return Err(out_of_range("rolling_friction_m", g.rolling_friction_m, "a finite length ≥ 0"));
        }
        if !(g.bearing_efficiency > 0.0 && g.bearing_efficiency <= 1.0) {
            return Err(out_of_range("bearing_efficiency", g.bearing_efficiency, "an efficiency in (0, 1]"));
        }
        let v = &vendor;
        if let Some(d_r) = v.root_diameter_m
            && !(d_r.is_finite() && d_r > 0.0 && d_r < g.pitch_diameter_m)
        {
            return Err(out_of_range("root_diameter_m", d_r, "a length > 0 and below `pitch_diameter_m`"));
        }
        positive_opt("unsupported_length_m", v.unsupported_length_m)?;
        positive_opt("dynamic_load_rating_n", v.dynamic_load_rating_n)?;
        positive_opt("static_load_rating_n", v.static_load_rating_n)?;
        positive("youngs_modulus_pa", v.youngs_modulus_pa)?;
        positive("density_kg_m3", v.density_kg_m3)?;
        positive_opt("dn_limit_mm_rpm", v.dn_limit_mm_rpm)?;

        // eq 31: φ = atan(p_h / (π d0)); eq 25: ρ = atan(k / (d_b sin β))
        let helix_angle_rad = (g.lead_m / (PI * g.pitch_diameter_m)).atan();
        let friction_angle_rad = (g.rolling_friction_m / (g.ball_diameter_m * g.contact_angle_rad.sin())).atan();
        if helix_angle_rad + friction_angle_rad >= PI / 2.0 {
            return Err(BallScrewError::CannotDrive { helix_angle_rad, friction_angle_rad });
        }
        Ok(BallScrew { geometry, vendor, helix_angle_rad, friction_angle_rad })
    }

    /// The geometry it was built from.
    pub fn geometry(&self) -> &ScrewGeometry {
        &self.geometry
    }

    /// The catalogue data it was built from.
    pub fn vendor(&self) -> &VendorData {
        &self.vendor
    }

    /// Helix (the paper's "dwell") angle on the ball-centre cylinder, eq 31:
    /// φ = atan(p_h / (π d0)) [rad].
    pub fn helix_angle_rad(&self) -> f64 {
        self.helix_angle_rad
    }

    /// Friction angle of rolling friction, eq 25's ρ = atan(k / (d_b sin β)) [rad].
    pub fn friction_angle_rad(&self) -> f64 {
        self.friction_angle_rad
    }

    /// tan φ = p_h / (π d0), computed from the lead (not as tan(atan(..))) [-].
    fn tan_helix(&self) -> f64 {
        self.geometry.lead_m / (PI * self.geometry.pitch_diameter_m)
    }

    /// tan(φ + ρ) of eqs 25, 28, 29, 32 [-].
    pub fn tan_helix_plus_friction(&self) -> f64 {
        (self.helix_angle_rad + self.friction_angle_rad).tan()
    }

    /// Forward efficiency (torque drives thrust) η = tan φ / tan(φ + ρ), in (0, 1]; exactly 1
    /// when k = 0 [-].
    pub fn forward_efficiency(&self) -> f64 {
        self.tan_helix() / self.tan_helix_plus_friction()
    }

    /// Back-drive efficiency (thrust drives torque) η' = tan(φ − ρ) / tan φ; 0 when the screw is
    /// self-locking (φ ≤ ρ, see [`is_back_drivable`](Self::is_back_drivable)) [-].
    pub fn back_drive_efficiency(&self) -> f64 {
        ((self.helix_angle_rad - self.friction_angle_rad).tan() / self.tan_helix()).max(0.0)
    }

    /// Whether an axial force on the nut can turn the screw: φ > ρ.
    pub fn is_back_drivable(&self) -> bool {
        self.helix_angle_rad > self.friction_angle_rad
    }

    /// Axial force from the torque at the screw, eq 25: F_sb = 2 M_s / (d0 tan(φ + ρ)) [N]
    /// (`screw_torque_nm` [N·m]).
    pub fn axial_force_n(&self, screw_torque_nm: f64) -> f64 {
        2.0 * screw_torque_nm / (self.geometry.pitch_diameter_m * self.tan_helix_plus_friction())
    }

    /// Torque at the screw for an axial force, eq 25 solved for M_s: M_s = F d0 tan(φ + ρ) / 2
    /// [N·m] (`axial_force_n` [N]).
    pub fn screw_torque_nm(&self, axial_force_n: f64) -> f64 {
        axial_force_n * self.geometry.pitch_diameter_m * self.tan_helix_plus_friction() / 2.0
    }

    /// The vendors' form of the same torque: T = F p_h / (2π η), η = [`forward_efficiency`]
    /// (THK "Studying the Rotational Torque", Oriental Motor) [N·m].
    ///
    /// [`forward_efficiency`]: Self::forward_efficiency
    pub fn screw_torque_vendor_nm(&self, axial_force_n: f64) -> f64 {
        axial_force_n * self.geometry.lead_m / (2.0 * PI * self.forward_efficiency())
    }

    /// Motor torque for an axial force, eqs 25-27 with n_s = n_m: M_m = M_s / η_r [N·m].
    pub fn motor_torque_nm(&self, axial_force_n: f64) -> f64 {
        self.screw_torque_nm(axial_force_n) / self.geometry.bearing_efficiency
    }

    /// Axial force from a motor torque, eqs 25 and 27 (eq 28 in torque form):
    /// F_sb = 2 η_r M_m / (d0 tan(φ + ρ)) [N].
    pub fn axial_force_from_motor_torque_n(&self, motor_torque_nm: f64) -> f64 {
        self.axial_force_n(self.geometry.bearing_efficiency * motor_torque_nm)
    }

    /// Eq 28 as printed, in the paper's units: F_sb = 191·10² P_m η_r / (n_m d0 tan(φ + ρ))
    /// [N] (`motor_power_kw` [kW], `motor_speed_rpm` [rpm]; 191·10² = 2 · 9550).
    pub fn axial_force_from_motor_kw_rpm_n(&self, motor_power_kw: f64, motor_speed_rpm: f64) -> f64 {
        2.0 * PAPER_NM_PER_KW_PER_RPM * motor_power_kw * self.geometry.bearing_efficiency
            / (motor_speed_rpm * self.geometry.pitch_diameter_m * self.tan_helix_plus_friction())
    }

    /// Power at the screw, eq 27: P_s = η_r P_m [W] (`motor_power_w` [W]).
    pub fn screw_power_w(&self, motor_power_w: f64) -> f64 {
        self.geometry.bearing_efficiency * motor_power_w
    }

    /// Eq 32, derived from eqs 25-28 (the printed eq 32 has P_m on both sides): the ratio
    /// P_m / n_m = M_m / K a motor needs for the axial force `axial_force_n` [N], with the exact
    /// K = [`NM_PER_KW_PER_RPM`](crate::math::units::NM_PER_KW_PER_RPM) [kW·min/rev]. `papers::seed000::table1::power_speed_ratio_kw_min_per_rev`
    /// uses the paper's 191·10².
    pub fn power_speed_ratio_kw_min_per_rev(&self, axial_force_n: f64) -> f64 {
        self.motor_torque_nm(axial_force_n) / NM_PER_KW_PER_RPM
    }

    /// Nut speed for a screw speed: v = p_h ω / (2π) [m/s] (`screw_speed_rad_s` [rad/s]).
    pub fn linear_speed_m_s(&self, screw_speed_rad_s: f64) -> f64 {
        self.geometry.lead_m * screw_speed_rad_s / (2.0 * PI)
    }

    /// Screw speed for a nut speed: ω = 2π v / p_h [rad/s] (`linear_speed_m_s` [m/s]).
    pub fn screw_speed_rad_s(&self, linear_speed_m_s: f64) -> f64 {
        2.0 * PI * linear_speed_m_s / self.geometry.lead_m
    }

    /// Inertia of a mass moved by the nut, reflected to the screw: J = m (p_h / 2π)² [kg·m²]
    /// (`mass_kg` [kg]).
    pub fn reflected_load_inertia_kg_m2(&self, mass_kg: f64) -> f64 {
        reflected_load_inertia_kg_m2(mass_kg, self.geometry.lead_m)
    }
}

/// Net axial force that accelerates the module, eq 24: F_a = F_sb − F_f [N].
pub fn net_axial_force_n(screw_force_n: f64, guide_friction_n: f64) -> f64 {
    screw_force_n - guide_friction_n
}

/// Friction in the guideway, eq 30: F_f = (Σ m) g μ [N] (`total_mass_kg` [kg], `g_m_s2` [m/s²],
/// `friction_coefficient` μ [-]; the paper takes g = 9.8 m/s², μ = 0.02).
pub fn guide_friction_n(total_mass_kg: f64, g_m_s2: f64, friction_coefficient: f64) -> f64 {
    total_mass_kg * g_m_s2 * friction_coefficient
}

/// Eq 26 as a unit conversion: M [N·m] = K P [kW] / n [rpm] with the exact
/// K = 60 000 / (2π) = 9549.3 (the paper rounds it to 9550, [`PAPER_NM_PER_KW_PER_RPM`]).
pub fn torque_nm_from_kw_rpm(power_kw: f64, speed_rpm: f64) -> f64 {
    NM_PER_KW_PER_RPM * power_kw / speed_rpm
}

/// Eq 26 turned around: the ratio P / n [kW·min/rev] of a torque [N·m], P/n = M / K (exact K).
pub fn kw_min_per_rev_from_torque_nm(torque_nm: f64) -> f64 {
    torque_nm / NM_PER_KW_PER_RPM
}

/// Inertia of a mass moving with the nut, at the screw: J = m (p_h / 2π)² [kg·m²], from
/// ½ m v² = ½ J ω² with v = p_h ω / (2π) (`mass_kg` [kg], `lead_m` [m]).
pub fn reflected_load_inertia_kg_m2(mass_kg: f64, lead_m: f64) -> f64 {
    let r = lead_m / (2.0 * PI);
    mass_kg * r * r
}

/// Inertia of the screw shaft as a solid cylinder: J = π ρ L d⁴ / 32 [kg·m²] (`density_kg_m3`
/// [kg/m³], `length_m` [m], `diameter_m` [m]; catalogues use the nominal diameter, modyn's
/// [`check`] the ball-centre diameter d0).
pub fn screw_inertia_kg_m2(density_kg_m3: f64, length_m: f64, diameter_m: f64) -> f64 {
    PI * density_kg_m3 * length_m * diameter_m.powi(4) / 32.0
}

/// First bending natural frequency of the shaft (the critical, or whirl, speed) as an
/// Euler–Bernoulli beam: ω1 = (λ1 / L)² √(E I / (ρ A)), I = π d_r⁴ / 64, A = π d_r² / 4,
/// λ1 = [`EndFixity::bending_eigenvalue`] [rad/s]. Source: Blevins (1979), table 8-1; the
/// derivation of THK eq 7.
pub fn critical_speed_rad_s(
    fixity: EndFixity,
    youngs_modulus_pa: f64,
    density_kg_m3: f64,
    root_diameter_m: f64,
    length_m: f64,
) -> f64 {
    let (d, l) = (root_diameter_m, length_m);
    let second_moment_m4 = PI * d.powi(4) / 64.0;
    let area_m2 = PI * d * d / 4.0;
    let lambda_over_l = fixity.bending_eigenvalue() / l;
    lambda_over_l * lambda_over_l * (youngs_modulus_pa * second_moment_m4 / (density_kg_m3 * area_m2)).sqrt()
}

/// Permissible speed by the vendors' compact form (THK eq 7): n = λ2 d_r / L² · 10⁷ with d_r, L
/// in mm, λ2 = [`EndFixity::vendor_speed_factor`], which includes the 80 % factor; steel only
/// [rpm] (`root_diameter_m`, `length_m` [m]).
pub fn permissible_speed_vendor_rpm(fixity: EndFixity, root_diameter_m: f64, length_m: f64) -> f64 {
    let (d_mm, l_mm) = (root_diameter_m * 1e3, length_m * 1e3);
    fixity.vendor_speed_factor() * d_mm / (l_mm * l_mm) * 1e7
}

/// Euler buckling load of the shaft, no safety factor: P = π² E I N / L², I = π d_r⁴ / 64,
/// N = [`EndFixity::buckling_coefficient`] [N].
pub fn euler_buckling_load_n(fixity: EndFixity, youngs_modulus_pa: f64, root_diameter_m: f64, length_m: f64) -> f64 {
    let second_moment_m4 = PI * root_diameter_m.powi(4) / 64.0;
    PI * PI * youngs_modulus_pa * second_moment_m4 * fixity.buckling_coefficient() / (length_m * length_m)
}

/// Permissible compressive load by the vendors' compact form (HSK, THK eq 5):
/// P = m d_r⁴ / L² · 10⁴ with d_r, L in mm and m = [`EndFixity::vendor_buckling_factor`], which
/// includes α = 0.5; steel only [N].
pub fn permissible_buckling_load_vendor_n(fixity: EndFixity, root_diameter_m: f64, length_m: f64) -> f64 {
    let (d_mm, l_mm) = (root_diameter_m * 1e3, length_m * 1e3);
    fixity.vendor_buckling_factor() * d_mm.powi(4) / (l_mm * l_mm) * 1e4
}

/// Speed limit of the ball return: n = DN / d0 with d0 in mm [rpm] (`dn_limit_mm_rpm` [mm·rpm],
/// `pitch_diameter_m` [m]).
pub fn dn_speed_limit_rpm(dn_limit_mm_rpm: f64, pitch_diameter_m: f64) -> f64 {
    dn_limit_mm_rpm / (pitch_diameter_m * 1e3)
}

/// Rated fatigue life: L10 = (C_a / (f_w F_m))³ · 10⁶ revolutions (ISO 3408-5) [rev]
/// (`dynamic_load_rating_n` C_a [N], `load_factor` f_w [-], `mean_load_n` F_m [N]).
pub fn l10_life_rev(dynamic_load_rating_n: f64, load_factor: f64, mean_load_n: f64) -> f64 {
    (dynamic_load_rating_n / (load_factor * mean_load_n)).powi(3) * 1e6
}

/// Life in hours at a mean speed: L_h = L10 / (60 n_m), n_m in rpm [h] (`l10_rev` [rev],
/// `mean_speed_rad_s` [rad/s]).
pub fn life_hours(l10_rev: f64, mean_speed_rad_s: f64) -> f64 {
    l10_rev / (60.0 * mean_speed_rad_s / RAD_S_PER_RPM)
}

/// One piece of a duty cycle with constant axial force and screw speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DutySegment {
    /// Axial force on the nut, either sign [N].
    pub axial_force_n: f64,
    /// Screw speed, either sign [rad/s].
    pub speed_rad_s: f64,
    /// Duration ≥ 0 [s].
    pub duration_s: f64,
}

fn validate_segments(segments: &[DutySegment]) -> Result<(), BallScrewError> {
    for (i, s) in segments.iter().enumerate() {
        if !s.axial_force_n.is_finite() {
            return Err(out_of_range(format!("segments[{i}].axial_force_n"), s.axial_force_n, "a finite force"));
        }
        if !s.speed_rad_s.is_finite() {
            return Err(out_of_range(format!("segments[{i}].speed_rad_s"), s.speed_rad_s, "a finite speed"));
        }
        if !(s.duration_s.is_finite() && s.duration_s >= 0.0) {
            return Err(out_of_range(format!("segments[{i}].duration_s"), s.duration_s, "a finite duration ≥ 0"));
        }
    }
    Ok(())
}

/// Cubic-mean load over a duty cycle, weighted by revolutions:
/// F_m = ∛(Σ |F_i|³ |n_i| t_i / Σ |n_i| t_i) [N]. Errors: a non-finite force or speed, a
/// negative duration, or no revolutions at all.
pub fn cubic_mean_load_n(segments: &[DutySegment]) -> Result<f64, BallScrewError> {
    validate_segments(segments)?;
    // revolutions of each segment (up to 2π): |n_i| t_i
    let (mut sum_f3_rev, mut sum_rev) = (0.0, 0.0);
    for s in segments {
        let rev = s.speed_rad_s.abs() * s.duration_s;
        sum_f3_rev += s.axial_force_n.abs().powi(3) * rev;
        sum_rev += rev;
    }
    if sum_rev <= 0.0 {
        return Err(BallScrewError::NoRevolutions);
    }
    Ok((sum_f3_rev / sum_rev).cbrt())
}

/// Time-mean screw speed over a duty cycle: n_m = Σ |n_i| t_i / Σ t_i [rad/s]. Errors as
/// [`cubic_mean_load_n`].
pub fn mean_speed_rad_s(segments: &[DutySegment]) -> Result<f64, BallScrewError> {
    validate_segments(segments)?;
    let time: f64 = segments.iter().map(|s| s.duration_s).sum();
    let angle: f64 = segments.iter().map(|s| s.speed_rad_s.abs() * s.duration_s).sum();
    if angle <= 0.0 || time <= 0.0 {
        return Err(BallScrewError::NoRevolutions);
    }
    Ok(angle / time)
}

/// What [`check`] needs besides the screw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScrewDuty<'a> {
    /// The duty cycle.
    pub segments: &'a [DutySegment],
    /// Load factor f_w ≥ 1 on the mean load (1-1.2 smooth, 1.2-1.5 normal, 1.5-3 with shocks) [-].
    pub load_factor: f64,
    /// Largest compressive force on the shaft; None: the largest |F_i| of the duty cycle, which
    /// is conservative (a shaft only ever in tension cannot buckle) [N].
    pub max_compressive_force_n: Option<f64>,
    /// Required life L_h; None: the life is computed, not checked [h].
    pub required_life_h: Option<f64>,
    /// Required static safety factor f_s ≥ 1 of C_0a over the largest |F_i| (1-2 normal loads,
    /// 2-3 with impacts) [-].
    pub required_static_safety: f64,
    /// Mass moved by the nut, for the reflected inertia [kg].
    pub moved_mass_kg: f64,
}

/// Which way a check's value must lie from its limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Sense {
    /// Passes when value ≤ limit (a speed, a load).
    AtMost,
    /// Passes when value ≥ limit (a life).
    AtLeast,
}

/// One check: a value against its limit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Check {
    /// What the duty asks for [`unit`](Self::unit).
    pub value: f64,
    /// What the screw allows [`unit`](Self::unit).
    pub limit: f64,
    /// Unit of value and limit ("rpm", "N", "mm·rpm", "h").
    pub unit: &'static str,
    /// Which side of the limit passes.
    pub sense: Sense,
    /// value ≤ limit ([`Sense::AtMost`]) or value ≥ limit ([`Sense::AtLeast`]).
    pub pass: bool,
    /// Relative distance from the limit on the passing side: (limit − value) / limit for
    /// [`Sense::AtMost`], (value − limit) / limit for [`Sense::AtLeast`]; ≥ 0 exactly when it
    /// passes [-].
    pub margin: f64,
}

impl Check {
    fn new(value: f64, limit: f64, unit: &'static str, sense: Sense) -> Check {
        let (pass, margin) = match sense {
            Sense::AtMost => (value <= limit, (limit - value) / limit),
            Sense::AtLeast => (value >= limit, (value - limit) / limit),
        };
        Check { value, limit, unit, sense, pass, margin }
    }
}

/// `1785.7143 rpm within the limit 3771.1517 rpm (margin 52.6 %): pass` — or `beyond`, `FAIL`.
impl std::fmt::Display for Check {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (rel, verdict) = if self.pass { ("within", "pass") } else { ("beyond", "FAIL") };
        write!(
            f,
            "{:.4} {unit} {rel} the limit {:.4} {unit} (margin {:.1} %): {verdict}",
            self.value,
            self.limit,
            100.0 * self.margin,
            unit = self.unit
        )
    }
}

/// A check that could not be made: the inputs it needs and lacks.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error, serde::Serialize)]
#[error("not checked: needs {}", .missing.join(", "))]
pub struct NotChecked {
    /// Names of the missing fields (`VendorData` or `ScrewDuty`).
    pub missing: Vec<&'static str>,
}

/// Every vendor check of a screw over a duty cycle, with the figures they rest on.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ScrewChecks {
    /// Largest |screw speed| over the duty cycle [rpm].
    pub max_speed_rpm: f64,
    /// Time-mean |screw speed| [rpm].
    pub mean_speed_rpm: f64,
    /// Cubic-mean axial load F_m [N].
    pub cubic_mean_load_n: f64,
    /// Compressive load the buckling check uses [N].
    pub max_compressive_force_n: f64,
    /// Critical (whirl) speed, Euler–Bernoulli, without the 80 % factor [rpm]; None without
    /// root diameter, length or end fixity.
    pub critical_speed_rpm: Option<f64>,
    /// L10 life [rev]; None without C_a.
    pub l10_rev: Option<f64>,
    /// L10 life at the mean speed [h]; None without C_a.
    pub life_h: Option<f64>,
    /// The moved mass reflected to the screw, m (p_h / 2π)² [kg·m²].
    pub reflected_load_inertia_kg_m2: f64,
    /// The shaft as a solid cylinder of diameter d0, the unsupported length and `density_kg_m3`
    /// [kg·m²]; None without the length.
    pub screw_inertia_kg_m2: Option<f64>,
    /// Max speed [rpm] ≤ 80 % of the Euler–Bernoulli critical speed.
    #[serde(serialize_with = "check_or_missing")]
    pub critical_speed: Result<Check, NotChecked>,
    /// Max compressive force [N] ≤ α · Euler buckling load, α = 0.5.
    #[serde(serialize_with = "check_or_missing")]
    pub buckling: Result<Check, NotChecked>,
    /// d0 · max speed [mm·rpm] ≤ DN limit.
    #[serde(serialize_with = "check_or_missing")]
    pub dn: Result<Check, NotChecked>,
    /// f_s · max |F| [N] ≤ C_0a.
    #[serde(serialize_with = "check_or_missing")]
    pub static_load: Result<Check, NotChecked>,
    /// L_h [h] ≥ required life.
    #[serde(serialize_with = "check_or_missing")]
    pub life: Result<Check, NotChecked>,
}

/// A check as itself, or one that could not be made as `{"not_checked": [missing fields]}`
/// (not Rust's `{"Ok": …}` / `{"Err": …}`).
fn check_or_missing<S: serde::Serializer>(c: &Result<Check, NotChecked>, s: S) -> Result<S::Ok, S::Error> {
    use serde::Serialize;
    #[derive(serde::Serialize)]
    struct Missing<'a> {
        not_checked: &'a [&'static str],
    }
    match c {
        Ok(check) => check.serialize(s),
        Err(e) => Missing { not_checked: &e.missing }.serialize(s),
    }
}

impl ScrewChecks {
    /// The five checks with their names, for reports.
    pub fn all(&self) -> [(&'static str, &Result<Check, NotChecked>); 5] {
        [
            ("critical speed", &self.critical_speed),
            ("buckling", &self.buckling),
            ("DN", &self.dn),
            ("static load", &self.static_load),
            ("life", &self.life),
        ]
    }

    /// True if no check that could be made failed.
    pub fn all_evaluated_pass(&self) -> bool {
        self.all().iter().all(|(_, c)| c.as_ref().map_or(true, |c| c.pass))
    }
}

fn missing(names: &[(&'static str, bool)]) -> NotChecked {
    NotChecked { missing: names.iter().filter(|(_, present)| !present).map(|(n, _)| *n).collect() }
}

/// Runs the vendor checks of `screw` over `duty`: critical speed (80 % of the Euler–Bernoulli
/// first bending mode), buckling (half the Euler load), DN, static load and L10 life, and the
/// reflected inertias. Checks whose data are missing come back as [`NotChecked`]. Errors: an
/// invalid duty (see [`cubic_mean_load_n`]; f_w or f_s below 1, a negative mass or force).
pub fn check(screw: &BallScrew, duty: &ScrewDuty) -> Result<ScrewChecks, BallScrewError> {
    if !(duty.load_factor.is_finite() && duty.load_factor >= 1.0) {
        return Err(out_of_range("load_factor", duty.load_factor, "a finite factor ≥ 1"));
    }
    if !(duty.required_static_safety.is_finite() && duty.required_static_safety >= 1.0) {
        return Err(out_of_range("required_static_safety", duty.required_static_safety, "a finite factor ≥ 1"));
    }
    if !(duty.moved_mass_kg.is_finite() && duty.moved_mass_kg >= 0.0) {
        return Err(out_of_range("moved_mass_kg", duty.moved_mass_kg, "a finite mass ≥ 0"));
    }
    if let Some(f) = duty.max_compressive_force_n
        && !(f.is_finite() && f >= 0.0)
    {
        return Err(out_of_range("max_compressive_force_n", f, "a finite force ≥ 0"));
    }
    positive_opt("required_life_h", duty.required_life_h)?;
    let f_m = cubic_mean_load_n(duty.segments)?;
    let n_mean = mean_speed_rad_s(duty.segments)?;
    let n_max = duty.segments.iter().map(|s| s.speed_rad_s.abs()).fold(0.0, f64::max);
    let f_max = duty.segments.iter().map(|s| s.axial_force_n.abs()).fold(0.0, f64::max);
    let f_compressive = duty.max_compressive_force_n.unwrap_or(f_max);
    let (g, v) = (screw.geometry(), screw.vendor());
    let n_max_rpm = n_max / RAD_S_PER_RPM;

    // critical speed: n_max ≤ 0.8 ω1, ω1 = (λ1/L)² √(E I / (ρ A))
    let shaft = match (v.root_diameter_m, v.unsupported_length_m, v.end_fixity) {
        (Some(d_r), Some(l), Some(fix)) => Ok((d_r, l, fix)),
        (d_r, l, fix) => Err(missing(&[
            ("root_diameter_m", d_r.is_some()),
            ("unsupported_length_m", l.is_some()),
            ("end_fixity", fix.is_some()),
        ])),
    };
    let (critical_speed_rpm, critical_speed) = match &shaft {
        Ok((d_r, l, fix)) => {
            let n_c = critical_speed_rad_s(*fix, v.youngs_modulus_pa, v.density_kg_m3, *d_r, *l) / RAD_S_PER_RPM;
            (Some(n_c), Ok(Check::new(n_max_rpm, PERMISSIBLE_SPEED_FACTOR * n_c, "rpm", Sense::AtMost)))
        }
        Err(e) => (None, Err(e.clone())),
    };

    // buckling: F_compressive ≤ α π² E I N / L²
    let buckling = shaft.clone().map(|(d_r, l, fix)| {
        let limit = BUCKLING_SAFETY_FACTOR * euler_buckling_load_n(fix, v.youngs_modulus_pa, d_r, l);
        Check::new(f_compressive, limit, "N", Sense::AtMost)
    });

    // DN: d0 [mm] · n_max [rpm] ≤ DN limit
    let dn = v
        .dn_limit_mm_rpm
        .map(|dn| Check::new(g.pitch_diameter_m * 1e3 * n_max_rpm, dn, "mm·rpm", Sense::AtMost))
        .ok_or_else(|| missing(&[("dn_limit_mm_rpm", false)]));

    // static: f_s · max |F| ≤ C_0a
    let static_load = v
        .static_load_rating_n
        .map(|c0| Check::new(duty.required_static_safety * f_max, c0, "N", Sense::AtMost))
        .ok_or_else(|| missing(&[("static_load_rating_n", false)]));

    // life: L10 = (C_a / (f_w F_m))³ 10⁶ rev, L_h = L10 / (60 n_m) ≥ required
    let l10_rev = v.dynamic_load_rating_n.map(|c_a| l10_life_rev(c_a, duty.load_factor, f_m));
    let life_h = l10_rev.map(|l10| life_hours(l10, n_mean));
    let life = match (life_h, duty.required_life_h) {
        (Some(l_h), Some(req)) => Ok(Check::new(l_h, req, "h", Sense::AtLeast)),
        (l_h, req) => Err(missing(&[("dynamic_load_rating_n", l_h.is_some()), ("required_life_h", req.is_some())])),
    };

    Ok(ScrewChecks {
        max_speed_rpm: n_max_rpm,
        mean_speed_rpm: n_mean / RAD_S_PER_RPM,
        cubic_mean_load_n: f_m,
        max_compressive_force_n: f_compressive,
        critical_speed_rpm,
        l10_rev,
        life_h,
        reflected_load_inertia_kg_m2: screw.reflected_load_inertia_kg_m2(duty.moved_mass_kg),
        screw_inertia_kg_m2: v
            .unsupported_length_m
            .map(|l| screw_inertia_kg_m2(v.density_kg_m3, l, g.pitch_diameter_m)),
        critical_speed,
        buckling,
        dn,
        static_load,
        life,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::papers::seed000::table1::{self as paper000, INPUTS, PRINTED, Weights};

    /// Two algebraically identical routes to one number: each is < 20 roundings of ≤ ½ ulp
    /// (1.1e-16) plus libm's tan/atan (≤ 1 ulp), so they agree to a few 1e-15; 1e-12 leaves three
    /// orders of margin and is still seven orders below the smallest physical difference a
    /// wrong formula would make (dropping ρ changes the torque by 4 %, 9550 for 60 000/2π by
    /// 7.4e-5).
    const TOL_SAME: f64 = 1e-12;
    /// The paper's 9550 against the exact 60 000/(2π) = 9549.297: 7.4e-5 relative.
    const TOL_9550: f64 = 1e-4;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    fn seed_geometry() -> ScrewGeometry {
        INPUTS.geometry(0.95)
    }

    fn seed_screw() -> BallScrew {
        BallScrew::new(seed_geometry(), VendorData::default()).unwrap()
    }

    /// A spread of screws: seed 000's, a fine-lead and a steep-lead one, high friction.
    fn screws() -> Vec<BallScrew> {
        let g = seed_geometry();
        [
            g,
            ScrewGeometry { lead_m: 0.002, pitch_diameter_m: 0.012, ball_diameter_m: 0.002, ..g },
            ScrewGeometry { lead_m: 0.04, pitch_diameter_m: 0.02, contact_angle_rad: 45f64.to_radians(), ..g },
            ScrewGeometry { rolling_friction_m: 2e-4, bearing_efficiency: 0.9, ..g },
        ]
        .into_iter()
        .map(|g| BallScrew::new(g, VendorData::default()).unwrap())
        .collect()
    }

    // ---- eq 25, 31 and the efficiencies ----

    /// Eq 25 and the vendors' T = F p_h / (2π η), η = tan φ / tan(φ + ρ), are one formula:
    /// F p_h tan(φ+ρ) / (2π tan φ) = F d0 tan(φ+ρ) / 2 because tan φ = p_h / (π d0).
    #[test]
    fn eq25_torque_equals_the_vendor_form() {
        for s in screws() {
            for f in [1.0, 199.588, 1835.0, -500.0] {
                let t = s.screw_torque_nm(f);
                assert!(rel(t, s.screw_torque_vendor_nm(f)) < TOL_SAME, "{s:?} F = {f}");
                // torque · 2π = F · lead / η
                assert!(rel(t * 2.0 * PI, f * s.geometry().lead_m / s.forward_efficiency()) < TOL_SAME);
            }
        }
    }

    #[test]
    fn eq25_and_its_inverse_round_trip() {
        for s in screws() {
            for m_s in [0.01, 1.93, 30.0] {
                assert!(rel(s.screw_torque_nm(s.axial_force_n(m_s)), m_s) < TOL_SAME);
            }
            // motor side (eq 27): M_m = M_s / η_r, and back
            assert!(rel(s.axial_force_from_motor_torque_n(s.motor_torque_nm(1000.0)), 1000.0) < TOL_SAME);
        }
    }

    /// k = 0: ρ = 0 and η = tan φ / tan φ = 1. Small k: η = 1 − 2ρ / sin 2φ + O(ρ²)
    /// (d/dρ tan φ / tan(φ+ρ) = −1 / (sin φ cos φ) at ρ = 0); at k = 1e-9 m, ρ = 3.6e-7 rad, so the
    /// O(ρ²) term is 1e-6 of the linear one, and 1e-5 relative is safe.
    #[test]
    fn no_rolling_friction_means_efficiency_one() {
        let g = seed_geometry();
        let ideal = BallScrew::new(ScrewGeometry { rolling_friction_m: 0.0, ..g }, VendorData::default()).unwrap();
        assert_eq!(ideal.friction_angle_rad(), 0.0);
        assert!((ideal.forward_efficiency() - 1.0).abs() < TOL_SAME);
        assert!((ideal.back_drive_efficiency() - 1.0).abs() < TOL_SAME);
        let small = BallScrew::new(ScrewGeometry { rolling_friction_m: 1e-9, ..g }, VendorData::default()).unwrap();
        let (phi, rho) = (small.helix_angle_rad(), small.friction_angle_rad());
        assert!(rel(1.0 - small.forward_efficiency(), 2.0 * rho / (2.0 * phi).sin()) < 1e-5);
        // efficiency falls as k grows
        let mut last = 1.0;
        for k in [1e-6, 1e-5, 1e-4, 1e-3] {
            let e = BallScrew::new(ScrewGeometry { rolling_friction_m: k, ..g }, VendorData::default())
                .unwrap()
                .forward_efficiency();
            assert!(e < last && e > 0.0, "k = {k}: η = {e}");
            last = e;
        }
    }

    /// Back-driving: η' = tan(φ − ρ) / tan φ < η for ρ > 0, and 0 once φ ≤ ρ (self-locking).
    #[test]
    fn back_drive_efficiency_and_self_locking() {
        let s = seed_screw();
        assert!(s.is_back_drivable());
        let (phi, rho) = (s.helix_angle_rad(), s.friction_angle_rad());
        assert!(rel(s.back_drive_efficiency(), (phi - rho).tan() / phi.tan()) < TOL_SAME);
        assert!(s.back_drive_efficiency() < s.forward_efficiency());
        // ρ > φ: k / (d_b sin β) > tan φ = 0.0849 needs k > 2.3e-4 m on this screw
        let g = ScrewGeometry { rolling_friction_m: 5e-4, ..seed_geometry() };
        let locked = BallScrew::new(g, VendorData::default()).unwrap();
        assert!(!locked.is_back_drivable());
        assert_eq!(locked.back_drive_efficiency(), 0.0);
        assert!(locked.forward_efficiency() > 0.0 && locked.forward_efficiency() < 0.5);
    }

    /// Eq 28 in kW and rpm with 191·10² = 2 · 9550 against the SI route F = 2 η_r P / (ω d0 tan)
    /// with P = T ω: equal up to 9550 vs 60 000/2π.
    #[test]
    fn eq28_in_paper_units_matches_the_si_route() {
        for s in screws() {
            let (p_kw, n_rpm) = (1.3, 3000.0);
            let torque = torque_nm_from_kw_rpm(p_kw, n_rpm);
            // P = T ω, exactly with the exact constant
            assert!(rel(torque * n_rpm * RAD_S_PER_RPM, p_kw * 1e3) < TOL_SAME);
            let si = s.axial_force_from_motor_torque_n(torque);
            assert!(rel(s.axial_force_from_motor_kw_rpm_n(p_kw, n_rpm), si) < TOL_9550);
            // eq 32 (derived) is eq 28 solved for P_m / n_m
            let ratio = paper000::power_speed_ratio_kw_min_per_rev(&s, si);
            assert!(rel(s.axial_force_from_motor_kw_rpm_n(ratio * n_rpm, n_rpm), si) < TOL_SAME);
            assert!(rel(s.power_speed_ratio_kw_min_per_rev(si), kw_min_per_rev_from_torque_nm(torque)) < TOL_SAME);
        }
        assert!(rel(PAPER_NM_PER_KW_PER_RPM, NM_PER_KW_PER_RPM) < TOL_9550);
    }

    #[test]
    fn eq24_eq27_eq30_and_the_nut_speed() {
        let s = seed_screw();
        assert_eq!(s.screw_power_w(1000.0), 950.0);
        assert_eq!(net_axial_force_n(100.0, 32.0), 68.0);
        assert!(rel(guide_friction_n(10.0, 9.8, 0.02), 1.96) < TOL_SAME);
        // one revolution per second moves the nut by one lead per second
        assert!(rel(s.linear_speed_m_s(2.0 * PI), 0.008) < TOL_SAME);
        assert!(rel(s.screw_speed_rad_s(s.linear_speed_m_s(123.0)), 123.0) < TOL_SAME);
    }

    // ---- validation ----

    fn error_for(g: ScrewGeometry, v: VendorData) -> BallScrewError {
        BallScrew::new(g, v).unwrap_err()
    }

    fn field_of(e: &BallScrewError) -> &str {
        match e {
            BallScrewError::OutOfRange { field, .. } => field,
            other => panic!("expected OutOfRange, got {other:?}"),
        }
    }

    #[test]
    fn invalid_geometry_names_the_field_and_value() {
        let g = seed_geometry();
        let v = VendorData::default();
        let cases: [(ScrewGeometry, &str); 10] = [
            (ScrewGeometry { lead_m: 0.0, ..g }, "lead_m"),
            (ScrewGeometry { lead_m: -0.008, ..g }, "lead_m"),
            (ScrewGeometry { pitch_diameter_m: f64::NAN, ..g }, "pitch_diameter_m"),
            (ScrewGeometry { ball_diameter_m: 0.03, ..g }, "ball_diameter_m"),
            (ScrewGeometry { contact_angle_rad: 0.0, ..g }, "contact_angle_rad"),
            (ScrewGeometry { contact_angle_rad: PI / 2.0, ..g }, "contact_angle_rad"),
            (ScrewGeometry { rolling_friction_m: -1e-6, ..g }, "rolling_friction_m"),
            (ScrewGeometry { bearing_efficiency: 0.0, ..g }, "bearing_efficiency"),
            (ScrewGeometry { bearing_efficiency: 1.01, ..g }, "bearing_efficiency"),
            (ScrewGeometry { bearing_efficiency: f64::NAN, ..g }, "bearing_efficiency"),
        ];
        for (geometry, field) in cases {
            let e = error_for(geometry, v);
            assert_eq!(field_of(&e), field);
        }
        let msg = error_for(ScrewGeometry { contact_angle_rad: 2.0, ..g }, v).to_string();
        assert_eq!(msg, "`contact_angle_rad` = 2: expected an angle in (0, π/2) rad, i.e. (0°, 90°)");
        let msg = error_for(ScrewGeometry { lead_m: -0.008, ..g }, v).to_string();
        assert_eq!(msg, "`lead_m` = -0.008: expected a finite number > 0");
    }

    #[test]
    fn invalid_vendor_data_names_the_field() {
        let g = seed_geometry();
        let d = VendorData::default();
        let cases: [(VendorData, &str); 7] = [
            (VendorData { root_diameter_m: Some(0.031), ..d }, "root_diameter_m"),
            (VendorData { unsupported_length_m: Some(0.0), ..d }, "unsupported_length_m"),
            (VendorData { dynamic_load_rating_n: Some(-1.0), ..d }, "dynamic_load_rating_n"),
            (VendorData { static_load_rating_n: Some(f64::INFINITY), ..d }, "static_load_rating_n"),
            (VendorData { youngs_modulus_pa: 0.0, ..d }, "youngs_modulus_pa"),
            (VendorData { density_kg_m3: -7850.0, ..d }, "density_kg_m3"),
            (VendorData { dn_limit_mm_rpm: Some(0.0), ..d }, "dn_limit_mm_rpm"),
        ];
        for (vendor, field) in cases {
            assert_eq!(field_of(&error_for(g, vendor)), field);
        }
    }

    /// φ + ρ ≥ 90°: a lead of 10 d0 gives φ = 72.6°, k = d_b gives ρ = atan(1 / sin 30°) = 63.4°.
    #[test]
    fn a_screw_that_cannot_drive_its_nut_is_rejected() {
        let g = ScrewGeometry { lead_m: 0.3, rolling_friction_m: 0.0055, ..seed_geometry() };
        let e = error_for(g, VendorData::default());
        assert!(matches!(e, BallScrewError::CannotDrive { .. }), "{e:?}");
        assert!(e.to_string().contains("72.5"), "{e}");
    }

    // ---- critical speed ----

    /// The four λ1 are the first roots of their beams' characteristic equations: residuals
    /// relative to the size of the terms (cosh x ≤ 57), to 1e-13 (16-digit constants).
    #[test]
    fn bending_eigenvalues_solve_their_characteristic_equations() {
        let x = EndFixity::FixedFree.bending_eigenvalue();
        assert!((x.cos() * x.cosh() + 1.0).abs() / x.cosh() < 1e-13);
        let x = EndFixity::FixedSupported.bending_eigenvalue();
        assert!((x.tan() - x.tanh()).abs() < 1e-13);
        let x = EndFixity::FixedFixed.bending_eigenvalue();
        assert!((x.cos() * x.cosh() - 1.0).abs() / x.cosh() < 1e-13);
        assert!(EndFixity::SupportedSupported.bending_eigenvalue().sin().abs() < 1e-15);
    }

    /// Fixed-fixed over fixed-free is the ratio of λ1²: textbooks print 22.4 and 3.52 (Blevins);
    /// their 3-digit rounding (±0.05 / 22.4, ±0.005 / 3.52) allows 0.37 %.
    #[test]
    fn fixed_fixed_over_fixed_free_is_the_ratio_of_eigenvalues() {
        let w = |f| critical_speed_rad_s(f, STEEL_YOUNGS_MODULUS_PA, STEEL_DENSITY_KG_M3, 0.025, 1.2);
        let ratio = w(EndFixity::FixedFixed) / w(EndFixity::FixedFree);
        assert!(rel(ratio, 22.4 / 3.52) < 0.0037, "{ratio}");
        let l = |f: EndFixity| f.bending_eigenvalue().powi(2);
        assert!(rel(ratio, l(EndFixity::FixedFixed) / l(EndFixity::FixedFree)) < TOL_SAME);
    }

    /// ω ∝ d / L² (√(I / A) = d / 4), and the supported-supported beam's closed form
    /// ω = (π / L)² √(E I / (ρ A)) at d = 20 mm, L = 1 m: (π²) · 0.005 · √(206e9 / 7850) = 252.8 rad/s.
    #[test]
    fn critical_speed_scales_as_diameter_over_length_squared() {
        let (e, rho) = (STEEL_YOUNGS_MODULUS_PA, STEEL_DENSITY_KG_M3);
        let base = critical_speed_rad_s(EndFixity::SupportedSupported, e, rho, 0.02, 1.0);
        assert!(rel(base, PI * PI * 0.005 * (e / rho).sqrt()) < TOL_SAME);
        assert!(rel(critical_speed_rad_s(EndFixity::SupportedSupported, e, rho, 0.04, 1.0), 2.0 * base) < TOL_SAME);
        assert!(rel(critical_speed_rad_s(EndFixity::SupportedSupported, e, rho, 0.02, 2.0), base / 4.0) < TOL_SAME);
    }

    /// THK eq 7's λ2 (3.4, 9.7, 15.1, 21.9) is 0.8 × the Euler–Bernoulli speed for steel
    /// (E = 206 GPa, ρ = 7850 kg/m³): they agree within half a unit in λ2's last printed digit
    /// (1.5 %, 0.52 %, 0.33 %, 0.23 %); the computed 0.8·λ2 are 3.440, 9.656, 15.085, 21.889.
    /// So the vendor form is already the permissible speed: applying 80 % to it again would
    /// count the margin twice.
    #[test]
    fn vendor_permissible_speed_is_80_percent_of_the_euler_bernoulli_critical_speed() {
        let (d_r, l) = (0.0252, 0.9);
        for f in EndFixity::ALL {
            let euler = critical_speed_rad_s(f, STEEL_YOUNGS_MODULUS_PA, STEEL_DENSITY_KG_M3, d_r, l) / RAD_S_PER_RPM;
            let vendor = permissible_speed_vendor_rpm(f, d_r, l);
            let rounding = 0.05 / f.vendor_speed_factor();
            let r = rel(vendor, PERMISSIBLE_SPEED_FACTOR * euler);
            assert!(r < rounding, "{}: vendor {vendor:.1} rpm, 0.8 Euler {:.1} rpm", f.name(), 0.8 * euler);
            // and not the full critical speed: the vendor constants are 20 % below it
            assert!(rel(vendor, euler) > 0.18, "{}", f.name());
        }
    }

    // ---- buckling ----

    /// The compact m d_r⁴ / L² · 10⁴ [N; mm] with m = 1.3, 5.1, 10.2, 20.3 is α π² E (π/64) N
    /// with α = 0.5 and E = 210 GPa (HSK prints 2.1·10⁴ kgf/mm²), to half a unit in m's last
    /// digit (the computed m are 1.272, 5.087, 10.174, 20.348).
    #[test]
    fn vendor_buckling_load_is_half_the_euler_load() {
        let (d_r, l) = (0.0252, 0.9);
        for f in EndFixity::ALL {
            let euler = BUCKLING_SAFETY_FACTOR * euler_buckling_load_n(f, 210e9, d_r, l);
            let vendor = permissible_buckling_load_vendor_n(f, d_r, l);
            assert!(rel(vendor, euler) < 0.05 / f.vendor_buckling_factor(), "{}: {vendor} vs {euler}", f.name());
        }
        // Euler by hand: pinned-pinned, d = 20 mm, L = 1 m, E = 206 GPa:
        // π² E π d⁴ / (64 L²) = 31.0063 · 206e9 · 1.6e-7 / 64 = 15.968 kN
        let p = euler_buckling_load_n(EndFixity::SupportedSupported, 206e9, 0.02, 1.0);
        assert!(rel(p, PI.powi(3) * 206e9 * 0.02f64.powi(4) / 64.0) < TOL_SAME);
        assert!((p - 15_968.2).abs() < 0.5, "{p}");
    }

    // ---- DN, life, inertia ----

    #[test]
    fn dn_limit_is_dn_over_the_pitch_diameter_in_mm() {
        assert!(rel(dn_speed_limit_rpm(70_000.0, 0.03), 70_000.0 / 30.0) < TOL_SAME);
    }

    fn segment(axial_force_n: f64, speed_rpm: f64, duration_s: f64) -> DutySegment {
        DutySegment { axial_force_n, speed_rad_s: speed_rpm * RAD_S_PER_RPM, duration_s }
    }

    /// L10 = 10⁶ rev when f_w F_m = C_a; a constant load is its own cubic mean; equal
    /// revolutions at F1, F2 give ∛((F1³ + F2³) / 2); a dwell (n = 0) adds time, not load.
    #[test]
    fn l10_life_and_the_cubic_mean_load() {
        assert!(rel(l10_life_rev(12_000.0, 1.2, 10_000.0), 1e6) < TOL_SAME);
        assert!(rel(l10_life_rev(12_000.0, 1.0, 6_000.0), 8e6) < TOL_SAME);
        assert!(rel(cubic_mean_load_n(&[segment(-700.0, 1500.0, 2.0)]).unwrap(), 700.0) < TOL_SAME);
        let two = [segment(1000.0, 1000.0, 1.0), segment(-2000.0, 500.0, 2.0), segment(5000.0, 0.0, 3.0)];
        let expected = ((1000f64.powi(3) + 2000f64.powi(3)) / 2.0).cbrt();
        assert!(rel(cubic_mean_load_n(&two).unwrap(), expected) < TOL_SAME);
        // mean speed: 1000 rpm · 1 s + 500 rpm · 2 s over 6 s = 333.3 rpm
        assert!(rel(mean_speed_rad_s(&two).unwrap() / RAD_S_PER_RPM, 2000.0 / 6.0) < TOL_SAME);
        // 10⁶ rev at 100 rpm take 10⁴ min = 166.7 h
        assert!(rel(life_hours(1e6, 100.0 * RAD_S_PER_RPM), 1e4 / 60.0) < TOL_SAME);
        assert_eq!(cubic_mean_load_n(&[segment(100.0, 0.0, 1.0)]), Err(BallScrewError::NoRevolutions));
        assert_eq!(cubic_mean_load_n(&[]), Err(BallScrewError::NoRevolutions));
        let e = cubic_mean_load_n(&[segment(1.0, 1.0, 1.0), segment(1.0, 1.0, -1.0)]).unwrap_err();
        assert_eq!(e.to_string(), "`segments[1].duration_s` = -1: expected a finite duration ≥ 0");
    }

    /// Reflected inertia from kinetic energy: ½ m v² = ½ J ω² with v = p_h ω / 2π; the shaft
    /// is ½ m r² of a cylinder of mass ρ π d² L / 4.
    #[test]
    fn reflected_and_screw_inertia() {
        let s = seed_screw();
        let (m, w) = (166.88, 314.0);
        let v = s.linear_speed_m_s(w);
        assert!(rel(s.reflected_load_inertia_kg_m2(m) * w * w, m * v * v) < TOL_SAME);
        let (rho, l, d) = (7850.0, 0.8, 0.03);
        let mass = rho * PI * d * d / 4.0 * l;
        assert!(rel(screw_inertia_kg_m2(rho, l, d), 0.5 * mass * (d / 2.0).powi(2)) < TOL_SAME);
    }

    // ---- check ----

    fn catalogue_screw() -> BallScrew {
        // a 32 mm, 8 mm lead screw of 1 m between fixed-supported bearings (catalogue-like data)
        let vendor = VendorData {
            root_diameter_m: Some(0.0252),
            unsupported_length_m: Some(1.0),
            end_fixity: Some(EndFixity::FixedSupported),
            dynamic_load_rating_n: Some(20_000.0),
            static_load_rating_n: Some(40_000.0),
            dn_limit_mm_rpm: Some(70_000.0),
            ..VendorData::default()
        };
        let g = ScrewGeometry { pitch_diameter_m: 0.0325, ..seed_geometry() };
        BallScrew::new(g, vendor).unwrap()
    }

    #[test]
    fn check_reports_value_limit_pass_and_margin() {
        let s = catalogue_screw();
        let segments = [segment(2000.0, 1500.0, 1.0), segment(-500.0, -1500.0, 1.0), segment(0.0, 0.0, 2.0)];
        let duty = ScrewDuty {
            segments: &segments,
            load_factor: 1.2,
            max_compressive_force_n: None,
            required_life_h: Some(10_000.0),
            required_static_safety: 2.0,
            moved_mass_kg: 166.88,
        };
        let c = check(&s, &duty).unwrap();
        assert!(rel(c.max_speed_rpm, 1500.0) < TOL_SAME);
        let crit = c.critical_speed.as_ref().unwrap();
        assert!(crit.pass && rel(crit.limit, 0.8 * c.critical_speed_rpm.unwrap()) < TOL_SAME);
        assert!(rel(crit.margin, 1.0 - 1500.0 / crit.limit) < TOL_SAME);
        // the vendor form gives the same limit to λ2's rounding (0.33 % for fixed-supported)
        assert!(rel(crit.limit, permissible_speed_vendor_rpm(EndFixity::FixedSupported, 0.0252, 1.0)) < 0.0033);
        let dn = c.dn.as_ref().unwrap();
        assert!(dn.pass && rel(dn.value, 32.5 * 1500.0) < TOL_SAME);
        assert_eq!(c.static_load.as_ref().unwrap().value, 4000.0);
        let buckling = c.buckling.as_ref().unwrap();
        assert!(buckling.pass && buckling.value == 2000.0 && buckling.sense == Sense::AtMost);
        let life = c.life.as_ref().unwrap();
        assert!(life.sense == Sense::AtLeast && rel(life.margin, life.value / 10_000.0 - 1.0) < TOL_SAME);
        assert!(rel(c.life_h.unwrap(), c.l10_rev.unwrap() / (60.0 * 750.0)) < TOL_SAME);
        assert!(c.all_evaluated_pass());
        assert!(c.screw_inertia_kg_m2.unwrap() > 0.0);

        // too fast: the speed checks fail with a negative margin
        let fast = [segment(2000.0, 6000.0, 1.0)];
        let c = check(&s, &ScrewDuty { segments: &fast, ..duty }).unwrap();
        let dn = c.dn.unwrap();
        assert!(!dn.pass && dn.margin < 0.0);
        assert!(!c.critical_speed.unwrap().pass);
    }

    #[test]
    fn check_names_the_missing_data() {
        let segments = [segment(1000.0, 1000.0, 1.0)];
        let duty = ScrewDuty {
            segments: &segments,
            load_factor: 1.0,
            max_compressive_force_n: Some(0.0),
            required_life_h: None,
            required_static_safety: 1.5,
            moved_mass_kg: 10.0,
        };
        let vendor = VendorData { unsupported_length_m: Some(1.0), ..VendorData::default() };
        let s = BallScrew::new(seed_geometry(), vendor).unwrap();
        let c = check(&s, &duty).unwrap();
        let e = c.critical_speed.clone().unwrap_err();
        assert_eq!(e.missing, vec!["root_diameter_m", "end_fixity"]);
        assert_eq!(e.to_string(), "not checked: needs root_diameter_m, end_fixity");
        assert_eq!(c.life.clone().unwrap_err().missing, vec!["dynamic_load_rating_n", "required_life_h"]);
        assert!(c.dn.is_err() && c.static_load.is_err() && c.buckling.is_err());
        assert!(c.all_evaluated_pass());
        assert!(c.l10_rev.is_none() && c.critical_speed_rpm.is_none());

        let e = check(&s, &ScrewDuty { load_factor: 0.9, ..duty }).unwrap_err();
        assert_eq!(field_of(&e), "load_factor");
    }

    // ---- seed 000, Table 1 ----

    /// Half a unit in the last printed digit.
    fn agrees_at_printed_precision(computed: f64, printed: f64, decimals: i32) -> bool {
        (computed - printed).abs() <= 0.5 * 10f64.powi(-decimals)
    }

    /// Table 1's F_f = 32.708 N: eq 30 with Σ m = 166.88 kg, g = 9.8 m/s², μ = 0.02.
    #[test]
    fn table1_friction_force_from_eq30() {
        let f = INPUTS.guide_friction_n();
        assert!(agrees_at_printed_precision(f, PRINTED.friction_force_n, 3), "{f}");
    }

    /// Table 1's φ = 4.852°: eq 31 with p_h = 8 mm, d0 = 30 mm.
    #[test]
    fn table1_dwell_angle_from_eq31() {
        let phi = seed_screw().helix_angle_rad().to_degrees();
        assert!(agrees_at_printed_precision(phi, PRINTED.dwell_angle_deg, 3), "{phi}");
    }

    /// Table 1's M_m = 1.93 N·m follows from its P_m / n_m by eq 26 (9550 · 2.02275e-4 = 1.9317),
    /// with either constant.
    #[test]
    fn table1_moment_follows_from_its_ratio() {
        let imp = paper000::implications(&INPUTS, &[0.95], &[0.0]).unwrap();
        assert!(agrees_at_printed_precision(imp.moment_from_printed_ratio_nm, PRINTED.driving_moment_nm, 2));
        assert!(agrees_at_printed_precision(imp.moment_from_printed_ratio_exact_nm, PRINTED.driving_moment_nm, 2));
        assert!((imp.moment_from_printed_ratio_nm - 1.9317).abs() < 5e-5);
    }

    /// Table 1's P_m / n_m is not what eqs 29 and 32 give for any plausible v̇1 and η_r: with the
    /// weights (eq 29 as printed) they give 24-40 % more than printed, without them (a horizontal
    /// axis) 6.6-8.5 times less; the F_sb / η_r it needs (1454 N) would take η_r > 1 with the
    /// weights, η_r < 0.14 without, or |v̇1| of tens of m/s (the robot is meant for 1.5 m/s).
    #[test]
    fn table1_ratio_is_not_reproduced_by_eqs_29_and_32() {
        let etas = [0.9, 0.95, 0.98];
        let speeds = [0.0, 0.5, 1.5];
        let imp = paper000::implications(&INPUTS, &etas, &speeds).unwrap();
        assert_eq!(imp.evaluations.len(), 2 * etas.len() * speeds.len());
        for e in &imp.evaluations {
            match e.weights {
                Weights::Included => assert!(e.ratio_to_printed > 1.2 && e.ratio_to_printed < 1.45, "{e:?}"),
                Weights::Excluded => assert!(e.ratio_to_printed > 0.1 && e.ratio_to_printed < 0.16, "{e:?}"),
            }
            // M_m = 9550 · P_m / n_m is eq 25 solved for the motor torque
            let s = BallScrew::new(INPUTS.geometry(e.bearing_efficiency), VendorData::default()).unwrap();
            assert!(rel(e.driving_moment_nm, s.motor_torque_nm(e.screw_force_n)) < TOL_SAME);
        }
        assert!((imp.implied_force_over_efficiency_n - 1454.4).abs() < 0.05, "{}", imp.implied_force_over_efficiency_n);
        for i in &imp.implied_efficiency {
            match i.weights {
                Weights::Included => assert!(i.bearing_efficiency > 1.2, "{i:?}"),
                Weights::Excluded => assert!(i.bearing_efficiency < 0.14, "{i:?}"),
            }
        }
        for i in &imp.implied_base_speed {
            let v = i.base_speed_m_s.unwrap();
            assert!(v.abs() > 15.0, "{i:?}");
            // and that v̇1 does reproduce the printed ratio
            let s = BallScrew::new(INPUTS.geometry(i.bearing_efficiency), VendorData::default()).unwrap();
            let ratio = paper000::power_speed_ratio_kw_min_per_rev(&s, INPUTS.screw_force_n(v, i.weights));
            assert!(rel(ratio, PRINTED.power_speed_ratio_kw_min_per_rev) < TOL_SAME);
        }
        assert!(agrees_at_printed_precision(imp.friction_force_n, PRINTED.friction_force_n, 3));
        assert!(agrees_at_printed_precision(imp.dwell_angle_deg, PRINTED.dwell_angle_deg, 3));
    }

    /// Eq 29's LHS is eq 23's first row: at v̇1 = 0.5 m/s it is 166.88 − 6.081 − 3.307 N (the
    /// numbers of docs/errata.md E000-1 without the weights).
    #[test]
    fn eq29_lhs_at_the_report_operating_point() {
        let by_hand = 166.88 - 43.0 * 0.5 * 0.4 * (PI / 4.0).sin() - 43.0 * 0.29 * 0.5 * 0.75 * (PI / 4.0).cos();
        assert!(rel(INPUTS.eq29_lhs_n(0.5), by_hand) < TOL_SAME);
        let weights = 166.88 * 9.8;
        assert!(rel(INPUTS.screw_force_n(0.5, Weights::Included), by_hand + weights + 32.70848) < TOL_SAME);
        assert!(rel(INPUTS.screw_force_n(0.5, Weights::Excluded), by_hand + 32.70848) < TOL_SAME);
        // eq 23 is written a second time, apart from this module, for the report's comparison
        // (papers::seed000::eq23, from the shipped model's masses and l3): its first row less
        // the weights is this left-hand side at the model's operating point
        let c = crate::input::builtin::trttr_demining();
        let point = c.operating_point.clone().expect("shipped with one");
        let weights = c.modules.iter().map(|m| m.body.mass_kg).sum::<f64>() * crate::papers::seed000::PAPER_G;
        let row = crate::papers::seed000::eq23(&c, &point)[0] - weights;
        assert!(rel(row, INPUTS.eq29_lhs_n(point.qd[0])) < TOL_SAME, "{row} vs {}", INPUTS.eq29_lhs_n(point.qd[0]));
    }

    #[test]
    fn implications_reject_bad_inputs() {
        let e = paper000::implications(&INPUTS, &[1.2], &[0.0]).unwrap_err();
        assert_eq!(field_of(&e), "bearing_efficiency");
        let e = paper000::implications(&INPUTS, &[0.9], &[f64::NAN]).unwrap_err();
        assert_eq!(field_of(&e), "base_speeds_m_s[0]");
    }
}
