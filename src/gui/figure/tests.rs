// A failed unwrap is the test's report.
#![allow(clippy::unwrap_used)]

use super::svg::{mapping, plain, to_svg};
use super::*;
use crate::gui::lessons::LESSONS;
use crate::gui::model::{Plotted, Run};
use quick_xml::events::Event;

/// What a parse of an SVG found: its root's size, every text, and the elements by name.
#[derive(Default, Debug)]
struct Parsed {
    width: String,
    height: String,
    texts: Vec<String>,
    elements: Vec<(String, Vec<(String, String)>)>,
}

impl Parsed {
    fn count(&self, name: &str) -> usize {
        self.elements.iter().filter(|e| e.0 == name).count()
    }

    /// Whether a text reads `text` (its superscripts' carets gone, as the figure sets them).
    fn has_text(&self, text: &str) -> bool {
        let text = plain(text);
        self.texts.iter().any(|t| t.contains(&text))
    }
}

/// Parses `svg` as XML (quick-xml checks that every end tag matches its start), or panics.
fn parse(svg: &str) -> Parsed {
    let mut reader = quick_xml::Reader::from_str(svg);
    let mut out = Parsed::default();
    let mut text = String::new();
    let mut depth = 0i32;
    loop {
        let event = reader.read_event().unwrap();
        // A text's superscripts are tspans inside it: they do not end the text.
        let in_text = match &event {
            Event::Text(_) | Event::GeneralRef(_) => true,
            Event::Start(e) => e.name().as_ref() == b"tspan",
            Event::End(e) => e.name().as_ref() == b"tspan",
            _ => false,
        };
        if !in_text && !text.trim().is_empty() {
            out.texts.push(std::mem::take(&mut text));
        }
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                depth += i32::from(matches!(event, Event::Start(_)));
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                let attrs: Vec<(String, String)> = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        let key = String::from_utf8(a.key.as_ref().to_vec()).unwrap();
                        (key, String::from_utf8(a.value.to_vec()).unwrap())
                    })
                    .collect();
                if name == "svg" {
                    let get = |k: &str| attrs.iter().find(|a| a.0 == k).unwrap().1.clone();
                    out.width = get("width");
                    out.height = get("height");
                }
                out.elements.push((name, attrs));
            }
            Event::End(_) => depth -= 1,
            Event::Text(t) => text.push_str(&t.decode().unwrap()),
            Event::GeneralRef(r) => text.push_str(match r.decode().unwrap().as_ref() {
                "amp" => "&",
                "lt" => "<",
                "gt" => ">",
                "quot" => "\"",
                "apos" => "'",
                other => panic!("unknown entity {other}"),
            }),
            Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(depth, 0, "every element closed");
    out
}

/// The plotted run of a lesson, its `eps^n` window at the start.
fn lesson_plotted(id: &str) -> (Plotted, String) {
    let lesson = LESSONS.iter().find(|l| l.id() == id).unwrap();
    let scenario = lesson.scenario().unwrap();
    let run = Run::compute(&scenario, false).unwrap();
    let mut plotted = Plotted::from_run(&run);
    plotted.set_eps_window(&run.input, 0.0);
    (plotted, scenario.name.clone())
}

#[test]
fn each_plots_svg_parses_and_has_its_title_axes_legend_and_a_polyline_per_series() {
    let (plotted, name) = lesson_plotted("sec3_3_skew_dual_axis");
    for plot in FigurePlot::ALL {
        let fig = figure(plot, &plotted, &name);
        for size in FigureSize::PRESETS {
            let svg = to_svg(&fig, size, Background::Light);
            let p = parse(&svg);
            assert_eq!(p.width, size.width.to_string(), "{plot:?}");
            assert_eq!(p.height, size.height.to_string(), "{plot:?}");
            assert!(p.has_text(&fig.title), "{plot:?}: {}", fig.title);
            assert!(p.has_text(&name));
            assert!(
                p.has_text(&fig.x_label) && p.has_text(&fig.y_label),
                "{plot:?}"
            );
            for item in &fig.legend {
                assert!(p.has_text(&item.text), "{plot:?}: legend {}", item.text);
            }
            let lines = fig
                .series
                .iter()
                .filter(|s| matches!(s.shape, Shape::Line(_) | Shape::Filled(_)))
                .count();
            assert!(
                p.count("polyline") >= lines,
                "{plot:?}: {}",
                p.count("polyline")
            );
            assert!(fig.note.is_none(), "{plot:?}: {:?}", fig.note);
            // Ticks with numbers on both axes.
            let ticks = p
                .elements
                .iter()
                .filter(|e| e.1.iter().any(|a| a.1 == "tick"));
            assert!(ticks.count() >= 4, "{plot:?}");
        }
    }
    let position = figure(FigurePlot::Position, &plotted, &name);
    assert!(position.y_label.contains("(m)") || position.y_label.contains("(nmi)"));
}

/// The points of every polyline, px.
fn polylines(p: &Parsed) -> Vec<Vec<[f64; 2]>> {
    p.elements
        .iter()
        .filter(|e| e.0 == "polyline")
        .map(|e| {
            let points = &e.1.iter().find(|a| a.0 == "points").unwrap().1;
            points
                .split(' ')
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    [x.parse().unwrap(), y.parse().unwrap()]
                })
                .collect()
        })
        .collect()
}

#[test]
fn a_polyline_maps_the_data_to_the_chosen_size() {
    let plotted = Plotted {
        position_error_m: (0..=72)
            .map(|i| [f64::from(i), 10.0 * f64::from(i)])
            .collect(),
        ..Default::default()
    };
    let fig = figure(FigurePlot::Position, &plotted, "ramp");
    assert_eq!(fig.x_range, (0.0, 72.0));
    for size in [FigureSize::DEFAULT, FigureSize::new(800, 500)] {
        let p = parse(&to_svg(&fig, size, Background::Dark));
        let map = mapping(&fig, size);
        let lines = polylines(&p);
        assert_eq!(lines.len(), 1);
        let line = &lines[0];
        let (first, last) = (line[0], line[line.len() - 1]);
        assert!((first[0] - map.px(0.0)).abs() < 0.06 && (last[0] - map.px(72.0)).abs() < 0.06);
        // The frame spans the size, less its margins.
        assert!(map.px(0.0) > 40.0 && map.px(72.0) < f64::from(size.width) - 5.0);
        assert!((map.px(72.0) - f64::from(size.width)).abs() < 40.0);
        // 360 m at 36 h: the 37th point.
        let at = line[36];
        assert!((at[0] - map.px(36.0)).abs() < 0.06);
        assert!((at[1] - map.py(360.0)).abs() < 0.06);
        assert!(map.py(0.0) > map.py(720.0), "y grows upwards");
    }
}

#[test]
fn a_dense_series_keeps_its_swing_in_about_two_points_per_column() {
    let n = 200_000;
    let plotted = Plotted {
        position_error_m: (0..n)
            .map(|i| {
                let t = 72.0 * i as f64 / n as f64;
                [t, 100.0 + 50.0 * (i as f64 * 0.9).sin()]
            })
            .collect(),
        ..Default::default()
    };
    let mut fig = figure(FigurePlot::Position, &plotted, "dense");
    // A static IMU's line (no trend window): the least and largest of each column.
    fig.trend_window = None;
    let size = FigureSize::DEFAULT;
    let p = parse(&to_svg(&fig, size, Background::Light));
    let points: usize = polylines(&p).iter().map(Vec::len).sum();
    assert!(points <= 2 * size.width as usize + 4, "{points}");
    let map = mapping(&fig, size);
    let ys: Vec<f64> = polylines(&p).concat().iter().map(|q| q[1]).collect();
    let top = ys.iter().copied().fold(f64::INFINITY, f64::min);
    let bottom = ys.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!((top - map.py(150.0)).abs() < 1.0 && (bottom - map.py(50.0)).abs() < 1.0);
}

#[test]
fn no_run_or_nan_samples_give_a_valid_svg_with_a_note() {
    let nan = Plotted {
        position_error_m: vec![[f64::NAN, f64::NAN]; 5],
        phi_arcsec: vec![[0.0, f64::NAN, f64::INFINITY, f64::NAN]; 5],
        eps_n_deg_h: vec![[f64::NAN; 4]; 3],
        ..Default::default()
    };
    for plotted in [Plotted::default(), nan] {
        for plot in FigurePlot::ALL {
            let fig = figure(plot, &plotted, "<empty & \"odd\">");
            let p = parse(&to_svg(&fig, FigureSize::new(1, 1), Background::Light));
            assert!(fig.note.is_some(), "{plot:?}");
            assert!(p.has_text(fig.note.as_deref().unwrap()), "{plot:?}");
            assert!(
                p.has_text("<empty & \"odd\">"),
                "{plot:?}: escaped and back"
            );
        }
    }
}

/// Writes the figures of the skew dual-axis lesson into `$RINS_FIGURE_DIR`, for a person to
/// look at (in a browser): `RINS_FIGURE_DIR=/tmp/figs cargo test --lib figure -- --ignored`.
#[test]
#[ignore = "writes figures for review; run with --ignored"]
fn figures_for_review() {
    let dir = std::env::var("RINS_FIGURE_DIR").unwrap_or_else(|_| "target/figures".into());
    std::fs::create_dir_all(&dir).unwrap();
    for (id, tag) in [
        ("sec3_3_skew_dual_axis", "skew"),
        ("sec3_1_one_direction", "single"),
    ] {
        let Some(_) = LESSONS.iter().find(|l| l.id() == id) else {
            continue;
        };
        let (plotted, name) = lesson_plotted(id);
        for plot in FigurePlot::ALL {
            let fig = figure(plot, &plotted, &name);
            for (bg, b) in [(Background::Light, "light"), (Background::Dark, "dark")] {
                let svg = to_svg(&fig, FigureSize::DEFAULT, bg);
                let path = format!("{dir}/figure-{tag}-{}-{b}.svg", plot.slug());
                std::fs::write(path, svg).unwrap();
            }
        }
    }
}

#[test]
fn a_dense_rotating_series_is_its_band_with_the_trend_inside() {
    let (plotted, name) = lesson_plotted("sec3_3_skew_dual_axis");
    let fig = figure(FigurePlot::Angles, &plotted, &name);
    assert!(fig.trend_window.is_some());
    let p = parse(&to_svg(&fig, FigureSize::DEFAULT, Background::Light));
    // phi's three bands; a trend per series.
    assert!(p.count("polygon") >= 3, "{}", p.count("polygon"));
    assert!(p.count("polyline") >= 6);
}

#[test]
fn superscripts_are_raised_and_the_text_reads_without_the_caret() {
    let (plotted, name) = lesson_plotted("sec3_1_one_direction");
    let fig = figure(FigurePlot::Eps, &plotted, &name);
    assert!(fig.y_label.contains("^n"), "{}", fig.y_label);
    let svg = to_svg(&fig, FigureSize::DEFAULT, Background::Light);
    assert!(!svg.contains("^n"), "a caret left in the SVG");
    let p = parse(&svg);
    let raised = p
        .elements
        .iter()
        .filter(|(name, attrs)| {
            name == "tspan"
                && attrs
                    .iter()
                    .any(|a| a.0 == "baseline-shift" && a.1 == "super")
        })
        .count();
    assert!(raised >= 1, "no superscript raised");
    assert!(p.has_text(&fig.y_label), "{}", fig.y_label);
    assert_eq!(plain("ε^n (°/h) and x^2, a ^ b"), "εn (°/h) and x2, a ^ b");
}

#[test]
fn a_band_is_drawn_through_its_columns_middles_not_as_steps() {
    let (plotted, name) = lesson_plotted("sec3_3_skew_dual_axis");
    let fig = figure(FigurePlot::Angles, &plotted, &name);
    let map = mapping(&fig, FigureSize::DEFAULT);
    let bands = fig
        .series
        .iter()
        .filter_map(|s| match &s.shape {
            Shape::Line(points) => svg::figure_band(points, &map, fig.trend_window),
            _ => None,
        })
        .flatten()
        .collect::<Vec<_>>();
    assert!(!bands.is_empty());
    for (band, _) in &bands {
        // The upper edge runs left to right, then the lower edge back: a staircase would have
        // vertical steps, two vertices at one x with different heights.
        let upper = &band[..band.len() / 2];
        let steps = upper
            .windows(2)
            .filter(|w| (w[0][0] - w[1][0]).abs() < 1e-9 && (w[0][1] - w[1][1]).abs() > 1e-9)
            .count();
        assert_eq!(
            steps,
            0,
            "{steps} vertical steps in a band of {}",
            upper.len()
        );
        assert!(upper.windows(2).all(|w| w[1][0] > w[0][0]), "x increases");
    }
}
