//! Files: scenario files opened, loaded and saved (native paths, a file dialog, the
//! browser's picker and downloads), and the recorded run exported as CSV.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::*;

/// The file paths typed or chosen in the panels.
#[derive(Debug)]
pub(super) struct Paths {
    /// The scenario to load or save.
    pub(super) scenario: String,
    /// Where the run's CSV goes.
    pub(super) export: String,
    /// Where recordings are saved.
    pub(super) recording: String,
}

impl Default for Paths {
    fn default() -> Self {
        Self {
            scenario: "assets/scenarios/paper.toml".into(),
            export: "qms-run.csv".into(),
            recording: "qms-run.qms.json".into(),
        }
    }
}

/// What a cancelled (or unavailable) native file dialog leaves in the status line.
pub(super) const NO_DIALOG: &str =
    "no file chosen (without a desktop file dialog, type a path and use load/save/export)";

/// A path chosen in a save dialog (natively), or the typed one in the browser (where saving
/// downloads a file of that name).
pub(super) fn dialog_save_path(current: &str, kind: &str, ext: &str) -> Option<String> {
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

/// Save text to a path (native) or offer it as a download named after the path (web).
pub(super) fn save_text(path: &str, text: &str) -> String {
    #[cfg(not(target_arch = "wasm32"))]
    {
        match crate::output::write_atomically(std::path::Path::new(path.trim()), text.as_bytes()) {
            Ok(()) => format!("wrote {}", path.trim()),
            Err(e) => format!("{}: {e}", path.trim()),
        }
    }
    #[cfg(target_arch = "wasm32")]
    {
        match super::browser::download(path.trim(), text) {
            Ok(()) => format!("downloaded {}", path.trim()),
            Err(e) => format!("download failed: {e}"),
        }
    }
}

impl QmsApp {
    /// "Save as": choose a path in a dialog, then save the scenario (or export the CSV).
    pub(super) fn save_as(&mut self, csv: bool) {
        let (current, kind, ext) = if csv {
            (&self.paths.export, "CSV", "csv")
        } else {
            (&self.paths.scenario, "QMS scenario", "toml")
        };
        match dialog_save_path(current, kind, ext) {
            None => self.session.message = NO_DIALOG.into(),
            Some(p) if csv => {
                self.paths.export = p;
                self.export_csv();
            }
            Some(p) => {
                self.paths.scenario = p;
                self.save_scenario();
            }
        }
    }

    pub(super) fn load_scenario(&mut self) {
        let path = std::path::PathBuf::from(self.paths.scenario.trim());
        let loaded = crate::input::read_text(&path).map(|text| (path.display().to_string(), text));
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
                let kind = self.session.focused().kind;
                self.session = Session::new(sc);
                self.session.switch_controller(kind);
                self.session.message = format!("loaded {name}");
            }
            Err(e) => self.session.message = e.to_string(),
        }
    }

    /// Choose a scenario file: the desktop's file dialog natively, the browser's file picker
    /// on the web (the file arrives on a later frame).
    pub(super) fn open_scenario_dialog(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            match rfd::FileDialog::new()
                .add_filter("QMS scenario", &["toml"])
                .set_directory("assets/scenarios")
                .pick_file()
            {
                Some(path) => {
                    self.paths.scenario = path.display().to_string();
                    self.load_scenario();
                }
                None => self.session.message = NO_DIALOG.into(),
            }
        }
        #[cfg(target_arch = "wasm32")]
        self.browser_pick("QMS scenario", "toml");
    }

    /// The browser's file picker for `kind` files (`ext`): the file's name and text arrive in
    /// the upload inbox on a later frame (a `.json` one opens as a recording, else as a
    /// scenario).
    #[cfg(target_arch = "wasm32")]
    pub(super) fn browser_pick(&self, kind: &'static str, ext: &'static str) {
        browser_pick_into(self.upload.clone(), kind, ext);
    }

    pub(super) fn save_scenario(&mut self) {
        let mut file = self.session.scenario.file.clone();
        // The gains in use become the file's overrides.
        file.se3 = self.session.focused().sim.controller.se3;
        file.pid = self.session.focused().sim.controller.pid;
        for (c, name) in CHANNELS.iter().enumerate() {
            let g = self.session.focused().sim.controller.ric.gains[c];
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
            let f = self.session.focused().sim.controller.fmrlc.gains[c];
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
        file.controller = self.session.focused().kind.name().to_owned();
        let text = match toml::to_string(&file) {
            Ok(t) => t,
            Err(e) => {
                self.session.message = format!("cannot write the scenario: {e}");
                return;
            }
        };
        self.session.message = save_text(&self.paths.scenario, &text);
    }

    pub(super) fn export_csv(&mut self) {
        let csv = crate::run::samples_to_csv(&self.session.focused().history.samples);
        self.session.message = save_text(&self.paths.export, &csv);
    }
}

/// The browser's file picker for `kind` files (`ext`), the file's name and text put in
/// `inbox` on a later frame.
#[cfg(target_arch = "wasm32")]
pub(super) fn browser_pick_into(inbox: super::Inbox, kind: &'static str, ext: &'static str) {
    wasm_bindgen_futures::spawn_local(async move {
        if let Some(file) = rfd::AsyncFileDialog::new()
            .add_filter(kind, &[ext])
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
