//! Tumbles are physics (docs/model.md, "Tumbles"): past a pitch of 60 degrees the floating base's
//! attitude is integrated on SO(3) (a unit quaternion and body rates), so a vehicle flying
//! through pitch +-90 degrees keeps its energy and angular momentum, and a tumble ends when
//! the vehicle hits the ground, not at the Euler angles' singularity.

use qms::frames::{Vec3, rotation_from_quat, world_from_body_rotation};
use qms::params::Params;
use qms::plant::{Plant, PlantInput, PlantState, SimStatus};

fn spinning(z_m: f64) -> PlantState {
    let mut s = PlantState::at_rest([0.3, -0.2, z_m, 0.2, 0.5, 0.4, 1.3, 0.3]);
    // Mostly a pitch rate: over in about a quarter of a second.
    s.dq = [0.5, 0.0, 1.0, 0.5, 6.0, 1.0, 0.8, -1.2];
    s
}

/// A pure pitch flip: roll and yaw zero, the arm hanging still, so the pitch passes through
/// exactly +90 degrees.
fn flipping(z_m: f64) -> PlantState {
    let mut s = PlantState::at_rest([
        0.0,
        0.0,
        z_m,
        0.0,
        0.5,
        0.0,
        std::f64::consts::FRAC_PI_2,
        0.0,
    ]);
    s.dq = [0.5, 0.0, 1.0, 0.0, 6.0, 0.0, 0.0, 0.0];
    s
}

/// Free fall with a spin through pitch 90 degrees (rotors stopped: gravity alone): the energy
/// and the angular momentum about the centre of mass are conserved, the linear momentum
/// changes by exactly the weight's impulse, and the Euler output describes the attitude.
#[test]
fn a_free_fall_through_pitch_90_degrees_conserves_energy_and_angular_momentum() {
    for (name, start) in [("spinning", spinning(100.0)), ("flipping", flipping(100.0))] {
        free_fall(name, start);
    }
}

fn free_fall(name: &str, start: PlantState) {
    let plant = Plant::new(Params::default()).unwrap();
    let input = PlantInput::default();
    let mut s = start;
    let inv0 = plant.invariants(&s);
    let l_com = |inv: &qms::dynamics::Invariants| {
        inv.angular_momentum_world - inv.com_world_m.cross(&inv.linear_momentum_world)
    };
    let (l0, e0, p0) = (
        l_com(&inv0),
        inv0.total_energy_j(),
        inv0.linear_momentum_world,
    );
    let (dt, steps) = (1e-4, 10_000);
    let mut entered = 0;
    let mut lowest_zz: f64 = 1.0;
    let mut pitch_max: f64 = 0.0;
    for k in 0..steps {
        plant.step(&mut s, &input, dt);
        assert!(s.status.is_running(), "step {k}: {:?}", s.status);
        if let Some(b) = &s.so3 {
            entered += 1;
            // The Euler output describes the same attitude as the quaternion.
            let r = rotation_from_quat(&b.quat_wxyz);
            let from_q = world_from_body_rotation(s.q[3], s.q[4], s.q[5]);
            assert!((r - from_q).abs().max() < 1e-9, "step {k}");
            lowest_zz = lowest_zz.min(r[(2, 2)]);
        }
        pitch_max = pitch_max.max(s.q[4].abs());
    }
    assert!(entered > 1000, "{name}: steps on SO(3): {entered}");
    assert!(lowest_zz < -0.5, "{name}: upside down: R_zz = {lowest_zz}");
    // Deep into the region where Z-Y-X Euler rates blow up (a pure flip goes through 90).
    let deep = if name == "flipping" { 1.570 } else { 1.4 };
    assert!(pitch_max > deep, "{name}: max |theta| = {pitch_max}");
    let inv = plant.invariants(&s);
    let t = dt * steps as f64;
    let m = plant.multibody.total_mass_kg(0.0);
    let g = plant.multibody.gravity_m_s2();
    let de = (inv.total_energy_j() - e0).abs() / e0.abs();
    assert!(de < 1e-9, "{name}: relative energy change {de:e}");
    let dl = (l_com(&inv) - l0).norm() / l0.norm();
    assert!(dl < 1e-9, "{name}: relative angular momentum change {dl:e}");
    let dp = inv.linear_momentum_world - p0 - Vec3::new(0.0, 0.0, -m * g * t);
    assert!(dp.norm() < 1e-9, "{name}: linear momentum off by {dp:?}");
}

/// The same tumble near the ground ends in Crashed, with what touched and where.
#[test]
fn a_tumble_ends_when_the_vehicle_hits_the_ground() {
    let plant = Plant::new(Params::default()).unwrap();
    let mut s = spinning(2.0);
    let mut flipped = false;
    for _ in 0..20_000 {
        plant.step(&mut s, &PlantInput::default(), 1e-3);
        flipped |= s.so3.is_some();
        if !s.status.is_running() {
            break;
        }
    }
    assert!(flipped);
    match &s.status {
        SimStatus::Crashed { reason, .. } => {
            assert!(reason.contains("touched the ground"), "{reason}")
        }
        other => panic!("{other:?}"),
    }
}

/// Where both charts are regular, the SO(3) step and the Euler step integrate the same
/// equations: a flight with thrust, gyroscopic moments, moving joints, wind with drag, a push
/// at the end effector and a weak rotor, integrated for 1 s on SO(3) (forced at every step)
/// and in Euler angles, agree to RK4's truncation error.
#[test]
fn on_so3_and_in_euler_angles_the_same_flight() {
    use qms::plant::{Air, So3Base};
    use qms::rotors::Mixer;
    let plant = Plant::new(Params::default()).unwrap().with_drag();
    let mixer = Mixer::new(&plant.rotors).unwrap();
    let input = PlantInput {
        rotor_speed_commands_rad_s: mixer.mix(13.5, [0.02, -0.01, 0.005]).speeds_rad_s,
        joint_torques_nm: [0.05, -0.02],
    };
    let air = Air {
        wind_m_s: [2.0, -1.0, 0.3],
        push_ee_force_world_n: [0.5, 0.8, -0.3],
        rotor_effectiveness: [1.0, 0.9, 1.0, 1.0],
        ..Air::CALM
    };
    let mut euler = PlantState::at_rest([0.1, 0.2, 5.0, 0.2, -0.3, 0.7, 1.2, 0.3]);
    euler.dq = [0.4, -0.2, 0.1, 0.3, 0.5, -0.4, 0.6, -0.9];
    let mut so3 = euler.clone();
    for _ in 0..1000 {
        plant.step_in(&mut euler, &input, &air, 1e-3);
        so3.so3 = Some(So3Base::from_euler(&so3.q, &so3.dq));
        plant.step_in(&mut so3, &input, &air, 1e-3);
    }
    assert!(euler.status.is_running() && so3.status.is_running());
    assert!(euler.so3.is_none(), "the Euler run stayed in its chart");
    for i in 0..8 {
        assert!(
            (euler.q[i] - so3.q[i]).abs() < 1e-9 && (euler.dq[i] - so3.dq[i]).abs() < 1e-8,
            "coordinate {i}: q {} vs {}, dq {} vs {}",
            euler.q[i],
            so3.q[i],
            euler.dq[i],
            so3.dq[i]
        );
    }
    // And they moved: this is not a state at rest.
    assert!((euler.q[5] - 0.7).abs() > 0.1);
}
