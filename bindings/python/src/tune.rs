//! `cpgwalk.tune`: the tuner of the `cpgwalk-tune` crate (what `cpgwalk tune` runs), with the
//! GIL released while candidates run; Ctrl-C and an exception in `progress` stop it.

use crate::scenario::Scenario;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The base as TOML text: a `Scenario`, a path (`os.PathLike`), or TOML text (`str`).
fn base_text(base: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = base.cast::<Scenario>() {
        return toml::to_string(&*s.borrow().spec).map_err(|e| PyValueError::new_err(e.to_string()));
    }
    if let Ok(text) = base.extract::<String>() {
        return Ok(text);
    }
    let path: std::path::PathBuf = base.extract().map_err(|_| PyValueError::new_err("base must be a cpgwalk.Scenario, a path or TOML text"))?;
    std::fs::read_to_string(&path).map_err(|e| PyValueError::new_err(format!("cannot read scenario {}: {e}", path.display())))
}

fn ranges(vary: &Bound<'_, PyDict>) -> PyResult<Vec<cpgwalk_tune::Vary>> {
    let mut out = Vec::new();
    for (k, v) in vary.iter() {
        let key: String = k.extract().map_err(|_| PyValueError::new_err("vary: keys are dotted scenario keys (str), e.g. 'walker.c'"))?;
        let (lo, hi): (f64, f64) = v.extract().map_err(|_| PyValueError::new_err(format!("vary[{key:?}]: a (lo, hi) pair of numbers")))?;
        out.push(cpgwalk_tune::Vary::parse(&format!("{key}={lo}:{hi}")).map_err(|e| PyValueError::new_err(e.to_string()))?);
    }
    Ok(out)
}

/// Tunes scenario keys towards goals with CMA-ES (see docs/tune.md). `vary` maps dotted keys
/// to `(lo, hi)`; `goals` are the CLI's (`"clean"`, `"speed_mps=1.4"`, `"max:speed_mps"`, …).
/// Returns `(tuned Scenario, history)`, the history one dict per generation. The result depends
/// only on the arguments and `seed`, not on `threads`. `progress(generation_dict)` is called
/// after each generation.
#[pyfunction]
#[pyo3(signature = (base, vary, goals, *, budget = 200, seed = 1, threads = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub fn tune<'py>(py: Python<'py>, base: &Bound<'py, PyAny>, vary: &Bound<'py, PyDict>, goals: Vec<String>, budget: usize, seed: u64, threads: Option<usize>, progress: Option<Py<PyAny>>) -> PyResult<(Scenario, Bound<'py, PyList>)> {
    let text = base_text(base)?;
    let goals = goals.iter().map(|g| cpgwalk_tune::Goal::parse(g)).collect::<Result<Vec<_>, _>>().map_err(|e| PyValueError::new_err(e.to_string()))?;
    let problem = cpgwalk_tune::Problem::new(&text, ranges(vary)?, goals).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let options = cpgwalk_tune::TuneOptions { budget, seed, ..Default::default() };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads.unwrap_or(0)).build().map_err(|e| PyValueError::new_err(e.to_string()))?;
    let mut raised: Option<PyErr> = None;
    let tuned = py.detach(|| {
        pool.install(|| {
            cpgwalk_tune::tune(&problem, &options, |g| {
                let r = Python::attach(|py| -> PyResult<()> {
                    py.check_signals()?;
                    if let Some(cb) = &progress {
                        cb.bind(py).call1((generation_dict(py, &problem, g)?,))?;
                    }
                    Ok(())
                });
                match r {
                    Ok(()) => true,
                    Err(e) => {
                        raised = Some(e);
                        false
                    }
                }
            })
        })
    });
    if let Some(e) = raised {
        return Err(e);
    }
    let tuned = tuned.map_err(|e| PyValueError::new_err(e.to_string()))?;
    let history = PyList::empty(py);
    for g in &tuned.history {
        history.append(generation_dict(py, &problem, g)?)?;
    }
    let (spec, compiled) = cpgwalk::compile_scenario_toml(&tuned.toml).map_err(|e| crate::scenario_error(py, &e, None))?;
    Ok((Scenario { spec: std::sync::Arc::new(spec), compiled: std::sync::Arc::new(compiled) }, history))
}

fn generation_dict<'py>(py: Python<'py>, p: &cpgwalk_tune::Problem, g: &cpgwalk_tune::Generation) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("generation", g.generation)?;
    d.set_item("runs", g.evals)?;
    d.set_item("best_cost", g.best_cost)?;
    d.set_item("overall_best_cost", g.overall_best_cost)?;
    d.set_item("sigma", g.sigma)?;
    let values = PyDict::new(py);
    for (v, x) in p.vary.iter().zip(&g.overall_best_values) {
        values.set_item(&v.key, x)?;
    }
    d.set_item("values", values)?;
    Ok(d)
}
