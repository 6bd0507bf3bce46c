//! The plots: `eps^n` over a few periods, the accumulation per period beside eq. (17), and the
//! navigation error over the run. The run-wide plots share their time axis; every plot draws a
//! cursor at the current time, and a click on a plot moves the time there.
//!
//! Every axis always shows numbers: egui_plot's default grid steps by powers of ten and hides
//! the labels of a step closer than its label spacing, so a range like `-54.6 .. 0` on a short
//! plot showed only `0`. [`tick_marks`] picks 1-2-5 steps that leave room for a label instead,
//! and [`tick_label`] gives each the decimals its step needs. Legends are drawn above the plots
//! (never over the data) and show each line's dash.
//!
//! A series with more samples than the plot has pixel columns (72 h of a dual-axis scheme is
//! thousands of rotation cycles) is drawn by [`dense_series`] as the band of its least and
//! largest sample in each column, with the trend inside ([`envelope`]), recomputed for the range
//! in view: zoomed in, the same series is the real curve again.
//!
//! One idea per file under `plots/`: the axes and their ticks, where a plot went (its cell),
//! what a plot says where a computing run has no data yet,
//! the lesson's numbers marked on the plots, the legends, the dense series,
//! their envelopes, the period plot, and the panel of the four plots; their public items are
//! re-exported here.

mod axes;
mod cell;
mod computing;
mod cursor;
mod dense;
pub mod envelope;
mod legend;
pub mod marks;
mod panel;
pub mod periods;

pub use axes::{
    nice_step, plot, tick_label, tick_marks, x_axis, y_axis, y_label_fits, y_label_for, X_LABEL_PX,
    Y_LABEL_PX,
};
pub use cell::PlotCell;
pub use cursor::time_cursor;
pub use dense::{dense_series, SeriesStyle, BAND_ALPHA, ENVELOPE_COLUMN_PX};
pub use legend::{legend_row, Dash, LegendEntry, BAND_LEGEND, BAND_TOOLTIP};
pub use panel::{plots_ui, PlotsOutcome, ENVELOPE_PERIODS};

use eframe::egui::Color32;

/// Component colours, E N U: red, green, blue.
pub const ENU_COLORS: [Color32; 3] = [
    Color32::from_rgb(235, 95, 90),
    Color32::from_rgb(95, 205, 95),
    Color32::from_rgb(95, 150, 245),
];
/// The lighter shades of [`ENU_COLORS`] for the dashed companions of the solid lines (`int
/// eps^n dt` beside `phi`, eq. (17) beside the bars): the same hue, told apart by shade and
/// dash.
pub const ENU_LIGHT: [Color32; 3] = [
    Color32::from_rgb(250, 175, 170),
    Color32::from_rgb(175, 240, 175),
    Color32::from_rgb(170, 205, 255),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_dashed_companions_are_lighter_shades_of_the_same_hue() {
        for c in 0..3 {
            let (dark, light) = (ENU_COLORS[c], ENU_LIGHT[c]);
            let sum = |x: Color32| u32::from(x.r()) + u32::from(x.g()) + u32::from(x.b());
            assert!(sum(light) > sum(dark) + 100, "{c}");
            // The dominant channel stays the dominant channel: E red, N green, U blue.
            let dominant = |x: Color32| {
                let v = [x.r(), x.g(), x.b()];
                (0..3).max_by_key(|&i| v[i]).unwrap_or(0)
            };
            assert_eq!(dominant(dark), c);
            assert_eq!(dominant(light), c);
        }
    }
}
