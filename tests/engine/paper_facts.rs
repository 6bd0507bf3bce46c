//! The paper's equations and statements, each by its own name, checked against the engine's
//! numerical integration of `eps^n(t)`.

use crate::common::{close_rel, gyro_input};
use approx::assert_relative_eq;
use nalgebra::Vector3;
use proptest::prelude::*;
use rins_explorer::engine::attitude::ImuMounting;
use rins_explorer::engine::drift::{
    aligned_axis_period_integral_eq20, closed_form_period_integral, delta_prime,
    orthogonal_mounting_period_integral_eq24, tilted_axis_residual_drift_eq22,
    DeltaPrimeCombinations,
};
use rins_explorer::engine::earth::EarthModel;
use rins_explorer::engine::mounting::{MountingAngles, ARCSEC_PER_RAD};
use rins_explorer::engine::scheme::Scheme;
use rins_explorer::engine::simulation::{simulate, SimulationInput};
use std::f64::consts::TAU;

/// The numerical `int eps^n dt` over the first period of a scheme.
fn numerical_first_period(input: &SimulationInput) -> Vector3<f64> {
    let mut one = input.clone();
    one.duration_s = input.scheme.period_s();
    simulate(&one, 2)
        .periods
        .get(0)
        .expect("a run of one period holds one period")
}

fn arb_mounting() -> impl Strategy<Value = MountingAngles> {
    prop::array::uniform6(-3600.0..3600.0f64)
        .prop_map(|a| MountingAngles::from_arcsec(a[0], a[1], a[2], a[3], a[4], a[5]))
}

fn arb_imu() -> impl Strategy<Value = ImuMounting> {
    (-180.0..180.0f64, 0.0..90.0f64, -180.0..180.0f64).prop_map(|(h, t, p)| ImuMounting {
        heading_rad: h.to_radians(),
        tilt_rad: t.to_radians(),
        tilt_azimuth_rad: p.to_radians(),
    })
}

fn arb_rate_rad_s() -> impl Strategy<Value = f64> {
    (0.5..200.0f64, any::<bool>())
        .prop_map(|(r, neg)| if neg { -r.to_radians() } else { r.to_radians() })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn numerical_period_integral_equals_eq17(
        eta in arb_mounting(), imu in arb_imu(), rate in arb_rate_rad_s(), lat in -89.0..89.0f64
    ) {
        let input = gyro_input(eta, imu, lat, Scheme::continuous(rate).unwrap(), 1.0);
        let numerical = numerical_first_period(&input);
        let closed = input.closed_form_period_integral().unwrap();
        prop_assert!(close_rel(&numerical, &closed, 1e-9), "{numerical} vs {closed}");
    }

    #[test]
    fn eq18_as_corrected_equals_m_dc_mt(eta in arb_mounting(), imu in arb_imu()) {
        let m = imu.initial_attitude_m();
        let want = DeltaPrimeCombinations::from_delta_prime(&delta_prime(&m, &eta.matrix()));
        let got = DeltaPrimeCombinations::from_angles_eq18(&eta, &m);
        let scale = eta.to_array().iter().fold(0.0f64, |a, v| a.max(v.abs()));
        prop_assert!((got.d12_minus_d21 - want.d12_minus_d21).abs() <= 1e-12 * scale);
        prop_assert!((got.d11_plus_d22 - want.d11_plus_d22).abs() <= 1e-12 * scale);
        prop_assert!((got.d33 - want.d33).abs() <= 1e-12 * scale);
    }

    #[test]
    fn eq20_aligned_axes_leave_only_east(
        eta in arb_mounting(), heading in -180.0..180.0f64, rate in arb_rate_rad_s(), lat in -89.0..89.0f64
    ) {
        let imu = ImuMounting { heading_rad: heading.to_radians(), ..Default::default() };
        let input = gyro_input(eta, imu, lat, Scheme::continuous(rate).unwrap(), 1.0);
        let numerical = numerical_first_period(&input);
        let w_ie_n = EarthModel::Sphere.at_latitude(lat.to_radians()).w_ie_n();
        let eq20 = aligned_axis_period_integral_eq20(&eta, rate, &w_ie_n);
        // Relative to the size of the Earth-rate terms, not to eq. (20) itself: near a pole
        // eq. (20) is nearly zero and rounding in the integral is all that is left.
        let scale = eta.to_array().iter().fold(0.0f64, |m, v| m.max(v.abs())) * w_ie_n.norm() * TAU / rate.abs();
        prop_assert!((numerical - eq20).norm() <= 1e-9 * scale, "{numerical} vs {eq20}");
    }

    #[test]
    fn eq24_orthogonal_mounting_leaves_only_east(
        a in prop::array::uniform3(-3600.0..3600.0f64), imu in arb_imu(), rate in arb_rate_rad_s(),
        lat in -89.0..89.0f64
    ) {
        let r = 1.0 / ARCSEC_PER_RAD;
        let eta = MountingAngles::orthogonal(a[0] * r, a[1] * r, a[2] * r);
        let input = gyro_input(eta, imu, lat, Scheme::continuous(rate).unwrap(), 1.0);
        let numerical = numerical_first_period(&input);
        let w_ie_n = EarthModel::Sphere.at_latitude(lat.to_radians()).w_ie_n();
        let eq24 = orthogonal_mounting_period_integral_eq24(&eta, &imu.initial_attitude_m(), rate, &w_ie_n);
        let scale = eta.to_array().iter().fold(0.0f64, |m, v| m.max(v.abs())) * w_ie_n.norm() * TAU / rate.abs();
        prop_assert!((numerical - eq24).norm() <= 1e-9 * scale, "{numerical} vs {eq24}");
    }

    #[test]
    fn reversing_cancels_the_rate_term_and_keeps_the_earth_rate_terms(
        eta in arb_mounting(), imu in arb_imu(), rate in arb_rate_rad_s(), lat in -89.0..89.0f64
    ) {
        let input = gyro_input(eta, imu, lat, Scheme::reversing(rate).unwrap(), 1.0);
        let numerical = numerical_first_period(&input);
        let w_ie_n = EarthModel::Sphere.at_latitude(lat.to_radians()).w_ie_n();
        let d = delta_prime(&imu.initial_attitude_m(), &eta.matrix());
        let c = DeltaPrimeCombinations::from_delta_prime(&d);
        let turn_s = TAU / rate.abs();
        // Two turns' worth of the Earth-rate terms of eq. (17), no 2 pi sign(w) D'33.
        let want = Vector3::new(
            c.d12_minus_d21 * w_ie_n.y * turn_s,
            c.d11_plus_d22 * w_ie_n.y * turn_s,
            2.0 * c.d33 * w_ie_n.z * turn_s,
        );
        let forward = closed_form_period_integral(&d, rate.abs(), &w_ie_n);
        let backward = closed_form_period_integral(&d, -rate.abs(), &w_ie_n);
        // The 2 pi sign(w) D'33 terms cancel: what is left is rounding of 2 pi |D'33|.
        let d_max = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        prop_assert!((forward + backward - want).norm() <= 1e-12 * TAU * d_max, "{} vs {want}", forward + backward);
        let scale = eta.to_array().iter().fold(0.0f64, |m, v| m.max(v.abs())) * w_ie_n.norm() * turn_s;
        prop_assert!((numerical - want).norm() <= 1e-9 * scale, "{numerical} vs {want}");
    }
}

/// A mounting and tilt with `D'33 = 1e-6 rad`: tilt 45 deg about body x, `eta_zx = 2e-6 rad`.
fn d33_of_one_microradian() -> (MountingAngles, ImuMounting) {
    let eta = MountingAngles {
        zx: 2e-6,
        ..Default::default()
    };
    let imu = ImuMounting {
        tilt_rad: 45f64.to_radians(),
        ..Default::default()
    };
    let d = delta_prime(&imu.initial_attitude_m(), &eta.matrix());
    assert_relative_eq!(d[(2, 2)], 1e-6, max_relative = 1e-12);
    (eta, imu)
}

#[test]
fn sec_3_1_one_direction_for_24_h_accumulates_about_half_a_degree_about_up() {
    let (eta, imu) = d33_of_one_microradian();
    let input = gyro_input(
        eta,
        imu,
        30.0,
        Scheme::continuous(6f64.to_radians()).unwrap(),
        86_400.0,
    );
    let out = simulate(&input, 100);
    assert_eq!(out.periods.len(), 1440);
    let total: Vector3<f64> = out.periods.iter().sum();
    // 1440 turns x 2 pi x 1e-6 rad = 0.518 deg, plus the tiny w_ieU term.
    assert_relative_eq!(total.z.to_degrees(), 0.518, max_relative = 0.005);
    assert_relative_eq!(
        out.final_sample.state.eps_integral_n.z,
        total.z,
        max_relative = 1e-9
    );
    // Forward/reverse removes it.
    let rev = gyro_input(
        eta,
        imu,
        30.0,
        Scheme::reversing(6f64.to_radians()).unwrap(),
        86_400.0,
    );
    let rev_total: Vector3<f64> = simulate(&rev, 100).periods.iter().sum();
    assert!(
        rev_total.z.abs().to_degrees() < 1e-3,
        "{}",
        rev_total.z.to_degrees()
    );
}

#[test]
fn eq22_a_one_degree_tilt_with_two_arcsec_errors_leaves_about_2_5e_6_deg_h() {
    let bound_deg_h = tilted_axis_residual_drift_eq22(1f64.to_radians(), 2.0 / ARCSEC_PER_RAD)
        .to_degrees()
        * 3600.0;
    assert_relative_eq!(bound_deg_h, 2.5e-6, max_relative = 0.03);

    // The real residual beside eq. (20) under reversal is of that order.
    let eta = MountingAngles::from_arcsec(2.0, 2.0, 2.0, 2.0, 2.0, 2.0);
    let imu = ImuMounting {
        tilt_rad: 1f64.to_radians(),
        ..Default::default()
    };
    let rate = 6f64.to_radians();
    let input = gyro_input(eta, imu, 30.0, Scheme::reversing(rate).unwrap(), 1.0);
    let numerical = numerical_first_period(&input);
    let w_ie_n = EarthModel::Sphere.at_latitude(30f64.to_radians()).w_ie_n();
    let eq20_two_turns = aligned_axis_period_integral_eq20(&eta, rate, &w_ie_n) * 2.0;
    let residual_deg_h =
        (numerical - eq20_two_turns).norm() / input.scheme.period_s() * 3600.0 * 180.0
            / std::f64::consts::PI;
    assert!(
        residual_deg_h > 0.1 * bound_deg_h && residual_deg_h < 3.0 * bound_deg_h,
        "residual {residual_deg_h:e} deg/h against eq. (22)'s {bound_deg_h:e}"
    );
}

#[test]
fn eq17_sign_of_rate_flips_only_the_rate_term() {
    let eta = MountingAngles::from_arcsec(5.0, -3.0, 8.0, 1.0, -6.0, 4.0);
    let m = ImuMounting {
        heading_rad: 0.3,
        tilt_rad: 0.2,
        tilt_azimuth_rad: 0.9,
    }
    .initial_attitude_m();
    let w_ie_n = EarthModel::Sphere.at_latitude(0.6).w_ie_n();
    let d = delta_prime(&m, &eta.matrix());
    let plus = closed_form_period_integral(&d, 0.1, &w_ie_n);
    let minus = closed_form_period_integral(&d, -0.1, &w_ie_n);
    assert_relative_eq!(plus.x, minus.x);
    assert_relative_eq!(plus.y, minus.y);
    assert_relative_eq!(
        plus.z - minus.z,
        4.0 * std::f64::consts::PI * d[(2, 2)],
        max_relative = 1e-12
    );
}
