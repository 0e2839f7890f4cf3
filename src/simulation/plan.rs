//! The desired trajectory of the six commanded coordinates `(X, Y, Z, psi, theta1, theta2)`:
//! a start pose and rest-to-rest quintic moves, sampled in O(1) per step through a cursor.

use crate::control::Setpoint;
use crate::frames::wrap_angle;
use crate::trajectory::Quintic;

/// One move of the commanded coordinates `(X, Y, Z, psi, theta1, theta2)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// When the move starts, s.
    pub start_s: f64,
    /// When it arrives, s.
    pub end_s: f64,
    /// From (psi continuous, not wrapped).
    pub from: [f64; 6],
    /// To (psi continuous: `from` plus the shorter way round).
    pub to: [f64; 6],
    quintics: [Quintic; 6],
}

/// The desired trajectory: a start pose and moves; holds between them.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferencePlan {
    /// Where it starts.
    pub start: [f64; 6],
    /// The moves, ordered and not overlapping.
    pub segments: Vec<Segment>,
}

impl ReferencePlan {
    /// A plan that holds `start`.
    pub fn hold(start: [f64; 6]) -> Self {
        Self {
            start,
            segments: Vec::new(),
        }
    }

    /// Where the plan ends up after its last move (psi continuous).
    pub fn last_target(&self) -> [f64; 6] {
        self.segments.last().map_or(self.start, |s| s.to)
    }

    /// Append a rest-to-rest move to `target` (psi wrapped or not: the shorter way is taken)
    /// over `[start_s, end_s]`. The caller keeps moves ordered.
    pub fn push_move(&mut self, start_s: f64, end_s: f64, target: [f64; 6]) {
        let from = self.last_target();
        let mut to = target;
        to[3] = from[3] + wrap_angle(target[3] - from[3]);
        let duration = end_s - start_s;
        let quintics = std::array::from_fn(|i| Quintic::rest_to_rest(from[i], to[i], duration));
        self.segments.push(Segment {
            start_s,
            end_s,
            from,
            to,
            quintics,
        });
    }

    /// Replace the rest of the plan from `t_s` on by one move from the desired position at
    /// `t_s` to `target` over `duration_s` (used when a user retargets). The plan is valid
    /// from `t_s` on.
    pub fn retarget(&mut self, t_s: f64, duration_s: f64, target: [f64; 6]) {
        self.start = self.sample(t_s).q6.map(|s| s.pos);
        self.segments.clear();
        self.push_move(t_s, t_s + duration_s, target);
    }

    /// The desired sample at `t_s` (a binary search over the moves: O(log n)).
    pub fn sample(&self, t_s: f64) -> Setpoint {
        let started = self.segments.partition_point(|g| g.start_s <= t_s);
        self.sample_after(started, t_s)
    }

    /// The desired sample at `t_s` through a cursor that follows time: O(1) when time moves
    /// forward by less than a move or two per call (a run), a binary search when it jumps
    /// (a rewind, a new plan). Gives exactly [`ReferencePlan::sample`]'s setpoint.
    pub fn sample_with(&self, t_s: f64, cursor: &mut PlanCursor) -> Setpoint {
        let mut started = cursor.started.min(self.segments.len());
        if started > 0 && self.segments[started - 1].start_s > t_s {
            // Time went back: start over (a binary search).
            started = 0;
        }
        started = advance_cursor(&self.segments, started, |g| g.start_s <= t_s);
        cursor.started = started;
        self.sample_after(started, t_s)
    }

    /// The setpoint at `t_s` when the first `started` moves have started (the moves are
    /// ordered and do not overlap: the last of them is in progress or done).
    fn sample_after(&self, started: usize, t_s: f64) -> Setpoint {
        let Some(seg) = started.checked_sub(1).and_then(|i| self.segments.get(i)) else {
            return Setpoint::rest(self.start);
        };
        if t_s < seg.end_s {
            let tau = t_s - seg.start_s;
            Setpoint {
                q6: std::array::from_fn(|i| seg.quintics[i].sample(tau)),
            }
        } else {
            Setpoint::rest(seg.to)
        }
    }
}

/// The first index at or after `from` whose item is not `done` (`done` holds for a prefix of
/// `items`, as for items ordered in time): a few steps forward, or a binary search when the
/// cursor has far to go. The cursors over the plan's moves and over the event log use it.
pub fn advance_cursor<T>(items: &[T], from: usize, done: impl Fn(&T) -> bool) -> usize {
    let mut i = from.min(items.len());
    for _ in 0..4 {
        match items.get(i) {
            Some(x) if done(x) => i += 1,
            _ => return i,
        }
    }
    i + items[i..].partition_point(done)
}

/// Where a run is in its [`ReferencePlan`]: the number of moves started at the last sample.
/// Part of the run's state; any value is safe (a wrong one costs a binary search).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PlanCursor {
    /// Moves whose start time has passed.
    pub started: usize,
}

#[cfg(test)]
mod tests {
    use super::advance_cursor;

    #[test]
    fn the_cursor_finds_the_first_item_not_done() {
        let items: Vec<u32> = (0..100).collect();
        for from in [0, 3, 50, 99, 100, 1000] {
            for limit in [0, 1, 4, 5, 6, 60, 100] {
                let want = limit.max(from.min(100) as u32) as usize;
                assert_eq!(
                    advance_cursor(&items, from, |&x| x < limit),
                    want,
                    "{from} {limit}"
                );
            }
        }
    }
}
