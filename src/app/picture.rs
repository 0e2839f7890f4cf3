//! Pictures and video of the 3D view: "save picture" (a PNG of the view, from egui's screenshot
//! of the window cropped to the view: a file natively, a download in the browser), the plots
//! as PNG and SVG natively (the figures `qms run` writes, from the plot window's samples), and
//! video: in the browser the canvas recorded to WebM by the browser's MediaRecorder, natively
//! a numbered PNG sequence at a chosen frame rate of simulated time (the README gives the
//! ffmpeg line that makes a video of it).

use super::*;
use std::sync::{Arc, Mutex};

/// What a screenshot was asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Purpose {
    /// "Save picture".
    Picture,
    /// Frame `n` of a PNG sequence (native).
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    Frame(u64),
}

/// A native PNG sequence being written.
#[derive(Debug)]
#[cfg_attr(target_arch = "wasm32", allow(dead_code))]
struct Sequence {
    dir: std::path::PathBuf,
    fps: f64,
    next: u64,
    next_time_s: f64,
}

/// Screenshots arrived (from egui's callback), with what each was for.
type Inbox = Arc<Mutex<Vec<(Purpose, Arc<egui::ColorImage>)>>>;

/// The pictures' state.
#[derive(Debug, Default)]
pub struct Pictures {
    /// Screenshots arrived, with what they were for.
    arrived: Inbox,
    /// Screenshots asked for and not arrived yet.
    waiting: usize,
    #[cfg(not(target_arch = "wasm32"))]
    sequence: Option<Sequence>,
    /// Frames per simulated second of a native PNG sequence.
    pub fps: f64,
    #[cfg(target_arch = "wasm32")]
    video: Option<super::browser::VideoRecorder>,
    /// What the last picture, frame or video did (for the state hook).
    pub last: Option<String>,
}

/// PNG bytes of an RGBA image (native; the browser encodes its own PNG).
#[cfg(not(target_arch = "wasm32"))]
pub fn png_bytes(image: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, w as u32, h as u32);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder
        .write_header()
        .map_err(|e| format!("PNG header: {e}"))?;
    let rgba: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
    writer
        .write_image_data(&rgba)
        .map_err(|e| format!("PNG data: {e}"))?;
    writer.finish().map_err(|e| format!("PNG: {e}"))?;
    Ok(out)
}

/// Save an image as PNG: a file natively, a download (the browser's own PNG encoder) on the
/// web.
fn save_png(path: &str, image: &egui::ColorImage) -> String {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let bytes = match png_bytes(image) {
            Ok(b) => b,
            Err(e) => return e,
        };
        match crate::output::write_atomically(std::path::Path::new(path), &bytes) {
            Ok(()) => format!("wrote {path} ({} bytes)", bytes.len()),
            Err(e) => format!("{path}: {e}"),
        }
    }
    #[cfg(target_arch = "wasm32")]
    {
        let [w, h] = image.size;
        let rgba: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
        match super::browser::download_png(path, &rgba, w as u32, h as u32) {
            Ok(()) => format!("downloaded {path} ({w} x {h} pixels)"),
            Err(e) => format!("download failed: {e}"),
        }
    }
}

impl Pictures {
    fn request(&mut self, ctx: &egui::Context, purpose: Purpose) {
        let slot = self.arrived.clone();
        self.waiting += 1;
        ctx.request_screenshot(move |image| {
            slot.lock()
                .unwrap_or_else(|e| e.into_inner())
                .push((purpose, image));
        });
        ctx.request_repaint();
    }

    /// The picture and video buttons (what they did said in the session's message).
    pub(super) fn buttons(
        &mut self,
        ui: &mut egui::Ui,
        session: &mut Session,
        widgets: &mut Widgets,
    ) {
        let picture = ui
            .button("save picture")
            .on_hover_text("the 3D view as PNG");
        widgets.insert("picture/save".into(), picture.rect);
        if picture.clicked() {
            self.request(&ui.ctx().clone(), Purpose::Picture);
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let plots = ui.button("save plots").on_hover_text(
                "the plot window's samples as the figures `qms run` writes (PNG and SVG)",
            );
            if plots.clicked() {
                session.message = save_plots(session);
            }
            let recording = self.sequence.is_some();
            let label = if recording {
                "stop frames"
            } else {
                "record frames"
            };
            let frames = ui.button(label).on_hover_text(
                "a numbered PNG sequence of the view, one per 1/fps of simulated time, in qms-frames/ (ffmpeg makes a video of it: see the README)",
            );
            widgets.insert("picture/frames".into(), frames.rect);
            if self.fps <= 0.0 {
                self.fps = 30.0;
            }
            ui.add(
                egui::DragValue::new(&mut self.fps)
                    .range(1.0..=120.0)
                    .suffix(" fps"),
            );
            if frames.clicked() {
                if recording {
                    let s = self.sequence.take();
                    session.message = format!(
                        "wrote {} frames to {}",
                        s.as_ref().map_or(0, |s| s.next),
                        s.as_ref()
                            .map_or(String::new(), |s| s.dir.display().to_string())
                    );
                } else {
                    let dir = std::path::PathBuf::from("qms-frames");
                    match std::fs::create_dir_all(&dir) {
                        Ok(()) => {
                            self.sequence = Some(Sequence {
                                dir,
                                fps: self.fps,
                                next: 0,
                                next_time_s: session.time_s(),
                            });
                            session.message = "recording frames to qms-frames/".into();
                        }
                        Err(e) => session.message = format!("qms-frames: {e}"),
                    }
                }
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            let recording = self.video.as_ref().is_some_and(|v| v.recording());
            let label = if recording {
                "stop video"
            } else {
                "record video"
            };
            let video = ui
                .button(label)
                .on_hover_text("the canvas recorded as WebM (downloaded when stopped)");
            widgets.insert("picture/video".into(), video.rect);
            if video.clicked() {
                if recording {
                    if let Some(v) = &self.video {
                        v.stop();
                    }
                    session.message = "video stopped: downloading qms-video.webm".into();
                } else {
                    match super::browser::VideoRecorder::start(30.0) {
                        Ok(v) => {
                            self.video = Some(v);
                            session.message = "recording video".into();
                        }
                        Err(e) => session.message = format!("video: {e}"),
                    }
                }
            }
        }
    }

    /// Once a frame: ask for a sequence's frames when due, write the screenshots arrived
    /// (cropped to the view's rectangle, in points at `pixels_per_point`).
    pub(super) fn poll(
        &mut self,
        ctx: &egui::Context,
        session: &mut Session,
        view_rect: Option<egui::Rect>,
        pixels_per_point: f32,
    ) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(s) = &mut self.sequence {
            let now = session.time_s();
            if now + 1e-9 >= s.next_time_s && self.waiting == 0 {
                let n = s.next;
                s.next += 1;
                s.next_time_s += 1.0 / s.fps;
                self.request(ctx, Purpose::Frame(n));
            }
        }
        if self.waiting > 0 {
            ctx.request_repaint();
        }
        let arrived: Vec<_> =
            std::mem::take(&mut *self.arrived.lock().unwrap_or_else(|e| e.into_inner()));
        for (purpose, image) in arrived {
            self.waiting = self.waiting.saturating_sub(1);
            let view = match view_rect {
                Some(r) => image.region(&r, Some(pixels_per_point)),
                None => (*image).clone(),
            };
            let said = {
                match purpose {
                    Purpose::Picture => {
                        let name = format!("qms-view-{:.2}s.png", session.time_s());
                        save_png(&name, &view)
                    }
                    Purpose::Frame(n) => {
                        #[cfg(not(target_arch = "wasm32"))]
                        let dir = self.sequence.as_ref().map_or_else(
                            || std::path::PathBuf::from("qms-frames"),
                            |s| s.dir.clone(),
                        );
                        #[cfg(target_arch = "wasm32")]
                        let dir = std::path::PathBuf::from("qms-frames");
                        let path = dir.join(format!("frame-{n:06}.png"));
                        save_png(&path.display().to_string(), &view)
                    }
                }
            };
            if purpose == Purpose::Picture {
                session.message = said.clone();
            }
            self.last = Some(said);
        }
        #[cfg(target_arch = "wasm32")]
        if let Some(v) = &self.video
            && let Some(said) = v.finished()
        {
            self.last = Some(said);
        }
    }
}

/// The plot window's samples as the figures `qms run` writes (native).
#[cfg(not(target_arch = "wasm32"))]
fn save_plots(session: &Session) -> String {
    let samples = &session.focused().history.samples;
    if samples.len() < 2 {
        return "no samples to plot yet".into();
    }
    let name = format!(
        "{} (the plot window, t = {:.1} to {:.1} s)",
        session.scenario.file.name,
        samples.front().map_or(0.0, |s| s.time_s),
        samples.back().map_or(0.0, |s| s.time_s)
    );
    crate::figures::write_sample_figures(
        std::path::Path::new("qms-plots"),
        &name,
        session.focused().kind,
        samples.iter(),
        &session.focused().state.event_log,
        session.focused().sim.disturbances.is_some(),
    )
    .unwrap_or_else(|e| format!("qms-plots: {e}"))
}
