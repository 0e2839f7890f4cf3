//! The rigid-body algorithms over any [`Vehicle`], as free functions over the vehicle (the
//! model, never changed) and a [`Data`] workspace (every value they compute, allocated once):
//! forward kinematics ([`forward_kinematics`]), Newton-Euler inverse dynamics ([`rnea`]), the
//! composite-rigid-body mass matrix ([`crba`]), forward dynamics by CRBA and a Cholesky solve
//! ([`forward`]), energy and momentum ([`energy`]), the rotors' wrench ([`rotors`]) and the
//! floating state with its RK4 step ([`state`]).
//!
//! Conventions are Pinocchio's free flyer (`docs/model.md`, "Any vehicle"): the velocity is
//! `v = [v_base, omega_base, dq]`, the base origin's linear velocity and the base's angular
//! velocity both in base coordinates, then the joints' rates in the vehicle's joint order; the
//! acceleration is `dv/dt` of those coordinates (the spatial acceleration); the generalized
//! force's base part is the wrench on the base (force, then moment about its origin) in base
//! coordinates. Spatial algebra as Featherstone's ("Rigid Body Dynamics Algorithms", ch. 2),
//! `crate::spatial`'s types.

pub mod crba;
pub mod energy;
pub mod forward;
pub mod open_loop;
pub mod rnea;
pub mod rotors;
pub mod state;

use crate::frames::{Mat3, Pose, Vec3};
use crate::spatial::{Force, Inertia, Motion, Xform};
use crate::vehicle::{Body, Vehicle};

pub use forward::{check_mass_matrix, forward_dynamics};

/// Every value the algorithms compute for one vehicle, sized once.
#[derive(Clone, Debug)]
pub struct Data {
    /// `nv`: 6 + the joints.
    pub nv: usize,
    /// Each body's `child_X_parent` (body 0's unused).
    pub x_parent: Vec<Xform>,
    /// Each body's pose in the world.
    pub world_from_body: Vec<Pose>,
    /// Each body's joint motion subspace (a unit motion in its frame).
    pub s: Vec<Motion>,
    /// Each body's spatial velocity in its frame.
    pub v: Vec<Motion>,
    /// Each body's spatial acceleration in its frame.
    pub a: Vec<Motion>,
    /// Each body's force (the Newton-Euler pass).
    pub f: Vec<Force>,
    /// Each body's composite inertia (the CRBA).
    pub ic: Vec<Inertia>,
    /// Each body's inertia as the algorithms use it: the vehicle's, and the payload's point
    /// mass on the end effector's body ([`Data::set_payload`]).
    pub inertia: Vec<Inertia>,
    /// The payload in the gripper, kg.
    pub payload_kg: f64,
    /// The mass matrix, row-major `nv x nv`.
    pub mass: Vec<f64>,
    /// The bias `h(q, v)` (Coriolis, centrifugal, gravity), `nv`.
    pub bias: Vec<f64>,
    /// The generalized acceleration, `nv`.
    pub acc: Vec<f64>,
    /// The Cholesky factor's scratch, `nv x nv`.
    pub chol: Vec<f64>,
    /// While a step runs, each joint's sine and cosine near the step's start (its RK4 stages'
    /// angles are within a step's motion of it: [`crate::math::SinCosNear`]); `None` outside a
    /// step, where [`forward_kinematics`] takes them from `math::sin_cos`.
    pub near: Option<Vec<crate::math::SinCosNear>>,
    near_spare: Vec<crate::math::SinCosNear>,
    /// Zeros, one per joint (the bias's zero acceleration).
    pub zeros: Vec<f64>,
    /// The RK4 step's scratch ([`state::step`]).
    pub step: state::StepScratch,
}

impl Data {
    /// A workspace for `vehicle`.
    pub fn new(vehicle: &Vehicle) -> Self {
        let n = vehicle.bodies.len();
        let nv = vehicle.nv();
        let s = vehicle
            .bodies
            .iter()
            .enumerate()
            .map(|(i, b)| if i == 0 { Motion::zero() } else { subspace(b) })
            .collect();
        Self {
            nv,
            x_parent: vec![Xform::from_parent_pose(&Mat3::identity(), &Vec3::zeros()); n],
            world_from_body: vec![Pose::identity(); n],
            s,
            v: vec![Motion::zero(); n],
            a: vec![Motion::zero(); n],
            f: vec![Force::zero(); n],
            ic: vec![Inertia::zero(); n],
            inertia: vehicle.bodies.iter().map(|b| b.inertia).collect(),
            payload_kg: 0.0,
            mass: vec![0.0; nv * nv],
            bias: vec![0.0; nv],
            acc: vec![0.0; nv],
            chol: vec![0.0; nv * nv],
            near: None,
            near_spare: Vec::with_capacity(vehicle.joint_count()),
            zeros: vec![0.0; vehicle.joint_count()],
            step: state::StepScratch::new(vehicle),
        }
    }

    /// A payload of `mass_kg` held at the end effector (a point mass there; 0: none), for the
    /// algorithms that follow.
    pub fn set_payload(&mut self, vehicle: &Vehicle, mass_kg: f64) {
        if mass_kg == self.payload_kg {
            return;
        }
        let ee = &vehicle.end_effector;
        let base = vehicle.bodies[ee.body].inertia;
        self.inertia[ee.body] = if mass_kg > 0.0 {
            base + Inertia::point(mass_kg, &ee.body_from_ee.translation)
        } else {
            base
        };
        self.payload_kg = mass_kg;
    }

    /// The buffer for [`Data::near`] (empty, allocated once).
    pub fn take_near_buffer(&mut self) -> Vec<crate::math::SinCosNear> {
        let mut b = self
            .near
            .take()
            .unwrap_or_else(|| std::mem::take(&mut self.near_spare));
        b.clear();
        b
    }

    /// Back to `math::sin_cos` for the joints' sines and cosines (the end of a step), the
    /// buffer kept.
    pub fn near_off(&mut self) {
        if let Some(mut near) = self.near.take() {
            near.clear();
            self.near_spare = near;
        }
    }

    /// `M[r][c]`.
    pub fn mass_at(&self, r: usize, c: usize) -> f64 {
        self.mass[r * self.nv + c]
    }
}

/// A joint's motion subspace in its body's frame ([`Body::motion_subspace`]).
pub fn subspace(b: &Body) -> Motion {
    b.motion_subspace()
}

/// A body's pose in its parent at joint position `q` ([`Body::parent_from_body`]).
pub fn parent_from_body(b: &Body, q: f64) -> Pose {
    b.parent_from_body(q)
}

/// Forward kinematics: every body's `child_X_parent` and pose in the world, for the base at
/// `world_from_base` and the joints at `q` (one number per joint, in the vehicle's order).
pub fn forward_kinematics(vehicle: &Vehicle, data: &mut Data, world_from_base: &Pose, q: &[f64]) {
    joint_transforms(vehicle, data, world_from_base, q, true);
}

/// Each body's `child_X_parent` (and its pose in the world when `world_poses`; the base's
/// always): what the dynamics needs is the transforms and the base's attitude.
fn joint_transforms(
    vehicle: &Vehicle,
    data: &mut Data,
    world_from_base: &Pose,
    q: &[f64],
    world_poses: bool,
) {
    debug_assert_eq!(q.len(), vehicle.joint_count());
    data.world_from_body[0] = *world_from_base;
    for (i, b) in vehicle.bodies.iter().enumerate().skip(1) {
        let qi = q[i - 1];
        let pb = match &data.near {
            Some(near) => b.parent_from_body_trig(qi, || near[i - 1].at(qi)),
            None => b.parent_from_body(qi),
        };
        data.x_parent[i] = Xform::from_parent_pose(&pb.rotation, &pb.translation);
        if world_poses {
            data.world_from_body[i] = data.world_from_body[b.parent].compose(&pb);
        }
    }
}

/// The joints' transforms and the base's pose only (the dynamics' kinematics; the other
/// bodies' world poses are left as they were).
pub fn dynamics_kinematics(vehicle: &Vehicle, data: &mut Data, world_from_base: &Pose, q: &[f64]) {
    joint_transforms(vehicle, data, world_from_base, q, false);
}

/// The pose of a point fixed on a body (`body_from_point`) in the world, after
/// [`forward_kinematics`].
pub fn world_from_point(data: &Data, body: usize, body_from_point: &Pose) -> Pose {
    data.world_from_body[body].compose(body_from_point)
}

/// A motion's six numbers in `v`'s order: linear, then angular.
pub fn motion_to_six(m: &Motion) -> [f64; 6] {
    [m.lin.x, m.lin.y, m.lin.z, m.ang.x, m.ang.y, m.ang.z]
}

/// A motion from six numbers in `v`'s order.
pub fn motion_from_six(v: &[f64]) -> Motion {
    Motion {
        lin: Vec3::new(v[0], v[1], v[2]),
        ang: Vec3::new(v[3], v[4], v[5]),
    }
}

/// A force's six numbers in the generalized force's order: force, then moment.
pub fn force_to_six(f: &Force) -> [f64; 6] {
    [f.lin.x, f.lin.y, f.lin.z, f.ang.x, f.ang.y, f.ang.z]
}
