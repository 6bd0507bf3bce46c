//! The design views on a phone (issue 16, 390x844 points): one column, every part reached by
//! the page's scroll (no inner scroll area a few rows tall, nothing right of the screen), the
//! Compare schemes' names in view, and a tab that keeps its place when it is switched.

use crate::harness::{lesson_scenario, open_at, open_with, step_until};
use eframe::egui::{self, Pos2, Rect, Role, Vec2};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use rins_explorer::gui::design::{compare_view, matrix_view::term_label, DesignTab};
use rins_explorer::gui::lessons::LESSONS;
use rins_explorer::gui::{LayoutMode, RinsApp, Startup};
use rins_explorer::scenario::{ErrorTerm, Scenario};

const PHONE: Vec2 = Vec2::new(390.0, 844.0);

/// The skew lesson's IMU over 2 h, every term with a sigma at its unit size.
fn with_sigmas() -> Scenario {
    let mut s = lesson_scenario("sec3_3_skew_dual_axis.toml");
    s.run.duration_h = 2.0;
    for t in ErrorTerm::all() {
        *s.sigma_mut(t) = t.table.unit_size();
    }
    s
}

/// The app on a phone with the design tab `tab` open and its jobs done.
fn phone_on(tab: DesignTab) -> Harness<'static, RinsApp> {
    let mut h = open_at(with_sigmas(), PHONE);
    assert_eq!(h.state().layout().mode, LayoutMode::Narrow);
    h.state_mut().design_mut().set_draws(20);
    h.state_mut().design_mut().set_tab(tab);
    step_until(&mut h, "the design view's end", |h| {
        h.state().design().is_open_view_finished()
    });
    h.run();
    h
}

/// What a test looks for: a label, the widget of a role it labels, a label it contains, or
/// the first of a label's widgets (a tab, before the heading of the same name).
#[derive(Clone, Copy, Debug)]
enum Find<'a> {
    Label(&'a str),
    Role(Role, &'a str),
    Contains(&'a str),
    First(&'a str),
}

/// The rect of what `find` finds, on the screen.
fn rect_of(h: &Harness<'static, RinsApp>, find: Find<'_>) -> Rect {
    match find {
        Find::Label(l) => h.get_by_label(l).rect(),
        Find::Role(r, l) => h.get_by_role_and_label(r, l).rect(),
        Find::Contains(l) => h.get_by_label_contains(l).rect(),
        Find::First(l) => h.get_all_by_label(l).next().expect(l).rect(),
    }
}

/// Scrolls what `find` finds into view, as the page's scroll does, checks that it is wholly
/// on the screen, and returns its rect in the page (the screen's plus the page's scroll).
fn reach(h: &mut Harness<'static, RinsApp>, find: Find<'_>) -> Rect {
    match find {
        Find::Label(l) => h.get_by_label(l).scroll_to_me(),
        Find::Role(r, l) => h.get_by_role_and_label(r, l).scroll_to_me(),
        Find::Contains(l) => h.get_by_label_contains(l).scroll_to_me(),
        Find::First(l) => h.get_all_by_label(l).next().expect(l).scroll_to_me(),
    }
    h.run();
    h.run();
    let rect = rect_of(h, find);
    let screen = Rect::from_min_size(Pos2::ZERO, PHONE).expand(0.5);
    assert!(
        screen.contains_rect(rect),
        "{find:?} at {rect:?} is off the screen"
    );
    rect.translate(Vec2::new(0.0, h.state().layout().column_scroll))
}

#[test]
fn on_a_phone_the_budget_is_one_column_with_its_sigmas_and_monte_carlo_in_reach() {
    let mut h = phone_on(DesignTab::Budget);
    let terms = ErrorTerm::all();
    let (first, last) = (term_label(terms[0]), term_label(terms[terms.len() - 1]));
    let first_sigma = reach(&mut h, Find::Role(Role::SpinButton, &first));
    let last_sigma = reach(&mut h, Find::Role(Role::SpinButton, &last));
    // The sigmas are laid out in the page, not in an inner area a few rows tall: the list's
    // ends are its rows apart, and what follows starts below its last row.
    assert!(
        last_sigma.top() - first_sigma.top() > 12.0 * (terms.len() - 1) as f32,
        "{first_sigma:?} .. {last_sigma:?}"
    );
    let shares = reach(&mut h, Find::Label("What to calibrate first"));
    let mc = reach(&mut h, Find::Label("Monte Carlo check"));
    let draws = reach(&mut h, Find::Role(Role::SpinButton, "N"));
    let density = reach(&mut h, Find::Label("budget density"));
    let rms = reach(&mut h, Find::Contains("draws) vs budget"));
    // One column: each part under the one before, all from its left edge.
    let parts = [last_sigma, shares, mc, rms, density];
    for pair in parts.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        assert!(b.top() >= a.bottom() - 0.5, "{b:?} is not below {a:?}");
    }
    for (what, rect) in [("shares", shares), ("Monte Carlo", mc), ("N", draws)] {
        assert!(
            rect.left() < 0.4 * PHONE.x,
            "{what} at {rect:?} is not in the one column"
        );
    }
}

#[test]
fn on_a_phone_compare_keeps_the_scheme_names_in_view() {
    let mut h = phone_on(DesignTab::Compare);
    let job = h.state().design().compare_job().expect("a comparison");
    let columns = job.list().columns.clone();
    let order = compare_view::ranking(job.outputs());
    for (rank, &i) in order.iter().enumerate() {
        let label = compare_view::row_label(rank, &columns[i].label);
        let name = reach(&mut h, Find::Label(&label));
        assert!(
            name.left() >= 0.0 && name.width() > 30.0,
            "{label}: {name:?}"
        );
    }
    // Nothing scrolls sideways: no row reaches past the screen's right edge.
    let widest = h
        .get_all_by_role(Role::Label)
        .map(|n| n.rect().right())
        .fold(0.0f32, f32::max);
    assert!(widest <= PHONE.x + 0.5, "a label reaches {widest}");
}

/// Brings the matrix's row `name` on the screen and scrolls its cells sideways to their end,
/// as a swipe or a wheel over them does; returns the row name's rect on the screen.
fn matrix_scrolled_to_its_end(h: &mut Harness<'static, RinsApp>, name: &str) -> Rect {
    let row = reach(h, Find::Label(name));
    let row = row.translate(Vec2::new(0.0, -h.state().layout().column_scroll));
    h.hover_at(Pos2::new(row.right() + 40.0, row.center().y));
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: Vec2::new(-5000.0, 0.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: egui::Modifiers::NONE,
    });
    // egui animates a wheel's scroll.
    for _ in 0..60 {
        h.step();
    }
    // Off the cells: no cell outlined, no tooltip.
    h.hover_at(row.center());
    h.run();
    row
}

#[test]
fn on_a_phone_the_matrix_keeps_its_row_names_in_view_at_its_last_column() {
    let mut h = phone_on(DesignTab::Sensitivity);
    let columns = &h
        .state()
        .design()
        .sensitivity_job()
        .expect("a matrix")
        .list()
        .columns;
    let last_column = columns.last().expect("a column").label.clone();
    let terms = ErrorTerm::all();
    let (first, last) = (term_label(terms[0]), term_label(terms[terms.len() - 1]));
    let row = matrix_scrolled_to_its_end(&mut h, &first);
    // The screen's last cell is the last column's ...
    h.hover_at(Pos2::new(PHONE.x - 20.0, row.center().y));
    h.run();
    h.get_by_label_contains(&format!("under {last_column}"));
    // ... and the row names are still where they were, on the screen.
    let screen = Rect::from_min_size(Pos2::ZERO, PHONE);
    for label in [&first, &last] {
        let at = h.get_by_label(label).rect();
        assert!(
            at.left() >= 0.0 && at.right() <= PHONE.x && at.width() > 30.0,
            "{label} at {at:?} after the cells scrolled sideways"
        );
    }
    let now = h.get_by_label(&first).rect();
    assert!(screen.contains_rect(now), "{first} at {now:?}");
    assert!((now.left() - row.left()).abs() < 0.5, "{row:?} -> {now:?}");
}

/// The rect of the matrix's header `label` (its text as painted), above the row `first_row`.
fn header_rect(h: &Harness<'static, RinsApp>, label: &str, first_row: Rect) -> Rect {
    h.query_all_by_label(label)
        .map(|n| n.rect())
        .find(|r| r.bottom() <= first_row.top() + 0.5 && r.top() > first_row.top() - 80.0)
        .unwrap_or_else(|| panic!("no header {label:?} as a whole above {first_row:?}"))
}

#[test]
fn on_a_phone_the_matrix_names_each_column_whole_within_its_width() {
    let mut h = phone_on(DesignTab::Sensitivity);
    let labels: Vec<String> = (h.state().design().sensitivity_job())
        .expect("a matrix")
        .list()
        .columns
        .iter()
        .map(|c| c.label.clone())
        .collect();
    let first = term_label(ErrorTerm::all()[0]);
    reach(&mut h, Find::Label(&first));
    let row = h.get_by_label(&first).rect();
    // Each header's painted text is its scheme's whole name (an elided one would read "…").
    let rects: Vec<Rect> = labels.iter().map(|l| header_rect(&h, l, row)).collect();
    let cell_w = rects[1].center().x - rects[0].center().x;
    assert!(
        cell_w < 60.0,
        "the columns are {cell_w} points wide, not a phone's"
    );
    for (label, r) in labels.iter().zip(&rects) {
        assert!(r.width() <= cell_w - 2.0, "{label} at {r:?} in {cell_w}");
    }
    for (pair, names) in rects.windows(2).zip(labels.windows(2)) {
        assert!(pair[0].right() < pair[1].left(), "{names:?}: {pair:?}");
    }
    // Wrapped: a name wider than its column takes two lines.
    let tallest = rects.iter().map(|r| r.height()).fold(0.0, f32::max);
    assert!(tallest > 20.0, "no header wraps: {rects:?}");
}

#[test]
fn on_a_phone_switching_a_design_tab_keeps_the_tab_strip_under_the_finger() {
    // A lesson open: its text above the tabs, so that the page is scrolled to reach them.
    let lesson = &LESSONS[0];
    let startup = Startup {
        scenario: Some(lesson.scenario().expect("parses")),
        lesson: Some(lesson.id().to_owned()),
        ..Default::default()
    };
    let mut h = open_with(startup, PHONE);
    // The tabs scrolled up to the screen's middle: the 3D view under them in view.
    let tabs = Find::First("Error budget");
    reach(&mut h, tabs);
    reach(&mut h, Find::Label("Reset view"));
    let before = rect_of(&h, tabs);
    assert!(h.state().layout().column_scroll > 0.0);
    for tab in ["Error budget", "Compare schemes", "Run"] {
        h.get_all_by_label(tab).next().expect(tab).click();
        h.run();
        h.run();
        let now = rect_of(&h, tabs);
        assert!(
            (now.top() - before.top()).abs() < 1.0,
            "after {tab}: the tabs moved from {before:?} to {now:?}"
        );
    }
}

/// Renders the design views on a phone into `$RINS_SHOTS_DIR` (default `target/shots`) as
/// `phone-*.png`, each scrolled to one part, for a person to look at: `cargo test --test gui
/// phone_design::screenshots -- --ignored`.
#[test]
#[ignore = "writes screenshots for review; run with --ignored"]
fn screenshots_of_the_design_views_on_a_phone() {
    let dir = crate::harness::shots_dir();
    let terms = ErrorTerm::all();
    let last = term_label(terms[terms.len() - 1]);
    let budget: [(&str, Find<'_>); 4] = [
        ("budget-top", Find::First("Error budget")),
        ("budget-sigmas-end", Find::Role(Role::SpinButton, &last)),
        ("budget-shares", Find::Label("What to calibrate first")),
        ("budget-monte-carlo", Find::Label("budget density")),
    ];
    let compare: [(&str, Find<'_>); 2] = [
        ("compare-table", Find::First("Compare schemes")),
        ("compare-plots", Find::Label("position error on a log axis")),
    ];
    let matrix: [(&str, Find<'_>); 1] = [("matrix", Find::First("Sensitivity matrix"))];
    for (tab, parts) in [
        (DesignTab::Budget, &budget[..]),
        (DesignTab::Compare, &compare[..]),
        (DesignTab::Sensitivity, &matrix[..]),
    ] {
        let startup = Startup {
            scenario: Some(with_sigmas()),
            ..Default::default()
        };
        let mut h = crate::harness::rendered(startup, PHONE, 0.0);
        h.state_mut().design_mut().set_draws(100);
        h.state_mut().design_mut().set_tab(tab);
        step_until(&mut h, "the design view's end", |h| {
            h.state().design().is_open_view_finished()
        });
        h.run();
        for (name, find) in parts {
            reach(&mut h, *find);
            save_shot(&mut h, &dir, name);
        }
        if tab == DesignTab::Sensitivity {
            matrix_scrolled_to_its_end(&mut h, &term_label(terms[0]));
            save_shot(&mut h, &dir, "matrix-last-column");
        }
    }
}

/// Renders `h` into `dir/phone-{name}.png`.
fn save_shot(h: &mut Harness<'static, RinsApp>, dir: &std::path::Path, name: &str) {
    let image = h.render().expect("render");
    image
        .save(dir.join(format!("phone-{name}.png")))
        .expect("write png");
}
