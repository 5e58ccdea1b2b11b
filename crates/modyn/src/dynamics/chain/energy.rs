//! Kinetic and potential energy of a serial chain, for energy audits and the Lagrange route.

use nalgebra::Vector3;

use super::kinematics::velocities;
use super::{Workspace, check_len};
use crate::math::spatial::Number;
use crate::model::ChainModel;

/// Kinetic energy ½ Σ v_iᵀ I_i v_i [J].
///
/// ```
/// use modyn::dynamics::chain::{Workspace, crba, kinetic_energy};
/// use modyn::model::ChainModel;
/// let model = ChainModel::compile(&modyn::samples::serial_chain(3));
/// let mut ws = Workspace::new(&model);
/// let (q, qd) = ([0.1, 0.2, 0.3], [1.0, -1.0, 0.5]);
/// let v = nalgebra::DVector::from_column_slice(&qd);
/// let half_vmv = 0.5 * (v.transpose() * crba(&model, &mut ws, &q) * &v)[0];
/// assert!((kinetic_energy(&model, &mut ws, &q, &qd) - half_vmv).abs() < 1e-12); // T = ½ q̇ᵀ M q̇
/// ```
pub fn kinetic_energy<T: Number>(model: &ChainModel<T>, ws: &mut Workspace<T>, q: &[T], qd: &[T]) -> T {
    check_len(model, "q", q);
    check_len(model, "qd", qd);
    velocities(model, ws, q, qd);
    let energy = (0..model.dof()).fold(T::zero(), |e, i| {
        let v = &ws.velocity[i];
        e + v.dot(&model.joints[i].inertia.times(v))
    });
    energy * T::constant(0.5)
}

/// Potential energy −Σ m_i g · c_i (centres of mass in the world) [J]; zero with all q = 0 and
/// the chain's base at the origin.
///
/// Σ m_i c_i is accumulated from the tip as a composite first moment (as CRBA composes
/// inertias): h ← R_i (m_i c_i + h) + (m_i + M) p_i, M ← M + m_i, with (R_i, p_i) = parent_from_body
/// of module i, carries the first moment of bodies i…n into frame i − 1. No two rotations are
/// multiplied: one rotation of a vector per module.
///
/// ```
/// use modyn::dynamics::chain::potential_energy;
/// use modyn::model::ChainModel;
/// let lift = ChainModel::compile(&modyn::input::builtin::chain("lift.toml").unwrap());
/// // raising the 10 kg lift by 0.3 m stores m g h
/// let dv = potential_energy(&lift, &[0.3]) - potential_energy(&lift, &[0.0]);
/// assert!((dv - 10.0 * 9.81 * 0.3).abs() < 1e-9);
/// ```
pub fn potential_energy<T: Number>(model: &ChainModel<T>, q: &[T]) -> T {
    check_len(model, "q", q);
    // the outboard bodies' first moment and mass, in the frame of the module last folded in
    let (mut moment, mut mass) = (Vector3::zeros(), T::zero());
    for i in (0..model.dof()).rev() {
        let joint = &model.joints[i];
        let x = joint.transform(q[i]);
        moment = x.rotation * (joint.inertia.first_moment + moment) + x.translation * (joint.mass + mass);
        mass += joint.mass;
    }
    -model.gravity.dot(&moment)
}
