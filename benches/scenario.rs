//! Criterion benchmark: the whole 100 s paper scenario at dt = 1 ms with each controller
//! (100 000 closed-loop plant steps; recording at 100 Hz as `qms run` does).

use criterion::{Criterion, criterion_group, criterion_main};
use qms::control::ControllerKind;
use qms::scenario::Scenario;
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let sc = Scenario::paper();
    let mut group = c.benchmark_group("paper_scenario_100s");
    group.sample_size(10);
    for kind in ControllerKind::ALL {
        let sim = sc.simulation(kind, None);
        group.bench_function(kind.name(), |b| {
            b.iter(|| qms::run::run(black_box(&sim), false))
        });
    }
    group.finish();
}

criterion_group!(scenario, benches);
criterion_main!(scenario);
