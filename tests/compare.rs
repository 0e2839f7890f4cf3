//! Compare mode in the core (`interactive::Session` with several vehicles): the compared
//! vehicles fly exactly as a single-vehicle session of their controller would (lockstep
//! changes nothing about the physics), meet the same disturbances and the same push by hand,
//! and one crashing leaves the others flying.

use qms::control::ControllerKind;
use qms::disturbance::PushPoint;
use qms::interactive::Session;
use qms::scenario::Scenario;

fn alone(kind: ControllerKind) -> Session {
    let mut sc = Scenario::paper();
    sc.controller = kind;
    Session::new(sc)
}

/// The same scripted 20 s (a target move at 3 s, a pick attempt at 12 s) for a session.
fn script(s: &mut Session) {
    for step in 0..20_000 {
        if step == 3000 {
            assert!(s.preview_target([0.5, -0.4, 1.1], [0.1, 0.0, 0.4]));
            s.commit_target().unwrap();
        }
        if step == 12_000 {
            let _ = s.pick();
        }
        s.step_once();
    }
}

#[test]
fn compared_vehicles_fly_bit_for_bit_as_alone() {
    let mut both = Session::new(Scenario::paper());
    both.set_compare(&[ControllerKind::Ric, ControllerKind::Fmrlc])
        .unwrap();
    assert_eq!(both.vehicles.len(), 2);
    script(&mut both);
    for kind in [ControllerKind::Ric, ControllerKind::Fmrlc] {
        let mut one = alone(kind);
        script(&mut one);
        let v = both.vehicles.iter().find(|v| v.kind == kind).unwrap();
        assert!(v.running(), "{kind:?}");
        assert_eq!(v.state.plant, one.focused().state.plant, "{kind:?}");
        assert_eq!(
            v.state.controller,
            one.focused().state.controller,
            "{kind:?}"
        );
    }
    // They did fly differently.
    assert_ne!(
        both.vehicles[0].state.plant.q,
        both.vehicles[1].state.plant.q
    );
}

#[test]
fn compared_vehicles_meet_the_same_wind_and_the_same_push() {
    let mut s = Session::new(Scenario::paper());
    s.set_compare(&ControllerKind::ALL).unwrap();
    s.set_wind([2.0, 1.0, 0.0]).unwrap();
    s.set_turbulence(Some(15.4)).unwrap();
    for _ in 0..3000 {
        s.step_once();
    }
    let winds: Vec<[f64; 3]> = s
        .vehicles
        .iter()
        .map(|v| v.sim.air(&v.state).wind_m_s)
        .collect();
    assert!(winds.iter().all(|w| *w == winds[0]), "{winds:?}");
    assert!(
        (winds[0][0] - 2.0).abs() > 1e-6,
        "the turbulence is on: {winds:?}"
    );
    // A push by hand on the focused vehicle: every vehicle feels its force.
    let q = s.focused().state.plant.q;
    s.hold_push(PushPoint::EndEffector, [q[0] + 0.3, q[1], q[2] - 0.3]);
    s.step_once();
    let forces: Vec<[f64; 3]> = s
        .vehicles
        .iter()
        .map(|v| v.sim.air(&v.state).total_push_n())
        .collect();
    // The others hold the force of the focused vehicle's spring at the step's start.
    let focused = s.focus;
    let hand = s.vehicles[(focused + 1) % 3]
        .state
        .disturbance
        .as_ref()
        .unwrap()
        .hand_force
        .unwrap();
    assert_eq!(hand.0, PushPoint::EndEffector);
    assert!(hand.1[0] > 1.0, "{hand:?}");
    for (i, f) in forces.iter().enumerate() {
        if i != focused {
            assert_eq!(*f, hand.1);
        }
    }
    s.release_push();
    assert!(
        s.vehicles
            .iter()
            .all(|v| v.sim.air(&v.state).total_push_n() == [0.0; 3])
    );
}

#[test]
fn one_vehicle_crashing_leaves_the_others_flying() {
    let mut s = Session::new(Scenario::paper());
    s.set_compare(&ControllerKind::ALL).unwrap();
    let ric = s
        .vehicles
        .iter()
        .position(|v| v.kind == ControllerKind::Ric)
        .unwrap();
    s.focus_on(ric);
    s.set_ric_gain(2, "kd", 1e6).unwrap();
    for _ in 0..30_000 {
        s.step_once();
    }
    assert!(!s.vehicles[ric].running());
    for (i, v) in s.vehicles.iter().enumerate() {
        if i != ric {
            assert!(v.running(), "{:?}: {:?}", v.kind, v.state.plant.status);
        }
    }
    assert!(s.any_running());
    // Reset brings every vehicle back, each with its controller.
    s.reset();
    assert_eq!(s.vehicles.len(), ControllerKind::ALL.len());
    assert!(s.vehicles.iter().all(|v| v.running() && v.state.steps == 0));
}

#[test]
fn compare_later_splits_the_vehicles_off_the_same_instant() {
    let mut s = Session::new(Scenario::paper());
    for _ in 0..6000 {
        s.step_once();
    }
    let at = s.focused().state.plant.clone();
    s.set_compare(&[ControllerKind::Ric, ControllerKind::Dflc])
        .unwrap();
    assert_eq!(s.vehicles.len(), 2);
    for v in &s.vehicles {
        assert_eq!(v.state.plant, at);
    }
    assert!(s.message.contains("comparing RIC, DFLC"), "{}", s.message);
    assert!(s.set_compare(&[]).is_err());
    s.set_compare(&[ControllerKind::Dflc]).unwrap();
    assert!(!s.comparing() && s.focused().kind == ControllerKind::Dflc);
}

/// The scoreboard's numbers are `qms run`'s metrics: the session's window metrics after 30 s
/// equal the metrics accumulator fed the headless run's samples at the same instants.
#[test]
fn the_scoreboard_is_qms_runs_metrics_for_the_same_window() {
    use qms::run::{MetricsAccumulator, Sample, run_from};
    use qms::simulation::EventRecord;
    let sc = Scenario::paper();
    let mut s = Session::new(sc.clone());
    s.set_compare(&[ControllerKind::Ric, ControllerKind::Fmrlc])
        .unwrap();
    for _ in 0..30_000 {
        s.step_once();
    }
    for v in &s.vehicles {
        let mut sim = sc.simulation(v.kind, None);
        sim.log_every = 20;
        let mut samples: Vec<Sample> = Vec::new();
        let mut keep = |x: &Sample, _: &[EventRecord]| samples.push(*x);
        let outcome = run_from(&sim, sim.initial(), 30_000, false, &mut keep);
        let window: Vec<Sample> = v.history.samples.iter().copied().collect();
        // The window holds the last 30 s: the headless run's samples from its first instant.
        let samples: Vec<Sample> = samples
            .into_iter()
            .filter(|x| x.time_s >= window[0].time_s && x.time_s <= window[window.len() - 1].time_s)
            .collect();
        assert_eq!(window.len(), samples.len(), "{:?}", v.kind);
        let first_difference = window.iter().zip(&samples).position(|(a, b)| a != b);
        assert_eq!(first_difference, None, "{:?}: the same samples", v.kind);
        let mut acc = MetricsAccumulator::new(&sc);
        for x in &samples {
            acc.add(x, &outcome.events);
        }
        let want = acc.finish(
            v.kind,
            &outcome.status,
            &outcome.mixer_model,
            &outcome.compute,
        );
        assert_eq!(v.window_metrics(), want, "{:?}", v.kind);
        // The pick at 15 s is in the window: its peak is there.
        assert!(want.channels[10].peak_after_pick.is_some());
    }
}
