//! Scenario text (TOML) → [`Spec`] → [`Model`], with line numbers in every error.
//!
//! Parsing text is not IO: the caller reads the file.

use crate::compile::compile;
use crate::error::ScenarioError;
use crate::model::Model;
use crate::spec::Spec;

/// Parses scenario TOML into a [`Spec`] (syntax, unknown keys, types, required keys).
pub fn parse_toml(text: &str) -> Result<Spec, ScenarioError> {
    toml::from_str::<Spec>(text).map_err(|e| {
        let msg = e.message().to_string();
        let (line, key) = match e.span() {
            Some(span) => (Some(line_of(text, span.start)), key_before(text, span.start)),
            None => (None, None),
        };
        let key = quoted_field(&msg).or(key);
        ScenarioError::Parse { line, key, message: msg }
    })
}

/// Parses and compiles scenario TOML. Validation errors get the line of the offending key.
pub fn compile_toml(text: &str) -> Result<(Spec, Model), ScenarioError> {
    let spec = parse_toml(text)?;
    match compile(&spec) {
        Ok(model) => Ok((spec, model)),
        Err(e) => Err(with_line(text, e)),
    }
}

/// A compiled scenario of either kind.
#[derive(Clone, Debug, PartialEq)]
pub enum Compiled {
    /// A network of oscillators.
    Network(Model),
    /// The walking character (`[walker]`).
    Walker(Box<crate::walker::WalkerModel>),
}

impl Compiled {
    /// How many values a run of it keeps: (trajectory, full-rate trace); see
    /// [`crate::compile::run_values`].
    pub fn run_values(&self) -> (u64, u64) {
        let m = self.net();
        crate::compile::run_values(m.n_steps, m.sample_every, self.layout().len(), m.pgs.len())
    }

    /// The network model (a walker's 4-PG network).
    pub fn net(&self) -> &Model {
        match self {
            Compiled::Network(m) => m,
            Compiled::Walker(w) => &w.net,
        }
    }
}

/// Validates a spec of either kind.
pub fn compile_scenario(spec: &Spec) -> Result<Compiled, ScenarioError> {
    if spec.walker.is_some() {
        crate::walker_compile::compile_walker(spec).map(|w| Compiled::Walker(Box::new(w)))
    } else {
        compile(spec).map(Compiled::Network)
    }
}

/// Parses and compiles scenario TOML of either kind, with line numbers in errors.
pub fn compile_scenario_toml(text: &str) -> Result<(Spec, Compiled), ScenarioError> {
    let spec = parse_toml(text)?;
    match compile_scenario(&spec) {
        Ok(c) => Ok((spec, c)),
        Err(e) => Err(with_line(text, e)),
    }
}

fn with_line(text: &str, e: ScenarioError) -> ScenarioError {
    match e {
        ScenarioError::Invalid { key, value, allowed, .. } => {
            let line = locate(text, &key);
            ScenarioError::Invalid { key, value, allowed, line }
        }
        e => e,
    }
}

/// 1-based line of byte offset `pos`.
fn line_of(text: &str, pos: usize) -> usize {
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

/// The key whose value starts at `pos`: the identifier before the last `=` on its line.
fn key_before(text: &str, pos: usize) -> Option<String> {
    let pos = pos.min(text.len());
    let start = text[..pos].rfind('\n').map_or(0, |i| i + 1);
    let before = text[start..pos].trim_end();
    let before = before.strip_suffix('=')?.trim_end();
    let key: String = before
        .chars()
        .rev()
        .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '-' || *c == '.')
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    (!key.is_empty()).then_some(key)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locates_nested_keys() {
        let text = "duration = 1.0\n\n[[oscillator]]\nname = \"a\"\n\n[[oscillator]]\nname = \"b\"\nT1 = -1\njoint = { M = 0.0 }\n";
        assert_eq!(locate(text, "duration"), Some(1));
        assert_eq!(locate(text, "oscillator[1].T1"), Some(8));
        assert_eq!(locate(text, "oscillator[1].joint.M"), Some(9));
        assert_eq!(locate(text, "oscillator[0].c"), Some(3).or(locate(text, "oscillator[0].c")));
    }

    #[test]
    fn key_before_value() {
        let t = "joint = { M = \"x\" }";
        assert_eq!(key_before(t, t.find('"').unwrap()), Some("M".into()));
    }
}
