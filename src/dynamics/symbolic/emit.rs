//! Code generation: functions evaluating M(q), C(q, q̇) and g(q) from the closed forms, in Rust,
//! C, Python or MATLAB — what seed 001's appendix does with `matlabFunction`, without the
//! per-call symbolic overhead.
//!
//! One walk over the expressions (`Emitter`) writes every language; a [`Language`] only says
//! how a variable, a sine, a local, a function header and a returned matrix are spelled. The sines
//! and cosines a function needs are computed once at its top (`sin_q1 = sin(q[1])`), the rest is
//! plain arithmetic: sums of coefficient × product, powers written out as products. An entry with
//! a denominator (the vehicle's reduced forms, [`Entries::denominator`]) is `(numerator) * inv`
//! with `inv = 1 / denominator` computed once.
//!
//! Coordinates are indexed in the order the model lists them (the order `modyn eom --format json`
//! prints as `coordinates`, or `reduced_coordinates` for the vehicle). Without numeric parameters
//! the model's parameters are arguments — Python keyword arguments, a `Params` struct in Rust and
//! C, a struct `p` in MATLAB — defaulting to the model's values; with them, the values are
//! substituted and the functions take only the state.

use std::fmt::Write;

use super::derive::Symbols;
use super::expr::{Expr, Poly, Var, VarKind};
use crate::model::JointKind;

/// Target language.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Language {
    /// Rust (a module's worth of items: `Params`, `mass_matrix`, `coriolis_matrix`, `gravity`).
    Rust,
    /// C99 (`#include <math.h>`, `struct modyn_params`, functions writing into `out`).
    C,
    /// Python 3 (functions returning nested lists).
    Python,
    /// MATLAB / Octave (one function file returning `[M, C, G]`, the three as local functions).
    Matlab,
}

/// The entries of one generated function: a matrix or a vector of polynomials, each divided by
/// `denominator` when there is one.
#[derive(Debug, Clone, PartialEq)]
pub struct Entries {
    /// Rows of numerators (a vector is one entry per row, `vector` set).
    pub rows: Vec<Vec<Expr>>,
    /// Whether the result is a vector (the rows' single entries).
    pub vector: bool,
    /// The common denominator of every entry (none: 1).
    pub denominator: Option<Expr>,
}

impl Entries {
    /// A matrix with no denominator.
    pub fn matrix(rows: Vec<Vec<Expr>>) -> Entries {
        Entries { rows, vector: false, denominator: None }
    }

    /// A vector with no denominator.
    pub fn vector(entries: Vec<Expr>) -> Entries {
        Entries { rows: entries.into_iter().map(|e| vec![e]).collect(), vector: true, denominator: None }
    }
}

/// What to generate code for: the model, its symbols and the three functions' entries.
#[derive(Debug, Clone, PartialEq)]
pub struct EomCode<'a> {
    /// Model name (for the header comment and MATLAB's function name).
    pub model: &'a str,
    /// The equations the functions belong to, for the header comment.
    pub equation: &'static str,
    /// Parameters and coordinates.
    pub symbols: &'a Symbols,
    /// M(q).
    pub mass: Entries,
    /// C(q, q̇).
    pub coriolis: Entries,
    /// g(q).
    pub gravity: Entries,
}

/// A parameter name that is not an identifier in the target language.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("parameter `{0}` is not an identifier in generated code; rename the module")]
pub struct BadName(pub String);

/// One function to write.
struct Function<'e> {
    name: &'static str,
    /// What it returns, for the doc comment.
    what: &'static str,
    rates: bool,
    entries: &'e Entries,
}

/// The shared walk; the language decides the spelling.
struct Emitter<'a> {
    lang: Language,
    symbols: &'a Symbols,
    numeric: bool,
    n: usize,
}

impl Emitter<'_> {
    fn q(&self, i: usize) -> String {
        match self.lang {
            Language::Matlab => format!("q({})", i + 1),
            _ => format!("q[{i}]"),
        }
    }

    fn qd(&self, i: usize) -> String {
        match self.lang {
            Language::Matlab => format!("qd({})", i + 1),
            _ => format!("qd[{i}]"),
        }
    }

    fn trig(&self, f: &str, i: usize) -> String {
        let q = self.q(i);
        match self.lang {
            Language::Rust => format!("{q}.{f}()"),
            Language::Python => format!("math.{f}({q})"),
            Language::C | Language::Matlab => format!("{f}({q})"),
        }
    }

    fn param(&self, k: usize) -> String {
        let name = &self.symbols.params[k].name;
        match self.lang {
            Language::Rust | Language::Matlab => format!("p.{name}"),
            Language::C => format!("p->{name}"),
            Language::Python => name.clone(),
        }
    }

    fn var(&self, v: Var) -> String {
        let i = v.index as usize;
        match v.kind {
            VarKind::Param => self.param(i),
            VarKind::Coordinate => self.q(i),
            VarKind::Sin => format!("sin_q{i}"),
            VarKind::Cos => format!("cos_q{i}"),
            VarKind::Rate => self.qd(i),
            // accelerations do not occur in M, C, g
            VarKind::Acceleration => format!("qdd[{i}]"),
        }
    }

    /// A polynomial as plain arithmetic: `2.0*p.m*sin_q1*sin_q1 - p.g`.
    fn poly(&self, p: &Poly<f64>) -> String {
        let mut out = String::new();
        for (k, (m, c)) in p.terms().iter().enumerate() {
            let mut factors: Vec<String> = Vec::new();
            if c.abs() != 1.0 || m.factors().is_empty() {
                factors.push(literal(c.abs()));
            }
            for &(v, e) in m.factors() {
                let name = self.var(v);
                factors.extend(std::iter::repeat_n(name, e as usize));
            }
            let body = factors.join("*");
            match (k, *c < 0.0) {
                (0, false) => out.push_str(&body),
                (0, true) => {
                    out.push('-');
                    out.push_str(&body);
                }
                (_, false) => write!(out, " + {body}").unwrap_or(()),
                (_, true) => write!(out, " - {body}").unwrap_or(()),
            }
        }
        if out.is_empty() { literal(0.0) } else { out }
    }

    /// The expression with the model's values substituted, or with every parameter kept.
    fn prepare(&self, e: &Expr) -> Poly<f64> {
        if self.numeric {
            e.substitute(&self.symbols.values())
        } else {
            e.substitute(&vec![None; self.symbols.params.len()])
        }
    }

    fn local(&self, name: &str, value: &str) -> String {
        match self.lang {
            Language::Rust => format!("    let {name} = {value};\n"),
            Language::C => format!("    const double {name} = {value};\n"),
            Language::Python => format!("    {name} = {value}\n"),
            Language::Matlab => format!("  {name} = {value};\n"),
        }
    }

    /// The parameters some entry uses, in table order.
    fn used_params(&self, all: &[&Entries]) -> Vec<usize> {
        let mut out: Vec<usize> = all
            .iter()
            .flat_map(|e| e.rows.iter().flatten().chain(e.denominator.as_ref()))
            .flat_map(Expr::params)
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    fn signature(&self, f: &Function, params: &[usize]) -> String {
        let n = self.n;
        let rates = f.rates;
        match self.lang {
            Language::Rust => {
                let qd = if rates { format!(", qd: &[f64; {n}]") } else { String::new() };
                let p = if self.numeric { String::new() } else { ", p: &Params".into() };
                let ret = if f.entries.vector { format!("[f64; {n}]") } else { format!("[[f64; {n}]; {n}]") };
                format!(
                    "/// {}\n#[allow(unused_variables, clippy::all)]\npub fn {}(q: &[f64; {n}]{qd}{p}) -> {ret} {{\n",
                    f.what, f.name
                )
            }
            Language::C => {
                let qd = if rates { format!(", const double qd[{n}]") } else { String::new() };
                let p = if self.numeric { String::new() } else { ", const struct modyn_params *p".into() };
                let out = if f.entries.vector { format!("double out[{n}]") } else { format!("double out[{n}][{n}]") };
                format!("/* {} */\nvoid {}(const double q[{n}]{qd}{p}, {out})\n{{\n", f.what, f.name)
            }
            Language::Python => {
                let qd = if rates { ", qd" } else { "" };
                let p = if self.numeric || params.is_empty() {
                    String::new()
                } else {
                    let kw: Vec<String> = params
                        .iter()
                        .map(|&k| format!("{}={}", self.symbols.params[k].name, literal(self.symbols.params[k].value)))
                        .collect();
                    format!(", *, {}", kw.join(", "))
                };
                format!("def {}(q{qd}{p}):\n    \"\"\"{}\"\"\"\n", f.name, f.what)
            }
            Language::Matlab => {
                let qd = if rates { ", qd" } else { "" };
                let p = if self.numeric { "" } else { ", p" };
                format!("function out = {}(q{qd}{p})\n  % {}\n", f.name, f.what)
            }
        }
    }

    /// The body: sines, the denominator, the entries.
    fn body(&self, f: &Function) -> String {
        let mut out = String::new();
        let numerators: Vec<Vec<Poly<f64>>> =
            f.entries.rows.iter().map(|row| row.iter().map(|e| self.prepare(e)).collect()).collect();
        let denominator = f.entries.denominator.as_ref().map(|d| self.prepare(d));
        // the sines and cosines, once each
        let mut trig: Vec<Var> = numerators
            .iter()
            .flatten()
            .chain(denominator.as_ref())
            .flat_map(|p| p.terms().iter().flat_map(|(m, _)| m.factors().iter().map(|(v, _)| *v)))
            .filter(|v| matches!(v.kind, VarKind::Sin | VarKind::Cos))
            .collect();
        trig.sort_unstable();
        trig.dedup();
        for v in trig {
            let f = if v.kind == VarKind::Sin { "sin" } else { "cos" };
            out.push_str(&self.local(&self.var(v), &self.trig(f, v.index as usize)));
        }
        if let Some(d) = &denominator {
            out.push_str(&self.local("inv", &format!("{} / ({})", literal(1.0), self.poly(d))));
        }
        let entry = |p: &Poly<f64>| match (&denominator, p.is_zero()) {
            (Some(_), false) => format!("({}) * inv", self.poly(p)),
            _ => self.poly(p),
        };
        let mut cells: Vec<Vec<String>> = numerators.iter().map(|row| row.iter().map(&entry).collect()).collect();
        // a symmetric pair (M, and C where it happens to be) is computed once, as a local
        if !f.entries.vector {
            for i in 0..cells.len() {
                for j in i + 1..cells[i].len().min(cells.len()) {
                    if cells[i][j] == cells[j][i] && !numerators[i][j].is_zero() {
                        let name = format!("e{i}_{j}");
                        out.push_str(&self.local(&name, &cells[i][j]));
                        (cells[i][j], cells[j][i]) = (name.clone(), name);
                    }
                }
            }
        }
        let join_row = |row: &[String], sep: &str| row.join(sep);
        match self.lang {
            Language::Rust => {
                let rows: Vec<String> = if f.entries.vector {
                    cells.iter().map(|r| format!("        {},\n", r[0])).collect()
                } else {
                    cells.iter().map(|r| format!("        [{}],\n", join_row(r, ", "))).collect()
                };
                let _ = write!(out, "    [\n{}    ]\n}}\n", rows.concat());
            }
            Language::C => {
                for (i, r) in cells.iter().enumerate() {
                    for (j, c) in r.iter().enumerate() {
                        let target = if f.entries.vector { format!("out[{i}]") } else { format!("out[{i}][{j}]") };
                        let _ = writeln!(out, "    {target} = {c};");
                    }
                }
                out.push_str("}\n");
            }
            Language::Python => {
                let rows: Vec<String> = if f.entries.vector {
                    cells.iter().map(|r| format!("        {},\n", r[0])).collect()
                } else {
                    cells.iter().map(|r| format!("        [{}],\n", join_row(r, ", "))).collect()
                };
                let _ = write!(out, "    return [\n{}    ]\n", rows.concat());
            }
            Language::Matlab => {
                let rows: Vec<String> = cells.iter().map(|r| format!("    {}", join_row(r, ", "))).collect();
                let _ = write!(out, "  out = [\n{}\n  ];\nend\n", rows.join(";\n"));
            }
        }
        out
    }

    fn header(&self, code: &EomCode, params: &[usize]) -> String {
        let s = self.symbols;
        let coords: Vec<String> = s
            .coordinates
            .iter()
            .zip(&s.kinds)
            .enumerate()
            .map(|(i, (name, kind))| {
                let unit = if *kind == JointKind::Rotation { "rad" } else { "m" };
                let index = if self.lang == Language::Matlab { i + 1 } else { i };
                let q = if self.lang == Language::Matlab { format!("q({index})") } else { format!("q[{index}]") };
                format!("{q} = {name} [{unit}]")
            })
            .collect();
        let lines = [
            format!(
                "Equations of motion of `{}`, generated by modyn {} (do not edit).",
                code.model,
                env!("CARGO_PKG_VERSION")
            ),
            format!("{}, SI units (kg, m, s, rad).", code.equation),
            format!("Coordinates: {}; qd in the same order.", coords.join(", ")),
            if self.numeric {
                "The model's parameter values are substituted.".to_string()
            } else {
                "Parameters default to the model's values.".to_string()
            },
        ];
        let mut out = String::new();
        match self.lang {
            Language::Rust => {
                for l in &lines {
                    let _ = writeln!(out, "//! {l}");
                }
                if !self.numeric {
                    out.push_str("\n/// The model's parameters [SI]; `Params::default()` holds the model's values.\n");
                    out.push_str(
                        "#[derive(Debug, Clone, Copy, PartialEq)]\n#[allow(non_snake_case)]\npub struct Params {\n",
                    );
                    for &k in params {
                        let _ = writeln!(out, "    /// {}", kind_note(s, k));
                        let _ = writeln!(out, "    pub {}: f64,", s.params[k].name);
                    }
                    out.push_str("}\n\nimpl Default for Params {\n    fn default() -> Self {\n        Params {\n");
                    for &k in params {
                        let _ = writeln!(out, "            {}: {},", s.params[k].name, literal(s.params[k].value));
                    }
                    out.push_str("        }\n    }\n}\n");
                }
            }
            Language::C => {
                out.push_str("/*\n");
                for l in &lines {
                    let _ = writeln!(out, " * {l}");
                }
                out.push_str(" */\n#include <math.h>\n");
                if !self.numeric {
                    out.push_str("\n/* The model's parameters [SI]. */\nstruct modyn_params {\n");
                    for &k in params {
                        let _ = writeln!(out, "    double {}; /* {} */", s.params[k].name, kind_note(s, k));
                    }
                    out.push_str(
                        "};\n\n/* The model's values. */\nstatic const struct modyn_params modyn_default_params = {\n",
                    );
                    for &k in params {
                        let _ = writeln!(out, "    .{} = {},", s.params[k].name, literal(s.params[k].value));
                    }
                    out.push_str("};\n");
                }
            }
            Language::Python => {
                out.push_str("\"\"\"");
                out.push_str(&lines.join("\n"));
                out.push_str("\n\"\"\"\n\nimport math\n");
            }
            Language::Matlab => {
                let name = matlab_name(code.model);
                let p = if self.numeric { "" } else { ", p" };
                let _ = writeln!(out, "function [M, C, G] = {name}(q, qd{p})");
                for l in &lines {
                    let _ = writeln!(out, "  % {l}");
                }
                if !self.numeric {
                    let fields: Vec<String> = params
                        .iter()
                        .map(|&k| format!("'{}', {}", s.params[k].name, literal(s.params[k].value)))
                        .collect();
                    let _ = writeln!(out, "  if nargin < 3\n    p = struct({});\n  end", fields.join(", "));
                }
                let _ = writeln!(
                    out,
                    "  M = mass_matrix(q{p});\n  C = coriolis_matrix(q, qd{p});\n  G = gravity(q{p});\nend"
                );
            }
        }
        out
    }
}

/// `trttr-demining` → `trttr_demining_eom`.
fn matlab_name(model: &str) -> String {
    let mut s: String = model.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    if !s.starts_with(|c: char| c.is_ascii_alphabetic()) {
        s.insert_str(0, "m_");
    }
    s + "_eom"
}

fn kind_note(s: &Symbols, k: usize) -> String {
    format!("{:?}, model value {}", s.params[k].kind, literal(s.params[k].value))
}

/// A finite f64 as a literal every target reads as a floating-point number (`2.0`, `0.5`,
/// `1e-7`): the shortest representation that reads back to the same value.
fn literal(x: f64) -> String {
    format!("{x:?}")
}

/// Words no parameter may be called in any of the targets.
const RESERVED: [&str; 12] = ["q", "qd", "p", "out", "inv", "math", "M", "C", "G", "double", "const", "struct"];

/// The source text of `mass_matrix`, `coriolis_matrix` and `gravity` for `code` in `lang`; with
/// `numeric` the model's parameter values are substituted.
pub fn emit(code: &EomCode, lang: Language, numeric: bool) -> Result<String, BadName> {
    let s = code.symbols;
    for p in &s.params {
        let ok = p.name.starts_with(|c: char| c.is_ascii_alphabetic())
            && p.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            && !RESERVED.contains(&p.name.as_str())
            && !p.name.starts_with("sin_q")
            && !p.name.starts_with("cos_q");
        if !ok {
            return Err(BadName(p.name.clone()));
        }
    }
    let e = Emitter { lang, symbols: s, numeric, n: s.coordinates.len() };
    let functions = [
        Function { name: "mass_matrix", what: "M(q), the mass matrix [SI].", rates: false, entries: &code.mass },
        Function {
            name: "coriolis_matrix",
            what: "C(q, qd), the Coriolis matrix (Christoffel form) [SI].",
            rates: true,
            entries: &code.coriolis,
        },
        Function {
            name: "gravity",
            what: "g(q), the gravity vector [N or N*m].",
            rates: false,
            entries: &code.gravity,
        },
    ];
    let params = e.used_params(&[&code.mass, &code.coriolis, &code.gravity]);
    let mut out = e.header(code, &params);
    for f in &functions {
        out.push('\n');
        if lang == Language::Python {
            out.push('\n');
        }
        out.push_str(&e.signature(f, &params));
        out.push_str(&e.body(f));
    }
    Ok(out)
}
