//! Criterion benchmark: the cost of a simulated second at the end of plans of 10, 1,000 and
//! 100,000 moves (`Scenario::shuttle`: one 0.5 s move per second). Each iteration flies the
//! last 5 s of the plan with RIC from a hover at the plan's setpoint, recording what `qms run
//! --no-files` records (the online metrics). Constant cost means equal times.

use criterion::{Criterion, criterion_group, criterion_main};
use qms::PlantState;
use qms::control::ControllerKind;
use qms::run::{MetricsAccumulator, run_from};
use qms::scenario::Scenario;
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("last_5_simulated_s_of_a_plan");
    group.sample_size(20);
    for moves in [10usize, 1_000, 100_000] {
        let sc = Scenario::shuttle(moves);
        let kind = ControllerKind::Ric;
        let sim = sc.simulation(kind, None);
        let t0 = moves.saturating_sub(5) as f64;
        let q6 = sc.plan.sample(t0).q6.map(|s| s.pos);
        let mut plant = PlantState::hovering_at(q6[0], q6[1], q6[2], q6[3]);
        plant.q[qms::kinematics::idx::THETA1] = q6[4];
        plant.q[qms::kinematics::idx::THETA2] = q6[5];
        plant.time_s = t0;
        let start = sim.initial_state(plant);
        let steps = (5.0 / sc.file.rates.plant_dt_s).round() as u64;
        group.bench_function(format!("{moves}_moves"), |b| {
            b.iter(|| {
                let mut acc = MetricsAccumulator::new(&sc);
                let out = run_from(&sim, black_box(start.clone()), steps, false, &mut acc);
                assert!(out.status.is_running());
                acc.samples()
            })
        });
    }
    group.finish();
}

criterion_group!(long_runs, benches);
criterion_main!(long_runs);
