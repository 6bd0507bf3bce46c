//! The moving-vehicle lessons: each number of their texts is computed here from its equation
//! or taken from the engine, and must round to the figure the text shows (as
//! `tests/gui/lessons.rs` does for the paper's lessons).

use crate::lesson_figures::{lesson, run, shows};
use rins_explorer::engine::earth::EARTH_RATE_RAD_S;
use rins_explorer::engine::mounting::ARCSEC_PER_RAD;
use rins_explorer::engine::simulation::SimulationOutput;
use std::f64::consts::{FRAC_PI_2, TAU};

const TURNS: &str = "vehicle_1_ship_turns.toml";
const ISOLATED: &str = "vehicle_1_ship_turns_isolated.toml";
const SWAY: &str = "vehicle_2_roll_and_pitch.toml";
const AT_REST: &str = "sec3_2_aligned_axis.toml";

fn acc_u_arcsec(out: &SimulationOutput) -> f64 {
    out.final_sample.state.eps_integral_n.z * ARCSEC_PER_RAD
}

#[test]
fn the_ship_turns_lessons_state_the_closed_forms_and_the_engines_numbers() {
    let scenario = lesson(TURNS).scenario().unwrap();
    let dk = scenario.gyro_scale_factor_ppm.z * 1e-6;
    // Each 90 deg course change turns the z gyro by pi/2 more: dK pi/2, a circle 2 pi dK.
    shows(dk * FRAC_PI_2 * ARCSEC_PER_RAD, TURNS, "per_turn_arcsec");
    shows(dk * TAU * ARCSEC_PER_RAD, TURNS, "per_circle_arcsec");
    let turning = run(TURNS);
    let isolated = run(ISOLATED);
    let (with_turns, without) = (acc_u_arcsec(&turning), acc_u_arcsec(&isolated));
    shows(with_turns, TURNS, "acc_24h_u_arcsec");
    shows(without, ISOLATED, "acc_24h_u_arcsec");
    // Isolation leaves the Earth-rate part dK w_ieU t, and removes the two circles exactly.
    let w_ie_u = EARTH_RATE_RAD_S * scenario.latitude_deg.to_radians().sin();
    let earth_part = dk * w_ie_u * 24.0 * 3600.0 * ARCSEC_PER_RAD;
    shows(earth_part, ISOLATED, "earth_rate_part_arcsec");
    assert!((without - earth_part).abs() < 1e-6 * earth_part);
    let circles = 2.0 * dk * TAU * ARCSEC_PER_RAD;
    assert!((with_turns - without - circles).abs() < 1e-6 * circles);
    shows(with_turns - without, ISOLATED, "removed_arcsec");
    // The period that holds the first turn (at 2 h: period 60 of 120 s) shows it as a spike.
    let spike = turning.periods.get(60).unwrap().z * ARCSEC_PER_RAD;
    shows(spike, TURNS, "period_with_turn_arcsec");
    let quiet = turning.periods.get(59).unwrap().z * ARCSEC_PER_RAD;
    assert!(quiet.abs() < 0.01 * spike, "period 59: {quiet}");
    shows(turning.final_sample.position_error_m, TURNS, "pos_24h_m");
    shows(
        turning.final_sample.position_error_m,
        ISOLATED,
        "pos_unisolated_m",
    );
    shows(
        isolated.final_sample.position_error_m,
        ISOLATED,
        "pos_24h_m",
    );
}

#[test]
fn the_roll_and_pitch_lesson_states_the_engines_numbers_beside_the_ship_at_rest() {
    let swaying = run(SWAY);
    let at_rest = run(AT_REST);
    let arcsec = |v: f64| v * ARCSEC_PER_RAD;
    let period = swaying.periods.get(0).unwrap();
    shows(arcsec(period.x), SWAY, "per_period_e_arcsec");
    shows(
        arcsec(at_rest.periods.get(0).unwrap().x),
        SWAY,
        "at_rest_per_period_e_arcsec",
    );
    let acc = swaying.final_sample.state.eps_integral_n;
    shows(arcsec(acc.x), SWAY, "acc_24h_e_arcsec");
    shows(
        arcsec(at_rest.final_sample.state.eps_integral_n.x),
        SWAY,
        "at_rest_acc_24h_e_arcsec",
    );
    // N and U stay zero, as the text says (to far below what a period plot shows).
    for p in swaying.periods.iter().take(50) {
        assert!(
            arcsec(p.y).abs() < 1e-6 && arcsec(p.z).abs() < 1e-6,
            "{p:?}"
        );
    }
}

/// Renders the vehicle lessons at 1280x720 (a projector) into `$RINS_SHOTS_DIR` (default
/// `target/shots`), mid-turn and mid-sway, for a person to look at:
/// `cargo test --test gui vehicle_lessons:: -- --ignored`.
#[test]
#[ignore = "writes screenshots for review; run with --ignored"]
fn screenshots_of_the_vehicle_lessons() {
    use crate::harness::rendered;
    use rins_explorer::gui::Startup;
    let dir = crate::harness::shots_dir();
    // 2 h 15 s: halfway through the first course change.
    for (file, t_s) in [(TURNS, 7215.0), (ISOLATED, 7215.0), (SWAY, 1002.0)] {
        let startup = Startup {
            scenario: Some(lesson(file).scenario().unwrap()),
            lesson: Some(lesson(file).id().into()),
            ..Default::default()
        };
        let mut h = rendered(startup, eframe::egui::vec2(1280.0, 720.0), t_s);
        let image = h.render().unwrap();
        image
            .save(dir.join(format!("{}.png", lesson(file).id())))
            .unwrap();
    }
}

/// The exact strapdown beside the linear model where they part: lesson A's static IMU with a
/// 1 deg/h bias (a hundred times the lesson's), at 1280x720, into `$RINS_SHOTS_DIR`.
#[test]
#[ignore = "writes a screenshot for review; run with --ignored"]
fn screenshot_of_the_exact_strapdown_parting_from_the_linear_model() {
    use crate::harness::rendered;
    use egui_kittest::kittest::Queryable;
    use rins_explorer::gui::Startup;
    let dir = crate::harness::shots_dir();
    let mut scenario = lesson("intro_1_auto_compensation_static.toml")
        .scenario()
        .unwrap();
    let b = &mut scenario.gyro_bias_deg_h;
    (b.x, b.y, b.z) = (1.0, 1.0, 1.0);
    let startup = Startup {
        scenario: Some(scenario),
        ..Default::default()
    };
    let mut h = rendered(startup, eframe::egui::vec2(1280.0, 720.0), 43_200.0);
    h.get_by_label("exact").click();
    h.run();
    let image = h.render().unwrap();
    image.save(dir.join("exact-parting.png")).unwrap();
}

#[test]
fn the_noise_lesson_states_the_budgets_numbers_static_and_turning() {
    use rins_explorer::design::budget::budget;
    use rins_explorer::scenario::{Axis, NoiseTable, SchemePreset};
    const NOISE: &str = "noise_1_what_rotation_cannot_cancel.toml";
    let base = lesson(NOISE).scenario().unwrap();
    let rms = |s: &rins_explorer::scenario::Scenario| {
        budget(s).unwrap().final_sample().position_error_m_rms
    };
    let static_of = |s: &rins_explorer::scenario::Scenario| {
        let mut t = s.clone();
        t.scheme.preset = SchemePreset::Static;
        t
    };
    // The lesson's own scenario: tau = 10 h, turning; and the same IMU static.
    let rot_long = rms(&base);
    let static_long = rms(&static_of(&base));
    shows(rot_long, NOISE, "rot_long_m");
    shows(static_long / 1000.0, NOISE, "static_long_km");
    // tau = 10 s.
    let mut short = base.clone();
    for axis in Axis::ALL {
        *short.noise_value_mut(NoiseTable::GyroBiasCorrelation, axis) = 10.0;
    }
    let (rot_short, static_short) = (rms(&short), rms(&static_of(&short)));
    shows(rot_short, NOISE, "rot_short_m");
    shows(static_short, NOISE, "static_short_m");
    // The crossover the text describes: rotation wins by orders of magnitude for a long tau,
    // by little for a short one.
    assert!(static_long > 100.0 * rot_long);
    assert!(static_short < 1.5 * rot_short && static_short > rot_short);
    // Angle random walk only: the same under both.
    let mut arw = base.clone();
    for axis in Axis::ALL {
        *arw.noise_value_mut(NoiseTable::GyroBiasInstability, axis) = 0.0;
        *arw.noise_value_mut(NoiseTable::GyroArw, axis) = 0.002;
    }
    let (rot_arw, static_arw) = (rms(&arw), rms(&static_of(&arw)));
    assert!((rot_arw - static_arw).abs() < 1e-6 * static_arw);
    shows(rot_arw, NOISE, "arw_m");
}
