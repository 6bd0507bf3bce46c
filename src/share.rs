//! Shareable links: a scenario carried in a URL fragment, `#s=<base64url of the TOML>`, and
//! the lesson it was made in, `&lesson=<id>` (a lesson's stable id, not its place in the list).
//!
//! The fragment is whatever the page's visitor pasted, so decoding trusts nothing: size is
//! capped, the payload must be base64url of UTF-8 TOML, and the scenario must validate.

use crate::scenario::{Scenario, ScenarioError};
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine as _;

/// The fragment's key.
pub const FRAGMENT_KEY: &str = "s=";
/// The lesson's key.
pub const LESSON_KEY: &str = "lesson=";
/// The longest lesson id accepted, bytes.
pub const MAX_LESSON_ID_BYTES: usize = 64;
/// The longest fragment accepted, bytes (a scenario with many custom steps fits easily).
pub const MAX_FRAGMENT_BYTES: usize = 64 * 1024;

/// Why a fragment does not hold a scenario.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FragmentError {
    /// Longer than [`MAX_FRAGMENT_BYTES`].
    #[error("the link's scenario is too long ({0} bytes)")]
    TooLong(usize),
    /// `s=` with nothing after it.
    #[error("the link's scenario is empty (nothing after #s=)")]
    Empty,
    /// The lesson id is not an id (too long, or characters other than `a-z 0-9 _ -`).
    #[error("the link's lesson is not a lesson id: {0:?}")]
    BadLesson(String),
    /// No `s=` key.
    #[error("the link holds no scenario (expected #s=...)")]
    NoScenario,
    /// Not base64url.
    #[error("the link's scenario is not valid base64url: {0}")]
    NotBase64(String),
    /// The scenario inside is refused.
    #[error("the link's scenario is refused: {0}")]
    Invalid(#[from] ScenarioError),
}

/// What a link carries.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The scenario.
    pub scenario: Scenario,
    /// The id of the lesson open when the link was made (not checked against the lessons
    /// here: the app says when it knows no such lesson).
    pub lesson: Option<String>,
}

/// The fragment (without `#`) that carries `scenario`.
pub fn scenario_to_fragment(scenario: &Scenario) -> String {
    link_to_fragment(scenario, None)
}

/// The fragment (without `#`) that carries `scenario` and the lesson `lesson` (an id).
pub fn link_to_fragment(scenario: &Scenario, lesson: Option<&str>) -> String {
    let mut fragment = format!(
        "{FRAGMENT_KEY}{}",
        URL_SAFE_NO_PAD.encode(scenario.to_toml_string())
    );
    if let Some(id) = lesson {
        fragment.push('&');
        fragment.push_str(LESSON_KEY);
        fragment.push_str(id);
    }
    fragment
}

/// Reads a fragment's scenario (with or without the leading `#`). `Ok(None)` for an empty
/// fragment.
pub fn scenario_from_fragment(fragment: &str) -> Result<Option<Scenario>, FragmentError> {
    Ok(link_from_fragment(fragment)?.map(|link| link.scenario))
}

/// Reads a fragment (with or without the leading `#`). `Ok(None)` for an empty fragment (no
/// link at all); `#s=` with nothing after it is an error, like any other broken link.
pub fn link_from_fragment(fragment: &str) -> Result<Option<Link>, FragmentError> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    if fragment.is_empty() {
        return Ok(None);
    }
    if fragment.len() > MAX_FRAGMENT_BYTES {
        return Err(FragmentError::TooLong(fragment.len()));
    }
    let payload = fragment
        .split('&')
        .find_map(|part| part.strip_prefix(FRAGMENT_KEY))
        .ok_or(FragmentError::NoScenario)?;
    let payload = payload.trim_end_matches('=');
    if payload.trim().is_empty() {
        return Err(FragmentError::Empty);
    }
    let bytes = URL_SAFE_NO_PAD
        .decode(payload)
        .map_err(|e| FragmentError::NotBase64(e.to_string()))?;
    let scenario = Scenario::from_bytes(&bytes, "link")?;
    let lesson = match fragment
        .split('&')
        .find_map(|part| part.strip_prefix(LESSON_KEY))
    {
        None => None,
        Some(id) if is_lesson_id(id) => Some(id.to_owned()),
        Some(id) => {
            let shown: String = id.chars().take(MAX_LESSON_ID_BYTES).collect();
            return Err(FragmentError::BadLesson(shown));
        }
    };
    Ok(Some(Link { scenario, lesson }))
}

/// Whether `id` may be a lesson id: short, and only `a-z 0-9 _ -` (what a link can carry
/// without escaping, and nothing that could be markup).
fn is_lesson_id(id: &str) -> bool {
    !id.is_empty()
        && id.len() <= MAX_LESSON_ID_BYTES
        && id
            .bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_' || b == b'-')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scenario_round_trips_through_a_fragment() {
        let mut s = Scenario {
            name: "shared & linked #1".into(),
            ..Default::default()
        };
        s.gyro_mounting_arcsec.xz = 12.5;
        s.imu.tilt_deg = 3.0;
        let fragment = scenario_to_fragment(&s);
        assert!(fragment
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-_=".contains(&b)));
        assert_eq!(scenario_from_fragment(&format!("#{fragment}")), Ok(Some(s)));
    }

    #[test]
    fn a_moving_vehicle_round_trips_through_a_fragment() {
        let mut s = Scenario::default();
        s.vehicle.heading_deg = -12.5;
        s.vehicle.yaw_amplitude_deg = 4.0;
        s.vehicle.yaw_period_s = 7.25;
        s.vehicle.isolate_heading = true;
        s.vehicle.turns = vec![crate::scenario::TurnSpec {
            start_h: 1.5,
            angle_deg: -90.0,
            rate_deg_s: 2.0,
        }];
        let fragment = scenario_to_fragment(&s);
        let back = scenario_from_fragment(&fragment);
        assert_eq!(back, Ok(Some(s.clone())));
        // The link is not the one of the vehicle at rest: the vehicle is in it.
        assert_ne!(fragment, scenario_to_fragment(&Scenario::default()));
    }

    #[test]
    fn a_link_carries_its_lesson() {
        let s = Scenario::default();
        let fragment = link_to_fragment(&s, Some("sec3_3_skew_dual_axis"));
        assert!(
            fragment.ends_with("&lesson=sec3_3_skew_dual_axis"),
            "{fragment}"
        );
        assert_eq!(
            link_from_fragment(&fragment),
            Ok(Some(Link {
                scenario: s.clone(),
                lesson: Some("sec3_3_skew_dual_axis".into()),
            }))
        );
        // The order of the keys does not matter.
        let swapped = format!("lesson=a-b_1&{}", scenario_to_fragment(&s));
        assert_eq!(
            link_from_fragment(&swapped).map(|l| l.and_then(|l| l.lesson)),
            Ok(Some("a-b_1".into()))
        );
    }

    #[test]
    fn hostile_fragments_are_refused_not_trusted() {
        assert_eq!(scenario_from_fragment(""), Ok(None));
        assert_eq!(scenario_from_fragment("#"), Ok(None));
        assert_eq!(
            scenario_from_fragment("#view=3"),
            Err(FragmentError::NoScenario)
        );
        assert!(matches!(
            scenario_from_fragment("#s=%%%not-base64"),
            Err(FragmentError::NotBase64(_))
        ));
        let junk = URL_SAFE_NO_PAD.encode([0xffu8, 0xfe, 0x00]);
        assert!(matches!(
            scenario_from_fragment(&format!("s={junk}")),
            Err(FragmentError::Invalid(ScenarioError::NotText { .. }))
        ));
        let bad = URL_SAFE_NO_PAD.encode("latitude_deg = 1e9");
        assert!(matches!(
            scenario_from_fragment(&format!("s={bad}")),
            Err(FragmentError::Invalid(ScenarioError::Invalid { .. }))
        ));
        // Issue 10.11: an empty scenario is a broken link, not an all-zero scenario.
        assert_eq!(scenario_from_fragment("#s="), Err(FragmentError::Empty));
        assert_eq!(
            scenario_from_fragment("s=&lesson=x"),
            Err(FragmentError::Empty)
        );
        let ok = scenario_to_fragment(&Scenario::default());
        assert!(matches!(
            link_from_fragment(&format!("{ok}&lesson=<b>")),
            Err(FragmentError::BadLesson(_))
        ));
        let long = "s=".to_owned() + &"A".repeat(MAX_FRAGMENT_BYTES);
        assert!(matches!(
            scenario_from_fragment(&long),
            Err(FragmentError::TooLong(_))
        ));
    }
}
