//! The plant in moving air and under a push (docs/model.md, "Air and external forces"): calm air
//! without drag is exactly the paper's model; a push changes the linear momentum by its
//! impulse; wind pushes the vehicle downwind with the drag law's force; drag only dissipates.

mod common;
use qms::frames::Vec3;
use qms::params::Params;
use qms::plant::{Air, Plant, PlantInput, PlantState};

use common::hover_input;

fn momentum(plant: &Plant, s: &PlantState) -> Vec3 {
    plant
        .multibody
        .invariants(&s.q, &s.dq, s.payload_kg)
        .linear_momentum_world
}

#[test]
fn calm_air_without_drag_is_the_papers_model_bit_for_bit() {
    let plant = Plant::new(Params::default()).unwrap();
    let input = hover_input(&plant);
    let mut a = PlantState::at_rest([0.1, -0.2, 1.0, 0.05, -0.03, 0.4, 1.4, 0.2]);
    a.dq = [0.3, -0.1, 0.2, 0.5, -0.4, 0.1, 1.0, -2.0];
    let mut b = a.clone();
    for _ in 0..500 {
        plant.step(&mut a, &input, 1e-3);
        plant.step_in(&mut b, &input, &Air::CALM, 1e-3);
    }
    assert_eq!(a, b);
    // With drag the same motion is slowed: the states part.
    let dragged = Plant::new(Params::default()).unwrap().with_drag();
    let mut c = PlantState::at_rest([0.1, -0.2, 1.0, 0.05, -0.03, 0.4, 1.4, 0.2]);
    c.dq = [0.3, -0.1, 0.2, 0.5, -0.4, 0.1, 1.0, -2.0];
    for _ in 0..500 {
        dragged.step_in(&mut c, &input, &Air::CALM, 1e-3);
    }
    assert_ne!(a.q, c.q);
}

/// A push of (2, -1, 0.5) N at the body origin for 0.2 s: the change of the total linear
/// momentum equals the push's impulse plus the thrust's and gravity's (integrated along the
/// flight with the trapezoid rule).
#[test]
fn a_push_changes_the_momentum_by_its_impulse() {
    let plant = Plant::new(Params::default()).unwrap();
    let input = hover_input(&plant);
    let mut s = PlantState::hovering_at(0.0, 0.0, 2.0, 0.3);
    let push = Air {
        push_force_world_n: [2.0, -1.0, 0.5],
        ..Air::CALM
    };
    let dt = 1e-3;
    let m = plant.multibody.total_mass_kg(0.0);
    let g = plant.multibody.gravity_m_s2();
    let thrust_n: f64 = plant
        .rotors
        .thrust_moments(&input.rotor_speed_commands_rad_s)
        .thrust_n;
    let thrust_world = |s: &PlantState| {
        let r = qms::frames::world_from_body_rotation(s.q[3], s.q[4], s.q[5]);
        r * Vec3::new(0.0, 0.0, thrust_n)
    };
    let p0 = momentum(&plant, &s);
    let mut other = Vec3::zeros();
    for _ in 0..200 {
        let before = thrust_world(&s);
        plant.step_in(&mut s, &input, &push, dt);
        other += 0.5 * (before + thrust_world(&s)) * dt;
    }
    other += Vec3::new(0.0, 0.0, -m * g * 0.2);
    let impulse = Vec3::new(2.0, -1.0, 0.5) * 0.2;
    let dp = momentum(&plant, &s) - p0;
    let err = dp - other - impulse;
    assert!(
        err.norm() < 1e-6,
        "dp {dp:?}, thrust and gravity {other:?}, push {impulse:?}"
    );
    assert!(s.status.is_running());
}

/// At rest in a wind of 3 m/s towards +X, the vehicle's momentum grows at the drag law's force:
/// `|w| C_x w + k_d (sum W) w` towards +X (downwind), nothing across.
#[test]
fn wind_pushes_the_vehicle_downwind_with_the_drag_force() {
    let plant = Plant::new(Params::default()).unwrap().with_drag();
    let input = hover_input(&plant);
    let mut s = PlantState::hovering_at(0.0, 0.0, 2.0, 0.0);
    let air = Air {
        wind_m_s: [3.0, 0.0, 0.0],
        ..Air::CALM
    };
    let p = &plant.params().aerodynamics;
    let sum_w: f64 = input.rotor_speed_commands_rad_s.iter().sum();
    let want = 3.0 * p.body_drag_coefficients_n_s2_m2[0] * 3.0
        + p.rotor_drag_coefficient_n_s_m * sum_w * 3.0;
    let p0 = momentum(&plant, &s);
    let dt = 1e-5;
    plant.step_in(&mut s, &input, &air, dt);
    let rate = (momentum(&plant, &s) - p0) / dt;
    assert!(
        (rate.x - want).abs() < 1e-4 * want,
        "{} against {want}",
        rate.x
    );
    assert!(rate.y.abs() < 1e-9 && rate.z.abs() < 1e-6, "{rate:?}");
    assert!(want > 0.1, "{want}");
}

/// Without gravity, rotors or joint torques, a tumbling, drifting vehicle keeps its energy
/// without drag and loses it, monotonically, with drag in still air.
#[test]
fn drag_only_dissipates() {
    let mut params = Params::default();
    params.environment.gravity_m_s2 = 0.0;
    let free = Plant::new(params.clone()).unwrap();
    let dragged = Plant::new(params).unwrap().with_drag();
    let off = PlantInput {
        rotor_speed_commands_rad_s: [0.0; 4],
        joint_torques_nm: [0.0; 2],
    };
    let start = {
        let mut s = PlantState::at_rest([0.0, 0.0, 50.0, 0.1, 0.2, 0.0, 1.2, 0.3]);
        s.dq = [4.0, -2.0, 1.0, 0.5, -0.3, 1.0, 0.8, -0.6];
        s
    };
    let energy =
        |p: &Plant, s: &PlantState| p.multibody.invariants(&s.q, &s.dq, 0.0).total_energy_j();
    let (mut a, mut b) = (start.clone(), start.clone());
    let e0 = energy(&free, &a);
    let mut last = e0;
    for _ in 0..2000 {
        free.step(&mut a, &off, 1e-3);
        dragged.step_in(&mut b, &off, &Air::CALM, 1e-3);
        let e = energy(&dragged, &b);
        assert!(e <= last + 1e-12, "drag gave energy: {last} -> {e}");
        last = e;
    }
    assert!(
        (energy(&free, &a) - e0).abs() < 1e-6 * e0,
        "free flight lost energy"
    );
    assert!(last < 0.99 * e0, "drag took only {} of {e0} J", e0 - last);
}
