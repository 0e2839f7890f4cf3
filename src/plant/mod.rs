//! The plant as a system: parameters and derived models in [`Plant`] (no state), the state in
//! [`PlantState`], advanced by [`Plant::step`] (RK4, fixed step, allocation-free).
//!
//! Actuators saturate in the plant: rotor speed commands are clamped to [0, Wmax] and joint
//! torques to the servo limits. A non-finite or runaway state stops the simulation in
//! [`SimStatus::Diverged`]; the vehicle or the arm touching the ground plane Z = 0 stops it in
//! [`SimStatus::Crashed`]. A stopped state is never advanced again until it is reset.

pub mod drag;

pub use drag::DragModel;

use crate::dynamics::{AngleTrig, AngleTrigNear, BodyWrench, DynamicsError, Multibody};
use crate::frames::{Mat3, Pose, Vec3};
use crate::input::InputError;
use crate::integrator::{Derivative, rk4_step};
use crate::kinematics::{Q, idx};
use crate::math;
use crate::params::Params;
use crate::rotors::{HeldRotors, MotorLag, RotorModel};
use crate::spatial::{Force, Motion};
use std::f64::consts::FRAC_PI_2;

/// Whether the simulation runs, and if not, why.
#[derive(Clone, Debug, PartialEq, Default, serde::Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum SimStatus {
    /// Advancing.
    #[default]
    Running,
    /// Stopped: the state became non-finite or ran away.
    Diverged {
        /// When, s.
        #[serde(serialize_with = "time_to_the_nanosecond")]
        time_s: f64,
        /// What happened.
        reason: String,
    },
    /// Stopped: the vehicle or the arm touched the ground.
    Crashed {
        /// When, s.
        #[serde(serialize_with = "time_to_the_nanosecond")]
        time_s: f64,
        /// What touched, where.
        reason: String,
    },
}

/// A stop's time as JSON gives it: rounded to the nanosecond, so the sum of a thousand 1 ms
/// steps reads 40.516, not 40.515999999996275 (the state keeps the sum itself; only steps
/// finer than a nanosecond would lose digits here).
fn time_to_the_nanosecond<S: serde::Serializer>(time_s: &f64, ser: S) -> Result<S::Ok, S::Error> {
    let rounded = (time_s * 1e9).round() / 1e9;
    ser.serialize_f64(if rounded.is_finite() {
        rounded
    } else {
        *time_s
    })
}

impl SimStatus {
    /// Whether the simulation still runs.
    pub fn is_running(&self) -> bool {
        matches!(self, SimStatus::Running)
    }

    /// Why it stopped, if it did.
    pub fn reason(&self) -> Option<&str> {
        match self {
            SimStatus::Running => None,
            SimStatus::Diverged { reason, .. } | SimStatus::Crashed { reason, .. } => Some(reason),
        }
    }
}

/// What the world does to the vehicle over a step besides gravity (docs/model.md, "Air and
/// external forces", "Rotor faults"): the wind at the vehicle, external pushes at the body
/// origin and at the end effector, and each rotor's effectiveness.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Air {
    /// The air's velocity in {E} at the vehicle, m/s (acts only through the drag).
    pub wind_m_s: [f64; 3],
    /// An external force at the body origin, in {E}, N.
    pub push_force_world_n: [f64; 3],
    /// An external moment on the body, in {E}, N m.
    pub push_moment_world_nm: [f64; 3],
    /// An external force at the end effector (the gripper's point), in {E}, N.
    pub push_ee_force_world_n: [f64; 3],
    /// Each rotor's fraction of thrust and drag moment, in [0, 1] (1: healthy).
    pub rotor_effectiveness: [f64; 4],
}

impl Default for Air {
    fn default() -> Self {
        Air::CALM
    }
}

impl Air {
    /// Still air, no push, healthy rotors.
    pub const CALM: Air = Air {
        wind_m_s: [0.0; 3],
        push_force_world_n: [0.0; 3],
        push_moment_world_nm: [0.0; 3],
        push_ee_force_world_n: [0.0; 3],
        rotor_effectiveness: [1.0; 4],
    };

    /// Whether this is [`Air::CALM`].
    pub fn is_calm(&self) -> bool {
        *self == Air::CALM
    }

    /// The total external force (both pushes), {E}, N.
    pub fn total_push_n(&self) -> [f64; 3] {
        std::array::from_fn(|k| self.push_force_world_n[k] + self.push_ee_force_world_n[k])
    }
}

/// The plant's state: everything that changes while it runs.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantState {
    /// Simulation time, s.
    pub time_s: f64,
    /// `q = [X, Y, Z, phi, theta, psi, theta1, theta2]`, m and rad.
    pub q: Q,
    /// `dq/dt`, m/s and rad/s.
    pub dq: Q,
    /// Actual rotor speeds, rad/s (equal to the last commands without motor lag).
    pub rotor_speeds_rad_s: [f64; 4],
    /// Mass of the payload in the gripper, kg (0 when none).
    pub payload_kg: f64,
    /// Running, diverged or crashed.
    pub status: SimStatus,
    /// The floating base's attitude on SO(3) while the vehicle is tilted far ([`So3Base`]);
    /// `None` in the Euler chart (every flight of the paper).
    pub so3: Option<So3Base>,
}

/// The base's attitude as a unit quaternion and its body angular velocity: the state of the
/// attitude while the pitch is beyond the Euler chart's good region (docs/model.md, "Tumbles").
/// `q` and `dq` then carry the Euler angles and rates read from it (the output, the
/// controller's view, the files); near pitch +-90 degrees the Euler rates grow without bound
/// while this stays regular.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct So3Base {
    /// `world_from_body` as `[w, x, y, z]`.
    pub quat_wxyz: [f64; 4],
    /// Body angular velocity in {B}, rad/s.
    pub omega_body_rad_s: [f64; 3],
}

/// The plant leaves the Euler chart for SO(3) when `|cos theta|` falls below this (pitch
/// beyond 60 degrees)...
pub const SO3_ENTER_COS: f64 = 0.5;
/// ...and returns when it rises above this (pitch within 45 degrees).
pub const SO3_LEAVE_COS: f64 = 0.707;

impl So3Base {
    /// The attitude of Euler angles and rates (exact wherever `Jv` is regular).
    pub fn from_euler(q: &Q, dq: &Q) -> Self {
        let trig = crate::frames::EulerTrig::new(q[idx::PHI], q[idx::THETA], q[idx::PSI]);
        let omega = trig.body_rate(&Vec3::new(dq[idx::PHI], dq[idx::THETA], dq[idx::PSI]));
        Self {
            quat_wxyz: crate::frames::quat_from_rotation(&trig.world_from_body()),
            omega_body_rad_s: [omega.x, omega.y, omega.z],
        }
    }

    /// Write the Euler angles and rates of this attitude into `q` and `dq`, `phi` and `psi`
    /// continued from their previous values (no jump of 2 pi).
    pub fn write_euler(&self, q: &mut Q, dq: &mut Q) {
        let r = crate::frames::rotation_from_quat(&self.quat_wxyz);
        let eta = crate::frames::euler_zyx_from_rotation(&r);
        let phi = q[idx::PHI] + crate::frames::wrap_angle(eta.x - q[idx::PHI]);
        let psi = q[idx::PSI] + crate::frames::wrap_angle(eta.z - q[idx::PSI]);
        q[idx::PHI] = phi;
        q[idx::THETA] = eta.y;
        q[idx::PSI] = psi;
        let trig = crate::frames::EulerTrig::new(phi, eta.y, psi);
        if trig.ct.abs() > 1e-9 {
            let [wx, wy, wz] = self.omega_body_rad_s;
            let deta = trig.jv_inverse() * Vec3::new(wx, wy, wz);
            dq[idx::PHI] = deta.x;
            dq[idx::THETA] = deta.y;
            dq[idx::PSI] = deta.z;
        }
    }
}

impl PlantState {
    /// At rest at `q` (rotors stopped, no payload, time 0).
    pub fn at_rest(q: Q) -> Self {
        Self {
            time_s: 0.0,
            q,
            dq: [0.0; 8],
            rotor_speeds_rad_s: [0.0; 4],
            payload_kg: 0.0,
            status: SimStatus::Running,
            so3: None,
        }
    }

    /// At rest at (X, Y, Z) with psi and the arm at home (theta1 = pi/2, theta2 = 0).
    pub fn hovering_at(x_m: f64, y_m: f64, z_m: f64, psi_rad: f64) -> Self {
        Self::at_rest([x_m, y_m, z_m, 0.0, 0.0, psi_rad, FRAC_PI_2, 0.0])
    }
}

/// The plant's inputs, held over a step (zero-order hold).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PlantInput {
    /// Rotor speed commands, rad/s.
    pub rotor_speed_commands_rad_s: [f64; 4],
    /// Joint torque commands Tm1, Tm2, N m.
    pub joint_torques_nm: [f64; 2],
}

/// Which actuators the plant clamped in a step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ActuatorSaturation {
    /// Rotor commands clamped to [0, Wmax].
    pub rotors: [bool; 4],
    /// Joint torques clamped to the servo limits.
    pub joints: [bool; 2],
}

/// Bounds beyond which the state counts as runaway.
pub mod runaway {
    /// |X|, |Y|, |Z| limit, m.
    pub const POSITION_M: f64 = 1.0e4;
    /// Linear speed limit, m/s.
    pub const SPEED_M_S: f64 = 1.0e3;
    /// Angular rate limit (Euler and joint rates), rad/s.
    pub const RATE_RAD_S: f64 = 1.0e4;
}

/// The plant system: parameters and the models derived from them. Holds no state, so one
/// `Plant` can advance any number of [`PlantState`]s.
#[derive(Clone, Debug)]
pub struct Plant {
    params: Params,
    /// Drag on the airspeed, when the run has air effects ([`Plant::with_drag`]); `None`
    /// flies the paper's drag-free model.
    pub drag: Option<DragModel>,
    /// The multibody model.
    pub multibody: Multibody,
    /// The plant's true rotors.
    pub rotors: RotorModel,
    lag: Option<MotorLag>,
    joint_torque_limits_nm: [f64; 2],
}

impl Plant {
    /// A plant from validated parameters; the validation errors otherwise.
    pub fn new(params: Params) -> Result<Self, Vec<InputError>> {
        let errors = params.validate();
        if !errors.is_empty() {
            return Err(errors);
        }
        Ok(Self {
            drag: None,
            multibody: Multibody::new(&params),
            rotors: RotorModel::new(&params),
            lag: MotorLag::from_params(&params),
            joint_torque_limits_nm: [
                params.arm.joint1_max_torque_n_m,
                params.arm.joint2_max_torque_n_m,
            ],
            params,
        })
    }

    /// The same plant with drag on the airspeed (`[aerodynamics]` of its parameters).
    pub fn with_drag(mut self) -> Self {
        self.drag = Some(DragModel::new(&self.params.aerodynamics));
        self
    }

    /// The parameters the plant was built from.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Clamp the commands to the actuator limits.
    pub fn saturate(&self, input: &PlantInput) -> (PlantInput, ActuatorSaturation) {
        let mut out = *input;
        let mut sat = ActuatorSaturation::default();
        let wmax = self.rotors.max_speed_rad_s;
        for i in 0..4 {
            let w = input.rotor_speed_commands_rad_s[i];
            let c = w.clamp(0.0, wmax);
            sat.rotors[i] = c != w;
            out.rotor_speed_commands_rad_s[i] = c;
        }
        for i in 0..2 {
            let t = input.joint_torques_nm[i];
            let lim = self.joint_torque_limits_nm[i];
            let c = t.clamp(-lim, lim);
            sat.joints[i] = c != t;
            out.joint_torques_nm[i] = c;
        }
        (out, sat)
    }

    /// `ddq` for a state with given rotor speeds and joint torques (no clamping).
    pub fn accelerations(
        &self,
        q: &Q,
        dq: &Q,
        rotor_speeds_rad_s: &[f64; 4],
        joint_torques_nm: [f64; 2],
        payload_kg: f64,
    ) -> Result<Q, DynamicsError> {
        self.accelerations_in(
            q,
            dq,
            rotor_speeds_rad_s,
            joint_torques_nm,
            payload_kg,
            &Air::CALM,
        )
    }

    /// `ddq` in `air`: the rotors' wrench, plus drag on the airspeed (if the plant has drag)
    /// and the external push at the body origin. In calm air without drag this is exactly the
    /// paper's model (the same operations, the same bits).
    pub fn accelerations_in(
        &self,
        q: &Q,
        dq: &Q,
        rotor_speeds_rad_s: &[f64; 4],
        joint_torques_nm: [f64; 2],
        payload_kg: f64,
        air: &Air,
    ) -> Result<Q, DynamicsError> {
        let rotors = self
            .rotors
            .held(rotor_speeds_rad_s, &air.rotor_effectiveness);
        self.accelerations_held(
            q,
            dq,
            &AngleTrig::of(q),
            (rotor_speeds_rad_s, &rotors),
            joint_torques_nm,
            payload_kg,
            air,
        )
    }

    /// [`Plant::accelerations_in`] with the sines and cosines of `q`'s angles and the rotors'
    /// speeds and their [`RotorModel::held`] thrust and moments (computed once for a step's
    /// four stages). Always inlined on x86-64, so that the step's AVX2 build has it in its own
    /// code; elsewhere (wasm32) a function of its own, as small a bundle as before.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    #[cfg_attr(not(target_arch = "x86_64"), inline)]
    #[allow(clippy::too_many_arguments)]
    fn accelerations_held(
        &self,
        q: &Q,
        dq: &Q,
        trig: &AngleTrig,
        (rotor_speeds_rad_s, rotors): (&[f64; 4], &HeldRotors),
        joint_torques_nm: [f64; 2],
        payload_kg: f64,
        air: &Air,
    ) -> Result<Q, DynamicsError> {
        if self.drag.is_none() && air.is_calm() {
            return self.multibody.forward_dynamics_trig(
                q,
                dq,
                trig,
                CalmWrench(rotors),
                joint_torques_nm,
                payload_kg,
            );
        }
        let (joint_torques, ee_wrench) = if air.push_ee_force_world_n == [0.0; 3] {
            ([0.0; 2], None)
        } else {
            let r = trig.euler.world_from_body();
            self.ee_push(&r, [q[idx::THETA1], q[idx::THETA2]], air)
        };
        let joint_torques = [
            joint_torques_nm[0] + joint_torques[0],
            joint_torques_nm[1] + joint_torques[1],
        ];
        self.multibody.forward_dynamics_trig(
            q,
            dq,
            trig,
            WrenchIn {
                plant: self,
                rotors: (rotor_speeds_rad_s, rotors),
                air,
                ee_wrench,
            },
            joint_torques,
            payload_kg,
        )
    }

    /// A push at the end effector as the generalized force `J_ee^T F` in the dynamics'
    /// velocity coordinates `u = (v_B, omega_B, dtheta1, dtheta2)`: the joint torques
    /// `(dp/dtheta_i) . F`, and `F` and `p x F` on the body (`p`: the gripper's point in
    /// {B}, `F` in {B}).
    #[inline(always)]
    fn ee_push(
        &self,
        world_from_body: &Mat3,
        theta: [f64; 2],
        air: &Air,
    ) -> ([f64; 2], Option<(Vec3, Vec3)>) {
        if air.push_ee_force_world_n == [0.0; 3] {
            return ([0.0; 2], None);
        }
        let f_b = world_from_body.transpose() * Vec3::from(air.push_ee_force_world_n);
        let (p, dp1, dp2) = self
            .multibody
            .geometry
            .ee_point_and_partials(theta[0], theta[1]);
        ([dp1.dot(&f_b), dp2.dot(&f_b)], Some((f_b, p.cross(&f_b))))
    }

    /// The wrench on the body (body coordinates, at its origin) in `air`: the rotors (with
    /// their effectiveness), drag on the airspeed, the pushes.
    #[inline(always)]
    fn wrench_in(
        &self,
        (rotor_speeds_rad_s, rotors): (&[f64; 4], &HeldRotors),
        air: &Air,
        ee_wrench: Option<(Vec3, Vec3)>,
        v: &Motion,
        world_from_body: &Mat3,
    ) -> Force {
        let mut w = rotors.body_wrench(&v.ang);
        let body_from_world = world_from_body.transpose();
        if let Some(drag) = &self.drag {
            let airspeed = v.lin - body_from_world * Vec3::from(air.wind_m_s);
            w.lin += drag.force_body_n(&airspeed, rotor_speeds_rad_s);
        }
        w.lin += body_from_world * Vec3::from(air.push_force_world_n);
        w.ang += body_from_world * Vec3::from(air.push_moment_world_nm);
        if let Some((f_ee, m_ee)) = ee_wrench {
            w.lin += f_ee;
            w.ang += m_ee;
        }
        w
    }

    /// Energy, momentum and centre of mass of a state (from its SO(3) attitude when it has
    /// one).
    pub fn invariants(&self, s: &PlantState) -> crate::dynamics::Invariants {
        match &s.so3 {
            None => self.multibody.invariants(&s.q, &s.dq, s.payload_kg),
            Some(b) => {
                let r = crate::frames::rotation_from_quat(&b.quat_wxyz);
                let v_b = r.transpose() * Vec3::new(s.dq[idx::X], s.dq[idx::Y], s.dq[idx::Z]);
                let [wx, wy, wz] = b.omega_body_rad_s;
                let u = [
                    v_b.x,
                    v_b.y,
                    v_b.z,
                    wx,
                    wy,
                    wz,
                    s.dq[idx::THETA1],
                    s.dq[idx::THETA2],
                ];
                self.multibody.invariants_body(
                    &r,
                    &Vec3::new(s.q[idx::X], s.q[idx::Y], s.q[idx::Z]),
                    [s.q[idx::THETA1], s.q[idx::THETA2]],
                    &u,
                    s.payload_kg,
                )
            }
        }
    }

    /// One RK4 step with the attitude on SO(3): `y = (p, quaternion, theta, v_world,
    /// omega_B, dtheta, rotor speeds)`; the quaternion renormalized after the step.
    fn step_so3(
        &self,
        state: &mut PlantState,
        input: &PlantInput,
        air: &Air,
        dt_s: f64,
    ) -> Result<(), DynamicsError> {
        let base = state
            .so3
            .unwrap_or_else(|| So3Base::from_euler(&state.q, &state.dq));
        let cmd = input.rotor_speed_commands_rad_s;
        let mut y = [0.0; 21];
        y[..3].copy_from_slice(&state.q[..3]);
        y[3..7].copy_from_slice(&base.quat_wxyz);
        y[7..9].copy_from_slice(&state.q[6..8]);
        y[9..12].copy_from_slice(&state.dq[..3]);
        y[12..15].copy_from_slice(&base.omega_body_rad_s);
        y[15..17].copy_from_slice(&state.dq[6..8]);
        match self.lag {
            Some(_) => y[17..].copy_from_slice(&state.rotor_speeds_rad_s),
            None => y[17..].copy_from_slice(&cmd),
        }
        let payload = state.payload_kg;
        rk4_step(&mut y, dt_s, |s: &[f64; 21]| {
            let quat = crate::frames::quat_normalized(&[s[3], s[4], s[5], s[6]]);
            let r = crate::frames::rotation_from_quat(&quat);
            let theta = [s[7], s[8]];
            let v_world = Vec3::new(s[9], s[10], s[11]);
            let omega = Vec3::new(s[12], s[13], s[14]);
            let v_b = r.transpose() * v_world;
            let u = [v_b.x, v_b.y, v_b.z, omega.x, omega.y, omega.z, s[15], s[16]];
            let w: [f64; 4] = s[17..].try_into().expect("4 rotor speeds");
            let (extra, ee_wrench) = self.ee_push(&r, theta, air);
            let torques = [
                input.joint_torques_nm[0] + extra[0],
                input.joint_torques_nm[1] + extra[1],
            ];
            let du = self.multibody.forward_dynamics_body(
                &r,
                theta,
                &u,
                |v, world_from_body| {
                    let rotors = self.rotors.held(&w, &air.rotor_effectiveness);
                    self.wrench_in((&w, &rotors), air, ee_wrench, v, world_from_body)
                },
                torques,
                payload,
            )?;
            let dv_world = r * (Vec3::new(du[0], du[1], du[2]) + omega.cross(&v_b));
            let dquat = crate::frames::quat_rate(&[s[3], s[4], s[5], s[6]], &omega);
            let mut d = [0.0; 21];
            d[..3].copy_from_slice(&s[9..12]);
            d[3..7].copy_from_slice(&dquat);
            d[7..9].copy_from_slice(&s[15..17]);
            d[9..12].copy_from_slice(&[dv_world.x, dv_world.y, dv_world.z]);
            d[12..15].copy_from_slice(&du[3..6]);
            d[15..17].copy_from_slice(&du[6..8]);
            if let Some(lag) = &self.lag {
                for i in 0..4 {
                    d[17 + i] = lag.rate(cmd[i], w[i]);
                }
            }
            Ok::<_, DynamicsError>(d)
        })?;
        let base = So3Base {
            quat_wxyz: crate::frames::quat_normalized(&[y[3], y[4], y[5], y[6]]),
            omega_body_rad_s: [y[12], y[13], y[14]],
        };
        state.q[..3].copy_from_slice(&y[..3]);
        state.q[6..8].copy_from_slice(&y[7..9]);
        state.dq[..3].copy_from_slice(&y[9..12]);
        state.dq[6..8].copy_from_slice(&y[15..17]);
        state.rotor_speeds_rad_s.copy_from_slice(&y[17..]);
        base.write_euler(&mut state.q, &mut state.dq);
        state.so3 = (math::cos(state.q[idx::THETA]).abs() < SO3_LEAVE_COS).then_some(base);
        Ok(())
    }

    /// Advance `state` by `dt_s` with `input` held, in calm air. Does nothing to a stopped
    /// state. Returns which actuators were clamped.
    pub fn step(
        &self,
        state: &mut PlantState,
        input: &PlantInput,
        dt_s: f64,
    ) -> ActuatorSaturation {
        self.step_in(state, input, &Air::CALM, dt_s)
    }

    /// [`Plant::step`] in `air` (held over the step).
    ///
    /// On x86-64 processors with AVX2 (Intel since 2013, AMD since 2015) the step runs as code
    /// compiled for AVX2, whose three-operand instructions need no register copies (callgrind,
    /// a calm step: 7,701 -> 6,031 instructions); elsewhere, in wasm32, and with the
    /// environment variable `QMS_NO_AVX2` set, as code for the baseline instruction set. The
    /// two compute the same bits: the same operations in the same order, every one correctly
    /// rounded (no fused multiply-add, which Rust never forms on its own), as
    /// `tests::the_avx2_step_is_the_portable_step_bit_for_bit` checks. (`QMS_NO_AVX2` is for
    /// Valgrind 3.19, which stops at one of AVX's moves, `vmovq xmm, xmm`, in most builds.)
    pub fn step_in(
        &self,
        state: &mut PlantState,
        input: &PlantInput,
        air: &Air,
        dt_s: f64,
    ) -> ActuatorSaturation {
        #[cfg(target_arch = "x86_64")]
        if *AVX2 {
            // SAFETY: `step_in_avx` needs AVX and AVX2, and this processor has them (`AVX2`
            // detected them).
            #[allow(unsafe_code)]
            return unsafe { self.step_in_avx(state, input, air, dt_s) };
        }
        self.step_in_portable(state, input, air, dt_s)
    }

    /// [`Plant::step_in`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx,avx2")]
    fn step_in_avx(
        &self,
        state: &mut PlantState,
        input: &PlantInput,
        air: &Air,
        dt_s: f64,
    ) -> ActuatorSaturation {
        self.step_in_inline(state, input, air, dt_s)
    }

    /// [`Plant::step_in`] compiled for the target's baseline instruction set.
    fn step_in_portable(
        &self,
        state: &mut PlantState,
        input: &PlantInput,
        air: &Air,
        dt_s: f64,
    ) -> ActuatorSaturation {
        self.step_in_inline(state, input, air, dt_s)
    }

    /// The step itself, inlined into [`Plant::step_in_avx`] and [`Plant::step_in_portable`]
    /// with the whole evaluation of the dynamics (so that each is compiled for its
    /// instruction set).
    #[inline(always)]
    fn step_in_inline(
        &self,
        state: &mut PlantState,
        input: &PlantInput,
        air: &Air,
        dt_s: f64,
    ) -> ActuatorSaturation {
        if !state.status.is_running() {
            return ActuatorSaturation::default();
        }
        if !(dt_s.is_finite() && dt_s > 0.0) {
            state.status = SimStatus::Diverged {
                time_s: state.time_s,
                reason: format!("the time step must be a finite number > 0 s, got {dt_s}"),
            };
            return ActuatorSaturation::default();
        }
        if let Some(bad) = input
            .rotor_speed_commands_rad_s
            .iter()
            .chain(input.joint_torques_nm.iter())
            .find(|x| !x.is_finite())
        {
            state.status = SimStatus::Diverged {
                time_s: state.time_s,
                reason: format!("an actuator command is not finite ({bad})"),
            };
            return ActuatorSaturation::default();
        }
        let (input, sat) = self.saturate(input);
        // The stages' angles are within a step's motion of its start's: their sines and
        // cosines come from the start's (whose cosine of theta also decides the chart).
        let near = AngleTrigNear::new(&state.q);
        if state.so3.is_some() || near.cos_theta().abs() < SO3_ENTER_COS {
            // Tilted far: the attitude on SO(3) (no Euler singularity on the way over).
            if let Err(e) = self.step_so3(state, &input, air, dt_s) {
                state.status = SimStatus::Diverged {
                    time_s: state.time_s,
                    reason: e.to_string(),
                };
                return sat;
            }
            state.time_s += dt_s;
            self.check_stop(state);
            return sat;
        }
        let payload = state.payload_kg;
        let cmd = input.rotor_speed_commands_rad_s;
        let stages = Stages {
            plant: self,
            near: &near,
            joint_torques_nm: input.joint_torques_nm,
            payload_kg: payload,
            air,
        };
        let result = match &self.lag {
            // The rotors at their commands: a state of q and dq only (the rotor speeds'
            // derivative would be zero: the same numbers, four fewer per stage).
            None => {
                let mut y = [0.0; 16];
                y[..8].copy_from_slice(&state.q);
                y[8..].copy_from_slice(&state.dq);
                let held = HeldStages {
                    stages,
                    cmd,
                    rotors: self.rotors.held(&cmd, &air.rotor_effectiveness),
                };
                let r = rk4_step(&mut y, dt_s, held);
                r.map(|()| {
                    state.q.copy_from_slice(&y[..8]);
                    state.dq.copy_from_slice(&y[8..]);
                    // As `w + dt/6 (0 + 0 + 0 + 0)` was: -0 becomes +0.
                    state.rotor_speeds_rad_s = cmd.map(|w| w + 0.0);
                })
            }
            Some(lag) => {
                let mut y = [0.0; 20];
                y[..8].copy_from_slice(&state.q);
                y[8..16].copy_from_slice(&state.dq);
                y[16..].copy_from_slice(&state.rotor_speeds_rad_s);
                let lagged = LaggedStages { stages, lag, cmd };
                let r = rk4_step(&mut y, dt_s, lagged);
                r.map(|()| {
                    state.q.copy_from_slice(&y[..8]);
                    state.dq.copy_from_slice(&y[8..16]);
                    state.rotor_speeds_rad_s.copy_from_slice(&y[16..]);
                })
            }
        };
        if let Err(e) = result {
            state.status = SimStatus::Diverged {
                time_s: state.time_s,
                reason: e.to_string(),
            };
            return sat;
        }
        state.time_s += dt_s;
        self.check_stop(state);
        sat
    }

    /// Stop a state that ran away or touched the ground.
    fn check_stop(&self, state: &mut PlantState) {
        if let Some(reason) = runaway_reason(state) {
            state.status = SimStatus::Diverged {
                time_s: state.time_s,
                reason,
            };
        } else if let Some(reason) = self.ground_contact(&state.q) {
            state.status = SimStatus::Crashed {
                time_s: state.time_s,
                reason,
            };
        }
    }

    /// The points that can touch the ground, in world coordinates: body centre, four rotor
    /// hubs, joint 1, joint 2 and the gripper.
    pub fn contact_points(&self, q: &Q) -> [(&'static str, Vec3); 8] {
        let r = crate::frames::world_from_body_rotation(q[idx::PHI], q[idx::THETA], q[idx::PSI]);
        let b = Pose::new(r, Vec3::new(q[idx::X], q[idx::Y], q[idx::Z]));
        let d = self.rotors.arm_length_m;
        let [j1, j2, ee] = self
            .multibody
            .geometry
            .body_points(q[idx::THETA1], q[idx::THETA2]);
        [
            ("the body", b.translation),
            ("rotor 1", b.transform_point(&Vec3::new(d, 0.0, 0.0))),
            ("rotor 2", b.transform_point(&Vec3::new(0.0, -d, 0.0))),
            ("rotor 3", b.transform_point(&Vec3::new(-d, 0.0, 0.0))),
            ("rotor 4", b.transform_point(&Vec3::new(0.0, d, 0.0))),
            ("joint 1", b.transform_point(&j1)),
            ("joint 2", b.transform_point(&j2)),
            ("the gripper", b.transform_point(&ee)),
        ]
    }

    /// How far any contact point can be from the body origin, m: the bounding sphere that
    /// lets [`Plant::ground_contact`] skip the per-point check high above the ground.
    pub fn reach_m(&self) -> f64 {
        let g = &self.multibody.geometry;
        self.rotors.arm_length_m.max(g.l0_m + g.l1_m + g.l2_m)
    }

    /// What touches the ground plane Z = 0, if anything.
    pub fn ground_contact(&self, q: &Q) -> Option<String> {
        if q[idx::Z] > self.reach_m() * 1.001 {
            return None;
        }
        self.contact_points(q)
            .iter()
            .filter(|(_, p)| p.z <= 0.0)
            .min_by(|a, b| a.1.z.total_cmp(&b.1.z))
            .map(|(name, p)| {
                format!(
                    "{name} touched the ground (Z = {:.4} m) at X = {:.3} m, Y = {:.3} m",
                    p.z, p.x, p.y
                )
            })
    }
}

/// The rotors' wrench in calm air ([`HeldRotors::body_wrench`]).
struct CalmWrench<'a>(&'a HeldRotors);

impl BodyWrench for CalmWrench<'_> {
    #[inline(always)]
    fn body_wrench(self, v: &Motion, _: &Mat3) -> Force {
        self.0.body_wrench(&v.ang)
    }
}

/// The wrench in disturbed air ([`Plant::wrench_in`]).
struct WrenchIn<'a> {
    plant: &'a Plant,
    rotors: (&'a [f64; 4], &'a HeldRotors),
    air: &'a Air,
    ee_wrench: Option<(Vec3, Vec3)>,
}

impl BodyWrench for WrenchIn<'_> {
    #[inline(always)]
    fn body_wrench(self, v: &Motion, world_from_body: &Mat3) -> Force {
        self.plant
            .wrench_in(self.rotors, self.air, self.ee_wrench, v, world_from_body)
    }
}

/// What a step's RK4 stages hold: the plant, the step start's angles, the joint torques, the
/// payload and the air.
struct Stages<'a> {
    plant: &'a Plant,
    near: &'a AngleTrigNear,
    joint_torques_nm: [f64; 2],
    payload_kg: f64,
    air: &'a Air,
}

impl Stages<'_> {
    /// `(dq, ddq)` at the stage `(q, dq)` (the first 16 numbers of `s`) with the rotors at
    /// `speeds_rad_s`, their thrust and moments `rotors`.
    #[inline(always)]
    fn rates(
        &self,
        s: &[f64],
        speeds_rad_s: &[f64; 4],
        rotors: &HeldRotors,
    ) -> Result<[f64; 16], DynamicsError> {
        let q: &Q = s[..8].try_into().expect("8 coordinates");
        let dq: &Q = s[8..16].try_into().expect("8 rates");
        let ddq = self.plant.accelerations_held(
            q,
            dq,
            &self.near.at(q),
            (speeds_rad_s, rotors),
            self.joint_torques_nm,
            self.payload_kg,
            self.air,
        )?;
        let mut d = [0.0; 16];
        d[..8].copy_from_slice(dq);
        d[8..].copy_from_slice(&ddq);
        Ok(d)
    }
}

/// The stages with the rotors at their commands: the state `(q, dq)`.
struct HeldStages<'a> {
    stages: Stages<'a>,
    cmd: [f64; 4],
    rotors: HeldRotors,
}

impl Derivative<16> for HeldStages<'_> {
    type Error = DynamicsError;

    #[inline(always)]
    fn derivative(&mut self, s: &[f64; 16]) -> Result<[f64; 16], DynamicsError> {
        self.stages.rates(s, &self.cmd, &self.rotors)
    }
}

/// The stages with the rotors lagging their commands: the state `(q, dq, rotor speeds)`.
struct LaggedStages<'a> {
    stages: Stages<'a>,
    lag: &'a MotorLag,
    cmd: [f64; 4],
}

impl Derivative<20> for LaggedStages<'_> {
    type Error = DynamicsError;

    #[inline(always)]
    fn derivative(&mut self, s: &[f64; 20]) -> Result<[f64; 20], DynamicsError> {
        let w: [f64; 4] = s[16..].try_into().expect("4 rotor speeds");
        let st = &self.stages;
        let rotors = st.plant.rotors.held(&w, &st.air.rotor_effectiveness);
        let rates = st.rates(s, &w, &rotors)?;
        let mut d = [0.0; 20];
        d[..16].copy_from_slice(&rates);
        for i in 0..4 {
            d[16 + i] = self.lag.rate(self.cmd[i], w[i]);
        }
        Ok(d)
    }
}

/// Whether [`Plant::step_in`] takes its AVX2 build: the processor has AVX2 and
/// `QMS_NO_AVX2` is not set (read once).
#[cfg(target_arch = "x86_64")]
static AVX2: std::sync::LazyLock<bool> = std::sync::LazyLock::new(|| {
    std::arch::is_x86_feature_detected!("avx2") && std::env::var_os("QMS_NO_AVX2").is_none()
});

/// Whether `state` is plainly in bounds: every check of [`runaway_reason`] passes by a margin
/// (a NaN fails every comparison). Most steps end here; the others take the checks one by
/// one for their message.
#[inline]
fn plainly_in_bounds(state: &PlantState) -> bool {
    let (q, dq) = (&state.q, &state.dq);
    let first_rate = if state.so3.is_some() { 6 } else { 3 };
    (0..3).all(|i| q[i].abs() <= runaway::POSITION_M && dq[i].abs() <= runaway::SPEED_M_S)
        && q[3..].iter().all(|x| x.is_finite())
        && dq[3..first_rate].iter().all(|x| x.is_finite())
        && dq[first_rate..]
            .iter()
            .all(|x| x.abs() <= runaway::RATE_RAD_S)
        && state.so3.as_ref().is_none_or(|b| {
            b.omega_body_rad_s
                .iter()
                .all(|w| w.abs() <= runaway::RATE_RAD_S)
        })
        // |theta| < 1.5 rad: cos(theta) > 0.07, far from the singularity's 1e-3.
        && (state.so3.is_some() || q[idx::THETA].abs() < 1.5)
        && state.rotor_speeds_rad_s.iter().all(|w| w.is_finite())
}

fn runaway_reason(state: &PlantState) -> Option<String> {
    if plainly_in_bounds(state) {
        return None;
    }
    const NAMES: [&str; 8] = ["X", "Y", "Z", "phi", "theta", "psi", "theta1", "theta2"];
    for i in 0..8 {
        if !state.q[i].is_finite() {
            return Some(format!("{} became non-finite ({})", NAMES[i], state.q[i]));
        }
        if !state.dq[i].is_finite() {
            return Some(format!(
                "the rate of {} became non-finite ({})",
                NAMES[i], state.dq[i]
            ));
        }
    }
    for i in 0..3 {
        if state.q[i].abs() > runaway::POSITION_M {
            return Some(format!(
                "{} = {:.3e} m ran beyond +-{:.0e} m",
                NAMES[i],
                state.q[i],
                runaway::POSITION_M
            ));
        }
        if state.dq[i].abs() > runaway::SPEED_M_S {
            return Some(format!(
                "the speed along {} ({:.3e} m/s) ran beyond +-{:.0e} m/s",
                NAMES[i],
                state.dq[i],
                runaway::SPEED_M_S
            ));
        }
    }
    if let Some(w) = state.so3.as_ref().and_then(|b| {
        b.omega_body_rad_s
            .iter()
            .copied()
            .find(|w| !(w.abs() <= runaway::RATE_RAD_S))
    }) {
        return Some(format!(
            "the body's angular velocity ({w:.3e} rad/s) ran beyond +-{:.0e} rad/s",
            runaway::RATE_RAD_S
        ));
    }
    let cos_theta = math::cos(state.q[idx::THETA]).abs();
    let near_gimbal_lock = cos_theta < 0.1;
    // On SO(3) the Euler rates of phi and psi may be as large as the chart makes them (they
    // are outputs); the body rates above are the state.
    let first = if state.so3.is_some() { 6 } else { 3 };
    for i in first..8 {
        if state.dq[i].abs() > runaway::RATE_RAD_S {
            if near_gimbal_lock && (i == idx::PHI || i == idx::PSI) {
                return Some(format!(
                    "the rate of {} ({:.3e} rad/s) blew up near the Z-Y-X Euler singularity \
                     (pitch theta = {:.4} rad, close to +-pi/2: the vehicle pitched over)",
                    NAMES[i],
                    state.dq[i],
                    state.q[idx::THETA]
                ));
            }
            return Some(format!(
                "the rate of {} ({:.3e} rad/s) ran beyond +-{:.0e} rad/s",
                NAMES[i],
                state.dq[i],
                runaway::RATE_RAD_S
            ));
        }
    }
    if cos_theta < 1e-3 && state.so3.is_none() {
        return Some(format!(
            "pitch theta = {:.4} rad reached the Z-Y-X Euler singularity at +-pi/2 (the vehicle flipped over)",
            state.q[idx::THETA]
        ));
    }
    if state.rotor_speeds_rad_s.iter().any(|w| !w.is_finite()) {
        return Some("a rotor speed became non-finite".to_owned());
    }
    None
}

#[cfg(test)]
mod tests;
