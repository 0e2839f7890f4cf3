//! `qms`: the headless command line of the QMS simulator.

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
    #[command(subcommand)]
    command: Command,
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
    Run(RunArgs),
}

#[derive(clap::Args, Debug)]
struct RunArgs {
    /// The scenario file (TOML; assets/scenarios/paper.toml is the paper's).
    scenario: PathBuf,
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
}

fn run_command(args: &RunArgs) -> Result<(), String> {
    use qms::control::ControllerKind;
    use qms::scenario::Scenario;
    let scenario = Scenario::load(&args.scenario).map_err(|e| e.to_string())?;
    let kinds: Vec<ControllerKind> = match args.controller.as_deref() {
        None => vec![scenario.controller],
        Some("all") => ControllerKind::ALL.to_vec(),
        Some(name) => vec![ControllerKind::parse(name).ok_or_else(|| {
            format!("--controller: unknown controller `{name}` (allowed: ric, fmrlc, dflc, all)")
        })?],
    };
    let mut records = Vec::new();
    let mut metrics = Vec::new();
    for kind in kinds {
        let sim = scenario.simulation(kind, None);
        let record = qms::run::run(&scenario, kind, &sim, true);
        metrics.push(qms::run::metrics(&scenario, &record));
        records.push(record);
    }
    let name = if scenario.file.name.is_empty() {
        args.scenario.display().to_string()
    } else {
        scenario.file.name.clone()
    };
    let markdown = qms::run::metrics_markdown(&name, &metrics);
    let json = serde_json::to_string_pretty(&metrics).map_err(|e| e.to_string())?;
    if !args.no_files {
        std::fs::create_dir_all(&args.out).map_err(|e| {
            format!(
                "{}: cannot create the output folder: {e}",
                args.out.display()
            )
        })?;
        let write = |file: &str, bytes: &[u8]| {
            let path = args.out.join(file);
            qms::params::write_atomically(&path, bytes)
                .map_err(|e| format!("{}: {e}", path.display()))
        };
        for r in &records {
            write(
                &format!("{}.csv", r.kind.name()),
                qms::run::to_csv(r).as_bytes(),
            )?;
        }
        write("metrics.md", markdown.as_bytes())?;
        write("metrics.json", json.as_bytes())?;
        qms::figures::write_figures(&args.out, &name, &records)?;
        eprintln!(
            "qms: wrote {} (CSV per controller, fig3/fig4 PNG and SVG, metrics.md, metrics.json)",
            args.out.display()
        );
    }
    if args.json {
        println!("{json}");
    } else {
        print!("{markdown}");
    }
    for r in &records {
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

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Command::Run(args) = &cli.command {
        return match run_command(args) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("qms: {e}");
                ExitCode::from(2)
            }
        };
    }
    let (service, arg) = match &cli.command {
        Command::Fk(a) => (Service::Fk, a),
        Command::Ik(a) => (Service::Ik, a),
        Command::Dynamics(a) => (Service::Dynamics, a),
        Command::Run(_) => unreachable!("handled above"),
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
