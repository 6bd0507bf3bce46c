//! The sensitivity matrix: one row per error term, one column per scheme, each cell the
//! run-length position error of that term alone at its unit size, as a heatmap on a log colour
//! scale. The picture of the paper's conclusions at once: a row that goes dark under a scheme
//! is an error the scheme removes (reversing and the `dK_z` row, conclusion 4), a row that stays
//! bright is one that survives it (the skew mounting terms under dual-axis with a tilted IMU,
//! eq. 26).
//!
//! The colours come from [`LogColorScale`], plain data a test checks without a GPU; the cells are
//! rects of egui's painter.

use super::matrix_headers::ColumnHeaders;
use super::widgets::{heading, is_one_column, schemes_bar};
use super::{DesignAction, SchemeColumn};
use crate::design::job::Job;
use crate::design::sensitivity::{Cell, SensitivityList, UnitSizes};
use crate::engine::mounting::ARCSEC_PER_RAD;
use crate::gui::format::{format_drift3, format_m};
use crate::gui::touch_sideways;
use crate::scenario::{ErrorTable, ErrorTerm, Scenario};
use eframe::egui::{self, Color32, Pos2, Rect, RichText, Sense, Stroke, StrokeKind, Vec2};

/// A log colour scale over `[lo, hi]` (m): `lo` maps to the first colour of [`colormap`], `hi`
/// to the last, values in between by their decade, values outside to the ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogColorScale {
    /// The value at the dark end, > 0.
    pub lo: f64,
    /// The value at the bright end, > `lo`.
    pub hi: f64,
}

impl LogColorScale {
    /// Most decades the scale spans: a term a scheme removes leaves rounding, 1e-10 of what
    /// it leaves under another scheme, and a scale down to there would crush every real
    /// difference into the top few colours. Smaller values show at the dark end.
    pub const MAX_DECADES: f64 = 6.0;

    /// The scale of a set of values: the largest finite positive one at the bright end, the
    /// smallest at the dark end but at most [`Self::MAX_DECADES`] below. `None` when there is
    /// no finite positive value.
    pub fn from_values(values: impl IntoIterator<Item = f64>) -> Option<Self> {
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for v in values.into_iter().filter(|v| v.is_finite() && *v > 0.0) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if hi <= 0.0 || !lo.is_finite() {
            return None;
        }
        lo = lo.max(hi * 10f64.powf(-Self::MAX_DECADES));
        // One value (or all equal): a decade below it, so it reads as the bright end.
        if lo >= hi {
            lo = hi / 10.0;
        }
        Some(Self { lo, hi })
    }

    /// Where `value` falls, 0 (at or below `lo`, zero, not finite) ..= 1 (at or above `hi`).
    pub fn position(&self, value: f64) -> f64 {
        if !(value.is_finite() && value > 0.0) {
            return 0.0;
        }
        let span = (self.hi / self.lo).log10();
        if !(span.is_finite() && span > 0.0) {
            return 1.0;
        }
        ((value / self.lo).log10() / span).clamp(0.0, 1.0)
    }

    /// The colour of `value`.
    pub fn color(&self, value: f64) -> Color32 {
        colormap(self.position(value))
    }

    /// The legend's ticks: `(value, position)` at each whole decade inside the scale, and the
    /// two ends.
    pub fn ticks(&self) -> Vec<(f64, f64)> {
        let mut ticks = vec![(self.lo, 0.0)];
        let first = self.lo.log10().ceil() as i32;
        let last = self.hi.log10().floor() as i32;
        for k in first..=last {
            let v = 10f64.powi(k);
            let p = self.position(v);
            // Not on top of an end's label.
            if p > 0.06 && p < 0.94 {
                ticks.push((v, p));
            }
        }
        ticks.push((self.hi, 1.0));
        ticks
    }
}

/// The colour map, `t` in 0 ..= 1: dark blue through teal and green to yellow (after viridis:
/// brightness rises monotonically, so the order reads in grey too and for colour-blind eyes).
pub fn colormap(t: f64) -> Color32 {
    const STOPS: [[f64; 3]; 6] = [
        [30.0, 20.0, 60.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [190.0, 225.0, 60.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let c = |k: usize| (STOPS[i][k] + f * (STOPS[i + 1][k] - STOPS[i][k])).round() as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}

/// Black or white, whichever reads on `background`.
pub fn text_color_on(background: Color32) -> Color32 {
    let [r, g, b, _] = background.to_array();
    let luma = 0.299 * f64::from(r) + 0.587 * f64::from(g) + 0.114 * f64::from(b);
    if luma > 140.0 {
        Color32::BLACK
    } else {
        Color32::WHITE
    }
}

/// A row's label: the table's symbol and the key, e.g. `dK_g z`, `accel η xy`.
pub fn term_label(term: ErrorTerm) -> String {
    let key = term
        .table
        .components()
        .get(term.component)
        .copied()
        .unwrap_or("?");
    format!("{} {key}", term.table.symbol())
}

/// A unit size for the editor: `1 arcsec`, `0.01 deg/h`.
fn unit_text(table: ErrorTable, size: f64) -> String {
    format!("{size} {}", table.unit())
}

/// Draws the view; a click on a cell asks to load its one-term scenario.
pub fn matrix_ui(
    ui: &mut egui::Ui,
    job: Option<&Job<SensitivityList<SchemeColumn>>>,
    sizes: &mut UnitSizes,
    scenario: &Scenario,
    extra: &[SchemeColumn],
) -> Option<DesignAction> {
    heading(
        ui,
        "Which error survives which scheme",
        "Each cell: the position error at the end of the run from that one term alone, at the \
         unit size below, under that scheme (the current IMU attitude, latitude and run). Dark: \
         the scheme removes it; bright: it survives. Hover for numbers, click to load the cell.",
    );
    sizes_ui(ui, sizes);
    let added = schemes_bar(ui, extra, scenario);
    let job = job?;
    if let Some(e) = job.error() {
        ui.colored_label(ui.visuals().error_fg_color, e.to_string());
        return None;
    }
    let list = job.list();
    let ncols = list.columns.len();
    if ncols == 0 {
        return None;
    }
    let cells = job.outputs();
    let scale = LogColorScale::from_values(cells.iter().map(|c| c.position_error_m));
    let body = |ui: &mut egui::Ui| {
        legend_ui(ui, scale);
        ui.add_space(4.0);
        // The row names stay put while the cells scroll sideways: on a phone the last columns
        // are a scroll away, and a cell must still say which error it is (issue 16).
        ui.horizontal_top(|ui| {
            ui.spacing_mut().item_spacing.x = 0.0;
            // The cells get what the row names leave (the sideways area as wide).
            let cell_w = HeatmapGrid::cell_w(ui.available_width() - ROW_LABEL_W, ncols);
            let labels = list.columns.iter().map(|c| c.label.as_str());
            let headers = ColumnHeaders::new(ui, labels, cell_w);
            row_names_ui(ui, headers.height);
            // On a touch screen a vertical swipe on the cells scrolls the page.
            let area = egui::ScrollArea::horizontal().auto_shrink([false, true]);
            touch_sideways::show(ui, area, "matrix_cells", |ui| {
                heatmap_ui(ui, job, scale, scenario, (&headers, cell_w))
            })
            .inner
        })
        .inner
    };
    // On a phone the page scrolls down (a scroll area of what was left of the screen was a
    // few rows tall, issue 16); elsewhere the matrix scrolls down in its panel.
    let action = if is_one_column(ui) {
        body(ui)
    } else {
        egui::ScrollArea::vertical()
            .id_salt("matrix_rows")
            .auto_shrink([false, false])
            .show(ui, body)
            .inner
    };
    added.or(action)
}

fn sizes_ui(ui: &mut egui::Ui, sizes: &mut UnitSizes) {
    ui.horizontal_wrapped(|ui| {
        ui.label("unit sizes:")
            .on_hover_text("The size each term of a table is set to in its cells.");
        for table in ErrorTable::ALL {
            let v = sizes.get_mut(table);
            let mut x = *v;
            let speed = x.abs().max(1e-6) * 0.02;
            let label = ui.label(table.symbol());
            let r = ui
                .add(
                    egui::DragValue::new(&mut x)
                        .range(table.max_abs() * 1e-6..=table.max_abs())
                        .speed(speed)
                        .suffix(format!(" {}", table.unit())),
                )
                .labelled_by(label.id)
                .on_hover_text(format!(
                    "{}: each term set to {} in its cells",
                    table.key(),
                    unit_text(table, x)
                ));
            // Only a positive size means anything; the range already keeps it there.
            if r.changed() && x.is_finite() && x > 0.0 {
                *v = x;
            }
        }
        if ui
            .small_button("defaults")
            .on_hover_text("1 arcsec, 0.01 deg/h, 10 ppm, 10 ug")
            .clicked()
        {
            *sizes = UnitSizes::default();
        }
    });
}

/// The colour legend: the gradient with decade ticks, and its two ends labelled.
fn legend_ui(ui: &mut egui::Ui, scale: Option<LogColorScale>) {
    let Some(scale) = scale else {
        ui.weak("no cell computed yet");
        return;
    };
    // Wrapped: on a phone the bar goes under its label, within the screen.
    let width = (ui.available_width() - 20.0).clamp(160.0, 420.0);
    ui.horizontal_wrapped(|ui| {
        ui.label("position error at the end of the run (log scale):");
        let (rect, _) = ui.allocate_exact_size(Vec2::new(width, 34.0), Sense::hover());
        let painter = ui.painter_at(rect.expand(2.0));
        let bar = Rect::from_min_size(rect.min, Vec2::new(width, 14.0));
        let n = 64;
        for i in 0..n {
            let t0 = i as f32 / n as f32;
            let t1 = (i + 1) as f32 / n as f32;
            let r = Rect::from_min_max(
                Pos2::new(bar.left() + t0 * width, bar.top()),
                Pos2::new(bar.left() + t1 * width + 0.5, bar.bottom()),
            );
            painter.rect_filled(r, 0.0, colormap(f64::from(t0 + t1) * 0.5));
        }
        let text = ui.visuals().text_color();
        let font = egui::FontId::proportional(11.0);
        let ticks = scale.ticks();
        let last = ticks.len().saturating_sub(1);
        // The ends first: a decade label that would touch one is left out.
        let mut taken: Vec<Rect> = Vec::new();
        for (i, &(v, p)) in ticks.iter().enumerate() {
            let x = bar.left() + p as f32 * width;
            painter.line_segment(
                [Pos2::new(x, bar.bottom()), Pos2::new(x, bar.bottom() + 4.0)],
                Stroke::new(1.0, text),
            );
            if i != 0 && i != last {
                continue;
            }
            let align = if i == 0 {
                egui::Align2::LEFT_TOP
            } else {
                egui::Align2::RIGHT_TOP
            };
            taken.push(painter.text(
                Pos2::new(x, bar.bottom() + 5.0),
                align,
                format_m(v),
                font.clone(),
                text,
            ));
        }
        for &(v, p) in ticks.iter().take(last).skip(1) {
            let x = bar.left() + p as f32 * width;
            let galley = painter.layout_no_wrap(format_m(v), font.clone(), text);
            let r = egui::Align2::CENTER_TOP
                .anchor_size(Pos2::new(x, bar.bottom() + 5.0), galley.size());
            if taken
                .iter()
                .any(|t| t.expand2(Vec2::new(4.0, 0.0)).intersects(r))
            {
                continue;
            }
            painter.galley(r.min, galley, text);
            taken.push(r);
        }
    });
}

/// Where the heatmap's parts go: the column headers along the top, the cells from `origin`
/// (the row names are a column of their own, [`row_names_ui`]).
#[derive(Clone, Copy)]
struct HeatmapGrid {
    rect: Rect,
    origin: Pos2,
    cell_w: f32,
    cell_h: f32,
    nrows: usize,
    ncols: usize,
}

/// Width of the row labels, points.
const ROW_LABEL_W: f32 = 110.0;
/// Height of a row, points.
const CELL_H: f32 = 19.0;
/// The narrowest cell, points: one that still holds its value.
const MIN_CELL_W: f32 = 56.0;

impl HeatmapGrid {
    /// The size of `nrows` by `ncols` cells `cell_w` wide under a header row `header_h` tall.
    fn size(cell_w: f32, header_h: f32, nrows: usize, ncols: usize) -> Vec2 {
        Vec2::new(cell_w * ncols as f32, header_h + CELL_H * nrows as f32)
    }

    /// The width of a cell of `ncols` in `available_w`.
    fn cell_w(available_w: f32, ncols: usize) -> f32 {
        ((available_w - 8.0) / ncols.max(1) as f32).clamp(MIN_CELL_W, 120.0)
    }

    fn new(rect: Rect, (cell_w, header_h): (f32, f32), nrows: usize, ncols: usize) -> Self {
        Self {
            rect,
            origin: rect.min + Vec2::new(0.0, header_h),
            cell_w,
            cell_h: CELL_H,
            nrows,
            ncols,
        }
    }

    fn cell_rect(&self, i: usize, j: usize) -> Rect {
        Rect::from_min_size(
            self.origin + Vec2::new(j as f32 * self.cell_w, i as f32 * self.cell_h),
            Vec2::new(self.cell_w, self.cell_h),
        )
    }

    /// The row and column of the cell under `pointer`.
    fn cell_at(&self, pointer: Pos2) -> Option<(usize, usize)> {
        let d = pointer - self.origin;
        (d.x >= 0.0 && d.y >= 0.0)
            .then(|| ((d.y / self.cell_h) as usize, (d.x / self.cell_w) as usize))
            .filter(|&(i, j)| i < self.nrows && j < self.ncols)
    }
}

/// The heatmap under `headers`, a column `cell_w` wide; returns the action of a clicked cell.
fn heatmap_ui(
    ui: &mut egui::Ui,
    job: &Job<SensitivityList<SchemeColumn>>,
    scale: Option<LogColorScale>,
    scenario: &Scenario,
    (headers, cell_w): (&ColumnHeaders, f32),
) -> Option<DesignAction> {
    let list = job.list();
    let terms = ErrorTerm::all();
    let (nrows, ncols) = (terms.len(), list.columns.len());
    let size = HeatmapGrid::size(cell_w, headers.height, nrows, ncols);
    let (rect, response) = ui.allocate_exact_size(size, Sense::click());
    let grid = HeatmapGrid::new(rect, (cell_w, headers.height), nrows, ncols);
    let painter = ui.painter_at(rect);
    column_headers(ui, &painter, &grid, (&list.columns, headers), scenario);
    let show_values = grid.cell_w >= MIN_CELL_W;
    for (i, term) in terms.iter().enumerate() {
        // A line between tables, drawn before the row's cells as they overlap it.
        if i > 0 && terms[i - 1].table != term.table {
            let y = grid.origin.y + i as f32 * grid.cell_h;
            table_line(ui, &painter, grid.rect.x_range(), y);
        }
        for j in 0..ncols {
            let cell = job.outputs().get(i * ncols + j);
            let r = grid.cell_rect(i, j).shrink(0.5);
            cell_ui(ui, &painter, r, cell, scale, show_values);
        }
    }
    header_tooltip(&response, &grid, &list.columns, scenario);
    // The row and column under the pointer, or where a tap went: a finger's lift ends the
    // pointer in the frame of the tap, which then has no hover position.
    let at = if response.clicked() {
        response.interact_pointer_pos()
    } else {
        response.hover_pos()
    };
    let (i, j) = at.and_then(|p| grid.cell_at(p))?;
    painter.rect_stroke(
        grid.cell_rect(i, j),
        1.0,
        Stroke::new(2.0, Color32::WHITE),
        StrokeKind::Inside,
    );
    let index = i * ncols + j;
    let (Some(term), Some(column), Some(spec)) =
        (terms.get(i), list.columns.get(j), list.specs.get(index))
    else {
        return None;
    };
    let size = list.sizes.get(term.table);
    let cell = job.outputs().get(index).copied();
    let response = response.on_hover_ui_at_pointer(|ui| {
        cell_tooltip(
            ui,
            *term,
            size,
            (&column.label, &column.describe(scenario)),
            cell,
        );
    });
    response
        .clicked()
        .then(|| cell_action(*term, size, column, spec))
}

/// What the scheme of the column header under the pointer runs, on hover (a preset's rate and
/// dwell, and whether the dwell is its default).
fn header_tooltip(
    response: &egui::Response,
    grid: &HeatmapGrid,
    columns: &[SchemeColumn],
    scenario: &Scenario,
) {
    let Some(d) = response.hover_pos().map(|p| p - grid.origin) else {
        return;
    };
    if d.y < 0.0 && d.x >= 0.0 {
        if let Some(column) = columns.get((d.x / grid.cell_w) as usize) {
            response
                .clone()
                .on_hover_text_at_pointer(column.describe(scenario));
        }
    }
}

/// The columns' names (`headers`, laid out for `columns`), in their colour when current or not
/// a preset.
fn column_headers(
    ui: &egui::Ui,
    painter: &egui::Painter,
    grid: &HeatmapGrid,
    (columns, headers): (&[SchemeColumn], &ColumnHeaders),
    scenario: &Scenario,
) {
    let text = ui.visuals().text_color();
    let colors = columns.iter().map(|column| {
        if column.is_current(scenario) || column.scheme.is_some() {
            crate::gui::theme::text_ink(ui.visuals(), column.color)
        } else {
            text
        }
    });
    let row = Rect::from_min_max(grid.rect.min, Pos2::new(grid.rect.right(), grid.origin.y));
    headers.paint(ui, painter, row, grid.cell_w, colors);
}

/// The row names, a column beside the cells at their rows' heights: each a label (a test
/// finds it), with the line between tables the cells have too.
fn row_names_ui(ui: &mut egui::Ui, header_h: f32) {
    ui.vertical(|ui| {
        ui.spacing_mut().item_spacing.y = 0.0;
        ui.allocate_exact_size(Vec2::new(ROW_LABEL_W, header_h), Sense::hover());
        let terms = ErrorTerm::all();
        for (i, term) in terms.iter().enumerate() {
            let (rect, response) =
                ui.allocate_exact_size(Vec2::new(ROW_LABEL_W, CELL_H), Sense::hover());
            let name = term_label(*term);
            let painter = ui.painter_at(rect);
            painter.text(
                rect.left_center() + Vec2::new(4.0, 0.0),
                egui::Align2::LEFT_CENTER,
                &name,
                egui::FontId::proportional(12.0),
                ui.visuals().text_color(),
            );
            if i > 0 && terms[i - 1].table != term.table {
                table_line(ui, &painter, rect.x_range(), rect.top());
            }
            response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &name));
        }
    });
}

/// The line above a row where a new table starts, across `x` at `y`.
fn table_line(ui: &egui::Ui, painter: &egui::Painter, x: egui::Rangef, y: f32) {
    painter.line_segment(
        [Pos2::new(x.min, y), Pos2::new(x.max, y)],
        Stroke::new(1.5, ui.visuals().window_fill()),
    );
}

/// One cell in `r`: its colour and (with `show_value`) its value, or a placeholder until it is
/// computed.
fn cell_ui(
    ui: &egui::Ui,
    painter: &egui::Painter,
    r: Rect,
    cell: Option<&Cell>,
    scale: Option<LogColorScale>,
    show_value: bool,
) {
    let small = egui::FontId::proportional(11.0);
    match (cell, scale) {
        (Some(cell), Some(scale)) => {
            let fill = scale.color(cell.position_error_m);
            painter.rect_filled(r, 1.0, fill);
            if show_value {
                painter.text(
                    r.center(),
                    egui::Align2::CENTER_CENTER,
                    format_m(cell.position_error_m),
                    small,
                    text_color_on(fill),
                );
            }
        }
        _ => {
            painter.rect_filled(r, 1.0, ui.visuals().faint_bg_color);
            painter.text(
                r.center(),
                egui::Align2::CENTER_CENTER,
                "…",
                small,
                ui.visuals().weak_text_color(),
            );
        }
    }
}

/// What a click on a cell asks: its one-term scenario, named after the cell, in the main view.
pub fn cell_action(
    term: ErrorTerm,
    size: f64,
    column: &SchemeColumn,
    spec: &crate::design::sensitivity::CellSpec,
) -> DesignAction {
    let mut scenario = spec.scenario.clone();
    scenario.name = format!(
        "{} = {} alone, {}",
        term.name(),
        unit_text(term.table, size),
        column.label
    );
    DesignAction::Load {
        scenario,
        notice: Some(format!(
            "loaded {} = {} alone under {}; the Sensitivity matrix tab goes back",
            term.name(),
            unit_text(term.table, size),
            column.label
        )),
        show_run: true,
    }
}

/// A cell's numbers; `(label, scheme)` name its column and say what the column runs.
fn cell_tooltip(
    ui: &mut egui::Ui,
    term: ErrorTerm,
    size: f64,
    (label, scheme): (&str, &str),
    cell: Option<Cell>,
) {
    ui.label(
        RichText::new(format!(
            "{} = {} under {label}",
            term.name(),
            unit_text(term.table, size),
        ))
        .strong(),
    );
    ui.weak(scheme);
    let Some(cell) = cell else {
        ui.weak("not computed yet");
        return;
    };
    egui::Grid::new("cell_tooltip")
        .num_columns(2)
        .show(ui, |ui| {
            ui.label("position error, end");
            ui.monospace(format!(
                "{} ({:.4} nmi)",
                format_m(cell.position_error_m),
                cell.position_error_m / super::super::model::M_PER_NMI
            ));
            ui.end_row();
            ui.label("largest over the run");
            ui.monospace(format_m(cell.max_position_error_m));
            ui.end_row();
            ui.label("residual drift E N U");
            match cell.residual_drift_deg_h {
                Some(d) => ui.monospace(format!("{} °/h", format_drift3(d))),
                None => ui.weak("no rotation: none"),
            };
            ui.end_row();
            let phi = cell.final_phi_rad * ARCSEC_PER_RAD;
            ui.label("final φ E N U");
            ui.monospace(format!("{:+.3} {:+.3} {:+.3} \"", phi.x, phi.y, phi.z));
            ui.end_row();
        });
    ui.weak("click: load this cell's scenario into the main view");
}
