//! Disturbances and uncertainties (docs/model.md, "Air and external forces", "Rotor faults",
//! "Sensor noise and delay"): the wind field and the drag, pushes, rotor faults ([`faults`]),
//! what the controller sees ([`sensors`]) and the model uncertainty ([`config::Uncertainty`]).
//! The air's
//! velocity in {E} is a constant mean wind, plus Dryden turbulence ([`dryden`]) along the mean
//! wind's direction (u), across it (v) and vertically (w), plus discrete 1-cosine gusts
//! ([`gust`]). [`WindField`] is the system (no state); [`WindState`] holds the turbulence
//! filters' states and their random streams (one per axis, from the seed), so a run with the
//! same seed is bit-identical and a copied state continues exactly.
//!
//! The plant takes the wind at the vehicle and a push through [`crate::plant::Air`] and turns
//! the airspeed into force with its own drag model ([`crate::plant::DragModel`],
//! [`crate::plant::Plant::with_drag`]).

pub mod config;
pub mod dryden;
pub mod faults;
pub mod gust;
pub mod push;
pub mod sensors;
pub mod spring;

pub use config::{
    DisturbanceState, Disturbances, DisturbancesFile, NoiseFile, Uncertainty, WindFile,
};
pub use dryden::{DrydenFilter, DrydenScales, DrydenState, Shape};
pub use faults::RotorFault;
pub use gust::Gust;
pub use push::{Push, PushPoint};
pub use sensors::{Biases, NoiseLevels, SensorState, Sensors};
pub use spring::SpringPush;

use crate::random::{Rng, Stream};

/// Knots to m/s.
const M_S_PER_KNOT: f64 = 0.514_444;

/// MIL-F-8785C's turbulence levels for the low-altitude model, by the wind speed 20 ft above
/// ground: light 15 kt, moderate 30 kt, severe 45 kt.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TurbulenceLevel {
    /// 15 knots at 20 ft (7.7 m/s).
    Light,
    /// 30 knots at 20 ft (15.4 m/s).
    Moderate,
    /// 45 knots at 20 ft (23.2 m/s).
    Severe,
}

impl TurbulenceLevel {
    /// The wind speed at 20 ft of the level, m/s.
    pub fn wind20_m_s(self) -> f64 {
        let knots = match self {
            TurbulenceLevel::Light => 15.0,
            TurbulenceLevel::Moderate => 30.0,
            TurbulenceLevel::Severe => 45.0,
        };
        knots * M_S_PER_KNOT
    }

    /// By name: `light`, `moderate`, `severe`.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "light" => Some(Self::Light),
            "moderate" => Some(Self::Moderate),
            "severe" => Some(Self::Severe),
            _ => None,
        }
    }
}

/// Dryden turbulence settings.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Turbulence {
    /// The wind speed 20 ft above ground that sets the intensities (a level's, or given), m/s.
    pub wind20_m_s: f64,
    /// The altitude the scales are taken at, m (the low-altitude form holds from 10 ft =
    /// 3.05 m up; lower altitudes use 10 ft).
    pub altitude_m: f64,
    /// The speed at which the frozen turbulence field passes the vehicle, m/s (> 0): the
    /// standard assumes a flying aircraft; for a hovering vehicle it is the mean wind's speed.
    pub advection_m_s: f64,
    /// The seed of the turbulence's random streams.
    pub seed: u64,
}

/// The wind: what the air does, everywhere the same (the vehicle is small against the
/// turbulence's length scales).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct WindConfig {
    /// The mean wind in {E}, m/s.
    pub mean_m_s: [f64; 3],
    /// Dryden turbulence on top, if any.
    pub turbulence: Option<Turbulence>,
    /// Discrete gusts on top.
    pub gusts: Vec<Gust>,
}

/// The wind field (a system: holds no state).
#[derive(Clone, Debug, PartialEq)]
pub struct WindField {
    /// The settings.
    pub config: WindConfig,
    /// The turbulence's axes in {E}: along the mean wind (u), across it (v), vertical (w).
    pub axes: [[f64; 3]; 3],
    /// The three components' filters, when there is turbulence.
    pub filters: Option<[DrydenFilter; 3]>,
    /// The turbulence's step, s.
    pub dt_s: f64,
}

/// The wind's evolving part: the turbulence filters' states and noise streams.
#[derive(Clone, Debug, PartialEq)]
pub struct WindState {
    /// Per component (u, v, w), when there is turbulence.
    pub components: Option<[DrydenState; 3]>,
}

impl WindField {
    /// The field of `config`, its turbulence stepped every `dt_s`.
    pub fn new(config: WindConfig, dt_s: f64) -> Self {
        let [mx, my, _] = config.mean_m_s;
        let horizontal = (mx * mx + my * my).sqrt();
        let u = if horizontal > 1e-9 {
            [mx / horizontal, my / horizontal, 0.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let axes = [u, [-u[1], u[0], 0.0], [0.0, 0.0, 1.0]];
        let filters = config.turbulence.map(|t| {
            let scales = DrydenScales::low_altitude(t.altitude_m, t.wind20_m_s);
            let v = t.advection_m_s.max(1e-3);
            std::array::from_fn(|i| {
                let shape = if i == 0 {
                    Shape::Longitudinal
                } else {
                    Shape::Transverse
                };
                DrydenFilter::new(shape, scales.sigma_m_s[i], scales.length_m[i] / v, dt_s)
            })
        });
        Self {
            config,
            axes,
            filters,
            dt_s,
        }
    }

    /// The state at the start of a run (the turbulence drawn from its stationary
    /// distribution).
    pub fn start(&self) -> WindState {
        let seed = self.config.turbulence.map_or(0, |t| t.seed);
        WindState {
            components: self.filters.as_ref().map(|f| {
                std::array::from_fn(|i| {
                    f[i].start(Rng::new(seed, Stream::Turbulence { axis: i as u8 }))
                })
            }),
        }
    }

    /// Advance the turbulence by one step.
    pub fn step(&self, s: &mut WindState) {
        if let (Some(f), Some(c)) = (&self.filters, &mut s.components) {
            for i in 0..3 {
                f[i].step(&mut c[i]);
            }
        }
    }

    /// The turbulence's components (u, v, w) now, m/s.
    pub fn turbulence_m_s(&self, s: &WindState) -> [f64; 3] {
        match (&self.filters, &s.components) {
            (Some(f), Some(c)) => std::array::from_fn(|i| f[i].output(&c[i])),
            _ => [0.0; 3],
        }
    }

    /// The air's velocity in {E} at `t_s`, m/s: mean + turbulence + gusts.
    pub fn velocity_m_s(&self, s: &WindState, t_s: f64) -> [f64; 3] {
        let mut w = self.config.mean_m_s;
        let turb = self.turbulence_m_s(s);
        for (axis, value) in self.axes.iter().zip(turb) {
            for k in 0..3 {
                w[k] += axis[k] * value;
            }
        }
        for g in &self.config.gusts {
            let v = g.velocity_m_s(t_s);
            for k in 0..3 {
                w[k] += v[k];
            }
        }
        w
    }
}
