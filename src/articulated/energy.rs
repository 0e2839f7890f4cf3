//! The vehicle's energy and momentum, the checks of the dynamics' conservation laws.

use super::Data;
use crate::frames::Vec3;
use crate::spatial::{Force, Xform};
use crate::vehicle::Vehicle;

/// Energy and momentum at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accounts {
    /// `1/2 v^T M v`, J.
    pub kinetic_j: f64,
    /// `sum m_i g z_i` of the bodies' centres of mass, J.
    pub potential_j: f64,
    /// The linear momentum in world coordinates, kg m/s.
    pub linear_momentum: Vec3,
    /// The angular momentum about the world origin in world coordinates, kg m^2/s.
    pub angular_momentum: Vec3,
    /// The centre of mass in the world, m.
    pub com_m: Vec3,
}

impl Accounts {
    /// Kinetic plus potential, J.
    pub fn total_j(&self) -> f64 {
        self.kinetic_j + self.potential_j
    }
}

/// The accounts after a Newton-Euler pass set each body's velocity (`data.v`, e.g. by
/// [`super::forward_dynamics`] or [`super::rnea::rnea`]) and the kinematics its pose.
pub fn accounts_after_rnea(vehicle: &Vehicle, data: &Data) -> Accounts {
    debug_assert_eq!(data.inertia.len(), vehicle.bodies.len());
    let mut kinetic_j = 0.0;
    let mut potential_j = 0.0;
    let mut momentum = Force::zero();
    let mut first_moment = Vec3::zeros();
    let mut mass = 0.0;
    for (i, inertia) in data.inertia.iter().enumerate() {
        let v = &data.v[i];
        let h = inertia.mul_motion(v);
        kinetic_j += 0.5 * v.dot(&h);
        let pose = &data.world_from_body[i];
        let com_world = pose.rotation * inertia.h + pose.translation * inertia.m;
        potential_j += vehicle.gravity_m_s2 * com_world.z;
        first_moment += com_world;
        mass += inertia.m;
        let x = Xform::from_parent_pose(&pose.rotation, &pose.translation);
        momentum = momentum + x.transpose_force(&h);
    }
    Accounts {
        kinetic_j,
        potential_j,
        linear_momentum: momentum.lin,
        angular_momentum: momentum.ang,
        com_m: first_moment / mass,
    }
}
