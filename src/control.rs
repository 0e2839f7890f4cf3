//! The controllers of the paper's Fig. 5: per-channel laws on Z, phi, theta, psi, theta1,
//! theta2, with X and Y controlled through the attitude (eqs. 49-50), and the robust
//! internal-loop compensator (RIC, eqs. 44-48) or fuzzy model reference learning control
//! (FMRLC, Layne and Passino) as the channel law. Gains are parameters (`RicGains`,
//! `FmrlcGains`); the evolving quantities live in `ControllerState`.
//!
//! The shared cascade (`docs/control.md`):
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

use crate::frames::wrap_angle;
use crate::kinematics::{Q, idx};
use crate::math;
use crate::trajectory::Sample;
use serde::{Deserialize, Serialize};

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

/// Gains of one RIC channel (eqs. 44-48).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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

/// Membership functions per input.
pub const FUZZY_SETS: usize = 11;

/// Gains of one FMRLC channel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmrlcGains {
    /// Error scaling g_e (1 / the error at which the input saturates).
    pub g_e: f64,
    /// Change-of-error scaling g_c (1 / the rate at which it saturates).
    pub g_c: f64,
    /// Output scaling g_u (the largest output).
    pub g_u: f64,
    /// Model-following error scaling g_ye.
    pub g_ye: f64,
    /// Its change scaling g_yc.
    pub g_yc: f64,
    /// Learning gain g_p (the largest rule change per step); 0 switches learning off.
    pub g_p: f64,
    /// Reference-model natural frequency w_m, rad/s.
    pub omega_m_rad_s: f64,
    /// Reference-model damping zeta_m.
    pub zeta_m: f64,
}

impl FmrlcGains {
    /// The gains' names.
    pub const NAMES: [&'static str; 8] = [
        "g_e",
        "g_c",
        "g_u",
        "g_ye",
        "g_yc",
        "g_p",
        "omega_m_rad_s",
        "zeta_m",
    ];

    /// A gain by name.
    pub fn slot_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "g_e" => &mut self.g_e,
            "g_c" => &mut self.g_c,
            "g_u" => &mut self.g_u,
            "g_ye" => &mut self.g_ye,
            "g_yc" => &mut self.g_yc,
            "g_p" => &mut self.g_p,
            "omega_m_rad_s" => &mut self.omega_m_rad_s,
            "zeta_m" => &mut self.zeta_m,
            _ => return None,
        })
    }

    /// A gain's value by name.
    pub fn get(&self, name: &str) -> Option<f64> {
        let mut copy = *self;
        copy.slot_mut(name).map(|v| *v)
    }

    /// Whether a gain must be > 0 (all but `g_p`, which may be 0: learning off).
    pub fn must_be_positive(name: &str) -> bool {
        name != "g_p"
    }
}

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

/// FMRLC gains for all channels.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FmrlcConfig {
    /// Per channel, in `CHANNELS` order.
    pub gains: [FmrlcGains; 8],
}

impl FmrlcConfig {
    /// Our tuned gains for the paper scenario (the earlier paper's are not available). See
    /// `docs/control.md`'s FMRLC section and the README for how they were chosen.
    pub fn tuned() -> Self {
        let g = |g_e, g_c, g_u, g_ye, g_yc, g_p, omega_m_rad_s| FmrlcGains {
            g_e,
            g_c,
            g_u,
            g_ye,
            g_yc,
            g_p,
            omega_m_rad_s,
            zeta_m: 1.0,
        };
        Self {
            gains: [
                g(1.0, 2.0, 0.4, 2.0, 2.0, 0.004, 4.0),
                g(1.0, 2.0, 0.4, 2.0, 2.0, 0.004, 4.0),
                g(2.0, 1.0, 6.0, 5.0, 2.0, 0.1, 5.0),
                g(2.0, 0.6, 0.8, 10.0, 0.3, 0.002, 8.0),
                g(2.0, 0.6, 0.8, 10.0, 0.3, 0.002, 8.0),
                g(1.0, 1.0, 0.3, 5.0, 1.0, 0.003, 3.0),
                g(2.0, 0.2, 0.3, 5.0, 1.0, 0.003, 8.0),
                g(2.0, 0.15, 0.05, 5.0, 1.0, 0.002, 8.0),
            ],
        }
    }

    /// The same with learning off: the direct fuzzy controller.
    pub fn direct_fuzzy() -> Self {
        let mut c = Self::tuned();
        for g in &mut c.gains {
            g.g_p = 0.0;
        }
        c
    }
}

/// Memberships of a scaled input in the 11 triangular sets (centres -1, -0.8, ..., 1,
/// half-width 0.2, the outer two saturating): the (at most two) sets that fire and their
/// degrees.
#[inline]
fn fuzzify(x: f64) -> [(usize, f64); 2] {
    let x = if x.is_finite() {
        x.clamp(-1.0, 1.0)
    } else {
        0.0
    };
    let f = (x + 1.0) / 0.2;
    let i = (f.floor() as usize).min(FUZZY_SETS - 2);
    let frac = (f - i as f64).clamp(0.0, 1.0);
    [(i, 1.0 - frac), (i + 1, frac)]
}

/// The rules that fire for two scaled inputs, with min-premise degrees.
#[inline]
fn fire(x1: f64, x2: f64) -> [(usize, usize, f64); 4] {
    let a = fuzzify(x1);
    let b = fuzzify(x2);
    [
        (a[0].0, b[0].0, a[0].1.min(b[0].1)),
        (a[0].0, b[1].0, a[0].1.min(b[1].1)),
        (a[1].0, b[0].0, a[1].1.min(b[0].1)),
        (a[1].0, b[1].0, a[1].1.min(b[1].1)),
    ]
}

/// Centre-average defuzzification of fired rules with centres `centre(a, b)`.
#[inline]
fn defuzzify(rules: &[(usize, usize, f64); 4], centre: impl Fn(usize, usize) -> f64) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for &(a, b, mu) in rules {
        if mu > 0.0 {
            num += mu * centre(a, b);
            den += mu;
        }
    }
    if den > 0.0 { num / den } else { 0.0 }
}

/// The initial rule base `c_ab = sgn(n) v(|n|) g_u`, `n = a + b` (a, b in -5..5),
/// `v = (0, 0.1, 0.3, 0.6, 0.8, 1, 1, ...)`.
pub fn initial_rule_base(g_u: f64) -> [[f64; FUZZY_SETS]; FUZZY_SETS] {
    const V: [f64; 6] = [0.0, 0.1, 0.3, 0.6, 0.8, 1.0];
    let mut rules = [[0.0; FUZZY_SETS]; FUZZY_SETS];
    for (i, row) in rules.iter_mut().enumerate() {
        for (j, c) in row.iter_mut().enumerate() {
            let n = i as i32 - 5 + j as i32 - 5;
            let v = V[(n.unsigned_abs() as usize).min(5)];
            *c = f64::from(n.signum()) * v * g_u;
        }
    }
    rules
}

/// The reference model `w^2 / (s^2 + 2 zeta w s + w^2)` discretized exactly (zero-order hold
/// on r) at period `dt`: `x+ = Phi x + Gamma r`, `x = (y_m, dy_m)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceModel {
    /// Phi.
    pub phi: [[f64; 2]; 2],
    /// Gamma.
    pub gamma: [f64; 2],
}

impl ReferenceModel {
    /// Exact discretization through the exponential of the augmented matrix.
    pub fn new(omega_rad_s: f64, zeta: f64, dt: f64) -> Self {
        let w = omega_rad_s;
        let m = [
            [0.0, dt, 0.0],
            [-w * w * dt, -2.0 * zeta * w * dt, w * w * dt],
            [0.0, 0.0, 0.0],
        ];
        let e = math::expm(&m);
        Self {
            phi: [[e[0][0], e[0][1]], [e[1][0], e[1][1]]],
            gamma: [e[0][2], e[1][2]],
        }
    }

    /// One step.
    #[inline]
    pub fn step(&self, x: [f64; 2], r: f64) -> [f64; 2] {
        [
            self.phi[0][0] * x[0] + self.phi[0][1] * x[1] + self.gamma[0] * r,
            self.phi[1][0] * x[0] + self.phi[1][1] * x[1] + self.gamma[1] * r,
        ]
    }
}

/// The evolving quantities of one FMRLC channel: the rule base it has learned, the
/// reference model's state and the previous step's signals.
#[derive(Clone, Debug, PartialEq)]
pub struct FmrlcChannelState {
    /// Output centres `c_ab` (physical units), `rules[a + 5][b + 5]`.
    pub rules: [[f64; FUZZY_SETS]; FUZZY_SETS],
    /// Reference model state (y_m, dy_m).
    pub model: [f64; 2],
    /// Previous error e.
    pub e_prev: f64,
    /// Previous model-following error y_e.
    pub ye_prev: f64,
    /// Rules that fired at the previous step.
    pub fired_prev: [(usize, usize, f64); 4],
    /// Whether the previous-step quantities are valid.
    pub initialized: bool,
    /// Last learning correction p.
    pub p: f64,
}

impl FmrlcChannelState {
    /// A fresh channel with the initial rule base.
    pub fn new(g: &FmrlcGains) -> Self {
        Self {
            rules: initial_rule_base(g.g_u),
            model: [0.0; 2],
            e_prev: 0.0,
            ye_prev: 0.0,
            fired_prev: [(0, 0, 0.0); 4],
            initialized: false,
            p: 0.0,
        }
    }

    /// One FMRLC step at period `dt` with reference `r` and measurement `y`: learn from the
    /// model-following error (fuzzy inverse model, knowledge-base modifier), then compute the
    /// fuzzy controller's output.
    pub fn update(
        &mut self,
        g: &FmrlcGains,
        model: &ReferenceModel,
        r: f64,
        y: f64,
        dt: f64,
        angle: bool,
    ) -> f64 {
        let diff = |a: f64, b: f64| if angle { wrap_angle(a - b) } else { a - b };
        if !self.initialized {
            self.model = [y, 0.0];
            self.e_prev = diff(r, y);
            self.ye_prev = 0.0;
        }
        // Reference model and the model-following error.
        let r_model = if angle { y + diff(r, y) } else { r };
        let y_e = diff(self.model[0], y);
        let y_c = (y_e - self.ye_prev) / dt;
        // Fuzzy inverse model: centres sat((a + b) / 5) g_p.
        let mut p = 0.0;
        if self.initialized && g.g_p != 0.0 {
            let inv = fire(g.g_ye * y_e, g.g_yc * y_c);
            p = defuzzify(&inv, |a, b| {
                ((a as f64 - 5.0 + b as f64 - 5.0) / 5.0).clamp(-1.0, 1.0) * g.g_p
            });
            if p.abs() < 0.01 * g.g_p.abs() {
                p = 0.0;
            }
            // Knowledge-base modifier: shift the rules that fired at the previous step, keeping
            // each centre inside the output universe [-g_u, g_u].
            if p != 0.0 {
                for &(a, b, mu) in &self.fired_prev {
                    if mu > 0.0 {
                        self.rules[a][b] = (self.rules[a][b] + p).clamp(-g.g_u, g.g_u);
                    }
                }
            }
        }
        self.p = p;
        // Fuzzy controller.
        let e = diff(r, y);
        let c = if self.initialized {
            (e - self.e_prev) / dt
        } else {
            0.0
        };
        let fired = fire(g.g_e * e, g.g_c * c);
        let u = defuzzify(&fired, |a, b| self.rules[a][b]);
        self.fired_prev = fired;
        self.e_prev = e;
        self.ye_prev = y_e;
        self.model = model.step(self.model, r_model);
        self.initialized = true;
        u
    }
}

// ---------------------------------------------------------------------------------------------
// The controllers

/// Which controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    /// Robust internal-loop compensator.
    Ric,
    /// Fuzzy model reference learning control.
    Fmrlc,
    /// Direct fuzzy logic controller (FMRLC with learning off).
    Dflc,
}

impl ControllerKind {
    /// All three.
    pub const ALL: [ControllerKind; 3] = [
        ControllerKind::Ric,
        ControllerKind::Fmrlc,
        ControllerKind::Dflc,
    ];

    /// Lower-case name.
    pub fn name(&self) -> &'static str {
        match self {
            ControllerKind::Ric => "ric",
            ControllerKind::Fmrlc => "fmrlc",
            ControllerKind::Dflc => "dflc",
        }
    }

    /// Parse a lower-case name.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }

    /// The colour it is drawn in everywhere (figures, plots, the 3D view, the scoreboard):
    /// RIC blue, FMRLC red, the direct fuzzy controller green (matplotlib's first three).
    pub const fn colour_rgb(self) -> [u8; 3] {
        match self {
            ControllerKind::Ric => [31, 119, 180],
            ControllerKind::Fmrlc => [214, 39, 40],
            ControllerKind::Dflc => [44, 160, 44],
        }
    }
}

/// A controller system: its kind, gains and sample period. Holds no state.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    /// Which law.
    pub kind: ControllerKind,
    /// RIC gains (used when `kind` is `Ric`).
    pub ric: RicConfig,
    /// FMRLC gains (used when `kind` is `Fmrlc` or `Dflc`; `Dflc` ignores `g_p`).
    pub fmrlc: FmrlcConfig,
    /// Cascade settings.
    pub cascade: CascadeSettings,
    /// Sample period, s.
    pub period_s: f64,
    models: [ReferenceModel; 8],
}

/// The controller's evolving quantities.
#[derive(Clone, Debug, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per simulation; the 8 KB fuzzy rule bases are boxed
pub enum ControllerState {
    /// Per-channel RIC states.
    Ric([RicChannelState; 8]),
    /// Per-channel FMRLC states (also for the direct fuzzy controller).
    Fuzzy(Box<[FmrlcChannelState; 8]>),
}

impl Controller {
    /// A controller of `kind` with the given gains and period.
    pub fn new(
        kind: ControllerKind,
        ric: RicConfig,
        fmrlc: FmrlcConfig,
        cascade: CascadeSettings,
        period_s: f64,
    ) -> Self {
        let models = fmrlc
            .gains
            .map(|g| ReferenceModel::new(g.omega_m_rad_s, g.zeta_m, period_s));
        Self {
            kind,
            ric,
            fmrlc,
            cascade,
            period_s,
            models,
        }
    }

    /// A fresh state for this controller.
    pub fn initial_state(&self) -> ControllerState {
        match self.kind {
            ControllerKind::Ric => ControllerState::Ric([RicChannelState::default(); 8]),
            ControllerKind::Fmrlc | ControllerKind::Dflc => {
                ControllerState::Fuzzy(Box::new(std::array::from_fn(|c| {
                    FmrlcChannelState::new(&self.fmrlc.gains[c])
                })))
            }
        }
    }

    /// One controller step: the desired trajectory, the measured state, the saturation of the
    /// last step, to thrust, moments and joint torques.
    pub fn step(
        &self,
        state: &mut ControllerState,
        setpoint: &Setpoint,
        q: &Q,
        dq: &Q,
        saturation: SaturationFeedback,
    ) -> ControlOutput {
        let dt = self.period_s;
        let sp = &setpoint.q6;
        let mut out = ControlOutput::default();
        let mut compensation = [0.0; 8];
        let mut law = |state: &mut ControllerState, c: usize, r: f64, dr: f64, sat: bool| -> f64 {
            let (y, dy) = (q[c], dq[c]);
            match state {
                ControllerState::Ric(s) => {
                    let u = s[c].update(&self.ric.gains[c], (r, dr), (y, dy), dt, sat, is_angle(c));
                    compensation[c] = s[c].u_k;
                    u
                }
                ControllerState::Fuzzy(s) => {
                    let mut g = self.fmrlc.gains[c];
                    if self.kind == ControllerKind::Dflc {
                        g.g_p = 0.0;
                    }
                    let u = s[c].update(&g, &self.models[c], r, y, dt, is_angle(c));
                    compensation[c] = s[c].p;
                    u
                }
            }
        };
        // X and Y through the attitude (eqs. 49-50, applied to the outputs).
        let u_x = law(state, idx::X, sp[0].pos, sp[0].vel, saturation.tilt);
        let u_y = law(state, idx::Y, sp[1].pos, sp[1].vel, saturation.tilt);
        let (s_psi, c_psi) = math::sin_cos(q[idx::PSI]);
        let theta_raw = u_x * c_psi + u_y * s_psi;
        let phi_raw = u_x * s_psi - u_y * c_psi;
        let lim = self.cascade.max_tilt_rad;
        let theta_d = theta_raw.clamp(-lim, lim);
        let phi_d = phi_raw.clamp(-lim, lim);
        out.tilt_limited = theta_d != theta_raw || phi_d != phi_raw;
        out.attitude_desired_rad = [phi_d, theta_d];
        let u_phi = law(state, idx::PHI, phi_d, 0.0, saturation.rotors);
        let u_theta = law(state, idx::THETA, theta_d, 0.0, saturation.rotors);
        let u_psi = law(state, idx::PSI, sp[3].pos, sp[3].vel, saturation.rotors);
        let u_z = law(state, idx::Z, sp[2].pos, sp[2].vel, saturation.rotors);
        let tm1 = law(
            state,
            idx::THETA1,
            sp[4].pos,
            sp[4].vel,
            saturation.joints[0],
        );
        let tm2 = law(
            state,
            idx::THETA2,
            sp[5].pos,
            sp[5].vel,
            saturation.joints[1],
        );
        out.channel_u = [u_x, u_y, u_z, u_phi, u_theta, u_psi, tm1, tm2];
        out.compensation = compensation;
        let weight = self.cascade.nominal_mass_kg * self.cascade.gravity_m_s2;
        let tilt_cos = (math::cos(q[idx::PHI]) * math::cos(q[idx::THETA])).max(0.5);
        out.thrust_n = (u_z + weight) / tilt_cos;
        out.moments_nm = [u_phi, u_theta, u_psi];
        out.joint_torques_nm = [tm1, tm2];
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fuzzify_partitions_unity() {
        for i in -120..=120 {
            let x = i as f64 / 100.0;
            let m = fuzzify(x);
            assert!((m[0].1 + m[1].1 - 1.0).abs() < 1e-12);
            assert!(m[1].0 <= 10);
        }
        assert_eq!(fuzzify(0.0)[0], (5, 1.0));
    }

    #[test]
    fn initial_rule_base_is_antisymmetric() {
        let r = initial_rule_base(2.0);
        assert_eq!(r[5][5], 0.0);
        assert_eq!(r[6][5], 0.2);
        assert_eq!(r[10][10], 2.0);
        for a in 0..11 {
            for b in 0..11 {
                assert_eq!(r[a][b], -r[10 - a][10 - b]);
            }
        }
    }

    #[test]
    fn reference_model_has_unit_dc_gain() {
        let m = ReferenceModel::new(3.0, 1.0, 0.01);
        let mut x = [0.0, 0.0];
        for _ in 0..2000 {
            x = m.step(x, 1.0);
        }
        assert!((x[0] - 1.0).abs() < 1e-9 && x[1].abs() < 1e-9);
    }
}
