//! What outlives a session: the scenario (as TOML) and the view, in eframe's storage, checked
//! as strictly as files and links when they come back; on the web also the page URL, so that
//! a copied link reproduces the view.

use super::lessons;
use super::model::RunOptions;
use super::scene::OrbitCamera;
use super::state::{exaggeration_range, CameraState, LessonState, Playback, SPEEDS};
use super::theme;
use crate::scenario::Scenario;
use eframe::egui::ThemePreference;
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
    camera: OrbitCamera,
    exaggeration: f64,
    speed: f64,
    t_s: f64,
    /// The open lesson's id ([`lessons::Lesson::id`]).
    lesson: Option<String>,
    /// The hours plots sampled only where a whole cycle ends (the engine's
    /// `samples_at_cycle_ends`).
    cycle_ends: bool,
    /// The exact strapdown's navigation error drawn beside the linear model's.
    exact: bool,
    /// The user's theme: `system`, `light` or `dark` ([`theme::name`]).
    theme: String,
}

impl Default for ViewState {
    /// The pieces' own defaults (one home for each).
    fn default() -> Self {
        Self::of(
            &CameraState::default(),
            &Playback::default(),
            &LessonState::default(),
            (RunOptions::default(), ThemePreference::default()),
        )
    }
}

impl ViewState {
    /// The view of the app's pieces, to store.
    pub(super) fn of(
        camera: &CameraState,
        playback: &Playback,
        lesson: &LessonState,
        (options, theme): (RunOptions, ThemePreference),
    ) -> Self {
        Self {
            camera: *camera.camera(),
            exaggeration: camera.exaggeration(),
            speed: playback.speed(),
            t_s: playback.t_s(),
            lesson: lesson.id().map(str::to_owned),
            cycle_ends: options.cycle_ends,
            exact: options.exact,
            theme: theme::name(theme).to_owned(),
        }
    }

    /// The theme this view asks for (a name it does not know: the default, see
    /// [`Self::validated`]).
    pub(super) fn theme(&self) -> ThemePreference {
        theme::from_name(&self.theme).unwrap_or_default()
    }

    /// How the runs are computed, as this view asks.
    pub(super) fn run_options(&self) -> RunOptions {
        RunOptions {
            cycle_ends: self.cycle_ends,
            exact: self.exact,
        }
    }

    /// The camera it stored.
    pub(super) fn camera(&self) -> CameraState {
        CameraState::new(self.camera, self.exaggeration)
    }

    /// The time and speed it stored (playing: a restart plays).
    pub(super) fn playback(&self) -> Playback {
        Playback::new(self.t_s, self.speed)
    }

    /// The id of the lesson it had open.
    pub(super) fn lesson_id(&self) -> Option<&str> {
        self.lesson.as_deref()
    }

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
        if !(self.exaggeration.is_finite() && exaggeration_range().contains(&self.exaggeration)) {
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
        if theme::from_name(&self.theme).is_none() {
            self.theme = default.theme;
            replaced.push("theme");
        }
        (self, replaced)
    }
}

/// What the last session left, made usable.
pub(super) struct Stored {
    /// Its scenario, if one was stored and still parses.
    scenario: Option<Scenario>,
    /// Its view, every unusable value replaced by the default.
    view: ViewState,
    /// What was replaced, said for the user.
    notice: Option<String>,
}

impl Stored {
    /// The scenario (if one was stored and still parses), the view, and what was replaced.
    pub(super) fn into_parts(self) -> (Option<Scenario>, ViewState, Option<String>) {
        (self.scenario, self.view, self.notice)
    }
}

/// Reads what the last session stored (nothing without storage: the defaults).
pub(super) fn load(storage: Option<&dyn eframe::Storage>) -> Stored {
    let raw = |key| storage.and_then(|s| s.get_string(key));
    restore(
        raw(STORAGE_SCENARIO).as_deref(),
        raw(STORAGE_VIEW).as_deref(),
    )
}

/// What the last session stored, from the stored strings (eframe's RON encoding): anything
/// that does not read back (another program's key, a hand-edited or truncated file, a newer
/// version's format) is dropped with a notice saying what, never an error. Nothing stored
/// at all is a first start, without a notice.
pub(super) fn restore(scenario_ron: Option<&str>, view_ron: Option<&str>) -> Stored {
    let mut scenario_dropped = false;
    let scenario = scenario_ron.and_then(|ron_text| {
        let read = ron::from_str::<String>(ron_text)
            .map_err(|e| format!("not a stored scenario ({e})"))
            .and_then(|toml_text| {
                Scenario::from_toml_str(&toml_text, "last session").map_err(|e| e.to_string())
            });
        read.map_err(|e| {
            // The detail is for a developer; the notice stays one short line (a long one
            // would push the whole layout down).
            log::warn!("the stored scenario is not used: {e}");
            scenario_dropped = true;
        })
        .ok()
    });
    let view = view_ron.and_then(|ron_text| {
        ron::from_str::<ViewState>(ron_text)
            .map_err(|e| log::warn!("the stored view is not used: {e}"))
            .ok()
    });
    let view_dropped = view_ron.is_some() && view.is_none();
    let (view, replaced) = view.unwrap_or_default().validated();
    let notice = match (scenario_dropped, view_dropped) {
        (true, true) => Some(
            "the last session's stored state could not be read; the first lesson is open"
                .to_owned(),
        ),
        (true, false) => Some(
            "the last session's scenario could not be read; the first lesson is open".to_owned(),
        ),
        (false, true) => Some("the stored view could not be read; the default is used".to_owned()),
        (false, false) => (!replaced.is_empty()).then(|| {
            format!(
                "the stored view had an unusable {}; the default is used",
                replaced.join(", ")
            )
        }),
    };
    Stored {
        scenario,
        view,
        notice,
    }
}

/// Stores the scenario and the view for the next session. Returns what went wrong if the
/// storage did not keep them (a full or disabled browser storage: eframe only logs it), read
/// back to be sure; the session goes on either way.
pub(super) fn save(
    storage: &mut dyn eframe::Storage,
    scenario: &Scenario,
    view: &ViewState,
) -> Option<String> {
    let toml_text = scenario.to_toml_string();
    eframe::set_value(storage, STORAGE_SCENARIO, &toml_text);
    eframe::set_value(storage, STORAGE_VIEW, view);
    let kept =
        eframe::get_value::<String>(storage, STORAGE_SCENARIO).as_deref() == Some(&toml_text);
    (!kept).then(|| {
        "browser storage full or off: this scenario is not kept for the next visit (its link \
         keeps it)"
            .to_owned()
    })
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
            theme: "sepia".into(),
            ..Default::default()
        };
        view.camera.yaw_rad = f32::NAN;
        let (fixed, replaced) = view.validated();
        assert_eq!(
            replaced,
            vec!["camera", "exaggeration", "speed", "time", "lesson", "theme"]
        );
        assert_eq!(fixed.theme(), ThemePreference::System);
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
    fn a_stored_state_round_trips_and_nothing_stored_is_a_quiet_first_start() {
        let scenario = lessons::LESSONS[3].scenario().unwrap();
        let view = ViewState {
            speed: 10.0,
            theme: "light".into(),
            ..Default::default()
        };
        let scenario_ron = ron::to_string(&scenario.to_toml_string()).unwrap();
        let view_ron = ron::to_string(&view).unwrap();
        let stored = restore(Some(&scenario_ron), Some(&view_ron));
        assert_eq!(stored.scenario, Some(scenario));
        assert_eq!(stored.view, view);
        assert_eq!(stored.view.theme(), ThemePreference::Light);
        assert_eq!(stored.notice, None);
        let first = restore(None, None);
        assert_eq!((first.scenario, first.notice), (None, None));
    }

    #[test]
    fn a_corrupted_or_foreign_stored_state_is_dropped_with_a_notice() {
        let bad_toml = ron::to_string(&"latitude_deg = 95.0".to_owned()).unwrap();
        let stored = restore(Some(&bad_toml), None);
        assert_eq!(stored.scenario, None);
        let notice = stored.notice.unwrap();
        assert!(notice.contains("last session's scenario"), "{notice}");
        let stored = restore(Some("(not: a string"), Some("{\"speed\": 10}"));
        assert_eq!(stored.scenario, None);
        let notice = stored.notice.unwrap();
        assert!(
            notice.contains("stored state") && notice.contains("first lesson"),
            "{notice}"
        );
        let only_view = restore(None, Some("garbage"));
        assert!(only_view.notice.unwrap().contains("stored view"));
        assert_eq!(stored.view, ViewState::default());
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(
            std::env::var("RINS_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(20_000)
        ))]

        /// The stored-state reader under random text and mutations of a real stored state:
        /// never a panic; whatever it keeps is usable; whatever was stored and dropped is
        /// said.
        #[test]
        fn fuzz_the_stored_state_reader(
            scenario_text in proptest::option::of(proptest::prelude::any::<String>()),
            view_text in proptest::option::of("[ -~]{0,80}"),
            cut in 0usize..400,
            flip in 0usize..400,
            byte in proptest::prelude::any::<u8>(),
        ) {
            let real = ron::to_string(&lessons::LESSONS[5].scenario().unwrap().to_toml_string()).unwrap();
            let mut mutated = real.clone().into_bytes();
            mutated.truncate(cut.max(1).min(mutated.len()));
            if let Some(b) = mutated.get_mut(flip) {
                *b = byte;
            }
            let mutated = String::from_utf8_lossy(&mutated).into_owned();
            for scenario_ron in [scenario_text.as_deref(), Some(mutated.as_str())] {
                let stored = restore(scenario_ron, view_text.as_deref());
                if let Some(s) = &stored.scenario {
                    proptest::prop_assert!(s.validate().is_ok());
                } else if scenario_ron.is_some() {
                    proptest::prop_assert!(stored.notice.is_some(), "dropped silently: {scenario_ron:?}");
                }
                proptest::prop_assert_eq!(&stored.view.clone().validated().1, &Vec::<&str>::new());
            }
        }
    }

    #[test]
    fn stored_views_of_the_older_layout_read_as_the_default() {
        // The view once stored the lesson as an index: such a view must still load.
        let view: ViewState =
            serde_json::from_str(r#"{"speed": 10.0, "lesson": 3}"#).unwrap_or_default();
        assert_eq!(view.validated().1, Vec::<&str>::new());
    }
}
