//! The time cursor every plot draws, and the time a click on a plot asks for.

use eframe::egui::Color32;
use egui_plot::{LineStyle, PlotUi, VLine};

/// The cursor's colour.
pub const CURSOR: Color32 = Color32::from_rgb(250, 220, 90);

/// Draws the time cursor at `cursor_x` (none: no cursor) and gives the time (s) a click on the
/// plot asks for, `x_to_s` turning the plot's x into seconds: every plot does both.
pub fn time_cursor(
    p: &mut PlotUi<'_>,
    cursor_x: Option<f64>,
    x_to_s: impl Fn(f64) -> f64,
) -> Option<f64> {
    if let Some(x) = cursor_x {
        p.vline(
            VLine::new("", x)
                .color(crate::gui::theme::ink_in(p.ctx(), CURSOR))
                .style(LineStyle::dashed_dense()),
        );
    }
    p.response()
        .clicked()
        .then(|| p.pointer_coordinate())
        .flatten()
        .map(|c| x_to_s(c.x))
}
