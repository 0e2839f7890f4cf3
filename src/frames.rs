//! Frames and rotations: Z-Y-X Euler angles, the body-rate Jacobian `Jv` and rigid poses.
//!
//! Conventions (`docs/model.md`): the world frame {E} has Z up; the body attitude is
//! `world_from_body = Rz(psi) * Ry(theta) * Rx(phi)` (the paper's eq. 8 is the transpose of
//! this with misprints in entries (2,1) and (2,2)); the body angular velocity is
//! `omega_body = Jv(phi, theta) * d(eta2)/dt` (the paper's eq. 7 with entry (3,2) corrected to
//! `-sin(phi)`).

use crate::math;
use nalgebra::{Matrix3, Vector3};

/// A 3-vector of `f64` (SI units; the frame is named by the variable).
pub type Vec3 = Vector3<f64>;
/// A 3x3 matrix of `f64`.
pub type Mat3 = Matrix3<f64>;

/// Rotation about x by `angle_rad`.
#[inline]
pub fn rot_x(angle_rad: f64) -> Mat3 {
    let (s, c) = math::sin_cos(angle_rad);
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Rotation about y by `angle_rad`.
#[inline]
pub fn rot_y(angle_rad: f64) -> Mat3 {
    let (s, c) = math::sin_cos(angle_rad);
    Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Rotation about z by `angle_rad`.
#[inline]
pub fn rot_z(angle_rad: f64) -> Mat3 {
    let (s, c) = math::sin_cos(angle_rad);
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// `R_world_from_body = Rz(psi) Ry(theta) Rx(phi)` (eq. 8, corrected: see the module docs).
#[inline]
pub fn world_from_body_rotation(phi_rad: f64, theta_rad: f64, psi_rad: f64) -> Mat3 {
    EulerTrig::new(phi_rad, theta_rad, psi_rad).world_from_body()
}

/// Z-Y-X Euler angles `(phi, theta, psi)` of a rotation matrix, with `theta` in
/// `[-pi/2, pi/2]`. At the singularity (`|r31| = 1`) `phi` is set to 0 and the whole rotation
/// about z goes into `psi`.
pub fn euler_zyx_from_rotation(r: &Mat3) -> Vec3 {
    let r31 = r[(2, 0)].clamp(-1.0, 1.0);
    let theta = -math::asin(r31);
    if 1.0 - r31.abs() < 1e-12 {
        // Gimbal lock: only psi - phi (or psi + phi) is defined; choose phi = 0.
        let psi = math::atan2(-r[(0, 1)], r[(1, 1)]);
        Vec3::new(0.0, theta, psi)
    } else {
        let phi = math::atan2(r[(2, 1)], r[(2, 2)]);
        let psi = math::atan2(r[(1, 0)], r[(0, 0)]);
        Vec3::new(phi, theta, psi)
    }
}

/// `Jv(phi, theta)`: body angular velocity from Euler-angle rates, `omega_body = Jv * d(eta2)/dt`
/// (eq. 7, with entry (3,2) corrected to `-sin(phi)`).
#[inline]
pub fn jv(phi_rad: f64, theta_rad: f64) -> Mat3 {
    EulerTrig::new(phi_rad, theta_rad, 0.0).jv()
}

/// `Jv^-1`: Euler-angle rates from the body angular velocity. Singular at `cos(theta) = 0`
/// (the caller checks; see [`EULER_SINGULARITY_COS`]).
#[inline]
pub fn jv_inverse(phi_rad: f64, theta_rad: f64) -> Mat3 {
    EulerTrig::new(phi_rad, theta_rad, 0.0).jv_inverse()
}

/// `d(Jv)/dt` for the given angles and their rates.
#[inline]
pub fn jv_dot(phi_rad: f64, theta_rad: f64, dphi_rad_s: f64, dtheta_rad_s: f64) -> Mat3 {
    EulerTrig::new(phi_rad, theta_rad, 0.0).jv_dot(dphi_rad_s, dtheta_rad_s)
}

/// Sines and cosines of the Z-Y-X Euler angles, computed once and shared by the rotation,
/// `Jv`, `Jv^-1` and `dJv/dt` (the dynamics needs all four at every evaluation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerTrig {
    /// sin(phi), cos(phi).
    pub sf: f64,
    /// cos(phi).
    pub cf: f64,
    /// sin(theta).
    pub st: f64,
    /// cos(theta).
    pub ct: f64,
    /// sin(psi).
    pub sp: f64,
    /// cos(psi).
    pub cp: f64,
}

impl EulerTrig {
    /// The sines and cosines of (phi, theta, psi).
    #[inline]
    pub fn new(phi_rad: f64, theta_rad: f64, psi_rad: f64) -> Self {
        Self::from_sin_cos([
            math::sin_cos(phi_rad),
            math::sin_cos(theta_rad),
            math::sin_cos(psi_rad),
        ])
    }

    /// From the `(sin, cos)` of phi, theta and psi.
    #[inline(always)]
    pub fn from_sin_cos([(sf, cf), (st, ct), (sp, cp)]: [(f64, f64); 3]) -> Self {
        Self {
            sf,
            cf,
            st,
            ct,
            sp,
            cp,
        }
    }

    /// `R_world_from_body = Rz(psi) Ry(theta) Rx(phi)`.
    #[inline]
    pub fn world_from_body(&self) -> Mat3 {
        let Self {
            sf,
            cf,
            st,
            ct,
            sp,
            cp,
        } = *self;
        Mat3::new(
            cp * ct,
            cp * st * sf - sp * cf,
            cp * st * cf + sp * sf,
            sp * ct,
            sp * st * sf + cp * cf,
            sp * st * cf - cp * sf,
            -st,
            ct * sf,
            ct * cf,
        )
    }

    /// `Jv` (eq. 7, corrected).
    #[inline]
    pub fn jv(&self) -> Mat3 {
        let Self { sf, cf, st, ct, .. } = *self;
        Mat3::new(1.0, 0.0, -st, 0.0, cf, sf * ct, 0.0, -sf, cf * ct)
    }

    /// `Jv^-1`.
    #[inline]
    pub fn jv_inverse(&self) -> Mat3 {
        let Self { sf, cf, st, ct, .. } = *self;
        let inv_ct = 1.0 / ct;
        let tt = st * inv_ct;
        Mat3::new(
            1.0,
            sf * tt,
            cf * tt,
            0.0,
            cf,
            -sf,
            0.0,
            sf * inv_ct,
            cf * inv_ct,
        )
    }

    /// `omega_body = Jv * d(eta2)/dt` without forming `Jv`.
    #[inline(always)]
    pub fn body_rate(&self, deta: &Vec3) -> Vec3 {
        let Self { sf, cf, st, ct, .. } = *self;
        Vec3::new(
            deta.x - st * deta.z,
            cf * deta.y + sf * ct * deta.z,
            -sf * deta.y + cf * ct * deta.z,
        )
    }

    /// `d2(eta2)/dt2 = Jv^-1 (domega_body - dJv/dt * d(eta2)/dt)` without forming either matrix.
    #[inline(always)]
    pub fn euler_acceleration(&self, deta: &Vec3, domega: &Vec3) -> Vec3 {
        let Self { sf, cf, st, ct, .. } = *self;
        let (dphi, dtheta, dpsi) = (deta.x, deta.y, deta.z);
        // dJv/dt * deta.
        let jd = Vec3::new(
            -ct * dtheta * dpsi,
            -sf * dphi * dtheta + (cf * ct * dphi - sf * st * dtheta) * dpsi,
            -cf * dphi * dtheta + (-sf * ct * dphi - cf * st * dtheta) * dpsi,
        );
        let w = domega - jd;
        let inv_ct = 1.0 / ct;
        let tt = st * inv_ct;
        Vec3::new(
            w.x + sf * tt * w.y + cf * tt * w.z,
            cf * w.y - sf * w.z,
            (sf * w.y + cf * w.z) * inv_ct,
        )
    }

    /// `dJv/dt` for the rates of phi and theta.
    #[inline]
    pub fn jv_dot(&self, dphi_rad_s: f64, dtheta_rad_s: f64) -> Mat3 {
        let Self { sf, cf, st, ct, .. } = *self;
        Mat3::new(
            0.0,
            0.0,
            -ct * dtheta_rad_s,
            0.0,
            -sf * dphi_rad_s,
            cf * ct * dphi_rad_s - sf * st * dtheta_rad_s,
            0.0,
            -cf * dphi_rad_s,
            -sf * ct * dphi_rad_s - cf * st * dtheta_rad_s,
        )
    }
}

/// Below this `|cos(theta)|` the Z-Y-X Euler angles are treated as singular (gimbal lock).
pub const EULER_SINGULARITY_COS: f64 = 1e-6;

/// The skew-symmetric matrix `[v]x`, so that `skew(a) * b = a x b`.
#[inline]
pub fn skew(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// A rigid transform `a_from_b`: a point `p_b` in frame b is `rotation * p_b + translation`
/// in frame a.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation `R_a_from_b` (columns: b's axes in a's coordinates).
    pub rotation: Mat3,
    /// Origin of b in a's coordinates, metres.
    pub translation: Vec3,
}

impl Pose {
    /// The identity transform.
    pub fn identity() -> Self {
        Self {
            rotation: Mat3::identity(),
            translation: Vec3::zeros(),
        }
    }

    /// A transform from a rotation and a translation.
    pub fn new(rotation: Mat3, translation: Vec3) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// A pure translation.
    pub fn translation(x_m: f64, y_m: f64, z_m: f64) -> Self {
        Self::new(Mat3::identity(), Vec3::new(x_m, y_m, z_m))
    }

    /// Composition: `a_from_b * b_from_c = a_from_c`.
    #[inline]
    pub fn compose(&self, b_from_c: &Pose) -> Pose {
        Pose {
            rotation: self.rotation * b_from_c.rotation,
            translation: self.rotation * b_from_c.translation + self.translation,
        }
    }

    /// Apply to a point.
    #[inline]
    pub fn transform_point(&self, p: &Vec3) -> Vec3 {
        self.rotation * p + self.translation
    }

    /// The inverse transform `b_from_a`.
    pub fn inverse(&self) -> Pose {
        let rt = self.rotation.transpose();
        Pose {
            rotation: rt,
            translation: -(rt * self.translation),
        }
    }
}

impl std::ops::Mul for Pose {
    type Output = Pose;
    fn mul(self, rhs: Pose) -> Pose {
        self.compose(&rhs)
    }
}

/// Whether `r` is a proper rotation (orthonormal, determinant +1) to `tolerance` (max abs
/// entry of `R^T R - I`).
pub fn is_rotation(r: &Mat3, tolerance: f64) -> bool {
    if !r.iter().all(|x| x.is_finite()) {
        return false;
    }
    let err = (r.transpose() * r - Mat3::identity()).abs().max();
    err <= tolerance && r.determinant() > 0.0
}

/// `angle_rad % (2 pi)`, out of line: inline, the compiler may take the remainder before the
/// test that skips it (an `frem` has no side effects), and in wasm32 it does (a software
/// `fmod` at every call, 1% of a run in Node's profile); a call it keeps behind the test.
#[cold]
#[inline(never)]
fn remainder_of_two_pi(angle_rad: f64) -> f64 {
    angle_rad % (2.0 * std::f64::consts::PI)
}

/// Wrap an angle to `(-pi, pi]`.
pub fn wrap_angle(angle_rad: f64) -> f64 {
    use std::f64::consts::PI;
    // The remainder of an |angle| below 2 pi is the angle itself (`%` is exact), so those skip
    // the remainder, a library call: the same bits, a controller's four angle errors a step.
    let mut a = if angle_rad.abs() < 2.0 * PI {
        angle_rad
    } else {
        remainder_of_two_pi(angle_rad)
    };
    if a > PI {
        a -= 2.0 * PI;
    } else if a <= -PI {
        a += 2.0 * PI;
    }
    a
}

/// A unit quaternion `[w, x, y, z]` of a rotation (Shepperd's method: the largest of the four
/// square roots, so it is accurate for every rotation).
pub fn quat_from_rotation(r: &Mat3) -> [f64; 4] {
    let (m00, m11, m22) = (r[(0, 0)], r[(1, 1)], r[(2, 2)]);
    let trace = m00 + m11 + m22;
    let q = if trace >= m00.max(m11).max(m22) {
        let s = (1.0 + trace).sqrt() * 2.0;
        [
            0.25 * s,
            (r[(2, 1)] - r[(1, 2)]) / s,
            (r[(0, 2)] - r[(2, 0)]) / s,
            (r[(1, 0)] - r[(0, 1)]) / s,
        ]
    } else if m00 >= m11 && m00 >= m22 {
        let s = (1.0 + m00 - m11 - m22).sqrt() * 2.0;
        [
            (r[(2, 1)] - r[(1, 2)]) / s,
            0.25 * s,
            (r[(0, 1)] + r[(1, 0)]) / s,
            (r[(0, 2)] + r[(2, 0)]) / s,
        ]
    } else if m11 >= m22 {
        let s = (1.0 + m11 - m00 - m22).sqrt() * 2.0;
        [
            (r[(0, 2)] - r[(2, 0)]) / s,
            (r[(0, 1)] + r[(1, 0)]) / s,
            0.25 * s,
            (r[(1, 2)] + r[(2, 1)]) / s,
        ]
    } else {
        let s = (1.0 + m22 - m00 - m11).sqrt() * 2.0;
        [
            (r[(1, 0)] - r[(0, 1)]) / s,
            (r[(0, 2)] + r[(2, 0)]) / s,
            (r[(1, 2)] + r[(2, 1)]) / s,
            0.25 * s,
        ]
    };
    quat_normalized(&q)
}

/// The quaternion scaled to unit length.
pub fn quat_normalized(q: &[f64; 4]) -> [f64; 4] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    q.map(|c| c / n)
}

/// The rotation of a unit quaternion `[w, x, y, z]` (`world_from_body` for the base's).
pub fn rotation_from_quat(q: &[f64; 4]) -> Mat3 {
    let [w, x, y, z] = *q;
    Mat3::new(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    )
}

/// `dq/dt = q (0, omega_B) / 2`: the quaternion's rate for the body angular velocity
/// `omega_B` (in body coordinates).
pub fn quat_rate(q: &[f64; 4], omega_body: &Vec3) -> [f64; 4] {
    let [w, x, y, z] = *q;
    let (p, r, s) = (omega_body.x, omega_body.y, omega_body.z);
    [
        0.5 * (-x * p - y * r - z * s),
        0.5 * (w * p + y * s - z * r),
        0.5 * (w * r + z * p - x * s),
        0.5 * (w * s + x * r - y * p),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn world_from_body_is_the_product_rz_ry_rx() {
        let (phi, theta, psi) = (0.3, -0.7, 2.1);
        let expected = rot_z(psi) * rot_y(theta) * rot_x(phi);
        let got = world_from_body_rotation(phi, theta, psi);
        assert!((expected - got).abs().max() < 1e-15);
    }

    #[test]
    fn euler_round_trip() {
        for &(phi, theta, psi) in &[(0.3, -0.7, 2.1), (-2.9, 1.2, -0.4), (0.0, 0.0, 3.0)] {
            let r = world_from_body_rotation(phi, theta, psi);
            let e = euler_zyx_from_rotation(&r);
            assert!(
                (e - Vec3::new(phi, theta, psi)).abs().max() < 1e-12,
                "{e:?}"
            );
        }
    }

    #[test]
    fn jv_maps_euler_rates_to_body_rates() {
        // omega_body = R^T * omega_world, omega_world = dpsi z + dtheta Rz y' + dphi RzRy x''.
        let (phi, theta, psi) = (0.4, -0.3, 1.1);
        let rates = Vec3::new(0.7, -1.3, 0.2);
        let omega_world = Vec3::z() * rates.z
            + rot_z(psi) * Vec3::y() * rates.y
            + rot_z(psi) * rot_y(theta) * Vec3::x() * rates.x;
        let r = world_from_body_rotation(phi, theta, psi);
        let omega_body = r.transpose() * omega_world;
        assert!((jv(phi, theta) * rates - omega_body).abs().max() < 1e-14);
        assert!(
            (jv_inverse(phi, theta) * jv(phi, theta) - Mat3::identity())
                .abs()
                .max()
                < 1e-14
        );
    }

    #[test]
    fn scalar_forms_match_the_matrices() {
        let t = EulerTrig::new(0.4, -0.3, 1.1);
        let deta = Vec3::new(0.7, -1.3, 0.2);
        let domega = Vec3::new(-0.5, 2.0, 0.9);
        assert!((t.body_rate(&deta) - t.jv() * deta).abs().max() < 1e-15);
        let want = t.jv_inverse() * (domega - t.jv_dot(deta.x, deta.y) * deta);
        assert!((t.euler_acceleration(&deta, &domega) - want).abs().max() < 1e-14);
    }

    #[test]
    fn jv_dot_is_the_time_derivative() {
        let (phi, theta, dphi, dtheta) = (0.4, -0.3, 0.9, -0.5);
        let h = 1e-6;
        let numeric = (jv(phi + dphi * h, theta + dtheta * h)
            - jv(phi - dphi * h, theta - dtheta * h))
            / (2.0 * h);
        assert!((numeric - jv_dot(phi, theta, dphi, dtheta)).abs().max() < 1e-8);
    }

    /// The skipped remainder changes no bit: against the remainder taken for every angle,
    /// at the edges (0, -0, pi, 2 pi and their neighbours) and on a sweep across them.
    #[test]
    fn wrap_angle_equals_the_remainder_everywhere() {
        use std::f64::consts::{PI, TAU};
        let by_remainder = |x: f64| {
            let a = x % TAU;
            if a > PI {
                a - TAU
            } else if a <= -PI {
                a + TAU
            } else {
                a
            }
        };
        let up = |x: f64| f64::from_bits(x.to_bits() + 1);
        let mut xs = vec![0.0, -0.0, f64::NAN, f64::INFINITY, 1e300];
        for e in [PI, TAU, 3.0 * PI, 1e-300] {
            for x in [e, up(e), f64::from_bits(e.to_bits() - 1)] {
                xs.extend([x, -x]);
            }
        }
        xs.extend((-20_000..=20_000).map(|i| f64::from(i) * 7.1e-4));
        for x in xs {
            let (got, want) = (wrap_angle(x), by_remainder(x));
            assert!(
                got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                "{x:e}: {got:e} against {want:e}"
            );
        }
    }

    #[test]
    fn wrap_angle_range() {
        assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-15);
        assert!((wrap_angle(7.0) - (7.0 - 2.0 * std::f64::consts::PI)).abs() < 1e-12);
    }

    #[test]
    fn quaternions_round_trip_every_rotation() {
        use std::f64::consts::{FRAC_PI_2, PI};
        for (phi, theta, psi) in [
            (0.0, 0.0, 0.0),
            (0.3, -1.2, 2.9),
            (3.0, FRAC_PI_2 - 1e-4, -3.1),
            (-2.0, 0.1, PI - 1e-5),
            (1.0, -FRAC_PI_2 + 1e-7, 0.5),
        ] {
            let r = world_from_body_rotation(phi, theta, psi);
            let q = quat_from_rotation(&r);
            assert!(
                (rotation_from_quat(&q) - r).abs().max() < 1e-14,
                "{phi} {theta} {psi}"
            );
        }
    }

    #[test]
    fn the_quaternion_rate_is_the_rotation_rate() {
        // d/dt R = R [omega]x; compare a small step of each.
        let r = world_from_body_rotation(0.4, -0.7, 1.1);
        let q = quat_from_rotation(&r);
        let omega = Vec3::new(0.3, -1.1, 0.7);
        let h = 1e-7;
        let dq = quat_rate(&q, &omega);
        let stepped = std::array::from_fn(|i| q[i] + h * dq[i]);
        let from_q = (rotation_from_quat(&stepped) - r) / h;
        let want = r * skew(&omega);
        assert!((from_q - want).abs().max() < 1e-6, "{from_q} {want}");
    }
}
