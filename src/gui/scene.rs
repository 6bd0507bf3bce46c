//! What the 3D view shows, as plain data for the renderer: the gimbals and the IMU at one time,
//! the body axes, the gyro sensing axes with their mounting errors exaggerated, the rotation
//! axes, the ENU frame and the Earth-rate vector. World coordinates are ENU (z up).

use super::render::{LineVertex, MeshInstance, MeshKind, SceneFrame};
use crate::engine::attitude::{rot_x, rot_z, GimbalState};
use crate::engine::simulation::SimulationInput;
use nalgebra::{Matrix3, Matrix4, Point3, Vector3};
use serde::{Deserialize, Serialize};

/// An orbit camera around the scene's centre.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OrbitCamera {
    /// Azimuth of the eye from East toward North, rad.
    pub yaw_rad: f32,
    /// Elevation of the eye above the horizon, rad.
    pub pitch_rad: f32,
    /// Distance of the eye from the centre, scene units.
    pub distance: f32,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            yaw_rad: -1.05,
            pitch_rad: 0.42,
            distance: 7.6,
        }
    }
}

impl OrbitCamera {
    /// Turns the camera by a mouse drag of `dx`, `dy` points.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.yaw_rad -= dx * 0.008;
        self.pitch_rad = (self.pitch_rad + dy * 0.008).clamp(-1.5, 1.5);
    }

    /// Zooms by a wheel delta in points (positive: closer).
    pub fn zoom(&mut self, delta: f32) {
        self.distance = (self.distance * (-delta * 0.002).exp()).clamp(2.5, 40.0);
    }

    /// The eye position, world frame.
    pub fn eye(&self) -> Vector3<f32> {
        let (sp, cp) = self.pitch_rad.sin_cos();
        let (sy, cy) = self.yaw_rad.sin_cos();
        Vector3::new(cp * cy, cp * sy, sp) * self.distance
    }

    /// Projection times view for a viewport of `aspect` = width / height, wgpu clip space.
    pub fn view_proj(&self, aspect: f32) -> Matrix4<f32> {
        let eye = self.eye();
        let view = Matrix4::look_at_rh(&Point3::from(eye), &Point3::origin(), &Vector3::z());
        let proj = Matrix4::new_perspective(aspect.max(1e-3), 38f32.to_radians(), 0.1, 100.0);
        // nalgebra's projection is OpenGL's (depth -1..1); wgpu wants 0..1.
        #[rustfmt::skip]
        let gl_to_wgpu = Matrix4::new(
            1.0, 0.0, 0.0, 0.0,
            0.0, 1.0, 0.0, 0.0,
            0.0, 0.0, 0.5, 0.5,
            0.0, 0.0, 0.0, 1.0,
        );
        gl_to_wgpu * proj * view
    }
}

/// A text label the UI draws over the 3D view at a world point.
#[derive(Clone, Debug, PartialEq)]
pub struct Label3d {
    /// World position.
    pub position: Vector3<f32>,
    /// Text.
    pub text: String,
    /// Gamma-space RGBA.
    pub color: [f32; 4],
    /// Which side of its point the text goes.
    pub placement: LabelPlacement,
}

/// Where a label's text goes relative to its point, so that labels of points that end close
/// together (a gyro axis next to its body axis: the error is exaggerated, not large) do not
/// overlap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LabelPlacement {
    /// Above and to the right of the point.
    Above,
    /// Below and to the right of the point.
    Below,
}

/// The 3D view at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneSnapshot {
    /// What the renderer draws.
    pub frame: SceneFrame,
    /// Labels for the UI to draw on top.
    pub labels: Vec<Label3d>,
}

/// Nearest to the eye plane (clip-space w) a point may be and still be projected: nearer, and
/// behind the camera, its perspective division is meaningless.
const PROJECT_MIN_W: f32 = 1e-3;

/// Where the world point `position` lands in a viewport `size` = [width, height], seen
/// through `view_proj` ([`OrbitCamera::view_proj`]): from the viewport's top-left corner, y
/// down, in the viewport's units. `None` for a point behind the camera (or in its eye plane),
/// which is not drawn. Points off to the side give positions outside the viewport.
pub fn project_to_viewport(
    view_proj: &Matrix4<f32>,
    position: Vector3<f32>,
    size: [f32; 2],
) -> Option<[f32; 2]> {
    let clip = view_proj * position.push(1.0);
    if clip.w <= PROJECT_MIN_W {
        return None;
    }
    let (x, y) = (clip.x / clip.w, clip.y / clip.w);
    // Normalised device coordinates are y up from -1 to 1; the viewport's are y down.
    Some([(x + 1.0) * 0.5 * size[0], (1.0 - y) * 0.5 * size[1]])
}

/// Colours, gamma space.
mod palette {
    pub const BACKGROUND: [f32; 4] = [0.075, 0.085, 0.105, 1.0];
    pub const GRID: [f32; 4] = [0.22, 0.25, 0.30, 1.0];
    pub const OUTER_RING: [f32; 4] = [0.45, 0.55, 0.68, 1.0];
    pub const INNER_RING: [f32; 4] = [0.78, 0.60, 0.36, 1.0];
    pub const SHAFT: [f32; 4] = [0.80, 0.82, 0.86, 1.0];
    pub const IMU: [f32; 4] = [0.36, 0.40, 0.44, 1.0];
    pub const BODY: [[f32; 4]; 3] = [
        [0.93, 0.30, 0.27, 1.0],
        [0.35, 0.82, 0.35, 1.0],
        [0.32, 0.55, 0.98, 1.0],
    ];
    pub const GYRO: [[f32; 4]; 3] = [
        [1.0, 0.66, 0.25, 1.0],
        [0.85, 1.0, 0.35, 1.0],
        [0.80, 0.55, 1.0, 1.0],
    ];
    pub const ENU: [[f32; 4]; 3] = [
        [0.85, 0.55, 0.55, 1.0],
        [0.55, 0.85, 0.55, 1.0],
        [0.55, 0.65, 0.90, 1.0],
    ];
    pub const EARTH_RATE: [f32; 4] = [0.25, 0.90, 0.92, 1.0];
    pub const GYRO_BIAS: [f32; 4] = [1.0, 0.35, 0.75, 1.0];
    pub const ACCEL_BIAS: [f32; 4] = [0.95, 0.85, 0.30, 1.0];
    pub const DECK: [f32; 4] = [0.30, 0.34, 0.30, 1.0];
    pub const DECK_LABEL: [f32; 4] = [0.70, 0.80, 0.65, 1.0];
}

/// Length of a bias glyph: grows with the decade of the bias over `unit` (a bias of `unit` is
/// 0.6 long, ten times it 0.9), within the IMU's reach; the label carries the value.
pub fn bias_glyph_length(magnitude: f64, unit: f64) -> f32 {
    (0.6 + 0.3 * (magnitude / unit).log10()).clamp(0.25, 1.3) as f32
}

fn m3_to_m4(m: &Matrix3<f64>) -> Matrix4<f32> {
    let mut out = Matrix4::identity();
    for r in 0..3 {
        for c in 0..3 {
            out[(r, c)] = m[(r, c)] as f32;
        }
    }
    out
}

fn translation(p: Vector3<f32>) -> Matrix4<f32> {
    Matrix4::new_translation(&p)
}

fn scale(x: f32, y: f32, z: f32) -> Matrix4<f32> {
    Matrix4::new_nonuniform_scaling(&Vector3::new(x, y, z))
}

/// A rotation taking +z to `dir` (unit).
fn z_to(dir: Vector3<f32>) -> Matrix4<f32> {
    let z = dir.normalize();
    let helper = if z.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let x = helper.cross(&z).normalize();
    let y = z.cross(&x);
    let mut m = Matrix4::identity();
    for r in 0..3 {
        m[(r, 0)] = x[r];
        m[(r, 1)] = y[r];
        m[(r, 2)] = z[r];
    }
    m
}

struct Builder {
    meshes: Vec<MeshInstance>,
    lines: Vec<LineVertex>,
    labels: Vec<Label3d>,
}

impl Builder {
    fn mesh(&mut self, mesh: MeshKind, model: Matrix4<f32>, color: [f32; 4]) {
        self.meshes.push(MeshInstance { mesh, model, color });
    }

    fn arrow(
        &mut self,
        from: Vector3<f32>,
        dir: Vector3<f32>,
        len: f32,
        radius: f32,
        color: [f32; 4],
    ) {
        if dir.norm() < 1e-9 || len <= 0.0 {
            return;
        }
        let head = (radius * 4.5).min(len * 0.4);
        let rot = z_to(dir);
        self.mesh(
            MeshKind::Cylinder,
            translation(from) * rot * scale(radius, radius, len - head),
            color,
        );
        self.mesh(
            MeshKind::Cone,
            translation(from)
                * rot
                * translation(Vector3::new(0.0, 0.0, len - head))
                * scale(radius * 2.4, radius * 2.4, head),
            color,
        );
    }

    fn line(&mut self, a: Vector3<f32>, b: Vector3<f32>, color: [f32; 4]) {
        self.lines.push(LineVertex {
            position: a.into(),
            color,
        });
        self.lines.push(LineVertex {
            position: b.into(),
            color,
        });
    }

    fn label(&mut self, position: Vector3<f32>, text: &str, color: [f32; 4]) {
        self.placed_label(position, text, color, LabelPlacement::Above);
    }

    fn placed_label(
        &mut self,
        position: Vector3<f32>,
        text: &str,
        color: [f32; 4],
        placement: LabelPlacement,
    ) {
        self.labels.push(Label3d {
            position,
            text: text.to_owned(),
            color,
            placement,
        });
    }
}

/// Radius of the outer gimbal ring, scene units.
pub const OUTER_RING_RADIUS: f32 = 1.9;
/// Radius of the inner gimbal ring, scene units.
pub const INNER_RING_RADIUS: f32 = 1.5;

/// The height of the ground grid, under the gimbals; the ENU frame stands on it.
const FLOOR: f32 = -2.3;
/// Height of the vehicle's deck, the plate the outer shaft stands on.
const DECK_Z: f32 = FLOOR + 0.05;

/// Builds the scene for `input` at time `t_s`, gyro mounting errors drawn `exaggeration` times
/// their size, seen by `camera` in a viewport of `aspect` = width / height.
pub fn build_scene(
    input: &SimulationInput,
    t_s: f64,
    exaggeration: f64,
    camera: &OrbitCamera,
    aspect: f32,
) -> SceneSnapshot {
    let mut b = Builder {
        meshes: Vec::new(),
        lines: Vec::new(),
        labels: Vec::new(),
    };
    let vehicle = input.vehicle.state_at(t_s);
    let state = input
        .vehicle
        .gimbals_on_deck(&input.scheme.state_at(t_s), &vehicle);
    let c_b_n = input.imu_motion_at(t_s).c_b_n;
    ground_grid(&mut b);
    // The paper's vehicle (at rest, level, heading North) is not drawn: the gimbals stand on
    // the ground grid as they always did.
    let c_v_n = if input.vehicle.is_paper_case() {
        Matrix3::identity()
    } else {
        deck(&mut b, &vehicle.c_v_n);
        vehicle.c_v_n
    };
    gimbals(&mut b, &c_v_n, &state);
    // The IMU block in the body frame.
    b.mesh(
        MeshKind::Cube,
        m3_to_m4(&c_b_n) * scale(0.62, 0.48, 0.36),
        palette::IMU,
    );
    body_and_gyro_axes(&mut b, &c_b_n, &input.gyro.mounting.matrix(), exaggeration);
    bias_glyphs(&mut b, input, &c_b_n);
    enu_and_earth_rate(&mut b, input);
    SceneSnapshot {
        frame: SceneFrame {
            view_proj: camera.view_proj(aspect),
            eye: camera.eye(),
            light_dir: Vector3::new(0.45, -0.35, 0.82).normalize(),
            clear_color: palette::BACKGROUND,
            meshes: b.meshes,
            lines: b.lines,
        },
        labels: b.labels,
    }
}

/// The ground grid below the gimbals, for depth.
fn ground_grid(b: &mut Builder) {
    let half = 3.0f32;
    let steps = 12;
    for i in 0..=steps {
        let u = -half + 2.0 * half * i as f32 / steps as f32;
        b.line(
            Vector3::new(u, -half, FLOOR),
            Vector3::new(u, half, FLOOR),
            palette::GRID,
        );
        b.line(
            Vector3::new(-half, u, FLOOR),
            Vector3::new(half, u, FLOOR),
            palette::GRID,
        );
    }
}

/// The vehicle's deck under the gimbals at its attitude `c_v_n`: a plate with its bow (the
/// vehicle's forward axis, y) marked, so roll, pitch and turns can be seen.
fn deck(b: &mut Builder, c_v_n: &Matrix3<f64>) {
    let c = m3_to_m4(c_v_n);
    b.mesh(
        MeshKind::Cube,
        c * translation(Vector3::new(0.0, 0.0, DECK_Z)) * scale(1.1, 1.7, 0.04),
        palette::DECK,
    );
    b.mesh(
        MeshKind::Cone,
        c * translation(Vector3::new(0.0, 2.6, DECK_Z)) * z_to(Vector3::y()) * scale(0.5, 0.5, 0.8),
        palette::DECK,
    );
    let bow = (c_v_n * Vector3::new(0.0, 2.5, f64::from(DECK_Z))).cast::<f32>();
    b.label(bow, "bow (vehicle y)", palette::DECK_LABEL);
}

/// The outer axis (the vertical shaft) and ring, the inner axis and ring, at the gimbal
/// angles of `state`, on a deck at attitude `c_v_n` (the identity on level ground).
fn gimbals(b: &mut Builder, c_v_n: &Matrix3<f64>, state: &GimbalState) {
    let l_outer = c_v_n * rot_z(state.angles.outer_rad);
    let inner_frame = l_outer * rot_x(state.angles.inner_rad);
    let deck = m3_to_m4(c_v_n);
    // Outer axis: the vertical shaft, fixed along the deck's up (U when level).
    b.mesh(
        MeshKind::Cylinder,
        deck * translation(Vector3::new(0.0, 0.0, FLOOR))
            * scale(0.035, 0.035, -FLOOR + OUTER_RING_RADIUS + 0.25),
        palette::SHAFT,
    );
    let outer_label = c_v_n * Vector3::new(0.0, 0.0, f64::from(OUTER_RING_RADIUS) + 0.45);
    b.label(outer_label.cast::<f32>(), "outer axis (U)", palette::SHAFT);
    // Outer ring in the outer gimbal's x-z plane: it carries the inner axis bearings at +-x.
    b.mesh(
        MeshKind::Torus,
        m3_to_m4(&l_outer)
            * m3_to_m4(&rot_x(std::f64::consts::FRAC_PI_2))
            * scale(OUTER_RING_RADIUS, OUTER_RING_RADIUS, OUTER_RING_RADIUS),
        palette::OUTER_RING,
    );
    // Inner axis L(alpha) x, between the outer ring's bearings.
    let inner_axis = (c_v_n * state.inner_axis_n()).cast::<f32>();
    b.mesh(
        MeshKind::Cylinder,
        translation(-inner_axis * OUTER_RING_RADIUS)
            * z_to(inner_axis)
            * scale(0.03, 0.03, 2.0 * OUTER_RING_RADIUS),
        palette::SHAFT,
    );
    b.label(
        inner_axis * (OUTER_RING_RADIUS + 0.3),
        "inner axis L(α)·x",
        palette::SHAFT,
    );
    // Inner ring in the inner gimbal's x-y plane, turned by beta about x.
    b.mesh(
        MeshKind::Torus,
        m3_to_m4(&inner_frame) * scale(INNER_RING_RADIUS, INNER_RING_RADIUS, INNER_RING_RADIUS),
        palette::INNER_RING,
    );
}

/// Each body axis, and beside it the gyro's sensing axis with the mounting error `dc` drawn
/// `exaggeration` times its size.
fn body_and_gyro_axes(b: &mut Builder, c_b_n: &Matrix3<f64>, dc: &Matrix3<f64>, exaggeration: f64) {
    let names_body = ["x_b", "y_b", "z_b"];
    let names_gyro = ["gyro x", "gyro y", "gyro z"];
    for i in 0..3 {
        let e_b = Vector3::ith(i, 1.0);
        let body_n = (c_b_n * e_b).cast::<f32>();
        b.arrow(Vector3::zeros(), body_n, 1.15, 0.03, palette::BODY[i]);
        b.label(body_n * 1.25, names_body[i], palette::BODY[i]);
        // The gyro on axis i measures (e_i + row_i(dC)) . w: its sensing axis in the body frame.
        let sensing_b = e_b + dc.row(i).transpose() * exaggeration;
        let sensing_n = (c_b_n * sensing_b.normalize()).cast::<f32>();
        b.arrow(Vector3::zeros(), sensing_n, 1.45, 0.018, palette::GYRO[i]);
        b.placed_label(
            sensing_n * 1.55,
            names_gyro[i],
            palette::GYRO[i],
            LabelPlacement::Below,
        );
    }
}

/// The biases, when on: a vector on the IMU along the body-frame bias, its length by decade,
/// labelled with its value.
fn bias_glyphs(b: &mut Builder, input: &SimulationInput, c_b_n: &Matrix3<f64>) {
    let biases = [
        (
            input.gyro.bias_rad_s,
            crate::engine::units::deg_h_to_rad_s(0.01),
            "b_g",
            palette::GYRO_BIAS,
        ),
        (
            input.accel.bias_mps2,
            crate::engine::units::ug_to_mps2(10.0),
            "b_a",
            palette::ACCEL_BIAS,
        ),
    ];
    for (bias_b, unit, name, color) in biases {
        let magnitude = bias_b.norm();
        if magnitude > 0.0 {
            let dir_n = (c_b_n * (bias_b / magnitude)).cast::<f32>();
            let length = bias_glyph_length(magnitude, unit);
            b.arrow(Vector3::zeros(), dir_n, length, 0.022, color);
            let text = if name == "b_g" {
                format!(
                    "{name} {:.3} °/h",
                    crate::engine::units::rad_s_to_deg_h(magnitude)
                )
            } else {
                format!(
                    "{name} {:.0} µg",
                    magnitude / crate::engine::units::MPS2_PER_UG
                )
            };
            b.label(dir_n * (length + 0.12), &text, color);
        }
    }
}

/// The ENU frame and the Earth rate on the floor, off to one side so they stay readable.
fn enu_and_earth_rate(b: &mut Builder, input: &SimulationInput) {
    // Placed so that every label of the default view is inside it (tests/gui/scene.rs).
    let corner = Vector3::new(-2.8f32, -1.7, FLOOR);
    let enu = ["E", "N", "U"];
    for (i, name) in enu.iter().enumerate() {
        let axis = Vector3::ith(i, 1.0f32);
        b.arrow(corner, axis, 0.9, 0.025, palette::ENU[i]);
        b.label(corner + axis * 1.02, name, palette::ENU[i]);
    }
    let w_ie_n = input.earth().w_ie_n();
    let w_ie_dir = w_ie_n.normalize().cast::<f32>();
    b.arrow(corner, w_ie_dir, 1.2, 0.03, palette::EARTH_RATE);
    b.label(
        corner + w_ie_dir * 1.35,
        &format!(
            "ω_ie^n = [0, {:.2}, {:.2}] °/h",
            crate::engine::units::rad_s_to_deg_h(w_ie_n.y),
            crate::engine::units::rad_s_to_deg_h(w_ie_n.z)
        ),
        palette::EARTH_RATE,
    );
}
