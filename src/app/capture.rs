//! `qms --screenshot FILE.png --frames N` (native): after N frames, pause the simulation, take
//! a screenshot of the window as eframe presented it, write it as PNG and the app's state
//! (the same JSON as the browser's `window.qms.state()`) beside it as `FILE.json`, and close
//! the window. The desktop end-to-end test reads both.

use super::QmsApp;
use eframe::egui;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

/// The outcome the command line reports once the window has closed.
pub type CaptureResult = Arc<Mutex<Option<Result<String, String>>>>;

/// A pending screenshot.
#[derive(Debug)]
pub struct Capture {
    path: PathBuf,
    after_frames: u64,
    requested: bool,
    image: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    /// Set when the screenshot was written (Ok: what was written) or failed.
    pub result: CaptureResult,
}

impl Capture {
    /// Screenshot to `path` after `after_frames` frames (at least 1).
    pub fn new(path: PathBuf, after_frames: u64) -> Self {
        Self {
            path,
            after_frames: after_frames.max(1),
            requested: false,
            image: Default::default(),
            result: Default::default(),
        }
    }

    fn write(&self, image: &egui::ColorImage, state: &serde_json::Value) -> Result<String, String> {
        let [w, h] = image.size;
        let rgba: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
        let buf = image::RgbaImage::from_raw(w as u32, h as u32, rgba)
            .ok_or_else(|| format!("screenshot of {w} x {h} pixels has the wrong length"))?;
        let mut png = Vec::new();
        buf.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .map_err(|e| format!("encoding the screenshot as PNG: {e}"))?;
        let write = |path: &std::path::Path, bytes: &[u8]| {
            crate::output::write_atomically(path, bytes)
                .map_err(|e| format!("{}: {e}", path.display()))
        };
        write(&self.path, &png)?;
        let json_path = self.path.with_extension("json");
        let text = serde_json::to_string_pretty(state).map_err(|e| e.to_string())?;
        write(&json_path, text.as_bytes())?;
        Ok(format!(
            "wrote {} ({w} x {h} pixels) and {}",
            self.path.display(),
            json_path.display()
        ))
    }
}

impl QmsApp {
    /// Drive a pending [`Capture`] once per frame, after the frame was built.
    pub(super) fn poll_capture(&mut self, ctx: &egui::Context) {
        let Some(capture) = &mut self.capture else {
            return;
        };
        // Keep frames coming until the picture is taken, whether or not the simulation runs.
        ctx.request_repaint();
        if !capture.requested && self.frames >= capture.after_frames {
            // Frozen from here on, so the state written matches the picture.
            self.session.playing = false;
            capture.requested = true;
            let slot = capture.image.clone();
            ctx.request_screenshot(move |image| {
                *slot.lock().unwrap_or_else(|e| e.into_inner()) = Some(image);
            });
            return;
        }
        let image = capture
            .image
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .take();
        if let Some(image) = image {
            let state = self.state_json();
            let Some(capture) = &self.capture else {
                return;
            };
            let outcome = capture.write(&image, &state);
            *capture.result.lock().unwrap_or_else(|e| e.into_inner()) = Some(outcome);
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }
}
