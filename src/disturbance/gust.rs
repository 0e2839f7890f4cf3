//! Discrete gusts of the "1 - cosine" shape (MIL-F-8785C, MIL-HDBK-1797): a gust that starts
//! at `start_s`, rises smoothly to its peak velocity at half its duration and falls back to
//! zero at the end, `v(t) = v_peak / 2 (1 - cos(2 pi (t - start) / duration))`.

use crate::input::InputError;
use crate::math;

/// One gust: when, how long, how strong.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gust {
    /// When it starts, s.
    pub start_s: f64,
    /// How long it lasts, s (> 0).
    pub duration_s: f64,
    /// Its peak air velocity in {E}, m/s (reached at half the duration).
    pub peak_m_s: [f64; 3],
}

impl Gust {
    /// The gust's air velocity at `t_s` in {E}, m/s (zero outside its window).
    pub fn velocity_m_s(&self, t_s: f64) -> [f64; 3] {
        let tau = t_s - self.start_s;
        if !(tau >= 0.0 && tau <= self.duration_s) {
            return [0.0; 3];
        }
        let shape = 0.5 * (1.0 - math::cos(2.0 * std::f64::consts::PI * tau / self.duration_s));
        self.peak_m_s.map(|v| v * shape)
    }

    /// What is wrong with the gust, if anything.
    pub fn check(&self) -> Result<(), InputError> {
        if !(self.start_s.is_finite() && self.start_s >= 0.0) {
            return Err(InputError::field(
                "start_s",
                format!("must be a time >= 0 s, got {}", self.start_s),
            ));
        }
        if !(self.duration_s.is_finite() && self.duration_s > 0.0 && self.duration_s <= 600.0) {
            return Err(InputError::field(
                "duration_s",
                format!("must be in (0, 600] s, got {}", self.duration_s),
            ));
        }
        if let Some(v) = self
            .peak_m_s
            .iter()
            .find(|v| !(v.is_finite() && v.abs() <= 60.0))
        {
            return Err(InputError::field(
                "peak_m_s",
                format!("each component must be in [-60, 60] m/s, got {v}"),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peak_at_half_duration_and_zero_outside() {
        let g = Gust {
            start_s: 10.0,
            duration_s: 2.0,
            peak_m_s: [4.0, -2.0, 1.0],
        };
        assert_eq!(g.velocity_m_s(9.999), [0.0; 3]);
        assert_eq!(g.velocity_m_s(12.001), [0.0; 3]);
        let peak = g.velocity_m_s(11.0);
        assert!((peak[0] - 4.0).abs() < 1e-12 && (peak[1] + 2.0).abs() < 1e-12);
        // Sampled finely: the largest value is the peak, at the middle; ends at zero.
        let (mut best, mut at) = (0.0, 0.0);
        for k in 0..=2000 {
            let t = 10.0 + k as f64 * 1e-3;
            let v = g.velocity_m_s(t)[0];
            if v > best {
                (best, at) = (v, t);
            }
        }
        assert!((best - 4.0).abs() < 1e-9 && (at - 11.0).abs() < 1e-9);
        assert!(g.velocity_m_s(10.0)[0].abs() < 1e-15 && g.velocity_m_s(12.0)[0].abs() < 1e-12);
        // Its mean over the window is half the peak.
        let mean = (0..2000)
            .map(|k| g.velocity_m_s(10.0 + (k as f64 + 0.5) * 1e-3)[0])
            .sum::<f64>()
            / 2000.0;
        assert!((mean - 2.0).abs() < 1e-6);
    }

    #[test]
    fn bad_gusts_are_refused() {
        let ok = Gust {
            start_s: 1.0,
            duration_s: 1.0,
            peak_m_s: [1.0, 0.0, 0.0],
        };
        assert!(ok.check().is_ok());
        assert_eq!(
            Gust {
                duration_s: 0.0,
                ..ok
            }
            .check()
            .unwrap_err()
            .field_path(),
            "duration_s"
        );
        assert_eq!(
            Gust {
                start_s: f64::NAN,
                ..ok
            }
            .check()
            .unwrap_err()
            .field_path(),
            "start_s"
        );
        assert_eq!(
            Gust {
                peak_m_s: [100.0, 0.0, 0.0],
                ..ok
            }
            .check()
            .unwrap_err()
            .field_path(),
            "peak_m_s"
        );
    }
}
