//! Headless UI tests: frames of the real app UI, driven through its widgets (egui_kittest),
//! checking behaviour in the session behind it.
#![cfg(feature = "app")]

mod common;

use common::ui::{app, click_at, drag, harness};

use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use qms::app::QmsApp;
use qms::control::ControllerKind;
use qms::frames::Vec3;
use qms::interactive::Session;
use qms::scenario::Scenario;

#[test]
fn pick_near_the_payload_attaches_it() {
    let mut a = app();
    let ee = a
        .session
        .focused()
        .sim
        .ee_actual(&a.session.focused().state)
        .position;
    a.session.focused_mut().payload.position_world_m = Vec3::from(ee) + Vec3::new(0.01, 0.0, 0.0);
    let mut h = harness(a);
    h.run();
    h.get_by_label("pick (P)").click();
    h.run();
    let s = &h.state().session;
    assert!(s.focused().payload.carried, "{}", s.message);
    assert_eq!(s.focused().state.plant.payload_kg, 0.15);
    // The place key releases it.
    h.key_press(eframe::egui::Key::L);
    h.run();
    assert!(!h.state().session.focused().payload.carried);
}

#[test]
fn pick_far_away_does_not_attach_and_says_why() {
    let mut h = harness(app());
    h.run();
    // The paper's payload rests at the pick pose, 1.1 m from the start.
    h.get_by_label("pick (P)").click();
    h.run();
    let s = &h.state().session;
    assert!(!s.focused().payload.carried);
    assert_eq!(s.focused().state.plant.payload_kg, 0.0);
    assert!(s.message.contains("m from the payload"), "{}", s.message);
    assert!(
        h.query_by_label_contains("m from the payload").is_some(),
        "the reason is on screen"
    );
}

/// The baselines' gains are in the panel, open while that controller flies, each editable
/// live with its help text; a bad value is refused with why.
#[test]
fn a_baseline_gain_edit_reaches_the_controller() {
    let mut h = harness(app());
    h.run();
    h.state_mut().session.switch_controller(ControllerKind::Se3);
    h.run_steps(2);
    h.get_by_role_and_label(Role::SpinButton, "k_x")
        .set_value_accesskit(20.0);
    h.run();
    let s = &h.state().session;
    assert_eq!(s.focused().sim.controller.se3.k_x, 20.0);
    assert!(s.journal().iter().any(|e| matches!(
        &e.input,
        qms::interactive::Input::BaselineGain { name, value, .. } if name == "k_x" && *value == 20.0
    )));
    let e = h
        .state_mut()
        .session
        .set_baseline_gain(ControllerKind::Pid, "vel_k_p", -1.0)
        .unwrap_err();
    assert!(
        e.contains("pid vel_k_p: must be a finite number > 0"),
        "{e}"
    );
    let e = h
        .state_mut()
        .session
        .set_baseline_gain(ControllerKind::Ric, "kp", 1.0)
        .unwrap_err();
    assert!(e.contains("se3 and pid have"), "{e}");
    h.get_by_label("reset gains to defaults").click();
    h.run();
    assert_eq!(h.state().session.focused().sim.controller.se3.k_x, 27.0);
}

#[test]
fn a_gain_edit_reaches_the_controller() {
    let mut h = harness(app());
    h.run();
    // The gain panel shows channel Z by default.
    h.get_by_role_and_label(Role::SpinButton, "kp")
        .set_value_accesskit(7.5);
    h.run();
    assert_eq!(
        h.state().session.focused().sim.controller.ric.gains[2].kp,
        7.5
    );
    h.get_by_role_and_label(Role::SpinButton, "g_u")
        .set_value_accesskit(5.0);
    h.run();
    assert_eq!(
        h.state().session.focused().sim.controller.fmrlc.gains[2].g_u,
        5.0
    );
    h.get_by_label("reset gains to defaults").click();
    h.run();
    assert_eq!(
        h.state().session.focused().sim.controller.ric.gains[2].kp,
        5.0
    );
}

#[test]
fn switching_controllers_keeps_the_vehicle_flying_without_a_jump() {
    let mut a = app();
    // Fly a while with RIC first (stepped here; the harness's frames do not advance time).
    for _ in 0..300 {
        a.session.step_once();
    }
    let thrust_before = a.session.focused().state.output.thrust_n;
    let mut h = harness(a);
    h.run();
    h.get_by_label("FMRLC").click();
    h.run();
    assert_eq!(h.state().session.focused().kind, ControllerKind::Fmrlc);
    h.state_mut().session.step_once();
    let thrust_after = h.state().session.focused().state.output.thrust_n;
    assert!(
        (thrust_after - thrust_before).abs() < 0.05 * thrust_before,
        "{thrust_before} -> {thrust_after}"
    );
    // Two seconds of flight on the new controller: still flying, still near the setpoint.
    for _ in 0..2000 {
        h.state_mut().session.step_once();
    }
    let s = &h.state().session;
    assert!(s.focused().state.plant.status.is_running());
    let qd = s.focused().q_desired();
    assert!(
        (s.focused().state.plant.q[2] - qd[2]).abs() < 0.05,
        "Z error {}",
        s.focused().state.plant.q[2] - qd[2]
    );
    h.get_by_label("direct fuzzy").click();
    h.run();
    assert_eq!(h.state().session.focused().kind, ControllerKind::Dflc);
    h.get_by_label("RIC").click();
    h.run();
    for _ in 0..1000 {
        h.state_mut().session.step_once();
    }
    assert!(h.state().session.focused().state.plant.status.is_running());
}

#[test]
fn reset_restores_the_start_state() {
    let mut a = app();
    for _ in 0..500 {
        a.session.step_once();
    }
    assert!(a.session.focused().state.plant.time_s > 0.4);
    let start = Scenario::paper().start_state();
    let mut h = harness(a);
    h.run();
    h.get_by_label("reset").click();
    // After a reset the simulation plays again (and keeps repainting): take single frames.
    h.step();
    let s = &h.state().session;
    assert!(
        s.focused().state.plant.time_s < 0.05,
        "t = {}",
        s.focused().state.plant.time_s
    );
    h.state_mut().session.playing = false;
    h.state_mut().session.reset();
    let s = &h.state().session;
    assert_eq!(s.focused().state.plant.time_s, 0.0);
    assert_eq!(s.focused().state.plant.q, start.q);
    assert_eq!(s.focused().state.plant.dq, [0.0; 8]);
}

#[test]
fn an_unreachable_target_is_flagged() {
    let mut h = harness(app());
    h.run();
    // Below the ground.
    h.get_by_role_and_label(Role::SpinButton, "z")
        .set_value_accesskit(-0.5);
    h.run();
    let s = &h.state().session;
    assert!(s.target.solution.is_none());
    assert!(
        s.target.problem.as_deref().unwrap_or("").contains("ground"),
        "{:?}",
        s.target.problem
    );
    assert!(h.query_by_label_contains("unreachable").is_some());
    // Flying there is refused and says why; the plan is unchanged.
    let segments = h.state().session.focused().sim.plan.segments.len();
    h.get_by_label("fly there").click();
    h.run();
    assert!(h.state().session.message.starts_with("target refused"));
    assert_eq!(
        h.state().session.focused().sim.plan.segments.len(),
        segments
    );
    // A reachable one is accepted and becomes a move.
    h.get_by_role_and_label(Role::SpinButton, "z")
        .set_value_accesskit(0.9);
    h.run();
    assert!(h.state().session.target.solution.is_some());
    h.get_by_label("fly there").click();
    h.run();
    assert_eq!(h.state().session.focused().sim.plan.segments.len(), 1);
}

#[test]
fn a_panic_in_a_frame_shows_a_message_and_a_way_back() {
    let mut h = Harness::builder()
        .with_size(eframe::egui::vec2(1400.0, 900.0))
        .with_context_setup(qms::app::fonts::install)
        .build_ui_state(
            |ui, app: &mut QmsApp| {
                if app.session.message == "boom" && app.crash.is_none() {
                    // Simulate a defect inside the frame.
                    app.session.message.clear();
                    app.guarded_frame_with(ui, |_| panic!("a defect"));
                } else {
                    app.guarded_frame(ui);
                }
            },
            app(),
        );
    h.state_mut().session.message = "boom".into();
    h.run();
    assert_eq!(h.state().crash.as_deref(), Some("a defect"));
    assert!(h.query_by_label_contains("internal error").is_some());
    h.get_by_label("start a fresh session").click();
    // The fresh session plays (and repaints): single frames.
    h.step();
    h.step();
    assert!(h.state().crash.is_none());
    assert!(
        h.query_by_label("pick (P)").is_some(),
        "the normal UI is back"
    );
}

#[test]
fn scenario_files_load_save_and_bad_ones_change_nothing() {
    let dir = std::env::temp_dir().join(format!("qms-app-files-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut a = app();
    a.session.set_ric_gain(2, "kp", 6.5).unwrap();
    let mut h = harness(a);
    h.run();
    // Save to a typed path: the gains in use go into the file.
    let path = dir.join("saved.toml");
    h.get_by_role_and_label(Role::TextInput, "scenario file")
        .set_text_value_accesskit(path.to_str().unwrap());
    h.run();
    h.get_by_label("save").click();
    h.run();
    let saved = qms::scenario::Scenario::load(&path).unwrap();
    assert_eq!(saved.ric.gains[2].kp, 6.5);
    // A bad file: an error naming it, the session unchanged.
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "duration_s = -1\n").unwrap();
    let t = h.state().session.focused().state.plant.time_s;
    h.state_mut()
        .load_scenario_text(bad.to_str().unwrap(), "duration_s = -1\n");
    h.run();
    assert!(
        h.state()
            .session
            .message
            .contains("bad.toml:1: field `duration_s`"),
        "{}",
        h.state().session.message
    );
    assert_eq!(h.state().session.focused().state.plant.time_s, t);
    // Export the recorded window as CSV.
    let csv = dir.join("run.csv");
    h.get_by_role_and_label(Role::TextInput, "CSV file")
        .set_text_value_accesskit(csv.to_str().unwrap());
    h.run();
    h.get_by_label("export").click();
    h.run();
    assert!(
        std::fs::read_to_string(&csv)
            .unwrap()
            .starts_with("time_s,")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_state_hook_publishes_what_the_screen_shows() {
    let mut h = harness(app());
    h.run();
    let s = h.state().state_json();
    assert_eq!(s["controller"], "ric");
    assert_eq!(s["gain_channel"], "Z");
    assert_eq!(s["gains"]["ric"]["kp"], 5.0);
    assert_eq!(s["payload"]["carried"], false);
    assert_eq!(s["q"].as_array().map(Vec::len), Some(8));
    assert!(s["frames"].as_u64().unwrap() >= 1);
    // The vehicle and the target marker are inside the 3D view.
    let view: Vec<f64> = serde_json::from_value(s["screen"]["view"].clone()).unwrap();
    for key in ["body", "target"] {
        let p: Vec<f64> = serde_json::from_value(s["screen"][key].clone()).unwrap();
        assert!(
            p[0] > view[0] && p[0] < view[2] && p[1] > view[1] && p[1] < view[3],
            "{key} at {p:?} outside the view {view:?}"
        );
    }
    // A click at the centre of a published widget rectangle presses that widget.
    let r: Vec<f32> = serde_json::from_value(s["widgets"]["controller/fmrlc"].clone()).unwrap();
    let centre = eframe::egui::pos2((r[0] + r[2]) / 2.0, (r[1] + r[3]) / 2.0);
    h.hover_at(centre);
    h.event(eframe::egui::Event::PointerButton {
        pos: centre,
        button: eframe::egui::PointerButton::Primary,
        pressed: true,
        modifiers: Default::default(),
    });
    h.event(eframe::egui::Event::PointerButton {
        pos: centre,
        button: eframe::egui::PointerButton::Primary,
        pressed: false,
        modifiers: Default::default(),
    });
    h.run();
    assert_eq!(h.state().session.focused().kind, ControllerKind::Fmrlc);
    assert_eq!(h.state().state_json()["controller"], "fmrlc");
    assert_eq!(h.state().state_json()["controller_state"], "fuzzy");
    for w in ["gain/ric/kp", "gain/fmrlc/g_u", "button/pick", "target/x"] {
        assert!(s["widgets"][w].is_array(), "widget {w} not published");
    }
}

#[test]
fn destabilizing_gains_crash_and_reset_with_defaults_recovers() {
    let mut a = app();
    a.session.playing = true;
    // Z's derivative gain at the top of its range drives the vehicle into the ground.
    a.session.set_ric_gain(2, "kd", 1e6).unwrap();
    for _ in 0..500 {
        a.session.advance(0.02);
    }
    assert!(
        !a.session.focused().state.plant.status.is_running(),
        "{:?}",
        a.session.focused().state.plant.status
    );
    let mut h = harness(a);
    h.run();
    assert!(
        h.query_by_label_contains("CRASHED at").is_some(),
        "the crash is on screen"
    );
    // "reset" alone keeps the gains that crashed it.
    h.get_by_label("reset with default gains").click();
    // It plays on after the reset, so the UI keeps repainting: two frames, not "run to rest".
    h.run_steps(2);
    let s = &h.state().session;
    assert!(s.focused().state.plant.status.is_running());
    assert_eq!(s.focused().sim.controller.ric.gains[2].kd, 3.0);
    assert!(s.focused().state.plant.time_s < 0.1);
    // And it flies again: 5 s on the default gains without a crash.
    let mut s = h.state().session.clone();
    s.playing = true;
    for _ in 0..250 {
        s.advance(0.02);
    }
    assert!(
        s.focused().state.plant.status.is_running(),
        "{:?}",
        s.focused().state.plant.status
    );
}

fn flying_app() -> QmsApp {
    let mut session = Session::new(Scenario::paper());
    session.playing = true;
    QmsApp::with_session(session, false)
}

/// The Disturbances panel: a 4 m/s wind and rotor 2 at 70% set from its sliders reach the
/// session, the vehicle is blown downwind (against the same flight in calm air), and reset
/// brings back the scenario's calm.
#[test]
fn wind_and_a_fault_from_the_panel_move_the_vehicle() {
    let mut calm = harness(flying_app());
    let mut h = harness(flying_app());
    h.run_steps(2);
    h.get_by_label("Disturbances").click();
    h.run_steps(2);
    h.get_by_role_and_label(Role::Slider, "wind (m/s)")
        .set_value_accesskit(4.0);
    h.run_steps(2);
    h.get_by_role_and_label(Role::Slider, "rotor 2")
        .set_value_accesskit(0.7);
    h.run_steps(2);
    let s = &h.state().session;
    assert!(
        (s.wind_mean_m_s()[0] - 4.0).abs() < 1e-9,
        "{:?}",
        s.wind_mean_m_s()
    );
    assert_eq!(s.rotor_effectiveness(), [1.0, 0.7, 1.0, 1.0]);
    assert!(
        h.query_by_label_contains("air at the vehicle 4.0")
            .is_some()
    );
    for _ in 0..100 {
        calm.step();
        h.step();
    }
    let (x_calm, x_windy) = (
        calm.state().session.focused().state.plant.q[0],
        h.state().session.focused().state.plant.q[0],
    );
    assert!(h.state().session.focused().state.plant.status.is_running());
    assert!(
        x_windy > x_calm + 0.01,
        "downwind: {x_windy} vs calm {x_calm}"
    );
    let hook = h.state().state_json();
    assert_eq!(hook["disturbances"]["wind_mean_m_s"][0], 4.0);
    assert_eq!(hook["disturbances"]["rotor_effectiveness"][1], 0.7);
    h.state_mut().session.reset();
    h.run_steps(2);
    assert!(h.state().session.focused().sim.disturbances.is_none());
}

/// Ctrl + drag on the vehicle pulls it with the spring towards the cursor, the status line
/// shows the force in newtons, and letting go drops the force.
#[test]
fn ctrl_drag_on_the_vehicle_pushes_it() {
    use eframe::egui::{Event, Modifiers, PointerButton, Pos2, vec2};
    let mut h = harness(flying_app());
    h.run_steps(2);
    let body = h.state().drawn.body_screen.expect("the body is on screen");
    let yaw0 = h.state().view.camera.yaw_rad;
    let ctrl = Modifiers {
        ctrl: true,
        ..Modifiers::NONE
    };
    // Ctrl held down (as a backend reports it), then the press on the body.
    h.event(Event::ModifiersChanged(ctrl));
    h.event(Event::PointerMoved(body));
    h.event(Event::PointerButton {
        pos: body,
        button: PointerButton::Primary,
        pressed: true,
        modifiers: ctrl,
    });
    h.step();
    let to = body + vec2(-80.0, 0.0);
    for k in 1..=8 {
        h.event(Event::PointerMoved(body + vec2(-10.0 * k as f32, 0.0)));
        h.step();
    }
    let s = &h.state().session;
    let held = s.held_push().expect("a push is held");
    assert_eq!(held.at, qms::disturbance::PushPoint::Body);
    let f = s.applied_force_n();
    let n = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
    assert!(n > 0.5, "force {f:?}");
    assert!(h.query_by_label_contains("pushing the body").is_some());
    let y0 = h.state().session.focused().state.plant.q;
    for _ in 0..20 {
        h.step();
    }
    let moved = h.state().session.focused().state.plant.q;
    let dmoved = Vec3::new(moved[0] - y0[0], moved[1] - y0[1], moved[2] - y0[2]);
    assert!(
        dmoved.dot(&Vec3::new(f[0], f[1], f[2])) > 0.0,
        "moved {dmoved:?} along the force {f:?}"
    );
    h.event(Event::PointerButton {
        pos: Pos2::new(to.x, to.y),
        button: PointerButton::Primary,
        pressed: false,
        modifiers: ctrl,
    });
    h.step();
    h.step();
    assert!(h.state().session.held_push().is_none());
    assert_eq!(h.state().session.applied_force_n(), [0.0; 3]);
    // The drag pushed; it did not orbit the camera.
    assert_eq!(h.state().view.camera.yaw_rad, yaw0);
}

/// The compare switch flies all three controllers; a click on a vehicle in the view focuses
/// it; the gains panel edits the focused vehicle's controller only; the scoreboard shows a
/// column per controller.
#[test]
fn compare_mode_switch_focus_and_per_controller_gains() {
    use eframe::egui::{Event, Modifiers, PointerButton};
    let mut h = harness(flying_app());
    h.run_steps(2);
    h.get_by_label("compare").click();
    h.run_steps(2);
    let kinds: Vec<ControllerKind> = h.state().session.vehicles.iter().map(|v| v.kind).collect();
    assert_eq!(kinds, ControllerKind::ALL.to_vec());
    assert!(h.query_by_label_contains("Scoreboard").is_some());
    assert!(h.query_by_label("copy as Markdown").is_some());
    // Move the direct fuzzy vehicle 0.6 m aside (they fly on top of each other), then
    // click it where it is drawn.
    let dflc = 2;
    h.state_mut().session.vehicles[dflc].state.plant.q[1] += 0.6;
    h.run_steps(2);
    let screens = h.state().drawn.vehicle_screens.clone();
    let at = screens[dflc].expect("drawn");
    let apart = screens[0].expect("drawn").distance(at);
    assert!(apart > 40.0, "the vehicles are {apart} points apart");
    for pressed in [true, false] {
        h.event(Event::PointerButton {
            pos: at,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
    h.run_steps(2);
    assert_eq!(
        h.state().session.focus,
        dflc,
        "focused by the click at {at:?}"
    );
    assert!(h.query_by_label_contains("editing direct fuzzy").is_some());
    // Edit g_u of the focused (direct fuzzy) controller: only its vehicle changes.
    h.get_by_role_and_label(Role::SpinButton, "g_u")
        .set_value_accesskit(4.5);
    h.run_steps(2);
    let s = &h.state().session;
    assert_eq!(s.vehicles[dflc].sim.controller.fmrlc.gains[2].g_u, 4.5);
    assert_eq!(s.vehicles[1].sim.controller.fmrlc.gains[2].g_u, 6.0);
    // Focus RIC, edit kp: only RIC's.
    h.state_mut().session.focus_on(0);
    h.run_steps(2);
    h.get_by_role_and_label(Role::SpinButton, "kp")
        .set_value_accesskit(6.5);
    h.run_steps(2);
    let s = &h.state().session;
    assert_eq!(s.vehicles[0].sim.controller.ric.gains[2].kp, 6.5);
    assert_eq!(s.vehicles[dflc].sim.controller.ric.gains[2].kp, 5.0);
    // The hook reports every vehicle.
    let hook = h.state().state_json();
    assert_eq!(
        hook["vehicles"].as_array().unwrap().len(),
        ControllerKind::ALL.len()
    );
    assert_eq!(hook["vehicles"][2]["controller"], "dflc");
    // Compare off: the focused vehicle flies on alone.
    h.get_by_label("compare").click();
    h.run_steps(2);
    assert!(!h.state().session.comparing());
    assert_eq!(h.state().session.focused().kind, ControllerKind::Ric);
}

/// Compare mode draws the vehicles in lanes side by side by default (the physics the same);
/// "overlaid" draws them where they fly. The target dragged in the focused lane lands under
/// the pointer there.
#[test]
fn compare_mode_draws_lanes_and_the_target_follows_the_pointer_in_the_focused_lane() {
    use eframe::egui::vec2;
    let mut h = harness(app());
    h.run();
    h.get_by_label("compare").click();
    h.run();
    let n = h.state().session.vehicles.len();
    assert_eq!(n, ControllerKind::ALL.len());
    // All in the same state: in lanes they are drawn apart, in a row.
    let screens: Vec<_> = h
        .state()
        .drawn
        .vehicle_screens
        .iter()
        .map(|p| p.unwrap())
        .collect();
    for i in 1..n {
        let d = screens[i].distance(screens[i - 1]);
        assert!(d > 15.0, "lanes {} and {i} are {d} points apart", i - 1);
    }
    let worlds: Vec<_> = h
        .state()
        .session
        .vehicles
        .iter()
        .map(|v| v.state.plant.q)
        .collect();
    assert!(
        worlds.iter().all(|q| *q == worlds[0]),
        "the physics untouched"
    );
    // Drag the target from its marker (in the focused lane) 60 points right.
    let from = h.state().drawn.target_screen.unwrap();
    let before = h.state().session.target.position_m;
    let to = from + vec2(60.0, 0.0);
    drag(&mut h, from, to - from, 6);
    h.step();
    let after = h.state().session.target.position_m;
    assert!(
        qms::math::hypot(after[0] - before[0], after[1] - before[1]) > 0.05,
        "the target moved: {before:?} -> {after:?}"
    );
    let marker = h.state().drawn.target_screen.unwrap();
    assert!(
        marker.distance(to) < 3.0,
        "the marker is drawn under the pointer ({marker:?}, pointer {to:?})"
    );
    // Overlaid: every vehicle drawn where it flies (the same place).
    h.get_by_label("overlaid").click();
    h.run();
    let screens: Vec<_> = h
        .state()
        .drawn
        .vehicle_screens
        .iter()
        .map(|p| p.unwrap())
        .collect();
    assert!(
        screens.iter().all(|p| p.distance(screens[0]) < 1e-3),
        "{screens:?}"
    );
}

/// In compare mode a vehicle that crashes is shown with why while the others fly on, and one
/// reset brings every vehicle back.
#[test]
fn a_crashed_compared_vehicle_is_shown_and_reset() {
    let mut h = harness(flying_app());
    h.run_steps(2);
    {
        let s = &mut h.state_mut().session;
        s.set_compare(&ControllerKind::ALL).unwrap();
        s.focus_on(0);
        s.set_ric_gain(2, "kd", 1e6).unwrap();
        s.focus_on(1);
    }
    for _ in 0..600 {
        h.step();
        if !h.state().session.vehicles[0].running() {
            break;
        }
    }
    h.run_steps(2);
    let s = &h.state().session;
    assert!(!s.vehicles[0].running());
    assert!(s.vehicles[1].running() && s.vehicles[2].running());
    assert!(h.query_by_label_contains("RIC crashed at").is_some());
    h.get_by_label("reset all").click();
    h.run_steps(2);
    let s = &h.state().session;
    assert!(
        s.vehicles.iter().all(|v| v.running()) && s.vehicles.len() == ControllerKind::ALL.len()
    );
}

/// Frames until the Robustness window's sweep ends (the worker thread runs meanwhile).
fn frames_until_the_sweep_ends(h: &mut Harness<'static, QmsApp>) {
    for _ in 0..3000 {
        h.step();
        if !h.state().robustness.running() {
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    panic!("the sweep did not end in 3000 frames");
}

#[test]
fn the_robustness_window_runs_a_sweep_plots_it_and_loads_a_run() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/quick-pick.toml"
    );
    let mut session = Session::new(Scenario::load(std::path::Path::new(path)).unwrap());
    session.playing = false;
    let mut h = harness(QmsApp::with_session(session, false));
    h.run();
    h.get_by_label("robustness sweep...").click();
    h.run();
    assert!(h.state().robustness.open);
    // A bad setting says why and runs nothing: 12 s is shorter than the scenario's moves.
    {
        let p = &mut h.state_mut().robustness;
        p.controllers = vec![true, false, true, false, false];
        p.range = [0.0, 0.4, 0.2];
        p.duration_s = 12.0;
    }
    h.run();
    h.get_by_label("run sweep").click();
    h.run();
    assert!(h.state().robustness.live.is_none());
    let msg = h.state().robustness.message.clone();
    assert!(msg.contains("within the run"), "{msg}");
    assert!(h.query_by_label_contains("within the run").is_some());
    h.state_mut().robustness.duration_s = 0.0;
    h.run();
    assert!(
        h.query_by_label_contains("0: the scenario's length")
            .is_some(),
        "a length of 0 says what it means"
    );
    h.get_by_label("run sweep").click();
    h.step();
    assert!(h.state().robustness.live.is_some());
    frames_until_the_sweep_ends(&mut h);
    h.run();
    let state = h.state().state_json();
    let sweep = &state["sweep"];
    assert_eq!(sweep["done"], 6, "{sweep}");
    assert_eq!(sweep["total"], 6);
    assert_eq!(sweep["running"], false);
    let points = sweep["points"].as_array().unwrap();
    assert_eq!(points.len(), 6, "3 payloads x 2 controllers: {sweep}");
    for p in points {
        assert_eq!(p["runs"], 1);
        assert_eq!(p["success_rate"], 1.0, "{p}");
        let e = p["hold_error_median_m"].as_f64().unwrap();
        assert!(e.is_finite() && e > 0.0, "{p}");
        if p["controller"] == "ric" {
            assert!(e < 0.05, "{p}");
        }
    }
    // The same numbers as the core's sweep of the same spec.
    let live = h.state().robustness.live.as_ref().unwrap();
    let (row, _) = qms::sweep::execute(&live.sweep, 3, false).unwrap();
    assert_eq!(live.rows[3], row);
    // A click on the success plot's right end loads that value's first run.
    let plot = h.state().widgets["robustness/success"];
    click_at(&mut h, plot.right_center() - eframe::egui::vec2(30.0, 0.0));
    h.run_steps(2);
    let s = &h.state().session;
    assert!(
        s.message
            .starts_with("loaded run 4 of the sweep: payload_kg = 0.4"),
        "{}",
        s.message
    );
    assert_eq!(
        s.scenario.events[0].action,
        qms::simulation::PayloadAction::Pick { mass_kg: 0.4 }
    );
    assert_eq!(s.focused().kind, ControllerKind::Ric);
}

#[test]
fn the_robustness_sweep_can_be_cancelled() {
    let mut h = harness(app());
    h.run();
    h.get_by_label("robustness sweep...").click();
    h.run();
    h.get_by_label("run sweep").click();
    h.step();
    assert!(h.state().robustness.running());
    h.step();
    h.get_by_label("cancel").click();
    h.run();
    let p = &h.state().robustness;
    assert!(!p.running());
    let live = p.live.as_ref().unwrap();
    assert!(live.cancelled);
    let (done, total) = live.progress();
    assert_eq!(total, 25, "5 payloads x 5 controllers");
    assert!(done < total, "{done}");
    assert!(h.query_by_label_contains("cancelled").is_some());
    // Time-sliced (the browser's way), natively: the same rows as the thread's.
    let sweep = live.sweep.clone();
    let mut sliced = qms::sweep::live::LiveSweep::sliced(sweep.clone());
    let clock = std::time::Instant::now();
    let now_ms = || clock.elapsed().as_secs_f64() * 1e3;
    let mut polls = 0;
    while sliced.rows.len() < 2 {
        sliced.poll(&now_ms, 5.0);
        polls += 1;
    }
    assert!(
        polls > 2,
        "a 100 s run takes more than one 5 ms slice: {polls}"
    );
    assert_eq!(
        sliced.rows[1],
        qms::sweep::execute(&sweep, 1, false).unwrap().0
    );
    sliced.cancel();
    assert!(!sliced.running());
}

#[test]
fn the_plots_variables_menu_adds_and_removes_lines() {
    let mut h = harness(app());
    h.run();
    let plotted = |h: &Harness<'static, QmsApp>| h.state().state_json()["plotted"].clone();
    assert_eq!(plotted(&h), serde_json::json!(["Z (m)", "ee z (m)"]));
    // The 29 checkboxes are in the menu, not under the plot.
    assert!(h.query_by_label("rotor 1 (rad/s)").is_none());
    h.get_by_label_contains("variables (2 of 29)").click();
    h.run();
    h.get_by_label("rotor 1 (rad/s)").click();
    h.run();
    assert_eq!(
        plotted(&h),
        serde_json::json!(["Z (m)", "ee z (m)", "rotor 1 (rad/s)"])
    );
    assert!(h.query_by_label_contains("variables (3 of 29)").is_some());
    h.get_by_label("none").click();
    h.run();
    assert_eq!(plotted(&h), serde_json::json!([]));
}

#[test]
fn the_live_plots_cannot_be_panned_before_the_start() {
    let mut h = harness(app());
    h.state_mut().session.playing = true;
    for _ in 0..25 {
        h.step();
    }
    let plot = h.state().widgets["plots/plot"];
    // Drag the data far to the right: the time axis would start well before t = 0.
    drag(&mut h, plot.center(), eframe::egui::vec2(400.0, 0.0), 10);
    h.step();
    let range = h.state().state_json()["layout"]["plot_time_range_s"].clone();
    let lo = range[0].as_f64().expect("a time range");
    let hi = range[1].as_f64().unwrap();
    assert!(lo >= 0.0, "the time axis starts at {lo} s");
    assert!(hi > lo, "{range}");
}
