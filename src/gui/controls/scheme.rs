//! The rotation scheme group: the preset, its rate, direction and dwell, the custom step editor,
//! and what the scheme makes (its period and net turn, or why a static IMU has none).

use super::field::{fixed_label, symbol_label};
use super::steps::steps_ui;
use super::tables::{dwell_field, rate_field};
use super::ControlsState;
use crate::scenario::{Scenario, SchemePreset, StepSpec};
use eframe::egui;

/// Draws the scheme's controls; returns whether the scenario changed.
pub(super) fn scheme_ui(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    state: &mut ControlsState,
) -> bool {
    let mut changed = preset_row(ui, scenario, state);
    if scenario.scheme.preset.has_rate() {
        changed |= rate_field().show(ui, scenario, &mut state.errors);
        changed |= direction_row(ui, scenario);
        if scenario.scheme.preset.has_stops() {
            changed |= dwell_field().show(ui, scenario, &mut state.errors);
        }
    }
    if scenario.scheme.preset == SchemePreset::Custom {
        changed |= steps_ui(ui, scenario, &mut state.errors);
    }
    period_note(ui, scenario);
    changed
}

/// The preset menu; returns whether another preset was chosen.
fn preset_row(ui: &mut egui::Ui, scenario: &mut Scenario, state: &mut ControlsState) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        let label = symbol_label(ui, "scheme").on_hover_text(
            "The rotation scheme: a list of steps repeated forever (docs/model.md).",
        );
        let mut preset = scenario.scheme.preset;
        egui::ComboBox::from_id_salt("scheme_preset")
            .selected_text(preset.name())
            .width(170.0)
            .show_ui(ui, |ui| {
                for p in SchemePreset::ALL {
                    ui.selectable_value(&mut preset, p, p.name())
                        .on_hover_text(preset_tooltip(p));
                }
            })
            .response
            .labelled_by(label.id)
            .on_hover_text(preset_tooltip(preset));
        if preset != scenario.scheme.preset {
            choose_preset(scenario, state, preset);
            changed = true;
        }
    });
    changed
}

/// Switches to `preset`: the custom steps are stashed while another preset is chosen (a preset
/// must have no steps) and come back with `custom`; a preset that turns gets a rate.
fn choose_preset(scenario: &mut Scenario, state: &mut ControlsState, preset: SchemePreset) {
    let old = scenario.scheme.preset;
    if preset == SchemePreset::Custom {
        let steps = if state.stashed_steps.is_empty() {
            steps_of(scenario)
        } else {
            std::mem::take(&mut state.stashed_steps)
        };
        scenario.scheme.steps = steps;
    } else if old == SchemePreset::Custom {
        state.stashed_steps = std::mem::take(&mut scenario.scheme.steps);
    }
    scenario.scheme.preset = preset;
    if preset.has_rate() && scenario.scheme.rate_deg_s == 0.0 {
        scenario.scheme.rate_deg_s = 6.0;
    }
    state.errors.retain(|k, _| !k.starts_with("scheme"));
}

/// The sign of the rate in words, with a button that flips it; returns whether it flipped.
fn direction_row(ui: &mut egui::Ui, scenario: &mut Scenario) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        symbol_label(ui, "direction");
        direction_words(ui, scenario.scheme.rate_deg_s > 0.0).on_hover_text(
            "The sign of ω: + turns counter-clockwise (anticlockwise) about U seen from above, \
             − clockwise.",
        );
        if ui
            .button(REVERSE)
            .on_hover_text("Flip the sign of ω: the direction of every turn.")
            .clicked()
        {
            scenario.scheme.rate_deg_s = -scenario.scheme.rate_deg_s;
            changed = true;
        }
    });
    changed
}

/// The text of the button that flips the rate's sign.
const REVERSE: &str = "reverse";

/// The rate's sign in words, in the room the row leaves beside the [`REVERSE`] button: the long
/// words where they fit, else shorter ones cut to the room. The row must never widen the panel
/// (at its default width beside one side panel the long words made it 12 px wider, issue 16).
fn direction_words(ui: &mut egui::Ui, positive: bool) -> egui::Response {
    let (long, short) = if positive {
        ("+ (counter-clockwise)", "+ (anticlockwise)")
    } else {
        ("− (clockwise)", "− (clockwise)")
    };
    let spacing = ui.spacing().item_spacing.x;
    let button =
        text_width(ui, REVERSE, egui::TextStyle::Button) + 2.0 * ui.spacing().button_padding.x;
    let room = ui.available_width() - spacing - button;
    if text_width(ui, long, egui::TextStyle::Body) <= room {
        ui.label(long)
    } else {
        fixed_label(ui, room.max(0.0), short)
    }
}

/// The width `text` takes on one line in `style`, points.
fn text_width(ui: &egui::Ui, text: &str, style: egui::TextStyle) -> f32 {
    egui::WidgetText::from(text)
        .into_galley(ui, Some(egui::TextWrapMode::Extend), f32::INFINITY, style)
        .size()
        .x
}

/// What the scheme makes: its period and net turn per period, or, for a scheme that does not
/// turn, why it has no period (nothing for a scheme that cannot be built).
fn period_note(ui: &mut egui::Ui, scenario: &Scenario) {
    let Ok(scheme) = scenario.build_scheme() else {
        return;
    };
    let text = if scheme.turns() {
        let net = scheme.net_angles();
        format!(
            "period T = {:.1} s; net turn per period: outer {:+.0}°, inner {:+.0}°",
            scheme.period_s(),
            net.outer_rad.to_degrees(),
            net.inner_rad.to_degrees()
        )
    } else {
        "static: the IMU does not turn, so nothing is modulated and there is no period (the \
         baseline of every scheme)"
            .to_owned()
    };
    ui.add(egui::Label::new(egui::RichText::new(text).weak()).wrap());
}

/// The current scheme's steps as file steps (for seeding the custom editor).
fn steps_of(scenario: &Scenario) -> Vec<StepSpec> {
    match scenario.build_scheme() {
        Ok(scheme) => scheme.steps().iter().copied().map(StepSpec::from).collect(),
        Err(_) => Vec::new(),
    }
}

/// What a preset is, in the words of the paper.
fn preset_tooltip(p: SchemePreset) -> &'static str {
    match p {
        SchemePreset::Continuous => "One turn of +360° about the outer axis at ω, repeated: the one-direction case of sec. 3.1.",
        SchemePreset::Reversing => "+360° then −360° about the outer axis at |ω|: the forward/reverse rotation of sec. 3.1.",
        SchemePreset::FourPosition => "The WSN-7B four-position rotate-stop of conclusion (4): 270° forward, 270° back, with stops.",
        SchemePreset::DualAxis8 => "Dual-axis eight-position sequence: outer and inner 180° turns, each gimbal as far back as forward.",
        SchemePreset::DualAxis16 => "Dual-axis sixteen positions: the eight followed by the same eight reversed.",
        SchemePreset::Static => "No rotation at all: the baseline against which every scheme's auto-compensation is measured.",
        SchemePreset::Custom => "Your own list of steps: rotate a gimbal by a signed angle at a speed, or dwell.",
    }
}
