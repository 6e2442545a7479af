//! `cpgwalk.Scenario`: a parsed, validated scenario (the core's `Spec` and its compiled model).

use crate::convert::{from_value, is_top_level_key, set_path, spec_from_value, spec_to_value, to_value};
use crate::{parse_error, scenario_error};
use cpgwalk::{Compiled, Spec};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;
use std::sync::Arc;
use toml::Value;

/// A validated scenario: what a scenario file describes. Immutable; `replace` makes a changed
/// copy.
#[pyclass(module = "cpgwalk", name = "Scenario", frozen, eq)]
#[derive(Clone)]
pub struct Scenario {
    pub spec: Arc<Spec>,
    pub compiled: Arc<Compiled>,
}

impl PartialEq for Scenario {
    fn eq(&self, other: &Self) -> bool {
        self.spec == other.spec
    }
}

impl Scenario {
    /// Compiles a spec (errors without line numbers: there is no text).
    pub fn from_spec(py: Python<'_>, spec: Spec) -> PyResult<Scenario> {
        let compiled = cpgwalk::compile_scenario(&spec).map_err(|e| scenario_error(py, &e, None))?;
        Ok(Scenario { spec: Arc::new(spec), compiled: Arc::new(compiled) })
    }

    fn from_value(py: Python<'_>, v: Value) -> PyResult<Scenario> {
        let spec = spec_from_value(v).map_err(|e| scenario_error(py, &e, None))?;
        Scenario::from_spec(py, spec)
    }

    pub fn is_walker(&self) -> bool {
        matches!(*self.compiled, Compiled::Walker(_))
    }

    /// Trajectory column names of a run of this scenario.
    pub fn columns(&self) -> Vec<String> {
        self.compiled.layout().names()
    }
}

/// The path a change key stands for: in a walker scenario a key that is not a top-level key of
/// the scenario file is one of the `[walker]` table (`c` is `walker.c`).
fn resolve_key(key: &str, walker: bool) -> String {
    let first = key.split(['.', '[']).next().unwrap_or("");
    if walker && !first.is_empty() && first != "*" && !is_top_level_key(first) {
        format!("walker.{key}")
    } else {
        key.to_string()
    }
}

/// Applies changes (key paths → Python values; in keyword arguments `__` stands for the dot)
/// to the value tree of a spec.
fn apply_changes(root: &mut Value, walker: bool, changes: Option<&Bound<'_, PyAny>>, kwargs: Option<&Bound<'_, PyDict>>) -> Result<(), cpgwalk::ScenarioError> {
    let mut pairs: Vec<(String, Bound<'_, PyAny>)> = Vec::new();
    if let Some(c) = changes {
        let Ok(m) = c.cast::<pyo3::types::PyMapping>() else {
            return Err(parse_error("", format!("changes must be a dict of key paths to values, not {}", c.get_type().name().map(|n| n.to_string()).unwrap_or_default())));
        };
        let items = m.items().map_err(|e| parse_error("", e.to_string()))?;
        for item in items.iter() {
            let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract().map_err(|_| parse_error("", "changes must be a dict"))?;
            let k: String = k.extract().map_err(|_| parse_error("", "a key path must be a string"))?;
            pairs.push((k, v));
        }
    }
    if let Some(kw) = kwargs {
        for (k, v) in kw.iter() {
            let k: String = k.extract().map_err(|_| parse_error("", "a key path must be a string"))?;
            pairs.push((k.replace("__", "."), v));
        }
    }
    for (key, v) in pairs {
        let path = resolve_key(&key, walker);
        let val = to_value(&v, &path)?;
        set_path(root, &path, val)?;
    }
    Ok(())
}

#[pymethods]
impl Scenario {
    /// A scenario from a dict shaped like the scenario file (see docs/scenario.md).
    #[new]
    fn py_new(py: Python<'_>, spec: &Bound<'_, PyAny>) -> PyResult<Scenario> {
        Scenario::from_dict(py, spec)
    }

    /// A scenario from a dict shaped like the scenario file (`None` values are left out).
    #[staticmethod]
    fn from_dict(py: Python<'_>, spec: &Bound<'_, PyAny>) -> PyResult<Scenario> {
        if spec.cast::<pyo3::types::PyMapping>().is_err() {
            let e = parse_error("", format!("a scenario is a dict shaped like the scenario file, not {}", spec.get_type().name().map(|n| n.to_string()).unwrap_or_default()));
            return Err(scenario_error(py, &e, None));
        }
        let v = to_value(spec, "").map_err(|e| scenario_error(py, &e, None))?.unwrap_or(Value::Table(toml::Table::new()));
        Scenario::from_value(py, v)
    }

    /// Pickling (executors such as Dask send scenarios between processes): the TOML text,
    /// read back by `from_toml` to an equal scenario.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        Ok((py.get_type::<Scenario>().getattr("from_toml")?, (self.to_toml()?,)))
    }

    /// Parses and validates scenario TOML text (errors carry the line, as from the CLI).
    #[staticmethod]
    fn from_toml(py: Python<'_>, text: &str) -> PyResult<Scenario> {
        let (spec, compiled) = cpgwalk::compile_scenario_toml(text).map_err(|e| scenario_error(py, &e, None))?;
        Ok(Scenario { spec: Arc::new(spec), compiled: Arc::new(compiled) })
    }

    /// Reads a scenario file. Errors are the CLI's: `PATH: line N: ...`.
    #[staticmethod]
    fn from_file(py: Python<'_>, path: PathBuf) -> PyResult<Scenario> {
        let cannot = |e: &dyn std::fmt::Display| {
            let err = crate::ScenarioError::new_err(format!("cannot read scenario {}: {e}", path.display()));
            let _ = err.value(py).setattr("key", py.None());
            err
        };
        // Bounded like the CLI's read: at most the core's cap (+1 to see that it is passed).
        let file = std::fs::File::open(&path).map_err(|e| cannot(&e))?;
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut std::io::Read::take(file, cpgwalk::MAX_SCENARIO_BYTES as u64 + 1), &mut bytes).map_err(|e| cannot(&e))?;
        let prefix = path.display().to_string();
        let text = cpgwalk::scenario_text(&bytes).map_err(|e| scenario_error(py, &e, Some(&prefix)))?;
        let (spec, compiled) = cpgwalk::compile_scenario_toml(text).map_err(|e| scenario_error(py, &e, Some(&prefix)))?;
        Ok(Scenario { spec: Arc::new(spec), compiled: Arc::new(compiled) })
    }

    /// A walker scenario: `terrain` is a list of course segments for both feet (e.g.
    /// `[{"flat": 2.0}, {"stairs": 20, "rise": 0.15, "run": 0.3}]`) or a `[terrain]` dict;
    /// other keywords are keys of the `[walker]` table (`c`, `k`, `b`, `control`, `gait`, …) or
    /// top-level keys (`dt`, `sample_rate`, `schedule`, `disturbance`, `metrics`, `name`).
    #[staticmethod]
    #[pyo3(signature = (terrain = None, duration = None, **kwargs), text_signature = "(terrain=None, duration=10.0, **kwargs)")]
    fn walker(py: Python<'_>, terrain: Option<&Bound<'_, PyAny>>, duration: Option<&Bound<'_, PyAny>>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Scenario> {
        let err = |e: cpgwalk::ScenarioError| scenario_error(py, &e, None);
        let mut root = toml::Table::new();
        let duration = match duration {
            Some(d) => to_value(d, "duration").map_err(err)?,
            None => Some(Value::Float(10.0)),
        };
        if let Some(d) = duration {
            root.insert("duration".into(), d);
        }
        root.insert("walker".into(), Value::Table(toml::Table::new()));
        if let Some(t) = terrain {
            match to_value(t, "terrain").map_err(err)? {
                Some(Value::Array(a)) => {
                    let mut tt = toml::Table::new();
                    tt.insert("course".into(), Value::Array(a));
                    root.insert("terrain".into(), Value::Table(tt));
                }
                Some(v) => {
                    root.insert("terrain".into(), v);
                }
                None => {}
            }
        }
        let mut root = Value::Table(root);
        apply_changes(&mut root, true, None, kwargs).map_err(err)?;
        Scenario::from_value(py, root)
    }

    /// A copy with some values changed: keys are dotted paths into the scenario
    /// (`"walker.gait.k_f"`, `"oscillator[0].joint.k"`, `"oscillator.*.c"` for every
    /// oscillator); in a walker scenario `walker.` may be left out (`c=1.5`); in keyword
    /// arguments `__` stands for the dot. `None` resets a key to its default.
    #[pyo3(signature = (changes = None, /, **kwargs))]
    fn replace(&self, py: Python<'_>, changes: Option<&Bound<'_, PyAny>>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Scenario> {
        let err = |e: cpgwalk::ScenarioError| scenario_error(py, &e, None);
        let mut root = spec_to_value(&self.spec);
        apply_changes(&mut root, self.is_walker(), changes, kwargs).map_err(err)?;
        Scenario::from_value(py, root)
    }

    /// The scenario as a dict shaped like the scenario file (defaults left out).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_value(py, &spec_to_value(&self.spec))
    }

    /// The scenario as TOML text (reads back to an equal scenario).
    fn to_toml(&self) -> PyResult<String> {
        toml::to_string(&*self.spec).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    /// Whether this is a walker scenario (`[walker]`), else a network of oscillators.
    #[getter(is_walker)]
    fn py_is_walker(&self) -> bool {
        self.is_walker()
    }

    /// The display name (`""` if none).
    #[getter]
    fn name(&self) -> String {
        self.spec.name.clone().unwrap_or_default()
    }

    /// Simulated time, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.spec.duration
    }

    /// Integration step, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.compiled.net().dt
    }

    /// Number of integration steps of a run.
    #[getter]
    fn n_steps(&self) -> u64 {
        self.compiled.net().n_steps
    }

    /// PG names, in column order.
    #[getter]
    fn pg_names(&self) -> Vec<String> {
        self.compiled.net().pgs.iter().map(|p| p.name.clone()).collect()
    }

    /// Trajectory column names, as in `trajectory.csv`.
    #[getter(columns)]
    fn py_columns<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.columns())
    }

    /// The ground under foot `"l"` or `"r"` of a walker scenario: the course's polyline
    /// points, one row each (`x, y` in m; level ground continues after the last point).
    #[pyo3(signature = (foot = "l"))]
    fn terrain<'py>(&self, py: Python<'py>, foot: &str) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let i = match foot {
            "l" => 0,
            "r" => 1,
            _ => return Err(scenario_error(py, &parse_error("foot", format!("{foot:?}: must be \"l\" or \"r\"")), None)),
        };
        let Compiled::Walker(m) = &*self.compiled else {
            return Err(scenario_error(py, &parse_error("walker", "a network scenario has no terrain"), None));
        };
        let pts = m.terrain.course(i).points();
        let flat: Vec<f64> = pts.iter().flat_map(|p| [p.x, p.y]).collect();
        let a = numpy::ndarray::Array2::from_shape_vec((pts.len(), 2), flat).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        Ok(numpy::PyArray2::from_owned_array(py, a))
    }

    fn __repr__(&self) -> String {
        let kind = if self.is_walker() { "walker" } else { "network" };
        format!("<cpgwalk.Scenario {kind} {:?}, {} s>", self.name(), self.spec.duration)
    }
}
