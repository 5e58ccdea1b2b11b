//! Six-dimensional spatial algebra (Featherstone, *Rigid Body Dynamics Algorithms*, 2008,
//! ch. 2), written with 3-vectors rather than 6 × 6 matrices, generic over the scalar so that
//! dual numbers flow through the recursive algorithms.
//!
//! Conventions: a [`Motion`] (twist) or [`Force`] (wrench) is expressed in one frame and taken
//! at that frame's origin. `parent_from_child: Transform` maps child coordinates to parent
//! coordinates, x_parent = R x_child + p. Hand-written: the Rust spatial-algebra crates are
//! tied to their simulators (rapier) or not generic over the scalar.

use nalgebra::{Matrix3, RealField, Vector3};

/// A spatial motion vector (ω, v): angular velocity and the velocity of the frame's origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion<T: RealField + Copy> {
    /// Angular part ω [rad/s] (or rad/s² for accelerations).
    pub angular: Vector3<T>,
    /// Linear part v [m/s] (or m/s²), at the frame's origin.
    pub linear: Vector3<T>,
}

/// A spatial force vector (n, f): moment about the frame's origin and force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Force<T: RealField + Copy> {
    /// Moment n about the origin [N·m].
    pub angular: Vector3<T>,
    /// Force f [N].
    pub linear: Vector3<T>,
}

/// A rigid transform: x_parent = rotation · x_child + translation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform<T: RealField + Copy> {
    /// Rotation matrix R (parent from child).
    pub rotation: Matrix3<T>,
    /// Position p of the child's origin in the parent [m].
    pub translation: Vector3<T>,
}

/// Spatial inertia about a frame's origin: mass m, first moment h = m c, rotational inertia
/// I_o about the origin (= I_c + m (|c|² 1 − c cᵀ)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia<T: RealField + Copy> {
    /// Mass [kg].
    pub mass: T,
    /// First moment m c [kg·m].
    pub first_moment: Vector3<T>,
    /// Rotational inertia about the origin [kg·m²].
    pub rotational: Matrix3<T>,
}

impl<T: RealField + Copy> Motion<T> {
    /// The zero motion.
    pub fn zero() -> Self {
        Motion { angular: Vector3::zeros(), linear: Vector3::zeros() }
    }

    /// v ×ₘ m: (ω × ω', ω × v' + v × ω').
    #[inline]
    pub fn cross_motion(&self, m: &Motion<T>) -> Motion<T> {
        Motion {
            angular: self.angular.cross(&m.angular),
            linear: self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
        }
    }

    /// v ×* f: (ω × n + v × f, ω × f).
    #[inline]
    pub fn cross_force(&self, f: &Force<T>) -> Force<T> {
        Force {
            angular: self.angular.cross(&f.angular) + self.linear.cross(&f.linear),
            linear: self.angular.cross(&f.linear),
        }
    }

    /// The power pairing mᵀ f = ω·n + v·f.
    #[inline]
    pub fn dot(&self, f: &Force<T>) -> T {
        self.angular.dot(&f.angular) + self.linear.dot(&f.linear)
    }

    /// m · s.
    #[inline]
    pub fn scale(&self, s: T) -> Motion<T> {
        Motion { angular: self.angular * s, linear: self.linear * s }
    }
}

impl<T: RealField + Copy> std::ops::Add for Motion<T> {
    type Output = Motion<T>;
    #[inline]
    fn add(self, o: Motion<T>) -> Motion<T> {
        Motion { angular: self.angular + o.angular, linear: self.linear + o.linear }
    }
}

impl<T: RealField + Copy> Force<T> {
    /// The zero force.
    pub fn zero() -> Self {
        Force { angular: Vector3::zeros(), linear: Vector3::zeros() }
    }
}

impl<T: RealField + Copy> std::ops::Add for Force<T> {
    type Output = Force<T>;
    #[inline]
    fn add(self, o: Force<T>) -> Force<T> {
        Force { angular: self.angular + o.angular, linear: self.linear + o.linear }
    }
}

impl<T: RealField + Copy> std::ops::AddAssign for Force<T> {
    #[inline]
    fn add_assign(&mut self, o: Force<T>) {
        self.angular += o.angular;
        self.linear += o.linear;
    }
}

impl<T: RealField + Copy> Transform<T> {
    /// The identity.
    pub fn identity() -> Self {
        Transform { rotation: Matrix3::identity(), translation: Vector3::zeros() }
    }

    /// `self ∘ other`: (R₁R₂, R₁p₂ + p₁), i.e. a_from_b ∘ b_from_c = a_from_c.
    #[inline]
    pub fn compose(&self, other: &Transform<T>) -> Transform<T> {
        Transform {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    /// A child-frame motion in parent coordinates: (R ω, R v + p × R ω).
    #[inline]
    pub fn motion_to_parent(&self, m: &Motion<T>) -> Motion<T> {
        let w = self.rotation * m.angular;
        Motion { angular: w, linear: self.rotation * m.linear + self.translation.cross(&w) }
    }

    /// A parent-frame motion in child coordinates: (Rᵀ ω, Rᵀ (v − p × ω)).
    #[inline]
    pub fn motion_to_child(&self, m: &Motion<T>) -> Motion<T> {
        let rt = self.rotation.transpose();
        Motion { angular: rt * m.angular, linear: rt * (m.linear - self.translation.cross(&m.angular)) }
    }

    /// A child-frame force in parent coordinates: (R n + p × R f, R f).
    #[inline]
    pub fn force_to_parent(&self, f: &Force<T>) -> Force<T> {
        let lin = self.rotation * f.linear;
        Force { angular: self.rotation * f.angular + self.translation.cross(&lin), linear: lin }
    }

    /// A child-frame inertia in parent coordinates: rotated into the parent's axes (R I_o Rᵀ,
    /// R h), then moved to the parent's origin by [`Translation::inertia_to_parent`].
    pub fn inertia_to_parent(&self, i: &Inertia<T>) -> Inertia<T> {
        let r = &self.rotation;
        let rotated =
            Inertia { mass: i.mass, first_moment: r * i.first_moment, rotational: r * i.rotational * r.transpose() };
        Translation(self.translation).inertia_to_parent(&rotated)
    }
}

/// A transform without rotation, x_parent = x_child + p: what a translation joint whose frame is
/// not rotated from its parent's is. The same maps as [`Transform`]'s with R = 1, with the
/// rotation's arithmetic left out (the recursive algorithms use it for such joints).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Translation<T: RealField + Copy>(pub Vector3<T>);

impl<T: RealField + Copy> Translation<T> {
    /// A parent-frame motion in child coordinates: (ω, v − p × ω).
    #[inline]
    pub fn motion_to_child(&self, m: &Motion<T>) -> Motion<T> {
        Motion { angular: m.angular, linear: m.linear - self.0.cross(&m.angular) }
    }

    /// A child-frame force in parent coordinates: (n + p × f, f).
    #[inline]
    pub fn force_to_parent(&self, f: &Force<T>) -> Force<T> {
        Force { angular: f.angular + self.0.cross(&f.linear), linear: f.linear }
    }

    /// An inertia about the child's origin, in the parent's axes, moved to the parent's origin:
    /// m, h' = h + m p and I' = I + 2 (h·p) 1 − p hᵀ − h pᵀ + m (|p|² 1 − p pᵀ) (the
    /// parallel-axis theorem, written with the first moment so that nothing is divided).
    pub fn inertia_to_parent(&self, i: &Inertia<T>) -> Inertia<T> {
        let (m, h, p) = (i.mass, &i.first_moment, &self.0);
        let two = T::one() + T::one();
        let rotational = i.rotational + Matrix3::identity() * (two * h.dot(p) + m * p.norm_squared())
            - p * h.transpose()
            - h * p.transpose()
            - p * p.transpose() * m;
        Inertia { mass: m, first_moment: h + p * m, rotational }
    }
}

/// A rotation by an angle about a coordinate axis followed by a translation,
/// x_parent = R_k(θ) x_child + p: what a rotation joint about x, y or z whose frame is not
/// rotated from its parent's is. The same maps as [`Transform`]'s, with R's zeros and ones left
/// out of the arithmetic (the recursive algorithms use it for such joints).
/// The axis is the constant K: 0 (x), 1 (y) or 2 (z), so that the indices below are known
/// when compiling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisRotation<T: RealField + Copy, const K: usize> {
    /// cos θ.
    pub cos: T,
    /// sin θ.
    pub sin: T,
    /// p [m].
    pub translation: Vector3<T>,
}

impl<T: RealField + Copy, const K: usize> AxisRotation<T, K> {
    /// The plane the rotation turns: (i, j) with (i, j, K) cyclic.
    #[inline]
    fn plane(&self) -> (usize, usize) {
        ((K + 1) % 3, (K + 2) % 3)
    }

    /// R v.
    #[inline]
    fn rotate(&self, v: &Vector3<T>) -> Vector3<T> {
        let ((i, j), (c, s)) = (self.plane(), (self.cos, self.sin));
        let mut out = *v;
        out[i] = c * v[i] - s * v[j];
        out[j] = s * v[i] + c * v[j];
        out
    }

    /// Rᵀ v.
    #[inline]
    fn rotate_back(&self, v: &Vector3<T>) -> Vector3<T> {
        let ((i, j), (c, s)) = (self.plane(), (self.cos, self.sin));
        let mut out = *v;
        out[i] = c * v[i] + s * v[j];
        out[j] = c * v[j] - s * v[i];
        out
    }

    /// A parent-frame motion in child coordinates: (Rᵀ ω, Rᵀ (v − p × ω)).
    #[inline]
    pub fn motion_to_child(&self, m: &Motion<T>) -> Motion<T> {
        Motion {
            angular: self.rotate_back(&m.angular),
            linear: self.rotate_back(&(m.linear - self.translation.cross(&m.angular))),
        }
    }

    /// A child-frame force in parent coordinates: (R n + p × R f, R f).
    #[inline]
    pub fn force_to_parent(&self, f: &Force<T>) -> Force<T> {
        let lin = self.rotate(&f.linear);
        Force { angular: self.rotate(&f.angular) + self.translation.cross(&lin), linear: lin }
    }

    /// A child-frame inertia in parent coordinates: R I_o Rᵀ (rows, then columns, of the plane
    /// turned) and R h, then [`Translation::inertia_to_parent`].
    pub fn inertia_to_parent(&self, i: &Inertia<T>) -> Inertia<T> {
        let ((a, b), (c, s)) = (self.plane(), (self.cos, self.sin));
        let mut r = i.rotational;
        for col in 0..3 {
            let (x, y) = (r[(a, col)], r[(b, col)]);
            r[(a, col)] = c * x - s * y;
            r[(b, col)] = s * x + c * y;
        }
        for row in 0..3 {
            let (x, y) = (r[(row, a)], r[(row, b)]);
            r[(row, a)] = c * x - s * y;
            r[(row, b)] = s * x + c * y;
        }
        let rotated = Inertia { mass: i.mass, first_moment: self.rotate(&i.first_moment), rotational: r };
        Translation(self.translation).inertia_to_parent(&rotated)
    }
}

/// m (|c|² 1 − c cᵀ): the inertia of a point mass m at c about the origin.
#[inline]
fn point_mass_inertia<T: RealField + Copy>(m: T, c: &Vector3<T>) -> Matrix3<T> {
    (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m
}

impl<T: RealField + Copy> Inertia<T> {
    /// A body of mass m with centre of mass c and inertia I_c about it.
    pub fn from_com(mass: T, com: Vector3<T>, about_com: Matrix3<T>) -> Self {
        Inertia { mass, first_moment: com * mass, rotational: about_com + point_mass_inertia(mass, &com) }
    }

    /// The momentum I v = (I_o ω + h × v, m v − h × ω).
    #[inline]
    pub fn times(&self, v: &Motion<T>) -> Force<T> {
        Force {
            angular: self.rotational * v.angular + self.first_moment.cross(&v.linear),
            linear: v.linear * self.mass - self.first_moment.cross(&v.angular),
        }
    }
}

impl<T: RealField + Copy> std::ops::AddAssign for Inertia<T> {
    #[inline]
    fn add_assign(&mut self, o: Inertia<T>) {
        self.mass += o.mass;
        self.first_moment += o.first_moment;
        self.rotational += o.rotational;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    fn transform() -> Transform<f64> {
        Transform {
            rotation: *Rotation3::from_euler_angles(0.3, -0.7, 1.1).matrix(),
            translation: Vector3::new(0.2, -0.4, 0.9),
        }
    }

    #[test]
    fn motion_transforms_are_inverse_and_preserve_power() {
        let x = transform();
        let m = Motion { angular: Vector3::new(0.1, 2.0, -0.3), linear: Vector3::new(1.0, -0.5, 0.25) };
        let f = Force { angular: Vector3::new(-1.0, 0.4, 2.0), linear: Vector3::new(0.3, 0.2, -0.9) };
        let back = x.motion_to_child(&x.motion_to_parent(&m));
        assert!((back.angular - m.angular).norm() < 1e-15 && (back.linear - m.linear).norm() < 1e-15);
        // power is frame-independent: (X m)·(X* f) = m·f
        let p_child = m.dot(&f);
        let p_parent = x.motion_to_parent(&m).dot(&x.force_to_parent(&f));
        assert!((p_child - p_parent).abs() < 1e-14);
    }

    #[test]
    fn inertia_transform_matches_momentum_transform() {
        // X* (I v) = (X I) (X v): momentum of the same motion, in either frame
        let x = transform();
        let i = Inertia::from_com(
            2.5,
            Vector3::new(0.1, 0.05, -0.2),
            Matrix3::new(0.3, 0.01, 0.0, 0.01, 0.2, 0.02, 0.0, 0.02, 0.25),
        );
        let v = Motion { angular: Vector3::new(0.7, -0.2, 0.4), linear: Vector3::new(-0.3, 0.8, 0.1) };
        let a = x.force_to_parent(&i.times(&v));
        let b = x.inertia_to_parent(&i).times(&x.motion_to_parent(&v));
        assert!((a.angular - b.angular).norm() < 1e-14 && (a.linear - b.linear).norm() < 1e-14);
    }

    /// A motion, a force and an inertia with no special structure.
    fn vectors() -> (Motion<f64>, Force<f64>, Inertia<f64>) {
        let m = Motion { angular: Vector3::new(0.1, 2.0, -0.3), linear: Vector3::new(1.0, -0.5, 0.25) };
        let f = Force { angular: Vector3::new(-1.0, 0.4, 2.0), linear: Vector3::new(0.3, 0.2, -0.9) };
        let i = Inertia::from_com(
            2.5,
            Vector3::new(0.1, 0.05, -0.2),
            Matrix3::new(0.3, 0.01, 0.0, 0.01, 0.2, 0.02, 0.0, 0.02, 0.25),
        );
        (m, f, i)
    }

    #[test]
    fn a_translation_maps_as_a_transform_without_rotation() {
        let p = Vector3::new(0.2, -0.4, 0.9);
        let (t, x) = (Translation(p), Transform { rotation: Matrix3::identity(), translation: p });
        let (m, f, i) = vectors();
        // the same arithmetic less multiplications by exact ones and zeros: equal to rounding
        assert!((t.motion_to_child(&m).linear - x.motion_to_child(&m).linear).norm() < 1e-15);
        assert!((t.force_to_parent(&f).angular - x.force_to_parent(&f).angular).norm() < 1e-15);
        assert!((t.inertia_to_parent(&i).rotational - x.inertia_to_parent(&i).rotational).norm() < 1e-15);
    }

    #[test]
    fn an_axis_rotation_maps_as_its_transform() {
        let p = Vector3::new(0.2, -0.4, 0.9);
        let (m, f, i) = vectors();
        fn check<const K: usize>(p: Vector3<f64>, m: Motion<f64>, f: Force<f64>, i: Inertia<f64>) {
            let (axis, theta) = (K, 0.7f64);
            let r = *Rotation3::from_axis_angle(&Vector3::ith_axis(axis), theta).matrix();
            let x = Transform { rotation: r, translation: p };
            let a = AxisRotation::<f64, K> { cos: theta.cos(), sin: theta.sin(), translation: p };
            // the same products less those with exact zeros and ones: equal to a few roundings
            let (m1, m2) = (a.motion_to_child(&m), x.motion_to_child(&m));
            assert!((m1.angular - m2.angular).norm() + (m1.linear - m2.linear).norm() < 1e-14, "axis {axis}");
            let (f1, f2) = (a.force_to_parent(&f), x.force_to_parent(&f));
            assert!((f1.angular - f2.angular).norm() + (f1.linear - f2.linear).norm() < 1e-14, "axis {axis}");
            let (i1, i2) = (a.inertia_to_parent(&i), x.inertia_to_parent(&i));
            assert!((i1.rotational - i2.rotational).norm() + (i1.first_moment - i2.first_moment).norm() < 1e-14);
        }
        check::<0>(p, m, f, i);
        check::<1>(p, m, f, i);
        check::<2>(p, m, f, i);
    }

    #[test]
    fn kinetic_energy_of_a_point_mass() {
        // ½ vᵀ I v = ½ m |v_c|² for a point mass at c, v_c = v + ω × c
        let c = Vector3::new(0.3, -0.1, 0.2);
        let i = Inertia::from_com(2.0, c, Matrix3::zeros());
        let v = Motion { angular: Vector3::new(0.0, 0.0, 1.5), linear: Vector3::new(0.2, 0.0, 0.0) };
        let vc = v.linear + v.angular.cross(&c);
        let e: f64 = 0.5 * v.dot(&i.times(&v));
        assert!((e - vc.norm_squared()).abs() < 1e-15);
    }
}
