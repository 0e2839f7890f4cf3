//! The rotors' wrench on the base (RotorS' motor model without its air terms): each rotor's
//! thrust `kf w^2` along its axis at its hub, its drag moment `-sign km w^2` about its axis
//! (ccw `+1`: a rotor spinning ccw about its axis turns the body the other way), scaled by its
//! effectiveness (a fault), and the rotors' gyroscopic moment `-omega x sum(sign I_r w axis)`.

use crate::frames::Vec3;
use crate::spatial::Force;
use crate::vehicle::Vehicle;

/// The wrench on the base at its origin in base coordinates (moment in `ang`, force in `lin`)
/// of rotors spinning at `speeds_rad_s` (magnitudes), each scaled by `effectiveness` (1: sound),
/// the base turning at `omega_base_rad_s`.
pub fn rotor_wrench(
    vehicle: &Vehicle,
    speeds_rad_s: &[f64],
    effectiveness: &[f64],
    omega_base_rad_s: &Vec3,
) -> Force {
    let mut force = Vec3::zeros();
    let mut moment = Vec3::zeros();
    let mut spin = Vec3::zeros();
    for (k, r) in vehicle.rotors.iter().enumerate() {
        let w = speeds_rad_s[k];
        let e = effectiveness[k];
        let w2 = w * w;
        let thrust = r.axis * (r.thrust_coefficient_n_s2 * w2 * e);
        force += thrust;
        moment += r.position_m.cross(&thrust);
        let sign = r.direction.sign();
        moment -= r.axis * (sign * r.moment_coefficient_n_m_s2 * w2 * e);
        spin += r.axis * (sign * r.inertia_kg_m2 * w);
    }
    moment -= omega_base_rad_s.cross(&spin);
    Force {
        ang: moment,
        lin: force,
    }
}

/// The air's force on the base at its origin in base coordinates (docs/model.md, "Any
/// vehicle"): the body's quadratic drag `-|v| C_D (.) v` on the airspeed `v` (base
/// coordinates) and each rotor's drag `-k_d w_i (v - (v . a_i) a_i)` in its plane (RotorS'
/// form), as the paper's vehicle has (`plant::drag`).
pub fn air_force(vehicle: &Vehicle, speeds_rad_s: &[f64], airspeed_base_m_s: &Vec3) -> Vec3 {
    let v = airspeed_base_m_s;
    let c = &vehicle.body_drag_n_s2_m2;
    let speed = v.norm();
    let mut f = Vec3::new(-speed * c.x * v.x, -speed * c.y * v.y, -speed * c.z * v.z);
    for (r, w) in vehicle.rotors.iter().zip(speeds_rad_s) {
        if r.rotor_drag_coefficient != 0.0 {
            let in_plane = v - r.axis * v.dot(&r.axis);
            f -= in_plane * (r.rotor_drag_coefficient * w.abs());
        }
    }
    f
}
