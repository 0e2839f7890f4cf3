//! A vehicle as data: a floating base, a tree of 1-degree-of-freedom joints, rotors on the
//! base and an end effector, as Pinocchio keeps its `Model` apart from the algorithms over it
//! (`articulated`). Built from a URDF ([`urdf`], with RotorS' motor-model plugin tags) and a
//! QMS vehicle file ([`file`], TOML) by [`build`]; the built-in vehicles are [`builtin`].
//!
//! Conventions (`docs/model.md`, "Any vehicle"): SI units and radians; each body's frame is its
//! URDF link's frame, which is its joint's frame; bodies are numbered in topological order
//! (body 0 the base, a parent before its children), and the joints' order (that of `q`, `v`
//! and `tau` after the base's six) is that of their bodies. Links joined by `fixed` joints, and
//! rotor links, are merged into the moving body they hang from (their inertias added to its).

pub mod build;
pub mod builtin;
pub mod file;
pub mod paper;
pub mod report;
pub mod urdf;

use crate::frames::{Mat3, Pose, Vec3};
use crate::spatial::{Inertia, Motion, Xform};

/// What moves a body relative to its parent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// A rotation about the axis, within limits.
    Revolute,
    /// A rotation about the axis, no position limits (q is the angle, not Pinocchio's cos/sin).
    Continuous,
    /// A translation along the axis.
    Prismatic,
}

impl JointKind {
    /// The URDF word.
    pub fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
        }
    }
}

/// A joint's limits (from URDF `<limit>` and `<dynamics>`, or the vehicle file).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Lowest position, rad or m (`-inf` when none).
    pub lower: f64,
    /// Highest position, rad or m (`+inf` when none).
    pub upper: f64,
    /// Largest actuator effort magnitude, N m or N (`+inf` when none).
    pub effort: f64,
    /// Largest speed magnitude, rad/s or m/s (`+inf` when none).
    pub velocity: f64,
    /// Viscous damping, N m s/rad or N s/m.
    pub damping: f64,
    /// Dry (Coulomb) friction, N m or N.
    pub friction: f64,
}

impl JointLimits {
    /// No limits, no damping.
    pub fn none() -> Self {
        Self {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            effort: f64::INFINITY,
            velocity: f64::INFINITY,
            damping: 0.0,
            friction: 0.0,
        }
    }
}

/// A moving body of the tree and the joint that moves it.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// The URDF link that moves (its frame is the body's frame).
    pub link: String,
    /// The joint's name.
    pub joint: String,
    /// The parent body's index (smaller than this body's).
    pub parent: usize,
    /// The joint frame in the parent body's frame at zero joint position.
    pub parent_from_joint: Pose,
    /// What the joint does.
    pub kind: JointKind,
    /// The joint's unit axis in the joint (= body) frame.
    pub axis: Vec3,
    /// Limits, damping and friction.
    pub limits: JointLimits,
    /// The joint's rest position (where runs start it), rad or m.
    pub rest: f64,
    /// The body's inertia about its frame's origin, in its frame: its link's and those of the
    /// links merged into it.
    pub inertia: Inertia,
}

impl Body {
    /// The floating base: link `link` with `inertia` (its joint fields unused).
    pub fn base(link: &str, inertia: Inertia) -> Self {
        Self {
            link: link.to_string(),
            joint: String::new(),
            parent: 0,
            parent_from_joint: Pose::identity(),
            kind: JointKind::Revolute,
            axis: Vec3::zeros(),
            limits: JointLimits::none(),
            rest: 0.0,
            inertia,
        }
    }

    /// The joint's motion subspace in the body's frame: a unit rotation about the axis
    /// (revolute, continuous) or a unit translation along it (prismatic).
    pub fn motion_subspace(&self) -> Motion {
        match self.kind {
            JointKind::Revolute | JointKind::Continuous => Motion {
                ang: self.axis,
                lin: Vec3::zeros(),
            },
            JointKind::Prismatic => Motion {
                ang: Vec3::zeros(),
                lin: self.axis,
            },
        }
    }

    /// The body's pose in its parent at joint position `q` (`parent_from_joint * J(q)`).
    pub fn parent_from_body(&self, q: f64) -> Pose {
        self.parent_from_body_trig(q, || crate::math::sin_cos(q))
    }

    /// [`Body::parent_from_body`] with `q`'s sine and cosine from `trig` (called for a
    /// revolute or continuous joint only).
    #[inline]
    pub fn parent_from_body_trig(&self, q: f64, trig: impl FnOnce() -> (f64, f64)) -> Pose {
        let joint = match self.kind {
            JointKind::Revolute | JointKind::Continuous => {
                Pose::new(rotation_about_trig(&self.axis, trig()), Vec3::zeros())
            }
            JointKind::Prismatic => Pose::new(Mat3::identity(), self.axis * q),
        };
        self.parent_from_joint.compose(&joint)
    }
}

/// A named frame fixed on a body: every URDF link has one (a moving link's is its body's own
/// frame; a fixed or rotor link's is where it sits on the body it was merged into).
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// The link's name.
    pub name: String,
    /// The body it is fixed on (0: the base).
    pub body: usize,
    /// Its pose in that body's frame.
    pub body_from_frame: Pose,
}

/// The direction a rotor spins about its thrust axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpinDirection {
    /// Counter-clockwise seen from the tip of the thrust axis (positive about it): its drag
    /// moment on the body is clockwise (negative about the axis). RotorS' `ccw`.
    Ccw,
    /// Clockwise: drag moment positive about the axis. RotorS' `cw`.
    Cw,
}

impl SpinDirection {
    /// `+1` for ccw, `-1` for cw (RotorS' `turning_direction`).
    pub fn sign(self) -> f64 {
        match self {
            SpinDirection::Ccw => 1.0,
            SpinDirection::Cw => -1.0,
        }
    }

    /// `ccw` or `cw`.
    pub fn name(self) -> &'static str {
        match self {
            SpinDirection::Ccw => "ccw",
            SpinDirection::Cw => "cw",
        }
    }
}

/// A rotor on the base: thrust `kf w^2` along its axis at its position, drag moment
/// `-sign km w^2` about its axis, gyroscopic moment from its spin momentum.
#[derive(Clone, Debug, PartialEq)]
pub struct Rotor {
    /// Its name (the RotorS joint's, or the vehicle file's).
    pub name: String,
    /// Its hub in the base frame, m.
    pub position_m: Vec3,
    /// Its unit thrust axis in the base frame.
    pub axis: Vec3,
    /// Its spin direction about the axis.
    pub direction: SpinDirection,
    /// Thrust per speed squared, N s^2 (RotorS' `motorConstant`; the paper's KF).
    pub thrust_coefficient_n_s2: f64,
    /// Drag moment per speed squared, N m s^2 (RotorS' `momentConstant` times `motorConstant`;
    /// the paper's KM).
    pub moment_coefficient_n_m_s2: f64,
    /// Largest speed, rad/s.
    pub max_speed_rad_s: f64,
    /// Motor lag spinning up, s.
    pub time_constant_up_s: f64,
    /// Motor lag spinning down, s.
    pub time_constant_down_s: f64,
    /// The rotor's inertia about its axis, kg m^2 (the gyroscopic moment's; the paper's Ir).
    pub inertia_kg_m2: f64,
    /// RotorS' `rotorDragCoefficient` (N s/m per rad/s), kept for the air model.
    pub rotor_drag_coefficient: f64,
    /// RotorS' `rollingMomentCoefficient` (N m s/m per rad/s), kept for the air model.
    pub rolling_moment_coefficient: f64,
}

/// The gripper's point: a point fixed on a body.
#[derive(Clone, Debug, PartialEq)]
pub struct EndEffector {
    /// The link it is on.
    pub link: String,
    /// The body that link belongs to.
    pub body: usize,
    /// The point's pose in the body's frame.
    pub body_from_ee: Pose,
}

/// A vehicle: the model every algorithm reads; built once, never changed by them.
#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    /// Its name (a built-in's, the vehicle file's, or the URDF robot's).
    pub name: String,
    /// Bodies in topological order; `bodies[0]` is the base (its joint fields unused: the base
    /// floats).
    pub bodies: Vec<Body>,
    /// Every URDF link's frame.
    pub frames: Vec<Frame>,
    /// The rotors, in their order (RotorS' `motorNumber`, else as written).
    pub rotors: Vec<Rotor>,
    /// The gripper's point.
    pub end_effector: EndEffector,
    /// Quadratic drag of the base on the airspeed, N s^2/m^2 along its x, y, z (0: none).
    pub body_drag_n_s2_m2: Vec3,
    /// Gravity's magnitude, m/s^2 (down the world's -z).
    pub gravity_m_s2: f64,
    /// What the reader noticed and did about it (an unnamed continuous joint, a zero-mass link
    /// with children, an inertia with no origin, ...).
    pub warnings: Vec<String>,
}

impl Vehicle {
    /// The arm's joints (every body but the base).
    pub fn joint_count(&self) -> usize {
        self.bodies.len() - 1
    }

    /// Velocity coordinates: the base's six and one per joint.
    pub fn nv(&self) -> usize {
        6 + self.joint_count()
    }

    /// The whole vehicle's mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.inertia.m).sum()
    }

    /// The joints' names in the order of `q`, `v` and `tau`.
    pub fn joint_names(&self) -> Vec<&str> {
        self.bodies[1..].iter().map(|b| b.joint.as_str()).collect()
    }

    /// A frame by its link's name.
    pub fn frame(&self, name: &str) -> Option<&Frame> {
        self.frames.iter().find(|f| f.name == name)
    }

    /// The one speed every rotor would spin at to hold the vehicle level with the arm at rest
    /// (`sum kf_i w^2 axis_i.z = m g`), rad/s; `None` when the rotors give no upward thrust.
    pub fn uniform_hover_speed_rad_s(&self) -> Option<f64> {
        let up: f64 = self
            .rotors
            .iter()
            .map(|r| r.thrust_coefficient_n_s2 * r.axis.z)
            .sum();
        (up > 0.0).then(|| (self.mass_kg() * self.gravity_m_s2 / up).sqrt())
    }

    /// A bound on how far any link origin, rotor hub or the end effector can be from the base
    /// origin, m: the sum of the offsets along the longest chain, prismatic joints at their
    /// farthest (a joint without an upper bound: 10 m).
    pub fn reach_m(&self) -> f64 {
        let mut reach = vec![0.0f64; self.bodies.len()];
        for (i, b) in self.bodies.iter().enumerate().skip(1) {
            let slide = match b.kind {
                JointKind::Prismatic => b.limits.lower.abs().max(b.limits.upper.abs()).min(10.0),
                _ => 0.0,
            };
            reach[i] = reach[b.parent] + b.parent_from_joint.translation.norm() + slide;
        }
        let mut out = 0.0f64;
        for f in &self.frames {
            out = out.max(reach[f.body] + f.body_from_frame.translation.norm());
        }
        for r in &self.rotors {
            out = out.max(r.position_m.norm());
        }
        let ee = &self.end_effector;
        out.max(reach[ee.body] + ee.body_from_ee.translation.norm()) * 1.001 + 1e-9
    }

    /// The joints' rest positions.
    pub fn rest_positions(&self) -> Vec<f64> {
        self.bodies[1..].iter().map(|b| b.rest).collect()
    }
}

/// Whether every joint moves some mass at the rest positions (its subtree's inertia about its
/// axis, or its mass along it, above zero) and the vehicle has mass: otherwise a joint's
/// acceleration, or the base's, is undefined. `Err` names the joint.
pub fn check_moving_mass(v: &Vehicle) -> Result<(), String> {
    let rest = v.rest_positions();
    let mut composite: Vec<Inertia> = v.bodies.iter().map(|b| b.inertia).collect();
    let scale = v.mass_kg().max(1e-300);
    for i in (1..v.bodies.len()).rev() {
        let b = &v.bodies[i];
        let s = b.motion_subspace();
        let moved = s.dot(&composite[i].mul_motion(&s));
        if !(moved > 1e-12 * scale * 1e-6) {
            return Err(format!(
                "joint \"{}\" moves no mass or inertia (link \"{}\" and the links after it have none {} its axis): its acceleration is undefined; give the links their inertials, or make the joint fixed",
                b.joint,
                b.link,
                if b.kind == JointKind::Prismatic {
                    "along"
                } else {
                    "about"
                }
            ));
        }
        let pb = b.parent_from_body(rest[i - 1]);
        let up =
            Xform::from_parent_pose(&pb.rotation, &pb.translation).transpose_inertia(&composite[i]);
        composite[b.parent] = composite[b.parent] + up;
    }
    let c = &composite[0];
    let eig = c.ibar.symmetric_eigenvalues();
    if !(c.m > 0.0) || c.m.is_infinite() {
        return Err("the vehicle has no mass: its base cannot be accelerated".into());
    }
    let com = c.h / c.m;
    let about_com = c.ibar - (Mat3::identity() * com.norm_squared() - com * com.transpose()) * c.m;
    if about_com
        .symmetric_eigenvalues()
        .iter()
        .any(|e| !(*e > 0.0))
        || eig.iter().any(|e| !e.is_finite())
    {
        return Err("the vehicle's rotational inertia about its centre of mass is singular (all of it on a line): its base's rotation is undefined".into());
    }
    Ok(())
}

/// The sentence that refuses a closed-loop run of a vehicle other than the paper's.
fn closed_loop_refusal(name: &str) -> String {
    format!(
        "vehicle \"{name}\": closed-loop runs fly the paper's vehicle only in this version (the inverse kinematics, rotor allocation and controllers for any vehicle come next); its model works now with qms vehicle, qms fk, qms dynamics, qms identify and qms bench --plant-only"
    )
}

/// Whether closed-loop runs (`qms run`, sweeps, the app) can fly `v` in this build: the paper's
/// vehicle only, for now; any other is refused with a sentence saying so.
pub fn check_closed_loop(v: &Vehicle) -> Result<(), String> {
    if paper::is_paper(v) {
        Ok(())
    } else {
        Err(closed_loop_refusal(&v.name))
    }
}

/// [`check_closed_loop`] of a built-in's name or a file's path. The paper's name and the other
/// built-ins' are judged by name (nothing is read, so the page carries no URDF reader for it);
/// a file is read and compared with the paper's vehicle (natively: the page reads no files).
pub fn check_closed_loop_named(name_or_path: &str) -> Result<(), String> {
    if name_or_path == "paper" {
        return Ok(());
    }
    if builtin::BUILTIN_NAMES.contains(&name_or_path) {
        return Err(closed_loop_refusal(name_or_path));
    }
    #[cfg(target_arch = "wasm32")]
    {
        Err(format!(
            "vehicle `{name_or_path}`: in the page a scenario names a built-in vehicle ({}), not a file",
            BUILTIN_LIST
        ))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let v = builtin::load(name_or_path).map_err(|e| e.to_string())?;
        check_closed_loop(&v)
    }
}

/// The built-ins' names, for messages.
#[cfg(target_arch = "wasm32")]
const BUILTIN_LIST: &str = "paper, hexa-arm3, x8-arm6, hexa-tilted, quad-small";

/// A rotation about a unit axis (Rodrigues), with `math`'s sine and cosine.
pub fn rotation_about(axis: &Vec3, angle_rad: f64) -> Mat3 {
    rotation_about_trig(axis, crate::math::sin_cos(angle_rad))
}

/// A rotation about a unit axis `k` by the angle of sine `s` and cosine `c`:
/// `c 1 + s [k]x + (1 - c) k k^T` (Rodrigues).
#[inline]
pub fn rotation_about_trig(k: &Vec3, (s, c): (f64, f64)) -> Mat3 {
    let t = 1.0 - c;
    let (x, y, z) = (k.x, k.y, k.z);
    Mat3::new(
        c + t * x * x,
        t * x * y - s * z,
        t * x * z + s * y,
        t * x * y + s * z,
        c + t * y * y,
        t * y * z - s * x,
        t * x * z - s * y,
        t * y * z + s * x,
        c + t * z * z,
    )
}
