//! Equations of motion of the center-articulated vehicle (seed 001, eqs 1-27), two ways.
//!
//! **Lagrange route (reference).** Coordinates q = [x_b, y_b, ψ_b, θ, φ_b, φ_t] (eq 17). The
//! kinetic energy (eqs 13-15) is written once, generic over dual numbers; the trailer's velocity
//! in it is the exact time derivative of its position (eq 5), taken by one more dual layer, not
//! typed in. M and C follow by automatic differentiation ([`crate::dynamics::lagrange`]). The
//! constraint matrix A(q) (eqs 8, 9, 21) is the Jacobian of the wheels' contact velocities, and
//! J(q) (eq 23) is solved from A(q) J = 0 with η = [φ_b, θ] (eq 24) as independent rates; J̇ is
//! the derivative of that solve along the motion. M̄ and C̄ then follow from eq 27.
//!
//! **Body-speed route (fast, used by the simulator).** In each module's own frame the wheels
//! allow only a forward speed and a yaw rate, and each is a row vector of θ times η̇
//! (eqs 10-12 and 18-19, derived in docs/derivations.md). The kinetic energy is
//! T̄ = ½ Σ_i w_i (R_i(θ) η̇)² over the rows R_i and weights w_i (masses, inertias), and Kane's
//! equations give M̄ = Σ w_i R_iᵀR_i and the velocity terms Σ w_i R_iᵀ (dR_i/dθ θ̇) η̇, with dR/dθ
//! by a dual number. No sine or matrix solve beyond sin θ, cos θ and a 2 × 2 system: about
//! 50 ns an evaluation. Tests check it against the Lagrange route.

use nalgebra::{Matrix2, SMatrix, SVector, Vector2};
use num_dual::linalg::LU;
use num_dual::{Dual, Dual64, DualNum, DualSVec, jacobian};

use super::constraint::{reduced_coriolis_matrix, reduced_mass_matrix};
use super::lagrange::{KineticEnergy, coriolis_matrix, mass_matrix};
use crate::model::{ConstraintRate, Vehicle};

/// Names of the full coordinates, in order (eq 17).
pub const COORDINATES: [&str; 6] = ["x_b", "y_b", "psi_b", "theta", "phi_b", "phi_t"];
/// Names of the independent coordinates η (eq 24).
pub const REDUCED_COORDINATES: [&str; 2] = ["phi_b", "theta"];

/// Index of x_b in q.
pub const X: usize = 0;
/// Index of y_b in q.
pub const Y: usize = 1;
/// Index of ψ_b (base heading) in q.
pub const PSI: usize = 2;
/// Index of θ (articulation angle) in q.
pub const THETA: usize = 3;
/// Index of φ_b (base wheel angle) in q.
pub const PHI_B: usize = 4;
/// Index of φ_t (trailer wheel angle) in q.
pub const PHI_T: usize = 5;

/// Names of a state of the vehicle as a user gives it: the pose (φ_t does not matter) and the
/// independent rates η̇ = [φ̇_b, θ̇].
pub const STATE_NAMES: [&str; 7] = ["x_b", "y_b", "psi_b", "theta", "phi_b", "phi_b_dot", "theta_dot"];

/// The pose q and rates η̇ from (name, value) pairs named by [`STATE_NAMES`] (others are
/// ignored; missing ones are 0).
pub fn state_from(values: &[(String, f64)]) -> (SVector<f64, 6>, Vector2<f64>) {
    let (mut q, mut eta_dot) = (SVector::<f64, 6>::zeros(), Vector2::zeros());
    for (name, value) in values {
        match STATE_NAMES.iter().position(|n| n == name) {
            Some(k @ 0..=4) => q[[X, Y, PSI, THETA, PHI_B][k]] = *value,
            Some(k) => eta_dot[k - 5] = *value,
            None => {}
        }
    }
    (q, eta_dot)
}

/// Position of the trailer's axle centre (eq 5): p_b + R(ψ_b) [−L1, 0] + R(ψ_b + θ) [−L2, 0] [m].
pub fn trailer_position<D: DualNum<Primitive = f64> + Copy>(v: &Vehicle, q: &SVector<D, 6>) -> [D; 2] {
    let (s1, c1) = q[PSI].sin_cos();
    let (s2, c2) = (q[PSI] + q[THETA]).sin_cos();
    [q[X] - c1 * v.l1() - c2 * v.l2(), q[Y] - s1 * v.l1() - s2 * v.l2()]
}

/// ṗ_t: the exact time derivative of [`trailer_position`] along q̇ (eq 6), by a dual number.
fn trailer_velocity<D: DualNum<Primitive = f64> + Copy>(v: &Vehicle, q: &SVector<D, 6>, qd: &SVector<D, 6>) -> [D; 2] {
    let moving = SVector::<Dual<D>, 6>::from_fn(|i, _| Dual::new(q[i], qd[i]));
    trailer_position(v, &moving).map(|p| p.eps)
}

impl KineticEnergy<6> for Vehicle {
    /// T = K_b + K_t + K_w (eqs 13-15), K_w per [`crate::model::WheelEnergy`].
    fn kinetic_energy<D: DualNum<Primitive = f64> + Copy>(&self, q: &SVector<D, 6>, qd: &SVector<D, 6>) -> D {
        let [vx_t, vy_t] = trailer_velocity(self, q, qd);
        let trailer_yaw_rate = qd[PSI] + qd[THETA];
        let base =
            (qd[X] * qd[X] + qd[Y] * qd[Y]) * self.base.mass_kg + qd[PSI] * qd[PSI] * self.base.yaw_inertia_kg_m2;
        let trailer = (vx_t * vx_t + vy_t * vy_t) * self.trailer.mass_kg
            + trailer_yaw_rate * trailer_yaw_rate * self.trailer.yaw_inertia_kg_m2;
        let wheels = (qd[PHI_B] * qd[PHI_B] + qd[PHI_T] * qd[PHI_T]) * self.wheel_energy_coefficient();
        (base + trailer + wheels) * 0.5
    }
}

/// The four no-slip conditions as velocities that must vanish [m/s]: base lateral, base
/// rolling, trailer lateral (eq 8), trailer rolling (eq 9 with v_t = r φ̇_t, eq 19).
pub fn contact_velocities<D: DualNum<Primitive = f64> + Copy>(
    v: &Vehicle,
    q: &SVector<D, 6>,
    qd: &SVector<D, 6>,
) -> [D; 4] {
    let r = v.wheels.radius_m;
    let (s_b, c_b) = q[PSI].sin_cos();
    let (s_t, c_t) = (q[PSI] + q[THETA]).sin_cos();
    let [vx_t, vy_t] = trailer_velocity(v, q, qd);
    [
        -s_b * qd[X] + c_b * qd[Y],
        c_b * qd[X] + s_b * qd[Y] - qd[PHI_B] * r,
        -s_t * vx_t + c_t * vy_t,
        c_t * vx_t + s_t * vy_t - qd[PHI_T] * r,
    ]
}

/// A(q) (4 × 6) with A(q) q̇ = 0 (eq 21): the Jacobian of [`contact_velocities`] in q̇.
pub fn constraint_matrix<D: DualNum<Primitive = f64> + Copy>(v: &Vehicle, q: &SVector<D, 6>) -> SMatrix<D, 4, 6> {
    let (_, a) = jacobian(
        |qd: SVector<DualSVec<D, 6>, 6>| {
            let q = q.map(DualSVec::from_re);
            SVector::from(contact_velocities(v, &q, &qd))
        },
        &SVector::<D, 6>::zeros(),
    );
    a
}

/// The reduced model breaks down: L2 + L1 cos θ = 0 makes A(q) lose rank.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("singular configuration: L2 + L1 cos θ = {distance_m:.3e} m at θ = {theta_deg:.4}°")]
pub struct Singular {
    /// θ [deg].
    pub theta_deg: f64,
    /// L2 + L1 cos θ [m].
    pub distance_m: f64,
}

/// Dependent coordinates, solved for from the constraints: x_b, y_b, ψ_b, φ_t.
const DEPENDENT: [usize; 4] = [X, Y, PSI, PHI_T];
/// Independent coordinates η = [φ_b, θ].
const INDEPENDENT: [usize; 2] = [PHI_B, THETA];

/// J(q) (6 × 2) with q̇ = J η̇ (eq 22-23), solved from A(q) J = 0: the dependent rates are
/// q̇_d = −A_d⁻¹ A_η η̇.
pub fn constraint_jacobian<D: DualNum<Primitive = f64> + Copy>(
    v: &Vehicle,
    q: &SVector<D, 6>,
) -> Result<SMatrix<D, 6, 2>, Singular> {
    let singular = || {
        let theta = q[THETA].re();
        Singular { theta_deg: theta.to_degrees(), distance_m: v.singularity_distance_m(theta) }
    };
    if !v.is_regular(q[THETA].re()) {
        return Err(singular());
    }
    let a = constraint_matrix(v, q);
    let a_dep = SMatrix::<D, 4, 4>::from_fn(|i, j| a[(i, DEPENDENT[j])]);
    let lu = LU::new(a_dep).map_err(|_| singular())?;
    let mut jac = SMatrix::<D, 6, 2>::zeros();
    for (col, &k) in INDEPENDENT.iter().enumerate() {
        let rhs = SVector::<D, 4>::from_fn(|i, _| -a[(i, k)]);
        let dep = lu.solve(&rhs);
        for (i, &d) in DEPENDENT.iter().enumerate() {
            jac[(d, col)] = dep[i];
        }
        jac[(k, col)] = D::one();
    }
    if jac.iter().any(|x| !x.re().is_finite()) {
        return Err(singular());
    }
    Ok(jac)
}

/// J̇ = Σ_k ∂J/∂q_k q̇_k along q̇ = J η̇, exact (a dual number through the solve).
pub fn constraint_jacobian_rate(
    v: &Vehicle,
    q: &SVector<f64, 6>,
    eta_dot: &Vector2<f64>,
) -> Result<SMatrix<f64, 6, 2>, Singular> {
    let qd = constraint_jacobian(v, q)? * eta_dot;
    let moving = SVector::<Dual64, 6>::from_fn(|i, _| Dual64::new(q[i], qd[i]));
    Ok(constraint_jacobian(v, &moving)?.map(|x| x.eps))
}

/// J̇ as the paper's appendix prints it (seed 001, derivation listing lines 80-87), entry by
/// entry, with D = L2 + L1 cos θ:
///
/// | row (q) | listing lines | column φ̇_b | column θ̇ |
/// |---|---|---|---|
/// | 1 (x_b) | 80 | 0 | 0 |
/// | 2 (y_b) | 81 | 0 | 0 |
/// | 3 (ψ_b) | 82-83 | −r θ̇ (L1 + L2 cos θ) / D² | −L1 L2 θ̇ sin θ / D² |
/// | 4 (θ) | 84 | 0 | 0 |
/// | 5 (φ_b) | 85 | 0 | 0 |
/// | 6 (φ_t) | 86-87 | θ̇ sin θ (L1² − L2²) / D² | L1 L2 θ̇ (L1 + L2 cos θ) / (r D²) |
///
/// Rows 3-6 are the exact derivatives of J's rows (eq 23, listing lines 71-77); rows 1-2 should
/// be −r sin ψ_b ψ̇_b and r cos ψ_b ψ̇_b in the first column (docs/errata.md, E001-4). The listing
/// depends on θ and θ̇ only.
pub fn appendix_constraint_jacobian_rate(v: &Vehicle, theta_rad: f64, theta_dot_rad_s: f64) -> SMatrix<f64, 6, 2> {
    let (l1, l2, r) = (v.l1(), v.l2(), v.wheels.radius_m);
    let (s, c) = theta_rad.sin_cos();
    let td = theta_dot_rad_s;
    let d2 = (l2 + l1 * c).powi(2);
    let mut jd = SMatrix::<f64, 6, 2>::zeros();
    jd[(PSI, 0)] = -(r * td * (l1 + l2 * c)) / d2;
    jd[(PSI, 1)] = -(l1 * l2 * td * s) / d2;
    jd[(PHI_T, 0)] = (td * s * (l1 * l1 - l2 * l2)) / d2;
    jd[(PHI_T, 1)] = (l1 * l2 * td * (l1 + l2 * c)) / (r * d2);
    jd
}

/// Full and reduced equations of motion at one state, by the Lagrange route.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct VehicleEom {
    /// q [m, m, rad, rad, rad, rad].
    pub q: SVector<f64, 6>,
    /// η̇ = [φ̇_b, θ̇].
    pub eta_dot: Vector2<f64>,
    /// q̇ = J η̇.
    pub qd: SVector<f64, 6>,
    /// M(q) (6 × 6).
    pub mass_matrix: SMatrix<f64, 6, 6>,
    /// C(q, q̇) (6 × 6), Christoffel form.
    pub coriolis_matrix: SMatrix<f64, 6, 6>,
    /// J(q) (6 × 2).
    pub constraint_jacobian: SMatrix<f64, 6, 2>,
    /// J̇ (6 × 2).
    pub constraint_jacobian_rate: SMatrix<f64, 6, 2>,
    /// M̄ = JᵀMJ (2 × 2) [kg·m²].
    pub reduced_mass_matrix: Matrix2<f64>,
    /// C̄ = JᵀMJ̇ + JᵀCJ (2 × 2) [kg·m²/s].
    pub reduced_coriolis_matrix: Matrix2<f64>,
}

impl VehicleEom {
    /// The first term that is not finite (rates so large that a product of them leaves double
    /// precision), by its symbol.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        super::first_non_finite(&[
            ("q̇", self.qd.as_slice()),
            ("M", self.mass_matrix.as_slice()),
            ("C", self.coriolis_matrix.as_slice()),
            ("J", self.constraint_jacobian.as_slice()),
            ("J̇", self.constraint_jacobian_rate.as_slice()),
            ("M̄", self.reduced_mass_matrix.as_slice()),
            ("C̄", self.reduced_coriolis_matrix.as_slice()),
        ])
    }
}

/// The equations of motion at pose `q` (φ_t is irrelevant) and independent rates η̇, with the
/// J̇ that `v.constraint_rate` selects.
///
/// ```
/// use nalgebra::{SVector, Vector2};
/// let robot = modyn::input::builtin::articulated_inspection();
/// let mut q = SVector::<f64, 6>::zeros();
/// q[modyn::dynamics::vehicle::THETA] = 0.2;
/// let e = modyn::dynamics::vehicle::eom(&robot, &q, &Vector2::new(1.0, 0.0)).unwrap();
/// let m = e.reduced_mass_matrix;
/// assert!(m[(0, 0)] > 0.0 && (m[(0, 1)] - m[(1, 0)]).abs() < 1e-15); // M̄ symmetric positive
/// ```
pub fn eom(v: &Vehicle, q: &SVector<f64, 6>, eta_dot: &Vector2<f64>) -> Result<VehicleEom, Singular> {
    let jac = constraint_jacobian(v, q)?;
    let jac_rate = match v.constraint_rate {
        ConstraintRate::Exact => constraint_jacobian_rate(v, q, eta_dot)?,
        ConstraintRate::Appendix => appendix_constraint_jacobian_rate(v, q[THETA], eta_dot[1]),
    };
    let qd = jac * eta_dot;
    let mass = mass_matrix(v, q);
    let coriolis = coriolis_matrix(v, q, &qd);
    Ok(VehicleEom {
        q: *q,
        eta_dot: *eta_dot,
        qd,
        reduced_mass_matrix: reduced_mass_matrix(&mass, &jac),
        reduced_coriolis_matrix: reduced_coriolis_matrix(&mass, &coriolis, &jac, &jac_rate),
        mass_matrix: mass,
        coriolis_matrix: coriolis,
        constraint_jacobian: jac,
        constraint_jacobian_rate: jac_rate,
    })
}

/// Reduced dynamics M̄(θ) η̈ + h(θ, η̇) = Γ̄ by the body-speed route (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReducedDynamics {
    /// M̄(θ) (2 × 2) [kg·m²].
    pub mass: Matrix2<f64>,
    /// h = C̄ η̇, the velocity-product terms [N·m].
    pub bias: Vector2<f64>,
    /// ψ̇_b, the base's yaw rate (eq 10) [rad/s].
    pub yaw_rate_rad_s: f64,
}

/// (sin θ, cos θ) as dual numbers carrying d/dθ: (s + c ε, c − s ε), by [`crate::math::trig::sin_cos`].
#[inline(always)]
pub(crate) fn sin_cos_dual(theta: f64) -> (Dual64, Dual64) {
    let (s, c) = crate::math::trig::sin_cos(theta);
    (Dual64::new(s, c), Dual64::new(c, -s))
}

/// The body-speed route, compiled for one vehicle: the constants of the rows and weights
/// (module docs) computed once, so that an evaluation is sin θ, cos θ, one division and some
/// thirty multiplications.
///
/// Rows that are multiples of one another share a weight (w (k R η̇)² = k² w (R η̇)²): the base's
/// speed r φ̇_b and its wheels' spin φ̇_b are both along the constant row e₁ = [1, 0]; the
/// trailer's speed r φ̇_t and its wheels' spin φ̇_t along P(θ) (eqs 11, 19).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodySpeeds {
    l1: f64,
    l2: f64,
    r: f64,
    /// L1 L2 / r [m].
    l1_l2_over_r: f64,
    /// Weight of e₁: m_b r² + k_w [kg·m²].
    base_spin_weight: f64,
    /// Weight of P: m_t r² + k_w [kg·m²].
    trailer_spin_weight: f64,
    /// Weight of W_b: I_b [kg·m²].
    base_yaw_weight: f64,
    /// Weight of W_t: I_t [kg·m²].
    trailer_yaw_weight: f64,
    /// m_t r with `constraint_rate = "appendix"`, else 0 [kg·m]: the weight of the term the
    /// appendix's J̇ drops (see [`BodySpeeds::dynamics`]).
    appendix_rate_weight: f64,
    /// The constants of [`BodySpeeds::accelerations`].
    closed: ClosedForm,
}

/// The closed form's constants (see [`BodySpeeds::accelerations`]): K's entries and det K as
/// polynomials in c = cos θ (with s² = 1 − c²), lowest power first, and the products of
/// parameters that H uses.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ClosedForm {
    /// K₁₁ = k11[0] + k11[1] c + k11[2] c².
    k11: [f64; 3],
    /// K₁₂ = s (k12[0] + k12[1] c).
    k12: [f64; 2],
    /// K₂₂ = k22[0] + k22[1] c².
    k22: [f64; 2],
    /// det K, a quartic in c.
    det: [f64; 5],
    /// w_P (L1² − L2²) [kg·m⁴].
    wp_l1_sq_minus_l2_sq: f64,
    /// w_P λ [kg·m³].
    wp_lambda: f64,
    /// L1 L2 [m²].
    l1_l2: f64,
    /// r (w_b + w_t) [kg·m³].
    r_yaw_sum: f64,
    /// w_t L1 [kg·m³].
    wt_l1: f64,
    /// w_b L2 [kg·m³].
    wb_l2: f64,
}

impl ClosedForm {
    fn new(l1: f64, l2: f64, r: f64, [a, wp, wb, wt]: [f64; 4]) -> ClosedForm {
        let lambda = l1 * l2 / r;
        let k11 = [
            a * l2 * l2 + wp * l1 * l1 + (wb + wt) * r * r,
            2.0 * (a + wp) * l1 * l2,
            a * l1 * l1 + wp * l2 * l2 - (wb + wt) * r * r,
        ];
        let k22 = [wp * lambda * lambda + wb * l2 * l2, wt * l1 * l1 - wp * lambda * lambda];
        let [g0, g1] = [wp * lambda * l1 + r * wb * l2, wp * lambda * l2 - r * wt * l1];
        let ([a0, a1, a2], [b0, b2]) = (k11, k22);
        // det K = K₁₁ K₂₂ − (1 − c²)(g0 + g1 c)²
        let det = [
            a0 * b0 - g0 * g0,
            a1 * b0 - 2.0 * g0 * g1,
            a2 * b0 + a0 * b2 - g1 * g1 + g0 * g0,
            a1 * b2 + 2.0 * g0 * g1,
            a2 * b2 + g1 * g1,
        ];
        ClosedForm {
            k11,
            k12: [g0, g1],
            k22,
            det,
            wp_l1_sq_minus_l2_sq: wp * (l1 * l1 - l2 * l2),
            wp_lambda: wp * lambda,
            l1_l2: l1 * l2,
            r_yaw_sum: r * (wb + wt),
            wt_l1: wt * l1,
            wb_l2: wb * l2,
        }
    }
}

impl BodySpeeds {
    /// Compiles the rows of `v`.
    pub fn new(v: &Vehicle) -> BodySpeeds {
        let r = v.wheels.radius_m;
        let k_w = v.wheel_energy_coefficient();
        let (l1, l2) = (v.l1(), v.l2());
        let (a, wp) = (v.base.mass_kg * r * r + k_w, v.trailer.mass_kg * r * r + k_w);
        let (wb, wt) = (v.base.yaw_inertia_kg_m2, v.trailer.yaw_inertia_kg_m2);
        BodySpeeds {
            l1,
            l2,
            r,
            l1_l2_over_r: l1 * l2 / r,
            base_spin_weight: a,
            trailer_spin_weight: wp,
            base_yaw_weight: wb,
            trailer_yaw_weight: wt,
            appendix_rate_weight: match v.constraint_rate {
                ConstraintRate::Exact => 0.0,
                ConstraintRate::Appendix => v.trailer.mass_kg * r,
            },
            closed: ClosedForm::new(l1, l2, r, [a, wp, wb, wt]),
        }
    }

    /// The θ-dependent rows P, W_b, W_t and their weights; each entry carries d/dθ in its dual
    /// part.
    #[inline(always)]
    fn rows(&self, theta: f64) -> [([Dual64; 2], f64); 3] {
        let (s, c) = sin_cos_dual(theta);
        let inv_d = (c * self.l1 + self.l2).recip(); // 1 / (L2 + L1 cos θ)
        // eq 10: ψ̇_b = −(r sin θ φ̇_b + L2 θ̇) / (L2 + L1 cos θ)
        let base_yaw = [-s * inv_d * self.r, -inv_d * self.l2];
        // eqs 11, 19: φ̇_t = v_t / r = ((L1 + L2 cos θ) φ̇_b + L1 L2 sin θ θ̇ / r) / (L2 + L1 cos θ)
        let trailer_spin = [(c * self.l2 + self.l1) * inv_d, s * inv_d * self.l1_l2_over_r];
        // the trailer's yaw rate ψ̇_b + θ̇
        let trailer_yaw = [base_yaw[0], base_yaw[1] + 1.0];
        [
            (trailer_spin, self.trailer_spin_weight),
            (base_yaw, self.base_yaw_weight),
            (trailer_yaw, self.trailer_yaw_weight),
        ]
    }

    /// M̄, C̄ η̇ and ψ̇_b at articulation angle `theta_rad` and rates η̇ = [φ̇_b, θ̇]. Kane's
    /// equations: Σ_i w_i R_iᵀ (R_i η̈ + R_i' θ̇ η̇) = Γ̄ (module docs). Lateral speeds are zero by
    /// the constraints, so their partial velocities vanish and the lateral forces do no work.
    #[inline(always)]
    pub fn dynamics(&self, theta_rad: f64, eta_dot: &Vector2<f64>) -> ReducedDynamics {
        let [(p, wp), (yb, wb), (yt, wt)] = self.rows(theta_rad);
        let (u, w) = (eta_dot[0], eta_dot[1]);
        // d/dt (R η̇) at η̈ = 0 is (dR/dθ θ̇) η̇, times the weight
        let accel = |r: &[Dual64; 2], weight: f64| weight * (r[0].eps * u + r[1].eps * w) * w;
        let (ap, ab, at) = (accel(&p, wp), accel(&yb, wb), accel(&yt, wt));
        // M̄ = Σ w R Rᵀ (the constant row e₁ adds to M̄₁₁ only); C̄ η̇ = Σ R (w R' θ̇ η̇)
        let m11 =
            self.base_spin_weight + wp * p[0].re * p[0].re + (wb * yb[0].re * yb[0].re + wt * yt[0].re * yt[0].re);
        let m12 = wp * p[0].re * p[1].re + (wb * yb[0].re * yb[1].re + wt * yt[0].re * yt[1].re);
        let m22 = wp * p[1].re * p[1].re + (wb * yb[1].re * yb[1].re + wt * yt[1].re * yt[1].re);
        let mut h1 = p[0].re * ap + (yb[0].re * ab + yt[0].re * at);
        let mut h2 = p[1].re * ap + (yb[1].re * ab + yt[1].re * at);
        let yaw_rate = yb[0].re * u + yb[1].re * w;
        if self.appendix_rate_weight != 0.0 {
            // The appendix's J̇ lacks ΔJ̇ = r ψ̇_b (−sin ψ_b, cos ψ_b) in rows x_b, y_b of the
            // φ̇_b column. With M's lateral row u_i = −sin ψ_b M_{x,i} + cos ψ_b M_{y,i}:
            // u = (0, m_b + m_t, −m_t (L1 + L2 cos θ), −m_t L2 cos θ, 0, 0) in the body frame, and
            // JᵀM ΔJ̇ η̇ = r ψ̇_b φ̇_b Jᵀu = m_t r ψ̇_b φ̇_b (r sin θ E / D, L1 L2 sin² θ / D) (the
            // base's mass meets J's first two rows, which are along the heading, and cancels).
            // E / D and L1 L2 sin θ / (r D) are P's entries. ψ_b drops out.
            let s = theta_rad.sin();
            let k = self.appendix_rate_weight * yaw_rate * u * s * self.r;
            h1 -= k * p[0].re;
            h2 -= k * p[1].re;
        }
        ReducedDynamics { mass: Matrix2::new(m11, m12, m12, m22), bias: Vector2::new(h1, h2), yaw_rate_rad_s: yaw_rate }
    }

    /// η̈ and ψ̇_b under the generalized force Γ̄ [N·m]: the solution of M̄ η̈ + C̄ η̇ = Γ̄ that
    /// [`BodySpeeds::dynamics`] describes, in closed form for the simulator (one division, ~65
    /// flops).
    ///
    /// With D = L2 + L1 cos θ every row is Q/D for a row Q of sin θ and cos θ, so
    /// M̄ = A e₁e₁ᵀ + N / D² and C̄ η̇ = H / D³ with N = Σ w Q Qᵀ, H = Σ w Q (G·η̇) θ̇ and
    /// G = Q′ D − Q D′. Multiplying through by D³: D K η̈ = D³ Γ̄ − H with K = A D² e₁e₁ᵀ + N, so
    /// η̈ = adj(K) (D³ Γ̄ − H) / (D det K), and ψ̇_b = (Q_b·η̇) / D shares the reciprocal.
    ///
    /// The rows, with s = sin θ, c = cos θ, E = L1 + L2 c and λ = L1 L2 / r:
    /// Q_t-spin = [E, λ s] (eqs 11, 19), Q_b-yaw = [−r s, −L2] (eq 10), Q_t-yaw = [−r s, L1 c]; with
    /// s² + c² = 1 their G are G_t-spin = [(L1² − L2²) s, λ E] and, for both yaw rows,
    /// G_yaw = [−r E, −L1 L2 s]. Hence, with g = θ̇ (G_yaw·η̇) and ρ = w_P θ̇ (G_t-spin·η̇):
    /// K₁₁ = A D² + w_P E² + (w_b + w_t) r² s², K₁₂ = s (w_P λ E + r (w_b L2 − w_t L1 c)),
    /// K₂₂ = w_P λ² s² + w_b L2² + w_t L1² c², H₁ = E ρ − r s (w_b + w_t) g,
    /// H₂ = λ s ρ + (w_t L1 c − w_b L2) g. The test below checks them against the rows.
    ///
    /// K's entries and det K are polynomials in c alone (s² = 1 − c²), with coefficients formed
    /// once (`ClosedForm`); det K is evaluated by Estrin's scheme, three multiply-adds deep
    /// after c, not six, since the one division waits on it.
    #[inline(always)]
    pub fn accelerations(&self, theta_rad: f64, eta_dot: &Vector2<f64>, force: &Vector2<f64>) -> ([f64; 2], f64) {
        let (l1, l2, r, lambda) = (self.l1, self.l2, self.r, self.l1_l2_over_r);
        let k = &self.closed;
        let (s, c) = crate::math::trig::sin_cos(theta_rad);
        let (u, w) = (eta_dot[0], eta_dot[1]);
        let c2 = c * c;
        let d = l2 + l1 * c;
        let e = l1 + l2 * c;
        let k11 = (k.k11[0] + k.k11[1] * c) + k.k11[2] * c2;
        let k12 = s * (k.k12[0] + k.k12[1] * c);
        let k22 = k.k22[0] + k.k22[1] * c2;
        let rho = w * (k.wp_l1_sq_minus_l2_sq * s * u + k.wp_lambda * e * w);
        let g = -w * (r * e * u + k.l1_l2 * s * w);
        let mut h1 = e * rho - k.r_yaw_sum * s * g;
        let mut h2 = lambda * s * rho + (k.wt_l1 * c - k.wb_l2) * g;
        if self.appendix_rate_weight != 0.0 {
            // D³ times the term the appendix's J̇ drops ([`BodySpeeds::dynamics`]), with
            // ψ̇_b = −(r s φ̇_b + L2 θ̇) / D: −m_t r φ̇_b (r s φ̇_b + L2 θ̇) s D (r E, L1 L2 s).
            let a = self.appendix_rate_weight * u * (r * s * u + l2 * w) * s * d;
            h1 += a * r * e;
            h2 += a * k.l1_l2 * s;
        }
        let d3 = d * d * d;
        let (r1, r2) = (d3 * force[0] - h1, d3 * force[1] - h2);
        let [p0, p1, p2, p3, p4] = k.det;
        let det = (p0 + p1 * c) + c2 * ((p2 + p3 * c) + c2 * p4);
        let inv = (d * det).recip();
        let eta_ddot = [(k22 * r1 - k12 * r2) * inv, (k11 * r2 - k12 * r1) * inv];
        let yaw_rate = -(r * s * u + l2 * w) * det * inv;
        (eta_ddot, yaw_rate)
    }

    /// Reduced kinetic energy ½ η̇ᵀ M̄(θ) η̇ = ½ Σ_i w_i (R_i η̇)² [J].
    pub fn kinetic_energy(&self, theta_rad: f64, eta_dot: &Vector2<f64>) -> f64 {
        let spin = 0.5 * self.base_spin_weight * eta_dot[0] * eta_dot[0];
        spin + self
            .rows(theta_rad)
            .iter()
            .map(|([a, b], w)| 0.5 * w * (a.re * eta_dot[0] + b.re * eta_dot[1]).powi(2))
            .sum::<f64>()
    }
}

/// [`BodySpeeds::dynamics`] of `v`, compiling it on the way (for one-off evaluations).
pub fn reduced_dynamics(v: &Vehicle, theta_rad: f64, eta_dot: &Vector2<f64>) -> ReducedDynamics {
    BodySpeeds::new(v).dynamics(theta_rad, eta_dot)
}

/// [`BodySpeeds::kinetic_energy`] of `v` [J].
pub fn reduced_kinetic_energy(v: &Vehicle, theta_rad: f64, eta_dot: &Vector2<f64>) -> f64 {
    BodySpeeds::new(v).kinetic_energy(theta_rad, eta_dot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::builtin;

    /// The simulator's one-division form equals solving M̄ η̈ = Γ̄ − C̄ η̇ from [`BodySpeeds::dynamics`]:
    /// two orderings of ~60 flops, so agreement to 1e-12 relative (1/D up to ~20/(L1 + L2) here).
    #[test]
    fn accelerations_solve_the_reduced_equations() {
        for rate in [ConstraintRate::Exact, ConstraintRate::Appendix] {
            accelerations_solve_the_reduced_equations_with(
                builtin::articulated_inspection().with_constraint_rate(rate),
            );
        }
    }

    fn accelerations_solve_the_reduced_equations_with(mut v: Vehicle) {
        for (l1, l2) in [(0.28, 0.28), (0.31, 0.22), (0.2, 0.35)] {
            (v.base.joint_to_axle_m, v.trailer.joint_to_axle_m) = (l1, l2);
            let k = BodySpeeds::new(&v);
            for i in 0..40 {
                let theta = -2.6 + 0.13 * i as f64;
                if v.singularity_distance_m(theta).abs() < 0.05 * (l1 + l2) {
                    continue;
                }
                let eta_dot = Vector2::new(1.7 - 0.1 * i as f64, -0.9 + 0.05 * i as f64);
                let force = Vector2::new(0.8, -0.3 + 0.02 * i as f64);
                let d = k.dynamics(theta, &eta_dot);
                let expect = d.mass.lu().solve(&(force - d.bias)).unwrap();
                let (got, yaw) = k.accelerations(theta, &eta_dot, &force);
                let scale = expect.abs().max().max(1.0);
                assert!((got[0] - expect[0]).abs() < 1e-12 * scale && (got[1] - expect[1]).abs() < 1e-12 * scale);
                assert!((yaw - d.yaw_rate_rad_s).abs() < 1e-12 * d.yaw_rate_rad_s.abs().max(1.0));
            }
        }
    }
}
