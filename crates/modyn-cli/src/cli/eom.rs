//! `modyn eom MODEL --at NAME=VALUE,... [--format text|json]` and
//! `modyn eom MODEL --symbolic [--latex] [--numeric-params]`.

use std::path::Path;

use anyhow::Context;
use nalgebra::{DMatrix, DVector, SVector, Vector2};

use super::{TextOrJson, UserError};
use modyn::dynamics::chain::{
    self as dchain, Workspace, coriolis_matrix, crba, kinetic_energy, potential_energy, rnea,
};
use modyn::dynamics::vehicle::{COORDINATES, PHI_B, PSI, REDUCED_COORDINATES, THETA, X, Y, eom};
use modyn::model::ChainModel;
use modyn::model::{Chain, JointKind, Model, Vehicle};
use modyn::report::table::{json_matrix, text_matrix};
use modyn::symbolic;

/// Names `--at` accepts for the vehicle, and where each goes: (name, index in q, or rate of η).
const VEHICLE_NAMES: [&str; 7] = ["x_b", "y_b", "psi_b", "theta", "phi_b", "phi_b_dot", "theta_dot"];

/// Parses `a=1,b=2` into pairs, checking names against `allowed`.
pub(crate) fn parse_assignments(text: &str, allowed: &[&str]) -> Result<Vec<(String, f64)>, UserError> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (name, value) =
            part.split_once('=').ok_or_else(|| UserError(format!("--at: `{part}` is not NAME=VALUE")))?;
        let name = name.trim();
        if !allowed.contains(&name) {
            return Err(UserError(format!(
                "--at: unknown coordinate `{name}`; expected one of {}",
                allowed.join(", ")
            )));
        }
        let value: f64 = value
            .trim()
            .parse()
            .map_err(|_| UserError(format!("--at: `{name}` = `{}` is not a number", value.trim())))?;
        if !value.is_finite() {
            return Err(UserError(format!("--at: `{name}` = {value}: expected a finite number")));
        }
        if out.iter().any(|(n, _)| n == name) {
            return Err(UserError(format!("--at: `{name}` is given twice")));
        }
        out.push((name.to_string(), value));
    }
    Ok(out)
}

pub fn run(model_path: &Path, at: &str, format: TextOrJson) -> anyhow::Result<()> {
    match super::load_model(model_path)? {
        Model::Vehicle(v) => vehicle(&v, at, format),
        Model::Chain(c) => chain(&c, at, format),
    }
}

/// A note for when some joint axis or frame rotation of `chain` has entries other than 0 and
/// ±1: each such entry is an independent symbol, the orthogonality of the rotations is not
/// used, and the closed forms grow combinatorially (the six-module example: about 18 s and
/// 160 MB of text).
fn closed_forms_growth_note(chain: &Chain) -> anyhow::Result<Option<String>> {
    let symbols = symbolic::chain_symbols(chain).with_context(|| format!("naming the numbers of `{}`", chain.name))?;
    let general: Vec<&str> = symbols
        .symbols
        .params
        .iter()
        .filter(|p| p.kind == symbolic::ParamKind::Constant)
        .map(|p| p.name.as_str())
        .collect();
    Ok(general.first().map(|first| {
        format!(
            "note: `{}` has {} axis or frame-rotation entries other than 0 and ±1 ({first}, …); each is an \
             independent symbol, so its closed forms are long and slow to derive. `modyn eom MODEL --emit LANG` \
             writes compact code for any chain.",
            chain.name,
            general.len()
        )
    }))
}

/// `eom --symbolic`: the chain's equations of motion in closed form, as text or LaTeX.
pub fn run_symbolic(
    model_path: &Path,
    at: &str,
    format: TextOrJson,
    latex: bool,
    numeric_params: bool,
) -> anyhow::Result<()> {
    if !at.is_empty() {
        return Err(UserError("--symbolic prints the equations for every state; drop --at".into()).into());
    }
    if format == TextOrJson::Json {
        return Err(UserError("--symbolic prints text (or LaTeX with --latex); drop --format json".into()).into());
    }
    let notation = if latex { symbolic::Notation::Latex } else { symbolic::Notation::Text };
    match super::load_model(model_path)? {
        Model::Chain(chain) => {
            if let Some(note) = closed_forms_growth_note(&chain)? {
                eprintln!("{note}");
            }
            let eq = symbolic::derive_chain(&chain)
                .with_context(|| format!("deriving the equations of `{}`", chain.name))?;
            super::emit(&symbolic::format_equations(&eq, notation, numeric_params))
        }
        Model::Vehicle(v) => {
            let eq = symbolic::derive_vehicle(&v).with_context(|| format!("deriving the equations of `{}`", v.name))?;
            super::emit(&symbolic::format_vehicle(&eq, notation, numeric_params))
        }
    }
}

/// `eom --emit LANG`: code evaluating M, C and g (a chain's recursions traced, the vehicle's
/// closed forms).
pub fn run_emit(
    model_path: &Path,
    format: TextOrJson,
    lang: super::EmitLanguage,
    numeric_params: bool,
) -> anyhow::Result<()> {
    if format == TextOrJson::Json {
        return Err(UserError("--emit writes source code; drop --format json".into()).into());
    }
    let lang = match lang {
        super::EmitLanguage::Rust => symbolic::Language::Rust,
        super::EmitLanguage::C => symbolic::Language::C,
        super::EmitLanguage::Python => symbolic::Language::Python,
        super::EmitLanguage::Matlab => symbolic::Language::Matlab,
    };
    let text = match super::load_model(model_path)? {
        Model::Chain(chain) => {
            let code = symbolic::chain_code(&chain, numeric_params)
                .with_context(|| format!("tracing the equations of `{}`", chain.name))?;
            symbolic::emit(&code, lang)
        }
        Model::Vehicle(v) => {
            let eq = symbolic::derive_vehicle(&v).with_context(|| format!("deriving the equations of `{}`", v.name))?;
            symbolic::emit(&eq.code(numeric_params), lang)
        }
    }
    .map_err(|e| UserError(e.to_string()))?;
    super::emit(&text)
}

/// `eom` for a serial chain: M, C, g, b = C q̇ + g and τ = M q̈ + b at the state.
fn chain(c: &Chain, at: &str, format: TextOrJson) -> anyhow::Result<()> {
    let names = c.coordinate_names();
    let allowed: Vec<String> =
        names.iter().flat_map(|n| [n.to_string(), format!("{n}_dot"), format!("{n}_ddot")]).collect();
    let allowed_ref: Vec<&str> = allowed.iter().map(String::as_str).collect();
    let n = c.dof();
    let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for (name, value) in parse_assignments(at, &allowed_ref)? {
        let k = allowed.iter().position(|a| *a == name).expect("checked by parse_assignments");
        [&mut q, &mut qd, &mut qdd][k % 3][k / 3] = value;
    }
    let model = ChainModel::compile(c);
    let mut ws = Workspace::new(&model);
    let mass = crba(&model, &mut ws, &q).clone();
    let gravity = dchain::gravity(&model, &mut ws, &q).clone();
    let bias = dchain::bias(&model, &mut ws, &q, &qd).clone();
    let tau = rnea(&model, &mut ws, &q, &qd, &qdd).clone();
    let kinetic = kinetic_energy(&model, &mut ws, &q, &qd);
    let potential = potential_energy(&model, &q);
    let coriolis = coriolis_matrix(&model, &mut ws, &q, &qd).clone();
    let kinetic_potential = [kinetic, potential];
    ensure_finite(
        at,
        &[
            ("M", mass.as_slice()),
            ("C", coriolis.as_slice()),
            ("g", gravity.as_slice()),
            ("C q̇ + g", bias.as_slice()),
            ("τ", tau.as_slice()),
            ("T, V", &kinetic_potential),
        ],
    )?;
    let kinds: Vec<&str> = c.modules.iter().map(|m| if m.kind == JointKind::Rotation { "rad" } else { "m" }).collect();
    match format {
        TextOrJson::Json => {
            let doc = serde_json::json!({
                "model": c.name,
                "coordinates": names,
                "coordinate_units": kinds,
                "q": q, "q_dot": qd, "q_ddot": qdd,
                "mass_matrix": json_matrix(&mass),
                "coriolis_matrix": json_matrix(&coriolis),
                "gravity": gravity.as_slice(),
                "bias": bias.as_slice(),
                "tau": tau.as_slice(),
                "kinetic_energy_j": kinetic,
                "potential_energy_j": potential,
                "units": {
                    "tau": "N for translations, N·m for rotations",
                    "mass_matrix": "kg, kg·m or kg·m² by entry (SI)",
                },
            });
            super::emit(&(serde_json::to_string_pretty(&doc)? + "\n"))?;
        }
        TextOrJson::Text => {
            let col = |v: &DVector<f64>| DMatrix::from_column_slice(n, 1, v.as_slice());
            super::emit(&format!(
                "model `{}`: M(q) q̈ + C(q, q̇) q̇ + g(q) = τ\nq = {q:?}\nq̇ = {qd:?}\nq̈ = {qdd:?}\n\n\
                 M [SI]\n{}\nC (Christoffel) [SI]\n{}\ng, C q̇ + g, τ [N | N·m]\n{}\nT = {kinetic:.6e} J, V = {potential:.6e} J\n",
                c.name,
                text_matrix(&mass, &names, &names),
                text_matrix(&coriolis, &names, &names),
                text_matrix(
                    &DMatrix::from_columns(&[col(&gravity).column(0), col(&bias).column(0), col(&tau).column(0)]),
                    &names,
                    &["g", "b", "tau"]
                ),
            ))?;
        }
    }
    Ok(())
}

/// Refuses to print a result that overflowed: values in `--at` so large (1e200 rad/s) that a
/// product of them leaves double precision.
fn ensure_finite(at: &str, results: &[(&str, &[f64])]) -> Result<(), UserError> {
    match results.iter().find(|(_, values)| values.iter().any(|x| !x.is_finite())) {
        None => Ok(()),
        Some((name, _)) => Err(UserError(format!(
            "at the state --at {at:?}, {name} is not a finite number: the values given are too large for \
             double precision"
        ))),
    }
}

fn vehicle(v: &Vehicle, at: &str, format: TextOrJson) -> anyhow::Result<()> {
    let mut q = SVector::<f64, 6>::zeros();
    let mut eta_dot = Vector2::zeros();
    for (name, value) in parse_assignments(at, &VEHICLE_NAMES)? {
        match name.as_str() {
            "x_b" => q[X] = value,
            "y_b" => q[Y] = value,
            "psi_b" => q[PSI] = value,
            "theta" => q[THETA] = value,
            "phi_b" => q[PHI_B] = value,
            "phi_b_dot" => eta_dot[0] = value,
            "theta_dot" => eta_dot[1] = value,
            _ => unreachable!("checked by parse_assignments"),
        }
    }
    let e = eom(v, &q, &eta_dot).with_context(|| format!("at the state --at {at:?}"))?;
    let dm = |m: &dyn Fn(usize, usize) -> f64, r: usize, c: usize| DMatrix::from_fn(r, c, m);
    let mass = dm(&|i, j| e.mass_matrix[(i, j)], 6, 6);
    let coriolis = dm(&|i, j| e.coriolis_matrix[(i, j)], 6, 6);
    let jac = dm(&|i, j| e.constraint_jacobian[(i, j)], 6, 2);
    let jac_rate = dm(&|i, j| e.constraint_jacobian_rate[(i, j)], 6, 2);
    let mbar = dm(&|i, j| e.reduced_mass_matrix[(i, j)], 2, 2);
    let cbar = dm(&|i, j| e.reduced_coriolis_matrix[(i, j)], 2, 2);
    ensure_finite(
        at,
        &[
            ("q̇", e.qd.as_slice()),
            ("M", mass.as_slice()),
            ("C", coriolis.as_slice()),
            ("J", jac.as_slice()),
            ("J̇", jac_rate.as_slice()),
            ("M̄", mbar.as_slice()),
            ("C̄", cbar.as_slice()),
        ],
    )?;
    match format {
        TextOrJson::Json => {
            let doc = serde_json::json!({
                "model": v.name,
                "wheel_energy": v.wheel_energy,
                "coordinates": COORDINATES,
                "reduced_coordinates": REDUCED_COORDINATES,
                "q": e.q.as_slice(),
                "q_dot": e.qd.as_slice(),
                "eta_dot": eta_dot.as_slice(),
                "mass_matrix": json_matrix(&mass),
                "coriolis_matrix": json_matrix(&coriolis),
                "constraint_jacobian": json_matrix(&jac),
                "constraint_jacobian_rate": json_matrix(&jac_rate),
                "reduced_mass_matrix": json_matrix(&mbar),
                "reduced_coriolis_matrix": json_matrix(&cbar),
                "units": {
                    "q": "m, m, rad, rad, rad, rad",
                    "mass_matrix": "kg, kg·m, kg·m² by entry (SI)",
                    "reduced_mass_matrix": "kg·m²",
                    "reduced_coriolis_matrix": "kg·m²/s",
                },
            });
            super::emit(&(serde_json::to_string_pretty(&doc)? + "\n"))?;
        }
        TextOrJson::Text => {
            let red = &REDUCED_COORDINATES;
            super::emit(&format!(
                "model `{}` (wheel energy: {})\nq  = [{}] = {:?}\nq̇  = J η̇ = {:?}\n\n\
                 Reduced equations (eq 27), η = [phi_b, theta]:  M̄ η̈ + C̄ η̇ = Jᵀ Γ\n\n\
                 M̄ = JᵀMJ [kg·m²]\n{}\nC̄ = JᵀMJ̇ + JᵀCJ [kg·m²/s]\n{}\nJ (q̇ = J η̇, eq 23)\n{}\n\
                 M = ∂²T/∂q̇² [SI]\n{}\nC (Christoffel) [SI]\n{}",
                v.name,
                v.wheel_energy.key(),
                COORDINATES.join(", "),
                e.q.as_slice(),
                e.qd.as_slice(),
                text_matrix(&mbar, red, red),
                text_matrix(&cbar, red, red),
                text_matrix(&jac, &COORDINATES, red),
                text_matrix(&mass, &COORDINATES, &COORDINATES),
                text_matrix(&coriolis, &COORDINATES, &COORDINATES),
            ))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotated_frames_get_a_note_before_the_long_derivation() {
        let load = |name: &str| {
            let path = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join(format!("models/{name}.toml"));
            match modyn::input::model::load(&path).unwrap().0 {
                Model::Chain(c) => c,
                Model::Vehicle(_) => panic!("{name} is a chain"),
            }
        };
        let note = closed_forms_growth_note(&load("six-module")).unwrap().unwrap();
        assert!(
            note.contains("`six-module` has 23 axis or frame-rotation entries") && note.contains("--emit"),
            "{note}"
        );
        for quiet in ["trttr-demining", "r6", "planar-2link"] {
            assert_eq!(closed_forms_growth_note(&load(quiet)).unwrap(), None, "{quiet}");
        }
    }
}
