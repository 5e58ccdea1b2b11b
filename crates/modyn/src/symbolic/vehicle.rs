//! The center-articulated vehicle's reduced equations of motion (seed 001, eq 27) in closed
//! form, for general L1, L2: M̄ = JᵀMJ and C̄ = JᵀMJ̇ + JᵀCJ as rational functions of θ.
//!
//! The same steps as the numeric Lagrange route ([`crate::dynamics::vehicle`]), in the algebra:
//! 1. T(q, q̇) of eqs 13-15 over q = [x_b, y_b, ψ_b, θ, φ_b, φ_t], the trailer's velocity the
//!    time derivative of its position (eq 5); M = ∂²T/∂q̇² and the Christoffel C.
//! 2. A(q) = ∂(contact velocities)/∂q̇ (eqs 8, 9, 21), split into the dependent columns A_d
//!    (x_b, y_b, ψ_b, φ_t) and the independent ones A_η (η = [φ_b, θ], eq 24).
//! 3. The algebra has no division, so J is solved by Cramer's rule: J = Jn / Δ with
//!    Δ = det A_d (it comes out as −r (L2 + L1 cos θ): the singularity of eq 23) and
//!    Jn = [−adj(A_d) A_η; Δ I] (rows reordered to q).
//! 4. q̇ = J η̇ is substituted into C, and J̇ = (J̇n Δ − Jn Δ̇) / Δ² along it (J̇n and Δ̇ are linear in
//!    q̇, so each brings one more 1/Δ). Then
//!    M̄ = Jnᵀ M Jn / Δ²,  C̄ = (Jnᵀ M (J̇n Δ − Jn Δ̇) + Δ Jnᵀ C Jn) / Δ⁴, all numerators over η̇.
//! 5. The heading ψ_b cancels by sin² + cos² = 1 (checked: an error otherwise); a power of r
//!    common to every numerator and the denominator is cancelled.
//!
//! Every entry of M̄ shares one denominator, and every entry of C̄ another; both are powers of
//! −r (L2 + L1 cos θ) up to a power of r.

use super::derive::{Param, ParamKind, SymbolicError, Symbols, christoffel, mass_matrix};
use super::expr::{Expr, Monomial, Var, VarKind};
use super::rational::Rational;
use crate::model::{JointKind, Vehicle, WheelEnergy};

/// Full coordinates (eq 17), as in [`crate::dynamics::vehicle`].
const X: usize = 0;
const Y: usize = 1;
const PSI: usize = 2;
const THETA: usize = 3;
const PHI_B: usize = 4;
const PHI_T: usize = 5;
/// Dependent and independent coordinates (eq 24: η = [φ_b, θ]).
const DEPENDENT: [usize; 4] = [X, Y, PSI, PHI_T];
const INDEPENDENT: [usize; 2] = [PHI_B, THETA];

/// The reduced equations M̄(θ) η̈ + C̄(θ, η̇) η̇ = Jᵀ Γ in closed form, η = [φ_b, θ].
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleEquations {
    /// Model name.
    pub model: String,
    /// Parameters, and the reduced coordinates [phi_b, theta] (indices 0 and 1 of every
    /// variable in the expressions below).
    pub symbols: Symbols,
    /// Numerators of M̄ (2 × 2) [kg·m² × the denominator].
    pub mass: Vec<Vec<Expr>>,
    /// The denominator of every entry of M̄.
    pub mass_denominator: Expr,
    /// Numerators of C̄ (2 × 2), linear in η̇ [kg·m²/s × the denominator].
    pub coriolis: Vec<Vec<Expr>>,
    /// The denominator of every entry of C̄.
    pub coriolis_denominator: Expr,
    /// Δ = det A_d, the determinant of the constraints' dependent columns (in θ).
    pub constraint_determinant: Expr,
    /// D = L2 + L1 cos θ, the distance of eqs 10-12 and 23.
    pub distance: Expr,
    /// (a, b) with [`VehicleEquations::mass_denominator`] = r^a D^b, when Δ = −r D (always, for
    /// this model; checked), for printing.
    pub mass_denominator_form: Option<(u32, u32)>,
    /// (a, b) with [`VehicleEquations::coriolis_denominator`] = r^a D^b, as above.
    pub coriolis_denominator_form: Option<(u32, u32)>,
}

struct Table(Vec<Param>);

impl Table {
    fn push(&mut self, name: &str, latex: &str, kind: ParamKind, value: f64) -> Expr {
        self.0.push(Param { name: name.into(), latex: latex.into(), kind, value });
        Expr::var(Var::param(self.0.len() - 1))
    }
}

fn v(x: Var) -> Expr {
    Expr::var(x)
}

/// det of a square matrix of expressions by cofactor expansion along the first row (n ≤ 4 here).
fn det(a: &[Vec<Expr>]) -> Expr {
    match a.len() {
        0 => Expr::int(1),
        1 => a[0][0].clone(),
        n => (0..n).fold(Expr::zero(), |acc, j| {
            let term = a[0][j].mul(&det(&minor(a, 0, j)));
            if j % 2 == 0 { acc.add(&term) } else { acc.sub(&term) }
        }),
    }
}

/// `a` without row `r` and column `c`.
fn minor(a: &[Vec<Expr>], r: usize, c: usize) -> Vec<Vec<Expr>> {
    a.iter()
        .enumerate()
        .filter(|&(i, _)| i != r)
        .map(|(_, row)| row.iter().enumerate().filter(|&(j, _)| j != c).map(|(_, e)| e.clone()).collect())
        .collect()
}

/// adj(a)_ij = (−1)^(i+j) det(minor_ji).
fn adjugate(a: &[Vec<Expr>]) -> Vec<Vec<Expr>> {
    let n = a.len();
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let d = det(&minor(a, j, i));
                    if (i + j) % 2 == 0 { d } else { d.neg() }
                })
                .collect()
        })
        .collect()
}

fn mat_mul(a: &[Vec<Expr>], b: &[Vec<Expr>]) -> Vec<Vec<Expr>> {
    a.iter()
        .map(|row| {
            (0..b[0].len())
                .map(|j| row.iter().zip(b).fold(Expr::zero(), |acc, (x, br)| acc.add(&x.mul(&br[j]))))
                .collect()
        })
        .collect()
}

fn transpose(a: &[Vec<Expr>]) -> Vec<Vec<Expr>> {
    (0..a[0].len()).map(|j| a.iter().map(|row| row[j].clone()).collect()).collect()
}

fn map(a: &[Vec<Expr>], f: impl Fn(&Expr) -> Expr) -> Vec<Vec<Expr>> {
    a.iter().map(|row| row.iter().map(&f).collect()).collect()
}

/// Derives the reduced M̄ and C̄ of `vehicle` (eq 27) in closed form.
///
/// ```
/// let robot = modyn::input::builtin::articulated_inspection();
/// let eq = modyn::symbolic::derive_vehicle(&robot).unwrap();
/// let text = modyn::symbolic::format_vehicle(&eq, modyn::symbolic::Notation::Text, true);
/// assert!(!text.is_empty());
/// ```
pub fn derive_vehicle(vehicle: &Vehicle) -> Result<VehicleEquations, SymbolicError> {
    let mut t = Table(Vec::new());
    let m_b = t.push("m_b", "m_b", ParamKind::Mass, vehicle.base.mass_kg);
    let i_b = t.push("I_b", "I_b", ParamKind::Inertia, vehicle.base.yaw_inertia_kg_m2);
    let m_t = t.push("m_t", "m_t", ParamKind::Mass, vehicle.trailer.mass_kg);
    let i_t = t.push("I_t", "I_t", ParamKind::Inertia, vehicle.trailer.yaw_inertia_kg_m2);
    let l1 = t.push("L1", "L_1", ParamKind::Length, vehicle.l1());
    let l2 = t.push("L2", "L_2", ParamKind::Length, vehicle.l2());
    let r = t.push("r", "r", ParamKind::Length, vehicle.wheels.radius_m);
    // the wheels' ½ k_w (φ̇_b² + φ̇_t²)
    let k_w = match vehicle.wheel_energy {
        WheelEnergy::Inertia => t
            .push("I_w", "I_w", ParamKind::Inertia, vehicle.wheels.axle_inertia_kg_m2)
            .scale(Rational::int(i64::from(vehicle.wheels.count_per_module))),
        WheelEnergy::Appendix => t.push("m_w", "m_w", ParamKind::Mass, vehicle.wheels.mass_kg).scale(Rational::int(2)),
    };
    for p in &t.0 {
        if !p.value.is_finite() {
            return Err(SymbolicError::NotFinite { module: vehicle.name.clone(), what: p.name.clone() });
        }
    }
    let r_index = t.0.iter().position(|p| p.name == "r").unwrap_or(0);

    // 1. T(q, q̇): sin and cos of ψ_b + θ expanded
    let (s1, c1, s2, c2) = (v(Var::sin(PSI)), v(Var::cos(PSI)), v(Var::sin(THETA)), v(Var::cos(THETA)));
    let s12 = s1.mul(&c2).add(&c1.mul(&s2));
    let c12 = c1.mul(&c2).sub(&s1.mul(&s2));
    let trailer =
        [v(Var::q(X)).sub(&c1.mul(&l1)).sub(&c12.mul(&l2)), v(Var::q(Y)).sub(&s1.mul(&l1)).sub(&s12.mul(&l2))];
    // positions contain no rates, so their time derivatives exist
    let [vx_t, vy_t] = trailer.map(|p| p.time_derivative().unwrap_or_default());
    let qd = |i| v(Var::qd(i));
    let sq = |e: &Expr| e.mul(e);
    let yaw_t = qd(PSI).add(&qd(THETA));
    let kinetic = m_b
        .mul(&sq(&qd(X)).add(&sq(&qd(Y))))
        .add(&i_b.mul(&sq(&qd(PSI))))
        .add(&m_t.mul(&sq(&vx_t).add(&sq(&vy_t))))
        .add(&i_t.mul(&sq(&yaw_t)))
        .add(&k_w.mul(&sq(&qd(PHI_B)).add(&sq(&qd(PHI_T)))))
        .scale(Rational::new(1, 2));
    let mass = mass_matrix(&kinetic, 6);
    let coriolis = christoffel(&mass);

    // 2. the constraints and A(q)
    let contact = [
        s1.neg().mul(&qd(X)).add(&c1.mul(&qd(Y))),
        c1.mul(&qd(X)).add(&s1.mul(&qd(Y))).sub(&r.mul(&qd(PHI_B))),
        s12.neg().mul(&vx_t).add(&c12.mul(&vy_t)),
        c12.mul(&vx_t).add(&s12.mul(&vy_t)).sub(&r.mul(&qd(PHI_T))),
    ];
    let a: Vec<Vec<Expr>> = contact.iter().map(|c| (0..6).map(|k| c.diff(Var::qd(k))).collect()).collect();
    let a_dep: Vec<Vec<Expr>> = a.iter().map(|row| DEPENDENT.iter().map(|&k| row[k].clone()).collect()).collect();
    let a_eta: Vec<Vec<Expr>> = a.iter().map(|row| INDEPENDENT.iter().map(|&k| row[k].clone()).collect()).collect();

    // 3. J = Jn / Δ
    let delta = det(&a_dep);
    let dep = map(&mat_mul(&adjugate(&a_dep), &a_eta), Expr::neg);
    let mut jn = vec![vec![Expr::zero(); 2]; 6];
    for (i, &d) in DEPENDENT.iter().enumerate() {
        jn[d] = dep[i].clone();
    }
    for (col, &k) in INDEPENDENT.iter().enumerate() {
        jn[k][col] = delta.clone();
    }

    // 4. q̇ := Jn η̇ (the η̇ are the rates of φ_b and θ; the division by Δ is accounted for below)
    let eta_dot = [qd(PHI_B), qd(THETA)];
    let rates: Vec<Expr> = jn.iter().map(|row| row[0].mul(&eta_dot[0]).add(&row[1].mul(&eta_dot[1]))).collect();
    let along = |e: &Expr| e.compose(|x| (x.kind == VarKind::Rate).then(|| rates[x.index as usize].clone()));
    // d/dt of a function of q, the rates then replaced (the result still to be divided by Δ)
    let rate_of = |e: &Expr| along(&e.time_derivative().unwrap_or_default());
    let jn_dot = map(&jn, rate_of);
    let delta_dot = rate_of(&delta);
    let jnt = transpose(&jn);
    let mass_bar = mat_mul(&mat_mul(&jnt, &mass), &jn);
    let jdot_num: Vec<Vec<Expr>> = jn_dot
        .iter()
        .zip(&jn)
        .map(|(a, b)| a.iter().zip(b).map(|(x, y)| x.mul(&delta).sub(&y.mul(&delta_dot))).collect())
        .collect();
    let c_along = map(&coriolis, along);
    let coriolis_bar: Vec<Vec<Expr>> = mat_mul(&mat_mul(&jnt, &mass), &jdot_num)
        .iter()
        .zip(&mat_mul(&mat_mul(&jnt, &c_along), &jn))
        .map(|(a, b)| a.iter().zip(b).map(|(x, y)| x.add(&delta.mul(y))).collect())
        .collect();
    let pow = |e: &Expr, k: usize| (0..k).fold(Expr::int(1), |acc, _| acc.mul(e));

    // 5. only θ and η̇ may remain; rename to the reduced coordinates (φ_b → 0, θ → 1)
    let reduced = |e: &Expr| -> Result<Expr, SymbolicError> {
        let ok = std::cell::Cell::new(true);
        let out = e.compose(|x| {
            let to = match (x.kind, x.index as usize) {
                (VarKind::Param, _) => return None,
                (VarKind::Rate, PHI_B) => Var::qd(0),
                (VarKind::Rate, THETA) => Var::qd(1),
                (VarKind::Sin, THETA) => Var::sin(1),
                (VarKind::Cos, THETA) => Var::cos(1),
                _ => {
                    ok.set(false);
                    return None;
                }
            };
            Some(Expr::var(to))
        });
        if !ok.get() {
            Err(SymbolicError::NotReduced(vehicle.name.clone()))
        } else if out.overflowed() {
            Err(SymbolicError::Overflow(format!("{} (reduced forms)", vehicle.name)))
        } else {
            Ok(out)
        }
    };
    let finish = |num: &[Vec<Expr>], den: Expr| -> Result<(Vec<Vec<Expr>>, Expr, u32), SymbolicError> {
        let num: Vec<Vec<Expr>> = num.iter().map(|row| row.iter().map(&reduced).collect()).collect::<Result<_, _>>()?;
        let den = reduced(&den)?;
        cancel_power(num, den, Var::param(r_index))
    };
    // D in the reduced coordinates, and whether Δ = −r D (so that Δ^k / r^c = r^(k−c) D^k, k even)
    let distance = l2.add(&l1.mul(&Expr::var(Var::cos(1))));
    let regular = reduced(&delta)? == r.mul(&distance).neg();
    let l2_var = Var::param(t.0.iter().position(|p| p.name == "L2").unwrap_or(0));
    // then the powers of D that divide every numerator (exact division: D is monic in L2)
    let simplify = |num: &[Vec<Expr>], k: u32| -> Result<Reduced, SymbolicError> {
        let (mut num, mut den, cancelled) = finish(num, pow(&delta, k as usize))?;
        if !regular || cancelled > k {
            return Ok((num, den, None));
        }
        let (a, mut b) = (k - cancelled, k);
        while b > 0 {
            let divided: Option<Vec<Vec<Expr>>> =
                num.iter().map(|row| row.iter().map(|e| divide_monic(e, l2_var, &distance)).collect()).collect();
            let Some(divided) = divided else { break };
            num = divided;
            b -= 1;
        }
        if b < k {
            den = pow(&r, a as usize).mul(&pow(&distance, b as usize));
        }
        Ok((num, den, Some((a, b))))
    };
    let (mass_num, mass_den, mass_form) = simplify(&mass_bar, 2)?;
    let (cor_num, cor_den, cor_form) = simplify(&coriolis_bar, 4)?;
    let params = t.0;
    Ok(VehicleEquations {
        model: vehicle.name.clone(),
        symbols: Symbols {
            params,
            coordinates: vec!["phi_b".into(), "theta".into()],
            kinds: vec![JointKind::Rotation, JointKind::Rotation],
        },
        mass: mass_num,
        mass_denominator: mass_den,
        coriolis: cor_num,
        coriolis_denominator: cor_den,
        constraint_determinant: reduced(&delta)?,
        distance,
        mass_denominator_form: mass_form,
        coriolis_denominator_form: cor_form,
    })
}

/// Numerators, their common denominator, and (a, b) when that is r^a D^b.
type Reduced = (Vec<Vec<Expr>>, Expr, Option<(u32, u32)>);

/// p / d for a `d` = x + (terms free of x), when d divides p exactly; `None` otherwise. The
/// division algorithm in x: d is monic in x, so quotient and remainder are unique over the
/// canonical coefficient ring, and the remainder is 0 exactly when d divides p.
fn divide_monic(p: &Expr, x: Var, d: &Expr) -> Option<Expr> {
    let (mut rem, mut q) = (p.clone(), Expr::zero());
    let one_x = Monomial::var(x);
    loop {
        let Some(k) = rem.terms().iter().map(|(m, _)| m.exponent(x)).max() else { return Some(q) };
        if k == 0 {
            return None;
        }
        let lead = Expr::from_terms(
            rem.terms().iter().filter(|(m, _)| m.exponent(x) == k).map(|(m, c)| (m.div(&one_x), *c)).collect(),
        );
        rem = rem.sub(&lead.mul(d));
        q = q.add(&lead);
    }
}

/// Cancels the highest power of `x` that divides every numerator and the denominator; also
/// returns that power.
fn cancel_power(num: Vec<Vec<Expr>>, den: Expr, x: Var) -> Result<(Vec<Vec<Expr>>, Expr, u32), SymbolicError> {
    let power = |e: &Expr| e.terms().iter().map(|(m, _)| m.exponent(x)).min();
    let k = num.iter().flatten().filter(|e| !e.is_zero()).chain([&den]).filter_map(power).min().unwrap_or(0);
    let d = Monomial::var(x);
    let divide = |e: &Expr| {
        let raw = e.terms().iter().map(|(m, c)| ((0..k).fold(m.clone(), |m, _| m.div(&d)), *c)).collect();
        Expr::from_terms(raw)
    };
    Ok((num.iter().map(|row| row.iter().map(divide).collect()).collect(), divide(&den), k))
}

impl VehicleEquations {
    /// `e` at η = [φ_b, θ], η̇ with the model's parameter values.
    pub fn eval(&self, e: &Expr, eta: &[f64; 2], eta_dot: &[f64; 2]) -> f64 {
        e.eval(&|x| self.symbols.value(x, eta, eta_dot, &[0.0, 0.0]))
    }

    /// M̄, C̄ and g = 0 for code generation ([`super::emit()`]): each matrix its numerators
    /// times one reciprocal of their common denominator; with `numeric` the model's values are
    /// folded in.
    pub fn code(&self, numeric: bool) -> super::emit::EomCode {
        use super::emit::{Entries, sym_of};
        use super::trace::{Sym, record_simplified};
        let values = self.symbols.values();
        let values = numeric.then_some(values.as_slice());
        let ((mass, coriolis, zero), program) = record_simplified(|| {
            let over = |rows: &[Vec<Expr>], den: &Expr| -> Vec<Vec<Sym>> {
                let inv = sym_of(den, values).recip();
                rows.iter().map(|row| row.iter().map(|e| sym_of(e, values) * inv).collect()).collect()
            };
            let zero = <Sym as num_traits::Zero>::zero();
            (over(&self.mass, &self.mass_denominator), over(&self.coriolis, &self.coriolis_denominator), zero)
        });
        super::emit::EomCode {
            model: self.model.clone(),
            equation: "Reduced equations (seed 001, eq 27), q = eta = [phi_b, theta]: \
                       M_bar(q) qdd + C_bar(q, qd) qd = J^T Gamma (gravity is 0: the vehicle moves in a plane)",
            symbols: self.symbols.clone(),
            numeric,
            program,
            mass: Entries { rows: mass, vector: false },
            coriolis: Entries { rows: coriolis, vector: false },
            gravity: Entries { rows: vec![vec![zero]; 2], vector: true },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_division_by_a_linear_monic_divisor() {
        let (a, b, c) = (Expr::var(Var::param(0)), Expr::var(Var::param(1)), Expr::var(Var::cos(0)));
        let d = a.add(&b.mul(&c)); // a + b cos q, monic in a
        let q = a.mul(&a).sub(&c).add(&b.mul(&Expr::var(Var::sin(0))));
        assert_eq!(divide_monic(&q.mul(&d), Var::param(0), &d), Some(q.clone()));
        // (a + b cos q)² / (a + b cos q), through cos² = 1 − sin²
        assert_eq!(divide_monic(&d.mul(&d), Var::param(0), &d), Some(d.clone()));
        // not divisible: a remainder free of a is left
        assert_eq!(divide_monic(&q.mul(&d).add(&b), Var::param(0), &d), None);
        assert_eq!(divide_monic(&Expr::zero(), Var::param(0), &d), Some(Expr::zero()));
    }

    #[test]
    fn cramer_solves_a_small_system() {
        // adj(A) A = det(A) I for a 3 × 3 matrix of symbols and sines
        let x = |k| Expr::var(Var::param(k));
        let a = vec![
            vec![x(0), x(1), Expr::var(Var::sin(0))],
            vec![Expr::var(Var::cos(0)), x(2), x(3)],
            vec![x(4), Expr::int(2), x(5)],
        ];
        let product = mat_mul(&adjugate(&a), &a);
        let d = det(&a);
        for (i, row) in product.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                assert_eq!(*e, if i == j { d.clone() } else { Expr::zero() });
            }
        }
    }
}
