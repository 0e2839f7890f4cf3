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
    /// Time the plant's RK4 step alone (1 ms, rotors at the hover speed), not the closed loop:
    /// `{"plant_step_ns": ...}`, the median over `--repeats` rounds of 20,000 steps.
    #[arg(long)]
    plant_only: bool,
    /// The vehicle (a built-in's name, a URDF or a vehicle file). With --plant-only, its
    /// general dynamics; without, closed-loop runs fly the paper's vehicle only in this
    /// version.
    #[arg(long, value_name = "FILE|NAME")]
    vehicle: Option<String>,
}

/// Steps per timed round of `--plant-only`.
const PLANT_STEPS_PER_ROUND: u32 = 20_000;

/// The median and the fastest of the rounds, ns a step.
fn rounds(repeats: usize, mut round: impl FnMut()) -> (f64, f64, Vec<f64>) {
    round();
    let mut ns: Vec<f64> = (0..repeats)
        .map(|_| {
            let start = Instant::now();
            round();
            start.elapsed().as_secs_f64() * 1e9 / f64::from(PLANT_STEPS_PER_ROUND)
        })
        .collect();
    let all = ns.clone();
    ns.sort_by(f64::total_cmp);
    let n = ns.len();
    let median = if n % 2 == 1 {
        ns[n / 2]
    } else {
        0.5 * (ns[n / 2 - 1] + ns[n / 2])
    };
    (median, ns[0], all)
}

fn plant_only(args: &BenchArgs) -> Result<(), String> {
    use crate::articulated::state::{FloatingState, StepInput, StepOptions, step};
    let repeats = usize::from(args.repeats);
    let (label, nv, (median, min, all)) = match &args.vehicle {
        None => {
            // The paper's fast path (the closed-form tree).
            let plant =
                crate::Plant::new(crate::Params::default()).map_err(|e| e[0].to_string())?;
            let mixer = crate::rotors::Mixer::new(&plant.rotors).ok_or("the mixer is singular")?;
            let input = crate::plant::PlantInput {
                rotor_speed_commands_rad_s: mixer
                    .mix(plant.multibody.total_mass_kg(0.0) * 9.81, [0.0; 3])
                    .speeds_rad_s,
                joint_torques_nm: [0.0; 2],
            };
            let start = crate::plant::PlantState::hovering_at(0.0, 0.0, 10.0, 0.0);
            let mut s = start.clone();
            let timing = rounds(repeats, || {
                for k in 0..PLANT_STEPS_PER_ROUND {
                    if k % 500 == 0 {
                        s = start.clone();
                    }
                    plant.step(std::hint::black_box(&mut s), &input, 1e-3);
                }
            });
            ("paper (the closed-form fast path)".to_string(), 8, timing)
        }
        Some(name) => {
            let v = crate::vehicle::builtin::load(name).map_err(|e| e.to_string())?;
            let hover = v
                .uniform_hover_speed_rad_s()
                .ok_or("the rotors give no upward thrust: no hover speed to step at")?;
            let mut data = crate::articulated::Data::new(&v);
            let input = StepInput::uniform(&v, hover);
            let start = FloatingState::at_rest(&v, crate::frames::Vec3::new(0.0, 0.0, 10.0));
            let mut s = start.clone();
            let timing = rounds(repeats, || {
                for k in 0..PLANT_STEPS_PER_ROUND {
                    if k % 500 == 0 {
                        s = start.clone();
                    }
                    step(
                        &v,
                        &mut data,
                        std::hint::black_box(&mut s),
                        &input,
                        1e-3,
                        StepOptions { motor_lag: false },
                    );
                }
            });
            (format!("{} (the general dynamics)", v.name), v.nv(), timing)
        }
    };
    if args.json {
        println!(
            "{}",
            serde_json::json!({"vehicle": label, "nv": nv, "plant_step_ns": median, "min_ns": min, "rounds_ns": all, "steps_per_round": PLANT_STEPS_PER_ROUND})
        );
    } else {
        println!(
            "{label}, nv {nv}: RK4 plant step at 1 ms, median {median:.0} ns, min {min:.0} ns over {} rounds of {PLANT_STEPS_PER_ROUND} steps",
            all.len()
        );
    }
    Ok(())
}

pub fn bench_command(args: &BenchArgs) -> Result<(), String> {
    if args.plant_only {
        return plant_only(args);
    }
    if let Some(v) = &args.vehicle {
        crate::vehicle::check_closed_loop_named(v).map_err(|e| format!("--vehicle: {e}"))?;
    }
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
