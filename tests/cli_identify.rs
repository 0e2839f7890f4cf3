//! `qms identify` and `qms run --mixer-from` as a user runs them.

mod common;

use common::qms;
use std::path::Path;

#[test]
fn identify_all_rotors_as_json_then_fly_with_that_mixer() {
    let dir = std::env::temp_dir().join(format!("qms-id-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (ok, stdout, stderr) = qms(&["identify", "--json", "--out", dir.to_str().unwrap()]);
    assert!(ok, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let rotors = v["rotors"].as_array().unwrap();
    assert_eq!(rotors.len(), 4);
    for (i, r) in rotors.iter().enumerate() {
        assert_eq!(r["rotor"], i + 1);
        for key in ["kf", "kf_se", "km", "km_se", "r2_thrust", "r2_moment"] {
            assert!(r[key].as_f64().unwrap().is_finite(), "{key}");
        }
        let ci = r["kf_ci95"].as_array().unwrap();
        let kf_true = r["kf_true"].as_f64().unwrap();
        assert!(
            ci[0].as_f64().unwrap() < kf_true * 1.001 && ci[1].as_f64().unwrap() > kf_true * 0.999
        );
    }
    for f in [
        "rotor1_points.csv",
        "rotor1_samples.csv",
        "rotor1_fit.png",
        "rotor1_fit.svg",
        "identified.json",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    // Refit the written data from CSV.
    let csv = dir.join("rotor1_points.csv");
    let (ok, stdout, stderr) = qms(&[
        "identify",
        "--csv",
        csv.to_str().unwrap(),
        "--rotor",
        "1",
        "--no-files",
    ]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("| 1 | KF (N s^2) | - | 1.667"), "{stdout}");
    // Fly the paper scenario with the identified mixer.
    let paper = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/paper.toml");
    let ident = dir.join("identified.json");
    let (ok, stdout, stderr) = qms(&[
        "run",
        paper.to_str().unwrap(),
        "--mixer-from",
        ident.to_str().unwrap(),
        "--no-files",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let m: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(m[0]["mixer_model"]["model"], "given");
    assert_eq!(m[0]["status"]["status"], "running");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn identify_errors_are_clear() {
    let (ok, _, stderr) = qms(&["identify", "--rotor", "7", "--no-files"]);
    assert!(
        !ok && stderr.contains("--rotor: must be 1, 2, 3, 4 or all, got `7`"),
        "{stderr}"
    );
    let (ok, _, stderr) = qms(&["identify", "--to", "5000", "--no-files"]);
    assert!(!ok && stderr.contains("rotor limit"), "{stderr}");
    let (ok, _, stderr) = qms(&[
        "identify",
        "--csv",
        "/nonexistent.csv",
        "--rotor",
        "1",
        "--no-files",
    ]);
    assert!(
        !ok && stderr.contains("/nonexistent.csv: cannot read the file"),
        "{stderr}"
    );
    let dir = std::env::temp_dir().join(format!("qms-idbad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("partial.json");
    std::fs::write(&bad, r#"{"rotors":[{"rotor":1,"kf":1e-5,"kf_se":0,"kf_ci95":[0,0],"km":1e-7,"km_se":0,"km_ci95":[0,0],"r2_thrust":1,"r2_moment":1}]}"#).unwrap();
    let paper = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/paper.toml");
    let (ok, _, stderr) = qms(&[
        "run",
        paper.to_str().unwrap(),
        "--mixer-from",
        bad.to_str().unwrap(),
        "--no-files",
    ]);
    assert!(!ok && stderr.contains("rotor 2 is missing"), "{stderr}");
    std::fs::remove_dir_all(&dir).unwrap();
}
