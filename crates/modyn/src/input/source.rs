//! TOML input files and the positions in them, so that every complaint about an input names
//! the file, the line, the key and the value.
//!
//! Deserialization uses serde with [`toml::Spanned`] fields; a span (byte range) becomes a
//! [`Location`] here. Hand-written because the `toml` crate reports spans but not the dotted
//! key a span belongs to, which is what a user needs to find the mistake.

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// A TOML file read into memory.
#[derive(Debug, Clone)]
pub struct SourceFile {
    /// Where it was read from (as the user gave it).
    pub path: PathBuf,
    /// Its text.
    pub text: String,
}

/// A place in an input file.
#[derive(Debug, Clone, PartialEq)]
pub struct Location {
    /// The file.
    pub file: PathBuf,
    /// 1-based line.
    pub line: usize,
    /// 1-based column (in characters).
    pub column: usize,
    /// The text of that line, for the message.
    pub line_text: String,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.column)
    }
}

/// One clear complaint about an input file: where, which key, what value, what was expected.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    /// Where the offending text is.
    pub location: Location,
    /// Dotted key path (`base.mass_kg`), when one applies.
    pub key: Option<String>,
    /// The offending value as written, when one applies.
    pub value: Option<String>,
    /// What was wrong / expected.
    pub message: String,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: ", self.location)?;
        match (&self.key, &self.value) {
            (Some(k), Some(v)) => write!(f, "key `{k}` = {v}: ")?,
            (Some(k), None) => write!(f, "key `{k}`: ")?,
            _ => {}
        }
        write!(f, "{}", self.message)?;
        write!(f, "\n  {:>4} | {}", self.location.line, self.location.line_text)
    }
}

impl std::error::Error for InputError {}

/// An input file could not be used: it could not be read, or it is not valid.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: PathBuf,
        /// What the OS said.
        source: std::io::Error,
    },
    /// The file's content is not valid; the error says where and why.
    #[error(transparent)]
    Invalid(#[from] InputError),
}

/// serde's messages in the words of the file: "expected f64" is "expected a number".
fn plain_types(message: &str) -> String {
    let mut out = message.to_string();
    for (rust, plain) in [
        ("expected f64", "expected a number"),
        ("expected i64", "expected an integer"),
        ("expected u64", "expected a non-negative integer"),
        ("expected u32", "expected a non-negative integer"),
        ("expected usize", "expected a non-negative integer"),
    ] {
        if let Some(rest) = out.strip_suffix(rust) {
            out = format!("{rest}{plain}");
        }
    }
    out
}

impl SourceFile {
    /// Reads `path` for parsing, or says which file could not be read.
    pub fn load(path: &Path) -> Result<SourceFile, LoadError> {
        SourceFile::read(path).map_err(|source| LoadError::Read { path: path.to_path_buf(), source })
    }

    /// Reads a file.
    pub fn read(path: &Path) -> std::io::Result<SourceFile> {
        Ok(SourceFile { path: path.to_path_buf(), text: std::fs::read_to_string(path)? })
    }

    /// Wraps text that did not come from disk (built-in models, tests).
    pub fn from_text(path: impl Into<PathBuf>, text: impl Into<String>) -> SourceFile {
        SourceFile { path: path.into(), text: text.into() }
    }

    /// The name of what this file describes, which outputs are named after (`{name}.csv`):
    /// the file's `name` key, checked to be a plain file name, or else the file's stem (or
    /// `fallback` if the path has none).
    pub fn output_name(&self, name: Option<toml::Spanned<String>>, fallback: &str) -> Result<String, InputError> {
        let Some(name) = name else {
            return Ok(self.path.file_stem().map_or_else(|| fallback.into(), |s| s.to_string_lossy().into_owned()));
        };
        let text = name.get_ref();
        let plain = !text.is_empty()
            && text.chars().count() <= 100
            && !text.starts_with('.')
            && !text.chars().any(|c| c == '/' || c == '\\' || c.is_control());
        if plain {
            Ok(name.into_inner())
        } else {
            Err(self.value_error(
                name.span(),
                "name",
                "expected a plain file name (1 to 100 characters, no `/`, `\\` or control characters, not \
                 starting with `.`): the outputs are named after it",
            ))
        }
    }

    /// The location of byte offset `offset`.
    pub fn location(&self, offset: usize) -> Location {
        let offset = offset.min(self.text.len());
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let line_end = self.text[line_start..].find('\n').map_or(self.text.len(), |i| line_start + i);
        Location {
            file: self.path.clone(),
            line,
            column: self.text[line_start..offset].chars().count() + 1,
            line_text: self.text[line_start..line_end].trim_end().to_string(),
        }
    }

    /// Deserializes the whole file, turning a TOML or schema error into an [`InputError`].
    pub fn parse<T: serde::de::DeserializeOwned>(&self) -> Result<T, InputError> {
        toml::from_str(&self.text).map_err(|e| self.toml_error(&e))
    }

    /// An error about the value at `span`, under the dotted key `key`.
    pub fn value_error(&self, span: Range<usize>, key: &str, message: impl Into<String>) -> InputError {
        InputError {
            location: self.location(span.start),
            key: Some(key.to_string()),
            value: Some(self.text[span].trim().to_string()),
            message: message.into(),
        }
    }

    /// An error about the whole file or a table, without a value.
    pub fn error_at(&self, offset: usize, key: Option<&str>, message: impl Into<String>) -> InputError {
        InputError {
            location: self.location(offset),
            key: key.map(str::to_string),
            value: None,
            message: message.into(),
        }
    }

    fn toml_error(&self, e: &toml::de::Error) -> InputError {
        let offset = e.span().map_or(0, |s| s.start);
        let location = self.location(offset);
        // a missing key is reported at its table: name the table, not whatever key is on that
        // line; one missing from the top level comes with an empty span at the file's start
        let missing = e.message().starts_with("missing field");
        let top_level = missing && e.span().is_some_and(|s| s.is_empty());
        let key = if top_level {
            None
        } else if missing && location.line_text.trim().starts_with('[') {
            let line_start = self.text[..offset.min(self.text.len())].rfind('\n').map_or(0, |i| i + 1);
            Some(self.table_name(line_start))
        } else {
            self.key_at_line(offset)
        };
        // The value is the rest of the line after `=`, if the error points into an assignment.
        let value = location
            .line_text
            .split_once('=')
            .filter(|_| e.message().starts_with("invalid") || e.message().contains("expected"))
            .map(|(_, v)| v.split('#').next().unwrap_or("").trim().to_string())
            .filter(|v| !v.is_empty());
        let message = plain_types(e.message().trim());
        let message = if top_level { format!("{message} at the top level of the file") } else { message };
        InputError { location, key, value, message }
    }

    /// The dotted key whose assignment is on the line containing `offset`, or the table header
    /// above it.
    fn key_at_line(&self, offset: usize) -> Option<String> {
        let offset = offset.min(self.text.len());
        let line_start = self.text[..offset].rfind('\n').map_or(0, |i| i + 1);
        let line = self.text[line_start..].lines().next().unwrap_or("").trim();
        if line.starts_with('[') {
            return Some(self.table_name(line_start));
        }
        let mut table = None;
        let mut pos = 0;
        for l in self.text[..line_start].split_inclusive('\n') {
            if l.trim_start().starts_with('[') {
                table = Some(pos);
            }
            pos += l.len();
        }
        let table = table.map(|start| self.table_name(start));
        let key = line.split_once('=').map(|(k, _)| k.trim().trim_matches('"').to_string());
        match (table, key) {
            (Some(t), Some(k)) => Some(format!("{t}.{k}")),
            (None, Some(k)) => Some(k),
            (t, None) => t,
        }
    }

    /// The dotted name of the table whose header is the line starting at byte `start`:
    /// `[a.b]  # comment` -> `a.b`; for an array of tables, `[[modules]]` -> `modules[i]`, where
    /// i counts (from 0) the same headers before it.
    fn table_name(&self, start: usize) -> String {
        let header = |l: &str| l.split('#').next().unwrap_or("").trim().to_string();
        let name = |h: &str| h.trim_matches(['[', ']']).trim().to_string();
        let this = header(self.text[start..].lines().next().unwrap_or(""));
        let full = name(&this);
        // `[[a]]` headers before this one, by name: `[[a]]` opens element a[count], and a plain
        // `[a.b]` belongs to the last element opened, a[count − 1]
        let arrays_before = |array: &str| {
            self.text[..start].lines().map(header).filter(|h| h.starts_with("[[") && name(h) == array).count()
        };
        if this.starts_with("[[") {
            return format!("{full}[{}]", arrays_before(&full));
        }
        let parts: Vec<&str> = full.split('.').map(str::trim).collect();
        for cut in (1..parts.len()).rev() {
            let array = parts[..cut].join(".");
            let count = arrays_before(&array);
            if count > 0 {
                return format!("{array}[{}].{}", count - 1, parts[cut..].join("."));
            }
        }
        full
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize)]
    struct Named {
        name: Option<toml::Spanned<String>>,
    }

    fn output_name(path: &str, text: &str) -> Result<String, InputError> {
        let s = SourceFile::from_text(path, text);
        s.output_name(s.parse::<Named>()?.name, "scenario")
    }

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)] // only the errors matter
    struct TwoTables {
        initial: Pair,
        inputs: Pair,
    }

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)]
    struct Pair {
        x: f64,
        y: f64,
    }

    /// toml reports a missing table at offset 0 with an empty span: no key is named for it,
    /// while a key missing inside a table names that table.
    #[test]
    fn a_missing_table_is_not_blamed_on_the_first_one() {
        let s = SourceFile::from_text("s.toml", "[initial]\nx = 1\ny = 2\n");
        let e = s.parse::<TwoTables>().unwrap_err();
        assert_eq!(e.key, None, "{e}");
        assert!(e.message.contains("missing field `inputs` at the top level"), "{e}");
        let s = SourceFile::from_text("s.toml", "[inputs]\nx = 1\ny = 2\n[initial]\nx = 1\n");
        let e = s.parse::<TwoTables>().unwrap_err();
        assert_eq!((e.key.as_deref(), e.location.line), (Some("initial"), 4), "{e}");
        assert_eq!(e.message, "missing field `y`");
    }

    /// A key missing from an inline table names the key that holds the table, and serde's Rust
    /// type names are said in the file's words.
    #[test]
    fn inline_tables_and_types_are_named_as_the_file_writes_them() {
        let s = SourceFile::from_text("s.toml", "[initial]\nx = 1\ny = 2\n\n[inputs]\nx = { y = 1 }\n");
        let e = s.parse::<Nested>().unwrap_err();
        assert_eq!((e.key.as_deref(), e.location.line), (Some("inputs.x"), 6), "{e}");
        let e = SourceFile::from_text("s.toml", "[initial]\nx = \"a\"\n").parse::<TwoTables>().unwrap_err();
        assert!(e.message.ends_with("expected a number"), "{e}");
    }

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)]
    struct Nested {
        initial: Pair,
        inputs: NestedPair,
    }

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)]
    struct NestedPair {
        x: Pair,
    }

    /// `[modules.drive]` after the second `[[modules]]` is `modules[1].drive`.
    #[test]
    fn a_subtable_of_an_array_element_is_named_with_its_index() {
        let s =
            SourceFile::from_text("m.toml", "[[modules]]\na = 1\n[[modules]]\na = 2\n[modules.drive]\nlead_m = 1\n");
        assert_eq!(s.key_at_line(s.text.find("lead_m").unwrap()).as_deref(), Some("modules[1].drive.lead_m"));
        assert_eq!(s.key_at_line(s.text.find("a = 2").unwrap()).as_deref(), Some("modules[1].a"));
        let s = SourceFile::from_text("m.toml", "[wall_press]\nk = 1\n");
        assert_eq!(s.key_at_line(s.text.find("k = 1").unwrap()).as_deref(), Some("wall_press.k"));
    }

    #[test]
    fn an_output_name_is_a_plain_file_name_or_the_stem() {
        assert_eq!(output_name("dir/case2.toml", "").unwrap(), "case2");
        assert_eq!(output_name("", "").unwrap(), "scenario");
        assert_eq!(output_name("a.toml", "name = \"climb 2 é-x\"").unwrap(), "climb 2 é-x");
        for bad in ["../../escaped", "", ".hidden", "a/b", "a\\\\b", "tab\\there"] {
            let e = output_name("s.toml", &format!("\n\nname = \"{bad}\"\n")).unwrap_err();
            assert_eq!((e.location.line, e.key.as_deref()), (3, Some("name")), "{bad}: {e}");
            assert!(e.message.contains("plain file name"), "{e}");
        }
    }

    #[test]
    fn location_counts_lines_and_columns_from_one() {
        let s = SourceFile::from_text("m.toml", "a = 1\n[b]\nmass_kg = -2\n");
        let off = s.text.find("-2").unwrap();
        let loc = s.location(off);
        assert_eq!((loc.line, loc.column), (3, 11));
        assert_eq!(loc.line_text, "mass_kg = -2");
        assert_eq!(s.key_at_line(off).as_deref(), Some("b.mass_kg"));
    }

    #[test]
    fn arrays_of_tables_are_named_with_their_index() {
        let s = SourceFile::from_text("m.toml", "a = 1\n[[m]]\nx = 1\n[[m]]  # second\nx = 2\n[t]\ny = 3\n");
        assert_eq!(s.key_at_line(s.text.find("x = 1").unwrap()).as_deref(), Some("m[0].x"));
        assert_eq!(s.key_at_line(s.text.find("x = 2").unwrap()).as_deref(), Some("m[1].x"));
        assert_eq!(s.key_at_line(s.text.find("[[m]]  #").unwrap()).as_deref(), Some("m[1]"));
        assert_eq!(s.key_at_line(s.text.find("y = 3").unwrap()).as_deref(), Some("t.y"));
    }
}
