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
    let dir = crate::harness::shots_dir();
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

/// Renders the views of issue 16 into `$RINS_SHOTS_DIR` (default `target/shots`) as
/// `issue16-*.png`, for a person to look at: `cargo test --test gui issue_16 -- --ignored`.
/// `$RINS_SHOTS` picks some by name (comma-separated), all by default.
#[test]
#[ignore = "writes screenshots for review; run with --ignored"]
fn screenshots_of_issue_16() {
    use eframe::egui::vec2;
    use rins_explorer::gui::design::DesignTab;
    use rins_explorer::gui::lessons::LESSONS;
    let dir = crate::harness::shots_dir();
    let wanted = std::env::var("RINS_SHOTS").unwrap_or_default();
    let want = |name: &str| wanted.is_empty() || wanted.split(',').any(|w| w == name);
    let lesson_startup = |id: &str| {
        let lesson = LESSONS.iter().find(|l| l.id() == id).expect("lesson");
        Startup {
            scenario: Some(lesson.scenario().expect("lesson scenario")),
            lesson: Some(id.to_owned()),
            ..Default::default()
        }
    };
    let save = |h: &mut egui_kittest::Harness<'static, rins_explorer::gui::RinsApp>, name: &str| {
        let image = h.render().expect("render");
        image
            .save(dir.join(format!("issue16-{name}.png")))
            .expect("write png");
        // The period plot's cell, at full size, to look at closely.
        let plots = h.state().layout().plots;
        if plots.is_positive() && h.state().design().tab() == DesignTab::Run {
            let cell = plots
                .with_min_x(plots.center().x)
                .with_max_y(plots.center().y);
            let crop = image::imageops::crop_imm(
                &image,
                cell.left() as u32,
                cell.top() as u32,
                cell.width() as u32,
                cell.height() as u32,
            )
            .to_image();
            crop.save(dir.join(format!("issue16-{name}-periods.png")))
                .expect("write png");
        }
    };
    for (name, id) in [
        ("lesson-a-static", "intro_1_auto_compensation_static"),
        ("lesson-c", "intro_3_scale_factor"),
        ("lesson-d", "intro_4_asymmetry"),
        ("bad-order", "dual_axis_bad_order"),
    ] {
        if want(name) {
            let mut h = rendered(lesson_startup(id), WINDOW, 1000.0);
            save(&mut h, name);
        }
    }
    if want("lesson-c-reversing") {
        let mut startup = lesson_startup("intro_3_scale_factor");
        if let Some(s) = startup.scenario.as_mut() {
            s.scheme.preset = rins_explorer::scenario::SchemePreset::Reversing;
        }
        let mut h = rendered(startup, WINDOW, 1000.0);
        save(&mut h, "lesson-c-reversing");
    }
    if want("lessons-tab-1024") {
        let mut h = rendered(
            lesson_startup("dual_axis_bad_order"),
            vec2(1024.0, 700.0),
            0.0,
        );
        use egui_kittest::kittest::Queryable;
        h.get_by_label("Lessons").click();
        h.run();
        h.run();
        save(&mut h, "lessons-tab-1024");
    }
    // The design views' scenario: `$RINS_SHOTS_SCENARIO`, or the skew lesson's.
    let design = std::env::var("RINS_SHOTS_SCENARIO")
        .ok()
        .and_then(|path| std::fs::read_to_string(path).ok());
    for (name, tab, size) in [
        ("compare-1024", DesignTab::Compare, vec2(1024.0, 700.0)),
        ("compare-1600", DesignTab::Compare, WINDOW),
        ("matrix-1024", DesignTab::Sensitivity, vec2(1024.0, 700.0)),
        ("budget-1024", DesignTab::Budget, vec2(1024.0, 700.0)),
    ] {
        if !want(name) {
            continue;
        }
        let startup = match &design {
            Some(text) => Startup {
                scenario: Some(
                    rins_explorer::scenario::Scenario::from_toml_str(text, "design")
                        .expect("parses"),
                ),
                ..Default::default()
            },
            None => lesson_startup("sec3_3_skew_dual_axis"),
        };
        let mut h = rendered(startup, size, 0.0);
        h.state_mut().design_mut().set_tab(tab);
        h.state_mut().design_mut().set_draws(100);
        for _ in 0..3000 {
            h.step();
            if h.state().design().is_open_view_finished() {
                break;
            }
        }
        h.run();
        save(&mut h, name);
    }
}

/// Renders the "Design a scheme" view with a finished search of the skew lesson's IMU with
/// mounting, bias and scale-factor sigmas into `$RINS_SHOTS_DIR` (default `/work/shots`) as
/// `designer-1600x1000.png` and `designer-1280x720.png`, for a person to look at:
/// `cargo test --test gui designer_screenshots -- --ignored`.
#[test]
#[ignore = "writes screenshots for review; run with --ignored"]
fn designer_screenshots() {
    let dir = crate::harness::shots_dir();
    let evaluations = std::env::var("RINS_SHOTS_EVALUATIONS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(80);
    let mut scenario = lesson_scenario("sec3_3_skew_dual_axis.toml");
    scenario.gyro_mounting_arcsec_sigma.xz = 5.0;
    scenario.gyro_mounting_arcsec_sigma.yz = 5.0;
    scenario.gyro_mounting_arcsec_sigma.zx = 5.0;
    scenario.gyro_bias_deg_h_sigma.x = 0.005;
    scenario.gyro_bias_deg_h_sigma.z = 0.005;
    scenario.gyro_scale_factor_ppm_sigma.z = 5.0;
    scenario.accel_bias_ug_sigma.y = 20.0;
    scenario.run.duration_h = scenario.run.duration_h.min(12.0);
    for (w, h, name) in [(1600.0, 1000.0, "1600x1000"), (1280.0, 720.0, "1280x720")] {
        let startup = Startup {
            scenario: Some(scenario.clone()),
            ..Default::default()
        };
        let mut harness = rendered(startup, eframe::egui::vec2(w, h), 0.0);
        crate::harness::open_designer(&mut harness, evaluations, 500.0);
        let current = harness.state().scenario().clone();
        harness
            .state_mut()
            .design_mut()
            .designer_mut()
            .start(&current)
            .expect("starts");
        for _ in 0..20_000 {
            harness.step();
            if !harness.state().design().designer().is_running() {
                break;
            }
        }
        harness.step();
        harness.step();
        let image = harness.render().expect("render");
        image
            .save(dir.join(format!("designer-{name}.png")))
            .expect("write png");
    }
}
