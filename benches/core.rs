//! Criterion benchmarks of the simulation core: one RK4 plant step (calm, and disturbed: drag
//! on the airspeed in a wind, a push, a weak rotor), FK, IK, the mass matrix.

use criterion::{Criterion, criterion_group, criterion_main};
use qms::frames::Vec3;
use qms::params::Params;
use qms::plant::{Air, Plant, PlantInput, PlantState};
use qms::rotors::Mixer;
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let plant = Plant::new(Params::default()).unwrap();
    let mixer = Mixer::new(&plant.rotors).unwrap();
    let hover = mixer.mix(
        plant.multibody.total_mass_kg(0.0) * 9.81 + 0.5,
        [0.01, -0.01, 0.002],
    );
    let input = PlantInput {
        rotor_speed_commands_rad_s: hover.speeds_rad_s,
        joint_torques_nm: [0.01, -0.01],
    };
    let mut start = PlantState::hovering_at(0.0, 0.0, 1.0, 0.3);
    start.dq = [0.1, -0.1, 0.05, 0.2, -0.1, 0.3, 0.5, -0.4];
    c.bench_function("plant_step_rk4_1ms", |b| {
        let mut s = start.clone();
        b.iter(|| {
            // Restart well before the vehicle goes anywhere, so every step is a normal one.
            if s.time_s > 0.5 {
                s = start.clone();
            }
            plant.step(black_box(&mut s), black_box(&input), 1e-3)
        })
    });
    // The same step disturbed: drag on the airspeed in a 3 m/s wind, a 1 N push at the body,
    // rotor 2 at 80% (what a windy sweep's runs step through).
    let windy = Plant::new(Params::default()).unwrap().with_drag();
    let air = Air {
        wind_m_s: [3.0, 1.0, 0.0],
        push_force_world_n: [0.0, 1.0, 0.0],
        rotor_effectiveness: [1.0, 0.8, 1.0, 1.0],
        ..Air::CALM
    };
    c.bench_function("plant_step_rk4_1ms_disturbed", |b| {
        let mut s = start.clone();
        b.iter(|| {
            if s.time_s > 0.5 {
                s = start.clone();
            }
            windy.step_in(black_box(&mut s), black_box(&input), black_box(&air), 1e-3)
        })
    });
    let q = [0.3, -0.2, 1.0, 0.05, -0.04, 0.7, 1.3, 0.2];
    let dq = start.dq;
    c.bench_function("forward_dynamics", |b| {
        b.iter(|| {
            plant.accelerations(
                black_box(&q),
                black_box(&dq),
                &hover.speeds_rad_s,
                [0.0; 2],
                0.15,
            )
        })
    });
    let geometry = plant.multibody.geometry;
    c.bench_function("forward_kinematics", |b| {
        b.iter(|| geometry.forward(black_box(&q)))
    });
    let p = Vec3::new(1.0, 0.5, 0.5);
    c.bench_function("inverse_kinematics_gripper", |b| {
        b.iter(|| geometry.inverse_gripper(black_box(&p), black_box([0.0, 0.3, 0.5]), None))
    });
    c.bench_function("mass_matrix", |b| {
        b.iter(|| plant.multibody.mass_matrix(black_box(&q), 0.15))
    });
}

criterion_group!(core, benches);
criterion_main!(core);
