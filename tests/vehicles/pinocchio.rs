//! Any vehicle's dynamics against Pinocchio's on the same URDF (`scripts/pinocchio_reference.py`
//! wrote the data with the `pin` package): the mass matrix (`crba`), the bias
//! (`nonLinearEffects`), the rotors' wrench and the acceleration (`aba` with that wrench on the
//! base), each to 1e-10 relative to its largest entry, on random states of test vehicles made
//! for it (rpy offsets, negative and skewed axes, off-diagonal inertias, prismatic joints, a
//! branch, fixed joints mid-chain, zero-mass frames, tilted rotors) and of the built-ins.

use qms::articulated::{self, Data, rotors::rotor_wrench};
use qms::frames::{Pose, Vec3, rotation_from_quat};
use qms::vehicle::builtin::load;
use serde_json::Value;

const TOLERANCE: f64 = 1e-10;

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The largest difference relative to the reference's largest entry.
fn relative(got: &[f64], want: &[f64]) -> f64 {
    assert_eq!(got.len(), want.len());
    let scale = want.iter().fold(0.0f64, |a, x| a.max(x.abs())).max(1e-300);
    got.iter()
        .zip(want)
        .map(|(g, w)| (g - w).abs() / scale)
        .fold(0.0, f64::max)
}

fn check(name: &str, vehicle_arg: &str) {
    let path = format!("tests/data/vehicles/pinocchio_{name}.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let reference: Value = serde_json::from_str(&text).unwrap();
    let vehicle = load(vehicle_arg).unwrap_or_else(|e| panic!("{vehicle_arg}: {e}"));
    let names: Vec<&str> = reference["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j.as_str().unwrap())
        .collect();
    assert_eq!(
        vehicle.joint_names(),
        names,
        "{name}: the joints' order is Pinocchio's"
    );
    let mut data = Data::new(&vehicle);
    let nj = vehicle.joint_count();
    let mut worst = [0.0f64; 4];
    for (k, s) in reference["states"].as_array().unwrap().iter().enumerate() {
        let q = numbers(&s["q"]);
        let v = numbers(&s["v"]);
        let [x, y, z, w] = [q[3], q[4], q[5], q[6]];
        let base = Pose::new(
            rotation_from_quat(&[w, x, y, z]),
            Vec3::new(q[0], q[1], q[2]),
        );
        let v_base = articulated::motion_from_six(&v[..6]);
        let speeds = numbers(&s["rotor_speeds_rad_s"]);
        let wrench = rotor_wrench(&vehicle, &speeds, &vec![1.0; speeds.len()], &v_base.ang);
        let mut tau = articulated::force_to_six(&wrench).to_vec();
        tau.extend(numbers(&s["tau"]));
        articulated::forward_dynamics(
            &vehicle,
            &mut data,
            &base,
            &q[7..7 + nj],
            &v_base,
            &v[6..],
            &tau,
        )
        .unwrap();
        let mass_ref: Vec<f64> = s["mass_matrix"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(numbers)
            .collect();
        let errors = [
            relative(&data.mass, &mass_ref),
            relative(&data.bias, &numbers(&s["bias"])),
            relative(&tau[..6], &numbers(&s["rotor_wrench"])),
            relative(&data.acc, &numbers(&s["a"])),
        ];
        for (w, e) in worst.iter_mut().zip(errors) {
            *w = w.max(e);
        }
        assert!(
            errors.iter().all(|e| *e <= TOLERANCE),
            "{name}, state {k}: relative errors (mass matrix, bias, rotor wrench, acceleration) {errors:?} above {TOLERANCE}"
        );
    }
    eprintln!("{name}: worst relative errors (M, h, rotor wrench, a) {worst:?}");
}

#[test]
fn a_branched_tree_with_fixed_frames_prismatic_and_skewed_axes_equals_pinocchio() {
    check("tree", "tests/data/vehicles/tree.urdf");
}

#[test]
fn a_hexarotor_with_a_5_joint_arm_equals_pinocchio() {
    check("chain5", "tests/data/vehicles/chain5.urdf");
}

#[test]
fn an_octorotor_with_a_7_joint_arm_equals_pinocchio() {
    check("chain7", "tests/data/vehicles/chain7.urdf");
}

#[test]
fn every_built_in_vehicle_equals_pinocchio() {
    for name in ["paper", "hexa-arm3", "x8-arm6", "hexa-tilted", "quad-small"] {
        check(name, name);
    }
}
