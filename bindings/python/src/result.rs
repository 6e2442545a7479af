//! `cpgwalk.Result`: a finished run as numpy arrays.

use crate::scenario::Scenario;
use numpy::ndarray::Array2;
use numpy::{PyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyImportError, PyKeyError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PySlice, PyTuple};

/// What a run produced, before it becomes Python objects (built off the GIL).
pub struct Output {
    pub columns: Vec<String>,
    /// Row-major samples, `columns.len()` per row: the values of `trajectory.csv`.
    pub data: Vec<f64>,
    /// The metrics as the CLI writes them to `metrics.json`.
    pub metrics_json: String,
}

/// A finished run: the trajectory as a 2-D float64 array (the values of the CLI's
/// `trajectory.csv`, read-only, not copied) and the metrics of its `metrics.json`.
#[pyclass(module = "cpgwalk", name = "Result", frozen)]
pub struct RunResult {
    columns: Vec<String>,
    data: Py<PyArray2<f64>>,
    metrics_json: String,
    scenario: Py<Scenario>,
}

impl RunResult {
    pub fn new(py: Python<'_>, out: Output, scenario: Py<Scenario>) -> PyResult<RunResult> {
        let w = out.columns.len();
        let rows = if w == 0 { 0 } else { out.data.len() / w };
        let arr = Array2::from_shape_vec((rows, w), out.data).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        // Moves the buffer into the numpy array (no copy).
        let data = PyArray2::from_owned_array(py, arr);
        data.getattr("flags")?.setattr("writeable", false)?;
        Ok(RunResult { columns: out.columns, data: data.unbind(), metrics_json: out.metrics_json, scenario })
    }

    fn index(&self, name: &str) -> PyResult<usize> {
        self.columns.iter().position(|c| c == name).ok_or_else(|| {
            let near: Vec<&str> = self.columns.iter().map(|s| s.as_str()).filter(|c| c.contains(name) || name.contains(*c)).take(8).collect();
            let hint = if near.is_empty() { String::new() } else { format!(" (similar: {})", near.join(", ")) };
            PyKeyError::new_err(format!("no column {name:?}{hint}; see Result.columns"))
        })
    }

    fn col<'py>(&self, py: Python<'py>, j: usize) -> PyResult<Bound<'py, PyAny>> {
        let idx = PyTuple::new(py, [PySlice::full(py).into_any(), j.into_pyobject(py)?.into_any()])?;
        self.data.bind(py).as_any().get_item(idx)
    }
}

#[pymethods]
impl RunResult {
    /// Column names, as in `trajectory.csv` (`stance` is 0 = left, 1 = right here; the CSV
    /// writes `l`/`r`).
    #[getter]
    fn columns<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, &self.columns)
    }

    /// The samples: one row per sample time, one column per name in `columns`.
    #[getter]
    fn data<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.data.bind(py).clone()
    }

    /// Sample times, s (a view of the `t` column).
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.col(py, 0)
    }

    /// One column by name (a view into `data`).
    fn column<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        let j = self.index(name)?;
        self.col(py, j)
    }

    /// The metrics, as in the CLI's `metrics.json`.
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?.getattr("loads")?.call1((self.metrics_json.as_str(),))
    }

    /// The scenario that was run.
    #[getter]
    fn scenario(&self, py: Python<'_>) -> Py<Scenario> {
        self.scenario.clone_ref(py)
    }

    /// The trajectory as a pandas DataFrame (needs pandas).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pd = py.import("pandas").map_err(|_| PyImportError::new_err("Result.to_pandas() needs pandas: pip install pandas"))?;
        let kw = PyDict::new(py);
        kw.set_item("columns", PyList::new(py, &self.columns)?)?;
        kw.set_item("copy", true)?;
        pd.getattr("DataFrame")?.call((self.data.bind(py),), Some(&kw))
    }

    /// Pickling (executors such as Dask send results between processes): the columns, the
    /// array, the metrics text and the scenario, rebuilt bit for bit by `_result`.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Vec<String>, Py<PyArray2<f64>>, String, Py<Scenario>))> {
        let f = py.import("cpgwalk._cpgwalk")?.getattr("_result")?;
        Ok((f, (self.columns.clone(), self.data.clone_ref(py), self.metrics_json.clone(), self.scenario.clone_ref(py))))
    }

    fn __len__(&self, py: Python<'_>) -> usize {
        self.data.bind(py).shape()[0]
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let s = self.data.bind(py).shape().to_vec();
        format!("<cpgwalk.Result {:?}: {} rows × {} columns>", self.scenario.get().spec.name.clone().unwrap_or_default(), s[0], s[1])
    }
}

/// Rebuilds a pickled `Result` (see `Result.__reduce__`); not for direct use.
#[pyfunction]
pub fn _result(py: Python<'_>, columns: Vec<String>, data: numpy::PyReadonlyArray2<'_, f64>, metrics_json: String, scenario: Py<Scenario>) -> PyResult<RunResult> {
    let shape = data.shape();
    if shape.len() != 2 || shape[1] != columns.len() {
        return Err(pyo3::exceptions::PyValueError::new_err(format!("_result: a {shape:?} array for {} columns", columns.len())));
    }
    let values: Vec<f64> = data.as_array().iter().copied().collect();
    RunResult::new(py, Output { columns, data: values, metrics_json }, scenario)
}
