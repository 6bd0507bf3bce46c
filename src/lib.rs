//! rins-explorer: see how gyro mounting errors couple with rotation and Earth rate in a
//! rotating inertial navigation system, after Yuan, Rao and Liao (2010).
//!
//! - [`engine`]: the physics, pure Rust on nalgebra.
//! - [`design`]: the design views (compare schemes, sensitivity matrix, error budget).
//! - [`scenario`]: the scenario files shared by the apps and the command line.
//! - [`report`]: the command line's JSON and CSV outputs.

pub mod design;
pub mod engine;
#[cfg(feature = "gui")]
pub mod gui;
pub mod report;
pub mod scenario;
pub mod share;
#[cfg(all(feature = "gui", target_arch = "wasm32"))]
pub mod web;
