//! The period plot as drawn (wgpu, one pixel per point): the pixels of its cell say what a
//! student sees. Bars from zero, not lines; both periods of a scheme that alternates, with no
//! series hidden behind another; no cursor on a static IMU's plot, which has no period.

use crate::harness::{rendered, WINDOW};
use eframe::egui::Color32;
use image::RgbaImage;
use rins_explorer::gui::lessons::LESSONS;
use rins_explorer::gui::plots::{ENU_COLORS, ENU_LIGHT};
use rins_explorer::gui::Startup;

/// The colour of the plots' time cursor (`plots::panel`).
const CURSOR: Color32 = Color32::from_rgb(250, 220, 90);

/// The period plot's cell (the top-right of the four plots) of lesson `id`, rendered at
/// `t_s`.
fn period_cell(id: &str, t_s: f64) -> RgbaImage {
    let lesson = LESSONS.iter().find(|l| l.id() == id).expect("a lesson");
    let startup = Startup {
        scenario: Some(lesson.scenario().expect("parses")),
        lesson: Some(id.to_owned()),
        ..Default::default()
    };
    let mut h = rendered(startup, WINDOW, t_s);
    let image = h.render().expect("render");
    let plots = h.state().layout().plots;
    let cell = plots
        .with_min_x(plots.center().x)
        .with_max_y(plots.center().y);
    image::imageops::crop_imm(
        &image,
        cell.left() as u32,
        cell.top() as u32,
        cell.width() as u32,
        cell.height() as u32,
    )
    .to_image()
}

/// Pixels of `image` within `tolerance` of `color` in every channel.
fn count_near(image: &RgbaImage, color: Color32, tolerance: u8) -> usize {
    let [r, g, b, _] = color.to_array();
    image
        .pixels()
        .filter(|p| {
            let near = |a: u8, b: u8| a.abs_diff(b) <= tolerance;
            near(p[0], r) && near(p[1], g) && near(p[2], b)
        })
        .count()
}

/// Pixels where blue leads red and green by `lead`: U's bars and their fill.
fn count_bluish(image: &RgbaImage, lead: u8) -> usize {
    image
        .pixels()
        .filter(|p| p[2] >= p[0].saturating_add(lead) && p[2] >= p[1].saturating_add(lead / 2))
        .count()
}

#[test]
fn many_periods_are_drawn_as_bars_from_zero() {
    // Issue 16.6: "period bars" in the texts, lines on the screen (720 periods of 120 s).
    let cell = period_cell("intro_4_asymmetry", 1000.0);
    let total = (cell.width() * cell.height()) as usize;
    let blue = count_bluish(&cell, 20);
    // U's 25.9" bars fill most of the plot from zero up; a line was about 1 % of it.
    assert!(blue > total / 4, "{blue} bluish pixels of {total}");
}

#[test]
fn alternating_periods_show_both_levels_and_every_component() {
    // Issue 16.3: the U component drew one solid ±31" block with E hidden behind it.
    let cell = period_cell("dual_axis_bad_order", 1000.0);
    let e_odd = count_near(&cell, ENU_COLORS[0], 24);
    let e_even = count_near(&cell, ENU_LIGHT[0], 24);
    let u_even = count_near(&cell, ENU_LIGHT[2], 24);
    // E's outlines run across the plot (about 330 points) at -2.6" and, dashed, at +2.6".
    assert!(e_odd > 600, "E, odd periods: {e_odd} pixels");
    assert!(e_even > 400, "E, even periods: {e_even} pixels");
    assert!(u_even > 200, "U, even periods: {u_even} pixels");
}

#[test]
fn a_static_imus_period_plot_has_no_cursor() {
    // Issue 16.4: a "period k" cursor where there is no period.
    let cell = period_cell("intro_1_auto_compensation_static", 1000.0);
    assert_eq!(count_near(&cell, CURSOR, 30), 0, "a cursor on no period");
    // A turning IMU's plot keeps its cursor.
    let cell = period_cell("intro_1_auto_compensation", 1000.0);
    assert!(count_near(&cell, CURSOR, 30) > 20);
}
