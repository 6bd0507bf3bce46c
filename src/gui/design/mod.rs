//! The design views of the app (issue 8): one IMU under every scheme ([`compare_view`]), which
//! error survives which scheme ([`matrix_view`]), and the error budget under calibration
//! uncertainty with its Monte Carlo check ([`budget_view`]), and the scheme search within
//! constraints ([`designer_view`], its own stepped search rather than a run list).
//!
//! Each view is a [`Job`] over a list of independent runs of [`crate::design`] (the lists the
//! command line runs whole), stepped a time box per frame while its tab is open: the UI stays live, progress shows, and a changed scenario
//! replaces the job (the old one is dropped unfinished, which is all cancelling takes). A job is
//! keyed by the part of the scenario it depends on, so loading a cell's or a row's scenario into
//! the main view does not throw away the matrix or the ranking it came from.

mod action;
pub mod budget_view;
mod column;
mod compare_table;
pub mod compare_view;
pub mod designer_plots;
pub mod designer_results;
pub mod designer_view;
mod jobs;
mod matrix_headers;
pub mod matrix_view;
mod palette;
mod tab;
mod views;
mod widgets;

pub use action::DesignAction;
pub use budget_view::MAX_DRAWS;
pub use column::{SchemeColumn, CUSTOM_LABEL};
pub use designer_view::DesignerSettings;
pub use jobs::{budget_key, compare_key, sensitivity_key};
pub use palette::{is_current, scheme_color, scheme_label};
pub use tab::DesignTab;
pub use views::DesignViews;
pub use widgets::file_label;
