//! Sharing a run: "copy link" (the core's recording of the live run, at the instant shown,
//! with the camera, as a `#run=` link), opening a link (the browser's address at start-up,
//! `qms --link` natively), recordings saved and opened as files, and the recorded run
//! exported as CSV (the bytes `qms run --link` writes).

use super::*;
use crate::timeline::link;
use crate::timeline::recording::{Recording, View};

/// The share row's own state: the last link made, and the notice of a link refused.
#[derive(Debug, Default)]
pub struct ShareState {
    /// The last share link made.
    pub last_link: Option<String>,
    /// A notice over the view (a link or recording refused), until dismissed.
    pub notice: Option<String>,
}

/// What a button of the share row asks the app for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShareAction {
    /// Copy a link to the run at the instant shown.
    CopyLink,
    /// Save the run as a recording file.
    SaveRecording,
    /// Open a recording file.
    OpenRecording,
    /// Export the recorded run as CSV.
    ExportRun,
}

/// The share row's buttons (copy link, save and open a recording, export the run); the
/// action asked for.
pub(super) fn share_buttons(ui: &mut egui::Ui, widgets: &mut Widgets) -> Option<ShareAction> {
    let mut action = None;
    let copy = ui
        .button("copy link")
        .on_hover_text("a link that reproduces this run and opens at the shown instant (scenario, inputs, gains, disturbances, camera)");
    widgets.insert("share/copy_link".into(), copy.rect);
    if copy.clicked() {
        action = Some(ShareAction::CopyLink);
    }
    let save = ui
        .button("save recording")
        .on_hover_text("the run as a file (*.qms.json) to open again later");
    widgets.insert("share/save_recording".into(), save.rect);
    if save.clicked() {
        action = Some(ShareAction::SaveRecording);
    }
    let open = ui.button("open recording");
    widgets.insert("share/open_recording".into(), open.rect);
    if open.clicked() {
        action = Some(ShareAction::OpenRecording);
    }
    let export = ui.button("export the run (CSV)").on_hover_text(
        "every sample from the start to the shown instant (what `qms run --link` writes)",
    );
    widgets.insert("share/export_run".into(), export.rect);
    if export.clicked() {
        action = Some(ShareAction::ExportRun);
    }
    action
}

/// The last link copied, to select and copy again.
pub(super) fn last_link_field(ui: &mut egui::Ui, share: &ShareState) {
    if let Some(url) = &share.last_link {
        let mut shown = url.clone();
        ui.add(
            egui::TextEdit::singleline(&mut shown)
                .desired_width(220.0)
                .hint_text("link"),
        )
        .on_hover_text("the last link copied (select it to copy it again)");
    }
}

/// The notice (a link refused), until dismissed; whether it was dismissed.
pub(super) fn notice_window(
    ctx: &egui::Context,
    share: &ShareState,
    widgets: &mut Widgets,
) -> bool {
    let Some(text) = &share.notice else {
        return false;
    };
    let mut dismissed = false;
    egui::Window::new("Link not opened")
        .collapsible(false)
        .anchor(egui::Align2::CENTER_TOP, egui::vec2(0.0, 40.0))
        .show(ctx, |ui| {
            ui.label(RichText::new(text).color(Color32::from_rgb(180, 30, 30)));
            let ok = ui.button("dismiss");
            widgets.insert("notice/dismiss".into(), ok.rect);
            dismissed = ok.clicked();
        });
    dismissed
}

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
        self.share.notice = Some(format!(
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

    /// The share row: its buttons (what they ask for done at once), the pictures' and the
    /// last link.
    pub(super) fn share_row(&mut self, ui: &mut egui::Ui) {
        // Carried out before the rest of the row is drawn, so a link copied shows in the
        // same frame, as when the buttons acted on the app directly.
        if let Some(action) = share_buttons(ui, &mut self.widgets) {
            self.share_action(ui.ctx(), action);
        }
        ui.separator();
        self.pictures
            .buttons(ui, &mut self.session, &mut self.widgets);
        last_link_field(ui, &self.share);
    }

    /// Carry out what the share row's buttons asked for.
    pub(super) fn share_action(&mut self, ctx: &egui::Context, action: ShareAction) {
        match action {
            ShareAction::CopyLink => {
                let url = self.share_link();
                ctx.copy_text(url.clone());
                self.session.message = format!("link copied ({} characters)", url.len());
                self.share.last_link = Some(url);
            }
            ShareAction::SaveRecording => {
                match files::dialog_save_path(&self.paths.recording, "QMS recording", "json") {
                    Some(p) => {
                        self.paths.recording = p;
                        let text = self.recording().to_json();
                        self.session.message = files::save_text(&self.paths.recording, &text);
                    }
                    None => self.session.message = files::NO_DIALOG.into(),
                }
            }
            ShareAction::OpenRecording => self.open_recording_dialog(),
            ShareAction::ExportRun => match self.recording().run_csv() {
                Ok(csv) => self.session.message = files::save_text("link.csv", &csv),
                Err(e) => self.session.message = e.to_string(),
            },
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
