//! Writing output files whole: through a temporary file beside the target and a rename, so a
//! failed or interrupted write never leaves a truncated file under the real name; errors name
//! the file or folder.

use std::path::{Path, PathBuf};

/// Write `bytes` to `path` through a temporary file in the same folder and a rename.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path)
}

/// Write `bytes` as the file `name` in `dir` (whole, through a temporary); its path, or an
/// error naming it.
pub fn write_into(dir: &Path, name: &str, bytes: &[u8]) -> Result<PathBuf, String> {
    let path = dir.join(name);
    write_atomically(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Create an output folder (and its parents), with an error naming it.
pub fn create_folder(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("{}: cannot create the output folder: {e}", dir.display()))
}
