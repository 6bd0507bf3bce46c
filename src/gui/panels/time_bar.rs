//! The time bar: play, pause and speed, a long run's progress (and Cancel), the "whole
//! cycles" sampling, the gimbal angles and the time slider shared by the 3D view and the plots.

use super::super::action::Action;
use super::super::model::{RunOptions, S_PER_H};
use super::super::state::{Playback, SPEEDS};
use super::run_status::run_status;
use super::Pieces;
use eframe::egui;

/// The whole bar; `narrow` for a phone (the slider on its own row).
pub(super) fn time_bar(ui: &mut egui::Ui, p: &mut Pieces<'_>, narrow: bool) {
    let duration_s = p.session.duration_s();
    let mut options = p.session.options();
    if narrow {
        // A phone: the buttons on one (wrapped) row, the slider on its own.
        ui.horizontal_wrapped(|ui| {
            time_buttons(ui, p.playback, duration_s);
            run_status(ui, p.session, p.actions);
            time_extras(ui, p, &mut options);
        });
        ui.horizontal(|ui| {
            let time_label = ui.label("time t");
            time_slider(ui, p, time_label.id);
        });
    } else {
        ui.horizontal(|ui| {
            time_buttons(ui, p.playback, duration_s);
            run_status(ui, p.session, p.actions);
            let time_label = ui.label("time t");
            // The slider takes the width the other items leave: the trailing items are
            // laid out first, right to left, and the slider fills the rest (issue 10.6).
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                time_extras(ui, p, &mut options);
                ui.separator();
                ui.with_layout(egui::Layout::left_to_right(egui::Align::Center), |ui| {
                    time_slider(ui, p, time_label.id);
                });
            });
        });
    }
    if options != p.session.options() {
        p.actions.push(Action::SetRunOptions(options));
    }
}

/// Play or pause, restart, speed.
fn time_buttons(ui: &mut egui::Ui, playback: &mut Playback, duration_s: f64) {
    let label = if playback.is_playing() {
        "Pause"
    } else {
        "Play"
    };
    if ui
        .button(label)
        .on_hover_text("Play or pause the gimbal motion.")
        .clicked()
    {
        playback.set_playing(!playback.is_playing());
    }
    if ui
        .button("Restart")
        .on_hover_text("Back to t = 0")
        .clicked()
    {
        playback.set_t_s(0.0, duration_s);
    }
    let speed_label = ui.label("speed");
    let mut speed = playback.speed();
    egui::ComboBox::from_id_salt("speed")
        .selected_text(format!("{speed}×"))
        .width(80.0)
        .show_ui(ui, |ui| {
            for s in SPEEDS {
                ui.selectable_value(&mut speed, s, format!("{s}×"));
            }
        })
        .response
        .labelled_by(speed_label.id)
        .on_hover_text("Simulated seconds per second of wall-clock time.");
    playback.set_speed(speed);
}

/// The "whole cycles" and "exact" boxes (into `options`) and the gimbal angles.
fn time_extras(ui: &mut egui::Ui, p: &Pieces<'_>, options: &mut RunOptions) {
    // Sampling at cycle ends shows the trend only while it still resolves the Schuler
    // oscillation: a cycle of at most an eighth of its period.
    let enabled = p
        .session
        .run()
        .is_some_and(|run| run.short_cycle_s.is_some());
    ui.add_enabled(
        enabled,
        egui::Checkbox::new(&mut options.cycle_ends, "whole cycles"),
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
    ui.checkbox(&mut options.exact, "exact")
        .on_hover_text(format!(
            "Also run the exact strapdown: the full nonlinear mechanisation of the same \
             moving IMU and errors on the scenario's Earth ({} Hz), its φ and position \
             error drawn dashed beside the linear model's. Where they part, the paper's \
             linear error model stops being true (large errors). A slow run, with progress.",
            crate::gui::model::APP_EXACT_RATE_HZ
        ));
    if let Some(input) = p.session.input() {
        let st = input.scheme.state_at(p.playback.t_s());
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
}

/// The time slider, as wide as the space left.
fn time_slider(ui: &mut egui::Ui, p: &mut Pieces<'_>, label: egui::Id) {
    let duration_s = p.session.duration_s();
    let mut t_h = p.playback.t_s() / S_PER_H;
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
    p.panels.layout.time_slider_width = slider.rect.width();
    if slider.changed() {
        // Not past what is computed of a run still computing.
        p.playback.set_t_s(t_h * S_PER_H, p.session.computed_s());
    }
}
