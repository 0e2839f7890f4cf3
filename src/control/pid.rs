//! `pid`: a cascaded PID as PX4 and ArduPilot fly a multirotor, with a joint PID for the arm.
//!
//! - position P: `v_sp = v_d + k_p,pos (x_d - x)`, the correction limited to
//!   `max_speed_m_s`;
//! - velocity PID: `a_sp = a_d + k_p,vel e_v + k_i,vel int(e_v) + k_d,vel d(e_v)/dt`,
//!   `e_v = v_sp - v`, the integral's acceleration limited;
//! - thrust vector `F = m (a_sp + g e_3)`, `T = F . R e_3`, the desired attitude pointing the
//!   thrust along `F` at the desired yaw, its tilt limited ([`super::attitude`]);
//! - attitude P: `W_sp = -k_p,att e_R + W_d` (`e_R` the attitude error on SO(3));
//! - body-rate PID: `M = J (k_p,rate e_W + k_i,rate int(e_W) - k_d,rate dW/dt) + W x J W`,
//!   `e_W = W_sp - W`, the derivative on the measurement, the integral limited;
//! - joints: `Tm = J_j (k_p e + k_i int(e) + k_d de/dt)`, `J_j` the joint's inertia in the
//!   nominal mass matrix, the integral (which takes up the arm's weight) limited.
//!
//! Integrals freeze while their actuators saturate. Gains are per unit mass and inertia.

use super::attitude::{attitude_error, attitude_for_force, thrust_vector_step};
use super::{
    Command, ControlInput, ControlLaw, ControlOutput, ControlStep, ControllerState, acceleration_of,
};
use crate::dynamics::AngleTrig;
use crate::frames::Vec3;
use crate::kinematics::idx;
use serde::{Deserialize, Serialize};

/// The cascaded PID's gains.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PidGains {
    /// Position P gain, 1/s.
    pub pos_k_p: f64,
    /// Largest speed the position loop adds to the plan's, m/s.
    pub max_speed_m_s: f64,
    /// Velocity P gain, 1/s.
    pub vel_k_p: f64,
    /// Velocity I gain, 1/s^2.
    pub vel_k_i: f64,
    /// Velocity D gain (dimensionless).
    pub vel_k_d: f64,
    /// Largest acceleration the velocity integral may ask for, m/s^2.
    pub vel_integral_limit_m_s2: f64,
    /// Attitude P gain, 1/s.
    pub att_k_p: f64,
    /// Body-rate P gain, 1/s.
    pub rate_k_p: f64,
    /// Body-rate I gain, 1/s^2.
    pub rate_k_i: f64,
    /// Body-rate D gain (dimensionless).
    pub rate_k_d: f64,
    /// Largest angular acceleration the rate integral may ask for, rad/s^2.
    pub rate_integral_limit_rad_s2: f64,
    /// Joint P gain, 1/s^2.
    pub joint_k_p: f64,
    /// Joint I gain, 1/s^3.
    pub joint_k_i: f64,
    /// Joint D gain, 1/s.
    pub joint_k_d: f64,
    /// Largest angular acceleration the joint integral may ask for, rad/s^2.
    pub joint_integral_limit_rad_s2: f64,
}

impl Default for PidGains {
    /// Tuned on the paper scenario (`docs/control.md`, the baselines).
    fn default() -> Self {
        Self {
            pos_k_p: 3.0,
            max_speed_m_s: 2.0,
            vel_k_p: 9.0,
            vel_k_i: 27.0,
            vel_k_d: 0.0,
            vel_integral_limit_m_s2: 3.0,
            att_k_p: 15.0,
            rate_k_p: 60.0,
            rate_k_i: 60.0,
            rate_k_d: 0.0,
            rate_integral_limit_rad_s2: 20.0,
            joint_k_p: 1600.0,
            joint_k_i: 8000.0,
            joint_k_d: 80.0,
            joint_integral_limit_rad_s2: 2000.0,
        }
    }
}

impl PidGains {
    /// The gains' names.
    pub const NAMES: [&'static str; 15] = [
        "pos_k_p",
        "max_speed_m_s",
        "vel_k_p",
        "vel_k_i",
        "vel_k_d",
        "vel_integral_limit_m_s2",
        "att_k_p",
        "rate_k_p",
        "rate_k_i",
        "rate_k_d",
        "rate_integral_limit_rad_s2",
        "joint_k_p",
        "joint_k_i",
        "joint_k_d",
        "joint_integral_limit_rad_s2",
    ];

    /// A gain by name.
    pub fn slot_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "pos_k_p" => &mut self.pos_k_p,
            "max_speed_m_s" => &mut self.max_speed_m_s,
            "vel_k_p" => &mut self.vel_k_p,
            "vel_k_i" => &mut self.vel_k_i,
            "vel_k_d" => &mut self.vel_k_d,
            "vel_integral_limit_m_s2" => &mut self.vel_integral_limit_m_s2,
            "att_k_p" => &mut self.att_k_p,
            "rate_k_p" => &mut self.rate_k_p,
            "rate_k_i" => &mut self.rate_k_i,
            "rate_k_d" => &mut self.rate_k_d,
            "rate_integral_limit_rad_s2" => &mut self.rate_integral_limit_rad_s2,
            "joint_k_p" => &mut self.joint_k_p,
            "joint_k_i" => &mut self.joint_k_i,
            "joint_k_d" => &mut self.joint_k_d,
            "joint_integral_limit_rad_s2" => &mut self.joint_integral_limit_rad_s2,
            _ => return None,
        })
    }

    /// Whether a gain must be > 0 rather than >= 0 (the I and D gains may be 0).
    pub fn must_be_positive(name: &str) -> bool {
        matches!(
            name,
            "pos_k_p" | "max_speed_m_s" | "vel_k_p" | "att_k_p" | "rate_k_p" | "joint_k_p"
        )
    }
}

/// The cascaded PID's state: its integrals and the previous samples its D terms difference.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PidState {
    /// int(e_v), world, m.
    pub velocity_integral_m: [f64; 3],
    /// int(e_W), body, rad.
    pub rate_integral_rad: [f64; 3],
    /// int(e) of each joint, rad s.
    pub joint_integral_rad_s: [f64; 2],
    /// e_v at the last step, m/s.
    pub last_velocity_error_m_s: [f64; 3],
    /// W at the last step, rad/s.
    pub last_rates_rad_s: [f64; 3],
    /// Whether the last samples are set.
    pub initialized: bool,
}

/// Add `e dt` to an integral unless frozen, and keep `k_i` times it within `limit`.
fn integrate(integral: &mut f64, e: f64, dt: f64, frozen: bool, k_i: f64, limit: f64) -> f64 {
    if !frozen {
        *integral += e * dt;
    }
    if k_i > 0.0 {
        let lim = limit / k_i;
        *integral = integral.clamp(-lim, lim);
        k_i * *integral
    } else {
        0.0
    }
}

/// The cascaded PID as a law.
#[derive(Clone, Copy, Debug)]
pub struct Pid<'a> {
    /// The gains.
    pub gains: &'a PidGains,
}

impl ControlLaw for Pid<'_> {
    fn name(&self) -> &str {
        "pid"
    }

    fn initial_state(&self) -> ControllerState {
        ControllerState::new(PidState::default())
    }

    fn step(&self, state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        let g = self.gains;
        let s = state.get_or_reset(PidState::default);
        let (q, dq, sp, dt) = (input.q, input.dq, &input.setpoint.q6, input.period_s);
        let sat = input.saturation;
        // Position P, velocity PID.
        let mut correction = [0.0; 3];
        for k in 0..3 {
            correction[k] = g.pos_k_p * (sp[k].pos - q[idx::X + k]);
        }
        let norm = crate::math::hypot(
            crate::math::hypot(correction[0], correction[1]),
            correction[2],
        );
        if norm > g.max_speed_m_s {
            correction = correction.map(|c| c * g.max_speed_m_s / norm);
        }
        let mut acc = [0.0; 3];
        let mut e_v = [0.0; 3];
        for k in 0..3 {
            e_v[k] = sp[k].vel + correction[k] - dq[idx::X + k];
            let i = integrate(
                &mut s.velocity_integral_m[k],
                e_v[k],
                dt,
                sat.rotors || sat.tilt,
                g.vel_k_i,
                g.vel_integral_limit_m_s2,
            );
            let d = if s.initialized {
                g.vel_k_d * (e_v[k] - s.last_velocity_error_m_s[k]) / dt
            } else {
                0.0
            };
            acc[k] = sp[k].acc + g.vel_k_p * e_v[k] + i + d;
        }
        // Thrust vector and desired attitude.
        let mass_kg = input.cascade.nominal_mass_kg + input.payload_kg;
        let force = mass_kg * Vec3::new(acc[0], acc[1], acc[2] + input.cascade.gravity_m_s2);
        let (desired, tilt_limited) =
            attitude_for_force(&force, sp[3].pos, input.cascade.max_tilt_rad);
        // The angles' sines and cosines once, for the rotation, the body rates and the joints'
        // inertia.
        let trig = AngleTrig::of(q);
        let rotation = trig.euler.world_from_body();
        let thrust_n = force.dot(&rotation.column(2)).max(0.0);
        // Attitude P, body-rate PID.
        let rates = trig
            .euler
            .body_rate(&Vec3::new(dq[idx::PHI], dq[idx::THETA], dq[idx::PSI]));
        let rate_sp = -g.att_k_p * attitude_error(&rotation, &desired)
            + rotation.transpose() * Vec3::new(0.0, 0.0, sp[3].vel);
        let j = input.model.body_inertia_kg_m2();
        let mut alpha = Vec3::zeros();
        for k in 0..3 {
            let e = rate_sp[k] - rates[k];
            let i = integrate(
                &mut s.rate_integral_rad[k],
                e,
                dt,
                sat.rotors,
                g.rate_k_i,
                g.rate_integral_limit_rad_s2,
            );
            let d = if s.initialized {
                -g.rate_k_d * (rates[k] - s.last_rates_rad_s[k]) / dt
            } else {
                0.0
            };
            alpha[k] = g.rate_k_p * e + i + d;
        }
        let m = j * alpha + rates.cross(&(j * rates));
        let moments_nm = [m.x, m.y, m.z];
        // Joints.
        let joint_rows = input.model.mass_matrix_joint_rows(&trig, input.payload_kg);
        let mut joint_torques_nm = [0.0; 2];
        for k in 0..2 {
            let c = idx::THETA1 + k;
            let e = sp[4 + k].pos - q[c];
            let i = integrate(
                &mut s.joint_integral_rad_s[k],
                e,
                dt,
                sat.joints[k],
                g.joint_k_i,
                g.joint_integral_limit_rad_s2,
            );
            let v = g.joint_k_p * e + i + g.joint_k_d * (sp[4 + k].vel - dq[c]);
            joint_torques_nm[k] = joint_rows[k][c] * v;
        }
        s.last_velocity_error_m_s = e_v;
        s.last_rates_rad_s = [rates.x, rates.y, rates.z];
        s.initialized = true;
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
    /// acceleration, moments and joint torques: the velocity and joint integrals first, then
    /// (the desired attitude having moved with them) the body-rate integrals.
    fn take_over(
        &self,
        state: &mut ControllerState,
        input: &ControlInput<'_>,
        previous: &ControlOutput,
    ) {
        let g = self.gains;
        let mut s = *state.get_or_reset(PidState::default);
        let probe = |s: &PidState| {
            let mut probe = ControllerState::new(*s);
            self.step(&mut probe, input)
        };
        let preload = |integral: &mut f64, gap: f64, k_i: f64, limit: f64| {
            if k_i > 0.0 {
                let lim = limit / k_i;
                *integral = (*integral + gap / k_i).clamp(-lim, lim);
            }
        };
        let out = probe(&s);
        let mass_kg = input.cascade.nominal_mass_kg + input.payload_kg;
        let wanted = acceleration_of(previous, input.q, mass_kg, input.cascade.gravity_m_s2);
        for k in 0..3 {
            let gap = wanted[k] - out.channel_u[k];
            preload(
                &mut s.velocity_integral_m[k],
                gap,
                g.vel_k_i,
                g.vel_integral_limit_m_s2,
            );
        }
        let rows = input
            .model
            .mass_matrix_joint_rows(&AngleTrig::of(input.q), input.payload_kg);
        for k in 0..2 {
            let c = idx::THETA1 + k;
            let gap = (previous.joint_torques_nm[k] - out.channel_u[c]) / rows[k][c];
            preload(
                &mut s.joint_integral_rad_s[k],
                gap,
                g.joint_k_i,
                g.joint_integral_limit_rad_s2,
            );
        }
        let out = probe(&s);
        if let Some(j_inv) = input.model.body_inertia_kg_m2().try_inverse() {
            let gap = Vec3::from(previous.moments_nm)
                - Vec3::new(out.channel_u[3], out.channel_u[4], out.channel_u[5]);
            let alpha = j_inv * gap;
            for k in 0..3 {
                preload(
                    &mut s.rate_integral_rad[k],
                    alpha[k],
                    g.rate_k_i,
                    g.rate_integral_limit_rad_s2,
                );
            }
        }
        *state = ControllerState::new(s);
    }
}
