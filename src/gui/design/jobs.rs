//! The design views' computations as jobs the UI steps a few runs per frame.
//!
//! Every view of [`crate::design`] is a list of independent engine runs. A [`Job`] holds such a
//! list ([`RunList`]) and the results so far, and [`Job::step`] advances it by as many runs as fit
//! a time box (and a run cap): the frame that steps it stays short (the browser must never block
//! a frame for more than ~50 ms), progress shows between frames, and dropping the job cancels it
//! (nothing runs outside `step`). Natively each batch of a step is split across the cores with
//! [`crate::design::par_map`]; on the web the same batch runs in order.

use super::SchemeColumn;
use crate::design::budget::{assemble, Budget, TermSpec};
use crate::design::compare::{rank, SchemeRun};
use crate::design::monte_carlo::{run_draw, MonteCarlo};
use crate::design::sensitivity::{one_term_scenario, CellSpec, SensitivityMatrix, UnitSizes};
use crate::design::{max_position_error_m, par_map, run, SchemeChoice};
use crate::engine::navigation::NavErrorState;
use crate::engine::simulation::SimulationOutput;
use crate::scenario::{ErrorTerm, FieldError, Scenario};

use super::super::clock::now_ms;

/// How far one [`Job::step`] may go.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepLimit {
    /// At most this many runs per step.
    pub max_runs: usize,
    /// Stop starting batches once this much wall time (ms) has passed. A step always runs at
    /// least one run, so a job progresses however slow a run is.
    pub budget_ms: f64,
}

impl Default for StepLimit {
    /// ~30 ms a frame: the UI keeps ~30 frames a second, and the browser's 50 ms limit holds
    /// with room for one batch that runs over its estimate.
    fn default() -> Self {
        Self {
            max_runs: usize::MAX,
            budget_ms: 30.0,
        }
    }
}

/// A list of independent runs and how to assemble their results.
pub trait RunList: Sync {
    /// One run's result.
    type Output: Clone + Send;
    /// What the whole list computes.
    type Result;
    /// What the progress line calls the job ("sensitivity", ...).
    const LABEL: &'static str;
    /// Number of runs.
    fn len(&self) -> usize;
    /// Whether there is nothing to run.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Runs entry `index` (< [`RunList::len`]).
    fn run(&self, index: usize) -> Result<Self::Output, FieldError>;
    /// Assembles the results of every run, in list order.
    fn finish(&self, outputs: &[Self::Output]) -> Option<Self::Result>;
}

/// A [`RunList`] part way through.
pub struct Job<L: RunList> {
    list: L,
    outputs: Vec<L::Output>,
    error: Option<FieldError>,
    result: Option<L::Result>,
    /// Smoothed wall time per run within a batch, ms (parallel batches included).
    run_ms: Option<f64>,
    /// Runs in the last batch: the next is at most twice as many, so a batch sized from cheap
    /// runs (a static IMU's) cannot swallow a list of dear ones (dual-axis) in one go.
    last_batch: usize,
}

impl<L: RunList> Job<L> {
    /// A job that has run nothing yet.
    pub fn new(list: L) -> Self {
        Self {
            outputs: Vec::with_capacity(list.len()),
            list,
            error: None,
            result: None,
            run_ms: None,
            last_batch: 0,
        }
    }

    /// The list.
    pub fn list(&self) -> &L {
        &self.list
    }

    /// Runs done.
    pub fn done(&self) -> usize {
        self.outputs.len()
    }

    /// Runs in all.
    pub fn total(&self) -> usize {
        self.list.len()
    }

    /// Whether nothing is left to run (all done, or a run failed).
    pub fn is_finished(&self) -> bool {
        self.error.is_some() || self.outputs.len() >= self.list.len()
    }

    /// The error of a failed run, which stops the job.
    pub fn error(&self) -> Option<&FieldError> {
        self.error.as_ref()
    }

    /// The results so far, in list order.
    pub fn outputs(&self) -> &[L::Output] {
        &self.outputs
    }

    /// The assembled result, once every run is done.
    pub fn result(&self) -> Option<&L::Result> {
        self.result.as_ref()
    }

    /// "sensitivity: 120/162 runs".
    pub fn progress_text(&self) -> String {
        format!("{}: {}/{} runs", L::LABEL, self.done(), self.total())
    }

    /// Runs the next runs within `limit`; returns how many ran.
    pub fn step(&mut self, limit: StepLimit) -> usize {
        let started = now_ms();
        let mut ran = 0;
        while !self.is_finished() && ran < limit.max_runs {
            let remaining_ms = limit.budget_ms - (now_ms() - started);
            if ran > 0 && remaining_ms <= 0.0 {
                break;
            }
            // The first batch is one run, to learn how long a run takes; then as many as the
            // rest of the box holds at that pace.
            let fit = match self.run_ms {
                Some(ms) if ms > 0.0 => (remaining_ms.max(0.0) / ms).floor() as usize,
                Some(_) => usize::MAX,
                None => 1,
            };
            // On the web a batch's runs go one after another anyway: a batch of one, the clock
            // read after each run, keeps the frame in its box however the runs' costs vary.
            #[cfg(target_arch = "wasm32")]
            let fit = fit.min(1);
            let left = self.list.len() - self.outputs.len();
            let batch = fit
                .max(1)
                .min(2 * self.last_batch.max(1))
                .min(left)
                .min(limit.max_runs - ran);
            self.last_batch = batch;
            let first = self.outputs.len();
            let indices: Vec<usize> = (first..first + batch).collect();
            let batch_started = now_ms();
            let list = &self.list;
            let results = par_map(&indices, |&i| list.run(i));
            let per_run = (now_ms() - batch_started) / batch as f64;
            self.run_ms = Some(match self.run_ms {
                Some(old) => 0.5 * (old + per_run),
                None => per_run,
            });
            for r in results {
                match r {
                    Ok(out) => self.outputs.push(out),
                    Err(e) => {
                        self.error = Some(e);
                        return ran;
                    }
                }
                ran += 1;
            }
        }
        if self.result.is_none() && self.error.is_none() && self.outputs.len() == self.list.len() {
            self.result = self.list.finish(&self.outputs);
        }
        ran
    }

    /// Steps until the job is finished (tests and the command line's equivalent).
    pub fn run_to_end(&mut self, limit: StepLimit) {
        while !self.is_finished() {
            if self.step(limit) == 0 {
                break;
            }
        }
        // A list of zero runs finishes without a step that ran anything.
        self.step(limit);
    }
}

/// The compare view's runs: one IMU under each scheme.
pub struct CompareList {
    /// The schemes, in run order (labels and colours for the view).
    pub columns: Vec<SchemeColumn>,
    /// The schemes as the engine's design functions see them, in run order.
    pub choices: Vec<SchemeChoice>,
    /// The user's scenario under each scheme.
    pub scenarios: Vec<Scenario>,
}

impl CompareList {
    /// `scenario` under each of `choices` (as [`crate::design::compare::compare`] runs it).
    pub fn new(scenario: &Scenario, choices: &[SchemeChoice]) -> Self {
        let columns: Vec<SchemeColumn> = choices.iter().map(|&c| SchemeColumn::preset(c)).collect();
        Self::from_columns(scenario, &columns)
    }

    /// `scenario` under each of `columns` (presets, the custom scheme, files' schemes).
    pub fn from_columns(scenario: &Scenario, columns: &[SchemeColumn]) -> Self {
        Self {
            columns: columns.to_vec(),
            choices: columns.iter().map(|c| c.choice).collect(),
            scenarios: columns.iter().map(|c| c.apply(scenario)).collect(),
        }
    }
}

impl RunList for CompareList {
    type Output = SchemeRun;
    type Result = Vec<SchemeRun>;
    const LABEL: &'static str = "compare";

    fn len(&self) -> usize {
        self.choices.len()
    }

    fn run(&self, index: usize) -> Result<SchemeRun, FieldError> {
        let (Some(&choice), Some(scenario)) = (self.choices.get(index), self.scenarios.get(index))
        else {
            return Err(out_of_range(index));
        };
        let output = run(scenario)?;
        Ok(SchemeRun {
            choice,
            max_position_error_m: max_position_error_m(&output),
            scenario: scenario.clone(),
            output,
        })
    }

    /// Ranked by the run-length position error, smallest first.
    fn finish(&self, outputs: &[SchemeRun]) -> Option<Vec<SchemeRun>> {
        let mut runs = outputs.to_vec();
        rank(&mut runs);
        Some(runs)
    }
}

/// The sensitivity matrix's runs: one per term and scheme.
pub struct SensitivityList {
    /// The columns (labels and colours for the view).
    pub columns: Vec<SchemeColumn>,
    /// The columns as the engine's design functions see them.
    pub choices: Vec<SchemeChoice>,
    /// The terms' sizes.
    pub sizes: UnitSizes,
    /// The cells, row by row.
    pub specs: Vec<CellSpec>,
}

impl SensitivityList {
    /// The cells of [`crate::design::sensitivity::cell_specs`].
    pub fn new(scenario: &Scenario, choices: &[SchemeChoice], sizes: &UnitSizes) -> Self {
        let columns: Vec<SchemeColumn> = choices.iter().map(|&c| SchemeColumn::preset(c)).collect();
        Self::from_columns(scenario, &columns, sizes)
    }

    /// The cells of every term under each of `columns`, row by row: for presets the same cells
    /// as [`crate::design::sensitivity::cell_specs`], for a whole scheme its one-term IMU under
    /// that scheme.
    pub fn from_columns(scenario: &Scenario, columns: &[SchemeColumn], sizes: &UnitSizes) -> Self {
        let mut specs = Vec::with_capacity(ErrorTerm::all().len() * columns.len());
        for term in ErrorTerm::all() {
            let one = one_term_scenario(scenario, term, sizes.get(term.table));
            for column in columns {
                specs.push(CellSpec {
                    term,
                    choice: column.choice,
                    scenario: column.apply(&one),
                });
            }
        }
        Self {
            columns: columns.to_vec(),
            choices: columns.iter().map(|c| c.choice).collect(),
            sizes: *sizes,
            specs,
        }
    }
}

impl RunList for SensitivityList {
    type Output = crate::design::sensitivity::Cell;
    type Result = SensitivityMatrix;
    const LABEL: &'static str = "sensitivity";

    fn len(&self) -> usize {
        self.specs.len()
    }

    fn run(&self, index: usize) -> Result<Self::Output, FieldError> {
        self.specs
            .get(index)
            .ok_or_else(|| out_of_range(index))?
            .run()
    }

    fn finish(&self, outputs: &[Self::Output]) -> Option<SensitivityMatrix> {
        SensitivityMatrix::from_cells(&self.choices, &self.sizes, outputs.to_vec())
    }
}

/// The budget's runs: the nominal run first, then one per term with a sigma.
pub struct BudgetList {
    /// The scenario (every term at its value).
    pub scenario: Scenario,
    /// The terms' one-sigma scenarios.
    pub specs: Vec<TermSpec>,
}

impl BudgetList {
    /// The runs of [`crate::design::budget::budget`].
    pub fn new(scenario: &Scenario) -> Self {
        Self {
            scenario: scenario.clone(),
            specs: crate::design::budget::term_specs(scenario),
        }
    }
}

impl RunList for BudgetList {
    type Output = SimulationOutput;
    type Result = Budget;
    const LABEL: &'static str = "budget";

    fn len(&self) -> usize {
        1 + self.specs.len()
    }

    fn run(&self, index: usize) -> Result<SimulationOutput, FieldError> {
        if index == 0 {
            return run(&self.scenario);
        }
        run(&self
            .specs
            .get(index - 1)
            .ok_or_else(|| out_of_range(index))?
            .scenario)
    }

    fn finish(&self, outputs: &[SimulationOutput]) -> Option<Budget> {
        let (nominal, terms) = outputs.split_first()?;
        let earth = self.scenario.to_input().ok()?.earth();
        Some(assemble(
            nominal.clone(),
            self.specs.clone(),
            terms.to_vec(),
            &earth,
        ))
    }
}

/// The Monte Carlo check's draws.
pub struct MonteCarloList {
    /// The scenario the draws scatter around.
    pub scenario: Scenario,
    /// The seed of [`crate::design::monte_carlo::draw`].
    pub seed: u64,
    /// Number of draws.
    pub draws: usize,
}

impl RunList for MonteCarloList {
    type Output = (NavErrorState, f64);
    type Result = MonteCarlo;
    const LABEL: &'static str = "Monte Carlo";

    fn len(&self) -> usize {
        self.draws
    }

    fn run(&self, index: usize) -> Result<Self::Output, FieldError> {
        run_draw(&self.scenario, self.seed, index)
    }

    fn finish(&self, outputs: &[Self::Output]) -> Option<MonteCarlo> {
        let (finals, position_errors_m) = outputs.iter().copied().unzip();
        Some(MonteCarlo {
            finals,
            position_errors_m,
        })
    }
}

fn out_of_range(index: usize) -> FieldError {
    FieldError {
        key: "design".into(),
        message: format!("run {index} is past the end of the job"),
    }
}
