//! Quintic polynomial trajectories (the paper's section 6; `docs/control.md`): per coordinate,
//! between waypoints, with general boundary positions, rates and accelerations, and the
//! rest-to-rest special case `x(t) = x_s + (x_e - x_s)(10 s^3 - 15 s^4 + 6 s^5)`, `s = t/T`.

use crate::frames::wrap_angle;

/// Position, rate and acceleration of one coordinate at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Sample {
    /// Value (m or rad).
    pub pos: f64,
    /// Rate (m/s or rad/s).
    pub vel: f64,
    /// Acceleration (m/s^2 or rad/s^2).
    pub acc: f64,
}

/// Boundary conditions of one end of a quintic.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Boundary {
    /// Value.
    pub pos: f64,
    /// Rate.
    pub vel: f64,
    /// Acceleration.
    pub acc: f64,
}

impl Boundary {
    /// At rest at `pos`.
    pub fn rest(pos: f64) -> Self {
        Self {
            pos,
            vel: 0.0,
            acc: 0.0,
        }
    }
}

/// `x(t) = sum a_i t^i`, i = 0..5, on `[0, duration_s]`; held at the ends outside.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quintic {
    /// Coefficients a0..a5.
    pub coefficients: [f64; 6],
    /// T, s.
    pub duration_s: f64,
}

impl Quintic {
    /// The quintic meeting `start` at t = 0 and `end` at t = `duration_s` (> 0).
    pub fn new(start: Boundary, end: Boundary, duration_s: f64) -> Self {
        let t = duration_s;
        let (x0, v0, a0) = (start.pos, start.vel, start.acc);
        let (x1, v1, a1) = (end.pos, end.vel, end.acc);
        let t2 = t * t;
        let t3 = t2 * t;
        let t4 = t3 * t;
        let t5 = t4 * t;
        // Standard closed form of the 6x6 boundary-value system.
        let c3 =
            (20.0 * (x1 - x0) - (8.0 * v1 + 12.0 * v0) * t - (3.0 * a0 - a1) * t2) / (2.0 * t3);
        let c4 = (30.0 * (x0 - x1) + (14.0 * v1 + 16.0 * v0) * t + (3.0 * a0 - 2.0 * a1) * t2)
            / (2.0 * t4);
        let c5 = (12.0 * (x1 - x0) - (6.0 * v1 + 6.0 * v0) * t - (a0 - a1) * t2) / (2.0 * t5);
        Self {
            coefficients: [x0, v0, a0 / 2.0, c3, c4, c5],
            duration_s,
        }
    }

    /// Rest to rest from `from` to `to` in `duration_s`.
    pub fn rest_to_rest(from: f64, to: f64, duration_s: f64) -> Self {
        Self::new(Boundary::rest(from), Boundary::rest(to), duration_s)
    }

    /// Rest to rest for an angle, the shorter way round: the end is `from` plus the wrapped
    /// difference, so the result may leave (-pi, pi].
    pub fn rest_to_rest_angle(from_rad: f64, to_rad: f64, duration_s: f64) -> Self {
        Self::rest_to_rest(
            from_rad,
            from_rad + wrap_angle(to_rad - from_rad),
            duration_s,
        )
    }

    /// The sample at `t_s` after the start; before the start and after the end the
    /// boundary sample holds (for rest-to-rest segments: at rest).
    #[inline]
    pub fn sample(&self, t_s: f64) -> Sample {
        let c = &self.coefficients;
        let t = t_s.clamp(0.0, self.duration_s);
        let pos = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
        let vel = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
        let acc = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
        Sample { pos, vel, acc }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rest_to_rest_matches_the_normalized_polynomial() {
        let q = Quintic::rest_to_rest(1.0, 3.0, 4.0);
        for i in 0..=40 {
            let t = i as f64 * 0.1;
            let s = t / 4.0;
            let s3 = s * s * s;
            let want = 1.0 + 2.0 * (10.0 * s3 - 15.0 * s3 * s + 6.0 * s3 * s * s);
            assert!((q.sample(t).pos - want).abs() < 1e-13);
        }
    }
}
