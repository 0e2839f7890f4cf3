//! The paper's vehicle from a parameter file (`assets/params.toml`'s fields: Table 1 and the
//! assumptions of `docs/model.md`), the same model `assets/vehicles/paper.toml` describes, and
//! the test of whether a vehicle is the paper's (the one closed-loop runs fly until any
//! vehicle can be flown).

use super::{Body, EndEffector, Frame, JointKind, JointLimits, Rotor, SpinDirection, Vehicle};
use crate::frames::{Mat3, Pose, Vec3, rot_x};
use crate::params::Params;
use crate::spatial::Inertia;

/// A uniform slender rod from its frame's origin along its x: its inertia about the origin.
fn rod_along_x(mass_kg: f64, length_m: f64) -> Inertia {
    let i = mass_kg * length_m * length_m / 12.0;
    Inertia::from_com(
        mass_kg,
        &Vec3::new(length_m / 2.0, 0.0, 0.0),
        &Mat3::from_diagonal(&Vec3::new(0.0, i, i)),
    )
}

/// The paper's vehicle with these parameters: the body (with link 0's rod), joint 1 about the
/// body's x on DH frame 0 (`z0 = x_B`, `x0 = -y_B`, `y0 = -z_B`, L0 below the origin), joint 2
/// on frame 1 (`a1 = L1`, `alpha1 = pi/2`), the gripper at L2 along link 2's x; the rotors in
/// the plus configuration with each rotor's KF and KM.
pub fn from_params(p: &Params) -> Vehicle {
    let q = &p.quadrotor;
    let a = &p.arm;
    let r = &p.rotors;
    let l0 = a.link0_length_m;
    let body = Inertia::from_com(
        q.mass_kg,
        &Vec3::zeros(),
        &Mat3::from_diagonal(&Vec3::new(
            q.inertia_xx_kg_m2,
            q.inertia_yy_kg_m2,
            q.inertia_zz_kg_m2,
        )),
    ) + {
        let i = a.link0_mass_kg * l0 * l0 / 12.0;
        Inertia::from_com(
            a.link0_mass_kg,
            &Vec3::new(0.0, 0.0, -l0 / 2.0),
            &Mat3::from_diagonal(&Vec3::new(i, i, 0.0)),
        )
    };
    let frame0 = Mat3::new(0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0);
    let base = Body::base("base_link", body);
    let joint = |name: &str, link: &str, parent, pose, lower, upper, effort, rest, inertia| Body {
        link: link.into(),
        joint: name.into(),
        parent,
        parent_from_joint: pose,
        kind: JointKind::Revolute,
        axis: Vec3::z(),
        limits: JointLimits {
            lower,
            upper,
            effort,
            velocity: 10.0,
            damping: 0.0,
            friction: 0.0,
        },
        rest,
        inertia,
    };
    let link1 = joint(
        "joint1",
        "link1",
        0,
        Pose::new(frame0, Vec3::new(0.0, 0.0, -l0)),
        a.joint1_min_rad,
        a.joint1_max_rad,
        a.joint1_max_torque_n_m,
        std::f64::consts::FRAC_PI_2,
        rod_along_x(a.link1_mass_kg, a.link1_length_m),
    );
    let link2 = joint(
        "joint2",
        "link2",
        1,
        Pose::new(
            rot_x(std::f64::consts::FRAC_PI_2),
            Vec3::new(a.link1_length_m, 0.0, 0.0),
        ),
        a.joint2_min_rad,
        a.joint2_max_rad,
        a.joint2_max_torque_n_m,
        0.0,
        rod_along_x(a.link2_mass_kg, a.link2_length_m),
    );
    let d = q.arm_length_m;
    let places = [
        ("rotor1", Vec3::new(d, 0.0, 0.0), SpinDirection::Ccw),
        ("rotor2", Vec3::new(0.0, -d, 0.0), SpinDirection::Cw),
        ("rotor3", Vec3::new(-d, 0.0, 0.0), SpinDirection::Ccw),
        ("rotor4", Vec3::new(0.0, d, 0.0), SpinDirection::Cw),
    ];
    let rotors = places
        .iter()
        .enumerate()
        .map(|(k, (name, position_m, direction))| Rotor {
            name: (*name).into(),
            position_m: *position_m,
            axis: Vec3::z(),
            direction: *direction,
            thrust_coefficient_n_s2: r.thrust_coefficients_n_s2[k],
            moment_coefficient_n_m_s2: r.drag_coefficients_n_m_s2[k],
            max_speed_rad_s: r.max_speed_rad_s,
            time_constant_up_s: r.time_constant_up_s,
            time_constant_down_s: r.time_constant_down_s,
            inertia_kg_m2: r.rotor_inertia_kg_m2,
            rotor_drag_coefficient: p.aerodynamics.rotor_drag_coefficient_n_s_m,
            rolling_moment_coefficient: 0.0,
        })
        .collect();
    let frames = vec![
        Frame {
            name: "base_link".into(),
            body: 0,
            body_from_frame: Pose::identity(),
        },
        Frame {
            name: "link0".into(),
            body: 0,
            body_from_frame: Pose::identity(),
        },
        Frame {
            name: "link1".into(),
            body: 1,
            body_from_frame: Pose::identity(),
        },
        Frame {
            name: "link2".into(),
            body: 2,
            body_from_frame: Pose::identity(),
        },
    ];
    Vehicle {
        name: "paper".into(),
        bodies: vec![base, link1, link2],
        frames,
        rotors,
        end_effector: EndEffector {
            link: "link2".into(),
            body: 2,
            body_from_ee: Pose::new(Mat3::identity(), Vec3::new(a.link2_length_m, 0.0, 0.0)),
        },
        body_drag_n_s2_m2: Vec3::from(p.aerodynamics.body_drag_coefficients_n_s2_m2),
        gravity_m_s2: p.environment.gravity_m_s2,
        warnings: Vec::new(),
    }
}

/// The largest difference between two vehicles' numbers (`None` when their structure differs:
/// other joints, parents, kinds or rotor counts).
pub fn difference(a: &Vehicle, b: &Vehicle) -> Option<f64> {
    if a.bodies.len() != b.bodies.len() || a.rotors.len() != b.rotors.len() {
        return None;
    }
    let mut worst = (a.gravity_m_s2 - b.gravity_m_s2).abs();
    let mut take = |x: &[f64], y: &[f64]| {
        for (p, q) in x.iter().zip(y) {
            let d = if p == q { 0.0 } else { (p - q).abs() };
            worst = worst.max(if d.is_nan() { f64::INFINITY } else { d });
        }
    };
    for (x, y) in a.bodies.iter().zip(&b.bodies) {
        if x.parent != y.parent || x.kind != y.kind {
            return None;
        }
        take(
            x.parent_from_joint.rotation.as_slice(),
            y.parent_from_joint.rotation.as_slice(),
        );
        take(
            x.parent_from_joint.translation.as_slice(),
            y.parent_from_joint.translation.as_slice(),
        );
        take(x.axis.as_slice(), y.axis.as_slice());
        take(&[x.inertia.m], &[y.inertia.m]);
        take(x.inertia.h.as_slice(), y.inertia.h.as_slice());
        take(x.inertia.ibar.as_slice(), y.inertia.ibar.as_slice());
        let (l, m) = (&x.limits, &y.limits);
        take(
            &[l.lower, l.upper, l.effort, l.damping, x.rest],
            &[m.lower, m.upper, m.effort, m.damping, y.rest],
        );
    }
    for (x, y) in a.rotors.iter().zip(&b.rotors) {
        if x.direction != y.direction {
            return None;
        }
        take(x.position_m.as_slice(), y.position_m.as_slice());
        take(x.axis.as_slice(), y.axis.as_slice());
        take(
            &[
                x.thrust_coefficient_n_s2,
                x.moment_coefficient_n_m_s2,
                x.max_speed_rad_s,
                x.inertia_kg_m2,
            ],
            &[
                y.thrust_coefficient_n_s2,
                y.moment_coefficient_n_m_s2,
                y.max_speed_rad_s,
                y.inertia_kg_m2,
            ],
        );
    }
    if a.end_effector.body != b.end_effector.body {
        return None;
    }
    take(
        a.end_effector.body_from_ee.translation.as_slice(),
        b.end_effector.body_from_ee.translation.as_slice(),
    );
    Some(worst)
}

/// Whether `v` is the paper's vehicle with Table 1's numbers (to 1e-12 in every number): the
/// built-in, a copy of its files, or `assets/params.toml` read into a vehicle.
pub fn is_paper(v: &Vehicle) -> bool {
    difference(v, &from_params(&Params::default())).is_some_and(|d| d <= 1e-12)
}
