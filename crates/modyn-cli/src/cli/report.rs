//! `modyn report [--out DIR]`: every analysis on the built-in models, as files and an index.

use std::path::Path;

use modyn::input::builtin;

pub fn run(out: &Path) -> anyhow::Result<()> {
    let index = modyn::report::write_report(out, &builtin::articulated_inspection())?;
    super::warn_if_png_lacks_text();
    super::emit(&format!("wrote {}\n", index.display()))
}
