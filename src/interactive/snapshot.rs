//! A session's state at one instant, everything needed to continue from there (each vehicle's
//! closed loop, system and state, its payload, the controller's compute statistics; the
//! focus and the target), without the plots' history; and the replay of the journal from
//! such a snapshot. Restoring a snapshot and replaying the same inputs gives the same run, bit
//! for bit: the simulation is deterministic, and every input goes through the journal.

use super::{Entry, Session, Target, Vehicle};
use std::mem::size_of;

/// A session at one instant (see the module's documentation).
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// Session steps taken.
    pub step: u64,
    /// How many journal entries were applied.
    pub journal_len: usize,
    /// The session's time, s.
    pub time_s: f64,
    vehicles: Vec<Vehicle>,
    focus: usize,
    target: Target,
    /// The heap and inline bytes it holds (the timeline's bookkeeping).
    pub bytes: usize,
}

/// The bytes a vehicle without history holds: its inline size and the heap of each of its
/// growing parts (the plan's segments, the scenario's events and their log, the rule bases,
/// gusts, faults and pushes, the sensors' delay line, the compute histogram).
fn vehicle_bytes(v: &Vehicle) -> usize {
    use crate::simulation::{EventRecord, PayloadEvent, Segment};
    let sim = &v.sim;
    let mut bytes = size_of::<Vehicle>()
        + sim.plan.segments.len() * size_of::<Segment>()
        + sim.events.len() * size_of::<PayloadEvent>()
        + v.state.event_log.len() * size_of::<EventRecord>()
        + v.state
            .event_log
            .iter()
            .map(|e| e.error.as_ref().map_or(0, String::len))
            .sum::<usize>();
    bytes += v.state.controller.size_bytes();
    if let Some(d) = &sim.disturbances {
        bytes += d.heap_bytes();
    }
    if let Some(d) = &v.state.disturbance {
        bytes += d.heap_bytes();
    }
    bytes += v.state.plant.status.reason().map_or(0, str::len);
    bytes
}

impl Session {
    /// This instant as a snapshot (the plots' history and the trail left out).
    pub fn snapshot(&self) -> Snapshot {
        let vehicles: Vec<Vehicle> = self
            .vehicles
            .iter()
            .map(|v| Vehicle {
                sim: v.sim.clone(),
                state: v.state.clone(),
                kind: v.kind,
                payload: v.payload.clone(),
                history: super::History {
                    samples: Default::default(),
                    window_s: v.history.window_s,
                },
                trail: Default::default(),
                // Wall-clock statistics: not part of the run; a restored session keeps the
                // live one's.
                compute: Default::default(),
                events_seen: v.events_seen,
            })
            .collect();
        let bytes = size_of::<Snapshot>()
            + vehicles.iter().map(vehicle_bytes).sum::<usize>()
            + self.target.problem.as_ref().map_or(0, String::len);
        Snapshot {
            step: self.steps,
            journal_len: self.journal.len(),
            time_s: self.time_s(),
            vehicles,
            focus: self.focus,
            target: self.target.clone(),
            bytes,
        }
    }

    /// The session at `snapshot` (taken of this session's run, at or before now): this
    /// session's scenario, settings, clock and the journal up to the snapshot. The plots'
    /// history is this session's up to the snapshot when the vehicles are the same ones (no
    /// compare switch since), else it starts at the snapshot; the trail is the history's end.
    pub fn restored(&self, snapshot: &Snapshot) -> Session {
        let same_vehicles = !self.journal[snapshot.journal_len.min(self.journal.len())..]
            .iter()
            .any(|e| matches!(e.input, super::Input::Compare { .. }))
            && self.vehicles.len() == snapshot.vehicles.len();
        let before = snapshot.time_s - 0.5 * self.focused().sim.plant_dt_s;
        let mut vehicles = snapshot.vehicles.clone();
        if same_vehicles {
            for (v, live) in vehicles.iter_mut().zip(&self.vehicles) {
                v.history.samples = live
                    .history
                    .samples
                    .iter()
                    .take_while(|s| s.time_s < before)
                    .copied()
                    .collect();
                v.rebuild_trail();
            }
        }
        for (v, live) in vehicles.iter_mut().zip(&self.vehicles) {
            if v.kind == live.kind {
                v.compute = live.compute.clone();
            }
        }
        Session {
            scenario: self.scenario.clone(),
            vehicles,
            focus: snapshot.focus,
            target: snapshot.target.clone(),
            move_duration_s: self.move_duration_s,
            pick_tolerance_m: self.pick_tolerance_m,
            playing: self.playing,
            time_scale: self.time_scale,
            message: String::new(),
            clock: self.clock,
            history_window_s: self.history_window_s,
            accumulator_s: 0.0,
            steps: snapshot.step,
            journal: self.journal[..snapshot.journal_len.min(self.journal.len())].to_vec(),
            epoch: self.epoch,
        }
    }
}

/// Replay `journal` on `session` from entry `next` on, stepping until `to_step` session
/// steps (or until no vehicle flies): the entries of a step are applied before it is taken,
/// and those of `to_step` itself too. Returns the index of the first entry not applied.
pub fn replay(session: &mut Session, journal: &[Entry], mut next: usize, to_step: u64) -> usize {
    loop {
        while let Some(e) = journal.get(next)
            && e.step <= session.steps
        {
            // Each input was accepted when it was applied first; applied again at the same
            // instant of the same run it does the same.
            let _ = session.apply(&e.input);
            next += 1;
        }
        if session.steps >= to_step || !session.any_running() {
            return next;
        }
        session.step_once();
    }
}

impl Vehicle {
    /// The trail from the end of the history.
    fn rebuild_trail(&mut self) {
        let n = self.history.samples.len();
        self.trail = self
            .history
            .samples
            .iter()
            .skip(n.saturating_sub(super::vehicle::TRAIL_POINTS))
            .map(|s| [s.ee[0], s.ee[1], s.ee[2]])
            .collect();
    }
}
