//! The scenario and its run: the one piece that knows the run shown is the current scenario's
//! (or is on its way), and what the plots show of it.

use crate::engine::simulation::SimulationInput;
use crate::gui::model::{self, Coverage, Plotted, Run, RunOptions, S_PER_H};
use crate::gui::progress::RunProgress;
use crate::gui::run_walk::RunUpdate;
use crate::gui::runner::{RunResult, Runner};
use crate::scenario::Scenario;
use eframe::egui;

/// The current scenario, how it is run, its run (once computed) and the plotted series.
///
/// Invariants: after [`Session::recompute`] the run is the scenario's or on its way (a
/// changed scenario or option marks it stale until then), or cancelled by the user; while it
/// computes, the plots show what it has so far and no older run is shown; the plotted `eps^n`
/// window is the one [`Session::follow_time`] last asked for.
pub struct Session {
    scenario: Scenario,
    options: RunOptions,
    run: Option<Run>,
    /// The engine's input of the run computing, while there is no run yet (the 3D view and
    /// the `eps^n` plot need no more than it).
    computing_input: Option<SimulationInput>,
    /// The run the user cancelled, until the next run starts.
    cancelled: Option<Cancelled>,
    run_error: Option<String>,
    plotted: Plotted,
    /// The start of the `eps^n` window filled, s (NaN: none yet).
    eps_window_start_s: f64,
    /// The window the plot last drew, s (a new one re-attaches a detached plot).
    eps_start_drawn_s: f64,
    runner: Runner,
    /// The scenario or the options changed since the last run was started.
    stale: bool,
}

impl Session {
    /// A session of `scenario`, not run yet ([`Session::is_stale`]).
    pub fn new(scenario: Scenario, options: RunOptions) -> Self {
        Self {
            scenario,
            options,
            run: None,
            computing_input: None,
            cancelled: None,
            run_error: None,
            plotted: Plotted::default(),
            eps_window_start_s: f64::NAN,
            eps_start_drawn_s: f64::NAN,
            runner: Runner::new(),
            stale: true,
        }
    }

    /// The current scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The run's duration, s.
    pub fn duration_s(&self) -> f64 {
        self.scenario.run.duration_h * S_PER_H
    }

    /// Replaces the scenario (the run is stale until [`Session::recompute`]).
    pub fn replace(&mut self, scenario: Scenario) {
        self.scenario = scenario;
        self.stale = true;
    }

    /// Lets `edit` change the scenario (the controls); returns whether it did, which makes the
    /// run stale.
    pub fn edit(&mut self, edit: impl FnOnce(&mut Scenario) -> bool) -> bool {
        let changed = edit(&mut self.scenario);
        self.stale |= changed;
        changed
    }

    /// How the runs are computed.
    pub fn options(&self) -> RunOptions {
        self.options
    }

    /// Changes how the runs are computed (a change makes the run stale).
    pub fn set_options(&mut self, options: RunOptions) {
        self.stale |= options != self.options;
        self.options = options;
    }

    /// Whether the scenario or the options changed since the last run was started.
    pub fn is_stale(&self) -> bool {
        self.stale
    }

    /// The current run, once computed.
    pub fn run(&self) -> Option<&Run> {
        self.run.as_ref()
    }

    /// Why the last run failed, if it did.
    pub fn run_error(&self) -> Option<&str> {
        self.run_error.as_deref()
    }

    /// What the plots show now.
    pub fn plotted(&self) -> &Plotted {
        &self.plotted
    }

    /// Runs the engine on the current scenario: the result now, or from a worker later
    /// ([`Session::poll`]; meanwhile the plots show what it has so far).
    pub fn recompute(&mut self, ctx: &egui::Context) {
        self.stale = false;
        self.cancelled = None;
        match self.runner.start(ctx, &self.scenario, self.options) {
            Some(run) => self.apply(run),
            None => {
                // The older run is not this scenario's: the new one's series replace it as
                // they come.
                self.run = None;
                self.run_error = None;
                self.computing_input = self.scenario.to_input().ok();
                let eps = std::mem::take(&mut self.plotted.eps_n_deg_h);
                if let Some(input) = &self.computing_input {
                    self.plotted = Plotted::computing(input);
                }
                self.plotted.eps_n_deg_h = eps;
                self.eps_window_start_s = f64::NAN;
                // What the walk handed on in the frame of the change (the web's first slices;
                // not walked further in this frame, whose budget they took).
                let updates = self.runner.take_started();
                self.take_in(updates);
            }
        }
    }

    /// Takes in what a computing run handed on since the last frame; returns whether anything
    /// came.
    pub fn poll(&mut self) -> bool {
        let updates = self.runner.poll();
        let came = !updates.is_empty();
        self.take_in(updates);
        came
    }

    /// Shows what a computing run handed on, in order.
    fn take_in(&mut self, updates: Vec<RunUpdate>) {
        for update in updates {
            match update {
                RunUpdate::Partial(plotted) => {
                    // The `eps^n` window is the session's own, filled from the input.
                    let eps = std::mem::take(&mut self.plotted.eps_n_deg_h);
                    self.plotted = *plotted;
                    self.plotted.eps_n_deg_h = eps;
                }
                RunUpdate::Run(run) => {
                    self.apply(Ok(*run));
                    if self.options.exact {
                        // The exact strapdown walks on after the linear run.
                        self.plotted.exact_coverage = Coverage::Computing { computed_s: 0.0 };
                    }
                }
                RunUpdate::ExactPartial(samples) => {
                    self.plotted.set_exact(&samples);
                    self.plotted.exact_coverage = Coverage::Computing {
                        computed_s: samples.last().map_or(0.0, |s| s.t_s),
                    };
                }
                RunUpdate::Exact(samples) => {
                    self.plotted.set_exact(&samples);
                    self.plotted.exact_coverage = Coverage::Whole;
                    if let Some(run) = &mut self.run {
                        run.exact = Some(samples);
                    }
                }
            }
        }
    }

    /// Stops the computing run (nothing of the scenario changes). Cancelled while the exact
    /// strapdown walks, only its overlay goes (and the "exact" box is unticked): the linear run
    /// is complete and stays. Otherwise the series computed so far stay, marked cancelled.
    pub fn cancel(&mut self) {
        let Some(progress) = self.runner.progress() else {
            return;
        };
        self.runner.cancel();
        let exact = self.run.is_some();
        if exact {
            self.options.exact = false;
            self.plotted.set_exact(&[]);
            self.plotted.exact_coverage = Coverage::Whole;
        } else if let Coverage::Computing { computed_s } = self.plotted.coverage {
            self.plotted.coverage = Coverage::Cancelled { computed_s };
        }
        self.cancelled = Some(Cancelled {
            fraction: progress.fraction,
            exact,
        });
    }

    /// The run the user cancelled, until the next one starts.
    pub fn cancelled(&self) -> Option<Cancelled> {
        self.cancelled
    }

    /// Starts the cancelled run again (with its exact strapdown, if that was what was
    /// cancelled) at the next [`Session::recompute`].
    pub fn rerun(&mut self) {
        if let Some(cancelled) = self.cancelled.take() {
            self.options.exact |= cancelled.exact;
            self.stale = true;
        }
    }

    /// The engine's input of what is shown: the run's, or that of the run computing.
    pub fn input(&self) -> Option<&SimulationInput> {
        self.run
            .as_ref()
            .map(|run| &run.input)
            .or(self.computing_input.as_ref())
    }

    /// How far in time the shown series reach, s: the run's end, but while a run computes
    /// or after it was cancelled.
    pub fn computed_s(&self) -> f64 {
        let duration_s = self.duration_s();
        match self.run {
            Some(_) => duration_s,
            None => self
                .plotted
                .coverage
                .computed_s()
                .map_or(duration_s, |s| s.min(duration_s)),
        }
    }

    fn apply(&mut self, run: RunResult) {
        match run {
            Ok(run) => {
                self.plotted = Plotted::from_run(&run);
                self.run = Some(run);
                self.computing_input = None;
                self.run_error = None;
                // The new run's window is filled at the next `follow_time`.
                self.eps_window_start_s = f64::NAN;
            }
            Err(e) => self.run_error = Some(e),
        }
    }

    /// Moves the plotted `eps^n` window to the one that shows time `t_s` (filled only when it
    /// moved: a few periods are computed for it).
    pub fn follow_time(&mut self, t_s: f64) {
        // The fields, not `input()`: the plotted window is filled while the input is borrowed.
        let run_input = self.run.as_ref().map(|run| &run.input);
        let Some(input) = run_input.or(self.computing_input.as_ref()) else {
            return;
        };
        let start = model::eps_window_start_s(input.scheme.period_s(), input.duration_s, t_s);
        // Bitwise equality on purpose: NaN forces the first fill.
        if start.to_bits() != self.eps_window_start_s.to_bits() {
            self.eps_window_start_s = start;
            self.plotted.set_eps_window(input, start);
        }
    }

    /// Whether the `eps^n` plot should follow the cursor this frame: when `playing`, or when
    /// its window moved since the plot last drew it. Marks the window drawn.
    pub fn take_eps_follow(&mut self, playing: bool) -> bool {
        let moved = self.eps_window_start_s.to_bits() != self.eps_start_drawn_s.to_bits();
        self.eps_start_drawn_s = self.eps_window_start_s;
        playing || moved
    }

    /// Makes the `eps^n` plot follow the cursor again at the next frame.
    pub fn refollow_eps(&mut self) {
        // A NaN never equals the drawn window.
        self.eps_start_drawn_s = f64::NAN;
    }

    /// How far the computing run is, while one computes (on a worker thread, or in slices
    /// over the web's frames).
    pub fn run_progress(&self) -> Option<RunProgress> {
        self.runner.progress()
    }

    /// Always run on a worker thread (native; see [`crate::gui::RinsApp::set_runs_in_background`]).
    pub fn set_background(&mut self, background: bool) {
        self.runner.set_background(background);
    }

    /// Always run in the frame of the change (see [`crate::gui::RinsApp::set_synchronous`]).
    pub fn set_synchronous(&mut self, synchronous: bool) {
        self.runner.set_synchronous(synchronous);
    }

    /// Engine runs on worker threads still going.
    pub fn workers_running(&self) -> usize {
        self.runner.workers_running()
    }
}

/// A run the user cancelled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cancelled {
    /// How far it was, 0 to 1.
    pub fraction: f64,
    /// Whether only the exact strapdown was cancelled (the linear run is complete).
    pub exact: bool,
}
