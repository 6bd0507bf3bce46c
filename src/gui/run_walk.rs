//! A run walked in slices for the app's long runs (a worker thread natively, the frames on the
//! web): the linear model first, then the exact strapdown when asked, each stage handing on
//! what it has (the series so far, the complete linear run, the exact samples), so that the
//! plots draw what is known while the rest computes and a cancelled exact run keeps the linear
//! one.

use super::model::{PendingRun, Plotted, Run, RunOptions, APP_EXACT_RATE_HZ, NAV_SAMPLES};
use crate::engine::simulation::NavSample;
use crate::engine::strapdown::ExactRun;
use crate::scenario::{FieldError, Scenario};

/// What a walk hands on.
pub enum RunUpdate {
    /// The linear run's series so far.
    Partial(Box<Plotted>),
    /// The linear run, complete (the exact strapdown, when asked, walks on).
    Run(Box<Run>),
    /// The exact strapdown's samples so far.
    ExactPartial(Vec<NavSample>),
    /// The exact strapdown's samples, complete: the run is done.
    Exact(Vec<NavSample>),
}

/// Where a walk is.
enum Stage {
    Linear(Box<PendingRun>),
    Exact(Box<ExactRun>),
    Done,
}

/// A run in stages: [`RunWalk::advance`] walks it, [`RunWalk::snapshot`] says what it has.
pub struct RunWalk {
    stage: Stage,
    exact_asked: bool,
}

/// The share of a run with the exact strapdown that its linear stage takes in the progress:
/// the exact walk is the slow part (tens of Runge-Kutta steps for each piece of the linear
/// model's).
const LINEAR_SHARE_WITH_EXACT: f64 = 0.1;

impl RunWalk {
    /// The walk of `scenario` at its start; `Err` names the field the engine cannot take.
    pub fn start(scenario: &Scenario, options: RunOptions) -> Result<Self, FieldError> {
        let linear = RunOptions {
            exact: false,
            ..options
        };
        Ok(Self {
            stage: Stage::Linear(Box::new(PendingRun::start_with(scenario, linear)?)),
            exact_asked: options.exact,
        })
    }

    /// Walks on by about `work` units ([`PendingRun::advance`], then [`ExactRun::advance`]);
    /// the stage's result when one completes.
    pub fn advance(&mut self, work: usize) -> Option<RunUpdate> {
        let complete = match &mut self.stage {
            Stage::Linear(run) => run.advance(work),
            Stage::Exact(exact) => exact.advance(work),
            Stage::Done => return None,
        };
        if !complete {
            return None;
        }
        match std::mem::replace(&mut self.stage, Stage::Done) {
            Stage::Linear(pending) => {
                let run = pending.finish();
                if self.exact_asked {
                    let exact = ExactRun::new(&run.input, APP_EXACT_RATE_HZ, NAV_SAMPLES);
                    self.stage = Stage::Exact(Box::new(exact));
                }
                Some(RunUpdate::Run(Box::new(run)))
            }
            Stage::Exact(exact) => Some(RunUpdate::Exact(exact.finish())),
            Stage::Done => None,
        }
    }

    /// Whether every stage is walked.
    pub fn is_done(&self) -> bool {
        matches!(self.stage, Stage::Done)
    }

    /// How far the run is, 0 to 1 (with the exact strapdown, the linear model is its first
    /// [`LINEAR_SHARE_WITH_EXACT`]).
    pub fn fraction_done(&self) -> f64 {
        let share = if self.exact_asked {
            LINEAR_SHARE_WITH_EXACT
        } else {
            1.0
        };
        match &self.stage {
            Stage::Linear(run) => share * run.fraction_done(),
            Stage::Exact(exact) => share + (1.0 - share) * exact.fraction_done(),
            Stage::Done => 1.0,
        }
    }

    /// What the walk has so far: the linear series, or the exact samples once the linear run
    /// is complete.
    pub fn snapshot(&self) -> Option<RunUpdate> {
        match &self.stage {
            Stage::Linear(run) => Some(RunUpdate::Partial(Box::new(run.partial_plotted()))),
            Stage::Exact(exact) => Some(RunUpdate::ExactPartial(exact.samples_so_far().to_vec())),
            Stage::Done => None,
        }
    }
}

/// Wall time between two snapshots of a walk, ms: the plots grow a few times a second, and
/// building a snapshot (a few thousand points) costs nothing beside the walk.
pub const SNAPSHOT_INTERVAL_MS: f64 = 250.0;
