//! The example controller flies the paper scenario: registered, it is known by name, it
//! completes the run with the pick and the place, and it holds the gripper within 5 cm.

use qms::control::{ControllerKind, register};
use qms::plant::SimStatus;
use qms::run::{metrics, run};
use qms::scenario::Scenario;

#[test]
fn hover_pd_flies_the_paper_scenario() {
    let kind = register(own_controller::controller()).expect("registers");
    assert_eq!(ControllerKind::parse("hover-pd"), Some(kind));
    assert!(
        register(own_controller::controller()).is_err(),
        "a name is registered once"
    );
    let sc = Scenario::paper();
    let rec = run(&sc.simulation(kind, None), false);
    assert_eq!(rec.status, SimStatus::Running, "the run completes");
    assert_eq!(rec.events.len(), 2);
    assert!(
        rec.events.iter().all(|e| e.error.is_none()),
        "{:?}",
        rec.events
    );
    let m = metrics(&sc, &rec);
    assert_eq!(m.controller, "hover-pd");
    // Measured 34.9 mm: a PD keeps a steady error while it carries the payload it is not
    // told about (RIC 7.3 mm, the integrating se3 and pid 0.01 mm).
    assert!(
        m.hold_ee_position_error_max_m < 0.05,
        "hold-phase error {} m",
        m.hold_ee_position_error_max_m
    );
}
