//! The paper scenario in closed loop: tracking bounds in the hold phases, payload pick
//! recovery, the RIC/FMRLC comparison, determinism, and what the user's bad gains do.
//! Bounds are the measured values (README, "Measured results") with a margin.

use qms::control::ControllerKind;
use qms::plant::SimStatus;
use qms::run::{ChannelMetrics, RunMetrics, RunRecord, metrics, run, to_csv};
use qms::scenario::Scenario;
use std::sync::OnceLock;

fn paper_run(kind: ControllerKind) -> &'static (RunRecord, RunMetrics) {
    static RIC: OnceLock<(RunRecord, RunMetrics)> = OnceLock::new();
    static FMRLC: OnceLock<(RunRecord, RunMetrics)> = OnceLock::new();
    let cell = match kind {
        ControllerKind::Ric => &RIC,
        _ => &FMRLC,
    };
    cell.get_or_init(|| {
        let sc = Scenario::paper();
        let sim = sc.simulation(kind, None);
        let rec = run(&sim, false);
        let m = metrics(&sc, &rec);
        (rec, m)
    })
}

fn channel<'a>(m: &'a RunMetrics, name: &str) -> &'a ChannelMetrics {
    m.channels.iter().find(|c| c.channel == name).unwrap()
}

#[test]
fn ric_tracks_the_paper_scenario() {
    let (rec, m) = paper_run(ControllerKind::Ric);
    assert_eq!(rec.status, SimStatus::Running, "the run completes");
    assert_eq!(rec.events.len(), 2);
    assert!(rec.events.iter().all(|e| e.error.is_none()));
    // Hold phases: measured 7.25 mm.
    assert!(
        m.hold_ee_position_error_max_m < 0.010,
        "{}",
        m.hold_ee_position_error_max_m
    );
    // The pick: the end effector sags (measured 65 mm in z) and is back within 1 cm after
    // 3.95 s.
    let z = channel(m, "ee_z");
    assert!(
        z.peak_after_pick.unwrap() < 0.080,
        "{:?}",
        z.peak_after_pick
    );
    assert!(
        z.recovery_after_pick_s.unwrap() < 4.5,
        "{:?}",
        z.recovery_after_pick_s
    );
    // Joints and attitude stay close (measured 0.092 rad on theta2 at the pick).
    assert!(channel(m, "theta2").max_error < 0.12);
    assert!(m.max_tilt_rad < 0.05);
}

#[test]
fn fmrlc_tracks_the_paper_scenario() {
    let (rec, m) = paper_run(ControllerKind::Fmrlc);
    assert_eq!(rec.status, SimStatus::Running);
    // Measured 5.3 mm in the hold phases, 2.0 s to recover z after the pick.
    assert!(
        m.hold_ee_position_error_max_m < 0.010,
        "{}",
        m.hold_ee_position_error_max_m
    );
    let z = channel(m, "ee_z");
    assert!(
        z.recovery_after_pick_s.unwrap() < 3.0,
        "{:?}",
        z.recovery_after_pick_s
    );
    assert!(channel(m, "ee_x").max_error < 0.2);
}

#[test]
fn ric_against_fmrlc_as_measured() {
    let (_, ric) = paper_run(ControllerKind::Ric);
    let (_, fm) = paper_run(ControllerKind::Fmrlc);
    // RIC rejects the pick better in x, y and the gripper pitch (theta2) ...
    for name in ["ee_x", "ee_y", "theta2", "gripper_pitch"] {
        let (a, b) = (
            channel(ric, name).peak_after_pick.unwrap(),
            channel(fm, name).peak_after_pick.unwrap(),
        );
        assert!(a < b, "{name}: RIC {a} vs FMRLC {b}");
    }
    // ... but not in z, where the learned FMRLC sags less (60 mm against 65 mm): the paper's
    // claim does not hold on this channel with Table 2's gains.
    let (a, b) = (
        channel(ric, "ee_z").peak_after_pick.unwrap(),
        channel(fm, "ee_z").peak_after_pick.unwrap(),
    );
    assert!(b < a, "z: RIC {a} vs FMRLC {b}");
    // RIC's roll and pitch are smoother (total variation).
    assert!(ric.total_variation_phi_theta_rad[0] < fm.total_variation_phi_theta_rad[0]);
    assert!(ric.total_variation_phi_theta_rad[1] < fm.total_variation_phi_theta_rad[1]);
}

#[test]
fn the_same_scenario_gives_the_same_csv_bytes() {
    let sc = Scenario::paper();
    let mut short = sc.file.clone();
    short.duration_s = 20.0;
    short.waypoints.truncate(1);
    short.events.truncate(1);
    let sc = Scenario::check(short).unwrap();
    for kind in [ControllerKind::Ric, ControllerKind::Fmrlc] {
        let a = to_csv(&run(&sc.simulation(kind, None), true));
        let b = to_csv(&run(&sc.simulation(kind, None), false));
        assert_eq!(a, b);
        assert!(a.lines().count() > 2000);
    }
}

fn short_scenario(extra: &str) -> Scenario {
    let text = format!(
        "duration_s = 8.0\n{extra}\n[[waypoints]]\nstart_s = 1.0\nend_s = 5.0\nee_position_m = [0.3, 0.2, 0.9]\ngripper_rpy_rad = [0.3, 0.3, 0.5]\n"
    );
    Scenario::from_toml_str(&text, None).unwrap()
}

fn joint_saturation_fraction(rec: &RunRecord) -> f64 {
    rec.samples
        .iter()
        .filter(|s| s.saturated[1] || s.saturated[2])
        .count() as f64
        / rec.samples.len() as f64
}

#[test]
fn literal_table2_joint_gains_chatter_at_the_servo_limits() {
    // The default joint gains are Table 2 rescaled to the links' inertia (RicConfig::table2).
    let sc = short_scenario("");
    let rec = run(&sc.simulation(ControllerKind::Ric, None), false);
    assert_eq!(rec.status, SimStatus::Running);
    assert!(joint_saturation_fraction(&rec) < 0.01);
    // Table 2 literally (tau_c = 0.1 kg m^2 on links of 0.0016 and 0.00027 kg m^2): the
    // servos bang between their limits.
    let lit = qms::control::RicConfig::table2_literal().gains;
    let mut extra = String::new();
    for (name, g) in [("theta1", lit[6]), ("theta2", lit[7])] {
        extra += &format!(
            "[ric.{name}]\nkp = {}\nkd = {}\nkp_i = {}\nkd_i = {}\nki_i = {}\ntau_c = {}\n",
            g.kp, g.kd, g.kp_i, g.kd_i, g.ki_i, g.tau_c
        );
    }
    let sc = short_scenario(&extra);
    let rec = run(&sc.simulation(ControllerKind::Ric, None), false);
    let f = joint_saturation_fraction(&rec);
    assert!(
        f > 0.5,
        "servo saturation in {:.0}% of the samples",
        f * 100.0
    );
}

#[test]
fn destabilizing_gains_end_in_a_clear_stopped_state() {
    let sc = short_scenario("[ric.phi]\nkp = 3000.0\nkd = 0.0\nkp_i = 3000.0\nkd_i = 0.0\n");
    let rec = run(&sc.simulation(ControllerKind::Ric, None), false);
    match &rec.status {
        SimStatus::Crashed { reason, .. } | SimStatus::Diverged { reason, .. } => {
            assert!(!reason.is_empty())
        }
        SimStatus::Running => panic!("an unstable roll loop should not fly 8 s"),
    }
    // The record ends where the plant stopped, and the metrics still compute.
    let m = metrics(&sc, &rec);
    assert!(m.channels.iter().all(|c| c.rmse.is_finite()));
}
