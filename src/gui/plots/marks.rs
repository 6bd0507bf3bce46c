//! The lesson's numbers on the plots (the presenting mode): each figure of the open lesson
//! that quotes a plotted value ([`crate::gui::lessons::Mark`]) as a labelled ring at the value
//! the text quotes, on the plot it refers to. [`lesson_marks`] gives them as plain data, in
//! the plots' own units, so that a test checks each against the curve without drawing.

use super::periods::bar_x;
use super::ENU_LIGHT;
use crate::gui::format::position_unit;
use crate::gui::lessons::{Lesson, Mark};
use crate::gui::model::Plotted;
use eframe::egui::{self, Color32};
use egui_plot::{MarkerShape, PlotPoint, PlotUi, Points, Text};

/// The marks' colour: white, apart from the components' colours and the yellow cursor.
pub const MARK: Color32 = Color32::from_rgb(255, 255, 255);

/// Which plot a mark is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkedPlot {
    /// The accumulation per period.
    Periods,
    /// `phi` and the paper's `∫ε^n dt`.
    Angles,
    /// The position error.
    Position,
}

/// One of the lesson's numbers on a plot, in the plot's own coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotMark {
    /// The plot it is on.
    pub plot: MarkedPlot,
    /// The figure's name in the lesson.
    pub figure: &'static str,
    /// Where on the plot's x axis: the period number (at its bar), or hours.
    pub x: f64,
    /// The value the text quotes, in the plot's unit (arcsec, or the position plot's m or
    /// nmi).
    pub y: f64,
    /// What the label says: the number as the text shows it, with its unit (and the
    /// component, E N U, of an angle).
    pub text: String,
    /// The ring's colour: the component's, white for the position.
    pub color: Color32,
}

/// The position plot's unit and metres in one, as the plot picks it for `plotted`.
pub fn position_scale(plotted: &Plotted) -> (&'static str, f64) {
    let peak_m = plotted
        .position_error_m
        .iter()
        .map(|v| v[1])
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    position_unit(peak_m)
}

/// The marks of `lesson`'s figures on the plots of `plotted` (its own run).
pub fn lesson_marks(lesson: &Lesson, plotted: &Plotted) -> Vec<PlotMark> {
    let (unit, m_per_unit) = position_scale(plotted);
    lesson
        .figures
        .iter()
        .filter_map(|f| {
            let value = f.value();
            let angle = |c: usize| format!("{}: {}\"", ["E", "N", "U"][c.min(2)], f.shown);
            let (plot, x, y, text) = match f.mark? {
                Mark::Period { component, period } => {
                    let x = bar_x(plotted, period as f64, component);
                    (MarkedPlot::Periods, x, value, angle(component))
                }
                Mark::Accumulated { component, t_h } => {
                    (MarkedPlot::Angles, t_h, value, angle(component))
                }
                Mark::Position { t_h, unit: length } => {
                    let y = value * length.metres() / m_per_unit;
                    let text = if length.symbol() == unit || unit == "m" {
                        format!("{} {}", f.shown, length.symbol())
                    } else {
                        format!("{} {} = {:.1} {unit}", f.shown, length.symbol(), y)
                    };
                    (MarkedPlot::Position, t_h, y, text)
                }
            };
            let color = match f.mark? {
                Mark::Period { component, .. } | Mark::Accumulated { component, .. } => {
                    ENU_LIGHT[component.min(2)]
                }
                Mark::Position { .. } => MARK,
            };
            Some(PlotMark {
                plot,
                figure: f.name,
                x,
                y,
                text,
                color,
            })
        })
        .collect()
}

/// The heights a plot includes so that the rings of its marks among `marks` are not cut by
/// its edge: a little beyond each mark (a mark at the end of a curve is at its extreme).
pub fn room_for_marks(marks: &[PlotMark], plot: MarkedPlot) -> Vec<f64> {
    marks
        .iter()
        .filter(|m| m.plot == plot)
        .map(|m| m.y * 1.15)
        .collect()
}

/// Draws the marks of `plot` among `marks`: a ring at each point, its label beside it on the
/// side of the plot's middle (never off the plot's edge), on the other side of the point from
/// an earlier mark's label close by.
pub fn draw_marks(p: &mut PlotUi<'_>, marks: &[PlotMark], plot: MarkedPlot) {
    let bounds = p.plot_bounds();
    let (lo, hi) = (bounds.min(), bounds.max());
    let (mid_x, mid_y) = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]));
    let close = |a: &PlotMark, b: &PlotMark| {
        (a.x - b.x).abs() < 0.1 * (hi[0] - lo[0]) && (a.y - b.y).abs() < 0.2 * (hi[1] - lo[1])
    };
    let on_plot: Vec<&PlotMark> = marks.iter().filter(|m| m.plot == plot).collect();
    for (i, m) in on_plot.iter().enumerate() {
        p.points(
            Points::new(m.figure, vec![[m.x, m.y]])
                .shape(MarkerShape::Circle)
                .filled(false)
                .radius(7.0)
                .color(crate::gui::theme::ink_in(p.ctx(), m.color))
                .allow_hover(false),
        );
        let crowded = on_plot[..i].iter().any(|e| close(e, m));
        let anchor = match (m.x > mid_x, (m.y > mid_y) != crowded) {
            (true, true) => egui::Align2::RIGHT_TOP,
            (true, false) => egui::Align2::RIGHT_BOTTOM,
            (false, true) => egui::Align2::LEFT_TOP,
            (false, false) => egui::Align2::LEFT_BOTTOM,
        };
        // White on a dark box in either theme: it lies over the plot's lines.
        let label = egui::RichText::new(format!(" {} ", m.text))
            .strong()
            .color(MARK)
            .background_color(Color32::from_black_alpha(190));
        p.text(
            Text::new(m.figure, PlotPoint::new(m.x, m.y), label)
                .anchor(anchor)
                .allow_hover(false),
        );
    }
}
