//! One run of a sweep, from its number to its row: the scenario with the run's values, the
//! closed loop, the metrics of `qms run` (one source of truth: [`MetricsAccumulator`]), the
//! outcome. Whole ([`execute`]) or a slice of plant steps at a time ([`RunInProgress`], the
//! browser's time-sliced sweeps): the same steps, the same row.

use super::{RunSpec, Sweep};
use crate::control::ControllerKind;
use crate::plant::SimStatus;
use crate::run::{MetricsAccumulator, RunMetrics, Runner};
use crate::scenario::Scenario;
use crate::simulation::Simulation;

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// It flew to its end.
    Completed,
    /// The vehicle or the arm touched the ground.
    Crashed,
    /// The state became non-finite or ran away.
    Diverged,
}

impl Outcome {
    /// The name in `runs.csv`.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Completed => "completed",
            Outcome::Crashed => "crashed",
            Outcome::Diverged => "diverged",
        }
    }

    /// The outcome of a name.
    pub fn parse(s: &str) -> Option<Outcome> {
        [Outcome::Completed, Outcome::Crashed, Outcome::Diverged]
            .into_iter()
            .find(|o| o.name() == s)
    }
}

/// One run's result: its settings and what it measured (deterministic: no wall-clock time).
#[derive(Clone, Debug, PartialEq)]
pub struct RunRow {
    /// The run's settings.
    pub spec: RunSpec,
    /// How it ended.
    pub outcome: Outcome,
    /// When it ended, s (the run's end, or the crash or divergence).
    pub end_time_s: f64,
    /// Why it stopped early (empty if it completed).
    pub reason: String,
    /// Whether it counts as a success (completed, and within the spec's error bound).
    pub success: bool,
    /// Largest end-effector position error in the hold phases, m.
    pub hold_ee_error_max_m: f64,
    /// RMS of the same, m.
    pub hold_ee_error_rms_m: f64,
    /// Peak |end-effector z error| in the 5 s after the pick, m (the sag).
    pub pick_sag_m: Option<f64>,
    /// Time until the end-effector z error stays within 1 cm after the pick, s.
    pub pick_recovery_s: Option<f64>,
    /// Peak |end-effector z error| in the 5 s after the place, m.
    pub place_peak_m: Option<f64>,
    /// Time until it stays within 1 cm after the place, s.
    pub place_recovery_s: Option<f64>,
    /// RMS of the end-effector position error over the run (x, y, z together), m.
    pub ee_position_rmse_m: f64,
    /// Largest tilt, rad.
    pub max_tilt_rad: f64,
    /// Total variation of roll and pitch, rad.
    pub total_variation_phi_theta_rad: [f64; 2],
    /// RMS thrust deviation (N), three moments and two joint torques (N m).
    pub effort_rms: [f64; 6],
    /// RMS of the rotor speeds' rate of change, rad/s^2.
    pub rotor_rate_rms_rad_s2: f64,
    /// Fraction of samples with a rotor saturated.
    pub rotor_saturation_fraction: f64,
}

/// One run's wall-clock figures (not deterministic: `timing.csv` only).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunTiming {
    /// The run's number.
    pub index: u64,
    /// Controller compute time per step: mean, ns.
    pub compute_mean_ns: f64,
    /// 99th percentile, ns.
    pub compute_p99_ns: f64,
    /// The whole run, ms.
    pub wall_ms: f64,
}

impl RunRow {
    /// The row of a finished run from its metrics.
    pub fn from_metrics(sweep: &Sweep, spec: RunSpec, m: &RunMetrics, duration_s: f64) -> Self {
        let (outcome, end_time_s, reason) = match &m.status {
            SimStatus::Running => (Outcome::Completed, duration_s, String::new()),
            SimStatus::Crashed { time_s, reason } => (Outcome::Crashed, *time_s, reason.clone()),
            SimStatus::Diverged { time_s, reason } => (Outcome::Diverged, *time_s, reason.clone()),
        };
        let ee_z = m.channels.iter().find(|c| c.channel == "ee_z");
        let ee_rmse = m
            .channels
            .iter()
            .filter(|c| matches!(c.channel.as_str(), "ee_x" | "ee_y" | "ee_z"))
            .map(|c| c.rmse * c.rmse)
            .sum::<f64>()
            .sqrt();
        let success = outcome == Outcome::Completed
            && sweep
                .success
                .hold_ee_error_max_m
                .is_none_or(|h| m.hold_ee_position_error_max_m <= h);
        RunRow {
            spec,
            outcome,
            end_time_s,
            reason,
            success,
            hold_ee_error_max_m: m.hold_ee_position_error_max_m,
            hold_ee_error_rms_m: m.hold_ee_position_error_rms_m,
            pick_sag_m: ee_z.and_then(|c| c.peak_after_pick),
            pick_recovery_s: ee_z.and_then(|c| c.recovery_after_pick_s),
            place_peak_m: ee_z.and_then(|c| c.peak_after_place),
            place_recovery_s: ee_z.and_then(|c| c.recovery_after_place_s),
            ee_position_rmse_m: ee_rmse,
            max_tilt_rad: m.max_tilt_rad,
            total_variation_phi_theta_rad: m.total_variation_phi_theta_rad,
            effort_rms: m.effort_rms,
            rotor_rate_rms_rad_s2: m.rotor_rate_rms_rad_s2,
            rotor_saturation_fraction: m.rotor_saturation_fraction,
        }
    }
}

/// A run of a sweep in progress.
#[derive(Debug)]
pub struct RunInProgress {
    spec: RunSpec,
    scenario: Scenario,
    sim: Simulation,
    runner: Runner,
    metrics: MetricsAccumulator,
}

impl RunInProgress {
    /// Run `index` of `sweep`, at its start. The sweep was checked, so its scenario is valid;
    /// the error is the scenario's if it is not (a sweep built by hand).
    pub fn new(sweep: &Sweep, index: u64) -> Result<Self, String> {
        let spec = sweep.run_spec(index);
        let scenario = sweep
            .scenario_of(&spec)
            .map_err(|e| format!("run {index}: {e}"))?;
        let sim = scenario.simulation(spec.controller, None);
        let runner = Runner::new(sim.initial(), sim.total_steps);
        let metrics = MetricsAccumulator::new(&scenario);
        Ok(Self {
            spec,
            scenario,
            sim,
            runner,
            metrics,
        })
    }

    /// The run's settings.
    pub fn spec(&self) -> &RunSpec {
        &self.spec
    }

    /// The run's controller.
    pub fn controller(&self) -> ControllerKind {
        self.spec.controller
    }

    /// Plant steps taken and planned.
    pub fn progress(&self) -> (u64, u64) {
        self.runner.progress()
    }

    /// Take up to `max_steps` plant steps; whether the run has ended.
    pub fn advance(&mut self, max_steps: u64, time_control: bool) -> bool {
        self.runner
            .advance(&self.sim, max_steps, time_control, &mut self.metrics)
    }

    /// The row and the timing (wall time left 0: the caller measures it) of the run so far.
    pub fn finish(self, sweep: &Sweep) -> (RunRow, RunTiming) {
        let duration_s = self.scenario.file.duration_s;
        let kind = self.spec.controller;
        let outcome = self.runner.outcome(&self.sim);
        let m = self.metrics.finish(
            kind,
            &outcome.status,
            &outcome.mixer_model,
            &outcome.compute,
        );
        let timing = RunTiming {
            index: self.spec.index,
            compute_mean_ns: outcome.compute.mean_ns(),
            compute_p99_ns: outcome.compute.quantile_ns(0.99),
            wall_ms: 0.0,
        };
        (
            RunRow::from_metrics(sweep, self.spec, &m, duration_s),
            timing,
        )
    }
}

/// Run `index` of `sweep` to its end. `time_control` measures the controller's compute time
/// and the run's wall time (native only: the browser has no clock here).
pub fn execute(
    sweep: &Sweep,
    index: u64,
    time_control: bool,
) -> Result<(RunRow, RunTiming), String> {
    #[cfg(not(target_arch = "wasm32"))]
    let t0 = time_control.then(std::time::Instant::now);
    let mut run = RunInProgress::new(sweep, index)?;
    run.advance(u64::MAX, time_control);
    #[allow(unused_mut)]
    let (row, mut timing) = run.finish(sweep);
    #[cfg(not(target_arch = "wasm32"))]
    if let Some(t0) = t0 {
        timing.wall_ms = t0.elapsed().as_secs_f64() * 1e3;
    }
    Ok((row, timing))
}
