//! Parsing a large scenario in pieces, so that memory stays a few times the text's size.
//!
//! The TOML parser tokenises a whole text and builds a tree of it before the scenario is read,
//! about 40–70 times the text's size. A large scenario is large because of its top-level
//! arrays of tables (`[[oscillator]]`, `[[coupling]]`, `[[disturbance]]`, `[[schedule]]`), so a
//! text longer than [`WHOLE_UP_TO`] is cut at its table headers: the elements of those arrays
//! (each its `[[X]]` header, its keys and any `[X.…]` subtables up to the next other header)
//! are parsed in small batches and kept as their specs (`scenario_batches.rs`), and
//! everything else (the rest, at most [`MAX_REST`] bytes) is parsed as one text. Errors carry
//! the line in the whole text and the element's own index (`coupling[51234].w`). See
//! docs/reliability.md.

use crate::error::ScenarioError;
pub use crate::scenario_batches::{relocate, ARRAYS};
use crate::scenario_batches::Batcher;
use crate::spec::Spec;
use toml_parser::lexer::TokenKind as K;

/// Texts up to this many bytes are parsed whole, as one TOML document.
pub const WHOLE_UP_TO: usize = 256 << 10;
/// In a text parsed in pieces, the bytes outside the top-level arrays of tables, at most.
pub const MAX_REST: usize = 256 << 10;
/// In a text parsed in pieces, the bytes of one element of an array of tables, at most.
pub const MAX_ELEMENT: usize = 64 << 10;
/// Texts up to this many bytes may fall back to a whole parse when their pieces cannot be
/// read apart (an array given both as `[[X]]` tables and in another form).
pub const FALLBACK_UP_TO: usize = 8 << 20;

/// What a table header line starts.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Header {
    /// `[[X]]`: a new element of `ARRAYS[k]`.
    Element(usize),
    /// `[X.y]`, `[[X.y]]` or `[X]`: part of the last element of `ARRAYS[k]`.
    Sub(usize),
    /// Any other table.
    Other,
}

/// Classifies a header line (from its `[` to the end of the line). No allocation: it runs on
/// every header line of a large text (a million of them for 1000 PGs all-to-all).
fn classify(line: &str) -> Header {
    if line.contains(['"', '\'']) {
        return Header::Other; // quoted keys: read with the rest (a clash is found there)
    }
    let code = line.split('#').next().unwrap_or("");
    // The first bytes without blanks (enough to tell the arrays apart) and how many there are.
    let (mut head, mut len) = ([0u8; 32], 0usize);
    for b in code.bytes().filter(|b| !matches!(b, b' ' | b'\t' | b'\r')) {
        if len < head.len() {
            head[len] = b;
        }
        len += 1;
    }
    let s = &head[..len.min(head.len())];
    for (k, name) in ARRAYS.iter().enumerate() {
        let name = name.as_bytes();
        let after = |open: &[u8]| s.strip_prefix(open).and_then(|r| r.strip_prefix(name));
        if after(b"[[").is_some_and(|r| r == b"]]") && len == name.len() + 4 {
            return Header::Element(k);
        }
        if after(b"[").is_some_and(|r| (r == b"]" && len == name.len() + 2) || r.first() == Some(&b'.')) || after(b"[[").is_some_and(|r| r.first() == Some(&b'.')) {
            return Header::Sub(k);
        }
    }
    Header::Other
}

/// A byte range of the text: the rest (`kind == None`) or one element of `ARRAYS[k]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// `None`: the rest; `Some(k)`: an element of `ARRAYS[k]`.
    pub kind: Option<usize>,
    /// First byte (a line start).
    pub start: usize,
    /// One past the last byte (a line start, or the end of the text).
    pub end: usize,
}

/// Calls `f` with each piece of `text` in order; the pieces cover it. Returns `false` when a
/// subtable of an array follows something other than that array's element (the pieces then
/// cannot be read apart). Headers are found from the tokens: a `[` first on a line, outside
/// any bracket, strings included.
pub fn pieces(text: &str, mut f: impl FnMut(Piece) -> Result<(), ScenarioError>) -> Result<bool, ScenarioError> {
    let (mut depth, mut at_line_start, mut in_header, mut line_start) = (0usize, true, false, 0usize);
    let mut current = Piece { kind: None, start: 0, end: 0 };
    let mut separable = true;
    for tok in toml_parser::Source::new(text).lex() {
        let span = tok.span();
        match tok.kind() {
            K::Newline => {
                in_header = false;
                at_line_start = depth == 0;
                line_start = span.end();
            }
            K::Whitespace if at_line_start => {}
            _ if in_header => {}
            K::LeftSquareBracket if at_line_start => {
                in_header = true;
                at_line_start = false;
                let line = text[span.start()..].lines().next().unwrap_or("");
                let kind = match (classify(line), current.kind) {
                    (Header::Element(k), _) => Some(Some(k)),
                    (Header::Sub(k), Some(c)) if c == k => None,
                    (Header::Sub(_), _) => {
                        separable = false;
                        Some(None)
                    }
                    (Header::Other, _) => Some(None),
                };
                if let Some(kind) = kind {
                    if kind.is_some() || current.kind.is_some() {
                        current.end = line_start;
                        f(current)?;
                        current = Piece { kind, start: line_start, end: line_start };
                    }
                }
            }
            K::LeftSquareBracket | K::LeftCurlyBracket => {
                depth += 1;
                at_line_start = false;
            }
            K::RightSquareBracket | K::RightCurlyBracket => {
                depth = depth.saturating_sub(1);
                at_line_start = false;
            }
            _ => at_line_start = false,
        }
    }
    current.end = text.len();
    f(current)?;
    Ok(separable)
}

/// Counts the `[[X]]` lines of each array, a capacity hint (it may count lines inside
/// multi-line strings too).
fn count_elements(text: &str) -> [usize; 4] {
    let mut n = [0; 4];
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("[[") {
            if let Header::Element(k) = classify(t) {
                n[k] += 1;
            }
        }
    }
    n
}

/// Counts newlines up to increasing byte offsets: line numbers in one pass.
struct LineCursor<'a> {
    text: &'a [u8],
    pos: usize,
    line: usize,
}

impl LineCursor<'_> {
    /// The 1-based line of byte `pos` (not before the last position asked).
    fn line_at(&mut self, pos: usize) -> usize {
        self.line += self.text[self.pos..pos].iter().filter(|&&b| b == b'\n').count();
        self.pos = pos;
        self.line
    }
}

/// Where each piece of a text parsed in pieces is, for the lines of later (compile) errors.
#[derive(Clone, Debug, Default)]
pub struct Split {
    /// For each array, each element's byte range `(start, end)`.
    pub elements: [Vec<(usize, usize)>; 4],
    /// The rest: every piece that is not an element, in order.
    pub rest: String,
    /// For each piece of the rest: (its first line in `rest`, its first line in the text).
    pub rest_lines: Vec<(usize, usize)>,
    /// Newlines in `rest`.
    pub rest_newlines: usize,
}

impl Split {
    /// The line in the whole text of line `l` of the rest.
    pub fn rest_line(&self, l: usize) -> usize {
        match self.rest_lines.iter().rev().find(|(r, _)| *r <= l) {
            Some((r, w)) => w + (l - r),
            None => l,
        }
    }
}

/// Reads `text` in pieces (see the module doc). `Ok(None)`: the pieces cannot be read apart
/// and the text is small enough to be parsed whole; the caller does that.
pub fn parse_split(text: &str) -> Result<Option<(Spec, Split)>, ScenarioError> {
    let mut batches = Batcher::new(text, count_elements(text));
    let mut split = Split::default();
    let mut lines = LineCursor { text: text.as_bytes(), pos: 0, line: 1 };
    let separable = pieces(text, |p| {
        let first_line = lines.line_at(p.start);
        let body = &text[p.start..p.end];
        let Some(k) = p.kind else {
            // An error here comes after every element before it (any error there first).
            return add_rest(&mut split, body, first_line).or_else(|e| batches.flush().and(Err(e)));
        };
        if body.len() > MAX_ELEMENT {
            batches.flush()?;
            let message = format!("this [[{}]] table is {} bytes; at most {MAX_ELEMENT} bytes are accepted for one element", ARRAYS[k], body.len());
            return Err(ScenarioError::Parse { line: Some(first_line), key: Some(format!("{}[{}]", ARRAYS[k], batches.given(k))), message });
        }
        split.elements[k].push((p.start, p.end));
        batches.element(k, p.start, p.end, first_line)
    })?;
    batches.flush()?;
    let fallback = |why: &str| -> Result<Option<(Spec, Split)>, ScenarioError> {
        if text.len() <= FALLBACK_UP_TO {
            return Ok(None);
        }
        let message = format!("{why}; a scenario over {FALLBACK_UP_TO} bytes must give each of {} only as [[…]] tables, with its subtables right after its element", ARRAYS.join(", "));
        Err(ScenarioError::Parse { line: None, key: None, message })
    };
    if !separable {
        return fallback("a subtable of an array of tables is not right after that array's element");
    }
    let in_rest = |e: ScenarioError| match e {
        ScenarioError::Parse { line, key, message } => ScenarioError::Parse { line: line.map(|l| split.rest_line(l)), key, message },
        e => e,
    };
    // The rest's top-level keys first: an array also named there (even `coupling = []`) is
    // given in two forms, which TOML refuses; the whole parse says how.
    let top: std::collections::BTreeMap<String, serde::de::IgnoredAny> = crate::toml_errors::parse_whole(&split.rest).map_err(in_rest)?;
    if (0..4).any(|k| top.contains_key(ARRAYS[k]) && batches.given(k) > 0) {
        return fallback("an array is given both as [[…]] tables and in another form");
    }
    let mut spec: Spec = crate::toml_errors::parse_whole(&split.rest).map_err(in_rest)?;
    batches.finish(&mut spec)?;
    Ok(Some((spec, split)))
}

/// Appends a piece of the rest, refusing a rest over [`MAX_REST`].
fn add_rest(split: &mut Split, body: &str, first_line: usize) -> Result<(), ScenarioError> {
    if split.rest.len() + body.len() > MAX_REST {
        let message = format!(
            "the scenario's tables and keys other than the arrays of tables {} take more than {MAX_REST} bytes (from about this line); a scenario may be large only through those arrays",
            ARRAYS.map(|a| format!("[[{a}]]")).join(", ")
        );
        return Err(ScenarioError::Parse { line: Some(first_line), key: None, message });
    }
    if !body.is_empty() {
        split.rest_lines.push((split.rest_newlines + 1, first_line));
        split.rest_newlines += body.bytes().filter(|&b| b == b'\n').count();
        split.rest.push_str(body);
    }
    Ok(())
}
