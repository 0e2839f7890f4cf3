//! The `qms` command line (native only): the app without a subcommand, headless runs,
//! identification and the JSON-lines services.

mod app;
mod bench;
mod disturbance_flags;
mod identify;
mod link;
mod reference;
mod run;
mod sweep;
mod vehicle;

use app::{StartWith, run_app};
pub use reference::reference_markdown;

use crate::jsonl::{Service, serve};
use crate::{Params, Plant};
use clap::{Parser, Subcommand};
use std::io::{BufReader, BufWriter};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser, Debug)]
#[command(
    name = "qms",
    version,
    about = "QMS: quadrotor manipulation system simulator: the interactive app, or with a subcommand a headless run"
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
pub(crate) struct ParamsArg {
    /// Plant parameter file (TOML; see assets/params.toml). Default: Table 1 of the paper.
    #[arg(long, value_name = "FILE")]
    pub(crate) params: Option<PathBuf>,
}

/// A JSON-lines service's flags: the paper's parameters, or any vehicle.
#[derive(clap::Args, Debug)]
pub(crate) struct ServiceArgs {
    #[command(flatten)]
    params: ParamsArg,
    /// Any vehicle instead of the paper's parameters: a built-in's name (`qms vehicle
    /// --list`), a URDF or a vehicle file. The request and answer are then in Pinocchio's
    /// free-flyer convention (docs/model.md, "Any vehicle").
    #[arg(long, value_name = "FILE|NAME", conflicts_with = "params")]
    vehicle: Option<String>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Forward kinematics, JSON lines on stdin: {"q":[8 numbers]} ->
    /// {"position","rotation","gripper_rpy","euler_zyx"}; with --vehicle {"q":[7 + joints]}
    /// (position, quaternion x y z w, joints) -> {"position","rotation","euler_zyx","links"}.
    Fk(ServiceArgs),
    /// Inverse kinematics, JSON lines on stdin: {"position":[3],"rotation":[[3],[3],[3]]} or
    /// {"position":[3],"gripper_rpy":[3]}, optional "psi_hint" -> {"case","solutions","chosen"}.
    Ik(ParamsArg),
    /// Forward dynamics, JSON lines on stdin: {"q":[8],"dq":[8],"rotor_speeds_rad_s":[4],
    /// "joint_torques_nm":[2],"payload_kg":0.0} -> {"ddq":[8]}; with --vehicle
    /// {"q":[7 + joints],"v":[6 + joints],"tau":[joints],"rotor_speeds_rad_s":[rotors]} ->
    /// {"a","mass_matrix","bias"} (Pinocchio's aba, crba, nonLinearEffects).
    Dynamics(ServiceArgs),
    /// What QMS understood of a vehicle (a built-in, a URDF or a vehicle file): its links, its
    /// joints in the order of q and tau, its rotors with hover speed, its mass, the warnings.
    Vehicle(vehicle::VehicleArgs),
    /// Print the parameters (the defaults, or FILE after validating it) as TOML.
    Params(ParamsArg),
    /// Run a scenario headless: CSV per controller, the paper's Fig. 3 and Fig. 4 (PNG, SVG),
    /// a metrics table (Markdown, JSON).
    Run(Box<run::RunArgs>),
    /// Identify rotor coefficients KF, KM (the paper's section 4): run the virtual test stand
    /// for one or all rotors, or fit measured data from a CSV file.
    Identify(identify::IdentifyArgs),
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

pub(crate) fn load_plant(arg: &ParamsArg) -> Result<Plant, String> {
    let params = match &arg.params {
        Some(path) => Params::load(path).map_err(|e| e.to_string())?,
        None => Params::default(),
    };
    Plant::new(params).map_err(|errs| {
        errs.iter()
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
            .join("\n")
    })
}

/// The whole command line (`qms`), as the `qms` binary runs it.
pub fn main() -> ExitCode {
    main_with(Vec::new())
}

/// The whole command line with the user's own controllers registered first: `run`, `sweep`,
/// `bench`, links, recordings and the app (compare mode, the scoreboard) know them by name. A
/// controller that cannot be registered (its name taken or malformed, its period not
/// positive) stops with the reason.
pub fn main_with(
    controllers: impl IntoIterator<Item = crate::control::CustomController>,
) -> ExitCode {
    for c in controllers {
        if let Err(e) = crate::control::register(c) {
            eprintln!("qms: {e}");
            return ExitCode::from(2);
        }
    }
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
        Command::Run(args) => Some(run::run_command(args)),
        Command::Identify(args) => Some(identify::identify_command(args)),
        Command::Bench(args) => Some(bench::bench_command(args)),
        Command::Link(args) => Some(link::link_command(args)),
        Command::Vehicle(args) => Some(vehicle::vehicle_command(args)),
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
    let vehicle_service = match command {
        Command::Fk(ServiceArgs {
            vehicle: Some(v), ..
        }) => Some((vehicle::VehicleService::Fk, v)),
        Command::Dynamics(ServiceArgs {
            vehicle: Some(v), ..
        }) => Some((vehicle::VehicleService::Dynamics, v)),
        _ => None,
    };
    if let Some((service, name)) = vehicle_service {
        return match vehicle::serve_vehicle(service, name) {
            Ok(0) => ExitCode::SUCCESS,
            Ok(n) => {
                eprintln!("qms: {n} line(s) failed");
                ExitCode::from(1)
            }
            Err(e) => {
                eprintln!("qms: {e}");
                ExitCode::from(2)
            }
        };
    }
    let (service, arg) = match command {
        Command::Fk(a) => (Service::Fk, &a.params),
        Command::Ik(a) => (Service::Ik, a),
        Command::Dynamics(a) => (Service::Dynamics, &a.params),
        Command::Run(_)
        | Command::Identify(_)
        | Command::Sweep(_)
        | Command::Bench(_)
        | Command::Vehicle(_)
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
