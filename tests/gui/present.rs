//! The presenting mode (issue 16): a teacher projects at 1280x720 or 1920x1080. The lesson
//! text and the readout beside the 3D view and the plots, large type that fits, the scenario
//! out of the way until wanted, the keys of a slide show, and the lesson's numbers marked on
//! the plots they refer to.

use crate::harness::{open_with, rendered};
use eframe::egui::{vec2, Key, Vec2};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use rins_explorer::gui::lessons::LESSONS;
use rins_explorer::gui::{RinsApp, Startup};

/// The startup of lesson `id`, text and all.
fn lesson_startup(id: &str) -> Startup {
    let lesson = LESSONS.iter().find(|l| l.id() == id).expect("lesson");
    Startup {
        scenario: Some(lesson.scenario().expect("lesson scenario")),
        lesson: Some(id.to_owned()),
        ..Default::default()
    }
}

/// Starts presenting with F5 and lets the zoom settle.
fn present(h: &mut Harness<'static, RinsApp>) {
    h.key_press(Key::F5);
    h.run();
    h.run();
    assert!(h.state().is_presenting());
}

/// Renders the presenting mode into `$RINS_SHOTS_DIR` (default `target/shots`) as
/// `present-*.png`, for a person to look at: `cargo test --test gui present::screenshots --
/// --ignored`.
#[test]
#[ignore = "writes screenshots for review; run with --ignored"]
fn screenshots_of_the_presenting_mode() {
    let dir = crate::harness::shots_dir();
    // The first start, not presenting: what a projector at 1280x720 shows first.
    let mut h = rendered(Startup::default(), vec2(1280.0, 720.0), 0.0);
    let image = h.render().expect("render");
    image
        .save(dir.join("present-first-start-1280x720.png"))
        .expect("write png");
    let shots: [(&str, &str, Vec2); 7] = [
        ("1280x720", "intro_3_scale_factor", vec2(1280.0, 720.0)),
        ("1920x1080", "intro_3_scale_factor", vec2(1920.0, 1080.0)),
        (
            "1280x720-skew",
            "sec3_3_skew_dual_axis",
            vec2(1280.0, 720.0),
        ),
        (
            "1280x720-bad-order",
            "dual_axis_bad_order",
            vec2(1280.0, 720.0),
        ),
        (
            "1920x1080-bad-order",
            "dual_axis_bad_order",
            vec2(1920.0, 1080.0),
        ),
        (
            "1280x720-aligned",
            "sec3_2_aligned_axis",
            vec2(1280.0, 720.0),
        ),
        (
            "1280x720-noise",
            "noise_1_what_rotation_cannot_cancel",
            vec2(1280.0, 720.0),
        ),
    ];
    for (name, id, size) in shots {
        let mut h = rendered(lesson_startup(id), size, 3600.0);
        present(&mut h);
        let image = h.render().expect("render");
        image
            .save(dir.join(format!("present-{name}.png")))
            .expect("write png");
    }
    let _ = open_with;
}

/// The app on lesson `id` presenting in a window of `size` pixels (one pixel per point before
/// the presenting zoom), paused.
fn presenting(id: &str, size: Vec2) -> Harness<'static, RinsApp> {
    let mut h = open_with(lesson_startup(id), size);
    present(&mut h);
    h
}

/// Whether `a` and `b` share more than a sliver (a point) of area.
fn overlap(a: eframe::egui::Rect, b: eframe::egui::Rect) -> bool {
    let i = a.intersect(b);
    i.width() > 1.0 && i.height() > 1.0
}

#[test]
fn presenting_shows_the_lesson_beside_the_view_and_plots_in_large_type_that_fits() {
    for size in [vec2(1280.0, 720.0), vec2(1920.0, 1080.0)] {
        for lesson in LESSONS.iter() {
            let h = presenting(lesson.id(), size);
            let layout = h.state().layout();
            let zoom = h.ctx.zoom_factor();
            let window = layout.window;
            // Large type: the window is about 560 points tall, whatever its pixels.
            assert!(
                (window.height() - 560.0).abs() < 2.0 && zoom * window.height() > size.y - 2.0,
                "{size:?}: {window:?} at {zoom}"
            );
            // The lesson text, all of it on screen without scrolling, beside the view.
            let text = layout.lesson_text;
            assert!(text.is_positive(), "{}: no lesson text", lesson.id());
            assert!(
                layout.lesson_clip.contains_rect(text),
                "{} at {size:?}: the text {text:?} runs out of {:?}",
                lesson.id(),
                layout.lesson_clip
            );
            assert!(text.right() <= layout.view3d.left(), "{}", lesson.id());
            assert!(layout.view3d.height() > 120.0, "{:?}", layout.view3d);
            // The controls are out of the way.
            assert_eq!(layout.controls_width, 0.0);
            assert!(h.query_by_label("eta_xz").is_none(), "the controls show");
            // Four plots, each legend above its plot, none over another plot, all on screen.
            let cells = layout.plot_cells;
            let screen = layout.center.expand(1.0);
            for (i, c) in cells.iter().enumerate() {
                assert!(c.plot.height() > 60.0, "{} plot {i}: {c:?}", lesson.id());
                assert!(c.legend.bottom() <= c.plot.top() + 1.0, "{i}: {c:?}");
                assert!(screen.contains_rect(c.plot), "{} {i}: {c:?}", lesson.id());
                // The y axis's name, turned up beside the frame, stays beside it (it ran over
                // the legend above).
                assert!(c.y_name <= c.frame.height(), "{} {i}: {c:?}", lesson.id());
                for (j, d) in cells.iter().enumerate() {
                    if i != j {
                        assert!(
                            !overlap(c.legend, d.plot),
                            "{} legend {i} over plot {j}",
                            lesson.id()
                        );
                        assert!(
                            !overlap(c.plot, d.plot),
                            "{} plot {i} over plot {j}",
                            lesson.id()
                        );
                    }
                }
            }
        }
    }
}

/// Issue 16: the noise lesson quotes the Error budget's numbers, a view presenting hides; they
/// are listed beside its text, on screen without scrolling.
#[test]
fn presenting_the_noise_lesson_lists_the_budgets_numbers_it_quotes() {
    let lesson = LESSONS
        .iter()
        .find(|l| l.id() == "noise_1_what_rotation_cannot_cancel")
        .expect("lesson");
    let quoted: Vec<_> = lesson
        .figures
        .iter()
        .filter_map(|f| f.quote.map(|q| (f, q)))
        .collect();
    assert_eq!(quoted.len(), 5, "each number of the text is the budget's");
    for size in [vec2(1280.0, 720.0), vec2(1920.0, 1080.0)] {
        let h = presenting(lesson.id(), size);
        let layout = h.state().layout();
        h.get_by_label(quoted[0].1.source);
        for (f, q) in &quoted {
            for label in [format!("{} {}", f.shown, q.unit), q.case.to_owned()] {
                let rect = h.get_by_label(&label).rect();
                assert!(
                    layout.lesson_clip.contains_rect(rect),
                    "{size:?}: {label:?} at {rect:?} is out of {:?}",
                    layout.lesson_clip
                );
                assert!(rect.right() <= layout.view3d.left(), "{label:?}");
            }
        }
    }
}

/// Issue 16: the wrong-order lesson's readout (its periods, the cycle, the end) ran under the
/// window at 1280x720 and its column scrolled; its text and whole readout fit, as every
/// lesson's do (the noise lesson's readout, of a run without constant errors, waits folded
/// under the budget's numbers it quotes).
#[test]
fn presenting_the_wrong_order_lesson_fits_its_text_and_readout_without_scrolling() {
    for size in [vec2(1280.0, 720.0), vec2(1920.0, 1080.0)] {
        for lesson in LESSONS.iter() {
            let h = presenting(lesson.id(), size);
            let layout = h.state().layout();
            let (column, clip) = (layout.lesson_column, layout.lesson_clip);
            let id = lesson.id();
            assert!(column.is_positive(), "{id} at {size:?}: no lesson column");
            assert!(
                column.bottom() <= clip.bottom() + 0.5 && column.right() <= clip.right() + 0.5,
                "{id} at {size:?}: the column {column:?} runs out of {clip:?}"
            );
            if id == "dual_axis_bad_order" {
                // The rows the lesson names and the last row, on screen.
                for label in ["∫ε^n dt, period 2", "position error"] {
                    let rect = h.get_by_label(label).rect();
                    assert!(clip.contains_rect(rect), "{size:?}: {label} at {rect:?}");
                }
            }
        }
    }
}

/// The colour the last frame painted the text `text` in, if it painted it.
fn text_color(h: &Harness<'static, RinsApp>, text: &str) -> Option<eframe::egui::Color32> {
    fn walk(shape: &eframe::egui::Shape, text: &str) -> Option<eframe::egui::Color32> {
        match shape {
            eframe::egui::Shape::Vec(shapes) => shapes.iter().find_map(|s| walk(s, text)),
            eframe::egui::Shape::Text(t) if t.galley.text() == text => {
                let section = t.galley.job.sections.first().map(|s| s.format.color);
                let color = section.filter(|c| *c != eframe::egui::Color32::PLACEHOLDER);
                Some(t.override_text_color.or(color).unwrap_or(t.fallback_color))
            }
            _ => None,
        }
    }
    h.output().shapes.iter().find_map(|c| walk(&c.shape, text))
}

/// In the browser the theme follows the browser's, light in the web test: presenting painted
/// the lesson's text light grey on the light theme's near-white.
#[test]
fn presenting_on_a_light_theme_paints_the_lesson_text_dark() {
    let lesson = LESSONS
        .iter()
        .find(|l| l.id() == "dual_axis_bad_order")
        .expect("lesson");
    for (visuals, dark_text) in [
        (eframe::egui::Visuals::light(), true),
        (eframe::egui::Visuals::dark(), false),
    ] {
        let mut h = open_with(lesson_startup(lesson.id()), vec2(1280.0, 720.0));
        h.ctx.set_visuals(visuals);
        present(&mut h);
        let c = text_color(&h, &lesson.text()).expect("the lesson's text is painted");
        let grey = (u32::from(c.r()) + u32::from(c.g()) + u32::from(c.b())) / 3;
        assert_eq!(grey < 128, dark_text, "the text is painted {c:?}");
    }
}

#[test]
fn the_slide_keys_step_the_lessons_and_play_and_a_typed_key_stays_in_its_field() {
    for size in [vec2(1280.0, 720.0), vec2(1920.0, 1080.0)] {
        let mut h = open_with(lesson_startup("sec3_1_one_direction"), size);
        let first = h.state().layout();
        // F5 presents; the top bar's button says so too.
        present(&mut h);
        let start = LESSONS
            .iter()
            .position(|l| l.id() == "sec3_1_one_direction")
            .expect("lesson");
        let index = |h: &Harness<'static, RinsApp>| {
            let id = h.state().lesson_id().expect("a lesson open").to_owned();
            LESSONS.iter().position(|l| l.id() == id).expect("a lesson")
        };
        for (key, want) in [
            (Key::ArrowRight, start + 1),
            (Key::PageDown, start + 2),
            (Key::ArrowLeft, start + 1),
            (Key::PageUp, start),
        ] {
            h.key_press(key);
            h.run();
            assert_eq!(index(&h), want, "{key:?} at {size:?}");
        }
        // Space plays and pauses.
        assert!(!h.state().is_playing());
        h.key_press(Key::Space);
        h.run_steps(2);
        assert!(h.state().is_playing(), "Space plays");
        h.key_press(Key::Space);
        h.run();
        assert!(!h.state().is_playing(), "Space pauses");
        // The scenario, when wanted: a window of its own; a key typed into one of its fields
        // is the field's.
        h.get_by_label("Scenario…").click();
        h.run();
        assert!(h.state().presenting_scenario_shown());
        h.get_by_label("eta_xz").click();
        h.run();
        for key in [Key::ArrowRight, Key::Space, Key::PageDown] {
            h.key_press(key);
            h.run();
        }
        assert_eq!(
            index(&h),
            start,
            "a key typed into a field changed the lesson"
        );
        assert!(!h.state().is_playing(), "a key typed into a field played");
        h.key_press(Key::Escape);
        h.run();
        assert!(
            h.state().is_presenting(),
            "Escape in a field leaves the field, not presenting"
        );
        h.get_by_label("Scenario…").click();
        h.run();
        assert!(!h.state().presenting_scenario_shown());
        // Escape leaves, the zoom and the layout from before come back.
        h.key_press(Key::Escape);
        h.run();
        h.run();
        assert!(!h.state().is_presenting());
        assert_eq!(h.ctx.zoom_factor(), 1.0);
        assert_eq!(h.state().layout().window, first.window);
        // The button presents too.
        h.get_by_label("Present").click();
        h.run();
        assert!(h.state().is_presenting());
    }
}

#[test]
fn a_legend_entry_wraps_whole_never_its_sample_apart_from_its_text() {
    // The wrong-order lesson's period legend wraps at 1920x1080 presenting: the second entry's
    // sample was left at the end of the first line, its text alone on the next.
    let h = presenting("dual_axis_bad_order", vec2(1920.0, 1080.0));
    let legend = h.state().layout().plot_cells[1].legend;
    for text in ["∫ε dt E N U, odd periods", "∫ε dt E N U, even periods"] {
        let label = h.get_by_label(text).rect();
        assert!(
            label.left() > legend.left() + 20.0,
            "{text:?} starts a line of {legend:?} without its sample: {label:?}"
        );
    }
}

/// The value of `[x, v...]` rows at `x`, component `c` (1 the first), by linear interpolation.
fn value_at(rows: &[Vec<f64>], x: f64, c: usize) -> f64 {
    let i = rows.partition_point(|r| r[0] < x).clamp(1, rows.len() - 1);
    let (a, b) = (&rows[i - 1], &rows[i]);
    let f = if b[0] > a[0] {
        (x - a[0]) / (b[0] - a[0])
    } else {
        1.0
    };
    a[c] + f.clamp(0.0, 1.0) * (b[c] - a[c])
}

#[test]
fn the_lessons_numbers_are_marked_at_the_quoted_value_on_the_curve_they_quote() {
    use rins_explorer::gui::lessons::Mark;
    use rins_explorer::gui::model::{Plotted, Run};
    use rins_explorer::gui::plots::marks::{lesson_marks, position_scale, MarkedPlot};
    let mut marked = 0;
    for lesson in LESSONS.iter() {
        let run = Run::compute(&lesson.scenario().expect("parses"), false).expect("runs");
        let plotted = Plotted::from_run(&run);
        let marks = lesson_marks(lesson, &plotted);
        let (_, m_per_unit) = position_scale(&plotted);
        for m in &marks {
            let f = lesson.figure(m.figure).expect("a figure of the lesson");
            // The text's number, as the label says it, at the point of the curve it quotes.
            assert!(m.text.contains(f.shown), "{}: {m:?}", lesson.id());
            // The curve's value there, the span of the curve (what the plot's height shows),
            // and the plot's units in the figure's.
            let span = |rows: &[Vec<f64>], c: usize| {
                let v = rows.iter().map(|r| r[c]);
                v.clone().fold(0.0f64, f64::max) - v.fold(0.0f64, f64::min)
            };
            let (curve, range, scale) = match f.mark.expect("marked") {
                Mark::Period { component, period } => {
                    assert_eq!(m.plot, MarkedPlot::Periods);
                    let bar = plotted.period_accumulation_arcsec[period - 1];
                    assert_eq!(bar[0], period as f64);
                    assert!((m.x - period as f64).abs() <= 0.3, "{m:?}");
                    (bar[component + 1], 0.0, 1.0)
                }
                Mark::Accumulated { component, t_h } => {
                    assert_eq!((m.plot, m.x), (MarkedPlot::Angles, t_h));
                    let rows: Vec<Vec<f64>> = plotted
                        .accumulated_arcsec
                        .iter()
                        .map(|r| r.to_vec())
                        .collect();
                    let c = component + 1;
                    (value_at(&rows, t_h, c), span(&rows, c), 1.0)
                }
                Mark::Position { t_h, unit } => {
                    assert_eq!((m.plot, m.x), (MarkedPlot::Position, t_h));
                    let rows: Vec<Vec<f64>> = plotted
                        .position_error_m
                        .iter()
                        .map(|r| r.to_vec())
                        .collect();
                    let (v, s) = (value_at(&rows, t_h, 1), span(&rows, 1));
                    (v / m_per_unit, s / m_per_unit, m_per_unit / unit.metres())
                }
            };
            // The mark is at the quoted value, and the curve there rounds to it.
            assert!(
                (m.y * scale - f.value()).abs() <= 1e-9 * f.value().abs().max(1.0),
                "{} {}: {m:?}",
                lesson.id(),
                f.name
            );
            // A figure the text rounds differently from the screen ("about 1866", the rate
            // term alone, where the curve is at 1866.9) still sits on the curve: within 0.2 %
            // of what the plot's height spans, under a pixel.
            let off = (curve * scale - f.value()).abs();
            assert!(
                off <= f.half_step() * 1.000001 || off <= 0.002 * range * scale,
                "{} {}: the curve is at {} there, the text says {}",
                lesson.id(),
                f.name,
                curve * scale,
                f.shown
            );
            marked += 1;
        }
    }
    assert!(marked >= 30, "{marked} marks");
}
