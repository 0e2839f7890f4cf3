//! Opening a recorded run (a share link, a recording file, `qms --link`): the core's
//! [`Replay`] flown a slice at a time within each frame's budget, so the page keeps drawing
//! through an hour of flight; a window shows how far it is ("replaying 1,240 of 3,600 s")
//! with a cancel. When it ends, the replayed session, its timeline and the recorded camera
//! replace the app's; cancelled or refused, the app's session stays as it was.

use super::*;
use crate::timeline::recording::{Recording, View};
use crate::timeline::replay::Replay;
use format::whole;

/// The share of a frame's interval the replay may take, and its bounds, ms: the page keeps
/// drawing (at 60 frames a second 10 ms of each 16.7 ms frame; on a software-rendered page at
/// 3 frames a second 100 ms of each 330 ms).
pub const OPENING_BUDGET_SHARE: f64 = 0.6;
/// See [`OPENING_BUDGET_SHARE`].
pub const OPENING_BUDGET_MS: (f64, f64) = (8.0, 100.0);

/// A recorded run being opened.
#[derive(Debug)]
pub struct Opening {
    replay: Replay,
    /// The instant to show once replayed, session steps.
    at_step: u64,
    /// The recorded camera.
    view: Option<View>,
    /// What is opened ("a link", the file's name), for the messages.
    pub(super) what: String,
}

impl Opening {
    /// Simulated time replayed and the recording's length, s.
    pub fn progress_s(&self) -> (f64, f64) {
        let dt = self.replay.dt_s();
        (
            self.replay.steps() as f64 * dt,
            self.replay.end_step() as f64 * dt,
        )
    }
}

impl QmsApp {
    /// Open a recording (`what` names it in messages): checked now (an error leaves the app
    /// as it is), then replayed over the next frames ([`QmsApp::opening`]); at the end its
    /// camera is taken and its instant shown (paused).
    pub fn open_recording(&mut self, recording: &Recording, what: &str) -> Result<(), String> {
        let replay = recording.start_replay().map_err(|e| e.to_string())?;
        self.opening = Some(Opening {
            replay,
            at_step: recording.at_step,
            view: recording.view,
            what: what.to_owned(),
        });
        Ok(())
    }

    /// The recorded run being opened, if any.
    pub fn opening(&self) -> Option<&Opening> {
        self.opening.as_ref()
    }

    /// Replay within this frame's budget; at the end, show the replayed run.
    pub(super) fn opening_frame(&mut self, ctx: &egui::Context) {
        let Some(opening) = &mut self.opening else {
            return;
        };
        let budget_ns = (self.frame_stats.interval_s * 1e3 * OPENING_BUDGET_SHARE)
            .clamp(OPENING_BUDGET_MS.0, OPENING_BUDGET_MS.1)
            * 1e6;
        let start = clock_ns();
        while !opening.replay.slice() && clock_ns() - start < budget_ns {}
        ctx.request_repaint();
        if !opening.replay.is_done() {
            return;
        }
        let Some(opening) = self.opening.take() else {
            return;
        };
        if let Err(e) = self.install(opening) {
            self.share.notice = Some(format!(
                "This recorded run was not opened: {e}. The session is as it was."
            ));
            self.session.message = format!("not opened: {e}");
        }
    }

    /// The replayed run in place of the app's: its session, timeline, camera, instant.
    fn install(&mut self, opening: Opening) -> Result<(), String> {
        let (mut live, timeline) = opening.replay.finish().map_err(|e| e.to_string())?;
        live.clock = Some(clock_ns);
        live.playing = false;
        self.timeline = timeline;
        self.review = None;
        let end = live.steps();
        self.session = live;
        if opening.at_step < end {
            self.show_step(opening.at_step);
        }
        if let Some(v) = &opening.view {
            self.view.camera.target = v.target_m;
            self.view.camera.yaw_rad = v.yaw_rad;
            self.view.camera.pitch_rad = v.pitch_rad;
            self.view.camera.distance_m = v.distance_m;
            self.view.follow = v.follow;
            // The recorded camera, not the start-up framing of the first frame.
            self.view.frame_pending = false;
        }
        self.session.message = format!(
            "opened {} of {:.2} s at t = {:.2} s",
            opening.what,
            end as f64 * self.session.focused().sim.plant_dt_s,
            self.session.time_s()
        );
        Ok(())
    }
}

/// The opening's window: how far the replay is, and a cancel; whether it was cancelled.
pub(super) fn opening_window(
    ctx: &egui::Context,
    opening: &Opening,
    widgets: &mut Widgets,
) -> bool {
    let (done_s, end_s) = opening.progress_s();
    let what = opening.what.clone();
    let mut cancel = false;
    egui::Window::new("Opening a recorded run")
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_TOP, egui::vec2(0.0, 40.0))
        .show(ctx, |ui| {
            ui.label(format!(
                "Replaying {what}: {} of {} s of flight",
                whole(done_s),
                whole(end_s)
            ));
            let bar = ui.add(
                egui::ProgressBar::new((done_s / end_s.max(1e-9)).clamp(0.0, 1.0) as f32)
                    .desired_width(280.0)
                    .show_percentage(),
            );
            widgets.insert("opening/progress".into(), bar.rect);
            let c = ui
                .button("cancel")
                .on_hover_text("stop opening it; the session stays as it is");
            widgets.insert("opening/cancel".into(), c.rect);
            cancel = c.clicked();
        });
    cancel
}
