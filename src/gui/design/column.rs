//! One scheme of the design views ([`SchemeColumn`]): a preset, the user's custom scheme or a
//! file's, with the label and colour every view shows it in, the scenario it makes of the
//! user's, and what it runs, in words, for its tooltip.

use super::{is_current, scheme_color, scheme_label};
use crate::design::{DesignScheme, SchemeChoice};
use crate::scenario::{Scenario, SchemePreset, SchemeSpec};
use eframe::egui::Color32;

/// One scheme of the design views: a row of the comparison, a column of the matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct SchemeColumn {
    /// What the views call it: the preset's name, `custom (yours)`, or a file's name.
    pub label: String,
    /// How the engine's design functions see it: a preset, or `file` (the scenario's scheme as
    /// it is, `scheme` below put in first).
    pub choice: SchemeChoice,
    /// The whole scheme, for the user's custom one and a file's; `None` for a preset, which
    /// takes the current scenario's rate and dwell.
    pub scheme: Option<SchemeSpec>,
    /// Its colour, the same in every view.
    pub color: Color32,
}

impl SchemeColumn {
    /// A preset (or `file`, the scenario's own scheme) as the views label and colour it.
    pub fn preset(choice: SchemeChoice) -> Self {
        Self {
            label: scheme_label(choice).to_owned(),
            choice,
            scheme: None,
            color: scheme_color(choice),
        }
    }

    /// A whole scheme (the user's custom one, a file's) under `label`.
    pub fn scheme(label: impl Into<String>, scheme: SchemeSpec, color: Color32) -> Self {
        Self {
            label: label.into(),
            choice: SchemeChoice::File,
            scheme: Some(scheme),
            color,
        }
    }

    /// Whether the column runs `scenario` with its preset's default dwell: a rotate-stop preset
    /// under a scenario whose dwell is 0 s (a continuous or a reversing one's) would run with
    /// no stops, which is not the scheme its name says.
    pub fn dwell_defaulted(&self, scenario: &Scenario) -> bool {
        match (&self.scheme, self.choice) {
            (None, SchemeChoice::Preset(p)) => p.has_stops() && scenario.scheme.dwell_s == 0.0,
            _ => false,
        }
    }

    /// What the column runs under `scenario`, for its tooltip: the scheme, its rate and its
    /// dwell, and where the dwell is the preset's default rather than the scenario's.
    pub fn describe(&self, scenario: &Scenario) -> String {
        let spec = match &self.scheme {
            Some(spec) => spec.clone(),
            None => self.apply(scenario).scheme,
        };
        let what = match spec.preset {
            SchemePreset::Custom => format!("custom, {} steps", spec.steps.len()),
            SchemePreset::Static => "static: the IMU does not turn".to_owned(),
            p if p.has_stops() => format!(
                "{} at {} °/s, dwell {} s",
                p.name(),
                spec.rate_deg_s,
                spec.dwell_s
            ),
            p => format!("{} at {} °/s", p.name(), spec.rate_deg_s),
        };
        let mut text = format!("{}: {what}", self.label);
        if self.dwell_defaulted(scenario) {
            text.push_str(
                " (the preset's own default dwell: the scenario's is 0 s, and a rotate-stop \
                 scheme needs its stops)",
            );
        }
        text
    }

    /// Whether `scenario` runs this scheme (highlighted in the views).
    pub fn is_current(&self, scenario: &Scenario) -> bool {
        match &self.scheme {
            Some(spec) => &scenario.scheme == spec,
            None => is_current(self.choice, scenario),
        }
    }
}

impl DesignScheme for SchemeColumn {
    fn choice(&self) -> SchemeChoice {
        self.choice
    }

    /// The whole scheme put in, or the preset applied; a rotate-stop preset stops for its
    /// own default dwell where the scenario has none ([`SchemeColumn::dwell_defaulted`]).
    fn apply(&self, scenario: &Scenario) -> Scenario {
        match &self.scheme {
            Some(spec) => {
                let mut s = scenario.clone();
                s.scheme = spec.clone();
                s
            }
            None => {
                let mut s = self.choice.apply(scenario);
                if self.dwell_defaulted(scenario) {
                    s.scheme.dwell_s = s.scheme.preset.default_dwell_s();
                }
                s
            }
        }
    }
}

/// The label of the user's custom scheme's column.
pub const CUSTOM_LABEL: &str = "custom (yours)";
