//! The moving vehicle (`docs/model.md`, "The moving vehicle"): the facts the model states, a
//! closed form, an independent integration of the error model, and the convergence of the
//! quadrature pieces that follow the sway.

use approx::assert_relative_eq;
use nalgebra::{Matrix3, Vector3};
use rins_explorer::engine::attitude::ImuMounting;
use rins_explorer::engine::earth::EarthModel;
use rins_explorer::engine::mounting::MountingAngles;
use rins_explorer::engine::navigation::{
    error_dynamics_matrix, forcing_vector, NavErrorState, StateVector,
};
use rins_explorer::engine::scheme::Scheme;
use rins_explorer::engine::sensor_errors::{AccelErrors, GyroErrors};
use rins_explorer::engine::simulation::{
    simulate, simulate_with, PeriodAccumulations, Propagation, PropagationOptions, SimulationInput,
    SimulationOutput,
};
use rins_explorer::engine::units::{deg_h_to_rad_s, ppm_to_ratio, ug_to_mps2};
use rins_explorer::engine::vehicle::{CourseChange, Sway, VehicleMotion};

/// A run sampled exactly on its grid (runs cut into different pieces then sample the same
/// times).
fn on_grid(run: &SimulationInput, samples: usize) -> SimulationOutput {
    let options = PropagationOptions {
        exact_sample_times: true,
        ..PropagationOptions::default()
    };
    simulate_with(run, samples, options)
}

/// Every constant error term on, as a designer's IMU.
pub fn every_term() -> (GyroErrors, AccelErrors) {
    let gyro = GyroErrors {
        bias_rad_s: Vector3::new(0.01, -0.007, 0.012).map(deg_h_to_rad_s),
        scale_factor: Vector3::new(5.0, -3.0, 8.0).map(ppm_to_ratio),
        scale_asymmetry: Vector3::zeros(),
        mounting: MountingAngles::from_arcsec(10.0, -20.0, 15.0, 30.0, -12.0, 18.0),
    };
    let accel = AccelErrors {
        bias_mps2: Vector3::new(30.0, -20.0, 50.0).map(ug_to_mps2),
        scale_factor: Vector3::new(20.0, 10.0, -15.0).map(ppm_to_ratio),
        mounting: MountingAngles::from_arcsec(5.0, 3.0, -4.0, 6.0, 2.0, -1.0),
    };
    (gyro, accel)
}

pub fn input(scheme: Scheme, vehicle: VehicleMotion, hours: f64) -> SimulationInput {
    let (gyro, accel) = every_term();
    SimulationInput {
        gyro,
        accel,
        imu: ImuMounting {
            heading_rad: 0.2,
            tilt_rad: 1f64.to_radians(),
            tilt_azimuth_rad: 0.4,
        },
        latitude_rad: 35f64.to_radians(),
        earth_model: EarthModel::Wgs84,
        scheme,
        vehicle,
        duration_s: hours * 3600.0,
        initial_state: Default::default(),
    }
}

pub fn sway(amplitude_deg: f64, period_s: f64) -> Sway {
    Sway {
        amplitude_rad: amplitude_deg.to_radians(),
        period_s,
    }
}

pub fn turn(start_h: f64, angle_deg: f64, rate_deg_s: f64) -> CourseChange {
    CourseChange {
        start_s: start_h * 3600.0,
        angle_rad: angle_deg.to_radians(),
        speed_rad_s: rate_deg_s.to_radians(),
    }
}

/// The largest difference of the two runs' samples (same times), relative to the largest
/// value, over every state component.
fn samples_differ_by(a: &SimulationOutput, b: &SimulationOutput) -> f64 {
    assert_eq!(a.samples.len(), b.samples.len());
    let vector = |s: &rins_explorer::engine::simulation::NavSample| {
        let st = &s.state;
        vec![
            st.phi_n.x,
            st.phi_n.y,
            st.phi_n.z,
            st.dv_n.x,
            st.dv_n.y,
            st.dlat_rad * 6.4e6,
            st.dlon_rad * 6.4e6,
        ]
    };
    let mut worst = 0.0_f64;
    let mut scale = [0.0_f64; 7];
    for s in &b.samples {
        for (k, v) in vector(s).into_iter().enumerate() {
            scale[k] = scale[k].max(v.abs());
        }
    }
    for (sa, sb) in a.samples.iter().zip(&b.samples) {
        assert_relative_eq!(sa.t_s, sb.t_s, epsilon = 1e-6);
        for (k, (va, vb)) in vector(sa).into_iter().zip(vector(sb)).enumerate() {
            worst = worst.max((va - vb).abs() / scale[k]);
        }
    }
    worst
}

#[test]
fn with_isolation_a_vehicle_that_only_yaws_is_the_vehicle_at_rest() {
    let rate = 6f64.to_radians();
    for scheme in [
        Scheme::reversing(rate).unwrap(),
        Scheme::dual_axis_16(rate, 60.0).unwrap(),
    ] {
        let yawing = VehicleMotion {
            heading_rad: 0.7,
            yaw: sway(8.0, 12.0),
            turns: vec![turn(1.0, 90.0, 3.0), turn(3.5, -135.0, 1.5)],
            isolate_heading: true,
            ..VehicleMotion::default()
        };
        let moving = on_grid(&input(scheme.clone(), yawing, 6.0), 200);
        let at_rest = on_grid(&input(scheme, VehicleMotion::at_rest(0.7), 6.0), 200);
        let diff = samples_differ_by(&moving, &at_rest);
        assert!(diff < 1e-9, "isolated yaw changed the run by {diff:e}");
        assert_eq!(moving.periods.len(), at_rest.periods.len());
        let k = at_rest.periods.len() / 2;
        let (a, b) = (
            moving.periods.get(k).unwrap(),
            at_rest.periods.get(k).unwrap(),
        );
        assert_relative_eq!(a, b, epsilon = 1e-9 * b.norm());
    }
}

#[test]
fn without_isolation_a_turn_against_the_scheme_leaves_the_imu_static() {
    // The vehicle turns at -6 deg/s for the whole run, the gimbal at +6 deg/s: in n the IMU
    // stands still at the vehicle's initial heading.
    let rate_deg_s = 6.0;
    let hours = 4.0;
    let against = VehicleMotion {
        heading_rad: -0.5,
        turns: vec![turn(0.0, -rate_deg_s * hours * 3600.0, rate_deg_s)],
        ..VehicleMotion::default()
    };
    let rate = rate_deg_s.to_radians();
    let turning = on_grid(
        &input(Scheme::continuous(rate).unwrap(), against, hours),
        150,
    );
    let static_imu = on_grid(
        &input(Scheme::stationary(), VehicleMotion::at_rest(-0.5), hours),
        150,
    );
    let diff = samples_differ_by(&turning, &static_imu);
    assert!(diff < 1e-9, "the turning vehicle differs by {diff:e}");
    // ... whereas with heading isolation the scheme turns the IMU as on a vehicle at rest.
    let isolated = VehicleMotion {
        isolate_heading: true,
        ..turning_vehicle(-0.5, rate_deg_s, hours)
    };
    let with_isolation = on_grid(
        &input(Scheme::continuous(rate).unwrap(), isolated, hours),
        150,
    );
    let continuous = on_grid(
        &input(
            Scheme::continuous(rate).unwrap(),
            VehicleMotion::at_rest(-0.5),
            hours,
        ),
        150,
    );
    assert!(samples_differ_by(&with_isolation, &continuous) < 1e-9);
    assert!(samples_differ_by(&continuous, &static_imu) > 0.1);
}

fn turning_vehicle(heading_rad: f64, rate_deg_s: f64, hours: f64) -> VehicleMotion {
    VehicleMotion {
        heading_rad,
        turns: vec![turn(0.0, -rate_deg_s * hours * 3600.0, rate_deg_s)],
        ..VehicleMotion::default()
    }
}

#[test]
fn a_vehicle_at_rest_with_a_heading_turns_a_single_axis_imu_by_that_heading() {
    // On one axis Rz(psi0) commutes with the outer gimbal: the vehicle's heading is the IMU's.
    let scheme = Scheme::four_position(6f64.to_radians(), 300.0).unwrap();
    let on_vehicle = input(scheme.clone(), VehicleMotion::at_rest(0.9), 24.0);
    let mut turned_imu = input(scheme, VehicleMotion::default(), 24.0);
    turned_imu.imu.heading_rad += 0.9;
    let a = on_grid(&on_vehicle, 100);
    let b = on_grid(&turned_imu, 100);
    assert!(samples_differ_by(&a, &b) < 1e-12);
    let continuous = input(
        Scheme::continuous(6f64.to_radians()).unwrap(),
        VehicleMotion::at_rest(0.9),
        1.0,
    );
    let want = continuous.closed_form_period_integral().unwrap();
    let got = simulate(&continuous, 10).periods.get(0).unwrap();
    assert_relative_eq!(got, want, epsilon = 1e-9 * want.norm());
}

/// `J0(x) = sum (-1)^k (x/2)^{2k} / (k!)^2`.
fn bessel_j0(x: f64) -> f64 {
    let mut term = 1.0;
    let mut sum = 1.0;
    for k in 1..40 {
        term *= -(x / 2.0) * (x / 2.0) / (k as f64 * k as f64);
        sum += term;
    }
    sum
}

#[test]
fn rolling_tilts_a_z_bias_by_the_bessel_mean_of_the_roll() {
    // A static, level IMU (body = vehicle axes) with a bias on z only, rolling
    // gamma = A sin(w t): eps^n = b [sin gamma, 0, cos gamma], so over whole roll periods
    // int eps^n dt = [0, 0, b t J0(A)].
    let b_rad_s = deg_h_to_rad_s(0.05);
    let gyro = GyroErrors {
        bias_rad_s: Vector3::new(0.0, 0.0, b_rad_s),
        ..GyroErrors::default()
    };
    for amplitude_deg in [10.0, 30.0, 45.0] {
        let rolling = VehicleMotion {
            roll: sway(amplitude_deg, 8.0),
            ..VehicleMotion::default()
        };
        let mut run = input(Scheme::stationary(), rolling, 1.0);
        run.gyro = gyro;
        run.accel = AccelErrors::default();
        run.imu = ImuMounting::default();
        let got = simulate(&run, 10).final_sample.state.eps_integral_n;
        let want_u = b_rad_s * 3600.0 * bessel_j0(amplitude_deg.to_radians());
        assert_relative_eq!(got.z, want_u, max_relative = 1e-10);
        assert!(got.x.abs() < 1e-10 * want_u, "E: {:e}", got.x);
        assert!(got.y.abs() < 1e-12 * want_u, "N: {:e}", got.y);
    }
}

/// A swaying, turning vehicle under dual-axis-16 with every constant term on: the case the
/// benches time.
pub fn ship_at_sea(hours: f64) -> SimulationInput {
    let vehicle = VehicleMotion {
        heading_rad: 0.3,
        roll: sway(10.0, 10.0),
        pitch: sway(4.0, 7.0),
        yaw: sway(2.0, 15.0),
        turns: vec![turn(0.5, 60.0, 2.0)],
        isolate_heading: false,
    };
    input(
        Scheme::dual_axis_16(9f64.to_radians(), 30.0).unwrap(),
        vehicle,
        hours,
    )
}

#[test]
fn halving_the_pieces_on_a_swaying_ship_changes_nothing_that_shows() {
    let run = ship_at_sea(3.0);
    let fine = PropagationOptions {
        refinement: 2,
        exact_sample_times: true,
        ..PropagationOptions::default()
    };
    let a = on_grid(&run, 100);
    let b = simulate_with(&run, 100, fine);
    let diff = samples_differ_by(&a, &b);
    assert!(diff < 1e-8, "halved pieces differ by {diff:e}");
    // The asymmetry's kinks, found numerically on a moving deck, converge too.
    let mut asymmetric = run;
    asymmetric.gyro.scale_asymmetry = Vector3::new(20.0, -10.0, 15.0).map(ppm_to_ratio);
    let a = on_grid(&asymmetric, 100);
    let b = simulate_with(&asymmetric, 100, fine);
    let diff = samples_differ_by(&a, &b);
    assert!(
        diff < 1e-8,
        "halved pieces with asymmetry differ by {diff:e}"
    );
}

/// The navigation error model integrated by classical Runge-Kutta at `step_s`, with the body's
/// attitude built here from the model's formulas (not the engine's vehicle code).
fn rk4_reference(run: &SimulationInput, step_s: f64) -> StateVector {
    let earth = run.earth();
    let a = error_dynamics_matrix(&earth);
    let m = run.imu.initial_attitude_m();
    let v = &run.vehicle;
    let rz = |t: f64| rins_explorer::engine::attitude::rot_z(t);
    let rx = |t: f64| rins_explorer::engine::attitude::rot_x(t);
    let ry = |t: f64| rins_explorer::engine::vehicle::rot_y(t);
    let attitude = |t: f64| -> Matrix3<f64> {
        let s = |sw: &Sway| sw.amplitude_rad * (std::f64::consts::TAU * t / sw.period_s).sin();
        let turned: f64 = v.turns.iter().map(|c| c.progress_and_rate(t).0).sum();
        let psi = v.heading_rad + s(&v.yaw) + turned;
        let g = run.scheme.state_at(t);
        rz(psi)
            * rx(s(&v.pitch))
            * ry(s(&v.roll))
            * rz(g.angles.outer_rad)
            * rx(g.angles.inner_rad)
            * m
    };
    let sources = run.sources();
    // w_nb^n from a difference of the attitude, C' C^T = [w x]: one-sided at the ends of a step
    // (`side` +1 and -1: the rates jump at step and turn boundaries, which lie on the grid),
    // central in its middle.
    let forcing = |t: f64, side: f64| -> StateVector {
        let h = 1e-6;
        let (t0, t1) = match side {
            s if s > 0.0 => (t, t + h),
            s if s < 0.0 => (t - h, t),
            _ => (t - h, t + h),
        };
        let c_b_n = attitude(t);
        let omega = (attitude(t1) - attitude(t0)) / (t1 - t0) * c_b_n.transpose();
        let w_nb_n = Vector3::new(omega[(2, 1)], omega[(0, 2)], omega[(1, 0)]);
        let w_ib_b = c_b_n.transpose() * (sources.w_ie_n + w_nb_n);
        let eps = c_b_n * run.gyro.rate_error_b(&w_ib_b);
        let nabla = c_b_n * run.accel.force_error_b(&(c_b_n.transpose() * sources.f_n));
        forcing_vector(&eps, &nabla)
    };
    let mut x = StateVector::zeros();
    let n = (run.duration_s / step_s).round() as usize;
    for i in 0..n {
        let t = i as f64 * step_s;
        let mid = forcing(t + step_s / 2.0, 0.0);
        let k1 = a * x + forcing(t, 1.0);
        let k2 = a * (x + k1 * (step_s / 2.0)) + mid;
        let k3 = a * (x + k2 * (step_s / 2.0)) + mid;
        let k4 = a * (x + k3 * step_s) + forcing(t + step_s, -1.0);
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (step_s / 6.0);
    }
    x
}

#[test]
fn a_swaying_ship_matches_an_independent_runge_kutta_integration() {
    // One hour (the course change falls inside), without the turn's kinks inside an RK4 step:
    // the turn starts and ends on the step grid.
    let run = ship_at_sea(1.0);
    let engine = simulate(&run, 10).final_sample.state;
    assert_navigation_matches(&engine, &rk4_reference(&run, 0.05));
}

/// Asserts that the engine's `phi`, `dv` and position errors are `reference`'s within 1e-5
/// relative.
fn assert_navigation_matches(engine: &NavErrorState, reference: &StateVector) {
    let phi = Vector3::new(reference[0], reference[1], reference[2]);
    assert_relative_eq!(engine.phi_n, phi, max_relative = 1e-5);
    assert_relative_eq!(engine.dv_n.x, reference[3], max_relative = 1e-5);
    assert_relative_eq!(engine.dv_n.y, reference[4], max_relative = 1e-5);
    assert_relative_eq!(engine.dlat_rad, reference[5], max_relative = 1e-5);
    assert_relative_eq!(engine.dlon_rad, reference[6], max_relative = 1e-5);
}

#[test]
fn a_swaying_ship_with_the_asymmetry_matches_an_independent_runge_kutta_integration() {
    // The asymmetry's |w| has kinks inside the RK4 steps, where its error falls as the step's
    // square: 15 min of the ship (the course change starts inside) at 20 ms agree to about
    // 1e-6. The engine takes the kinks from its samples' interpolants (simulation/rate_zeros.rs).
    let mut run = ship_at_sea(0.25);
    run.gyro.scale_asymmetry = Vector3::new(20.0, -10.0, 15.0).map(ppm_to_ratio);
    let engine = simulate(&run, 10).final_sample.state;
    let reference = rk4_reference(&run, 0.02);
    assert_navigation_matches(&engine, &reference);
    let accumulated = Vector3::new(reference[7], reference[8], reference[9]);
    assert_relative_eq!(engine.eps_integral_n, accumulated, max_relative = 1e-5);
    // The asymmetry is no small part of it: without it the misalignment is another.
    let mut without = run;
    without.gyro.scale_asymmetry = Vector3::zeros();
    let phi_without = simulate(&without, 10).final_sample.state.phi_n;
    assert!((engine.phi_n - phi_without).norm() > 0.1 * engine.phi_n.norm());
}

/// A ship whose roll (10 s), pitch (5 s) and yaw sway (20 s) repeat with dual-axis-16's 800 s
/// period, with the asymmetry; if `turns`, changing course twice (the second turn starts inside
/// a cycle).
fn repeating_ship(isolate_heading: bool, turns: bool) -> SimulationInput {
    let turns = if turns {
        vec![turn(2.0, 60.0, 2.0), turn(5.1, -30.0, 1.0)]
    } else {
        Vec::new()
    };
    let vehicle = VehicleMotion {
        heading_rad: 0.3,
        roll: sway(10.0, 10.0),
        pitch: sway(4.0, 5.0),
        yaw: sway(2.0, 20.0),
        turns,
        isolate_heading,
    };
    let mut run = input(
        Scheme::dual_axis_16(9f64.to_radians(), 30.0).unwrap(),
        vehicle,
        8.0,
    );
    run.gyro.scale_asymmetry = Vector3::new(20.0, -10.0, 15.0).map(ppm_to_ratio);
    run
}

/// Asserts that two runs' final states and periods agree: each vector within `tolerance` of
/// its norm.
fn assert_runs_agree(got: &SimulationOutput, want: &SimulationOutput, tolerance: f64) {
    let (g, w) = (&got.final_sample.state, &want.final_sample.state);
    let close = |a: Vector3<f64>, b: Vector3<f64>| (a - b).norm() <= tolerance * b.norm();
    assert!(close(g.phi_n, w.phi_n), "phi {} vs {}", g.phi_n, w.phi_n);
    assert!(
        close(g.eps_integral_n, w.eps_integral_n),
        "accumulated angle"
    );
    let (gv, wv) = (g.dv_n, w.dv_n);
    assert!((gv - wv).norm() <= tolerance * wv.norm(), "dv {gv} vs {wv}");
    let position = |s: &NavErrorState| Vector3::new(s.dlat_rad, s.dlon_rad, 0.0);
    assert!(close(position(g), position(w)), "position");
    assert_eq!(got.periods.len(), want.periods.len());
    for (a, b) in got.periods.iter().zip(want.periods.iter()) {
        assert!(close(a, b), "period {a} vs {b}");
    }
}

#[test]
fn a_ship_whose_motion_repeats_jumps_whole_cycles_to_the_walks_numbers() {
    let walk_all = PropagationOptions {
        use_periodicity: false,
        ..PropagationOptions::default()
    };
    // With course changes the walk learns the cycle between them; without, the cycle repeats
    // from the start and is integrated once.
    for (isolate_heading, turns) in [(false, true), (true, true), (false, false)] {
        let run = repeating_ship(isolate_heading, turns);
        // Few samples: most cycles are jumped whole; many: walked on the learnt map.
        for samples in [6, 400] {
            let fast = simulate(&run, samples);
            let walked = simulate_with(&run, samples, walk_all);
            assert_runs_agree(&fast, &walked, 1e-9);
        }
        // The jumps are real: in the same work, the walk with the motion's cycle gets further.
        let progress = |options: PropagationOptions| {
            let mut propagation = Propagation::new(&run, 6, options);
            propagation.advance(&mut PeriodAccumulations::default(), 10_000);
            propagation.fraction_done()
        };
        let (fast, walked) = (progress(PropagationOptions::default()), progress(walk_all));
        assert!(fast == 1.0 && walked < 0.5, "{fast} vs {walked}");
        // And the run in small slices is the same run, to the bit.
        let mut sliced = Propagation::new(&run, 400, PropagationOptions::default());
        let mut periods = PeriodAccumulations::default();
        while !sliced.advance(&mut periods, 500) {}
        let sliced = SimulationOutput::from_parts(sliced.finish(&mut periods), periods);
        assert_eq!(sliced, simulate(&run, 400));
    }
}
