//! The scenario keys a tuner varies: `KEY=LO:HI` with `KEY` a dotted path into the scenario
//! file (`walker.c`, `walker.pg.LH.b`, `walker.gait.k_f`), and setting them in the base text.

use crate::TuneError;
use toml_edit::{DocumentMut, Item, Table, Value};

/// One varied key and its search range.
#[derive(Clone, Debug, PartialEq)]
pub struct Vary {
    /// Dotted path into the scenario (tables only; no array elements).
    pub key: String,
    /// Lowest value tried.
    pub lo: f64,
    /// Highest value tried.
    pub hi: f64,
}

impl Vary {
    /// Parses `KEY=LO:HI` (as given to `--vary`).
    pub fn parse(s: &str) -> Result<Vary, TuneError> {
        let bad = |why: &str| TuneError::Input(format!("--vary {s:?}: {why}; expected KEY=LO:HI, for example walker.c=0.8:2.5"));
        let (key, range) = s.split_once('=').ok_or_else(|| bad("no '='"))?;
        let (lo, hi) = range.split_once(':').ok_or_else(|| bad("no ':' between LO and HI"))?;
        let num = |v: &str| v.trim().parse::<f64>().ok().filter(|x| x.is_finite());
        let (lo, hi) = (num(lo).ok_or_else(|| bad("LO is not a finite number"))?, num(hi).ok_or_else(|| bad("HI is not a finite number"))?);
        let key = key.trim();
        if key.is_empty() || key.split('.').any(|p| p.is_empty()) {
            return Err(bad("the key is empty or has an empty part"));
        }
        if lo >= hi {
            return Err(bad("LO must be below HI"));
        }
        Ok(Vary { key: key.to_string(), lo, hi })
    }

    /// The value at `u` in [0, 1] of the range.
    pub fn at(&self, u: f64) -> f64 {
        self.lo + (self.hi - self.lo) * u.clamp(0.0, 1.0)
    }

    /// Where `v` lies in the range, in [0, 1].
    pub fn unit(&self, v: f64) -> f64 {
        ((v - self.lo) / (self.hi - self.lo)).clamp(0.0, 1.0)
    }
}

/// The base scenario as an editable document (comments and layout kept).
pub fn parse_base(text: &str) -> Result<DocumentMut, TuneError> {
    text.parse::<DocumentMut>().map_err(|e| TuneError::Input(format!("the base scenario is not valid TOML: {e}")))
}

/// The number at `key` in the base, if there is one.
pub fn get(doc: &DocumentMut, key: &str) -> Option<f64> {
    let mut item = doc.as_item();
    for part in key.split('.') {
        item = item.get(part)?;
    }
    item.as_float().or_else(|| item.as_integer().map(|i| i as f64))
}

/// Sets `key` to `value`, creating the tables on the way (`[walker.pg.LH]` for
/// `walker.pg.LH.b`). A part of the path that is a value, not a table, is an error.
pub fn set(doc: &mut DocumentMut, key: &str, value: f64) -> Result<(), TuneError> {
    let parts: Vec<&str> = key.split('.').collect();
    let (last, tables) = parts.split_last().expect("a key has at least one part");
    let mut table: &mut Table = doc.as_table_mut();
    for (i, p) in tables.iter().enumerate() {
        let entry = table.entry(p).or_insert_with(|| {
            let mut t = Table::new();
            t.set_implicit(true);
            Item::Table(t)
        });
        if let Some(inline) = entry.as_inline_table() {
            *entry = Item::Table(inline.clone().into_table());
        }
        table = entry.as_table_mut().ok_or_else(|| TuneError::Input(format!("--vary {key}: {} is not a table", parts[..=i].join("."))))?;
    }
    table[*last] = Item::Value(Value::from(value));
    Ok(())
}

/// The base text with every key of `vary` set to its value in `values`.
pub fn apply(doc: &DocumentMut, vary: &[Vary], values: &[f64]) -> Result<String, TuneError> {
    let mut d = doc.clone();
    for (v, x) in vary.iter().zip(values) {
        set(&mut d, &v.key, *x)?;
    }
    Ok(d.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vary_parses_and_refuses_by_what_is_wrong() {
        assert_eq!(Vary::parse("walker.pg.LH.b=0.2:1.5").unwrap(), Vary { key: "walker.pg.LH.b".into(), lo: 0.2, hi: 1.5 });
        for (s, why) in [("walker.c", "no '='"), ("walker.c=1", "no ':'"), ("walker.c=2:1", "below"), ("walker.c=a:1", "LO"), ("walker..c=0:1", "empty part"), ("walker.c=0:inf", "HI")] {
            let e = Vary::parse(s).unwrap_err().to_string();
            assert!(e.contains(why), "{s}: {e}");
        }
    }

    #[test]
    fn set_creates_tables_and_keeps_the_rest() {
        let mut d = parse_base("# a comment\nduration = 1.0\n[walker]\nc = 1.0\n").unwrap();
        set(&mut d, "walker.pg.LH.b", 0.4).unwrap();
        set(&mut d, "walker.c", 1.7).unwrap();
        let text = d.to_string();
        assert!(text.starts_with("# a comment"), "{text}");
        let back = parse_base(&text).unwrap();
        assert_eq!((get(&back, "walker.c"), get(&back, "walker.pg.LH.b")), (Some(1.7), Some(0.4)));
        assert!(set(&mut d, "duration.x", 1.0).unwrap_err().to_string().contains("duration is not a table"));
    }
}
