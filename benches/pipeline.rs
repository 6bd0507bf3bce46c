//! The pipeline the app runs on every slider move: a 72 h run with the per-period
//! accumulations and a navigation error series of 2000 samples. Target: at most 10 ms a run.
// A failed unwrap is the test's report, in helpers as in `#[test]` functions.
#![allow(clippy::unwrap_used)]
// criterion's macros write `pub fn`s without docs.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use rins_explorer::engine::attitude::ImuMounting;
use rins_explorer::engine::earth::EarthModel;
use rins_explorer::engine::mounting::MountingAngles;
use rins_explorer::engine::scheme::{GimbalAxis, Scheme, Step};
use rins_explorer::engine::sensor_errors::{AccelErrors, GyroErrors};
use rins_explorer::engine::simulation::{
    simulate, simulate_with, PropagationOptions, SimulationInput,
};

/// Every constant sensor error on (bias, scale factor, asymmetry with its kinks, of both
/// triads), beside the mounting errors `input` has: the benches of "all sources".
fn with_every_error(input: &mut SimulationInput) {
    input.gyro.bias_rad_s = Vector3::new(3e-8, -2e-8, 5e-8);
    input.gyro.scale_factor = Vector3::new(2e-5, -1e-5, 3e-5);
    input.gyro.scale_asymmetry = Vector3::new(1e-5, 2e-5, -1.5e-5);
    input.accel.bias_mps2 = Vector3::new(5e-4, -3e-4, 2e-4);
    input.accel.scale_factor = Vector3::new(1e-4, -2e-4, 5e-5);
}

fn input(scheme: Scheme) -> SimulationInput {
    SimulationInput {
        gyro: GyroErrors::mounting_only(MountingAngles::from_arcsec(
            10.0, -20.0, 15.0, 30.0, -12.0, 18.0,
        )),
        accel: AccelErrors::mounting_only(MountingAngles::from_arcsec(
            5.0, 3.0, -4.0, 6.0, 2.0, -1.0,
        )),
        imu: ImuMounting {
            heading_rad: 0.3,
            tilt_rad: 2f64.to_radians(),
            tilt_azimuth_rad: 0.5,
        },
        latitude_rad: 40f64.to_radians(),
        earth_model: EarthModel::Wgs84,
        scheme,
        vehicle: Default::default(),
        duration_s: 72.0 * 3600.0,
        initial_state: Default::default(),
    }
}

fn pipeline(c: &mut Criterion) {
    let cases = [
        ("continuous_6deg_s", Scheme::continuous(6f64.to_radians())),
        (
            "four_position",
            Scheme::four_position(10f64.to_radians(), 300.0),
        ),
        (
            "dual_axis_16",
            Scheme::dual_axis_16(9f64.to_radians(), 60.0),
        ),
        (
            "not_returning_100deg",
            Scheme::new(vec![Step::Rotate {
                axis: GimbalAxis::Outer,
                angle_rad: 100.5f64.to_radians(),
                speed_rad_s: 6f64.to_radians(),
                accel_rad_s2: None,
            }]),
        ),
    ];
    let mut group = c.benchmark_group("run_72h");
    for (name, scheme) in cases {
        let Ok(scheme) = scheme else { continue };
        let input = input(scheme);
        group.bench_function(name, |b| b.iter(|| simulate(black_box(&input), 2000)));
    }
    // The general path, piece by piece, that schemes which never return to their start take.
    if let Ok(scheme) = Scheme::continuous(6f64.to_radians()) {
        let input = input(scheme);
        let general = PropagationOptions {
            use_periodicity: false,
            ..Default::default()
        };
        group.bench_function("continuous_6deg_s_general_path", |b| {
            b.iter(|| simulate_with(black_box(&input), 2000, general))
        });
    }
    // Every sensor error on (bias, scale factor, asymmetry with its kinks, mounting).
    for (name, scheme) in [
        (
            "all_sources_dual_axis_16",
            Scheme::dual_axis_16(9f64.to_radians(), 60.0),
        ),
        (
            "all_sources_continuous_6deg_s",
            Scheme::continuous(6f64.to_radians()),
        ),
    ] {
        let Ok(scheme) = scheme else { continue };
        let mut input = input(scheme);
        with_every_error(&mut input);
        group.bench_function(name, |b| b.iter(|| simulate(black_box(&input), 2000)));
    }
    group.finish();
    ship_at_sea(c);
    slow_corner(c);
    exact_strapdown(c);
}

/// Issue 17's exact strapdown: 72 h of dual-axis-16 at rest at 100 Hz (26 million updates),
/// gyro bias, mounting and an accelerometer bias as in `docs/performance.md`'s run, 2000
/// samples: at most 2 s natively.
fn exact_strapdown(c: &mut Criterion) {
    use rins_explorer::engine::strapdown::{simulate_exact, DEFAULT_UPDATE_RATE_HZ};
    let Ok(scheme) = Scheme::dual_axis_16(9f64.to_radians(), 30.0) else {
        return;
    };
    let mut input = input(scheme);
    input.gyro.bias_rad_s = Vector3::new(3e-8, -2e-8, 5e-8);
    input.accel.bias_mps2 = Vector3::new(5e-4, -3e-4, 2e-4);
    let mut group = c.benchmark_group("exact_strapdown_72h");
    group.sample_size(10);
    group.bench_function("dual_axis_16_at_rest_100hz", |b| {
        b.iter(|| simulate_exact(black_box(&input), DEFAULT_UPDATE_RATE_HZ, 2000))
    });
    group.finish();
}

/// Issue 19's slow corner: 720 h at 1000 deg/s of schemes that never return to their start,
/// every error term but the asymmetry on, 2000 samples: the closed form (target at most 1 s).
/// With the asymmetry the run takes the general path, piece by piece: 2 h of it.
fn slow_corner(c: &mut Criterion) {
    let rate = 1000f64.to_radians();
    let turn = |axis, deg: f64| Step::Rotate {
        axis,
        angle_rad: deg.to_radians(),
        speed_rad_s: rate,
        accel_rad_s2: None,
    };
    let cases = [
        (
            "single_axis_100.1234567_33.3333_deg",
            Scheme::new(vec![
                turn(GimbalAxis::Outer, 100.1234567),
                turn(GimbalAxis::Outer, 33.3333),
            ]),
        ),
        (
            "dual_axis_100.1234567_outer_-67.4_inner_33.3333_outer",
            Scheme::new(vec![
                turn(GimbalAxis::Outer, 100.1234567),
                turn(GimbalAxis::Inner, -47.7 * 2f64.sqrt()),
                turn(GimbalAxis::Outer, 33.3333),
            ]),
        ),
    ];
    let mut group = c.benchmark_group("slow_corner_720h_1000deg_s");
    group.sample_size(10);
    for (name, scheme) in cases {
        let Ok(scheme) = scheme else { continue };
        let mut input = input(scheme);
        input.duration_s = 720.0 * 3600.0;
        input.gyro.bias_rad_s = Vector3::new(3e-8, -2e-8, 5e-8);
        input.gyro.scale_factor = Vector3::new(2e-5, -1e-5, 3e-5);
        input.accel.bias_mps2 = Vector3::new(5e-4, -3e-4, 2e-4);
        input.accel.scale_factor = Vector3::new(1e-4, -2e-4, 5e-5);
        group.bench_function(name, |b| b.iter(|| simulate(black_box(&input), 2000)));
        // The asymmetry's |w| breaks the harmonics: the general path, 2 h of it.
        input.duration_s = 2.0 * 3600.0;
        input.gyro.scale_asymmetry = Vector3::new(1e-5, 2e-5, -1.5e-5);
        group.bench_function(format!("{name}_asymmetry_2h"), |b| {
            b.iter(|| simulate(black_box(&input), 2000))
        });
        input.gyro.scale_asymmetry = Vector3::zeros();
        group.bench_function(format!("{name}_general_path_2h"), |b| {
            b.iter(|| simulate_with(black_box(&input), 2000, walked()))
        });
    }
    group.finish();
}

/// The general path: every period walked piece by piece.
fn walked() -> PropagationOptions {
    PropagationOptions {
        use_periodicity: false,
        ..Default::default()
    }
}

/// Issue 17's target: a 72 h run of dual-axis-16 on a ship that rolls and pitches (10 s
/// periods) and changes course, every error term on, 2000 samples: at most 100 ms on one core.
/// Its sways repeat with the scheme's 1280 s, so between the course change's cycles the walk
/// jumps on the cycle's learnt map; the same ship pitching at 10.1234567 s repeats within no
/// cycle it may keep, and is walked piece by piece throughout (the general path).
fn ship_at_sea(c: &mut Criterion) {
    use rins_explorer::engine::vehicle::{CourseChange, Sway, VehicleMotion};
    let Ok(scheme) = Scheme::dual_axis_16(9f64.to_radians(), 60.0) else {
        return;
    };
    let mut input = input(scheme);
    with_every_error(&mut input);
    let sway = |deg: f64, period_s: f64| Sway {
        amplitude_rad: deg.to_radians(),
        period_s,
    };
    input.vehicle = VehicleMotion {
        heading_rad: 0.5,
        roll: sway(10.0, 10.0),
        pitch: sway(3.0, 10.0),
        yaw: Sway::default(),
        turns: vec![CourseChange {
            start_s: 24.0 * 3600.0,
            angle_rad: 90f64.to_radians(),
            speed_rad_s: 3f64.to_radians(),
        }],
        isolate_heading: false,
    };
    let mut group = c.benchmark_group("ship_at_sea_72h");
    group.sample_size(10);
    group.bench_function("all_sources_dual_axis_16", |b| {
        b.iter(|| simulate(black_box(&input), 2000))
    });
    let mut aperiodic = input.clone();
    aperiodic.vehicle.pitch.period_s = 10.123_456_7;
    input.gyro.scale_asymmetry = Vector3::zeros();
    group.bench_function("all_but_asymmetry_dual_axis_16", |b| {
        b.iter(|| simulate(black_box(&input), 2000))
    });
    group.bench_function("all_sources_never_repeating_sway", |b| {
        b.iter(|| simulate(black_box(&aperiodic), 2000))
    });
    aperiodic.gyro.scale_asymmetry = Vector3::zeros();
    group.bench_function("all_but_asymmetry_never_repeating_sway", |b| {
        b.iter(|| simulate(black_box(&aperiodic), 2000))
    });
    group.finish();
}

/// Issue 18: the covariance of all twelve random sources (ARW, VRW and Gauss-Markov biases of
/// both triads on three axes) over 72 h with a sample every 7.2 min, for the budget beside its
/// 27 constant terms (the whole process within 300 ms on one core). Dual-axis-16 returns to
/// its start every period, so the covariance jumps whole cycles; the same run walked piece by
/// piece shows what that saves, and a ship rolling at 10 s, whose motion repeats with the
/// scheme's 1280 s, jumps them too.
fn random_errors(c: &mut Criterion) {
    use rins_explorer::engine::covariance::{
        propagate_covariance, propagate_covariance_with, sample_times_s,
    };
    use rins_explorer::engine::random_errors::{NoiseSource, RandomErrors};
    use rins_explorer::engine::units::{
        deg_h_to_rad_s, deg_rt_h_to_rad_rt_s, ug_rt_hz_to_mps2_rt_hz,
    };
    use rins_explorer::engine::vehicle::{Sway, VehicleMotion};
    let errors = RandomErrors {
        gyro_arw_rad_rt_s: Vector3::repeat(deg_rt_h_to_rad_rt_s(0.002)),
        gyro_bias_instability_rad_s: Vector3::repeat(deg_h_to_rad_s(0.003)),
        accel_vrw_mps2_rt_hz: Vector3::repeat(ug_rt_hz_to_mps2_rt_hz(20.0)),
        accel_bias_instability_mps2: Vector3::repeat(2e-5),
        ..RandomErrors::default()
    };
    let sources = NoiseSource::all();
    let mut group = c.benchmark_group("random_errors_72h");
    group.sample_size(10);
    for (name, scheme) in [
        (
            "all_12_dual_axis_16",
            Scheme::dual_axis_16(9f64.to_radians(), 60.0),
        ),
        ("all_12_static", Ok(Scheme::stationary())),
        (
            "all_12_continuous_6deg_s",
            Scheme::continuous(6f64.to_radians()),
        ),
    ] {
        let Ok(scheme) = scheme else { continue };
        let input = input(scheme);
        let times = sample_times_s(input.duration_s, 600);
        group.bench_function(name, |b| {
            b.iter(|| propagate_covariance(black_box(&input), &errors, &sources, &times))
        });
    }
    let Ok(scheme) = Scheme::dual_axis_16(9f64.to_radians(), 60.0) else {
        return;
    };
    let mut input = input(scheme);
    let times = sample_times_s(input.duration_s, 600);
    let walked = PropagationOptions {
        use_periodicity: false,
        ..Default::default()
    };
    group.bench_function("all_12_dual_axis_16_walked", |b| {
        b.iter(|| propagate_covariance_with(black_box(&input), &errors, &sources, &times, &walked))
    });
    input.vehicle = VehicleMotion {
        roll: Sway {
            amplitude_rad: 10f64.to_radians(),
            period_s: 10.0,
        },
        ..VehicleMotion::default()
    };
    group.bench_function("all_12_dual_axis_16_rolling_ship", |b| {
        b.iter(|| propagate_covariance(black_box(&input), &errors, &sources, &times))
    });
    group.finish();
}

criterion_group!(benches, pipeline, random_errors);
criterion_main!(benches);
