//! Rotors (eqs. 36-42), the mixer (eq. 43) and the optional first-order motor lag.
//!
//! Plus configuration (`docs/model.md`): rotor 1 at (+d, 0, 0), 2 at (0, -d, 0), 3 at (-d, 0, 0),
//! 4 at (0, +d, 0) in {B}; rotors 1 and 3 turn so that their drag moment is -KM W^2 about z_B,
//! rotors 2 and 4 +KM W^2.

use crate::frames::Vec3;
use crate::params::{Params, RotorParams};
use crate::spatial::Force;
use nalgebra::{Matrix4, Vector4};

/// Thrust and body moments of the rotors (eqs. 38-41), before the gyroscopic term.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ThrustMoments {
    /// T, N.
    pub thrust_n: f64,
    /// (tau_a1, tau_a2, tau_a3), N m.
    pub moments_nm: [f64; 3],
}

/// Rotors at fixed speeds ([`RotorModel::held`]): thrust and moments, and the rotors' net
/// spin momentum `Ir Wbar` for the gyroscopic term.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldRotors {
    /// Thrust and moments before the gyroscopic term.
    pub thrust_moments: ThrustMoments,
    /// `Ir (W1 - W2 + W3 - W4)`, kg m^2/s.
    pub spin_momentum: f64,
}

impl HeldRotors {
    /// The wrench on the body in body coordinates at the body rate `omega_body_rad_s`: the
    /// thrust along z_B, the moments and the gyroscopic moment `-omega_B x (0, 0, Ir Wbar)`.
    #[inline]
    pub fn body_wrench(&self, omega_body_rad_s: &Vec3) -> Force {
        let tm = &self.thrust_moments;
        let gyro = -omega_body_rad_s.cross(&Vec3::new(0.0, 0.0, self.spin_momentum));
        Force {
            ang: Vec3::new(tm.moments_nm[0], tm.moments_nm[1], tm.moments_nm[2]) + gyro,
            lin: Vec3::new(0.0, 0.0, tm.thrust_n),
        }
    }
}

/// The rotor set: coefficients and geometry (no state).
#[derive(Clone, Debug, PartialEq)]
pub struct RotorModel {
    /// KF per rotor, N s^2.
    pub kf: [f64; 4],
    /// KM per rotor, N m s^2.
    pub km: [f64; 4],
    /// d, m.
    pub arm_length_m: f64,
    /// Ir, kg m^2.
    pub rotor_inertia_kg_m2: f64,
    /// Wmax, rad/s.
    pub max_speed_rad_s: f64,
}

impl RotorModel {
    /// The plant's rotors from parameters.
    pub fn new(params: &Params) -> Self {
        let r: &RotorParams = &params.rotors;
        Self {
            kf: r.thrust_coefficients_n_s2,
            km: r.drag_coefficients_n_m_s2,
            arm_length_m: params.quadrotor.arm_length_m,
            rotor_inertia_kg_m2: r.rotor_inertia_kg_m2,
            max_speed_rad_s: r.max_speed_rad_s,
        }
    }

    /// Eqs. (36)-(41): thrust and moments of the rotor speeds.
    #[inline]
    pub fn thrust_moments(&self, speeds_rad_s: &[f64; 4]) -> ThrustMoments {
        // Scaling by 1 is exact: the same bits as the unscaled products.
        self.thrust_moments_scaled(speeds_rad_s, &[1.0; 4])
    }

    /// [`RotorModel::thrust_moments`] with each rotor's thrust and drag moment scaled by its
    /// effectiveness (a rotor fault; 1 = healthy: the same bits as unscaled).
    #[inline]
    pub fn thrust_moments_scaled(
        &self,
        speeds_rad_s: &[f64; 4],
        effectiveness: &[f64; 4],
    ) -> ThrustMoments {
        let w2: [f64; 4] = std::array::from_fn(|i| speeds_rad_s[i] * speeds_rad_s[i]);
        let f: [f64; 4] = std::array::from_fn(|i| effectiveness[i] * (self.kf[i] * w2[i]));
        let m: [f64; 4] = std::array::from_fn(|i| effectiveness[i] * (self.km[i] * w2[i]));
        let d = self.arm_length_m;
        ThrustMoments {
            thrust_n: f[0] + f[1] + f[2] + f[3],
            moments_nm: [
                d * (f[3] - f[1]),
                d * (f[2] - f[0]),
                -m[0] + m[1] - m[2] + m[3],
            ],
        }
    }

    /// [`RotorModel::body_wrench`] with faulty rotors: thrust and drag moment scaled by the
    /// effectiveness, the gyroscopic term (the rotors' speeds) unchanged.
    #[inline]
    pub fn body_wrench_scaled(
        &self,
        speeds_rad_s: &[f64; 4],
        effectiveness: &[f64; 4],
        omega_body_rad_s: &Vec3,
    ) -> Force {
        self.held(speeds_rad_s, effectiveness)
            .body_wrench(omega_body_rad_s)
    }

    /// The rotors held at `speeds_rad_s` (with their effectiveness) over a step: their thrust
    /// and moments once, the gyroscopic term at each of the step's body rates.
    #[inline]
    pub fn held(&self, speeds_rad_s: &[f64; 4], effectiveness: &[f64; 4]) -> HeldRotors {
        let w = speeds_rad_s;
        HeldRotors {
            thrust_moments: self.thrust_moments_scaled(speeds_rad_s, effectiveness),
            spin_momentum: self.rotor_inertia_kg_m2 * (w[0] - w[1] + w[2] - w[3]),
        }
    }

    /// The wrench on the body in body coordinates: thrust along z_B, the moments of eqs.
    /// (39)-(41) and the gyroscopic moment `-omega_B x (0, 0, Ir Wbar)` with
    /// `Wbar = W1 - W2 + W3 - W4` (eq. 42; the `Ir` terms of eqs. 33-34).
    #[inline]
    pub fn body_wrench(&self, speeds_rad_s: &[f64; 4], omega_body_rad_s: &Vec3) -> Force {
        self.body_wrench_scaled(speeds_rad_s, &[1.0; 4], omega_body_rad_s)
    }

    /// `G~` of eq. (43): `[T, tau_a1, tau_a2, tau_a3] = G~ [W1^2, W2^2, W3^2, W4^2]`.
    pub fn g_tilde(&self) -> Matrix4<f64> {
        let (kf, km, d) = (&self.kf, &self.km, self.arm_length_m);
        Matrix4::new(
            kf[0],
            kf[1],
            kf[2],
            kf[3], //
            0.0,
            -d * kf[1],
            0.0,
            d * kf[3], //
            -d * kf[0],
            0.0,
            d * kf[2],
            0.0, //
            -km[0],
            km[1],
            -km[2],
            km[3],
        )
    }
}

/// What the mixer produced.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MixerOutput {
    /// Commanded rotor speeds, rad/s, each in [0, Wmax].
    pub speeds_rad_s: [f64; 4],
    /// Rotors whose W^2 was clamped (to 0 or to Wmax^2).
    pub saturated: [bool; 4],
}

impl MixerOutput {
    /// Whether any rotor saturated.
    pub fn any_saturated(&self) -> bool {
        self.saturated.iter().any(|&s| s)
    }
}

/// The control mixer: the inverse of `G~` (eq. 43), built once from a rotor model (which may
/// differ from the plant's: identified coefficients).
#[derive(Clone, Debug, PartialEq)]
pub struct Mixer {
    /// `G~^-1`.
    pub g_tilde_inverse: Matrix4<f64>,
    /// Wmax^2.
    max_speed_sq: f64,
}

impl Mixer {
    /// The mixer of a rotor model. `None` if `G~` is singular (it never is for positive
    /// coefficients and arm length).
    pub fn new(model: &RotorModel) -> Option<Self> {
        Some(Self {
            g_tilde_inverse: model.g_tilde().try_inverse()?,
            max_speed_sq: model.max_speed_rad_s * model.max_speed_rad_s,
        })
    }

    /// Rotor speeds for a thrust and three moments, with each W^2 clamped to [0, Wmax^2].
    /// A non-finite demand gives zero speeds, all flagged as saturated.
    pub fn mix(&self, thrust_n: f64, moments_nm: [f64; 3]) -> MixerOutput {
        let demand = Vector4::new(thrust_n, moments_nm[0], moments_nm[1], moments_nm[2]);
        if !demand.iter().all(|x| x.is_finite()) {
            return MixerOutput {
                speeds_rad_s: [0.0; 4],
                saturated: [true; 4],
            };
        }
        let w2 = self.g_tilde_inverse * demand;
        let mut out = MixerOutput::default();
        for i in 0..4 {
            let clamped = w2[i].clamp(0.0, self.max_speed_sq);
            out.saturated[i] = clamped != w2[i];
            out.speeds_rad_s[i] = clamped.sqrt();
        }
        out
    }
}

/// The first-order motor lag `dW/dt = (W_cmd - W) / tau`, `tau` the up or down constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorLag {
    /// Time constant while speeding up, s.
    pub time_constant_up_s: f64,
    /// Time constant while slowing down, s.
    pub time_constant_down_s: f64,
}

impl MotorLag {
    /// The lag of the parameters, or `None` when it is off.
    pub fn from_params(params: &Params) -> Option<Self> {
        params.rotors.motor_lag.then_some(Self {
            time_constant_up_s: params.rotors.time_constant_up_s,
            time_constant_down_s: params.rotors.time_constant_down_s,
        })
    }

    /// `dW/dt` for one rotor.
    #[inline]
    pub fn rate(&self, command_rad_s: f64, speed_rad_s: f64) -> f64 {
        let tau = if command_rad_s >= speed_rad_s {
            self.time_constant_up_s
        } else {
            self.time_constant_down_s
        };
        (command_rad_s - speed_rad_s) / tau
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mixer_inverts_the_rotor_model() {
        let model = RotorModel::new(&Params::default());
        let mixer = Mixer::new(&model).unwrap();
        let out = mixer.mix(12.0, [0.05, -0.03, 0.01]);
        assert!(!out.any_saturated());
        let tm = model.thrust_moments(&out.speeds_rad_s);
        assert!((tm.thrust_n - 12.0).abs() < 1e-10);
        assert!((tm.moments_nm[0] - 0.05).abs() < 1e-12);
        assert!((tm.moments_nm[1] + 0.03).abs() < 1e-12);
        assert!((tm.moments_nm[2] - 0.01).abs() < 1e-12);
    }

    #[test]
    fn mixer_reports_saturation() {
        let model = RotorModel::new(&Params::default());
        let mixer = Mixer::new(&model).unwrap();
        let out = mixer.mix(1000.0, [0.0; 3]);
        assert!(out.saturated.iter().all(|&s| s));
        assert!(out.speeds_rad_s.iter().all(|&w| (w - 838.0).abs() < 1e-9));
        let out = mixer.mix(1.0, [0.0, 0.0, 2.0]);
        assert!(out.any_saturated());
        assert!(out.speeds_rad_s.iter().all(|w| (0.0..=838.0).contains(w)));
        let out = mixer.mix(f64::NAN, [0.0; 3]);
        assert_eq!(out.speeds_rad_s, [0.0; 4]);
    }
}
