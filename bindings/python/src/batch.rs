//! `cpgwalk.run` and `cpgwalk.batch`: whole runs in Rust, the GIL released, a batch on a rayon
//! pool; progress reported and Ctrl-C honoured from the calling thread.

use crate::result::{Output, RunResult};
use crate::scenario::Scenario;
use crate::RunError;
use cpgwalk::batch::Batch;
use cpgwalk::walker::WalkerModel;
use cpgwalk::Compiled;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use pyo3::exceptions::{PyMemoryError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyList;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc;
use std::sync::Arc;
use std::time::Duration;

/// Runs one compiled scenario to its end exactly as `cpgwalk run` does (the core's one
/// [`cpgwalk::output::run`]) and returns what the CLI writes to `trajectory.csv` and
/// `metrics.json`.
fn run_compiled(c: &Compiled, progress: impl FnMut(u64, u64)) -> Result<Output, String> {
    output_of(c.run(progress).map_err(|e| e.to_string())?)
}

/// What the CLI writes of a finished run.
fn output_of(run: cpgwalk::Output) -> Result<Output, String> {
    let metrics_json = serde_json::to_string(&run.metrics).map_err(|e| e.to_string())?;
    Ok(Output { columns: run.columns(), data: run.data, metrics_json })
}

/// Walkers per chunk stepped together by one [`Batch`]: a multiple of the batch's 4 lanes,
/// small enough that progress and Ctrl-C are seen every few thousand steps of a chunk and
/// that the chunks spread over the threads.
const CHUNK: usize = 64;

/// What one task of a batch runs: one scenario alone, or a chunk of walker scenarios stepped
/// together (indices into the jobs).
enum Work {
    One(usize),
    Walkers(Vec<usize>),
}

fn walker_model(c: &Compiled) -> Option<&WalkerModel> {
    match c {
        Compiled::Walker(m) => Some(m),
        Compiled::Network(_) => None,
    }
}

/// The tasks of a batch: networks one by one (as before); walkers ordered by their number of
/// steps (so that a chunk's runs end together and none is stepped past its end for long) and
/// cut into chunks of at most [`CHUNK`], at least one per thread when there are enough.
/// With `CPGWALK_SIMD=off` in the environment every scenario runs alone (the batch before
/// chunks; what `benchmarks/batch_speedup.py` compares against).
fn plan(jobs: &[Arc<Compiled>], threads: usize) -> Vec<Work> {
    if std::env::var("CPGWALK_SIMD").is_ok_and(|v| v.eq_ignore_ascii_case("off")) {
        return (0..jobs.len()).map(Work::One).collect();
    }
    let mut works: Vec<Work> = Vec::new();
    let mut walkers: Vec<usize> = Vec::new();
    for (i, c) in jobs.iter().enumerate() {
        match walker_model(c) {
            Some(_) => walkers.push(i),
            None => works.push(Work::One(i)),
        }
    }
    walkers.sort_by_key(|&i| jobs[i].net().n_steps);
    let per = walkers.len().div_ceil(threads.max(1)).div_ceil(4) * 4;
    for ids in walkers.chunks(per.clamp(4, CHUNK)) {
        works.push(if ids.len() == 1 { Work::One(ids[0]) } else { Work::Walkers(ids.to_vec()) });
    }
    works
}

/// Bytes a run of `c` keeps while it runs (its sampled rows and the full-rate θ_out trace the
/// core records for the metrics), and of them the rows it hands back.
fn run_bytes(c: &Compiled) -> (u128, u128) {
    let (table, trace) = c.run_values();
    let data = table as u128 * 8;
    (data + trace as u128 * 8, data)
}

/// Memory the machine has available (Linux `MemAvailable`), or 8 GiB where it cannot tell.
fn available_bytes() -> u128 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|t| t.lines().find(|l| l.starts_with("MemAvailable:")).and_then(|l| l.split_whitespace().nth(1)).and_then(|k| k.parse::<u128>().ok()))
        .map(|kib| kib * 1024)
        .unwrap_or(8 << 30)
}

/// A `MemoryError` instead of an allocation failure (which would abort the interpreter) when
/// the runs would not fit: all results are kept, and each running run also has its trace.
fn check_memory(jobs: &[Arc<Compiled>], threads: usize) -> PyResult<()> {
    let mut kept = 0u128;
    let mut peak: Vec<u128> = jobs.iter().map(|c| run_bytes(c).0 - run_bytes(c).1).collect();
    for c in jobs {
        kept += run_bytes(c).1;
    }
    peak.sort_unstable_by(|a, b| b.cmp(a));
    let need = kept + peak.iter().take(threads.max(1)).sum::<u128>();
    let have = available_bytes();
    if need > have {
        let gb = |b: u128| b as f64 / 1e9;
        let what = if jobs.len() == 1 { "this run".to_string() } else { format!("these {} runs", jobs.len()) };
        return Err(PyMemoryError::new_err(format!(
            "{what} would need about {:.1} GB (trajectory rows and the full-rate θ_out trace of the metrics), more than the {:.1} GB available: shorten `duration`, raise `dt` or lower `sample_rate`",
            gb(need),
            gb(have)
        )));
    }
    Ok(())
}

/// Raised inside a run's progress callback to stop it early (unwinds out of the core's run
/// loop without the panic hook; caught in [`run_jobs`]).
struct Cancelled;

/// How to show progress.
enum Progress {
    None,
    Bar(ProgressBar),
    Callback(Py<PyAny>),
}

fn progress_from(py: Python<'_>, p: Option<&Bound<'_, PyAny>>, total: u64) -> PyResult<Progress> {
    let Some(p) = p else { return Ok(Progress::None) };
    if p.is_none() {
        return Ok(Progress::None);
    }
    if p.is_instance_of::<pyo3::types::PyBool>() {
        if !p.is_truthy()? {
            return Ok(Progress::None);
        }
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {percent:>3}% {pos}/{len} steps, eta {eta}") {
            bar.set_style(style);
        }
        return Ok(Progress::Bar(bar));
    }
    if p.is_callable() {
        return Ok(Progress::Callback(p.clone().unbind()));
    }
    let _ = py;
    Err(PyTypeError::new_err("progress must be True, False, None or a callable progress(done_steps, total_steps)"))
}

/// A run's progress callback, `(done, total)` steps.
type Tick<'a> = dyn FnMut(u64, u64) + 'a;

/// Runs `f` with a progress callback that adds to `done` what `count(k)` says is done at step
/// `k`, and unwinds out of the run when `cancel` is set.
fn guarded(done: &AtomicU64, cancel: &AtomicBool, count: &dyn Fn(u64) -> u64, f: &mut dyn FnMut(&mut Tick)) -> Result<(), String> {
    if cancel.load(Ordering::Relaxed) {
        return Err("cancelled".into());
    }
    let mut last = 0;
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        f(&mut |k, _| {
            let d = count(k);
            done.fetch_add(d - last, Ordering::Relaxed);
            last = d;
            if cancel.load(Ordering::Relaxed) {
                std::panic::resume_unwind(Box::new(Cancelled));
            }
        })
    }));
    match r {
        Ok(()) => Ok(()),
        Err(p) if p.is::<Cancelled>() => Err("cancelled".into()),
        Err(p) => std::panic::resume_unwind(p),
    }
}

/// Runs one task of a batch; its outputs with their job indices.
fn run_work(w: &Work, jobs: &[Arc<Compiled>], done: &AtomicU64, cancel: &AtomicBool) -> Vec<(usize, Result<Output, String>)> {
    match w {
        Work::One(i) => {
            let mut out = Err("cancelled".to_string());
            let r = guarded(done, cancel, &|k| k, &mut |p| out = run_compiled(&jobs[*i], p));
            vec![(*i, r.and(out))]
        }
        Work::Walkers(ids) => {
            let models: Vec<WalkerModel> = ids.iter().filter_map(|&i| walker_model(&jobs[i]).cloned()).collect();
            let count = |k: u64| models.iter().map(|m| k.min(m.net.n_steps)).sum::<u64>();
            let mut outs = Vec::new();
            let r = guarded(done, cancel, &count, &mut |p| outs = cpgwalk::output::run_walkers(&models, &mut Batch::new(), p));
            match r {
                Ok(()) => ids.iter().zip(outs).map(|(&i, o)| (i, o.map_err(|e| e.to_string()).and_then(output_of))).collect(),
                Err(e) => ids.iter().map(|&i| (i, Err(e.clone()))).collect(),
            }
        }
    }
}

/// Runs `jobs` on `threads` threads (all cores if `None`) with the GIL released. The calling
/// thread reports progress every 100 ms and checks for Ctrl-C (then no further run starts and
/// `KeyboardInterrupt` is raised). Each entry is the run's output or its error message.
fn run_jobs(py: Python<'_>, jobs: &[Arc<Compiled>], threads: Option<usize>, progress: &Progress) -> PyResult<Vec<Result<Output, String>>> {
    let total: u64 = jobs.iter().map(|c| c.net().n_steps).sum();
    let pool = match threads {
        Some(n) if n == 0 || n > 1024 => return Err(PyValueError::new_err(format!("threads = {n}: must be from 1 to 1024 (or None for all cores)"))),
        _ => rayon::ThreadPoolBuilder::new().num_threads(threads.unwrap_or(0)).build().map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?,
    };
    check_memory(jobs, if jobs.len() == 1 { 1 } else { pool.current_num_threads() * CHUNK })?;
    let done = AtomicU64::new(0);
    let cancel = AtomicBool::new(false);
    let work = |w: &Work| run_work(w, jobs, &done, &cancel);
    let works = plan(jobs, pool.current_num_threads());
    let run_all = || -> Vec<Result<Output, String>> {
        let mut flat: Vec<(usize, Result<Output, String>)> = if works.len() == 1 { work(&works[0]) } else { pool.install(|| works.par_iter().flat_map_iter(work).collect()) };
        flat.sort_by_key(|(i, _)| *i);
        flat.into_iter().map(|(_, r)| r).collect()
    };
    let outcome: Result<Vec<Result<Output, String>>, PyErr> = py.detach(|| {
        let (tx, rx) = mpsc::channel();
        std::thread::scope(|s| {
            s.spawn(move || {
                let r = run_all();
                let _ = tx.send(r);
            });
            let mut pending_err: Option<PyErr> = None;
            loop {
                match rx.recv_timeout(Duration::from_millis(100)) {
                    Ok(r) => {
                        return match pending_err {
                            Some(e) => Err(e),
                            None => Ok(r),
                        }
                    }
                    Err(mpsc::RecvTimeoutError::Timeout) => {
                        if pending_err.is_some() {
                            continue;
                        }
                        let d = done.load(Ordering::Relaxed);
                        if let Progress::Bar(b) = progress {
                            b.set_position(d);
                        }
                        let r = Python::attach(|py| -> PyResult<()> {
                            py.check_signals()?;
                            if let Progress::Callback(cb) = progress {
                                cb.bind(py).call1((d, total))?;
                            }
                            Ok(())
                        });
                        if let Err(e) = r {
                            cancel.store(true, Ordering::Relaxed);
                            pending_err = Some(e);
                        }
                    }
                    // The worker panicked: the scope re-raises its panic.
                    Err(mpsc::RecvTimeoutError::Disconnected) => return Ok(Vec::new()),
                }
            }
        })
    });
    let results = outcome?;
    match progress {
        Progress::Bar(b) => b.finish_and_clear(),
        Progress::Callback(cb) => {
            cb.bind(py).call1((total, total))?;
        }
        Progress::None => {}
    }
    Ok(results)
}

fn scenarios_from(items: &Bound<'_, PyAny>) -> PyResult<Vec<Py<Scenario>>> {
    let iter = items.try_iter().map_err(|_| PyTypeError::new_err("scenarios must be an iterable of cpgwalk.Scenario"))?;
    let mut out = Vec::new();
    for (i, item) in iter.enumerate() {
        let item = item?;
        let s = item.cast::<Scenario>().map_err(|_| {
            let t = item.get_type().name().map(|n| n.to_string()).unwrap_or_default();
            PyTypeError::new_err(format!("scenarios[{i}] is a {t}, not a cpgwalk.Scenario"))
        })?;
        out.push(s.clone().unbind());
    }
    Ok(out)
}

/// Runs a scenario to its end; the same numbers as the CLI's `trajectory.csv` and
/// `metrics.json`. `progress`: `True` for a bar on stderr, or a callable
/// `progress(done_steps, total_steps)`.
#[pyfunction]
#[pyo3(signature = (scenario, *, progress = None))]
pub fn run(py: Python<'_>, scenario: &Bound<'_, PyAny>, progress: Option<&Bound<'_, PyAny>>) -> PyResult<RunResult> {
    let s = scenario.cast::<Scenario>().map_err(|_| {
        let t = scenario.get_type().name().map(|n| n.to_string()).unwrap_or_default();
        PyTypeError::new_err(format!("run() needs a cpgwalk.Scenario, not a {t} (use Scenario.from_file, from_toml, from_dict or walker)"))
    })?;
    let job = s.get().compiled.clone();
    let p = progress_from(py, progress, job.net().n_steps)?;
    let mut r = run_jobs(py, &[job], Some(1), &p)?;
    match r.pop() {
        Some(Ok(out)) => RunResult::new(py, out, s.clone().unbind()),
        Some(Err(e)) => Err(RunError::new_err(e)),
        None => Err(pyo3::exceptions::PyRuntimeError::new_err("the run did not finish")),
    }
}

/// Runs many scenarios in parallel (rayon, `threads` threads, all cores if `None`), the GIL
/// released; results in the order given, each equal to `run(s)`. `errors="raise"` raises
/// `RunError` for the first scenario (by index) that could not finish; `errors="return"` puts
/// the `RunError` in its place instead.
#[pyfunction]
#[pyo3(signature = (scenarios, threads = None, *, progress = None, errors = "raise"))]
pub fn batch<'py>(py: Python<'py>, scenarios: &Bound<'py, PyAny>, threads: Option<&Bound<'py, PyAny>>, progress: Option<&Bound<'py, PyAny>>, errors: &str) -> PyResult<Bound<'py, PyList>> {
    let raise = match errors {
        "raise" => true,
        "return" => false,
        other => return Err(PyValueError::new_err(format!("errors = {other:?}: must be \"raise\" or \"return\""))),
    };
    let threads = match threads {
        None => None,
        Some(t) if t.is_none() => None,
        Some(t) => {
            if t.is_instance_of::<pyo3::types::PyBool>() {
                return Err(PyTypeError::new_err("threads must be an int from 1 to 1024 or None"));
            }
            let n: i64 = t.extract().map_err(|_| PyTypeError::new_err("threads must be an int from 1 to 1024 or None"))?;
            if !(1..=1024).contains(&n) {
                return Err(PyValueError::new_err(format!("threads = {n}: must be from 1 to 1024 (or None for all cores)")));
            }
            Some(n as usize)
        }
    };
    let list = scenarios_from(scenarios)?;
    let jobs: Vec<Arc<Compiled>> = list.iter().map(|s| s.get().compiled.clone()).collect();
    let total: u64 = jobs.iter().map(|c| c.net().n_steps).sum();
    let p = progress_from(py, progress, total)?;
    let results = run_jobs(py, &jobs, threads, &p)?;
    let out = PyList::empty(py);
    for (i, (r, s)) in results.into_iter().zip(list).enumerate() {
        match r {
            Ok(o) => out.append(RunResult::new(py, o, s)?)?,
            Err(e) if raise => return Err(RunError::new_err(format!("scenarios[{i}]: {e}"))),
            Err(e) => out.append(RunError::new_err(format!("scenarios[{i}]: {e}")).value(py))?,
        }
    }
    Ok(out)
}
