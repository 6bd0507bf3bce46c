//! The design views of the app: their jobs advance in bounded steps to exactly what the batch
//! functions of `rins_explorer::design` compute, a changed scenario cancels them, the heatmap's
//! log colour scale is monotonic with its legend's ends where they belong, a click on a ranked
//! row makes its scheme current, and every view renders at the usual window sizes.

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use rins_explorer::design::budget::budget;
use rins_explorer::design::compare::compare;
use rins_explorer::design::monte_carlo::monte_carlo;
use rins_explorer::design::sensitivity::{sensitivity_matrix, UnitSizes};
use rins_explorer::design::SchemeChoice;
use rins_explorer::gui::design::jobs::{
    BudgetList, CompareList, Job, MonteCarloList, RunList, SensitivityList, StepLimit,
};
use rins_explorer::gui::design::matrix_view::{colormap, LogColorScale};
use rins_explorer::gui::design::{compare_key, compare_view, DesignTab, MONTE_CARLO_SEED};
use rins_explorer::gui::{RinsApp, Startup};
use rins_explorer::scenario::{Scenario, SchemePreset};

/// A short run (the engine is unoptimised in test builds) with errors of every kind, sigmas on
/// a few terms, and a tilted IMU.
const FILE: &str = r#"
latitude_deg = 35.0
[gyro_bias_deg_h]
x = 0.004
y = -0.003
[gyro_scale_factor_ppm]
z = 8.0
[gyro_mounting_arcsec]
xy = 3.0
zy = -2.0
[gyro_bias_deg_h_sigma]
x = 0.005
z = 0.002
[gyro_scale_factor_ppm_sigma]
z = 3.0
[gyro_mounting_arcsec_sigma]
xz = 2.0
[accel_bias_ug_sigma]
y = 20.0
[imu]
tilt_deg = 10.0
tilt_azimuth_deg = 30.0
[scheme]
preset = "four-position"
rate_deg_s = 10.0
dwell_s = 60.0
[run]
duration_h = 4.0
"#;

fn scenario() -> Scenario {
    Scenario::from_toml_str(FILE, "test").expect("test scenario parses")
}

/// Steps `job` `max_runs` at a time (no time box), checking each step's size.
fn step_through<L: RunList>(job: &mut Job<L>, max_runs: usize) -> usize {
    let limit = StepLimit {
        max_runs,
        budget_ms: f64::INFINITY,
    };
    let mut steps = 0;
    while !job.is_finished() {
        let before = job.done();
        let ran = job.step(limit);
        assert!(ran >= 1 && ran <= max_runs, "a step ran {ran}");
        assert_eq!(job.done(), before + ran);
        steps += 1;
        assert!(steps <= job.total(), "no progress");
    }
    assert!(job.error().is_none(), "{:?}", job.error());
    steps
}

#[test]
fn the_jobs_advance_in_bounded_steps_to_the_batch_results() {
    let s = scenario();
    let choices = SchemeChoice::defaults_for(&s);
    let sizes = UnitSizes::default();

    let mut job = Job::new(SensitivityList::new(&s, &choices, &sizes));
    let steps = step_through(&mut job, 7);
    assert_eq!(steps, job.total().div_ceil(7));
    let batch = sensitivity_matrix(&s, &choices, &sizes).expect("batch matrix");
    assert_eq!(job.result(), Some(&batch));

    let mut job = Job::new(BudgetList::new(&s));
    step_through(&mut job, 2);
    assert_eq!(job.result(), Some(&budget(&s).expect("batch budget")));

    let mut job = Job::new(CompareList::new(&s, &choices));
    step_through(&mut job, 3);
    assert_eq!(
        job.result(),
        Some(&compare(&s, &choices).expect("batch compare"))
    );

    let mut job = Job::new(MonteCarloList {
        scenario: s.clone(),
        seed: MONTE_CARLO_SEED,
        draws: 40,
    });
    step_through(&mut job, 9);
    assert_eq!(
        job.result(),
        Some(&monte_carlo(&s, 40, MONTE_CARLO_SEED).expect("batch Monte Carlo"))
    );
}

/// A zero time box still runs one run per step (so a job always progresses), and a generous
/// one runs more than one: the box, not a fixed count, sizes the batches.
#[test]
fn the_time_box_bounds_a_step() {
    let s = scenario();
    let choices = SchemeChoice::defaults_for(&s);
    let mut job = Job::new(SensitivityList::new(&s, &choices, &UnitSizes::default()));
    let zero = StepLimit {
        max_runs: usize::MAX,
        budget_ms: 0.0,
    };
    assert_eq!(job.step(zero), 1);
    assert_eq!(job.step(zero), 1);
    assert_eq!(
        job.progress_text(),
        format!("sensitivity: 2/{} runs", job.total())
    );
    let ran = job.step(StepLimit {
        max_runs: usize::MAX,
        budget_ms: 2000.0,
    });
    assert!(ran > 1, "{ran}");
}

#[test]
fn the_log_colour_scale_is_monotonic_and_its_legend_ends_are_the_extremes() {
    let values = [3.0e-4, 0.02, 1.5, 40.0, 900.0, 2.5e4];
    let scale = LogColorScale::from_values(values).expect("a scale");
    assert_eq!(scale.hi, 2.5e4);
    assert_eq!(scale.lo, 2.5e4 * 1e-6, "at most six decades");
    assert_eq!(scale.position(scale.lo), 0.0);
    assert_eq!(scale.position(scale.hi), 1.0);
    assert_eq!(scale.color(scale.lo), colormap(0.0));
    assert_eq!(scale.color(scale.hi), colormap(1.0));
    // Below the floor, zero, negative, NaN: the dark end; past the top: the bright end.
    for v in [1e-12, 0.0, -5.0, f64::NAN] {
        assert_eq!(scale.position(v), 0.0, "{v}");
    }
    assert_eq!(scale.position(1e9), 1.0);
    // Monotonic in value, and in brightness (the map reads in grey).
    let luma = |c: eframe::egui::Color32| {
        let [r, g, b, _] = c.to_array();
        0.299 * f64::from(r) + 0.587 * f64::from(g) + 0.114 * f64::from(b)
    };
    let mut last = (-1.0, -1.0);
    for k in 0..=120 {
        let v = scale.lo * 10f64.powf(k as f64 * 0.05);
        let p = scale.position(v);
        let l = luma(scale.color(v));
        assert!(p >= last.0 && l >= last.1, "at {v}: {p} {l} after {last:?}");
        last = (p, l);
    }
    // Equal decades, equal steps.
    let d1 = scale.position(10.0) - scale.position(1.0);
    let d2 = scale.position(1000.0) - scale.position(100.0);
    assert!((d1 - d2).abs() < 1e-12 && (d1 - 1.0 / 6.0).abs() < 1e-12);
    // The legend: its first and last ticks are the ends, the decades in between in order.
    let ticks = scale.ticks();
    assert_eq!(ticks.first(), Some(&(scale.lo, 0.0)));
    assert_eq!(ticks.last(), Some(&(scale.hi, 1.0)));
    assert!(ticks.windows(2).all(|w| w[0].1 < w[1].1));
    assert!(ticks.len() >= 5, "{ticks:?}");
    // One value only: a decade below it, the value at the bright end.
    let one = LogColorScale::from_values([7.0]).expect("a scale");
    assert_eq!((one.lo, one.hi, one.position(7.0)), (0.7, 7.0, 1.0));
    assert!(LogColorScale::from_values([0.0, f64::NAN]).is_none());
}

fn harness(scenario: Scenario, size: (f32, f32)) -> Harness<'static, RinsApp> {
    let mut h = Harness::builder()
        .with_size(eframe::egui::vec2(size.0, size.1))
        .build_eframe(move |cc| {
            RinsApp::new(
                cc,
                Startup {
                    scenario: Some(scenario),
                    ..Default::default()
                },
            )
        });
    h.state_mut().set_playing(false);
    h.state_mut().set_synchronous(true);
    h.run();
    h
}

/// Steps frames until the open tab's jobs are done.
fn finish(h: &mut Harness<'static, RinsApp>) {
    for _ in 0..2000 {
        h.step();
        if h.state().design().progress_text().is_none() && frames_settled(h) {
            // One more frame draws the finished result.
            h.step();
            return;
        }
    }
    panic!("the design job did not finish");
}

fn frames_settled(h: &Harness<'static, RinsApp>) -> bool {
    let d = h.state().design();
    match d.tab() {
        DesignTab::Run => true,
        DesignTab::Compare => d.compare_job().is_some_and(Job::is_finished),
        DesignTab::Sensitivity => d.sensitivity_job().is_some_and(Job::is_finished),
        DesignTab::Budget => {
            d.budget_job().is_some_and(Job::is_finished)
                && d.monte_carlo_job().is_some_and(Job::is_finished)
        }
    }
}

#[test]
fn a_changed_scenario_cancels_the_job_and_a_ranked_row_sets_the_scheme() {
    let mut h = harness(scenario(), (1600.0, 1000.0));
    h.state_mut().design_mut().set_tab(DesignTab::Compare);
    h.state_mut().design_mut().set_step_limit(StepLimit {
        max_runs: 1,
        budget_ms: 30.0,
    });
    h.step();
    // One run per pass; egui may run a step in two passes (a discarded first layout).
    let job = h.state().design().compare_job().expect("a compare job");
    let done = job.done();
    assert!((1..=2).contains(&done), "one step, {done} runs");
    assert!(!job.is_finished());
    h.get_by_label_contains(&format!("compare: {done}/6 runs"));
    let restarts = h.state().design().restarts();

    // A new IMU: the half-done job is dropped and a new one starts from zero.
    let ctx = h.ctx.clone();
    let mut other = scenario();
    other.gyro_bias_deg_h.y = 0.01;
    let text = other.to_toml_string();
    assert!(h
        .state_mut()
        .open_scenario_bytes(&ctx, "other.toml", text.as_bytes()));
    h.step();
    let d = h.state().design();
    assert_eq!(d.restarts(), restarts + 1);
    assert_eq!(d.job_key(DesignTab::Compare), Some(&compare_key(&other)));
    assert!(d.compare_job().is_some_and(|j| (1..=2).contains(&j.done())));

    finish(&mut h);
    let runs = h
        .state()
        .design()
        .compare_job()
        .and_then(Job::result)
        .expect("ranked runs")
        .clone();
    assert_eq!(
        runs,
        compare(&other, &SchemeChoice::defaults_for(&other)).expect("batch")
    );
    // Click the best-ranked scheme that is not the current one.
    let (rank, pick) = runs
        .iter()
        .enumerate()
        .find(|(_, r)| r.choice != SchemeChoice::Preset(SchemePreset::FourPosition))
        .expect("another scheme");
    let restarts = h.state().design().restarts();
    h.get_by_label(&compare_view::row_label(rank, pick)).click();
    h.step();
    h.step();
    let SchemeChoice::Preset(preset) = pick.choice else {
        panic!("a preset");
    };
    assert_eq!(h.state().scenario().scheme.preset, preset);
    assert_eq!(h.state().scenario(), &pick.scenario);
    // The same IMU under another preset: the ranking is kept, not recomputed.
    assert_eq!(h.state().design().restarts(), restarts);
    assert!(h.state().output().is_some());
}

#[test]
fn the_views_render_at_both_window_sizes() {
    for size in [(1600.0, 1000.0), (1024.0, 700.0)] {
        let mut h = harness(scenario(), size);
        for tab in [
            DesignTab::Compare,
            DesignTab::Sensitivity,
            DesignTab::Budget,
        ] {
            h.state_mut().design_mut().set_tab(tab);
            if tab == DesignTab::Budget {
                h.state_mut().design_mut().set_draws(60);
            }
            finish(&mut h);
            match tab {
                DesignTab::Compare => {
                    h.get_by_label_contains("1. ");
                }
                DesignTab::Sensitivity => {
                    h.get_by_label_contains("unit sizes");
                }
                DesignTab::Budget => {
                    h.get_by_label_contains("What to calibrate first");
                    h.get_by_label_contains("draws) vs budget");
                }
                DesignTab::Run => {}
            }
        }
        h.state_mut().design_mut().set_tab(DesignTab::Run);
        h.run();
        h.get_by_label_contains("needs a GPU");
    }
}

/// A sigma edited in the budget view is the scenario's, validated; the budget restarts on it.
#[test]
fn a_sigma_edit_changes_the_scenario_and_restarts_the_budget() {
    let mut h = harness(scenario(), (1600.0, 1000.0));
    h.state_mut().design_mut().set_tab(DesignTab::Budget);
    h.state_mut().design_mut().set_draws(20);
    finish(&mut h);
    let before = h
        .state()
        .design()
        .budget_job()
        .and_then(Job::result)
        .cloned();
    h.get_by_label("b_g y").set_value_accesskit(0.004);
    h.step();
    assert_eq!(h.state().scenario().gyro_bias_deg_h_sigma.y, 0.004);
    finish(&mut h);
    let after = h
        .state()
        .design()
        .budget_job()
        .and_then(Job::result)
        .expect("a budget");
    assert_ne!(Some(after), before.as_ref());
    assert_eq!(after, &budget(h.state().scenario()).expect("batch budget"));
    assert!(after
        .terms
        .iter()
        .any(|t| t.term.sigma_name() == "gyro_bias_deg_h_sigma.y"));
}
