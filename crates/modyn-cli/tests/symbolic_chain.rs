//! The symbolic layer against the numeric engine and the textbooks: for every shipped chain
//! model, the closed forms evaluated at pseudo-random states equal RNEA, CRBA, the Coriolis
//! matrix, the gravity vector and both energies; for the pendulum and the planar two-link arm the
//! closed forms come out exactly as the textbooks write them (structural equality of canonical
//! forms, not numbers).

use modyn::dynamics::chain::{Workspace, coriolis_matrix, crba, gravity, kinetic_energy, potential_energy, rnea};
use modyn::input::model::load;
use modyn::model::ChainModel;
use modyn::model::{Chain, JointKind, Model};
use modyn::samples::SplitMix64;
use modyn::symbolic::{ChainEquations, Expr, Rational, SymbolicError, Var, derive_chain, derive_chain_within};

/// The closed forms and the recursions each take a few hundred rounded flops on O(1) numbers, so
/// they agree to ~1e-15 relative; 1e-12 relative to the largest entry of the quantity leaves
/// three orders of magnitude for the longer chains' accumulated rounding while still catching
/// any wrong term (a missing term is O(1) relative).
const TOL: f64 = 1e-12;

fn chain_models() -> Vec<Chain> {
    let mut paths: Vec<_> = std::fs::read_dir(concat!(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."), "/models"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    paths
        .iter()
        .filter_map(|p| match load(p).unwrap().0 {
            Model::Chain(c) => Some(c),
            Model::Vehicle(_) => None,
        })
        .collect()
}

/// Every chain model with its derived equations, derived once for all tests (the six-module
/// example, whose rotated placements become independent constants, takes seconds in a debug build).
fn derived() -> &'static [(Chain, ChainEquations)] {
    static ALL: std::sync::OnceLock<Vec<(Chain, ChainEquations)>> = std::sync::OnceLock::new();
    ALL.get_or_init(|| {
        chain_models()
            .into_iter()
            .map(|c| {
                let eq = derive_chain_within(&c, usize::MAX).unwrap();
                (c, eq)
            })
            .collect()
    })
}

fn model(name: &str) -> Chain {
    chain_models().into_iter().find(|c| c.name == name).unwrap()
}

fn close(what: &str, model: &str, got: &[f64], expect: &[f64], scale: f64) {
    let scale = expect.iter().fold(scale, |a, x| a.max(x.abs()));
    for (k, (g, e)) in got.iter().zip(expect).enumerate() {
        assert!((g - e).abs() <= TOL * scale, "{model}: {what}[{k}] symbolic {g} vs numeric {e} (scale {scale})");
    }
}

#[test]
fn symbolic_equals_numeric_for_every_chain_model() {
    assert!(derived().len() >= 6, "expected the shipped chain models, found {}", derived().len());
    for (chain, eq) in derived() {
        let n = chain.dof();
        let model = ChainModel::compile(chain);
        let mut ws = Workspace::new(&model);
        let mut cw = Workspace::new(&model);
        let mut rng = SplitMix64(7);
        // the weight of the whole chain times 1 m: the scale of V, which can cross 0
        let weight_m = chain.total_mass_kg() * chain.gravity_m_s2.norm();
        for _ in 0..10 {
            let q: Vec<f64> = chain
                .modules
                .iter()
                .map(|m| if m.kind == JointKind::Rotation { 3.0 * rng.sym() } else { 0.5 * rng.sym() })
                .collect();
            let qd: Vec<f64> = (0..n).map(|_| 2.0 * rng.sym()).collect();
            let qdd: Vec<f64> = (0..n).map(|_| 5.0 * rng.sym()).collect();
            let ev = |e: &Expr| eq.eval(e, &q, &qd, &qdd);
            let flat = |m: &[Vec<Expr>]| m.iter().flatten().map(ev).collect::<Vec<f64>>();
            let name = &chain.name;
            close(
                "tau",
                name,
                &eq.tau.iter().map(ev).collect::<Vec<_>>(),
                rnea(&model, &mut ws, &q, &qd, &qdd).as_slice(),
                0.0,
            );
            // nalgebra is column-major, M and C symmetric / compared transposed accordingly
            let m_num: Vec<f64> = crba(&model, &mut ws, &q).transpose().as_slice().to_vec();
            close("M", name, &flat(&eq.mass), &m_num, 0.0);
            let c_num: Vec<f64> = coriolis_matrix(&model, &mut cw, &q, &qd).transpose().as_slice().to_vec();
            let c_scale =
                m_num.iter().fold(0.0f64, |a, x| a.max(x.abs())) * qd.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            close("C", name, &flat(&eq.coriolis), &c_num, c_scale);
            close(
                "g",
                name,
                &eq.gravity.iter().map(ev).collect::<Vec<_>>(),
                gravity(&model, &mut ws, &q).as_slice(),
                weight_m,
            );
            close("T", name, &[ev(&eq.kinetic_energy)], &[kinetic_energy(&model, &mut ws, &q, &qd)], 0.0);
            close("V", name, &[ev(&eq.potential_energy)], &[potential_energy(&model, &q)], weight_m);
        }
    }
}

#[test]
fn mass_matrix_rate_is_c_plus_c_transpose_exactly() {
    // Ṁ = C + Cᵀ holds for the Christoffel C identically, so structurally in canonical form
    for (chain, eq) in derived() {
        for i in 0..chain.dof() {
            for j in 0..chain.dof() {
                let rate = eq.mass[i][j].time_derivative().unwrap();
                assert_eq!(rate, eq.coriolis[i][j].add(&eq.coriolis[j][i]), "{}: Ṁ[{i}][{j}]", chain.name);
            }
        }
    }
}

#[test]
fn lagrange_route_gives_the_same_tau_exactly() {
    // τ = d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q, by the algebra's own d/dt: structurally the derived τ
    for name in ["trttr", "planar-2link", "trttr-demining"] {
        let eq = derive_chain(&model(name)).unwrap();
        for i in 0..eq.dof() {
            let dtdqd = eq.kinetic_energy.diff(Var::qd(i)).time_derivative().unwrap();
            let lagrange = dtdqd.sub(&eq.kinetic_energy.diff_q(i)).add(&eq.potential_energy.diff_q(i));
            assert_eq!(lagrange, eq.tau[i], "{name}: equation {i}");
        }
    }
}

fn p(eq: &ChainEquations, name: &str) -> Expr {
    Expr::var(Var::param(eq.symbols.param(name).unwrap_or_else(|| panic!("no parameter {name}"))))
}

fn sum(terms: &[Expr]) -> Expr {
    terms.iter().fold(Expr::zero(), |a, t| a.add(t))
}

fn prod(factors: &[&Expr]) -> Expr {
    factors.iter().fold(Expr::int(1), |a, f| a.mul(f))
}

#[test]
fn pendulum_closed_form_exactly() {
    // models/pendulum.toml: M = I_zz + m l², g(q) = −m g l_c sin q (l_c = lc_q_y = −0.5 m, gravity −y)
    let eq = derive_chain(&model("pendulum")).unwrap();
    let (m, l, izz, g) = (p(&eq, "m_q"), p(&eq, "lc_q_y"), p(&eq, "I_q_zz"), p(&eq, "g"));
    let s = Expr::var(Var::sin(0));
    let mass = izz.add(&prod(&[&m, &l, &l]));
    let grav = prod(&[&m, &g, &l, &s]).neg();
    assert_eq!(eq.mass[0][0], mass);
    assert_eq!(eq.gravity[0], grav);
    assert!(eq.coriolis[0][0].is_zero());
    assert_eq!(eq.tau[0], mass.mul(&Expr::var(Var::qdd(0))).add(&grav));
}

#[test]
fn planar_two_link_textbook_closed_forms_exactly() {
    // Spong, Hutchinson & Vidyasagar, Robot Modeling and Control (2006), section 7.4.1, in the
    // model's names: l1 = l_q2_x, l_ci = lc_qi_x, I_i = I_qi_zz; gravity −y.
    let eq = derive_chain(&model("planar-2link")).unwrap();
    let (m1, m2) = (p(&eq, "m_q1"), p(&eq, "m_q2"));
    let (l1, lc1, lc2) = (p(&eq, "l_q2_x"), p(&eq, "lc_q1_x"), p(&eq, "lc_q2_x"));
    let (i1, i2, g) = (p(&eq, "I_q1_zz"), p(&eq, "I_q2_zz"), p(&eq, "g"));
    let (s1, c1, s2, c2) =
        (Expr::var(Var::sin(0)), Expr::var(Var::cos(0)), Expr::var(Var::sin(1)), Expr::var(Var::cos(1)));
    let two = Expr::int(2);
    // M11 = I1 + I2 + m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos q2)
    let m11 = sum(&[
        i1.clone(),
        i2.clone(),
        prod(&[&m1, &lc1, &lc1]),
        m2.mul(&sum(&[prod(&[&l1, &l1]), prod(&[&lc2, &lc2]), prod(&[&two, &l1, &lc2, &c2])])),
    ]);
    // M12 = I2 + m2 (lc2² + l1 lc2 cos q2),  M22 = I2 + m2 lc2²
    let m12 = i2.add(&m2.mul(&prod(&[&lc2, &lc2]).add(&prod(&[&l1, &lc2, &c2]))));
    let m22 = i2.add(&prod(&[&m2, &lc2, &lc2]));
    assert_eq!(eq.mass[0][0], m11);
    assert_eq!(eq.mass[0][1], m12);
    assert_eq!(eq.mass[1][0], m12);
    assert_eq!(eq.mass[1][1], m22);
    // h = −m2 l1 lc2 sin q2: C = [[h q̇2, h (q̇1 + q̇2)], [−h q̇1, 0]]
    let h = prod(&[&m2, &l1, &lc2, &s2]).neg();
    let (qd1, qd2) = (Expr::var(Var::qd(0)), Expr::var(Var::qd(1)));
    assert_eq!(eq.coriolis[0][0], h.mul(&qd2));
    assert_eq!(eq.coriolis[0][1], h.mul(&qd1.add(&qd2)));
    assert_eq!(eq.coriolis[1][0], h.mul(&qd1).neg());
    assert!(eq.coriolis[1][1].is_zero());
    // g1 = (m1 lc1 + m2 l1) g cos q1 + m2 lc2 g cos(q1 + q2),  g2 = m2 lc2 g cos(q1 + q2)
    let cos12 = c1.mul(&c2).sub(&s1.mul(&s2));
    let g2 = prod(&[&m2, &lc2, &g, &cos12]);
    let g1 = prod(&[&m1, &lc1]).add(&prod(&[&m2, &l1])).mul(&g).mul(&c1).add(&g2);
    assert_eq!(eq.gravity[0], g1);
    assert_eq!(eq.gravity[1], g2);
    // T = ½ q̇ᵀ M q̇, exactly
    let qd = [qd1, qd2];
    let quad = sum(&(0..2)
        .flat_map(|i| (0..2).map(move |j| (i, j)))
        .map(|(i, j)| prod(&[&qd[i], &eq.mass[i][j], &qd[j]]))
        .collect::<Vec<_>>());
    assert_eq!(eq.kinetic_energy, quad.scale(Rational::new(1, 2)));
}

#[test]
fn a_chain_whose_names_collide_is_an_error_not_a_panic() {
    let mut chain = model("planar-2link");
    chain.modules[1].name = chain.modules[0].name.clone();
    assert_eq!(derive_chain(&chain), Err(SymbolicError::DuplicateName("I_q1_xx".into())));
}

#[test]
fn cli_prints_the_grouped_equations() {
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_modyn"))
            .args(args)
            .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
            .output()
            .unwrap()
    };
    let out = run(&["eom", "models/planar-2link.toml", "--symbolic"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    // q2's equation: the textbook M22 = I2 + m2 lc2², h q̇1² with h = m2 l1 lc2 sin q2
    assert!(text.contains("  + (m_q2 lc_q2_x^2 + I_q2_zz) q2_ddot\n"), "{text}");
    assert!(text.contains("+ m_q2 lc_q2_x l_q2_x sin(q2) q1_dot^2    # velocity"), "{text}");
    assert!(text.contains("= tau_q2"), "{text}");
    let out = run(&["eom", "models/planar-2link.toml", "--symbolic", "--numeric-params"]);
    // M22 = 0.08 + 1.5 · 0.4² = 0.32 kg·m²
    assert!(String::from_utf8(out.stdout).unwrap().contains("+ 0.32 q2_ddot"));
    let out = run(&["eom", "models/pendulum.toml", "--symbolic", "--latex"]);
    let latex = String::from_utf8(out.stdout).unwrap();
    assert!(latex.starts_with("\\begin{align*}"), "{latex}");
    // the papers' order, terms = τ, and the accent on the letter, not on its subscript
    assert!(latex.contains("\\right) \\ddot{q} \\\\\n"), "{latex}");
    assert!(latex.contains(" = \\tau_{q}\n") && !latex.contains("&= \\tau"), "{latex}");
    let out = run(&["eom", "models/planar-2link.toml", "--symbolic", "--latex"]);
    let latex = String::from_utf8(out.stdout).unwrap();
    assert!(latex.contains("\\dot{q}_{1}") && !latex.contains("\\dot{q_{1}}"), "{latex}");
    // the vehicle's reduced forms, as (numerator) / (denominator)
    let out = run(&["eom", "models/articulated-inspection.toml", "--symbolic"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("M_bar[theta][theta] = (") && text.contains(") / (r^2 (L1 cos(theta) + L2)^2)"), "{text}");
    // a model that does not load is a user error (exit 1), not a crash
    let out = run(&["eom", "models/no-such-model.toml", "--symbolic"]);
    assert_eq!(out.status.code(), Some(1));
}
