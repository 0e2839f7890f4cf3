//! What a run records: one [`Sample`] of an instant, taken from the closed loop's state by
//! [`sample_of`], handed to a [`Recorder`] (the CSV, the metrics, the figures' trace, the
//! app's plot history) by the one step loop, [`Simulation::step`].

use super::{EventRecord, SimState, Simulation};

/// One recorded instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Desired q (phi, theta: what the X/Y laws asked for).
    pub q_desired: [f64; 8],
    /// Actual q.
    pub q: [f64; 8],
    /// Desired end-effector (x, y, z, roll, pitch, yaw).
    pub ee_desired: [f64; 6],
    /// Actual end-effector (x, y, z, roll, pitch, yaw).
    pub ee: [f64; 6],
    /// Actual rotor speeds, rad/s.
    pub rotor_speeds_rad_s: [f64; 4],
    /// Commanded thrust, N.
    pub thrust_n: f64,
    /// Commanded moments, N m.
    pub moments_nm: [f64; 3],
    /// Applied joint torques (after the servo limits), N m.
    pub joint_torques_nm: [f64; 2],
    /// Payload in the gripper, kg.
    pub payload_kg: f64,
    /// Saturation: any rotor, servo 1, servo 2, tilt limit.
    pub saturated: [bool; 4],
    /// Each channel's compensation signal (RIC u_k, FMRLC p).
    pub compensation: [f64; 8],
    /// The wind at the vehicle, {E}, m/s (zero without disturbances).
    pub wind_m_s: [f64; 3],
    /// The external pushes' total force (at the body and at the end effector), {E}, N (zero
    /// without disturbances).
    pub push_force_n: [f64; 3],
    /// Each rotor's effectiveness (1: healthy).
    pub rotor_effectiveness: [f64; 4],
    /// The `q` the controller saw at its last step (noisy, delayed; `q` without sensors).
    pub q_measured: [f64; 8],
}

/// The sample of the current state.
pub fn sample_of(sim: &Simulation, s: &SimState) -> Sample {
    let ee = sim.ee_actual(s);
    let ee_d = sim.ee_desired(s);
    let six = |e: &crate::kinematics::EePose| {
        [
            e.position[0],
            e.position[1],
            e.position[2],
            e.gripper_rpy[0],
            e.gripper_rpy[1],
            e.gripper_rpy[2],
        ]
    };
    let lim = sim.plant.params().arm.joint1_max_torque_n_m;
    let lim2 = sim.plant.params().arm.joint2_max_torque_n_m;
    let tm = s.output.joint_torques_nm;
    let air = sim.air(s);
    Sample {
        time_s: s.plant.time_s,
        q_desired: sim.q_desired(s),
        q: s.plant.q,
        ee_desired: six(&ee_d),
        ee: six(&ee),
        rotor_speeds_rad_s: s.plant.rotor_speeds_rad_s,
        thrust_n: s.output.thrust_n,
        moments_nm: s.output.moments_nm,
        joint_torques_nm: [tm[0].clamp(-lim, lim), tm[1].clamp(-lim2, lim2)],
        payload_kg: s.plant.payload_kg,
        saturated: [
            s.mixer_output.any_saturated() || s.saturation.rotors.iter().any(|&x| x),
            s.saturation.joints[0],
            s.saturation.joints[1],
            s.output.tilt_limited,
        ],
        compensation: s.output.compensation,
        wind_m_s: air.wind_m_s,
        push_force_n: air.total_push_n(),
        rotor_effectiveness: air.rotor_effectiveness,
        q_measured: sim.measured(s).0,
    }
}

/// Something that takes the samples of a run as they are recorded.
pub trait Recorder {
    /// One sample; `events` is the payload event log so far (it only grows).
    fn record(&mut self, sample: &Sample, events: &[EventRecord]);
}

impl<F: FnMut(&Sample, &[EventRecord])> Recorder for F {
    fn record(&mut self, sample: &Sample, events: &[EventRecord]) {
        self(sample, events)
    }
}

/// Several recorders fed the same samples.
#[derive(Debug, Default)]
pub struct Fanout<'a> {
    /// The recorders, in order.
    pub recorders: Vec<&'a mut dyn Recorder>,
}

impl std::fmt::Debug for dyn Recorder + '_ {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Recorder")
    }
}

impl Recorder for Fanout<'_> {
    fn record(&mut self, sample: &Sample, events: &[EventRecord]) {
        for r in &mut self.recorders {
            r.record(sample, events);
        }
    }
}
