//! `modyn report [--out DIR]`: every analysis on the built-in models, as files and an index.

use std::path::PathBuf;

use modyn::input::builtin;

/// The flags of `modyn report`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output directory.
    #[arg(long, default_value = "modyn-report")]
    pub out: PathBuf,
}

pub fn run(a: &Args) -> anyhow::Result<()> {
    let staged = modyn::io::OutputDir::begin(&a.out)?;
    let index = modyn::report::write_report(staged.path(), &builtin::articulated_inspection())?;
    let index = staged.final_path(&index);
    staged.commit(&[])?;
    super::warn_if_png_lacks_text();
    super::emit(&format!("wrote {}\n", index.display()))
}
