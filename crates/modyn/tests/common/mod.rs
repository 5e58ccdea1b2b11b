//! What the tests of both crates share: the repository root and its shipped files, temporary
//! files, the relative error, and the guard for checks that need an external tool. The CLI
//! crate's `tests/common` adds running `modyn` itself.
#![allow(dead_code)] // each test file uses a part

use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository root (the shipped `models/`, `scenarios/`, `tasks/` are under it).
pub fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// A shipped file's text, by its path from the repository root.
pub fn shipped(path: &str) -> String {
    std::fs::read_to_string(root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Writes `content` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, content: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, content).unwrap();
    p
}

/// |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// True if `tool` is on PATH. A missing tool skips its check, unless the space-separated list
/// in `MODYN_REQUIRE_TOOLS` names it (`.ci/run` names the ones it installs): then the check
/// fails, so that CI never passes a check it did not run.
pub fn tool_available(tool: &str) -> bool {
    let found = Command::new(tool).arg("--version").output().is_ok_and(|o| o.status.success());
    let required = std::env::var("MODYN_REQUIRE_TOOLS").is_ok_and(|list| list.split_whitespace().any(|t| t == tool));
    assert!(found || !required, "`{tool}` is not on PATH, and MODYN_REQUIRE_TOOLS requires its check");
    if !found {
        eprintln!("skipped: `{tool}` is not on PATH");
    }
    found
}
