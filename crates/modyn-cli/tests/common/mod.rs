//! The CLI crate's tests share the library's `tests/common` and add running `modyn`.
#![allow(dead_code)] // each test file uses a part

#[path = "../../../modyn/tests/common/mod.rs"]
mod shared;
pub use shared::*;

use std::process::{Command, Output};

/// Runs `modyn ARGS` from the repository root.
pub fn modyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_modyn")).args(args).current_dir(root()).output().unwrap()
}

/// (standard output, standard error) as text.
pub fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
