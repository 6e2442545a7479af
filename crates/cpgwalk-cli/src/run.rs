//! `cpgwalk run`.

use crate::{load, Failure};
use crate::progress::Progress;
use std::path::{Path, PathBuf};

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
    let (_spec, mut compiled) = load(scenario)?;
    crate::fault_hook::apply(&mut compiled);
    if opt.anim.any() && matches!(compiled, cpgwalk::Compiled::Network(_)) {
        return Err(Failure::input(format!("{}: {} need a walker scenario (a [walker] table); this is a network of oscillators", scenario.display(), opt.anim.names())));
    }
    let walker = matches!(compiled, cpgwalk::Compiled::Walker(_));
    let targets = targets(out, walker, opt);
    cpgwalk_export::check_targets(&targets).map_err(|e| Failure::input(e.to_string()))?;
    // Each file is streamed into its temporary name as soon as it is made; all are moved into
    // place together at the end (nothing is left if the run fails on the way).
    let paths: Vec<PathBuf> = targets.into_iter().map(|(_, p)| p).collect();
    let mut set = cpgwalk_export::FileSet::begin(&paths).map_err(write_failure)?;
    let progress = Progress::new();
    let summary = match &compiled {
        cpgwalk::Compiled::Network(model) => network_files(&compiled, model, out, &progress, &mut set)?,
        cpgwalk::Compiled::Walker(model) => walker_files(&compiled, model, out, opt, &progress, &mut set)?,
    };
    progress.phase("writing files", None, "");
    let written = set.commit().map_err(write_failure)?;
    drop(progress);
    if !opt.quiet {
        let m = compiled.net();
        outln!("{}: {} steps", scenario.display(), m.n_steps);
        crate::emit(&summary);
        for p in &written {
            outln!("wrote {}", p.display());
        }
    }
    Ok(())
}

/// A failure to write: the user's (exit 2) or the environment's (exit 1).
pub fn write_failure(e: cpgwalk_export::ExportError) -> Failure {
    if e.is_bad_input() {
        Failure::input(e.to_string())
    } else {
        Failure::internal(e.to_string())
    }
}

/// Every file `cpgwalk run` will write, with the option that names it, checked before the run
/// starts (devices, FIFOs, two outputs on one file: exit 2 at once, not after a long run).
fn targets(out: &Path, walker: bool, opt: &Options) -> Vec<(String, std::path::PathBuf)> {
    let mut names = vec!["trajectory.csv", "metrics.json"];
    match (walker, opt.png) {
        (false, _) => names.push("waveforms.svg"),
        (true, png) => {
            names.extend(if png { &["strobe.png", "strobe.svg"][..] } else { &["strobe.svg"][..] });
            names.extend(["gait_cycle.csv", "gait_cycle.svg"]);
        }
    }
    let mut t: Vec<(String, std::path::PathBuf)> = names.into_iter().map(|n| (format!("--out {n}"), out.join(n))).collect();
    for (flag, path) in [("--bvh", &opt.anim.bvh), ("--glb", &opt.anim.glb), ("--contacts", &opt.anim.contacts), ("--gif", &opt.anim.gif)] {
        if let Some(p) = path {
            t.push((flag.to_string(), p.clone()));
        }
    }
    t
}

fn render(e: cpgwalk_export::ExportError) -> Failure {
    Failure::internal(e.to_string())
}

/// Writes `bytes` as the set's file `path`.
pub fn put(set: &mut cpgwalk_export::FileSet, path: PathBuf, bytes: &[u8]) -> Result<(), Failure> {
    set.write_bytes(&path, bytes).map_err(write_failure)
}

/// Streams the run's trajectory.csv into the set.
fn put_trajectory(set: &mut cpgwalk_export::FileSet, out: &Path, run: &cpgwalk::Output) -> Result<(), Failure> {
    set.write(&out.join("trajectory.csv"), |f| cpgwalk_export::csv::write_trajectory(&run.layout, &run.data, f)).map_err(write_failure)
}

/// Runs a network scenario and writes its files; returns the summary printed after it.
fn network_files(compiled: &cpgwalk::Compiled, model: &cpgwalk::Model, out: &Path, progress: &Progress, set: &mut cpgwalk_export::FileSet) -> Result<String, Failure> {
    progress.phase("simulation", Some(model.n_steps), "steps");
    let run = compiled.run(|done, _| progress.update(done)).map_err(|e| Failure::internal(e.to_string()))?;
    progress.phase("waveforms.svg", None, "");
    let svg = cpgwalk_export::svg::waveforms(model, &run).map_err(render)?;
    progress.phase("trajectory.csv", None, "");
    put_trajectory(set, out, &run)?;
    put(set, out.join("metrics.json"), cpgwalk_export::json::pretty(&run.metrics).as_bytes())?;
    put(set, out.join("waveforms.svg"), svg.as_bytes())?;
    Ok(pg_summary(run.pg_metrics()))
}

/// Runs a walker scenario and writes its files; returns the summary printed after it.
fn walker_files(compiled: &cpgwalk::Compiled, model: &cpgwalk::walker::WalkerModel, out: &Path, opt: &Options, progress: &Progress, set: &mut cpgwalk_export::FileSet) -> Result<String, Failure> {
    progress.phase("simulation", Some(model.net.n_steps), "steps");
    let run = compiled.run(|done, _| progress.update(done)).map_err(|e| Failure::internal(e.to_string()))?;
    let summary = walker_summary(run.walker_metrics().ok_or_else(|| Failure::internal("a walker run without gait metrics"))?);
    progress.phase("strobe.svg", None, "");
    let svg = cpgwalk_export::strobe::strobe(model, &run, &opt.strobe).map_err(render)?;
    progress.phase("trajectory.csv", None, "");
    put_trajectory(set, out, &run)?;
    put(set, out.join("metrics.json"), cpgwalk_export::json::pretty(&run.metrics).as_bytes())?;
    progress.phase("gait_cycle.svg", None, "");
    let cycle = cpgwalk::gait_cycle::gait_cycle(&run.layout, &run.data, model.net.steady_from, |foot, x| model.terrain.course(foot).height(x));
    put(set, out.join("gait_cycle.csv"), cpgwalk_export::gait_cycle::csv(cycle.as_ref()).as_bytes())?;
    put(set, out.join("gait_cycle.svg"), cpgwalk_export::gait_cycle_svg::gait_cycle_svg(&model.net.name, cycle.as_ref()).map_err(render)?.as_bytes())?;
    // The animations resimulate: the run's rows are not needed any more.
    drop(run);
    if opt.png {
        progress.phase("strobe.png", None, "");
        put(set, out.join("strobe.png"), &cpgwalk_export::png::from_svg(&svg, 1.0).map_err(render)?)?;
    }
    put(set, out.join("strobe.svg"), svg.as_bytes())?;
    let note = crate::anim::files(model, &opt.anim, progress, set)?;
    Ok(summary + &note.unwrap_or_default())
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
