//! Nonholonomic reduction (seed 001, eqs 20-27): with q̇ = J(q) η̇ spanning the admissible
//! motions (A(q) J(q) = 0), the constraint forces Aᵀλ drop out when Lagrange's equations are
//! projected on J: M̄ η̈ + C̄ η̇ = Jᵀ Γ with M̄ = JᵀMJ and C̄ = JᵀMJ̇ + JᵀCJ.

use nalgebra::SMatrix;

/// M̄ = Jᵀ M J (R × R).
pub fn reduced_mass_matrix<const N: usize, const R: usize>(
    mass: &SMatrix<f64, N, N>,
    jac: &SMatrix<f64, N, R>,
) -> SMatrix<f64, R, R> {
    jac.transpose() * mass * jac
}

/// C̄ = Jᵀ M J̇ + Jᵀ C J (R × R), eq 27.
pub fn reduced_coriolis_matrix<const N: usize, const R: usize>(
    mass: &SMatrix<f64, N, N>,
    coriolis: &SMatrix<f64, N, N>,
    jac: &SMatrix<f64, N, R>,
    jac_rate: &SMatrix<f64, N, R>,
) -> SMatrix<f64, R, R> {
    jac.transpose() * (mass * jac_rate + coriolis * jac)
}
