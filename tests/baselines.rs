//! The baseline controllers beside RIC: the geometric tracking controller on SE(3) (`se3`) and
//! the cascaded PID (`pid`). Each tracks the paper scenario and survives a steady wind; the
//! geometric controller's attitude converges from far away; every built-in controller's
//! state is restored exactly; a command that is not a number ends the run, named.

use qms::control::ControllerKind;
use qms::frames::world_from_body_rotation;
use qms::kinematics::idx;
use qms::plant::SimStatus;
use qms::run::{metrics, run};
use qms::scenario::{Scenario, ScenarioFile};
use qms::simulation::{Recorder, Sample};

const BASELINES: [ControllerKind; 2] = [ControllerKind::Se3, ControllerKind::Pid];

/// A recorder that keeps nothing.
fn nothing() -> impl Recorder {
    |_: &Sample, _: &[qms::simulation::EventRecord]| {}
}

#[test]
fn the_baselines_track_the_paper_scenario() {
    let sc = Scenario::paper();
    for kind in BASELINES {
        let rec = run(&sc.simulation(kind, None), false);
        assert_eq!(rec.status, SimStatus::Running, "{kind:?} completes");
        assert_eq!(rec.events.len(), 2, "{kind:?}: the pick and the place");
        assert!(
            rec.events.iter().all(|e| e.error.is_none()),
            "{kind:?}: {:?}",
            rec.events
        );
        let m = metrics(&sc, &rec);
        // Measured: well under 0.1 mm for both (their integrals remove the steady error).
        assert!(
            m.hold_ee_position_error_max_m < 0.02,
            "{kind:?}: hold-phase end-effector error {} m",
            m.hold_ee_position_error_max_m
        );
    }
}

#[test]
fn the_baselines_survive_a_steady_wind() {
    let mut file = ScenarioFile::parse(qms::scenario::PAPER_SCENARIO, None).unwrap();
    file.disturbances_mut().set_mean_wind([2.0, 0.0, 0.0]);
    let sc = Scenario::check(file).unwrap();
    for kind in BASELINES {
        let rec = run(&sc.simulation(kind, None), false);
        assert_eq!(
            rec.status,
            SimStatus::Running,
            "{kind:?} completes in a 2 m/s wind"
        );
        assert!(
            rec.events.iter().all(|e| e.error.is_none()),
            "{kind:?}: {:?}",
            rec.events
        );
        let m = metrics(&sc, &rec);
        assert!(
            m.hold_ee_position_error_max_m < 0.02,
            "{kind:?} in a 2 m/s wind: hold-phase error {} m",
            m.hold_ee_position_error_max_m
        );
    }
}

/// The angle between the body's attitude and the one the controller asks for, rad.
fn attitude_error_rad(s: &qms::simulation::SimState) -> f64 {
    let q = &s.plant.q;
    let r = world_from_body_rotation(q[idx::PHI], q[idx::THETA], q[idx::PSI]);
    let [phi_d, theta_d] = s.output.attitude_desired_rad;
    let desired = world_from_body_rotation(phi_d, theta_d, s.setpoint.q6[3].pos);
    // The rotation angle of R_d^T R, from its trace.
    let cos = (((desired.transpose() * r).trace() - 1.0) / 2.0).clamp(-1.0, 1.0);
    qms::math::acos(cos)
}

#[test]
fn the_geometric_controller_recovers_from_a_150_degree_attitude_error() {
    let mut file = ScenarioFile::parse(qms::scenario::PAPER_SCENARIO, None).unwrap();
    // High enough that the fall while upside down hits nothing, and the position loop
    // slowed right down: the desired attitude stays level while the attitude recovers.
    file.start.position_m = [0.0, 0.0, 40.0];
    file.se3.k_x = 1e-6;
    file.se3.k_v = 1e-6;
    file.se3.k_i = 0.0;
    let sc = Scenario::check(file).unwrap();
    let sim = sc.simulation(ControllerKind::Se3, None);
    let mut start = sim.start.clone();
    start.q[idx::PHI] = 150f64.to_radians();
    let mut s = sim.initial_state(start);
    let mut rec = nothing();
    sim.step(&mut s, None, &mut rec);
    let first = attitude_error_rad(&s);
    assert!(first > 140f64.to_radians(), "starts far away: {first}");
    let mut largest_late = 0.0f64;
    for step in 1..3000 {
        sim.step(&mut s, None, &mut rec);
        if step >= 1000 {
            largest_late = largest_late.max(attitude_error_rad(&s));
        }
    }
    assert!(s.plant.status.is_running(), "{:?}", s.plant.status);
    assert!(
        largest_late < 1f64.to_radians(),
        "within 1 degree from 1 s on: {} deg",
        largest_late.to_degrees()
    );
}

#[test]
fn every_controller_restores_its_state_exactly() {
    let sc = Scenario::paper();
    for kind in ControllerKind::ALL {
        let sim = sc.simulation(kind, None);
        let mut s = sim.initial();
        let mut rec = nothing();
        // Into the first move (5 s), where every law's state is busy.
        for _ in 0..6000 {
            sim.step(&mut s, None, &mut rec);
        }
        let snapshot = s.clone();
        assert_eq!(snapshot, s);
        for _ in 0..1000 {
            sim.step(&mut s, None, &mut rec);
        }
        let mut again = snapshot.clone();
        for _ in 0..1000 {
            sim.step(&mut again, None, &mut rec);
        }
        assert_eq!(
            again, s,
            "{kind:?}: the same future from the restored state"
        );
        assert_ne!(again, snapshot, "{kind:?}: the state moved");
    }
}

#[test]
fn a_controller_that_commands_nan_ends_the_run_named() {
    let sc = Scenario::paper();
    let mut sim = sc.simulation(ControllerKind::Se3, None);
    sim.controller.se3.k_x = f64::NAN;
    let mut s = sim.initial();
    let mut rec = nothing();
    for _ in 0..10 {
        sim.step(&mut s, None, &mut rec);
    }
    match &s.plant.status {
        SimStatus::Diverged { reason, .. } => {
            assert!(reason.contains("`se3`"), "{reason}");
            assert!(reason.contains("NaN"), "{reason}");
        }
        other => panic!("expected a divergence, got {other:?}"),
    }
}
