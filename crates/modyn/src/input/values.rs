//! Checks on the numbers of an input file, shared by every format: each failure names the
//! file, line, key and value.

use toml::Spanned;

use super::source::{InputError, SourceFile};

/// What a number in an input file must be.
#[derive(Clone, Copy)]
pub(crate) enum Expect {
    Positive,
    NonNegative,
}

/// Checks a spanned number: finite, and positive or non-negative as `expect` says.
pub(crate) fn checked(
    source: &SourceFile,
    key: &str,
    what: &str,
    value: &Spanned<f64>,
    expect: Expect,
) -> Result<f64, InputError> {
    let v = *value.get_ref();
    let fail = |m: String| Err(source.value_error(value.span(), key, m));
    if !v.is_finite() {
        return fail(format!("expected a finite {what}"));
    }
    match expect {
        Expect::Positive if v <= 0.0 => fail(format!("expected a positive {what}")),
        Expect::NonNegative if v < 0.0 => fail(format!("expected a non-negative {what}")),
        _ => Ok(v),
    }
}

/// The name of what `source` describes when it gives none: the file's stem, else `fallback`.
pub(crate) fn file_stem(source: &SourceFile, fallback: &str) -> String {
    source.path.file_stem().map_or_else(|| fallback.into(), |s| s.to_string_lossy().into_owned())
}
