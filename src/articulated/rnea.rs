//! The recursive Newton-Euler algorithm (Featherstone, table 5.1) on the floating tree: the
//! generalized force `tau = M(q) a + h(q, v)` that gives the acceleration `a`, gravity in `h`
//! by accelerating the base upward at `g` (the base's part of `tau` is the wrench it needs).

use super::{Data, forward_kinematics};
use crate::frames::{Pose, Vec3};
use crate::spatial::Motion;
use crate::vehicle::Vehicle;

/// `tau = M a + h` into `tau` (`nv`), for the base at `world_from_base` with velocity
/// `v_base` and acceleration `a_base` (body coordinates), the joints at `q`, `dq`, `ddq`.
/// Runs [`forward_kinematics`] first.
#[allow(clippy::too_many_arguments)]
pub fn rnea(
    vehicle: &Vehicle,
    data: &mut Data,
    world_from_base: &Pose,
    q: &[f64],
    v_base: &Motion,
    dq: &[f64],
    a_base: &Motion,
    ddq: &[f64],
    tau: &mut [f64],
) {
    forward_kinematics(vehicle, data, world_from_base, q);
    rnea_after_fk(vehicle, data, v_base, dq, a_base, ddq, tau);
}

/// [`rnea`] with the kinematics already computed for this configuration.
pub fn rnea_after_fk(
    vehicle: &Vehicle,
    data: &mut Data,
    v_base: &Motion,
    dq: &[f64],
    a_base: &Motion,
    ddq: &[f64],
    tau: &mut [f64],
) {
    let n = vehicle.bodies.len();
    // Gravity as the base accelerating up at g: a_0 = a_base - X_0 a_g.
    let up = data.world_from_body[0]
        .rotation
        .tr_mul(&Vec3::new(0.0, 0.0, vehicle.gravity_m_s2));
    data.v[0] = *v_base;
    data.a[0] = a_base.plus_linear(&up);
    let i0 = data.inertia[0];
    data.f[0] = i0.mul_motion(&data.a[0]) + data.v[0].cross_force(&i0.mul_motion(&data.v[0]));
    for i in 1..n {
        let b = &vehicle.bodies[i];
        let s = data.s[i];
        let vj = s.scaled(dq[i - 1]);
        let x = &data.x_parent[i];
        let v = x.apply_motion(&data.v[b.parent]) + vj;
        let a = x.apply_motion(&data.a[b.parent]) + s.scaled(ddq[i - 1]) + v.cross_motion(&vj);
        let inertia = data.inertia[i];
        data.f[i] = inertia.mul_motion(&a) + v.cross_force(&inertia.mul_motion(&v));
        data.v[i] = v;
        data.a[i] = a;
    }
    for i in (1..n).rev() {
        let p = vehicle.bodies[i].parent;
        tau[6 + i - 1] = data.s[i].dot(&data.f[i]);
        let up = data.x_parent[i].transpose_force(&data.f[i]);
        data.f[p] = data.f[p] + up;
    }
    let f0 = super::force_to_six(&data.f[0]);
    tau[..6].copy_from_slice(&f0);
}

/// The bias `h(q, v)` (Pinocchio's `nonLinearEffects`: `rnea` with zero acceleration) into
/// `data.bias`, the kinematics already computed.
pub fn bias_after_fk(vehicle: &Vehicle, data: &mut Data, v_base: &Motion, dq: &[f64]) {
    let mut bias = std::mem::take(&mut data.bias);
    let zero = std::mem::take(&mut data.zeros);
    rnea_after_fk(vehicle, data, v_base, dq, &Motion::zero(), &zero, &mut bias);
    data.bias = bias;
    data.zeros = zero;
}
