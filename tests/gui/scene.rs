//! The 3D scene is plain data: check that it draws what the physics says, without a GPU.

use rins_explorer::gui::scene::{build_scene, OrbitCamera};
use rins_explorer::scenario::Scenario;

fn label_dir(
    snapshot: &rins_explorer::gui::scene::SceneSnapshot,
    text: &str,
) -> nalgebra::Vector3<f64> {
    let l = snapshot
        .labels
        .iter()
        .find(|l| l.text == text)
        .expect("label drawn");
    l.position.cast::<f64>().normalize()
}

#[test]
fn gyro_sensing_axes_are_body_axes_plus_k_times_the_rows_of_dc() {
    let mut s = Scenario::default();
    s.gyro_mounting_arcsec.xy = 10.0;
    s.gyro_mounting_arcsec.xz = -20.0;
    s.gyro_mounting_arcsec.zy = 5.0;
    s.imu.heading_deg = 30.0;
    s.imu.tilt_deg = 10.0;
    let input = s.to_input().expect("valid");
    let k = 2000.0;
    let t = 17.0;
    let snap = build_scene(&input, t, k, &OrbitCamera::default(), 1.6);
    let c_b_n = input
        .scheme
        .state_at(t)
        .c_b_n(&input.imu.initial_attitude_m());
    let dc = input.gyro.mounting.matrix();
    for (i, name) in ["gyro x", "gyro y", "gyro z"].iter().enumerate() {
        let e = nalgebra::Vector3::ith(i, 1.0);
        let want = (c_b_n * (e + dc.row(i).transpose() * k).normalize()).normalize();
        let got = label_dir(&snap, name);
        assert!((got - want).norm() < 1e-5, "{name}: {got:?} vs {want:?}");
        let body = label_dir(&snap, ["x_b", "y_b", "z_b"][i]);
        assert!((body - c_b_n * e).norm() < 1e-5);
    }
    // With k = 1 the arcsecond errors are invisible: the gyro axes sit on the body axes.
    let snap1 = build_scene(&input, t, 1.0, &OrbitCamera::default(), 1.6);
    assert!((label_dir(&snap1, "gyro x") - label_dir(&snap1, "x_b")).norm() < 1e-3);
}

#[test]
fn the_scene_is_finite_and_the_same_size_at_every_time() {
    let input = Scenario::default().to_input().expect("valid");
    let n = build_scene(&input, 0.0, 5000.0, &OrbitCamera::default(), 1.0)
        .frame
        .meshes
        .len();
    for t in [0.0, 1.0, 59.9, 1234.5, 86_400.0] {
        let snap = build_scene(&input, t, 5000.0, &OrbitCamera::default(), 2.0);
        assert_eq!(snap.frame.meshes.len(), n);
        assert!(snap
            .frame
            .meshes
            .iter()
            .all(|m| m.model.iter().all(|v| v.is_finite())));
        assert!(snap.frame.view_proj.iter().all(|v| v.is_finite()));
        assert_eq!(snap.frame.lines.len() % 2, 0);
    }
}

#[test]
fn the_orbit_camera_stays_in_range() {
    let mut c = OrbitCamera::default();
    c.orbit(1e6, 1e6);
    assert!(c.pitch_rad <= 1.5);
    c.zoom(1e6);
    assert!(c.distance >= 2.5);
    c.zoom(-1e6);
    assert!(c.distance <= 40.0);
    assert!(c.view_proj(1.5).iter().all(|v| v.is_finite()));
}

#[test]
fn a_gyro_bias_is_drawn_along_its_body_direction_with_its_value() {
    use rins_explorer::gui::scene::{bias_glyph_length, build_scene, OrbitCamera};
    let mut input = rins_explorer::scenario::Scenario::default()
        .to_input()
        .unwrap();
    let none = build_scene(&input, 0.0, 1.0, &OrbitCamera::default(), 1.5);
    assert!(none.labels.iter().all(|l| !l.text.starts_with("b_g")));
    input.gyro.bias_rad_s =
        nalgebra::Vector3::new(0.0, 0.0, rins_explorer::engine::units::deg_h_to_rad_s(0.02));
    let snap = build_scene(&input, 0.0, 1.0, &OrbitCamera::default(), 1.5);
    let label = snap
        .labels
        .iter()
        .find(|l| l.text.starts_with("b_g"))
        .expect("bias label");
    assert_eq!(label.text, "b_g 0.020 °/h");
    // At t = 0 and no tilt body z is up: the glyph points up.
    assert!(
        label.position.x.abs() < 1e-6 && label.position.y.abs() < 1e-6 && label.position.z > 0.0
    );
    assert!(bias_glyph_length(10.0, 1.0) > bias_glyph_length(1.0, 1.0));
    assert!(bias_glyph_length(1e-9, 1.0) >= 0.25 && bias_glyph_length(1e9, 1.0) <= 1.3);
}

/// Every label of the default view, at the 3D view's usual shapes (wide 1600x1000 window, 1024
/// px, phone), lands inside the viewport: nothing the lesson points at is cut off (issue 10.14,
/// the E arrow of the ENU triad).
#[test]
fn every_label_is_inside_the_default_view() {
    use rins_explorer::gui::scene::{build_scene, OrbitCamera};
    let input = rins_explorer::scenario::Scenario::default()
        .to_input()
        .unwrap();
    for aspect in [744.0f32 / 333.0, 650.0 / 300.0, 370.0 / 260.0] {
        let camera = OrbitCamera::default();
        let snap = build_scene(&input, 0.0, 5000.0, &camera, aspect);
        for label in &snap.labels {
            let p = snap.frame.view_proj * label.position.push(1.0);
            let (x, y) = (p.x / p.w, p.y / p.w);
            assert!(
                x.abs() < 0.97 && y.abs() < 0.97,
                "{} at ({x}, {y}), aspect {aspect}",
                label.text
            );
        }
    }
}
