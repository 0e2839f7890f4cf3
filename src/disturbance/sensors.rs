//! What the controller sees (docs/model.md, "Sensor noise and delay"): the true state, delayed by a
//! whole number of plant steps, plus a constant bias and white Gaussian noise per measured
//! quantity, drawn once per controller step (the sensor's sample). The plant's state stays
//! true; only the controller's input changes.
//!
//! The quantities and their random streams ([`crate::random::Stream::SensorNoise`]):
//! 0 position (X, Y, Z), 1 attitude (phi, theta, psi), 2 linear velocity, 3 Euler angle rates,
//! 4 joint angles, 5 joint rates; within a quantity the components draw in order.
//!
//! The `mocap` preset is RotorPy's motion capture (`rotorpy/sensors/external_mocap.py`: noise
//! densities 5e-4 m/sqrt(Hz), 5e-3 m/s/sqrt(Hz), 5e-4 rad/sqrt(Hz), 5e-4 rad/s/sqrt(Hz), times
//! `sqrt(rate / 2)`) at the controller's 100 Hz: 3.54 mm, 3.54 cm/s, 3.54 mrad (0.2 deg),
//! 3.54 mrad/s; the joints as 12-bit encoders (a step of 2 pi / 4096, standard deviation
//! step / sqrt(12) = 0.44 mrad) with the body rates' 3.54 mrad/s on their rates.

use crate::kinematics::Q;
use crate::random::{Rng, Stream};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Standard deviations of the noise on each measured quantity (0: none).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseLevels {
    /// Position, m.
    pub position_m: f64,
    /// Roll, pitch, yaw, rad.
    pub attitude_rad: f64,
    /// Linear velocity, m/s.
    pub velocity_m_s: f64,
    /// Roll, pitch and yaw rates, rad/s.
    pub angular_rate_rad_s: f64,
    /// Joint angles, rad.
    pub joint_rad: f64,
    /// Joint rates, rad/s.
    pub joint_rate_rad_s: f64,
}

/// `sqrt(100 Hz / 2)`: RotorPy's density-to-standard-deviation factor at 100 Hz.
const MOCAP_RATE_SCALE: f64 = 7.071_067_811_865_476;

impl NoiseLevels {
    /// No noise.
    pub const NONE: NoiseLevels = NoiseLevels {
        position_m: 0.0,
        attitude_rad: 0.0,
        velocity_m_s: 0.0,
        angular_rate_rad_s: 0.0,
        joint_rad: 0.0,
        joint_rate_rad_s: 0.0,
    };

    /// RotorPy's motion capture at 100 Hz, 12-bit joint encoders (module documentation).
    pub const MOCAP: NoiseLevels = NoiseLevels {
        position_m: 5e-4 * MOCAP_RATE_SCALE,
        attitude_rad: 5e-4 * MOCAP_RATE_SCALE,
        velocity_m_s: 5e-3 * MOCAP_RATE_SCALE,
        angular_rate_rad_s: 5e-4 * MOCAP_RATE_SCALE,
        joint_rad: std::f64::consts::TAU / 4096.0 / 3.464_101_615_137_754_6, // / sqrt(12)
        joint_rate_rad_s: 5e-4 * MOCAP_RATE_SCALE,
    };

    /// By preset name: `none`, `mocap`.
    pub fn preset(name: &str) -> Option<Self> {
        match name {
            "none" => Some(Self::NONE),
            "mocap" => Some(Self::MOCAP),
            _ => None,
        }
    }

    /// Every level times `k`.
    pub fn scaled(self, k: f64) -> Self {
        Self {
            position_m: self.position_m * k,
            attitude_rad: self.attitude_rad * k,
            velocity_m_s: self.velocity_m_s * k,
            angular_rate_rad_s: self.angular_rate_rad_s * k,
            joint_rad: self.joint_rad * k,
            joint_rate_rad_s: self.joint_rate_rad_s * k,
        }
    }

    /// The levels as (name, value, largest allowed) for checks and reports.
    pub fn fields(&self) -> [(&'static str, f64, f64); 6] {
        [
            ("position_m", self.position_m, 1.0),
            ("attitude_rad", self.attitude_rad, 0.5),
            ("velocity_m_s", self.velocity_m_s, 10.0),
            ("angular_rate_rad_s", self.angular_rate_rad_s, 10.0),
            ("joint_rad", self.joint_rad, 0.5),
            ("joint_rate_rad_s", self.joint_rate_rad_s, 10.0),
        ]
    }

    /// Standard deviation per coordinate of `q` and of `dq`.
    fn per_coordinate(&self) -> ([f64; 8], [f64; 8]) {
        let (p, a, j) = (self.position_m, self.attitude_rad, self.joint_rad);
        let (v, w, jr) = (
            self.velocity_m_s,
            self.angular_rate_rad_s,
            self.joint_rate_rad_s,
        );
        ([p, p, p, a, a, a, j, j], [v, v, v, w, w, w, jr, jr])
    }
}

/// Constant offsets added to what the controller sees.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Biases {
    /// On X, Y, Z, m.
    pub position_m: [f64; 3],
    /// On phi, theta, psi, rad.
    pub attitude_rad: [f64; 3],
    /// On the joint angles, rad.
    pub joint_rad: [f64; 2],
}

impl Biases {
    fn on_q(&self) -> [f64; 8] {
        let (p, a, j) = (self.position_m, self.attitude_rad, self.joint_rad);
        [p[0], p[1], p[2], a[0], a[1], a[2], j[0], j[1]]
    }
}

/// The sensor model (a system: no state).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sensors {
    /// Noise standard deviations.
    pub noise: NoiseLevels,
    /// Constant biases.
    pub bias: Biases,
    /// The measurement delay in plant steps.
    pub delay_steps: usize,
    /// The plant step, s (for reporting the delay).
    pub plant_dt_s: f64,
    /// The noise's seed.
    pub seed: u64,
    #[serde(skip)]
    std_q: [f64; 8],
    #[serde(skip)]
    std_dq: [f64; 8],
    #[serde(skip)]
    bias_q: [f64; 8],
}

/// The sensors' evolving part: the true states of the last `delay_steps + 1` plant steps, the
/// noise streams and the last measurement.
#[derive(Clone, Debug, PartialEq)]
pub struct SensorState {
    history: VecDeque<(Q, Q)>,
    streams: [Rng; 6],
    /// The last measurement the controller saw: `(q, dq)`.
    pub last: (Q, Q),
}

impl SensorState {
    /// The bytes its delay line holds on the heap.
    pub fn heap_bytes(&self) -> usize {
        self.history.len() * std::mem::size_of::<(Q, Q)>()
    }
}

impl Sensors {
    /// The model: noise, bias, a delay of `delay_steps` plant steps of `plant_dt_s`, the noise
    /// from `seed`.
    pub fn new(
        noise: NoiseLevels,
        bias: Biases,
        delay_steps: usize,
        plant_dt_s: f64,
        seed: u64,
    ) -> Self {
        let (std_q, std_dq) = noise.per_coordinate();
        Self {
            noise,
            bias,
            delay_steps,
            plant_dt_s,
            seed,
            std_q,
            std_dq,
            bias_q: bias.on_q(),
        }
    }

    /// The delay, s.
    pub fn delay_s(&self) -> f64 {
        self.delay_steps as f64 * self.plant_dt_s
    }

    /// The state at the start of a run whose true state is `(q, dq)` (before it, the vehicle
    /// is taken to have been there).
    pub fn start(&self, q: &Q, dq: &Q) -> SensorState {
        let mut history = VecDeque::with_capacity(self.delay_steps + 1);
        history.push_back((*q, *dq));
        SensorState {
            history,
            streams: std::array::from_fn(|i| {
                Rng::new(self.seed, Stream::SensorNoise { quantity: i as u8 })
            }),
            last: (*q, *dq),
        }
    }

    /// Remember the true state after a plant step.
    pub fn record(&self, s: &mut SensorState, q: &Q, dq: &Q) {
        while s.history.len() > self.delay_steps {
            s.history.pop_front();
        }
        s.history.push_back((*q, *dq));
    }

    /// What the controller sees now: the true state `delay_steps` plant steps ago (the
    /// oldest remembered one early in the run), plus bias and fresh noise.
    pub fn measure(&self, s: &mut SensorState) -> (Q, Q) {
        let (mut q, mut dq) = *s.history.front().expect("the history is never empty");
        for i in 0..8 {
            q[i] += self.bias_q[i];
        }
        // Quantity k covers coordinates 3k' .. : position 0-2, attitude 3-5, joints 6-7.
        let groups: [(usize, std::ops::Range<usize>); 3] = [(0, 0..3), (1, 3..6), (4, 6..8)];
        for (stream, range) in groups {
            for i in range {
                if self.std_q[i] > 0.0 {
                    q[i] += self.std_q[i] * s.streams[stream].standard_normal();
                }
            }
        }
        let groups: [(usize, std::ops::Range<usize>); 3] = [(2, 0..3), (3, 3..6), (5, 6..8)];
        for (stream, range) in groups {
            for i in range {
                if self.std_dq[i] > 0.0 {
                    dq[i] += self.std_dq[i] * s.streams[stream].standard_normal();
                }
            }
        }
        s.last = (q, dq);
        (q, dq)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_delay_is_whole_steps_and_the_start_fills_it() {
        let sensors = Sensors::new(NoiseLevels::NONE, Biases::default(), 3, 0.001, 1);
        let q = |x: f64| {
            let mut q = [0.0; 8];
            q[0] = x;
            q
        };
        let mut s = sensors.start(&q(0.0), &[0.0; 8]);
        assert_eq!(sensors.measure(&mut s).0[0], 0.0);
        for k in 1..=10 {
            sensors.record(&mut s, &q(k as f64), &[0.0; 8]);
            let seen = sensors.measure(&mut s).0[0];
            assert_eq!(seen, (k as f64 - 3.0).max(0.0), "step {k}");
        }
    }

    #[test]
    fn the_mocap_preset_is_rotorpys_at_100_hz() {
        let m = NoiseLevels::MOCAP;
        assert!((m.position_m - 3.5355e-3).abs() < 1e-6);
        assert!((m.attitude_rad.to_degrees() - 0.2026).abs() < 1e-3);
        let encoder_step = 2.0 * std::f64::consts::PI / 4096.0;
        assert!((m.joint_rad - encoder_step / 12f64.sqrt()).abs() < 1e-18);
    }
}
