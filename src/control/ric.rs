//! The robust internal-loop compensator (RIC, eqs. 44-48) as the channel law of the shared
//! cascade: Table 2's gains, one channel's update, and [`Ric`], the law.

use super::{
    CHANNELS, ControlInput, ControlLaw, ControlOutput, ControlStep, ControllerState, cascade,
    cascade_channels_of, is_angle,
};
use crate::frames::wrap_angle;
use crate::kinematics::idx;
use serde::{Deserialize, Serialize};

/// Gains of one RIC channel (eqs. 44-48).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RicGains {
    /// External-loop P gain (eq. 45).
    pub kp: f64,
    /// External-loop D gain.
    pub kd: f64,
    /// Internal-loop P gain (eq. 47).
    pub kp_i: f64,
    /// Internal-loop D gain.
    pub kd_i: f64,
    /// Internal-loop I gain.
    pub ki_i: f64,
    /// Reference-model inertia tau_c (eq. 44): mass for X, Y, Z, inertia for the angles.
    pub tau_c: f64,
}

impl RicGains {
    const fn new(kp: f64, kd: f64, kp_i: f64, kd_i: f64, ki_i: f64, tau_c: f64) -> Self {
        Self {
            kp,
            kd,
            kp_i,
            kd_i,
            ki_i,
            tau_c,
        }
    }

    /// The gains' names, in Table 2's order.
    pub const NAMES: [&'static str; 6] = ["kp", "kd", "kp_i", "kd_i", "ki_i", "tau_c"];

    /// A gain by name.
    pub fn slot_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "kp" => &mut self.kp,
            "kd" => &mut self.kd,
            "kp_i" => &mut self.kp_i,
            "kd_i" => &mut self.kd_i,
            "ki_i" => &mut self.ki_i,
            "tau_c" => &mut self.tau_c,
            _ => return None,
        })
    }

    /// A gain's value by name.
    pub fn get(&self, name: &str) -> Option<f64> {
        let mut copy = *self;
        copy.slot_mut(name).map(|v| *v)
    }

    /// Whether a gain must be > 0 (`tau_c`) rather than >= 0.
    pub fn must_be_positive(name: &str) -> bool {
        name == "tau_c"
    }

    /// Every gain multiplied by `s` (the closed loop of a channel whose inertia is `s tau_c`
    /// then behaves as Table 2's on a channel whose inertia is `tau_c`).
    pub fn scaled(&self, s: f64) -> Self {
        Self::new(
            self.kp * s,
            self.kd * s,
            self.kp_i * s,
            self.kd_i * s,
            self.ki_i * s,
            self.tau_c * s,
        )
    }
}

/// The paper's Table 2, literally, in channel order X, Y, Z, phi, theta, psi, theta1, theta2.
pub const TABLE2: [RicGains; 8] = [
    RicGains::new(0.3, 0.7, 0.001, 0.001, 0.0, 1.0),
    RicGains::new(0.3, 0.7, 0.001, 0.001, 0.0, 1.0),
    RicGains::new(5.0, 3.0, 5.0, 3.0, 1.0, 1.0),
    RicGains::new(30.0, 5.0, 30.0, 5.0, 10.0, 0.01),
    RicGains::new(30.0, 5.0, 30.0, 5.0, 10.0, 0.01),
    RicGains::new(5.0, 3.0, 5.0, 3.0, 1.0, 0.02),
    RicGains::new(5.0, 3.0, 5.0, 3.0, 1.0, 0.1),
    RicGains::new(5.0, 3.0, 5.0, 3.0, 1.0, 0.1),
];

/// RIC gains for all channels.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RicConfig {
    /// Per channel, in `CHANNELS` order.
    pub gains: [RicGains; 8],
}

impl RicConfig {
    /// Table 2 literally.
    pub fn table2_literal() -> Self {
        Self { gains: TABLE2 }
    }

    /// The defaults: Table 2, with the joint channels' gains rescaled to the joints' actual
    /// inertias (`joint_inertias_kg_m2`, about each joint at home). Table 2's joint `tau_c`
    /// (0.1 kg m^2) is 60 to 370 times the inertia of the modelled links; with the literal
    /// gains the joint loops' velocity gain `(kd + kd_i) / J` reaches 4000-22000 1/s, unstable
    /// at any sampling period above 0.1-0.5 ms. Scaling all six numbers by `J / tau_c` keeps the
    /// closed loop Table 2 designs (`s^2 + 30 s + 50` with integral action) on the real joint.
    pub fn table2(joint_inertias_kg_m2: [f64; 2]) -> Self {
        let mut gains = TABLE2;
        for (k, &j) in joint_inertias_kg_m2.iter().enumerate() {
            let c = idx::THETA1 + k;
            gains[c] = TABLE2[c].scaled(j / TABLE2[c].tau_c);
        }
        Self { gains }
    }
}

/// The evolving quantities of one RIC channel.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RicChannelState {
    /// Reference-model output y_m.
    pub y_m: f64,
    /// Its rate.
    pub dy_m: f64,
    /// Integral of e_m, (unit) s.
    pub integral: f64,
    /// Whether y_m has been initialized from the measurement.
    pub initialized: bool,
    /// Last external-loop output u_c.
    pub u_c: f64,
    /// Last internal-loop output u_k.
    pub u_k: f64,
}

impl RicChannelState {
    /// One RIC update (eqs. 44-48) with reference `(r, dr)`, measurement `(y, dy)`, period `dt`.
    /// Returns `u = u_c + u_k` (the external feed-forward `u_ex` is added by the caller). The
    /// integral is frozen while `saturated` (anti-windup). The reference model is propagated
    /// exactly for the double integrator with `u_c` held over the period.
    pub fn update(
        &mut self,
        g: &RicGains,
        reference: (f64, f64),
        measured: (f64, f64),
        dt: f64,
        saturated: bool,
        angle: bool,
    ) -> f64 {
        let (r, dr) = reference;
        let (y, dy) = measured;
        if !self.initialized {
            self.y_m = y;
            self.dy_m = dy;
            self.integral = 0.0;
            self.initialized = true;
        }
        let diff = |a: f64, b: f64| if angle { wrap_angle(a - b) } else { a - b };
        let u_c = g.kp * diff(r, y) + g.kd * (dr - dy);
        let e_m = diff(self.y_m, y);
        if !saturated {
            self.integral += e_m * dt;
        }
        let u_k = g.kp_i * e_m + g.kd_i * (self.dy_m - dy) + g.ki_i * self.integral;
        let acc = u_c / g.tau_c;
        self.y_m += self.dy_m * dt + 0.5 * acc * dt * dt;
        self.dy_m += acc * dt;
        self.u_c = u_c;
        self.u_k = u_k;
        u_c + u_k
    }
}

// ---------------------------------------------------------------------------------------------
// FMRLC
/// RIC's state: one [`RicChannelState`] per channel.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RicState {
    /// Per channel, in `CHANNELS` order.
    pub channels: [RicChannelState; 8],
}

/// RIC as a law: the shared cascade with a RIC update on every channel.
#[derive(Clone, Copy, Debug)]
pub struct Ric<'a> {
    /// The gains.
    pub gains: &'a RicConfig,
}

impl ControlLaw for Ric<'_> {
    fn name(&self) -> &str {
        "ric"
    }

    fn initial_state(&self) -> ControllerState {
        ControllerState::new(RicState::default())
    }

    fn step(&self, state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        let s = state.get_or_reset(RicState::default);
        let (q, dq, dt) = (input.q, input.dq, input.period_s);
        cascade(input, |c, r, dr, sat| {
            let ch = &mut s.channels[c];
            let u = ch.update(
                &self.gains.gains[c],
                (r, dr),
                (q[c], dq[c]),
                dt,
                sat,
                is_angle(c),
            );
            (u, ch.u_k)
        })
    }

    /// The reference models start at the measurement and the integral is preloaded with the
    /// difference (channels without integral action keep a difference).
    fn take_over(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
        previous: &ControlOutput,
    ) {
        let mut probe = state.clone();
        let out = self.step(&mut probe, input);
        let previous = cascade_channels_of(previous, input.q, input.cascade);
        let s = state.get_or_reset(RicState::default);
        for c in 0..CHANNELS.len() {
            let g = &self.gains.gains[c];
            let ch = &mut s.channels[c];
            let mismatch = previous[c] - out.channel_u[c];
            ch.y_m = input.q[c];
            ch.dy_m = input.dq[c];
            ch.initialized = true;
            if g.ki_i > 0.0 {
                ch.integral = mismatch / g.ki_i;
            }
        }
    }
}
