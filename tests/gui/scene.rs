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

/// The projection that places the labels over the 3D view: the camera's target lands in the
/// viewport's centre, a point behind the camera is not drawn, and a point lands where the
/// camera's view-projection matrix puts it (y down from the top-left corner).
#[test]
fn labels_are_projected_where_the_camera_sees_them() {
    use nalgebra::{Vector3, Vector4};
    use rins_explorer::gui::scene::{project_to_viewport, OrbitCamera};
    let camera = OrbitCamera::default();
    let size = [800.0f32, 500.0];
    let view_proj = camera.view_proj(size[0] / size[1]);
    let close = |got: [f32; 2], want: [f32; 2], what: &str| {
        assert!(
            (got[0] - want[0]).abs() < 0.05 && (got[1] - want[1]).abs() < 0.05,
            "{what}: {got:?} vs {want:?}"
        );
    };

    // The orbit camera looks at the origin: every point of its axis in front of it is the
    // centre.
    for along in [0.0f32, 0.5, -2.0] {
        let p = camera.eye() * along;
        let at = project_to_viewport(&view_proj, p, size).expect("in front of the camera");
        close(at, [400.0, 250.0], &format!("{along} of the eye"));
    }
    // Behind the camera (beyond the eye, away from the origin): not drawn.
    assert_eq!(
        project_to_viewport(&view_proj, camera.eye() * 2.0, size),
        None
    );
    assert_eq!(project_to_viewport(&view_proj, camera.eye(), size), None);

    // Points taken back from normalised device coordinates through the inverse matrix land
    // where those coordinates say: x right, y up, the viewport's corners at +-1.
    let inverse = view_proj.try_inverse().expect("invertible");
    for (ndc, want) in [
        ([0.5f32, -0.5], [600.0f32, 375.0]),
        ([-1.0, 1.0], [0.0, 0.0]),
        ([1.0, -1.0], [800.0, 500.0]),
        ([-0.25, 0.8], [300.0, 50.0]),
    ] {
        let world = inverse * Vector4::new(ndc[0], ndc[1], 0.9, 1.0);
        let world: Vector3<f32> = world.xyz() / world.w;
        let at = project_to_viewport(&view_proj, world, size).expect("in front of the camera");
        close(at, want, &format!("ndc {ndc:?}"));
    }
}

#[test]
fn a_gyro_axis_label_goes_below_its_tip_and_the_body_axis_label_above() {
    use rins_explorer::gui::scene::LabelPlacement;
    let input = Scenario::default().to_input().unwrap();
    let snap = build_scene(&input, 0.0, 5000.0, &OrbitCamera::default(), 1.6);
    for i in ["x", "y", "z"] {
        let gyro = snap
            .labels
            .iter()
            .find(|l| l.text == format!("gyro {i}"))
            .unwrap();
        let body = snap
            .labels
            .iter()
            .find(|l| l.text == format!("{i}_b"))
            .unwrap();
        assert_eq!(gyro.placement, LabelPlacement::Below, "gyro {i}");
        assert_eq!(body.placement, LabelPlacement::Above, "{i}_b");
    }
}
