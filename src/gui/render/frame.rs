//! What the renderer is given, as plain data: one frame of the 3D view (meshes with model
//! matrices and colours, coloured line segments, the camera's matrices). The scene builds it
//! from the physics; the renderer draws it without knowing what it shows.

use super::mesh::MeshKind;
use nalgebra::{Matrix4, Vector3};

/// One placed mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshInstance {
    /// Which mesh.
    pub mesh: MeshKind,
    /// Model to world (ENU) matrix.
    pub model: Matrix4<f32>,
    /// Gamma-space RGBA.
    pub color: [f32; 4],
}

/// One end of a line segment.
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct LineVertex {
    /// World (ENU) position.
    pub position: [f32; 3],
    /// Gamma-space RGBA.
    pub color: [f32; 4],
}

/// Everything one frame of the 3D view draws.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFrame {
    /// Projection times view, world to wgpu clip space (depth 0..1).
    pub view_proj: Matrix4<f32>,
    /// Camera position, world frame.
    pub eye: Vector3<f32>,
    /// Direction toward the light, world frame.
    pub light_dir: Vector3<f32>,
    /// Background, gamma-space RGBA.
    pub clear_color: [f32; 4],
    /// Lit meshes.
    pub meshes: Vec<MeshInstance>,
    /// Unlit segments, two vertices each.
    pub lines: Vec<LineVertex>,
}
