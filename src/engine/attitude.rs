//! The IMU's attitude: the initial attitude `M` of eq. (9) and (19) and the gimbal chain
//! `C_b^n(t) = L(t) R(t) M` of `docs/model.md`.
//!
//! Every rotation here is right-handed and active: `rot_z(a)` turns a vector by `a` about `z`.
//! `C_b^n` takes body-frame components to navigation-frame (East-North-Up) components.

use nalgebra::{Matrix3, Unit, Vector3};

/// Right-handed rotation by `angle_rad` about the z axis.
pub fn rot_z(angle_rad: f64) -> Matrix3<f64> {
    let (s, c) = angle_rad.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Right-handed rotation by `angle_rad` about the x axis.
pub fn rot_x(angle_rad: f64) -> Matrix3<f64> {
    let (s, c) = angle_rad.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Right-handed rotation by `angle_rad` about the unit vector `axis` (Rodrigues).
pub fn rot_about(axis: &Unit<Vector3<f64>>, angle_rad: f64) -> Matrix3<f64> {
    let (s, c) = angle_rad.sin_cos();
    let k = axis.cross_matrix();
    Matrix3::identity() + k * s + k * k * (1.0 - c)
}

/// Where the IMU body sits on the inner gimbal when both gimbal angles are zero.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ImuMounting {
    /// `theta0`: initial heading of body x from East toward North about U, eq. (19), rad.
    pub heading_rad: f64,
    /// `theta`: angle between body z and the outer (U) rotation axis, rad.
    pub tilt_rad: f64,
    /// `psi`: azimuth, from body x, of the body-horizontal axis the tilt turns about, rad.
    pub tilt_azimuth_rad: f64,
}

impl ImuMounting {
    /// The initial attitude matrix `M = Rz(theta0) Rot(a, theta)`, `a = [cos psi, sin psi, 0]`
    /// (eq. 9; with `theta = 0` it is eq. 19's `Rz(theta0)`).
    pub fn initial_attitude_m(&self) -> Matrix3<f64> {
        let a = Unit::new_unchecked(Vector3::new(
            self.tilt_azimuth_rad.cos(),
            self.tilt_azimuth_rad.sin(),
            0.0,
        ));
        rot_z(self.heading_rad) * rot_about(&a, self.tilt_rad)
    }
}

/// Outer and inner gimbal angles, rad. The outer axis is fixed along U; the inner axis is the x
/// axis of the outer gimbal (East when the outer angle is zero).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GimbalAngles {
    /// `alpha`, the outer gimbal angle about U, rad.
    pub outer_rad: f64,
    /// `beta`, the inner gimbal angle about the outer gimbal's x axis, rad.
    pub inner_rad: f64,
}

/// Gimbal angles and their rates at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GimbalState {
    /// The angles, rad.
    pub angles: GimbalAngles,
    /// `alpha'`, rad/s.
    pub outer_rate_rad_s: f64,
    /// `beta'`, rad/s.
    pub inner_rate_rad_s: f64,
}

impl GimbalState {
    /// `C_b^n = L(alpha) R(beta) M`: body to navigation frame.
    pub fn c_b_n(&self, m: &Matrix3<f64>) -> Matrix3<f64> {
        rot_z(self.angles.outer_rad) * rot_x(self.angles.inner_rad) * m
    }

    /// [`Self::c_b_n`] and [`Self::w_nb_n`] together, the outer angle's sine and cosine taken
    /// once: the same numbers, to the bit, at one sine and cosine less.
    pub fn c_b_n_and_w_nb_n(&self, m: &Matrix3<f64>) -> (Matrix3<f64>, Vector3<f64>) {
        let outer = self.angles.outer_rad.sin_cos();
        self.c_b_n_and_w_nb_n_from(m, outer, self.angles.inner_rad.sin_cos())
    }

    /// [`Self::c_b_n_and_w_nb_n`] with the sines and cosines of the outer and inner angles
    /// given (a quadrature piece takes them by angle addition: `engine::piece_angles`).
    pub fn c_b_n_and_w_nb_n_from(
        &self,
        m: &Matrix3<f64>,
        (s, c): (f64, f64),
        (si, ci): (f64, f64),
    ) -> (Matrix3<f64>, Vector3<f64>) {
        // L(alpha) R(beta) written out: the product's other terms are exact zeros.
        #[rustfmt::skip]
        let gimbals = Matrix3::new(
            c, -s * ci, -s * -si,
            s, c * ci, c * -si,
            0.0, si, ci,
        );
        let w_nb_n = Vector3::new(
            self.inner_rate_rad_s * c,
            self.inner_rate_rad_s * s,
            self.outer_rate_rad_s,
        );
        (gimbals * m, w_nb_n)
    }

    /// `w_nb^n = alpha' U + beta' L(alpha) [1, 0, 0]`: the body's rate relative to the
    /// navigation frame, in navigation-frame components, rad/s.
    pub fn w_nb_n(&self) -> Vector3<f64> {
        let (s, c) = self.angles.outer_rad.sin_cos();
        Vector3::new(
            self.inner_rate_rad_s * c,
            self.inner_rate_rad_s * s,
            self.outer_rate_rad_s,
        )
    }

    /// The inner gimbal axis in navigation-frame components: `L(alpha) [1, 0, 0]`.
    pub fn inner_axis_n(&self) -> Vector3<f64> {
        let (s, c) = self.angles.outer_rad.sin_cos();
        Vector3::new(c, s, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn rotations_are_right_handed_and_active() {
        assert_relative_eq!(
            rot_z(FRAC_PI_2) * Vector3::x(),
            Vector3::y(),
            epsilon = 1e-15
        );
        assert_relative_eq!(
            rot_x(FRAC_PI_2) * Vector3::y(),
            Vector3::z(),
            epsilon = 1e-15
        );
        let axis = Unit::new_normalize(Vector3::new(1.0, 2.0, 3.0));
        assert_relative_eq!(
            rot_about(&Vector3::z_axis(), 0.3),
            rot_z(0.3),
            epsilon = 1e-15
        );
        assert_relative_eq!(
            rot_about(&Vector3::x_axis(), 0.3),
            rot_x(0.3),
            epsilon = 1e-15
        );
        let r = rot_about(&axis, 1.1);
        assert_relative_eq!(r * r.transpose(), Matrix3::identity(), epsilon = 1e-14);
        assert_relative_eq!(r * axis.into_inner(), axis.into_inner(), epsilon = 1e-15);
    }

    #[test]
    fn tilt_turns_body_z_away_from_the_rotation_axis_by_theta() {
        let imu = ImuMounting {
            heading_rad: 0.4,
            tilt_rad: 0.2,
            tilt_azimuth_rad: 1.0,
        };
        let m = imu.initial_attitude_m();
        let body_z_in_n = m * Vector3::z();
        assert_relative_eq!(body_z_in_n.z, 0.2_f64.cos(), epsilon = 1e-15);
        let aligned = ImuMounting {
            heading_rad: 0.4,
            ..Default::default()
        };
        assert_relative_eq!(aligned.initial_attitude_m(), rot_z(0.4), epsilon = 1e-15);
    }

    #[test]
    fn inner_rate_is_about_the_outer_gimbals_x_axis() {
        let state = GimbalState {
            angles: GimbalAngles {
                outer_rad: FRAC_PI_2,
                inner_rad: 0.0,
            },
            outer_rate_rad_s: 0.0,
            inner_rate_rad_s: 2.0,
        };
        assert_relative_eq!(state.w_nb_n(), Vector3::new(0.0, 2.0, 0.0), epsilon = 1e-15);
    }
}
