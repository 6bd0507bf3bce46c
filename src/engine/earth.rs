//! The Earth at the vehicle's latitude: rotation rate, radii of curvature and gravity.

use nalgebra::Vector3;

/// Earth's rotation rate `w_ie`, rad/s (WGS 84).
pub const EARTH_RATE_RAD_S: f64 = 7.292_115_146_7e-5;
/// Semi-major axis of WGS 84, and the radius of the `sphere` model, m.
pub const WGS84_A_M: f64 = 6_378_137.0;
/// Flattening of WGS 84.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
/// Standard gravity, the `sphere` model's `g`, m/s^2.
pub const STANDARD_GRAVITY_MPS2: f64 = 9.806_65;
/// Normal gravity at the equator (WGS 84), m/s^2.
const WGS84_GAMMA_E_MPS2: f64 = 9.780_325_335_9;
/// Somigliana's constant `k` of WGS 84 normal gravity.
const WGS84_SOMIGLIANA_K: f64 = 0.001_931_852_652_41;

/// Which Earth the navigation error model uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum EarthModel {
    /// The textbook sphere: `R_M = R_N = 6378137 m`, `g = 9.80665 m/s^2`.
    Sphere,
    /// The WGS 84 ellipsoid: meridian and prime-vertical radii and Somigliana normal gravity.
    #[default]
    Wgs84,
}

impl EarthModel {
    /// The Earth's quantities at `latitude_rad`.
    pub fn at_latitude(self, latitude_rad: f64) -> EarthAtLatitude {
        let sin_l = latitude_rad.sin();
        let (r_m_m, r_n_m, g_mps2) = match self {
            EarthModel::Sphere => (WGS84_A_M, WGS84_A_M, STANDARD_GRAVITY_MPS2),
            EarthModel::Wgs84 => {
                let e2 = WGS84_F * (2.0 - WGS84_F);
                let w = (1.0 - e2 * sin_l * sin_l).sqrt();
                (
                    WGS84_A_M * (1.0 - e2) / (w * w * w),
                    WGS84_A_M / w,
                    WGS84_GAMMA_E_MPS2 * (1.0 + WGS84_SOMIGLIANA_K * sin_l * sin_l) / w,
                )
            }
        };
        EarthAtLatitude {
            latitude_rad,
            r_m_m,
            r_n_m,
            g_mps2,
        }
    }
}

/// The Earth as seen from a stationary vehicle at one latitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EarthAtLatitude {
    /// Geodetic latitude `L`, rad.
    pub latitude_rad: f64,
    /// Meridian radius of curvature `R_M`, m.
    pub r_m_m: f64,
    /// Prime-vertical radius of curvature `R_N`, m.
    pub r_n_m: f64,
    /// Gravity magnitude `g`, m/s^2; the specific force is `f^n = [0, 0, g]`.
    pub g_mps2: f64,
}

impl EarthAtLatitude {
    /// `w_ie^n = [0, w_ie cos L, w_ie sin L]` in East-North-Up, rad/s.
    pub fn w_ie_n(&self) -> Vector3<f64> {
        let (s, c) = self.latitude_rad.sin_cos();
        Vector3::new(0.0, EARTH_RATE_RAD_S * c, EARTH_RATE_RAD_S * s)
    }

    /// Metres of horizontal position per radian of latitude and of longitude error,
    /// `[R_M, R_N cos L]`: the one home of the north and east scales
    /// (`north = R_M dL`, `east = R_N cos L dlambda`).
    pub fn metres_per_rad_north_east(&self) -> nalgebra::Vector2<f64> {
        nalgebra::Vector2::new(self.r_m_m, self.r_n_m * self.latitude_rad.cos())
    }

    /// The specific force the level, stationary accelerometers sense, `f^n = [0, 0, g]`.
    pub fn f_n(&self) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, self.g_mps2)
    }

    /// The Schuler period `2 pi sqrt(R / g)` with the geometric mean radius, s.
    pub fn schuler_period_s(&self) -> f64 {
        2.0 * std::f64::consts::PI * ((self.r_m_m * self.r_n_m).sqrt() / self.g_mps2).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn wgs84_radii_and_gravity_match_published_values() {
        let eq = EarthModel::Wgs84.at_latitude(0.0);
        assert_relative_eq!(eq.r_n_m, 6_378_137.0, epsilon = 1e-6);
        assert_relative_eq!(eq.r_m_m, 6_335_439.327, epsilon = 1e-3);
        assert_relative_eq!(eq.g_mps2, 9.780_325_335_9, epsilon = 1e-10);
        let pole = EarthModel::Wgs84.at_latitude(std::f64::consts::FRAC_PI_2);
        assert_relative_eq!(pole.g_mps2, 9.832_184_937_8, epsilon = 1e-8);
        assert_relative_eq!(pole.r_m_m, pole.r_n_m, epsilon = 1e-6);
    }

    #[test]
    fn sphere_schuler_period_is_84_4_minutes() {
        let e = EarthModel::Sphere.at_latitude(0.5);
        assert_relative_eq!(e.schuler_period_s() / 60.0, 84.46, epsilon = 0.01);
    }
}
