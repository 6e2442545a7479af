//! The title a figure draws from a scenario's `name`: limited to [`MAX_TITLE_CHARS`]
//! characters (cut with "…"), because drawing text costs more than linear time in its length
//! (a 200 000-character name made `--png` take 20 s). Files that carry the name as data (the
//! glTF scene name, metrics.json) keep it whole.

/// The most characters of a scenario name a figure title shows.
pub const MAX_TITLE_CHARS: usize = 100;

/// `name` (or `fallback` when it is empty) limited to [`MAX_TITLE_CHARS`] characters.
pub fn figure_title(name: &str, fallback: &str) -> String {
    let name = if name.is_empty() { fallback } else { name };
    match name.char_indices().nth(MAX_TITLE_CHARS) {
        None => name.to_string(),
        Some((cut, _)) => format!("{}…", &name[..cut]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_titles_are_cut_short_ones_kept() {
        assert_eq!(figure_title("", "cpgwalk run"), "cpgwalk run");
        let exact = "é".repeat(MAX_TITLE_CHARS);
        assert_eq!(figure_title(&exact, "x"), exact);
        let long = "é".repeat(200_000);
        let t = figure_title(&long, "x");
        assert_eq!(t.chars().count(), MAX_TITLE_CHARS + 1);
        assert!(t.ends_with('…') && t.starts_with("éé"));
    }
}
