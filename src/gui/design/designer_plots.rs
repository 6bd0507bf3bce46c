//! The trade-offs of the scheme search: every scheme evaluated as a point of error against
//! gimbal travel and against period, the fronts (no scheme beats them on both), the presets in
//! their colours and the best scheme marked.

use super::designer_results::found_color;
use super::palette::scheme_color;
use crate::design::optimise::objective::Evaluated;
use crate::design::optimise::space::Shape;
use crate::design::optimise::stepped::SteppedSearch;
use crate::design::SchemeChoice;
use crate::gui::format::format_m;
use crate::gui::plots;
use crate::gui::theme::ink_in;
use eframe::egui::{self, Color32};
use egui_plot::{Legend, Line, MarkerShape, PlotPoints, Points};

/// The error axis's floor, m (log scale).
const FLOOR_M: f64 = 1e-3;

/// Which trade-off a plot shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Against {
    /// The gimbal travel, outer + inner, deg.
    Travel,
    /// The period, s.
    Period,
}

impl Against {
    /// The x value of a scheme of `shape`.
    pub fn x(self, shape: &Shape) -> f64 {
        match self {
            Against::Travel => shape.travel_deg.outer + shape.travel_deg.inner,
            Against::Period => shape.period_s,
        }
    }

    fn axis_label(self) -> &'static str {
        match self {
            Against::Travel => "gimbal travel, outer + inner (deg)",
            Against::Period => "period (s)",
        }
    }

    fn id(self) -> &'static str {
        match self {
            Against::Travel => "designer_pareto_travel",
            Against::Period => "designer_pareto_period",
        }
    }
}

/// A point `[x, log10 error]` of `e` for `against`.
fn point(against: Against, e: &Evaluated) -> [f64; 2] {
    [
        against.x(&e.shape),
        e.max_position_error_m_rms.max(FLOOR_M).log10(),
    ]
}

/// The two trade-off plots, side by side when there is room.
pub(super) fn pareto_ui(ui: &mut egui::Ui, search: &SteppedSearch) {
    if search.best().is_none() {
        return;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(
            egui::RichText::new("Trade-offs: error against gimbal travel and against period")
                .strong(),
        )
        .on_hover_text(
            "Every scheme evaluated (grey), the fronts no other scheme beats on both the error \
             and the travel, or the error and the period (a longer period turns the gimbals less \
             often), the presets in their colours, and the found scheme (the large diamond).",
        );
        ui.weak(format!(
            "presets: squares in their colours, a cross where it breaks the constraints; \
             schemes over {ZOOM:.0}x the best are above the top"
        ));
    });
    let wide = ui.available_width() > 760.0;
    let width = if wide {
        (ui.available_width() - 12.0) / 2.0
    } else {
        ui.available_width()
    };
    let height = 250.0_f32;
    if wide {
        ui.horizontal(|ui| {
            pareto_plot(ui, search, Against::Travel, width, height);
            pareto_plot(ui, search, Against::Period, width, height);
        });
    } else {
        pareto_plot(ui, search, Against::Travel, width, height);
        pareto_plot(ui, search, Against::Period, width, height);
    }
}

/// Schemes more than this many times worse than the best are above the plots' top: the
/// trade-offs that matter are near the best, and a one-way turn's error is decades above.
pub const ZOOM: f64 = 30.0;

/// The error range the plots show, `log10` m: the best and every preset within [`ZOOM`] of it,
/// with a margin.
pub fn error_range(search: &SteppedSearch) -> Option<(f64, f64)> {
    let best = search.best()?.max_position_error_m_rms.max(FLOOR_M);
    let top = search
        .presets()
        .unwrap_or_default()
        .iter()
        .map(|p| p.max_position_error_m_rms)
        .filter(|v| *v <= ZOOM * best)
        .fold(3.0 * best, f64::max);
    Some(((best / 1.6).log10(), (top * 1.6).log10()))
}

/// One trade-off plot.
fn pareto_plot(
    ui: &mut egui::Ui,
    search: &SteppedSearch,
    against: Against,
    width: f32,
    height: f32,
) {
    let y_axis = plots::y_axis("largest rms position error (log)")
        .formatter(|mark, _| format_m(10f64.powf(mark.value)));
    let plot = plots::plot(against.id(), width, height, false)
        .custom_x_axes(vec![plots::x_axis(against.axis_label(), false)])
        .custom_y_axes(vec![y_axis])
        .legend(Legend::default().position(egui_plot::Corner::RightTop))
        .include_x(0.0);
    let plot = match error_range(search) {
        Some((lo, hi)) => plot.default_y_bounds(lo, hi),
        None => plot,
    };
    plot.show(ui, |p| {
        let all: Vec<[f64; 2]> = search
            .evaluated()
            .iter()
            .map(|e| point(against, e))
            .collect();
        p.points(
            Points::new("evaluated", PlotPoints::from(all))
                .color(ink_in(p.ctx(), Color32::from_gray(120)))
                .radius(1.8),
        );
        let mut front: Vec<[f64; 2]> = search
            .pareto()
            .iter()
            .filter(|(_, f)| match against {
                Against::Travel => f.travel,
                Against::Period => f.period,
            })
            .map(|(e, _)| point(against, e))
            .collect();
        front.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let front_color = ink_in(p.ctx(), Color32::from_rgb(240, 150, 90));
        p.line(
            Line::new("front", PlotPoints::from(front.clone()))
                .color(front_color)
                .width(1.2),
        );
        p.points(
            Points::new("front", PlotPoints::from(front))
                .color(front_color)
                .radius(3.0),
        );
        for pr in search.presets().unwrap_or_default() {
            let y = pr.max_position_error_m_rms.max(FLOOR_M).log10();
            let color = scheme_color(SchemeChoice::Preset(pr.preset));
            let shape = if pr.feasible {
                MarkerShape::Square
            } else {
                MarkerShape::Cross
            };
            p.points(
                // Unnamed, out of the legend: the presets' chart above names their colours.
                Points::new("", vec![[against.x(&pr.shape), y]])
                    .color(ink_in(p.ctx(), color))
                    .shape(shape)
                    .filled(true)
                    .radius(4.5),
            );
        }
        if let Some(best) = search.best() {
            p.points(
                Points::new("found", vec![point(against, best)])
                    .color(ink_in(p.ctx(), found_color()))
                    .shape(MarkerShape::Diamond)
                    .filled(true)
                    .radius(7.0),
            );
        }
    });
}
