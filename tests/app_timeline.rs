//! The app's timeline, links and recordings, driven through its widgets (egui_kittest):
//! scrubbing shows an earlier instant without touching the live run, resume continues from
//! it, "copy link" gives a link that another app opens at the same instant with the same
//! state, `qms run --link` writes the CSV the app exports, and a damaged link is refused with
//! a notice.
#![cfg(feature = "app")]

mod common;

use common::ui::{app, click_at, harness, until_opened};
use common::world;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use qms::app::QmsApp;
use qms::timeline::link;
use qms::timeline::recording::{RECORDING_VERSION, Recording, ScenarioSource};

/// `steps` plant steps, a frame every 250 (the timeline observes at frames).
fn fly(h: &mut Harness<'static, QmsApp>, steps: u64) {
    for _ in 0..steps / 250 {
        for _ in 0..250 {
            h.state_mut().session.step_once();
        }
        h.step();
    }
}

/// A session with a move, a gain edit through the panel and wind, 12 s in.
fn scripted() -> Harness<'static, QmsApp> {
    let mut h = harness(app());
    h.run();
    {
        let s = &mut h.state_mut().session;
        assert!(s.preview_target([0.3, -0.2, 1.0], [0.0, 0.0, 0.2]));
        s.commit_target().unwrap();
    }
    fly(&mut h, 4000);
    h.get_by_role_and_label(eframe::egui::accesskit::Role::SpinButton, "kp")
        .set_value_accesskit(7.5);
    h.step();
    h.state_mut().session.set_wind([1.0, 0.5, 0.0]).unwrap();
    fly(&mut h, 8000);
    h
}

#[test]
fn scrubbing_shows_an_earlier_instant_and_resume_continues_from_it() {
    let mut h = scripted();
    let live_before = world(&h.state().session);
    let steps = h.state().session.steps();
    assert!(
        h.state().session.journal().len() >= 3,
        "the move, the gain and the wind"
    );
    let bar = h.state().widgets["timeline/bar"];
    click_at(&mut h, bar.lerp_inside(eframe::egui::vec2(0.25, 0.5)));
    let a = h.state();
    assert!(a.reviewing());
    let shown = a.session.steps();
    let quarter = steps / 4;
    assert!(
        shown.abs_diff(quarter) < steps / 50,
        "shown {shown}, a quarter is {quarter}"
    );
    assert_eq!(
        world(a.live()),
        live_before,
        "the live run changed while scrubbing"
    );
    assert!(a.session.journal().iter().all(|e| e.step <= shown));
    let state = a.state_json();
    assert_eq!(state["timeline"]["reviewing"], true);
    assert_eq!(state["timeline"]["shown_step"], shown);
    // The status line says a past instant is shown, not "flying".
    h.step();
    let status = format!("reviewing t = {:.2} s", h.state().session.time_s());
    assert!(
        h.query_by_label_contains(&status).is_some(),
        "the status line shows `{status}`"
    );
    assert!(
        h.query_by_label("flying").is_none(),
        "no \"flying\" while reviewing"
    );
    // The panels that would change the shown instant are disabled: pick does nothing.
    let inputs = h.state().session.journal().len();
    h.get_by_label("pick (P)").click();
    h.step();
    assert_eq!(h.state().session.journal().len(), inputs);
    // Play it back, then resume from where it got to.
    let play = h.state().widgets["timeline/play"];
    click_at(&mut h, play.center());
    for _ in 0..10 {
        h.step();
    }
    let played = h.state().session.steps();
    assert!(
        played > shown,
        "playback did not move ({shown} -> {played})"
    );
    let resume = h.state().widgets["timeline/resume"];
    click_at(&mut h, resume.center());
    let a = h.state();
    assert!(!a.reviewing());
    let at = a.session.steps();
    assert!(
        at >= played && at < played + 200,
        "resumed at {at}, played to {played}"
    );
    assert!(a.session.journal().iter().all(|e| e.step <= at));
    assert!(a.session.playing);
    assert!(
        a.session.focused().history.samples.len() > 100,
        "the plots' history was rebuilt"
    );
    h.step();
    assert!(h.query_by_label("flying").is_some(), "live again: flying");
}

#[test]
fn a_copied_link_opens_in_another_app_at_the_same_instant_and_replays_headless() {
    let mut h = scripted();
    // Look at an earlier instant, then copy the link there.
    let bar = h.state().widgets["timeline/bar"];
    click_at(&mut h, bar.lerp_inside(eframe::egui::vec2(0.6, 0.5)));
    // A camera of the user's own, not the start-up framing.
    h.state_mut().view.camera.yaw_rad += 0.5;
    h.state_mut().view.camera.distance_m *= 1.3;
    h.get_by_label("copy link").click();
    h.step();
    let a = h.state();
    let url = a.share.last_link.clone().expect("a link was made");
    assert!(url.starts_with("http://127.0.0.1:8080/#run="), "{url}");
    assert_eq!(a.state_json()["link"], url.as_str());
    eprintln!(
        "the app's link after 12 s with a move, a gain edit and wind: {} characters",
        url.len()
    );
    assert!(url.len() < 2000);

    let mut other = harness(app());
    other.run();
    other.state_mut().open_link(&url).unwrap();
    until_opened(&mut other);
    let b = other.state();
    assert!(b.reviewing());
    assert_eq!(b.session.steps(), a.session.steps());
    assert_eq!(world(&b.session), world(&a.session));
    assert_eq!(world(b.live()), world(a.live()));
    assert_eq!(b.view.camera, a.view.camera);
    // Opened before the first frame (a page started from a link): the link's camera, not
    // the start-up framing.
    let mut opened = app();
    opened.open_link(&url).unwrap();
    let mut fresh = harness(opened);
    until_opened(&mut fresh);
    fresh.run();
    assert_eq!(
        fresh.state().view.camera,
        a.view.camera,
        "the link's camera at start-up"
    );

    // Headless: the same CSV as the app's export of the run.
    let dir = std::env::temp_dir().join(format!("qms-link-{}", std::process::id()));
    let (ok, out, err) = common::qms(&["run", "--link", &url, "--out", dir.to_str().unwrap()]);
    assert!(ok, "{out}{err}");
    let headless = std::fs::read_to_string(dir.join("link.csv")).unwrap();
    let exported = a.recording().run_csv().unwrap();
    assert!(
        headless == exported,
        "qms run --link differs from the app's export"
    );
    // And it is the run the app flew: the shown instant's plot window is the CSV's end.
    let mut rec = qms::run::CsvRecorder::with_air_columns(Vec::new(), true);
    for s in &a.session.focused().history.samples {
        qms::run::Recorder::record(&mut rec, s, &[]);
    }
    let window = String::from_utf8(rec.finish().unwrap()).unwrap();
    let window_rows: Vec<&str> = window.lines().skip(1).collect();
    let csv_rows: Vec<&str> = headless.lines().skip(1).collect();
    assert!(window_rows.len() > 100);
    assert!(
        csv_rows.ends_with(&window_rows),
        "the app's samples are not the headless run's"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_damaged_link_is_refused_with_a_notice_and_the_default_scenario_stays() {
    let mut h = scripted();
    h.get_by_label("copy link").click();
    h.step();
    let url = h.state().share.last_link.clone().unwrap();
    let mut other = harness(app());
    other.run();
    let fresh = world(&other.state().session);
    let cut = &url[..url.len() / 2];
    let e = other.state_mut().open_link(cut).unwrap_err();
    assert!(e.contains("damaged"), "{e}");
    other.run();
    let b = other.state();
    assert_eq!(
        world(&b.session),
        fresh,
        "a refused link changed the session"
    );
    assert!(
        b.share
            .notice
            .as_deref()
            .is_some_and(|n| n.contains("damaged"))
    );
    assert!(
        other
            .query_by_label_contains("This link was not opened")
            .is_some()
    );
    let dismiss = other.state().widgets["notice/dismiss"];
    click_at(&mut other, dismiss.center());
    assert!(other.state().share.notice.is_none());
}

#[test]
fn a_saved_recording_opens_again_at_its_instant() {
    let h = scripted();
    let rec = h.state().recording();
    let mut other = harness(app());
    other.run();
    other
        .state_mut()
        .open_recording_text("run.qms.json", rec.to_json().as_bytes());
    until_opened(&mut other);
    assert_eq!(world(&other.state().session), world(&h.state().session));
    // Another version is refused with its message; nothing changes.
    let newer = rec
        .to_json()
        .replace("\"qms_recording\": 1", "\"qms_recording\": 7");
    let before = world(&other.state().session);
    other
        .state_mut()
        .open_recording_text("new.qms.json", newer.as_bytes());
    let msg = other.state().session.message.clone();
    assert!(msg.contains("version 7"), "{msg}");
    assert_eq!(world(&other.state().session), before);
}

/// A link to `seconds` of the paper scenario's flight with no input, shown at `at_s`.
fn long_link(seconds: u64, at_s: u64) -> (Recording, String) {
    let rec = Recording {
        qms_recording: RECORDING_VERSION,
        scenario: ScenarioSource::Builtin("paper".into()),
        end_step: seconds * 1000,
        at_step: at_s * 1000,
        view: None,
        journal: Vec::new(),
    };
    let url = link::link(link::DEFAULT_BASE_URL, &rec);
    (rec, url)
}

#[test]
fn a_long_link_opens_over_many_frames_showing_how_far_it_is() {
    let (rec, url) = long_link(120, 90);
    let mut h = harness(app());
    h.run();
    let fresh = world(&h.state().session);
    h.state_mut().open_link(&url).unwrap();
    assert_eq!(
        world(&h.state().session),
        fresh,
        "nothing flown before a frame"
    );
    let mut done = Vec::new();
    while let Some(o) = h.state().opening() {
        let (done_s, end_s) = o.progress_s();
        assert_eq!(end_s, 120.0);
        done.push(done_s);
        h.step();
        if h.state().opening().is_some() && done.len() > 1 {
            // The page keeps drawing: the window (after its first, sizing, frame) says how
            // far the replay is.
            assert!(
                h.query_by_label_contains("Replaying a link's run")
                    .is_some(),
                "no progress shown"
            );
            assert_eq!(world(&h.state().session), fresh, "replaced before the end");
        }
        assert!(done.len() < 10_000);
    }
    assert!(
        done.len() >= 3 && done.windows(2).all(|w| w[1] > w[0]),
        "the replay advanced over several frames: {done:?}"
    );
    eprintln!(
        "120 s of flight opened in {} frames: {:?} s",
        done.len(),
        done
    );
    // The same run as a replay in one go, shown at its instant.
    let (whole, _) = rec.replay().unwrap();
    let a = h.state();
    assert_eq!(world(a.live()), world(&whole));
    assert!(a.reviewing());
    assert_eq!(a.session.steps(), 90_000);
    assert!(
        a.session
            .message
            .starts_with("opened a link's run of 120.00 s")
    );
}

#[test]
fn cancelling_a_link_being_opened_keeps_the_session() {
    let (_, url) = long_link(600, 10);
    let mut h = harness(app());
    h.run();
    let fresh = world(&h.state().session);
    h.state_mut().open_link(&url).unwrap();
    h.step();
    h.step();
    let (done_s, _) = h.state().opening().expect("still opening").progress_s();
    assert!(done_s > 0.0 && done_s < 600.0, "{done_s}");
    let cancel = h.state().widgets["opening/cancel"];
    click_at(&mut h, cancel.center());
    let a = h.state();
    assert!(a.opening().is_none());
    assert_eq!(
        world(&a.session),
        fresh,
        "a cancelled link changed the session"
    );
    assert!(!a.reviewing());
    assert!(
        a.session.message.contains("cancelled"),
        "{}",
        a.session.message
    );
    h.run();
    assert!(h.query_by_label_contains("Replaying").is_none());
}
