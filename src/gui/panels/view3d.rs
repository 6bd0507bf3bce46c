//! The 3D view panel: its exaggeration slider, the camera's mouse handling, the paint callback
//! of the renderer and the labels drawn over it.

use super::super::model::S_PER_H;
use super::super::scene::{self, OrbitCamera};
use super::super::{render, RinsApp};
use eframe::egui::{self, Color32, RichText};
use std::sync::Arc;

impl RinsApp {
    /// The 3D view, `height` points tall (at least 120).
    pub(super) fn view3d(&mut self, ui: &mut egui::Ui, height: f32) {
        self.view3d_toolbar(ui);
        let size = egui::vec2(ui.available_width(), height.max(120.0));
        let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
        self.camera_input(ui, &response);
        let painter = ui.painter_at(rect);
        if !self.has_wgpu {
            no_gpu_notice(ui, &painter, rect);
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
        scene_labels(&painter, rect, &view_proj, &snapshot.labels);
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

    /// The line above the 3D view: the exaggeration slider and the reset button.
    fn view3d_toolbar(&mut self, ui: &mut egui::Ui) {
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
    }

    /// The camera's mouse handling on the view: drag to orbit, wheel to zoom, double-click to
    /// reset.
    fn camera_input(&mut self, ui: &egui::Ui, response: &egui::Response) {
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
        ),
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
    for label in labels {
        let size = [rect.width(), rect.height()];
        let Some([x, y]) = scene::project_to_viewport(view_proj, label.position, size) else {
            continue;
        };
        let pos = rect.left_top() + egui::vec2(x, y);
        let [r, g, b, _] = label.color.map(|c| (c * 255.0).round() as u8);
        let (anchor, offset) = match label.placement {
            scene::LabelPlacement::Below => (egui::Align2::LEFT_TOP, egui::vec2(4.0, 2.0)),
            scene::LabelPlacement::Above => (egui::Align2::LEFT_BOTTOM, egui::vec2(4.0, -2.0)),
        };
        painter.text(
            pos + offset,
            anchor,
            &label.text,
            egui::FontId::proportional(13.0),
            Color32::from_rgb(r, g, b),
        );
    }
}
