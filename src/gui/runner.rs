//! Where the engine runs: the one place that knows the platforms differ. Native runs in the
//! frame of the change until a run has taken longer than [`SLOW_RUN_MS`], then on a worker
//! thread (the UI shows its progress instead of freezing); the web, which has no threads here,
//! runs in the frame of the change as far as [`WEB_FRAME_BUDGET_MS`] allows and walks the rest
//! of a slow run in slices over the next frames ([`RunWalk`]), the page live meanwhile. Either
//! way a slow run hands on what it has as it goes (the series so far, the linear run before its
//! exact strapdown), and can be cancelled.

#[cfg(not(target_arch = "wasm32"))]
use super::model::PendingRun;
use super::model::{Run, RunOptions};
use super::progress::RunProgress;
use super::run_walk::{RunUpdate, RunWalk, SNAPSHOT_INTERVAL_MS};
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

/// What a worker thread sends: what its walk hands on, then how long the whole run took (ms).
#[cfg(not(target_arch = "wasm32"))]
enum WorkerMessage {
    Update(RunUpdate),
    Finished { ms: f64 },
}

/// Runs the engine for the app, in the frame of the change or on a worker thread.
#[cfg(not(target_arch = "wasm32"))]
#[derive(Default)]
pub(super) struct Runner {
    /// How long the last run took, ms: it decides where the next one goes.
    last_run_ms: f64,
    /// Always in the frame of the change (tests want the result in the same frame).
    synchronous: bool,
    /// Always on a worker thread (tests of what a computing run shows).
    background: bool,
    /// A run on a worker thread: what it hands on.
    pending: Option<std::sync::mpsc::Receiver<WorkerMessage>>,
    /// Set to stop the worker's run: a newer change supersedes it, or the user cancelled it,
    /// so that at most one worker computes (the one stopped ends after its current slice,
    /// about a millisecond later).
    stop_pending: Arc<AtomicBool>,
    /// Worker threads still running, for tests that check runs never pile up.
    workers: Arc<AtomicUsize>,
    /// How far the worker's run is (the bits of an `f64`, 0 to 1).
    fraction_done: Arc<AtomicU64>,
    /// When the worker's run started, ms ([`super::clock::now_ms`]).
    started_ms: f64,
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

/// A closed app leaves no run computing behind it.
#[cfg(not(target_arch = "wasm32"))]
impl Drop for Runner {
    fn drop(&mut self) {
        self.stop_pending.store(true, Ordering::Relaxed);
    }
}

/// What a worker thread needs besides its walk: where to send, what stops it, where its
/// progress goes, the context to repaint.
#[cfg(not(target_arch = "wasm32"))]
struct Worker {
    tx: std::sync::mpsc::Sender<WorkerMessage>,
    ctx: egui::Context,
    stop: Arc<AtomicBool>,
    fraction_done: Arc<AtomicU64>,
}

#[cfg(not(target_arch = "wasm32"))]
impl Worker {
    /// Walks `walk` to its end (or until stopped), handing on each stage's result as it
    /// completes and a snapshot of what is known every [`SNAPSHOT_INTERVAL_MS`].
    fn walk(self, mut walk: RunWalk) {
        let started = std::time::Instant::now();
        let elapsed_ms = || started.elapsed().as_secs_f64() * 1000.0;
        let mut next_snapshot_ms = SNAPSHOT_INTERVAL_MS;
        while !walk.is_done() {
            // A stopped run is dropped unsent: a newer one is on its way, or none is wanted.
            if self.stop.load(Ordering::Relaxed) {
                return;
            }
            let mut update = walk.advance(PendingRun::SLICE_WORK);
            self.fraction_done
                .store(walk.fraction_done().to_bits(), Ordering::Relaxed);
            if update.is_none() && !walk.is_done() && elapsed_ms() >= next_snapshot_ms {
                next_snapshot_ms = elapsed_ms() + SNAPSHOT_INTERVAL_MS;
                update = walk.snapshot();
            }
            if let Some(update) = update {
                if self.tx.send(WorkerMessage::Update(update)).is_err() {
                    return;
                }
                self.ctx.request_repaint();
            }
        }
        let _ = self.tx.send(WorkerMessage::Finished { ms: elapsed_ms() });
        self.ctx.request_repaint();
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

    /// Always run on a worker thread, however quick the last run was.
    pub(super) fn set_background(&mut self, background: bool) {
        self.background = background;
    }

    /// Runs `scenario`: the result if it ran in this frame, `None` if it went to a worker
    /// thread (what it hands on comes from [`Runner::poll`], and `ctx` is repainted then).
    pub(super) fn start(
        &mut self,
        ctx: &egui::Context,
        scenario: &Scenario,
        options: RunOptions,
    ) -> Option<RunResult> {
        // Whatever a worker is computing is stale now: stop it.
        self.cancel();
        let slow = self.last_run_ms > SLOW_RUN_MS || self.background;
        if !slow || self.synchronous {
            let started = std::time::Instant::now();
            let run = compute(scenario, options);
            self.last_run_ms = started.elapsed().as_secs_f64() * 1000.0;
            return Some(run);
        }
        // Started here: a scenario the engine refuses says so at once.
        let walk = match RunWalk::start(scenario, options) {
            Ok(walk) => walk,
            Err(e) => return Some(Err(e.to_string())),
        };
        let (tx, rx) = std::sync::mpsc::channel();
        let stop = Arc::new(AtomicBool::new(false));
        self.stop_pending = Arc::clone(&stop);
        let fraction_done = Arc::new(AtomicU64::new(0.0f64.to_bits()));
        self.fraction_done = Arc::clone(&fraction_done);
        self.started_ms = super::clock::now_ms();
        self.workers.fetch_add(1, Ordering::Relaxed);
        let alive = Alive(Arc::clone(&self.workers));
        let worker = Worker {
            tx,
            ctx: ctx.clone(),
            stop,
            fraction_done,
        };
        std::thread::spawn(move || {
            let _alive = alive;
            worker.walk(walk);
        });
        // A newer change replaces the receiver: the older updates are dropped unseen.
        self.pending = Some(rx);
        None
    }

    /// What a run sent to a worker handed on in the frame it started: nothing (the worker's
    /// updates come through [`Runner::poll`]).
    pub(super) fn take_started(&mut self) -> Vec<RunUpdate> {
        Vec::new()
    }

    /// What the worker handed on since the last call, in order.
    pub(super) fn poll(&mut self) -> Vec<RunUpdate> {
        use std::sync::mpsc::TryRecvError;
        let mut updates = Vec::new();
        let Some(rx) = self.pending.as_ref() else {
            return updates;
        };
        let finished = loop {
            match rx.try_recv() {
                Ok(WorkerMessage::Update(update)) => updates.push(update),
                Ok(WorkerMessage::Finished { ms }) => {
                    // A run that became fast again goes back to the same-frame path.
                    self.last_run_ms = ms;
                    break true;
                }
                Err(TryRecvError::Empty) => break false,
                Err(TryRecvError::Disconnected) => break true,
            }
        };
        if finished {
            self.pending = None;
        }
        updates
    }

    /// Stops the worker's run, if one computes (its updates are dropped unseen).
    pub(super) fn cancel(&mut self) {
        self.stop_pending.store(true, Ordering::Relaxed);
        self.pending = None;
    }

    /// How far the worker's run is while one computes.
    pub(super) fn progress(&self) -> Option<RunProgress> {
        self.pending.as_ref().map(|_| RunProgress {
            fraction: f64::from_bits(self.fraction_done.load(Ordering::Relaxed)),
            elapsed_s: (super::clock::now_ms() - self.started_ms) / 1000.0,
        })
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
    pending: Option<RunWalk>,
    /// What the walk handed on in the frame of the change, for [`Runner::take_started`].
    ready: Vec<RunUpdate>,
    /// Work units ([`crate::engine::simulation::Propagation::advance`]) per ms, as last
    /// measured: slices are sized from it, so a slow machine (or code the browser has not
    /// optimised yet) still ends its frame near the budget.
    units_per_ms: f64,
    /// When the pending run started, ms.
    started_ms: f64,
    /// When the next snapshot of the pending run is due, ms.
    next_snapshot_ms: f64,
}

#[cfg(target_arch = "wasm32")]
impl Runner {
    /// The web's runner.
    pub(super) fn new() -> Self {
        Self {
            pending: None,
            ready: Vec::new(),
            // A cautious first guess (a slice then takes well under WEB_SLICE_MS even in the
            // browser's baseline compiler); measured from the first slice on.
            units_per_ms: 64.0,
            started_ms: 0.0,
            next_snapshot_ms: 0.0,
        }
    }

    /// Nothing to change: the web build has no worker to avoid.
    pub(super) fn set_synchronous(&mut self, synchronous: bool) {
        let _ = synchronous;
    }

    /// Nothing to change: a slow run always walks over the frames on the web.
    pub(super) fn set_background(&mut self, background: bool) {
        let _ = background;
    }

    /// Starts `scenario`: the result if it is done within this frame's budget, else `None` (the
    /// rest comes from [`Runner::poll`] in the next frames, which `ctx` is asked to paint).
    pub(super) fn start(
        &mut self,
        ctx: &egui::Context,
        scenario: &Scenario,
        options: RunOptions,
    ) -> Option<RunResult> {
        self.cancel();
        match RunWalk::start(scenario, options) {
            Ok(walk) => {
                self.pending = Some(walk);
                self.started_ms = super::clock::now_ms();
                self.next_snapshot_ms = self.started_ms + SNAPSHOT_INTERVAL_MS;
                let updates = self.walk();
                if self.pending.is_some() {
                    self.ready = updates;
                    ctx.request_repaint();
                    return None;
                }
                complete_run(updates).map(Ok)
            }
            Err(e) => Some(Err(e.to_string())),
        }
    }

    /// What the run handed on in the frame it started (its first slices), once.
    pub(super) fn take_started(&mut self) -> Vec<RunUpdate> {
        std::mem::take(&mut self.ready)
    }

    /// Walks the pending run for this frame's budget: what it handed on, in order.
    pub(super) fn poll(&mut self) -> Vec<RunUpdate> {
        let mut updates = std::mem::take(&mut self.ready);
        updates.extend(self.walk());
        updates
    }

    fn walk(&mut self) -> Vec<RunUpdate> {
        let mut updates = Vec::new();
        let Some(run) = self.pending.as_mut() else {
            return updates;
        };
        let started_ms = super::clock::now_ms();
        loop {
            let work = (self.units_per_ms * WEB_SLICE_MS).clamp(16.0, 1e6) as usize;
            let slice_started_ms = super::clock::now_ms();
            updates.extend(run.advance(work));
            let done = run.is_done();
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
                self.pending = None;
                return updates;
            }
            if now_ms - started_ms + WEB_SLICE_MS > WEB_FRAME_BUDGET_MS {
                break;
            }
        }
        let now_ms = super::clock::now_ms();
        if now_ms >= self.next_snapshot_ms {
            self.next_snapshot_ms = now_ms + SNAPSHOT_INTERVAL_MS;
            updates.extend(run.snapshot());
        }
        updates
    }

    /// Drops the pending run, if one walks.
    pub(super) fn cancel(&mut self) {
        self.pending = None;
        self.ready.clear();
    }

    /// How far the pending run is while one walks.
    pub(super) fn progress(&self) -> Option<RunProgress> {
        self.pending.as_ref().map(|walk| RunProgress {
            fraction: walk.fraction_done(),
            elapsed_s: (super::clock::now_ms() - self.started_ms) / 1000.0,
        })
    }

    /// No worker threads on the web.
    pub(super) fn workers_running(&self) -> usize {
        0
    }
}

/// The run a walk done within one frame handed on: the linear run, with its exact strapdown
/// when that came too.
#[cfg(target_arch = "wasm32")]
fn complete_run(updates: Vec<RunUpdate>) -> Option<Run> {
    let mut run = None;
    let mut exact = None;
    for update in updates {
        match update {
            RunUpdate::Run(r) => run = Some(*r),
            RunUpdate::Exact(samples) => exact = Some(samples),
            RunUpdate::Partial(_) | RunUpdate::ExactPartial(_) => {}
        }
    }
    run.map(|mut run| {
        if exact.is_some() {
            run.exact = exact;
        }
        run
    })
}
