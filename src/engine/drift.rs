//! What the sensor errors do to the mathematical platform: the drift `eps^n` and force error
//! `nabla^n` (eq. 3, 4, 14, 15 and the whole budget of [`super::sensor_errors`]), and the
//! closed forms of one period of continuous rotation (eq. 17, 18, 20, 24, 25).

use super::earth::EarthAtLatitude;
use super::mounting::MountingAngles;
use super::sensor_errors::{AccelErrors, GyroErrors};
use super::vehicle::ImuMotion;
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::TAU;

/// `Delta' = M dC M^T`, the mounting matrix seen in the frame of the rotation axes (eq. 15).
pub fn delta_prime(m: &Matrix3<f64>, dc_gyro: &Matrix3<f64>) -> Matrix3<f64> {
    m * dc_gyro * m.transpose()
}

/// `int_0^T eps^n dt` over one turn of continuous rotation about U at `rate_rad_s` (eq. 17),
/// `T = 2 pi / |w|`, rad:
/// `[(D'12 - D'21) w_ieN T/2, (D'11 + D'22) w_ieN T/2, D'33 (2 pi sign(w) + w_ieU T)]`.
pub fn closed_form_period_integral(
    delta_prime: &Matrix3<f64>,
    rate_rad_s: f64,
    w_ie_n: &Vector3<f64>,
) -> Vector3<f64> {
    let combos = DeltaPrimeCombinations::from_delta_prime(delta_prime);
    combos.period_integral(rate_rad_s, w_ie_n)
}

/// The three combinations of `Delta'` that survive one period in eq. (17).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeltaPrimeCombinations {
    /// `D'12 - D'21`, rad.
    pub d12_minus_d21: f64,
    /// `D'11 + D'22`, rad.
    pub d11_plus_d22: f64,
    /// `D'33`, rad.
    pub d33: f64,
}

impl DeltaPrimeCombinations {
    /// Reads the combinations off a `Delta'` matrix.
    pub fn from_delta_prime(d: &Matrix3<f64>) -> Self {
        Self {
            d12_minus_d21: d[(0, 1)] - d[(1, 0)],
            d11_plus_d22: d[(0, 0)] + d[(1, 1)],
            d33: d[(2, 2)],
        }
    }

    /// Eq. (18) as corrected in `docs/model.md` (first term of each line `eta_xz`, not `eta_zx`):
    /// the combinations straight from the six angles and the initial attitude `M`.
    pub fn from_angles_eq18(eta: &MountingAngles, m: &Matrix3<f64>) -> Self {
        let mm = |i: usize, j: usize| m[(i - 1, j - 1)];
        Self {
            d12_minus_d21: (eta.yz + eta.xz) * (mm(1, 2) * mm(2, 1) - mm(1, 1) * mm(2, 2))
                + (eta.xy + eta.zy) * (mm(1, 1) * mm(2, 3) - mm(1, 3) * mm(2, 1))
                + (eta.zx + eta.yx) * (mm(1, 3) * mm(2, 2) - mm(1, 2) * mm(2, 3)),
            d11_plus_d22: (eta.yz - eta.xz) * (mm(1, 1) * mm(1, 2) + mm(2, 1) * mm(2, 2))
                + (eta.xy - eta.zy) * (mm(1, 1) * mm(1, 3) + mm(2, 1) * mm(2, 3))
                + (eta.zx - eta.yx) * (mm(1, 2) * mm(1, 3) + mm(2, 2) * mm(2, 3)),
            d33: (eta.yz - eta.xz) * mm(3, 1) * mm(3, 2)
                + (eta.xy - eta.zy) * mm(3, 1) * mm(3, 3)
                + (eta.zx - eta.yx) * mm(3, 2) * mm(3, 3),
        }
    }

    /// Eq. (17) from the combinations, rad.
    pub fn period_integral(&self, rate_rad_s: f64, w_ie_n: &Vector3<f64>) -> Vector3<f64> {
        let period_s = TAU / rate_rad_s.abs();
        Vector3::new(
            self.d12_minus_d21 * w_ie_n.y * period_s / 2.0,
            self.d11_plus_d22 * w_ie_n.y * period_s / 2.0,
            self.d33 * (TAU * rate_rad_s.signum() + w_ie_n.z * period_s),
        )
    }
}

/// Eq. (20): one turn with the rotation axis along body z (`M = Rz(theta0)`) leaves only
/// `[-(eta_xz + eta_yz) w_ieN T/2, 0, 0]`, rad, whatever the heading and direction.
pub fn aligned_axis_period_integral_eq20(
    eta: &MountingAngles,
    rate_rad_s: f64,
    w_ie_n: &Vector3<f64>,
) -> Vector3<f64> {
    let period_s = TAU / rate_rad_s.abs();
    Vector3::new(-(eta.xz + eta.yz) * w_ie_n.y * period_s / 2.0, 0.0, 0.0)
}

/// Eq. (24)-(25): with orthogonal mounting (eq. 23) one turn leaves only the East component
/// `(D'12 - D'21) w_ieN T/2` with
/// `D'12 - D'21 = 2 eta_yz (M12 M21 - M11 M22) + 2 eta_xy (M11 M23 - M13 M21)
///              + 2 eta_zx (M13 M22 - M12 M23)`, rad.
pub fn orthogonal_mounting_period_integral_eq24(
    eta: &MountingAngles,
    m: &Matrix3<f64>,
    rate_rad_s: f64,
    w_ie_n: &Vector3<f64>,
) -> Vector3<f64> {
    let mm = |i: usize, j: usize| m[(i - 1, j - 1)];
    let d12_minus_d21 = 2.0 * eta.yz * (mm(1, 2) * mm(2, 1) - mm(1, 1) * mm(2, 2))
        + 2.0 * eta.xy * (mm(1, 1) * mm(2, 3) - mm(1, 3) * mm(2, 1))
        + 2.0 * eta.zx * (mm(1, 3) * mm(2, 2) - mm(1, 2) * mm(2, 3));
    let period_s = TAU / rate_rad_s.abs();
    Vector3::new(d12_minus_d21 * w_ie_n.y * period_s / 2.0, 0.0, 0.0)
}

/// Eq. (22): the order of the drift a tilted rotation axis leaves beside eq. (20) once
/// reversal has removed `sign(w)`: `w_ie sin(theta) sin(d_theta)`, rad/s, for a tilt `theta`
/// between body z and the rotation axis and mounting errors of order `d_theta`.
pub fn tilted_axis_residual_drift_eq22(tilt_rad: f64, mounting_error_rad: f64) -> f64 {
    super::earth::EARTH_RATE_RAD_S * tilt_rad.sin() * mounting_error_rad.sin()
}

/// The bias part of one turn of continuous rotation about U, rad: `int_0^T C_b^n b_g dt =
/// [0, 0, (M b_g)_U T]`. The horizontal part of `M b_g` turns with the IMU and is modulated
/// away; the part along the rotation axis is not.
pub fn bias_period_integral(
    m: &Matrix3<f64>,
    bias_b_rad_s: &Vector3<f64>,
    rate_rad_s: f64,
) -> Vector3<f64> {
    let period_s = TAU / rate_rad_s.abs();
    Vector3::new(0.0, 0.0, (m * bias_b_rad_s).z * period_s)
}

/// Everything that turns a gimbal state into the error inputs of the navigation equations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorSources {
    /// The gyro errors.
    pub gyro: GyroErrors,
    /// The accelerometer errors.
    pub accel: AccelErrors,
    /// Initial IMU attitude `M` (eq. 9).
    pub m: Matrix3<f64>,
    /// `w_ie^n`, rad/s.
    pub w_ie_n: Vector3<f64>,
    /// `f^n`, m/s^2.
    pub f_n: Vector3<f64>,
    /// `dK_g + dC` (computed once: the forcing evaluates it at every quadrature node).
    gyro_linear: Matrix3<f64>,
    /// `dK_a + dA`.
    accel_linear: Matrix3<f64>,
}

impl ErrorSources {
    /// Gathers the sensor errors, the attitude and the place on Earth.
    pub fn new(
        gyro: &GyroErrors,
        accel: &AccelErrors,
        m: Matrix3<f64>,
        earth: &EarthAtLatitude,
    ) -> Self {
        Self {
            gyro: *gyro,
            accel: *accel,
            m,
            w_ie_n: earth.w_ie_n(),
            f_n: earth.f_n(),
            gyro_linear: gyro.linear_matrix(),
            accel_linear: accel.linear_matrix(),
        }
    }

    /// `eps^n = C_b^n dw^b` (rad/s) and `nabla^n = C_b^n df^b` (m/s^2) for the IMU's attitude
    /// and rate, with the true `w_ib^b = C_n^b (w_ie^n + w_nb^n)` and `f^b = C_n^b f^n`. With
    /// mounting errors only, this is eq. (14), `eps^n = C_b^n dC C_n^b w_ib^n` and
    /// `nabla^n = C_b^n dA C_n^b f^n`: its one home.
    pub fn eps_and_nabla_n(&self, motion: &ImuMotion) -> (Vector3<f64>, Vector3<f64>) {
        let c_b_n = &motion.c_b_n;
        let c_n_b = c_b_n.transpose();
        let w_ib_b = c_n_b * (self.w_ie_n + motion.w_nb_n);
        let f_b = c_n_b * self.f_n;
        (
            c_b_n * self.gyro.rate_error_b_with(&self.gyro_linear, &w_ib_b),
            c_b_n * self.accel.force_error_b_with(&self.accel_linear, &f_b),
        )
    }

    /// [`Self::eps_and_nabla_n`] taken apart where the asymmetry's `|w|` has its kinks: the
    /// smooth part of `eps^n` (bias, scale factor, mounting), `nabla^n`, the body rate, and for
    /// each axis `i` the smooth `C_b^n e_i dKa_i w_i`, which the asymmetry adds with the sign of
    /// `w_i`: `eps^n = smooth + sum_i sign(w_i) asymmetry_n[i]`.
    pub fn split_at_rate_zeros(&self, motion: &ImuMotion) -> SplitForcing {
        let c_b_n = &motion.c_b_n;
        let c_n_b = c_b_n.transpose();
        let w_ib_b = c_n_b * (self.w_ie_n + motion.w_nb_n);
        let f_b = c_n_b * self.f_n;
        let smooth_dw_b = self.gyro.bias_rad_s + self.gyro_linear * w_ib_b;
        let asymmetry = self.gyro.scale_asymmetry;
        SplitForcing {
            w_ib_b,
            smooth_eps_n: c_b_n * smooth_dw_b,
            nabla_n: c_b_n * self.accel.force_error_b_with(&self.accel_linear, &f_b),
            asymmetry_n: std::array::from_fn(|i| c_b_n.column(i) * (asymmetry[i] * w_ib_b[i])),
        }
    }

    /// The true body rate `w_ib^b`, rad/s: what the asymmetry's `|w|` is taken of.
    pub fn w_ib_b(&self, motion: &ImuMotion) -> Vector3<f64> {
        motion.c_b_n.transpose() * (self.w_ie_n + motion.w_nb_n)
    }
}

/// The forcing at one instant with the asymmetry's `|w|` taken apart
/// ([`ErrorSources::split_at_rate_zeros`]).
#[derive(Clone, Copy, Debug)]
pub struct SplitForcing {
    /// The true body rate `w_ib^b`, rad/s.
    pub w_ib_b: Vector3<f64>,
    /// `eps^n` without the asymmetry, rad/s.
    pub smooth_eps_n: Vector3<f64>,
    /// `nabla^n`, m/s^2.
    pub nabla_n: Vector3<f64>,
    /// `C_b^n e_i dKa_i w_i` for each axis `i`, rad/s.
    pub asymmetry_n: [Vector3<f64>; 3],
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::attitude::{rot_z, ImuMounting};
    use crate::engine::earth::EarthModel;
    use approx::assert_relative_eq;

    #[test]
    fn eq18_as_corrected_equals_m_dc_mt() {
        let eta = MountingAngles::from_arcsec(3.0, -7.0, 11.0, 5.0, -2.0, 13.0);
        let m = ImuMounting {
            heading_rad: 0.7,
            tilt_rad: 0.3,
            tilt_azimuth_rad: -1.2,
        }
        .initial_attitude_m();
        let want = DeltaPrimeCombinations::from_delta_prime(&delta_prime(&m, &eta.matrix()));
        let got = DeltaPrimeCombinations::from_angles_eq18(&eta, &m);
        assert_relative_eq!(got.d12_minus_d21, want.d12_minus_d21, max_relative = 1e-12);
        assert_relative_eq!(got.d11_plus_d22, want.d11_plus_d22, max_relative = 1e-12);
        assert_relative_eq!(got.d33, want.d33, max_relative = 1e-12);
    }

    #[test]
    fn eq20_aligned_axis_matches_eq17() {
        let eta = MountingAngles::from_arcsec(3.0, -7.0, 11.0, 5.0, -2.0, 13.0);
        let w_ie_n = EarthModel::Sphere.at_latitude(0.5).w_ie_n();
        for rate in [0.1, -0.05] {
            let m = rot_z(1.3);
            let eq17 = closed_form_period_integral(&delta_prime(&m, &eta.matrix()), rate, &w_ie_n);
            let eq20 = aligned_axis_period_integral_eq20(&eta, rate, &w_ie_n);
            assert_relative_eq!(eq17, eq20, epsilon = 1e-20, max_relative = 1e-12);
        }
    }
}
