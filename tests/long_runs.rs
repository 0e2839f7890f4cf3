//! Long runs at constant cost: the reference plan's cursor agrees with a from-scratch lookup,
//! streaming output equals the stored run's, online metrics equal a stored-sample reference,
//! and the recorders' memory stays bounded however long the run.
// The stored-sample reference metrics use the platform's functions (an independent check).
#![allow(clippy::disallowed_methods)]

use proptest::prelude::*;
use qms::control::{ControllerKind, Setpoint};
use qms::frames::wrap_angle;
use qms::kinematics::idx;
use qms::run::{
    CsvRecorder, Fanout, FigureTrace, MetricsAccumulator, RunMetrics, RunRecord, Sample, metrics,
    run, run_with, to_csv,
};
use qms::scenario::Scenario;
use qms::simulation::{PayloadAction, PlanCursor, ReferencePlan};
use qms::trajectory::Quintic;

/// The plan's setpoint by the original linear scan over every move.
fn linear_lookup(plan: &ReferencePlan, t_s: f64) -> Setpoint {
    let mut current = Setpoint::rest(plan.start);
    for seg in &plan.segments {
        if t_s < seg.start_s {
            break;
        }
        if t_s < seg.end_s {
            let tau = t_s - seg.start_s;
            current.q6 = std::array::from_fn(|i| {
                Quintic::rest_to_rest(seg.from[i], seg.to[i], seg.end_s - seg.start_s).sample(tau)
            });
            return current;
        }
        current = Setpoint::rest(seg.to);
    }
    current
}

fn plan_from(moves: &[(f64, f64, [f64; 6])]) -> ReferencePlan {
    let mut plan = ReferencePlan::hold([0.0, 0.0, 1.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0]);
    let mut t = 0.0;
    for &(gap, duration, target) in moves {
        plan.push_move(t + gap, t + gap + duration, target);
        t += gap + duration;
    }
    plan
}

fn same(a: &Setpoint, b: &Setpoint) -> bool {
    a.q6.iter().zip(&b.q6).all(|(x, y)| {
        x.pos.to_bits() == y.pos.to_bits()
            && x.vel.to_bits() == y.vel.to_bits()
            && x.acc.to_bits() == y.acc.to_bits()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The cursor gives the linear scan's setpoints bit for bit at times going forward in
    /// small steps, backward, and jumping anywhere (before the first move and past the last).
    #[test]
    fn plan_cursor_equals_a_from_scratch_lookup(
        moves in prop::collection::vec(
            (0.0f64..3.0, 0.01f64..4.0, prop::array::uniform6(-2.0f64..2.0)), 0..40),
        walk in prop::collection::vec((0u8..4, 0.0f64..1.0), 1..200),
    ) {
        let plan = plan_from(&moves);
        let end = plan.segments.last().map_or(1.0, |s| s.end_s) + 2.0;
        let mut cursor = PlanCursor::default();
        let mut t = 0.0;
        for (kind, x) in walk {
            t = match kind {
                0 => t + x * 0.05,           // a run's small forward steps
                1 => t + x * 5.0,            // a fast-forward over several moves
                2 => (t - x * 3.0).max(-1.0), // a rewind
                _ => -1.0 + x * (end + 1.0), // a jump anywhere
            };
            let want = linear_lookup(&plan, t);
            prop_assert!(same(&plan.sample_with(t, &mut cursor), &want), "cursor at t = {}", t);
            prop_assert!(same(&plan.sample(t), &want), "binary search at t = {}", t);
        }
        // A stale cursor (from another plan) is safe.
        let mut stale = PlanCursor { started: 1_000_000 };
        prop_assert!(same(&plan.sample_with(0.5, &mut stale), &linear_lookup(&plan, 0.5)));
    }
}

/// The metrics of a stored run as the original code computed them from the whole list of
/// samples (every scan over the plan and the events done from scratch, two passes for the
/// thrust's mean): the reference for the online accumulator.
fn stored_sample_metrics(scenario: &Scenario, record: &RunRecord) -> Vec<f64> {
    let s = &record.samples;
    let t: Vec<f64> = s.iter().map(|x| x.time_s).collect();
    let first = |pick: bool| {
        record
            .events
            .iter()
            .find(|e| matches!(e.action, PayloadAction::Pick { .. }) == pick)
            .map(|e| e.time_s)
    };
    let (pick, place) = (first(true), first(false));
    let mut out = Vec::new();
    let window = |err: &[f64], t0: Option<f64>, tol: f64| {
        let Some(t0) = t0 else {
            return [f64::NAN, f64::NAN];
        };
        let (mut peak, mut last_out, mut last_in) = (None::<f64>, None, None);
        for (ti, e) in t.iter().zip(err) {
            if *ti >= t0 && *ti <= t0 + 5.0 {
                peak = Some(peak.map_or(e.abs(), |p| p.max(e.abs())));
                if e.abs() > tol {
                    last_out = Some(*ti);
                }
                last_in = Some(*ti);
            }
        }
        let rec = match (last_out, last_in) {
            (None, Some(_)) => Some(0.0),
            (Some(lo), Some(li)) if lo < li => Some(lo - t0),
            _ => None,
        };
        [peak.unwrap_or(f64::NAN), rec.unwrap_or(f64::NAN)]
    };
    for c in 0..14 {
        let angle = if c < 8 { c >= idx::PHI } else { c >= 11 };
        let err: Vec<f64> = s
            .iter()
            .map(|x| {
                let (d, a) = if c < 8 {
                    (x.q_desired[c], x.q[c])
                } else {
                    (x.ee_desired[c - 8], x.ee[c - 8])
                };
                if angle { wrap_angle(d - a) } else { d - a }
            })
            .collect();
        let tol = if angle { 1f64.to_radians() } else { 0.01 };
        let n = err.len() as f64;
        out.push((err.iter().map(|e| e * e).sum::<f64>() / n).sqrt());
        out.push(err.iter().fold(0.0f64, |m, e| m.max(e.abs())));
        out.extend(window(&err, pick, tol));
        out.extend(window(&err, place, tol));
    }
    out.push(s.iter().fold(0.0f64, |m, x| {
        m.max(
            (x.q[idx::PHI].cos() * x.q[idx::THETA].cos())
                .clamp(-1.0, 1.0)
                .acos(),
        )
    }));
    let n = s.len() as f64;
    let mean_t = s.iter().map(|x| x.thrust_n).sum::<f64>() / n;
    let rms = |f: &dyn Fn(&Sample) -> f64| (s.iter().map(|x| f(x).powi(2)).sum::<f64>() / n).sqrt();
    out.push(rms(&|x| x.thrust_n - mean_t));
    for i in 0..3 {
        out.push(rms(&|x| x.moments_nm[i]));
    }
    for i in 0..2 {
        out.push(rms(&|x| x.joint_torques_nm[i]));
    }
    for c in [idx::PHI, idx::THETA] {
        out.push(s.windows(2).map(|w| (w[1].q[c] - w[0].q[c]).abs()).sum());
    }
    let moving = |ti: f64| {
        scenario
            .plan
            .segments
            .iter()
            .any(|g| ti >= g.start_s && ti < g.end_s + 2.0)
    };
    let near = |ti: f64| {
        record
            .events
            .iter()
            .any(|e| ti >= e.time_s && ti < e.time_s + 5.0)
    };
    out.push(
        s.iter()
            .filter(|x| x.time_s >= 2.0 && !moving(x.time_s) && !near(x.time_s))
            .map(|x| {
                ((x.ee_desired[0] - x.ee[0]).powi(2)
                    + (x.ee_desired[1] - x.ee[1]).powi(2)
                    + (x.ee_desired[2] - x.ee[2]).powi(2))
                .sqrt()
            })
            .fold(0.0, f64::max),
    );
    out.push(s.iter().filter(|x| x.saturated[0]).count() as f64 / n);
    out
}

fn flatten(m: &RunMetrics) -> Vec<f64> {
    let mut out = Vec::new();
    let o = |v: Option<f64>| v.unwrap_or(f64::NAN);
    for c in &m.channels {
        out.extend([c.rmse, c.max_error]);
        out.extend([o(c.peak_after_pick), o(c.recovery_after_pick_s)]);
        out.extend([o(c.peak_after_place), o(c.recovery_after_place_s)]);
    }
    out.push(m.max_tilt_rad);
    out.extend(m.effort_rms);
    out.extend(m.total_variation_phi_theta_rad);
    out.push(m.hold_ee_position_error_max_m);
    out.push(m.rotor_saturation_fraction);
    out
}

fn random_scenario(moves: &[(f64, [f64; 3], f64)], pick_s: f64, place_s: f64) -> Scenario {
    let mut text = String::from("duration_s = 16.0\n");
    let mut t = 0.5;
    for (dur, p, yaw) in moves {
        text += &format!(
            "[[waypoints]]\nstart_s = {t}\nend_s = {}\nee_position_m = [{}, {}, {}]\ngripper_rpy_rad = [0.0, 0.1, {yaw}]\n",
            t + dur,
            p[0],
            p[1],
            p[2]
        );
        t += dur + 0.5;
    }
    text += &format!(
        "[[events]]\ntime_s = {pick_s}\naction = \"pick\"\nmass_kg = 0.1\n[[events]]\ntime_s = {place_s}\naction = \"place\"\n"
    );
    Scenario::from_toml_str(&text, None).expect("reachable waypoints")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    /// On random runs, the online metrics equal the stored-sample reference (the thrust's
    /// deviation RMS, one pass against two, within 1e-12 relative; the rest exactly up to the
    /// platform's cos/acos in the tilt).
    #[test]
    fn online_metrics_equal_the_stored_sample_reference(
        moves in prop::collection::vec(
            (0.5f64..2.5, (-0.3f64..0.3, -0.3f64..0.3, 0.75f64..1.0), -0.5f64..0.5), 1..4),
        pick_s in 1.0f64..7.0,
        place_gap in 0.5f64..7.0,
        controller in 0usize..3,
    ) {
        let moves: Vec<(f64, [f64; 3], f64)> =
            moves.into_iter().map(|(d, (x, y, z), yaw)| (d, [x, y, z], yaw)).collect();
        let sc = random_scenario(&moves, pick_s, pick_s + place_gap);
        let kind = ControllerKind::ALL[controller];
        let record = run(&sc.simulation(kind, None), false);
        let online = flatten(&metrics(&sc, &record));
        let reference = stored_sample_metrics(&sc, &record);
        prop_assert_eq!(online.len(), reference.len());
        for (i, (a, b)) in online.iter().zip(&reference).enumerate() {
            let ok = (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-12 * b.abs().max(1e-3);
            prop_assert!(ok, "metric {}: online {} stored {}", i, a, b);
        }
    }
}

/// `qms run` streams the CSV row by row as the run goes; the bytes equal those of the stored
/// run, for the paper scenario with each controller and for a perturbed one (a heavier plant
/// flown with a mixer that believes the nominal rotors).
#[test]
fn streamed_csv_equals_the_stored_runs_csv() {
    let perturbed = Scenario::from_toml_str(
        &format!(
            "{}\n[params.quadrotor]\nmass_kg = 1.2\n[mixer]\nthrust_coefficients_n_s2 = [1.6e-5, 1.7e-5, 1.6e-5, 1.7e-5]\ndrag_coefficients_n_m_s2 = [3.1e-7, 2.9e-7, 3.0e-7, 3.0e-7]\n",
            qms::scenario::PAPER_SCENARIO
        ),
        None,
    )
    .unwrap();
    for (sc, kinds) in [
        (Scenario::paper(), ControllerKind::ALL.to_vec()),
        (perturbed, vec![ControllerKind::Ric]),
    ] {
        for kind in kinds {
            let sim = sc.simulation(kind, None);
            let stored = to_csv(&run(&sim, false));
            let mut csv = CsvRecorder::new(Vec::new());
            let outcome = run_with(&sim, true, &mut csv);
            let rows = csv.rows();
            let streamed = String::from_utf8(csv.finish().unwrap()).unwrap();
            assert_eq!(rows, outcome.samples);
            assert_eq!(streamed.lines().count() as u64, rows + 1);
            assert!(streamed == stored, "{kind:?}: the streamed CSV differs");
        }
    }
}

/// However long the run, the figures' trace keeps about 2,500 samples, the compute statistics
/// a fixed histogram, and the CSV goes out as it comes (counted here, not kept).
#[test]
fn recorders_stay_bounded_over_a_long_run() {
    let mut kept = Vec::new();
    for moves in [50, 600] {
        let sc = Scenario::shuttle(moves);
        let kind = ControllerKind::Ric;
        let sim = sc.simulation(kind, None);
        let planned = sc.total_steps().div_ceil(sc.log_every()) + 1;
        let mut trace = FigureTrace::new(kind, planned);
        let mut acc = MetricsAccumulator::new(&sc);
        let mut csv = CsvRecorder::new(std::io::sink());
        let outcome = {
            let mut fan = Fanout {
                recorders: vec![&mut trace, &mut acc, &mut csv],
            };
            run_with(&sim, true, &mut fan)
        };
        assert!(outcome.status.is_running(), "{:?}", outcome.status);
        assert_eq!(outcome.samples, planned);
        assert_eq!(trace.seen(), planned);
        assert_eq!(acc.samples(), planned);
        assert_eq!(csv.rows(), planned);
        assert!(
            (2500..=5001).contains(&trace.samples.len()) || planned < 2500,
            "{moves} moves: {} kept of {planned}",
            trace.samples.len()
        );
        assert!(outcome.compute.heap_bytes() <= 2400 * 4);
        assert!(outcome.events.is_empty());
        let m = acc.finish(
            kind,
            &outcome.status,
            &outcome.mixer_model,
            &outcome.compute,
        );
        // The shuttle is flown: the end effector follows its moves of 6 cm in 0.5 s (it lags:
        // about 2 cm RMS in x).
        for c in &m.channels[8..11] {
            assert!(c.rmse < 0.03, "{}: {}", c.channel, c.rmse);
        }
        kept.push(trace.samples.len());
    }
    // Twelve times longer, and the figure trace holds about as much.
    assert!(kept[1] <= kept[0] * 2 + 1, "{kept:?}");
}
