//! The status line: simulated time, real-time factor, frame rate and CPU per frame, the
//! controller, a push held by hand, flying or stopped (with why, and the ways back), the last
//! message.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::*;

/// The most simulated time one frame adds, s: a slower frame plays its flight in slow motion.
pub const MAX_FRAME_ADVANCE_S: f64 = 0.1;

/// How far back the frame rate and the speed are measured, s of wall time.
const WINDOW_S: f64 = 2.0;

/// One presented frame, as [`FrameStats`] keeps it.
#[derive(Clone, Copy, Debug)]
struct FrameSample {
    /// Wall-clock time it was drawn, s.
    wall_s: f64,
    /// Simulated time it added, s.
    sim_s: f64,
}

/// What the frames cost and how fast the simulation runs, for the status line and the hook:
/// measured on the wall clock over the last [`WINDOW_S`] seconds (frames presented, simulated
/// time added), not from the frame interval egui is told (which is clamped).
#[derive(Debug)]
pub struct FrameStats {
    /// CPU time of the last frame, s (from eframe).
    pub cpu_s: f32,
    /// CPU time summed over the frames after the first 30, s...
    pub cpu_sum_s: f64,
    /// ...and how many.
    pub cpu_frames: u64,
    /// Simulated over wall-clock time over the window (0 while paused).
    pub real_time_factor: f64,
    /// Wall time between presented frames over the window, s.
    pub interval_s: f64,
    /// The frames of the window, oldest first.
    window: std::collections::VecDeque<FrameSample>,
}

impl Default for FrameStats {
    fn default() -> Self {
        Self {
            cpu_s: 0.0,
            cpu_sum_s: 0.0,
            cpu_frames: 0,
            real_time_factor: 0.0,
            interval_s: 1.0 / 60.0,
            window: std::collections::VecDeque::new(),
        }
    }
}

impl FrameStats {
    /// A frame presented at `wall_s` (wall clock, s) that added `sim_s` of simulated time.
    pub fn record(&mut self, wall_s: f64, sim_s: f64) {
        if !wall_s.is_finite() {
            return;
        }
        // A gap longer than the window (an idle page, a tab in the background) starts over.
        if self
            .window
            .back()
            .is_some_and(|b| wall_s - b.wall_s > WINDOW_S || wall_s < b.wall_s)
        {
            self.window.clear();
        }
        self.window.push_back(FrameSample { wall_s, sim_s });
        while self
            .window
            .front()
            .is_some_and(|f| wall_s - f.wall_s > WINDOW_S)
        {
            self.window.pop_front();
        }
        if let (Some(first), Some(last)) = (self.window.front(), self.window.back()) {
            let span = last.wall_s - first.wall_s;
            let frames = self.window.len() - 1;
            if span > 0.0 && frames > 0 {
                self.interval_s = span / frames as f64;
                // The simulated time of the frames after the first, over the wall time they
                // took.
                let sim: f64 = self.window.iter().skip(1).map(|f| f.sim_s).sum();
                self.real_time_factor = sim / span;
            }
        }
    }

    /// Frames presented per second of wall time.
    pub fn fps(&self) -> f64 {
        1.0 / self.interval_s.max(1e-6)
    }

    /// The speed as the status line says it: `None` while paused; otherwise the text, and
    /// whether it is slow motion.
    pub fn speed_text(&self, playing: bool) -> Option<(String, bool)> {
        if !playing {
            return None;
        }
        let rtf = self.real_time_factor;
        if rtf >= 0.95 || self.window.len() < 2 {
            return Some((format!("real time (x{rtf:.2})"), false));
        }
        let frame_ms = self.interval_s * 1e3;
        let why = if self.interval_s > MAX_FRAME_ADVANCE_S {
            format!(
                "a frame takes {frame_ms:.0} ms and adds at most {:.0} ms of flight",
                MAX_FRAME_ADVANCE_S * 1e3
            )
        } else {
            format!("the steps of a frame take longer than its {frame_ms:.0} ms")
        };
        Some((format!("slow motion x{rtf:.2}: {why}"), true))
    }
}

/// The status line: it reads the frame statistics and acts on the session (reset), the
/// guide's switch (the "?" button) and the widget rectangles the tests press.
pub(super) fn status_line(
    ui: &mut egui::Ui,
    stats: &FrameStats,
    session: &mut Session,
    widgets: &mut Widgets,
    guide_open: &mut bool,
    live_time_s: Option<f64>,
    compact: bool,
) {
    // A phone's line (`compact`): one row, short words, the details on hover, the rest cut
    // with "…" rather than a second and third row over the view.
    // A label, its hover text if any; on a phone cut to the room left, and left out when
    // there is none.
    let label = |ui: &mut egui::Ui, text: RichText, hover: Option<&str>| {
        let r = if !compact {
            ui.label(text)
        } else if ui.available_width() >= 24.0 {
            ui.add(egui::Label::new(text).truncate())
        } else {
            return;
        };
        if let Some(h) = hover {
            r.on_hover_text(h);
        }
    };
    let line = |ui: &mut egui::Ui| {
        let help = ui
            .button(" ? ")
            .on_hover_text("the guide: what to try first, the keys and gestures (F1)");
        widgets.insert("button/help".into(), help.rect);
        if help.clicked() {
            *guide_open = !*guide_open;
        }
        // A stopped run's ways back come first, where they stay put from frame to frame
        // (the numbers after them change width every frame and the line wraps).
        if !session.focused().state.plant.status.is_running() {
            let reset = ui.button("reset");
            if reset.clicked() {
                session.reset();
            }
            // Gains that destabilized the loop would do it again: offer the defaults.
            let defaults = ui
                .button(if compact {
                    "default gains"
                } else {
                    "reset with default gains"
                })
                .on_hover_text("the scenario's start with the default RIC and FMRLC gains");
            if defaults.clicked() {
                session.reset_gains();
                session.reset();
            }
            widgets.insert("status/reset".into(), reset.rect);
            widgets.insert("status/reset_defaults".into(), defaults.rect);
            ui.separator();
        }
        let st = &session.focused().state.plant;
        // A phone with a stopped run: the ways back and what happened (its time in it) fill
        // the row; the time, speed and controller are for a flying one.
        if !compact || st.status.is_running() {
            label(ui, RichText::new(format!("t = {:.2} s", st.time_s)), None);
            ui.separator();
            let fps = stats.fps();
            let frames = if stats.cpu_s > 0.0 {
                format!("{fps:.1} fps, {:.2} ms CPU per frame", stats.cpu_s * 1000.0)
            } else {
                format!("{fps:.1} fps")
            };
            match stats.speed_text(session.playing) {
                None => {
                    label(ui, RichText::new("paused"), Some(&frames));
                }
                Some((text, false)) => {
                    let shown = if compact {
                        "real time".into()
                    } else {
                        text.clone()
                    };
                    label(ui, RichText::new(shown), Some(&format!("{text}; {frames}")));
                }
                Some((text, true)) => {
                    let shown = if compact {
                        format!("slow x{:.2}", stats.real_time_factor)
                    } else {
                        text.clone()
                    };
                    label(
                        ui,
                        RichText::new(shown).color(Color32::from_rgb(200, 120, 0)),
                        Some(&format!(
                            "{text}: the page cannot draw fast enough to keep real time, the flight plays slower, the physics unchanged; {frames}"
                        )),
                    );
                }
            }
            ui.separator();
            if !compact {
                ui.label(frames);
                ui.separator();
            }
            let name = session.focused().kind.name().to_uppercase();
            label(
                ui,
                RichText::new(if compact {
                    name
                } else {
                    format!("controller {name}")
                }),
                None,
            );
            ui.separator();
        }
        if let Some(held) = session.held_push() {
            let f = session.applied_force_n();
            let n = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
            let at = match held.at {
                crate::disturbance::PushPoint::Body => "the body",
                crate::disturbance::PushPoint::EndEffector => "the gripper",
            };
            label(
                ui,
                RichText::new(format!("pushing {at}: {n:.1} N"))
                    .color(Color32::from_rgb(230, 120, 20))
                    .strong(),
                None,
            );
            ui.separator();
        }
        let stopped = match &st.status {
            SimStatus::Running => None,
            SimStatus::Crashed { time_s, reason } => Some(("CRASHED", *time_s, reason.clone())),
            SimStatus::Diverged { time_s, reason } => Some(("DIVERGED", *time_s, reason.clone())),
        };
        match stopped {
            None => match live_time_s {
                // A past instant is shown: say so, with where the live run is.
                Some(live_s) => {
                    let long = format!(
                        "reviewing t = {:.2} s (the live run is at {live_s:.2} s)",
                        session.time_s()
                    );
                    let shown = if compact {
                        format!("reviewing {:.2} s", session.time_s())
                    } else {
                        long.clone()
                    };
                    label(
                        ui,
                        RichText::new(shown)
                            .color(Color32::from_rgb(40, 90, 200))
                            .strong(),
                        Some(&long),
                    );
                }
                None => {
                    label(
                        ui,
                        RichText::new("flying").color(Color32::from_rgb(20, 140, 60)),
                        None,
                    );
                }
            },
            Some((what, time_s, reason)) => {
                let long = format!("{what} at {time_s:.2} s: {reason}");
                let shown = if compact {
                    format!("{what} at {time_s:.2} s")
                } else {
                    long.clone()
                };
                label(
                    ui,
                    RichText::new(shown).color(Color32::RED).strong(),
                    Some(&long),
                );
            }
        }
        // Compare mode: the other vehicles that stopped, each with why; one reset for all
        // (they share the world's time).
        let others: Vec<(String, String)> = session
            .vehicles
            .iter()
            .enumerate()
            .filter(|(i, v)| *i != session.focus && !v.running())
            .map(|(_, v)| {
                let (what, reason) = match &v.state.plant.status {
                    SimStatus::Crashed { time_s, reason } => {
                        (format!("crashed at {time_s:.2} s"), reason.clone())
                    }
                    SimStatus::Diverged { time_s, reason } => {
                        (format!("diverged at {time_s:.2} s"), reason.clone())
                    }
                    SimStatus::Running => unreachable!("filtered"),
                };
                (format!("{} {what}", super::compare::label(v.kind)), reason)
            })
            .collect();
        if !others.is_empty() {
            ui.separator();
            for (what, reason) in others {
                label(
                    ui,
                    RichText::new(what).color(Color32::RED).strong(),
                    Some(&reason),
                );
            }
            if session.focused().state.plant.status.is_running() {
                let reset = ui.button("reset all");
                widgets.insert("status/reset_all".into(), reset.rect);
                if reset.clicked() {
                    session.reset();
                }
            }
        }
        if !session.message.is_empty() {
            ui.separator();
            label(ui, RichText::new(&session.message), Some(&session.message));
        }
    };
    if compact {
        ui.horizontal(line);
    } else {
        ui.horizontal_wrapped(line);
    }
}

#[cfg(test)]
mod frame_stats_tests {
    use super::FrameStats;

    #[test]
    fn a_slow_page_reports_its_real_frame_rate_and_slow_motion() {
        // 2.5 frames a second, each adding the most a frame may (0.1 s): 0.25 of real time.
        let mut s = FrameStats::default();
        for k in 0..10 {
            s.record(100.0 + 0.4 * k as f64, 0.1);
        }
        assert!((s.fps() - 2.5).abs() < 1e-9, "{}", s.fps());
        assert!(
            (s.real_time_factor - 0.25).abs() < 1e-9,
            "{}",
            s.real_time_factor
        );
        let (text, slow) = s.speed_text(true).unwrap();
        assert!(slow, "{text}");
        assert!(text.starts_with("slow motion x0.25"), "{text}");
        assert!(
            text.contains("a frame takes 400 ms and adds at most 100 ms"),
            "{text}"
        );
    }

    #[test]
    fn a_fast_page_keeps_real_time_and_a_paused_one_says_paused() {
        let mut s = FrameStats::default();
        for k in 0..120 {
            s.record(5.0 + k as f64 / 60.0, 1.0 / 60.0);
        }
        assert!((s.fps() - 60.0).abs() < 1e-6, "{}", s.fps());
        let (text, slow) = s.speed_text(true).unwrap();
        assert!(!slow && text.starts_with("real time"), "{text}");
        assert_eq!(s.speed_text(false), None);
        // Paused: frames come rarely and add nothing; an idle gap starts the window over,
        // so the rate is that of the frames drawn since, not a stale one.
        s.record(20.0, 0.0);
        s.record(20.5, 0.0);
        assert!((s.fps() - 2.0).abs() < 1e-9, "{}", s.fps());
        assert_eq!(s.real_time_factor, 0.0);
    }
}
