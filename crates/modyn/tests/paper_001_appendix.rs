//! Seed 001's model as its appendix prints it: the J̇ of the derivation listing (lines 80-87,
//! `constraint_rate = "appendix"`) beside the exact one, the Christoffel terms the listing leaves
//! as symbols, and what the four cases of section 4 do with each (docs/errata.md, E001-4, E001-8,
//! section 4.4).

use modyn::dynamics::constraint::reduced_coriolis_matrix;
use modyn::dynamics::lagrange::{coriolis_matrix, mass_matrix};
use modyn::dynamics::vehicle::{
    PHI_B, PHI_T, PSI, THETA, X, Y, appendix_constraint_jacobian_rate, constraint_jacobian, constraint_jacobian_rate,
    eom, reduced_dynamics,
};
use modyn::input::builtin;
use modyn::model::{ConstraintRate, Vehicle, WheelEnergy};
use modyn::sim::integrator::Tolerances;
use modyn::sim::run::Run;
use modyn::sim::scenario::Scenario;
use modyn::sim::vehicle::simulate;
use nalgebra::{SMatrix, SVector, Vector2};

/// Rounding-level agreement through ~100 flops on O(1) numbers.
const TOL_EXACT: f64 = 1e-12;
/// Tolerances of the energy audits (as the report's).
const TIGHT: Tolerances = Tolerances { rtol: 1e-10, atol: 1e-12 };

/// The paper's model: the appendix's wheel term (E001-1), with the exact or the printed J̇.
fn paper(rate: ConstraintRate) -> Vehicle {
    builtin::articulated_inspection().with_wheel_energy(WheelEnergy::Appendix).with_constraint_rate(rate)
}

fn unequal(v: Vehicle) -> Vehicle {
    let mut v = v;
    (v.base.joint_to_axle_m, v.trailer.joint_to_axle_m, v.base.yaw_inertia_kg_m2) = (0.31, 0.22, 0.02);
    v
}

/// A deterministic stream of numbers in [lo, hi) (64-bit LCG, Knuth's constants).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Random regular states (|L2 + L1 cos θ| ≥ 0.1 (L1 + L2)): pose q and rates η̇.
fn states(v: &Vehicle, n: usize) -> Vec<(SVector<f64, 6>, Vector2<f64>)> {
    let mut g = Lcg(17);
    let mut out = Vec::new();
    while out.len() < n {
        let q = SVector::<f64, 6>::from_fn(|_, _| g.next(-3.1, 3.1));
        let eta_dot = Vector2::new(g.next(-3.0, 3.0), g.next(-3.0, 3.0));
        if v.singularity_distance_m(q[THETA]).abs() >= 0.1 * (v.l1() + v.l2()) {
            out.push((q, eta_dot));
        }
    }
    out
}

fn max_abs<const R: usize, const C: usize>(a: &SMatrix<f64, R, C>) -> f64 {
    a.abs().max()
}

/// The listing's J̇ (lines 80-87) is the exact J̇ with its first two rows zeroed: rows 3-6 agree
/// to rounding, and the exact rows 1-2 are r ψ̇_b (−sin ψ_b, cos ψ_b) in the φ̇_b column, 0 in
/// the θ̇ column (E001-4).
#[test]
fn appendix_jdot_is_the_exact_jdot_without_its_first_two_rows() {
    for v in [paper(ConstraintRate::Exact), unequal(paper(ConstraintRate::Exact))] {
        let r = v.wheels.radius_m;
        for (q, eta_dot) in states(&v, 200) {
            let exact = constraint_jacobian_rate(&v, &q, &eta_dot).unwrap();
            let printed = appendix_constraint_jacobian_rate(&v, q[THETA], eta_dot[1]);
            let scale = max_abs(&exact).max(1.0);
            for row in [PSI, THETA, PHI_B, PHI_T] {
                for col in 0..2 {
                    assert!(
                        (exact[(row, col)] - printed[(row, col)]).abs() < TOL_EXACT * scale,
                        "{exact} vs {printed}"
                    );
                }
            }
            assert_eq!(printed.fixed_rows::<2>(0).abs().max(), 0.0);
            let psi_dot = (constraint_jacobian(&v, &q).unwrap() * eta_dot)[PSI];
            let (s, c) = q[PSI].sin_cos();
            let missing = [-r * s * psi_dot * eta_dot[0], r * c * psi_dot * eta_dot[0]];
            for (row, m) in [X, Y].into_iter().zip(missing) {
                assert!((exact[(row, 0)] * eta_dot[0] - m).abs() < TOL_EXACT * scale);
                assert!(exact[(row, 1)].abs() < TOL_EXACT * scale);
            }
        }
    }
}

/// E001-4: the listing forms C(q, q̇) with the Christoffel symbols (lines 45-66) over all six
/// rates, substitutes only ψ̇_b (lines 92-93), and `dynamics.m` then evaluates C̄ as a function
/// of (φ_b, θ, φ̇_b, θ̇) alone (`matlabFunction(..., 'Vars', allVars)`, dynamics.m lines 20-22).
/// That is consistent: the terms in ẋ_b, ẏ_b, φ̇_b and φ̇_t cancel identically, symbol by
/// symbol. M depends on ψ_b and θ only, and M's x_b and y_b columns are gradients
/// (m ∂(position)/∂q), so c_ijk = ½ (∂_k M_ij + ∂_j M_ik − ∂_i M_jk) vanishes whenever k is
/// x_b, y_b, φ_b or φ_t. Checked at 200 random states for both wheel terms and unequal lengths:
/// C(q, e_k) = 0 to 1e-12; the listing's C̄ with random, unconstrained ẋ_b, ẏ_b, φ̇_t is the
/// same as with the constrained ones, and it does not depend on x_b, y_b or ψ_b.
#[test]
fn christoffel_terms_in_the_rates_left_as_symbols_cancel_identically() {
    let mut g = Lcg(4242);
    for base in [paper(ConstraintRate::Appendix), builtin::articulated_inspection()] {
        let v = unequal(base.clone());
        for v in [base, v] {
            let v = v.with_constraint_rate(ConstraintRate::Appendix);
            for (q, eta_dot) in states(&v, 200) {
                let m = mass_matrix(&v, &q);
                for k in [X, Y, PHI_B, PHI_T] {
                    let e_k = SVector::<f64, 6>::from_fn(|i, _| if i == k { 1.0 } else { 0.0 });
                    let c = coriolis_matrix(&v, &q, &e_k);
                    assert!(max_abs(&c) < TOL_EXACT * max_abs(&m), "rate {k}: {c}");
                }
                // the listing: ψ̇_b from eq 10, θ̇ and φ̇_b given, the other rates free symbols
                let jac = constraint_jacobian(&v, &q).unwrap();
                let mut qd = jac * eta_dot;
                (qd[X], qd[Y], qd[PHI_T]) = (g.next(-5.0, 5.0), g.next(-5.0, 5.0), g.next(-50.0, 50.0));
                let jd = appendix_constraint_jacobian_rate(&v, q[THETA], eta_dot[1]);
                let listing = reduced_coriolis_matrix(&m, &coriolis_matrix(&v, &q, &qd), &jac, &jd);
                let constrained = eom(&v, &q, &eta_dot).unwrap().reduced_coriolis_matrix;
                let scale = max_abs(&constrained).max(1e-3);
                assert!(max_abs(&(listing - constrained)) < TOL_EXACT * scale, "{listing} vs {constrained}");
                let mut moved = q;
                (moved[X], moved[Y], moved[PSI]) = (g.next(-9.0, 9.0), g.next(-9.0, 9.0), g.next(-3.2, 3.2));
                let elsewhere = eom(&v, &moved, &eta_dot).unwrap().reduced_coriolis_matrix;
                assert!(max_abs(&(elsewhere - constrained)) < TOL_EXACT * scale, "{elsewhere} vs {constrained}");
            }
        }
    }
}

/// The simulator's closed form with `constraint_rate = "appendix"` is the listing's
/// C̄ = JᵀMJ̇ + JᵀCJ (lines 88-91) through the Lagrange route, to rounding; and it differs from
/// the exact C̄ by JᵀM ΔJ̇ = m_t r ψ̇_b φ̇_b (r sin θ (L1 + L2 cos θ), L1 L2 sin² θ) / D in the
/// φ̇_b column (derived in `BodySpeeds::dynamics`).
#[test]
fn simulator_uses_the_listings_velocity_terms() {
    for v in [paper(ConstraintRate::Appendix), unequal(paper(ConstraintRate::Appendix))] {
        let exact = v.with_constraint_rate(ConstraintRate::Exact);
        let (l1, l2, r, mt) = (v.l1(), v.l2(), v.wheels.radius_m, v.trailer.mass_kg);
        for (q, eta_dot) in states(&v, 200) {
            let listing = eom(&v, &q, &eta_dot).unwrap().reduced_coriolis_matrix * eta_dot;
            let fast = reduced_dynamics(&v, q[THETA], &eta_dot);
            let scale = listing.abs().max().max(fast.mass.abs().max());
            assert!((fast.bias - listing).abs().max() < 1e-11 * scale, "{} vs {listing}", fast.bias);
            let right = eom(&exact, &q, &eta_dot).unwrap().reduced_coriolis_matrix * eta_dot;
            let (s, c) = q[THETA].sin_cos();
            let d = l2 + l1 * c;
            let k = mt * r * fast.yaw_rate_rad_s * eta_dot[0] * s / d;
            let dropped = Vector2::new(k * r * (l1 + l2 * c), k * l1 * l2 * s);
            assert!((right - listing - dropped).abs().max() < 1e-11 * scale);
        }
    }
}

fn case(n: usize, v: &Vehicle, tolerances: Option<Tolerances>) -> Scenario {
    let s = builtin::case(n, v);
    Scenario { tolerances: tolerances.unwrap_or(s.tolerances), ..s }
}

fn run(v: &Vehicle, s: &Scenario) -> Run {
    simulate(v, s, Some(0.01)).unwrap()
}

fn at(run: &Run, t: f64) -> usize {
    run.t_s.iter().position(|&x| x >= t - 1e-9).unwrap()
}

/// Case 1 (free response, φ̇_b(0) = 1 rad/s, θ(0) = 10°, no torque, no damping). Exact J̇: the
/// robot drives a steady circle and E stays at its initial 0.251253 J to 1e-12 relative.
/// Printed J̇: with θ̇ = 0 the listing's JᵀMJ̇ vanishes, so JᵀCJ η̇ is no longer balanced and
/// brakes the wheel: dE/dt(0) = −m_t r³ sin² θ₀ φ̇₀³ (L1 + L2 cos θ₀) / D² = −3.052e-5 W
/// (checked on the run's first 0.01 s, to 1 %), which alone would take 0.12 % of E per 10 s.
/// The same term moves θ (9.42° at 10 s, 7.69° at 20 s). modyn's E falls by 0.113 % over the
/// 10 s the paper plots (`xlim([0 10])`, simulate.m line 121) and by 0.194 % over the 20 s it
/// simulates: the ≈ 0.2 % the brief reads off Figure 4.3 (which the text calls "constant").
/// Bands: ±0.005 percentage points (at the case's rtol 1e-6 and at 1e-10 the figures agree
/// to 4 digits; the band absorbs only a change of integrator).
#[test]
fn case1_energy_drifts_with_the_printed_jdot_and_is_conserved_with_the_exact_one() {
    let exact = paper(ConstraintRate::Exact);
    let printed = paper(ConstraintRate::Appendix);
    for tol in [None, Some(TIGHT)] {
        let s = case(1, &exact, tol);
        for v in [&exact, &builtin::articulated_inspection()] {
            let r = run(v, &s);
            let e = &r.kinetic_energy_j;
            let drift = e.iter().map(|x| (x - e[0]).abs()).fold(0.0, f64::max) / e[0];
            assert!(drift < 1e-12, "{drift:e}");
        }
        let r = run(&printed, &s);
        let e = &r.kinetic_energy_j;
        assert!((e[0] - 0.251253).abs() < 1e-6, "{}", e[0]);
        let (th0, u0) = (10f64.to_radians(), 1.0f64);
        let (l1, l2, rad, mt) = (printed.l1(), printed.l2(), printed.wheels.radius_m, printed.trailer.mass_kg);
        let d = l2 + l1 * th0.cos();
        let power = -mt * rad.powi(3) * th0.sin().powi(2) * u0.powi(3) * (l1 + l2 * th0.cos()) / (d * d);
        assert!((power + 3.052e-5).abs() < 1e-8, "{power:e}");
        let slope = (e[1] - e[0]) / (r.t_s[1] - r.t_s[0]);
        assert!((slope / power - 1.0).abs() < 0.01, "{slope:e} vs {power:e}");
        let rel = |t: f64| e[at(&r, t)] / e[0] - 1.0;
        assert!((rel(10.0) + 0.00113).abs() < 0.00005, "{}", rel(10.0));
        assert!((rel(20.0) + 0.00194).abs() < 0.00005, "{}", rel(20.0));
        let theta = r.column("theta_rad");
        let deg = |t: f64| theta[at(&r, t)].to_degrees();
        assert!((deg(10.0) - 9.42).abs() < 0.01 && (deg(20.0) - 7.69).abs() < 0.01, "{} {}", deg(10.0), deg(20.0));
    }
}

/// Case 2 (1 N·m on the wheels from rest at θ = 10°) and case 4 (1 N·m and 0.1 N·m, b_θ = 0.2)
/// with the paper's wheel term, exact against printed J̇, at the report's tolerances (each
/// case's own: rtol 1e-6) and at rtol 1e-10; the figures below hold at both.
/// Case 2: θ swings at ±10° to the end with the exact J̇; with the printed one the swing decays
/// to ±6.52° over the last 2 s, and the phase drifts: θ(20 s) = 9.96° (exact)
/// against −3.19° (printed); φ̇_b(20 s) 39.78 vs 39.52 rad/s; ψ_b(20 s) 0.51° vs 4.80°; the
/// end point moves by 0.044 m. The printed J̇ loses energy: E(20 s) = 394.10 J while
/// E(0) + W = 396.83 J (exact: 398.01 J, equal to E(0) + W).
/// Case 4: θ(20 s) 4.0908° vs 4.0591°; φ̇_b 39.80 vs 39.69 rad/s; the end point moves by
/// 0.079 m ((5.176, −14.049) m vs (5.255, −14.050) m); E(20 s) 398.01 vs 395.89 J, with the
/// printed run's E(0) + W = 397.48 J.
#[test]
fn case2_and_case4_differ_with_the_printed_jdot() {
    let exact = paper(ConstraintRate::Exact);
    let printed = paper(ConstraintRate::Appendix);
    let near = |got: f64, want: f64, tol: f64| assert!((got - want).abs() < tol, "{got} vs {want}");
    for tol in [None, Some(TIGHT)] {
        let (e2, p2) = (run(&exact, &case(2, &exact, tol)), run(&printed, &case(2, &printed, tol)));
        let max_deg = |r: &Run| r.column("theta_rad").iter().fold(0f64, |m, t| m.max(t.abs())).to_degrees();
        let end = |r: &Run, c: usize| r.row(r.len() - 1)[c];
        let e_end = |r: &Run| *r.kinetic_energy_j.last().unwrap();
        let budget = |r: &Run| r.kinetic_energy_j[0] + r.input_work_j.last().unwrap();
        assert!(max_deg(&e2) < 10.0 + 1e-4 && max_deg(&p2) < 10.0 + 1e-4);
        let late_swing = |r: &Run| {
            let th = r.column("theta_rad");
            (at(r, 18.0)..r.len()).fold(0f64, |m, k| m.max(th[k].abs())).to_degrees()
        };
        assert!(late_swing(&e2) > 9.99, "{}", late_swing(&e2));
        near(late_swing(&p2), 6.52, 0.05);
        near(end(&e2, 1).to_degrees(), 9.962, 0.002);
        near(end(&p2, 1).to_degrees(), -3.19, 0.02);
        near(end(&e2, 2), 39.777, 0.001);
        near(end(&p2, 2), 39.517, 0.001);
        near(end(&e2, 6).to_degrees(), 0.51, 0.02);
        near(end(&p2, 6).to_degrees(), 4.80, 0.02);
        near((end(&e2, 4) - end(&p2, 4)).hypot(end(&e2, 5) - end(&p2, 5)), 0.044, 0.002);
        near(e_end(&e2), 398.01, 0.01);
        near(budget(&e2), 398.01, 0.01);
        near(e_end(&p2), 394.10, 0.01);
        near(budget(&p2), 396.83, 0.01);

        let (e4, p4) = (run(&exact, &case(4, &exact, tol)), run(&printed, &case(4, &printed, tol)));
        near(end(&e4, 1).to_degrees(), 4.0908, 1e-4);
        near(end(&p4, 1).to_degrees(), 4.0591, 1e-4);
        near(end(&e4, 2), 39.801, 0.001);
        near(end(&p4, 2), 39.695, 0.001);
        near((end(&e4, 4) - end(&p4, 4)).hypot(end(&e4, 5) - end(&p4, 5)), 0.079, 0.002);
        near(e_end(&e4), 398.01, 0.01);
        near(e_end(&p4), 395.89, 0.01);
        near(budget(&p4), 397.48, 0.01);
    }
}

/// E001-8: case 2 starts at rest (η̇ = 0) and has no potential energy, so there is no initial
/// articulation energy: the wheel torque drives the joint through M̄₁₂. At rest the velocity
/// terms vanish and θ̈(0) = −M̄₁₂ τ / det M̄ with M̄₁₂(10°) = 0.12310 kg·m² (simulate.m line 104:
/// (4932 s + 4917 c s) / (3500 (c + 1)²)), so θ̈(0) = −6.7755 rad/s²; M̄₁₂ ∝ sin θ, and from
/// θ(0) = 0 the joint stays at 0 for the whole 20 s under the same torque.
#[test]
fn case2_oscillation_is_driven_by_the_wheel_torque_through_m12() {
    let v = paper(ConstraintRate::Exact);
    let th = 10f64.to_radians();
    let d = reduced_dynamics(&v, th, &Vector2::zeros());
    assert_eq!(d.bias, Vector2::zeros());
    let (s, c) = th.sin_cos();
    let m12 = (4932.0 * s + 4917.0 * c * s) / (3500.0 * (c + 1.0).powi(2));
    assert!((d.mass[(0, 1)] - m12).abs() < 1e-12 && (m12 - 0.12310).abs() < 1e-5, "{m12}");
    let theta_ddot = d.mass.lu().solve(&Vector2::new(1.0, 0.0)).unwrap()[1];
    assert!((theta_ddot + d.mass[(0, 1)] / d.mass.determinant()).abs() < 1e-12);
    assert!((theta_ddot + 6.7755).abs() < 1e-4, "{theta_ddot}");
    let r = run(&v, &case(2, &v, None));
    let e = &r.kinetic_energy_j;
    assert_eq!(e[0], 0.0);
    let mut s0 = case(2, &v, None);
    s0.initial.theta_rad = 0.0;
    let r0 = run(&v, &s0);
    assert!(r0.column("theta_rad").iter().all(|t| *t == 0.0));
    assert!(r.column("theta_rad").iter().any(|t| t.to_degrees() < -9.9));
}

/// Section 4.4 (case 4): with the scenario's b_φ = 0 (the text adds damping at the joint only,
/// E001-7), θ falls from 10° (undershooting to 3.757°) and settles at 4.0908° within about 1 s:
/// the same to 1e-4° at 10 s and 20 s. Only with the commented wheel damping b_φ = 0.05
/// (dynamics.m line 32) does θ increase gradually, as the text says ("the gradual increase in
/// the articulation angle"): 4.45° at 1 s, 6.57° at 5 s, 10.63° at 10 s, 26.50° at 20 s,
/// rising every 1 s step after the first. The printed J̇ (b_φ = 0) does not give a rise either:
/// θ(20 s) = 4.0591° < θ(2 s).
#[test]
fn case4_theta_settles_without_wheel_damping_and_rises_only_with_it() {
    let v = paper(ConstraintRate::Exact);
    let deg = |r: &Run, t: f64| r.column("theta_rad")[at(r, t)].to_degrees();
    let r = run(&v, &case(4, &v, Some(TIGHT)));
    for t in [2.0, 10.0, 20.0] {
        assert!((deg(&r, t) - 4.0908).abs() < 1e-4, "{t}: {}", deg(&r, t));
    }
    let min = r.column("theta_rad").iter().fold(f64::INFINITY, |m, &t| m.min(t)).to_degrees();
    assert!((min - 3.757).abs() < 1e-3, "{min}");
    // the printed J̇ does not make θ rise either: it ends 0.03° lower
    let printed = paper(ConstraintRate::Appendix);
    let r = run(&printed, &case(4, &printed, Some(TIGHT)));
    assert!(
        deg(&r, 20.0) < deg(&r, 2.0) && (deg(&r, 20.0) - 4.0591).abs() < 1e-4,
        "{} {}",
        deg(&r, 2.0),
        deg(&r, 20.0)
    );
    let mut s = case(4, &v, Some(TIGHT));
    s.inputs.wheel_damping_nms = 0.05;
    let r = run(&v, &s);
    for (t, want) in [(1.0, 4.45), (5.0, 6.57), (10.0, 10.63), (20.0, 26.50)] {
        assert!((deg(&r, t) - want).abs() < 0.01, "{t}: {}", deg(&r, t));
    }
    for k in 1..20 {
        assert!(deg(&r, k as f64 + 1.0) > deg(&r, k as f64));
    }
}

/// The model key `constraint_rate`: absent is "exact"; "appendix" selects the printed J̇; any
/// other value is refused with the file, line, key and the accepted values.
#[test]
fn constraint_rate_key_is_parsed_and_checked() {
    use modyn::input::{SourceFile, builtin::ARTICULATED_INSPECTION, model::parse};
    use modyn::model::Model;
    let with = |line: &str| ARTICULATED_INSPECTION.replacen("wheel_energy = \"inertia\"", line, 1);
    let rate = |text: &str| match parse(&SourceFile::from_text("m.toml", text)).unwrap().0 {
        Model::Vehicle(v) => v.constraint_rate,
        _ => unreachable!(),
    };
    assert_eq!(rate(ARTICULATED_INSPECTION), ConstraintRate::Exact);
    assert_eq!(rate(&with("wheel_energy = \"inertia\"\nconstraint_rate = \"exact\"")), ConstraintRate::Exact);
    assert_eq!(rate(&with("wheel_energy = \"inertia\"\nconstraint_rate = \"appendix\"")), ConstraintRate::Appendix);
    let text = with("wheel_energy = \"inertia\"\nconstraint_rate = \"printed\"");
    let err = parse(&SourceFile::from_text("m.toml", &text)).unwrap_err();
    let line = text.lines().position(|l| l.starts_with("constraint_rate")).unwrap() + 1;
    assert_eq!(err.location.line, line, "{err}");
    let shown = err.to_string();
    for needle in ["m.toml", "constraint_rate", "printed", "exact", "appendix"] {
        assert!(shown.contains(needle), "`{needle}` missing from {shown}");
    }
}

/// E001-15: eq 15 and the listing (line 29) have one wheel term per module. The appendix's M11
/// (simulate.m line 103) at θ = 0 is 0.5025 kg·m² = (m_b + m_t) r² + 2 (2 m_w): one wheel per
/// module; four per module (the robot's eight omniwheels) would give (m_b + m_t) r² + 8 (2 m_w)
/// = 1.9425 kg·m². modyn's per-wheel term with I_w = 0.01 kg·m²: M̄₁₁(0) = 0.1025 kg·m² with
/// four wheels per module, 0.0425 kg·m² with one.
#[test]
fn eq15_counts_one_wheel_per_module() {
    let v = paper(ConstraintRate::Exact);
    let (m, r, mw) = (v.base.mass_kg + v.trailer.mass_kg, v.wheels.radius_m, v.wheels.mass_kg);
    let m11 = (4917.0 + 4932.0) / (9800.0 * 2.0);
    let printed = reduced_dynamics(&v, 0.0, &Vector2::zeros()).mass[(0, 0)];
    assert!((printed - m11).abs() < 1e-12 && (m11 - 0.5025).abs() < 1e-12);
    assert!((m11 - (m * r * r + 2.0 * 2.0 * mw)).abs() < 1e-12);
    assert!((m * r * r + 8.0 * 2.0 * mw - 1.9425).abs() < 1e-12);
    let mut per_wheel = builtin::articulated_inspection();
    assert_eq!(per_wheel.wheels.count_per_module, 4);
    let m11_of = |v: &Vehicle| reduced_dynamics(v, 0.0, &Vector2::zeros()).mass[(0, 0)];
    assert!((m11_of(&per_wheel) - 0.1025).abs() < 1e-12, "{}", m11_of(&per_wheel));
    per_wheel.wheels.count_per_module = 1;
    assert!((m11_of(&per_wheel) - 0.0425).abs() < 1e-12, "{}", m11_of(&per_wheel));
}
