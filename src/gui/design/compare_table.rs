//! The ranked table of Compare schemes: a row per scheme, ranked by the final position error or
//! by its maximum over the run, as the user picks ([`RankBy`]); a scheme whose error peaks far
//! above its final value is marked. The scheme names and both position errors stay in view; the
//! other columns (period, residual drift, final attitude error) scroll sideways on a narrow
//! window, and on a phone each scheme is a block of its own, its name above its numbers.

use super::widgets::is_one_column;
use super::{DesignAction, SchemeColumn};
use crate::design::compare::SchemeRun;
use crate::engine::mounting::ARCSEC_PER_RAD;
use crate::gui::format::{format_drift3, format_m};
use crate::gui::model::M_PER_NMI;
use crate::scenario::Scenario;
use eframe::egui::{self, Color32, RichText};

/// A maximum over the run this many times the final value marks the scheme: ranked by the final
/// value alone it would look better than it is for most of the run.
pub const PEAK_RATIO: f64 = 3.0;

/// The colour of the mark of a scheme whose error peaks far above its final value.
const PEAK_COLOR: Color32 = Color32::from_rgb(240, 170, 90);

/// What the comparison ranks by.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RankBy {
    /// The position error at the end of the run (as `rins-explorer compare` sorts).
    #[default]
    Final,
    /// The largest position error over the run.
    Max,
}

impl RankBy {
    /// What the ranking reads, in words for the header: "the final position error".
    pub fn words(self) -> &'static str {
        match self {
            RankBy::Final => "the final position error",
            RankBy::Max => "the largest position error over the run",
        }
    }

    /// The value of `run` it ranks by, m.
    pub fn value(self, run: &SchemeRun) -> f64 {
        match self {
            RankBy::Final => run.output.final_sample.position_error_m,
            RankBy::Max => run.max_position_error_m,
        }
    }
}

/// The label of a ranked row (also what a test clicks): `"1. reversing"`.
pub fn row_label(rank: usize, label: &str) -> String {
    format!("{}. {label}", rank + 1)
}

/// The indices of `runs` ranked by `by`, smallest first (ties keep their order).
pub fn ranking_by(runs: &[SchemeRun], by: RankBy) -> Vec<usize> {
    let mut order: Vec<usize> = (0..runs.len()).collect();
    order.sort_by(|&a, &b| by.value(&runs[a]).total_cmp(&by.value(&runs[b])));
    order
}

/// The indices of `runs` ranked by the run-length position error, smallest first (ties keep
/// their order), as [`crate::design::compare::rank`] sorts the runs themselves.
pub fn ranking(runs: &[SchemeRun]) -> Vec<usize> {
    ranking_by(runs, RankBy::Final)
}

/// How many times its final value `run`'s error peaks at, when that is more than
/// [`PEAK_RATIO`].
pub fn peak_ratio(run: &SchemeRun) -> Option<f64> {
    let (final_m, max_m) = (
        run.output.final_sample.position_error_m,
        run.max_position_error_m,
    );
    (max_m > PEAK_RATIO * final_m).then(|| max_m / final_m.max(f64::MIN_POSITIVE))
}

/// The header of the ranked column: its name, marked when it is the one ranked by.
fn ranked_header(text: &str, ranked: bool) -> RichText {
    if ranked {
        RichText::new(format!("{text} (ranked)"))
            .strong()
            .underline()
    } else {
        RichText::new(text).strong()
    }
}

/// The table's rows, in rank order, with what they show.
pub(super) struct Table<'a> {
    /// The runs, in the columns' order.
    pub runs: &'a [SchemeRun],
    /// The scheme of each run.
    pub columns: &'a [SchemeColumn],
    /// The runs' indices in rank order.
    pub order: &'a [usize],
    /// The current scenario (its scheme's row is selected).
    pub scenario: &'a Scenario,
    /// What `order` ranks by.
    pub rank_by: RankBy,
}

impl Table<'_> {
    /// The rows in rank order, each with its run and column.
    fn rows(&self) -> impl Iterator<Item = (usize, &SchemeRun, &SchemeColumn)> {
        self.order.iter().enumerate().filter_map(|(rank, &i)| {
            let (run, column) = (self.runs.get(i)?, self.columns.get(i)?);
            Some((rank, run, column))
        })
    }

    /// Draws the table: the names and the position errors fixed at the left, the rest scrolled
    /// sideways. A click on a name asks to make its scheme current.
    pub(super) fn ui(&self, ui: &mut egui::Ui) -> Option<DesignAction> {
        if is_one_column(ui) {
            return self.stacked(ui);
        }
        // One row height in both halves, so that their rows (and stripes) line up: a name is a
        // selectable label, as tall as a button.
        let text_h = ui.text_style_height(&egui::TextStyle::Body);
        let row_h = ui
            .spacing()
            .interact_size
            .y
            .max(text_h + 2.0 * ui.spacing().button_padding.y);
        ui.horizontal_top(|ui| {
            let action = self.fixed_part(ui, row_h);
            ui.add_space(10.0);
            // On a touch screen (a tablet) a vertical swipe on it scrolls the view around it.
            let area = egui::ScrollArea::horizontal();
            crate::gui::touch_sideways::show(ui, area, "compare_table_scroll", |ui| {
                self.scrolled_part(ui, row_h)
            });
            action
        })
        .inner
    }

    /// One column (a phone): a block a scheme, its name above its numbers, nothing scrolled
    /// sideways (issue 16: the sideways scroll took the names away, its bar covered a row).
    fn stacked(&self, ui: &mut egui::Ui) -> Option<DesignAction> {
        let mut action = None;
        ui.label(RichText::new(format!("ranked by {}", self.rank_by.words())).strong());
        let a = ARCSEC_PER_RAD;
        for (rank, run, column) in self.rows() {
            ui.separator();
            if let Some(clicked) = self.name_cell(ui, rank, run, column) {
                action = Some(clicked);
            }
            ui.horizontal_wrapped(|ui| {
                let pos = run.output.final_sample.position_error_m;
                let final_m = format!("{} ({:.3} nmi)", format_m(pos), pos / M_PER_NMI);
                ui.weak("final");
                ui.label(ranked_value(final_m, self.rank_by == RankBy::Final));
                ui.weak("max");
                max_cell(ui, run);
            });
            // A line each, so that no three numbers wrap apart.
            ui.horizontal_wrapped(|ui| {
                match run.output.rotation_period_s {
                    Some(p) => ui.monospace(format!("period {p:.0} s")),
                    None => ui.weak("static"),
                };
                let phi = run.output.final_sample.state.phi_n * a;
                ui.weak("final φ (\")");
                ui.monospace(format!("{:+.2} {:+.2} {:+.2}", phi.x, phi.y, phi.z));
            });
            if let Some(d) = run.residual_drift_deg_h() {
                ui.horizontal_wrapped(|ui| {
                    ui.weak("residual drift (°/h)");
                    ui.monospace(format_drift3(d).trim());
                });
            }
        }
        action
    }

    /// The scheme names (ranked) and the final and largest position errors.
    fn fixed_part(&self, ui: &mut egui::Ui, row_h: f32) -> Option<DesignAction> {
        let mut action = None;
        egui::Grid::new("compare_table_fixed")
            .num_columns(3)
            .striped(true)
            .min_row_height(row_h)
            .spacing([14.0, 3.0])
            .show(ui, |ui| {
                let by = match self.rank_by {
                    RankBy::Final => "scheme (by final error)",
                    RankBy::Max => "scheme (by max over run)",
                };
                ui.label(RichText::new(by).strong())
                    .on_hover_text(format!("Ranked by {}.", self.rank_by.words()));
                ui.label(ranked_header(
                    "final position error",
                    self.rank_by == RankBy::Final,
                ))
                .on_hover_text("At the end of the run.");
                ui.label(ranked_header("max over run", self.rank_by == RankBy::Max))
                    .on_hover_text(format!(
                        "The largest position error over the run; marked where it is more than \
                         {PEAK_RATIO} times the final value."
                    ));
                ui.end_row();
                for (rank, run, column) in self.rows() {
                    if let Some(clicked) = self.name_cell(ui, rank, run, column) {
                        action = Some(clicked);
                    }
                    let pos = run.output.final_sample.position_error_m;
                    ui.monospace(format!("{} ({:.3} nmi)", format_m(pos), pos / M_PER_NMI));
                    max_cell(ui, run);
                    ui.end_row();
                }
            });
        action
    }

    /// A row's name: its rank and label, the current scheme selected; a click loads it.
    fn name_cell(
        &self,
        ui: &mut egui::Ui,
        rank: usize,
        run: &SchemeRun,
        column: &SchemeColumn,
    ) -> Option<DesignAction> {
        let current = column.is_current(self.scenario);
        let color = crate::gui::theme::text_ink(ui.visuals(), column.color);
        let text = RichText::new(row_label(rank, &column.label)).color(color);
        let r = ui.selectable_label(current, text).on_hover_text(format!(
            "{}\nClick: make this the current scheme.",
            column.describe(self.scenario)
        ));
        (r.clicked() && !current).then(|| DesignAction::Load {
            scenario: run.scenario.clone(),
            notice: Some(format!("scheme {} (from the comparison)", column.label)),
            show_run: false,
        })
    }

    /// The period, the residual drift and the final attitude error.
    fn scrolled_part(&self, ui: &mut egui::Ui, row_h: f32) {
        let a = ARCSEC_PER_RAD;
        egui::Grid::new("compare_table_scrolled")
            .num_columns(3)
            .striped(true)
            .min_row_height(row_h)
            .spacing([14.0, 3.0])
            .show(ui, |ui| {
                ui.label(RichText::new("period").strong());
                ui.label(RichText::new("residual drift E N U (°/h)").strong())
                    .on_hover_text(
                        "Mean per-period ∫ε^n dt over the run divided by the time: what the \
                         scheme leaves of the drift on average.",
                    );
                ui.label(RichText::new("final φ E N U (\")").strong());
                ui.end_row();
                for (_, run, _) in self.rows() {
                    match run.output.rotation_period_s {
                        Some(p) => ui.monospace(format!("{p:.0} s")),
                        None => ui.weak("static"),
                    };
                    match run.residual_drift_deg_h() {
                        Some(d) => ui.monospace(format_drift3(d)),
                        None => ui.weak("no rotation"),
                    };
                    let phi = run.output.final_sample.state.phi_n * a;
                    ui.monospace(format!("{:+9.2} {:+9.2} {:+9.2}", phi.x, phi.y, phi.z));
                    ui.end_row();
                }
            });
    }
}

/// A value of the stacked table, strong when it is the one ranked by.
fn ranked_value(text: String, ranked: bool) -> RichText {
    let value = RichText::new(text).monospace();
    if ranked {
        value.strong()
    } else {
        value
    }
}

/// A row's largest position error, marked when it is far above the final value.
fn max_cell(ui: &mut egui::Ui, run: &SchemeRun) {
    let max = format_m(run.max_position_error_m);
    match peak_ratio(run) {
        Some(ratio) => {
            ui.label(
                RichText::new(format!("{max}  peak ×{ratio:.0}"))
                    .monospace()
                    .color(crate::gui::theme::text_ink(ui.visuals(), PEAK_COLOR)),
            )
            .on_hover_text(format!(
                "The error peaks at {ratio:.0} times its final value during the run: ranked by \
                 the final value alone, this scheme looks better than it is for most of the run."
            ));
        }
        None => {
            ui.monospace(max);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peak_marks_need_more_than_three_times_the_final_value() {
        let s = Scenario::default();
        let mut run = SchemeRun::run(crate::design::SchemeChoice::File, s).expect("runs");
        run.output.final_sample.position_error_m = 10.0;
        run.max_position_error_m = 30.0;
        assert_eq!(peak_ratio(&run), None);
        run.max_position_error_m = 31.0;
        assert_eq!(peak_ratio(&run), Some(3.1));
    }
}
