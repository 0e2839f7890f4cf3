//! `se3`: the geometric tracking controller on SE(3) (Lee, Leok and McClamroch, 2010) for the
//! body, with the arm by computed torque ([`super::arm`]). The body tracks the plan's position
//! and yaw; the arm's reaction on the body is felt as a disturbance (an integral of the
//! position error, limited, takes up what is steady).
//!
//! With `e_x = x - x_d`, `e_v = v - v_d` (world, m and m/s), `m` the nominal mass plus the
//! payload the controller is told about:
//!
//! - `F = m (-k_x e_x - k_v e_v - k_i int(e_x) + a_d + g e_3)` (N, world);
//! - `b_3d = F / |F|` (its tilt limited to `max_tilt_rad`), `b_1d` from the desired yaw,
//!   `R_d = [b_2d x b_3d, b_3d x b_1c / |.|, b_3d]`;
//! - `T = F . R e_3`;
//! - the moments by the attitude loop on SO(3) ([`super::attitude`]) with `k_R`, `k_W`, the
//!   desired body rate the yaw rate: almost global convergence of the attitude.
//!
//! Gains are per unit mass and per unit inertia (1/s^2, 1/s, 1/s^3), so they carry over to
//! another vehicle.

use super::arm::computed_torque_trig_nm;
use super::attitude::{AttitudeLoop, attitude_for_force, thrust_vector_step};
use super::{
    Command, ControlInput, ControlLaw, ControlOutput, ControlStep, ControllerState, acceleration_of,
};
use crate::dynamics::AngleTrig;
use crate::frames::Vec3;
use crate::kinematics::idx;
use serde::{Deserialize, Serialize};

/// The geometric controller's gains.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Se3Gains {
    /// Position gain k_x, 1/s^2.
    pub k_x: f64,
    /// Velocity gain k_v, 1/s.
    pub k_v: f64,
    /// Position integral gain k_i, 1/s^3 (0: Lee et al.'s law as published).
    pub k_i: f64,
    /// Largest acceleration the integral may ask for, m/s^2 (per axis).
    pub integral_limit_m_s2: f64,
    /// Attitude gain k_R, 1/s^2.
    pub k_r: f64,
    /// Body-rate gain k_W, 1/s.
    pub k_w: f64,
    /// Joint PD proportional gain, 1/s^2.
    pub arm_k_p: f64,
    /// Joint PD derivative gain, 1/s.
    pub arm_k_d: f64,
    /// Joint integral gain, 1/s^3 (takes up a payload the controller is not told about).
    pub arm_k_i: f64,
    /// Largest angular acceleration the joint integral may ask for, rad/s^2.
    pub arm_integral_limit_rad_s2: f64,
}

impl Default for Se3Gains {
    /// Tuned on the paper scenario (`docs/control.md`, the baselines).
    fn default() -> Self {
        Self {
            k_x: 27.0,
            k_v: 9.0,
            k_i: 27.0,
            integral_limit_m_s2: 3.0,
            k_r: 400.0,
            k_w: 44.0,
            arm_k_p: 1600.0,
            arm_k_d: 80.0,
            arm_k_i: 8000.0,
            arm_integral_limit_rad_s2: 2000.0,
        }
    }
}

impl Se3Gains {
    /// The gains' names.
    pub const NAMES: [&'static str; 10] = [
        "k_x",
        "k_v",
        "k_i",
        "integral_limit_m_s2",
        "k_r",
        "k_w",
        "arm_k_p",
        "arm_k_d",
        "arm_k_i",
        "arm_integral_limit_rad_s2",
    ];

    /// A gain by name.
    pub fn slot_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "k_x" => &mut self.k_x,
            "k_v" => &mut self.k_v,
            "k_i" => &mut self.k_i,
            "integral_limit_m_s2" => &mut self.integral_limit_m_s2,
            "k_r" => &mut self.k_r,
            "k_w" => &mut self.k_w,
            "arm_k_p" => &mut self.arm_k_p,
            "arm_k_d" => &mut self.arm_k_d,
            "arm_k_i" => &mut self.arm_k_i,
            "arm_integral_limit_rad_s2" => &mut self.arm_integral_limit_rad_s2,
            _ => return None,
        })
    }

    /// Whether a gain must be > 0 rather than >= 0 (the integral's may be 0).
    pub fn must_be_positive(name: &str) -> bool {
        !matches!(
            name,
            "k_i" | "integral_limit_m_s2" | "arm_k_i" | "arm_integral_limit_rad_s2"
        )
    }
}

/// The geometric controller's state: the integral of the position error, m s.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Se3State {
    /// int(e_x), world, m s.
    pub position_integral_m_s: [f64; 3],
    /// int(theta_d - theta) of each joint, rad s.
    pub joint_integral_rad_s: [f64; 2],
}

/// The geometric tracking controller as a law.
#[derive(Clone, Copy, Debug)]
pub struct Se3<'a> {
    /// The gains.
    pub gains: &'a Se3Gains,
}

impl ControlLaw for Se3<'_> {
    fn name(&self) -> &str {
        "se3"
    }

    fn initial_state(&self) -> ControllerState {
        ControllerState::new(Se3State::default())
    }

    fn step(&self, state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        let g = self.gains;
        let s = state.get_or_reset(Se3State::default);
        let (q, dq, sp) = (input.q, input.dq, &input.setpoint.q6);
        let mass_kg = input.cascade.nominal_mass_kg + input.payload_kg;
        let gravity = input.cascade.gravity_m_s2;
        let mut acc = [0.0; 3];
        let mut e_x = [0.0; 3];
        for k in 0..3 {
            e_x[k] = q[idx::X + k] - sp[k].pos;
            let e_v = dq[idx::X + k] - sp[k].vel;
            // The integral is frozen while the rotors or the tilt limit saturate.
            if !input.saturation.rotors && !input.saturation.tilt {
                s.position_integral_m_s[k] += e_x[k] * input.period_s;
            }
            let integral = if g.k_i > 0.0 {
                let lim = g.integral_limit_m_s2 / g.k_i;
                s.position_integral_m_s[k] = s.position_integral_m_s[k].clamp(-lim, lim);
                g.k_i * s.position_integral_m_s[k]
            } else {
                0.0
            };
            acc[k] = -g.k_x * e_x[k] - g.k_v * e_v - integral + sp[k].acc;
        }
        let force = mass_kg * Vec3::new(acc[0], acc[1], acc[2] + gravity);
        let (desired, tilt_limited) =
            attitude_for_force(&force, sp[3].pos, input.cascade.max_tilt_rad);
        // The angles' sines and cosines once, for the thrust's axis, the attitude loop and the
        // arm.
        let trig = AngleTrig::of(q);
        let rotation = trig.euler.world_from_body();
        let thrust_n = force.dot(&rotation.column(2)).max(0.0);
        let attitude = AttitudeLoop {
            k_r: g.k_r,
            k_w: g.k_w,
        };
        let moments_nm = attitude.moments_toward_trig(
            &trig.euler,
            dq,
            &desired,
            &Vec3::new(0.0, 0.0, sp[3].vel),
            input.model,
        );
        // The joint integral enters as a joint acceleration demand.
        let mut joints = [sp[4], sp[5]];
        for (k, joint) in joints.iter_mut().enumerate() {
            let c = idx::THETA1 + k;
            if !input.saturation.joints[k] {
                s.joint_integral_rad_s[k] += (joint.pos - q[c]) * input.period_s;
            }
            if g.arm_k_i > 0.0 {
                let lim = g.arm_integral_limit_rad_s2 / g.arm_k_i;
                s.joint_integral_rad_s[k] = s.joint_integral_rad_s[k].clamp(-lim, lim);
                joint.acc += g.arm_k_i * s.joint_integral_rad_s[k];
            }
        }
        let joint_torques_nm = computed_torque_trig_nm(
            input.model,
            q,
            dq,
            &trig,
            joints,
            acc,
            (g.arm_k_p, g.arm_k_d),
            input.payload_kg,
        );
        thrust_vector_step(
            Command::ThrustMoments {
                thrust_n,
                moments_nm,
                joint_torques_nm,
            },
            acc,
            &desired,
            tilt_limited,
        )
    }

    /// The integrals preloaded so that the first step asks for the previous commands'
    /// acceleration and joint torques (the moments follow from the attitude).
    fn take_over(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
        previous: &ControlOutput,
    ) {
        let g = self.gains;
        let mut probe = state.clone();
        let out = self.step(&mut probe, input);
        let mut s = *probe.get_or_reset(Se3State::default);
        let mass_kg = input.cascade.nominal_mass_kg + input.payload_kg;
        let wanted = acceleration_of(previous, input.q, mass_kg, input.cascade.gravity_m_s2);
        if g.k_i > 0.0 {
            let lim = g.integral_limit_m_s2 / g.k_i;
            for k in 0..3 {
                let i = s.position_integral_m_s[k] + (out.channel_u[k] - wanted[k]) / g.k_i;
                s.position_integral_m_s[k] = i.clamp(-lim, lim);
            }
        }
        if g.arm_k_i > 0.0 {
            let rows = input
                .model
                .mass_matrix_joint_rows(&AngleTrig::of(input.q), input.payload_kg);
            let lim = g.arm_integral_limit_rad_s2 / g.arm_k_i;
            for k in 0..2 {
                let c = idx::THETA1 + k;
                let gap = previous.joint_torques_nm[k] - out.channel_u[c];
                let i = s.joint_integral_rad_s[k] + gap / (rows[k][c] * g.arm_k_i);
                s.joint_integral_rad_s[k] = i.clamp(-lim, lim);
            }
        }
        *state = ControllerState::new(s);
    }
}
