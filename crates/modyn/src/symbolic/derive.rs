//! The equations of motion of a serial chain in closed form, from the same [`Chain`] the numeric
//! engine uses.
//!
//! Kinematics by the body-frame recursion (each quantity in the frame of its body, so that one
//! joint's sin and cos enter per step rather than products of all the rotations before it):
//!   R_i = P_i (1 + sin q_i [a_i]× + (1 − cos q_i) [a_i]×²)  (rotation; Rodrigues), R_i = P_i (translation),
//!   r_i = p_i (+ q_i P_i a_i for a translation): the body's origin in the parent frame,
//!   ω_i = R_iᵀ ω_{i−1} (+ a_i q̇_i),  v_i = R_iᵀ (v_{i−1} + ω_{i−1} × r_i) (+ a_i q̇_i),
//!   v_ci = v_i + ω_i × c_i,  γ_i = R_iᵀ γ_{i−1} (gravity in body i),  h_i = h_{i−1} + γ_{i−1} · r_i (= g · o_i).
//! Then T = ½ Σ (m_i v_ci · v_ci + ω_i · I_i ω_i), V = −Σ m_i (h_i + γ_i · c_i), M = ∂²T/∂q̇²,
//! C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k, g = ∂V/∂q and
//! τ_i = Σ_j M_ij q̈_j + Σ_j C_ij q̇_j + g_i.

// M, ∂M/∂q and C are indexed by i, j, k as the textbook writes them.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Matrix3, Vector3};

use super::expr::{Expr, Var, VarKind};
use super::rational::Rational;
use crate::model::{Chain, JointKind, ModuleConstants};

/// A constant of the model is taken as exactly 0 or ±1 within this distance: the loader builds
/// rotations from degrees, and cos 90° in f64 is 6.1e-17, not 0. The change is far below every
/// tolerance the results are used with (the cross-checks' 1e-12).
const SNAP: f64 = 1e-14;

/// What a parameter is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamKind {
    /// A body's mass [kg].
    Mass,
    /// A component of a body's centre of mass in its frame [m].
    CentreOfMass,
    /// A component of a joint frame's placement in the previous frame [m].
    Placement,
    /// An entry of a body's inertia tensor about its centre of mass [kg·m²].
    Inertia,
    /// Another length: the vehicle's joint-to-axle distances, its wheel radius [m].
    Length,
    /// Gravitational acceleration, or one of its components [m/s²].
    Gravity,
    /// A dimensionless constant of the model: an entry of a joint axis or of a placement
    /// rotation that is not exactly 0 or ±1.
    Constant,
}

/// One named parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Param {
    /// Plain-text name (`m_v1`, `l_v2_y`, `I_q1_zz`, `g`).
    pub name: String,
    /// LaTeX form.
    pub latex: String,
    /// What it is.
    pub kind: ParamKind,
    /// Its value in the model [SI].
    pub value: f64,
}

/// The variables of a derivation: parameters and coordinates, for printing and evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Symbols {
    /// The parameters, indexed by [`Var::param`].
    pub params: Vec<Param>,
    /// The coordinates' names (the modules'), indexed by coordinate.
    pub coordinates: Vec<String>,
    /// Each coordinate's kind.
    pub kinds: Vec<JointKind>,
}

impl Symbols {
    /// The value of `v` at the state (q, q̇, q̈) with the model's parameter values. Panics if an
    /// index is out of range (a programmer error: the state must have one entry per coordinate).
    pub fn value(&self, v: Var, q: &[f64], qd: &[f64], qdd: &[f64]) -> f64 {
        let k = v.index as usize;
        match v.kind {
            VarKind::Param => self.params[k].value,
            VarKind::Coordinate => q[k],
            VarKind::Sin => q[k].sin(),
            VarKind::Cos => q[k].cos(),
            VarKind::Rate => qd[k],
            VarKind::Acceleration => qdd[k],
        }
    }

    /// The index of the parameter called `name`.
    pub fn param(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.name == name)
    }

    /// The model's value of every parameter, for [`Expr::substitute`].
    pub fn values(&self) -> Vec<Option<f64>> {
        self.params.iter().map(|p| Some(p.value)).collect()
    }
}

/// A chain the symbolic layer cannot handle.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SymbolicError {
    /// Two parameters would have the same name.
    #[error("two parameters would both be called `{0}`; rename a module")]
    DuplicateName(String),
    /// A coefficient left the i128 range (not seen on any chain of practical size).
    #[error("an exact coefficient overflowed i128 while deriving `{0}`; the chain is too long for exact arithmetic")]
    Overflow(String),
    /// A reduced form still depends on a coordinate it must not (the vehicle's heading or
    /// position): a derivation error, reported rather than printed.
    #[error("the reduced equations of `{0}` still depend on a dependent coordinate")]
    NotReduced(String),
    /// The closed forms would be too long to derive and print (fix 1 of issue 15: a 12-module
    /// chain once took 3.3 GB and aborted); refused before the products are expanded.
    #[error(
        "the closed forms of `{model}` would have about {estimated_terms:.1e} terms (estimated at module \
         `{module}`), more than the limit of {limit} terms; `modyn eom MODEL --emit LANG` writes compact code \
         for any chain (or raise the limit with --max-terms)"
    )]
    TooLarge {
        /// The chain.
        model: String,
        /// The module at which the estimate passed the limit.
        module: String,
        /// The estimate (a bound on the terms before like terms are collected).
        estimated_terms: f64,
        /// The limit.
        limit: usize,
    },
    /// A model constant is not finite.
    #[error("module `{module}`: {what} is not finite")]
    NotFinite {
        /// The module.
        module: String,
        /// Which constant.
        what: String,
    },
}

/// The equations of motion of a chain in closed form.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainEquations {
    /// Model name.
    pub model: String,
    /// Parameters and coordinates.
    pub symbols: Symbols,
    /// Kinetic energy T(q, q̇) [J].
    pub kinetic_energy: Expr,
    /// Potential energy V(q) [J] (0 at q = 0 with the base at the origin, as the numeric engine).
    pub potential_energy: Expr,
    /// M(q), n × n, row-major.
    pub mass: Vec<Vec<Expr>>,
    /// C(q, q̇) in Christoffel form, n × n, row-major.
    pub coriolis: Vec<Vec<Expr>>,
    /// g(q) = ∂V/∂q.
    pub gravity: Vec<Expr>,
    /// τ_i = Σ_j M_ij q̈_j + Σ_j C_ij q̇_j + g_i.
    pub tau: Vec<Expr>,
}

type V3 = [Expr; 3];
type M3 = [[Expr; 3]; 3];

fn zero3() -> V3 {
    [Expr::zero(), Expr::zero(), Expr::zero()]
}

fn dot(a: &V3, b: &V3) -> Expr {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

fn add3(a: &V3, b: &V3) -> V3 {
    [a[0].add(&b[0]), a[1].add(&b[1]), a[2].add(&b[2])]
}

fn scale3(a: &V3, s: &Expr) -> V3 {
    [a[0].mul(s), a[1].mul(s), a[2].mul(s)]
}

fn cross(a: &V3, b: &V3) -> V3 {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

/// Rᵀ x.
fn transpose_times(r: &M3, x: &V3) -> V3 {
    std::array::from_fn(|j| r[0][j].mul(&x[0]).add(&r[1][j].mul(&x[1])).add(&r[2][j].mul(&x[2])))
}

/// A · x.
fn times(a: &M3, x: &V3) -> V3 {
    std::array::from_fn(|i| dot(&a[i], x))
}

/// A · B.
fn mat_mul(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..3).fold(Expr::zero(), |acc, k| acc.add(&a[i][k].mul(&b[k][j]))))
    })
}

/// Builds the parameter table while the chain is read.
struct Table {
    params: Vec<Param>,
}

impl Table {
    fn push(&mut self, name: String, latex: String, kind: ParamKind, value: f64) -> Expr {
        self.params.push(Param { name, latex, kind, value });
        Expr::var(Var::param(self.params.len() - 1))
    }

    /// A constant that is exactly 0 or ±1 (within [`SNAP`]) stays a number; any other becomes
    /// the parameter `name`.
    fn constant(&mut self, value: f64, name: String, latex: String, kind: ParamKind) -> Expr {
        for exact in [0i64, 1, -1] {
            if (value - exact as f64).abs() <= SNAP {
                return Expr::int(exact);
            }
        }
        self.push(name, latex, kind, value)
    }

    /// A length or gravity component: 0 stays 0; any other value is the parameter `name` (its
    /// sign is part of the value, so the symbol reads as the model's number).
    fn length(&mut self, value: f64, name: String, latex: String, kind: ParamKind) -> Expr {
        if value == 0.0 { Expr::zero() } else { self.push(name, latex, kind, value) }
    }
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// `v1` → `\mathrm{v1}`, underscores escaped.
fn latex_name(name: &str) -> String {
    format!("\\mathrm{{{}}}", name.replace('_', "\\_"))
}

/// A chain's numbers as parameters: the table, each module's symbols and gravity.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainSymbols {
    /// Parameters and coordinates.
    pub symbols: Symbols,
    /// The modules' numbers, base first: each an exact 0 or ±1, or a named parameter.
    pub modules: Vec<ModuleConstants<Expr>>,
    /// The gravity vector.
    pub gravity: [Expr; 3],
}

/// Names every number of `chain` (`m_v1`, `l_v2_y`, `I_q1_zz`, `g`, …); 0 and ±1 stay numbers.
pub fn chain_symbols(chain: &Chain) -> Result<ChainSymbols, SymbolicError> {
    let mut t = Table { params: Vec::new() };
    for m in &chain.modules {
        let finite = |x: &[f64]| x.iter().all(|v| v.is_finite());
        for (what, ok) in [
            ("the axis", finite(m.axis.as_slice())),
            ("the placement", finite(m.placement_m.as_slice())),
            ("the placement rotation", finite(m.placement_rotation.matrix().as_slice())),
            ("the mass", m.body.mass_kg.is_finite()),
            ("the centre of mass", finite(m.body.com_m.as_slice())),
            ("the inertia", finite(m.body.inertia_kg_m2.as_slice())),
        ] {
            if !ok {
                return Err(SymbolicError::NotFinite { module: m.name.clone(), what: what.into() });
            }
        }
    }

    // gravity: one parameter g when it lies along an axis, else one per non-zero component
    let gv = chain.gravity_m_s2;
    let nonzero: Vec<usize> = (0..3).filter(|&k| gv[k] != 0.0).collect();
    let gravity: V3 = if let [k] = nonzero[..] {
        let g = t.push("g".into(), "g".into(), ParamKind::Gravity, gv[k].abs());
        std::array::from_fn(|j| if j == k { g.scale(Rational::int(gv[k].signum() as i64)) } else { Expr::zero() })
    } else {
        std::array::from_fn(|j| t.length(gv[j], format!("g_{}", AXES[j]), format!("g_{}", AXES[j]), ParamKind::Gravity))
    };
    let mut modules = Vec::with_capacity(chain.dof());
    for m in &chain.modules {
        let name = &m.name;
        let ln = latex_name(name);
        let mass = t.push(format!("m_{name}"), format!("m_{{{ln}}}"), ParamKind::Mass, m.body.mass_kg);
        let com: V3 = std::array::from_fn(|k| {
            t.length(
                m.body.com_m[k],
                format!("lc_{name}_{}", AXES[k]),
                format!("l_{{c,{ln},{}}}", AXES[k]),
                ParamKind::CentreOfMass,
            )
        });
        let placement: V3 = std::array::from_fn(|k| {
            t.length(
                m.placement_m[k],
                format!("l_{name}_{}", AXES[k]),
                format!("l_{{{ln},{}}}", AXES[k]),
                ParamKind::Placement,
            )
        });
        let inertia = symmetric_inertia(&mut t, name, &ln, &m.body.inertia_kg_m2);
        let axis: V3 = std::array::from_fn(|k| {
            t.constant(
                m.axis[k],
                format!("a_{name}_{}", AXES[k]),
                format!("a_{{{ln},{}}}", AXES[k]),
                ParamKind::Constant,
            )
        });
        let p = m.placement_rotation.matrix();
        let placement_rotation: M3 = std::array::from_fn(|r| {
            std::array::from_fn(|c| {
                t.constant(
                    p[(r, c)],
                    format!("R_{name}_{}{}", r + 1, c + 1),
                    format!("R_{{{ln},{}{}}}", r + 1, c + 1),
                    ParamKind::Constant,
                )
            })
        });
        let v3 = |v: V3| Vector3::from(v);
        let m3 = |m: M3| Matrix3::from_fn(|r, c| m[r][c].clone());
        modules.push(ModuleConstants {
            kind: m.kind,
            axis: v3(axis),
            placement_rotation: m3(placement_rotation),
            placement_m: v3(placement),
            mass_kg: mass,
            com_m: v3(com),
            inertia_kg_m2: m3(inertia),
        });
    }
    let mut names: Vec<&str> = t.params.iter().map(|p| p.name.as_str()).collect();
    names.sort_unstable();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(SymbolicError::DuplicateName(w[0].to_string()));
    }
    Ok(ChainSymbols {
        symbols: Symbols {
            params: t.params,
            coordinates: chain.modules.iter().map(|m| m.name.clone()).collect(),
            kinds: chain.modules.iter().map(|m| m.kind).collect(),
        },
        modules,
        gravity,
    })
}

/// The default limit on the terms of a chain's closed forms ([`derive_chain_within`]): about
/// 30 MB of text. The shipped five- and six-module chains with axes along the frame axes stay
/// under a tenth of it; `models/six-module.toml` (rotated frames, 160 MB printed) is over it.
pub const DEFAULT_MAX_TERMS: usize = 200_000;

/// Derives T, V, M, C, g and the Lagrange equations of `chain` in closed form, refusing past
/// [`DEFAULT_MAX_TERMS`].
///
/// ```
/// let pendulum = modyn::input::builtin::chain("pendulum.toml").unwrap();
/// let eq = modyn::symbolic::derive_chain(&pendulum).unwrap();
/// assert_eq!(eq.mass.len(), 1);
/// assert!(modyn::symbolic::format_equations(&eq, modyn::symbolic::Notation::Text, false).contains("="));
/// ```
pub fn derive_chain(chain: &Chain) -> Result<ChainEquations, SymbolicError> {
    derive_chain_within(chain, DEFAULT_MAX_TERMS)
}

/// Terms of a sum of products Σ_k a_k b_k before like terms are collected: a bound on its size.
fn dot_terms(a: &V3, b: &V3) -> f64 {
    a.iter().zip(b).map(|(x, y)| x.terms().len() as f64 * y.terms().len() as f64).sum()
}

/// [`derive_chain`] with a limit on the size of the closed forms: before each body's kinetic
/// energy is expanded, the terms its products can have (Σ |v_c,k|² + Σ |ω_k| |(I ω)_k|, before
/// collection) are added to T's; past `max_terms`, and again if the Christoffel symbols'
/// estimate 3 n Σ |M_ij| passes it, the derivation stops with [`SymbolicError::TooLarge`]
/// instead of exhausting memory.
///
/// ```
/// use modyn::symbolic::{SymbolicError, derive_chain_within};
/// let six = modyn::input::builtin::chain("six-module.toml").unwrap();
/// assert!(matches!(derive_chain_within(&six, 1000), Err(SymbolicError::TooLarge { .. })));
/// ```
pub fn derive_chain_within(chain: &Chain, max_terms: usize) -> Result<ChainEquations, SymbolicError> {
    let too_large = |module: &str, estimated_terms: f64| SymbolicError::TooLarge {
        model: chain.name.clone(),
        module: module.to_string(),
        estimated_terms,
        limit: max_terms,
    };
    let n = chain.dof();
    let ChainSymbols { symbols, modules, gravity } = chain_symbols(chain)?;
    let mut omega = zero3(); // ω_{i−1} in frame i − 1
    let mut vel = zero3(); // v_{i−1}, velocity of frame i − 1's origin, in frame i − 1
    let mut gamma = gravity; // γ_{i−1}: gravity in frame i − 1
    let mut height = Expr::zero(); // h_{i−1} = g · o_{i−1}
    let mut kinetic = Expr::zero();
    let mut potential = Expr::zero();
    let half = Rational::new(1, 2);
    for (i, m) in modules.iter().enumerate() {
        let v3 = |v: &Vector3<Expr>| -> V3 { std::array::from_fn(|k| v[k].clone()) };
        let m3 = |m: &Matrix3<Expr>| -> M3 { std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)].clone())) };
        let (mass, com, place, inertia) = (&m.mass_kg, &v3(&m.com_m), &v3(&m.placement_m), &m3(&m.inertia_kg_m2));
        let (axis, placement) = (&v3(&m.axis), &m3(&m.placement_rotation));
        let qd = Expr::var(Var::qd(i));
        // R_i and r_i
        let (rot, origin) = match m.kind {
            JointKind::Rotation => {
                let k = skew(axis);
                let k2 = mat_mul(&k, &k);
                let (s, c) = (Expr::var(Var::sin(i)), Expr::var(Var::cos(i)));
                let one_minus_c = Expr::int(1).sub(&c);
                let local: M3 = std::array::from_fn(|r| {
                    std::array::from_fn(|col| {
                        let id = Expr::int(i64::from(r == col));
                        id.add(&k[r][col].mul(&s)).add(&k2[r][col].mul(&one_minus_c))
                    })
                });
                (mat_mul(placement, &local), place.clone())
            }
            JointKind::Translation => {
                let q = Expr::var(Var::q(i));
                let along = times(placement, axis);
                (placement.clone(), add3(place, &scale3(&along, &q)))
            }
        };
        // ω_i = R_iᵀ ω_{i−1} (+ a q̇),  v_i = R_iᵀ (v_{i−1} + ω_{i−1} × r_i) (+ a q̇)
        let joint_rate = scale3(axis, &qd);
        let mut w = transpose_times(&rot, &omega);
        let mut v = transpose_times(&rot, &add3(&vel, &cross(&omega, &origin)));
        match m.kind {
            JointKind::Rotation => w = add3(&w, &joint_rate),
            JointKind::Translation => v = add3(&v, &joint_rate),
        }
        // h_i = h_{i−1} + γ_{i−1} · r_i,  γ_i = R_iᵀ γ_{i−1}
        height = height.add(&dot(&gamma, &origin));
        gamma = transpose_times(&rot, &gamma);
        // T_i = ½ (m v_c · v_c + ω · I ω),  V_i = −m (h_i + γ_i · c)
        let vc = add3(&v, &cross(&w, com));
        let iw = times(inertia, &w);
        let estimate = kinetic.terms().len() as f64 + dot_terms(&vc, &vc) + dot_terms(&w, &iw);
        if estimate > max_terms as f64 {
            return Err(too_large(&chain.modules[i].name, estimate));
        }
        let body_t = mass.mul(&dot(&vc, &vc)).add(&dot(&w, &iw));
        kinetic = kinetic.add(&body_t.scale(half));
        potential = potential.sub(&mass.mul(&height.add(&dot(&gamma, com))));
        omega = w;
        vel = v;
    }

    // M_ij = ∂²T/∂q̇_i∂q̇_j (upper triangle, mirrored)
    let mass = mass_matrix(&kinetic, n);
    let christoffel_estimate = 3.0 * n as f64 * mass.iter().flatten().map(|e| e.terms().len() as f64).sum::<f64>();
    if christoffel_estimate > max_terms as f64 {
        return Err(too_large(&chain.modules[n - 1].name, christoffel_estimate));
    }
    let coriolis = christoffel(&mass);
    let gravity: Vec<Expr> = (0..n).map(|i| potential.diff_q(i)).collect();
    let tau: Vec<Expr> = (0..n)
        .map(|i| {
            (0..n).fold(gravity[i].clone(), |acc, j| {
                acc.add(&mass[i][j].mul(&Expr::var(Var::qdd(j)))).add(&coriolis[i][j].mul(&Expr::var(Var::qd(j))))
            })
        })
        .collect();

    let all = [&kinetic, &potential].into_iter().chain(mass.iter().flatten()).chain(coriolis.iter().flatten());
    if all.chain(&tau).any(Expr::overflowed) {
        return Err(SymbolicError::Overflow(chain.name.clone()));
    }
    Ok(ChainEquations {
        model: chain.name.clone(),
        symbols,
        kinetic_energy: kinetic,
        potential_energy: potential,
        mass,
        coriolis,
        gravity,
        tau,
    })
}

/// M = ∂²T/∂q̇² (n × n, symmetric) of a kinetic energy T over `n` coordinates.
pub fn mass_matrix(kinetic: &Expr, n: usize) -> Vec<Vec<Expr>> {
    let mut mass = vec![vec![Expr::zero(); n]; n];
    let dt: Vec<Expr> = (0..n).map(|i| kinetic.diff(Var::qd(i))).collect();
    for i in 0..n {
        for j in i..n {
            let mij = dt[i].diff(Var::qd(j));
            mass[j][i] = mij.clone();
            mass[i][j] = mij;
        }
    }
    mass
}

/// The Christoffel C(q, q̇) of a mass matrix: C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k.
pub fn christoffel(mass: &[Vec<Expr>]) -> Vec<Vec<Expr>> {
    let n = mass.len();
    let half = Rational::new(1, 2);
    // dm[k][i][j] = ∂M_ij/∂q_k
    let dm: Vec<Vec<Vec<Expr>>> =
        (0..n).map(|k| mass.iter().map(|row| row.iter().map(|e| e.diff_q(k)).collect()).collect()).collect();
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    (0..n).fold(Expr::zero(), |acc, k| {
                        let gamma_ijk = dm[k][i][j].add(&dm[j][i][k]).sub(&dm[i][j][k]).scale(half);
                        acc.add(&gamma_ijk.mul(&Expr::var(Var::qd(k))))
                    })
                })
                .collect()
        })
        .collect()
}

/// [a]×.
fn skew(a: &V3) -> M3 {
    let z = Expr::zero();
    [[z.clone(), a[2].neg(), a[1].clone()], [a[2].clone(), z.clone(), a[0].neg()], [a[1].neg(), a[0].clone(), z]]
}

/// The inertia tensor as parameters: I_NAME_xx, _yy, _zz and the non-zero products (the upper
/// triangle's value, the tensor being symmetric).
fn symmetric_inertia(t: &mut Table, name: &str, ln: &str, inertia: &Matrix3<f64>) -> M3 {
    let mut out: M3 = std::array::from_fn(|_| zero3());
    for r in 0..3 {
        for c in r..3 {
            let tag = format!("{}{}", AXES[r], AXES[c]);
            let e =
                t.length(inertia[(r, c)], format!("I_{name}_{tag}"), format!("I_{{{ln},{tag}}}"), ParamKind::Inertia);
            out[c][r] = e.clone();
            out[r][c] = e;
        }
    }
    out
}

impl ChainEquations {
    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.tau.len()
    }

    /// `e` at the state with the model's parameter values.
    pub fn eval(&self, e: &Expr, q: &[f64], qd: &[f64], qdd: &[f64]) -> f64 {
        e.eval(&|v| self.symbols.value(v, q, qd, qdd))
    }

    /// The parameters that occur in τ (the others, such as the inertia of a body that only
    /// translates, drop out of the equations).
    pub fn used_params(&self) -> Vec<usize> {
        let mut out: Vec<usize> = self.tau.iter().flat_map(Expr::params).collect();
        out.sort_unstable();
        out.dedup();
        out
    }
}

/// Lagrange's operator on a kinetic energy T(q, q̇): τ_k = d/dt ∂T/∂q̇_k − ∂T/∂q_k for the
/// coordinates 0 … n−1 (seed 000's eq 1 without the potential, which a caller adds as ∂V/∂q_k).
/// The route seed 000 takes by hand; [`derive_chain`] goes through M(q) and the Christoffel
/// symbols instead.
///
/// ```
/// use modyn::symbolic::{Expr, Rational, Var, lagrange};
/// // T = ½ m (q̇0² + q0² q̇1²), a point mass in polar coordinates (q0 = r, q1 = θ, m = param 0)
/// let m = Expr::var(Var::param(0));
/// let (r, dr, dth) = (Expr::var(Var::q(0)), Expr::var(Var::qd(0)), Expr::var(Var::qd(1)));
/// let t = m.mul(&dr.mul(&dr).add(&r.mul(&r).mul(&dth).mul(&dth))).scale(Rational::new(1, 2));
/// let tau = lagrange(&t, 2);
/// // radial: m r̈ − m r θ̇²
/// let radial = m.mul(&Expr::var(Var::qdd(0))).sub(&m.mul(&r).mul(&dth).mul(&dth));
/// assert_eq!(tau[0], radial);
/// ```
pub fn lagrange(kinetic: &Expr, n: usize) -> Vec<Expr> {
    (0..n)
        .map(|k| {
            let p = kinetic.diff(Var::qd(k));
            p.time_derivative().unwrap_or_default().sub(&kinetic.diff_q(k))
        })
        .collect()
}

#[cfg(test)]
mod size_tests {
    use super::*;

    /// Fix 1: a chain whose closed forms would be huge is refused at once, naming the module
    /// and the way out, instead of exhausting memory (six-module once printed 160 MB; a
    /// 200-module chain ran 164 s before it was killed).
    #[test]
    fn huge_closed_forms_are_refused_before_they_are_expanded() {
        let six = crate::input::builtin::chain("six-module.toml").unwrap();
        let err = derive_chain(&six).unwrap_err();
        assert!(matches!(&err, SymbolicError::TooLarge { limit: DEFAULT_MAX_TERMS, .. }), "{err}");
        assert!(err.to_string().contains("--emit") && err.to_string().contains("--max-terms"), "{err}");
        let long = crate::samples::serial_chain(200);
        match derive_chain(&long).unwrap_err() {
            SymbolicError::TooLarge { module, estimated_terms, .. } => {
                assert!(estimated_terms > DEFAULT_MAX_TERMS as f64);
                let at: usize = module.trim_start_matches('q').parse().unwrap();
                assert!(at < 20, "stopped at module {module}, long before the end");
            }
            other => panic!("{other}"),
        }
    }

    /// The limit decides exactly: raising it to each refusal's estimate reaches the largest
    /// estimate M, which derives while M − 1 refuses; and the estimate bounds T's size.
    #[test]
    fn the_limit_is_the_estimate() {
        for name in ["trttr-demining.toml", "planar-2link.toml", "trttrr.toml"] {
            let arm = crate::input::builtin::chain(name).unwrap();
            let mut limit = 1usize;
            let eq = loop {
                match derive_chain_within(&arm, limit) {
                    Ok(eq) => break eq,
                    Err(SymbolicError::TooLarge { estimated_terms, .. }) => {
                        assert!(estimated_terms > limit as f64);
                        limit = estimated_terms.ceil() as usize;
                    }
                    Err(other) => panic!("{other}"),
                }
            };
            assert!(matches!(derive_chain_within(&arm, limit - 1), Err(SymbolicError::TooLarge { .. })), "{name}");
            assert!(eq.kinetic_energy.terms().len() <= limit, "{name}");
            assert!(limit < DEFAULT_MAX_TERMS / 10, "{name}: {limit}");
        }
    }
}
