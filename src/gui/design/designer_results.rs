//! What the scheme search found, in words and tables: the best scheme's figure against the
//! presets' (how much it gains), its steps, and why it wins: each error term alone under the
//! found scheme and under [`BASELINE`], the budget's own term runs.

use super::matrix_view::term_label;
use super::palette::scheme_color;
use super::DesignAction;
use crate::design::budget::{Budget, TermResponse};
use crate::design::optimise::objective::{with_steps, Evaluated};
use crate::design::optimise::stepped::SteppedSearch;
use crate::design::optimise::PresetResult;
use crate::design::SchemeChoice;
use crate::gui::format::format_m;
use crate::gui::model::S_PER_H;
use crate::gui::theme::{ink, text_ink};
use crate::scenario::{SchemePreset, StepSpec};
use eframe::egui::{self, Color32, Pos2, Rect, RichText, Sense, Vec2};

/// The found scheme's colour (the custom scheme's in every design view).
pub fn found_color() -> Color32 {
    scheme_color(SchemeChoice::File)
}

/// The preset the found scheme's terms are set beside ("why it wins").
pub const BASELINE: SchemePreset = SchemePreset::DualAxis16;

/// Terms listed in "why it wins".
const WHY_ROWS: usize = 10;

/// The preset with the smallest figure of those that keep to the constraints.
pub fn best_preset(presets: &[PresetResult]) -> Option<&PresetResult> {
    presets.iter().filter(|p| p.feasible).min_by(|a, b| {
        a.max_position_error_m_rms
            .total_cmp(&b.max_position_error_m_rms)
    })
}

/// How much smaller `found` is than `against`, % (0 when it is not smaller).
pub fn gain_percent(found: f64, against: f64) -> f64 {
    if against > 0.0 && found < against {
        100.0 * (1.0 - found / against)
    } else {
        0.0
    }
}

/// The headline: the found figure, its gain on the best preset within the constraints and on
/// [`BASELINE`], and the button that opens the scheme.
pub(super) fn summary_ui(ui: &mut egui::Ui, search: &SteppedSearch) -> Option<DesignAction> {
    let best = search.best()?;
    let found = best.max_position_error_m_rms;
    let mut action = None;
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Found:").strong().size(16.0));
        ui.label(
            RichText::new(format_m(found))
                .strong()
                .size(18.0)
                .color(text_ink(ui.visuals(), found_color())),
        );
        ui.label(format!(
            "largest rms position error over the run (at {:.1} h)",
            best.max_at_s / S_PER_H
        ));
        let open = ui
            .button(RichText::new("Open this scheme").strong())
            .on_hover_text(
                "Make the found steps the current scenario's custom scheme and show it in the \
                 main view (Save writes it as a file the command line reads).",
            );
        if open.clicked() {
            action = Some(open_action(search, best));
        }
    });
    let Some(presets) = search.presets() else {
        return action;
    };
    ui.horizontal_wrapped(|ui| {
        if let Some(p) = best_preset(presets) {
            gain_label(ui, found, p, "the best preset within the constraints");
        }
        if let Some(p) = presets.iter().find(|p| p.preset == BASELINE) {
            ui.separator();
            gain_label(ui, found, p, "");
        }
    });
    action
}

/// "-94 % against four-position (5.27 km), the best preset within the constraints".
fn gain_label(ui: &mut egui::Ui, found: f64, p: &PresetResult, what: &str) {
    let gain = gain_percent(found, p.max_position_error_m_rms);
    let name = p.preset.name();
    let value = format_m(p.max_position_error_m_rms);
    let what = if what.is_empty() {
        String::new()
    } else {
        format!(", {what}")
    };
    if gain > 0.05 {
        ui.label(RichText::new(format!("-{gain:.1} %")).strong().size(16.0));
        ui.label(format!("against {name} ({value}){what}"));
    } else {
        ui.label(format!(
            "the same as {name} ({value}){what}: nothing searched beat it"
        ));
    }
}

/// The scenario the search was made for with the found steps, to load.
fn open_action(search: &SteppedSearch, best: &Evaluated) -> DesignAction {
    DesignAction::Load {
        scenario: with_steps(search.scenario(), &best.steps),
        notice: Some(format!(
            "opened the designed scheme: {} steps, period {:.0} s, {} largest rms position \
             error (Save writes it as a file that `budget` and `optimise` read)",
            best.steps.len(),
            best.period_s(),
            format_m(best.max_position_error_m_rms)
        )),
        show_run: true,
    }
}

/// One step in words: "outer +180° at 10 deg/s" or "dwell 60 s".
pub fn step_text(step: &StepSpec) -> String {
    match *step {
        StepSpec::Rotate {
            axis,
            angle_deg,
            rate_deg_s,
            ..
        } => {
            let name = match axis {
                crate::engine::scheme::GimbalAxis::Outer => "outer",
                crate::engine::scheme::GimbalAxis::Inner => "inner",
            };
            format!("turn {name} {angle_deg:+.0}° at {rate_deg_s:.3} deg/s")
        }
        StepSpec::Dwell { dwell_s } => format!("dwell {dwell_s:.1} s"),
    }
}

/// The found scheme's steps and its shape (period, travel, turns an hour).
pub(super) fn steps_ui(ui: &mut egui::Ui, search: &SteppedSearch) {
    let Some(best) = search.best() else {
        return;
    };
    ui.label(RichText::new("The found scheme, one period").strong());
    let s = &best.shape;
    ui.label(format!(
        "period {:.0} s · travel outer {:.0}°, inner {:.0}° · {} turns ({:.0}/h) · fastest {:.3} \
         deg/s",
        s.period_s,
        s.travel_deg.outer,
        s.travel_deg.inner,
        s.turns,
        s.turns_per_h(),
        s.max_rate_deg_s
    ));
    egui::ScrollArea::vertical()
        .id_salt("designer_steps")
        .max_height(320.0)
        .show(ui, |ui| {
            egui::Grid::new("designer_steps_grid")
                .striped(true)
                .num_columns(2)
                .show(ui, |ui| {
                    for (i, step) in best.steps.iter().enumerate() {
                        ui.weak(format!("{}", i + 1));
                        ui.label(step_text(step));
                        ui.end_row();
                    }
                });
        });
}

/// Every preset's figure beside the found one's, on a log scale: the best preset marked, the
/// ones the constraints rule out weak.
pub(super) fn presets_ui(ui: &mut egui::Ui, search: &SteppedSearch) {
    let (Some(best), Some(presets)) = (search.best(), search.presets()) else {
        return;
    };
    ui.label(RichText::new("Against every preset (same budget; bars on a log scale)").strong());
    let best_p = best_preset(presets).map(|p| p.preset);
    let mut rows: Vec<(String, f64, Color32, &str)> = vec![(
        "found".to_owned(),
        best.max_position_error_m_rms,
        ink(ui.visuals(), found_color()),
        "",
    )];
    for p in presets {
        let mark = if Some(p.preset) == best_p {
            "best preset"
        } else if p.feasible {
            ""
        } else {
            "breaks the constraints"
        };
        let color = ink(ui.visuals(), scheme_color(SchemeChoice::Preset(p.preset)));
        let color = if p.feasible {
            color
        } else {
            color.gamma_multiply(0.35)
        };
        rows.push((
            p.preset.name().to_owned(),
            p.max_position_error_m_rms,
            color,
            mark,
        ));
    }
    rows.sort_by(|a, b| a.1.total_cmp(&b.1));
    let lo = rows
        .iter()
        .map(|r| r.1)
        .filter(|v| *v > 0.0)
        .fold(f64::INFINITY, f64::min);
    let hi = rows.iter().map(|r| r.1).fold(0.0, f64::max);
    for (label, value, color, mark) in rows {
        bar_row(ui, (&label, value, color, mark), (lo, hi));
    }
}

/// One painted row of the presets' chart: name, log bar, value, mark.
fn bar_row(
    ui: &mut egui::Ui,
    (label, value, color, mark): (&str, f64, Color32, &str),
    (lo, hi): (f64, f64),
) {
    let (label_w, value_w, mark_w, row_h) = (100.0, 70.0, 150.0, 18.0);
    let bar_w = (ui.available_width() - label_w - value_w - mark_w).max(60.0);
    let (rect, response) = ui.allocate_exact_size(
        Vec2::new(label_w + bar_w + value_w + mark_w, row_h),
        Sense::hover(),
    );
    let name = format!("{label} {} {mark}", format_m(value));
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, name.trim_end()));
    let painter = ui.painter_at(rect);
    let text = ui.visuals().text_color();
    let font = egui::FontId::proportional(12.5);
    let y = rect.center().y;
    // A faded bar (a preset that breaks the constraints) names itself in the weak colour: a
    // faded name was near white on a light theme.
    let name_color = if color.is_opaque() {
        text_ink(ui.visuals(), color)
    } else {
        ui.visuals().weak_text_color()
    };
    painter.text(
        Pos2::new(rect.left(), y),
        egui::Align2::LEFT_CENTER,
        label,
        font.clone(),
        name_color,
    );
    // Log scale from half a decade under the smallest to the largest.
    let (l0, l1) = ((lo.max(1e-9)).log10() - 0.5, hi.max(lo * 10.0).log10());
    let frac = ((value.max(1e-12).log10() - l0) / (l1 - l0)).clamp(0.02, 1.0) as f32;
    let bar = Rect::from_min_size(
        Pos2::new(rect.left() + label_w, rect.top() + 2.0),
        Vec2::new(frac * bar_w, row_h - 4.0),
    );
    painter.rect_filled(bar, 2.0, color);
    let x = rect.left() + label_w + bar_w + 6.0;
    painter.text(
        Pos2::new(x, y),
        egui::Align2::LEFT_CENTER,
        format_m(value),
        egui::FontId::monospace(12.0),
        text,
    );
    let weak = ui.visuals().weak_text_color();
    painter.text(
        Pos2::new(x + value_w, y),
        egui::Align2::LEFT_CENTER,
        mark,
        font,
        weak,
    );
}

/// A term's largest position error over the run, alone at its 1-sigma, m.
pub fn term_peak_m(t: &TermResponse) -> f64 {
    t.output
        .samples
        .iter()
        .map(|s| s.position_error_m)
        .fold(t.output.final_sample.position_error_m, f64::max)
}

/// The nominal run's largest position error over the run (every term at its value: the mean
/// of the budget), m.
pub fn nominal_peak_m(b: &Budget) -> f64 {
    b.nominal
        .samples
        .iter()
        .map(|s| s.position_error_m)
        .fold(b.nominal.final_sample.position_error_m, f64::max)
}

/// "Why it wins" rows, `(label, under BASELINE, under the found scheme)`, m: the mean (the
/// IMU's errors as set, when it has any), then each term alone at its 1-sigma, largest under
/// the baseline first.
pub fn why_rows(found: &Budget, baseline: &Budget) -> Vec<(String, f64, f64)> {
    let mut terms: Vec<(String, f64, f64)> = baseline
        .terms
        .iter()
        .filter_map(|b| {
            let f = found.terms.iter().find(|f| f.term == b.term)?;
            Some((term_label(b.term) + " (1σ)", term_peak_m(b), term_peak_m(f)))
        })
        .collect();
    terms.sort_by(|a, b| b.1.total_cmp(&a.1));
    let (mb, mf) = (nominal_peak_m(baseline), nominal_peak_m(found));
    let mean = (mb > 0.0 || mf > 0.0).then(|| ("mean: the errors as set".to_owned(), mb, mf));
    mean.into_iter().chain(terms).collect()
}

/// Why it wins: each error term alone at its 1-sigma, its largest position error over the
/// run under [`BASELINE`] and under the found scheme (the budget's term runs, which the
/// sensitivity matrix shows at unit sizes).
pub(super) fn why_ui(ui: &mut egui::Ui, search: &SteppedSearch, why: Option<(&Budget, &Budget)>) {
    if search.is_running() {
        return;
    }
    let base = BASELINE.name();
    ui.label(
        RichText::new(format!(
            "Why it wins: each term alone, found against {base}"
        ))
        .strong(),
    )
    .on_hover_text(
        "Each error term alone at its 1-sigma (the budget's own runs): its largest position \
             error over the run. The terms the found scheme's order cancels are the rows where \
             its column is far below the preset's.",
    );
    ui.weak(
        "the largest position error over the run of each part of the budget alone: the mean \
         (the IMU's errors as set) and each term at its 1-sigma (they add in squares)",
    );
    let Some((found, baseline)) = why else {
        ui.horizontal(|ui| {
            ui.spinner();
            ui.weak(format!("the budgets of the found scheme and of {base}…"));
        });
        return;
    };
    let rows = why_rows(found, baseline);
    if rows.is_empty() {
        ui.weak("no term has a sigma: only the random errors, which no scheme cancels");
        return;
    }
    egui::Grid::new("designer_why")
        .striped(true)
        .num_columns(4)
        .show(ui, |ui| {
            ui.strong("alone");
            ui.strong(base);
            ui.strong(RichText::new("found").color(text_ink(ui.visuals(), found_color())));
            ui.strong("found / preset");
            ui.end_row();
            for (label, b, f) in rows.iter().take(WHY_ROWS) {
                ui.label(label);
                ui.monospace(format_m(*b));
                ui.monospace(format_m(*f));
                ratio_label(ui, *f, *b);
                ui.end_row();
            }
        });
    if rows.len() > WHY_ROWS {
        ui.weak(format!("and {} smaller terms", rows.len() - WHY_ROWS));
    }
}

/// The found/preset ratio, green when the found scheme cancels the term better.
fn ratio_label(ui: &mut egui::Ui, found: f64, preset: f64) {
    if preset <= 0.0 {
        ui.weak("-");
        return;
    }
    let r = found / preset;
    let text = if r < 0.01 {
        format!("{r:.1e}")
    } else {
        format!("{r:.2}")
    };
    let color = if r < 0.5 {
        Color32::from_rgb(110, 210, 120)
    } else if r > 2.0 {
        Color32::from_rgb(235, 120, 100)
    } else {
        ui.visuals().text_color()
    };
    ui.monospace(RichText::new(text).color(text_ink(ui.visuals(), color)));
}
