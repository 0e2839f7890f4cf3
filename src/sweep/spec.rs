//! The sweep spec (TOML), checked completely before anything runs: every field, every axis,
//! and every setting's scenario (each combination of axis values goes through the scenario's
//! own check). Errors name the file, the line and the field.
//!
//! ```toml
//! name = "payload mass x wind speed"
//! scenario = "../scenarios/paper.toml"   # relative to the spec; "paper" is the built-in one
//! controllers = ["ric", "fmrlc", "dflc"]
//! seeds = 5                # turbulence/noise seeds seed, seed + 1, ... per setting
//! seed = 1                 # the first seed, and the Monte Carlo draws' seed
//! duration_s = 100.0       # optional: the runs' length (default the scenario's)
//! samples = 200            # Monte Carlo samples (only with a distribution axis)
//!
//! [success]                # optional: besides completing (no crash, no divergence)
//! hold_ee_error_max_m = 0.1
//!
//! [[axes]]                 # a grid axis: values, or from/to/step
//! variable = "payload_kg"
//! from = 0.0
//! to = 0.4
//! step = 0.05
//!
//! [[axes]]
//! variable = "wind_speed_m_s"
//! values = [0.0, 2.0, 4.0]
//! heading_deg = 45.0       # where it blows towards (default 0: +X)
//! turbulence = true        # Dryden turbulence of the intensity this wind at 20 ft gives
//!
//! [[axes]]                 # a Monte Carlo axis
//! variable = "mass_scale"
//! distribution = "uniform" # or "normal" with mean, std_dev (and low/high truncation)
//! low = 0.9
//! high = 1.1
//! bins = 10                # the summary's bins (default 10)
//! ```

use super::variable::VARIABLE_NAMES;
use super::{Axis, AxisValues, Distribution, SuccessRule, Sweep, Variable};
use crate::control::ControllerKind;
use crate::input::{InputError, parse_toml};
use crate::random::{Rng, Stream};
use crate::scenario::{PAPER_SCENARIO, Scenario, ScenarioFile};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The most runs a sweep may have.
pub const MAX_RUNS: u64 = 10_000_000;
/// The most seeds per setting.
pub const MAX_SEEDS: u32 = 100_000;
/// The most Monte Carlo samples.
pub const MAX_SAMPLES: u32 = 1_000_000;
/// The most values on a grid axis.
pub const MAX_AXIS_VALUES: usize = 100_000;

/// `[[axes]]` as written.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisFile {
    /// The varied field (see [`VARIABLE_NAMES`]).
    pub variable: String,
    /// A grid axis's values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub values: Option<Vec<f64>>,
    /// A grid axis from `from` to `to` by `step` (both ends included).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub from: Option<f64>,
    /// See `from`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<f64>,
    /// See `from`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<f64>,
    /// A Monte Carlo axis: `uniform` or `normal`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distribution: Option<String>,
    /// Uniform: the lower bound; normal: the truncation's (default the variable's lowest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub low: Option<f64>,
    /// Uniform: the upper bound; normal: the truncation's (default the variable's highest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub high: Option<f64>,
    /// Normal: the mean.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mean: Option<f64>,
    /// Normal: the standard deviation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub std_dev: Option<f64>,
    /// A Monte Carlo axis's bins in the summary (default 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bins: Option<u32>,
    /// `wind_speed_m_s`: where it blows towards, degrees from +X towards +Y (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<f64>,
    /// `wind_speed_m_s`: Dryden turbulence of that wind (default false).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turbulence: Option<bool>,
    /// `rotor_effectiveness`: the rotor, 1 to 4.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotor: Option<u8>,
    /// `rotor_effectiveness`: from when, s (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start_s: Option<f64>,
}

/// `[success]` as written.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuccessFile {
    /// A run succeeds only if its hold-phase end-effector error stays under this, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hold_ee_error_max_m: Option<f64>,
}

fn one() -> u32 {
    1
}

fn one_u64() -> u64 {
    1
}

/// A sweep spec as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// A title.
    #[serde(default)]
    pub name: String,
    /// The base scenario: a file (relative to the spec) or `paper` (the built-in one).
    pub scenario: String,
    /// The controllers, by name: `ric`, `fmrlc`, `dflc`, `se3`, `pid` or a registered one.
    pub controllers: Vec<String>,
    /// Seeds per setting.
    #[serde(default = "one")]
    pub seeds: u32,
    /// The first seed.
    #[serde(default = "one_u64")]
    pub seed: u64,
    /// Monte Carlo samples (required with a distribution axis, refused without one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<u32>,
    /// The runs' length, s (default the scenario's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration_s: Option<f64>,
    /// When a run is a success.
    #[serde(default)]
    pub success: SuccessFile,
    /// The varied fields.
    #[serde(default)]
    pub axes: Vec<AxisFile>,
}

fn err(field: impl Into<String>, message: impl Into<String>) -> InputError {
    InputError::field(field.into(), message.into())
}

fn finite(field: &str, v: f64) -> Result<f64, InputError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(err(field, format!("must be a finite number, got {v}")))
    }
}

/// A value rounded to 12 decimals, so that `from + i * step` prints as written (0.15, not
/// 0.15000000000000002).
fn tidy(v: f64) -> f64 {
    let s = format!("{v:.12}");
    s.parse().unwrap_or(v)
}

/// Where the spec's scenario comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum ScenarioSource {
    /// The built-in paper scenario.
    Paper,
    /// A file, resolved against the spec's folder.
    File(PathBuf),
}

impl SweepFile {
    /// Parse a spec's text (`file` labels errors).
    pub fn parse(text: &str, file: Option<&Path>) -> Result<SweepFile, InputError> {
        parse_toml(text, file)
    }

    /// Where the base scenario is, relative to the spec at `spec_path`.
    pub fn scenario_source(&self, spec_path: Option<&Path>) -> ScenarioSource {
        if self.scenario == "paper" {
            return ScenarioSource::Paper;
        }
        let p = PathBuf::from(&self.scenario);
        match spec_path.and_then(Path::parent) {
            Some(dir) if p.is_relative() => ScenarioSource::File(dir.join(p)),
            _ => ScenarioSource::File(p),
        }
    }

    /// The spec as TOML (the manifest of an output folder keeps it).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Check the spec against its base scenario's file; the first problem.
    pub fn check(&self, base: &ScenarioFile) -> Result<Sweep, InputError> {
        let mut base = base.clone();
        if let Some(d) = self.duration_s {
            if !(d.is_finite() && d > 0.0 && d <= 86_400.0) {
                return Err(err(
                    "duration_s",
                    format!("must be in (0, 86400] s, got {d}"),
                ));
            }
            base.duration_s = d;
        }
        if self.controllers.is_empty() {
            return Err(err(
                "controllers",
                format!(
                    "name at least one controller (allowed: {})",
                    ControllerKind::names()
                ),
            ));
        }
        let mut controllers = Vec::new();
        for (i, c) in self.controllers.iter().enumerate() {
            let k = ControllerKind::parse(c).ok_or_else(|| {
                err(
                    format!("controllers[{i}]"),
                    format!(
                        "unknown controller `{c}` (allowed: {})",
                        ControllerKind::names()
                    ),
                )
            })?;
            if controllers.contains(&k) {
                return Err(err(
                    format!("controllers[{i}]"),
                    format!("`{c}` is named twice"),
                ));
            }
            controllers.push(k);
        }
        if !(1..=MAX_SEEDS).contains(&self.seeds) {
            return Err(err(
                "seeds",
                format!("must be in [1, {MAX_SEEDS}], got {}", self.seeds),
            ));
        }
        if let Some(h) = self.success.hold_ee_error_max_m
            && !(h.is_finite() && h > 0.0)
        {
            return Err(err(
                "success.hold_ee_error_max_m",
                format!("must be a finite number > 0 m, got {h}"),
            ));
        }
        let random_axes = self
            .axes
            .iter()
            .filter(|a| a.distribution.is_some())
            .count();
        let samples = match (self.samples, random_axes) {
            (None, 0) => 1,
            (Some(n), 0) => {
                return Err(err(
                    "samples",
                    format!(
                        "samples = {n} needs an axis with a distribution (uniform or normal); \
                         a grid sweep has none"
                    ),
                ));
            }
            (None, _) => {
                return Err(err(
                    "samples",
                    "an axis has a distribution: give the number of Monte Carlo samples, \
                     samples = N",
                ));
            }
            (Some(n), _) if !(1..=MAX_SAMPLES).contains(&n) => {
                return Err(err(
                    "samples",
                    format!("must be in [1, {MAX_SAMPLES}], got {n}"),
                ));
            }
            (Some(n), _) => n,
        };
        let mut axes: Vec<Axis> = Vec::new();
        for (i, a) in self.axes.iter().enumerate() {
            let axis = check_axis(i, a, samples, self.seed)?;
            if axis.variable == Variable::GainScale
                && let Some(c) = controllers
                    .iter()
                    .find(|k| matches!(k, ControllerKind::Custom(_)))
            {
                return Err(err(
                    format!("axes[{i}].variable"),
                    format!(
                        "gain_scale scales the built-in controllers' gains; `{}` holds its own",
                        c.name()
                    ),
                ));
            }
            if axes
                .iter()
                .any(|b| b.variable.name() == axis.variable.name() && b.variable == axis.variable)
            {
                return Err(err(
                    format!("axes[{i}].variable"),
                    format!("`{}` is swept twice", a.variable),
                ));
            }
            if axis.variable == Variable::PayloadKg
                && !base.events.iter().any(|e| e.action == "pick")
            {
                return Err(err(
                    format!("axes[{i}].variable"),
                    "the scenario picks no payload: payload_kg has nothing to vary",
                ));
            }
            axes.push(axis);
        }
        let sweep = Sweep {
            name: if self.name.is_empty() {
                base.name.clone()
            } else {
                self.name.clone()
            },
            base,
            controllers,
            axes,
            seeds: self.seeds,
            seed: self.seed,
            samples,
            success: SuccessRule {
                hold_ee_error_max_m: self.success.hold_ee_error_max_m,
            },
        };
        let total = sweep
            .grid_points()
            .checked_mul(u64::from(samples))
            .and_then(|n| n.checked_mul(u64::from(sweep.seeds)))
            .and_then(|n| n.checked_mul(sweep.controllers.len() as u64));
        match total {
            Some(n) if n <= MAX_RUNS => {}
            _ => {
                return Err(err(
                    "axes",
                    format!(
                        "the sweep has more than {MAX_RUNS} runs (grid points x samples x \
                         seeds x controllers); split it"
                    ),
                ));
            }
        }
        if sweep.seeds > 1 && !sweep.has_randomness() {
            return Err(err(
                "seeds",
                format!(
                    "seeds = {} but no run meets turbulence or sensor noise: every seed would \
                     fly the same run (use seeds = 1, or add turbulence or noise)",
                    sweep.seeds
                ),
            ));
        }
        // Every setting's scenario through the scenario's own check (seeds and controllers
        // do not change whether a scenario is valid).
        let per_setting = u64::from(sweep.seeds) * sweep.controllers.len() as u64;
        for setting in 0..sweep.settings() {
            let run = sweep.run_spec(setting * per_setting);
            if let Err(e) = Scenario::check(sweep.file_of(&run)) {
                let values: Vec<String> = sweep
                    .axes
                    .iter()
                    .zip(&run.values)
                    .map(|(a, v)| format!("{} = {v}", a.variable.name()))
                    .collect();
                return Err(err(
                    "axes",
                    format!(
                        "the runs with {} make the scenario invalid: {e}",
                        if values.is_empty() {
                            "no axis".to_owned()
                        } else {
                            values.join(", ")
                        }
                    ),
                ));
            }
        }
        Ok(sweep)
    }
}

/// Refuse an option that belongs to another variable or kind of axis.
fn refuse(i: usize, name: &str, given: bool, why: &str) -> Result<(), InputError> {
    if given {
        Err(err(format!("axes[{i}].{name}"), why.to_owned()))
    } else {
        Ok(())
    }
}

fn check_axis(i: usize, a: &AxisFile, samples: u32, seed: u64) -> Result<Axis, InputError> {
    let axis = AxisCheck {
        i,
        a,
        variable: axis_variable(i, a)?,
    };
    axis.options_belong()?;
    let grid_given = a.values.is_some() || a.from.is_some() || a.to.is_some() || a.step.is_some();
    let values = match (&a.distribution, grid_given) {
        (Some(_), true) => {
            return Err(axis.err(
                "distribution",
                "give either grid values (values, or from/to/step) or a distribution, not both",
            ));
        }
        (None, false) => {
            return Err(axis.err(
                "values",
                "give the axis's values: values = [...], from/to/step, or a distribution",
            ));
        }
        (None, true) => AxisValues::Grid(axis.grid()?),
        (Some(kind), false) => {
            let bins = a.bins.unwrap_or(10);
            if !(1..=1000).contains(&bins) {
                return Err(axis.err("bins", format!("must be in [1, 1000], got {bins}")));
            }
            let distribution = axis.distribution(kind)?;
            AxisValues::Random {
                distribution,
                draws: draw(distribution, samples, seed, i as u16),
                bins: bins as usize,
            }
        }
    };
    Ok(Axis {
        variable: axis.variable,
        values,
    })
}

/// `axes[i].variable` and its own options (a wind's heading, a rotor and its start).
fn axis_variable(i: usize, a: &AxisFile) -> Result<Variable, InputError> {
    let f = |name: &str| format!("axes[{i}].{name}");
    Ok(match a.variable.as_str() {
        "payload_kg" => Variable::PayloadKg,
        "wind_speed_m_s" => {
            let heading = a.heading_deg.unwrap_or(0.0);
            if !(heading.is_finite() && (-360.0..=360.0).contains(&heading)) {
                return Err(err(
                    f("heading_deg"),
                    format!("must be in [-360, 360] degrees, got {heading}"),
                ));
            }
            Variable::WindSpeedMS {
                heading_rad: heading.to_radians(),
                turbulence: a.turbulence.unwrap_or(false),
            }
        }
        "turbulence_wind20_m_s" => Variable::TurbulenceWind20MS,
        "noise_scale" => Variable::NoiseScale,
        "delay_ms" => Variable::DelayMs,
        "rotor_effectiveness" => {
            let rotor = a.rotor.ok_or_else(|| {
                err(
                    f("rotor"),
                    "rotor_effectiveness needs the rotor: rotor = 1 to 4",
                )
            })?;
            if !(1..=4).contains(&rotor) {
                return Err(err(f("rotor"), format!("must be 1 to 4, got {rotor}")));
            }
            let start_s = finite(&f("start_s"), a.start_s.unwrap_or(0.0))?;
            if start_s < 0.0 {
                return Err(err(
                    f("start_s"),
                    format!("must be a time >= 0 s, got {start_s}"),
                ));
            }
            Variable::RotorEffectiveness { rotor, start_s }
        }
        "gain_scale" => Variable::GainScale,
        "mass_scale" => Variable::MassScale,
        "inertia_scale" => Variable::InertiaScale,
        other => {
            return Err(err(
                f("variable"),
                format!(
                    "unknown variable `{other}` (allowed: {})",
                    VARIABLE_NAMES.join(", ")
                ),
            ));
        }
    })
}

/// One axis being checked: its index, its section and its variable.
struct AxisCheck<'a> {
    i: usize,
    a: &'a AxisFile,
    variable: Variable,
}

impl AxisCheck<'_> {
    fn err(&self, name: &str, message: impl Into<String>) -> InputError {
        err(format!("axes[{}].{name}", self.i), message)
    }

    /// A value of the variable within its range.
    fn in_range(&self, name: &str, v: f64) -> Result<f64, InputError> {
        let (lo, hi) = self.variable.range();
        if v.is_finite() && v >= lo && v <= hi {
            Ok(v)
        } else {
            Err(self.err(
                name,
                format!("{} must be in [{lo}, {hi}], got {v}", self.variable.name()),
            ))
        }
    }

    /// The options of one variable are refused on another.
    fn options_belong(&self) -> Result<(), InputError> {
        let (i, a) = (self.i, self.a);
        let is_wind = matches!(self.variable, Variable::WindSpeedMS { .. });
        let is_rotor = matches!(self.variable, Variable::RotorEffectiveness { .. });
        refuse(
            i,
            "heading_deg",
            a.heading_deg.is_some() && !is_wind,
            "heading_deg belongs to wind_speed_m_s",
        )?;
        refuse(
            i,
            "turbulence",
            a.turbulence.is_some() && !is_wind,
            "turbulence belongs to wind_speed_m_s",
        )?;
        refuse(
            i,
            "rotor",
            a.rotor.is_some() && !is_rotor,
            "rotor belongs to rotor_effectiveness",
        )?;
        refuse(
            i,
            "start_s",
            a.start_s.is_some() && !is_rotor,
            "start_s belongs to rotor_effectiveness",
        )
    }

    /// A grid axis: `values = [...]` or `from`/`to`/`step`, each in range, no value twice.
    fn grid(&self) -> Result<Vec<f64>, InputError> {
        let a = self.a;
        for (name, given) in [
            ("low", a.low.is_some()),
            ("high", a.high.is_some()),
            ("mean", a.mean.is_some()),
            ("std_dev", a.std_dev.is_some()),
            ("bins", a.bins.is_some()),
        ] {
            refuse(
                self.i,
                name,
                given,
                &format!("{name} belongs to a distribution axis; this is a grid axis"),
            )?;
        }
        let values = match (&a.values, a.from, a.to, a.step) {
            (Some(v), None, None, None) => self.listed(v)?,
            (None, Some(from), Some(to), Some(step)) => self.range(from, to, step)?,
            (Some(_), ..) => {
                return Err(self.err("values", "give either values or from/to/step, not both"));
            }
            _ => {
                let missing = [("from", a.from), ("to", a.to), ("step", a.step)]
                    .into_iter()
                    .find(|(_, v)| v.is_none())
                    .map_or("from", |(n, _)| n);
                return Err(self.err(missing, "a range needs all of from, to and step"));
            }
        };
        if values.len() > MAX_AXIS_VALUES {
            return Err(self.err("values", format!("at most {MAX_AXIS_VALUES} values")));
        }
        Ok(values)
    }

    /// `values = [...]`.
    fn listed(&self, v: &[f64]) -> Result<Vec<f64>, InputError> {
        if v.is_empty() {
            return Err(self.err("values", "give at least one value"));
        }
        for (j, &x) in v.iter().enumerate() {
            self.in_range(&format!("values[{j}]"), x)
                .map_err(|e| self.err("values", e.message))?;
        }
        for (j, x) in v.iter().enumerate() {
            if v[..j].contains(x) {
                return Err(self.err("values", format!("{x} is listed twice")));
            }
        }
        Ok(v.to_vec())
    }

    /// `from`, `to`, `step`: the step divides the range, at most `MAX_AXIS_VALUES` values.
    fn range(&self, from: f64, to: f64, step: f64) -> Result<Vec<f64>, InputError> {
        let from = self.in_range("from", from)?;
        let to = self.in_range("to", to)?;
        if !(step.is_finite() && step > 0.0) {
            return Err(self.err("step", format!("must be a number > 0, got {step}")));
        }
        if to < from {
            return Err(self.err("to", format!("must be >= from ({from}), got {to}")));
        }
        let n = ((to - from) / step).round();
        if (from + n * step - to).abs() > 1e-9 * step.max(1.0) {
            return Err(self.err(
                "step",
                format!(
                    "{step} does not divide to - from = {}: the last value would miss `to`",
                    to - from
                ),
            ));
        }
        if n as usize >= MAX_AXIS_VALUES {
            return Err(self.err("step", format!("gives more than {MAX_AXIS_VALUES} values")));
        }
        Ok((0..=n as usize)
            .map(|k| tidy(from + k as f64 * step).clamp(from, to))
            .collect())
    }

    /// A Monte Carlo axis: `uniform` (low, high) or `normal` (mean, std_dev, truncated to
    /// [low, high], by default the variable's range).
    fn distribution(&self, kind: &str) -> Result<Distribution, InputError> {
        let (i, a) = (self.i, self.a);
        let (lo, hi) = self.variable.range();
        match kind {
            "uniform" => {
                refuse(
                    i,
                    "mean",
                    a.mean.is_some(),
                    "a uniform axis takes low and high",
                )?;
                refuse(
                    i,
                    "std_dev",
                    a.std_dev.is_some(),
                    "a uniform axis takes low and high",
                )?;
                let needs = |name| self.err(name, "a uniform axis needs low and high");
                let low = self.in_range("low", a.low.ok_or_else(|| needs("low"))?)?;
                let high = self.in_range("high", a.high.ok_or_else(|| needs("high"))?)?;
                if !(high > low) {
                    return Err(self.err("high", format!("must be > low ({low}), got {high}")));
                }
                Ok(Distribution::Uniform { low, high })
            }
            "normal" => {
                let needs = |name| self.err(name, "a normal axis needs mean and std_dev");
                let mean = self.in_range("mean", a.mean.ok_or_else(|| needs("mean"))?)?;
                let std_dev = a.std_dev.ok_or_else(|| needs("std_dev"))?;
                if !(std_dev.is_finite() && std_dev > 0.0) {
                    return Err(self.err(
                        "std_dev",
                        format!("must be a finite number > 0, got {std_dev}"),
                    ));
                }
                let low = self.in_range("low", a.low.unwrap_or(lo))?;
                let high = self.in_range("high", a.high.unwrap_or(hi))?;
                if !(high > low) || mean < low || mean > high {
                    return Err(self.err(
                        if a.high.is_some() { "high" } else { "low" },
                        format!(
                            "the truncation [low, high] = [{low}, {high}] must hold the mean {mean}"
                        ),
                    ));
                }
                // Redrawing outside [low, high] must end soon: the window holds the mean, so a
                // width of 0.01 standard deviations keeps at least 0.4% of the draws.
                if (high - low) / std_dev < 0.01 {
                    return Err(self.err(
                        "std_dev",
                        format!(
                            "the truncation [{low}, {high}] is under 0.01 standard deviations \
                             wide: almost every draw would fall outside"
                        ),
                    ));
                }
                Ok(Distribution::Normal {
                    mean,
                    std_dev,
                    low,
                    high,
                })
            }
            other => Err(self.err(
                "distribution",
                format!("unknown distribution `{other}` (allowed: uniform, normal)"),
            )),
        }
    }
}

/// The Monte Carlo draws of axis `axis`: `samples` values from the spec's seed and the axis's
/// own stream, in order.
pub fn draw(distribution: Distribution, samples: u32, seed: u64, axis: u16) -> Vec<f64> {
    let mut rng = Rng::new(seed, Stream::MonteCarlo { axis });
    (0..samples)
        .map(|_| match distribution {
            Distribution::Uniform { low, high } => rng.uniform(low, high),
            Distribution::Normal {
                mean,
                std_dev,
                low,
                high,
            } => loop {
                let x = rng.normal(mean, std_dev);
                if x >= low && x <= high {
                    break x;
                }
            },
        })
        .collect()
}

/// A spec read from a file: the checked sweep, the spec as written and its base scenario's
/// file as read (an output folder's manifest keeps both, so that shards can be merged anywhere).
#[derive(Clone, Debug, PartialEq)]
pub struct LoadedSpec {
    /// The checked sweep.
    pub sweep: Sweep,
    /// The spec as written.
    pub spec: SweepFile,
    /// The base scenario's file (before the spec's duration).
    pub base: ScenarioFile,
}

/// A checked sweep from a spec file, with its scenario.
pub fn load(path: &Path) -> Result<LoadedSpec, InputError> {
    let text = crate::input::read_text(path)?;
    let spec = SweepFile::parse(&text, Some(path))?;
    let base = match spec.scenario_source(Some(path)) {
        ScenarioSource::Paper => Scenario::from_toml_str(PAPER_SCENARIO, None)?,
        ScenarioSource::File(p) => Scenario::load(&p).map_err(|mut e| {
            if e.file.is_none() {
                e.file = Some(p.clone());
            }
            e.message = format!("(the sweep's scenario) {}", e.message);
            e
        })?,
    };
    let sweep = spec
        .check(&base.file)
        .map_err(|e| e.located(&text, Some(path)))?;
    Ok(LoadedSpec {
        sweep,
        spec,
        base: base.file,
    })
}
