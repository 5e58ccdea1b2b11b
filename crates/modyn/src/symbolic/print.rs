//! Printing expressions and equations of motion as plain text or LaTeX.
//!
//! An equation is written the way the papers write it: the inertia terms (one per q̈_j, its
//! coefficient M_ij), the velocity products (one per q̇_j q̇_k), the gravity terms, then
//! `= τ_i`. The groups are read off τ_i itself, so what is printed is what was derived.

use std::fmt::Write;

use super::derive::{ChainEquations, ParamKind, Symbols};
use super::expr::{Coefficient, Monomial, Poly, Var, VarKind};
use super::rational::Rational;
use super::vehicle::VehicleEquations;
use crate::model::JointKind;

/// Output notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Notation {
    /// Plain text: `2 l_q2_x lc_q2_x m_q2 cos(q2) q1_ddot`.
    Text,
    /// LaTeX (inside a math environment).
    Latex,
}

/// How a coefficient prints: its sign, and its magnitude unless that is 1.
pub trait PrintCoefficient: Coefficient {
    /// (negative, magnitude; `None` for exactly 1).
    fn parts(self, notation: Notation) -> (bool, Option<String>);
    /// A positive common factor of `coefficients` worth writing outside parentheses (1 if none):
    /// for rationals gcd(numerators) / lcm(denominators).
    fn content(coefficients: &[Self]) -> Self;
    /// self / d for a `d` returned by [`PrintCoefficient::content`] or −1.
    fn over(self, d: Self) -> Self;
}

impl PrintCoefficient for Rational {
    fn content(coefficients: &[Self]) -> Self {
        let gcd = |mut a: i128, mut b: i128| {
            while b != 0 {
                (a, b) = (b, a % b);
            }
            a.abs()
        };
        let mut num = 0i128;
        let mut den = 1i128;
        for c in coefficients {
            num = gcd(num, c.numer());
            let g = gcd(den, c.denom()).max(1);
            match (den / g).checked_mul(c.denom()) {
                Some(d) => den = d,
                None => return Rational::ONE,
            }
        }
        if num == 0 { Rational::ONE } else { Rational::new(num, den) }
    }

    fn over(self, d: Self) -> Self {
        self * Rational::new(d.denom(), d.numer())
    }

    fn parts(self, notation: Notation) -> (bool, Option<String>) {
        let neg = self.numer() < 0;
        let (n, d) = (self.numer().unsigned_abs(), self.denom());
        let text = match (n, d, notation) {
            (1, 1, _) => None,
            (_, 1, _) => Some(n.to_string()),
            (_, _, Notation::Text) => Some(format!("{n}/{d}")),
            (_, _, Notation::Latex) => Some(format!("\\frac{{{n}}}{{{d}}}")),
        };
        (neg, text)
    }
}

impl PrintCoefficient for f64 {
    fn content(_: &[Self]) -> Self {
        1.0
    }

    fn over(self, d: Self) -> Self {
        self / d
    }

    fn parts(self, notation: Notation) -> (bool, Option<String>) {
        if self.abs() == 1.0 {
            return (self < 0.0, None);
        }
        let text = significant(self.abs(), 6);
        let text = match notation {
            Notation::Latex if text.contains('e') => {
                let (m, e) = text.split_once('e').unwrap_or((&text, "0"));
                format!("{m} \\cdot 10^{{{e}}}")
            }
            _ => text,
        };
        (self < 0.0, Some(text))
    }
}

/// `x ≥ 0` to `digits` significant digits, trailing zeros dropped; exponent form outside
/// [1e-3, 1e6).
fn significant(x: f64, digits: usize) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e6).contains(&x) {
        let s = format!("{:.*e}", digits - 1, x);
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        return format!("{m}e{e}");
    }
    let before = (x.log10().floor() as i64 + 1).max(1) as usize;
    let s = format!("{:.*}", digits.saturating_sub(before), x);
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

/// Greek letters a coordinate may be named after (`theta`, `phi_b`).
const GREEK: [&str; 8] = ["alpha", "beta", "gamma", "theta", "phi", "psi", "eta", "varphi"];

/// `q1` → `q_{1}` (letters then digits), `phi_b` → `\phi_{b}`, anything else upright.
fn latex_coordinate(name: &str) -> String {
    if name.len() == 1 && name.chars().all(|c| c.is_ascii_alphabetic()) {
        return name.to_string();
    }
    let (head, tail) = name.split_once('_').unwrap_or((name, ""));
    if GREEK.contains(&head) && tail.chars().all(|c| c.is_ascii_alphanumeric()) {
        return if tail.is_empty() { format!("\\{head}") } else { format!("\\{head}_{{{tail}}}") };
    }
    let split = name.find(|c: char| c.is_ascii_digit()).unwrap_or(name.len());
    let (head, tail) = name.split_at(split);
    if !head.is_empty()
        && head.chars().all(|c| c.is_ascii_alphabetic())
        && !tail.is_empty()
        && tail.chars().all(|c| c.is_ascii_digit())
    {
        format!("{head}_{{{tail}}}")
    } else {
        format!("\\mathrm{{{}}}", name.replace('_', "\\_"))
    }
}

/// `\\dot{q}_{1}` for `q_{1}` (the accent on the letter, not on the subscript); the whole name
/// under the accent when it is not a letter with a subscript.
fn accent(which: &str, latex: &str) -> String {
    match latex.split_once("_{") {
        Some((head, tail)) if !head.contains('{') => format!("\\{which}{{{head}}}_{{{tail}"),
        _ => format!("\\{which}{{{latex}}}"),
    }
}

fn var_name(v: Var, symbols: &Symbols, notation: Notation) -> (String, bool) {
    let k = v.index as usize;
    let coord = || match symbols.coordinates.get(k) {
        Some(name) if notation == Notation::Latex => latex_coordinate(name),
        Some(name) => name.clone(),
        None => format!("q{k}"),
    };
    // (name, whether it is a function whose power goes on the function name)
    match (v.kind, notation) {
        (VarKind::Param, Notation::Text) => (symbols.params.get(k).map_or(format!("p{k}"), |p| p.name.clone()), false),
        (VarKind::Param, Notation::Latex) => {
            (symbols.params.get(k).map_or(format!("p_{{{k}}}"), |p| p.latex.clone()), false)
        }
        (VarKind::Coordinate, _) => (coord(), false),
        (VarKind::Sin, Notation::Text) => (format!("sin({})", coord()), false),
        (VarKind::Cos, Notation::Text) => (format!("cos({})", coord()), false),
        (VarKind::Sin, Notation::Latex) => (coord(), true),
        (VarKind::Cos, Notation::Latex) => (coord(), true),
        (VarKind::Rate, Notation::Text) => (format!("{}_dot", coord()), false),
        (VarKind::Rate, Notation::Latex) => (accent("dot", &coord()), false),
        (VarKind::Acceleration, Notation::Text) => (format!("{}_ddot", coord()), false),
        (VarKind::Acceleration, Notation::Latex) => (accent("ddot", &coord()), false),
    }
}

/// A monomial's factors; "" for 1.
pub fn format_monomial(m: &Monomial, symbols: &Symbols, notation: Notation) -> String {
    let parts: Vec<String> = m
        .factors()
        .iter()
        .map(|&(v, e)| {
            let (name, function) = var_name(v, symbols, notation);
            match (notation, function, e) {
                (Notation::Latex, true, 1) => format!("\\{} {name}", trig(v)),
                (Notation::Latex, true, _) => format!("\\{}^{{{e}}} {name}", trig(v)),
                (_, _, 1) => name,
                (Notation::Text, _, _) => format!("{name}^{e}"),
                (Notation::Latex, _, _) => format!("{name}^{{{e}}}"),
            }
        })
        .collect();
    parts.join(if notation == Notation::Latex { " \\, " } else { " " })
}

fn trig(v: Var) -> &'static str {
    if v.kind == VarKind::Sin { "sin" } else { "cos" }
}

/// One term: (negative, coefficient and monomial).
fn format_term<C: PrintCoefficient>(m: &Monomial, c: C, symbols: &Symbols, notation: Notation) -> (bool, String) {
    let (neg, mag) = c.parts(notation);
    let mono = format_monomial(m, symbols, notation);
    let body = match (mag, mono.is_empty()) {
        (None, true) => "1".to_string(),
        (None, false) => mono,
        (Some(k), true) => k,
        (Some(k), false) => format!("{k} {mono}"),
    };
    (neg, body)
}

/// A polynomial, terms in canonical order; `0` for zero.
pub fn format_poly<C: PrintCoefficient>(p: &Poly<C>, symbols: &Symbols, notation: Notation) -> String {
    let mut out = String::new();
    for (k, (m, c)) in p.terms().iter().enumerate() {
        let (neg, body) = format_term(m, *c, symbols, notation);
        match (k, neg) {
            (0, false) => out.push_str(&body),
            (0, true) => write!(out, "-{body}").unwrap_or(()),
            (_, false) => write!(out, " + {body}").unwrap_or(()),
            (_, true) => write!(out, " - {body}").unwrap_or(()),
        }
    }
    if out.is_empty() { "0".into() } else { out }
}

/// `coefficient · key` as one signed term: a single-term coefficient is written inline, a sum in
/// parentheses.
fn format_grouped<C: PrintCoefficient>(
    key: &Monomial,
    coef: &Poly<C>,
    symbols: &Symbols,
    n: Notation,
) -> (bool, String) {
    if let [(m, c)] = coef.terms() {
        return format_term(&m.mul(key), *c, symbols, n);
    }
    // a factor common to every term goes outside: (m1 + m2) cos q1, not (m1 cos q1 + m2 cos q1)
    let (common, coef) = coef.factor_out();
    // and a common number and sign: −2 (m1 + m2), not (−2 m1 − 2 m2)
    let coefficients: Vec<C> = coef.terms().iter().map(|t| t.1).collect();
    let mut content = C::content(&coefficients);
    // the sign goes outside when most terms are negative
    let negative = 2 * coefficients.iter().filter(|c| c.value() < 0.0).count() > coefficients.len();
    if negative {
        content = content.negated();
    }
    let coef = Poly::from_terms(coef.terms().iter().map(|(m, c)| (m.clone(), c.over(content))).collect());
    let key_text = format_monomial(&common.mul(key), symbols, n);
    let inner = format_poly(&coef, symbols, n);
    let (open, close) = if n == Notation::Latex { ("\\left(", "\\right)") } else { ("(", ")") };
    let (_, number) = content.parts(n);
    let number = number.map_or(String::new(), |k| format!("{k} "));
    let key_text = if key_text.is_empty() { String::new() } else { format!(" {key_text}") };
    (negative, format!("{number}{open}{inner}{close}{key_text}"))
}

/// The terms of τ_i in the papers' order: (inertia, velocity products, gravity), each a list of
/// signed terms.
type Groups = [Vec<(bool, String)>; 3];

fn groups<C: PrintCoefficient>(tau: &Poly<C>, symbols: &Symbols, n: Notation) -> Groups {
    let mut out: Groups = Default::default();
    for (key, coef) in tau.group_by(|k| k == VarKind::Acceleration) {
        if key.factors().is_empty() {
            for (rate_key, rate_coef) in coef.group_by(|k| k == VarKind::Rate) {
                if rate_key.factors().is_empty() {
                    out[2].extend(rate_coef.terms().iter().map(|(m, c)| format_term(m, *c, symbols, n)));
                } else {
                    out[1].push(format_grouped(&rate_key, &rate_coef, symbols, n));
                }
            }
        } else {
            out[0].push(format_grouped(&key, &coef, symbols, n));
        }
    }
    out
}

fn force_name(symbols: &Symbols, i: usize, n: Notation) -> String {
    let name = &symbols.coordinates[i];
    match n {
        Notation::Text => format!("tau_{name}"),
        Notation::Latex => format!("\\tau_{{{}}}", latex_coordinate(name)),
    }
}

/// The Lagrange equations, one per coordinate. With `numeric`, the model's values replace the
/// parameters (coefficients to 6 significant digits; terms below 1e-12 of the equation's largest
/// coefficient, the rounding left of exact cancellations, are dropped).
pub fn format_equations(eq: &ChainEquations, notation: Notation, numeric: bool) -> String {
    let s = &eq.symbols;
    let all: Vec<Groups> = if numeric {
        let values = s.values();
        eq.tau
            .iter()
            .map(|t| {
                let p = t.substitute(&values);
                let biggest = p.terms().iter().fold(0.0f64, |a, (_, c)| a.max(c.abs()));
                let kept = p.terms().iter().filter(|(_, c)| c.abs() > 1e-12 * biggest).cloned().collect();
                groups(&Poly::from_terms(kept), s, notation)
            })
            .collect()
    } else {
        eq.tau.iter().map(|t| groups(t, s, notation)).collect()
    };
    let mut out = String::new();
    match notation {
        Notation::Text => {
            let _ = writeln!(
                out,
                "Equations of motion of `{}`: sum_j M_ij q_j_ddot + sum_jk (velocity products) + g_i = tau_i",
                eq.model
            );
            for (i, g) in all.iter().enumerate() {
                let unit = if s.kinds[i] == JointKind::Rotation { "N·m" } else { "N" };
                let _ = writeln!(out, "\n{} ({}) [{unit}]:", s.coordinates[i], kind_word(s.kinds[i]));
                let mut first = true;
                for (label, terms) in ["inertia", "velocity", "gravity"].iter().zip(g) {
                    for (k, (neg, body)) in terms.iter().enumerate() {
                        let sign = match (first, neg) {
                            (true, false) => "   ",
                            (true, true) => "  -",
                            (false, false) => "  +",
                            (false, true) => "  -",
                        };
                        let note = if k == 0 { format!("    # {label}") } else { String::new() };
                        let _ = writeln!(out, "{sign} {body}{note}");
                        first = false;
                    }
                }
                if first {
                    let _ = writeln!(out, "    0");
                }
                let _ = writeln!(out, "  = {}", force_name(s, i, notation));
            }
            if !numeric {
                let _ = writeln!(out, "\nParameters [SI]:");
                for k in eq.used_params() {
                    let p = &s.params[k];
                    let _ = writeln!(out, "  {} = {} ({})", p.name, p.value, kind_text(p.kind));
                }
            }
        }
        Notation::Latex => {
            let _ = writeln!(out, "\\begin{{align*}}");
            for (i, g) in all.iter().enumerate() {
                let mut line = String::new();
                let mut first = true;
                for terms in g {
                    if terms.is_empty() {
                        continue;
                    }
                    if !first {
                        line.push_str(" \\\\\n  &\\quad");
                    }
                    for (k, (neg, body)) in terms.iter().enumerate() {
                        let sign = match (first && k == 0, neg) {
                            (true, false) => "",
                            (true, true) => "-",
                            (false, false) => " + ",
                            (false, true) => " - ",
                        };
                        let _ = write!(line, "{sign}{body}");
                    }
                    first = false;
                }
                if first {
                    line.push('0');
                }
                let end = if i + 1 < all.len() { " \\\\[1ex]" } else { "" };
                // the papers' order: the terms, then = τ_i (every line aligned at its start)
                let _ = writeln!(out, "  &{line} = {}{end}", force_name(s, i, notation));
            }
            let _ = writeln!(out, "\\end{{align*}}");
        }
    }
    out
}

/// A polynomial as Σ coefficient × (product of sines, cosines and rates), each coefficient
/// written as [`format_grouped`] does; `0` for zero.
fn by_kinematics<C: PrintCoefficient>(p: &Poly<C>, symbols: &Symbols, notation: Notation) -> String {
    let mut out = String::new();
    let groups = p.group_by(|k| matches!(k, VarKind::Sin | VarKind::Cos | VarKind::Rate));
    for (k, (key, coef)) in groups.iter().enumerate() {
        let (neg, body) = format_grouped(key, coef, symbols, notation);
        let sign = match (k, neg) {
            (0, false) => "",
            (0, true) => "-",
            (_, false) => " + ",
            (_, true) => " - ",
        };
        let _ = write!(out, "{sign}{body}");
    }
    if out.is_empty() { "0".into() } else { out }
}

/// `r^a (D)^b` for a denominator of that form, the parameters substituted with `numeric`.
fn vehicle_denominator(eq: &VehicleEquations, form: (u32, u32), notation: Notation, numeric: bool) -> String {
    let s = &eq.symbols;
    let (a, b) = form;
    let r = s.param("r").map_or(f64::NAN, |k| s.params[k].value);
    let d = if numeric {
        format_poly(&eq.distance.substitute(&s.values()), s, notation)
    } else {
        format_poly(&eq.distance, s, notation)
    };
    let pow = |x: String, e: u32| match (e, notation) {
        (0, _) => String::new(),
        (1, _) => x,
        (_, Notation::Text) => format!("{x}^{e}"),
        (_, Notation::Latex) => format!("{x}^{{{e}}}"),
    };
    let (open, close) = if notation == Notation::Latex { ("\\left(", "\\right)") } else { ("(", ")") };
    let r_part = if numeric { (a > 0).then(|| significant(r.powi(a as i32), 6)) } else { Some(pow("r".into(), a)) };
    let d_part = pow(format!("{open}{d}{close}"), b);
    match r_part {
        Some(rp) if !rp.is_empty() => format!("{rp} {d_part}"),
        _ => d_part,
    }
}

/// The vehicle's reduced M̄ and C̄ (eq 27) entry by entry as `(numerator) / (denominator)`. With
/// `numeric`, the model's values replace the parameters (numerator terms below 1e-12 of the
/// entry's largest coefficient dropped, as in [`format_equations`]).
pub fn format_vehicle(eq: &VehicleEquations, notation: Notation, numeric: bool) -> String {
    let s = &eq.symbols;
    let values = s.values();
    // numerators grouped by their sines, cosines and rates, each coefficient factored
    let poly = |e: &super::expr::Expr| {
        if numeric {
            let p = e.substitute(&values);
            let biggest = p.terms().iter().fold(0.0f64, |a, (_, c)| a.max(c.abs()));
            let kept = p.terms().iter().filter(|(_, c)| c.abs() > 1e-12 * biggest).cloned().collect();
            by_kinematics(&Poly::from_terms(kept), s, notation)
        } else {
            by_kinematics(e, s, notation)
        }
    };
    let den = |e: &super::expr::Expr, form: Option<(u32, u32)>| match form {
        Some(f) => vehicle_denominator(eq, f, notation, numeric),
        None => poly(e),
    };
    let blocks = [
        ("M", "kg·m²", &eq.mass, den(&eq.mass_denominator, eq.mass_denominator_form)),
        ("C", "kg·m²/s", &eq.coriolis, den(&eq.coriolis_denominator, eq.coriolis_denominator_form)),
    ];
    let mut out = String::new();
    match notation {
        Notation::Text => {
            let _ = writeln!(
                out,
                "Reduced equations of motion of `{}` (seed 001, eq 27), eta = [phi_b, theta]:\n  \
                 M_bar(theta) eta_ddot + C_bar(theta, eta_dot) eta_dot = J^T Gamma\n\n\
                 D = {} (det A_d = {})",
                eq.model,
                format_poly(&eq.distance, s, notation),
                format_poly(&eq.constraint_determinant, s, notation),
            );
            for (name, unit, m, d) in &blocks {
                let _ = writeln!(out, "\n{name}_bar [{unit}]:");
                for (i, row) in m.iter().enumerate() {
                    for (j, e) in row.iter().enumerate() {
                        let (a, b) = (&s.coordinates[i], &s.coordinates[j]);
                        let _ = writeln!(out, "  {name}_bar[{a}][{b}] = ({}) / ({d})", poly(e));
                    }
                }
            }
            if !numeric {
                let _ = writeln!(out, "\nParameters [SI]:");
                for p in &s.params {
                    let _ = writeln!(out, "  {} = {} ({})", p.name, p.value, kind_text(p.kind));
                }
            }
        }
        Notation::Latex => {
            let _ = writeln!(out, "\\begin{{align*}}");
            let mut lines = Vec::new();
            for (name, _, m, d) in &blocks {
                for (i, row) in m.iter().enumerate() {
                    for (j, e) in row.iter().enumerate() {
                        lines.push(format!("  \\bar{{{name}}}_{{{}{}}} &= \\frac{{{}}}{{{d}}}", i + 1, j + 1, poly(e)));
                    }
                }
            }
            let _ = writeln!(out, "{}", lines.join(" \\\\\n"));
            let _ = writeln!(out, "\\end{{align*}}");
        }
    }
    out
}

fn kind_word(k: JointKind) -> &'static str {
    match k {
        JointKind::Rotation => "rotation",
        JointKind::Translation => "translation",
    }
}

fn kind_text(k: ParamKind) -> &'static str {
    match k {
        ParamKind::Mass => "mass, kg",
        ParamKind::CentreOfMass => "centre of mass in the body frame, m",
        ParamKind::Placement => "joint placement in the previous frame, m",
        ParamKind::Inertia => "inertia about the centre of mass, kg·m²",
        ParamKind::Length => "length, m",
        ParamKind::Gravity => "gravitational acceleration, m/s²",
        ParamKind::Constant => "constant of an axis or placement rotation, 1",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(significant(0.5, 6), "0.5");
        assert_eq!(significant(9.81, 6), "9.81");
        assert_eq!(significant(123.4567891, 6), "123.457");
        assert_eq!(significant(1e-6, 6), "1e-6");
        assert_eq!(latex_coordinate("q12"), "q_{12}");
        assert_eq!(latex_coordinate("wrist_pitch"), "\\mathrm{wrist\\_pitch}");
        assert_eq!(latex_coordinate("phi_b"), "\\phi_{b}");
        assert_eq!(accent("ddot", "q_{1}"), "\\ddot{q}_{1}");
        assert_eq!(accent("dot", "\\phi_{b}"), "\\dot{\\phi}_{b}");
        assert_eq!(accent("dot", "\\mathrm{wrist\\_pitch}"), "\\dot{\\mathrm{wrist\\_pitch}}");
    }
}
