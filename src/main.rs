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
    let (service, arg) = match &cli.command {
        Command::Fk(a) => (Service::Fk, a),
        Command::Ik(a) => (Service::Ik, a),
        Command::Dynamics(a) => (Service::Dynamics, a),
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
