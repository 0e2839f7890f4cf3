//! The tree link frame by link frame: each body's frame, velocity and inertia carried from
//! the body through joint 1 and joint 2 by spatial transforms (Featherstone's recursions as
//! written for a general tree). The bodies' poses and velocities ([`Multibody::body_states`],
//! the energy and momentum) come from here; the recursions' mass matrix and bias forces are
//! the reference against which the tests check the body-frame ones of [`super::tree`].

use super::{BodyState, Multibody};
#[cfg(test)]
use super::{Crba, DynamicsError};
use crate::frames::{EulerTrig, Mat3, Vec3};
use crate::kinematics::{Q, idx};
use crate::math;
#[cfg(test)]
use crate::spatial::Force;
use crate::spatial::{AxisPermutation, Inertia, Motion, RevoluteZ, Xform};

/// Joint 1's fixed rotation `T1 = R_body_from_0^T`
/// ([`crate::kinematics::body_from_frame0_rotation`]): `T1 v = (-v_y, -v_z, v_x)`.
#[derive(Clone, Copy, Debug)]
pub struct Frame0InBody;

impl AxisPermutation for Frame0InBody {
    #[inline(always)]
    fn apply(v: &Vec3) -> Vec3 {
        Vec3::new(-v.y, -v.z, v.x)
    }
    #[inline(always)]
    fn apply_transpose(w: &Vec3) -> Vec3 {
        Vec3::new(w.z, -w.x, -w.y)
    }
}

/// `Rz(theta)^T * t`, touching only the two rows the rotation mixes (joint 2, whose fixed
/// rotation is not an exact permutation).
#[inline]
fn rot_z_transpose_mul(theta_rad: f64, t: &Mat3) -> Mat3 {
    let (s, c) = math::sin_cos(theta_rad);
    let mut out = *t;
    for j in 0..3 {
        let (a, b) = (t[(0, j)], t[(1, j)]);
        out[(0, j)] = c * a + s * b;
        out[(1, j)] = -s * a + c * b;
    }
    out
}

/// Everything the recursions compute once per state.
pub(super) struct Kin {
    pub r: Mat3,
    pub x1: RevoluteZ<Frame0InBody>,
    pub x2: Xform,
    pub v0: Motion,
    pub v1: Motion,
    pub v2: Motion,
    pub i2: Inertia,
}

impl Multibody {
    /// Link 2's inertia with the payload as a point mass at its tip.
    #[inline]
    pub(super) fn link2_with_payload(&self, payload_kg: f64) -> Inertia {
        if payload_kg > 0.0 {
            // A point mass at (L2, 0, 0): h = m (L2, 0, 0), ibar = m diag(0, L2^2, L2^2).
            let l2 = self.geometry.l2_m;
            let ml2sq = payload_kg * l2 * l2;
            self.link2_inertia
                + Inertia {
                    m: payload_kg,
                    h: Vec3::new(payload_kg * l2, 0.0, 0.0),
                    ibar: Mat3::from_diagonal(&Vec3::new(0.0, ml2sq, ml2sq)),
                }
        } else {
            self.link2_inertia
        }
    }

    #[inline(always)]
    pub(super) fn kin(&self, q: &Q, dq: &Q, payload_kg: f64) -> (EulerTrig, Kin) {
        let trig = EulerTrig::new(q[idx::PHI], q[idx::THETA], q[idx::PSI]);
        let r = trig.world_from_body();
        let omega_b = trig.body_rate(&Vec3::new(dq[idx::PHI], dq[idx::THETA], dq[idx::PSI]));
        let v_b = r.tr_mul(&Vec3::new(dq[idx::X], dq[idx::Y], dq[idx::Z]));
        let k = self.kin_body(
            r,
            omega_b,
            v_b,
            [q[idx::THETA1], q[idx::THETA2]],
            [dq[idx::THETA1], dq[idx::THETA2]],
            payload_kg,
        );
        (trig, k)
    }

    /// [`Kin`] from the base's rotation, the joint angles and `u = (v_B, omega_B, dtheta)`.
    #[inline]
    pub(super) fn kin_u(&self, r: &Mat3, theta: [f64; 2], u: &[f64; 8], payload_kg: f64) -> Kin {
        self.kin_body(
            *r,
            Vec3::new(u[3], u[4], u[5]),
            Vec3::new(u[0], u[1], u[2]),
            theta,
            [u[6], u[7]],
            payload_kg,
        )
    }

    /// [`Kin`] from the base's rotation and body-frame velocities (no Euler angles).
    #[inline(always)]
    fn kin_body(
        &self,
        r: Mat3,
        omega_b: Vec3,
        v_b: Vec3,
        theta: [f64; 2],
        dtheta: [f64; 2],
        payload_kg: f64,
    ) -> Kin {
        let x1 = RevoluteZ::new(theta[0], self.tree1_origin);
        let x2 = Xform {
            e: rot_z_transpose_mul(theta[1], &self.tree2_rotation_t),
            r: self.tree2_origin,
        };
        let v0 = Motion {
            ang: omega_b,
            lin: v_b,
        };
        let v1 = x1.apply_motion(&v0).plus_about_z(dtheta[0]);
        let v2 = x2.apply_motion(&v1).plus_about_z(dtheta[1]);
        Kin {
            r,
            x1,
            x2,
            v0,
            v1,
            v2,
            i2: self.link2_with_payload(payload_kg),
        }
    }

    /// The composite-rigid-body algorithm link frame by link frame: `M_u` in block form.
    #[cfg(test)]
    pub(super) fn crba_links(&self, k: &Kin) -> Crba {
        let ic2 = k.i2;
        let ic1 = self.link1_inertia + k.x2.transpose_inertia(&ic2);
        let ic0 = self.base_inertia + k.x1.transpose_inertia(&ic1);
        // Joint 2's column: I^c_2 S_2, carried to link 1 and to the body.
        let f2 = ic2.mul_about_z();
        let f2_1 = k.x2.transpose_force(&f2);
        let b2 = k.x1.transpose_force(&f2_1);
        // Joint 1's column.
        let f1 = ic1.mul_about_z();
        let b1 = k.x1.transpose_force(&f1);
        Crba {
            ic0,
            b1,
            b2,
            d11: f1.ang.z,
            d12: f2_1.ang.z,
            d22: f2.ang.z,
        }
    }

    /// `C_u` (recursive Newton-Euler with zero acceleration, gravity as base acceleration),
    /// link frame by link frame.
    #[cfg(test)]
    pub(super) fn bias_links(&self, k: &Kin, dtheta: [f64; 2]) -> [f64; 8] {
        let g0 = k.r.tr_mul(&Vec3::new(0.0, 0.0, -self.gravity_m_s2));
        // The base accelerates at -g (no angular part): the products with zero are left out.
        let a0_lin = -g0;
        let a1 = k.x1.apply_linear(&a0_lin) + k.v1.cross_about_z(dtheta[0]);
        let a2 = k.x2.apply_motion(&a1) + k.v2.cross_about_z(dtheta[1]);
        let f0 = self.base_inertia.mul_linear(&a0_lin)
            + k.v0.cross_force(&self.base_inertia.mul_motion(&k.v0));
        let f1 = self.link1_inertia.mul_motion(&a1)
            + k.v1.cross_force(&self.link1_inertia.mul_motion(&k.v1));
        let f2 = k.i2.mul_motion(&a2) + k.v2.cross_force(&k.i2.mul_motion(&k.v2));
        let f1 = f1 + k.x2.transpose_force(&f2);
        let f0 = f0 + k.x1.transpose_force(&f1);
        [
            f0.lin.x, f0.lin.y, f0.lin.z, f0.ang.x, f0.ang.y, f0.ang.z, f1.ang.z, f2.ang.z,
        ]
    }

    /// `M_u du = (w; tau) - C_u`: the accelerations in `u` order (the body's linear and
    /// angular acceleration in body coordinates, the joints').
    #[cfg(test)]
    pub(super) fn solve_links(
        &self,
        k: &Kin,
        dtheta: [f64; 2],
        body_wrench: impl FnOnce(&Motion, &Mat3) -> Force,
        joint_torques_nm: [f64; 2],
    ) -> Result<[f64; 8], DynamicsError> {
        let m = self.crba_links(k);
        let c = self.bias_links(k, dtheta);
        let w = body_wrench(&k.v0, &k.r);
        let rhs = [
            w.lin.x - c[0],
            w.lin.y - c[1],
            w.lin.z - c[2],
            w.ang.x - c[3],
            w.ang.y - c[4],
            w.ang.z - c[5],
            joint_torques_nm[0] - c[6],
            joint_torques_nm[1] - c[7],
        ];
        m.solve(&rhs).ok_or(DynamicsError::NotPositiveDefinite)
    }

    pub(super) fn bodies_of(&self, k: &Kin, p0: Vec3) -> [BodyState; 3] {
        let r1 = k.r * k.x1.rotation().transpose();
        let p1 = k.r * k.x1.r + p0;
        let r2 = r1 * k.x2.e.transpose();
        let p2 = r1 * k.x2.r + p1;
        [
            BodyState {
                world_from_body_rotation: k.r,
                origin_world_m: p0,
                velocity: k.v0,
                inertia: self.base_inertia,
            },
            BodyState {
                world_from_body_rotation: r1,
                origin_world_m: p1,
                velocity: k.v1,
                inertia: self.link1_inertia,
            },
            BodyState {
                world_from_body_rotation: r2,
                origin_world_m: p2,
                velocity: k.v2,
                inertia: k.i2,
            },
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::body_from_frame0_rotation;
    use crate::params::Params;

    #[test]
    fn the_joints_fixed_rotations_are_the_models() {
        let t1 = body_from_frame0_rotation().transpose();
        assert_eq!(Frame0InBody::matrix(), t1);
        let w = Vec3::new(-0.7, 0.4, 1.9);
        assert_eq!(Frame0InBody::apply_transpose(&w), t1.transpose() * w);
        // Joint 1's transform is the general one with E = Rz^T T1, to the bit.
        let theta = 1.234;
        let x = RevoluteZ::<Frame0InBody>::new(theta, Vec3::new(0.0, 0.0, -0.1));
        let general = Xform {
            e: rot_z_transpose_mul(theta, &t1),
            r: x.r,
        };
        assert_eq!(x.rotation(), general.e);
        let m = Motion {
            ang: Vec3::new(0.3, -1.0, 0.5),
            lin: Vec3::new(1.0, 2.0, -0.5),
        };
        assert_eq!(x.apply_motion(&m), general.apply_motion(&m));
        let f = Force {
            ang: Vec3::new(-0.2, 0.4, 0.1),
            lin: Vec3::new(3.0, -1.0, 0.7),
        };
        assert_eq!(x.transpose_force(&f), general.transpose_force(&f));
        let mb = Multibody::new(&Params::default());
        let i = mb.link1_inertia + general.transpose_inertia(&mb.link2_with_payload(0.2));
        assert_eq!(x.transpose_inertia(&i), general.transpose_inertia(&i));
    }
}
