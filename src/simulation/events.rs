//! Timed payload events (pick, place) and the record of what each did.

/// A timed payload action.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "action", rename_all = "lowercase")]
pub enum PayloadAction {
    /// Attach a payload of this mass at the gripper.
    Pick {
        /// kg.
        mass_kg: f64,
    },
    /// Release the payload where the gripper is.
    Place,
}

/// A payload action at a time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadEvent {
    /// When, s.
    pub time_s: f64,
    /// What.
    pub action: PayloadAction,
}

/// What happened when an event fired.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct EventRecord {
    /// Simulation time, s.
    pub time_s: f64,
    /// The action.
    pub action: PayloadAction,
    /// Where the gripper was, m.
    pub gripper_position_m: [f64; 3],
    /// `None` when it worked; why not otherwise.
    pub error: Option<String>,
}
