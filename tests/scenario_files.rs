//! Scenario files: the default loads; each kind of error names the file, line and field.

use qms::scenario::{PAPER_SCENARIO, Scenario};
use std::path::Path;

fn err_of(text: &str) -> String {
    Scenario::from_toml_str(text, Some(Path::new("s.toml")))
        .unwrap_err()
        .to_string()
}

#[test]
fn the_paper_scenario_loads_and_matches_control_md() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/paper.toml");
    let s = Scenario::load(&path).unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), PAPER_SCENARIO);
    assert_eq!(s.file.duration_s, 100.0);
    assert_eq!(s.plan.segments.len(), 4);
    let times: Vec<(f64, f64)> = s
        .plan
        .segments
        .iter()
        .map(|g| (g.start_s, g.end_s))
        .collect();
    assert_eq!(
        times,
        vec![(5.0, 13.0), (20.0, 35.0), (35.0, 50.0), (75.0, 90.0)]
    );
    assert_eq!(s.events.len(), 2);
    assert_eq!(s.events[0].time_s, 15.0);
    assert_eq!(s.events[1].time_s, 65.0);
    // The pick pose through the gripper shortcut: psi = 0.5, theta1 = pi/2, theta2 = -0.3.
    let to = s.plan.segments[0].to;
    assert!(
        (to[3] - 0.5).abs() < 1e-12
            && (to[4] - std::f64::consts::FRAC_PI_2).abs() < 1e-12
            && (to[5] + 0.3).abs() < 1e-12
    );
}

#[test]
fn unknown_field_is_named_with_its_line() {
    let e = err_of("duration_s = 20.0\n[rates]\nplant_dt = 0.001\n");
    assert!(
        e.starts_with("s.toml:3: field `rates.plant_dt`: unknown field"),
        "{e}"
    );
}

#[test]
fn missing_duration_is_an_error() {
    let e = err_of("[rates]\nplant_dt_s = 0.001\n");
    assert!(e.contains("duration_s"), "{e}");
}

#[test]
fn negative_duration_is_refused() {
    let e = err_of("duration_s = -5.0\n");
    assert_eq!(
        e,
        "s.toml:1: field `duration_s`: must be a finite number > 0, got -5"
    );
}

#[test]
fn controller_period_must_be_a_multiple_of_the_plant_step() {
    let e = err_of("duration_s = 20.0\n[rates]\nplant_dt_s = 0.001\nfmrlc_dt_s = 0.0015\n");
    assert!(
        e.starts_with("s.toml:4: field `rates.fmrlc_dt_s`: must be a whole multiple"),
        "{e}"
    );
}

#[test]
fn unknown_controller_is_refused() {
    let e = err_of("duration_s = 20.0\ncontroller = \"lqr\"\n");
    assert!(
        e.starts_with(
            "s.toml:2: field `controller`: unknown controller `lqr` (allowed: ric, fmrlc, dflc, se3, pid)"
        ),
        "{e}"
    );
}

#[test]
fn start_in_the_ground_is_refused() {
    let e = err_of("duration_s = 20.0\n[start]\nposition_m = [0.0, 0.0, 0.1]\n");
    assert!(
        e.starts_with(
            "s.toml:3: field `start.position_m`: the start pose is on or below the ground"
        ),
        "{e}"
    );
    assert!(e.contains("gripper"), "{e}");
}

const WP: &str = "duration_s = 30.0\n\n[[waypoints]]\nstart_s = 1.0\nend_s = 5.0\nee_position_m = [0.5, 0.0, 0.8]\ngripper_rpy_rad = [0.0, 0.0, 0.0]\n\n[[waypoints]]\nstart_s = ";

#[test]
fn overlapping_waypoints_are_refused() {
    let e = err_of(&format!(
        "{WP}4.0\nend_s = 8.0\nee_position_m = [0.0, 0.0, 0.8]\ngripper_rpy_rad = [0.0, 0.0, 0.0]\n"
    ));
    assert!(e.starts_with("s.toml:10: field `waypoints[1].start_s`: must be a finite time at or after the previous move's end (5 s)"), "{e}");
}

#[test]
fn waypoint_ending_after_the_run_is_refused() {
    let e = err_of(&format!(
        "{WP}6.0\nend_s = 40.0\nee_position_m = [0.0, 0.0, 0.8]\ngripper_rpy_rad = [0.0, 0.0, 0.0]\n"
    ));
    assert!(
        e.starts_with("s.toml:11: field `waypoints[1].end_s`: must be within the run"),
        "{e}"
    );
}

#[test]
fn waypoint_outside_the_joint_limits_is_reported_before_the_run() {
    // Gripper roll 2.0 rad needs theta1 = pi/2 + 2.0 > pi.
    let e = err_of(&format!(
        "{WP}6.0\nend_s = 8.0\nee_position_m = [0.0, 0.0, 0.8]\ngripper_rpy_rad = [2.0, 0.0, 0.0]\n"
    ));
    assert!(
        e.starts_with("s.toml:13: field `waypoints[1].gripper_rpy_rad`: the pose is not reachable"),
        "{e}"
    );
    assert!(e.contains("outside the joint 2 limits"), "{e}");
}

#[test]
fn waypoint_into_the_ground_is_reported_before_the_run() {
    let e = err_of(&format!(
        "{WP}6.0\nend_s = 8.0\nee_position_m = [0.0, 0.0, -0.1]\ngripper_rpy_rad = [0.0, 0.0, 0.0]\n"
    ));
    assert!(e.starts_with("s.toml:12: field `waypoints[1].ee_position_m`: reaching this pose puts the vehicle into the ground"), "{e}");
}

#[test]
fn non_finite_waypoint_is_refused() {
    let e = err_of(&format!(
        "{WP}6.0\nend_s = 8.0\nee_position_m = [0.0, nan, 0.8]\ngripper_rpy_rad = [0.0, 0.0, 0.0]\n"
    ));
    assert!(
        e.contains("field `waypoints[1].ee_position_m[1]`: must be a finite number"),
        "{e}"
    );
}

#[test]
fn event_errors() {
    let e = err_of("duration_s = 20.0\n[[events]]\ntime_s = 5.0\naction = \"pick\"\n");
    assert!(
        e.contains("field `events[0].mass_kg`: a pick needs the payload's mass_kg"),
        "{e}"
    );
    let e = err_of("duration_s = 20.0\n[[events]]\ntime_s = 5.0\naction = \"place\"\n");
    assert!(
        e.starts_with(
            "s.toml:4: field `events[0].action`: a place while the gripper holds nothing"
        ),
        "{e}"
    );
    let e = err_of("duration_s = 20.0\n[[events]]\ntime_s = 5.0\naction = \"drop\"\n");
    assert!(
        e.contains("unknown action `drop` (allowed: pick, place)"),
        "{e}"
    );
    let e =
        err_of("duration_s = 20.0\n[[events]]\ntime_s = 25.0\naction = \"pick\"\nmass_kg = 0.1\n");
    assert!(
        e.starts_with("s.toml:3: field `events[0].time_s`: must be a time in [0, 20] s"),
        "{e}"
    );
    let e =
        err_of("duration_s = 20.0\n[[events]]\ntime_s = 5.0\naction = \"pick\"\nmass_kg = -0.1\n");
    assert!(
        e.starts_with("s.toml:5: field `events[0].mass_kg`: must be a finite number > 0 kg"),
        "{e}"
    );
}

#[test]
fn gain_overrides_apply_and_bad_ones_are_named() {
    let s = Scenario::from_toml_str(
        "duration_s = 20.0\n[ric.z]\nkp = 7.0\n[fmrlc.phi]\ng_u = 0.9\n",
        None,
    )
    .unwrap();
    assert_eq!(s.ric.gains[2].kp, 7.0);
    assert_eq!(s.ric.gains[2].kd, 3.0);
    assert_eq!(s.fmrlc.gains[3].g_u, 0.9);
    let e = err_of("duration_s = 20.0\n[ric.zz]\nkp = 7.0\n");
    assert!(
        e.starts_with("s.toml:2: field `ric.zz`: unknown channel"),
        "{e}"
    );
    let e = err_of("duration_s = 20.0\n[ric.z]\ntau_c = 0.0\n");
    assert!(
        e.starts_with("s.toml:3: field `ric.z.tau_c`: must be a finite number > 0"),
        "{e}"
    );
    let e = err_of("duration_s = 20.0\n[fmrlc.theta]\ng_p = -1.0\n");
    assert!(
        e.starts_with("s.toml:3: field `fmrlc.theta.g_p`: must be a finite number >= 0"),
        "{e}"
    );
}

#[test]
fn parameter_overrides_apply_and_bad_ones_are_named() {
    let s = Scenario::from_toml_str(
        "duration_s = 20.0\n[params.quadrotor]\nmass_kg = 1.2\n",
        None,
    )
    .unwrap();
    assert_eq!(s.file.params.quadrotor.mass_kg, 1.2);
    // The controller's nominal mass follows the plant's (no payload).
    assert!((s.cascade.nominal_mass_kg - (1.2 + 0.03 + 0.055 + 0.112)).abs() < 1e-12);
    let e = err_of("duration_s = 20.0\n[params.arm]\nlink1_length_m = 0.0\n");
    assert!(
        e.starts_with("s.toml:3: field `params.arm.link1_length_m`: must be a finite number > 0"),
        "{e}"
    );
}

#[test]
fn missing_file_is_a_clear_error() {
    let e = Scenario::load(Path::new("/nonexistent/s.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("/nonexistent/s.toml: cannot read the file"),
        "{e}"
    );
}
