//! The theme (issue 16): the user chooses System, Light or Dark in the top bar, the choice is
//! stored with the view, and in the light theme every text the app paints reads on its
//! background, the app's own colours (a lesson's equation, a notice, the plots' marks and
//! labels, the design views' numbers) made dark enough.

use crate::harness::{open_with, rendered, step_until};
use eframe::egui::{self, Color32, Rect, Vec2};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use rins_explorer::gui::design::DesignTab;
use rins_explorer::gui::lessons::LESSONS;
use rins_explorer::gui::theme::{contrast, MIN_CONTRAST};
use rins_explorer::gui::{RinsApp, Startup};

/// A projector's window, points.
const PROJECTOR: Vec2 = Vec2::new(1280.0, 720.0);
/// The 3D view's ground (a dark viewport in either theme) where no GPU draws it.
const VIEW_GROUND: Color32 = Color32::from_rgb(30, 30, 36);

/// The first lesson open (its text, equation and numbers in the side panel).
fn lesson_startup() -> Startup {
    Startup {
        scenario: Some(LESSONS[0].scenario().expect("parses")),
        lesson: Some(LESSONS[0].id().to_owned()),
        ..Default::default()
    }
}

/// Picks `theme` ("System", "Light" or "Dark") in the top bar's Theme menu.
fn choose(h: &mut Harness<'static, RinsApp>, theme: &str) {
    h.get_by_label("Theme").click();
    h.run();
    h.get_by_label(theme).click();
    h.run();
    h.run();
}

/// A text the last frame painted: its words, colour, the fill it has of its own (transparent
/// without one) and where, within the clip it was drawn in.
type Painted = (String, Color32, Color32, Rect);

/// Each text the last frame painted, a section at a time.
fn painted_texts(h: &Harness<'static, RinsApp>) -> Vec<Painted> {
    let mut out = Vec::new();
    for clipped in &h.output().shapes {
        let egui::Shape::Text(text) = &clipped.shape else {
            continue;
        };
        let rect = text.visual_bounding_rect().intersect(clipped.clip_rect);
        if !rect.is_positive() || text.galley.text().trim().is_empty() {
            continue;
        }
        for section in &text.galley.job.sections {
            let color = match (text.override_text_color, section.format.color) {
                (Some(c), _) => c,
                (None, c) if c == Color32::PLACEHOLDER => text.fallback_color,
                (None, c) => c,
            };
            let range = section.byte_range.start.0..section.byte_range.end.0;
            let words = text.galley.text().get(range).unwrap_or("?").to_owned();
            let color = color.gamma_multiply(text.opacity_factor);
            out.push((words, color, section.format.background, rect));
        }
    }
    out
}

/// Asserts that each text of the last frame (`what`) has [`MIN_CONTRAST`] against what it is
/// on: its own fill over the 3D view's ground inside the view, else over the panels'; `skip` names rects whose texts
/// are on a ground of their own (the heatmap's cells, a button's).
fn assert_texts_read(h: &Harness<'static, RinsApp>, what: &str, skip: &[Rect]) {
    let faint = faint_texts(h, what, skip);
    assert!(faint.is_empty(), "{}", faint.join("\n"));
}

/// The texts of the last frame (`what`) that [`assert_texts_read`] finds too faint, each said.
fn faint_texts(h: &Harness<'static, RinsApp>, what: &str, skip: &[Rect]) -> Vec<String> {
    let panel = h.ctx.global_style().visuals.panel_fill;
    // The 3D view is drawn with the main view, not with a design view.
    let view = if h.state().design().tab() == DesignTab::Run {
        h.state().layout().view3d
    } else {
        Rect::NOTHING
    };
    let (mut checked, mut faint) = (0, Vec::new());
    for (words, color, fill, rect) in painted_texts(h) {
        if color.a() == 0 || skip.iter().any(|s| s.contains_rect(rect)) {
            continue;
        }
        let under = if view.contains_rect(rect) {
            VIEW_GROUND
        } else {
            panel
        };
        // A text's own fill (a plot's label box) over what is under it.
        let ground = under.blend(fill);
        let ratio = contrast(color.to_opaque(), ground);
        if ratio < MIN_CONTRAST {
            faint.push(format!(
                "{what}: {words:?} in {color:?} on {ground:?} at {rect:?}: contrast {ratio:.2}"
            ));
        }
        checked += 1;
    }
    assert!(checked > 20, "{what}: only {checked} texts");
    faint
}

/// The rects of the widgets that paint their text on a fill of their own (buttons, selected
/// tabs): egui's visuals pair those.
fn widget_grounds(h: &Harness<'static, RinsApp>) -> Vec<Rect> {
    use egui::accesskit::Role;
    h.query_all_by_role(Role::Button)
        .chain(h.query_all_by_role(Role::ComboBox))
        .chain(h.query_all_by_role(Role::SpinButton))
        .chain(h.query_all_by_role(Role::TextInput))
        .chain(h.query_all_by_role(Role::Tab))
        .map(|n| n.rect().expand(1.0))
        .collect()
}

#[test]
fn in_the_light_theme_every_text_of_the_main_views_reads_on_its_background() {
    let mut h = open_with(lesson_startup(), PROJECTOR);
    choose(&mut h, "Light");
    assert!(!h.ctx.global_style().visuals.dark_mode, "still dark");
    h.state_mut().set_time_s(2000.0);
    h.run();
    let buttons = widget_grounds(&h);
    assert_texts_read(&h, "the main view", &buttons);
    let ctx = h.ctx.clone();
    h.state_mut().set_presenting(&ctx, true);
    h.run();
    h.run();
    let buttons = widget_grounds(&h);
    assert_texts_read(&h, "presenting", &buttons);
    h.state_mut().set_presenting(&ctx, false);
    let mut faint = Vec::new();
    for tab in [DesignTab::Compare, DesignTab::Budget, DesignTab::Designer] {
        h.state_mut().design_mut().set_tab(tab);
        step_until(&mut h, "the design view", |h| {
            h.state().design().is_open_view_finished()
        });
        h.run();
        let buttons = widget_grounds(&h);
        faint.extend(faint_texts(&h, &format!("{tab:?}"), &buttons));
    }
    assert!(faint.is_empty(), "{}", faint.join("\n"));
}

/// The strokes the last frame drew in the main view's plot frames that are a series' (at
/// least [`SERIES_WIDTH`] wide and nearly opaque: not the grid, nor a band's fill) with
/// less than [`MIN_CONTRAST`] against the plots' ground, each said.
fn faint_series(h: &Harness<'static, RinsApp>) -> Vec<String> {
    let ground = h.ctx.global_style().visuals.extreme_bg_color;
    let frames: Vec<Rect> = (h.state().layout().plot_cells.iter())
        .map(|c| c.frame)
        .filter(|f| f.is_positive())
        .collect();
    assert_eq!(frames.len(), 4, "the four plots");
    let (mut checked, mut faint) = (0, Vec::new());
    for clipped in &h.output().shapes {
        let (width, color) = match &clipped.shape {
            egui::Shape::Path(path) => match path.stroke.color {
                egui::epaint::ColorMode::Solid(c) => (path.stroke.width, c),
                _ => continue,
            },
            egui::Shape::LineSegment { stroke, .. } => (stroke.width, stroke.color),
            _ => continue,
        };
        let rect = clipped.shape.visual_bounding_rect();
        // egui_plot clips its items to the frame.
        let in_a_plot = frames
            .iter()
            .any(|f| f.expand(1.0).contains_rect(clipped.clip_rect));
        if !in_a_plot || width < SERIES_WIDTH || color.a() < 200 {
            continue;
        }
        let ratio = contrast(color.to_opaque(), ground);
        if ratio < MIN_CONTRAST {
            faint.push(format!("{color:?} at {rect:?}: contrast {ratio:.2}"));
        }
        checked += 1;
    }
    assert!(checked >= 6, "only {checked} series' strokes in the plots");
    faint
}

/// The narrowest stroke [`faint_series`] takes for a series', points (egui_plot's default;
/// its grid lines are as wide but faint, translucent).
const SERIES_WIDTH: f32 = 1.0;

#[test]
fn in_the_light_theme_the_plots_series_read_on_the_plots_ground() {
    let mut startup = lesson_startup();
    startup.lesson = None;
    startup.scenario = Some(crate::harness::lesson_scenario(
        "sec3_3_skew_dual_axis.toml",
    ));
    let mut h = open_with(startup, PROJECTOR);
    choose(&mut h, "Light");
    h.state_mut().set_time_s(2000.0);
    h.run();
    let faint = faint_series(&h);
    assert!(faint.is_empty(), "{}", faint.join("\n"));
}

#[test]
fn the_chosen_theme_is_stored_with_the_view() {
    let mut h = open_with(lesson_startup(), PROJECTOR);
    choose(&mut h, "Light");
    let mut storage = MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut storage);
    let stored = storage.0.get("rins_view").cloned().expect("a stored view");
    assert!(stored.contains("theme:\"light\""), "{stored}");
    choose(&mut h, "Dark");
    assert!(h.ctx.global_style().visuals.dark_mode);
    eframe::App::save(h.state_mut(), &mut storage);
    let stored = storage.0.get("rins_view").cloned().expect("a stored view");
    assert!(stored.contains("theme:\"dark\""), "{stored}");
}

/// eframe's storage in memory.
#[derive(Default)]
struct MemoryStorage(std::collections::HashMap<String, String>);

impl eframe::Storage for MemoryStorage {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }

    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_owned(), value);
    }

    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }

    fn flush(&mut self) {}
}

/// The skew lesson's IMU over 2 h, every term with a sigma at its unit size (a budget to
/// search over).
fn with_sigmas() -> Startup {
    let mut s = crate::harness::lesson_scenario("sec3_3_skew_dual_axis.toml");
    s.run.duration_h = 2.0;
    for t in rins_explorer::scenario::ErrorTerm::all() {
        *s.sigma_mut(t) = t.table.unit_size();
    }
    Startup {
        scenario: Some(s),
        ..Default::default()
    }
}

/// Opens "Design a scheme" with a search of 30 evaluations, starts it and steps until it and
/// its budgets are done: the found scheme, its figures and plots drawn.
fn designer_done(h: &mut Harness<'static, RinsApp>) {
    crate::harness::open_designer(h, 30, 200.0);
    h.get_by_label("Start").click();
    h.step();
    for _ in 0..5000 {
        h.step();
        if !h.state().design().designer().is_running() {
            h.run();
            return;
        }
    }
    panic!("the search did not finish");
}

#[test]
fn in_the_light_theme_the_designers_results_read_on_their_background() {
    let mut h = open_with(with_sigmas(), PROJECTOR);
    choose(&mut h, "Light");
    designer_done(&mut h);
    assert!(h.state().design().designer().search().is_some());
    let buttons = widget_grounds(&h);
    assert_texts_read(&h, "the designer's results", &buttons);
}

/// Renders the main view, the presenting mode and the design views in the light theme at
/// 1280x720 into `$RINS_SHOTS_DIR` (default `target/shots`) as `light-*.png`, for a person to
/// look at: `cargo test --test gui theme::screenshots -- --ignored`.
#[test]
#[ignore = "writes screenshots for review; run with --ignored"]
fn screenshots_of_the_light_theme() {
    let dir = crate::harness::shots_dir();
    let mut h = rendered(lesson_startup(), PROJECTOR, 2000.0);
    choose(&mut h, "Light");
    let save = |h: &mut Harness<'static, RinsApp>, name: &str| {
        let image = h.render().expect("render");
        image
            .save(dir.join(format!("light-{name}.png")))
            .expect("write png");
    };
    save(&mut h, "main");
    let ctx = h.ctx.clone();
    h.state_mut().set_presenting(&ctx, true);
    h.run();
    h.run();
    save(&mut h, "present");
    h.state_mut().set_presenting(&ctx, false);
    for (tab, name) in [
        (DesignTab::Compare, "compare"),
        (DesignTab::Sensitivity, "matrix"),
        (DesignTab::Budget, "budget"),
        (DesignTab::Designer, "designer"),
    ] {
        h.state_mut().design_mut().set_tab(tab);
        step_until(&mut h, "the design view", |h| {
            h.state().design().is_open_view_finished()
        });
        h.run();
        save(&mut h, name);
    }
    let mut h = rendered(with_sigmas(), PROJECTOR, 0.0);
    choose(&mut h, "Light");
    designer_done(&mut h);
    save(&mut h, "designer-results");
}

#[test]
fn the_theme_menu_leaves_a_broken_links_notice_on_the_top_bars_row_at_1440_px() {
    // The browser test's broken link: its notice is long, and three theme buttons in the row
    // pushed it onto a second one, which moved every view down.
    let size = Vec2::new(1440.0, 900.0);
    let notice = "the link's scenario is not valid base64url: Invalid symbol 37, offset 0. The \
                  default scenario is open instead.";
    let top_of_3d_view = |notice: Option<&str>| {
        let startup = Startup {
            notice: notice.map(str::to_owned),
            ..Startup::default()
        };
        let h = open_with(startup, size);
        h.get_by_label("Reset view").rect().top()
    };
    let (plain, with_notice) = (top_of_3d_view(None), top_of_3d_view(Some(notice)));
    assert_eq!(plain, with_notice, "the notice moved the views down");
    // And the menu holds the three choices.
    let mut h = open_with(Startup::default(), size);
    choose(&mut h, "Dark");
    assert_eq!(
        h.ctx.options(|o| o.theme_preference),
        egui::ThemePreference::Dark
    );
}
