//! Python values ⇄ the scenario's TOML value tree ⇄ [`cpgwalk::Spec`].
//!
//! The conversion is generic: a dict is a TOML table, a list an array, and the serde mirror of
//! the scenario file (`deny_unknown_fields`) decides what is a valid key or type, so a dict
//! obeys exactly the rules of a scenario file.

use crate::parse_error;
use cpgwalk::{ScenarioError, Spec};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyComplex, PyDict, PyFloat, PyInt, PyList, PyMapping, PyString, PyTuple};
use toml::Value;

type R<T> = Result<T, ScenarioError>;

/// Deepest nesting accepted in a dict (a scenario needs five levels; this guards against
/// self-referencing lists).
const MAX_DEPTH: usize = 32;

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "object".into())
}

fn short_repr(obj: &Bound<'_, PyAny>) -> String {
    let r = obj.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".into());
    if r.chars().count() > 60 {
        format!("{}…", r.chars().take(60).collect::<String>())
    } else {
        r
    }
}

/// A Python value as a TOML value. `None` gives `Ok(None)`: in a dict it means "leave the key
/// out" (take its default).
pub fn to_value(obj: &Bound<'_, PyAny>, path: &str) -> R<Option<Value>> {
    to_value_at(obj, path, 0)
}

fn to_value_at(obj: &Bound<'_, PyAny>, path: &str, depth: usize) -> R<Option<Value>> {
    if depth > MAX_DEPTH {
        return Err(parse_error(path, "nested too deeply"));
    }
    if obj.is_none() {
        return Ok(None);
    }
    if obj.is_instance_of::<PyBool>() {
        return Ok(Some(Value::Boolean(obj.is_truthy().unwrap_or(false))));
    }
    if obj.is_instance_of::<PyInt>() {
        return Ok(Some(int_value(obj, path)?));
    }
    if obj.is_instance_of::<PyFloat>() {
        let f: f64 = obj.extract().map_err(|_| parse_error(path, "not a number"))?;
        return Ok(Some(Value::Float(f)));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Some(Value::String(s.extract::<String>().map_err(|_| parse_error(path, "not valid UTF-8 text"))?)));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        return Ok(Some(Value::Table(table_from_items(d.items().as_any(), path, depth)?)));
    }
    if let Ok(m) = obj.cast::<PyMapping>() {
        let items = m.items().map_err(|_| parse_error(path, "a mapping whose items cannot be read"))?;
        return Ok(Some(Value::Table(table_from_items(items.as_any(), path, depth)?)));
    }
    let is_seq = obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() || obj.hasattr("__array__").unwrap_or(false);
    if is_seq {
        // Lists, tuples and numpy arrays (a 0-d array is a number, below).
        if obj.len().is_ok() {
            let mut out = Vec::new();
            let iter = obj.try_iter().map_err(|_| parse_error(path, "a sequence that cannot be iterated"))?;
            for (i, item) in iter.enumerate() {
                let item = item.map_err(|e| parse_error(format!("{path}[{i}]"), e.to_string()))?;
                let p = format!("{path}[{i}]");
                match to_value_at(&item, &p, depth + 1)? {
                    Some(v) => out.push(v),
                    None => return Err(parse_error(p, "None is not allowed in a list")),
                }
            }
            return Ok(Some(Value::Array(out)));
        }
    }
    // A complex number is not a real one: `numpy.complex128(1+2j)` has `__float__`, which
    // would silently drop the imaginary part.
    if is_complex(obj) {
        return Err(parse_error(path, format!("{} is a complex number; a real number is needed", short_repr(obj))));
    }
    // numpy scalars and other number types: integers by `__index__`, reals by `__float__`.
    if obj.hasattr("__index__").unwrap_or(false) {
        if let Ok(i) = obj.call_method0("__index__") {
            return Ok(Some(int_value(&i, path)?));
        }
    }
    if obj.hasattr("__float__").unwrap_or(false) {
        if let Ok(f) = obj.extract::<f64>() {
            return Ok(Some(Value::Float(f)));
        }
    }
    Err(parse_error(path, format!("{} of type {} cannot be a scenario value (use numbers, strings, booleans, lists and dicts)", short_repr(obj), type_name(obj))))
}

/// A Python `complex`, or a number registered as `numbers.Complex` but not `numbers.Real`
/// (numpy's complex64 and complex128).
fn is_complex(obj: &Bound<'_, PyAny>) -> bool {
    if obj.is_instance_of::<PyComplex>() {
        return true;
    }
    let Ok(numbers) = obj.py().import("numbers") else { return false };
    let is = |name: &str| numbers.getattr(name).and_then(|c| obj.is_instance(&c)).unwrap_or(false);
    is("Complex") && !is("Real")
}

fn int_value(obj: &Bound<'_, PyAny>, path: &str) -> R<Value> {
    if let Ok(i) = obj.extract::<i64>() {
        return Ok(Value::Integer(i));
    }
    // Beyond 64 bits: as a float, so that the key's range check reports it.
    match obj.extract::<f64>() {
        Ok(f) if f.is_finite() => Ok(Value::Float(f)),
        _ => Err(parse_error(path, format!("{}: integer too large", short_repr(obj)))),
    }
}

fn table_from_items(items: &Bound<'_, PyAny>, path: &str, depth: usize) -> R<toml::Table> {
    let mut t = toml::Table::new();
    let iter = items.try_iter().map_err(|_| parse_error(path, "a mapping whose items cannot be read"))?;
    for item in iter {
        let item = item.map_err(|e| parse_error(path, e.to_string()))?;
        let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract().map_err(|_| parse_error(path, "a mapping whose items are not pairs"))?;
        let key: String = match k.cast::<PyString>() {
            Ok(s) => s.extract::<String>().map_err(|_| parse_error(path, "a key that is not valid UTF-8"))?,
            Err(_) => return Err(parse_error(path, format!("the key {} is not a string", short_repr(&k)))),
        };
        let p = join(path, &key);
        if let Some(v) = to_value_at(&v, &p, depth + 1)? {
            t.insert(key, v);
        }
    }
    Ok(t)
}

/// A TOML value as a Python value (tables as dicts, arrays as lists).
pub fn from_value<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        Value::Float(f) => PyFloat::new(py, *f).into_any(),
        Value::Boolean(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Datetime(d) => PyString::new(py, &d.to_string()).into_any(),
        Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(from_value(py, x)?)?;
            }
            l.into_any()
        }
        Value::Table(t) => {
            let d = PyDict::new(py);
            for (k, x) in t {
                d.set_item(k, from_value(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// The spec a TOML value tree describes; errors name the dotted path of the offending key.
pub fn spec_from_value(v: Value) -> R<Spec> {
    serde_path_to_error::deserialize::<_, Spec>(v).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." { String::new() } else { path };
        let message = e.into_inner().message().to_string();
        // As the CLI does, a missing key is named by its path.
        let key = match message.strip_prefix("missing field `").and_then(|r| r.split('`').next()) {
            Some(field) => join(&path, field),
            None => path,
        };
        parse_error(key, message)
    })
}

/// The TOML value tree of a spec.
pub fn spec_to_value(spec: &Spec) -> Value {
    Value::try_from(spec).expect("a parsed spec serializes")
}

/// One step of a dotted path.
#[derive(Clone, Debug, PartialEq)]
enum Seg {
    Key(String),
    Index(usize),
    /// `*`: every element of an array.
    All,
}

/// Parses `walker.gait.k_f`, `oscillator[1].joint.k`, `oscillator.1.c`, `oscillator.*.c`.
fn parse_path(path: &str) -> R<Vec<Seg>> {
    let bad = || parse_error(path, "not a key path (write e.g. `walker.c`, `oscillator[0].joint.k` or `oscillator.*.c`)");
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(b) => (&part[..b], &part[b..]),
            None => (part, ""),
        };
        if name == "*" {
            out.push(Seg::All);
        } else if !name.is_empty() && name.bytes().all(|b| b.is_ascii_digit()) {
            out.push(Seg::Index(name.parse().map_err(|_| bad())?));
        } else if !name.is_empty() {
            out.push(Seg::Key(name.to_string()));
        } else if rest.is_empty() {
            return Err(bad());
        }
        while !rest.is_empty() {
            let end = rest.find(']').ok_or_else(bad)?;
            let inner = &rest[1..end];
            out.push(if inner == "*" { Seg::All } else { Seg::Index(inner.parse().map_err(|_| bad())?) });
            rest = &rest[end + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(bad());
            }
        }
    }
    if out.is_empty() {
        return Err(bad());
    }
    Ok(out)
}

/// Sets (or, with `None`, removes, i.e. resets to its default) the value at `path`, creating
/// tables on the way.
pub fn set_path(root: &mut Value, path: &str, value: Option<Value>) -> R<()> {
    let segs = parse_path(path)?;
    set_segs(root, &segs, path, &value)
}

fn set_segs(node: &mut Value, segs: &[Seg], path: &str, value: &Option<Value>) -> R<()> {
    let (seg, rest) = segs.split_first().expect("non-empty path");
    match seg {
        Seg::Key(k) => {
            let Value::Table(t) = node else {
                return Err(parse_error(path, format!("`{k}` is looked up in a value that is not a table")));
            };
            if rest.is_empty() {
                match value {
                    Some(v) => {
                        t.insert(k.clone(), v.clone());
                    }
                    None => {
                        t.remove(k);
                    }
                }
                Ok(())
            } else {
                let child = t.entry(k.clone()).or_insert_with(|| Value::Table(toml::Table::new()));
                set_segs(child, rest, path, value)
            }
        }
        Seg::Index(i) => {
            let Value::Array(a) = node else {
                return Err(parse_error(path, format!("index [{i}] of a value that is not a list")));
            };
            let n = a.len();
            let child = a.get_mut(*i).ok_or_else(|| parse_error(path, format!("index [{i}] out of range (the list has {n} elements)")))?;
            if rest.is_empty() {
                match value {
                    Some(v) => *child = v.clone(),
                    None => return Err(parse_error(path, "a list element cannot be None")),
                }
                Ok(())
            } else {
                set_segs(child, rest, path, value)
            }
        }
        Seg::All => {
            let Value::Array(a) = node else {
                return Err(parse_error(path, "`*` of a value that is not a list"));
            };
            if a.is_empty() {
                return Err(parse_error(path, "`*` of an empty list"));
            }
            for child in a.iter_mut() {
                if rest.is_empty() {
                    match value {
                        Some(v) => *child = v.clone(),
                        None => return Err(parse_error(path, "a list element cannot be None")),
                    }
                } else {
                    set_segs(child, rest, path, value)?;
                }
            }
            Ok(())
        }
    }
}

/// Whether `key` is a top-level key of a scenario file, asked of the serde mirror itself.
pub fn is_top_level_key(key: &str) -> bool {
    let mut t = toml::Table::new();
    t.insert("duration".into(), Value::Float(1.0));
    t.insert(key.into(), Value::Boolean(true));
    match spec_from_value(Value::Table(t)) {
        Err(e) => !e.to_string().contains(&format!("unknown field `{key}`")),
        Ok(_) => true,
    }
}
