//! A push by hand (MuJoCo's `simulate` perturbation): while the user holds the vehicle (or its
//! end effector) with the mouse, a spring-damper pulls the grabbed point towards the cursor,
//! `F = k m (p_cursor - p) - c m v` with `m` the total mass (so that every vehicle answers the
//! same pull with the same acceleration), its magnitude capped. It is computed from the state
//! at every plant step (held over the step), so the pull is smooth however the frames fall.

use super::push::PushPoint;
use crate::frames::{EulerTrig, Vec3};
use crate::kinematics::idx;
use crate::plant::{Plant, PlantState};

/// Spring stiffness per kilogram, 1/s^2 (a 10 cm pull gives 1 m/s^2).
pub const STIFFNESS_PER_KG: f64 = 10.0;
/// Damping per kilogram, 1/s (about 0.3 of critical for the stiffness).
pub const DAMPING_PER_KG: f64 = 2.0;
/// The largest force the spring applies, N.
pub const MAX_FORCE_N: f64 = 30.0;

/// A held spring: where it pulls from, towards where.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SpringPush {
    /// The grabbed point: the body origin or the end effector.
    pub at: PushPoint,
    /// Where the cursor holds the spring's other end, {E}, m.
    pub anchor_world_m: [f64; 3],
}

/// The world position and velocity of a point of the vehicle, m and m/s.
pub fn point_motion(plant: &Plant, s: &PlantState, at: PushPoint) -> (Vec3, Vec3) {
    let q = &s.q;
    let p_body = Vec3::new(q[idx::X], q[idx::Y], q[idx::Z]);
    let v_body = Vec3::new(s.dq[idx::X], s.dq[idx::Y], s.dq[idx::Z]);
    match at {
        PushPoint::Body => (p_body, v_body),
        PushPoint::EndEffector => {
            let trig = EulerTrig::new(q[idx::PHI], q[idx::THETA], q[idx::PSI]);
            let r = trig.world_from_body();
            let omega_b =
                trig.body_rate(&Vec3::new(s.dq[idx::PHI], s.dq[idx::THETA], s.dq[idx::PSI]));
            let (p, d1, d2) = plant
                .multibody
                .geometry
                .ee_point_and_partials(q[idx::THETA1], q[idx::THETA2]);
            let v_rel = omega_b.cross(&p) + d1 * s.dq[idx::THETA1] + d2 * s.dq[idx::THETA2];
            (p_body + r * p, v_body + r * v_rel)
        }
    }
}

impl SpringPush {
    /// The spring's force on the grabbed point now, {E}, N.
    pub fn force_n(&self, plant: &Plant, s: &PlantState) -> [f64; 3] {
        let (p, v) = point_motion(plant, s, self.at);
        let m = plant.multibody.total_mass_kg(s.payload_kg);
        let mut f = (Vec3::from(self.anchor_world_m) - p) * (STIFFNESS_PER_KG * m)
            - v * (DAMPING_PER_KG * m);
        let n = f.norm();
        if !n.is_finite() {
            return [0.0; 3];
        }
        if n > MAX_FORCE_N {
            f *= MAX_FORCE_N / n;
        }
        [f.x, f.y, f.z]
    }
}
