//! A finger's speed by the browser's clock.
//!
//! [`super::touch::flick_scroll`] measures a flick's speed from where the column was at each
//! frame and when the frame ran: right while each frame brings the finger's motion since the
//! one before. Not when the browser hands the page its input in a burst. In headless Chromium
//! on SwiftShader (3 to 4 frames a second) a touch reaches the page about 250 ms late, and a
//! quick flick's moves come coalesced into one `touchmove`, handled within a few milliseconds
//! of the touch and the lift (eframe runs a frame inside `pointerdown` and one inside
//! `pointerup`): the column jumped the finger's whole way in one frame 25 ms after the touch,
//! and the speed read from frames is nonsense (or none, from a single frame). A phone that
//! draws a few frames a second coalesces its moves too. The `pointermove` events carry each
//! move with the time the screen reported it ([`web_sys::PointerEvent::get_coalesced_events`]):
//! on the web the speed as the finger lifted is measured from those ([`take_lift_speed`]).

use std::cell::RefCell;

/// The stretch before the lift that the finger's speed is measured over, ms (a fingertip's
/// last tenth of a second says where it was going).
const WINDOW_MS: f64 = 100.0;
/// How much of the finger's path is kept, ms.
const KEEP_MS: f64 = 1000.0;

/// The primary finger's path: `(time, y)` of its touch, moves and lift in the browser's clock
/// (ms) and CSS pixels, the latest last.
#[derive(Debug, Default)]
struct Track {
    path: Vec<(f64, f32)>,
    /// When the finger lifted, ms (`None` while it is down, or once the lift was taken).
    lifted_ms: Option<f64>,
}

// Natively nothing feeds it (only the web's listeners and the tests do).
#[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
impl Track {
    fn touched(&mut self, t: f64, y: f32) {
        self.path.clear();
        self.path.push((t, y));
        self.lifted_ms = None;
    }

    fn moved(&mut self, t: f64, y: f32) {
        self.path.push((t, y));
        self.path.retain(|s| t - s.0 <= KEEP_MS);
    }

    fn lifted(&mut self, t: f64, y: f32) {
        self.moved(t, y);
        self.lifted_ms = Some(t);
    }

    /// The finger's speed along y as it lifted, CSS pixels per second: over the moves of the
    /// last [`WINDOW_MS`] before the lift; 0 if it lay still that long. `None` before a lift.
    fn lift_speed(&self) -> Option<f32> {
        let lift = self.lifted_ms?;
        let recent: Vec<_> = self
            .path
            .iter()
            .filter(|s| s.0 <= lift && lift - s.0 <= WINDOW_MS)
            .collect();
        let (Some(first), Some(last)) = (recent.first(), recent.last()) else {
            return Some(0.0);
        };
        let dt_ms = last.0 - first.0;
        if dt_ms < 1.0 {
            return Some(0.0);
        }
        Some(((last.1 - first.1) as f64 / dt_ms * 1000.0) as f32)
    }
}

thread_local! {
    /// The page's one primary finger.
    static FINGER: RefCell<Track> = RefCell::new(Track::default());
}

/// The speed along y of the finger that lifted last, CSS pixels per second (the browser's
/// clock); `None` natively, before a lift, or once taken (each lift is taken once).
pub fn take_lift_speed() -> Option<f32> {
    FINGER.with_borrow_mut(|track| {
        let speed = track.lift_speed();
        track.lifted_ms = None;
        speed
    })
}

/// Listens (passively: the page's scrolling is the app's) to the primary finger's pointer
/// events on `canvas`, for [`take_lift_speed`].
///
/// # Errors
/// The browser refused a listener.
#[cfg(target_arch = "wasm32")]
pub fn install(canvas: &web_sys::HtmlCanvasElement) -> Result<(), wasm_bindgen::JsValue> {
    use wasm_bindgen::{closure::Closure, JsCast};
    let options = web_sys::AddEventListenerOptions::new();
    options.set_passive(true);
    for name in ["pointerdown", "pointermove", "pointerup", "pointercancel"] {
        let on_event =
            Closure::<dyn FnMut(web_sys::PointerEvent)>::new(move |e: web_sys::PointerEvent| {
                if e.pointer_type() == "touch" && e.is_primary() {
                    FINGER.with_borrow_mut(|track| record(track, name, &e));
                }
            });
        canvas.add_event_listener_with_callback_and_add_event_listener_options(
            name,
            on_event.as_ref().unchecked_ref(),
            &options,
        )?;
        // The listener lives as long as the page.
        on_event.forget();
    }
    Ok(())
}

/// `e`, a `name` event of the primary finger, on its track: a move with each of the moves
/// coalesced into it.
#[cfg(target_arch = "wasm32")]
fn record(track: &mut Track, name: &str, e: &web_sys::PointerEvent) {
    use wasm_bindgen::JsCast;
    let at = |e: &web_sys::PointerEvent| (e.time_stamp(), e.client_y() as f32);
    let (t, y) = at(e);
    match name {
        "pointerdown" => track.touched(t, y),
        "pointermove" => {
            let coalesced = e.get_coalesced_events();
            if coalesced.length() == 0 {
                track.moved(t, y);
            }
            for c in coalesced.iter() {
                if let Ok(c) = c.dyn_into::<web_sys::PointerEvent>() {
                    let (t, y) = at(&c);
                    track.moved(t, y);
                }
            }
        }
        _ => track.lifted(t, y),
    }
}

#[cfg(test)]
mod tests {
    use super::Track;

    #[test]
    fn the_speed_is_the_last_tenth_of_a_second_before_the_lift() {
        let mut track = Track::default();
        track.touched(0.0, 500.0);
        // 10 px every 15 ms, then the lift at the last move's place.
        for i in 1..=24 {
            track.moved(15.0 * i as f64, 500.0 - 10.0 * i as f32);
        }
        assert_eq!(track.lift_speed(), None);
        track.lifted(361.0, 260.0);
        let speed = track.lift_speed().expect("lifted");
        assert!((speed + 667.0).abs() < 40.0, "{speed}");
    }

    #[test]
    fn a_finger_that_rested_before_lifting_has_no_speed() {
        let mut track = Track::default();
        track.touched(0.0, 500.0);
        track.moved(50.0, 300.0);
        track.lifted(400.0, 300.0);
        assert_eq!(track.lift_speed(), Some(0.0));
    }
}
