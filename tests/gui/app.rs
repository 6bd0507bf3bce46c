//! The app, driven through its controls as a user would (egui_kittest, no GPU): the plots must
//! show what the engine computes, and bad input must be refused visibly.

use crate::harness::{
    accept_file, lesson_scenario, open, open_at, open_side_tab, open_with, WINDOW,
};
use eframe::egui::Key;
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use rins_explorer::engine::mounting::ARCSEC_PER_RAD;
use rins_explorer::engine::simulation::simulate;
use rins_explorer::gui::model::NAV_SAMPLES;
use rins_explorer::gui::{RinsApp, Startup};
use rins_explorer::scenario::Scenario;

/// The plotted series agree with a direct engine run of the app's scenario.
fn assert_plots_match_engine(app: &RinsApp) {
    let input = app
        .scenario()
        .to_input()
        .expect("the app's scenario is valid");
    let out = simulate(&input, NAV_SAMPLES);
    let p = app.plotted();
    assert_eq!(p.period_s, out.period_s);
    let first = out.periods.get(0).expect("a whole period") * ARCSEC_PER_RAD;
    let bar = p.period_accumulation_arcsec[0];
    for c in 0..3 {
        assert!(
            (bar[c + 1] - first[c]).abs() <= 1e-12 * (1.0 + first[c].abs()),
            "period 1, {c}"
        );
    }
    let last_phi = p.phi_arcsec.last().expect("phi series");
    let f = out.final_sample.state.phi_n * ARCSEC_PER_RAD;
    for c in 0..3 {
        assert!((last_phi[c + 1] - f[c]).abs() <= 1e-9 * (1.0 + f[c].abs()));
    }
    let last_pos = p.position_error_m.last().expect("position series");
    assert!((last_pos[1] - out.final_sample.position_error_m).abs() <= 1e-9 * (1.0 + last_pos[1]));
    let eps = input.eps_n_series(0.0, out.period_s * 3.0, 2);
    let deg_h = 180.0 / std::f64::consts::PI * 3600.0;
    assert!((p.eps_n_deg_h[0][3] - eps[0].1.z * deg_h).abs() < 1e-9);
}

#[test]
fn changing_a_mounting_angle_changes_the_plots_as_the_engine_says() {
    let mut h = open(lesson_scenario("sec3_2_aligned_axis.toml"));
    assert_plots_match_engine(h.state());
    let before = h.state().plotted().period_accumulation_arcsec[0];

    h.get_by_label("eta_xz").set_value_accesskit(40.0);
    h.run();
    assert_eq!(h.state().scenario().gyro_mounting_arcsec.xz, 40.0);
    assert_plots_match_engine(h.state());
    let after = h.state().plotted().period_accumulation_arcsec[0];
    // Eq. (20): the East term follows eta_xz + eta_yz, from 20" to 50".
    assert!(
        (after[1] / before[1] - 2.5).abs() < 1e-3,
        "{before:?} -> {after:?}"
    );
}

#[test]
fn changing_rate_latitude_and_heading_recomputes() {
    let mut h = open(lesson_scenario("sec3_1_one_direction.toml"));
    h.get_by_label("omega").set_value_accesskit(-12.0);
    h.run();
    assert_eq!(h.state().scenario().scheme.rate_deg_s, -12.0);
    assert_plots_match_engine(h.state());
    // Eq. (17): the U term flips with sign(w).
    assert!(h.state().plotted().period_accumulation_arcsec[0][3] < 0.0);

    h.get_by_label("L").set_value_accesskit(60.0);
    h.run();
    assert_eq!(h.state().scenario().latitude_deg, 60.0);
    assert_plots_match_engine(h.state());

    h.get_by_label("theta0").set_value_accesskit(45.0);
    h.run();
    assert_eq!(h.state().scenario().imu.heading_deg, 45.0);
    assert_plots_match_engine(h.state());
}

/// The message that refuses the last edit of `key`, the scenario still `before`.
fn refusal(h: &Harness<'static, RinsApp>, before: &Scenario, key: &str) -> String {
    assert_eq!(h.state().scenario(), before);
    h.state()
        .field_error(key)
        .unwrap_or_else(|| panic!("a message for {key}"))
        .to_owned()
}

#[test]
fn bad_values_are_refused_with_a_visible_message() {
    let mut h = open(Scenario::default());
    let before = h.state().scenario().clone();

    h.get_by_label("L").set_value_accesskit(f64::NAN);
    h.run();
    let msg = refusal(&h, &before, "latitude_deg");
    assert!(msg.ends_with("is not a finite number"), "{msg}");
    h.get_by_label_contains("is not a finite number");

    h.get_by_label("L").set_value_accesskit(95.0);
    h.run();
    let msg = refusal(&h, &before, "latitude_deg");
    assert_eq!(
        msg, "`95` is out of range: L must be within ±89.9°",
        "words, not `..=`"
    );

    h.get_by_label("eta_zy").set_value_accesskit(5000.0);
    h.run();
    refusal(&h, &before, "gyro_mounting_arcsec.zy");
    h.get_by_label_contains("`5000` is out of range: eta_zy must be within ±3600 arcsec");

    h.get_by_label("omega").set_value_accesskit(0.0);
    h.run();
    assert!(refusal(&h, &before, "scheme.rate_deg_s").contains("nonzero"));

    // A good value clears the message.
    h.get_by_label("L").set_value_accesskit(45.0);
    h.run();
    assert_eq!(h.state().scenario().latitude_deg, 45.0);
    assert!(h.state().field_error("latitude_deg").is_none());
}

/// Clicks the field labelled `label` and types `text` one key at a time, checking after each
/// keystroke that nothing was applied yet; does not commit.
fn type_keys(h: &mut Harness<'static, RinsApp>, label: &str, text: &str) {
    h.get_by_label(label).click();
    h.run();
    let before = h.state().scenario().clone();
    for c in text.chars() {
        h.get_by_label(label).type_text(&c.to_string());
        h.run();
        assert_eq!(
            h.state().scenario(),
            &before,
            "a keystroke of {text:?} was applied before the commit"
        );
    }
}

/// Types `text` into the field labelled `label` and presses Enter.
fn type_and_enter(h: &mut Harness<'static, RinsApp>, label: &str, text: &str) {
    type_keys(h, label, text);
    h.key_press(Key::Enter);
    h.run();
    h.run();
}

#[test]
fn a_typed_value_applies_on_enter_and_a_refused_one_keeps_the_old_value() {
    let mut h = open(lesson_scenario("sec3_2_aligned_axis.toml"));
    let before = h.state().scenario().clone();
    let width = h.state().layout().controls_width;
    assert!(width > 200.0, "{width}");

    // Issue 10.1: 3700 is out of range; the "370" typed on the way there must not stick.
    type_and_enter(&mut h, "eta_xy", "3700");
    let msg = refusal(&h, &before, "gyro_mounting_arcsec.xy");
    assert_eq!(
        msg,
        "`3700` is out of range: eta_xy must be within ±3600 arcsec"
    );
    h.get_by_label_contains("`3700` is out of range");
    // Issue 10.3: the message wraps inside the panel, the panel keeps its width.
    assert_eq!(h.state().layout().controls_width, width);

    type_and_enter(&mut h, "L", "95");
    assert_eq!(h.state().scenario(), &before);
    type_and_enter(&mut h, "run length", "100000");
    assert!(refusal(&h, &before, "run.duration_h").starts_with(
        "`100000` is out of range: run length must be more than 0 h and at most 720 h"
    ));
    type_and_enter(&mut h, "eta_yx", "1e9");
    assert!(refusal(&h, &before, "gyro_mounting_arcsec.yx").starts_with("`1e9` is out of range"));
    assert_eq!(h.state().layout().controls_width, width);

    // A good value applies on Enter and clears the field's message.
    type_and_enter(&mut h, "eta_xy", "25");
    assert_eq!(h.state().scenario().gyro_mounting_arcsec.xy, 25.0);
    assert!(h.state().field_error("gyro_mounting_arcsec.xy").is_none());
    assert_plots_match_engine(h.state());
}

#[test]
fn text_that_is_not_a_number_is_named_in_the_message() {
    let mut h = open(Scenario::default());
    let before = h.state().scenario().clone();
    let width = h.state().layout().controls_width;

    // Issue 10.2: `abc` used to revert silently, `nan` to say "inf".
    type_and_enter(&mut h, "eta_xz", "abc");
    let msg = refusal(&h, &before, "gyro_mounting_arcsec.xz");
    assert!(msg.starts_with("`abc` is not a number"), "{msg}");
    h.get_by_label_contains("`abc` is not a number");

    type_and_enter(&mut h, "L", "nan");
    let msg = refusal(&h, &before, "latitude_deg");
    assert_eq!(msg, "`nan` is not a finite number");

    // A long refusal wraps: the panel keeps its width.
    type_and_enter(
        &mut h,
        "theta",
        "this is not a number at all, and it is long enough to widen any panel",
    );
    assert!(h.state().field_error("imu.tilt_deg").is_some());
    assert_eq!(h.state().layout().controls_width, width);
}

#[test]
fn a_typed_value_applies_when_the_field_loses_focus() {
    let mut h = open(Scenario::default());
    type_keys(&mut h, "L", "12.5");
    assert_eq!(
        h.state().scenario().latitude_deg,
        Scenario::default().latitude_deg
    );
    // Clicking elsewhere commits.
    h.get_by_label("eta_xy").click();
    h.run();
    h.run();
    assert_eq!(h.state().scenario().latitude_deg, 12.5);
}

#[test]
fn custom_step_errors_name_the_row_the_user_sees_and_the_last_step_stays() {
    let mut s = Scenario::default();
    s.scheme.preset = rins_explorer::scenario::SchemePreset::Custom;
    s.scheme.steps = (0..17)
        .map(|_| rins_explorer::scenario::StepSpec::Dwell { dwell_s: 10.0 })
        .collect();
    let mut h = open(s.clone());
    // The 17th row's dwell, the last of the drag values labelled "s" in the steps list.
    let nodes: Vec<_> = h.query_all_by_value("10 s").collect();
    assert_eq!(nodes.len(), 17);
    nodes[16].set_value_accesskit(-5.0);
    h.run();
    let msg = refusal(&h, &s, "scheme.steps[16].dwell_s");
    assert!(msg.contains("-5"), "{msg}");
    let shown = h.get_by_label_contains("step 17, dwell_s:");
    assert!(!shown
        .accesskit_node()
        .label()
        .unwrap_or_default()
        .contains("steps[16]"));

    // A refusal in row 3 shows under row 3, above row 4 (not under the last row).
    let nodes: Vec<_> = h.query_all_by_value("10 s").collect();
    let (row3, row4) = (nodes[2].rect(), nodes[3].rect());
    nodes[2].set_value_accesskit(0.0);
    h.run();
    let message = h.get_by_label_contains("step 3, dwell_s:").rect();
    assert!(
        message.top() >= row3.bottom() - 1.0 && message.bottom() <= row4.bottom() + 30.0,
        "row 3 {row3:?}, message {message:?}, row 4 before {row4:?}"
    );
    let row4_now = h.query_all_by_value("10 s").nth(3).expect("row 4").rect();
    assert!(
        message.bottom() <= row4_now.top() + 1.0,
        "{message:?} {row4_now:?}"
    );

    // One step left: its remove button is disabled and says why.
    let mut one = Scenario::default();
    one.scheme.preset = rins_explorer::scenario::SchemePreset::Custom;
    one.scheme.steps = vec![rins_explorer::scenario::StepSpec::Dwell { dwell_s: 10.0 }];
    let mut h = open(one.clone());
    let remove = h.get_by_label("x");
    assert!(remove.accesskit_node().is_disabled());
    remove.hover();
    h.run();
    h.get_by_label_contains("needs at least one step");
    assert_eq!(h.state().scenario(), &one);
}

#[test]
fn a_broken_scenario_file_is_refused_and_the_current_one_kept() {
    let mut h = open(lesson_scenario("sec3_1_one_direction.toml"));
    let before = h.state().scenario().clone();
    let ctx = h.ctx.clone();
    let accepted = h.state_mut().open_scenario_bytes(
        &ctx,
        "broken.toml",
        b"latitude_deg = 30.0\nlatitude = 1\n",
    );
    h.run();
    assert!(!accepted);
    assert_eq!(h.state().scenario(), &before);
    let notice = h.state().notice().expect("a notice").to_owned();
    assert!(notice.contains("broken.toml:2"), "{notice}");
    h.get_by_label_contains("broken.toml:2");

    let accepted = h
        .state_mut()
        .open_scenario_bytes(&ctx, "ok.toml", b"latitude_deg = 10.0\n");
    h.run();
    assert!(accepted);
    assert_eq!(h.state().scenario().latitude_deg, 10.0);
    assert_plots_match_engine(h.state());
}

/// A notice is an error because it was made as one, whatever its words say.
#[test]
fn a_notice_is_an_error_by_its_kind_not_its_words() {
    use rins_explorer::gui::notice::NoticeKind;
    let mut h = open(lesson_scenario("sec3_1_one_direction.toml"));
    assert_eq!(h.state().notice_kind(), None);
    let ctx = h.ctx.clone();
    assert!(!h
        .state_mut()
        .open_scenario_bytes(&ctx, "broken.toml", b"latitude = 1\n"));
    h.run();
    assert_eq!(h.state().notice_kind(), Some(NoticeKind::Error));
    assert!(h
        .state_mut()
        .open_scenario_bytes(&ctx, "cannot.toml", b"latitude_deg = 10.0\n"));
    h.run();
    assert_eq!(h.state().notice(), Some("opened cannot.toml"));
    assert_eq!(h.state().notice_kind(), Some(NoticeKind::Info));
}

#[test]
fn without_a_gpu_the_3d_view_says_so_instead_of_panicking() {
    let h = open(Scenario::default());
    assert!(!h.state().has_3d_view());
    h.get_by_label_contains("needs a GPU");
}

#[test]
fn the_time_scrubber_moves_the_eps_window_and_cursor() {
    let mut h = open(lesson_scenario("sec3_1_one_direction.toml"));
    assert_eq!(h.state().plotted().eps_n_deg_h[0][0], 0.0);
    h.state_mut().set_time_s(3600.0);
    h.run();
    assert_eq!(h.state().time_s(), 3600.0);
    let start = h.state().plotted().eps_n_deg_h[0][0];
    let end = h.state().plotted().eps_n_deg_h.last().expect("points")[0];
    assert!(start <= 3600.0 && 3600.0 <= end, "{start}..{end}");
}

#[test]
fn whole_cycles_samples_the_hours_plots_where_the_imu_is_back_at_its_start() {
    // Continuous 6 deg/s: the IMU is back every 60 s, well within an eighth of Schuler.
    let mut h = open(lesson_scenario("sec3_1_one_direction.toml"));
    let period_s = h.state().plotted().period_s;
    let spread = h.state().plotted().phi_arcsec.clone();
    h.get_by_label("whole cycles").click();
    h.run();
    let strobe = h.state().plotted().phi_arcsec.clone();
    assert_ne!(spread, strobe);
    let inner = &strobe[1..strobe.len() - 1];
    assert!(inner.len() > 100, "{} samples", inner.len());
    for p in inner {
        let k = p[0] * 3600.0 / period_s;
        assert!(
            (k - k.round()).abs() < 1e-6,
            "t = {} h is not a whole period",
            p[0]
        );
    }
    // The end of the run is the same either way.
    let (a, b) = (spread.last().unwrap(), strobe.last().unwrap());
    for c in 1..4 {
        assert!((a[c] - b[c]).abs() <= 1e-9 * (1.0 + a[c].abs()));
    }

    // Dual-axis-16 takes 1280 s to come back, too long: the box is off limits, the series even.
    let mut h = open(lesson_scenario("sec3_3_skew_dual_axis.toml"));
    let before = h.state().plotted().phi_arcsec.clone();
    h.get_by_label("whole cycles").click();
    h.run();
    assert_eq!(before, h.state().plotted().phi_arcsec);
}

#[test]
fn a_link_with_a_lesson_opens_the_lesson_and_an_edit_keeps_its_text_marked_modified() {
    use rins_explorer::gui::lessons::LESSONS;
    let lesson = LESSONS
        .iter()
        .find(|l| l.id() == "sec3_3_skew_dual_axis")
        .expect("the skew lesson");
    let own = lesson.scenario().expect("lesson parses");
    // Issue 10.7: the link's scenario and its lesson id.
    let mut h = open_with(
        Startup {
            scenario: Some(own.clone()),
            lesson: Some(lesson.id().to_owned()),
            ..Default::default()
        },
        WINDOW,
    );
    assert_eq!(h.state().lesson_id(), Some(lesson.id()));
    assert!(!h.state().lesson_modified());
    h.get_by_label_contains(&lesson.text()[..40]);
    assert!(h.query_by_label("back to the lesson's values").is_none());

    // Issue 10.8: an edit keeps the text, marked modified, with the way back.
    h.get_by_label("L").set_value_accesskit(45.0);
    h.run();
    assert_eq!(h.state().scenario().latitude_deg, 45.0);
    assert_eq!(h.state().lesson_id(), Some(lesson.id()));
    assert!(h.state().lesson_modified());
    h.get_by_label_contains(&lesson.text()[..40]);
    h.get_by_label("modified");
    h.get_by_label("back to the lesson's values").click();
    h.run();
    assert_eq!(h.state().scenario(), &own);
    assert!(!h.state().lesson_modified());
    assert_plots_match_engine(h.state());
}

#[test]
fn a_link_with_an_unknown_lesson_opens_its_scenario_with_a_notice() {
    let s = Scenario {
        latitude_deg: 12.0,
        ..Default::default()
    };
    let h = open_with(
        Startup {
            scenario: Some(s.clone()),
            lesson: Some("no-such-lesson".into()),
            ..Default::default()
        },
        WINDOW,
    );
    assert_eq!(h.state().scenario(), &s);
    assert_eq!(h.state().lesson_id(), None);
    assert!(h.state().notice().unwrap_or("").contains("no-such-lesson"));
}

#[test]
fn a_lesson_file_opens_its_lesson() {
    let mut h = open(Scenario::default());
    assert_eq!(h.state().lesson_id(), None);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios/sec4_four_position.toml");
    let bytes = std::fs::read(path).expect("lesson file");
    accept_file(&mut h, "sec4_four_position.toml", &bytes);
    h.run();
    assert_eq!(h.state().lesson_id(), Some("sec4_four_position"));
    assert!(!h.state().lesson_modified());
}

#[test]
fn reset_view_resets_the_playback_speed() {
    let mut h = open(Scenario::default());
    h.get_by_label("speed").click();
    h.run();
    h.get_by_label("1000×").click();
    h.run();
    assert_eq!(h.state().speed(), 1000.0);
    h.get_by_label("Reset view").click();
    h.run();
    assert_eq!(h.state().speed(), 100.0);
}

/// Whether `label`'s widget lies inside the window `size`.
fn on_screen(h: &Harness<'static, RinsApp>, label: &str, size: eframe::egui::Vec2) -> bool {
    let window = eframe::egui::Rect::from_min_size(eframe::egui::Pos2::ZERO, size);
    let nodes: Vec<_> = h.get_all_by_label(label).collect();
    nodes
        .iter()
        .all(|n| window.expand(0.5).contains_rect(n.rect()))
}

#[test]
fn at_1024x700_every_control_and_plot_is_on_screen() {
    use rins_explorer::gui::lessons::LESSONS;
    use rins_explorer::gui::LayoutMode;
    // Issue 10.5: the lessons panel covered the period and position plots, Reset view, the
    // time field and "whole cycles".
    let size = eframe::egui::vec2(1024.0, 700.0);
    let mut h = open_at(lesson_scenario("sec3_1_one_direction.toml"), size);
    assert_eq!(h.state().layout().mode, LayoutMode::Medium);
    open_side_tab(&mut h, "Scenario");
    let layout = h.state().layout();
    for label in [
        "Play",
        "Restart",
        "speed",
        "time t",
        "whole cycles",
        "Reset view",
        "exaggeration k",
        "Scenario",
        "Lessons",
        "eta_xy",
    ] {
        assert!(on_screen(&h, label, size), "{label} is off screen");
    }
    // The plots lie right of the side panel and inside the window.
    let plots = layout.plots;
    assert!(plots.left() >= layout.controls_width - 1.0, "{plots:?}");
    assert!(
        plots.right() <= size.x + 0.5 && plots.bottom() <= size.y + 0.5,
        "{plots:?}"
    );
    assert!(plots.width() > 500.0 && plots.height() > 200.0, "{plots:?}");
    // The time slider takes the free width of the time bar (issue 10.6: 77 px on 1600).
    assert!(h.state().layout().time_slider_width > 300.0);

    // The lessons and the readout are one click away, beside the same view and plots.
    open_side_tab(&mut h, "Lessons");
    assert!(on_screen(&h, LESSONS[1].title, size));
    assert!(on_screen(&h, "Readout", size));
    assert!(on_screen(&h, "Reset view", size));
    let width = h.state().layout().lessons_width;
    for lesson in &LESSONS {
        h.get_by_label(lesson.title).click();
        h.run();
        h.run();
        assert_eq!(h.state().layout().lessons_width, width, "{}", lesson.title);
    }
}

/// Issue 16: a teacher projects at 1280x720, where the one side panel's first start showed
/// the Scenario tab and hid the lesson's text.
#[test]
fn a_first_start_at_1280x720_shows_the_lessons_text() {
    use rins_explorer::gui::lessons::LESSONS;
    use rins_explorer::gui::LayoutMode;
    let size = eframe::egui::vec2(1280.0, 720.0);
    let h = open_with(Startup::default(), size);
    assert_eq!(h.state().layout().mode, LayoutMode::Medium);
    let lesson = &LESSONS[0];
    assert_eq!(h.state().lesson_id(), Some(lesson.id()));
    // The whole text on screen, above the time bar.
    let text = h.get_by_label(&lesson.text()).rect();
    let time_bar = h.get_by_label("Play").rect().top();
    assert!(
        text.top() >= 0.0 && text.bottom() <= time_bar && text.height() > 40.0,
        "the lesson's text is at {text:?}, the time bar at {time_bar}"
    );
    // The scenario's controls wait behind their tab.
    assert!(h.query_by_label("eta_xy").is_none(), "the controls show");
}

#[test]
fn the_side_panels_keep_their_width_when_a_lesson_changes() {
    use rins_explorer::gui::lessons::LESSONS;
    let mut h = open(lesson_scenario("sec3_1_one_direction.toml"));
    let before = h.state().layout();
    assert!(h.state().layout().time_slider_width > 700.0, "{:?}", before);
    for lesson in &LESSONS {
        h.get_by_label(lesson.title).click();
        h.run();
        h.run();
        let now = h.state().layout();
        // Within rounding (a scroll bar coming or going); the defect was 120 px.
        assert!(
            (now.controls_width - before.controls_width).abs() <= 2.0,
            "{}: {} -> {}",
            lesson.title,
            before.controls_width,
            now.controls_width
        );
        assert_eq!(now.lessons_width, before.lessons_width, "{}", lesson.title);
    }
}

#[test]
fn a_phone_gets_one_column_with_the_view_and_plots_below() {
    use rins_explorer::gui::LayoutMode;
    let size = eframe::egui::vec2(390.0, 844.0);
    let mut h = open_at(lesson_scenario("sec3_1_one_direction.toml"), size);
    assert_eq!(h.state().layout().mode, LayoutMode::Narrow);
    for label in ["Play", "time t", "Scenario", "Lessons and readout"] {
        assert!(on_screen(&h, label, size), "{label} is off screen");
    }
    // The 3D view and the plots are in the column, as wide as the window.
    let plots = h.state().layout().plots;
    assert!(
        plots.width() <= size.x && plots.width() > 300.0,
        "{plots:?}"
    );
    h.get_by_label("Reset view").scroll_to_me();
    h.run();
    assert!(on_screen(&h, "Reset view", size));
    // The scenario opens in the same column.
    h.get_by_label("Scenario").click();
    h.run();
    h.get_by_label("eta_xy").scroll_to_me();
    h.run();
    assert!(on_screen(&h, "eta_xy", size));
}

/// Drags from `from` 100 points to the left in five moves, and lets the app settle.
fn drag_left(h: &mut Harness<'static, RinsApp>, from: eframe::egui::Pos2) {
    h.drag_at(from);
    h.run();
    for i in 1..=5 {
        h.hover_at(from + eframe::egui::vec2(-20.0 * i as f32, 0.0));
        h.run();
    }
    h.drop_at(from + eframe::egui::vec2(-100.0, 0.0));
    h.run();
    h.run();
}

#[test]
fn a_dragged_eps_plot_says_it_is_detached_and_follows_again_on_play() {
    // Issue 10.13: after a drag the eps plot stayed on the old window, blank, on Play.
    let mut h = open(lesson_scenario("sec3_1_one_direction.toml"));
    assert!(!h.state().layout().eps_detached);
    let plots = h.state().layout().plots;
    // The eps plot is the top-left cell: drag across its middle.
    let from = plots.left_top() + eframe::egui::vec2(plots.width() * 0.25, plots.height() * 0.25);
    h.hover_at(from);
    h.run();
    drag_left(&mut h, from);
    assert!(
        h.state().layout().eps_detached,
        "the drag detaches the view"
    );
    h.get_by_label_contains("view detached from the cursor");
    // Paused, the view stays where the user put it; Play brings it back to the cursor.
    h.run();
    assert!(h.state().layout().eps_detached);
    h.get_by_label("Play").click();
    h.run_steps(3);
    assert!(
        !h.state().layout().eps_detached,
        "Play follows the cursor again"
    );

    // The button over the plot does the same without playing.
    h.get_by_label("Pause").click();
    h.run_steps(2);
    h.run();
    drag_left(&mut h, from);
    assert!(h.state().layout().eps_detached);
    h.get_by_label_contains("view detached from the cursor")
        .click();
    h.run();
    h.run();
    assert!(
        !h.state().layout().eps_detached,
        "the button follows the cursor again"
    );
}

#[test]
fn a_static_imu_says_it_has_no_period_and_shows_its_bias() {
    let mut s = lesson_scenario("intro_1_auto_compensation_static.toml");
    s.name = "static".into();
    let mut h = open(s);
    h.run();
    assert!(h.query_by_label("none: static IMU").is_some());
    assert!(h
        .query_by_label("static IMU: no rotation period, nothing accumulates per period")
        .is_some());
    // The bias group is open with its three values.
    assert!(h.query_by_label("b_g_x").is_some());
}

/// Whether `label`'s widget lies in the side panel's scrolled part: below the tabs (a widget
/// scrolled above them is clipped, though its rect is still in the window) and in the window.
fn in_side_panel(h: &Harness<'static, RinsApp>, label: &str, size: eframe::egui::Vec2) -> bool {
    let below = h.get_by_label("Scenario").rect().bottom();
    on_screen(h, label, size) && h.get_all_by_label(label).all(|n| n.rect().top() >= below)
}

#[test]
fn the_lessons_tab_opens_at_the_top_after_the_scenario_was_scrolled() {
    use rins_explorer::gui::lessons::LESSONS;
    // Issue 16.5: the two tabs shared one scroll offset, so the Lessons tab opened as far down
    // as the scenario had been scrolled, lessons A-D above the panel.
    let size = eframe::egui::vec2(1024.0, 700.0);
    let mut h = open_at(lesson_scenario("dual_axis_bad_order.toml"), size);
    open_side_tab(&mut h, "Scenario");
    h.get_by_label("Earth model").scroll_to_me();
    h.run();
    assert!(
        !in_side_panel(&h, "eta_xy", size),
        "the scenario is scrolled down"
    );
    open_side_tab(&mut h, "Lessons");
    for lesson in &LESSONS[..5] {
        let title = lesson.title;
        assert!(in_side_panel(&h, title, size), "{title} is scrolled away");
    }
    // Back on the scenario, it is where the user left it.
    open_side_tab(&mut h, "Scenario");
    assert!(in_side_panel(&h, "Earth model", size));
}
