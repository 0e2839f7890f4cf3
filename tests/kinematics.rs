//! Forward kinematics against the paper's eq. (14); inverse kinematics round trips in every
//! case and branch; the gripper-angle shortcut against the general inverse.
// Reference values here come from the platform's own functions, independently of the
// core's `qms::math` (libm): an independent check, within rounding.
#![allow(clippy::disallowed_methods)]

use proptest::prelude::*;
use qms::frames::{Mat3, Vec3, wrap_angle};
use qms::kinematics::{
    ArmGeometry, IkCase, gripper_rpy_from_rotation, reset_joints_from_gripper_rpy,
    rotation_from_gripper_rpy,
};
use std::f64::consts::{FRAC_PI_2, PI};

/// The paper's eq. (14), typed in: `T_2^I` with phi = theta = 0. The position column is cut
/// off in the paper's print; it is completed from eqs. (25)-(27), which state it in full.
fn eq14(g: &ArmGeometry, x: f64, y: f64, z: f64, psi: f64, t1: f64, t2: f64) -> (Mat3, Vec3) {
    let (sp, cp) = psi.sin_cos();
    let (s1, c1) = t1.sin_cos();
    let (s2, c2) = t2.sin_cos();
    let (l0, l1, l2) = (g.l0_m, g.l1_m, g.l2_m);
    let r = Mat3::new(
        cp * s2 + c1 * c2 * sp,
        cp * c2 - c1 * sp * s2,
        sp * s1,
        sp * s2 - cp * c1 * c2,
        c2 * sp + cp * c1 * s2,
        -cp * s1,
        -c2 * s1,
        s1 * s2,
        c1,
    );
    let p = Vec3::new(
        x + l1 * c1 * sp + l2 * cp * s2 + l2 * c1 * c2 * sp,
        y - l1 * cp * c1 + l2 * sp * s2 - l2 * cp * c1 * c2,
        z - l0 - l1 * s1 - l2 * c2 * s1,
    );
    (r, p)
}

fn angle_close(a: f64, b: f64, tol: f64) -> bool {
    wrap_angle(a - b).abs() < tol
}

fn fk_pose(g: &ArmGeometry, q6: [f64; 6]) -> (Mat3, Vec3) {
    let q = [q6[0], q6[1], q6[2], 0.0, 0.0, q6[3], q6[4], q6[5]];
    let t = g.link_poses(&q).world_from_ee;
    (t.rotation, t.translation)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn fk_equals_eq14(x in -5.0..5.0f64, y in -5.0..5.0f64, z in -5.0..5.0f64,
                      psi in -PI..PI, t1 in -PI..PI, t2 in -PI..PI) {
        let g = ArmGeometry::default();
        let (r, p) = fk_pose(&g, [x, y, z, psi, t1, t2]);
        let (r14, p14) = eq14(&g, x, y, z, psi, t1, t2);
        prop_assert!((r - r14).abs().max() < 1e-12, "rotation {r} vs {r14}");
        prop_assert!((p - p14).abs().max() < 1e-12, "position {p} vs {p14}");
    }

    #[test]
    fn ik_of_fk_case1_branch_up(x in -5.0..5.0f64, y in -5.0..5.0f64, z in 0.5..5.0f64,
                               psi in -PI..PI, t1 in 1e-3..(PI - 1e-3), t2 in -PI..PI) {
        let g = ArmGeometry::default();
        let (r, p) = fk_pose(&g, [x, y, z, psi, t1, t2]);
        let ik = g.inverse(&p, &r, None).unwrap();
        prop_assert_eq!(ik.case, IkCase::One);
        prop_assert_eq!(ik.solutions.len(), 2);
        let s = &ik.solutions[0];
        prop_assert!(s.arm_below_body);
        for (i, want) in [x, y, z].iter().enumerate() {
            prop_assert!((s.q[i] - want).abs() < 1e-9, "q[{}] = {} vs {}", i, s.q[i], want);
        }
        prop_assert!(angle_close(s.q[3], psi, 1e-9));
        prop_assert!((s.q[4] - t1).abs() < 1e-9);
        prop_assert!(angle_close(s.q[5], t2, 1e-9));
        // The other branch reaches the same pose, with the arm above the body.
        let o = &ik.solutions[1];
        prop_assert!(!o.arm_below_body);
        let (r2, p2) = fk_pose(&g, o.q);
        prop_assert!((r2 - r).abs().max() < 1e-9 && (p2 - p).abs().max() < 1e-9);
        // Chosen: the first branch iff its theta2 is within the joint limits.
        let (lo, hi) = g.joint2_limits_rad;
        prop_assert_eq!(ik.chosen.is_some(), (lo..=hi).contains(&wrap_angle(t2)));
        prop_assert_eq!(ik.reason.is_some(), ik.chosen.is_none());
    }

    #[test]
    fn ik_of_fk_case1_branch_down(x in -5.0..5.0f64, y in -5.0..5.0f64, z in 0.5..5.0f64,
                                 psi in -PI..PI, t1 in (-PI + 1e-3)..-1e-3, t2 in -PI..PI) {
        let g = ArmGeometry::default();
        let (r, p) = fk_pose(&g, [x, y, z, psi, t1, t2]);
        let ik = g.inverse(&p, &r, None).unwrap();
        prop_assert_eq!(ik.case, IkCase::One);
        let s = &ik.solutions[1];
        prop_assert!(!s.arm_below_body);
        for (i, want) in [x, y, z].iter().enumerate() {
            prop_assert!((s.q[i] - want).abs() < 1e-9);
        }
        prop_assert!(angle_close(s.q[3], psi, 1e-9));
        prop_assert!((s.q[4] - t1).abs() < 1e-9);
        prop_assert!(angle_close(s.q[5], t2, 1e-9));
    }

    #[test]
    fn ik_of_fk_case2(x in -5.0..5.0f64, y in -5.0..5.0f64, z in 0.5..5.0f64,
                      psi in -PI..PI, t2 in -PI..PI) {
        let g = ArmGeometry::default();
        let (r, p) = fk_pose(&g, [x, y, z, psi, 0.0, t2]);
        // With the psi hint the exact pose comes back.
        let ik = g.inverse(&p, &r, Some(psi)).unwrap();
        prop_assert_eq!(ik.case, IkCase::Two);
        prop_assert_eq!(ik.solutions.len(), 1);
        let s = &ik.solutions[0];
        for (i, want) in [x, y, z].iter().enumerate() {
            prop_assert!((s.q[i] - want).abs() < 1e-9);
        }
        prop_assert!(angle_close(s.q[3], psi, 1e-9));
        prop_assert!(s.q[4].abs() < 1e-12);
        prop_assert!(angle_close(s.q[5], t2, 1e-9));
        // Without it, psi = 0 and the pose is still reached.
        let ik0 = g.inverse(&p, &r, None).unwrap();
        let s0 = &ik0.solutions[0];
        prop_assert!(s0.q[3].abs() < 1e-15);
        let (r0, p0) = fk_pose(&g, s0.q);
        prop_assert!((r0 - r).abs().max() < 1e-9 && (p0 - p).abs().max() < 1e-9);
    }

    #[test]
    fn ik_of_fk_case3(x in -5.0..5.0f64, y in -5.0..5.0f64, z in 0.5..5.0f64,
                      psi in -PI..PI, t2 in -PI..PI) {
        let g = ArmGeometry::default();
        let (r, p) = fk_pose(&g, [x, y, z, psi, PI, t2]);
        let ik = g.inverse(&p, &r, Some(psi)).unwrap();
        prop_assert_eq!(ik.case, IkCase::Three);
        let s = &ik.solutions[0];
        for (i, want) in [x, y, z].iter().enumerate() {
            prop_assert!((s.q[i] - want).abs() < 1e-9);
        }
        prop_assert!(angle_close(s.q[3], psi, 1e-9));
        prop_assert!((s.q[4] - PI).abs() < 1e-12);
        prop_assert!(angle_close(s.q[5], t2, 1e-9));
        let ik0 = g.inverse(&p, &r, None).unwrap();
        let (r0, p0) = fk_pose(&g, ik0.solutions[0].q);
        prop_assert!((r0 - r).abs().max() < 1e-9 && (p0 - p).abs().max() < 1e-9);
    }

    #[test]
    fn gripper_shortcut_agrees_with_general_ik(x in -5.0..5.0f64, y in -5.0..5.0f64, z in 0.5..5.0f64,
                                               roll in (-FRAC_PI_2 + 1e-3)..(FRAC_PI_2 - 1e-3),
                                               pitch in -FRAC_PI_2..FRAC_PI_2, yaw in -PI..PI) {
        let g = ArmGeometry::default();
        let p = Vec3::new(x, y, z);
        let ik = g.inverse_gripper(&p, [roll, pitch, yaw], None).unwrap();
        let chosen = ik.chosen_solution().expect("a reset-configuration pose within the limits");
        let [psi, t1, t2] = reset_joints_from_gripper_rpy(roll, pitch, yaw);
        prop_assert!(angle_close(chosen.q[3], psi, 1e-9));
        prop_assert!((chosen.q[4] - t1).abs() < 1e-9);
        prop_assert!((chosen.q[5] - t2).abs() < 1e-9);
        // And FK gives the gripper angles back.
        let ee = g.forward(&chosen.full_q());
        prop_assert!((ee.gripper_rpy[0] - roll).abs() < 1e-9);
        prop_assert!((ee.gripper_rpy[1] - pitch).abs() < 1e-9);
        prop_assert!(angle_close(ee.gripper_rpy[2], yaw, 1e-9));
        let r = rotation_from_gripper_rpy(roll, pitch, yaw);
        let back = gripper_rpy_from_rotation(&r);
        prop_assert!((back[0] - roll).abs() < 1e-12 && (back[1] - pitch).abs() < 1e-12);
    }

    #[test]
    fn full_fk_with_tilt_is_the_frame_product(q in proptest::array::uniform8(-1.5..1.5f64)) {
        // With phi, theta non-zero the end effector is the body pose applied to the
        // body-frame arm (eq. 12).
        let g = ArmGeometry::default();
        let poses = g.link_poses(&q);
        let mut level = q;
        level[0] = 0.0; level[1] = 0.0; level[2] = 0.0;
        level[3] = 0.0; level[4] = 0.0; level[5] = 0.0;
        let body_from_ee = g.link_poses(&level).world_from_ee;
        let want = poses.world_from_body.compose(&body_from_ee);
        prop_assert!((want.translation - poses.world_from_ee.translation).abs().max() < 1e-12);
        prop_assert!((want.rotation - poses.world_from_ee.rotation).abs().max() < 1e-12);
    }
}

#[test]
fn out_of_limits_pose_is_reported_not_clamped() {
    let g = ArmGeometry::default();
    // theta2 = 2.0 rad is outside [-pi/2, pi/2].
    let (r, p) = fk_pose(&g, [0.0, 0.0, 1.0, 0.0, 1.0, 2.0]);
    let ik = g.inverse(&p, &r, None).unwrap();
    assert_eq!(ik.chosen, None);
    assert!((ik.solutions[0].q[5] - 2.0).abs() < 1e-12);
    assert!(!ik.solutions[0].within_limits);
    let reason = ik.reason.unwrap();
    assert!(reason.contains("joint 2 limits"), "{reason}");
}

#[test]
fn paper_pick_pose_is_reachable_in_the_reset_configuration() {
    let g = ArmGeometry::default();
    let ik = g
        .inverse_gripper(&Vec3::new(1.0, 0.5, 0.5), [0.0, 0.3, 0.5], None)
        .unwrap();
    let s = ik.chosen_solution().unwrap();
    assert!((s.q[3] - 0.5).abs() < 1e-12);
    assert!((s.q[4] - FRAC_PI_2).abs() < 1e-12);
    assert!((s.q[5] + 0.3).abs() < 1e-12);
}
