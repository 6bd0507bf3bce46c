//! The scenario as the engine's input: the file's units (deg, arcsec, ppm, ug, h) to SI, the
//! named schemes to their steps (a custom step's and the vehicle's own conversions live with
//! their tables).

use super::error::FieldError;
use super::scheme::SchemePreset;
use super::spec::Scenario;
use crate::engine::attitude::ImuMounting;
use crate::engine::scheme::{Scheme, SchemeError, Step};
use crate::engine::sensor_errors::{AccelErrors, GyroErrors};
use crate::engine::simulation::SimulationInput;
use crate::engine::units::{deg_h_to_rad_s, ppm_to_ratio, ug_to_mps2, S_PER_H};
use crate::engine::vehicle::VehicleMotion;

impl Scenario {
    /// The gyro errors in SI.
    pub fn gyro_errors(&self) -> GyroErrors {
        GyroErrors {
            bias_rad_s: self.gyro_bias_deg_h.to_vector().map(deg_h_to_rad_s),
            scale_factor: self.gyro_scale_factor_ppm.to_vector().map(ppm_to_ratio),
            scale_asymmetry: self.gyro_scale_asymmetry_ppm.to_vector().map(ppm_to_ratio),
            mounting: self.gyro_mounting_arcsec.to_angles(),
        }
    }

    /// The accelerometer errors in SI.
    pub fn accel_errors(&self) -> AccelErrors {
        AccelErrors {
            bias_mps2: self.accel_bias_ug.to_vector().map(ug_to_mps2),
            scale_factor: self.accel_scale_factor_ppm.to_vector().map(ppm_to_ratio),
            mounting: self.accel_mounting_arcsec.to_angles(),
        }
    }

    /// The scheme the scenario describes.
    pub fn build_scheme(&self) -> Result<Scheme, SchemeError> {
        let s = &self.scheme;
        let rate = s.rate_deg_s.to_radians();
        match s.preset {
            SchemePreset::Continuous => Scheme::continuous(rate),
            SchemePreset::Reversing => Scheme::reversing(rate),
            SchemePreset::FourPosition => Scheme::four_position(rate, s.dwell_s),
            SchemePreset::DualAxis8 => Scheme::dual_axis_8(rate, s.dwell_s),
            SchemePreset::DualAxis16 => Scheme::dual_axis_16(rate, s.dwell_s),
            SchemePreset::Static => Ok(Scheme::stationary()),
            SchemePreset::Custom => Scheme::new(s.steps.iter().copied().map(Step::from).collect()),
        }
    }

    /// Validates the scenario and turns it into the engine's input.
    pub fn to_input(&self) -> Result<SimulationInput, FieldError> {
        self.validate()?;
        let scheme = self.build_scheme().map_err(|e| FieldError {
            key: "scheme".into(),
            message: e.to_string(),
        })?;
        let vehicle = VehicleMotion::from(&self.vehicle);
        Ok(SimulationInput {
            gyro: self.gyro_errors(),
            accel: self.accel_errors(),
            imu: ImuMounting {
                heading_rad: self.imu.heading_deg.to_radians(),
                tilt_rad: self.imu.tilt_deg.to_radians(),
                tilt_azimuth_rad: self.imu.tilt_azimuth_deg.to_radians(),
            },
            latitude_rad: self.latitude_deg.to_radians(),
            earth_model: self.earth,
            scheme,
            vehicle,
            duration_s: self.run.duration_h * S_PER_H,
            initial_state: Default::default(),
        })
    }
}
