//! The arm by computed torque, shared by the baseline controllers: a PD on each joint's error
//! plus the gravity and coupling terms of the nominal model (`docs/model.md`, the dynamics):
//!
//! `tau = [M(q) a + h(q, dq)]_joints`, `a = (a_X, a_Y, a_Z, 0, 0, 0, v_1, v_2)`,
//! `v_j = dd(theta_j,d) + k_d (d(theta_j,d) - d(theta_j)) + k_p (theta_j,d - theta_j)`,
//!
//! `M` the generalized mass matrix and `h` the bias forces (Coriolis, centrifugal, gravity)
//! with the payload the controller is told about, `a_X..a_Z` the body's desired acceleration.
//! Only the joints' rows of `M` and `h` are formed, by the tree's Newton-Euler
//! ([`Multibody::joint_rows`]): no solve.

use crate::dynamics::{AngleTrig, Multibody};
use crate::kinematics::{Q, idx};
use crate::trajectory::Sample;

/// The joint torques (Tm1, Tm2, N m) of computed torque with PD gains `k_p` (1/s^2) and `k_d`
/// (1/s) per unit inertia, toward the joint samples `joints`, with the body's desired
/// acceleration `body_acc_m_s2`.
pub fn computed_torque_nm(
    model: &Multibody,
    q: &Q,
    dq: &Q,
    joints: [Sample; 2],
    body_acc_m_s2: [f64; 3],
    gains: (f64, f64),
    payload_kg: f64,
) -> [f64; 2] {
    let trig = AngleTrig::of(q);
    computed_torque_trig_nm(
        model,
        q,
        dq,
        &trig,
        joints,
        body_acc_m_s2,
        gains,
        payload_kg,
    )
}

/// [`computed_torque_nm`] with the sines and cosines of `q`'s angles given (a controller that
/// has them already).
#[allow(clippy::too_many_arguments)]
pub fn computed_torque_trig_nm(
    model: &Multibody,
    q: &Q,
    dq: &Q,
    trig: &AngleTrig,
    joints: [Sample; 2],
    body_acc_m_s2: [f64; 3],
    gains: (f64, f64),
    payload_kg: f64,
) -> [f64; 2] {
    let (k_p, k_d) = gains;
    let rows = model.joint_rows(dq, trig, payload_kg);
    let mut a = [0.0; 8];
    a[idx::X] = body_acc_m_s2[0];
    a[idx::Y] = body_acc_m_s2[1];
    a[idx::Z] = body_acc_m_s2[2];
    for (k, s) in joints.iter().enumerate() {
        let j = idx::THETA1 + k;
        a[j] = s.acc + k_d * (s.vel - dq[j]) + k_p * (s.pos - q[j]);
    }
    let torque = |row: &[f64; 8], h: f64| row.iter().zip(&a).map(|(m, a)| m * a).sum::<f64>() + h;
    [
        torque(&rows.mass[0], rows.bias[0]),
        torque(&rows.mass[1], rows.bias[1]),
    ]
}
