//! Any vehicle's dynamics against the laws and against the paper's own path: the paper's
//! vehicle file gives the same accelerations as the paper's closed-form tree, energy is kept
//! with the rotors off and no damping, momentum in free fall, a level vehicle at its hover
//! speed stays put, and the step stops at the ground with a report.

use proptest::prelude::*;
use qms::articulated::state::{FloatingState, StepInput, StepOptions, step};
use qms::articulated::{self, Data, energy::accounts_after_rnea, rotors::rotor_wrench};
use qms::frames::{Pose, Vec3, quat_normalized, rotation_from_quat};
use qms::spatial::Motion;
use qms::vehicle::builtin::load;
use qms::vehicle::{JointLimits, Vehicle};
use qms::{Params, Plant};

/// The vehicle with no joint limits, no damping and no gravity when asked.
fn free(mut v: Vehicle, gravity: bool) -> Vehicle {
    for b in &mut v.bodies[1..] {
        b.limits = JointLimits::none();
    }
    if !gravity {
        v.gravity_m_s2 = 0.0;
    }
    v
}

/// A state with random base velocity and joint rates.
fn moving(v: &Vehicle, seed: u64) -> FloatingState {
    let mut s = FloatingState::at_rest(v, Vec3::new(0.0, 0.0, 100.0));
    let mut x = seed as f64;
    let mut next = || {
        x = (x * 9301.0 + 49297.0) % 233280.0;
        x / 233280.0 - 0.5
    };
    s.quat_wxyz = quat_normalized(&[1.0, next(), next(), next()]);
    s.v_base = Motion {
        lin: Vec3::new(next(), next(), next()),
        ang: Vec3::new(next(), next(), next()) * 2.0,
    };
    for k in 0..s.q.len() {
        s.q[k] += next();
        s.dq[k] = 2.0 * next();
    }
    s
}

/// `steps` RK4 steps of 1 ms with `input` held.
fn fly(
    v: &Vehicle,
    data: &mut Data,
    s: &mut FloatingState,
    input: &StepInput,
    steps: usize,
    motor_lag: bool,
) {
    for _ in 0..steps {
        step(v, data, s, input, 1e-3, StepOptions { motor_lag });
    }
}

fn accounts(v: &Vehicle, data: &mut Data, s: &FloatingState) -> articulated::energy::Accounts {
    let mut tau = vec![0.0; v.nv()];
    let zero = vec![0.0; v.joint_count()];
    articulated::rnea::rnea(
        v,
        data,
        &s.world_from_base(),
        &s.q,
        &s.v_base,
        &s.dq,
        &Motion::zero(),
        &zero,
        &mut tau,
    );
    accounts_after_rnea(v, data)
}

#[test]
fn energy_is_kept_with_the_rotors_off_and_no_damping() {
    for name in [
        "paper",
        "hexa-arm3",
        "x8-arm6",
        "tests/data/vehicles/tree.urdf",
    ] {
        let v = free(load(name).unwrap(), true);
        let mut data = Data::new(&v);
        let mut s = moving(&v, 7);
        let input = StepInput::uniform(&v, 0.0);
        let e0 = accounts(&v, &mut data, &s).total_j();
        let ke0 = accounts(&v, &mut data, &s).kinetic_j;
        fly(&v, &mut data, &mut s, &input, 2000, false);
        assert!(s.status.is_running(), "{name}: {:?}", s.status);
        let e1 = accounts(&v, &mut data, &s).total_j();
        // 2 s of free fall: the potential energy moved by about m g (g t^2 / 2) = 20 m g J.
        let drift = (e1 - e0).abs() / ke0.max(1.0);
        assert!(
            drift < 1e-7,
            "{name}: energy {e0} -> {e1} J (drift {drift:e} of the kinetic energy)"
        );
    }
}

#[test]
fn momentum_is_kept_in_free_fall_without_gravity() {
    for name in ["hexa-tilted", "x8-arm6", "tests/data/vehicles/chain7.urdf"] {
        let v = free(load(name).unwrap(), false);
        let mut data = Data::new(&v);
        let mut s = moving(&v, 3);
        let input = StepInput::uniform(&v, 0.0);
        let a0 = accounts(&v, &mut data, &s);
        fly(&v, &mut data, &mut s, &input, 1000, false);
        let a1 = accounts(&v, &mut data, &s);
        let dl = (a1.linear_momentum - a0.linear_momentum).norm();
        let dh = (a1.angular_momentum - a0.angular_momentum).norm();
        assert!(dl < 1e-10, "{name}: linear momentum moved by {dl:e} kg m/s");
        assert!(
            dh < 1e-8,
            "{name}: angular momentum moved by {dh:e} kg m^2/s"
        );
        // And the centre of mass moves in a straight line at p / m.
        let drift = (a1.com_m - a0.com_m - a0.linear_momentum / v.mass_kg() * 1.0).norm();
        assert!(
            drift < 1e-9,
            "{name}: the centre of mass left its line by {drift:e} m"
        );
    }
}

#[test]
fn a_symmetric_vehicle_at_its_hover_speed_stays_put() {
    // quad-small: no arm, rotors in a plus, spins alternating: hover speed balances the weight.
    let v = load("quad-small").unwrap();
    let w = v.uniform_hover_speed_rad_s().unwrap();
    let mut data = Data::new(&v);
    let mut s = FloatingState::at_rest(&v, Vec3::new(0.0, 0.0, 2.0));
    let input = StepInput::uniform(&v, w);
    fly(&v, &mut data, &mut s, &input, 1000, false);
    assert!(
        (s.position_m - Vec3::new(0.0, 0.0, 2.0)).norm() < 1e-9,
        "{:?}",
        s.position_m
    );
    assert!(s.v_base.lin.norm() < 1e-9 && s.v_base.ang.norm() < 1e-9);
}

#[test]
fn a_vehicle_with_its_rotors_off_falls_and_crashes_with_a_report() {
    let v = load("hexa-arm3").unwrap();
    let mut data = Data::new(&v);
    let mut s = FloatingState::at_rest(&v, Vec3::new(0.0, 0.0, 1.0));
    let input = StepInput::uniform(&v, 0.0);
    fly(&v, &mut data, &mut s, &input, 2000, true);
    let reason = s.status.reason().expect("it stopped").to_string();
    assert!(reason.contains("touched the ground"), "{reason}");
    // Free fall from 1 m: the gripper (0.31 m below the base) lands after sqrt(2 (1 - 0.31) / g).
    let t_expected = (2.0 * (1.0 - 0.31) / 9.81f64).sqrt();
    let t = match s.status {
        qms::plant::SimStatus::Crashed { time_s, .. } => time_s,
        ref other => panic!("{other:?}"),
    };
    assert!(
        (t - t_expected).abs() < 0.02,
        "crashed at {t} s, expected about {t_expected} s"
    );
}

#[test]
fn saturated_commands_and_a_nan_command_stay_within_the_rotor_limits() {
    let v = load("x8-arm6").unwrap();
    let mut data = Data::new(&v);
    let mut s = FloatingState::at_rest(&v, Vec3::new(0.0, 0.0, 5.0));
    let mut input = StepInput::uniform(&v, 1e6);
    input.rotor_speed_commands_rad_s[3] = f64::NAN;
    input.joint_efforts = vec![1e9; v.joint_count()];
    step(
        &v,
        &mut data,
        &mut s,
        &input,
        1e-3,
        StepOptions { motor_lag: false },
    );
    assert!(s.status.is_running());
    for (w, r) in s.rotor_speeds_rad_s.iter().zip(&v.rotors) {
        assert!(*w >= 0.0 && *w <= r.max_speed_rad_s);
    }
    assert_eq!(s.rotor_speeds_rad_s[3], 0.0);
}

#[test]
fn the_parameter_file_and_the_vehicle_file_give_the_same_paper_vehicle() {
    let from_params = qms::vehicle::paper::from_params(&Params::default());
    let from_files = load("paper").unwrap();
    let d = qms::vehicle::paper::difference(&from_params, &from_files).expect("the same structure");
    assert!(d < 1e-15, "the two differ by {d:e}");
    assert!(qms::vehicle::paper::is_paper(&from_files));
    for other in ["hexa-arm3", "quad-small", "hexa-tilted"] {
        assert!(
            !qms::vehicle::paper::is_paper(&load(other).unwrap()),
            "{other}"
        );
    }
    // A heavier body is not the paper's.
    let mut p = Params::default();
    p.quadrotor.mass_kg = 1.1;
    assert!(!qms::vehicle::paper::is_paper(
        &qms::vehicle::paper::from_params(&p)
    ));
}

#[test]
fn a_push_changes_the_momentum_by_its_impulse_and_wind_carries_the_vehicle_downwind() {
    use qms::articulated::state::AirInput;
    let mut v = free(load("hexa-arm3").unwrap(), false);
    v.body_drag_n_s2_m2 = Vec3::zeros();
    for r in &mut v.rotors {
        r.rotor_drag_coefficient = 0.0;
    }
    let mut data = Data::new(&v);
    let mut s = moving(&v, 5);
    let p0 = accounts(&v, &mut data, &s).linear_momentum;
    let mut input = StepInput::uniform(&v, 0.0);
    let push = Vec3::new(1.5, -0.5, 2.0);
    input.air = Some(AirInput {
        wind_world_m_s: Vec3::new(5.0, 0.0, 0.0),
        push_world_n: push,
    });
    fly(&v, &mut data, &mut s, &input, 1000, false);
    let p1 = accounts(&v, &mut data, &s).linear_momentum;
    assert!((p1 - p0 - push * 1.0).norm() < 1e-9, "{:?}", p1 - p0);
    // With drag, a vehicle at rest in a 4 m/s wind drifts downwind, slower than the wind.
    let v = free(load("quad-small").unwrap(), false);
    let mut data = Data::new(&v);
    let mut s = FloatingState::at_rest(&v, Vec3::new(0.0, 0.0, 10.0));
    let mut input = StepInput::uniform(&v, 0.0);
    input.air = Some(AirInput {
        wind_world_m_s: Vec3::new(0.0, 4.0, 0.0),
        push_world_n: Vec3::zeros(),
    });
    fly(&v, &mut data, &mut s, &input, 5000, false);
    let vel = s.world_from_base().rotation * s.v_base.lin;
    assert!(vel.y > 0.5 && vel.y < 4.0 && vel.x.abs() < 1e-9, "{vel:?}");
}

#[test]
fn a_pick_keeps_the_momentum_of_the_vehicle_and_the_payload() {
    use qms::articulated::state::{pick, place};
    for name in ["hexa-arm3", "x8-arm6", "paper"] {
        let v = free(load(name).unwrap(), true);
        let mut data = Data::new(&v);
        let mut s = moving(&v, 11);
        let before = accounts(&v, &mut data, &s);
        pick(&v, &mut data, &mut s, 0.3).unwrap();
        let after = accounts(&v, &mut data, &s);
        // The payload was at rest: the world momentum of the vehicle alone before is that of the
        // vehicle with the payload after, linear and angular (about the world origin).
        assert!(
            (after.linear_momentum - before.linear_momentum).norm() < 1e-12,
            "{name}"
        );
        assert!(
            (after.angular_momentum - before.angular_momentum).norm() < 1e-11,
            "{name}"
        );
        // An inelastic capture loses kinetic energy, never gains it.
        assert!(after.kinetic_j <= before.kinetic_j + 1e-12, "{name}");
        assert!((after.com_m - before.com_m).norm() > 0.0);
        assert!(
            pick(&v, &mut data, &mut s, 0.1).is_err(),
            "one payload at a time"
        );
        // Flying on with it, energy is kept; placing it keeps the velocity.
        let e0 = accounts(&v, &mut data, &s).total_j();
        let input = StepInput::uniform(&v, 0.0);
        fly(&v, &mut data, &mut s, &input, 500, false);
        let e1 = accounts(&v, &mut data, &s).total_j();
        assert!(
            (e1 - e0).abs() < 1e-7 * e0.abs().max(1.0),
            "{name}: {e0} -> {e1}"
        );
        let v_before = s.v_base;
        assert_eq!(place(&mut s), 0.3);
        assert_eq!(s.v_base, v_before);
    }
    assert!(
        pick(
            &load("paper").unwrap(),
            &mut Data::new(&load("paper").unwrap()),
            &mut FloatingState::at_rest(&load("paper").unwrap(), Vec3::zeros()),
            f64::NAN
        )
        .is_err()
    );
}

#[test]
fn a_failed_rotor_gives_no_thrust_and_its_neighbours_turn_the_vehicle() {
    // hexa-arm3 at its hover speed with rotor 1 (on +x, ccw) at 0 effectiveness: the thrust is
    // five sixths of the weight, and the vehicle tips towards the lost rotor's side.
    let v = load("hexa-arm3").unwrap();
    let w = v.uniform_hover_speed_rad_s().unwrap();
    let speeds = vec![w; 6];
    let mut e = vec![1.0; 6];
    let sound = rotor_wrench(&v, &speeds, &e, &Vec3::zeros());
    e[0] = 0.0;
    let failed = rotor_wrench(&v, &speeds, &e, &Vec3::zeros());
    let one = v.rotors[0].thrust_coefficient_n_s2 * w * w;
    assert!((sound.lin.z - failed.lin.z - one).abs() < 1e-12);
    assert!((failed.lin.z / sound.lin.z - 5.0 / 6.0).abs() < 1e-12);
    // Rotor 1 at (0.215, 0, 0.03): losing it leaves a moment -(r x F) = (0, +0.215 F, 0), and
    // its ccw drag moment -km w^2 about z is gone, so z's moment rises by km w^2.
    let dm = failed.ang - sound.ang;
    assert!(
        (dm.y - 0.215 * one).abs() < 1e-12 && dm.x.abs() < 1e-12,
        "{dm:?}"
    );
    assert!((dm.z - v.rotors[0].moment_coefficient_n_m_s2 * w * w).abs() < 1e-12);
    // Flown: the vehicle pitches towards the failed rotor (positive pitch rate about y).
    let mut data = Data::new(&v);
    let mut s = FloatingState::at_rest(&v, Vec3::new(0.0, 0.0, 20.0));
    let mut input = StepInput::uniform(&v, w);
    input.effectiveness[0] = 0.0;
    fly(&v, &mut data, &mut s, &input, 200, false);
    assert!(s.v_base.ang.y > 0.1, "{:?}", s.v_base.ang);
}

/// The paper's fast path (`Plant`, the closed-form tree in body coordinates) and the vehicle
/// file read into the general algorithms.
fn paper_paths() -> (Plant, Vehicle) {
    (
        Plant::new(Params::default()).unwrap(),
        load("paper").unwrap(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn the_paper_vehicle_file_gives_the_fast_paths_accelerations(
        quat in prop::array::uniform4(-1.0f64..1.0),
        theta1 in 0.0f64..std::f64::consts::PI,
        theta2 in -1.5f64..1.5,
        u in prop::array::uniform8(-3.0f64..3.0),
        speeds in prop::array::uniform4(0.0f64..838.0),
        torques in prop::array::uniform2(-0.6f64..0.6),
    ) {
        prop_assume!(quat.iter().map(|x| x * x).sum::<f64>() > 1e-3);
        let (plant, v) = paper_paths();
        let r = rotation_from_quat(&quat_normalized(&quat));
        let fast = plant
            .multibody
            .forward_dynamics_body(&r, [theta1, theta2], &u, |m, _| plant.rotors.body_wrench(&speeds, &m.ang), torques, 0.0)
            .unwrap();
        let mut data = Data::new(&v);
        let v_base = articulated::motion_from_six(&u[..6]);
        let wrench = rotor_wrench(&v, &speeds, &[1.0; 4], &v_base.ang);
        let mut tau = articulated::force_to_six(&wrench).to_vec();
        tau.extend_from_slice(&torques);
        articulated::forward_dynamics(&v, &mut data, &Pose::new(r, Vec3::zeros()), &[theta1, theta2], &v_base, &u[6..], &tau).unwrap();
        let scale = fast.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        for k in 0..8 {
            prop_assert!((data.acc[k] - fast[k]).abs() <= 1e-12 * scale, "coordinate {}: general {} fast {}", k, data.acc[k], fast[k]);
        }
    }
}
