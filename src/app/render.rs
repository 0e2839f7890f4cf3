//! The 3D view's paint callback: the scene's GPU resources (`render::gpu`) live in egui's
//! callback resources, built once; each frame `prepare` uploads and `paint` draws into egui's
//! render pass (the egui custom-3D pattern).

pub use crate::render::gpu::{DEPTH_FORMAT, SCENE_WGSL, SceneRenderer, render_offscreen};
use crate::render::scene::SceneFrame;
use eframe::egui_wgpu::{self, wgpu};

/// The paint callback of one frame of the 3D view.
#[derive(Debug)]
pub struct SceneCallback {
    /// What to draw.
    pub frame: SceneFrame,
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(r) = resources.get_mut::<SceneRenderer>() {
            r.prepare(queue, &self.frame);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(r) = resources.get::<SceneRenderer>() {
            r.paint(pass);
        }
    }
}

use eframe::egui;
