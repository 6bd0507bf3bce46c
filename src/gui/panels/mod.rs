//! The window's layout: which panels a window of a given width gets (both side panels, one
//! with tabs, or one scrolled column), and where the last frame put them. Each panel's
//! contents are in its own file.

mod center;
mod figures_menu;
mod lesson_panel;
mod present;
mod readout;
mod run_status;
mod time_bar;
mod top_bar;
mod view3d;

use super::action::Actions;
use super::controls::{self, ControlsState};
use super::design::{DesignTab, DesignViews};
use super::notice::Notice;
use super::plots::PlotCell;
use super::state::{CameraState, LessonState, Playback, Presenting, Session};
use eframe::egui::{self, RichText};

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

/// Which side panel [`LayoutMode::Medium`] shows. A start shows the lessons: a teacher
/// projecting at 1280x720 (issue 16) starts on the lesson's text and readout, not on the
/// scenario's controls that hid them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum SideTab {
    Scenario,
    #[default]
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
    /// While presenting: the open lesson's title, equation and text.
    pub lesson_text: egui::Rect,
    /// While presenting: the part of the lesson column on screen (its scroll area's clip).
    pub lesson_clip: egui::Rect,
    /// While presenting: all the lesson column holds, the text and the readout (it fits when
    /// [`Self::lesson_clip`] contains it).
    pub lesson_column: egui::Rect,
    /// The 3D view.
    pub view3d: egui::Rect,
    /// The central panel (the 3D view and the plots, or a design view).
    pub center: egui::Rect,
    /// Each plot's cell, its legend and the plot with its axes: the `eps^n`, period, angle
    /// and position plots.
    pub plot_cells: [PlotCell; 4],
    /// How far the narrow layout's column is scrolled down, points (0 in the other layouts).
    pub column_scroll: f32,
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
            lesson_text: egui::Rect::NOTHING,
            lesson_clip: egui::Rect::NOTHING,
            lesson_column: egui::Rect::NOTHING,
            view3d: egui::Rect::NOTHING,
            center: egui::Rect::NOTHING,
            plot_cells: [PlotCell::default(); 4],
            column_scroll: 0.0,
        }
    }
}

/// What the panels keep between frames: where they went, and the medium layout's tab.
#[derive(Clone, Copy, Debug, Default)]
pub struct PanelsState {
    layout: Layout,
    side_tab: SideTab,
}

impl PanelsState {
    /// Where the last frame put the panels.
    pub fn layout(&self) -> Layout {
        self.layout
    }
}

/// What the panels draw, each piece borrowed as its panel needs it (the app's state stays
/// with its owners; the panels say what crosses pieces in `actions`).
pub struct Pieces<'a> {
    /// The scenario and its run (the controls edit the scenario through it).
    pub session: &'a mut Session,
    /// The time and its playback.
    pub playback: &'a mut Playback,
    /// The 3D view's camera.
    pub camera: &'a mut CameraState,
    /// The open lesson.
    pub lesson: &'a LessonState,
    /// The presenting mode (its scenario window is the panels' to open and close).
    pub presenting: &'a mut Presenting,
    /// The scenario controls' refusals.
    pub controls: &'a mut ControlsState,
    /// The design views.
    pub design: &'a mut DesignViews,
    /// The notice of the top bar.
    pub notice: Option<&'a Notice>,
    /// Where the panels go.
    pub panels: &'a mut PanelsState,
    /// Whether the 3D view has wgpu to draw with.
    pub has_wgpu: bool,
    /// What the user asked this frame.
    pub actions: &'a mut Actions,
}

/// Lays out the window's panels for its width and draws them.
pub fn show(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    let mode = LayoutMode::for_width(ui.max_rect().width());
    p.panels.layout.mode = mode;
    p.panels.layout.window = ui.max_rect();
    if p.presenting.is_on() {
        present::present(ui, p);
        return;
    }

    egui::Panel::top("top_bar").show(ui, |ui| {
        ui.add_space(2.0);
        top_bar::top_bar(ui, p.notice, p.actions);
        ui.add_space(2.0);
    });
    // Before the side panels, so that the time bar spans the whole window.
    egui::Panel::bottom("time_bar").show(ui, |ui| {
        ui.add_space(3.0);
        time_bar::time_bar(ui, p, mode == LayoutMode::Narrow);
        ui.add_space(3.0);
    });
    match mode {
        LayoutMode::Wide => wide_panels(ui, p),
        LayoutMode::Medium => medium_panels(ui, p),
        LayoutMode::Narrow => narrow_column(ui, p),
    }
}

/// Scenario | view and plots | lessons (the lessons step aside for a design view).
fn wide_panels(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    let left = egui::Panel::left("controls")
        .resizable(true)
        .default_size(CONTROLS_WIDTH_PX)
        .min_size(280.0)
        .show(ui, |ui| {
            // Full width, not the content's: the panel keeps its width whatever the
            // scenario shows (issue 10.5).
            egui::ScrollArea::vertical()
                .auto_shrink([false, true])
                .show(ui, |ui| {
                    ui.add_space(4.0);
                    ui.heading("Scenario");
                    controls_ui(ui, p);
                });
        });
    p.panels.layout.controls_width = left.response.rect.width();
    // The design views need the width: the lessons step aside while one is open.
    let mut lessons_shown = p.design.tab() == DesignTab::Run;
    let right = egui::Panel::right("lessons")
        .resizable(true)
        .default_size(LESSONS_WIDTH_PX)
        .min_size(240.0)
        .show_collapsible(ui, &mut lessons_shown, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.add_space(4.0);
                lesson_panel::lesson_panel(ui, p, true);
            });
        });
    if let Some(right) = right {
        p.panels.layout.lessons_width = right.response.rect.width();
    }
    egui::CentralPanel::default_margins().show(ui, |ui| center::center(ui, p, false));
}

/// One side panel, the scenario or the lessons, beside the view and plots: both leave the
/// plots too narrow to read below [`LayoutMode::WIDE_MIN_PX`].
fn medium_panels(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    let side = egui::Panel::left("side")
        .resizable(true)
        .default_size(LESSONS_WIDTH_PX)
        .min_size(260.0)
        .show(ui, |ui| {
            ui.add_space(4.0);
            side_tabs(ui, &mut p.panels.side_tab);
            ui.separator();
            // A scroll offset per tab: one shared offset opened the lessons as far down as
            // the scenario had been scrolled, the first lessons above the panel.
            let salt = match p.panels.side_tab {
                SideTab::Scenario => "side_scenario_scroll",
                SideTab::Lessons => "side_lessons_scroll",
            };
            egui::ScrollArea::vertical()
                .id_salt(salt)
                .show(ui, |ui| match p.panels.side_tab {
                    SideTab::Scenario => controls_ui(ui, p),
                    SideTab::Lessons => lesson_panel::lesson_panel(ui, p, false),
                });
        });
    let width = side.response.rect.width();
    match p.panels.side_tab {
        SideTab::Scenario => p.panels.layout.controls_width = width,
        SideTab::Lessons => p.panels.layout.lessons_width = width,
    }
    egui::CentralPanel::default_margins().show(ui, |ui| center::center(ui, p, false));
}

/// A phone: one column, everything reachable by scrolling.
fn narrow_column(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    egui::CentralPanel::default_margins().show(ui, |ui| {
        let area = egui::ScrollArea::vertical();
        let column = crate::gui::touch::flick_scroll(ui, area, |ui| {
            egui::CollapsingHeader::new(RichText::new("Lessons and readout").heading())
                .default_open(p.lesson.index().is_some())
                .show(ui, |ui| lesson_panel::lesson_panel(ui, p, false));
            egui::CollapsingHeader::new(RichText::new("Scenario").heading())
                .default_open(false)
                .show(ui, |ui| controls_ui(ui, p));
            ui.separator();
            center::center(ui, p, true);
        });
        p.panels.layout.column_scroll = column.state.clamped_offset().y;
    });
    let width = p.panels.layout.window.width();
    p.panels.layout.controls_width = width;
    p.panels.layout.lessons_width = width;
}

/// The scenario controls; an edit makes the run stale (the app recomputes it at the end of
/// the frame) and keeps the lesson open (its text then shows "modified" and a way back).
fn controls_ui(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    let controls = &mut *p.controls;
    p.session
        .edit(|scenario| controls::controls_ui(ui, scenario, controls));
}

/// The tabs of the one side panel of [`LayoutMode::Medium`].
fn side_tabs(ui: &mut egui::Ui, side_tab: &mut SideTab) {
    ui.horizontal(|ui| {
        ui.selectable_value(
            side_tab,
            SideTab::Scenario,
            RichText::new("Scenario").heading(),
        );
        ui.selectable_value(
            side_tab,
            SideTab::Lessons,
            RichText::new("Lessons").heading(),
        )
        .on_hover_text("The lessons and the readout of the numbers.");
    });
}
