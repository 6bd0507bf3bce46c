//! The design views of the app (issue 8): one IMU under every scheme ([`compare_view`]), which
//! error survives which scheme ([`matrix_view`]), and the error budget under calibration
//! uncertainty with its Monte Carlo check ([`budget_view`]).
//!
//! Each view is a [`jobs::Job`] over the independent runs of [`crate::design`], stepped a time
//! box per frame while its tab is open: the UI stays live, progress shows, and a changed scenario
//! replaces the job (the old one is dropped unfinished, which is all cancelling takes). A job is
//! keyed by the part of the scenario it depends on, so loading a cell's or a row's scenario into
//! the main view does not throw away the matrix or the ranking it came from.

pub mod budget_view;
pub mod compare_view;
pub mod jobs;
pub mod matrix_view;

use super::RinsApp;
use crate::design::sensitivity::UnitSizes;
use crate::design::SchemeChoice;
use crate::scenario::{ErrorTerm, Scenario, SchemePreset};
use eframe::egui::{self, Color32, RichText};
use jobs::{BudgetList, CompareList, Job, MonteCarloList, RunList, SensitivityList, StepLimit};

/// The seed of the Monte Carlo draws (fixed: the same histogram every time for one scenario).
pub const MONTE_CARLO_SEED: u64 = 20_261_214;
/// Most Monte Carlo draws the view accepts.
pub const MAX_DRAWS: usize = 100_000;

/// Which view the central panel shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DesignTab {
    /// The main view: 3D and the plots of the current scenario.
    #[default]
    Run,
    /// One IMU under every scheme.
    Compare,
    /// The sensitivity matrix.
    Sensitivity,
    /// The error budget and its Monte Carlo check.
    Budget,
}

impl DesignTab {
    /// Every tab, in the strip's order.
    pub const ALL: [DesignTab; 4] = [
        DesignTab::Run,
        DesignTab::Compare,
        DesignTab::Sensitivity,
        DesignTab::Budget,
    ];

    /// The tab's label.
    pub fn label(self) -> &'static str {
        match self {
            DesignTab::Run => "Run",
            DesignTab::Compare => "Compare schemes",
            DesignTab::Sensitivity => "Sensitivity matrix",
            DesignTab::Budget => "Error budget",
        }
    }

    fn tooltip(self) -> &'static str {
        match self {
            DesignTab::Run => "The current scenario: 3D view and plots.",
            DesignTab::Compare => {
                "The current IMU under every scheme, ranked by the position error at the end of \
                 the run. Click a row to make its scheme the current one."
            }
            DesignTab::Sensitivity => {
                "Which error survives which scheme: each error term alone, at a unit size, \
                 under each scheme. Click a cell to load it."
            }
            DesignTab::Budget => {
                "The error budget under calibration uncertainty (each term's 1-sigma): mean and \
                 bands over the run, what to calibrate first, and a Monte Carlo check."
            }
        }
    }
}

/// What a view asks of the app.
#[derive(Clone, Debug, PartialEq)]
pub enum DesignAction {
    /// Make this the current scenario (a row's scheme, a cell's one-term IMU, edited sigmas);
    /// `notice` says what was loaded; `show_run` switches to the main view.
    Load {
        /// The scenario.
        scenario: Scenario,
        /// What to tell the user, if anything.
        notice: Option<String>,
        /// Switch to the main view to show it.
        show_run: bool,
    },
}

/// A job and the key of the scenario it was made for.
struct Keyed<L: RunList> {
    key: Scenario,
    job: Job<L>,
}

/// The design views' state: the open tab, the jobs, and their parameters.
pub struct DesignViews {
    tab: DesignTab,
    step_limit: StepLimit,
    sizes: UnitSizes,
    draws: usize,
    compare: Option<Keyed<CompareList>>,
    sensitivity: Option<Keyed<SensitivityList>>,
    budget: Option<Keyed<BudgetList>>,
    monte_carlo: Option<Keyed<MonteCarloList>>,
    restarts: u64,
    pub(crate) compare_ui: compare_view::CompareUi,
    pub(crate) budget_ui: budget_view::BudgetUi,
}

impl Default for DesignViews {
    fn default() -> Self {
        Self {
            tab: DesignTab::Run,
            step_limit: StepLimit::default(),
            sizes: UnitSizes::default(),
            draws: crate::design::monte_carlo::DEFAULT_DRAWS,
            compare: None,
            sensitivity: None,
            budget: None,
            monte_carlo: None,
            restarts: 0,
            compare_ui: compare_view::CompareUi::default(),
            budget_ui: budget_view::BudgetUi::default(),
        }
    }
}

/// The scenario without its name: what every key starts from.
fn unnamed(scenario: &Scenario) -> Scenario {
    let mut s = scenario.clone();
    s.name.clear();
    s
}

/// The scheme reduced to what the presets read of it (rate, dwell): a preset scenario under
/// another preset has the same comparison. A custom scheme stays (it is a column of its own).
fn without_preset(scenario: &Scenario) -> Scenario {
    if scenario.scheme.preset == SchemePreset::Custom {
        return unnamed(scenario);
    }
    let mut s = SchemeChoice::Preset(SchemePreset::Continuous).apply(&unnamed(scenario));
    s.scheme.preset = SchemePreset::Continuous;
    s
}

/// What the comparison depends on: the IMU (errors, attitude), the place, the run, and the
/// scheme only as far as the presets read it.
pub fn compare_key(scenario: &Scenario) -> Scenario {
    let mut s = without_preset(scenario);
    for term in ErrorTerm::all() {
        *s.sigma_mut(term) = 0.0;
    }
    s
}

/// What the sensitivity matrix depends on: [`compare_key`] without the error values (each cell
/// sets its own term).
pub fn sensitivity_key(scenario: &Scenario) -> Scenario {
    compare_key(scenario).without_errors()
}

/// What the budget depends on: everything but the name.
pub fn budget_key(scenario: &Scenario) -> Scenario {
    unnamed(scenario)
}

/// Replaces `slot` with a new job when its key differs from `key` (or there is none); returns
/// whether it did.
fn ensure<L: RunList>(
    slot: &mut Option<Keyed<L>>,
    key: Scenario,
    same: impl Fn(&L) -> bool,
    make: impl FnOnce() -> L,
) -> bool {
    if let Some(k) = slot {
        if k.key == key && same(k.job.list()) {
            return false;
        }
    }
    *slot = Some(Keyed {
        key,
        job: Job::new(make()),
    });
    true
}

impl DesignViews {
    /// The open tab.
    pub fn tab(&self) -> DesignTab {
        self.tab
    }

    /// Opens a tab.
    pub fn set_tab(&mut self, tab: DesignTab) {
        self.tab = tab;
    }

    /// How far a frame steps the open view's job (tests bound it to a few runs).
    pub fn set_step_limit(&mut self, limit: StepLimit) {
        self.step_limit = limit;
    }

    /// The sensitivity matrix's unit sizes.
    pub fn unit_sizes(&self) -> &UnitSizes {
        &self.sizes
    }

    /// Changes the unit sizes (the matrix restarts on the next frame it shows).
    pub fn set_unit_sizes(&mut self, sizes: UnitSizes) {
        self.sizes = sizes;
    }

    /// Number of Monte Carlo draws.
    pub fn draws(&self) -> usize {
        self.draws
    }

    /// Changes the number of Monte Carlo draws (clamped to 1 ..= [`MAX_DRAWS`]).
    pub fn set_draws(&mut self, draws: usize) {
        self.draws = draws.clamp(1, MAX_DRAWS);
    }

    /// How many times a job was replaced because its inputs changed (or first made).
    pub fn restarts(&self) -> u64 {
        self.restarts
    }

    /// The comparison's job, once the Compare tab has been shown.
    pub fn compare_job(&self) -> Option<&Job<CompareList>> {
        self.compare.as_ref().map(|k| &k.job)
    }

    /// The sensitivity matrix's job.
    pub fn sensitivity_job(&self) -> Option<&Job<SensitivityList>> {
        self.sensitivity.as_ref().map(|k| &k.job)
    }

    /// The budget's job.
    pub fn budget_job(&self) -> Option<&Job<BudgetList>> {
        self.budget.as_ref().map(|k| &k.job)
    }

    /// The Monte Carlo job.
    pub fn monte_carlo_job(&self) -> Option<&Job<MonteCarloList>> {
        self.monte_carlo.as_ref().map(|k| &k.job)
    }

    /// The scenario a job of the open tab was made for (its key), if any.
    pub fn job_key(&self, tab: DesignTab) -> Option<&Scenario> {
        match tab {
            DesignTab::Run => None,
            DesignTab::Compare => self.compare.as_ref().map(|k| &k.key),
            DesignTab::Sensitivity => self.sensitivity.as_ref().map(|k| &k.key),
            DesignTab::Budget => self.budget.as_ref().map(|k| &k.key),
        }
    }

    /// Makes sure the open tab's jobs are for `scenario` (restarting them if not) and steps
    /// them within the frame's limit. Returns whether a job is still running.
    pub fn update(&mut self, scenario: &Scenario) -> bool {
        let limit = self.step_limit;
        match self.tab {
            DesignTab::Run => false,
            DesignTab::Compare => {
                let choices = SchemeChoice::defaults_for(scenario);
                if ensure(
                    &mut self.compare,
                    compare_key(scenario),
                    |l| l.choices == choices,
                    || CompareList::new(scenario, &choices),
                ) {
                    self.restarts += 1;
                }
                step(&mut self.compare, limit)
            }
            DesignTab::Sensitivity => {
                let choices = SchemeChoice::defaults_for(scenario);
                let sizes = self.sizes;
                if ensure(
                    &mut self.sensitivity,
                    sensitivity_key(scenario),
                    |l| l.choices == choices && l.sizes == sizes,
                    || SensitivityList::new(scenario, &choices, &sizes),
                ) {
                    self.restarts += 1;
                }
                step(&mut self.sensitivity, limit)
            }
            DesignTab::Budget => {
                let key = budget_key(scenario);
                if ensure(
                    &mut self.budget,
                    key.clone(),
                    |_| true,
                    || BudgetList::new(scenario),
                ) {
                    self.restarts += 1;
                }
                // Without a sigma every draw is the nominal run: nothing to check.
                let has_sigma = ErrorTerm::all()
                    .into_iter()
                    .any(|t| scenario.sigma(t) > 0.0);
                let draws = if has_sigma { self.draws } else { 0 };
                if ensure(
                    &mut self.monte_carlo,
                    key,
                    |l| l.draws == draws,
                    || MonteCarloList {
                        scenario: scenario.clone(),
                        seed: MONTE_CARLO_SEED,
                        draws,
                    },
                ) {
                    self.restarts += 1;
                }
                // The analytic budget first (a few dozen runs), then the draws.
                let started = jobs::now_ms();
                let budget_running = step(&mut self.budget, limit);
                let spent = jobs::now_ms() - started;
                let rest = StepLimit {
                    budget_ms: (limit.budget_ms - spent).max(0.0),
                    ..limit
                };
                let mc_running = if budget_running {
                    true
                } else {
                    step(&mut self.monte_carlo, rest)
                };
                budget_running || mc_running
            }
        }
    }

    /// The open tab's progress line, while its jobs run.
    pub fn progress_text(&self) -> Option<String> {
        fn running<L: RunList>(k: &Option<Keyed<L>>) -> Option<String> {
            k.as_ref()
                .filter(|k| !k.job.is_finished())
                .map(|k| k.job.progress_text())
        }
        match self.tab {
            DesignTab::Run => None,
            DesignTab::Compare => running(&self.compare),
            DesignTab::Sensitivity => running(&self.sensitivity),
            DesignTab::Budget => running(&self.budget).or_else(|| running(&self.monte_carlo)),
        }
    }

    /// The tab strip, with the running job's progress.
    pub fn tab_strip(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            for tab in DesignTab::ALL {
                ui.selectable_value(&mut self.tab, tab, tab.label())
                    .on_hover_text(tab.tooltip());
            }
            if let Some(p) = self.progress_text() {
                ui.separator();
                ui.spinner();
                ui.label(p);
            }
        });
    }

    /// Draws the open design view (not the Run tab); returns what it asks of the app.
    pub fn view_ui(&mut self, ui: &mut egui::Ui, scenario: &Scenario) -> Option<DesignAction> {
        match self.tab {
            DesignTab::Run => None,
            DesignTab::Compare => {
                let job = self.compare.as_ref().map(|k| &k.job);
                compare_view::compare_ui(ui, &mut self.compare_ui, job, scenario)
            }
            DesignTab::Sensitivity => {
                let job = self.sensitivity.as_ref().map(|k| &k.job);
                matrix_view::matrix_ui(ui, job, &mut self.sizes, scenario)
            }
            DesignTab::Budget => {
                let budget = self.budget.as_ref().map(|k| &k.job);
                let mc = self.monte_carlo.as_ref().map(|k| &k.job);
                budget_view::budget_ui(
                    ui,
                    &mut self.budget_ui,
                    budget,
                    mc,
                    &mut self.draws,
                    scenario,
                )
            }
        }
    }
}

/// Steps a slot's job; returns whether it is still running.
fn step<L: RunList>(slot: &mut Option<Keyed<L>>, limit: StepLimit) -> bool {
    match slot {
        Some(k) if !k.job.is_finished() => {
            k.job.step(limit);
            !k.job.is_finished()
        }
        _ => false,
    }
}

/// A colour per scheme, the same in every design view.
pub fn scheme_color(choice: SchemeChoice) -> Color32 {
    match choice {
        SchemeChoice::Preset(SchemePreset::Static) => Color32::from_gray(175),
        SchemeChoice::Preset(SchemePreset::Continuous) => Color32::from_rgb(235, 140, 60),
        SchemeChoice::Preset(SchemePreset::Reversing) => Color32::from_rgb(90, 200, 110),
        SchemeChoice::Preset(SchemePreset::FourPosition) => Color32::from_rgb(90, 150, 245),
        SchemeChoice::Preset(SchemePreset::DualAxis8) => Color32::from_rgb(200, 120, 230),
        SchemeChoice::Preset(SchemePreset::DualAxis16) => Color32::from_rgb(80, 210, 220),
        SchemeChoice::Preset(SchemePreset::Custom) | SchemeChoice::File => {
            Color32::from_rgb(240, 215, 80)
        }
    }
}

/// The name a view shows for a scheme ("file" reads as the current custom scheme).
pub fn scheme_label(choice: SchemeChoice) -> &'static str {
    match choice {
        SchemeChoice::File => "custom (current)",
        c => c.name(),
    }
}

/// Whether `scenario`'s scheme is `choice` (the current one, highlighted in the views).
pub fn is_current(choice: SchemeChoice, scenario: &Scenario) -> bool {
    match choice {
        SchemeChoice::File => scenario.scheme.preset == SchemePreset::Custom,
        SchemeChoice::Preset(p) => scenario.scheme.preset == p,
    }
}

/// A length for a table cell: `12.3 m`, `4.56 km`, `0.8 mm`.
pub fn format_m(m: f64) -> String {
    let a = m.abs();
    if !m.is_finite() {
        "-".to_owned()
    } else if a >= 1e4 {
        format!("{:.0} km", m / 1e3)
    } else if a >= 1e3 {
        format!("{:.2} km", m / 1e3)
    } else if a >= 10.0 {
        format!("{m:.0} m")
    } else if a >= 1.0 {
        format!("{m:.1} m")
    } else if a >= 1e-2 {
        format!("{:.0} mm", m * 1e3)
    } else if a >= 1e-3 {
        format!("{:.1} mm", m * 1e3)
    } else if a == 0.0 {
        "0".to_owned()
    } else {
        format!("{m:.1e} m")
    }
}

/// Below this a residual drift (deg/h) is the rounding of a cancellation, shown as zero: a
/// real residue of a 1" or 0.01 deg/h term is 1e-7 deg/h or more.
pub const DRIFT_ZERO_DEG_H: f64 = 1e-12;

/// A residual drift, deg/h, to three figures; rounding-level values as `0`.
pub fn format_drift(deg_h: f64) -> String {
    if deg_h.abs() < DRIFT_ZERO_DEG_H {
        "0".to_owned()
    } else {
        format!("{deg_h:+.2e}")
    }
}

/// Three drifts, E N U.
pub fn format_drift3(d: nalgebra::Vector3<f64>) -> String {
    format!(
        "{:>9} {:>9} {:>9}",
        format_drift(d.x),
        format_drift(d.y),
        format_drift(d.z)
    )
}

/// A short heading with a weak explanation after it.
fn heading(ui: &mut egui::Ui, title: &str, explain: &str) {
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(title).strong().size(15.0));
        ui.weak(explain);
    });
}

impl RinsApp {
    /// The design views' state (tests and the entry points).
    pub fn design(&self) -> &DesignViews {
        &self.design
    }

    /// The design views' state, to change.
    pub fn design_mut(&mut self) -> &mut DesignViews {
        &mut self.design
    }

    /// The central panel's hook: the tab strip, then the open design view. Returns whether a
    /// design view took the panel (the main view is not drawn then).
    pub(super) fn design_ui(&mut self, ui: &mut egui::Ui) -> bool {
        let ctx = ui.ctx().clone();
        // Step first, so that the progress line shows where the job is after this frame.
        if self.design.update(&self.scenario) {
            ctx.request_repaint();
        }
        self.design.tab_strip(ui);
        if self.design.tab() == DesignTab::Run {
            return false;
        }
        ui.separator();
        let action = self.design.view_ui(ui, &self.scenario);
        if let Some(DesignAction::Load {
            scenario,
            notice,
            show_run,
        }) = action
        {
            self.set_scenario(&ctx, scenario, None);
            if let Some(text) = notice {
                self.notice = Some(super::notice::Notice::info(text));
            }
            if show_run {
                self.design.set_tab(DesignTab::Run);
            }
        }
        true
    }
}
