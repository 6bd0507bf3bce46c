//! The random sensor errors' groups: angle and velocity random walk, and each triad's bias
//! instability with its correlation time. What no rotation cancels, and no calibration removes;
//! they change nothing in the Run view's error model and are the Error budget's noise terms.

use super::commit::FieldRule;
use super::field::{NumberField, Slot};
use super::FieldErrors;
use crate::scenario::{Axis, NoiseTable, Scenario};
use eframe::egui;
use std::borrow::Cow;

/// A table as the panel shows it: the table and what its tooltip says (`{k}` the axis); the
/// symbol, unit and range are the table's.
type NoiseEntry = (NoiseTable, &'static str);

/// Each group: its title and its tables.
const NOISE_GROUPS: [(&str, &[NoiseEntry]); 4] = [
    (
        "Gyro angle random walk  N_g (noise)",
        &[(
            NoiseTable::GyroArw,
            "gyro angle random walk on body axis {k}: white rate noise of PSD N_g², an angle \
             variance N_g²·t (1 °/sqrt(h) = (π/180)/60 rad/sqrt(s) = 0.0167 °/h/sqrt(Hz)). No rotation \
             changes it: C·Q·C^T = Q",
        )],
    ),
    (
        "Gyro bias instability  Gauss-Markov (noise)",
        &[
            (
                NoiseTable::GyroBiasInstability,
                "gyro bias instability on body axis {k}: a first-order Gauss-Markov bias \
                 b' = −b/τ + w of steady-state 1-sigma s. Rotation modulates it like a constant \
                 bias when τ is long against the scheme's period, not when it is short",
            ),
            (
                NoiseTable::GyroBiasCorrelation,
                "the correlation time τ of that bias on body axis {k} (default 3600 s)",
            ),
        ],
    ),
    (
        "Accelerometer velocity random walk  N_a (noise)",
        &[(
            NoiseTable::AccelVrw,
            "accelerometer velocity random walk on body axis {k}: white force noise of PSD \
             N_a², a velocity variance N_a²·t (1 µg/sqrt(Hz) = 9.80665e-6 m/s²/sqrt(Hz))",
        )],
    ),
    (
        "Accelerometer bias instability  Gauss-Markov (noise)",
        &[
            (
                NoiseTable::AccelBiasInstability,
                "accelerometer bias instability on body axis {k}: a Gauss-Markov bias of \
                 steady-state 1-sigma s (µg)",
            ),
            (
                NoiseTable::AccelBiasCorrelation,
                "the correlation time τ of that bias on body axis {k} (default 3600 s)",
            ),
        ],
    ),
];

/// One random error's row on one axis.
fn noise_row(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
    (table, meaning): NoiseEntry,
    axis: Axis,
) -> bool {
    let limit = table.limit();
    let k = axis.key();
    let symbol = format!("{}_{k}", table.symbol());
    let tooltip = format!(
        "{symbol}: {}, {} ({} to {} {}).",
        meaning.replace("{k}", k),
        limit.unit,
        limit.min,
        limit.max,
        limit.unit
    );
    // A noise level from 0; a correlation time from the limit's millisecond.
    let rule = FieldRule::Between(limit);
    NumberField {
        key: &format!("{}.{k}", table.key()),
        symbol: &symbol,
        tooltip: Cow::Owned(tooltip),
        unit: limit.unit,
        speed: if table.is_correlation() { 10.0 } else { 1e-3 },
        rule,
        slot: Slot::Noise(table, axis),
    }
    .show(ui, scenario, errors)
}

/// The four groups of the random errors; a group with a nonzero noise opens and says "(on)".
pub(super) fn noise_groups(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
) -> bool {
    let mut changed = false;
    for (title, tables) in NOISE_GROUPS {
        let on = tables.iter().any(|&(t, _)| {
            !t.is_correlation() && Axis::ALL.iter().any(|&a| scenario.noise_value(t, a) != 0.0)
        });
        let header = if on {
            format!("{title}  (on)")
        } else {
            title.to_owned()
        };
        egui::CollapsingHeader::new(header)
            .id_salt(title)
            .default_open(on)
            .show(ui, |ui| {
                for &entry in tables {
                    for axis in Axis::ALL {
                        changed |= noise_row(ui, scenario, errors, entry, axis);
                    }
                }
            });
    }
    changed
}
