//! The learning environments (`qms::learning`) for the Python package's Gymnasium classes:
//! one environment, and a batch stepped in Rust on every core into numpy arrays the caller
//! allocated once, with the GIL released.

use crate::convert::value_error;
use crate::scenario::Scenario;
use numpy::{
    PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyReadwriteArray1,
    PyReadwriteArray2, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qms::learning::{self, ActionLevel, EnvConfig, OBSERVATION_SIZE, Randomization, Task};

const RANDOMIZATION_KEYS: [&str; 9] = [
    "wind_max_m_s",
    "turbulence",
    "noise_scale_max",
    "delay_ms_max",
    "fault_probability",
    "fault_min_effectiveness",
    "mass_scale",
    "inertia_scale",
    "payload_kg",
];

fn range(key: &str, v: &Bound<'_, PyAny>) -> PyResult<[f64; 2]> {
    v.extract::<(f64, f64)>()
        .map(|(a, b)| [a, b])
        .map_err(|_| value_error(format!("randomization.{key}: expected (low, high)")))
}

fn number(key: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    v.extract::<f64>()
        .map_err(|_| value_error(format!("randomization.{key}: expected a number")))
}

/// The environment's settings from the options, checked.
fn config(
    task: &str,
    action: &str,
    episode_s: Option<f64>,
    randomization: Option<&Bound<'_, PyDict>>,
) -> PyResult<EnvConfig> {
    let mut c = EnvConfig::new(Task::parse(task).map_err(value_error)?);
    c.action = ActionLevel::parse(action).map_err(value_error)?;
    c.episode_s = episode_s;
    let mut r = Randomization::default();
    if let Some(d) = randomization {
        for (k, v) in d.iter() {
            let key: String = k.extract()?;
            match key.as_str() {
                "wind_max_m_s" => r.wind_max_m_s = number(&key, &v)?,
                "turbulence" => {
                    r.turbulence = v.extract().map_err(|_| {
                        value_error("randomization.turbulence: expected True or False")
                    })?
                }
                "noise_scale_max" => r.noise_scale_max = number(&key, &v)?,
                "delay_ms_max" => r.delay_ms_max = number(&key, &v)?,
                "fault_probability" => r.fault_probability = number(&key, &v)?,
                "fault_min_effectiveness" => r.fault_min_effectiveness = number(&key, &v)?,
                "mass_scale" => r.mass_scale = range(&key, &v)?,
                "inertia_scale" => r.inertia_scale = range(&key, &v)?,
                "payload_kg" => r.payload_kg = range(&key, &v)?,
                other => {
                    return Err(value_error(format!(
                        "randomization: unknown option `{other}` (allowed: {})",
                        RANDOMIZATION_KEYS.join(", ")
                    )));
                }
            }
        }
    }
    c.randomization = r;
    c.randomization
        .check()
        .map_err(|e| value_error(format!("randomization.{e}")))?;
    c.check().map_err(value_error)?;
    Ok(c)
}

/// The observation and action sizes, the observation's names and the randomization options.
#[pyfunction]
pub fn spaces() -> (usize, usize, Vec<&'static str>, Vec<&'static str>) {
    (
        OBSERVATION_SIZE,
        learning::ACTION_SIZE,
        learning::OBSERVATION_NAMES.to_vec(),
        RANDOMIZATION_KEYS.to_vec(),
    )
}

/// The plant's time, q, dq and payload.
type PlantNow<'py> = (
    f64,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    f64,
);

/// One environment.
#[pyclass(module = "qms._qms")]
#[derive(Debug)]
pub struct Env {
    inner: learning::Env,
    #[cfg(feature = "render")]
    renderer: Option<qms::render::episode::EpisodeRenderer>,
}

#[pymethods]
impl Env {
    #[new]
    #[pyo3(signature = (task, action="thrust_attitude", episode_s=None, randomization=None, scenario=None))]
    fn new(
        task: &str,
        action: &str,
        episode_s: Option<f64>,
        randomization: Option<&Bound<'_, PyDict>>,
        scenario: Option<&Scenario>,
    ) -> PyResult<Self> {
        let c = config(task, action, episode_s, randomization)?;
        learning::Env::new(c, scenario.map(|s| &s.inner))
            .map(|inner| Self {
                inner,
                #[cfg(feature = "render")]
                renderer: None,
            })
            .map_err(value_error)
    }

    /// A frame of the episode now, drawn offscreen by the app's renderer: (height, width, 3)
    /// RGB bytes. The first call finds a graphics adapter (software ones work).
    #[pyo3(signature = (width=480, height=360))]
    fn render<'py>(
        &mut self,
        py: Python<'py>,
        width: u32,
        height: u32,
    ) -> PyResult<Bound<'py, numpy::PyArray3<u8>>> {
        if !(16..=4096).contains(&width) || !(16..=4096).contains(&height) {
            return Err(value_error(format!(
                "render: width and height must be in [16, 4096] pixels, got {width} x {height}"
            )));
        }
        self.frame(py, width, height)
    }

    /// Start an episode (the seed fixes it; None: the episode after the last), writing its
    /// first observation into `obs` (OBSERVATION_SIZE,).
    #[pyo3(signature = (seed, obs))]
    fn reset(&mut self, seed: Option<u64>, mut obs: PyReadwriteArray1<'_, f64>) -> PyResult<()> {
        self.inner.reset(seed).map_err(value_error)?;
        let o: &mut [f64; OBSERVATION_SIZE] = obs
            .as_slice_mut()?
            .try_into()
            .map_err(|_| value_error("obs: expected OBSERVATION_SIZE values"))?;
        self.inner.observe(o).map_err(value_error)
    }

    /// One step: the observation written into `obs`; (reward, terminated, truncated, ee_error_m,
    /// reason).
    fn step(
        &mut self,
        action: PyReadonlyArray1<'_, f64>,
        mut obs: PyReadwriteArray1<'_, f64>,
    ) -> PyResult<(f64, bool, bool, f64, Option<String>)> {
        let a = action.as_slice()?;
        let t = self.inner.step(a).map_err(value_error)?;
        let o: &mut [f64; OBSERVATION_SIZE] = obs
            .as_slice_mut()?
            .try_into()
            .map_err(|_| value_error("obs: expected OBSERVATION_SIZE values"))?;
        self.inner.observe(o).map_err(value_error)?;
        Ok((t.reward, t.terminated, t.truncated, t.ee_error_m, t.reason))
    }

    /// The episode's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed()
    }

    /// The episode's scenario (its target, payload and drawn disturbances).
    fn scenario(&self) -> Option<Scenario> {
        self.inner.scenario().map(|s| Scenario { inner: s.clone() })
    }

    /// The plant's true state now: (time_s, q (8,), dq (8,), payload_kg).
    fn state<'py>(&self, py: Python<'py>) -> Option<PlantNow<'py>> {
        self.inner.simulation().map(|(_, s)| {
            (
                s.plant.time_s,
                PyArray1::from_slice(py, &s.plant.q),
                PyArray1::from_slice(py, &s.plant.dq),
                s.plant.payload_kg,
            )
        })
    }
}

#[cfg(feature = "render")]
impl Env {
    fn frame<'py>(
        &mut self,
        py: Python<'py>,
        width: u32,
        height: u32,
    ) -> PyResult<Bound<'py, numpy::PyArray3<u8>>> {
        let (Some((sim, state)), Some(scenario)) = (self.inner.simulation(), self.inner.scenario())
        else {
            return Err(value_error(
                "render: the environment has not been reset: call reset first",
            ));
        };
        if self.renderer.is_none() {
            self.renderer = Some(
                py.detach(qms::render::episode::EpisodeRenderer::new)
                    .map_err(value_error)?,
            );
        }
        let renderer = self.renderer.as_ref().expect("made above");
        let rgb = py.detach(|| renderer.frame(scenario, sim, state, width, height));
        numpy::PyArray1::from_vec(py, rgb).reshape([height as usize, width as usize, 3])
    }
}

#[cfg(not(feature = "render"))]
impl Env {
    fn frame<'py>(
        &mut self,
        _py: Python<'py>,
        _width: u32,
        _height: u32,
    ) -> PyResult<Bound<'py, numpy::PyArray3<u8>>> {
        Err(value_error(
            "render: this build of qms has no renderer (built without the `render` feature)",
        ))
    }
}

/// A batch of environments stepped in Rust, in parallel, with the GIL released.
#[pyclass(module = "qms._qms")]
#[derive(Debug)]
pub struct VecEnv {
    inner: learning::VecEnv,
}

fn shape_check(name: &str, shape: &[usize], want: [usize; 2]) -> PyResult<()> {
    if shape != want {
        return Err(value_error(format!(
            "{name}: expected shape ({}, {}), got {shape:?}",
            want[0], want[1]
        )));
    }
    Ok(())
}

#[pymethods]
impl VecEnv {
    #[new]
    #[pyo3(signature = (num_envs, task, action="thrust_attitude", episode_s=None, randomization=None, scenario=None))]
    fn new(
        num_envs: usize,
        task: &str,
        action: &str,
        episode_s: Option<f64>,
        randomization: Option<&Bound<'_, PyDict>>,
        scenario: Option<&Scenario>,
    ) -> PyResult<Self> {
        let c = config(task, action, episode_s, randomization)?;
        learning::VecEnv::new(c, scenario.map(|s| &s.inner), num_envs)
            .map(|inner| Self { inner })
            .map_err(value_error)
    }

    /// Reset every environment (`seeds`: one each, or None) into `obs` (N, OBSERVATION_SIZE).
    #[pyo3(signature = (seeds, obs))]
    fn reset(
        &mut self,
        py: Python<'_>,
        seeds: Option<Vec<u64>>,
        mut obs: PyReadwriteArray2<'_, f64>,
    ) -> PyResult<()> {
        shape_check("obs", obs.shape(), [self.inner.len(), OBSERVATION_SIZE])?;
        let o = obs.as_slice_mut()?;
        let inner = &mut self.inner;
        py.detach(|| inner.reset(seeds.as_deref(), o))
            .map_err(value_error)
    }

    /// Step every environment with its row of `actions` (N, 6), writing into the arrays given:
    /// observations (N, OBSERVATION_SIZE), rewards, terminated, truncated (N,), the final
    /// observations of episodes that ended (N, OBSERVATION_SIZE) and which ended (N,).
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        py: Python<'_>,
        actions: PyReadonlyArray2<'_, f64>,
        mut obs: PyReadwriteArray2<'_, f64>,
        mut rewards: PyReadwriteArray1<'_, f64>,
        mut terminated: PyReadwriteArray1<'_, bool>,
        mut truncated: PyReadwriteArray1<'_, bool>,
        mut final_obs: PyReadwriteArray2<'_, f64>,
        mut has_final: PyReadwriteArray1<'_, bool>,
    ) -> PyResult<()> {
        let n = self.inner.len();
        shape_check("actions", actions.shape(), [n, learning::ACTION_SIZE])?;
        shape_check("obs", obs.shape(), [n, OBSERVATION_SIZE])?;
        shape_check("final_obs", final_obs.shape(), [n, OBSERVATION_SIZE])?;
        for (name, len) in [
            ("rewards", rewards.len()),
            ("terminated", terminated.len()),
            ("truncated", truncated.len()),
            ("has_final", has_final.len()),
        ] {
            if len != n {
                return Err(value_error(format!(
                    "{name}: expected {n} values, got {len}"
                )));
            }
        }
        let a = actions.as_slice()?;
        let o = obs.as_slice_mut()?;
        let inner = &mut self.inner;
        py.detach(|| inner.step(a, o)).map_err(value_error)?;
        let (r, te, tr, f, h) = (
            rewards.as_slice_mut()?,
            terminated.as_slice_mut()?,
            truncated.as_slice_mut()?,
            final_obs.as_slice_mut()?,
            has_final.as_slice_mut()?,
        );
        for (i, t) in self.inner.transitions.iter().enumerate() {
            r[i] = t.reward;
            te[i] = t.terminated;
            tr[i] = t.truncated;
            h[i] = self.inner.has_final[i];
        }
        f.copy_from_slice(&self.inner.final_observations);
        Ok(())
    }

    /// Why environment `i`'s last episode terminated, if it did in the last step.
    fn reason(&self, i: usize) -> Option<String> {
        self.inner.transitions.get(i).and_then(|t| t.reason.clone())
    }

    /// Each environment's end-effector error after the last step, m.
    fn ee_errors<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(
            py,
            self.inner
                .transitions
                .iter()
                .map(|t| t.ee_error_m)
                .collect(),
        )
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }
}

/// The agent's observation and action outside an environment: a trained policy flown as a
/// controller sees and commands exactly what it learned with.
#[pyclass(module = "qms._qms", frozen)]
#[derive(Debug)]
pub struct Agent {
    inner: learning::AgentInterface,
}

fn six(name: &str, v: &[f64]) -> PyResult<[f64; 6]> {
    v.try_into()
        .map_err(|_| value_error(format!("{name}: expected 6 numbers, got {}", v.len())))
}

fn eight(name: &str, v: &[f64]) -> PyResult<[f64; 8]> {
    v.try_into()
        .map_err(|_| value_error(format!("{name}: expected 8 numbers, got {}", v.len())))
}

#[pymethods]
impl Agent {
    #[new]
    #[pyo3(signature = (action="thrust_attitude", scenario=None))]
    fn new(action: &str, scenario: Option<&Scenario>) -> PyResult<Self> {
        let level = ActionLevel::parse(action).map_err(value_error)?;
        let s = scenario.map_or_else(qms::scenario::Scenario::paper, |s| s.inner.clone());
        let sim = s.simulation(qms::control::ControllerKind::Ric, None);
        let arm = &s.file.params.arm;
        Ok(Self {
            inner: learning::AgentInterface::of(
                &sim,
                level,
                [arm.joint1_max_torque_n_m, arm.joint2_max_torque_n_m],
            ),
        })
    }

    /// The observation of measured `q`, `dq` (8 each) against the plan's six commanded
    /// coordinates `q6` and their rates `q6_rate` (X, Y, Z, psi, theta1, theta2).
    #[allow(clippy::too_many_arguments)]
    fn observation<'py>(
        &self,
        py: Python<'py>,
        q: Vec<f64>,
        dq: Vec<f64>,
        q6: Vec<f64>,
        q6_rate: Vec<f64>,
        payload_held: bool,
        time_fraction: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, dq) = (eight("q", &q)?, eight("dq", &dq)?);
        let (p, v) = (six("q6", &q6)?, six("q6_rate", &q6_rate)?);
        let mut setpoint = qms::control::Setpoint::rest(p);
        for k in 0..6 {
            setpoint.q6[k].vel = v[k];
        }
        let mut out = [0.0; OBSERVATION_SIZE];
        self.inner
            .observe(&q, &dq, &setpoint, payload_held, time_fraction, &mut out);
        Ok(PyArray1::from_slice(py, &out))
    }

    /// The command (a Python controller's dict) of an action (6 values, clipped to [-1, 1])
    /// at the measured heading `yaw_rad`.
    fn command<'py>(
        &self,
        py: Python<'py>,
        action: Vec<f64>,
        yaw_rad: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let a = learning::Env::check_action(&action).map_err(value_error)?;
        let d = PyDict::new(py);
        let command = self.inner.command(&a, yaw_rad);
        match command {
            qms::control::Command::RotorSpeeds { speeds_rad_s, .. } => {
                d.set_item("rotor_speeds_rad_s", speeds_rad_s.to_vec())?;
            }
            qms::control::Command::ThrustMoments {
                thrust_n,
                moments_nm,
                ..
            } => {
                d.set_item("thrust_n", thrust_n)?;
                d.set_item("moments_nm", moments_nm.to_vec())?;
            }
            qms::control::Command::ThrustAttitude {
                thrust_n,
                attitude_rad,
                ..
            } => {
                d.set_item("thrust_n", thrust_n)?;
                d.set_item("attitude_rad", attitude_rad.to_vec())?;
            }
        }
        d.set_item("joint_torques_nm", command.joint_torques_nm().to_vec())?;
        Ok(d)
    }
}
