//! One environment: an episode's world built from its seed, the agent's action scaled into a
//! command, ten plant steps through the closed loop, the observation and the reward.

use super::agent::{AGENT_PERIOD_S, AgentState, agent_kind};
use super::config::{EnvConfig, Task};
use super::interface::AgentInterface;
use super::{ACTION_SIZE, CRASH_REWARD, OBSERVATION_SIZE};
use crate::disturbance::RotorFault;
use crate::frames::wrap_angle;
use crate::random::{Rng, Stream};
use crate::scenario::{Scenario, ScenarioFile, Waypoint};
use crate::simulation::{EventRecord, Sample, SimState, Simulation};

/// How long the Reach task's move from the home pose to the target lasts, s.
pub const REACH_MOVE_S: f64 = 2.0;

/// The Reach task's episode length without `episode_s`, s.
pub const REACH_EPISODE_S: f64 = 5.0;

/// The half-widths of the box around the hanging home pose the Reach target is drawn from, m,
/// and of the gripper yaw's range, rad.
pub const REACH_BOX_M: [f64; 3] = [0.3, 0.3, 0.2];
/// See [`REACH_BOX_M`].
pub const REACH_YAW_RAD: f64 = 0.5;

/// What a step gave besides the observation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Transition {
    /// The reward.
    pub reward: f64,
    /// The vehicle crashed or the run diverged: the episode is over.
    pub terminated: bool,
    /// The episode reached its length.
    pub truncated: bool,
    /// The end effector's distance from where the plan wants it, m (the true state).
    pub ee_error_m: f64,
    /// Why the episode terminated, if it did.
    pub reason: Option<String>,
}

/// The world of one episode.
#[derive(Clone, Debug)]
struct World {
    interface: AgentInterface,
    sim: Simulation,
    state: SimState,
    scenario: Scenario,
    steps: u64,
    max_steps: u64,
    over: bool,
}

/// A learning environment. Build it, [`Env::reset`] it, then [`Env::step`] it.
#[derive(Clone, Debug)]
pub struct Env {
    config: EnvConfig,
    base: ScenarioFile,
    world: Option<World>,
    seed: u64,
}

/// The next episode's seed when a reset gives none (SplitMix64 of the last one).
pub fn next_seed(seed: u64) -> u64 {
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Env {
    /// An environment of `config` over `scenario` (its parameters, start and, for
    /// [`Task::PickPlace`], its moves and events; `None`: the paper's). Refused with the
    /// problem named: a setting out of range, a scenario whose plant step does not divide the
    /// agent's 10 ms.
    pub fn new(config: EnvConfig, scenario: Option<&Scenario>) -> Result<Env, String> {
        config.check()?;
        agent_kind()?;
        let base = scenario.map_or_else(|| Scenario::paper().file, |s| s.file.clone());
        let per = AGENT_PERIOD_S / base.rates.plant_dt_s;
        if (per - per.round()).abs() > 1e-9 || per.round() < 1.0 {
            return Err(format!(
                "rates.plant_dt_s: the agent's period of {AGENT_PERIOD_S} s must be a whole number of plant steps, got {} s",
                base.rates.plant_dt_s
            ));
        }
        Ok(Env {
            config,
            base,
            world: None,
            seed: 0,
        })
    }

    /// The settings.
    pub fn config(&self) -> &EnvConfig {
        &self.config
    }

    /// The seed of the episode in progress.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Start an episode: with `seed`, the episode it fixes; without, the one after the last
    /// (the first without any seed is seed 0's).
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(), String> {
        self.seed = match (seed, &self.world) {
            (Some(s), _) => s,
            (None, None) => 0,
            (None, Some(_)) => next_seed(self.seed),
        };
        let scenario = self.episode_scenario(self.seed)?;
        let mut sim = scenario.simulation(agent_kind()?, None);
        // The environment reads the state itself: no samples are taken.
        sim.log_every = u64::MAX;
        let state = sim.initial();
        let episode_s = self.episode_length_s(&scenario);
        let arm = &scenario.file.params.arm;
        let interface = AgentInterface::of(
            &sim,
            self.config.action,
            [arm.joint1_max_torque_n_m, arm.joint2_max_torque_n_m],
        );
        self.world = Some(World {
            interface,
            sim,
            state,
            max_steps: (episode_s / AGENT_PERIOD_S).round().max(1.0) as u64,
            scenario,
            steps: 0,
            over: false,
        });
        Ok(())
    }

    fn episode_length_s(&self, scenario: &Scenario) -> f64 {
        self.config.episode_s.unwrap_or(match self.config.task {
            Task::Reach => REACH_EPISODE_S,
            Task::PickPlace => scenario.file.duration_s,
        })
    }

    /// The checked scenario of the episode of `seed`.
    fn episode_scenario(&self, seed: u64) -> Result<Scenario, String> {
        let mut file = self.base.clone();
        match self.config.task {
            Task::Reach => {
                let duration = self.config.episode_s.unwrap_or(REACH_EPISODE_S);
                file.duration_s = duration;
                file.events.clear();
                file.waypoints.clear();
                let start = Scenario::check(file.clone())
                    .map_err(|e| e.to_string())?
                    .start_state();
                let home = crate::dynamics::Multibody::new(&file.params)
                    .geometry
                    .forward(&start.q)
                    .position;
                let mut rng = Rng::new(seed, Stream::Episode { draw: 0 });
                let mut last_error = String::new();
                for _ in 0..64 {
                    let mut p = home;
                    for k in 0..3 {
                        p[k] += rng.uniform(-REACH_BOX_M[k], REACH_BOX_M[k]);
                    }
                    let yaw = rng.uniform(-REACH_YAW_RAD, REACH_YAW_RAD);
                    let mut candidate = file.clone();
                    candidate.waypoints.push(Waypoint {
                        start_s: 0.0,
                        end_s: REACH_MOVE_S.min(duration),
                        ee_position_m: p,
                        gripper_rpy_rad: [0.0, 0.0, yaw],
                    });
                    self.randomize(&mut candidate, seed);
                    match Scenario::check(candidate) {
                        Ok(s) => return Ok(s),
                        Err(e) => last_error = e.to_string(),
                    }
                }
                Err(format!("no reachable target in 64 draws: {last_error}"))
            }
            Task::PickPlace => {
                let [lo, hi] = self.config.randomization.payload_kg;
                let mass = Rng::new(seed, Stream::Episode { draw: 1 }).uniform(lo, hi);
                file.set_payload_kg(mass);
                if let Some(s) = self.config.episode_s {
                    file.duration_s = s;
                }
                self.randomize(&mut file, seed);
                Scenario::check(file).map_err(|e| e.to_string())
            }
        }
    }

    /// Draw the episode's disturbances into `file`.
    fn randomize(&self, file: &mut ScenarioFile, seed: u64) {
        let r = &self.config.randomization;
        if !r.any() {
            return;
        }
        let mut rng = Rng::new(seed, Stream::Episode { draw: 2 });
        let speed = rng.uniform(0.0, r.wind_max_m_s);
        let heading = rng.uniform(0.0, std::f64::consts::TAU);
        let noise = rng.uniform(0.0, r.noise_scale_max);
        let delay = rng.uniform(0.0, r.delay_ms_max).round();
        let faulty = rng.uniform01() < r.fault_probability;
        let rotor = 1 + (rng.uniform(0.0, 4.0) as u8).min(3);
        let effectiveness = rng.uniform(r.fault_min_effectiveness, 1.0);
        let fault_s = rng.uniform(0.0, file.duration_s);
        let mass = rng.uniform(r.mass_scale[0], r.mass_scale[1]);
        let inertia = rng.uniform(r.inertia_scale[0], r.inertia_scale[1]);
        let streams = rng.next_u64();
        let d = file.disturbances_mut();
        if speed > 0.0 {
            let (s, c) = crate::math::sin_cos(heading);
            d.set_mean_wind([speed * c, speed * s, 0.0]);
            if r.turbulence {
                d.set_turbulence_wind20(speed);
            }
        }
        d.set_wind_seed(streams);
        if noise > 0.0 {
            d.set_noise("mocap", Some(noise));
            d.set_noise_seed(next_seed(streams));
        }
        if delay > 0.0 {
            d.set_delay_ms(delay);
        }
        if faulty {
            d.add_fault(RotorFault {
                rotor,
                effectiveness,
                start_s: fault_s,
            });
        }
        d.set_mass_scale(mass);
        d.set_inertia_scale(inertia);
    }

    fn world(&self) -> Result<&World, String> {
        self.world
            .as_ref()
            .ok_or_else(|| "the environment has not been reset: call reset first".to_owned())
    }

    /// The closed loop of the episode in progress and its state (for drawing and inspection).
    pub fn simulation(&self) -> Option<(&Simulation, &SimState)> {
        self.world.as_ref().map(|w| (&w.sim, &w.state))
    }

    /// The episode's scenario (its target, payload and drawn disturbances).
    pub fn scenario(&self) -> Option<&Scenario> {
        self.world.as_ref().map(|w| &w.scenario)
    }

    /// Write the observation ([`super::OBSERVATION_NAMES`]) into `out`.
    pub fn observe(&self, out: &mut [f64; OBSERVATION_SIZE]) -> Result<(), String> {
        let w = self.world()?;
        let (q, dq) = w.sim.measured(&w.state);
        let setpoint = w.sim.plan.sample(w.state.plant.time_s);
        w.interface.observe(
            &q,
            &dq,
            &setpoint,
            w.state.plant.payload_kg > 0.0,
            w.steps as f64 / w.max_steps as f64,
            out,
        );
        Ok(())
    }

    /// The observation and action of the episode in progress.
    pub fn interface(&self) -> Option<&AgentInterface> {
        self.world.as_ref().map(|w| &w.interface)
    }

    /// Check an action: six finite numbers (they are clipped to [-1, 1] afterwards).
    pub fn check_action(action: &[f64]) -> Result<[f64; ACTION_SIZE], String> {
        let a: [f64; ACTION_SIZE] = action.try_into().map_err(|_| {
            format!(
                "action: expected {ACTION_SIZE} numbers (4 for the level, 2 joint torques), got {}",
                action.len()
            )
        })?;
        if let Some(i) = a.iter().position(|x| !x.is_finite()) {
            return Err(format!("action[{i}]: not a finite number ({})", a[i]));
        }
        Ok(a)
    }

    /// One environment step: the action held for the agent's 10 ms (ten plant steps of 1 ms).
    /// Refused, with nothing changed, for a bad action, before a reset, or once the episode
    /// is over.
    pub fn step(&mut self, action: &[f64]) -> Result<Transition, String> {
        let a = Self::check_action(action)?;
        let w = self.world()?;
        if w.over {
            return Err("the episode is over (terminated or truncated): call reset".to_owned());
        }
        let yaw_rad = w.sim.measured(&w.state).0[crate::kinematics::idx::PSI];
        let command = w.interface.command(&a, yaw_rad);
        let Some(w) = self.world.as_mut() else {
            unreachable!("checked above")
        };
        if let Some(agent) = w.state.controller.get_mut::<AgentState>() {
            agent.command = command;
        }
        let mut nothing = |_: &Sample, _: &[EventRecord]| {};
        for _ in 0..w.sim.control_every {
            w.sim.step(&mut w.state, None, &mut nothing);
            if !w.state.plant.status.is_running() {
                break;
            }
        }
        w.steps += 1;
        let t = w.state.plant.time_s;
        let setpoint = w.sim.plan.sample(t);
        let geometry = &w.sim.plant.multibody.geometry;
        let ee = geometry.forward(&w.state.plant.q);
        let ee_d = geometry.forward(&setpoint.full_q(0.0, 0.0));
        let ee_error_m = (0..3)
            .map(|k| {
                let e = ee_d.position[k] - ee.position[k];
                e * e
            })
            .sum::<f64>()
            .sqrt();
        let reason = w.state.plant.status.reason().map(str::to_owned);
        let terminated = reason.is_some();
        let truncated = !terminated && w.steps >= w.max_steps;
        let reward = if terminated {
            CRASH_REWARD
        } else {
            let yaw = wrap_angle(ee_d.gripper_rpy[2] - ee.gripper_rpy[2]).abs();
            let effort = a
                .iter()
                .map(|x| {
                    let c = x.clamp(-1.0, 1.0);
                    c * c
                })
                .sum::<f64>()
                / 6.0;
            1.0 - (ee_error_m / 0.5).min(1.0)
                - 0.1 * (yaw / std::f64::consts::PI).min(1.0)
                - 0.01 * effort
        };
        w.over = terminated || truncated;
        Ok(Transition {
            reward,
            terminated,
            truncated,
            ee_error_m,
            reason,
        })
    }
}
