//! Fuzzy model reference learning control (FMRLC, Layne and Passino) and the direct fuzzy
//! controller (the same with learning off) as channel laws of the shared cascade: the fuzzy
//! sets, the rule base, the reference model, one channel's update, and [`Fuzzy`], the law.

use super::{
    CHANNELS, ControlInput, ControlLaw, ControlOutput, ControlStep, ControllerState, cascade,
    cascade_channels_of, is_angle,
};
use crate::frames::wrap_angle;
use crate::math;
use serde::{Deserialize, Serialize};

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

/// The fuzzy laws' state: one [`FmrlcChannelState`] per channel.
#[derive(Clone, Debug, PartialEq)]
pub struct FuzzyState {
    /// Per channel, in `CHANNELS` order.
    pub channels: [FmrlcChannelState; 8],
}

impl FuzzyState {
    /// Fresh channels for these gains.
    pub fn new(gains: &FmrlcConfig) -> Self {
        Self {
            channels: std::array::from_fn(|c| FmrlcChannelState::new(&gains.gains[c])),
        }
    }
}

/// FMRLC (with `learning`) or the direct fuzzy controller (without: `g_p` taken as 0) as a
/// law: the shared cascade with a fuzzy update on every channel.
#[derive(Clone, Copy, Debug)]
pub struct Fuzzy<'a> {
    /// The gains.
    pub gains: &'a FmrlcConfig,
    /// The channels' discretized reference models.
    pub models: &'a [ReferenceModel; 8],
    /// Whether the rule bases learn (FMRLC) or stay as they are (the direct fuzzy controller).
    pub learning: bool,
}

impl ControlLaw for Fuzzy<'_> {
    fn name(&self) -> &str {
        if self.learning { "fmrlc" } else { "dflc" }
    }

    fn initial_state(&self) -> ControllerState {
        ControllerState::new(FuzzyState::new(self.gains))
    }

    fn step(&self, state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        let s = state.get_or_reset(|| FuzzyState::new(self.gains));
        let (q, dt) = (input.q, input.period_s);
        cascade(input, |c, r, _dr, _sat| {
            let mut g = self.gains.gains[c];
            if !self.learning {
                g.g_p = 0.0;
            }
            let ch = &mut s.channels[c];
            let u = ch.update(&g, &self.models[c], r, q[c], dt, is_angle(c));
            (u, ch.p)
        })
    }

    /// Every rule of each channel's base shifted by the difference (within `+-g_u`).
    fn take_over(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
        previous: &ControlOutput,
    ) {
        let mut probe = state.clone();
        let out = self.step(&mut probe, input);
        let previous = cascade_channels_of(previous, input.q, input.cascade);
        let s = state.get_or_reset(|| FuzzyState::new(self.gains));
        for c in 0..CHANNELS.len() {
            let g_u = self.gains.gains[c].g_u;
            let mismatch = previous[c] - out.channel_u[c];
            for row in s.channels[c].rules.iter_mut() {
                for v in row.iter_mut() {
                    *v = (*v + mismatch).clamp(-g_u, g_u);
                }
            }
        }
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
