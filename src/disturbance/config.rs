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
//! [[disturbances.pushes]]       # a force (and moment) at the body origin, in {E}
//! start_s = 50.0
//! duration_s = 0.2
//! force_n = [5.0, 0.0, 0.0]
//! moment_nm = [0.0, 0.0, 0.0]
//! ```

use super::{Gust, Turbulence, TurbulenceLevel, WindConfig, WindField, WindState};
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

/// `[[disturbances.pushes]]`: a force and moment at the body origin, in {E}, over a window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Push {
    /// When it starts, s.
    pub start_s: f64,
    /// How long it lasts, s.
    pub duration_s: f64,
    /// Force in {E}, N.
    #[serde(default)]
    pub force_n: [f64; 3],
    /// Moment in {E}, N m.
    #[serde(default)]
    pub moment_nm: [f64; 3],
}

impl Push {
    /// Whether the push acts at `t_s` (start inclusive, end exclusive).
    pub fn active(&self, t_s: f64) -> bool {
        t_s >= self.start_s && t_s < self.start_s + self.duration_s
    }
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
}

/// The disturbances of a run (a system: no state).
#[derive(Clone, Debug, PartialEq)]
pub struct Disturbances {
    /// The wind field.
    pub wind: WindField,
    /// The pushes.
    pub pushes: Vec<Push>,
}

/// The disturbances' evolving part.
#[derive(Clone, Debug, PartialEq)]
pub struct DisturbanceState {
    /// The turbulence.
    pub wind: WindState,
}

impl Disturbances {
    /// The state at the start of a run.
    pub fn start(&self) -> DisturbanceState {
        DisturbanceState {
            wind: self.wind.start(),
        }
    }

    /// What the air and the pushes do at `t_s`.
    pub fn air(&self, s: &DisturbanceState, t_s: f64) -> Air {
        let mut air = Air {
            wind_m_s: self.wind.velocity_m_s(&s.wind, t_s),
            ..Air::CALM
        };
        for p in self.pushes.iter().filter(|p| p.active(t_s)) {
            for k in 0..3 {
                air.push_force_world_n[k] += p.force_n[k];
                air.push_moment_world_nm[k] += p.moment_nm[k];
            }
        }
        air
    }

    /// Advance the turbulence by one step.
    pub fn step(&self, s: &mut DisturbanceState) {
        self.wind.step(&mut s.wind);
    }
}

/// A problem in the section: the field's dotted path (below `disturbances.`) and what is wrong.
pub type ConfigError = (String, String);

fn finite_in(v: f64, lo: f64, hi: f64) -> bool {
    v.is_finite() && v >= lo && v <= hi
}

impl DisturbancesFile {
    /// Check everything against a run of `duration_s` and build the system stepping at
    /// `dt_s`; the first problem otherwise.
    pub fn check(&self, duration_s: f64, dt_s: f64) -> Result<Disturbances, ConfigError> {
        let err = |f: String, m: String| Err((f, m));
        let mut config = WindConfig::default();
        if let Some(w) = &self.wind {
            if let Some(v) = w.mean_m_s.iter().find(|v| !finite_in(**v, -60.0, 60.0)) {
                return err(
                    "wind.mean_m_s".into(),
                    format!("each component must be in [-60, 60] m/s, got {v}"),
                );
            }
            config.mean_m_s = w.mean_m_s;
            let level = match w.turbulence.as_deref() {
                None | Some("none") => None,
                Some(name) => match TurbulenceLevel::parse(name) {
                    Some(l) => Some(l.wind20_m_s()),
                    None => {
                        return err(
                            "wind.turbulence".into(),
                            format!(
                                "unknown level `{name}` (allowed: none, light, moderate, severe)"
                            ),
                        );
                    }
                },
            };
            if level.is_some() && w.wind20_m_s.is_some() {
                return err(
                    "wind.wind20_m_s".into(),
                    "give either a turbulence level or wind20_m_s, not both".into(),
                );
            }
            let wind20 = match w.wind20_m_s {
                Some(v) if !finite_in(v, 0.0, 60.0) => {
                    return err(
                        "wind.wind20_m_s".into(),
                        format!("must be in [0, 60] m/s, got {v}"),
                    );
                }
                Some(v) => Some(v),
                None => level,
            };
            let altitude = w.altitude_m.unwrap_or(3.048);
            if !finite_in(altitude, 0.0, 304.8) {
                return err(
                    "wind.altitude_m".into(),
                    format!("must be in [0, 304.8] m (the low-altitude form), got {altitude}"),
                );
            }
            let [mx, my, _] = w.mean_m_s;
            let advection = w
                .advection_m_s
                .unwrap_or_else(|| (mx * mx + my * my).sqrt().max(1.0));
            if !finite_in(advection, 0.1, 100.0) {
                return err(
                    "wind.advection_m_s".into(),
                    format!("must be in [0.1, 100] m/s, got {advection}"),
                );
            }
            config.turbulence = wind20.map(|wind20_m_s| Turbulence {
                wind20_m_s,
                altitude_m: altitude,
                advection_m_s: advection,
                seed: w.seed,
            });
        }
        for (i, g) in self.gusts.iter().enumerate() {
            g.check().map_err(|(f, m)| (format!("gusts[{i}].{f}"), m))?;
            if g.start_s > duration_s {
                return err(
                    format!("gusts[{i}].start_s"),
                    format!(
                        "must be within the run (<= {duration_s} s), got {}",
                        g.start_s
                    ),
                );
            }
        }
        config.gusts = self.gusts.clone();
        for (i, p) in self.pushes.iter().enumerate() {
            if !finite_in(p.start_s, 0.0, duration_s) {
                return err(
                    format!("pushes[{i}].start_s"),
                    format!("must be a time in [0, {duration_s}] s, got {}", p.start_s),
                );
            }
            if !(p.duration_s.is_finite() && p.duration_s > 0.0 && p.duration_s <= 600.0) {
                return err(
                    format!("pushes[{i}].duration_s"),
                    format!("must be in (0, 600] s, got {}", p.duration_s),
                );
            }
            if let Some(v) = p.force_n.iter().find(|v| !finite_in(**v, -200.0, 200.0)) {
                return err(
                    format!("pushes[{i}].force_n"),
                    format!("each component must be in [-200, 200] N, got {v}"),
                );
            }
            if let Some(v) = p.moment_nm.iter().find(|v| !finite_in(**v, -20.0, 20.0)) {
                return err(
                    format!("pushes[{i}].moment_nm"),
                    format!("each component must be in [-20, 20] N m, got {v}"),
                );
            }
        }
        Ok(Disturbances {
            wind: WindField::new(config, dt_s),
            pushes: self.pushes.clone(),
        })
    }
}
