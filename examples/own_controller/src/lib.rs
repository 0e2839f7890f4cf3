//! A controller of your own for QMS: a PD law that hovers and tracks the plan. It commands
//! thrust and attitude (QMS's attitude loop turns the attitude into moments) and flies the
//! arm by QMS's computed torque. Register it and every front end flies it by name.

use qms::control::arm::computed_torque_nm;
use qms::control::{
    Command, ControlInput, ControlLaw, ControlStep, ControllerState, CustomController,
};
use std::sync::Arc;

/// Position PD gains (per unit mass: 1/s^2 and 1/s) and the joints' (per unit inertia).
#[derive(Clone, Copy, Debug)]
pub struct HoverPd {
    /// Position P, 1/s^2.
    pub k_p: f64,
    /// Position D, 1/s.
    pub k_d: f64,
    /// Joint P, 1/s^2.
    pub joint_k_p: f64,
    /// Joint D, 1/s.
    pub joint_k_d: f64,
}

impl ControlLaw for HoverPd {
    fn name(&self) -> &str {
        "hover-pd"
    }

    fn initial_state(&self) -> ControllerState {
        ControllerState::new(()) // a PD remembers nothing
    }

    fn step(&self, _state: &mut ControllerState, input: &ControlInput<'_>) -> ControlStep {
        let (q, dq, sp) = (input.q, input.dq, &input.setpoint.q6);
        let g = input.cascade.gravity_m_s2;
        // The acceleration toward the plan (X, Y, Z are q[0..3]; the plan's first three).
        let acc: [f64; 3] = std::array::from_fn(|k| {
            sp[k].acc + self.k_p * (sp[k].pos - q[k]) + self.k_d * (sp[k].vel - dq[k])
        });
        // Tilt toward it, at the plan's yaw (small angles), and hold the weight up.
        let (s, c) = qms::math::sin_cos(q[5]);
        let pitch = ((acc[0] * c + acc[1] * s) / g).clamp(-0.4, 0.4);
        let roll = ((acc[0] * s - acc[1] * c) / g).clamp(-0.4, 0.4);
        let mass_kg = input.cascade.nominal_mass_kg + input.payload_kg;
        let tilt = (qms::math::cos(q[3]) * qms::math::cos(q[4])).max(0.5);
        let gains = (self.joint_k_p, self.joint_k_d);
        let joints = [sp[4], sp[5]];
        ControlStep::of(Command::ThrustAttitude {
            thrust_n: mass_kg * (g + acc[2]) / tilt,
            attitude_rad: [roll, pitch, sp[3].pos],
            joint_torques_nm: computed_torque_nm(
                input.model,
                q,
                dq,
                joints,
                acc,
                gains,
                input.payload_kg,
            ),
        })
    }
}

/// The controller to register: the law and its period (1 ms).
pub fn controller() -> CustomController {
    let law = HoverPd {
        k_p: 36.0,
        k_d: 12.0,
        joint_k_p: 1600.0,
        joint_k_d: 80.0,
    };
    CustomController {
        law: Arc::new(law),
        period_s: 0.001,
    }
}
