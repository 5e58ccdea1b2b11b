//! `modyn eom`'s output: the equations of motion at one state as text tables or JSON, for a
//! chain ([`ChainEquations`], with its tool pose and tool Jacobian) and for the vehicle
//! ([`VehicleEom`]). Every matrix and vector is printed [`chop`]ped: rounding residue of an
//! exact zero prints as 0.

use nalgebra::{DMatrix, DVector};
use serde_json::{Value, json};

use super::table::{chop, chop_against, chop_vec, json_matrix, text_matrix};
use crate::dynamics::chain::{ChainEquations, TOOL_JACOBIAN_ROWS};
use crate::dynamics::vehicle::{COORDINATES, REDUCED_COORDINATES, VehicleEom};
use crate::model::{Chain, ConstraintRate, Vehicle};

/// C chopped against M's size times the largest rate (the size C's entries have).
fn chain_coriolis(e: &ChainEquations) -> DMatrix<f64> {
    let rate = e.state.qd.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    chop_against(&e.coriolis_matrix, e.mass_matrix.amax() * rate)
}

/// The tool pose as one 3 × 5 table, a row per world axis: R's columns (the tool's axes),
/// the origin p [m], and roll, pitch, yaw [rad] (about x, y, z) — each chopped.
fn tool_pose_table(e: &ChainEquations) -> DMatrix<f64> {
    let pose = &e.tool_pose;
    let (p, rpy) = (chop_vec(pose.position_m.as_slice()), chop_vec(&pose.roll_pitch_yaw_rad));
    let r = chop(&DMatrix::from_column_slice(3, 3, pose.rotation.as_slice()));
    DMatrix::from_fn(3, 5, |i, j| match j {
        0..3 => r[(i, j)],
        3 => p[i],
        _ => rpy[i],
    })
}

/// A chain's terms as JSON.
pub fn chain_json(c: &Chain, e: &ChainEquations) -> Value {
    let units: Vec<&str> = c.modules.iter().map(|m| m.kind.unit()).collect();
    json!({
        "model": c.name,
        "coordinates": c.coordinate_names(),
        "coordinate_units": units,
        "q": e.state.q, "q_dot": e.state.qd, "q_ddot": e.state.qdd,
        "mass_matrix": json_matrix(&chop(&e.mass_matrix)),
        "coriolis_matrix": json_matrix(&chain_coriolis(e)),
        "gravity": chop_vec(e.gravity.as_slice()),
        "bias": chop_vec(e.bias.as_slice()),
        "tau": chop_vec(e.tau.as_slice()),
        "kinetic_energy_j": e.kinetic_energy_j,
        "potential_energy_j": e.potential_energy_j,
        "tool_pose": {
            "module": c.modules.last().map(|m| m.name.as_str()),
            "position_m": chop_vec(e.tool_pose.position_m.as_slice()),
            "rotation": json_matrix(&tool_pose_table(e).columns(0, 3).into_owned()),
            "roll_pitch_yaw_rad": chop_vec(&e.tool_pose.roll_pitch_yaw_rad),
        },
        "tool_jacobian": json_matrix(&chop(&e.tool_jacobian)),
        "tool_jacobian_rows": TOOL_JACOBIAN_ROWS,
        "units": {
            "tau": "N for translations, N·m for rotations",
            "mass_matrix": "kg, kg·m or kg·m² by entry (SI)",
            "tool_pose": "the last module's frame in the world: x_world = rotation x_tool + position_m [m]; \
                          rotation as rows; rotation = Rz(yaw) Ry(pitch) Rx(roll) [rad]",
            "tool_jacobian": "[v; ω] = J q̇: rows v_x, v_y, v_z [m/s] of the tool frame's origin, then \
                              omega_x, omega_y, omega_z [rad/s], world axes (Pinocchio's LOCAL_WORLD_ALIGNED); \
                              a column per coordinate",
        },
    })
}

/// A chain's terms as text tables.
pub fn chain_text(c: &Chain, e: &ChainEquations) -> String {
    let names = c.coordinate_names();
    let n = c.dof();
    let col = |v: &DVector<f64>| DMatrix::from_column_slice(n, 1, &chop_vec(v.as_slice()));
    let (q, qd, qdd) = (&e.state.q, &e.state.qd, &e.state.qdd);
    format!(
        "model `{}`: M(q) q̈ + C(q, q̇) q̇ + g(q) = τ\nq = {q:?}\nq̇ = {qd:?}\nq̈ = {qdd:?}\n\n\
         M [SI]\n{}\nC (Christoffel) [SI]\n{}\ng, C q̇ + g, τ [N | N·m]\n{}\nT = {:.6e} J, V = {:.6e} J\n\n\
         tool frame (module `{}`) in the world: x_world = R x_tool + p [m],\n\
         R = Rz(yaw) Ry(pitch) Rx(roll) with rpy = (roll, pitch, yaw) [rad]\n{}\n\
         tool Jacobian: [v; ω] = J q̇, v [m/s] of the tool frame's origin, ω [rad/s], world axes\n{}",
        c.name,
        text_matrix(&chop(&e.mass_matrix), &names, &names),
        text_matrix(&chain_coriolis(e), &names, &names),
        text_matrix(
            &DMatrix::from_columns(&[col(&e.gravity).column(0), col(&e.bias).column(0), col(&e.tau).column(0)]),
            &names,
            &["g", "b", "tau"]
        ),
        e.kinetic_energy_j,
        e.potential_energy_j,
        names.last().unwrap_or(&""),
        text_matrix(&tool_pose_table(e), &["x", "y", "z"], &["R x", "R y", "R z", "p", "rpy"]),
        text_matrix(&chop(&e.tool_jacobian), &TOOL_JACOBIAN_ROWS, &names),
    )
}

/// The vehicle's matrices, each as a `DMatrix` with its symbol: M, C, J, J̇, M̄, C̄.
fn vehicle_matrices(e: &VehicleEom) -> [(&'static str, DMatrix<f64>); 6] {
    // C, J̇ and C̄ against the size their entries have: a mass (or J) times the largest rate
    let rate = e.qd.amax().max(e.eta_dot.amax());
    let dm = |m: &dyn Fn(usize, usize) -> f64, r: usize, c: usize, scale: f64| {
        chop_against(&DMatrix::from_fn(r, c, m), scale)
    };
    let (m, j, mbar) = (e.mass_matrix.amax(), e.constraint_jacobian.amax(), e.reduced_mass_matrix.amax());
    [
        ("M", dm(&|i, k| e.mass_matrix[(i, k)], 6, 6, 0.0)),
        ("C", dm(&|i, k| e.coriolis_matrix[(i, k)], 6, 6, m * rate)),
        ("J", dm(&|i, k| e.constraint_jacobian[(i, k)], 6, 2, 0.0)),
        ("J̇", dm(&|i, k| e.constraint_jacobian_rate[(i, k)], 6, 2, j * rate)),
        ("M̄", dm(&|i, k| e.reduced_mass_matrix[(i, k)], 2, 2, 0.0)),
        ("C̄", dm(&|i, k| e.reduced_coriolis_matrix[(i, k)], 2, 2, mbar * rate)),
    ]
}

/// The vehicle's terms as JSON.
pub fn vehicle_json(v: &Vehicle, e: &VehicleEom) -> Value {
    let [(_, mass), (_, coriolis), (_, jac), (_, jac_rate), (_, mbar), (_, cbar)] = vehicle_matrices(e);
    json!({
        "model": v.name,
        "wheel_energy": v.wheel_energy,
        "constraint_rate": v.constraint_rate,
        "coordinates": COORDINATES,
        "reduced_coordinates": REDUCED_COORDINATES,
        "q": e.q.as_slice(),
        "q_dot": e.qd.as_slice(),
        "eta_dot": e.eta_dot.as_slice(),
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
    })
}

/// The vehicle's terms as text tables.
pub fn vehicle_text(v: &Vehicle, e: &VehicleEom) -> String {
    let [(_, mass), (_, coriolis), (_, jac), _, (_, mbar), (_, cbar)] = vehicle_matrices(e);
    let red = &REDUCED_COORDINATES;
    format!(
        "model `{}` (wheel energy: {}{})\nq  = [{}] = {:?}\nq̇  = J η̇ = {:?}\n\n\
         Reduced equations (eq 27), η = [phi_b, theta]:  M̄ η̈ + C̄ η̇ = Jᵀ Γ\n\n\
         M̄ = JᵀMJ [kg·m²]\n{}\nC̄ = JᵀMJ̇ + JᵀCJ [kg·m²/s]\n{}\nJ (q̇ = J η̇, eq 23)\n{}\n\
         M = ∂²T/∂q̇² [SI]\n{}\nC (Christoffel) [SI]\n{}",
        v.name,
        v.wheel_energy.key(),
        match v.constraint_rate {
            ConstraintRate::Exact => "",
            ConstraintRate::Appendix => "; J̇ as the appendix prints it, docs/errata.md E001-4",
        },
        COORDINATES.join(", "),
        e.q.as_slice(),
        e.qd.as_slice(),
        text_matrix(&mbar, red, red),
        text_matrix(&cbar, red, red),
        text_matrix(&jac, &COORDINATES, red),
        text_matrix(&mass, &COORDINATES, &COORDINATES),
        text_matrix(&coriolis, &COORDINATES, &COORDINATES),
    )
}
