//! The interactive session (what the app drives): real-time stepping, retargeting,
//! bumpless controller switching, scenario events and the payload object.

use qms::control::ControllerKind;
use qms::frames::Vec3;
use qms::interactive::{MAX_STEPS_PER_ADVANCE, Session};
use qms::scenario::Scenario;

#[test]
fn advance_follows_real_time_and_the_time_scale() {
    let mut s = Session::new(Scenario::paper());
    let steps = s.advance(0.05);
    assert_eq!(steps, 50);
    s.time_scale = 2.0;
    assert_eq!(s.advance(0.05), 100);
    assert!((s.focused().state.plant.time_s - 0.15).abs() < 1e-9);
    // A long stall is bounded (no spiral of death), and paused means no time passes.
    s.time_scale = 10.0;
    assert_eq!(s.advance(10.0), MAX_STEPS_PER_ADVANCE);
    s.playing = false;
    assert_eq!(s.advance(0.1), 0);
}

#[test]
fn a_new_target_is_flown_to_along_a_quintic() {
    let mut s = Session::new(Scenario::paper());
    s.move_duration_s = 4.0;
    assert!(s.preview_target([0.4, -0.3, 1.1], [0.2, -0.1, 0.6]));
    s.commit_target().unwrap();
    // Halfway the end effector is on its way; after the move and 3 s of settling it is there.
    for _ in 0..2000 {
        s.step_once();
    }
    let mid = Vec3::from(s.focused().sim.ee_actual(&s.focused().state).position);
    assert!((mid - Vec3::new(0.4, -0.3, 1.1)).norm() > 0.1);
    for _ in 0..5000 {
        s.step_once();
    }
    let ee = s.focused().sim.ee_actual(&s.focused().state);
    assert!(
        (Vec3::from(ee.position) - Vec3::new(0.4, -0.3, 1.1)).norm() < 0.02,
        "{:?}",
        ee.position
    );
    assert!((ee.gripper_rpy[2] - 0.6).abs() < 0.02);
}

#[test]
fn switching_controllers_does_not_jump_the_commands() {
    let mut s = Session::new(Scenario::paper());
    for _ in 0..6000 {
        s.step_once();
    }
    for kind in [
        ControllerKind::Fmrlc,
        ControllerKind::Dflc,
        ControllerKind::Ric,
        ControllerKind::Se3,
        ControllerKind::Ric,
        ControllerKind::Pid,
        ControllerKind::Se3,
        ControllerKind::Pid,
    ] {
        let before = s.focused().state.output;
        s.switch_controller(kind);
        // The new controller's first output (at most one FMRLC period away).
        for _ in 0..10 {
            s.step_once();
            if s.focused().state.output != before {
                break;
            }
        }
        let after = s.focused().state.output;
        assert!(
            (after.thrust_n - before.thrust_n).abs() < 0.3,
            "{kind:?}: thrust {} -> {}",
            before.thrust_n,
            after.thrust_n
        );
        for k in 0..3 {
            assert!(
                (after.moments_nm[k] - before.moments_nm[k]).abs() < 0.05,
                "{kind:?}: moment {k}: {} -> {}",
                before.moments_nm[k],
                after.moments_nm[k]
            );
        }
        for _ in 0..3000 {
            s.step_once();
        }
        assert!(
            s.focused().state.plant.status.is_running(),
            "{kind:?}: {:?}",
            s.focused().state.plant.status
        );
    }
}

#[test]
fn the_scenario_pick_and_place_move_the_payload_object() {
    let mut s = Session::new(Scenario::paper());
    let rest = s.focused().payload.position_world_m;
    assert!(
        (rest - Vec3::new(1.0, 0.5, 0.5)).norm() < 1e-9,
        "the payload waits at the pick pose"
    );
    while s.focused().state.plant.time_s < 15.5 {
        s.step_once();
    }
    assert!(s.focused().payload.carried);
    assert!(s.message.contains("scenario pick"));
    while s.focused().state.plant.time_s < 65.5 {
        s.step_once();
    }
    assert!(!s.focused().payload.carried);
    assert!(
        (s.focused().payload.position_world_m - Vec3::new(-1.5, 1.0, 0.6)).norm() < 0.03,
        "{}",
        s.focused().payload.position_world_m
    );
    // History keeps its window; the trail is bounded.
    let h = &s.focused().history.samples;
    assert!(
        h.back().unwrap().time_s - h.front().unwrap().time_s <= s.focused().history.window_s + 0.05
    );
    assert!(s.focused().trail.len() <= 500);
}

#[test]
fn gains_are_validated_and_a_crash_is_a_clear_stopped_state() {
    let mut s = Session::new(Scenario::paper());
    assert!(
        s.set_ric_gain(2, "tau_c", 0.0)
            .unwrap_err()
            .contains("must be a finite number > 0")
    );
    assert!(s.set_ric_gain(2, "kp", f64::NAN).is_err());
    assert!(
        s.set_fmrlc_gain(3, "zeta", 1.0)
            .unwrap_err()
            .contains("unknown FMRLC gain")
    );
    // Cut the thrust: Z gains zero and the weight feed-forward cannot hold it alone.
    s.focused_mut().sim.controller.cascade.nominal_mass_kg = 0.0;
    for g in ["kp", "kd", "kp_i", "kd_i", "ki_i"] {
        s.set_ric_gain(2, g, 0.0).unwrap();
    }
    for _ in 0..20_000 {
        s.step_once();
    }
    assert!(!s.focused().state.plant.status.is_running());
    assert!(s.message.starts_with("stopped:"), "{}", s.message);
    s.reset();
    assert!(s.focused().state.plant.status.is_running());
}

/// The live disturbances of the app's panel: wind blows the vehicle downwind, a weak rotor is
/// made up for, noise and delay reach the controller only, a push by hand pulls the vehicle
/// towards the cursor and lets go on release, and a reset returns to the scenario's calm.
#[test]
fn live_disturbances_act_and_reset_with_the_scenario() {
    use qms::disturbance::PushPoint;
    let mut s = Session::new(Scenario::paper());
    for _ in 0..1000 {
        s.step_once();
    }
    let x0 = s.focused().state.plant.q[0];
    s.set_wind([4.0, 0.0, 0.0]).unwrap();
    assert!(s.focused().sim.plant.drag.is_some());
    for _ in 0..2000 {
        s.step_once();
    }
    assert!(
        s.focused().state.plant.q[0] > x0 + 0.01,
        "blown downwind: {}",
        s.focused().state.plant.q[0] - x0
    );
    assert!(s.set_wind([f64::NAN, 0.0, 0.0]).is_err());
    s.set_turbulence(Some(7.7)).unwrap();
    s.gust_now();
    // A slider dragged over many frames: the fault list stays one per rotor.
    for k in 0..10 {
        s.set_rotor_effectiveness(2, 0.9 - 0.02 * k as f64).unwrap();
        s.step_once();
    }
    s.set_rotor_effectiveness(2, 0.7).unwrap();
    assert_eq!(s.rotor_effectiveness(), [1.0, 0.7, 1.0, 1.0]);
    assert_eq!(
        s.focused().sim.disturbances.as_ref().unwrap().faults.len(),
        1
    );
    s.gust_now();
    for _ in 0..2500 {
        s.step_once();
    }
    s.gust_now();
    // The first gust (2 s) is over and dropped; the new one stays.
    assert_eq!(
        s.focused()
            .sim
            .disturbances
            .as_ref()
            .unwrap()
            .wind
            .config
            .gusts
            .len(),
        1
    );
    assert!(s.set_rotor_effectiveness(5, 0.7).is_err());
    s.set_noise_scale(0.5).unwrap();
    s.set_delay_ms(2.0).unwrap();
    assert!((s.delay_ms() - 2.0).abs() < 1e-12 && (s.noise_scale() - 0.5).abs() < 1e-12);
    for _ in 0..1000 {
        s.step_once();
    }
    assert!(
        s.focused().state.plant.status.is_running(),
        "{:?}",
        s.focused().state.plant.status
    );
    // A push by hand: the body pulled 0.3 m towards -Y.
    let q = s.focused().state.plant.q;
    s.hold_push(PushPoint::Body, [q[0], q[1] - 0.3, q[2]]);
    let f = s.applied_force_n();
    assert!(f[1] < -2.0, "pulled towards -Y: {f:?}");
    for _ in 0..500 {
        s.step_once();
    }
    assert!(
        s.focused().state.plant.q[1] < q[1] - 0.02,
        "moved towards the cursor"
    );
    s.release_push();
    assert!(s.held_push().is_none() && s.applied_force_n() == [0.0; 3]);
    // Back to the scenario: no disturbances at all (the paper's model).
    s.reset();
    assert!(s.focused().sim.disturbances.is_none() && s.focused().sim.plant.drag.is_none());
    assert_eq!(s.wind_mean_m_s(), [0.0; 3]);
}

/// The payload's mass is set for every vehicle while it rests, journaled (a replay picks the
/// same mass), refused out of range or while carried.
#[test]
fn the_payload_mass_is_an_input_of_the_run() {
    use qms::control::ControllerKind;
    let mut s = qms::interactive::Session::new(qms::scenario::Scenario::paper());
    s.set_compare(&[ControllerKind::Ric, ControllerKind::Fmrlc])
        .unwrap();
    s.set_payload_mass(0.3).unwrap();
    assert!(s.vehicles.iter().all(|v| v.payload.mass_kg == 0.3));
    assert_eq!(
        s.journal().last().map(|e| e.input.clone()),
        Some(qms::interactive::Input::PayloadMass { mass_kg: 0.3 })
    );
    let e = s.set_payload_mass(0.9).unwrap_err();
    assert!(e.contains("[0.01, 0.5] kg"), "{e}");
    assert!(s.set_payload_mass(f64::NAN).is_err());
    for v in &mut s.vehicles {
        v.payload.carried = true;
    }
    assert!(s.set_payload_mass(0.2).unwrap_err().contains("rests"));
    assert!(s.vehicles.iter().all(|v| v.payload.mass_kg == 0.3));
}

#[test]
fn identified_coefficients_reach_the_mixer_not_the_plant_and_replay() {
    use qms::control::ControllerKind;
    use qms::interactive::Input;
    use qms::scenario::MixerOverride;
    use qms::simulation::MixerModel;
    let mut s = Session::new(Scenario::paper());
    s.set_compare(&[ControllerKind::Ric, ControllerKind::Fmrlc])
        .unwrap();
    let plant = s.focused().sim.plant.rotors.clone();
    assert_eq!(s.mixer_coefficients(), (plant.kf, plant.km));
    // The mixer assumes rotor 1 makes 20% more thrust than it does.
    let mut kf = plant.kf;
    kf[0] *= 1.2;
    let model = MixerOverride {
        thrust_coefficients_n_s2: kf,
        drag_coefficients_n_m_s2: plant.km,
    };
    let demand = (9.0, [0.0, 0.0, 0.0]);
    let before = s.focused().sim.mixer.mix(demand.0, demand.1).speeds_rad_s;
    s.set_mixer(Some(model.clone())).unwrap();
    for v in &s.vehicles {
        assert_eq!(v.sim.plant.rotors, plant, "the plant keeps its own");
        assert!(matches!(v.sim.mixer_model, MixerModel::Given { .. }));
        let after = v.sim.mixer.mix(demand.0, demand.1).speeds_rad_s;
        // A stronger rotor 1 is assumed: it is commanded slower, its partner 3 faster.
        assert!(
            after[0] < before[0] && after[2] > before[2],
            "{after:?} {before:?}"
        );
    }
    assert_eq!(s.mixer_coefficients(), (kf, plant.km));
    assert_eq!(
        s.journal().last().map(|e| e.input.clone()),
        Some(Input::Mixer {
            model: Some(model.clone())
        })
    );
    // Out of range: refused, nothing changes.
    let mut bad = model.clone();
    bad.drag_coefficients_n_m_s2[2] = -1e-7;
    let e = s.set_mixer(Some(bad)).unwrap_err();
    assert!(e.contains("KM3") && e.contains("(0, 0.01]"), "{e}");
    assert_eq!(s.mixer_coefficients(), (kf, plant.km));
    // It flies differently, and a replay of the journal flies the same.
    for _ in 0..2000 {
        s.step_once();
    }
    let mut plain = Session::new(Scenario::paper());
    plain
        .set_compare(&[ControllerKind::Ric, ControllerKind::Fmrlc])
        .unwrap();
    for _ in 0..2000 {
        plain.step_once();
    }
    assert_ne!(s.focused().state.plant.q, plain.focused().state.plant.q);
    let mut again = Session::new(Scenario::paper());
    let journal = s.journal().to_vec();
    let mut next = 0;
    for step in 0..=2000u64 {
        while next < journal.len() && journal[next].step == step {
            again.apply(&journal[next].input).unwrap();
            next += 1;
        }
        if step < 2000 {
            again.step_once();
        }
    }
    assert_eq!(again.focused().state.plant.q, s.focused().state.plant.q);
    // A reset keeps the identified mixer; back to the scenario's.
    s.reset();
    assert_eq!(s.mixer_coefficients(), (kf, plant.km));
    s.set_mixer(None).unwrap();
    assert_eq!(s.mixer_coefficients(), (plant.kf, plant.km));
    assert!(
        s.vehicles
            .iter()
            .all(|v| v.sim.mixer_model == MixerModel::Plant)
    );
}
