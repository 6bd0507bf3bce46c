//! The top bar: the file buttons (open, save, the CSV and PNG exports), the way into the
//! presenting mode, and the notice.

use super::super::action::{Action, Actions};
use super::super::notice::{Notice, NoticeKind};
use eframe::egui::{self, Color32, RichText};

/// The file buttons and the notice, wrapped onto more rows where the window is narrow.
pub(super) fn top_bar(ui: &mut egui::Ui, notice: Option<&Notice>, actions: &mut Actions) {
    ui.horizontal_wrapped(|ui| {
        ui.heading(RichText::new("rins-explorer").strong());
        ui.separator();
        file_buttons(ui, actions);
        super::figures_menu::figures_menu(ui, actions);
        ui.separator();
        if ui
            .button("Present")
            .on_hover_text(
                "For a projector (F5): the lesson's text and numbers beside the 3D view and \
                 the plots, in large type, the scenario in a window of its own; the arrow keys or Page \
                 Up/Down for the lessons, Space to play or pause, Esc to leave.",
            )
            .clicked()
        {
            actions.push(Action::Present(true));
        }
        super::super::theme::chooser(ui);
        // In the same row while it fits (the layout does not move when a notice comes),
        // wrapped onto the next rows where it does not: a phone reads all of it.
        if let Some(n) = notice {
            ui.separator();
            let color = match n.kind() {
                NoticeKind::Error => ui.visuals().error_fg_color,
                NoticeKind::Info => {
                    super::super::theme::text_ink(ui.visuals(), Color32::from_rgb(140, 200, 140))
                }
            };
            if ui.small_button("x").on_hover_text("Dismiss").clicked() {
                actions.push(Action::DismissNotice);
            }
            ui.add(egui::Label::new(RichText::new(n.text()).color(color)).wrap());
        }
    });
}

/// Open, Save, and the two exports.
fn file_buttons(ui: &mut egui::Ui, actions: &mut Actions) {
    let buttons = [
        (
            "Open…",
            "Open a scenario file (TOML, the same the command line reads).",
            Action::OpenScenarioFile,
        ),
        ("Save…", "Save the scenario as TOML.", Action::SaveScenario),
        (
            "Export CSV…",
            "The plotted time series: t, ε^n, ∫ε^n dt, φ, δv, position error (SI units, rad).",
            Action::ExportCsv,
        ),
        (
            "Export PNG…",
            "An image of the whole window.",
            Action::ExportPng,
        ),
    ];
    for (label, hover, action) in buttons {
        if ui.button(label).on_hover_text(hover).clicked() {
            actions.push(action);
        }
    }
}
