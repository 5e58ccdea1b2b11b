//! Equations of motion: M(q) q̈ + C(q, q̇) q̇ + g(q) = Q, and their nonholonomic reduction.

pub mod chain;
pub mod constraint;
pub mod lagrange;
pub mod vehicle;
