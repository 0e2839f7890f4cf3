//! The paper's vehicle flown in closed loop on the general path (`articulated`) against the
//! closed-form fast path (`plant`), over the whole 100 s paper scenario: each controller sees
//! the general plant's state (its quaternion read as Z-Y-X Euler angles, its velocity as Euler
//! rates), picks and places the payload when the scenario does, and its commands drive the
//! general plant; the end effector stays within 1e-9 m of the fast path's run for ric, se3 and
//! pid. FMRLC and the direct fuzzy controller are measured and printed (their flights are
//! sensitive to the last bits: docs/control.md).

use qms::articulated::Data;
use qms::articulated::state::{FloatingState, StepInput, StepOptions, pick, place, step};
use qms::control::ControllerKind;
use qms::frames::{
    Vec3, euler_zyx_from_rotation, jv_inverse, quat_from_rotation, world_from_body_rotation,
};
use qms::kinematics::{Q, idx};
use qms::scenario::Scenario;
use qms::simulation::{EventRecord, Sample};
use qms::vehicle::Vehicle;
use qms::vehicle::builtin::load;

/// The general state as the fast path's `q` and `dq`.
fn to_euler(s: &FloatingState) -> (Q, Q) {
    let r = s.world_from_base().rotation;
    let eta = euler_zyx_from_rotation(&r);
    let vel = r * s.v_base.lin;
    let deta = jv_inverse(eta.x, eta.y) * s.v_base.ang;
    (
        [
            s.position_m.x,
            s.position_m.y,
            s.position_m.z,
            eta.x,
            eta.y,
            eta.z,
            s.q[0],
            s.q[1],
        ],
        [
            vel.x, vel.y, vel.z, deta.x, deta.y, deta.z, s.dq[0], s.dq[1],
        ],
    )
}

/// The fast path's state as the general one.
fn from_euler(v: &Vehicle, q: &Q, dq: &Q, payload_kg: f64) -> FloatingState {
    let r = world_from_body_rotation(q[idx::PHI], q[idx::THETA], q[idx::PSI]);
    let mut s = FloatingState::at_rest(v, Vec3::new(q[0], q[1], q[2]));
    s.quat_wxyz = quat_from_rotation(&r);
    let jv = qms::frames::jv(q[idx::PHI], q[idx::THETA]);
    s.v_base.lin = r.transpose() * Vec3::new(dq[0], dq[1], dq[2]);
    s.v_base.ang = jv * Vec3::new(dq[3], dq[4], dq[5]);
    s.q = vec![q[6], q[7]];
    s.dq = vec![dq[6], dq[7]];
    s.payload_kg = payload_kg;
    s
}

/// The largest distance between the two paths' end effectors over the run, m.
fn gap(kind: ControllerKind) -> f64 {
    let sc = Scenario::paper();
    let sim = sc.simulation(kind, None);
    let vehicle = load("paper").unwrap();
    let mut data = Data::new(&vehicle);
    let mut fast = sim.initial();
    let mut hybrid = sim.initial();
    let mut general = from_euler(&vehicle, &hybrid.plant.q, &hybrid.plant.dq, 0.0);
    let mut nothing = |_: &Sample, _: &[EventRecord]| {};
    let steps = (sc.file.duration_s / sim.plant_dt_s).round() as u64;
    let mut worst = 0.0f64;
    let ee = |q: &Q| sim.plant.multibody.geometry.forward(q).position;
    for _ in 0..steps {
        sim.step(&mut fast, None, &mut nothing);
        // The hybrid: the controller and the events on the general plant's state.
        let (q, dq) = to_euler(&general);
        hybrid.plant.q = q;
        hybrid.plant.dq = dq;
        let held_before = hybrid.plant.payload_kg;
        sim.step(&mut hybrid, None, &mut nothing);
        let held_after = hybrid.plant.payload_kg;
        if held_after > held_before {
            pick(&vehicle, &mut data, &mut general, held_after).unwrap();
        } else if held_after < held_before {
            place(&mut general);
        }
        let mut input = StepInput::uniform(&vehicle, 0.0);
        input.rotor_speed_commands_rad_s = hybrid.mixer_output.speeds_rad_s.to_vec();
        input.joint_efforts = hybrid.output.joint_torques_nm.to_vec();
        step(
            &vehicle,
            &mut data,
            &mut general,
            &input,
            sim.plant_dt_s,
            StepOptions { motor_lag: false },
        );
        assert!(general.status.is_running() && fast.plant.status.is_running());
        let (qg, _) = to_euler(&general);
        let (a, b) = (ee(&fast.plant.q), ee(&qg));
        worst = worst.max((Vec3::from(a) - Vec3::from(b)).norm());
    }
    assert_eq!(fast.event_log.len(), hybrid.event_log.len());
    worst
}

#[test]
fn the_general_path_flies_the_paper_scenario_as_the_fast_path_does() {
    for kind in [
        ControllerKind::Ric,
        ControllerKind::Se3,
        ControllerKind::Pid,
    ] {
        let g = gap(kind);
        eprintln!("{kind:?}: the end effectors at most {g:e} m apart over 100 s");
        assert!(
            g <= 1e-9,
            "{kind:?}: the general path's end effector strays {g:e} m from the fast path's"
        );
    }
}

#[test]
#[ignore = "a measurement (FMRLC and the direct fuzzy controller move with the last bits): cargo test --test vehicles -- --ignored"]
fn the_fuzzy_controllers_on_the_general_path_measured() {
    for kind in [ControllerKind::Fmrlc, ControllerKind::Dflc] {
        eprintln!(
            "{kind:?}: the end effectors at most {:e} m apart over 100 s",
            gap(kind)
        );
    }
}
