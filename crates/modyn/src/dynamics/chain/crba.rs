//! The joint-space mass matrix M(q) by the composite-rigid-body algorithm (Featherstone 2008,
//! ch. 6).

// The recursions index several per-body arrays by the same i, as the textbook writes them.
#![allow(clippy::needless_range_loop)]

use nalgebra::DMatrix;

use super::{Workspace, check_len};
use crate::math::spatial::Number;
use crate::model::ChainModel;

/// The joint-space mass matrix M(q) by the composite-rigid-body algorithm (Featherstone 2008,
/// ch. 6). Result: `ws.mass` (n × n, symmetric).
///
/// ```
/// use modyn::dynamics::chain::{Workspace, crba};
/// use modyn::model::ChainModel;
/// let pendulum = ChainModel::compile(&modyn::input::builtin::chain("pendulum.toml").unwrap());
/// let mut ws = Workspace::new(&pendulum);
/// let m = crba(&pendulum, &mut ws, &[0.3]);
/// assert!(m[(0, 0)] > 0.25); // at least m l² = 1 kg × (0.5 m)²
/// ```
pub fn crba<'w, T: Number>(model: &ChainModel<T>, ws: &'w mut Workspace<T>, q: &[T]) -> &'w DMatrix<T> {
    check_len(model, "q", q);
    for i in 0..model.dof() {
        ws.parent_from_body[i] = model.joints[i].transform(q[i]);
    }
    crba_at_transforms(model, ws)
}

/// CRBA on the transforms already in `ws.parent_from_body` (left there by [`rnea`] or [`crba`]).
pub(crate) fn crba_at_transforms<'w, T: Number>(model: &ChainModel<T>, ws: &'w mut Workspace<T>) -> &'w DMatrix<T> {
    let n = model.dof();
    for i in 0..n {
        ws.composite[i] = model.joints[i].inertia;
    }
    // composite inertias, outermost first: Ic_{i−1} += X Ic_i
    for i in (1..n).rev() {
        let c = model.joints[i].inertia_to_parent(&ws.parent_from_body[i], &ws.composite[i]);
        ws.composite[i - 1] += c;
    }
    for i in 0..n {
        // F = Ic_i S_i, carried down the chain: M_ij = S_jᵀ (X_{j+1} ⋯ X_i F)
        let mut f = model.joints[i].inertia_times_subspace(&ws.composite[i]);
        ws.mass[(i, i)] = model.joints[i].project(&f);
        for j in (0..i).rev() {
            f = model.joints[j + 1].force_to_parent(&ws.parent_from_body[j + 1], &f);
            let m = model.joints[j].project(&f);
            ws.mass[(i, j)] = m;
            ws.mass[(j, i)] = m;
        }
    }
    &ws.mass
}
