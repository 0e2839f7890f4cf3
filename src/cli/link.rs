//! `qms run --link URL` / `qms run --recording FILE`: a recorded interactive run replayed
//! headless, its CSV (the same bytes as the app's "export the run") and the figures `qms run`
//! draws (Fig. 3, Fig. 4, and the disturbances' when it had any); and `qms link`:
//! the share link of a recording file, or of the built-in paper scenario run to an instant.

use crate::timeline::link;
use crate::timeline::recording::{Recording, ScenarioSource};
use std::path::{Path, PathBuf};

/// The recording of a link or a file.
pub fn load(link_text: Option<&str>, file: Option<&Path>) -> Result<Recording, String> {
    match (link_text, file) {
        (Some(text), _) => link::decode(text).map_err(|e| format!("--link: {e}")),
        (None, Some(path)) => {
            let bytes = std::fs::read(path)
                .map_err(|e| format!("{}: cannot read the file: {e}", path.display()))?;
            Recording::from_json(&bytes).map_err(|e| format!("{}: {e}", path.display()))
        }
        (None, None) => Err("give --link URL or --recording FILE".into()),
    }
}

/// Replay `recording` to its instant and write `DIR/link.csv` and the figures (unless
/// `no_files`); print what was done, as text or (`json`) as one JSON object.
pub fn run(recording: &Recording, out: &Path, no_files: bool, json: bool) -> Result<(), String> {
    // The whole recording replays (its end checked), then the run to its instant.
    recording.replay().map_err(|e| e.to_string())?;
    let run = recording.run_samples().map_err(|e| e.to_string())?;
    let csv = run.csv().map_err(|e| e.to_string())?;
    let session = &run.session;
    let rows = csv.lines().count().saturating_sub(1);
    let dt = session.focused().sim.plant_dt_s;
    let scenario = match &recording.scenario {
        ScenarioSource::Builtin(name) => format!("the built-in `{name}` scenario"),
        ScenarioSource::Toml(_) => "the scenario in the recording".into(),
    };
    let mut said = serde_json::json!({
        "inputs": recording.journal.len(),
        "end_step": recording.end_step,
        "at_step": recording.at_step,
        "plant_dt_s": dt,
        "scenario": scenario,
        "controller": session.focused().kind.name(),
        "status": session.focused().state.plant.status,
        "rows": rows,
    });
    if !json {
        println!(
            "replayed {} input(s) of a {:.2} s run on {scenario}; shown instant t = {:.2} s",
            recording.journal.len(),
            recording.end_step as f64 * dt,
            recording.at_step as f64 * dt
        );
    }
    if no_files {
        if json {
            println!("{said}");
        }
        return Ok(());
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let path = out.join("link.csv");
    crate::output::write_atomically(&path, csv.as_bytes())
        .map_err(|e| format!("{}: {e}", path.display()))?;
    said["csv"] = path.display().to_string().into();
    if !json {
        println!(
            "wrote {} ({rows} rows, t = 0 to the shown instant)",
            path.display()
        );
    }
    if run.samples.len() >= 2 {
        let name = format!(
            "{} (a recorded run, to t = {:.2} s)",
            session.scenario.file.name,
            recording.at_step as f64 * dt
        );
        let figures = crate::figures::write_sample_figures(
            out,
            &name,
            session.focused().kind,
            run.samples.iter(),
            &run.events,
            run.air,
        )?;
        if json {
            said["figures"] = figures.into();
        } else {
            println!("{figures}");
        }
    }
    if json {
        println!("{said}");
    }
    Ok(())
}

#[derive(clap::Args, Debug)]
pub struct LinkArgs {
    /// A recording file (`*.qms.json`, saved by the app). Default: the built-in paper
    /// scenario without inputs, run to `--at`.
    #[arg(long, value_name = "FILE")]
    recording: Option<PathBuf>,
    /// The instant to open at, s (default: the recording's own; the paper's pick is at 15 s).
    #[arg(long, value_name = "SECONDS")]
    at: Option<f64>,
    /// The web app's address the link points to.
    #[arg(long, value_name = "URL", default_value = link::DEFAULT_BASE_URL)]
    base: String,
}

/// `qms link`.
pub fn link_command(args: &LinkArgs) -> Result<(), String> {
    let recording = args
        .recording
        .as_deref()
        .map(|p| load(None, Some(p)))
        .transpose()?;
    let dt = match &recording {
        Some(r) => {
            r.scenario()
                .map_err(|e| e.to_string())?
                .file
                .rates
                .plant_dt_s
        }
        None => crate::scenario::Scenario::paper().file.rates.plant_dt_s,
    };
    let step_of = |t: f64| -> Result<u64, String> {
        if !(t.is_finite() && t >= 0.0) {
            return Err(format!("--at: must be a time in s, at least 0, got {t}"));
        }
        Ok((t / dt).round() as u64)
    };
    let mut recording = match recording {
        Some(r) => r,
        None => {
            let at = step_of(args.at.unwrap_or(15.0))?;
            Recording {
                qms_recording: crate::timeline::recording::RECORDING_VERSION,
                scenario: ScenarioSource::Builtin("paper".into()),
                end_step: at,
                at_step: at,
                view: None,
                journal: Vec::new(),
            }
        }
    };
    if let (Some(t), Some(_)) = (args.at, &args.recording) {
        recording.at_step = step_of(t)?;
    }
    recording
        .check(dt)
        .map_err(|e| format!("the recording: {e}"))?;
    println!("{}", link::link(&args.base, &recording));
    Ok(())
}
