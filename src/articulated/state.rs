//! Any vehicle's floating state and its RK4 step: the base's pose (a unit quaternion, so no
//! attitude is singular) and velocity, the joints, the rotors' speeds when they lag; rotor
//! commands saturated to `[0, max]`, joint efforts to their limits, rotor faults, drag on the
//! airspeed in a wind and pushes, the joints' viscous damping, inelastic stops at the joint
//! limits, and the ground plane `z = 0` ending the run.

use super::rotors::{air_force, rotor_wrench};
use super::{Data, forward_dynamics, motion_from_six};
use crate::frames::{Pose, Vec3, quat_normalized, quat_rate, rotation_from_quat};
use crate::plant::SimStatus;
use crate::spatial::Motion;
use crate::vehicle::Vehicle;

/// The state of any vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatingState {
    /// Time, s.
    pub time_s: f64,
    /// The base origin in the world, m.
    pub position_m: Vec3,
    /// `world_from_base` as a unit quaternion `[w, x, y, z]`.
    pub quat_wxyz: [f64; 4],
    /// The base's spatial velocity in base coordinates.
    pub v_base: Motion,
    /// The joints' positions, rad or m, in the vehicle's order.
    pub q: Vec<f64>,
    /// The joints' rates.
    pub dq: Vec<f64>,
    /// The rotors' speeds, rad/s (followed by the commands at once without lag).
    pub rotor_speeds_rad_s: Vec<f64>,
    /// The payload in the gripper, kg (0: none).
    pub payload_kg: f64,
    /// Running, or why it stopped.
    pub status: SimStatus,
}

impl FloatingState {
    /// At rest, level, the base origin at `position_m`, the joints at their rest positions.
    pub fn at_rest(vehicle: &Vehicle, position_m: Vec3) -> Self {
        Self {
            time_s: 0.0,
            position_m,
            quat_wxyz: [1.0, 0.0, 0.0, 0.0],
            v_base: Motion::zero(),
            q: vehicle.rest_positions(),
            dq: vec![0.0; vehicle.joint_count()],
            rotor_speeds_rad_s: vec![0.0; vehicle.rotors.len()],
            payload_kg: 0.0,
            status: SimStatus::Running,
        }
    }

    /// `world_from_base`.
    pub fn world_from_base(&self) -> Pose {
        Pose::new(rotation_from_quat(&self.quat_wxyz), self.position_m)
    }
}

/// What drives a step: held over it.
#[derive(Clone, Debug, PartialEq)]
pub struct StepInput {
    /// Each rotor's speed command, rad/s (saturated to `[0, max]`).
    pub rotor_speed_commands_rad_s: Vec<f64>,
    /// Each joint's actuator effort, N m or N (saturated to its limit).
    pub joint_efforts: Vec<f64>,
    /// Each rotor's effectiveness in `[0, 1]` (a fault; 1: sound).
    pub effectiveness: Vec<f64>,
    /// The air and pushes (`None`: the paper's calm model, no drag).
    pub air: Option<AirInput>,
}

/// What the world does to the vehicle besides gravity and its rotors, held over a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AirInput {
    /// The wind at the vehicle, m/s, world coordinates (drag acts on the airspeed).
    pub wind_world_m_s: Vec3,
    /// A push on the base at its origin, N, world coordinates.
    pub push_world_n: Vec3,
}

impl StepInput {
    /// Every rotor at `speed_rad_s`, no effort, no fault.
    pub fn uniform(vehicle: &Vehicle, speed_rad_s: f64) -> Self {
        Self {
            rotor_speed_commands_rad_s: vec![speed_rad_s; vehicle.rotors.len()],
            joint_efforts: vec![0.0; vehicle.joint_count()],
            effectiveness: vec![1.0; vehicle.rotors.len()],
            air: None,
        }
    }
}

/// How the step treats the rotors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StepOptions {
    /// First-order motor lag with each rotor's time constants (else speeds follow at once).
    pub motor_lag: bool,
}

/// The step's buffers, sized once for a vehicle (so a step allocates nothing).
#[derive(Clone, Debug)]
pub struct StepScratch {
    y0: Vec<f64>,
    at: Vec<f64>,
    k: [Vec<f64>; 4],
    tau: Vec<f64>,
    commands: Vec<f64>,
}

impl StepScratch {
    /// No buffers (a placeholder while a step holds them).
    fn empty() -> Self {
        Self {
            y0: Vec::new(),
            at: Vec::new(),
            k: std::array::from_fn(|_| Vec::new()),
            tau: Vec::new(),
            commands: Vec::new(),
        }
    }

    /// Buffers for `vehicle`.
    pub fn new(vehicle: &Vehicle) -> Self {
        let nj = vehicle.joint_count();
        let n = 13 + 2 * nj + vehicle.rotors.len();
        Self {
            y0: Vec::with_capacity(n),
            at: vec![0.0; n],
            k: std::array::from_fn(|_| vec![0.0; n]),
            tau: vec![0.0; 6 + nj],
            commands: vec![0.0; vehicle.rotors.len()],
        }
    }
}

/// The flat RK4 state: position 3, quaternion 4, joints n, base velocity 6, joint rates n,
/// rotor speeds (lagged only) r.
fn pack(s: &FloatingState, lag: bool, y: &mut Vec<f64>) {
    y.clear();
    y.extend_from_slice(s.position_m.as_slice());
    y.extend_from_slice(&s.quat_wxyz);
    y.extend_from_slice(&s.q);
    y.extend_from_slice(&super::motion_to_six(&s.v_base));
    y.extend_from_slice(&s.dq);
    if lag {
        y.extend_from_slice(&s.rotor_speeds_rad_s);
    }
}

fn unpack(y: &[f64], nj: usize, s: &mut FloatingState, lag: bool) {
    s.position_m = Vec3::new(y[0], y[1], y[2]);
    s.quat_wxyz = quat_normalized(&[y[3], y[4], y[5], y[6]]);
    s.q.copy_from_slice(&y[7..7 + nj]);
    s.v_base = motion_from_six(&y[7 + nj..13 + nj]);
    s.dq.copy_from_slice(&y[13 + nj..13 + 2 * nj]);
    if lag {
        s.rotor_speeds_rad_s.copy_from_slice(&y[13 + 2 * nj..]);
    }
}

/// What a step holds over its stages: the saturated speed commands, the input, the lag.
struct Drive<'a> {
    commands: &'a [f64],
    input: &'a StepInput,
    lag: bool,
}

/// `dy/dt` at `y` into `out` (`tau` the generalized force's scratch).
fn derivative(
    vehicle: &Vehicle,
    data: &mut Data,
    y: &[f64],
    drive: &Drive,
    tau: &mut [f64],
    out: &mut [f64],
) -> Result<(), String> {
    let Drive {
        commands,
        input,
        lag,
    } = *drive;
    let nj = vehicle.joint_count();
    let nr = vehicle.rotors.len();
    let quat = [y[3], y[4], y[5], y[6]];
    let pose = Pose::new(
        rotation_from_quat(&quat_normalized(&quat)),
        Vec3::new(y[0], y[1], y[2]),
    );
    let q = &y[7..7 + nj];
    let v_base = motion_from_six(&y[7 + nj..13 + nj]);
    let dq = &y[13 + nj..13 + 2 * nj];
    let speeds = if lag { &y[13 + 2 * nj..] } else { commands };
    let mut wrench = rotor_wrench(vehicle, speeds, &input.effectiveness, &v_base.ang);
    if let Some(air) = &input.air {
        let airspeed = v_base.lin - pose.rotation.tr_mul(&air.wind_world_m_s);
        wrench.lin +=
            air_force(vehicle, speeds, &airspeed) + pose.rotation.tr_mul(&air.push_world_n);
    }
    tau[..6].copy_from_slice(&super::force_to_six(&wrench));
    for (k, b) in vehicle.bodies[1..].iter().enumerate() {
        let l = &b.limits;
        tau[6 + k] = input.joint_efforts[k].clamp(-l.effort, l.effort) - l.damping * dq[k];
    }
    forward_dynamics(vehicle, data, &pose, q, &v_base, dq, tau)
        .map_err(|e| format!("the dynamics has no answer ({e:?})"))?;
    let lin = pose.rotation * v_base.lin;
    out[..3].copy_from_slice(lin.as_slice());
    out[3..7].copy_from_slice(&quat_rate(&quat, &v_base.ang));
    out[7..7 + nj].copy_from_slice(dq);
    out[7 + nj..13 + 2 * nj].copy_from_slice(&data.acc);
    if lag {
        for k in 0..nr {
            let r = &vehicle.rotors[k];
            let w = speeds[k];
            let tau_s = if commands[k] > w {
                r.time_constant_up_s
            } else {
                r.time_constant_down_s
            };
            out[13 + 2 * nj + k] = if tau_s > 0.0 {
                (commands[k] - w) / tau_s
            } else {
                0.0
            };
        }
    }
    Ok(())
}

/// One RK4 step of `dt_s` with `input` held. A stopped state is left as it is; a state that
/// stops (the ground touched, the dynamics without an answer, a number not finite) says why in
/// its status.
pub fn step(
    vehicle: &Vehicle,
    data: &mut Data,
    state: &mut FloatingState,
    input: &StepInput,
    dt_s: f64,
    options: StepOptions,
) {
    if !state.status.is_running() {
        return;
    }
    let lag = options.motor_lag;
    let nj = vehicle.joint_count();
    let mut sc = std::mem::replace(&mut data.step, StepScratch::empty());
    for ((c, cmd), r) in sc
        .commands
        .iter_mut()
        .zip(&input.rotor_speed_commands_rad_s)
        .zip(&vehicle.rotors)
    {
        *c = if cmd.is_nan() {
            0.0
        } else {
            cmd.clamp(0.0, r.max_speed_rad_s)
        };
    }
    if lag {
        // Speeds at once when the lag is 0.
        for (k, r) in vehicle.rotors.iter().enumerate() {
            if r.time_constant_up_s == 0.0 && r.time_constant_down_s == 0.0 {
                state.rotor_speeds_rad_s[k] = sc.commands[k];
            }
        }
    }
    data.set_payload(vehicle, state.payload_kg);
    let mut near = data.take_near_buffer();
    near.clear();
    near.extend(state.q.iter().map(|&q| crate::math::SinCosNear::new(q)));
    data.near = Some(near);
    pack(state, lag, &mut sc.y0);
    let n = sc.y0.len();
    sc.at[..n].copy_from_slice(&sc.y0);
    let steps = [0.5 * dt_s, 0.5 * dt_s, dt_s];
    for stage in 0..4 {
        let (k_stage, at) = (&mut sc.k[stage], &sc.at[..n]);
        let drive = Drive {
            commands: &sc.commands,
            input,
            lag,
        };
        if let Err(reason) = derivative(vehicle, data, at, &drive, &mut sc.tau, &mut k_stage[..n]) {
            data.step = sc;
            data.near_off();
            state.status = SimStatus::Diverged {
                time_s: state.time_s,
                reason,
            };
            return;
        }
        if stage < 3 {
            for i in 0..n {
                sc.at[i] = sc.y0[i] + steps[stage] * sc.k[stage][i];
            }
        }
    }
    let k = &sc.k;
    for i in 0..n {
        sc.y0[i] += dt_s / 6.0 * (((k[0][i] + 2.0 * k[1][i]) + 2.0 * k[2][i]) + k[3][i]);
    }
    let y = &sc.y0;
    unpack(y, nj, state, lag);
    if !lag {
        state.rotor_speeds_rad_s.copy_from_slice(&sc.commands);
    }
    let finite = y.iter().all(|v| v.is_finite());
    data.step = sc;
    data.near_off();
    state.time_s += dt_s;
    // Inelastic stops at the joint limits.
    for (k, b) in vehicle.bodies[1..].iter().enumerate() {
        let l = &b.limits;
        if state.q[k] < l.lower {
            state.q[k] = l.lower;
            state.dq[k] = state.dq[k].max(0.0);
        } else if state.q[k] > l.upper {
            state.q[k] = l.upper;
            state.dq[k] = state.dq[k].min(0.0);
        }
    }
    if !finite {
        state.status = SimStatus::Diverged {
            time_s: state.time_s,
            reason: "a number of the state is not finite".into(),
        };
    } else if let Some(reason) = ground_contact(vehicle, data, state) {
        state.status = SimStatus::Crashed {
            time_s: state.time_s,
            reason,
        };
    }
}

/// Picks a payload of `mass_kg` at rest in the world with the gripper: the generalized momentum
/// is kept (`M_after v_after = M_before v_before`, the pick an inelastic capture), the payload
/// then a point mass at the end effector. `Err` when the state cannot take it (a mass not
/// finite or below 0, a payload already held).
pub fn pick(
    vehicle: &Vehicle,
    data: &mut Data,
    state: &mut FloatingState,
    mass_kg: f64,
) -> Result<(), String> {
    if !(mass_kg.is_finite() && mass_kg > 0.0) {
        return Err(format!(
            "a payload's mass is a finite number above 0 kg, got {mass_kg}"
        ));
    }
    if state.payload_kg > 0.0 {
        return Err(format!(
            "the gripper holds {} kg already: place it first",
            state.payload_kg
        ));
    }
    let nv = vehicle.nv();
    let pose = state.world_from_base();
    super::forward_kinematics(vehicle, data, &pose, &state.q);
    super::crba::crba_after_fk(vehicle, data);
    let mut v: Vec<f64> = super::motion_to_six(&state.v_base).to_vec();
    v.extend_from_slice(&state.dq);
    let mut momentum = vec![0.0; nv];
    for r in 0..nv {
        momentum[r] = (0..nv).map(|c| data.mass_at(r, c) * v[c]).sum();
    }
    data.set_payload(vehicle, mass_kg);
    super::crba::crba_after_fk(vehicle, data);
    data.chol.copy_from_slice(&data.mass);
    super::forward::cholesky_in_place(&mut data.chol, nv)
        .map_err(|k| format!("the mass matrix with the payload is singular at coordinate {k}"))?;
    super::forward::cholesky_solve(&data.chol, nv, &mut momentum);
    state.v_base = motion_from_six(&momentum[..6]);
    state.dq.copy_from_slice(&momentum[6..]);
    state.payload_kg = mass_kg;
    Ok(())
}

/// Places the payload: the vehicle lets go, its velocity continuous; the mass placed, kg.
pub fn place(state: &mut FloatingState) -> f64 {
    std::mem::take(&mut state.payload_kg)
}

/// What touches the ground plane `z = 0`, if anything: a link's origin, a rotor's hub or the
/// end effector. Nothing is checked while the base is higher than the vehicle reaches.
pub fn ground_contact(vehicle: &Vehicle, data: &mut Data, state: &FloatingState) -> Option<String> {
    if state.position_m.z > vehicle.reach_m() {
        return None;
    }
    super::forward_kinematics(vehicle, data, &state.world_from_base(), &state.q);
    // (which: 0 a link, 1 a rotor, 2 the gripper; its index; the point)
    let mut lowest: Option<(u8, usize, Vec3)> = None;
    let mut consider = |which: u8, k: usize, p: Vec3| {
        if p.z <= 0.0 && lowest.as_ref().is_none_or(|(_, _, l)| p.z < l.z) {
            lowest = Some((which, k, p));
        }
    };
    for (k, f) in vehicle.frames.iter().enumerate() {
        let p = data.world_from_body[f.body].transform_point(&f.body_from_frame.translation);
        consider(0, k, p);
    }
    let base = data.world_from_body[0];
    for (k, r) in vehicle.rotors.iter().enumerate() {
        consider(1, k, base.transform_point(&r.position_m));
    }
    let ee = &vehicle.end_effector;
    consider(
        2,
        0,
        data.world_from_body[ee.body].transform_point(&ee.body_from_ee.translation),
    );
    lowest.map(|(which, k, p)| {
        let name = match which {
            0 => format!("link \"{}\"", vehicle.frames[k].name),
            1 => format!("rotor \"{}\"", vehicle.rotors[k].name),
            _ => "the gripper".to_string(),
        };
        format!(
            "{name} touched the ground (z = {:.4} m) at x = {:.3} m, y = {:.3} m",
            p.z, p.x, p.y
        )
    })
}
