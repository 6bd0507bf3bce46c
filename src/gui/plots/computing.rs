//! What a plot says where its data are not there yet: "computing..." over the part of the run
//! a computing run has not reached (or its exact strapdown), or that a cancelled run stopped
//! there; a line at the front of what is computed.

use crate::gui::model::{Coverage, Plotted, S_PER_H};
use eframe::egui::{self, Color32, RichText};
use egui_plot::{LineStyle, PlotPoint, PlotUi, VLine};

/// The colour of the front line and of the text past it.
const PENDING: Color32 = Color32::from_gray(150);

/// The narrowest area (points) the text is put in: a run nearly done leaves a sliver.
const MIN_TEXT_WIDTH_PX: f32 = 70.0;

/// What a plot says where the series stop short of the run: `None` for a whole run.
pub fn pending_text(coverage: Coverage) -> Option<&'static str> {
    match coverage {
        Coverage::Whole => None,
        Coverage::Computing { .. } => Some("computing..."),
        Coverage::Cancelled { .. } => Some("not computed: run cancelled"),
    }
}

/// What a run-wide plot (`phi`, the position error) says past the front of its data: the
/// series' own coverage, or else the exact strapdown's while it computes after the linear run.
pub fn run_pending(plotted: &Plotted) -> (Coverage, Option<&'static str>) {
    match (plotted.coverage, plotted.exact_coverage) {
        (Coverage::Whole, exact @ Coverage::Computing { .. }) => {
            (exact, Some("exact strapdown: computing..."))
        }
        (coverage, _) => (coverage, pending_text(coverage)),
    }
}

/// Inside a run-wide plot (time in hours): a line at the front of what `coverage` holds, and
/// the screen area past it up to the run's end (`duration_s`), where the text goes.
pub fn front(p: &mut PlotUi<'_>, coverage: Coverage, duration_s: f64) -> Option<egui::Rect> {
    let computed_h = coverage.computed_s()? / S_PER_H;
    p.vline(
        VLine::new("computed so far", computed_h)
            .color(crate::gui::theme::ink_in(p.ctx(), PENDING))
            .style(LineStyle::dashed_loose()),
    );
    let frame = *p.transform().frame();
    let bounds = p.plot_bounds();
    let y = bounds.min()[1];
    let left = p.screen_from_plot(PlotPoint::new(computed_h, y)).x;
    let right = p
        .screen_from_plot(PlotPoint::new(duration_s / S_PER_H, y))
        .x;
    let rect = egui::Rect::from_x_y_ranges(
        left.max(frame.left())..=right.min(frame.right()),
        frame.y_range(),
    );
    Some(rect)
}

/// Puts `text` in the middle of `area` (over a plot), if it has the room.
pub fn put_text(ui: &mut egui::Ui, area: Option<egui::Rect>, text: Option<&str>) {
    let (Some(area), Some(text)) = (area, text) else {
        return;
    };
    if area.width() < MIN_TEXT_WIDTH_PX {
        return;
    }
    let size = egui::vec2(area.width().min(220.0), 20.0);
    let at = egui::Rect::from_center_size(area.center(), size);
    ui.put(
        at,
        // On a dark ground: the period plot's corner text lies over its bars.
        egui::Label::new(
            RichText::new(text)
                .color(PENDING)
                .background_color(Color32::from_black_alpha(200)),
        )
        .selectable(false),
    );
}
