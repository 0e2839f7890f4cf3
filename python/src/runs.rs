//! `qms.run` and `qms.sweep`: the core's headless runs, with the columns of `qms run`'s CSV as
//! numpy arrays and the metrics of its `metrics.json`; a sweep's `runs.csv` and summary.

use crate::controller::{Fresh, register};
use crate::convert::{to_python, value_error};
use crate::scenario::Scenario;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use qms::control::ControllerKind;
use qms::run::{Cell, Fanout, MetricsAccumulator, Recorder, Sample, for_each_cell};
use qms::simulation::EventRecord;

/// Each column's values as a run goes.
struct Columns {
    air: bool,
    values: Vec<Vec<f64>>,
}

impl Recorder for Columns {
    fn record(&mut self, sample: &Sample, _events: &[EventRecord]) {
        let mut i = 0;
        let values = &mut self.values;
        let _ = for_each_cell::<()>(sample, self.air, |cell| {
            values[i].push(match cell {
                Cell::Number(x) => x,
                Cell::Flag(b) => f64::from(u8::from(b)),
            });
            i += 1;
            Ok(())
        });
    }
}

/// The kind of `controller`: a name, or a Python controller (registered).
fn kind_of(
    scenario: &Scenario,
    controller: Option<&Bound<'_, PyAny>>,
    fresh: Fresh,
) -> PyResult<ControllerKind> {
    match controller {
        None => Ok(scenario.inner.controller),
        Some(c) => {
            if let Ok(name) = c.extract::<String>() {
                ControllerKind::parse(&name).ok_or_else(|| {
                    value_error(format!(
                        "controller: unknown controller `{name}` (allowed: {})",
                        ControllerKind::names()
                    ))
                })
            } else {
                register(c, fresh)
            }
        }
    }
}

/// Fly `scenario` with `controller` (a built-in's or a registered one's name, or a Python
/// controller object; None: the scenario's own). Returns a dict: `columns` (every CSV column
/// by name, numpy arrays), `metrics` (as `metrics.json`), `status` (`completed`, `crashed`,
/// `diverged`), `reason`, `end_time_s`, `events`.
#[pyfunction]
#[pyo3(signature = (scenario, controller=None))]
pub fn run<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    controller: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let kind = kind_of(scenario, controller.as_ref(), Fresh::Same)?;
    let s = &scenario.inner;
    let air = s.disturbances.is_some();
    let names = qms::run::columns(air);
    let (columns, metrics, outcome) = py.detach(|| {
        let sim = s.simulation(kind, None);
        let mut acc = MetricsAccumulator::new(s);
        let mut columns = Columns {
            air,
            values: vec![
                Vec::with_capacity((s.total_steps() / s.log_every().max(1)) as usize + 2);
                names.len()
            ],
        };
        let outcome = {
            let mut fan = Fanout {
                recorders: vec![&mut acc, &mut columns],
            };
            qms::run::run_with(&sim, true, &mut fan)
        };
        let metrics = acc.finish(
            kind,
            &outcome.status,
            &outcome.mixer_model,
            &outcome.compute,
        );
        (columns, metrics, outcome)
    });
    let out = PyDict::new(py);
    let cols = PyDict::new(py);
    for (name, values) in names.iter().zip(columns.values) {
        cols.set_item(name, PyArray1::from_vec(py, values))?;
    }
    out.set_item("columns", cols)?;
    out.set_item("metrics", to_python(py, &metrics)?)?;
    let (status, end, reason) = match &outcome.status {
        qms::plant::SimStatus::Running => ("completed", s.file.duration_s, None),
        qms::plant::SimStatus::Crashed { time_s, reason } => {
            ("crashed", *time_s, Some(reason.clone()))
        }
        qms::plant::SimStatus::Diverged { time_s, reason } => {
            ("diverged", *time_s, Some(reason.clone()))
        }
    };
    out.set_item("status", status)?;
    out.set_item("reason", reason)?;
    out.set_item("end_time_s", end)?;
    out.set_item("controller", kind.name())?;
    let events = PyList::empty(py);
    for e in &outcome.events {
        let d = PyDict::new(py);
        d.set_item("time_s", e.time_s)?;
        d.set_item(
            "action",
            match e.action {
                qms::simulation::PayloadAction::Pick { .. } => "pick",
                qms::simulation::PayloadAction::Place => "place",
            },
        )?;
        d.set_item("gripper_position_m", e.gripper_position_m.to_vec())?;
        d.set_item("error", e.error.clone())?;
        events.append(d)?;
    }
    out.set_item("events", events)?;
    Ok(out)
}

/// Run the sweep of the spec file at `path` (`qms sweep`'s), with `controllers` (Python
/// controllers, classes or factories: registered by name first, so that the spec can name
/// them) on `jobs` threads (None: every core). Returns (`runs.csv` text, the summary as JSON
/// text).
#[pyfunction]
#[pyo3(signature = (path, controllers=None, jobs=None))]
pub fn sweep(
    py: Python<'_>,
    path: std::path::PathBuf,
    controllers: Option<Vec<Bound<'_, PyAny>>>,
    jobs: Option<usize>,
) -> PyResult<(String, String)> {
    for c in controllers.unwrap_or_default() {
        register(&c, Fresh::Copy)?;
    }
    let loaded = qms::sweep::spec::load(&path).map_err(|e| value_error(e.to_string()))?;
    let sweep = &loaded.sweep;
    let jobs = jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let (csv, summary) = py
        .detach(|| {
            let indices = sweep.run_indices(None);
            let stop = std::sync::atomic::AtomicBool::new(false);
            let result = qms::sweep::batch::run_batch(sweep, &indices, jobs, &stop, &|_| {})?;
            let csv = qms::sweep::rows::runs_csv(sweep, &result.rows);
            let summary = qms::sweep::Summary::of(sweep, &result.rows).to_json();
            Ok::<_, String>((csv, summary))
        })
        .map_err(value_error)?;
    Ok((csv, summary))
}

/// Every controller's name (the built-in ones, then the registered ones).
#[pyfunction]
pub fn controllers() -> Vec<String> {
    ControllerKind::all()
        .iter()
        .map(|k| k.name().to_owned())
        .collect()
}
