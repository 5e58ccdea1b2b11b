//! Code generation: functions evaluating M(q), C(q, q̇) and g(q) in Rust, C, Python or MATLAB —
//! what seed 001's appendix does with `matlabFunction`, without the per-call symbolic overhead.
//!
//! The functions are written from a straight-line [`Program`] ([`super::trace`]):
//! - for a chain ([`chain_code`]), the numeric engine's own recursions — CRBA for M, the
//!   Coriolis recursion for C, RNEA at rest for g — traced once for the model, so the code grows
//!   like their operation count (O(n²) for C) however the frames are rotated, where the
//!   expanded closed forms grow combinatorially (310 MB of C for the six-module chain);
//! - for the vehicle ([`super::VehicleEquations::code`]), its closed forms M̄ = N / den and
//!   C̄ = H / den', products of the same factors shared.
//!
//! One walk over the program writes every language; a [`Language`] only says how a variable, a
//! sine, a local, a function header and a returned matrix are spelled. The sines and cosines a
//! function needs are computed once at its top (`sin_q2 = sin(q[1])` for a coordinate named `q2`); every node used more than
//! once (and any long one) becomes a local `tK`, the rest is written inline.
//!
//! Coordinates are indexed in the order the model lists them (the order `modyn eom --format json`
//! prints as `coordinates`, or `reduced_coordinates` for the vehicle). Without numeric parameters
//! the model's parameters are arguments — Python keyword arguments, a `Params` struct in Rust and
//! C, a struct `p` in MATLAB — defaulting to the model's values; with them, the values are folded
//! in and the functions take only the state.

use std::fmt::Write;

use nalgebra::Vector3;
use num_traits::Zero;

use super::derive::{ChainSymbols, SymbolicError, Symbols, chain_symbols};
use super::expr::{Expr, Var, VarKind};
use super::trace::{Node, Program, Sym, record_simplified};
use crate::dynamics::chain::{Workspace, coriolis_matrix, crba, gravity};
use crate::math::spatial::Number;
use crate::model::{Chain, ChainModel, JointKind, ModuleConstants};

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

/// The results of one generated function: a matrix, or a vector (one entry per row).
#[derive(Debug, Clone, PartialEq)]
pub struct Entries {
    /// Rows of program nodes.
    pub rows: Vec<Vec<Sym>>,
    /// Whether the result is a vector (the rows' single entries).
    pub vector: bool,
}

/// What to generate code for: the model, its symbols, the program and the three functions'
/// results in it.
#[derive(Debug, Clone)]
pub struct EomCode {
    /// Model name (for the header comment and MATLAB's function name).
    pub model: String,
    /// The equations the functions belong to, for the header comment.
    pub equation: &'static str,
    /// Parameters and coordinates.
    pub symbols: Symbols,
    /// Whether the model's parameter values are folded in (else they are inputs).
    pub numeric: bool,
    /// Every function's arithmetic.
    pub program: Program,
    /// M(q).
    pub mass: Entries,
    /// C(q, q̇).
    pub coriolis: Entries,
    /// g(q).
    pub gravity: Entries,
}

/// `e` as a program node: its terms summed in order, each the product of its factors times its
/// coefficient; a parameter is its value in `values` when that is given, else an input.
pub fn sym_of(e: &Expr, values: Option<&[Option<f64>]>) -> Sym {
    let none = vec![None; e.params().iter().max().map_or(0, |&k| k + 1)];
    let poly = e.substitute(values.unwrap_or(&none));
    poly.terms().iter().fold(Sym::zero(), |sum, (m, c)| {
        let product =
            m.factors().iter().fold(Sym::constant(1.0), |p, &(v, power)| (0..power).fold(p, |p, _| p * Sym::input(v)));
        sum + product * Sym::constant(*c)
    })
}

/// M, C and g of `chain` as the engine's recursions traced ([`super::trace`]); with `numeric`
/// the model's values are folded in.
///
/// ```
/// use modyn::symbolic::{Language, chain_code, emit};
/// let arm = modyn::input::builtin::chain("planar-2link.toml").unwrap();
/// let python = emit(&chain_code(&arm, true).unwrap(), Language::Python).unwrap();
/// assert!(python.contains("def mass_matrix(q") && python.contains("cos_q2 = math.cos(q[1])"));
/// ```
pub fn chain_code(chain: &Chain, numeric: bool) -> Result<EomCode, SymbolicError> {
    let ChainSymbols { symbols, modules, gravity: g } = chain_symbols(chain)?;
    let values = symbols.values();
    let n = chain.dof();
    let ((mass, coriolis, gravity_vector), program) = record_simplified(|| {
        let sym = |e: &Expr| sym_of(e, numeric.then_some(values.as_slice()));
        let constants: Vec<ModuleConstants<Sym>> = modules.iter().map(|m| m.map(sym)).collect();
        let model = ChainModel::from_constants(chain, &constants, Vector3::from_fn(|k, _| sym(&g[k])));
        let mut ws = Workspace::new(&model);
        let q: Vec<Sym> = (0..n).map(|i| Sym::input(Var::q(i))).collect();
        let qd: Vec<Sym> = (0..n).map(|i| Sym::input(Var::qd(i))).collect();
        let rows = |m: &nalgebra::DMatrix<Sym>| (0..n).map(|i| (0..n).map(|j| m[(i, j)]).collect()).collect();
        let mass: Vec<Vec<Sym>> = rows(crba(&model, &mut ws, &q));
        let gravity_vector: Vec<Vec<Sym>> = gravity(&model, &mut ws, &q).iter().map(|&x| vec![x]).collect();
        let coriolis: Vec<Vec<Sym>> = rows(coriolis_matrix(&model, &mut ws, &q, &qd));
        (mass, coriolis, gravity_vector)
    });
    Ok(EomCode {
        model: chain.name.clone(),
        equation: "M(q) qdd + C(q, qd) qd + g(q) = tau (tau in N or N*m)",
        symbols,
        numeric,
        program,
        mass: Entries { rows: mass, vector: false },
        coriolis: Entries { rows: coriolis, vector: false },
        gravity: Entries { rows: gravity_vector, vector: true },
    })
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

/// How tightly a piece of generated text binds, for parentheses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Binding {
    /// a + b, a − b, −a, a negative literal.
    Sum,
    /// a · b, 1 / a.
    Product,
    /// A name, a literal, a call.
    Atom,
}

/// A node written out: its text and how tightly it binds.
#[derive(Debug, Clone)]
struct Text {
    text: String,
    binding: Binding,
}

impl Text {
    fn atom(text: String) -> Text {
        Text { text, binding: Binding::Atom }
    }

    /// The text as an operand that must bind at least as tightly as `at_least`.
    fn operand(&self, at_least: Binding) -> String {
        if self.binding >= at_least { self.text.clone() } else { format!("({})", self.text) }
    }
}

/// A node written inline longer than this becomes a local, to keep lines readable.
const INLINE_LIMIT: usize = 72;

/// The shared walk; the language decides the spelling.
struct Emitter<'a> {
    lang: Language,
    symbols: &'a Symbols,
    program: &'a Program,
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

    /// `f(x)` for a math function f of the language.
    fn call(&self, f: &str, x: &str) -> String {
        match self.lang {
            Language::Rust if x.contains(' ') => format!("({x}).{f}()"),
            Language::Rust => format!("{x}.{f}()"),
            Language::Python => format!("math.{f}({x})"),
            Language::C | Language::Matlab => format!("{f}({x})"),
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
            // named after the coordinate, as the model names it (fix 11 of issue 15)
            VarKind::Sin => format!("sin_{}", self.symbols.coordinates[i]),
            VarKind::Cos => format!("cos_{}", self.symbols.coordinates[i]),
            VarKind::Rate => self.qd(i),
            // accelerations do not occur in M, C, g
            VarKind::Acceleration => format!("qdd[{i}]"),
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

    /// The nodes the results of `functions` depend on, by index, with their number of uses
    /// (by other such nodes and by the results).
    fn uses(&self, functions: &[&Entries]) -> Vec<u32> {
        let mut uses = vec![0u32; self.program.len()];
        let mut stack: Vec<Sym> = functions.iter().flat_map(|e| e.rows.iter().flatten().copied()).collect();
        while let Some(s) = stack.pop() {
            uses[s.index()] += 1;
            if uses[s.index()] == 1 {
                stack.extend(self.program.node(s).operands());
            }
        }
        uses
    }

    /// The parameters some function uses, in table order.
    fn used_params(&self, functions: &[&Entries]) -> Vec<usize> {
        let uses = self.uses(functions);
        let mut out: Vec<usize> = (0..self.program.len())
            .filter(|&k| uses[k] > 0)
            .filter_map(|k| match self.program.node(Sym::from_index(k)) {
                Node::Input(v) if v.kind == VarKind::Param => Some(v.index as usize),
                _ => None,
            })
            .collect();
        out.sort_unstable();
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

    /// The text of one node from its operands' texts.
    fn node_text(&self, node: Node, text: &[Option<Text>]) -> Text {
        let t = |s: Sym| text[s.index()].as_ref().expect("operands come before their node");
        match node {
            Node::Const(_) => {
                let x = node.constant().unwrap_or(0.0);
                let binding = if x < 0.0 { Binding::Sum } else { Binding::Atom };
                Text { text: literal(x), binding }
            }
            Node::Input(v) => Text::atom(self.var(v)),
            Node::Add(a, b) => Text {
                text: format!("{} + {}", t(a).operand(Binding::Sum), t(b).operand(Binding::Product)),
                binding: Binding::Sum,
            },
            Node::Sub(a, b) => Text {
                text: format!("{} - {}", t(a).operand(Binding::Sum), t(b).operand(Binding::Product)),
                binding: Binding::Sum,
            },
            Node::Mul(a, b) => Text {
                text: format!("{}*{}", t(a).operand(Binding::Product), t(b).operand(Binding::Atom)),
                binding: Binding::Product,
            },
            Node::Neg(a) => Text { text: format!("-{}", t(a).operand(Binding::Product)), binding: Binding::Sum },
            Node::Recip(a) => {
                Text { text: format!("{} / {}", literal(1.0), t(a).operand(Binding::Atom)), binding: Binding::Product }
            }
            Node::Sin(a) => Text::atom(self.call("sin", &t(a).text)),
            Node::Cos(a) => Text::atom(self.call("cos", &t(a).text)),
        }
    }

    /// The body: sines and cosines, the locals, the results.
    fn body(&self, f: &Function) -> String {
        let mut out = String::new();
        let uses = self.uses(&[f.entries]);
        // the sines and cosines, once each
        for k in (0..self.program.len()).filter(|&k| uses[k] > 0) {
            if let Node::Input(v) = self.program.node(Sym::from_index(k))
                && matches!(v.kind, VarKind::Sin | VarKind::Cos)
            {
                let name = if v.kind == VarKind::Sin { "sin" } else { "cos" };
                out.push_str(&self.local(&self.var(v), &self.call(name, &self.q(v.index as usize))));
            }
        }
        let mut text: Vec<Option<Text>> = vec![None; self.program.len()];
        let mut locals = 0usize;
        for k in (0..self.program.len()).filter(|&k| uses[k] > 0) {
            let node = self.program.node(Sym::from_index(k));
            let written = self.node_text(node, &text);
            let compound = !matches!(node, Node::Const(_) | Node::Input(_));
            text[k] = Some(if compound && (uses[k] > 1 || written.text.len() > INLINE_LIMIT) {
                let name = format!("t{locals}");
                locals += 1;
                out.push_str(&self.local(&name, &written.text));
                Text::atom(name)
            } else {
                written
            });
        }
        let cell = |s: &Sym| text[s.index()].as_ref().map_or_else(|| literal(0.0), |t| t.text.clone());
        let cells: Vec<Vec<String>> = f.entries.rows.iter().map(|row| row.iter().map(cell).collect()).collect();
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
                let name = matlab_name(&code.model);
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

/// `tK`, the name of a generated local.
fn is_local_name(name: &str) -> bool {
    name.strip_prefix('t').is_some_and(|k| !k.is_empty() && k.chars().all(|c| c.is_ascii_digit()))
}

/// Words no parameter may be called in any of the targets.
const RESERVED: [&str; 12] = ["q", "qd", "p", "out", "inv", "math", "M", "C", "G", "double", "const", "struct"];

/// The source text of `mass_matrix`, `coriolis_matrix` and `gravity` for `code` in `lang`.
///
/// ```
/// use modyn::symbolic::{Language, chain_code, emit};
/// let arm = modyn::input::builtin::chain("pendulum.toml").unwrap();
/// let c = emit(&chain_code(&arm, false).unwrap(), Language::C).unwrap();
/// assert!(c.contains("void mass_matrix("));
/// ```
pub fn emit(code: &EomCode, lang: Language) -> Result<String, BadName> {
    let s = &code.symbols;
    for p in &s.params {
        let ok = p.name.starts_with(|c: char| c.is_ascii_alphabetic())
            && p.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            && !RESERVED.contains(&p.name.as_str())
            && !p.name.starts_with("sin_")
            && !p.name.starts_with("cos_")
            && !is_local_name(&p.name);
        if !ok {
            return Err(BadName(p.name.clone()));
        }
    }
    let e = Emitter { lang, symbols: s, program: &code.program, numeric: code.numeric, n: s.coordinates.len() };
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
