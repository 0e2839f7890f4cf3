//! The composite-rigid-body algorithm (Featherstone, table 6.2) on the floating tree: the mass
//! matrix `M(q)` in `v`'s coordinates (the base's linear and angular velocity, then the joints).

use super::Data;
use crate::spatial::{Force, Motion};
use crate::vehicle::Vehicle;

/// The unit motions of the base's six coordinates, in `v`'s order.
fn base_unit(k: usize) -> Motion {
    let mut m = Motion::zero();
    if k < 3 {
        m.lin[k] = 1.0;
    } else {
        m.ang[k - 3] = 1.0;
    }
    m
}

fn six(f: &Force) -> [f64; 6] {
    super::force_to_six(f)
}

/// `M(q)` into `data.mass` (row-major, whole), the kinematics already computed.
pub fn crba_after_fk(vehicle: &Vehicle, data: &mut Data) {
    let n = vehicle.bodies.len();
    let nv = data.nv;
    for i in 0..n {
        data.ic[i] = data.inertia[i];
    }
    for i in (1..n).rev() {
        let p = vehicle.bodies[i].parent;
        let up = data.x_parent[i].transpose_inertia(&data.ic[i]);
        data.ic[p] = data.ic[p] + up;
    }
    let m = &mut data.mass;
    for i in 1..n {
        let r = 6 + i - 1;
        let mut f = data.ic[i].mul_motion(&data.s[i]);
        m[r * nv + r] = data.s[i].dot(&f);
        let mut j = i;
        while j != 0 {
            f = data.x_parent[j].transpose_force(&f);
            j = vehicle.bodies[j].parent;
            if j != 0 {
                let c = 6 + j - 1;
                let v = data.s[j].dot(&f);
                m[r * nv + c] = v;
                m[c * nv + r] = v;
            }
        }
        for (c, v) in six(&f).into_iter().enumerate() {
            m[r * nv + c] = v;
            m[c * nv + r] = v;
        }
    }
    // The base block: the whole tree's composite inertia at the base.
    for c in 0..6 {
        let col = six(&data.ic[0].mul_motion(&base_unit(c)));
        for (r, v) in col.into_iter().enumerate() {
            m[r * nv + c] = v;
        }
    }
}

/// `M(q)` (row-major) for the joints at `q`, the base anywhere (`M` does not depend on the
/// base's pose in these coordinates).
pub fn mass_matrix(vehicle: &Vehicle, data: &mut Data, q: &[f64]) -> Vec<f64> {
    super::forward_kinematics(vehicle, data, &crate::frames::Pose::identity(), q);
    crba_after_fk(vehicle, data);
    data.mass.clone()
}
