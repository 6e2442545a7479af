//! `cpgwalk tune`: CMA-ES over scenario keys towards goals (crate `cpgwalk-tune`); writes the
//! tuned scenario and, with `--report`, the history, the metrics and a convergence figure.

use crate::Failure;
use cpgwalk_tune::{Goal, Problem, TuneOptions, Tuned, Vary};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::json;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Options of `cpgwalk tune`.
pub struct Options {
    pub vary: Vec<String>,
    pub goals: Vec<String>,
    pub budget: usize,
    pub seed: u64,
    pub out: PathBuf,
    pub report: Option<PathBuf>,
    pub threads: Option<usize>,
    pub quiet: bool,
}

fn input(e: cpgwalk_tune::TuneError) -> Failure {
    Failure::input(e.to_string())
}

/// Where everything goes, checked before the search starts.
fn targets(opt: &Options) -> Vec<(String, PathBuf)> {
    let mut t = vec![("--out".to_string(), opt.out.clone())];
    if let Some(d) = &opt.report {
        for n in ["report.json", "history.csv", "convergence.svg"] {
            t.push((format!("--report {n}"), d.join(n)));
        }
    }
    t
}

fn problem(base: &Path, opt: &Options) -> Result<(Problem, TuneOptions), Failure> {
    if !(1..=100_000).contains(&opt.budget) {
        return Err(Failure::input(format!("--budget = {}: must be from 1 to 100000 scenario runs", opt.budget)));
    }
    if opt.threads.is_some_and(|t| !(1..=256).contains(&t)) {
        return Err(Failure::input(format!("--threads = {}: must be from 1 to 256", opt.threads.unwrap_or(0))));
    }
    let text = crate::load_text(base)?;
    let vary = opt.vary.iter().map(|s| Vary::parse(s)).collect::<Result<Vec<_>, _>>().map_err(input)?;
    let goals = opt.goals.iter().map(|s| Goal::parse(s)).collect::<Result<Vec<_>, _>>().map_err(input)?;
    let p = Problem::new(&text, vary, goals).map_err(|e| Failure::input(format!("{}: {e}", base.display())))?;
    Ok((p, TuneOptions { budget: opt.budget, seed: opt.seed, ..Default::default() }))
}

/// Set by Ctrl-C: the search stops after the generation it is in and writes the best so far.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

pub fn tune(base: &Path, opt: &Options) -> Result<(), Failure> {
    cpgwalk_export::check_targets(&targets(opt)).map_err(|e| Failure::input(e.to_string()))?;
    let (p, options) = problem(base, opt)?;
    ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst)).map_err(|e| Failure::internal(format!("cannot catch Ctrl-C: {e}")))?;
    if !opt.quiet {
        outln!("tuning {} key(s) towards {} goal(s), at most {} runs (Ctrl-C stops and keeps the best so far)", p.vary.len(), p.goals.len(), options.budget);
    }
    let bar = ProgressBar::with_draw_target(Some(options.budget as u64), ProgressDrawTarget::hidden());
    if !opt.quiet && std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} runs, best {msg}, eta {eta}") {
            bar.set_style(style);
        }
    }
    let pool = rayon::ThreadPoolBuilder::new().num_threads(opt.threads.unwrap_or(0)).build().map_err(|e| Failure::internal(e.to_string()))?;
    let tuned = pool
        .install(|| {
            cpgwalk_tune::tune(&p, &options, |g| {
                bar.set_position(g.evals as u64);
                bar.set_message(format!("{:.4}", g.overall_best_cost));
                !INTERRUPTED.load(Ordering::SeqCst)
            })
        })
        .map_err(input)?;
    bar.finish_and_clear();
    let mut files = vec![(opt.out.clone(), tuned_file(base, &p, &options, &tuned).into_bytes())];
    if let Some(d) = &opt.report {
        files.extend(report(d, &p, &options, &tuned)?);
    }
    cpgwalk_export::write_files(&files).map_err(|e| if e.is_bad_input() { Failure::input(e.to_string()) } else { Failure::internal(e.to_string()) })?;
    if !opt.quiet {
        crate::emit(&summary(&p, &tuned));
        for (f, _) in &files {
            outln!("wrote {}", f.display());
        }
    }
    if INTERRUPTED.load(Ordering::SeqCst) {
        return Err(Failure { code: 130, message: format!("interrupted after {} runs; the best so far is in {}", tuned.evals, opt.out.display()) });
    }
    Ok(())
}

/// `key = value` of the best point, one per key.
fn assignments(p: &Problem, values: &[f64]) -> String {
    p.vary.iter().zip(values).map(|(v, x)| format!("{} = {x}", v.key)).collect::<Vec<_>>().join(", ")
}

/// The penalties of an evaluation by goal name.
fn breakdown(p: &Problem, pen: &[f64]) -> String {
    if pen.is_empty() {
        return "failed".into();
    }
    p.goals.iter().zip(pen).map(|(g, x)| format!("{} {x:.4}", g.name())).collect::<Vec<_>>().join(", ")
}

fn tuned_file(base: &Path, p: &Problem, o: &TuneOptions, t: &Tuned) -> String {
    let goals: Vec<String> = p.goals.iter().map(|g| g.name()).collect();
    format!(
        "# Tuned by cpgwalk tune from {} (seed {}, {} runs): {}\n# goals {}: cost {:.6} ({}); the base cost {:.6}\n{}",
        base.display(),
        o.seed,
        t.evals,
        assignments(p, &t.best.values),
        goals.join(", "),
        t.best.cost,
        breakdown(p, &t.best.penalties),
        t.base.cost,
        t.toml
    )
}

fn summary(p: &Problem, t: &Tuned) -> String {
    format!(
        "tuned in {} runs, {} generations: {}\n  cost {:.6} ({})\n  base cost {:.6} ({})\n",
        t.evals,
        t.history.len(),
        assignments(p, &t.best.values),
        t.best.cost,
        breakdown(p, &t.best.penalties),
        t.base.cost,
        breakdown(p, &t.base.penalties)
    )
}

fn evaluation_json(p: &Problem, e: &cpgwalk_tune::Evaluation) -> serde_json::Value {
    let values: serde_json::Map<String, serde_json::Value> = p.vary.iter().zip(&e.values).map(|(v, x)| (v.key.clone(), json!(x))).collect();
    let penalties: serde_json::Map<String, serde_json::Value> = p.goals.iter().zip(&e.penalties).map(|(g, x)| (g.name(), json!(x))).collect();
    json!({ "values": values, "cost": e.cost, "penalties": penalties, "error": e.error, "metrics": e.metrics })
}

fn report(dir: &Path, p: &Problem, o: &TuneOptions, t: &Tuned) -> Result<Vec<(PathBuf, Vec<u8>)>, Failure> {
    let history: Vec<serde_json::Value> = t.history.iter().map(|g| json!({ "generation": g.generation, "runs": g.evals, "best_cost": g.best_cost, "overall_best_cost": g.overall_best_cost, "sigma": g.sigma, "overall_best_values": g.overall_best_values })).collect();
    let ranges: Vec<serde_json::Value> = p.vary.iter().map(|v| json!({ "key": v.key, "lo": v.lo, "hi": v.hi })).collect();
    let goals: Vec<String> = p.goals.iter().map(|g| g.name()).collect();
    let doc = json!({ "vary": ranges, "goals": goals, "seed": o.seed, "budget": o.budget, "runs": t.evals, "base": evaluation_json(p, &t.base), "best": evaluation_json(p, &t.best), "history": history });
    let mut csv = String::from("generation,runs,best_cost,overall_best_cost,sigma");
    for v in &p.vary {
        csv.push(',');
        csv.push_str(&v.key);
    }
    csv.push('\n');
    for g in &t.history {
        csv.push_str(&format!("{},{},{},{},{}", g.generation, g.evals, g.best_cost, g.overall_best_cost, g.sigma));
        for x in &g.overall_best_values {
            csv.push_str(&format!(",{x}"));
        }
        csv.push('\n');
    }
    let points: Vec<(f64, f64, f64)> = t.history.iter().map(|g| (g.evals as f64, g.overall_best_cost, g.best_cost)).collect();
    let svg = cpgwalk_export::convergence::convergence(&format!("cpgwalk tune: {}", goals.join(", ")), &points).map_err(|e| Failure::internal(e.to_string()))?;
    Ok(vec![
        (dir.join("report.json"), cpgwalk_export::json::pretty(&doc).into_bytes()),
        (dir.join("history.csv"), csv.into_bytes()),
        (dir.join("convergence.svg"), svg.into_bytes()),
    ])
}
