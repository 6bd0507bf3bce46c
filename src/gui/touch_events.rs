//! eframe's web events of a finger, made those of one pointer.
//!
//! eframe's web runner turns a finger into two streams: `pointerdown`/`pointerup` and
//! `touchstart`/`touchend` each push a press and a release of the primary button, and it runs
//! a frame inside `pointerdown` and one inside `pointerup` (for Safari's clipboard), while
//! `touchmove`'s moves wait for the next animation frame. Two things go wrong when a browser
//! hands the page its input late and in a burst (headless Chromium on SwiftShader at 4 frames a
//! second: a whole pan, touch to lift, within 5 ms; a phone drawing a few frames a second
//! coalesces moves too):
//!
//! - the second press lands in the frame of the moves, and egui never decides that a pointer
//!   pressed this frame drags: a plot or the 3D view did not pan at all; and the second release
//!   in the frame of a first counted as a second click (a double click out of one tap);
//! - the last move reaches egui in the frame of the release, where egui ends the drag without
//!   applying it: a scrolled column stopped short of the finger by the last frame's motion.
//!
//! So, on a touch screen, [`FingerEvents::hook`] drops a press while the button is down and a
//! release while it is up, and holds a release that follows a move in one frame (and all after
//! it) for the next frame.

use eframe::egui;

/// What [`FingerEvents::hook`] holds from one frame for the next.
#[derive(Debug, Default)]
pub struct FingerEvents {
    /// A release and all the events after it.
    held: Vec<egui::Event>,
}

impl FingerEvents {
    /// Puts the events held last frame before this frame's, then, on a touch screen, drops the
    /// primary button's repeated presses and releases and holds a release that follows a move
    /// for the next frame. Call it from `eframe::App::raw_input_hook`.
    pub fn hook(&mut self, ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        if !self.held.is_empty() {
            let mut events = std::mem::take(&mut self.held);
            events.append(&mut raw_input.events);
            raw_input.events = events;
        }
        if !ctx.input(|i| i.has_touch_screen()) {
            return;
        }
        let down = ctx.input(|i| i.pointer.button_down(egui::PointerButton::Primary));
        drop_repeats(&mut raw_input.events, down);
        if let Some(at) = release_after_move(&raw_input.events) {
            self.held = raw_input.events.split_off(at);
            ctx.request_repaint();
        }
    }
}

/// The primary button's press or release, `Some(pressed)`.
fn primary(event: &egui::Event) -> Option<bool> {
    match event {
        egui::Event::PointerButton {
            button: egui::PointerButton::Primary,
            pressed,
            ..
        } => Some(*pressed),
        _ => None,
    }
}

/// Drops from `events` each press of the primary button while it is down and each release
/// while it is up, `down` at the start.
fn drop_repeats(events: &mut Vec<egui::Event>, mut down: bool) {
    events.retain(|e| match primary(e) {
        Some(pressed) if pressed == down => false,
        Some(pressed) => {
            down = pressed;
            true
        }
        None => true,
    });
}

/// Where the first release of the primary button after a move is in `events`.
fn release_after_move(events: &[egui::Event]) -> Option<usize> {
    let moved = events
        .iter()
        .position(|e| matches!(e, egui::Event::PointerMoved(_)))?;
    events[moved..]
        .iter()
        .position(|e| primary(e) == Some(false))
        .map(|release| moved + release)
}
