//! `qms bench`: time the closed loop natively, the same run that the wasm benchmark times in
//! Node (`e2e/wasm-bench.mjs`) and the page behind `?bench`: the scenario with a controller,
//! metrics computed online, nothing kept (`crate::run::bench`).

use crate::control::ControllerKind;
use crate::run::bench::bench;
use crate::scenario::Scenario;
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    /// The scenario file (default: the paper's scenario).
    scenario: Option<PathBuf>,
    /// ric, fmrlc, dflc, se3 or pid.
    #[arg(long, default_value = "ric")]
    controller: String,
    /// Timed runs after one untimed warm-up run (1 to 1000).
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u16).range(1..=1000))]
    repeats: u16,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
}

pub fn bench_command(args: &BenchArgs) -> Result<(), String> {
    let (scenario, name) = match &args.scenario {
        None => (Scenario::paper(), "paper".to_owned()),
        Some(path) => (
            Scenario::load(path).map_err(|e| e.to_string())?,
            path.display().to_string(),
        ),
    };
    let start = Instant::now();
    let kind = ControllerKind::parse(&args.controller).ok_or_else(|| {
        format!(
            "--controller: unknown controller `{}` (allowed: {})",
            args.controller,
            ControllerKind::names()
        )
    })?;
    let report = bench(&scenario, &name, kind, usize::from(args.repeats), || {
        start.elapsed().as_secs_f64() * 1e3
    });
    if args.json {
        println!(
            "{}",
            serde_json::to_string(&report).map_err(|e| e.to_string())?
        );
    } else {
        println!(
            "{} with {}: median {:.1} ms, min {:.1} ms per run over {} runs ({} plant steps per run)",
            report.scenario,
            report.controller,
            report.median_ms,
            report.min_ms,
            report.runs_ms.len(),
            report.plant_steps_per_run
        );
    }
    Ok(())
}
