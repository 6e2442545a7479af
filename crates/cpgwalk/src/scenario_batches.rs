//! The elements of a scenario parsed in pieces ([`crate::scenario_split`]), parsed in batches:
//! runs of elements of one array, each run one TOML text of about [`BATCH_BYTES`], windows of
//! two runs per thread parsed in parallel (rayon; one thread where there are no threads, as in
//! wasm). Results are taken in element order, so the spec and the first error are the same for
//! any number of threads.
//!
//! One TOML parse per element cost about 4.6 µs of set-up each, most of the time of the
//! 999 000 couplings of 1000 PGs all-to-all; a batch of ~150 shares one.

use crate::error::ScenarioError;
use crate::spec::{CouplingSpec, DisturbanceSpec, OscillatorSpec, ScheduleSpec, Spec};
use rayon::prelude::*;
use serde::de::DeserializeOwned;

/// The top-level arrays of tables parsed element by element.
pub const ARRAYS: [&str; 4] = ["oscillator", "coupling", "disturbance", "schedule"];

/// A batch is closed once it holds this many bytes: the TOML parser takes 40–70 times a
/// text's size while it parses it, so a batch takes well under a MB on each thread.
pub const BATCH_BYTES: usize = 8 << 10;
/// Batches parsed in parallel at a time: two per thread (their results are held until they
/// are appended in order, so a window is kept small).
fn window() -> usize {
    2 * rayon::current_num_threads().max(1)
}

/// Elements of one array in a row: a byte range of the whole text.
#[derive(Clone, Copy, Debug)]
struct Batch {
    /// Which array (`ARRAYS[kind]`).
    kind: usize,
    /// First byte in the whole text.
    start: usize,
    /// One past the last byte.
    end: usize,
    /// How many elements.
    count: usize,
    /// The line of `start` in the whole text.
    first_line: usize,
    /// The index in its array of its first element.
    base: usize,
}

/// The elements of one batch.
enum Parsed {
    Oscillators(Vec<OscillatorSpec>),
    Couplings(Vec<CouplingSpec>),
    Disturbances(Vec<DisturbanceSpec>),
    Schedule(Vec<ScheduleSpec>),
}

/// Collects elements into batches, parses them a window at a time, keeps the results.
pub(crate) struct Batcher<'a> {
    text: &'a str,
    oscillators: Vec<OscillatorSpec>,
    couplings: Vec<CouplingSpec>,
    disturbances: Vec<DisturbanceSpec>,
    schedule: Vec<ScheduleSpec>,
    /// The batch being extended.
    open: Option<Batch>,
    /// Closed batches not parsed yet.
    window: Vec<Batch>,
    /// How many batches are parsed in parallel at a time.
    window_size: usize,
    /// Elements of each array given so far (parsed or not).
    given: [usize; 4],
}

impl<'a> Batcher<'a> {
    /// For `text`, with room for `n[k]` elements of each array.
    pub fn new(text: &'a str, n: [usize; 4]) -> Self {
        let (oscillators, couplings) = (Vec::with_capacity(n[0]), Vec::with_capacity(n[1]));
        let (disturbances, schedule) = (Vec::with_capacity(n[2]), Vec::with_capacity(n[3]));
        Batcher { text, oscillators, couplings, disturbances, schedule, open: None, window: Vec::new(), window_size: window(), given: [0; 4] }
    }

    /// Elements of `ARRAYS[k]` given so far: the index of the next one.
    pub fn given(&self, k: usize) -> usize {
        self.given[k]
    }

    /// Adds the element `start..end` of `ARRAYS[k]`, starting on line `first_line`.
    pub fn element(&mut self, k: usize, start: usize, end: usize, first_line: usize) -> Result<(), ScenarioError> {
        self.given[k] += 1;
        if let Some(b) = &mut self.open {
            if b.kind == k && b.end == start && b.end - b.start < BATCH_BYTES {
                b.end = end;
                b.count += 1;
                return Ok(());
            }
        }
        self.close()?;
        self.open = Some(Batch { kind: k, start, end, count: 1, first_line, base: self.given[k] - 1 });
        Ok(())
    }

    /// Closes the open batch; a full window is parsed.
    fn close(&mut self) -> Result<(), ScenarioError> {
        if let Some(b) = self.open.take() {
            self.window.push(b);
        }
        if self.window.len() >= self.window_size {
            self.parse_window()?;
        }
        Ok(())
    }

    /// Parses every element given so far (before an error found later in the text is
    /// reported, so that the first error in the text is the one reported).
    pub fn flush(&mut self) -> Result<(), ScenarioError> {
        self.window.extend(self.open.take());
        self.parse_window()
    }

    /// Parses the window in parallel and appends the results in order; the first error in
    /// element order is returned.
    fn parse_window(&mut self) -> Result<(), ScenarioError> {
        let text = self.text;
        let results: Vec<Result<Parsed, ScenarioError>> = self.window.par_iter().map(|b| parse(text, b)).collect();
        self.window.clear();
        for r in results {
            match r? {
                Parsed::Oscillators(v) => self.oscillators.extend(v),
                Parsed::Couplings(v) => self.couplings.extend(v),
                Parsed::Disturbances(v) => self.disturbances.extend(v),
                Parsed::Schedule(v) => self.schedule.extend(v),
            }
        }
        Ok(())
    }

    /// Parses what is left and moves the arrays into `spec`.
    pub fn finish(mut self, spec: &mut Spec) -> Result<(), ScenarioError> {
        self.flush()?;
        spec.oscillators = shrunk(self.oscillators);
        spec.couplings = shrunk(self.couplings);
        spec.disturbances = shrunk(self.disturbances);
        spec.schedule = shrunk(self.schedule);
        Ok(())
    }
}

fn shrunk<T>(mut v: Vec<T>) -> Vec<T> {
    v.shrink_to_fit();
    v
}

fn parse(text: &str, b: &Batch) -> Result<Parsed, ScenarioError> {
    Ok(match b.kind {
        0 => Parsed::Oscillators(elements(text, b)?),
        1 => match crate::coupling_fast::parse_couplings(&text[b.start..b.end], b.count) {
            Some(v) if v.len() == b.count => Parsed::Couplings(v),
            _ => Parsed::Couplings(elements(text, b)?),
        },
        2 => Parsed::Disturbances(elements(text, b)?),
        _ => Parsed::Schedule(elements(text, b)?),
    })
}

/// Parses the `b.count` elements `[[X]] … [[X]] …` of batch `b` as elements `b.base…` of
/// `ARRAYS[b.kind]`; errors name the line in the whole text and the element's own index.
fn elements<T: DeserializeOwned>(text: &str, b: &Batch) -> Result<Vec<T>, ScenarioError> {
    let name = ARRAYS[b.kind];
    let parsed = crate::toml_errors::parse_whole::<std::collections::BTreeMap<String, Vec<T>>>(&text[b.start..b.end]);
    let v = parsed.map_err(|e| relocate(e, b.first_line, name, b.base))?.remove(name).unwrap_or_default();
    if v.len() != b.count {
        let key = Some(format!("{name}[{}]", b.base + v.len()));
        return Err(ScenarioError::Parse { line: Some(b.first_line), key, message: "an empty element".into() });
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
