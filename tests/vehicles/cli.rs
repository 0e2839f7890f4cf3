//! Any vehicle through the command line, as a user runs it: `qms vehicle`, `qms dynamics
//! --vehicle` and `qms fk --vehicle` (JSON lines), `qms identify --vehicle`, `qms bench
//! --plant-only --vehicle`, and the closed-loop refusal for vehicles other than the paper's.

use serde_json::Value;
use std::io::Write;
use std::process::{Command, Stdio};

fn qms(args: &[&str], stdin: &str) -> (String, String, bool) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_qms"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("qms runs");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
        out.status.success(),
    )
}

#[test]
fn vehicle_lists_the_built_ins_and_reports_one() {
    let (out, _, ok) = qms(&["vehicle", "--list"], "");
    assert!(ok);
    for name in ["paper", "hexa-arm3", "x8-arm6", "hexa-tilted", "quad-small"] {
        assert!(out.contains(name), "{out}");
    }
    let (out, err, ok) = qms(&["vehicle", "x8-arm6", "--json"], "");
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["joints"].as_array().unwrap().len(), 6);
    assert_eq!(v["rotors"].as_array().unwrap().len(), 8);
    assert_eq!(v["nv"], 12);
    let hover = v["hover_speed_rad_s"].as_f64().unwrap();
    // 8 rotors of kf 1.6e-5 hold 3.096 kg: w = sqrt(m g / (8 kf)).
    assert!(
        (hover - (3.096f64 * 9.81 / (8.0 * 1.6e-5)).sqrt()).abs() < 0.5,
        "{hover}"
    );
}

#[test]
fn the_parameter_file_is_the_paper_vehicle() {
    let (a, _, ok_a) = qms(&["vehicle", "paper", "--json"], "");
    let (b, err, ok_b) = qms(&["vehicle", "assets/params.toml", "--json"], "");
    assert!(ok_a && ok_b, "{err}");
    let (a, b): (Value, Value) = (
        serde_json::from_str(&a).unwrap(),
        serde_json::from_str(&b).unwrap(),
    );
    assert_eq!(a["mass_kg"], b["mass_kg"]);
    assert_eq!(a["rotors"], b["rotors"]);
    assert_eq!(
        a["joints"].as_array().unwrap().len(),
        b["joints"].as_array().unwrap().len()
    );
}

#[test]
fn dynamics_with_a_vehicle_answers_pinocchios_numbers_line_by_line() {
    // The first state of the Pinocchio reference for chain5.
    let text = std::fs::read_to_string("tests/data/vehicles/pinocchio_chain5.json").unwrap();
    let r: Value = serde_json::from_str(&text).unwrap();
    let s = &r["states"][0];
    let line = serde_json::json!({"q": s["q"], "v": s["v"], "tau": s["tau"], "rotor_speeds_rad_s": s["rotor_speeds_rad_s"]});
    let input = format!("{line}\n{{\"q\":[1,2]}}\n{line}\n");
    let (out, err, ok) = qms(
        &["dynamics", "--vehicle", "tests/data/vehicles/chain5.urdf"],
        &input,
    );
    assert!(!ok, "a bad line fails the command");
    assert!(err.contains("1 line(s) failed"), "{err}");
    let lines: Vec<Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    assert!(
        lines[1]["error"]
            .as_str()
            .unwrap()
            .contains("line 2: field `q`: expected 12 numbers"),
        "{}",
        lines[1]
    );
    let a: Vec<f64> = lines[0]["a"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let want: Vec<f64> = s["a"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (g, w) in a.iter().zip(&want) {
        assert!((g - w).abs() <= 1e-10 * scale, "{g} vs {w}");
    }
    assert_eq!(lines[0], lines[2]);
    assert_eq!(lines[0]["mass_matrix"].as_array().unwrap().len(), 11);
}

#[test]
fn fk_with_the_paper_vehicle_agrees_with_the_paper_fk() {
    let q = "[0.3,-0.2,1.0,0.1,-0.05,0.7,1.2,0.4]";
    let (paper, _, ok1) = qms(&["fk"], &format!("{{\"q\":{q}}}\n"));
    let (general, err, ok2) = qms(&["fk", "--vehicle", "paper"], &format!("{{\"q\":{q}}}\n"));
    assert!(ok1 && ok2, "{err}");
    let (a, b): (Value, Value) = (
        serde_json::from_str(&paper).unwrap(),
        serde_json::from_str(&general).unwrap(),
    );
    for k in 0..3 {
        let (x, y) = (
            a["position"][k].as_f64().unwrap(),
            b["position"][k].as_f64().unwrap(),
        );
        assert!((x - y).abs() < 1e-14, "position {k}: {x} vs {y}");
    }
    assert!(b["links"]["link2"].is_array());
}

#[test]
fn identify_runs_on_any_rotor_of_any_vehicle() {
    let (out, err, ok) = qms(
        &[
            "identify",
            "--vehicle",
            "hexa-tilted",
            "--rotor",
            "6",
            "--no-files",
            "--json",
            "--step",
            "100",
            "--dwell",
            "1",
        ],
        "",
    );
    assert!(ok, "{err}");
    let r: Value = serde_json::from_str(&out).unwrap();
    let rotor = &r["rotors"][0];
    assert_eq!(rotor["rotor"], 6);
    // The Firefly's motor: kf 8.54858e-6 N s^2, km = 0.016 m kf, inside the 95% intervals.
    assert_eq!(rotor["kf_true"].as_f64().unwrap(), 8.54858e-6);
    for (key, truth) in [("kf", 8.54858e-6), ("km", 0.016 * 8.54858e-6)] {
        let ci: Vec<f64> = rotor[format!("{key}_ci95")]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!(
            ci[0] <= truth && truth <= ci[1],
            "{key}: {truth} outside {ci:?}"
        );
    }
    let (_, err, ok) = qms(
        &[
            "identify",
            "--vehicle",
            "hexa-tilted",
            "--rotor",
            "7",
            "--no-files",
        ],
        "",
    );
    assert!(!ok && err.contains("must be 1 to 6"), "{err}");
}

#[test]
fn bench_plant_only_times_any_vehicle() {
    let (out, err, ok) = qms(
        &[
            "bench",
            "--plant-only",
            "--vehicle",
            "quad-small",
            "--json",
            "--repeats",
            "1",
        ],
        "",
    );
    assert!(ok, "{err}");
    let r: Value = serde_json::from_str(&out).unwrap();
    assert!(r["plant_step_ns"].as_f64().unwrap() > 0.0);
    assert_eq!(r["nv"], 6);
}

#[test]
fn closed_loop_runs_refuse_other_vehicles_and_fly_the_paper_as_the_default() {
    let (_, err, ok) = qms(
        &[
            "run",
            "assets/scenarios/paper.toml",
            "--vehicle",
            "hexa-arm3",
            "--no-files",
        ],
        "",
    );
    assert!(!ok);
    assert!(
        err.contains("closed-loop runs fly the paper's vehicle only"),
        "{err}"
    );
    let default = qms(
        &[
            "run",
            "assets/scenarios/paper.toml",
            "--controller",
            "pid",
            "--no-files",
            "--json",
        ],
        "",
    );
    let named = qms(
        &[
            "run",
            "assets/scenarios/paper.toml",
            "--controller",
            "pid",
            "--no-files",
            "--json",
            "--vehicle",
            "paper",
        ],
        "",
    );
    let file = qms(
        &[
            "run",
            "assets/scenarios/paper.toml",
            "--controller",
            "pid",
            "--no-files",
            "--json",
            "--vehicle",
            "assets/vehicles/paper.toml",
        ],
        "",
    );
    assert!(default.2 && named.2 && file.2, "{}", named.1);
    // Every metric the same but the controller's wall-clock time.
    let metrics = |out: &str| {
        let mut v: Value = serde_json::from_str(out).unwrap();
        v[0].as_object_mut().unwrap().remove("compute_ns_mean_p99");
        v
    };
    assert_eq!(metrics(&default.0), metrics(&named.0));
    assert_eq!(metrics(&default.0), metrics(&file.0));
}

#[test]
fn a_scenario_names_its_vehicle() {
    let dir = std::env::temp_dir().join(format!("qms-scenario-vehicle-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = std::fs::read_to_string("assets/scenarios/paper.toml").unwrap();
    std::fs::write(dir.join("ok.toml"), format!("vehicle = \"paper\"\n{base}")).unwrap();
    std::fs::write(
        dir.join("other.toml"),
        format!("vehicle = \"x8-arm6\"\n{base}"),
    )
    .unwrap();
    std::fs::write(
        dir.join("missing.toml"),
        format!("vehicle = \"nope.urdf\"\n{base}"),
    )
    .unwrap();
    // Each scenario run with the PID controller, nothing written: (stderr, success).
    let run = |name: &str| {
        let path = dir.join(name);
        let (_, err, ok) = qms(
            &[
                "run",
                path.to_str().unwrap(),
                "--no-files",
                "--controller",
                "pid",
            ],
            "",
        );
        (err, ok)
    };
    let (err, ok) = run("ok.toml");
    assert!(ok, "{err}");
    let (err, ok) = run("other.toml");
    assert!(
        !ok && err.contains(":1: field `vehicle`") && err.contains("paper's vehicle only"),
        "{err}"
    );
    let (err, ok) = run("missing.toml");
    assert!(
        !ok && err.contains("field `vehicle`") && err.contains("neither a built-in"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
