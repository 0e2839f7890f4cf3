//! The status line: simulated time, real-time factor, frame rate and CPU per frame, the
//! controller, a push held by hand, flying or stopped (with why, and the ways back), the last
//! message.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::*;

impl QmsApp {
    pub(super) fn status_line(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            let help = ui
                .button(" ? ")
                .on_hover_text("the guide: what to try first, the keys and gestures (F1)");
            self.widgets.insert("button/help".into(), help.rect);
            if help.clicked() {
                self.guide_open = !self.guide_open;
            }
            // A stopped run's ways back come first, where they stay put from frame to frame
            // (the numbers after them change width every frame and the line wraps).
            if !self.session.focused().state.plant.status.is_running() {
                let reset = ui.button("reset");
                if reset.clicked() {
                    self.session.reset();
                }
                // Gains that destabilized the loop would do it again: offer the defaults.
                let defaults = ui
                    .button("reset with default gains")
                    .on_hover_text("the scenario's start with the default RIC and FMRLC gains");
                if defaults.clicked() {
                    self.session.reset_gains();
                    self.session.reset();
                }
                self.widgets.insert("status/reset".into(), reset.rect);
                self.widgets
                    .insert("status/reset_defaults".into(), defaults.rect);
                ui.separator();
            }
            let st = &self.session.focused().state.plant;
            ui.label(format!("t = {:.2} s", st.time_s));
            ui.separator();
            ui.label(format!("real-time factor {:.2}", self.rtf));
            ui.separator();
            let fps = 1.0 / self.frame_interval_s.max(1e-6);
            if self.frame_cpu_s > 0.0 {
                ui.label(format!(
                    "{fps:.0} fps, {:.2} ms CPU per frame",
                    self.frame_cpu_s * 1000.0
                ));
            } else {
                ui.label(format!("{fps:.0} fps"));
            }
            ui.separator();
            ui.label(format!(
                "controller {}",
                self.session.focused().kind.name().to_uppercase()
            ));
            ui.separator();
            if let Some(held) = self.session.held_push() {
                let f = self.session.applied_force_n();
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
                SimStatus::Diverged { time_s, reason } => {
                    Some(("DIVERGED", *time_s, reason.clone()))
                }
            };
            match stopped {
                None => {
                    ui.label(RichText::new("flying").color(Color32::from_rgb(20, 140, 60)));
                }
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
            let others: Vec<(String, String)> = self
                .session
                .vehicles
                .iter()
                .enumerate()
                .filter(|(i, v)| *i != self.session.focus && !v.running())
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
                if self.session.focused().state.plant.status.is_running() {
                    let reset = ui.button("reset all");
                    self.widgets.insert("status/reset_all".into(), reset.rect);
                    if reset.clicked() {
                        self.session.reset();
                    }
                }
            }
            if !self.session.message.is_empty() {
                ui.separator();
                ui.label(&self.session.message);
            }
        });
    }
}
