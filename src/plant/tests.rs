//! The plant step's two builds (AVX2 and the baseline instruction set) against each other.

use super::*;
use crate::rotors::Mixer;
use proptest::prelude::*;

/// The bits of everything a step writes.
fn bits(s: &PlantState) -> Vec<u64> {
    let mut v: Vec<u64> = [s.time_s, s.payload_kg]
        .iter()
        .chain(&s.q)
        .chain(&s.dq)
        .chain(&s.rotor_speeds_rad_s)
        .map(|x| x.to_bits())
        .collect();
    if let Some(b) = &s.so3 {
        v.extend(
            b.quat_wxyz
                .iter()
                .chain(&b.omega_body_rad_s)
                .map(|x| x.to_bits()),
        );
    }
    v
}

fn plants() -> [Plant; 3] {
    let mut lagged = Params::default();
    lagged.rotors.motor_lag = true;
    [
        Plant::new(Params::default()).expect("default parameters"),
        Plant::new(Params::default())
            .expect("default parameters")
            .with_drag(),
        Plant::new(lagged).expect("lagged rotors"),
    ]
}

fn a3(r: f64) -> impl Strategy<Value = [f64; 3]> {
    [-r..r, -r..r, -r..r]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Each plant (calm, with drag, with lagging rotors) from a random state, in calm or
    /// disturbed air, 50 steps (some tilted past the Euler chart onto SO(3), some low enough
    /// for the arm or a rotor to touch the ground): the AVX2 build and the portable one write
    /// the same bits and stop the same way.
    #[test]
    fn the_avx2_step_is_the_portable_step_bit_for_bit(
        which in 0usize..3,
        disturbed in any::<bool>(),
        rates in [-3.0..3.0f64, -3.0..3.0, -3.0..3.0, -6.0..6.0, -6.0..6.0, -6.0..6.0, -6.0..6.0, -6.0..6.0],
        tilt in [-1.7..1.7f64, -1.7..1.7],
        joints in [-1.0..3.0f64, -2.0..2.0],
        payload in prop_oneof![Just(0.0), 0.0..0.3f64],
        wind in a3(6.0),
        push in a3(3.0),
        moment in a3(0.2),
        ee in a3(1.0),
        effectiveness in [0.5..1.0f64, 0.5..1.0, 0.5..1.0, 0.5..1.0],
        thrust in 0.0..40.0f64,
        height in 0.1..1.5f64,
        torques in [-0.3..0.3f64, -0.3..0.3],
    ) {
        #[cfg(target_arch = "x86_64")]
        {
            prop_assume!(std::arch::is_x86_feature_detected!("avx2"));
            let plant = &plants()[which];
            let air = if disturbed {
                Air {
                    wind_m_s: wind,
                    push_force_world_n: push,
                    push_moment_world_nm: moment,
                    push_ee_force_world_n: ee,
                    rotor_effectiveness: effectiveness,
                }
            } else {
                Air::CALM
            };
            let mixer = Mixer::new(&plant.rotors).expect("a mixer");
            let input = PlantInput {
                rotor_speed_commands_rad_s: mixer.mix(thrust, [0.01, -0.02, 0.005]).speeds_rad_s,
                joint_torques_nm: torques,
            };
            let mut start = PlantState::hovering_at(0.3, -0.2, height, 0.4);
            start.q[idx::PHI] = tilt[0];
            start.q[idx::THETA] = tilt[1];
            start.q[idx::THETA1] = joints[0];
            start.q[idx::THETA2] = joints[1];
            start.dq = rates;
            start.payload_kg = payload;
            let (mut fast, mut portable) = (start.clone(), start);
            for _ in 0..50 {
                // SAFETY: AVX2 was detected above.
                #[allow(unsafe_code)]
                let a = unsafe { plant.step_in_avx(&mut fast, &input, &air, 1e-3) };
                let b = plant.step_in_portable(&mut portable, &input, &air, 1e-3);
                prop_assert_eq!(a, b);
                prop_assert_eq!(bits(&fast), bits(&portable));
                prop_assert_eq!(&fast.status, &portable.status);
            }
        }
    }
}
