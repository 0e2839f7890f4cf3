//! Exact rigid-body dynamics of the 8-DOF tree: floating quadrotor body (with link 0 fixed to
//! it), link 1 on joint 1, link 2 (and the payload) on joint 2.
//!
//! The paper's eqs. (28)-(35) are this model written axis by axis (with eq. 33's
//! `dtheta*dphi` read as `dtheta*dpsi`). Here it is derived once, in spatial-vector form:
//!
//! - Internally the velocity is `u = [v_B, omega_B, dtheta1, dtheta2]`, the body-origin velocity
//!   and the angular velocity both in body coordinates, related to `dq` by
//!   `u = S(q) dq`, `S = blockdiag(R^T, Jv, I_2)`.
//! - `M_u(q) du/dt + C_u(q, u) = tau_u` with `M_u` from the composite-rigid-body algorithm and
//!   `C_u` (Coriolis, centrifugal and gravity) from the recursive Newton-Euler algorithm with
//!   gravity entered as a fictitious base acceleration; solved for `du/dt` through the Schur
//!   complement of the 2 x 2 joint block (`M_u` is positive definite).
//! - Back to `q`: `ddX = R (dv_B + omega_B x v_B)` and
//!   `d2(eta2) = Jv^-1 (domega_B - dJv d(eta2))`.
//!
//! The generalized mass matrix in `q` is `M(q) = S^T M_u S`.

use crate::frames::{EULER_SINGULARITY_COS, EulerTrig, Mat3, Vec3, rot_x};
use crate::kinematics::{ArmGeometry, Q, idx};
use crate::math;
use crate::params::Params;
use crate::spatial::{AxisPermutation, Force, Inertia, Motion, RevoluteZ, Xform};
use nalgebra::{SMatrix, SVector};
use std::f64::consts::FRAC_PI_2;

/// An 8x8 matrix (mass matrices).
pub type Mat8 = SMatrix<f64, 8, 8>;
/// An 8-vector.
pub type Vec8 = SVector<f64, 8>;

/// What drives the tree besides gravity: the rotor wrench on the body and the joint torques.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneralizedInputs {
    /// Moment about the body origin and force on the body, both in body coordinates.
    pub body_wrench: Force,
    /// Tm1 (body on link 1) and Tm2 (link 1 on link 2), N m.
    pub joint_torques_nm: [f64; 2],
}

impl GeneralizedInputs {
    /// No wrench, no torque.
    pub fn zero() -> Self {
        Self {
            body_wrench: Force::zero(),
            joint_torques_nm: [0.0; 2],
        }
    }
}

/// Why the dynamics could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// The pitch is at +-pi/2, where Z-Y-X Euler rates are undefined.
    #[error(
        "pitch theta = {theta_rad:.6} rad is at the Z-Y-X Euler singularity (|cos(theta)| < 1e-6)"
    )]
    EulerSingularity {
        /// The pitch, rad.
        theta_rad: f64,
    },
    /// The mass matrix is not positive definite (non-finite input).
    #[error("the mass matrix is not positive definite (non-finite state or parameters)")]
    NotPositiveDefinite,
}

/// Per-body pose, velocity and inertia, in the body's own frame.
#[derive(Clone, Copy, Debug)]
pub struct BodyState {
    /// World rotation of the body frame.
    pub world_from_body_rotation: Mat3,
    /// World position of the body-frame origin, m.
    pub origin_world_m: Vec3,
    /// Spatial velocity in body coordinates.
    pub velocity: Motion,
    /// Inertia in body coordinates.
    pub inertia: Inertia,
}

/// Energy, momentum and centre of mass of the whole system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Invariants {
    /// Kinetic energy, J.
    pub kinetic_j: f64,
    /// Gravitational potential energy relative to Z = 0, J.
    pub potential_j: f64,
    /// Linear momentum in the world frame, kg m/s.
    pub linear_momentum_world: Vec3,
    /// Angular momentum about the world origin, world frame, kg m^2/s.
    pub angular_momentum_world: Vec3,
    /// Centre of mass of the whole system (body, links, payload), world, m.
    pub com_world_m: Vec3,
    /// Total mass, kg.
    pub mass_kg: f64,
}

impl Invariants {
    /// Kinetic plus potential energy, J.
    pub fn total_energy_j(&self) -> f64 {
        self.kinetic_j + self.potential_j
    }
}

/// The multibody model: constant mass properties and geometry derived from [`Params`]. It
/// holds no state; every call takes the state it works on.
#[derive(Clone, Debug)]
pub struct Multibody {
    /// The arm geometry.
    pub geometry: ArmGeometry,
    /// Quadrotor plus link 0, body coordinates.
    base_inertia: Inertia,
    /// Link 1 in its joint frame (x along the link).
    link1_inertia: Inertia,
    /// Link 2 (without payload) in its joint frame.
    link2_inertia: Inertia,
    /// Joint 1 in body coordinates.
    tree1_origin: Vec3,
    /// `R_link1_from_frame1^T = Rx(pi/2)^T`, as `rot_x` rounds it (`cos(pi/2)` = 6.1e-17:
    /// the trajectories are bit for bit those of this matrix).
    tree2_rotation_t: Mat3,
    /// Joint 2 in link-1 coordinates.
    tree2_origin: Vec3,
    /// g, m/s^2.
    gravity_m_s2: f64,
}

/// The composite-rigid-body terms of `M_u`, kept in block form
/// `M_u = [[A, B], [B^T, D]]`: `A` the 6x6 inertia of the whole system about the body origin,
/// `B` the two joint columns as forces on the body, `D` the 2x2 joint block.
#[derive(Clone, Copy, Debug)]
struct Crba {
    /// The composite inertia of everything, body coordinates (block A).
    ic0: Inertia,
    /// Joint 1's column of B, as a force in body coordinates.
    b1: Force,
    /// Joint 2's column of B.
    b2: Force,
    /// D = [[d11, d12], [d12, d22]].
    d11: f64,
    d12: f64,
    d22: f64,
}

/// `A^-1 (f, n)` for a rigid-body inertia A = (m, h = m c, ibar) about the body origin, given
/// `I_c^-1` (rotational inertia about the centre of mass): `domega = I_c^-1 (n - c x f)`,
/// `a = (f + h x domega) / m`. Returns (linear, angular).
#[inline]
fn rbi_solve(ic0: &Inertia, ic_inv: &Mat3, com: &Vec3, lin: &Vec3, ang: &Vec3) -> (Vec3, Vec3) {
    let domega = ic_inv * (ang - com.cross(lin));
    let a = (lin + ic0.h.cross(&domega)) / ic0.m;
    (a, domega)
}

impl Crba {
    /// `M_u x = r` by the Schur complement of the 2x2 joint block; `None` unless `M_u` is
    /// positive definite. `r` and `x` in `u` order (lin, ang, joint 1, joint 2).
    #[inline]
    fn solve(&self, r: &[f64; 8]) -> Option<[f64; 8]> {
        let ic0 = &self.ic0;
        if !(ic0.m > 0.0) {
            return None;
        }
        let com = ic0.h / ic0.m;
        // I_c = ibar + m [c]x[c]x = ibar - m (|c|^2 1 - c c^T).
        let i_c =
            ic0.ibar - (Mat3::identity() * com.norm_squared() - com * com.transpose()) * ic0.m;
        let ic_inv = i_c.try_inverse()?;
        let r_lin = Vec3::new(r[0], r[1], r[2]);
        let r_ang = Vec3::new(r[3], r[4], r[5]);
        let (x0_lin, x0_ang) = rbi_solve(ic0, &ic_inv, &com, &r_lin, &r_ang);
        let (y1_lin, y1_ang) = rbi_solve(ic0, &ic_inv, &com, &self.b1.lin, &self.b1.ang);
        let (y2_lin, y2_ang) = rbi_solve(ic0, &ic_inv, &com, &self.b2.lin, &self.b2.ang);
        let b_dot = |b: &Force, lin: &Vec3, ang: &Vec3| b.lin.dot(lin) + b.ang.dot(ang);
        // S = D - B^T A^-1 B.
        let s11 = self.d11 - b_dot(&self.b1, &y1_lin, &y1_ang);
        let s12 = self.d12 - b_dot(&self.b1, &y2_lin, &y2_ang);
        let s22 = self.d22 - b_dot(&self.b2, &y2_lin, &y2_ang);
        let det = s11 * s22 - s12 * s12;
        if !(s11 > 0.0 && det > 0.0 && det.is_finite()) {
            return None;
        }
        // y = S^-1 (r_joints - B^T A^-1 r).
        let g1 = r[6] - b_dot(&self.b1, &x0_lin, &x0_ang);
        let g2 = r[7] - b_dot(&self.b2, &x0_lin, &x0_ang);
        let j1 = (s22 * g1 - s12 * g2) / det;
        let j2 = (s11 * g2 - s12 * g1) / det;
        // x = A^-1 r - (A^-1 B) y.
        let lin = x0_lin - y1_lin * j1 - y2_lin * j2;
        let ang = x0_ang - y1_ang * j1 - y2_ang * j2;
        Some([lin.x, lin.y, lin.z, ang.x, ang.y, ang.z, j1, j2])
    }

    /// The full `M_u` (for the generalized mass matrix).
    fn assemble(&self) -> Mat8 {
        let ic0 = &self.ic0;
        let hx = crate::frames::skew(&ic0.h);
        let mut m = Mat8::zeros();
        for i in 0..3 {
            m[(i, i)] = ic0.m;
            for j in 0..3 {
                m[(3 + i, 3 + j)] = ic0.ibar[(i, j)];
                // In (ang, lin) order the block is [[ibar, [h]x], [-[h]x, m 1]].
                m[(3 + i, j)] = hx[(i, j)];
                m[(i, 3 + j)] = -hx[(i, j)];
            }
        }
        for i in 0..3 {
            m[(i, 6)] = self.b1.lin[i];
            m[(3 + i, 6)] = self.b1.ang[i];
            m[(i, 7)] = self.b2.lin[i];
            m[(3 + i, 7)] = self.b2.ang[i];
        }
        m[(6, 6)] = self.d11;
        m[(6, 7)] = self.d12;
        m[(7, 7)] = self.d22;
        for i in 0..6 {
            m[(6, i)] = m[(i, 6)];
            m[(7, i)] = m[(i, 7)];
        }
        m[(7, 6)] = m[(6, 7)];
        m
    }
}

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

fn rod_along(m: f64, axis: Vec3, length: f64) -> Inertia {
    // Uniform slender rod from the origin along `axis`: centre at half length, inertia
    // m L^2 / 12 about the two axes perpendicular to it through the centre, zero along it.
    let com = axis * (length / 2.0);
    let i_perp = m * length * length / 12.0;
    let i_c = (Mat3::identity() - axis * axis.transpose()) * i_perp;
    Inertia::from_com(m, &com, &i_c)
}

/// Everything the recursions compute once per state.
struct Kin {
    r: Mat3,
    x1: RevoluteZ<Frame0InBody>,
    x2: Xform,
    v0: Motion,
    v1: Motion,
    v2: Motion,
    i2: Inertia,
}

impl Multibody {
    /// Build the model from parameters (assumed validated).
    pub fn new(params: &Params) -> Self {
        let a = &params.arm;
        let q = &params.quadrotor;
        let quad = Inertia::from_com(
            q.mass_kg,
            &Vec3::zeros(),
            &Mat3::from_diagonal(&Vec3::new(
                q.inertia_xx_kg_m2,
                q.inertia_yy_kg_m2,
                q.inertia_zz_kg_m2,
            )),
        );
        let link0 = rod_along(a.link0_mass_kg, -Vec3::z(), a.link0_length_m);
        Self {
            geometry: ArmGeometry::from(a),
            base_inertia: quad + link0,
            link1_inertia: rod_along(a.link1_mass_kg, Vec3::x(), a.link1_length_m),
            link2_inertia: rod_along(a.link2_mass_kg, Vec3::x(), a.link2_length_m),
            tree1_origin: Vec3::new(0.0, 0.0, -a.link0_length_m),
            tree2_rotation_t: rot_x(FRAC_PI_2).transpose(),
            tree2_origin: Vec3::new(a.link1_length_m, 0.0, 0.0),
            gravity_m_s2: params.environment.gravity_m_s2,
        }
    }

    /// Total mass with a payload of `payload_kg`, kg.
    pub fn total_mass_kg(&self, payload_kg: f64) -> f64 {
        self.base_inertia.m + self.link1_inertia.m + self.link2_inertia.m + payload_kg
    }

    /// The rotational inertia of the body (the quadrotor with link 0) about the body origin,
    /// body coordinates, kg m^2.
    pub fn body_inertia_kg_m2(&self) -> Mat3 {
        self.base_inertia.ibar
    }

    /// g, m/s^2.
    pub fn gravity_m_s2(&self) -> f64 {
        self.gravity_m_s2
    }

    /// Link 2's inertia with the payload as a point mass at its tip.
    #[inline]
    fn link2_with_payload(&self, payload_kg: f64) -> Inertia {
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
    fn kin(&self, q: &Q, dq: &Q, payload_kg: f64) -> (EulerTrig, Kin) {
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
    fn kin_u(&self, r: &Mat3, theta: [f64; 2], u: &[f64; 8], payload_kg: f64) -> Kin {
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

    /// The composite-rigid-body algorithm: `M_u` in block form.
    #[inline(always)]
    fn crba(&self, k: &Kin) -> Crba {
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

    /// `C_u` (recursive Newton-Euler with zero acceleration, gravity as base acceleration).
    #[inline(always)]
    fn bias_u(&self, k: &Kin, dtheta: [f64; 2]) -> [f64; 8] {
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

    /// Forward dynamics: `ddq` from `q`, `dq`, the inputs and the payload mass on the gripper.
    pub fn forward_dynamics(
        &self,
        q: &Q,
        dq: &Q,
        inputs: &GeneralizedInputs,
        payload_kg: f64,
    ) -> Result<Q, DynamicsError> {
        self.forward_dynamics_with(
            q,
            dq,
            |_| inputs.body_wrench,
            inputs.joint_torques_nm,
            payload_kg,
        )
    }

    /// Forward dynamics with the body wrench computed from the body angular velocity (for
    /// the rotors' gyroscopic term) by `body_wrench`, so that nothing is computed twice.
    #[inline]
    pub fn forward_dynamics_with(
        &self,
        q: &Q,
        dq: &Q,
        body_wrench: impl FnOnce(&Vec3) -> Force,
        joint_torques_nm: [f64; 2],
        payload_kg: f64,
    ) -> Result<Q, DynamicsError> {
        self.forward_dynamics_with_motion(
            q,
            dq,
            |v, _| body_wrench(&v.ang),
            joint_torques_nm,
            payload_kg,
        )
    }

    /// Forward dynamics with the body wrench (body coordinates, at the body origin) computed
    /// by `body_wrench` from the body's spatial velocity in body coordinates and
    /// `world_from_body` (for forces that depend on the airspeed or are given in {E}).
    #[inline]
    pub fn forward_dynamics_with_motion(
        &self,
        q: &Q,
        dq: &Q,
        body_wrench: impl FnOnce(&Motion, &Mat3) -> Force,
        joint_torques_nm: [f64; 2],
        payload_kg: f64,
    ) -> Result<Q, DynamicsError> {
        let (trig, k) = self.kin(q, dq, payload_kg);
        if trig.ct.abs() < EULER_SINGULARITY_COS {
            return Err(DynamicsError::EulerSingularity {
                theta_rad: q[idx::THETA],
            });
        }
        let du = self.solve_u(
            &k,
            [dq[idx::THETA1], dq[idx::THETA2]],
            body_wrench,
            joint_torques_nm,
        )?;
        let dv = Vec3::new(du[0], du[1], du[2]);
        let domega = Vec3::new(du[3], du[4], du[5]);
        let dd_pos = k.r * (dv + k.v0.ang.cross(&k.v0.lin));
        let deta = Vec3::new(dq[idx::PHI], dq[idx::THETA], dq[idx::PSI]);
        let dd_eta = trig.euler_acceleration(&deta, &domega);
        Ok([
            dd_pos.x, dd_pos.y, dd_pos.z, dd_eta.x, dd_eta.y, dd_eta.z, du[6], du[7],
        ])
    }

    /// `M_u du = (w; tau) - C_u`: the accelerations in `u` order (the body's linear and
    /// angular acceleration in body coordinates, the joints').
    #[inline(always)]
    fn solve_u(
        &self,
        k: &Kin,
        dtheta: [f64; 2],
        body_wrench: impl FnOnce(&Motion, &Mat3) -> Force,
        joint_torques_nm: [f64; 2],
    ) -> Result<[f64; 8], DynamicsError> {
        let m = self.crba(k);
        let c = self.bias_u(k, dtheta);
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

    /// Forward dynamics in the body's own coordinates, for any attitude (no Euler angles, so
    /// no singularity): from `world_from_body`, the joint angles and
    /// `u = (v_B, omega_B, dtheta1, dtheta2)` (the body's velocity and angular velocity in
    /// {B}), the derivative `du/dt` in the same order. The floating base on SO(3)
    /// ([`crate::plant`]) integrates with it.
    #[inline]
    pub fn forward_dynamics_body(
        &self,
        world_from_body: &Mat3,
        theta: [f64; 2],
        u: &[f64; 8],
        body_wrench: impl FnOnce(&Motion, &Mat3) -> Force,
        joint_torques_nm: [f64; 2],
        payload_kg: f64,
    ) -> Result<[f64; 8], DynamicsError> {
        let k = self.kin_u(world_from_body, theta, u, payload_kg);
        self.solve_u(&k, [u[6], u[7]], body_wrench, joint_torques_nm)
    }

    /// [`Multibody::invariants`] of a state given by the base's pose, the joint angles and
    /// `u` (as [`Multibody::forward_dynamics_body`] takes it).
    pub fn invariants_body(
        &self,
        world_from_body: &Mat3,
        position_m: &Vec3,
        theta: [f64; 2],
        u: &[f64; 8],
        payload_kg: f64,
    ) -> Invariants {
        let k = self.kin_u(world_from_body, theta, u, payload_kg);
        self.invariants_of(&self.bodies_of(&k, *position_m))
    }

    /// `S(q) = blockdiag(R^T, Jv, I_2)`, so that `u = S dq`.
    fn velocity_map(q: &Q) -> Mat8 {
        let trig = EulerTrig::new(q[idx::PHI], q[idx::THETA], q[idx::PSI]);
        let r = trig.world_from_body();
        let j = trig.jv();
        let mut s = Mat8::zeros();
        for i in 0..3 {
            for c in 0..3 {
                s[(i, c)] = r[(c, i)];
                s[(3 + i, 3 + c)] = j[(i, c)];
            }
        }
        s[(6, 6)] = 1.0;
        s[(7, 7)] = 1.0;
        s
    }

    /// The generalized mass matrix `M(q)` in `ddq` (`M(q) ddq + h(q, dq) = tau`).
    pub fn mass_matrix(&self, q: &Q, payload_kg: f64) -> Mat8 {
        let (_, k) = self.kin(q, &[0.0; 8], payload_kg);
        let s = Self::velocity_map(q);
        s.transpose() * self.crba(&k).assemble() * s
    }

    /// Generalized momentum `M(q) dq`.
    pub fn generalized_momentum(&self, q: &Q, dq: &Q, payload_kg: f64) -> Vec8 {
        self.mass_matrix(q, payload_kg) * Vec8::from(*dq)
    }

    /// Pose, velocity and inertia of the three bodies (base, link 1, link 2 with payload).
    pub fn body_states(&self, q: &Q, dq: &Q, payload_kg: f64) -> [BodyState; 3] {
        let (_, k) = self.kin(q, dq, payload_kg);
        self.bodies_of(&k, Vec3::new(q[idx::X], q[idx::Y], q[idx::Z]))
    }

    fn bodies_of(&self, k: &Kin, p0: Vec3) -> [BodyState; 3] {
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

    /// Energy, momentum and centre of mass.
    pub fn invariants(&self, q: &Q, dq: &Q, payload_kg: f64) -> Invariants {
        self.invariants_of(&self.body_states(q, dq, payload_kg))
    }

    fn invariants_of(&self, bodies: &[BodyState; 3]) -> Invariants {
        let mut out = Invariants {
            kinetic_j: 0.0,
            potential_j: 0.0,
            linear_momentum_world: Vec3::zeros(),
            angular_momentum_world: Vec3::zeros(),
            com_world_m: Vec3::zeros(),
            mass_kg: 0.0,
        };
        for b in bodies {
            let i = &b.inertia;
            let v = &b.velocity;
            let momentum = i.mul_motion(v);
            out.kinetic_j += 0.5 * v.dot(&momentum);
            let c_local = i.com();
            let c_world = b.world_from_body_rotation * c_local + b.origin_world_m;
            out.potential_j += i.m * self.gravity_m_s2 * c_world.z;
            // Linear momentum: m v_com; v_com = v_origin + omega x c (body coordinates).
            let p_world = b.world_from_body_rotation * momentum.lin;
            out.linear_momentum_world += p_world;
            // Angular momentum about the body origin is momentum.ang; about the world origin
            // add origin x p.
            out.angular_momentum_world +=
                b.world_from_body_rotation * momentum.ang + b.origin_world_m.cross(&p_world);
            out.com_world_m += c_world * i.m;
            out.mass_kg += i.m;
        }
        out.com_world_m /= out.mass_kg;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::body_from_frame0_rotation;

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

    #[test]
    fn mass_matrix_matches_kinetic_energy() {
        let mb = Multibody::new(&Params::default());
        let q = [0.1, -0.2, 1.0, 0.3, -0.2, 0.8, 1.2, -0.4];
        let dq = [0.5, -0.3, 0.2, 0.7, -0.4, 0.9, 1.5, -2.0];
        let m = mb.mass_matrix(&q, 0.15);
        let v = Vec8::from(dq);
        let ke = 0.5 * (v.transpose() * m * v)[0];
        let inv = mb.invariants(&q, &dq, 0.15);
        assert!(
            (ke - inv.kinetic_j).abs() < 1e-13 * ke.max(1.0),
            "{ke} vs {}",
            inv.kinetic_j
        );
    }
}
