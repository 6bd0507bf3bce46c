//! The whole window rendered with wgpu (Mesa's lavapipe in CI), against a stored reference.
//! The tolerance absorbs rasterisation differences between drivers, not a missing 3D view or
//! missing plots: those change tens of thousands of pixels.

use egui_kittest::{Harness, SnapshotOptions};
use rins_explorer::gui::{RinsApp, Startup};
use rins_explorer::scenario::Scenario;

#[test]
fn the_whole_window_matches_the_reference() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios/sec3_3_skew_dual_axis.toml");
    let scenario = Scenario::from_file(&path).expect("lesson scenario");
    let mut h = Harness::builder()
        .with_size(eframe::egui::vec2(1600.0, 1000.0))
        .with_pixels_per_point(1.0)
        .wgpu()
        .build_eframe(move |cc| {
            RinsApp::new(
                cc,
                Startup {
                    scenario: Some(scenario),
                    ..Default::default()
                },
            )
        });
    h.state_mut().set_playing(false);
    h.state_mut().set_synchronous(true);
    h.state_mut().set_time_s(1000.0);
    h.run();
    assert!(
        h.state().has_3d_view(),
        "the wgpu harness provides a render state"
    );
    h.snapshot_options(
        "gui_window",
        &SnapshotOptions::new()
            .output_path(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots"))
            .threshold(2.0)
            .max_failed_pixels(4000),
    );
}
