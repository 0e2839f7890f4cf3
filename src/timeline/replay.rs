//! A recording replayed a slice at a time, so that a front end can open an hour of flight
//! without freezing: each [`Replay::slice`] flies at most one timeline period (a second of
//! simulated time) and the front end calls it as often as its frame's budget allows, showing
//! [`Replay::steps`] of [`Replay::end_step`]. Sliced or in one go ([`Replay::finish`]), the
//! arithmetic is the same, in the same order: the session and timeline at the end are the
//! same bits as [`super::recording::Recording::replay`]'s, which is this replay run to its end.
//! A recording starts one with [`super::recording::Recording::start_replay`] (its scenario
//! loaded and the recording checked first).

use super::Timeline;
use crate::input::InputError;
use crate::interactive::{Entry, Session, replay};

/// A replay under way (see the module's documentation).
#[derive(Debug)]
pub struct Replay {
    journal: Vec<Entry>,
    end_step: u64,
    /// The timeline's snapshot period, session steps: one slice.
    every: u64,
    /// The first journal entry not applied yet.
    next: usize,
    session: Session,
    timeline: Timeline,
    done: bool,
}

impl Replay {
    /// A replay of `journal` on `session` (fresh, at step 0) to `end_step`, nothing flown yet.
    pub fn new(session: Session, journal: Vec<Entry>, end_step: u64) -> Replay {
        let timeline = Timeline::new(&session);
        let every = (timeline.limits().every_s / session.focused().sim.plant_dt_s)
            .round()
            .max(1.0) as u64;
        Replay {
            journal,
            end_step,
            every,
            next: 0,
            session,
            timeline,
            done: false,
        }
    }

    /// Fly one slice: to the next timeline snapshot, at most a period's steps, the inputs due
    /// applied on the way. Returns whether the replay reached its end (then nothing more is
    /// flown).
    pub fn slice(&mut self) -> bool {
        if self.done {
            return true;
        }
        let to = ((self.session.steps() / self.every + 1) * self.every).min(self.end_step);
        self.next = replay(&mut self.session, &self.journal, self.next, to);
        self.timeline.observe(&self.session);
        if self.session.steps() >= self.end_step || !self.session.any_running() {
            // Inputs after every vehicle stopped still apply (a place after a crash, ...).
            self.next = replay(&mut self.session, &self.journal, self.next, self.end_step);
            self.done = true;
        }
        self.done
    }

    /// Whether the replay reached its end.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// Session steps replayed so far.
    pub fn steps(&self) -> u64 {
        self.session.steps()
    }

    /// The recording's end, session steps.
    pub fn end_step(&self) -> u64 {
        self.end_step
    }

    /// The session's step, s.
    pub fn dt_s(&self) -> f64 {
        self.session.focused().sim.plant_dt_s
    }

    /// The rest of the replay in one go, then the session at the recording's end and its
    /// timeline; an error (on `end_step`) if the run stopped before the recorded end (a
    /// recording that is not of this scenario's run).
    pub fn finish(mut self) -> Result<(Session, Timeline), InputError> {
        while !self.slice() {}
        let session = self.session;
        if session.steps() != self.end_step {
            return Err(InputError::field(
                "end_step",
                format!(
                    "the run stopped at step {} ({}) before the recording's end_step {}",
                    session.steps(),
                    session
                        .focused()
                        .state
                        .plant
                        .status
                        .reason()
                        .unwrap_or("no vehicle flies"),
                    self.end_step
                ),
            ));
        }
        Ok((session, self.timeline))
    }
}
