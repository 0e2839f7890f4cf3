//! The `[disturbances]` section of scenario files (the air so far: mean wind, turbulence,
//! gusts, pushes) and its complete check, and the [`Disturbances`] system built from it.
//!
//! ```toml
//! [disturbances.wind]
//! mean_m_s = [3.0, 0.0, 0.0]    # the mean wind in {E}
//! turbulence = "moderate"       # "none" (default), "light", "moderate", "severe"
//! # wind20_m_s = 12.0           # or the intensity's wind speed at 20 ft, instead of a level
//! altitude_m = 3.048            # where the Dryden scales are taken (>= 10 ft is the form's range)
//! advection_m_s = 5.0           # how fast the frozen field passes (default: the mean wind's
//!                               # horizontal speed, at least 1 m/s)
//! seed = 1
//!
//! [[disturbances.gusts]]        # 1-cosine: peak at half the duration
//! start_s = 30.0
//! duration_s = 2.0
//! peak_m_s = [0.0, 4.0, 0.0]
//!
//! [[disturbances.pushes]]       # a force (and moment) in {E}
//! start_s = 50.0
//! duration_s = 0.2
//! force_n = [5.0, 0.0, 0.0]
//! moment_nm = [0.0, 0.0, 0.0]   # on the body (only with at = "body")
//! at = "body"                   # or "end_effector" (the gripper's point)
//!
//! [[disturbances.faults]]       # rotor 2 keeps 80% of its thrust from 40 s on
//! rotor = 2
//! effectiveness = 0.8
//! start_s = 40.0
//!
//! [disturbances.noise]          # what the controller sees
//! preset = "mocap"              # "none" or "mocap"; the levels below override it
//! scale = 1.0                   # multiplies every level
//! position_m = 0.0035           # standard deviations: position_m, attitude_rad,
//!                               # velocity_m_s, angular_rate_rad_s, joint_rad, joint_rate_rad_s
//! bias = { position_m = [0.0, 0.0, 0.01] }   # also attitude_rad (3), joint_rad (2)
//! seed = 1
//!
//! delay_ms = 20.0               # (in [disturbances]) measurement delay, whole plant steps
//!
//! [disturbances.uncertainty]
//! controller_payload_kg = 0.15  # the payload mass the controller assumes while carrying
//! mass_scale = 1.1              # the plant's true masses / the nominal ones
//! inertia_scale = 1.2           # the plant's true body inertia / the nominal one
//! ```

use super::faults::{RotorFault, effectiveness_at};
use super::push::{Push, PushPoint};
use super::sensors::{Biases, NoiseLevels, SensorState, Sensors};
use super::spring::SpringPush;
use super::{Gust, Turbulence, TurbulenceLevel, WindConfig, WindField, WindState};
use crate::input::InputError;
use crate::kinematics::Q;
use crate::plant::Air;
use serde::{Deserialize, Serialize};

/// `[disturbances.wind]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindFile {
    /// Mean wind in {E}, m/s.
    #[serde(default)]
    pub mean_m_s: [f64; 3],
    /// `none`, `light`, `moderate` or `severe`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turbulence: Option<String>,
    /// The turbulence intensity as the wind speed 20 ft above ground, m/s (instead of a
    /// level).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind20_m_s: Option<f64>,
    /// Altitude of the Dryden scales, m (default 10 ft).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude_m: Option<f64>,
    /// Advection speed, m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub advection_m_s: Option<f64>,
    /// Turbulence seed.
    #[serde(default)]
    pub seed: u64,
}

/// `[disturbances]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisturbancesFile {
    /// The wind.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind: Option<WindFile>,
    /// Gusts.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub gusts: Vec<Gust>,
    /// Pushes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pushes: Vec<Push>,
    /// Rotor faults.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub faults: Vec<RotorFault>,
    /// Sensor noise and bias.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<NoiseFile>,
    /// Measurement delay, ms (a whole number of plant steps).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delay_ms: Option<f64>,
    /// Model uncertainty.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<Uncertainty>,
}

/// The edits a front end makes to a `[disturbances]` section before it is checked (the
/// command line's flags, a sweep's axes): each creates the subsection it writes when it is
/// missing. The section is checked as a whole afterwards ([`DisturbancesFile::check`]).
impl DisturbancesFile {
    fn wind_mut(&mut self) -> &mut WindFile {
        self.wind.get_or_insert_with(WindFile::default)
    }

    fn uncertainty_mut(&mut self) -> &mut Uncertainty {
        self.uncertainty.get_or_insert_with(Uncertainty::default)
    }

    /// The mean wind in {E}, m/s.
    pub fn set_mean_wind(&mut self, mean_m_s: [f64; 3]) {
        self.wind_mut().mean_m_s = mean_m_s;
    }

    /// The turbulence by its level's name (`none`, `light`, `moderate`, `severe`), in place of
    /// an intensity.
    pub fn set_turbulence_level(&mut self, level: &str) {
        let w = self.wind_mut();
        w.turbulence = Some(level.to_owned());
        w.wind20_m_s = None;
    }

    /// The turbulence by its intensity, the wind speed 20 ft above ground (m/s), in place of
    /// a level.
    pub fn set_turbulence_wind20(&mut self, wind20_m_s: f64) {
        let w = self.wind_mut();
        w.turbulence = None;
        w.wind20_m_s = Some(wind20_m_s);
    }

    /// The turbulence's seed.
    pub fn set_wind_seed(&mut self, seed: u64) {
        self.wind_mut().seed = seed;
    }

    /// One more gust.
    pub fn add_gust(&mut self, gust: Gust) {
        self.gusts.push(gust);
    }

    /// One more push.
    pub fn add_push(&mut self, push: Push) {
        self.pushes.push(push);
    }

    /// One more rotor fault.
    pub fn add_fault(&mut self, fault: RotorFault) {
        self.faults.push(fault);
    }

    /// The noise preset (`none`, `mocap`) and its scale (none: 1).
    pub fn set_noise(&mut self, preset: &str, scale: Option<f64>) {
        let n = self.noise.get_or_insert_with(NoiseFile::default);
        n.preset = Some(preset.to_owned());
        n.scale = scale;
    }

    /// The noise's scale; a new noise section is the `mocap` preset's.
    pub fn set_noise_scale(&mut self, scale: f64) {
        let n = self.noise.get_or_insert_with(|| NoiseFile {
            preset: Some("mocap".into()),
            ..NoiseFile::default()
        });
        n.scale = Some(scale);
    }

    /// The noise's seed.
    pub fn set_noise_seed(&mut self, seed: u64) {
        self.noise.get_or_insert_with(NoiseFile::default).seed = seed;
    }

    /// The measurement delay, ms.
    pub fn set_delay_ms(&mut self, delay_ms: f64) {
        self.delay_ms = Some(delay_ms);
    }

    /// The payload mass the controller assumes while carrying, kg.
    pub fn set_controller_payload_kg(&mut self, kg: f64) {
        self.uncertainty_mut().controller_payload_kg = kg;
    }

    /// The plant's true masses over the nominal ones.
    pub fn set_mass_scale(&mut self, scale: f64) {
        self.uncertainty_mut().mass_scale = scale;
    }

    /// The plant's true body inertia over the nominal one.
    pub fn set_inertia_scale(&mut self, scale: f64) {
        self.uncertainty_mut().inertia_scale = scale;
    }
}

/// `[disturbances.noise]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseFile {
    /// `none` or `mocap` (the default when no level is given: `mocap`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// Multiplies every level (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<f64>,
    /// Position, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position_m: Option<f64>,
    /// Roll, pitch, yaw, rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attitude_rad: Option<f64>,
    /// Linear velocity, m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_m_s: Option<f64>,
    /// Euler angle rates, rad/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angular_rate_rad_s: Option<f64>,
    /// Joint angles, rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_rad: Option<f64>,
    /// Joint rates, rad/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_rate_rad_s: Option<f64>,
    /// Constant biases.
    #[serde(default)]
    pub bias: Biases,
    /// The noise's seed.
    #[serde(default)]
    pub seed: u64,
}

/// `[disturbances.uncertainty]`: where the controller's model and the plant differ (the rotor
/// coefficients: `[mixer]` or `qms run --mixer-from`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Uncertainty {
    /// The payload mass the controller adds to its weight feed-forward while carrying, kg
    /// (0: the paper's controller, which does not know the payload).
    pub controller_payload_kg: f64,
    /// The plant's true quadrotor and link masses over the nominal ones (the controller keeps
    /// the nominal mass).
    pub mass_scale: f64,
    /// The plant's true body inertia over the nominal one.
    pub inertia_scale: f64,
}

impl Default for Uncertainty {
    fn default() -> Self {
        Self {
            controller_payload_kg: 0.0,
            mass_scale: 1.0,
            inertia_scale: 1.0,
        }
    }
}

/// The disturbances of a run (a system: no state).
#[derive(Clone, Debug, PartialEq)]
pub struct Disturbances {
    /// The wind field.
    pub wind: WindField,
    /// The pushes.
    pub pushes: Vec<Push>,
    /// The rotor faults.
    pub faults: Vec<RotorFault>,
    /// What the controller sees, when it is not the true state.
    pub sensors: Option<Sensors>,
    /// The model uncertainty.
    pub uncertainty: Uncertainty,
}

/// The disturbances' evolving part.
#[derive(Clone, Debug, PartialEq)]
pub struct DisturbanceState {
    /// The turbulence.
    pub wind: WindState,
    /// The sensors' history and noise streams, when there are sensors.
    pub sensors: Option<SensorState>,
    /// A push the user applies now (the app's spring), on top of the scenario's.
    pub spring: Option<SpringPush>,
    /// A force the user applies now at a point, {E}, N (the spring's force on another
    /// vehicle: compared vehicles feel the same push), when there is no spring.
    pub hand_force: Option<(PushPoint, [f64; 3])>,
}

impl DisturbanceState {
    /// The bytes it holds on the heap (the sensors' delay line).
    pub fn heap_bytes(&self) -> usize {
        self.sensors.as_ref().map_or(0, SensorState::heap_bytes)
    }
}

impl Disturbances {
    /// The bytes its lists hold on the heap (gusts, pushes, faults).
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.wind.config.gusts.len() * size_of::<super::Gust>()
            + self.pushes.len() * size_of::<Push>()
            + self.faults.len() * size_of::<RotorFault>()
    }

    /// Nothing: calm air, no push, healthy rotors, true measurements, no uncertainty (the
    /// app's starting point for live disturbances).
    pub fn none(dt_s: f64) -> Self {
        Self {
            wind: WindField::new(WindConfig::default(), dt_s),
            pushes: Vec::new(),
            faults: Vec::new(),
            sensors: None,
            uncertainty: Uncertainty::default(),
        }
    }

    /// The state at the start of a run whose plant starts at `(q, dq)`.
    pub fn start(&self, q: &Q, dq: &Q) -> DisturbanceState {
        DisturbanceState {
            wind: self.wind.start(),
            sensors: self.sensors.as_ref().map(|s| s.start(q, dq)),
            spring: None,
            hand_force: None,
        }
    }

    /// What the air, the pushes and the faults do at `t_s`.
    pub fn air(&self, s: &DisturbanceState, t_s: f64) -> Air {
        let mut air = Air {
            wind_m_s: self.wind.velocity_m_s(&s.wind, t_s),
            rotor_effectiveness: effectiveness_at(&self.faults, t_s),
            ..Air::CALM
        };
        for p in self.pushes.iter().filter(|p| p.active(t_s)) {
            for k in 0..3 {
                match p.at {
                    PushPoint::Body => air.push_force_world_n[k] += p.force_n[k],
                    PushPoint::EndEffector => air.push_ee_force_world_n[k] += p.force_n[k],
                }
                air.push_moment_world_nm[k] += p.moment_nm[k];
            }
        }
        air
    }

    /// [`Disturbances::air`] plus the user's spring on the plant's state `plant_state`.
    pub fn air_on(
        &self,
        s: &DisturbanceState,
        plant: &crate::plant::Plant,
        plant_state: &crate::plant::PlantState,
    ) -> Air {
        let mut air = self.air(s, plant_state.time_s);
        let hand = match &s.spring {
            Some(spring) => Some((spring.at, spring.force_n(plant, plant_state))),
            None => s.hand_force,
        };
        if let Some((at, f)) = hand {
            let slot = match at {
                PushPoint::Body => &mut air.push_force_world_n,
                PushPoint::EndEffector => &mut air.push_ee_force_world_n,
            };
            for k in 0..3 {
                slot[k] += f[k];
            }
        }
        air
    }

    /// Advance the turbulence by one step and remember the plant's new true state.
    pub fn step(&self, s: &mut DisturbanceState, q: &Q, dq: &Q) {
        self.wind.step(&mut s.wind);
        if let (Some(m), Some(ms)) = (&self.sensors, &mut s.sensors) {
            m.record(ms, q, dq);
        }
    }

    /// What the controller sees now of the true `(q, dq)`.
    pub fn measure(&self, s: &mut DisturbanceState, q: &Q, dq: &Q) -> (Q, Q) {
        match (&self.sensors, &mut s.sensors) {
            (Some(m), Some(ms)) => m.measure(ms),
            _ => (*q, *dq),
        }
    }
}

fn finite_in(v: f64, lo: f64, hi: f64) -> bool {
    v.is_finite() && v >= lo && v <= hi
}

impl DisturbancesFile {
    /// Check everything against a run of `duration_s` and build the system stepping at
    /// `dt_s`; the first problem otherwise. One check per section, in the file's order.
    pub fn check(&self, duration_s: f64, dt_s: f64) -> Result<Disturbances, InputError> {
        let mut config = match &self.wind {
            Some(w) => w.check()?,
            None => WindConfig::default(),
        };
        for (i, g) in self.gusts.iter().enumerate() {
            check_gust(g, duration_s).map_err(|e| e.within(&format!("gusts[{i}]")))?;
        }
        config.gusts = self.gusts.clone();
        for (i, p) in self.pushes.iter().enumerate() {
            check_push(p, duration_s).map_err(|e| e.within(&format!("pushes[{i}]")))?;
        }
        for (i, f) in self.faults.iter().enumerate() {
            f.check(duration_s)
                .map_err(|e| e.within(&format!("faults[{i}]")))?;
        }
        let delay_steps = check_delay(self.delay_ms, dt_s)?;
        let sensors = match &self.noise {
            None if delay_steps == 0 => None,
            None => Some(Sensors::new(
                NoiseLevels::NONE,
                Biases::default(),
                delay_steps,
                dt_s,
                0,
            )),
            Some(n) => {
                let (levels, bias) = n.check()?;
                Some(Sensors::new(levels, bias, delay_steps, dt_s, n.seed))
            }
        };
        let uncertainty = self.uncertainty.unwrap_or_default();
        uncertainty.check()?;
        Ok(Disturbances {
            wind: WindField::new(config, dt_s),
            pushes: self.pushes.clone(),
            faults: self.faults.clone(),
            sensors,
            uncertainty,
        })
    }
}

impl WindFile {
    /// The wind's configuration (no gusts yet), or the first field out of range.
    fn check(&self) -> Result<WindConfig, InputError> {
        let err = |f: &str, m: String| Err(InputError::field(format!("wind.{f}"), m));
        if let Some(v) = self.mean_m_s.iter().find(|v| !finite_in(**v, -60.0, 60.0)) {
            return err(
                "mean_m_s",
                format!("each component must be in [-60, 60] m/s, got {v}"),
            );
        }
        let level = match self.turbulence.as_deref() {
            None | Some("none") => None,
            Some(name) => match TurbulenceLevel::parse(name) {
                Some(l) => Some(l.wind20_m_s()),
                None => {
                    return err(
                        "turbulence",
                        format!("unknown level `{name}` (allowed: none, light, moderate, severe)"),
                    );
                }
            },
        };
        if level.is_some() && self.wind20_m_s.is_some() {
            return err(
                "wind20_m_s",
                "give either a turbulence level or wind20_m_s, not both".into(),
            );
        }
        let wind20 = match self.wind20_m_s {
            Some(v) if !finite_in(v, 0.0, 60.0) => {
                return err("wind20_m_s", format!("must be in [0, 60] m/s, got {v}"));
            }
            Some(v) => Some(v),
            None => level,
        };
        let altitude = self.altitude_m.unwrap_or(3.048);
        if !finite_in(altitude, 0.0, 304.8) {
            return err(
                "altitude_m",
                format!("must be in [0, 304.8] m (the low-altitude form), got {altitude}"),
            );
        }
        let [mx, my, _] = self.mean_m_s;
        let advection = self
            .advection_m_s
            .unwrap_or_else(|| (mx * mx + my * my).sqrt().max(1.0));
        if !finite_in(advection, 0.1, 100.0) {
            return err(
                "advection_m_s",
                format!("must be in [0.1, 100] m/s, got {advection}"),
            );
        }
        Ok(WindConfig {
            mean_m_s: self.mean_m_s,
            turbulence: wind20.map(|wind20_m_s| Turbulence {
                wind20_m_s,
                altitude_m: altitude,
                advection_m_s: advection,
                seed: self.seed,
            }),
            ..WindConfig::default()
        })
    }
}

/// A gust's own ranges, and its start within the run (fields relative to the gust).
fn check_gust(g: &Gust, duration_s: f64) -> Result<(), InputError> {
    g.check()?;
    if g.start_s > duration_s {
        return Err(InputError::field(
            "start_s",
            format!(
                "must be within the run (<= {duration_s} s), got {}",
                g.start_s
            ),
        ));
    }
    Ok(())
}

/// A push's ranges within a run of `duration_s` (fields relative to the push).
fn check_push(p: &Push, duration_s: f64) -> Result<(), InputError> {
    let err = |f: &str, m: String| Err(InputError::field(f, m));
    if !finite_in(p.start_s, 0.0, duration_s) {
        return err(
            "start_s",
            format!("must be a time in [0, {duration_s}] s, got {}", p.start_s),
        );
    }
    if !(p.duration_s.is_finite() && p.duration_s > 0.0 && p.duration_s <= 600.0) {
        return err(
            "duration_s",
            format!("must be in (0, 600] s, got {}", p.duration_s),
        );
    }
    if let Some(v) = p.force_n.iter().find(|v| !finite_in(**v, -200.0, 200.0)) {
        return err(
            "force_n",
            format!("each component must be in [-200, 200] N, got {v}"),
        );
    }
    if let Some(v) = p.moment_nm.iter().find(|v| !finite_in(**v, -20.0, 20.0)) {
        return err(
            "moment_nm",
            format!("each component must be in [-20, 20] N m, got {v}"),
        );
    }
    if p.at == PushPoint::EndEffector && p.moment_nm != [0.0; 3] {
        return err(
            "moment_nm",
            "a push at the end effector is a force only (a moment acts on the body: \
             at = \"body\")"
                .into(),
        );
    }
    Ok(())
}

/// The measurement delay as a whole number of plant steps of `dt_s` (none: 0).
fn check_delay(delay_ms: Option<f64>, dt_s: f64) -> Result<usize, InputError> {
    let Some(ms) = delay_ms else {
        return Ok(0);
    };
    if !finite_in(ms, 0.0, 1000.0) {
        return Err(InputError::field(
            "delay_ms",
            format!("must be in [0, 1000] ms, got {ms}"),
        ));
    }
    let steps = (ms * 1e-3 / dt_s).round();
    if (steps * dt_s * 1e3 - ms).abs() > 1e-9 * ms.max(1.0) {
        return Err(InputError::field(
            "delay_ms",
            format!(
                "must be a whole number of plant steps ({} ms), got {ms}",
                dt_s * 1e3
            ),
        ));
    }
    Ok(steps as usize)
}

impl Uncertainty {
    /// The ranges: the told payload in [0, 2] kg, each scale in [0.25, 4].
    fn check(&self) -> Result<(), InputError> {
        if !finite_in(self.controller_payload_kg, 0.0, 2.0) {
            return Err(InputError::field(
                "uncertainty.controller_payload_kg",
                format!("must be in [0, 2] kg, got {}", self.controller_payload_kg),
            ));
        }
        for (name, v) in [
            ("mass_scale", self.mass_scale),
            ("inertia_scale", self.inertia_scale),
        ] {
            if !finite_in(v, 0.25, 4.0) {
                return Err(InputError::field(
                    format!("uncertainty.{name}"),
                    format!("must be in [0.25, 4], got {v}"),
                ));
            }
        }
        Ok(())
    }
}

impl NoiseFile {
    /// The levels ([`NoiseFile::levels`]) and the biases, each bias within its range.
    fn check(&self) -> Result<(NoiseLevels, Biases), InputError> {
        let levels = self.levels()?;
        let bias = self.bias;
        for (name, values, limit) in [
            ("position_m", &bias.position_m[..], 1.0),
            ("attitude_rad", &bias.attitude_rad[..], 0.5),
            ("joint_rad", &bias.joint_rad[..], 0.5),
        ] {
            if let Some(v) = values.iter().find(|v| !finite_in(**v, -limit, limit)) {
                return Err(InputError::field(
                    format!("noise.bias.{name}"),
                    format!("each component must be in [-{limit}, {limit}], got {v}"),
                ));
            }
        }
        Ok((levels, bias))
    }

    /// The levels: the preset (`mocap` unless given or unless every level is given), each
    /// given level instead of the preset's, times the scale; or the problem.
    pub fn levels(&self) -> Result<NoiseLevels, InputError> {
        let mut l = match self.preset.as_deref() {
            None => NoiseLevels::MOCAP,
            Some(name) => NoiseLevels::preset(name).ok_or_else(|| {
                InputError::field(
                    "noise.preset",
                    format!("unknown preset `{name}` (allowed: none, mocap)"),
                )
            })?,
        };
        for (slot, given) in [
            (&mut l.position_m, self.position_m),
            (&mut l.attitude_rad, self.attitude_rad),
            (&mut l.velocity_m_s, self.velocity_m_s),
            (&mut l.angular_rate_rad_s, self.angular_rate_rad_s),
            (&mut l.joint_rad, self.joint_rad),
            (&mut l.joint_rate_rad_s, self.joint_rate_rad_s),
        ] {
            if let Some(v) = given {
                *slot = v;
            }
        }
        let scale = self.scale.unwrap_or(1.0);
        if !finite_in(scale, 0.0, 100.0) {
            return Err(InputError::field(
                "noise.scale",
                format!("must be in [0, 100], got {scale}"),
            ));
        }
        let l = l.scaled(scale);
        for (name, v, hi) in l.fields() {
            if !finite_in(v, 0.0, hi) {
                return Err(InputError::field(
                    format!("noise.{name}"),
                    format!("must be a standard deviation in [0, {hi}] (after the scale), got {v}"),
                ));
            }
        }
        Ok(l)
    }
}
