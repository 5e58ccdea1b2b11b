//! The center-articulated vehicle's reduced M̄ and C̄ (seed 001, eq 27) in closed form: equal to
//! the numeric Lagrange route at random states, and with the paper's wheel term exactly the
//! appendix's simulate.m forms.

mod common;

use common::tool_available;
use modyn::dynamics::vehicle::eom;
use modyn::input::builtin;
use modyn::model::{Vehicle, WheelEnergy};
use modyn::samples::SplitMix64;
use modyn::symbolic::{Expr, Language, Rational, Var, VehicleEquations, derive_vehicle, emit};
use nalgebra::{SVector, Vector2};

/// The closed forms and the numeric route (dual numbers, a 4 × 4 solve) each take ~100 rounded
/// flops on O(1) numbers; 1/D stays below 1/(0.05 (L1 + L2)) at the states used, so 1e-12
/// relative to the matrix's largest entry is a rounding-level bound, and a wrong term is O(1).
const TOL: f64 = 1e-12;

fn vehicles() -> Vec<Vehicle> {
    let paper = builtin::articulated_inspection();
    let mut unequal = paper.clone();
    (unequal.base.joint_to_axle_m, unequal.trailer.joint_to_axle_m) = (0.31, 0.22);
    (unequal.base.yaw_inertia_kg_m2, unequal.base.mass_kg, unequal.wheels.radius_m) = (0.02, 3.7, 0.06);
    vec![
        paper.clone(),
        paper.with_wheel_energy(WheelEnergy::Appendix),
        unequal.clone(),
        unequal.with_wheel_energy(WheelEnergy::Appendix),
    ]
}

fn matrix(eq: &VehicleEquations, num: &[Vec<Expr>], den: &Expr, eta: &[f64; 2], eta_dot: &[f64; 2]) -> [[f64; 2]; 2] {
    let d = eq.eval(den, eta, eta_dot);
    std::array::from_fn(|i| std::array::from_fn(|j| eq.eval(&num[i][j], eta, eta_dot) / d))
}

#[test]
fn closed_forms_equal_the_numeric_route_at_random_states() {
    for v in vehicles() {
        let eq = derive_vehicle(&v).unwrap();
        let mut rng = SplitMix64(3);
        let mut checked = 0;
        while checked < 25 {
            let theta = 3.1 * rng.sym();
            let (psi, phi_b, eta_dot) = (3.0 * rng.sym(), 3.0 * rng.sym(), [2.0 * rng.sym(), 2.0 * rng.sym()]);
            if v.singularity_distance_m(theta).abs() < 0.05 * (v.l1() + v.l2()) {
                continue;
            }
            checked += 1;
            let q = SVector::from([0.4 * rng.sym(), 0.4 * rng.sym(), psi, theta, phi_b, 0.0]);
            let e = eom(&v, &q, &Vector2::from(eta_dot)).unwrap();
            let eta = [phi_b, theta];
            let m = matrix(&eq, &eq.mass, &eq.mass_denominator, &eta, &eta_dot);
            let c = matrix(&eq, &eq.coriolis, &eq.coriolis_denominator, &eta, &eta_dot);
            let m_scale = e.reduced_mass_matrix.abs().max();
            let c_scale = e.reduced_coriolis_matrix.abs().max().max(m_scale * eta_dot[0].abs().max(eta_dot[1].abs()));
            for i in 0..2 {
                for j in 0..2 {
                    let (mn, cn) = (e.reduced_mass_matrix[(i, j)], e.reduced_coriolis_matrix[(i, j)]);
                    assert!((m[i][j] - mn).abs() <= TOL * m_scale, "{}: M̄[{i}][{j}] {} vs {mn}", v.name, m[i][j]);
                    assert!((c[i][j] - cn).abs() <= TOL * c_scale, "{}: C̄[{i}][{j}] {} vs {cn}", v.name, c[i][j]);
                }
            }
        }
    }
}

fn p(eq: &VehicleEquations, name: &str) -> Expr {
    Expr::var(Var::param(eq.symbols.param(name).unwrap()))
}

#[test]
fn the_denominator_is_the_singularity_of_eq_23() {
    // Δ = det A_d = −r (L2 + L1 cos θ), exactly, for general L1, L2
    let eq = derive_vehicle(&vehicles()[2]).unwrap();
    let d = p(&eq, "L2").add(&p(&eq, "L1").mul(&Expr::var(Var::cos(1))));
    assert_eq!(eq.constraint_determinant, p(&eq, "r").mul(&d).neg());
    // M̄ = N / (r² D²) and, one D cancelled by exact division, C̄ = H / (r² D³) (the forms
    // BodySpeeds uses), for general L1, L2
    let r2 = p(&eq, "r").mul(&p(&eq, "r"));
    assert_eq!(eq.mass_denominator, r2.mul(&d).mul(&d));
    assert_eq!(eq.coriolis_denominator, r2.mul(&d).mul(&d).mul(&d));
    assert_eq!((eq.mass_denominator_form, eq.coriolis_denominator_form), (Some((2, 2)), Some((2, 3))));
}

#[test]
fn papers_wheel_term_gives_the_simulate_m_closed_forms_exactly() {
    // simulate.m (lines 103-106), L1 = L2 = 0.28, r = 0.05, m = 4.5, I = 0.012, m_w = 0.12:
    //   M11 = (4917 c + 4932) / (9800 (c + 1)),  M12 = (4932 s + 4917 c s) / (3500 (c + 1)²),
    //   M22 = −(4917 c² − 4932) / (625 (c + 1)²).
    // The model's numbers substituted as the decimals the file writes, exactly; then
    // N_ij / den = P / Q  ⇔  N_ij Q = P den, compared structurally in canonical form.
    let v = builtin::articulated_inspection().with_wheel_energy(WheelEnergy::Appendix);
    let eq = derive_vehicle(&v).unwrap();
    let values: Vec<Option<Rational>> = eq.symbols.params.iter().map(|p| Rational::from_decimal(p.value)).collect();
    assert!(values.iter().all(Option::is_some));
    let exact = |e: &Expr| e.substitute_exact(&values);
    let (s, c) = (Expr::var(Var::sin(1)), Expr::var(Var::cos(1)));
    let int = Expr::int;
    let c1 = c.add(&int(1));
    let closed = [
        [
            (c.mul(&int(4917)).add(&int(4932)), int(9800).mul(&c1)),
            (s.mul(&int(4932)).add(&c.mul(&s).mul(&int(4917))), int(3500).mul(&c1).mul(&c1)),
        ],
        [
            (s.mul(&int(4932)).add(&c.mul(&s).mul(&int(4917))), int(3500).mul(&c1).mul(&c1)),
            (c.mul(&c).mul(&int(4917)).sub(&int(4932)).neg(), int(625).mul(&c1).mul(&c1)),
        ],
    ];
    let den = exact(&eq.mass_denominator);
    for (i, row) in closed.iter().enumerate() {
        for (j, (num, q)) in row.iter().enumerate() {
            assert_eq!(exact(&eq.mass[i][j]).mul(q), num.mul(&den), "M̄[{i}][{j}]");
        }
    }
}

#[test]
fn emitted_python_is_in_the_reduced_coordinates() {
    let eq = derive_vehicle(&builtin::articulated_inspection()).unwrap();
    let text = emit(&eq.code(true), Language::Python).unwrap();
    for f in ["def mass_matrix(q):", "def coriolis_matrix(q, qd):", "def gravity(q):"] {
        assert!(text.contains(f), "{f}\n{text}");
    }
    assert!(text.contains("q[0] = phi_b [rad], q[1] = theta [rad]"), "{text}");
    if !tool_available("python3") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("vehicle_eom.py"), &text).unwrap();
    let v = builtin::articulated_inspection();
    let (theta, eta_dot) = (0.7, [1.3, -0.6]);
    let driver = format!(
        "import vehicle_eom as e\nfor x in [v for r in e.mass_matrix([0.2, {theta:?}]) for v in r] + [v for r in \
         e.coriolis_matrix([0.2, {theta:?}], [{:?}, {:?}]) for v in r] + e.gravity([0.2, {theta:?}]):\n    print(repr(float(x)))\n",
        eta_dot[0], eta_dot[1]
    );
    let out = std::process::Command::new("python3").arg("-c").arg(&driver).current_dir(dir.path()).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let got: Vec<f64> = String::from_utf8(out.stdout).unwrap().split_whitespace().map(|x| x.parse().unwrap()).collect();
    let e = eom(&v, &SVector::from([0.0, 0.0, 0.0, theta, 0.2, 0.0]), &Vector2::from(eta_dot)).unwrap();
    let scale = e.reduced_mass_matrix.abs().max();
    // C̄'s entries are M̄-sized times a rate: its scale is that of M̄ times max |η̇| = 1.3 /s
    let c_scale = e.reduced_coriolis_matrix.abs().max().max(1.3 * scale);
    for (k, (i, j)) in [(0, 0), (0, 1), (1, 0), (1, 1)].into_iter().enumerate() {
        assert!((got[k] - e.reduced_mass_matrix[(i, j)]).abs() <= TOL * scale);
        assert!((got[4 + k] - e.reduced_coriolis_matrix[(i, j)]).abs() <= TOL * c_scale);
    }
    assert_eq!(&got[8..], &[0.0, 0.0]);
}

/// Runs `cmd`, panicking with its stderr on failure; `None` if the program is not on PATH.
fn output(cmd: &mut std::process::Command) -> Option<String> {
    let out = cmd.output().ok()?;
    assert!(out.status.success(), "{cmd:?}: {}", String::from_utf8_lossy(&out.stderr));
    Some(String::from_utf8(out.stdout).unwrap())
}

#[test]
fn emitted_rust_c_and_matlab_run_and_equal_the_numeric_route() {
    // an unequal vehicle with the paper's wheel term: every parameter matters
    let v = vehicles().remove(3);
    let eq = derive_vehicle(&v).unwrap();
    let (theta, phi_b, eta_dot) = (-1.1, 0.4, [0.9, 1.7]);
    let e = eom(&v, &SVector::from([0.0, 0.0, 0.3, theta, phi_b, 0.0]), &Vector2::from(eta_dot)).unwrap();
    let m_scale = e.reduced_mass_matrix.abs().max();
    // C̄ ~ M̄ times a rate, max |η̇| = 1.7 /s
    let c_scale = e.reduced_coriolis_matrix.abs().max().max(1.7 * m_scale);
    let check = |what: &str, printed: &str| {
        let got: Vec<f64> = printed.split_whitespace().map(|x| x.parse().unwrap()).collect();
        assert_eq!(got.len(), 10, "{what}: {printed}");
        for (k, (i, j)) in [(0, 0), (0, 1), (1, 0), (1, 1)].into_iter().enumerate() {
            assert!((got[k] - e.reduced_mass_matrix[(i, j)]).abs() <= TOL * m_scale, "{what}: M̄");
            assert!((got[4 + k] - e.reduced_coriolis_matrix[(i, j)]).abs() <= TOL * c_scale, "{what}: C̄");
        }
        assert_eq!(&got[8..], &[0.0, 0.0], "{what}: g");
    };
    let dir = tempfile::tempdir().unwrap();
    let (q, qd) = (format!("[{phi_b:?}, {theta:?}]"), format!("[{:?}, {:?}]", eta_dot[0], eta_dot[1]));
    let rust = format!(
        "#[allow(dead_code)]\nmod eom {{\n{}}}\nfn main() {{\n    let p = eom::Params::default();\n    for x in \
         eom::mass_matrix(&{q}, &p).as_flattened().iter().chain(eom::coriolis_matrix(&{q}, &{qd}, \
         &p).as_flattened()).chain(&eom::gravity(&{q}, &p)) {{ println!(\"{{x:?}}\"); }}\n}}\n",
        emit(&eq.code(false), Language::Rust).unwrap()
    );
    std::fs::write(dir.path().join("v.rs"), rust).unwrap();
    let exe = dir.path().join("v_rs");
    if tool_available("rustc") {
        let compiled = output(
            std::process::Command::new("rustc")
                .args(["--edition", "2021", "-o"])
                .arg(&exe)
                .arg(dir.path().join("v.rs")),
        );
        assert!(compiled.is_some(), "rustc failed on the generated Rust");
        check("rust", &output(&mut std::process::Command::new(&exe)).unwrap());
    }
    let (qc, qdc) = (q.replace('[', "{").replace(']', "}"), qd.replace('[', "{").replace(']', "}"));
    let c = format!(
        "{}#include <stdio.h>\nint main(void) {{\n    const double q[2] = {qc}, qd[2] = {qdc};\n    double m[2][2], c[2][2], \
         g[2];\n    mass_matrix(q, m); coriolis_matrix(q, qd, c); gravity(q, g);\n    for (int i = 0; i < 4; ++i) \
         printf(\"%.17g\\n\", m[i / 2][i % 2]);\n    for (int i = 0; i < 4; ++i) printf(\"%.17g\\n\", c[i / 2][i % \
         2]);\n    printf(\"%.17g\\n%.17g\\n\", g[0], g[1]);\n    return 0;\n}}\n",
        emit(&eq.code(true), Language::C).unwrap()
    );
    std::fs::write(dir.path().join("v.c"), c).unwrap();
    let exe = dir.path().join("v_c");
    if tool_available("cc") {
        let out = std::process::Command::new("cc")
            .args(["-std=c99", "-Wall", "-Werror", "-o"])
            .arg(&exe)
            .arg(dir.path().join("v.c"))
            .arg("-lm")
            .output()
            .unwrap();
        assert!(out.status.success(), "cc: {}", String::from_utf8_lossy(&out.stderr));
        check("c (numeric params)", &output(&mut std::process::Command::new(&exe)).unwrap());
    }
    // MATLAB in GNU Octave, with the parameters passed explicitly (the defaults are the model's)
    let matlab = emit(&eq.code(false), Language::Matlab).unwrap();
    let name = &matlab["function [M, C, G] = ".len()..matlab.find('(').unwrap()];
    std::fs::write(dir.path().join(format!("{name}.m")), &matlab).unwrap();
    let params: Vec<String> = eq.symbols.params.iter().map(|p| format!("'{}', {:?}", p.name, p.value)).collect();
    let driver = format!(
        "p = struct({}); [M, C, G] = {name}({qm}, {qdm}, p); printf('%.17g\\n', M', C', G);",
        params.join(", "),
        qm = q.clone() + "'",
        qdm = qd.clone() + "'"
    );
    if tool_available("octave-cli") {
        let printed = output(
            std::process::Command::new("octave-cli")
                .args(["--no-gui", "--quiet", "--norc", "--eval", &driver])
                .current_dir(dir.path()),
        );
        check("matlab (octave, parameters passed)", &printed.expect("octave-cli ran the generated MATLAB"));
    }
}
