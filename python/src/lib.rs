//! `qms._qms`: the Python package's Rust side, a thin layer over the QMS core (no physics
//! here): scenarios, runs and sweeps with every front end's controllers and Python ones, the
//! kinematics and dynamics over numpy arrays, and the learning environments. The GIL is
//! released while the core runs.

use pyo3::prelude::*;

mod controller;
mod convert;
mod env;
mod runs;
mod scenario;
mod services;

#[pymodule]
fn _qms(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<scenario::Scenario>()?;
    m.add_class::<env::Env>()?;
    m.add_class::<env::VecEnv>()?;
    m.add_class::<env::Agent>()?;
    m.add_function(wrap_pyfunction!(runs::run, m)?)?;
    m.add_function(wrap_pyfunction!(runs::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(runs::controllers, m)?)?;
    m.add_function(wrap_pyfunction!(services::fk, m)?)?;
    m.add_function(wrap_pyfunction!(services::ik, m)?)?;
    m.add_function(wrap_pyfunction!(services::dynamics, m)?)?;
    m.add_function(wrap_pyfunction!(env::spaces, m)?)?;
    m.add(
        "OBSERVATION_NAMES",
        qms::learning::OBSERVATION_NAMES.to_vec(),
    )?;
    m.add("ACTION_SIZE", qms::learning::ACTION_SIZE)?;
    m.add("CRASH_REWARD", qms::learning::CRASH_REWARD)?;
    m.add("AGENT_PERIOD_S", qms::learning::AGENT_PERIOD_S)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
