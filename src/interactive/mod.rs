//! An interactive session on the simulation core, for front ends (the app) and their tests:
//! real-time stepping decoupled from the frame rate, a draggable end-effector target with a
//! live inverse-kinematics preview, pick and place with a tolerance, run-time controller
//! switching without a jump, live gain edits, reset, and a rolling history for plots.
//!
//! Everything here is GUI-free; a front end reads the session's state and calls its methods.

use crate::control::{
    ControllerKind, ControllerState, FmrlcConfig, FmrlcGains, RicConfig, RicGains, check_gain,
};
use crate::frames::Vec3;
use crate::kinematics::{IkSolution, Q, idx};
use crate::payload::Payload;
use crate::plant::SimStatus;
use crate::run::Sample;
use crate::scenario::Scenario;
use crate::simulation::{PayloadAction, SimState, Simulation};
use std::collections::VecDeque;

mod disturbances;
pub use disturbances::LIVE_GUST;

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

/// The interactive session.
#[derive(Clone, Debug)]
pub struct Session {
    /// The scenario it started from.
    pub scenario: Scenario,
    /// The closed-loop system (its plan and gains change as the user edits them).
    pub sim: Simulation,
    /// The state.
    pub state: SimState,
    /// The controller in use.
    pub kind: ControllerKind,
    /// The payload in the world.
    pub payload: Payload,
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
    /// History for the plots.
    pub history: History,
    /// Recent end-effector positions (for the fading trail), oldest first.
    pub trail: VecDeque<[f64; 3]>,
    /// The last message for the user (what a pick, place or edit did).
    pub message: String,
    /// Real time not yet simulated, s.
    accumulator_s: f64,
    events_seen: usize,
    record_every: u64,
}

/// The most plant steps one call to [`Session::advance`] takes (keeps a frame bounded: 10x
/// real time at 60 fps is 167 steps of 1 ms).
pub const MAX_STEPS_PER_ADVANCE: usize = 400;

impl Session {
    /// A session on `scenario` with the controller it names.
    pub fn new(scenario: Scenario) -> Self {
        let kind = scenario.controller;
        let sim = scenario.simulation(kind, None);
        let state = sim.initial_state(scenario.start_state());
        let payload_at = first_pick_position(&scenario, &sim);
        let mass = scenario
            .events
            .iter()
            .find_map(|e| match e.action {
                PayloadAction::Pick { mass_kg } => Some(mass_kg),
                PayloadAction::Place => None,
            })
            .unwrap_or(0.15);
        let ee = sim.ee_actual(&state);
        let mut s = Self {
            record_every: (0.02 / sim.plant_dt_s).round().max(1.0) as u64,
            scenario,
            sim,
            state,
            kind,
            payload: Payload::resting(mass, payload_at),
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
            history: History {
                samples: VecDeque::new(),
                window_s: 30.0,
            },
            trail: VecDeque::new(),
            message: String::new(),
            accumulator_s: 0.0,
            events_seen: 0,
        };
        s.preview_target(s.target.position_m, s.target.gripper_rpy_rad);
        s.record();
        s
    }

    /// Back to the start of the scenario (gains and controller kept).
    pub fn reset(&mut self) {
        let ric = self.sim.controller.ric;
        let fmrlc = self.sim.controller.fmrlc;
        let kind = self.kind;
        let keep = (self.move_duration_s, self.pick_tolerance_m, self.time_scale);
        *self = Session::new(self.scenario.clone());
        self.sim = self.scenario.simulation(kind, None);
        self.sim.controller.ric = ric;
        self.sim.controller.fmrlc = fmrlc;
        self.kind = kind;
        self.state = self.sim.initial_state(self.scenario.start_state());
        (self.move_duration_s, self.pick_tolerance_m, self.time_scale) = keep;
        self.history.samples.clear();
        self.record();
        self.message = "reset to the scenario's start".into();
    }

    /// Advance by `real_dt_s` of wall-clock time (scaled by `time_scale`), in whole plant
    /// steps, at most [`MAX_STEPS_PER_ADVANCE`]. Returns the steps taken.
    pub fn advance(&mut self, real_dt_s: f64) -> usize {
        if !self.playing || !self.state.plant.status.is_running() {
            self.accumulator_s = 0.0;
            return 0;
        }
        let dt = self.sim.plant_dt_s;
        self.accumulator_s += real_dt_s.clamp(0.0, 0.25) * self.time_scale.clamp(0.1, 10.0);
        let mut steps = 0;
        while self.accumulator_s >= dt * (1.0 - 1e-9) && steps < MAX_STEPS_PER_ADVANCE {
            self.step_once();
            self.accumulator_s -= dt;
            steps += 1;
            if !self.state.plant.status.is_running() {
                break;
            }
        }
        if steps == MAX_STEPS_PER_ADVANCE {
            // Falling behind: drop the backlog rather than spiral.
            self.accumulator_s = 0.0;
        }
        steps
    }

    /// One plant step (with the controller when due and the timed events).
    pub fn step_once(&mut self) {
        if !self.state.plant.status.is_running() {
            return;
        }
        self.sim.step(&mut self.state);
        self.sync_events();
        if self.state.steps.is_multiple_of(self.record_every) {
            self.record();
        }
        if let SimStatus::Crashed { reason, .. } | SimStatus::Diverged { reason, .. } =
            &self.state.plant.status
        {
            self.message = format!("stopped: {reason}. Press reset.");
        }
    }

    fn sync_events(&mut self) {
        while self.events_seen < self.state.event_log.len() {
            let ev = &self.state.event_log[self.events_seen];
            match (&ev.action, &ev.error) {
                (PayloadAction::Pick { .. }, None) => {
                    self.payload.carried = true;
                    self.message = format!("t = {:.2} s: scenario pick", ev.time_s);
                }
                (PayloadAction::Place, None) => {
                    self.payload.carried = false;
                    self.payload.position_world_m = Vec3::from(ev.gripper_position_m);
                    self.message = format!("t = {:.2} s: scenario place", ev.time_s);
                }
                (_, Some(e)) => {
                    self.message = format!("t = {:.2} s: scenario event skipped: {e}", ev.time_s)
                }
            }
            self.events_seen += 1;
        }
    }

    fn record(&mut self) {
        let sample = crate::run::sample_of(&self.sim, &self.state);
        let t = sample.time_s;
        self.history.samples.push_back(sample);
        while self
            .history
            .samples
            .front()
            .is_some_and(|s| s.time_s < t - self.history.window_s)
        {
            self.history.samples.pop_front();
        }
        let ee = [sample.ee[0], sample.ee[1], sample.ee[2]];
        self.trail.push_back(ee);
        while self.trail.len() > 500 {
            self.trail.pop_front();
        }
    }

    /// Set the target and run the inverse kinematics on it (no motion yet). Returns whether
    /// the pose is reachable.
    pub fn preview_target(&mut self, position_m: [f64; 3], gripper_rpy_rad: [f64; 3]) -> bool {
        self.target.position_m = position_m;
        self.target.gripper_rpy_rad = gripper_rpy_rad;
        let g = &self.sim.plant.multibody.geometry;
        let psi_hint = Some(self.state.plant.q[idx::PSI]);
        let result = g.inverse_gripper(&Vec3::from(position_m), gripper_rpy_rad, psi_hint);
        let (solution, problem) = match result {
            Err(e) => (None, Some(e.to_string())),
            Ok(ik) => match ik.chosen_solution() {
                None => (None, ik.reason.clone()),
                Some(sol) => match self.sim.plant.ground_contact(&sol.full_q()) {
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

    /// Fly to the previewed target along a quintic of `move_duration_s`. Refused (with the
    /// reason) when the target is unreachable.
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
        let duration = self.move_duration_s.clamp(0.5, 60.0);
        self.sim
            .plan
            .retarget(self.state.plant.time_s, duration, sol.q);
        // Moves of the scenario that were still to come are dropped with the plan; its timed
        // payload events stay.
        self.message = format!("flying to the target in {duration:.1} s");
        Ok(())
    }

    /// Pick the payload if the gripper is within the tolerance of it.
    pub fn pick(&mut self) -> Result<(), String> {
        if self.payload.carried {
            let m = "the gripper already holds the payload".to_owned();
            self.message = m.clone();
            return Err(m);
        }
        let tol = self.pick_tolerance_m;
        match self
            .payload
            .pick(&self.sim.plant.multibody, &mut self.state.plant, tol)
        {
            Ok(()) => {
                self.message = format!("picked {:.3} kg", self.payload.mass_kg);
                Ok(())
            }
            Err(e) => {
                self.message = format!("pick refused: {e}");
                Err(e.to_string())
            }
        }
    }

    /// Place the payload where the gripper is.
    pub fn place(&mut self) -> Result<(), String> {
        match self
            .payload
            .place(&self.sim.plant.multibody, &mut self.state.plant)
        {
            Ok(()) => {
                let p = self.payload.position_world_m;
                self.message = format!("placed at ({:.2}, {:.2}, {:.2}) m", p.x, p.y, p.z);
                Ok(())
            }
            Err(e) => {
                self.message = format!("place refused: {e}");
                Err(e.to_string())
            }
        }
    }

    /// Distance from the gripper to the payload, m (0 while carried).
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
    /// fuzzy: rule base shifted by the difference).
    pub fn switch_controller(&mut self, kind: ControllerKind) {
        if kind == self.kind {
            return;
        }
        let previous = self.state.output.channel_u;
        let mut controller = self.sim.controller.clone();
        controller.kind = kind;
        controller.period_s = match kind {
            ControllerKind::Ric => self.scenario.file.rates.ric_dt_s,
            _ => self.scenario.file.rates.fmrlc_dt_s,
        };
        let rebuilt = crate::control::Controller::new(
            kind,
            controller.ric,
            controller.fmrlc,
            controller.cascade,
            controller.period_s,
        );
        let mut cstate = rebuilt.initial_state();
        // Probe the fresh controller at the current state, then shift it to match.
        let mut probe = cstate.clone();
        let setpoint = self.sim.plan.sample(self.state.plant.time_s);
        let out = rebuilt.step(
            &mut probe,
            &setpoint,
            &self.state.plant.q,
            &self.state.plant.dq,
            Default::default(),
        );
        match &mut cstate {
            ControllerState::Ric(ch) => {
                for c in 0..8 {
                    let g = &rebuilt.ric.gains[c];
                    let mismatch = previous[c] - out.channel_u[c];
                    ch[c].y_m = self.state.plant.q[c];
                    ch[c].dy_m = self.state.plant.dq[c];
                    ch[c].initialized = true;
                    if g.ki_i > 0.0 {
                        ch[c].integral = mismatch / g.ki_i;
                    }
                }
            }
            ControllerState::Fuzzy(ch) => {
                for c in 0..8 {
                    let g_u = rebuilt.fmrlc.gains[c].g_u;
                    let mismatch = previous[c] - out.channel_u[c];
                    for row in ch[c].rules.iter_mut() {
                        for v in row.iter_mut() {
                            *v = (*v + mismatch).clamp(-g_u, g_u);
                        }
                    }
                }
            }
        }
        self.sim.controller = rebuilt;
        self.sim.control_every = (self.sim.controller.period_s / self.sim.plant_dt_s)
            .round()
            .max(1.0) as u64;
        self.state.controller = cstate;
        self.kind = kind;
        self.message = format!("switched to {}", kind.name().to_uppercase());
    }

    /// Set one RIC gain (`kp`, `kd`, `kp_i`, `kd_i`, `ki_i`, `tau_c`) of a channel (0..8).
    pub fn set_ric_gain(&mut self, channel: usize, name: &str, value: f64) -> Result<(), String> {
        check_gain(channel, name, value, RicGains::must_be_positive(name))?;
        let g = self
            .sim
            .controller
            .ric
            .gains
            .get_mut(channel)
            .ok_or("no such channel")?;
        *g.slot_mut(name)
            .ok_or_else(|| format!("unknown RIC gain `{name}`"))? = value;
        Ok(())
    }

    /// Set one FMRLC gain (`g_e`, `g_c`, `g_u`, `g_ye`, `g_yc`, `g_p`, `omega_m_rad_s`,
    /// `zeta_m`) of a channel.
    pub fn set_fmrlc_gain(&mut self, channel: usize, name: &str, value: f64) -> Result<(), String> {
        let c = &mut self.sim.controller;
        let g = c.fmrlc.gains.get_mut(channel).ok_or("no such channel")?;
        let slot = g
            .slot_mut(name)
            .ok_or_else(|| format!("unknown FMRLC gain `{name}`"))?;
        check_gain(channel, name, value, FmrlcGains::must_be_positive(name))?;
        *slot = value;
        // The reference models depend on w_m and zeta_m.
        *c = crate::control::Controller::new(c.kind, c.ric, c.fmrlc, c.cascade, c.period_s);
        Ok(())
    }

    /// Gains back to the scenario's.
    pub fn reset_gains(&mut self) {
        let c = &mut self.sim.controller;
        let (ric, fmrlc): (RicConfig, FmrlcConfig) = (self.scenario.ric, self.scenario.fmrlc);
        *c = crate::control::Controller::new(c.kind, ric, fmrlc, c.cascade, c.period_s);
        self.message = "gains reset to the scenario's".into();
    }

    /// The desired full q now.
    pub fn q_desired(&self) -> Q {
        self.sim.q_desired(&self.state)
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
    Vec3::from(sim.plant.multibody.geometry.forward(&q).position) - Vec3::new(0.0, 0.0, 0.0)
}
