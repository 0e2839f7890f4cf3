//! Scenario files (TOML): start state, timed end-effector waypoints, payload events,
//! controller and gain overrides, parameter overrides, plant and control rates, duration.
//!
//! A scenario is checked completely before a run: every field's range, the order of times,
//! and every waypoint through the inverse kinematics (reachable with the arm below the body,
//! within the joint limits, the vehicle above the ground). Errors name the file, the line and
//! the field, and say what is allowed.

mod check;

use crate::control::{
    CascadeSettings, Controller, ControllerKind, FmrlcConfig, PidGains, RicConfig, Se3Gains,
};
use crate::disturbance::{Disturbances, DisturbancesFile};
use crate::input::{InputError, parse_toml};
use crate::kinematics::idx;
use crate::params::Params;
use crate::plant::{Plant, PlantState};
use crate::rotors::{Mixer, RotorModel};
use crate::simulation::{MixerModel, PayloadEvent, ReferencePlan, Simulation};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// Plant, controller and logging rates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Rates {
    /// Plant (RK4) step, s.
    pub plant_dt_s: f64,
    /// RIC period, s (a whole multiple of the plant step).
    pub ric_dt_s: f64,
    /// FMRLC and direct fuzzy period T_f, s.
    pub fmrlc_dt_s: f64,
    /// The geometric controller's period, s.
    pub se3_dt_s: f64,
    /// The cascaded PID's period, s.
    pub pid_dt_s: f64,
    /// Recording period of the CSV and the figures, s.
    pub log_dt_s: f64,
}

impl Default for Rates {
    fn default() -> Self {
        Self {
            plant_dt_s: 0.001,
            ric_dt_s: 0.001,
            fmrlc_dt_s: 0.01,
            se3_dt_s: 0.001,
            pid_dt_s: 0.001,
            log_dt_s: 0.01,
        }
    }
}

impl Rates {
    /// The period of a controller, s.
    pub fn period_s(&self, kind: ControllerKind) -> f64 {
        match kind {
            ControllerKind::Ric => self.ric_dt_s,
            ControllerKind::Fmrlc | ControllerKind::Dflc => self.fmrlc_dt_s,
            ControllerKind::Se3 => self.se3_dt_s,
            ControllerKind::Pid => self.pid_dt_s,
            ControllerKind::Custom(_) => kind.registered_period_s().unwrap_or(self.ric_dt_s),
        }
    }
}

/// The start state: hovering at rest.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Start {
    /// Body position (X, Y, Z), m.
    pub position_m: [f64; 3],
    /// Yaw psi, rad.
    pub yaw_rad: f64,
    /// Joint 1, rad.
    pub theta1_rad: f64,
    /// Joint 2, rad.
    pub theta2_rad: f64,
}

impl Default for Start {
    fn default() -> Self {
        Self {
            position_m: [0.0, 0.0, 1.0],
            yaw_rad: 0.0,
            theta1_rad: std::f64::consts::FRAC_PI_2,
            theta2_rad: 0.0,
        }
    }
}

/// A move of the end effector to a pose, from `start_s` to `end_s`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Waypoint {
    /// When the move starts, s.
    pub start_s: f64,
    /// When the end effector arrives, s.
    pub end_s: f64,
    /// End-effector position, m.
    pub ee_position_m: [f64; 3],
    /// Gripper roll, pitch, yaw relative to the hanging home pose, rad.
    pub gripper_rpy_rad: [f64; 3],
}

/// A payload event as written in a file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventSpec {
    /// When, s.
    pub time_s: f64,
    /// `pick` or `place`.
    pub action: String,
    /// The payload's mass for `pick`, kg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
}

/// Optional overrides of one RIC channel's gains.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RicOverride {
    /// kp.
    pub kp: Option<f64>,
    /// kd.
    pub kd: Option<f64>,
    /// kp_i.
    pub kp_i: Option<f64>,
    /// kd_i.
    pub kd_i: Option<f64>,
    /// ki_i.
    pub ki_i: Option<f64>,
    /// tau_c.
    pub tau_c: Option<f64>,
}

/// Optional overrides of one FMRLC channel's gains.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FmrlcOverride {
    /// g_e.
    pub g_e: Option<f64>,
    /// g_c.
    pub g_c: Option<f64>,
    /// g_u.
    pub g_u: Option<f64>,
    /// g_ye.
    pub g_ye: Option<f64>,
    /// g_yc.
    pub g_yc: Option<f64>,
    /// g_p.
    pub g_p: Option<f64>,
    /// w_m, rad/s.
    pub omega_m_rad_s: Option<f64>,
    /// zeta_m.
    pub zeta_m: Option<f64>,
}

/// Optional overrides of the cascade settings.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CascadeOverride {
    /// Desired tilt limit, rad.
    pub max_tilt_rad: Option<f64>,
}

/// The controller's mixer model, when it differs from the plant's rotors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MixerOverride {
    /// KF1..KF4 the mixer assumes, N s^2.
    pub thrust_coefficients_n_s2: [f64; 4],
    /// KM1..KM4 the mixer assumes, N m s^2.
    pub drag_coefficients_n_m_s2: [f64; 4],
}

/// The controller's mixer for a plant's rotors: built from the given coefficients (identified
/// ones; the plant's arm length, inertia and limit kept) or from the plant's own. `None` if
/// `G~` is singular (never for positive coefficients).
pub fn mixer_for(plant: &RotorModel, model: Option<&MixerOverride>) -> Option<(Mixer, MixerModel)> {
    match model {
        Some(m) => {
            let assumed = RotorModel {
                kf: m.thrust_coefficients_n_s2,
                km: m.drag_coefficients_n_m_s2,
                ..plant.clone()
            };
            let given = MixerModel::Given {
                thrust_coefficients_n_s2: m.thrust_coefficients_n_s2,
                drag_coefficients_n_m_s2: m.drag_coefficients_n_m_s2,
            };
            Some((Mixer::new(&assumed)?, given))
        }
        None => Some((Mixer::new(plant)?, MixerModel::Plant)),
    }
}

/// A scenario file as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// A title.
    #[serde(default)]
    pub name: String,
    /// The vehicle: a built-in's name or a file (a URDF or a vehicle file) relative to the
    /// scenario (default the paper's; closed-loop runs fly only the paper's in this version).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<String>,
    /// How long the run lasts, s.
    pub duration_s: f64,
    /// The controller `qms run` uses without `--controller`: `ric`, `fmrlc`, `dflc`, `se3`,
    /// `pid` or a registered one.
    #[serde(default = "default_controller")]
    pub controller: String,
    /// Rates.
    #[serde(default)]
    pub rates: Rates,
    /// Start state.
    #[serde(default)]
    pub start: Start,
    /// End-effector moves, in time order.
    #[serde(default)]
    pub waypoints: Vec<Waypoint>,
    /// Payload events, in time order.
    #[serde(default)]
    pub events: Vec<EventSpec>,
    /// Plant parameter overrides (the fields of a parameter file).
    #[serde(default)]
    pub params: Params,
    /// RIC gain overrides per channel (`x`, `y`, `z`, `phi`, `theta`, `psi`, `theta1`,
    /// `theta2`).
    #[serde(default)]
    pub ric: BTreeMap<String, RicOverride>,
    /// FMRLC gain overrides per channel.
    #[serde(default)]
    pub fmrlc: BTreeMap<String, FmrlcOverride>,
    /// The geometric controller's gains (each one left out keeps its default).
    #[serde(default)]
    pub se3: Se3Gains,
    /// The cascaded PID's gains (each one left out keeps its default).
    #[serde(default)]
    pub pid: PidGains,
    /// Cascade overrides.
    #[serde(default)]
    pub cascade: CascadeOverride,
    /// The mixer's rotor model, when it is not the plant's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mixer: Option<MixerOverride>,
    /// Wind, turbulence, gusts, pushes (none: the paper's undisturbed flight).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub disturbances: Option<DisturbancesFile>,
}

/// The edits a front end makes to a scenario file before it is checked (the command line's
/// flags, a sweep's axes); [`Scenario::check`] checks the result once.
impl ScenarioFile {
    /// Parse scenario text (syntax and types only; [`Scenario::check`] checks the values).
    /// `file` labels errors.
    pub fn parse(text: &str, file: Option<&Path>) -> Result<ScenarioFile, InputError> {
        parse_toml(text, file)
    }

    /// The scenario cut at `duration_s`: that length, and only the moves, gusts and pushes
    /// that end, the payload events and faults that happen by then (a place whose pick was
    /// cut goes with it).
    pub fn cut_at(&mut self, duration_s: f64) {
        self.duration_s = duration_s;
        self.waypoints.retain(|w| w.end_s <= duration_s);
        self.events.retain(|e| e.time_s <= duration_s);
        if self.events.first().is_some_and(|e| e.action == "place") {
            self.events.clear();
        }
        if let Some(d) = &mut self.disturbances {
            d.gusts.retain(|g| g.start_s + g.duration_s <= duration_s);
            d.pushes.retain(|p| p.start_s + p.duration_s <= duration_s);
            d.faults.retain(|f| f.start_s <= duration_s);
        }
    }

    /// The file as TOML text ([`ScenarioFile::parse`] reads it back).
    pub fn to_toml(&self) -> Result<String, String> {
        toml::to_string(self).map_err(|e| format!("the scenario cannot be written as TOML: {e}"))
    }

    /// The `[disturbances]` section, created empty when the file has none.
    pub fn disturbances_mut(&mut self) -> &mut DisturbancesFile {
        self.disturbances
            .get_or_insert_with(DisturbancesFile::default)
    }

    /// The mass of every pick, kg; 0 removes the payload events (nothing to pick).
    pub fn set_payload_kg(&mut self, mass_kg: f64) {
        if mass_kg == 0.0 {
            self.events.clear();
        } else {
            for e in &mut self.events {
                if e.action == "pick" {
                    e.mass_kg = Some(mass_kg);
                }
            }
        }
    }
}

fn default_controller() -> String {
    "ric".to_owned()
}

/// A checked scenario, ready to build simulations from.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The file's contents.
    pub file: ScenarioFile,
    /// The default controller.
    pub controller: ControllerKind,
    /// The desired trajectory (waypoints through the inverse kinematics).
    pub plan: ReferencePlan,
    /// Payload events.
    pub events: Vec<PayloadEvent>,
    /// RIC gains with overrides applied.
    pub ric: RicConfig,
    /// FMRLC gains with overrides applied.
    pub fmrlc: FmrlcConfig,
    /// The geometric controller's gains.
    pub se3: Se3Gains,
    /// The cascaded PID's gains.
    pub pid: PidGains,
    /// Cascade settings.
    pub cascade: CascadeSettings,
    /// The disturbances, checked (none: the paper's undisturbed flight).
    pub disturbances: Option<Disturbances>,
}

/// Joint inertias about each joint at home (fixed base), kg m^2: the scale of the default
/// joint gains (see [`RicConfig::table2`]).
pub fn joint_inertias_at_home(params: &Params) -> [f64; 2] {
    let a = &params.arm;
    let (l1, l2) = (a.link1_length_m, a.link2_length_m);
    let j2 = a.link2_mass_kg * l2 * l2 / 3.0;
    let j1 =
        a.link1_mass_kg * l1 * l1 / 3.0 + a.link2_mass_kg * (l1 * l1 + l1 * l2 + l2 * l2 / 3.0);
    [j1, j2]
}

impl Scenario {
    /// Parse and check scenario text. `file` labels errors.
    pub fn from_toml_str(text: &str, file: Option<&Path>) -> Result<Scenario, InputError> {
        let mut parsed = ScenarioFile::parse(text, file)?;
        // A vehicle file is relative to the scenario.
        if let (Some(v), Some(dir)) = (&parsed.vehicle, file.and_then(Path::parent))
            && crate::vehicle::builtin::builtin(v).is_none()
            && Path::new(v).is_relative()
            && dir.join(v).exists()
        {
            parsed.vehicle = Some(dir.join(v).display().to_string());
        }
        Self::check(parsed).map_err(|e| e.located(text, file))
    }

    /// Read and check a scenario file.
    pub fn load(path: &Path) -> Result<Scenario, InputError> {
        Self::from_toml_str(&crate::input::read_text(path)?, Some(path))
    }

    /// The built-in paper scenario (the text of `assets/scenarios/paper.toml`).
    pub fn paper() -> Scenario {
        Self::from_toml_str(PAPER_SCENARIO, None).expect("the built-in scenario is valid")
    }

    /// A soak and benchmark scenario of any length: the paper's start, then `moves` moves of
    /// the end effector, each 0.5 s long and one per second, back and forth between the
    /// hanging home pose (0, 0, 0.815) m and (0.05, 0.03, 0.83) m with a gripper yaw of 0.1 rad;
    /// `moves + 5` s long. The text goes through the same check as a file.
    pub fn shuttle_text(moves: usize) -> String {
        use std::fmt::Write as _;
        let mut text = format!(
            "name = \"shuttle, {moves} moves\"\nduration_s = {}.0\n",
            moves + 5
        );
        for i in 0..moves {
            let (p, yaw) = if i % 2 == 0 {
                ("[0.05, 0.03, 0.83]", 0.1)
            } else {
                ("[0.0, 0.0, 0.815]", 0.0)
            };
            let _ = write!(
                text,
                "[[waypoints]]\nstart_s = {}.0\nend_s = {}.5\nee_position_m = {p}\ngripper_rpy_rad = [0.0, 0.0, {yaw:?}]\n",
                i + 1,
                i + 1
            );
        }
        text
    }

    /// [`Scenario::shuttle_text`] checked.
    pub fn shuttle(moves: usize) -> Scenario {
        Self::from_toml_str(&Self::shuttle_text(moves), None).expect("the shuttle is valid")
    }

    /// Check a parsed file, section by section ([`check`]); the first problem found is
    /// returned.
    pub fn check(file: ScenarioFile) -> Result<Scenario, InputError> {
        check::scenario(file)
    }

    /// The start state of the plant.
    pub fn start_state(&self) -> PlantState {
        let s = &self.file.start;
        let mut st =
            PlantState::hovering_at(s.position_m[0], s.position_m[1], s.position_m[2], s.yaw_rad);
        st.q[idx::THETA1] = s.theta1_rad;
        st.q[idx::THETA2] = s.theta2_rad;
        st
    }

    /// The closed-loop system with `kind` (and, if given, a mixer model overriding the
    /// scenario's: identified coefficients).
    pub fn simulation(
        &self,
        kind: ControllerKind,
        mixer_override: Option<&MixerOverride>,
    ) -> Simulation {
        let mut plant = Plant::new(self.plant_params()).expect("checked");
        if self.disturbances.is_some() {
            plant = plant.with_drag();
        }
        let rates = &self.file.rates;
        let period = rates.period_s(kind);
        let controller = Controller::new(
            kind,
            crate::control::Gains {
                ric: self.ric,
                fmrlc: self.fmrlc,
                se3: self.se3,
                pid: self.pid,
            },
            self.cascade,
            period,
            crate::dynamics::Multibody::new(&self.file.params),
        );
        let (mixer, mixer_model) =
            mixer_for(&plant.rotors, mixer_override.or(self.file.mixer.as_ref()))
                .expect("positive coefficients give an invertible G~");
        Simulation {
            plant,
            controller,
            mixer,
            mixer_model,
            plan: self.plan.clone(),
            events: self.events.clone(),
            plant_dt_s: rates.plant_dt_s,
            control_every: (period / rates.plant_dt_s).round() as u64,
            disturbances: self.disturbances.clone(),
            start: self.start_state(),
            total_steps: self.total_steps(),
            log_every: self.log_every(),
        }
    }

    /// The plant's true parameters: the file's, with the masses and the body inertia scaled
    /// by `[disturbances.uncertainty]` (the controller keeps the file's nominal ones).
    pub fn plant_params(&self) -> crate::params::Params {
        let mut p = self.file.params.clone();
        if let Some(d) = &self.disturbances {
            let u = d.uncertainty;
            if u.mass_scale != 1.0 {
                p.quadrotor.mass_kg *= u.mass_scale;
                p.arm.link0_mass_kg *= u.mass_scale;
                p.arm.link1_mass_kg *= u.mass_scale;
                p.arm.link2_mass_kg *= u.mass_scale;
            }
            if u.inertia_scale != 1.0 {
                p.quadrotor.inertia_xx_kg_m2 *= u.inertia_scale;
                p.quadrotor.inertia_yy_kg_m2 *= u.inertia_scale;
                p.quadrotor.inertia_zz_kg_m2 *= u.inertia_scale;
            }
        }
        p
    }

    /// A gain of the geometric or PID controller as the scenario sets it.
    pub fn baseline_gain(&self, kind: ControllerKind, name: &str) -> Option<f64> {
        crate::control::baseline_gain_of(&self.se3, &self.pid, kind, name)
    }

    /// Plant steps in the run.
    pub fn total_steps(&self) -> u64 {
        (self.file.duration_s / self.file.rates.plant_dt_s).round() as u64
    }

    /// Plant steps per log sample.
    pub fn log_every(&self) -> u64 {
        (self.file.rates.log_dt_s / self.file.rates.plant_dt_s).round() as u64
    }
}

/// The paper scenario, built in (identical to `assets/scenarios/paper.toml`).
pub const PAPER_SCENARIO: &str = include_str!("../../assets/scenarios/paper.toml");
