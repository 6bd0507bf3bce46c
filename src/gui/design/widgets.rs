//! What the design views share on screen: their headings and the line that adds and removes
//! schemes.

use super::{DesignAction, SchemeColumn};
use crate::gui::lessons;
use crate::gui::theme::text_ink;
use crate::scenario::Scenario;
use eframe::egui::{self, RichText};

/// Below this width, points, a design view lays out in one column (a phone, issue 16): its
/// parts one under another, each as wide as the window, all reached by the page's scroll (no
/// inner scroll area, nothing right of the screen's edge).
pub const ONE_COLUMN_BELOW: f32 = 600.0;

/// Whether what is left of `ui`'s width calls for one column ([`ONE_COLUMN_BELOW`]).
pub(super) fn is_one_column(ui: &egui::Ui) -> bool {
    ui.available_width() < ONE_COLUMN_BELOW
}

/// `left` and `right` side by side, their tops level; or, in `one_column`, `left` above
/// `right`.
pub(super) fn side_by_side(
    ui: &mut egui::Ui,
    one_column: bool,
    left: impl FnOnce(&mut egui::Ui),
    right: impl FnOnce(&mut egui::Ui),
) {
    if one_column {
        ui.vertical(left);
        ui.add_space(6.0);
        ui.vertical(right);
    } else {
        ui.horizontal_top(|ui| {
            ui.vertical(left);
            ui.vertical(right);
        });
    }
}

/// The name a file's scheme goes by: its file name without folders and `.toml`.
pub fn file_label(name: &str) -> String {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
    base.strip_suffix(".toml").unwrap_or(base).to_owned()
}

/// The line of the Compare and Sensitivity views that adds and removes schemes: the menu of
/// the shipped lessons' scenarios, a scenario file, and each column past the presets with a
/// button that removes it.
pub(super) fn schemes_bar(
    ui: &mut egui::Ui,
    extra: &[SchemeColumn],
    scenario: &Scenario,
) -> Option<DesignAction> {
    let mut action = None;
    ui.horizontal_wrapped(|ui| {
        ui.menu_button("add scheme from a lesson/scenario…", |ui| {
            ui.weak("the scheme of a shipped scenario, as a column of its own:");
            for lesson in lessons::LESSONS.iter() {
                let Ok(s) = lesson.scenario() else {
                    continue;
                };
                let r = ui.button(lesson.title).on_hover_text(format!(
                    "{} ({})",
                    lesson.file,
                    s.scheme.preset.name()
                ));
                if r.clicked() {
                    action = Some(DesignAction::AddScheme {
                        label: file_label(lesson.file),
                        scheme: s.scheme,
                    });
                    ui.close();
                }
            }
            ui.separator();
            if ui
                .button("a scenario file…")
                .on_hover_text("Open a scenario file (TOML) and add its scheme.")
                .clicked()
            {
                action = Some(DesignAction::OpenSchemeFile);
                ui.close();
            }
        });
        for column in extra {
            ui.label(RichText::new(&column.label).color(text_ink(ui.visuals(), column.color)))
                .on_hover_text(column.describe(scenario));
            if ui
                .small_button("×")
                .on_hover_text(format!("Remove the column {}.", column.label))
                .clicked()
            {
                action = Some(DesignAction::RemoveScheme(column.label.clone()));
            }
        }
    });
    action
}

/// A short heading with a weak explanation after it.
pub(super) fn heading(ui: &mut egui::Ui, title: &str, explain: &str) {
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(title).strong().size(15.0));
        ui.weak(explain);
    });
}
