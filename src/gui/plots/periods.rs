//! The accumulation per period beside eq. (17): each period's `int eps^n dt` as a bar from
//! zero. While they fit, the three components' bars stand side by side; more periods than that
//! merge each component's bars into a filled area with its outline (still bars from zero, as
//! the lessons call them, not lines). A scheme back at its start only every few periods draws
//! each period of its cycle as a series of its own: periods that alternate read as two levels,
//! not as one block between them with the other components hidden behind it.

use super::computing::{pending_text, put_text};
use super::{
    legend_row, plot, time_cursor, x_axis, y_axis, y_label_for, Dash, LegendEntry, PlotCell,
    BAND_ALPHA,
};
use super::{ENU_COLORS, ENU_LIGHT};
use crate::gui::format::ordinal;
use crate::gui::model::Plotted;
use crate::gui::theme::ink_in;
use eframe::egui::{self, Color32};
use egui_plot::{Bar, BarChart, FilledArea, HLine, Line, LineStyle, PlotPoints, PlotUi};

const ENU: [&str; 3] = ["E", "N", "U"];

/// Most drawn periods shown as bars of their own (three a period, side by side); more are
/// merged into each component's filled area.
pub const MAX_SEPARATE_PERIODS: usize = 60;

/// Most periods of a cycle drawn as series of their own (a longer cycle is one series per
/// component: more would crowd the plot past reading).
pub const MAX_PHASES: usize = 4;

/// The merged bars' outline widths, E N U: each drawn over the one before, so that components
/// at the same level (two zeros) each leave a border of their own colour.
const OUTLINE_WIDTHS: [f32; 3] = [4.5, 2.7, 1.2];

/// The smallest half-span of the period plot's y axis, arcsec.
const MIN_PERIOD_SPAN_ARCSEC: f64 = 1e-5;

/// One series of the merged period plot: component `component` over the drawn periods that are
/// period `phase + 1` of their cycle.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodSeries {
    /// 0 E, 1 N, 2 U.
    pub component: usize,
    /// Which period of the cycle the series holds, from 0 (0 when the periods are one series).
    pub phase: usize,
    /// How many series the component is split into: the cycle's periods, or 1.
    pub phases: usize,
    /// `[k, int eps dt over period k]`, arcsec, k from 1.
    pub points: Vec<[f64; 2]>,
    /// Periods between two points of the series: each point's bar is this wide.
    pub span: f64,
}

/// How many series each component is split into: the scheme's cycle when it is back at its
/// start only every 2 ..= [`MAX_PHASES`] periods, else 1.
pub fn phases(plotted: &Plotted) -> usize {
    let cycle = plotted.cycle_periods;
    if (2..=MAX_PHASES).contains(&cycle) {
        cycle
    } else {
        1
    }
}

/// The series of the merged period plot, E's first: each component split by [`phases`]. The
/// drawn periods' stride is coprime with the cycle (`model::period_stride`), so every period of
/// the cycle has its series.
pub fn period_series(plotted: &Plotted) -> Vec<PeriodSeries> {
    let phases = phases(plotted);
    let span = (plotted.period_stride.max(1) * phases) as f64;
    let phase_of = |k: f64| (k.round().max(1.0) as usize - 1) % phases;
    (0..3)
        .flat_map(|component| {
            (0..phases).map(move |phase| PeriodSeries {
                component,
                phase,
                phases,
                points: plotted
                    .period_accumulation_arcsec
                    .iter()
                    .filter(|v| phase_of(v[0]) == phase)
                    .map(|v| [v[0], v[component + 1]])
                    .collect(),
                span,
            })
        })
        .filter(|s| !s.points.is_empty())
        .collect()
}

/// Where the period plot's cursor goes at time `t_s`: the period the time is in, numbered from
/// 1; none for a static IMU, which has no period.
pub fn period_cursor(plotted: &Plotted, t_s: f64) -> Option<f64> {
    (plotted.rotates && plotted.period_s > 0.0).then(|| (t_s / plotted.period_s).floor() + 1.0)
}

/// The accumulation per period's legend: the three components (each period of a cycle when
/// they are drawn apart) and eq. (17), or what a static IMU has instead.
fn periods_legend(ui: &mut egui::Ui, plotted: &Plotted, merged: bool) -> egui::Rect {
    if !plotted.rotates {
        // A static IMU has no period: say so where the bars would be.
        let entry = LegendEntry::new(
            Color32::GRAY,
            Dash::Bar,
            "static IMU: no rotation period, nothing accumulates per period",
        );
        return legend_row(ui, &[entry]);
    }
    let phases = if merged { phases(plotted) } else { 1 };
    let mut entries: Vec<_> = if phases > 1 {
        (0..phases)
            .map(|phase| {
                let (colors, dash) = phase_look(phase);
                let text = format!("∫ε dt E N U, {}", phase_words(phase, phases));
                LegendEntry::many(colors, dash, text).hover(
                    "The scheme is back at its start only every few periods: each period of \
                     the cycle is drawn as bars of its own, so that periods that alternate \
                     show both their levels.",
                )
            })
            .collect()
    } else {
        (0..3)
            .map(|c| {
                let text = format!("∫ε_{} dt per period", ENU[c]);
                LegendEntry::new(ENU_COLORS[c], Dash::Bar, text)
            })
            .collect()
    };
    if plotted.closed_form_arcsec.is_some() {
        entries.push(LegendEntry::many(
            &ENU_LIGHT,
            Dash::Dashed,
            "eq. (17), E N U",
        ));
    }
    legend_row(ui, &entries)
}

/// Which periods of the run series `phase` of `phases` holds, in words: "odd periods", "even
/// periods", "period 2 of each 3".
fn phase_words(phase: usize, phases: usize) -> String {
    match (phase, phases) {
        (0, 2) => "odd periods".to_owned(),
        (1, 2) => "even periods".to_owned(),
        _ => format!("period {} of each {phases}", phase + 1),
    }
}

/// The colours and dash of the outline of period `phase + 1` of a cycle: the first solid in
/// the components' colours, the others dashed in their light shades (drawn over the first,
/// they leave it visible where the two lie at the same level).
fn phase_look(phase: usize) -> (&'static [Color32; 3], Dash) {
    if phase == 0 {
        (&ENU_COLORS, Dash::Bar)
    } else {
        (&ENU_LIGHT, Dash::Dashed)
    }
}

/// The y range of the period plot, arcsec: the accumulations and eq. (17), zero included.
fn periods_range(plotted: &Plotted) -> (f64, f64) {
    let (lo, hi) = plotted
        .period_accumulation_arcsec
        .iter()
        .flat_map(|v| v[1..].iter().copied())
        .chain(plotted.closed_form_arcsec.into_iter().flatten())
        .filter(|v| v.is_finite())
        .fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    // A floor on the span: where the accumulations cancel (eq. 24) they are rounding, ~1e-13
    // arcsec, and must read as zero, not fill the plot. Real residues are larger (eq. 22's is
    // ~1e-4 arcsec per 60 s period).
    if hi - lo < MIN_PERIOD_SPAN_ARCSEC {
        (-MIN_PERIOD_SPAN_ARCSEC, MIN_PERIOD_SPAN_ARCSEC)
    } else {
        (lo * 1.05, hi * 1.05)
    }
}

/// The accumulation per period beside eq. (17), `width` wide, with its legend; the cursor at
/// the period of `t_s`, `over` drawn over the bars (the lesson's marks, the heights `room`
/// in view); where it went in `cell`. Returns a clicked time, s.
pub(super) fn periods_plot(
    ui: &mut egui::Ui,
    plotted: &Plotted,
    t_s: f64,
    width: f32,
    cell: &mut PlotCell,
    over: impl FnOnce(&mut PlotUi<'_>),
    room: &[f64],
) -> Option<f64> {
    let merged = plotted.period_accumulation_arcsec.len() > MAX_SEPARATE_PERIODS;
    cell.legend = periods_legend(ui, plotted, merged);
    let (lo, hi) = periods_range(plotted);
    let x_label = periods_x_label(plotted);
    let height = ui.available_height().max(80.0);
    let (y_label, y_name) = y_label_for(ui, "per period (arcsec)", "arcsec", height);
    cell.y_name = y_name;
    let periods = room
        .iter()
        .fold(plot("plot_periods", width, height, true), |p, &y| {
            p.include_y(y)
        })
        .include_y(lo)
        .include_y(hi)
        .custom_x_axes(vec![x_axis(&x_label, true)])
        .custom_y_axes(vec![y_axis(&y_label)]);
    let resp = crate::gui::touch::plot(ui, "plot_periods", periods).show(ui, |p| {
        if merged {
            merged_bars(p, plotted);
        } else {
            separate_bars(p, plotted);
        }
        closed_form_lines(p, plotted);
        over(p);
        let cursor = period_cursor(plotted, t_s);
        time_cursor(p, cursor, |k| (k - 0.5).max(0.0) * plotted.period_s)
    });
    cell.set_plot(ui, resp.response.rect);
    pending_periods_text(ui, plotted, resp.response.rect);
    resp.inner
}

/// While the periods are still computing (or after a cancel): says so over the plot while it
/// has no bars, in its top right corner once it has some.
fn pending_periods_text(ui: &mut egui::Ui, plotted: &Plotted, plot_rect: egui::Rect) {
    let area = if plotted.period_accumulation_arcsec.is_empty() {
        plot_rect
    } else {
        let size = egui::vec2(180.0f32.min(plot_rect.width() - 8.0), 20.0);
        egui::Rect::from_min_size(plot_rect.right_top() + egui::vec2(-size.x - 4.0, 4.0), size)
    };
    put_text(ui, Some(area), pending_text(plotted.coverage));
}

/// The period axis's name: which periods are drawn (every k-th when there are too many), or
/// that a static IMU has none (the screen's plot and the exported figure alike).
pub fn periods_x_label(plotted: &Plotted) -> String {
    if !plotted.rotates {
        "period k: none".to_owned()
    } else if plotted.period_stride > 1 {
        format!("period k (every {} shown)", ordinal(plotted.period_stride))
    } else {
        "period k".to_owned()
    }
}

/// Where the bar of component `c` over period `k` stands: its three bars side by side, E left
/// of N left of U, while they are separate; at `k` once they are merged.
pub fn bar_x(plotted: &Plotted, k: f64, c: usize) -> f64 {
    if plotted.period_accumulation_arcsec.len() > MAX_SEPARATE_PERIODS {
        k
    } else {
        k + (c as f64 - 1.0) * bar_width(plotted)
    }
}

/// The width of a separate bar, periods.
fn bar_width(plotted: &Plotted) -> f64 {
    0.28 * plotted.period_stride as f64
}

/// Each drawn period's three bars side by side.
fn separate_bars(p: &mut PlotUi<'_>, plotted: &Plotted) {
    let bar_width = bar_width(plotted);
    for c in 0..3 {
        let bars: Vec<Bar> = plotted
            .period_accumulation_arcsec
            .iter()
            .map(|v| Bar::new(bar_x(plotted, v[0], c), v[c + 1]).width(bar_width))
            .collect();
        let name = format!("∫ε_{} dt over period k", ENU[c]);
        let color = ink_in(p.ctx(), ENU_COLORS[c]);
        p.bar_chart(BarChart::new(name, bars).color(color));
    }
}

/// Each series' bars merged: a light fill from zero, then every outline over every fill (no
/// fill hides a line).
fn merged_bars(p: &mut PlotUi<'_>, plotted: &Plotted) {
    let series = period_series(plotted);
    for s in &series {
        let (xs, lo, hi) = bar_area(s);
        let color = ink_in(p.ctx(), ENU_COLORS[s.component]).gamma_multiply(BAND_ALPHA);
        p.add(
            FilledArea::new(format!("{}: bars", series_name(s)), &xs, &lo, &hi)
                .fill_color(color)
                .allow_hover(false),
        );
    }
    for s in &series {
        let (colors, dash) = phase_look(s.phase);
        let line = Line::new(series_name(s), staircase(s))
            .color(ink_in(p.ctx(), colors[s.component]))
            .width(OUTLINE_WIDTHS[s.component]);
        p.line(if dash == Dash::Dashed {
            line.style(LineStyle::dashed_loose())
        } else {
            line
        });
    }
}

fn series_name(s: &PeriodSeries) -> String {
    if s.phases > 1 {
        let which = phase_words(s.phase, s.phases);
        format!("∫ε_{} dt over period k, {which}", ENU[s.component])
    } else {
        format!("∫ε_{} dt over period k", ENU[s.component])
    }
}

/// A series' merged bars as an area: from zero to each value, across the point's span.
fn bar_area(s: &PeriodSeries) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let half = 0.5 * s.span;
    let mut xs = Vec::with_capacity(2 * s.points.len());
    let mut lo = Vec::with_capacity(xs.capacity());
    let mut hi = Vec::with_capacity(xs.capacity());
    for &[k, v] in &s.points {
        for x in [k - half, k + half] {
            xs.push(x);
            lo.push(v.min(0.0));
            hi.push(v.max(0.0));
        }
    }
    (xs, lo, hi)
}

/// A series' outline: each value held across its point's span, so it reads as steps.
fn staircase(s: &PeriodSeries) -> PlotPoints<'static> {
    let half = 0.5 * s.span;
    s.points
        .iter()
        .flat_map(|&[k, v]| [[k - half, v], [k + half, v]])
        .collect()
}

/// Eq. (17)'s closed form as dashed lines in the components' light shades.
fn closed_form_lines(p: &mut PlotUi<'_>, plotted: &Plotted) {
    if let Some(cf) = plotted.closed_form_arcsec {
        for c in 0..3 {
            p.hline(
                HLine::new(format!("eq. (17) closed form, {}", ENU[c]), cf[c])
                    .color(ink_in(p.ctx(), ENU_LIGHT[c]))
                    .style(LineStyle::dashed_loose()),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn alternating(count: usize, stride: usize) -> Plotted {
        Plotted {
            period_s: 160.0,
            rotates: true,
            cycle_periods: 2,
            period_stride: stride,
            period_accumulation_arcsec: (0..count)
                .step_by(stride)
                .map(|k| {
                    let sign = if k % 2 == 0 { -1.0 } else { 1.0 };
                    [k as f64 + 1.0, 2.6 * sign, -55.8, 31.5 * sign]
                })
                .collect(),
            ..Default::default()
        }
    }

    #[test]
    fn alternating_periods_are_two_series_of_one_sign_each() {
        let plotted = alternating(1620, 3);
        let series = period_series(&plotted);
        assert_eq!(series.len(), 6);
        for s in &series {
            assert_eq!((s.phases, s.span), (2, 6.0));
            let want = if s.phase == 0 { -1.0 } else { 1.0 };
            if s.component != 1 {
                assert!(s.points.iter().all(|p| p[1].signum() == want), "{s:?}");
            }
            assert!(s.points.len() >= 269, "{}", s.points.len());
        }
        // A scheme back at its start every period: one series a component.
        let mut one = plotted;
        one.cycle_periods = 1;
        let series = period_series(&one);
        assert_eq!(series.len(), 3);
        assert!(series.iter().all(|s| s.phases == 1 && s.span == 3.0));
    }

    #[test]
    fn a_static_imu_has_no_period_cursor() {
        let mut plotted = alternating(10, 1);
        assert_eq!(period_cursor(&plotted, 500.0), Some(4.0));
        plotted.rotates = false;
        assert_eq!(period_cursor(&plotted, 500.0), None);
    }
}
