//! The random sensor errors (`docs/model.md`, "Random sensor errors"): what rotation cannot
//! cancel. Per body axis, independently:
//!
//! - gyro angle random walk `N_g`: white rate noise of PSD `N_g^2` (rad^2/s), so an angle
//!   variance of `N_g^2 t`;
//! - accelerometer velocity random walk `N_a`: white force noise of PSD `N_a^2`
//!   ((m/s^2)^2/Hz), a velocity variance of `N_a^2 t`;
//! - bias instability of each triad: a first-order Gauss-Markov process `b' = -b / tau + w`
//!   of steady-state 1-sigma `s` (`w` white of PSD `2 s^2 / tau`), started in its steady state.
//!
//! They enter the navigation error model as the constant errors do, `eps^n = C_b^n w_g` and
//! `nabla^n = C_b^n w_a` (`navigation::forcing_vector`). This file holds the values (SI) and
//! names the twelve sources (four kinds on three axes), each of which is propagated alone
//! ([`super::covariance`]): the sources are independent, so the covariances add.

use nalgebra::Vector3;

/// The default correlation time of a Gauss-Markov bias, s (one hour).
pub const DEFAULT_CORRELATION_S: f64 = 3600.0;

/// The largest magnitude a random-error value may have: its square (the PSD or variance the
/// covariance is built of) stays finite with room for the products of a run.
pub const MAX_NOISE_VALUE: f64 = 1e100;

/// The longest run the random errors are propagated over, s (about 2800 h, four times the
/// scenario files' limit): the walk's cost grows with the run.
pub const MAX_DURATION_S: f64 = 1e7;

/// The random sensor errors, per body axis, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomErrors {
    /// Gyro angle random walk `N_g` on each body axis, rad/sqrt(s) (the rate noise's PSD is
    /// `N_g^2`, rad^2/s).
    pub gyro_arw_rad_rt_s: Vector3<f64>,
    /// Gyro bias instability: the steady-state 1-sigma `s` of each axis's Gauss-Markov bias,
    /// rad/s.
    pub gyro_bias_instability_rad_s: Vector3<f64>,
    /// The correlation time `tau` of each gyro axis's Gauss-Markov bias, s (> 0).
    pub gyro_bias_correlation_s: Vector3<f64>,
    /// Accelerometer velocity random walk `N_a` on each body axis, m/s^2/sqrt(Hz), i.e.
    /// m/s^1.5 (the force noise's PSD is `N_a^2`).
    pub accel_vrw_mps2_rt_hz: Vector3<f64>,
    /// Accelerometer bias instability: the steady-state 1-sigma of each axis's Gauss-Markov
    /// bias, m/s^2.
    pub accel_bias_instability_mps2: Vector3<f64>,
    /// The correlation time of each accelerometer axis's Gauss-Markov bias, s (> 0).
    pub accel_bias_correlation_s: Vector3<f64>,
}

impl Default for RandomErrors {
    fn default() -> Self {
        Self {
            gyro_arw_rad_rt_s: Vector3::zeros(),
            gyro_bias_instability_rad_s: Vector3::zeros(),
            gyro_bias_correlation_s: Vector3::repeat(DEFAULT_CORRELATION_S),
            accel_vrw_mps2_rt_hz: Vector3::zeros(),
            accel_bias_instability_mps2: Vector3::zeros(),
            accel_bias_correlation_s: Vector3::repeat(DEFAULT_CORRELATION_S),
        }
    }
}

/// A body axis of the IMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BodyAxis {
    /// Body x.
    X,
    /// Body y.
    Y,
    /// Body z.
    Z,
}

impl BodyAxis {
    /// The three axes in order.
    pub const ALL: [BodyAxis; 3] = [BodyAxis::X, BodyAxis::Y, BodyAxis::Z];

    /// The component index, 0 for x.
    pub fn index(self) -> usize {
        match self {
            BodyAxis::X => 0,
            BodyAxis::Y => 1,
            BodyAxis::Z => 2,
        }
    }
}

/// The four kinds of random error.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum NoiseKind {
    /// Gyro angle random walk: white rate noise.
    GyroAngleRandomWalk,
    /// Gyro bias instability: a Gauss-Markov rate bias.
    GyroBiasInstability,
    /// Accelerometer velocity random walk: white force noise.
    AccelVelocityRandomWalk,
    /// Accelerometer bias instability: a Gauss-Markov force bias.
    AccelBiasInstability,
}

impl NoiseKind {
    /// The four kinds in order.
    pub const ALL: [NoiseKind; 4] = [
        NoiseKind::GyroAngleRandomWalk,
        NoiseKind::GyroBiasInstability,
        NoiseKind::AccelVelocityRandomWalk,
        NoiseKind::AccelBiasInstability,
    ];

    /// Whether the kind is a gyro error (it enters as `eps^n`; an accelerometer's as
    /// `nabla^n`).
    pub fn is_gyro(self) -> bool {
        matches!(
            self,
            NoiseKind::GyroAngleRandomWalk | NoiseKind::GyroBiasInstability
        )
    }

    /// Whether the kind is a Gauss-Markov bias (one state more than the navigation error's),
    /// not white noise.
    pub fn is_markov(self) -> bool {
        matches!(
            self,
            NoiseKind::GyroBiasInstability | NoiseKind::AccelBiasInstability
        )
    }
}

/// One of the twelve random sources: a kind on one body axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NoiseSource {
    /// The kind.
    pub kind: NoiseKind,
    /// The body axis.
    pub axis: BodyAxis,
}

impl NoiseSource {
    /// All twelve sources, kind by kind, x to z.
    pub fn all() -> Vec<NoiseSource> {
        NoiseKind::ALL
            .into_iter()
            .flat_map(|kind| BodyAxis::ALL.map(|axis| NoiseSource { kind, axis }))
            .collect()
    }
}

/// What one source is, in the terms its propagation needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SourceStrength {
    /// White noise of PSD `psd` (rad^2/s for a gyro, (m/s^2)^2/Hz for an accelerometer).
    White {
        /// The PSD, `N^2`.
        psd: f64,
    },
    /// A Gauss-Markov bias of steady-state 1-sigma `sigma` (rad/s or m/s^2) and correlation
    /// time `tau_s`.
    Markov {
        /// Steady-state 1-sigma.
        sigma: f64,
        /// Correlation time, s.
        tau_s: f64,
    },
}

impl SourceStrength {
    /// Whether the source adds nothing (a zero PSD or sigma).
    pub fn is_zero(&self) -> bool {
        match *self {
            SourceStrength::White { psd } => psd == 0.0,
            SourceStrength::Markov { sigma, .. } => sigma == 0.0,
        }
    }
}

/// Why a set of random errors cannot be propagated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RandomErrorsError {
    /// A value is not finite, negative, or too large for its square to stay finite.
    #[error("{which:?}: {value} is not a finite value within 0 ..= {MAX_NOISE_VALUE:e}")]
    BadValue {
        /// The source.
        which: NoiseSource,
        /// The value given.
        value: f64,
    },
    /// A correlation time is not finite and positive.
    #[error("{which:?}: the correlation time {tau_s} s must be finite and positive")]
    BadCorrelation {
        /// The source.
        which: NoiseSource,
        /// The correlation time given, s.
        tau_s: f64,
    },
    /// The run's duration is not within `0 ..= MAX_DURATION_S`.
    #[error("the run's duration {duration_s} s must be within 0 ..= {MAX_DURATION_S:e} s")]
    BadDuration {
        /// The duration given, s.
        duration_s: f64,
    },
}

impl RandomErrors {
    /// The value and correlation time of `source` as given (unchecked).
    fn raw(&self, source: NoiseSource) -> (f64, Option<f64>) {
        let i = source.axis.index();
        match source.kind {
            NoiseKind::GyroAngleRandomWalk => (self.gyro_arw_rad_rt_s[i], None),
            NoiseKind::GyroBiasInstability => (
                self.gyro_bias_instability_rad_s[i],
                Some(self.gyro_bias_correlation_s[i]),
            ),
            NoiseKind::AccelVelocityRandomWalk => (self.accel_vrw_mps2_rt_hz[i], None),
            NoiseKind::AccelBiasInstability => (
                self.accel_bias_instability_mps2[i],
                Some(self.accel_bias_correlation_s[i]),
            ),
        }
    }

    /// The strength of `source`, checked: every value finite, `>= 0` and at most
    /// [`MAX_NOISE_VALUE`]; a Gauss-Markov source's correlation time finite and `> 0` (checked
    /// only where its sigma is nonzero: an unused tau is no error).
    pub fn strength(&self, source: NoiseSource) -> Result<SourceStrength, RandomErrorsError> {
        let (value, tau_s) = self.raw(source);
        if !(0.0..=MAX_NOISE_VALUE).contains(&value) {
            return Err(RandomErrorsError::BadValue {
                which: source,
                value,
            });
        }
        match tau_s {
            None => Ok(SourceStrength::White { psd: value * value }),
            Some(tau_s) => {
                let usable = tau_s.is_finite() && tau_s > 0.0;
                if value != 0.0 && !usable {
                    return Err(RandomErrorsError::BadCorrelation {
                        which: source,
                        tau_s,
                    });
                }
                Ok(SourceStrength::Markov {
                    sigma: value,
                    tau_s: if usable { tau_s } else { DEFAULT_CORRELATION_S },
                })
            }
        }
    }

    /// Every source with a nonzero value, in the order of [`NoiseSource::all`].
    pub fn nonzero_sources(&self) -> Vec<NoiseSource> {
        NoiseSource::all()
            .into_iter()
            .filter(|&s| self.raw(s).0 != 0.0)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twelve_sources_each_once() {
        let all = NoiseSource::all();
        assert_eq!(all.len(), 12);
        let mut sorted = all.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), 12);
        assert_eq!(all.iter().filter(|s| s.kind.is_markov()).count(), 6);
        assert_eq!(all.iter().filter(|s| s.kind.is_gyro()).count(), 6);
    }

    #[test]
    fn strengths_are_the_squares_and_the_markov_parameters() {
        let errors = RandomErrors {
            gyro_arw_rad_rt_s: Vector3::new(0.0, 2e-4, 0.0),
            accel_bias_instability_mps2: Vector3::new(0.0, 0.0, 3e-5),
            accel_bias_correlation_s: Vector3::new(1.0, 1.0, 120.0),
            ..RandomErrors::default()
        };
        let arw_y = NoiseSource {
            kind: NoiseKind::GyroAngleRandomWalk,
            axis: BodyAxis::Y,
        };
        let markov_z = NoiseSource {
            kind: NoiseKind::AccelBiasInstability,
            axis: BodyAxis::Z,
        };
        match errors.strength(arw_y) {
            Ok(SourceStrength::White { psd }) => assert!((psd - 4e-8).abs() < 1e-22),
            other => panic!("{other:?}"),
        }
        assert_eq!(
            errors.strength(markov_z),
            Ok(SourceStrength::Markov {
                sigma: 3e-5,
                tau_s: 120.0
            })
        );
        assert_eq!(errors.nonzero_sources(), vec![arw_y, markov_z]);
    }

    #[test]
    fn bad_values_are_errors_not_panics() {
        let source = NoiseSource {
            kind: NoiseKind::GyroBiasInstability,
            axis: BodyAxis::X,
        };
        for bad in [f64::NAN, -1e-9, f64::INFINITY, 1e200] {
            let errors = RandomErrors {
                gyro_bias_instability_rad_s: Vector3::new(bad, 0.0, 0.0),
                ..RandomErrors::default()
            };
            assert!(matches!(
                errors.strength(source),
                Err(RandomErrorsError::BadValue { .. })
            ));
        }
        for bad_tau in [0.0, -5.0, f64::NAN, f64::INFINITY] {
            let errors = RandomErrors {
                gyro_bias_instability_rad_s: Vector3::new(1e-7, 0.0, 0.0),
                gyro_bias_correlation_s: Vector3::new(bad_tau, 1.0, 1.0),
                ..RandomErrors::default()
            };
            assert!(matches!(
                errors.strength(source),
                Err(RandomErrorsError::BadCorrelation { .. })
            ));
            // The same tau with a zero sigma is unused, not an error.
            let unused = RandomErrors {
                gyro_bias_instability_rad_s: Vector3::zeros(),
                ..errors
            };
            assert!(unused.strength(source).is_ok_and(|s| s.is_zero()));
        }
    }
}
