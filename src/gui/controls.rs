//! The side panel: every scenario value, named by its symbol in the paper, with tooltips.
//!
//! A typed value is applied when the edit is committed (Enter or focus lost), never per
//! keystroke: a half-typed `370` on the way to `3700` must not become the scenario. A commit (or
//! a drag) is tried on a copy of the scenario and kept only if the field's limits and
//! [`Scenario::validate`] accept it; otherwise the field keeps the value from before the edit
//! and shows, under it, a message naming the text that was typed.

use crate::engine::earth::EarthModel;
use crate::engine::mounting::{split_orthogonal_skew, MountingAngle, ARCSEC_PER_RAD};
use crate::engine::scheme::GimbalAxis;
use crate::scenario::limits::{
    Limit, DURATION_H, DWELL_S, LATITUDE_DEG, MAX_CUSTOM_STEPS, MAX_MOUNTING_ARCSEC, RATE_DEG_S,
    TILT_DEG,
};
use crate::scenario::{ErrorTable, ErrorTerm, Scenario, SchemePreset, Spelling, StepSpec};
use eframe::egui;
use std::borrow::Cow;
use std::cell::RefCell;
use std::collections::BTreeMap;

/// Refused edits: the key's dotted path (as in [`Scenario::validate`]) and the message.
pub type FieldErrors = BTreeMap<String, String>;

/// State of the controls that is not part of the scenario.
#[derive(Default)]
pub struct ControlsState {
    /// Refused edits, shown under their fields.
    pub errors: FieldErrors,
    /// The custom steps kept while another preset is chosen (a preset must have no steps).
    pub stashed_steps: Vec<StepSpec>,
}

/// The values a field accepts, said in words in its refusal message (the validator's
/// `lo ..= hi` is for files; the panel speaks to a person). The numbers are the scenario's
/// [`Limit`]s, the ones the validator reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FieldRule {
    /// Any finite number.
    Finite,
    /// Within `±max` of the limit.
    Within(Limit),
    /// From the limit's `min` to its `max`, both included.
    Between(Limit),
    /// More than zero, at most the limit's `max`.
    PositiveAtMost(Limit),
    /// Nonzero and within `±max` of the limit.
    NonzeroWithin(Limit),
}

impl FieldRule {
    /// Why `v` breaks the limit, completing "`text` is ...", or `None` if it fits.
    fn breach(self, v: f64, symbol: &str, unit: &str) -> Option<String> {
        if v.is_nan() || v.is_infinite() {
            return Some("not a finite number".to_owned());
        }
        let u = |x: f64| with_unit(x, unit);
        let (fits, rule) = match self {
            FieldRule::Finite => (true, String::new()),
            FieldRule::Within(Limit { max, .. }) => (v.abs() <= max, format!("within ±{}", u(max))),
            FieldRule::Between(limit) => (
                limit.contains(v),
                format!("between {} and {}", u(limit.min), u(limit.max)),
            ),
            FieldRule::PositiveAtMost(Limit { max, .. }) => (
                v > 0.0 && v <= max,
                format!("more than {} and at most {}", u(0.0), u(max)),
            ),
            FieldRule::NonzeroWithin(Limit { max, .. }) => (
                v != 0.0 && v.abs() <= max,
                format!("nonzero and within ±{}", u(max)),
            ),
        };
        (!fits).then(|| format!("out of range: {symbol} must be {rule}"))
    }
}

/// `x` with its unit: `30°`, `3600 arcsec`.
fn with_unit(x: f64, unit: &str) -> String {
    if unit == "°" || unit.is_empty() {
        format!("{x}{unit}")
    } else {
        format!("{x} {unit}")
    }
}

/// A value the user committed: the number, and the text typed if it was typed (a drag or an
/// accessibility "set value" has no text).
#[derive(Clone, Debug, PartialEq)]
struct Commit {
    value: f64,
    typed: Option<String>,
}

impl Commit {
    /// How the message names the value: the text as typed, else the number.
    fn shown(&self) -> String {
        match &self.typed {
            Some(t) => t.trim().to_owned(),
            None => format!("{}", self.value),
        }
    }
}

/// A number as typed: egui's reading (whitespace ignored, `−` as minus), `None` if not one.
fn parse_number(text: &str) -> Option<f64> {
    let cleaned: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| if c == '−' { '-' } else { c })
        .collect();
    cleaned.parse().ok()
}

/// A number edited by drag or by typing, applied only on commit. Returns the committed value
/// when there is one this frame (which may equal the old value).
fn committed_value(
    ui: &mut egui::Ui,
    width: f32,
    value: f64,
    unit: &str,
    speed: f64,
    label: Option<egui::Id>,
    tooltip: &str,
) -> Option<Commit> {
    // The parser runs once, on commit; it keeps the typed text for the message. Text that is
    // not a number becomes NaN so that the commit is seen (egui would revert it silently).
    let typed: RefCell<Option<String>> = RefCell::new(None);
    let mut v = value;
    // A fixed width that holds the text as typed (scrolled inside): a long text must not
    // widen the panel.
    let drag = egui::DragValue::new(&mut v)
        .min_size(egui::vec2(width, ui.spacing().interact_size.y))
        .clip_text(true)
        .speed(speed)
        .max_decimals(6)
        .update_while_editing(false)
        .custom_parser(|text| {
            typed.replace(Some(text.to_owned()));
            Some(parse_number(text).unwrap_or(f64::NAN))
        });
    let drag = if unit.is_empty() {
        drag
    } else {
        drag.suffix(format!(" {unit}"))
    };
    let mut response = ui.add(drag);
    if let Some(label) = label {
        response = response.labelled_by(label);
    }
    response.on_hover_text(tooltip);
    let typed = typed.into_inner();
    // `to_bits`: a committed NaN differs from any old value, and an unchanged commit of the
    // same text is not an edit.
    if typed.is_some() || v.to_bits() != value.to_bits() {
        Some(Commit { value: v, typed })
    } else {
        None
    }
}

/// Tries `edit` on a copy of `scenario`; keeps it if valid. Returns whether it changed.
/// A refusal is stored under `key` as "`text` is refused: why".
fn try_edit(
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
    key: &str,
    shown: &str,
    edit: impl FnOnce(&mut Scenario),
) -> bool {
    let mut candidate = scenario.clone();
    edit(&mut candidate);
    if candidate == *scenario {
        errors.remove(key);
        return false;
    }
    match candidate.validate() {
        Ok(()) => {
            *scenario = candidate;
            errors.remove(key);
            true
        }
        Err(e) => {
            // The validator's words, less its file syntax (`lo ..= hi`).
            let why = e.message.replace(" ..= ", " to ");
            let why = if e.key == key {
                why
            } else {
                format!("{}: {why}", e.key)
            };
            errors.insert(key.to_owned(), format!("`{shown}` is refused: {why}"));
            false
        }
    }
}

/// A refusal message, in red, wrapped to the panel's width (it must never widen the panel).
fn error_label(ui: &mut egui::Ui, message: &str) {
    ui.add(
        egui::Label::new(egui::RichText::new(message).color(ui.visuals().error_fg_color)).wrap(),
    );
}

/// Width of a value field, points.
const VALUE_WIDTH: f32 = 96.0;
/// Width of a value field of the step editor, points (five widgets share a row).
const STEP_VALUE_WIDTH: f32 = 64.0;
/// Width of the symbol column of the value rows, points.
const SYMBOL_WIDTH: f32 = 110.0;

/// The symbol of a value row, left-aligned in a column of [`SYMBOL_WIDTH`].
fn symbol_label(ui: &mut egui::Ui, text: &str) -> egui::Response {
    let size = egui::vec2(SYMBOL_WIDTH, ui.spacing().interact_size.y);
    ui.allocate_ui_with_layout(
        size,
        egui::Layout::left_to_right(egui::Align::Center),
        |ui| {
            ui.set_min_size(size);
            ui.add(egui::Label::new(text).truncate())
        },
    )
    .inner
}

/// Where a [`NumberField`]'s number lives in the scenario.
#[derive(Clone, Copy)]
enum Slot {
    /// A scalar of its own, read by `get` and written by `set`.
    Scalar {
        get: fn(&Scenario) -> f64,
        set: fn(&mut Scenario, f64),
    },
    /// An error term's value ([`Scenario::value`]).
    Term(ErrorTerm),
}

impl Slot {
    fn get(self, scenario: &Scenario) -> f64 {
        match self {
            Slot::Scalar { get, .. } => get(scenario),
            Slot::Term(term) => scenario.value(term),
        }
    }

    fn set(self, scenario: &mut Scenario, v: f64) {
        match self {
            Slot::Scalar { set, .. } => set(scenario, v),
            Slot::Term(term) => *scenario.value_mut(term) = v,
        }
    }
}

/// One numeric value of the scenario as the panel shows it: its symbol (with tooltip), the
/// value and its unit, and its refusal message under it.
struct NumberField<'a> {
    /// The key in [`Scenario::validate`]'s terms, e.g. `latitude_deg`.
    key: &'a str,
    /// The symbol shown, e.g. `L` (also the accessible name).
    symbol: &'a str,
    /// Formatted from the limits' constants where it states a range.
    tooltip: Cow<'a, str>,
    unit: &'a str,
    /// Drag speed, value units per point.
    speed: f64,
    rule: FieldRule,
    /// Where the value is read and written.
    slot: Slot,
}

impl NumberField<'_> {
    /// Draws the row; returns whether the scenario changed.
    fn show(&self, ui: &mut egui::Ui, scenario: &mut Scenario, errors: &mut FieldErrors) -> bool {
        let mut changed = false;
        ui.horizontal(|ui| {
            let label = symbol_label(ui, self.symbol).on_hover_text(self.tooltip.as_ref());
            let old = self.slot.get(scenario);
            if let Some(commit) = committed_value(
                ui,
                VALUE_WIDTH,
                old,
                self.unit,
                self.speed,
                Some(label.id),
                &self.tooltip,
            ) {
                changed = self.apply(scenario, errors, &commit);
            }
        });
        if let Some(message) = errors.get(self.key) {
            error_label(ui, message);
        }
        changed
    }

    fn apply(&self, scenario: &mut Scenario, errors: &mut FieldErrors, commit: &Commit) -> bool {
        let shown = commit.shown();
        if commit.typed.is_some() && parse_number(&shown).is_none() {
            errors.insert(
                self.key.to_owned(),
                format!("`{shown}` is not a number: {} keeps its value", self.symbol),
            );
            return false;
        }
        if let Some(why) = self.rule.breach(commit.value, self.symbol, self.unit) {
            errors.insert(self.key.to_owned(), format!("`{shown}` is {why}"));
            return false;
        }
        try_edit(scenario, errors, self.key, &shown, |s| {
            self.slot.set(s, commit.value)
        })
    }
}

/// Draws `fields` one under the other; returns whether the scenario changed.
fn number_fields(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
    fields: &[NumberField<'_>],
) -> bool {
    let mut changed = false;
    for field in fields {
        changed |= field.show(ui, scenario, errors);
    }
    changed
}

/// The IMU's attitude on the inner gimbal, eq. (9) and (19).
fn imu_fields() -> [NumberField<'static>; 3] {
    [
        NumberField {
            key: "imu.heading_deg",
            symbol: "theta0",
            tooltip: Cow::Borrowed(
                "θ0: initial heading of body x from East toward North (eq. 19), deg.",
            ),
            unit: "°",
            speed: 0.5,
            rule: FieldRule::Finite,
            slot: Slot::Scalar {
                get: |s| s.imu.heading_deg,
                set: |s, v| s.imu.heading_deg = v,
            },
        },
        NumberField {
            key: "imu.tilt_deg",
            symbol: "theta",
            tooltip: Cow::Owned(format!(
                "θ: tilt between body z and the rotation axis, deg, from {} to {}. Zero \
             is the aligned case of sec. 3.2 (eq. 20); small tilts give eq. (21).",
                TILT_DEG.min, TILT_DEG.max
            )),
            unit: "°",
            speed: 0.1,
            rule: FieldRule::Between(TILT_DEG),
            slot: Slot::Scalar {
                get: |s| s.imu.tilt_deg,
                set: |s, v| s.imu.tilt_deg = v,
            },
        },
        NumberField {
            key: "imu.tilt_azimuth_deg",
            symbol: "psi",
            tooltip: Cow::Borrowed(
                "ψ: azimuth, from body x, of the body-horizontal axis a = [cos ψ, sin ψ, \
                  0] the tilt turns about, deg.",
            ),
            unit: "°",
            speed: 0.5,
            rule: FieldRule::Finite,
            slot: Slot::Scalar {
                get: |s| s.imu.tilt_azimuth_deg,
                set: |s, v| s.imu.tilt_azimuth_deg = v,
            },
        },
    ]
}

/// The site and the run's length (the Earth model, a menu, is drawn after them).
fn site_and_run_fields() -> [NumberField<'static>; 2] {
    [
        NumberField {
            key: "latitude_deg",
            symbol: "L",
            tooltip: Cow::Owned(format!(
                "L: latitude, deg, within ±{}. Sets ω_ie^n = [0, ω_ie cos L, ω_ie sin \
             L] (ω_ieN, ω_ieU in the paper).",
                LATITUDE_DEG.max
            )),
            unit: "°",
            speed: 0.5,
            rule: FieldRule::Within(LATITUDE_DEG),
            slot: Slot::Scalar {
                get: |s| s.latitude_deg,
                set: |s, v| s.latitude_deg = v,
            },
        },
        NumberField {
            key: "run.duration_h",
            symbol: "run length",
            tooltip: Cow::Owned(format!(
                "How long the navigation error is propagated, h, more than 0 and at \
             most {}.",
                DURATION_H.max
            )),
            unit: "h",
            speed: 0.5,
            rule: FieldRule::PositiveAtMost(DURATION_H),
            slot: Slot::Scalar {
                get: |s| s.run.duration_h,
                set: |s, v| s.run.duration_h = v,
            },
        },
    ]
}

/// The rotation rate of a preset that turns.
fn rate_field() -> NumberField<'static> {
    NumberField {
        key: "scheme.rate_deg_s",
        symbol: "omega",
        tooltip: Cow::Owned(format!(
            "ω: rotation rate, deg/s, nonzero, |ω| at most {}. The sign is the \
             direction: + turns counter-clockwise about U seen from above. Eq. (17)'s \
             2π·sign(ω)·Δ'33 term follows it.",
            RATE_DEG_S.max
        )),
        unit: "°/s",
        speed: 0.1,
        rule: FieldRule::NonzeroWithin(RATE_DEG_S),
        slot: Slot::Scalar {
            get: |s| s.scheme.rate_deg_s,
            set: |s, v| s.scheme.rate_deg_s = v,
        },
    }
}

/// The stop at each position of a preset that stops.
fn dwell_field() -> NumberField<'static> {
    NumberField {
        key: "scheme.dwell_s",
        symbol: "dwell",
        tooltip: Cow::Owned(format!(
            "How long the IMU stops at each position, s, from {} to {}.",
            DWELL_S.min, DWELL_S.max
        )),
        unit: "s",
        speed: 1.0,
        rule: FieldRule::Between(DWELL_S),
        slot: Slot::Scalar {
            get: |s| s.scheme.dwell_s,
            set: |s, v| s.scheme.dwell_s = v,
        },
    }
}

/// The error tables beside mounting, in panel order, each with its group title and what its
/// terms mean (the tooltips say the symbol, the unit, the range and the model's term).
const SENSOR_ERROR_GROUPS: [(ErrorTable, &str, &str); 5] = [
    (
        ErrorTable::GyroBias,
        "Gyro bias  b_g",
        "constant gyro bias on body axis {k}, deg/h: dω^b = b_g + …, modulated by the rotation \
         when it is across the rotation axis",
    ),
    (
        ErrorTable::GyroScaleFactor,
        "Gyro scale factor  δK_g",
        "gyro scale-factor error on body axis {k}, ppm: dω^b = … + δK_g·ω; along the rotation \
         axis it turns the rotation itself into a drift (2π·δK per turn)",
    ),
    (
        ErrorTable::GyroScaleAsymmetry,
        "Gyro scale-factor asymmetry  δKa_g",
        "gyro scale-factor asymmetry on body axis {k}, ppm: the error is δKa·|ω|, the same sign \
         for either direction, so reversing does not cancel it",
    ),
    (
        ErrorTable::AccelBias,
        "Accelerometer bias  b_a",
        "accelerometer bias on body axis {k}, µg (1 µg = 9.80665e-6 m/s²): df^b = b_a + …; a \
         static IMU tilts by b_a/g",
    ),
    (
        ErrorTable::AccelScaleFactor,
        "Accelerometer scale factor  δK_a",
        "accelerometer scale-factor error on body axis {k}, ppm: df^b = … + δK_a·f",
    ),
];

/// One error term's row: its value in its table's unit, within its table's range.
fn error_term_row(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
    term: ErrorTerm,
    symbol: &str,
    tooltip: &str,
) -> bool {
    let table = term.table;
    NumberField {
        key: &term.name(),
        symbol,
        tooltip: Cow::Borrowed(tooltip),
        unit: table.unit(),
        speed: table.unit_size() / 10.0,
        rule: FieldRule::Within(table.limit()),
        slot: Slot::Term(term),
    }
    .show(ui, scenario, errors)
}

/// The groups of the bias, scale-factor and asymmetry terms; a group with a nonzero term opens.
fn sensor_error_groups(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
) -> bool {
    let mut changed = false;
    for (table, title, meaning) in SENSOR_ERROR_GROUPS {
        let terms: Vec<ErrorTerm> = (0..table.components().len())
            .map(|component| ErrorTerm { table, component })
            .collect();
        let any_on = terms.iter().any(|&t| scenario.value(t) != 0.0);
        let header = if any_on {
            format!("{title}  (on)")
        } else {
            title.to_owned()
        };
        egui::CollapsingHeader::new(header)
            .id_salt(table.key())
            .default_open(any_on)
            .show(ui, |ui| {
                for term in terms {
                    let k = table.components()[term.component];
                    let symbol = format!("{}_{k}", table.symbol());
                    let tooltip = format!(
                        "{symbol}: {} (within ±{} {}).",
                        meaning.replace("{k}", k),
                        table.limit().max,
                        table.limit().unit
                    );
                    changed |= error_term_row(ui, scenario, errors, term, &symbol, &tooltip);
                }
            });
    }
    changed
}

/// Draws the controls; returns whether the scenario changed.
pub fn controls_ui(ui: &mut egui::Ui, scenario: &mut Scenario, state: &mut ControlsState) -> bool {
    let mut changed = false;
    let errors = &mut state.errors;

    ui.horizontal(|ui| {
        let label = ui
            .label("name")
            .on_hover_text("Free text, saved in the scenario file.");
        let mut name = scenario.name.clone();
        let width = ui.available_width().clamp(80.0, 220.0);
        if ui
            .add(egui::TextEdit::singleline(&mut name).desired_width(width))
            .labelled_by(label.id)
            .changed()
        {
            scenario.name = name;
            changed = true;
        }
    });

    egui::CollapsingHeader::new("Gyro mounting errors  η_ij (eq. 8)")
        .default_open(true)
        .show(ui, |ui| {
            for angle in MountingAngle::ALL {
                let k = angle.key();
                let symbol = format!("eta_{k}");
                let tooltip = format!(
                    "η_{k}: gyro {}, arcsec (within ±{MAX_MOUNTING_ARCSEC}). Row {} of ΔC in \
                     eq. (8); the rate error is ΔC·ω_ib^b (eq. 13).",
                    angle.meaning(),
                    angle.row()
                );
                let term = ErrorTerm {
                    table: ErrorTable::GyroMounting,
                    component: angle.index(),
                };
                changed |= error_term_row(ui, scenario, errors, term, &symbol, &tooltip);
            }
            mounting_split_ui(ui, scenario);
        });

    egui::CollapsingHeader::new("Accelerometer mounting errors  ΔA")
        .default_open(false)
        .show(ui, |ui| {
            for angle in MountingAngle::ALL {
                let k = angle.key();
                let symbol = format!("accel eta_{k}");
                let tooltip = format!(
                    "The accelerometers' η_{k}: accelerometer {}, arcsec (within \
                     ±{MAX_MOUNTING_ARCSEC}). Same layout as eq. (8); the force error is ΔA·f^b.",
                    angle.meaning()
                );
                let term = ErrorTerm {
                    table: ErrorTable::AccelMounting,
                    component: angle.index(),
                };
                changed |= error_term_row(ui, scenario, errors, term, &symbol, &tooltip);
            }
        });

    changed |= sensor_error_groups(ui, scenario, errors);

    egui::CollapsingHeader::new("IMU attitude  M = Rz(θ0)·Rot(a, θ) (eq. 9, 19)")
        .default_open(true)
        .show(ui, |ui| {
            changed |= number_fields(ui, scenario, errors, &imu_fields());
        });

    egui::CollapsingHeader::new("Rotation scheme")
        .default_open(true)
        .show(ui, |ui| {
            changed |= scheme_ui(ui, scenario, state);
        });
    let errors = &mut state.errors;

    egui::CollapsingHeader::new("Site and run")
        .default_open(true)
        .show(ui, |ui| {
            changed |= number_fields(ui, scenario, errors, &site_and_run_fields());
            ui.horizontal(|ui| {
                let label = symbol_label(ui, "Earth model").on_hover_text(
                    "wgs84: meridian and prime-vertical radii and normal gravity at L; \
                         sphere: R = 6378137 m, g = 9.80665 m/s².",
                );
                let mut earth = scenario.earth;
                egui::ComboBox::from_id_salt("earth_model")
                    .selected_text(earth.name())
                    .show_ui(ui, |ui| {
                        for &m in EarthModel::ALL {
                            ui.selectable_value(&mut earth, m, m.name());
                        }
                    })
                    .response
                    .labelled_by(label.id);
                if earth != scenario.earth {
                    scenario.earth = earth;
                    changed = true;
                }
            });
        });
    changed
}

fn mounting_split_ui(ui: &mut egui::Ui, scenario: &Scenario) {
    let split = split_orthogonal_skew(&scenario.gyro_mounting_arcsec.to_angles().matrix());
    let o = split.orthogonal_rotation_rad() * ARCSEC_PER_RAD;
    let s = split.skew_rad() * ARCSEC_PER_RAD;
    ui.add_space(4.0);
    ui.label(egui::RichText::new("Eq. (26): ΔC = orthogonal + skew").strong())
        .on_hover_text(
            "The antisymmetric part turns the whole triad by a small angle (orthogonal mounting \
             error: a suitable dual-axis scheme cancels it). The symmetric part means the axes \
             are not orthogonal (skew mounting error: no rotation relative to the local level \
             frame cancels it).",
        );
    // Wrapped labels, not a grid: larger angles must not widen the panel.
    for (name, v) in [("orthogonal v", o), ("skew s_xy s_xz s_yz", s)] {
        ui.horizontal_wrapped(|ui| {
            ui.label(name);
            ui.monospace(format!("{:+.3} {:+.3} {:+.3} arcsec", v.x, v.y, v.z));
        });
    }
    ui.add(
        egui::Label::new(
            egui::RichText::new(
                "v: rotation vector of the antisymmetric part; s: off-diagonals of the symmetric \
                 part.",
            )
            .weak(),
        )
        .wrap(),
    );
}

/// The current scheme's steps as file steps (for seeding the custom editor).
fn steps_of(scenario: &Scenario) -> Vec<StepSpec> {
    match scenario.build_scheme() {
        Ok(scheme) => scheme.steps().iter().copied().map(StepSpec::from).collect(),
        Err(_) => Vec::new(),
    }
}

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

fn scheme_ui(ui: &mut egui::Ui, scenario: &mut Scenario, state: &mut ControlsState) -> bool {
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
            changed = true;
        }
    });
    if scenario.scheme.preset.has_rate() {
        changed |= rate_field().show(ui, scenario, &mut state.errors);
        ui.horizontal(|ui| {
            symbol_label(ui, "direction");
            let positive = scenario.scheme.rate_deg_s > 0.0;
            ui.label(if positive {
                "+ (counter-clockwise)"
            } else {
                "− (clockwise)"
            });
            if ui
                .button("reverse")
                .on_hover_text("Flip the sign of ω: the direction of every turn.")
                .clicked()
            {
                scenario.scheme.rate_deg_s = -scenario.scheme.rate_deg_s;
                changed = true;
            }
        });
        if scenario.scheme.preset.has_stops() {
            changed |= dwell_field().show(ui, scenario, &mut state.errors);
        }
    }
    if scenario.scheme.preset == SchemePreset::Custom {
        changed |= steps_ui(ui, scenario, &mut state.errors);
    }
    if let Ok(scheme) = scenario.build_scheme().map(|s| s.turns().then_some(s)) {
        let Some(scheme) = scheme else {
            ui.add(
                egui::Label::new(
                    egui::RichText::new(
                        "static: the IMU does not turn, so nothing is modulated and there is no \
                         period (the baseline of every scheme)",
                    )
                    .weak(),
                )
                .wrap(),
            );
            return changed;
        };
        let net = scheme.net_angles();
        ui.add(
            egui::Label::new(
                egui::RichText::new(format!(
                    "period T = {:.1} s; net turn per period: outer {:+.0}°, inner {:+.0}°",
                    scheme.period_s(),
                    net.outer_rad.to_degrees(),
                    net.inner_rad.to_degrees()
                ))
                .weak(),
            )
            .wrap(),
        );
    }
    changed
}

/// What a button of the step editor asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
enum StepAction {
    MoveUp(usize),
    Remove(usize),
    Add(StepKind),
}

/// The kinds of step the editor adds.
#[derive(Clone, Copy, Debug, PartialEq)]
enum StepKind {
    Outer,
    Inner,
    Dwell,
}

/// The validator's key of step `i` (0-based), e.g. `scheme.steps[3].angle_deg`.
fn step_key(i: usize, field: &str) -> String {
    format!("scheme.steps[{i}].{field}")
}

/// The message of a refused step edit, named by the row number the user sees (1-based).
fn step_message(i: usize, field: &str, message: &str) -> String {
    // The validator says `scheme.steps[16].rate_deg_s`; the row is labelled 17.
    let internal = step_key(i, field);
    let message = message.replace(&format!("{internal}: "), "");
    format!("step {}, {field}: {message}", i + 1)
}

fn steps_ui(ui: &mut egui::Ui, scenario: &mut Scenario, errors: &mut FieldErrors) -> bool {
    let mut changed = false;
    let mut action: Option<StepAction> = None;
    ui.label("custom steps (repeated forever):");
    let steps = scenario.scheme.steps.clone();
    let count = steps.len();
    for (i, step) in steps.iter().enumerate() {
        ui.horizontal_wrapped(|ui| {
            ui.add_sized([24.0, ui.spacing().interact_size.y], egui::Label::new(format!("{}.", i + 1)));
            match *step {
                StepSpec::Rotate {
                    axis,
                    angle_deg,
                    rate_deg_s,
                } => {
                    let mut axis_v = axis;
                    let name = format!("step {} axis", i + 1);
                    egui::ComboBox::from_id_salt(("step_axis", i))
                        .selected_text(axis_v.name())
                        .width(60.0)
                        .show_ui(ui, |ui| {
                            ui.selectable_value(&mut axis_v, GimbalAxis::Outer, "outer");
                            ui.selectable_value(&mut axis_v, GimbalAxis::Inner, "inner");
                        })
                        .response
                        .widget_info(|| {
                            egui::WidgetInfo::labeled(egui::Role::ComboBox, true, &name)
                        });
                    if axis_v != axis {
                        changed |= try_edit(
                            scenario,
                            errors,
                            &step_key(i, "axis"),
                            axis_v.name(),
                            |s| {
                                s.scheme.steps[i] = StepSpec::Rotate {
                                    axis: axis_v,
                                    angle_deg,
                                    rate_deg_s,
                                };
                            },
                        );
                    }
                    let angle = committed_value(
                        ui,
                        STEP_VALUE_WIDTH,
                        angle_deg,
                        "°",
                        1.0,
                        None,
                        "Signed angle, deg, nonzero: the sign is the direction.",
                    );
                    let rate = committed_value(
                        ui,
                        STEP_VALUE_WIDTH,
                        rate_deg_s,
                        "°/s",
                        0.1,
                        None,
                        &format!("Speed, deg/s, more than 0 and at most {}.", RATE_DEG_S.max),
                    );
                    for (field, commit) in [("angle_deg", angle), ("rate_deg_s", rate)] {
                        let Some(commit) = commit else { continue };
                        let key = step_key(i, field);
                        let shown = commit.shown();
                        if !commit.value.is_finite() {
                            let what = if parse_number(&shown).is_none() {
                                "not a number"
                            } else {
                                "not a finite number"
                            };
                            errors.insert(key, format!("`{shown}` is {what}"));
                            continue;
                        }
                        changed |= try_edit(scenario, errors, &key, &shown, |s| {
                            if let StepSpec::Rotate {
                                angle_deg, rate_deg_s, ..
                            } = &mut s.scheme.steps[i]
                            {
                                if field == "angle_deg" {
                                    *angle_deg = commit.value;
                                } else {
                                    *rate_deg_s = commit.value;
                                }
                            }
                        });
                    }
                }
                StepSpec::Dwell { dwell_s } => {
                    ui.add_sized([60.0, ui.spacing().interact_size.y], egui::Label::new("dwell"));
                    if let Some(commit) = committed_value(
                        ui,
                        STEP_VALUE_WIDTH,
                        dwell_s,
                        "s",
                        1.0,
                        None,
                        &format!("Stop, s, more than 0 and at most {}.", DWELL_S.max),
                    ) {
                        let key = step_key(i, "dwell_s");
                        let shown = commit.shown();
                        if commit.value.is_finite() {
                            changed |= try_edit(scenario, errors, &key, &shown, |s| {
                                s.scheme.steps[i] = StepSpec::Dwell {
                                    dwell_s: commit.value,
                                };
                            });
                        } else {
                            let what = if parse_number(&shown).is_none() {
                                "not a number"
                            } else {
                                "not a finite number"
                            };
                            errors.insert(key, format!("`{shown}` is {what}"));
                        }
                    }
                }
            }
            if ui
                .add_enabled(i > 0, egui::Button::new("up").small())
                .on_hover_text("Move this step up")
                .on_disabled_hover_text("The first step cannot move up.")
                .clicked()
            {
                action = Some(StepAction::MoveUp(i));
            }
            if ui
                .add_enabled(count > 1, egui::Button::new("x").small())
                .on_hover_text("Remove this step")
                .on_disabled_hover_text(
                    "A custom scheme needs at least one step: add another before removing this one.",
                )
                .clicked()
            {
                action = Some(StepAction::Remove(i));
            }
        });
        // This row's refusals, under it, named by the row's own number.
        let prefix = format!("scheme.steps[{i}].");
        let mine: Vec<String> = errors
            .iter()
            .filter_map(|(k, m)| {
                k.strip_prefix(&prefix)
                    .map(|field| step_message(i, field, m))
            })
            .collect();
        for message in mine {
            error_label(ui, &message);
        }
    }
    if let Some(message) = errors.get("scheme.steps") {
        error_label(ui, message);
    }
    let room = scenario.scheme.steps.len() < MAX_CUSTOM_STEPS;
    // At the file format's limit the buttons are off (the limit's message says why).
    ui.add_enabled_ui(room, |ui| {
        ui.horizontal_wrapped(|ui| {
            if ui.button("+ outer turn").clicked() {
                action = Some(StepAction::Add(StepKind::Outer));
            }
            if ui.button("+ inner turn").clicked() {
                action = Some(StepAction::Add(StepKind::Inner));
            }
            if ui.button("+ dwell").clicked() {
                action = Some(StepAction::Add(StepKind::Dwell));
            }
        });
    });
    if let Some(action) = action {
        let steps = &mut scenario.scheme.steps;
        let len = steps.len();
        match action {
            StepAction::MoveUp(i) if i > 0 && i < len => steps.swap(i, i - 1),
            StepAction::Remove(i) if i < len && len > 1 => {
                steps.remove(i);
            }
            StepAction::Add(kind) => steps.push(match kind {
                StepKind::Outer | StepKind::Inner => StepSpec::Rotate {
                    axis: if kind == StepKind::Outer {
                        GimbalAxis::Outer
                    } else {
                        GimbalAxis::Inner
                    },
                    angle_deg: 180.0,
                    rate_deg_s: 10.0,
                },
                StepKind::Dwell => StepSpec::Dwell { dwell_s: 60.0 },
            }),
            _ => {}
        }
        // Row numbers moved: the old messages would point at the wrong rows.
        errors.retain(|k, _| !k.starts_with("scheme.steps"));
        changed = true;
    }
    changed
}
