//! The headless app's harness (egui_kittest) and a click at a screen position, for the UI
//! tests.

use egui_kittest::Harness;
use qms::app::QmsApp;
use qms::interactive::Session;
use qms::scenario::Scenario;

/// The real app UI at 1400 x 900 points, 20 ms per frame.
pub fn harness(app: QmsApp) -> Harness<'static, QmsApp> {
    harness_sized(app, 1400.0, 900.0)
}

/// The real app UI on a screen of `width` x `height` points, 20 ms per frame.
pub fn harness_sized(app: QmsApp, width: f32, height: f32) -> Harness<'static, QmsApp> {
    Harness::builder()
        .with_size(eframe::egui::vec2(width, height))
        .with_step_dt(0.02)
        .with_max_steps(4)
        .with_context_setup(qms::app::fonts::install)
        .build_ui_state(|ui, app: &mut QmsApp| app.frame(ui), app)
}

/// The app on the paper scenario, paused, without a GPU renderer.
pub fn app() -> QmsApp {
    let mut session = Session::new(Scenario::paper());
    session.playing = false;
    QmsApp::with_session(session, false)
}

/// A primary-button drag from `from` by `by` in `moves` equal pointer moves, a frame each,
/// then the release and a frame after it.
pub fn drag(
    h: &mut Harness<'static, QmsApp>,
    from: eframe::egui::Pos2,
    by: eframe::egui::Vec2,
    moves: usize,
) {
    use eframe::egui::{Event, Modifiers, PointerButton};
    h.event(Event::PointerMoved(from));
    h.event(Event::PointerButton {
        pos: from,
        button: PointerButton::Primary,
        pressed: true,
        modifiers: Modifiers::NONE,
    });
    h.step();
    for k in 1..=moves {
        h.event(Event::PointerMoved(from + by * (k as f32 / moves as f32)));
        h.step();
    }
    h.event(Event::PointerButton {
        pos: from + by,
        button: PointerButton::Primary,
        pressed: false,
        modifiers: Modifiers::NONE,
    });
    h.step();
}

/// A click (press and release) at a screen position.
pub fn click_at(h: &mut Harness<'static, QmsApp>, at: eframe::egui::Pos2) {
    use eframe::egui::{Event, Modifiers, PointerButton};
    h.event(Event::PointerMoved(at));
    h.step();
    for pressed in [true, false] {
        h.event(Event::PointerButton {
            pos: at,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
        h.step();
    }
}

/// Frames until the recorded run being opened (a link, a recording) is replayed and shown;
/// the frames it took. Panics after 10,000 frames.
pub fn until_opened(h: &mut Harness<'static, QmsApp>) -> u64 {
    let mut frames = 0;
    while h.state().opening().is_some() {
        assert!(frames < 10_000, "still opening after {frames} frames");
        h.step();
        frames += 1;
    }
    frames
}
