//! The tree's mass matrix and bias forces with every spatial quantity in the body's
//! coordinates {B}, at the body origin (the hot path of the forward dynamics).
//!
//! The recursions of [`super::links`] carry each quantity from link frame to link frame. This
//! tree is small and fixed (a floating base, joint 1 along the body's x axis, joint 2 across
//! link 1), so here each link's placement in {B} is written out from the joint angles
//! (`docs/model.md`, "Dynamics"), and the links' inertias are built in {B} directly from their
//! moments along their own axes ([`Rod`]): no link frame, no rotation of an inertia, and the
//! joints' motion subspaces in {B} have three non-zero entries each.
//!
//! In {B}, at a state with joint angles `theta` and `u = (v_B, omega_B, dtheta)`:
//!
//! - joint 1 turns about `z1 = e_x` through `p1 = (0, 0, -l0)`: `S1 = (e_x; p1 x e_x) =
//!   (e_x; (0, -l0, 0))`;
//! - link 1 points along `d1 = (0, -c1, -s1)`, joint 2 sits at `p2 = p1 + l1 d1` and turns
//!   about `z2 = (0, -s1, c1)`: `S2 = (z2; p2 x z2) = (z2; (-(l1 + l0 s1), 0, 0))`;
//! - link 2 (and the payload at its tip) points along `d2 = s2 e_x + c2 d1`.
//!
//! The mass matrix's blocks are the composite-rigid-body algorithm's (Featherstone, "Rigid Body
//! Dynamics Algorithms", section 6.2, written in one frame). The velocity-product forces are
//! Newton-Euler on the rods' points ([`Multibody::velocity_bias_body`]) and gravity comes off the
//! body's acceleration after the solve. The equations are those of [`super::links`] expressed
//! in other coordinates: the two agree to rounding
//! (`tests::the_body_frame_dynamics_equal_the_link_frame_ones_in_the_euler_chart`, `_on_so3`).

use super::{Crba, Multibody};
use crate::frames::{Mat3, Vec3};
use crate::math;
use crate::spatial::{Force, Inertia, Motion};

/// A straight link by its moments along its own axis, from its start point: the mass `m`,
/// the first moment `mu = integral of s dm` and the second moment `j = integral of s^2 dm`
/// (`s` the distance along the axis). A uniform rod, or one with a point mass at its tip; no
/// inertia about its own axis (the model's links are slender rods).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Rod {
    /// Mass, kg.
    pub m: f64,
    /// First moment about the start point along the axis, kg m.
    pub mu: f64,
    /// Second moment about the start point along the axis, kg m^2.
    pub j: f64,
}

impl Rod {
    /// A uniform rod of `mass_kg` and `length_m`.
    pub fn uniform(mass_kg: f64, length_m: f64) -> Self {
        Self {
            m: mass_kg,
            mu: mass_kg * length_m / 2.0,
            j: mass_kg * length_m * length_m / 3.0,
        }
    }

    /// This rod with a point mass of `tip_kg` at `length_m` along it.
    #[inline(always)]
    pub fn with_tip_mass(self, tip_kg: f64, length_m: f64) -> Self {
        if tip_kg > 0.0 {
            Self {
                m: self.m + tip_kg,
                mu: self.mu + tip_kg * length_m,
                j: self.j + tip_kg * length_m * length_m,
            }
        } else {
            self
        }
    }

    /// The rigid-body inertia about the origin of the coordinates in which the rod starts at
    /// `start` and points along the unit vector `axis`. With `x = start + s axis`:
    /// `h = integral of x dm = m start + mu axis` and
    /// `ibar = integral of [x]x^T [x]x dm = (start . h + axis . w) 1 - (start h^T + axis w^T)`,
    /// `w = mu start + j axis` (the bracket is symmetric; its upper half is mirrored).
    #[inline(always)]
    pub fn inertia(&self, start: &Vec3, axis: &Vec3) -> Inertia {
        let h = start * self.m + axis * self.mu;
        let w = start * self.mu + axis * self.j;
        let trace = start.dot(&h) + axis.dot(&w);
        let e = |a: usize, b: usize| start[a] * h[b] + axis[a] * w[b];
        let (xy, xz, yz) = (-e(0, 1), -e(0, 2), -e(1, 2));
        Inertia {
            m: self.m,
            h,
            ibar: Mat3::new(
                trace - e(0, 0),
                xy,
                xz,
                xy,
                trace - e(1, 1),
                yz,
                xz,
                yz,
                trace - e(2, 2),
            ),
        }
    }
}

impl Rod {
    /// [`Rod::inertia`] for a rod starting on the z axis at `(0, 0, start_z)` and pointing
    /// along `(0, axis_y, axis_z)` (link 1: in the body's y-z plane), its zeros left out.
    #[inline(always)]
    pub fn inertia_in_yz_plane(&self, start_z: f64, axis_y: f64, axis_z: f64) -> Inertia {
        let h = Vec3::new(0.0, self.mu * axis_y, self.m * start_z + self.mu * axis_z);
        let (wy, wz) = (self.j * axis_y, self.mu * start_z + self.j * axis_z);
        let e_zz = start_z * h.z + axis_z * wz;
        let trace = axis_y * wy + e_zz;
        let yz = -(axis_y * wz);
        Inertia {
            m: self.m,
            h,
            ibar: Mat3::new(
                trace,
                0.0,
                0.0,
                0.0,
                trace - axis_y * wy,
                yz,
                0.0,
                yz,
                trace - e_zz,
            ),
        }
    }
}

/// Joint 1's motion subspace in {B}: `S1 = (e_x; (0, -l0, 0))` (its zeros left out).
#[derive(Clone, Copy, Debug)]
pub(super) struct Joint1 {
    /// The joint's distance below the body origin, m.
    pub l0: f64,
}

impl Joint1 {
    /// `S1 . f`.
    #[inline(always)]
    pub fn dot(&self, f: &Force) -> f64 {
        f.ang.x - self.l0 * f.lin.y
    }

    /// `I S1` = `((Ixx + l0 h_z, Iyx, Izx - l0 h_x); (0, -l0 m - h_z, h_y))`.
    #[inline(always)]
    pub fn column(&self, i: &Inertia) -> Force {
        let (b, h) = (&i.ibar, &i.h);
        Force {
            ang: Vec3::new(
                b[(0, 0)] + self.l0 * h.z,
                b[(1, 0)],
                b[(2, 0)] - self.l0 * h.x,
            ),
            lin: Vec3::new(0.0, -(self.l0 * i.m) - h.z, h.y),
        }
    }
}

/// Joint 2's motion subspace in {B}: `S2 = ((0, zy, zz); (sigma, 0, 0))`, the axis
/// `z2 = (0, -s1, c1)` and `sigma = -(l1 + l0 s1)`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Joint2 {
    zy: f64,
    zz: f64,
    sigma: f64,
}

impl Joint2 {
    /// The axis `z2 = (0, zy, zz)` in {B}.
    #[inline(always)]
    pub fn axis(&self) -> Vec3 {
        Vec3::new(0.0, self.zy, self.zz)
    }

    /// `S2 . f`.
    #[inline(always)]
    pub fn dot(&self, f: &Force) -> f64 {
        self.zy * f.ang.y + self.zz * f.ang.z + self.sigma * f.lin.x
    }

    /// `I S2` = `(ibar z2 + h x (sigma, 0, 0); m (sigma, 0, 0) - h x z2)`.
    #[inline(always)]
    pub fn column(&self, i: &Inertia) -> Force {
        let (b, h) = (&i.ibar, &i.h);
        let (zy, zz, sigma) = (self.zy, self.zz, self.sigma);
        Force {
            ang: Vec3::new(
                b[(0, 1)] * zy + b[(0, 2)] * zz,
                b[(1, 1)] * zy + b[(1, 2)] * zz + h.z * sigma,
                b[(2, 1)] * zy + b[(2, 2)] * zz - h.y * sigma,
            ),
            lin: Vec3::new(i.m * sigma - (h.y * zz - h.z * zy), h.x * zz, -(h.x * zy)),
        }
    }
}

/// Where the links are in {B} at one pair of joint angles.
#[derive(Clone, Copy, Debug)]
pub(super) struct Placement {
    /// Joint 1's motion subspace.
    pub s1: Joint1,
    /// Joint 2's motion subspace.
    pub s2: Joint2,
    /// Link 1's inertia (about the body origin).
    pub i1: Inertia,
    /// Link 2's with the payload.
    pub i2: Inertia,
    /// Link 1's axis `d1 = (0, -c1, -s1)`.
    pub d1: Vec3,
    /// Link 2's axis `d2 = s2 e_x + c2 d1`.
    pub d2: Vec3,
    /// Link 1 as a rod.
    pub rod1: Rod,
    /// Link 2 with the payload at its tip.
    pub rod2: Rod,
}

/// `a x b` for `b.x = 0` (the products with that zero left out).
#[inline(always)]
fn cross_x0(a: &Vec3, b: &Vec3) -> Vec3 {
    Vec3::new(a.y * b.z - a.z * b.y, -(a.x * b.z), a.x * b.y)
}

/// `a x b` for `a.x = 0`.
#[inline(always)]
fn x0_cross(a: &Vec3, b: &Vec3) -> Vec3 {
    Vec3::new(a.y * b.z - a.z * b.y, a.z * b.x, -(a.y * b.x))
}

/// `a x b` for `b.z = 0`.
#[inline(always)]
fn cross_z0(a: &Vec3, b: &Vec3) -> Vec3 {
    Vec3::new(-(a.z * b.y), a.z * b.x, a.x * b.y - a.y * b.x)
}

impl Multibody {
    /// The joint axes and the links' inertias in {B} at joint angles `theta`, with
    /// `payload_kg` at the gripper.
    pub(super) fn placement(&self, theta: [f64; 2], payload_kg: f64) -> Placement {
        self.placement_trig(theta.map(math::sin_cos), payload_kg)
    }

    /// [`Multibody::placement`] from the joint angles' `(sin, cos)`.
    #[inline(always)]
    pub(super) fn placement_trig(&self, joints: [(f64, f64); 2], payload_kg: f64) -> Placement {
        let (l0, l1, l2) = (self.geometry.l0_m, self.geometry.l1_m, self.geometry.l2_m);
        let [(s1, c1), (s2, c2)] = joints;
        let p2 = Vec3::new(0.0, -l1 * c1, -l0 - l1 * s1);
        let d2 = Vec3::new(s2, -c1 * c2, -s1 * c2);
        let rod2 = self.link2_rod.with_tip_mass(payload_kg, l2);
        Placement {
            s1: Joint1 { l0 },
            s2: Joint2 {
                zy: -s1,
                zz: c1,
                sigma: -(l1 + l0 * s1),
            },
            i1: self.link1_rod.inertia_in_yz_plane(-l0, -c1, -s1),
            i2: rod2.inertia(&p2, &d2),
            d1: Vec3::new(0.0, -c1, -s1),
            d2,
            rod1: self.link1_rod,
            rod2,
        }
    }

    /// The composite-rigid-body algorithm in {B}: `M_u` in block form.
    #[inline(always)]
    pub(super) fn crba_body(&self, p: &Placement) -> Crba {
        let ic1 = p.i1 + p.i2;
        let ic0 = self.base_inertia + ic1;
        let b1 = p.s1.column(&ic1);
        let b2 = p.s2.column(&p.i2);
        Crba {
            ic0,
            b1,
            b2,
            d11: p.s1.dot(&b1),
            d12: p.s1.dot(&b2),
            d22: p.s2.dot(&b2),
        }
    }

    /// The velocity-product part of `C_u` (Coriolis and centrifugal, no gravity) in {B}:
    /// Newton-Euler on the rods' points, with every acceleration zero but those the velocities
    /// make. `v0` is the body's spatial velocity in {B}.
    ///
    /// A point `x` of the base moves with `a_O + omega x (omega x x)`, `a_O = omega x v` the
    /// body origin's acceleration. A rod's points `p + s d` move with `a_p + s k`, `a_p` its
    /// start's acceleration and `k` the second derivative of its axis `d` (`k = alpha x d +
    /// w x (w x d)` for a rod turning at `w` with angular acceleration `alpha`). Its inertial
    /// force is `F = m a_p + mu k` and its moment about its start `L = d x (mu a_p + j k)`.
    /// The base's: `F0 = m0 a_O + omega x (omega x h0)` and
    /// `N0 = h0 x a_O + omega x (ibar0 omega)`. Summed into the body's rows (the moments about
    /// the body origin), and about each joint's axis for its row.
    #[inline(always)]
    pub(super) fn velocity_bias_body(
        &self,
        p: &Placement,
        v0: &Motion,
        dtheta: [f64; 2],
    ) -> [f64; 8] {
        let (w, v) = (&v0.ang, &v0.lin);
        let b = &self.base_body;
        let (l0, l1) = (self.geometry.l0_m, self.geometry.l1_m);
        let a_o = w.cross(v);
        // The base, its centre of mass on the z axis: h0 = (0, 0, hz).
        let w_x_h0 = Vec3::new(w.y * b.hz, -(w.x * b.hz), 0.0);
        let f0 = a_o * b.m + cross_z0(w, &w_x_h0);
        let i0_w = Vec3::new(b.ixx * w.x, b.iyy * w.y, b.izz * w.z);
        let n0 = Vec3::new(-(b.hz * a_o.y), b.hz * a_o.x, 0.0) + w.cross(&i0_w);
        // Joint 1 at p1 = (0, 0, -l0), fixed in the base: omega x p1 = l0 (-w_y, w_x, 0).
        let w_x_p1 = Vec3::new(-(l0 * w.y), l0 * w.x, 0.0);
        let a_p1 = a_o + cross_z0(w, &w_x_p1);
        // Link 1 turns at w1 = omega + dtheta1 e_x; alpha1 = omega x (dtheta1 e_x). Its axis
        // d1, joint 2's axis z2 and alpha1 lie in the body's y-z plane (x = 0).
        let d1 = &p.d1;
        let w1 = Vec3::new(w.x + dtheta[0], w.y, w.z);
        let alpha1 = Vec3::new(0.0, w.z * dtheta[0], -(w.y * dtheta[0]));
        // alpha1 x d1 is along x (both in the y-z plane).
        let w1_w1_d1 = w1.cross(&cross_x0(&w1, d1));
        let k1 = Vec3::new(
            (alpha1.y * d1.z - alpha1.z * d1.y) + w1_w1_d1.x,
            w1_w1_d1.y,
            w1_w1_d1.z,
        );
        let f1 = a_p1 * p.rod1.m + k1 * p.rod1.mu;
        let l1_moment = x0_cross(d1, &(a_p1 * p.rod1.mu + k1 * p.rod1.j));
        // Joint 2 at p2 = p1 + l1 d1, about z2 (turning with link 1); link 2 turns at
        // w2 = w1 + dtheta2 z2 with alpha2 = alpha1 + w1 x (dtheta2 z2).
        let a_p2 = a_p1 + k1 * l1;
        let z2 = p.s2.axis();
        let z2_rate = z2 * dtheta[1];
        let w2 = w1 + z2_rate;
        let alpha2 = alpha1 + cross_x0(&w1, &z2_rate);
        let d2 = &p.d2;
        let k2 = alpha2.cross(d2) + w2.cross(&w2.cross(d2));
        let f2 = a_p2 * p.rod2.m + k2 * p.rod2.mu;
        let l2_moment = d2.cross(&(a_p2 * p.rod2.mu + k2 * p.rod2.j));
        // The arm's moment about joint 1 (link 2's force acts at p2 = p1 + l1 d1).
        let t = l1_moment + l2_moment + x0_cross(d1, &f2) * l1;
        let f_arm = f1 + f2;
        let f = f0 + f_arm;
        // p1 x F = l0 (F_y, -F_x, 0).
        let n = n0 + Vec3::new(l0 * f_arm.y, -(l0 * f_arm.x), 0.0) + t;
        [f.x, f.y, f.z, n.x, n.y, n.z, t.x, z2.dot(&l2_moment)]
    }

    /// `M_u du = (w; tau) - C_u` in {B}: the accelerations in `u` order from the body's
    /// rotation, the joint angles' `(sin, cos)` and `v0 = (omega_B; v_B)`, `dtheta`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn solve_body(
        &self,
        world_from_body: &Mat3,
        joints: [(f64, f64); 2],
        v0: &Motion,
        dtheta: [f64; 2],
        body_wrench: impl super::BodyWrench,
        joint_torques_nm: [f64; 2],
        payload_kg: f64,
    ) -> Option<[f64; 8]> {
        let p = self.placement_trig(joints, payload_kg);
        let m = self.crba_body(&p);
        let c = self.velocity_bias_body(&p, v0, dtheta);
        let w = body_wrench.body_wrench(v0, world_from_body);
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
        let mut du = m.solve(&rhs)?;
        // Gravity is the base accelerating at -g: `C_u`'s gravity part is `M_u (a_g; 0; 0)`
        // with `a_g = R^T (0, 0, g)` (the rotation's bottom row), so it comes off the
        // body's linear acceleration after the solve.
        let r = world_from_body;
        let g = self.gravity_m_s2;
        du[0] -= r[(2, 0)] * g;
        du[1] -= r[(2, 1)] * g;
        du[2] -= r[(2, 2)] * g;
        Some(du)
    }
}
