//! Parsing a large scenario in pieces, so that memory stays a few times the text's size.
//!
//! The TOML parser tokenises a whole text and builds a tree of it before the scenario is read,
//! about 40–70 times the text's size. A large scenario is large because of its top-level
//! arrays of tables (`[[oscillator]]`, `[[coupling]]`, `[[disturbance]]`, `[[schedule]]`), so a
//! text longer than [`WHOLE_UP_TO`] is cut at its table headers: each element of those arrays
//! (its `[[X]]` header, its keys and any `[X.…]` subtables up to the next other header) is
//! parsed alone and kept as its spec, and everything else (the rest, at most [`MAX_REST`]
//! bytes) is parsed as one text. Errors carry the line in the whole text and the element's own
//! index (`coupling[51234].w`). See docs/reliability.md.

use crate::error::ScenarioError;
use crate::spec::Spec;
use serde::de::DeserializeOwned;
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
/// The top-level arrays of tables parsed element by element.
pub const ARRAYS: [&str; 4] = ["oscillator", "coupling", "disturbance", "schedule"];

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

/// Classifies a header line (from its `[` to the end of the line).
fn classify(line: &str) -> Header {
    if line.contains(['"', '\'']) {
        return Header::Other; // quoted keys: read with the rest (a clash is found there)
    }
    let code = line.split('#').next().unwrap_or("");
    let s: String = code.chars().filter(|c| !matches!(c, ' ' | '\t' | '\r')).collect();
    for (k, name) in ARRAYS.iter().enumerate() {
        if s == format!("[[{name}]]") {
            return Header::Element(k);
        }
        if s == format!("[{name}]") || s.starts_with(&format!("[{name}.")) || s.starts_with(&format!("[[{name}.")) {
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

/// The elements read so far, in order.
#[derive(Default)]
struct Arrays {
    oscillators: Vec<crate::spec::OscillatorSpec>,
    couplings: Vec<crate::spec::CouplingSpec>,
    disturbances: Vec<crate::spec::DisturbanceSpec>,
    schedule: Vec<crate::spec::ScheduleSpec>,
}

impl Arrays {
    fn with_capacity(n: [usize; 4]) -> Self {
        Arrays { oscillators: Vec::with_capacity(n[0]), couplings: Vec::with_capacity(n[1]), disturbances: Vec::with_capacity(n[2]), schedule: Vec::with_capacity(n[3]) }
    }

    fn len(&self, k: usize) -> usize {
        [self.oscillators.len(), self.couplings.len(), self.disturbances.len(), self.schedule.len()][k]
    }

    /// Parses `batch` (elements of `ARRAYS[k]` in a row) and appends them.
    fn push(&mut self, k: usize, text: &str, batch: &Batch) -> Result<(), ScenarioError> {
        let base = self.len(k);
        match k {
            0 => self.oscillators.extend(elements(text, k, base, batch)?),
            1 => self.couplings.extend(elements(text, k, base, batch)?),
            2 => self.disturbances.extend(elements(text, k, base, batch)?),
            _ => self.schedule.extend(elements(text, k, base, batch)?),
        }
        Ok(())
    }
}

/// Elements of one array in a row, parsed as one text: one TOML parse for many elements
/// (a parse of each alone cost about 4.6 µs of set-up per element, most of the time of
/// 999 000 couplings), within [`BATCH_BYTES`] (plus one element) so that memory stays small.
#[derive(Clone, Copy, Debug)]
struct Batch {
    /// Which array.
    kind: usize,
    /// First byte in the whole text.
    start: usize,
    /// One past the last byte.
    end: usize,
    /// How many elements.
    count: usize,
    /// The line of `start` in the whole text.
    first_line: usize,
}

/// A batch is closed once it holds this many bytes: the TOML parser takes 40–70 times a
/// text's size while it parses it, so a batch takes at most a few MB.
pub const BATCH_BYTES: usize = 8 << 10;

/// Parses the `batch.count` elements `[[X]] … [[X]] …` of `text` as elements `base…` of
/// `ARRAYS[k]`; errors name the line in the whole text and the element's own index.
fn elements<T: DeserializeOwned>(text: &str, k: usize, base: usize, batch: &Batch) -> Result<Vec<T>, ScenarioError> {
    let name = ARRAYS[k];
    let mut map: std::collections::BTreeMap<String, Vec<T>> = crate::toml_errors::parse_whole(text).map_err(|e| relocate(e, batch.first_line, name, base))?;
    let v = map.remove(name).unwrap_or_default();
    if v.len() != batch.count {
        let key = Some(format!("{name}[{}]", base + v.len()));
        return Err(ScenarioError::Parse { line: Some(batch.first_line), key, message: "an empty element".into() });
    }
    Ok(v)
}

/// An error found in a piece, moved to the whole text: lines shifted, `X[j]` → `X[base + j]`.
pub fn relocate(e: ScenarioError, first_line: usize, name: &str, base: usize) -> ScenarioError {
    let shift = |line: Option<usize>| line.map(|l| l + first_line - 1);
    let rename = |key: String| {
        let index = key.strip_prefix(name).and_then(|r| r.strip_prefix('[')).and_then(|r| r.split_once(']'));
        match index.and_then(|(j, rest)| Some((j.parse::<usize>().ok()?, rest))) {
            Some((j, rest)) => format!("{name}[{}]{rest}", base + j),
            None => key,
        }
    };
    match e {
        ScenarioError::Parse { line, key, message } => ScenarioError::Parse { line: shift(line), key: key.map(rename), message },
        ScenarioError::Invalid { key, value, allowed, line } => ScenarioError::Invalid { key: rename(key), value, allowed, line: shift(line) },
    }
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
    let mut arrays = Arrays::with_capacity(count_elements(text));
    let mut split = Split::default();
    let mut lines = LineCursor { text: text.as_bytes(), pos: 0, line: 1 };
    let mut batch: Option<Batch> = None;
    let flush = |arrays: &mut Arrays, batch: &mut Option<Batch>| match batch.take() {
        Some(b) => arrays.push(b.kind, &text[b.start..b.end], &b),
        None => Ok(()),
    };
    let separable = pieces(text, |p| {
        let first_line = lines.line_at(p.start);
        let body = &text[p.start..p.end];
        let Some(k) = p.kind else {
            flush(&mut arrays, &mut batch)?;
            return add_rest(&mut split, body, first_line);
        };
        let i = arrays.len(k) + batch.filter(|b| b.kind == k).map_or(0, |b| b.count);
        if body.len() > MAX_ELEMENT {
            let message = format!("this [[{}]] table is {} bytes; at most {MAX_ELEMENT} bytes are accepted for one element", ARRAYS[k], body.len());
            return Err(ScenarioError::Parse { line: Some(first_line), key: Some(format!("{}[{i}]", ARRAYS[k])), message });
        }
        split.elements[k].push((p.start, p.end));
        match &mut batch {
            Some(b) if b.kind == k && b.end == p.start && b.end - b.start < BATCH_BYTES => {
                b.end = p.end;
                b.count += 1;
                Ok(())
            }
            _ => {
                flush(&mut arrays, &mut batch)?;
                batch = Some(Batch { kind: k, start: p.start, end: p.end, count: 1, first_line });
                Ok(())
            }
        }
    })?;
    flush(&mut arrays, &mut batch)?;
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
    if (0..4).any(|k| top.contains_key(ARRAYS[k]) && arrays.len(k) > 0) {
        return fallback("an array is given both as [[…]] tables and in another form");
    }
    let mut spec: Spec = crate::toml_errors::parse_whole(&split.rest).map_err(in_rest)?;
    move_arrays(&mut spec, arrays);
    Ok(Some((spec, split)))
}

fn move_arrays(spec: &mut Spec, mut a: Arrays) {
    a.oscillators.shrink_to_fit();
    a.couplings.shrink_to_fit();
    a.disturbances.shrink_to_fit();
    a.schedule.shrink_to_fit();
    spec.oscillators = a.oscillators;
    spec.couplings = a.couplings;
    spec.disturbances = a.disturbances;
    spec.schedule = a.schedule;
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
