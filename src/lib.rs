//! QMS: a simulator of the aerial manipulator of Khalifa and Fanni (a quadrotor with a 2-link
//! arm underneath), after "Inverse Kinematics, Identification, RIC-based Control, and
//! implementation of an Aerial Manipulator".
//!
//! This crate's core (every module here) has no GUI dependency. Conventions are those of
//! `MODEL.md`: SI units, radians, Z up, `q = [X, Y, Z, phi, theta, psi, theta1, theta2]`.

pub mod dynamics;
pub mod frames;
pub mod integrator;
pub mod jsonl;
pub mod kinematics;
pub mod params;
pub mod payload;
pub mod plant;
pub mod rotors;
pub mod spatial;

pub use dynamics::Multibody;
pub use kinematics::{ArmGeometry, Q};
pub use params::Params;
pub use plant::{Plant, PlantInput, PlantState, SimStatus};
