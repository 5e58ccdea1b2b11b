//! Tables as text, Markdown, CSV and JSON.

use nalgebra::DMatrix;

use crate::math::units::shortest;

/// A matrix as nested JSON arrays (row-major).
pub fn json_matrix(m: &DMatrix<f64>) -> serde_json::Value {
    serde_json::Value::Array(m.row_iter().map(|r| r.iter().copied().collect::<Vec<f64>>().into()).collect())
}

/// A matrix as an aligned text table with row and column labels.
pub fn text_matrix(m: &DMatrix<f64>, rows: &[&str], cols: &[&str]) -> String {
    let cell = |x: f64| if x == 0.0 { "0".to_string() } else { format!("{x:.6e}") };
    let width = m.iter().map(|&x| cell(x).len()).chain(cols.iter().map(|c| c.len())).max().unwrap_or(1) + 2;
    let label = rows.iter().map(|r| r.len()).max().unwrap_or(0);
    let mut out = format!("{:label$}", "");
    for c in cols {
        out += &format!("{c:>width$}");
    }
    out.push('\n');
    for (i, r) in rows.iter().enumerate() {
        out += &format!("{r:label$}");
        for j in 0..m.ncols() {
            out += &format!("{:>width$}", cell(m[(i, j)]));
        }
        out.push('\n');
    }
    out
}

/// Entries of a matrix smaller than this times its largest entry are rounding residue of a
/// value that is zero (6.9e-18 beside entries of order 0.1, where the exact value cancels):
/// 2⁻⁴⁴ ≈ 5.7e-14, 256 ε, well above the residue of the few dozen operations behind an entry
/// and far below any physical term of a well-scaled model.
pub const RESIDUE: f64 = 5.684_341_886_080_802e-14;

/// `m` with its rounding residue ([`RESIDUE`] relative to its largest entry) and every −0 set to 0.
pub fn chop(m: &DMatrix<f64>) -> DMatrix<f64> {
    chop_against(m, 0.0)
}

/// [`chop`] relative to the larger of `m`'s largest entry and `scale`: a matrix whose entries
/// are all residue (C̄ = 1e-20 where its exact value is 0) against the size its entries have
/// where they are not (for C, the mass matrix's largest entry times the largest rate).
pub fn chop_against(m: &DMatrix<f64>, scale: f64) -> DMatrix<f64> {
    let floor = RESIDUE * m.amax().max(scale.abs());
    if !floor.is_finite() {
        return m.clone(); // an overflow is the caller's to report, not to hide
    }
    m.map(|x| if x.abs() <= floor { 0.0 } else { x })
}

/// [`chop`] for a vector.
pub fn chop_vec(v: &[f64]) -> Vec<f64> {
    chop(&DMatrix::from_column_slice(v.len(), 1, v)).as_slice().to_vec()
}

/// `value` as pretty JSON with a final newline, every −0 written as 0 (the one JSON writer of
/// the verbs).
pub fn json_text(value: &serde_json::Value) -> String {
    fn clean(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Number(n) if n.as_f64() == Some(0.0) && n.is_f64() => *v = serde_json::json!(0.0),
            serde_json::Value::Array(items) => items.iter_mut().for_each(clean),
            serde_json::Value::Object(map) => map.values_mut().for_each(clean),
            _ => {}
        }
    }
    let mut v = value.clone();
    clean(&mut v);
    serde_json::to_string_pretty(&v).expect("a Value serializes") + "\n"
}

/// A number for a table: 0 as "0", 4 decimals from 1e-3 to 1e5, else 4 significant digits in
/// scientific notation.
pub fn fmt(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if (1e-3..1e5).contains(&x.abs()) {
        format!("{x:.4}")
    } else {
        format!("{x:.3e}")
    }
}

/// A CSV document: a header line, then one line per row, numbers in shortest round-trip form
/// ([`shortest`]), `None` as an empty field.
pub fn csv<H: AsRef<str>, R: AsRef<[Option<f64>]>>(columns: &[H], rows: impl Iterator<Item = R>) -> String {
    let mut out = columns.iter().map(AsRef::as_ref).collect::<Vec<_>>().join(",");
    out.push('\n');
    for row in rows {
        let line: Vec<String> = row.as_ref().iter().map(|x| x.map(shortest).unwrap_or_default()).collect();
        out += &line.join(",");
        out.push('\n');
    }
    out
}

/// An aligned text table: a header line, a rule, one line per row, columns right-aligned.
pub fn text_table(header: &[&str], rows: &[Vec<String>]) -> String {
    let width = |j: usize| {
        let cells = rows.iter().filter_map(|r| r.get(j)).map(|c| c.chars().count());
        cells.chain([header[j].chars().count()]).max().unwrap_or(0)
    };
    let widths: Vec<usize> = (0..header.len()).map(width).collect();
    let line = |cells: &mut dyn Iterator<Item = &str>| {
        let padded: Vec<String> = cells.zip(&widths).map(|(c, w)| format!("{c:>w$}")).collect();
        padded.join("  ") + "\n"
    };
    let mut out = line(&mut header.iter().copied());
    out += &(widths.iter().map(|w| "-".repeat(*w)).collect::<Vec<_>>().join("  ") + "\n");
    for r in rows {
        out += &line(&mut r.iter().map(String::as_str));
    }
    out
}

/// A Markdown table.
pub fn markdown(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut out = format!("| {} |\n|{}\n", header.join(" | "), "---|".repeat(header.len()));
    for r in rows {
        out += &format!("| {} |\n", r.join(" | "));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn residue_and_negative_zeros_go() {
        let m = DMatrix::from_row_slice(2, 2, &[0.1, 6.9e-18, -0.0, -2.5e-3]);
        assert_eq!(chop(&m).as_slice(), &[0.1, 0.0, 0.0, -2.5e-3]);
        assert!(chop(&m)[(1, 0)].is_sign_positive());
        let text = json_text(&serde_json::json!({"a": [-0.0, 1.5], "b": {"c": -0.0}}));
        assert!(!text.contains("-0") && text.contains("1.5"), "{text}");
    }

    #[test]
    fn csv_round_trips_numbers() {
        let text = csv(&["a", "b"], [[Some(0.1), Some(-2.5e-17)]].into_iter());
        assert_eq!(csv(&["a"], [[None::<f64>]].into_iter()), "a\n\n");
        assert_eq!(text, "a,b\n0.1,-2.5e-17\n");
        let back: f64 = text.lines().nth(1).unwrap().split(',').nth(1).unwrap().parse().unwrap();
        assert_eq!(back, -2.5e-17);
    }
}
