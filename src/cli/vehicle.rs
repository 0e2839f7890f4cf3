//! `qms vehicle`: what QMS understood of a vehicle (a built-in's name, a URDF or a vehicle
//! file), or the list of built-ins; and `--vehicle` on `qms fk` and `qms dynamics`.

use crate::vehicle::builtin::{BUILTINS, load};
use crate::vehicle::report;
use std::io::{BufReader, BufWriter};

/// `qms vehicle`.
#[derive(clap::Args, Debug)]
pub(crate) struct VehicleArgs {
    /// A built-in vehicle's name (`--list` names them), a URDF (`.urdf`; rotors from its
    /// RotorS motor plugins) or a QMS vehicle file (`.toml`).
    #[arg(value_name = "FILE|NAME", required_unless_present = "list")]
    vehicle: Option<String>,
    /// List the built-in vehicles.
    #[arg(long, conflicts_with = "vehicle")]
    list: bool,
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
    /// Instead of the report, fly the vehicle open loop for SECONDS (0 to 600): rotors at the
    /// hover speed with a pattern, the joints' efforts a pattern, the motor lag on, RK4 at 1 ms;
    /// a CSV row every 10 ms on stdout (the native-vs-wasm32 check compares these bytes).
    #[arg(long, value_name = "SECONDS", conflicts_with_all = ["json", "list"])]
    open_loop: Option<f64>,
}

pub(crate) fn vehicle_command(args: &VehicleArgs) -> Result<(), String> {
    if args.list {
        if args.json {
            let list: Vec<_> = BUILTINS
                .iter()
                .map(|b| serde_json::json!({"name": b.name, "summary": b.summary}))
                .collect();
            println!("{}", serde_json::Value::Array(list));
        } else {
            for b in BUILTINS {
                println!("{:<12} {}", b.name, b.summary);
            }
        }
        return Ok(());
    }
    let name = args.vehicle.as_deref().unwrap_or("paper");
    let v = load(name).map_err(|e| e.to_string())?;
    if let Some(seconds) = args.open_loop {
        if !(0.0..=600.0).contains(&seconds) {
            return Err(format!("--open-loop: {seconds} s is outside 0 to 600 s"));
        }
        print!(
            "{}",
            crate::articulated::open_loop::open_loop_csv(&v, seconds)
        );
        return Ok(());
    }
    if args.json {
        println!("{}", report::json(&v));
    } else {
        print!("{}", report::text(&v));
    }
    Ok(())
}

/// Which vehicle service.
#[derive(Clone, Copy, Debug)]
pub(crate) enum VehicleService {
    Fk,
    Dynamics,
}

/// Serves `qms fk --vehicle` or `qms dynamics --vehicle` on stdin; the lines that failed.
pub(crate) fn serve_vehicle(service: VehicleService, name: &str) -> Result<usize, String> {
    let v = load(name).map_err(|e| e.to_string())?;
    let mut data = crate::articulated::Data::new(&v);
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    crate::jsonl::serve_with(
        BufReader::new(stdin.lock()),
        BufWriter::new(stdout.lock()),
        |line| match service {
            VehicleService::Fk => crate::jsonl::vehicle::fk(&v, &mut data, line),
            VehicleService::Dynamics => crate::jsonl::vehicle::dynamics(&v, &mut data, line),
        },
    )
    .map_err(|e| format!("i/o error: {e}"))
}
