//! The agent's observation and action, apart from any episode: the environments use them, and
//! so does a trained policy flown as a controller (the Python package's `PolicyController`),
//! so that the policy sees and commands exactly what it learned with.

use super::config::{ActionLevel, MOMENT_SCALE_NM};
use super::{ACTION_SIZE, OBSERVATION_SIZE};
use crate::control::{CascadeSettings, Command, Setpoint};
use crate::frames::wrap_angle;
use crate::kinematics::{ArmGeometry, Q, idx};
use crate::simulation::Simulation;

/// The coordinates the plan commands, in the setpoint's order.
const COMMANDED: [usize; 6] = [idx::X, idx::Y, idx::Z, idx::PSI, idx::THETA1, idx::THETA2];

/// The heading change an action of 1 asks for at [`ActionLevel::ThrustAttitude`], rad: the
/// desired yaw is the measured one plus this times the action, so that no action holds the
/// heading. Small, because the attitude loop's yaw is stiff (`k_r` 400 s^-2 on every axis) and
/// the mixer clamps each rotor: measured on Reach with exploration noise of 0.1 on this one
/// action, a step of 0.5 rad (random yaw errors of 0.05 rad) flew the vehicle 33 m up in 5 s,
/// 0.2 rad 4.3 m, 0.05 rad kept it at 1.00 m. (An absolute yaw of `a3` times pi flew it away
/// at once.)
pub const YAW_STEP_RAD: f64 = 0.05;

/// What the observation and the action's scaling need of a vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct AgentInterface {
    /// The action level.
    pub level: ActionLevel,
    geometry: ArmGeometry,
    cascade: CascadeSettings,
    max_speed_rad_s: f64,
    joint_max_torque_nm: [f64; 2],
}

impl AgentInterface {
    /// The interface of `sim`'s vehicle at `level`.
    pub fn of(sim: &Simulation, level: ActionLevel, joint_max_torque_nm: [f64; 2]) -> Self {
        Self {
            level,
            geometry: sim.plant.multibody.geometry,
            cascade: sim.controller.cascade,
            max_speed_rad_s: sim.plant.rotors.max_speed_rad_s,
            joint_max_torque_nm,
        }
    }

    /// The observation ([`super::OBSERVATION_NAMES`]) of the measured `q`, `dq` against the
    /// plan's `setpoint`, with whether a payload is held and the fraction of the episode gone.
    pub fn observe(
        &self,
        q: &Q,
        dq: &Q,
        setpoint: &Setpoint,
        payload_held: bool,
        time_fraction: f64,
        out: &mut [f64; OBSERVATION_SIZE],
    ) {
        let ee = self.geometry.forward(q);
        let ee_d = self.geometry.forward(&setpoint.full_q(0.0, 0.0));
        out[..8].copy_from_slice(q);
        out[8..16].copy_from_slice(dq);
        for k in 0..3 {
            out[16 + k] = ee_d.position[k] - ee.position[k];
        }
        out[19] = wrap_angle(ee_d.gripper_rpy[2] - ee.gripper_rpy[2]);
        for (k, &i) in COMMANDED.iter().enumerate() {
            let e = setpoint.q6[k].pos - q[i];
            out[20 + k] = if i == idx::PSI { wrap_angle(e) } else { e };
            out[26 + k] = setpoint.q6[k].vel;
        }
        out[32] = if payload_held { 1.0 } else { 0.0 };
        out[33] = time_fraction;
    }

    /// The command an action asks for (each value clipped to [-1, 1]; see [`ActionLevel`]),
    /// `yaw_rad` the measured heading (the attitude level's yaw is relative to it).
    pub fn command(&self, action: &[f64; ACTION_SIZE], yaw_rad: f64) -> Command {
        let a = action.map(|x| x.clamp(-1.0, 1.0));
        let joint_torques_nm = [
            a[4] * self.joint_max_torque_nm[0],
            a[5] * self.joint_max_torque_nm[1],
        ];
        let c = &self.cascade;
        let thrust_n = c.nominal_mass_kg * c.gravity_m_s2 * (1.0 + a[0]);
        match self.level {
            ActionLevel::RotorSpeeds => Command::RotorSpeeds {
                speeds_rad_s: [0, 1, 2, 3].map(|i| 0.5 * (a[i] + 1.0) * self.max_speed_rad_s),
                joint_torques_nm,
            },
            ActionLevel::ThrustMoments => Command::ThrustMoments {
                thrust_n,
                moments_nm: [1, 2, 3].map(|i| a[i] * MOMENT_SCALE_NM[i - 1]),
                joint_torques_nm,
            },
            ActionLevel::ThrustAttitude => Command::ThrustAttitude {
                thrust_n,
                attitude_rad: [
                    a[1] * c.max_tilt_rad,
                    a[2] * c.max_tilt_rad,
                    yaw_rad + a[3] * YAW_STEP_RAD,
                ],
                joint_torques_nm,
            },
        }
    }
}
