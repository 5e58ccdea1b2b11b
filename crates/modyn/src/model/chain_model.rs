//! A serial chain compiled for the algorithms: each module's joint kind, axis, placement and
//! spatial inertia in the algorithms' scalar type, with Rodrigues' products and the shortcuts its
//! axis and placement allow resolved once ([`ChainModel::compile`]). Immutable: one model serves
//! every thread, each with its own `dynamics::chain::Workspace` of scratch (Pinocchio's
//! Model / Data, MuJoCo's mjModel / mjData).

use nalgebra::{Matrix3, Vector3};

use super::{Chain, JointKind};
use crate::math::spatial::{AxisRotation, Force, Inertia, Motion, Number, Transform};

/// A chain ready for the algorithms of `dynamics::chain`, in the scalar `T` (f64, a dual
/// number for exact derivatives, or a traced symbol for code emission).
#[derive(Debug, Clone)]
pub struct ChainModel<T: Number = f64> {
    /// The modules from the base outwards.
    pub(crate) joints: Vec<Joint<T>>,
    /// Gravitational acceleration in the world frame [m/s²].
    pub(crate) gravity: Vector3<T>,
    /// What was compiled: names, drives and the numbers as written, for the analyses' results.
    chain: Chain,
}

impl<T: Number> ChainModel<T> {
    /// Compiles `chain`, its numbers converted to the scalar `T`.
    ///
    /// ```
    /// use modyn::dynamics::chain::{Workspace, gravity};
    /// use modyn::model::ChainModel;
    /// // a 1 kg bob 0.5 m from a horizontal axis: g(q) = m g l sin q
    /// let chain = modyn::input::builtin::chain("pendulum.toml").unwrap();
    /// let model = ChainModel::compile(&chain);
    /// let mut ws = Workspace::new(&model);
    /// let q = 0.3_f64;
    /// let g = gravity(&model, &mut ws, &[q])[0];
    /// assert!((g - 1.0 * 9.81 * 0.5 * q.sin()).abs() < 1e-12);
    /// ```
    pub fn compile(chain: &Chain) -> ChainModel<T> {
        let numbers = ModuleConstants::of(chain);
        let modules: Vec<ModuleConstants<T>> = numbers.iter().map(|m| m.map(|&x| T::constant(x))).collect();
        let mut model = ChainModel::from_constants(chain, &modules, chain.gravity_m_s2.map(T::constant));
        for (joint, m) in model.joints.iter_mut().zip(&numbers) {
            joint.frame = Frame::of(m);
            joint.axis_along = coordinate_axis(&m.axis);
        }
        model
    }

    /// `chain` with its numbers given as `modules` (base first) and `gravity_m_s2` in the scalar
    /// T (for a traced run, some of them symbols). No shortcuts: they are known only from the
    /// numbers (see [`ChainModel::compile`]).
    pub fn from_constants(chain: &Chain, modules: &[ModuleConstants<T>], gravity_m_s2: Vector3<T>) -> ChainModel<T> {
        assert_eq!(modules.len(), chain.dof(), "one set of constants per module of `{}`", chain.name);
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
                    frame: Frame::General,
                    axis_along: None,
                }
            })
            .collect();
        ChainModel { joints, gravity: gravity_m_s2, chain: chain.clone() }
    }

    /// Number of coordinates (one per module).
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The chain this model was compiled from.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }
}

/// One module compiled: its constants in the model's scalar type, and the shortcuts its axis
/// and placement allow.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Joint<T: Number> {
    pub(crate) kind: JointKind,
    pub(crate) axis: Vector3<T>,
    pub(crate) placement: Transform<T>,
    /// P [a]× and P [a]×² (P the placement's rotation): with Rodrigues' formula the rotation
    /// of parent_from_body is P + sin q · P[a]× + (1 − cos q) · P[a]×².
    pub(crate) placement_k: Matrix3<T>,
    pub(crate) placement_k2: Matrix3<T>,
    /// P a: a translation's direction in the parent frame.
    pub(crate) placement_axis: Vector3<T>,
    pub(crate) inertia: Inertia<T>,
    pub(crate) mass: T,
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

/// One module's numbers in some type: f64, a [`Number`] for [`ChainModel::from_constants`], or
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

impl<T: Number> Joint<T> {
    /// parent_from_body = placement ∘ joint(q): for a rotation (P (1 + sin q [a]× + (1 − cos q)
    /// [a]×²), p) by Rodrigues' formula, for a translation (P, p + q P a).
    #[inline]
    pub(crate) fn transform(&self, q: T) -> Transform<T> {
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
    pub(crate) fn force_to_parent(&self, x: &Transform<T>, f: &Force<T>) -> Force<T> {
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
    pub(crate) fn inertia_to_parent(&self, x: &Transform<T>, i: &Inertia<T>) -> Inertia<T> {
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
    pub(crate) fn project(&self, f: &Force<T>) -> T {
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
    pub(crate) fn inertia_times_subspace(&self, i: &Inertia<T>) -> Force<T> {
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
    pub(crate) fn subspace(&self) -> Motion<T> {
        match self.kind {
            JointKind::Rotation => Motion { angular: self.axis, linear: Vector3::zeros() },
            JointKind::Translation => Motion { angular: Vector3::zeros(), linear: self.axis },
        }
    }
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
                    let chain = crate::samples::serial_chain(1);
                    let general = ChainModel::<f64>::from_constants(&chain, &[module], Vector3::zeros()).joints[0];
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
