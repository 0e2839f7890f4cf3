//! Helpers shared by the tests: running `qms`, the plant's hover input. Each test file uses
//! some of them.
#![allow(dead_code)]

use std::process::Command;

#[cfg(feature = "app")]
pub mod ui;

/// The rotor speeds that hold the payload-free vehicle's weight (the plant's own mixer), no
/// joint torques.
pub fn hover_input(plant: &qms::plant::Plant) -> qms::plant::PlantInput {
    let mixer = qms::rotors::Mixer::new(&plant.rotors).unwrap();
    let weight = plant.multibody.total_mass_kg(0.0) * plant.multibody.gravity_m_s2();
    qms::plant::PlantInput {
        rotor_speed_commands_rad_s: mixer.mix(weight, [0.0; 3]).speeds_rad_s,
        joint_torques_nm: [0.0; 2],
    }
}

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

/// The error of a 20 s scenario with `extra` TOML lines, read as if from the file `name`.
pub fn scenario_error(name: &str, extra: &str) -> String {
    qms::scenario::Scenario::from_toml_str(
        &format!("duration_s = 20.0\n{extra}"),
        Some(std::path::Path::new(name)),
    )
    .unwrap_err()
    .to_string()
}

/// Everything of a session that decides what it does next, as text: Debug writes each f64
/// with the digits that give its bits back, so equal text is equal bits.
pub fn world(s: &qms::interactive::Session) -> String {
    let vehicles: Vec<String> = s
        .vehicles
        .iter()
        .map(|v| format!("{:?} {:?} {:?} {:?}", v.kind, v.sim, v.state, v.payload))
        .collect();
    format!(
        "{} {} {:?} {}",
        s.steps(),
        s.focus,
        s.journal(),
        vehicles.join("\n")
    )
}
