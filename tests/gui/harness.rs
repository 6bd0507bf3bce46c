//! Opening the app in a test window (egui_kittest): the one way the GUI tests and the soak test
//! build it, so that each says only what it does differently (the window, the startup, a
//! renderer).

use eframe::egui::Vec2;
use egui_kittest::{Harness, HarnessBuilder};
use rins_explorer::gui::{RinsApp, Startup};
use rins_explorer::scenario::Scenario;

/// The usual test window, points.
pub const WINDOW: Vec2 = Vec2::new(1600.0, 1000.0);

/// The app that `builder` builds from `startup`, paused (the test moves the time itself); no
/// frame has run yet.
pub fn paused(builder: HarnessBuilder<RinsApp>, startup: Startup) -> Harness<'static, RinsApp> {
    let mut h = builder.build_eframe(move |cc| RinsApp::new(cc, startup));
    h.state_mut().set_playing(false);
    h
}

/// `h` set to compute every run in the frame of its change (its result is there when the
/// frame is), after its first frames.
fn synchronous(mut h: Harness<'static, RinsApp>) -> Harness<'static, RinsApp> {
    h.state_mut().set_synchronous(true);
    h.run();
    h
}

/// The app opened with `startup` in a `size` window, paused and [`synchronous`].
pub fn open_with(startup: Startup, size: Vec2) -> Harness<'static, RinsApp> {
    synchronous(paused(Harness::builder().with_size(size), startup))
}

/// The app opened on `scenario` in a `size` window, paused and [`synchronous`].
pub fn open_at(scenario: Scenario, size: Vec2) -> Harness<'static, RinsApp> {
    open_with(
        Startup {
            scenario: Some(scenario),
            ..Default::default()
        },
        size,
    )
}

/// The app opened on `scenario` in the usual [`WINDOW`], paused and [`synchronous`].
pub fn open(scenario: Scenario) -> Harness<'static, RinsApp> {
    open_at(scenario, WINDOW)
}

/// The app drawn with wgpu at one pixel per point, opened with `startup` in a `size` window at
/// time `t_s` (set before the first frame), paused and [`synchronous`].
pub fn rendered(startup: Startup, size: Vec2, t_s: f64) -> Harness<'static, RinsApp> {
    let builder = Harness::builder()
        .with_size(size)
        .with_pixels_per_point(1.0)
        .wgpu();
    let mut h = paused(builder, startup);
    h.state_mut().set_time_s(t_s);
    synchronous(h)
}

/// The scenario of `file` in `assets/scenarios` (a lesson's).
pub fn lesson_scenario(file: &str) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios")
        .join(file);
    Scenario::from_file(&path).expect("lesson scenario parses")
}

/// Opens `bytes` as the file `name`, as a user would, and checks that the app takes it.
pub fn accept_file(h: &mut Harness<'static, RinsApp>, name: &str, bytes: &[u8]) {
    let ctx = h.ctx.clone();
    assert!(
        h.state_mut().open_scenario_bytes(&ctx, name, bytes),
        "{name} is refused"
    );
}

/// Opens `scenario`, written out, as the file `name` (see [`accept_file`]).
pub fn accept_scenario(h: &mut Harness<'static, RinsApp>, name: &str, scenario: &Scenario) {
    accept_file(h, name, scenario.to_toml_string().as_bytes());
}

/// Steps `h` until `done` holds, at most 2000 frames (`what` names what never came).
pub fn step_until(
    h: &mut Harness<'static, RinsApp>,
    what: &str,
    done: impl Fn(&Harness<'static, RinsApp>) -> bool,
) {
    for _ in 0..2000 {
        h.step();
        if done(h) {
            return;
        }
    }
    panic!("{what} did not come in 2000 frames");
}

/// Opens the Design a scheme tab of `h` with a search capped at `max_evaluations`, its jobs
/// stepped `budget_ms` a frame, and steps one frame.
pub fn open_designer(h: &mut Harness<'static, RinsApp>, max_evaluations: usize, budget_ms: f64) {
    let design = h.state_mut().design_mut();
    design.set_tab(rins_explorer::gui::design::DesignTab::Designer);
    design.set_step_limit(rins_explorer::design::job::StepLimit {
        max_runs: usize::MAX,
        budget_ms,
    });
    design.designer_mut().settings_mut().max_evaluations = max_evaluations;
    h.step();
}

/// Opens the tab `tab` ("Scenario" or "Lessons") of the one side panel of the medium layout
/// (a window of 760 to 1360 points): a start shows the lessons (issue 16), so a test of the
/// scenario's controls there opens them first.
pub fn open_side_tab(h: &mut Harness<'static, RinsApp>, tab: &str) {
    use egui_kittest::kittest::Queryable;
    assert_eq!(
        h.state().layout().mode,
        rins_explorer::gui::LayoutMode::Medium,
        "only the medium layout has side tabs"
    );
    h.get_by_label(tab).click();
    h.run();
    h.run();
}

/// The folder the screenshot writers (the `--ignored` tests) write to, made: `$RINS_SHOTS_DIR`,
/// default `target/shots`.
pub fn shots_dir() -> std::path::PathBuf {
    let dir = std::env::var("RINS_SHOTS_DIR").map_or_else(
        |_| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/shots"),
        std::path::PathBuf::from,
    );
    std::fs::create_dir_all(&dir).expect("the screenshots' folder");
    dir
}
