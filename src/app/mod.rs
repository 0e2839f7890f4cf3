//! The interactive app (eframe, native and web): a view and a pair of hands on an
//! [`Session`](crate::interactive::Session). It holds no physics: every action goes through
//! the session's API, and the 3D view draws a snapshot of its state.
// Drawing only (camera, meshes, zoom): the platform's trigonometry is fine here; the
// simulation core computes through `crate::math` (clippy.toml).
#![allow(clippy::disallowed_methods)]

pub mod camera;
#[cfg(not(target_arch = "wasm32"))]
pub mod capture;
mod compare;
mod disturbances_panel;
mod hook;
pub mod push;
pub mod render;
pub mod scene;
mod scoreboard;

use crate::control::{CHANNELS, ControllerKind, ControllerState, FUZZY_SETS, FmrlcGains, RicGains};
use crate::interactive::Session;
use crate::plant::SimStatus;
use crate::scenario::Scenario;
use camera::OrbitCamera;
use eframe::egui::{self, Color32, RichText};
use eframe::egui_wgpu;
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, VLine};
use scene::{Visuals, build_scene};

/// A plottable variable: label and how to read (desired, actual) from a sample.
struct PlotVar {
    label: &'static str,
    read: fn(&crate::run::Sample) -> (Option<f64>, f64),
}

const PLOT_VARS: [PlotVar; 29] = [
    PlotVar {
        label: "X (m)",
        read: |s| (Some(s.q_desired[0]), s.q[0]),
    },
    PlotVar {
        label: "Y (m)",
        read: |s| (Some(s.q_desired[1]), s.q[1]),
    },
    PlotVar {
        label: "Z (m)",
        read: |s| (Some(s.q_desired[2]), s.q[2]),
    },
    PlotVar {
        label: "phi (rad)",
        read: |s| (Some(s.q_desired[3]), s.q[3]),
    },
    PlotVar {
        label: "theta (rad)",
        read: |s| (Some(s.q_desired[4]), s.q[4]),
    },
    PlotVar {
        label: "psi (rad)",
        read: |s| (Some(s.q_desired[5]), s.q[5]),
    },
    PlotVar {
        label: "theta1 (rad)",
        read: |s| (Some(s.q_desired[6]), s.q[6]),
    },
    PlotVar {
        label: "theta2 (rad)",
        read: |s| (Some(s.q_desired[7]), s.q[7]),
    },
    PlotVar {
        label: "ee x (m)",
        read: |s| (Some(s.ee_desired[0]), s.ee[0]),
    },
    PlotVar {
        label: "ee y (m)",
        read: |s| (Some(s.ee_desired[1]), s.ee[1]),
    },
    PlotVar {
        label: "ee z (m)",
        read: |s| (Some(s.ee_desired[2]), s.ee[2]),
    },
    PlotVar {
        label: "gripper roll (rad)",
        read: |s| (Some(s.ee_desired[3]), s.ee[3]),
    },
    PlotVar {
        label: "gripper pitch (rad)",
        read: |s| (Some(s.ee_desired[4]), s.ee[4]),
    },
    PlotVar {
        label: "gripper yaw (rad)",
        read: |s| (Some(s.ee_desired[5]), s.ee[5]),
    },
    PlotVar {
        label: "rotor 1 (rad/s)",
        read: |s| (None, s.rotor_speeds_rad_s[0]),
    },
    PlotVar {
        label: "rotor 2 (rad/s)",
        read: |s| (None, s.rotor_speeds_rad_s[1]),
    },
    PlotVar {
        label: "rotor 3 (rad/s)",
        read: |s| (None, s.rotor_speeds_rad_s[2]),
    },
    PlotVar {
        label: "rotor 4 (rad/s)",
        read: |s| (None, s.rotor_speeds_rad_s[3]),
    },
    PlotVar {
        label: "thrust (N)",
        read: |s| (None, s.thrust_n),
    },
    PlotVar {
        label: "Tm1 (N m)",
        read: |s| (None, s.joint_torques_nm[0]),
    },
    PlotVar {
        label: "Tm2 (N m)",
        read: |s| (None, s.joint_torques_nm[1]),
    },
    PlotVar {
        label: "payload (kg)",
        read: |s| (None, s.payload_kg),
    },
    PlotVar {
        label: "wind x (m/s)",
        read: |s| (None, s.wind_m_s[0]),
    },
    PlotVar {
        label: "wind y (m/s)",
        read: |s| (None, s.wind_m_s[1]),
    },
    PlotVar {
        label: "wind z (m/s)",
        read: |s| (None, s.wind_m_s[2]),
    },
    PlotVar {
        label: "push x (N)",
        read: |s| (None, s.push_force_n[0]),
    },
    PlotVar {
        label: "push y (N)",
        read: |s| (None, s.push_force_n[1]),
    },
    PlotVar {
        label: "push z (N)",
        read: |s| (None, s.push_force_n[2]),
    },
    PlotVar {
        label: "Z seen by the controller (m)",
        read: |s| (None, s.q_measured[2]),
    },
];

/// The app.
#[derive(Debug)]
pub struct QmsApp {
    /// The session it shows.
    pub session: Session,
    /// The 3D view's camera.
    pub camera: OrbitCamera,
    /// Whether the camera follows the vehicle.
    pub follow: bool,
    visuals: Visuals,
    dragging_target: bool,
    /// The push held by Ctrl-drag, if any.
    push_grab: Option<push::Grab>,
    /// The wind direction the panel shows (kept while the wind is calm), degrees.
    wind_heading_deg: f64,
    plot_vars: [bool; PLOT_VARS.len()],
    plots_paused: bool,
    frozen: Option<Vec<(ControllerKind, Vec<crate::run::Sample>)>>,
    gain_channel: usize,
    view_channel: usize,
    has_renderer: bool,
    /// CPU time of the last frame, s (from eframe).
    pub frame_cpu_s: f32,
    /// CPU time summed over the frames after the first 30, s, and how many.
    frame_cpu_sum_s: f64,
    frame_cpu_frames: u64,
    rtf: f64,
    /// Frame interval, smoothed, s.
    frame_interval_s: f64,
    scenario_path: String,
    export_path: String,
    /// The 3D view's rectangle and the target marker's screen position last frame (for
    /// tests and for the browser state hook).
    pub view_rect: Option<egui::Rect>,
    /// Where the target marker was drawn last frame.
    pub target_screen: Option<egui::Pos2>,
    /// Where the vehicle's body centre was drawn last frame.
    pub body_screen: Option<egui::Pos2>,
    /// Where the gripper was drawn last frame.
    pub ee_screen: Option<egui::Pos2>,
    /// Where each vehicle's body was drawn last frame (compare mode's click-to-focus).
    pub vehicle_screens: Vec<Option<egui::Pos2>>,
    /// Frames drawn so far.
    pub frames: u64,
    /// Rectangles of the widgets end-to-end tests press, by name ("controller/fmrlc",
    /// "gain/ric/kp", "button/pick", ...), from the last frame.
    pub widgets: std::collections::BTreeMap<String, egui::Rect>,
    /// The GPU backend and adapter the 3D view draws with (none in headless tests).
    pub renderer_info: Option<String>,
    /// Physical pixels per egui point, last frame.
    pub pixels_per_point: f32,
    /// A pending screenshot of the window (the `--screenshot` flag).
    #[cfg(not(target_arch = "wasm32"))]
    pub capture: Option<capture::Capture>,
    /// A panic caught in a frame: shown instead of the UI, with a way back.
    pub crash: Option<String>,
    /// A scenario file picked in the browser, waiting for the next frame.
    #[cfg(target_arch = "wasm32")]
    upload: std::rc::Rc<std::cell::RefCell<Option<(String, String)>>>,
}

/// The controllers' clock: nanoseconds since the first call (the page's `performance.now()`
/// in the browser: its coarse ticks still give an unbiased mean over many steps).
fn clock_ns() -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    {
        static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_nanos() as f64
    }
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.performance())
            .map_or(0.0, |p| p.now() * 1e6)
    }
}

/// What a cancelled (or unavailable) native file dialog leaves in the status line.
const NO_DIALOG: &str =
    "no file chosen (without a desktop file dialog, type a path and use load/save/export)";

/// A path chosen in a save dialog (natively), or the typed one in the browser (where saving
/// downloads a file of that name).
fn dialog_save_path(current: &str, kind: &str, ext: &str) -> Option<String> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let file_name = std::path::Path::new(current.trim())
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default();
        rfd::FileDialog::new()
            .add_filter(kind, &[ext])
            .set_file_name(file_name)
            .save_file()
            .map(|p| p.display().to_string())
    }
    #[cfg(target_arch = "wasm32")]
    {
        let _ = (kind, ext);
        Some(current.to_owned())
    }
}

impl QmsApp {
    /// The app on eframe, with the renderer's GPU resources built once.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let renderer_info = cc.wgpu_render_state.as_ref().map(|rs| {
            let r = render::SceneRenderer::new(
                &rs.device,
                rs.target_format,
                Some(render::DEPTH_FORMAT),
            );
            rs.renderer.write().callback_resources.insert(r);
            let info = rs.adapter.get_info();
            format!("{:?}: {}", info.backend, info.name)
        });
        let mut app = Self::with_session(Session::new(Scenario::paper()), renderer_info.is_some());
        app.renderer_info = renderer_info;
        app
    }

    /// The app on a session, with or without a GPU renderer (headless tests have none).
    pub fn with_session(mut session: Session, has_renderer: bool) -> Self {
        session.clock = Some(clock_ns);
        let mut plot_vars = [false; PLOT_VARS.len()];
        plot_vars[2] = true;
        plot_vars[10] = true;
        Self {
            session,
            camera: OrbitCamera::default(),
            follow: false,
            visuals: Visuals::default(),
            dragging_target: false,
            push_grab: None,
            wind_heading_deg: 0.0,
            ee_screen: None,
            vehicle_screens: Vec::new(),
            plot_vars,
            plots_paused: false,
            frozen: None,
            gain_channel: 2,
            view_channel: 2,
            has_renderer,
            frame_cpu_s: 0.0,
            frame_cpu_sum_s: 0.0,
            frame_cpu_frames: 0,
            rtf: 0.0,
            frame_interval_s: 1.0 / 60.0,
            scenario_path: "assets/scenarios/paper.toml".into(),
            export_path: "qms-run.csv".into(),
            view_rect: None,
            target_screen: None,
            body_screen: None,
            frames: 0,
            widgets: Default::default(),
            renderer_info: None,
            pixels_per_point: 1.0,
            #[cfg(not(target_arch = "wasm32"))]
            capture: None,
            crash: None,
            #[cfg(target_arch = "wasm32")]
            upload: Default::default(),
        }
    }

    /// Advance the simulation by a frame's real time and draw the whole UI.
    pub fn frame(&mut self, ui: &mut egui::Ui) {
        #[cfg(target_arch = "wasm32")]
        {
            let picked = self.upload.borrow_mut().take();
            if let Some((name, text)) = picked {
                self.load_scenario_text(&name, &text);
            }
        }
        self.frames += 1;
        self.pixels_per_point = ui.ctx().pixels_per_point();
        self.widgets.clear();
        let dt = f64::from(ui.input(|i| i.unstable_dt)).clamp(0.0, 0.1);
        let t0 = self.session.state.plant.time_s;
        let steps = self.session.advance(dt);
        if dt > 0.0 {
            let rtf = (self.session.state.plant.time_s - t0) / dt;
            self.rtf = 0.9 * self.rtf + 0.1 * rtf;
            self.frame_interval_s = 0.95 * self.frame_interval_s + 0.05 * dt;
        }
        let sim_dt = steps as f64 * self.session.sim.plant_dt_s;
        for (p, w) in self
            .visuals
            .rotor_phase_rad
            .iter_mut()
            .zip(self.session.state.plant.rotor_speeds_rad_s)
        {
            // The blades turn at a fraction of their speed, so they read as turning on screen.
            *p = (*p + w * sim_dt * 0.05) % std::f64::consts::TAU;
        }
        self.keys(ui);
        egui::Panel::bottom("status").show(ui, |ui| self.status_line(ui));
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(290.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui));
            });
        egui::Panel::right("controller")
            .resizable(true)
            .default_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controller_panel(ui));
            });
        egui::Panel::bottom("plots")
            .resizable(true)
            .default_size(230.0)
            .show(ui, |ui| self.plots(ui));
        egui::CentralPanel::default().show(ui, |ui| self.view_3d(ui));
        if self.session.playing && self.session.state.plant.status.is_running() {
            ui.ctx().request_repaint();
        }
    }

    fn keys(&mut self, ui: &mut egui::Ui) {
        if ui.ctx().memory(|m| m.focused().is_some()) {
            return;
        }
        let (pick, place, space) = ui.input(|i| {
            (
                i.key_pressed(egui::Key::P),
                i.key_pressed(egui::Key::L),
                i.key_pressed(egui::Key::Space),
            )
        });
        if pick {
            let _ = self.session.pick();
        }
        if place {
            let _ = self.session.place();
        }
        if space {
            self.session.playing = !self.session.playing;
        }
    }

    fn status_line(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            let st = &self.session.state.plant;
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
                self.session.kind.name().to_uppercase()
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
                }
            }
            if !self.session.message.is_empty() {
                ui.separator();
                ui.label(&self.session.message);
            }
        });
    }

    fn controls(&mut self, ui: &mut egui::Ui) {
        let s = &mut self.session;
        ui.heading("Simulation");
        ui.horizontal(|ui| {
            if ui
                .button(if s.playing { "pause" } else { "play" })
                .clicked()
            {
                s.playing = !s.playing;
            }
            if ui.button("step").on_hover_text("one plant step").clicked() {
                s.playing = false;
                s.step_once();
            }
            if ui.button("reset").clicked() {
                s.reset();
            }
        });
        ui.add(
            egui::Slider::new(&mut s.time_scale, 0.1..=10.0)
                .logarithmic(true)
                .text("time scale"),
        );
        if ui.button("run the paper scenario").clicked() {
            let kind = s.kind;
            *s = Session::new(Scenario::paper());
            s.switch_controller(kind);
        }
        ui.separator();
        ui.heading("Target (end effector)");
        let mut pos = s.target.position_m;
        let mut rpy = s.target.gripper_rpy_rad;
        let mut changed = false;
        ui.horizontal(|ui| {
            for (k, name) in ["x", "y", "z"].iter().enumerate() {
                let label = ui.label(*name);
                let field = ui
                    .add(egui::DragValue::new(&mut pos[k]).speed(0.01).suffix(" m"))
                    .labelled_by(label.id);
                self.widgets.insert(format!("target/{name}"), field.rect);
                changed |= field.changed();
            }
        });
        for (k, name) in ["gripper roll", "gripper pitch", "gripper yaw"]
            .iter()
            .enumerate()
        {
            let range = if k == 2 {
                -std::f64::consts::PI..=std::f64::consts::PI
            } else {
                -std::f64::consts::FRAC_PI_2..=std::f64::consts::FRAC_PI_2
            };
            changed |= ui
                .add(egui::Slider::new(&mut rpy[k], range).text(format!("{name} (rad)")))
                .changed();
        }
        if changed {
            s.preview_target(pos, rpy);
        }
        ui.add(egui::Slider::new(&mut s.move_duration_s, 0.5..=30.0).text("move duration (s)"));
        match &s.target.problem {
            None => {
                ui.label(RichText::new("reachable").color(Color32::from_rgb(20, 140, 60)));
            }
            Some(p) => {
                ui.label(RichText::new(format!("unreachable: {p}")).color(Color32::RED));
            }
        }
        if ui.button("fly there").clicked() {
            let _ = s.commit_target();
        }
        ui.label("Drag the green marker in the view (hold Shift to move it vertically).");
        ui.separator();
        ui.heading("Payload");
        ui.label(format!(
            "{} ({:.3} kg), gripper {:.3} m away",
            if s.payload.carried {
                "carried"
            } else {
                "resting"
            },
            s.payload.mass_kg,
            s.gripper_to_payload_m()
        ));
        if !s.payload.carried {
            ui.add(egui::Slider::new(&mut s.payload.mass_kg, 0.01..=0.5).text("mass (kg)"));
        }
        ui.add(egui::Slider::new(&mut s.pick_tolerance_m, 0.01..=0.3).text("pick tolerance (m)"));
        ui.horizontal(|ui| {
            let pick = ui.button("pick (P)");
            if pick.clicked() {
                let _ = s.pick();
            }
            let place = ui.button("place (L)");
            if place.clicked() {
                let _ = s.place();
            }
            self.widgets.insert("button/pick".into(), pick.rect);
            self.widgets.insert("button/place".into(), place.rect);
        });
        ui.separator();
        let header = egui::CollapsingHeader::new(RichText::new("Disturbances").heading())
            .id_salt("disturbances")
            .show(ui, |ui| self.disturbances_panel(ui));
        self.widgets
            .insert("disturbance/header".into(), header.header_response.rect);
        ui.separator();
        ui.heading("Files");
        ui.horizontal(|ui| {
            let label = ui.label("scenario file");
            ui.text_edit_singleline(&mut self.scenario_path)
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            let open = ui.button("open…").on_hover_text("choose a scenario file");
            self.widgets.insert("button/open".into(), open.rect);
            if open.clicked() {
                self.open_scenario_dialog();
            }
            if ui
                .button("load")
                .on_hover_text("load the file named above")
                .clicked()
            {
                self.load_scenario();
            }
            if ui.button("save as…").clicked() {
                self.save_as(false);
            }
            if ui
                .button("save")
                .on_hover_text("save to the file named above")
                .clicked()
            {
                self.save_scenario();
            }
        });
        ui.horizontal(|ui| {
            let label = ui.label("CSV file");
            ui.text_edit_singleline(&mut self.export_path)
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            if ui.button("export recorded run (CSV)…").clicked() {
                self.save_as(true);
            }
            let export = ui.button("export").on_hover_text("to the file named above");
            self.widgets.insert("button/export".into(), export.rect);
            if export.clicked() {
                self.export_csv();
            }
        });
        ui.separator();
        ui.heading("View");
        ui.checkbox(&mut self.follow, "follow the vehicle");
        if ui.button("reset view").clicked() {
            self.camera = OrbitCamera::default();
        }
    }

    /// "Save as": choose a path in a dialog, then save the scenario (or export the CSV).
    fn save_as(&mut self, csv: bool) {
        let (current, kind, ext) = if csv {
            (&self.export_path, "CSV", "csv")
        } else {
            (&self.scenario_path, "QMS scenario", "toml")
        };
        match dialog_save_path(current, kind, ext) {
            None => self.session.message = NO_DIALOG.into(),
            Some(p) if csv => {
                self.export_path = p;
                self.export_csv();
            }
            Some(p) => {
                self.scenario_path = p;
                self.save_scenario();
            }
        }
    }

    fn load_scenario(&mut self) {
        let path = std::path::PathBuf::from(self.scenario_path.trim());
        let loaded = crate::params::read_text(&path).map(|text| (path.display().to_string(), text));
        match loaded {
            Ok((name, text)) => self.load_scenario_text(&name, &text),
            Err(e) => self.session.message = e.to_string(),
        }
    }

    /// Replace the session by the scenario in `text` (named `name` in errors); the
    /// controller in use is kept. A bad file changes nothing and says why.
    pub fn load_scenario_text(&mut self, name: &str, text: &str) {
        match Scenario::from_toml_str(text, Some(std::path::Path::new(name))) {
            Ok(sc) => {
                let kind = self.session.kind;
                self.session = Session::new(sc);
                self.session.switch_controller(kind);
                self.session.message = format!("loaded {name}");
            }
            Err(e) => self.session.message = e.to_string(),
        }
    }

    /// Choose a scenario file: the desktop's file dialog natively, the browser's file picker
    /// on the web (the file arrives on a later frame).
    fn open_scenario_dialog(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            match rfd::FileDialog::new()
                .add_filter("QMS scenario", &["toml"])
                .set_directory("assets/scenarios")
                .pick_file()
            {
                Some(path) => {
                    self.scenario_path = path.display().to_string();
                    self.load_scenario();
                }
                None => self.session.message = NO_DIALOG.into(),
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            let inbox = self.upload.clone();
            wasm_bindgen_futures::spawn_local(async move {
                if let Some(file) = rfd::AsyncFileDialog::new()
                    .add_filter("QMS scenario", &["toml"])
                    .pick_file()
                    .await
                {
                    let bytes = file.read().await;
                    *inbox.borrow_mut() = Some((
                        file.file_name(),
                        String::from_utf8_lossy(&bytes).into_owned(),
                    ));
                }
            });
        }
    }

    fn save_scenario(&mut self) {
        let mut file = self.session.scenario.file.clone();
        // The gains in use become the file's overrides.
        for (c, name) in CHANNELS.iter().enumerate() {
            let g = self.session.sim.controller.ric.gains[c];
            file.ric.insert(
                name.to_lowercase(),
                crate::scenario::RicOverride {
                    kp: Some(g.kp),
                    kd: Some(g.kd),
                    kp_i: Some(g.kp_i),
                    kd_i: Some(g.kd_i),
                    ki_i: Some(g.ki_i),
                    tau_c: Some(g.tau_c),
                },
            );
            let f = self.session.sim.controller.fmrlc.gains[c];
            file.fmrlc.insert(
                name.to_lowercase(),
                crate::scenario::FmrlcOverride {
                    g_e: Some(f.g_e),
                    g_c: Some(f.g_c),
                    g_u: Some(f.g_u),
                    g_ye: Some(f.g_ye),
                    g_yc: Some(f.g_yc),
                    g_p: Some(f.g_p),
                    omega_m_rad_s: Some(f.omega_m_rad_s),
                    zeta_m: Some(f.zeta_m),
                },
            );
        }
        file.controller = self.session.kind.name().to_owned();
        let text = match toml::to_string(&file) {
            Ok(t) => t,
            Err(e) => {
                self.session.message = format!("cannot write the scenario: {e}");
                return;
            }
        };
        self.session.message = save_text(&self.scenario_path, &text);
    }

    fn export_csv(&mut self) {
        let csv = crate::run::samples_to_csv(&self.session.history.samples);
        self.session.message = save_text(&self.export_path, &csv);
    }

    fn controller_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Controller");
        self.controller_choice(ui);
        if self.session.comparing() {
            ui.separator();
            self.scoreboard(ui);
        }
        ui.separator();
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("gains of channel")
                .selected_text(CHANNELS[self.gain_channel])
                .show_ui(ui, |ui| {
                    for (c, name) in CHANNELS.iter().enumerate() {
                        ui.selectable_value(&mut self.gain_channel, c, *name);
                    }
                });
        });
        let c = self.gain_channel;
        ui.label(RichText::new("RIC gains (Table 2)").strong());
        let ric = self.session.sim.controller.ric.gains[c];
        let edit = gain_grid(ui, "ric", &RicGains::NAMES, &mut self.widgets, |n| {
            ric.get(n).unwrap_or(0.0)
        });
        if let Some((name, v)) = edit
            && let Err(e) = self.session.set_ric_gain(c, name, v)
        {
            self.session.message = e;
        }
        ui.label(RichText::new("FMRLC gains").strong());
        let fm = self.session.sim.controller.fmrlc.gains[c];
        let edit = gain_grid(ui, "fmrlc", &FmrlcGains::NAMES, &mut self.widgets, |n| {
            fm.get(n).unwrap_or(0.0)
        });
        if let Some((name, v)) = edit
            && let Err(e) = self.session.set_fmrlc_gain(c, name, v)
        {
            self.session.message = e;
        }
        if ui.button("reset gains to defaults").clicked() {
            self.session.reset_gains();
        }
        ui.separator();
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("inspect channel")
                .selected_text(CHANNELS[self.view_channel])
                .show_ui(ui, |ui| {
                    for (c, name) in CHANNELS.iter().enumerate() {
                        ui.selectable_value(&mut self.view_channel, c, *name);
                    }
                });
        });
        match &self.session.state.controller {
            ControllerState::Ric(_) => {
                ui.label("RIC internal-loop compensation u_k");
                let c = self.view_channel;
                let pts: PlotPoints = self
                    .session
                    .history
                    .samples
                    .iter()
                    .map(|s| [s.time_s, s.compensation[c]])
                    .collect();
                Plot::new("compensation")
                    .height(160.0)
                    .show(ui, |p| p.line(Line::new("u_k", pts)));
            }
            ControllerState::Fuzzy(ch) => {
                ui.label(format!(
                    "rule base of {} (rows: error, columns: change of error)",
                    CHANNELS[self.view_channel]
                ));
                heat_map(
                    ui,
                    &ch[self.view_channel].rules,
                    self.session.sim.controller.fmrlc.gains[self.view_channel].g_u,
                );
            }
        }
    }

    fn plots(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            if ui
                .button(if self.plots_paused {
                    "resume plots"
                } else {
                    "pause plots"
                })
                .clicked()
            {
                self.plots_paused = !self.plots_paused;
                self.frozen = self.plots_paused.then(|| {
                    self.session
                        .vehicles
                        .iter()
                        .map(|v| (v.kind, v.history.samples.iter().copied().collect()))
                        .collect()
                });
            }
            let mut window = self.session.history.window_s;
            if ui
                .add(egui::Slider::new(&mut window, 5.0..=120.0).text("window (s)"))
                .changed()
            {
                for v in &mut self.session.vehicles {
                    v.history.window_s = window;
                }
            }
            for (k, v) in PLOT_VARS.iter().enumerate() {
                ui.checkbox(&mut self.plot_vars[k], v.label);
            }
        });
        let events: Vec<f64> = self
            .session
            .state
            .event_log
            .iter()
            .map(|e| e.time_s)
            .collect();
        let comparing = self.session.comparing();
        let focused_kind = self.session.kind;
        // The live histories are read in place (no per-frame copy); a paused plot shows its
        // copy. One series per vehicle, in its controller's colour when comparing.
        let series: Vec<(ControllerKind, &[crate::run::Sample])> = match &self.frozen {
            Some(f) => f.iter().map(|(k, v)| (*k, v.as_slice())).collect(),
            None => self
                .session
                .vehicles
                .iter_mut()
                .map(|v| (v.kind, &*v.history.samples.make_contiguous()))
                .collect(),
        };
        let plot_vars = &self.plot_vars;
        Plot::new("live plots")
            .legend(Legend::default())
            .x_axis_label("time (s)")
            .show(ui, |p| {
                for (k, v) in PLOT_VARS.iter().enumerate() {
                    if !plot_vars[k] {
                        continue;
                    }
                    for (kind, samples) in &series {
                        let (name, colour) = if comparing {
                            let [r, g, b] = kind.colour_rgb();
                            (
                                format!("{} {}", v.label, kind.name().to_uppercase()),
                                Some(Color32::from_rgb(r, g, b)),
                            )
                        } else {
                            (v.label.to_owned(), None)
                        };
                        let actual: PlotPoints =
                            samples.iter().map(|s| [s.time_s, (v.read)(s).1]).collect();
                        let mut line = Line::new(name.clone(), actual);
                        if let Some(c) = colour {
                            line = line.color(c);
                        }
                        p.line(line);
                        // The desired line once (the focused vehicle's), except for roll and
                        // pitch: each controller's X/Y laws ask for their own.
                        let own_desired =
                            v.label.starts_with("phi") || v.label.starts_with("theta (");
                        let focused = *kind == focused_kind;
                        if samples.first().is_some_and(|s| (v.read)(s).0.is_some())
                            && (focused || own_desired)
                        {
                            let desired: PlotPoints = samples
                                .iter()
                                .map(|s| [s.time_s, (v.read)(s).0.unwrap_or(f64::NAN)])
                                .collect();
                            let mut line = Line::new(format!("{name} desired"), desired)
                                .style(LineStyle::dashed_loose());
                            if let Some(c) = colour {
                                line = line.color(c.gamma_multiply(0.6));
                            }
                            p.line(line);
                        }
                    }
                }
                for t in &events {
                    p.vline(VLine::new("payload event", *t));
                }
            });
    }

    fn view_3d(&mut self, ui: &mut egui::Ui) {
        let (rect, response) =
            ui.allocate_exact_size(ui.available_size(), egui::Sense::click_and_drag());
        self.view_rect = Some(rect);
        let size = [
            f64::from(rect.width()).max(1.0),
            f64::from(rect.height()).max(1.0),
        ];
        if self.follow {
            let q = self.session.state.plant.q;
            self.camera.target = [q[0], q[1], q[2] - 0.1];
        }
        let to_local = |p: egui::Pos2| [f64::from(p.x - rect.min.x), f64::from(p.y - rect.min.y)];
        let on_screen = |p: [f64; 2]| rect.min + egui::vec2(p[0] as f32, p[1] as f32);
        self.target_screen = self
            .camera
            .project(self.session.target.position_m, size)
            .map(on_screen);
        let q = self.session.state.plant.q;
        self.body_screen = self.camera.project([q[0], q[1], q[2]], size).map(on_screen);
        let ee = self.session.sim.ee_actual(&self.session.state).position;
        self.ee_screen = self.camera.project(ee, size).map(on_screen);
        self.vehicle_screens = self
            .session
            .vehicles
            .iter()
            .map(|v| {
                let q = v.state.plant.q;
                self.camera.project([q[0], q[1], q[2]], size).map(on_screen)
            })
            .collect();
        self.focus_by_click(&response);
        let pushing = self.push_by_mouse(ui, &response, rect, size);
        // Start dragging the target when the press lands on its marker.
        // Hit-test where the button went down, not where the pointer is once the drag is
        // recognized (it may have moved past the marker by then at a low frame rate).
        let press = ui
            .input(|i| i.pointer.press_origin())
            .or(response.interact_pointer_pos());
        if response.drag_started_by(egui::PointerButton::Primary)
            && !pushing
            && let (Some(pos), Some(marker)) = (press, self.target_screen)
        {
            self.dragging_target = pos.distance(marker) < 18.0;
        }
        let shift = ui.input(|i| i.modifiers.shift);
        if self.dragging_target && response.dragged_by(egui::PointerButton::Primary) {
            let mut p = self.session.target.position_m;
            if shift {
                p[2] -= f64::from(response.drag_delta().y) * self.camera.distance_m * 0.002;
            } else if let Some(pos) = response.interact_pointer_pos()
                && let Some(hit) = self
                    .camera
                    .ray(to_local(pos), size)
                    .hit_horizontal_plane(p[2])
            {
                p[0] = hit.x;
                p[1] = hit.y;
            }
            let rpy = self.session.target.gripper_rpy_rad;
            self.session.preview_target(p, rpy);
        } else if response.dragged_by(egui::PointerButton::Primary) && !pushing {
            let d = response.drag_delta();
            self.camera.orbit(f64::from(d.x), f64::from(d.y));
        }
        if response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
        {
            let d = response.drag_delta();
            self.camera.pan(f64::from(d.x), f64::from(d.y), size[1]);
        }
        if response.drag_stopped() && self.dragging_target {
            self.dragging_target = false;
            let _ = self.session.commit_target();
        }
        if response.hovered() {
            let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            self.camera
                .zoom(f64::from(zoom) * (f64::from(scroll) * 0.002).exp());
        }
        let frame = build_scene(
            &self.session,
            &self.camera,
            size[0] / size[1],
            &self.visuals,
        );
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, Color32::from_rgb(232, 236, 242));
        if self.has_renderer {
            painter.add(egui_wgpu::Callback::new_paint_callback(
                rect,
                render::SceneCallback { frame },
            ));
        } else {
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "3D view needs the wgpu renderer",
                egui::FontId::proportional(16.0),
                Color32::DARK_GRAY,
            );
        }
        // Grid scale labels and the target's state, drawn by egui over the 3D view.
        for v in [-4.0, -2.0, 2.0, 4.0] {
            if let Some(p) = self.camera.project([v, 0.0, 0.0], size) {
                painter.text(
                    rect.min + egui::vec2(p[0] as f32, p[1] as f32),
                    egui::Align2::CENTER_TOP,
                    format!("{v} m"),
                    egui::FontId::proportional(11.0),
                    Color32::DARK_GRAY,
                );
            }
        }
        if let (Some(marker), Some(problem)) = (self.target_screen, &self.session.target.problem) {
            painter.text(
                marker + egui::vec2(14.0, -14.0),
                egui::Align2::LEFT_BOTTOM,
                format!("unreachable: {problem}"),
                egui::FontId::proportional(12.0),
                Color32::RED,
            );
        }
        self.disturbance_overlays(&painter, rect, size);
        self.compare_legend(&painter, rect);
        let hint = "drag: orbit   right-drag: pan   wheel: zoom   drag the marker: move the target (Shift: vertical)   Ctrl+drag the vehicle: push   P: pick   L: place   Space: pause";
        painter.text(
            rect.left_bottom() + egui::vec2(8.0, -8.0),
            egui::Align2::LEFT_BOTTOM,
            hint,
            egui::FontId::proportional(11.0),
            Color32::DARK_GRAY,
        );
    }
}

/// Save text to a path (native) or offer it as a download named after the path (web).
fn save_text(path: &str, text: &str) -> String {
    #[cfg(not(target_arch = "wasm32"))]
    {
        match crate::params::write_atomically(std::path::Path::new(path.trim()), text.as_bytes()) {
            Ok(()) => format!("wrote {}", path.trim()),
            Err(e) => format!("{}: {e}", path.trim()),
        }
    }
    #[cfg(target_arch = "wasm32")]
    {
        match crate::web::download(path.trim(), text) {
            Ok(()) => format!("downloaded {}", path.trim()),
            Err(e) => format!("download failed: {e}"),
        }
    }
}

/// A grid of labelled gain fields (each published as `gain/{id}/{name}`); returns the one
/// the user edited this frame.
fn gain_grid<'a>(
    ui: &mut egui::Ui,
    id: &str,
    names: &[&'a str],
    widgets: &mut std::collections::BTreeMap<String, egui::Rect>,
    value: impl Fn(&str) -> f64,
) -> Option<(&'a str, f64)> {
    let mut edited = None;
    egui::Grid::new(format!("{id} gains"))
        .num_columns(2)
        .show(ui, |ui| {
            for &name in names {
                let mut v = value(name);
                let label = ui.label(name);
                let speed = v.abs().max(1e-3) * 0.01;
                let field = ui
                    .add(egui::DragValue::new(&mut v).speed(speed).range(0.0..=1e6))
                    .labelled_by(label.id);
                widgets.insert(format!("gain/{id}/{name}"), field.rect);
                if field.changed() {
                    edited = Some((name, v));
                }
                ui.end_row();
            }
        });
    edited
}

/// The FMRLC rule base as an 11 x 11 heat map (blue negative, red positive, scaled by g_u).
fn heat_map(ui: &mut egui::Ui, rules: &[[f64; FUZZY_SETS]; FUZZY_SETS], g_u: f64) {
    let cell = 18.0;
    let (rect, _) = ui.allocate_exact_size(
        egui::vec2(cell * FUZZY_SETS as f32, cell * FUZZY_SETS as f32),
        egui::Sense::hover(),
    );
    let painter = ui.painter_at(rect);
    for (a, row) in rules.iter().enumerate() {
        for (b, v) in row.iter().enumerate() {
            let x = (v / g_u.max(1e-12)).clamp(-1.0, 1.0) as f32;
            let color = if x >= 0.0 {
                Color32::from_rgb(255, (255.0 * (1.0 - x)) as u8, (255.0 * (1.0 - x)) as u8)
            } else {
                Color32::from_rgb((255.0 * (1.0 + x)) as u8, (255.0 * (1.0 + x)) as u8, 255)
            };
            let min = rect.min + egui::vec2(b as f32 * cell, a as f32 * cell);
            painter.rect_filled(
                egui::Rect::from_min_size(min, egui::vec2(cell - 1.0, cell - 1.0)),
                0.0,
                color,
            );
        }
    }
}

impl QmsApp {
    /// One frame with panics caught: a panic replaces the UI by a readable message and a
    /// button that starts a fresh session, instead of a dead window.
    pub fn guarded_frame(&mut self, ui: &mut egui::Ui) {
        if let Some(msg) = self.crash.clone() {
            egui::CentralPanel::default().show(ui, |ui| {
                ui.heading(RichText::new("QMS stopped with an internal error").color(Color32::RED));
                ui.label("Please report it with the message below.");
                ui.code(&msg);
                if ui.button("start a fresh session").clicked() {
                    self.session = Session::new(self.session.scenario.clone());
                    self.crash = None;
                }
            });
            return;
        }
        self.guarded_frame_with(ui, |_| {});
    }

    /// [`QmsApp::guarded_frame`] with an extra step run inside the guard before the frame
    /// (tests inject a defect through it).
    pub fn guarded_frame_with(&mut self, ui: &mut egui::Ui, before: impl FnOnce(&mut QmsApp)) {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            before(self);
            self.frame(ui)
        }));
        if let Err(payload) = result {
            let msg = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                .unwrap_or_else(|| "unknown panic".to_owned());
            self.crash = Some(msg);
            ui.ctx().request_repaint();
        }
    }
}

impl eframe::App for QmsApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.frame_cpu_s = frame.info().cpu_usage.unwrap_or(0.0);
        // The mean over the frames after the first 30 (start-up: fonts, pipelines).
        if self.frames > 30 && self.frame_cpu_s > 0.0 {
            self.frame_cpu_sum_s += f64::from(self.frame_cpu_s);
            self.frame_cpu_frames += 1;
        }
        self.guarded_frame(ui);
        #[cfg(not(target_arch = "wasm32"))]
        self.poll_capture(ui.ctx());
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
