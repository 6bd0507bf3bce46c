//! A strip that scrolls sideways inside a scrolled page, on a touch screen.
//!
//! egui's [`egui::ScrollArea`] scrolls on a touch drag (`DragScroll::OnTouch`) by sensing drags
//! over its whole rect, whichever directions it scrolls in; egui's hit test gives a drag to the
//! topmost widget that senses drags, and egui 0.37 hands a drag on to no enclosing area (only
//! the wheel chains). A strip that scrolls sideways inside the phone's scrolled column so took
//! every swipe that started on it, and the vertical part of a swipe went nowhere (issue 16:
//! once a tap or a hover had been on the sensitivity matrix's cells, a swipe from them no
//! longer scrolled the page; before that a swipe got past them only because the area's drag
//! rect is the one of the frame before, which lagged behind a column that had just moved).
//!
//! So, on a touch screen, the strip senses no drag: a swipe that starts on it is the page's,
//! which scrolls by its vertical part, and the strip scrolls by its horizontal part. A tap
//! still reaches the strip's contents. With a mouse it is egui's area (its bar and the wheel).

use eframe::egui;

/// What the strip keeps from the frame before (egui's memory, per strip): where it was, how
/// far it can scroll, and whether the stroke under way began on it.
#[derive(Clone, Copy, Debug)]
struct Last {
    /// The strip's visible rect.
    rect: egui::Rect,
    /// Its largest offset, points (0: everything fits).
    max_offset_x: f32,
    /// Whether the pointer's press of the stroke still down landed on the strip (as it was
    /// then: the page's scroll moves the strip from under a diagonal swipe's start).
    pressed_on: bool,
}

/// The key of [`Last`] in egui's temporary memory, for the strip `area_id`.
fn last_key(area_id: egui::Id) -> egui::Id {
    area_id.with("rins_sideways")
}

/// `area` (a horizontal scroll area) shown in `ui` under the id `id_salt` with `add_contents`,
/// scrolled sideways on a touch screen by the horizontal part of a drag that started on it and
/// that something around it (the page) took. Its contents must not sense drags themselves (as
/// the page's drag would then be theirs).
pub fn show<R>(
    ui: &mut egui::Ui,
    area: egui::ScrollArea,
    id_salt: &str,
    add_contents: impl FnOnce(&mut egui::Ui) -> R,
) -> egui::scroll_area::ScrollAreaOutput<R> {
    let area = area.id_salt(id_salt);
    if !ui.input(|i| i.has_touch_screen()) {
        return area.show(ui, add_contents);
    }
    // egui's own id for the area, as `ScrollArea` makes it from the salt.
    let id = ui.make_persistent_id(egui::IdSalt::new(id_salt));
    let last = ui.data(|d| d.get_temp::<Last>(last_key(id)));
    let mut area = area.scroll_source(egui::scroll_area::ScrollSource {
        drag: egui::scroll_area::DragScroll::Never,
        ..Default::default()
    });
    let (pressed, down, origin) = ui.input(|i| {
        let p = &i.pointer;
        (p.any_pressed(), p.any_down(), p.press_origin())
    });
    let pressed_on = last.is_some_and(|last| {
        if pressed {
            origin.is_some_and(|p| last.rect.contains(p))
        } else {
            last.pressed_on && down
        }
    });
    let drag = last
        .filter(|_| pressed_on)
        .and_then(|last| Some((page_drag_x(ui.ctx(), last.rect)?, last)));
    if let Some((dx, last)) = drag {
        let offset_x = egui::scroll_area::State::load(ui.ctx(), id)
            .map_or(0.0, |state| state.clamped_offset().x);
        // The content follows the finger: a drag to the left shows what is to the right.
        area = area.horizontal_scroll_offset((offset_x - dx).clamp(0.0, last.max_offset_x));
    }
    let output = area.show(ui, add_contents);
    let last = Last {
        rect: output.inner_rect,
        max_offset_x: (output.content_size.x - output.inner_rect.width()).max(0.0),
        pressed_on,
    };
    ui.data_mut(|d| d.insert_temp(last_key(id), last));
    output
}

/// This frame's horizontal motion of a drag that belongs to a widget around the strip in
/// `rect`, points; `None` without one.
fn page_drag_x(ctx: &egui::Context, rect: egui::Rect) -> Option<f32> {
    let dragged = ctx.dragged_id()?;
    let dx = ctx.input(|i| i.pointer.delta().x);
    if dx == 0.0 {
        return None;
    }
    // A widget inside the strip would have its own drag; the page's rect is not inside it.
    let owner = ctx.read_response(dragged)?;
    (!rect.contains_rect(owner.interact_rect)).then_some(dx)
}
