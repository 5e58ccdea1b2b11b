//! Seed 000's equations of motion (eqs 17, 19, 23) against the ones modyn derives, term by
//! term, as the Markdown that docs/errata.md carries (`tests/errata_generated.rs` keeps the two
//! identical).
//!
//! The paper's formulas are data here, transcribed once in its own symbols ([`paper`]); every
//! finding is computed: Lagrange's equation (the paper's eq 1) applied to the paper's eq 17 by
//! the symbolic layer, compared with eq 23 key by key ([`crate::symbolic::compare`]),
//! eq 19 against eq 17, the dimension of every printed term, and the kinetic energy of
//! `models/trttr-demining.toml` against eq 17.

use std::fmt::Write;

use crate::model::{Chain, JointKind};
use crate::symbolic::compare::{TermComparison, Unit, Verdict, compare, markdown_coefficient, markdown_key, unit_note};
use crate::symbolic::{Expr, Param, ParamKind, Rational, SymbolicError, Symbols, Var, derive_chain};

/// The paper's symbols and formulas.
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
const NAMES: [(&str, &str, ParamKind); 12] = [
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
const COORDINATES: [(&str, JointKind); 5] = [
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

/// τ_k = d/dt ∂T/∂q̇_k − ∂T/∂q_k for every coordinate (no potential: eq 23's left-hand sides have
/// none, the weights are on the right, eq 22).
pub fn lagrange(kinetic: &Expr, n: usize) -> Vec<Expr> {
    (0..n)
        .map(|k| {
            let p = kinetic.diff(Var::qd(k));
            p.time_derivative().unwrap_or_default().sub(&kinetic.diff_q(k))
        })
        .collect()
}

fn verdict_text(v: Verdict, derived: &str, printed: &str) -> String {
    match v {
        Verdict::Agrees => "agrees".into(),
        Verdict::Sign => format!("sign: {printed} has the opposite sign"),
        Verdict::Differs => "coefficient differs".into(),
        Verdict::MissingInPrinted => format!("missing in {printed}"),
        Verdict::NotDerived => format!("not in {derived}"),
    }
}

/// One Markdown table of a key-by-key comparison; every printed term's dimension checked against
/// `expected`.
fn table(
    out: &mut String,
    rows: &[(String, Vec<TermComparison>, Unit)],
    symbols: &Symbols,
    names: (&str, &str),
    show_agreeing: bool,
) {
    let _ = writeln!(out, "| | term | {} | {} | finding |", names.0, names.1);
    let _ = writeln!(out, "|---|---|---|---|---|");
    for (label, terms, expected) in rows {
        for t in terms {
            let unit = unit_note(&t.printed, &t.key, *expected, symbols);
            if t.verdict == Verdict::Agrees && unit.is_none() && !show_agreeing {
                continue;
            }
            let mut finding = verdict_text(t.verdict, names.0, names.1);
            if let Some(u) = unit {
                let _ = write!(finding, "; dimension: {u}, not {}", expected.text());
            }
            let _ = writeln!(
                out,
                "| {label} | {} | {} | {} | {finding} |",
                markdown_key(&t.key, symbols),
                markdown_coefficient(&t.derived, symbols),
                markdown_coefficient(&t.printed, symbols),
            );
        }
    }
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

/// The Markdown comparison of the TRTTR chain `chain` (the shipped `trttr-demining`) with eqs 17,
/// 19 and 23.
pub fn comparison_markdown(chain: &Chain) -> Result<String, SymbolicError> {
    let paper = paper();
    let s = &paper.symbols;
    let n = COORDINATES.len();
    let derived = lagrange(&paper.eq17, n);
    let energy = Unit::new(1, 2, -2);
    let force = |k: usize| if COORDINATES[k].1 == JointKind::Rotation { energy } else { Unit::new(1, 1, -2) };
    let mut out = String::new();
    out.push_str(
        "Generated by `modyn::report::paper000_eom::comparison_markdown` (`tests/errata_generated.rs` fails if \
         this text and the function's output differ; `MODYN_BLESS=1 cargo test --test errata_generated` \
         rewrites it). The paper's formulas are transcribed once in its symbols (m1..m5, J2 = J_Δ1^(2), \
         J3 = J_Δ1^(3), J4 = J_O41^(4), J5 = J_O51^(5), l3..l5; coordinates v1, q1, v2, v3, q2); every row \
         below is computed by the symbolic layer. A *term* is a product of rates, accelerations, sines and \
         cosines; its coefficient is a polynomial in the parameters and coordinates. Units: kg, m, s; the \
         dimension of each printed term is checked against its equation's (N for v1, v2, v3; N·m for q1, \
         q2; J for an energy).\n\n",
    );

    out.push_str("**Eq 23 against Lagrange's equation (eq 1) applied to the paper's own eq 17** (terms that agree are not listed):\n\n");
    let rows: Vec<(String, Vec<TermComparison>, Unit)> = (0..n)
        .map(|k| (format!("{} (row {})", COORDINATES[k].0, k + 1), compare(&derived[k], &paper.eq23[k]), force(k)))
        .collect();
    table(&mut out, &rows, s, ("Lagrange on eq 17", "eq 23"), false);
    let agree: usize = rows.iter().map(|r| r.1.iter().filter(|t| t.verdict == Verdict::Agrees).count()).sum();
    let total: usize = rows.iter().map(|r| r.1.len()).sum();
    let _ = writeln!(out, "\nOf {total} distinct terms in the two sets of equations, {agree} agree.\n");

    out.push_str(
        "**Eq 19 (the c_ij printed after eq 17) against eq 17** (energy terms; agreeing ones not listed):\n\n",
    );
    let rows = vec![("E_c".to_string(), compare(&paper.eq17, &paper.eq19), energy)];
    table(&mut out, &rows, s, ("eq 17", "eq 19"), false);

    // the model's kinetic energy in the paper's symbols where they exist
    let eq = derive_chain(chain)?;
    let mut symbols = s.clone();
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
    let model_t = eq
        .kinetic_energy
        .compose(|v| (v.kind == crate::symbolic::VarKind::Param).then(|| Expr::var(Var::param(map[v.index as usize]))));
    let _ = writeln!(
        out,
        "\n**The kinetic energy of `models/{}.toml` (modyn, from the model file) against eq 17.** The model's \
         parameters that are the paper's symbols are renamed (m_v1 → m1, …, I_q1_zz → J2, I_v2_zz → J3, \
         l_v2_y → l3); the rest keep the model's names. The terms of v̇1², v̇2² and v̇3² agree. Where \
         the two differ in the v̇1 and q̇1 terms, eq 17 leaves out modules 4 and 5: they ride on the \
         horizontal arm, so they share module 3's coupling of v̇1 with v̇2 and q̇1 and its q̇1² term (E000-1, \
         E000-3). The terms with q̇2 and v̇3 differ also because no geometry of the chain T-R-T-T-R \
         reproduces eqs 12-16, where module 4 turns with module 5's q2 (E000-3):\n",
        chain.name
    );
    let rows = vec![("E_c".to_string(), compare(&model_t, &paper.eq17), energy)];
    table(&mut out, &rows, &symbols, ("modyn (model)", "eq 17"), true);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq_19_with_eq_17s_c55_is_eq_17() {
        // the two transcriptions differ exactly in c55's m5 l5^5
        let p = paper();
        let diff = compare(&p.eq17, &p.eq19);
        let differing: Vec<_> = diff.iter().filter(|t| t.verdict != Verdict::Agrees).collect();
        assert_eq!(differing.len(), 1);
        let qd2 = crate::symbolic::Monomial::var(Var::qd(Q2));
        assert_eq!(differing[0].key, qd2.mul(&qd2));
    }
}
