//! Robot descriptions — plain, validated, immutable data (what `input` reads from the files) —
//! and the compiled form the chain algorithms take ([`ChainModel`]).

pub mod chain;
mod chain_model;
pub mod drive;
pub mod vehicle;
pub mod wall_press;

pub use chain::{ArrangementRules, Body, Chain, ChainModule, ChainState, JointFriction, JointKind};
pub(crate) use chain_model::Joint;
pub use chain_model::{ChainModel, ModuleConstants};
pub use vehicle::{ConstraintRate, Module, SINGULARITY_MARGIN, Vehicle, WheelEnergy, Wheels};
pub use wall_press::{DrivenWheels, JointSetup, PressDesignSetup, TractionSetup, WallPress};

/// A validated robot model.
#[derive(Debug, Clone, PartialEq)]
pub enum Model {
    /// A center-articulated two-module vehicle (seed 001).
    Vehicle(Vehicle),
    /// A serial chain of translation and rotation modules on a fixed base (seed 000's arm).
    Chain(Chain),
}
