//! Controllers a user registers: known by name everywhere, refused when their name or period
//! is wrong, and a panic or a NaN in one ends its run with its name, nothing else.

use qms::control::{
    Command, ControlInput, ControlLaw, ControlStep, ControllerKind, ControllerState,
    CustomController, GainInfo, register,
};
use qms::interactive::{Input, Session};
use qms::plant::SimStatus;
use qms::scenario::Scenario;
use std::sync::Arc;

/// A law that misbehaves after `after_s`: it panics, or commands NaN.
#[derive(Debug)]
struct Misbehaving {
    name: &'static str,
    after_s: f64,
    panics: bool,
}

impl ControlLaw for Misbehaving {
    fn name(&self) -> &str {
        self.name
    }
    fn initial_state(&self) -> ControllerState {
        ControllerState::new(0u64)
    }
    fn step(&self, state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        *state.get_or_reset(|| 0u64) += 1;
        let late = input.time_s >= self.after_s;
        if late && self.panics {
            panic!("out of ideas at {:.1} s", input.time_s);
        }
        let weight = input.cascade.nominal_mass_kg * input.cascade.gravity_m_s2;
        ControlStep::of(Command::ThrustAttitude {
            thrust_n: if late { f64::NAN } else { weight },
            attitude_rad: [0.0, 0.0, 0.0],
            joint_torques_nm: [0.0; 2],
        })
    }
}

fn registered(name: &'static str, panics: bool) -> ControllerKind {
    register(CustomController {
        law: Arc::new(Misbehaving {
            name,
            after_s: 0.5,
            panics,
        }),
        period_s: 0.001,
    })
    .unwrap()
}

#[test]
fn a_registered_controller_is_known_by_name_and_flies() {
    let kind = registered("steady-a", false);
    assert_eq!(ControllerKind::parse("steady-a"), Some(kind));
    assert!(ControllerKind::all().contains(&kind));
    assert!(ControllerKind::names().contains("steady-a"));
    // Written and read as its name (links, recordings, sweep rows).
    let json = serde_json::to_string(&kind).unwrap();
    assert_eq!(json, "\"steady-a\"");
    assert_eq!(serde_json::from_str::<ControllerKind>(&json).unwrap(), kind);
    let sim = Scenario::paper().simulation(kind, None);
    let mut s = sim.initial();
    let mut nothing = |_: &qms::simulation::Sample, _: &[qms::simulation::EventRecord]| {};
    for _ in 0..400 {
        sim.step(&mut s, None, &mut nothing);
    }
    assert!(s.plant.status.is_running());
    assert_eq!(
        s.controller.get::<u64>(),
        Some(&400),
        "its own state, stepped each period"
    );
}

#[test]
fn bad_names_and_periods_are_refused() {
    let law = |name: &'static str| -> Arc<dyn ControlLaw> {
        Arc::new(Misbehaving {
            name,
            after_s: 1.0,
            panics: false,
        })
    };
    for (name, period_s, want) in [
        ("ric", 0.001, "taken by a built-in"),
        ("all", 0.001, "taken by a built-in"),
        ("My Law", 0.001, "lower case letters"),
        ("", 0.001, "lower case letters"),
        ("fine-name", 0.0, "period_s must be a positive number"),
        ("fine-name", f64::NAN, "period_s must be a positive number"),
    ] {
        let e = register(CustomController {
            law: law(name),
            period_s,
        })
        .unwrap_err();
        assert!(e.contains(want), "{name} {period_s}: {e}");
    }
    registered("twice", false);
    let e = register(CustomController {
        law: law("twice"),
        period_s: 0.001,
    })
    .unwrap_err();
    assert!(e.contains("already registered"), "{e}");
}

#[test]
fn a_panic_or_a_nan_ends_that_run_named() {
    for (name, panics, want) in [
        (
            "panicky",
            true,
            "the controller `panicky` panicked: out of ideas at 0.5 s",
        ),
        (
            "nan-thrust",
            false,
            "the controller `nan-thrust` commanded thrust = NaN",
        ),
    ] {
        let kind = registered(name, panics);
        let sim = Scenario::paper().simulation(kind, None);
        let mut s = sim.initial();
        let mut nothing = |_: &qms::simulation::Sample, _: &[qms::simulation::EventRecord]| {};
        for _ in 0..1000 {
            sim.step(&mut s, None, &mut nothing);
        }
        match &s.plant.status {
            SimStatus::Diverged { time_s, reason } => {
                assert!(reason.contains(want), "{reason}");
                assert!((time_s - 0.5).abs() < 0.002, "{time_s}");
            }
            other => panic!("{name}: expected a divergence, got {other:?}"),
        }
        // The next run of the same controller starts afresh and flies to 0.5 s again.
        let mut again = sim.initial();
        for _ in 0..100 {
            sim.step(&mut again, None, &mut nothing);
        }
        assert!(again.plant.status.is_running());
    }
}

/// A hover law with one declared gain: its thrust over the weight.
#[derive(Debug)]
struct Tunable {
    thrust_ratio: f64,
}

impl ControlLaw for Tunable {
    fn name(&self) -> &str {
        "tunable"
    }
    fn initial_state(&self) -> ControllerState {
        ControllerState::new(())
    }
    fn step(&self, _: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        let weight = input.cascade.nominal_mass_kg * input.cascade.gravity_m_s2;
        ControlStep::of(Command::ThrustAttitude {
            thrust_n: self.thrust_ratio * weight,
            attitude_rad: [0.0, 0.0, 0.0],
            joint_torques_nm: [0.0; 2],
        })
    }
    fn gains(&self) -> Vec<GainInfo> {
        vec![GainInfo {
            name: "thrust_ratio".into(),
            value: self.thrust_ratio,
            help: "thrust over the nominal weight".into(),
            min: 0.0,
            max: 2.0,
        }]
    }
    fn with_gain(&self, name: &str, value: f64) -> Result<Arc<dyn ControlLaw>, String> {
        match name {
            "thrust_ratio" if (0.0..=2.0).contains(&value) => Ok(Arc::new(Tunable {
                thrust_ratio: value,
            })),
            "thrust_ratio" => Err(format!("thrust_ratio must be in [0, 2], got {value}")),
            _ => Err(format!("no gain `{name}`")),
        }
    }
}

#[test]
fn declared_gains_are_edited_live_journaled_and_reset() {
    let kind = register(CustomController {
        law: Arc::new(Tunable { thrust_ratio: 1.0 }),
        period_s: 0.001,
    })
    .unwrap();
    let mut s = Session::new(Scenario::paper());
    s.switch_controller(kind);
    assert_eq!(s.focused().sim.controller.declared_gains()[0].value, 1.0);
    s.set_declared_gain(kind, "thrust_ratio", 1.2).unwrap();
    assert_eq!(s.focused().sim.controller.declared_gains()[0].value, 1.2);
    assert!(s.journal().iter().any(|e| matches!(
        &e.input,
        Input::DeclaredGain { name, value, .. } if name == "thrust_ratio" && *value == 1.2
    )));
    // More thrust than weight: it climbs.
    let z0 = s.focused().state.plant.q[2];
    for _ in 0..500 {
        s.step_once();
    }
    assert!(s.focused().state.plant.q[2] > z0 + 0.1);
    let e = s.set_declared_gain(kind, "thrust_ratio", 3.0).unwrap_err();
    assert!(e.contains("must be in [0, 2]"), "{e}");
    let e = s.set_declared_gain(kind, "nope", 1.0).unwrap_err();
    assert!(e.contains("no gain `nope`"), "{e}");
    s.reset_gains();
    assert_eq!(s.focused().sim.controller.declared_gains()[0].value, 1.0);
}
