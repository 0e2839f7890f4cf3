//! The closed loop of the paper's Fig. 5 as one system: reference plan (waypoints through the
//! inverse kinematics, quintic trajectories) -> controller (zero-order hold at its own period)
//! -> mixer (eq. 43) -> plant (RK4 at the plant step), with timed payload events.
//!
//! [`Simulation`] holds no state; [`SimState`] holds everything that evolves, so several runs
//! can go side by side and a run can be replayed from a copied state. [`Simulation::step`] is
//! the one way a closed loop advances and records: headless runs (`run::Runner`), sweeps, the
//! interactive vehicles and the timeline's replays all take it.

mod events;
mod plan;
mod sample;

pub use events::{EventRecord, PayloadAction, PayloadEvent};
pub use plan::{PlanCursor, ReferencePlan, Segment, advance_cursor};
pub use sample::{Fanout, Recorder, Sample, sample_of};

use crate::control::attitude::AttitudeLoop;
use crate::control::{
    Command, ControlOutput, ControlStep, Controller, ControllerKind, ControllerState,
    SaturationFeedback, Setpoint,
};
use crate::disturbance::{DisturbanceState, Disturbances};
use crate::kinematics::{EePose, Q};
use crate::payload;
use crate::plant::{ActuatorSaturation, Air, Plant, PlantInput, PlantState, SimStatus};
use crate::rotors::{Mixer, MixerOutput};

/// A clock for timing the controller: nanoseconds since any fixed instant (the front end's:
/// the core has no clock of its own, so it stays deterministic and runs everywhere).
pub type Clock = fn() -> f64;

/// What one closed-loop step did ([`Simulation::step`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepReport {
    /// Whether a plant step was taken (not when the plant had stopped before).
    pub stepped: bool,
    /// Samples handed to the recorder (0 to 2: the log period's, the state it stopped in).
    pub samples: u64,
    /// The controller's wall-clock time in this step, ns, when it ran and a clock was given.
    pub control_ns: Option<f64>,
    /// Whether the plant stopped (crashed or diverged) in this step.
    pub stopped: bool,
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
    /// The plant's state at the run's start.
    pub start: PlantState,
    /// The run's length in plant steps (a headless run stops there; a live session flies on).
    pub total_steps: u64,
    /// A sample every this many plant steps (at least 1).
    pub log_every: u64,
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
    /// A fresh closed-loop state at the run's start ([`Simulation::start`]).
    pub fn initial(&self) -> SimState {
        self.initial_state(self.start.clone())
    }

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
    fn control_due(&self, s: &SimState) -> bool {
        s.steps.is_multiple_of(self.control_every)
    }

    /// Fire the payload events that are due.
    fn fire_events(&self, s: &mut SimState) {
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

    /// The controller step (when [`Simulation::control_due`]).
    fn control(&self, s: &mut SimState) {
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
        // Model uncertainty: the controller is told the payload's (assumed) mass while the
        // gripper holds something.
        let told_kg = match &self.disturbances {
            Some(d) if s.plant.payload_kg > 0.0 => d.uncertainty.controller_payload_kg,
            _ => 0.0,
        };
        let input =
            self.controller
                .input(s.plant.time_s, (&q, &dq), &s.setpoint, told_kg, feedback);
        let step = if matches!(self.controller.kind, ControllerKind::Custom(_)) {
            // A user's controller that panics ends this run, named, and nothing else (the
            // sweep goes on, the app shows why). Natively: wasm32 aborts on a panic.
            let state = &mut s.controller;
            let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                self.controller.try_step(state, &input)
            }));
            let failure = match caught {
                Ok(Ok(step)) => Ok(step),
                Ok(Err(message)) => Err(("failed", message)),
                Err(payload) => Err((
                    "panicked",
                    payload
                        .downcast_ref::<&str>()
                        .map(|m| (*m).to_owned())
                        .or_else(|| payload.downcast_ref::<String>().cloned())
                        .unwrap_or_else(|| "(no message)".to_owned()),
                )),
            };
            match failure {
                Ok(step) => step,
                Err((how, message)) => {
                    let name = self.controller.with_law(|law| law.name().to_owned());
                    s.plant.status = SimStatus::Diverged {
                        time_s: s.plant.time_s,
                        reason: format!("the controller `{name}` {how}: {message}"),
                    };
                    s.output = ControlOutput::default();
                    s.mixer_output = MixerOutput::default();
                    return;
                }
            }
        } else {
            self.controller.step(&mut s.controller, &input)
        };
        self.apply(s, step);
    }

    /// Take a controller step's command: through the attitude loop and the mixer as its level
    /// asks, held until the next controller step. A command that is not finite or absurd
    /// stops the run as diverged, naming the controller and the value.
    fn apply(&self, s: &mut SimState, step: ControlStep) {
        s.output = ControlOutput {
            joint_torques_nm: step.command.joint_torques_nm(),
            attitude_desired_rad: step.attitude_desired_rad,
            tilt_limited: step.tilt_limited,
            channel_u: step.channel_u,
            compensation: step.compensation,
            ..ControlOutput::default()
        };
        if let Some((what, value)) = step.command.first_bad_value() {
            let name = self.controller.with_law(|law| law.name().to_owned());
            s.plant.status = SimStatus::Diverged {
                time_s: s.plant.time_s,
                reason: format!("the controller `{name}` commanded {what} = {value:e}"),
            };
            s.output.joint_torques_nm = [0.0; 2];
            s.mixer_output = MixerOutput::default();
            return;
        }
        match step.command {
            Command::ThrustMoments {
                thrust_n,
                moments_nm,
                ..
            } => {
                s.output.thrust_n = thrust_n;
                s.output.moments_nm = moments_nm;
                s.mixer_output = self.mixer.mix(thrust_n, moments_nm);
            }
            Command::ThrustAttitude {
                thrust_n,
                attitude_rad,
                ..
            } => {
                let (q, dq) = self.measured(s);
                let moments_nm = AttitudeLoop::default().moments_nm(
                    &q,
                    &dq,
                    attitude_rad,
                    &self.controller.model,
                );
                s.output.thrust_n = thrust_n;
                s.output.moments_nm = moments_nm;
                s.mixer_output = self.mixer.mix(thrust_n, moments_nm);
            }
            Command::RotorSpeeds { speeds_rad_s, .. } => {
                let max = self.plant.rotors.max_speed_rad_s;
                let mut out = MixerOutput::default();
                for i in 0..4 {
                    out.speeds_rad_s[i] = speeds_rad_s[i].clamp(0.0, max);
                    out.saturated[i] = out.speeds_rad_s[i] != speeds_rad_s[i];
                }
                let tm = self.plant.rotors.thrust_moments(&out.speeds_rad_s);
                s.output.thrust_n = tm.thrust_n;
                s.output.moments_nm = tm.moments_nm;
                s.mixer_output = out;
            }
        }
    }

    /// One plant step with the held commands.
    fn advance(&self, s: &mut SimState) {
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

    /// The closed loop's one step, the only way a run advances and records:
    ///
    /// 1. the payload events that are due fire;
    /// 2. the controller runs when due (every [`Simulation::control_every`] plant steps; its
    ///    output is held in between), timed with `clock` if given;
    /// 3. a sample of the state goes to `recorder` when the steps taken are a multiple of
    ///    [`Simulation::log_every`] (after the controller, before the plant step: where
    ///    `qms run` samples);
    /// 4. one plant step with the held commands;
    /// 5. if the plant stopped in it (crashed, diverged), a sample of the state it stopped in.
    ///
    /// Does nothing once the plant has stopped.
    pub fn step(
        &self,
        s: &mut SimState,
        clock: Option<Clock>,
        recorder: &mut dyn Recorder,
    ) -> StepReport {
        let mut report = StepReport::default();
        if !s.plant.status.is_running() {
            return report;
        }
        self.fire_events(s);
        if self.control_due(s) {
            match clock {
                Some(now) => {
                    let t0 = now();
                    self.control(s);
                    report.control_ns = Some((now() - t0).max(0.0));
                }
                None => self.control(s),
            }
        }
        if s.steps.is_multiple_of(self.log_every.max(1)) {
            recorder.record(&sample_of(self, s), &s.event_log);
            report.samples += 1;
        }
        self.advance(s);
        report.stepped = true;
        if !s.plant.status.is_running() {
            recorder.record(&sample_of(self, s), &s.event_log);
            report.samples += 1;
            report.stopped = true;
        }
        report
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
