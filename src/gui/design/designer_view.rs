//! Design a scheme (issue 19): the scheme search of `rins-explorer optimise` in the app. The
//! constraints are controls (each gimbal's excursion or a slip ring, the fastest rate, the
//! longest period, the most turns an hour), the seed and the evaluation cap are the command
//! line's; Start runs the search a time box per frame ([`SteppedSearch`]: the same best as the
//! command line for the same file and options), Stop keeps the best so far. The result is in
//! [`super::designer_results`] and [`super::designer_plots`].

use super::designer_plots::pareto_ui;
use super::designer_results::{presets_ui, steps_ui, summary_ui, why_ui, BASELINE};
use super::widgets::{heading, is_one_column};
use super::DesignAction;
use crate::design::budget::{Budget, BudgetList};
use crate::design::job::{Job, StepLimit};
use crate::design::optimise::objective::with_steps;
use crate::design::optimise::presets::preset_scenario;
use crate::design::optimise::stepped::{Status, SteppedSearch};
use crate::design::optimise::{Options, DEFAULT_MAX_EVALUATIONS, DEFAULT_SEED};
use crate::gui::clock::now_ms;
use crate::gui::format::format_m;
use crate::scenario::{Scenario, SchemePreset, StepSpec};
use eframe::egui::{self, RichText};

/// The largest seed the field takes (every integer up to it is exact in a drag value's `f64`).
const MAX_SEED: u64 = 1 << 53;

/// A limit that may be off (no limit), keeping its value while off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// Whether the limit applies.
    pub on: bool,
    /// Its value.
    pub value: f64,
}

impl Limit {
    /// The limit, `None` when off.
    pub fn get(self) -> Option<f64> {
        self.on.then_some(self.value)
    }
}

/// The search's constraints and options, as the controls hold them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignerSettings {
    /// The largest excursion of the outer and the inner gimbal from its start, deg.
    pub excursion_deg: [f64; 2],
    /// A slip ring on the outer, the inner gimbal: no excursion limit.
    pub slip_ring: [bool; 2],
    /// The fastest turn, deg/s (off: the file's rate).
    pub max_rate_deg_s: Limit,
    /// The longest period, s.
    pub max_period_s: Limit,
    /// The most turn steps an hour.
    pub max_turns_per_h: Limit,
    /// The seed of the search's draws.
    pub seed: u64,
    /// Most budget evaluations.
    pub max_evaluations: usize,
}

impl Default for DesignerSettings {
    /// The command line's defaults: slip rings, the file's rate, no period or turn limit.
    fn default() -> Self {
        Self {
            excursion_deg: [360.0, 360.0],
            slip_ring: [true, true],
            max_rate_deg_s: Limit {
                on: false,
                value: 10.0,
            },
            max_period_s: Limit {
                on: false,
                value: 600.0,
            },
            max_turns_per_h: Limit {
                on: false,
                value: 60.0,
            },
            seed: DEFAULT_SEED,
            max_evaluations: DEFAULT_MAX_EVALUATIONS,
        }
    }
}

impl DesignerSettings {
    /// The search's options (its time cap the command line's: the app's stepped search has the
    /// Stop button instead).
    pub fn options(&self) -> Options {
        let excursion = |i: usize| (!self.slip_ring[i]).then_some(self.excursion_deg[i]);
        Options {
            max_excursion_deg: [excursion(0), excursion(1)],
            max_rate_deg_s: self.max_rate_deg_s.get(),
            max_period_s: self.max_period_s.get(),
            max_turns_per_h: self.max_turns_per_h.get(),
            seed: self.seed,
            max_evaluations: self.max_evaluations,
            ..Options::default()
        }
    }

    /// The command line that searches the same (on the scenario saved as FILE).
    pub fn command_line(&self) -> String {
        let mut cmd = format!(
            "rins-explorer optimise FILE --seed {} --max-evaluations {}",
            self.seed, self.max_evaluations
        );
        if !(self.slip_ring[0] && self.slip_ring[1]) {
            let e = |i: usize| {
                if self.slip_ring[i] {
                    "none".to_owned()
                } else {
                    format!("{}", self.excursion_deg[i])
                }
            };
            cmd += &format!(" --max-excursion-deg {},{}", e(0), e(1));
        }
        let flags = [
            ("--max-rate-deg-s", self.max_rate_deg_s),
            ("--max-period-s", self.max_period_s),
            ("--max-turns-per-h", self.max_turns_per_h),
        ];
        for (flag, limit) in flags {
            if let Some(v) = limit.get() {
                cmd += &format!(" {flag} {v}");
            }
        }
        cmd
    }
}

/// The budgets of the found scheme and of [`BASELINE`], term by term ("why it wins").
struct Why {
    steps: Vec<StepSpec>,
    found: Job<BudgetList>,
    baseline: Job<BudgetList>,
}

/// What the search depends on: the scenario but its name and its scheme's preset and steps
/// (the presets and the search read only its rate and dwell).
pub fn designer_key(scenario: &Scenario) -> Scenario {
    let mut s = scenario.clone();
    s.name.clear();
    s.scheme.preset = SchemePreset::Static;
    s.scheme.steps.clear();
    s
}

/// The view's state: the controls, the search and the budgets that explain its result.
#[derive(Default)]
pub struct DesignerUi {
    settings: DesignerSettings,
    search: Option<SteppedSearch>,
    key: Option<Scenario>,
    why: Option<Why>,
    note: Option<String>,
}

impl DesignerUi {
    /// The controls' values.
    pub fn settings(&self) -> &DesignerSettings {
        &self.settings
    }

    /// The controls' values, to change (they apply at the next Start).
    pub fn settings_mut(&mut self) -> &mut DesignerSettings {
        &mut self.settings
    }

    /// The search, once started.
    pub fn search(&self) -> Option<&SteppedSearch> {
        self.search.as_ref()
    }

    /// What the view says about the last Start (a refused option) or a stop.
    pub fn note(&self) -> Option<&str> {
        self.note.as_deref()
    }

    /// Starts a search of `scenario` within the settings (replacing any other); a refused
    /// option is the message.
    pub fn start(&mut self, scenario: &Scenario) -> Result<(), String> {
        self.why = None;
        match SteppedSearch::new(scenario, &self.settings.options()) {
            Ok(search) => {
                self.search = Some(search);
                self.key = Some(designer_key(scenario));
                self.note = None;
                Ok(())
            }
            Err(e) => {
                let text = format!("{}: {}", e.key, e.message);
                self.note = Some(text.clone());
                Err(text)
            }
        }
    }

    /// Stops the search, keeping the best so far.
    pub fn stop(&mut self) {
        if let Some(s) = &mut self.search {
            s.stop();
        }
    }

    /// Whether the search or the budgets of its result are still computing.
    pub fn is_running(&self) -> bool {
        let Some(search) = &self.search else {
            return false;
        };
        if search.is_running() {
            return true;
        }
        // The budgets of the best: to make (the next frame) or still running.
        search.best().is_some_and(|best| match &self.why {
            Some(w) => {
                w.steps != best.steps || !(w.found.is_finished() && w.baseline.is_finished())
            }
            None => true,
        })
    }

    /// The budgets of the found scheme and of [`BASELINE`], once computed.
    pub fn why_budgets(&self) -> Option<(&Budget, &Budget)> {
        let w = self.why.as_ref()?;
        Some((w.found.result()?, w.baseline.result()?))
    }

    /// Steps the search (and then the budgets of its best) within `limit`; a search of a
    /// scenario that has changed since is stopped. Returns whether anything still runs.
    pub fn update(&mut self, scenario: &Scenario, limit: StepLimit) -> bool {
        let Some(search) = &mut self.search else {
            return false;
        };
        if search.is_running() && self.key.as_ref() != Some(&designer_key(scenario)) {
            search.stop();
            self.note =
                Some("stopped: the scenario changed (Start searches the current one)".to_owned());
        }
        if search.is_running() {
            search.step(limit, now_ms);
            return true;
        }
        let Some(best) = search.best() else {
            return false;
        };
        if self.why.as_ref().is_none_or(|w| w.steps != best.steps) {
            let searched = search.scenario();
            self.why = Some(Why {
                steps: best.steps.clone(),
                found: Job::new(BudgetList::new(&with_steps(searched, &best.steps))),
                baseline: Job::new(BudgetList::new(&preset_scenario(searched, BASELINE))),
            });
        }
        let Some(why) = &mut self.why else {
            return false;
        };
        for job in [&mut why.found, &mut why.baseline] {
            if !job.is_finished() {
                job.step(limit, now_ms);
                return true;
            }
        }
        false
    }

    /// The progress line while the search runs.
    pub fn progress_text(&self) -> Option<String> {
        let s = self.search.as_ref().filter(|s| s.is_running())?;
        let best = s
            .best()
            .map_or("-".to_owned(), |b| format_m(b.max_position_error_m_rms));
        Some(format!(
            "search: {}/{} evaluations, best {best}",
            s.evaluations(),
            s.options().max_evaluations
        ))
    }
}

/// Draws the view: the constraints, Start and Stop, the progress, then the result.
pub fn designer_ui(
    ui: &mut egui::Ui,
    state: &mut DesignerUi,
    scenario: &Scenario,
) -> Option<DesignAction> {
    heading(
        ui,
        "Design a scheme",
        "The rotation scheme with the smallest budget (the largest rms position error over the \
         run) for the current IMU, site and sigmas, within the constraints: the search of \
         `rins-explorer optimise`.",
    );
    let running = state.search.as_ref().is_some_and(SteppedSearch::is_running);
    ui.add_enabled_ui(!running, |ui| controls_ui(ui, &mut state.settings));
    run_bar(ui, state, scenario);
    let search = state.search.as_ref()?;
    if let Status::Failed(e) = search.status() {
        ui.colored_label(
            ui.visuals().error_fg_color,
            format!("{}: {}", e.key, e.message),
        );
        return None;
    }
    ui.separator();
    let why = state.why_budgets();
    let mut action = None;
    let body = |ui: &mut egui::Ui| {
        action = summary_ui(ui, search);
        ui.add_space(4.0);
        // Which wins, by how much and why first; the steps beside them; the trade-offs
        // below.
        let wide = ui.available_width() > 900.0;
        if wide {
            ui.columns(2, |cols| {
                presets_ui(&mut cols[0], search);
                cols[0].add_space(6.0);
                why_ui(&mut cols[0], search, why);
                steps_ui(&mut cols[1], search);
            });
        } else {
            presets_ui(ui, search);
            ui.add_space(6.0);
            why_ui(ui, search, why);
            ui.add_space(6.0);
            steps_ui(ui, search);
        }
        ui.add_space(6.0);
        pareto_ui(ui, search);
    };
    if is_one_column(ui) {
        // A phone: in the page's scroll (an inner one had what was left of the screen).
        ui.vertical(body);
    } else {
        egui::ScrollArea::vertical()
            .auto_shrink([false, false])
            .show(ui, body);
    }
    action
}

/// Start, Stop, the progress and the command line of the same search.
fn run_bar(ui: &mut egui::Ui, state: &mut DesignerUi, scenario: &Scenario) {
    let running = state.search.as_ref().is_some_and(SteppedSearch::is_running);
    ui.horizontal_wrapped(|ui| {
        let start = ui
            .add_enabled(!running, egui::Button::new(RichText::new("Start").strong()))
            .on_hover_text("Search the schemes of the current scenario within these constraints.");
        if start.clicked() {
            // A refused option is the note under the bar.
            let _ = state.start(scenario);
        }
        if ui
            .add_enabled(running, egui::Button::new("Stop"))
            .on_hover_text("Stop the search; the best scheme so far stays.")
            .clicked()
        {
            state.stop();
        }
        if let Some(s) = &state.search {
            progress_ui(ui, s);
        }
    });
    if let Some(note) = &state.note {
        ui.colored_label(ui.visuals().warn_fg_color, note);
    }
    ui.horizontal_wrapped(|ui| {
        ui.weak("the same on the command line:");
        ui.label(
            RichText::new(state.settings.command_line())
                .monospace()
                .weak(),
        );
    });
}

/// The evaluations so far against the cap, the best so far, and how the search stopped.
fn progress_ui(ui: &mut egui::Ui, s: &SteppedSearch) {
    let cap = s.options().max_evaluations;
    let done = s.evaluations();
    let best = s
        .best()
        .map_or("-".to_owned(), |b| format_m(b.max_position_error_m_rms));
    let state = match s.status() {
        Status::Running => "searching",
        Status::Finished(stop) => match stop {
            crate::design::optimise::search::Stop::Evaluations => "done: evaluation cap",
            crate::design::optimise::search::Stop::Time => "done: time cap",
            crate::design::optimise::search::Stop::Exhausted => "done: nothing new to try",
        },
        Status::Stopped => "stopped",
        Status::Failed(_) => "failed",
    };
    let budget = s
        .budget_progress()
        .map_or(String::new(), |(d, t)| format!(" (budget runs {d}/{t})"));
    let bar = egui::ProgressBar::new(done as f32 / cap.max(1) as f32)
        .desired_width(380.0)
        .text(format!(
            "{state}: {done}/{cap} evaluations, best {best}{budget}"
        ));
    ui.add(bar);
}

/// The constraints and the search's options.
fn controls_ui(ui: &mut egui::Ui, settings: &mut DesignerSettings) {
    ui.horizontal_wrapped(|ui| {
        for (i, name) in ["outer", "inner"].into_iter().enumerate() {
            let label = ui
                .label(format!("{name} gimbal travel at most"))
                .on_hover_text(
                    "The largest excursion of the gimbal angle from its start within a period \
                     (what a cable wrap must allow): --max-excursion-deg.",
                );
            ui.add_enabled(
                !settings.slip_ring[i],
                egui::DragValue::new(&mut settings.excursion_deg[i])
                    .range(0.0..=3600.0)
                    .speed(15.0)
                    .suffix(" deg"),
            )
            .labelled_by(label.id);
            ui.checkbox(&mut settings.slip_ring[i], "slip ring")
                .on_hover_text("A slip ring: the gimbal may turn without limit (none).");
            ui.separator();
        }
    });
    ui.horizontal_wrapped(|ui| {
        limit_ui(
            ui,
            "rate at most",
            " deg/s",
            &mut settings.max_rate_deg_s,
            0.1..=100.0,
        )
        .on_hover_text("The fastest turn (off: the file's rate): --max-rate-deg-s.");
        limit_ui(
            ui,
            "period at most",
            " s",
            &mut settings.max_period_s,
            1.0..=86_400.0,
        )
        .on_hover_text("The longest period: --max-period-s.");
        limit_ui(
            ui,
            "turns/h at most",
            "",
            &mut settings.max_turns_per_h,
            0.1..=10_000.0,
        )
        .on_hover_text("The most turn steps (a start and a stop of one gimbal) an hour.");
        // Each field named by its label, for a screen reader (and a test's query).
        let label = ui.label("seed");
        let mut seed = settings.seed.min(MAX_SEED) as f64;
        if ui
            .add(
                egui::DragValue::new(&mut seed)
                    .range(0.0..=MAX_SEED as f64)
                    .speed(1.0),
            )
            .labelled_by(label.id)
            .changed()
        {
            settings.seed = seed as u64;
        }
        let label = ui.label("evaluations at most");
        ui.add(egui::DragValue::new(&mut settings.max_evaluations).range(1..=100_000))
            .labelled_by(label.id)
            .on_hover_text("Most budgets evaluated: --max-evaluations.");
    });
}

/// A checkbox that turns a limit on and its value; the checkbox's response.
fn limit_ui(
    ui: &mut egui::Ui,
    label: &str,
    unit: &str,
    limit: &mut Limit,
    range: std::ops::RangeInclusive<f64>,
) -> egui::Response {
    let r = ui.checkbox(&mut limit.on, label);
    let speed = (limit.value.abs() * 0.01).max(0.1);
    ui.add_enabled(
        limit.on,
        egui::DragValue::new(&mut limit.value)
            .range(range)
            .speed(speed)
            .suffix(unit.to_owned()),
    )
    .labelled_by(r.id);
    ui.separator();
    r
}
