//! The Coriolis matrix C(q, q̇) of a serial chain in Christoffel form, by differentiating the
//! RNEA recursion along q̇.

// The recursions index several per-body arrays by the same i, as the textbook writes them.
#![allow(clippy::needless_range_loop)]

use nalgebra::DMatrix;

use super::kinematics::velocities;
use super::{Workspace, check_len};
use crate::math::spatial::Number;
use crate::model::ChainModel;

/// The Coriolis matrix in Christoffel form, C_ij = Σ_k Γ_ijk q̇_k, so that Ṁ = C + Cᵀ.
///
/// The bias b = C q̇ + g is quadratic in q̇ and Γ is symmetric in its last two indices, so
/// ∂b/∂q̇ = 2C. Column j is therefore half the derivative of RNEA(q, q̇, 0) along q̇_j, which
/// this function propagates through the recursion directly (O(n²) spatial operations):
///   ∂v_i = X⁻¹ ∂v_{i−1} + S_i δ_ij,
///   ∂a_i = X⁻¹ ∂a_{i−1} + ∂v_i ×ₘ S_i q̇_i + v_i ×ₘ S_i δ_ij,
///   ∂f_i = I_i ∂a_i + ∂v_i ×* I_i v_i + v_i ×* I_i ∂v_i,
///   ∂F_{i−1} = ∂f_{i−1} + X ∂F_i,   C_ij = ½ S_iᵀ ∂F_i.
/// Both derivatives vanish for bodies before j (i < j). Gravity does not depend on q̇.
///
/// ```
/// use modyn::dynamics::chain::{Workspace, bias, coriolis_matrix, gravity};
/// use modyn::model::ChainModel;
/// let model = ChainModel::compile(&modyn::samples::serial_chain(3));
/// let mut ws = Workspace::new(&model);
/// let (q, qd) = ([0.1, 0.2, 0.3], [1.0, -1.0, 0.5]);
/// let c_qd = coriolis_matrix(&model, &mut ws, &q, &qd) * nalgebra::DVector::from_column_slice(&qd);
/// let b = bias(&model, &mut ws, &q, &qd).clone();
/// let velocity_terms = b - gravity(&model, &mut ws, &q);
/// assert!((c_qd - velocity_terms).amax() < 1e-12);
/// ```
pub fn coriolis_matrix<'w, T: Number>(
    model: &ChainModel<T>,
    ws: &'w mut Workspace<T>,
    q: &[T],
    qd: &[T],
) -> &'w DMatrix<T> {
    check_len(model, "q", q);
    check_len(model, "qd", qd);
    let n = model.dof();
    velocities(model, ws, q, qd);
    for i in 0..n {
        ws.momentum[i] = model.joints[i].inertia.times(&ws.velocity[i]);
    }
    for j in 0..n {
        for i in j..n {
            let (joint, x, v) = (&model.joints[i], &ws.parent_from_body[i], &ws.velocity[i]);
            let s = joint.subspace();
            let (dv, da) = if i == j {
                (s, v.cross_motion(&s))
            } else {
                (x.motion_to_child(&ws.dv[i - 1]), x.motion_to_child(&ws.da[i - 1]))
            };
            let da = da + dv.cross_motion(&s.scale(qd[i]));
            ws.df[i] =
                joint.inertia.times(&da) + dv.cross_force(&ws.momentum[i]) + v.cross_force(&joint.inertia.times(&dv));
            ws.dv[i] = dv;
            ws.da[i] = da;
        }
        // backward: forces of bodies j.. flow to the base; bodies before j add nothing
        for i in (1..n).rev() {
            let carried = ws.parent_from_body[i].force_to_parent(&ws.df[i]);
            ws.df[i - 1] = if i > j { ws.df[i - 1] + carried } else { carried };
        }
        for i in 0..n {
            ws.coriolis[(i, j)] = T::constant(0.5) * model.joints[i].project(&ws.df[i]);
        }
    }
    &ws.coriolis
}
