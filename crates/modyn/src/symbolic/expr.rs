//! Trigonometric polynomials: sums of coefficient × monomial, a monomial being a product of
//! powers of variables ([`Var`]: parameters, coordinates, sin / cos of coordinates, rates,
//! accelerations), kept in a canonical form.
//!
//! Canonical form of a [`Poly`]: terms sorted by monomial, each monomial once, no zero
//! coefficient, and no cos q with an exponent above 1 (every cos² q is rewritten 1 − sin² q).
//! The set {cos² q_i + sin² q_i − 1} is a Gröbner basis of the ideal it generates for any order
//! in which cos² q_i leads (its leading terms are pairwise coprime), so this is the unique
//! normal form modulo sin² + cos² = 1: two expressions are equal for all values of their
//! variables exactly when their canonical forms are structurally equal (`==`).

use std::fmt;

use super::rational::Rational;

/// What a [`Var`] stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum VarKind {
    /// Parameter k (a mass, length, inertia, g or a constant of the model).
    Param,
    /// Coordinate q_i itself (translations; rotations appear through sin and cos).
    Coordinate,
    /// sin q_i.
    Sin,
    /// cos q_i.
    Cos,
    /// q̇_i.
    Rate,
    /// q̈_i.
    Acceleration,
}

/// A variable: a kind and an index (of the parameter or the coordinate). Variables order by
/// kind, then index; monomials print in that order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Var {
    /// What it stands for.
    pub kind: VarKind,
    /// Index of the parameter (for [`VarKind::Param`]) or of the coordinate (the others).
    pub index: u32,
}

impl Var {
    /// Parameter k.
    pub fn param(k: usize) -> Var {
        Var { kind: VarKind::Param, index: k as u32 }
    }
    /// Coordinate q_i.
    pub fn q(i: usize) -> Var {
        Var { kind: VarKind::Coordinate, index: i as u32 }
    }
    /// sin q_i.
    pub fn sin(i: usize) -> Var {
        Var { kind: VarKind::Sin, index: i as u32 }
    }
    /// cos q_i.
    pub fn cos(i: usize) -> Var {
        Var { kind: VarKind::Cos, index: i as u32 }
    }
    /// q̇_i.
    pub fn qd(i: usize) -> Var {
        Var { kind: VarKind::Rate, index: i as u32 }
    }
    /// q̈_i.
    pub fn qdd(i: usize) -> Var {
        Var { kind: VarKind::Acceleration, index: i as u32 }
    }
}

/// A product of powers of distinct variables, sorted by variable, exponents ≥ 1; empty = 1.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Monomial(Vec<(Var, u32)>);

impl Monomial {
    /// 1.
    pub fn one() -> Monomial {
        Monomial(Vec::new())
    }

    /// v¹.
    pub fn var(v: Var) -> Monomial {
        Monomial(vec![(v, 1)])
    }

    /// The (variable, exponent) factors in order.
    pub fn factors(&self) -> &[(Var, u32)] {
        &self.0
    }

    /// The exponent of `v` (0 if absent).
    pub fn exponent(&self, v: Var) -> u32 {
        self.0.binary_search_by(|(w, _)| w.cmp(&v)).map_or(0, |k| self.0[k].1)
    }

    /// The product self · other (exponents added).
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let (a, b) = (&self.0, &other.0);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i]);
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j]);
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    out.push((a[i].0, a[i].1 + b[j].1));
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Monomial(out)
    }

    /// self with the exponent of `v` changed by `delta` (the factor dropped at 0). `delta` must
    /// not take the exponent below 0.
    fn shift(&self, v: Var, delta: i64) -> Monomial {
        let mut f = self.0.clone();
        match f.binary_search_by(|(w, _)| w.cmp(&v)) {
            Ok(k) => {
                let e = i64::from(f[k].1) + delta;
                if e <= 0 {
                    f.remove(k);
                } else {
                    f[k].1 = e as u32;
                }
            }
            Err(k) if delta > 0 => f.insert(k, (v, delta as u32)),
            Err(_) => {}
        }
        Monomial(f)
    }

    /// The factors whose kind satisfies `pick`, and the rest: (picked, rest).
    pub fn split(&self, pick: impl Fn(VarKind) -> bool) -> (Monomial, Monomial) {
        let (a, b): (Vec<_>, Vec<_>) = self.0.iter().partition(|(v, _)| pick(v.kind));
        (Monomial(a), Monomial(b))
    }

    /// The greatest common divisor: each shared variable to its smaller exponent.
    pub fn gcd(&self, other: &Monomial) -> Monomial {
        Monomial(
            self.0
                .iter()
                .filter_map(|&(v, e)| {
                    let f = other.exponent(v);
                    (f > 0).then_some((v, e.min(f)))
                })
                .collect(),
        )
    }

    /// self / d for a divisor `d` of self (as [`Monomial::gcd`] returns).
    pub fn div(&self, d: &Monomial) -> Monomial {
        d.0.iter().fold(self.clone(), |m, &(v, e)| m.shift(v, -i64::from(e)))
    }

    /// The first cos factor with exponent ≥ 2, if any.
    fn squared_cos(&self) -> Option<Var> {
        self.0.iter().find(|(v, e)| v.kind == VarKind::Cos && *e >= 2).map(|(v, _)| *v)
    }

    /// The monomial's value, `value` giving each variable's.
    pub fn eval(&self, value: &impl Fn(Var) -> f64) -> f64 {
        self.0.iter().map(|&(v, e)| value(v).powi(e as i32)).product()
    }
}

/// A coefficient ring: exact [`Rational`]s for derivations, `f64` once numbers are substituted.
pub trait Coefficient: Copy + PartialEq + fmt::Debug {
    /// 0.
    fn zero() -> Self;
    /// The integer `n`.
    fn int(n: i64) -> Self;
    /// self + other.
    fn plus(self, other: Self) -> Self;
    /// self · other.
    fn times(self, other: Self) -> Self;
    /// −self.
    fn negated(self) -> Self;
    /// Exactly zero.
    fn is_zero(self) -> bool;
    /// The value as f64.
    fn value(self) -> f64;
}

impl Coefficient for Rational {
    fn zero() -> Self {
        Rational::ZERO
    }
    fn int(n: i64) -> Self {
        Rational::int(n)
    }
    fn plus(self, other: Self) -> Self {
        self + other
    }
    fn times(self, other: Self) -> Self {
        self * other
    }
    fn negated(self) -> Self {
        -self
    }
    fn is_zero(self) -> bool {
        Rational::is_zero(self)
    }
    fn value(self) -> f64 {
        self.to_f64()
    }
}

impl Coefficient for f64 {
    fn zero() -> Self {
        0.0
    }
    fn int(n: i64) -> Self {
        n as f64
    }
    fn plus(self, other: Self) -> Self {
        self + other
    }
    fn times(self, other: Self) -> Self {
        self * other
    }
    fn negated(self) -> Self {
        -self
    }
    fn is_zero(self) -> bool {
        self == 0.0
    }
    fn value(self) -> f64 {
        self
    }
}

/// A trigonometric polynomial in canonical form (see the module doc), coefficients in `C`.
#[derive(Debug, Clone, PartialEq)]
pub struct Poly<C: Coefficient = Rational> {
    terms: Vec<(Monomial, C)>,
}

/// An exact expression: a trigonometric polynomial with rational coefficients.
pub type Expr = Poly<Rational>;

impl<C: Coefficient> Default for Poly<C> {
    fn default() -> Self {
        Poly::zero()
    }
}

impl<C: Coefficient> Poly<C> {
    /// 0.
    pub fn zero() -> Poly<C> {
        Poly { terms: Vec::new() }
    }

    /// The constant c.
    pub fn constant(c: C) -> Poly<C> {
        Poly::from_terms(vec![(Monomial::one(), c)])
    }

    /// The integer n.
    pub fn int(n: i64) -> Poly<C> {
        Poly::constant(C::int(n))
    }

    /// The variable v.
    pub fn var(v: Var) -> Poly<C> {
        Poly { terms: vec![(Monomial::var(v), C::int(1))] }
    }

    /// The canonical form of Σ coefficient · monomial: cos² rewritten, sorted, collected.
    pub fn from_terms(mut raw: Vec<(Monomial, C)>) -> Poly<C> {
        // cos^e q = cos^(e−2) q (1 − sin² q) until no exponent is above 1
        let mut k = 0;
        while k < raw.len() {
            if let Some(c) = raw[k].0.squared_cos() {
                let s = Var::sin(c.index as usize);
                let lowered = raw[k].0.shift(c, -2);
                let with_sin = lowered.shift(s, 2);
                let coef = raw[k].1;
                raw[k].0 = lowered;
                raw.push((with_sin, coef.negated()));
            } else {
                k += 1;
            }
        }
        raw.sort_unstable_by(|a, b| a.0.cmp(&b.0));
        let mut terms: Vec<(Monomial, C)> = Vec::with_capacity(raw.len());
        for (m, c) in raw {
            match terms.last_mut() {
                Some(last) if last.0 == m => last.1 = last.1.plus(c),
                _ => {
                    if terms.last().is_some_and(|t| t.1.is_zero()) {
                        terms.pop();
                    }
                    terms.push((m, c));
                }
            }
        }
        if terms.last().is_some_and(|t| t.1.is_zero()) {
            terms.pop();
        }
        Poly { terms }
    }

    /// The terms in canonical order.
    pub fn terms(&self) -> &[(Monomial, C)] {
        &self.terms
    }

    /// Whether this is 0.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// self + other (a merge of two sorted term lists).
    pub fn add(&self, other: &Poly<C>) -> Poly<C> {
        let (a, b) = (&self.terms, &other.terms);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let c = a[i].1.plus(b[j].1);
                    if !c.is_zero() {
                        out.push((a[i].0.clone(), c));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Poly { terms: out }
    }

    /// −self.
    pub fn neg(&self) -> Poly<C> {
        Poly { terms: self.terms.iter().map(|(m, c)| (m.clone(), c.negated())).collect() }
    }

    /// self − other.
    pub fn sub(&self, other: &Poly<C>) -> Poly<C> {
        self.add(&other.neg())
    }

    /// c · self.
    pub fn scale(&self, c: C) -> Poly<C> {
        if c.is_zero() {
            return Poly::zero();
        }
        Poly { terms: self.terms.iter().map(|(m, k)| (m.clone(), k.times(c))).collect() }
    }

    /// self · other.
    pub fn mul(&self, other: &Poly<C>) -> Poly<C> {
        let mut raw = Vec::with_capacity(self.terms.len() * other.terms.len());
        for (ma, ca) in &self.terms {
            for (mb, cb) in &other.terms {
                raw.push((ma.mul(mb), ca.times(*cb)));
            }
        }
        Poly::from_terms(raw)
    }

    /// ∂/∂v by the power rule, for a variable that no other variable depends on (a parameter,
    /// a rate, an acceleration). For coordinates use [`Poly::diff_q`].
    pub fn diff(&self, v: Var) -> Poly<C> {
        let raw = self
            .terms
            .iter()
            .filter_map(|(m, c)| {
                let e = m.exponent(v);
                (e > 0).then(|| (m.shift(v, -1), c.times(C::int(i64::from(e)))))
            })
            .collect();
        Poly::from_terms(raw)
    }

    /// ∂/∂q_i, with d sin q = cos q dq and d cos q = −sin q dq.
    pub fn diff_q(&self, i: usize) -> Poly<C> {
        let (q, s, co) = (Var::q(i), Var::sin(i), Var::cos(i));
        let mut raw = Vec::new();
        for (m, c) in &self.terms {
            let e = m.exponent(q);
            if e > 0 {
                raw.push((m.shift(q, -1), c.times(C::int(i64::from(e)))));
            }
            let e = m.exponent(s);
            if e > 0 {
                raw.push((m.shift(s, -1).shift(co, 1), c.times(C::int(i64::from(e)))));
            }
            let e = m.exponent(co);
            if e > 0 {
                raw.push((m.shift(co, -1).shift(s, 1), c.times(C::int(-i64::from(e)))));
            }
        }
        Poly::from_terms(raw)
    }

    /// Whether any term contains a variable of this kind.
    pub fn contains(&self, kind: VarKind) -> bool {
        self.terms.iter().any(|(m, _)| m.0.iter().any(|(v, _)| v.kind == kind))
    }

    /// The largest coordinate index any variable refers to, plus one (0 for none).
    fn coordinate_count(&self) -> usize {
        self.terms
            .iter()
            .flat_map(|(m, _)| m.0.iter())
            .filter(|(v, _)| v.kind != VarKind::Param)
            .map(|(v, _)| v.index as usize + 1)
            .max()
            .unwrap_or(0)
    }

    /// d/dt along the motion: Σ_i ∂/∂q_i · q̇_i + ∂/∂q̇_i · q̈_i (parameters are constant).
    /// `None` if the expression contains an acceleration (its derivative, the jerk, is not a
    /// variable of this algebra).
    pub fn time_derivative(&self) -> Option<Poly<C>> {
        if self.contains(VarKind::Acceleration) {
            return None;
        }
        let mut out = Poly::zero();
        for i in 0..self.coordinate_count() {
            out = out.add(&self.diff_q(i).mul(&Poly::var(Var::qd(i))));
            out = out.add(&self.diff(Var::qd(i)).mul(&Poly::var(Var::qdd(i))));
        }
        Some(out)
    }

    /// The value, `value` giving each variable's.
    pub fn eval(&self, value: &impl Fn(Var) -> f64) -> f64 {
        self.terms.iter().map(|(m, c)| c.value() * m.eval(value)).sum()
    }

    /// Numbers for some parameters (`values[k]` for parameter k, `None` keeps it a symbol); the
    /// coefficients become f64.
    pub fn substitute(&self, values: &[Option<f64>]) -> Poly<f64> {
        let raw = self
            .terms
            .iter()
            .map(|(m, c)| {
                let mut factor = c.value();
                let kept =
                    m.0.iter()
                        .filter(|&&(v, e)| match values.get(v.index as usize) {
                            Some(Some(x)) if v.kind == VarKind::Param => {
                                factor *= x.powi(e as i32);
                                false
                            }
                            _ => true,
                        })
                        .copied()
                        .collect();
                (Monomial(kept), factor)
            })
            .collect();
        Poly::from_terms(raw)
    }

    /// Every variable `v` for which `f(v)` is `Some(p)` replaced by `p`, all at once (the
    /// replacements are not substituted into again): composition of polynomials, e.g. q̇ = J η̇.
    pub fn compose(&self, f: impl Fn(Var) -> Option<Poly<C>>) -> Poly<C> {
        let mut out = Poly::zero();
        for (m, c) in &self.terms {
            let mut kept = Vec::new();
            let mut term = Poly::constant(*c);
            for &(v, e) in &m.0 {
                match f(v) {
                    Some(p) => (0..e).for_each(|_| term = term.mul(&p)),
                    None => kept.push((v, e)),
                }
            }
            out = out.add(&term.mul(&Poly { terms: vec![(Monomial(kept), C::int(1))] }));
        }
        out
    }

    /// Groups the terms by their factors of the kinds `pick` selects: Σ key · coefficient, the
    /// keys in canonical order, each coefficient a polynomial free of those kinds.
    pub fn group_by(&self, pick: impl Fn(VarKind) -> bool) -> Vec<(Monomial, Poly<C>)> {
        let mut parts: Vec<(Monomial, Monomial, C)> = self
            .terms
            .iter()
            .map(|(m, c)| {
                let (key, rest) = m.split(&pick);
                (key, rest, *c)
            })
            .collect();
        parts.sort_by(|a, b| a.0.cmp(&b.0).then_with(|| a.1.cmp(&b.1)));
        let mut out: Vec<(Monomial, Poly<C>)> = Vec::new();
        for (key, rest, c) in parts {
            match out.last_mut() {
                Some((k, p)) if *k == key => p.terms.push((rest, c)),
                _ => out.push((key, Poly { terms: vec![(rest, c)] })),
            }
        }
        out
    }

    /// The common factor of all terms (1 for zero or a single-term polynomial's constant) and
    /// the quotient: self = factor · quotient. Dividing every term by the same monomial keeps
    /// the quotient canonical (no exponent grows, the order of terms is unchanged up to a
    /// re-sort).
    pub fn factor_out(&self) -> (Monomial, Poly<C>) {
        let Some(((first, _), rest)) = self.terms.split_first() else { return (Monomial::one(), Poly::zero()) };
        let common = rest.iter().fold(first.clone(), |g, (m, _)| g.gcd(m));
        let raw = self.terms.iter().map(|(m, c)| (m.div(&common), *c)).collect();
        (common, Poly::from_terms(raw))
    }

    /// The parameters that occur, sorted.
    pub fn params(&self) -> Vec<usize> {
        let mut out: Vec<usize> = self
            .terms
            .iter()
            .flat_map(|(m, _)| m.0.iter())
            .filter(|(v, _)| v.kind == VarKind::Param)
            .map(|(v, _)| v.index as usize)
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }
}

impl Expr {
    /// Whether a coefficient overflowed `i128` somewhere on the way (see [`Rational`]).
    pub fn overflowed(&self) -> bool {
        self.terms.iter().any(|(_, c)| c.is_overflow())
    }

    /// The rational r.
    pub fn rational(num: i64, den: i64) -> Expr {
        Poly::constant(Rational::new(i128::from(num), i128::from(den)))
    }

    /// Exact numbers for some parameters (`values[k]` for parameter k, `None` keeps it a
    /// symbol): the result stays exact, so closed forms can be compared structurally with a
    /// paper's numeric ones.
    pub fn substitute_exact(&self, values: &[Option<Rational>]) -> Expr {
        self.compose(|v| match (v.kind, values.get(v.index as usize)) {
            (VarKind::Param, Some(Some(x))) => Some(Poly::constant(*x)),
            _ => None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: Var) -> Expr {
        Expr::var(x)
    }

    #[test]
    fn sin_squared_plus_cos_squared_collapses() {
        let (s, c) = (v(Var::sin(0)), v(Var::cos(0)));
        assert_eq!(s.mul(&s).add(&c.mul(&c)), Expr::int(1));
        // m (sin² + cos²) q̇² = m q̇²
        let m = v(Var::param(0));
        let qd = v(Var::qd(0));
        let lhs = m.mul(&s.mul(&s).add(&c.mul(&c))).mul(&qd).mul(&qd);
        assert_eq!(lhs, m.mul(&qd).mul(&qd));
        // cos⁴ − sin⁴ = cos² − sin² = 1 − 2 sin²
        let c2 = c.mul(&c);
        let s2 = s.mul(&s);
        assert_eq!(c2.mul(&c2).sub(&s2.mul(&s2)), Expr::int(1).sub(&s2.scale(Rational::int(2))));
    }

    #[test]
    fn time_derivative_of_sin_is_cos_times_rate() {
        let s = v(Var::sin(1));
        assert_eq!(s.time_derivative().unwrap(), v(Var::cos(1)).mul(&v(Var::qd(1))));
        assert_eq!(v(Var::cos(1)).time_derivative().unwrap(), v(Var::sin(1)).mul(&v(Var::qd(1))).neg());
        // d/dt q̇ = q̈; d/dt of a parameter is 0; q̈ has no derivative here
        assert_eq!(v(Var::qd(0)).time_derivative().unwrap(), v(Var::qdd(0)));
        assert!(v(Var::param(3)).time_derivative().unwrap().is_zero());
        assert!(v(Var::qdd(0)).time_derivative().is_none());
    }

    #[test]
    fn product_rule() {
        // d/dt (q0 sin q1) = q̇0 sin q1 + q0 cos q1 q̇1
        let f = v(Var::q(0));
        let g = v(Var::sin(1));
        let lhs = f.mul(&g).time_derivative().unwrap();
        let rhs = f.time_derivative().unwrap().mul(&g).add(&f.mul(&g.time_derivative().unwrap()));
        assert_eq!(lhs, rhs);
        // ∂/∂q of sin q cos q = cos² − sin² = 1 − 2 sin²
        let sc = v(Var::sin(0)).mul(&v(Var::cos(0)));
        let s2 = v(Var::sin(0)).mul(&v(Var::sin(0)));
        assert_eq!(sc.diff_q(0), Expr::int(1).sub(&s2.scale(Rational::int(2))));
    }

    #[test]
    fn canonical_equality_is_structural() {
        let (a, b, c) = (v(Var::param(0)), v(Var::q(0)), v(Var::sin(0)));
        // (a + b)(a − b) built two ways, and commutativity / associativity
        let x = a.add(&b).mul(&a.sub(&b));
        let y = a.mul(&a).sub(&b.mul(&b));
        assert_eq!(x, y);
        assert_eq!(a.mul(&b).mul(&c), c.mul(&a).mul(&b));
        assert_eq!(a.add(&b).add(&c), c.add(&a).add(&b));
        assert!(a.sub(&a).is_zero());
        assert_eq!(a.scale(Rational::new(1, 2)).add(&a.scale(Rational::new(1, 2))), a);
    }

    #[test]
    fn substitution_and_evaluation() {
        let (m, l, s) = (v(Var::param(0)), v(Var::param(1)), v(Var::sin(0)));
        let e = m.mul(&l).mul(&s).add(&Expr::rational(1, 2));
        let value = |x: Var| match (x.kind, x.index) {
            (VarKind::Param, 0) => 2.0,
            (VarKind::Param, 1) => 0.5,
            (VarKind::Sin, 0) => 0.3f64.sin(),
            _ => f64::NAN,
        };
        assert!((e.eval(&value) - (0.3f64.sin() + 0.5)).abs() < 1e-15);
        let partial = e.substitute(&[Some(2.0), None]);
        assert_eq!(
            partial,
            Poly::<f64>::var(Var::param(1)).mul(&Poly::var(Var::sin(0))).scale(2.0).add(&Poly::constant(0.5))
        );
    }

    #[test]
    fn common_factors_come_out() {
        let (a, b, s) = (v(Var::param(0)), v(Var::param(1)), v(Var::sin(0)));
        let e = a.mul(&s).mul(&s).add(&b.mul(&s));
        let (common, rest) = e.factor_out();
        assert_eq!(common, Monomial::var(Var::sin(0)));
        assert_eq!(rest, a.mul(&s).add(&b));
    }

    #[test]
    fn composition_substitutes_all_at_once() {
        // q̇0 → q̇0 + q̇1, q̇1 → 2 q̇0 in q̇0 q̇1: (q̇0 + q̇1) 2 q̇0, not substituted twice
        let (a, b) = (v(Var::qd(0)), v(Var::qd(1)));
        let e = a.mul(&b);
        let composed = e.compose(|x| match (x.kind, x.index) {
            (VarKind::Rate, 0) => Some(a.add(&b)),
            (VarKind::Rate, 1) => Some(a.scale(Rational::int(2))),
            _ => None,
        });
        assert_eq!(composed, a.add(&b).mul(&a).scale(Rational::int(2)));
        // exact substitution keeps rationals: m sin q with m = 3/2
        let m = v(Var::param(0)).mul(&v(Var::sin(0)));
        assert_eq!(m.substitute_exact(&[Some(Rational::new(3, 2))]), v(Var::sin(0)).scale(Rational::new(3, 2)));
    }

    #[test]
    fn grouping_by_rates() {
        let (a, qd0, qd1) = (v(Var::param(0)), v(Var::qd(0)), v(Var::qd(1)));
        let e = a.mul(&qd0).mul(&qd1).add(&qd0.mul(&qd1).scale(Rational::int(3))).add(&a);
        let groups = e.group_by(|k| k == VarKind::Rate);
        assert_eq!(groups.len(), 2);
        assert_eq!(groups[0].1, a);
        assert_eq!(groups[1].1, a.add(&Expr::int(3)));
    }
}
