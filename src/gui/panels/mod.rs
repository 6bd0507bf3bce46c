//! The window's layout: which panels a window of a given width gets (both side panels, one
//! with tabs, or one scrolled column), and where the last frame put them. Each panel's
//! contents are in its own file.

mod center;
mod lesson_panel;
mod readout;
mod time_bar;
mod top_bar;
mod view3d;

use super::{controls, design, RinsApp};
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

/// Which side panel [`LayoutMode::Medium`] shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) enum SideTab {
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

impl RinsApp {
    /// Lays out the window's panels for its width and draws them.
    pub(super) fn panels(&mut self, ui: &mut egui::Ui) {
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
            LayoutMode::Wide => self.wide_panels(ui),
            LayoutMode::Medium => self.medium_panels(ui),
            LayoutMode::Narrow => self.narrow_column(ui),
        }
    }

    /// Scenario | view and plots | lessons (the lessons step aside for a design view).
    fn wide_panels(&mut self, ui: &mut egui::Ui) {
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

    /// One side panel, the scenario or the lessons, beside the view and plots: both leave the
    /// plots too narrow to read below [`LayoutMode::WIDE_MIN_PX`].
    fn medium_panels(&mut self, ui: &mut egui::Ui) {
        let side = egui::Panel::left("side")
            .resizable(true)
            .default_size(LESSONS_WIDTH_PX)
            .min_size(260.0)
            .show(ui, |ui| {
                ui.add_space(4.0);
                self.side_tabs(ui);
                ui.separator();
                // A scroll offset per tab: one shared offset opened the lessons as far down as
                // the scenario had been scrolled, the first lessons above the panel.
                let salt = match self.side_tab {
                    SideTab::Scenario => "side_scenario_scroll",
                    SideTab::Lessons => "side_lessons_scroll",
                };
                egui::ScrollArea::vertical()
                    .id_salt(salt)
                    .show(ui, |ui| match self.side_tab {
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

    /// A phone: one column, everything reachable by scrolling.
    fn narrow_column(&mut self, ui: &mut egui::Ui) {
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
}
