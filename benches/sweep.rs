//! Criterion benchmarks of a sweep's unit of work: the 100 s paper scenario with the online
//! metrics a sweep row needs (no samples kept: what `qms sweep` does per run), and one run of
//! the example study (`assets/sweeps/payload-wind.toml`: 0.15 kg, a 4 m/s turbulent wind),
//! from its run number to its row.

use criterion::{Criterion, criterion_group, criterion_main};
use qms::control::ControllerKind;
use qms::run::run_with_metrics;
use qms::scenario::Scenario;
use std::hint::black_box;
use std::path::Path;

fn benches(c: &mut Criterion) {
    let sc = Scenario::paper();
    let mut group = c.benchmark_group("paper_scenario_100s_with_metrics");
    group.sample_size(10);
    for kind in ControllerKind::ALL {
        let sim = sc.simulation(kind, None);
        group.bench_function(kind.name(), |b| {
            b.iter(|| run_with_metrics(black_box(&sc), &sim))
        });
    }
    group.finish();
    let study = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/sweeps/payload-wind.toml");
    let sweep = qms::sweep::spec::load(&study)
        .expect("the example study")
        .sweep;
    // Run numbers: controllers fastest, then 5 seeds, then 9 winds, then 9 payloads.
    let controllers = sweep.controllers.len() as u64;
    let index = |payload: u64, wind: u64, controller: u64| {
        ((payload * 9 + wind) * 5) * controllers + controller
    };
    let mut group = c.benchmark_group("example_study_run");
    group.sample_size(10);
    for (k, kind) in sweep.controllers.iter().enumerate() {
        let name = kind.name();
        let i = index(3, 4, k as u64);
        assert_eq!(sweep.run_spec(i).values, vec![0.15, 4.0]);
        group.bench_function(format!("{name}_0.15kg_wind4"), |b| {
            b.iter(|| qms::sweep::execute(black_box(&sweep), i, false))
        });
    }
    group.finish();
}

criterion_group!(sweep, benches);
criterion_main!(sweep);
