//! Simulation: integrators, input programs, scenarios and the vehicle's simulator; motion tasks
//! for serial chains and inverse dynamics along them.

pub mod chain;
pub mod inputs;
pub mod integrator;
pub mod inverse;
pub mod sampling;
pub mod scenario;
pub mod task;
pub mod vehicle;
