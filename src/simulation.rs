//! The closed loop of the paper's Fig. 5 as one system: reference plan (waypoints through the
//! inverse kinematics, quintic trajectories) -> controller (zero-order hold at its own period)
//! -> mixer (eq. 43) -> plant (RK4 at the plant step), with timed payload events.
//!
//! [`Simulation`] holds no state; [`SimState`] holds everything that evolves, so several runs
//! can go side by side and a run can be replayed from a copied state.

use crate::control::{ControlOutput, Controller, ControllerState, SaturationFeedback, Setpoint};
use crate::disturbance::{DisturbanceState, Disturbances};
use crate::frames::wrap_angle;
use crate::kinematics::{EePose, Q};
use crate::payload;
use crate::plant::{ActuatorSaturation, Air, Plant, PlantInput, PlantState};
use crate::rotors::{Mixer, MixerOutput};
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

/// Which rotor model the controller's mixer uses.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "model", rename_all = "snake_case")]
pub enum MixerModel {
    /// The plant's own coefficients.
    Plant,
    /// Coefficients given separately (for example identified ones): the plant keeps its own.
    Given {
        /// KF1..KF4, N s^2.
        thrust_coefficients_n_s2: [f64; 4],
        /// KM1..KM4, N m s^2.
        drag_coefficients_n_m_s2: [f64; 4],
    },
}

/// The closed-loop system. Holds no state.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// The plant.
    pub plant: Plant,
    /// The controller.
    pub controller: Controller,
    /// The mixer (built from `mixer_model`).
    pub mixer: Mixer,
    /// Which rotor model the mixer was built from.
    pub mixer_model: MixerModel,
    /// The desired trajectory.
    pub plan: ReferencePlan,
    /// Timed payload events, in time order.
    pub events: Vec<PayloadEvent>,
    /// The plant step, s.
    pub plant_dt_s: f64,
    /// Plant steps per controller period.
    pub control_every: u64,
    /// Wind, turbulence, gusts and pushes, if the run has any (the plant then has drag).
    pub disturbances: Option<Disturbances>,
}

/// Everything that evolves in a closed-loop run.
#[derive(Clone, Debug, PartialEq)]
pub struct SimState {
    /// The plant.
    pub plant: PlantState,
    /// The controller.
    pub controller: ControllerState,
    /// The last controller output (held between controller steps).
    pub output: ControlOutput,
    /// The last mixer output.
    pub mixer_output: MixerOutput,
    /// The last plant step's actuator clamps.
    pub saturation: ActuatorSaturation,
    /// The desired trajectory at the last controller step.
    pub setpoint: Setpoint,
    /// Plant steps taken.
    pub steps: u64,
    /// Index of the next payload event.
    pub next_event: usize,
    /// Where the run is in the reference plan.
    pub plan_cursor: PlanCursor,
    /// What the payload events did.
    pub event_log: Vec<EventRecord>,
    /// The disturbances' state (the turbulence), when the run has disturbances.
    pub disturbance: Option<DisturbanceState>,
}

impl Simulation {
    /// A fresh closed-loop state around a plant state.
    pub fn initial_state(&self, plant: PlantState) -> SimState {
        SimState {
            controller: self.controller.initial_state(),
            output: ControlOutput::default(),
            mixer_output: MixerOutput::default(),
            saturation: ActuatorSaturation::default(),
            setpoint: self.plan.sample(0.0),
            steps: 0,
            next_event: 0,
            plan_cursor: PlanCursor::default(),
            event_log: Vec::new(),
            disturbance: self
                .disturbances
                .as_ref()
                .map(|d| d.start(&plant.q, &plant.dq)),
            plant,
        }
    }

    /// Whether the controller runs before the next plant step.
    pub fn control_due(&self, s: &SimState) -> bool {
        s.steps.is_multiple_of(self.control_every)
    }

    /// Fire the payload events that are due.
    pub fn fire_events(&self, s: &mut SimState) {
        let eps = 0.5 * self.plant_dt_s;
        while let Some(ev) = self.events.get(s.next_event) {
            if ev.time_s > s.plant.time_s + eps {
                break;
            }
            let mb = &self.plant.multibody;
            let at = mb.geometry.link_poses(&s.plant.q).world_from_ee.translation;
            let result = match ev.action {
                PayloadAction::Pick { mass_kg } => payload::attach(mb, &mut s.plant, mass_kg),
                PayloadAction::Place => payload::detach(mb, &mut s.plant).map(|_| ()),
            };
            s.event_log.push(EventRecord {
                time_s: s.plant.time_s,
                action: ev.action,
                gripper_position_m: [at.x, at.y, at.z],
                error: result.err().map(|e| e.to_string()),
            });
            s.next_event += 1;
        }
    }

    /// The controller step (call when [`Simulation::control_due`]).
    pub fn control(&self, s: &mut SimState) {
        s.setpoint = self.plan.sample_with(s.plant.time_s, &mut s.plan_cursor);
        let feedback = SaturationFeedback {
            rotors: s.mixer_output.any_saturated() || s.saturation.rotors.iter().any(|&x| x),
            joints: s.saturation.joints,
            tilt: s.output.tilt_limited,
        };
        // What the controller sees: the true state, or the sensors' noisy delayed one.
        let (q, dq) = match (&self.disturbances, &mut s.disturbance) {
            (Some(d), Some(ds)) => d.measure(ds, &s.plant.q, &s.plant.dq),
            _ => (s.plant.q, s.plant.dq),
        };
        s.output = self
            .controller
            .step(&mut s.controller, &s.setpoint, &q, &dq, feedback);
        if let Some(d) = &self.disturbances {
            // Model uncertainty: a controller told the payload's (assumed) mass adds its
            // weight to the Z feed-forward while the gripper holds something.
            let assumed_kg = d.uncertainty.controller_payload_kg;
            if assumed_kg > 0.0 && s.plant.payload_kg > 0.0 {
                s.output.thrust_n += self.controller.cascade.weight_feedforward_n(&q, assumed_kg);
            }
        }
        s.mixer_output = self.mixer.mix(s.output.thrust_n, s.output.moments_nm);
    }

    /// One plant step with the held commands.
    pub fn advance(&self, s: &mut SimState) {
        let input = PlantInput {
            rotor_speed_commands_rad_s: s.mixer_output.speeds_rad_s,
            joint_torques_nm: s.output.joint_torques_nm,
        };
        s.saturation = match (&self.disturbances, &mut s.disturbance) {
            (Some(d), Some(ds)) => {
                let air = d.air_on(ds, &self.plant, &s.plant);
                let sat = self
                    .plant
                    .step_in(&mut s.plant, &input, &air, self.plant_dt_s);
                d.step(ds, &s.plant.q, &s.plant.dq);
                sat
            }
            _ => self.plant.step(&mut s.plant, &input, self.plant_dt_s),
        };
        s.steps += 1;
    }

    /// Events, the controller when due, one plant step. Does nothing once the plant stopped.
    pub fn step(&self, s: &mut SimState) {
        if !s.plant.status.is_running() {
            return;
        }
        self.fire_events(s);
        if self.control_due(s) {
            self.control(s);
        }
        self.advance(s);
    }

    /// What the air and the pushes do now (calm without disturbances).
    pub fn air(&self, s: &SimState) -> Air {
        match (&self.disturbances, &s.disturbance) {
            (Some(d), Some(ds)) => d.air_on(ds, &self.plant, &s.plant),
            _ => Air::CALM,
        }
    }

    /// What the controller saw at its last step (the true state without sensors).
    pub fn measured(&self, s: &SimState) -> (Q, Q) {
        match s.disturbance.as_ref().and_then(|d| d.sensors.as_ref()) {
            Some(ms) => ms.last,
            None => (s.plant.q, s.plant.dq),
        }
    }

    /// The actual end-effector pose.
    pub fn ee_actual(&self, s: &SimState) -> EePose {
        self.plant.multibody.geometry.forward(&s.plant.q)
    }

    /// The desired end-effector pose (forward kinematics of the desired coordinates in the
    /// reset configuration, phi = theta = 0).
    pub fn ee_desired(&self, s: &SimState) -> EePose {
        let q: Q = s.setpoint.full_q(0.0, 0.0);
        self.plant.multibody.geometry.forward(&q)
    }

    /// The desired full `q` (with the desired roll and pitch of the X/Y laws).
    pub fn q_desired(&self, s: &SimState) -> Q {
        let [phi_d, theta_d] = s.output.attitude_desired_rad;
        s.setpoint.full_q(phi_d, theta_d)
    }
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
