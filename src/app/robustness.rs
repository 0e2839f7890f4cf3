//! The Robustness window: one swept axis (payload mass, wind speed, measurement delay, a
//! rotor's effectiveness) over a range, the controllers, a number of seeds; the sweep runs in
//! the background ([`crate::sweep::live`]: a worker thread natively, time slices within a
//! share of each frame in the browser) with a progress bar and a cancel button, and its success rate
//! and median hold error are plotted against the axis per controller as the rows come in.
//! Clicking a point loads that setting's first run into the main view. The sweep itself is the
//! core's (the same rows `qms sweep` writes).

use super::{QmsApp, Widgets};
use crate::control::ControllerKind;
use crate::interactive::Session;
use crate::sweep::live::LiveSweep;
use crate::sweep::{AxisFile, SweepFile};
use eframe::egui::{self, Color32};
use egui_plot::{Legend, Line, Plot, PlotPoints, Points};

/// The axes the window offers: label, spec variable, default from, to, step, drag speed.
pub const AXES: [(&str, &str, [f64; 3]); 4] = [
    ("payload mass (kg)", "payload_kg", [0.0, 0.4, 0.1]),
    (
        "wind speed (m/s), with its turbulence",
        "wind_speed_m_s",
        [0.0, 6.0, 1.0],
    ),
    ("measurement delay (ms)", "delay_ms", [0.0, 20.0, 5.0]),
    (
        "rotor effectiveness",
        "rotor_effectiveness",
        [0.5, 1.0, 0.1],
    ),
];

/// The share of a browser frame's interval the sweep may take, and its bounds, ms: at 60
/// frames per second 6.7 ms of each 16.7 ms frame; on a slow (software-rendered) page at 4
/// frames per second 40 ms of each 250 ms.
pub const FRAME_BUDGET_SHARE: f64 = 0.4;
/// See [`FRAME_BUDGET_SHARE`].
pub const FRAME_BUDGET_MS: (f64, f64) = (4.0, 40.0);

/// The window's settings and the sweep it runs.
#[derive(Debug)]
pub struct RobustnessPanel {
    /// Whether the window is shown.
    pub open: bool,
    /// Which of [`AXES`].
    pub axis: usize,
    /// From, to, step.
    pub range: [f64; 3],
    /// Which controllers (in `ControllerKind::all()` order).
    pub controllers: Vec<bool>,
    /// Seeds per value.
    pub seeds: u32,
    /// The rotor of `rotor_effectiveness`, 1-4.
    pub rotor: u8,
    /// The runs' length, s (0: the scenario's).
    pub duration_s: f64,
    /// The sweep, once started.
    pub live: Option<LiveSweep>,
    /// What went wrong starting it, or what it did.
    pub message: String,
    /// When it started (the app's clock), ms.
    started_ms: f64,
    /// How long it took, ms (once finished).
    pub took_ms: Option<f64>,
}

impl Default for RobustnessPanel {
    fn default() -> Self {
        Self {
            open: false,
            axis: 0,
            range: AXES[0].2,
            controllers: vec![true; ControllerKind::all().len()],
            seeds: 1,
            rotor: 1,
            duration_s: 0.0,
            live: None,
            message: String::new(),
            started_ms: 0.0,
            took_ms: None,
        }
    }
}

fn now_ms() -> f64 {
    super::clock_ns() * 1e-6
}

impl RobustnessPanel {
    /// The spec of the current settings, on the session's scenario.
    pub fn spec(&self, wind_heading_deg: f64) -> SweepFile {
        let (_, variable, _) = AXES[self.axis];
        let [from, to, step] = self.range;
        let is_wind = variable == "wind_speed_m_s";
        let is_rotor = variable == "rotor_effectiveness";
        SweepFile {
            name: format!("{} (the app's sweep)", AXES[self.axis].0),
            scenario: "the app's scenario".into(),
            controllers: ControllerKind::all()
                .iter()
                .zip(self.controllers.iter().copied())
                .filter(|(_, on)| *on)
                .map(|(k, _)| k.name().to_owned())
                .collect(),
            seeds: self.seeds,
            seed: 1,
            samples: None,
            duration_s: (self.duration_s > 0.0).then_some(self.duration_s),
            success: Default::default(),
            axes: vec![AxisFile {
                variable: variable.into(),
                from: Some(from),
                to: Some(to),
                step: Some(step),
                heading_deg: is_wind.then_some(wind_heading_deg),
                turbulence: is_wind.then_some(true),
                rotor: is_rotor.then_some(self.rotor),
                ..Default::default()
            }],
        }
    }

    /// Start the sweep of the current settings on `session`'s scenario; a bad setting says
    /// why and starts nothing.
    pub fn start(&mut self, session: &Session, wind_heading_deg: f64) {
        match self.spec(wind_heading_deg).check(&session.scenario.file) {
            Ok(sweep) => {
                self.message = format!("{} runs", sweep.total_runs());
                self.live = Some(LiveSweep::start(sweep));
                self.started_ms = now_ms();
                self.took_ms = None;
            }
            Err(e) => self.message = format!("`{}`: {}", e.field_path(), e.message),
        }
    }

    /// Collect or advance the runs (the browser: within the frame budget, a share of the
    /// frame interval `frame_interval_s`).
    pub fn poll(&mut self, frame_interval_s: f64) {
        let Some(live) = &mut self.live else {
            return;
        };
        let was_running = live.running();
        let budget_ms = (frame_interval_s * 1e3 * FRAME_BUDGET_SHARE)
            .clamp(FRAME_BUDGET_MS.0, FRAME_BUDGET_MS.1);
        live.poll(&now_ms, budget_ms);
        if was_running && !live.running() {
            self.took_ms = Some(now_ms() - self.started_ms);
            if let Some(e) = &live.error {
                self.message = e.clone();
            }
        }
    }

    /// Whether a sweep is running.
    pub fn running(&self) -> bool {
        self.live.as_ref().is_some_and(LiveSweep::running)
    }
}

impl QmsApp {
    /// Open the Robustness window and start its sweep with the current settings (`qms
    /// --robustness`, `?robustness`).
    pub fn start_robustness(&mut self) {
        self.robustness.open = true;
        let heading = self.disturbances_panel.wind_heading_deg;
        self.robustness.start(&self.session, heading);
    }
}

impl RobustnessPanel {
    /// The window, when open; the sweep advances every frame whether or not it is shown.
    pub(super) fn window(
        &mut self,
        ctx: &egui::Context,
        session: &mut Session,
        widgets: &mut Widgets,
        wind_heading_deg: f64,
        frame_interval_s: f64,
    ) {
        self.poll(frame_interval_s);
        if self.running() {
            ctx.request_repaint();
        }
        let mut open = self.open;
        egui::Window::new("Robustness sweep")
            .open(&mut open)
            .default_width(super::layout::window_width(ctx, 560.0))
            .max_width(super::layout::window_width(ctx, f32::INFINITY))
            .resizable(true)
            .show(ctx, |ui| self.ui(ui, session, widgets, wind_heading_deg));
        self.open = open;
    }

    fn ui(
        &mut self,
        ui: &mut egui::Ui,
        session: &mut Session,
        widgets: &mut Widgets,
        wind_heading_deg: f64,
    ) {
        let running = self.running();
        let scenario_s = session.scenario.file.duration_s;
        let p = &mut *self;
        ui.add_enabled_ui(!running, |ui| {
            ui.horizontal_wrapped(|ui| {
                let label = ui.label("sweep");
                let before = p.axis;
                egui::ComboBox::from_id_salt("robustness/axis")
                    .selected_text(AXES[p.axis].0)
                    .show_ui(ui, |ui| {
                        for (i, (label, _, _)) in AXES.iter().enumerate() {
                            ui.selectable_value(&mut p.axis, i, *label);
                        }
                    })
                    .response
                    .labelled_by(label.id);
                if p.axis != before {
                    p.range = AXES[p.axis].2;
                }
            });
            ui.horizontal_wrapped(|ui| {
                for (k, name) in ["from", "to", "step"].iter().enumerate() {
                    let label = ui.label(*name);
                    let r = ui
                        .add(egui::DragValue::new(&mut p.range[k]).speed(0.01))
                        .labelled_by(label.id);
                    widgets.insert(format!("robustness/{name}"), r.rect);
                }
                if AXES[p.axis].1 == "rotor_effectiveness" {
                    let label = ui.label("rotor");
                    ui.add(egui::DragValue::new(&mut p.rotor).range(1..=4))
                        .labelled_by(label.id);
                }
            });
            ui.horizontal_wrapped(|ui| {
                for (k, on) in ControllerKind::all().iter().zip(p.controllers.iter_mut()) {
                    ui.checkbox(on, k.name().to_uppercase());
                }
                let label = ui.label("seeds");
                ui.add(egui::DragValue::new(&mut p.seeds).range(1..=50))
                    .labelled_by(label.id)
                    .on_hover_text("turbulence and noise seeds per value (more than 1 needs turbulence or noise: the wind axis has turbulence)");
                let label = ui.label("length (s)");
                ui.add(egui::DragValue::new(&mut p.duration_s).range(0.0..=600.0))
                    .labelled_by(label.id)
                    .on_hover_text("each run's length, s (0: the scenario's)");
                if p.duration_s == 0.0 {
                    ui.label(format!("0: the scenario's length, {scenario_s} s"));
                }
            });
        });
        ui.horizontal_wrapped(|ui| {
            if running {
                let r = ui.button("cancel");
                widgets.insert("robustness/cancel".into(), r.rect);
                if r.clicked() {
                    if let Some(l) = &mut self.live {
                        l.cancel();
                    }
                    self.message = "cancelled".into();
                }
            } else {
                let r = ui.button("run sweep").on_hover_text(
                    "run the loaded scenario (its file: live edits are not included) over the axis, in the background",
                );
                widgets.insert("robustness/run".into(), r.rect);
                if r.clicked() {
                                        self.start(session, wind_heading_deg);
                }
            }
            if let Some(l) = &self.live {
                let (done, total) = l.progress();
                let r = ui.add(
                    egui::ProgressBar::new(done as f32 / total.max(1) as f32)
                        .text(format!("{done} / {total} runs")),
                );
                widgets.insert("robustness/progress".into(), r.rect);
            }
        });
        let took = self
            .took_ms
            .map(|t| format!(" (took {:.1} s)", t * 1e-3))
            .unwrap_or_default();
        if !self.message.is_empty() || !took.is_empty() {
            ui.label(format!("{}{took}", self.message));
        }
        let Some(live) = &self.live else {
            ui.label("Pick an axis and a range, then run: success rate and hold-phase error per controller appear as the runs finish. Click a point to fly that run.");
            return;
        };
        let summary = live.summary();
        let Some(axis) = summary.axes.first() else {
            return;
        };
        let mut clicked = None;
        for (plot_id, title) in [
            ("robustness/success", "success rate (%)"),
            ("robustness/error", "hold EE error, median (mm)"),
        ] {
            let success = plot_id == "robustness/success";
            let r = Plot::new(plot_id)
                .height(150.0)
                .include_y(0.0)
                .include_y(if success { 100.0 } else { 10.0 })
                .legend(Legend::default())
                .x_axis_label(axis.label.clone())
                .y_axis_label(title)
                .allow_scroll(false)
                .show(ui, |plot_ui| {
                    for (c, name) in summary.controllers.iter().enumerate() {
                        let [r, g, b] =
                            ControllerKind::parse(name).map_or([0, 0, 0], |k| k.colour_rgb());
                        let colour = Color32::from_rgb(r, g, b);
                        let pts: Vec<[f64; 2]> = axis
                            .points
                            .iter()
                            .filter_map(|p| {
                                let s = &p.controllers[c].stats;
                                if s.runs == 0 {
                                    return None;
                                }
                                let y = if plot_id == "robustness/success" {
                                    Some(s.success_rate * 100.0)
                                } else {
                                    s.hold_error_median_m.map(|e| e * 1e3)
                                };
                                y.map(|y| [p.value, y])
                            })
                            .collect();
                        plot_ui.line(
                            Line::new(name.to_uppercase(), PlotPoints::from(pts.clone()))
                                .color(colour),
                        );
                        // Curves that agree (three at 100%) stay apart: each controller its
                        // own hollow marker, one size smaller than the previous one's, so
                        // coinciding points nest instead of hiding each other.
                        let (shape, radius) = marker(c);
                        plot_ui.points(
                            Points::new(name.to_uppercase(), PlotPoints::from(pts))
                                .color(colour)
                                .shape(shape)
                                .filled(false)
                                .radius(radius),
                        );
                    }
                    plot_ui.pointer_coordinate()
                });
            widgets.insert(plot_id.into(), r.response.rect);
            if r.response.clicked()
                && let Some(at) = r.inner
            {
                clicked = Some((plot_id, at));
            }
        }
        if let Some((plot_id, at)) = clicked {
            self.load_nearest_run(session, plot_id == "robustness/success", at.x, at.y);
        }
    }

    /// Load the first run of the plotted point nearest to (x, y) into the main view.
    fn load_nearest_run(&self, session: &mut Session, success_plot: bool, x: f64, y: f64) {
        let Some(live) = &self.live else {
            return;
        };
        let summary = live.summary();
        let Some(axis) = summary.axes.first() else {
            return;
        };
        let (x0, x1) = axis
            .points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.value), b.max(p.value))
            });
        let x_span = (x1 - x0).max(1e-9);
        let mut best: Option<(f64, usize, usize)> = None;
        for (pi, p) in axis.points.iter().enumerate() {
            for (c, cs) in p.controllers.iter().enumerate() {
                let s = &cs.stats;
                let py = if success_plot {
                    Some(s.success_rate * 100.0)
                } else {
                    s.hold_error_median_m.map(|e| e * 1e3)
                };
                let (Some(py), true) = (py, s.runs > 0) else {
                    continue;
                };
                let y_span = if success_plot {
                    100.0
                } else {
                    py.abs().max(1.0) * 4.0
                };
                let d = ((p.value - x) / x_span).powi(2) + ((py - y) / y_span).powi(2);
                if best.is_none_or(|b| d < b.0) {
                    best = Some((d, pi, c));
                }
            }
        }
        let Some((_, pi, c)) = best else {
            return;
        };
        let kind = live.sweep.controllers[c];
        let axis0 = &live.sweep.axes[0];
        let Some(row) = live
            .rows
            .iter()
            .find(|r| r.spec.controller == kind && axis0.point_of(r.spec.values[0]) == pi)
        else {
            return;
        };
        match live.sweep.scenario_of(&row.spec) {
            Ok(scenario) => {
                let what = format!(
                    "loaded run {} of the sweep: {} = {}, {}, seed {} ({})",
                    row.spec.index,
                    axis0.variable.name(),
                    row.spec.values[0],
                    kind.name().to_uppercase(),
                    row.spec.seed,
                    row.outcome.name()
                );
                *session = Session::new(scenario);
                session.clock = Some(super::clock_ns);
                session.switch_controller(kind);
                session.message = what;
            }
            Err(e) => session.message = format!("`{}`: {}", e.field_path(), e.message),
        }
    }
}

/// The marker of the `c`-th controller of a sweep's plots: a shape and a radius (points),
/// each controller's different from every other's, the first the largest.
fn marker(c: usize) -> (egui_plot::MarkerShape, f32) {
    use egui_plot::MarkerShape::{Circle, Diamond, Down, Square, Up};
    const SHAPES: [egui_plot::MarkerShape; 5] = [Circle, Square, Diamond, Up, Down];
    let radius = (8.0 - 1.2 * c as f32).max(2.5);
    (SHAPES[c % SHAPES.len()], radius)
}

#[cfg(test)]
mod tests {
    use super::marker;

    #[test]
    fn each_controller_has_its_own_nested_marker() {
        let n = crate::control::ControllerKind::ALL.len();
        let markers: Vec<_> = (0..n).map(marker).collect();
        for i in 0..n {
            for j in i + 1..n {
                assert!(markers[i].0 != markers[j].0, "{i} and {j} share a shape");
                // Nested: a later one fits inside an earlier one.
                assert!(markers[j].1 < markers[i].1, "{markers:?}");
            }
        }
        assert!(markers.iter().all(|m| m.1 >= 2.5), "{markers:?}");
    }
}
