//! The timeline under the 3D view: the recorded range with markers (picks, places, the stop,
//! the user's inputs), the instant shown; drag or click to show any recorded instant exactly
//! (the core's [`Timeline`](crate::timeline::Timeline) replays from the nearest snapshot),
//! play it back at a chosen speed, resume the live run from it (the recorded future is
//! dropped) or go back to live. While an instant is shown the live run waits aside, unchanged,
//! and the panels that would change it are disabled.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::*;
use crate::timeline::MarkerKind;

/// The live run set aside while a recorded instant is shown.
#[derive(Debug)]
pub struct Review {
    /// The live session, unchanged while reviewing.
    pub live: Session,
    /// Whether the shown instant plays forwards.
    pub playing: bool,
    /// Playback speed, simulated seconds per real second.
    pub speed: f64,
    /// Real time not yet played, s.
    carry_s: f64,
}

/// The review's buttons after the bar.
const RESUME: &str = "resume from here";
/// See [`RESUME`].
const BACK_TO_LIVE: &str = "back to live";

/// The shortest the bar is drawn, points.
const MIN_BAR_WIDTH: f32 = 120.0;

/// The width of what follows the bar ([`after_bar`]) in `ui`'s fonts and spacing,
/// with the gap before it and a margin after it, points.
fn after_bar_width(ui: &egui::Ui, time_text: &str, reviewing: bool) -> f32 {
    let text = |t: &str, style: egui::TextStyle| {
        egui::WidgetText::from(t)
            .into_galley(ui, Some(egui::TextWrapMode::Extend), f32::INFINITY, style)
            .size()
            .x
    };
    let gap = ui.spacing().item_spacing.x;
    let button = |t: &str| text(t, egui::TextStyle::Button) + 2.0 * ui.spacing().button_padding.x;
    let mut width = gap + text(time_text, egui::TextStyle::Body);
    if reviewing {
        width += gap + button(RESUME) + gap + button(BACK_TO_LIVE);
    }
    // A margin after the last button, so it does not touch the window's edge.
    width + 2.0 * gap
}

/// The playback speeds offered.
const SPEEDS: [f64; 6] = [0.1, 0.25, 0.5, 1.0, 2.0, 4.0];

impl QmsApp {
    /// The live session (the one aside while reviewing).
    pub fn live(&self) -> &Session {
        self.review.as_ref().map_or(&self.session, |r| &r.live)
    }

    /// Whether a recorded instant is shown instead of the live run.
    pub fn reviewing(&self) -> bool {
        self.review.is_some()
    }

    /// Show the recorded instant `step` (entering review if live).
    pub fn show_step(&mut self, step: u64) {
        if self.review.is_none() {
            let shown = self.timeline.session_at(&self.session, step);
            let live = std::mem::replace(&mut self.session, shown);
            self.review = Some(Review {
                live,
                playing: false,
                speed: 1.0,
                carry_s: 0.0,
            });
        } else if let Some(r) = &self.review {
            self.session = self.timeline.session_at(&r.live, step);
        }
        self.session.message = format!("showing t = {:.2} s", self.session.time_s());
    }

    /// Continue the live run from the shown instant; the recorded future is dropped.
    pub fn resume_here(&mut self) {
        if let Some(r) = self.review.take() {
            let mut resumed = self.timeline.resume(&r.live, self.session.steps());
            resumed.playing = true;
            self.session = resumed;
        }
    }

    /// Back to the live run as it was.
    pub fn back_to_live(&mut self) {
        if let Some(r) = self.review.take() {
            self.session = r.live;
            self.session.message = "back to the live run".into();
        }
    }

    /// Once a frame, before the panels: follow the live run, or play the shown instant.
    pub(super) fn timeline_frame(&mut self, real_dt_s: f64) {
        // A new session (reset, another scenario) ends any review: its live run is gone.
        if self
            .review
            .as_ref()
            .is_some_and(|r| r.live.epoch() != self.session.epoch())
        {
            self.review = None;
        }
        match &mut self.review {
            None => self.timeline.observe(&self.session),
            Some(r) if r.playing => {
                r.carry_s += real_dt_s.clamp(0.0, 0.25) * r.speed;
                let dt = self.session.focused().sim.plant_dt_s;
                let steps = (r.carry_s / dt).floor().min(2_000.0);
                r.carry_s -= steps * dt;
                let taken = self.timeline.play(&r.live, &mut self.session, steps as u64);
                if self.session.steps() >= r.live.steps() || (taken == 0 && steps > 0.0) {
                    r.playing = false;
                }
            }
            Some(_) => {}
        }
    }

    /// The timeline bar, and on a wide screen the share row under it; what the bar asks
    /// for done.
    pub(super) fn timeline_bar(&mut self, ui: &mut egui::Ui) {
        let live = self.live();
        let bar = Bar {
            range_steps: self.timeline.range_steps(live),
            dt_s: live.focused().sim.plant_dt_s,
            shown_step: self.session.steps(),
            markers: self.timeline.markers(live),
        };
        match bar.ui(ui, self.review.as_mut(), &mut self.widgets) {
            Some(TimelineAction::Show(step)) => self.show_step(step),
            Some(TimelineAction::Resume) => self.resume_here(),
            Some(TimelineAction::BackToLive) => self.back_to_live(),
            None => {}
        }
        // On a narrow screen the summary and the share buttons are in the Share drawer.
        if !self.layout.narrow {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new(self.timeline_summary()).small());
                ui.separator();
                self.share_row(ui);
            });
        }
    }

    /// What the timeline keeps, in a line.
    pub(super) fn timeline_summary(&self) -> String {
        let live = self.live();
        let (a, b) = self.timeline.range_steps(live);
        let dt = live.focused().sim.plant_dt_s;
        let kept = self.timeline.bytes(live);
        let per_minute = kept as f64 / ((b - a).max(1) as f64 * dt / 60.0);
        format!(
            "recorded {:.1} to {:.1} s: {} snapshots, {:.2} MB ({:.2} MB per simulated minute; a snapshot a second for 5 min, one per 10 s back to 30 min)",
            a as f64 * dt,
            b as f64 * dt,
            self.timeline.snapshots(),
            kept as f64 / 1e6,
            per_minute / 1e6
        )
    }
}

/// What the bar asks the app for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum TimelineAction {
    /// Show the recorded instant at this step.
    Show(u64),
    /// Continue the live run from the instant shown.
    Resume,
    /// Back to the live run.
    BackToLive,
}

/// What the bar shows: the recorded range, the instant shown, the markers.
struct Bar {
    /// The recorded range, plant steps.
    range_steps: (u64, u64),
    /// The plant step, s.
    dt_s: f64,
    /// The step shown.
    shown_step: u64,
    /// Picks, places, the stop, the inputs.
    markers: Vec<crate::timeline::Marker>,
}

impl Bar {
    /// The bar: play and its speed while reviewing, the range with its markers and the
    /// instant shown, the time and the review's buttons; the action asked for.
    fn ui(
        &self,
        ui: &mut egui::Ui,
        mut review: Option<&mut Review>,
        widgets: &mut Widgets,
    ) -> Option<TimelineAction> {
        let (a, b) = self.range_steps;
        let dt = self.dt_s;
        let shown = self.shown_step;
        let markers = &self.markers;
        let reviewing = review.is_some();
        let mut action = None;
        let second_row = ui.horizontal(|ui| {
            if reviewing {
                let playing = review.as_ref().is_some_and(|r| r.playing);
                let play = ui
                    .button(if playing { "pause" } else { "play" })
                    .on_hover_text("play the recorded run from the shown instant");
                widgets.insert("timeline/play".into(), play.rect);
                if play.clicked()
                    && let Some(r) = review.as_deref_mut()
                {
                    r.playing = !r.playing;
                }
                if let Some(r) = review {
                    egui::ComboBox::from_id_salt("timeline_speed")
                        .selected_text(format!("{}x", r.speed))
                        .width(56.0)
                        .show_ui(ui, |ui| {
                            for s in SPEEDS {
                                ui.selectable_value(&mut r.speed, s, format!("{s}x"));
                            }
                        })
                        .response
                        .on_hover_text("playback speed");
                }
            } else {
                ui.label(RichText::new("LIVE").color(Color32::from_rgb(200, 40, 40)))
                    .on_hover_text(
                        "the run is recorded as it goes; drag the timeline to look back",
                    );
            }
            // Room for the time and the review's buttons after the bar, measured in this
            // style's fonts and spacing; where the bar would be shorter than
            // [`MIN_BAR_WIDTH`] with them (a phone), they go on a row of their own.
            let time_text = format!("t = {:.2} s of {:.2} s", shown as f64 * dt, b as f64 * dt);
            let after = after_bar_width(ui, &time_text, reviewing);
            let own_row = ui.available_width() - after < MIN_BAR_WIDTH;
            let width = if own_row {
                ui.available_width() - ui.spacing().item_spacing.x
            } else {
                ui.available_width() - after
            }
            .max(MIN_BAR_WIDTH);
            let (rect, response) =
                ui.allocate_exact_size(egui::vec2(width, 22.0), egui::Sense::click_and_drag());
            widgets.insert("timeline/bar".into(), rect);
            let x_of = |step: u64| {
                let f = if b > a {
                    (step - a.min(step)) as f32 / (b - a) as f32
                } else {
                    1.0
                };
                rect.left() + f.clamp(0.0, 1.0) * rect.width()
            };
            let painter = ui.painter_at(rect);
            painter.rect_filled(rect, 3.0, Color32::from_gray(222));
            let mid = rect.center().y;
            for m in markers {
                let step = (m.time_s / dt).round() as u64;
                let x = x_of(step);
                let color = match m.kind {
                    MarkerKind::Pick => Color32::from_rgb(30, 150, 60),
                    MarkerKind::Place => Color32::from_rgb(40, 90, 200),
                    MarkerKind::Stop => Color32::from_rgb(210, 30, 30),
                    MarkerKind::Input => Color32::from_gray(120),
                };
                let h = if m.kind == MarkerKind::Input {
                    5.0
                } else {
                    9.0
                };
                painter.line_segment(
                    [egui::pos2(x, mid - h), egui::pos2(x, mid + h)],
                    egui::Stroke::new(2.0, color),
                );
            }
            let x = x_of(shown);
            painter.rect_filled(
                egui::Rect::from_center_size(egui::pos2(x, mid), egui::vec2(6.0, 20.0)),
                2.0,
                if reviewing {
                    Color32::from_rgb(230, 140, 20)
                } else {
                    Color32::from_rgb(200, 40, 40)
                },
            );
            let step_at = |px: f32| {
                let f = ((px - rect.left()) / rect.width()).clamp(0.0, 1.0);
                a + (f64::from(f) * (b - a) as f64).round() as u64
            };
            if (response.dragged() || response.clicked())
                && let Some(p) = response.interact_pointer_pos()
            {
                let step = step_at(p.x);
                if step != shown || !reviewing {
                    action = Some(TimelineAction::Show(step));
                }
            }
            let response = response.on_hover_ui_at_pointer(|ui| {
                if let Some(p) = ui.ctx().pointer_hover_pos() {
                    let step = step_at(p.x);
                    let t = step as f64 * dt;
                    let near: Vec<&str> = markers
                        .iter()
                        .filter(|m| (x_of((m.time_s / dt).round() as u64) - p.x).abs() < 4.0)
                        .map(|m| m.label.as_str())
                        .collect();
                    ui.label(format!("t = {t:.2} s"));
                    for n in near {
                        ui.label(n);
                    }
                }
            });
            let _ = response;
            if !own_row {
                after_bar(ui, &time_text, reviewing, widgets, &mut action);
            }
            own_row.then_some(time_text)
        });
        if let Some(time_text) = second_row.inner {
            ui.horizontal(|ui| after_bar(ui, &time_text, reviewing, widgets, &mut action));
        }
        action
    }
}

/// What follows the bar: the time, and while reviewing "resume from here" and "back to
/// live" (their width: [`after_bar_width`]).
fn after_bar(
    ui: &mut egui::Ui,
    time_text: &str,
    reviewing: bool,
    widgets: &mut Widgets,
    action: &mut Option<TimelineAction>,
) {
    ui.label(time_text);
    if reviewing {
        let resume = ui.button(RESUME).on_hover_text(
            "continue the live run from this instant (the recorded future is dropped)",
        );
        widgets.insert("timeline/resume".into(), resume.rect);
        if resume.clicked() {
            *action = Some(TimelineAction::Resume);
        }
        let back = ui.button(BACK_TO_LIVE);
        widgets.insert("timeline/live".into(), back.rect);
        if back.clicked() {
            *action = Some(TimelineAction::BackToLive);
        }
    }
}
