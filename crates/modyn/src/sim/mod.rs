//! Simulation: the integrators, input programs, scenarios, and the simulators of the vehicle
//! and of serial chains.

pub mod chain;
pub mod climb;
pub mod inputs;
pub mod integrator;
pub mod run;
pub mod scenario;
pub mod vehicle;
