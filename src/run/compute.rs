//! Controller compute time per step, accumulated online: count, mean and a 99th percentile
//! from a fixed logarithmic histogram (bins 1% wide from 1 ns to about 20 s), so the memory
//! does not grow with the run. Wall-clock times are not deterministic and never enter the CSV.

use crate::math;

/// Histogram bins: `BIN_RATIO^i` ns is bin `i`'s lower edge.
const BINS: usize = 2400;
const BIN_RATIO: f64 = 1.01;
/// `ln(BIN_RATIO)` (`tests::the_bins_ratio_logarithm_is_libms`).
const LN_BIN_RATIO: f64 = 0.009950330853168092;

/// Online compute-time statistics.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ComputeStats {
    /// Steps timed.
    pub count: u64,
    /// Sum of the times, ns.
    pub sum_ns: f64,
    /// Counts per bin (empty until the first time).
    bins: Vec<u32>,
}

impl ComputeStats {
    /// Add one step's time, ns.
    pub fn add(&mut self, ns: f64) {
        if !(ns.is_finite() && ns >= 0.0) {
            return;
        }
        if self.bins.is_empty() {
            self.bins = vec![0; BINS];
        }
        let bin = if ns < 1.0 {
            0
        } else {
            ((math::ln(ns) / LN_BIN_RATIO) as usize).min(BINS - 1)
        };
        self.bins[bin] = self.bins[bin].saturating_add(1);
        self.count += 1;
        self.sum_ns += ns;
    }

    /// Mean time per step, ns (0 when nothing was timed).
    pub fn mean_ns(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.sum_ns / self.count as f64
        }
    }

    /// The `p`-quantile (0..1), ns: the geometric middle of the bin it falls in (within 0.5%),
    /// 0 when nothing was timed.
    pub fn quantile_ns(&self, p: f64) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let rank = ((self.count as f64 * p.clamp(0.0, 1.0)) as u64).min(self.count - 1);
        let mut seen = 0u64;
        for (i, &n) in self.bins.iter().enumerate() {
            seen += u64::from(n);
            if seen > rank {
                return math::pow(BIN_RATIO, i as f64 + 0.5);
            }
        }
        math::pow(BIN_RATIO, BINS as f64)
    }

    /// The memory the statistics hold, bytes (fixed once the first time is added).
    pub fn heap_bytes(&self) -> usize {
        self.bins.capacity() * std::mem::size_of::<u32>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bins_ratio_logarithm_is_libms() {
        assert_eq!(LN_BIN_RATIO.to_bits(), math::ln(BIN_RATIO).to_bits());
    }

    #[test]
    fn mean_and_quantile() {
        let mut c = ComputeStats::default();
        assert_eq!((c.mean_ns(), c.quantile_ns(0.99)), (0.0, 0.0));
        for i in 1..=1000 {
            c.add(f64::from(i));
        }
        c.add(f64::NAN);
        assert_eq!(c.count, 1000);
        assert!((c.mean_ns() - 500.5).abs() < 1e-9);
        let p99 = c.quantile_ns(0.99);
        assert!((p99 / 991.0 - 1.0).abs() < 0.011, "{p99}");
        let bytes = c.heap_bytes();
        for _ in 0..10_000 {
            c.add(250.0);
        }
        assert_eq!(c.heap_bytes(), bytes);
    }
}
