//! The central panel: a design view when one is open, else the 3D view above the four plots.

use super::super::model::S_PER_H;
use super::super::{plots, RinsApp};
use eframe::egui;

impl RinsApp {
    /// The 3D view and the plots; `one_column` for a phone (fixed heights, scrolled).
    pub(super) fn center(&mut self, ui: &mut egui::Ui, one_column: bool) {
        if self.design_ui(ui) {
            return;
        }
        let height = if one_column {
            260.0
        } else {
            (ui.available_height() * 0.42).max(160.0)
        };
        self.view3d(ui, height);
        ui.add_space(4.0);
        let duration_s = self.scenario.run.duration_h * S_PER_H;
        // The eps plot follows the cursor again on Play or when its window moved.
        let follow =
            self.playing || self.eps_window_start_s.to_bits() != self.eps_start_drawn_s.to_bits();
        self.eps_start_drawn_s = self.eps_window_start_s;
        let top = ui.cursor().top();
        let outcome = plots::plots_ui(
            ui,
            &self.plotted,
            self.view.t_s,
            duration_s,
            follow,
            one_column,
        );
        self.layout.plots = egui::Rect::from_min_max(
            egui::pos2(ui.min_rect().left(), top),
            ui.min_rect().right_bottom(),
        );
        self.layout.eps_detached = outcome.eps_detached;
        if outcome.follow_requested {
            // A NaN never equals the drawn window: the next frame follows.
            self.eps_start_drawn_s = f64::NAN;
            ui.ctx().request_repaint();
        }
        if let Some(t) = outcome.clicked_s {
            self.set_time_s(t);
        }
    }
}
