//! Scenario text (TOML) → [`Spec`] → [`Model`], with line numbers in every error.
//!
//! Parsing text is not IO: the caller reads the file.

use crate::compile::compile;
use crate::error::ScenarioError;
use crate::model::Model;
use crate::scenario_split::Split;
pub use crate::toml_errors::locate;
use crate::toml_errors::{line_of, parse_whole};
use crate::spec::Spec;

/// The largest scenario text accepted, bytes (64 MiB). Checked before parsing. A text over
/// 256 KiB is parsed in pieces ([`crate::scenario_split`]), within about 4 times its size;
/// the cap then bounds memory to a few hundred MB. The largest network the format allows,
/// 1000 PGs linked all-to-all by 999 000 `[[coupling]]` tables, is about 50 MB.
pub const MAX_SCENARIO_BYTES: usize = 64 << 20;

/// Checks raw scenario bytes before parsing: at most [`MAX_SCENARIO_BYTES`], and valid UTF-8
/// (an error names the line and the byte offset of the first invalid byte).
pub fn scenario_text(bytes: &[u8]) -> Result<&str, ScenarioError> {
    check_size(bytes.len())?;
    std::str::from_utf8(bytes).map_err(|e| {
        let at = e.valid_up_to();
        let line = bytes[..at].iter().filter(|&&b| b == b'\n').count() + 1;
        let col = at - bytes[..at].iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1) + 1;
        let message = format!("invalid UTF-8 at byte {at} (column {col} of the line, counted in bytes): byte 0x{:02x}; scenario files must be UTF-8 text", bytes[at]);
        ScenarioError::Parse { line: Some(line), key: None, message }
    })
}

fn check_size(len: usize) -> Result<(), ScenarioError> {
    if len > MAX_SCENARIO_BYTES {
        let message = format!("the scenario is {len} bytes; at most {MAX_SCENARIO_BYTES} bytes ({} MiB) are accepted", MAX_SCENARIO_BYTES >> 20);
        return Err(ScenarioError::Parse { line: None, key: None, message });
    }
    Ok(())
}

/// Parses scenario TOML into a [`Spec`] (syntax, unknown keys, types, required keys). Errors
/// name the dotted path of the key (`oscillator[1].joint.M`) and its line.
pub fn parse_toml(text: &str) -> Result<Spec, ScenarioError> {
    parse_located(text).map(|(spec, _)| spec)
}

/// [`parse_toml`], and where the pieces of a text parsed in pieces are (`None`: parsed whole).
fn parse_located(text: &str) -> Result<(Spec, Option<Split>), ScenarioError> {
    check_size(text.len())?;
    if text.len() > crate::scenario_split::WHOLE_UP_TO {
        if let Some((spec, split)) = crate::scenario_split::parse_split(text)? {
            return Ok((spec, Some(split)));
        }
    }
    parse_whole(text).map(|spec| (spec, None))
}

/// Parses `text` in pieces whatever its size (tests compare it with the whole parse); `None`
/// when the pieces cannot be read apart.
#[doc(hidden)]
pub fn parse_toml_in_pieces(text: &str) -> Result<Option<Spec>, ScenarioError> {
    crate::scenario_split::parse_split(text).map(|r| r.map(|(spec, _)| spec))
}

/// Parses `text` as one TOML document whatever its size (tests compare it with the pieces).
#[doc(hidden)]
pub fn parse_toml_whole(text: &str) -> Result<Spec, ScenarioError> {
    parse_whole(text)
}

/// Parses and compiles scenario TOML. Validation errors get the line of the offending key.
pub fn compile_toml(text: &str) -> Result<(Spec, Model), ScenarioError> {
    let (spec, split) = parse_located(text)?;
    match compile(&spec) {
        Ok(model) => Ok((spec, model)),
        Err(e) => Err(with_line(text, split.as_ref(), e)),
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
    let (spec, split) = parse_located(text)?;
    match compile_scenario(&spec) {
        Ok(c) => Ok((spec, c)),
        Err(e) => Err(with_line(text, split.as_ref(), e)),
    }
}

fn with_line(text: &str, split: Option<&Split>, e: ScenarioError) -> ScenarioError {
    match e {
        ScenarioError::Invalid { key, value, allowed, .. } => {
            let line = match split {
                None => locate(text, &key),
                Some(s) => locate_split(text, s, &key),
            };
            ScenarioError::Invalid { key, value, allowed, line }
        }
        e => e,
    }
}

/// [`locate`] in a text parsed in pieces: `X[i]…` in element `i`'s own text, anything else in
/// the rest; the line is the whole text's.
fn locate_split(text: &str, split: &Split, key: &str) -> Option<usize> {
    for (k, name) in crate::scenario_split::ARRAYS.iter().enumerate() {
        let Some(rest) = key.strip_prefix(&format!("{name}[")) else { continue };
        let (index, tail) = rest.split_once(']')?;
        let &(start, end) = split.elements[k].get(index.parse::<usize>().ok()?)?;
        let first_line = line_of(text, start);
        return locate(&text[start..end], &format!("{name}[0]{tail}")).map(|l| l + first_line - 1);
    }
    locate(&split.rest, key).map(|l| split.rest_line(l))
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

}
