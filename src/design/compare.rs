//! One IMU under several schemes: the runs, ranked by the run-length position error.

use super::{max_position_error_m, par_map, run, SchemeChoice};
use crate::engine::simulation::SimulationOutput;
use crate::engine::units::DEG_H_PER_RAD_S;
use crate::scenario::{FieldError, Scenario};
use nalgebra::Vector3;

/// One scheme's run.
#[derive(Clone, Debug, PartialEq)]
pub struct SchemeRun {
    /// The scheme.
    pub choice: SchemeChoice,
    /// The scenario it ran (the user's, with this scheme).
    pub scenario: Scenario,
    /// The engine's output.
    pub output: SimulationOutput,
    /// The largest position error over the run, m.
    pub max_position_error_m: f64,
}

impl SchemeRun {
    /// The mean per-period residual drift, `sum int eps^n dt / (periods T)`, deg/h (E, N, U):
    /// what the scheme leaves of the drift on average; `None` for a static IMU or a run shorter
    /// than one period.
    pub fn residual_drift_deg_h(&self) -> Option<Vector3<f64>> {
        let period_s = self.output.rotation_period_s?;
        let n = self.output.periods.len();
        (n > 0).then(|| {
            let sum: Vector3<f64> = self.output.periods.iter().sum();
            sum / (n as f64 * period_s) * DEG_H_PER_RAD_S
        })
    }
}

/// Runs `scenario` under each scheme and ranks the runs by the final position error, smallest
/// first. A scheme the scenario cannot take (e.g. `file` of a preset scenario is just the
/// scenario) is refused with the validator's message.
pub fn compare(
    scenario: &Scenario,
    choices: &[SchemeChoice],
) -> Result<Vec<SchemeRun>, FieldError> {
    let runs = par_map(choices, |&choice| -> Result<SchemeRun, FieldError> {
        let scenario = choice.apply(scenario);
        let output = run(&scenario)?;
        Ok(SchemeRun {
            choice,
            max_position_error_m: max_position_error_m(&output),
            scenario,
            output,
        })
    });
    let mut runs = runs.into_iter().collect::<Result<Vec<_>, _>>()?;
    rank(&mut runs);
    Ok(runs)
}

/// Sorts by the final position error, smallest first (ties keep their order).
pub fn rank(runs: &mut [SchemeRun]) {
    runs.sort_by(|a, b| {
        a.output
            .final_sample
            .position_error_m
            .total_cmp(&b.output.final_sample.position_error_m)
    });
}
