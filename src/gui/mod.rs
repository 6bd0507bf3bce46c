//! The desktop and web app: a 3D view of the gimbals and the IMU, the controls of a scenario,
//! the plots of what the engine computes, the lessons that walk through the paper, and files.
//!
//! The engine runs synchronously when the scenario changes (a 72 h run takes milliseconds); on
//! native, once a run has taken longer than [`SLOW_RUN_MS`], the next ones go to a worker thread,
//! and on the web a slow run is walked in slices over the frames: either way the UI shows its
//! progress, the time left and what is computed so far instead of freezing, and the user can
//! cancel it.
//!
//! - `app.rs`: the app ([`RinsApp`], [`Startup`]): its pieces of state, and the one place
//!   that carries out what the user asks across them (`action.rs`);
//! - `state/`: the pieces of state by owner (the scenario and its run, the playback, the
//!   camera, the lesson), each with private fields;
//! - `runner.rs`: where the engine runs (the frame of the change, a worker thread, or slices
//!   over the web's frames); `run_walk.rs`: a slow run's stages and what each hands on (the
//!   plots draw the series so far); `progress.rs`: its progress and the time left, in words;
//!   `clock.rs`: wall time for the frames' time boxes;
//! - `panels/`: how the window is laid out and drawn, a file per panel (`present.rs`: the
//!   presenting mode's); `keys.rs`: the keys, read once a frame into actions;
//! - `persistence.rs`: what outlives a session, checked when it comes back; `theme.rs`: the
//!   user's light or dark theme and the app's colours made to read in either;
//! - `export.rs`: the PNG export and the names of saved files;
//! - `native.rs`: the desktop entry point ([`run_native`]); the web's is `crate::web`.

mod action;
mod app;
pub mod clock;
pub mod controls;
pub mod design;
mod export;
pub mod figure;
pub mod files;
pub(crate) mod finger_clock;
pub mod format;
mod keys;
pub mod label_layout;
pub mod lessons;
pub mod model;
#[cfg(not(target_arch = "wasm32"))]
mod native;
pub mod notice;
mod panels;
mod persistence;
pub mod plots;
pub mod progress;
pub mod render;
mod run_walk;
mod runner;
pub mod scene;
pub mod state;
pub mod theme;
mod touch;
mod touch_events;
mod touch_sideways;

pub use app::{AppStatus, RinsApp, Startup};
#[cfg(not(target_arch = "wasm32"))]
pub use native::run_native;
pub use panels::{Layout, LayoutMode};
pub use plots::PlotCell;
pub use runner::SLOW_RUN_MS;
pub use state::SPEEDS;
