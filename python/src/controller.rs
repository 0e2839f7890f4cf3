//! Python controllers: an object with `period_s` and `update(t, obs)` returning a command dict
//! flies as a registered controller (`qms::control::register_or_replace`), by its name, in
//! runs and sweeps beside the built-in ones. Its state is the Python object itself: a run
//! flies the object it was given (its `reset()` called first, when it has one); a sweep flies
//! a fresh one per run (a class or factory is called, an object deep-copied).

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use qms::control::{
    Command, ControlInput, ControlLaw, ControlStep, ControllerKind, ControllerState,
    CustomController,
};
use std::sync::Arc;

/// How a run gets its Python controller object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fresh {
    /// The object given, `reset()` first if it has one (`qms.run`).
    Same,
    /// A deep copy of the object given (`qms.sweep`: runs in parallel never share state).
    Copy,
    /// The class or factory given, called with no arguments.
    Call,
}

/// A Python controller as a law.
#[derive(Debug)]
pub struct PyLaw {
    name: String,
    template: Py<PyAny>,
    fresh: Fresh,
}

/// A run's Python controller object, or why it could not be made.
#[derive(Clone, Debug)]
pub struct PyState(Result<Arc<Py<PyAny>>, String>);

impl PartialEq for PyState {
    fn eq(&self, other: &Self) -> bool {
        match (&self.0, &other.0) {
            (Ok(a), Ok(b)) => Arc::ptr_eq(a, b),
            (Err(a), Err(b)) => a == b,
            _ => false,
        }
    }
}

/// The name a controller object flies under: its `name` attribute, else its class's name in
/// lower case (letters, digits, `_`, `-`).
fn name_of(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(name) = obj.getattr("name")
        && let Ok(name) = name.extract::<String>()
    {
        return Ok(name);
    }
    let class = if obj.is_instance_of::<pyo3::types::PyType>() {
        obj.getattr("__name__")?
    } else {
        obj.getattr("__class__")?.getattr("__name__")?
    };
    let raw: String = class.extract()?;
    let mut name = String::new();
    for c in raw.chars() {
        if c.is_ascii_alphanumeric() {
            name.push(c.to_ascii_lowercase());
        } else if c == '_' || c == '-' {
            name.push(c);
        }
    }
    Ok(name)
}

/// Register `obj` (a controller object, or a class or factory of them) as a controller;
/// its kind. A `ValueError` says what is missing or wrong.
pub fn register(obj: &Bound<'_, PyAny>, fresh: Fresh) -> PyResult<ControllerKind> {
    let has_update = obj.hasattr("update")? && !obj.is_instance_of::<pyo3::types::PyType>();
    let (fresh, probe) = match (has_update, fresh) {
        (true, f) => (f, obj.clone()),
        (false, _) if obj.is_callable() => (Fresh::Call, obj.call0()?),
        (false, _) => {
            return Err(crate::convert::value_error(
                "controller: expected a built-in controller's name, an object with `period_s` and `update(t, obs)`, or a class making one",
            ));
        }
    };
    if !probe.hasattr("update")? {
        return Err(crate::convert::value_error(
            "controller: the object has no `update(t, obs)` method",
        ));
    }
    let period_s: f64 = probe
        .getattr("period_s")
        .map_err(|_| {
            crate::convert::value_error(
                "controller: the object has no `period_s` (its sample period, s)",
            )
        })?
        .extract()
        .map_err(|_| {
            crate::convert::value_error("controller: `period_s` must be a number of seconds")
        })?;
    let name = name_of(&probe)?;
    let law = PyLaw {
        name,
        template: obj.clone().unbind(),
        fresh,
    };
    qms::control::register_or_replace(CustomController {
        law: Arc::new(law),
        period_s,
    })
    .map_err(crate::convert::value_error)
}

fn array<'py>(py: Python<'py>, values: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, values)
}

/// What the controller is told: the time, the measured state, the setpoint with rates and
/// accelerations (RotorPy's names for the position and yaw), the payload, the nominal model.
fn observation<'py>(py: Python<'py>, input: &ControlInput<'_>) -> PyResult<Bound<'py, PyDict>> {
    let sp = &input.setpoint.q6;
    let pick = |ks: &[usize], f: fn(&qms::trajectory::Sample) -> f64| -> Vec<f64> {
        ks.iter().map(|&k| f(&sp[k])).collect()
    };
    let setpoint = PyDict::new(py);
    setpoint.set_item("x", array(py, &pick(&[0, 1, 2], |s| s.pos)))?;
    setpoint.set_item("x_dot", array(py, &pick(&[0, 1, 2], |s| s.vel)))?;
    setpoint.set_item("x_ddot", array(py, &pick(&[0, 1, 2], |s| s.acc)))?;
    setpoint.set_item("yaw", sp[3].pos)?;
    setpoint.set_item("yaw_dot", sp[3].vel)?;
    setpoint.set_item("yaw_ddot", sp[3].acc)?;
    setpoint.set_item("joints", array(py, &pick(&[4, 5], |s| s.pos)))?;
    setpoint.set_item("joints_dot", array(py, &pick(&[4, 5], |s| s.vel)))?;
    setpoint.set_item("joints_ddot", array(py, &pick(&[4, 5], |s| s.acc)))?;
    let obs = PyDict::new(py);
    obs.set_item("time_s", input.time_s)?;
    obs.set_item("q", array(py, input.q))?;
    obs.set_item("dq", array(py, input.dq))?;
    obs.set_item("setpoint", setpoint)?;
    obs.set_item("payload_kg", input.payload_kg)?;
    obs.set_item("period_s", input.period_s)?;
    obs.set_item("nominal_mass_kg", input.cascade.nominal_mass_kg)?;
    obs.set_item("gravity_m_s2", input.cascade.gravity_m_s2)?;
    obs.set_item("max_tilt_rad", input.cascade.max_tilt_rad)?;
    Ok(obs)
}

/// `N` numbers from a command value (a list, tuple or numpy array).
fn numbers<const N: usize>(key: &str, value: &Bound<'_, PyAny>) -> Result<[f64; N], String> {
    let list: Vec<f64> = if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        value
            .extract()
            .map_err(|_| format!("`{key}`: expected {N} numbers"))?
    } else if value.hasattr("tolist").unwrap_or(false) {
        let v = value.call_method0("tolist").map_err(|e| e.to_string())?;
        if let Ok(x) = v.extract::<f64>() {
            vec![x]
        } else {
            v.extract()
                .map_err(|_| format!("`{key}`: expected {N} numbers"))?
        }
    } else if let Ok(x) = value.extract::<f64>() {
        vec![x]
    } else {
        return Err(format!(
            "`{key}`: expected {N} numbers, got {}",
            type_name(value)
        ));
    };
    list.try_into()
        .map_err(|l: Vec<f64>| format!("`{key}`: expected {N} numbers, got {}", l.len()))
}

fn type_name(value: &Bound<'_, PyAny>) -> String {
    value
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".to_owned())
}

/// The keys a command may have, each with the names RotorPy uses where they fit.
const KEYS: [&str; 8] = [
    "rotor_speeds_rad_s",
    "cmd_motor_speeds",
    "thrust_n",
    "cmd_thrust",
    "moments_nm",
    "cmd_moment",
    "attitude_rad",
    "joint_torques_nm",
];

/// A command dict at one of the interface's levels.
pub fn command_of(value: &Bound<'_, PyAny>) -> Result<Command, String> {
    let dict = value
        .cast::<PyDict>()
        .map_err(|_| format!("update() must return a dict, got {}", type_name(value)))?;
    let get = |names: &[&str]| -> Result<Option<Bound<'_, PyAny>>, String> {
        let mut found = None;
        for n in names {
            if let Some(v) = dict.get_item(n).map_err(|e| e.to_string())? {
                if found.is_some() {
                    return Err(format!("give one of {}, not both", names.join(" or ")));
                }
                found = Some(v);
            }
        }
        Ok(found)
    };
    for (key, _) in dict.iter() {
        let key: String = key
            .extract()
            .map_err(|_| "command keys must be strings".to_owned())?;
        if !KEYS.contains(&key.as_str()) {
            return Err(format!(
                "unknown command key `{key}` (allowed: {})",
                KEYS.join(", ")
            ));
        }
    }
    let joint_torques_nm = match get(&["joint_torques_nm"])? {
        Some(v) => numbers::<2>("joint_torques_nm", &v)?,
        None => [0.0; 2],
    };
    let speeds = get(&["rotor_speeds_rad_s", "cmd_motor_speeds"])?;
    let thrust = get(&["thrust_n", "cmd_thrust"])?;
    let moments = get(&["moments_nm", "cmd_moment"])?;
    let attitude = get(&["attitude_rad"])?;
    match (speeds, thrust, moments, attitude) {
        (Some(w), None, None, None) => Ok(Command::RotorSpeeds {
            speeds_rad_s: numbers::<4>("rotor_speeds_rad_s", &w)?,
            joint_torques_nm,
        }),
        (None, Some(t), Some(m), None) => Ok(Command::ThrustMoments {
            thrust_n: numbers::<1>("thrust_n", &t)?[0],
            moments_nm: numbers::<3>("moments_nm", &m)?,
            joint_torques_nm,
        }),
        (None, Some(t), None, Some(a)) => Ok(Command::ThrustAttitude {
            thrust_n: numbers::<1>("thrust_n", &t)?[0],
            attitude_rad: numbers::<3>("attitude_rad", &a)?,
            joint_torques_nm,
        }),
        _ => Err("a command is `rotor_speeds_rad_s`, or `thrust_n` with `moments_nm`, or `thrust_n` with `attitude_rad` (each with `joint_torques_nm`)".to_owned()),
    }
}

impl PyLaw {
    fn fresh_object(&self) -> Result<Arc<Py<PyAny>>, String> {
        Python::attach(|py| {
            let template = self.template.bind(py);
            let obj = match self.fresh {
                Fresh::Same => {
                    if template.hasattr("reset").unwrap_or(false) {
                        template
                            .call_method0("reset")
                            .map_err(|e| format!("reset() raised {e}"))?;
                    }
                    template.clone()
                }
                Fresh::Copy => py
                    .import("copy")
                    .and_then(|c| c.call_method1("deepcopy", (template,)))
                    .map_err(|e| format!("the controller cannot be copied for this run: {e}"))?,
                Fresh::Call => template
                    .call0()
                    .map_err(|e| format!("making the controller raised {e}"))?,
            };
            Ok(Arc::new(obj.unbind()))
        })
    }
}

impl ControlLaw for PyLaw {
    fn name(&self) -> &str {
        &self.name
    }

    fn initial_state(&self) -> ControllerState {
        ControllerState::new(PyState(self.fresh_object()))
    }

    fn step(&self, state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        // The simulation calls `try_step`; a plain `step` that fails commands nothing.
        self.try_step(state, input)
            .unwrap_or(ControlStep::of(Command::RotorSpeeds {
                speeds_rad_s: [0.0; 4],
                joint_torques_nm: [0.0; 2],
            }))
    }

    fn try_step(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
    ) -> Result<ControlStep, String> {
        let obj = match state.get::<PyState>() {
            Some(PyState(Ok(obj))) => Arc::clone(obj),
            Some(PyState(Err(e))) => return Err(e.clone()),
            None => return Err("the controller's state is not a Python controller's".into()),
        };
        Python::attach(|py| {
            let obs = observation(py, input).map_err(|e| e.to_string())?;
            let out = obj
                .bind(py)
                .call_method1("update", (input.time_s, obs))
                .map_err(|e| format!("update() raised {e}"))?;
            let command =
                command_of(&out).map_err(|e| format!("update() returned a bad command: {e}"))?;
            Ok(ControlStep::of(command))
        })
    }
}
