//! The top bar: the file buttons (open, save, the CSV and PNG exports) and the notice.

use super::super::export::file_stem;
use super::super::notice::{Notice, NoticeKind};
use super::super::RinsApp;
use eframe::egui::{self, Color32, RichText};

impl RinsApp {
    /// The file buttons and the notice, wrapped onto more rows where the window is narrow.
    pub(super) fn top_bar(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        ui.horizontal_wrapped(|ui| {
            ui.heading(RichText::new("rins-explorer").strong());
            ui.separator();
            if ui
                .button("Open…")
                .on_hover_text("Open a scenario file (TOML, the same the command line reads).")
                .clicked()
            {
                self.files.open(&ctx);
            }
            if ui.button("Save…").on_hover_text("Save the scenario as TOML.").clicked() {
                let name = format!("{}.toml", file_stem(&self.scenario.name));
                self.files.save(
                    &name,
                    "application/toml",
                    "scenario",
                    self.scenario.to_toml_string().into_bytes(),
                );
            }
            if ui
                .button("Export CSV…")
                .on_hover_text("The plotted time series: t, ε^n, ∫ε^n dt, φ, δv, position error (SI units, rad).")
                .clicked()
            {
                if let Some(run) = &self.run {
                    let mut bytes = Vec::new();
                    match crate::report::write_csv(&mut bytes, &run.input, &run.output) {
                        Ok(()) => {
                            let name = format!("{}.csv", file_stem(&self.scenario.name));
                            self.files.save(&name, "text/csv", "time series (CSV)", bytes);
                        }
                        Err(e) => {
                            self.notice = Some(Notice::error(format!("cannot write the CSV: {e}")))
                        }
                    }
                }
            }
            if ui
                .button("Export PNG…")
                .on_hover_text("An image of the whole window.")
                .clicked()
            {
                self.png.request(&ctx);
            }
            // In the same row while it fits (the layout does not move when a notice comes),
            // wrapped onto the next rows where it does not: a phone reads all of it.
            if let Some(n) = &self.notice {
                ui.separator();
                let color = match n.kind() {
                    NoticeKind::Error => ui.visuals().error_fg_color,
                    NoticeKind::Info => Color32::from_rgb(140, 200, 140),
                };
                let text = n.text().to_owned();
                if ui.small_button("x").on_hover_text("Dismiss").clicked() {
                    self.notice = None;
                }
                ui.add(egui::Label::new(RichText::new(text).color(color)).wrap());
            }
        });
    }
}
