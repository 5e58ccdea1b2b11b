//! Seed 001's equations of motion (eqs 1-27): the Lagrange route against closed forms, the
//! constraints, and the fast body-speed route.

use modyn::dynamics::lagrange::{mass_matrix, mass_matrix_rate};
use modyn::dynamics::vehicle::{
    self, PHI_B, PHI_T, PSI, THETA, constraint_jacobian, constraint_jacobian_rate, constraint_matrix, eom,
};
use modyn::input::builtin;
use modyn::model::{ConstraintRate, Vehicle, WheelEnergy};
use nalgebra::{Matrix2, SMatrix, SVector, Vector2};

/// Rounding-level agreement of two routes through ~100 flops on O(1) numbers.
const TOL_EXACT: f64 = 1e-12;
/// Central finite difference with step h = 1e-5 s: truncation ~h² |x'''| ≈ 1e-10, rounding
/// ~ε/h ≈ 1e-11; 1e-8 leaves room for the larger third derivatives near θ = ±90°.
const TOL_FD: f64 = 1e-8;
const H_FD: f64 = 1e-5;

fn paper() -> Vehicle {
    builtin::articulated_inspection()
}

fn unequal() -> Vehicle {
    let mut v = paper();
    v.base.joint_to_axle_m = 0.31;
    v.trailer.joint_to_axle_m = 0.22;
    v.base.yaw_inertia_kg_m2 = 0.02;
    v
}

/// A few states that cover both signs and large angles (θ well inside the singularity).
fn states() -> Vec<(SVector<f64, 6>, Vector2<f64>)> {
    let mut out = Vec::new();
    for (i, &theta_deg) in [0.0, 10.0, -35.0, 72.0, 120.0].iter().enumerate() {
        let psi = 0.4 - 0.9 * i as f64;
        let q = SVector::from([0.3 * i as f64, -0.2, psi, f64::to_radians(theta_deg), 1.7, -0.4]);
        out.push((q, Vector2::new(1.3 - 0.5 * i as f64, -0.8 + 0.45 * i as f64)));
    }
    out
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

fn max_rel<const R: usize, const C: usize>(a: &SMatrix<f64, R, C>, b: &SMatrix<f64, R, C>) -> f64 {
    let scale = b.abs().max().max(1e-300);
    (a - b).abs().max() / scale
}

#[test]
fn reduced_mass_matrix_equals_the_appendix_closed_forms_with_the_papers_wheel_term() {
    // simulate.m, energy loop (lines 103-106), for L1 = L2 = 0.28, r = 0.05, m_w = 0.12 ...
    let v = paper().with_wheel_energy(WheelEnergy::Appendix);
    for (q, eta_dot) in states() {
        let th = q[THETA];
        let (s, c) = th.sin_cos();
        let m11 = (4917.0 * c + 4932.0) / (9800.0 * (c + 1.0));
        let m12 = (4932.0 * s + 4917.0 * c * s) / (3500.0 * (c + 1.0).powi(2));
        let m22 = -(4917.0 * c * c - 4932.0) / (625.0 * (c + 1.0).powi(2));
        let appendix = Matrix2::new(m11, m12, m12, m22);
        let lagrange = eom(&v, &q, &eta_dot).unwrap().reduced_mass_matrix;
        assert!(max_rel(&lagrange, &appendix) < TOL_EXACT, "θ = {th}: {lagrange} vs {appendix}");
        let fast = vehicle::reduced_dynamics(&v, th, &eta_dot).mass;
        assert!(max_rel(&fast, &appendix) < TOL_EXACT, "θ = {th}: {fast} vs {appendix}");
    }
}

#[test]
fn reduced_mass_matrix_is_symmetric_positive_definite() {
    for v in [paper(), unequal(), paper().with_wheel_energy(WheelEnergy::Appendix)] {
        for (q, eta_dot) in states() {
            let m = eom(&v, &q, &eta_dot).unwrap().reduced_mass_matrix;
            assert!((m - m.transpose()).abs().max() <= 1e-15 * m.abs().max());
            assert!(m[(0, 0)] > 0.0 && m.determinant() > 0.0, "{m}");
        }
    }
}

#[test]
fn reduced_mass_rate_minus_twice_coriolis_is_skew() {
    for v in [paper(), unequal()] {
        for (q, eta_dot) in states() {
            let e = eom(&v, &q, &eta_dot).unwrap();
            let (jac, jd, m) = (e.constraint_jacobian, e.constraint_jacobian_rate, e.mass_matrix);
            // d/dt (JᵀMJ) = J̇ᵀMJ + JᵀṀJ + JᵀMJ̇, Ṁ exact by automatic differentiation
            let mdot = mass_matrix_rate(&v, &q, &e.qd);
            let mbar_dot = jd.transpose() * m * jac + jac.transpose() * mdot * jac + jac.transpose() * m * jd;
            // ... which a finite difference along the motion confirms
            let mbar_at = |h: f64| {
                let qh = q + e.qd * h;
                let jh = constraint_jacobian(&v, &qh).unwrap();
                jh.transpose() * mass_matrix(&v, &qh) * jh
            };
            let fd = (mbar_at(H_FD) - mbar_at(-H_FD)) / (2.0 * H_FD);
            assert!((fd - mbar_dot).abs().max() < TOL_FD * mbar_dot.abs().max().max(1.0), "{fd} vs {mbar_dot}");
            let n = mbar_dot - 2.0 * e.reduced_coriolis_matrix;
            assert!((n + n.transpose()).abs().max() < TOL_EXACT * n.abs().max().max(1.0), "{n}");
        }
    }
}

#[test]
fn constraint_jacobian_spans_the_null_space_of_the_constraints() {
    for v in [paper(), unequal()] {
        for (q, _) in states() {
            let a = constraint_matrix(&v, &q);
            let jac = constraint_jacobian(&v, &q).unwrap();
            assert!((a * jac).abs().max() < 1e-15, "A J = {}", a * jac);
            // rank A = 4 and rank J = 2: J's columns span all of null(A), whose dimension is 6 − 4.
            let sa = a.svd(false, false).singular_values;
            let sj = jac.svd(false, false).singular_values;
            assert!(sa.min() > 1e-6 * sa.max() && sj.min() > 1e-6 * sj.max(), "{sa} {sj}");
        }
    }
}

#[test]
fn constraint_jacobian_equals_eq_23() {
    for v in [paper(), unequal()] {
        let (l1, l2, r) = (v.l1(), v.l2(), v.wheels.radius_m);
        for (q, _) in states() {
            let (psi, th) = (q[PSI], q[THETA]);
            let d = l2 + l1 * th.cos();
            #[rustfmt::skip]
            let eq23 = SMatrix::<f64, 6, 2>::from_row_slice(&[
                r * psi.cos(), 0.0,
                r * psi.sin(), 0.0,
                -r * th.sin() / d, -l2 / d,
                0.0, 1.0,
                1.0, 0.0,
                (l1 + l2 * th.cos()) / d, l1 * l2 * th.sin() / (r * d),
            ]);
            let jac = constraint_jacobian(&v, &q).unwrap();
            assert!(max_rel(&jac, &eq23) < TOL_EXACT, "{jac} vs {eq23}");
        }
    }
}

#[test]
fn kinematics_of_eqs_10_to_12_hold() {
    for v in [paper(), unequal()] {
        let (l1, l2, r) = (v.l1(), v.l2(), v.wheels.radius_m);
        for (q, eta_dot) in states() {
            let th = q[THETA];
            let qd = constraint_jacobian(&v, &q).unwrap() * eta_dot;
            let (vb, thd) = (r * eta_dot[0], eta_dot[1]);
            let d = l2 + l1 * th.cos();
            assert!(rel(qd[PSI], -(l2 * thd + vb * th.sin()) / d) < TOL_EXACT); // eq 10
            let vt = (l1 * vb + l2 * vb * th.cos() + l1 * l2 * thd * th.sin()) / d; // eq 11
            assert!(rel(r * qd[PHI_T], vt) < TOL_EXACT);
            // eq 12 at constant θ, and v_t = v_b when L1 = L2
            let qd0 = constraint_jacobian(&v, &q).unwrap() * Vector2::new(eta_dot[0], 0.0);
            assert!(rel(r * qd0[PHI_T], vb * (l1 + l2 * th.cos()) / d) < TOL_EXACT);
            if l1 == l2 {
                assert!(rel(qd0[PHI_T], qd0[PHI_B]) < TOL_EXACT);
            }
        }
    }
}

#[test]
fn constraint_jacobian_rate_agrees_with_a_finite_difference_along_a_motion() {
    for v in [paper(), unequal()] {
        for (q, eta_dot) in states() {
            let qd = constraint_jacobian(&v, &q).unwrap() * eta_dot;
            let at = |h: f64| constraint_jacobian(&v, &(q + qd * h)).unwrap();
            let fd = (at(H_FD) - at(-H_FD)) / (2.0 * H_FD);
            let exact = constraint_jacobian_rate(&v, &q, &eta_dot).unwrap();
            assert!((fd - exact).abs().max() < TOL_FD * exact.abs().max().max(1.0), "{fd} vs {exact}");
        }
    }
}

#[test]
fn body_speed_route_equals_the_lagrange_route() {
    for v in [paper(), unequal(), unequal().with_wheel_energy(WheelEnergy::Appendix)] {
        for (q, eta_dot) in states() {
            let e = eom(&v, &q, &eta_dot).unwrap();
            let fast = vehicle::reduced_dynamics(&v, q[THETA], &eta_dot);
            assert!(max_rel(&fast.mass, &e.reduced_mass_matrix) < TOL_EXACT);
            let bias = e.reduced_coriolis_matrix * eta_dot;
            assert!((fast.bias - bias).abs().max() < TOL_EXACT * bias.abs().max().max(1.0), "{} vs {bias}", fast.bias);
            assert!(rel(fast.yaw_rate_rad_s, e.qd[PSI]) < TOL_EXACT);
            let t = 0.5 * eta_dot.dot(&(e.reduced_mass_matrix * eta_dot));
            assert!(rel(vehicle::reduced_kinetic_energy(&v, q[THETA], &eta_dot), t) < TOL_EXACT);
        }
    }
}

#[test]
fn reduced_equations_do_not_depend_on_heading_or_position() {
    let v = unequal();
    let (q, eta_dot) = states()[3];
    let e0 = eom(&v, &q, &eta_dot).unwrap();
    let mut q2 = q;
    q2[PSI] += 2.1;
    q2[0] -= 3.0;
    let e2 = eom(&v, &q2, &eta_dot).unwrap();
    assert!(max_rel(&e2.reduced_mass_matrix, &e0.reduced_mass_matrix) < TOL_EXACT);
    assert!(max_rel(&e2.reduced_coriolis_matrix, &e0.reduced_coriolis_matrix) < TOL_EXACT);
}

#[test]
fn singular_configuration_is_an_error_not_nan() {
    let v = paper();
    let q = SVector::from([0.0, 0.0, 0.0, std::f64::consts::PI, 0.0, 0.0]);
    let err = constraint_jacobian(&v, &q).unwrap_err();
    assert!((err.theta_deg - 180.0).abs() < 1e-9, "{err}");
}

/// Errata E001-4: the appendix's J̇ (lines 80-87) has zero first two rows, but d/dt (r cos ψ_b)
/// = −r sin ψ_b ψ̇_b ≠ 0. With those rows dropped, C̄ η̇ is wrong whenever the robot turns.
#[test]
fn appendix_jdot_without_its_first_two_rows_gives_other_velocity_terms() {
    let v = paper().with_wheel_energy(WheelEnergy::Appendix);
    let (q, eta_dot) = states()[1];
    let e = eom(&v, &q, &eta_dot).unwrap();
    let mut jd = e.constraint_jacobian_rate;
    jd.fixed_rows_mut::<2>(0).fill(0.0);
    let coriolis = modyn::dynamics::lagrange::coriolis_matrix(&v, &q, &e.qd);
    let appendix =
        modyn::dynamics::constraint::reduced_coriolis_matrix(&e.mass_matrix, &coriolis, &e.constraint_jacobian, &jd);
    let diff = (appendix - e.reduced_coriolis_matrix) * eta_dot;
    let right = e.reduced_coriolis_matrix * eta_dot;
    assert!(diff.abs().max() > 1e-3 * right.abs().max(), "{diff}");
}

mod random {
    use super::*;
    use proptest::prelude::*;

    /// A vehicle with random geometry and inertias, either wheel term, either J̇.
    fn vehicle() -> impl Strategy<Value = Vehicle> {
        (
            0.05..1.0f64,
            0.05..1.0f64,
            0.01..0.2f64,
            0.1..50.0f64,
            0.1..50.0f64,
            0.0..1.0f64,
            0.0..1.0f64,
            0.0..0.1f64,
            any::<bool>(),
            any::<bool>(),
        )
            .prop_map(|(l1, l2, r, mb, mt, ib, it, iw, appendix, printed_rate)| {
                let mut v = paper();
                (v.base.joint_to_axle_m, v.trailer.joint_to_axle_m, v.wheels.radius_m) = (l1, l2, r);
                (v.base.mass_kg, v.trailer.mass_kg) = (mb, mt);
                (v.base.yaw_inertia_kg_m2, v.trailer.yaw_inertia_kg_m2, v.wheels.axle_inertia_kg_m2) = (ib, it, iw);
                v.with_wheel_energy(if appendix { WheelEnergy::Appendix } else { WheelEnergy::Inertia })
                    .with_constraint_rate(if printed_rate { ConstraintRate::Appendix } else { ConstraintRate::Exact })
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        /// The simulator's route and the Lagrange route agree on any vehicle at any regular state
        /// (|L2 + L1 cos θ| ≥ 0.05 (L1 + L2), so that 1/D stays below ~20/(L1 + L2)).
        #[test]
        fn body_speed_route_equals_the_lagrange_route_on_random_vehicles(
            v in vehicle(),
            theta in -3.1..3.1f64,
            psi in -3.2..3.2f64,
            eta_dot in (-5.0..5.0f64, -5.0..5.0f64),
        ) {
            prop_assume!(v.singularity_distance_m(theta).abs() >= 0.05 * (v.l1() + v.l2()));
            let q = SVector::from([0.1, -0.3, psi, theta, 0.0, 0.0]);
            let eta_dot = Vector2::new(eta_dot.0, eta_dot.1);
            let e = eom(&v, &q, &eta_dot).unwrap();
            let fast = vehicle::reduced_dynamics(&v, theta, &eta_dot);
            // 1/D up to 20/(L1+L2) amplifies rounding: 1e-10 relative to the largest entry
            prop_assert!(max_rel(&fast.mass, &e.reduced_mass_matrix) < 1e-10);
            let bias = e.reduced_coriolis_matrix * eta_dot;
            prop_assert!((fast.bias - bias).abs().max() < 1e-10 * bias.abs().max().max(fast.mass.abs().max()));
            let m = e.reduced_mass_matrix;
            prop_assert!(m[(0, 0)] > 0.0 && m.determinant() > 0.0);
        }
    }
}
