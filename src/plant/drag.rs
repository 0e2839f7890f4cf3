//! Aerodynamic drag on the airspeed (docs/model.md, "Air and external forces"): with the airspeed
//! `v_rel = dp_B/dt - w` expressed in {B},
//! - body drag, quadratic per body axis: `F_body = -|v_rel| C_D (.) v_rel` (RotorPy's
//!   `multirotor.py` form),
//! - rotor drag, linear in the rotor speeds, in the rotor plane: `F_rotor = -k_d (sum W_i)
//!   (v_rel,x, v_rel,y, 0)` (RotorS' form),
//!
//! both acting at the body origin (the arm's links get none: their frontal area is a few
//! square centimetres against the body's and the rotors').

use crate::frames::Vec3;
use crate::params::AerodynamicsParams;

/// The drag model (a system: no state).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragModel {
    /// `C_D` along the body x, y, z axes, N / (m/s)^2.
    pub body_coefficients_n_s2_m2: [f64; 3],
    /// `k_d`, N / (m/s) per rad/s of rotor speed.
    pub rotor_coefficient_n_s_m: f64,
}

impl DragModel {
    /// The model of the parameters.
    pub fn new(p: &AerodynamicsParams) -> Self {
        Self {
            body_coefficients_n_s2_m2: p.body_drag_coefficients_n_s2_m2,
            rotor_coefficient_n_s_m: p.rotor_drag_coefficient_n_s_m,
        }
    }

    /// The drag force in {B}, N, at airspeed `airspeed_body_m_s` ({B}) with these rotor
    /// speeds.
    #[inline]
    pub fn force_body_n(&self, airspeed_body_m_s: &Vec3, rotor_speeds_rad_s: &[f64; 4]) -> Vec3 {
        let v = airspeed_body_m_s;
        let speed = v.norm();
        let c = &self.body_coefficients_n_s2_m2;
        let sum_w: f64 = rotor_speeds_rad_s.iter().map(|w| w.abs()).sum();
        let k = self.rotor_coefficient_n_s_m * sum_w;
        Vec3::new(
            -speed * c[0] * v.x - k * v.x,
            -speed * c[1] * v.y - k * v.y,
            -speed * c[2] * v.z,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drag_opposes_the_airspeed_and_grows_with_its_square() {
        let d = DragModel {
            body_coefficients_n_s2_m2: [0.01, 0.02, 0.03],
            rotor_coefficient_n_s_m: 1e-4,
        };
        let still = [0.0; 4];
        let f1 = d.force_body_n(&Vec3::new(2.0, 0.0, 0.0), &still);
        assert!((f1.x + 0.04).abs() < 1e-15 && f1.y == 0.0 && f1.z == 0.0);
        let f2 = d.force_body_n(&Vec3::new(4.0, 0.0, 0.0), &still);
        assert!((f2.x / f1.x - 4.0).abs() < 1e-12);
        // Rotor drag: linear in the speed and in the rotor speeds, none along z.
        let spin = [400.0; 4];
        let v = Vec3::new(0.0, 1.0, 1.0);
        let f = d.force_body_n(&v, &spin);
        let s = 2f64.sqrt();
        assert!((f.y - (-s * 0.02 - 1e-4 * 1600.0)).abs() < 1e-12);
        assert!((f.z - (-s * 0.03)).abs() < 1e-12);
        assert!(f.dot(&v) < 0.0);
    }
}
