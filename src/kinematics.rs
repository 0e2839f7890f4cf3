//! Forward (eqs. 11-14) and closed-form inverse (eqs. 15-27) kinematics of the quadrotor arm.
//!
//! DH frames (`docs/model.md`): frame 0 sits `L0` below the body origin with
//! `R_body_from_0 = [[0,0,1],[-1,0,0],[0,-1,0]]` (z0 = x_B, x0 = -y_B, y0 = -z_B); link 1 is
//! `(theta1, d=0, a=L1, alpha=+pi/2)`, link 2 is `(theta2, 0, L2, 0)`; the end-effector frame is
//! frame 2. Home is `theta1 = pi/2, theta2 = 0`: the arm hangs straight down.

use crate::frames::{
    Mat3, Pose, Vec3, euler_zyx_from_rotation, is_rotation, rot_x, rot_y, rot_z,
    world_from_body_rotation, wrap_angle,
};
use crate::math;
use crate::params::ArmParams;
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, PI};

/// Generalized coordinates `q = [X, Y, Z, phi, theta, psi, theta1, theta2]` (m, rad).
pub type Q = [f64; 8];

/// Indices into [`Q`].
pub mod idx {
    /// X, m.
    pub const X: usize = 0;
    /// Y, m.
    pub const Y: usize = 1;
    /// Z, m.
    pub const Z: usize = 2;
    /// Roll phi, rad.
    pub const PHI: usize = 3;
    /// Pitch theta, rad.
    pub const THETA: usize = 4;
    /// Yaw psi, rad.
    pub const PSI: usize = 5;
    /// Joint 1, rad.
    pub const THETA1: usize = 6;
    /// Joint 2, rad.
    pub const THETA2: usize = 7;
}

/// `R_body_from_0`: z0 = x_B, x0 = -y_B, y0 = -z_B.
pub fn body_from_frame0_rotation() -> Mat3 {
    Mat3::new(0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0)
}

/// The standard DH transform `Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
pub fn dh(theta_rad: f64, d_m: f64, a_m: f64, alpha_rad: f64) -> Pose {
    dh_of(math::sin_cos(theta_rad), d_m, a_m, &rot_x(alpha_rad))
}

/// [`dh`] from `theta`'s (sine, cosine) and `Rx(alpha)`: the forward kinematics takes each
/// joint's sine and cosine once and the links' constant twists from [`Twists`].
#[inline]
fn dh_of((s, c): (f64, f64), d_m: f64, a_m: f64, rx_alpha: &Mat3) -> Pose {
    Pose::new(rot_z_of(s, c) * rx_alpha, Vec3::new(a_m * c, a_m * s, d_m))
}

/// `Rz` of an angle given by its sine and cosine (as [`rot_z`] builds it).
#[inline]
fn rot_z_of(s: f64, c: f64) -> Mat3 {
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// The rotations of the DH table's constant angles, computed once (`Rx(+pi/2)` of link 1,
/// `Rx(0)` of link 2, the home rotation's transpose), exactly as [`rot_x`] and
/// [`ArmGeometry::home_rotation`] compute them each time.
struct Twists {
    rx_link1: Mat3,
    rx_link2: Mat3,
    ee_from_home: Mat3,
}

fn twists() -> &'static Twists {
    static TWISTS: std::sync::LazyLock<Twists> = std::sync::LazyLock::new(|| Twists {
        rx_link1: rot_x(FRAC_PI_2),
        rx_link2: rot_x(0.0),
        ee_from_home: ArmGeometry::home_rotation().transpose(),
    });
    &TWISTS
}

/// `A_B^I` (eq. 11): the body's pose in the world.
#[inline]
fn world_from_body_pose(q: &Q) -> Pose {
    Pose::new(
        world_from_body_rotation(q[idx::PHI], q[idx::THETA], q[idx::PSI]),
        Vec3::new(q[idx::X], q[idx::Y], q[idx::Z]),
    )
}

/// The arm geometry the kinematics needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmGeometry {
    /// L0, m.
    pub l0_m: f64,
    /// L1, m.
    pub l1_m: f64,
    /// L2, m.
    pub l2_m: f64,
    /// theta1 range, rad.
    pub joint1_limits_rad: (f64, f64),
    /// theta2 range, rad.
    pub joint2_limits_rad: (f64, f64),
}

impl From<&ArmParams> for ArmGeometry {
    fn from(a: &ArmParams) -> Self {
        Self {
            l0_m: a.link0_length_m,
            l1_m: a.link1_length_m,
            l2_m: a.link2_length_m,
            joint1_limits_rad: (a.joint1_min_rad, a.joint1_max_rad),
            joint2_limits_rad: (a.joint2_min_rad, a.joint2_max_rad),
        }
    }
}

impl Default for ArmGeometry {
    fn default() -> Self {
        Self::from(&ArmParams::default())
    }
}

/// The pose of every part, for drawing and for the dynamics' bookkeeping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkPoses {
    /// The quadrotor body frame {B} (eq. 11).
    pub world_from_body: Pose,
    /// DH frame 0, at joint 1 (its z axis is joint 1's axis).
    pub world_from_frame0: Pose,
    /// Link 1's own frame at joint 1: frame 0 turned by theta1 (x along link 1).
    pub world_from_link1: Pose,
    /// DH frame 1, at joint 2 (its z axis is joint 2's axis).
    pub world_from_frame1: Pose,
    /// Link 2's own frame at joint 2: frame 1 turned by theta2 (x along link 2).
    pub world_from_link2: Pose,
    /// DH frame 2 = the end-effector frame, at the tip of link 2 (eq. 12).
    pub world_from_ee: Pose,
}

impl ArmGeometry {
    /// `A_0^B = Trans(0, 0, -L0) * R_body_from_0`.
    pub fn body_from_frame0(&self) -> Pose {
        Pose::new(body_from_frame0_rotation(), Vec3::new(0.0, 0.0, -self.l0_m))
    }

    /// `A_1^0 = DH(theta1, 0, L1, +pi/2)`.
    pub fn frame0_from_frame1(&self, theta1_rad: f64) -> Pose {
        self.frame0_from_frame1_of(math::sin_cos(theta1_rad))
    }

    /// [`ArmGeometry::frame0_from_frame1`] from theta1's (sine, cosine).
    #[inline]
    fn frame0_from_frame1_of(&self, joint1: (f64, f64)) -> Pose {
        dh_of(joint1, 0.0, self.l1_m, &twists().rx_link1)
    }

    /// `A_2^1 = DH(theta2, 0, L2, 0)`.
    pub fn frame1_from_frame2(&self, theta2_rad: f64) -> Pose {
        self.frame1_from_frame2_of(math::sin_cos(theta2_rad))
    }

    /// [`ArmGeometry::frame1_from_frame2`] from theta2's (sine, cosine).
    #[inline]
    fn frame1_from_frame2_of(&self, joint2: (f64, f64)) -> Pose {
        dh_of(joint2, 0.0, self.l2_m, &twists().rx_link2)
    }

    /// `T_2^I = A_B^I A_0^B A_1^0 A_2^1` (eq. 12) and the intermediate frames.
    pub fn link_poses(&self, q: &Q) -> LinkPoses {
        let world_from_body = world_from_body_pose(q);
        let world_from_frame0 = world_from_body * self.body_from_frame0();
        let joint1 = math::sin_cos(q[idx::THETA1]);
        let joint2 = math::sin_cos(q[idx::THETA2]);
        let world_from_link1 =
            world_from_frame0 * Pose::new(rot_z_of(joint1.0, joint1.1), Vec3::zeros());
        let world_from_frame1 = world_from_frame0 * self.frame0_from_frame1_of(joint1);
        let world_from_link2 =
            world_from_frame1 * Pose::new(rot_z_of(joint2.0, joint2.1), Vec3::zeros());
        let world_from_ee = world_from_frame1 * self.frame1_from_frame2_of(joint2);
        LinkPoses {
            world_from_body,
            world_from_frame0,
            world_from_link1,
            world_from_frame1,
            world_from_link2,
            world_from_ee,
        }
    }

    /// Joint 1, joint 2 and the end effector in body coordinates (eqs. 25-27 before the yaw
    /// rotation): a cheap subset of [`ArmGeometry::link_poses`] for contact checks.
    #[inline]
    pub fn body_points(&self, theta1_rad: f64, theta2_rad: f64) -> [Vec3; 3] {
        let (s1, c1) = math::sin_cos(theta1_rad);
        let (s2, c2) = math::sin_cos(theta2_rad);
        let reach = self.l1_m + self.l2_m * c2;
        [
            Vec3::new(0.0, 0.0, -self.l0_m),
            Vec3::new(0.0, -self.l1_m * c1, -self.l0_m - self.l1_m * s1),
            Vec3::new(self.l2_m * s2, -c1 * reach, -self.l0_m - s1 * reach),
        ]
    }

    /// The gripper's point in {B} and its partial derivatives with respect to theta1 and
    /// theta2 (the columns of the arm's translational Jacobian in {B}).
    #[inline]
    pub fn ee_point_and_partials(&self, theta1_rad: f64, theta2_rad: f64) -> (Vec3, Vec3, Vec3) {
        let (s1, c1) = math::sin_cos(theta1_rad);
        let (s2, c2) = math::sin_cos(theta2_rad);
        let reach = self.l1_m + self.l2_m * c2;
        let l2 = self.l2_m;
        (
            Vec3::new(l2 * s2, -c1 * reach, -self.l0_m - s1 * reach),
            Vec3::new(0.0, s1 * reach, -c1 * reach),
            Vec3::new(l2 * c2, c1 * l2 * s2, s1 * l2 * s2),
        )
    }

    /// Forward kinematics (eqs. 11-13), full (phi, theta included): the end-effector frame of
    /// [`ArmGeometry::link_poses`], the same arithmetic without the other frames.
    pub fn forward(&self, q: &Q) -> EePose {
        let world_from_frame0 = world_from_body_pose(q) * self.body_from_frame0();
        EePose::from_rotation(
            world_from_frame0
                * self.frame0_from_frame1(q[idx::THETA1])
                * self.frame1_from_frame2(q[idx::THETA2]),
        )
    }

    /// The end-effector rotation at the hanging home pose (psi = 0, theta1 = pi/2, theta2 = 0).
    pub fn home_rotation() -> Mat3 {
        body_from_frame0_rotation() * rot_z(FRAC_PI_2) * rot_x(FRAC_PI_2)
    }
}

/// The end-effector pose in the world, with its orientation in the two parameterizations.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EePose {
    /// (x_ee, y_ee, z_ee), m (eq. 9).
    pub position: [f64; 3],
    /// `R_world_from_ee`, rows.
    pub rotation: [[f64; 3]; 3],
    /// Gripper roll, pitch, yaw relative to the hanging home pose (`docs/control.md`), rad.
    pub gripper_rpy: [f64; 3],
    /// Z-Y-X Euler angles (phi_ee, theta_ee, psi_ee) of the rotation (eq. 10), rad.
    pub euler_zyx: [f64; 3],
}

fn mat_rows(m: &Mat3) -> [[f64; 3]; 3] {
    [
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ]
}

/// A rotation matrix from rows.
pub fn mat_from_rows(rows: &[[f64; 3]; 3]) -> Mat3 {
    Mat3::new(
        rows[0][0], rows[0][1], rows[0][2], rows[1][0], rows[1][1], rows[1][2], rows[2][0],
        rows[2][1], rows[2][2],
    )
}

impl EePose {
    fn from_rotation(world_from_ee: Pose) -> Self {
        let r = world_from_ee.rotation;
        let e = euler_zyx_from_rotation(&r);
        let g = gripper_rpy_from_rotation(&r);
        let p = world_from_ee.translation;
        Self {
            position: [p.x, p.y, p.z],
            rotation: mat_rows(&r),
            gripper_rpy: g,
            euler_zyx: [e.x, e.y, e.z],
        }
    }
}

/// `R_ee = Rz(yaw) Rx(roll) Ry(pitch) R_home` (`docs/control.md`).
pub fn rotation_from_gripper_rpy(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> Mat3 {
    rot_z(yaw_rad) * rot_x(roll_rad) * rot_y(pitch_rad) * ArmGeometry::home_rotation()
}

/// Gripper (roll, pitch, yaw) of an end-effector rotation: the inverse of
/// [`rotation_from_gripper_rpy`], with roll in `[-pi/2, pi/2]`. At `|roll| = pi/2` (the
/// gripper's own singularity, arm horizontal) pitch is set to 0.
pub fn gripper_rpy_from_rotation(r_ee: &Mat3) -> [f64; 3] {
    // G = R_ee R_home^T = Rz(yaw) Rx(roll) Ry(pitch):
    // G32 = sin(roll), G31 = -cos(roll) sin(pitch), G33 = cos(roll) cos(pitch),
    // G12 = -sin(yaw) cos(roll), G22 = cos(yaw) cos(roll).
    let g = r_ee * twists().ee_from_home;
    let s_roll = g[(2, 1)].clamp(-1.0, 1.0);
    let roll = math::asin(s_roll);
    if 1.0 - s_roll.abs() < 1e-12 {
        // G = Rz(yaw) Rx(+-pi/2) Ry(pitch): only yaw -+ pitch is defined; choose pitch = 0.
        let yaw = math::atan2(g[(1, 0)], g[(0, 0)]);
        return [roll, 0.0, yaw];
    }
    let pitch = math::atan2(-g[(2, 0)], g[(2, 2)]);
    let yaw = math::atan2(-g[(0, 1)], g[(1, 1)]);
    [roll, pitch, yaw]
}

/// The reset-configuration shortcut of `docs/control.md`: `psi = yaw, theta1 = pi/2 + roll,
/// theta2 = -pitch`. Returns `(psi, theta1, theta2)`.
pub fn reset_joints_from_gripper_rpy(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> [f64; 3] {
    [wrap_angle(yaw_rad), FRAC_PI_2 + roll_rad, -pitch_rad]
}

/// Which of the paper's inverse-orientation cases applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum IkCase {
    /// Case 1: not both of r13, r23 are zero; two branches (eqs. 15-20).
    One = 1,
    /// Case 2: r13 = r23 = 0, r33 = +1, theta1 = 0; theta2 + psi fixed (eqs. 21-22).
    Two = 2,
    /// Case 3: r13 = r23 = 0, r33 = -1, theta1 = pi; theta2 - psi fixed (eqs. 23-24).
    Three = 3,
}

/// One inverse-kinematics solution in the reset configuration (phi = theta = 0).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IkSolution {
    /// `[X, Y, Z, psi, theta1, theta2]`, m and rad.
    pub q: [f64; 6],
    /// Whether the arm stays at or below joint 1 (sin(theta1) >= 0): the branch of eq. (15)
    /// and the flat cases 2 and 3. The branch of eq. (16) raises the arm into the rotors.
    pub arm_below_body: bool,
    /// Whether theta1 and theta2 are inside the joint limits.
    pub within_limits: bool,
}

impl IkSolution {
    /// The full 8-vector with phi = theta = 0.
    pub fn full_q(&self) -> Q {
        let s = &self.q;
        [s[0], s[1], s[2], 0.0, 0.0, s[3], s[4], s[5]]
    }
}

/// The answer of the inverse kinematics: the case, every solution, the chosen one.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IkResult {
    /// The paper's case.
    pub case: IkCase,
    /// Both branches in case 1; the one solution for the given psi in cases 2 and 3.
    pub solutions: Vec<IkSolution>,
    /// Index of the chosen solution: the first with the arm below the body and within the
    /// joint limits.
    pub chosen: Option<usize>,
    /// Why none was chosen.
    pub reason: Option<String>,
}

impl IkResult {
    /// The chosen solution, if any.
    pub fn chosen_solution(&self) -> Option<&IkSolution> {
        self.chosen.map(|i| &self.solutions[i])
    }
}

/// Bad input to the inverse kinematics.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IkError {
    /// A NaN or infinity in the input.
    #[error("{0} is not finite")]
    NonFinite(&'static str),
    /// The rotation is not orthonormal with determinant +1.
    #[error(
        "the rotation is not a proper rotation matrix (|R^T R - I| = {orthonormality_error:.3e}, det = {determinant:.6}; allowed: |R^T R - I| <= 1e-6, det > 0)"
    )]
    NotARotation {
        /// max abs entry of `R^T R - I`.
        orthonormality_error: f64,
        /// det R.
        determinant: f64,
    },
}

/// `|r13|, |r23|` below this count as zero (cases 2 and 3).
pub const IK_DEGENERATE_TOLERANCE: f64 = 1e-10;

impl ArmGeometry {
    /// Inverse kinematics (eqs. 15-27) of an end-effector pose given by its position and
    /// rotation matrix. `psi_hint_rad` resolves cases 2 and 3 (default 0).
    pub fn inverse(
        &self,
        position: &Vec3,
        world_from_ee: &Mat3,
        psi_hint_rad: Option<f64>,
    ) -> Result<IkResult, IkError> {
        if !position.iter().all(|x| x.is_finite()) {
            return Err(IkError::NonFinite("position"));
        }
        if !world_from_ee.iter().all(|x| x.is_finite()) {
            return Err(IkError::NonFinite("rotation"));
        }
        if psi_hint_rad.is_some_and(|h| !h.is_finite()) {
            return Err(IkError::NonFinite("psi_hint"));
        }
        if !is_rotation(world_from_ee, 1e-6) {
            return Err(IkError::NotARotation {
                orthonormality_error: (world_from_ee.transpose() * world_from_ee
                    - Mat3::identity())
                .abs()
                .max(),
                determinant: world_from_ee.determinant(),
            });
        }
        let r = world_from_ee;
        let (r11, r12, r13) = (r[(0, 0)], r[(0, 1)], r[(0, 2)]);
        let (r23, r31, r32, r33) = (r[(1, 2)], r[(2, 0)], r[(2, 1)], r[(2, 2)]);
        let s1 = math::hypot(r13, r23);
        let mut orientations: Vec<(f64, f64, f64)> = Vec::with_capacity(2);
        let case = if s1 > IK_DEGENERATE_TOLERANCE {
            // eq. (15)-(18): sin(theta1) > 0. We use sqrt(r13^2 + r23^2) for sqrt(1 - r33^2):
            // equal for a rotation, and accurate near r33 = +-1.
            orientations.push((
                math::atan2(r13, -r23),
                math::atan2(s1, r33),
                math::atan2(r32, -r31),
            ));
            // eq. (16), (19), (20): sin(theta1) < 0.
            orientations.push((
                math::atan2(-r13, r23),
                math::atan2(-s1, r33),
                math::atan2(-r32, r31),
            ));
            IkCase::One
        } else if r33 > 0.0 {
            // eq. (21)-(22): theta1 = 0, theta2 + psi = atan2(r11, r12).
            let psi = wrap_angle(psi_hint_rad.unwrap_or(0.0));
            orientations.push((psi, 0.0, wrap_angle(math::atan2(r11, r12) - psi)));
            IkCase::Two
        } else {
            // eq. (23)-(24): theta1 = pi, theta2 - psi = atan2(r11, r12).
            let psi = wrap_angle(psi_hint_rad.unwrap_or(0.0));
            orientations.push((psi, PI, wrap_angle(math::atan2(r11, r12) + psi)));
            IkCase::Three
        };
        let solutions: Vec<IkSolution> = orientations
            .into_iter()
            .map(|(psi, t1, t2)| {
                let p = self.inverse_position(position, psi, t1, t2);
                IkSolution {
                    q: [p.x, p.y, p.z, psi, t1, t2],
                    arm_below_body: math::sin(t1) >= -1e-12,
                    within_limits: self.within_limits(t1, t2),
                }
            })
            .collect();
        let chosen = solutions
            .iter()
            .position(|s| s.arm_below_body && s.within_limits);
        let reason = if chosen.is_some() {
            None
        } else {
            Some(self.why_none(&solutions))
        };
        Ok(IkResult {
            case,
            solutions,
            chosen,
            reason,
        })
    }

    /// Inverse kinematics of a position and gripper roll/pitch/yaw (`docs/control.md`).
    pub fn inverse_gripper(
        &self,
        position: &Vec3,
        gripper_rpy_rad: [f64; 3],
        psi_hint_rad: Option<f64>,
    ) -> Result<IkResult, IkError> {
        if !gripper_rpy_rad.iter().all(|x| x.is_finite()) {
            return Err(IkError::NonFinite("gripper_rpy"));
        }
        let [roll, pitch, yaw] = gripper_rpy_rad;
        self.inverse(
            position,
            &rotation_from_gripper_rpy(roll, pitch, yaw),
            psi_hint_rad,
        )
    }

    /// Eqs. (25)-(27): the body position that puts the end effector at `p` (phi = theta = 0).
    pub fn inverse_position(&self, p: &Vec3, psi: f64, theta1: f64, theta2: f64) -> Vec3 {
        let (sp, cp) = math::sin_cos(psi);
        let (s1, c1) = math::sin_cos(theta1);
        let (s2, c2) = math::sin_cos(theta2);
        let (l0, l1, l2) = (self.l0_m, self.l1_m, self.l2_m);
        Vec3::new(
            p.x - (l1 * c1 * sp + l2 * cp * s2 + l2 * c1 * c2 * sp),
            p.y - (-l1 * cp * c1 + l2 * sp * s2 - l2 * cp * c1 * c2),
            p.z - (-l0 - l1 * s1 - l2 * c2 * s1),
        )
    }

    /// Whether the joints are inside their limits (with a 1e-9 rad allowance for rounding).
    pub fn within_limits(&self, theta1: f64, theta2: f64) -> bool {
        let tol = 1e-9;
        let (a, b) = self.joint1_limits_rad;
        let (c, d) = self.joint2_limits_rad;
        theta1 >= a - tol && theta1 <= b + tol && theta2 >= c - tol && theta2 <= d + tol
    }

    fn why_none(&self, solutions: &[IkSolution]) -> String {
        let mut parts = Vec::new();
        for (i, s) in solutions.iter().enumerate() {
            let (t1, t2) = (s.q[4], s.q[5]);
            let mut why = Vec::new();
            if !s.arm_below_body {
                why.push(format!(
                    "theta1 = {t1:.4} rad puts the arm above the body (sin(theta1) < 0)"
                ));
            }
            let (a, b) = self.joint1_limits_rad;
            if t1 < a - 1e-9 || t1 > b + 1e-9 {
                why.push(format!(
                    "theta1 = {t1:.4} rad is outside the joint 1 limits [{a:.4}, {b:.4}]"
                ));
            }
            let (c, d) = self.joint2_limits_rad;
            if t2 < c - 1e-9 || t2 > d + 1e-9 {
                why.push(format!(
                    "theta2 = {t2:.4} rad is outside the joint 2 limits [{c:.4}, {d:.4}]"
                ));
            }
            parts.push(format!("solution {i}: {}", why.join("; ")));
        }
        format!(
            "no solution keeps the arm below the body within the joint limits: {}",
            parts.join(" | ")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn home_hangs_straight_down() {
        let g = ArmGeometry::default();
        let q = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, FRAC_PI_2, 0.0];
        let ee = g.forward(&q);
        assert!((ee.position[0]).abs() < 1e-15);
        assert!((ee.position[1]).abs() < 1e-15);
        assert!((ee.position[2] - (1.0 - 0.185)).abs() < 1e-15);
        assert!(ee.gripper_rpy.iter().all(|a| a.abs() < 1e-12));
    }

    /// The forward kinematics takes each joint's sine and cosine once and the DH table's
    /// constant twists computed once: the same bits as the frame product of eq. (12) built
    /// from [`dh`] and [`rot_x`] each time.
    #[test]
    fn forward_is_the_frame_product_bit_for_bit() {
        let g = ArmGeometry::default();
        for i in 0..2_000 {
            // Angles across [-4, 4] rad (every quadrant, both signs), positions across 4 m.
            let q: Q = std::array::from_fn(|k| 4.0 * math::sin(1.7 * i as f64 + 0.9 * k as f64));
            let frame0 = Pose::new(
                world_from_body_rotation(q[idx::PHI], q[idx::THETA], q[idx::PSI]),
                Vec3::new(q[idx::X], q[idx::Y], q[idx::Z]),
            ) * g.body_from_frame0();
            // The DH transform as written out: Rz(theta) Rx(alpha), (a cos theta, a sin theta, d).
            let dh_written = |theta: f64, a: f64, alpha: f64| {
                Pose::new(
                    rot_z(theta) * rot_x(alpha),
                    Vec3::new(a * math::cos(theta), a * math::sin(theta), 0.0),
                )
            };
            let frame1 = frame0 * dh_written(q[idx::THETA1], g.l1_m, FRAC_PI_2);
            let ee = frame1 * dh_written(q[idx::THETA2], g.l2_m, 0.0);
            assert_eq!(
                g.frame0_from_frame1(q[idx::THETA1]),
                dh_written(q[idx::THETA1], g.l1_m, FRAC_PI_2)
            );
            let poses = g.link_poses(&q);
            assert_eq!(poses.world_from_frame1, frame1, "q = {q:?}");
            assert_eq!(poses.world_from_ee, ee, "q = {q:?}");
            assert_eq!(
                poses.world_from_link1,
                frame0 * Pose::new(rot_z(q[idx::THETA1]), Vec3::zeros())
            );
            let pose = g.forward(&q);
            assert_eq!(pose, EePose::from_rotation(ee), "q = {q:?}");
            let home_t = ArmGeometry::home_rotation().transpose();
            assert_eq!(
                gripper_rpy_from_rotation(&ee.rotation),
                {
                    let g = ee.rotation * home_t;
                    let s_roll = g[(2, 1)].clamp(-1.0, 1.0);
                    [
                        math::asin(s_roll),
                        math::atan2(-g[(2, 0)], g[(2, 2)]),
                        math::atan2(-g[(0, 1)], g[(1, 1)]),
                    ]
                },
                "q = {q:?}"
            );
        }
    }

    #[test]
    fn body_points_match_the_frame_product() {
        let g = ArmGeometry::default();
        let q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.7, -1.1];
        let poses = g.link_poses(&q);
        let pts = g.body_points(0.7, -1.1);
        assert!((pts[0] - poses.world_from_frame0.translation).norm() < 1e-15);
        assert!((pts[1] - poses.world_from_frame1.translation).norm() < 1e-15);
        assert!((pts[2] - poses.world_from_ee.translation).norm() < 1e-15);
    }

    #[test]
    fn home_rotation_axes() {
        let r = ArmGeometry::home_rotation();
        // x_ee points down along link 2, z_ee (joint 2's axis) along -y_B.
        assert!((r.column(0) - Vec3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
        assert!((r.column(2) - Vec3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn non_rotation_is_an_error() {
        let g = ArmGeometry::default();
        let m = Mat3::identity() * 2.0;
        assert!(matches!(
            g.inverse(&Vec3::zeros(), &m, None),
            Err(IkError::NotARotation { .. })
        ));
        let m = Mat3::from_diagonal(&Vec3::new(1.0, 1.0, -1.0));
        assert!(g.inverse(&Vec3::zeros(), &m, None).is_err());
        assert!(matches!(
            g.inverse(&Vec3::new(f64::NAN, 0.0, 0.0), &Mat3::identity(), None),
            Err(IkError::NonFinite("position"))
        ));
    }
}

#[cfg(test)]
mod partials_tests {
    use super::*;

    #[test]
    fn the_gripper_partials_are_the_body_points_derivatives() {
        let g = ArmGeometry::default();
        let h = 1e-6;
        for (t1, t2) in [(0.7, -1.1), (1.5, 0.0), (2.3, 0.9)] {
            let (p, d1, d2) = g.ee_point_and_partials(t1, t2);
            assert!((p - g.body_points(t1, t2)[2]).norm() < 1e-15);
            let fd1 = (g.body_points(t1 + h, t2)[2] - g.body_points(t1 - h, t2)[2]) / (2.0 * h);
            let fd2 = (g.body_points(t1, t2 + h)[2] - g.body_points(t1, t2 - h)[2]) / (2.0 * h);
            assert!((d1 - fd1).norm() < 1e-8, "{d1:?} {fd1:?}");
            assert!((d2 - fd2).norm() < 1e-8, "{d2:?} {fd2:?}");
        }
    }
}
