//! The vehicle group of the scenario controls (issue 17), driven as a user would: its sways and
//! heading isolation become the app's scenario and its run, a value out of range is refused
//! naming what was typed, and a course change that overlaps another is refused under its row.

use crate::harness::open;
use eframe::egui::Key;
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use rins_explorer::engine::simulation::simulate;
use rins_explorer::gui::model::NAV_SAMPLES;
use rins_explorer::gui::RinsApp;
use rins_explorer::scenario::limits::SWAY_AMPLITUDE_DEG;
use rins_explorer::scenario::{Scenario, TurnSpec};

/// The group's header while the vehicle does not move.
const HEADER: &str = "Vehicle  C_v^n = Rz(ψ)·Rx(θ)·Ry(γ)";
/// The group's header while it moves.
const HEADER_MOVING: &str = "Vehicle  C_v^n = Rz(ψ)·Rx(θ)·Ry(γ)  (moving)";

/// Mounting errors on a turning IMU over a short run (a moving vehicle walks every sway piece).
fn short_run() -> Scenario {
    let mut s = Scenario::default();
    s.gyro_mounting_arcsec.xz = 20.0;
    s.gyro_mounting_arcsec.yz = -10.0;
    s.run.duration_h = 2.0;
    s
}

/// Clicks the widget labelled `label`, scrolled into the panel's view first (a click is the
/// pointer's, where the widget is drawn).
fn click(h: &mut Harness<'static, RinsApp>, label: &str) {
    h.get_by_label(label).scroll_to_me();
    h.run();
    h.get_by_label(label).click();
    h.run();
}

/// Opens the vehicle group by its header.
fn open_group(h: &mut Harness<'static, RinsApp>) {
    click(h, HEADER);
}

/// Types `text` into the field labelled `label` and presses Enter.
fn type_and_enter(h: &mut Harness<'static, RinsApp>, label: &str, text: &str) {
    click(h, label);
    h.get_by_label(label).type_text(text);
    h.run();
    h.key_press(Key::Enter);
    h.run();
    h.run();
}

/// Sets the field labelled `label` to `v`, as a drag or an assistive "set value" does.
fn set(h: &mut Harness<'static, RinsApp>, label: &str, v: f64) {
    h.get_by_label(label).set_value_accesskit(v);
    h.run();
}

#[test]
fn a_roll_amplitude_moves_the_vehicle_its_run_and_says_so_in_the_header() {
    let mut h = open(short_run());
    // A vehicle at rest, heading North: the group is closed.
    assert!(h.query_by_label("A_roll").is_none());
    let at_rest = h.state().output().expect("a run").final_sample;
    open_group(&mut h);

    set(&mut h, "A_roll", 5.0);
    assert_eq!(h.state().scenario().vehicle.roll_amplitude_deg, 5.0);
    h.get_by_label(HEADER_MOVING);
    assert!(h.query_by_label(HEADER).is_none());

    // The app ran the rolling vehicle: its result is the engine's for the new scenario.
    let input = h.state().scenario().to_input().expect("valid");
    let expected = simulate(&input, NAV_SAMPLES).final_sample;
    let shown = h.state().output().expect("a run").final_sample;
    assert_eq!(shown.position_error_m, expected.position_error_m);
    assert_eq!(shown.state.phi_n, expected.state.phi_n);
    assert_ne!(
        shown.state.phi_n, at_rest.state.phi_n,
        "the roll changed nothing"
    );
}

#[test]
fn fifty_degrees_of_roll_is_refused_naming_50_and_the_value_stays() {
    let mut s = short_run();
    s.vehicle.roll_amplitude_deg = 2.0;
    // A moving vehicle opens its group.
    let mut h = open(s.clone());
    h.get_by_label(HEADER_MOVING);

    type_and_enter(&mut h, "A_roll", "50");
    assert_eq!(h.state().scenario(), &s);
    let message = h
        .state()
        .field_error("vehicle.roll_amplitude_deg")
        .expect("a refusal")
        .to_owned();
    assert_eq!(
        message,
        format!(
            "`50` is out of range: A_roll must be between {}° and {}°",
            SWAY_AMPLITUDE_DEG.min, SWAY_AMPLITUDE_DEG.max
        )
    );
    h.get_by_label(&message);
    assert_eq!(h.state().scenario().vehicle.roll_amplitude_deg, 2.0);
}

#[test]
fn a_second_course_change_moved_onto_the_first_is_refused_under_row_2() {
    let mut h = open(short_run());
    open_group(&mut h);
    for _ in 0..2 {
        click(&mut h, "+ course change");
    }
    // The first at 1 h; the next at the first whole hour an hour after the first ends.
    let added = TurnSpec {
        start_h: 1.0,
        angle_deg: 90.0,
        rate_deg_s: 3.0,
    };
    let turns = &h.state().scenario().vehicle.turns;
    assert_eq!(
        turns,
        &[
            added,
            TurnSpec {
                start_h: 3.0,
                ..added
            }
        ]
    );
    h.get_by_label(HEADER_MOVING);
    let before = h.state().scenario().clone();

    // Row 2 starting at 1 h overlaps row 1 (1 h to 1 h 30 s).
    set(&mut h, "course change 2 start", 1.0);
    assert_eq!(h.state().scenario(), &before);
    assert!(h.state().field_error("vehicle.turns[1].start_h").is_some());
    let message = h.get_by_label_contains("course change 2, start_h: `1` is refused");
    let text = message.accesskit_node().value().unwrap_or_default();
    assert!(
        text.contains("before course change 1 ends") && !text.contains("turns["),
        "{text}"
    );
    // Under row 2, the last row: below its fields, above the add button.
    let row2 = h.get_by_label("course change 2 start").rect();
    let add = h.get_by_label("+ course change").rect();
    let shown = message.rect();
    assert!(
        shown.top() >= row2.bottom() - 1.0 && shown.bottom() <= add.top() + 1.0,
        "row 2 {row2:?}, message {shown:?}, add {add:?}"
    );

    // A rate of 0 in row 1 is refused under row 1, above row 2.
    set(&mut h, "course change 1 rate", 0.0);
    assert_eq!(h.state().scenario(), &before);
    let shown = h
        .get_by_label_contains("course change 1, rate_deg_s: `0` is refused")
        .rect();
    let row1 = h.get_by_label("course change 1 rate").rect();
    let row2 = h.get_by_label("course change 2 start").rect();
    assert!(
        shown.top() >= row1.bottom() - 1.0 && shown.bottom() <= row2.top() + 1.0,
        "row 1 {row1:?}, message {shown:?}, row 2 {row2:?}"
    );
}

#[test]
fn isolate_heading_toggles_the_scenarios_heading_isolation() {
    let mut h = open(short_run());
    open_group(&mut h);
    assert!(!h.state().scenario().vehicle.isolate_heading);
    click(&mut h, "isolate heading");
    assert!(h.state().scenario().vehicle.isolate_heading);
    click(&mut h, "isolate heading");
    assert!(!h.state().scenario().vehicle.isolate_heading);
}
