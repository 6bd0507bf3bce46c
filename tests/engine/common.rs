//! Helpers shared by the integration tests.

use rins_explorer::engine::attitude::ImuMounting;
use rins_explorer::engine::earth::EarthModel;
use rins_explorer::engine::mounting::MountingAngles;
use rins_explorer::engine::scheme::Scheme;
use rins_explorer::engine::sensor_errors::{AccelErrors, GyroErrors};
use rins_explorer::engine::simulation::SimulationInput;

/// A run with only gyro mounting errors.
pub fn gyro_input(
    gyro: MountingAngles,
    imu: ImuMounting,
    latitude_deg: f64,
    scheme: Scheme,
    duration_s: f64,
) -> SimulationInput {
    SimulationInput {
        gyro: GyroErrors::mounting_only(gyro),
        accel: AccelErrors::default(),
        imu,
        latitude_rad: latitude_deg.to_radians(),
        earth_model: EarthModel::Sphere,
        scheme,
        vehicle: Default::default(),
        duration_s,
        initial_state: Default::default(),
    }
}

/// `|a - b| <= rel * |b|` for vectors.
pub fn close_rel(a: &nalgebra::Vector3<f64>, b: &nalgebra::Vector3<f64>, rel: f64) -> bool {
    (a - b).norm() <= rel * b.norm()
}
