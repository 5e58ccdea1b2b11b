//! Kinematics of a serial chain: the bodies' poses relative to their parents and their spatial
//! velocities, by the forward pass of the recursive Newton–Euler algorithm (Featherstone 2008,
//! ch. 5.3).

use super::Workspace;
use crate::math::spatial::{Motion, Number};
use crate::model::ChainModel;

/// RNEA's velocity pass alone: fills `ws.parent_from_body` and `ws.velocity` (each body's
/// spatial velocity in its own frame) at (q, q̇):
/// v_i = X_i⁻¹ v_{i−1} + S_i q̇_i.
pub fn velocities<T: Number>(model: &ChainModel<T>, ws: &mut Workspace<T>, q: &[T], qd: &[T]) {
    let mut v_parent = Motion::zero();
    for i in 0..model.dof() {
        let joint = &model.joints[i];
        let x = joint.transform(q[i]);
        let v = x.motion_to_child(&v_parent) + joint.subspace().scale(qd[i]);
        ws.parent_from_body[i] = x;
        ws.velocity[i] = v;
        v_parent = v;
    }
}
