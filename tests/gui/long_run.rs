//! A run that takes minutes (issue 16): the time bar says how far it is and how long it still
//! takes, Cancel stops it with nothing of the scenario lost, the plots draw what is computed so
//! far (the time never past it), and say "computing" where the data will come.

use crate::harness::{self, lesson_scenario, WINDOW};
use eframe::egui::Vec2;
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use rins_explorer::engine::scheme::GimbalAxis;
use rins_explorer::gui::model::Coverage;
use rins_explorer::gui::{RinsApp, Startup};
use rins_explorer::scenario::{Scenario, SchemePreset, StepSpec};
use std::time::{Duration, Instant};

/// `hours` of a scheme that never returns to its start, with the gyro scale-factor asymmetry
/// (no closed form then): millions of pieces, walked piece by piece, minutes of work (720 h:
/// the run).
fn slow_scenario_of(hours: f64) -> Scenario {
    let mut s = Scenario {
        name: "slow".into(),
        ..Default::default()
    };
    s.run.duration_h = hours;
    s.gyro_mounting_arcsec.zy = 20.0;
    s.gyro_scale_asymmetry_ppm.x = 10.0;
    s.scheme.preset = SchemePreset::Custom;
    s.scheme.steps = vec![StepSpec::Rotate {
        axis: GimbalAxis::Outer,
        angle_deg: 100.0 * 2f64.sqrt(),
        rate_deg_s: 1000.0,
        accel_deg_s2: None,
    }];
    s
}

/// The run: 720 h of [`slow_scenario_of`].
fn slow_scenario() -> Scenario {
    slow_scenario_of(720.0)
}

/// The app in a `size` window with every run on a worker thread, as a slow one goes, opened on
/// the default scenario (quick) and then given `scenario`, as a user opens a file; paused.
fn computing_at(
    scenario: &Scenario,
    builder: egui_kittest::HarnessBuilder<RinsApp>,
) -> Harness<'static, RinsApp> {
    let mut h = harness::paused(builder, Startup::default());
    h.step();
    h.state_mut().set_runs_in_background(true);
    harness::accept_scenario(&mut h, "slow.toml", scenario);
    h.step();
    h
}

/// [`computing_at`] in the usual window.
fn computing(scenario: &Scenario) -> Harness<'static, RinsApp> {
    computing_at(scenario, Harness::builder().with_size(WINDOW))
}

/// Steps `h` (a frame every 20 ms of wall time) until `done` holds, for at most `limit_s`.
fn wait_until(
    h: &mut Harness<'static, RinsApp>,
    limit_s: u64,
    what: &str,
    done: impl Fn(&Harness<'static, RinsApp>) -> bool,
) {
    let started = Instant::now();
    while !done(h) {
        assert!(
            started.elapsed().as_secs() < limit_s,
            "{what} did not come in {limit_s} s"
        );
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
}

/// The progress line's text, if the time bar shows one.
fn progress_line(h: &Harness<'static, RinsApp>) -> Option<String> {
    h.query_by_label_contains("computing... ")
        // A label's text is its value in AccessKit.
        .and_then(|node| node.accesskit_node().value())
}

#[test]
fn a_long_run_shows_its_progress_and_the_time_left_and_a_cancel_button() {
    let mut h = computing(&slow_scenario());
    assert!(
        h.state().is_computing_in_background(),
        "the run goes to a worker"
    );
    let first = progress_line(&h).expect("a progress line while the run computes");
    assert!(first.starts_with("computing... "), "{first}");
    assert!(h.query_by_label("Cancel").is_some(), "no Cancel button");
    // Once a second of it has run, the line says how long the rest takes.
    wait_until(&mut h, 30, "an estimate", |h| {
        h.state()
            .run_progress()
            .is_some_and(|p| p.remaining_s().is_some())
    });
    h.step();
    let line = progress_line(&h).unwrap();
    assert!(line.contains("about ") && line.ends_with(" left"), "{line}");
    // And it follows the walk.
    wait_until(&mut h, 30, "a new progress line", |h| {
        progress_line(h).is_some_and(|l| l != line)
    });
    h.state_mut().set_runs_in_background(false);
}

#[test]
fn cancel_stops_the_run_keeps_the_scenario_and_offers_to_run_again() {
    let slow = slow_scenario();
    let mut h = computing(&slow);
    wait_until(&mut h, 30, "some progress", |h| {
        h.state().run_progress().is_some_and(|p| p.fraction > 0.0)
    });
    h.get_by_label("Cancel").click();
    h.step();
    h.step();
    assert!(!h.state().is_computing_in_background(), "still computing");
    assert_eq!(
        h.state().scenario(),
        &slow,
        "the scenario is kept as it was"
    );
    let cancelled = h
        .state()
        .run_cancelled()
        .expect("the app knows the run was cancelled");
    assert!(
        cancelled.fraction > 0.0 && !cancelled.exact,
        "{cancelled:?}"
    );
    assert!(h.query_by_label_contains("run cancelled at ").is_some());
    assert!(h.query_by_label("Cancel").is_none());
    // The worker stops within its slice.
    let started = Instant::now();
    while h.state().workers_running() > 0 {
        assert!(started.elapsed().as_secs() < 10, "the worker goes on");
        std::thread::sleep(Duration::from_millis(20));
    }
    // The plots keep what was computed, marked as cancelled.
    assert!(matches!(
        h.state().plotted().coverage,
        Coverage::Cancelled { .. }
    ));
    assert!(h
        .query_all_by_label("not computed: run cancelled")
        .next()
        .is_some());
    // Run again starts it over.
    h.get_by_label("Run again").click();
    h.step();
    h.step();
    assert!(h.state().is_computing_in_background(), "not started again");
    assert!(h.state().run_cancelled().is_none());
    assert!(progress_line(&h).is_some());
}

#[test]
fn cancelling_the_exact_strapdown_drops_only_its_overlay() {
    let mut scenario = lesson_scenario("vehicle_2_roll_and_pitch.toml");
    scenario.run.duration_h = 72.0;
    let mut h = computing(&scenario);
    wait_until(&mut h, 60, "the linear run", |h| {
        h.state().output().is_some()
    });
    h.get_by_label("exact").click();
    h.step();
    // The linear run comes first and is shown whole while the exact strapdown walks on.
    wait_until(&mut h, 60, "the linear run before the exact one", |h| {
        h.state().output().is_some() && h.state().is_computing_in_background()
    });
    wait_until(&mut h, 60, "part of the exact run drawn", |h| {
        !h.state().plotted().exact_phi_arcsec.is_empty()
    });
    assert!(
        h.state().is_computing_in_background(),
        "the exact run is too quick for the test"
    );
    // Past the overlay's front, the run-wide plots say it is still coming.
    h.step();
    let coming = h
        .query_all_by_label("exact strapdown: computing...")
        .count();
    assert_eq!(coming, 2, "the angle and position plots");
    h.get_by_label("Cancel").click();
    h.step();
    h.step();
    let state = h.state();
    assert!(!state.is_computing_in_background());
    assert!(state.output().is_some(), "the linear run is kept");
    assert_eq!(state.plotted().coverage, Coverage::Whole);
    assert!(
        state.plotted().exact_phi_arcsec.is_empty(),
        "the overlay stays"
    );
    assert!(!state.run_options().exact, "the exact box stays ticked");
    assert!(state.run_cancelled().is_some_and(|c| c.exact));
    assert!(h
        .query_by_label_contains("exact strapdown cancelled at ")
        .is_some());
    assert!(h.query_by_label("exact strapdown: computing...").is_none());
}

#[test]
fn the_plots_draw_what_is_computed_so_far_and_the_time_stays_in_it() {
    // Shorter than the issue's: its samples come ten times as often.
    let slow = slow_scenario_of(72.0);
    let duration_s = slow.run.duration_h * 3600.0;
    let mut h = computing(&slow);
    wait_until(&mut h, 30, "partial series", |h| {
        let p = h.state().plotted();
        p.phi_arcsec.len() > 2 && !p.period_accumulation_arcsec.is_empty()
    });
    let plotted = h.state().plotted().clone();
    let computed_s = h.state().computed_s();
    assert!(matches!(plotted.coverage, Coverage::Computing { .. }));
    assert!(computed_s > 0.0 && computed_s < duration_s, "{computed_s}");
    let last_h = plotted.position_error_m.last().unwrap()[0];
    assert!((last_h * 3600.0 - computed_s).abs() < 1e-6, "{last_h} h");
    assert_eq!(plotted.accumulated_arcsec.len(), plotted.phi_arcsec.len());
    assert!(
        !plotted.eps_n_deg_h.is_empty(),
        "eps^n needs only the scheme"
    );
    // The time goes no further than the data: set past them, or played.
    h.state_mut().set_time_s(duration_s);
    assert!(h.state().time_s() <= h.state().computed_s());
    h.state_mut().set_playing(true);
    for _ in 0..30 {
        h.step();
        assert!(h.state().time_s() <= h.state().computed_s() + 1e-9);
    }
    // The series grow as the walk goes on.
    let before = h.state().plotted().phi_arcsec.len();
    wait_until(&mut h, 30, "more samples", |h| {
        h.state().plotted().phi_arcsec.len() > before
    });
}

#[test]
fn the_plots_say_computing_where_the_data_will_come() {
    let mut h = computing(&slow_scenario());
    h.step();
    assert!(h.state().is_computing_in_background());
    // The scheme turns: no plot may call it a static IMU while its run computes.
    assert!(h
        .query_by_label("static IMU: no rotation period, nothing accumulates per period")
        .is_none());
    assert!(h.state().plotted().rotates);
    // The run-wide plots (and the period plot) say so where their data will come.
    let computing = h.query_all_by_label("computing...").count();
    assert!(computing >= 2, "{computing} plots say computing");
}

/// The folder the screenshot writers write to (`$RINS_SHOTS_DIR`, default `target/shots`),
/// made, and a GPU harness at a projector's 1280x720.
fn shots_at_1280x720() -> (std::path::PathBuf, egui_kittest::HarnessBuilder<RinsApp>) {
    let dir = crate::harness::shots_dir();
    let builder = Harness::builder()
        .with_size(Vec2::new(1280.0, 720.0))
        .with_pixels_per_point(1.0)
        .wgpu();
    (dir, builder)
}

/// Renders the app mid-run at 1280x720 into `$RINS_SHOTS_DIR` (default `target/shots`) as
/// `long-run-computing.png` (and `long-run-cancelled.png` after Cancel), for a person to look
/// at: `cargo test --test gui long_run::screenshots -- --ignored`.
#[test]
#[ignore = "writes screenshots for review; run with --ignored"]
fn screenshots_of_a_long_run() {
    let (dir, builder) = shots_at_1280x720();
    let mut h = computing_at(&slow_scenario_of(72.0), builder);
    wait_until(&mut h, 60, "an estimate and a few samples", |h| {
        h.state()
            .run_progress()
            .is_some_and(|p| p.remaining_s().is_some())
            && h.state().plotted().phi_arcsec.len() > 20
    });
    h.state_mut().set_time_s(1e9);
    h.step();
    h.step();
    h.render()
        .unwrap()
        .save(dir.join("long-run-computing.png"))
        .unwrap();
    h.get_by_label("Cancel").click();
    h.step();
    h.step();
    h.render()
        .unwrap()
        .save(dir.join("long-run-cancelled.png"))
        .unwrap();
}

/// Renders the exact strapdown mid-run at 1280x720 (the linear run whole, the exact overlay
/// part way) into `$RINS_SHOTS_DIR` as `long-run-exact.png`:
/// `cargo test --test gui long_run::screenshot_of_the_exact -- --ignored`.
#[test]
#[ignore = "writes a screenshot for review; run with --ignored"]
fn screenshot_of_the_exact_strapdown_mid_run() {
    let (dir, builder) = shots_at_1280x720();
    let mut scenario = lesson_scenario("vehicle_2_roll_and_pitch.toml");
    scenario.run.duration_h = 72.0;
    let mut h = computing_at(&scenario, builder);
    wait_until(&mut h, 60, "the linear run", |h| {
        h.state().output().is_some()
    });
    h.get_by_label("exact").click();
    h.step();
    wait_until(&mut h, 60, "part of the exact run", |h| {
        h.state().plotted().exact_phi_arcsec.len() > 100
    });
    h.step();
    h.render()
        .unwrap()
        .save(dir.join("long-run-exact.png"))
        .unwrap();
}
