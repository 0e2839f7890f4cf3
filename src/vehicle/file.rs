//! The QMS vehicle file (TOML): names a URDF and adds or overrides what a URDF lacks: the
//! rotors, the base link, the end effector, the base's drag, joint limits. Its fields are
//! `docs/formats.md`'s "Vehicle files".

use crate::input::InputError;
use serde::Deserialize;

/// A vehicle file as written.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    /// The vehicle's name (default: the URDF robot's).
    pub name: Option<String>,
    /// A sentence on what it is.
    pub description: Option<String>,
    /// Where its numbers come from.
    pub source: Option<String>,
    /// The URDF, relative to this file.
    pub urdf: String,
    /// The floating base's link (default: the URDF's root; it must be the root).
    pub base_link: Option<String>,
    /// Gravity's magnitude, m/s^2 (default 9.81).
    pub gravity_m_s2: Option<f64>,
    /// The gripper's point (default: the deepest link of the arm, its origin).
    pub end_effector: Option<EndEffectorSpec>,
    /// The base's drag.
    pub drag: Option<DragSpec>,
    /// The rotors; when given they replace the URDF's motor plugins.
    #[serde(default)]
    pub rotors: Vec<RotorSpec>,
    /// Joint overrides, by the joint's name.
    #[serde(default)]
    pub joints: Vec<JointSpec>,
}

/// `[end_effector]`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct EndEffectorSpec {
    /// The link the gripper's point is on.
    pub link: String,
    /// The point in that link's frame, m (default the origin).
    #[serde(default)]
    pub offset_m: [f64; 3],
}

/// `[drag]`: the air's drag on the vehicle (used when a run has wind or other air effects).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DragSpec {
    /// Quadratic drag on the airspeed along the base's x, y, z, N s^2/m^2.
    pub body_drag_coefficients_n_s2_m2: [f64; 3],
    /// Each rotor's drag linear in its speed and the airspeed in its plane, N s/m (RotorS'
    /// `rotorDragCoefficient` times the speed; default the plugins' or 0).
    pub rotor_drag_coefficient_n_s_m: Option<f64>,
}

/// `[[rotors]]`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// Its name.
    pub name: String,
    /// The link its position and axis are given in (default the base link).
    pub link: Option<String>,
    /// Its hub, m.
    pub position_m: [f64; 3],
    /// Its thrust axis (normalized; default `[0, 0, 1]`).
    pub axis: Option<[f64; 3]>,
    /// `"ccw"` or `"cw"` about the thrust axis.
    pub direction: String,
    /// Thrust per speed squared, N s^2.
    pub thrust_coefficient_n_s2: f64,
    /// Drag moment per speed squared, N m s^2 (or give `moment_constant_m`).
    pub moment_coefficient_n_m_s2: Option<f64>,
    /// Drag moment over thrust, m (RotorS' `momentConstant`).
    pub moment_constant_m: Option<f64>,
    /// Largest speed, rad/s.
    pub max_speed_rad_s: f64,
    /// Motor lag up, s (default RotorS' 1/80).
    pub time_constant_up_s: Option<f64>,
    /// Motor lag down, s (default RotorS' 1/40).
    pub time_constant_down_s: Option<f64>,
    /// Inertia about the axis, kg m^2 (default 0: no gyroscopic moment).
    pub inertia_kg_m2: Option<f64>,
}

/// `[[joints]]`: limits and friction over the URDF's.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct JointSpec {
    /// The joint's name in the URDF.
    pub name: String,
    /// Lowest position, rad or m.
    pub lower: Option<f64>,
    /// Highest position, rad or m.
    pub upper: Option<f64>,
    /// Largest effort, N m or N.
    pub effort: Option<f64>,
    /// Largest speed, rad/s or m/s.
    pub velocity: Option<f64>,
    /// Viscous damping.
    pub damping: Option<f64>,
    /// Dry friction.
    pub friction: Option<f64>,
    /// The rest position (the joints' start), rad or m (default 0, or the middle of a range
    /// without 0).
    pub rest: Option<f64>,
}

impl VehicleFile {
    /// Reads a vehicle file's text (`file` names it in errors).
    pub fn parse(text: &str, file: Option<&std::path::Path>) -> Result<Self, InputError> {
        crate::input::parse_toml(text, file)
    }
}
