//! `qms identify`: the virtual rotor test stand (the paper's section 4), or a fit of measured
//! data from a CSV file; a table, JSON, the data and the figures.

use super::{ParamsArg, load_plant};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub(super) struct IdentifyArgs {
    /// Rotor 1, 2, 3, 4 or `all` (default: all on the test stand). With --csv, the rotor the
    /// data belongs to (default: rotor 1, said on stderr).
    #[arg(long)]
    rotor: Option<String>,
    /// Fit measured data (`speed_rad_s,thrust_n,moment_nm`) instead of running the stand.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    #[command(flatten)]
    params: ParamsArg,
    /// Any vehicle's rotors instead of the paper's parameters (a built-in's name, a URDF or a
    /// vehicle file): `--rotor` is then 1 to its rotor count.
    #[arg(long, value_name = "FILE|NAME", conflicts_with = "params")]
    vehicle: Option<String>,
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

pub(super) fn identify_command(args: &IdentifyArgs) -> Result<(), String> {
    use crate::identification::{
        IdentifyReport, RotorReport, SensorModel, SpeedSchedule, TestStand, fit_rotor, load_csv,
        points_to_csv, samples_to_csv,
    };
    let plant = load_plant(&args.params)?;
    let vehicle = match &args.vehicle {
        Some(v) => Some(crate::vehicle::builtin::load(v).map_err(|e| e.to_string())?),
        None => None,
    };
    let rotor_count = vehicle.as_ref().map_or(4, |v| v.rotors.len());
    // "1, 2, 3, 4" for the paper's rotors, "1 to 8" for eight.
    let allowed = if rotor_count <= 4 {
        let all: Vec<String> = (1..=rotor_count).map(|k| k.to_string()).collect();
        let (last, first) = all.split_last().expect("3 rotors or more");
        format!("{}, {last}", first.join(", "))
    } else {
        format!("1 to {rotor_count}")
    };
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
        "all" => (1..=rotor_count).collect(),
        r => match r.parse::<usize>() {
            Ok(n) if (1..=rotor_count).contains(&n) => vec![n],
            _ => {
                return Err(format!("--rotor: must be {allowed} or all, got `{r}`"));
            }
        },
    };
    if !args.no_files {
        crate::output::create_folder(&args.out)?;
    }
    let write =
        |file: &str, bytes: &[u8]| crate::output::write_into(&args.out, file, bytes).map(|_| ());
    let mut report = IdentifyReport { rotors: Vec::new() };
    if let Some(csv) = &args.csv {
        if rotors.len() != 1 {
            let one_of = if rotor_count <= 4 {
                let all: Vec<String> = (1..=rotor_count).map(|k| k.to_string()).collect();
                let (last, first) = all.split_last().expect("3 rotors or more");
                format!("{} or {last}", first.join(", "))
            } else {
                format!("1 to {rotor_count}")
            };
            return Err(format!(
                "--csv holds one rotor's data: give --rotor {one_of}"
            ));
        }
        let points = load_csv(csv)?;
        let fit = fit_rotor(&points).map_err(|e| format!("{}: {e}", csv.display()))?;
        let rotor = rotors[0];
        if !args.no_files {
            let stem = format!("rotor{rotor}_fit");
            crate::figures::write_identification_figure(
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
            let stand = match &vehicle {
                Some(v) => TestStand::for_vehicle(v, rotor, schedule, sensor, !args.no_lag)?,
                None => TestStand::new(plant.params(), rotor, schedule, sensor, !args.no_lag)?,
            };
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
                crate::figures::write_identification_figure(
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
