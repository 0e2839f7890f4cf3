//! Sharing a run: "copy link" (the core's recording of the live run, at the instant shown,
//! with the camera, as a `#run=` link), opening a link (the browser's address at start-up,
//! `qms --link` natively), recordings saved and opened as files, and the recorded run
//! exported as CSV (the bytes `qms run --link` writes).

use super::*;
use crate::timeline::link;
use crate::timeline::recording::{Recording, View};

impl QmsApp {
    /// The camera as a recording's view.
    fn recorded_view(&self) -> View {
        View {
            target_m: self.view.camera.target,
            yaw_rad: self.view.camera.yaw_rad,
            pitch_rad: self.view.camera.pitch_rad,
            distance_m: self.view.camera.distance_m,
            follow: self.view.follow,
        }
    }

    /// The recording of the live run, to be shown at the instant shown now.
    pub fn recording(&self) -> Recording {
        Recording::of(
            self.live(),
            self.session.steps(),
            Some(self.recorded_view()),
        )
    }

    /// The share link of [`QmsApp::recording`]: the page's own address in the browser,
    /// `scripts/serve.sh`'s natively.
    pub fn share_link(&self) -> String {
        #[cfg(target_arch = "wasm32")]
        let base = web_sys::window()
            .and_then(|w| w.location().href().ok())
            .unwrap_or_else(|| link::DEFAULT_BASE_URL.to_owned());
        #[cfg(not(target_arch = "wasm32"))]
        let base = link::DEFAULT_BASE_URL.to_owned();
        link::link(&base, &self.recording())
    }

    /// Open a share link: checked now, then replayed over the next frames
    /// ([`QmsApp::opening`]) and its instant shown; a refused link leaves the session as it is
    /// and the notice says why.
    pub fn open_link(&mut self, text: &str) -> Result<(), String> {
        let result = link::decode(text)
            .map_err(|e| e.to_string())
            .and_then(|r| self.open_recording(&r, "a link's run"));
        if let Err(e) = &result {
            self.refuse_link(e);
        }
        result
    }

    /// A link refused (`why`): the notice says so, the session stays as it is.
    pub fn refuse_link(&mut self, why: &str) {
        self.notice = Some(format!(
            "This link was not opened: {why}. The default scenario is shown."
        ));
        self.session.message = format!("link refused: {why}");
    }

    /// Open a recording file's text (named `name` in errors).
    pub fn open_recording_text(&mut self, name: &str, bytes: &[u8]) {
        let result = Recording::from_json(bytes)
            .map_err(|e| e.to_string())
            .and_then(|r| self.open_recording(&r, &format!("the recording {name}")));
        if let Err(e) = result {
            self.session.message = format!("{name}: {e}");
        }
    }

    /// The buttons of the timeline's second row.
    pub(super) fn share_buttons(&mut self, ui: &mut egui::Ui) {
        let copy = ui
            .button("copy link")
            .on_hover_text("a link that reproduces this run and opens at the shown instant (scenario, inputs, gains, disturbances, camera)");
        self.widgets.insert("share/copy_link".into(), copy.rect);
        if copy.clicked() {
            let url = self.share_link();
            ui.ctx().copy_text(url.clone());
            self.session.message = format!("link copied ({} characters)", url.len());
            self.last_link = Some(url);
        }
        let save = ui
            .button("save recording")
            .on_hover_text("the run as a file (*.qms.json) to open again later");
        self.widgets
            .insert("share/save_recording".into(), save.rect);
        if save.clicked() {
            match files::dialog_save_path(&self.paths.recording, "QMS recording", "json") {
                Some(p) => {
                    self.paths.recording = p;
                    let text = self.recording().to_json();
                    self.session.message = files::save_text(&self.paths.recording, &text);
                }
                None => self.session.message = files::NO_DIALOG.into(),
            }
        }
        let open = ui.button("open recording");
        self.widgets
            .insert("share/open_recording".into(), open.rect);
        if open.clicked() {
            self.open_recording_dialog();
        }
        let export = ui.button("export the run (CSV)").on_hover_text(
            "every sample from the start to the shown instant (what `qms run --link` writes)",
        );
        self.widgets.insert("share/export_run".into(), export.rect);
        if export.clicked() {
            match self.recording().run_csv() {
                Ok(csv) => self.session.message = files::save_text("link.csv", &csv),
                Err(e) => self.session.message = e.to_string(),
            }
        }
        ui.separator();
        self.picture_buttons(ui);
        if let Some(url) = &self.last_link {
            let mut shown = url.clone();
            ui.add(
                egui::TextEdit::singleline(&mut shown)
                    .desired_width(220.0)
                    .hint_text("link"),
            )
            .on_hover_text("the last link copied (select it to copy it again)");
        }
    }

    fn open_recording_dialog(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            match rfd::FileDialog::new()
                .add_filter("QMS recording", &["json"])
                .pick_file()
            {
                Some(path) => {
                    self.paths.recording = path.display().to_string();
                    match std::fs::read(&path) {
                        Ok(bytes) => {
                            self.open_recording_text(&self.paths.recording.clone(), &bytes)
                        }
                        Err(e) => self.session.message = format!("{}: {e}", path.display()),
                    }
                }
                None => self.session.message = files::NO_DIALOG.into(),
            }
        }
        #[cfg(target_arch = "wasm32")]
        self.browser_pick("QMS recording", "json");
    }
}
