//! QMS: a simulator of the aerial manipulator of Khalifa and Fanni (a quadrotor with a 2-link
//! arm underneath), after "Inverse Kinematics, Identification, RIC-based Control, and
//! implementation of an Aerial Manipulator".
//!
//! The simulation core (every module but `app` and `web`) has no GUI dependency and builds
//! without the default feature `app` (`cargo test --no-default-features`); `app` (the eframe
//! app) and `web` (its browser entry, wasm32) sit on top of it and the core never names them.
//! Conventions are those of `docs/model.md`: SI units, radians, Z up,
//! `q = [X, Y, Z, phi, theta, psi, theta1, theta2]`; `ARCHITECTURE.md` maps the modules.
//!
//! ```
//! use qms::{Params, Plant, PlantInput, PlantState};
//! use qms::rotors::Mixer;
//!
//! let plant = Plant::new(Params::default()).expect("Table 1 is valid");
//! // Hovering at Z = 1 m with the arm hanging: the gripper is 0.185 m below the body.
//! let mut state = PlantState::hovering_at(0.0, 0.0, 1.0, 0.0);
//! let ee = plant.multibody.geometry.forward(&state.q);
//! assert!((ee.position[2] - 0.815).abs() < 1e-12);
//!
//! // The mixer (eq. 43) gives the rotor speeds that hold the total weight.
//! let mixer = Mixer::new(&plant.rotors).unwrap();
//! let weight_n = plant.multibody.total_mass_kg(0.0) * 9.81;
//! let input = PlantInput {
//!     rotor_speed_commands_rad_s: mixer.mix(weight_n, [0.0; 3]).speeds_rad_s,
//!     joint_torques_nm: [0.0; 2],
//! };
//! for _ in 0..1000 {
//!     plant.step(&mut state, &input, 1e-3); // RK4, 1 ms
//! }
//! assert!(state.status.is_running());
//! assert!((state.q[2] - 1.0).abs() < 1e-9);
//! ```

#[cfg(feature = "app")]
pub mod app;
pub mod articulated;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod control;
pub mod csvio;
pub mod disturbance;
pub mod dynamics;
#[cfg(not(target_arch = "wasm32"))]
pub mod figures;
pub mod frames;
pub mod help;
pub mod identification;
pub mod input;
pub mod integrator;
pub mod interactive;
pub mod jsonl;
pub mod kinematics;
pub mod learning;
pub mod math;
pub mod output;
pub mod params;
pub mod payload;
pub mod plant;
pub mod random;
#[cfg(feature = "render")]
pub mod render;
pub mod rotors;
pub mod run;
pub mod scenario;
pub mod simulation;
pub mod spatial;
pub mod sweep;
pub mod timeline;
pub mod trajectory;
pub mod vehicle;
#[cfg(all(feature = "app", target_arch = "wasm32"))]
pub mod web;

pub use dynamics::Multibody;
pub use kinematics::{ArmGeometry, Q};
pub use params::Params;
pub use plant::{Plant, PlantInput, PlantState, SimStatus};
