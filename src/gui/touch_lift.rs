//! A finger's last move and its lift, kept in two frames.
//!
//! eframe's web runner runs a frame inside the browser's `pointerup` (for Safari's clipboard),
//! so the last `touchmove` before it, queued for the next animation frame, reaches egui in the
//! same frame as the release. egui ends the drag in that frame without applying its last
//! move: a scrolled column stopped short of the finger by the last frame's motion, and a
//! flick's speed was measured without it. At a software renderer's 4 frames a second a quick
//! flick's whole second half is that one move. So on a touch screen a release that follows a
//! move in one frame waits for the next frame ([`HeldLift::hook`]).

use eframe::egui;

/// The events held from the last frame: a release and all that came after it.
#[derive(Debug, Default)]
pub struct HeldLift {
    held: Vec<egui::Event>,
}

impl HeldLift {
    /// Puts the events held last frame before this frame's, then, on a touch screen, holds a
    /// pointer release that follows a pointer move in this frame (and every event after it)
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
        let events = &raw_input.events;
        let Some(moved) = events
            .iter()
            .position(|e| matches!(e, egui::Event::PointerMoved(_)))
        else {
            return;
        };
        let release = events[moved..]
            .iter()
            .position(|e| matches!(e, egui::Event::PointerButton { pressed: false, .. }));
        if let Some(release) = release {
            self.held = raw_input.events.split_off(moved + release);
            ctx.request_repaint();
        }
    }
}
