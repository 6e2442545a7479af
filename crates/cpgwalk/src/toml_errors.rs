//! TOML text → a serde type, with errors that name the dotted key path and the line: the one
//! place the TOML parser's errors are turned into [`ScenarioError`]s (used for a whole
//! scenario and for each piece of a large one).

use crate::error::ScenarioError;

/// Parses `text` as one TOML document into `T`.
pub(crate) fn parse_whole<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, ScenarioError> {
    let de = toml::Deserializer::parse(text).map_err(|e| syntax_error(text, &e))?;
    serde_path_to_error::deserialize::<_, T>(de).map_err(|e| data_error(text, e))
}

/// An error of the TOML syntax itself (before any key is matched to the format).
fn syntax_error(text: &str, e: &toml::de::Error) -> ScenarioError {
    let mut message = e.message().trim_end().to_string();
    let span = e.span();
    let line = span.as_ref().map(|s| line_of(text, s.start));
    let mut key = None;
    if message.starts_with("duplicate key") {
        if let Some(s) = &span {
            let k = text.get(s.clone()).unwrap_or("").trim().trim_matches(['"', '\'']).to_string();
            message = format!("duplicate key `{k}`: each key may be given only once in a table");
            key = Some(k);
        }
    }
    ScenarioError::Parse { line, key, message }
}

/// A key or value that does not fit the format: unknown, missing, or of the wrong type.
fn data_error(text: &str, e: serde_path_to_error::Error<toml::de::Error>) -> ScenarioError {
    let inner = e.inner();
    let raw = inner.message().trim_end();
    let path = path_string(e.path());
    let span = inner.span().filter(|s| s.start > 0 || s.end < text.len());
    let value = span.as_ref().and_then(|s| text.get(s.clone())).unwrap_or("").trim();
    let mut message = raw.to_string();
    if raw.contains("__toml_private_datetime") || (raw.starts_with("invalid type: map") && value.parse::<toml::value::Datetime>().is_ok()) {
        let expected = raw.rsplit_once("expected ").map_or("another type", |(_, x)| x);
        message = format!("{value} is a TOML date/time; expected {expected}");
    }
    let key = match quoted_field(raw) {
        // `missing field` is reported on the table, the path is that table's.
        Some(f) if raw.starts_with("missing field") => Some(join(&path, &f)),
        Some(f) if raw.starts_with("unknown field") && !path.ends_with(&f) => Some(join(&path, &f)),
        _ if !path.is_empty() => Some(path.clone()),
        _ => None,
    };
    let line = match &key {
        Some(k) if raw.starts_with("missing field") => locate(text, k),
        _ => span.as_ref().map(|s| line_of(text, s.start)).or_else(|| key.as_deref().and_then(|k| locate(text, k))),
    };
    ScenarioError::Parse { line, key, message }
}

/// `serde_path_to_error`'s path as the docs write keys: `oscillator[1].joint.M`.
fn path_string(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut s = String::new();
    for seg in path.iter() {
        match seg {
            Segment::Seq { index } => s += &format!("[{index}]"),
            Segment::Map { key } | Segment::Enum { variant: key } => {
                if !s.is_empty() {
                    s.push('.');
                }
                s += key;
            }
            Segment::Unknown => {}
        }
    }
    s
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// 1-based line of byte offset `pos`.
pub(crate) fn line_of(text: &str, pos: usize) -> usize {
    text[..pos.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

/// The field named in serde messages such as "unknown field `x`" or "missing field `x`".
fn quoted_field(msg: &str) -> Option<String> {
    for pat in ["unknown field `", "missing field `", "duplicate field `", "unknown variant `"] {
        if let Some(i) = msg.find(pat) {
            let rest = &msg[i + pat.len()..];
            return rest.find('`').map(|j| rest[..j].to_string());
        }
    }
    None
}

/// Line of the key at dotted path `path` (e.g. `oscillator[1].joint.M`) in `text`, or of the
/// deepest table on that path that exists (for keys left to their defaults).
pub fn locate(text: &str, path: &str) -> Option<usize> {
    let doc = toml_edit::Document::parse(text).ok()?;
    let mut item = doc.as_item();
    let mut best = None;
    for seg in path.split('.') {
        let (name, idx) = match seg.find('[') {
            Some(b) => (&seg[..b], seg[b + 1..].trim_end_matches(']').parse::<usize>().ok()),
            None => (seg, None),
        };
        let Some(next) = item.get(name) else { break };
        item = next;
        if let Some(sp) = item.span() {
            best = Some(sp.start);
        }
        if let Some(i) = idx {
            let Some(next) = item.get(i) else { break };
            item = next;
            if let Some(sp) = item.span() {
                best = Some(sp.start);
            }
        }
    }
    best.map(|p| line_of(text, p))
}

