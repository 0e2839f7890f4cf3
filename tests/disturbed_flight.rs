//! The closed loop in moving air: constant wind at hover against the drag-thrust balance
//! computed by hand, RIC's integral action removing the position offset; turbulence
//! reproducible from its seed; the scenario section's errors; the paper's undisturbed
//! trajectory against its stored reference.
// The hand computation and the reference comparison use the platform's functions.
#![allow(clippy::disallowed_methods)]

mod common;

use qms::control::ControllerKind;
use qms::frames::Vec3;
use qms::run::{CsvRecorder, Recorder, Sample, run, run_with};
use qms::scenario::Scenario;

fn windy(extra: &str) -> Scenario {
    Scenario::from_toml_str(
        &format!("duration_s = 40.0\n[disturbances.wind]\nmean_m_s = [3.0, 0.0, 0.0]\n{extra}"),
        None,
    )
    .unwrap()
}

/// Hovering in a steady 3 m/s wind towards +X: the vehicle pitches into the wind (theta < 0,
/// docs/model.md) by the angle at which thrust, drag and weight balance; it is blown downwind, and
/// RIC brings it back, slowly.
#[test]
fn constant_wind_at_hover_balances_drag_thrust_and_weight() {
    let sc = windy("");
    let sim = sc.simulation(ControllerKind::Ric, None);
    let rec = run(&sim, false);
    assert!(rec.status.is_running(), "{:?}", rec.status);
    let last = rec.samples.last().unwrap();
    let q = last.q;
    // Height and cross-wind position held; downwind the vehicle was blown 14 cm off and RIC's
    // compensation brings it back only slowly (its X law works through the attitude and has
    // no integral of its own: a lightly damped drift of about 200 s period, README).
    assert!((q[2] - 1.0).abs() < 0.002, "height {}", q[2]);
    assert!(q[1].abs() < 0.01, "cross-wind offset {}", q[1]);
    let max_x = rec.samples.iter().map(|s| s.q[0]).fold(f64::MIN, f64::max);
    assert!(max_x > 0.05 && max_x < 0.2, "downwind excursion {max_x} m");
    assert!(
        q[0] < max_x - 0.05,
        "no recovery: X {} after a peak of {max_x}",
        q[0]
    );
    // The balance by hand: R = Ry(theta) (phi, psi ~ 0), airspeed -w in {E}; body drag
    // -|v| C (.) v and rotor drag -k_d sum(W) v_xy in {B}; thrust T along z_B; weight M g.
    let p = sc.file.params.aerodynamics.clone();
    let m = sim.plant.multibody.total_mass_kg(0.0);
    let g = sim.plant.multibody.gravity_m_s2();
    let sum_w: f64 = last.rotor_speeds_rad_s.iter().sum();
    let residual = |theta: f64| {
        let (s, c) = theta.sin_cos();
        // v_B = Ry(theta)^T (-3, 0, 0).
        let v = Vec3::new(-3.0 * c, 0.0, -3.0 * s);
        let speed = v.norm();
        let cd = p.body_drag_coefficients_n_s2_m2;
        let k = p.rotor_drag_coefficient_n_s_m * sum_w;
        let f = Vec3::new(-speed * cd[0] * v.x - k * v.x, 0.0, -speed * cd[2] * v.z);
        // In {E}: Ry(theta) f.
        let fx = c * f.x + s * f.z;
        let fz = -s * f.x + c * f.z;
        (m * g - fz) * theta.tan() + fx
    };
    let (mut lo, mut hi) = (-0.6, 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if residual(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let theta_star = 0.5 * (lo + hi);
    eprintln!("pitch {} rad, the balance {theta_star} rad", q[4]);
    assert!(theta_star < -0.005, "{theta_star}");
    assert!(
        (q[4] - theta_star).abs() < 0.005 * theta_star.abs(),
        "pitch {} rad against the balance's {theta_star} rad",
        q[4]
    );
    assert!(q[3].abs() < 0.01 * theta_star.abs(), "roll {}", q[3]);
    // The sample records the wind.
    assert_eq!(last.wind_m_s, [3.0, 0.0, 0.0]);
}

fn csv_of(sc: &Scenario, kind: ControllerKind) -> String {
    let sim = sc.simulation(kind, None);
    let mut csv = CsvRecorder::with_air_columns(Vec::new(), true);
    run_with(&sim, false, &mut csv);
    String::from_utf8(csv.finish().unwrap()).unwrap()
}

#[test]
fn turbulence_is_reproducible_from_its_seed() {
    let a = windy("turbulence = \"moderate\"\nseed = 3\n");
    let b = windy("turbulence = \"moderate\"\nseed = 4\n");
    let first = csv_of(&a, ControllerKind::Ric);
    assert_eq!(first, csv_of(&a, ControllerKind::Ric));
    assert_ne!(first, csv_of(&b, ControllerKind::Ric));
    assert!(
        first
            .lines()
            .next()
            .unwrap()
            .contains(",push_x_n,push_y_n,push_z_n,rotor1_effectiveness,")
    );
    assert!(
        first
            .lines()
            .next()
            .unwrap()
            .ends_with(",theta1_measured_rad,theta2_measured_rad")
    );
}

/// A disturbed run streams the same CSV bytes as its stored samples give (issue 18's check
/// for a disturbed scenario), with turbulence, a gust and a push.
#[test]
fn a_disturbed_run_streams_the_stored_runs_bytes() {
    let sc = windy(
        "turbulence = \"light\"\nseed = 9\n[[disturbances.gusts]]\nstart_s = 10.0\nduration_s = 2.0\npeak_m_s = [0.0, 3.0, 0.0]\n[[disturbances.pushes]]\nstart_s = 20.0\nduration_s = 0.3\nforce_n = [0.0, 0.0, 4.0]\n",
    );
    for kind in [ControllerKind::Ric, ControllerKind::Fmrlc] {
        let sim = sc.simulation(kind, None);
        let stored = run(&sim, false);
        let mut csv = CsvRecorder::with_air_columns(Vec::new(), true);
        for s in &stored.samples {
            csv.record(s, &stored.events);
        }
        let from_stored = String::from_utf8(csv.finish().unwrap()).unwrap();
        assert!(from_stored == csv_of(&sc, kind), "{kind:?}");
        // The gust and the push show in the samples.
        let at = |t: f64| -> &Sample {
            stored
                .samples
                .iter()
                .min_by(|a, b| (a.time_s - t).abs().total_cmp(&(b.time_s - t).abs()))
                .unwrap()
        };
        assert_eq!(at(20.1).push_force_n, [0.0, 0.0, 4.0]);
        assert_eq!(at(19.9).push_force_n, [0.0; 3]);
        assert!(at(11.0).wind_m_s[1] > 1.5, "{:?}", at(11.0).wind_m_s);
    }
}

#[test]
fn bad_disturbances_name_their_line_and_field() {
    let err = |extra: &str| common::scenario_error("w.toml", extra);
    let e = err("[disturbances.wind]\nmean_m_s = [3.0, 0.0, 0.0]\nturbulence = \"strong\"\n");
    assert!(
        e.starts_with("w.toml:4: field `disturbances.wind.turbulence`: unknown level `strong`"),
        "{e}"
    );
    let e = err(
        "[[disturbances.gusts]]\nstart_s = 1.0\nduration_s = 0.0\npeak_m_s = [1.0, 0.0, 0.0]\n",
    );
    assert!(
        e.starts_with("w.toml:4: field `disturbances.gusts[0].duration_s`: must be in (0, 600] s"),
        "{e}"
    );
    let e = err(
        "[[disturbances.pushes]]\nstart_s = 25.0\nduration_s = 1.0\nforce_n = [1.0, 0.0, 0.0]\n",
    );
    assert!(
        e.starts_with(
            "w.toml:3: field `disturbances.pushes[0].start_s`: must be a time in [0, 20] s"
        ),
        "{e}"
    );
    let e = err(
        "[disturbances.wind]\nmean_m_s = [3.0, 0.0, 0.0]\nturbulence = \"light\"\nwind20_m_s = 5.0\n",
    );
    assert!(
        e.contains("give either a turbulence level or wind20_m_s"),
        "{e}"
    );
    let e = err("[disturbances]\nrain = 1\n");
    assert!(e.contains("rain"), "{e}");
}

/// The undisturbed paper scenario's `q` every second for every controller, as
/// `tests/data/paper_q_1s.csv` stores it.
fn paper_q_every_second() -> Vec<(ControllerKind, f64, [f64; 8])> {
    let sc = Scenario::paper();
    let mut rows = Vec::new();
    for kind in ControllerKind::ALL {
        let rec = run(&sc.simulation(kind, None), false);
        for s in rec.samples.iter().filter(|s| {
            let k = (s.time_s * 100.0).round() as i64;
            k % 100 == 0
        }) {
            rows.push((kind, s.time_s, s.q));
        }
    }
    rows
}

/// Without disturbances the paper scenario flies as recorded: its `q`, every second, against
/// the stored reference (`tests/data/paper_q_1s.csv`), within 1e-9. A change to the numerics
/// re-records it in the same commit (`cargo test --test disturbed_flight --
/// --ignored record_the_paper_reference`) and says how far each controller moved
/// (`scripts/moved.sh`).
#[test]
fn the_undisturbed_paper_scenario_keeps_its_reference_trajectory() {
    let reference = include_str!("data/paper_q_1s.csv");
    let mut rows = reference.lines().skip(1);
    let mut worst = std::collections::BTreeMap::new();
    for (kind, time_s, q) in paper_q_every_second() {
        let row = rows.next().expect("a reference row");
        let cells: Vec<&str> = row.split(',').collect();
        assert_eq!(cells[0], kind.name());
        let t: f64 = cells[1].parse().unwrap();
        assert!((t - time_s).abs() < 1e-9);
        let moved = worst.entry(kind.name()).or_insert(0.0f64);
        for c in 0..8 {
            let want: f64 = cells[2 + c].parse().unwrap();
            *moved = moved.max((want - q[c]).abs());
        }
    }
    assert!(rows.next().is_none());
    assert!(
        worst.values().all(|&m| m <= 1e-9),
        "moved from the reference (largest |q - q_ref| of each controller): {worst:?}"
    );
}

/// Writes `tests/data/paper_q_1s.csv` from this build (run on purpose, with `--ignored`).
#[test]
#[ignore = "re-records the stored reference"]
fn record_the_paper_reference() {
    let mut out = String::from(
        "controller,time_s,x_m,y_m,z_m,phi_rad,theta_rad,psi_rad,theta1_rad,theta2_rad\n",
    );
    for (kind, time_s, q) in paper_q_every_second() {
        out += &format!("{},{time_s}", kind.name());
        for x in q {
            out += &format!(",{x}");
        }
        out.push('\n');
    }
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/paper_q_1s.csv");
    std::fs::write(&path, out).expect("tests/data/paper_q_1s.csv written");
}

#[test]
fn qms_run_takes_disturbance_flags() {
    let paper =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/paper.toml");
    let paper = paper.to_str().unwrap();
    let (ok, stdout, stderr) = common::qms(&[
        "run",
        paper,
        "--controller",
        "ric",
        "--wind",
        "2,-1,0",
        "--turbulence",
        "light",
        "--seed",
        "5",
        "--gust",
        "30:2:0,3,0",
        "--push",
        "50:0.2:4,0,0",
        "--no-files",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let d = &v[0]["disturbances"];
    assert_eq!(d["wind"]["mean_m_s"][0], 2.0);
    assert_eq!(d["wind"]["turbulence"], "light");
    assert_eq!(d["wind"]["seed"], 5);
    assert_eq!(d["gusts"][0]["peak_m_s"][1], 3.0);
    assert_eq!(d["pushes"][0]["force_n"][0], 4.0);
    assert_eq!(v[0]["status"]["status"], "completed", "{}", v[0]["status"]);
    let (ok, _, stderr) = common::qms(&["run", paper, "--wind", "3,0", "--no-files"]);
    assert!(
        !ok && stderr.contains("--wind: expected three finite numbers X,Y,Z, got `3,0`"),
        "{stderr}"
    );
    let (ok, _, stderr) = common::qms(&["run", paper, "--turbulence", "hurricane", "--no-files"]);
    assert!(
        !ok && stderr.contains("unknown level `hurricane`"),
        "{stderr}"
    );
    // Without the flags the metrics say nothing of disturbances.
    let (ok, stdout, _) =
        common::qms(&["run", paper, "--controller", "ric", "--no-files", "--json"]);
    assert!(ok && !stdout.contains("disturbances"));
}
