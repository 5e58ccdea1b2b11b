//! Input files, every format in one layer: model files (vehicle and chain, with their drive,
//! wall-press and traction tables), scenarios, tasks and motor catalogues, and the shipped
//! copies of each ([`builtin`]). Each format is parsed with serde and validated here, so that
//! the layers below receive only valid descriptions; every complaint is one [`InputError`]
//! naming the file, line, column, key path, value and what was expected.

pub mod assignments;
pub mod builtin;
pub mod catalogue;
mod chain;
pub mod climb_scenario;
mod drive;
pub mod model;
pub mod scenario;
mod source;
pub mod task;
mod traction;
mod values;
mod vehicle;

pub use source::{InputError, LoadError, Location, SourceFile, Warning};
