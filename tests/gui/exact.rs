//! The exact strapdown in the app: the "exact" box runs it beside the linear model, whose
//! navigation error it then matches where the errors are small.

use crate::harness::{lesson_scenario, open};
use egui_kittest::kittest::Queryable;

#[test]
fn the_exact_box_draws_the_exact_strapdown_beside_the_linear_model() {
    let mut scenario = lesson_scenario("vehicle_2_roll_and_pitch.toml");
    scenario.run.duration_h = 2.0;
    let mut h = open(scenario);
    assert!(h.state().plotted().exact_position_error_m.is_empty());
    h.get_by_label("exact").click();
    h.run();
    let plotted = h.state().plotted().clone();
    assert!(
        !plotted.exact_position_error_m.is_empty(),
        "no exact run drawn"
    );
    // The same run's end, linear and exact: small errors, so they agree to 0.5 %.
    let linear = plotted.position_error_m.last().unwrap();
    let exact = plotted.exact_position_error_m.last().unwrap();
    assert!(
        (linear[0] - exact[0]).abs() < 1e-6,
        "end times {linear:?} {exact:?}"
    );
    assert!(
        (linear[1] - exact[1]).abs() < 5e-3 * linear[1],
        "linear {} m, exact {} m",
        linear[1],
        exact[1]
    );
    let (lp, ep) = (
        plotted.phi_arcsec.last().unwrap(),
        plotted.exact_phi_arcsec.last().unwrap(),
    );
    for c in 1..4 {
        assert!((lp[c] - ep[c]).abs() < 0.01 * lp[1..].iter().map(|v| v.abs()).fold(0.0, f64::max));
    }
    // Off again: the exact series go.
    h.get_by_label("exact").click();
    h.run();
    assert!(h.state().plotted().exact_position_error_m.is_empty());
}
