//! The app's state and what changes it: the scenario, its run, the time, the open lesson and
//! the notice, with the public methods the entry points and the tests drive it through. How
//! it is drawn is in `panels/`, where the engine runs in `runner.rs`, what is stored in
//! `persistence.rs`.

use super::controls::ControlsState;
use super::design;
use super::export::PngExport;
use super::files::{FileEvent, Files};
use super::lessons;
use super::model::{self, Plotted, Run, S_PER_H};
use super::notice::{Notice, NoticeKind};
use super::panels::{Layout, SideTab};
use super::persistence::{self, ViewState};
use super::render;
use super::runner::{RunResult, Runner};
use crate::engine::simulation::SimulationOutput;
use crate::scenario::Scenario;
use eframe::egui;

/// Playback speeds, simulated seconds per wall-clock second.
pub const SPEEDS: [f64; 5] = [1.0, 10.0, 100.0, 1000.0, 10_000.0];

/// What the app starts with, decided by its entry point (native: nothing; web: the URL
/// fragment). A `scenario` here wins over the one persisted from the last session.
#[derive(Clone, Debug, Default)]
pub struct Startup {
    /// The scenario to open, if the entry point has one.
    pub scenario: Option<Scenario>,
    /// The id of the lesson the scenario belongs to (a link made while a lesson was open).
    pub lesson: Option<String>,
    /// A notice to show once, e.g. "the link's scenario is refused: ...".
    pub notice: Option<String>,
}

/// The rins-explorer app.
pub struct RinsApp {
    pub(super) scenario: Scenario,
    pub(super) run: Option<Run>,
    pub(super) plotted: Plotted,
    pub(super) eps_window_start_s: f64,
    /// The `eps^n` window the plot last drew, s (a new one re-attaches a detached plot).
    pub(super) eps_start_drawn_s: f64,
    pub(super) run_error: Option<String>,
    pub(super) notice: Option<Notice>,
    pub(super) controls: ControlsState,
    pub(super) view: ViewState,
    /// The open lesson's own scenario, to tell when the controls have moved away from it.
    pub(super) lesson_scenario: Option<Scenario>,
    pub(super) layout: Layout,
    pub(super) side_tab: SideTab,
    pub(super) playing: bool,
    pub(super) has_wgpu: bool,
    pub(super) files: Files,
    pub(super) design: design::DesignViews,
    pub(super) png: PngExport,
    pub(super) runner: Runner,
    /// Where the frames' time went (for the browser test's frame budget).
    pub(super) frame_times: super::clock::FrameTimes,
}

impl RinsApp {
    /// Creates the app.
    pub fn new(cc: &eframe::CreationContext<'_>, startup: Startup) -> Self {
        cc.egui_ctx.set_visuals(egui::Visuals::dark());
        let has_wgpu = match cc.wgpu_render_state.as_ref() {
            Some(rs) => {
                render::install(rs);
                true
            }
            None => false,
        };
        let stored = persistence::load(cc.storage);
        let mut view = stored.view;
        let mut notices: Vec<String> = startup.notice.into_iter().chain(stored.notice).collect();
        let from_entry = startup.scenario.is_some();
        let scenario = match (startup.scenario, stored.scenario) {
            (Some(s), _) => s,
            (None, Some(s)) => s,
            // A first start opens the first lesson, text and all.
            (None, None) => {
                view.lesson = Some(lessons::LESSONS[0].id().to_owned());
                lessons::LESSONS[0].scenario().unwrap_or_default()
            }
        };
        if from_entry {
            view.lesson = match startup.lesson {
                Some(id) if lessons::index_of(&id).is_some() => Some(id),
                Some(id) => {
                    notices.push(format!(
                        "the link's lesson \"{id}\" is not one of the lessons; its scenario is \
                         open without a lesson"
                    ));
                    None
                }
                None => None,
            };
        }
        let lesson_scenario = view
            .lesson
            .as_deref()
            .and_then(lessons::index_of)
            .and_then(|i| lessons::LESSONS[i].scenario().ok());
        let mut app = Self {
            scenario,
            run: None,
            plotted: Plotted::default(),
            eps_window_start_s: 0.0,
            eps_start_drawn_s: f64::NAN,
            run_error: None,
            notice: (!notices.is_empty()).then(|| Notice::error(notices.join(". "))),
            lesson_scenario,
            controls: ControlsState::default(),
            view,
            layout: Layout::default(),
            side_tab: SideTab::default(),
            playing: true,
            has_wgpu,
            files: Files::default(),
            design: design::DesignViews::default(),
            png: PngExport::default(),
            runner: Runner::new(),
            frame_times: Default::default(),
        };
        app.recompute(&cc.egui_ctx);
        app
    }

    /// The current scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// What the plots show now.
    pub fn plotted(&self) -> &Plotted {
        &self.plotted
    }

    /// The engine's output for the current scenario, once computed.
    pub fn output(&self) -> Option<&SimulationOutput> {
        self.run.as_ref().map(|r| &r.output)
    }

    /// The message shown next to a refused field (`key` as in [`Scenario::validate`]).
    pub fn field_error(&self, key: &str) -> Option<&str> {
        self.controls.errors.get(key).map(String::as_str)
    }

    /// The id of the open lesson, if any (its text is shown, marked "modified" once the
    /// controls differ from its scenario).
    pub fn lesson_id(&self) -> Option<&str> {
        self.view.lesson.as_deref()
    }

    /// Whether the scenario differs from the open lesson's own (false without a lesson).
    pub fn lesson_modified(&self) -> bool {
        self.lesson_scenario
            .as_ref()
            .is_some_and(|own| *own != self.scenario)
    }

    /// The playback speed, simulated seconds per second.
    pub fn speed(&self) -> f64 {
        self.view.speed
    }

    /// Where the last frame put the panels.
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// The notice shown in the top bar, if any.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_ref().map(Notice::text)
    }

    /// Whether the notice reports something done or a failure, if there is a notice.
    pub fn notice_kind(&self) -> Option<NoticeKind> {
        self.notice.as_ref().map(Notice::kind)
    }

    /// Whether the 3D view is running (false when there is no wgpu render state).
    pub fn has_3d_view(&self) -> bool {
        self.has_wgpu
    }

    /// Starts or stops the playback of the gimbal motion.
    pub fn set_playing(&mut self, playing: bool) {
        self.playing = playing;
    }

    /// Always run the engine in the frame of the change, however long it takes (tests want
    /// the result in the same frame; the app otherwise moves slow runs to a worker thread).
    pub fn set_synchronous(&mut self, synchronous: bool) {
        self.runner.set_synchronous(synchronous);
    }

    /// Engine runs on worker threads still going: a superseded one is stopped after the slice
    /// it is in (about a millisecond), so this stays at one or two however fast the user changes things.
    pub fn workers_running(&self) -> usize {
        self.runner.workers_running()
    }

    /// Whether a run is on its way from a worker thread, or in slices over the web's frames
    /// (the UI shows its progress).
    pub fn is_computing_in_background(&self) -> bool {
        self.is_computing()
    }

    /// What the app is computing now, as plain data: what the browser test reads (through
    /// `status()` of the web module) to time a slow run and the design views.
    pub fn status(&self) -> AppStatus {
        AppStatus {
            run_progress: self.run_progress(),
            has_run: self.run.is_some(),
            design_tab: self.design().tab().label(),
            design_progress: self.design().progress_text(),
            design_finished: self.design().is_open_view_finished(),
            frame_times: self.frame_times,
        }
    }

    /// The current time of the 3D view and the plot cursors, s.
    pub fn time_s(&self) -> f64 {
        self.view.t_s
    }

    /// Moves the current time (clamped to the run).
    pub fn set_time_s(&mut self, t_s: f64) {
        if t_s.is_finite() {
            self.view.t_s = t_s.clamp(0.0, self.scenario.run.duration_h * S_PER_H);
            self.update_eps_window();
        }
    }

    /// Back to the default camera and playback speed.
    pub fn reset_view(&mut self) {
        let default = ViewState::default();
        self.view.camera = default.camera;
        self.view.speed = default.speed;
    }

    /// Opens scenario bytes as if from a file: a broken file is refused with the parser's
    /// message and the current scenario is kept. Returns whether it was accepted.
    pub fn open_scenario_bytes(&mut self, ctx: &egui::Context, name: &str, bytes: &[u8]) -> bool {
        match Scenario::from_bytes(bytes, name) {
            Ok(s) => {
                // A lesson's own file opens the lesson, text and all.
                let lesson = lessons::LESSONS
                    .iter()
                    .position(|l| l.scenario().is_ok_and(|ls| ls == s));
                self.design.forget_scenario();
                self.set_scenario(ctx, s, lesson);
                self.notice = Some(Notice::info(format!("opened {name}")));
                true
            }
            Err(e) => {
                self.notice = Some(Notice::error(format!(
                    "refused, the current scenario is kept: {e}"
                )));
                false
            }
        }
    }

    /// Loads lesson `index` of [`lessons::LESSONS`].
    pub fn open_lesson(&mut self, ctx: &egui::Context, index: usize) {
        let Some(lesson) = lessons::LESSONS.get(index) else {
            return;
        };
        match lesson.scenario() {
            Ok(s) => {
                self.design.forget_scenario();
                self.set_scenario(ctx, s, Some(index));
                self.view.t_s = 0.0;
                self.update_eps_window();
            }
            Err(e) => self.notice = Some(Notice::error(format!("lesson {index}: {e}"))),
        }
    }

    /// Replaces the scenario (with the lesson it is, if any) and runs it.
    pub(super) fn set_scenario(
        &mut self,
        ctx: &egui::Context,
        scenario: Scenario,
        lesson: Option<usize>,
    ) {
        let lesson = lesson.and_then(|i| lessons::LESSONS.get(i));
        self.lesson_scenario = lesson.and_then(|l| l.scenario().ok());
        self.view.lesson = lesson.map(|l| l.id().to_owned());
        self.scenario = scenario;
        self.controls = ControlsState::default();
        self.recompute(ctx);
    }

    /// Runs the engine on the current scenario (the result now, or from a worker later).
    pub(super) fn recompute(&mut self, ctx: &egui::Context) {
        persistence::remember_in_url(&self.scenario, self.view.lesson.as_deref());
        let run = self.frame_times.time_engine(|| {
            self.runner
                .start(ctx, &self.scenario, self.view.run_options())
        });
        if let Some(run) = run {
            self.apply_run(run);
        }
    }

    fn apply_run(&mut self, run: RunResult) {
        match run {
            Ok(run) => {
                self.plotted = Plotted::from_run(&run);
                self.run = Some(run);
                self.run_error = None;
                let duration = self.scenario.run.duration_h * S_PER_H;
                self.view.t_s = self.view.t_s.clamp(0.0, duration);
                self.eps_window_start_s = f64::NAN;
                self.update_eps_window();
            }
            Err(e) => self.run_error = Some(e),
        }
    }

    fn update_eps_window(&mut self) {
        let Some(run) = &self.run else {
            return;
        };
        let start =
            model::eps_window_start_s(run.output.period_s, run.input.duration_s, self.view.t_s);
        // Bitwise equality on purpose: NaN forces the first fill.
        if start.to_bits() != self.eps_window_start_s.to_bits() {
            self.eps_window_start_s = start;
            self.plotted.set_eps_window(&run.input, start);
        }
    }

    /// Takes in what came since the last frame: files, the PNG export, a worker's run.
    fn poll(&mut self, ctx: &egui::Context) {
        for event in self.files.poll() {
            match event {
                FileEvent::Opened { name, bytes } => {
                    self.open_scenario_bytes(ctx, &name, &bytes);
                }
                FileEvent::Notice(notice) => self.notice = Some(notice),
            }
        }
        match self.png.poll() {
            Some(Ok(png)) => {
                self.files
                    .save(PngExport::FILE_NAME, "image/png", "window image (PNG)", png)
            }
            Some(Err(e)) => {
                self.notice = Some(Notice::error(format!("cannot encode the PNG: {e}")))
            }
            None => {}
        }
        let run = self.frame_times.time_engine(|| self.runner.poll());
        if let Some(run) = run {
            self.apply_run(run);
        }
    }

    /// Whether a run is still computing (on a worker thread, or in slices over the web's
    /// frames): the readout shows its progress.
    pub(super) fn is_computing(&self) -> bool {
        self.run_progress().is_some()
    }

    /// How far the computing run is, 0 to 1, while one computes.
    pub(super) fn run_progress(&self) -> Option<f64> {
        self.runner.progress()
    }

    fn advance_time(&mut self, ctx: &egui::Context) {
        if !self.playing {
            return;
        }
        let dt = f64::from(ctx.input(|i| i.stable_dt).min(0.1));
        let duration = self.scenario.run.duration_h * S_PER_H;
        let mut t = self.view.t_s + dt * self.view.speed;
        if t > duration {
            t = 0.0;
        }
        self.view.t_s = t;
        self.update_eps_window();
        ctx.request_repaint();
    }
}

/// What [`RinsApp::status`] reports.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct AppStatus {
    /// How far the computing run is (0 to 1), `None` when no run is computing.
    pub run_progress: Option<f64>,
    /// Whether a run's result is shown.
    pub has_run: bool,
    /// The open tab ("Run", "Compare", ...).
    pub design_tab: &'static str,
    /// The open design view's progress line while its jobs run, `None` once they are done.
    pub design_progress: Option<String>,
    /// Whether the open tab's results are complete (see `DesignViews::is_open_view_finished`).
    pub design_finished: bool,
    /// Where the frames' time went so far.
    pub frame_times: super::clock::FrameTimes,
}

impl eframe::App for RinsApp {
    /// Lets the web module reach the app ([`eframe::WebRunner::app_mut`]) for `status()`.
    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }

    fn auto_save_interval(&self) -> std::time::Duration {
        persistence::AUTO_SAVE_INTERVAL
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let started_ms = super::clock::now_ms();
        self.poll(&ctx);
        self.advance_time(&ctx);
        if self.is_computing() {
            ctx.request_repaint();
        }
        self.panels(ui);
        self.files.show(&ctx);
        self.frame_times
            .end_frame(super::clock::now_ms() - started_ms);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if let Some(problem) = persistence::save(storage, &self.scenario, &self.view) {
            // Said once, not at every auto-save.
            if self.notice.as_ref().map(Notice::text) != Some(problem.as_str()) {
                self.notice = Some(Notice::error(problem));
            }
        }
    }
}
