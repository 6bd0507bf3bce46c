//! Random sensor errors (`docs/model.md`, "Random sensor errors"): the covariance of the
//! navigation error under angle and velocity random walk and Gauss-Markov biases, against
//! closed forms, constant-bias runs, an independent RK4 integration of the Lyapunov equation and
//! Monte Carlo draws.

use nalgebra::{SMatrix, SVector, Vector3};
use rins_explorer::engine::attitude::ImuMounting;
use rins_explorer::engine::covariance::{
    propagate_covariance, propagate_covariance_with, sample_count, sample_times_s,
    RandomCovariance, MAX_SAMPLE_SPACING_S,
};
use rins_explorer::engine::earth::EarthModel;
use rins_explorer::engine::navigation::{
    error_dynamics_matrix, forcing_vector, NavErrorState, StateMatrix, STATE_DIM,
};
use rins_explorer::engine::noise_draws::NoiseRealisations;
use rins_explorer::engine::random_errors::{
    BodyAxis, NoiseKind, NoiseSource, RandomErrors, RandomErrorsError,
};
use rins_explorer::engine::scheme::Scheme;
use rins_explorer::engine::sensor_errors::{AccelErrors, GyroErrors};
use rins_explorer::engine::simulation::{simulate, PropagationOptions, SimulationInput};
use rins_explorer::engine::units::{deg_h_to_rad_s, deg_rt_h_to_rad_rt_s, ug_rt_hz_to_mps2_rt_hz};
use rins_explorer::engine::vehicle::{CourseChange, Sway, VehicleMotion};

fn input(scheme: Scheme, imu: ImuMounting, duration_s: f64) -> SimulationInput {
    SimulationInput {
        gyro: GyroErrors::default(),
        accel: AccelErrors::default(),
        imu,
        latitude_rad: 40f64.to_radians(),
        earth_model: EarthModel::Wgs84,
        scheme,
        vehicle: Default::default(),
        duration_s,
        initial_state: Default::default(),
    }
}

fn tilted() -> ImuMounting {
    ImuMounting {
        heading_rad: 0.3,
        tilt_rad: 0.2,
        tilt_azimuth_rad: -0.7,
    }
}

fn dual_axis_16() -> Scheme {
    Scheme::dual_axis_16(9f64.to_radians(), 60.0).unwrap()
}

fn continuous() -> Scheme {
    Scheme::continuous(6f64.to_radians()).unwrap()
}

fn kind_sources(kind: NoiseKind) -> Vec<NoiseSource> {
    BodyAxis::ALL
        .map(|axis| NoiseSource { kind, axis })
        .to_vec()
}

fn source(kind: NoiseKind, axis: BodyAxis) -> NoiseSource {
    NoiseSource { kind, axis }
}

/// The largest difference of two covariances on the scale of their standard deviations:
/// `max |a_ij - b_ij| / sqrt(b_ii b_jj)` over the entries with a nonzero scale (states of
/// different units compare as correlations).
fn scaled_difference<const D: usize>(a: &SMatrix<f64, D, D>, b: &SMatrix<f64, D, D>) -> f64 {
    let mut worst = 0.0_f64;
    for i in 0..D {
        for j in 0..D {
            let scale = (b[(i, i)] * b[(j, j)]).sqrt();
            if scale > 0.0 {
                worst = worst.max((a[(i, j)] - b[(i, j)]).abs() / scale);
            }
        }
    }
    worst
}

/// [`scaled_difference`] with each state's scale at least `floor` times the largest sigma of its
/// group (attitude, velocity, position, accumulated angle): a state a constant error leaves at
/// zero by symmetry (the accumulated angle of whole turns) is compared on its group's scale,
/// not on its own rounding.
fn scaled_difference_with_floor(a: &StateMatrix, b: &StateMatrix, floor: f64) -> f64 {
    let groups = [0..3, 3..5, 5..7, 7..10];
    let mut scale = [0.0; STATE_DIM];
    for g in groups {
        let largest = g.clone().map(|i| b[(i, i)]).fold(0.0, f64::max);
        for i in g {
            scale[i] = b[(i, i)].max(floor * floor * largest);
        }
    }
    let mut worst = 0.0_f64;
    for i in 0..STATE_DIM {
        for j in 0..STATE_DIM {
            let s = (scale[i] * scale[j]).sqrt();
            if s > 0.0 {
                worst = worst.max((a[(i, j)] - b[(i, j)]).abs() / s);
            }
        }
    }
    worst
}

fn variances(p: &StateMatrix) -> NavErrorState {
    NavErrorState::from_vector(&p.diagonal())
}

#[test]
fn isotropic_white_noise_is_the_same_under_every_scheme() {
    // C Q C^T = Q: with equal noise on the three axes no rotation changes anything.
    let errors = RandomErrors {
        gyro_arw_rad_rt_s: Vector3::repeat(deg_rt_h_to_rad_rt_s(0.002)),
        accel_vrw_mps2_rt_hz: Vector3::repeat(ug_rt_hz_to_mps2_rt_hz(20.0)),
        ..RandomErrors::default()
    };
    let mut sources = kind_sources(NoiseKind::GyroAngleRandomWalk);
    sources.extend(kind_sources(NoiseKind::AccelVelocityRandomWalk));
    let duration_s = 8.0 * 3600.0;
    let totals: Vec<StateMatrix> = [Scheme::stationary(), continuous(), dual_axis_16()]
        .into_iter()
        .map(|scheme| {
            propagate_covariance(&input(scheme, tilted(), duration_s), &errors, &sources, &[])
                .unwrap()
                .total_final_covariance()
        })
        .collect();
    let v = variances(&totals[0]);
    assert!(v.dlat_rad > 0.0 && v.phi_n.z > 0.0);
    for other in &totals[1..] {
        let d = scaled_difference(other, &totals[0]);
        assert!(d < 1e-9, "scaled difference {d:e}");
    }
}

#[test]
fn static_heading_sigma_grows_as_n_sqrt_t_over_a_short_run() {
    // A z gyro's angle random walk on a level, aligned static IMU: eps^n = [0, 0, w], so the
    // accumulated angle's variance is N^2 t exactly and, before the Earth-rate and Schuler
    // couplings turn it (order (w_ie t)^2), phi_U = -int eps_U dt has the same variance.
    let n_g = deg_rt_h_to_rad_rt_s(0.005);
    let errors = RandomErrors {
        gyro_arw_rad_rt_s: Vector3::new(0.0, 0.0, n_g),
        ..RandomErrors::default()
    };
    let duration_s = 600.0;
    let run = input(Scheme::stationary(), ImuMounting::default(), duration_s);
    let times = [60.0, 120.0, 240.0, 360.0, 480.0, 600.0];
    let cov = propagate_covariance(
        &run,
        &errors,
        &[source(NoiseKind::GyroAngleRandomWalk, BodyAxis::Z)],
        &times,
    )
    .unwrap();
    let z = &cov.sources[0];
    let v = variances(&z.final_covariance);
    let t = duration_s;
    assert!((v.eps_integral_n.z / (n_g * n_g * t) - 1.0).abs() < 1e-12);
    // The couplings enter at order (w_ie t)^2 (phi_U' = w_ieN phi_E + ..., phi_E' = -w_ieN phi_U
    // + ...): about -(w_ie t)^2 / 10, 2e-4 at 10 min; bound it by (w_ie t)^2 / 4 at every
    // time, and at one minute the closed form holds to 1e-5.
    let w_ie = rins_explorer::engine::earth::EARTH_RATE_RAD_S;
    for minutes in [1.0, 2.0, 5.0, 10.0] {
        let t = 60.0 * minutes;
        let short = input(Scheme::stationary(), ImuMounting::default(), t);
        let one = propagate_covariance(
            &short,
            &errors,
            &[source(NoiseKind::GyroAngleRandomWalk, BodyAxis::Z)],
            &[],
        )
        .unwrap();
        let heading_sigma = variances(&one.sources[0].final_covariance).phi_n.z.sqrt();
        let off = heading_sigma / (n_g * t.sqrt()) - 1.0;
        assert!(
            off.abs() <= 0.25 * (w_ie * t).powi(2),
            "{minutes} min: {off:e}"
        );
        if minutes == 1.0 {
            assert!(off.abs() < 1e-5);
        }
    }
    // phi_U = -(accumulated angle) to the same order: correlation -1.
    let cross = z.final_covariance[(2, 9)] / (v.phi_n.z * v.eps_integral_n.z).sqrt();
    assert!((cross + 1.0).abs() < 1e-6, "correlation {cross}");
    // The static IMU is walked by 120 s pieces: each time is read at the piece end it falls in.
    let got: Vec<f64> = z.samples.iter().map(|s| s.t_s).collect();
    assert_eq!(got, vec![120.0, 120.0, 240.0, 360.0, 480.0, 600.0]);
}

#[test]
fn accumulated_angle_variance_is_n2_t_under_any_rotation() {
    // The accumulated angle integrates eps^n = C_b^n e_i w with no dynamics: the trace of its
    // covariance is N^2 int |C e_i|^2 dt = N^2 t whatever C does (a check of the quadrature's
    // exactness on rotating pieces).
    let n_g = deg_rt_h_to_rad_rt_s(0.003);
    let errors = RandomErrors {
        gyro_arw_rad_rt_s: Vector3::repeat(n_g),
        ..RandomErrors::default()
    };
    let duration_s = 5.0 * 3600.0 + 123.0;
    let cov = propagate_covariance(
        &input(dual_axis_16(), tilted(), duration_s),
        &errors,
        &[source(NoiseKind::GyroAngleRandomWalk, BodyAxis::Y)],
        &[],
    )
    .unwrap();
    let p = &cov.sources[0].final_covariance;
    let trace = p[(7, 7)] + p[(8, 8)] + p[(9, 9)];
    assert!((trace / (n_g * n_g * duration_s) - 1.0).abs() < 1e-12);
    // Spread over all three directions by the dual-axis scheme.
    assert!(p[(7, 7)] > 0.05 * trace && p[(9, 9)] > 0.05 * trace);
}

/// The final state of a run with one constant error (a gyro or accelerometer bias on `axis`).
fn constant_bias_response(
    run: &SimulationInput,
    gyro: bool,
    axis: usize,
    sigma: f64,
) -> SVector<f64, 10> {
    let mut run = run.clone();
    if gyro {
        run.gyro.bias_rad_s[axis] = sigma;
    } else {
        run.accel.bias_mps2[axis] = sigma;
    }
    simulate(&run, 2).final_sample.state.to_vector()
}

#[test]
fn a_very_long_tau_is_a_constant_bias_modulated_by_the_scheme() {
    // tau -> infinity: the bias is a constant of variance s^2, so P = s^2 J J^T with J the
    // constant bias's response (`simulate`), under every scheme (the modulation is the same).
    let sigma_g = deg_h_to_rad_s(0.01);
    let sigma_a = 3e-5;
    // A Gauss-Markov bias is not quite constant: it decorrelates by t / tau over the run (the
    // accumulated angles' variance is short of the constant bias's by (2/3) t / tau) and
    // wanders by s sqrt(2 t / tau), whose integral a rotation does not cancel. A state whose
    // final response is a near-cancellation of a larger swing (phi_E of a static IMU: 3 % of
    // its Schuler swing), or zero by symmetry (the accumulated angle of whole turns), shows
    // that most: 2.4e-6 of the covariance at tau = 1e13 s, and 1.8e-10 rad of wander in phi_U
    // under continuous rotation at tau = 1e16 s. At tau = 1e22 s that is gone, and what is
    // left is the rounding of the covariance products, about 1e-15 of the largest variance of
    // a state's group (hence the floor of 1e-3 of the group's sigma): within 1e-7 (the static
    // IMU within 1e-11).
    let tau = 1e22;
    let errors = RandomErrors {
        gyro_bias_instability_rad_s: Vector3::repeat(sigma_g),
        gyro_bias_correlation_s: Vector3::repeat(tau),
        accel_bias_instability_mps2: Vector3::repeat(sigma_a),
        accel_bias_correlation_s: Vector3::repeat(tau),
        ..RandomErrors::default()
    };
    let duration_s = 12.0 * 3600.0;
    for scheme in [Scheme::stationary(), continuous(), dual_axis_16()] {
        let run = input(scheme, tilted(), duration_s);
        let sources = [
            source(NoiseKind::GyroBiasInstability, BodyAxis::X),
            source(NoiseKind::GyroBiasInstability, BodyAxis::Z),
            source(NoiseKind::AccelBiasInstability, BodyAxis::Y),
        ];
        let cov = propagate_covariance(&run, &errors, &sources, &[]).unwrap();
        for (s, (gyro, axis, sigma)) in
            cov.sources
                .iter()
                .zip([(true, 0, sigma_g), (true, 2, sigma_g), (false, 1, sigma_a)])
        {
            let j = constant_bias_response(&run, gyro, axis, sigma);
            let want = j * j.transpose();
            let d = scaled_difference_with_floor(&s.final_covariance, &want, 1e-3);
            assert!(d < 1e-7, "{:?}: {d:e}", s.source);
            // The bias itself stays in its steady state.
            assert!((s.final_augmented[(10, 10)] / (sigma * sigma) - 1.0).abs() < 1e-12);
        }
    }
}

/// The final horizontal position sigma of a run, m.
fn position_sigma_m(cov: &RandomCovariance) -> f64 {
    cov.total_final_position_covariance_m2().trace().sqrt()
}

#[test]
fn rotation_helps_a_slow_markov_bias_and_not_a_fast_one() {
    // The crossover: the final position sigma of an isotropic Gauss-Markov gyro bias against
    // tau, static against dual-axis-16 (a position every 80 s, period 1280 s), 24 h.
    // Slow (tau >> period): modulated like a constant bias, rotation wins by orders of
    // magnitude. Fast (tau << the 20 s turns): white noise of PSD 2 s^2 tau, isotropic, which
    // no rotation changes.
    let sigma = deg_h_to_rad_s(0.01);
    let duration_s = 24.0 * 3600.0;
    let sources = kind_sources(NoiseKind::GyroBiasInstability);
    let sigma_at = |scheme: Scheme, tau: f64| {
        let errors = RandomErrors {
            gyro_bias_instability_rad_s: Vector3::repeat(sigma),
            gyro_bias_correlation_s: Vector3::repeat(tau),
            ..RandomErrors::default()
        };
        let run = input(scheme, tilted(), duration_s);
        position_sigma_m(&propagate_covariance(&run, &errors, &sources, &[]).unwrap())
    };
    let taus = [1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6];
    let ratios: Vec<f64> = taus
        .iter()
        .map(|&tau| sigma_at(dual_axis_16(), tau) / sigma_at(Scheme::stationary(), tau))
        .collect();
    // Fast: within 1 % (the residual is the turns' (w tau)^2 / (1 + (w tau)^2) on the
    // correlation within a turn at 9 deg/s).
    assert!((ratios[0] - 1.0).abs() < 0.01, "{ratios:?}");
    // Slow: the constant-bias limit, a factor of hundreds.
    assert!(ratios[6] < 0.005, "{ratios:?}");
    // Between, rotation helps more the slower the bias, and the crossover (ratio 1/2) lies
    // between 10 s and 1000 s, the scale of the scheme's dwells and turns.
    assert!(ratios.windows(2).all(|w| w[1] < w[0]), "{ratios:?}");
    assert!(ratios[1] > 0.5 && ratios[3] < 0.5, "{ratios:?}");

    // And the fast bias is white noise of PSD 2 s^2 tau, to order tau / (the run's time
    // scales).
    let tau = 1.0;
    let white = RandomErrors {
        gyro_arw_rad_rt_s: Vector3::repeat((2.0 * sigma * sigma * tau).sqrt()),
        ..RandomErrors::default()
    };
    let run = input(Scheme::stationary(), tilted(), duration_s);
    let white_sigma = position_sigma_m(
        &propagate_covariance(
            &run,
            &white,
            &kind_sources(NoiseKind::GyroAngleRandomWalk),
            &[],
        )
        .unwrap(),
    );
    let markov_sigma = sigma_at(Scheme::stationary(), tau);
    assert!((markov_sigma / white_sigma - 1.0).abs() < 1e-4);
}

/// The Lyapunov equation of `sources` together, `P' = F P + P F^T + G Q G^T` on the state
/// `[x (10), b_1, .., b_m]` (one bias per Gauss-Markov source), by classical RK4 with steps of
/// `dt` from `t = 0` (Markov states at `s^2`), attitude from `imu_motion_at`: independent of
/// the pieces, the quadrature, the product weights and the cycles of the engine.
fn rk4_lyapunov<const D: usize>(
    run: &SimulationInput,
    errors: &RandomErrors,
    sources: &[NoiseSource],
    dt: f64,
) -> SMatrix<f64, D, D> {
    let a = error_dynamics_matrix(&run.earth());
    let couple = |t: f64, s: &NoiseSource| {
        let c = run.imu_motion_at(t).c_b_n;
        let e = c.column(s.axis.index()).into_owned();
        if s.kind.is_gyro() {
            forcing_vector(&e, &Vector3::zeros())
        } else {
            forcing_vector(&Vector3::zeros(), &e)
        }
    };
    let strength = |s: &NoiseSource| {
        let i = s.axis.index();
        match s.kind {
            NoiseKind::GyroAngleRandomWalk => (errors.gyro_arw_rad_rt_s[i], 0.0),
            NoiseKind::AccelVelocityRandomWalk => (errors.accel_vrw_mps2_rt_hz[i], 0.0),
            NoiseKind::GyroBiasInstability => (
                errors.gyro_bias_instability_rad_s[i],
                errors.gyro_bias_correlation_s[i],
            ),
            NoiseKind::AccelBiasInstability => (
                errors.accel_bias_instability_mps2[i],
                errors.accel_bias_correlation_s[i],
            ),
        }
    };
    let rhs = |t: f64, p: &SMatrix<f64, D, D>| {
        let mut f = SMatrix::<f64, D, D>::zeros();
        let mut q = SMatrix::<f64, D, D>::zeros();
        f.fixed_view_mut::<STATE_DIM, STATE_DIM>(0, 0).copy_from(&a);
        let mut bias = STATE_DIM;
        for s in sources {
            let b = couple(t, s);
            let (value, tau) = strength(s);
            if s.kind.is_markov() {
                f.fixed_view_mut::<STATE_DIM, 1>(0, bias).copy_from(&b);
                f[(bias, bias)] = -1.0 / tau;
                q[(bias, bias)] = 2.0 * value * value / tau;
                bias += 1;
            } else {
                let bb = b * b.transpose() * (value * value);
                let mut block = q.fixed_view_mut::<STATE_DIM, STATE_DIM>(0, 0);
                block += bb;
            }
        }
        f * p + p * f.transpose() + q
    };
    let mut p = SMatrix::<f64, D, D>::zeros();
    let markov = sources.iter().filter(|s| s.kind.is_markov());
    for (bias, s) in (STATE_DIM..).zip(markov) {
        p[(bias, bias)] = strength(s).0.powi(2);
    }
    let steps = (run.duration_s / dt).round() as usize;
    for k in 0..steps {
        let t = k as f64 * dt;
        let k1 = rhs(t, &p);
        let k2 = rhs(t + 0.5 * dt, &(p + k1 * (0.5 * dt)));
        let k3 = rhs(t + 0.5 * dt, &(p + k2 * (0.5 * dt)));
        let k4 = rhs(t + dt, &(p + k3 * dt));
        p += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
    }
    p
}

fn mixed_errors() -> RandomErrors {
    RandomErrors {
        gyro_arw_rad_rt_s: Vector3::new(deg_rt_h_to_rad_rt_s(0.004), 0.0, 0.0),
        gyro_bias_instability_rad_s: Vector3::new(0.0, 0.0, deg_h_to_rad_s(0.02)),
        gyro_bias_correlation_s: Vector3::new(1.0, 1.0, 600.0),
        accel_vrw_mps2_rt_hz: Vector3::new(0.0, ug_rt_hz_to_mps2_rt_hz(30.0), 0.0),
        accel_bias_instability_mps2: Vector3::new(2e-5, 0.0, 0.0),
        accel_bias_correlation_s: Vector3::new(300.0, 1.0, 1.0),
    }
}

fn mixed_sources() -> Vec<NoiseSource> {
    vec![
        source(NoiseKind::GyroAngleRandomWalk, BodyAxis::X),
        source(NoiseKind::GyroBiasInstability, BodyAxis::Z),
        source(NoiseKind::AccelVelocityRandomWalk, BodyAxis::Y),
        source(NoiseKind::AccelBiasInstability, BodyAxis::X),
    ]
}

/// The covariance of `run` under the mixed errors and sources against the independent RK4 of
/// the Lyapunov equation, stepped by `step_s`: 1e-6 is the requirement; the two agree to about
/// 1e-11 (RK4's own error at these steps).
fn assert_mixed_covariance_matches_rk4(run: &SimulationInput, step_s: f64) {
    let errors = mixed_errors();
    let sources = mixed_sources();
    let cov = propagate_covariance(run, &errors, &sources, &[]).unwrap();
    let reference: SMatrix<f64, 12, 12> = rk4_lyapunov(run, &errors, &sources, step_s);
    let want = reference
        .fixed_view::<STATE_DIM, STATE_DIM>(0, 0)
        .into_owned();
    let d = scaled_difference(&cov.total_final_covariance(), &want);
    assert!(d < 1e-9, "scaled difference {d:e}");
}

#[test]
fn covariance_agrees_with_an_independent_rk4_of_the_lyapunov_equation() {
    // Two hours of dual-axis-16 (every step boundary on the RK4 grid of 1/8 s: the forcing's
    // kinks never fall inside an RK4 step), white and Gauss-Markov sources of both triads.
    let run = input(dual_axis_16(), tilted(), 2.0 * 3600.0);
    assert_mixed_covariance_matches_rk4(&run, 0.125);
}

#[test]
fn covariance_on_a_swaying_turning_ship_agrees_with_rk4() {
    // The vehicle's motion under the gimbals, a course change's kinks inside pieces: 40 min.
    let mut run = input(continuous(), tilted(), 2400.0);
    run.vehicle = VehicleMotion {
        heading_rad: 0.4,
        roll: Sway {
            amplitude_rad: 10f64.to_radians(),
            period_s: 12.0,
        },
        pitch: Sway {
            amplitude_rad: 4f64.to_radians(),
            period_s: 9.0,
        },
        yaw: Sway::default(),
        turns: vec![CourseChange {
            start_s: 600.0,
            angle_rad: 90f64.to_radians(),
            speed_rad_s: 3f64.to_radians(),
        }],
        isolate_heading: false,
    };
    assert_mixed_covariance_matches_rk4(&run, 0.0625);
}

#[test]
fn cycle_jumps_halved_pieces_and_the_walk_agree() {
    // Dual-axis-16 jumps one cycle at a time; a continuous turn (60 s) and a static IMU (120 s)
    // jump stretches of several cycles, with samples inside them.
    let errors = mixed_errors();
    let sources = mixed_sources();
    let walk = PropagationOptions {
        use_periodicity: false,
        ..PropagationOptions::default()
    };
    // A ship rolling 10 s and pitching 4 s under dual-axis-16 (1280 s) repeats every period.
    let mut ship = input(dual_axis_16(), tilted(), 30.0 * 3600.0 + 500.0);
    ship.vehicle = VehicleMotion {
        roll: Sway {
            amplitude_rad: 10f64.to_radians(),
            period_s: 10.0,
        },
        pitch: Sway {
            amplitude_rad: 3f64.to_radians(),
            period_s: 4.0,
        },
        ..VehicleMotion::default()
    };
    let runs = [dual_axis_16(), continuous(), Scheme::stationary()]
        .map(|scheme| input(scheme, tilted(), 30.0 * 3600.0 + 500.0));
    for run in runs.into_iter().chain([ship]) {
        let times = sample_times_s(run.duration_s, 50);
        let jumped = propagate_covariance(&run, &errors, &sources, &times).unwrap();
        let walked = propagate_covariance_with(&run, &errors, &sources, &times, &walk).unwrap();
        let total = jumped.total_final_covariance();
        assert!(scaled_difference(&walked.total_final_covariance(), &total) < 1e-11);
        for (a, b) in jumped
            .total_position_covariance_m2()
            .iter()
            .zip(walked.total_position_covariance_m2())
        {
            assert_eq!(a.t_s, b.t_s);
            let scale = b.position_covariance_m2.trace();
            assert!((a.position_covariance_m2 - b.position_covariance_m2).amax() <= 1e-11 * scale);
        }
    }
    let run = input(dual_axis_16(), tilted(), 30.0 * 3600.0 + 500.0);
    let halved = PropagationOptions {
        refinement: 2,
        ..PropagationOptions::default()
    };
    let fine = propagate_covariance_with(&run, &errors, &sources, &[], &halved).unwrap();
    let coarse = propagate_covariance(&run, &errors, &sources, &[]).unwrap();
    let d = scaled_difference(
        &fine.total_final_covariance(),
        &coarse.total_final_covariance(),
    );
    assert!(d < 1e-9, "{d:e}");
}

#[test]
fn samples_fall_where_the_runs_own_samples_do_at_least_every_ten_minutes() {
    let run = input(dual_axis_16(), tilted(), 72.0 * 3600.0);
    let n = sample_count(run.duration_s, 100);
    assert!(n >= 433, "{n}");
    let times = sample_times_s(run.duration_s, 100);
    let spacing = times.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    assert!(spacing <= MAX_SAMPLE_SPACING_S);
    // Asked at the simulation's own sample times, the covariance is read at exactly those.
    let out = simulate(&run, n);
    let asked: Vec<f64> = out.samples.iter().map(|s| s.t_s).collect();
    let errors = mixed_errors();
    let cov = propagate_covariance(&run, &errors, &mixed_sources(), &asked).unwrap();
    let got: Vec<f64> = cov.sources[0].samples.iter().map(|s| s.t_s).collect();
    assert_eq!(got, asked);
    // The variance grows on the whole and ends at the final covariance.
    let total = cov.total_position_covariance_m2();
    let last = total.last().unwrap().position_covariance_m2;
    assert!(last.trace() > total[total.len() / 2].position_covariance_m2.trace());
    assert_eq!(total[0].position_covariance_m2.trace(), 0.0);
}

#[test]
fn monte_carlo_draws_agree_with_the_covariance() {
    // Two hours of dual-axis-16 (whole cycles stepped at once, then the pieces after them),
    // a day of a static IMU (720 cycles of one piece) and a swaying ship (its 12 s roll
    // repeats with the 60 s turn: cycles stepped at once too).
    assert_draws_match_covariance(&input(dual_axis_16(), tilted(), 2.0 * 3600.0), 0x5eed_0000);
    assert_draws_match_covariance(
        &input(Scheme::stationary(), tilted(), 24.0 * 3600.0),
        0x5eed_1000,
    );
    let mut ship = input(continuous(), tilted(), 1200.0);
    ship.vehicle = VehicleMotion {
        roll: Sway {
            amplitude_rad: 10f64.to_radians(),
            period_s: 12.0,
        },
        ..VehicleMotion::default()
    };
    assert_draws_match_covariance(&ship, 0x5eed_2000);
}

/// 1000 draws of the same pieces' noise over `run`. For each state component the sample variance
/// about the known zero mean, N S^2 / P_ii, is chi-square with N = 1000 degrees of freedom;
/// its 4-sigma two-sided bounds (Wilson-Hilferty, false alarm 6e-5 each) put S^2 / P_ii in
/// [0.831, 1.189]. The whole covariance: the Mahalanobis sum over the draws of x^T P^-1 x
/// on the seven states [phi, dv, dL, dlambda] is chi-square with 7000 degrees of freedom,
/// within [0.932, 1.068] of 7000 at 4 sigma. The means are within 4 sigma / sqrt(N).
/// The draws are seeded from `seed` on.
fn assert_draws_match_covariance(run: &SimulationInput, seed: u64) {
    let errors = mixed_errors();
    let sources = mixed_sources();
    let p = propagate_covariance(run, &errors, &sources, &[])
        .unwrap()
        .total_final_covariance();
    let draws = NoiseRealisations::new(run, &errors, &sources).unwrap();
    let n = 1000;
    let finals: Vec<SVector<f64, 10>> = (0..n)
        .map(|i| draws.draw_total(seed + i as u64).to_vector())
        .collect();
    for i in 0..STATE_DIM {
        let var = finals.iter().map(|x| x[i] * x[i]).sum::<f64>() / n as f64;
        let mean = finals.iter().map(|x| x[i]).sum::<f64>() / n as f64;
        let ratio = var / p[(i, i)];
        assert!(
            (0.831..=1.189).contains(&ratio),
            "state {i}: S^2 / P = {ratio}"
        );
        assert!(
            mean.abs() < 4.0 * (p[(i, i)] / n as f64).sqrt(),
            "state {i}: mean {mean}"
        );
    }
    let p7 = p.fixed_view::<7, 7>(0, 0).into_owned();
    let chol = p7.cholesky().unwrap();
    let mahalanobis: f64 = finals
        .iter()
        .map(|x| {
            let x7 = x.fixed_rows::<7>(0).into_owned();
            x7.dot(&chol.solve(&x7))
        })
        .sum();
    let ratio = mahalanobis / (7.0 * n as f64);
    assert!(
        (0.932..=1.068).contains(&ratio),
        "Mahalanobis ratio {ratio}"
    );
}

#[test]
fn bad_inputs_are_errors_and_odd_sample_times_are_harmless() {
    let run = input(continuous(), tilted(), 3600.0);
    let sources = mixed_sources();
    let nan = RandomErrors {
        gyro_arw_rad_rt_s: Vector3::new(f64::NAN, 0.0, 0.0),
        ..RandomErrors::default()
    };
    assert!(matches!(
        propagate_covariance(&run, &nan, &sources, &[]),
        Err(RandomErrorsError::BadValue { .. })
    ));
    let zero_tau = RandomErrors {
        gyro_bias_correlation_s: Vector3::zeros(),
        ..mixed_errors()
    };
    assert!(matches!(
        propagate_covariance(&run, &zero_tau, &sources, &[]),
        Err(RandomErrorsError::BadCorrelation { .. })
    ));
    for duration_s in [f64::NAN, -1.0, f64::INFINITY, 1e30] {
        let bad = input(continuous(), tilted(), duration_s);
        assert!(matches!(
            propagate_covariance(&bad, &mixed_errors(), &sources, &[]),
            Err(RandomErrorsError::BadDuration { .. })
        ));
    }
    // Times before the start, past the end, not a number, in any order.
    let times = [f64::NAN, 7200.0, -5.0, 1800.0, 0.0, f64::INFINITY, 1800.0];
    let cov = propagate_covariance(&run, &mixed_errors(), &sources, &times).unwrap();
    let got: Vec<f64> = cov.sources[0].samples.iter().map(|s| s.t_s).collect();
    assert_eq!(got, vec![3600.0, 3600.0, 0.0, 1800.0, 0.0, 3600.0, 1800.0]);
    // A zero run, a tiny tau and a huge one: finite, no panic.
    let extreme = RandomErrors {
        gyro_bias_instability_rad_s: Vector3::repeat(1e-6),
        gyro_bias_correlation_s: Vector3::new(1e-300, 1e300, 5e-324),
        ..RandomErrors::default()
    };
    for duration_s in [0.0, 1.0, 3600.0] {
        let cov = propagate_covariance(
            &input(continuous(), tilted(), duration_s),
            &extreme,
            &kind_sources(NoiseKind::GyroBiasInstability),
            &sample_times_s(duration_s, 5),
        )
        .unwrap();
        assert!(cov.total_final_covariance().iter().all(|x| x.is_finite()));
    }
}
