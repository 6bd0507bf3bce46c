//! Each lesson's scenario loads, and the numbers its text states are the engine's.

use rins_explorer::engine::mounting::ARCSEC_PER_RAD;
use rins_explorer::engine::simulation::simulate;
use rins_explorer::gui::lessons::LESSONS;

fn run(file: &str) -> rins_explorer::engine::simulation::SimulationOutput {
    let lesson = LESSONS
        .iter()
        .find(|l| l.file == file)
        .expect("lesson exists");
    let input = lesson
        .scenario()
        .expect("lesson parses")
        .to_input()
        .expect("valid");
    simulate(&input, 200)
}

#[test]
fn every_lesson_matches_its_file_on_disk_and_parses() {
    for lesson in &LESSONS {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("assets/scenarios")
            .join(lesson.file);
        let on_disk = std::fs::read_to_string(&path).expect("file exists");
        assert_eq!(on_disk, lesson.toml, "{}", lesson.file);
        lesson.scenario().unwrap_or_else(|e| panic!("{e}"));
        assert!(!lesson.text.is_empty() && !lesson.equation.is_empty());
    }
}

#[test]
fn sec3_1_one_direction_accumulates_half_a_degree_about_u() {
    let out = run("sec3_1_one_direction.toml");
    let acc_deg = out.final_sample.state.eps_integral_n.z.to_degrees();
    assert!((acc_deg - 0.518).abs() < 0.001, "{acc_deg}");
    let p1 = out.periods.get(0).expect("period") * ARCSEC_PER_RAD;
    assert!((p1.z - 1.296).abs() < 0.001, "{p1:?}");
}

#[test]
fn sec3_1_forward_reverse_removes_it() {
    let out = run("sec3_1_forward_reverse.toml");
    let acc = out.final_sample.state.eps_integral_n * ARCSEC_PER_RAD;
    assert!((acc.z - 0.65).abs() < 0.01, "{acc:?}");
    let p1 = out.periods.get(0).expect("period") * ARCSEC_PER_RAD;
    assert!((p1.z - 0.0009).abs() < 0.0001, "{p1:?}");
}

#[test]
fn sec3_2_aligned_axis_leaves_only_east() {
    let out = run("sec3_2_aligned_axis.toml");
    let p1 = out.periods.get(0).expect("period") * ARCSEC_PER_RAD;
    assert!((p1.x - -0.0758).abs() < 0.0001, "{p1:?}");
    assert!(p1.y.abs() < 1e-9 && p1.z.abs() < 1e-9, "{p1:?}");
    let acc = out.final_sample.state.eps_integral_n * ARCSEC_PER_RAD;
    assert!((acc.x - -54.6).abs() < 0.1, "{acc:?}");
}

#[test]
fn sec3_2_tilted_axis_residue_is_tiny() {
    let out = run("sec3_2_tilted_axis.toml");
    let p1 = out.periods.get(0).expect("period") * ARCSEC_PER_RAD;
    assert!((p1.x - -0.01542).abs() < 0.00001, "{p1:?}");
    assert!(p1.y.abs() < 1e-9 && p1.z.abs() < 1e-9, "{p1:?}");
    // Eq. (20) alone, per 120 s period: two turns of -(2" + 2") w_ieN (60 s) / 2.
    let w_ie_n = 7.2921151467e-5 * 30f64.to_radians().cos();
    let eq20 = -2.0 * 4.0 * w_ie_n * 30.0;
    let residue_deg_h = (p1.x - eq20).abs() / 3600.0 / 120.0 * 3600.0;
    assert!((residue_deg_h - 2.2e-6).abs() < 0.1e-6, "{residue_deg_h}");
    let acc = out.final_sample.state.eps_integral_n * ARCSEC_PER_RAD;
    assert!((acc.x - -11.1).abs() < 0.05, "{acc:?}");
}

#[test]
fn sec3_3_orthogonal_cancels_and_skew_does_not() {
    let ortho = run("sec3_3_orthogonal_dual_axis.toml");
    let skew = run("sec3_3_skew_dual_axis.toml");
    let o = ortho.final_sample.state.eps_integral_n.norm() * ARCSEC_PER_RAD;
    assert!(o < 1e-6, "orthogonal {o}");
    let sa = skew.final_sample.state.eps_integral_n * ARCSEC_PER_RAD;
    assert!(
        (sa.x - -120.1).abs() < 0.5 && (sa.y - -128.8).abs() < 0.5 && (sa.z - -4.6).abs() < 0.1,
        "{sa:?}"
    );
    let sp = skew.periods.get(0).expect("period") * ARCSEC_PER_RAD;
    assert!(
        (sp.y - -0.636).abs() < 0.001 && (sp.z - -0.023).abs() < 0.001,
        "{sp:?}"
    );
    assert!((skew.final_sample.position_error_m - 5700.0).abs() < 100.0);
    assert!((ortho.final_sample.position_error_m - 860.0).abs() < 20.0);
    let op = ortho.periods.get(0).expect("period").norm() * ARCSEC_PER_RAD;
    assert!(op < 1e-6, "orthogonal period {op}");
}

#[test]
fn four_position_avoids_the_rate_term() {
    let out = run("sec4_four_position.toml");
    let acc = out.final_sample.state.eps_integral_n * ARCSEC_PER_RAD;
    assert!((acc.z - 0.96).abs() < 0.01, "{acc:?}");
    let p1 = out.periods.get(0).expect("period") * ARCSEC_PER_RAD;
    assert!((p1.z - 0.009).abs() < 0.0005, "{p1:?}");
}

#[test]
fn the_wrong_dual_axis_order_is_worse() {
    let bad = run("dual_axis_bad_order.toml");
    let good = run("sec3_3_skew_dual_axis.toml");
    let b = bad.final_sample.state.eps_integral_n * ARCSEC_PER_RAD;
    let g = good.final_sample.state.eps_integral_n * ARCSEC_PER_RAD;
    assert!((b.y - -90_460.0).abs() < 100.0, "{b:?}");
    assert!(b.norm() > 100.0 * g.norm(), "bad {b:?} good {g:?}");
    let p1 = bad.periods.get(0).expect("period") * ARCSEC_PER_RAD;
    assert!(
        (p1.y - -55.8).abs() < 0.05 && (p1.z - -31.2).abs() < 0.05,
        "{p1:?}"
    );
}

fn text_of(file: &str) -> &'static str {
    LESSONS
        .iter()
        .find(|l| l.file == file)
        .expect("lesson exists")
        .text
}

#[test]
fn the_wrong_dual_axis_order_is_told_per_cycle_by_text_plot_and_readout() {
    use rins_explorer::gui::model::{Plotted, Run};
    // Issue 10.9: the scheme is back at its start every two periods; E and U alternate.
    let lesson = LESSONS
        .iter()
        .find(|l| l.file == "dual_axis_bad_order.toml")
        .expect("lesson");
    let run = Run::compute(&lesson.scenario().expect("parses"), false).expect("runs");
    assert_eq!(run.cycle_periods, Some(2));
    let out = &run.output;
    let p1 = out.periods.get(0).expect("period 1") * ARCSEC_PER_RAD;
    let p2 = out.periods.get(1).expect("period 2") * ARCSEC_PER_RAD;
    let cycle = p1 + p2;
    let text = text_of("dual_axis_bad_order.toml");
    for (v, quoted) in [
        (p1.x, "−2.6"),
        (p1.y, "−55.8"),
        (p1.z, "−31.2"),
        (p2.x, "+2.6"),
        (p2.y, "−55.9"),
        (p2.z, "+31.9"),
        (cycle.y, "−111.7"),
    ] {
        let shown = format!("{v:+.1}").replace('-', "−");
        let shown = shown.trim_start_matches('+');
        assert!(quoted.ends_with(shown), "engine {v:.2}, text {quoted}");
        assert!(text.contains(quoted), "the text quotes {quoted}");
    }
    assert!(cycle.x.abs() < 0.1 && cycle.z.abs() < 1.0, "{cycle:?}");
    assert!(text.contains("every two"), "{text}");
    // The period plot draws both periods: E takes both signs among the drawn periods.
    let plotted = Plotted::from_run(&run);
    assert!(
        plotted.period_stride % 2 == 1,
        "stride {}",
        plotted.period_stride
    );
    let e: Vec<f64> = plotted
        .period_accumulation_arcsec
        .iter()
        .map(|v| v[1])
        .collect();
    assert!(e.iter().any(|&v| v > 2.0) && e.iter().any(|&v| v < -2.0));
    // 72 h are 810 whole cycles.
    assert_eq!(run.whole_cycles.0, 1620);
    assert!(text.contains("810 cycles"));
    let n = run.whole_cycles.1.y * ARCSEC_PER_RAD;
    assert!((n - -90_460.0).abs() < 5.0, "{n}");
}

#[test]
fn the_skew_lesson_quotes_whole_period_values() {
    use rins_explorer::gui::model::Run;
    // Issue 10.10: 72 h ends 640 s into the 203rd period; the text says so and quotes the
    // value at the last whole period.
    let lesson = LESSONS
        .iter()
        .find(|l| l.file == "sec3_3_skew_dual_axis.toml")
        .expect("lesson");
    let run = Run::compute(&lesson.scenario().expect("parses"), false).expect("runs");
    let (periods, at) = run.whole_cycles;
    assert_eq!(periods, 202);
    let hours = periods as f64 * run.output.period_s / 3600.0;
    assert!((hours - 71.8).abs() < 0.05, "{hours}");
    let a = at * ARCSEC_PER_RAD;
    assert!(a.x.abs() < 0.05, "{a:?}");
    assert!(
        (a.y - -128.4).abs() < 0.05 && (a.z - -4.6).abs() < 0.05,
        "{a:?}"
    );
    let into = run.input.duration_s - hours * 3600.0;
    assert!((into - 640.0).abs() < 1.0, "{into}");
    let text = text_of("sec3_3_skew_dual_axis.toml");
    for quoted in [
        "202 periods, 71.8 h",
        "[0, −128.4, −4.6]",
        "640 s into the 203rd",
    ] {
        assert!(text.contains(quoted), "the text quotes {quoted}");
    }

    let four = Run::compute(
        &LESSONS
            .iter()
            .find(|l| l.file == "sec4_four_position.toml")
            .expect("lesson")
            .scenario()
            .expect("parses"),
        false,
    )
    .expect("runs");
    assert_eq!(four.whole_cycles.0, 68);
    let u = four.whole_cycles.1.z * ARCSEC_PER_RAD;
    assert!((u - 0.63).abs() < 0.005, "{u}");
    assert!(text_of("sec4_four_position.toml").contains("0.63\" after the last whole period"));
}

/// The auto-compensation lessons: the numbers that follow from an equation are computed here
/// from it; the position errors are regression values of the engine (stated in the texts).
#[test]
fn auto_compensation_lessons_state_the_engines_numbers() {
    use rins_explorer::engine::units::deg_h_to_rad_s;
    let arcsec = |rad: f64| rad * ARCSEC_PER_RAD;
    let b = deg_h_to_rad_s(0.01);
    let still = run("intro_1_auto_compensation_static.toml");
    let turning = run("intro_1_auto_compensation.toml");
    assert!(still.periods.is_empty() && still.rotation_period_s.is_none());
    let day = 86_400.0;
    for v in still.final_sample.state.eps_integral_n.iter() {
        assert!((arcsec(*v) - arcsec(b * day)).abs() < 1e-6, "{v}");
    }
    assert!((arcsec(b * day) - 864.0).abs() < 1e-9);
    assert!((still.final_sample.position_error_m / 1000.0 - 31.7).abs() < 0.05);
    let p1 = turning.periods.get(0).expect("period");
    assert!(
        arcsec(p1.x).abs() < 1e-9 && arcsec(p1.y).abs() < 1e-9,
        "{p1:?}"
    );
    assert!((arcsec(p1.z) - arcsec(b * 60.0)).abs() < 1e-9, "{p1:?}");
    assert!((arcsec(b * 60.0) - 0.6).abs() < 1e-12);
    assert!((turning.final_sample.position_error_m / 1000.0 - 11.5).abs() < 0.05);

    let axis = run("intro_2_rotation_axis_bias.toml");
    assert!((arcsec(axis.periods.get(0).unwrap().z) - 0.6).abs() < 1e-9);
    assert!((axis.final_sample.position_error_m / 1000.0 - 11.5).abs() < 0.05);
    // Tilted by 30 deg: b_z cos(30 deg) per turn; dual-axis-16: nothing.
    let lesson = LESSONS
        .iter()
        .find(|l| l.file == "intro_2_rotation_axis_bias.toml")
        .unwrap();
    let mut tilted = lesson.scenario().unwrap();
    tilted.imu.tilt_deg = 30.0;
    let t = simulate(&tilted.to_input().unwrap(), 2);
    let want = arcsec(b * 60.0 * 30f64.to_radians().cos());
    assert!((arcsec(t.periods.get(0).unwrap().z) - want).abs() < 1e-9);
    assert!((want - 0.52).abs() < 0.005);
    let mut dual = lesson.scenario().unwrap();
    dual.scheme.preset = rins_explorer::scenario::SchemePreset::DualAxis16;
    let d = simulate(&dual.to_input().unwrap(), 2);
    assert!(arcsec(d.final_sample.state.eps_integral_n.norm()) < 1e-6);
    assert!((d.final_sample.position_error_m - 0.2).abs() < 0.05);
}

#[test]
fn scale_factor_and_asymmetry_lessons_state_the_engines_numbers() {
    use rins_explorer::engine::units::rad_s_to_deg_h;
    use std::f64::consts::TAU;
    let arcsec = |rad: f64| rad * ARCSEC_PER_RAD;
    let k = 10e-6;
    let sf = run("intro_3_scale_factor.toml");
    let p1 = sf.periods.get(0).unwrap();
    let w_u = 7.292_115_146_7e-5 * 30f64.to_radians().sin();
    assert!((p1.z - k * (TAU + w_u * 60.0)).abs() < 1e-12 * p1.z);
    assert!((arcsec(k * TAU) - 12.96).abs() < 0.005);
    assert!((rad_s_to_deg_h(k * TAU / 60.0) - 0.216).abs() < 0.0005);
    assert!((arcsec(sf.final_sample.state.eps_integral_n.z) - 18669.0).abs() < 1.0);
    assert!((sf.final_sample.position_error_m / 1000.0 - 249.0).abs() < 0.5);
    let lesson = LESSONS
        .iter()
        .find(|l| l.file == "intro_3_scale_factor.toml")
        .unwrap();
    let mut rev = lesson.scenario().unwrap();
    rev.scheme.preset = rins_explorer::scenario::SchemePreset::Reversing;
    let r = simulate(&rev.to_input().unwrap(), 2);
    // Two turns' Earth-rate parts: dK_z w_ieU 120 s.
    assert!((r.periods.get(0).unwrap().z - k * w_u * 120.0).abs() < 1e-9 * k * w_u * 120.0);
    assert!((arcsec(k * w_u * 120.0) - 0.009).abs() < 0.0005);
    assert!((r.final_sample.position_error_m - 88.0).abs() < 1.0);

    let asym = run("intro_4_asymmetry.toml");
    let p = asym.periods.get(0).unwrap();
    assert!((p.z - 2.0 * k * TAU).abs() < 1e-9 * p.z);
    assert!((arcsec(2.0 * k * TAU) - 25.92).abs() < 0.005);
    assert!((arcsec(asym.final_sample.state.eps_integral_n.z) - 18662.0).abs() < 1.0);
    assert!((asym.final_sample.position_error_m / 1000.0 - 249.0).abs() < 0.5);
    assert!(asym.closed_form_period_rad.is_none());
}
