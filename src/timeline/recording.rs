//! A recording: what reproduces an interactive run exactly (the scenario, built in or as its
//! TOML text, the journal of the user's inputs with their steps, how far the run went, the
//! instant to show, and the camera). Saved as a JSON file (`*.qms.json`) and carried in share
//! links ([`super::link`]). Replaying it (a fresh session of the scenario, each input at its
//! step) gives the recorded run bit for bit.

use super::Timeline;
use super::replay::Replay;
use crate::input::InputError;
use crate::interactive::{Entry, Input, Session, replay};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// The recording format's version. A recording of another version is refused.
pub const RECORDING_VERSION: u32 = 1;

/// The longest run a recording may hold, s of simulated time (opening one replays it).
pub const MAX_RECORDING_S: f64 = 3600.0;

/// The most journal entries a recording may hold.
pub const MAX_ENTRIES: usize = 200_000;

/// Where the scenario comes from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ScenarioSource {
    /// A scenario built into QMS, by name (`paper`).
    Builtin(String),
    /// A scenario file's text (TOML).
    Toml(String),
}

/// The camera of the 3D view (the front end's, as plain numbers).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct View {
    /// The point looked at, {E}, m.
    pub target_m: [f64; 3],
    /// Azimuth, rad.
    pub yaw_rad: f64,
    /// Elevation, rad.
    pub pitch_rad: f64,
    /// Distance, m.
    pub distance_m: f64,
    /// Whether the camera follows the vehicle.
    #[serde(default)]
    pub follow: bool,
}

/// A recording (see the module's documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Recording {
    /// The format's version ([`RECORDING_VERSION`]).
    pub qms_recording: u32,
    /// The scenario.
    pub scenario: ScenarioSource,
    /// Session steps the run went (the live end).
    pub end_step: u64,
    /// The instant to show, session steps (at most `end_step`).
    pub at_step: u64,
    /// The camera, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub view: Option<View>,
    /// The user's inputs, in order.
    pub journal: Vec<Entry>,
}

/// Why a recording cannot be opened.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum RecordingError {
    /// Not JSON, or not a recording's fields.
    #[error("{0}")]
    Format(InputError),
    /// Another version.
    #[error(
        "this recording is of format version {found}; this QMS opens version {RECORDING_VERSION} only"
    )]
    Version {
        /// The version found.
        found: u64,
    },
    /// The scenario does not load.
    #[error("the recording's scenario: {0}")]
    Scenario(InputError),
    /// An input or a number out of range (the field: `end_step`, `journal[3]`, `view`, ...).
    #[error("{0}")]
    Invalid(InputError),
}

fn builtin(name: &str) -> Option<Scenario> {
    (name == "paper").then(Scenario::paper)
}

impl Recording {
    /// The recording of `live`'s run, to be shown at `at_step`.
    pub fn of(live: &Session, at_step: u64, view: Option<View>) -> Recording {
        let paper = Scenario::paper();
        let scenario = if live.scenario.file == paper.file {
            ScenarioSource::Builtin("paper".into())
        } else {
            ScenarioSource::Toml(
                toml::to_string(&live.scenario.file)
                    .unwrap_or_else(|e| format!("# the scenario could not be written: {e}")),
            )
        };
        Recording {
            qms_recording: RECORDING_VERSION,
            scenario,
            end_step: live.steps(),
            at_step: at_step.min(live.steps()),
            view,
            journal: live.journal().to_vec(),
        }
    }

    /// As pretty JSON (the file).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a recording is plain data")
    }

    /// As compact JSON (what a link deflates).
    pub fn to_compact_json(&self) -> Vec<u8> {
        serde_json::to_vec(self).expect("a recording is plain data")
    }

    /// Parse a recording, the version first (so a newer format is refused as such, not as
    /// unknown fields); errors name the line and column. Only the format is checked here;
    /// [`Recording::replay`] checks the rest.
    pub fn from_json(bytes: &[u8]) -> Result<Recording, RecordingError> {
        let value: serde_json::Value = serde_json::from_slice(bytes).map_err(|e| {
            RecordingError::Format(format!("not a QMS recording (not JSON: {e})").into())
        })?;
        match value.get("qms_recording").map(serde_json::Value::as_u64) {
            None => {
                return Err(RecordingError::Format(
                    "not a QMS recording (no `qms_recording` version field)"
                        .to_owned()
                        .into(),
                ));
            }
            Some(Some(v)) if v == u64::from(RECORDING_VERSION) => {}
            Some(Some(found)) => return Err(RecordingError::Version { found }),
            Some(None) => {
                return Err(RecordingError::Format(InputError::field(
                    "qms_recording",
                    "must be a whole number (the format's version)",
                )));
            }
        }
        check_steps(&value)?;
        serde_json::from_slice(bytes)
            .map_err(|e| RecordingError::Format(format!("the recording's fields: {e}").into()))
    }

    /// The scenario it runs.
    pub fn scenario(&self) -> Result<Scenario, RecordingError> {
        match &self.scenario {
            ScenarioSource::Builtin(name) => builtin(name).ok_or_else(|| {
                RecordingError::Scenario(InputError::field(
                    "scenario.builtin",
                    format!("no built-in scenario is called `{name}` (there is `paper`)"),
                ))
            }),
            ScenarioSource::Toml(text) => {
                Scenario::from_toml_str(text, None).map_err(RecordingError::Scenario)
            }
        }
    }

    /// Everything but the replay itself: the steps in order and in range, every input's
    /// numbers finite and in the ranges the session accepts.
    pub fn check(&self, plant_dt_s: f64) -> Result<(), RecordingError> {
        let invalid =
            |field: &str, m: String| Err(RecordingError::Invalid(InputError::field(field, m)));
        let longest = (MAX_RECORDING_S / plant_dt_s).round() as u64;
        if self.end_step > longest {
            return invalid(
                "end_step",
                format!(
                    "{} steps is {:.0} s of simulated time; at most {MAX_RECORDING_S:.0} s can be opened",
                    self.end_step,
                    self.end_step as f64 * plant_dt_s
                ),
            );
        }
        if self.at_step > self.end_step {
            return invalid(
                "at_step",
                format!(
                    "step {} is after the end (end_step {})",
                    self.at_step, self.end_step
                ),
            );
        }
        if self.journal.len() > MAX_ENTRIES {
            return invalid(
                "journal",
                format!("{} entries; at most {MAX_ENTRIES}", self.journal.len()),
            );
        }
        let mut previous = 0;
        for (i, e) in self.journal.iter().enumerate() {
            let at = format!(
                "journal entry {} (step {}, {})",
                i + 1,
                e.step,
                e.input.label()
            );
            if e.step < previous || e.step > self.end_step {
                return invalid(
                    &format!("journal[{i}].step"),
                    format!(
                        "{at}: steps must not decrease and stay within 0..={}",
                        self.end_step
                    ),
                );
            }
            previous = e.step;
            if let Err(mut m) = check_input(&e.input) {
                m.message = format!("{at}: {}", m.message);
                return Err(RecordingError::Invalid(m.within(&format!("journal[{i}]"))));
            }
        }
        if let Some(v) = &self.view {
            let all = v
                .target_m
                .iter()
                .chain([&v.yaw_rad, &v.pitch_rad, &v.distance_m]);
            if all.clone().any(|x| !x.is_finite()) || v.distance_m <= 0.0 {
                return invalid(
                    "view",
                    "the camera's numbers must be finite, its distance positive".into(),
                );
            }
        }
        Ok(())
    }

    /// Replay it: the session at its end (`end_step`) and its timeline. The instant to show
    /// is `at_step` ([`Timeline::session_at`]). In one go: [`Recording::start_replay`] slices
    /// the same replay for a front end that keeps drawing.
    pub fn replay(&self) -> Result<(Session, Timeline), RecordingError> {
        self.start_replay()?
            .finish()
            .map_err(RecordingError::Invalid)
    }

    /// Start replaying it a slice at a time: its scenario loaded and the recording checked,
    /// nothing flown yet.
    pub fn start_replay(&self) -> Result<Replay, RecordingError> {
        let session = Session::new(self.scenario()?);
        self.check(session.focused().sim.plant_dt_s)?;
        Ok(Replay::new(session, self.journal.clone(), self.end_step))
    }

    /// The recorded run from its start to `at_step`: the focused vehicle's samples (taken
    /// where `qms run` takes them), its payload events, whether it flew with disturbances, and
    /// the session there.
    pub fn run_samples(&self) -> Result<RunSamples, RecordingError> {
        let scenario = self.scenario()?;
        let mut session = Session::new(scenario);
        self.check(session.focused().sim.plant_dt_s)?;
        session.history_window_s = f64::INFINITY;
        for v in &mut session.vehicles {
            v.history.window_s = f64::INFINITY;
        }
        replay(&mut session, &self.journal, 0, self.at_step);
        Ok(RunSamples {
            samples: session.focused().history.samples.iter().copied().collect(),
            events: session.focused().state.event_log.clone(),
            air: session
                .vehicles
                .iter()
                .any(|v| v.sim.disturbances.is_some()),
            session,
        })
    }

    /// The CSV of [`Recording::run_samples`] (with the air columns when the run had
    /// disturbances): what `qms run --link` writes and the app's "export the run" saves.
    pub fn run_csv(&self) -> Result<String, RecordingError> {
        self.run_samples()?.csv()
    }
}

/// A recorded run's samples ([`Recording::run_samples`]).
#[derive(Debug)]
pub struct RunSamples {
    /// The focused vehicle's samples, oldest first.
    pub samples: Vec<crate::run::Sample>,
    /// Its payload events.
    pub events: Vec<crate::simulation::EventRecord>,
    /// Whether it flew with disturbances.
    pub air: bool,
    /// The session at the end.
    pub session: Session,
}

impl RunSamples {
    /// As CSV.
    pub fn csv(&self) -> Result<String, RecordingError> {
        let mut csv = crate::run::CsvRecorder::with_air_columns(Vec::new(), self.air);
        for s in &self.samples {
            crate::run::Recorder::record(&mut csv, s, &[]);
        }
        let bytes = csv
            .finish()
            .map_err(|e| RecordingError::Invalid(format!("writing the CSV: {e}").into()))?;
        Ok(String::from_utf8(bytes).expect("the CSV writer writes UTF-8"))
    }
}

/// The step counts (`end_step`, `at_step`, each journal entry's `step`) whole numbers from 0
/// on, said in the user's terms ("the end step is negative") rather than the parser's.
fn check_steps(value: &serde_json::Value) -> Result<(), RecordingError> {
    let check = |field: String, what: &str, v: &serde_json::Value| {
        if v.is_u64() {
            return Ok(());
        }
        let message = match v.as_f64() {
            Some(x) if x < 0.0 => format!("{what} is negative ({v}); steps count from 0"),
            Some(_) => format!("{what} must be a whole number of steps, got {v}"),
            None => format!("{what} must be a number of steps, got {v}"),
        };
        Err(RecordingError::Format(InputError::field(field, message)))
    };
    for (field, what) in [("end_step", "the end step"), ("at_step", "the shown step")] {
        if let Some(v) = value.get(field) {
            check(field.to_owned(), what, v)?;
        }
    }
    if let Some(entries) = value.get("journal").and_then(serde_json::Value::as_array) {
        for (i, e) in entries.iter().enumerate() {
            if let Some(v) = e.get("step") {
                check(
                    format!("journal[{i}].step"),
                    &format!("journal entry {}'s step", i + 1),
                    v,
                )?;
            }
        }
    }
    Ok(())
}

/// An input's numbers within what the session accepts (the session checks them again when
/// they are applied).
fn check_input(input: &Input) -> Result<(), InputError> {
    use crate::control::{CHANNELS, FmrlcGains, RicGains, check_gain};
    use crate::interactive::limits;
    let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
    match input {
        Input::FlyTo {
            position_m,
            gripper_rpy_rad,
            q_goal,
            duration_s,
        } => {
            if !(finite(position_m) && finite(gripper_rpy_rad) && finite(q_goal)) {
                return Err(InputError::field(
                    "fly_to",
                    "the target's numbers must be finite",
                ));
            }
            if q_goal.iter().any(|x| x.abs() > 1e3) {
                return Err(InputError::field(
                    "fly_to.q_goal",
                    "the goal's coordinates must be within 1000 m (rad)",
                ));
            }
            if !(duration_s.is_finite() && (0.5..=60.0).contains(duration_s)) {
                return Err(InputError::field(
                    "fly_to.duration_s",
                    format!("must be in [0.5, 60] s, got {duration_s}"),
                ));
            }
        }
        Input::Pick { tolerance_m }
            if !(tolerance_m.is_finite() && (0.0..=10.0).contains(tolerance_m)) =>
        {
            return Err(InputError::field(
                "pick.tolerance_m",
                format!("must be in [0, 10] m, got {tolerance_m}"),
            ));
        }
        Input::PayloadMass { mass_kg } => limits::payload_mass(*mass_kg)?,
        Input::Mixer { model: Some(m) } => limits::mixer(m)?,
        Input::Compare { kinds } if kinds.is_empty() => {
            return Err(InputError::field(
                "compare.kinds",
                "choose at least one controller",
            ));
        }
        Input::Focus { vehicle } if *vehicle >= crate::control::ControllerKind::all().len() => {
            return Err(InputError::field(
                "focus.vehicle",
                format!(
                    "must be in 0..{} (one per controller), got {vehicle}",
                    crate::control::ControllerKind::all().len()
                ),
            ));
        }
        Input::BaselineGain {
            controller,
            name,
            value,
        } => crate::control::check_baseline_gain(*controller, name, *value)?,
        Input::DeclaredGain { name, value, .. } if !value.is_finite() => {
            return Err(InputError::field(
                format!("gain.{name}"),
                format!("must be a finite number, got {value}"),
            ));
        }
        Input::RicGain {
            channel,
            name,
            value,
        } => {
            if *channel >= CHANNELS.len() || !RicGains::NAMES.contains(&name.as_str()) {
                return Err(format!(
                    "RIC gain `{name}` of channel {channel}: the channel must be 0..8, the name one of {}",
                    RicGains::NAMES.join(", ")
                )
                .into());
            }
            check_gain(*channel, name, *value, RicGains::must_be_positive(name))?;
        }
        Input::FmrlcGain {
            channel,
            name,
            value,
        } => {
            if *channel >= CHANNELS.len() || !FmrlcGains::NAMES.contains(&name.as_str()) {
                return Err(format!(
                    "FMRLC gain `{name}` of channel {channel}: the channel must be 0..8, the name one of {}",
                    FmrlcGains::NAMES.join(", ")
                )
                .into());
            }
            check_gain(*channel, name, *value, FmrlcGains::must_be_positive(name))?;
        }
        Input::Push { anchor_world_m, .. } if !finite(anchor_world_m) => {
            return Err(InputError::field(
                "push.anchor_world_m",
                "the push's anchor must be finite",
            ));
        }
        // The session's own ranges.
        Input::Wind { mean_m_s } => limits::wind(mean_m_s)?,
        Input::Turbulence { wind20_m_s } => limits::turbulence(*wind20_m_s)?,
        Input::Noise { scale } => limits::noise_scale(*scale)?,
        Input::Delay { ms } => limits::delay_ms(*ms)?,
        Input::Rotor {
            rotor,
            effectiveness,
        } => {
            limits::rotor_fault(*rotor, *effectiveness, 0.0)?;
        }
        _ => {}
    }
    Ok(())
}
