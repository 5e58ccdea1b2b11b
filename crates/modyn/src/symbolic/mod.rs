//! Symbolic equations of motion: closed forms of T, V, M(q), C(q, q̇), g(q) and the Lagrange
//! equations, derived from the same [`Chain`](crate::model::Chain) the numeric engine uses, and
//! printed as text or LaTeX; and the tracer ([`trace`]) that records the numeric algorithms as
//! straight-line programs, for emitted code ([`emit`]) and for RNEA compiled per chain ([`tape`]).
//!
//! The algebra ([`expr`]) is a small one of trigonometric polynomials — exactly the class of
//! expressions a chain of translation and rotation modules produces: polynomials in the
//! parameters, the translation coordinates, sin q and cos q of the rotation coordinates, the
//! rates and the accelerations. Its canonical form (sorted terms, like terms collected, every
//! cos² q rewritten 1 − sin² q) is the unique normal form modulo sin² + cos² = 1, so equal
//! expressions are structurally equal and results come out short.
//!
//! Coefficients are exact rationals over `i128` ([`rational`]), not `num-rational` over
//! `num-bigint`: the coefficients a derivation produces are small (every number of the model is a
//! named parameter, substituted only at the end), so fixed-width integers suffice, allocate
//! nothing and keep the derivation fast; an overflow is detected and reported, never wrapped.
//!
//! ```
//! use modyn::symbolic::{derive_chain, format_poly, Notation};
//! let chain = modyn::input::builtin::chain("pendulum.toml").unwrap();
//! let eq = derive_chain(&chain).unwrap();
//! // M = I_zz + m l² (the bob at lc_q_y = −0.5 m below the joint)
//! assert_eq!(format_poly(&eq.mass[0][0], &eq.symbols, Notation::Text), "m_q lc_q_y^2 + I_q_zz");
//! ```

pub mod compare;
pub mod derive;
pub mod emit;
pub mod expr;
pub mod print;
pub mod rational;
pub mod tape;
pub mod trace;
pub mod vehicle;

pub use derive::{
    ChainEquations, ChainSymbols, DEFAULT_MAX_TERMS, Param, ParamKind, SymbolicError, Symbols, chain_symbols,
    derive_chain, derive_chain_within, lagrange,
};
pub use emit::{BadName, Entries, EomCode, Language, chain_code, emit};
pub use expr::{Coefficient, Expr, Monomial, Poly, Var, VarKind};
pub use print::{Notation, format_equations, format_poly, format_vehicle};
pub use rational::Rational;
pub use vehicle::{VehicleEquations, derive_vehicle};
