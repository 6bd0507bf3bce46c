//! The whole window rendered with wgpu (Mesa's lavapipe in CI), against a stored reference.
//! The tolerance absorbs rasterisation differences between drivers, not a missing 3D view or
//! missing plots: those change tens of thousands of pixels.

use crate::harness::{lesson_scenario, rendered, WINDOW};
use egui_kittest::SnapshotOptions;
use rins_explorer::gui::Startup;

#[test]
fn the_whole_window_matches_the_reference() {
    let startup = Startup {
        scenario: Some(lesson_scenario("sec3_3_skew_dual_axis.toml")),
        ..Default::default()
    };
    let mut h = rendered(startup, WINDOW, 1000.0);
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

/// Renders the window at the sizes of issue 10 into `$RINS_SHOTS_DIR` (default
/// `target/shots`), for a person to look at: `cargo test --test gui snapshot:: -- --ignored`.
#[test]
#[ignore = "writes screenshots for review; run with --ignored"]
fn screenshots_at_the_sizes_of_issue_10() {
    use rins_explorer::gui::lessons::LESSONS;
    let dir = std::env::var("RINS_SHOTS_DIR").map_or_else(
        |_| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/shots"),
        std::path::PathBuf::from,
    );
    std::fs::create_dir_all(&dir).expect("shots folder");
    let skew = LESSONS
        .iter()
        .find(|l| l.id() == "sec3_3_skew_dual_axis")
        .expect("lesson");
    for (w, h, name) in [
        (1600.0, 1000.0, "1600x1000"),
        (1280.0, 720.0, "1280x720"),
        (1024.0, 700.0, "1024x700"),
        (800.0, 600.0, "800x600"),
        (390.0, 844.0, "390x844"),
    ] {
        let scenario = skew.scenario().expect("lesson scenario");
        let startup = Startup {
            scenario: Some(scenario),
            lesson: Some("sec3_3_skew_dual_axis".into()),
            ..Default::default()
        };
        let mut harness = rendered(startup, eframe::egui::vec2(w, h), 1000.0);
        let image = harness.render().expect("render");
        image
            .save(dir.join(format!("app-{name}.png")))
            .expect("write png");
    }
}
