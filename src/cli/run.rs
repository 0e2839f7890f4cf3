//! `qms run`: a scenario headless with one controller or all, the disturbance flags applied,
//! streamed: a CSV per controller written as it goes, the metrics computed online, the
//! paper's figures from a decimated trace; or a share link or recording replayed.

use super::disturbance_flags::DisturbanceFlags;
use super::link;
use crate::control::ControllerKind;
use crate::plant::SimStatus;
use crate::scenario::{Scenario, ScenarioFile};
use std::io::BufWriter;
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub(super) struct RunArgs {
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
    /// ric, fmrlc, dflc, se3, pid or all (default: the scenario's `controller`).
    #[arg(long)]
    controller: Option<String>,
    /// The vehicle (a built-in's name, a URDF or a vehicle file; default the scenario's, else
    /// the paper's). Closed-loop runs fly the paper's vehicle only in this version: `paper`,
    /// or its file, flies the same bytes as the default; another vehicle is refused.
    #[arg(long, value_name = "FILE|NAME")]
    vehicle: Option<String>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "qms-out")]
    out: PathBuf,
    /// Write nothing; print only the metrics summary.
    #[arg(long)]
    no_files: bool,
    /// Print the metrics as JSON (with `--link` or `--recording`: what the replay did, as one
    /// JSON object)
    #[arg(long)]
    json: bool,
    /// Give the controller's mixer the coefficients identified in FILE (`qms identify
    /// --json` output, all four rotors); the plant keeps its own.
    #[arg(long, value_name = "FILE")]
    mixer_from: Option<PathBuf>,
    /// The disturbances, added to the scenario's.
    #[command(flatten)]
    disturbances: DisturbanceFlags,
}

/// The scenario file with the command line's disturbances written into it, checked once. A
/// problem of the file itself is reported at its line; one the flags made, as theirs.
fn load_scenario(path: &Path, flags: &DisturbanceFlags) -> Result<Scenario, String> {
    if flags.given().is_empty() {
        return Scenario::load(path).map_err(|e| e.to_string());
    }
    let text = crate::input::read_text(path).map_err(|e| e.to_string())?;
    let mut file = ScenarioFile::parse(&text, Some(path)).map_err(|e| e.to_string())?;
    flags.apply(file.disturbances_mut())?;
    Scenario::check(file).map_err(|e| match Scenario::from_toml_str(&text, Some(path)) {
        Err(own) => own.to_string(),
        Ok(_) => format!("with the command line's disturbances: {e}"),
    })
}

pub(super) fn run_command(args: &RunArgs) -> Result<(), String> {
    if args.link.is_some() || args.recording.is_some() {
        let mut refused = args.disturbances.given();
        for (flag, given) in [
            ("--controller", args.controller.is_some()),
            ("--vehicle", args.vehicle.is_some()),
            ("--mixer-from", args.mixer_from.is_some()),
        ] {
            if given {
                refused.insert(0, flag);
            }
        }
        if let Some(flag) = refused.first() {
            return Err(format!(
                "{flag}: a link or a recording replays the run as it was recorded; leave it out"
            ));
        }
        let recording = link::load(args.link.as_deref(), args.recording.as_deref())?;
        return link::run(&recording, &args.out, args.no_files, args.json);
    }
    if let Some(v) = &args.vehicle {
        crate::vehicle::check_closed_loop_named(v).map_err(|e| format!("--vehicle: {e}"))?;
    }
    let scenario_path = args
        .scenario
        .as_deref()
        .ok_or("give a scenario file, --link URL or --recording FILE")?;
    let scenario = load_scenario(scenario_path, &args.disturbances)?;
    let kinds: Vec<ControllerKind> = match args.controller.as_deref() {
        None => vec![scenario.controller],
        Some("all") => ControllerKind::all(),
        Some(name) => vec![ControllerKind::parse(name).ok_or_else(|| {
            format!(
                "--controller: unknown controller `{name}` (allowed: {}, all)",
                ControllerKind::names()
            )
        })?],
    };
    let mixer = match &args.mixer_from {
        None => None,
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("{}: cannot read the file: {e}", path.display()))?;
            let report: crate::identification::IdentifyReport = serde_json::from_str(&text)
                .map_err(|e| {
                    format!(
                        "{}: not a `qms identify --json` report: {e}",
                        path.display()
                    )
                })?;
            let (kf, km) = report
                .mixer_coefficients()
                .map_err(|e| format!("{}: {e}", path.display()))?;
            Some(crate::scenario::MixerOverride {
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
        crate::output::create_folder(&args.out)?;
    }
    // Each run streams: its CSV is written as it goes, its metrics computed online, and only
    // the figures' decimated trace is kept (nothing at all with --no-files).
    let planned = scenario.total_steps().div_ceil(scenario.log_every()) + 1;
    let mut metrics = Vec::new();
    let mut traces = Vec::new();
    let mut outcomes = Vec::new();
    for kind in kinds {
        let sim = scenario.simulation(kind, mixer.as_ref());
        let mut acc = crate::run::MetricsAccumulator::new(&scenario);
        let outcome = if args.no_files {
            crate::run::run_with(&sim, true, &mut acc)
        } else {
            let path = args.out.join(format!("{}.csv", kind.name()));
            let mut csv = StreamedFile::create(&path, &scenario)?;
            let mut trace = crate::run::FigureTrace::new(kind, planned);
            let outcome = {
                let mut fan = crate::run::Fanout {
                    recorders: vec![&mut acc, &mut trace, &mut csv.recorder],
                };
                crate::run::run_with(&sim, true, &mut fan)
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
    let markdown = crate::run::metrics_markdown(&name, &metrics);
    let json = serde_json::to_string_pretty(&metrics).map_err(|e| e.to_string())?;
    if !args.no_files {
        let write = |file: &str, bytes: &[u8]| crate::output::write_into(&args.out, file, bytes);
        write("metrics.md", markdown.as_bytes())?;
        write("metrics.json", json.as_bytes())?;
        let disturbed = scenario.disturbances.is_some();
        crate::figures::write_figures(&args.out, &name, &traces, disturbed)?;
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
        let (what, time_s, reason) = match &r.status {
            SimStatus::Running => continue,
            SimStatus::Crashed { time_s, reason } => ("crashed", time_s, reason),
            SimStatus::Diverged { time_s, reason } => ("diverged", time_s, reason),
        };
        eprintln!(
            "qms: {} {what} at {time_s:.3} s: {reason}",
            r.kind.name().to_uppercase()
        );
    }
    Ok(())
}

/// A CSV file written as a run goes: into `NAME.part` beside it (buffered), renamed to its
/// name once complete, so an interrupted or failed run never leaves a truncated file under the
/// real name.
struct StreamedFile {
    path: PathBuf,
    part: PathBuf,
    recorder: crate::run::CsvRecorder<BufWriter<std::fs::File>>,
}

impl StreamedFile {
    fn create(
        path: &std::path::Path,
        scenario: &crate::scenario::Scenario,
    ) -> Result<Self, String> {
        let mut part = path.as_os_str().to_owned();
        part.push(".part");
        let part = PathBuf::from(part);
        let file = std::fs::File::create(&part)
            .map_err(|e| format!("{}: cannot create the file: {e}", part.display()))?;
        Ok(Self {
            path: path.to_owned(),
            recorder: crate::run::CsvRecorder::for_scenario(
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
