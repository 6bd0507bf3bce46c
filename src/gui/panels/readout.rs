//! The readout: the run's numbers (the period, the accumulated error angle per period, per
//! cycle and at the end, the attitude and position errors) as text beside the lessons.

use super::super::model::{Run, M_PER_NMI, S_PER_H};
use super::super::state::Session;
use crate::engine::mounting::ARCSEC_PER_RAD;
use crate::engine::simulation::NavSample;
use eframe::egui::{self, RichText};
use nalgebra::Vector3;

/// The readout of the current run (or why there is none); `inline` puts each value on its
/// name's row of a grid (the presenting mode: no scrolling for the numbers).
pub(super) fn readout(ui: &mut egui::Ui, session: &Session, inline: bool) {
    ui.label(RichText::new("Readout").strong());
    ui.weak("vectors are E N U; \" = arcsec");
    if let Some(e) = session.run_error() {
        ui.colored_label(ui.visuals().error_fg_color, e);
    }
    // Above the numbers, so that it shows for the first run too (before there are any).
    if let Some(progress) = session.run_progress() {
        let fraction = progress.fraction;
        ui.horizontal(|ui| {
            ui.spinner();
            ui.add(
                egui::ProgressBar::new(fraction as f32)
                    .desired_width(120.0)
                    .text(format!("{:.0} %", 100.0 * fraction)),
            );
        });
        // The time left and Cancel are in the time bar, which every layout shows.
        if session.run().is_none() {
            ui.weak("computing: the numbers come with the whole run (Cancel in the time bar)");
        }
    }
    let Some(run) = session.run() else {
        if session.cancelled().is_some() {
            ui.weak("run cancelled: the numbers come with a whole run (Run again in the time bar)");
        }
        return;
    };
    let rows = |ui: &mut egui::Ui| {
        period_rows(ui, run, inline);
        whole_cycles_row(ui, run, inline);
        end_rows(ui, &run.output.final_sample, inline);
    };
    if inline {
        // Presenting: a name and its value on one row, rows close together, so that the
        // wrong-order lesson's eleven rows fit beside its text at 1280x720 (issue 16; each
        // wrapped onto two lines and the column scrolled). The column's width is the
        // window's share there, so the grid does not widen it.
        egui::Grid::new("readout_rows")
            .num_columns(2)
            .spacing([10.0, 1.0])
            .show(ui, rows);
    } else {
        // A name line above each value, not a grid: a grid's columns widen the panel when a
        // scheme adds rows with longer names or values.
        ui.vertical(rows);
    }
}

/// The period, the accumulation over each period of a cycle (the first period for most
/// schemes) and over the cycle, and eq. (17).
fn period_rows(ui: &mut egui::Ui, run: &Run, inline: bool) {
    let out = &run.output;
    let a = ARCSEC_PER_RAD;
    let period = match out.rotation_period_s {
        Some(period_s) => format!("{:.1} s ({} whole)", period_s, out.periods.len()),
        None => "none: static IMU".to_owned(),
    };
    named_value(ui, inline, "period T", None, period);
    // A scheme back at its start only every few periods: each period of the cycle, and the
    // cycle, so that the readout tells the same story as the period plot.
    let cycle = run.cycle_periods.unwrap_or(1);
    let whole_cycle_run = cycle > 1 && out.periods.len() >= cycle;
    let shown = if whole_cycle_run { cycle } else { 1 };
    for k in 0..shown {
        if let Some(p) = out.periods.get(k) {
            let name = format!("∫ε^n dt, period {}", k + 1);
            vector_row(ui, inline, name, "E, N, U, arcsec", p * a, 4);
        }
    }
    if whole_cycle_run {
        let mut sum = Vector3::zeros();
        for k in 0..cycle {
            sum += out.periods.get(k).unwrap_or_else(Vector3::zeros);
        }
        vector_row(
            ui,
            inline,
            format!("per cycle ({cycle} periods)"),
            "The scheme is back at its start only after this many periods: ∫ε^n dt over one \
             cycle, E, N, U, arcsec",
            sum * a,
            4,
        );
    }
    if let Some(c) = out.closed_form_period_rad {
        vector_row(
            ui,
            inline,
            "eq. (17)",
            "closed form, E, N, U, arcsec",
            c * a,
            4,
        );
    } else if let Some((line, why)) = no_closed_form(run) {
        // Said, not left out: lesson D's text points here to say there is none.
        if inline {
            let (name, value) = line.split_once(": ").unwrap_or((line, ""));
            named_value(
                ui,
                inline,
                format!("{name}:"),
                Some(why.into()),
                value.into(),
            );
        } else {
            ui.label(line).on_hover_text(why);
            ui.add_space(3.0);
        }
    }
}

/// The line the readout shows where eq. (17)'s row would be, with its hover text, when the
/// gyro asymmetry is what rules the closed form out (the engine checks it first:
/// `SimulationInput::closed_form_period_integral`). Other schemes without the closed form (any
/// but one continuous turn) show no row, as before.
fn no_closed_form(run: &Run) -> Option<(&'static str, &'static str)> {
    let rotates = run.output.rotation_period_s.is_some();
    (rotates && run.input.gyro.has_asymmetry()).then_some((
        "eq. (17): no closed form with asymmetry",
        "The asymmetry's error δKa·|ω| has kinks where a body rate changes sign: no closed form \
         in general.",
    ))
}

/// The accumulation at the end of the last whole cycle, where the run ends inside a period
/// (otherwise it is the end value).
fn whole_cycles_row(ui: &mut egui::Ui, run: &Run, inline: bool) {
    let out = &run.output;
    let (whole, at_whole) = run.whole_cycles;
    let whole_end_s = whole as f64 * out.period_s;
    let inside = run.input.duration_s - whole_end_s > 1e-9 * run.input.duration_s;
    if whole > 0 && out.period_s > 0.0 && inside {
        vector_row(
            ui,
            inline,
            format!("∫ε^n dt, {:.1} h", whole as f64 * out.period_s / S_PER_H),
            format!(
                "At the end of the last whole cycle ({whole} periods): without the swing \
                 inside an unfinished period. E, N, U, arcsec"
            ),
            at_whole * ARCSEC_PER_RAD,
            1,
        );
    }
}

/// The accumulated angle, the attitude error and the position error at the end of the run.
fn end_rows(ui: &mut egui::Ui, f: &NavSample, inline: bool) {
    let a = ARCSEC_PER_RAD;
    let acc = f.state.eps_integral_n * a;
    vector_row(
        ui,
        inline,
        format!("∫ε^n dt, {:.0} h (end)", f.t_s / S_PER_H),
        "The paper's accumulated error angle at the end of the run, E, N, U, arcsec (may fall \
         inside a period)",
        acc,
        1,
    );
    let degrees = format!("{:+.4}°", acc.z / 3600.0);
    named_value(ui, inline, "  = U in degrees", None, degrees);
    vector_row(
        ui,
        inline,
        format!("φ at {:.0} h", f.t_s / S_PER_H),
        "The navigation attitude error, E, N, U, arcsec (grows like −∫ε^n dt)",
        f.state.phi_n * a,
        1,
    );
    let position = format!(
        "{:.1} m = {:.3} nmi",
        f.position_error_m,
        f.position_error_m / M_PER_NMI
    );
    named_value(ui, inline, "position error", None, position);
}

/// One quantity of the readout: its `name` (what it is on hover) on one line, the E, N, U
/// components of `v` with `decimals` decimals on the next.
fn vector_row(
    ui: &mut egui::Ui,
    inline: bool,
    name: impl Into<egui::WidgetText>,
    hover: impl Into<egui::WidgetText>,
    v: Vector3<f64>,
    decimals: usize,
) {
    let d = decimals;
    let value = format!("{:+.d$} {:+.d$} {:+.d$} \"", v.x, v.y, v.z);
    named_value(ui, inline, name, Some(hover.into()), value);
}

/// A `name` (with what it is on hover) and its `value`: on two lines, or on one row of the
/// readout's grid when `inline`.
fn named_value(
    ui: &mut egui::Ui,
    inline: bool,
    name: impl Into<egui::WidgetText>,
    hover: Option<egui::WidgetText>,
    value: String,
) {
    let add = |ui: &mut egui::Ui| {
        let label = ui.label(name);
        if let Some(hover) = hover {
            label.on_hover_text(hover);
        }
        // Brighter on a projector.
        let value = RichText::new(value).monospace();
        ui.label(if inline { value.strong() } else { value });
    };
    add(ui);
    if inline {
        ui.end_row();
    } else {
        ui.add_space(3.0);
    }
}
