//! Exporting the window as a PNG image (egui takes the screenshot a frame later, hence the
//! channel), and the file names the saved scenario and exports get.

use eframe::egui;
use std::sync::{mpsc, Arc};

/// The PNG export: screenshots requested from egui and received in a later frame.
pub(super) struct PngExport {
    tx: mpsc::Sender<Arc<egui::ColorImage>>,
    rx: mpsc::Receiver<Arc<egui::ColorImage>>,
}

impl Default for PngExport {
    fn default() -> Self {
        let (tx, rx) = mpsc::channel();
        Self { tx, rx }
    }
}

impl PngExport {
    /// The name the image is offered under.
    pub(super) const FILE_NAME: &'static str = "rins-explorer.png";

    /// Asks egui for an image of the whole window; [`PngExport::poll`] gets it.
    pub(super) fn request(&self, ctx: &egui::Context) {
        let tx = self.tx.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            let _ = tx.send(image);
            repaint.request_repaint();
        });
    }

    /// The PNG of the newest screenshot that came since the last call, if any.
    pub(super) fn poll(&self) -> Option<Result<Vec<u8>, String>> {
        self.rx.try_iter().last().map(|image| encode_png(&image))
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

/// A file name stem from a scenario's name: ASCII letters, digits, `-` and `_` kept, the rest
/// `_`, at most 60 characters, "scenario" when nothing is left.
pub(super) fn file_stem(name: &str) -> String {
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
