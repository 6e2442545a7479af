//! `cpgwalk run`.

use crate::{load, Failure};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::Path;
use std::time::{Duration, Instant};

/// A progress bar on stderr that appears only once a run has taken more than a second, and
/// only when stderr is a terminal.
struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: bool,
}

impl Progress {
    fn new(total: u64) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {percent:>3}% {pos}/{len} steps, eta {eta}") {
            bar.set_style(style);
        }
        Progress { bar, start: Instant::now(), shown: false }
    }

    fn update(&mut self, done: u64) {
        if !self.shown && self.start.elapsed() > Duration::from_secs(1) && std::io::stderr().is_terminal() {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
        self.bar.set_position(done);
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}

pub fn run(scenario: &Path, out: &Path, quiet: bool) -> Result<(), Failure> {
    let (_spec, model) = load(scenario)?;
    let mut progress = Progress::new(model.n_steps);
    let run = cpgwalk::run(&model, |done, _| progress.update(done)).map_err(|e| Failure::internal(e.to_string()))?;
    drop(progress);
    let metrics = cpgwalk::metrics::compute(&model, &run);
    let svg = cpgwalk_export::svg::waveforms(&model, &run).map_err(|e| Failure::internal(e.to_string()))?;
    let files = vec![
        (out.join("trajectory.csv"), cpgwalk_export::csv::table(&run.columns, &run.data).into_bytes()),
        (out.join("metrics.json"), cpgwalk_export::json::pretty(&metrics).into_bytes()),
        (out.join("waveforms.svg"), svg.into_bytes()),
    ];
    cpgwalk_export::write_files(&files).map_err(|e| Failure::input(e.to_string()))?;
    if !quiet {
        println!("{}: {} steps, {} rows", scenario.display(), model.n_steps, run.rows());
        for m in &metrics.oscillators {
            match m.frequency_hz {
                Some(f) => println!("  {:<10} {:.3} Hz  amplitude {:.3} rad  phase {}", m.name, f, m.amplitude, fmt_opt(m.phase_deg, "°")),
                None => println!("  {:<10} not oscillating (amplitude {:.3} rad)", m.name, m.amplitude),
            }
        }
        for d in &metrics.disturbances {
            println!("  disturbance[{}] on {}: recovered after {} periods, residual phase {}", d.index, d.target, fmt_opt(d.recovery_periods, ""), fmt_opt(d.residual_phase_deg, "°"));
        }
        for (p, _) in &files {
            println!("wrote {}", p.display());
        }
    }
    Ok(())
}

fn fmt_opt(v: Option<f64>, unit: &str) -> String {
    v.map(|v| format!("{v:.2}{unit}")).unwrap_or_else(|| "n/a".into())
}
