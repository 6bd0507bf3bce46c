//! The time bar's line about a long run: while it computes, how far it is, the time left and
//! Cancel; once cancelled, where it stopped and the way to start it again. Nothing otherwise,
//! so that the bar of a quick run is laid out as before.

use super::super::action::{Action, Actions};
use super::super::state::Session;
use eframe::egui;

/// The progress bar's width, points.
const BAR_WIDTH_PX: f32 = 70.0;

/// The line, if a run computes or was cancelled; the button pushes its action.
pub(super) fn run_status(ui: &mut egui::Ui, session: &Session, actions: &mut Actions) {
    if let Some(progress) = session.run_progress() {
        ui.separator();
        ui.add(egui::ProgressBar::new(progress.fraction as f32).desired_width(BAR_WIDTH_PX));
        ui.label(progress.text()).on_hover_text(
            "The time left at the rate so far. The plots draw what is computed meanwhile; \
             the time waits at its front.",
        );
        if ui
            .button("Cancel")
            .on_hover_text(
                "Stop this run. The scenario stays as it is, and what is computed so far stays \
                 drawn (cancelled while the exact strapdown runs: only its overlay goes).",
            )
            .clicked()
        {
            actions.push(Action::CancelRun);
        }
        ui.separator();
    } else if let Some(cancelled) = session.cancelled() {
        ui.separator();
        let what = if cancelled.exact {
            "exact strapdown"
        } else {
            "run"
        };
        ui.label(format!(
            "{what} cancelled at {:.0} %",
            100.0 * cancelled.fraction
        ));
        if ui
            .button("Run again")
            .on_hover_text("Compute the cancelled run again, from its start.")
            .clicked()
        {
            actions.push(Action::Rerun);
        }
        ui.separator();
    }
}
