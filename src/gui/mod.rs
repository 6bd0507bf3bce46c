//! The desktop and web app: a 3D view of the gimbals and the IMU, the controls of a scenario,
//! the plots of what the engine computes, the lessons that walk through the paper, and files.
//!
//! The engine runs synchronously when the scenario changes (a 72 h run takes milliseconds); on
//! native, once a run has taken longer than [`SLOW_RUN_MS`], the next ones go to a worker thread
//! and the UI shows that it is computing instead of freezing.

pub mod controls;
pub mod design;
pub mod files;
pub mod lessons;
pub mod model;
pub mod notice;
pub mod plots;
pub mod render;
pub mod scene;

use crate::engine::mounting::ARCSEC_PER_RAD;
use crate::engine::simulation::SimulationOutput;
use crate::scenario::Scenario;
use controls::ControlsState;
use eframe::egui::{self, Color32, RichText};
use files::{FileEvent, Files};
use model::{Plotted, Run, M_PER_NMI, S_PER_H};
use notice::{Notice, NoticeKind};
use scene::OrbitCamera;
use serde::{Deserialize, Serialize};
use std::sync::{mpsc, Arc};

/// A run slower than this (ms) sends the next runs to a worker thread (native).
pub const SLOW_RUN_MS: f64 = 30.0;
/// Playback speeds, simulated seconds per wall-clock second.
pub const SPEEDS: [f64; 5] = [1.0, 10.0, 100.0, 1000.0, 10_000.0];

const STORAGE_SCENARIO: &str = "rins_scenario_toml";
const STORAGE_VIEW: &str = "rins_view";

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

/// The view state that comes back on restart (the scenario is stored beside it as TOML).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
struct ViewState {
    camera: OrbitCamera,
    exaggeration: f64,
    speed: f64,
    t_s: f64,
    /// The open lesson's id ([`lessons::Lesson::id`]).
    lesson: Option<String>,
    /// The hours plots sampled only where a whole cycle ends (the engine's
    /// `samples_at_cycle_ends`).
    cycle_ends: bool,
}

impl Default for ViewState {
    fn default() -> Self {
        Self {
            camera: OrbitCamera::default(),
            exaggeration: 5000.0,
            speed: 100.0,
            t_s: 0.0,
            lesson: None,
            cycle_ends: false,
        }
    }
}

impl ViewState {
    /// The stored view with every value the app could not use replaced by its default, and
    /// what was replaced (stored state is checked as strictly as files and links: a NaN camera
    /// draws a black view, a speed of -1 plays backwards).
    fn validated(mut self) -> (Self, Vec<&'static str>) {
        let default = Self::default();
        let mut replaced = Vec::new();
        let c = &self.camera;
        let camera_ok = c.yaw_rad.is_finite()
            && c.pitch_rad.is_finite()
            && (-1.5..=1.5).contains(&c.pitch_rad)
            && c.distance.is_finite()
            && (2.5..=40.0).contains(&c.distance);
        if !camera_ok {
            self.camera = default.camera;
            replaced.push("camera");
        }
        if !(self.exaggeration.is_finite() && (1.0..=100_000.0).contains(&self.exaggeration)) {
            self.exaggeration = default.exaggeration;
            replaced.push("exaggeration");
        }
        if !SPEEDS.contains(&self.speed) {
            self.speed = default.speed;
            replaced.push("speed");
        }
        if !(self.t_s.is_finite() && self.t_s >= 0.0) {
            self.t_s = 0.0;
            replaced.push("time");
        }
        if let Some(id) = &self.lesson {
            if lessons::index_of(id).is_none() {
                self.lesson = None;
                replaced.push("lesson");
            }
        }
        (self, replaced)
    }
}

/// Default width of the scenario panel, points.
const CONTROLS_WIDTH_PX: f32 = 350.0;
/// Default width of the lessons panel, points.
const LESSONS_WIDTH_PX: f32 = 330.0;

/// How the window is laid out, by its width.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LayoutMode {
    /// Scenario | view and plots | lessons.
    #[default]
    Wide,
    /// One side panel with tabs (scenario or lessons) beside the view and plots.
    Medium,
    /// One scrolled column (a phone).
    Narrow,
}

impl LayoutMode {
    /// Narrowest window with both side panels, points: the plots keep about 330 points each.
    pub const WIDE_MIN_PX: f32 = 1360.0;
    /// Narrowest window with a side panel, points.
    pub const MEDIUM_MIN_PX: f32 = 760.0;

    /// The layout of a window `width_px` points wide.
    pub fn for_width(width_px: f32) -> Self {
        if width_px >= Self::WIDE_MIN_PX {
            LayoutMode::Wide
        } else if width_px >= Self::MEDIUM_MIN_PX {
            LayoutMode::Medium
        } else {
            LayoutMode::Narrow
        }
    }
}

/// Which side panel [`LayoutMode::Medium`] shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum SideTab {
    #[default]
    Scenario,
    Lessons,
}

/// Where the last frame put things, points (for tests: a message must not move the layout,
/// every control must be on screen).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    /// The layout chosen for the window's width.
    pub mode: LayoutMode,
    /// The whole window.
    pub window: egui::Rect,
    /// The area of the four plots.
    pub plots: egui::Rect,
    /// Width of the lessons panel (the last time it was shown).
    pub lessons_width: f32,
    /// Width of the scenario panel.
    pub controls_width: f32,
    /// Whether the `eps^n` plot was dragged or zoomed away from the cursor.
    pub eps_detached: bool,
    /// Width of the time slider with its value box.
    pub time_slider_width: f32,
}

impl Default for Layout {
    fn default() -> Self {
        Self {
            mode: LayoutMode::default(),
            window: egui::Rect::NOTHING,
            plots: egui::Rect::NOTHING,
            lessons_width: 0.0,
            controls_width: 0.0,
            eps_detached: false,
            time_slider_width: 0.0,
        }
    }
}

/// The rins-explorer app.
pub struct RinsApp {
    scenario: Scenario,
    run: Option<Run>,
    plotted: Plotted,
    eps_window_start_s: f64,
    /// The `eps^n` window the plot last drew, s (a new one re-attaches a detached plot).
    eps_start_drawn_s: f64,
    run_error: Option<String>,
    notice: Option<Notice>,
    controls: ControlsState,
    view: ViewState,
    /// The open lesson's own scenario, to tell when the controls have moved away from it.
    lesson_scenario: Option<Scenario>,
    layout: Layout,
    side_tab: SideTab,
    playing: bool,
    has_wgpu: bool,
    files: Files,
    design: design::DesignViews,
    screenshot_tx: mpsc::Sender<Arc<egui::ColorImage>>,
    screenshot_rx: mpsc::Receiver<Arc<egui::ColorImage>>,
    #[cfg(not(target_arch = "wasm32"))]
    last_run_ms: f64,
    #[cfg(not(target_arch = "wasm32"))]
    synchronous: bool,
    #[cfg(not(target_arch = "wasm32"))]
    /// A run on a worker thread, with how long it took (ms).
    pending: Option<mpsc::Receiver<(Result<Run, String>, f64)>>,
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
        let stored_scenario = cc
            .storage
            .and_then(|s| eframe::get_value::<String>(s, STORAGE_SCENARIO))
            .and_then(|text| Scenario::from_toml_str(&text, "last session").ok());
        let (mut view, replaced) = cc
            .storage
            .and_then(|s| eframe::get_value::<ViewState>(s, STORAGE_VIEW))
            .unwrap_or_default()
            .validated();
        let mut notices: Vec<String> = startup.notice.into_iter().collect();
        if !replaced.is_empty() {
            notices.push(format!(
                "the stored view had an unusable {}; the default is used",
                replaced.join(", ")
            ));
        }
        let from_entry = startup.scenario.is_some();
        let scenario = match (startup.scenario, stored_scenario) {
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
        let (screenshot_tx, screenshot_rx) = mpsc::channel();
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
            screenshot_tx,
            screenshot_rx,
            #[cfg(not(target_arch = "wasm32"))]
            last_run_ms: 0.0,
            #[cfg(not(target_arch = "wasm32"))]
            synchronous: false,
            #[cfg(not(target_arch = "wasm32"))]
            pending: None,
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
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.synchronous = synchronous;
        }
        // The web build always runs in the frame of the change.
        #[cfg(target_arch = "wasm32")]
        let _ = synchronous;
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

    /// Opens scenario bytes as if from a file: a broken file is refused with the parser's
    /// message and the current scenario is kept. Returns whether it was accepted.
    pub fn open_scenario_bytes(&mut self, ctx: &egui::Context, name: &str, bytes: &[u8]) -> bool {
        match Scenario::from_bytes(bytes, name) {
            Ok(s) => {
                // A lesson's own file opens the lesson, text and all.
                let lesson = lessons::LESSONS
                    .iter()
                    .position(|l| l.scenario().is_ok_and(|ls| ls == s));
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
                self.set_scenario(ctx, s, Some(index));
                self.view.t_s = 0.0;
                self.update_eps_window();
            }
            Err(e) => self.notice = Some(Notice::error(format!("lesson {index}: {e}"))),
        }
    }

    fn set_scenario(&mut self, ctx: &egui::Context, scenario: Scenario, lesson: Option<usize>) {
        let lesson = lesson.and_then(|i| lessons::LESSONS.get(i));
        self.lesson_scenario = lesson.and_then(|l| l.scenario().ok());
        self.view.lesson = lesson.map(|l| l.id().to_owned());
        self.scenario = scenario;
        self.controls = ControlsState::default();
        self.recompute(ctx);
    }

    fn recompute(&mut self, ctx: &egui::Context) {
        #[cfg(target_arch = "wasm32")]
        files::write_url_fragment(&self.scenario, self.view.lesson.as_deref());
        let _ = ctx;
        #[cfg(not(target_arch = "wasm32"))]
        if self.last_run_ms > SLOW_RUN_MS && !self.synchronous {
            let (tx, rx) = mpsc::channel();
            let scenario = self.scenario.clone();
            let cycle_ends = self.view.cycle_ends;
            let ctx = ctx.clone();
            std::thread::spawn(move || {
                let started = std::time::Instant::now();
                let run = Run::compute(&scenario, cycle_ends).map_err(|e| e.to_string());
                let _ = tx.send((run, started.elapsed().as_secs_f64() * 1000.0));
                ctx.request_repaint();
            });
            // A newer change replaces the receiver: the older result is dropped unseen.
            self.pending = Some(rx);
            return;
        }
        #[cfg(not(target_arch = "wasm32"))]
        let started = std::time::Instant::now();
        let run = Run::compute(&self.scenario, self.view.cycle_ends).map_err(|e| e.to_string());
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.last_run_ms = started.elapsed().as_secs_f64() * 1000.0;
        }
        self.apply_run(run);
    }

    fn apply_run(&mut self, run: Result<Run, String>) {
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

    fn poll(&mut self, ctx: &egui::Context) {
        for event in self.files.poll() {
            match event {
                FileEvent::Opened { name, bytes } => {
                    self.open_scenario_bytes(ctx, &name, &bytes);
                }
                FileEvent::Notice(notice) => self.notice = Some(notice),
            }
        }
        if let Some(image) = self.screenshot_rx.try_iter().last() {
            match encode_png(&image) {
                Ok(png) => {
                    self.files
                        .save("rins-explorer.png", "image/png", "window image (PNG)", png)
                }
                Err(e) => self.notice = Some(Notice::error(format!("cannot encode the PNG: {e}"))),
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(rx) = &self.pending {
            match rx.try_recv() {
                Ok((run, ms)) => {
                    self.pending = None;
                    // A run that became fast again goes back to the same-frame path.
                    self.last_run_ms = ms;
                    self.apply_run(run);
                }
                Err(mpsc::TryRecvError::Empty) => {}
                Err(mpsc::TryRecvError::Disconnected) => self.pending = None,
            }
        }
    }

    fn is_computing(&self) -> bool {
        #[cfg(not(target_arch = "wasm32"))]
        return self.pending.is_some();
        #[cfg(target_arch = "wasm32")]
        false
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

    fn top_bar(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        ui.horizontal_wrapped(|ui| {
            ui.heading(RichText::new("rins-explorer").strong());
            ui.separator();
            if ui
                .button("Open…")
                .on_hover_text("Open a scenario file (TOML, the same the command line reads).")
                .clicked()
            {
                self.files.open(&ctx);
            }
            if ui.button("Save…").on_hover_text("Save the scenario as TOML.").clicked() {
                let name = format!("{}.toml", file_stem(&self.scenario.name));
                self.files.save(
                    &name,
                    "application/toml",
                    "scenario",
                    self.scenario.to_toml_string().into_bytes(),
                );
            }
            if ui
                .button("Export CSV…")
                .on_hover_text("The plotted time series: t, ε^n, ∫ε^n dt, φ, δv, position error (SI units, rad).")
                .clicked()
            {
                if let Some(run) = &self.run {
                    let mut bytes = Vec::new();
                    match crate::report::write_csv(&mut bytes, &run.input, &run.output) {
                        Ok(()) => {
                            let name = format!("{}.csv", file_stem(&self.scenario.name));
                            self.files.save(&name, "text/csv", "time series (CSV)", bytes);
                        }
                        Err(e) => {
                            self.notice = Some(Notice::error(format!("cannot write the CSV: {e}")))
                        }
                    }
                }
            }
            if ui
                .button("Export PNG…")
                .on_hover_text("An image of the whole window.")
                .clicked()
            {
                let tx = self.screenshot_tx.clone();
                let repaint = ctx.clone();
                ctx.request_screenshot(move |image| {
                    let _ = tx.send(image);
                    repaint.request_repaint();
                });
            }
            // In the same row while it fits (the layout does not move when a notice comes),
            // wrapped onto the next rows where it does not: a phone reads all of it.
            if let Some(n) = &self.notice {
                ui.separator();
                let color = match n.kind() {
                    NoticeKind::Error => ui.visuals().error_fg_color,
                    NoticeKind::Info => Color32::from_rgb(140, 200, 140),
                };
                let text = n.text().to_owned();
                if ui.small_button("x").on_hover_text("Dismiss").clicked() {
                    self.notice = None;
                }
                ui.add(egui::Label::new(RichText::new(text).color(color)).wrap());
            }
        });
    }

    fn time_bar(&mut self, ui: &mut egui::Ui, narrow: bool) {
        let mut recompute = false;
        if narrow {
            // A phone: the buttons on one (wrapped) row, the slider on its own.
            ui.horizontal_wrapped(|ui| {
                self.time_buttons(ui);
                recompute |= self.time_extras(ui);
            });
            ui.horizontal(|ui| {
                let time_label = ui.label("time t");
                self.time_slider(ui, time_label.id);
            });
        } else {
            ui.horizontal(|ui| {
                self.time_buttons(ui);
                let time_label = ui.label("time t");
                // The slider takes the width the other items leave: the trailing items are
                // laid out first, right to left, and the slider fills the rest (issue 10.6).
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    recompute |= self.time_extras(ui);
                    ui.separator();
                    ui.with_layout(egui::Layout::left_to_right(egui::Align::Center), |ui| {
                        self.time_slider(ui, time_label.id);
                    });
                });
            });
        }
        if recompute {
            let ctx = ui.ctx().clone();
            self.recompute(&ctx);
        }
    }

    /// Play or pause, restart, speed.
    fn time_buttons(&mut self, ui: &mut egui::Ui) {
        let label = if self.playing { "Pause" } else { "Play" };
        if ui
            .button(label)
            .on_hover_text("Play or pause the gimbal motion.")
            .clicked()
        {
            self.playing = !self.playing;
        }
        if ui
            .button("Restart")
            .on_hover_text("Back to t = 0")
            .clicked()
        {
            self.set_time_s(0.0);
        }
        let speed_label = ui.label("speed");
        egui::ComboBox::from_id_salt("speed")
            .selected_text(format!("{}×", self.view.speed))
            .width(80.0)
            .show_ui(ui, |ui| {
                for s in SPEEDS {
                    ui.selectable_value(&mut self.view.speed, s, format!("{s}×"));
                }
            })
            .response
            .labelled_by(speed_label.id)
            .on_hover_text("Simulated seconds per second of wall-clock time.");
    }

    /// The "whole cycles" box and the gimbal angles; returns whether to recompute.
    fn time_extras(&mut self, ui: &mut egui::Ui) -> bool {
        // Sampling at cycle ends shows the trend only while it still resolves the Schuler
        // oscillation: a cycle of at most an eighth of its period.
        let enabled = self
            .run
            .as_ref()
            .is_some_and(|run| run.short_cycle_s.is_some());
        let r = ui
            .add_enabled(
                enabled,
                egui::Checkbox::new(&mut self.view.cycle_ends, "whole cycles"),
            )
            .on_hover_text(
                "Sample the hours plots only where the IMU is back at its start: the trend \
                 without the swing inside each cycle, which samples seconds to minutes apart \
                 draw as a band. Off: evenly spaced samples.",
            )
            .on_disabled_hover_text(
                "Only for schemes that come back to their start within an eighth of the \
                 Schuler period (about 10 min): sampled less often, the Schuler oscillation \
                 itself would alias.",
            );
        if let Some(run) = &self.run {
            let st = run.input.scheme.state_at(self.view.t_s);
            ui.monospace(format!(
                "α {:5.1}° β {:5.1}°",
                st.angles.outer_rad.to_degrees().rem_euclid(360.0),
                st.angles.inner_rad.to_degrees().rem_euclid(360.0)
            ))
            .on_hover_text(
                "Outer gimbal angle α (about U) and inner gimbal angle β (about L(α)·x), \
                 mod 360°.",
            );
        }
        r.changed()
    }

    /// The time slider, as wide as the space left.
    fn time_slider(&mut self, ui: &mut egui::Ui, label: egui::Id) {
        let duration_s = self.scenario.run.duration_h * S_PER_H;
        let mut t_h = self.view.t_s / S_PER_H;
        // The slider's own value box is about this wide.
        const VALUE_BOX_PX: f32 = 100.0;
        ui.spacing_mut().slider_width = (ui.available_width() - VALUE_BOX_PX).max(60.0);
        let slider = ui
            .add(
                egui::Slider::new(&mut t_h, 0.0..=duration_s / S_PER_H)
                    .suffix(" h")
                    .max_decimals(3),
            )
            .labelled_by(label)
            .on_hover_text("The time shown by the 3D view and the plot cursors (shared).");
        self.layout.time_slider_width = slider.rect.width();
        if slider.changed() {
            self.set_time_s(t_h * S_PER_H);
        }
    }

    fn view3d(&mut self, ui: &mut egui::Ui, height: f32) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("3D view").strong());
            ui.separator();
            let label = ui.label("exaggeration k").on_hover_text(
                "The gyro sensing axes are drawn as C_b^n·(e_i + k·row_i(ΔC)): an arcsecond is invisible at k = 1.",
            );
            ui.add(
                egui::Slider::new(&mut self.view.exaggeration, 1.0..=100_000.0)
                    .logarithmic(true)
                    .prefix("×"),
            )
            .labelled_by(label.id);
            if ui
                .button("Reset view")
                .on_hover_text(
                    "Back to the default camera and playback speed (double-click the view: \
                     the camera only).",
                )
                .clicked()
            {
                self.reset_view();
            }
            ui.weak("drag: orbit · wheel: zoom");
        });
        let size = egui::vec2(ui.available_width(), height.max(120.0));
        let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
        if response.dragged() {
            let d = response.drag_delta();
            self.view.camera.orbit(d.x, d.y);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.view.camera.zoom(scroll);
            }
        }
        if response.double_clicked() {
            self.view.camera = OrbitCamera::default();
        }
        let painter = ui.painter_at(rect);
        if !self.has_wgpu {
            painter.rect_filled(rect, 4.0, Color32::from_rgb(30, 30, 36));
            ui.put(
                rect,
                egui::Label::new(
                    RichText::new(
                        "The 3D view needs a GPU (wgpu) and none is available here.\nThe controls and plots still work.",
                    )
                    .size(16.0)
                    .color(Color32::from_rgb(230, 190, 120)),
                ),
            );
            return;
        }
        let Some(run) = &self.run else {
            return;
        };
        let aspect = rect.width() / rect.height().max(1.0);
        let snapshot = scene::build_scene(
            &run.input,
            self.view.t_s,
            self.view.exaggeration,
            &self.view.camera,
            aspect,
        );
        let ppp = ui.ctx().pixels_per_point();
        let size_px = [
            (rect.width() * ppp).round().max(1.0) as u32,
            (rect.height() * ppp).round().max(1.0) as u32,
        ];
        let view_proj = snapshot.frame.view_proj;
        painter.add(eframe::egui_wgpu::Callback::new_paint_callback(
            rect,
            render::SceneCallback {
                frame: Arc::new(snapshot.frame),
                size_px,
            },
        ));
        for label in &snapshot.labels {
            let p = label.position;
            let clip = view_proj * nalgebra::Vector4::new(p.x, p.y, p.z, 1.0);
            if clip.w <= 1e-3 {
                continue;
            }
            let (x, y) = (clip.x / clip.w, clip.y / clip.w);
            let pos = egui::pos2(
                rect.left() + (x + 1.0) * 0.5 * rect.width(),
                rect.top() + (1.0 - y) * 0.5 * rect.height(),
            );
            let [r, g, b, _] = label.color.map(|c| (c * 255.0).round() as u8);
            // A gyro axis ends next to its body axis (the error is exaggerated, not large):
            // its label goes below the tip, the body axis's above, so the two do not overlap.
            let (anchor, offset) = if label.text.starts_with("gyro") {
                (egui::Align2::LEFT_TOP, egui::vec2(4.0, 2.0))
            } else {
                (egui::Align2::LEFT_BOTTOM, egui::vec2(4.0, -2.0))
            };
            painter.text(
                pos + offset,
                anchor,
                &label.text,
                egui::FontId::proportional(13.0),
                Color32::from_rgb(r, g, b),
            );
        }
        painter.text(
            rect.left_bottom() + egui::vec2(8.0, -8.0),
            egui::Align2::LEFT_BOTTOM,
            format!(
                "body axes x_b y_b z_b (red, green, blue) · gyro sensing axes, mounting errors ×{:.0} · t = {:.3} h",
                self.view.exaggeration,
                self.view.t_s / S_PER_H
            ),
            egui::FontId::proportional(12.0),
            Color32::from_gray(170),
        );
    }

    /// The scenario controls; an edit recomputes and keeps the lesson open (its text then
    /// shows "modified" and a way back).
    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        if controls::controls_ui(ui, &mut self.scenario, &mut self.controls) {
            let ctx = ui.ctx().clone();
            self.recompute(&ctx);
        }
    }

    /// The tabs of the one side panel of [`LayoutMode::Medium`].
    fn side_tabs(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.selectable_value(
                &mut self.side_tab,
                SideTab::Scenario,
                RichText::new("Scenario").heading(),
            );
            ui.selectable_value(
                &mut self.side_tab,
                SideTab::Lessons,
                RichText::new("Lessons").heading(),
            )
            .on_hover_text("The lessons and the readout of the numbers.");
        });
    }

    /// The 3D view and the plots; `one_column` for a phone (fixed heights, scrolled).
    fn center(&mut self, ui: &mut egui::Ui, one_column: bool) {
        if self.design_ui(ui) {
            return;
        }
        let height = if one_column {
            260.0
        } else {
            (ui.available_height() * 0.42).max(160.0)
        };
        self.view3d(ui, height);
        ui.add_space(4.0);
        let duration_s = self.scenario.run.duration_h * S_PER_H;
        // The eps plot follows the cursor again on Play or when its window moved.
        let follow =
            self.playing || self.eps_window_start_s.to_bits() != self.eps_start_drawn_s.to_bits();
        self.eps_start_drawn_s = self.eps_window_start_s;
        let top = ui.cursor().top();
        let outcome = plots::plots_ui(
            ui,
            &self.plotted,
            self.view.t_s,
            duration_s,
            follow,
            one_column,
        );
        self.layout.plots = egui::Rect::from_min_max(
            egui::pos2(ui.min_rect().left(), top),
            ui.min_rect().right_bottom(),
        );
        self.layout.eps_detached = outcome.eps_detached;
        if outcome.follow_requested {
            // A NaN never equals the drawn window: the next frame follows.
            self.eps_start_drawn_s = f64::NAN;
            ui.ctx().request_repaint();
        }
        if let Some(t) = outcome.clicked_s {
            self.set_time_s(t);
        }
    }

    /// Back to the default camera and playback speed.
    pub fn reset_view(&mut self) {
        let default = ViewState::default();
        self.view.camera = default.camera;
        self.view.speed = default.speed;
    }

    /// The lessons, the open one's text, and the readout; `heading` where no tab or header
    /// already names it.
    fn lesson_panel(&mut self, ui: &mut egui::Ui, heading: bool) {
        let ctx = ui.ctx().clone();
        if heading {
            ui.heading("Lessons");
        }
        ui.weak("Each loads a scenario that shows one result of the paper.");
        let mut chosen = None;
        let open = self.view.lesson.as_deref().and_then(lessons::index_of);
        for (i, lesson) in lessons::LESSONS.iter().enumerate() {
            let selected = open == Some(i);
            if ui.selectable_label(selected, lesson.title).clicked() {
                chosen = Some(i);
            }
        }
        if let Some((i, lesson)) = open.and_then(|i| lessons::LESSONS.get(i).map(|l| (i, l))) {
            ui.separator();
            ui.label(RichText::new(lesson.title).strong());
            if self.lesson_modified() {
                ui.horizontal_wrapped(|ui| {
                    ui.label(
                        RichText::new("modified")
                            .color(Color32::from_rgb(230, 190, 120))
                            .strong(),
                    )
                    .on_hover_text(
                        "The controls differ from the lesson's scenario: the numbers of the text \
                         are the lesson's, not the screen's.",
                    );
                    if ui
                        .button("back to the lesson's values")
                        .on_hover_text("Reload the lesson's scenario.")
                        .clicked()
                    {
                        chosen = Some(i);
                    }
                });
            }
            // The theme's code background, so the equation reads in light and dark mode alike.
            egui::Frame::new()
                .fill(ui.visuals().code_bg_color)
                .inner_margin(6.0)
                .corner_radius(4.0)
                .show(ui, |ui| {
                    // Wrapped: a long equation must not widen the panel.
                    ui.add(
                        egui::Label::new(RichText::new(lesson.equation).monospace().strong())
                            .wrap(),
                    );
                });
            ui.label(lesson.text);
        }
        if let Some(i) = chosen {
            self.open_lesson(&ctx, i);
        }
        ui.separator();
        self.readout(ui);
    }

    fn readout(&self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Readout").strong());
        ui.weak("vectors are E N U; \" = arcsec");
        if let Some(e) = &self.run_error {
            ui.colored_label(ui.visuals().error_fg_color, e);
        }
        let Some(run) = &self.run else {
            return;
        };
        let out = &run.output;
        let a = ARCSEC_PER_RAD;
        // A name line above each value, not a grid: a grid's columns widen the panel when a
        // scheme adds rows with longer names or values.
        ui.vertical(|ui| {
            ui.label("period T");
            match out.rotation_period_s {
                Some(period_s) => {
                    ui.monospace(format!("{:.1} s ({} whole)", period_s, out.periods.len()))
                }
                None => ui.monospace("none: static IMU"),
            };
            ui.add_space(3.0);
            if let Some(p) = out.periods.get(0) {
                ui.label("∫ε^n dt, period 1")
                    .on_hover_text("E, N, U, arcsec");
                ui.monospace(format!(
                    "{:+.4} {:+.4} {:+.4} \"",
                    p.x * a,
                    p.y * a,
                    p.z * a
                ));
                ui.add_space(3.0);
            }
            // A scheme back at its start only every few periods: each period of the cycle,
            // and the cycle, so that the readout tells the same story as the period plot.
            let cycle = run.cycle_periods.unwrap_or(1);
            if cycle > 1 && out.periods.len() >= cycle {
                let mut sum = nalgebra::Vector3::zeros();
                for k in 1..cycle {
                    if let Some(p) = out.periods.get(k) {
                        ui.label(format!("∫ε^n dt, period {}", k + 1))
                            .on_hover_text("E, N, U, arcsec");
                        ui.monospace(format!(
                            "{:+.4} {:+.4} {:+.4} \"",
                            p.x * a,
                            p.y * a,
                            p.z * a
                        ));
                        ui.add_space(3.0);
                    }
                }
                for k in 0..cycle {
                    sum += out.periods.get(k).unwrap_or_else(nalgebra::Vector3::zeros);
                }
                ui.label(format!("per cycle ({cycle} periods)"))
                    .on_hover_text(
                        "The scheme is back at its start only after this many periods: \
                         ∫ε^n dt over one cycle, E, N, U, arcsec",
                    );
                ui.monospace(format!(
                    "{:+.4} {:+.4} {:+.4} \"",
                    sum.x * a,
                    sum.y * a,
                    sum.z * a
                ));
                ui.add_space(3.0);
            }
            if let Some(c) = out.closed_form_period_rad {
                ui.label("eq. (17)")
                    .on_hover_text("closed form, E, N, U, arcsec");
                ui.monospace(format!(
                    "{:+.4} {:+.4} {:+.4} \"",
                    c.x * a,
                    c.y * a,
                    c.z * a
                ));
                ui.add_space(3.0);
            }
            let (whole, at_whole) = run.whole_cycles;
            // Only where the run ends inside a period: otherwise it is the end value.
            let whole_end_s = whole as f64 * out.period_s;
            let inside = run.input.duration_s - whole_end_s > 1e-9 * run.input.duration_s;
            if whole > 0 && out.period_s > 0.0 && inside {
                let v = at_whole * a;
                ui.label(format!(
                    "∫ε^n dt, {:.1} h",
                    whole as f64 * out.period_s / S_PER_H
                ))
                .on_hover_text(format!(
                    "At the end of the last whole cycle ({whole} periods): without the \
                         swing inside an unfinished period. E, N, U, arcsec"
                ));
                ui.monospace(format!("{:+.1} {:+.1} {:+.1} \"", v.x, v.y, v.z));
                ui.add_space(3.0);
            }
            let f = &out.final_sample;
            let acc = f.state.eps_integral_n * a;
            ui.label(format!("∫ε^n dt, {:.0} h (end)", f.t_s / S_PER_H))
                .on_hover_text(
                    "The paper's accumulated error angle at the end of the run, E, N, U, \
                         arcsec (may fall inside a period)",
                );
            ui.monospace(format!("{:+.1} {:+.1} {:+.1} \"", acc.x, acc.y, acc.z));
            ui.add_space(3.0);
            ui.label("  = U in degrees");
            ui.monospace(format!("{:+.4}°", acc.z / 3600.0));
            ui.add_space(3.0);
            let phi = f.state.phi_n * a;
            ui.label(format!("φ at {:.0} h", f.t_s / S_PER_H))
                .on_hover_text(
                    "The navigation attitude error, E, N, U, arcsec (grows like −∫ε^n dt)",
                );
            ui.monospace(format!("{:+.1} {:+.1} {:+.1} \"", phi.x, phi.y, phi.z));
            ui.add_space(3.0);
            ui.label("position error");
            ui.monospace(format!(
                "{:.1} m = {:.3} nmi",
                f.position_error_m,
                f.position_error_m / M_PER_NMI
            ));
            ui.add_space(3.0);
        });
        if self.is_computing() {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label("computing…");
            });
        }
    }
}

fn file_stem(name: &str) -> String {
    let stem: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let stem = stem.trim_matches('_');
    if stem.is_empty() {
        "scenario".to_owned()
    } else {
        stem.chars().take(60).collect()
    }
}

fn encode_png(image: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let rgba: Vec<u8> = image.pixels.iter().flat_map(|p| p.to_array()).collect();
    let buffer = image::RgbaImage::from_raw(w as u32, h as u32, rgba)
        .ok_or_else(|| "the screenshot has the wrong size".to_owned())?;
    let mut png = Vec::new();
    buffer
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| e.to_string())?;
    Ok(png)
}

impl eframe::App for RinsApp {
    /// On the web this timer is what saves: eframe 0.37 registers its save-on-close for the
    /// event name "onbeforeunload", which `addEventListener` never delivers. A short interval
    /// keeps a change that is followed by closing the tab.
    #[cfg(target_arch = "wasm32")]
    fn auto_save_interval(&self) -> std::time::Duration {
        std::time::Duration::from_secs(1)
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.poll(&ctx);
        self.advance_time(&ctx);
        if self.is_computing() {
            ctx.request_repaint();
        }

        let mode = LayoutMode::for_width(ui.max_rect().width());
        self.layout.mode = mode;
        self.layout.window = ui.max_rect();

        egui::Panel::top("top_bar").show(ui, |ui| {
            ui.add_space(2.0);
            self.top_bar(ui);
            ui.add_space(2.0);
        });
        // Before the side panels, so that the time bar spans the whole window.
        egui::Panel::bottom("time_bar").show(ui, |ui| {
            ui.add_space(3.0);
            self.time_bar(ui, mode == LayoutMode::Narrow);
            ui.add_space(3.0);
        });
        match mode {
            LayoutMode::Wide => {
                let left = egui::Panel::left("controls")
                    .resizable(true)
                    .default_size(CONTROLS_WIDTH_PX)
                    .min_size(280.0)
                    .show(ui, |ui| {
                        // Full width, not the content's: the panel keeps its width whatever
                        // the scenario shows (issue 10.5).
                        egui::ScrollArea::vertical()
                            .auto_shrink([false, true])
                            .show(ui, |ui| {
                                ui.add_space(4.0);
                                ui.heading("Scenario");
                                self.controls_ui(ui);
                            });
                    });
                self.layout.controls_width = left.response.rect.width();
                // The design views need the width: the lessons step aside while one is open.
                let mut lessons_shown = self.design.tab() == design::DesignTab::Run;
                let right = egui::Panel::right("lessons")
                    .resizable(true)
                    .default_size(LESSONS_WIDTH_PX)
                    .min_size(240.0)
                    .show_collapsible(ui, &mut lessons_shown, |ui| {
                        egui::ScrollArea::vertical().show(ui, |ui| {
                            ui.add_space(4.0);
                            self.lesson_panel(ui, true);
                        });
                    });
                if let Some(right) = right {
                    self.layout.lessons_width = right.response.rect.width();
                }
                egui::CentralPanel::default_margins().show(ui, |ui| self.center(ui, false));
            }
            LayoutMode::Medium => {
                // One side panel, the scenario or the lessons: both beside the view and plots
                // leave the plots too narrow to read below this width.
                let side = egui::Panel::left("side")
                    .resizable(true)
                    .default_size(LESSONS_WIDTH_PX)
                    .min_size(260.0)
                    .show(ui, |ui| {
                        ui.add_space(4.0);
                        self.side_tabs(ui);
                        ui.separator();
                        egui::ScrollArea::vertical().show(ui, |ui| match self.side_tab {
                            SideTab::Scenario => self.controls_ui(ui),
                            SideTab::Lessons => self.lesson_panel(ui, false),
                        });
                    });
                match self.side_tab {
                    SideTab::Scenario => self.layout.controls_width = side.response.rect.width(),
                    SideTab::Lessons => self.layout.lessons_width = side.response.rect.width(),
                }
                egui::CentralPanel::default_margins().show(ui, |ui| self.center(ui, false));
            }
            LayoutMode::Narrow => {
                // A phone: one column, everything reachable by scrolling.
                egui::CentralPanel::default_margins().show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        egui::CollapsingHeader::new(RichText::new("Lessons and readout").heading())
                            .default_open(self.view.lesson.is_some())
                            .show(ui, |ui| self.lesson_panel(ui, false));
                        egui::CollapsingHeader::new(RichText::new("Scenario").heading())
                            .default_open(false)
                            .show(ui, |ui| self.controls_ui(ui));
                        ui.separator();
                        self.center(ui, true);
                    });
                });
                self.layout.controls_width = self.layout.window.width();
                self.layout.lessons_width = self.layout.window.width();
            }
        }
        self.files.show(&ctx);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, STORAGE_SCENARIO, &self.scenario.to_toml_string());
        eframe::set_value(storage, STORAGE_VIEW, &self.view);
    }
}

/// Opens the desktop window.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native() -> Result<(), String> {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("rins-explorer: gyro mounting errors in a rotating INS")
            .with_inner_size([1600.0, 1000.0])
            .with_min_inner_size([1000.0, 640.0]),
        renderer: eframe::Renderer::Wgpu,
        // The 3D view's blit pipeline is built for egui's pass without MSAA or depth.
        multisampling: 0,
        depth_buffer: 0,
        ..Default::default()
    };
    eframe::run_native(
        "rins-explorer",
        options,
        Box::new(|cc| {
            if cc.wgpu_render_state.is_none() {
                return Err("no wgpu render state: this machine has no usable GPU adapter".into());
            }
            Ok(Box::new(RinsApp::new(cc, Startup::default())))
        }),
    )
    .map_err(|e| {
        // Say which of the two usual causes it is: no display at all, or no GPU adapter.
        let hint = match &e {
            eframe::Error::Winit(_) | eframe::Error::WinitEventLoop(_) => {
                "is there a display? Set DISPLAY or WAYLAND_DISPLAY, or run under Xvfb"
            }
            _ => {
                "is there a usable GPU adapter? rins-explorer needs Vulkan, Metal, DirectX 12 or OpenGL through wgpu; on Linux try installing mesa-vulkan-drivers"
            }
        };
        format!("{e}\n  {hint}")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_good_stored_view_is_kept_as_it_is() {
        let view = ViewState {
            speed: 1000.0,
            t_s: 5.0,
            lesson: Some(lessons::LESSONS[2].id().to_owned()),
            ..Default::default()
        };
        assert_eq!(view.clone().validated(), (view, vec![]));
    }

    #[test]
    fn garbage_in_the_stored_view_is_replaced_by_the_defaults() {
        // Issue 10.16: a NaN camera drew a black view, speed -1 showed "-1x".
        let mut view = ViewState {
            speed: -1.0,
            exaggeration: f64::INFINITY,
            t_s: f64::NAN,
            lesson: Some("no-such-lesson".into()),
            ..Default::default()
        };
        view.camera.yaw_rad = f32::NAN;
        let (fixed, replaced) = view.validated();
        assert_eq!(
            replaced,
            vec!["camera", "exaggeration", "speed", "time", "lesson"]
        );
        let default = ViewState::default();
        assert_eq!(fixed.camera, default.camera);
        assert_eq!(fixed.speed, default.speed);
        assert_eq!(fixed.exaggeration, default.exaggeration);
        assert_eq!(fixed.t_s, 0.0);
        assert_eq!(fixed.lesson, None);

        for speed in [0.0, 7.0, f64::NAN, 1e300] {
            let view = ViewState {
                speed,
                ..Default::default()
            };
            assert_eq!(view.validated().1, vec!["speed"], "{speed}");
        }
        let mut far = ViewState::default();
        far.camera.distance = 1e9;
        assert_eq!(far.validated().1, vec!["camera"]);
    }

    #[test]
    fn stored_views_of_the_older_layout_read_as_the_default() {
        // The view once stored the lesson as an index: such a view must still load.
        let view: ViewState =
            serde_json::from_str(r#"{"speed": 10.0, "lesson": 3}"#).unwrap_or_default();
        assert_eq!(view.validated().1, Vec::<&str>::new());
    }
}
