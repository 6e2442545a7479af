//! Names and links of a network: the name index, targets (`"*"`, a name, a list of names)
//! and the `[[coupling]]` tables into directed [`Link`]s, with the duplicate and the
//! excitation checks. Everything here is linear in the number of names and links (a 1000-PG
//! all-to-all network has 999 000 links).

use crate::error::ScenarioError;
use crate::model::Link;
use crate::spec::{CouplingSpec, Spec, Target};
use std::collections::HashMap;

type R<T> = Result<T, ScenarioError>;

/// The PG names of a network with a hash index from name to PG index.
pub(crate) struct Names<'a> {
    list: Vec<&'a str>,
    index: HashMap<&'a str, usize>,
}

impl<'a> Names<'a> {
    /// The index of `names` (unique, as `compile` checked).
    pub(crate) fn new(names: Vec<&'a str>) -> Self {
        let index = names.iter().enumerate().map(|(i, n)| (*n, i)).collect();
        Names { list: names, index }
    }

    /// The name of PG `i`.
    pub(crate) fn name(&self, i: usize) -> &'a str {
        self.list[i]
    }

    /// Number of PGs.
    pub(crate) fn len(&self) -> usize {
        self.list.len()
    }

    /// The PG called `n`, or the error naming `key` and listing the names.
    pub(crate) fn get(&self, key: &str, n: &str) -> R<usize> {
        self.find(n).ok_or_else(|| self.missing(key, n))
    }

    /// The PG called `n`.
    pub(crate) fn find(&self, n: &str) -> Option<usize> {
        self.index.get(n).copied()
    }

    /// The error for a name `n` at `key` that names no PG.
    pub(crate) fn missing(&self, key: &str, n: &str) -> ScenarioError {
        ScenarioError::invalid(key, format!("\"{n}\""), format!("must name an oscillator: one of {}, or \"*\"", self.list.join(", ")))
    }
}

/// Resolves a target (name, list of names or `"*"`) to PG indices.
pub(crate) fn resolve_target(key: &str, t: &Target, names: &[&str]) -> R<Vec<usize>> {
    resolve_in(key, t, &Names::new(names.to_vec()))
}

/// [`resolve_target`] with a prebuilt index.
pub(crate) fn resolve_in(key: &str, t: &Target, names: &Names) -> R<Vec<usize>> {
    let out = match t {
        Target::One(s) if s == "*" => (0..names.len()).collect(),
        Target::One(s) => vec![names.get(key, s)?],
        Target::Many(v) if v.is_empty() => return Err(ScenarioError::invalid(key, "[]", "must name at least one oscillator")),
        Target::Many(v) => {
            let mut out = Vec::new();
            for s in v {
                let i = names.get(key, s)?;
                if out.contains(&i) {
                    return Err(ScenarioError::invalid(key, format!("\"{s}\""), "is listed twice"));
                }
                out.push(i);
            }
            out
        }
    };
    Ok(out)
}

/// The directed links of the `[[coupling]]` tables, in file order (a symmetric one expands
/// into its link and the reverse).
pub(crate) fn compile_links(spec: &Spec, names: &Names) -> R<Vec<Link>> {
    let mut links: Vec<(Link, usize)> = Vec::with_capacity(spec.couplings.len());
    // (from, to) → the coupling that made the link: duplicates found by hashing.
    let mut made: HashMap<(usize, usize), usize> = HashMap::with_capacity(spec.couplings.len());
    for (j, c) in spec.couplings.iter().enumerate() {
        let (from, to) = ends(j, c, names)?;
        // The key is formatted only for the error: a million links make a million keys.
        let (lo, hi) = crate::limits::W_RANGE;
        let w = if c.w.is_finite() && c.w >= lo && c.w <= hi { c.w } else { crate::limits::in_range(&format!("coupling[{j}].w"), c.w, (lo, hi), "")? };
        let mut add = |l: Link| -> R<()> {
            if let Some(prev) = made.insert((l.from, l.to), j) {
                return Err(ScenarioError::invalid(
                    format!("coupling[{j}].to"),
                    format!("\"{}\"", names.name(l.to)),
                    format!("duplicate link {} -> {} (already made by coupling[{prev}])", names.name(l.from), names.name(l.to)),
                ));
            }
            links.push((l, j));
            Ok(())
        };
        add(Link { from, to, w })?;
        if c.symmetric.unwrap_or(false) {
            add(Link { from: to, to: from, w })?;
        }
    }
    check_excitation(&links, names)?;
    Ok(links.into_iter().map(|(l, _)| l).collect())
}

/// The PG indices of a coupling's `from` and `to`: each one name, not `"*"`, and not the same.
fn ends(j: usize, c: &CouplingSpec, names: &Names) -> R<(usize, usize)> {
    let key = |k: &str| format!("coupling[{j}].{k}");
    if c.from == "*" || c.to == "*" {
        return Err(ScenarioError::invalid(key(if c.from == "*" { "from" } else { "to" }), "\"*\"", "must name one oscillator"));
    }
    let from = names.find(&c.from).ok_or_else(|| names.missing(&key("from"), &c.from))?;
    let to = names.find(&c.to).ok_or_else(|| names.missing(&key("to"), &c.to))?;
    if from == to {
        return Err(ScenarioError::invalid(key("to"), format!("\"{}\"", c.to), "must differ from `from` (no self-coupling; use W for that)"));
    }
    Ok((from, to))
}

/// Boundedness: every term of dx/dt but the excitatory couplings pulls x down, so with
/// Σ w⁺ < 1 into every PG the firing rates stay bounded; at exactly 1 the adaptation
/// keeps them bounded (two PGs at w = +1 lock in phase with amplitude 1.24 rad). Above,
/// the network can grow without bound (a symmetric pair at w = +2 reaches 1e268 in 60 s).
/// One pass sums the positive weights into each PG (in file order) and notes the last one.
fn check_excitation(links: &[(Link, usize)], names: &Names) -> R<()> {
    let mut excit = vec![0.0_f64; names.len()];
    let mut last: Vec<Option<(Link, usize)>> = vec![None; names.len()];
    for &(l, j) in links.iter().filter(|(l, _)| l.w > 0.0) {
        excit[l.to] += l.w;
        last[l.to] = Some((l, j));
    }
    for (to, &sum) in excit.iter().enumerate() {
        if sum > 1.0 + 1e-12 {
            let (l, j) = last[to].unwrap_or((links[0].0, 0));
            return Err(ScenarioError::invalid(
                format!("coupling[{j}].w"),
                l.w,
                format!("excitatory input into '{}' sums to {sum} > 1: the network could grow without bound (keep the positive weights into each oscillator at a total of 1 or less)", names.name(to)),
            ));
        }
    }
    Ok(())
}
