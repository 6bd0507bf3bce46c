//! The groups of the sensor error terms: gyro and accelerometer mounting (with the gyro's split
//! into orthogonal and skew parts, eq. 26) and the bias, scale-factor and asymmetry tables.

use super::commit::FieldRule;
use super::field::{NumberField, Slot};
use super::FieldErrors;
use crate::engine::mounting::{split_orthogonal_skew, MountingAngle, ARCSEC_PER_RAD};
use crate::scenario::limits::MAX_MOUNTING_ARCSEC;
use crate::scenario::{ErrorTable, ErrorTerm, Scenario};
use eframe::egui;
use std::borrow::Cow;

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
pub(super) fn sensor_error_groups(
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

/// The gyro mounting group, eq. (8), with its split into orthogonal and skew parts; open.
pub(super) fn gyro_mounting_group(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
) -> bool {
    let mut changed = false;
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
    changed
}

/// The accelerometer mounting group, `ΔA`; closed.
pub(super) fn accel_mounting_group(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
) -> bool {
    let mut changed = false;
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
    changed
}

/// Eq. (26): the gyro mounting matrix split into its orthogonal and skew parts, in words.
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
