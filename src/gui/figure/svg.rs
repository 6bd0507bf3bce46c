//! A [`Figure`] written out as SVG text at a chosen size: title, legend above the plot, axes
//! with the ticks the screen shows ([`tick_marks`], [`tick_label`]), the series as polylines
//! (dense ones decimated to the least and largest sample of each pixel column, so that no swing
//! is lost), text as `<text>` in a generic sans-serif font.

use super::{Background, Dash, Figure, FigureSize, LegendItem, Series, Shape};
use crate::gui::plots::envelope::{self, decimate, Decimated};
use crate::gui::plots::{tick_label, tick_marks, X_LABEL_PX, Y_LABEL_PX};
use eframe::egui::Color32;
use egui_plot::GridInput;
use std::fmt::Write as _;

/// egui_plot's grid spacing minimum, points, as `plots::axes` assumes it.
const GRID_MIN_PX: f64 = 8.0;

/// Where the parts of a figure go, px.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The plot frame's left edge.
    pub left: f64,
    /// Its top edge.
    pub top: f64,
    /// Its right edge.
    pub right: f64,
    /// Its bottom edge.
    pub bottom: f64,
}

/// The pixel of a value in `frame` for the figure's ranges.
#[derive(Clone, Copy, Debug)]
pub struct Mapping {
    frame: Frame,
    x: (f64, f64),
    y: (f64, f64),
}

impl Mapping {
    /// The x pixel of `x`.
    pub fn px(&self, x: f64) -> f64 {
        let f = self.frame;
        f.left + (x - self.x.0) / (self.x.1 - self.x.0) * (f.right - f.left)
    }

    /// The y pixel of `y`.
    pub fn py(&self, y: f64) -> f64 {
        let f = self.frame;
        f.bottom - (y - self.y.0) / (self.y.1 - self.y.0) * (f.bottom - f.top)
    }
}

/// The type sizes of a figure of `size`, px: ticks, axis names, legend, title.
struct Type {
    tick: f64,
    label: f64,
    legend: f64,
    title: f64,
    /// The scale of line widths and spacings against the default size.
    scale: f64,
}

impl Type {
    fn of(size: FigureSize) -> Self {
        let s = (f64::from(size.width) / 1200.0)
            .min(f64::from(size.height) / 700.0)
            .clamp(0.5, 3.0);
        Self {
            tick: 16.0 * s,
            label: 18.0 * s,
            legend: 17.0 * s,
            title: 21.0 * s,
            scale: s,
        }
    }
}

/// About how wide `text` is in a sans-serif font of `size` px.
fn text_width(text: &str, size: f64) -> f64 {
    0.5 * size * text.chars().count() as f64
}

/// The colours of a background: the page, the frame and text, the grid.
struct Palette {
    page: &'static str,
    ink: &'static str,
    grid: &'static str,
    light: bool,
}

impl Palette {
    fn of(background: Background) -> Self {
        match background {
            Background::Light => Self {
                page: "#ffffff",
                ink: "#202020",
                grid: "#dcdcdc",
                light: true,
            },
            Background::Dark => Self {
                page: "#1b1b1b",
                ink: "#e0e0e0",
                grid: "#3a3a3a",
                light: false,
            },
        }
    }

    /// A series' colour on this background: the app's on dark; on white, darkened until it
    /// reads (the app's light shades and its near-white would vanish on paper).
    fn color(&self, c: Color32) -> String {
        let (r, g, b) = (f64::from(c.r()), f64::from(c.g()), f64::from(c.b()));
        let k = if self.light {
            let lum = (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255.0;
            (0.55 / lum.max(1e-6)).min(1.0)
        } else {
            1.0
        };
        let q = |v: f64| (v * k).round().clamp(0.0, 255.0) as u8;
        format!("#{:02x}{:02x}{:02x}", q(r), q(g), q(b))
    }
}

/// `text` as SVG text content: XML's special characters escaped, and the plots' ASCII
/// superscripts (`^n`, a caret and the letters and digits after it, as in `ε^n`) raised and
/// set smaller, as a slide would print them.
pub fn rich(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    let mut rest = text;
    while let Some(at) = rest.find('^') {
        out.push_str(&escape(&rest[..at]));
        let after = &rest[at + 1..];
        let len = after
            .find(|c: char| !c.is_ascii_alphanumeric())
            .unwrap_or(after.len());
        if len == 0 {
            out.push('^');
        } else {
            out.push_str("<tspan baseline-shift=\"super\" font-size=\"70%\">");
            out.push_str(&escape(&after[..len]));
            out.push_str("</tspan>");
        }
        rest = &after[len..];
    }
    out.push_str(&escape(rest));
    out
}

/// `text` as [`rich`] reads: its superscripts' carets gone.
pub fn plain(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        let script = c == '^' && chars.peek().is_some_and(char::is_ascii_alphanumeric);
        if !script {
            out.push(c);
        }
    }
    out
}

/// `text` with XML's special characters escaped.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// The labelled ticks of an axis over `range` shown across `px` pixels, `label_px` apart at
/// least: `(value, label)`, as the screen's axes label them.
pub fn ticks(range: (f64, f64), px: f64, label_px: f64, integer: bool) -> Vec<(f64, String)> {
    let value_per_px = (range.1 - range.0) / px.max(1.0);
    let input = GridInput {
        bounds: range,
        base_step_size: value_per_px * GRID_MIN_PX,
    };
    let marks = tick_marks(input, label_px, integer);
    let major = marks.iter().map(|m| m.step_size).fold(0.0f64, f64::max);
    marks
        .into_iter()
        .filter(|m| m.step_size >= major * (1.0 - 1e-9))
        .map(|m| (m.value, tick_label(m.value, m.step_size)))
        .collect()
}

/// The legend's entries placed in rows from `top`, wrapped at `width`: `(x, baseline)` each;
/// and the bottom of the last row.
fn legend_places(
    items: &[LegendItem],
    t: &Type,
    left: f64,
    width: f64,
    top: f64,
) -> (Vec<(f64, f64)>, f64) {
    let row = t.legend * 1.5;
    let (mut x, mut y) = (left, top + t.legend);
    let mut places = Vec::with_capacity(items.len());
    for item in items {
        let w = sample_width(item, t) + 8.0 * t.scale + text_width(&item.text, t.legend);
        if x > left && x + w > left + width {
            x = left;
            y += row;
        }
        places.push((x, y));
        x += w + 22.0 * t.scale;
    }
    let bottom = if items.is_empty() { top } else { y + 0.5 * row };
    (places, bottom)
}

fn sample_width(item: &LegendItem, t: &Type) -> f64 {
    match item.colors.len() {
        0 | 1 => 34.0 * t.scale,
        n => 18.0 * t.scale * n as f64,
    }
}

/// The SVG of `figure`, `size` pixels, on `background`.
pub fn to_svg(figure: &Figure, size: FigureSize, background: Background) -> String {
    let Header {
        t,
        margin,
        title_base,
        places,
        ..
    } = header_of(figure, size);
    let pal = Palette::of(background);
    let map = mapping(figure, size);
    let Frame {
        left,
        top,
        right,
        bottom,
    } = map.frame;
    let y_ticks = ticks(figure.y_range, bottom - top, Y_LABEL_PX * t.scale, false);
    let x_ticks = ticks(
        figure.x_range,
        right - left,
        X_LABEL_PX * t.scale,
        figure.integer_x,
    );
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" \
         font-family=\"Helvetica, Arial, sans-serif\">",
        size.width, size.height, size.width, size.height
    );
    let _ = writeln!(
        svg,
        "<rect width=\"100%\" height=\"100%\" fill=\"{}\"/>",
        pal.page
    );
    let _ = writeln!(
        svg,
        "<text x=\"{margin:.1}\" y=\"{title_base:.1}\" font-size=\"{:.1}\" font-weight=\"bold\" fill=\"{}\">{}</text>",
        t.title,
        pal.ink,
        rich(&figure.title)
    );
    for (item, &(x, y)) in figure.legend.iter().zip(&places) {
        legend_entry(&mut svg, item, x, y, &t, &pal);
    }
    axes(&mut svg, figure, &map, &x_ticks, &y_ticks, &t, &pal);
    series(&mut svg, figure, &map, &t, &pal);
    if let Some(note) = &figure.note {
        let _ = writeln!(
            svg,
            "<text class=\"note\" x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"{:.1}\" fill=\"{}\">{}</text>",
            0.5 * (left + right),
            0.5 * (top + bottom),
            t.label,
            pal.ink,
            escape(note)
        );
    }
    svg.push_str("</svg>\n");
    svg
}

/// A legend entry's sample and text, the text's baseline at `y`.
fn legend_entry(svg: &mut String, item: &LegendItem, x: f64, y: f64, t: &Type, pal: &Palette) {
    let n = item.colors.len().max(1);
    let each = sample_width(item, t) / n as f64;
    let mid = y - 0.35 * t.legend;
    let _ = writeln!(svg, "<g class=\"legend\">");
    for (i, c) in item.colors.iter().enumerate() {
        let (a, b) = (
            x + each * i as f64,
            x + each * (i as f64 + 1.0) - if n > 1 { 3.0 } else { 0.0 },
        );
        let color = pal.color(*c);
        match item.dash {
            Dash::Bar | Dash::Band => {
                let _ = writeln!(
                    svg,
                    "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{color}\"/>",
                    a + 2.0,
                    mid - 0.3 * t.legend,
                    (b - a - 4.0).max(1.0),
                    0.6 * t.legend
                );
            }
            Dash::Solid | Dash::Dashed => {
                let dash = dash_attr(item.dash == Dash::Dashed, t);
                let _ = writeln!(
                    svg,
                    "<line x1=\"{a:.1}\" y1=\"{mid:.1}\" x2=\"{b:.1}\" y2=\"{mid:.1}\" stroke=\"{color}\" stroke-width=\"{:.1}\"{dash}/>",
                    3.0 * t.scale
                );
            }
        }
    }
    let _ = writeln!(
        svg,
        "<text x=\"{:.1}\" y=\"{y:.1}\" font-size=\"{:.1}\" fill=\"{}\">{}</text>\n</g>",
        x + sample_width(item, t) + 8.0 * t.scale,
        t.legend,
        pal.ink,
        rich(&item.text)
    );
}

fn dash_attr(dashed: bool, t: &Type) -> String {
    if dashed {
        format!(
            " stroke-dasharray=\"{:.1} {:.1}\"",
            8.0 * t.scale,
            5.0 * t.scale
        )
    } else {
        String::new()
    }
}

/// The frame, the grid, the ticks and their labels, the axes' names.
fn axes(
    svg: &mut String,
    figure: &Figure,
    map: &Mapping,
    x_ticks: &[(f64, String)],
    y_ticks: &[(f64, String)],
    t: &Type,
    pal: &Palette,
) {
    let f = map.frame;
    let tick_len = 6.0 * t.scale;
    let _ = writeln!(svg, "<g class=\"axes\" stroke-width=\"{:.2}\">", t.scale);
    for (v, label) in x_ticks {
        let x = map.px(*v);
        let _ = writeln!(
            svg,
            "<line x1=\"{x:.1}\" y1=\"{:.1}\" x2=\"{x:.1}\" y2=\"{:.1}\" stroke=\"{}\"/>\n\
             <line x1=\"{x:.1}\" y1=\"{:.1}\" x2=\"{x:.1}\" y2=\"{:.1}\" stroke=\"{}\"/>\n\
             <text class=\"tick\" x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"{:.1}\" fill=\"{}\">{}</text>",
            f.top, f.bottom, pal.grid, f.bottom, f.bottom + tick_len, pal.ink,
            f.bottom + tick_len + t.tick, t.tick, pal.ink, escape(label)
        );
    }
    for (v, label) in y_ticks {
        let y = map.py(*v);
        let _ = writeln!(
            svg,
            "<line x1=\"{:.1}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"{}\"/>\n\
             <line x1=\"{:.1}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"{}\"/>\n\
             <text class=\"tick\" x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\" font-size=\"{:.1}\" fill=\"{}\">{}</text>",
            f.left, f.right, pal.grid, f.left - tick_len, f.left, pal.ink,
            f.left - tick_len - 3.0 * t.scale, y + 0.35 * t.tick, t.tick, pal.ink, escape(label)
        );
    }
    let _ = writeln!(
        svg,
        "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"{}\"/>",
        f.left, f.top, f.right - f.left, f.bottom - f.top, pal.ink
    );
    let _ = writeln!(
        svg,
        "<text class=\"x-label\" x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"{:.1}\" fill=\"{}\">{}</text>",
        0.5 * (f.left + f.right),
        f.bottom + tick_len + t.tick * 1.3 + t.label,
        t.label,
        pal.ink,
        rich(&figure.x_label)
    );
    let (yx, yy) = (16.0 * t.scale + t.label * 0.9, 0.5 * (f.top + f.bottom));
    let _ = writeln!(
        svg,
        "<text class=\"y-label\" x=\"{yx:.1}\" y=\"{yy:.1}\" text-anchor=\"middle\" font-size=\"{:.1}\" fill=\"{}\" transform=\"rotate(-90 {yx:.1} {yy:.1})\">{}</text>\n</g>",
        t.label,
        pal.ink,
        rich(&figure.y_label)
    );
}

/// The series, clipped to the frame.
fn series(svg: &mut String, figure: &Figure, map: &Mapping, t: &Type, pal: &Palette) {
    let f = map.frame;
    let _ = writeln!(
        svg,
        "<clipPath id=\"frame\"><rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\"/></clipPath>\n<g clip-path=\"url(#frame)\" fill=\"none\">",
        f.left, f.top, f.right - f.left, f.bottom - f.top
    );
    for s in &figure.series {
        if s.color.a() == 0 {
            continue;
        }
        one_series(svg, s, map, figure.trend_window, t, pal);
    }
    svg.push_str("</g>\n");
}

fn one_series(
    svg: &mut String,
    s: &Series,
    map: &Mapping,
    trend_window: Option<f64>,
    t: &Type,
    pal: &Palette,
) {
    let color = pal.color(s.color);
    let stroke = format!(
        "stroke=\"{color}\" stroke-width=\"{:.2}\" stroke-linejoin=\"round\"{}",
        f64::from(s.width) * t.scale,
        dash_attr(s.dashed, t)
    );
    let name = escape(&s.name);
    let _ = writeln!(svg, "<g class=\"series\"><title>{name}</title>");
    match &s.shape {
        Shape::Line(points) if figure_band(points, map, trend_window).is_some() => {
            if let Some(bands) = figure_band(points, map, trend_window) {
                for (band, trend) in bands {
                    if !s.dashed {
                        let _ = writeln!(
                            svg,
                            "<polygon points=\"{}\" fill=\"{color}\" fill-opacity=\"0.3\" stroke=\"none\"/>",
                            points_attr(&band)
                        );
                    }
                    let _ = writeln!(
                        svg,
                        "<polyline points=\"{}\" {stroke}/>",
                        points_attr(&trend)
                    );
                }
            }
        }
        Shape::Line(points) | Shape::Filled(points) => {
            let runs = pixel_runs(points, map);
            if matches!(s.shape, Shape::Filled(_)) {
                let zero = map.py(0.0);
                for run in &runs {
                    if let (Some(first), Some(last)) = (run.first(), run.last()) {
                        let _ = writeln!(
                            svg,
                            "<polygon points=\"{:.1},{zero:.1} {} {:.1},{zero:.1}\" fill=\"{color}\" fill-opacity=\"0.25\" stroke=\"none\"/>",
                            first[0], points_attr(run), last[0]
                        );
                    }
                }
            }
            for run in &runs {
                let _ = writeln!(svg, "<polyline points=\"{}\" {stroke}/>", points_attr(run));
            }
        }
        Shape::Bars(bars) => {
            for &[c, w, v] in bars.iter().filter(|b| b.iter().all(|v| v.is_finite())) {
                let (x0, x1) = (map.px(c - 0.5 * w), map.px(c + 0.5 * w));
                let (y0, y1) = (map.py(v.max(0.0)), map.py(v.min(0.0)));
                let _ = writeln!(
                    svg,
                    "<rect x=\"{x0:.1}\" y=\"{y0:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{color}\"/>",
                    (x1 - x0).max(0.5),
                    (y1 - y0).max(0.5)
                );
            }
        }
        Shape::HLine(v) => {
            let y = map.py(*v);
            let f = map.frame;
            let _ = writeln!(
                svg,
                "<line x1=\"{:.1}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" {stroke}/>",
                f.left, f.right
            );
        }
    }
    svg.push_str("</g>\n");
}

fn points_attr(run: &[[f64; 2]]) -> String {
    let mut out = String::with_capacity(run.len() * 14);
    for (i, p) in run.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        let _ = write!(out, "{:.1},{:.1}", p[0], p[1]);
    }
    out
}

/// A line's points in pixels, in runs between its gaps (non-finite samples, empty columns):
/// where it has more than two samples per pixel column, each column's least and largest
/// sample, so that the polyline has about two points per column and keeps every swing.
pub fn pixel_runs(points: &[[f64; 2]], map: &Mapping) -> Vec<Vec<[f64; 2]>> {
    let px_width = (map.frame.right - map.frame.left).max(1.0);
    let column = (map.x.1 - map.x.0) / px_width;
    let mut runs: Vec<Vec<[f64; 2]>> = vec![Vec::new()];
    let mut push = |p: Option<[f64; 2]>| match p {
        Some(p) => {
            if let Some(run) = runs.last_mut() {
                run.push([map.px(p[0]), map.py(p[1])]);
            }
        }
        None => {
            if runs.last().is_some_and(|r| !r.is_empty()) {
                runs.push(Vec::new());
            }
        }
    };
    match decimate(points, map.x, column) {
        Decimated::Line(line) => {
            for p in line {
                push((p[0].is_finite() && p[1].is_finite()).then_some(*p));
            }
        }
        Decimated::Envelope(columns) => {
            for c in &columns {
                if c.is_empty() {
                    push(None);
                } else {
                    let x = 0.5 * (c.x_lo + c.x_hi);
                    push(Some([x, c.min]));
                    push(Some([x, c.max]));
                }
            }
        }
    }
    runs.retain(|r| !r.is_empty());
    runs
}

/// Where the plot frame of `figure` goes at `size` and the mapping of its values to pixels
/// (for tests: a known value at its pixel).
pub fn mapping(figure: &Figure, size: FigureSize) -> Mapping {
    let svg_frame = frame_of(figure, size);
    Mapping {
        frame: svg_frame,
        x: figure.x_range,
        y: figure.y_range,
    }
}

/// Where the title and the legend go: the type sizes, the margin, the title's baseline, each
/// legend entry's place and the legend's bottom (one home for the header that the drawing and
/// the plot's frame both read).
struct Header {
    t: Type,
    margin: f64,
    title_base: f64,
    places: Vec<(f64, f64)>,
    legend_bottom: f64,
}

fn header_of(figure: &Figure, size: FigureSize) -> Header {
    let t = Type::of(size);
    let w = f64::from(size.width.max(1));
    let margin = 16.0 * t.scale;
    let title_base = margin + t.title;
    let (places, legend_bottom) = legend_places(
        &figure.legend,
        &t,
        margin,
        w - 2.0 * margin,
        title_base + 0.4 * t.title,
    );
    Header {
        t,
        margin,
        title_base,
        places,
        legend_bottom,
    }
}

fn frame_of(figure: &Figure, size: FigureSize) -> Frame {
    let Header {
        t,
        margin,
        legend_bottom,
        ..
    } = header_of(figure, size);
    let (w, h) = (f64::from(size.width.max(1)), f64::from(size.height.max(1)));
    let top = legend_bottom + 10.0 * t.scale;
    let bottom = (h - margin - t.label * 1.3 - t.tick * 1.5).max(top + 10.0);
    let y_ticks = ticks(figure.y_range, bottom - top, Y_LABEL_PX * t.scale, false);
    let widest = y_ticks
        .iter()
        .map(|(_, l)| text_width(l, t.tick))
        .fold(0.0f64, f64::max);
    let left = margin + t.label * 1.4 + widest + 8.0 * t.scale;
    let right = (w - margin).max(left + 10.0);
    Frame {
        left,
        top,
        right,
        bottom,
    }
}

/// A band (a closed polygon, px) and the trend inside it (a polyline, px).
pub type BandAndTrend = (Vec<[f64; 2]>, Vec<[f64; 2]>);

/// Pixels per column of a figure's band.
const BAND_COLUMN_PX: f64 = 3.0;

/// A dense line as the screen draws it: per run of pixel columns, the band from the least to
/// the largest sample over `trend_window` (a closed polygon, px) and the trend, the mean over
/// the same window (a polyline, px). `None` while the line has at most two samples a column,
/// or without a window.
pub fn figure_band(
    points: &[[f64; 2]],
    map: &Mapping,
    trend_window: Option<f64>,
) -> Option<Vec<BandAndTrend>> {
    let window = trend_window.filter(|w| w.is_finite() && *w > 0.0)?;
    // Columns of a few pixels: a figure is wider than the plot on screen, and a line through
    // 2000 samples of thousands of cycles would zig-zag between their phases (moiré).
    let column = BAND_COLUMN_PX * (map.x.1 - map.x.0) / (map.frame.right - map.frame.left).max(1.0);
    let Decimated::Envelope(columns) = decimate(points, map.x, column) else {
        return None;
    };
    let window_columns = (window / column).min(envelope::MAX_COLUMNS as f64);
    let to_px = |x: f64, y: f64| [map.px(x), map.py(y)];
    let out = envelope::runs(&columns)
        .map(|run| {
            let (xs, lo, hi) = envelope::band(run, window_columns);
            let (xs, lo, hi) = through_middles(&xs, &lo, &hi);
            let mut band: Vec<[f64; 2]> = xs.iter().zip(&hi).map(|(&x, &y)| to_px(x, y)).collect();
            band.extend(xs.iter().zip(&lo).rev().map(|(&x, &y)| to_px(x, y)));
            let trend = envelope::trend(run, window_columns)
                .into_iter()
                .map(|[x, y]| to_px(x, y))
                .collect();
            (band, trend)
        })
        .collect();
    Some(out)
}

/// A band of [`envelope::band`] (each column's extremes at both its edges: steps, which cover
/// the screen's pixels exactly) as a slide draws it: a vertex at each column's middle, and the
/// first and last columns' outer edges, so the edges run smooth between columns.
fn through_middles(xs: &[f64], lo: &[f64], hi: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let columns = xs.len() / 2;
    let mut out = (
        Vec::with_capacity(columns + 2),
        Vec::with_capacity(columns + 2),
        Vec::with_capacity(columns + 2),
    );
    let mut push = |x: f64, l: f64, h: f64| {
        out.0.push(x);
        out.1.push(l);
        out.2.push(h);
    };
    for c in 0..columns {
        let (a, b) = (2 * c, 2 * c + 1);
        if c == 0 {
            push(xs[a], lo[a], hi[a]);
        }
        if xs[b] > xs[a] {
            push(0.5 * (xs[a] + xs[b]), lo[a], hi[a]);
        }
        if c + 1 == columns {
            push(xs[b], lo[b], hi[b]);
        }
    }
    out
}
