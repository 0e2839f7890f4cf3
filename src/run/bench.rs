//! The closed loop timed: one untimed warm-up run of [`super::run_with_metrics`], then `runs`
//! timed ones on the front end's clock (`Instant` for `qms bench`, the page's
//! `performance.now()` for `?bench`). The wasm benchmark in Node times the same function.

use super::run_with_metrics;
use crate::control::ControllerKind;
use crate::scenario::Scenario;

/// What a benchmark measured, ms per run.
#[derive(Clone, Debug, serde::Serialize)]
pub struct BenchReport {
    /// The scenario's name (as the user gave it).
    pub scenario: String,
    /// The controller flown.
    pub controller: &'static str,
    /// Plant steps in one run.
    pub plant_steps_per_run: u64,
    /// Each timed run, in order, ms.
    pub runs_ms: Vec<f64>,
    /// Their median, ms.
    pub median_ms: f64,
    /// The fastest, ms.
    pub min_ms: f64,
    /// The hold phase's largest end-effector error, m (the same every run).
    pub hold_ee_position_error_max_m: f64,
}

/// Time `runs` (at least 1) runs of `scenario` with `kind` after one warm-up run, reading the
/// clock `now_ms` (ms) before and after each.
pub fn bench(
    scenario: &Scenario,
    name: &str,
    kind: ControllerKind,
    runs: usize,
    mut now_ms: impl FnMut() -> f64,
) -> BenchReport {
    let sim = scenario.simulation(kind, None);
    let hold = run_with_metrics(scenario, &sim).hold_ee_position_error_max_m;
    let runs_ms: Vec<f64> = (0..runs.max(1))
        .map(|_| {
            let t0 = now_ms();
            std::hint::black_box(run_with_metrics(std::hint::black_box(scenario), &sim));
            now_ms() - t0
        })
        .collect();
    let mut sorted = runs_ms.clone();
    sorted.sort_by(f64::total_cmp);
    BenchReport {
        scenario: name.to_owned(),
        controller: kind.name(),
        plant_steps_per_run: scenario.total_steps(),
        median_ms: median(&sorted),
        min_ms: sorted[0],
        runs_ms,
        hold_ee_position_error_max_m: hold,
    }
}

/// The median of sorted, non-empty `values`.
fn median(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_median_of_odd_and_even_counts() {
        assert_eq!(median(&[1.0, 2.0, 3.0]), 2.0);
        assert_eq!(median(&[1.0, 2.0, 3.0, 4.0]), 2.5);
    }

    #[test]
    fn a_bench_reads_the_clock_around_each_run() {
        let sc = Scenario::shuttle(1);
        let mut t = 0.0;
        let r = bench(&sc, "quick", ControllerKind::Ric, 3, || {
            t += 10.0;
            t
        });
        assert_eq!(r.runs_ms, vec![10.0; 3]);
        assert_eq!((r.median_ms, r.min_ms), (10.0, 10.0));
        assert_eq!(r.plant_steps_per_run, sc.total_steps());
    }
}
