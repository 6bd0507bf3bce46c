//! The desktop entry point: the window, on wgpu, with a message that says what is missing when
//! it cannot open.

use super::{RinsApp, Startup};
use eframe::egui;

/// Opens the desktop window.
pub fn run_native() -> Result<(), String> {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("rins-explorer: gyro mounting errors in a rotating INS")
            .with_inner_size([1600.0, 1000.0])
            .with_min_inner_size([1000.0, 640.0]),
        renderer: eframe::Renderer::Wgpu,
        // The 3D view's blit pipeline is built for egui's pass without MSAA or depth.
        multisampling: 0,
        depth_buffer: 0,
        ..Default::default()
    };
    eframe::run_native(
        "rins-explorer",
        options,
        Box::new(|cc| {
            if cc.wgpu_render_state.is_none() {
                return Err("no wgpu render state: this machine has no usable GPU adapter".into());
            }
            Ok(Box::new(RinsApp::new(cc, Startup::default())))
        }),
    )
    .map_err(|e| {
        // Say which of the two usual causes it is: no display at all, or no GPU adapter.
        let hint = match &e {
            eframe::Error::Winit(_) | eframe::Error::WinitEventLoop(_) => {
                "is there a display? Set DISPLAY or WAYLAND_DISPLAY, or run under Xvfb"
            }
            _ => {
                "is there a usable GPU adapter? rins-explorer needs Vulkan, Metal, DirectX 12 or OpenGL through wgpu; on Linux try installing mesa-vulkan-drivers"
            }
        };
        format!("{e}\n  {hint}")
    })
}
