//! The arm by computed torque, shared by the baseline controllers: a PD on each joint's error
//! plus the gravity and coupling terms of the nominal model (`docs/model.md`, the dynamics):
//!
//! `tau = [M(q) a + h(q, dq)]_joints`, `a = (a_X, a_Y, a_Z, 0, 0, 0, v_1, v_2)`,
//! `v_j = dd(theta_j,d) + k_d (d(theta_j,d) - d(theta_j)) + k_p (theta_j,d - theta_j)`,
//!
//! `M` the generalized mass matrix and `h` the bias forces (Coriolis, centrifugal, gravity)
//! with the payload the controller is told about, `a_X..a_Z` the body's desired acceleration.
//! `h` comes from the model's forward dynamics without inputs: `h = -M ddq_0`.

use crate::dynamics::{GeneralizedInputs, Multibody, Vec8};
use crate::kinematics::{Q, idx};
use crate::trajectory::Sample;

/// The joint torques (Tm1, Tm2, N m) of computed torque with PD gains `k_p` (1/s^2) and `k_d`
/// (1/s) per unit inertia, toward the joint samples `joints`, with the body's desired
/// acceleration `body_acc_m_s2`. At the Euler singularity (no bias forces) the PD alone,
/// scaled by the joints' inertia.
pub fn computed_torque_nm(
    model: &Multibody,
    q: &Q,
    dq: &Q,
    joints: [Sample; 2],
    body_acc_m_s2: [f64; 3],
    gains: (f64, f64),
    payload_kg: f64,
) -> [f64; 2] {
    let (k_p, k_d) = gains;
    let m = model.mass_matrix(q, payload_kg);
    let mut a = Vec8::zeros();
    a[idx::X] = body_acc_m_s2[0];
    a[idx::Y] = body_acc_m_s2[1];
    a[idx::Z] = body_acc_m_s2[2];
    for (k, s) in joints.iter().enumerate() {
        let j = idx::THETA1 + k;
        a[j] = s.acc + k_d * (s.vel - dq[j]) + k_p * (s.pos - q[j]);
    }
    let mut tau = m * a;
    if let Ok(ddq0) = model.forward_dynamics(q, dq, &GeneralizedInputs::zero(), payload_kg) {
        tau -= m * Vec8::from(ddq0);
    }
    [tau[idx::THETA1], tau[idx::THETA2]]
}
