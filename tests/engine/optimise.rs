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

use rins_explorer::design::optimise::families::{mirrored, pair_swapped};
use rins_explorer::design::optimise::objective::{evaluate, with_steps};
use rins_explorer::design::optimise::presets::{preset_steps, to_candidate};
use rins_explorer::design::optimise::space::{Candidate, Shape};
use rins_explorer::design::optimise::{optimise, Options, Outcome};
use rins_explorer::scenario::{SchemePreset, StepSpec};

/// A clock that never moves: only the evaluation cap ends a search, as in a deterministic run.
fn no_time() -> f64 {
    0.0
}

fn search(s: &Scenario, options: Options) -> Outcome {
    optimise(s, &options, &no_time).unwrap()
}

fn capped(max_evaluations: usize) -> Options {
    Options {
        max_evaluations,
        ..Options::default()
    }
}

fn preset_figure(out: &Outcome, preset: SchemePreset) -> f64 {
    out.presets
        .iter()
        .find(|p| p.preset == preset)
        .unwrap()
        .max_position_error_m_rms
}

/// A gyro scale-factor error on z turns one way into a heading error of `k * 360 deg` a turn
/// (eq. 17's `2 pi D'33`); reversing the direction cancels it (sec. 3.1), leaving the Earth-rate
/// terms only.
#[test]
fn with_a_z_scale_factor_reversing_beats_one_way_and_the_search_is_as_good() {
    let s = scenario(
        r#"
latitude_deg = 40.0
[gyro_scale_factor_ppm]
z = 5.0
[gyro_scale_factor_ppm_sigma]
z = 5.0
[scheme]
preset = "continuous"
rate_deg_s = 10.0
[run]
duration_h = 12.0
"#,
    );
    let out = search(&s, capped(40));
    let reversing = preset_figure(&out, SchemePreset::Reversing);
    let continuous = preset_figure(&out, SchemePreset::Continuous);
    assert!(
        reversing < 1e-2 * continuous,
        "{reversing} against {continuous}"
    );
    assert!(out.best.max_position_error_m_rms <= reversing * (1.0 + 1e-9));
}

/// Gyro mounting sigmas (each angle half orthogonal, half skew) under a dual-axis scheme: a
/// turn about one axis at rate `w` drives the skew part's cross-axis rate `eta w`, an attitude step
/// of `eta * angle` that the next turns carry into other directions. The plain 16 (the 8 and its
/// mirror) leaves what the 8 leaves; trading the neighbouring turns of the second half (PSINS's
/// improved-16) cancels it.
#[test]
fn under_gyro_mounting_sigmas_an_improved_16_order_beats_the_8() {
    let s = scenario(
        r#"
latitude_deg = 40.0
[gyro_mounting_arcsec_sigma]
xy = 5.0
xz = 5.0
yx = 5.0
yz = 5.0
zx = 5.0
zy = 5.0
[scheme]
preset = "dual-axis-8"
rate_deg_s = 10.0
dwell_s = 60.0
[run]
duration_h = 24.0
"#,
    );
    let eight = preset_steps(&s, SchemePreset::DualAxis8).unwrap();
    let c = to_candidate(&eight).unwrap();
    let improved = Candidate {
        moves: pair_swapped(&mirrored(&c.moves)),
        ..c
    }
    .steps();
    let plain = preset_steps(&s, SchemePreset::DualAxis16).unwrap();
    let fig = |steps: &[StepSpec]| evaluate(&s, steps).unwrap().max_position_error_m_rms;
    let (e8, e16, e_improved) = (fig(&eight), fig(&plain), fig(&improved));
    assert!(e_improved < 0.5 * e8, "{e_improved} against {e8}");
    assert!((e16 - e8).abs() < 0.01 * e8, "{e16} against {e8}");
    // The search's families hold the improved order: it does at least as well.
    let out = search(&s, capped(70));
    assert!(out.best.max_position_error_m_rms <= e_improved * (1.0 + 1e-9));
}

/// A definite skew error (`eta_yz = -eta_xz`, ...) is what the order of the turns cancels; a
/// rigid (orthogonal, eq. 23) one is not.
#[test]
fn the_order_matters_for_a_skew_mounting_error_not_for_an_orthogonal_one() {
    let file = |sign: f64| {
        scenario(&format!(
            "latitude_deg = 40.0\n[gyro_mounting_arcsec]\nxz = 5.0\nyz = {0}\nxy = 5.0\nzy = {0}\nyx = 5.0\nzx = {0}\n[scheme]\nrate_deg_s = 10.0\ndwell_s = 60.0\n[run]\nduration_h = 24.0\n",
            5.0 * sign
        ))
    };
    for (sign, matters) in [(-1.0, true), (1.0, false)] {
        let s = file(sign);
        let eight = preset_steps(&s, SchemePreset::DualAxis8).unwrap();
        let c = to_candidate(&eight).unwrap();
        let improved = Candidate {
            moves: pair_swapped(&mirrored(&c.moves)),
            ..c
        }
        .steps();
        let e8 = evaluate(&s, &eight).unwrap().max_position_error_m_rms;
        let e_improved = evaluate(&s, &improved).unwrap().max_position_error_m_rms;
        if matters {
            assert!(e_improved < 0.5 * e8, "skew: {e_improved} against {e8}");
        } else {
            assert!(
                (e_improved - e8).abs() < 0.01 * e8,
                "orthogonal: {e_improved} against {e8}"
            );
        }
    }
}

/// A small, quick budget for the search's own properties.
const QUICK: &str = r#"
latitude_deg = 30.0
[gyro_bias_deg_h_sigma]
x = 0.01
z = 0.01
[gyro_scale_factor_ppm_sigma]
y = 5.0
[accel_bias_ug_sigma]
x = 20.0
[scheme]
preset = "four-position"
rate_deg_s = 10.0
dwell_s = 30.0
[run]
duration_h = 3.0
"#;

#[test]
fn the_reported_figures_are_the_budget_of_the_returned_steps_written_to_a_file() {
    let s = scenario(QUICK);
    let out = search(&s, capped(120));
    let reported = std::iter::once(&out.best).chain(out.pareto.iter().map(|(e, _)| e).take(3));
    for e in reported {
        let text = with_steps(&s, &e.steps).to_toml_string();
        let back = Scenario::from_toml_str(&text, "best.toml").unwrap();
        assert_eq!(back.scheme.steps, e.steps);
        let b = budget(&back).unwrap();
        let max = b.max_sample();
        let rel = (max.position_error_m_rms - e.max_position_error_m_rms).abs()
            / e.max_position_error_m_rms;
        assert!(
            rel <= 1e-9,
            "{} against {}",
            max.position_error_m_rms,
            e.max_position_error_m_rms
        );
        assert_eq!(max.t_s, e.max_at_s);
        assert_eq!(Shape::of(&back.scheme.steps), e.shape);
    }
    // Never worse than a preset, and better than the file's own four-position here.
    for p in &out.presets {
        assert!(out.best.max_position_error_m_rms <= p.max_position_error_m_rms * (1.0 + 1e-9));
    }
    assert!(
        out.best.max_position_error_m_rms < 0.9 * preset_figure(&out, SchemePreset::FourPosition)
    );
}

#[test]
fn the_same_seed_gives_the_same_best() {
    let s = scenario(QUICK);
    // Past the families, into the local search and its draws.
    let a = search(&s, capped(260));
    let b = search(&s, capped(260));
    assert_eq!(a.evaluations, 260);
    assert_eq!(a.best, b.best);
    assert_eq!(a.pareto, b.pareto);
    let other = search(
        &s,
        Options {
            seed: 7,
            ..capped(260)
        },
    );
    assert_eq!(other.presets, a.presets);
}

#[test]
fn every_scheme_reported_keeps_to_the_constraints() {
    let s = scenario(QUICK);
    let options = Options {
        max_excursion_deg: [Some(180.0), Some(90.0)],
        max_rate_deg_s: Some(5.0),
        max_period_s: Some(1200.0),
        max_turns_per_h: Some(40.0),
        ..capped(150)
    };
    let out = search(&s, options);
    assert_eq!(out.constraints.max_rate_deg_s, 5.0);
    let reported: Vec<_> = std::iter::once(&out.best)
        .chain(out.pareto.iter().map(|(e, _)| e))
        .collect();
    for e in reported {
        let shape = Shape::of(&e.steps);
        assert!(shape.travel_deg.outer <= 180.0 + 1e-9, "{shape:?}");
        assert!(shape.travel_deg.inner <= 90.0 + 1e-9, "{shape:?}");
        assert!(shape.period_s <= 1200.0 * (1.0 + 1e-9), "{shape:?}");
        assert!(shape.turns_per_h() <= 40.0 * (1.0 + 1e-9), "{shape:?}");
        for step in &e.steps {
            if let StepSpec::Rotate { rate_deg_s, .. } = step {
                assert!(*rate_deg_s <= 5.0 * (1.0 + 1e-9), "{rate_deg_s}");
            }
        }
    }
    // The presets turn at the file's 10 deg/s: only the static IMU keeps to 5 deg/s.
    for p in &out.presets {
        assert_eq!(
            p.feasible,
            p.preset == SchemePreset::Static,
            "{:?}",
            p.preset
        );
    }
    assert!(
        out.best.max_position_error_m_rms
            <= preset_figure(&out, SchemePreset::Static) * (1.0 + 1e-9)
    );
}
