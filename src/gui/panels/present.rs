//! The presenting mode's layout (issue 16): a top bar of a slide show (leave, previous and
//! next lesson, the scenario window), the lesson's text and the readout in a column beside
//! the 3D view and the plots, the time bar, and the scenario controls in a window of their
//! own, closed until wanted. The type is large because the app zooms while presenting
//! (`state::Presenting`); legends are as large as the tick labels.

use super::super::action::Action;
use super::super::lessons::{Lesson, LESSONS};
use super::{center, controls_ui, lesson_panel, readout, time_bar, Pieces};
use eframe::egui::{self, RichText};

/// The lesson column's share of the window's width.
const COLUMN_SHARE: f32 = 0.36;
/// The 3D view's share of the central panel's height (the plots take the rest).
const VIEW_SHARE: f32 = 0.38;

/// The whole window while presenting.
pub(super) fn present(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    // Legends in the size of the tick labels (egui_plot draws those in the body size).
    let body = egui::TextStyle::Body.resolve(ui.style()).size;
    let style = ui.style_mut();
    if let Some(small) = style.text_styles.get_mut(&egui::TextStyle::Small) {
        small.size = body;
    }
    // Text of more contrast than the usual grey: a projector washes it out. Dark on a light
    // theme (the web follows the browser's): a light grey there was near white on white.
    style.visuals.widgets.noninteractive.fg_stroke.color = if style.visuals.dark_mode {
        egui::Color32::from_gray(225)
    } else {
        egui::Color32::from_gray(25)
    };
    egui::Panel::top("present_bar").show(ui, |ui| {
        ui.add_space(2.0);
        present_bar(ui, p);
        ui.add_space(2.0);
    });
    egui::Panel::bottom("time_bar").show(ui, |ui| {
        ui.add_space(3.0);
        time_bar::time_bar(ui, p, false);
        ui.add_space(3.0);
    });
    let width = ui.max_rect().width();
    let column = egui::Panel::left("present_lesson")
        .resizable(true)
        .default_size(width * COLUMN_SHARE)
        .min_size(240.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical()
                .id_salt("present_lesson_scroll")
                .auto_shrink([false, false])
                .show(ui, |ui| {
                    p.panels.layout.lesson_clip = ui.clip_rect();
                    ui.add_space(4.0);
                    lesson_column(ui, p);
                    p.panels.layout.lesson_column = ui.min_rect();
                });
        });
    p.panels.layout.lessons_width = column.response.rect.width();
    p.panels.layout.controls_width = 0.0;
    egui::CentralPanel::default_margins().show(ui, |ui| center::view_and_plots(ui, p, VIEW_SHARE));
    scenario_window(ui, p);
}

/// Leave, the previous and next lesson with where the open one is, the scenario window, and
/// the notice.
fn present_bar(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Leave presenting")
            .on_hover_text("Back to the usual window (Esc or F5).")
            .clicked()
        {
            p.actions.push(Action::Present(false));
        }
        ui.separator();
        let open = p.lesson.index();
        let previous = ui
            .add_enabled(open.is_some_and(|i| i > 0), egui::Button::new("< Previous"))
            .on_hover_text("The previous lesson (left arrow or Page Up).");
        if previous.clicked() {
            p.actions.push(Action::PreviousLesson);
        }
        let position = open.map_or_else(
            || format!("- / {}", LESSONS.len()),
            |i| format!("{} / {}", i + 1, LESSONS.len()),
        );
        ui.label(RichText::new(position).monospace());
        let next = ui
            .add_enabled(
                open.is_none_or(|i| i + 1 < LESSONS.len()),
                egui::Button::new("Next >"),
            )
            .on_hover_text("The next lesson (right arrow or Page Down).");
        if next.clicked() {
            p.actions.push(Action::NextLesson);
        }
        ui.separator();
        let mut shown = p.presenting.scenario_shown();
        ui.toggle_value(&mut shown, "Scenario…")
            .on_hover_text("The scenario's controls, in a window of their own.");
        p.presenting.show_scenario(shown);
        ui.weak("Space: play or pause");
        if let Some(n) = p.notice {
            ui.separator();
            ui.label(RichText::new(n.text()).color(ui.visuals().warn_fg_color));
        }
    });
}

/// The open lesson's title, text and equation, then the readout; the lessons to choose from
/// when none is open.
fn lesson_column(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    let (Some(i), Some(lesson)) = (p.lesson.index(), p.lesson.lesson()) else {
        ui.heading("Lessons");
        ui.label("No lesson is open: choose one, or press the right arrow for the first.");
        for (i, lesson) in LESSONS.iter().enumerate() {
            if ui.selectable_label(false, lesson.title).clicked() {
                p.actions.push(Action::OpenLesson(i));
            }
        }
        ui.separator();
        readout::readout(ui, p.session, true);
        return;
    };
    let top = ui.cursor().top();
    ui.add(egui::Label::new(RichText::new(lesson.title).heading().strong()).wrap());
    if p.lesson.is_modified(p.session.scenario()) && lesson_panel::modified_line(ui) {
        p.actions.push(Action::OpenLesson(i));
    }
    lesson_panel::lesson_text(ui, lesson);
    let quotes = quoted_figures(ui, lesson);
    let text = egui::Rect::from_min_max(
        egui::pos2(ui.min_rect().left(), top),
        ui.min_rect().right_bottom(),
    );
    p.panels.layout.lesson_text = text;
    ui.separator();
    if quotes {
        // The lesson's numbers are the quoted ones above; the run's readout (the noise
        // lesson's has no constant error, so all zeros) waits folded, and the column fits.
        egui::CollapsingHeader::new("Readout of this run")
            .default_open(false)
            .show(ui, |ui| readout::readout(ui, p.session, true));
    } else {
        readout::readout(ui, p.session, true);
    }
}

/// The text's numbers read in a view presenting hides (the noise lesson's, in the Error
/// budget), under their source: without them the teacher quotes numbers nobody sees. Returns
/// whether there were any.
fn quoted_figures(ui: &mut egui::Ui, lesson: &Lesson) -> bool {
    let quoted: Vec<_> = lesson
        .figures
        .iter()
        .filter_map(|f| f.quote.map(|q| (f, q)))
        .collect();
    if quoted.is_empty() {
        return false;
    }
    for group in quoted.chunk_by(|a, b| a.1.source == b.1.source) {
        let Some((_, first)) = group.first() else {
            continue;
        };
        ui.add_space(4.0);
        ui.add(egui::Label::new(RichText::new(first.source).strong()).wrap());
        // A grid: the values in a column of their own, read down like the budget's table.
        egui::Grid::new(("quoted_figures", first.source))
            .num_columns(2)
            .spacing([12.0, 1.0])
            .show(ui, |ui| {
                for (f, q) in group {
                    ui.label(q.case);
                    let value = format!("{} {}", f.shown, q.unit);
                    ui.label(RichText::new(value).monospace().strong());
                    ui.end_row();
                }
            });
    }
    true
}

/// The scenario controls in a window of their own, while the top bar's *Scenario…* has it
/// open.
fn scenario_window(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    let mut open = p.presenting.scenario_shown();
    if !open {
        return;
    }
    let window = ui.max_rect();
    egui::Window::new("Scenario")
        .open(&mut open)
        .default_pos(window.right_top() + egui::vec2(-20.0, 40.0))
        .pivot(egui::Align2::RIGHT_TOP)
        .default_width(340.0)
        .max_height(window.height() - 80.0)
        .vscroll(true)
        .show(ui.ctx(), |ui| controls_ui(ui, p));
    p.presenting.show_scenario(open);
}
