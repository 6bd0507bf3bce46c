//! The scheme search of issue 19 and what it rests on: the budget's largest rms position error
//! over the run, sampled at least every 10 minutes.

use rins_explorer::design::budget::{budget, MAX_SAMPLE_GAP_S};
use rins_explorer::scenario::Scenario;

fn scenario(text: &str) -> Scenario {
    Scenario::from_toml_str(text, "test").unwrap()
}

/// A static IMU with an accelerometer bias sigma: the position error swings with the Schuler
/// period (84.4 min) from zero and back, so over four Schuler periods (5.626 h) the largest rms
/// lies inside the run, far above the end's.
const SCHULER_FILE: &str = r#"
[accel_bias_ug_sigma]
x = 50.0
[scheme]
preset = "static"
[run]
duration_h = 5.626
"#;

#[test]
fn the_largest_rms_is_the_max_of_the_series_at_a_sample_time() {
    let b = budget(&scenario(SCHULER_FILE)).unwrap();
    let max = b.max_sample();
    let last = b.final_sample();
    let series_max = b
        .series
        .iter()
        .map(|s| s.position_error_m_rms)
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(max.position_error_m_rms, series_max);
    assert!(b.series.iter().any(|s| s.t_s == max.t_s));
    assert!(max.position_error_m_rms >= last.position_error_m_rms);
    // The Schuler swing puts the largest error strictly inside the run, well above the end's.
    assert!(max.t_s < last.t_s, "max at {} s", max.t_s);
    assert!(
        max.position_error_m_rms > 2.0 * last.position_error_m_rms,
        "{} against {}",
        max.position_error_m_rms,
        last.position_error_m_rms
    );
}

#[test]
fn a_month_long_budget_is_sampled_at_least_every_ten_minutes() {
    let b = budget(&scenario(
        r#"
[gyro_bias_deg_h_sigma]
x = 0.01
[scheme]
preset = "four-position"
rate_deg_s = 10.0
dwell_s = 300.0
[run]
duration_h = 720.0
"#,
    ))
    .unwrap();
    assert_eq!(b.series.first().unwrap().t_s, 0.0);
    assert_eq!(b.series.last().unwrap().t_s, 720.0 * 3600.0);
    let widest = b
        .series
        .windows(2)
        .map(|w| w[1].t_s - w[0].t_s)
        .fold(0.0, f64::max);
    assert!(widest <= MAX_SAMPLE_GAP_S, "{widest} s between samples");
    // Denser than the design views' 600 samples, which are 72 min apart over 720 h.
    assert!(b.series.len() > 4320, "{} samples", b.series.len());
}
