//! The app's read-only state as JSON, for end-to-end tests and scripts: the browser exposes
//! it as `window.qms.state()`, the desktop screenshot flag writes it next to the picture. It
//! reads the session and the last frame's layout and changes nothing.
//!
//! Screen positions are in egui points from the top-left corner of the window (in the
//! browser: CSS pixels of the page, the canvas filling it); multiply by `pixels_per_point`
//! for physical pixels.

use super::QmsApp;
use crate::control::{CHANNELS, FmrlcGains, FuzzyState, RicGains, RicState};
use crate::plant::SimStatus;
use eframe::egui;
use serde_json::{Value, json};

/// A rectangle as `[min_x, min_y, max_x, max_y]`.
fn rect(r: egui::Rect) -> Value {
    json!([r.min.x, r.min.y, r.max.x, r.max.y])
}

fn pos(p: Option<egui::Pos2>) -> Value {
    p.map_or(Value::Null, |p| json!([p.x, p.y]))
}

impl QmsApp {
    /// The published state (see the module's documentation for the units of `screen`).
    pub fn state_json(&self) -> Value {
        let s = &self.session;
        let st = &s.focused().state.plant;
        let (status, reason) = match &st.status {
            SimStatus::Running => ("running", None),
            SimStatus::Crashed { reason, .. } => ("crashed", Some(reason.clone())),
            SimStatus::Diverged { reason, .. } => ("diverged", Some(reason.clone())),
        };
        let c = self.controller_panel.gain_channel;
        let ric = s.focused().sim.controller.ric.gains[c];
        let fm = s.focused().sim.controller.fmrlc.gains[c];
        let ric_gains: serde_json::Map<String, Value> = RicGains::NAMES
            .iter()
            .map(|n| ((*n).to_owned(), json!(ric.get(n))))
            .collect();
        let fmrlc_gains: serde_json::Map<String, Value> = FmrlcGains::NAMES
            .iter()
            .map(|n| ((*n).to_owned(), json!(fm.get(n))))
            .collect();
        let widgets: serde_json::Map<String, Value> = self
            .widgets
            .iter()
            .map(|(k, r)| (k.clone(), rect(*r)))
            .collect();
        let ee = s.focused().sim.ee_actual(&s.focused().state);
        let controller_state = {
            let state = &s.focused().state.controller;
            if state.get::<RicState>().is_some() {
                "ric"
            } else if state.get::<FuzzyState>().is_some() {
                "fuzzy"
            } else {
                "other"
            }
        };
        let mut state = json!({
            "frames": self.frames,
            "scenario": s.scenario.file.name,
            "time_s": st.time_s,
            "playing": s.playing,
            "status": status,
            "status_reason": reason,
            "crash": self.crash,
            "message": s.message,
            "q": st.q.as_slice(),
            "ee_position_m": ee.position,
            "thrust_n": s.focused().history.samples.back().map(|x| x.thrust_n),
            "target": {
                "position_m": s.target.position_m,
                "gripper_rpy_rad": s.target.gripper_rpy_rad,
                "reachable": s.target.solution.is_some(),
                "problem": s.target.problem,
            },
            "payload": {
                "carried": s.focused().payload.carried,
                "mass_kg": s.focused().payload.mass_kg,
                "gripper_distance_m": s.focused().gripper_to_payload_m(),
                "pick_tolerance_m": s.pick_tolerance_m,
            },
            "controller": s.focused().kind.name(),
            // Which controller state the closed loop is running on (the switch's effect).
            "controller_state": controller_state,
            "gain_channel": CHANNELS[c],
            "gains": { "ric": ric_gains, "fmrlc": fmrlc_gains },
            "renderer": self.renderer_info,
            "pixels_per_point": self.pixels_per_point,
            "screen": {
                "view": self.drawn.view_rect.map_or(Value::Null, rect),
                "target": pos(self.drawn.target_screen),
                "body": pos(self.drawn.body_screen),
            },
            "widgets": widgets,
            "disturbances": self.disturbances_json(),
            "sweep": self.sweep_json(),
            "identification": self.identification_json(),
            "layout": self.layout_json(),
            "plotted": self.plots.plotted_labels(),
            "frame_cpu_ms": self.frame_stats.cpu_s * 1000.0,
            "frame_interval_ms": self.frame_stats.interval_s * 1000.0,
            "frame_cpu_mean_ms": self.frame_cpu_mean_ms(),
            "comparing": s.comparing(),
            "scene_instances": self.drawn.scene_instances,
            "focus": s.focus,
            "vehicles": s.vehicles.iter().enumerate().map(|(i, v)| {
                let a = v.sim.ee_actual(&v.state).position;
                let d = v.sim.ee_desired(&v.state).position;
                let e = (0..3).map(|k| (a[k] - d[k]) * (a[k] - d[k])).sum::<f64>().sqrt();
                let (status, reason) = match &v.state.plant.status {
                    SimStatus::Running => ("running", None),
                    SimStatus::Crashed { reason, .. } => ("crashed", Some(reason.clone())),
                    SimStatus::Diverged { reason, .. } => ("diverged", Some(reason.clone())),
                };
                json!({
                    "controller": v.kind.name(),
                    "q": v.state.plant.q.as_slice(),
                    "status": status,
                    "status_reason": reason,
                    "ee_error_m": e,
                    "payload_carried": v.payload.carried,
                    "screen_body": pos(self.drawn.vehicle_screens.get(i).copied().flatten()),
                })
            }).collect::<Vec<_>>(),
        });
        state["timeline"] = self.timeline_json();
        state["link"] = json!(self.share.last_link);
        state["notice"] = json!(self.share.notice);
        state["opening"] = self.opening.as_ref().map_or(Value::Null, |o| {
            let (done_s, end_s) = o.progress_s();
            json!({ "done_s": done_s, "end_s": end_s })
        });
        state["pictures_last"] = json!(self.pictures.last);
        state
    }

    /// The timeline: the shown instant, the live one, the range kept and its cost.
    fn timeline_json(&self) -> Value {
        let live = self.live();
        let (a, b) = self.timeline.range_s(live);
        json!({
            "reviewing": self.reviewing(),
            "shown_step": self.session.steps(),
            "live_step": live.steps(),
            "live_time_s": live.time_s(),
            "range_s": [a, b],
            "snapshots": self.timeline.snapshots(),
            "bytes": self.timeline.bytes(live),
            "inputs": live.journal().len(),
            "markers": self.timeline.markers(live).len(),
            "playing": self.review.as_ref().is_some_and(|r| r.playing),
        })
    }

    /// The mean CPU time per frame after the first 30 frames, ms (none yet: null).
    fn frame_cpu_mean_ms(&self) -> Option<f64> {
        (self.frame_stats.cpu_frames > 0)
            .then(|| self.frame_stats.cpu_sum_s / self.frame_stats.cpu_frames as f64 * 1e3)
    }

    /// The Robustness window's sweep: progress and the plotted points (null before one).
    fn sweep_json(&self) -> Value {
        let p = &self.robustness;
        let Some(live) = &p.live else {
            return json!({ "open": p.open, "message": p.message });
        };
        let (done, total) = live.progress();
        let summary = live.summary();
        let points: Vec<Value> = summary
            .axes
            .first()
            .map(|a| {
                a.points
                    .iter()
                    .flat_map(|pt| {
                        pt.controllers.iter().filter(|c| c.stats.runs > 0).map(|c| {
                            json!({
                                "value": pt.value,
                                "controller": c.controller,
                                "runs": c.stats.runs,
                                "success_rate": c.stats.success_rate,
                                "hold_error_median_m": c.stats.hold_error_median_m,
                            })
                        })
                    })
                    .collect()
            })
            .unwrap_or_default();
        json!({
            "open": p.open,
            "running": live.running(),
            "cancelled": live.cancelled,
            "done": done,
            "total": total,
            "took_ms": p.took_ms,
            "message": p.message,
            "points": points,
        })
    }

    /// The screen's layout, the guide and the camera.
    fn layout_json(&self) -> Value {
        json!({
            "narrow": self.layout.narrow,
            "drawer": self.layout.drawer.map(|d| d.key()),
            "touch_seen": self.layout.touch_seen,
            "move_target": self.layout.touch_target,
            "guide": {
                "open": self.guide.open,
                "dismissed": self.guide.settings.guide_dismissed,
            },
            "camera": {
                "target_m": self.view.camera.target,
                "yaw_rad": self.view.camera.yaw_rad,
                "pitch_rad": self.view.camera.pitch_rad,
                "distance_m": self.view.camera.distance_m,
                "follow": self.view.follow,
            },
            "plot_time_range_s": self.plots.time_range_s,
        })
    }

    /// The Identification window: the stand's progress, the fit, what the mixer assumes.
    fn identification_json(&self) -> Value {
        let p = &self.identification;
        let (kf, km) = self.session.mixer_coefficients();
        json!({
            "open": p.open,
            "running": p.running(),
            "stand_time_s": p.run.as_ref().map(|r| r.state.time_s),
            "samples": p.run.as_ref().map_or(0, |r| r.state.samples.len()),
            "result": p.result.as_ref().map(|r| json!({
                "source": r.source,
                "rotor": r.rotor,
                "kf": r.report.kf,
                "kf_ci95": r.report.kf_ci95,
                "km": r.report.km,
                "km_ci95": r.report.km_ci95,
                "kf_true": r.report.kf_true,
                "km_true": r.report.km_true,
                "points": r.report.points,
            })),
            "message": p.message,
            "mixer": {
                "identified": self.session.mixer_override().is_some(),
                "kf": kf,
                "km": km,
            },
        })
    }

    /// The live disturbance settings and what they do now.
    fn disturbances_json(&self) -> Value {
        let s = &self.session;
        let air = s.focused().sim.air(&s.focused().state);
        json!({
            "active": s.focused().sim.disturbances.is_some(),
            "drag": s.focused().sim.plant.drag.is_some(),
            "wind_mean_m_s": s.wind_mean_m_s(),
            "wind_at_vehicle_m_s": air.wind_m_s,
            "turbulence_wind20_m_s": s.turbulence_wind20_m_s(),
            "noise_scale": s.noise_scale(),
            "delay_ms": s.delay_ms(),
            "rotor_effectiveness": air.rotor_effectiveness,
            "applied_force_n": air.total_push_n(),
            "held_push": s.held_push().map(|p| json!({
                "at": p.at,
                "anchor_world_m": p.anchor_world_m,
            })),
            "ee_screen": pos(self.drawn.ee_screen),
        })
    }
}
