//! Headless runs of a scenario: one recorded instant ([`Sample`]) at the log period, handed to
//! recorders as the run goes: the CSV written as it goes ([`csv`]), the metrics computed online
//! ([`metrics`]), the figures' decimated trace ([`trace`]). Nothing here grows with the run's
//! length except what a recorder chooses to keep ([`run`] keeps every sample, for tests and
//! small runs; `qms run` keeps none).

pub mod bench;
pub mod compute;
pub mod csv;
pub mod metrics;
pub mod trace;

pub use compute::ComputeStats;
pub use csv::{Cell, CsvRecorder, columns, csv_header, for_each_cell, samples_to_csv, to_csv};
pub use metrics::{
    ChannelMetrics, MetricsAccumulator, RunMetrics, metrics, metrics_markdown, run_with_metrics,
};
pub use trace::FigureTrace;

pub use crate::simulation::{Fanout, Recorder, Sample, sample_of};

use crate::control::ControllerKind;
use crate::plant::SimStatus;
use crate::simulation::{Clock, EventRecord, MixerModel, SimState, Simulation};

/// How a run ended and what it measured besides its samples.
#[derive(Clone, Debug)]
pub struct RunOutcome {
    /// The controller.
    pub kind: ControllerKind,
    /// What the payload events did.
    pub events: Vec<EventRecord>,
    /// How the run ended.
    pub status: SimStatus,
    /// Wall-clock time of the controller steps (not deterministic: never in the CSV).
    pub compute: ComputeStats,
    /// The mixer's rotor model.
    pub mixer_model: MixerModel,
    /// Samples recorded.
    pub samples: u64,
}

/// A finished run with every sample kept.
#[derive(Clone, Debug)]
pub struct RunRecord {
    /// The controller.
    pub kind: ControllerKind,
    /// The samples at the log period.
    pub samples: Vec<Sample>,
    /// What the payload events did.
    pub events: Vec<EventRecord>,
    /// How the run ended.
    pub status: SimStatus,
    /// Wall-clock time of the controller steps.
    pub compute: ComputeStats,
    /// The mixer's rotor model.
    pub mixer_model: MixerModel,
}

/// Run a simulation from its start ([`Simulation::start`]) for its length
/// ([`Simulation::total_steps`]), handing every sample (at the log period, and the final
/// state) to `recorder`. `time_control` measures each controller step's wall-clock time
/// (native only). Memory use does not depend on the run's length.
pub fn run_with(sim: &Simulation, time_control: bool, recorder: &mut dyn Recorder) -> RunOutcome {
    run_from(sim, sim.initial(), sim.total_steps, time_control, recorder)
}

/// The wall clock the headless runs time their controllers with, ns since the first call
/// (native only: wasm32 has no `Instant`; its front end brings its own clock).
#[cfg(not(target_arch = "wasm32"))]
fn wall_clock_ns() -> f64 {
    static EPOCH: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
    let since = EPOCH.get_or_init(std::time::Instant::now).elapsed();
    // Seconds and nanoseconds apart (no 128-bit integer: `as_nanos` is one, and its conversion
    // to f64 a library call, twice per controller step).
    since.as_secs() as f64 * 1e9 + f64::from(since.subsec_nanos())
}

/// The clock of `time_control` (none on wasm32, where the controller is never timed here).
fn headless_clock(time_control: bool) -> Option<Clock> {
    #[cfg(not(target_arch = "wasm32"))]
    if time_control {
        return Some(wall_clock_ns);
    }
    let _ = time_control;
    None
}

/// A run in progress that can be advanced a slice of plant steps at a time (the app's
/// time-sliced sweeps) or all at once ([`run_from`]): the same steps, the same samples, each
/// through [`Simulation::step`].
#[derive(Clone, Debug)]
pub struct Runner {
    /// The closed loop's state.
    pub state: SimState,
    step: u64,
    steps: u64,
    compute: ComputeStats,
    samples: u64,
    finished: bool,
}

impl Runner {
    /// A run of `steps` plant steps from `state`; the simulation's log period and the final
    /// state are recorded.
    pub fn new(state: SimState, steps: u64) -> Self {
        Self {
            state,
            step: 0,
            steps,
            compute: ComputeStats::default(),
            samples: 0,
            finished: false,
        }
    }

    /// Plant steps taken and planned.
    pub fn progress(&self) -> (u64, u64) {
        (self.step, self.steps)
    }

    /// Whether the run has ended (its final sample recorded).
    pub fn finished(&self) -> bool {
        self.finished
    }

    /// Take up to `max_steps` plant steps (fewer if the run ends); records the final sample
    /// when it does. `time_control` measures each controller step's wall-clock time (native
    /// only). Returns whether the run has ended.
    pub fn advance(
        &mut self,
        sim: &Simulation,
        max_steps: u64,
        time_control: bool,
        recorder: &mut dyn Recorder,
    ) -> bool {
        if self.finished {
            return true;
        }
        let clock = headless_clock(time_control);
        let stop = self.step.saturating_add(max_steps).min(self.steps);
        let mut final_recorded = false;
        while self.step < stop && self.state.plant.status.is_running() {
            let report = sim.step(&mut self.state, clock, recorder);
            self.samples += report.samples;
            if let Some(ns) = report.control_ns {
                self.compute.add(ns);
            }
            final_recorded = report.stopped;
            self.step += 1;
        }
        if self.step >= self.steps || !self.state.plant.status.is_running() {
            if !final_recorded {
                recorder.record(&sample_of(sim, &self.state), &self.state.event_log);
                self.samples += 1;
            }
            self.finished = true;
        }
        self.finished
    }

    /// How the run ended (or stands).
    pub fn outcome(self, sim: &Simulation) -> RunOutcome {
        RunOutcome {
            kind: sim.controller.kind,
            events: self.state.event_log,
            status: self.state.plant.status,
            compute: self.compute,
            mixer_model: sim.mixer_model.clone(),
            samples: self.samples,
        }
    }
}

/// Run `steps` plant steps from the state `s`, recording at the simulation's log period and
/// the final state.
pub fn run_from(
    sim: &Simulation,
    s: SimState,
    steps: u64,
    time_control: bool,
    recorder: &mut dyn Recorder,
) -> RunOutcome {
    let mut runner = Runner::new(s, steps);
    runner.advance(sim, steps, time_control, recorder);
    runner.outcome(sim)
}

/// Run a simulation from its start, keeping every sample (for tests and short runs; `qms
/// run` streams through [`run_with`] instead).
pub fn run(sim: &Simulation, time_control: bool) -> RunRecord {
    let expected = sim.total_steps / sim.log_every.max(1) + 2;
    let mut samples = Vec::with_capacity(expected as usize);
    let mut keep = |s: &Sample, _: &[EventRecord]| samples.push(*s);
    let outcome = run_with(sim, time_control, &mut keep);
    RunRecord {
        kind: outcome.kind,
        samples,
        events: outcome.events,
        status: outcome.status,
        compute: outcome.compute,
        mixer_model: outcome.mixer_model,
    }
}
