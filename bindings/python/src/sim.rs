//! `cpgwalk.Walker` and `cpgwalk.Network`: step-by-step control over the core's live
//! simulation ([`cpgwalk::Sim`]). Every change goes through the core, which validates it like a
//! scenario file; a change after `n` steps equals a `[[schedule]]` entry at `t = n·dt`.

use crate::convert::to_value;
use crate::scenario::Scenario;
use crate::{parse_error, scenario_error, RunError};
use cpgwalk::Sim;
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};

/// Steps per chunk between checks for Ctrl-C in `step(n)`.
const CHUNK: u64 = 200_000;

/// Named body points of [`Walker::pose`], in row order (each as `x, y`): the core's layout.
use cpgwalk::layout::POINTS;

/// The common base of `Walker` and `Network`: a running simulation.
#[pyclass(module = "cpgwalk", name = "Simulation", subclass)]
pub struct Simulation {
    sim: Sim,
}

fn number(v: &Bound<'_, PyAny>, key: &str) -> Result<f64, cpgwalk::ScenarioError> {
    if v.is_instance_of::<pyo3::types::PyBool>() {
        return Err(parse_error(key, "must be a number, not a bool"));
    }
    v.extract::<f64>().map_err(|_| {
        let t = v.get_type().name().map(|n| n.to_string()).unwrap_or_default();
        parse_error(key, format!("must be a number, not a {t}"))
    })
}

impl Simulation {
    fn new(py: Python<'_>, scenario: &Bound<'_, PyAny>, want_walker: bool) -> PyResult<Simulation> {
        let what = if want_walker { "Walker" } else { "Network" };
        let s = scenario.cast::<Scenario>().map_err(|_| {
            let t = scenario.get_type().name().map(|n| n.to_string()).unwrap_or_default();
            PyTypeError::new_err(format!("{what}() needs a cpgwalk.Scenario, not a {t}"))
        })?;
        let s = s.get();
        if s.is_walker() != want_walker {
            let e = if want_walker {
                parse_error("walker", "this is a network scenario (no [walker] table): use cpgwalk.Network")
            } else {
                parse_error("walker", "this is a walker scenario: use cpgwalk.Walker")
            };
            return Err(scenario_error(py, &e, None));
        }
        let sim = Sim::from_spec((*s.spec).clone()).map_err(|e| scenario_error(py, &e, None))?;
        Ok(Simulation { sim })
    }

    fn count(n: &Bound<'_, PyAny>) -> PyResult<u64> {
        if n.is_instance_of::<pyo3::types::PyBool>() || !n.is_instance_of::<pyo3::types::PyInt>() && !n.hasattr("__index__")? {
            let t = n.get_type().name().map(|t| t.to_string()).unwrap_or_default();
            return Err(PyTypeError::new_err(format!("n must be an int, not a {t}")));
        }
        n.extract::<i64>()
            .ok()
            .and_then(|v| u64::try_from(v).ok())
            .ok_or_else(|| pyo3::exceptions::PyValueError::new_err(format!("n = {}: must be an int from 0 to 2**63 - 1", n.repr().map(|r| r.to_string()).unwrap_or_default())))
    }

    fn err(py: Python<'_>, e: cpgwalk::ScenarioError) -> PyErr {
        scenario_error(py, &e, None)
    }
}

#[pymethods]
impl Simulation {
    /// Advances `n` integration steps (of `dt`). Raises `RunError` if the state became
    /// non-finite.
    #[pyo3(signature = (n = None), text_signature = "(self, n=1)")]
    fn step(&mut self, py: Python<'_>, n: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let n: u64 = if let Some(n) = n { Self::count(n)? } else { 1 };
        let mut left = n;
        while left > 0 && !self.sim.faulted() {
            let k = left.min(CHUNK);
            let sim = &mut self.sim;
            if k >= 1000 {
                py.detach(|| sim.step(k));
            } else {
                sim.step(k);
            }
            left -= k;
            if left > 0 {
                py.check_signals()?;
            }
        }
        match self.sim.fault() {
            Some(f) => Err(RunError::new_err(f)),
            None => Ok(()),
        }
    }

    /// Sets parameters (`c`, `k`, `b`, `M`, `T1`, `T2`, `B`, `W`) of the PGs `target` names (a
    /// PG name, `"*"`, for the walker `"hips"` or `"shoulders"`, or several separated by
    /// commas) from the next step on, e.g. `w.set("hips", c=1.5, k=9)`. All or nothing.
    #[pyo3(signature = (target, /, **params))]
    fn set(&mut self, py: Python<'_>, target: &str, params: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        let Some(params) = params.filter(|p| !p.is_empty()) else {
            return Err(Self::err(py, parse_error("param", "give at least one parameter, e.g. set(\"hips\", c=1.5)")));
        };
        let mut trial = self.sim.clone();
        for (k, v) in params.iter() {
            let k: String = k.extract()?;
            let v = number(&v, &k).map_err(|e| Self::err(py, e))?;
            trial.set(target, &k, v).map_err(|e| Self::err(py, e))?;
        }
        self.sim = trial;
        Ok(())
    }

    /// The current value of parameter `param` of PG `pg`.
    fn get(&self, py: Python<'_>, pg: &str, param: &str) -> PyResult<f64> {
        self.sim.get(pg, param).map_err(|e| Self::err(py, e))
    }

    /// Adds `value` (rad) to the feedback `f` of the PGs `target` names for the next
    /// `duration` s (like a `[[disturbance]]` starting now).
    fn push(&mut self, py: Python<'_>, target: &str, value: &Bound<'_, PyAny>, duration: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = number(value, "value").map_err(|e| Self::err(py, e))?;
        let d = number(duration, "duration").map_err(|e| Self::err(py, e))?;
        self.sim.push(target, v, d).map_err(|e| Self::err(py, e))
    }

    /// Back to the start of the scenario (live parameter changes and pushes are dropped).
    fn reset(&mut self) {
        self.sim.reset();
    }

    /// Current time, s.
    #[getter]
    fn t(&self) -> f64 {
        self.sim.t()
    }

    /// Steps taken since the start.
    #[getter]
    fn steps(&self) -> u64 {
        self.sim.steps_taken()
    }

    /// Why the simulation stopped (it became non-finite), or `None`.
    #[getter]
    fn fault(&self) -> Option<String> {
        self.sim.fault()
    }

    /// PG names, in column order.
    #[getter]
    fn pg_names(&self) -> Vec<String> {
        self.sim.pg_names().into_iter().map(String::from).collect()
    }

    /// Names of the values of `row()`, as in `trajectory.csv`.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.sim.columns()
    }

    /// The current trajectory row (a new 1-D float64 array, one value per name in `columns`).
    fn row<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let mut r = Vec::new();
        self.sim.row(&mut r);
        PyArray1::from_vec(py, r)
    }

    /// The PG state: one row per PG (`pg_names`), columns `state_names`
    /// (`x1, x2, v1, v2, theta, omega`).
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let y = &self.sim.net_state().y;
        let flat: Vec<f64> = y.iter().flat_map(|r| r.iter().copied()).collect();
        let a = Array2::from_shape_vec((y.len(), cpgwalk::oscillator::STATE_LEN), flat).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        Ok(PyArray2::from_owned_array(py, a))
    }

    /// The scenario as it stands (with live gait, control and terrain changes folded in; live
    /// parameter changes and pushes are not part of it).
    #[getter]
    fn scenario(&self, py: Python<'_>) -> PyResult<Scenario> {
        Scenario::from_spec(py, self.sim.spec().clone())
    }

    /// The scenario that replays this session so far (the core's session record: live
    /// parameter changes as `[[schedule]]` step changes, pushes as `[[disturbance]]` entries,
    /// `duration` the time stepped since the start or the last `reset()`); `run(sim.session)`
    /// ends in the state the simulation is in now.
    #[getter]
    fn session(&self, py: Python<'_>) -> PyResult<Scenario> {
        Scenario::from_spec(py, self.sim.session_scenario())
    }

    /// Names of the columns of `state()`.
    #[classattr]
    fn state_names(py: Python<'_>) -> PyResult<Py<PyTuple>> {
        Ok(PyTuple::new(py, cpgwalk::oscillator::VAR_NAMES)?.unbind())
    }
}

/// The walking character, step by step: `Walker(scenario)` with a walker scenario.
#[pyclass(module = "cpgwalk", name = "Walker", extends = Simulation)]
pub struct Walker;

#[pymethods]
impl Walker {
    #[new]
    fn py_new(py: Python<'_>, scenario: &Bound<'_, PyAny>) -> PyResult<PyClassInitializer<Self>> {
        Ok(PyClassInitializer::from(Simulation::new(py, scenario, true)?).add_subclass(Walker))
    }

    /// Named body points (`points`), one row each: `x, y` in m.
    fn pose<'py>(slf: PyRef<'_, Self>, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let sim = &slf.as_super().sim;
        let mut row = Vec::new();
        sim.row(&mut row);
        let flat = row[sim.layout().group(cpgwalk::layout::Group::Points)].to_vec();
        let a = Array2::from_shape_vec((POINTS.len(), 2), flat).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        Ok(PyArray2::from_owned_array(py, a))
    }

    /// The stance foot, `"l"` or `"r"`.
    #[getter]
    fn stance(slf: PyRef<'_, Self>) -> &'static str {
        let Sim::Walker { state, .. } = &slf.as_super().sim else { unreachable!("a Walker holds a walker") };
        cpgwalk::walker::FOOT_NAMES[state.stance]
    }

    /// Sets gait rules (`[walker.gait]` keys, e.g. `k_f=0.4`) from the next step on. All or
    /// nothing.
    #[pyo3(signature = (**rules))]
    fn set_gait(mut slf: PyRefMut<'_, Self>, py: Python<'_>, rules: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        let Some(rules) = rules.filter(|p| !p.is_empty()) else {
            return Err(Simulation::err(py, parse_error("walker.gait", "give at least one gait rule, e.g. set_gait(k_f=0.4)")));
        };
        let base = slf.as_super();
        let mut trial = base.sim.clone();
        for (k, v) in rules.iter() {
            let k: String = k.extract()?;
            let v = number(&v, &format!("walker.gait.{k}")).map_err(|e| Simulation::err(py, e))?;
            trial.set_gait(&k, v).map_err(|e| Simulation::err(py, e))?;
        }
        base.sim = trial;
        Ok(())
    }

    /// Sets the walking style from the next step on, blended over `ramp` seconds (default 1;
    /// 0 = at once): a preset name (`"tired"`) or a dict of `[walker.style]` keys
    /// (`{"preset": "tired", "arm_swing": 0.4}`); see docs/styles.md. After the first step this
    /// is the scheduled style entry at that step (the session replays it; `reset` drops it),
    /// under manual or auto control. Validated like the file; on error nothing changes.
    #[pyo3(signature = (style, ramp=1.0))]
    fn set_style(mut slf: PyRefMut<'_, Self>, py: Python<'_>, style: &Bound<'_, PyAny>, ramp: f64) -> PyResult<()> {
        let value = to_value(style, "walker.style").map_err(|e| Simulation::err(py, e))?;
        let Some(value) = value else {
            return Err(Simulation::err(py, parse_error("walker.style", "None is not a style: give a preset name or a dict of knobs")));
        };
        let spec: cpgwalk::style_spec::StyleSpec = value.try_into().map_err(|e: toml::de::Error| Simulation::err(py, parse_error("walker.style", e.message().to_string())))?;
        slf.as_super().sim.set_style_ramp(spec, ramp).map_err(|e| Simulation::err(py, e))
    }

    /// Sets flat-ground targets from the next step on, blended over `ramp` seconds (default 1;
    /// 0 = at once): `speed` in m/s and/or `cadence` in steps/min; before the first step `None`
    /// clears one, after it `None` is no target and one is needed (a scheduled target entry,
    /// as `set_style`); see docs/styles.md.
    #[pyo3(signature = (speed=None, cadence=None, ramp=1.0))]
    fn set_target(mut slf: PyRefMut<'_, Self>, py: Python<'_>, speed: Option<f64>, cadence: Option<f64>, ramp: f64) -> PyResult<()> {
        slf.as_super().sim.set_target_ramp(speed, cadence, ramp).map_err(|e| Simulation::err(py, e))
    }

    /// Switches between `"manual"` and `"auto"` control from the next step on.
    fn set_control(mut slf: PyRefMut<'_, Self>, py: Python<'_>, control: &str) -> PyResult<()> {
        slf.as_super().sim.set_control(control).map_err(|e| Simulation::err(py, e))
    }

    /// Replaces the terrain without restarting the walk: a list of course segments for both
    /// feet, a `[terrain]` dict, or TOML text of a `[terrain]` table.
    fn set_terrain(mut slf: PyRefMut<'_, Self>, py: Python<'_>, terrain: &Bound<'_, PyAny>) -> PyResult<()> {
        let text = if let Ok(s) = terrain.cast::<PyString>() {
            s.extract::<String>()?
        } else {
            let v = match to_value(terrain, "terrain").map_err(|e| Simulation::err(py, e))? {
                Some(toml::Value::Array(a)) => {
                    let mut t = toml::Table::new();
                    t.insert("course".into(), toml::Value::Array(a));
                    toml::Value::Table(t)
                }
                Some(v) => v,
                None => return Err(Simulation::err(py, parse_error("terrain", "None is not a terrain (use [{\"flat\": 100.0}] for level ground)"))),
            };
            let mut root = toml::Table::new();
            root.insert("terrain".into(), v);
            toml::to_string(&root).map_err(|e| Simulation::err(py, parse_error("terrain", e.to_string())))?
        };
        slf.as_super().sim.set_terrain_toml(&text).map_err(|e| Simulation::err(py, e))
    }

    /// Gait numbers over the last few touchdowns: `steps`, `step_length` (m), `cadence`
    /// (steps/min), `speed` (m/s).
    fn gait_stats<'py>(slf: PyRef<'_, Self>, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = slf.as_super().sim.gait_stats();
        let d = PyDict::new(py);
        d.set_item("steps", g.steps)?;
        d.set_item("step_length", g.step_length)?;
        d.set_item("cadence", g.cadence)?;
        d.set_item("speed", g.speed)?;
        Ok(d)
    }

    /// Names of the rows of `pose()`.
    #[classattr]
    fn points(py: Python<'_>) -> PyResult<Py<PyTuple>> {
        Ok(PyTuple::new(py, POINTS)?.unbind())
    }
}

/// A network of oscillators, step by step: `Network(scenario)` with a network scenario.
#[pyclass(module = "cpgwalk", name = "Network", extends = Simulation)]
pub struct Network;

#[pymethods]
impl Network {
    #[new]
    fn py_new(py: Python<'_>, scenario: &Bound<'_, PyAny>) -> PyResult<PyClassInitializer<Self>> {
        Ok(PyClassInitializer::from(Simulation::new(py, scenario, false)?).add_subclass(Network))
    }
}
