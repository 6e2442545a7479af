//! `make train-auto`: trains the terrain-adaptive controller's constants with the tuner over
//! random courses and writes `crates/cpgwalk/data/auto_learned.toml` (the learned preset the
//! core embeds) with its provenance.
//!
//! `train_auto [--seed S] [--budget N] [--courses N] [--styles 0|1] [--sigma U] [--threads N]
//! [--out FILE] [--git-commit C] [--date D]` (`--sigma`: CMA-ES's first step size, in units of
//! each key's range; default 0.3; `--styles 1`, the default: the style presets' slope and stair
//! courses are trained on too, `style_courses.rs`). The search starts from `courses::TRAINED`'s start values; if no
//! candidate beats the start on the training courses, the start is written.

use cpgwalk_tune::courses::{self, TRAINED, TRAIN_SEEDS};
use cpgwalk_tune::style_courses;
use cpgwalk_tune::{tune, TuneOptions};
use std::process::ExitCode;

struct Args {
    seed: u64,
    budget: usize,
    courses: usize,
    styles: bool,
    sigma: f64,
    threads: usize,
    out: String,
    git_commit: String,
    date: String,
}

fn parse() -> Result<Args, String> {
    let mut a = Args { seed: 1, budget: 600, courses: 60, styles: true, sigma: 0.3, threads: 0, out: "crates/cpgwalk/data/auto_learned.toml".into(), git_commit: "unknown".into(), date: "unknown".into() };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let v = it.next().ok_or_else(|| format!("{flag}: needs a value"))?;
        let num = |v: &str| v.parse::<u64>().map_err(|_| format!("{flag} = {v:?}: must be a whole number"));
        match flag.as_str() {
            "--seed" => a.seed = num(&v)?,
            "--budget" => a.budget = num(&v)? as usize,
            "--courses" => a.courses = num(&v)? as usize,
            "--styles" => a.styles = num(&v)? != 0,
            "--threads" => a.threads = num(&v)? as usize,
            "--sigma" => a.sigma = v.parse::<f64>().ok().filter(|x| *x > 0.0 && *x <= 1.0).ok_or_else(|| format!("--sigma = {v:?}: must be a number in (0, 1]"))?,
            "--out" => a.out = v,
            "--git-commit" => a.git_commit = v,
            "--date" => a.date = v,
            _ => return Err(format!("unknown option {flag}; allowed: --seed --budget --courses --styles --sigma --threads --out --git-commit --date")),
        }
    }
    if a.courses == 0 {
        return Err("--courses = 0: must be at least 1".into());
    }
    Ok(a)
}

fn file(a: &Args, values: &[f64], start_cost: f64, cost: f64, runs: usize) -> String {
    let last = TRAIN_SEEDS + a.courses as u64 - 1;
    let mut s = String::from("# The learned constants of the terrain-adaptive controller (`[walker] control = \"auto\"`,\n# `[walker.auto] preset = \"learned\"`), written by `make train-auto`\n# (crates/cpgwalk-tune/src/bin/train_auto.rs). Retrain rather than edit.\n[provenance]\n");
    s += &format!("command = \"train_auto --seed {} --budget {} --courses {} --styles {} --sigma {:?}\"\n", a.seed, a.budget, a.courses, u8::from(a.styles), a.sigma);
    s += &format!("start = \"courses::TRAINED's start values: {}\"\n", courses::START);
    s += &format!("seed = {}\nbudget = {}\nruns = {runs}\n", a.seed, a.budget);
    s += &format!("courses = \"seeds {TRAIN_SEEDS}..={last}: [terrain] random = {{ seed, length = {:?} }} with the generator's default ranges, {:?} s each\"\n", courses::LENGTH, courses::DURATION);
    if a.styles {
        let n = style_courses::training("").len();
        s += &format!("style_courses = \"{n}: every style preset on 5 deg up and down (6.3 m) and 14 stairs up, 15 down (0.15 x 0.30), {:?} s each (style_courses::TRAINING)\"\n", style_courses::DURATION);
    }
    s += &format!("git_commit = \"{}\"\ndate = \"{}\"\n", a.git_commit, a.date);
    let n = a.courses + if a.styles { style_courses::training("").len() } else { 0 };
    s += &format!("metric = \"goals finish + pose summed over the training courses (failed courses + the fraction missed, + at most 0.5 a course for the pose bounds' excess): start {start_cost:.3}, learned {cost:.3} over {n}\"\n\n[params]\n");
    for (&(key, _, _, _), v) in TRAINED.iter().zip(values) {
        s += &format!("{key} = {v:?}\n");
    }
    s
}

fn run(a: &Args) -> Result<(), String> {
    let p = courses::training(TRAIN_SEEDS, a.courses, a.styles).map_err(|e| e.to_string())?;
    let opt = TuneOptions { budget: a.budget, seed: a.seed, sigma0: a.sigma, ..TuneOptions::default() };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(a.threads).build().map_err(|e| e.to_string())?;
    let t = std::time::Instant::now();
    let tuned = pool.install(|| {
        tune(&p, &opt, |g| {
            eprintln!("generation {:3}  runs {:4}  best {:.3}  best so far {:.3}  sigma {:.3}  {:.0} s", g.generation, g.evals, g.best_cost, g.overall_best_cost, g.sigma, t.elapsed().as_secs_f64());
            true
        })
    });
    let tuned = tuned.map_err(|e| e.to_string())?;
    // The start stays unless a candidate is better on the training courses.
    let best = if tuned.best.cost < tuned.base.cost { &tuned.best } else { &tuned.base };
    let text = file(a, &best.values, tuned.base.cost, best.cost, tuned.evals);
    std::fs::write(&a.out, &text).map_err(|e| format!("{}: {e}", a.out))?;
    eprintln!("start cost {:.3}, learned cost {:.3} over {} random courses (+ styles: {}); wrote {}", tuned.base.cost, best.cost, a.courses, a.styles, a.out);
    Ok(())
}

fn main() -> ExitCode {
    match parse().and_then(|a| run(&a)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
