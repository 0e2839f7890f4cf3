//! Robustness sweeps: the spec's checks, one source of truth with `qms run`, determinism
//! across threads and shards, Monte Carlo draws, failures counted and not fatal, stopping.

mod common;

use common::qms;
use qms::sweep::batch::{merge, run_batch};
use qms::sweep::rows::{parse_runs_csv, runs_csv};
use qms::sweep::spec::{SweepFile, draw, load};
use qms::sweep::{Distribution, Outcome, Summary, Sweep, execute};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

fn asset(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(rel)
        .display()
        .to_string()
}

/// A fresh folder, removed with everything in it when dropped (the tests run in parallel
/// threads of one process: one folder per call).
struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn temp(name: &str) -> Scratch {
    static N: AtomicUsize = AtomicUsize::new(0);
    let n = N.fetch_add(1, Ordering::SeqCst);
    let d = std::env::temp_dir().join(format!("qms-sweep-{}-{name}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    Scratch(d)
}

/// A spec on the 20 s quick scenario, with `body` appended.
fn spec_text(body: &str) -> String {
    format!(
        "name = \"test\"\nscenario = {:?}\n{body}",
        asset("assets/scenarios/quick-pick.toml")
    )
}

/// The error of a spec with `body`, as loaded from a file.
fn spec_error(body: &str) -> String {
    let dir = temp("err");
    let path = dir.join("spec.toml");
    std::fs::write(&path, spec_text(body)).unwrap();
    let e = load(&path).unwrap_err().to_string();
    assert!(e.starts_with(&path.display().to_string()), "{e}");
    e
}

fn sweep_of(body: &str) -> Sweep {
    let dir = temp("ok");
    let path = dir.join("spec.toml");
    std::fs::write(&path, spec_text(body)).unwrap();
    load(&path).unwrap_or_else(|e| panic!("{e}")).sweep
}

const GRID: &str = r#"controllers = ["ric"]
[[axes]]
variable = "payload_kg"
values = [0.1, 0.3]
"#;

#[test]
fn each_kind_of_spec_error_gives_its_message() {
    let cases: [(&str, &str); 22] = [
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"payload\"\nvalues = [1.0]\n",
            ":5: field `axes[0].variable`: unknown variable `payload` (allowed: payload_kg,",
        ),
        (
            "controllers = [\"lqr\"]\n",
            ":3: field `controllers[0]`: unknown controller `lqr` (allowed: ric, fmrlc, dflc, se3, pid)",
        ),
        ("controllers = []\n", "name at least one controller"),
        (
            "controllers = [\"ric\", \"ric\"]\n",
            "field `controllers[1]`: `ric` is named twice",
        ),
        (
            "controllers = [\"ric\"]\nseeds = 0\n",
            ":4: field `seeds`: must be in [1, 100000], got 0",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"payload_kg\"\nvalues = [0.1]\nfrom = 0.0\nto = 1.0\nstep = 0.1\n",
            "give either values or from/to/step, not both",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"payload_kg\"\nfrom = 0.0\nto = 0.4\nstep = 0.03\n",
            ":8: field `axes[0].step`: 0.03 does not divide to - from = 0.4",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"payload_kg\"\nfrom = 0.0\nto = 0.4\n",
            "field `axes[0].step`: a range needs all of from, to and step",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"rotor_effectiveness\"\nrotor = 2\nvalues = [0.5, 1.5]\n",
            "field `axes[0].values`: rotor_effectiveness must be in [0, 1], got 1.5",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"payload_kg\"\nvalues = []\n",
            "field `axes[0].values`: give at least one value",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"payload_kg\"\n",
            "field `axes[0].values`: give the axis's values",
        ),
        (
            "controllers = [\"ric\"]\nsamples = 10\n[[axes]]\nvariable = \"mass_scale\"\ndistribution = \"beta\"\nlow = 0.9\nhigh = 1.1\n",
            "field `axes[0].distribution`: unknown distribution `beta` (allowed: uniform, normal)",
        ),
        (
            "controllers = [\"ric\"]\nsamples = 10\n[[axes]]\nvariable = \"mass_scale\"\ndistribution = \"uniform\"\nlow = 1.1\nhigh = 0.9\n",
            "field `axes[0].high`: must be > low (1.1), got 0.9",
        ),
        (
            "controllers = [\"ric\"]\nsamples = 10\n[[axes]]\nvariable = \"mass_scale\"\ndistribution = \"normal\"\nmean = 1.0\n",
            "field `axes[0].std_dev`: a normal axis needs mean and std_dev",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"mass_scale\"\ndistribution = \"uniform\"\nlow = 0.9\nhigh = 1.1\n",
            "field `samples`: an axis has a distribution: give the number of Monte Carlo samples",
        ),
        (
            "controllers = [\"ric\"]\nsamples = 10\n",
            ":4: field `samples`: samples = 10 needs an axis with a distribution",
        ),
        (
            "controllers = [\"ric\"]\nseeds = 3\n",
            "field `seeds`: seeds = 3 but no run meets turbulence or sensor noise",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"rotor_effectiveness\"\nvalues = [0.5]\n",
            "field `axes[0].rotor`: rotor_effectiveness needs the rotor: rotor = 1 to 4",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"payload_kg\"\nvalues = [0.1]\nrotor = 2\n",
            ":7: field `axes[0].rotor`: rotor belongs to rotor_effectiveness",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"delay_ms\"\nvalues = [1.0]\n[[axes]]\nvariable = \"delay_ms\"\nvalues = [2.0]\n",
            "field `axes[1].variable`: `delay_ms` is swept twice",
        ),
        (
            "controllers = [\"ric\"]\n[[axes]]\nvariable = \"delay_ms\"\nvalues = [1.0, 2.5]\n",
            "field `axes`: the runs with delay_ms = 2.5 make the scenario invalid: field `disturbances.delay_ms`: must be a whole number of plant steps",
        ),
        (
            "controllers = [\"ric\"]\nthreads = 4\n",
            ":4: field `threads`: unknown field `threads`",
        ),
    ];
    let mut wrong = Vec::new();
    for (body, want) in cases {
        let e = spec_error(body);
        if !e.contains(want) {
            wrong.push(format!("spec:\n{body}want: {want}\ngot:  {e}\n"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn a_payload_axis_needs_a_pick_and_a_bad_scenario_names_its_file() {
    let dir = temp("nopick");
    std::fs::write(dir.join("hover.toml"), "duration_s = 5.0\n").unwrap();
    std::fs::write(
        dir.join("spec.toml"),
        "scenario = \"hover.toml\"\ncontrollers = [\"ric\"]\n[[axes]]\nvariable = \"payload_kg\"\nvalues = [0.1]\n",
    )
    .unwrap();
    let e = load(&dir.join("spec.toml")).unwrap_err().to_string();
    assert!(
        e.contains("field `axes[0].variable`: the scenario picks no payload"),
        "{e}"
    );
    std::fs::write(dir.join("hover.toml"), "duration_s = -5.0\n").unwrap();
    let e = load(&dir.join("spec.toml")).unwrap_err().to_string();
    assert!(
        e.starts_with(&format!(
            "{}:1: field `duration_s`",
            dir.join("hover.toml").display()
        )),
        "{e}"
    );
}

#[test]
fn grid_values_from_a_range_print_as_written_and_runs_are_numbered_controllers_fastest() {
    let s = sweep_of(
        "controllers = [\"ric\", \"dflc\"]\n[[axes]]\nvariable = \"payload_kg\"\nfrom = 0.0\nto = 0.4\nstep = 0.05\n[[axes]]\nvariable = \"delay_ms\"\nvalues = [0.0, 2.0]\n",
    );
    let qms::sweep::AxisValues::Grid(v) = &s.axes[0].values else {
        panic!("a grid axis")
    };
    assert_eq!(
        v,
        &[0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4],
        "tidy values"
    );
    assert_eq!(s.total_runs(), 9 * 2 * 2);
    let r = s.run_spec(0);
    assert_eq!(
        (r.controller.name(), r.values.clone()),
        ("ric", vec![0.0, 0.0])
    );
    let r = s.run_spec(1);
    assert_eq!(
        (r.controller.name(), r.values.clone()),
        ("dflc", vec![0.0, 0.0])
    );
    let r = s.run_spec(2);
    assert_eq!(r.values, vec![0.0, 2.0], "the last axis varies fastest");
    let r = s.run_spec(4);
    assert_eq!(r.values, vec![0.05, 0.0]);
    // The run's scenario carries the values.
    let sc = s.scenario_of(&s.run_spec(6)).unwrap();
    assert_eq!(sc.file.events[0].mass_kg, Some(0.05));
    assert_eq!(sc.file.disturbances.unwrap().delay_ms, Some(2.0));
    // 0 kg flies the moves without a pick.
    let sc = s.scenario_of(&s.run_spec(0)).unwrap();
    assert!(sc.events.is_empty());
}

/// A scenario file by hand: the quick scenario with a payload and a turbulent mean wind.
fn hand_written_scenario(payload_kg: f64, wind_m_s: f64, seed: u64) -> String {
    let base = std::fs::read_to_string(asset("assets/scenarios/quick-pick.toml")).unwrap();
    let base = base.replace("mass_kg = 0.15", &format!("mass_kg = {payload_kg:?}"));
    format!(
        "{base}\n[disturbances.wind]\nmean_m_s = [{wind_m_s:?}, 0.0, 0.0]\nwind20_m_s = {wind_m_s:?}\nseed = {seed}\n"
    )
}

#[test]
fn a_grid_sweeps_rows_equal_single_qms_run_results() {
    let sweep = sweep_of(
        "controllers = [\"ric\", \"fmrlc\", \"se3\"]\nseeds = 2\nseed = 4\n[[axes]]\nvariable = \"payload_kg\"\nvalues = [0.1, 0.25]\n[[axes]]\nvariable = \"wind_speed_m_s\"\nvalues = [3.0]\nturbulence = true\n",
    );
    let dir = temp("single");
    // Three consecutive runs: one per controller (controllers fastest), across payloads and
    // seeds.
    let mut flown = Vec::new();
    for index in [5u64, 6, 7] {
        let (row, _) = execute(&sweep, index, false).unwrap();
        flown.push(row.spec.controller.name());
        let spec = &row.spec;
        let path = dir.join(format!("run{index}.toml"));
        std::fs::write(
            &path,
            hand_written_scenario(spec.values[0], spec.values[1], spec.seed),
        )
        .unwrap();
        let (ok, stdout, stderr) = qms(&[
            "run",
            path.to_str().unwrap(),
            "--controller",
            spec.controller.name(),
            "--no-files",
            "--json",
        ]);
        assert!(ok, "{stderr}");
        let m: serde_json::Value = serde_json::from_str(&stdout).unwrap();
        let m = &m[0];
        let same = |a: f64, b: &serde_json::Value, what: &str| {
            let b = b.as_f64().unwrap();
            assert!(
                (a - b).abs() <= 1e-15 * a.abs().max(1e-300),
                "run {index} {what}: sweep {a} vs qms run {b}"
            );
        };
        same(
            row.hold_ee_error_max_m,
            &m["hold_ee_position_error_max_m"],
            "hold max",
        );
        same(
            row.hold_ee_error_rms_m,
            &m["hold_ee_position_error_rms_m"],
            "hold rms",
        );
        same(row.max_tilt_rad, &m["max_tilt_rad"], "tilt");
        same(
            row.total_variation_phi_theta_rad[1],
            &m["total_variation_phi_theta_rad"][1],
            "tv theta",
        );
        same(row.effort_rms[0], &m["effort_rms"][0], "thrust effort");
        same(
            row.rotor_rate_rms_rad_s2,
            &m["rotor_rate_rms_rad_s2"],
            "rotor rate",
        );
        let ee_z = &m["channels"][10];
        assert_eq!(ee_z["channel"], "ee_z");
        same(
            row.pick_sag_m.unwrap(),
            &ee_z["peak_after_pick"],
            "pick sag",
        );
        assert_eq!(row.outcome, Outcome::Completed);
        assert_eq!(m["status"]["status"], "completed");
    }
    flown.sort_unstable();
    assert_eq!(flown, ["fmrlc", "ric", "se3"]);
}

/// Run the sweep binary: (exit code, stderr).
fn sweep_cli(args: &[&str]) -> (Option<i32>, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_qms"))
        .arg("sweep")
        .args(args)
        .output()
        .unwrap();
    (out.status.code(), String::from_utf8(out.stderr).unwrap())
}

fn deterministic_files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap() != "timing.csv")
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    files.sort();
    files
}

#[test]
fn jobs_and_shards_give_the_same_bytes() {
    let dir = temp("det");
    let spec = dir.join("spec.toml");
    std::fs::write(
        &spec,
        spec_text(
            "controllers = [\"ric\", \"dflc\"]\nseeds = 2\nduration_s = 16.0\n[[axes]]\nvariable = \"payload_kg\"\nvalues = [0.1, 0.3]\n[[axes]]\nvariable = \"turbulence_wind20_m_s\"\nvalues = [0.0, 6.0]\n",
        ),
    )
    .unwrap();
    let spec = spec.to_str().unwrap();
    let out = |name: &str| dir.join(name).display().to_string();
    let (code, e) = sweep_cli(&[spec, "--jobs", "1", "--out", &out("j1")]);
    assert_eq!(code, Some(0), "{e}");
    assert!(e.contains("16 of 16 runs"), "{e}");
    let (code, e) = sweep_cli(&[spec, "--jobs", "2", "--out", &out("j2")]);
    assert_eq!(code, Some(0), "{e}");
    let one = deterministic_files(&dir.join("j1"));
    let names: Vec<&str> = one.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "heatmap_payload_kg_turbulence_wind20_m_s.png",
            "heatmap_payload_kg_turbulence_wind20_m_s.svg",
            "runs.csv",
            "summary.json",
            "summary.md",
            "sweep.json",
            "sweep_payload_kg.png",
            "sweep_payload_kg.svg",
            "sweep_turbulence_wind20_m_s.png",
            "sweep_turbulence_wind20_m_s.svg",
        ]
    );
    assert!(one == deterministic_files(&dir.join("j2")), "--jobs 1 vs 2");
    for k in 0..3 {
        let (code, e) = sweep_cli(&[
            spec,
            "--shard",
            &format!("{k}/3"),
            "--out",
            &out(&format!("s{k}")),
        ]);
        assert_eq!(code, Some(0), "{e}");
    }
    let (code, e) = sweep_cli(&[
        "merge",
        &out("s0"),
        &out("s2"),
        &out("s1"),
        "--out",
        &out("m"),
    ]);
    assert_eq!(code, Some(0), "{e}");
    assert!(
        one == deterministic_files(&dir.join("m")),
        "merged shards vs one run"
    );
    let timing = std::fs::read_to_string(dir.join("m/timing.csv")).unwrap();
    assert_eq!(timing.lines().count(), 1 + 16);
    // A shard missing, or given twice.
    let (code, e) = sweep_cli(&["merge", &out("s0"), &out("s1"), "--out", &out("bad")]);
    assert_eq!(code, Some(2));
    assert!(
        e.contains("5 of the sweep's 16 runs are missing (run 2 first)"),
        "{e}"
    );
    let (code, e) = sweep_cli(&["merge", &out("s0"), &out("s0"), "--out", &out("bad")]);
    assert_eq!(code, Some(2));
    assert!(e.contains("run 0 is in more than one folder"), "{e}");
    let (code, e) = sweep_cli(&[spec, "--shard", "3/3"]);
    assert_eq!(code, Some(2));
    assert!(e.contains("--shard: expected K/N with 0 <= K < N"), "{e}");
}

#[test]
fn runs_csv_reads_back_to_the_same_rows() {
    let sweep = sweep_of(
        "controllers = [\"ric\"]\n[[axes]]\nvariable = \"rotor_effectiveness\"\nrotor = 3\nstart_s = 2.0\nvalues = [0.0, 1.0]\n",
    );
    let rows: Vec<_> = (0..2)
        .map(|i| execute(&sweep, i, false).unwrap().0)
        .collect();
    let text = runs_csv(&sweep, &rows);
    assert_eq!(parse_runs_csv(&sweep, &text, "runs.csv").unwrap(), rows);
    let bad = text.replacen("ric", "lqr", 2);
    let e = parse_runs_csv(&sweep, &bad, "runs.csv").unwrap_err();
    assert!(
        e.contains("runs.csv:2: column `controller`: unknown controller `lqr`"),
        "{e}"
    );
}

#[test]
fn a_crashing_setting_is_a_failure_with_its_reason_and_the_sweep_goes_on() {
    let sweep = sweep_of(
        "controllers = [\"ric\", \"fmrlc\"]\n[[axes]]\nvariable = \"rotor_effectiveness\"\nrotor = 1\nstart_s = 3.0\nvalues = [0.0, 1.0]\n",
    );
    let stop = AtomicBool::new(false);
    let all = sweep.run_indices(None);
    let batch = run_batch(&sweep, &all, 2, &stop, &|_| {}).unwrap();
    assert!(!batch.stopped);
    assert_eq!(batch.rows.len(), 4);
    for r in &batch.rows {
        if r.spec.values[0] == 0.0 {
            assert_ne!(r.outcome, Outcome::Completed, "a failed rotor: {r:?}");
            assert!(!r.success);
            assert!(
                r.end_time_s > 3.0 && r.end_time_s < 20.0,
                "{}",
                r.end_time_s
            );
            assert!(!r.reason.is_empty());
        } else {
            assert_eq!(r.outcome, Outcome::Completed, "{}", r.reason);
            assert!(r.success);
            assert_eq!(r.end_time_s, 20.0);
        }
    }
    let summary = Summary::of(&sweep, &batch.rows);
    for c in &summary.overall {
        assert_eq!((c.stats.runs, c.stats.successes), (2, 1));
        assert_eq!(c.stats.success_rate, 0.5);
        assert_eq!(c.stats.crashed + c.stats.diverged, 1);
    }
    let at_zero = &summary.axes[0].points[0];
    assert_eq!(at_zero.value, 0.0);
    assert!(
        at_zero
            .controllers
            .iter()
            .all(|c| c.stats.successes == 0 && c.stats.hold_error_median_m.is_none())
    );
}

#[test]
fn a_stopped_batch_keeps_the_finished_runs() {
    let sweep = sweep_of(GRID);
    let stop = AtomicBool::new(true);
    let all = sweep.run_indices(None);
    let batch = run_batch(&sweep, &all, 1, &stop, &|_| {}).unwrap();
    assert!(batch.stopped && batch.rows.is_empty());
    // Stopped after the first run finished: one thread, so exactly one row.
    let stop = AtomicBool::new(false);
    let done = AtomicUsize::new(0);
    let batch = run_batch(&sweep, &all, 1, &stop, &|_| {
        done.fetch_add(1, Ordering::SeqCst);
        stop.store(true, Ordering::SeqCst);
    })
    .unwrap();
    assert!(batch.stopped);
    assert_eq!(batch.rows.len(), 1);
    assert_eq!(batch.rows[0].spec.index, 0);
    assert_eq!(done.load(Ordering::SeqCst), 1);
}

#[test]
fn ctrl_c_stops_the_command_and_writes_the_finished_runs() {
    let dir = temp("sigint");
    let spec = dir.join("spec.toml");
    std::fs::write(
        &spec,
        spec_text(
            "controllers = [\"ric\", \"fmrlc\", \"dflc\"]\n[[axes]]\nvariable = \"payload_kg\"\nfrom = 0.0\nto = 1.0\nstep = 0.01\n",
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_qms"))
        .args(["sweep", spec.to_str().unwrap(), "--jobs", "1", "--out"])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    let mut stderr = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut stderr).unwrap();
    assert_eq!(status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("stopped by Ctrl-C after"), "{stderr}");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(manifest["stopped_early"], true);
    let rows = std::fs::read_to_string(out.join("runs.csv"))
        .unwrap()
        .lines()
        .count()
        - 1;
    assert!(
        rows < 303,
        "303 runs of 20 s cannot finish in 1.5 s: {rows}"
    );
    assert_eq!(manifest["runs"], rows as u64);
}

#[test]
fn monte_carlo_draws_come_from_the_seed_and_fill_their_bounds() {
    let u = Distribution::Uniform {
        low: 0.8,
        high: 1.2,
    };
    let a = draw(u, 20_000, 7, 0);
    assert_eq!(a, draw(u, 20_000, 7, 0), "the same seed, the same draws");
    assert_ne!(a, draw(u, 20_000, 8, 0), "another seed");
    assert_ne!(a, draw(u, 20_000, 7, 1), "another axis, another stream");
    let min = a.iter().copied().fold(f64::INFINITY, f64::min);
    let max = a.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!((0.8..0.8 + 1e-3).contains(&min), "{min}");
    assert!(max < 1.2 && max > 1.2 - 1e-3, "{max}");
    let n = a.len() as f64;
    let mean = a.iter().sum::<f64>() / n;
    let var = a.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0);
    // Uniform on [0.8, 1.2): mean 1, variance 0.4^2 / 12; 5 standard errors.
    assert!(
        (mean - 1.0).abs() < 5.0 * (0.16f64 / 12.0 / n).sqrt(),
        "{mean}"
    );
    assert!((var - 0.16 / 12.0).abs() < 0.05 * 0.16 / 12.0, "{var}");
    let nd = Distribution::Normal {
        mean: 1.0,
        std_dev: 0.2,
        low: 0.9,
        high: 1.5,
    };
    let b = draw(nd, 5_000, 7, 2);
    assert!(b.iter().all(|&x| (0.9..=1.5).contains(&x)));
    // A sweep's samples: the same spec, the same runs.
    let body = "controllers = [\"ric\"]\nsamples = 4\nseed = 11\n[[axes]]\nvariable = \"mass_scale\"\ndistribution = \"uniform\"\nlow = 0.9\nhigh = 1.1\n";
    let (s1, s2) = (sweep_of(body), sweep_of(body));
    assert_eq!(s1, s2);
    assert_eq!(s1.total_runs(), 4);
    let values: Vec<f64> = (0..4).map(|i| s1.run_spec(i).values[0]).collect();
    assert_eq!(
        values,
        draw(
            Distribution::Uniform {
                low: 0.9,
                high: 1.1
            },
            4,
            11,
            0
        )
    );
    let parsed = SweepFile::parse(&spec_text(body), None).unwrap();
    assert_eq!(parsed.samples, Some(4));
}

#[test]
fn the_example_studies_are_valid() {
    for (file, runs) in [
        ("assets/sweeps/payload-wind.toml", 9 * 9 * 5 * 5),
        ("assets/sweeps/model-uncertainty.toml", 200 * 2 * 3),
    ] {
        let s = load(Path::new(&asset(file))).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(s.sweep.total_runs(), runs, "{file}");
    }
    // merge needs folders.
    assert!(merge(&[]).is_err());
}
