//! The built-in vehicles (`assets/vehicles/`, compiled in) and loading a vehicle by name or
//! from a file: a `.urdf` (rotors from its RotorS plugins) or a QMS vehicle file (`.toml`,
//! naming its URDF).

use super::Vehicle;
use super::build::{Origin, build};
use super::file::VehicleFile;
use super::urdf;
use crate::input::InputError;
use std::path::Path;

/// A built-in vehicle: its name, a sentence, its vehicle file and URDF (file name and text).
#[derive(Clone, Copy, Debug)]
pub struct Builtin {
    /// The name `--vehicle` takes.
    pub name: &'static str,
    /// What it is.
    pub summary: &'static str,
    /// Its vehicle file's text.
    pub toml: &'static str,
    /// Its URDF's file name and text.
    pub urdf: (&'static str, &'static str),
}

/// Every built-in vehicle, the paper's first (the default).
pub const BUILTINS: &[Builtin] = &[
    Builtin {
        name: "paper",
        summary: "the paper's quadrotor with its 2-link arm (Khalifa and Fanni, Table 1)",
        toml: include_str!("../../assets/vehicles/paper.toml"),
        urdf: (
            "paper.urdf",
            include_str!("../../assets/vehicles/paper.urdf"),
        ),
    },
    Builtin {
        name: "hexa-arm3",
        summary: "a hexarotor with a 3-joint arm (yaw, a prismatic reach, a wrist)",
        toml: include_str!("../../assets/vehicles/hexa-arm3.toml"),
        urdf: (
            "hexa-arm3.urdf",
            include_str!("../../assets/vehicles/hexa-arm3.urdf"),
        ),
    },
    Builtin {
        name: "x8-arm6",
        summary: "a coaxial X8 octocopter with a 6-joint arm",
        toml: include_str!("../../assets/vehicles/x8-arm6.toml"),
        urdf: (
            "x8-arm6.urdf",
            include_str!("../../assets/vehicles/x8-arm6.urdf"),
        ),
    },
    Builtin {
        name: "hexa-tilted",
        summary: "a hexarotor with rotors tilted 20 degrees (fully actuated) and a 2-joint arm",
        toml: include_str!("../../assets/vehicles/hexa-tilted.toml"),
        urdf: (
            "hexa-tilted.urdf",
            include_str!("../../assets/vehicles/hexa-tilted.urdf"),
        ),
    },
    Builtin {
        name: "quad-small",
        summary: "a small quadrotor with no arm (RotorS' AscTec Hummingbird)",
        toml: include_str!("../../assets/vehicles/quad-small.toml"),
        urdf: (
            "quad-small.urdf",
            include_str!("../../assets/vehicles/quad-small.urdf"),
        ),
    },
];

/// The built-ins' names, in [`BUILTINS`]' order (without their texts: what a check by name
/// needs).
pub const BUILTIN_NAMES: [&str; 5] = ["paper", "hexa-arm3", "x8-arm6", "hexa-tilted", "quad-small"];

/// The built-in of that name.
pub fn builtin(name: &str) -> Option<&'static Builtin> {
    BUILTINS.iter().find(|b| b.name == name)
}

impl Builtin {
    /// Its vehicle, built.
    pub fn load(&self) -> Result<Vehicle, InputError> {
        let file = VehicleFile::parse(self.toml, Some(Path::new(self.name)))?;
        let robot = urdf::parse(self.urdf.1, Some(Path::new(self.urdf.0)))?;
        build(
            &robot,
            Some((&file, self.toml)),
            Origin {
                urdf_file: Some(Path::new(self.urdf.0)),
                vehicle_file: Some(Path::new(self.name)),
                folder: None,
            },
        )
    }
}

/// The names of the built-ins, for messages.
pub fn builtin_names() -> String {
    BUILTINS
        .iter()
        .map(|b| b.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A vehicle from a built-in's name or a file (`.urdf`, or a vehicle file `.toml`).
pub fn load(name_or_path: &str) -> Result<Vehicle, InputError> {
    if let Some(b) = builtin(name_or_path) {
        return b.load();
    }
    let path = Path::new(name_or_path);
    if !path.exists() {
        return Err(InputError::from(format!(
            "`{name_or_path}` is neither a built-in vehicle ({}) nor a file",
            builtin_names()
        )));
    }
    load_file(path)
}

/// A vehicle from a file: a URDF (`.urdf`, `.xml`) or a vehicle file (`.toml`).
pub fn load_file(path: &Path) -> Result<Vehicle, InputError> {
    let folder = path.parent().unwrap_or(Path::new("."));
    let size = std::fs::metadata(path)
        .map_err(|e| InputError {
            file: Some(path.to_path_buf()),
            line: None,
            field: None,
            message: format!("cannot read the file: {e}"),
        })?
        .len();
    if size > urdf::MAX_BYTES as u64 {
        return Err(InputError {
            file: Some(path.to_path_buf()),
            line: None,
            field: None,
            message: format!(
                "the file is {size} bytes; QMS reads vehicle files of at most {} MiB (meshes belong in their own files)",
                urdf::MAX_BYTES >> 20
            ),
        });
    }
    let text = crate::input::read_text(path)?;
    let is_toml = path.extension().is_some_and(|e| e == "toml");
    if is_toml && !text.lines().any(|l| l.trim_start().starts_with("urdf")) {
        // A parameter file (assets/params.toml's fields): the paper's vehicle with its numbers.
        let params = crate::params::Params::from_toml_str(&text, Some(path))?;
        return Ok(super::paper::from_params(&params));
    }
    if is_toml {
        let file = VehicleFile::parse(&text, Some(path))?;
        let urdf_path = folder.join(&file.urdf);
        let urdf_text = crate::input::read_text(&urdf_path).map_err(|mut e| {
            e.message = format!("{} (named by {}'s `urdf`)", e.message, path.display());
            e
        })?;
        let robot = urdf::parse(&urdf_text, Some(&urdf_path))?;
        let urdf_folder = urdf_path.parent().unwrap_or(Path::new("."));
        build(
            &robot,
            Some((&file, &text)),
            Origin {
                urdf_file: Some(&urdf_path),
                vehicle_file: Some(path),
                folder: Some(urdf_folder),
            },
        )
    } else {
        let robot = urdf::parse(&text, Some(path))?;
        build(
            &robot,
            None,
            Origin {
                urdf_file: Some(path),
                vehicle_file: None,
                folder: Some(folder),
            },
        )
    }
}

/// A vehicle from a URDF's text (rotors from its RotorS plugins); `folder` resolves and checks
/// its meshes (`None`: not checked).
pub fn from_urdf_text(text: &str, folder: Option<&Path>) -> Result<Vehicle, InputError> {
    let robot = urdf::parse(text, None)?;
    build(
        &robot,
        None,
        Origin {
            urdf_file: None,
            vehicle_file: None,
            folder,
        },
    )
}
