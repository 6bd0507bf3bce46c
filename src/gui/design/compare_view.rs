//! Compare schemes: the current IMU under every preset, the user's custom scheme and the
//! schemes added from scenario files and lessons, the runs overlaid (position error, heading
//! error `phi_U`, level tilt) and ranked in a table by the position error at the end of the
//! run. A click on a row makes its scheme the current one.

pub use super::compare_table::{peak_ratio, ranking, ranking_by, row_label, RankBy, PEAK_RATIO};
use super::widgets::{heading, is_one_column, schemes_bar};
use super::{DesignAction, SchemeColumn};
use crate::design::compare::CompareList;
use crate::design::compare::SchemeRun;
use crate::design::job::Job;
use crate::engine::mounting::ARCSEC_PER_RAD;
use crate::gui::format::format_m;
use crate::gui::model::S_PER_H;
use crate::gui::plots::{
    self, envelope, legend_row, Dash, LegendEntry, SeriesStyle, ENVELOPE_PERIODS,
};
use crate::scenario::Scenario;
use eframe::egui::{self, Color32};

/// The smallest position error the log plot shows, m (a run starts at zero).
pub const LOG_FLOOR_M: f64 = 1e-3;

/// The view's own settings.
#[derive(Clone, Debug)]
pub struct CompareUi {
    /// Position error on a log axis (the schemes differ by decades).
    pub log_position: bool,
    /// What the table ranks by.
    pub rank_by: RankBy,
}

impl Default for CompareUi {
    fn default() -> Self {
        Self {
            log_position: true,
            rank_by: RankBy::Final,
        }
    }
}

/// The series a compare plot draws for one run, `[t_h, value]`.
pub struct CompareSeries {
    /// Position error, m.
    pub position_m: Vec<[f64; 2]>,
    /// Heading error `phi_U`, arcsec.
    pub phi_u_arcsec: Vec<[f64; 2]>,
    /// Level tilt `|phi_E, phi_N|`, arcsec.
    pub tilt_arcsec: Vec<[f64; 2]>,
}

impl CompareSeries {
    /// The series of one run.
    pub fn of(run: &SchemeRun) -> Self {
        let samples = &run.output.samples;
        let t = |s: &crate::engine::simulation::NavSample| s.t_s / S_PER_H;
        Self {
            position_m: samples.iter().map(|s| [t(s), s.position_error_m]).collect(),
            phi_u_arcsec: samples
                .iter()
                .map(|s| [t(s), s.state.phi_n.z * ARCSEC_PER_RAD])
                .collect(),
            tilt_arcsec: samples
                .iter()
                .map(|s| {
                    [
                        t(s),
                        s.state.phi_n.x.hypot(s.state.phi_n.y) * ARCSEC_PER_RAD,
                    ]
                })
                .collect(),
        }
    }
}

/// Draws the view; a clicked row asks to make its scheme current.
pub fn compare_ui(
    ui: &mut egui::Ui,
    state: &mut CompareUi,
    job: Option<&Job<CompareList<SchemeColumn>>>,
    scenario: &Scenario,
    added: &[SchemeColumn],
) -> Option<DesignAction> {
    heading(
        ui,
        "Compare schemes",
        &format!(
            "The current IMU (its errors and attitude) under every scheme, ranked by {}. Click \
             a row to make its scheme the current one.",
            state.rank_by.words()
        ),
    );
    let mut action = schemes_bar(ui, added, scenario);
    rank_choice(ui, state);
    let job = job?;
    if let Some(e) = job.error() {
        ui.colored_label(ui.visuals().error_fg_color, e.to_string());
        return action;
    }
    // The runs in list order (each beside its column); the ranking while they come in, the
    // final one when all are done.
    let runs = job.outputs();
    let columns = &job.list().columns;
    let order = ranking_by(runs, state.rank_by);
    let table = super::compare_table::Table {
        runs,
        columns,
        order: &order,
        scenario,
        rank_by: state.rank_by,
    };
    action = action.or(table.ui(ui));
    ui.add_space(6.0);
    plots_ui(ui, state, runs, columns, &order, scenario);
    action
}

/// The choice of what the table ranks by.
fn rank_choice(ui: &mut egui::Ui, state: &mut CompareUi) {
    ui.horizontal_wrapped(|ui| {
        ui.label("rank by:");
        ui.selectable_value(&mut state.rank_by, RankBy::Final, "final position error")
            .on_hover_text(
                "The position error at the end of the run (as `rins-explorer compare`).",
            );
        ui.selectable_value(&mut state.rank_by, RankBy::Max, "max over the run")
            .on_hover_text(
                "The largest position error over the run: a scheme that peaks mid-run and comes \
                 back by the end ranks by its peak.",
            );
    });
}

/// A log axis's tick label: the length at a whole decade, nothing between.
fn log_tick_label(value: f64) -> String {
    if (value - value.round()).abs() < 1e-6 {
        format_m(10f64.powf(value.round()))
    } else {
        String::new()
    }
}

/// One run's series beside its column, as the plots draw them.
type RunSeries<'a> = (&'a SchemeRun, &'a SchemeColumn, CompareSeries);

/// What the three plots share: their size, time range and linked axis, and the scenario whose
/// scheme is drawn thicker.
struct PlotFrame<'a> {
    width: f32,
    height: f32,
    duration_h: f64,
    link: egui::Id,
    scenario: &'a Scenario,
}

impl PlotFrame<'_> {
    /// A plot of the run over time, its x axis linked to the others'.
    fn time_plot(
        &self,
        id: &str,
        y_axis: egui_plot::AxisHints<'static>,
    ) -> egui_plot::Plot<'static> {
        plots::plot(id, self.width, self.height, false)
            .link_axis(self.link, [true, false])
            .link_cursor(self.link, [true, false])
            .custom_x_axes(vec![plots::x_axis("t (h)", false)])
            .custom_y_axes(vec![y_axis])
            .include_x(0.0)
            .include_x(self.duration_h)
    }

    /// A run's line: thicker for the current scheme, with its envelope's window
    /// ([`envelope_window_h`]); a static run's lines are smooth.
    fn style(&self, run: &SchemeRun, column: &SchemeColumn) -> (SeriesStyle, Option<f64>) {
        let width = if column.is_current(self.scenario) {
            2.5
        } else {
            1.5
        };
        let style = SeriesStyle {
            band_alpha: SCHEME_BAND_ALPHA,
            ..SeriesStyle::solid(column.color, width)
        };
        (style, envelope_window_h(run))
    }
}

/// Samples an envelope window of the comparison holds at least: a design run has 600 samples,
/// a few a pixel column, and the band of a pixel column of two or three samples of different
/// phases is a spike per column (hundreds of them overlapping, six schemes deep).
pub const MIN_WINDOW_SAMPLES: f64 = 20.0;

/// Opacity of a scheme's band: lighter than a single series' ([`plots::BAND_ALPHA`]), six
/// schemes' bands overlap.
const SCHEME_BAND_ALPHA: f32 = 0.12;

/// The window (h) of a rotating run's envelope in the comparison's plots: two scheme periods,
/// as in the main plots, but at least [`MIN_WINDOW_SAMPLES`] of the run's samples; `None` for
/// a static IMU, whose series are smooth.
pub fn envelope_window_h(run: &SchemeRun) -> Option<f64> {
    let period_s = run.output.rotation_period_s?;
    let n = run.output.samples.len().max(2) as f64;
    let spacing_h = run.output.final_sample.t_s / S_PER_H / (n - 1.0);
    Some((ENVELOPE_PERIODS * period_s / S_PER_H).max(MIN_WINDOW_SAMPLES * spacing_h))
}

/// The envelope of `points` (`[t_h, value]`) in windows `window_h` long: the least to the
/// largest sample of each window as a light band, their mean as the line. `None`, or a
/// series with too few samples a window, is drawn as a line. Returns whether it drew a band.
pub fn scheme_envelope(
    p: &mut egui_plot::PlotUi<'_>,
    name: &str,
    points: &[[f64; 2]],
    style: SeriesStyle,
    window_h: Option<f64>,
) -> bool {
    let range = points
        .iter()
        .map(|q| q[0])
        .filter(|t| t.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), t| {
            (lo.min(t), hi.max(t))
        });
    let columns = window_h.and_then(|w| match envelope::decimate(points, range, w) {
        envelope::Decimated::Envelope(columns) => Some(columns),
        envelope::Decimated::Line(_) => None,
    });
    // The scheme's hue, dark enough for a light theme's plot.
    let style = SeriesStyle {
        color: crate::gui::theme::ink_in(p.ctx(), style.color),
        ..style
    };
    let line = |points: egui_plot::PlotPoints<'static>| {
        egui_plot::Line::new(name, points)
            .color(style.color)
            .width(style.width)
    };
    let Some(columns) = columns else {
        p.line(line(points.iter().copied().collect()));
        return false;
    };
    for run in envelope::runs(&columns) {
        let (xs, lo, hi) = envelope::band(run, 0.0);
        p.add(
            egui_plot::FilledArea::new(format!("{name}: least to largest"), &xs, &lo, &hi)
                .fill_color(style.color.gamma_multiply(style.band_alpha))
                .allow_hover(false),
        );
        p.line(line(envelope::mean_line(run).into_iter().collect()));
    }
    true
}

fn plots_ui(
    ui: &mut egui::Ui,
    state: &mut CompareUi,
    runs: &[SchemeRun],
    columns: &[SchemeColumn],
    order: &[usize],
    scenario: &Scenario,
) {
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut state.log_position, "position error on a log axis")
            .on_hover_text(
                "The schemes differ by decades: on a linear axis the best ones sit on zero.",
            );
        ui.weak("the current scheme drawn thicker");
    });
    let band_id = egui::Id::unique("compare_band");
    plots_legend(ui, columns, order, band_id);
    let series: Vec<RunSeries<'_>> = runs
        .iter()
        .zip(columns)
        .map(|(r, c)| (r, c, CompareSeries::of(r)))
        .collect();
    let spacing = ui.spacing().item_spacing.x;
    let one_column = is_one_column(ui);
    let (width, height) = if one_column {
        // A phone: one plot under another, as wide as the page, which scrolls.
        (ui.available_width(), 220.0)
    } else {
        (
            ((ui.available_width() - 2.0 * spacing) / 3.0).max(160.0),
            (ui.available_height() - 4.0).max(180.0),
        )
    };
    let frame = PlotFrame {
        width,
        height,
        duration_h: scenario.run.duration_h,
        link: egui::Id::unique("compare_time_axis"),
        scenario,
    };
    let log = state.log_position;
    let layout = if one_column {
        egui::Layout::top_down(egui::Align::Min)
    } else {
        egui::Layout::left_to_right(egui::Align::Center)
    };
    let band = ui
        .with_layout(layout, |ui| {
            let position = position_plot(ui, &frame, &series, log);
            let phi_u = angle_plot(
                ui,
                &frame,
                ("compare_phi_u", "heading error φ_U (arcsec)"),
                &series,
                |s| &s.phi_u_arcsec,
            );
            let tilt = angle_plot(
                ui,
                &frame,
                ("compare_tilt", "level tilt |φ_E, φ_N| (arcsec)"),
                &series,
                |s| &s.tilt_arcsec,
            );
            position | phi_u | tilt
        })
        .inner;
    ui.data_mut(|d| d.insert_temp(band_id, band));
}

/// One legend for the three plots, above them, in the table's order; the envelope's entry when
/// a plot drew one last frame (noted under `band_id`).
fn plots_legend(ui: &mut egui::Ui, columns: &[SchemeColumn], order: &[usize], band_id: egui::Id) {
    let mut entries: Vec<LegendEntry> = order
        .iter()
        .filter_map(|&i| columns.get(i))
        .map(|c| LegendEntry::new(c.color, Dash::Solid, c.label.clone()))
        .collect();
    if ui.data(|d| d.get_temp::<bool>(band_id)).unwrap_or(false) {
        entries.push(LegendEntry::band(Color32::GRAY));
    }
    legend_row(ui, &entries);
}

/// Every run's position error, on a log axis (whole decades) or a linear one from zero;
/// returns whether a run drew an envelope.
fn position_plot(
    ui: &mut egui::Ui,
    frame: &PlotFrame<'_>,
    series: &[RunSeries<'_>],
    log: bool,
) -> bool {
    let position_label = if log {
        "position error (log scale)"
    } else {
        "position error (m)"
    };
    let mut y_axis = plots::y_axis(position_label);
    if log {
        y_axis = y_axis.formatter(|mark, _| log_tick_label(mark.value));
    }
    let mut plot = frame.time_plot("compare_position", y_axis);
    plot = if log {
        // Ticks on whole decades (1-2-5 steps of decades when they crowd).
        plot.y_grid_spacer(|input| plots::tick_marks(input, plots::Y_LABEL_PX, true))
    } else {
        plot.include_y(0.0)
    };
    let mut band = false;
    let plot = crate::gui::touch::plot(ui, "compare_position", plot);
    plot.show(ui, |p| {
        for (run, column, s) in series {
            let points: Vec<[f64; 2]> = s
                .position_m
                .iter()
                .map(|&[t, m]| {
                    if log {
                        [t, m.max(LOG_FLOOR_M).log10()]
                    } else {
                        [t, m]
                    }
                })
                .collect();
            let (style, window) = frame.style(run, column);
            band |= scheme_envelope(p, &column.label, &points, style, window);
        }
    });
    band
}

/// One angle of every run (`pick` of its series) under `(id, label)`, from zero; returns
/// whether a run drew an envelope.
fn angle_plot(
    ui: &mut egui::Ui,
    frame: &PlotFrame<'_>,
    (id, label): (&str, &str),
    series: &[RunSeries<'_>],
    pick: fn(&CompareSeries) -> &Vec<[f64; 2]>,
) -> bool {
    let mut band = false;
    let plot = frame.time_plot(id, plots::y_axis(label)).include_y(0.0);
    crate::gui::touch::plot(ui, id, plot).show(ui, |p| {
        for (run, column, s) in series {
            let (style, window) = frame.style(run, column);
            band |= scheme_envelope(p, &column.label, pick(s), style, window);
        }
    });
    band
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_log_axis_labels_whole_decades_only() {
        assert_eq!(log_tick_label(3.0), "1.00 km");
        assert_eq!(log_tick_label(0.0), "1.0 m");
        assert_eq!(log_tick_label(-2.0), "10 mm");
        assert_eq!(log_tick_label(2.5), "");
    }
}
