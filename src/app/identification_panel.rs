//! The Identification window: the paper's section 4 in the app. A virtual test stand steps one
//! rotor's speed on a force/torque sensor (the core's [`TestStand`], stepped a frame's worth
//! of samples at a time, drawn as it runs, its readings streaming into plots); the fit of
//! `F = KF W^2` and `M = KM W^2` with 95% intervals and residuals (the core's
//! [`fit_rotor`], the numbers `qms identify` prints); or a measured CSV loaded instead; and
//! "apply to the mixer", so the next flight's controller assumes the identified coefficients
//! while the plant keeps its own ([`crate::interactive::Session::set_mixer`], journaled).
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::QmsApp;
use crate::identification::{
    DataPoint, RotorFit, RotorReport, SensorModel, SpeedSchedule, StandState, TestStand, fit_rotor,
    parse_csv,
};
use crate::scenario::MixerOverride;
use eframe::egui::{self, Color32, RichText};
use egui_plot::{Legend, Line, Plot, PlotPoints, Points};

/// At most this many stand samples per frame (a slow frame does not take seconds of stand
/// time at once).
const MAX_SAMPLES_PER_FRAME: usize = 5_000;

/// The readings plots keep at most about this many points (every n-th sample).
const PLOT_POINTS: usize = 1_500;

/// A test stand experiment under way or done.
#[derive(Clone, Debug)]
pub struct StandRun {
    /// The stand (a system: no state).
    pub stand: TestStand,
    /// Its state.
    pub state: StandState,
}

/// An identification's result.
#[derive(Clone, Debug)]
pub struct Identified {
    /// Where the data came from ("virtual stand, rotor 2", a file's name).
    pub source: String,
    /// The rotor it identifies (1..4).
    pub rotor: usize,
    /// The averaged data points.
    pub points: Vec<DataPoint>,
    /// The fits.
    pub fit: RotorFit,
    /// The numbers `qms identify` reports.
    pub report: RotorReport,
}

/// The window's settings, its stand run and its result.
#[derive(Debug)]
pub struct IdentificationPanel {
    /// Whether the window is shown.
    pub open: bool,
    /// The rotor on the stand, 1..4.
    pub rotor: usize,
    /// The speed steps.
    pub schedule: SpeedSchedule,
    /// The sensor.
    pub sensor: SensorModel,
    /// Stand seconds per real second.
    pub speed_up: f64,
    /// The measured CSV's path (natively).
    pub csv_path: String,
    /// The experiment, once started.
    pub run: Option<StandRun>,
    /// The last fit.
    pub result: Option<Identified>,
    /// What went wrong, or what was done.
    pub message: String,
    blade_phase_rad: f64,
    /// A rotor data file picked in the browser, waiting for the next frame.
    #[cfg(target_arch = "wasm32")]
    upload: super::Inbox,
}

impl Default for IdentificationPanel {
    fn default() -> Self {
        Self {
            open: false,
            rotor: 1,
            schedule: SpeedSchedule::default(),
            sensor: SensorModel::default(),
            speed_up: 5.0,
            csv_path: "rotor1_points.csv".into(),
            run: None,
            result: None,
            message: String::new(),
            blade_phase_rad: 0.0,
            #[cfg(target_arch = "wasm32")]
            upload: Default::default(),
        }
    }
}

impl IdentificationPanel {
    /// Start the experiment on the plant's rotor (its true coefficients, with the motor
    /// lag); a bad setting says why and starts nothing.
    pub fn start(&mut self, params: &crate::params::Params) {
        match TestStand::new(params, self.rotor, self.schedule, self.sensor, true) {
            Ok(stand) => {
                let state = stand.start();
                self.message = format!(
                    "rotor {} on the stand: {} speeds, {:.0} s of stand time",
                    self.rotor,
                    self.schedule.speeds().len(),
                    self.schedule.speeds().len() as f64 * self.schedule.dwell_s
                );
                self.run = Some(StandRun { stand, state });
                self.result = None;
            }
            Err(e) => self.message = e,
        }
    }

    /// Whether the stand is running.
    pub fn running(&self) -> bool {
        self.run
            .as_ref()
            .is_some_and(|r| !r.stand.finished(&r.state))
    }

    /// Advance the stand by `stand_dt_s` of its time (at most [`MAX_SAMPLES_PER_FRAME`]
    /// samples); fit once it finishes.
    pub fn advance(&mut self, stand_dt_s: f64) {
        let Some(run) = &mut self.run else {
            return;
        };
        if run.stand.finished(&run.state) {
            return;
        }
        let until = run.state.time_s + stand_dt_s.max(0.0);
        let mut taken = 0;
        while run.state.time_s < until && taken < MAX_SAMPLES_PER_FRAME {
            if !run.stand.step(&mut run.state) {
                break;
            }
            taken += 1;
        }
        self.blade_phase_rad = (self.blade_phase_rad + run.state.speed_rad_s * stand_dt_s * 0.02)
            % std::f64::consts::TAU;
        if run.stand.finished(&run.state) {
            let (rotor, points, truth) = (
                run.stand.rotor,
                run.state.points.clone(),
                (run.stand.kf, run.stand.km),
            );
            self.fit(
                format!("virtual stand, rotor {rotor}"),
                rotor,
                points,
                Some(truth),
            );
        }
    }

    /// Run the rest of the experiment now.
    pub fn finish(&mut self) {
        while self.running() {
            self.advance(1e3);
        }
    }

    /// Fit measured data given as CSV text (`name` labels errors), as rotor [`Self::rotor`].
    pub fn load_csv_text(&mut self, name: &str, bytes: &[u8]) {
        match parse_csv(bytes, name) {
            Ok(points) => {
                self.run = None;
                self.fit(name.to_owned(), self.rotor, points, None);
            }
            Err(e) => self.message = e,
        }
    }

    fn fit(
        &mut self,
        source: String,
        rotor: usize,
        points: Vec<DataPoint>,
        truth: Option<(f64, f64)>,
    ) {
        match fit_rotor(&points) {
            Ok(fit) => {
                let report = RotorReport::new(rotor, &fit, truth, points.len());
                self.message = format!(
                    "{source}: KF = {:.4e} N s^2, KM = {:.4e} N m s^2 from {} points",
                    report.kf,
                    report.km,
                    points.len()
                );
                self.result = Some(Identified {
                    source,
                    rotor,
                    points,
                    fit,
                    report,
                });
            }
            Err(e) => self.message = format!("{source}: {e}"),
        }
    }

    /// The mixer's coefficients `now` with the identified KF and KM put in for the
    /// identified rotor (or all four).
    pub fn applied(&self, now: ([f64; 4], [f64; 4]), all_rotors: bool) -> Option<MixerOverride> {
        let r = &self.result.as_ref()?.report;
        let (mut kf, mut km) = now;
        for i in 0..4 {
            if all_rotors || i + 1 == r.rotor {
                kf[i] = r.kf;
                km[i] = r.km;
            }
        }
        Some(MixerOverride {
            thrust_coefficients_n_s2: kf,
            drag_coefficients_n_m_s2: km,
        })
    }
}

/// What the window reads and acts on besides its own state: the session (the plant's rotors,
/// the mixer), the widget registry, whether the screen is narrow and whether a recorded
/// instant is shown.
pub(super) struct Cx<'a> {
    /// The session whose plant the stand copies and whose mixer "apply" sets.
    pub session: &'a mut crate::interactive::Session,
    /// The widgets' rectangles for the tests.
    pub widgets: &'a mut super::Widgets,
    /// A phone's layout (one setting a row).
    pub narrow: bool,
    /// A recorded instant is shown: the mixer is not changed then.
    pub reviewing: bool,
}

impl QmsApp {
    /// Open the Identification window with its default experiment run and fitted (`qms
    /// --identification`, `?identification`).
    pub fn start_identification(&mut self) {
        self.identification.open = true;
        let params = self.session.focused().sim.plant.params().clone();
        self.identification.start(&params);
        self.identification.finish();
    }
}

impl IdentificationPanel {
    /// The window, when open; the stand advances every frame while it runs.
    pub(super) fn window(&mut self, ctx: &egui::Context, dt_s: f64, cx: &mut Cx<'_>) {
        let p = &mut *self;
        if p.running() {
            p.advance(dt_s * p.speed_up);
            ctx.request_repaint();
        }
        #[cfg(target_arch = "wasm32")]
        {
            let picked = self.upload.borrow_mut().take();
            if let Some((name, text)) = picked {
                self.load_csv_text(&name, text.as_bytes());
            }
        }
        let mut open = self.open;
        egui::Window::new("Identification")
            .open(&mut open)
            .default_width(super::layout::window_width(ctx, 620.0))
            .max_width(super::layout::window_width(ctx, f32::INFINITY))
            .default_pos(if cx.narrow {
                egui::pos2(8.0, 40.0)
            } else {
                egui::pos2(320.0, 40.0)
            })
            .default_height(780.0)
            .resizable(true)
            .show(ctx, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.identification_ui(ui, cx));
            });
        self.open = open;
    }

    fn identification_ui(&mut self, ui: &mut egui::Ui, cx: &mut Cx<'_>) {
        ui.label(
            "The paper's section 4: one rotor on a force/torque sensor, stepped through speeds; \
             F = KF W^2 and M = KM W^2 fitted by least squares.",
        );
        let running = self.running();
        ui.add_enabled_ui(!running, |ui| self.stand_settings(ui, cx));
        ui.horizontal_wrapped(|ui| {
            let run = ui
                .add_enabled(!running, egui::Button::new("run the test stand"))
                .on_hover_text("step the rotor through the speeds and read the sensor; the fit follows at the end");
            cx.widgets.insert("ident/run".into(), run.rect);
            if run.clicked() {
                let params = cx.session.focused().sim.plant.params().clone();
                self.start(&params);
            }
            let finish = ui
                .add_enabled(running, egui::Button::new("to the end"))
                .on_hover_text("run the rest of the experiment at once");
            cx.widgets.insert("ident/finish".into(), finish.rect);
            if finish.clicked() {
                self.finish();
            }
            ui.label("speed-up");
            ui.add(
                egui::DragValue::new(&mut self.speed_up)
                    .range(1.0..=100.0)
                    .suffix(" x"),
            )
            .on_hover_text("stand seconds per real second, 1 to 100");
        });
        self.csv_row(ui, cx);
        if !self.message.is_empty() {
            ui.label(&self.message);
        }
        ui.separator();
        // The stand and its readings side by side, or one under the other when narrow.
        if ui.available_width() < 200.0 + 16.0 + 300.0 {
            self.stand_drawing(ui, cx);
            self.readings_plots(ui, cx);
        } else {
            ui.horizontal(|ui| {
                self.stand_drawing(ui, cx);
                ui.vertical(|ui| self.readings_plots(ui, cx));
            });
        }
        if self.result.is_some() {
            ui.separator();
            self.fit_results(ui, cx);
            ui.separator();
            self.apply_to_mixer(ui, cx);
            ui.separator();
            self.fit_plots(ui, cx);
        }
    }

    fn stand_settings(&mut self, ui: &mut egui::Ui, cx: &mut Cx<'_>) {
        let narrow = cx.narrow;
        let p = &mut *self;
        // Two settings a row, one on a phone.
        let pair_done = |ui: &mut egui::Ui| {
            if narrow {
                ui.end_row();
            }
        };
        egui::Grid::new("ident/settings")
            .num_columns(if narrow { 2 } else { 4 })
            .show(ui, |ui| {
                ui.label("rotor");
                egui::ComboBox::from_id_salt("ident/rotor")
                    .selected_text(format!("rotor {}", p.rotor))
                    .show_ui(ui, |ui| {
                        for r in 1..=4 {
                            ui.selectable_value(&mut p.rotor, r, format!("rotor {r}"));
                        }
                    })
                    .response
                    .on_hover_text("which of the plant's four rotors goes on the stand");
                pair_done(ui);
                ui.label("dwell");
                ui.add(
                    egui::DragValue::new(&mut p.schedule.dwell_s)
                        .range(0.3..=10.0)
                        .speed(0.05)
                        .suffix(" s"),
                )
                .on_hover_text("time at each speed, s; the first settle time of each is discarded");
                ui.end_row();
                ui.label("speeds from");
                ui.add(
                    egui::DragValue::new(&mut p.schedule.from_rad_s)
                        .range(0.0..=1000.0)
                        .suffix(" rad/s"),
                )
                .on_hover_text("the first speed, rad/s");
                pair_done(ui);
                ui.label("to");
                ui.add(
                    egui::DragValue::new(&mut p.schedule.to_rad_s)
                        .range(0.0..=1000.0)
                        .suffix(" rad/s"),
                )
                .on_hover_text("the last speed, rad/s, at most the rotor's limit");
                ui.end_row();
                ui.label("step");
                ui.add(
                    egui::DragValue::new(&mut p.schedule.step_rad_s)
                        .range(1.0..=500.0)
                        .suffix(" rad/s"),
                )
                .on_hover_text("between speeds, rad/s");
                pair_done(ui);
                ui.label("seed");
                ui.add(egui::DragValue::new(&mut p.sensor.seed))
                    .on_hover_text(
                        "the sensor noise's random stream (the same seed, the same readings)",
                    );
                ui.end_row();
                ui.label("thrust noise");
                ui.add(
                    egui::DragValue::new(&mut p.sensor.thrust_noise_sd_n)
                        .range(0.0..=5.0)
                        .speed(0.005)
                        .suffix(" N"),
                )
                .on_hover_text("the force sensor's noise, standard deviation per sample, N");
                pair_done(ui);
                ui.label("moment noise");
                ui.add(
                    egui::DragValue::new(&mut p.sensor.moment_noise_sd_nm)
                        .range(0.0..=0.5)
                        .speed(0.0005)
                        .suffix(" N m"),
                )
                .on_hover_text("the torque sensor's noise, standard deviation per sample, N m");
                ui.end_row();
            });
    }

    fn csv_row(&mut self, ui: &mut egui::Ui, cx: &mut Cx<'_>) {
        ui.horizontal_wrapped(|ui| {
            #[cfg(not(target_arch = "wasm32"))]
            {
                let label = ui.label("measured CSV");
                ui.text_edit_singleline(&mut self.csv_path)
                    .labelled_by(label.id)
                    .on_hover_text("a file of speed_rad_s, thrust_n, moment_nm rows (qms identify writes rotorN_points.csv)");
            }
            let load = ui
                .button("load measured CSV…")
                .on_hover_text("fit your own stand's data (columns speed_rad_s, thrust_n, moment_nm) as the chosen rotor's");
            cx.widgets.insert("ident/load".into(), load.rect);
            if load.clicked() {
                #[cfg(not(target_arch = "wasm32"))]
                {
                    let path = self.csv_path.clone();
                    match std::fs::read(&path) {
                        Ok(bytes) => self.load_csv_text(&path, &bytes),
                        Err(e) => {
                            self.message = format!("{path}: cannot read the file: {e}")
                        }
                    }
                }
                #[cfg(target_arch = "wasm32")]
                super::files::browser_pick_into(self.upload.clone(), "rotor data", "csv");
            }
        });
    }

    /// The stand drawn: the rotor on its post over the sensor, the blades turning, the
    /// thrust as an arrow.
    fn stand_drawing(&mut self, ui: &mut egui::Ui, cx: &mut Cx<'_>) {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(200.0, 230.0), egui::Sense::hover());
        cx.widgets.insert("ident/stand".into(), rect);
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 4.0, Color32::from_rgb(236, 240, 246));
        let p = &self;
        let (speed, thrust, moment, time) = match &p.run {
            Some(r) => {
                let last = r.state.samples.last();
                (
                    r.state.speed_rad_s,
                    last.map_or(0.0, |s| s.thrust_n),
                    last.map_or(0.0, |s| s.moment_nm),
                    r.state.time_s,
                )
            }
            None => (0.0, 0.0, 0.0, 0.0),
        };
        let ink = Color32::from_rgb(60, 64, 72);
        let c = rect.center();
        let base_y = rect.bottom() - 30.0;
        let rotor_y = rect.top() + 95.0;
        // The bench, the sensor block and the post.
        painter.rect_filled(
            egui::Rect::from_center_size(egui::pos2(c.x, base_y + 6.0), egui::vec2(150.0, 10.0)),
            2.0,
            ink,
        );
        painter.rect_filled(
            egui::Rect::from_center_size(egui::pos2(c.x, base_y - 8.0), egui::vec2(40.0, 18.0)),
            2.0,
            Color32::from_rgb(90, 110, 160),
        );
        painter.line_segment(
            [
                egui::pos2(c.x, base_y - 17.0),
                egui::pos2(c.x, rotor_y + 6.0),
            ],
            egui::Stroke::new(5.0, ink),
        );
        // The motor and the rotor disc seen from the side, with its blades turning.
        painter.rect_filled(
            egui::Rect::from_center_size(egui::pos2(c.x, rotor_y + 6.0), egui::vec2(16.0, 14.0)),
            2.0,
            ink,
        );
        let disc = Color32::from_rgba_unmultiplied(120, 140, 180, if speed > 1.0 { 90 } else { 0 });
        painter.add(egui::Shape::ellipse_filled(
            egui::pos2(c.x, rotor_y),
            egui::vec2(70.0, 9.0),
            disc,
        ));
        let phase = self.blade_phase_rad as f32;
        let half = 70.0 * phase.cos();
        painter.line_segment(
            [
                egui::pos2(c.x - half, rotor_y),
                egui::pos2(c.x + half, rotor_y),
            ],
            egui::Stroke::new(3.0, ink),
        );
        // Thrust: an arrow up, its length to scale (the rotor's largest thrust is 80 px).
        let max_thrust = p
            .run
            .as_ref()
            .map_or(1.0, |r| {
                r.stand.kf * r.stand.max_speed_rad_s * r.stand.max_speed_rad_s
            })
            .max(1e-9);
        let len = (thrust / max_thrust).clamp(0.0, 1.0) as f32 * 80.0;
        if len > 1.0 {
            painter.arrow(
                egui::pos2(c.x + 50.0, rotor_y - 8.0),
                egui::vec2(0.0, -len),
                egui::Stroke::new(2.5, Color32::from_rgb(200, 60, 40)),
            );
        }
        let text = format!(
            "t = {time:.1} s\nW = {speed:.0} rad/s\nF = {thrust:.2} N\nM = {:.2} mN m",
            moment * 1e3
        );
        painter.text(
            rect.left_top() + egui::vec2(6.0, 4.0),
            egui::Align2::LEFT_TOP,
            text,
            egui::FontId::monospace(11.0),
            ink,
        );
    }

    /// The sensor's readings against time, as they come.
    fn readings_plots(&mut self, ui: &mut egui::Ui, cx: &mut Cx<'_>) {
        let Some(run) = &self.run else {
            ui.label(
                RichText::new("run the test stand to see the sensor's readings")
                    .color(Color32::GRAY),
            );
            return;
        };
        let samples = &run.state.samples;
        let every = (samples.len() / PLOT_POINTS).max(1);
        let series = |f: fn(&crate::identification::RawSample) -> f64| -> Vec<[f64; 2]> {
            samples
                .iter()
                .step_by(every)
                .chain(samples.last())
                .map(|s| [s.time_s, f(s)])
                .collect()
        };
        let thrust = series(|s| s.thrust_n);
        let moment = series(|s| s.moment_nm * 1e3);
        let width = ui.available_width().clamp(200.0, 420.0);
        let r = Plot::new("ident/thrust")
            .height(105.0)
            .width(width)
            .x_axis_label("t (s)")
            .y_axis_label("F (N)")
            .allow_scroll(false)
            .show(ui, |plot| {
                plot.line(Line::new("thrust (N)", PlotPoints::from(thrust)));
            });
        cx.widgets
            .insert("ident/plot/thrust".into(), r.response.rect);
        Plot::new("ident/moment")
            .height(105.0)
            .width(width)
            .x_axis_label("t (s)")
            .y_axis_label("M (mN m)")
            .allow_scroll(false)
            .show(ui, |plot| {
                plot.line(
                    Line::new("moment (mN m)", PlotPoints::from(moment))
                        .color(Color32::from_rgb(40, 140, 90)),
                );
            });
    }

    fn fit_results(&mut self, ui: &mut egui::Ui, cx: &mut Cx<'_>) {
        let Some(res) = &self.result else {
            return;
        };
        let r = &res.report;
        ui.label(RichText::new(format!("Fit: {} ({} points)", res.source, r.points)).strong());
        let narrow = cx.narrow;
        let value = |est: f64, truth: Option<f64>| -> [String; 2] {
            match truth {
                Some(t) => [
                    format!("{t:.4e}"),
                    format!("{:+.4}%", (est / t - 1.0) * 100.0),
                ],
                None => ["unknown".into(), String::new()],
            }
        };
        let kf_truth = value(r.kf, r.kf_true);
        let km_truth = value(r.km, r.km_true);
        let ci = |c: [f64; 2]| format!("[{:.4e}, {:.4e}]", c[0], c[1]);
        let table = egui::Grid::new("ident/fit").striped(true).show(ui, |ui| {
            if narrow {
                // A phone: one coefficient after the other, a quantity per row.
                for (name, est, interval, truth, r2) in [
                    ("KF (N s^2)", r.kf, ci(r.kf_ci95), &kf_truth, r.r2_thrust),
                    ("KM (N m s^2)", r.km, ci(r.km_ci95), &km_truth, r.r2_moment),
                ] {
                    ui.label(RichText::new(name).strong());
                    ui.monospace(format!("{est:.4e}"));
                    ui.end_row();
                    for (what, v) in [
                        ("95% interval", interval),
                        ("true (plant)", truth[0].clone()),
                        ("error", truth[1].clone()),
                        ("R^2", format!("{r2:.6}")),
                    ] {
                        ui.label(what);
                        ui.monospace(v);
                        ui.end_row();
                    }
                }
                return;
            }
            for h in [
                "",
                "estimate",
                "95% interval",
                "true (plant)",
                "error",
                "R^2",
            ] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for (name, est, interval, truth, r2) in [
                ("KF (N s^2)", r.kf, ci(r.kf_ci95), &kf_truth, r.r2_thrust),
                ("KM (N m s^2)", r.km, ci(r.km_ci95), &km_truth, r.r2_moment),
            ] {
                ui.label(name);
                ui.monospace(format!("{est:.4e}"));
                ui.monospace(interval);
                ui.monospace(&truth[0]);
                ui.monospace(&truth[1]);
                ui.monospace(format!("{r2:.6}"));
                ui.end_row();
            }
        });
        cx.widgets
            .insert("ident/fit_table".into(), table.response.rect);
    }

    /// The data and the fitted lines against W^2, and the residuals.
    fn fit_plots(&mut self, ui: &mut egui::Ui, cx: &mut Cx<'_>) {
        let Some(res) = &self.result else {
            return;
        };
        let x: Vec<f64> = res
            .points
            .iter()
            .map(|p| p.speed_rad_s * p.speed_rad_s)
            .collect();
        let x_max = x.iter().copied().fold(0.0, f64::max);
        let (kf, km) = (res.fit.thrust.coefficient, res.fit.moment.coefficient);
        let data = |f: fn(&DataPoint) -> f64, k: f64| -> Vec<[f64; 2]> {
            res.points
                .iter()
                .map(|p| [p.speed_rad_s * p.speed_rad_s, f(p) * k])
                .collect()
        };
        let f_data = data(|p| p.thrust_n, 1.0);
        let m_data = data(|p| p.moment_nm, 1e3);
        let f_res: Vec<[f64; 2]> = x
            .iter()
            .zip(&res.fit.thrust.residuals)
            .map(|(x, r)| [*x, *r])
            .collect();
        let m_res: Vec<[f64; 2]> = x
            .iter()
            .zip(&res.fit.moment.residuals)
            .map(|(x, r)| [*x, r * 1e3])
            .collect();
        let width = (ui.available_width() / 3.0 - 8.0).clamp(150.0, 260.0);
        ui.horizontal_wrapped(|ui| {
            let fit_plot = Plot::new("ident/fit/thrust")
                .height(150.0)
                .width(width)
                .x_axis_label("W^2 (rad^2/s^2)")
                .y_axis_label("F (N)")
                .legend(Legend::default().position(egui_plot::Corner::LeftTop))
                .allow_scroll(false)
                .show(ui, |plot| {
                    plot.points(Points::new("measured", PlotPoints::from(f_data)).radius(3.0));
                    plot.line(Line::new(
                        "KF W^2",
                        PlotPoints::from(vec![[0.0, 0.0], [x_max, kf * x_max]]),
                    ));
                });
            cx.widgets
                .insert("ident/plot/fit".into(), fit_plot.response.rect);
            Plot::new("ident/fit/moment")
                .height(150.0)
                .width(width)
                .x_axis_label("W^2 (rad^2/s^2)")
                .y_axis_label("M (mN m)")
                .legend(Legend::default().position(egui_plot::Corner::LeftTop))
                .allow_scroll(false)
                .show(ui, |plot| {
                    plot.points(
                        Points::new("measured", PlotPoints::from(m_data))
                            .radius(3.0)
                            .color(Color32::from_rgb(40, 140, 90)),
                    );
                    plot.line(Line::new(
                        "KM W^2",
                        PlotPoints::from(vec![[0.0, 0.0], [x_max, km * x_max * 1e3]]),
                    ));
                });
            Plot::new("ident/residuals")
                .height(150.0)
                .width(width)
                .x_axis_label("W^2 (rad^2/s^2)")
                .y_axis_label("residual")
                .legend(Legend::default().position(egui_plot::Corner::LeftTop))
                .allow_scroll(false)
                .show(ui, |plot| {
                    plot.points(Points::new("thrust (N)", PlotPoints::from(f_res)).radius(3.0));
                    plot.points(
                        Points::new("moment (mN m)", PlotPoints::from(m_res))
                            .radius(3.0)
                            .color(Color32::from_rgb(40, 140, 90)),
                    );
                });
        });
    }

    fn apply_to_mixer(&mut self, ui: &mut egui::Ui, cx: &mut Cx<'_>) {
        let Some(rotor) = self.result.as_ref().map(|r| r.rotor) else {
            return;
        };
        let editable = !cx.reviewing;
        ui.label(RichText::new("The controller's mixer (eq. 43)").strong());
        ui.horizontal_wrapped(|ui| {
            ui.add_enabled_ui(editable, |ui| {
                let now = cx.session.mixer_coefficients();
                let one = ui
                    .button(format!("apply to rotor {rotor} of the mixer"))
                    .on_hover_text("the controllers' mixer assumes these KF and KM for this rotor from now on; the plant keeps its own (journaled: a link replays it)");
                cx.widgets.insert("ident/apply".into(), one.rect);
                let all = ui
                    .button("apply to all four rotors")
                    .on_hover_text("the same KF and KM for every rotor (one rotor measured, the others assumed alike)");
                cx.widgets.insert("ident/apply_all".into(), all.rect);
                let back = ui
                    .button("back to the scenario's coefficients")
                    .on_hover_text("the mixer assumes the scenario's rotor model again");
                cx.widgets.insert("ident/restore".into(), back.rect);
                let chosen = if one.clicked() {
                    Some(self.applied(now, false))
                } else if all.clicked() {
                    Some(self.applied(now, true))
                } else if back.clicked() {
                    Some(None)
                } else {
                    None
                };
                if let Some(model) = chosen {
                    let result = cx.session.set_mixer(model);
                    self.message = match result {
                        Ok(()) => cx.session.message.clone(),
                        Err(e) => e,
                    };
                }
            });
        });
        let (kf, km) = cx.session.mixer_coefficients();
        let plant = &cx.session.focused().sim.plant.rotors;
        let table = egui::Grid::new("ident/mixer")
            .num_columns(3)
            .striped(true)
            .show(ui, |ui| {
                for h in ["", "mixer KF (vs plant)", "mixer KM (vs plant)"] {
                    ui.label(RichText::new(h).strong());
                }
                ui.end_row();
                let cell = |assumed: f64, truth: f64| {
                    format!("{assumed:.4e} ({:+.2}%)", (assumed / truth - 1.0) * 100.0)
                };
                for i in 0..4 {
                    ui.label(format!("rotor {}", i + 1));
                    ui.monospace(cell(kf[i], plant.kf[i]));
                    ui.monospace(cell(km[i], plant.km[i]));
                    ui.end_row();
                }
            });
        cx.widgets
            .insert("ident/mixer_table".into(), table.response.rect);
    }
}
