//! Where the engine runs: the one place that knows the platforms differ. Native runs in the
//! frame of the change until a run has taken longer than [`SLOW_RUN_MS`], then on a worker
//! thread (the UI shows that it is computing instead of freezing); the web, which has no
//! threads here, always runs in the frame of the change.

use super::model::Run;
use crate::scenario::Scenario;
use eframe::egui;
#[cfg(not(target_arch = "wasm32"))]
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::Arc;

/// A run slower than this (ms) sends the next runs to a worker thread (native).
pub const SLOW_RUN_MS: f64 = 30.0;

/// What a run gives: the engine's result, or why there is none.
pub(super) type RunResult = Result<Run, String>;

fn compute(scenario: &Scenario, cycle_ends: bool) -> RunResult {
    Run::compute(scenario, cycle_ends).map_err(|e| e.to_string())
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
    /// worker computes (the one stopped ends at its next cycle, milliseconds later).
    stop_pending: Arc<AtomicBool>,
    /// Worker threads still running, for tests that check runs never pile up.
    workers: Arc<AtomicUsize>,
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
        cycle_ends: bool,
    ) -> Option<RunResult> {
        // Whatever a worker is computing is stale now: stop it.
        self.stop_pending.store(true, Ordering::Relaxed);
        if self.last_run_ms > SLOW_RUN_MS && !self.synchronous {
            let (tx, rx) = std::sync::mpsc::channel();
            let scenario = scenario.clone();
            let ctx = ctx.clone();
            let stop = Arc::new(AtomicBool::new(false));
            self.stop_pending = Arc::clone(&stop);
            self.workers.fetch_add(1, Ordering::Relaxed);
            let alive = Alive(Arc::clone(&self.workers));
            std::thread::spawn(move || {
                let _alive = alive;
                let started = std::time::Instant::now();
                let run = Run::compute_unless_stopped(&scenario, cycle_ends, &stop);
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
        let run = compute(scenario, cycle_ends);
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

    /// Whether a worker thread is still computing.
    pub(super) fn is_computing(&self) -> bool {
        self.pending.is_some()
    }

    /// Worker threads still running (the current one, and any stopped one finishing its
    /// cycle).
    pub(super) fn workers_running(&self) -> usize {
        self.workers.load(Ordering::Relaxed)
    }
}

/// Runs the engine for the app, always in the frame of the change (the web build).
#[cfg(target_arch = "wasm32")]
#[derive(Debug)]
pub(super) struct Runner;

#[cfg(target_arch = "wasm32")]
impl Runner {
    /// The web's runner.
    pub(super) fn new() -> Self {
        Self
    }

    /// Nothing to change: the web build always runs in the frame of the change.
    pub(super) fn set_synchronous(&mut self, synchronous: bool) {
        let _ = synchronous;
    }

    /// Runs `scenario` now; always the result.
    pub(super) fn start(
        &mut self,
        ctx: &egui::Context,
        scenario: &Scenario,
        cycle_ends: bool,
    ) -> Option<RunResult> {
        let _ = ctx;
        Some(compute(scenario, cycle_ends))
    }

    /// Nothing ever waits.
    pub(super) fn poll(&mut self) -> Option<RunResult> {
        None
    }

    /// Never computing between frames.
    pub(super) fn is_computing(&self) -> bool {
        false
    }

    /// No worker threads on the web.
    pub(super) fn workers_running(&self) -> usize {
        0
    }
}
