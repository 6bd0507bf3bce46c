//! The course-change editor: a row per course change (from its start, the heading turns by a
//! signed angle at a constant speed), a button that removes a row, and one that adds a turn
//! after the last. A refusal shows under its row, named by the row numbers the user sees.

use super::commit::{committed_value, error_label, refused_as_not_finite, try_edit, FieldName};
use super::field::{editor_row, row_number, ROW_NUMBER_WIDTH, STEP_VALUE_WIDTH};
use super::FieldErrors;
use crate::engine::units::S_PER_H;
use crate::engine::vehicle::CourseChange;
use crate::scenario::limits::{RATE_DEG_S, TURN_START_H};
use crate::scenario::{Scenario, TurnSpec};
use eframe::egui;

/// The angle of an added course change, deg: a quarter turn to port.
const NEW_TURN_ANGLE_DEG: f64 = 90.0;
/// The speed of an added course change, deg/s (a ship's brisk turn).
const NEW_TURN_RATE_DEG_S: f64 = 3.0;
/// When the first course change added starts, and how long after the last one ends the next
/// one added starts at the least (then at a whole hour), h.
const NEW_TURN_GAP_H: f64 = 1.0;

/// The key of the list of course changes, for a refused addition.
const TURNS_KEY: &str = "vehicle.turns";

/// One column of the editor: the field's name in the file, its heading, the accessible name
/// of its fields (after "course change N"), its unit and drag speed.
struct Column {
    field: &'static str,
    heading: &'static str,
    name: &'static str,
    unit: &'static str,
    speed: f64,
}

/// The editor's columns, in the file's order.
const COLUMNS: [Column; 3] = [
    Column {
        field: "start_h",
        heading: "start (h)",
        name: "start",
        unit: "h",
        speed: 0.1,
    },
    Column {
        field: "angle_deg",
        heading: "Δψ (°)",
        name: "angle",
        unit: "°",
        speed: 1.0,
    },
    Column {
        field: "rate_deg_s",
        heading: "rate (°/s)",
        name: "rate",
        unit: "°/s",
        speed: 0.1,
    },
];

/// A column's tooltip, its range formatted from the limits.
fn column_tooltip(field: &str) -> String {
    match field {
        "start_h" => format!(
            "When the course change starts, h from the run's start, {} or more (one that starts \
             after the run ends never happens). Turns may not overlap in time.",
            TURN_START_H.min
        ),
        "angle_deg" => "Δψ: the course change's signed turn of the heading ψ, deg, nonzero: + \
                        turns counter-clockwise about U (as ψ), − clockwise."
            .to_owned(),
        _ => format!(
            "|ψ'|: the course change's speed, deg/s, nonzero, its size from {} to {} (the sign \
             is not read: the angle's sign is the direction).",
            RATE_DEG_S.min, RATE_DEG_S.max
        ),
    }
}

/// The validator's key of course change `i` (0-based), e.g. `vehicle.turns[1].start_h`.
fn turn_key(i: usize, field: &str) -> String {
    format!("{TURNS_KEY}[{i}].{field}")
}

/// Draws the course-change editor; returns whether the scenario changed.
pub(super) fn turns_ui(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
) -> bool {
    let mut changed = false;
    let mut remove: Option<usize> = None;
    ui.label("course changes: ψ turns by Δψ at |ψ'| from its start")
        .on_hover_text(
            "Course changes, added to the heading ψ(t). Each row turns the vehicle by a signed \
             angle at a constant speed, from its start; turns may not overlap in time.",
        );
    let turns = scenario.vehicle.turns.clone();
    if !turns.is_empty() {
        column_headings(ui);
    }
    for (i, turn) in turns.iter().enumerate() {
        editor_row(ui, |ui| {
            row_number(ui, i);
            changed |= turn_fields(ui, scenario, errors, i, *turn);
            if remove_button(ui, i) {
                remove = Some(i);
            }
        });
        row_errors(ui, errors, i);
    }
    if ui
        .button("+ course change")
        .on_hover_text(format!(
            "Add a turn of {NEW_TURN_ANGLE_DEG:+}° at {NEW_TURN_RATE_DEG_S}°/s, at {NEW_TURN_GAP_H} \
             h or, after the last one, at the first whole hour at least {NEW_TURN_GAP_H} h after \
             it ends."
        ))
        .clicked()
    {
        changed |= add_turn(scenario, errors);
    }
    if let Some(message) = errors.get(TURNS_KEY) {
        error_label(ui, message);
    }
    if let Some(i) = remove.filter(|&i| i < scenario.vehicle.turns.len()) {
        scenario.vehicle.turns.remove(i);
        // Row numbers moved: the old messages would point at the wrong rows.
        errors.retain(|k, _| !k.starts_with(TURNS_KEY));
        changed = true;
    }
    changed
}

/// The columns' headings, over the rows' fields, each with its tooltip.
fn column_headings(ui: &mut egui::Ui) {
    editor_row(ui, |ui| {
        ui.add_space(ROW_NUMBER_WIDTH);
        for column in &COLUMNS {
            ui.add_sized(
                [STEP_VALUE_WIDTH, ui.spacing().interact_size.y],
                egui::Label::new(egui::RichText::new(column.heading).weak()),
            )
            .on_hover_text(column_tooltip(column.field));
        }
    });
}

/// The start, angle and rate of course change `i`; returns whether the scenario changed.
fn turn_fields(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
    i: usize,
    turn: TurnSpec,
) -> bool {
    let mut changed = false;
    let values = [turn.start_h, turn.angle_deg, turn.rate_deg_s];
    for (column, value) in COLUMNS.iter().zip(values) {
        let name = format!("course change {} {}", i + 1, column.name);
        let Some(commit) = committed_value(
            ui,
            STEP_VALUE_WIDTH,
            value,
            column.unit,
            column.speed,
            FieldName::Own(&name),
            &column_tooltip(column.field),
        ) else {
            continue;
        };
        let key = turn_key(i, column.field);
        if refused_as_not_finite(errors, key.clone(), &commit) {
            continue;
        }
        changed |= try_edit(scenario, errors, &key, &commit.shown(), |s| {
            let turn = &mut s.vehicle.turns[i];
            match column.field {
                "start_h" => turn.start_h = commit.value,
                "angle_deg" => turn.angle_deg = commit.value,
                _ => turn.rate_deg_s = commit.value,
            }
        });
    }
    changed
}

/// Row `i`'s remove button; returns whether it was clicked.
fn remove_button(ui: &mut egui::Ui, i: usize) -> bool {
    let name = format!("remove course change {}", i + 1);
    let response = ui
        .add(egui::Button::new("x").small())
        .on_hover_text("Remove this course change");
    // Named for its row: a screen reader (and a test) hears which "x" it is.
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, &name));
    response.clicked()
}

/// Row `i`'s refusals, under it, named by the rows' own numbers.
fn row_errors(ui: &mut egui::Ui, errors: &FieldErrors, i: usize) {
    let prefix = format!("{TURNS_KEY}[{i}].");
    for (k, m) in errors {
        if let Some(field) = k.strip_prefix(&prefix) {
            error_label(ui, &turn_message(i, field, m));
        }
    }
}

/// The message of a refused edit of course change `i`'s `field`, named by the row numbers the
/// user sees (1-based), not the validator's indices.
fn turn_message(i: usize, field: &str, message: &str) -> String {
    let own = format!("{}: ", turn_key(i, field));
    let message = rows_as_shown(&message.replace(&own, ""));
    format!("course change {}, {field}: {message}", i + 1)
}

/// `text` with each `vehicle.turns[k]` (and its `.field`) said as the row the user sees,
/// `course change k+1` (and ` field`).
fn rows_as_shown(text: &str) -> String {
    let prefix = format!("{TURNS_KEY}[");
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(&prefix) {
        out.push_str(&rest[..at]);
        let after = &rest[at + prefix.len()..];
        let index = after
            .find(']')
            .and_then(|end| Some((end, after[..end].parse::<usize>().ok()?)));
        let Some((end, k)) = index else {
            out.push_str(&prefix);
            rest = after;
            continue;
        };
        out.push_str(&format!("course change {}", k + 1));
        rest = &after[end + 1..];
        if let Some(field) = rest.strip_prefix('.') {
            out.push(' ');
            rest = field;
        }
    }
    out.push_str(rest);
    out
}

/// Adds a course change after the last one (see [`NEW_TURN_GAP_H`]); returns whether the
/// scenario changed (a refusal is stored under [`TURNS_KEY`]).
fn add_turn(scenario: &mut Scenario, errors: &mut FieldErrors) -> bool {
    let turn = TurnSpec {
        start_h: next_start_h(&scenario.vehicle.turns),
        angle_deg: NEW_TURN_ANGLE_DEG,
        rate_deg_s: NEW_TURN_RATE_DEG_S,
    };
    let shown = format!(
        "{:+}° at {}°/s from {} h",
        turn.angle_deg, turn.rate_deg_s, turn.start_h
    );
    try_edit(scenario, errors, TURNS_KEY, &shown, |s| {
        s.vehicle.turns.push(turn);
    })
}

/// When an added course change starts, h: [`NEW_TURN_GAP_H`] into the run, or the first whole
/// hour at least that long after the last one ends (the engine's end, as the validator reads
/// it).
fn next_start_h(turns: &[TurnSpec]) -> f64 {
    let last_end_h = turns
        .iter()
        .map(|&t| CourseChange::from(t).end_s() / S_PER_H)
        .fold(None, |acc: Option<f64>, end| {
            Some(acc.map_or(end, |a| a.max(end)))
        });
    match last_end_h {
        Some(end_h) => (end_h + NEW_TURN_GAP_H).ceil(),
        None => NEW_TURN_GAP_H,
    }
}
