//! A [`RunList`] computed a few runs at a time, for the apps.
//!
//! A [`Job`] holds a list and the results so far, and [`Job::step`] advances it by as many runs
//! as fit a time box (and a run cap): the frame that steps it stays short (the browser must
//! never block a frame for more than ~50 ms), progress shows between frames, and dropping the
//! job cancels it (nothing runs outside `step`). Natively each batch of a step is split across
//! the cores with [`super::par_map`]; on the web the same batch runs in order. The clock is the
//! caller's (the apps read the wall clock their way on each platform), so nothing here depends
//! on a display or a platform's timer.

use super::par_map;
use super::run_list::RunList;
use crate::scenario::FieldError;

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

    /// The error of a failed run (or of assembling the results), which stops the job.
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

    /// Runs the next runs within `limit`, its time box read on `now_ms` (wall-clock
    /// milliseconds from any origin); returns how many ran.
    pub fn step(&mut self, limit: StepLimit, now_ms: impl Fn() -> f64) -> usize {
        let started = now_ms();
        let mut ran = 0;
        while !self.is_finished() && ran < limit.max_runs {
            let remaining_ms = limit.budget_ms - (now_ms() - started);
            if ran > 0 && remaining_ms <= 0.0 {
                break;
            }
            let batch = self.next_batch(remaining_ms, limit.max_runs - ran);
            let batch_started = now_ms();
            ran += self.run_batch(batch);
            if self.error.is_some() {
                return ran;
            }
            let per_run = (now_ms() - batch_started) / batch as f64;
            self.run_ms = Some(match self.run_ms {
                Some(old) => 0.5 * (old + per_run),
                None => per_run,
            });
        }
        if self.result.is_none() && self.error.is_none() && self.outputs.len() == self.list.len() {
            match self.list.finish(&self.outputs) {
                Ok(result) => self.result = Some(result),
                Err(e) => self.error = Some(e),
            }
        }
        ran
    }

    /// How many runs the next batch takes: as many as `remaining_ms` holds at the pace so far,
    /// at most `cap` and twice the last batch, at least one.
    fn next_batch(&mut self, remaining_ms: f64, cap: usize) -> usize {
        // The first batch is one run, to learn how long a run takes; then as many as the rest
        // of the box holds at that pace.
        let fit = match self.run_ms {
            Some(ms) if ms > 0.0 => (remaining_ms.max(0.0) / ms).floor() as usize,
            Some(_) => usize::MAX,
            None => 1,
        };
        // On the web a batch's runs go one after another anyway: a batch of one, the clock read
        // after each run, keeps the frame in its box however the runs' costs vary.
        #[cfg(target_arch = "wasm32")]
        let fit = fit.min(1);
        let left = self.list.len() - self.outputs.len();
        let batch = fit
            .max(1)
            .min(2 * self.last_batch.max(1))
            .min(left)
            .min(cap);
        self.last_batch = batch;
        batch
    }

    /// Runs the next `batch` runs; returns how many are kept: a failed run's error stops the
    /// job, and the runs after it in the batch are dropped.
    fn run_batch(&mut self, batch: usize) -> usize {
        let first = self.outputs.len();
        let indices: Vec<usize> = (first..first + batch).collect();
        let list = &self.list;
        for r in par_map(&indices, |&i| list.run(i)) {
            match r {
                Ok(out) => self.outputs.push(out),
                Err(e) => {
                    self.error = Some(e);
                    break;
                }
            }
        }
        self.outputs.len() - first
    }
}
