//! `NAME=VALUE,NAME=VALUE` lists, the way a state is typed on a command line (`modyn eom
//! --at q1=0.5,q1_dot=1`): names from a given set, each at most once, values finite numbers.

/// Parses `text` into (name, value) pairs in the order given; every name must be one of
/// `allowed`. The error says what is wrong with which part, without a flag name (the caller
/// prefixes it).
///
/// ```
/// use modyn::input::assignments::parse;
/// assert_eq!(parse("a=1, b=-2.5", &["a", "b"]).unwrap(), [("a".to_string(), 1.0), ("b".to_string(), -2.5)]);
/// assert!(parse("c=1", &["a", "b"]).unwrap_err().contains("expected one of a, b"));
/// ```
pub fn parse(text: &str, allowed: &[&str]) -> Result<Vec<(String, f64)>, String> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (name, value) = part.split_once('=').ok_or_else(|| format!("`{part}` is not NAME=VALUE"))?;
        let name = name.trim();
        if !allowed.contains(&name) {
            return Err(format!("unknown coordinate `{name}`; expected one of {}", allowed.join(", ")));
        }
        let value: f64 = value.trim().parse().map_err(|_| format!("`{name}` = `{}` is not a number", value.trim()))?;
        if !value.is_finite() {
            return Err(format!("`{name}` = {value}: expected a finite number"));
        }
        if out.iter().any(|(n, _)| n == name) {
            return Err(format!("`{name}` is given twice"));
        }
        out.push((name.to_string(), value));
    }
    Ok(out)
}
