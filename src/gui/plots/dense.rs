//! A series with more samples than the plot has pixel columns (72 h of a dual-axis scheme is
//! thousands of rotation cycles), drawn by [`dense_series`] as the band of its least and largest
//! sample in each column, with the trend inside ([`envelope`](super::envelope)), recomputed for
//! the range in view: zoomed in, the same series is the real curve again.

use super::envelope::{self, decimate, Decimated};
use eframe::egui::Color32;
use egui_plot::{FilledArea, Line, LineStyle, PlotPoints, PlotUi};

/// Pixel columns per envelope column: one, the finest the screen shows.
pub const ENVELOPE_COLUMN_PX: f64 = 1.0;
/// Opacity of an envelope's band: light, so that the bands of three components overlap
/// readably and the trend line inside stands out.
pub const BAND_ALPHA: f32 = 0.28;

/// How [`dense_series`] draws a series.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeriesStyle {
    /// The line's (and the band's) colour.
    pub color: Color32,
    /// The line's width, points.
    pub width: f32,
    /// A dashed line (the companions of the solid ones).
    pub dashed: bool,
    /// The band's opacity, 0 ..= 1 ([`BAND_ALPHA`]; 0: the trend line alone).
    pub band_alpha: f32,
}

impl SeriesStyle {
    /// A solid line of `color`.
    pub fn solid(color: Color32, width: f32) -> Self {
        Self {
            color,
            width,
            dashed: false,
            band_alpha: BAND_ALPHA,
        }
    }

    /// A dashed line of `color`, without a band: a companion drawn beside a solid line whose
    /// band already shows the swing (three more bands over three would hide every line).
    pub fn dashed(color: Color32, width: f32) -> Self {
        Self {
            color,
            width,
            dashed: true,
            band_alpha: 0.0,
        }
    }

    fn line<'a>(&self, name: &str, points: PlotPoints<'a>) -> Line<'a> {
        let line = Line::new(name, points).color(self.color).width(self.width);
        if self.dashed {
            line.style(LineStyle::dashed_loose())
        } else {
            line
        }
    }
}

/// The x range a plot shows this frame, and its x units per pixel: the last frame's bounds, or
/// the data's extent while the x axis follows the data (the first frame has no bounds yet).
fn view_x(p: &PlotUi<'_>, points: &[[f64; 2]]) -> Option<((f64, f64), f64)> {
    let frame_px = f64::from(p.transform().frame().width());
    let bounds = p.plot_bounds();
    let (lo, hi) = if p.auto_bounds().x || !bounds.is_valid_x() {
        points.iter().map(|q| q[0]).filter(|x| x.is_finite()).fold(
            None,
            |acc: Option<(f64, f64)>, x| match acc {
                None => Some((x, x)),
                Some((a, b)) => Some((a.min(x), b.max(x))),
            },
        )?
    } else {
        (bounds.min()[0], bounds.max()[0])
    };
    (hi > lo && frame_px >= 1.0).then(|| ((lo, hi), (hi - lo) / frame_px))
}

/// Draws `points` (`[x, y]`, x ascending) into a plot: as a line where it has at most
/// [`envelope::DENSE_SAMPLES_PER_COLUMN`] samples per pixel column in view, else as the band of
/// the least and largest sample over a window `trend_window` long in x around each column
/// (light, the series' colour) with the trend inside, the mean over the same window: over a
/// rotation cycle the band is the swing within the cycle and the mean averages it out (0: each
/// column's own). `None`: always a line (a static IMU's series are smooth, nothing swings
/// within a pixel). Returns whether it drew the band.
pub fn dense_series(
    p: &mut PlotUi<'_>,
    name: &str,
    points: &[[f64; 2]],
    style: SeriesStyle,
    trend_window: Option<f64>,
) -> bool {
    // The series' hue, dark enough for a light theme's plot.
    let style = SeriesStyle {
        color: crate::gui::theme::ink_in(p.ctx(), style.color),
        ..style
    };
    let Some(trend_window) = trend_window else {
        let line: PlotPoints<'_> = points.iter().copied().collect();
        p.line(style.line(name, line));
        return false;
    };
    let columns = view_x(p, points).and_then(|((lo, hi), per_px)| {
        let width = per_px * ENVELOPE_COLUMN_PX;
        // A view's width either side too: a pan shows data at its edge before the next frame
        // decimates for the new range.
        let span = hi - lo;
        match decimate(points, (lo - span, hi + span), width) {
            Decimated::Envelope(columns) => Some((columns, width)),
            Decimated::Line(_) => None,
        }
    });
    let Some((columns, width)) = columns else {
        let line: PlotPoints<'_> = points.iter().copied().collect();
        p.line(style.line(name, line));
        return false;
    };
    let window_columns = if trend_window.is_finite() && trend_window > 0.0 {
        (trend_window / width).min(envelope::MAX_COLUMNS as f64)
    } else {
        0.0
    };
    let fill = style.color.gamma_multiply(style.band_alpha);
    for run in envelope::runs(&columns) {
        if style.band_alpha > 0.0 {
            let (xs, lo, hi) = envelope::band(run, window_columns);
            p.add(
                FilledArea::new(format!("{name}: least to largest"), &xs, &lo, &hi)
                    .fill_color(fill)
                    .allow_hover(false),
            );
        }
        let trend: PlotPoints<'_> = envelope::trend(run, window_columns).into_iter().collect();
        p.line(style.line(name, trend));
    }
    true
}
