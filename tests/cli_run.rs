//! `qms run` as a user runs it.

mod common;

use common::qms;
use std::path::Path;

fn paper() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios/paper.toml")
        .display()
        .to_string()
}

#[test]
fn no_files_json_prints_metrics_for_every_controller() {
    let (ok, stdout, stderr) = qms(&[
        "run",
        &paper(),
        "--controller",
        "all",
        "--no-files",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let runs = v.as_array().unwrap();
    let names: Vec<&str> = runs
        .iter()
        .map(|r| r["controller"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["ric", "fmrlc", "dflc", "se3", "pid"]);
    for r in runs {
        assert_eq!(r["status"]["status"], "completed");
        assert_eq!(r["mixer_model"]["model"], "plant");
        assert_eq!(r["channels"].as_array().unwrap().len(), 14);
        assert!(r["compute_ns_mean_p99"][0].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn a_run_that_stops_early_says_who_what_when_and_why_in_words() {
    // Rotor 1 lost at 0.5 s: the vehicle falls and the gripper hits the ground.
    let scenario = paper();
    let run = [
        "run",
        scenario.as_str(),
        "--controller",
        "ric",
        "--fault",
        "1:0@0.5",
        "--no-files",
    ];
    let (ok, _, stderr) = qms(&run);
    assert!(ok, "a stopped run is a result, not an error: {stderr}");
    let line = stderr
        .lines()
        .find(|l| l.starts_with("qms: RIC crashed at "))
        .unwrap_or_else(|| panic!("no crash line in: {stderr}"));
    // "qms: RIC crashed at 0.913 s: the gripper touched the ground ...": three decimals, no
    // debug dump.
    let time = line["qms: RIC crashed at ".len()..]
        .split(' ')
        .next()
        .unwrap();
    assert_eq!(time.split('.').nth(1).map(str::len), Some(3), "{line}");
    assert!(line.contains("s: the "), "{line}");
    assert!(
        !line.contains("Crashed {") && !line.contains("time_s"),
        "{line}"
    );
    // The JSON's stop time is the same instant without the sum's rounding error: at most nine
    // decimals (a 1 ms step: three), not 0.91299999999999937.
    let (ok, json, stderr) = qms(&[&run[..], &["--json"]].concat());
    assert!(ok, "{stderr}");
    // The JSON is pretty-printed: `"time_s": 0.913`.
    let start = json.find("\"time_s\":").expect("a stop time in the JSON") + "\"time_s\":".len();
    let number: String = json[start..]
        .chars()
        .skip_while(|c| c.is_whitespace())
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    assert!(
        number.split('.').nth(1).is_some_and(|d| d.len() <= 3),
        "the JSON's stop time {number} has the step sum's rounding error"
    );
    let said: f64 = time.parse().unwrap();
    assert!(
        (number.parse::<f64>().unwrap() - said).abs() < 5e-4,
        "the JSON says {number} s, the message {line}"
    );
}

#[test]
fn a_run_writes_csv_figures_and_metrics() {
    let dir = std::env::temp_dir().join(format!("qms-run-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (ok, stdout, stderr) = qms(&[
        "run",
        &paper(),
        "--controller",
        "ric",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("| RIC | completed | plant |"), "{stdout}");
    let csv = std::fs::read_to_string(dir.join("ric.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("time_s,x_desired_m,x_m,"));
    assert!(
        header.contains("rotor4_speed_rad_s")
            && header.contains("sat_rotors")
            && header.contains("payload_kg")
    );
    // The header, then t = 0, 0.01, ..., 100 s.
    assert_eq!(csv.lines().count(), 1 + 10_001);
    for f in ["fig3.png", "fig4.png"] {
        let bytes = std::fs::read(dir.join(f)).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        assert!(bytes.len() > 50_000);
    }
    for f in ["fig3.svg", "fig4.svg"] {
        let text = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(text.contains("<svg") && text.contains("time (s)"));
        labels_inside(&text, f);
    }
    // No disturbance, no disturbance figure.
    assert!(!dir.join("disturbances.png").exists());
    assert!(
        std::fs::read_to_string(dir.join("metrics.md"))
            .unwrap()
            .contains("## RIC")
    );
    assert!(
        std::fs::read_to_string(dir.join("metrics.json"))
            .unwrap()
            .contains("\"hold_ee_position_error_max_m\"")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_scenario_and_bad_controller_fail_clearly() {
    let dir = std::env::temp_dir().join(format!("qms-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "duration_s = 10.0\n[[waypoints]]\nstart_s = 1.0\nend_s = 2.0\nee_position_m = [0.0, 0.0, 0.8]\ngripper_rpy_rad = [0.0, 2.5, 0.0]\n").unwrap();
    let (ok, _, stderr) = qms(&["run", bad.to_str().unwrap(), "--no-files"]);
    assert!(!ok);
    assert!(
        stderr.contains(
            "bad.toml:6: field `waypoints[0].gripper_rpy_rad`: the pose is not reachable"
        ),
        "{stderr}"
    );
    let (ok, _, stderr) = qms(&["run", &paper(), "--controller", "lqr", "--no-files"]);
    assert!(!ok);
    assert!(stderr.contains("unknown controller `lqr`"), "{stderr}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_screenshot_flags_are_checked_before_any_window_opens() {
    // Out of range: clap names the flag and the range.
    let (ok, _, err) = qms(&["--screenshot", "x.png", "--frames", "0"]);
    assert!(!ok);
    assert!(
        err.contains("--frames") && err.contains("1..=100000"),
        "{err}"
    );
    // --frames alone needs --screenshot.
    let (ok, _, err) = qms(&["--frames", "5"]);
    assert!(!ok);
    assert!(err.contains("--screenshot"), "{err}");
    // The screenshot is the app's: with a subcommand it is refused, and nothing runs.
    let (ok, out, err) = qms(&["--screenshot", "x.png", "params"]);
    assert!(!ok);
    assert!(out.is_empty(), "{out}");
    assert!(
        err.contains(
            "--screenshot, --compare, --robustness, --identification, --link and --recording are for the app"
        ),
        "{err}"
    );
    let (ok, _, err) = qms(&["--compare", "params"]);
    assert!(!ok && err.contains("are for the app"), "{err}");
    let (ok, out, err) = qms(&["--robustness", "params"]);
    assert!(
        !ok && out.is_empty() && err.contains("are for the app"),
        "{err}"
    );
}

/// A disturbed run also draws the wind, the external force and the rotors over time.
#[test]
fn a_disturbed_run_writes_the_disturbance_figure() {
    let dir = std::env::temp_dir().join(format!("qms-disturbed-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("windy.toml");
    std::fs::write(
        &file,
        "duration_s = 6.0\n[disturbances.wind]\nmean_m_s = [2.0, 0.0, 0.0]\nturbulence = \"light\"\n\
         [[disturbances.pushes]]\nstart_s = 2.0\nduration_s = 0.5\nforce_n = [0.0, 1.5, 0.0]\n\
         [[disturbances.faults]]\nrotor = 4\neffectiveness = 0.9\nstart_s = 3.0\n",
    )
    .unwrap();
    let out = dir.join("out");
    let (ok, _, stderr) = qms(&[
        "run",
        file.to_str().unwrap(),
        "--controller",
        "ric",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    let bytes = std::fs::read(out.join("disturbances.png")).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let svg = std::fs::read_to_string(out.join("disturbances.svg")).unwrap();
    for label in ["wind x", "external force y", "weakest rotor"] {
        assert!(svg.contains(label), "{label}");
    }
    let csv = std::fs::read_to_string(out.join("ric.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|c| *c == name).unwrap();
    let (push_y, rotor4) = (col("push_y_n"), col("rotor4_effectiveness"));
    for line in csv.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let t = v[0];
        let pushing = (2.0..2.5).contains(&t);
        assert_eq!(v[push_y], if pushing { 1.5 } else { 0.0 }, "t = {t}");
        assert_eq!(v[rotor4], if t >= 3.0 { 0.9 } else { 1.0 }, "t = {t}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `qms bench` times the run the wasm benchmark times and reports it as JSON; a bad
/// controller is named.
#[test]
fn qms_bench_times_the_closed_loop_and_names_a_bad_controller() {
    let quick = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/quick-pick.toml");
    let quick = quick.to_str().unwrap();
    let (ok, stdout, stderr) = common::qms(&["bench", quick, "--repeats", "2", "--json"]);
    assert!(ok, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["controller"], "ric");
    assert_eq!(v["plant_steps_per_run"], 20_000);
    let runs = v["runs_ms"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    let min = v["min_ms"].as_f64().unwrap();
    let median = v["median_ms"].as_f64().unwrap();
    assert!(min > 0.0 && min <= median, "{v}");
    assert!(runs.iter().all(|r| r.as_f64().unwrap() >= min));
    let (ok, _, stderr) = common::qms(&["bench", "--controller", "lqr"]);
    assert!(!ok);
    assert!(stderr.contains("unknown controller `lqr`"), "{stderr}");
    let (ok, _, stderr) = common::qms(&["bench", "--repeats", "0"]);
    assert!(!ok);
    assert!(stderr.contains("--repeats"), "{stderr}");
}

#[test]
fn qms_link_prints_a_link_that_qms_run_link_replays_and_bad_links_are_refused() {
    // The paper scenario opened at the pick (15 s).
    let (ok, link, err) = qms(&["link", "--at", "15"]);
    assert!(ok, "{err}");
    let link = link.trim();
    assert!(link.starts_with("http://127.0.0.1:8080/#run="), "{link}");
    // The user guide's link to the pick is this one (the same inputs give the same bytes).
    let page = std::fs::read_to_string("docs/timeline.md").unwrap();
    assert!(
        page.contains(link),
        "docs/timeline.md's link to the pick is not `qms link --at 15`'s"
    );
    let dir = std::env::temp_dir().join(format!("qms-cli-link-{}", std::process::id()));
    let (ok, out, err) = qms(&["run", "--link", link, "--out", dir.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.contains("shown instant t = 15.00 s"), "{out}");
    let csv = std::fs::read_to_string(dir.join("link.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 750, "a row every 20 ms to 15 s");
    for fig in ["fig3.png", "fig3.svg", "fig4.png", "fig4.svg"] {
        assert!(dir.join(fig).is_file(), "{fig} not written");
    }
    // The same rows as `qms run` of the paper scenario (every other one of its 10 ms rows).
    let (ok, _, err) = qms(&[
        "run",
        "assets/scenarios/paper.toml",
        "--out",
        dir.join("paper").to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let paper = std::fs::read_to_string(dir.join("paper").join("ric.csv")).unwrap();
    let paper_rows: Vec<&str> = paper.lines().skip(1).step_by(2).take(750).collect();
    let link_rows: Vec<&str> = csv.lines().skip(1).collect();
    assert!(
        paper_rows == link_rows,
        "the link's run is not the paper run"
    );
    // `--json` changes no run: the same replay, said as one JSON object.
    let (ok, out, err) = qms(&["run", "--link", link, "--no-files", "--json"]);
    assert!(ok, "{err}");
    let said: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    assert_eq!(said["at_step"], 15_000, "{said}");
    assert_eq!(said["rows"], 750, "{said}");
    assert_eq!(said["controller"], "ric", "{said}");
    assert_eq!(said["status"]["status"], "running", "{said}");
    // Refused, each with what is wrong, and nothing written.
    let (ok, _, err) = qms(&["run", "--link", &link[..link.len() - 9], "--no-files"]);
    assert!(!ok && err.contains("damaged"), "{err}");
    let (ok, _, err) = qms(&["run", "--link", "https://example.org/", "--no-files"]);
    assert!(!ok && err.contains("not a QMS link"), "{err}");
    let (ok, _, err) = qms(&["run", "--link", link, "--wind", "1,0,0", "--no-files"]);
    assert!(
        !ok && err.contains("--wind: a link or a recording replays the run"),
        "{err}"
    );
    let (ok, _, err) = qms(&["run"]);
    assert!(!ok && err.contains("<SCENARIO>"), "{err}");
    let (ok, _, err) = qms(&["--link", "https://example.org/#run=AAAA"]);
    assert!(!ok && err.contains("--link: the link"), "{err}");
    let (ok, _, err) = qms(&["link", "--at=-1"]);
    assert!(!ok && err.contains("--at"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}

/// Every text of an SVG figure lies within its width (the last tick label of the time axis,
/// "100.0", centred on the plot's right edge, was cut): a label's extent is estimated at
/// 0.55 of its font size per character (a sans-serif digit), on the side its anchor puts it.
fn labels_inside(svg: &str, name: &str) {
    let attr = |tag: &str, key: &str| -> Option<String> {
        let at = tag.find(&format!(" {key}=\""))? + key.len() + 3;
        Some(tag[at..].split('"').next()?.to_owned())
    };
    let width: f64 = attr(&svg[svg.find("<svg").unwrap()..], "width")
        .unwrap()
        .parse()
        .unwrap();
    let mut checked = 0;
    let mut last_tick = false;
    for part in svg.split("<text").skip(1) {
        let (tag, rest) = part.split_once('>').unwrap();
        let label = rest.split("</text>").next().unwrap().trim();
        let x: f64 = attr(tag, "x").unwrap().parse().unwrap();
        let size: f64 = attr(tag, "font-size").unwrap().parse().unwrap();
        let extent = label.chars().count() as f64 * size * 0.55;
        let right = match attr(tag, "text-anchor").as_deref() {
            Some("middle") => x + extent / 2.0,
            Some("end") => x,
            _ => x + extent,
        };
        assert!(
            right <= width,
            "{name}: the label `{label}` reaches x = {right:.0}, past the figure's width {width}"
        );
        last_tick |= label == "100.0" || label == "100";
        checked += 1;
    }
    assert!(
        checked > 20 && last_tick,
        "{name}: {checked} labels, the last tick among them: {last_tick}"
    );
}
