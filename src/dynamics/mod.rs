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
//!   `C_u`'s Coriolis and centrifugal part from Newton-Euler on the links' points, both with
//!   every quantity in the body's coordinates ([`tree`]; [`links`] has the spatial recursions
//!   link frame by link frame, for the bodies' poses and as the tests' reference); solved for
//!   `du/dt` through the Schur complement of the 2 x 2 joint block (`M_u` is positive definite).
//!   Gravity is the base accelerating at `-g`, `C_u`'s gravity part `M_u (a_g; 0; 0)`: it comes
//!   off the body's linear acceleration after the solve.
//! - Back to `q`: `ddX = R (dv_B + omega_B x v_B)` and
//!   `d2(eta2) = Jv^-1 (domega_B - dJv d(eta2))`.
//!
//! The generalized mass matrix in `q` is `M(q) = S^T M_u S`.

mod links;
mod tree;

pub use links::Frame0InBody;

use crate::frames::{EULER_SINGULARITY_COS, EulerTrig, Mat3, Vec3, rot_x};
use crate::kinematics::{ArmGeometry, Q, idx};
use crate::math;
use crate::params::Params;
use crate::spatial::{Force, Inertia, Motion};
use nalgebra::{SMatrix, SVector};
use std::f64::consts::FRAC_PI_2;
use tree::Rod;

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

/// The sines and cosines of a state's five angles: the Euler angles and the two joints'.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngleTrig {
    /// Of `phi`, `theta`, `psi`.
    pub euler: EulerTrig,
    /// `(sin, cos)` of `theta1` and `theta2`.
    pub joints: [(f64, f64); 2],
}

impl AngleTrig {
    /// Of `q`'s angles.
    #[inline]
    pub fn of(q: &Q) -> Self {
        Self {
            euler: EulerTrig::new(q[idx::PHI], q[idx::THETA], q[idx::PSI]),
            joints: [math::sin_cos(q[idx::THETA1]), math::sin_cos(q[idx::THETA2])],
        }
    }
}

/// The joints' rows of the equations of motion `M(q) ddq + h(q, dq) = tau`
/// ([`Multibody::joint_rows`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointRows {
    /// Rows theta1 and theta2 of `M(q)`, in `q`'s order.
    pub mass: [[f64; 8]; 2],
    /// `h`'s entries theta1 and theta2 (Coriolis, centrifugal, gravity), N m.
    pub bias: [f64; 2],
}

/// [`AngleTrig`] of states near one state (a plant step's RK4 stages near the step's start),
/// by [`math::SinCosNearMany`] (the five angles' series side by side).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngleTrigNear(math::SinCosNearMany<5>);

/// `q`'s five angles: the Euler angles, then the joints'.
#[inline(always)]
fn angles(q: &Q) -> [f64; 5] {
    [
        q[idx::PHI],
        q[idx::THETA],
        q[idx::PSI],
        q[idx::THETA1],
        q[idx::THETA2],
    ]
}

impl AngleTrigNear {
    /// Near `q`.
    #[inline(always)]
    pub fn new(q: &Q) -> Self {
        Self(math::SinCosNearMany::new(angles(q)))
    }

    /// The cosine of the start's pitch `theta`.
    #[inline]
    pub fn cos_theta(&self) -> f64 {
        self.0.start(1).1
    }

    /// Of `q`'s angles.
    #[inline(always)]
    pub fn at(&self, q: &Q) -> AngleTrig {
        let [phi, theta, psi, t1, t2] = self.0.at(&angles(q));
        AngleTrig {
            euler: EulerTrig::from_sin_cos([phi, theta, psi]),
            joints: [t1, t2],
        }
    }
}

/// The wrench on the body (body coordinates, at the body origin) from the body's spatial
/// velocity in body coordinates and `world_from_body`: a closure, or a value whose method is
/// always inlined (the plant step's AVX2 build passes one, so that the wrench is computed in
/// that build's code: a closure is a function of its own when the compiler does not inline
/// it).
pub trait BodyWrench {
    /// The wrench at `v` with the body at `world_from_body`.
    fn body_wrench(self, v: &Motion, world_from_body: &Mat3) -> Force;
}

impl<F: FnOnce(&Motion, &Mat3) -> Force> BodyWrench for F {
    #[inline(always)]
    fn body_wrench(self, v: &Motion, world_from_body: &Mat3) -> Force {
        self(v, world_from_body)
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
    /// The same by its non-zero entries.
    base_body: BaseBody,
    /// Link 1 in its joint frame (x along the link).
    link1_inertia: Inertia,
    /// Link 2 (without payload) in its joint frame.
    link2_inertia: Inertia,
    /// Link 1 by its moments along its axis from joint 1.
    link1_rod: Rod,
    /// Link 2 (without payload) by its moments along its axis from joint 2.
    link2_rod: Rod,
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

/// The base (the quadrotor with link 0) by the entries of its inertia about the body origin
/// that are not zero: its principal axes are the body's and its centre of mass is on the z
/// axis (link 0 hangs along -z), so `h = (0, 0, hz)` and `ibar` is diagonal.
#[derive(Clone, Copy, Debug)]
struct BaseBody {
    m: f64,
    hz: f64,
    ixx: f64,
    iyy: f64,
    izz: f64,
}

impl BaseBody {
    fn new(i: &Inertia) -> Self {
        let b = &i.ibar;
        debug_assert!(
            i.h.x == 0.0
                && i.h.y == 0.0
                && b[(0, 1)] == 0.0
                && b[(0, 2)] == 0.0
                && b[(1, 2)] == 0.0,
            "the base's centre of mass is on the body's z axis and its axes are principal"
        );
        Self {
            m: i.m,
            hz: i.h.z,
            ixx: b[(0, 0)],
            iyy: b[(1, 1)],
            izz: b[(2, 2)],
        }
    }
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

/// A symmetric 3x3 matrix by its six distinct entries.
#[derive(Clone, Copy, Debug)]
struct Sym3 {
    xx: f64,
    yy: f64,
    zz: f64,
    xy: f64,
    xz: f64,
    yz: f64,
}

impl Sym3 {
    /// The adjugate (the transposed cofactors) and `1 / det`, so that the inverse is
    /// `adj / det`; `None` unless positive definite (Sylvester's criterion: the leading minors
    /// `xx`, `xx yy - xy^2` and the determinant all > 0; false for NaN). Kept apart, a product
    /// with the inverse is `(adj v) / det`: the adjugate's products need not wait for the
    /// division.
    #[inline(always)]
    fn adjugate_positive_definite(&self) -> Option<(Sym3, f64)> {
        let Sym3 {
            xx,
            yy,
            zz,
            xy,
            xz,
            yz,
        } = *self;
        let c_xx = yy * zz - yz * yz;
        let c_xy = xz * yz - xy * zz;
        let c_xz = xy * yz - xz * yy;
        let c_zz = xx * yy - xy * xy;
        let det = xx * c_xx + xy * c_xy + xz * c_xz;
        if !(xx > 0.0 && c_zz > 0.0 && det > 0.0 && det.is_finite()) {
            return None;
        }
        let adj = Sym3 {
            xx: c_xx,
            yy: xx * zz - xz * xz,
            zz: c_zz,
            xy: c_xy,
            xz: c_xz,
            yz: xy * xz - xx * yz,
        };
        Some((adj, 1.0 / det))
    }

    #[inline(always)]
    fn mul(&self, v: &Vec3) -> Vec3 {
        Vec3::new(
            self.xx * v.x + self.xy * v.y + self.xz * v.z,
            self.xy * v.x + self.yy * v.y + self.yz * v.z,
            self.xz * v.x + self.yz * v.y + self.zz * v.z,
        )
    }
}

/// `A^-1 (f, n)` for the rigid-body inertia `A = (m, h = m c, ibar)` of the whole system
/// about the body origin, by its centre of mass `c`, `1/m` and `I_c^-1 = adj(I_c) / det(I_c)`
/// (`I_c` the rotational inertia about the centre of mass):
/// `domega = (adj(I_c) u) / det(I_c)` with `u = n - c x f`, and `a = f/m + c x domega`, each
/// part a method of its own.
#[derive(Clone, Copy, Debug)]
struct RigidSolve {
    com: Vec3,
    inv_m: f64,
    /// The adjugate of `I_c`.
    ic_adj: Sym3,
    /// `1 / det(I_c)`.
    ic_inv_det: f64,
}

impl RigidSolve {
    #[inline(always)]
    fn new(a: &Inertia) -> Option<Self> {
        if !(a.m > 0.0) {
            return None;
        }
        let inv_m = 1.0 / a.m;
        let c = a.h * inv_m;
        // I_c = ibar + m [c]x[c]x = ibar - (h . c) 1 + h c^T (symmetric: h = m c).
        let hc = a.h.dot(&c);
        let i = &a.ibar;
        let i_c = Sym3 {
            xx: i[(0, 0)] - hc + a.h.x * c.x,
            yy: i[(1, 1)] - hc + a.h.y * c.y,
            zz: i[(2, 2)] - hc + a.h.z * c.z,
            xy: i[(0, 1)] + a.h.x * c.y,
            xz: i[(0, 2)] + a.h.x * c.z,
            yz: i[(1, 2)] + a.h.y * c.z,
        };
        let (ic_adj, ic_inv_det) = i_c.adjugate_positive_definite()?;
        Some(Self {
            com: c,
            inv_m,
            ic_adj,
            ic_inv_det,
        })
    }

    /// `u = n - c x f`: a wrench's moment about the centre of mass.
    #[inline(always)]
    fn moment_about_com(&self, f: &Vec3, n: &Vec3) -> Vec3 {
        n - self.com.cross(f)
    }

    /// `b^T A^-1 b'` for `b = (f, n)` and `b' = (f', n')` in the symmetric form,
    /// `(f . f') / m + (u . adj(I_c) u') / det(I_c)`, from `u = n - c x f` and
    /// `v' = adj(I_c) u'` (or `adj(I_c) u` and `u'`: the adjugate is symmetric).
    #[inline(always)]
    fn product(&self, f: &Vec3, u: &Vec3, f_: &Vec3, v_: &Vec3) -> f64 {
        f.dot(f_) * self.inv_m + u.dot(v_) * self.ic_inv_det
    }

    /// `a = f/m + c x domega`.
    #[inline(always)]
    fn linear(&self, f: &Vec3, domega: &Vec3) -> Vec3 {
        f * self.inv_m + self.com.cross(domega)
    }
}

impl Crba {
    /// `M_u x = r` by the Schur complement of the 2x2 joint block; `None` unless `M_u` is
    /// positive definite. `r` and `x` in `u` order (lin, ang, joint 1, joint 2).
    ///
    /// The products `b^T A^-1 b'` of the Schur complement and its right-hand side are taken in
    /// their symmetric form (with `A^-1` as [`RigidSolve`] has it, for `b = (f, n)`:
    /// `b^T A^-1 b' = (f . f') / m + (u . adj(I_c) u') / det(I_c)`, `u = n - c x f`), which
    /// needs no solved linear part, and with the division by `det(I_c)` last: they wait for
    /// fewer results.
    #[inline(always)]
    fn solve(&self, r: &[f64; 8]) -> Option<[f64; 8]> {
        let a = RigidSolve::new(&self.ic0)?;
        let r_lin = Vec3::new(r[0], r[1], r[2]);
        let r_ang = Vec3::new(r[3], r[4], r[5]);
        let (f1, f2) = (&self.b1.lin, &self.b2.lin);
        // u = n - c x f and adj(I_c) u, for the two joint columns and r.
        let u1 = a.moment_about_com(f1, &self.b1.ang);
        let u2 = a.moment_about_com(f2, &self.b2.ang);
        let (v1, v2) = (a.ic_adj.mul(&u1), a.ic_adj.mul(&u2));
        // S = D - B^T A^-1 B.
        let s11 = self.d11 - a.product(f1, &u1, f1, &v1);
        let s12 = self.d12 - a.product(f1, &u1, f2, &v2);
        let s22 = self.d22 - a.product(f2, &u2, f2, &v2);
        let det = s11 * s22 - s12 * s12;
        if !(s11 > 0.0 && det > 0.0 && det.is_finite()) {
            return None;
        }
        // y = S^-1 (r_joints - B^T A^-1 r).
        let u_r = a.moment_about_com(&r_lin, &r_ang);
        let g1 = r[6] - a.product(f1, &v1, &r_lin, &u_r);
        let g2 = r[7] - a.product(f2, &v2, &r_lin, &u_r);
        let inv_det = 1.0 / det;
        let j1 = (s22 * g1 - s12 * g2) * inv_det;
        let j2 = (s11 * g2 - s12 * g1) * inv_det;
        // x = A^-1 r - (A^-1 B) y, with A^-1's angular parts I_c^-1 u = adj(I_c) u / det(I_c).
        let k = a.ic_inv_det;
        let (w_r, w1, w2) = (a.ic_adj.mul(&u_r) * k, v1 * k, v2 * k);
        let lin = a.linear(&r_lin, &w_r) - a.linear(f1, &w1) * j1 - a.linear(f2, &w2) * j2;
        let ang = w_r - w1 * j1 - w2 * j2;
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

fn rod_along(m: f64, axis: Vec3, length: f64) -> Inertia {
    // Uniform slender rod from the origin along `axis`: centre at half length, inertia
    // m L^2 / 12 about the two axes perpendicular to it through the centre, zero along it.
    let com = axis * (length / 2.0);
    let i_perp = m * length * length / 12.0;
    let i_c = (Mat3::identity() - axis * axis.transpose()) * i_perp;
    Inertia::from_com(m, &com, &i_c)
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
        let base_inertia = quad + link0;
        Self {
            geometry: ArmGeometry::from(a),
            base_inertia,
            base_body: BaseBody::new(&base_inertia),
            link1_inertia: rod_along(a.link1_mass_kg, Vec3::x(), a.link1_length_m),
            link2_inertia: rod_along(a.link2_mass_kg, Vec3::x(), a.link2_length_m),
            link1_rod: Rod::uniform(a.link1_mass_kg, a.link1_length_m),
            link2_rod: Rod::uniform(a.link2_mass_kg, a.link2_length_m),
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
        self.forward_dynamics_trig(
            q,
            dq,
            &AngleTrig::of(q),
            body_wrench,
            joint_torques_nm,
            payload_kg,
        )
    }

    /// [`Multibody::forward_dynamics_with_motion`] with the sines and cosines of `q`'s angles
    /// given (a plant step computes them near the step's start: [`AngleTrigNear`]). Always
    /// inlined on x86-64 (into the plant step's AVX2 build).
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    pub fn forward_dynamics_trig(
        &self,
        q: &Q,
        dq: &Q,
        trig: &AngleTrig,
        body_wrench: impl BodyWrench,
        joint_torques_nm: [f64; 2],
        payload_kg: f64,
    ) -> Result<Q, DynamicsError> {
        let euler = &trig.euler;
        if euler.ct.abs() < EULER_SINGULARITY_COS {
            return Err(DynamicsError::EulerSingularity {
                theta_rad: q[idx::THETA],
            });
        }
        let r = euler.world_from_body();
        let deta = Vec3::new(dq[idx::PHI], dq[idx::THETA], dq[idx::PSI]);
        let v0 = Motion {
            ang: euler.body_rate(&deta),
            lin: r.tr_mul(&Vec3::new(dq[idx::X], dq[idx::Y], dq[idx::Z])),
        };
        let du = self
            .solve_body(
                &r,
                trig.joints,
                &v0,
                [dq[idx::THETA1], dq[idx::THETA2]],
                body_wrench,
                joint_torques_nm,
                payload_kg,
            )
            .ok_or(DynamicsError::NotPositiveDefinite)?;
        let dv = Vec3::new(du[0], du[1], du[2]);
        let domega = Vec3::new(du[3], du[4], du[5]);
        let dd_pos = r * (dv + v0.ang.cross(&v0.lin));
        let dd_eta = euler.euler_acceleration(&deta, &domega);
        Ok([
            dd_pos.x, dd_pos.y, dd_pos.z, dd_eta.x, dd_eta.y, dd_eta.z, du[6], du[7],
        ])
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
        let v0 = Motion {
            ang: Vec3::new(u[3], u[4], u[5]),
            lin: Vec3::new(u[0], u[1], u[2]),
        };
        self.solve_body(
            world_from_body,
            theta.map(math::sin_cos),
            &v0,
            [u[6], u[7]],
            body_wrench,
            joint_torques_nm,
            payload_kg,
        )
        .ok_or(DynamicsError::NotPositiveDefinite)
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
        let placement = self.placement([q[idx::THETA1], q[idx::THETA2]], payload_kg);
        let s = Self::velocity_map(q);
        s.transpose() * self.crba_body(&placement).assemble() * s
    }

    /// The joints' rows of the generalized mass matrix `M(q)` (rows theta1 and theta2; `M` is
    /// symmetric, so also its columns), the same numbers as [`Multibody::mass_matrix`]'s rows
    /// without the rest of it. With `M = S^T M_u S`, `S = blockdiag(R^T, Jv, I_2)`, a joint's
    /// row of `M_u` is its column `b_j` (as a force on the body) and its row of `D`, so row `j`
    /// of `M` is `(R b_j.lin, Jv^T b_j.ang, d_j1, d_j2)`. The controllers' joint scaling takes
    /// it at every control step.
    pub fn mass_matrix_joint_rows(&self, trig: &AngleTrig, payload_kg: f64) -> [[f64; 8]; 2] {
        let crba = self.crba_body(&self.placement_trig(trig.joints, payload_kg));
        Self::joint_rows_of(&crba, &trig.euler)
    }

    /// Rows `j` of `M = S^T M_u S` from the blocks: `(R b_j.lin, Jv^T b_j.ang, d_j1, d_j2)`,
    /// each entry summed in the order the full product sums it (the same bits).
    fn joint_rows_of(crba: &Crba, euler: &EulerTrig) -> [[f64; 8]; 2] {
        let r = euler.world_from_body();
        let jv = euler.jv();
        let row = |b: &Force, d: [f64; 2]| {
            let lin: [f64; 3] = std::array::from_fn(|k| {
                r[(k, 0)] * b.lin.x + r[(k, 1)] * b.lin.y + r[(k, 2)] * b.lin.z
            });
            let ang: [f64; 3] = std::array::from_fn(|c| {
                b.ang.x * jv[(0, c)] + b.ang.y * jv[(1, c)] + b.ang.z * jv[(2, c)]
            });
            [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2], d[0], d[1]]
        };
        [
            row(&crba.b1, [crba.d11, crba.d12]),
            row(&crba.b2, [crba.d12, crba.d22]),
        ]
    }

    /// The joints' rows of the equations of motion `M(q) ddq + h(q, dq) = tau` (no input but
    /// gravity): `M`'s two rows ([`Multibody::mass_matrix_joint_rows`]) and `h`'s two entries
    /// (Coriolis, centrifugal, gravity), by the tree's Newton-Euler without solving anything.
    /// In the velocity coordinates `u = S dq`, `M_u du + c_u = f_u` with
    /// `du = S ddq + dS dq`; the joints' rows of `S^T` pick the joints' rows, so
    /// `h_j = b_j . (dS dq) + c_u,j` with `dS dq = (-omega x v_B, dJv deta, 0)` and `c_u`'s
    /// gravity part `b_j.lin . R^T (0, 0, g)`. Defined at the Euler singularity too (no
    /// inverse of `Jv`). The baselines' computed torque takes it at every control step.
    pub fn joint_rows(&self, dq: &Q, trig: &AngleTrig, payload_kg: f64) -> JointRows {
        let p = self.placement_trig(trig.joints, payload_kg);
        let crba = self.crba_body(&p);
        let euler = &trig.euler;
        let r = euler.world_from_body();
        let deta = Vec3::new(dq[idx::PHI], dq[idx::THETA], dq[idx::PSI]);
        let v0 = Motion {
            ang: euler.body_rate(&deta),
            lin: r.tr_mul(&Vec3::new(dq[idx::X], dq[idx::Y], dq[idx::Z])),
        };
        let c = self.velocity_bias_body(&p, &v0, [dq[idx::THETA1], dq[idx::THETA2]]);
        let g = self.gravity_m_s2;
        let a_g = Vec3::new(r[(2, 0)] * g, r[(2, 1)] * g, r[(2, 2)] * g);
        let lin = a_g - v0.ang.cross(&v0.lin);
        let ang = euler.jv_dot(deta.x, deta.y) * deta;
        let h = |b: &Force, c_j: f64| b.lin.dot(&lin) + b.ang.dot(&ang) + c_j;
        JointRows {
            mass: Self::joint_rows_of(&crba, euler),
            bias: [h(&crba.b1, c[6]), h(&crba.b2, c[7])],
        }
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
    use proptest::prelude::*;

    /// The accelerations by the link-frame recursions ([`links`]), from `q` and `dq` as
    /// [`Multibody::forward_dynamics_with_motion`] takes them.
    fn reference_ddq(mb: &Multibody, q: &Q, dq: &Q, w: &Force, tau: [f64; 2], kg: f64) -> Q {
        let (trig, k) = mb.kin(q, dq, kg);
        let du = mb
            .solve_links(&k, [dq[idx::THETA1], dq[idx::THETA2]], |_, _| *w, tau)
            .expect("positive definite");
        let dv = Vec3::new(du[0], du[1], du[2]);
        let domega = Vec3::new(du[3], du[4], du[5]);
        let dd_pos = k.r * (dv + k.v0.ang.cross(&k.v0.lin));
        let deta = Vec3::new(dq[idx::PHI], dq[idx::THETA], dq[idx::PSI]);
        let dd_eta = trig.euler_acceleration(&deta, &domega);
        [
            dd_pos.x, dd_pos.y, dd_pos.z, dd_eta.x, dd_eta.y, dd_eta.z, du[6], du[7],
        ]
    }

    /// `new` equals `reference` to 1e-12 of the reference's largest entry (or of 1).
    fn assert_agree(new: &[f64], reference: &[f64], what: &str) {
        let scale = reference.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        for (i, (a, b)) in new.iter().zip(reference).enumerate() {
            assert!(
                (a - b).abs() <= 1e-12 * scale,
                "{what}[{i}]: {a:e} against the link frames' {b:e} (scale {scale:e})"
            );
        }
    }

    fn vec3(r: f64) -> impl Strategy<Value = Vec3> {
        [-r..r, -r..r, -r..r].prop_map(|[x, y, z]| Vec3::new(x, y, z))
    }

    fn wrench() -> impl Strategy<Value = Force> {
        (vec3(2.0), vec3(30.0)).prop_map(|(ang, lin)| Force { ang, lin })
    }

    /// No payload half the time, else up to 0.5 kg.
    fn payload() -> impl Strategy<Value = f64> {
        prop_oneof![Just(0.0), 0.0..0.5]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]

        #[test]
        fn the_body_frame_dynamics_equal_the_link_frame_ones_in_the_euler_chart(
            pos in vec3(5.0),
            euler in [-3.1..3.1, -1.5..1.5, -3.1..3.1f64],
            joints in [-3.1..3.1, -3.1..3.1f64],
            rates in proptest::array::uniform8(-8.0..8.0f64),
            w in wrench(),
            tau in [-1.0..1.0, -1.0..1.0f64],
            kg in payload(),
        ) {
            let mb = Multibody::new(&Params::default());
            let q = [pos.x, pos.y, pos.z, euler[0], euler[1], euler[2], joints[0], joints[1]];
            let new = mb.forward_dynamics_with_motion(&q, &rates, |_, _| w, tau, kg).unwrap();
            assert_agree(&new, &reference_ddq(&mb, &q, &rates, &w, tau, kg), "ddq");
            // The mass matrix too (built from the same blocks).
            let (_, k) = mb.kin(&q, &rates, kg);
            let body = mb.crba_body(&mb.placement(joints, kg)).assemble();
            let links = mb.crba_links(&k).assemble();
            assert_agree(body.as_slice(), links.as_slice(), "M_u");
        }

        #[test]
        fn the_body_frame_dynamics_equal_the_link_frame_ones_on_so3(
            quat in proptest::array::uniform4(-1.0..1.0f64),
            joints in [-3.1..3.1, -3.1..3.1f64],
            u in proptest::array::uniform8(-8.0..8.0f64),
            w in wrench(),
            tau in [-1.0..1.0, -1.0..1.0f64],
            kg in payload(),
        ) {
            let norm = quat.iter().map(|x| x * x).sum::<f64>();
            prop_assume!(norm > 0.01);
            let r = crate::frames::rotation_from_quat(&crate::frames::quat_normalized(&quat));
            let mb = Multibody::new(&Params::default());
            let new = mb.forward_dynamics_body(&r, joints, &u, |_, _| w, tau, kg).unwrap();
            let k = mb.kin_u(&r, joints, &u, kg);
            let reference = mb.solve_links(&k, [u[6], u[7]], |_, _| w, tau).unwrap();
            assert_agree(&new, &reference, "du");
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]

        /// The block solve (the Schur complement in its symmetric form) against a general one:
        /// nalgebra's Cholesky factorization of the assembled `M_u`, at random joint angles,
        /// payloads and right-hand sides; both agree to 1e-12 of the solution's size, and the
        /// residual `M_u x - r` is rounding.
        #[test]
        fn the_block_solve_is_the_mass_matrix_solve(
            joints in [-3.1..3.1, -3.1..3.1f64],
            r in proptest::array::uniform8(-50.0..50.0f64),
            kg in payload(),
        ) {
            let mb = Multibody::new(&Params::default());
            let crba = mb.crba_body(&mb.placement(joints, kg));
            let x = crba.solve(&r).expect("M_u is positive definite");
            let m = crba.assemble();
            let want = m.cholesky().expect("positive definite").solve(&Vec8::from(r));
            assert_agree(&x, want.as_slice(), "x");
            let residual = m * Vec8::from(x) - Vec8::from(r);
            let scale = m.abs().max() * Vec8::from(x).abs().max();
            prop_assert!(residual.abs().max() <= 1e-13 * scale.max(1.0), "residual {residual:?}");
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]

        /// The joints' rows alone are the full mass matrix's rows, number for number.
        #[test]
        fn the_joint_rows_are_the_mass_matrix_rows(
            q in prop::array::uniform8(-3.0f64..3.0),
            kg in payload(),
        ) {
            let mb = Multibody::new(&Params::default());
            let m = mb.mass_matrix(&q, kg);
            let rows = mb.mass_matrix_joint_rows(&AngleTrig::of(&q), kg);
            for (k, row) in rows.iter().enumerate() {
                for (c, x) in row.iter().enumerate() {
                    // `==`: the same number (a zero may differ in its sign only).
                    prop_assert!(*x == m[(idx::THETA1 + k, c)], "row {k}, column {c}: {x:e} against {:e}", m[(idx::THETA1 + k, c)]);
                }
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]

        /// `h`'s joints' entries by Newton-Euler without a solve equal `-M ddq0` from the
        /// forward dynamics with no input (`M ddq0 + h = 0`).
        #[test]
        fn the_joint_bias_is_minus_m_times_the_free_acceleration(
            q in prop::array::uniform8(-1.4f64..1.4),
            dq in prop::array::uniform8(-3.0f64..3.0),
            kg in payload(),
        ) {
            let mb = Multibody::new(&Params::default());
            let rows = mb.joint_rows(&dq, &AngleTrig::of(&q), kg);
            let ddq0 = mb.forward_dynamics(&q, &dq, &GeneralizedInputs::zero(), kg).unwrap();
            let m = mb.mass_matrix(&q, kg);
            let minus_m_ddq0 = -(m * Vec8::from(ddq0));
            for k in 0..2 {
                let j = idx::THETA1 + k;
                let scale = (0..8).map(|c| (m[(j, c)] * ddq0[c]).abs()).fold(1e-3, f64::max);
                prop_assert!(
                    (rows.bias[k] - minus_m_ddq0[j]).abs() <= 1e-12 * scale,
                    "h[{k}] = {:e} against -M ddq0 = {:e} (scale {scale:e})",
                    rows.bias[k],
                    minus_m_ddq0[j]
                );
                prop_assert_eq!(rows.mass[k], mb.mass_matrix_joint_rows(&AngleTrig::of(&q), kg)[k]);
            }
        }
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
