//! `modyn report [--out DIR]`: every analysis on the built-in models, as files and an index.

use std::path::Path;

use modyn::input::builtin;

pub fn run(out: &Path) -> anyhow::Result<()> {
    let staged = modyn::io::OutputDir::begin(out)?;
    let index = modyn::report::write_report(staged.path(), &builtin::articulated_inspection())?;
    let index = staged.final_path(&index);
    staged.commit(&[])?;
    super::warn_if_png_lacks_text();
    super::emit(&format!("wrote {}\n", index.display()))
}
