//! Robot descriptions: what the user writes (TOML files) and the validated, immutable models
//! the algorithms take.

pub mod chain;
mod chain_model;
pub mod drive;
mod drive_file;
pub mod file;
pub mod traction;
mod traction_file;
pub mod vehicle;

pub use chain::{Body, Chain, ChainModule, ChainState, JointKind};
pub use chain_model::{ChainModel, ModuleConstants};
pub use file::{Model, Warning, load, parse};
pub use traction::{DrivenWheels, TractionSetup, WallPress};
pub use vehicle::{Module, SINGULARITY_MARGIN, Vehicle, WheelEnergy, Wheels};
