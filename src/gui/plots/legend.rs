//! Legends above the plots (never over the data), each line's sample drawn with its dash.

use super::BAND_ALPHA;
use eframe::egui::{self, Color32, Stroke};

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
/// Returns where the legend went.
pub fn legend_row(ui: &mut egui::Ui, entries: &[LegendEntry]) -> egui::Rect {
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
            // What is left of this line: `available_width` is the whole line's in a
            // wrapping layout, which split an entry's sample from its text.
            if width > ui.available_size_before_wrap().x && ui.cursor().left() > left + 1.0 {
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
    })
    .response
    .rect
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
    // The plot's colours as its lines have them (a light theme's darker).
    let colors: Vec<_> = (entry.colors.iter())
        .map(|&c| crate::gui::theme::ink(ui.visuals(), c))
        .collect();
    for (i, color) in colors.iter().enumerate() {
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
