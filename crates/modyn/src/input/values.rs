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

/// The largest magnitude a number in an input file may have: beyond it, the products of a few
/// inputs that the analyses form (m g, m r², k x L, M̄'s entries) overflow a double (fix 3 of
/// issue 15: `mass_kg = 1e308` passed and `traction` then contradicted itself).
pub const MAX_MAGNITUDE: f64 = 1e100;
/// The smallest non-zero magnitude: below it, those products underflow to 0.
pub const MIN_MAGNITUDE: f64 = 1e-100;

/// Checks a spanned number: finite, and 0 or of magnitude within [`MIN_MAGNITUDE`] ..=
/// [`MAX_MAGNITUDE`]; `what` names it in the message ("mass [kg]", "number").
pub(crate) fn number(source: &SourceFile, key: &str, what: &str, value: &Spanned<f64>) -> Result<f64, InputError> {
    let v = *value.get_ref();
    let fail = |m: String| Err(source.value_error(value.span(), key, m));
    if !v.is_finite() {
        return fail(format!("expected a finite {what}"));
    }
    if v != 0.0 && !(MIN_MAGNITUDE..=MAX_MAGNITUDE).contains(&v.abs()) {
        return fail(format!(
            "expected a {what} of magnitude between {MIN_MAGNITUDE:e} and {MAX_MAGNITUDE:e}: the quantities \
             derived from {v:e} would overflow or vanish"
        ));
    }
    Ok(v)
}

/// Checks a spanned number: a [`number`], and positive or non-negative as `expect` says.
pub(crate) fn checked(
    source: &SourceFile,
    key: &str,
    what: &str,
    value: &Spanned<f64>,
    expect: Expect,
) -> Result<f64, InputError> {
    let v = number(source, key, what, value)?;
    let fail = |m: String| Err(source.value_error(value.span(), key, m));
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

/// A finite number for which `ok` holds; otherwise an error expecting `expected`.
pub(crate) fn bounded(
    source: &SourceFile,
    key: &str,
    value: &Spanned<f64>,
    ok: impl Fn(f64) -> bool,
    expected: &str,
) -> Result<f64, InputError> {
    let v = number(source, key, "number", value)?;
    if ok(v) { Ok(v) } else { Err(source.value_error(value.span(), key, format!("expected {expected}"))) }
}
