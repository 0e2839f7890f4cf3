//! Frames of a closed loop that is not a live session (a learning environment's episode),
//! drawn offscreen by the app's own renderer on whatever adapter the machine has (software
//! rendering works: lavapipe, llvmpipe): the learning environments' `rgb_array`.

use super::camera::OrbitCamera;
use super::gpu::render_offscreen;
use super::scene::{Visuals, build_scene};
use crate::interactive::Session;
use crate::scenario::Scenario;
use crate::simulation::{SimState, Simulation};

/// A wgpu device found once, for any number of frames.
#[derive(Debug)]
pub struct EpisodeRenderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    /// The adapter's description (its name and backend).
    pub adapter: String,
}

impl EpisodeRenderer {
    /// Find an adapter (any backend, `WGPU_BACKEND` when set) and a device on it; the problem,
    /// named, when there is none.
    pub fn new() -> Result<Self, String> {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::LowPower,
            ..Default::default()
        }))
        .map_err(|e| {
            format!(
                "no graphics adapter to draw with ({e}): install a Vulkan or GL driver (on Debian, mesa-vulkan-drivers gives lavapipe, a software one)"
            )
        })?;
        let info = adapter.get_info();
        let (device, queue) =
            pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
                .map_err(|e| format!("no device on the adapter {}: {e}", info.name))?;
        Ok(Self {
            device,
            queue,
            adapter: format!("{} ({:?})", info.name, info.backend),
        })
    }

    /// A frame of `sim` in `state` (flying `scenario`), `width` x `height`, RGB rows top to
    /// bottom: the camera looks at the vehicle from its default angle, 2.2 m away; the target
    /// marker is the scenario's last move's pose.
    pub fn frame(
        &self,
        scenario: &Scenario,
        sim: &Simulation,
        state: &SimState,
        width: u32,
        height: u32,
    ) -> Vec<u8> {
        let mut session = Session::new(scenario.clone());
        if let Some(v) = session.vehicles.first_mut() {
            v.sim = sim.clone();
            v.state = state.clone();
        }
        if let Some(w) = scenario.file.waypoints.last() {
            session.target.position_m = w.ee_position_m;
            session.target.gripper_rpy_rad = w.gripper_rpy_rad;
        }
        let q = state.plant.q;
        let camera = OrbitCamera {
            target: [q[0], q[1], q[2] - 0.1],
            distance_m: 2.2,
            ..OrbitCamera::default()
        };
        let scene = build_scene(
            &session,
            &camera,
            f64::from(width) / f64::from(height.max(1)),
            &Visuals::default(),
        );
        let rgba = render_offscreen(&self.device, &self.queue, &scene, width, height);
        rgba.chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect()
    }
}
