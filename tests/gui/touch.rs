//! A phone's touch screen (issue 16): a swipe that starts on the 3D view or a plot scrolls the
//! column, a flick keeps it going, a tap engages a view, a double tap resets it. The events are
//! those eframe's web runner sends for a finger: a `Touch` beside the pointer event it
//! stands for.

use crate::harness::{paused, step_until};
use eframe::egui::{self, Pos2, Vec2};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use rins_explorer::gui::design::{matrix_view::term_label, DesignTab};
use rins_explorer::gui::{LayoutMode, RinsApp, Startup};
use rins_explorer::scenario::{ErrorTerm, Scenario};

/// A phone's window, points.
const PHONE: Vec2 = Vec2::new(390.0, 844.0);
/// A phone's frame, s (30 frames a second; egui's double click is two clicks within 0.3 s).
const FRAME_S: f32 = 1.0 / 30.0;

/// The app on a phone, the default scenario, no lesson open, told that the window has a touch
/// screen (as the app tells egui in a browser on a phone, before the first touch).
fn phone() -> Harness<'static, RinsApp> {
    phone_at(FRAME_S)
}

/// [`phone`] at `frame_s` seconds a frame.
fn phone_at(frame_s: f32) -> Harness<'static, RinsApp> {
    phone_with(Scenario::default(), frame_s)
}

/// [`phone_at`] with `scenario`.
fn phone_with(scenario: Scenario, frame_s: f32) -> Harness<'static, RinsApp> {
    let builder = Harness::builder().with_size(PHONE).with_step_dt(frame_s);
    let startup = Startup {
        scenario: Some(scenario),
        ..Startup::default()
    };
    let mut h = paused(builder, startup);
    h.state_mut().set_synchronous(true);
    h.run();
    assert_eq!(h.state().layout().mode, LayoutMode::Narrow);
    h.input_mut().events.push(egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(99),
        phase: egui::TouchPhase::Cancel,
        pos: Pos2::ZERO,
        force: None,
    });
    h.step();
    h.step();
    h
}

/// One finger's event at `pos`, in `phase`, with the pointer events eframe's web runner sends
/// with it; the frame runs.
fn finger(h: &mut Harness<'static, RinsApp>, phase: egui::TouchPhase, pos: Pos2) {
    push_finger(h, phase, pos);
    h.step();
}

/// The events of one finger event (as [`finger`]) for the next frame, without running it.
fn push_finger(h: &mut Harness<'static, RinsApp>, phase: egui::TouchPhase, pos: Pos2) {
    let input = h.input_mut();
    let pointer = match phase {
        egui::TouchPhase::Start => egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed: true,
            modifiers: egui::Modifiers::NONE,
        },
        egui::TouchPhase::Move => egui::Event::PointerMoved(pos),
        _ => egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed: false,
            modifiers: egui::Modifiers::NONE,
        },
    };
    let touch = egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(0),
        phase,
        pos,
        force: None,
    };
    // As eframe's web runner: the pointer event first, then the touch.
    input.events.push(pointer);
    input.events.push(touch);
    if phase == egui::TouchPhase::End {
        input.events.push(egui::Event::PointerGone);
    }
}

/// A swipe from `from` by `by` in `moves` frames, the finger then lifted.
fn swipe(h: &mut Harness<'static, RinsApp>, from: Pos2, by: Vec2, moves: usize) {
    finger(h, egui::TouchPhase::Start, from);
    for i in 1..=moves {
        finger(
            h,
            egui::TouchPhase::Move,
            from + by * (i as f32 / moves as f32),
        );
    }
    finger(h, egui::TouchPhase::End, from + by);
}

/// A tap at `pos`.
fn tap(h: &mut Harness<'static, RinsApp>, pos: Pos2) {
    finger(h, egui::TouchPhase::Start, pos);
    finger(h, egui::TouchPhase::End, pos);
}

/// A point inside the 3D view (on the notice that says it has no GPU here): below its
/// toolbar's "Reset view".
fn in_view(h: &Harness<'static, RinsApp>) -> Pos2 {
    let reset = h.get_by_label("Reset view").rect();
    Pos2::new(PHONE.x * 0.5, reset.bottom() + 60.0)
}

/// Runs `frames` frames without input.
fn idle(h: &mut Harness<'static, RinsApp>, frames: usize) {
    for _ in 0..frames {
        h.step();
    }
}

#[test]
fn a_swipe_up_from_the_3d_view_scrolls_the_column_and_leaves_the_camera() {
    let mut h = phone();
    let from = in_view(&h);
    swipe(&mut h, from, Vec2::new(0.0, -200.0), 20);
    idle(&mut h, 5);
    let status = h.state().status();
    assert!(!status.camera_moved, "the swipe orbited the camera");
    assert!(
        status.column_scroll > 150.0,
        "the column scrolled {} points",
        status.column_scroll
    );
}

#[test]
fn a_swipe_up_from_a_plot_scrolls_the_column_and_leaves_the_plot() {
    let mut h = phone();
    // Bring the plots up a first time, then swipe from the eps plot (the first one).
    let from = in_view(&h);
    swipe(&mut h, from, Vec2::new(0.0, -300.0), 20);
    idle(&mut h, 60);
    let plots = h.state().layout().plots;
    let scrolled = h.state().status().column_scroll;
    let from = plots.left_top() + Vec2::new(plots.width() * 0.5, 60.0);
    assert!(from.y > 0.0 && from.y < PHONE.y - 250.0, "{plots:?}");
    swipe(&mut h, from, Vec2::new(0.0, -200.0), 20);
    idle(&mut h, 5);
    assert!(
        !h.state().layout().eps_detached,
        "the swipe panned the eps plot"
    );
    let now = h.state().status().column_scroll;
    assert!(now > scrolled + 150.0, "{scrolled} -> {now}");
}

/// The app on a phone at the sensitivity matrix (a 2 h run, [`show_the_matrix`]); returns a
/// point on its first row's cells.
fn phone_at_the_matrix() -> (Harness<'static, RinsApp>, Pos2) {
    let mut scenario = Scenario::default();
    scenario.run.duration_h = 2.0;
    let mut h = phone_with(scenario, FRAME_S);
    let from = show_the_matrix(&mut h);
    (h, from)
}

/// Opens the sensitivity matrix, brings its first row into the column and lets it settle;
/// returns a point on that row's cells, right of its name.
fn show_the_matrix(h: &mut Harness<'static, RinsApp>) -> Pos2 {
    h.state_mut().design_mut().set_tab(DesignTab::Sensitivity);
    step_until(h, "the matrix", |h| {
        h.state().design().is_open_view_finished()
    });
    let first = term_label(ErrorTerm::all()[0]);
    h.get_by_label(&first).scroll_to_me();
    // Long enough for the scroll to settle: a swipe in the frame after the column moved
    // missed the cells' sideways area, whose drag rect is the frame before's, and passed.
    idle(h, 30);
    let row = h.get_by_label(&first).rect();
    let from = Pos2::new(PHONE.x * 0.7, row.center().y);
    assert!(from.y > 100.0 && from.y < PHONE.y - 250.0, "{row:?}");
    // The finger lands on the cells, right of the row names.
    assert!(from.x > row.right() + 50.0, "{row:?}");
    from
}

/// Asserts that a swipe up from `from` scrolls the column by most of its length.
fn assert_swipe_up_scrolls(h: &mut Harness<'static, RinsApp>, from: Pos2) {
    let scrolled = h.state().status().column_scroll;
    swipe(h, from, Vec2::new(0.0, -200.0), 20);
    idle(h, 5);
    let now = h.state().status().column_scroll;
    assert!(now > scrolled + 150.0, "{scrolled} -> {now}");
}

#[test]
fn a_swipe_up_from_the_matrix_cells_scrolls_the_column() {
    // The matrix's cells scroll sideways on a phone; a vertical swipe on them is the page's.
    let (mut h, from) = phone_at_the_matrix();
    assert_swipe_up_scrolls(&mut h, from);
}

#[test]
fn a_tap_on_a_matrix_cell_loads_it() {
    let (mut h, from) = phone_at_the_matrix();
    let before = h.state().scenario().name.clone();
    tap(&mut h, from);
    idle(&mut h, 2);
    let loaded = h.state().scenario().name.clone();
    assert!(
        loaded != before && loaded.contains("alone"),
        "the tap loaded no cell: {before:?} -> {loaded:?}"
    );
    assert_eq!(h.state().design().tab(), DesignTab::Run);
}

#[test]
fn after_a_tap_on_the_matrix_cells_a_swipe_from_them_scrolls_the_column() {
    let (mut h, from) = phone_at_the_matrix();
    // A tap on a column's header: on the cells' sideways area, loading nothing.
    let first = term_label(ErrorTerm::all()[0]);
    let header = from - Vec2::new(0.0, h.get_by_label(&first).rect().height());
    tap(&mut h, header);
    idle(&mut h, 30);
    assert_eq!(h.state().design().tab(), DesignTab::Sensitivity);
    assert_swipe_up_scrolls(&mut h, from);
    // And after a cell's tap, which loads it, back at the matrix.
    let cell = show_the_matrix(&mut h);
    tap(&mut h, cell);
    idle(&mut h, 2);
    assert_eq!(h.state().design().tab(), DesignTab::Run);
    let from = show_the_matrix(&mut h);
    assert_swipe_up_scrolls(&mut h, from);
}

#[test]
fn a_swipe_from_the_matrix_cells_after_a_mouse_hover_on_them_scrolls_the_column() {
    let (mut h, from) = phone_at_the_matrix();
    h.input_mut().events.push(egui::Event::PointerMoved(from));
    idle(&mut h, 5);
    h.input_mut().events.push(egui::Event::PointerGone);
    idle(&mut h, 2);
    assert_swipe_up_scrolls(&mut h, from);
}

#[test]
fn a_sideways_swipe_on_the_matrix_cells_scrolls_them_and_not_the_column() {
    let (mut h, from) = phone_at_the_matrix();
    let first = term_label(ErrorTerm::all()[0]);
    let name = h.get_by_label(&first).rect();
    let columns = &h.state().design().sensitivity_job().expect("a matrix");
    let header = columns.list().columns[0].label.clone();
    // The header above the first row, wherever the page has it.
    let header_at = |h: &Harness<'static, RinsApp>| {
        let row = h.get_by_label(&first).rect();
        h.query_all_by_label(&header)
            .map(|n| n.rect())
            .find(|r| r.bottom() <= row.top() + 0.5 && r.top() > row.top() - 80.0)
            .expect("the first column's header")
    };
    let before = header_at(&h);
    let scrolled = h.state().status().column_scroll;
    swipe(&mut h, from, Vec2::new(-150.0, 0.0), 15);
    idle(&mut h, 5);
    let after = header_at(&h);
    assert!(
        after.left() < before.left() - 50.0,
        "{before:?} -> {after:?}"
    );
    assert_eq!(h.state().status().column_scroll, scrolled);
    // The row names stay; the cells moved under them.
    assert_eq!(h.get_by_label(&first).rect(), name);
    // A diagonal swipe back: the page scrolls by its vertical part, the cells by the rest,
    // all the way, though the page moved the cells from under where it began.
    swipe(&mut h, from, Vec2::new(150.0, -150.0), 15);
    idle(&mut h, 5);
    let now = h.state().status().column_scroll;
    assert!(now > scrolled + 100.0, "{scrolled} -> {now}");
    let back = header_at(&h);
    assert!(
        (back.left() - before.left()).abs() < 1.0,
        "{before:?} -> {back:?}"
    );
}

/// Asserts that the column, just released from a flick, scrolls on by more than 50 points
/// over the next 12 frames.
fn assert_glides_on(h: &mut Harness<'static, RinsApp>) {
    let at_release = h.state().status().column_scroll;
    idle(h, 12);
    let later = h.state().status().column_scroll;
    assert!(
        later > at_release + 50.0,
        "no momentum: {at_release} -> {later}"
    );
}

#[test]
fn a_flick_keeps_the_column_scrolling_after_the_finger_lifts() {
    let mut h = phone_at(0.25);
    // 240 points in 4 frames of a quarter of a second (a slow phone's frame rate, where
    // egui's own momentum has too few frames to measure).
    let from = in_view(&h);
    swipe(&mut h, from, Vec2::new(0.0, -240.0), 4);
    assert_glides_on(&mut h);
}

#[test]
fn a_flick_at_two_frames_a_second_still_glides() {
    // A software renderer draws a frame every half second: a quick flick's last moves and its
    // lift reach the app in one frame, half a second after the last frame the finger was down
    // in (as in the headless browser test).
    let mut h = phone_at(0.5);
    let from = in_view(&h);
    let by = Vec2::new(0.0, -240.0);
    finger(&mut h, egui::TouchPhase::Start, from);
    finger(&mut h, egui::TouchPhase::Move, from + by / 3.0);
    push_finger(&mut h, egui::TouchPhase::Move, from + by * (2.0 / 3.0));
    push_finger(&mut h, egui::TouchPhase::Move, from + by);
    push_finger(&mut h, egui::TouchPhase::End, from + by);
    h.step();
    assert_glides_on(&mut h);
}

/// Runs a frame with this frame's events passed through the app's `raw_input_hook` first, as
/// eframe does (the harness does not call it).
fn hooked_step(h: &mut Harness<'static, RinsApp>) {
    let ctx = h.ctx.clone();
    let mut raw = egui::RawInput {
        events: std::mem::take(&mut h.input_mut().events),
        ..egui::RawInput::default()
    };
    eframe::App::raw_input_hook(h.state_mut(), &ctx, &mut raw);
    h.input_mut().events = raw.events;
    h.step();
}

/// A finger's event at `pos` (eframe's `Touch`, without its pointer event).
fn touch_event(phase: egui::TouchPhase, pos: Pos2) -> egui::Event {
    egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(0),
        phase,
        pos,
        force: None,
    }
}

/// A press (`pressed`) or release of the primary button at `pos`.
fn button(pos: Pos2, pressed: bool) -> egui::Event {
    egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    }
}

#[test]
fn a_flick_whose_moves_all_come_in_the_frame_after_its_press_still_glides() {
    // As a browser that hands the page its input late and in a burst (headless Chromium at 4
    // frames a second): eframe's frame inside `pointerdown` has the press alone; the one inside
    // `pointerup` the touch, the moves coalesced into one and the release; the touch ends
    // in the next.
    let mut h = phone_at(0.25);
    let from = in_view(&h);
    burst(&mut h, &[from, from + Vec2::new(0.0, -240.0)]);
    let scrolled = h.state().status().column_scroll;
    assert!(scrolled >= 239.0, "the column stopped {scrolled} points in");
    assert_glides_on(&mut h);
}

/// The frames of one finger's stroke through `points` as eframe's web runner makes them when
/// the browser hands it over in a burst, each through the app's `raw_input_hook`: the frame
/// inside `pointerdown` with its press; the one inside `pointerup` with `touchstart`'s press,
/// the moves and the release; the next with `touchend`'s release and the touch's end.
fn burst(h: &mut Harness<'static, RinsApp>, points: &[Pos2]) {
    let (first, last) = (points[0], points[points.len() - 1]);
    burst_start(h, first);
    let input = h.input_mut();
    for &p in &points[1..points.len() - 1] {
        input.events.push(egui::Event::PointerMoved(p));
        input.events.push(touch_event(egui::TouchPhase::Move, p));
    }
    burst_end(h, last);
}

/// The start of a stroke at `at` as eframe sends it: the frame inside `pointerdown` with its
/// press, then `touchstart`'s press and the touch's start for the next frame (not run).
fn burst_start(h: &mut Harness<'static, RinsApp>, at: Pos2) {
    h.input_mut().events.push(button(at, true));
    hooked_step(h);
    h.input_mut()
        .events
        .extend([button(at, true), touch_event(egui::TouchPhase::Start, at)]);
}

#[test]
fn a_pan_that_reaches_the_app_in_a_burst_still_pans_the_tapped_plot() {
    let mut h = phone();
    let from = in_view(&h);
    swipe(&mut h, from, Vec2::new(0.0, -300.0), 20);
    idle(&mut h, 60);
    let plots = h.state().layout().plots;
    let at = plots.left_top() + Vec2::new(plots.width() * 0.5, 60.0);
    tap(&mut h, at);
    idle(&mut h, 30);
    burst(&mut h, &[at, at + Vec2::new(-120.0, 0.0)]);
    idle(&mut h, 2);
    assert!(h.state().layout().eps_detached, "the burst did not pan");
}

#[test]
fn a_tap_that_wobbles_is_one_tap_not_a_double_tap() {
    let mut h = phone();
    let at = in_view(&h);
    tap(&mut h, at);
    idle(&mut h, 30);
    swipe(&mut h, at, Vec2::new(80.0, 40.0), 10);
    idle(&mut h, 30);
    assert!(h.state().status().camera_moved, "the view did not orbit");
    // Two points of wobble come with the lift.
    burst_start(&mut h, at);
    hooked_step(&mut h);
    burst_end(&mut h, at + Vec2::new(2.0, 0.0));
    idle(&mut h, 2);
    assert!(h.state().status().camera_moved, "one tap reset the view");
}

/// The end of a stroke as eframe sends it: the frame inside `pointerup` with the last move
/// to `end` and the release, then `touchend`'s release and the touch's end.
fn burst_end(h: &mut Harness<'static, RinsApp>, end: Pos2) {
    h.input_mut().events.extend([
        egui::Event::PointerMoved(end),
        touch_event(egui::TouchPhase::Move, end),
        button(end, false),
    ]);
    hooked_step(h);
    h.input_mut().events.extend([
        button(end, false),
        egui::Event::PointerGone,
        touch_event(egui::TouchPhase::End, end),
    ]);
    hooked_step(h);
}

#[test]
fn a_swipes_last_move_in_the_frame_of_its_lift_still_scrolls_the_column() {
    // As eframe's web runner sends a finger at 4 frames a second: the frame it runs inside
    // `pointerup` has the last move and the release, the touch ends in the next one.
    let mut h = phone_at(0.25);
    let from = in_view(&h);
    let by = Vec2::new(0.0, -240.0);
    for i in 0..3 {
        let phase = [egui::TouchPhase::Start, egui::TouchPhase::Move][i.min(1)];
        push_finger(&mut h, phase, from + by * (i as f32 / 3.0));
        hooked_step(&mut h);
    }
    burst_end(&mut h, from + by);
    let scrolled = h.state().status().column_scroll;
    assert!(scrolled >= 239.0, "the column stopped {scrolled} points in");
    assert_glides_on(&mut h);
}

#[test]
fn a_tap_engages_the_3d_view_and_a_double_tap_resets_it() {
    let mut h = phone();
    let at = in_view(&h);
    tap(&mut h, at);
    idle(&mut h, 30);
    swipe(&mut h, at, Vec2::new(80.0, 40.0), 10);
    idle(&mut h, 5);
    let status = h.state().status();
    assert!(status.camera_moved, "the engaged view did not orbit");
    assert!(status.column_scroll < 1.0, "{}", status.column_scroll);
    tap(&mut h, at);
    tap(&mut h, at);
    idle(&mut h, 2);
    assert!(
        !h.state().status().camera_moved,
        "the double tap did not reset"
    );
}

/// A finger's double tap at `at`: the second tap 12 points off and about 0.4 s after the first
/// (release to release), outside egui's double click (6 points, 0.3 s).
fn finger_double_tap(h: &mut Harness<'static, RinsApp>, at: Pos2) {
    tap(h, at);
    idle(h, 10);
    tap(h, at + Vec2::new(9.0, 8.0));
}

#[test]
fn a_fingers_double_tap_a_little_off_and_late_still_resets_the_3d_view() {
    let mut h = phone();
    let at = in_view(&h);
    tap(&mut h, at);
    idle(&mut h, 30);
    swipe(&mut h, at, Vec2::new(80.0, 40.0), 10);
    idle(&mut h, 30);
    assert!(h.state().status().camera_moved, "the view did not orbit");
    finger_double_tap(&mut h, at);
    idle(&mut h, 2);
    assert!(
        !h.state().status().camera_moved,
        "the double tap did not reset"
    );
}

#[test]
fn a_tapped_plot_pans_and_a_double_tap_puts_it_back() {
    let mut h = phone();
    let from = in_view(&h);
    swipe(&mut h, from, Vec2::new(0.0, -300.0), 20);
    idle(&mut h, 60);
    let plots = h.state().layout().plots;
    let at = plots.left_top() + Vec2::new(plots.width() * 0.5, 60.0);
    tap(&mut h, at);
    idle(&mut h, 30);
    swipe(&mut h, at, Vec2::new(-100.0, 0.0), 10);
    idle(&mut h, 2);
    assert!(
        h.state().layout().eps_detached,
        "the tapped plot did not pan"
    );
    idle(&mut h, 30);
    tap(&mut h, at);
    tap(&mut h, at);
    idle(&mut h, 2);
    assert!(
        !h.state().layout().eps_detached,
        "the double tap did not reset the plot"
    );
    // Again, with a finger's double tap a little off and late.
    swipe(&mut h, at, Vec2::new(-100.0, 0.0), 10);
    idle(&mut h, 30);
    assert!(h.state().layout().eps_detached, "the plot did not pan");
    finger_double_tap(&mut h, at);
    idle(&mut h, 2);
    assert!(
        !h.state().layout().eps_detached,
        "the finger's double tap did not reset the plot"
    );
}
