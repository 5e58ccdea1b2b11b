//! File output that never leaves a half-written file behind and never clobbers an input.
//!
//! Every file modyn writes goes through [`write_atomic`]: the bytes go to a temporary file in
//! the destination directory, which is then renamed over the destination, so a reader sees
//! either the old file or the new one, never a torn one.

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
    /// The destination is one of the files the command reads.
    #[error("refusing to write {path}: it is an input of this command")]
    WouldOverwriteInput {
        /// The destination.
        path: PathBuf,
    },
}

/// Writes `bytes` to `path` atomically (temporary file + rename), creating parent directories.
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
    fn refuses_to_overwrite_an_input() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("model.toml");
        fs::write(&p, "x").unwrap();
        let err = ensure_not_input(&dir.path().join("./model.toml"), &[&p]).unwrap_err();
        assert!(err.to_string().contains("input"));
    }
}
