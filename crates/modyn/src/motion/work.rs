//! The drives' loads and work along one task for many orders of the same modules: the
//! inner loop of the arrangement search ([`crate::design::arrangement`]).
//!
//! The integrals are [`inverse`](super::inverse)'s, by its own code: the time axis is cut at the
//! laws' breakpoints into pieces no longer than `duration_s / MIN_PIECES`, each integrated by
//! 6-point Gauss–Lobatto and cut again where a drive's power changes sign
//! (`inverse::append_split`). What differs is what the search does not need:
//!
//! - **No samples.** `inverse` also cuts the pieces at its sample times, for its series; the
//!   integrals are exact to rounding on any cut (its documentation: changing the sample spacing
//!   changes them by < 1e-12 relative), so the work here is `inverse`'s to ~1e-12 and does not
//!   depend on a sample spacing. The cost per order is set by the laws' breakpoints and
//!   `MIN_PIECES`, not by a sample count.
//! - **The motions once.** A module's motion moves with it, so q, q̇, q̈ of every module at
//!   every node are the same in every order: [`TaskNodes`] evaluates them once. A node shared
//!   by two neighbouring pieces with the same closed forms (every piece end but a breakpoint's)
//!   is one evaluation, not two. Per order, one RNEA per distinct node remains (plus a few for
//!   each sign change).
//! - **Prefixes shared.** The bodies' motions and own forces in RNEA's forward pass depend only on
//!   the modules up to them, so an order redoes the forward pass only from the first position
//!   where it differs from the order the thread did before ([`LoadScratch`]); the backward pass
//!   runs in full. For `serial-8`'s 40 320 orders, 2.72 of the 8 positions per order on average.
//! - **Peaks at the nodes.** |τ|, |q̇| and |P| are the largest values at the quadrature nodes,
//!   not refined between them as `inverse` does (a difference of order (piece / 6)² of the
//!   curvature; the ranking uses the work).

use super::inverse::{
    Evaluator, InverseError, LoadNode, MIN_PIECES, ModuleSummary, Piece, append_split, check_task_fits, for_each_piece,
};
use std::sync::atomic::{AtomicU64, Ordering};

use super::laws::{Kinematics, Task};
use crate::dynamics::chain::rnea::{base_motion, forward_body};
use crate::math::quadrature::{Node, integral, lobatto6, root_mean_square};
use crate::math::spatial::{Force, Motion, Transform};
use crate::model::{Chain, ChainModel};

/// One piece and where its nodes' motions are in [`TaskNodes`].
#[derive(Debug, Clone, Copy)]
struct PieceNodes {
    piece: Piece,
    nodes: [Node; 6],
    /// The distinct node each of the six is.
    distinct: [u32; 6],
}

/// A task's quadrature pieces and every module's motion at their nodes, for any order.
#[derive(Debug, Clone)]
pub struct TaskNodes {
    /// Tells these nodes apart from others, for what [`LoadScratch`] keeps from one call to the
    /// next (a clone keeps it: its numbers are the same).
    id: u64,
    n: usize,
    duration_s: f64,
    pieces: Vec<PieceNodes>,
    /// `motion[m K + k]`: module m's (in the task's own order) q, q̇, q̈ at distinct node k of K.
    motion: Vec<Kinematics>,
}

/// The next [`TaskNodes::id`].
static NEXT_ID: AtomicU64 = AtomicU64::new(0);

impl TaskNodes {
    /// The pieces of `task` and its modules' motions at their nodes.
    pub fn new(task: &Task) -> TaskNodes {
        let n = task.dof();
        let breakpoints = task.breakpoints();
        // `rows[k n + m]`: module m at distinct node k, until the pieces are all cut
        let (mut pieces, mut motion) = (Vec::new(), Vec::new());
        let mut next_bp = 0;
        let mut previous: Option<(f64, usize)> = None; // the last node's time and distinct index
        let row = |t: f64, probe: f64| (0..n).map(move |m| task.kinematics_on_piece(m, t, probe));
        for_each_piece(
            [0.0, task.duration_s],
            &breakpoints,
            &mut next_bp,
            task.duration_s / MIN_PIECES as f64,
            |piece| {
                let nodes = lobatto6(piece.span[0], piece.span[1]);
                let distinct = std::array::from_fn(|j| {
                    let t = nodes[j].t_s;
                    let fresh: Vec<Kinematics> = row(t, piece.probe()).collect();
                    let k = match previous {
                        Some((tp, k)) if tp == t && motion[k * n..(k + 1) * n] == fresh[..] => k,
                        _ => {
                            motion.extend(fresh);
                            motion.len() / n - 1
                        }
                    };
                    previous = Some((t, k));
                    k as u32
                });
                pieces.push(PieceNodes { piece, nodes, distinct });
            },
        );
        let count = motion.len() / n.max(1);
        let motion = (0..n * count).map(|i| motion[(i % count) * n + i / count]).collect();
        TaskNodes { id: NEXT_ID.fetch_add(1, Ordering::Relaxed), n, duration_s: task.duration_s, pieces, motion }
    }

    /// Distinct nodes: RNEA evaluations per order, before the sign changes'.
    pub fn distinct_nodes(&self) -> usize {
        self.motion.len() / self.n.max(1)
    }

    /// Module m's (in the task's own order) q, q̇, q̈ at each distinct node.
    fn of_module(&self, m: usize) -> &[Kinematics] {
        let count = self.distinct_nodes();
        &self.motion[m * count..(m + 1) * count]
    }

    /// Quadrature pieces.
    pub fn pieces(&self) -> usize {
        self.pieces.len()
    }

    /// The positions at each piece's start, with the modules in `order` (module indices, base
    /// first): `f(q)` once per piece, in time order.
    pub fn piece_start_positions(&self, order: &[usize], mut f: impl FnMut(&[f64])) {
        let mut q = vec![0.0; order.len()];
        for p in &self.pieces {
            let k = p.distinct[0] as usize;
            for (j, &m) in order.iter().enumerate() {
                q[j] = self.of_module(m)[k].q;
            }
            f(&q);
        }
    }
}

/// One drive's load along the task, in one order.
#[derive(Debug, Clone, Default)]
pub struct DriveLoad {
    /// The load at the quadrature nodes (as [`super::inverse::ModuleRun::quadrature`]).
    pub quadrature: Vec<LoadNode>,
    /// Totals; the peaks are at the nodes (see the module docs).
    pub summary: ModuleSummary,
}

/// Buffers reused from one order to the next (one per thread).
#[derive(Debug, Default)]
pub struct LoadScratch {
    forces: PrefixForces,
    roots: Vec<f64>,
    /// One per drive, base first.
    pub drives: Vec<DriveLoad>,
}

/// RNEA (Featherstone 2008, ch. 5) at every distinct node of a [`TaskNodes`] for one order after
/// another, sharing the forward pass's prefix with the order before.
///
/// In RNEA's forward pass the body at position j — its parent_from_body X_j(q_j), velocity v_j,
/// acceleration a_j and own force f_j = I a_j + v_j ×* I v_j — depends only on the modules at
/// positions 0..=j (each module brings its joint and body wherever it sits) and their motions,
/// which move with them. So v, a and f are kept for every position and node, and a new order
/// redoes the forward pass only from the first position where it differs from the previous
/// one; X depends on the module alone and is kept per module. Consecutive orders of the
/// lexicographic enumeration share all but the last e ≈ 2.7 positions on average (Σ 1/k!). The
/// backward pass (τ_j = S_jᵀ F_j, F_{j−1} = f_{j−1} + X_j F_j) runs over every position, since F_j
/// gathers the bodies beyond j. Each step is `rnea`'s ([`forward_body`], then `project` and
/// `force_to_parent` in its order), so τ is `rnea`'s to the bit.
#[derive(Debug, Default)]
struct PrefixForces {
    /// The chain and the nodes (their id) the numbers below are for, if any, and the order.
    chain: Option<Chain>,
    nodes_id: u64,
    order: Vec<usize>,
    /// `transforms[m K + k]`: module m's parent_from_body at distinct node k of K.
    transforms: Vec<Transform<f64>>,
    /// `bodies[j K + k]`: v_j, a_j and f_j of the body at position j, at node k.
    bodies: Vec<(Motion<f64>, Motion<f64>, Force<f64>)>,
    /// F_j at each node, during the backward pass.
    transmitted: Vec<Force<f64>>,
    /// `tau[j K + k]`: τ of the drive at position j at node k [N | N·m].
    tau: Vec<f64>,
}

impl PrefixForces {
    /// τ at every distinct node of `nodes` with `chain`'s modules in `order`; `model` is
    /// `chain.reordered(order)` compiled.
    fn update(&mut self, chain: &Chain, model: &ChainModel, nodes: &TaskNodes, order: &[usize]) {
        let (n, count) = (order.len(), nodes.distinct_nodes());
        if self.nodes_id != nodes.id || self.chain.as_ref() != Some(chain) {
            self.chain = Some(chain.clone());
            self.nodes_id = nodes.id;
            self.order.clear();
            // every module's transforms (a module's joint is its own wherever it sits, so the
            // chain as written gives them; an order of some of the modules uses some of them)
            let all = ChainModel::compile(chain);
            self.transforms.resize(chain.dof() * count, Transform::identity());
            for (m, joint) in all.joints.iter().enumerate() {
                let x = &mut self.transforms[m * count..(m + 1) * count];
                for (x, motion) in x.iter_mut().zip(nodes.of_module(m)) {
                    *x = joint.transform(motion.q);
                }
            }
            // room for the longest order (all the modules)
            self.bodies.resize(chain.dof() * count, (Motion::zero(), Motion::zero(), Force::zero()));
            self.transmitted.resize(count, Force::zero());
            self.tau.resize(chain.dof() * count, 0.0);
        }
        let first = self.order.iter().zip(order).take_while(|(a, b)| a == b).count();
        if first == n && self.order.len() == n {
            return; // the same order
        }
        // the forward pass from the first position that differs
        let base = base_motion(model);
        for (j, (joint, &m)) in model.joints.iter().zip(order).enumerate().skip(first) {
            let (done, rest) = self.bodies.split_at_mut(j * count);
            let parents = &done[done.len().saturating_sub(count)..];
            let x = &self.transforms[m * count..(m + 1) * count];
            for (k, (body, motion)) in rest[..count].iter_mut().zip(nodes.of_module(m)).enumerate() {
                let parent = if j == 0 { base } else { (parents[k].0, parents[k].1) };
                *body = forward_body(joint, &x[k], parent, motion.qd, motion.qdd);
            }
        }
        // the backward pass, from the tip: τ_j = Sᵀ F_j, F_{j−1} = f_{j−1} + X_j F_j
        let f = &mut self.transmitted;
        for (f, body) in f.iter_mut().zip(&self.bodies[(n - 1) * count..]) {
            *f = body.2;
        }
        for j in (0..n).rev() {
            let joint = &model.joints[j];
            let tau = &mut self.tau[j * count..(j + 1) * count];
            if j == 0 {
                for (tau, f) in tau.iter_mut().zip(f.iter()) {
                    *tau = joint.project(f);
                }
                break;
            }
            let x = &self.transforms[order[j] * count..(order[j] + 1) * count];
            let parents = &self.bodies[(j - 1) * count..j * count];
            for (((tau, f), x), parent) in tau.iter_mut().zip(f.iter_mut()).zip(x).zip(parents) {
                *tau = joint.project(f);
                let mut total = parent.2;
                total += x.force_to_parent(f);
                *f = total;
            }
        }
        self.order.clear();
        self.order.extend_from_slice(order);
    }
}

/// Each drive's load along `task` (loaded for `chain`) with the modules in `order` (module
/// indices, base first): the quadrature and totals of [`super::inverse::inverse`] on
/// `chain.reordered(order)` and `task.reordered(order)`, without samples (see the module docs).
/// The result is in `scratch.drives`, base first. τ at the nodes comes from the forward pass of
/// the order `scratch` saw last where the two agree ([`PrefixForces`]): a thread goes through
/// neighbouring orders with one scratch.
pub fn loads_in_order(
    chain: &Chain,
    task: &Task,
    nodes: &TaskNodes,
    order: &[usize],
    scratch: &mut LoadScratch,
) -> Result<(), InverseError> {
    let reordered = chain.reordered(order);
    let task = task.reordered(order);
    check_task_fits(&reordered, &task)?;
    let model = ChainModel::compile(&reordered);
    let (n, count) = (order.len(), nodes.distinct_nodes());
    let s = scratch;
    s.drives.resize_with(n, DriveLoad::default);
    if n == 0 {
        return Ok(());
    }
    s.forces.update(chain, &model, nodes, order);
    let mut ev = Evaluator::new(&task, &model);
    for (j, (d, &m)) in s.drives.iter_mut().zip(order).enumerate() {
        let (tau, motion) = (&s.forces.tau[j * count..(j + 1) * count], nodes.of_module(m));
        d.quadrature.clear();
        for p in &nodes.pieces {
            let values = std::array::from_fn(|i| {
                let k = p.distinct[i] as usize;
                LoadNode { node: p.nodes[i], force: tau[k], speed: motion[k].qd, acceleration: motion[k].qdd }
            });
            append_split(&mut ev, j, &values, p.piece, &mut s.roots, &mut d.quadrature);
        }
        d.summary = summary_of(&d.quadrature, nodes.duration_s);
    }
    Ok(())
}

/// A drive's totals from its quadrature nodes over a task of `duration_s`: peaks, RMS force,
/// positive and net work (the same integrals as `motion::inverse`).
fn summary_of(quadrature: &[LoadNode], duration_s: f64) -> ModuleSummary {
    let peak = |f: fn(&LoadNode) -> f64| quadrature.iter().map(|n| f(n).abs()).fold(0.0, f64::max);
    ModuleSummary {
        peak_abs_force: peak(|n| n.force),
        rms_force: root_mean_square(quadrature.iter().map(|n| (n.node.weight_s, n.force)), duration_s),
        peak_abs_speed: peak(|n| n.speed),
        peak_abs_power_w: peak(LoadNode::power_w),
        positive_work_j: integral(quadrature.iter().map(|n| (n.node.weight_s, n.power_w().max(0.0)))),
        net_work_j: integral(quadrature.iter().map(|n| (n.node.weight_s, n.power_w()))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::arrangement::allowed_orders;
    use crate::dynamics::chain::{Workspace, rnea};
    use crate::samples::{SplitMix64, serial_chain};

    /// `serial_chain(6)` with every module moving, staggered, by each law in turn; the shipped
    /// demining arm along its shipped task (v1 pinned on the base by its rules).
    fn cases() -> Vec<(Chain, Task)> {
        let serial = serial_chain(6);
        let mut toml = String::from("name = \"staggered\"\nduration_s = 2.0\n");
        for (i, m) in serial.modules.iter().enumerate() {
            let to = if m.kind == crate::model::JointKind::Translation { 0.1 } else { 0.8 };
            let law = [
                "law = \"trapezoid\"\naccel_fraction = 0.25",
                "law = \"s-curve\"\naccel_fraction = 0.3\njerk_fraction = 0.5",
                "law = \"quintic\"",
            ][i % 3];
            toml += &format!(
                "[[motions]]\nmodule = \"{}\"\n{law}\nfrom = 0.0\nto = {}\nstart_s = {}\nmove_s = 1.5\n",
                m.name,
                if i % 2 == 0 { to } else { -to },
                0.08 * i as f64
            );
        }
        let source = crate::input::SourceFile::from_text("staggered.toml", toml);
        let serial_task = crate::input::task::parse(&source, &serial).unwrap();
        let arm = crate::input::builtin::trttr_demining();
        let arm_task = crate::input::builtin::task("tasks/trttr-demining.toml", &arm).unwrap();
        vec![(serial, serial_task), (arm, arm_task)]
    }

    /// Consecutive allowed orders, runs from random places, a random one, one order twice.
    fn orders(chain: &Chain) -> Vec<Vec<usize>> {
        let all = allowed_orders(chain);
        let mut rng = SplitMix64(11);
        let mut pick = || ((rng.sym() + 1.0) * 0.5 * all.len() as f64) as usize % all.len();
        let mut out: Vec<Vec<usize>> = all.iter().take(8).cloned().collect();
        for _ in 0..2 {
            out.extend(all[pick()..].iter().take(4).cloned());
        }
        out.push(all[pick()].clone());
        out.push(out[out.len() - 1].clone());
        out.push(all[all.len() - 1].clone());
        out
    }

    /// The loads as the search formed them before it shared prefixes: RNEA at every distinct
    /// node, the pieces in time order, the totals by `integral` and `root_mean_square`.
    fn reference_loads(chain: &Chain, task: &Task, nodes: &TaskNodes, order: &[usize]) -> Vec<DriveLoad> {
        let (reordered, task) = (chain.reordered(order), task.reordered(order));
        let model = ChainModel::compile(&reordered);
        let mut ws = Workspace::new(&model);
        let (n, count) = (order.len(), nodes.distinct_nodes());
        let mut tau = vec![0.0; count * n];
        for k in 0..count {
            let at = |f: fn(&Kinematics) -> f64| order.iter().map(|&m| f(&nodes.of_module(m)[k])).collect();
            let (q, qd, qdd): (Vec<f64>, Vec<f64>, Vec<f64>) = (at(|m| m.q), at(|m| m.qd), at(|m| m.qdd));
            tau[k * n..(k + 1) * n].copy_from_slice(rnea(&model, &mut ws, &q, &qd, &qdd).as_slice());
        }
        let mut ev = Evaluator::new(&task, &model);
        let (mut drives, mut roots) = (vec![DriveLoad::default(); n], Vec::new());
        for p in &nodes.pieces {
            for (j, &m) in order.iter().enumerate() {
                let values = std::array::from_fn(|i| {
                    let (k, motion) = (p.distinct[i] as usize, nodes.of_module(m));
                    LoadNode {
                        node: p.nodes[i],
                        force: tau[k * n + j],
                        speed: motion[k].qd,
                        acceleration: motion[k].qdd,
                    }
                });
                append_split(&mut ev, j, &values, p.piece, &mut roots, &mut drives[j].quadrature);
            }
        }
        for d in &mut drives {
            d.summary = summary_of(&d.quadrature, nodes.duration_s);
        }
        drives
    }

    /// An order's loads after other orders (the forward pass shared with the order before) are
    /// its loads on a fresh scratch and [`reference_loads`]: every quadrature node and every
    /// total, to the bit (`==`).
    #[test]
    fn loads_sharing_prefixes_equal_a_cold_evaluation_and_rnea_at_every_node_to_the_bit() {
        for (chain, task) in cases() {
            let nodes = TaskNodes::new(&task);
            let mut warm = LoadScratch::default();
            // orders of all the modules, then of some of them (the size rule's structures):
            // a shorter order after a longer one with the same start, a longer after a shorter,
            // modules the first order did not have
            let some = [vec![0, 1, 2, 3], vec![0, 1, 2], vec![0, 1, 2, 3], vec![3, 2], vec![4, 2, 0], vec![0]];
            for order in orders(&chain).into_iter().chain(some) {
                loads_in_order(&chain, &task, &nodes, &order, &mut warm).unwrap();
                let mut cold = LoadScratch::default();
                loads_in_order(&chain, &task, &nodes, &order, &mut cold).unwrap();
                let reference = reference_loads(&chain, &task, &nodes, &order);
                for ((w, c), r) in warm.drives.iter().zip(&cold.drives).zip(&reference) {
                    assert_eq!(w.quadrature, c.quadrature, "{} {order:?}", chain.name);
                    assert_eq!(w.summary, c.summary, "{} {order:?}", chain.name);
                    assert_eq!(w.quadrature, r.quadrature, "{} {order:?}", chain.name);
                    assert_eq!(w.summary, r.summary, "{} {order:?}", chain.name);
                }
            }
        }
    }
}
