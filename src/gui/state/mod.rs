//! The app's state, by what owns it. Each piece keeps its fields private and its invariants in
//! its own methods; a panel borrows the piece it draws, and what crosses pieces (opening a
//! lesson changes the scenario, the lesson, the time and the design views) is an
//! [`super::action::Action`] that `app.rs` applies in one place.
//!
//! - [`Session`]: the scenario, its run and what the plots show of it;
//! - [`Playback`]: the time of the 3D view and the plot cursors, play and pause, the speed;
//! - [`CameraState`]: the 3D view's camera and its exaggeration of the mounting errors;
//! - [`LessonState`]: the open lesson and its own scenario;
//! - [`Presenting`]: the presenting mode (a projector), its scenario window and its zoom.
//!
//! The design views ([`super::design::DesignViews`]), the scenario controls' refusals
//! ([`super::controls::ControlsState`]) and the files ([`super::files::Files`]) keep theirs in
//! their own modules.

mod camera;
mod lesson;
mod playback;
mod presenting;
mod session;

pub use camera::{exaggeration_range, CameraState};
pub use lesson::LessonState;
pub use playback::{Playback, SPEEDS};
pub use presenting::{Presenting, PRESENT_HEIGHT_PT};
pub use session::{Cancelled, Session};
