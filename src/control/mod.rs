//! The controllers: one interface ([`ControlLaw`]) that every front end flies, the shared
//! cascade of the paper's Fig. 5 used by its three laws, and the built-in laws, each in a file
//! of its own (`ric`, `fuzzy`).
//!
//! A law is a system: it holds its gains, never its state. Each sample period it takes a
//! [`ControlInput`] (the time, the state as the sensors give it, the plan's setpoint, the
//! payload it is told about, last step's saturation, the vehicle's nominal model) and the
//! state it evolves ([`ControllerState`], any `Clone + PartialEq` type of the law's, copied and
//! restored exactly by snapshots, rewind and compare mode), and returns a [`Command`] at one of
//! three levels: rotor speeds, collective thrust and body moments (through the mixer), or
//! thrust and a desired attitude (through the built-in attitude loop, [`attitude`]), each with
//! the two joint torques.
//!
//! The shared cascade (`docs/control.md`), [`cascade`]:
//! - X and Y laws give world-frame commands `u_X`, `u_Y` (rad of tilt); the rotation of eqs.
//!   (49)-(50) turns them into `theta_d = u_X cos(psi) + u_Y sin(psi)`,
//!   `phi_d = u_X sin(psi) - u_Y cos(psi)`. For the PD terms this equals rotating the errors,
//!   as the paper writes it; applied to the outputs it keeps each law's internal state in the
//!   world frame, where yaw motion does not disturb it. The tilt is limited (`max_tilt_rad`).
//! - The attitude laws track `phi_d`, `theta_d` (desired rates 0) and give `tau_a1`,
//!   `tau_a2`; the psi law gives `tau_a3`; the Z law gives `u_z` plus the nominal weight
//!   `m_nom g` (quadrotor and arm without payload: the payload is unknown to the controller),
//!   and `T = u_z / (cos(phi) cos(theta))`.
//! - The joint laws give Tm1 and Tm2.

pub mod arm;
pub mod attitude;
mod fuzzy;
mod pid;
pub mod registry;
mod ric;
mod se3;

pub use fuzzy::{
    FUZZY_SETS, FmrlcChannelState, FmrlcConfig, FmrlcGains, Fuzzy, FuzzyState, ReferenceModel,
    initial_rule_base,
};
pub use pid::{Pid, PidGains, PidState};
pub use registry::{CustomController, register, register_or_replace};
pub use ric::{Ric, RicChannelState, RicConfig, RicGains, RicState, TABLE2};
pub use se3::{Se3, Se3Gains, Se3State};

use crate::dynamics::Multibody;
use crate::kinematics::{Q, idx};
use crate::math;
use crate::trajectory::Sample;
use serde::{Deserialize, Serialize};
use std::any::Any;
use std::sync::Arc;

/// The eight controlled channels, in the order of `q`.
pub const CHANNELS: [&str; 8] = ["X", "Y", "Z", "phi", "theta", "psi", "theta1", "theta2"];

/// Channel indices (equal to the `q` indices).
pub mod ch {
    pub use crate::kinematics::idx::*;
}

/// Whether a channel is an angle (its errors are wrapped to (-pi, pi]).
fn is_angle(channel: usize) -> bool {
    channel == idx::PSI
}

/// The desired trajectory of the six commanded coordinates `(X, Y, Z, psi, theta1, theta2)`
/// at one instant; phi and theta are set by the X and Y laws.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Setpoint {
    /// X, Y, Z, psi, theta1, theta2 samples (value, rate, acceleration).
    pub q6: [Sample; 6],
}

impl Setpoint {
    /// At rest at `q6 = [X, Y, Z, psi, theta1, theta2]`.
    pub fn rest(q6: [f64; 6]) -> Self {
        Self {
            q6: q6.map(|pos| Sample {
                pos,
                vel: 0.0,
                acc: 0.0,
            }),
        }
    }

    /// The full desired `q` with the given desired roll and pitch.
    pub fn full_q(&self, phi_d: f64, theta_d: f64) -> Q {
        let s = &self.q6;
        [
            s[0].pos, s[1].pos, s[2].pos, phi_d, theta_d, s[3].pos, s[4].pos, s[5].pos,
        ]
    }
}

/// Which actuators saturated at the last plant step (fed back for anti-windup).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct SaturationFeedback {
    /// Any rotor saturated (mixer or plant).
    pub rotors: bool,
    /// Servo 1, servo 2 at their torque limits.
    pub joints: [bool; 2],
    /// The tilt limit clamped the X/Y laws' output.
    pub tilt: bool,
}

/// What a controller step produced.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ControlOutput {
    /// T, N.
    pub thrust_n: f64,
    /// tau_a1, tau_a2, tau_a3, N m.
    pub moments_nm: [f64; 3],
    /// Tm1, Tm2, N m.
    pub joint_torques_nm: [f64; 2],
    /// The desired roll and pitch the X and Y laws asked for (after the tilt limit), rad.
    pub attitude_desired_rad: [f64; 2],
    /// Whether the tilt limit clamped the desired attitude.
    pub tilt_limited: bool,
    /// Each channel law's output (X, Y in rad of tilt; Z in N without the weight; attitude
    /// and joints in N m).
    pub channel_u: [f64; 8],
    /// Each channel's compensation signal: RIC's internal-loop `u_k`; FMRLC's change of the
    /// fired rules at this step (`p`); zero for the direct fuzzy controller.
    pub compensation: [f64; 8],
}

/// Settings common to every controller.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CascadeSettings {
    /// Limit of the desired roll and pitch, rad.
    pub max_tilt_rad: f64,
    /// The nominal mass the Z feed-forward `m_nom g` uses, kg (quadrotor plus arm, no
    /// payload; set from the plant parameters when the simulation is built).
    pub nominal_mass_kg: f64,
    /// g, m/s^2.
    pub gravity_m_s2: f64,
}

impl CascadeSettings {
    /// The thrust that holds up `mass_kg` more at the attitude of `q`: `m g / (cos phi cos
    /// theta)`, the tilt compensation of the Z law (the cosine product kept above 0.5).
    pub fn weight_feedforward_n(&self, q: &crate::kinematics::Q, mass_kg: f64) -> f64 {
        let tilt_cos = (math::cos(q[idx::PHI]) * math::cos(q[idx::THETA])).max(0.5);
        mass_kg * self.gravity_m_s2 / tilt_cos
    }
}

impl Default for CascadeSettings {
    fn default() -> Self {
        Self {
            max_tilt_rad: 0.5,
            nominal_mass_kg: 1.197,
            gravity_m_s2: 9.81,
        }
    }
}

// ---------------------------------------------------------------------------------------------
// RIC

/// Check a gain value: finite, and > 0 or >= 0 as the gain requires.
pub fn check_gain(channel: usize, name: &str, value: f64, positive: bool) -> Result<(), String> {
    let ok = value.is_finite() && if positive { value > 0.0 } else { value >= 0.0 };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "{} {name}: must be a finite number {} 0, got {value}",
            CHANNELS.get(channel).copied().unwrap_or("?"),
            if positive { ">" } else { ">=" }
        ))
    }
}

/// A gain of the geometric (`Se3`, from `se3`) or PID (`Pid`, from `pid`) controller by name;
/// `None` for another kind or an unknown name.
pub fn baseline_gain_of(
    se3: &Se3Gains,
    pid: &PidGains,
    kind: ControllerKind,
    name: &str,
) -> Option<f64> {
    match kind {
        ControllerKind::Se3 => {
            let mut g = *se3;
            g.slot_mut(name).map(|v| *v)
        }
        ControllerKind::Pid => {
            let mut g = *pid;
            g.slot_mut(name).map(|v| *v)
        }
        _ => None,
    }
}

/// Check a gain of the geometric (`se3`) or PID (`pid`) controller: the kind one of them, the
/// name one of its gains', the value finite, and > 0 or >= 0 as the gain requires.
pub fn check_baseline_gain(kind: ControllerKind, name: &str, value: f64) -> Result<(), String> {
    let (names, positive): (&[&str], fn(&str) -> bool) = match kind {
        ControllerKind::Se3 => (&Se3Gains::NAMES, Se3Gains::must_be_positive),
        ControllerKind::Pid => (&PidGains::NAMES, PidGains::must_be_positive),
        other => {
            return Err(format!(
                "{} has no gains of this kind (se3 and pid have)",
                other.name()
            ));
        }
    };
    if !names.contains(&name) {
        return Err(format!(
            "unknown {} gain `{name}` (allowed: {})",
            kind.name(),
            names.join(", ")
        ));
    }
    let positive = positive(name);
    let ok = value.is_finite() && if positive { value > 0.0 } else { value >= 0.0 };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "{} {name}: must be a finite number {} 0, got {value}",
            kind.name(),
            if positive { ">" } else { ">=" }
        ))
    }
}

// ---------------------------------------------------------------------------------------------
// The interface

/// What a controller may know at one of its steps.
#[derive(Clone, Copy, Debug)]
pub struct ControlInput<'a> {
    /// Simulated time, s.
    pub time_s: f64,
    /// The controller's sample period, s.
    pub period_s: f64,
    /// The generalized coordinates as the sensors give them (noise and delay applied).
    pub q: &'a Q,
    /// Their rates, as the sensors give them.
    pub dq: &'a Q,
    /// The plan's setpoint: the six commanded coordinates with rates and accelerations.
    pub setpoint: &'a Setpoint,
    /// The payload mass the controller is told the gripper holds, kg (0 when it holds nothing
    /// or the controller is not told: `[disturbances.uncertainty] controller_payload_kg`).
    pub payload_kg: f64,
    /// Which actuators saturated at the last plant step.
    pub saturation: SaturationFeedback,
    /// The settings every controller shares (tilt limit, nominal mass, g).
    pub cascade: &'a CascadeSettings,
    /// The vehicle's nominal model (the scenario's parameters, not the plant's scaled ones).
    pub model: &'a Multibody,
}

/// A command, at one of three levels, each with the two joint torques (Tm1, Tm2, N m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// Rotor speed commands W1..W4, rad/s (clamped to [0, Wmax] by the plant).
    RotorSpeeds {
        /// W1..W4, rad/s.
        speeds_rad_s: [f64; 4],
        /// Tm1, Tm2, N m.
        joint_torques_nm: [f64; 2],
    },
    /// Collective thrust and body moments, through the mixer (eq. 43).
    ThrustMoments {
        /// T, N.
        thrust_n: f64,
        /// tau_a1, tau_a2, tau_a3 about the body axes, N m.
        moments_nm: [f64; 3],
        /// Tm1, Tm2, N m.
        joint_torques_nm: [f64; 2],
    },
    /// Collective thrust and a desired attitude, through the built-in attitude loop
    /// ([`attitude::AttitudeLoop`]) and the mixer.
    ThrustAttitude {
        /// T, N.
        thrust_n: f64,
        /// The desired roll, pitch, yaw (Z-Y-X), rad.
        attitude_rad: [f64; 3],
        /// Tm1, Tm2, N m.
        joint_torques_nm: [f64; 2],
    },
}

impl Command {
    /// The joint torques, N m.
    pub fn joint_torques_nm(&self) -> [f64; 2] {
        match *self {
            Command::RotorSpeeds {
                joint_torques_nm, ..
            }
            | Command::ThrustMoments {
                joint_torques_nm, ..
            }
            | Command::ThrustAttitude {
                joint_torques_nm, ..
            } => joint_torques_nm,
        }
    }

    /// The first value that is not finite or is absurd (above 1e9 in magnitude), with its
    /// name, if any. Six values at every level, checked in the order of [`Command::names`], with
    /// no allocation: this runs at every controller step, so the names are looked up only for a
    /// bad value.
    pub fn first_bad_value(&self) -> Option<(&'static str, f64)> {
        let values = self.values();
        // `<=` is false for NaN: one test finds every kind of bad value.
        let i = values.iter().position(|v| !(v.abs() <= 1e9))?;
        Some((self.names()[i], values[i]))
    }

    /// The command's six numbers: the joint torques, then the level's four (the rotor speeds,
    /// thrust and three moments, or thrust and three attitude angles).
    fn values(&self) -> [f64; 6] {
        let [t1, t2] = self.joint_torques_nm();
        match *self {
            Command::RotorSpeeds {
                speeds_rad_s: [w1, w2, w3, w4],
                ..
            } => [t1, t2, w1, w2, w3, w4],
            Command::ThrustMoments {
                thrust_n,
                moments_nm: [a, b, c],
                ..
            }
            | Command::ThrustAttitude {
                thrust_n,
                attitude_rad: [a, b, c],
                ..
            } => [t1, t2, thrust_n, a, b, c],
        }
    }

    /// The names of [`Command::values`], as error messages give them.
    fn names(&self) -> [&'static str; 6] {
        let (m1, m2, m3) = ("joint torque Tm1", "joint torque Tm2", "thrust");
        match self {
            Command::RotorSpeeds { .. } => [m1, m2, "W1", "W2", "W3", "W4"],
            Command::ThrustMoments { .. } => [
                m1,
                m2,
                m3,
                "moment tau_a1",
                "moment tau_a2",
                "moment tau_a3",
            ],
            Command::ThrustAttitude { .. } => {
                [m1, m2, m3, "desired roll", "desired pitch", "desired yaw"]
            }
        }
    }
}

/// What a controller step returns: the command and what the law says of itself (shown in the
/// plots and the Controller panel; zeros where a law has nothing to say).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlStep {
    /// The command.
    pub command: Command,
    /// The desired roll and pitch the law asked for, rad (the plots' desired attitude).
    pub attitude_desired_rad: [f64; 2],
    /// Whether a tilt limit clamped the desired attitude (fed back as
    /// [`SaturationFeedback::tilt`]).
    pub tilt_limited: bool,
    /// Each channel's output, in the law's own units (see [`ControlOutput::channel_u`]).
    pub channel_u: [f64; 8],
    /// Each channel's compensation signal (see [`ControlOutput::compensation`]).
    pub compensation: [f64; 8],
}

impl ControlStep {
    /// A step that only commands (nothing said of the channels).
    pub fn of(command: Command) -> Self {
        Self {
            command,
            attitude_desired_rad: [0.0; 2],
            tilt_limited: false,
            channel_u: [0.0; 8],
            compensation: [0.0; 8],
        }
    }
}

/// A gain a law declares: shown, explained and edited live in the app's Controller panel.
#[derive(Clone, Debug, PartialEq)]
pub struct GainInfo {
    /// Its name (what the journal, links and recordings call it).
    pub name: String,
    /// Its value now.
    pub value: f64,
    /// What it is and its unit (the panel's tooltip).
    pub help: String,
    /// The smallest value the panel offers.
    pub min: f64,
    /// The largest value the panel offers.
    pub max: f64,
}

/// A control law: a system that holds its gains and never its state.
///
/// `Send + Sync` so that sweeps fly it on several threads.
pub trait ControlLaw: std::fmt::Debug + Send + Sync {
    /// The law's name, lower case (`ric`, `se3`, ...): what the command line, sweeps and links
    /// call it.
    fn name(&self) -> &str;

    /// A fresh state (before the first step).
    fn initial_state(&self) -> ControllerState;

    /// One step: the command for the next period, from what the controller may know.
    fn step(&self, state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep;

    /// One step that may fail: a law that calls into another language (a Python controller
    /// that raised, or returned a wrong shape) says why, and the run ends as diverged with
    /// that message, named. The default never fails: [`ControlLaw::step`].
    fn try_step(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
    ) -> Result<ControlStep, String> {
        Ok(self.step(state, input))
    }

    /// Prepare a fresh `state` to take over from another controller without a jump: its first
    /// step at `input` should give about the commands `previous` (the other law's last
    /// output). The default does nothing.
    fn take_over(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
        previous: &ControlOutput,
    ) {
        let _ = (state, input, previous);
    }

    /// The gains it declares (for a registered law; the built-in ones have their own tables).
    /// The default declares none.
    fn gains(&self) -> Vec<GainInfo> {
        Vec::new()
    }

    /// The same law with gain `name` set to `value`, or why not (an unknown name, a value out
    /// of range). The default knows no gain.
    fn with_gain(&self, name: &str, value: f64) -> Result<Arc<dyn ControlLaw>, String> {
        let _ = value;
        Err(format!("`{}` declares no gain `{name}`", self.name()))
    }
}

/// What a law's state must be: copied and compared exactly (snapshots, rewind, replays).
pub trait LawState: Any + std::fmt::Debug + Send + Sync {
    /// A copy.
    fn clone_box(&self) -> Box<dyn LawState>;
    /// Whether it equals another state (of any law).
    fn equals(&self, other: &dyn LawState) -> bool;
    /// As `Any`, to downcast.
    fn as_any(&self) -> &dyn Any;
    /// As `Any`, to downcast mutably.
    fn as_any_mut(&mut self) -> &mut dyn Any;
    /// Its size, bytes (the timeline's memory account).
    fn size_bytes(&self) -> usize;
}

impl<T: Any + Clone + PartialEq + std::fmt::Debug + Send + Sync> LawState for T {
    fn clone_box(&self) -> Box<dyn LawState> {
        Box::new(self.clone())
    }
    fn equals(&self, other: &dyn LawState) -> bool {
        other.as_any().downcast_ref::<T>() == Some(self)
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
    fn size_bytes(&self) -> usize {
        std::mem::size_of::<T>()
    }
}

/// A controller's evolving quantities, whatever the law: a box around the law's own state
/// type, copied and compared exactly.
#[derive(Debug)]
pub struct ControllerState(Box<dyn LawState>);

impl ControllerState {
    /// Wrap a law's state.
    pub fn new<T: LawState>(state: T) -> Self {
        Self(Box::new(state))
    }

    /// The state as the law's own type, if it is one.
    pub fn get<T: LawState>(&self) -> Option<&T> {
        self.0.as_any().downcast_ref::<T>()
    }

    /// The state as the law's own type, mutably, if it is one.
    pub fn get_mut<T: LawState>(&mut self) -> Option<&mut T> {
        self.0.as_any_mut().downcast_mut::<T>()
    }

    /// The state as the law's type, replaced by `fresh()` first if it is another law's (a
    /// state handed to the wrong law starts over rather than failing).
    pub fn get_or_reset<T: LawState>(&mut self, fresh: impl FnOnce() -> T) -> &mut T {
        if self.get::<T>().is_none() {
            *self = Self::new(fresh());
        }
        self.get_mut::<T>().expect("just set")
    }

    /// Its size on the heap, bytes.
    pub fn size_bytes(&self) -> usize {
        self.0.size_bytes()
    }
}

impl Clone for ControllerState {
    fn clone(&self) -> Self {
        Self(self.0.clone_box())
    }
}

impl PartialEq for ControllerState {
    fn eq(&self, other: &Self) -> bool {
        self.0.equals(&*other.0)
    }
}

// ---------------------------------------------------------------------------------------------
// Taking over from another controller

/// What the cascade's eight channels would output to give the commands of `previous` at `q`
/// (for a law of the cascade taking over from any law): X and Y from the desired tilt (eqs.
/// 49-50 inverted), Z from the thrust less the nominal weight, the moments and joint torques
/// as they are.
pub fn cascade_channels_of(
    previous: &ControlOutput,
    q: &Q,
    settings: &CascadeSettings,
) -> [f64; 8] {
    let [phi_d, theta_d] = previous.attitude_desired_rad;
    let (s_psi, c_psi) = math::sin_cos(q[idx::PSI]);
    let tilt_cos = (math::cos(q[idx::PHI]) * math::cos(q[idx::THETA])).max(0.5);
    let [m1, m2, m3] = previous.moments_nm;
    let [t1, t2] = previous.joint_torques_nm;
    [
        theta_d * c_psi + phi_d * s_psi,
        theta_d * s_psi - phi_d * c_psi,
        previous.thrust_n * tilt_cos - settings.nominal_mass_kg * settings.gravity_m_s2,
        m1,
        m2,
        m3,
        t1,
        t2,
    ]
}

/// The body's acceleration the commands of `previous` ask for, world, m/s^2: the thrust
/// along the desired attitude (its roll and pitch, the yaw of `q`), over the mass `mass_kg`,
/// less g.
pub fn acceleration_of(
    previous: &ControlOutput,
    q: &Q,
    mass_kg: f64,
    gravity_m_s2: f64,
) -> [f64; 3] {
    let [phi_d, theta_d] = previous.attitude_desired_rad;
    let b3 = crate::frames::world_from_body_rotation(phi_d, theta_d, q[idx::PSI])
        .column(2)
        .into_owned();
    let a = b3 * (previous.thrust_n / mass_kg);
    [a.x, a.y, a.z - gravity_m_s2]
}

// ---------------------------------------------------------------------------------------------
// The shared cascade

/// The paper's cascade (Fig. 5; the module's doc), with `law(channel, r, dr, saturated)`
/// giving each channel's output and compensation signal, called in the order X, Y, phi,
/// theta, psi, Z, theta1, theta2. Commands thrust and moments.
pub fn cascade(
    input: &ControlInput<'_>,
    mut law: impl FnMut(usize, f64, f64, bool) -> (f64, f64),
) -> ControlStep {
    let q = input.q;
    let sp = &input.setpoint.q6;
    let saturation = input.saturation;
    let settings = input.cascade;
    let mut compensation = [0.0; 8];
    let mut channel = |c: usize, r: f64, dr: f64, sat: bool| -> f64 {
        let (u, comp) = law(c, r, dr, sat);
        compensation[c] = comp;
        u
    };
    // X and Y through the attitude (eqs. 49-50, applied to the outputs).
    let u_x = channel(idx::X, sp[0].pos, sp[0].vel, saturation.tilt);
    let u_y = channel(idx::Y, sp[1].pos, sp[1].vel, saturation.tilt);
    let (s_psi, c_psi) = math::sin_cos(q[idx::PSI]);
    let theta_raw = u_x * c_psi + u_y * s_psi;
    let phi_raw = u_x * s_psi - u_y * c_psi;
    let lim = settings.max_tilt_rad;
    let theta_d = theta_raw.clamp(-lim, lim);
    let phi_d = phi_raw.clamp(-lim, lim);
    let tilt_limited = theta_d != theta_raw || phi_d != phi_raw;
    let u_phi = channel(idx::PHI, phi_d, 0.0, saturation.rotors);
    let u_theta = channel(idx::THETA, theta_d, 0.0, saturation.rotors);
    let u_psi = channel(idx::PSI, sp[3].pos, sp[3].vel, saturation.rotors);
    let u_z = channel(idx::Z, sp[2].pos, sp[2].vel, saturation.rotors);
    let tm1 = channel(idx::THETA1, sp[4].pos, sp[4].vel, saturation.joints[0]);
    let tm2 = channel(idx::THETA2, sp[5].pos, sp[5].vel, saturation.joints[1]);
    let weight = settings.nominal_mass_kg * settings.gravity_m_s2;
    let tilt_cos = (math::cos(q[idx::PHI]) * math::cos(q[idx::THETA])).max(0.5);
    let mut thrust_n = (u_z + weight) / tilt_cos;
    if input.payload_kg > 0.0 {
        // A controller told the payload's mass adds its weight to the Z feed-forward.
        thrust_n += settings.weight_feedforward_n(q, input.payload_kg);
    }
    ControlStep {
        command: Command::ThrustMoments {
            thrust_n,
            moments_nm: [u_phi, u_theta, u_psi],
            joint_torques_nm: [tm1, tm2],
        },
        attitude_desired_rad: [phi_d, theta_d],
        tilt_limited,
        channel_u: [u_x, u_y, u_z, u_phi, u_theta, u_psi, tm1, tm2],
        compensation,
    }
}

// ---------------------------------------------------------------------------------------------
// The built-in controllers

/// Which controller: a built-in one or one a user registered ([`registry`]). Written and read
/// as its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ControllerKind {
    /// Robust internal-loop compensator.
    Ric,
    /// Fuzzy model reference learning control.
    Fmrlc,
    /// Direct fuzzy logic controller (FMRLC with learning off).
    Dflc,
    /// The geometric tracking controller on SE(3), the arm by computed torque.
    Se3,
    /// A cascaded PID (PX4, ArduPilot), with a joint PID.
    Pid,
    /// The registered controller of this index ([`registry::register`]).
    Custom(u8),
}

impl Serialize for ControllerKind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for ControllerKind {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        ControllerKind::parse(&name).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "unknown controller `{name}` (allowed: {})",
                ControllerKind::names()
            ))
        })
    }
}

impl ControllerKind {
    /// The built-in ones.
    pub const ALL: [ControllerKind; 5] = [
        ControllerKind::Ric,
        ControllerKind::Fmrlc,
        ControllerKind::Dflc,
        ControllerKind::Se3,
        ControllerKind::Pid,
    ];

    /// Lower-case name.
    pub fn name(&self) -> &'static str {
        match self {
            ControllerKind::Ric => "ric",
            ControllerKind::Fmrlc => "fmrlc",
            ControllerKind::Dflc => "dflc",
            ControllerKind::Se3 => "se3",
            ControllerKind::Pid => "pid",
            ControllerKind::Custom(i) => registry::name(*i),
        }
    }

    /// The built-in ones and every registered one.
    pub fn all() -> Vec<ControllerKind> {
        let mut all = Self::ALL.to_vec();
        all.extend(registry::registered());
        all
    }

    /// Every name, comma-separated (for the messages that list what is allowed).
    pub fn names() -> String {
        Self::all()
            .iter()
            .map(|k| k.name())
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Parse a lower-case name (a built-in's or a registered one's).
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .or_else(|| registry::find(s))
    }

    /// The sample period of a registered controller, s (`None` for a built-in: the scenario's
    /// rates give those).
    pub fn registered_period_s(self) -> Option<f64> {
        match self {
            ControllerKind::Custom(i) => registry::law(i).map(|(_, p)| p),
            _ => None,
        }
    }

    /// The colour it is drawn in everywhere (figures, plots, the 3D view, the scoreboard):
    /// RIC blue, FMRLC red, the direct fuzzy controller green, the geometric controller purple,
    /// the PID brown (matplotlib's first five); registered ones the next five in turn.
    pub const fn colour_rgb(self) -> [u8; 3] {
        match self {
            ControllerKind::Ric => [31, 119, 180],
            ControllerKind::Fmrlc => [214, 39, 40],
            ControllerKind::Dflc => [44, 160, 44],
            ControllerKind::Se3 => [148, 103, 189],
            ControllerKind::Pid => [140, 86, 75],
            ControllerKind::Custom(i) => {
                const MORE: [[u8; 3]; 5] = [
                    [227, 119, 194],
                    [127, 127, 127],
                    [188, 189, 34],
                    [23, 190, 207],
                    [255, 127, 14],
                ];
                MORE[i as usize % MORE.len()]
            }
        }
    }
}

/// What flies a [`ControllerKind::Custom`] index that was never registered: nothing (zero
/// thrust), so the run falls rather than the program failing.
#[derive(Debug)]
struct Unregistered;

impl ControlLaw for Unregistered {
    fn name(&self) -> &str {
        "unregistered"
    }
    fn initial_state(&self) -> ControllerState {
        ControllerState::new(())
    }
    fn step(&self, _: &mut ControllerState, _: &ControlInput<'_>) -> ControlStep {
        ControlStep::of(Command::RotorSpeeds {
            speeds_rad_s: [0.0; 4],
            joint_torques_nm: [0.0; 2],
        })
    }
}

/// The gains of every built-in law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// RIC's.
    pub ric: RicConfig,
    /// FMRLC's (the direct fuzzy controller's with `g_p` = 0).
    pub fmrlc: FmrlcConfig,
    /// The geometric controller's.
    pub se3: Se3Gains,
    /// The cascaded PID's.
    pub pid: PidGains,
}

/// A controller system: which law flies, the gains of every built-in law (kept when the law
/// is switched), the shared settings, the sample period and the vehicle's nominal model.
/// Holds no state.
#[derive(Clone, Debug)]
pub struct Controller {
    /// Which law flies.
    pub kind: ControllerKind,
    /// RIC gains.
    pub ric: RicConfig,
    /// FMRLC gains (the direct fuzzy controller takes them with `g_p` = 0).
    pub fmrlc: FmrlcConfig,
    /// The geometric controller's gains.
    pub se3: Se3Gains,
    /// The cascaded PID's gains.
    pub pid: PidGains,
    /// Settings every law shares.
    pub cascade: CascadeSettings,
    /// Sample period, s.
    pub period_s: f64,
    /// The vehicle's nominal model (the scenario's parameters).
    pub model: Multibody,
    /// The fuzzy laws' discretized reference models (from `fmrlc` and `period_s`).
    models: [ReferenceModel; 8],
    /// A registered controller's law, when `kind` is one.
    custom: Option<Arc<dyn ControlLaw>>,
}

impl Controller {
    /// A controller flying `kind`, with the given gains, settings, period and nominal model.
    pub fn new(
        kind: ControllerKind,
        gains: Gains,
        cascade: CascadeSettings,
        period_s: f64,
        model: Multibody,
    ) -> Self {
        let models = gains
            .fmrlc
            .gains
            .map(|g| ReferenceModel::new(g.omega_m_rad_s, g.zeta_m, period_s));
        Self {
            kind,
            ric: gains.ric,
            fmrlc: gains.fmrlc,
            se3: gains.se3,
            pid: gains.pid,
            cascade,
            period_s,
            model,
            models,
            custom: match kind {
                ControllerKind::Custom(i) => registry::law(i).map(|(law, _)| law),
                _ => None,
            },
        }
    }

    /// The same gains and model flying `kind` at `period_s` (a registered law keeps its
    /// edited gains while it flies on).
    pub fn switched(&self, kind: ControllerKind, period_s: f64) -> Self {
        let mut c = Self::new(
            kind,
            self.gains(),
            self.cascade,
            period_s,
            self.model.clone(),
        );
        if kind == self.kind && self.custom.is_some() {
            c.custom = self.custom.clone();
        }
        c
    }

    /// The gains the flying registered law declares (none for a built-in one).
    pub fn declared_gains(&self) -> Vec<GainInfo> {
        self.custom
            .as_ref()
            .map_or_else(Vec::new, |law| law.gains())
    }

    /// Set a gain the flying registered law declares.
    pub fn set_declared_gain(&mut self, name: &str, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("{name}: must be a finite number, got {value}"));
        }
        let law = self
            .custom
            .as_ref()
            .ok_or_else(|| format!("{} declares no gains of its own", self.kind.name()))?;
        self.custom = Some(law.with_gain(name, value)?);
        Ok(())
    }

    /// The gains of every built-in law.
    pub fn gains(&self) -> Gains {
        Gains {
            ric: self.ric,
            fmrlc: self.fmrlc,
            se3: self.se3,
            pid: self.pid,
        }
    }

    /// Built again from its gains (after they were edited: the fuzzy laws' reference models
    /// depend on them).
    pub fn rebuilt(&self) -> Self {
        self.switched(self.kind, self.period_s)
    }

    /// A gain of the geometric (`Se3`) or PID (`Pid`) controller by name; `None` for another
    /// kind or an unknown name.
    pub fn baseline_gain(&self, kind: ControllerKind, name: &str) -> Option<f64> {
        baseline_gain_of(&self.se3, &self.pid, kind, name)
    }

    /// Set a gain of the geometric or PID controller, checked ([`check_baseline_gain`]).
    pub fn set_baseline_gain(
        &mut self,
        kind: ControllerKind,
        name: &str,
        value: f64,
    ) -> Result<(), String> {
        check_baseline_gain(kind, name, value)?;
        let slot = match kind {
            ControllerKind::Se3 => self.se3.slot_mut(name),
            ControllerKind::Pid => self.pid.slot_mut(name),
            _ => None,
        };
        *slot.ok_or_else(|| format!("`{name}` is not a gain of {}", kind.name()))? = value;
        Ok(())
    }

    /// Run `f` with the law that flies.
    pub fn with_law<R>(&self, f: impl FnOnce(&dyn ControlLaw) -> R) -> R {
        match self.kind {
            ControllerKind::Ric => f(&ric::Ric { gains: &self.ric }),
            ControllerKind::Fmrlc | ControllerKind::Dflc => f(&fuzzy::Fuzzy {
                gains: &self.fmrlc,
                models: &self.models,
                learning: self.kind == ControllerKind::Fmrlc,
            }),
            ControllerKind::Se3 => f(&se3::Se3 { gains: &self.se3 }),
            ControllerKind::Pid => f(&pid::Pid { gains: &self.pid }),
            ControllerKind::Custom(_) => match &self.custom {
                Some(law) => f(law.as_ref()),
                None => f(&Unregistered),
            },
        }
    }

    /// A fresh state for the law that flies.
    pub fn initial_state(&self) -> ControllerState {
        self.with_law(|law| law.initial_state())
    }

    /// What the controller may know, with this controller's period, settings and model.
    pub fn input<'a>(
        &'a self,
        time_s: f64,
        measured: (&'a Q, &'a Q),
        setpoint: &'a Setpoint,
        payload_kg: f64,
        saturation: SaturationFeedback,
    ) -> ControlInput<'a> {
        ControlInput {
            time_s,
            period_s: self.period_s,
            q: measured.0,
            dq: measured.1,
            setpoint,
            payload_kg,
            saturation,
            cascade: &self.cascade,
            model: &self.model,
        }
    }

    /// One step of the law that flies.
    pub fn step(&self, state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        self.with_law(|law| law.step(state, input))
    }

    /// [`ControlLaw::try_step`] of the law that flies.
    pub fn try_step(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
    ) -> Result<ControlStep, String> {
        self.with_law(|law| law.try_step(state, input))
    }

    /// [`ControlLaw::take_over`] of the law that flies.
    pub fn take_over(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
        previous: &ControlOutput,
    ) {
        self.with_law(|law| law.take_over(state, input, previous))
    }
}

#[cfg(test)]
mod tests {
    use super::Command;

    /// Each level's six numbers, every one of them made bad in turn (NaN, an infinity, beyond
    /// 1e9 either way): the first bad one is named with its value, and 1e9 itself passes.
    #[test]
    fn the_first_bad_value_is_named() {
        let levels = [
            (
                Command::RotorSpeeds {
                    speeds_rad_s: [1.0, 2.0, 3.0, 4.0],
                    joint_torques_nm: [5.0, 6.0],
                },
                [
                    "joint torque Tm1",
                    "joint torque Tm2",
                    "W1",
                    "W2",
                    "W3",
                    "W4",
                ],
            ),
            (
                Command::ThrustMoments {
                    thrust_n: 1.0,
                    moments_nm: [2.0, 3.0, 1e9],
                    joint_torques_nm: [-1e9, 6.0],
                },
                [
                    "joint torque Tm1",
                    "joint torque Tm2",
                    "thrust",
                    "moment tau_a1",
                    "moment tau_a2",
                    "moment tau_a3",
                ],
            ),
            (
                Command::ThrustAttitude {
                    thrust_n: 1.0,
                    attitude_rad: [2.0, 3.0, 4.0],
                    joint_torques_nm: [5.0, 6.0],
                },
                [
                    "joint torque Tm1",
                    "joint torque Tm2",
                    "thrust",
                    "desired roll",
                    "desired pitch",
                    "desired yaw",
                ],
            ),
        ];
        for (good, names) in levels {
            assert_eq!(good.first_bad_value(), None);
            for (i, name) in names.iter().enumerate() {
                for bad in [f64::NAN, f64::INFINITY, -f64::INFINITY, 1.5e9, -1.5e9] {
                    let mut values = good.values();
                    values[i] = bad;
                    // A second bad value after it: the first is the one named.
                    if i < 5 {
                        values[5] = f64::NAN;
                    }
                    let [t1, t2, a, b, c, d] = values;
                    let command = match good {
                        Command::RotorSpeeds { .. } => Command::RotorSpeeds {
                            speeds_rad_s: [a, b, c, d],
                            joint_torques_nm: [t1, t2],
                        },
                        Command::ThrustMoments { .. } => Command::ThrustMoments {
                            thrust_n: a,
                            moments_nm: [b, c, d],
                            joint_torques_nm: [t1, t2],
                        },
                        Command::ThrustAttitude { .. } => Command::ThrustAttitude {
                            thrust_n: a,
                            attitude_rad: [b, c, d],
                            joint_torques_nm: [t1, t2],
                        },
                    };
                    let (got_name, got) = command.first_bad_value().expect("a bad value");
                    assert_eq!(got_name, *name);
                    assert_eq!(got.to_bits(), bad.to_bits());
                }
            }
        }
    }
}
