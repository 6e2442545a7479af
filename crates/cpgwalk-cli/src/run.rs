//! `cpgwalk run`.

use crate::{load, Failure};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::Path;
use std::time::{Duration, Instant};

/// A progress bar on stderr that appears only once a run has taken more than a second (or
/// `CPGWALK_PROGRESS_AFTER` seconds), and only when stderr is a terminal.
struct Progress {
    bar: ProgressBar,
    start: Instant,
    after: Duration,
    shown: bool,
}

impl Progress {
    fn new(total: u64) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {percent:>3}% {pos}/{len} steps, eta {eta}") {
            bar.set_style(style);
        }
        let after = std::env::var("CPGWALK_PROGRESS_AFTER").ok().and_then(|v| v.parse::<f64>().ok()).filter(|v| v.is_finite() && *v >= 0.0).unwrap_or(1.0);
        Progress { bar, start: Instant::now(), after: Duration::from_secs_f64(after), shown: false }
    }

    fn update(&mut self, done: u64) {
        if !self.shown && self.start.elapsed() >= self.after && std::io::stderr().is_terminal() {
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

/// Options of `cpgwalk run`.
pub struct Options {
    pub quiet: bool,
    pub strobe: cpgwalk_export::strobe::StrobeOptions,
    pub png: bool,
    /// `--bvh`, `--glb`, `--gif` and their settings.
    pub anim: crate::anim::AnimOptions,
}

pub fn run(scenario: &Path, out: &Path, opt: &Options) -> Result<(), Failure> {
    if !(opt.strobe.interval.is_finite() && opt.strobe.interval >= 0.001 && opt.strobe.interval <= 60.0) {
        return Err(Failure::input(format!("--strobe-interval = {}: must be from 0.001 to 60 s", opt.strobe.interval)));
    }
    opt.anim.validate()?;
    let (_spec, compiled) = load(scenario)?;
    if opt.anim.any() && matches!(compiled, cpgwalk::Compiled::Network(_)) {
        return Err(Failure::input(format!("{}: {} need a walker scenario (a [walker] table); this is a network of oscillators", scenario.display(), opt.anim.names())));
    }
    let walker = matches!(compiled, cpgwalk::Compiled::Walker(_));
    cpgwalk_export::check_targets(&targets(out, walker, opt)).map_err(|e| Failure::input(e.to_string()))?;
    let render = |e: cpgwalk_export::ExportError| Failure::internal(e.to_string());
    let mut progress = Progress::new(compiled.net().n_steps);
    let (files, summary) = match &compiled {
        cpgwalk::Compiled::Network(model) => {
            let run = cpgwalk::run(model, |done, _| progress.update(done)).map_err(|e| Failure::internal(e.to_string()))?;
            let metrics = cpgwalk::metrics::compute(model, &run);
            let svg = cpgwalk_export::svg::waveforms(model, &run).map_err(render)?;
            let files = vec![
                (out.join("trajectory.csv"), cpgwalk_export::csv::table(&run.columns, &run.data).into_bytes()),
                (out.join("metrics.json"), cpgwalk_export::json::pretty(&metrics).into_bytes()),
                (out.join("waveforms.svg"), svg.into_bytes()),
            ];
            (files, pg_summary(&metrics))
        }
        cpgwalk::Compiled::Walker(model) => {
            let run = cpgwalk::walker_run::run_walker(model, |done, _| progress.update(done)).map_err(|e| Failure::internal(e.to_string()))?;
            let svg = cpgwalk_export::strobe::strobe(model, &run, &opt.strobe).map_err(render)?;
            let csv = cpgwalk_export::csv::table_labeled(&run.columns, &run.data, &[(cpgwalk::walker_run::STANCE_COLUMN, &cpgwalk::walker::FOOT_NAMES)]);
            let mut files = vec![
                (out.join("trajectory.csv"), csv.into_bytes()),
                (out.join("metrics.json"), cpgwalk_export::json::pretty(&run.metrics).into_bytes()),
            ];
            if opt.png {
                files.push((out.join("strobe.png"), cpgwalk_export::png::from_svg(&svg, 1.0).map_err(render)?));
            }
            files.push((out.join("strobe.svg"), svg.into_bytes()));
            files.extend(crate::anim::files(model, &opt.anim)?);
            (files, walker_summary(&run.metrics))
        }
    };
    drop(progress);
    cpgwalk_export::write_files(&files).map_err(|e| if e.is_bad_input() { Failure::input(e.to_string()) } else { Failure::internal(e.to_string()) })?;
    if !opt.quiet {
        let m = compiled.net();
        outln!("{}: {} steps", scenario.display(), m.n_steps);
        crate::emit(&summary);
        for (p, _) in &files {
            outln!("wrote {}", p.display());
        }
    }
    Ok(())
}

/// Every file `cpgwalk run` will write, with the option that names it, checked before the run
/// starts (devices, FIFOs, two outputs on one file: exit 2 at once, not after a long run).
fn targets(out: &Path, walker: bool, opt: &Options) -> Vec<(String, std::path::PathBuf)> {
    let mut names = vec!["trajectory.csv", "metrics.json"];
    match (walker, opt.png) {
        (false, _) => names.push("waveforms.svg"),
        (true, png) => names.extend(if png { &["strobe.png", "strobe.svg"][..] } else { &["strobe.svg"][..] }),
    }
    let mut t: Vec<(String, std::path::PathBuf)> = names.into_iter().map(|n| (format!("--out {n}"), out.join(n))).collect();
    for (flag, path) in [("--bvh", &opt.anim.bvh), ("--glb", &opt.anim.glb), ("--gif", &opt.anim.gif)] {
        if let Some(p) = path {
            t.push((flag.to_string(), p.clone()));
        }
    }
    t
}

fn pg_summary(metrics: &cpgwalk::metrics::Metrics) -> String {
    let mut s = String::new();
    for m in &metrics.oscillators {
        s += &match m.frequency_hz {
            Some(f) => format!("  {:<10} {:.3} Hz  amplitude {:.3} rad  phase {}\n", m.name, f, m.amplitude, fmt_opt(m.phase_deg, "°")),
            None => format!("  {:<10} not oscillating (amplitude {:.3} rad)\n", m.name, m.amplitude),
        };
    }
    for d in &metrics.disturbances {
        s += &format!("  disturbance[{}] on {}: recovered after {} periods, residual phase {}\n", d.index, d.target, fmt_opt(d.recovery_periods, ""), fmt_opt(d.residual_phase_deg, "°"));
    }
    s
}

fn walker_summary(m: &cpgwalk::walker_run::WalkerMetrics) -> String {
    format!(
        "  {} steps ({} steady): step length {} m (cv {}), cadence {} steps/min, speed {:.3} m/s, distance {:.2} m, height gain {:.2} m\n  penetration {:.4} m, stance slip {:.1e} m, backward travel {:.4} m/step, riser hits {}, stalled {}\n",
        m.steps.len(),
        m.steady_steps,
        fmt_opt(m.step_length_m, ""),
        fmt_opt(m.step_length_cv, ""),
        fmt_opt(m.cadence_spm, ""),
        m.speed_mps,
        m.distance_m,
        m.height_gain_m,
        m.max_penetration_m,
        m.max_stance_slip_m,
        m.max_backward_travel_m_per_step,
        m.riser_hits,
        m.stalled
    )
}
fn fmt_opt(v: Option<f64>, unit: &str) -> String {
    v.map(|v| format!("{v:.2}{unit}")).unwrap_or_else(|| "n/a".into())
}
