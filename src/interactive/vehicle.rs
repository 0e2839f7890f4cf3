//! One vehicle of a session: its closed loop (system and state), its controller, its payload,
//! its plot history and trail. A session flies one vehicle, or several in lockstep in compare
//! mode, all through this one stepping code.

use super::History;
use crate::control::ControllerKind;
use crate::frames::Vec3;
use crate::kinematics::Q;
use crate::payload::Payload;
use crate::plant::SimStatus;
use crate::run::{ComputeStats, MetricsAccumulator, RunMetrics};
use crate::scenario::Scenario;
use crate::simulation::{Clock, EventRecord, PayloadAction, Sample, SimState, Simulation};
use std::collections::VecDeque;

/// How often a session's vehicles sample their state for the plots and the scoreboard, s.
pub const LOG_PERIOD_S: f64 = 0.02;

/// How many end-effector positions a trail keeps.
pub(super) const TRAIL_POINTS: usize = 500;

/// A vehicle: closed loop, controller kind, payload, history.
#[derive(Clone, Debug)]
pub struct Vehicle {
    /// The closed-loop system (its plan and gains change as the user edits them).
    pub sim: Simulation,
    /// The state.
    pub state: SimState,
    /// The controller in use.
    pub kind: ControllerKind,
    /// The payload this vehicle picks and places.
    pub payload: Payload,
    /// History for the plots.
    pub history: History,
    /// Recent end-effector positions (for the fading trail), oldest first.
    pub trail: VecDeque<[f64; 3]>,
    /// The controller's compute time per step, when the session has a clock.
    pub compute: ComputeStats,
    pub(super) events_seen: usize,
}

impl Vehicle {
    /// A vehicle at the scenario's start with the controller `kind`, sampled every
    /// [`LOG_PERIOD_S`] for its plots.
    pub fn new(scenario: &Scenario, kind: ControllerKind, window_s: f64) -> Self {
        let mut sim = scenario.simulation(kind, None);
        sim.log_every = (LOG_PERIOD_S / sim.plant_dt_s).round().max(1.0) as u64;
        let state = sim.initial();
        let payload_at = first_pick_position(scenario, &sim);
        let mass = scenario
            .events
            .iter()
            .find_map(|e| match e.action {
                PayloadAction::Pick { mass_kg } => Some(mass_kg),
                PayloadAction::Place => None,
            })
            .unwrap_or(0.15);
        Self {
            sim,
            state,
            kind,
            payload: Payload::resting(mass, payload_at),
            history: History {
                samples: VecDeque::new(),
                window_s,
            },
            trail: VecDeque::new(),
            compute: ComputeStats::default(),
            events_seen: 0,
        }
    }

    /// Whether it still flies.
    pub fn running(&self) -> bool {
        self.state.plant.status.is_running()
    }

    /// One closed-loop step ([`Simulation::step`]: a sample at the vehicle's log period into
    /// the history and the trail, and the state it stopped in), the controller timed with
    /// `clock` if given. Returns what a scenario event or a stop has to say, if anything.
    pub fn step_once(&mut self, clock: Option<Clock>) -> Option<String> {
        let Self {
            sim,
            state,
            history,
            trail,
            compute,
            ..
        } = self;
        let mut keep = |sample: &Sample, _: &[EventRecord]| remember(history, trail, sample);
        let report = sim.step(state, clock, &mut keep);
        if !report.stepped {
            return None;
        }
        if let Some(ns) = report.control_ns {
            compute.add(ns);
        }
        let mut said = self.sync_events();
        if let SimStatus::Crashed { reason, .. } | SimStatus::Diverged { reason, .. } =
            &self.state.plant.status
        {
            said = Some(format!("stopped: {reason}. Press reset."));
        }
        said
    }

    fn sync_events(&mut self) -> Option<String> {
        let mut said = None;
        while self.events_seen < self.state.event_log.len() {
            let ev = &self.state.event_log[self.events_seen];
            said = Some(match (&ev.action, &ev.error) {
                (PayloadAction::Pick { .. }, None) => {
                    self.payload.carried = true;
                    format!("t = {:.2} s: scenario pick", ev.time_s)
                }
                (PayloadAction::Place, None) => {
                    self.payload.carried = false;
                    self.payload.position_world_m = Vec3::from(ev.gripper_position_m);
                    format!("t = {:.2} s: scenario place", ev.time_s)
                }
                (_, Some(e)) => format!("t = {:.2} s: scenario event skipped: {e}", ev.time_s),
            });
            self.events_seen += 1;
        }
        said
    }

    /// Record a sample of now into the history and the trail.
    pub fn record(&mut self) {
        let sample = crate::simulation::sample_of(&self.sim, &self.state);
        remember(&mut self.history, &mut self.trail, &sample);
    }

    /// Distance from the gripper to this vehicle's payload, m (0 while carried).
    pub fn gripper_to_payload_m(&self) -> f64 {
        let ee = self.sim.ee_actual(&self.state).position;
        let at = self
            .payload
            .current_position(&self.sim.plant.multibody, &self.state.plant);
        (Vec3::from(ee) - at).norm()
    }

    /// Switch the controller without a jump in the commands: the new controller's state is
    /// initialized from the current measurement so that its first output equals the last
    /// output of the old one (RIC: reference models at the measurement, integral preloaded;
    /// fuzzy: rule base shifted by the difference). `period_s` is the new controller's.
    pub fn switch_controller(&mut self, kind: ControllerKind, period_s: f64) {
        if kind == self.kind {
            return;
        }
        let previous = self.state.output;
        let rebuilt = self.sim.controller.switched(kind, period_s);
        let mut cstate = rebuilt.initial_state();
        let setpoint = self.sim.plan.sample(self.state.plant.time_s);
        let input = rebuilt.input(
            self.state.plant.time_s,
            (&self.state.plant.q, &self.state.plant.dq),
            &setpoint,
            0.0,
            Default::default(),
        );
        rebuilt.take_over(&mut cstate, &input, &previous);
        self.sim.controller = rebuilt;
        self.sim.control_every = (self.sim.controller.period_s / self.sim.plant_dt_s)
            .round()
            .max(1.0) as u64;
        self.state.controller = cstate;
        self.kind = kind;
    }

    /// The metrics of the plot window (the history's samples), computed by the same
    /// accumulator as `qms run`'s: errors over the window, peak and recovery after the last
    /// pick and the last place in it, smoothness, effort, and the controller's compute time
    /// over the whole flight.
    pub fn window_metrics(&self) -> RunMetrics {
        let start = self.history.samples.front().map_or(0.0, |s| s.time_s);
        let last = |pick: bool| {
            self.state
                .event_log
                .iter()
                .rev()
                .find(|e| {
                    e.time_s >= start
                        && e.error.is_none()
                        && matches!(e.action, PayloadAction::Pick { .. }) == pick
                })
                .cloned()
        };
        let mut events: Vec<EventRecord> =
            [last(true), last(false)].into_iter().flatten().collect();
        events.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        let mut acc = MetricsAccumulator::for_moves(&self.sim.plan.segments);
        for s in &self.history.samples {
            acc.add(s, &events);
        }
        acc.finish(
            self.kind,
            &self.state.plant.status,
            &self.sim.mixer_model,
            &self.compute,
        )
    }

    /// The desired full q now.
    pub fn q_desired(&self) -> Q {
        self.sim.q_desired(&self.state)
    }
}

/// A sample into the plots' history (the window's worth kept) and the trail.
fn remember(history: &mut History, trail: &mut VecDeque<[f64; 3]>, sample: &Sample) {
    let t = sample.time_s;
    history.samples.push_back(*sample);
    while history
        .samples
        .front()
        .is_some_and(|s| s.time_s < t - history.window_s)
    {
        history.samples.pop_front();
    }
    trail.push_back([sample.ee[0], sample.ee[1], sample.ee[2]]);
    while trail.len() > TRAIL_POINTS {
        trail.pop_front();
    }
}

/// Where the scenario's first pick happens: the desired end-effector position at that time
/// (or under the start pose when there is no pick).
fn first_pick_position(scenario: &Scenario, sim: &Simulation) -> Vec3 {
    let t = scenario.events.iter().find_map(|e| match e.action {
        PayloadAction::Pick { .. } => Some(e.time_s),
        PayloadAction::Place => None,
    });
    let q: Q = match t {
        Some(t) => scenario.plan.sample(t).full_q(0.0, 0.0),
        None => scenario.start_state().q,
    };
    Vec3::from(sim.plant.multibody.geometry.forward(&q).position)
}
