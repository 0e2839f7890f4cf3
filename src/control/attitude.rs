//! The built-in attitude loop: body moments that track a desired attitude, the geometric
//! controller's on SO(3) (Lee, Leok and McClamroch, 2010): with `R` the measured and `R_d` the
//! desired rotation (`world_from_body`, Z-Y-X Euler angles, `docs/model.md`),
//!
//! `e_R = vee(R_d^T R - R^T R_d) / 2`, `e_W = W - R^T R_d W_d`,
//! `M = J (-k_R e_R - k_W e_W) + W x J W`,
//!
//! `W` the body rates, `J` the body's rotational inertia of the nominal model. The gains are
//! per unit inertia (1/s^2 and 1/s), so the loop behaves the same on any vehicle. Commands at
//! the thrust-and-attitude level go through it ([`super::Command::ThrustAttitude`]), and the
//! geometric tracking controller (`se3`) flies its attitude with it.

use crate::dynamics::Multibody;
use crate::frames::{EulerTrig, Mat3, Vec3, world_from_body_rotation};
use crate::kinematics::{Q, idx};

/// The attitude loop's gains, per unit inertia.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeLoop {
    /// k_R: attitude error gain, 1/s^2.
    pub k_r: f64,
    /// k_W: rate error gain, 1/s.
    pub k_w: f64,
}

impl Default for AttitudeLoop {
    /// A 0.25 s loop (natural frequency 20 rad/s, damping 1.1).
    fn default() -> Self {
        Self {
            k_r: 400.0,
            k_w: 44.0,
        }
    }
}

/// `vee` of a skew-symmetric matrix.
fn vee(m: &Mat3) -> Vec3 {
    Vec3::new(m[(2, 1)], m[(0, 2)], m[(1, 0)])
}

/// The attitude error `e_R` of `rotation` from `desired` (body coordinates, rad for small
/// errors; its norm is `sin` of the error angle).
pub fn attitude_error(rotation: &Mat3, desired: &Mat3) -> Vec3 {
    0.5 * vee(&(desired.transpose() * rotation - rotation.transpose() * desired))
}

impl AttitudeLoop {
    /// Body moments toward `desired` (rotation matrix) with desired body rates
    /// `desired_rates` (body coordinates of the desired frame), N m.
    pub fn moments_toward(
        &self,
        q: &Q,
        dq: &Q,
        desired: &Mat3,
        desired_rates: &Vec3,
        model: &Multibody,
    ) -> [f64; 3] {
        let trig = EulerTrig::new(q[idx::PHI], q[idx::THETA], q[idx::PSI]);
        self.moments_toward_trig(&trig, dq, desired, desired_rates, model)
    }

    /// [`AttitudeLoop::moments_toward`] with the sines and cosines of `q`'s Euler angles given
    /// (a controller that has them already).
    pub fn moments_toward_trig(
        &self,
        trig: &EulerTrig,
        dq: &Q,
        desired: &Mat3,
        desired_rates: &Vec3,
        model: &Multibody,
    ) -> [f64; 3] {
        let r = trig.world_from_body();
        let w = trig.body_rate(&Vec3::new(dq[idx::PHI], dq[idx::THETA], dq[idx::PSI]));
        let e_r = attitude_error(&r, desired);
        let e_w = w - r.transpose() * desired * desired_rates;
        let j = model.body_inertia_kg_m2();
        let m = j * (-self.k_r * e_r - self.k_w * e_w) + w.cross(&(j * w));
        [m.x, m.y, m.z]
    }

    /// Body moments toward the desired roll, pitch, yaw (Z-Y-X, rad) at rest, N m.
    pub fn moments_nm(
        &self,
        q: &Q,
        dq: &Q,
        desired_rpy_rad: [f64; 3],
        model: &Multibody,
    ) -> [f64; 3] {
        let [phi, theta, psi] = desired_rpy_rad;
        let desired = world_from_body_rotation(phi, theta, psi);
        self.moments_toward(q, dq, &desired, &Vec3::zeros(), model)
    }
}

/// The desired attitude that points the thrust along `force_world` (world coordinates, N)
/// with the body's x axis toward the yaw `yaw_rad` (Lee et al.'s `b3_d`, `b1_d`), its tilt
/// from the vertical limited to `max_tilt_rad`; with whether the limit acted. A force with no
/// upward part points the thrust straight up.
pub fn attitude_for_force(force_world: &Vec3, yaw_rad: f64, max_tilt_rad: f64) -> (Mat3, bool) {
    let mut b3 = if force_world.z > 1e-9 && force_world.iter().all(|x| x.is_finite()) {
        force_world.normalize()
    } else {
        Vec3::z()
    };
    let mut limited = false;
    let (sin_max, cos_max) = crate::math::sin_cos(max_tilt_rad);
    if b3.z < cos_max {
        // Keep the direction of the tilt, at the limit.
        let horizontal = crate::math::hypot(b3.x, b3.y);
        if horizontal > 0.0 {
            b3 = Vec3::new(
                b3.x / horizontal * sin_max,
                b3.y / horizontal * sin_max,
                cos_max,
            );
        }
        limited = true;
    }
    let (s, c) = crate::math::sin_cos(yaw_rad);
    let b1_c = Vec3::new(c, s, 0.0);
    let b2 = b3.cross(&b1_c).normalize();
    let b1 = b2.cross(&b3);
    (Mat3::from_columns(&[b1, b2, b3]), limited)
}

/// A thrust-vector law's step (the baselines'): the command, and what it says of itself: the
/// desired roll and pitch of `desired`, whether the tilt limit acted, as channel outputs the
/// desired acceleration (X, Y, Z, m/s^2), the moments and the joint torques.
pub fn thrust_vector_step(
    command: super::Command,
    acc_m_s2: [f64; 3],
    desired: &Mat3,
    tilt_limited: bool,
) -> super::ControlStep {
    let (moments_nm, joints) = match command {
        super::Command::ThrustMoments {
            moments_nm,
            joint_torques_nm,
            ..
        } => (moments_nm, joint_torques_nm),
        other => ([0.0; 3], other.joint_torques_nm()),
    };
    let mut step = super::ControlStep::of(command);
    step.attitude_desired_rad = roll_pitch_rad(desired);
    step.tilt_limited = tilt_limited;
    step.channel_u = [
        acc_m_s2[0],
        acc_m_s2[1],
        acc_m_s2[2],
        moments_nm[0],
        moments_nm[1],
        moments_nm[2],
        joints[0],
        joints[1],
    ];
    step
}

/// The roll and pitch (Z-Y-X) of a rotation, rad.
pub fn roll_pitch_rad(rotation: &Mat3) -> [f64; 2] {
    let e = crate::frames::euler_zyx_from_rotation(rotation);
    [e.x, e.y]
}
