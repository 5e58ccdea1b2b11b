//! Every term of a chain's equations of motion M(q) q̈ + C(q, q̇) q̇ + g(q) = τ at one state,
//! with the energies — what `modyn eom` prints: [`crba`], [`coriolis_matrix`],
//! [`gravity`], [`bias`], [`rnea`], [`kinetic_energy`], [`potential_energy`] in one call.

use nalgebra::{DMatrix, DVector};

use super::{Workspace, bias, coriolis_matrix, crba, gravity, kinetic_energy, potential_energy, rnea};
use crate::model::{ChainModel, ChainState};

/// The terms at one state [SI: kg, kg·m, kg·m² by entry; N | N·m; J].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ChainEquations {
    /// The state.
    pub state: ChainState,
    /// M(q).
    pub mass_matrix: DMatrix<f64>,
    /// C(q, q̇), Christoffel form.
    pub coriolis_matrix: DMatrix<f64>,
    /// g(q).
    pub gravity: DVector<f64>,
    /// b = C q̇ + g.
    pub bias: DVector<f64>,
    /// τ = M q̈ + b.
    pub tau: DVector<f64>,
    /// T(q, q̇) [J].
    pub kinetic_energy_j: f64,
    /// V(q) [J].
    pub potential_energy_j: f64,
}

impl ChainEquations {
    /// The first term that is not finite (values of q̇ so large, 1e200 rad/s, that a product
    /// of them leaves double precision), by its symbol.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        crate::dynamics::first_non_finite(&[
            ("M", self.mass_matrix.as_slice()),
            ("C", self.coriolis_matrix.as_slice()),
            ("g", self.gravity.as_slice()),
            ("C q̇ + g", self.bias.as_slice()),
            ("τ", self.tau.as_slice()),
            ("T, V", &[self.kinetic_energy_j, self.potential_energy_j]),
        ])
    }
}

/// M, C, g, b, τ, T and V of `model` at `state`.
///
/// ```
/// use modyn::dynamics::chain::{Workspace, equations_at};
/// use modyn::model::{ChainModel, ChainState};
/// let model = ChainModel::compile(&modyn::samples::serial_chain(3));
/// let mut ws = Workspace::new(&model);
/// let eq = equations_at(&model, &mut ws, &ChainState::zero(3));
/// assert_eq!(eq.tau, eq.gravity); // at rest, τ only holds the weight
/// ```
pub fn equations_at(model: &ChainModel, ws: &mut Workspace, state: &ChainState) -> ChainEquations {
    let (q, qd, qdd) = (&state.q, &state.qd, &state.qdd);
    ChainEquations {
        state: state.clone(),
        mass_matrix: crba(model, ws, q).clone(),
        coriolis_matrix: coriolis_matrix(model, ws, q, qd).clone(),
        gravity: gravity(model, ws, q).clone(),
        bias: bias(model, ws, q, qd).clone(),
        tau: rnea(model, ws, q, qd, qdd).clone(),
        kinetic_energy_j: kinetic_energy(model, ws, q, qd),
        potential_energy_j: potential_energy(model, q),
    }
}
