//! Parameter files: the shipped default, round trips, and each kind of bad field.

use qms::params::Params;
use std::path::{Path, PathBuf};

fn asset() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/params.toml")
}

#[test]
fn shipped_file_is_table1() {
    assert_eq!(Params::load(&asset()).unwrap(), Params::default());
}

#[test]
fn round_trip_through_a_file() {
    let mut p = Params::default();
    p.quadrotor.mass_kg = 1.234_567_890_123;
    p.rotors.thrust_coefficients_n_s2[2] = 1.7e-5 + 1e-12;
    p.rotors.motor_lag = true;
    p.arm.joint2_max_rad = 1.0;
    let dir = std::env::temp_dir().join(format!("qms-params-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("p.toml");
    p.save(&path).unwrap();
    assert_eq!(Params::load(&path).unwrap(), p);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_partial_file_keeps_the_other_defaults() {
    let p = Params::from_toml_str("[quadrotor]\nmass_kg = 1.5\n", None).unwrap();
    assert_eq!(p.quadrotor.mass_kg, 1.5);
    assert_eq!(p.arm, Params::default().arm);
}

fn err_of(text: &str) -> String {
    Params::from_toml_str(text, Some(Path::new("p.toml")))
        .unwrap_err()
        .to_string()
}

#[test]
fn negative_mass_names_file_line_field_and_range() {
    let e = err_of("[quadrotor]\narm_length_m = 0.2\nmass_kg = -1.0\n");
    assert_eq!(
        e,
        "p.toml:3: field `quadrotor.mass_kg`: must be a finite number > 0, got -1"
    );
}

#[test]
fn nan_is_refused() {
    let e = err_of("[arm]\nlink2_length_m = nan\n");
    assert!(
        e.starts_with("p.toml:2: field `arm.link2_length_m`: must be a finite number > 0"),
        "{e}"
    );
}

#[test]
fn infinite_value_is_refused() {
    let e = err_of("[environment]\ngravity_m_s2 = inf\n");
    assert!(
        e.starts_with("p.toml:2: field `environment.gravity_m_s2`: must be a finite number >= 0"),
        "{e}"
    );
}

#[test]
fn wrong_type_names_the_field() {
    let e = err_of("[rotors]\nmax_speed_rad_s = \"fast\"\n");
    assert!(
        e.starts_with("p.toml:2: field `rotors.max_speed_rad_s`:"),
        "{e}"
    );
    assert!(e.contains("expected"), "{e}");
}

#[test]
fn unknown_field_is_refused() {
    let e = err_of("[quadrotor]\nmass_kg = 1.0\nmass_lb = 2.2\n");
    assert!(e.starts_with("p.toml:3: field `quadrotor.mass_lb`:"), "{e}");
    assert!(e.contains("unknown field"), "{e}");
}

#[test]
fn wrong_array_length_is_refused() {
    let e = err_of("[rotors]\nthrust_coefficients_n_s2 = [1e-5, 1e-5, 1e-5]\n");
    assert!(
        e.starts_with("p.toml:2: field `rotors.thrust_coefficients_n_s2`:"),
        "{e}"
    );
}

#[test]
fn one_bad_coefficient_is_named_by_index() {
    let e = err_of("[rotors]\ndrag_coefficients_n_m_s2 = [1e-7, 0.0, 1e-7, 1e-7]\n");
    assert!(
        e.starts_with(
            "p.toml:2: field `rotors.drag_coefficients_n_m_s2[1]`: must be a finite number > 0"
        ),
        "{e}"
    );
}

#[test]
fn inverted_joint_range_is_refused() {
    let e = err_of("[arm]\njoint1_min_rad = 1.0\njoint1_max_rad = 0.5\n");
    assert!(
        e.starts_with(
            "p.toml:3: field `arm.joint1_max_rad`: must be greater than arm.joint1_min_rad"
        ),
        "{e}"
    );
}

#[test]
fn impossible_inertia_is_refused() {
    let e = err_of("[quadrotor]\ninertia_zz_kg_m2 = 1.0\n");
    assert!(
        e.contains("field `quadrotor.inertia_zz_kg_m2`") && e.contains("triangle inequality"),
        "{e}"
    );
}

#[test]
fn syntax_error_gives_the_line() {
    let e = err_of("[quadrotor]\nmass_kg = = 1\n");
    assert!(e.starts_with("p.toml:2:"), "{e}");
}

#[test]
fn missing_file_is_a_clear_error() {
    let e = Params::load(Path::new("/nonexistent/qms.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("/nonexistent/qms.toml: cannot read the file"),
        "{e}"
    );
}

#[test]
fn failed_save_leaves_the_old_file() {
    let dir = std::env::temp_dir().join(format!("qms-save-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("p.toml");
    Params::default().save(&path).unwrap();
    let before = std::fs::read(&path).unwrap();
    // A save into a missing folder fails and touches nothing else.
    assert!(Params::default().save(&dir.join("missing/p.toml")).is_err());
    assert_eq!(std::fs::read(&path).unwrap(), before);
    std::fs::remove_dir_all(&dir).unwrap();
}
