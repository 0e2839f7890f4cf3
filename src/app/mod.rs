//! The interactive app (eframe, native and web): a view and a pair of hands on an
//! [`Session`](crate::interactive::Session). It holds no physics: every action goes through
//! the session's API, and the 3D view draws a snapshot of its state.
// Drawing only (camera, meshes, zoom): the platform's trigonometry is fine here; the
// simulation core computes through `crate::math` (clippy.toml).
#![allow(clippy::disallowed_methods)]

#[cfg(target_arch = "wasm32")]
mod browser;
#[cfg(not(target_arch = "wasm32"))]
pub mod capture;
mod compare;
mod controller_panel;
mod controls;
mod decimate;
mod disturbances_panel;
mod files;
pub mod fonts;
mod format;
pub mod guide;
mod hook;
pub mod identification_panel;
pub mod layout;
mod opening;
pub mod picture;
mod plots;
pub mod push;
pub mod render;
pub use crate::render::{camera, scene};
pub mod robustness;
mod scoreboard;
pub mod settings;
pub mod share;
mod status;
pub mod timeline_bar;
mod view;

use crate::control::{
    CHANNELS, ControllerKind, FUZZY_SETS, FmrlcGains, FuzzyState, PidGains, RicGains, RicState,
    Se3Gains,
};
use crate::interactive::Session;
use crate::plant::SimStatus;
use crate::scenario::Scenario;
use camera::OrbitCamera;
use eframe::egui::{self, Color32, RichText};
use eframe::egui_wgpu;
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, VLine};
use scene::{Visuals, build_scene};

/// The app.
#[derive(Debug)]
pub struct QmsApp {
    /// The session it shows.
    pub session: Session,
    /// The 3D view's own state: the camera, what the pointer holds, the framing.
    pub view: view::ViewState,
    /// Where the view drew things last frame (tests, compare mode's click-to-focus, the hook).
    pub drawn: view::Drawn,
    /// The layout for the screen: narrow or wide, the drawer open, touch.
    pub layout: layout::LayoutState,
    /// The Disturbances panel's own state.
    disturbances_panel: disturbances_panel::DisturbancesPanelState,
    /// The live plots' state (the variables shown, paused, their scale).
    plots: plots::PlotsState,
    /// The Controller panel's own state (the channels chosen, the compensation plot's scale).
    controller_panel: controller_panel::ControllerPanelState,
    has_renderer: bool,
    /// What the frames cost and how fast the simulation runs (the status line).
    pub frame_stats: status::FrameStats,
    /// The file paths typed or chosen (scenario, export, recording).
    paths: files::Paths,
    /// Frames drawn so far.
    pub frames: u64,
    /// Rectangles of the widgets end-to-end tests press, by name ("controller/fmrlc",
    /// "gain/ric/kp", "button/pick", ...), from the last frame.
    pub widgets: Widgets,
    /// The GPU backend and adapter the 3D view draws with (none in headless tests).
    pub renderer_info: Option<String>,
    /// Physical pixels per egui point, last frame.
    pub pixels_per_point: f32,
    /// A pending screenshot of the window (the `--screenshot` flag).
    #[cfg(not(target_arch = "wasm32"))]
    pub capture: Option<capture::Capture>,
    /// A panic caught in a frame: shown instead of the UI, with a way back.
    pub crash: Option<String>,
    /// The Robustness window and its background sweep.
    pub robustness: robustness::RobustnessPanel,
    /// The live run's timeline (snapshots; the journal is the session's).
    pub timeline: crate::timeline::Timeline,
    /// The live run set aside while a recorded instant is shown.
    pub review: Option<timeline_bar::Review>,
    /// A recorded run being opened (replayed over the frames), if any.
    opening: Option<opening::Opening>,
    /// The share row's state: the last link made, the notice of a refused one.
    pub share: share::ShareState,
    /// Pictures and video.
    pub pictures: picture::Pictures,
    /// The first-run guide (the help): open or not, and what the app remembers of it.
    pub guide: guide::GuideState,
    /// The Identification window (the virtual test stand, fits, apply to the mixer).
    pub identification: identification_panel::IdentificationPanel,
    /// A scenario file picked in the browser, waiting for the next frame.
    #[cfg(target_arch = "wasm32")]
    upload: Inbox,
    /// A share link pasted into the open page's address (the web entry's `hashchange`),
    /// waiting for the next frame.
    #[cfg(target_arch = "wasm32")]
    pub pasted_links: LinkInbox,
}

/// The rectangles of the widgets the end-to-end tests press, by name, from the last frame.
pub type Widgets = std::collections::BTreeMap<String, egui::Rect>;

/// A file picked in the browser (its name and text), waiting for the next frame.
#[cfg(target_arch = "wasm32")]
type Inbox = std::rc::Rc<std::cell::RefCell<Option<(String, String)>>>;

/// Where the web entry leaves a share link pasted into the page's address for the app.
/// A link too long to read is refused there by its length (the text never copied into the
/// wasm memory).
#[cfg(target_arch = "wasm32")]
pub type LinkInbox =
    std::rc::Rc<std::cell::RefCell<Option<Result<String, crate::timeline::link::LinkError>>>>;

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

impl QmsApp {
    /// The app on eframe, with the renderer's GPU resources built once.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        fonts::install(&cc.egui_ctx);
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
        app.guide = guide::GuideState::from_store(settings::Store::default_location());
        app
    }

    /// The app on a session, with or without a GPU renderer (headless tests have none).
    pub fn with_session(mut session: Session, has_renderer: bool) -> Self {
        session.clock = Some(clock_ns);
        let timeline = crate::timeline::Timeline::new(&session);
        Self {
            session,
            view: Default::default(),
            drawn: Default::default(),
            layout: Default::default(),
            disturbances_panel: Default::default(),
            plots: Default::default(),
            controller_panel: Default::default(),
            has_renderer,
            frame_stats: Default::default(),
            paths: Default::default(),
            frames: 0,
            widgets: Default::default(),
            renderer_info: None,
            pixels_per_point: 1.0,
            #[cfg(not(target_arch = "wasm32"))]
            capture: None,
            crash: None,
            robustness: Default::default(),
            timeline,
            review: None,
            opening: None,
            share: Default::default(),
            pictures: Default::default(),
            guide: Default::default(),
            identification: Default::default(),
            #[cfg(target_arch = "wasm32")]
            upload: Default::default(),
            #[cfg(target_arch = "wasm32")]
            pasted_links: Default::default(),
        }
    }

    /// Advance the simulation by a frame's real time and draw the whole UI.
    pub fn frame(&mut self, ui: &mut egui::Ui) {
        #[cfg(target_arch = "wasm32")]
        {
            let pasted = self.pasted_links.borrow_mut().take();
            match pasted {
                Some(Ok(link))
                    if self
                        .share
                        .last_link
                        .as_deref()
                        .and_then(|l| l.split('#').nth(1))
                        != Some(link.trim_start_matches('#')) =>
                {
                    let _ = self.open_link(&link);
                }
                Some(Err(e)) => self.refuse_link(&e.to_string()),
                _ => {}
            }
            let picked = self.upload.borrow_mut().take();
            if let Some((name, text)) = picked {
                if name.ends_with(".json") {
                    self.open_recording_text(&name, text.as_bytes());
                } else {
                    self.load_scenario_text(&name, &text);
                }
            }
        }
        self.frames += 1;
        self.pixels_per_point = ui.ctx().pixels_per_point();
        self.widgets.clear();
        let dt = f64::from(ui.input(|i| i.unstable_dt)).clamp(0.0, status::MAX_FRAME_ADVANCE_S);
        let t0 = self.session.focused().state.plant.time_s;
        self.opening_frame(ui.ctx());
        let steps = if self.reviewing() || self.opening.is_some() {
            0
        } else {
            self.session.advance(dt)
        };
        self.timeline_frame(dt);
        // Measured on the wall clock: what was presented and what it flew.
        let added_s = (self.session.focused().state.plant.time_s - t0).max(0.0);
        self.frame_stats.record(clock_ns() * 1e-9, added_s);
        let sim_dt = steps as f64 * self.session.focused().sim.plant_dt_s;
        for (p, w) in self
            .view
            .visuals
            .rotor_phase_rad
            .iter_mut()
            .zip(self.session.focused().state.plant.rotor_speeds_rad_s)
        {
            // The blades turn at a fraction of their speed, so they read as turning on screen.
            *p = (*p + w * sim_dt * 0.05) % std::f64::consts::TAU;
        }
        self.keys(ui);
        self.panels(ui);
        self.robustness.window(
            &ui.ctx().clone(),
            &mut self.session,
            &mut self.widgets,
            self.disturbances_panel.wind_heading_deg,
            self.frame_stats.interval_s,
        );
        self.identification.window(
            ui.ctx(),
            dt,
            &mut identification_panel::Cx {
                session: &mut self.session,
                widgets: &mut self.widgets,
                narrow: self.layout.narrow,
                reviewing: self.review.is_some(),
            },
        );
        if let Some(opening) = &self.opening
            && opening::opening_window(ui.ctx(), opening, &mut self.widgets)
        {
            self.session.message = format!("opening {} cancelled", opening.what);
            self.opening = None;
        }
        if share::notice_window(ui.ctx(), &self.share, &mut self.widgets) {
            self.share.notice = None;
        }
        match guide::guide_window(ui.ctx(), &self.guide, &mut self.widgets) {
            Some(guide::GuideAction::RunPaper) => self.run_paper_scenario(),
            Some(guide::GuideAction::TryFmrlc) => {
                self.session.switch_controller(ControllerKind::Fmrlc)
            }
            Some(guide::GuideAction::Dismiss) => self.dismiss_guide(),
            None => {}
        }
        self.pictures.poll(
            ui.ctx(),
            &mut self.session,
            self.drawn.view_rect,
            self.pixels_per_point,
        );
        if self.session.playing && self.session.focused().state.plant.status.is_running() {
            ui.ctx().request_repaint();
        }
    }

    /// Close the guide and remember it (it is not shown at the next start).
    pub fn dismiss_guide(&mut self) {
        if let Err(e) = self.guide.dismiss() {
            self.session.message = format!("the guide will show again: {e}");
        }
    }

    fn keys(&mut self, ui: &mut egui::Ui) {
        // Esc closes the guide or the drawer, F1 opens the help, wherever the focus is.
        let (f1, escape) = ui.input(|i| {
            (
                i.key_pressed(egui::Key::F1),
                i.key_pressed(egui::Key::Escape),
            )
        });
        if f1 {
            self.guide.open = true;
        }
        if escape {
            if self.guide.open {
                self.dismiss_guide();
            } else {
                self.layout.drawer = None;
            }
        }
        if ui.ctx().memory(|m| m.focused().is_some()) {
            return;
        }
        let (help, frame) = ui.input(|i| {
            (
                i.key_pressed(egui::Key::Questionmark),
                i.key_pressed(egui::Key::F),
            )
        });
        if help {
            self.guide.open = true;
        }
        if frame {
            self.view.frame_pending = true;
        }
        if self.reviewing() {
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
        self.frame_stats.cpu_s = frame.info().cpu_usage.unwrap_or(0.0);
        // The mean over the frames after the first 30 (start-up: fonts, pipelines).
        if self.frames > 30 && self.frame_stats.cpu_s > 0.0 {
            self.frame_stats.cpu_sum_s += f64::from(self.frame_stats.cpu_s);
            self.frame_stats.cpu_frames += 1;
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
