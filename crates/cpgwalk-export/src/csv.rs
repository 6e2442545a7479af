//! The trajectory as CSV: a header row, then one row per sample. Numbers are written in the
//! shortest form that reads back to the identical `f64` (never rounded, never NaN: a run
//! that went non-finite is an error before anything is written).

use cpgwalk::Layout;
use std::fmt::Write;
use std::io::Write as _;
use std::io;

/// `trajectory.csv` of rows in `layout`: its column names as the header, its labelled columns
/// (the walker's `stance`) as their labels. What the viewer's Save CSV downloads (through the
/// wasm crate); `cpgwalk run` streams the same bytes with [`write_trajectory`].
pub fn trajectory(layout: &Layout, data: &[f64]) -> String {
    text(|w| write_trajectory(layout, data, w))
}

/// [`trajectory`] written into `w` row by row (`cpgwalk run` streams it into its file, so an
/// hour's 900 MB of text is never held in memory).
pub fn write_trajectory(layout: &Layout, data: &[f64], w: &mut impl io::Write) -> io::Result<()> {
    write_table_labeled(&layout.names(), data, &layout.labels(), w)
}

/// CSV text of `columns` and row-major `data`.
pub fn table(columns: &[String], data: &[f64]) -> String {
    table_labeled(columns, data, &[])
}

/// Like [`table`], with some columns written as labels: `(column, labels)` writes the value
/// `v` of that column as `labels[v]` (e.g. the walker's `stance` as `l`/`r`).
pub fn table_labeled(columns: &[String], data: &[f64], labels: &[(usize, &[&str])]) -> String {
    text(|w| write_table_labeled(columns, data, labels, w))
}

/// The text a writer of this module writes (always UTF-8: names, labels and numbers).
fn text(write: impl FnOnce(&mut Vec<u8>) -> io::Result<()>) -> String {
    let mut v = Vec::new();
    // Writing into a Vec cannot fail.
    let _ = write(&mut v);
    String::from_utf8(v).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
}

/// [`table_labeled`] written into `w`, one row at a time.
pub fn write_table_labeled(columns: &[String], data: &[f64], labels: &[(usize, &[&str])], w: &mut impl io::Write) -> io::Result<()> {
    let width = columns.len();
    let mut w = io::BufWriter::with_capacity(1 << 16, w);
    w.write_all(columns.join(",").as_bytes())?;
    w.write_all(b"\n")?;
    let mut line = String::with_capacity(width * 20);
    for row in data.chunks_exact(width.max(1)) {
        line.clear();
        for (j, v) in row.iter().enumerate() {
            if j > 0 {
                line.push(',');
            }
            match labels.iter().find(|(c, _)| *c == j).and_then(|(_, l)| l.get(*v as usize)) {
                Some(label) => line.push_str(label),
                None => {
                    let _ = write!(line, "{v}");
                }
            }
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    w.flush()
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
