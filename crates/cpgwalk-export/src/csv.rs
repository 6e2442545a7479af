//! The trajectory as CSV: a header row, then one row per sample. Numbers are written in the
//! shortest form that reads back to the identical `f64` (never rounded, never NaN: a run
//! that went non-finite is an error before anything is written).

use cpgwalk::Layout;
use std::fmt::Write;

/// `trajectory.csv` of rows in `layout`: its column names as the header, its labelled columns
/// (the walker's `stance`) as their labels. What `cpgwalk run` writes and the viewer's Save CSV
/// downloads (through the wasm crate).
pub fn trajectory(layout: &Layout, data: &[f64]) -> String {
    table_labeled(&layout.names(), data, &layout.labels())
}

/// CSV text of `columns` and row-major `data`.
pub fn table(columns: &[String], data: &[f64]) -> String {
    table_labeled(columns, data, &[])
}

/// Like [`table`], with some columns written as labels: `(column, labels)` writes the value
/// `v` of that column as `labels[v]` (e.g. the walker's `stance` as `l`/`r`).
pub fn table_labeled(columns: &[String], data: &[f64], labels: &[(usize, &[&str])]) -> String {
    let w = columns.len();
    let mut s = String::with_capacity(data.len() * 20 + w * 16);
    s.push_str(&columns.join(","));
    s.push('\n');
    for row in data.chunks_exact(w) {
        for (j, v) in row.iter().enumerate() {
            if j > 0 {
                s.push(',');
            }
            match labels.iter().find(|(c, _)| *c == j).and_then(|(_, l)| l.get(*v as usize)) {
                Some(label) => s.push_str(label),
                None => {
                    let _ = write!(s, "{v}");
                }
            }
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    #[test]
    fn round_trips_exactly() {
        let vals = [0.1, -1.0 / 3.0, 1e-17, 12345.678901234567, 0.0];
        let text = super::table(&["a".into()], &vals);
        let back: Vec<f64> = text.lines().skip(1).map(|l| l.parse().unwrap()).collect();
        assert_eq!(back, vals);
        assert!(!text.contains('e'), "{text}");
    }
}
