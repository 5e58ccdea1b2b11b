//! Recursive dynamics of a serial chain (Featherstone, *Rigid Body Dynamics Algorithms*, 2008):
//! inverse dynamics by the recursive Newton–Euler algorithm (ch. 5), the joint-space mass matrix
//! by the composite-rigid-body algorithm (ch. 6), forward dynamics by a Cholesky solve of that
//! mass matrix, and the Coriolis matrix.
//!
//! Forward dynamics uses CRBA + Cholesky rather than the articulated-body algorithm: for the
//! 2-10 module chains modyn is for, the O(n³/6) factorisation of an n × n matrix is a few dozen
//! flops, both pieces are already needed (M for sizing and printing, RNEA for the bias), and
//! the mass matrix's factor is exact to rounding where ABA's recursion accumulates more.
//!
//! Every algorithm has the shape `(chain, workspace, inputs) -> &result in the workspace` and
//! allocates nothing; [`Workspace::new`] sizes the buffers once. The algorithms are generic over
//! the scalar so that dual numbers flow through them (exact derivatives for design gradients).

// The recursions index several per-body arrays by the same i, as the textbook writes them.
#![allow(clippy::needless_range_loop)]

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use crate::model::{Chain, JointKind};
use crate::spatial::{AxisRotation, Force, Inertia, Motion, Number, Transform};

/// One module's constants in the workspace's scalar type.
#[derive(Debug, Clone, Copy)]
struct Joint<T: Number> {
    kind: JointKind,
    axis: Vector3<T>,
    placement: Transform<T>,
    /// P [a]× and P [a]×² (P the placement's rotation): with Rodrigues' formula the rotation
    /// of parent_from_body is P + sin q · P[a]× + (1 − cos q) · P[a]×².
    placement_k: Matrix3<T>,
    placement_k2: Matrix3<T>,
    /// P a: a translation's direction in the parent frame.
    placement_axis: Vector3<T>,
    inertia: Inertia<T>,
    mass: T,
    /// What parent_from_body is, for CRBA's two transforms to leave R's zeros and ones out.
    /// (The same shortcuts in RNEA's passes save 7 % of its instructions yet run 15-35 % slower
    /// in interleaved A/B runs, so RNEA, and the tape traced from it, use the general maps.)
    frame: Frame,
    /// Some(k) when the joint axis is ±e_k in the body frame: then Sᵀ f and I S read one
    /// component or column instead of forming products with the axis' zeros (CRBA's 21 of
    /// them on r6, and RNEA's τ).
    axis_along: Option<usize>,
}

/// The shape of a module's parent_from_body, fixed by its joint and placement.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Frame {
    /// A translation with an unrotated placement (P = 1): a pure translation.
    Translated,
    /// A rotation about ±x, ±y or ±z (index 0, 1, 2) with P = 1: an [`AxisRotation`].
    AboutAxis(usize),
    /// Anything else.
    General,
}

impl Frame {
    fn of(m: &ModuleConstants<f64>) -> Frame {
        if m.placement_rotation != Matrix3::identity() {
            return Frame::General;
        }
        match (m.kind, coordinate_axis(&m.axis)) {
            (JointKind::Translation, _) => Frame::Translated,
            (JointKind::Rotation, Some(k)) => Frame::AboutAxis(k),
            (JointKind::Rotation, None) => Frame::General,
        }
    }
}

/// Some(k) if `axis` has no non-zero component but the k-th.
fn coordinate_axis(axis: &Vector3<f64>) -> Option<usize> {
    let mut along = (0..3).filter(|&k| axis[k] != 0.0);
    match (along.next(), along.next()) {
        (Some(k), None) => Some(k),
        _ => None,
    }
}

/// Scratch memory for the chain algorithms, for one chain and one thread.
#[derive(Debug, Clone)]
pub struct Workspace<T: Number = f64> {
    joints: Vec<Joint<T>>,
    gravity: Vector3<T>,
    /// parent_from_body of each module at the last q (filled by every algorithm).
    parent_from_body: Vec<Transform<T>>,
    /// Body velocities in body frames (filled by [`rnea`], [`kinetic_energy`], [`coriolis_matrix`]).
    velocity: Vec<Motion<T>>,
    /// Body accelerations, gravity included (filled by [`rnea`]).
    acceleration: Vec<Motion<T>>,
    /// Body forces, then the forces transmitted to the parent (filled by [`rnea`]).
    force: Vec<Force<T>>,
    /// Composite inertias (filled by [`crba`]).
    composite: Vec<Inertia<T>>,
    /// τ (filled by [`rnea`]) [N | N·m].
    pub tau: DVector<T>,
    /// M(q) (n × n) (filled by [`crba`], then overwritten by its Cholesky factor in [`forward`]).
    pub mass: DMatrix<T>,
    /// q̈ (filled by [`forward`]).
    pub qdd: DVector<T>,
    zeros: DVector<T>,
}

/// One module's numbers in some type: f64, a [`Number`] for [`Workspace::from_constants`], or
/// the symbolic layer's named parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModuleConstants<T> {
    /// Rotation or translation.
    pub kind: JointKind,
    /// The joint axis in the module's frame (a unit vector).
    pub axis: Vector3<T>,
    /// The rotation P of the module's frame at q = 0 in the previous one.
    pub placement_rotation: Matrix3<T>,
    /// The position of the module's frame origin in the previous one [m].
    pub placement_m: Vector3<T>,
    /// The body's mass [kg].
    pub mass_kg: T,
    /// The body's centre of mass in the module's frame [m].
    pub com_m: Vector3<T>,
    /// The body's inertia tensor about its centre of mass [kg·m²].
    pub inertia_kg_m2: Matrix3<T>,
}

impl ModuleConstants<f64> {
    /// The numbers of every module of `chain`, in order.
    pub fn of(chain: &Chain) -> Vec<ModuleConstants<f64>> {
        chain
            .modules
            .iter()
            .map(|m| ModuleConstants {
                kind: m.kind,
                axis: m.axis,
                placement_rotation: *m.placement_rotation.matrix(),
                placement_m: m.placement_m,
                mass_kg: m.body.mass_kg,
                com_m: m.body.com_m,
                inertia_kg_m2: m.body.inertia_kg_m2,
            })
            .collect()
    }
}

impl<T: nalgebra::Scalar> ModuleConstants<T> {
    /// Every number mapped by `f`.
    pub fn map<U: nalgebra::Scalar>(&self, mut f: impl FnMut(&T) -> U) -> ModuleConstants<U> {
        let mut v3 = |v: &Vector3<T>| Vector3::new(f(&v.x), f(&v.y), f(&v.z));
        let (axis, placement_m, com_m) = (v3(&self.axis), v3(&self.placement_m), v3(&self.com_m));
        let mut m3 = |m: &Matrix3<T>| Matrix3::from_fn(|r, c| f(&m[(r, c)]));
        let (placement_rotation, inertia_kg_m2) = (m3(&self.placement_rotation), m3(&self.inertia_kg_m2));
        ModuleConstants {
            kind: self.kind,
            axis,
            placement_rotation,
            placement_m,
            mass_kg: f(&self.mass_kg),
            com_m,
            inertia_kg_m2,
        }
    }
}

impl<T: Number> Workspace<T> {
    /// Buffers for `chain`, with its constants converted to the scalar T.
    pub fn new(chain: &Chain) -> Workspace<T> {
        let numbers = ModuleConstants::of(chain);
        let modules: Vec<ModuleConstants<T>> = numbers.iter().map(|m| m.map(|&x| T::constant(x))).collect();
        let mut ws = Workspace::from_constants(&modules, chain.gravity_m_s2.map(T::constant));
        for (joint, m) in ws.joints.iter_mut().zip(&numbers) {
            joint.frame = Frame::of(m);
            joint.axis_along = coordinate_axis(&m.axis);
        }
        ws
    }

    /// Buffers for the chain of `modules` (base first) under `gravity_m_s2`, the numbers given
    /// in the scalar T (for a traced run, some of them symbols).
    pub fn from_constants(modules: &[ModuleConstants<T>], gravity_m_s2: Vector3<T>) -> Workspace<T> {
        let n = modules.len();
        let joints = modules
            .iter()
            .map(|m| {
                let p = m.placement_rotation;
                let a = m.axis;
                let k = Matrix3::new(T::zero(), -a.z, a.y, a.z, T::zero(), -a.x, -a.y, a.x, T::zero()); // [a]×
                Joint {
                    kind: m.kind,
                    axis: m.axis,
                    placement: Transform { rotation: p, translation: m.placement_m },
                    placement_k: p * k,
                    placement_k2: p * k * k,
                    placement_axis: p * m.axis,
                    inertia: Inertia::from_com(m.mass_kg, m.com_m, m.inertia_kg_m2),
                    mass: m.mass_kg,
                    // known only from the numbers: see `Workspace::new`
                    frame: Frame::General,
                    axis_along: None,
                }
            })
            .collect();
        Workspace {
            joints,
            gravity: gravity_m_s2,
            parent_from_body: vec![Transform::identity(); n],
            velocity: vec![Motion::zero(); n],
            acceleration: vec![Motion::zero(); n],
            force: vec![Force::zero(); n],
            composite: vec![
                Inertia { mass: T::zero(), first_moment: Vector3::zeros(), rotational: Matrix3::zeros() };
                n
            ],
            tau: DVector::zeros(n),
            mass: DMatrix::zeros(n, n),
            qdd: DVector::zeros(n),
            zeros: DVector::zeros(n),
        }
    }

    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }
}

impl<T: Number> Joint<T> {
    /// parent_from_body = placement ∘ joint(q): for a rotation (P (1 + sin q [a]× + (1 − cos q)
    /// [a]×²), p) by Rodrigues' formula, for a translation (P, p + q P a).
    #[inline]
    fn transform(&self, q: T) -> Transform<T> {
        match self.kind {
            JointKind::Rotation => {
                let (s, c) = q.sin_and_cos();
                Transform {
                    rotation: self.placement.rotation + self.placement_k * s + self.placement_k2 * (T::one() - c),
                    translation: self.placement.translation,
                }
            }
            JointKind::Translation => Transform {
                rotation: self.placement.rotation,
                translation: self.placement.translation + self.placement_axis * q,
            },
        }
    }

    /// A force on this module's body in the parent's frame, x = parent_from_body.
    #[inline]
    fn force_to_parent(&self, x: &Transform<T>, f: &Force<T>) -> Force<T> {
        match self.frame {
            Frame::Translated => Force { angular: f.angular + x.translation.cross(&f.linear), linear: f.linear },
            Frame::AboutAxis(0) => AxisRotation::<T, 0>::of(x).force_to_parent(f),
            Frame::AboutAxis(1) => AxisRotation::<T, 1>::of(x).force_to_parent(f),
            Frame::AboutAxis(_) => AxisRotation::<T, 2>::of(x).force_to_parent(f),
            Frame::General => x.force_to_parent(f),
        }
    }

    /// A (composite) inertia of this module's body in the parent's frame, x = parent_from_body.
    #[inline]
    fn inertia_to_parent(&self, x: &Transform<T>, i: &Inertia<T>) -> Inertia<T> {
        match self.frame {
            Frame::Translated => i.shifted(&x.translation),
            Frame::AboutAxis(0) => AxisRotation::<T, 0>::of(x).inertia_to_parent(i),
            Frame::AboutAxis(1) => AxisRotation::<T, 1>::of(x).inertia_to_parent(i),
            Frame::AboutAxis(_) => AxisRotation::<T, 2>::of(x).inertia_to_parent(i),
            Frame::General => x.inertia_to_parent(i),
        }
    }

    /// Sᵀ f: the joint's share of a body force, a · n (rotation) or a · f (translation).
    #[inline]
    fn project(&self, f: &Force<T>) -> T {
        let part = match self.kind {
            JointKind::Rotation => &f.angular,
            JointKind::Translation => &f.linear,
        };
        match self.axis_along {
            Some(0) => self.axis.x * part.x,
            Some(1) => self.axis.y * part.y,
            Some(_) => self.axis.z * part.z,
            None => self.axis.dot(part),
        }
    }

    /// I S for a spatial inertia I: (I_o a, −h × a) for a rotation, (h × a, m a) for a
    /// translation; with a = a_k e_k, I_o a is a_k times column k of I_o and h × a has two
    /// non-zero entries.
    #[inline]
    fn inertia_times_subspace(&self, i: &Inertia<T>) -> Force<T> {
        match self.axis_along {
            Some(0) => self.inertia_times_coordinate_axis::<0>(i),
            Some(1) => self.inertia_times_coordinate_axis::<1>(i),
            Some(_) => self.inertia_times_coordinate_axis::<2>(i),
            None => match self.kind {
                JointKind::Rotation => {
                    Force { angular: i.rotational * self.axis, linear: -i.first_moment.cross(&self.axis) }
                }
                JointKind::Translation => {
                    Force { angular: i.first_moment.cross(&self.axis), linear: self.axis * i.mass }
                }
            },
        }
    }

    /// [`Joint::inertia_times_subspace`] for an axis a = a_K e_K.
    #[inline(always)]
    fn inertia_times_coordinate_axis<const K: usize>(&self, i: &Inertia<T>) -> Force<T> {
        let (a, h) = (self.axis[K], &i.first_moment);
        let (next, last) = ((K + 1) % 3, (K + 2) % 3);
        let mut h_cross_axis = Vector3::zeros();
        h_cross_axis[next] = h[last] * a;
        h_cross_axis[last] = -(h[next] * a);
        match self.kind {
            JointKind::Rotation => Force { angular: i.rotational.column(K) * a, linear: -h_cross_axis },
            JointKind::Translation => {
                let mut linear = Vector3::zeros();
                linear[K] = a * i.mass;
                Force { angular: h_cross_axis, linear }
            }
        }
    }

    /// The motion subspace S (body frame): (a, 0) for a rotation, (0, a) for a translation.
    #[inline]
    fn subspace(&self) -> Motion<T> {
        match self.kind {
            JointKind::Rotation => Motion { angular: self.axis, linear: Vector3::zeros() },
            JointKind::Translation => Motion { angular: Vector3::zeros(), linear: self.axis },
        }
    }
}

fn check_len<T: Number>(ws: &Workspace<T>, name: &str, x: &[T]) {
    assert_eq!(x.len(), ws.dof(), "{name}: expected {} values (one per module), got {}", ws.dof(), x.len());
}

/// Inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + g(q) by the recursive Newton–Euler algorithm
/// (Featherstone 2008, ch. 5). `q` [rad | m], `qd`, `qdd` of length n. Result: `ws.tau`.
/// Panics on length mismatch.
pub fn rnea<'w, T: Number>(ws: &'w mut Workspace<T>, q: &[T], qd: &[T], qdd: &[T]) -> &'w DVector<T> {
    check_len(ws, "q", q);
    check_len(ws, "qd", qd);
    check_len(ws, "qdd", qdd);
    let n = ws.dof();
    // gravity as a base acceleration: a₀ = (0, −g)
    let base = Motion { angular: Vector3::zeros(), linear: -ws.gravity };
    for i in 0..n {
        let joint = &ws.joints[i];
        let x = joint.transform(q[i]);
        ws.parent_from_body[i] = x;
        let s = joint.subspace();
        let (v_parent, a_parent) =
            if i == 0 { (Motion::zero(), base) } else { (ws.velocity[i - 1], ws.acceleration[i - 1]) };
        // forward pass: v_i = X⁻¹ v_{i−1} + S q̇_i,  a_i = X⁻¹ a_{i−1} + S q̈_i + v_i ×ₘ S q̇_i
        let vj = s.scale(qd[i]);
        let v = x.motion_to_child(&v_parent) + vj;
        let a = x.motion_to_child(&a_parent) + s.scale(qdd[i]) + v.cross_motion(&vj);
        // f_i = I a_i + v_i ×* I v_i
        ws.force[i] = joint.inertia.times(&a) + v.cross_force(&joint.inertia.times(&v));
        ws.velocity[i] = v;
        ws.acceleration[i] = a;
    }
    // backward pass: τ_i = Sᵀ f_i,  f_{i−1} += X f_i
    for i in (0..n).rev() {
        ws.tau[i] = ws.joints[i].project(&ws.force[i]);
        if i > 0 {
            let f = ws.parent_from_body[i].force_to_parent(&ws.force[i]);
            ws.force[i - 1] += f;
        }
    }
    &ws.tau
}

/// g(q) = RNEA(q, 0, 0) [N | N·m]. Result: `ws.tau`.
pub fn gravity<'w, T: Number>(ws: &'w mut Workspace<T>, q: &[T]) -> &'w DVector<T> {
    check_len(ws, "q", q);
    let n = ws.dof();
    // RNEA with q̇ = q̈ = 0: a_i = X⁻¹ a_{i−1} from a₀ = (0, −g), f_i = I_i a_i, τ_i = Sᵀ F_i
    let mut a = Motion { angular: Vector3::zeros(), linear: -ws.gravity };
    for i in 0..n {
        let x = ws.joints[i].transform(q[i]);
        ws.parent_from_body[i] = x;
        a = x.motion_to_child(&a);
        ws.force[i] = ws.joints[i].inertia.times(&a);
    }
    for i in (0..n).rev() {
        ws.tau[i] = ws.joints[i].project(&ws.force[i]);
        if i > 0 {
            let f = ws.parent_from_body[i].force_to_parent(&ws.force[i]);
            ws.force[i - 1] += f;
        }
    }
    &ws.tau
}

/// b(q, q̇) = C(q, q̇) q̇ + g(q) = RNEA(q, q̇, 0). Result: `ws.tau`.
pub fn bias<'w, T: Number>(ws: &'w mut Workspace<T>, q: &[T], qd: &[T]) -> &'w DVector<T> {
    let zeros = std::mem::take(&mut ws.zeros);
    rnea(ws, q, qd, zeros.as_slice());
    ws.zeros = zeros;
    &ws.tau
}

/// The joint-space mass matrix M(q) by the composite-rigid-body algorithm (Featherstone 2008,
/// ch. 6). Result: `ws.mass` (n × n, symmetric).
pub fn crba<'w, T: Number>(ws: &'w mut Workspace<T>, q: &[T]) -> &'w DMatrix<T> {
    check_len(ws, "q", q);
    for i in 0..ws.dof() {
        ws.parent_from_body[i] = ws.joints[i].transform(q[i]);
    }
    crba_at_transforms(ws)
}

/// CRBA on the transforms already in `ws.parent_from_body` (left there by [`rnea`] or [`crba`]).
fn crba_at_transforms<T: Number>(ws: &mut Workspace<T>) -> &DMatrix<T> {
    let n = ws.dof();
    for i in 0..n {
        ws.composite[i] = ws.joints[i].inertia;
    }
    // composite inertias, outermost first: Ic_{i−1} += X Ic_i
    for i in (1..n).rev() {
        let c = ws.joints[i].inertia_to_parent(&ws.parent_from_body[i], &ws.composite[i]);
        ws.composite[i - 1] += c;
    }
    for i in 0..n {
        // F = Ic_i S_i, carried down the chain: M_ij = S_jᵀ (X_{j+1} ⋯ X_i F)
        let mut f = ws.joints[i].inertia_times_subspace(&ws.composite[i]);
        ws.mass[(i, i)] = ws.joints[i].project(&f);
        for j in (0..i).rev() {
            f = ws.joints[j + 1].force_to_parent(&ws.parent_from_body[j + 1], &f);
            let m = ws.joints[j].project(&f);
            ws.mass[(i, j)] = m;
            ws.mass[(j, i)] = m;
        }
    }
    &ws.mass
}

/// RNEA's velocity pass alone: fills `ws.parent_from_body` and `ws.velocity` at (q, q̇).
fn velocities<T: Number>(ws: &mut Workspace<T>, q: &[T], qd: &[T]) {
    let mut v_parent = Motion::zero();
    for i in 0..ws.dof() {
        let joint = &ws.joints[i];
        let x = joint.transform(q[i]);
        let v = x.motion_to_child(&v_parent) + joint.subspace().scale(qd[i]);
        ws.parent_from_body[i] = x;
        ws.velocity[i] = v;
        v_parent = v;
    }
}

/// Kinetic energy ½ Σ v_iᵀ I_i v_i [J].
pub fn kinetic_energy<T: Number>(ws: &mut Workspace<T>, q: &[T], qd: &[T]) -> T {
    check_len(ws, "q", q);
    check_len(ws, "qd", qd);
    velocities(ws, q, qd);
    let energy = (0..ws.dof()).fold(T::zero(), |e, i| {
        let v = &ws.velocity[i];
        e + v.dot(&ws.joints[i].inertia.times(v))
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
pub fn potential_energy<T: Number>(ws: &mut Workspace<T>, q: &[T]) -> T {
    check_len(ws, "q", q);
    // the outboard bodies' first moment and mass, in the frame of the module last folded in
    let (mut moment, mut mass) = (Vector3::zeros(), T::zero());
    for i in (0..ws.dof()).rev() {
        let joint = &ws.joints[i];
        let x = joint.transform(q[i]);
        moment = x.rotation * (joint.inertia.first_moment + moment) + x.translation * (joint.mass + mass);
        mass += joint.mass;
    }
    -ws.gravity.dot(&moment)
}

/// The mass matrix is not positive definite at this state (a bug or an unphysical model).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the mass matrix is not positive definite (pivot {pivot})")]
pub struct NotPositiveDefinite {
    /// Index of the failing pivot.
    pub pivot: usize,
}

/// Forward dynamics q̈ = M(q)⁻¹ (τ − b(q, q̇)) by CRBA, RNEA and an in-place Cholesky solve.
/// Result: `ws.qdd`; `ws.mass` holds the Cholesky factor afterwards.
pub fn forward<'w>(
    ws: &'w mut Workspace<f64>,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
) -> Result<&'w DVector<f64>, NotPositiveDefinite> {
    check_len(ws, "tau", tau);
    bias(ws, q, qd);
    for i in 0..ws.dof() {
        ws.qdd[i] = tau[i] - ws.tau[i];
    }
    crba_at_transforms(ws); // the bias pass left the transforms at q
    cholesky_solve_in_place(&mut ws.mass, &mut ws.qdd)?;
    Ok(&ws.qdd)
}

/// Solves A x = b for symmetric positive definite A, overwriting A's lower triangle with L
/// (A = L Lᵀ) and b with x. Hand-written because nalgebra's Cholesky takes its matrix by
/// value, which would allocate on every call.
fn cholesky_solve_in_place(a: &mut DMatrix<f64>, b: &mut DVector<f64>) -> Result<(), NotPositiveDefinite> {
    let n = b.len();
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= a[(j, k)] * a[(j, k)];
        }
        if d.is_nan() || d <= 0.0 {
            return Err(NotPositiveDefinite { pivot: j });
        }
        let d = d.sqrt();
        a[(j, j)] = d;
        for i in j + 1..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s / d;
        }
    }
    // L y = b, then Lᵀ x = y
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[(i, k)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= a[(k, i)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    Ok(())
}

/// Scratch memory for [`coriolis_matrix`].
#[derive(Debug, Clone)]
pub struct CoriolisWorkspace<T: Number = f64> {
    ws: Workspace<T>,
    /// I_i v_i of each body.
    momentum: Vec<Force<T>>,
    /// ∂v_i/∂q̇_j, ∂a_i/∂q̇_j for the current column j (index i).
    dv: Vec<Motion<T>>,
    da: Vec<Motion<T>>,
    /// ∂F_i/∂q̇_j, the force transmitted through joint i.
    df: Vec<Force<T>>,
    /// C(q, q̇) (n × n) (filled by [`coriolis_matrix`]).
    pub coriolis: DMatrix<T>,
}

impl<T: Number> CoriolisWorkspace<T> {
    /// Buffers for `chain`.
    pub fn new(chain: &Chain) -> CoriolisWorkspace<T> {
        CoriolisWorkspace::around(Workspace::new(chain))
    }

    /// Buffers around the chain workspace `ws`.
    pub fn around(ws: Workspace<T>) -> CoriolisWorkspace<T> {
        let n = ws.dof();
        CoriolisWorkspace {
            ws,
            momentum: vec![Force::zero(); n],
            dv: vec![Motion::zero(); n],
            da: vec![Motion::zero(); n],
            df: vec![Force::zero(); n],
            coriolis: DMatrix::zeros(n, n),
        }
    }
}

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
pub fn coriolis_matrix<'w, T: Number>(cw: &'w mut CoriolisWorkspace<T>, q: &[T], qd: &[T]) -> &'w DMatrix<T> {
    check_len(&cw.ws, "q", q);
    check_len(&cw.ws, "qd", qd);
    let n = cw.ws.dof();
    velocities(&mut cw.ws, q, qd);
    for i in 0..n {
        cw.momentum[i] = cw.ws.joints[i].inertia.times(&cw.ws.velocity[i]);
    }
    for j in 0..n {
        for i in j..n {
            let (joint, x, v) = (&cw.ws.joints[i], &cw.ws.parent_from_body[i], &cw.ws.velocity[i]);
            let s = joint.subspace();
            let (dv, da) = if i == j {
                (s, v.cross_motion(&s))
            } else {
                (x.motion_to_child(&cw.dv[i - 1]), x.motion_to_child(&cw.da[i - 1]))
            };
            let da = da + dv.cross_motion(&s.scale(qd[i]));
            cw.df[i] =
                joint.inertia.times(&da) + dv.cross_force(&cw.momentum[i]) + v.cross_force(&joint.inertia.times(&dv));
            cw.dv[i] = dv;
            cw.da[i] = da;
        }
        // backward: forces of bodies j.. flow to the base; bodies before j add nothing
        for i in (1..n).rev() {
            let carried = cw.ws.parent_from_body[i].force_to_parent(&cw.df[i]);
            cw.df[i - 1] = if i > j { cw.df[i - 1] + carried } else { carried };
        }
        for i in 0..n {
            cw.coriolis[(i, j)] = T::constant(0.5) * cw.ws.joints[i].project(&cw.df[i]);
        }
    }
    &cw.coriolis
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sᵀ f and I S with the axis ±e_k read off (`axis_along`) equal the products with the full
    /// axis to the bit (`==`, which also equates signed zeros), for both kinds, every axis and
    /// both signs.
    #[test]
    fn coordinate_axis_shortcuts_equal_the_general_products_to_the_bit() {
        let f = Force { angular: Vector3::new(-1.0, 0.4, 2.0), linear: Vector3::new(0.3, 0.2, -0.9) };
        let inertia = Matrix3::new(0.5, 0.01, -0.02, 0.01, 0.4, 0.03, -0.02, 0.03, 0.3);
        for kind in [JointKind::Rotation, JointKind::Translation] {
            for k in 0..3 {
                for sign in [1.0, -1.0] {
                    let mut axis = Vector3::zeros();
                    axis[k] = sign;
                    let module = ModuleConstants {
                        kind,
                        axis,
                        placement_rotation: Matrix3::identity(),
                        placement_m: Vector3::new(0.1, -0.2, 0.3),
                        mass_kg: 2.5,
                        com_m: Vector3::new(0.05, -0.07, 0.11),
                        inertia_kg_m2: inertia,
                    };
                    let general = Workspace::<f64>::from_constants(&[module], Vector3::zeros()).joints[0];
                    let shortcut = Joint { axis_along: coordinate_axis(&axis), ..general };
                    assert_eq!(shortcut.axis_along, Some(k));
                    assert_eq!(shortcut.project(&f), general.project(&f), "{kind:?} axis {axis:?}");
                    let (a, b) = (
                        shortcut.inertia_times_subspace(&general.inertia),
                        general.inertia_times_subspace(&general.inertia),
                    );
                    assert_eq!(a, b, "{kind:?} axis {axis:?}");
                }
            }
        }
    }
}
