//! The random errors in the budget: noise terms beside the constant ones, their covariances
//! adding, their shares counted in the same sum.

use rins_explorer::design::budget::budget;
use rins_explorer::scenario::{Axis, NoiseTable, Scenario};

fn scenario(text: &str) -> Scenario {
    Scenario::from_toml_str(text, "noise").unwrap()
}

const BASE: &str = "latitude_deg = 35.0\n[scheme]\npreset = \"dual-axis-16\"\nrate_deg_s = 9.0\ndwell_s = 30.0\n[run]\nduration_h = 24.0\n";

#[test]
fn noise_and_constant_terms_add_in_variance_and_their_shares_sum_to_one() {
    let constant = format!("{BASE}[gyro_bias_deg_h_sigma]\nx = 0.01\nz = 0.01\n");
    let noise = format!(
        "{BASE}[gyro_arw_deg_rt_h]\ny = 0.003\n[accel_bias_instability_ug]\nx = 30.0\n\
         [accel_bias_correlation_s]\nx = 900.0\n"
    );
    let both = format!(
        "{constant}[gyro_arw_deg_rt_h]\ny = 0.003\n[accel_bias_instability_ug]\nx = 30.0\n\
         [accel_bias_correlation_s]\nx = 900.0\n"
    );
    let c = budget(&scenario(&constant)).unwrap();
    let n = budget(&scenario(&noise)).unwrap();
    let b = budget(&scenario(&both)).unwrap();
    assert!(c.noise.is_empty() && n.terms.is_empty());
    assert_eq!((b.terms.len(), b.noise.len()), (2, 2));
    let rms = |x: &rins_explorer::design::budget::Budget| x.final_sample().position_error_m_rms;
    let want = (rms(&c).powi(2) + rms(&n).powi(2)).sqrt();
    assert!(
        (rms(&b) - want).abs() < 1e-9 * want,
        "{} vs {want}",
        rms(&b)
    );
    let shares: f64 = b
        .terms
        .iter()
        .map(|t| t.position_variance_share)
        .sum::<f64>()
        + b.noise
            .iter()
            .map(|t| t.position_variance_share)
            .sum::<f64>();
    assert!((shares - 1.0).abs() < 1e-12, "{shares}");
    // Each state's final sigma is the root sum of squares too.
    let sig = |x: &rins_explorer::design::budget::Budget| x.final_sample().sigma.phi_n;
    for k in 0..3 {
        let want = (sig(&c)[k].powi(2) + sig(&n)[k].powi(2)).sqrt();
        assert!((sig(&b)[k] - want).abs() <= 1e-9 * want, "phi[{k}]");
    }
    // The noise term names are the contract's `<table>.<key>`.
    let names: Vec<String> = b.noise.iter().map(|t| t.name()).collect();
    assert!(
        names.contains(&"gyro_arw_deg_rt_h.y".to_owned()),
        "{names:?}"
    );
    assert!(
        names.contains(&"accel_bias_instability_ug.x".to_owned()),
        "{names:?}"
    );
}

#[test]
fn isotropic_angle_random_walk_gives_the_same_budget_under_every_scheme() {
    let mut s = scenario(BASE);
    for axis in Axis::ALL {
        *s.noise_value_mut(NoiseTable::GyroArw, axis) = 0.002;
    }
    let sigma_under = |preset: &str| {
        let mut t = s.clone();
        t.scheme = scenario(&format!(
            "[scheme]\npreset = \"{preset}\"\nrate_deg_s = 9.0\ndwell_s = 30.0\n"
        ))
        .scheme;
        budget(&t).unwrap().final_sample().position_error_m_rms
    };
    let stat = sigma_under("static");
    for preset in ["continuous", "dual-axis-16", "four-position"] {
        let v = sigma_under(preset);
        assert!(
            (v - stat).abs() < 1e-7 * stat,
            "{preset}: {v} vs static {stat}"
        );
    }
}
