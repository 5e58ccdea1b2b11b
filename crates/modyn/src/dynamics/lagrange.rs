//! Mass and Coriolis matrices of any system whose kinetic energy is known, by automatic
//! differentiation (num-dual): M(q) = ∂²T/∂q̇², and C(q, q̇) from the Christoffel symbols of M.
//!
//! This is the route that assumes nothing about the system but T(q, q̇), so it is the reference
//! every specialised algorithm is checked against. It is exact to rounding (no finite
//! differences) but not fast: use it for printing equations and for tests, not in inner loops.

use nalgebra::{Const, SMatrix, SVector, U1};
use num_dual::{Dual2SVec, DualNum, DualSVec64, hessian};

/// A system described by its kinetic energy T(q, q̇), written once for any dual-number type so
/// that its derivatives come out exactly.
pub trait KineticEnergy<const N: usize> {
    /// T(q, q̇) [J], `q`: generalized coordinates [m | rad], `qd`: their rates [m/s | rad/s].
    fn kinetic_energy<D: DualNum<Primitive = f64> + Copy>(&self, q: &SVector<D, N>, qd: &SVector<D, N>) -> D;
}

/// M(q) = ∂²T/∂q̇² (N × N) [kg | kg·m | kg·m²].
pub fn mass_matrix<S: KineticEnergy<N>, const N: usize>(system: &S, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
    let (_, _, m) = hessian(
        |qd: SVector<Dual2SVec<f64, N>, N>| {
            let q = q.map(Dual2SVec::from_re);
            system.kinetic_energy(&q, &qd)
        },
        &SVector::<f64, N>::zeros(),
    );
    m
}

/// M(q) and its partial derivatives ∂M/∂q_k (the k-th matrix of the array), all exact.
pub fn mass_matrix_and_derivatives<S: KineticEnergy<N>, const N: usize>(
    system: &S,
    q: &SVector<f64, N>,
) -> (SMatrix<f64, N, N>, [SMatrix<f64, N, N>; N]) {
    // q carries first-order duals (one direction per coordinate); q̇ second-order duals on top.
    let q_dual: SVector<DualSVec64<N>, N> = SVector::from_fn(|i, _| DualSVec64::<N>::from_re(q[i]).derivative(i));
    let (_, _, m) = hessian(
        |qd: SVector<Dual2SVec<DualSVec64<N>, N>, N>| {
            let q = q_dual.map(Dual2SVec::from_re);
            system.kinetic_energy(&q, &qd)
        },
        &SVector::<DualSVec64<N>, N>::zeros(),
    );
    let value = m.map(|x| x.re);
    let derivatives = std::array::from_fn(|k| m.map(|x| x.eps.unwrap_generic(Const::<N>, U1)[k]));
    (value, derivatives)
}

/// C(q, q̇) with C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k (Christoffel symbols of
/// the first kind), so that M q̈ + C q̇ = Q are Lagrange's equations and Ṁ − 2C is skew.
pub fn coriolis_matrix<S: KineticEnergy<N>, const N: usize>(
    system: &S,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    let (_, dm) = mass_matrix_and_derivatives(system, q);
    SMatrix::from_fn(|i, j| (0..N).map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * qd[k]).sum())
}

/// Ṁ = Σ_k ∂M/∂q_k q̇_k along a motion with rates `qd`.
pub fn mass_matrix_rate<S: KineticEnergy<N>, const N: usize>(
    system: &S,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    let (_, dm) = mass_matrix_and_derivatives(system, q);
    (0..N).fold(SMatrix::zeros(), |acc, k| acc + dm[k] * qd[k])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A planar pendulum on a cart: q = (x, φ), T = ½ (m_c + m) ẋ² + m l ẋ φ̇ cos φ + ½ m l² φ̇².
    struct CartPendulum {
        cart_kg: f64,
        bob_kg: f64,
        length_m: f64,
    }

    impl KineticEnergy<2> for CartPendulum {
        fn kinetic_energy<D: DualNum<Primitive = f64> + Copy>(&self, q: &SVector<D, 2>, qd: &SVector<D, 2>) -> D {
            let (m, l) = (self.bob_kg, self.length_m);
            qd[0] * qd[0] * (0.5 * (self.cart_kg + m))
                + qd[0] * qd[1] * q[1].cos() * (m * l)
                + qd[1] * qd[1] * (0.5 * m * l * l)
        }
    }

    const SYS: CartPendulum = CartPendulum { cart_kg: 2.0, bob_kg: 0.7, length_m: 0.4 };

    #[test]
    fn mass_matrix_is_the_hessian_of_t() {
        let q = SVector::from([0.3, 0.9]);
        let m = mass_matrix(&SYS, &q);
        let ml = 0.7 * 0.4;
        let expect = SMatrix::<f64, 2, 2>::new(2.7, ml * 0.9f64.cos(), ml * 0.9f64.cos(), 0.7 * 0.16);
        assert!((m - expect).abs().max() < 1e-15, "{m}");
    }

    #[test]
    fn coriolis_matches_the_textbook_cart_pendulum() {
        // Lagrange: C q̇ = (−m l sin φ φ̇², 0); Christoffel C = [[0, −m l sin φ φ̇], [0, 0]].
        let q = SVector::from([0.3, 0.9]);
        let qd = SVector::from([1.1, -2.0]);
        let c = coriolis_matrix(&SYS, &q, &qd);
        let expect = SMatrix::<f64, 2, 2>::new(0.0, -0.7 * 0.4 * 0.9f64.sin() * -2.0, 0.0, 0.0);
        assert!((c - expect).abs().max() < 1e-15, "{c}");
        let skew = mass_matrix_rate(&SYS, &q, &qd) - 2.0 * c;
        assert!((skew + skew.transpose()).abs().max() < 1e-15);
    }
}
