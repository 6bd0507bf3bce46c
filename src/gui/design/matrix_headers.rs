//! The sensitivity matrix's column headers: each scheme's whole name over its column.
//!
//! On a phone a column is 56 points wide, narrower than most names at 12 points (`continuous`,
//! `four-position`, `dual-axis-16`, a file's name), which were cut short with "…" and read only
//! in a tooltip (issue 16). So a name wraps within its column, after a space, a dash or a
//! punctuation mark, onto at most [`MAX_LINES`] lines, in the largest of [`SIZES_PT`] in which
//! no word has to be broken; the header row is as tall as the tallest name. Nothing is elided:
//! a word too wide even at the smallest size is broken where it must be.
//!
//! Each header is a label widget over the text it paints (the glyphs as laid out), so a test
//! reads what is on the screen and where.

use std::sync::Arc;

use eframe::egui::{self, Color32, Galley, Pos2, Rect};

/// The font sizes a header tries, largest first, points.
const SIZES_PT: [f32; 3] = [12.0, 11.0, 10.0];
/// Most lines a header takes before a smaller size is tried.
const MAX_LINES: usize = 3;
/// The room between a column's names, points (half each side).
const GAP: f32 = 4.0;
/// The header row's least height, and the room above and below its text, points.
const MIN_HEIGHT: f32 = 22.0;
const PAD: f32 = 3.0;

/// The columns' names laid out for columns `cell_w` wide.
pub(super) struct ColumnHeaders {
    /// Each column's name, centred on `x = 0`, its colour left to the painter.
    galleys: Vec<Arc<Galley>>,
    /// The header row's height, points.
    pub(super) height: f32,
}

impl ColumnHeaders {
    /// `labels` laid out in `ui`'s fonts for columns `cell_w` wide.
    pub(super) fn new<'a>(
        ui: &egui::Ui,
        labels: impl IntoIterator<Item = &'a str>,
        cell_w: f32,
    ) -> Self {
        let width = (cell_w - GAP).max(1.0);
        let galleys: Vec<_> = labels
            .into_iter()
            .map(|label| layout(ui, label, width))
            .collect();
        let text_h = galleys.iter().map(|g| g.size().y).fold(0.0, f32::max);
        Self {
            galleys,
            height: (text_h + 2.0 * PAD).max(MIN_HEIGHT),
        }
    }

    /// Paints the names along the top of `row` (the header row, `cell_w` a column) in `colors`
    /// (a column's), each a label widget of `ui` over its text.
    pub(super) fn paint(
        &self,
        ui: &egui::Ui,
        painter: &egui::Painter,
        row: Rect,
        cell_w: f32,
        colors: impl IntoIterator<Item = Color32>,
    ) {
        for (j, (galley, color)) in self.galleys.iter().zip(colors).enumerate() {
            // Centred in its column, its last line just above the cells.
            let x = row.left() + (j as f32 + 0.5) * cell_w;
            let at = Pos2::new(x, row.bottom() - PAD - galley.size().y);
            let text_rect = galley.rect.translate(at.to_vec2());
            painter.galley(at, galley.clone(), color);
            let text = painted_text(galley);
            let id = ui.make_persistent_id(("matrix_header", j));
            ui.interact(text_rect, id, egui::Sense::hover())
                .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &text));
        }
    }
}

/// `label` laid out `width` wide: see the module's doc.
fn layout(ui: &egui::Ui, label: &str, width: f32) -> Arc<Galley> {
    let job = |size: f32, break_anywhere: bool| {
        let mut job = egui::text::LayoutJob::simple(
            label.to_owned(),
            egui::FontId::proportional(size),
            Color32::PLACEHOLDER,
            width,
        );
        job.halign = egui::Align::Center;
        job.wrap.break_anywhere = break_anywhere;
        job
    };
    let painter = ui.painter();
    for size in SIZES_PT {
        let font = egui::FontId::proportional(size);
        let widest_word = words(label)
            .map(|w| painter.layout_no_wrap(w.to_owned(), font.clone(), Color32::PLACEHOLDER))
            .map(|g| g.size().x)
            .fold(0.0, f32::max);
        let galley = painter.layout_job(job(size, false));
        if widest_word <= width && galley.rows.len() <= MAX_LINES {
            return galley;
        }
    }
    painter.layout_job(job(SIZES_PT[SIZES_PT.len() - 1], true))
}

/// The pieces of `text` that egui keeps on one line, each with the space, dash or punctuation
/// mark after which a line may break (the word boundaries of egui's wrapping).
fn words(text: &str) -> impl Iterator<Item = &str> {
    text.split_inclusive(|c: char| c.is_whitespace() || c.is_ascii_punctuation())
        .map(str::trim_end)
        .filter(|w| !w.is_empty())
}

/// The text `galley` paints, glyph by glyph: its job's text, unless it was elided.
fn painted_text(galley: &Galley) -> String {
    galley
        .rows
        .iter()
        .flat_map(|row| row.glyphs.iter().map(|g| g.chr))
        .collect()
}
