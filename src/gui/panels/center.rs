//! The central panel: a design view when one is open, else the 3D view above the four plots.

use super::super::action::Action;
use super::super::design::DesignTab;
use super::super::plots;
use super::{view3d, Pieces};
use eframe::egui;

/// The design views' tab strip, then the open design view, or the 3D view and the plots;
/// `one_column` for a phone (fixed heights, scrolled).
pub(super) fn center(ui: &mut egui::Ui, p: &mut Pieces<'_>, one_column: bool) {
    p.panels.layout.center = ui.max_rect();
    let strip_top = ui.cursor().top();
    p.design.tab_strip(ui);
    if p.design.tab() != DesignTab::Run {
        ui.separator();
        if let Some(action) = p.design.view_ui(ui, p.session.scenario()) {
            p.actions.push(Action::Design(action));
        }
    } else {
        let height = if one_column {
            260.0
        } else {
            (ui.available_height() * 0.42).max(160.0)
        };
        view3d::view3d(ui, p, height);
        ui.add_space(4.0);
        plots_ui(ui, p, one_column);
    }
    if one_column {
        room_below_the_tabs(ui, strip_top);
    }
}

/// In the phone's scrolled column, at least a screen's height from the tab strip's top (at
/// `strip_top`) to the end: a tab whose view is shorter (a job that has just started) would
/// otherwise end the column above where it was scrolled to, the scroll would jump back, and
/// the next tap would land on something else (issue 16).
fn room_below_the_tabs(ui: &mut egui::Ui, strip_top: f32) {
    let screen = ui.clip_rect().height();
    let used = ui.min_rect().bottom() - strip_top;
    if used < screen {
        ui.add_space(screen - used);
    }
}

/// The presenting mode's centre: the 3D view, `view_share` of the height, above the plots
/// (what a lesson talks about: no design views).
pub(super) fn view_and_plots(ui: &mut egui::Ui, p: &mut Pieces<'_>, view_share: f32) {
    p.panels.layout.center = ui.max_rect();
    view3d::view3d(ui, p, (ui.available_height() * view_share).max(140.0));
    ui.add_space(4.0);
    plots_ui(ui, p, false);
}

/// The four plots, their cursor at the current time; a click moves the time.
fn plots_ui(ui: &mut egui::Ui, p: &mut Pieces<'_>, one_column: bool) {
    // The eps plot follows the cursor again on Play or when its window moved.
    let follow = p.session.take_eps_follow(p.playback.is_playing());
    let top = ui.cursor().top();
    // The lesson's numbers on the plots while presenting its own scenario.
    let marks = match p.lesson.lesson() {
        Some(lesson) if p.presenting.is_on() && !p.lesson.is_modified(p.session.scenario()) => {
            plots::marks::lesson_marks(lesson, p.session.plotted())
        }
        _ => Vec::new(),
    };
    let outcome = plots::plots_ui(
        ui,
        p.session.plotted(),
        p.playback.t_s(),
        p.session.duration_s(),
        follow,
        one_column,
        &marks,
    );
    let layout = &mut p.panels.layout;
    layout.plots = egui::Rect::from_min_max(
        egui::pos2(ui.min_rect().left(), top),
        ui.min_rect().right_bottom(),
    );
    layout.eps_detached = outcome.eps_detached;
    layout.plot_cells = outcome.cells;
    if outcome.follow_requested {
        p.session.refollow_eps();
        ui.ctx().request_repaint();
    }
    if let Some(t) = outcome.clicked_s {
        p.actions.push(Action::SetTime(t));
    }
}
