//! TOML input files and the positions in them, so that every complaint about an input names
//! the file, the line, the column, the key path and the value.
//!
//! A file is parsed by `toml` and deserialized through `serde_path_to_error`, which tracks the
//! key path (`modules[1].drive.lead_m`) of whatever the schema refuses; `toml` gives the byte
//! span, which becomes a [`Location`] here. Validation after deserialization reads spans from
//! [`toml::Spanned`] fields and names its keys itself ([`SourceFile::value_error`]).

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
    /// The text of that line, for the message: the whole line, or a window of it around the
    /// column with `…` where it was cut (a file of one 5 MB line is echoed as ~120 characters).
    pub line_text: String,
    /// The column within `line_text` (1-based, in characters), for the caret under it.
    pub excerpt_column: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.column)
    }
}

/// Something legal but suspicious in a model file.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning(pub String);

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
        let loc = &self.location;
        write!(f, "\n  {:>4} | {}", loc.line, loc.line_text)?;
        write!(f, "\n       | {:>width$}", "^", width = loc.excerpt_column)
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
        ("expected a sequence", "expected an array `[…]`"),
    ] {
        if let Some(rest) = out.strip_suffix(rust) {
            out = format!("{rest}{plain}");
        }
    }
    out
}

impl SourceFile {
    /// Reads `path` for parsing, or says which file could not be read.
    /// Text that is not UTF-8 is refused at the line and column of its first bad byte.
    pub fn load(path: &Path) -> Result<SourceFile, LoadError> {
        let bytes = std::fs::read(path).map_err(|source| LoadError::Read { path: path.to_path_buf(), source })?;
        Ok(SourceFile::from_bytes(path, bytes)?)
    }

    /// Wraps the bytes of a file, which must be UTF-8 text (TOML is): otherwise an error at the
    /// line and column of the first byte that is not, with that line echoed (lossily).
    pub fn from_bytes(path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) -> Result<SourceFile, InputError> {
        let path = path.into();
        match String::from_utf8(bytes.into()) {
            Ok(text) => Ok(SourceFile { path, text }),
            Err(e) => {
                let at = e.utf8_error().valid_up_to();
                let byte = e.as_bytes()[at];
                // the valid prefix is unchanged by the lossy conversion, so `at` is still its end
                let lossy = SourceFile { path, text: String::from_utf8_lossy(e.as_bytes()).into_owned() };
                Err(lossy.error_at(
                    at,
                    None,
                    format!("byte 0x{byte:02X} is not UTF-8 text; expected a UTF-8 (TOML) file"),
                ))
            }
        }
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
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let line_end = self.text[line_start..].find('\n').map_or(self.text.len(), |i| line_start + i);
        let column = self.text[line_start..offset].chars().count() + 1;
        let (line_text, excerpt_column) = excerpt(self.text[line_start..line_end].trim_end(), column);
        Location { file: self.path.clone(), line, column, line_text, excerpt_column }
    }

    /// Deserializes the whole file, turning a TOML or schema error into an [`InputError`]: a
    /// syntax error at its line and column, a schema error also with the key path
    /// `serde_path_to_error` tracked to it and the value written there.
    pub fn parse<T: serde::de::DeserializeOwned>(&self) -> Result<T, InputError> {
        let document = toml::de::Deserializer::parse(&self.text).map_err(|e| self.toml_error(&e, None))?;
        serde_path_to_error::deserialize(document).map_err(|e| self.toml_error(e.inner(), Some(e.path())))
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

    fn toml_error(&self, e: &toml::de::Error, path: Option<&serde_path_to_error::Path>) -> InputError {
        let span = e.span().unwrap_or(0..0);
        // `toml::Spanned` fields add a segment of their own to the path
        let key = path.map(|p| p.to_string().replace(".$__serde_spanned_private_value", "")).filter(|k| k != ".");
        let message = plain_types(e.message().trim());
        let refused_value =
            message.starts_with("invalid") || (message.contains("expected") && !message.starts_with("unknown field"));
        let value = (refused_value && !span.is_empty())
            .then(|| self.text.get(span.clone()).map(|v| excerpt(v.trim(), 1).0))
            .flatten()
            .filter(|v| !v.is_empty());
        // a field missing from the top level comes with the whole file's span
        let message = if path.is_some() && key.is_none() && message.starts_with("missing field") {
            format!("{message} at the top level of the file")
        } else {
            message
        };
        InputError { location: self.location(span.start), key, value, message }
    }
}

/// Characters of a line echoed before the column, and after it, at most.
const ECHO_BEFORE: usize = 40;
const ECHO_AFTER: usize = 80;

/// `line`, or the window of it around `column` (1-based, in characters) with `…` where it was
/// cut; and the column within what is returned.
fn excerpt(line: &str, column: usize) -> (String, usize) {
    let count = line.chars().count();
    if count <= ECHO_BEFORE + ECHO_AFTER {
        return (line.to_string(), column);
    }
    let first = column.saturating_sub(1).saturating_sub(ECHO_BEFORE);
    let last = (column - 1 + ECHO_AFTER).min(count);
    let window: String = line.chars().skip(first).take(last - first).collect();
    let lead = if first > 0 { "…" } else { "" };
    let tail = if last < count { "…" } else { "" };
    (format!("{lead}{window}{tail}"), column - first + usize::from(first > 0))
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

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Modules {
        modules: Vec<Module>,
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Module {
        a: toml::Spanned<f64>,
        drive: Option<Drive>,
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Drive {
        lead_m: f64,
    }

    /// `[modules.drive]` after the second `[[modules]]` is `modules[1].drive`, for a refused
    /// value and for an unknown key; a `Spanned` field adds nothing to the path.
    #[test]
    fn key_paths_name_array_elements_by_index() {
        let two = "[[modules]]\na = 1\n[[modules]]\na = 2\n[modules.drive]\n";
        let e = SourceFile::from_text("m.toml", format!("{two}lead_m = \"x\"\n")).parse::<Modules>().unwrap_err();
        assert_eq!(
            (e.key.as_deref(), e.value.as_deref(), e.location.line),
            (Some("modules[1].drive.lead_m"), Some("\"x\""), 6)
        );
        let e = SourceFile::from_text("m.toml", format!("{two}lead = 1\n")).parse::<Modules>().unwrap_err();
        assert_eq!((e.key.as_deref(), e.value.as_deref()), (Some("modules[1].drive.lead"), None), "{e}");
        assert!(e.message.contains("unknown field `lead`"), "{e}");
        let e = SourceFile::from_text("m.toml", "[[modules]]\na = true\n").parse::<Modules>().unwrap_err();
        assert_eq!((e.key.as_deref(), e.value.as_deref()), (Some("modules[0].a"), Some("true")), "{e}");
    }

    /// A syntax error is reported at its line and column with the line echoed, cut to a window
    /// around the column when the line is long, and a caret under the column.
    #[test]
    fn syntax_errors_echo_a_window_of_their_line() {
        let e = SourceFile::from_text("m.toml", "[b]\nmass_kg = = 1\n").parse::<Modules>().unwrap_err();
        assert_eq!((e.location.line, e.location.column, e.key.as_deref()), (2, 11, None), "{e}");
        assert!(e.to_string().ends_with("   2 | mass_kg = = 1\n       |           ^"), "{e}");
        let long = format!("x = [{}oops]\n", "1, ".repeat(2_000_000));
        let e = SourceFile::from_text("big.toml", long).parse::<Modules>().unwrap_err();
        let shown = e.to_string();
        assert!(
            shown.len() < 400 && e.location.column > 6_000_000,
            "{} bytes: {}",
            shown.len(),
            &shown[..400.min(shown.len())]
        );
        assert!(e.location.line_text.starts_with('…') && e.location.line_text.contains("oops"), "{e}");
        let caret = shown.lines().last().unwrap();
        let echoed = shown.lines().nth_back(1).unwrap();
        let at = caret.chars().count() - 1;
        assert_eq!(echoed.chars().nth(at), Some('o'), "the caret sits under `oops`:\n{echoed}\n{caret}");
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

    /// A file that is not UTF-8 is refused at the line and column of its first bad byte, both
    /// from bytes and when read from disk.
    #[test]
    fn bytes_that_are_not_utf8_are_refused_at_their_line() {
        let bytes = b"kind = \"chain\"\nname = \"a\xFFb\"\n".to_vec();
        let e = SourceFile::from_bytes("m.toml", bytes.clone()).unwrap_err();
        assert_eq!((e.location.line, e.location.column), (2, 10), "{e}");
        assert!(e.message.contains("0xFF") && e.location.line_text.contains('\u{FFFD}'), "{e}");
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("m.toml");
        std::fs::write(&path, &bytes).unwrap();
        let Err(LoadError::Invalid(e)) = SourceFile::load(&path) else { panic!("refused as invalid") };
        assert_eq!((e.location.file.as_path(), e.location.line), (path.as_path(), 2), "{e}");
        assert_eq!(SourceFile::from_bytes("m.toml", "a = \"é\"").unwrap().text, "a = \"é\"");
    }

    #[test]
    fn location_counts_lines_and_columns_from_one() {
        let s = SourceFile::from_text("m.toml", "a = 1\n[b]\nmass_kg = -2\n");
        let off = s.text.find("-2").unwrap();
        let loc = s.location(off);
        assert_eq!((loc.line, loc.column), (3, 11));
        assert_eq!(loc.line_text, "mass_kg = -2");
    }
}
