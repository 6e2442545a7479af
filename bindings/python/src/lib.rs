//! `cpgwalk._cpgwalk`: the Python extension module — a thin layer over the `cpgwalk` core.
//!
//! Everything the model does is in the core; this crate only converts: Python values to the
//! core's scenario [`cpgwalk::Spec`] (through serde, so the scenario file's own rules and
//! messages apply), runs to numpy arrays, core errors to `cpgwalk.ScenarioError` /
//! `cpgwalk.RunError`, and batches to a rayon pool with the GIL released.
//!
//! Built by maturin with the `extension` feature (see pyproject.toml); without it the crate is
//! empty, so that `cargo test --workspace` needs no Python.
#![cfg(feature = "extension")]

use pyo3::prelude::*;

mod batch;
mod convert;
mod result;
mod scenario;
mod sim;
mod tune;

pyo3::create_exception!(
    cpgwalk,
    ScenarioError,
    pyo3::exceptions::PyValueError,
    "A scenario (file, text, dict or live change) was rejected. The message is the CLI's: it names the key, the value and what is allowed. `key` and `line` say where, when known."
);
pyo3::create_exception!(
    cpgwalk,
    RunError,
    pyo3::exceptions::PyRuntimeError,
    "A run could not finish: the state became non-finite (the message says when and where)."
);

/// A `cpgwalk.ScenarioError` from a core error, optionally prefixed (the CLI prefixes the file
/// name), with `key` and `line` attributes.
pub(crate) fn scenario_error(py: Python<'_>, e: &cpgwalk::ScenarioError, prefix: Option<&str>) -> PyErr {
    let msg = match prefix {
        Some(p) => format!("{p}: {e}"),
        None => e.to_string(),
    };
    let err = ScenarioError::new_err(msg);
    let v = err.value(py);
    // Setting attributes on a fresh exception object cannot fail in practice; if it did, the
    // exception would still carry its message.
    let _ = v.setattr("key", e.key());
    let _ = v.setattr("line", e.line());
    err
}

/// A `ScenarioError` for a value the binding could not turn into the scenario's form, worded
/// like the core's parse errors ("`key`: message").
pub(crate) fn parse_error(key: impl Into<String>, message: impl Into<String>) -> cpgwalk::ScenarioError {
    let key = key.into();
    cpgwalk::ScenarioError::Parse { line: None, key: (!key.is_empty()).then_some(key), message: message.into() }
}

#[pymodule]
fn _cpgwalk(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let se = py.get_type::<ScenarioError>();
    se.setattr("key", py.None())?;
    se.setattr("line", py.None())?;
    m.add("ScenarioError", se)?;
    m.add("RunError", py.get_type::<RunError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<scenario::Scenario>()?;
    m.add_class::<result::RunResult>()?;
    m.add_class::<sim::Simulation>()?;
    m.add_class::<sim::Walker>()?;
    m.add_class::<sim::Network>()?;
    m.add_function(wrap_pyfunction!(batch::run, m)?)?;
    m.add_function(wrap_pyfunction!(batch::batch, m)?)?;
    m.add_function(wrap_pyfunction!(tune::tune, m)?)?;
    m.add_function(wrap_pyfunction!(result::_result, m)?)?;
    Ok(())
}
