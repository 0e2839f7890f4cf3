//! An interactive session on the simulation core, for front ends (the app) and their tests:
//! real-time stepping decoupled from the frame rate, a draggable end-effector target with a
//! live inverse-kinematics preview, pick and place with a tolerance, run-time controller
//! switching without a jump, live gain edits, reset, and a rolling history for plots; one
//! vehicle, or several controllers side by side in the same world (compare mode).
//!
//! Everything here is GUI-free; a front end reads the session's state and calls its methods.

use crate::control::{ControllerKind, FmrlcConfig, FmrlcGains, RicConfig, RicGains, check_gain};
use crate::frames::Vec3;
use crate::kinematics::{IkSolution, idx};
use crate::run::Sample;
use crate::scenario::Scenario;
use std::collections::VecDeque;

mod disturbances;
mod journal;
pub mod limits;
mod mixer;
mod snapshot;
mod vehicle;
pub use crate::simulation::Clock;
pub use disturbances::LIVE_GUST;
pub use journal::{Entry, Input};
pub use snapshot::{Snapshot, replay};
pub use vehicle::{LOG_PERIOD_S, Vehicle};

/// Where the user wants the end effector, and what the inverse kinematics says of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// End-effector position, m.
    pub position_m: [f64; 3],
    /// Gripper roll, pitch, yaw, rad.
    pub gripper_rpy_rad: [f64; 3],
    /// The chosen inverse-kinematics solution, if the pose is reachable.
    pub solution: Option<IkSolution>,
    /// Why not, otherwise.
    pub problem: Option<String>,
}

/// Rolling history of recorded samples (for live plots).
#[derive(Clone, Debug, Default)]
pub struct History {
    /// Oldest first.
    pub samples: VecDeque<Sample>,
    /// How many seconds are kept.
    pub window_s: f64,
}

/// The interactive session: a shared world (the scenario, the target, time, the user's
/// settings) and one vehicle, or several flying in lockstep in compare mode (one per
/// controller, each with its own plant, all meeting the same disturbances). The vehicle the
/// user looks at and edits is [`Session::focused`].
#[derive(Clone, Debug)]
pub struct Session {
    /// The scenario it started from.
    pub scenario: Scenario,
    /// The vehicles (one unless comparing), in the order RIC, FMRLC, direct fuzzy when
    /// comparing.
    pub vehicles: Vec<Vehicle>,
    /// Which vehicle the user looks at and edits.
    pub focus: usize,
    /// The end-effector target.
    pub target: Target,
    /// Duration of a move to a new target, s.
    pub move_duration_s: f64,
    /// Pick tolerance: the gripper must be this close to the payload, m.
    pub pick_tolerance_m: f64,
    /// Whether time advances.
    pub playing: bool,
    /// Simulated seconds per real second (0.1 to 10).
    pub time_scale: f64,
    /// The last message for the user (what a pick, place or edit did).
    pub message: String,
    /// The front end's clock for timing the controllers (none: not timed).
    pub clock: Option<Clock>,
    /// How many seconds the plots' history of a vehicle keeps (new vehicles of compare mode
    /// too; infinite keeps the whole run).
    pub history_window_s: f64,
    /// Real time not yet simulated, s.
    accumulator_s: f64,
    /// Session steps taken (every vehicle's plant step at once; the vehicles' own counters
    /// stop when they crash): the clock of the journal and the timeline.
    steps: u64,
    /// The inputs applied so far ([`Session::journal`]).
    journal: Vec<Entry>,
    /// Which session this is: a fresh one (new, reset, another scenario) has a new epoch,
    /// so a timeline knows its snapshots no longer apply.
    epoch: u64,
}

/// The next session's epoch.
static NEXT_EPOCH: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// The most plant steps one call to [`Session::advance`] takes (keeps a frame bounded: 10x
/// real time at 60 fps is 167 steps of 1 ms).
pub const MAX_STEPS_PER_ADVANCE: usize = 400;

/// How many seconds the plot history keeps.
const HISTORY_WINDOW_S: f64 = 30.0;

impl Session {
    /// A session on `scenario` with the controller it names.
    pub fn new(scenario: Scenario) -> Self {
        let kind = scenario.controller;
        let vehicle = Vehicle::new(&scenario, kind, HISTORY_WINDOW_S);
        let ee = vehicle.sim.ee_actual(&vehicle.state);
        let mut s = Self {
            scenario,
            vehicles: vec![vehicle],
            focus: 0,
            target: Target {
                position_m: ee.position,
                gripper_rpy_rad: ee.gripper_rpy,
                solution: None,
                problem: None,
            },
            move_duration_s: 4.0,
            pick_tolerance_m: 0.05,
            playing: true,
            time_scale: 1.0,
            message: String::new(),
            clock: None,
            history_window_s: HISTORY_WINDOW_S,
            accumulator_s: 0.0,
            steps: 0,
            journal: Vec::new(),
            epoch: NEXT_EPOCH.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        };
        s.preview_target(s.target.position_m, s.target.gripper_rpy_rad);
        s
    }

    /// The vehicle the user looks at and edits (the only one unless comparing).
    pub fn focused(&self) -> &Vehicle {
        &self.vehicles[self.focus]
    }

    /// The focused vehicle, to change it.
    pub fn focused_mut(&mut self) -> &mut Vehicle {
        &mut self.vehicles[self.focus]
    }

    /// Session steps taken since the start (the journal's and the timeline's clock).
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The session's time, s: its steps times the plant step.
    pub fn time_s(&self) -> f64 {
        self.steps as f64 * self.focused().sim.plant_dt_s
    }

    /// Which session this is (a fresh one has a new epoch: new, reset, another scenario).
    pub fn epoch(&self) -> u64 {
        self.epoch
    }

    /// The number of steps an [`advance`](Session::advance) by `real_dt_s` takes, with the
    /// backlog bookkeeping (a front end that steps itself, as the timeline's replay does,
    /// calls this and then [`step_once`](Session::step_once) that many times).
    pub fn steps_due(&mut self, real_dt_s: f64) -> usize {
        if !self.playing || !self.any_running() {
            self.accumulator_s = 0.0;
            return 0;
        }
        let dt = self.focused().sim.plant_dt_s;
        self.accumulator_s += real_dt_s.clamp(0.0, 0.25) * self.time_scale.clamp(0.1, 10.0);
        let due =
            ((self.accumulator_s / dt + 1e-9).floor().max(0.0) as usize).min(MAX_STEPS_PER_ADVANCE);
        if due == MAX_STEPS_PER_ADVANCE {
            // Falling behind: drop the backlog rather than spiral.
            self.accumulator_s = 0.0;
        } else {
            self.accumulator_s -= due as f64 * dt;
        }
        due
    }

    /// Whether several vehicles fly.
    pub fn comparing(&self) -> bool {
        self.vehicles.len() > 1
    }

    /// Whether any vehicle still flies.
    pub fn any_running(&self) -> bool {
        self.vehicles.iter().any(Vehicle::running)
    }

    /// The controller period of `kind` in this scenario, s.
    fn period_of(&self, kind: ControllerKind) -> f64 {
        self.scenario.file.rates.period_s(kind)
    }

    /// Fly these controllers side by side (one vehicle each, in [`ControllerKind::ALL`]'s
    /// order), or one alone. At the scenario's start every vehicle starts fresh from it; later
    /// the new vehicles split off the focused one at this instant (its state, its gains, the
    /// controller switched without a jump), so all of them start from the same moment. A
    /// vehicle already flying a chosen controller keeps flying.
    pub fn set_compare(&mut self, kinds: &[ControllerKind]) -> Result<(), String> {
        let chosen: Vec<ControllerKind> = ControllerKind::all()
            .into_iter()
            .filter(|k| kinds.contains(k))
            .collect();
        if chosen.is_empty() {
            return Err("compare: choose at least one controller".into());
        }
        let focused_kind = self.focused().kind;
        let at_start = self.focused().state.steps == 0;
        let mut vehicles = Vec::with_capacity(chosen.len());
        for kind in &chosen {
            if let Some(v) = self.vehicles.iter().find(|v| v.kind == *kind) {
                vehicles.push(v.clone());
            } else if at_start {
                let mut v = Vehicle::new(&self.scenario, *kind, self.history_window_s);
                let focused = &self.vehicles[self.focus];
                v.sim.controller.ric = focused.sim.controller.ric;
                v.sim.controller.fmrlc = focused.sim.controller.fmrlc;
                v.sim.controller = v.sim.controller.rebuilt();
                v.sim.disturbances = focused.sim.disturbances.clone();
                v.sim.plant = focused.sim.plant.clone();
                v.sim.mixer = focused.sim.mixer.clone();
                v.sim.mixer_model = focused.sim.mixer_model.clone();
                v.state.disturbance = focused.state.disturbance.clone();
                v.sim.plan = focused.sim.plan.clone();
                vehicles.push(v);
            } else {
                let mut v = self.vehicles[self.focus].clone();
                v.switch_controller(*kind, self.period_of(*kind));
                vehicles.push(v);
            }
        }
        self.focus = chosen.iter().position(|k| *k == focused_kind).unwrap_or(0);
        self.vehicles = vehicles;
        self.log(Input::Compare {
            kinds: chosen.clone(),
        });
        self.message = if self.comparing() {
            format!(
                "comparing {}",
                chosen
                    .iter()
                    .map(|k| k.name().to_uppercase())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        } else {
            format!("flying {} alone", chosen[0].name().to_uppercase())
        };
        Ok(())
    }

    /// Look at and edit vehicle `index`.
    pub fn focus_on(&mut self, index: usize) {
        if index < self.vehicles.len() && index != self.focus {
            self.focus = index;
            self.log(Input::Focus { vehicle: index });
        }
    }

    /// Back to the start of the scenario (each vehicle keeps its controller and gains, the
    /// focus stays): a fresh session (a new epoch) whose journal starts with the inputs that
    /// set it up so.
    pub fn reset(&mut self) {
        let keep = (self.move_duration_s, self.pick_tolerance_m, self.time_scale);
        let clock = self.clock;
        let window_s = self.history_window_s;
        let setup = self.setup_inputs();
        *self = Session::new(self.scenario.clone());
        self.history_window_s = window_s;
        self.vehicles[0].history.window_s = window_s;
        for input in &setup {
            // Each was accepted before on the same scenario.
            let _ = self.apply(input);
        }
        (self.move_duration_s, self.pick_tolerance_m, self.time_scale) = keep;
        self.clock = clock;
        self.message = "reset to the scenario's start".into();
    }

    /// Advance by `real_dt_s` of wall-clock time (scaled by `time_scale`), in whole plant
    /// steps, at most [`MAX_STEPS_PER_ADVANCE`]. Returns the steps taken.
    pub fn advance(&mut self, real_dt_s: f64) -> usize {
        let due = self.steps_due(real_dt_s);
        for taken in 0..due {
            self.step_once();
            if !self.any_running() {
                return taken + 1;
            }
        }
        due
    }

    /// One plant step of every vehicle (with its controller when due and the timed events),
    /// in lockstep. A push by hand on the focused vehicle applies the same force to every
    /// other one.
    pub fn step_once(&mut self) {
        if !self.any_running() {
            return;
        }
        self.steps += 1;
        let hand = self.hand_force();
        let focus = self.focus;
        let clock = self.clock;
        for (i, v) in self.vehicles.iter_mut().enumerate() {
            if i != focus
                && let Some(ds) = &mut v.state.disturbance
            {
                ds.hand_force = hand;
            }
            if let Some(said) = v.step_once(clock)
                && i == focus
            {
                self.message = said;
            }
        }
    }

    /// Set the target and run the inverse kinematics on it (no motion yet). Returns whether
    /// the pose is reachable.
    pub fn preview_target(&mut self, position_m: [f64; 3], gripper_rpy_rad: [f64; 3]) -> bool {
        self.target.position_m = position_m;
        self.target.gripper_rpy_rad = gripper_rpy_rad;
        let g = &self.focused().sim.plant.multibody.geometry;
        let psi_hint = Some(self.focused().state.plant.q[idx::PSI]);
        let result = g.inverse_gripper(&Vec3::from(position_m), gripper_rpy_rad, psi_hint);
        let (solution, problem) = match result {
            Err(e) => (None, Some(e.to_string())),
            Ok(ik) => match ik.chosen_solution() {
                None => (None, ik.reason.clone()),
                Some(sol) => match self.focused().sim.plant.ground_contact(&sol.full_q()) {
                    Some(why) => (
                        None,
                        Some(format!("the vehicle would touch the ground: {why}")),
                    ),
                    None => (Some(*sol), None),
                },
            },
        };
        self.target.solution = solution;
        self.target.problem = problem;
        solution.is_some()
    }

    /// Fly every vehicle to the previewed target along a quintic of `move_duration_s`.
    /// Refused (with the reason) when the target is unreachable.
    pub fn commit_target(&mut self) -> Result<(), String> {
        let Some(sol) = self.target.solution else {
            let why = self
                .target
                .problem
                .clone()
                .unwrap_or_else(|| "no target".into());
            self.message = format!("target refused: {why}");
            return Err(why);
        };
        let (position_m, rpy) = (self.target.position_m, self.target.gripper_rpy_rad);
        self.fly_to(position_m, rpy, sol.q, self.move_duration_s);
        Ok(())
    }

    /// Fly every vehicle to the joint-space goal `q_goal` (`[X, Y, Z, psi, theta1, theta2]`)
    /// along a quintic of `duration_s` (clamped to [0.5, 60] s), showing the target
    /// `position_m`, `gripper_rpy_rad`.
    pub(super) fn fly_to(
        &mut self,
        position_m: [f64; 3],
        gripper_rpy_rad: [f64; 3],
        q_goal: [f64; 6],
        duration_s: f64,
    ) {
        let duration = duration_s.clamp(0.5, 60.0);
        for v in &mut self.vehicles {
            // Moves of the scenario that were still to come are dropped with the plan; its
            // timed payload events stay.
            v.sim.plan.retarget(v.state.plant.time_s, duration, q_goal);
        }
        self.log(Input::FlyTo {
            position_m,
            gripper_rpy_rad,
            q_goal,
            duration_s: duration,
        });
        self.message = format!("flying to the target in {duration:.1} s");
    }

    fn name_of(&self, v: &Vehicle) -> String {
        if self.comparing() {
            format!("{}: ", v.kind.name().to_uppercase())
        } else {
            String::new()
        }
    }

    /// Every vehicle picks its payload if its gripper is within the tolerance of it; the
    /// message says which did not and why. Ok when the focused vehicle picked.
    pub fn pick(&mut self) -> Result<(), String> {
        let tol = self.pick_tolerance_m;
        self.log(Input::Pick { tolerance_m: tol });
        let mut said = Vec::new();
        let mut focused = Ok(());
        for i in 0..self.vehicles.len() {
            let name = self.name_of(&self.vehicles[i]);
            let v = &mut self.vehicles[i];
            let result = if v.payload.carried {
                Err("the gripper already holds the payload".to_owned())
            } else {
                v.payload
                    .pick(&v.sim.plant.multibody, &mut v.state.plant, tol)
                    .map_err(|e| format!("pick refused: {e}"))
            };
            said.push(match &result {
                Ok(()) => format!("{name}picked {:.3} kg", v.payload.mass_kg),
                Err(e) => format!("{name}{e}"),
            });
            if i == self.focus {
                focused = result;
            }
        }
        self.message = said.join("; ");
        focused
    }

    /// The mass of every vehicle's resting payload, kg, in [0.01, 0.5] (a carried one keeps
    /// its mass: refused).
    pub fn set_payload_mass(&mut self, mass_kg: f64) -> Result<(), String> {
        limits::payload_mass(mass_kg)?;
        if self.vehicles.iter().any(|v| v.payload.carried) {
            return Err("payload: its mass can change only while it rests".into());
        }
        for v in &mut self.vehicles {
            v.payload.mass_kg = mass_kg;
        }
        self.log(Input::PayloadMass { mass_kg });
        Ok(())
    }

    /// Every vehicle places its payload where its gripper is. Ok when the focused vehicle
    /// placed.
    pub fn place(&mut self) -> Result<(), String> {
        self.log(Input::Place);
        let mut said = Vec::new();
        let mut focused = Ok(());
        for i in 0..self.vehicles.len() {
            let name = self.name_of(&self.vehicles[i]);
            let v = &mut self.vehicles[i];
            let result = v
                .payload
                .place(&v.sim.plant.multibody, &mut v.state.plant)
                .map_err(|e| format!("place refused: {e}"));
            said.push(match &result {
                Ok(()) => {
                    let p = v.payload.position_world_m;
                    format!("{name}placed at ({:.2}, {:.2}, {:.2}) m", p.x, p.y, p.z)
                }
                Err(e) => format!("{name}{e}"),
            });
            if i == self.focus {
                focused = result;
            }
        }
        self.message = said.join("; ");
        focused
    }

    /// Switch the focused vehicle's controller without a jump in the commands (see
    /// [`Vehicle::switch_controller`]). In compare mode the other vehicles keep theirs.
    pub fn switch_controller(&mut self, kind: ControllerKind) {
        if kind == self.focused().kind {
            return;
        }
        let period = self.period_of(kind);
        self.vehicles[self.focus].switch_controller(kind, period);
        self.log(Input::Controller { kind });
        self.message = format!("switched to {}", kind.name().to_uppercase());
    }

    /// Set one RIC gain (`kp`, `kd`, `kp_i`, `kd_i`, `ki_i`, `tau_c`) of a channel (0..8)
    /// of the focused vehicle's controller.
    pub fn set_ric_gain(&mut self, channel: usize, name: &str, value: f64) -> Result<(), String> {
        check_gain(channel, name, value, RicGains::must_be_positive(name))?;
        let g = self
            .focused_mut()
            .sim
            .controller
            .ric
            .gains
            .get_mut(channel)
            .ok_or("no such channel")?;
        *g.slot_mut(name)
            .ok_or_else(|| format!("unknown RIC gain `{name}`"))? = value;
        self.log(Input::RicGain {
            channel,
            name: name.into(),
            value,
        });
        Ok(())
    }

    /// Set one FMRLC gain (`g_e`, `g_c`, `g_u`, `g_ye`, `g_yc`, `g_p`, `omega_m_rad_s`,
    /// `zeta_m`) of a channel of the focused vehicle's controller.
    pub fn set_fmrlc_gain(&mut self, channel: usize, name: &str, value: f64) -> Result<(), String> {
        let c = &mut self.vehicles[self.focus].sim.controller;
        let g = c.fmrlc.gains.get_mut(channel).ok_or("no such channel")?;
        let slot = g
            .slot_mut(name)
            .ok_or_else(|| format!("unknown FMRLC gain `{name}`"))?;
        check_gain(channel, name, value, FmrlcGains::must_be_positive(name))?;
        *slot = value;
        // The reference models depend on w_m and zeta_m.
        *c = c.rebuilt();
        self.log(Input::FmrlcGain {
            channel,
            name: name.into(),
            value,
        });
        Ok(())
    }

    /// Set one gain of the focused vehicle's geometric (`se3`) or PID (`pid`) controller.
    pub fn set_baseline_gain(
        &mut self,
        kind: ControllerKind,
        name: &str,
        value: f64,
    ) -> Result<(), String> {
        self.focused_mut()
            .sim
            .controller
            .set_baseline_gain(kind, name, value)?;
        self.log(Input::BaselineGain {
            controller: kind,
            name: name.into(),
            value,
        });
        Ok(())
    }

    /// Set one gain the focused vehicle's registered controller declares (`controller` must
    /// be the one it flies).
    pub fn set_declared_gain(
        &mut self,
        controller: ControllerKind,
        name: &str,
        value: f64,
    ) -> Result<(), String> {
        let v = self.focused_mut();
        if v.kind != controller {
            return Err(format!(
                "the focused vehicle flies {}, not {}",
                v.kind.name(),
                controller.name()
            ));
        }
        v.sim.controller.set_declared_gain(name, value)?;
        self.log(Input::DeclaredGain {
            controller,
            name: name.into(),
            value,
        });
        Ok(())
    }

    /// Every vehicle's gains back to the scenario's.
    pub fn reset_gains(&mut self) {
        let (ric, fmrlc): (RicConfig, FmrlcConfig) = (self.scenario.ric, self.scenario.fmrlc);
        let (se3, pid) = (self.scenario.se3, self.scenario.pid);
        for v in &mut self.vehicles {
            let c = &mut v.sim.controller;
            c.ric = ric;
            c.fmrlc = fmrlc;
            c.se3 = se3;
            c.pid = pid;
            // Built afresh: a registered law comes back with the gains it was registered with.
            *c = crate::control::Controller::new(
                c.kind,
                c.gains(),
                c.cascade,
                c.period_s,
                c.model.clone(),
            );
        }
        self.log(Input::ResetGains);
        self.message = "gains reset to the scenario's".into();
    }
}
