//! Robustness sweeps: many runs of one scenario with some of its fields varied (payload mass,
//! wind, turbulence, noise, delay, a rotor's effectiveness, the gains' scale, the plant's mass
//! and inertia), each with several controllers and turbulence/noise seeds, and what they say
//! together: success rates and error distributions per controller against each varied field.
//!
//! A [`Sweep`] (checked from a spec file in [`spec`], or built by the app) is plain data: its
//! runs are numbered, and run `i`'s settings are a function of `i` alone ([`Sweep::run_spec`]):
//! grid points (row-major over the grid axes), then Monte Carlo samples (drawn up front from
//! the spec's seed, one random stream per axis), then seeds, then controllers. So any subset
//! of the runs (a shard, a worker's share, a time-sliced chunk in the browser) gives the same
//! rows, and the outputs do not depend on how the runs were spread.
//!
//! - [`variable`]: the fields that can be varied, their ranges, how they enter a scenario.
//! - [`spec`]: the TOML spec, checked completely (file, line and field in every error).
//! - [`execute`]: one run to its row ([`RunRow`]), whole or in slices of plant steps.
//! - [`rows`]: `runs.csv` (deterministic) and `timing.csv` (wall-clock, the one file that is
//!   not), written and read back (merging shards).
//! - [`summary`]: per controller and axis value: success rate, error median, 90th percentile,
//!   maximum; a two-axis grid's cells; as JSON and Markdown.
//! - [`batch`] (native): the parallel executor (rayon), the output folder, shards and merge.

#[cfg(not(target_arch = "wasm32"))]
pub mod batch;
pub mod execute;
pub mod live;
pub mod rows;
pub mod spec;
pub mod summary;
pub mod variable;

pub use execute::{Outcome, RunInProgress, RunRow, RunTiming, execute};
pub use spec::{AxisFile, SweepFile};
pub use summary::Summary;
pub use variable::Variable;

use crate::control::ControllerKind;
use crate::input::InputError;
use crate::scenario::{Scenario, ScenarioFile};

/// How an axis's values are given.
#[derive(Clone, Debug, PartialEq)]
pub enum AxisValues {
    /// A list of values (a grid axis).
    Grid(Vec<f64>),
    /// A distribution, one draw per Monte Carlo sample.
    Random {
        /// What is drawn.
        distribution: Distribution,
        /// The draws, one per sample (from the spec's seed and this axis's stream).
        draws: Vec<f64>,
        /// The summary's bins: equal widths over [lowest, highest] draw.
        bins: usize,
    },
}

/// A Monte Carlo axis's distribution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Uniform in [low, high).
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Normal, truncated to [low, high] by drawing again.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        std_dev: f64,
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
}

/// One varied field.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The field.
    pub variable: Variable,
    /// Its values.
    pub values: AxisValues,
}

impl Axis {
    /// The summary's points: a grid axis's values, or a random axis's bin centres.
    pub fn points(&self) -> Vec<f64> {
        match &self.values {
            AxisValues::Grid(v) => v.clone(),
            AxisValues::Random { bins, .. } => {
                let (lo, hi) = self.draw_range();
                let w = (hi - lo) / *bins as f64;
                (0..*bins).map(|b| lo + w * (b as f64 + 0.5)).collect()
            }
        }
    }

    fn draw_range(&self) -> (f64, f64) {
        match &self.values {
            AxisValues::Grid(v) => (
                v.iter().copied().fold(f64::INFINITY, f64::min),
                v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ),
            AxisValues::Random { draws, .. } => (
                draws.iter().copied().fold(f64::INFINITY, f64::min),
                draws.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ),
        }
    }

    /// The summary point a run's value belongs to: its grid value's index, or its bin.
    pub fn point_of(&self, value: f64) -> usize {
        match &self.values {
            AxisValues::Grid(v) => v.iter().position(|&x| x == value).unwrap_or(0),
            AxisValues::Random { bins, .. } => {
                let (lo, hi) = self.draw_range();
                if !(hi > lo) {
                    return 0;
                }
                let b = ((value - lo) / (hi - lo) * *bins as f64).floor();
                (b.max(0.0) as usize).min(bins - 1)
            }
        }
    }

    /// A Monte Carlo axis's bin `p` as [low, high) (the last bin includes its high end).
    pub fn bin_bounds(&self, p: usize) -> Option<[f64; 2]> {
        match &self.values {
            AxisValues::Grid(_) => None,
            AxisValues::Random { bins, .. } => {
                let (lo, hi) = self.draw_range();
                let w = (hi - lo) / *bins as f64;
                Some([lo + w * p as f64, lo + w * (p + 1) as f64])
            }
        }
    }

    /// Whether the axis is a grid axis.
    pub fn is_grid(&self) -> bool {
        matches!(self.values, AxisValues::Grid(_))
    }
}

/// When a run counts as a success.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SuccessRule {
    /// Besides completing (no crash, no divergence): the hold-phase end-effector error stays
    /// under this, m.
    pub hold_ee_error_max_m: Option<f64>,
}

/// A checked sweep: everything its runs need.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// A title.
    pub name: String,
    /// The scenario every run starts from (with the spec's duration, if it gives one).
    pub base: ScenarioFile,
    /// The controllers, in order.
    pub controllers: Vec<ControllerKind>,
    /// The varied fields, in the spec's order.
    pub axes: Vec<Axis>,
    /// Seeds per setting.
    pub seeds: u32,
    /// The first seed (run seeds are `seed + k`, k = 0..seeds) and the Monte Carlo draws' seed.
    pub seed: u64,
    /// Monte Carlo samples (1 without a random axis).
    pub samples: u32,
    /// When a run is a success.
    pub success: SuccessRule,
}

/// One run's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSpec {
    /// The run's number in the sweep.
    pub index: u64,
    /// The controller.
    pub controller: ControllerKind,
    /// The turbulence and noise seed.
    pub seed: u64,
    /// The Monte Carlo sample (0 without a random axis).
    pub sample: u32,
    /// Each axis's value, in the axes' order.
    pub values: Vec<f64>,
}

/// A share of the runs: every `count`-th run starting at `index` (0-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which share, 0 to count - 1.
    pub index: u64,
    /// How many shares.
    pub count: u64,
}

impl Shard {
    /// `K/N` with 0 <= K < N.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let bad = || {
            format!(
                "--shard: expected K/N with 0 <= K < N (for example 0/4; K is 0-based, as \
                 SLURM_ARRAY_TASK_ID and JOB_COMPLETION_INDEX are), got `{text}`"
            )
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let index: u64 = k.trim().parse().map_err(|_| bad())?;
        let count: u64 = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Whether run `i` is in this share.
    pub fn contains(&self, i: u64) -> bool {
        i % self.count == self.index
    }
}

impl Sweep {
    /// Grid points (the product of the grid axes' lengths; 1 without grid axes).
    pub fn grid_points(&self) -> u64 {
        self.axes
            .iter()
            .map(|a| match &a.values {
                AxisValues::Grid(v) => v.len() as u64,
                AxisValues::Random { .. } => 1,
            })
            .product()
    }

    /// Settings (grid points times samples): the distinct scenarios before seeds and
    /// controllers.
    pub fn settings(&self) -> u64 {
        self.grid_points() * u64::from(self.samples)
    }

    /// Runs in the sweep.
    pub fn total_runs(&self) -> u64 {
        self.settings() * u64::from(self.seeds) * self.controllers.len() as u64
    }

    /// The runs of a shard (all without one), in order.
    pub fn run_indices(&self, shard: Option<Shard>) -> Vec<u64> {
        (0..self.total_runs())
            .filter(|&i| shard.is_none_or(|s| s.contains(i)))
            .collect()
    }

    /// Run `index`'s settings: controllers vary fastest, then seeds, then samples, then the
    /// grid (its last axis fastest).
    pub fn run_spec(&self, index: u64) -> RunSpec {
        let nc = self.controllers.len().max(1) as u64;
        let mut i = index;
        let controller = self.controllers[(i % nc) as usize];
        i /= nc;
        let seed_index = i % u64::from(self.seeds.max(1));
        i /= u64::from(self.seeds.max(1));
        let sample = (i % u64::from(self.samples.max(1))) as u32;
        let mut grid = i / u64::from(self.samples.max(1));
        let mut values = vec![0.0; self.axes.len()];
        for (a, axis) in self.axes.iter().enumerate().rev() {
            values[a] = match &axis.values {
                AxisValues::Grid(v) => {
                    let n = v.len() as u64;
                    let x = v[(grid % n) as usize];
                    grid /= n;
                    x
                }
                AxisValues::Random { draws, .. } => draws[sample as usize],
            };
        }
        RunSpec {
            index,
            controller,
            seed: self.seed.wrapping_add(seed_index),
            sample,
            values,
        }
    }

    /// The scenario file of a run: the base with the run's values and seed written in.
    pub fn file_of(&self, run: &RunSpec) -> ScenarioFile {
        let mut file = self.base.clone();
        for (axis, &v) in self.axes.iter().zip(&run.values) {
            axis.variable.apply_to_file(&mut file, v);
        }
        if let Some(d) = &mut file.disturbances {
            if let Some(w) = &mut d.wind {
                w.seed = run.seed;
            }
            if let Some(n) = &mut d.noise {
                n.seed = run.seed;
            }
        }
        file.controller = run.controller.name().to_owned();
        file
    }

    /// The checked scenario of a run (gain scales applied).
    pub fn scenario_of(&self, run: &RunSpec) -> Result<Scenario, InputError> {
        let mut scenario = Scenario::check(self.file_of(run))?;
        for (axis, &v) in self.axes.iter().zip(&run.values) {
            axis.variable
                .apply_to_scenario(&mut scenario, run.controller, v);
        }
        Ok(scenario)
    }

    /// Whether any run meets turbulence or noise (else every seed flies the same run).
    pub fn has_randomness(&self) -> bool {
        let base_random = self.base.disturbances.as_ref().is_some_and(|d| {
            d.noise.is_some()
                || d.wind.as_ref().is_some_and(|w| {
                    w.wind20_m_s.is_some_and(|v| v > 0.0)
                        || w.turbulence.as_deref().is_some_and(|t| t != "none")
                })
        });
        base_random
            || self.axes.iter().any(|a| match &a.values {
                AxisValues::Grid(v) => v.iter().any(|&x| a.variable.is_random(x)),
                AxisValues::Random { draws, .. } => draws.iter().any(|&x| a.variable.is_random(x)),
            })
    }
}
