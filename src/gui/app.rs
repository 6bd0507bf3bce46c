//! The app: its pieces of state ([`super::state`], the design views, the controls' refusals,
//! the files), the one place that carries out what the user asks across them ([`Action`]),
//! and the public methods the entry points and the tests drive it through. How it is drawn is
//! in `panels/`, where the engine runs in `runner.rs`, what is stored in `persistence.rs`.

use super::action::{Action, Actions};
use super::clock::{self, FrameTimes};
use super::controls::ControlsState;
use super::design::{DesignAction, DesignTab, DesignViews};
use super::export::{file_stem, PngExport};
use super::figure::{self, Background, FigurePlot, FigureSize};
use super::files::{FileEvent, Files};
use super::keys;
use super::lessons::LESSONS;
use super::model::{Plotted, RunOptions};
use super::notice::{Notice, NoticeKind};
use super::panels::{self, Layout, PanelsState, Pieces};
use super::persistence::{self, ViewState};
use super::progress::RunProgress;
use super::render;
use super::state::{CameraState, Cancelled, LessonState, Playback, Presenting, Session};
use crate::engine::simulation::SimulationOutput;
use crate::scenario::Scenario;
use eframe::egui;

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

/// The rins-explorer app: each piece of its state with its owner.
pub struct RinsApp {
    session: Session,
    playback: Playback,
    camera: CameraState,
    lesson: LessonState,
    presenting: Presenting,
    keys: keys::Keys,
    controls: ControlsState,
    design: DesignViews,
    files: Files,
    png: PngExport,
    notice: Option<Notice>,
    panels: PanelsState,
    has_wgpu: bool,
    /// Where the frames' time went (for the browser test's frame budget).
    frame_times: FrameTimes,
    /// eframe's events of a finger, made one pointer's.
    finger_events: super::touch_events::FingerEvents,
    /// The user's theme as of the last frame (egui's preference, which the top bar's chooser
    /// sets), kept here to be stored: saving has no context to ask.
    theme: egui::ThemePreference,
}

impl RinsApp {
    /// Creates the app.
    pub fn new(cc: &eframe::CreationContext<'_>, startup: Startup) -> Self {
        let has_wgpu = match cc.wgpu_render_state.as_ref() {
            Some(rs) => {
                render::install(rs);
                true
            }
            None => false,
        };
        let (stored_scenario, view, stored_notice) = persistence::load(cc.storage).into_parts();
        cc.egui_ctx.set_theme(view.theme());
        let Startup {
            scenario,
            lesson,
            notice,
        } = startup;
        let mut notices: Vec<String> = notice.into_iter().chain(stored_notice).collect();
        let linked = scenario.map(|s| (s, lesson));
        let (scenario, lesson) = opening_scenario(linked, stored_scenario, &view, &mut notices);
        let mut app = Self {
            session: Session::new(scenario, view.run_options()),
            playback: view.playback(),
            camera: view.camera(),
            lesson,
            presenting: Presenting::default(),
            keys: keys::Keys::default(),
            controls: ControlsState::default(),
            design: DesignViews::default(),
            files: Files::default(),
            png: PngExport::default(),
            notice: (!notices.is_empty()).then(|| Notice::error(notices.join(". "))),
            panels: PanelsState::default(),
            has_wgpu,
            frame_times: FrameTimes::default(),
            finger_events: Default::default(),
            theme: view.theme(),
        };
        app.sync(&cc.egui_ctx);
        app
    }

    /// The current scenario.
    pub fn scenario(&self) -> &Scenario {
        self.session.scenario()
    }

    /// What the plots show now.
    pub fn plotted(&self) -> &Plotted {
        self.session.plotted()
    }

    /// The engine's output for the current scenario, once computed.
    pub fn output(&self) -> Option<&SimulationOutput> {
        self.session.run().map(|r| &r.output)
    }

    /// The message shown next to a refused field (`key` as in [`Scenario::validate`]).
    pub fn field_error(&self, key: &str) -> Option<&str> {
        self.controls.field_error(key)
    }

    /// The id of the open lesson, if any (its text is shown, marked "modified" once the
    /// controls differ from its scenario).
    pub fn lesson_id(&self) -> Option<&str> {
        self.lesson.id()
    }

    /// Whether the scenario differs from the open lesson's own (false without a lesson).
    pub fn lesson_modified(&self) -> bool {
        self.lesson.is_modified(self.session.scenario())
    }

    /// Whether the app presents (F5, or the top bar's *Present*).
    pub fn is_presenting(&self) -> bool {
        self.presenting.is_on()
    }

    /// Whether the presenting mode's scenario window is open.
    pub fn presenting_scenario_shown(&self) -> bool {
        self.presenting.scenario_shown()
    }

    /// Whether the gimbal motion plays.
    pub fn is_playing(&self) -> bool {
        self.playback.is_playing()
    }

    /// Starts (`true`) or stops presenting, as the top bar's button and F5 do.
    pub fn set_presenting(&mut self, ctx: &egui::Context, on: bool) {
        self.apply(ctx, Action::Present(on));
    }

    /// The playback speed, simulated seconds per second.
    pub fn speed(&self) -> f64 {
        self.playback.speed()
    }

    /// Where the last frame put the panels.
    pub fn layout(&self) -> Layout {
        self.panels.layout()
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
        self.playback.set_playing(playing);
    }

    /// Always run the engine in the frame of the change, however long it takes (tests want
    /// the result in the same frame; the app otherwise moves slow runs to a worker thread).
    pub fn set_synchronous(&mut self, synchronous: bool) {
        self.session.set_synchronous(synchronous);
    }

    /// Sends every run to a worker thread from now on, however quick (native; the web walks
    /// a slow run over its frames anyway): tests of what a computing run shows.
    pub fn set_runs_in_background(&mut self, background: bool) {
        self.session.set_background(background);
    }

    /// How far the computing run is and how long it has taken, while one computes.
    pub fn run_progress(&self) -> Option<RunProgress> {
        self.session.run_progress()
    }

    /// The run the user cancelled, until the next one starts.
    pub fn run_cancelled(&self) -> Option<Cancelled> {
        self.session.cancelled()
    }

    /// How the runs are computed (the "whole cycles" and "exact" boxes).
    pub fn run_options(&self) -> RunOptions {
        self.session.options()
    }

    /// How far in time the shown series reach, s: the run's end, but while a run computes or
    /// after it was cancelled (the time never goes past it).
    pub fn computed_s(&self) -> f64 {
        self.session.computed_s()
    }

    /// Engine runs on worker threads still going: a superseded one is stopped after the slice
    /// it is in (about a millisecond), so this stays at one or two however fast the user changes things.
    pub fn workers_running(&self) -> usize {
        self.session.workers_running()
    }

    /// Whether a run is on its way from a worker thread, or in slices over the web's frames
    /// (the UI shows its progress).
    pub fn is_computing_in_background(&self) -> bool {
        self.session.run_progress().is_some()
    }

    /// What the app is computing now, as plain data: what the browser test reads (through
    /// `status()` of the web module) to time a slow run and the design views.
    pub fn status(&self) -> AppStatus {
        AppStatus {
            run_progress: self.session.run_progress().map(|p| p.fraction),
            has_run: self.session.run().is_some(),
            design_tab: self.design.tab().label(),
            design_progress: self.design.progress_text(),
            design_finished: self.design.is_open_view_finished(),
            frame_times: self.frame_times,
            column_scroll: self.panels.layout().column_scroll,
            camera_moved: self.camera.camera() != &crate::gui::scene::OrbitCamera::default(),
            playing: self.playback.is_playing(),
            eps_detached: self.panels.layout().eps_detached,
            eps_frame: {
                let r = self.panels.layout().plot_cells[0].frame;
                [r.left(), r.top(), r.right(), r.bottom()]
            },
            presenting: self.presenting.is_on(),
        }
    }

    /// The current time of the 3D view and the plot cursors, s.
    pub fn time_s(&self) -> f64 {
        self.playback.t_s()
    }

    /// Moves the current time (clamped to the run, and to what is computed of it).
    pub fn set_time_s(&mut self, t_s: f64) {
        self.playback.set_t_s(t_s, self.session.computed_s());
        self.session.follow_time(self.playback.t_s());
    }

    /// Back to the default camera and playback speed.
    pub fn reset_view(&mut self) {
        self.camera.reset_camera();
        self.playback.reset_speed();
    }

    /// The design views' state (tests and the entry points).
    pub fn design(&self) -> &DesignViews {
        &self.design
    }

    /// The design views' state, to change.
    pub fn design_mut(&mut self) -> &mut DesignViews {
        &mut self.design
    }

    /// Does what a design view asks (a click on a row or a cell, the schemes menu).
    pub fn design_action(&mut self, ctx: &egui::Context, action: DesignAction) {
        self.apply(ctx, Action::Design(action));
        self.sync(ctx);
    }

    /// Opens scenario bytes as if from a file: a broken file is refused with the parser's
    /// message and the current scenario is kept. Returns whether it was accepted.
    pub fn open_scenario_bytes(&mut self, ctx: &egui::Context, name: &str, bytes: &[u8]) -> bool {
        let opened = match self.read_opened(name, bytes) {
            Ok(s) => {
                // A lesson's own file opens the lesson, text and all.
                let lesson = LESSONS
                    .iter()
                    .position(|l| l.scenario().is_ok_and(|ls| ls == s));
                self.design.forget_scenario();
                self.set_scenario(s, lesson);
                self.notice = Some(Notice::info(format!("opened {name}")));
                true
            }
            Err(e) => {
                self.notice = Some(Notice::error(format!(
                    "refused, the current scenario is kept: {e}"
                )));
                false
            }
        };
        self.sync(ctx);
        opened
    }

    /// What an opened file makes the scenario: a scenario file whole; a PSINS turntable table
    /// (`.txt`) its scheme, with the IMU heading it needs, on the current IMU (a table says
    /// nothing of the sensor errors). Checked as a file is; the error says what was wrong.
    fn read_opened(&self, name: &str, bytes: &[u8]) -> Result<Scenario, String> {
        if !name.to_ascii_lowercase().ends_with(".txt") {
            return Scenario::from_bytes(bytes, name).map_err(|e| e.to_string());
        }
        let text =
            std::str::from_utf8(bytes).map_err(|_| format!("{name}: not a text file (UTF-8)"))?;
        let table = crate::design::optimise::psins::import(text, name)?;
        let mut s = self.session.scenario().clone();
        s.scheme = table.scheme;
        s.imu.heading_deg = table.imu.heading_deg;
        s.validate().map_err(|e| e.to_string())?;
        Ok(s)
    }

    /// The scheme as a PSINS turntable table, to save (or why it cannot be one).
    fn export_psins(&mut self) {
        let scenario = self.session.scenario();
        match crate::design::optimise::psins::export(scenario) {
            Ok(text) => {
                let name = format!("{}-psins.txt", file_stem(&scenario.name));
                self.files
                    .save(&name, "text/plain", "PSINS table", text.into_bytes());
            }
            Err(e) => self.notice = Some(Notice::error(format!("no PSINS table: {e}"))),
        }
    }

    /// Loads lesson `index` of [`LESSONS`].
    pub fn open_lesson(&mut self, ctx: &egui::Context, index: usize) {
        self.apply(ctx, Action::OpenLesson(index));
        self.sync(ctx);
    }

    /// Replaces the scenario (with the lesson it is, if any); the run follows at [`Self::sync`].
    fn set_scenario(&mut self, scenario: Scenario, lesson: Option<usize>) {
        self.lesson = LessonState::open(lesson);
        self.session.replace(scenario);
        self.controls = ControlsState::default();
    }

    /// Carries out what the user asked: the one place where an action changes more than the
    /// piece it came from.
    fn apply(&mut self, ctx: &egui::Context, action: Action) {
        match action {
            Action::OpenLesson(index) => self.apply_open_lesson(index),
            Action::OpenScenarioFile => self.files.open(ctx),
            Action::SaveScenario => {
                let scenario = self.session.scenario();
                let name = format!("{}.toml", file_stem(&scenario.name));
                let bytes = scenario.to_toml_string().into_bytes();
                self.files
                    .save(&name, "application/toml", "scenario", bytes);
            }
            Action::ExportPsins => self.export_psins(),
            Action::ExportCsv => self.export_csv(),
            Action::ExportPng => self.png.request(ctx),
            Action::ExportFigureSvg(plot, size) => self.export_svg(plot, size),
            Action::ExportPlotPng(plot) => {
                let cell = self.panels.layout().plot_cells[plot.index()];
                let name = format!("{}-{}.png", self.figure_stem(), plot.slug());
                self.png
                    .request_part(ctx, Some(cell.legend.union(cell.plot)), name);
            }
            Action::ExportView3dPng => {
                let name = format!("{}-3d-view.png", self.figure_stem());
                let rect = self.panels.layout().view3d;
                self.png.request_part(ctx, Some(rect), name);
            }
            Action::DismissNotice => self.notice = None,
            Action::ResetView => self.reset_view(),
            Action::SetTime(t_s) => self.playback.set_t_s(t_s, self.session.computed_s()),
            Action::SetRunOptions(options) => self.session.set_options(options),
            Action::Design(action) => self.apply_design(ctx, action),
            Action::Present(on) => self.apply_present(ctx, on),
            Action::NextLesson => {
                let next = self.lesson.index().map_or(0, |i| i + 1);
                if next < LESSONS.len() {
                    self.apply_open_lesson(next);
                }
            }
            Action::PreviousLesson => {
                let previous = self.lesson.index().map_or(0, |i| i.saturating_sub(1));
                if Some(previous) != self.lesson.index() {
                    self.apply_open_lesson(previous);
                }
            }
            Action::TogglePlay => self.playback.set_playing(!self.playback.is_playing()),
            Action::CancelRun => self.session.cancel(),
            Action::Rerun => self.session.rerun(),
        }
    }

    /// Starts or stops presenting: the zoom from before comes back on leaving.
    fn apply_present(&mut self, ctx: &egui::Context, on: bool) {
        if on {
            self.presenting.enter(ctx.zoom_factor());
            // The plots, not a design view, are what a lesson talks about.
            self.design.set_tab(DesignTab::Run);
            self.fit_zoom(ctx);
        } else if let Some(zoom) = self.presenting.leave() {
            ctx.set_zoom_factor(zoom);
        }
    }

    /// While presenting, the zoom that makes the window [`crate::gui::state::PRESENT_HEIGHT_PT`]
    /// tall (times the user's own zoom keys).
    fn fit_zoom(&mut self, ctx: &egui::Context) {
        let height_pt = ctx.content_rect().height();
        if let Some(zoom) = self.presenting.zoom_to_set(ctx.zoom_factor(), height_pt) {
            ctx.set_zoom_factor(zoom);
        }
    }

    fn apply_open_lesson(&mut self, index: usize) {
        let Some(lesson) = LESSONS.get(index) else {
            return;
        };
        match lesson.scenario() {
            Ok(s) => {
                self.design.forget_scenario();
                self.set_scenario(s, Some(index));
                self.playback.set_t_s(0.0, self.session.duration_s());
            }
            Err(e) => self.notice = Some(Notice::error(format!("lesson {index}: {e}"))),
        }
    }

    fn apply_design(&mut self, ctx: &egui::Context, action: DesignAction) {
        let notice = match action {
            DesignAction::Load {
                scenario,
                notice,
                show_run,
            } => {
                self.set_scenario(scenario, None);
                if show_run {
                    self.design.set_tab(DesignTab::Run);
                }
                notice
            }
            DesignAction::AddScheme { label, scheme } => {
                Some(self.design.add_scheme(&label, scheme))
            }
            DesignAction::OpenSchemeFile => {
                self.design.open_scheme_file(ctx);
                None
            }
            DesignAction::RemoveScheme(label) => {
                self.design.remove_scheme(&label);
                None
            }
        };
        if let Some(text) = notice {
            self.notice = Some(Notice::info(text));
        }
    }

    /// The stem of a figure's file name: the scenario's.
    fn figure_stem(&self) -> String {
        file_stem(&self.session.scenario().name)
    }

    /// One plot as an SVG figure of `size`, to save.
    fn export_svg(&mut self, plot: FigurePlot, size: FigureSize) {
        let name = self.session.scenario().name.clone();
        let fig = figure::figure(plot, self.session.plotted(), &name);
        let svg = figure::svg::to_svg(&fig, size, Background::Light);
        let file = format!("{}-{}.svg", self.figure_stem(), plot.slug());
        self.files
            .save(&file, "image/svg+xml", "figure (SVG)", svg.into_bytes());
    }

    /// The plotted time series as CSV, to save.
    fn export_csv(&mut self) {
        let Some(run) = self.session.run() else {
            return;
        };
        let mut bytes = Vec::new();
        match crate::report::write_csv(&mut bytes, &run.input, &run.output) {
            Ok(()) => {
                let name = format!("{}.csv", file_stem(&self.session.scenario().name));
                self.files
                    .save(&name, "text/csv", "time series (CSV)", bytes);
            }
            Err(e) => self.notice = Some(Notice::error(format!("cannot write the CSV: {e}"))),
        }
    }

    /// Brings the pieces into agreement after a change: a stale run is recomputed (and the
    /// link updated), the time kept in the run, the `eps^n` window moved to the time.
    fn sync(&mut self, ctx: &egui::Context) {
        if self.session.is_stale() {
            persistence::remember_in_url(self.session.scenario(), self.lesson.id());
            self.frame_times.time_engine(|| self.session.recompute(ctx));
        }
        // Not past what is computed: a computing run's clock waits at its front.
        self.playback.clamp_to(self.session.computed_s());
        self.session.follow_time(self.playback.t_s());
    }

    /// Takes in what came since the last frame: files, the PNG export, a worker's run, the
    /// design views' files and jobs.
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
            Some((name, Ok(png))) => self.files.save(&name, "image/png", "image (PNG)", png),
            Some((_, Err(e))) => {
                self.notice = Some(Notice::error(format!("cannot encode the PNG: {e}")))
            }
            None => {}
        }
        self.frame_times.time_engine(|| self.session.poll());
        if let Some(notice) = self.design.poll_files() {
            self.notice = Some(notice);
        }
        // Stepped before drawing, so that the progress line shows where the job is after
        // this frame.
        let scenario = self.session.scenario();
        let busy = self
            .frame_times
            .time_engine(|| self.design.update(scenario));
        if busy {
            ctx.request_repaint();
        }
    }

    /// Lets the frame's wall-clock time pass while playing.
    fn advance_time(&mut self, ctx: &egui::Context) {
        let dt_s = f64::from(ctx.input(|i| i.stable_dt).min(0.1));
        if self.playback.advance(dt_s, self.session.duration_s()) {
            ctx.request_repaint();
        }
    }

    /// Draws the panels and returns what the user asked in them.
    fn draw(&mut self, ui: &mut egui::Ui) -> Actions {
        let mut actions = Actions::new();
        let mut pieces = Pieces {
            session: &mut self.session,
            playback: &mut self.playback,
            camera: &mut self.camera,
            lesson: &self.lesson,
            presenting: &mut self.presenting,
            controls: &mut self.controls,
            design: &mut self.design,
            notice: self.notice.as_ref(),
            panels: &mut self.panels,
            has_wgpu: self.has_wgpu,
            actions: &mut actions,
        };
        panels::show(ui, &mut pieces);
        actions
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
    /// How far the phone's column is scrolled down, points (the browser test swipes it).
    pub column_scroll: f32,
    /// Whether the 3D view's camera is off its default (orbited or zoomed).
    pub camera_moved: bool,
    /// Whether the time plays (the `eps^n` plot follows the cursor while it does).
    pub playing: bool,
    /// Whether the `eps^n` plot was dragged or zoomed away from the cursor (the browser test
    /// pans it by touch, then double-taps it back).
    pub eps_detached: bool,
    /// The `eps^n` plot's frame on the screen, `[left, top, right, bottom]` points.
    pub eps_frame: [f32; 4],
    /// Whether the app presents (the browser test presses F5).
    pub presenting: bool,
}

/// The scenario to open and its lesson: the entry point's (a link's scenario and the id of its
/// lesson) over the last session's; a first start opens the first lesson, text and all. A
/// link's lesson that is not one of the lessons is said in `notices`.
fn opening_scenario(
    linked: Option<(Scenario, Option<String>)>,
    stored: Option<Scenario>,
    view: &ViewState,
    notices: &mut Vec<String>,
) -> (Scenario, LessonState) {
    match (linked, stored) {
        (Some((s, id)), _) => {
            let lesson = LessonState::from_id(id.as_deref());
            if let Some(id) = id.filter(|_| lesson.index().is_none()) {
                notices.push(format!(
                    "the link's lesson \"{id}\" is not one of the lessons; its scenario is \
                     open without a lesson"
                ));
            }
            (s, lesson)
        }
        (None, Some(s)) => (s, LessonState::from_id(view.lesson_id())),
        (None, None) => (
            LESSONS[0].scenario().unwrap_or_default(),
            LessonState::open(Some(0)),
        ),
    }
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

    fn raw_input_hook(&mut self, ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        super::touch::announce_touch_screen(ctx, raw_input);
        self.finger_events.hook(ctx, raw_input);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let started_ms = clock::now_ms();
        self.poll(&ctx);
        self.advance_time(&ctx);
        self.sync(&ctx);
        if self.is_computing_in_background() {
            ctx.request_repaint();
        }
        let mut actions = self.keys.actions(&ctx, self.presenting.is_on());
        actions.extend(self.draw(ui));
        if !actions.is_empty() {
            ctx.request_repaint();
        }
        for action in actions {
            self.apply(&ctx, action);
        }
        self.sync(&ctx);
        self.fit_zoom(&ctx);
        self.files.show(&ctx);
        self.design.show_file_window(&ctx);
        self.keys.end_frame(&ctx);
        self.theme = ctx.options(|o| o.theme_preference);
        self.frame_times.end_frame(clock::now_ms() - started_ms);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        let view = ViewState::of(
            &self.camera,
            &self.playback,
            &self.lesson,
            (self.session.options(), self.theme),
        );
        if let Some(problem) = persistence::save(storage, self.session.scenario(), &view) {
            // Said once, not at every auto-save.
            if self.notice.as_ref().map(Notice::text) != Some(problem.as_str()) {
                self.notice = Some(Notice::error(problem));
            }
        }
    }
}
