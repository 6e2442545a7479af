//! The disturbances of a model as piecewise-constant sums per PG, so that a step looks up the
//! value acting on a PG in O(log D) instead of scanning all D disturbances (100 000
//! disturbances made every step scan 100 000 entries).
//!
//! Each segment's value is summed over the disturbances active on it in file order, exactly as
//! the scan summed them, so the sums (and so every output) are bit-identical to the scan's.

use std::collections::BTreeSet;

/// A constant value added to `f` of one PG for `start_step <= n < end_step`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisturbanceModel {
    /// Index in the scenario's `[[disturbance]]` list.
    pub source: usize,
    /// Target PG index.
    pub pg: usize,
    /// Start time, s.
    pub start: f64,
    /// End time, s.
    pub end: f64,
    /// First step index at which it acts.
    pub start_step: u64,
    /// First step index at which it no longer acts.
    pub end_step: u64,
    /// Value added to `f` (rad).
    pub value: f64,
}

/// Per PG, the steps at which the sum of its active disturbances changes, and the sum from
/// each such step on. Built once by `compile`, read by every step; never changes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DisturbanceIndex {
    /// Segments of PG `i` are `from[start[i]..start[i + 1]]` / `value[..]`, sorted by step.
    start: Vec<usize>,
    from: Vec<u64>,
    value: Vec<f64>,
}

impl DisturbanceIndex {
    /// Indexes `ds` for a model of `n_pg` PGs.
    pub fn new(ds: &[DisturbanceModel], n_pg: usize) -> Self {
        let mut by_pg: Vec<Vec<usize>> = vec![Vec::new(); n_pg];
        for (k, d) in ds.iter().enumerate() {
            by_pg[d.pg].push(k);
        }
        let mut ix = DisturbanceIndex { start: vec![0], from: Vec::new(), value: Vec::new() };
        for list in &by_pg {
            ix.push_pg(ds, list);
            ix.start.push(ix.from.len());
        }
        ix
    }

    /// Sweeps the start and end steps of one PG's disturbances (`list`, file order).
    fn push_pg(&mut self, ds: &[DisturbanceModel], list: &[usize]) {
        // (step, is_end, index): at one step, starts come before ends, so a disturbance with
        // start = end never counts, as in the scan's `start <= n < end`.
        let mut events: Vec<(u64, bool, usize)> = list.iter().flat_map(|&k| [(ds[k].start_step, false, k), (ds[k].end_step, true, k)]).collect();
        events.sort_unstable();
        let mut active = BTreeSet::new();
        let mut i = 0;
        while i < events.len() {
            let step = events[i].0;
            while i < events.len() && events[i].0 == step {
                let (_, end, k) = events[i];
                if end {
                    active.remove(&k);
                } else {
                    active.insert(k);
                }
                i += 1;
            }
            self.from.push(step);
            self.value.push(active.iter().map(|&k| ds[k].value).sum());
        }
    }

    /// Sum of the disturbances acting on PG `pg` during step `n` (the empty sum when none).
    pub fn at(&self, pg: usize, n: u64) -> f64 {
        let (a, b) = (self.start[pg], self.start[pg + 1]);
        let from = &self.from[a..b];
        match from.partition_point(|&s| s <= n) {
            0 => std::iter::empty::<f64>().sum(),
            j => self.value[a + j - 1],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn scan(ds: &[DisturbanceModel], pg: usize, n: u64) -> f64 {
        ds.iter().filter(|d| d.pg == pg && d.start_step <= n && n < d.end_step).map(|d| d.value).sum()
    }

    proptest! {
        /// The index gives bit for bit the scan's sum, for overlapping, touching and empty
        /// windows on several PGs.
        #[test]
        fn index_equals_scan(raw in proptest::collection::vec((0usize..3, 0u64..50, 0u64..20, -1.0f64..1.0), 0..40)) {
            let ds: Vec<DisturbanceModel> = raw.iter().enumerate().map(|(source, &(pg, s, len, value))| DisturbanceModel {
                source, pg, start: 0.0, end: 0.0, start_step: s, end_step: s + len, value,
            }).collect();
            let ix = DisturbanceIndex::new(&ds, 3);
            for pg in 0..3 {
                for n in 0..80 {
                    prop_assert_eq!(ix.at(pg, n).to_bits(), scan(&ds, pg, n).to_bits(), "pg {} step {}", pg, n);
                }
            }
        }
    }
}
