//! The 3D view's rendering, kept apart from the viewer as rerun keeps `re_renderer` apart from
//! its viewer. It knows nothing of the physics or of the UI: it gets a [`SceneFrame`] and
//! draws it.
//!
//! - `frame.rs`: the [`SceneFrame`] it is given (plain data);
//! - `mesh.rs`: the unit meshes, generated as plain data (testable without a GPU);
//! - `renderer.rs`: the wgpu [`SceneRenderer`]: pipelines, buffers, uniforms, the offscreen
//!   colour + depth target (egui's pass has no depth attachment). It does not use egui;
//! - `callback.rs`: the egui_wgpu paint callback that runs it inside egui's frame.
//!
//! The WGSL is in `shaders/`, embedded as [`SCENE_WGSL`] and [`BLIT_WGSL`].

mod callback;
mod frame;
mod mesh;
mod renderer;

pub use callback::{install, SceneCallback};
pub use frame::{LineVertex, MeshInstance, SceneFrame};
pub use mesh::{MeshKind, TORUS_TUBE};
pub use renderer::{SceneRenderer, BLIT_WGSL, SCENE_WGSL};
