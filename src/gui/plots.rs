//! The plots: `eps^n` over a few periods, the accumulation per period beside eq. (17), and the
//! navigation error over the run. The run-wide plots share their time axis; every plot draws a
//! cursor at the current time, and a click on a plot moves the time there.
//!
//! Every axis always shows numbers: egui_plot's default grid steps by powers of ten and hides
//! the labels of a step closer than its label spacing, so a range like `-54.6 .. 0` on a short
//! plot showed only `0`. [`tick_marks`] picks 1-2-5 steps that leave room for a label instead,
//! and [`tick_label`] gives each the decimals its step needs. Legends are drawn above the plots
//! (never over the data) and show each line's dash.
//!
//! A series with more samples than the plot has pixel columns (72 h of a dual-axis scheme is
//! thousands of rotation cycles) is drawn by [`dense_series`] as the band of its least and
//! largest sample in each column, with the trend inside ([`envelope`]), recomputed for the range
//! in view: zoomed in, the same series is the real curve again.

pub mod envelope;

use super::model::{Plotted, M_PER_NMI, S_PER_H};
use eframe::egui::{self, Color32, Stroke};
use egui_plot::{
    AxisHints, Bar, BarChart, FilledArea, GridInput, GridMark, HLine, HPlacement, Line, LineStyle,
    Plot, PlotPoints, PlotUi, VLine,
};
use envelope::{decimate, Decimated};

/// Component colours, E N U: red, green, blue.
pub const ENU_COLORS: [Color32; 3] = [
    Color32::from_rgb(235, 95, 90),
    Color32::from_rgb(95, 205, 95),
    Color32::from_rgb(95, 150, 245),
];
/// The lighter shades of [`ENU_COLORS`] for the dashed companions of the solid lines (`int
/// eps^n dt` beside `phi`, eq. (17) beside the bars): the same hue, told apart by shade and
/// dash.
pub const ENU_LIGHT: [Color32; 3] = [
    Color32::from_rgb(250, 175, 170),
    Color32::from_rgb(175, 240, 175),
    Color32::from_rgb(170, 205, 255),
];
const CURSOR: Color32 = Color32::from_rgb(250, 220, 90);
const POSITION: Color32 = Color32::from_rgb(230, 170, 80);
const ENU: [&str; 3] = ["E", "N", "U"];

/// Least distance between two labelled ticks of an x axis, points (labels can be 7 digits).
pub const X_LABEL_PX: f64 = 90.0;
/// Least distance between two labelled ticks of a y axis, points (one line of text).
pub const Y_LABEL_PX: f64 = 36.0;
/// egui_plot's `grid_spacing().min`, points: its `base_step_size` is this many points of value.
const GRID_MIN_PX: f64 = 8.0;
/// How much closer than the preferred spacing labels may come to keep two on an axis.
const LABEL_SQUEEZE: f64 = 0.6;
/// Minor grid lines between two labelled ticks.
const MINOR_PER_MAJOR: i64 = 5;
/// Most grid marks one axis returns (a guard against a degenerate range).
const MAX_MARKS: usize = 2000;

/// The smallest step of the 1-2-5 sequence (times a power of ten) at least `raw`.
pub fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let power = 10f64.powf(raw.log10().floor());
    for m in [1.0, 2.0, 5.0, 10.0] {
        let step = m * power;
        // A relative margin: 0.2 must not become 0.5 because of rounding in log10.
        if step >= raw * (1.0 - 1e-9) {
            return step;
        }
    }
    10.0 * power
}

/// Grid marks for one axis: labelled ticks on a 1-2-5 step at least `label_px` points apart
/// (integers only when `integer`, e.g. period numbers), and minor lines between them.
pub fn tick_marks(input: GridInput, label_px: f64, integer: bool) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    let value_per_px = input.base_step_size / GRID_MIN_PX;
    if !(lo.is_finite() && hi.is_finite() && hi > lo && value_per_px > 0.0) {
        return Vec::new();
    }
    let mut major = nice_step(value_per_px * label_px);
    // At least two labels inside the range: a smaller step while its labels stay apart by
    // LABEL_SQUEEZE of `label_px` (still above the axes' `label_spacing` minimum, so drawn).
    let labels_inside = |step: f64| ((hi / step).floor() - (lo / step).ceil() + 1.0).max(0.0);
    while labels_inside(major) < 2.0 {
        let smaller = smaller_nice_step(major);
        if smaller / value_per_px < label_px * LABEL_SQUEEZE || (integer && smaller < 1.0) {
            break;
        }
        major = smaller;
    }
    if integer {
        major = major.max(1.0);
    }
    let minor = major / MINOR_PER_MAJOR as f64;
    let first = (lo / minor).ceil() as i64;
    let last = (hi / minor).floor() as i64;
    if last < first || (last - first) as usize > MAX_MARKS {
        return Vec::new();
    }
    (first..=last)
        .map(|k| {
            let is_major = k.rem_euclid(MINOR_PER_MAJOR) == 0;
            GridMark {
                // k * minor, not a running sum: no drift, and 0 is exactly 0.
                value: if is_major {
                    (k / MINOR_PER_MAJOR) as f64 * major
                } else {
                    k as f64 * minor
                },
                step_size: if is_major { major } else { minor },
            }
        })
        .collect()
}

/// The 1-2-5 step just below `step` (`step` itself one of them).
fn smaller_nice_step(step: f64) -> f64 {
    let power = 10f64.powf(step.log10().floor());
    let mantissa = (step / power).round();
    if mantissa >= 5.0 {
        2.0 * power
    } else if mantissa >= 2.0 {
        power
    } else {
        0.5 * power
    }
}

/// A tick's label: as many decimals as its step needs (`0.02` for a step of 0.01, `20` for a
/// step of 10), scientific for tiny steps.
pub fn tick_label(value: f64, step: f64) -> String {
    if !(step.is_finite() && step > 0.0) {
        return format!("{value}");
    }
    // -0 and rounding noise at zero read as 0.
    let value = if value.abs() < step * 1e-6 {
        0.0
    } else {
        value
    };
    let decimals = (-(step * (1.0 + 1e-9)).log10().floor()).max(0.0) as usize;
    if decimals > 6 {
        format!("{value:.1e}")
    } else {
        format!("{value:.decimals$}")
    }
}

/// An x axis with readable ticks.
pub fn x_axis(label: &str, integer: bool) -> AxisHints<'static> {
    AxisHints::new_x()
        .label(label.to_owned())
        .formatter(|mark, _| tick_label(mark.value, mark.step_size))
        .label_spacing(40.0..=60.0)
        .min_thickness(if integer { 14.0 } else { 16.0 })
}

/// A y axis with readable ticks.
pub fn y_axis(label: &str) -> AxisHints<'static> {
    AxisHints::new_y()
        .label(label.to_owned())
        .formatter(|mark, _| tick_label(mark.value, mark.step_size))
        .label_spacing(20.0..=30.0)
}

/// A plot with readable ticks on both axes (period numbers on x when `integer_x`).
pub fn plot(id: &str, width: f32, height: f32, integer_x: bool) -> Plot<'static> {
    Plot::new(id)
        .width(width)
        .height(height)
        .x_grid_spacer(move |input| tick_marks(input, X_LABEL_PX, integer_x))
        .y_grid_spacer(|input| tick_marks(input, Y_LABEL_PX, false))
        .allow_scroll(false)
}

/// How a line of a legend is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Dash {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
    /// A bar of a bar chart.
    Bar,
    /// An envelope's band with its trend line.
    Band,
}

/// One entry of a [`legend_row`]: a sample in each of `colors` side by side (one colour per
/// component when an entry stands for three lines), and its text.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    /// The sample's colours, left to right.
    pub colors: Vec<Color32>,
    /// How the sample is drawn.
    pub dash: Dash,
    /// The entry's text.
    pub text: String,
    /// What the entry means, on hover.
    pub hover: Option<String>,
}

impl LegendEntry {
    /// An entry of one colour.
    pub fn new(color: Color32, dash: Dash, text: impl Into<String>) -> Self {
        Self {
            colors: vec![color],
            dash,
            text: text.into(),
            hover: None,
        }
    }

    /// An entry for three lines at once, one sample per colour.
    pub fn many(colors: &[Color32], dash: Dash, text: impl Into<String>) -> Self {
        Self {
            colors: colors.to_vec(),
            dash,
            text: text.into(),
            hover: None,
        }
    }

    /// With a hover text.
    pub fn hover(mut self, text: impl Into<String>) -> Self {
        self.hover = Some(text.into());
        self
    }

    /// The entry that explains an envelope's band, in `color`.
    pub fn band(color: Color32) -> Self {
        Self::new(color, Dash::Band, BAND_LEGEND).hover(BAND_TOOLTIP)
    }
}

/// A legend above a plot (it must never cover the data): a sample of each line, dash and all.
/// An entry wraps to the next line as a whole, never between its sample and its text.
pub fn legend_row(ui: &mut egui::Ui, entries: &[LegendEntry]) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        let font = egui::TextStyle::Small.resolve(ui.style());
        let left = ui.max_rect().left();
        for entry in entries {
            // An entry that does not fit the rest of the line starts the next one (an entry
            // longer than a whole line wraps its text instead).
            let text_w = ui
                .painter()
                .layout_no_wrap(entry.text.clone(), font.clone(), Color32::WHITE)
                .size()
                .x;
            // The sample, the spacing either side of the text and the space after it.
            let width = sample_width(entry) + 3.0 * 4.0 + 6.0 + text_w;
            let fits_a_line = width <= ui.max_rect().width();
            if width > ui.available_width() && ui.cursor().left() > left + 1.0 {
                ui.end_row();
            }
            // The sample and the text as two widgets of the wrapping row (a nested layout in
            // a wrapping one takes the row's whole height); the check above keeps them on
            // one line.
            legend_sample(ui, entry);
            let mode = if fits_a_line {
                egui::TextWrapMode::Extend
            } else {
                egui::TextWrapMode::Wrap
            };
            let label =
                ui.add(egui::Label::new(egui::RichText::new(&entry.text).small()).wrap_mode(mode));
            if let Some(hover) = &entry.hover {
                label.on_hover_text(hover);
            }
            ui.add_space(6.0);
        }
    });
}

/// A legend sample's width: 22 points for one colour, 12 for each of several.
fn sample_width(entry: &LegendEntry) -> f32 {
    match entry.colors.len() {
        0 | 1 => 22.0,
        n => 12.0 * n as f32,
    }
}

/// The sample of a legend entry: 22 points wide for one colour, 12 more for each other.
fn legend_sample(ui: &mut egui::Ui, entry: &LegendEntry) {
    let n = entry.colors.len().max(1);
    let each = sample_width(entry) / n as f32;
    let (rect, _) =
        ui.allocate_exact_size(egui::vec2(sample_width(entry), 12.0), egui::Sense::hover());
    let painter = ui.painter();
    for (i, color) in entry.colors.iter().enumerate() {
        let left = rect.left() + each * i as f32;
        let part = egui::Rect::from_min_size(
            egui::pos2(left, rect.top()),
            egui::vec2(each - if n > 1 { 2.0 } else { 0.0 }, rect.height()),
        );
        let y = part.center().y;
        let (a, b) = (egui::pos2(part.left(), y), egui::pos2(part.right(), y));
        match entry.dash {
            Dash::Solid => {
                painter.line_segment([a, b], Stroke::new(2.0, *color));
            }
            Dash::Dashed => {
                painter.extend(egui::Shape::dashed_line(
                    &[a, b],
                    Stroke::new(2.0, *color),
                    4.0,
                    3.0,
                ));
            }
            Dash::Bar => {
                painter.rect_filled(part.shrink2(egui::vec2(3.0, 1.0)), 1.0, *color);
            }
            Dash::Band => {
                painter.rect_filled(part, 1.0, color.gamma_multiply(BAND_ALPHA * 1.5));
                painter.line_segment([a, b], Stroke::new(1.5, *color));
            }
        }
    }
}

/// The legend's words for an envelope: what the band and the line inside it are.
pub const BAND_LEGEND: &str = "band: swing, line: mean";

/// What [`BAND_LEGEND`] means, on hover.
pub const BAND_TOOLTIP: &str = "The run has more samples than the plot has pixels: each pixel \
    column shows the least to the largest value over two scheme periods around it (the swing \
    within a period) and the line their mean (the trend from period to period). Zoom in (drag \
    a box with the right button, or Ctrl + wheel) to see the curve itself.";

/// The time axis of the run-wide plots, in hours; where the plot drew an envelope its label
/// says what the band and the line are (there, not in the legend above: no extra line of
/// height on a small window).
fn hours_axis(band: bool) -> AxisHints<'static> {
    if band {
        x_axis(&format!("t (h) · {BAND_LEGEND}"), false)
    } else {
        x_axis("t (h)", false)
    }
}

/// Whether a plot drew an envelope last frame (its axis label, made before the plot draws,
/// says so this frame: one frame late at worst, when a zoom crosses the threshold).
fn band_drawn(ui: &egui::Ui, id: egui::Id) -> bool {
    ui.data(|d| d.get_temp::<bool>(id)).unwrap_or(false)
}

fn set_band_drawn(ui: &egui::Ui, id: egui::Id, drawn: bool) {
    ui.data_mut(|d| d.insert_temp(id, drawn));
}

/// Component `c` (0 E, 1 N, 2 U) of `[t, E, N, U]` rows as `[t, value]`.
fn component(points: &[[f64; 4]], c: usize) -> Vec<[f64; 2]> {
    points.iter().map(|p| [p[0], p[c + 1]]).collect()
}

fn series(points: &[[f64; 4]], c: usize) -> PlotPoints<'static> {
    points.iter().map(|p| [p[0], p[c + 1]]).collect()
}

/// Pixel columns per envelope column: one, the finest the screen shows.
pub const ENVELOPE_COLUMN_PX: f64 = 1.0;
/// Opacity of an envelope's band: light, so that the bands of three components overlap
/// readably and the trend line inside stands out.
pub const BAND_ALPHA: f32 = 0.28;

/// Scheme periods in the window of the run-wide plots' envelopes.
pub const ENVELOPE_PERIODS: f64 = 2.0;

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

/// A staircase: each period's value held across the period, so it reads as steps.
fn steps(points: &[[f64; 4]], c: usize, stride: usize) -> PlotPoints<'static> {
    let half = 0.5 * stride as f64;
    points
        .iter()
        .flat_map(|p| [[p[0] - half, p[c + 1]], [p[0] + half, p[c + 1]]])
        .collect()
}

/// An English ordinal: `1st`, `2nd`, `3rd`, `4th`, `11th`, `12th`, `13th`, `21st`, `29th`.
pub fn ordinal(n: usize) -> String {
    let suffix = match (n % 10, n % 100) {
        (_, 11..=13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

/// The smallest half-span of the period plot's y axis, arcsec.
const MIN_PERIOD_SPAN_ARCSEC: f64 = 1e-5;

/// The unit the position plot uses: metres below a nautical mile, nautical miles above, so
/// that the ticks are round numbers of the unit shown.
pub fn position_unit(peak_m: f64) -> (&'static str, f64) {
    if peak_m.is_finite() && peak_m >= M_PER_NMI {
        ("nmi", M_PER_NMI)
    } else {
        ("m", 1.0)
    }
}

/// What [`plots_ui`] reports back.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlotsOutcome {
    /// A time (s) the user clicked, if any.
    pub clicked_s: Option<f64>,
    /// Whether the `eps^n` plot was panned or zoomed away from the cursor's window.
    pub eps_detached: bool,
    /// The user asked the `eps^n` plot to follow the cursor again.
    pub follow_requested: bool,
}

/// Draws the four plots in `ui`, two by two, or one per row when `one_column`.
/// `follow_eps` puts the `eps^n` plot back on the cursor's window (on Play, or when the window
/// moved) after a drag or zoom detached it.
pub fn plots_ui(
    ui: &mut egui::Ui,
    plotted: &Plotted,
    t_s: f64,
    duration_s: f64,
    follow_eps: bool,
    one_column: bool,
) -> PlotsOutcome {
    let mut out = PlotsOutcome::default();
    let link = egui::Id::unique("run_time_axis");
    let spacing = ui.spacing().item_spacing;
    let legend_h = 20.0;
    let (width, height) = if one_column {
        (ui.available_width().max(120.0), 220.0)
    } else {
        (
            ((ui.available_width() - spacing.x) / 2.0).max(120.0),
            ((ui.available_height() - spacing.y) / 2.0 - legend_h).max(100.0),
        )
    };
    let t_h = t_s / S_PER_H;
    // An envelope's window: two scheme periods. Whole periods, so that the mean averages the
    // swing within a period out; two, because the run's samples catch only some of a period's
    // stops (2000 samples over 72 h are one every 130 s) and a window of one would leave the
    // band's height to chance. A static IMU's series are smooth lines.
    let cycle_h = (plotted.rotates && plotted.period_s > 0.0)
        .then(|| ENVELOPE_PERIODS * plotted.period_s / S_PER_H);
    let row = |ui: &mut egui::Ui, add: &mut dyn FnMut(&mut egui::Ui)| {
        if one_column {
            add(ui);
        } else {
            ui.horizontal_top(|ui| add(ui));
        }
    };
    let cell = |ui: &mut egui::Ui, add: &mut dyn FnMut(&mut egui::Ui)| {
        ui.allocate_ui_with_layout(
            egui::vec2(width, height + legend_h),
            egui::Layout::top_down(egui::Align::Min),
            |ui| {
                ui.set_width(width);
                add(ui)
            },
        );
    };

    row(ui, &mut |ui| {
        cell(ui, &mut |ui| {
            // eps^n over the window, time in s.
            let entries: Vec<_> = (0..3)
                .map(|c| LegendEntry::new(ENU_COLORS[c], Dash::Solid, format!("ε_{}", ENU[c])))
                .collect();
            legend_row(ui, &entries);
            // Zero and the data's extremes in view: a constant drift (a bias on a static IMU)
            // must read as its value, not as a line in a range egui picks for a flat series.
            let (eps_lo, eps_hi) = plotted
                .eps_n_deg_h
                .iter()
                .flat_map(|v| v[1..].iter().copied())
                .filter(|v| v.is_finite())
                .fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
            let resp = plot("plot_eps", width, ui.available_height().max(80.0), false)
                .include_y(eps_lo * 1.1)
                .include_y(eps_hi * 1.1)
                .custom_x_axes(vec![x_axis("t (s)", false)])
                .custom_y_axes(vec![y_axis("ε^n (°/h)")])
                .show(ui, |p| {
                    if follow_eps {
                        p.set_auto_bounds(true);
                    }
                    for c in 0..3 {
                        p.line(
                            Line::new(
                                format!("ε_{} (°/h)", ENU[c]),
                                series(&plotted.eps_n_deg_h, c),
                            )
                            .color(ENU_COLORS[c]),
                        );
                    }
                    p.vline(
                        VLine::new("", t_s)
                            .color(CURSOR)
                            .style(LineStyle::dashed_dense()),
                    );
                    let clicked = p
                        .response()
                        .clicked()
                        .then(|| p.pointer_coordinate())
                        .flatten()
                        .map(|c| c.x);
                    (clicked, !p.auto_bounds().any())
                });
            out.clicked_s = out.clicked_s.or(resp.inner.0);
            out.eps_detached = resp.inner.1;
            if out.eps_detached {
                // Say the view left the cursor, with the way back, over the plot's corner.
                let r = resp.response.rect;
                let size = egui::vec2(250.0f32.min(r.width() - 8.0), 18.0);
                let at =
                    egui::Rect::from_min_size(r.right_top() + egui::vec2(-size.x - 4.0, 4.0), size);
                let button = egui::Button::new(
                    egui::RichText::new("view detached from the cursor: follow")
                        .small()
                        .color(CURSOR),
                );
                if ui
                    .put(at, button)
                    .on_hover_text(
                        "The plot was dragged or zoomed away from the current time. Click \
                         (or Play, or double-click the plot) to follow the cursor again.",
                    )
                    .clicked()
                {
                    out.follow_requested = true;
                }
            }
        });

        cell(ui, &mut |ui| {
            // Accumulation per period.
            let mut entries: Vec<_> = (0..3)
                .map(|c| {
                    LegendEntry::new(
                        ENU_COLORS[c],
                        Dash::Bar,
                        format!("∫ε_{} dt per period", ENU[c]),
                    )
                })
                .collect();
            if plotted.closed_form_arcsec.is_some() {
                entries.push(LegendEntry::many(
                    &ENU_LIGHT,
                    Dash::Dashed,
                    "eq. (17), E N U",
                ));
            }
            if !plotted.rotates {
                // A static IMU has no period: say so where the bars would be.
                entries = vec![LegendEntry::new(
                    Color32::GRAY,
                    Dash::Bar,
                    "static IMU: no rotation period, nothing accumulates per period",
                )];
            }
            legend_row(ui, &entries);
            let (lo, hi) = plotted
                .period_accumulation_arcsec
                .iter()
                .flat_map(|v| v[1..].iter().copied())
                .chain(plotted.closed_form_arcsec.into_iter().flatten())
                .filter(|v| v.is_finite())
                .fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
            // A floor on the span: where the accumulations cancel (eq. 24) they are rounding,
            // ~1e-13 arcsec, and must read as zero, not fill the plot. Real residues are
            // larger (eq. 22's is ~1e-4 arcsec per 60 s period).
            let (lo, hi) = if hi - lo < MIN_PERIOD_SPAN_ARCSEC {
                (-MIN_PERIOD_SPAN_ARCSEC, MIN_PERIOD_SPAN_ARCSEC)
            } else {
                (lo * 1.05, hi * 1.05)
            };
            let x_label = if plotted.period_stride > 1 {
                format!("period k (every {} shown)", ordinal(plotted.period_stride))
            } else {
                "period k".to_owned()
            };
            let resp = plot("plot_periods", width, ui.available_height().max(80.0), true)
                .include_y(lo)
                .include_y(hi)
                .custom_x_axes(vec![x_axis(&x_label, true)])
                .custom_y_axes(vec![y_axis("per period (arcsec)")])
                .show(ui, |p| {
                    let n = plotted.period_accumulation_arcsec.len();
                    let bar_width = 0.28 * plotted.period_stride as f64;
                    for c in 0..3 {
                        let name = format!("∫ε_{} dt over period k", ENU[c]);
                        if n <= 60 {
                            let offset = (c as f64 - 1.0) * bar_width;
                            let bars: Vec<Bar> = plotted
                                .period_accumulation_arcsec
                                .iter()
                                .map(|v| Bar::new(v[0] + offset, v[c + 1]).width(bar_width))
                                .collect();
                            p.bar_chart(BarChart::new(name, bars).color(ENU_COLORS[c]));
                        } else {
                            let points = steps(
                                &plotted.period_accumulation_arcsec,
                                c,
                                plotted.period_stride,
                            );
                            p.line(Line::new(name, points).color(ENU_COLORS[c]));
                        }
                    }
                    if let Some(cf) = plotted.closed_form_arcsec {
                        for c in 0..3 {
                            p.hline(
                                HLine::new(format!("eq. (17) closed form, {}", ENU[c]), cf[c])
                                    .color(ENU_LIGHT[c])
                                    .style(LineStyle::dashed_loose()),
                            );
                        }
                    }
                    if plotted.period_s > 0.0 {
                        let k_now = (t_s / plotted.period_s).floor() + 1.0;
                        p.vline(
                            VLine::new("", k_now)
                                .color(CURSOR)
                                .style(LineStyle::dashed_dense()),
                        );
                    }
                    p.response()
                        .clicked()
                        .then(|| p.pointer_coordinate())
                        .flatten()
                        .map(|c| (c.x - 0.5).max(0.0) * plotted.period_s)
                });
            out.clicked_s = out.clicked_s.or(resp.inner);
        });
    });

    row(ui, &mut |ui| {
        cell(ui, &mut |ui| {
            let mut entries: Vec<_> = (0..3)
                .map(|c| LegendEntry::new(ENU_COLORS[c], Dash::Solid, format!("φ_{}", ENU[c])))
                .collect();
            entries.push(
                LegendEntry::many(&ENU_LIGHT, Dash::Dashed, "∫ε^n dt E N U").hover(
                    "The paper's accumulated error angle, light shades of the same colours \
                     (φ grows like −∫ε^n dt at first).",
                ),
            );
            let band_id = egui::Id::unique("plot_phi_band");
            legend_row(ui, &entries);
            let resp = plot("plot_phi", width, ui.available_height().max(80.0), false)
                .link_axis(link, [true, false])
                .link_cursor(link, [true, false])
                .custom_x_axes(vec![hours_axis(band_drawn(ui, band_id))])
                .custom_y_axes(vec![y_axis("angle (arcsec)")])
                .include_x(0.0)
                .include_x(duration_s / S_PER_H)
                .show(ui, |p| {
                    let mut band = false;
                    // The companions first, under the solid lines they are drawn beside.
                    for c in 0..3 {
                        band |= dense_series(
                            p,
                            &format!("∫ε_{} dt: the paper's accumulated angle", ENU[c]),
                            &component(&plotted.accumulated_arcsec, c),
                            SeriesStyle::dashed(ENU_LIGHT[c], 1.0),
                            cycle_h,
                        );
                    }
                    for c in 0..3 {
                        band |= dense_series(
                            p,
                            &format!("φ_{}: navigation error", ENU[c]),
                            &component(&plotted.phi_arcsec, c),
                            SeriesStyle::solid(ENU_COLORS[c], 2.0),
                            cycle_h,
                        );
                    }
                    p.vline(
                        VLine::new("", t_h)
                            .color(CURSOR)
                            .style(LineStyle::dashed_dense()),
                    );
                    let clicked = p
                        .response()
                        .clicked()
                        .then(|| p.pointer_coordinate())
                        .flatten()
                        .map(|c| c.x * S_PER_H);
                    (clicked, band)
                });
            set_band_drawn(ui, band_id, resp.inner.1);
            out.clicked_s = out.clicked_s.or(resp.inner.0);
        });

        cell(ui, &mut |ui| {
            let peak_m = plotted
                .position_error_m
                .iter()
                .map(|v| v[1])
                .filter(|v| v.is_finite())
                .fold(0.0f64, f64::max);
            let (unit, m_per_unit) = position_unit(peak_m);
            let band_id = egui::Id::unique("plot_position_band");
            legend_row(
                ui,
                &[LegendEntry::new(
                    POSITION,
                    Dash::Solid,
                    format!("position error ({unit})"),
                )],
            );
            let resp = plot(
                "plot_position",
                width,
                ui.available_height().max(80.0),
                false,
            )
            .link_axis(link, [true, false])
            .link_cursor(link, [true, false])
            .custom_x_axes(vec![hours_axis(band_drawn(ui, band_id))])
            .custom_y_axes(vec![
                y_axis(&format!("position error ({unit})")).placement(HPlacement::Left)
            ])
            .label_formatter(|hover| {
                let v = match hover {
                    egui_plot::HoverPosition::NearDataPoint { position, .. } => position,
                    egui_plot::HoverPosition::Elsewhere { position } => position,
                };
                let m = v.y * m_per_unit;
                Some(format!(
                    "t = {:.3} h\n{:.2} m = {:.4} nmi",
                    v.x,
                    m,
                    m / M_PER_NMI
                ))
            })
            .include_y(0.0)
            .include_x(0.0)
            .include_x(duration_s / S_PER_H)
            .show(ui, |p| {
                let points: Vec<[f64; 2]> = plotted
                    .position_error_m
                    .iter()
                    .map(|v| [v[0], v[1] / m_per_unit])
                    .collect();
                let band = dense_series(
                    p,
                    &format!("position error ({unit})"),
                    &points,
                    SeriesStyle::solid(POSITION, 1.5),
                    cycle_h,
                );
                p.vline(
                    VLine::new("", t_h)
                        .color(CURSOR)
                        .style(LineStyle::dashed_dense()),
                );
                let clicked = p
                    .response()
                    .clicked()
                    .then(|| p.pointer_coordinate())
                    .flatten()
                    .map(|c| c.x * S_PER_H);
                (clicked, band)
            });
            set_band_drawn(ui, band_id, resp.inner.1);
            out.clicked_s = out.clicked_s.or(resp.inner.0);
        });
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The labelled ticks egui_plot paints for `bounds` shown over `px` points with
    /// `label_px` between labels: those inside the range whose step is far enough apart.
    fn labelled(bounds: (f64, f64), px: f64, label_px: f64, integer: bool) -> Vec<String> {
        // The axes' `label_spacing` minimum: egui_plot draws no label of a closer step.
        let drawn_px = if label_px == X_LABEL_PX { 40.0 } else { 20.0 };
        let value_per_px = (bounds.1 - bounds.0) / px;
        let input = GridInput {
            bounds,
            base_step_size: value_per_px * GRID_MIN_PX,
        };
        tick_marks(input, label_px, integer)
            .into_iter()
            .filter(|m| m.step_size / value_per_px > drawn_px)
            // Minor marks are a fifth of the labelled step: far below the minimum.
            .filter(|m| m.step_size / value_per_px >= label_px * LABEL_SQUEEZE * 0.999)
            .map(|m| tick_label(m.value, m.step_size))
            .collect()
    }

    #[test]
    fn every_axis_gets_at_least_two_distinct_readable_labels() {
        // Issue 10.12's cases: the angle plot of lesson 3 (0 .. -54.6" on a short plot), the
        // position plot, the period plot's x axis, the eps plot's time axis after 12 s, plus
        // the tiny span of a cancelling period plot and a 720 h run in seconds.
        let cases = [
            ((-60.0, 3.0), 120.0, Y_LABEL_PX, false),
            // The eps plot at 1280x720: +-3.5 deg/h over 110 px showed only "0".
            ((-3.5, 3.5), 110.0, Y_LABEL_PX, false),
            ((-0.66, 0.02), 100.0, Y_LABEL_PX, false),
            ((-54.6, 0.0), 100.0, Y_LABEL_PX, false),
            ((0.0, 0.004), 150.0, Y_LABEL_PX, false),
            ((-0.5, 12.0), 140.0, Y_LABEL_PX, false),
            ((0.3, 720.7), 560.0, X_LABEL_PX, true),
            ((0.3, 3.7), 560.0, X_LABEL_PX, true),
            ((12.0, 192.0), 560.0, X_LABEL_PX, false),
            ((43_190.0, 43_390.0), 300.0, X_LABEL_PX, false),
            ((0.0, 2_592_000.0), 300.0, X_LABEL_PX, false),
            ((-1.1e-5, 1.1e-5), 150.0, Y_LABEL_PX, false),
            ((0.0, 72.0), 330.0, X_LABEL_PX, false),
        ];
        for (bounds, px, label_px, integer) in cases {
            let labels = labelled(bounds, px, label_px, integer);
            assert!(labels.len() >= 2, "{bounds:?} over {px} px: {labels:?}");
            let mut unique = labels.clone();
            unique.dedup();
            assert_eq!(unique, labels, "{bounds:?}: labels repeat");
            assert!(
                labels.iter().all(|l| !l.is_empty() && l.len() <= 9),
                "{labels:?}"
            );
        }
    }

    #[test]
    fn ordinals_read_as_english() {
        let got: Vec<String> = [1, 2, 3, 4, 11, 12, 13, 21, 22, 23, 29, 101, 111, 112]
            .into_iter()
            .map(ordinal)
            .collect();
        assert_eq!(
            got,
            [
                "1st", "2nd", "3rd", "4th", "11th", "12th", "13th", "21st", "22nd", "23rd", "29th",
                "101st", "111th", "112th"
            ]
        );
    }

    #[test]
    fn period_numbers_tick_on_integers() {
        let labels = labelled((0.5, 3.5), 600.0, X_LABEL_PX, true);
        assert_eq!(labels, ["1", "2", "3"]);
    }

    #[test]
    fn steps_are_round_and_labels_carry_the_decimals_they_need() {
        assert_eq!(nice_step(0.13), 0.2);
        assert_eq!(nice_step(0.2), 0.2);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert_eq!(tick_label(-40.0, 20.0), "-40");
        assert_eq!(tick_label(0.30000000000000004, 0.1), "0.3");
        assert_eq!(tick_label(-1e-18, 0.5), "0.0");
        assert_eq!(tick_label(2e-6, 1e-6), "0.000002");
        assert_eq!(tick_label(2e-8, 1e-8), "2.0e-8");
    }

    #[test]
    fn the_position_axis_is_in_round_units() {
        // Issue 10.14: nautical-mile ticks like 10.799 came from metre ticks.
        assert_eq!(position_unit(900.0), ("m", 1.0));
        assert_eq!(position_unit(5700.0), ("nmi", M_PER_NMI));
        let labels = labelled((0.0, 5700.0 / M_PER_NMI), 150.0, Y_LABEL_PX, false);
        assert!(labels.iter().all(|l| l.len() <= 3), "{labels:?}");
    }

    #[test]
    fn the_dashed_companions_are_lighter_shades_of_the_same_hue() {
        for c in 0..3 {
            let (dark, light) = (ENU_COLORS[c], ENU_LIGHT[c]);
            let sum = |x: Color32| u32::from(x.r()) + u32::from(x.g()) + u32::from(x.b());
            assert!(sum(light) > sum(dark) + 100, "{c}");
            // The dominant channel stays the dominant channel: E red, N green, U blue.
            let dominant = |x: Color32| {
                let v = [x.r(), x.g(), x.b()];
                (0..3).max_by_key(|&i| v[i]).unwrap_or(0)
            };
            assert_eq!(dominant(dark), c);
            assert_eq!(dominant(light), c);
        }
    }
}
