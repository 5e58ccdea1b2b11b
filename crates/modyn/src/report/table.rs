//! Tables as text, Markdown, CSV and JSON.

use nalgebra::DMatrix;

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

/// A CSV document: a header line, then one line per row, numbers in shortest round-trip form.
pub fn csv<const N: usize>(columns: &[&str; N], rows: impl Iterator<Item = [f64; N]>) -> String {
    csv_optional(columns, rows.map(|r| r.map(Some)))
}

/// [`csv`] with missing values: `None` is an empty field.
pub fn csv_optional<const N: usize>(columns: &[&str; N], rows: impl Iterator<Item = [Option<f64>; N]>) -> String {
    let mut out = columns.join(",");
    out.push('\n');
    for row in rows {
        let line: Vec<String> = row.iter().map(|x| x.map(|x| x.to_string()).unwrap_or_default()).collect();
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
    fn csv_round_trips_numbers() {
        let text = csv(&["a", "b"], [[0.1, -2.5e-17]].into_iter());
        assert_eq!(text, "a,b\n0.1,-0.000000000000000025\n");
        let back: f64 = text.lines().nth(1).unwrap().split(',').nth(1).unwrap().parse().unwrap();
        assert_eq!(back, -2.5e-17);
    }
}
