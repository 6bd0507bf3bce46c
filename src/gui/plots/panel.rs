//! The plots panel: `eps^n` over a few periods, the accumulation per period beside eq. (17),
//! and the navigation error over the run. The run-wide plots share their time axis; every plot
//! draws a cursor at the current time, and a click on a plot moves the time there.

use super::cell::PlotCell;
use super::computing::{front, pending_text, put_text, run_pending};
use super::cursor::{time_cursor, CURSOR};
use super::marks::{draw_marks, position_scale, room_for_marks, MarkedPlot, PlotMark};
use super::{
    dense_series, legend_row, periods, plot, x_axis, y_axis, y_label_for, Dash, LegendEntry,
    SeriesStyle, BAND_LEGEND, ENU_COLORS, ENU_LIGHT,
};
use crate::gui::model::{Plotted, M_PER_NMI, S_PER_H};
use eframe::egui::{self, Color32};
use egui_plot::{AxisHints, HPlacement, Line, PlotPoints, PlotUi};

const POSITION: Color32 = Color32::from_rgb(230, 170, 80);
/// The exact strapdown's position error, dashed over the linear model's.
const EXACT: Color32 = Color32::from_rgb(235, 235, 240);
const ENU: [&str; 3] = ["E", "N", "U"];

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

/// Scheme periods in the window of the run-wide plots' envelopes.
pub const ENVELOPE_PERIODS: f64 = 2.0;

/// What [`plots_ui`] reports back.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlotsOutcome {
    /// A time (s) the user clicked, if any.
    pub clicked_s: Option<f64>,
    /// Whether the `eps^n` plot was panned or zoomed away from the cursor's window.
    pub eps_detached: bool,
    /// The user asked the `eps^n` plot to follow the cursor again.
    pub follow_requested: bool,
    /// Where each plot went: the `eps^n`, period, angle and position plots.
    pub cells: [PlotCell; 4],
}

/// Where the four plots go: two by two, or one per row, each cell `width` by `height` under a
/// legend line.
struct PlotGrid {
    one_column: bool,
    width: f32,
    height: f32,
}

/// The height of a plot's legend line above it.
const LEGEND_H: f32 = 20.0;

impl PlotGrid {
    fn new(ui: &egui::Ui, one_column: bool) -> Self {
        let spacing = ui.spacing().item_spacing;
        let (width, height) = if one_column {
            (ui.available_width().max(120.0), 220.0)
        } else {
            (
                ((ui.available_width() - spacing.x) / 2.0).max(120.0),
                ((ui.available_height() - spacing.y) / 2.0 - LEGEND_H).max(100.0),
            )
        };
        Self {
            one_column,
            width,
            height,
        }
    }

    /// A row of two cells (a column of them on a narrow window).
    fn row<R>(&self, ui: &mut egui::Ui, add: impl FnOnce(&mut egui::Ui) -> R) -> R {
        if self.one_column {
            add(ui)
        } else {
            ui.horizontal_top(add).inner
        }
    }

    /// One plot's cell, its legend included.
    fn cell<R>(&self, ui: &mut egui::Ui, add: impl FnOnce(&mut egui::Ui) -> R) -> R {
        let width = self.width;
        ui.allocate_ui_with_layout(
            egui::vec2(width, self.height + LEGEND_H),
            egui::Layout::top_down(egui::Align::Min),
            |ui| {
                ui.set_width(width);
                add(ui)
            },
        )
        .inner
    }
}

/// What every plot reads: the plotted run, the time, and the run-wide plots' shared axis.
struct PlotFrame<'a> {
    plotted: &'a Plotted,
    /// The current time, s.
    t_s: f64,
    duration_s: f64,
    /// The plots' width, points.
    width: f32,
    /// The run-wide plots' shared time axis.
    link: egui::Id,
    /// The envelope's window, h; `None` for a static IMU.
    cycle_h: Option<f64>,
    /// The lesson's numbers to mark (none outside the presenting mode).
    marks: &'a [PlotMark],
}

impl PlotFrame<'_> {
    fn t_h(&self) -> f64 {
        self.t_s / S_PER_H
    }

    /// A plot over the whole run, in hours, its time axis linked to the other run-wide plot's,
    /// room for its marks of the lesson's numbers (`marked`); `band_id` notes whether it drew
    /// an envelope (its axis label says so).
    fn run_plot(
        &self,
        ui: &egui::Ui,
        id: &str,
        marked: MarkedPlot,
        band_id: egui::Id,
        y_axis: AxisHints<'static>,
    ) -> egui_plot::Plot<'static> {
        let plot = plot(id, self.width, ui.available_height().max(80.0), false);
        let plot = room_for_marks(self.marks, marked)
            .into_iter()
            .fold(plot, |p, y| p.include_y(y))
            .link_axis(self.link, [true, false])
            .link_cursor(self.link, [true, false])
            .custom_x_axes(vec![hours_axis(band_drawn(ui, band_id))])
            .custom_y_axes(vec![y_axis])
            .include_x(0.0)
            .include_x(self.duration_s / S_PER_H);
        crate::gui::touch::plot(ui, id, plot)
    }
}

/// Draws the four plots in `ui`, two by two, or one per row when `one_column`, with `marks`
/// (the lesson's numbers) on the plots they are on. `follow_eps` puts the `eps^n` plot back on
/// the cursor's window (on Play, or when the window moved) after a drag or zoom detached it.
pub fn plots_ui(
    ui: &mut egui::Ui,
    plotted: &Plotted,
    t_s: f64,
    duration_s: f64,
    follow_eps: bool,
    one_column: bool,
    marks: &[PlotMark],
) -> PlotsOutcome {
    let grid = PlotGrid::new(ui, one_column);
    let frame = PlotFrame {
        plotted,
        t_s,
        duration_s,
        width: grid.width,
        link: egui::Id::unique("run_time_axis"),
        // An envelope's window: two scheme periods. Whole periods, so that the mean averages
        // the swing within a period out; two, because the run's samples catch only some of a
        // period's stops (2000 samples over 72 h are one every 130 s) and a window of one would
        // leave the band's height to chance. A static IMU's series are smooth lines.
        cycle_h: (plotted.rotates && plotted.period_s > 0.0)
            .then(|| ENVELOPE_PERIODS * plotted.period_s / S_PER_H),
        marks,
    };
    let mut cells = [PlotCell::default(); 4];
    let [eps_cell, periods_cell, phi_cell, position_cell] = &mut cells;
    let (mut out, periods_clicked) = grid.row(ui, |ui| {
        (
            grid.cell(ui, |ui| eps_plot(ui, &frame, follow_eps, eps_cell)),
            grid.cell(ui, |ui| {
                let (t_s, width) = (frame.t_s, frame.width);
                let over = |p: &mut PlotUi<'_>| draw_marks(p, marks, MarkedPlot::Periods);
                let room = room_for_marks(marks, MarkedPlot::Periods);
                periods::periods_plot(ui, frame.plotted, t_s, width, periods_cell, over, &room)
            }),
        )
    });
    let (phi_clicked, position_clicked) = grid.row(ui, |ui| {
        (
            grid.cell(ui, |ui| phi_plot(ui, &frame, phi_cell)),
            grid.cell(ui, |ui| position_plot(ui, &frame, position_cell)),
        )
    });
    out.cells = cells;
    out.clicked_s = out
        .clicked_s
        .or(periods_clicked)
        .or(phi_clicked)
        .or(position_clicked);
    out
}

/// `eps^n` over the window, time in s, with its legend; says so over the plot when a drag or
/// zoom left the cursor's window.
fn eps_plot(
    ui: &mut egui::Ui,
    frame: &PlotFrame<'_>,
    follow_eps: bool,
    cell: &mut PlotCell,
) -> PlotsOutcome {
    let plotted = frame.plotted;
    let entries: Vec<_> = (0..3)
        .map(|c| LegendEntry::new(ENU_COLORS[c], Dash::Solid, format!("ε_{}", ENU[c])))
        .collect();
    cell.legend = legend_row(ui, &entries);
    // Zero and the data's extremes in view: a constant drift (a bias on a static IMU) must read
    // as its value, not as a line in a range egui picks for a flat series.
    let (eps_lo, eps_hi) = plotted
        .eps_n_deg_h
        .iter()
        .flat_map(|v| v[1..].iter().copied())
        .filter(|v| v.is_finite())
        .fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let height = ui.available_height().max(80.0);
    let (y_label, y_name) = y_label_for(ui, "ε^n (°/h)", "°/h", height);
    cell.y_name = y_name;
    let eps = plot("plot_eps", frame.width, height, false)
        .include_y(eps_lo * 1.1)
        .include_y(eps_hi * 1.1)
        .custom_x_axes(vec![x_axis("t (s)", false)])
        .custom_y_axes(vec![y_axis(&y_label)]);
    let resp = crate::gui::touch::plot(ui, "plot_eps", eps).show(ui, |p| {
        if follow_eps {
            p.set_auto_bounds(true);
        }
        for c in 0..3 {
            p.line(
                Line::new(
                    format!("ε_{} (°/h)", ENU[c]),
                    series(&plotted.eps_n_deg_h, c),
                )
                .color(crate::gui::theme::ink_in(p.ctx(), ENU_COLORS[c])),
            );
        }
        let clicked = time_cursor(p, Some(frame.t_s), |x_s| x_s);
        (clicked, !p.auto_bounds().any())
    });
    let eps_detached = resp.inner.1;
    cell.set_plot(ui, resp.response.rect);
    if plotted.eps_n_deg_h.is_empty() {
        put_text(ui, Some(resp.response.rect), pending_text(plotted.coverage));
    }
    PlotsOutcome {
        clicked_s: resp.inner.0,
        eps_detached,
        follow_requested: eps_detached && follow_button(ui, resp.response.rect),
        ..PlotsOutcome::default()
    }
}

/// Over the `eps^n` plot's corner: the view left the cursor, with the way back. Returns whether
/// it was clicked.
fn follow_button(ui: &mut egui::Ui, plot_rect: egui::Rect) -> bool {
    let r = plot_rect;
    let size = egui::vec2(250.0f32.min(r.width() - 8.0), 18.0);
    let at = egui::Rect::from_min_size(r.right_top() + egui::vec2(-size.x - 4.0, 4.0), size);
    let button = egui::Button::new(
        egui::RichText::new("view detached from the cursor: follow")
            .small()
            .color(crate::gui::theme::text_ink(ui.visuals(), CURSOR)),
    );
    ui.put(at, button)
        .on_hover_text(
            "The plot was dragged or zoomed away from the current time. Click (or Play, or \
             double-click the plot) to follow the cursor again.",
        )
        .clicked()
}

/// `phi` beside the paper's accumulated angle over the run, with its legend; returns a clicked
/// time, s.
fn phi_plot(ui: &mut egui::Ui, frame: &PlotFrame<'_>, cell: &mut PlotCell) -> Option<f64> {
    let plotted = frame.plotted;
    let mut entries: Vec<_> = (0..3)
        .map(|c| LegendEntry::new(ENU_COLORS[c], Dash::Solid, format!("φ_{}", ENU[c])))
        .collect();
    entries.push(
        LegendEntry::many(&ENU_LIGHT, Dash::Dashed, "∫ε^n dt E N U").hover(
            "The paper's accumulated error angle, light shades of the same colours (φ grows \
             like −∫ε^n dt at first).",
        ),
    );
    if !plotted.exact_phi_arcsec.is_empty() {
        entries.push(
            LegendEntry::many(&ENU_COLORS, Dash::Dashed, "φ exact").hover(
                "φ of the exact strapdown (the full nonlinear mechanisation), dashed over the \
                 linear model's.",
            ),
        );
    }
    let band_id = egui::Id::unique("plot_phi_band");
    cell.legend = legend_row(ui, &entries);
    let (y_label, y_name) = y_label_for(ui, "angle (arcsec)", "arcsec", ui.available_height());
    cell.y_name = y_name;
    let mut pending = None;
    let resp = frame
        .run_plot(
            ui,
            "plot_phi",
            MarkedPlot::Angles,
            band_id,
            y_axis(&y_label),
        )
        .show(ui, |p| {
            let mut band = false;
            // The companions first, under the solid lines they are drawn beside.
            let companions = (0..3).map(|c| (c, true));
            for (c, companion) in companions.chain((0..3).map(|c| (c, false))) {
                let (name, points, style) = if companion {
                    (
                        format!("∫ε_{} dt: the paper's accumulated angle", ENU[c]),
                        &plotted.accumulated_arcsec,
                        SeriesStyle::dashed(ENU_LIGHT[c], 1.0),
                    )
                } else {
                    (
                        format!("φ_{}: navigation error", ENU[c]),
                        &plotted.phi_arcsec,
                        SeriesStyle::solid(ENU_COLORS[c], 2.0),
                    )
                };
                band |= dense_series(p, &name, &component(points, c), style, frame.cycle_h);
            }
            exact_phi_series(p, frame);
            pending = front(p, run_pending(plotted).0, frame.duration_s);
            (marks_and_cursor(p, frame, MarkedPlot::Angles), band)
        });
    put_text(ui, pending, run_pending(plotted).1);
    run_plot_done(ui, band_id, cell, resp)
}

/// A run-wide plot's marks of the lesson's numbers and its time cursor; the time a click asks
/// for, s.
fn marks_and_cursor(p: &mut PlotUi<'_>, frame: &PlotFrame<'_>, kind: MarkedPlot) -> Option<f64> {
    draw_marks(p, frame.marks, kind);
    time_cursor(p, Some(frame.t_h()), |x_h| x_h * S_PER_H)
}

/// After a run-wide plot is drawn: notes whether it drew an envelope (its axis label says so
/// next frame), places its cell, and gives the time a click asked for.
fn run_plot_done(
    ui: &egui::Ui,
    band_id: egui::Id,
    cell: &mut PlotCell,
    resp: egui_plot::PlotResponse<(Option<f64>, bool)>,
) -> Option<f64> {
    set_band_drawn(ui, band_id, resp.inner.1);
    cell.set_plot(ui, resp.response.rect);
    resp.inner.0
}

/// The exact strapdown's `phi`, dashed in the components' colours (nothing without it).
fn exact_phi_series(p: &mut PlotUi<'_>, frame: &PlotFrame<'_>) {
    for c in 0..3 {
        let points = component(&frame.plotted.exact_phi_arcsec, c);
        if points.is_empty() {
            return;
        }
        dense_series(
            p,
            &format!("φ_{} exact strapdown", ENU[c]),
            &points,
            SeriesStyle::dashed(ENU_COLORS[c], 1.5),
            frame.cycle_h,
        );
    }
}

/// The exact strapdown's position error, dashed in white over the linear model's (nothing
/// without it).
fn exact_position_series(p: &mut PlotUi<'_>, frame: &PlotFrame<'_>, m_per_unit: f64) {
    let points: Vec<[f64; 2]> = frame
        .plotted
        .exact_position_error_m
        .iter()
        .map(|v| [v[0], v[1] / m_per_unit])
        .collect();
    if !points.is_empty() {
        let style = SeriesStyle::dashed(EXACT, 1.5);
        dense_series(p, "exact strapdown", &points, style, frame.cycle_h);
    }
}

/// The hover text of the position plot: the time and the error in both units.
fn position_hover(hover: &egui_plot::HoverPosition<'_>, m_per_unit: f64) -> Option<String> {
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
}

/// The position error over the run, in metres or nautical miles as its size reads best, with
/// its legend; returns a clicked time, s.
fn position_plot(ui: &mut egui::Ui, frame: &PlotFrame<'_>, cell: &mut PlotCell) -> Option<f64> {
    let plotted = frame.plotted;
    let (unit, m_per_unit) = position_scale(plotted);
    let band_id = egui::Id::unique("plot_position_band");
    let label = format!("position error ({unit})");
    let mut entries = vec![LegendEntry::new(POSITION, Dash::Solid, label.clone())];
    if !plotted.exact_position_error_m.is_empty() {
        entries.push(
            LegendEntry::new(EXACT, Dash::Dashed, "exact strapdown").hover(
                "The exact strapdown's position error: the full nonlinear mechanisation of the \
             same IMU and errors, beside the linear model's.",
            ),
        );
    }
    cell.legend = legend_row(ui, &entries);
    let (y_label, y_name) = y_label_for(ui, &label, unit, ui.available_height());
    cell.y_name = y_name;
    let y = y_axis(&y_label).placement(HPlacement::Left);
    let mut pending = None;
    let resp = frame
        .run_plot(ui, "plot_position", MarkedPlot::Position, band_id, y)
        .label_formatter(|hover| position_hover(hover, m_per_unit))
        .include_y(0.0)
        .show(ui, |p| {
            let points: Vec<[f64; 2]> = plotted
                .position_error_m
                .iter()
                .map(|v| [v[0], v[1] / m_per_unit])
                .collect();
            let style = SeriesStyle::solid(POSITION, 1.5);
            let band = dense_series(p, &label, &points, style, frame.cycle_h);
            exact_position_series(p, frame, m_per_unit);
            pending = front(p, run_pending(plotted).0, frame.duration_s);
            (marks_and_cursor(p, frame, MarkedPlot::Position), band)
        });
    put_text(ui, pending, run_pending(plotted).1);
    run_plot_done(ui, band_id, cell, resp)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gui::format::position_unit;
    use crate::gui::plots::axes::labelled;
    use crate::gui::plots::Y_LABEL_PX;

    #[test]
    fn the_position_axis_is_in_round_units() {
        // Issue 10.14: nautical-mile ticks like 10.799 came from metre ticks.
        assert_eq!(position_unit(900.0), ("m", 1.0));
        assert_eq!(position_unit(5700.0), ("nmi", M_PER_NMI));
        let labels = labelled((0.0, 5700.0 / M_PER_NMI), 150.0, Y_LABEL_PX, false);
        assert!(labels.iter().all(|l| l.len() <= 3), "{labels:?}");
    }
}
