//! The time bar: play, pause and speed, the "whole cycles" sampling, the gimbal angles and the
//! time slider shared by the 3D view and the plots.

use super::super::model::S_PER_H;
use super::super::{RinsApp, SPEEDS};
use eframe::egui;

impl RinsApp {
    /// The whole bar; `narrow` for a phone (the slider on its own row).
    pub(super) fn time_bar(&mut self, ui: &mut egui::Ui, narrow: bool) {
        let mut recompute = false;
        if narrow {
            // A phone: the buttons on one (wrapped) row, the slider on its own.
            ui.horizontal_wrapped(|ui| {
                self.time_buttons(ui);
                recompute |= self.time_extras(ui);
            });
            ui.horizontal(|ui| {
                let time_label = ui.label("time t");
                self.time_slider(ui, time_label.id);
            });
        } else {
            ui.horizontal(|ui| {
                self.time_buttons(ui);
                let time_label = ui.label("time t");
                // The slider takes the width the other items leave: the trailing items are
                // laid out first, right to left, and the slider fills the rest (issue 10.6).
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    recompute |= self.time_extras(ui);
                    ui.separator();
                    ui.with_layout(egui::Layout::left_to_right(egui::Align::Center), |ui| {
                        self.time_slider(ui, time_label.id);
                    });
                });
            });
        }
        if recompute {
            let ctx = ui.ctx().clone();
            self.recompute(&ctx);
        }
    }

    /// Play or pause, restart, speed.
    fn time_buttons(&mut self, ui: &mut egui::Ui) {
        let label = if self.playing { "Pause" } else { "Play" };
        if ui
            .button(label)
            .on_hover_text("Play or pause the gimbal motion.")
            .clicked()
        {
            self.playing = !self.playing;
        }
        if ui
            .button("Restart")
            .on_hover_text("Back to t = 0")
            .clicked()
        {
            self.set_time_s(0.0);
        }
        let speed_label = ui.label("speed");
        egui::ComboBox::from_id_salt("speed")
            .selected_text(format!("{}×", self.view.speed))
            .width(80.0)
            .show_ui(ui, |ui| {
                for s in SPEEDS {
                    ui.selectable_value(&mut self.view.speed, s, format!("{s}×"));
                }
            })
            .response
            .labelled_by(speed_label.id)
            .on_hover_text("Simulated seconds per second of wall-clock time.");
    }

    /// The "whole cycles" box and the gimbal angles; returns whether to recompute.
    fn time_extras(&mut self, ui: &mut egui::Ui) -> bool {
        // Sampling at cycle ends shows the trend only while it still resolves the Schuler
        // oscillation: a cycle of at most an eighth of its period.
        let enabled = self
            .run
            .as_ref()
            .is_some_and(|run| run.short_cycle_s.is_some());
        let r = ui
            .add_enabled(
                enabled,
                egui::Checkbox::new(&mut self.view.cycle_ends, "whole cycles"),
            )
            .on_hover_text(
                "Sample the hours plots only where the IMU is back at its start: the trend \
                 without the swing inside each cycle, which samples seconds to minutes apart \
                 draw as a band. Off: evenly spaced samples.",
            )
            .on_disabled_hover_text(
                "Only for schemes that come back to their start within an eighth of the \
                 Schuler period (about 10 min): sampled less often, the Schuler oscillation \
                 itself would alias.",
            );
        let exact = ui
            .checkbox(&mut self.view.exact, "exact")
            .on_hover_text(format!(
                "Also run the exact strapdown: the full nonlinear mechanisation of the same \
                 moving IMU and errors on the scenario's Earth ({} Hz), its φ and position \
                 error drawn dashed beside the linear model's. Where they part, the paper's \
                 linear error model stops being true (large errors). A slow run, with progress.",
                crate::gui::model::APP_EXACT_RATE_HZ
            ));
        if let Some(run) = &self.run {
            let st = run.input.scheme.state_at(self.view.t_s);
            ui.monospace(format!(
                "α {:5.1}° β {:5.1}°",
                st.angles.outer_rad.to_degrees().rem_euclid(360.0),
                st.angles.inner_rad.to_degrees().rem_euclid(360.0)
            ))
            .on_hover_text(
                "Outer gimbal angle α (about U) and inner gimbal angle β (about L(α)·x), \
                 mod 360°.",
            );
        }
        r.changed() || exact.changed()
    }

    /// The time slider, as wide as the space left.
    fn time_slider(&mut self, ui: &mut egui::Ui, label: egui::Id) {
        let duration_s = self.scenario.run.duration_h * S_PER_H;
        let mut t_h = self.view.t_s / S_PER_H;
        // The slider's own value box is about this wide.
        const VALUE_BOX_PX: f32 = 100.0;
        ui.spacing_mut().slider_width = (ui.available_width() - VALUE_BOX_PX).max(60.0);
        let slider = ui
            .add(
                egui::Slider::new(&mut t_h, 0.0..=duration_s / S_PER_H)
                    .suffix(" h")
                    .max_decimals(3),
            )
            .labelled_by(label)
            .on_hover_text("The time shown by the 3D view and the plot cursors (shared).");
        self.layout.time_slider_width = slider.rect.width();
        if slider.changed() {
            self.set_time_s(t_h * S_PER_H);
        }
    }
}
