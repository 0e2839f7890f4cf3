//! The plant as a user meets it: bad input never panics, it ends in a stopped state that says
//! why; actuators saturate; the motor lag follows its time constants.
// Reference values here come from the platform's own functions, independently of the
// core's `qms::math` (libm): an independent check, within rounding.
#![allow(clippy::disallowed_methods)]

use qms::params::Params;
use qms::plant::{Plant, PlantInput, PlantState, SimStatus};
use qms::rotors::Mixer;

fn hover_input(plant: &Plant, payload: f64) -> PlantInput {
    let mixer = Mixer::new(&plant.rotors).unwrap();
    let w = plant.multibody.total_mass_kg(payload) * 9.81;
    PlantInput {
        rotor_speed_commands_rad_s: mixer.mix(w, [0.0; 3]).speeds_rad_s,
        joint_torques_nm: [0.0; 2],
    }
}

#[test]
fn hover_holds_still() {
    let plant = Plant::new(Params::default()).unwrap();
    let mut s = PlantState::hovering_at(0.0, 0.0, 1.0, 0.0);
    let input = hover_input(&plant, 0.0);
    for _ in 0..2000 {
        plant.step(&mut s, &input, 1e-3);
    }
    assert!(s.status.is_running());
    assert!((s.time_s - 2.0).abs() < 1e-9);
    assert!(
        s.q.iter()
            .zip(PlantState::hovering_at(0.0, 0.0, 1.0, 0.0).q)
            .all(|(a, b)| (a - b).abs() < 1e-9)
    );
}

#[test]
fn non_finite_command_stops_with_a_reason() {
    let plant = Plant::new(Params::default()).unwrap();
    let mut s = PlantState::hovering_at(0.0, 0.0, 1.0, 0.0);
    let mut input = hover_input(&plant, 0.0);
    input.rotor_speed_commands_rad_s[2] = f64::NAN;
    plant.step(&mut s, &input, 1e-3);
    match &s.status {
        SimStatus::Diverged { reason, .. } => assert!(reason.contains("not finite"), "{reason}"),
        other => panic!("expected Diverged, got {other:?}"),
    }
    // A stopped state is not advanced.
    let frozen = s.clone();
    plant.step(&mut s, &hover_input(&plant, 0.0), 1e-3);
    assert_eq!(s, frozen);
}

#[test]
fn bad_time_step_stops_with_a_reason() {
    let plant = Plant::new(Params::default()).unwrap();
    let mut s = PlantState::hovering_at(0.0, 0.0, 1.0, 0.0);
    plant.step(&mut s, &hover_input(&plant, 0.0), -1e-3);
    assert!(
        matches!(&s.status, SimStatus::Diverged { reason, .. } if reason.contains("time step"))
    );
}

#[test]
fn no_thrust_falls_and_crashes_into_the_ground() {
    let plant = Plant::new(Params::default()).unwrap();
    let mut s = PlantState::hovering_at(0.0, 0.0, 1.0, 0.0);
    let mut steps = 0;
    while s.status.is_running() && steps < 10_000 {
        plant.step(&mut s, &PlantInput::default(), 1e-3);
        steps += 1;
    }
    match &s.status {
        SimStatus::Crashed { time_s, reason } => {
            // The gripper hangs 0.185 m below the body: it touches first, after
            // sqrt(2 * 0.815 / 9.81) = 0.4076 s.
            assert!((time_s - 0.4076).abs() < 2e-3, "t = {time_s}");
            assert!(reason.contains("gripper"), "{reason}");
        }
        other => panic!("expected Crashed, got {other:?}"),
    }
}

#[test]
fn actuator_commands_are_clamped_and_reported() {
    let plant = Plant::new(Params::default()).unwrap();
    let mut s = PlantState::hovering_at(0.0, 0.0, 5.0, 0.0);
    let input = PlantInput {
        rotor_speed_commands_rad_s: [2000.0, -5.0, 400.0, 400.0],
        joint_torques_nm: [5.0, -0.1],
    };
    let sat = plant.step(&mut s, &input, 1e-3);
    assert_eq!(sat.rotors, [true, true, false, false]);
    assert_eq!(sat.joints, [true, false]);
    assert_eq!(s.rotor_speeds_rad_s, [838.0, 0.0, 400.0, 400.0]);
}

#[test]
fn a_flip_ends_in_diverged_not_a_panic() {
    // Full thrust on one side flips the vehicle: the Euler singularity is reported.
    let plant = Plant::new(Params::default()).unwrap();
    let mut s = PlantState::hovering_at(0.0, 0.0, 50.0, 0.0);
    let input = PlantInput {
        rotor_speed_commands_rad_s: [0.0, 0.0, 838.0, 0.0],
        joint_torques_nm: [0.0; 2],
    };
    for _ in 0..5000 {
        plant.step(&mut s, &input, 1e-3);
    }
    match &s.status {
        SimStatus::Diverged { reason, .. } => assert!(reason.contains("singularity"), "{reason}"),
        other => panic!("expected Diverged, got {other:?} at q = {:?}", s.q),
    }
}

#[test]
fn motor_lag_follows_its_time_constant() {
    let mut p = Params::default();
    p.rotors.motor_lag = true;
    let plant = Plant::new(p).unwrap();
    let mut s = PlantState::hovering_at(0.0, 0.0, 50.0, 0.0);
    s.rotor_speeds_rad_s = [0.0; 4];
    let input = PlantInput {
        rotor_speed_commands_rad_s: [500.0; 4],
        joint_torques_nm: [0.0; 2],
    };
    // After one up time constant (0.0125 s) the speed is 1 - 1/e of the step.
    for _ in 0..125 {
        plant.step(&mut s, &input, 1e-4);
    }
    let want = 500.0 * (1.0 - (-1.0f64).exp());
    assert!(
        (s.rotor_speeds_rad_s[0] - want).abs() < 1e-6,
        "{} vs {want}",
        s.rotor_speeds_rad_s[0]
    );
    // Slowing down uses the down constant (0.025 s).
    let w0 = s.rotor_speeds_rad_s[0];
    for _ in 0..250 {
        plant.step(&mut s, &PlantInput::default(), 1e-4);
    }
    let want = w0 * (-1.0f64).exp();
    assert!((s.rotor_speeds_rad_s[0] - want).abs() < 1e-6);
}

#[test]
fn invalid_parameters_are_refused_by_the_plant() {
    let mut p = Params::default();
    p.arm.link1_mass_kg = -1.0;
    let errs = Plant::new(p).unwrap_err();
    assert_eq!(errs[0].field_path(), "arm.link1_mass_kg");
}

#[test]
fn the_bounding_sphere_shortcut_agrees_with_the_per_point_check() {
    // ground_contact skips the per-point check above the arm's reach: it must never miss.
    let plant = Plant::new(Params::default()).unwrap();
    let mut rng = 12345u64;
    let mut next = || {
        rng = rng
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut touching = 0;
    for _ in 0..20_000 {
        let q = [
            0.0,
            0.0,
            next() * 0.5,
            (next() - 0.5) * 3.0,
            (next() - 0.5) * 2.5,
            (next() - 0.5) * 6.0,
            next() * std::f64::consts::PI,
            (next() - 0.5) * std::f64::consts::PI,
        ];
        let lowest = plant
            .contact_points(&q)
            .iter()
            .map(|(_, p)| p.z)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(
            plant.ground_contact(&q).is_some(),
            lowest <= 0.0,
            "q = {q:?}"
        );
        touching += usize::from(lowest <= 0.0);
    }
    assert!(
        touching > 1000,
        "the sample reaches the ground often enough ({touching})"
    );
}
