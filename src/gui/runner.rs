//! Where the engine runs: the one place that knows the platforms differ. Native runs in the
//! frame of the change until a run has taken longer than [`SLOW_RUN_MS`], then on a worker
//! thread (the UI shows its progress instead of freezing); the web, which has no threads here,
//! runs in the frame of the change as far as [`WEB_FRAME_BUDGET_MS`] allows and walks the rest
//! of a slow run in slices over the next frames ([`PendingRun`]), the page live meanwhile.

#[cfg(target_arch = "wasm32")]
use super::model::PendingRun;
use super::model::{Run, RunOptions};
use crate::scenario::Scenario;
use eframe::egui;
#[cfg(not(target_arch = "wasm32"))]
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::Arc;

/// A run slower than this (ms) sends the next runs to a worker thread (native).
pub const SLOW_RUN_MS: f64 = 30.0;

/// What a run gives: the engine's result, or why there is none.
pub(super) type RunResult = Result<Run, String>;

#[cfg(not(target_arch = "wasm32"))]
fn compute(scenario: &Scenario, options: RunOptions) -> RunResult {
    Run::compute_with(scenario, options).map_err(|e| e.to_string())
}

/// Runs the engine for the app, in the frame of the change or on a worker thread.
#[cfg(not(target_arch = "wasm32"))]
#[derive(Debug, Default)]
pub(super) struct Runner {
    /// How long the last run took, ms: it decides where the next one goes.
    last_run_ms: f64,
    /// Always in the frame of the change (tests want the result in the same frame).
    synchronous: bool,
    /// A run on a worker thread, with how long it took (ms).
    pending: Option<std::sync::mpsc::Receiver<(RunResult, f64)>>,
    /// Set to stop the worker's run: a newer change supersedes it, so that at most one
    /// worker computes (the one stopped ends after its current slice, about a millisecond later).
    stop_pending: Arc<AtomicBool>,
    /// Worker threads still running, for tests that check runs never pile up.
    workers: Arc<AtomicUsize>,
    /// How far the worker's run is (the bits of an `f64`, 0 to 1).
    fraction_done: Arc<AtomicU64>,
}

/// Counts a worker thread while it lives (dropped at its end, also if it unwinds).
#[cfg(not(target_arch = "wasm32"))]
struct Alive(Arc<AtomicUsize>);

#[cfg(not(target_arch = "wasm32"))]
impl Drop for Alive {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::Relaxed);
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Runner {
    /// A runner that runs in the frame of the change until a run is slow.
    pub(super) fn new() -> Self {
        Self::default()
    }

    /// Always run in the frame of the change, however long it takes.
    pub(super) fn set_synchronous(&mut self, synchronous: bool) {
        self.synchronous = synchronous;
    }

    /// Runs `scenario`: the result if it ran in this frame, `None` if it went to a worker
    /// thread (its result comes from [`Runner::poll`], and `ctx` is repainted then).
    pub(super) fn start(
        &mut self,
        ctx: &egui::Context,
        scenario: &Scenario,
        options: RunOptions,
    ) -> Option<RunResult> {
        // Whatever a worker is computing is stale now: stop it.
        self.stop_pending.store(true, Ordering::Relaxed);
        if self.last_run_ms > SLOW_RUN_MS && !self.synchronous {
            let (tx, rx) = std::sync::mpsc::channel();
            let scenario = scenario.clone();
            let ctx = ctx.clone();
            let stop = Arc::new(AtomicBool::new(false));
            self.stop_pending = Arc::clone(&stop);
            let fraction_done = Arc::new(AtomicU64::new(0.0f64.to_bits()));
            self.fraction_done = Arc::clone(&fraction_done);
            self.workers.fetch_add(1, Ordering::Relaxed);
            let alive = Alive(Arc::clone(&self.workers));
            std::thread::spawn(move || {
                let _alive = alive;
                let started = std::time::Instant::now();
                let run = Run::compute_unless_stopped(&scenario, options, &stop, &fraction_done);
                // A stopped run is dropped unsent: a newer one is on its way.
                let run = match run {
                    Ok(Some(run)) => Ok(run),
                    Ok(None) => return,
                    Err(e) => Err(e.to_string()),
                };
                let _ = tx.send((run, started.elapsed().as_secs_f64() * 1000.0));
                ctx.request_repaint();
            });
            // A newer change replaces the receiver: the older result is dropped unseen.
            self.pending = Some(rx);
            return None;
        }
        self.pending = None;
        let started = std::time::Instant::now();
        let run = compute(scenario, options);
        self.last_run_ms = started.elapsed().as_secs_f64() * 1000.0;
        Some(run)
    }

    /// The worker's result, once it has come.
    pub(super) fn poll(&mut self) -> Option<RunResult> {
        use std::sync::mpsc::TryRecvError;
        let rx = self.pending.as_ref()?;
        match rx.try_recv() {
            Ok((run, ms)) => {
                self.pending = None;
                // A run that became fast again goes back to the same-frame path.
                self.last_run_ms = ms;
                Some(run)
            }
            Err(TryRecvError::Empty) => None,
            Err(TryRecvError::Disconnected) => {
                self.pending = None;
                None
            }
        }
    }

    /// How far the worker's run is (0 to 1) while one computes.
    pub(super) fn progress(&self) -> Option<f64> {
        self.pending
            .as_ref()
            .map(|_| f64::from_bits(self.fraction_done.load(Ordering::Relaxed)))
    }

    /// Worker threads still running (the current one, and any stopped one finishing its
    /// slice).
    pub(super) fn workers_running(&self) -> usize {
        self.workers.load(Ordering::Relaxed)
    }
}

/// Wall time a frame of the web build may spend on the engine, ms: the page keeps about 30
/// frames a second while a slow run walks, well inside the browser's 50 ms for a task.
#[cfg(target_arch = "wasm32")]
pub const WEB_FRAME_BUDGET_MS: f64 = 25.0;

/// Wall time one slice of a walk aims at, ms: small enough that a frame ends close to its
/// budget, large enough that reading the clock costs nothing.
#[cfg(target_arch = "wasm32")]
const WEB_SLICE_MS: f64 = 4.0;

/// Runs the engine for the app in the frames of the web build: in the frame of the change as far
/// as [`WEB_FRAME_BUDGET_MS`] goes, then a slice each frame (a newer change drops the old run).
#[cfg(target_arch = "wasm32")]
pub(super) struct Runner {
    /// The run being walked, if one is not finished yet.
    pending: Option<PendingRun>,
    /// Work units ([`crate::engine::simulation::Propagation::advance`]) per ms, as last
    /// measured: slices are sized from it, so a slow machine (or code the browser has not
    /// optimised yet) still ends its frame near the budget.
    units_per_ms: f64,
}

#[cfg(target_arch = "wasm32")]
impl Runner {
    /// The web's runner.
    pub(super) fn new() -> Self {
        Self {
            pending: None,
            // A cautious first guess (a slice then takes well under WEB_SLICE_MS even in the
            // browser's baseline compiler); measured from the first slice on.
            units_per_ms: 64.0,
        }
    }

    /// Nothing to change: the web build has no worker to avoid.
    pub(super) fn set_synchronous(&mut self, synchronous: bool) {
        let _ = synchronous;
    }

    /// Starts `scenario`: the result if it is done within this frame's budget, else `None` (the
    /// rest comes from [`Runner::poll`] in the next frames, which `ctx` is asked to paint).
    pub(super) fn start(
        &mut self,
        ctx: &egui::Context,
        scenario: &Scenario,
        options: RunOptions,
    ) -> Option<RunResult> {
        match PendingRun::start_with(scenario, options) {
            Ok(run) => {
                self.pending = Some(run);
                let done = self.walk();
                if done.is_none() {
                    ctx.request_repaint();
                }
                done
            }
            Err(e) => {
                self.pending = None;
                Some(Err(e.to_string()))
            }
        }
    }

    /// Walks the pending run for this frame's budget: the run, once it is complete.
    pub(super) fn poll(&mut self) -> Option<RunResult> {
        self.walk()
    }

    fn walk(&mut self) -> Option<RunResult> {
        let run = self.pending.as_mut()?;
        let started_ms = super::clock::now_ms();
        loop {
            let work = (self.units_per_ms * WEB_SLICE_MS).clamp(16.0, 1e6) as usize;
            let slice_started_ms = super::clock::now_ms();
            let done = run.advance(work);
            let now_ms = super::clock::now_ms();
            // A slice that ran at the clock's resolution (1 ms on the web) says little: only
            // larger ones update the rate.
            let slice_ms = now_ms - slice_started_ms;
            if slice_ms >= 1.0 {
                self.units_per_ms = work as f64 / slice_ms;
            } else if !done {
                self.units_per_ms *= 2.0;
            }
            if done {
                return self.pending.take().map(|run| Ok(run.finish()));
            }
            if now_ms - started_ms + WEB_SLICE_MS > WEB_FRAME_BUDGET_MS {
                return None;
            }
        }
    }

    /// How far the pending run is (0 to 1) while one walks.
    pub(super) fn progress(&self) -> Option<f64> {
        self.pending.as_ref().map(PendingRun::fraction_done)
    }

    /// No worker threads on the web.
    pub(super) fn workers_running(&self) -> usize {
        0
    }
}
