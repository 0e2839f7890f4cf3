//! `qms.Scenario`: a checked scenario (the paper's, a file's, or text), its sections read as
//! dicts and replaced from Python, checked with the core's messages.

use crate::convert::{from_python, to_python, value_error};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// A checked scenario: its parameters, start, moves, payload events, gains and disturbances.
/// Immutable: `replace` returns a new one.
#[pyclass(module = "qms._qms", frozen, from_py_object)]
#[derive(Clone, Debug)]
pub struct Scenario {
    pub inner: qms::scenario::Scenario,
}

/// Remove every null (an absent optional field): TOML has none.
fn strip_nulls(value: &mut serde_json::Value) {
    match value {
        serde_json::Value::Object(map) => {
            map.retain(|_, v| !v.is_null());
            map.values_mut().for_each(strip_nulls);
        }
        serde_json::Value::Array(items) => items.iter_mut().for_each(strip_nulls),
        _ => {}
    }
}

#[pymethods]
impl Scenario {
    /// The paper's scenario (section 6: pick a 150 g payload at 15 s, place it at 65 s; 100 s).
    #[staticmethod]
    fn paper() -> Self {
        Self {
            inner: qms::scenario::Scenario::paper(),
        }
    }

    /// A scenario file (TOML), checked; a `ValueError` names the file, line and field.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        qms::scenario::Scenario::load(&path)
            .map(|inner| Self { inner })
            .map_err(|e| value_error(e.to_string()))
    }

    /// Scenario text (TOML), checked.
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<Self> {
        qms::scenario::Scenario::from_toml_str(text, None)
            .map(|inner| Self { inner })
            .map_err(|e| value_error(e.to_string()))
    }

    /// Its title.
    #[getter]
    fn name(&self) -> String {
        self.inner.file.name.clone()
    }

    /// Its length, s.
    #[getter]
    fn duration_s(&self) -> f64 {
        self.inner.file.duration_s
    }

    /// The controller it names as its default.
    #[getter]
    fn controller(&self) -> String {
        self.inner.controller.name().to_owned()
    }

    /// Its `[disturbances]` section as a dict (None: the undisturbed world).
    #[getter]
    fn disturbances<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.inner.file.disturbances)
    }

    /// The whole file as a dict (the sections of a scenario file).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.inner.file)
    }

    /// The file as TOML text (`Scenario.from_toml` reads it back).
    fn to_toml(&self) -> PyResult<String> {
        self.inner.file.to_toml().map_err(value_error)
    }

    /// A copy with whole sections replaced (`duration_s=20`, `disturbances={...}`,
    /// `rates={...}`, `waypoints=[...]`; None removes an optional section), checked as a
    /// file is: a `ValueError` names the field and the allowed values.
    #[pyo3(signature = (**sections))]
    fn replace(&self, sections: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut file =
            serde_json::to_value(&self.inner.file).map_err(|e| value_error(e.to_string()))?;
        if let Some(sections) = sections {
            let object = file.as_object_mut().expect("a scenario file is an object");
            for (key, value) in sections.iter() {
                let key: String = key.extract()?;
                let value = from_python(&value)?;
                if value.is_null() {
                    object.remove(&key);
                } else {
                    object.insert(key, value);
                }
            }
        }
        // Through the file format and its check: the same messages as a file's.
        strip_nulls(&mut file);
        let text = toml::to_string(&file).map_err(|e| value_error(e.to_string()))?;
        qms::scenario::Scenario::from_toml_str(&text, None)
            .map(|inner| Self { inner })
            .map_err(|e| {
                value_error(match &e.field {
                    Some(field) => format!("field `{field}`: {}", e.message),
                    None => e.message,
                })
            })
    }

    /// A copy cut at `duration_s`: that length, and only the moves and payload events that
    /// end by then.
    fn until(&self, duration_s: f64) -> PyResult<Self> {
        let mut file = self.inner.file.clone();
        file.cut_at(duration_s);
        qms::scenario::Scenario::check(file)
            .map(|inner| Self { inner })
            .map_err(|e| value_error(e.to_string()))
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, {} s, {} waypoints, {})",
            self.inner.file.name,
            self.inner.file.duration_s,
            self.inner.file.waypoints.len(),
            if self.inner.disturbances.is_some() {
                "disturbed"
            } else {
                "calm"
            }
        )
    }
}
