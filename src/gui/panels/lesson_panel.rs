//! The lessons panel: the list of lessons, the open one's equation and text (marked "modified"
//! with a way back once the controls differ), then the readout.

use super::super::action::Action;
use super::super::lessons::{Lesson, LESSONS};
use super::{readout, Pieces};
use eframe::egui::{self, Color32, RichText};

/// The lessons, the open one's text, and the readout; `heading` where no tab or header
/// already names it.
pub(super) fn lesson_panel(ui: &mut egui::Ui, p: &mut Pieces<'_>, heading: bool) {
    if heading {
        ui.heading("Lessons");
    }
    ui.weak("Each loads a scenario that shows one result of the paper.");
    let open = p.lesson.index();
    for (i, lesson) in LESSONS.iter().enumerate() {
        if ui.selectable_label(open == Some(i), lesson.title).clicked() {
            p.actions.push(Action::OpenLesson(i));
        }
    }
    if let (Some(i), Some(lesson)) = (open, p.lesson.lesson()) {
        ui.separator();
        ui.label(RichText::new(lesson.title).strong());
        if p.lesson.is_modified(p.session.scenario()) && modified_line(ui) {
            p.actions.push(Action::OpenLesson(i));
        }
        lesson_text(ui, lesson);
    }
    ui.separator();
    readout::readout(ui, p.session, false);
}

/// The "modified" mark and its way back; returns whether the way back was clicked.
pub(super) fn modified_line(ui: &mut egui::Ui) -> bool {
    ui.horizontal_wrapped(|ui| {
        ui.label(
            RichText::new("modified")
                .color(crate::gui::theme::text_ink(
                    ui.visuals(),
                    Color32::from_rgb(230, 190, 120),
                ))
                .strong(),
        )
        .on_hover_text(
            "The controls differ from the lesson's scenario: the numbers of the text are the \
             lesson's, not the screen's.",
        );
        ui.button("back to the lesson's values")
            .on_hover_text("Reload the lesson's scenario.")
            .clicked()
    })
    .inner
}

/// The lesson's equation and its text.
pub(super) fn lesson_text(ui: &mut egui::Ui, lesson: &Lesson) {
    // The theme's code background, so the equation reads in light and dark mode alike.
    egui::Frame::new()
        .fill(ui.visuals().code_bg_color)
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            // Wrapped: a long equation must not widen the panel.
            ui.add(egui::Label::new(RichText::new(lesson.equation).monospace().strong()).wrap());
        });
    ui.label(lesson.text());
}
