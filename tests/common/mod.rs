//! Helpers shared by the command-line tests.

use std::process::Command;

/// Run `qms` with `args`: (success, stdout, stderr).
pub fn qms(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_qms"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}
