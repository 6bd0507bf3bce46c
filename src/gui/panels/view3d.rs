//! The 3D view panel: its exaggeration slider, the camera's mouse handling, the paint callback
//! of the renderer and the labels drawn over it.

use super::super::action::Action;
use super::super::model::S_PER_H;
use super::super::render;
use super::super::scene;
use super::super::state::exaggeration_range;
use super::Pieces;
use crate::gui::label_layout::{place_labels, LabelRequest};
use eframe::egui::{self, Color32, RichText};
use std::sync::Arc;

/// The 3D view, `height` points tall (at least 120).
pub(super) fn view3d(ui: &mut egui::Ui, p: &mut Pieces<'_>, height: f32) {
    view3d_toolbar(ui, p);
    let size = egui::vec2(ui.available_width(), height.max(120.0));
    let rect = ui.allocate_exact_size(size, egui::Sense::hover()).0;
    p.panels.layout.view3d = rect;
    let id = ui.scope_id().with("view3d");
    let gestures = crate::gui::touch::takes_gestures(ui, id, rect);
    let sense = if gestures {
        egui::Sense::click_and_drag()
    } else {
        egui::Sense::click()
    };
    let response = ui.interact(rect, id, sense);
    camera_input(ui, &response, p, gestures);
    let painter = ui.painter_at(rect);
    if !p.has_wgpu {
        no_gpu_notice(ui, &painter, rect);
        return;
    }
    // The input, not the run: a run still computing has the scheme's motion already.
    let Some(input) = p.session.input() else {
        return;
    };
    let t_s = p.playback.t_s();
    let exaggeration = p.camera.exaggeration();
    let aspect = rect.width() / rect.height().max(1.0);
    let snapshot = scene::build_scene(input, t_s, exaggeration, p.camera.camera(), aspect);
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
    scene_labels(&painter, rect, &view_proj, &snapshot.labels);
    painter.text(
        rect.left_bottom() + egui::vec2(8.0, -8.0),
        egui::Align2::LEFT_BOTTOM,
        format!(
            "body axes x_b y_b z_b (red, green, blue) · gyro sensing axes, mounting errors ×{:.0} · t = {:.3} h",
            exaggeration,
            t_s / S_PER_H
        ),
        egui::FontId::proportional(12.0),
        Color32::from_gray(170),
    );
}

/// The line above the 3D view: the exaggeration slider and the reset button.
fn view3d_toolbar(ui: &mut egui::Ui, p: &mut Pieces<'_>) {
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("3D view").strong());
        ui.separator();
        let label = ui.label("exaggeration k").on_hover_text(
            "The gyro sensing axes are drawn as C_b^n·(e_i + k·row_i(ΔC)): an arcsecond is invisible at k = 1.",
        );
        let mut k = p.camera.exaggeration();
        ui.add(
            egui::Slider::new(&mut k, exaggeration_range())
                .logarithmic(true)
                .prefix("×"),
        )
        .labelled_by(label.id);
        p.camera.set_exaggeration(k);
        if ui
            .button("Reset view")
            .on_hover_text(
                "Back to the default camera and playback speed (double-click the view: \
                 the camera only).",
            )
            .clicked()
        {
            p.actions.push(Action::ResetView);
        }
        ui.weak(if ui.input(|i| i.has_touch_screen()) {
            "tap, then drag: orbit · pinch: zoom · double tap: reset"
        } else {
            "drag: orbit · wheel: zoom"
        });
    });
}

/// The camera's mouse handling on the view: drag to orbit, wheel (or pinch) to zoom,
/// double-click to reset; only the double-click unless the view takes `gestures` (a touch
/// screen's view before it is tapped: see [`crate::gui::touch`]).
fn camera_input(ui: &egui::Ui, response: &egui::Response, p: &mut Pieces<'_>, gestures: bool) {
    if response.dragged() {
        let d = response.drag_delta();
        p.camera.orbit(d.x, d.y);
    }
    if gestures && response.hovered() {
        let pinch = ui.input(|i| i.multi_touch().map_or(1.0, |t| t.zoom_delta));
        let scroll = ui.input(|i| i.smooth_scroll_delta.y) + pinch.ln() / 0.002;
        if scroll != 0.0 {
            p.camera.zoom(scroll);
        }
    }
    if response.double_clicked() || crate::gui::touch::double_tapped(ui.ctx(), response.rect) {
        p.camera.reset_camera();
    }
}

/// What shows in place of the 3D view without a GPU.
fn no_gpu_notice(ui: &mut egui::Ui, painter: &egui::Painter, rect: egui::Rect) {
    painter.rect_filled(rect, 4.0, Color32::from_rgb(30, 30, 36));
    ui.put(
        rect,
        egui::Label::new(
            RichText::new(
                "The 3D view needs a GPU (wgpu) and none is available here.\nThe controls and plots still work.",
            )
            .size(16.0)
            .color(Color32::from_rgb(230, 190, 120)),
        )
        // Not selectable: taps and drags go to the view under it.
        .selectable(false),
    );
}

/// The scene's labels over the view in `rect`, each at its point projected through
/// `view_proj`, beside it as its placement asks; points behind the camera are skipped.
fn scene_labels(
    painter: &egui::Painter,
    rect: egui::Rect,
    view_proj: &nalgebra::Matrix4<f32>,
    labels: &[scene::Label3d],
) {
    let size = [rect.width(), rect.height()];
    let font = egui::FontId::proportional(13.0);
    let mut requests = Vec::with_capacity(labels.len());
    let mut shown = Vec::with_capacity(labels.len());
    for label in labels {
        let Some([x, y]) = scene::project_to_viewport(view_proj, label.position, size) else {
            continue;
        };
        let [r, g, b, _] = label.color.map(|c| (c * 255.0).round() as u8);
        let color = Color32::from_rgb(r, g, b);
        let galley = painter.layout_no_wrap(label.text.clone(), font.clone(), color);
        requests.push(LabelRequest {
            anchor: rect.left_top() + egui::vec2(x, y),
            size: galley.size(),
            below: label.placement == scene::LabelPlacement::Below,
        });
        shown.push((galley, color));
    }
    // No label over another or cut by the view's edge; a moved one points back to its point.
    let placed = place_labels(&requests, rect);
    for ((galley, color), (request, place)) in shown.into_iter().zip(requests.iter().zip(placed)) {
        if place.moved {
            let end = place.rect.clamp(request.anchor);
            painter.line_segment(
                [request.anchor, end],
                egui::Stroke::new(1.0, color.gamma_multiply(0.6)),
            );
        }
        painter.galley(place.rect.min, galley, color);
    }
}
