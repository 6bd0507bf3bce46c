//! The theme: the user's choice of System, Light or Dark (stored with the view), and the app's
//! own colours made to read in either.
//!
//! egui's visuals say what "text" and "background" are; the app's own colours (a component's
//! hue, a scheme's, the time cursor's amber, the exact strapdown's near-white) were chosen on
//! the dark theme's near-black, and the light ones among them vanished on the light theme's
//! near-white (the web app followed the browser's theme). [`ink`] keeps a colour's hue and, on
//! a light theme, darkens it until it has [`MIN_CONTRAST`] against the background (WCAG's
//! contrast ratio); [`text_ink`] to [`MIN_TEXT_CONTRAST`] for words. On the dark theme a colour
//! is itself: the colours were picked there.

use eframe::egui::{self, Color32, ThemePreference};

/// The least contrast of a line, a bar or a mark against the background (WCAG 2's for
/// graphics).
pub const MIN_CONTRAST: f32 = 3.0;
/// The least contrast of text against the background (WCAG 2's AA for body text).
pub const MIN_TEXT_CONTRAST: f32 = 4.5;

/// The choices, in the chooser's order, with what each says on hover.
const CHOICES: [(ThemePreference, &str, &str); 3] = [
    (
        ThemePreference::System,
        "System",
        "Follow the system's (or the browser's) light or dark mode.",
    ),
    (
        ThemePreference::Light,
        "Light",
        "Dark text on a light background.",
    ),
    (
        ThemePreference::Dark,
        "Dark",
        "Light text on a dark background.",
    ),
];

/// The theme chooser: a "Theme" menu of System, Light and Dark, the current one selected; a
/// choice applies at once to the whole window (egui's theme preference, which the app stores
/// with its view). A menu, not three buttons in the row: the top bar keeps its width for the
/// notice, which a broken link's long one needs on one line at 1440 px.
pub fn chooser(ui: &mut egui::Ui) {
    let mut preference = ui.ctx().options(|o| o.theme_preference);
    ui.menu_button("Theme", |ui| {
        for (choice, text, hover) in CHOICES {
            if ui
                .selectable_value(&mut preference, choice, text)
                .on_hover_text(hover)
                .clicked()
            {
                ui.close();
            }
        }
    })
    .response
    .on_hover_text(format!(
        "The colours: {} now (System follows the system's or the browser's).",
        name(preference)
    ));
    if preference != ui.ctx().options(|o| o.theme_preference) {
        ui.ctx().set_theme(preference);
    }
}

/// The stored name of `preference`: `system`, `light` or `dark`.
pub fn name(preference: ThemePreference) -> &'static str {
    preference.name()
}

/// The preference a stored name means; `None` for any other text.
pub fn from_name(name: &str) -> Option<ThemePreference> {
    CHOICES
        .iter()
        .map(|c| c.0)
        .find(|choice| choice.name() == name)
}

/// WCAG's relative luminance of `c` (its alpha ignored), 0 (black) ..= 1 (white).
pub fn relative_luminance(c: Color32) -> f32 {
    let linear = |v: u8| {
        let v = f32::from(v) / 255.0;
        if v <= 0.040_45 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * linear(c.r()) + 0.7152 * linear(c.g()) + 0.0722 * linear(c.b())
}

/// WCAG's contrast ratio of `a` and `b`, 1 (the same) ..= 21 (black on white).
pub fn contrast(a: Color32, b: Color32) -> f32 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// The backgrounds the app's colours are drawn on: the panels' and the plots' (and fields').
fn backgrounds(visuals: &egui::Visuals) -> [Color32; 2] {
    [visuals.panel_fill, visuals.extreme_bg_color]
}

/// `c` as a line, bar or mark of the theme of `visuals`: see the module's doc.
pub fn ink(visuals: &egui::Visuals, c: Color32) -> Color32 {
    readable(visuals, c, MIN_CONTRAST)
}

/// `c` as a line, bar or mark of the theme of `ctx` (a plot's, whose [`egui_plot::PlotUi`]
/// gives its context).
pub fn ink_in(ctx: &egui::Context, c: Color32) -> Color32 {
    ink(&ctx.global_style().visuals, c)
}

/// `c` as text of the theme of `visuals`: see the module's doc.
pub fn text_ink(visuals: &egui::Visuals, c: Color32) -> Color32 {
    readable(visuals, c, MIN_TEXT_CONTRAST)
}

/// `c`, on a light theme darkened (its hue kept) until it has `ratio` against each of the
/// theme's [`backgrounds`].
fn readable(visuals: &egui::Visuals, c: Color32, ratio: f32) -> Color32 {
    if visuals.dark_mode {
        return c;
    }
    let worst = |c: Color32| {
        backgrounds(visuals)
            .iter()
            .map(|&bg| contrast(c, bg))
            .fold(f32::INFINITY, f32::min)
    };
    let [r, g, b, a] = c.to_srgba_unmultiplied();
    let scaled = |k: f32| {
        let q = |v: u8| (f32::from(v) * k).round() as u8;
        Color32::from_rgba_unmultiplied(q(r), q(g), q(b), a)
    };
    // Black has the most contrast a light background allows; 50 steps find the first shade
    // that reads to within 2 % of the colour's brightness.
    (0..=50)
        .map(|i| scaled(1.0 - i as f32 / 50.0))
        .find(|&shade| worst(shade) >= ratio)
        .unwrap_or(Color32::from_rgba_unmultiplied(0, 0, 0, a))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_contrast_ratio_is_wcags() {
        assert!((contrast(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 0.01);
        assert!((contrast(Color32::WHITE, Color32::WHITE) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn on_light_a_pale_colour_is_darkened_and_on_dark_kept() {
        let pale = Color32::from_rgb(235, 235, 240);
        let light = egui::Visuals::light();
        let shade = ink(&light, pale);
        assert!(contrast(shade, light.panel_fill) >= MIN_CONTRAST);
        assert!(contrast(text_ink(&light, pale), light.extreme_bg_color) >= MIN_TEXT_CONTRAST);
        assert_eq!(ink(&egui::Visuals::dark(), pale), pale);
    }

    #[test]
    fn every_stored_name_reads_back() {
        for (choice, _, _) in CHOICES {
            assert_eq!(from_name(name(choice)), Some(choice));
        }
        assert_eq!(from_name("sepia"), None);
    }
}
