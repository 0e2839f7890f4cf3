//! The scenario fields a sweep can vary: their names in a spec, units, allowed ranges, and
//! how a value is written into a scenario (its file, before the scenario's own check; a gain
//! scale into the checked scenario's gains).

use crate::control::ControllerKind;
use crate::disturbance::RotorFault;
use crate::scenario::{Scenario, ScenarioFile};

/// A swept variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Variable {
    /// The mass of every pick in the scenario, kg; 0 flies the same moves without picking
    /// anything (the pick and place events are dropped).
    PayloadKg,
    /// The mean wind's speed, m/s, blowing towards `heading_rad` (from +X towards +Y); with
    /// `turbulence`, Dryden turbulence (MIL-F-8785C low altitude) of the intensity this wind
    /// at 20 ft gives.
    WindSpeedMS {
        /// Where the wind blows towards, rad from +X towards +Y.
        heading_rad: f64,
        /// Dryden turbulence with W20 = the wind speed.
        turbulence: bool,
    },
    /// The Dryden turbulence's intensity as the wind 20 ft above ground, m/s (W20); the mean
    /// wind stays the scenario's.
    TurbulenceWind20MS,
    /// The motion-capture sensor noise (the `mocap` preset) times this scale; 0 is noiseless.
    NoiseScale,
    /// The measurement delay, ms (a whole number of plant steps).
    DelayMs,
    /// One rotor's effectiveness (the fraction of thrust and drag moment kept) from a time on.
    RotorEffectiveness {
        /// The rotor, 1 to 4.
        rotor: u8,
        /// From when, s.
        start_s: f64,
    },
    /// Every feedback gain of the run's controller times this scale: RIC's kp, kd, kp_i, kd_i,
    /// ki_i of every channel (tau_c, the reference model, kept); the fuzzy controllers' output
    /// scaling g_u of every channel.
    GainScale,
    /// The plant's true masses over the nominal ones the controller uses.
    MassScale,
    /// The plant's true body inertia over the nominal one.
    InertiaScale,
}

/// Every variable's spec name, for the error that lists them.
pub const VARIABLE_NAMES: [&str; 9] = [
    "payload_kg",
    "wind_speed_m_s",
    "turbulence_wind20_m_s",
    "noise_scale",
    "delay_ms",
    "rotor_effectiveness",
    "gain_scale",
    "mass_scale",
    "inertia_scale",
];

impl Variable {
    /// The name in a spec and in `runs.csv`'s header.
    pub fn name(&self) -> &'static str {
        match self {
            Variable::PayloadKg => "payload_kg",
            Variable::WindSpeedMS { .. } => "wind_speed_m_s",
            Variable::TurbulenceWind20MS => "turbulence_wind20_m_s",
            Variable::NoiseScale => "noise_scale",
            Variable::DelayMs => "delay_ms",
            Variable::RotorEffectiveness { .. } => "rotor_effectiveness",
            Variable::GainScale => "gain_scale",
            Variable::MassScale => "mass_scale",
            Variable::InertiaScale => "inertia_scale",
        }
    }

    /// A label for figures and tables, with its unit.
    pub fn label(&self) -> String {
        match self {
            Variable::PayloadKg => "payload mass (kg)".into(),
            Variable::WindSpeedMS { turbulence, .. } => {
                if *turbulence {
                    "mean wind speed (m/s), Dryden turbulence of that wind".into()
                } else {
                    "mean wind speed (m/s)".into()
                }
            }
            Variable::TurbulenceWind20MS => "turbulence intensity W20 (m/s)".into(),
            Variable::NoiseScale => "sensor noise (x mocap)".into(),
            Variable::DelayMs => "measurement delay (ms)".into(),
            Variable::RotorEffectiveness { rotor, start_s } => {
                format!("rotor {rotor} effectiveness from {start_s} s")
            }
            Variable::GainScale => "controller gain scale".into(),
            Variable::MassScale => "plant mass / nominal".into(),
            Variable::InertiaScale => "plant inertia / nominal".into(),
        }
    }

    /// The allowed values, inclusive.
    pub fn range(&self) -> (f64, f64) {
        match self {
            Variable::PayloadKg => (0.0, 2.0),
            Variable::WindSpeedMS { .. } => (0.0, 30.0),
            Variable::TurbulenceWind20MS => (0.0, 60.0),
            Variable::NoiseScale => (0.0, 100.0),
            Variable::DelayMs => (0.0, 1000.0),
            Variable::RotorEffectiveness { .. } => (0.0, 1.0),
            Variable::GainScale => (0.01, 100.0),
            Variable::MassScale | Variable::InertiaScale => (0.25, 4.0),
        }
    }

    /// Whether this variable adds randomness to a run (then seeds matter).
    pub fn is_random(&self, value: f64) -> bool {
        match self {
            Variable::WindSpeedMS { turbulence, .. } => *turbulence && value > 0.0,
            Variable::TurbulenceWind20MS | Variable::NoiseScale => value > 0.0,
            _ => false,
        }
    }

    /// Write `value` into a scenario file (the gain scale is not a file field: see
    /// [`Variable::apply_to_scenario`]).
    pub fn apply_to_file(&self, file: &mut ScenarioFile, value: f64) {
        if let Variable::PayloadKg = *self {
            file.set_payload_kg(value);
            return;
        }
        let d = file.disturbances_mut();
        match *self {
            Variable::PayloadKg | Variable::GainScale => {}
            Variable::WindSpeedMS {
                heading_rad,
                turbulence,
            } => {
                let (s, c) = crate::math::sin_cos(heading_rad);
                d.set_mean_wind([value * c, value * s, 0.0]);
                if turbulence {
                    d.set_turbulence_wind20(value);
                }
            }
            Variable::TurbulenceWind20MS => d.set_turbulence_wind20(value),
            Variable::NoiseScale => d.set_noise_scale(value),
            Variable::DelayMs => d.set_delay_ms(value),
            Variable::RotorEffectiveness { rotor, start_s } => d.add_fault(RotorFault {
                rotor,
                effectiveness: value,
                start_s,
            }),
            Variable::MassScale => d.set_mass_scale(value),
            Variable::InertiaScale => d.set_inertia_scale(value),
        }
    }

    /// Write `value` into a checked scenario flown by `kind` (only the gain scale acts here).
    pub fn apply_to_scenario(&self, scenario: &mut Scenario, kind: ControllerKind, value: f64) {
        if *self != Variable::GainScale {
            return;
        }
        match kind {
            ControllerKind::Ric => {
                for g in &mut scenario.ric.gains {
                    g.kp *= value;
                    g.kd *= value;
                    g.kp_i *= value;
                    g.kd_i *= value;
                    g.ki_i *= value;
                }
            }
            ControllerKind::Fmrlc | ControllerKind::Dflc => {
                for g in &mut scenario.fmrlc.gains {
                    g.g_u *= value;
                }
            }
            ControllerKind::Se3 => {
                let g = &mut scenario.se3;
                for k in [
                    &mut g.k_x,
                    &mut g.k_v,
                    &mut g.k_i,
                    &mut g.k_r,
                    &mut g.k_w,
                    &mut g.arm_k_p,
                    &mut g.arm_k_d,
                ] {
                    *k *= value;
                }
            }
            // A registered controller holds its own gains (the spec's check refuses the axis).
            ControllerKind::Custom(_) => {}
            ControllerKind::Pid => {
                let g = &mut scenario.pid;
                for k in [
                    &mut g.pos_k_p,
                    &mut g.vel_k_p,
                    &mut g.vel_k_i,
                    &mut g.vel_k_d,
                    &mut g.att_k_p,
                    &mut g.rate_k_p,
                    &mut g.rate_k_i,
                    &mut g.rate_k_d,
                    &mut g.joint_k_p,
                    &mut g.joint_k_i,
                    &mut g.joint_k_d,
                ] {
                    *k *= value;
                }
            }
        }
    }
}
