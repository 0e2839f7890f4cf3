//! A push: a force (and a moment at the body) in {E} over a time window, at the body origin
//! or at the gripper's point (`[[disturbances.pushes]]`; the user's spring pushes at one of
//! the same points).

use serde::{Deserialize, Serialize};

/// Where a push acts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PushPoint {
    /// At the body origin (force and moment).
    #[default]
    Body,
    /// At the gripper's point (a force).
    EndEffector,
}

/// `[[disturbances.pushes]]`: a force and moment in {E}, over a window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Push {
    /// When it starts, s.
    pub start_s: f64,
    /// How long it lasts, s.
    pub duration_s: f64,
    /// Force in {E}, N.
    #[serde(default)]
    pub force_n: [f64; 3],
    /// Moment in {E}, N m (on the body).
    #[serde(default)]
    pub moment_nm: [f64; 3],
    /// Where the force acts.
    #[serde(default)]
    pub at: PushPoint,
}

impl Push {
    /// Whether the push acts at `t_s` (start inclusive, end exclusive).
    pub fn active(&self, t_s: f64) -> bool {
        t_s >= self.start_s && t_s < self.start_s + self.duration_s
    }
}
