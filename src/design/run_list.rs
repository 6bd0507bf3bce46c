//! A design view as a list of independent engine runs, and the whole list run at once.
//!
//! The command line runs a list with [`run_all`], across the cores; the apps step the same list
//! a time box per frame ([`super::job::Job`]). Both assemble the runs' results with
//! [`RunList::finish`], so a view is computed one way, however it is split.

use super::par_map;
use crate::scenario::FieldError;

/// A list of independent runs and how to assemble their results.
pub trait RunList: Sync {
    /// One run's result.
    type Output: Clone + Send;
    /// What the whole list computes.
    type Result;
    /// What a progress line calls the list ("sensitivity", ...).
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
    fn finish(&self, outputs: &[Self::Output]) -> Result<Self::Result, FieldError>;
}

/// Every run of `list` (across the cores natively, in order on the web), assembled.
pub fn run_all<L: RunList>(list: &L) -> Result<L::Result, FieldError> {
    let indices: Vec<usize> = (0..list.len()).collect();
    let outputs = par_map(&indices, |&i| list.run(i))
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    list.finish(&outputs)
}

/// The error of a run asked for past the end of its list.
pub fn out_of_range(index: usize) -> FieldError {
    FieldError {
        key: "design".into(),
        message: format!("run {index} is past the end of the job"),
    }
}
