//! The unit meshes of the 3D view, generated as plain data (no GPU): a cube, a torus, a
//! cylinder, a cone and a sphere, each a triangle list the model matrix of an instance places.
//! The torus and the sphere are surfaces over a parametric (u, v) grid, built by one helper.

use std::f32::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI, TAU};

/// The shapes the renderer knows, each a unit mesh the model matrix places.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum MeshKind {
    /// The cube `[-1, 1]^3`.
    Cube,
    /// A ring of radius 1 in the xy plane, tube radius [`TORUS_TUBE`].
    Torus,
    /// Radius 1, from z = 0 to z = 1.
    Cylinder,
    /// Base radius 1 at z = 0, apex at z = 1.
    Cone,
    /// Radius 1.
    Sphere,
}

/// Every [`MeshKind`], in the order of the shared vertex buffer and of the draws.
pub(super) const MESH_KINDS: [MeshKind; 5] = [
    MeshKind::Cube,
    MeshKind::Torus,
    MeshKind::Cylinder,
    MeshKind::Cone,
    MeshKind::Sphere,
];

/// Tube radius of the unit torus, relative to its ring radius.
pub const TORUS_TUBE: f32 = 0.035;

/// One vertex of a mesh, as the vertex buffer holds it.
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub(super) struct MeshVertex {
    /// Model-space position.
    pub(super) position: [f32; 3],
    /// Model-space outward normal (unit).
    pub(super) normal: [f32; 3],
}

fn vertex(position: [f32; 3], normal: [f32; 3]) -> MeshVertex {
    MeshVertex { position, normal }
}

/// A surface over a parametric grid: the vertices at the grid's nodes and the triangles
/// between them, three indices each.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct GridSurface {
    pub(super) vertices: Vec<MeshVertex>,
    pub(super) indices: Vec<u32>,
}

impl GridSurface {
    /// The surface `point(i, j)` over the nodes `i` in `0..=nu`, `j` in `0..=nv`, two
    /// triangles a cell. The last row and column are nodes of their own (not the first ones
    /// again): a closed surface's seam then has exactly the positions `point` gives there.
    pub(super) fn new(nu: usize, nv: usize, point: impl Fn(usize, usize) -> MeshVertex) -> Self {
        let mut vertices = Vec::with_capacity((nu + 1) * (nv + 1));
        for i in 0..=nu {
            for j in 0..=nv {
                vertices.push(point(i, j));
            }
        }
        let node = |i: usize, j: usize| (i * (nv + 1) + j) as u32;
        let mut indices = Vec::with_capacity(6 * nu * nv);
        for i in 0..nu {
            for j in 0..nv {
                let (a, b, c, d) = (
                    node(i, j),
                    node(i + 1, j),
                    node(i + 1, j + 1),
                    node(i, j + 1),
                );
                indices.extend([a, b, c, a, c, d]);
            }
        }
        Self { vertices, indices }
    }

    /// The triangles as a plain list, three vertices each (the renderer draws its meshes from
    /// one shared vertex buffer without an index buffer).
    pub(super) fn triangle_list(&self) -> Vec<MeshVertex> {
        self.indices
            .iter()
            .map(|&i| self.vertices[i as usize])
            .collect()
    }
}

/// The triangles (no index buffer) of the unit mesh `kind`.
pub(super) fn build_mesh(kind: MeshKind) -> Vec<MeshVertex> {
    match kind {
        MeshKind::Cube => cube(),
        MeshKind::Torus => torus().triangle_list(),
        MeshKind::Cylinder => cylinder(),
        MeshKind::Cone => cone(),
        MeshKind::Sphere => sphere().triangle_list(),
    }
}

fn cube() -> Vec<MeshVertex> {
    let mut v = Vec::new();
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let mut n = [0.0; 3];
            n[axis] = sign;
            let (u, w) = ((axis + 1) % 3, (axis + 2) % 3);
            let corner = |a: f32, b: f32| {
                let mut p = [0.0; 3];
                p[axis] = sign;
                p[u] = a;
                p[w] = b;
                vertex(p, n)
            };
            let quad = [
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0),
            ];
            v.extend([quad[0], quad[1], quad[2], quad[0], quad[2], quad[3]]);
        }
    }
    v
}

fn torus() -> GridSurface {
    let (nu, nv) = (96, 16);
    let r = TORUS_TUBE;
    GridSurface::new(nu, nv, |i, j| {
        let (su, cu) = (TAU * i as f32 / nu as f32).sin_cos();
        let (sv, cv) = (TAU * j as f32 / nv as f32).sin_cos();
        let n = [cu * cv, su * cv, sv];
        let p = [(1.0 + r * cv) * cu, (1.0 + r * cv) * su, r * sv];
        vertex(p, n)
    })
}

fn sphere() -> GridSurface {
    let (nu, nv) = (24, 12);
    GridSurface::new(nu, nv, |i, j| {
        let (su, cu) = (TAU * i as f32 / nu as f32).sin_cos();
        let (sv, cv) = (PI * j as f32 / nv as f32 - FRAC_PI_2).sin_cos();
        let p = [cu * cv, su * cv, sv];
        vertex(p, p)
    })
}

fn cylinder() -> Vec<MeshVertex> {
    let mut v = Vec::new();
    let n = 24;
    for i in 0..n {
        let (s0, c0) = (TAU * i as f32 / n as f32).sin_cos();
        let (s1, c1) = (TAU * (i + 1) as f32 / n as f32).sin_cos();
        let a = vertex([c0, s0, 0.0], [c0, s0, 0.0]);
        let b = vertex([c1, s1, 0.0], [c1, s1, 0.0]);
        let c = vertex([c1, s1, 1.0], [c1, s1, 0.0]);
        let d = vertex([c0, s0, 1.0], [c0, s0, 0.0]);
        v.extend([a, b, c, a, c, d]);
        let top = [0.0, 0.0, 1.0];
        v.extend([
            vertex([0.0, 0.0, 1.0], top),
            vertex([c0, s0, 1.0], top),
            vertex([c1, s1, 1.0], top),
        ]);
        let bottom = [0.0, 0.0, -1.0];
        v.extend([
            vertex([0.0, 0.0, 0.0], bottom),
            vertex([c1, s1, 0.0], bottom),
            vertex([c0, s0, 0.0], bottom),
        ]);
    }
    v
}

fn cone() -> Vec<MeshVertex> {
    let mut v = Vec::new();
    let n = 24;
    let k = FRAC_1_SQRT_2;
    for i in 0..n {
        let (s0, c0) = (TAU * i as f32 / n as f32).sin_cos();
        let (s1, c1) = (TAU * (i + 1) as f32 / n as f32).sin_cos();
        let (sm, cm) = (TAU * (i as f32 + 0.5) / n as f32).sin_cos();
        v.extend([
            vertex([c0, s0, 0.0], [c0 * k, s0 * k, k]),
            vertex([c1, s1, 0.0], [c1 * k, s1 * k, k]),
            vertex([0.0, 0.0, 1.0], [cm * k, sm * k, k]),
        ]);
        let bottom = [0.0, 0.0, -1.0];
        v.extend([
            vertex([0.0, 0.0, 0.0], bottom),
            vertex([c1, s1, 0.0], bottom),
            vertex([c0, s0, 0.0], bottom),
        ]);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn norm(v: [f32; 3]) -> f32 {
        (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
    }

    #[test]
    fn a_grid_surface_has_a_node_per_grid_point_and_two_triangles_a_cell() {
        let s = GridSurface::new(3, 2, |i, j| {
            vertex([i as f32, j as f32, 0.0], [0.0, 0.0, 1.0])
        });
        assert_eq!(s.vertices.len(), 4 * 3);
        assert_eq!(s.indices.len(), 6 * 3 * 2);
        assert!(s.indices.iter().all(|&i| (i as usize) < s.vertices.len()));
        // The first cell: (0,0) (1,0) (1,1), then (0,0) (1,1) (0,1).
        let at = |k: usize| s.vertices[s.indices[k] as usize].position;
        let first: Vec<_> = (0..6).map(at).collect();
        assert_eq!(
            first,
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0]
            ]
        );
        assert_eq!(s.triangle_list().len(), s.indices.len());
    }

    #[test]
    fn the_torus_is_a_tube_of_its_radius_around_the_unit_ring() {
        let t = torus();
        assert_eq!(t.indices.len(), 6 * 96 * 16);
        for v in &t.vertices {
            let [x, y, z] = v.position;
            let from_ring = ((x.hypot(y) - 1.0).powi(2) + z * z).sqrt();
            assert!((from_ring - TORUS_TUBE).abs() < 1e-6, "{v:?}");
            assert!((norm(v.normal) - 1.0).abs() < 1e-6, "{v:?}");
        }
    }

    #[test]
    fn the_sphere_is_the_unit_sphere_with_outward_normals() {
        let s = sphere();
        assert_eq!(s.indices.len(), 6 * 24 * 12);
        for v in &s.vertices {
            assert!((norm(v.position) - 1.0).abs() < 1e-6, "{v:?}");
            assert_eq!(v.normal, v.position);
        }
    }

    #[test]
    fn every_mesh_is_whole_triangles_of_finite_unit_normal_vertices() {
        for kind in MESH_KINDS {
            let mesh = build_mesh(kind);
            assert!(!mesh.is_empty() && mesh.len() % 3 == 0, "{kind:?}");
            for v in &mesh {
                assert!(v.position.iter().all(|c| c.is_finite()), "{kind:?}");
                assert!((norm(v.normal) - 1.0).abs() < 1e-6, "{kind:?} {v:?}");
            }
        }
    }
}
