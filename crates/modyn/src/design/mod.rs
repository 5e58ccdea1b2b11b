//! Design searches over a robot's structure: the arrangement of a chain's modules
//! ([`arrangement`]) — seed 000's stated aim, "an optimal arrangement of the modules" for the least
//! energy — and seed 001's wall press for a range of pipes ([`press`]).

pub mod arrangement;
pub mod cartesian;
pub mod drives;
pub mod press;
pub mod shards;
