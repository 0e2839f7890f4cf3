//! The timeline of an interactive run: snapshots of the session at a fixed period of
//! simulated time and the session's journal of inputs, so that any recorded instant can be
//! shown exactly (the nearest snapshot at or before it, then the journal replayed), played
//! back, and resumed from (the recorded future is dropped: the live run continues from the
//! shown instant, and continuing with the same inputs gives the uninterrupted run's states
//! bit for bit).
//!
//! Memory is bounded: a snapshot every [`TimelineLimits::every_s`] over the last
//! [`TimelineLimits::dense_s`], one in [`TimelineLimits::thin_every`] older than that, none older
//! than [`TimelineLimits::keep_s`]. The bytes kept are counted ([`Timeline::bytes`]) from
//! each snapshot's own bookkeeping ([`Snapshot::bytes`]) and the journal's.
//!
//! GUI-free: the app keeps a `Timeline` next to its `Session` and calls
//! [`Timeline::observe`] once a frame.

pub mod link;
pub mod recording;
pub mod replay;

use crate::interactive::{Entry, Session, Snapshot, replay};

/// How much the timeline keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimelineLimits {
    /// The snapshot period, s of simulated time.
    pub every_s: f64,
    /// How far back every snapshot is kept, s.
    pub dense_s: f64,
    /// Older than that, one snapshot in this many is kept.
    pub thin_every: u64,
    /// Nothing older than this is kept, s (the recorded range starts there).
    pub keep_s: f64,
}

impl Default for TimelineLimits {
    /// A snapshot a second for the last 5 minutes, one every 10 s back to 30 minutes.
    fn default() -> Self {
        Self {
            every_s: 1.0,
            dense_s: 300.0,
            thin_every: 10,
            keep_s: 1800.0,
        }
    }
}

/// A marker on the timeline.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// When, s.
    pub time_s: f64,
    /// What kind.
    pub kind: MarkerKind,
    /// What happened.
    pub label: String,
}

/// What a marker marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkerKind {
    /// A payload picked (by the user or the scenario).
    Pick,
    /// A payload placed.
    Place,
    /// The focused vehicle crashed or diverged.
    Stop,
    /// Another input of the user.
    Input,
}

/// The timeline (see the module's documentation).
#[derive(Clone, Debug)]
pub struct Timeline {
    limits: TimelineLimits,
    epoch: u64,
    every_steps: u64,
    dt_s: f64,
    snapshots: Vec<Snapshot>,
    snapshot_bytes: usize,
}

impl Timeline {
    /// A timeline of `session` from now on, with the default limits.
    pub fn new(session: &Session) -> Self {
        Self::with_limits(session, TimelineLimits::default())
    }

    /// A timeline of `session` from now on.
    pub fn with_limits(session: &Session, limits: TimelineLimits) -> Self {
        let dt_s = session.focused().sim.plant_dt_s;
        let mut t = Self {
            limits,
            epoch: session.epoch(),
            every_steps: (limits.every_s / dt_s).round().max(1.0) as u64,
            dt_s,
            snapshots: Vec::new(),
            snapshot_bytes: 0,
        };
        t.push(session.snapshot());
        t
    }

    /// The limits.
    pub fn limits(&self) -> TimelineLimits {
        self.limits
    }

    /// Follow the live session: a snapshot when one is due (and the old ones thinned). A
    /// session of another epoch (reset, another scenario, a new session) starts the timeline
    /// afresh.
    pub fn observe(&mut self, session: &Session) {
        if session.epoch() != self.epoch {
            *self = Self::with_limits(session, self.limits);
            return;
        }
        let last = self.snapshots.last().map_or(0, |s| s.step);
        if session.steps() >= last + self.every_steps {
            self.push(session.snapshot());
        }
    }

    fn push(&mut self, snapshot: Snapshot) {
        self.snapshot_bytes += snapshot.bytes;
        self.snapshots.push(snapshot);
        self.thin();
    }

    /// Drop what the limits no longer keep.
    fn thin(&mut self) {
        let Some(now) = self.snapshots.last().map(|s| s.step) else {
            return;
        };
        let dense = (self.limits.dense_s / self.dt_s).round() as u64;
        let keep = (self.limits.keep_s / self.dt_s).round() as u64;
        let sparse = self.every_steps * self.limits.thin_every.max(1);
        let before = self.snapshots.len();
        let mut kept_sparse_slot = None;
        self.snapshots.retain(|s| {
            let age = now - s.step;
            if age <= dense {
                return true;
            }
            if age > keep {
                return false;
            }
            // One per sparse slot (the first one in it).
            let slot = s.step / sparse;
            if kept_sparse_slot == Some(slot) {
                return false;
            }
            kept_sparse_slot = Some(slot);
            true
        });
        if self.snapshots.len() != before {
            self.snapshot_bytes = self.snapshots.iter().map(|s| s.bytes).sum();
        }
    }

    /// The recorded range: the first kept snapshot's step and the live session's, as steps.
    pub fn range_steps(&self, live: &Session) -> (u64, u64) {
        (self.snapshots.first().map_or(0, |s| s.step), live.steps())
    }

    /// The recorded range in s.
    pub fn range_s(&self, live: &Session) -> (f64, f64) {
        let (a, b) = self.range_steps(live);
        (a as f64 * self.dt_s, b as f64 * self.dt_s)
    }

    /// The step nearest to `time_s`, within the recorded range.
    pub fn step_at(&self, live: &Session, time_s: f64) -> u64 {
        let (a, b) = self.range_steps(live);
        let step = if time_s.is_finite() {
            (time_s / self.dt_s).round().max(0.0) as u64
        } else {
            b
        };
        step.clamp(a, b)
    }

    /// How many snapshots are kept.
    pub fn snapshots(&self) -> usize {
        self.snapshots.len()
    }

    /// The bytes kept: the snapshots and the live session's journal.
    pub fn bytes(&self, live: &Session) -> usize {
        self.snapshot_bytes + std::mem::size_of_val(live.journal())
    }

    /// The latest snapshot at or before `step` (of the live run).
    fn snapshot_before(&self, step: u64) -> Option<&Snapshot> {
        let i = self.snapshots.partition_point(|s| s.step <= step);
        i.checked_sub(1).map(|i| &self.snapshots[i])
    }

    /// The session at `step` (clamped to the recorded range), with every input of that step
    /// applied: the nearest snapshot at or before it and the live journal replayed. The live
    /// session is not changed. Its plots' history is the live one's up to the snapshot (when
    /// the vehicles are the same) and the replay's after it.
    pub fn session_at(&self, live: &Session, step: u64) -> Session {
        let (a, b) = self.range_steps(live);
        let step = step.clamp(a, b);
        let snapshot = self
            .snapshot_before(step)
            .expect("the first snapshot is at the range's start");
        let mut shown = live.restored(snapshot);
        replay(&mut shown, live.journal(), snapshot.journal_len, step);
        shown
    }

    /// Play `shown` (a session of [`Timeline::session_at`]) forwards by `steps`, with the
    /// live journal's inputs at their steps; never past the live session. Returns the steps
    /// taken.
    pub fn play(&self, live: &Session, shown: &mut Session, steps: u64) -> u64 {
        let from = shown.steps();
        let to = (from + steps).min(live.steps());
        let next = live.journal().partition_point(|e| e.step <= from);
        // The entries of `from` itself were applied when `shown` was made.
        replay(shown, live.journal(), next, to);
        shown.steps() - from
    }

    /// Resume the live run from `step`: the session there, with the full plots' history
    /// rebuilt (the replay starts a history window earlier), and the snapshots after it
    /// dropped. The recorded future is dropped with them.
    pub fn resume(&mut self, live: &Session, step: u64) -> Session {
        let (a, b) = self.range_steps(live);
        let step = step.clamp(a, b);
        let window_steps = (live.focused().history.window_s / self.dt_s).ceil() as u64;
        let from = self
            .snapshot_before(step.saturating_sub(window_steps))
            .or_else(|| self.snapshots.first())
            .expect("the first snapshot is at the range's start");
        let mut resumed = live.restored(from);
        replay(&mut resumed, live.journal(), from.journal_len, step);
        self.snapshots.retain(|s| {
            s.step < step || (s.step == step && s.journal_len <= resumed.journal().len())
        });
        self.snapshot_bytes = self.snapshots.iter().map(|s| s.bytes).sum();
        resumed.message = format!("resumed from t = {:.2} s", resumed.time_s());
        resumed
    }

    /// The markers over the recorded range: the focused vehicle's picks and places (of the
    /// user and the scenario), its stop, and the user's other inputs.
    pub fn markers(&self, live: &Session) -> Vec<Marker> {
        use crate::interactive::Input;
        use crate::simulation::PayloadAction;
        let (start, _) = self.range_s(live);
        let mut markers: Vec<Marker> = live
            .focused()
            .state
            .event_log
            .iter()
            .filter(|e| e.error.is_none() && e.time_s >= start)
            .map(|e| match e.action {
                PayloadAction::Pick { mass_kg } => Marker {
                    time_s: e.time_s,
                    kind: MarkerKind::Pick,
                    label: format!("pick {mass_kg:.3} kg"),
                },
                PayloadAction::Place => Marker {
                    time_s: e.time_s,
                    kind: MarkerKind::Place,
                    label: "place".into(),
                },
            })
            .collect();
        for e in live.journal() {
            let time_s = e.step as f64 * self.dt_s;
            if time_s < start || !e.input.marked() {
                continue;
            }
            let kind = match e.input {
                Input::Pick { .. } => MarkerKind::Pick,
                Input::Place => MarkerKind::Place,
                _ => MarkerKind::Input,
            };
            markers.push(Marker {
                time_s,
                kind,
                label: e.input.label(),
            });
        }
        if let crate::plant::SimStatus::Crashed { time_s, reason }
        | crate::plant::SimStatus::Diverged { time_s, reason } =
            &live.focused().state.plant.status
        {
            markers.push(Marker {
                time_s: *time_s,
                kind: MarkerKind::Stop,
                label: reason.clone(),
            });
        }
        markers.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        markers
    }

    /// The journal entries of the live session in the recorded range.
    pub fn inputs<'a>(&self, live: &'a Session) -> &'a [Entry] {
        let (a, _) = self.range_steps(live);
        let i = live.journal().partition_point(|e| e.step < a);
        &live.journal()[i..]
    }
}
