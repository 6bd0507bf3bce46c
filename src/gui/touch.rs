//! Touch screens: the page scrolls by default, a view takes gestures once it is tapped.
//!
//! On a phone the narrow layout is one scrolled column, most of it the 3D view and the plots.
//! Were they to take every one-finger drag (as they do with a mouse), a swipe that starts on
//! them would orbit the camera or pan a plot instead of scrolling the page. So, once the
//! window has seen a touch ([`egui::InputState::has_touch_screen`]):
//!
//! - a view takes no drag, pinch nor scroll until it is tapped ("tap to interact", drawn in
//!   its corner); the drag then goes to the column (egui's [`egui::ScrollArea`] scrolls on
//!   touch drags, with momentum after a flick);
//! - a tap on a view engages it: it then orbits, pans and zooms as with a mouse, until a tap
//!   outside it;
//! - a double tap resets it (the camera, or the plot's bounds), engaged or not: two taps
//!   within [`DOUBLE_TAP_S`] and [`DOUBLE_TAP_SLOP`] ([`double_tapped`]), looser than egui's
//!   double click (0.3 s from release to release and 6 points), which a finger's second tap
//!   misses by landing a few points off or, on a phone drawing a few frames a second, by a
//!   frame's delay.
//!
//! With a mouse nothing changes: [`takes_gestures`] is always true.

use eframe::egui;

/// Tells egui that the window has a touch screen before its first touch (a browser on a phone
/// says so): egui learns it only from a touch, and its hit test works on the last frame's
/// widgets, so the first swipe would otherwise still go to the view under it (and egui's
/// scrolled areas scroll on drags only on a touch screen). Call it from
/// `eframe::App::raw_input_hook`.
pub fn announce_touch_screen(ctx: &egui::Context, raw_input: &mut egui::RawInput) {
    if !device_has_touch() || ctx.input(|i| i.has_touch_screen()) {
        return;
    }
    // A touch that ends before it starts: egui makes the device's touch state, nothing more.
    raw_input.events.push(egui::Event::Touch {
        device_id: egui::TouchDeviceId(0),
        id: egui::TouchId(u64::MAX),
        phase: egui::TouchPhase::Cancel,
        pos: egui::Pos2::ZERO,
        force: None,
    });
}

/// Whether the device has a touch screen (the browser's `navigator.maxTouchPoints`).
#[cfg(target_arch = "wasm32")]
fn device_has_touch() -> bool {
    web_sys::window().is_some_and(|w| w.navigator().max_touch_points() > 0)
}

/// Whether the device has a touch screen: natively, egui learns it from the first touch.
#[cfg(not(target_arch = "wasm32"))]
fn device_has_touch() -> bool {
    false
}

/// Which view the last tap engaged (kept in egui's memory, per window).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Engaged(Option<egui::Id>);

/// The key of [`Engaged`] in egui's temporary memory.
fn engaged_key() -> egui::Id {
    egui::Id::unique("rins_touch_engaged")
}

/// Whether the view `id`, drawn in `rect`, takes one-finger drags, pinches and wheel scrolls
/// this frame: always with a mouse; on a touch screen once a tap in `rect` engaged it, until a
/// tap outside. Draws the "tap to interact" hint on a view that is not engaged.
///
/// Call it once a frame per view, before the view reads its input (for a plot: with the
/// plot's rect of the last frame).
pub fn takes_gestures(ui: &egui::Ui, id: egui::Id, rect: egui::Rect) -> bool {
    let ctx = ui.ctx();
    if !ctx.input(|i| i.has_touch_screen()) {
        return true;
    }
    let tap = ctx.input(|i| {
        if i.pointer.any_click() {
            i.pointer.interact_pos()
        } else {
            None
        }
    });
    let mut engaged = ctx.data(|d| d.get_temp::<Engaged>(engaged_key()).unwrap_or_default());
    match tap {
        Some(pos) if rect.contains(pos) => engaged = Engaged(Some(id)),
        Some(_) if engaged.0 == Some(id) => engaged = Engaged(None),
        _ => {}
    }
    ctx.data_mut(|d| d.insert_temp(engaged_key(), engaged));
    let takes = engaged.0 == Some(id);
    hint(ui, rect, takes);
    takes
}

/// The corner note of a view on a touch screen: how to interact, or how to stop.
fn hint(ui: &egui::Ui, rect: egui::Rect, engaged: bool) {
    if !rect.is_positive() {
        return;
    }
    let text = if engaged {
        "tap outside to scroll"
    } else {
        "tap to interact"
    };
    // Above the panels' layer (the view paints over anything drawn before it there), below
    // popups.
    let layer = egui::LayerId::new(egui::Order::Middle, egui::Id::unique("rins_touch_hint"));
    let painter = ui
        .painter()
        .clone()
        .with_layer_id(layer)
        .with_clip_rect(ui.clip_rect().intersect(rect));
    let font = egui::FontId::proportional(12.0);
    let galley = painter.layout_no_wrap(text.to_owned(), font, egui::Color32::from_gray(230));
    let at = rect.right_top() + egui::vec2(-galley.size().x - 10.0, 6.0);
    let back = egui::Rect::from_min_size(at, galley.size()).expand(4.0);
    painter.rect_filled(back, 4.0, egui::Color32::from_black_alpha(150));
    painter.galley(at, galley, egui::Color32::from_gray(230));
}

/// Most time between the releases of a double tap's two taps, s (Android's double tap allows
/// 0.3 s from the first lift to the second touch; a tap lasts about 0.1 s, and a frame or two
/// of a slow phone's come on top).
pub const DOUBLE_TAP_S: f64 = 0.5;
/// Farthest a double tap's second tap may land from its first, points (a fingertip's width).
pub const DOUBLE_TAP_SLOP: f32 = 30.0;

/// The taps seen so far (kept in egui's memory, per window).
#[derive(Clone, Copy, Debug, Default)]
struct Taps {
    /// The pass these were last updated in.
    pass: u64,
    /// The last tap that did not end a double tap: time, s, and where.
    last: Option<(f64, egui::Pos2)>,
    /// Where this pass's tap ended a double tap.
    double: Option<egui::Pos2>,
}

/// The key of [`Taps`] in egui's temporary memory.
fn taps_key() -> egui::Id {
    egui::Id::unique("rins_touch_taps")
}

/// Whether a double tap ended in `rect` this frame, on a touch screen (never with a mouse: its
/// double click is egui's).
pub fn double_tapped(ctx: &egui::Context, rect: egui::Rect) -> bool {
    if !ctx.input(|i| i.has_touch_screen()) {
        return false;
    }
    let pass = ctx.cumulative_pass_nr();
    let mut taps = ctx.data(|d| d.get_temp::<Taps>(taps_key()).unwrap_or_default());
    if taps.pass != pass {
        let tap = ctx.input(|i| {
            i.pointer
                .any_click()
                .then(|| i.pointer.interact_pos())
                .flatten()
                .map(|pos| (i.time, pos))
        });
        taps = next_taps(taps, tap);
        taps.pass = pass;
        ctx.data_mut(|d| d.insert_temp(taps_key(), taps));
    }
    taps.double.is_some_and(|pos| rect.contains(pos))
}

/// The taps after this pass's `tap` (time, s, and where; `None` without one).
fn next_taps(taps: Taps, tap: Option<(f64, egui::Pos2)>) -> Taps {
    let Some((time, pos)) = tap else {
        return Taps {
            double: None,
            ..taps
        };
    };
    let double = taps
        .last
        .is_some_and(|(t0, p0)| time - t0 <= DOUBLE_TAP_S && p0.distance(pos) <= DOUBLE_TAP_SLOP);
    Taps {
        pass: taps.pass,
        // A third tap starts the next double tap.
        last: (!double).then_some((time, pos)),
        double: double.then_some(pos),
    }
}

/// `plot`, shown next in `ui` under the id `id_salt` (the one given to `Plot::new`), with its
/// drag, zoom and scroll turned off on a touch screen until it is tapped ([`takes_gestures`]);
/// a double tap still resets it.
pub fn plot<'a>(ui: &egui::Ui, id_salt: &str, plot: egui_plot::Plot<'a>) -> egui_plot::Plot<'a> {
    // egui_plot's own id for the plot: its memory holds where the last frame drew it.
    let plot_id = ui.make_persistent_id(egui::IdSalt::new(id_salt));
    let Some(mut memory) = egui_plot::PlotMemory::load(ui.ctx(), plot_id) else {
        return plot;
    };
    let rect = *memory.transform().frame();
    // A finger's double tap that egui's double click misses: what egui_plot does on a double
    // click, before the plot reads its memory (not `Plot::reset`, whose new memory maps this
    // frame's tap to the default bounds: a tap on the eps plot moved the time to 0).
    if double_tapped(ui.ctx(), rect) {
        memory.auto_bounds = true.into();
        memory.store(ui.ctx(), plot_id);
    }
    if takes_gestures(ui, plot_id, rect) {
        return plot;
    }
    plot.allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_axis_zoom_drag(false)
        // Taps and double taps only: a drag goes to the scrolled column around the plot.
        .sense(egui::Sense::click())
}

/// How long a flick's speed takes to fall by a factor e, s.
const FLICK_DECAY_S: f64 = 0.4;
/// Below this speed a flick stops, points per second.
const FLICK_STOP_PX_S: f32 = 20.0;
/// The stretch of the drag before the finger lifts that a flick's speed is measured over, s.
const FLICK_WINDOW_S: f64 = 0.3;

/// The column's flick: where the finger was while it scrolled, then the speed it goes on at.
#[derive(Clone, Debug, Default)]
struct Flick {
    /// `(time, offset)` of the frames the finger was down, the latest last.
    samples: Vec<(f64, f32)>,
    /// The speed of the offset after the finger lifted, points per second (0: no flick).
    speed: f32,
    /// When the offset last moved by the flick, s.
    time: f64,
}

/// The key of [`Flick`] in egui's temporary memory, for the column `area_id`.
fn flick_key(area_id: egui::Id) -> egui::Id {
    area_id.with("rins_flick")
}

/// `area` shown in `ui` with `add_contents`, scrolled on after a touch flick.
///
/// egui's scrolled areas have momentum after a drag, measured over the last tenth of a
/// second: at a phone's 10 to 20 frames per second that is one or two frames, too few, and a
/// quick flick stopped dead. Here the speed is measured over the frames of the last
/// [`FLICK_WINDOW_S`] of the drag, whatever the frame rate (on the web by the browser's clock
/// of the finger's moves, which a burst of input does not spoil: [`super::finger_clock`]),
/// and decays over [`FLICK_DECAY_S`]; a touch stops it. Without a touch screen this is
/// `area.show`.
pub fn flick_scroll<R>(
    ui: &mut egui::Ui,
    area: egui::ScrollArea,
    add_contents: impl FnOnce(&mut egui::Ui) -> R,
) -> egui::scroll_area::ScrollAreaOutput<R> {
    if !ui.input(|i| i.has_touch_screen()) {
        return area.show(ui, add_contents);
    }
    let key = flick_key(ui.scope_id());
    let mut flick = ui.data(|d| d.get_temp::<Flick>(key).unwrap_or_default());
    // The pointer too: eframe's web runner runs a frame on `pointerdown`, before the touch
    // that comes with it (a flick whose moves all reach the next frame starts there).
    let (now, down) = ui.input(|i| (i.time, i.any_touches() || i.pointer.any_down()));
    let mut area = area;
    if down {
        flick.speed = 0.0;
    } else if flick.speed != 0.0 {
        let dt = (now - flick.time).clamp(0.0, 0.1);
        let offset = flick.samples.last().map_or(0.0, |s| s.1);
        let moved =
            offset + flick.speed * ((1.0 - (-dt / FLICK_DECAY_S).exp()) * FLICK_DECAY_S) as f32;
        flick.speed *= (-dt / FLICK_DECAY_S).exp() as f32;
        if flick.speed.abs() < FLICK_STOP_PX_S {
            flick.speed = 0.0;
        }
        flick.time = now;
        flick.samples = vec![(now, moved)];
        area = area.vertical_scroll_offset(moved);
        ui.ctx().request_repaint();
    }
    let output = area.show(ui, add_contents);
    let offset = output.state.clamped_offset().y;
    if down {
        flick.samples.push((now, offset));
        flick.samples.retain(|s| now - s.0 <= 2.0 * FLICK_WINDOW_S);
    } else if flick.speed == 0.0 {
        // The finger lifted this frame (samples left): egui's own momentum, or else ours.
        if !flick.samples.is_empty() && output.state.velocity().y.abs() < 1.0 {
            flick.speed = speed_at_lift(&flick.samples, now, ui.ctx().zoom_factor());
            flick.time = now;
        }
        flick.samples = if flick.speed == 0.0 {
            Vec::new()
        } else {
            vec![(now, offset)]
        };
    } else {
        // The area stops the flick at its ends.
        if flick
            .samples
            .last()
            .is_some_and(|s| (s.1 - offset).abs() > 0.5)
        {
            flick.speed = 0.0;
        }
        flick.samples = vec![(now, offset)];
    }
    ui.data_mut(|d| d.insert_temp(key, flick));
    output
}

/// The speed of the offset as the finger lifted at `now`, points per second: the finger's own
/// by the browser's clock where the page has it and the column moved under it
/// ([`super::finger_clock`]), else measured over the frames ([`lift_speed`]).
fn speed_at_lift(samples: &[(f64, f32)], now: f64, zoom: f32) -> f32 {
    let finger = super::finger_clock::take_lift_speed();
    let moved = match (samples.first(), samples.last()) {
        (Some(a), Some(b)) => (b.1 - a.1).abs() > 0.5,
        _ => false,
    };
    match finger {
        // The content follows the finger: up the screen is down the column.
        Some(speed) if moved => -speed / zoom,
        _ => lift_speed(samples, now),
    }
}

/// The speed of the offset as the finger lifted at `now`, points per second: over the
/// samples of the last [`FLICK_WINDOW_S`] before the last one (at least the one before it);
/// 0 if the finger lay still that long before lifting, or longer than one and a half of the
/// last frames took (a software renderer draws a frame every quarter or half second, so a
/// quick flick's lift comes a frame after its last move, longer than the window).
fn lift_speed(samples: &[(f64, f32)], now: f64) -> f32 {
    let [.., (t_before, _), (t1, y1)] = *samples else {
        return 0.0;
    };
    if now - t1 > FLICK_WINDOW_S.max(1.5 * (t1 - t_before)) {
        return 0.0;
    }
    let (t0, y0) = samples[..samples.len() - 1]
        .iter()
        .copied()
        .find(|s| t1 - s.0 <= FLICK_WINDOW_S)
        .unwrap_or(samples[samples.len() - 2]);
    if t1 - t0 <= 0.0 {
        return 0.0;
    }
    ((y1 - y0) as f64 / (t1 - t0)) as f32
}
