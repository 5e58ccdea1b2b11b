//! Term-by-term comparison of two expressions in the same symbols — a derived one and one
//! printed in a paper — with a dimension check of every term.
//!
//! Terms are grouped by their *kinematic key*: the product of the rates, accelerations, sines
//! and cosines in them; the coefficient of a key is a polynomial in the parameters and the
//! coordinates (so `m3 (l3 + v2) v1_dot q1_dot cos(q1)` is one term, key `cos(q1) v1_dot q1_dot`).
//! For each key either side has, [`compare`] says whether the two coefficients agree, differ by
//! sign only, differ otherwise, or are missing on one side, and gives each side's unit.

use super::derive::{ParamKind, Symbols};
use super::expr::{Expr, Monomial, Var, VarKind};
use super::print::{Notation, format_monomial, format_poly};
use crate::model::JointKind;

/// A unit as powers of kg, m and s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Unit {
    /// Power of kg.
    pub kg: i32,
    /// Power of m.
    pub m: i32,
    /// Power of s.
    pub s: i32,
}

impl Unit {
    /// kg^kg m^m s^s.
    pub const fn new(kg: i32, m: i32, s: i32) -> Unit {
        Unit { kg, m, s }
    }

    fn times(self, o: Unit, e: i32) -> Unit {
        Unit { kg: self.kg + e * o.kg, m: self.m + e * o.m, s: self.s + e * o.s }
    }

    /// `kg·m²/s²`; `1` for the dimensionless unit.
    pub fn text(self) -> String {
        let sup = |e: i32| match e {
            1 => String::new(),
            2 => "²".into(),
            3 => "³".into(),
            4 => "⁴".into(),
            5 => "⁵".into(),
            e => format!("^{e}"),
        };
        let mut num = Vec::new();
        let mut den = Vec::new();
        for (name, e) in [("kg", self.kg), ("m", self.m), ("s", self.s)] {
            if e > 0 {
                num.push(format!("{name}{}", sup(e)));
            } else if e < 0 {
                den.push(format!("{name}{}", sup(-e)));
            }
        }
        let num = if num.is_empty() { "1".to_string() } else { num.join("·") };
        if den.is_empty() { num } else { format!("{num}/{}", den.join("·")) }
    }
}

/// The unit of variable `v`: parameters by their kind, coordinates by theirs (a translation in
/// m, a rotation's sine dimensionless), rates and accelerations per s and per s².
pub fn unit_of(v: Var, symbols: &Symbols) -> Unit {
    let k = v.index as usize;
    let translation = symbols.kinds.get(k) == Some(&JointKind::Translation);
    let position = if translation { Unit::new(0, 1, 0) } else { Unit::default() };
    match v.kind {
        VarKind::Param => match symbols.params.get(k).map(|p| p.kind) {
            Some(ParamKind::Mass) => Unit::new(1, 0, 0),
            Some(ParamKind::Inertia) => Unit::new(1, 2, 0),
            Some(ParamKind::CentreOfMass | ParamKind::Placement | ParamKind::Length) => Unit::new(0, 1, 0),
            Some(ParamKind::Gravity) => Unit::new(0, 1, -2),
            Some(ParamKind::Constant) | None => Unit::default(),
        },
        VarKind::Coordinate => position,
        VarKind::Sin | VarKind::Cos => Unit::default(),
        VarKind::Rate => position.times(Unit::new(0, 0, -1), 1),
        VarKind::Acceleration => position.times(Unit::new(0, 0, -2), 1),
    }
}

/// The unit of a monomial.
pub fn monomial_unit(m: &Monomial, symbols: &Symbols) -> Unit {
    m.factors().iter().fold(Unit::default(), |u, &(v, e)| u.times(unit_of(v, symbols), e as i32))
}

/// The units of a polynomial's terms, each once, in order of appearance.
pub fn units(e: &Expr, symbols: &Symbols) -> Vec<Unit> {
    let mut out: Vec<Unit> = Vec::new();
    for (m, _) in e.terms() {
        let u = monomial_unit(m, symbols);
        if !out.contains(&u) {
            out.push(u);
        }
    }
    out
}

/// How the two sides of a key compare.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Equal coefficients.
    Agrees,
    /// The printed coefficient is the negative of the derived one.
    Sign,
    /// Both present, different otherwise.
    Differs,
    /// Only in the derived expression.
    MissingInPrinted,
    /// Only in the printed expression.
    NotDerived,
}

/// One key's comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct TermComparison {
    /// The kinematic key (rates, accelerations, sines, cosines).
    pub key: Monomial,
    /// Its coefficient in the derived expression (0 if absent).
    pub derived: Expr,
    /// Its coefficient in the printed one (0 if absent).
    pub printed: Expr,
    /// How they compare.
    pub verdict: Verdict,
}

fn is_kinematic(k: VarKind) -> bool {
    matches!(k, VarKind::Rate | VarKind::Acceleration | VarKind::Sin | VarKind::Cos)
}

/// Compares `derived` and `printed` key by key (keys in canonical order).
pub fn compare(derived: &Expr, printed: &Expr) -> Vec<TermComparison> {
    let d = derived.group_by(is_kinematic);
    let p = printed.group_by(is_kinematic);
    let mut keys: Vec<Monomial> = d.iter().chain(&p).map(|(k, _)| k.clone()).collect();
    keys.sort();
    keys.dedup();
    let find = |g: &[(Monomial, Expr)], k: &Monomial| {
        g.iter().find(|(key, _)| key == k).map_or(Expr::zero(), |(_, c)| Expr::from_terms(c.terms().to_vec()))
    };
    keys.into_iter()
        .map(|key| {
            let (derived, printed) = (find(&d, &key), find(&p, &key));
            let verdict = if derived == printed {
                Verdict::Agrees
            } else if printed.is_zero() {
                Verdict::MissingInPrinted
            } else if derived.is_zero() {
                Verdict::NotDerived
            } else if derived == printed.neg() {
                Verdict::Sign
            } else {
                Verdict::Differs
            };
            TermComparison { key, derived, printed, verdict }
        })
        .collect()
}

/// `expected` unit, or a note naming the units a coefficient × key actually has.
pub fn unit_note(coef: &Expr, key: &Monomial, expected: Unit, symbols: &Symbols) -> Option<String> {
    if coef.is_zero() {
        return None;
    }
    let u: Vec<Unit> = units(&coef.mul(&Expr::from_terms(vec![(key.clone(), super::Rational::ONE)])), symbols);
    if u == [expected] { None } else { Some(u.iter().map(|u| u.text()).collect::<Vec<_>>().join(" + ")) }
}

/// A coefficient (or `—` for none) in Markdown: backticks, factored as the printer does.
pub fn markdown_coefficient(e: &Expr, symbols: &Symbols) -> String {
    if e.is_zero() { "—".into() } else { format!("`{}`", format_poly(e, symbols, Notation::Text)) }
}

/// A key in Markdown.
pub fn markdown_key(key: &Monomial, symbols: &Symbols) -> String {
    let text = format_monomial(key, symbols, Notation::Text);
    if text.is_empty() { "`1`".into() } else { format!("`{text}`") }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::{Param, Rational};

    fn symbols() -> Symbols {
        let param = |name: &str, kind| Param { name: name.into(), latex: name.into(), kind, value: 1.0 };
        Symbols {
            params: vec![param("m", ParamKind::Mass), param("l", ParamKind::Length)],
            coordinates: vec!["x".into(), "q".into()],
            kinds: vec![JointKind::Translation, JointKind::Rotation],
        }
    }

    #[test]
    fn verdicts_and_units() {
        let s = symbols();
        let (m, l) = (Expr::var(Var::param(0)), Expr::var(Var::param(1)));
        let (xdd, qd, sq) = (Expr::var(Var::qdd(0)), Expr::var(Var::qd(1)), Expr::var(Var::sin(1)));
        // derived: m ẍ + m l q̇² sin q;  printed: m ẍ − m l q̇² sin q + m q̇
        let derived = m.mul(&xdd).add(&m.mul(&l).mul(&qd).mul(&qd).mul(&sq));
        let printed = m.mul(&xdd).sub(&m.mul(&l).mul(&qd).mul(&qd).mul(&sq)).add(&m.mul(&qd));
        let rows = compare(&derived, &printed);
        let verdicts: Vec<Verdict> = rows.iter().map(|r| r.verdict).collect();
        assert_eq!(verdicts, [Verdict::Sign, Verdict::NotDerived, Verdict::Agrees]);
        let force = Unit::new(1, 1, -2);
        // m ẍ is a force, m l q̇² too, m q̇ is kg/s
        assert_eq!(unit_note(&rows[2].printed, &rows[2].key, force, &s), None);
        assert_eq!(unit_note(&rows[0].printed, &rows[0].key, force, &s), None);
        assert_eq!(unit_note(&rows[1].printed, &rows[1].key, force, &s).as_deref(), Some("kg/s"));
        assert_eq!(Unit::new(1, 2, -2).text(), "kg·m²/s²");
        assert_eq!(Unit::default().text(), "1");
        // a coefficient with terms of two units is reported with both
        let mixed = m.add(&m.mul(&l).mul(&l).mul(&l)).scale(Rational::ONE);
        assert_eq!(unit_note(&mixed, &Monomial::one(), Unit::new(1, 0, 0), &s).as_deref(), Some("kg + kg·m³"));
    }
}
