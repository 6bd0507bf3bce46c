//! The whole sensor-error budget (`docs/model.md`, "Sensor errors"): the closed form of one
//! turn against the numerical period integral, the facts the auto-compensation lessons show,
//! linearity, and the textbook responses of a static IMU.

use crate::common::gyro_input;
use approx::assert_relative_eq;
use nalgebra::Vector3;
use proptest::prelude::*;
use rins_explorer::engine::attitude::ImuMounting;
use rins_explorer::engine::earth::EARTH_RATE_RAD_S;
use rins_explorer::engine::mounting::MountingAngles;
use rins_explorer::engine::scheme::Scheme;
use rins_explorer::engine::sensor_errors::{AccelErrors, GyroErrors};
use rins_explorer::engine::simulation::{simulate, SimulationInput};
use rins_explorer::engine::units::{deg_h_to_rad_s, ppm_to_ratio, rad_s_to_deg_h, ug_to_mps2};
use std::f64::consts::TAU;

/// A run with the given gyro and accelerometer errors, M = I unless the caller changes it.
fn input_with(gyro: GyroErrors, accel: AccelErrors, scheme: Scheme, hours: f64) -> SimulationInput {
    let mut input = gyro_input(
        MountingAngles::default(),
        ImuMounting::default(),
        30.0,
        scheme,
        hours * 3600.0,
    );
    input.gyro = gyro;
    input.accel = accel;
    input
}

/// A run with the given gyro errors only.
fn gyro_run(gyro: GyroErrors, scheme: Scheme, hours: f64) -> SimulationInput {
    input_with(gyro, AccelErrors::default(), scheme, hours)
}

/// An hour of the one-way turn at [`rate`] with the given gyro errors only.
fn one_way_hour(gyro: GyroErrors) -> SimulationInput {
    gyro_run(gyro, Scheme::continuous(rate()).unwrap(), 1.0)
}

/// The numerical `int eps^n dt` over the first period.
fn first_period(input: &SimulationInput) -> Vector3<f64> {
    let mut one = input.clone();
    one.duration_s = input.scheme.period_s();
    simulate(&one, 2).periods.get(0).expect("one whole period")
}

fn rate() -> f64 {
    6f64.to_radians()
}

fn arb_vec(max: f64) -> impl Strategy<Value = Vector3<f64>> {
    prop::array::uniform3(-max..max).prop_map(Vector3::from)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Point 2 of the model: for one continuous turn about U, eq. (17) with
    /// `Delta' = M (dK_g + dC) M^T` plus the bias term `[0, 0, (M b_g)_U T]` is the period
    /// integral, for any attitude, direction, latitude, bias, scale factor and mounting.
    #[test]
    fn closed_form_with_bias_and_scale_factor_is_the_period_integral(
        bias_deg_h in arb_vec(100.0),
        sf_ppm in arb_vec(10_000.0),
        eta in prop::array::uniform6(-3600.0..3600.0f64),
        heading in -180.0..180.0f64, tilt in 0.0..90.0f64, azimuth in -180.0..180.0f64,
        lat in -89.0..89.0f64,
        rate_deg_s in prop_oneof![0.1..500.0f64, -500.0..-0.1f64],
    ) {
        let gyro = GyroErrors {
            bias_rad_s: bias_deg_h.map(deg_h_to_rad_s),
            scale_factor: sf_ppm.map(ppm_to_ratio),
            scale_asymmetry: Vector3::zeros(),
            mounting: MountingAngles::from_arcsec(eta[0], eta[1], eta[2], eta[3], eta[4], eta[5]),
        };
        let mut input = gyro_run(gyro, Scheme::continuous(rate_deg_s.to_radians()).unwrap(), 1.0);
        input.imu = ImuMounting {
            heading_rad: heading.to_radians(),
            tilt_rad: tilt.to_radians(),
            tilt_azimuth_rad: azimuth.to_radians(),
        };
        input.latitude_rad = lat.to_radians();
        let closed = input.closed_form_period_integral().expect("one uniform turn");
        let numerical = first_period(&input);
        // The scale of the terms: the rate term 2 pi |Delta'| and the Earth-rate and bias
        // terms over one period.
        let period_s = TAU / rate_deg_s.to_radians().abs();
        let scale = TAU * (gyro.linear_matrix().norm())
            + (EARTH_RATE_RAD_S * gyro.linear_matrix().norm() + gyro.bias_rad_s.norm()) * period_s;
        prop_assert!((closed - numerical).norm() <= 1e-10 * scale,
            "closed {closed:?} numerical {numerical:?}");
    }
}

/// "Auto-compensation": a bias on all three axes; rotation about U modulates the horizontal
/// part away and leaves the part along U, `b_z T` per turn.
#[test]
fn rotation_modulates_the_horizontal_bias_away_and_keeps_the_vertical() {
    let b = deg_h_to_rad_s(0.01);
    let gyro = GyroErrors {
        bias_rad_s: Vector3::new(b, b, b),
        ..Default::default()
    };
    let turning = gyro_run(gyro, Scheme::continuous(rate()).unwrap(), 24.0);
    let p = first_period(&turning);
    let period_s = turning.scheme.period_s();
    assert!(
        p.x.abs() < 1e-9 * b * period_s && p.y.abs() < 1e-9 * b * period_s,
        "{p:?}"
    );
    assert_relative_eq!(p.z, b * period_s, max_relative = 1e-12);

    // Side by side over 24 h: the static IMU's position error is far larger.
    let still = gyro_run(gyro, Scheme::stationary(), 24.0);
    let e_static = simulate(&still, 500).final_sample.position_error_m;
    let e_turning = simulate(&turning, 500).final_sample.position_error_m;
    assert!(
        e_static > 2.0 * e_turning,
        "static {e_static} m, turning {e_turning} m"
    );
}

/// "What rotation cannot cancel": the bias along the rotation axis stays under rotation about
/// U; tilting the IMU by theta leaves `b_z cos(theta)` along U, and a dual-axis scheme turns
/// body z over so that its bias cancels too.
#[test]
fn the_bias_along_the_rotation_axis_survives_single_axis_rotation_only() {
    let b = deg_h_to_rad_s(0.01);
    let gyro = GyroErrors {
        bias_rad_s: Vector3::new(0.0, 0.0, b),
        ..Default::default()
    };
    let mut tilted = one_way_hour(gyro);
    tilted.imu.tilt_rad = 30f64.to_radians();
    let p = first_period(&tilted);
    assert_relative_eq!(
        p.z,
        b * 30f64.to_radians().cos() * tilted.scheme.period_s(),
        max_relative = 1e-12
    );
    let dual = gyro_run(gyro, Scheme::dual_axis_16(rate(), 0.0).unwrap(), 1.0);
    let d = first_period(&dual);
    assert!(d.norm() < 1e-9 * b * dual.scheme.period_s(), "{d:?}");
}

/// "Scale factor x rotation rate": `dK_z` under one-way rotation adds `2 pi dK_z` per turn
/// about U (plus the Earth-rate part `dK_z w_ieU T`); 10 ppm at 6 deg/s is 0.216 deg/h.
/// Reversing cancels the `2 pi` part.
#[test]
fn scale_factor_times_rotation_rate_and_reversing_cancels_it() {
    let k = ppm_to_ratio(10.0);
    let gyro = GyroErrors {
        scale_factor: Vector3::new(0.0, 0.0, k),
        ..Default::default()
    };
    let one_way = one_way_hour(gyro);
    let w_u = one_way.earth().w_ie_n().z;
    let period_s = one_way.scheme.period_s();
    let p = first_period(&one_way);
    assert_relative_eq!(p.z, k * (TAU + w_u * period_s), max_relative = 1e-12);
    let drift_deg_h = rad_s_to_deg_h(k * TAU / period_s);
    assert_relative_eq!(drift_deg_h, 0.216, max_relative = 1e-3);

    let reversing = gyro_run(gyro, Scheme::reversing(rate()).unwrap(), 1.0);
    let r = first_period(&reversing);
    // Over the two turns only the Earth-rate part is left: dK_z w_ieU T for each.
    assert_relative_eq!(
        r.z,
        k * w_u * reversing.scheme.period_s(),
        max_relative = 1e-9
    );
}

/// "Asymmetry survives reversing": `dKa_z` adds `2 pi dKa_z` per turn in both directions (the
/// error `dKa_z |w_z|` does not change sign with the rate).
#[test]
fn asymmetry_adds_two_pi_per_turn_in_either_direction() {
    let a = ppm_to_ratio(10.0);
    let gyro = GyroErrors {
        scale_asymmetry: Vector3::new(0.0, 0.0, a),
        ..Default::default()
    };
    let w_u = gyro_run(gyro, Scheme::stationary(), 1.0).earth().w_ie_n().z;
    for rate_rad_s in [rate(), -rate()] {
        let input = gyro_run(gyro, Scheme::continuous(rate_rad_s).unwrap(), 1.0);
        let period_s = input.scheme.period_s();
        let p = first_period(&input);
        // |w_z| = |w + w_ieU| = |w| + sign(w) w_ieU.
        assert_relative_eq!(
            p.z,
            a * (TAU + rate_rad_s.signum() * w_u * period_s),
            max_relative = 1e-12
        );
        assert_eq!(input.closed_form_period_integral(), None);
    }
    let reversing = gyro_run(gyro, Scheme::reversing(rate()).unwrap(), 1.0);
    let r = first_period(&reversing);
    assert_relative_eq!(r.z, 2.0 * a * TAU, max_relative = 1e-9);
}

/// The asymmetry of a horizontal gyro sees `|w_x|` with kinks where the Earth rate in body x
/// changes sign; the engine cuts its quadrature there. Against a fine composite Simpson rule
/// of the same forcing written out here, the period integral agrees closely.
#[test]
fn asymmetry_kinks_are_integrated_accurately() {
    let a = ppm_to_ratio(1000.0);
    let gyro = GyroErrors {
        scale_asymmetry: Vector3::new(a, -0.5 * a, 0.3 * a),
        ..Default::default()
    };
    let mut input = one_way_hour(gyro);
    input.imu = ImuMounting {
        heading_rad: 0.4,
        tilt_rad: 0.3,
        tilt_azimuth_rad: 1.1,
    };
    let got = first_period(&input);
    let m = input.imu.initial_attitude_m();
    let w_ie_n = input.earth().w_ie_n();
    let period_s = input.scheme.period_s();
    let eps = |t: f64| {
        let alpha = rate() * t;
        let (s, c) = alpha.sin_cos();
        let l = nalgebra::Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        let c_b_n = l * m;
        let w_b = c_b_n.transpose() * (w_ie_n + Vector3::new(0.0, 0.0, rate()));
        c_b_n * gyro.scale_asymmetry.component_mul(&w_b.abs())
    };
    let n = 200_000;
    let h = period_s / n as f64;
    let mut want = eps(0.0) + eps(period_s);
    for i in 1..n {
        want += eps(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    want *= h / 3.0;
    // Simpson's error at a kink is O(h^2) of the kink's jump in slope: ~1e-9 relative here.
    assert!(
        (got - want).norm() <= 1e-8 * want.norm(),
        "{got:?} vs {want:?}"
    );
}

/// Every response is linear in the error terms: two sources together give the sum of the
/// responses, to rounding.
#[test]
fn responses_add_up() {
    let gyro_a = GyroErrors {
        bias_rad_s: Vector3::new(1e-8, -2e-8, 3e-8),
        scale_asymmetry: Vector3::new(2e-5, 0.0, -1e-5),
        ..Default::default()
    };
    let gyro_b = GyroErrors {
        scale_factor: Vector3::new(-3e-5, 1e-5, 2e-5),
        mounting: MountingAngles::from_arcsec(10.0, -20.0, 15.0, 30.0, -12.0, 18.0),
        ..Default::default()
    };
    let accel_a = AccelErrors {
        bias_mps2: Vector3::new(ug_to_mps2(50.0), ug_to_mps2(-30.0), ug_to_mps2(20.0)),
        ..Default::default()
    };
    let accel_b = AccelErrors {
        scale_factor: Vector3::new(1e-4, -2e-4, 3e-4),
        mounting: MountingAngles::from_arcsec(5.0, 3.0, -4.0, 6.0, 2.0, -1.0),
        ..Default::default()
    };
    let both_gyro = GyroErrors {
        bias_rad_s: gyro_a.bias_rad_s,
        scale_asymmetry: gyro_a.scale_asymmetry,
        scale_factor: gyro_b.scale_factor,
        mounting: gyro_b.mounting,
    };
    let both_accel = AccelErrors {
        bias_mps2: accel_a.bias_mps2,
        scale_factor: accel_b.scale_factor,
        mounting: accel_b.mounting,
    };
    for scheme in [
        Scheme::four_position(10f64.to_radians(), 60.0).unwrap(),
        Scheme::dual_axis_8(9f64.to_radians(), 10.0).unwrap(),
    ] {
        let run = |g, a| {
            let mut input = input_with(g, a, scheme.clone(), 72.0);
            input.imu.tilt_rad = 0.05;
            simulate(&input, 50).final_sample.state.to_vector()
        };
        let sum = run(gyro_a, accel_a) + run(gyro_b, accel_b);
        let together = run(both_gyro, both_accel);
        assert!(
            (sum - together).norm() <= 1e-12 * together.norm(),
            "{sum} vs {together}"
        );
    }
}

/// A constant drift on a static IMU gives the textbook secular longitude error
/// `dlambda' = eps_N cos L + eps_U sin L` beside the Schuler and Earth-rate oscillations. Over
/// whole Earth periods (2 pi / w_ie) the Earth-rate oscillation comes back to its start; what
/// the Schuler oscillation adds is of order 1 / (w_s T), 0.3 % over three days.
#[test]
fn a_static_drift_gives_the_secular_longitude_error() {
    let eps = Vector3::new(0.0, deg_h_to_rad_s(0.01), deg_h_to_rad_s(0.004));
    let gyro = GyroErrors {
        bias_rad_s: eps,
        ..Default::default()
    };
    let mut input = gyro_run(gyro, Scheme::stationary(), 1.0);
    input.duration_s = 3.0 * TAU / EARTH_RATE_RAD_S;
    let lat = input.latitude_rad;
    let dlon = simulate(&input, 2).final_sample.state.dlon_rad;
    let want = (eps.y * lat.cos() + eps.z * lat.sin()) * input.duration_s;
    assert_relative_eq!(dlon, want, max_relative = 0.01);
}

/// An accelerometer bias on a static IMU gives the level tilt `phi_N = nabla_E / g`,
/// `phi_E = -nabla_N / g` (from `f^n x phi + nabla^n = 0`), about which the Schuler oscillation
/// swings: the mean over whole Schuler periods.
#[test]
fn an_accelerometer_bias_gives_the_mean_level_tilt() {
    let accel = AccelErrors {
        bias_mps2: Vector3::new(ug_to_mps2(100.0), ug_to_mps2(-60.0), ug_to_mps2(40.0)),
        ..Default::default()
    };
    let mut input = input_with(GyroErrors::default(), accel, Scheme::stationary(), 1.0);
    let earth = input.earth();
    input.duration_s = 4.0 * earth.schuler_period_s();
    let out = simulate(&input, 8000);
    let (mut mean_e, mut mean_n, mut total) = (0.0, 0.0, 0.0);
    for w in out.samples.windows(2) {
        let dt = w[1].t_s - w[0].t_s;
        mean_e += 0.5 * (w[0].state.phi_n.x + w[1].state.phi_n.x) * dt;
        mean_n += 0.5 * (w[0].state.phi_n.y + w[1].state.phi_n.y) * dt;
        total += dt;
    }
    let g = earth.g_mps2;
    // M = I: body x, y are East, North.
    assert_relative_eq!(mean_n / total, accel.bias_mps2.x / g, max_relative = 0.02);
    assert_relative_eq!(mean_e / total, -accel.bias_mps2.y / g, max_relative = 0.02);
}

/// A static IMU has no rotation period and no per-period accumulations.
#[test]
fn a_static_imu_has_no_period() {
    let input = input_with(
        GyroErrors::default(),
        AccelErrors::default(),
        Scheme::stationary(),
        24.0,
    );
    let out = simulate(&input, 100);
    assert_eq!(out.rotation_period_s, None);
    assert!(out.periods.is_empty());
    assert_eq!(out.closed_form_period_rad, None);
    assert_eq!(out.final_sample.t_s, 24.0 * 3600.0);
}
