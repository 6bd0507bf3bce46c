//! The exact strapdown beside the linear model (`docs/model.md`, "The exact strapdown"): where
//! the paper's linear error model holds, and where it stops being true.

use super::vehicle::{input, ship_at_sea};
use nalgebra::Vector3;
use rins_explorer::engine::mounting::MountingAngles;
use rins_explorer::engine::scheme::Scheme;
use rins_explorer::engine::simulation::{simulate, NavSample, SimulationInput};
use rins_explorer::engine::strapdown::{simulate_exact, ExactRun, BATCH_STEPS};
use rins_explorer::engine::units::deg_h_to_rad_s;
use rins_explorer::engine::vehicle::VehicleMotion;

fn exact_final(run: &SimulationInput, rate_hz: f64) -> NavSample {
    *simulate_exact(run, rate_hz, 10).last().unwrap()
}

/// The linear model's relative error against the exact run: position error, `|dphi| / |phi|`
/// and `|ddv| / |dv|`.
fn linear_relative_errors(run: &SimulationInput, rate_hz: f64) -> [f64; 3] {
    let exact = exact_final(run, rate_hz);
    let linear = simulate(run, 10).final_sample;
    let (e, l) = (&exact.state, &linear.state);
    [
        (linear.position_error_m - exact.position_error_m).abs() / exact.position_error_m,
        (l.phi_n - e.phi_n).norm() / e.phi_n.norm(),
        (l.dv_n - e.dv_n).norm() / e.dv_n.norm(),
    ]
}

fn dual_axis_16() -> Scheme {
    Scheme::dual_axis_16(9f64.to_radians(), 30.0).unwrap()
}

#[test]
fn linear_and_exact_agree_within_half_a_percent_over_72_h_at_rest_and_at_sea() {
    // Every constant term of a designer's IMU (tens of arcsec, hundredths of deg/h, tens of
    // ug and ppm), dual-axis-16, 72 h; at 10 Hz (the exact run is converged there: see below).
    let at_rest = input(dual_axis_16(), VehicleMotion::default(), 72.0);
    for (label, run) in [("at rest", at_rest), ("at sea", ship_at_sea(72.0))] {
        let [position, phi, dv] = linear_relative_errors(&run, 10.0);
        assert!(
            position < 5e-3,
            "{label}: position error differs by {position:e}"
        );
        assert!(phi < 5e-3, "{label}: phi differs by {phi:e}");
        assert!(dv < 5e-3, "{label}: dv differs by {dv:e}");
    }
}

#[test]
fn the_exact_run_is_converged_in_its_update_rate() {
    // On a swaying ship, 10 Hz is within 1e-5 of 40 Hz, and 20 Hz closer by about the 16 of a
    // fourth-order method (at least 8).
    let run = ship_at_sea(3.0);
    let at = |hz: f64| exact_final(&run, hz);
    let (coarse, middle, fine) = (at(10.0), at(20.0), at(40.0));
    let phi_gap =
        |a: &NavSample| (a.state.phi_n - fine.state.phi_n).norm() / fine.state.phi_n.norm();
    let pos_gap =
        |a: &NavSample| (a.position_error_m - fine.position_error_m).abs() / fine.position_error_m;
    assert!(
        phi_gap(&coarse) < 1e-5,
        "phi at 10 Hz is {:e} off",
        phi_gap(&coarse)
    );
    assert!(
        pos_gap(&coarse) < 1e-5,
        "position at 10 Hz is {:e} off",
        pos_gap(&coarse)
    );
    assert!(
        phi_gap(&middle) < phi_gap(&coarse) / 8.0,
        "not fourth order: {:e} then {:e}",
        phi_gap(&coarse),
        phi_gap(&middle)
    );
}

/// Only gyro errors: mounting angles of `arcsec` (a mix of signs) and a bias of `deg_h` per axis.
fn gyro_only(scheme: Scheme, arcsec: f64, deg_h: f64, hours: f64) -> SimulationInput {
    let mut run = input(scheme, VehicleMotion::default(), hours);
    run.accel = Default::default();
    run.gyro = Default::default();
    let a = arcsec;
    run.gyro.mounting = MountingAngles::from_arcsec(a, -a, 0.5 * a, a, -0.7 * a, 0.3 * a);
    run.gyro.bias_rad_s = Vector3::new(deg_h, -0.6 * deg_h, 0.8 * deg_h).map(deg_h_to_rad_s);
    run
}

#[test]
fn for_large_errors_the_linear_model_parts_from_the_exact_run() {
    // Small errors agree; a 100 deg/h bias or 3600" mounting puts the linear model's position
    // several percent (rotating) to tens of percent (static) off.
    let small = linear_relative_errors(&gyro_only(dual_axis_16(), 10.0, 0.01, 24.0), 10.0);
    assert!(small[0] < 1e-3, "10\", 0.01 deg/h: {small:?}");
    let biased = linear_relative_errors(&gyro_only(dual_axis_16(), 0.0, 100.0, 24.0), 10.0);
    assert!(biased[0] > 0.03, "100 deg/h rotating: {biased:?}");
    let mounted = linear_relative_errors(&gyro_only(Scheme::stationary(), 3600.0, 0.0, 24.0), 10.0);
    assert!(mounted[0] > 0.03, "3600\" static: {mounted:?}");
}

/// The table of `docs/model.md`: `cargo test --release --test engine agreement_table --
/// --ignored --nocapture`.
#[test]
#[ignore = "prints the docs' table (a minute in release)"]
fn agreement_table() {
    println!("| errors | scheme | position | phi | dv |");
    println!("|---|---|---|---|---|");
    let cases = [(10.0, 0.0), (100.0, 0.0), (1000.0, 0.0), (3600.0, 0.0)];
    let biases = [
        (0.0, 0.01),
        (0.0, 0.1),
        (0.0, 1.0),
        (0.0, 10.0),
        (0.0, 100.0),
    ];
    for (arcsec, deg_h) in cases.into_iter().chain(biases) {
        for (name, scheme) in [
            ("static", Scheme::stationary()),
            ("dual-axis-16", dual_axis_16()),
        ] {
            let [p, phi, dv] =
                linear_relative_errors(&gyro_only(scheme, arcsec, deg_h, 24.0), 10.0);
            let label = if arcsec > 0.0 {
                format!("mounting {arcsec}\"")
            } else {
                format!("bias {deg_h} deg/h")
            };
            println!("| {label} | {name} | {p:.1e} | {phi:.1e} | {dv:.1e} |");
        }
    }
}

#[test]
fn a_walk_planned_on_another_core_gives_the_same_numbers_as_one_walked_in_slices() {
    // A swaying, turning ship over 0.6 h at 10 Hz: 21,600 steps, more than two batches, so
    // `finish` plans on another core, while slices of a tenth of a batch never do.
    let run = ship_at_sea(0.6);
    let threaded = simulate_exact(&run, 10.0, 50);
    let mut sliced = ExactRun::new(&run, 10.0, 50);
    while !sliced.advance(BATCH_STEPS / 10) {}
    let sliced = sliced.finish();
    assert_eq!(threaded.len(), sliced.len());
    for (a, b) in threaded.iter().zip(&sliced) {
        assert_eq!(a.t_s, b.t_s);
        assert_eq!(a.state, b.state, "at {} s", a.t_s);
    }
    assert!(threaded.last().unwrap().position_error_m > 0.0);
}
