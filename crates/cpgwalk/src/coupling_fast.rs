//! A fast path for batches of plain `[[coupling]]` tables (what makes 1000 PGs all-to-all,
//! 999 000 tables, large): lines of `from = "a"`, `to = "b"`, `w = -0.5`, `symmetric = true`
//! and blank lines are read directly. Anything else — a comment, a quoted or unknown key, a
//! key given twice or missing, an escape in a string, a number with `_`, `inf`, a leading zero
//! or more than 15 digits, a subtable — returns `None` and the batch goes through the TOML
//! parser, which also gives every error. So the fast path only ever accepts what TOML accepts,
//! with the values TOML gives (an integer `w` is read as an `i64` and converted, as serde does:
//! `-0` is `0.0`); `tests/parse_memory.rs` and the fuzz target compare it with the TOML parse.

use crate::spec::CouplingSpec;

/// The couplings of `text` (one or more `[[coupling]]` tables), or `None` when the text is
/// not of the plain form above.
pub(crate) fn parse_couplings(text: &str, capacity: usize) -> Option<Vec<CouplingSpec>> {
    let mut out: Vec<CouplingSpec> = Vec::with_capacity(capacity);
    let mut cur: Option<Fields> = None;
    for line in text.split_inclusive('\n') {
        // A line ends in LF or CRLF; a CR anywhere else (even last in the text) is not plain.
        let line = line.strip_suffix('\n').map_or(line, |l| l.strip_suffix('\r').unwrap_or(l));
        let t = line.trim_matches([' ', '\t']);
        if t.is_empty() {
            continue;
        }
        if t == "[[coupling]]" {
            if let Some(f) = cur.take() {
                out.push(f.done()?);
            }
            cur = Some(Fields::default());
            continue;
        }
        let (key, value) = t.split_once('=')?;
        let (key, value) = (key.trim_end_matches([' ', '\t']), value.trim_start_matches([' ', '\t']));
        let f = cur.as_mut()?;
        match key {
            "from" if f.from.is_none() => f.from = Some(string(value)?),
            "to" if f.to.is_none() => f.to = Some(string(value)?),
            "w" if f.w.is_none() => f.w = Some(number(value)?),
            "symmetric" if f.symmetric.is_none() => f.symmetric = Some(boolean(value)?),
            _ => return None,
        }
    }
    out.push(cur?.done()?);
    Some(out)
}

/// The keys of one table read so far.
#[derive(Default)]
struct Fields {
    from: Option<String>,
    to: Option<String>,
    w: Option<f64>,
    symmetric: Option<bool>,
}

impl Fields {
    fn done(self) -> Option<CouplingSpec> {
        Some(CouplingSpec { from: self.from?, to: self.to?, w: self.w?, symmetric: self.symmetric })
    }
}

/// A basic string without escapes: no `"`, `\` or control characters inside.
fn string(v: &str) -> Option<String> {
    let inner = v.strip_prefix('"')?.strip_suffix('"')?;
    let plain = |c: char| c == '\t' || !(c.is_control() || c == '"' || c == '\\');
    inner.chars().all(plain).then(|| inner.to_string())
}

fn boolean(v: &str) -> Option<bool> {
    match v {
        "true" => Some(true),
        "false" => Some(false),
        _ => None,
    }
}

/// A decimal integer or float as TOML writes them (no `_`, no leading zero, digits on both
/// sides of `.`), at most 15 digits before any exponent.
fn number(v: &str) -> Option<f64> {
    let b = v.as_bytes();
    let mut i = usize::from(matches!(b.first(), Some(b'+' | b'-')));
    let digits = |i: &mut usize| {
        let s = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - s
    };
    let int_start = i;
    let n_int = digits(&mut i);
    if n_int == 0 || (n_int > 1 && b[int_start] == b'0') {
        return None;
    }
    let mut n_frac = 0;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        n_frac = digits(&mut i);
        if n_frac == 0 {
            return None;
        }
    }
    let mut float = n_frac > 0;
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1 + usize::from(matches!(b.get(i + 1), Some(b'+' | b'-')));
        if digits(&mut i) == 0 {
            return None;
        }
        float = true;
    }
    if i != b.len() || n_int + n_frac > 15 {
        return None;
    }
    if float {
        v.parse::<f64>().ok()
    } else {
        v.parse::<i64>().ok().map(|n| n as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the TOML parse: the same couplings, or `None`.
    fn same_as_toml(text: &str) -> bool {
        #[derive(serde::Deserialize)]
        struct Doc {
            coupling: Vec<CouplingSpec>,
        }
        let toml: Option<Vec<CouplingSpec>> = toml::from_str::<Doc>(text).ok().map(|d| d.coupling);
        match parse_couplings(text, 0) {
            Some(fast) => toml.is_some_and(|t| format!("{t:?}") == format!("{fast:?}") && t.iter().zip(&fast).all(|(a, b)| a.w.to_bits() == b.w.to_bits())),
            None => true,
        }
    }

    /// Lines a coupling table may or may not hold, plain and odd.
    const LINES: [&str; 24] = [
        "[[coupling]]", "  [[coupling]] ", "[[coupling]] # x", "from = \"a\"", "to = \"b\"", "to=\"b c\"", "from = \"\"",
        "w = -0.5", "w = 1", "w = -0", "w = 1e-3", "w = 01", "w = 1.", "w = +0.25", "w = 9223372036854775808",
        "symmetric = true", "symmetric = false", "symmetric = 1", "", "  ", "# comment", "from = 'a'", "weight = 1.0", "w = 1.0\r",
    ];

    /// Texts of plain tables (random `w` and `symmetric`, LF or CRLF) mixed with odd lines:
    /// the fast path gives TOML's couplings, bit for bit, or leaves the text to the TOML parser;
    /// at least a fifth of the texts take the fast path.
    #[test]
    fn agrees_with_toml_on_texts_of_plain_tables_and_odd_lines() {
        use proptest::prelude::*;
        let w = prop_oneof![any::<f64>().prop_filter("finite", |w| w.is_finite()).prop_map(|w| format!("{w:?}")), (-1000i64..1000).prop_map(|n| n.to_string()), Just("-0".to_string())];
        let table = (w, proptest::option::of(any::<bool>()), any::<bool>()).prop_map(|(w, sym, crlf)| {
            let sym = sym.map_or(String::new(), |b| format!("symmetric = {b}\n"));
            let t = format!("[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = {w}\n{sym}");
            if crlf { t.replace('\n', "\r\n") } else { t }
        });
        let piece = prop_oneof![12 => table, 1 => (0..LINES.len()).prop_map(|i| format!("{}\n", LINES[i]))];
        let (fast, runs) = (std::cell::Cell::new(0), std::cell::Cell::new(0));
        let mut runner = proptest::test_runner::TestRunner::deterministic();
        runner.run(&proptest::collection::vec(piece, 1..6), |pieces| {
            let text: String = pieces.concat();
            runs.set(runs.get() + 1);
            fast.set(fast.get() + usize::from(parse_couplings(&text, 0).is_some()));
            prop_assert!(same_as_toml(&text), "{:?}", text);
            Ok(())
        }).unwrap();
        eprintln!("{} of {} texts took the fast path", fast.get(), runs.get());
        assert!(fast.get() * 5 >= runs.get(), "{} of {} texts took the fast path", fast.get(), runs.get());
    }

    #[test]
    fn the_plain_form_takes_the_fast_path() {
        let t = "[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = -0.5\n\n[[coupling]]\r\nfrom = \"b\"\r\nto = \"a\"\r\nw = 1\r\nsymmetric = true\r\n";
        assert_eq!(parse_couplings(t, 0).map(|v| v.len()), Some(2));
        assert!(same_as_toml(t));
    }

    #[test]
    fn accepts_only_what_toml_accepts_with_its_values() {
        let base = "[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = W\n";
        let ws = ["-0.5", "1", "-0", "0", "+1.5", "-0.0", "1e3", "1E-3", "2.5e+2", "01", "1.", ".5", "1_0", "inf", "nan", "0x10", "123456789012345", "1234567890123456", "1e05", "-", "1e", "0.1"];
        for w in ws {
            let t = base.replace('W', w);
            assert!(same_as_toml(&t), "w = {w}");
        }
        for w in ["-0.5", "1", "+1.5", "1e3", "0.1", "-0.001"] {
            assert!(parse_couplings(&base.replace('W', w), 0).is_some(), "the plain w = {w} takes the fast path");
        }
        assert!(parse_couplings(&base.replace('W', "-0"), 0).is_some_and(|c| c[0].w.to_bits() == 0.0f64.to_bits()));
        for t in [
            "[[coupling]]\r\nfrom = \"a\"\r\nto = \"b\"\r\nw = 1.0\r\nsymmetric = true\r\n\n  [[coupling]]  \n\tfrom=\"b\"\nto   =   \"a é\"\nw = -1.0",
            "[[coupling]]\nfrom = \"a\"\nfrom = \"b\"\nto = \"b\"\nw = 1.0\n",
            "[[coupling]]\nfrom = \"a\" # c\nto = \"b\"\nw = 1.0\n",
            "[[coupling]]\nfrom = \"a\\\"\"\nto = \"b\"\nw = 1.0\n",
            "[[coupling]]\nfrom = 'a'\nto = \"b\"\nw = 1.0\n",
            "[[coupling]]\nfrom = \"a\"\nto = \"b\"\n",
            "[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = 1.0\nweight = 2.0\n",
            "[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = 1.0\nsymmetric = True\n",
            "[[coupling]]\nfrom = \"a\x01\"\nto = \"b\"\nw = 1.0\n",
            "from = \"a\"\n[[coupling]]\nto = \"b\"\nw = 1.0\n",
            "[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = 1.0\n[coupling.x]\n",
            "[[coupling]]\nfrom = \"a\"\nto = \"b\"\nw = 1.0\r",
        ] {
            assert!(same_as_toml(t), "{t:?}");
        }
        assert_eq!(parse_couplings("[[coupling]]\r\nfrom = \"a\"\r\nto = \"b\"\r\nw = 1.0\r\nsymmetric = true\r\n\n  [[coupling]]  \n\tfrom=\"b\"\nto   =   \"a é\"\nw = -1.0", 0).map(|v| v.len()), Some(2));
    }
}
