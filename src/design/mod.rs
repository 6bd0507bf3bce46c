//! The designer's questions, answered from many engine runs: which scheme for this IMU
//! ([`compare`]), which error survives which scheme ([`sensitivity`]), and how sure the final
//! error is under calibration uncertainty ([`budget`], checked by [`monte_carlo`]).
//!
//! Every view is a list of independent runs of the engine on scenarios derived from the user's
//! one ([`run_list::RunList`]). That is what lets the apps compute them a few runs per frame
//! ([`job::Job`], with progress, cancelled when the scenario changes) and the command line across
//! cores ([`run_list::run_all`]), from the same lists. Everything rests
//! on linearity (`docs/model.md`): the response to a sum of error terms is the sum of the
//! responses, so one run per term gives the whole budget.

pub mod budget;
pub mod compare;
pub mod job;
pub mod monte_carlo;
pub mod optimise;
pub mod run_list;
pub mod sensitivity;

use crate::engine::simulation::{simulate, SimulationOutput};
use crate::scenario::{FieldError, Scenario, SchemePreset};

/// Navigation samples of each design run: enough for the max over the run and for plots.
pub const DESIGN_SAMPLES: usize = 600;

/// A scheme a design view runs the IMU under.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SchemeChoice {
    /// A preset, with the scenario's rate and dwell where the preset reads them.
    Preset(SchemePreset),
    /// The scenario's own scheme as it is (its custom steps, if any).
    File,
}

impl SchemeChoice {
    /// The name the command line and the tables use (`"reversing"`, ..., `"file"`).
    pub fn name(self) -> &'static str {
        match self {
            SchemeChoice::Preset(p) => p.name(),
            SchemeChoice::File => "file",
        }
    }

    /// Reads a name of [`SchemeChoice::name`].
    pub fn from_name(name: &str) -> Option<Self> {
        if name == "file" {
            return Some(SchemeChoice::File);
        }
        SchemePreset::ALL
            .into_iter()
            .find(|p| *p != SchemePreset::Custom && p.name() == name)
            .map(SchemeChoice::Preset)
    }

    /// Every preset (not `custom`), plus the file's own scheme when it is custom: the default
    /// set of a comparison.
    pub fn defaults_for(scenario: &Scenario) -> Vec<SchemeChoice> {
        let mut v: Vec<SchemeChoice> = SchemePreset::ALL
            .into_iter()
            .filter(|p| *p != SchemePreset::Custom)
            .map(SchemeChoice::Preset)
            .collect();
        if scenario.scheme.preset == SchemePreset::Custom {
            v.push(SchemeChoice::File);
        }
        v
    }

    /// The scenario under this scheme. A preset that turns takes the scenario's rate, or the
    /// default 6 deg/s when the scenario's (a `static` one's) rate is zero or too slow.
    pub fn apply(self, scenario: &Scenario) -> Scenario {
        let mut s = scenario.clone();
        if let SchemeChoice::Preset(p) = self {
            s.scheme.preset = p;
            s.scheme.steps.clear();
            if p.has_rate() && s.scheme.rate_deg_s.abs() < crate::scenario::MIN_RATE_DEG_S {
                s.scheme.rate_deg_s = crate::scenario::SchemeSpec::default().rate_deg_s;
            }
        }
        s
    }
}

/// What the runs of a design view need of one of its schemes (a row of the comparison, a column
/// of the matrix): how the results name it, and the scenario it makes of the user's. A
/// [`SchemeChoice`] is one; the apps' columns, which carry a label and a colour too, are others.
pub trait DesignScheme: Sync {
    /// How the engine's design functions and the outputs name the scheme.
    fn choice(&self) -> SchemeChoice;
    /// `scenario`'s IMU under this scheme.
    fn apply(&self, scenario: &Scenario) -> Scenario;
}

impl DesignScheme for SchemeChoice {
    fn choice(&self) -> SchemeChoice {
        *self
    }

    fn apply(&self, scenario: &Scenario) -> Scenario {
        SchemeChoice::apply(*self, scenario)
    }
}

/// Runs a scenario with the design views' resolution.
pub fn run(scenario: &Scenario) -> Result<SimulationOutput, FieldError> {
    Ok(simulate(&scenario.to_input()?, DESIGN_SAMPLES))
}

/// The largest position error over the samples of a run, m.
pub fn max_position_error_m(output: &SimulationOutput) -> f64 {
    output
        .samples
        .iter()
        .map(|s| s.position_error_m)
        .fold(output.final_sample.position_error_m, f64::max)
}

/// `f` over `items`, across the cores natively (rayon), in order on the web.
pub fn par_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync + Send) -> Vec<R> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        use rayon::prelude::*;
        items.par_iter().map(f).collect()
    }
    #[cfg(target_arch = "wasm32")]
    {
        items.iter().map(f).collect()
    }
}
