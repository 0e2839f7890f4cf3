//! The 3D view's renderer, apart from the app (feature `render`: wgpu, no GUI): the orbit
//! camera (`camera`), the scene a session gives (`scene`: instanced meshes and lines, built
//! each frame from the state), its GPU pipelines and offscreen frames (`gpu`), and frames of a
//! learning environment's episode (`episode`). The app draws the same scene into its 3D view
//! through an egui paint callback (`app::render`).
// Drawing only (never the physics or a recorded number): the platform's own trigonometry.
#![allow(clippy::disallowed_methods)]

pub mod camera;
pub mod episode;
pub mod gpu;
pub mod scene;
