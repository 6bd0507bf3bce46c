//! The scenario controls' small defects of issue 16: a refusal that no longer holds is cleared,
//! and no row of the side panel widens it or wraps at the panel's default width.

use crate::harness::{open_at, open_side_tab};
use eframe::egui::{vec2, Vec2};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use rins_explorer::engine::scheme::GimbalAxis;
use rins_explorer::gui::{LayoutMode, RinsApp};
use rins_explorer::scenario::{Scenario, SchemePreset, StepSpec, TurnSpec};

/// A 1280 x 720 window: one side panel at its default width, the size where both defects
/// showed.
const MEDIUM: Vec2 = Vec2::new(1280.0, 720.0);

/// The app on `s` in a `size` window of the medium layout, its Scenario tab open.
fn open_controls(s: Scenario, size: Vec2) -> Harness<'static, RinsApp> {
    let mut h = open_at(s, size);
    open_side_tab(&mut h, "Scenario");
    h
}

/// Sets the field labelled `label` to `v`, as a drag or an assistive "set value" does.
fn set(h: &mut Harness<'static, RinsApp>, label: &str, v: f64) {
    h.get_by_label(label).set_value_accesskit(v);
    h.run();
}

#[test]
fn a_refusal_goes_once_the_field_that_caused_it_moves_away() {
    let mut s = Scenario::default();
    s.run.duration_h = 2.0;
    let first = TurnSpec {
        start_h: 1.0,
        angle_deg: 90.0,
        rate_deg_s: 3.0,
    };
    s.vehicle.turns = vec![
        first,
        TurnSpec {
            start_h: 3.0,
            ..first
        },
    ];
    let mut h = open_controls(s, MEDIUM);
    h.get_by_label("course change 2 start").scroll_to_me();
    h.run();

    // Row 2 moved onto row 1 is refused, and says so under row 2.
    set(&mut h, "course change 2 start", 1.0);
    assert_eq!(h.state().scenario().vehicle.turns[1].start_h, 3.0);
    assert!(h.state().field_error("vehicle.turns[1].start_h").is_some());
    h.get_by_label_contains("course change 2, start_h: `1` is refused");

    // Row 1 moves away: nothing the message said is true any more, so it goes.
    set(&mut h, "course change 1 start", 0.0);
    assert_eq!(h.state().scenario().vehicle.turns[0].start_h, 0.0);
    assert_eq!(h.state().field_error("vehicle.turns[1].start_h"), None);
    assert!(h
        .query_by_label_contains("course change 2, start_h:")
        .is_none());
    // A refusal made after it stays until the next accepted edit.
    set(&mut h, "L", 95.0);
    assert!(h.state().field_error("latitude_deg").is_some());
}

#[test]
fn a_turning_scheme_s_direction_row_does_not_widen_the_panel() {
    let mut s = Scenario::default();
    s.scheme.preset = SchemePreset::Static;
    let mut h = open_controls(s, MEDIUM);
    assert_eq!(h.state().layout().mode, LayoutMode::Medium);
    let width = h.state().layout().controls_width;

    h.get_by_label("scheme").click();
    h.run();
    h.get_by_label("continuous").click();
    h.run();
    h.run();
    assert_eq!(h.state().scenario().scheme.preset, SchemePreset::Continuous);
    let reverse = h.get_by_label("reverse").rect();
    assert!(reverse.right() <= width, "{reverse:?} in {width}");
    // It was 11.9 points wider.
    let now = h.state().layout().controls_width;
    assert!((now - width).abs() < 0.5, "{width} -> {now}");
}

#[test]
fn a_custom_step_s_remove_button_stays_on_its_row() {
    let mut s = Scenario::default();
    s.scheme.preset = SchemePreset::Custom;
    s.scheme.steps = vec![
        StepSpec::Dwell { dwell_s: 10.0 },
        StepSpec::Rotate {
            axis: GimbalAxis::Outer,
            angle_deg: 180.0,
            rate_deg_s: 10.0,
            accel_deg_s2: None,
        },
    ];
    let h = open_controls(s, vec2(MEDIUM.x, 900.0));
    let width = h.state().layout().controls_width;
    let angle = h.get_by_value("180 °").rect();
    let removes: Vec<_> = h.get_all_by_label("x").map(|n| n.rect()).collect();
    assert_eq!(removes.len(), 2);
    let remove = removes[1];
    // It used to wrap onto a line of its own, under the row's number.
    assert!(
        remove.center().y > angle.top() && remove.center().y < angle.bottom(),
        "angle {angle:?}, x {remove:?}"
    );
    assert!(
        remove.left() > angle.right(),
        "angle {angle:?}, x {remove:?}"
    );
    assert!(remove.right() <= width, "{remove:?} in {width}");
}
