//! The `qms` command line (native only): the app without a subcommand, headless runs,
//! identification and the JSON-lines services.

mod bench;
mod link;
mod sweep;

use clap::{Parser, Subcommand};
use qms::jsonl::{Service, serve};
use qms::{Params, Plant};
use std::io::{BufReader, BufWriter};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser, Debug)]
#[command(
    name = "qms",
    version,
    about = "QMS: quadrotor manipulation system simulator (headless)"
)]
struct Cli {
    /// Without a subcommand, `qms` opens the interactive app on the paper scenario.
    #[command(subcommand)]
    command: Option<Command>,
    /// App only: after `--frames` frames, save a screenshot of the window to this PNG file
    /// (and the app's state as JSON beside it, same name with .json), then exit.
    #[arg(long, value_name = "PNG")]
    screenshot: Option<PathBuf>,
    /// App only: frames to draw before the screenshot (1 to 100000).
    #[arg(long, value_name = "N", default_value_t = 60, requires = "screenshot",
          value_parser = clap::value_parser!(u64).range(1..=100_000))]
    frames: u64,
    /// App only: start in compare mode (RIC, FMRLC and the direct fuzzy controller side by
    /// side in the same world).
    #[arg(long)]
    compare: bool,
    /// App only: open the Robustness window with its default sweep running (payload mass 0
    /// to 0.4 kg, the three controllers) in the background.
    #[arg(long)]
    robustness: bool,
    /// App only: open the Identification window with the virtual test stand's default
    /// experiment on rotor 1 run and fitted.
    #[arg(long)]
    identification: bool,
    /// App only: open a share link (the URL the app's "copy link" gives, or its `#run=...`
    /// part): the recorded run replayed, shown at the link's instant.
    #[arg(long, value_name = "URL", conflicts_with = "recording")]
    link: Option<String>,
    /// App only: open a recording file (`*.qms.json`, saved by the app's timeline).
    #[arg(long, value_name = "FILE")]
    recording: Option<PathBuf>,
}

#[derive(clap::Args, Debug)]
struct ParamsArg {
    /// Plant parameter file (TOML; see assets/params.toml). Default: Table 1 of the paper.
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Forward kinematics, JSON lines on stdin: {"q":[8 numbers]} ->
    /// {"position","rotation","gripper_rpy","euler_zyx"}.
    Fk(ParamsArg),
    /// Inverse kinematics, JSON lines on stdin: {"position":[3],"rotation":[[3],[3],[3]]} or
    /// {"position":[3],"gripper_rpy":[3]}, optional "psi_hint" -> {"case","solutions","chosen"}.
    Ik(ParamsArg),
    /// Forward dynamics, JSON lines on stdin: {"q":[8],"dq":[8],"rotor_speeds_rad_s":[4],
    /// "joint_torques_nm":[2],"payload_kg":0.0} -> {"ddq":[8]}.
    Dynamics(ParamsArg),
    /// Print the parameters (the defaults, or FILE after validating it) as TOML.
    Params(ParamsArg),
    /// Run a scenario headless: CSV per controller, the paper's Fig. 3 and Fig. 4 (PNG, SVG),
    /// a metrics table (Markdown, JSON).
    Run(Box<RunArgs>),
    /// Identify rotor coefficients KF, KM (the paper's section 4): run the virtual test stand
    /// for one or all rotors, or fit measured data from a CSV file.
    Identify(IdentifyArgs),
    /// Robustness sweep: run a scenario over a grid or Monte Carlo samples of payload mass,
    /// wind, turbulence, noise, delay, rotor faults, gain scale... with several controllers
    /// and seeds, in parallel; runs.csv, summary.json, summary.md and figures. `qms sweep
    /// merge DIR...` joins the folders of `--shard` runs.
    Sweep(sweep::SweepArgs),
    /// Time the closed loop: the scenario (default: the paper's) with one controller, metrics
    /// computed online, nothing kept; one warm-up run, then the median and minimum over
    /// `--repeats` runs (the run the wasm benchmark times in Node and in the page).
    Bench(bench::BenchArgs),
    /// Print a share link: of a recording file (`--recording`), or of the built-in paper
    /// scenario run to an instant (`--at`, default 15 s: the pick), for the web app at
    /// `--base`.
    Link(link::LinkArgs),
}

#[derive(clap::Args, Debug)]
struct IdentifyArgs {
    /// Rotor 1, 2, 3, 4 or `all` (default: all on the test stand). With --csv, the rotor the
    /// data belongs to (default: rotor 1, said on stderr).
    #[arg(long)]
    rotor: Option<String>,
    /// Fit measured data (`speed_rad_s,thrust_n,moment_nm`) instead of running the stand.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    #[command(flatten)]
    params: ParamsArg,
    /// First speed, rad/s.
    #[arg(long, default_value_t = 100.0)]
    from: f64,
    /// Last speed, rad/s.
    #[arg(long, default_value_t = 800.0)]
    to: f64,
    /// Speed step, rad/s.
    #[arg(long, default_value_t = 50.0)]
    step: f64,
    /// Time at each speed, s.
    #[arg(long, default_value_t = 2.0)]
    dwell: f64,
    /// Time discarded at the start of each step while the motor settles, s.
    #[arg(long, default_value_t = 0.2)]
    settle: f64,
    /// Thrust noise standard deviation, N.
    #[arg(long, default_value_t = 0.05)]
    thrust_noise: f64,
    /// Moment noise standard deviation, N m.
    #[arg(long, default_value_t = 0.002)]
    moment_noise: f64,
    /// Thrust sensor bias, N.
    #[arg(long, default_value_t = 0.0)]
    thrust_bias: f64,
    /// Moment sensor bias, N m.
    #[arg(long, default_value_t = 0.0)]
    moment_bias: f64,
    /// Sensor sample rate, Hz.
    #[arg(long, default_value_t = 1000.0)]
    rate: f64,
    /// Noise seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Rotor speeds follow commands instantly (no motor lag, nothing to settle).
    #[arg(long)]
    no_lag: bool,
    /// Output folder for the data CSV and the figures.
    #[arg(long, default_value = "qms-identify")]
    out: PathBuf,
    /// Write nothing; print only the table (or JSON).
    #[arg(long)]
    no_files: bool,
    /// Print the report as JSON (`qms run --mixer-from` reads it).
    #[arg(long)]
    json: bool,
}

fn identify_command(args: &IdentifyArgs) -> Result<(), String> {
    use qms::identification::{
        IdentifyReport, RotorReport, SensorModel, SpeedSchedule, TestStand, fit_rotor, load_csv,
        points_to_csv, samples_to_csv,
    };
    let plant = load_plant(&args.params)?;
    let rotor_arg = match (&args.rotor, &args.csv) {
        (Some(r), _) => r.as_str(),
        (None, Some(csv)) => {
            eprintln!(
                "qms identify: {} is fitted as rotor 1's data (--rotor N names another)",
                csv.display()
            );
            "1"
        }
        (None, None) => "all",
    };
    let rotors: Vec<usize> = match rotor_arg {
        "all" => vec![1, 2, 3, 4],
        r => match r.parse::<usize>() {
            Ok(n) if (1..=4).contains(&n) => vec![n],
            _ => return Err(format!("--rotor: must be 1, 2, 3, 4 or all, got `{r}`")),
        },
    };
    if !args.no_files {
        create_out(&args.out)?;
    }
    let write = |file: &str, bytes: &[u8]| write_out(&args.out, file, bytes);
    let mut report = IdentifyReport { rotors: Vec::new() };
    if let Some(csv) = &args.csv {
        if rotors.len() != 1 {
            return Err("--csv holds one rotor's data: give --rotor 1, 2, 3 or 4".into());
        }
        let points = load_csv(csv)?;
        let fit = fit_rotor(&points).map_err(|e| format!("{}: {e}", csv.display()))?;
        let rotor = rotors[0];
        if !args.no_files {
            let stem = format!("rotor{rotor}_fit");
            qms::figures::write_identification_figure(
                &args.out,
                &stem,
                &format!("Rotor {rotor}: fit of {}", csv.display()),
                &points,
                &fit,
            )?;
        }
        report
            .rotors
            .push(RotorReport::new(rotor, &fit, None, points.len()));
    } else {
        let schedule = SpeedSchedule {
            from_rad_s: args.from,
            to_rad_s: args.to,
            step_rad_s: args.step,
            dwell_s: args.dwell,
            settle_s: args.settle,
        };
        for rotor in rotors {
            let sensor = SensorModel {
                thrust_noise_sd_n: args.thrust_noise,
                moment_noise_sd_nm: args.moment_noise,
                thrust_bias_n: args.thrust_bias,
                moment_bias_nm: args.moment_bias,
                sample_rate_hz: args.rate,
                seed: args.seed,
            };
            let stand = TestStand::new(plant.params(), rotor, schedule, sensor, !args.no_lag)?;
            let state = stand.run();
            let fit = fit_rotor(&state.points).map_err(|e| e.to_string())?;
            if !args.no_files {
                write(
                    &format!("rotor{rotor}_points.csv"),
                    points_to_csv(&state.points).as_bytes(),
                )?;
                write(
                    &format!("rotor{rotor}_samples.csv"),
                    samples_to_csv(&state.samples).as_bytes(),
                )?;
                qms::figures::write_identification_figure(
                    &args.out,
                    &format!("rotor{rotor}_fit"),
                    &format!(
                        "Rotor {rotor}: virtual test stand, {} steps",
                        state.points.len()
                    ),
                    &state.points,
                    &fit,
                )?;
            }
            report.rotors.push(RotorReport::new(
                rotor,
                &fit,
                Some((stand.kf, stand.km)),
                state.points.len(),
            ));
        }
    }
    let json = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
    if !args.no_files {
        write("identified.json", json.as_bytes())?;
        eprintln!(
            "qms: wrote {} (data CSV, figures, identified.json)",
            args.out.display()
        );
    }
    if args.json {
        println!("{json}");
    } else {
        print!("{}", report.table());
    }
    Ok(())
}

#[derive(clap::Args, Debug)]
struct RunArgs {
    /// The scenario file (TOML; assets/scenarios/paper.toml is the paper's).
    #[arg(required_unless_present_any = ["link", "recording"])]
    scenario: Option<PathBuf>,
    /// Replay a share link instead (the app's "copy link"): the recorded run from its start
    /// to the link's instant, written as `OUT/link.csv` (the same bytes as the app's "export
    /// the run"). The other flags of a run do not apply.
    #[arg(long, value_name = "URL", conflicts_with_all = ["scenario", "recording"])]
    link: Option<String>,
    /// Replay a recording file (`*.qms.json`) as `--link` does.
    #[arg(long, value_name = "FILE", conflicts_with = "scenario")]
    recording: Option<PathBuf>,
    /// ric, fmrlc, dflc or all (default: the scenario's `controller`).
    #[arg(long)]
    controller: Option<String>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "qms-out")]
    out: PathBuf,
    /// Write nothing; print only the metrics summary.
    #[arg(long)]
    no_files: bool,
    /// Print the metrics as JSON.
    #[arg(long)]
    json: bool,
    /// Give the controller's mixer the coefficients identified in FILE (`qms identify
    /// --json` output, all four rotors); the plant keeps its own.
    #[arg(long, value_name = "FILE")]
    mixer_from: Option<PathBuf>,
    /// Mean wind in the world frame, m/s, as X,Y,Z (for example `--wind 3,0,0`: towards +X);
    /// overrides the scenario's `[disturbances.wind] mean_m_s`. Turns drag on.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    wind: Option<String>,
    /// Dryden turbulence level (MIL-F-8785C low altitude): none, light, moderate, severe.
    #[arg(long, value_name = "LEVEL")]
    turbulence: Option<String>,
    /// Seed of the turbulence.
    #[arg(long, value_name = "N")]
    seed: Option<u64>,
    /// A 1-cosine gust, START:DURATION:VX,VY,VZ (s, s, peak m/s in the world frame; for example
    /// `--gust 30:2:0,4,0`). Repeatable; added to the scenario's gusts.
    #[arg(long, value_name = "T:D:VX,VY,VZ", allow_hyphen_values = true)]
    gust: Vec<String>,
    /// A push at the body origin, START:DURATION:FX,FY,FZ (s, s, N in the world frame; for
    /// example `--push 50:0.2:5,0,0`). Repeatable; added to the scenario's pushes.
    #[arg(long, value_name = "T:D:FX,FY,FZ", allow_hyphen_values = true)]
    push: Vec<String>,
    /// A push at the end effector (the gripper's point), START:DURATION:FX,FY,FZ as for
    /// `--push`. Repeatable.
    #[arg(long, value_name = "T:D:FX,FY,FZ", allow_hyphen_values = true)]
    push_ee: Vec<String>,
    /// A rotor fault, ROTOR:EFFECTIVENESS@START (rotor 1-4, the fraction of thrust and drag
    /// moment left in [0, 1], from START s; for example `--fault 2:0.8@40`, or `--fault 3:0@20`
    /// for a total failure). Repeatable; added to the scenario's faults.
    #[arg(long, value_name = "R:E@T")]
    fault: Vec<String>,
    /// Sensor noise on what the controller sees: a preset (`none`, `mocap`: RotorPy's motion
    /// capture, 3.5 mm and 0.2 deg at 100 Hz) optionally scaled, `mocap*2`.
    #[arg(long, value_name = "PRESET[*SCALE]")]
    noise: Option<String>,
    /// Seed of the sensor noise.
    #[arg(long, value_name = "N")]
    noise_seed: Option<u64>,
    /// Measurement delay, ms (a whole number of plant steps).
    #[arg(long, value_name = "MS")]
    delay_ms: Option<f64>,
    /// The payload mass the controller assumes while carrying (adds its weight to the Z
    /// feed-forward), kg.
    #[arg(long, value_name = "KG")]
    controller_payload_kg: Option<f64>,
    /// The plant's true masses over the nominal ones the controller uses.
    #[arg(long, value_name = "K")]
    mass_scale: Option<f64>,
    /// The plant's true body inertia over the nominal one.
    #[arg(long, value_name = "K")]
    inertia_scale: Option<f64>,
}

/// `ROTOR:EFFECTIVENESS@START`.
fn parse_fault(text: &str) -> Result<qms::disturbance::RotorFault, String> {
    let bad = || {
        format!("--fault: expected ROTOR:EFFECTIVENESS@START (for example 2:0.8@40), got `{text}`")
    };
    let (rotor, rest) = text.split_once(':').ok_or_else(bad)?;
    let (e, t) = rest.split_once('@').ok_or_else(bad)?;
    Ok(qms::disturbance::RotorFault {
        rotor: rotor.trim().parse().map_err(|_| bad())?,
        effectiveness: e.trim().parse().map_err(|_| bad())?,
        start_s: t.trim().parse().map_err(|_| bad())?,
    })
}

/// `PRESET` or `PRESET*SCALE`.
fn parse_noise(text: &str) -> Result<(String, Option<f64>), String> {
    match text.split_once('*') {
        None => Ok((text.trim().to_owned(), None)),
        Some((p, k)) => {
            let k: f64 = k.trim().parse().map_err(|_| {
                format!(
                    "--noise: expected PRESET or PRESET*SCALE (for example mocap*2), got `{text}`"
                )
            })?;
            Ok((p.trim().to_owned(), Some(k)))
        }
    }
}

/// Three comma-separated numbers.
fn parse_vec3(flag: &str, text: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let values: Vec<f64> = parts.iter().filter_map(|p| p.parse().ok()).collect();
    if parts.len() != 3 || values.len() != 3 || values.iter().any(|v| !v.is_finite()) {
        return Err(format!(
            "--{flag}: expected three finite numbers X,Y,Z, got `{text}`"
        ));
    }
    Ok([values[0], values[1], values[2]])
}

/// `START:DURATION:X,Y,Z`.
fn parse_timed_vec3(flag: &str, text: &str) -> Result<(f64, f64, [f64; 3]), String> {
    let mut it = text.splitn(3, ':');
    let (Some(a), Some(b), Some(c)) = (it.next(), it.next(), it.next()) else {
        return Err(format!(
            "--{flag}: expected START:DURATION:X,Y,Z, got `{text}`"
        ));
    };
    let num = |s: &str, what: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("--{flag}: {what} must be a number of seconds, got `{s}`"))
    };
    Ok((num(a, "START")?, num(b, "DURATION")?, parse_vec3(flag, c)?))
}

/// The scenario with the command line's disturbance flags applied (checked again).
fn apply_disturbance_flags(
    scenario: qms::scenario::Scenario,
    args: &RunArgs,
) -> Result<qms::scenario::Scenario, String> {
    use qms::disturbance::{
        DisturbancesFile, Gust, NoiseFile, Push, PushPoint, Uncertainty, WindFile,
    };
    let any = args.wind.is_some()
        || args.turbulence.is_some()
        || args.seed.is_some()
        || !args.gust.is_empty()
        || !args.push.is_empty()
        || !args.push_ee.is_empty()
        || !args.fault.is_empty()
        || args.noise.is_some()
        || args.noise_seed.is_some()
        || args.delay_ms.is_some()
        || args.controller_payload_kg.is_some()
        || args.mass_scale.is_some()
        || args.inertia_scale.is_some();
    if !any {
        return Ok(scenario);
    }
    let mut file = scenario.file;
    let d = file
        .disturbances
        .get_or_insert_with(DisturbancesFile::default);
    if args.wind.is_some() || args.turbulence.is_some() || args.seed.is_some() {
        let w = d.wind.get_or_insert_with(WindFile::default);
        if let Some(text) = &args.wind {
            w.mean_m_s = parse_vec3("wind", text)?;
        }
        if let Some(level) = &args.turbulence {
            w.turbulence = Some(level.clone());
            w.wind20_m_s = None;
        }
        if let Some(seed) = args.seed {
            w.seed = seed;
        }
    }
    for g in &args.gust {
        let (start_s, duration_s, peak_m_s) = parse_timed_vec3("gust", g)?;
        d.gusts.push(Gust {
            start_s,
            duration_s,
            peak_m_s,
        });
    }
    for (flag, texts, at) in [
        ("push", &args.push, PushPoint::Body),
        ("push-ee", &args.push_ee, PushPoint::EndEffector),
    ] {
        for p in texts {
            let (start_s, duration_s, force_n) = parse_timed_vec3(flag, p)?;
            d.pushes.push(Push {
                start_s,
                duration_s,
                force_n,
                moment_nm: [0.0; 3],
                at,
            });
        }
    }
    for f in &args.fault {
        d.faults.push(parse_fault(f)?);
    }
    if args.noise.is_some() || args.noise_seed.is_some() {
        let n = d.noise.get_or_insert_with(NoiseFile::default);
        if let Some(text) = &args.noise {
            let (preset, scale) = parse_noise(text)?;
            n.preset = Some(preset);
            n.scale = scale;
        }
        if let Some(seed) = args.noise_seed {
            n.seed = seed;
        }
    }
    if let Some(ms) = args.delay_ms {
        d.delay_ms = Some(ms);
    }
    if args.controller_payload_kg.is_some()
        || args.mass_scale.is_some()
        || args.inertia_scale.is_some()
    {
        let u = d.uncertainty.get_or_insert_with(Uncertainty::default);
        if let Some(v) = args.controller_payload_kg {
            u.controller_payload_kg = v;
        }
        if let Some(v) = args.mass_scale {
            u.mass_scale = v;
        }
        if let Some(v) = args.inertia_scale {
            u.inertia_scale = v;
        }
    }
    qms::scenario::Scenario::check(file).map_err(|e| {
        format!(
            "with the command line's disturbances: field `{}`: {}",
            e.field, e.message
        )
    })
}

fn run_command(args: &RunArgs) -> Result<(), String> {
    use qms::control::ControllerKind;
    use qms::scenario::Scenario;
    if args.link.is_some() || args.recording.is_some() {
        let flags = [
            ("--controller", args.controller.is_some()),
            ("--mixer-from", args.mixer_from.is_some()),
            ("--wind", args.wind.is_some()),
            ("--turbulence", args.turbulence.is_some()),
            ("--seed", args.seed.is_some()),
            ("--gust", !args.gust.is_empty()),
            ("--push", !args.push.is_empty()),
            ("--push-ee", !args.push_ee.is_empty()),
            ("--fault", !args.fault.is_empty()),
            ("--noise", args.noise.is_some()),
            ("--noise-seed", args.noise_seed.is_some()),
            ("--delay-ms", args.delay_ms.is_some()),
            (
                "--controller-payload-kg",
                args.controller_payload_kg.is_some(),
            ),
            ("--mass-scale", args.mass_scale.is_some()),
            ("--inertia-scale", args.inertia_scale.is_some()),
            ("--json", args.json),
        ];
        if let Some((flag, _)) = flags.iter().find(|(_, given)| *given) {
            return Err(format!(
                "{flag}: a link or a recording replays the run as it was recorded; leave it out"
            ));
        }
        let recording = link::load(args.link.as_deref(), args.recording.as_deref())?;
        return link::run(&recording, &args.out, args.no_files);
    }
    let scenario_path = args
        .scenario
        .as_deref()
        .ok_or("give a scenario file, --link URL or --recording FILE")?;
    let scenario = Scenario::load(scenario_path).map_err(|e| e.to_string())?;
    let scenario = apply_disturbance_flags(scenario, args)?;
    let kinds: Vec<ControllerKind> = match args.controller.as_deref() {
        None => vec![scenario.controller],
        Some("all") => ControllerKind::ALL.to_vec(),
        Some(name) => vec![ControllerKind::parse(name).ok_or_else(|| {
            format!("--controller: unknown controller `{name}` (allowed: ric, fmrlc, dflc, all)")
        })?],
    };
    let mixer = match &args.mixer_from {
        None => None,
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("{}: cannot read the file: {e}", path.display()))?;
            let report: qms::identification::IdentifyReport =
                serde_json::from_str(&text).map_err(|e| {
                    format!(
                        "{}: not a `qms identify --json` report: {e}",
                        path.display()
                    )
                })?;
            let (kf, km) = report
                .mixer_coefficients()
                .map_err(|e| format!("{}: {e}", path.display()))?;
            Some(qms::scenario::MixerOverride {
                thrust_coefficients_n_s2: kf,
                drag_coefficients_n_m_s2: km,
            })
        }
    };
    let name = if scenario.file.name.is_empty() {
        scenario_path.display().to_string()
    } else {
        scenario.file.name.clone()
    };
    if !args.no_files {
        create_out(&args.out)?;
    }
    // Each run streams: its CSV is written as it goes, its metrics computed online, and only
    // the figures' decimated trace is kept (nothing at all with --no-files).
    let planned = scenario.total_steps().div_ceil(scenario.log_every()) + 1;
    let mut metrics = Vec::new();
    let mut traces = Vec::new();
    let mut outcomes = Vec::new();
    for kind in kinds {
        let sim = scenario.simulation(kind, mixer.as_ref());
        let mut acc = qms::run::MetricsAccumulator::new(&scenario);
        let outcome = if args.no_files {
            qms::run::run_with(&sim, true, &mut acc)
        } else {
            let path = args.out.join(format!("{}.csv", kind.name()));
            let mut csv = StreamedFile::create(&path, &scenario)?;
            let mut trace = qms::run::FigureTrace::new(kind, planned);
            let outcome = {
                let mut fan = qms::run::Fanout {
                    recorders: vec![&mut acc, &mut trace, &mut csv.recorder],
                };
                qms::run::run_with(&sim, true, &mut fan)
            };
            csv.commit()?;
            traces.push(trace);
            outcome
        };
        metrics.push(acc.finish(
            kind,
            &outcome.status,
            &outcome.mixer_model,
            &outcome.compute,
        ));
        outcomes.push(outcome);
    }
    let markdown = qms::run::metrics_markdown(&name, &metrics);
    let json = serde_json::to_string_pretty(&metrics).map_err(|e| e.to_string())?;
    if !args.no_files {
        let write = |file: &str, bytes: &[u8]| write_out(&args.out, file, bytes);
        write("metrics.md", markdown.as_bytes())?;
        write("metrics.json", json.as_bytes())?;
        let disturbed = scenario.disturbances.is_some();
        qms::figures::write_figures(&args.out, &name, &traces, disturbed)?;
        eprintln!(
            "qms: wrote {} (CSV per controller, fig3/fig4{} PNG and SVG, metrics.md, metrics.json)",
            args.out.display(),
            if disturbed { "/disturbances" } else { "" }
        );
    }
    if args.json {
        println!("{json}");
    } else {
        print!("{markdown}");
    }
    for r in &outcomes {
        if !r.status.is_running() {
            eprintln!(
                "qms: the {} run stopped early: {:?}",
                r.kind.name(),
                r.status
            );
        }
    }
    Ok(())
}

/// A CSV file written as a run goes: into `NAME.part` beside it (buffered), renamed to its
/// name once complete, so an interrupted or failed run never leaves a truncated file under the
/// real name.
struct StreamedFile {
    path: PathBuf,
    part: PathBuf,
    recorder: qms::run::CsvRecorder<BufWriter<std::fs::File>>,
}

impl StreamedFile {
    fn create(path: &std::path::Path, scenario: &qms::scenario::Scenario) -> Result<Self, String> {
        let mut part = path.as_os_str().to_owned();
        part.push(".part");
        let part = PathBuf::from(part);
        let file = std::fs::File::create(&part)
            .map_err(|e| format!("{}: cannot create the file: {e}", part.display()))?;
        Ok(Self {
            path: path.to_owned(),
            recorder: qms::run::CsvRecorder::for_scenario(
                BufWriter::with_capacity(1 << 16, file),
                scenario,
            ),
            part,
        })
    }

    fn commit(self) -> Result<(), String> {
        let fail = |e: std::io::Error| {
            let _ = std::fs::remove_file(&self.part);
            format!("{}: cannot write the file: {e}", self.path.display())
        };
        let file = self
            .recorder
            .finish()
            .and_then(|w| w.into_inner().map_err(|e| e.into_error()))
            .map_err(fail)?;
        file.sync_all().map_err(fail)?;
        std::fs::rename(&self.part, &self.path).map_err(fail)
    }
}

/// Create an output folder, with an error naming it.
fn create_out(dir: &std::path::Path) -> Result<(), String> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("{}: cannot create the output folder: {e}", dir.display()))
}

/// Write one output file whole (through a temporary), with an error naming it.
fn write_out(dir: &std::path::Path, file: &str, bytes: &[u8]) -> Result<(), String> {
    let path = dir.join(file);
    qms::params::write_atomically(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// What the app opens with (the app's flags).
#[derive(Clone, Copy, Debug)]
#[cfg_attr(not(feature = "app"), allow(dead_code))]
struct StartWith {
    compare: bool,
    robustness: bool,
    identification: bool,
}

/// Open the native app (feature `app`), optionally to take one screenshot and exit.
#[cfg(feature = "app")]
fn run_app(
    screenshot: Option<(PathBuf, u64)>,
    start: StartWith,
    open: Option<qms::timeline::recording::Recording>,
) -> ExitCode {
    let options = eframe::NativeOptions {
        depth_buffer: 24,
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("QMS: quadrotor manipulation system")
            .with_inner_size([1400.0, 900.0]),
        ..Default::default()
    };
    let capture = screenshot.map(|(path, frames)| qms::app::capture::Capture::new(path, frames));
    let result = capture.as_ref().map(|c| c.result.clone());
    let started = eframe::run_native(
        "QMS",
        options,
        Box::new(move |cc| {
            let mut app = qms::app::QmsApp::new(cc);
            app.capture = capture;
            if start.compare {
                let _ = app.session.set_compare(&qms::control::ControllerKind::ALL);
            }
            if start.robustness {
                app.start_robustness();
            }
            if start.identification {
                app.start_identification();
            }
            if let Some(recording) = &open
                && let Err(e) = app.open_recording(recording)
            {
                app.notice = Some(format!("The recording was not opened: {e}"));
            }
            Ok(Box::new(app))
        }),
    );
    if let Err(e) = started {
        eprintln!("qms: the app could not start: {e}");
        return ExitCode::from(2);
    }
    let Some(result) = result else {
        return ExitCode::SUCCESS;
    };
    let outcome = result.lock().unwrap_or_else(|e| e.into_inner()).take();
    match outcome {
        Some(Ok(what)) => {
            println!("{what}");
            ExitCode::SUCCESS
        }
        Some(Err(e)) => {
            eprintln!("qms: screenshot failed: {e}");
            ExitCode::FAILURE
        }
        None => {
            eprintln!("qms: the window closed before the screenshot was taken");
            ExitCode::FAILURE
        }
    }
}

/// Without the app feature there is nothing to open.
#[cfg(not(feature = "app"))]
fn run_app(
    _screenshot: Option<(PathBuf, u64)>,
    _start: StartWith,
    _open: Option<qms::timeline::recording::Recording>,
) -> ExitCode {
    eprintln!("qms: built without the `app` feature; give a subcommand (see `qms --help`)");
    ExitCode::from(2)
}

fn load_plant(arg: &ParamsArg) -> Result<Plant, String> {
    let params = match &arg.params {
        Some(path) => Params::load(path).map_err(|e| e.to_string())?,
        None => Params::default(),
    };
    Plant::new(params).map_err(|errs| {
        errs.iter()
            .map(|e| format!("field `{}`: {}", e.field, e.message))
            .collect::<Vec<_>>()
            .join("\n")
    })
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let Some(command) = &cli.command else {
        let open = if cli.link.is_some() || cli.recording.is_some() {
            match link::load(cli.link.as_deref(), cli.recording.as_deref()) {
                Ok(r) => Some(r),
                Err(e) => {
                    eprintln!("qms: {e}");
                    return ExitCode::from(2);
                }
            }
        } else {
            None
        };
        let start = StartWith {
            compare: cli.compare,
            robustness: cli.robustness,
            identification: cli.identification,
        };
        return run_app(cli.screenshot.map(|p| (p, cli.frames)), start, open);
    };
    if cli.screenshot.is_some()
        || cli.compare
        || cli.robustness
        || cli.identification
        || cli.link.is_some()
        || cli.recording.is_some()
    {
        eprintln!(
            "qms: --screenshot, --compare, --robustness, --identification, --link and --recording are for the app; leave out the subcommand (qms run --link replays a link headless)"
        );
        return ExitCode::from(2);
    }
    if let Command::Sweep(args) = command {
        return match sweep::sweep_command(args) {
            Ok(false) => ExitCode::SUCCESS,
            Ok(true) => ExitCode::from(130),
            Err(e) => {
                eprintln!("qms: {e}");
                ExitCode::from(2)
            }
        };
    }
    let special = match command {
        Command::Run(args) => Some(run_command(args)),
        Command::Identify(args) => Some(identify_command(args)),
        Command::Bench(args) => Some(bench::bench_command(args)),
        Command::Link(args) => Some(link::link_command(args)),
        _ => None,
    };
    if let Some(result) = special {
        return match result {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("qms: {e}");
                ExitCode::from(2)
            }
        };
    }
    let (service, arg) = match command {
        Command::Fk(a) => (Service::Fk, a),
        Command::Ik(a) => (Service::Ik, a),
        Command::Dynamics(a) => (Service::Dynamics, a),
        Command::Run(_)
        | Command::Identify(_)
        | Command::Sweep(_)
        | Command::Bench(_)
        | Command::Link(_) => {
            unreachable!("handled above")
        }
        Command::Params(a) => {
            return match load_plant(a) {
                Ok(plant) => {
                    print!("{}", plant.params().to_toml_string());
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("qms: {e}");
                    ExitCode::from(2)
                }
            };
        }
    };
    let plant = match load_plant(arg) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("qms: {e}");
            return ExitCode::from(2);
        }
    };
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    match serve(
        service,
        &plant,
        BufReader::new(stdin.lock()),
        BufWriter::new(stdout.lock()),
    ) {
        Ok(0) => ExitCode::SUCCESS,
        Ok(n) => {
            eprintln!("qms: {n} line(s) failed");
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("qms: i/o error: {e}");
            ExitCode::from(2)
        }
    }
}
