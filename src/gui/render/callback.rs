//! The bridge between egui and the renderer: [`install`] puts a [`SceneRenderer`] into
//! egui_wgpu's callback resources, and [`SceneCallback`], egui_wgpu's paint callback, has it
//! draw a frame offscreen in `prepare` and copy the image into egui's pass in `paint`. It
//! never panics: without an installed renderer it draws nothing.

use super::frame::SceneFrame;
use super::renderer::SceneRenderer;
use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use std::sync::Arc;

/// Installs the renderer in egui_wgpu's callback resources.
pub fn install(render_state: &egui_wgpu::RenderState) {
    let renderer = SceneRenderer::new(
        &render_state.device,
        &render_state.queue,
        &render_state.adapter,
        render_state.target_format,
    );
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
}

/// The paint callback of one frame of the 3D view.
pub struct SceneCallback {
    /// What to draw.
    pub frame: Arc<SceneFrame>,
    /// The view's size in physical pixels.
    pub size_px: [u32; 2],
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &egui_wgpu::ScreenDescriptor,
        egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let limit = device.limits().max_texture_dimension_2d;
        let size_px = self.size_px.map(|s| s.clamp(1, limit));
        // Missing resources (no renderer installed) mean nothing is drawn, never a panic.
        if let Some(renderer) = callback_resources.get_mut::<SceneRenderer>() {
            renderer.draw_offscreen(device, queue, egui_encoder, &self.frame, size_px);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = callback_resources.get::<SceneRenderer>() {
            renderer.blit(render_pass);
        }
    }
}
