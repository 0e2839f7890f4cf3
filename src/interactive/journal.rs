//! The session's journal: every input of the user that changes what the simulation does, with
//! the plant step it came at. A session logs its own inputs as they are applied (through its
//! methods: the app needs no bookkeeping of its own), so replaying the journal on a fresh
//! session of the same scenario, each input at its step, gives the same run bit for bit: the
//! timeline's rewind, the recordings and the share links all rest on this.
//!
//! Inputs that change only what is shown (play, pause, the time scale, the plots' window, the
//! target previewed while dragging) are not logged. An input the session refused changed
//! nothing and is not logged either.

use super::Session;
use crate::control::ControllerKind;
use crate::disturbance::PushPoint;
use serde::{Deserialize, Serialize};

/// One input of the user.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "do", rename_all = "snake_case", deny_unknown_fields)]
pub enum Input {
    /// Fly every vehicle to a target along a quintic (the joint-space goal that the inverse
    /// kinematics chose when the user let go of the target, so a replay does not depend on
    /// the IK's yaw hint at another instant).
    FlyTo {
        /// End-effector position shown as the target, m.
        position_m: [f64; 3],
        /// Gripper roll, pitch, yaw shown as the target, rad.
        gripper_rpy_rad: [f64; 3],
        /// `[X, Y, Z, psi, theta1, theta2]` to fly to, m and rad.
        q_goal: [f64; 6],
        /// The move's duration, s.
        duration_s: f64,
    },
    /// Every vehicle picks its payload if it is within the tolerance.
    Pick {
        /// The tolerance, m.
        tolerance_m: f64,
    },
    /// Every vehicle places its payload.
    Place,
    /// The mass of every vehicle's resting payload (what the next pick attaches).
    PayloadMass {
        /// The mass, kg.
        mass_kg: f64,
    },
    /// The focused vehicle switches its controller (bumpless).
    Controller {
        /// The new controller.
        kind: ControllerKind,
    },
    /// Fly these controllers side by side.
    Compare {
        /// The controllers.
        kinds: Vec<ControllerKind>,
    },
    /// Look at and edit this vehicle.
    Focus {
        /// Its index.
        vehicle: usize,
    },
    /// One RIC gain of the focused vehicle.
    RicGain {
        /// Channel, 0..8.
        channel: usize,
        /// `kp`, `kd`, `kp_i`, `kd_i`, `ki_i` or `tau_c`.
        name: String,
        /// The value.
        value: f64,
    },
    /// One FMRLC gain of the focused vehicle.
    FmrlcGain {
        /// Channel, 0..8.
        channel: usize,
        /// `g_e`, `g_c`, `g_u`, `g_ye`, `g_yc`, `g_p`, `omega_m_rad_s` or `zeta_m`.
        name: String,
        /// The value.
        value: f64,
    },
    /// One gain of the focused vehicle's geometric (`se3`) or PID (`pid`) controller.
    BaselineGain {
        /// `se3` or `pid`.
        controller: ControllerKind,
        /// One of its gains' names (`Se3Gains::NAMES`, `PidGains::NAMES`).
        name: String,
        /// The value.
        value: f64,
    },
    /// One gain a registered controller declares, of the focused vehicle.
    DeclaredGain {
        /// The controller.
        controller: ControllerKind,
        /// The gain's name.
        name: String,
        /// The value.
        value: f64,
    },
    /// Every vehicle's gains back to the scenario's.
    ResetGains,
    /// The mean wind, {E}, m/s.
    Wind {
        /// The wind.
        mean_m_s: [f64; 3],
    },
    /// The Dryden turbulence by its 20 ft wind speed (none: off), m/s.
    Turbulence {
        /// The 20 ft wind speed.
        wind20_m_s: Option<f64>,
    },
    /// A gust starting now.
    Gust,
    /// The sensor noise as a multiple of the mocap preset.
    Noise {
        /// The multiple.
        scale: f64,
    },
    /// The measurement delay, ms.
    Delay {
        /// The delay.
        ms: f64,
    },
    /// A rotor's effectiveness from now on.
    Rotor {
        /// Rotor 1 to 4.
        rotor: u8,
        /// In [0, 1].
        effectiveness: f64,
    },
    /// A push by hand held (or moved): a spring from a point of the focused vehicle to an
    /// anchor.
    Push {
        /// Where it pulls.
        at: PushPoint,
        /// The anchor, {E}, m.
        anchor_world_m: [f64; 3],
    },
    /// The push let go.
    Release,
    /// The rotor coefficients every vehicle's mixer assumes from now on (identified ones);
    /// none: the scenario's. The plant keeps its own.
    Mixer {
        /// KF1..KF4 and KM1..KM4 (none: the scenario's mixer).
        model: Option<crate::scenario::MixerOverride>,
    },
}

/// An input and the plant step it came at (the number of steps taken when it was applied).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Entry {
    /// Plant steps taken when the input came.
    pub step: u64,
    /// The input.
    #[serde(flatten)]
    pub input: Input,
}

impl Input {
    /// A short name for markers and lists.
    pub fn label(&self) -> String {
        match self {
            Input::FlyTo { position_m: p, .. } => {
                format!("target ({:.2}, {:.2}, {:.2}) m", p[0], p[1], p[2])
            }
            Input::Pick { .. } => "pick".into(),
            Input::Place => "place".into(),
            Input::PayloadMass { mass_kg } => format!("payload {mass_kg:.3} kg"),
            Input::Controller { kind } => format!("controller {}", kind.name().to_uppercase()),
            Input::Compare { kinds } => format!(
                "compare {}",
                kinds
                    .iter()
                    .map(|k| k.name().to_uppercase())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Input::Focus { vehicle } => format!("focus on vehicle {}", vehicle + 1),
            Input::RicGain {
                channel,
                name,
                value,
            }
            | Input::FmrlcGain {
                channel,
                name,
                value,
            } => format!(
                "{} {name} = {value}",
                crate::control::CHANNELS.get(*channel).unwrap_or(&"?")
            ),
            Input::BaselineGain {
                controller,
                name,
                value,
            }
            | Input::DeclaredGain {
                controller,
                name,
                value,
            } => format!("{} {name} = {value}", controller.name().to_uppercase()),
            Input::ResetGains => "gains reset".into(),
            Input::Wind { mean_m_s: w } => {
                format!("wind ({:.1}, {:.1}, {:.1}) m/s", w[0], w[1], w[2])
            }
            Input::Turbulence { wind20_m_s } => match wind20_m_s {
                Some(w) => format!("turbulence {w:.1} m/s"),
                None => "turbulence off".into(),
            },
            Input::Gust => "gust".into(),
            Input::Noise { scale } => format!("noise {scale:.2} x mocap"),
            Input::Delay { ms } => format!("delay {ms:.0} ms"),
            Input::Rotor {
                rotor,
                effectiveness,
            } => format!("rotor {rotor} at {:.0}%", effectiveness * 100.0),
            Input::Push { .. } => "push".into(),
            Input::Release => "push released".into(),
            Input::Mixer { model: Some(_) } => "mixer: identified coefficients".into(),
            Input::Mixer { model: None } => "mixer: the scenario's coefficients".into(),
        }
    }

    /// Whether the timeline marks it (a push held is marked where it starts, not at every
    /// move of the hand).
    pub fn marked(&self) -> bool {
        !matches!(self, Input::Push { .. } | Input::Focus { .. })
    }
}

impl Session {
    /// The inputs applied so far, in order.
    pub fn journal(&self) -> &[Entry] {
        &self.journal
    }

    /// Log an input at the current step.
    pub(super) fn log(&mut self, input: Input) {
        let step = self.steps;
        self.journal.push(Entry { step, input });
    }

    /// Apply an input as the user's action would (and log it). Errors are the session's
    /// own (an unreachable target, a gain out of range, ...).
    pub fn apply(&mut self, input: &Input) -> Result<(), String> {
        match input.clone() {
            Input::FlyTo {
                position_m,
                gripper_rpy_rad,
                q_goal,
                duration_s,
            } => {
                self.preview_target(position_m, gripper_rpy_rad);
                self.fly_to(position_m, gripper_rpy_rad, q_goal, duration_s);
                Ok(())
            }
            Input::Pick { tolerance_m } => {
                self.pick_tolerance_m = tolerance_m;
                self.pick()
            }
            Input::Place => self.place(),
            Input::PayloadMass { mass_kg } => self.set_payload_mass(mass_kg),
            Input::Controller { kind } => {
                self.switch_controller(kind);
                Ok(())
            }
            Input::Compare { kinds } => self.set_compare(&kinds),
            Input::Focus { vehicle } => {
                self.focus_on(vehicle);
                Ok(())
            }
            Input::RicGain {
                channel,
                name,
                value,
            } => self.set_ric_gain(channel, &name, value),
            Input::FmrlcGain {
                channel,
                name,
                value,
            } => self.set_fmrlc_gain(channel, &name, value),
            Input::BaselineGain {
                controller,
                name,
                value,
            } => self.set_baseline_gain(controller, &name, value),
            Input::DeclaredGain {
                controller,
                name,
                value,
            } => self.set_declared_gain(controller, &name, value),
            Input::ResetGains => {
                self.reset_gains();
                Ok(())
            }
            Input::Wind { mean_m_s } => self.set_wind(mean_m_s),
            Input::Turbulence { wind20_m_s } => self.set_turbulence(wind20_m_s),
            Input::Gust => {
                self.gust_now();
                Ok(())
            }
            Input::Noise { scale } => self.set_noise_scale(scale),
            Input::Delay { ms } => self.set_delay_ms(ms),
            Input::Rotor {
                rotor,
                effectiveness,
            } => self.set_rotor_effectiveness(rotor, effectiveness),
            Input::Push { at, anchor_world_m } => {
                self.hold_push(at, anchor_world_m);
                Ok(())
            }
            Input::Release => {
                self.release_push();
                Ok(())
            }
            Input::Mixer { model } => self.set_mixer(model),
        }
    }

    /// The inputs that set up a fresh session of this scenario like this one (controllers,
    /// compare mode, every gain that differs from the scenario's, the focus): what a reset
    /// starts from.
    pub(super) fn setup_inputs(&self) -> Vec<Input> {
        let mut inputs = Vec::new();
        let kinds: Vec<ControllerKind> = self.vehicles.iter().map(|v| v.kind).collect();
        if kinds.len() > 1 {
            inputs.push(Input::Compare {
                kinds: kinds.clone(),
            });
        } else if kinds[0] != self.scenario.controller {
            inputs.push(Input::Controller { kind: kinds[0] });
        }
        for (i, v) in self.vehicles.iter().enumerate() {
            let mut gains = Vec::new();
            let c = &v.sim.controller;
            for channel in 0..crate::control::CHANNELS.len() {
                let (mut now, mut was) = (c.ric.gains[channel], self.scenario.ric.gains[channel]);
                for name in crate::control::RicGains::NAMES {
                    let (a, b) = (
                        *now.slot_mut(name).expect("named"),
                        *was.slot_mut(name).expect("named"),
                    );
                    if a.to_bits() != b.to_bits() {
                        gains.push(Input::RicGain {
                            channel,
                            name: name.into(),
                            value: a,
                        });
                    }
                }
                let (mut now, mut was) =
                    (c.fmrlc.gains[channel], self.scenario.fmrlc.gains[channel]);
                for name in crate::control::FmrlcGains::NAMES {
                    let (a, b) = (
                        *now.slot_mut(name).expect("named"),
                        *was.slot_mut(name).expect("named"),
                    );
                    if a.to_bits() != b.to_bits() {
                        gains.push(Input::FmrlcGain {
                            channel,
                            name: name.into(),
                            value: a,
                        });
                    }
                }
            }
            for (kind, names) in [
                (ControllerKind::Se3, &crate::control::Se3Gains::NAMES[..]),
                (ControllerKind::Pid, &crate::control::PidGains::NAMES[..]),
            ] {
                for name in names {
                    let now = c.baseline_gain(kind, name);
                    let was = self.scenario.baseline_gain(kind, name);
                    if let (Some(a), Some(b)) = (now, was)
                        && a.to_bits() != b.to_bits()
                    {
                        gains.push(Input::BaselineGain {
                            controller: kind,
                            name: (*name).into(),
                            value: a,
                        });
                    }
                }
            }
            if let ControllerKind::Custom(_) = v.kind {
                let fresh = crate::control::Controller::new(
                    v.kind,
                    c.gains(),
                    c.cascade,
                    c.period_s,
                    c.model.clone(),
                )
                .declared_gains();
                for g in c.declared_gains() {
                    let was = fresh.iter().find(|f| f.name == g.name).map(|f| f.value);
                    if was.map(f64::to_bits) != Some(g.value.to_bits()) {
                        gains.push(Input::DeclaredGain {
                            controller: v.kind,
                            name: g.name,
                            value: g.value,
                        });
                    }
                }
            }
            if !gains.is_empty() {
                inputs.push(Input::Focus { vehicle: i });
                inputs.extend(gains);
            }
        }
        let mixer = self.mixer_override();
        if mixer != self.scenario.file.mixer {
            inputs.push(Input::Mixer { model: mixer });
        }
        if self.focus != 0 || inputs.iter().any(|i| matches!(i, Input::Focus { .. })) {
            inputs.push(Input::Focus {
                vehicle: self.focus,
            });
        }
        inputs
    }
}
