//! Seed 000 (the TRTTR demining arm) as printed: its symbols and its kinetic energies and
//! equations of motion (eqs 17, 19 with the c_ij after eq 17, 23) transcribed once, in the
//! paper's own symbols, as symbolic expressions ([`paper`]); eq 23 evaluated numerically from
//! that one transcription ([`eq23`], [`eq23_with`]); and section 4's printed inputs and Table 1
//! ([`table1`]).
//!
//! These are the things being checked, never a source of results: docs/errata.md (E000-1 …
//! E000-7) says what is wrong with each, and `report::paper000_eom` derives the findings.

use crate::dynamics::chain::{Workspace, rnea};
use crate::model::{Chain, ChainModel, ChainState, JointKind};
use crate::symbolic::compare::{TermComparison, compare};
use crate::symbolic::{Expr, Param, ParamKind, Rational, SymbolicError, Symbols, Var, VarKind, derive_chain, lagrange};

pub mod table1;

/// g in the paper's P_i = m_i g (eq 30: "g = 9.8 m/s2") [m/s²].
pub const PAPER_G: f64 = 9.8;

/// The paper's symbols and formulas.
#[derive(Debug, Clone)]
pub struct Paper {
    /// m1..m5, J2..J5, l3..l5; coordinates v1, q1, v2, v3, q2 (the order of eq 23's rows).
    pub symbols: Symbols,
    /// Eq 17's kinetic energy (its readable terms; the stray "+ m5 l5² + m_" is left out).
    pub eq17: Expr,
    /// Eq 19's kinetic energy with the coefficients c_ij as printed after eq 17.
    pub eq19: Expr,
    /// Eq 23's left-hand sides, one per coordinate.
    pub eq23: Vec<Expr>,
}

/// Parameter names of the paper, in table order: masses, the moments of inertia J_Δ1^(2),
/// J_Δ1^(3), J_O41^(4), J_O51^(5), and the lengths l3, l4, l5.
pub const NAMES: [(&str, &str, ParamKind); 12] = [
    ("m1", "m_1", ParamKind::Mass),
    ("m2", "m_2", ParamKind::Mass),
    ("m3", "m_3", ParamKind::Mass),
    ("m4", "m_4", ParamKind::Mass),
    ("m5", "m_5", ParamKind::Mass),
    ("J2", "J_{\\Delta_1}^{(2)}", ParamKind::Inertia),
    ("J3", "J_{\\Delta_1}^{(3)}", ParamKind::Inertia),
    ("J4", "J_{O_{4_1}}^{(4)}", ParamKind::Inertia),
    ("J5", "J_{O_{5_1}}^{(5)}", ParamKind::Inertia),
    ("l3", "l_3", ParamKind::Length),
    ("l4", "l_4", ParamKind::Length),
    ("l5", "l_5", ParamKind::Length),
];

/// Coordinates in eq 23's row order.
pub const COORDINATES: [(&str, JointKind); 5] = [
    ("v1", JointKind::Translation),
    ("q1", JointKind::Rotation),
    ("v2", JointKind::Translation),
    ("v3", JointKind::Translation),
    ("q2", JointKind::Rotation),
];

const V1: usize = 0;
const Q1: usize = 1;
const V2: usize = 2;
const V3: usize = 3;
const Q2: usize = 4;

/// The paper's formulas, transcribed from seed 000 (eqs 17, 19 with the c_ij after eq 17, 23).
pub fn paper() -> Paper {
    let symbols = Symbols {
        params: NAMES
            .iter()
            .map(|&(name, latex, kind)| Param { name: name.into(), latex: latex.into(), kind, value: f64::NAN })
            .collect(),
        coordinates: COORDINATES.iter().map(|c| c.0.to_string()).collect(),
        kinds: COORDINATES.iter().map(|c| c.1).collect(),
    };
    let p = |name: &str| Expr::var(Var::param(NAMES.iter().position(|n| n.0 == name).unwrap_or(0)));
    let (m1, m2, m3, m4, m5) = (p("m1"), p("m2"), p("m3"), p("m4"), p("m5"));
    let (j2, j3, j4, j5, l3, l4, l5) = (p("J2"), p("J3"), p("J4"), p("J5"), p("l3"), p("l4"), p("l5"));
    let q = |i| Expr::var(Var::q(i));
    let (d, dd) = (|i| Expr::var(Var::qd(i)), |i| Expr::var(Var::qdd(i)));
    let (s, c) = (|i| Expr::var(Var::sin(i)), |i| Expr::var(Var::cos(i)));
    let sum = |xs: &[&Expr]| xs.iter().fold(Expr::zero(), |a, x| a.add(x));
    let sq = |x: &Expr| x.mul(x);
    let half = Rational::new(1, 2);
    let two = Rational::int(2);
    let rho3 = l3.add(&q(V2)); // l3 + v2
    let rho4 = l4.add(&q(V3)); // l4 + v3
    let c11 = sum(&[&m1, &m2, &m3, &m4, &m5]);
    let c33 = sum(&[&m3, &m4, &m5]);
    let c44 = m4.add(&m5);
    let c22 = sum(&[&j2, &j3, &m3.mul(&sq(&rho3))]);
    let c55_17 = sum(&[&j4, &j5, &m4.mul(&sq(&rho4)), &m5.mul(&sq(&l5))]);
    // printed after eq 17: m5 l5^5
    let c55_19 = sum(&[&j4, &j5, &m4.mul(&sq(&rho4)), &m5.mul(&sq(&l5).mul(&sq(&l5)).mul(&l5))]);
    let c13 = m3.mul(&c(Q1));
    let c12 = m3.mul(&rho3).mul(&s(Q1)).neg();
    let c34 = c44.mul(&c(Q2));
    let arm = m4.mul(&rho4).add(&m5.mul(&l5)); // m4 (l4 + v3) + m5 l5
    let c35 = arm.mul(&s(Q2)).neg();
    let energy = |c55: &Expr| {
        sum(&[
            &c11.mul(&sq(&d(V1))),
            &c33.mul(&sq(&d(V2))),
            &c44.mul(&sq(&d(V3))),
            &c22.mul(&sq(&d(Q1))),
            &c55.mul(&sq(&d(Q2))),
            &c13.mul(&d(V1)).mul(&d(V2)).scale(two),
            &c12.mul(&d(V1)).mul(&d(Q1)).scale(two),
            &c34.mul(&d(V2)).mul(&d(V3)).scale(two),
            &c35.mul(&d(V2)).mul(&d(Q2)).scale(two),
        ])
        .scale(half)
    };
    // eq 23, left-hand sides as printed
    let eq23 = vec![
        sum(&[
            &c11.mul(&dd(V1)),
            &m3.mul(&d(V1)).mul(&d(V2)).mul(&s(Q1)).neg(),
            &m3.mul(&rho3).mul(&d(V1)).mul(&d(Q1)).mul(&c(Q1)).neg(),
        ]),
        c22.mul(&dd(Q1)).add(&m3.mul(&rho3).mul(&d(V1)).mul(&d(Q1)).mul(&c(Q1))),
        sum(&[
            &c33.mul(&dd(V2)),
            &m3.mul(&d(V1)).mul(&d(V2)).mul(&s(Q1)).neg(),
            &c44.mul(&d(V2)).mul(&d(V3)).mul(&s(Q2)).neg(),
            &arm.mul(&d(V2)).mul(&d(Q2)).mul(&c(Q2)).neg(),
        ]),
        c44.mul(&dd(V3)).sub(&c44.mul(&d(V2)).mul(&d(V3)).mul(&s(Q2))),
        c55_17.mul(&dd(Q2)).sub(&arm.mul(&d(V2)).mul(&d(Q2)).mul(&c(Q2))),
    ];
    Paper { symbols, eq17: energy(&c55_17), eq19: energy(&c55_19), eq23 }
}

/// The paper's parameter values taken from `chain` (`models/trttr-demining.toml`'s masses, l3,
/// and J_Δ1^(2), J_Δ1^(3): the first two rotation modules' inertias about the vertical); l4, l5,
/// J4, J5 have no counterpart in the model (E000-3) and are 0: their terms carry q̇2 or q̈2
/// (eq 23's last two rows and the v̇2 q̇2 term of the third), which the operating point of
/// section 4 sets to zero.
fn chain_values(c: &Chain) -> [f64; 12] {
    let m = |i: usize| c.modules[i].body.mass_kg;
    let (j2, j3) = (c.modules[1].body.inertia_kg_m2[(2, 2)], c.modules[2].body.inertia_kg_m2[(2, 2)]);
    [m(0), m(1), m(2), m(3), m(4), j2, j3, 0.0, 0.0, c.modules[2].placement_m.y, 0.0, 0.0]
}

/// Eq 23's left-hand sides as printed, evaluated at `state` with parameter values `params` (in
/// [`NAMES`]' order) [N | N·m].
pub fn eq23_with(params: &[f64; 12], state: &ChainState) -> [f64; 5] {
    let value = |v: Var| {
        let i = v.index as usize;
        match v.kind {
            VarKind::Param => params[i],
            VarKind::Coordinate => state.q[i],
            VarKind::Sin => state.q[i].sin(),
            VarKind::Cos => state.q[i].cos(),
            VarKind::Rate => state.qd[i],
            VarKind::Acceleration => state.qdd[i],
        }
    };
    let eq = paper().eq23;
    std::array::from_fn(|k| eq[k].eval(&value))
}

/// Eq 23 as printed for `chain` (five modules) at `state`, its first row with the weights Σ m_i g
/// of its right-hand side moved over (eq 22: the F1 it implies) [N | N·m].
pub fn eq23(chain: &Chain, state: &ChainState) -> [f64; 5] {
    assert_eq!(chain.dof(), 5, "eq 23 is the five-module TRTTR chain's");
    let mut rows = eq23_with(&chain_values(chain), state);
    rows[0] += chain.total_mass_kg() * PAPER_G;
    rows
}

/// One row of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Coordinate name.
    pub coordinate: String,
    /// Generalized force of the exact model, RNEA [N | N·m].
    pub exact: f64,
    /// The paper's eq 23 (its left-hand side; for v1 plus Σ P_i, i.e. the F1 it implies) [N | N·m].
    pub paper: f64,
}

/// The model's parameters that are the paper's symbols, for `models/trttr-demining.toml` (its
/// header explains the correspondence; modules 4 and 5 have no counterpart, E000-3).
const MODEL_TO_PAPER: [(&str, &str); 8] = [
    ("m_v1", "m1"),
    ("m_q1", "m2"),
    ("m_v2", "m3"),
    ("m_v3", "m4"),
    ("m_q2", "m5"),
    ("I_q1_zz", "J2"),
    ("I_v2_zz", "J3"),
    ("l_v2_y", "l3"),
];

/// Seed 000's equations of motion checked by the symbolic layer, term by term (what
/// `report::paper000_eom` writes and docs/errata.md carries).
#[derive(Debug, Clone)]
pub struct EomChecks {
    /// The transcription.
    pub paper: Paper,
    /// Each row of eq 23 against Lagrange's equation (eq 1) applied to the paper's own eq 17.
    pub eq23_vs_lagrange: Vec<Vec<TermComparison>>,
    /// Eq 19 (the c_ij printed after eq 17) against eq 17.
    pub eq19_vs_eq17: Vec<TermComparison>,
    /// The kinetic energy modyn derives from the model file, in the paper's symbols where they
    /// exist ([`MODEL_TO_PAPER`]), against eq 17.
    pub model_vs_eq17: Vec<TermComparison>,
    /// The paper's symbols and the model's others, for printing `model_vs_eq17`.
    pub model_symbols: Symbols,
}

/// The checks of [`EomChecks`] for the TRTTR chain `chain` (the shipped `trttr-demining`).
pub fn eom_checks(chain: &Chain) -> Result<EomChecks, SymbolicError> {
    let paper = paper();
    let derived = lagrange(&paper.eq17, COORDINATES.len());
    let eq23_vs_lagrange = derived.iter().zip(&paper.eq23).map(|(d, p)| compare(d, p)).collect();
    let eq19_vs_eq17 = compare(&paper.eq17, &paper.eq19);
    let eq = derive_chain(chain)?;
    let mut symbols = paper.symbols.clone();
    let mut map: Vec<usize> = Vec::new();
    for p in &eq.symbols.params {
        let paper_name = MODEL_TO_PAPER.iter().find(|(m, _)| *m == p.name).map(|(_, q)| *q);
        match paper_name.and_then(|q| symbols.param(q)) {
            Some(k) => map.push(k),
            None => {
                symbols.params.push(p.clone());
                map.push(symbols.params.len() - 1);
            }
        }
    }
    let model_t =
        eq.kinetic_energy.compose(|v| (v.kind == VarKind::Param).then(|| Expr::var(Var::param(map[v.index as usize]))));
    let model_vs_eq17 = compare(&model_t, &paper.eq17);
    Ok(EomChecks { paper, eq23_vs_lagrange, eq19_vs_eq17, model_vs_eq17, model_symbols: symbols })
}

/// Eq 29's axial force F_sb along an inverse-dynamics run, as printed: eq 23's first row with
/// the weights (eq 22) plus Table 1's guide friction F_f [N].
pub fn eq29_along(chain: &Chain, run: &crate::motion::inverse::InverseRun) -> Vec<f64> {
    let mut state = ChainState::zero(chain.dof());
    (0..run.t_s.len())
        .map(|k| {
            for (i, m) in run.modules.iter().enumerate() {
                (state.q[i], state.qd[i], state.qdd[i]) = (m.position[k], m.velocity[k], m.acceleration[k]);
            }
            eq23(chain, &state)[0] + table1::INPUTS.guide_friction_n()
        })
        .collect()
}

/// The exact model's generalized forces (RNEA) beside eq 23's, at `point`.
pub fn beside_exact(model: &ChainModel, point: &ChainState) -> Vec<Row> {
    let chain = model.chain();
    assert_eq!(chain.dof(), 5, "the TRTTR comparison needs the five-module chain");
    assert_eq!(point.q.len(), 5, "a state of the five-module chain");
    let mut ws = Workspace::new(model);
    let tau = rnea(model, &mut ws, &point.q, &point.qd, &point.qdd).clone();
    let paper = eq23(chain, point);
    chain
        .modules
        .iter()
        .enumerate()
        .map(|(i, m)| Row { coordinate: m.name.clone(), exact: tau[i], paper: paper[i] })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq_19_with_eq_17s_c55_is_eq_17() {
        // the two transcriptions differ exactly in c55's m5 l5^5
        let diff = eom_checks(&crate::input::builtin::trttr_demining()).unwrap().eq19_vs_eq17;
        let differing: Vec<_> =
            diff.iter().filter(|t| t.verdict != crate::symbolic::compare::Verdict::Agrees).collect();
        assert_eq!(differing.len(), 1);
        let qd2 = crate::symbolic::Monomial::var(Var::qd(4)); // q2, the fifth coordinate
        assert_eq!(differing[0].key, qd2.mul(&qd2));
    }

    /// Eq 23's rows typed in by hand at a state with every rate and acceleration non-zero, against
    /// the evaluation of the transcription (which `report::paper000_eom` checks symbol by symbol
    /// against Lagrange's equation): the same expressions, so ~1e-15 relative.
    #[test]
    fn eq23_evaluates_the_printed_rows() {
        let chain = crate::input::builtin::trttr_demining();
        let state = ChainState {
            q: vec![0.1, 0.7, 0.25, 0.05, 0.3],
            qd: vec![0.2, 0.75, 0.4, 0.1, 0.0],
            qdd: vec![1.0, 0.5, 0.3, 0.2, 0.0],
        };
        let m: Vec<f64> = chain.modules.iter().map(|m| m.body.mass_kg).collect();
        let l3 = chain.modules[2].placement_m.y;
        let (j2, j3) = (chain.modules[1].body.inertia_kg_m2[(2, 2)], chain.modules[2].body.inertia_kg_m2[(2, 2)]);
        let (q1, v2, q2) = (state.q[1], state.q[2], state.q[4]);
        let (dv1, dq1, dv2, dv3) = (state.qd[0], state.qd[1], state.qd[2], state.qd[3]);
        let (ddv1, ddq1, ddv2, ddv3) = (state.qdd[0], state.qdd[1], state.qdd[2], state.qdd[3]);
        let (sum_m, m345, m45, r3) = (m.iter().sum::<f64>(), m[2] + m[3] + m[4], m[3] + m[4], l3 + v2);
        let by_hand = [
            sum_m * ddv1 - m[2] * dv1 * dv2 * q1.sin() - m[2] * r3 * dv1 * dq1 * q1.cos() + sum_m * PAPER_G,
            (j2 + j3 + m[2] * r3 * r3) * ddq1 + m[2] * r3 * dv1 * dq1 * q1.cos(),
            m345 * ddv2 - m[2] * dv1 * dv2 * q1.sin() - m45 * dv2 * dv3 * q2.sin(),
            m45 * ddv3 - m45 * dv2 * dv3 * q2.sin(),
            0.0,
        ];
        let rows = eq23(&chain, &state);
        for k in 0..5 {
            assert!(
                (rows[k] - by_hand[k]).abs() <= 1e-13 * by_hand[k].abs().max(1.0),
                "row {k}: {} vs {}",
                rows[k],
                by_hand[k]
            );
        }
    }

    /// v1 translates the whole arm along the horizontal y0 from a base fixed in the world, so the
    /// force it needs is Newton's law for the arm as one system: Q1 = d²/dt² Σ m_i y_i (the
    /// first moment of mass along y0), with no weight in it. That first moment is the potential
    /// energy of the same chain under a unit "gravity" along −y0, V = Σ m_i y_i, differentiated
    /// twice along q(t) = q + q̇ t + ½ q̈ t² by central differences: h = 1e-3 s leaves a truncation
    /// of h² V⁗ / 12 ≈ 2e-6 N and rounding of ε V / h² ≈ 2e-8 N, so 1e-6 relative.
    #[test]
    fn exact_q1_has_no_gravity_for_the_horizontal_base_translation() {
        let c = crate::input::builtin::trttr_demining();
        let point = c.operating_point.clone().expect("the shipped model has one");
        let rows = beside_exact(&ChainModel::compile(&c), &point);
        // gravity acts along z, v1 along y: a static chain needs no force on v1
        let still = ChainState { q: point.q.clone(), ..ChainState::zero(5) };
        assert!(beside_exact(&ChainModel::compile(&c), &still)[0].exact.abs() < 1e-12);
        // and eq 23 still charges it with the weights
        let weights: f64 = c.modules.iter().map(|m| m.body.mass_kg).sum::<f64>() * PAPER_G;
        assert!((beside_exact(&ChainModel::compile(&c), &still)[0].paper - weights).abs() < 1e-9);
        // the exact Q1 is the rate of the arm's momentum along y0
        let mut along_y = c.clone();
        along_y.gravity_m_s2 = -nalgebra::Vector3::y();
        let model = ChainModel::compile(&along_y);
        let first_moment = |t: f64| {
            let q: Vec<f64> = (0..5).map(|i| point.q[i] + point.qd[i] * t + 0.5 * point.qdd[i] * t * t).collect();
            crate::dynamics::chain::potential_energy(&model, &q)
        };
        let h = 1e-3;
        let momentum_rate = (first_moment(h) - 2.0 * first_moment(0.0) + first_moment(-h)) / (h * h);
        assert!((rows[0].exact - momentum_rate).abs() < 1e-6 * momentum_rate.abs(), "{:?} vs {momentum_rate}", rows[0]);
    }
}
