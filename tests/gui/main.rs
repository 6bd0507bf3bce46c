//! The desktop and web app's tests (egui_kittest, the scene as plain data, the shaders through
//! naga, a wgpu snapshot): one test binary, so the GUI stack is linked once.
//!
//! Run one subject with a filter: `cargo test --test gui lessons::`.
// A failed unwrap is the test's report, in helpers as in `#[test]` functions.
#![allow(clippy::unwrap_used)]

mod app;
mod controls;
mod design;
mod designer;
mod exact;
mod extremes;
mod harness;
mod lesson_figures;
mod lessons;
mod long_run;
mod noise;
mod period_plot;
mod phone_design;
mod present;
mod psins;
mod scene;
mod shaders;
mod snapshot;
mod theme;
mod touch;
mod vehicle_controls;
mod vehicle_lessons;
