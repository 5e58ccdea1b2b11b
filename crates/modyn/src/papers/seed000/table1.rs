//! Seed 000's numbers: the printed inputs of section 4, Table 1 as printed, eq 29 and eq 32 in
//! the paper's units, and [`implications`], which works out what the
//! printed P_m / n_m implies about the values the paper leaves out (v̇1, η_r).

use crate::model::ChainState;
use crate::sizing::ball_screw::{
    BallScrew, BallScrewError, PAPER_NM_PER_KW_PER_RPM, ScrewGeometry, VendorData, guide_friction_n, out_of_range,
};

/// Section 4's printed inputs for the MTB SIL module.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// m1 … m5 [kg].
    pub masses_kg: [f64; 5],
    /// l3 [m].
    pub l3_m: f64,
    /// q1 [rad].
    pub q1_rad: f64,
    /// v2 [m].
    pub v2_m: f64,
    /// q̇1 [rad/s].
    pub dq1_rad_s: f64,
    /// v̈1 [m/s²].
    pub ddv1_m_s2: f64,
    /// v̇2 [m/s].
    pub dv2_m_s: f64,
    /// p_h [m].
    pub lead_m: f64,
    /// d0 [m].
    pub pitch_diameter_m: f64,
    /// k [m].
    pub rolling_friction_m: f64,
    /// d_b [m].
    pub ball_diameter_m: f64,
    /// Contact angle (printed "φ = 30°") [rad].
    pub contact_angle_rad: f64,
    /// g of eq 30 [m/s²].
    pub g_m_s2: f64,
    /// μ of eq 30 [-].
    pub guide_friction_coefficient: f64,
}

/// The inputs as printed in section 4 and after eq 30 (g = 9.8 m/s², μ = 0.02). The paper
/// gives no v̇1 and no η_r.
pub const INPUTS: Inputs = Inputs {
    masses_kg: [41.0, 44.75, 43.0, 30.41, 7.72],
    l3_m: 0.04,
    q1_rad: std::f64::consts::FRAC_PI_4,
    v2_m: 0.25,
    dq1_rad_s: 0.75,
    ddv1_m_s2: 1.0,
    dv2_m_s: 0.4,
    lead_m: 0.008,
    pitch_diameter_m: 0.03,
    rolling_friction_m: 0.00001,
    ball_diameter_m: 0.0055,
    contact_angle_rad: std::f64::consts::FRAC_PI_6,
    g_m_s2: 9.8,
    guide_friction_coefficient: 0.02,
};

/// Table 1's four results.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Table1 {
    /// F_f [N].
    pub friction_force_n: f64,
    /// φ [°].
    pub dwell_angle_deg: f64,
    /// P_m / n_m [kW·min/rev].
    pub power_speed_ratio_kw_min_per_rev: f64,
    /// M_m [N·m].
    pub driving_moment_nm: f64,
}

/// Table 1 as printed: the values the computations are compared against, never used as
/// inputs.
pub const PRINTED: Table1 = Table1 {
    friction_force_n: 32.708,
    dwell_angle_deg: 4.852,
    power_speed_ratio_kw_min_per_rev: 2.02275e-4,
    driving_moment_nm: 1.93,
};

/// Whether the screw force carries the weights Σ P_i (eq 29 as printed) or not (a
/// horizontal axis, as docs/errata.md E000-2 finds the base translation is).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Weights {
    /// F_sb includes Σ P_i = (Σ m) g, as eq 29 prints it.
    Included,
    /// F_sb without Σ P_i (gravity does no work along a horizontal v1).
    Excluded,
}

impl Inputs {
    /// The screw geometry with a chosen η_r (the paper gives none).
    pub fn geometry(&self, bearing_efficiency: f64) -> ScrewGeometry {
        ScrewGeometry {
            lead_m: self.lead_m,
            pitch_diameter_m: self.pitch_diameter_m,
            ball_diameter_m: self.ball_diameter_m,
            contact_angle_rad: self.contact_angle_rad,
            rolling_friction_m: self.rolling_friction_m,
            bearing_efficiency,
        }
    }

    /// Σ m_i [kg].
    pub fn total_mass_kg(&self) -> f64 {
        self.masses_kg.iter().sum()
    }

    /// Eq 30: F_f = (Σ m) g μ [N].
    pub fn guide_friction_n(&self) -> f64 {
        guide_friction_n(self.total_mass_kg(), self.g_m_s2, self.guide_friction_coefficient)
    }

    /// Eq 29's (and eq 23's first row's) left-hand side at base speed `dv1_m_s` [m/s]:
    /// (Σ m) v̈1 − m3 v̇1 v̇2 sin q1 − m3 (l3 + v2) v̇1 q̇1 cos q1 [N], evaluated from the one
    /// transcription of eq 23 ([`super::eq23_with`]) at section 4's state.
    pub fn eq29_lhs_n(&self, dv1_m_s: f64) -> f64 {
        let m = self.masses_kg;
        let params = [m[0], m[1], m[2], m[3], m[4], 0.0, 0.0, 0.0, 0.0, self.l3_m, 0.0, 0.0];
        let state = ChainState {
            q: vec![0.0, self.q1_rad, self.v2_m, 0.0, 0.0],
            qd: vec![dv1_m_s, self.dq1_rad_s, self.dv2_m_s, 0.0, 0.0],
            qdd: vec![self.ddv1_m_s2, 0.0, 0.0, 0.0, 0.0],
        };
        super::eq23_with(&params, &state)[0]
    }

    /// ∂(LHS)/∂(−v̇1): eq 29's LHS is linear in v̇1 [kg/s].
    fn eq29_speed_coefficient_kg_s(&self) -> f64 {
        self.eq29_lhs_n(0.0) - self.eq29_lhs_n(1.0)
    }

    /// Eq 29 solved for the screw force: F_sb = LHS + [Σ P_i] + F_f [N].
    pub fn screw_force_n(&self, dv1_m_s: f64, weights: Weights) -> f64 {
        let weight = match weights {
            Weights::Included => self.total_mass_kg() * self.g_m_s2,
            Weights::Excluded => 0.0,
        };
        self.eq29_lhs_n(dv1_m_s) + weight + self.guide_friction_n()
    }
}

/// Eq 32 derived from eqs 25-28 in the paper's units:
/// P_m / n_m = F_sb d0 tan(φ + ρ) / (191·10² η_r) [kW·min/rev] (`axial_force_n` F_sb [N]).
pub fn power_speed_ratio_kw_min_per_rev(screw: &BallScrew, axial_force_n: f64) -> f64 {
    let g = screw.geometry();
    axial_force_n * g.pitch_diameter_m * screw.tan_helix_plus_friction()
        / (2.0 * PAPER_NM_PER_KW_PER_RPM * g.bearing_efficiency)
}

/// One evaluation of eqs 29 and 32 at a chosen v̇1 and η_r.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Evaluation {
    /// v̇1 [m/s].
    pub base_speed_m_s: f64,
    /// η_r [-].
    pub bearing_efficiency: f64,
    /// With or without Σ P_i.
    pub weights: Weights,
    /// F_sb by eq 29 [N].
    pub screw_force_n: f64,
    /// P_m / n_m by eq 32 (derived) [kW·min/rev].
    pub power_speed_ratio_kw_min_per_rev: f64,
    /// M_m = 9550 P_m / n_m [N·m].
    pub driving_moment_nm: f64,
    /// P_m / n_m over the printed value [-].
    pub ratio_to_printed: f64,
}

/// The η_r the printed P_m / n_m implies at a v̇1: η_r = F_sb(v̇1) / (F_sb / η_r)_printed.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ImpliedEfficiency {
    /// v̇1 [m/s].
    pub base_speed_m_s: f64,
    /// With or without Σ P_i.
    pub weights: Weights,
    /// The implied η_r; physical only in (0, 1] [-].
    pub bearing_efficiency: f64,
}

/// The v̇1 the printed P_m / n_m implies at an η_r (eq 29's LHS is linear in v̇1).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ImpliedBaseSpeed {
    /// η_r [-].
    pub bearing_efficiency: f64,
    /// With or without Σ P_i.
    pub weights: Weights,
    /// The implied v̇1; None if the LHS does not depend on v̇1 (m3 v̇2 = 0 …) [m/s].
    pub base_speed_m_s: Option<f64>,
}

/// What Table 1's numbers imply, computed from the inputs (for the report and the errata).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Implications {
    /// Table 1 as printed.
    pub printed: Table1,
    /// F_f by eq 30 [N].
    pub friction_force_n: f64,
    /// φ by eq 31 [°].
    pub dwell_angle_deg: f64,
    /// ρ [°].
    pub friction_angle_deg: f64,
    /// tan(φ + ρ) [-].
    pub tan_helix_plus_friction: f64,
    /// Eqs 29 and 32 over the grid of v̇1 × η_r × {with, without Σ P_i}.
    pub evaluations: Vec<Evaluation>,
    /// F_sb / η_r that the printed P_m / n_m requires, from eq 32:
    /// 191·10² (P_m / n_m) / (d0 tan(φ + ρ)) [N].
    pub implied_force_over_efficiency_n: f64,
    /// For each v̇1 and weights case, the η_r that reproduces the printed P_m / n_m.
    pub implied_efficiency: Vec<ImpliedEfficiency>,
    /// For each η_r and weights case, the v̇1 that reproduces it.
    pub implied_base_speed: Vec<ImpliedBaseSpeed>,
    /// 9550 · (P_m / n_m)_printed: the M_m the printed ratio gives by eq 26 [N·m].
    pub moment_from_printed_ratio_nm: f64,
    /// The same with the exact 60 000 / (2π) [N·m].
    pub moment_from_printed_ratio_exact_nm: f64,
}

/// Works out Table 1 from the printed inputs: F_f and φ; eqs 29 and 32 for each
/// `bearing_efficiencies` × `base_speeds_m_s`, with and without the weights; the F_sb / η_r,
/// η_r and v̇1 the printed P_m / n_m implies; and the M_m it gives by eq 26. Errors: an
/// invalid screw (see [`BallScrew::new`]), η_r outside (0, 1] or a non-finite v̇1.
pub fn implications(
    inputs: &Inputs,
    bearing_efficiencies: &[f64],
    base_speeds_m_s: &[f64],
) -> Result<Implications, BallScrewError> {
    let printed = PRINTED;
    for (i, &v) in base_speeds_m_s.iter().enumerate() {
        if !v.is_finite() {
            return Err(out_of_range(format!("base_speeds_m_s[{i}]"), v, "a finite speed"));
        }
    }
    let screws = bearing_efficiencies
        .iter()
        .map(|&eta| BallScrew::new(inputs.geometry(eta), VendorData::default()))
        .collect::<Result<Vec<_>, _>>()?;
    // geometry only (η_r does not enter φ, ρ): any η_r = 1 screw gives them
    let reference = BallScrew::new(inputs.geometry(1.0), VendorData::default())?;
    let tan = reference.tan_helix_plus_friction();
    let both = [Weights::Included, Weights::Excluded];

    let mut evaluations = Vec::new();
    for &w in &both {
        for &dv1 in base_speeds_m_s {
            for s in &screws {
                let f = inputs.screw_force_n(dv1, w);
                let ratio = power_speed_ratio_kw_min_per_rev(s, f);
                evaluations.push(Evaluation {
                    base_speed_m_s: dv1,
                    bearing_efficiency: s.geometry().bearing_efficiency,
                    weights: w,
                    screw_force_n: f,
                    power_speed_ratio_kw_min_per_rev: ratio,
                    driving_moment_nm: PAPER_NM_PER_KW_PER_RPM * ratio,
                    ratio_to_printed: ratio / printed.power_speed_ratio_kw_min_per_rev,
                });
            }
        }
    }

    // eq 32 turned around: F_sb / η_r = 191·10² (P_m / n_m) / (d0 tan(φ + ρ))
    let force_over_eta =
        2.0 * PAPER_NM_PER_KW_PER_RPM * printed.power_speed_ratio_kw_min_per_rev / (inputs.pitch_diameter_m * tan);
    let mut implied_efficiency = Vec::new();
    let mut implied_base_speed = Vec::new();
    for &w in &both {
        for &dv1 in base_speeds_m_s {
            let bearing_efficiency = inputs.screw_force_n(dv1, w) / force_over_eta;
            implied_efficiency.push(ImpliedEfficiency { base_speed_m_s: dv1, weights: w, bearing_efficiency });
        }
        // F_sb(v̇1) = F_sb(0) − c v̇1 = η_r (F_sb / η_r)  ⇒  v̇1 = (F_sb(0) − η_r F/η) / c
        let c = inputs.eq29_speed_coefficient_kg_s();
        for &eta in bearing_efficiencies {
            let needed = eta * force_over_eta;
            let base_speed_m_s = (c != 0.0).then(|| (inputs.screw_force_n(0.0, w) - needed) / c);
            implied_base_speed.push(ImpliedBaseSpeed { bearing_efficiency: eta, weights: w, base_speed_m_s });
        }
    }

    Ok(Implications {
        printed,
        friction_force_n: inputs.guide_friction_n(),
        dwell_angle_deg: reference.helix_angle_rad().to_degrees(),
        friction_angle_deg: reference.friction_angle_rad().to_degrees(),
        tan_helix_plus_friction: tan,
        evaluations,
        implied_force_over_efficiency_n: force_over_eta,
        implied_efficiency,
        implied_base_speed,
        moment_from_printed_ratio_nm: PAPER_NM_PER_KW_PER_RPM * printed.power_speed_ratio_kw_min_per_rev,
        moment_from_printed_ratio_exact_nm: crate::math::units::NM_PER_KW_PER_RPM
            * printed.power_speed_ratio_kw_min_per_rev,
    })
}
