//! Units: the one home of every conversion factor the project uses.
//!
//! The engine computes in SI (rad, s, m, m/s^2); files, controls and reports speak the units of
//! the trade (arcsec, deg/h, ppm, micro-g, hours, nautical miles). Each factor below is
//! "how many of the trade unit in one SI unit" or the reverse, as its name says.

use std::f64::consts::PI;

/// Arcseconds in one radian.
pub const ARCSEC_PER_RAD: f64 = 180.0 * 3600.0 / PI;
/// Seconds in one hour.
pub const S_PER_H: f64 = 3600.0;
/// Metres in one international nautical mile.
pub const M_PER_NMI: f64 = 1852.0;
/// Degrees per hour in one radian per second (a gyro drift of 1 rad/s is this many deg/h).
pub const DEG_H_PER_RAD_S: f64 = 180.0 / PI * S_PER_H;
/// One part per million, as a plain ratio.
pub const PER_PPM: f64 = 1e-6;
/// One micro-g in m/s^2 (1 ug = 1e-6 of standard gravity, 9.80665e-6 m/s^2).
pub const MPS2_PER_UG: f64 = 9.806_65e-6;

/// Degrees per root hour in one radian per root second: an angle random walk of
/// 1 rad/sqrt(s) is this many deg/sqrt(h) (`sqrt(1 h) = 60 sqrt(s)`, so
/// `1 deg/sqrt(h) = (pi/180)/60 rad/sqrt(s)`).
pub const DEG_RT_H_PER_RAD_RT_S: f64 = 180.0 / PI * 60.0;

/// Arcseconds to radians.
pub fn arcsec_to_rad(arcsec: f64) -> f64 {
    arcsec / ARCSEC_PER_RAD
}

/// Radians to arcseconds.
pub fn rad_to_arcsec(rad: f64) -> f64 {
    rad * ARCSEC_PER_RAD
}

/// A drift in deg/h to rad/s.
pub fn deg_h_to_rad_s(deg_h: f64) -> f64 {
    deg_h / DEG_H_PER_RAD_S
}

/// A drift in rad/s to deg/h.
pub fn rad_s_to_deg_h(rad_s: f64) -> f64 {
    rad_s * DEG_H_PER_RAD_S
}

/// Parts per million to a plain ratio.
pub fn ppm_to_ratio(ppm: f64) -> f64 {
    ppm * PER_PPM
}

/// Micro-g to m/s^2.
pub fn ug_to_mps2(ug: f64) -> f64 {
    ug * MPS2_PER_UG
}

/// An angle random walk in deg/sqrt(h) to rad/sqrt(s) (the root of the rate noise's PSD).
pub fn deg_rt_h_to_rad_rt_s(deg_rt_h: f64) -> f64 {
    deg_rt_h / DEG_RT_H_PER_RAD_RT_S
}

/// An angle random walk in rad/sqrt(s) to deg/sqrt(h).
pub fn rad_rt_s_to_deg_rt_h(rad_rt_s: f64) -> f64 {
    rad_rt_s * DEG_RT_H_PER_RAD_RT_S
}

/// A velocity random walk in ug/sqrt(Hz) to m/s^2/sqrt(Hz), i.e. m/s^1.5 (the root of the
/// force noise's PSD; the same factor as [`ug_to_mps2`]).
pub fn ug_rt_hz_to_mps2_rt_hz(ug_rt_hz: f64) -> f64 {
    ug_rt_hz * MPS2_PER_UG
}

/// A velocity random walk in m/s^2/sqrt(Hz) to ug/sqrt(Hz).
pub fn mps2_rt_hz_to_ug_rt_hz(mps2_rt_hz: f64) -> f64 {
    mps2_rt_hz / MPS2_PER_UG
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_deg_h_is_4_85e_minus_6_rad_s() {
        // 1 deg/h = (pi / 180) / 3600 rad/s = 4.8481368e-6 rad/s.
        assert!((deg_h_to_rad_s(1.0) - 4.848_136_811_095_36e-6).abs() < 1e-18);
        assert!((rad_s_to_deg_h(deg_h_to_rad_s(0.01)) - 0.01).abs() < 1e-15);
        // One arcsecond is 4.8481368e-6 rad as well: 1 deg/h turns 1" in one second.
        assert!((arcsec_to_rad(1.0) - deg_h_to_rad_s(1.0)).abs() < 1e-20);
        assert!((ug_to_mps2(1.0e6) - crate::engine::earth::STANDARD_GRAVITY_MPS2).abs() < 1e-12);
    }

    #[test]
    fn one_deg_rt_h_is_2_9_e_minus_4_rad_rt_s() {
        // (pi / 180) / 60 = 2.908882086657216e-4 rad/sqrt(s): an angle variance of
        // (1 deg)^2 after one hour.
        assert!((deg_rt_h_to_rad_rt_s(1.0) - 2.908_882_086_657_216e-4).abs() < 1e-18);
        let one_hour_sigma_rad = deg_rt_h_to_rad_rt_s(1.0) * S_PER_H.sqrt();
        assert!((one_hour_sigma_rad - 1f64.to_radians()).abs() < 1e-16);
        assert!((rad_rt_s_to_deg_rt_h(deg_rt_h_to_rad_rt_s(0.003)) - 0.003).abs() < 1e-17);
        assert!((ug_rt_hz_to_mps2_rt_hz(50.0) - 4.903_325e-4).abs() < 1e-18);
        assert!((mps2_rt_hz_to_ug_rt_hz(ug_rt_hz_to_mps2_rt_hz(7.0)) - 7.0).abs() < 1e-13);
    }
}
