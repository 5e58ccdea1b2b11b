//! Six-dimensional spatial algebra (Featherstone, *Rigid Body Dynamics Algorithms*, 2008,
//! ch. 2), written with 3-vectors rather than 6 × 6 matrices, generic over the scalar
//! ([`Number`]) so that dual numbers flow through the recursive algorithms, and so that the
//! symbolic layer can trace them into straight-line code.
//!
//! Conventions: a [`Motion`] (twist) or [`Force`] (wrench) is expressed in one frame and taken
//! at that frame's origin. `parent_from_child: Transform` maps child coordinates to parent
//! coordinates, x_parent = R x_child + p. Hand-written: the Rust spatial-algebra crates are
//! tied to their simulators (rapier) or not generic over the scalar.

use nalgebra::{ClosedAddAssign, ClosedMulAssign, ClosedSubAssign, Matrix3, RealField, Vector3};
use num_traits::{One, Zero};

/// The scalar of the spatial algebra and the chain algorithms: a commutative ring with
/// constants from f64 and the sine and cosine. f64 is one, with [`crate::math::trig::sin_cos`] (the
/// joint transforms' sine and cosine inline, below one ulp like libm's); so are num-dual's dual numbers
/// (exact derivatives), and [`Sym`](crate::symbolic::trace::Sym), which records the
/// arithmetic done with it as a straight-line program for code generation. Nothing here
/// divides, takes a root or compares, so a traced run is the algorithm itself.
pub trait Number:
    nalgebra::Scalar
    + Copy
    + Zero
    + One
    + ClosedAddAssign
    + ClosedSubAssign
    + ClosedMulAssign
    + std::ops::Neg<Output = Self>
{
    /// The constant x.
    fn constant(x: f64) -> Self;
    /// (sin x, cos x), x in radians.
    fn sin_and_cos(self) -> (Self, Self);
}

impl Number for f64 {
    #[inline]
    fn constant(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn sin_and_cos(self) -> (f64, f64) {
        crate::math::trig::sin_cos(self)
    }
}

/// num-dual's scalar dual numbers (first and second derivatives), through their `RealField`
/// implementations.
macro_rules! dual_numbers {
    ($($dual:ident),*) => {$(
        impl<T> Number for num_dual::$dual<T>
        where
            num_dual::$dual<T>: RealField + Copy,
        {
            #[inline]
            fn constant(x: f64) -> Self {
                nalgebra::convert(x)
            }
            #[inline]
            fn sin_and_cos(self) -> (Self, Self) {
                nalgebra::ComplexField::sin_cos(self)
            }
        }
    )*};
}
dual_numbers!(Dual, Dual2, HyperDual);

/// A spatial motion vector (ω, v): angular velocity and the velocity of the frame's origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion<T: Number> {
    /// Angular part ω [rad/s] (or rad/s² for accelerations).
    pub angular: Vector3<T>,
    /// Linear part v [m/s] (or m/s²), at the frame's origin.
    pub linear: Vector3<T>,
}

/// A spatial force vector (n, f): moment about the frame's origin and force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Force<T: Number> {
    /// Moment n about the origin [N·m].
    pub angular: Vector3<T>,
    /// Force f [N].
    pub linear: Vector3<T>,
}

/// A rigid transform: x_parent = rotation · x_child + translation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform<T: Number> {
    /// Rotation matrix R (parent from child).
    pub rotation: Matrix3<T>,
    /// Position p of the child's origin in the parent [m].
    pub translation: Vector3<T>,
}

/// Spatial inertia about a frame's origin: mass m, first moment h = m c, rotational inertia
/// I_o about the origin (= I_c + m (|c|² 1 − c cᵀ)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia<T: Number> {
    /// Mass [kg].
    pub mass: T,
    /// First moment m c [kg·m].
    pub first_moment: Vector3<T>,
    /// Rotational inertia about the origin [kg·m²].
    pub rotational: Matrix3<T>,
}

impl<T: Number> Motion<T> {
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

impl<T: Number> std::ops::Add for Motion<T> {
    type Output = Motion<T>;
    #[inline]
    fn add(self, o: Motion<T>) -> Motion<T> {
        Motion { angular: self.angular + o.angular, linear: self.linear + o.linear }
    }
}

impl<T: Number> Force<T> {
    /// The zero force.
    pub fn zero() -> Self {
        Force { angular: Vector3::zeros(), linear: Vector3::zeros() }
    }
}

impl<T: Number> std::ops::Add for Force<T> {
    type Output = Force<T>;
    #[inline]
    fn add(self, o: Force<T>) -> Force<T> {
        Force { angular: self.angular + o.angular, linear: self.linear + o.linear }
    }
}

impl<T: Number> std::ops::AddAssign for Force<T> {
    #[inline]
    fn add_assign(&mut self, o: Force<T>) {
        self.angular += o.angular;
        self.linear += o.linear;
    }
}

impl<T: Number> Transform<T> {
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

    /// A child-frame inertia in parent coordinates: m, h' = R h + m p and
    /// I' = R I Rᵀ + 2 (h'·p) 1 − p h'ᵀ − h' pᵀ + m (|p|² 1 − p pᵀ)
    /// (the parallel-axis theorem, written with the first moment so that nothing is divided).
    ///
    /// R I Rᵀ is formed on its upper triangle only (I is symmetric), then moved to the parent's
    /// origin by [`Inertia::shifted`].
    pub fn inertia_to_parent(&self, i: &Inertia<T>) -> Inertia<T> {
        let r = &self.rotation;
        let a = r * i.rotational; // R I; then (R I Rᵀ)_jk = Σ_l a_jl r_kl
        let rir = |j: usize, k: usize| a[(j, 0)] * r[(k, 0)] + a[(j, 1)] * r[(k, 1)] + a[(j, 2)] * r[(k, 2)];
        let (xy, xz, yz) = (rir(0, 1), rir(0, 2), rir(1, 2));
        let rotated = Inertia {
            mass: i.mass,
            first_moment: r * i.first_moment,
            rotational: Matrix3::new(rir(0, 0), xy, xz, xy, rir(1, 1), yz, xz, yz, rir(2, 2)),
        };
        rotated.shifted(&self.translation)
    }
}

/// A transform whose rotation turns about coordinate axis K (0 = x, 1 = y, 2 = z) only,
/// x_parent = R_K x_child + p: what a rotation joint about ±x, ±y or ±z with an unrotated frame
/// gives. The same maps as [`Transform`]'s with R's zeros and ones left out of the arithmetic;
/// R's entries are read from the transform, so the results are the general maps' to the bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisRotation<T: Number, const K: usize> {
    /// R_ii = R_jj, the cosine (i, j, K cyclic).
    cos: T,
    /// R_ji = −R_ij, the sine.
    sin: T,
    /// p [m].
    translation: Vector3<T>,
}

impl<T: Number, const K: usize> AxisRotation<T, K> {
    /// The plane turned: (i, j) with (i, j, K) cyclic.
    const I: usize = (K + 1) % 3;
    const J: usize = (K + 2) % 3;

    /// `x` read as a rotation about axis K (its other entries are taken to be R's zeros and ones).
    #[inline]
    pub fn of(x: &Transform<T>) -> Self {
        AxisRotation {
            cos: x.rotation[(Self::I, Self::I)],
            sin: x.rotation[(Self::J, Self::I)],
            translation: x.translation,
        }
    }

    /// R v.
    #[inline]
    fn rotate(&self, v: &Vector3<T>) -> Vector3<T> {
        let (i, j, (c, s)) = (Self::I, Self::J, (self.cos, self.sin));
        let mut out = *v;
        out[i] = c * v[i] - s * v[j];
        out[j] = s * v[i] + c * v[j];
        out
    }

    /// A child-frame force in parent coordinates: (R n + p × R f, R f).
    #[inline]
    pub fn force_to_parent(&self, f: &Force<T>) -> Force<T> {
        let lin = self.rotate(&f.linear);
        Force { angular: self.rotate(&f.angular) + self.translation.cross(&lin), linear: lin }
    }

    /// A child-frame inertia in parent coordinates: R I Rᵀ (rows i and j, then columns i and
    /// j, turned), R h, then [`Inertia::shifted`] by p.
    pub fn inertia_to_parent(&self, inertia: &Inertia<T>) -> Inertia<T> {
        let (i, j, (c, s)) = (Self::I, Self::J, (self.cos, self.sin));
        let mut r = inertia.rotational;
        for col in 0..3 {
            let (x, y) = (r[(i, col)], r[(j, col)]);
            r[(i, col)] = c * x - s * y;
            r[(j, col)] = s * x + c * y;
        }
        for row in 0..3 {
            let (x, y) = (r[(row, i)], r[(row, j)]);
            r[(row, i)] = c * x - s * y;
            r[(row, j)] = s * x + c * y;
        }
        let rotated = Inertia { mass: inertia.mass, first_moment: self.rotate(&inertia.first_moment), rotational: r };
        rotated.shifted(&self.translation)
    }
}

/// m (|c|² 1 − c cᵀ): the inertia of a point mass m at c about the origin.
#[inline]
fn point_mass_inertia<T: Number>(m: T, c: &Vector3<T>) -> Matrix3<T> {
    (Matrix3::identity() * c.dot(c) - c * c.transpose()) * m
}

impl<T: Number> Inertia<T> {
    /// The same body seen from an origin at −p (its axes unchanged), i.e. a child inertia in
    /// the parent's coordinates when the child frame is only translated by p: m, h' = h + m p
    /// and, with u = h + (m/2) p, I' = I + 2 (u·p) 1 − (p uᵀ + u pᵀ), a symmetric matrix.
    #[inline]
    pub fn shifted(&self, p: &Vector3<T>) -> Inertia<T> {
        let (m, h) = (self.mass, &self.first_moment);
        let u = h + p * (m * T::constant(0.5));
        let diagonal = u.dot(p) * T::constant(2.0);
        let entry = |j: usize, k: usize| self.rotational[(j, k)] - (p[j] * u[k] + u[j] * p[k]);
        let (xx, yy, zz) = (entry(0, 0) + diagonal, entry(1, 1) + diagonal, entry(2, 2) + diagonal);
        let (xy, xz, yz) = (entry(0, 1), entry(0, 2), entry(1, 2));
        Inertia { mass: m, first_moment: h + p * m, rotational: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz) }
    }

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

impl<T: Number> std::ops::AddAssign for Inertia<T> {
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

    /// The rotation of a joint about ±e_k with an unrotated frame, built as the chain builds it
    /// (Rodrigues: 1 + sin q [a]× + (1 − cos q) [a]×²).
    fn about_axis(k: usize, sign: f64, q: f64) -> Transform<f64> {
        let mut a = Vector3::zeros();
        a[k] = sign;
        let m = a.cross_matrix();
        let (s, c) = q.sin_cos();
        Transform {
            rotation: Matrix3::identity() + m * s + m * m * (1.0 - c),
            translation: Vector3::new(0.2, -0.4, 0.9),
        }
    }

    fn body() -> Inertia<f64> {
        Inertia::from_com(
            2.5,
            Vector3::new(0.1, 0.05, -0.2),
            Matrix3::new(0.3, 0.01, 0.0, 0.01, 0.2, 0.02, 0.0, 0.02, 0.25),
        )
    }

    /// The shortcuts CRBA takes for axis rotations and pure translations give the general maps'
    /// numbers to the bit (`==`), for every axis, both signs, and angles in every quadrant.
    #[test]
    fn axis_rotation_and_shift_equal_the_general_maps_to_the_bit() {
        let f = Force { angular: Vector3::new(-1.0, 0.4, 2.0), linear: Vector3::new(0.3, 0.2, -0.9) };
        for q in [0.3, -1.2, 2.5, -3.0] {
            for sign in [1.0, -1.0] {
                let check = |x: &Transform<f64>, force: Force<f64>, inertia: Inertia<f64>| {
                    assert_eq!(force, x.force_to_parent(&f));
                    assert_eq!(inertia, x.inertia_to_parent(&body()));
                };
                let x = about_axis(0, sign, q);
                let r = AxisRotation::<f64, 0>::of(&x);
                check(&x, r.force_to_parent(&f), r.inertia_to_parent(&body()));
                let x = about_axis(1, sign, q);
                let r = AxisRotation::<f64, 1>::of(&x);
                check(&x, r.force_to_parent(&f), r.inertia_to_parent(&body()));
                let x = about_axis(2, sign, q);
                let r = AxisRotation::<f64, 2>::of(&x);
                check(&x, r.force_to_parent(&f), r.inertia_to_parent(&body()));
            }
        }
        let x = Transform { rotation: Matrix3::identity(), translation: Vector3::new(0.2, -0.4, 0.9) };
        assert_eq!(body().shifted(&x.translation), x.inertia_to_parent(&body()));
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
