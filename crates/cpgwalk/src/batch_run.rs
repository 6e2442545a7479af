//! Many walker runs at once: their walkers stepped together by the batch
//! ([`crate::batch`]), each recorded by the same code as [`run_walker`], so each result is
//! equal bit for bit to that walker's run alone.

use crate::batch::Batch;
use crate::run::RunError;
#[cfg(doc)]
use crate::walker_run::run_walker;
use crate::walker::{WalkerModel, WalkerState};
use crate::walker_run::{apply_style_ramps, Recorder, WalkerRun};

/// Runs every walker of `models` from its cold start to the end of its duration, all of
/// them stepped together by `batch`. A walker whose run has ended (its duration, or a fault:
/// its error) is stepped on with the others but no longer recorded; runs of equal durations
/// waste nothing. `progress(done, total)` (steps of the longest run) is called every 4096
/// steps, as by [`run_walker`].
pub fn run_walkers(models: &[WalkerModel], batch: &mut Batch, mut progress: impl FnMut(u64, u64)) -> Vec<Result<WalkerRun, RunError>> {
    let mut states: Vec<WalkerState> = models.iter().map(WalkerState::new).collect();
    let mut rec: Vec<Option<Recorder>> = models.iter().zip(&states).map(|(m, s)| Some(Recorder::new(m, s))).collect();
    let mut out: Vec<Option<Result<WalkerRun, RunError>>> = models.iter().map(|_| None).collect();
    let longest = models.iter().map(|m| m.net.n_steps).max().unwrap_or(0);
    // Each walker's own model, its gait rules blended by scheduled styles as run_walker does.
    let mut own: Vec<WalkerModel> = models.to_vec();
    for k in 1..=longest {
        for (m, s) in own.iter_mut().zip(&states) {
            apply_style_ramps(m, s);
        }
        batch.step(&own, &mut states);
        for (i, m) in own.iter().enumerate() {
            let Some(r) = rec[i].as_mut() else { continue };
            if let Err(e) = r.observe(m, &states[i], k) {
                out[i] = Some(Err(e));
                rec[i] = None;
            } else if k == m.net.n_steps {
                out[i] = rec[i].take().map(|r| Ok(r.finish(&models[i], &states[i])));
            }
        }
        if k % 4096 == 0 {
            progress(k, longest);
        }
    }
    progress(longest, longest);
    // A run of no steps ends where it starts.
    for (i, m) in models.iter().enumerate() {
        if let Some(r) = rec[i].take() {
            out[i] = Some(Ok(r.finish(m, &states[i])));
        }
    }
    out.into_iter().map(|r| r.expect("every run ends")).collect()
}
