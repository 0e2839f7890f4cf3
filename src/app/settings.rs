//! The app's remembered settings (the first-run guide dismissed): a small TOML file natively
//! (`$XDG_CONFIG_HOME/qms/settings.toml`, else `~/.config/qms/settings.toml`, on Windows
//! `%APPDATA%\qms\settings.toml`), the page's local storage (key `qms.settings`) in the
//! browser. A missing or unreadable store is the defaults, never an error in the user's way.

use serde::{Deserialize, Serialize};

/// What the app remembers between runs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// The first-run guide was dismissed.
    pub guide_dismissed: bool,
}

/// Where the settings live.
#[derive(Clone, Debug, PartialEq)]
pub enum Store {
    /// A file (natively).
    File(std::path::PathBuf),
    /// The page's local storage under this key (the browser).
    LocalStorage(&'static str),
}

impl Store {
    /// The platform's place for them (none natively when no home directory is known).
    pub fn default_location() -> Option<Store> {
        #[cfg(target_arch = "wasm32")]
        {
            Some(Store::LocalStorage("qms.settings"))
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let var = |k: &str| std::env::var_os(k).filter(|v| !v.is_empty());
            let dir = var("XDG_CONFIG_HOME")
                .map(std::path::PathBuf::from)
                .or_else(|| var("APPDATA").map(std::path::PathBuf::from))
                .or_else(|| var("HOME").map(|h| std::path::PathBuf::from(h).join(".config")))?;
            Some(Store::File(dir.join("qms").join("settings.toml")))
        }
    }

    /// The settings kept there (the defaults when there are none or they do not read).
    pub fn load(&self) -> Settings {
        self.read()
            .and_then(|text| toml::from_str(&text).ok())
            .unwrap_or_default()
    }

    /// Keep `settings` there; what went wrong otherwise.
    pub fn save(&self, settings: &Settings) -> Result<(), String> {
        let text = toml::to_string(settings).map_err(|e| e.to_string())?;
        match self {
            Store::File(path) => {
                if let Some(dir) = path.parent() {
                    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
                }
                crate::output::write_atomically(path, text.as_bytes())
                    .map_err(|e| format!("{}: {e}", path.display()))
            }
            Store::LocalStorage(key) => local_storage()
                .ok_or("the page has no local storage")?
                .set_item(key, &text)
                .map_err(|_| "the page's local storage refused the settings".to_owned()),
        }
    }

    fn read(&self) -> Option<String> {
        match self {
            Store::File(path) => std::fs::read_to_string(path).ok(),
            Store::LocalStorage(key) => local_storage()?.get_item(key).ok().flatten(),
        }
    }
}

/// The page's local storage (none natively).
fn local_storage() -> Option<LocalStorage> {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()?.local_storage().ok().flatten()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        None
    }
}

#[cfg(target_arch = "wasm32")]
type LocalStorage = web_sys::Storage;

/// Natively there is no local storage: the type exists so the store's code is one.
#[cfg(not(target_arch = "wasm32"))]
enum LocalStorage {}

#[cfg(not(target_arch = "wasm32"))]
impl LocalStorage {
    fn set_item(&self, _: &str, _: &str) -> Result<(), ()> {
        match *self {}
    }
    fn get_item(&self, _: &str) -> Result<Option<String>, ()> {
        match *self {}
    }
}
