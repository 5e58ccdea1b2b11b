//! File output that never leaves a half-written file behind and never clobbers an input.
//!
//! Every file modyn writes goes through [`write_atomic`]: the bytes go to a temporary file in
//! the destination directory, which is then renamed over the destination, so a reader sees
//! either the old file or the new one, never a torn one. A command that writes several files
//! into an output directory writes them into an [`OutputDir`]'s staging directory beside it,
//! and [`OutputDir::commit`] moves them into place only once all of them are written: a failed
//! command leaves the output directory as it was.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// An output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The file system refused.
    #[error("cannot write {path}")]
    Io {
        /// The destination.
        path: PathBuf,
        /// What the OS said.
        source: std::io::Error,
    },
    /// A directory on the way to the destination is an existing file.
    #[error("cannot write {path}: {file} is a file, not a directory")]
    NotADirectory {
        /// The destination.
        path: PathBuf,
        /// The file in the way.
        file: PathBuf,
    },
    /// The output directory is an existing file.
    #[error("{path} is a file, not a directory")]
    FileInTheWay {
        /// The output directory asked for.
        path: PathBuf,
    },
    /// The destination is one of the files the command reads.
    #[error("refusing to write {path}: it is an input of this command")]
    WouldOverwriteInput {
        /// The destination.
        path: PathBuf,
    },
}

/// Writes `bytes` to `path` atomically (temporary file + rename), creating parent directories.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("sub/out.csv");
/// modyn::io::write_atomic(&path, b"t_s\n0\n").unwrap(); // creates sub/, then renames into place
/// assert_eq!(std::fs::read(&path).unwrap(), b"t_s\n0\n");
/// ```
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let io_err = |source| OutputError::Io { path: path.to_path_buf(), source };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if let Err(source) = fs::create_dir_all(dir) {
        return Err(match dir.ancestors().find(|a| a.is_file()) {
            Some(file) => OutputError::NotADirectory { path: path.to_path_buf(), file: file.to_path_buf() },
            None => io_err(source),
        });
    }
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let result = (|| {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.map_err(io_err)
}

/// Fails if `output` names the same file as any of `inputs` (after resolving links).
pub fn ensure_not_input(output: &Path, inputs: &[&Path]) -> Result<(), OutputError> {
    let Ok(out) = fs::canonicalize(output) else {
        return Ok(()); // does not exist yet, so it is no input
    };
    for input in inputs {
        if fs::canonicalize(input).is_ok_and(|i| i == out) {
            return Err(OutputError::WouldOverwriteInput { path: output.to_path_buf() });
        }
    }
    Ok(())
}

/// An output directory being written: files go into a hidden staging directory beside the
/// target ([`OutputDir::path`]) and reach the target only at [`OutputDir::commit`]. Dropped
/// without a commit, it removes the staging directory and the target is untouched.
#[derive(Debug)]
pub struct OutputDir {
    target: PathBuf,
    staging: PathBuf,
    committed: bool,
}

impl OutputDir {
    /// Creates the staging directory for `target` (in `target`'s parent, so that the final moves
    /// are renames on one file system). `target` may exist (its other files stay) but must be a
    /// directory.
    pub fn begin(target: &Path) -> Result<OutputDir, OutputError> {
        let io_err = |source| OutputError::Io { path: target.to_path_buf(), source };
        if target.exists() && !target.is_dir() {
            return Err(OutputError::FileInTheWay { path: target.to_path_buf() });
        }
        let parent = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if let Err(source) = fs::create_dir_all(&parent) {
            return Err(match parent.ancestors().find(|a| a.is_file()) {
                Some(file) => OutputError::NotADirectory { path: target.to_path_buf(), file: file.to_path_buf() },
                None => io_err(source),
            });
        }
        let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
        let staging = (0u32..)
            .map(|i| parent.join(format!(".{name}.partial-{}-{i}", std::process::id())))
            .find(|p| !p.exists())
            .expect("some suffix is free");
        fs::create_dir(&staging).map_err(io_err)?;
        Ok(OutputDir { target: target.to_path_buf(), staging, committed: false })
    }

    /// Where to write the files now.
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// Where a file written at `staged` (under [`OutputDir::path`]) will be after the commit.
    pub fn final_path(&self, staged: &Path) -> PathBuf {
        staged.strip_prefix(&self.staging).map_or_else(|_| staged.to_path_buf(), |rel| self.target.join(rel))
    }

    /// Moves every staged file into the target, after checking that none of them would replace
    /// a directory or one of `inputs`; returns the final paths, sorted. On error nothing has
    /// moved.
    pub fn commit(mut self, inputs: &[&Path]) -> Result<Vec<PathBuf>, OutputError> {
        let mut staged = Vec::new();
        collect_files(&self.staging, &mut staged)
            .map_err(|source| OutputError::Io { path: self.staging.clone(), source })?;
        staged.sort();
        let moves: Vec<(PathBuf, PathBuf)> = staged.into_iter().map(|s| (self.final_path(&s), s)).collect();
        for (dest, _) in &moves {
            ensure_not_input(dest, inputs)?;
            if dest.is_dir() {
                return Err(OutputError::Io {
                    path: dest.clone(),
                    source: std::io::Error::new(std::io::ErrorKind::IsADirectory, "a directory is in the way"),
                });
            }
            if let Some(file) = dest.parent().into_iter().flat_map(Path::ancestors).find(|a| a.is_file()) {
                return Err(OutputError::NotADirectory { path: dest.clone(), file: file.to_path_buf() });
            }
        }
        if !self.target.exists() {
            // the whole directory appears at once
            let renamed = fs::rename(&self.staging, &self.target);
            if renamed.is_ok() {
                self.committed = true;
                return Ok(moves.into_iter().map(|(dest, _)| dest).collect());
            }
        }
        for (dest, src) in &moves {
            let io_err = |source| OutputError::Io { path: dest.clone(), source };
            if let Some(d) = dest.parent() {
                fs::create_dir_all(d).map_err(io_err)?;
            }
            fs::rename(src, dest).map_err(io_err)?;
        }
        Ok(moves.into_iter().map(|(dest, _)| dest).collect())
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_dir_all(&self.staging);
        }
    }
}

/// Every file under `dir`, recursively.
fn collect_files(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_dir() { collect_files(&path, out)? } else { out.push(path) }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("sub/out.txt");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(fs::read_to_string(&p).unwrap(), "two");
        let names: Vec<_> = fs::read_dir(p.parent().unwrap()).unwrap().collect();
        assert_eq!(names.len(), 1);
    }

    #[test]
    fn a_file_where_a_directory_should_be_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("notes.txt");
        fs::write(&file, "keep").unwrap();
        let err = write_atomic(&file.join("sub/case4.csv"), b"x").unwrap_err();
        assert!(matches!(&err, OutputError::NotADirectory { file: f, .. } if *f == file), "{err}");
        assert!(err.to_string().contains("is a file, not a directory"), "{err}");
        assert_eq!(fs::read_to_string(&file).unwrap(), "keep");
    }

    #[test]
    fn an_output_dir_appears_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out");
        // a failure before the commit leaves nothing, not even the staging directory
        {
            let out = OutputDir::begin(&target).unwrap();
            write_atomic(&out.path().join("a.csv"), b"a").unwrap();
        }
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 0);
        // a commit moves every file into a new directory
        let out = OutputDir::begin(&target).unwrap();
        write_atomic(&out.path().join("a.csv"), b"a").unwrap();
        write_atomic(&out.path().join("sub/b.svg"), b"b").unwrap();
        let written = out.commit(&[]).unwrap();
        assert_eq!(written, vec![target.join("a.csv"), target.join("sub/b.svg")]);
        assert_eq!(fs::read_to_string(target.join("sub/b.svg")).unwrap(), "b");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn an_output_dir_with_a_directory_in_the_way_keeps_what_it_had() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out");
        fs::create_dir_all(target.join("b.csv")).unwrap();
        fs::write(target.join("keep.txt"), "old").unwrap();
        let out = OutputDir::begin(&target).unwrap();
        write_atomic(&out.path().join("a.csv"), b"a").unwrap();
        write_atomic(&out.path().join("b.csv"), b"b").unwrap();
        let err = out.commit(&[]).unwrap_err();
        assert!(err.to_string().contains("b.csv"), "{err}");
        let mut names: Vec<_> = fs::read_dir(&target).unwrap().map(|e| e.unwrap().file_name()).collect();
        names.sort();
        assert_eq!(names, ["b.csv", "keep.txt"], "a.csv must not have moved");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1, "no staging directory left");
    }

    #[test]
    fn refuses_to_overwrite_an_input() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("model.toml");
        fs::write(&p, "x").unwrap();
        let err = ensure_not_input(&dir.path().join("./model.toml"), &[&p]).unwrap_err();
        assert!(err.to_string().contains("input"));
    }
}
