//! The error budget under calibration uncertainty: each term's 1-sigma (editable, the
//! scenario's `<table>_sigma` fields), the mean with 1-sigma and 95 % bands on the angle and
//! position errors over the run (exact, from one run per term: the error model is linear), each
//! term's share of the final position variance ("what to calibrate first"), and a Monte Carlo of
//! the full engine as a check: the histogram of the final position error with the budget's
//! density over it.

use super::widgets::{heading, is_one_column, side_by_side};
use super::DesignAction;
use crate::design::budget::Budget;
use crate::design::budget::BudgetList;
use crate::design::job::Job;
use crate::design::monte_carlo::{rms, MonteCarloList, DEFAULT_DRAWS, DEFAULT_SEED};
use crate::engine::earth::EarthAtLatitude;
use crate::engine::mounting::ARCSEC_PER_RAD;
use crate::gui::format::{format_m, length_unit};
use crate::gui::model::S_PER_H;
use crate::gui::plots::{
    self, dense_series, legend_row, Dash, LegendEntry, SeriesStyle, ENU_COLORS,
};
use crate::gui::theme::{ink, ink_in, text_ink};
use crate::scenario::{ErrorTable, ErrorTerm, Scenario};
use eframe::egui::{self, Color32, Pos2, Rect, RichText, Sense, Vec2};
use egui_plot::{Bar, BarChart, FilledArea, Line, PlotPoints};

/// Most Monte Carlo draws the view accepts.
pub const MAX_DRAWS: usize = 100_000;

/// 95 % of a normal variable lies within this many sigma.
pub const SIGMA_95: f64 = 1.96;
/// The height of each plot in one column (a phone), points.
const ONE_COLUMN_PLOT_HEIGHT: f32 = 220.0;
/// Bins of the Monte Carlo histogram.
pub const HISTOGRAM_BINS: usize = 40;
/// Terms listed by name in the share chart; the rest are summed.
const SHARE_ROWS: usize = 12;
const ENU: [&str; 3] = ["E", "N", "U"];

/// What the Monte Carlo check draws: how many, and from which seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawSettings {
    /// Number of draws, 1 ..= [`MAX_DRAWS`].
    pub draws: usize,
    /// The draws' seed: with the same scenario and number, the same draws as
    /// `rins-explorer budget FILE --monte-carlo N --seed S`.
    pub seed: u64,
}

impl Default for DrawSettings {
    /// The command line's defaults.
    fn default() -> Self {
        Self {
            draws: DEFAULT_DRAWS,
            seed: DEFAULT_SEED,
        }
    }
}

/// The largest seed the field takes: every integer up to it is exact in the `f64` a drag
/// value edits (the command line takes any `u64`).
pub const MAX_SEED: u64 = 1 << 53;

/// The view's own settings.
#[derive(Clone, Debug)]
pub struct BudgetUi {
    /// Which `phi` component the angle plot shows (0 E, 1 N, 2 U).
    pub angle_component: usize,
    /// The message of a refused sigma.
    pub sigma_error: Option<String>,
    /// The budget's density of the final position error over the histogram's range, with the
    /// covariance, mean and range it is for (a near-singular covariance takes many points).
    pdf_cache: Option<PdfCache>,
}

#[derive(Clone, Debug)]
struct PdfCache {
    key: (nalgebra::Matrix2<f64>, nalgebra::Vector2<f64>, [f64; 2]),
    points: Option<Vec<[f64; 2]>>,
}

/// The rms position error's colour (the main view's position colour).
const RMS_COLOR: Color32 = Color32::from_rgb(230, 170, 80);

/// The Monte Carlo histogram's colour.
const MC_COLOR: Color32 = Color32::from_rgb(95, 150, 245);

/// Points of the density curve.
const PDF_POINTS: usize = 200;

/// The budget's density of the final position error at [`PDF_POINTS`] radii over `min_m ..= max_m`,
/// `[r_m, density_per_m]`, recomputed only when the budget or the range changes; `None` when
/// the covariance is singular (one term, or all along one line).
fn cached_pdf<'a>(
    cache: &'a mut Option<PdfCache>,
    budget: &Budget,
    min_m: f64,
    max_m: f64,
) -> Option<&'a Vec<[f64; 2]>> {
    let key = (
        budget.final_position_covariance_m2,
        budget.final_position_mean_m,
        [min_m, max_m],
    );
    if cache.as_ref().is_none_or(|c| c.key != key) {
        let points = (0..=PDF_POINTS)
            .map(|i| {
                let r = min_m + (max_m - min_m) * i as f64 / PDF_POINTS as f64;
                budget.position_error_pdf(r).map(|p| [r, p])
            })
            .collect();
        *cache = Some(PdfCache { key, points });
    }
    cache.as_ref().and_then(|c| c.points.as_ref())
}

impl Default for BudgetUi {
    fn default() -> Self {
        Self {
            angle_component: 2,
            sigma_error: None,
            pdf_cache: None,
        }
    }
}

/// A mean and its bands over the run, `t` in hours.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Bands {
    /// Times, h.
    pub t_h: Vec<f64>,
    /// The mean.
    pub mean: Vec<f64>,
    /// One sigma.
    pub sigma: Vec<f64>,
}

impl Bands {
    /// `mean + k sigma` at each time.
    pub fn offset(&self, k: f64) -> Vec<f64> {
        self.mean
            .iter()
            .zip(&self.sigma)
            .map(|(m, s)| m + k * s)
            .collect()
    }
}

/// `phi` component `c` (arcsec) of the budget's series.
pub fn angle_bands(budget: &Budget, c: usize) -> Bands {
    let c = c.min(2);
    Bands {
        t_h: budget.series.iter().map(|s| s.t_s / S_PER_H).collect(),
        mean: budget
            .series
            .iter()
            .map(|s| s.mean.phi_n[c] * ARCSEC_PER_RAD)
            .collect(),
        sigma: budget
            .series
            .iter()
            .map(|s| s.sigma.phi_n[c] * ARCSEC_PER_RAD)
            .collect(),
    }
}

/// The North (`north = true`) or East position error (m) of the budget's series.
pub fn position_bands(budget: &Budget, earth: &EarthAtLatitude, north: bool) -> Bands {
    let scales = earth.metres_per_rad_north_east();
    let scale = if north { scales.x } else { scales.y };
    let pick = |x: &crate::engine::navigation::NavErrorState| {
        if north {
            x.dlat_rad
        } else {
            x.dlon_rad
        }
    };
    Bands {
        t_h: budget.series.iter().map(|s| s.t_s / S_PER_H).collect(),
        mean: budget
            .series
            .iter()
            .map(|s| scale * pick(&s.mean))
            .collect(),
        sigma: budget
            .series
            .iter()
            .map(|s| scale * pick(&s.sigma))
            .collect(),
    }
}

/// A histogram over `min ..= max` as a density: `(bin centre, width, density)`, with
/// `sum density * width` the fraction of the values inside the range.
pub fn histogram(values: &[f64], bins: usize, min: f64, max: f64) -> Vec<(f64, f64, f64)> {
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    if finite.is_empty() || bins == 0 || !(min.is_finite() && max.is_finite() && max > min) {
        return Vec::new();
    }
    let width = (max - min) / bins as f64;
    let mut counts = vec![0usize; bins];
    // Values past `max` are left out of the bins but kept in `n`: the bars stay a density of
    // the whole sample.
    for v in &finite {
        if *v < min {
            continue;
        }
        if let Some(c) = counts.get_mut(((v - min) / width).floor() as usize) {
            *c += 1;
        }
    }
    let n = finite.len() as f64;
    counts
        .into_iter()
        .enumerate()
        .map(|(i, c)| {
            (
                min + (i as f64 + 0.5) * width,
                width,
                c as f64 / (n * width),
            )
        })
        .collect()
}

/// Draws the view; an accepted sigma edit asks to make the edited scenario current.
pub fn budget_ui(
    ui: &mut egui::Ui,
    state: &mut BudgetUi,
    budget: Option<&Job<BudgetList>>,
    monte_carlo: Option<&Job<MonteCarloList>>,
    draws: &mut DrawSettings,
    scenario: &Scenario,
) -> Option<DesignAction> {
    heading(
        ui,
        "Error budget",
        "Each term known to within its 1-sigma. The model is linear, so one run per term gives \
         the mean and covariance of the whole error exactly; the Monte Carlo draws every term at \
         random and runs the full engine, as a check.",
    );
    if is_one_column(ui) {
        // A phone: the sigmas above the results, all in the page's scroll (issue 16: the
        // sigmas were an inner scroll area 60 points tall, the results right of the screen).
        let action = sigma_editor(ui, state, scenario);
        ui.separator();
        results_ui(ui, state, budget, monte_carlo, draws, true);
        return action;
    }
    let mut action = None;
    let height = ui.available_height();
    ui.horizontal_top(|ui| {
        let editor_w = if ui.available_width() < 1000.0 {
            220.0
        } else {
            290.0
        };
        ui.vertical(|ui| {
            ui.set_width(editor_w);
            ui.set_height(height);
            egui::ScrollArea::vertical()
                .id_salt("sigma_editor")
                .auto_shrink([false, false])
                .show(ui, |ui| {
                    action = sigma_editor(ui, state, scenario);
                });
        });
        ui.separator();
        ui.vertical(|ui| {
            results_ui(ui, state, budget, monte_carlo, draws, false);
        });
    });
    action
}

/// Each term's sigma, from the term (a button that sets them all).
type SigmaOf = fn(ErrorTerm) -> f64;

fn sigma_editor(
    ui: &mut egui::Ui,
    state: &mut BudgetUi,
    scenario: &Scenario,
) -> Option<DesignAction> {
    ui.label(RichText::new("1-sigma of each term").strong())
        .on_hover_text("The scenario's [<table>_sigma] tables; zero: the term is known exactly.");
    let mut edited = every_sigma_buttons(ui, scenario);
    if let Some(e) = &state.sigma_error {
        ui.colored_label(ui.visuals().error_fg_color, format!("refused: {e}"));
    }
    for table in ErrorTable::ALL {
        edited = table_sigmas_ui(ui, table, scenario).or(edited);
    }
    let s = edited?;
    match s.validate() {
        Ok(()) => {
            state.sigma_error = None;
            Some(DesignAction::Load {
                scenario: s,
                notice: None,
                show_run: false,
            })
        }
        Err(e) => {
            state.sigma_error = Some(e.to_string());
            None
        }
    }
}

/// Buttons that set every sigma at once, each from the term; returns the scenario a click made.
fn every_sigma_buttons(ui: &mut egui::Ui, scenario: &Scenario) -> Option<Scenario> {
    let every_sigma: [(&str, &str, SigmaOf); 2] = [
        (
            "all at unit size",
            "Every sigma at the matrix's unit size: 1\", 0.01 °/h, 10 ppm, 10 µg.",
            |t| t.table.unit_size(),
        ),
        ("clear", "Every sigma zero.", |_| 0.0),
    ];
    let mut edited = None;
    ui.horizontal(|ui| {
        for (label, tooltip, sigma_of) in every_sigma {
            if ui.small_button(label).on_hover_text(tooltip).clicked() {
                let mut s = scenario.clone();
                for t in ErrorTerm::all() {
                    *s.sigma_mut(t) = sigma_of(t);
                }
                edited = Some(s);
            }
        }
    });
    edited
}

/// One table's sigmas beside their values; returns the scenario an edit made.
fn table_sigmas_ui(ui: &mut egui::Ui, table: ErrorTable, scenario: &Scenario) -> Option<Scenario> {
    let mut edited = None;
    ui.add_space(3.0);
    ui.label(RichText::new(format!("{}  ({})", table.key(), table.unit())).strong());
    egui::Grid::new(("sigma_grid", table.key()))
        .num_columns(3)
        .spacing([8.0, 2.0])
        .show(ui, |ui| {
            for (component, key) in table.components().iter().enumerate() {
                let term = ErrorTerm { table, component };
                let label = ui.label(super::matrix_view::term_label(term));
                let mut sigma = scenario.sigma(term);
                let r = ui
                    .add(
                        egui::DragValue::new(&mut sigma)
                            .range(0.0..=table.max_abs())
                            .speed(table.unit_size() * 0.05)
                            .prefix("σ "),
                    )
                    .labelled_by(label.id)
                    .on_hover_text(term.sigma_name());
                ui.weak(format!("value {:+}", scenario.value(term)))
                    .on_hover_text(format!("{}.{key}: the nominal value", table.key()));
                ui.end_row();
                if r.changed() {
                    let mut s = scenario.clone();
                    *s.sigma_mut(term) = sigma;
                    edited = Some(s);
                }
            }
        });
    edited
}

/// Opacity of the 95 % and the 1-sigma bands.
const BAND_95_ALPHA: f32 = 0.18;
const BAND_1_ALPHA: f32 = 0.35;

/// The legend entries of one [`bands_into`]: its mean and its two bands.
fn band_entries(name: &str, color: Color32) -> [LegendEntry; 3] {
    [
        LegendEntry::new(color, Dash::Solid, format!("{name} mean")).hover(
            "The mean over the draws (the nominal run). Where the run has more samples than \
             the plot has pixels, the mean over two scheme periods: zoom in for the swing.",
        ),
        LegendEntry::new(color.gamma_multiply(BAND_1_ALPHA * 2.0), Dash::Bar, "1σ"),
        LegendEntry::new(color.gamma_multiply(BAND_95_ALPHA * 2.0), Dash::Bar, "95 %"),
    ]
}

fn bands_into(
    p: &mut egui_plot::PlotUi<'_>,
    name: &str,
    bands: &Bands,
    color: Color32,
    window_h: Option<f64>,
) {
    // The bands in the shade the mean's line has (a light theme's darker).
    let color = ink_in(p.ctx(), color);
    let lo95 = bands.offset(-SIGMA_95);
    let hi95 = bands.offset(SIGMA_95);
    let lo1 = bands.offset(-1.0);
    let hi1 = bands.offset(1.0);
    p.add(
        FilledArea::new(format!("{name} 95 %"), &bands.t_h, &lo95, &hi95)
            .fill_color(color.gamma_multiply(BAND_95_ALPHA)),
    );
    p.add(
        FilledArea::new(format!("{name} 1σ"), &bands.t_h, &lo1, &hi1)
            .fill_color(color.gamma_multiply(BAND_1_ALPHA)),
    );
    let mean: Vec<[f64; 2]> = bands
        .t_h
        .iter()
        .zip(&bands.mean)
        .map(|(&t, &m)| [t, m])
        .collect();
    // The trend alone where the series is dense: the sigma bands already fill the plot, a
    // band of the mean's swing over them would hide them.
    let style = SeriesStyle {
        band_alpha: 0.0,
        ..SeriesStyle::solid(color, 1.8)
    };
    dense_series(p, &format!("{name} mean"), &mean, style, window_h);
}

/// What the two band plots share: their size, the run's time range and linked axis, and the
/// mean's envelope window.
struct BandsFrame {
    width: f32,
    height: f32,
    duration_h: f64,
    link: egui::Id,
    /// Two scheme periods, as in the main plots; `None` for a static IMU.
    window_h: Option<f64>,
}

impl BandsFrame {
    /// A plot over the run, its time axis linked to the other's.
    fn plot(&self, id: &str, y_label: &str) -> egui_plot::Plot<'static> {
        plots::plot(id, self.width, self.height, false)
            .link_axis(self.link, [true, false])
            .custom_x_axes(vec![plots::x_axis("t (h)", false)])
            .custom_y_axes(vec![plots::y_axis(y_label)])
            .include_x(0.0)
            .include_x(self.duration_h)
    }
}

fn results_ui(
    ui: &mut egui::Ui,
    state: &mut BudgetUi,
    budget_job: Option<&Job<BudgetList>>,
    mc_job: Option<&Job<MonteCarloList>>,
    draws: &mut DrawSettings,
    one_column: bool,
) {
    let Some(job) = budget_job else {
        return;
    };
    if let Some(e) = job.error() {
        ui.colored_label(ui.visuals().error_fg_color, e.to_string());
        return;
    }
    let Some(budget) = job.result() else {
        ui.horizontal(|ui| {
            ui.spinner();
            ui.label(job.progress_text());
        });
        return;
    };
    if budget.terms.is_empty() && budget.noise.is_empty() {
        ui.colored_label(
            text_ink(ui.visuals(), Color32::from_rgb(230, 190, 120)),
            "No term has a sigma yet: set some on the left (or \"all at unit size\"). The plots \
             show the nominal run alone.",
        );
    }
    let Ok(earth) = job.list().scenario.to_input().map(|i| i.earth()) else {
        return;
    };
    let spacing = ui.spacing().item_spacing;
    let (width, height) = if one_column {
        // The page scrolls: the window's width, a height to read a plot on a phone.
        (ui.available_width(), ONE_COLUMN_PLOT_HEIGHT)
    } else {
        (
            ((ui.available_width() - spacing.x) / 2.0).max(200.0),
            ((ui.available_height() - spacing.y - 30.0) / 2.0).max(160.0),
        )
    };
    let frame = BandsFrame {
        width,
        height,
        duration_h: job.list().scenario.run.duration_h,
        link: egui::Id::unique("budget_time_axis"),
        window_h: budget
            .nominal
            .rotation_period_s
            .map(|p| plots::ENVELOPE_PERIODS * p / S_PER_H),
    };
    angle_choice_ui(ui, state, budget);
    let c = state.angle_component.min(2);
    side_by_side(
        ui,
        one_column,
        |ui| angle_bands_ui(ui, &frame, budget, c),
        |ui| position_bands_ui(ui, &frame, budget, &earth),
    );
    side_by_side(
        ui,
        one_column,
        |ui| {
            ui.set_width(frame.width);
            shares_ui(ui, budget);
        },
        |ui| monte_carlo_ui(ui, state, budget, mc_job, draws, frame.width, frame.height),
    );
}

/// The angle plot's component, and the budget's numbers at the end of the run (wrapped: on a
/// narrow window the numbers go to the next line, not past the edge).
fn angle_choice_ui(ui: &mut egui::Ui, state: &mut BudgetUi, budget: &Budget) {
    ui.horizontal_wrapped(|ui| {
        ui.label("angle:");
        for (c, name) in ENU.iter().enumerate() {
            ui.selectable_value(&mut state.angle_component, c, format!("φ_{name}"));
        }
        ui.separator();
        let f = budget.final_sample();
        ui.label(format!(
            "at the end: rms position error {} (mean {}), σ φ_U {:.2}\"",
            format_m(f.position_error_m_rms),
            format_m(budget.final_position_mean_m.norm()),
            f.sigma.phi_n.z * ARCSEC_PER_RAD
        ));
    });
}

/// `phi` component `c`'s mean and bands over the run, with its legend.
fn angle_bands_ui(ui: &mut egui::Ui, frame: &BandsFrame, budget: &Budget, c: usize) {
    let bands = angle_bands(budget, c);
    ui.set_width(frame.width);
    legend_row(ui, &band_entries(&format!("φ_{}", ENU[c]), ENU_COLORS[c]));
    let plot = frame.plot("budget_angle", &format!("φ_{} (arcsec)", ENU[c]));
    crate::gui::touch::plot(ui, "budget_angle", plot).show(ui, |p| {
        bands_into(
            p,
            &format!("φ_{}", ENU[c]),
            &bands,
            ENU_COLORS[c],
            frame.window_h,
        )
    });
}

/// `bands` in `unit_m` metres per unit.
fn scaled(bands: &Bands, unit_m: f64) -> Bands {
    Bands {
        t_h: bands.t_h.clone(),
        mean: bands.mean.iter().map(|m| m / unit_m).collect(),
        sigma: bands.sigma.iter().map(|s| s / unit_m).collect(),
    }
}

/// The largest distance from zero the position plot reaches, m: the 95 % bands and the rms.
fn position_peak_m(bands: &[&Bands], budget: &Budget) -> f64 {
    let band_peak = bands
        .iter()
        .flat_map(|b| b.offset(SIGMA_95).into_iter().chain(b.offset(-SIGMA_95)))
        .map(f64::abs);
    let rms_peak = budget.series.iter().map(|s| s.position_error_m_rms);
    band_peak
        .chain(rms_peak)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// The North and East position errors' means and bands over the run, and the rms position
/// error, with their legend; in km where they reach 10 km ([`length_unit`]).
fn position_bands_ui(
    ui: &mut egui::Ui,
    frame: &BandsFrame,
    budget: &Budget,
    earth: &EarthAtLatitude,
) {
    let north = position_bands(budget, earth, true);
    let east = position_bands(budget, earth, false);
    let (unit_m, unit) = length_unit(position_peak_m(&[&north, &east], budget));
    let (north, east) = (scaled(&north, unit_m), scaled(&east, unit_m));
    let rms: PlotPoints<'static> = budget
        .series
        .iter()
        .map(|s| [s.t_s / S_PER_H, s.position_error_m_rms / unit_m])
        .collect();
    ui.set_width(frame.width);
    let mut entries = band_entries("north", ENU_COLORS[1]).to_vec();
    entries.extend(band_entries("east", ENU_COLORS[0]));
    entries.push(LegendEntry::new(
        RMS_COLOR,
        Dash::Dashed,
        "rms |position error|",
    ));
    legend_row(ui, &entries);
    let plot = frame.plot("budget_position", &format!("position error ({unit})"));
    crate::gui::touch::plot(ui, "budget_position", plot.include_y(0.0)).show(ui, |p| {
        bands_into(p, "north", &north, ENU_COLORS[1], frame.window_h);
        bands_into(p, "east", &east, ENU_COLORS[0], frame.window_h);
        p.line(
            Line::new("rms |position error|", rms)
                .color(ink_in(p.ctx(), RMS_COLOR))
                .style(egui_plot::LineStyle::dashed_loose()),
        );
    });
}

/// The sorted share chart: "what to calibrate first".
fn shares_ui(ui: &mut egui::Ui, budget: &Budget) {
    ui.label(RichText::new("What to calibrate first").strong())
        .on_hover_text(
            "Each term's share of the variance of the final position error (the shares sum to \
             100 %): the top term is the one whose sigma a better calibration pays back most.",
        );
    if budget.terms.is_empty() && budget.noise.is_empty() {
        ui.weak("no term has a sigma");
        return;
    }
    let label_w = 130.0;
    let value_w = 60.0;
    let bar_w = (ui.available_width() - label_w - value_w - 10.0).max(60.0);
    let row_h = 17.0;
    let rows = share_rows(budget);
    let max = rows.iter().map(|r| r.2).fold(1e-12, f64::max);
    for (label, hover, share) in rows {
        let (rect, response) =
            ui.allocate_exact_size(Vec2::new(label_w + bar_w + value_w, row_h), Sense::hover());
        let painter = ui.painter_at(rect);
        let text = ui.visuals().text_color();
        // Painted, so named for screen readers (and tests) as the row's label.
        response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &label));
        painter.text(
            Pos2::new(rect.left(), rect.center().y),
            egui::Align2::LEFT_CENTER,
            &label,
            egui::FontId::proportional(12.0),
            text,
        );
        let w = (share / max).clamp(0.0, 1.0) as f32 * bar_w;
        let bar = Rect::from_min_size(
            Pos2::new(rect.left() + label_w, rect.top() + 2.0),
            Vec2::new(w.max(1.0), row_h - 4.0),
        );
        painter.rect_filled(bar, 2.0, ink(ui.visuals(), Color32::from_rgb(230, 170, 80)));
        painter.text(
            Pos2::new(rect.left() + label_w + bar_w + 6.0, rect.center().y),
            egui::Align2::LEFT_CENTER,
            format!("{:.1} %", share * 100.0),
            egui::FontId::monospace(12.0),
            text,
        );
        response.on_hover_text(hover);
    }
}

/// The share chart's rows, `(label, hover, share)`: the first [`SHARE_ROWS`] terms (constant
/// and noise together, largest share first; a noise term says it is noise), then the rest
/// together.
fn share_rows(budget: &Budget) -> Vec<(String, String, f64)> {
    let noise = budget.noise.iter().map(|n| {
        (
            // Short, so that "(noise)" is never cut off; the hover names the table.
            format!("{} {} (noise)", n.table.symbol(), n.axis.key()),
            format!(
                "{} = {} {}: random noise, which no calibration removes and no rotation \
                 cancels; only a better sensor lowers it",
                n.name(),
                n.value,
                n.table.unit()
            ),
            n.position_variance_share,
        )
    });
    let constant = budget.terms.iter().map(|t| {
        (
            super::matrix_view::term_label(t.term),
            format!(
                "{} = σ {} {}",
                t.term.sigma_name(),
                t.sigma,
                t.term.table.unit()
            ),
            t.position_variance_share,
        )
    });
    let mut all: Vec<(String, String, f64)> = constant.chain(noise).collect();
    all.sort_by(|a, b| b.2.total_cmp(&a.2));
    let mut rows: Vec<(String, String, f64)> = all.iter().take(SHARE_ROWS).cloned().collect();
    if all.len() > SHARE_ROWS {
        let rest: f64 = all.iter().skip(SHARE_ROWS).map(|r| r.2).sum();
        rows.push((
            format!("{} others", all.len() - SHARE_ROWS),
            "the rest together".to_owned(),
            rest,
        ));
    }
    rows
}

fn monte_carlo_ui(
    ui: &mut egui::Ui,
    state: &mut BudgetUi,
    budget: &Budget,
    job: Option<&Job<MonteCarloList>>,
    draws: &mut DrawSettings,
    width: f32,
    height: f32,
) {
    draws_header(ui, job, draws);
    let Some(job) = job else {
        return;
    };
    let values: Vec<f64> = job.outputs().iter().map(|(_, r)| *r).collect();
    if values.is_empty() {
        ui.weak("no draws (no term has a sigma and there is no random error)");
        return;
    }
    // Five sigma (the whole spread, sqrt of the covariance's trace) either side of the mean
    // distance: past it lies less than 1e-6 of the draws, and a range that does not move with
    // each draw keeps the density's points cached.
    let spread_m = budget.final_position_covariance_m2.trace().max(0.0).sqrt();
    let mean_m = budget.final_position_mean_m.norm();
    let min = (mean_m - 5.0 * spread_m).max(0.0);
    let max = (mean_m + 5.0 * spread_m).max(min + 1e-9);
    let bins = histogram(&values, HISTOGRAM_BINS, min, max);
    rms_line(
        ui,
        &values,
        job.list().seed,
        budget.final_sample().position_error_m_rms,
    );
    // Kilometres past 10 km: the axis labels of metres would not fit.
    let unit = length_unit(max);
    let pdf = cached_pdf(&mut state.pdf_cache, budget, min, max).map(|points| -> Vec<[f64; 2]> {
        points
            .iter()
            .map(|&[r, p]| [r / unit.0, p * unit.0])
            .collect()
    });
    legend_row(
        ui,
        &[
            LegendEntry::new(MC_COLOR, Dash::Bar, "Monte Carlo draws"),
            LegendEntry::new(RMS_COLOR, Dash::Solid, "budget density"),
        ],
    );
    histogram_plot(ui, &bins, pdf, unit, width, (height - 72.0).max(120.0));
}

/// The check's heading, the number of draws and their seed (editable: each restarts the
/// check) and its progress.
fn draws_header(ui: &mut egui::Ui, job: Option<&Job<MonteCarloList>>, draws: &mut DrawSettings) {
    // Wrapped: on a narrow window the progress goes to the next line, not past the edge.
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Monte Carlo check").strong())
            .on_hover_text(
                "Random draws of every term (value + sigma × a standard normal), each through the \
             full engine, not through the budget's responses.",
            );
        let label = ui.label("N");
        let mut n = draws.draws;
        let r = ui
            .add(
                egui::DragValue::new(&mut n)
                    .range(1..=MAX_DRAWS)
                    .speed(10.0),
            )
            .labelled_by(label.id)
            .on_hover_text("Number of draws (restarts the check).");
        if r.changed() {
            draws.draws = n.clamp(1, MAX_DRAWS);
        }
        seed_field(ui, draws);
        if let Some(job) = job {
            if job.is_finished() {
                ui.weak(format!("{} draws", job.done()));
            } else {
                ui.spinner();
                ui.weak(job.progress_text());
            }
        }
    });
}

/// The draws' seed, editable; its hover names the command line that draws the same.
fn seed_field(ui: &mut egui::Ui, draws: &mut DrawSettings) {
    let label = ui.label("seed");
    let mut seed = draws.seed;
    let r = ui
        .add(
            egui::DragValue::new(&mut seed)
                .range(0..=MAX_SEED)
                .speed(1.0),
        )
        .labelled_by(label.id)
        .on_hover_text(format!(
            "The draws' seed (restarts the check). The same scenario file gives the same draws \
             and the same rms with `rins-explorer budget FILE --monte-carlo {} --seed {}`; \
             {DEFAULT_SEED} is the command line's default.",
            draws.draws, draws.seed
        ));
    if r.changed() {
        draws.seed = seed.min(MAX_SEED);
    }
}

/// The draws' rms position error (the draws of `seed`) beside the budget's exact one.
fn rms_line(ui: &mut egui::Ui, values: &[f64], seed: u64, analytic_rms: f64) {
    let mc_rms = rms(values);
    ui.label(format!(
        "rms: Monte Carlo {} ({} draws) vs budget {} ({:+.1} %), seed {seed}",
        format_m(mc_rms),
        values.len(),
        format_m(analytic_rms),
        if analytic_rms > 0.0 {
            (mc_rms / analytic_rms - 1.0) * 100.0
        } else {
            0.0
        }
    ))
    .on_hover_text(
        "The sample rms scatters by about 1/sqrt(2N) relative (2 % at N = 1000) around the \
         budget's exact value.",
    );
}

/// The histogram of the draws' final position errors with the budget's density over it, in
/// `(metres per unit, unit)`.
fn histogram_plot(
    ui: &mut egui::Ui,
    bins: &[(f64, f64, f64)],
    pdf: Option<Vec<[f64; 2]>>,
    (unit_m, unit): (f64, &str),
    width: f32,
    height: f32,
) {
    let plot = plots::plot("budget_monte_carlo", width, height, false)
        .custom_x_axes(vec![plots::x_axis(
            &format!("final position error ({unit})"),
            false,
        )])
        .custom_y_axes(vec![plots::y_axis(&format!("density (1/{unit})"))])
        .include_y(0.0);
    crate::gui::touch::plot(ui, "budget_monte_carlo", plot).show(ui, |p| {
        let bars: Vec<Bar> = bins
            .iter()
            .map(|&(c, w, d)| Bar::new(c / unit_m, d * unit_m).width(w / unit_m * 0.95))
            .collect();
        p.bar_chart(BarChart::new("Monte Carlo draws", bars).color(ink_in(p.ctx(), MC_COLOR)));
        if let Some(pdf) = pdf {
            let points: PlotPoints<'static> = pdf.into_iter().collect();
            p.line(
                Line::new("budget density", points)
                    .color(ink_in(p.ctx(), RMS_COLOR))
                    .width(2.0),
            );
        }
    });
}
