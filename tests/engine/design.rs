//! The design views on the physics: the budget's analytic sigma against a Monte Carlo of the
//! full engine, the sensitivity matrix against the paper's conclusions, linearity, and a
//! comparison whose ranking the physics explains.

use nalgebra::Vector3;
use rins_explorer::design::budget::budget;
use rins_explorer::design::compare::compare;
use rins_explorer::design::monte_carlo::monte_carlo;
use rins_explorer::design::sensitivity::{one_term_scenario, sensitivity_matrix, UnitSizes};
use rins_explorer::design::SchemeChoice;
use rins_explorer::engine::simulation::simulate;
use rins_explorer::engine::units::{arcsec_to_rad, deg_h_to_rad_s, ppm_to_ratio, ug_to_mps2};
use rins_explorer::scenario::{ErrorTerm, Scenario, SchemePreset};

fn scenario(text: &str) -> Scenario {
    Scenario::from_toml_str(text, "test").unwrap()
}

const BUDGET_FILE: &str = r#"
latitude_deg = 40.0
[gyro_bias_deg_h]
x = 0.003
y = -0.002
[gyro_bias_deg_h_sigma]
x = 0.005
y = 0.005
z = 0.002
[gyro_scale_factor_ppm_sigma]
z = 2.0
[gyro_mounting_arcsec_sigma]
xz = 3.0
yz = 2.0
[accel_bias_ug_sigma]
x = 30.0
y = 30.0
[imu]
tilt_deg = 5.0
[scheme]
preset = "four-position"
rate_deg_s = 10.0
dwell_s = 60.0
[run]
duration_h = 12.0
"#;

/// The analytic sigma against N = 2000 Monte Carlo draws through the full engine. The sample
/// standard deviation of N normal draws has a relative standard error of 1/sqrt(2 (N - 1)),
/// 1.6 % at N = 2000: a 10 % bound is six standard errors, which a correct budget misses with
/// probability below 1e-8, while a budget off by a missing term or a wrong sigma scale fails
/// it. The mean is the nominal run within 4 standard errors of a sample mean, sigma/sqrt(N).
#[test]
fn analytic_sigma_matches_the_monte_carlo() {
    let s = scenario(BUDGET_FILE);
    let b = budget(&s).unwrap();
    let mc = monte_carlo(&s, 2000, 20261214).unwrap();
    let last = b.final_sample();
    let n = mc.finals.len() as f64;
    let check = |name: &str, analytic_mean: f64, analytic_sigma: f64, values: Vec<f64>| {
        let mean = values.iter().sum::<f64>() / n;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
        let sigma = var.sqrt();
        assert!(
            (sigma / analytic_sigma - 1.0).abs() < 0.10,
            "{name}: sample sigma {sigma} vs analytic {analytic_sigma}"
        );
        assert!(
            (mean - analytic_mean).abs() < 4.0 * analytic_sigma / n.sqrt(),
            "{name}: sample mean {mean} vs nominal {analytic_mean} (sigma {analytic_sigma})"
        );
    };
    check(
        "dlat",
        last.mean.dlat_rad,
        last.sigma.dlat_rad,
        mc.finals.iter().map(|x| x.dlat_rad).collect(),
    );
    check(
        "dlon",
        last.mean.dlon_rad,
        last.sigma.dlon_rad,
        mc.finals.iter().map(|x| x.dlon_rad).collect(),
    );
    check(
        "phi_U",
        last.mean.phi_n.z,
        last.sigma.phi_n.z,
        mc.finals.iter().map(|x| x.phi_n.z).collect(),
    );
    // The rms position error: the mean square of the draws against the budget's E[r^2].
    let ms = mc.position_errors_m.iter().map(|r| r * r).sum::<f64>() / n;
    assert!(
        (ms.sqrt() / last.position_error_m_rms - 1.0).abs() < 0.10,
        "rms {} vs {}",
        ms.sqrt(),
        last.position_error_m_rms
    );
    // Each draw's position is its own (N, E) norm: the pdf integrates to one.
    let r_max = 6.0 * last.position_error_m_rms;
    let steps = 2000;
    let area: f64 = (0..steps)
        .map(|i| {
            let r = (i as f64 + 0.5) * r_max / steps as f64;
            b.position_error_pdf(r).unwrap() * r_max / steps as f64
        })
        .sum();
    assert!((area - 1.0).abs() < 1e-3, "pdf area {area}");
    let shares: f64 = b.terms.iter().map(|t| t.position_variance_share).sum();
    assert!((shares - 1.0).abs() < 1e-12);
}

/// Linearity: the sum of the one-term responses (each term at its value) is the all-terms run.
#[test]
fn the_sum_of_the_per_term_responses_is_the_all_terms_run() {
    let mut s = scenario(BUDGET_FILE);
    for (i, t) in ErrorTerm::all().into_iter().enumerate() {
        *s.value_mut(t) =
            t.table.unit_size() * (0.5 + 0.1 * i as f64) * if i % 2 == 0 { 1.0 } else { -1.0 };
    }
    let all = simulate(&s.to_input().unwrap(), 2)
        .final_sample
        .state
        .to_vector();
    let mut sum = nalgebra::SVector::<f64, 10>::zeros();
    for t in ErrorTerm::all() {
        let one = one_term_scenario(&s, t, s.value(t));
        sum += simulate(&one.to_input().unwrap(), 2)
            .final_sample
            .state
            .to_vector();
    }
    assert!((sum - all).norm() <= 1e-12 * all.norm(), "{sum} vs {all}");
}

/// The sensitivity cells: each equals a direct run of the engine with that one term (set here
/// in SI by hand) to 1e-12; reversing removes the `dK_z` rate term that one-way rotation keeps
/// (conclusion 4); under dual-axis-16 an orthogonal mounting error leaves almost nothing, the
/// skew part of the same size does not (eq. 26).
#[test]
fn sensitivity_cells_reproduce_the_paper() {
    let s = scenario("latitude_deg = 30.0\n[run]\nduration_h = 24.0\n");
    let schemes = [
        SchemeChoice::Preset(SchemePreset::Continuous),
        SchemeChoice::Preset(SchemePreset::Reversing),
        SchemeChoice::Preset(SchemePreset::DualAxis16),
    ];
    let sizes = UnitSizes::default();
    let m = sensitivity_matrix(&s, &schemes, &sizes).unwrap();
    let cell = |name: &str, j: usize| {
        let i = m.terms.iter().position(|t| t.name() == name).unwrap();
        m.rows[i][j]
    };
    // Direct runs, each term set by hand in SI.
    for (name, set) in [
        (
            "gyro_bias_deg_h.y",
            Box::new(
                |i: &mut rins_explorer::engine::simulation::SimulationInput| {
                    i.gyro.bias_rad_s.y = deg_h_to_rad_s(0.01)
                },
            ) as Box<dyn Fn(&mut _)>,
        ),
        (
            "gyro_scale_factor_ppm.z",
            Box::new(
                |i: &mut rins_explorer::engine::simulation::SimulationInput| {
                    i.gyro.scale_factor.z = ppm_to_ratio(10.0)
                },
            ),
        ),
        (
            "gyro_scale_asymmetry_ppm.x",
            Box::new(
                |i: &mut rins_explorer::engine::simulation::SimulationInput| {
                    i.gyro.scale_asymmetry.x = ppm_to_ratio(10.0)
                },
            ),
        ),
        (
            "gyro_mounting_arcsec.zx",
            Box::new(
                |i: &mut rins_explorer::engine::simulation::SimulationInput| {
                    i.gyro.mounting.zx = arcsec_to_rad(1.0)
                },
            ),
        ),
        (
            "accel_bias_ug.x",
            Box::new(
                |i: &mut rins_explorer::engine::simulation::SimulationInput| {
                    i.accel.bias_mps2.x = ug_to_mps2(10.0)
                },
            ),
        ),
        (
            "accel_scale_factor_ppm.z",
            Box::new(
                |i: &mut rins_explorer::engine::simulation::SimulationInput| {
                    i.accel.scale_factor.z = ppm_to_ratio(10.0)
                },
            ),
        ),
    ] {
        for (j, choice) in schemes.iter().enumerate() {
            let mut input = choice.apply(&s).to_input().unwrap();
            set(&mut input);
            let direct = simulate(&input, rins_explorer::design::DESIGN_SAMPLES)
                .final_sample
                .position_error_m;
            let c = cell(name, j).position_error_m;
            assert!(
                (c - direct).abs() <= 1e-12 * direct.abs(),
                "{name} / {}: {c} vs {direct}",
                choice.name()
            );
        }
    }
    // Conclusion (4): reversing removes the rate term 2 pi dK_z per turn.
    let one_way = cell("gyro_scale_factor_ppm.z", 0);
    let reversing = cell("gyro_scale_factor_ppm.z", 1);
    assert!(
        reversing.position_error_m < 1e-3 * one_way.position_error_m,
        "{reversing:?} vs {one_way:?}"
    );
    let drift_u = one_way.residual_drift_deg_h.unwrap().z;
    assert!((drift_u - 0.216).abs() < 0.001, "{drift_u}");
    assert!(reversing.residual_drift_deg_h.unwrap().z.abs() < 1e-3 * drift_u);
    // Eq. (26) under dual-axis-16, the IMU tilted so that no rotation axis is a sensing axis:
    // an orthogonal pair (eta_xy = eta_zy: a rigid turn of the triad) leaves no drift over the
    // cycles, the skew pair of the same size (eta_xy = -eta_zy: axes not orthogonal) does. (With
    // the axes aligned the skew terms vanish too: the Earth-rate part of a turn about body axis
    // u is a quadratic form u^T S u, zero on the axes of a zero-diagonal S, and even in u, so no
    // flip changes its sign.)
    let dual = SchemeChoice::Preset(SchemePreset::DualAxis16);
    let residual = |eta: [f64; 6]| {
        let mut t = dual.apply(&s);
        let [xy, xz, yx, yz, zx, zy] = eta;
        t.gyro_mounting_arcsec = rins_explorer::scenario::MountingArcsec {
            xy,
            xz,
            yx,
            yz,
            zx,
            zy,
        };
        t.imu.tilt_deg = 20.0;
        t.imu.tilt_azimuth_deg = 30.0;
        t.imu.heading_deg = 10.0;
        let out = simulate(&t.to_input().unwrap(), 2);
        out.periods.iter().sum::<Vector3<f64>>().norm()
    };
    for (ortho, skew) in [
        (
            [1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0, 0.0, 0.0, -1.0],
        ),
        (
            [0.0, 0.0, 1.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, -1.0, 0.0, 1.0, 0.0],
        ),
    ] {
        let (o, k) = (residual(ortho), residual(skew));
        // 24 h of a 1" skew error: a residual of order 1" x w_ie x 24 h = 1e-5 rad.
        assert!(k > 1e-7, "skew {k}");
        assert!(o < 1e-9 * k, "orthogonal {o} vs skew {k}");
    }
}

/// A fixed IMU: horizontal gyro biases of 0.01 deg/h and a 10 ppm scale-factor error on body z.
/// - reversing ranks first: it modulates the horizontal bias away and, turning as far back as
///   forward, cancels the `2 pi dK_z` of each turn (conclusion 4);
/// - static is next: nothing is modulated, so the horizontal bias gives the secular longitude
///   error `eps_N cos L` (about 1 nmi/h per deg/h), but dK_z sees no rate;
/// - continuous is last: the bias is modulated away, but each one-way turn adds
///   `2 pi dK_z`, an azimuth drift of 0.216 deg/h, twenty times the bias, whose
///   `eps_U sin L` longitude error dominates.
#[test]
fn the_compare_ranking_follows_the_physics() {
    let s = scenario(
        "latitude_deg = 30.0\n[gyro_bias_deg_h]\nx = 0.01\ny = 0.01\n[gyro_scale_factor_ppm]\nz = 10.0\n[run]\nduration_h = 24.0\n",
    );
    let choices = [
        SchemeChoice::Preset(SchemePreset::Continuous),
        SchemeChoice::Preset(SchemePreset::Static),
        SchemeChoice::Preset(SchemePreset::Reversing),
    ];
    let runs = compare(&s, &choices).unwrap();
    let order: Vec<&str> = runs.iter().map(|r| r.choice.name()).collect();
    assert_eq!(order, ["reversing", "static", "continuous"]);
    for w in runs.windows(2) {
        assert!(
            w[0].output.final_sample.position_error_m < w[1].output.final_sample.position_error_m
        );
    }
    assert!(runs
        .iter()
        .all(|r| r.max_position_error_m >= r.output.final_sample.position_error_m));
}
