//! Learning environments (the Python package's Gymnasium environments are thin wrappers of
//! these): an agent commands the vehicle at one of the controller interface's levels, 100
//! times a second, through the same closed loop as every controller ([`Simulation::step`]),
//! in the same disturbed worlds.
//!
//! - [`Task::Reach`]: bring the gripper to a random reachable pose (a 2 s quintic move from
//!   the hanging home pose, then hold it) within 5 s.
//! - [`Task::PickPlace`]: the scenario's pick and place (the paper's by default) with a random
//!   payload mass, for the scenario's length.
//!
//! An episode is fixed by its seed: the target, the payload, the randomized disturbances and
//! their own streams (turbulence, sensor noise) all come from it ([`Stream::Episode`]).
//! [`VecEnv`] steps many environments at once (in parallel on every core natively), each one
//! the same bits as an [`Env`] given the same seeds and actions.
//!
//! [`Simulation::step`]: crate::simulation::Simulation::step
//! [`Stream::Episode`]: crate::random::Stream::Episode

mod agent;
mod config;
mod env;
mod interface;
mod vector;

pub use agent::{AGENT_NAME, AGENT_PERIOD_S, AgentLaw, AgentState, agent_kind};
pub use config::{ActionLevel, EnvConfig, Randomization, Task};
pub use env::{Env, Transition, next_seed};
pub use interface::AgentInterface;
pub use vector::VecEnv;

/// The number of action values: the level's four (rotor speeds; thrust and three moments;
/// thrust and roll, pitch, yaw) and the two joint torques, each in [-1, 1].
pub const ACTION_SIZE: usize = 6;

/// The observation's length.
pub const OBSERVATION_SIZE: usize = 34;

/// What each observation value is, in order (SI units, radians; the sensors' values where
/// the scenario has sensor noise or delay). Errors are desired minus actual.
pub const OBSERVATION_NAMES: [&str; OBSERVATION_SIZE] = [
    "x_m",
    "y_m",
    "z_m",
    "phi_rad",
    "theta_rad",
    "psi_rad",
    "theta1_rad",
    "theta2_rad",
    "dx_m_s",
    "dy_m_s",
    "dz_m_s",
    "dphi_rad_s",
    "dtheta_rad_s",
    "dpsi_rad_s",
    "dtheta1_rad_s",
    "dtheta2_rad_s",
    "ee_x_error_m",
    "ee_y_error_m",
    "ee_z_error_m",
    "gripper_yaw_error_rad",
    "x_error_m",
    "y_error_m",
    "z_error_m",
    "psi_error_rad",
    "theta1_error_rad",
    "theta2_error_rad",
    "x_desired_rate_m_s",
    "y_desired_rate_m_s",
    "z_desired_rate_m_s",
    "psi_desired_rate_rad_s",
    "theta1_desired_rate_rad_s",
    "theta2_desired_rate_rad_s",
    "payload_held",
    "time_fraction",
];

/// The reward of a step that crashed or diverged (the episode terminates).
pub const CRASH_REWARD: f64 = -10.0;

#[cfg(test)]
mod tests;
