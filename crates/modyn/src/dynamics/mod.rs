//! Equations of motion: M(q) q̈ + C(q, q̇) q̇ + g(q) = Q, and their nonholonomic reduction.

pub mod chain;
pub mod constraint;
pub mod lagrange;
pub mod vehicle;

/// The name of the first of `terms` with a value that is not finite (inputs so large that a
/// product of them leaves double precision): what `chain::ChainEquations` and
/// `vehicle::VehicleEom` report before anything is printed.
pub fn first_non_finite(terms: &[(&'static str, &[f64])]) -> Option<&'static str> {
    terms.iter().find(|(_, x)| x.iter().any(|v| !v.is_finite())).map(|(name, _)| *name)
}
