//! The lessons panel: the list of lessons, the open one's equation and text (marked "modified"
//! with a way back once the controls differ), then the readout.

use super::super::{lessons, RinsApp};
use eframe::egui::{self, Color32, RichText};

impl RinsApp {
    /// The lessons, the open one's text, and the readout; `heading` where no tab or header
    /// already names it.
    pub(super) fn lesson_panel(&mut self, ui: &mut egui::Ui, heading: bool) {
        let ctx = ui.ctx().clone();
        if heading {
            ui.heading("Lessons");
        }
        ui.weak("Each loads a scenario that shows one result of the paper.");
        let mut chosen = None;
        let open = self.view.lesson.as_deref().and_then(lessons::index_of);
        for (i, lesson) in lessons::LESSONS.iter().enumerate() {
            let selected = open == Some(i);
            if ui.selectable_label(selected, lesson.title).clicked() {
                chosen = Some(i);
            }
        }
        if let Some((i, lesson)) = open.and_then(|i| lessons::LESSONS.get(i).map(|l| (i, l))) {
            ui.separator();
            ui.label(RichText::new(lesson.title).strong());
            if self.lesson_modified() {
                ui.horizontal_wrapped(|ui| {
                    ui.label(
                        RichText::new("modified")
                            .color(Color32::from_rgb(230, 190, 120))
                            .strong(),
                    )
                    .on_hover_text(
                        "The controls differ from the lesson's scenario: the numbers of the text \
                         are the lesson's, not the screen's.",
                    );
                    if ui
                        .button("back to the lesson's values")
                        .on_hover_text("Reload the lesson's scenario.")
                        .clicked()
                    {
                        chosen = Some(i);
                    }
                });
            }
            // The theme's code background, so the equation reads in light and dark mode alike.
            egui::Frame::new()
                .fill(ui.visuals().code_bg_color)
                .inner_margin(6.0)
                .corner_radius(4.0)
                .show(ui, |ui| {
                    // Wrapped: a long equation must not widen the panel.
                    ui.add(
                        egui::Label::new(RichText::new(lesson.equation).monospace().strong())
                            .wrap(),
                    );
                });
            ui.label(lesson.text());
        }
        if let Some(i) = chosen {
            self.open_lesson(&ctx, i);
        }
        ui.separator();
        self.readout(ui);
    }
}
