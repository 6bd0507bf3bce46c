//! What the user asks of the app across its pieces of state: the panels say it, `app.rs`
//! carries it out in one place ([`crate::gui::RinsApp`]'s `apply`). A change within the piece
//! a panel draws (the playback's speed, the camera's orbit) the panel makes itself, through
//! that piece's methods.

use super::design::DesignAction;
use super::figure::{FigurePlot, FigureSize};
use super::model::RunOptions;

/// One request of the user's, as the panels gather them in a frame.
#[derive(Clone, Debug, PartialEq)]
// A few a frame at most, each moved once: a design action's scenario costs nothing here.
#[allow(clippy::large_enum_variant)]
pub enum Action {
    /// Open lesson `index` of [`super::lessons::LESSONS`].
    OpenLesson(usize),
    /// Open the file picker for a scenario file.
    OpenScenarioFile,
    /// Save the scenario as TOML.
    SaveScenario,
    /// Save the scheme as a PSINS turntable table.
    ExportPsins,
    /// Export the plotted time series as CSV.
    ExportCsv,
    /// Export an image of the whole window (PNG).
    ExportPng,
    /// Export one plot as an SVG figure of this size.
    ExportFigureSvg(FigurePlot, FigureSize),
    /// Export one plot as a PNG at the screen's size (the window's image cropped to it).
    ExportPlotPng(FigurePlot),
    /// Export the 3D view as a PNG at the screen's size.
    ExportView3dPng,
    /// Dismiss the notice in the top bar.
    DismissNotice,
    /// Back to the default camera and playback speed.
    ResetView,
    /// Move the time of the 3D view and the plot cursors, s.
    SetTime(f64),
    /// Compute the runs this way (the "whole cycles" and "exact" boxes).
    SetRunOptions(RunOptions),
    /// What a design view asks (a row's scheme, a cell's IMU, the schemes menu).
    Design(DesignAction),
    /// Start (`true`) or stop presenting.
    Present(bool),
    /// Open the lesson after the open one (the first without one).
    NextLesson,
    /// Open the lesson before the open one (the first without one).
    PreviousLesson,
    /// Play or pause the gimbal motion.
    TogglePlay,
    /// Stop the computing run (the time bar's Cancel; the scenario stays as it is).
    CancelRun,
    /// Start the cancelled run again (the time bar's Run).
    Rerun,
}

/// The actions of one frame, in the order they were asked.
pub type Actions = Vec<Action>;
