//! The dynamics against physical laws: Lagrange's equations, energy, momentum, the mass
//! matrix, hover trim, payload momentum.
// Reference values here come from the platform's own functions, independently of the
// core's `qms::math` (libm): an independent check, within rounding.
#![allow(clippy::disallowed_methods)]

use proptest::prelude::*;
use qms::Q;
use qms::dynamics::{GeneralizedInputs, Vec8};
use qms::frames::Vec3;
use qms::params::Params;
use qms::payload;
use qms::plant::{Plant, PlantInput, PlantState};
use qms::rotors::Mixer;
use std::f64::consts::FRAC_PI_2;

fn plant_with(f: impl FnOnce(&mut Params)) -> Plant {
    let mut p = Params::default();
    f(&mut p);
    Plant::new(p).unwrap()
}

fn lagrangian(plant: &Plant, q: &Q, dq: &Q, payload: f64) -> f64 {
    let inv = plant.multibody.invariants(q, dq, payload);
    inv.kinetic_j - inv.potential_j
}

/// Lagrange's equations, checked by finite differences of the Lagrangian computed from the
/// bodies' velocities (independent of the recursions):
/// `d/dt(dL/d(dq)) - dL/dq = Q_gen`, with `dL/d(dq) = M(q) dq`.
#[test]
fn forward_dynamics_satisfies_lagranges_equations() {
    let plant = plant_with(|_| {});
    let mb = &plant.multibody;
    let q: Q = [0.3, -0.2, 2.0, 0.25, -0.35, 0.9, 1.1, -0.6];
    let dq: Q = [0.4, -0.7, 0.3, 1.1, -0.8, 0.6, 2.0, -1.5];
    let payload = 0.15;
    let tm = [0.2, -0.1];
    let inputs = GeneralizedInputs {
        body_wrench: qms::spatial::Force::zero(),
        joint_torques_nm: tm,
    };
    let ddq = mb.forward_dynamics(&q, &dq, &inputs, payload).unwrap();
    let h = 1e-6;
    // d/dt (M(q) dq) along the motion: central difference in time.
    let advance = |s: f64| {
        let mut qs = q;
        let mut dqs = dq;
        for i in 0..8 {
            qs[i] += s * dq[i] + 0.5 * s * s * ddq[i];
            dqs[i] += s * ddq[i];
        }
        mb.generalized_momentum(&qs, &dqs, payload)
    };
    let dp_dt = (advance(h) - advance(-h)) / (2.0 * h);
    let mut residual = Vec8::zeros();
    for i in 0..8 {
        let mut qp = q;
        let mut qm = q;
        qp[i] += h;
        qm[i] -= h;
        let dl_dqi = (lagrangian(&plant, &qp, &dq, payload)
            - lagrangian(&plant, &qm, &dq, payload))
            / (2.0 * h);
        residual[i] = dp_dt[i] - dl_dqi;
    }
    let generalized_force = Vec8::from([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, tm[0], tm[1]]);
    let err = (residual - generalized_force).abs().max();
    assert!(err < 1e-6, "Lagrange residual {err:e}: {residual:?}");
}

/// The rotor wrench enters as the generalized force of a body wrench: its power equals
/// `dE/dt` (the rotors do the only work).
#[test]
fn power_balance_with_thrust_and_torques() {
    let plant = plant_with(|_| {});
    let q: Q = [0.0, 0.0, 2.0, 0.2, -0.1, 0.4, 1.3, 0.2];
    let dq: Q = [0.3, -0.2, 0.1, 0.5, -0.4, 0.3, 1.0, -0.8];
    let speeds = [420.0, 450.0, 400.0, 470.0];
    let tm = [0.1, -0.05];
    let ddq = plant.accelerations(&q, &dq, &speeds, tm, 0.0).unwrap();
    let h = 1e-6;
    let energy_at = |s: f64| {
        let mut qs = q;
        let mut dqs = dq;
        for i in 0..8 {
            qs[i] += s * dq[i] + 0.5 * s * s * ddq[i];
            dqs[i] += s * ddq[i];
        }
        plant.multibody.invariants(&qs, &dqs, 0.0).total_energy_j()
    };
    let de_dt = (energy_at(h) - energy_at(-h)) / (2.0 * h);
    // Power of the body wrench: f . v_B + n . omega_B (body coordinates); of the joints: Tm dtheta.
    let bodies = plant.multibody.body_states(&q, &dq, 0.0);
    let v = bodies[0].velocity;
    let wrench = plant.rotors.body_wrench(&speeds, &v.ang);
    let power = v.dot(&wrench) + tm[0] * dq[6] + tm[1] * dq[7];
    assert!(
        (de_dt - power).abs() < 1e-6 * power.abs().max(1.0),
        "{de_dt} vs {power}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn mass_matrix_is_symmetric_positive_definite(
        q in proptest::array::uniform8(-1.4..1.4f64), payload in 0.0..0.5f64
    ) {
        let plant = plant_with(|_| {});
        let m = plant.multibody.mass_matrix(&q, payload);
        prop_assert!((m - m.transpose()).abs().max() < 1e-14);
        let eig = m.symmetric_eigenvalues();
        prop_assert!(eig.min() > 0.0, "eigenvalues {eig:?}");
    }
}

#[test]
fn hover_trim_gives_zero_acceleration() {
    for payload in [0.0, 0.15] {
        let plant = plant_with(|_| {});
        let mixer = Mixer::new(&plant.rotors).unwrap();
        let weight = plant.multibody.total_mass_kg(payload) * 9.81;
        let out = mixer.mix(weight, [0.0; 3]);
        assert!(!out.any_saturated());
        let q: Q = [1.0, -2.0, 3.0, 0.0, 0.0, 0.7, FRAC_PI_2, 0.0];
        let ddq = plant
            .accelerations(&q, &[0.0; 8], &out.speeds_rad_s, [0.0; 2], payload)
            .unwrap();
        assert!(ddq.iter().all(|a| a.abs() < 1e-12), "{ddq:?}");
    }
}

/// Free flight without thrust or joint torque, gravity on, body tumbling and arm swinging:
/// the total energy is conserved by the RK4 integration over 10 s at dt = 1 ms.
#[test]
fn energy_is_conserved_in_free_flight() {
    let plant = plant_with(|_| {});
    let mut state = PlantState::at_rest([0.0, 0.0, 600.0, 0.2, 0.1, 0.0, 1.2, 0.5]);
    state.dq = [0.5, -0.3, 2.0, 1.5, 0.4, 2.5, 3.0, -4.0];
    let input = PlantInput::default();
    let inv0 = plant.multibody.invariants(&state.q, &state.dq, 0.0);
    let e0 = inv0.total_energy_j();
    // Kinetic energy of the motion relative to the centre of mass: the part the free fall
    // does not carry, and the stringent scale for the drift.
    let internal_ke0 =
        inv0.kinetic_j - 0.5 * inv0.linear_momentum_world.norm_squared() / inv0.mass_kg;
    let mut max_drift: f64 = 0.0;
    let mut max_pitch: f64 = 0.0;
    for _ in 0..10_000 {
        plant.step(&mut state, &input, 1e-3);
        assert!(state.status.is_running(), "{:?}", state.status);
        let e = plant
            .multibody
            .invariants(&state.q, &state.dq, 0.0)
            .total_energy_j();
        max_drift = max_drift.max((e - e0).abs());
        max_pitch = max_pitch.max(state.q[4].abs());
    }
    // The body tumbled and the arm swung.
    assert!(state.q[6] - 1.2 > 1.0 || (state.q[6] - 1.2) < -1.0 || state.q[7].abs() > 1.0);
    assert!(state.q[5].abs() > 3.0, "yaw moved by {}", state.q[5]);
    assert!(max_pitch < 1.4);
    let rel_total = max_drift / e0.abs();
    let rel_internal = max_drift / internal_ke0;
    eprintln!(
        "energy drift: {max_drift:.3e} J, {rel_total:.3e} of |E0|, {rel_internal:.3e} of the internal kinetic energy"
    );
    assert!(rel_total < 1e-8, "relative drift {rel_total:e}");
    assert!(
        rel_internal < 1e-6,
        "drift relative to internal KE {rel_internal:e}"
    );
}

/// Zero gravity, no thrust, joint torques only: internal forces leave the total linear
/// momentum at zero, the centre of mass in place and the angular momentum constant.
#[test]
fn momentum_and_centre_of_mass_are_conserved_under_joint_torques() {
    let plant = plant_with(|p| p.environment.gravity_m_s2 = 0.0);
    let mut state = PlantState::at_rest([0.0, 0.0, 5.0, 0.1, -0.2, 0.3, 1.4, 0.3]);
    state.dq = [0.0; 8];
    state.dq[5] = 0.0;
    let inv0 = plant.multibody.invariants(&state.q, &state.dq, 0.0);
    assert!(inv0.linear_momentum_world.norm() < 1e-15);
    let mut max_dl: f64 = 0.0;
    let mut max_p: f64 = 0.0;
    let mut max_dcom: f64 = 0.0;
    for k in 0..5_000 {
        let t = k as f64 * 1e-3;
        let input = PlantInput {
            rotor_speed_commands_rad_s: [0.0; 4],
            joint_torques_nm: [0.004 * (3.0 * t).sin(), -0.002 * (5.0 * t).cos()],
        };
        plant.step(&mut state, &input, 1e-3);
        let inv = plant.multibody.invariants(&state.q, &state.dq, 0.0);
        max_p = max_p.max(inv.linear_momentum_world.norm());
        max_dcom = max_dcom.max((inv.com_world_m - inv0.com_world_m).norm());
        max_dl = max_dl.max((inv.angular_momentum_world - inv0.angular_momentum_world).norm());
    }
    // Angular momentum (zero at the start) is not a linear invariant of RK4: it drifts at the
    // integration error level only.
    eprintln!(
        "max |p| = {max_p:.3e} kg m/s, max |com - com0| = {max_dcom:.3e} m, max |L - L0| = {max_dl:.3e} kg m^2/s"
    );
    assert!(max_p < 1e-9, "linear momentum reached {max_p:e}");
    assert!(max_dcom < 1e-9, "the centre of mass moved by {max_dcom:e}");
    assert!(max_dl < 1e-10, "angular momentum drifted by {max_dl:e}");
    // The joints really moved, and the body moved in reaction.
    assert!((state.q[6] - 1.4).abs() > 0.05 || (state.q[7] - 0.3).abs() > 0.05);
    assert!(
        (Vec3::new(state.q[0], state.q[1], state.q[2]) - Vec3::new(0.0, 0.0, 5.0)).norm() > 1e-5
    );
}

#[test]
fn payload_attach_conserves_generalized_momentum_and_detach_keeps_dq() {
    let plant = plant_with(|_| {});
    let mb = &plant.multibody;
    let mut state = PlantState::at_rest([0.0, 0.0, 1.0, 0.05, -0.03, 0.2, 1.5, 0.1]);
    state.dq = [0.2, -0.1, 0.05, 0.3, -0.2, 0.1, 0.8, -0.6];
    let before = mb.generalized_momentum(&state.q, &state.dq, 0.0);
    let dq_before = state.dq;
    payload::attach(mb, &mut state, 0.15).unwrap();
    let after = mb.generalized_momentum(&state.q, &state.dq, 0.15);
    assert!((after - before).abs().max() < 1e-14);
    assert!(state.dq != dq_before, "the grasp changes the velocities");
    // A second attach is refused and changes nothing.
    let snapshot = state.clone();
    assert!(payload::attach(mb, &mut state, 0.1).is_err());
    assert_eq!(state, snapshot);
    let dq_carried = state.dq;
    let (mass, _) = payload::detach(mb, &mut state).unwrap();
    assert_eq!(mass, 0.15);
    assert_eq!(state.dq, dq_carried);
    assert_eq!(state.payload_kg, 0.0);
    assert!(payload::detach(mb, &mut state).is_err());
}

#[test]
fn pick_needs_the_gripper_near_the_payload() {
    let plant = plant_with(|_| {});
    let mb = &plant.multibody;
    let mut state = PlantState::hovering_at(0.0, 0.0, 1.0, 0.0);
    let mut far = payload::Payload::resting(0.15, Vec3::new(1.0, 0.0, 0.815));
    let err = far.pick(mb, &mut state, 0.05).unwrap_err();
    assert!(
        err.to_string().contains("1.000 m from the payload"),
        "{err}"
    );
    assert_eq!(state.payload_kg, 0.0);
    let mut near = payload::Payload::resting(0.15, Vec3::new(0.0, 0.01, 0.815));
    near.pick(mb, &mut state, 0.05).unwrap();
    assert!(near.carried);
    assert_eq!(state.payload_kg, 0.15);
}
