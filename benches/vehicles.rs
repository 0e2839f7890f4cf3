//! Criterion benchmarks of any vehicle's general dynamics (`articulated`): the RK4 plant step
//! at 1 ms, rotors at hover, on the paper's vehicle file (nv 8), the 5-joint hexarotor of the
//! Pinocchio tests (nv 11) and the 6-joint coaxial X8 (nv 12); the forward dynamics alone; and
//! loading a 20-link URDF.

use criterion::{Criterion, criterion_group, criterion_main};
use qms::articulated::Data;
use qms::articulated::state::{FloatingState, StepInput, StepOptions, step};
use qms::frames::Vec3;
use qms::vehicle::builtin::{from_urdf_text, load};
use std::fmt::Write;
use std::hint::black_box;

fn step_bench(c: &mut Criterion, label: &str, name: &str) {
    let v = load(name).unwrap();
    let mut data = Data::new(&v);
    let hover = v.uniform_hover_speed_rad_s().unwrap();
    let input = StepInput::uniform(&v, hover);
    let mut start = FloatingState::at_rest(&v, Vec3::new(0.0, 0.0, 10.0));
    for (k, dq) in start.dq.iter_mut().enumerate() {
        *dq = 0.1 * (k as f64 + 1.0);
    }
    c.bench_function(label, |b| {
        let mut s = start.clone();
        b.iter(|| {
            if s.time_s > 0.5 {
                s = start.clone();
            }
            step(
                &v,
                &mut data,
                black_box(&mut s),
                black_box(&input),
                1e-3,
                StepOptions { motor_lag: false },
            )
        })
    });
}

/// A quadrotor with a 20-link serial arm (21 links, 4 rotors: 25 links in all).
fn twenty_links() -> String {
    let mut s = String::from(
        "<robot name=\"r20\">\n<link name=\"base_link\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.02\"/></inertial></link>\n",
    );
    for k in 0..4 {
        let a = k as f64 * std::f64::consts::FRAC_PI_2;
        let _ = writeln!(
            s,
            "<link name=\"r{k}\"/><joint name=\"r{k}_joint\" type=\"continuous\"><parent link=\"base_link\"/><child link=\"r{k}\"/><origin xyz=\"{} {} 0\"/><axis xyz=\"0 0 1\"/></joint><gazebo><plugin name=\"m{k}\" filename=\"librotors_gazebo_motor_model.so\"><jointName>r{k}_joint</jointName><turningDirection>{}</turningDirection><motorConstant>8.5e-6</motorConstant><momentConstant>0.016</momentConstant><maxRotVelocity>838</maxRotVelocity></plugin></gazebo>",
            0.2 * qms::math::cos(a),
            0.2 * qms::math::sin(a),
            if k % 2 == 0 { "ccw" } else { "cw" }
        );
    }
    let mut parent = "base_link".to_string();
    for k in 0..20 {
        let _ = writeln!(
            s,
            "<link name=\"l{k}\"><inertial><origin xyz=\"0 0 -0.02\" rpy=\"0.1 0.2 0.3\"/><mass value=\"0.02\"/><inertia ixx=\"1e-5\" ixy=\"1e-7\" iyy=\"1e-5\" izz=\"1.5e-5\"/></inertial><visual><geometry><cylinder radius=\"0.01\" length=\"0.04\"/></geometry></visual></link><joint name=\"j{k}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"l{k}\"/><origin xyz=\"0 0 -0.04\" rpy=\"0.3 0 0.2\"/><axis xyz=\"{} 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>",
            k % 2
        );
        parent = format!("l{k}");
    }
    s.push_str("</robot>\n");
    s
}

fn benches(c: &mut Criterion) {
    step_bench(c, "vehicle_step_rk4_1ms/paper_nv8", "paper");
    step_bench(
        c,
        "vehicle_step_rk4_1ms/hexa_arm5_nv11",
        "tests/data/vehicles/chain5.urdf",
    );
    step_bench(c, "vehicle_step_rk4_1ms/x8_arm6_nv12", "x8-arm6");
    let urdf = twenty_links();
    c.bench_function("vehicle_load_urdf_20_links", |b| {
        b.iter(|| from_urdf_text(black_box(&urdf), None).unwrap())
    });
}

criterion_group!(vehicles, benches);
criterion_main!(vehicles);
