//! modyn: equations of motion, simulation and drive sizing for modular mobile robots.
//!
//! ```text
//!  files (TOML) ──input: parse + validate, one InputError──▶ model::{Vehicle, Chain}
//!                                               │  model::ChainModel::compile (once)
//!              dynamics::chain      serial chains (seed 000): RNEA, CRBA, forward, Coriolis, energies
//!              dynamics::vehicle    seed 001: constraints A(q), J(q), M̄, C̄ (eq 27), fast body-speed route
//!              symbolic             the same equations in closed form; traced code (emit), compiled RNEA (tape)
//!                                               │
//!              sim                  one Runge–Kutta over a tableau (Dopri5, Dop853), both simulators: sim::run::Run
//!              motion               motion laws of a task, inverse dynamics along it
//!              sizing               ball screw (seed 000), traction and wall press (seed 001),
//!                                   motor catalogue, transmissions, duty cycles, motor choice
//!              papers               each paper's printed equations and tables, the thing being checked
//!              design               the arrangement of a chain's modules, ranked by the work its drives do
//!                                               │
//!              report               text / CSV / JSON / Markdown, SVG and PNG plots (words only)
//!              io                   atomic files, all-or-nothing output directories
//! ```
//!
//! Every verb of the `modyn` command is: load (`input`) → compile → one library call returning
//! a result struct → one writer (`report`); `modyn report` calls the same functions.
//!
//! Notation and units (SI throughout; files carry units in key names):
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | q, q̇ | generalized coordinates and rates | m, rad; m/s, rad/s |
//! | η = [φ_b, θ] | independent coordinates of the vehicle (seed 001, eq 24) | rad |
//! | M(q), C(q, q̇) | mass matrix, Coriolis matrix (Christoffel form) | SI |
//! | A(q), J(q) | constraint matrix (A q̇ = 0), null-space basis (q̇ = J η̇) | SI |
//! | M̄, C̄ | reduced mass and Coriolis matrices (eq 27) | kg·m², kg·m²/s |
//! | Γ̄ | generalized force on η | N·m |
//! | L1, L2, r | joint-to-axle lengths of base and trailer, wheel radius | m |
//!
//! ```
//! use modyn::input::builtin;
//! use modyn::model::WheelEnergy;
//! use nalgebra::Vector2;
//! // Seed 001's robot with the paper's wheel term: M̄ at θ = 0 is diag((m_b + m_t) r² + 4 m_w, …).
//! let v = builtin::articulated_inspection().with_wheel_energy(WheelEnergy::Appendix);
//! let d = modyn::dynamics::vehicle::reduced_dynamics(&v, 0.0, &Vector2::new(1.0, 0.0));
//! assert!((d.mass[(0, 0)] - (9.0 * 0.05f64.powi(2) + 4.0 * 0.12)).abs() < 1e-15);
//! ```
#![warn(missing_docs)]
// Docs write units in brackets after a quantity, `[N·m]`, `[m/s]`, `[s]`: not intra-doc links.
#![allow(rustdoc::broken_intra_doc_links)]
// Input errors carry the file, line, key and value (~136 bytes); they are built once, on the
// cold path of reading a file, so boxing them would buy nothing.
#![allow(clippy::result_large_err)]

pub mod design;
pub mod dynamics;
pub mod input;
pub mod io;
pub mod math;
pub mod model;
pub mod motion;
pub mod papers;
pub mod report;
pub mod samples;
pub mod sim;
pub mod sizing;
pub mod symbolic;
