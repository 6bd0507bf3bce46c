//! What outlives a session: the scenario (as TOML) and the view, in eframe's storage, checked
//! as strictly as files and links when they come back; on the web also the page URL, so that
//! a copied link reproduces the view.

use super::app::SPEEDS;
use super::lessons;
use super::scene::OrbitCamera;
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

const STORAGE_SCENARIO: &str = "rins_scenario_toml";
const STORAGE_VIEW: &str = "rins_view";

/// How often eframe saves: eframe's own default natively (it also saves on close). On the web
/// this timer is what saves: eframe 0.37 registers its save-on-close for the event name
/// "onbeforeunload", which `addEventListener` never delivers; a short interval keeps a change
/// that is followed by closing the tab.
#[cfg(not(target_arch = "wasm32"))]
pub(super) const AUTO_SAVE_INTERVAL: std::time::Duration = std::time::Duration::from_secs(30);
/// How often eframe saves (see the native constant).
#[cfg(target_arch = "wasm32")]
pub(super) const AUTO_SAVE_INTERVAL: std::time::Duration = std::time::Duration::from_secs(1);

/// The view state that comes back on restart (the scenario is stored beside it as TOML).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub(super) struct ViewState {
    pub(super) camera: OrbitCamera,
    pub(super) exaggeration: f64,
    pub(super) speed: f64,
    pub(super) t_s: f64,
    /// The open lesson's id ([`lessons::Lesson::id`]).
    pub(super) lesson: Option<String>,
    /// The hours plots sampled only where a whole cycle ends (the engine's
    /// `samples_at_cycle_ends`).
    pub(super) cycle_ends: bool,
}

impl Default for ViewState {
    fn default() -> Self {
        Self {
            camera: OrbitCamera::default(),
            exaggeration: 5000.0,
            speed: 100.0,
            t_s: 0.0,
            lesson: None,
            cycle_ends: false,
        }
    }
}

impl ViewState {
    /// The stored view with every value the app could not use replaced by its default, and
    /// what was replaced (stored state is checked as strictly as files and links: a NaN camera
    /// draws a black view, a speed of -1 plays backwards).
    fn validated(mut self) -> (Self, Vec<&'static str>) {
        let default = Self::default();
        let mut replaced = Vec::new();
        let c = &self.camera;
        let camera_ok = c.yaw_rad.is_finite()
            && c.pitch_rad.is_finite()
            && (-1.5..=1.5).contains(&c.pitch_rad)
            && c.distance.is_finite()
            && (2.5..=40.0).contains(&c.distance);
        if !camera_ok {
            self.camera = default.camera;
            replaced.push("camera");
        }
        if !(self.exaggeration.is_finite() && (1.0..=100_000.0).contains(&self.exaggeration)) {
            self.exaggeration = default.exaggeration;
            replaced.push("exaggeration");
        }
        if !SPEEDS.contains(&self.speed) {
            self.speed = default.speed;
            replaced.push("speed");
        }
        if !(self.t_s.is_finite() && self.t_s >= 0.0) {
            self.t_s = 0.0;
            replaced.push("time");
        }
        if let Some(id) = &self.lesson {
            if lessons::index_of(id).is_none() {
                self.lesson = None;
                replaced.push("lesson");
            }
        }
        (self, replaced)
    }
}

/// What the last session left, made usable.
pub(super) struct Stored {
    /// Its scenario, if one was stored and still parses.
    pub(super) scenario: Option<Scenario>,
    /// Its view, every unusable value replaced by the default.
    pub(super) view: ViewState,
    /// What was replaced, said for the user.
    pub(super) notice: Option<String>,
}

/// Reads what the last session stored (nothing without storage: the defaults).
pub(super) fn load(storage: Option<&dyn eframe::Storage>) -> Stored {
    let scenario = storage
        .and_then(|s| eframe::get_value::<String>(s, STORAGE_SCENARIO))
        .and_then(|text| Scenario::from_toml_str(&text, "last session").ok());
    let (view, replaced) = storage
        .and_then(|s| eframe::get_value::<ViewState>(s, STORAGE_VIEW))
        .unwrap_or_default()
        .validated();
    let notice = (!replaced.is_empty()).then(|| {
        format!(
            "the stored view had an unusable {}; the default is used",
            replaced.join(", ")
        )
    });
    Stored {
        scenario,
        view,
        notice,
    }
}

/// Stores the scenario and the view for the next session.
pub(super) fn save(storage: &mut dyn eframe::Storage, scenario: &Scenario, view: &ViewState) {
    eframe::set_value(storage, STORAGE_SCENARIO, &scenario.to_toml_string());
    eframe::set_value(storage, STORAGE_VIEW, view);
}

/// Puts the scenario and the open lesson into the page URL (web; natively there is no URL).
pub(super) fn remember_in_url(scenario: &Scenario, lesson: Option<&str>) {
    #[cfg(target_arch = "wasm32")]
    super::files::write_url_fragment(scenario, lesson);
    #[cfg(not(target_arch = "wasm32"))]
    let _ = (scenario, lesson);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_good_stored_view_is_kept_as_it_is() {
        let view = ViewState {
            speed: 1000.0,
            t_s: 5.0,
            lesson: Some(lessons::LESSONS[2].id().to_owned()),
            ..Default::default()
        };
        assert_eq!(view.clone().validated(), (view, vec![]));
    }

    #[test]
    fn garbage_in_the_stored_view_is_replaced_by_the_defaults() {
        // Issue 10.16: a NaN camera drew a black view, speed -1 showed "-1x".
        let mut view = ViewState {
            speed: -1.0,
            exaggeration: f64::INFINITY,
            t_s: f64::NAN,
            lesson: Some("no-such-lesson".into()),
            ..Default::default()
        };
        view.camera.yaw_rad = f32::NAN;
        let (fixed, replaced) = view.validated();
        assert_eq!(
            replaced,
            vec!["camera", "exaggeration", "speed", "time", "lesson"]
        );
        let default = ViewState::default();
        assert_eq!(fixed.camera, default.camera);
        assert_eq!(fixed.speed, default.speed);
        assert_eq!(fixed.exaggeration, default.exaggeration);
        assert_eq!(fixed.t_s, 0.0);
        assert_eq!(fixed.lesson, None);

        for speed in [0.0, 7.0, f64::NAN, 1e300] {
            let view = ViewState {
                speed,
                ..Default::default()
            };
            assert_eq!(view.validated().1, vec!["speed"], "{speed}");
        }
        let mut far = ViewState::default();
        far.camera.distance = 1e9;
        assert_eq!(far.validated().1, vec!["camera"]);
    }

    #[test]
    fn stored_views_of_the_older_layout_read_as_the_default() {
        // The view once stored the lesson as an index: such a view must still load.
        let view: ViewState =
            serde_json::from_str(r#"{"speed": 10.0, "lesson": 3}"#).unwrap_or_default();
        assert_eq!(view.validated().1, Vec::<&str>::new());
    }
}
