//! The status line: simulated time, real-time factor, frame rate and CPU per frame, the
//! controller, a push held by hand, flying or stopped (with why, and the ways back), the last
//! message.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::*;

/// What the frames cost and how fast the simulation runs, for the status line and the hook.
#[derive(Debug)]
pub struct FrameStats {
    /// CPU time of the last frame, s (from eframe).
    pub cpu_s: f32,
    /// CPU time summed over the frames after the first 30, s...
    pub cpu_sum_s: f64,
    /// ...and how many.
    pub cpu_frames: u64,
    /// Simulated over wall-clock time, smoothed.
    pub real_time_factor: f64,
    /// Frame interval, smoothed, s.
    pub interval_s: f64,
}

impl Default for FrameStats {
    fn default() -> Self {
        Self {
            cpu_s: 0.0,
            cpu_sum_s: 0.0,
            cpu_frames: 0,
            real_time_factor: 0.0,
            interval_s: 1.0 / 60.0,
        }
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
) {
    ui.horizontal_wrapped(|ui| {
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
                .button("reset with default gains")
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
        ui.label(format!("t = {:.2} s", st.time_s));
        ui.separator();
        ui.label(format!("real-time factor {:.2}", stats.real_time_factor));
        ui.separator();
        let fps = 1.0 / stats.interval_s.max(1e-6);
        if stats.cpu_s > 0.0 {
            ui.label(format!(
                "{fps:.0} fps, {:.2} ms CPU per frame",
                stats.cpu_s * 1000.0
            ));
        } else {
            ui.label(format!("{fps:.0} fps"));
        }
        ui.separator();
        ui.label(format!(
            "controller {}",
            session.focused().kind.name().to_uppercase()
        ));
        ui.separator();
        if let Some(held) = session.held_push() {
            let f = session.applied_force_n();
            let n = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
            let at = match held.at {
                crate::disturbance::PushPoint::Body => "the body",
                crate::disturbance::PushPoint::EndEffector => "the gripper",
            };
            ui.label(
                RichText::new(format!("pushing {at}: {n:.1} N"))
                    .color(Color32::from_rgb(230, 120, 20))
                    .strong(),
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
                    ui.label(
                        RichText::new(format!(
                            "reviewing t = {:.2} s (the live run is at {live_s:.2} s)",
                            session.time_s()
                        ))
                        .color(Color32::from_rgb(40, 90, 200))
                        .strong(),
                    );
                }
                None => {
                    ui.label(RichText::new("flying").color(Color32::from_rgb(20, 140, 60)));
                }
            },
            Some((what, time_s, reason)) => {
                ui.label(
                    RichText::new(format!("{what} at {time_s:.2} s: {reason}"))
                        .color(Color32::RED)
                        .strong(),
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
                ui.label(RichText::new(what).color(Color32::RED).strong())
                    .on_hover_text(reason);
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
            ui.label(&session.message);
        }
    });
}
