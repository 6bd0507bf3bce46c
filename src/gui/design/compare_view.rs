//! Compare schemes: the current IMU under every preset (and the current custom scheme), the
//! runs overlaid (position error, heading error `phi_U`, level tilt) and ranked in a table by
//! the position error at the end of the run. A click on a row makes its scheme the current one.

use super::jobs::{CompareList, Job};
use super::{format_m, heading, is_current, scheme_color, scheme_label, DesignAction};
use crate::design::compare::SchemeRun;
use crate::engine::mounting::ARCSEC_PER_RAD;
use crate::gui::model::{M_PER_NMI, S_PER_H};
use crate::scenario::Scenario;
use eframe::egui::{self, RichText};
use egui_plot::{AxisHints, Corner, Legend, Line, Plot, PlotPoints};

/// The smallest position error the log plot shows, m (a run starts at zero).
pub const LOG_FLOOR_M: f64 = 1e-3;

/// The view's own settings.
#[derive(Clone, Debug)]
pub struct CompareUi {
    /// Position error on a log axis (the schemes differ by decades).
    pub log_position: bool,
}

impl Default for CompareUi {
    fn default() -> Self {
        Self { log_position: true }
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

/// The label of a ranked row (also what a test clicks): `"1. reversing"`.
pub fn row_label(rank: usize, run: &SchemeRun) -> String {
    format!("{}. {}", rank + 1, scheme_label(run.choice))
}

/// Draws the view; a clicked row asks to make its scheme current.
pub fn compare_ui(
    ui: &mut egui::Ui,
    state: &mut CompareUi,
    job: Option<&Job<CompareList>>,
    scenario: &Scenario,
) -> Option<DesignAction> {
    heading(
        ui,
        "Compare schemes",
        "The current IMU (its errors and attitude) under every scheme, ranked by the position \
         error at the end of the run. Click a row to make its scheme the current one.",
    );
    let job = job?;
    if let Some(e) = job.error() {
        ui.colored_label(ui.visuals().error_fg_color, e.to_string());
        return None;
    }
    // The ranking while the runs come in, the final one when all are done.
    let mut runs: Vec<SchemeRun> = match job.result() {
        Some(r) => r.clone(),
        None => job.outputs().to_vec(),
    };
    crate::design::compare::rank(&mut runs);
    // A narrow window scrolls the table sideways rather than squeezing its numbers.
    let action = egui::ScrollArea::horizontal()
        .id_salt("compare_table_scroll")
        .show(ui, |ui| table_ui(ui, &runs, scenario))
        .inner;
    ui.add_space(6.0);
    plots_ui(ui, state, &runs, scenario);
    action
}

fn table_ui(ui: &mut egui::Ui, runs: &[SchemeRun], scenario: &Scenario) -> Option<DesignAction> {
    let mut action = None;
    let a = ARCSEC_PER_RAD;
    egui::Grid::new("compare_table")
        .num_columns(6)
        .striped(true)
        .spacing([14.0, 3.0])
        .show(ui, |ui| {
            ui.label(RichText::new("scheme (ranked)").strong());
            ui.label(RichText::new("period").strong());
            ui.label(RichText::new("residual drift E N U (°/h)").strong())
                .on_hover_text(
                    "Mean per-period ∫ε^n dt over the run divided by the time: what the scheme \
                     leaves of the drift on average.",
                );
            ui.label(RichText::new("final φ E N U (\")").strong());
            ui.label(RichText::new("position error").strong())
                .on_hover_text("At the end of the run: the ranking.");
            ui.label(RichText::new("max over run").strong());
            ui.end_row();
            for (rank, run) in runs.iter().enumerate() {
                let current = is_current(run.choice, scenario);
                let text = RichText::new(row_label(rank, run)).color(scheme_color(run.choice));
                let r = ui
                    .selectable_label(current, text)
                    .on_hover_text("Make this the current scheme.");
                if r.clicked() && !current {
                    action = Some(DesignAction::Load {
                        scenario: run.scenario.clone(),
                        notice: Some(format!(
                            "scheme {} (from the comparison)",
                            scheme_label(run.choice)
                        )),
                        show_run: false,
                    });
                }
                match run.output.rotation_period_s {
                    Some(p) => ui.monospace(format!("{p:.0} s")),
                    None => ui.weak("static"),
                };
                match run.residual_drift_deg_h() {
                    Some(d) => ui.monospace(super::format_drift3(d)),
                    None => ui.weak("no rotation"),
                };
                let phi = run.output.final_sample.state.phi_n * a;
                ui.monospace(format!("{:+9.2} {:+9.2} {:+9.2}", phi.x, phi.y, phi.z));
                let pos = run.output.final_sample.position_error_m;
                ui.monospace(format!("{} ({:.3} nmi)", format_m(pos), pos / M_PER_NMI));
                ui.monospace(format_m(run.max_position_error_m));
                ui.end_row();
            }
        });
    action
}

/// One legend, on the position plot, where the lines leave room (the table's colours name the
/// lines of the other two).
fn legend() -> Legend {
    Legend::default()
        .position(Corner::RightBottom)
        .background_alpha(0.6)
}

fn plots_ui(ui: &mut egui::Ui, state: &mut CompareUi, runs: &[SchemeRun], scenario: &Scenario) {
    ui.horizontal(|ui| {
        ui.checkbox(&mut state.log_position, "position error on a log axis")
            .on_hover_text(
                "The schemes differ by decades: on a linear axis the best ones sit on zero.",
            );
        ui.weak("colours as in the table; the current scheme drawn thicker");
    });
    let series: Vec<(&SchemeRun, CompareSeries)> =
        runs.iter().map(|r| (r, CompareSeries::of(r))).collect();
    let spacing = ui.spacing().item_spacing.x;
    let width = ((ui.available_width() - 2.0 * spacing) / 3.0).max(160.0);
    let height = (ui.available_height() - 4.0).max(180.0);
    let duration_h = scenario.run.duration_h;
    let link = egui::Id::unique("compare_time_axis");
    let hours_axis = || vec![AxisHints::new_x().label("t (h)").label_spacing(28.0..=40.0)];
    let log = state.log_position;
    ui.horizontal(|ui| {
        let mut plot = Plot::new("compare_position")
            .width(width)
            .height(height)
            .legend(legend())
            .link_axis(link, [true, false])
            .link_cursor(link, [true, false])
            .custom_x_axes(hours_axis())
            .include_x(0.0)
            .include_x(duration_h)
            .allow_scroll(false);
        plot = if log {
            plot.custom_y_axes(vec![AxisHints::new_y()
                .label("position error (log)")
                .formatter(|mark, _| format_m(10f64.powf(mark.value)))])
        } else {
            plot.y_axis_label("position error (m)").include_y(0.0)
        };
        plot.show(ui, |p| {
            for (run, s) in &series {
                let points: PlotPoints<'static> = s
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
                p.line(
                    Line::new(scheme_label(run.choice), points)
                        .color(scheme_color(run.choice))
                        .width(if is_current(run.choice, scenario) {
                            2.5
                        } else {
                            1.5
                        }),
                );
            }
        });
        for (id, label, pick) in [
            (
                "compare_phi_u",
                "heading error φ_U (arcsec)",
                (|s: &CompareSeries| &s.phi_u_arcsec) as fn(&CompareSeries) -> &Vec<[f64; 2]>,
            ),
            (
                "compare_tilt",
                "level tilt |φ_E, φ_N| (arcsec)",
                |s: &CompareSeries| &s.tilt_arcsec,
            ),
        ] {
            Plot::new(id)
                .width(width)
                .height(height)
                .link_axis(link, [true, false])
                .link_cursor(link, [true, false])
                .custom_x_axes(hours_axis())
                .y_axis_label(label)
                .include_x(0.0)
                .include_x(duration_h)
                .include_y(0.0)
                .allow_scroll(false)
                .show(ui, |p| {
                    for (run, s) in &series {
                        let points: PlotPoints<'static> = pick(s).iter().copied().collect();
                        p.line(
                            Line::new(scheme_label(run.choice), points)
                                .color(scheme_color(run.choice))
                                .width(if is_current(run.choice, scenario) {
                                    2.5
                                } else {
                                    1.5
                                }),
                        );
                    }
                });
        }
    });
}
