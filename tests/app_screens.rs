//! Headless UI tests of the app for every screen and every newcomer: the Identification
//! window (the paper's section 4 in the app), the first-run guide, the narrow-screen layout.
#![cfg(feature = "app")]

mod common;

use common::ui::{app, click_at, harness};

use egui_kittest::kittest::Queryable;

#[test]
fn the_identification_window_runs_the_stand_fits_and_applies_to_the_mixer() {
    let mut h = harness(app());
    h.run();
    h.get_by_label("rotor identification...").click();
    h.run();
    assert!(h.state().identification.open);
    // Rotor 2, a shorter experiment, sped up.
    {
        let p = &mut h.state_mut().identification;
        p.rotor = 2;
        p.schedule.step_rad_s = 100.0;
        p.schedule.dwell_s = 1.0;
        p.speed_up = 100.0;
    }
    h.get_by_label("run the test stand").click();
    h.step();
    assert!(h.state().identification.running());
    // The readings stream in: after some frames, part of the experiment is done.
    for _ in 0..3 {
        h.step();
    }
    let state = h.state().state_json();
    let ident = &state["identification"];
    let samples = ident["samples"].as_u64().unwrap();
    assert!(samples > 0 && ident["running"] == true, "{ident}");
    assert!(h.state().widgets.contains_key("ident/plot/thrust"));
    // The rest at once.
    h.get_by_label("to the end").click();
    h.run();
    let state = h.state().state_json();
    let ident = &state["identification"];
    assert_eq!(ident["running"], false, "{ident}");
    let r = &ident["result"];
    assert_eq!(r["rotor"], 2);
    assert_eq!(r["points"], 8, "100 to 800 rad/s by 100: {r}");
    let (kf, kf_true) = (r["kf"].as_f64().unwrap(), r["kf_true"].as_f64().unwrap());
    let ci = [
        r["kf_ci95"][0].as_f64().unwrap(),
        r["kf_ci95"][1].as_f64().unwrap(),
    ];
    assert!(
        ci[0] < kf && kf < ci[1] && (kf / kf_true - 1.0).abs() < 0.01,
        "{r}"
    );
    // The fit's numbers are the ones `qms identify` computes from the same stand.
    let stand = qms::identification::TestStand::new(
        h.state().session.focused().sim.plant.params(),
        2,
        h.state().identification.schedule,
        h.state().identification.sensor,
        true,
    )
    .unwrap();
    let fit = qms::identification::fit_rotor(&stand.run().points).unwrap();
    assert_eq!(fit.thrust.coefficient, kf);
    assert!(h.query_by_label_contains("95% interval").is_some());
    assert!(h.state().widgets.contains_key("ident/plot/fit"));
    // Apply: the mixer's rotor 2 assumes the fitted numbers; the plant keeps its own.
    let plant = h.state().session.focused().sim.plant.rotors.clone();
    h.get_by_label("apply to rotor 2 of the mixer").click();
    h.run();
    let (mkf, mkm) = h.state().session.mixer_coefficients();
    assert_eq!(mkf[1], kf);
    assert_eq!(mkm[1], fit.moment.coefficient);
    assert_eq!(
        [mkf[0], mkf[2], mkf[3]],
        [plant.kf[0], plant.kf[2], plant.kf[3]]
    );
    assert_eq!(h.state().session.focused().sim.plant.rotors, plant);
    let state = h.state().state_json();
    assert_eq!(state["identification"]["mixer"]["identified"], true);
    assert!(matches!(
        h.state().session.journal().last().map(|e| &e.input),
        Some(qms::interactive::Input::Mixer { model: Some(_) })
    ));
    // All four, then back.
    h.get_by_label("apply to all four rotors").click();
    h.run();
    assert_eq!(h.state().session.mixer_coefficients().0, [kf; 4]);
    h.get_by_label("back to the scenario's coefficients")
        .click();
    h.run();
    assert_eq!(h.state().session.mixer_coefficients(), (plant.kf, plant.km));
}

#[test]
fn a_measured_csv_is_fitted_and_a_bad_one_says_where() {
    let mut h = harness(app());
    h.state_mut().identification.open = true;
    h.run();
    // A spreadsheet's export of one rotor: KF = 2e-5, KM = 4e-7 exactly.
    let csv: String = std::iter::once("speed_rad_s;thrust_n;moment_nm\r\n".to_owned())
        .chain((1..=6).map(|i| {
            let w = 100.0 * f64::from(i);
            format!("{w};{};{}\r\n", 2e-5 * w * w, 4e-7 * w * w).replace('.', ",")
        }))
        .collect();
    let dir = std::env::temp_dir().join(format!("qms-ident-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("stand.csv");
    std::fs::write(&path, &csv).unwrap();
    h.state_mut().identification.csv_path = path.display().to_string();
    h.get_by_label("load measured CSV…").click();
    h.run();
    let r = h.state().identification.result.clone().expect("fitted");
    assert!((r.report.kf / 2e-5 - 1.0).abs() < 1e-9, "{}", r.report.kf);
    assert!((r.report.km / 4e-7 - 1.0).abs() < 1e-9, "{}", r.report.km);
    assert_eq!(r.report.kf_true, None);
    assert!(h.query_all_by_label_contains("unknown").next().is_some());
    // A bad row: the message names the file, the line and the column; the fit stays.
    std::fs::write(
        &path,
        "speed_rad_s,thrust_n,moment_nm\n100,0.2,0.004\n200,abc,0.016\n",
    )
    .unwrap();
    h.get_by_label("load measured CSV…").click();
    h.run();
    let msg = h.state().identification.message.clone();
    assert!(
        msg.contains("stand.csv:3") && msg.contains("thrust_n"),
        "{msg}"
    );
    assert_eq!(
        h.state()
            .identification
            .result
            .as_ref()
            .map(|r| r.report.kf),
        Some(r.report.kf)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The app at a screen size, paused, no renderer.
fn sized(width: f32, height: f32) -> egui_kittest::Harness<'static, qms::app::QmsApp> {
    common::ui::harness_sized(app(), width, height)
}

/// Every widget the last frame recorded lies across the screen's width (nothing cut off at
/// the sides; a drawer taller than the screen scrolls).
fn widgets_inside(h: &egui_kittest::Harness<'static, qms::app::QmsApp>, width: f32, what: &str) {
    for (name, r) in &h.state().widgets {
        assert!(
            r.min.x >= -0.5 && r.max.x <= width + 0.5,
            "{what}: {name} at {r:?} is cut off at {width} wide"
        );
    }
}

/// Each of `names` is drawn, and every widget lies within `width`.
fn drawn_and_inside(
    h: &egui_kittest::Harness<'static, qms::app::QmsApp>,
    names: &[&str],
    width: f32,
    what: &str,
) {
    for name in names {
        assert!(
            h.state().widgets.contains_key(*name),
            "{what}: {name} is drawn"
        );
    }
    widgets_inside(h, width, what);
}

#[test]
fn a_phone_gets_a_full_width_view_and_drawers_that_fit() {
    use qms::app::layout::Drawer;
    let (w, hgt) = (390.0, 844.0);
    let mut h = sized(w, hgt);
    h.run();
    assert!(h.state().layout.narrow);
    let view = h.state().drawn.view_rect.unwrap();
    let share = view.width() * view.height() / (w * hgt);
    assert!(
        share >= 0.6,
        "the view is {:.0}% of the screen",
        share * 100.0
    );
    // Full width (the test harness's own root has a margin of 8 on each side).
    assert!(view.width() >= w - 16.5, "full width: {view:?}");
    widgets_inside(&h, w, "closed");
    // Touch-sized buttons on a narrow screen.
    let tab = h.state().widgets["tab/simulation"];
    assert!(
        tab.height() >= qms::app::layout::TOUCH_HEIGHT - 0.5,
        "{tab:?}"
    );
    let tab = |h: &mut egui_kittest::Harness<'static, qms::app::QmsApp>, d: Drawer| {
        let at = h.state().widgets[&format!("tab/{}", d.key())].center();
        click_at(h, at);
        h.run();
    };
    for d in Drawer::ALL {
        tab(&mut h, d);
        assert_eq!(h.state().layout.drawer, Some(d));
        let rect = h.state().widgets[&format!("drawer/{}", d.key())];
        assert!(
            rect.min.x >= 0.0 && rect.max.x <= w && rect.min.y >= 0.0 && rect.max.y <= hgt,
            "{d:?} drawer at {rect:?}"
        );
        widgets_inside(&h, w, d.label());
    }
    // The Simulation drawer's buttons work from there.
    tab(&mut h, Drawer::Simulation);
    assert!(h.state().widgets.contains_key("button/pick"));
    assert!(!h.state().session.playing);
    h.get_by_label("play").click();
    h.step();
    assert!(h.state().session.playing);
    h.state_mut().session.playing = false;
    h.run();
    tab(&mut h, Drawer::Simulation);
    assert_eq!(h.state().layout.drawer, None);
    // The status line stays.
    assert!(h.query_all_by_label_contains("t = ").next().is_some());
    assert!(h.state().widgets.contains_key("button/help"));
}

#[test]
fn a_tablet_upright_uses_drawers_and_a_laptop_the_side_panels() {
    let mut h = sized(768.0, 1024.0);
    h.run();
    assert!(h.state().layout.narrow);
    widgets_inside(&h, 768.0, "768 x 1024");
    let mut h = sized(1280.0, 800.0);
    h.run();
    assert!(!h.state().layout.narrow);
    assert!(
        h.state().widgets.contains_key("button/pick"),
        "the left panel is shown"
    );
    widgets_inside(&h, 1280.0, "1280 x 800");
    let view = h.state().drawn.view_rect.unwrap();
    assert!(view.width() > 500.0, "{view:?}");
}

#[test]
fn the_first_run_guide_is_remembered_once_closed_and_comes_back_with_help() {
    use qms::app::settings::{Settings, Store};
    let dir = std::env::temp_dir().join(format!("qms-guide-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let store = Store::File(dir.join("qms").join("settings.toml"));
    // A first start: nothing stored, the guide shows.
    assert_eq!(store.load(), Settings::default());
    let mut first = app();
    first.guide = qms::app::guide::GuideState::from_store(Some(store.clone()));
    let mut h = harness(first);
    h.run();
    assert!(h.state().widgets.contains_key("guide/window"));
    assert!(h.query_by_label_contains("aerial manipulator").is_some());
    // Its buttons do what they say.
    h.get_by_label("try FMRLC").click();
    h.run();
    assert_eq!(
        h.state().session.focused().kind,
        qms::control::ControllerKind::Fmrlc
    );
    h.get_by_label("got it").click();
    h.run();
    assert!(!h.state().guide.open);
    assert!(!h.state().widgets.contains_key("guide/window"));
    assert!(store.load().guide_dismissed, "remembered in {store:?}");
    // "?" brings it back; Esc closes it.
    h.get_by_label(" ? ").click();
    h.run();
    assert!(h.state().guide.open);
    h.key_press(eframe::egui::Key::Escape);
    h.run();
    assert!(!h.state().guide.open);
    // A second start remembers.
    let mut second = app();
    second.guide = qms::app::guide::GuideState::from_store(Some(store.clone()));
    assert!(second.guide.settings.guide_dismissed);
    assert!(!second.guide.open);
    // A damaged settings file is the defaults, not an error in the way.
    std::fs::write(
        dir.join("qms").join("settings.toml"),
        "guide_dismissed = \"maybe\"",
    )
    .unwrap();
    assert_eq!(store.load(), Settings::default());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_default_camera_frames_the_vehicle_and_the_payload_and_follow_keeps_the_arm() {
    let mut h = harness(app());
    h.run();
    let app = h.state();
    let view = app.drawn.view_rect.unwrap();
    let body = app.drawn.body_screen.unwrap();
    let ee = app.drawn.ee_screen.unwrap();
    let p = app.session.focused().payload.position_world_m;
    let size = [f64::from(view.width()), f64::from(view.height())];
    let payload = app.view.camera.project([p.x, p.y, p.z], size).unwrap();
    let payload = view.min + eframe::egui::vec2(payload[0] as f32, payload[1] as f32);
    for (name, s) in [("body", body), ("gripper", ee), ("payload", payload)] {
        assert!(
            view.shrink(10.0).contains(s),
            "{name} at {s:?} outside {view:?}"
        );
    }
    // Close: the body and the payload span a good part of the view's height (the framing
    // also holds where the plan flies, 1.8 m away).
    assert!(
        (payload.y - body.y).abs() > 0.15 * view.height(),
        "body {body:?} payload {payload:?} in {view:?}"
    );
    // Follow: the camera looks between the body and the gripper as the vehicle moves.
    h.state_mut().view.follow = true;
    h.state_mut().session.playing = true;
    for _ in 0..20 {
        h.step();
    }
    let app = h.state();
    let q = app.session.focused().state.plant.q;
    let ee = app
        .session
        .focused()
        .sim
        .ee_actual(&app.session.focused().state)
        .position;
    let t = app.view.camera.target;
    assert!(
        (t[2] - 0.5 * (q[2] + ee[2])).abs() < 0.05,
        "{t:?} {q:?} {ee:?}"
    );
}

#[test]
fn the_default_camera_keeps_the_vehicle_in_view_through_the_paper_scenario() {
    let mut h = harness(app());
    h.run();
    // The paper scenario picks at 15 s and places 1.8 m away by 60 s; the camera stays put.
    for t in [15.0, 30.0, 45.0, 60.0] {
        while h.state().session.time_s() < t {
            h.state_mut().session.step_once();
        }
        h.run();
        let app = h.state();
        let view = app.drawn.view_rect.unwrap();
        for (name, s) in [
            ("body", app.drawn.body_screen.unwrap()),
            ("gripper", app.drawn.ee_screen.unwrap()),
        ] {
            assert!(
                view.shrink(10.0).contains(s),
                "{name} at {s:?} outside {view:?} at {t} s"
            );
        }
    }
}

#[test]
fn the_identification_window_fits_a_phone() {
    let mut h = sized(390.0, 844.0);
    h.run();
    h.state_mut().start_identification();
    h.run();
    assert!(h.state().layout.narrow && h.state().identification.result.is_some());
    drawn_and_inside(
        &h,
        &[
            "ident/run",
            "ident/stand",
            "ident/plot/thrust",
            "ident/fit_table",
            "ident/apply",
            "ident/mixer_table",
        ],
        390.0,
        "the Identification window at 390 x 844",
    );
}

#[test]
fn the_robustness_window_fits_a_phone() {
    let mut h = sized(390.0, 844.0);
    h.run();
    h.state_mut().start_robustness();
    for _ in 0..5 {
        h.step();
    }
    assert!(h.state().layout.narrow && h.state().robustness.open);
    drawn_and_inside(
        &h,
        &[
            "robustness/from",
            "robustness/step",
            "robustness/progress",
            "robustness/error",
        ],
        390.0,
        "the Robustness window at 390 x 844",
    );
    if let Some(l) = &mut h.state_mut().robustness.live {
        l.cancel();
    }
}

#[test]
fn the_views_hint_line_is_whole_inside_the_view_in_compare_mode() {
    for (w, hgt) in [(1280.0, 800.0), (1024.0, 700.0)] {
        let mut h = sized(w, hgt);
        h.run();
        let kinds = qms::control::ControllerKind::all();
        h.state_mut().session.set_compare(&kinds).unwrap();
        h.run();
        let view = h.state().drawn.view_rect.unwrap();
        let hint = h.state().widgets["view/hint"];
        assert!(
            view.contains_rect(hint),
            "{w} x {hgt}: the hint {hint:?} is cut off by the view {view:?}"
        );
    }
}

#[test]
fn a_tap_on_a_tab_opens_its_drawer_at_a_frame_a_second() {
    use eframe::egui::{Event, PointerButton, TouchDeviceId, TouchId, TouchPhase};
    use qms::app::layout::Drawer;
    let mut h = sized(390.0, 844.0);
    h.run();
    let mut now_s = 100.0;
    // What eframe hands egui for a touch (the pointer events and the touch), in the frame
    // drawn at `now_s`; frames a second apart as on a loaded software-rendered page.
    let mut frame =
        |h: &mut egui_kittest::Harness<'static, qms::app::QmsApp>, pos, phase: TouchPhase| {
            let pressed = phase == TouchPhase::Start;
            h.event(Event::PointerButton {
                pos,
                button: PointerButton::Primary,
                pressed,
                modifiers: Default::default(),
            });
            if !pressed {
                h.event(Event::PointerGone);
            }
            h.event(Event::Touch {
                device_id: TouchDeviceId(1),
                id: TouchId(0),
                phase,
                pos,
                force: None,
            });
            now_s += 1.0;
            h.input_mut().time = Some(now_s);
            h.step();
        };
    // The press seen by one frame, the release by the next a second later (egui's click
    // wants a release within 0.8 s of the press, as the frames measure it).
    let mut tap = |h: &mut egui_kittest::Harness<'static, qms::app::QmsApp>, widget: &str| {
        let pos = h.state().widgets[widget].center();
        frame(h, pos, TouchPhase::Start);
        frame(h, pos, TouchPhase::End);
    };
    for d in Drawer::ALL {
        tap(&mut h, &format!("tab/{}", d.key()));
        assert_eq!(h.state().layout.drawer, Some(d), "a tap on the {d:?} tab");
        h.step();
        assert_eq!(h.state().layout.drawer, Some(d), "one tap toggles once");
    }
    tap(&mut h, "tab/share");
    assert_eq!(
        h.state().layout.drawer,
        None,
        "a tap on the open tab closes it"
    );
    tap(&mut h, "tab/move_target");
    assert!(h.state().layout.touch_target);
    // A quick tap (press and release in one frame) still counts once.
    let pos = h.state().widgets["tab/plots"].center();
    for pressed in [true, false] {
        h.event(Event::PointerButton {
            pos,
            button: PointerButton::Primary,
            pressed,
            modifiers: Default::default(),
        });
    }
    h.event(Event::PointerGone);
    h.step();
    assert_eq!(h.state().layout.drawer, Some(Drawer::Plots));
    h.step();
    assert_eq!(h.state().layout.drawer, Some(Drawer::Plots));
    // A press on a tab released in the view (a drag) is not a tap.
    let from = h.state().widgets["tab/simulation"].center();
    let to = h.state().drawn.view_rect.unwrap().center();
    let button = |pos, pressed| Event::PointerButton {
        pos,
        button: PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    h.event(button(from, true));
    h.step();
    h.event(Event::PointerMoved(to));
    h.event(button(to, false));
    h.event(Event::PointerGone);
    h.step();
    assert_eq!(h.state().layout.drawer, Some(Drawer::Plots));
}

#[test]
fn the_side_panels_show_their_scroll_bar_and_their_last_section_whole_at_the_end() {
    use eframe::egui::{Event, MouseWheelUnit, vec2};
    for (w, hgt) in [(1280.0, 800.0), (1024.0, 640.0), (1400.0, 1400.0)] {
        let mut h = sized(w, hgt);
        h.run();
        for panel_name in ["panel/controls", "panel/controller"] {
            let panel = h.state().widgets[panel_name];
            let content = h.state().widgets[&format!("{panel_name}/content")];
            let overflows = content.height() > panel.height();
            // A bar beside the content (its own room) when it is taller than the panel; none
            // when it fits.
            assert_eq!(
                content.width() < panel.width() - 4.0,
                overflows,
                "{w} x {hgt}: {panel_name} {panel:?}, content {content:?}"
            );
        }
        let panel = h.state().widgets["panel/controls"];
        h.event(Event::PointerMoved(panel.center()));
        for _ in 0..10 {
            h.event(Event::MouseWheel {
                unit: MouseWheelUnit::Point,
                delta: vec2(0.0, -400.0),
                modifiers: Default::default(),
                phase: eframe::egui::TouchPhase::Move,
                source: eframe::egui::MouseWheelSource::Wheel,
            });
            h.step();
        }
        // The scroll's animation settles.
        h.run_steps(40);
        let panel = h.state().widgets["panel/controls"];
        let last = h.state().widgets["button/frame"];
        assert!(
            last.min.y >= panel.min.y && last.max.y <= panel.max.y - 4.0,
            "{w} x {hgt}: the View section's last button at {last:?} is cut by, or touches, the panel {panel:?}"
        );
    }
}

#[test]
fn the_timelines_buttons_keep_clear_of_the_windows_edge_on_every_screen() {
    for (w, hgt) in [
        (1280.0, 800.0),
        (1024.0, 640.0),
        (768.0, 1024.0),
        (390.0, 844.0),
    ] {
        let mut h = sized(w, hgt);
        h.run();
        for _ in 0..3000 {
            h.state_mut().session.step_once();
        }
        h.step();
        h.state_mut().show_step(1500);
        h.run();
        assert!(h.state().reviewing());
        let bar = h.state().widgets["timeline/bar"];
        // The harness's root has a margin of 8 points on each side.
        let edge = w - 8.0;
        for name in ["timeline/resume", "timeline/live"] {
            let r = h.state().widgets[name];
            assert!(
                r.max.x <= edge - 4.0 && r.min.x >= 8.0,
                "{w} x {hgt}: {name} at {r:?}, the window's edge at {edge}"
            );
        }
        assert!(bar.width() >= 120.0, "{w} x {hgt}: the bar {bar:?}");
        assert!(bar.max.x <= edge, "{w} x {hgt}: the bar {bar:?}");
    }
}

#[test]
fn a_phones_status_line_is_one_row_whatever_it_says() {
    let (w, hgt) = (390.0, 844.0);
    let mut h = sized(w, hgt);
    h.run();
    let one_row = |h: &egui_kittest::Harness<'static, qms::app::QmsApp>, what: &str| {
        let panel = h.state().widgets["panel/status"];
        let help = h.state().widgets["button/help"];
        assert!(
            panel.height() < help.height() + 16.0 && panel.max.x <= w - 8.0 + 0.5,
            "{what}: the status line {panel:?} is more than its row ({help:?})"
        );
    };
    one_row(&h, "paused");
    h.state_mut().session.message =
        "opened a link's run of 120.00 s at t = 90.00 s, and a long message after it".into();
    h.state_mut().session.playing = true;
    for _ in 0..5 {
        h.step();
    }
    one_row(&h, "flying with a long message");
    assert!(
        h.query_by_label_contains("opened a link's run").is_some(),
        "the message is still there, cut"
    );
    h.state_mut().session.playing = false;
    for _ in 0..2000 {
        h.state_mut().session.step_once();
    }
    h.step();
    h.state_mut().show_step(500);
    h.run();
    one_row(&h, "reviewing");
    h.state_mut().back_to_live();
    // A crash: its reset buttons and what happened, on the same row.
    let s = &mut h.state_mut().session;
    // The vehicle put below the ground: the next step stops it.
    s.focused_mut().state.plant.q[2] = -0.5;
    for _ in 0..100 {
        if !s.focused().state.plant.status.is_running() {
            break;
        }
        s.step_once();
    }
    assert!(!s.focused().state.plant.status.is_running(), "it crashed");
    h.run();
    assert!(h.state().widgets.contains_key("status/reset_defaults"));
    one_row(&h, "crashed");
    // A laptop's line wraps a long message, but stays a line or two.
    let mut h = sized(1280.0, 800.0);
    h.state_mut().session.message = "t = 15.00 s: scenario event skipped: the gripper already holds a payload, and more words after that to fill the line twice over".into();
    for _ in 0..60 {
        h.step();
    }
    let panel = h.state().widgets["panel/status"];
    let help = h.state().widgets["button/help"];
    assert!(
        panel.height() < 2.0 * help.height() + 24.0,
        "a laptop's status line {panel:?} for a row of {help:?}"
    );
}
