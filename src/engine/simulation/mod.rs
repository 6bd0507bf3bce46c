//! The whole pipeline the app runs on every change: per-period accumulations of `eps^n`, the
//! closed form where it applies, and the navigation error over the run. It reads as three
//! sentences:
//!
//! 1. **Quadrature.** The run is cut into pieces ([`PieceLayout`]) short enough for 8-point
//!    Gauss-Legendre quadrature to be exact to rounding (at most 30 deg of gimbal travel or
//!    120 s each, and on a moving vehicle at most a third of the shortest sway period), never
//!    straddling a step boundary; over each piece the linear error model is propagated exactly
//!    ([`IntervalMap`]). Where the forcing has a kink inside a piece, the piece is split there:
//!    the asymmetry term `dKa_g |w|` where a body rate crosses zero (found in closed form on a
//!    vehicle at rest, see [`Quadrature::rate_sign_changes`], and bracketed numerically on a
//!    moving one), and a course change's start, end and every 30 deg of its travel.
//! 2. **Cycles.** When the IMU returns to its starting attitude after `m` periods (a
//!    [`Cycle`]), the forcing repeats with the cycle, so the cycle's affine map `x -> Phi x + g`
//!    is computed once and the run jumps a cycle at a time. A scheme that never returns, on a
//!    vehicle at rest and without the asymmetry, takes the closed form ([`ClosedForm`]): period
//!    `k`'s forced response is a sum of harmonics `G_m z_m^k` of the net turn per period, and
//!    the run jumps from one sample's period to the next by doubling. A vehicle that moves, or
//!    the asymmetry's `|w|`, takes the general path, piece by piece.
//! 3. **Sampling.** The pieces are walked only where the [`Sampler`] wants a sample and for the
//!    final part cycle; samples fall on the grid `k * duration / (n - 1)` (to rounding).

use super::attitude::{rot_x, rot_z, ImuMounting};
use super::drift::{bias_period_integral, closed_form_period_integral, delta_prime, ErrorSources};
use super::earth::{EarthAtLatitude, EarthModel};
use super::navigation::{
    error_dynamics_matrix, forced_response_in_parts, forcing_vector, IntervalMap, NavErrorState,
    StateMatrix, StateVector, NODES_PER_INTERVAL,
};
use super::scheme::{is_whole_turns, Scheme, Step};
use super::sensor_errors::{AccelErrors, GyroErrors};
use super::vehicle::{ImuMotion, Side, VehicleMotion};
use nalgebra::Vector3;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

mod cycle;
mod harmonic;
mod hermite;
mod output;
mod pieces;
mod propagation;
mod quadrature;
mod rate_zeros;
mod sampler;

pub use harmonic::{HarmonicOrder, PeriodSeries};
pub use output::{
    NavSample, PeriodAccumulations, PropagationOptions, RunObserver, SimulationOutput,
    StreamedOutput,
};
pub use pieces::{
    general_path_pieces, pieces_per_period, step_pieces, step_pieces_on, time_tolerance_s,
    PieceLayout, PieceSpan, MAX_PIECES_PER_PERIOD,
};
pub use propagation::Propagation;
// The parts see each other through these (each `use super::*`).
use cycle::*;
use harmonic::*;
use hermite::*;
use pieces::*;
use propagation::*;
use quadrature::*;
use rate_zeros::*;
use sampler::*;

pub use super::scheme::{cycle_periods, MAX_CYCLE_PERIODS};

/// One what-if: the inputs of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationInput {
    /// The gyro errors (bias, scale factor, asymmetry, mounting of eq. 8).
    pub gyro: GyroErrors,
    /// The accelerometer errors (bias, scale factor, mounting).
    pub accel: AccelErrors,
    /// The IMU's attitude on the inner gimbal (eq. 9, 19).
    pub imu: ImuMounting,
    /// Latitude, rad.
    pub latitude_rad: f64,
    /// Earth model of the navigation error equations.
    pub earth_model: EarthModel,
    /// The rotation scheme.
    pub scheme: Scheme,
    /// The vehicle's attitude under the gimbals (the default: at rest, level, heading North).
    pub vehicle: VehicleMotion,
    /// Run length, s.
    pub duration_s: f64,
    /// The navigation error state at `t = 0` (zero in scenario files: the errors of a perfect
    /// alignment; a nonzero tilt shows the Schuler oscillation).
    pub initial_state: NavErrorState,
}

impl SimulationInput {
    /// The Earth at the run's latitude.
    pub fn earth(&self) -> EarthAtLatitude {
        self.earth_model.at_latitude(self.latitude_rad)
    }

    /// The error sources the run is driven by.
    pub fn sources(&self) -> ErrorSources {
        ErrorSources::new(
            &self.gyro,
            &self.accel,
            self.imu.initial_attitude_m(),
            &self.earth(),
        )
    }

    /// `int_0^T eps^n dt` over one period in closed form, if the scheme is one continuous
    /// uniform turn about the outer axis: eq. (17) with `Delta' = M (dK_g + dC) M^T`, plus the
    /// bias term `[0, 0, (M b_g)_U T]`. `None` otherwise, and `None` when the gyro asymmetry is
    /// on (its `|w|` has no closed form in general).
    ///
    /// A vehicle at rest with heading `psi0` turns the whole gimbal stand about U, and `Rz(psi0)`
    /// commutes with the outer gimbal's `Rz(alpha)`: eq. (17) holds with `M` replaced by
    /// `Rz(psi0) M`. A moving vehicle has no closed form (`None`).
    pub fn closed_form_period_integral(&self) -> Option<Vector3<f64>> {
        if self.gyro.has_asymmetry() || self.vehicle.is_moving() {
            return None;
        }
        let rate = self.scheme.uniform_outer_turn_rate_rad_s()?;
        let sources = self.sources();
        let m = rot_z(self.vehicle.heading_rad) * sources.m;
        Some(
            closed_form_period_integral(
                &delta_prime(&m, &self.gyro.linear_matrix()),
                rate,
                &sources.w_ie_n,
            ) + bias_period_integral(&m, &self.gyro.bias_rad_s, rate),
        )
    }

    /// The IMU's attitude and rate at `t_s`: the scheme's gimbals on the vehicle.
    pub fn imu_motion_at(&self, t_s: f64) -> ImuMotion {
        let m = self.imu.initial_attitude_m();
        self.vehicle.imu_motion(&self.scheme.state_at(t_s), t_s, &m)
    }

    /// The IMU's attitude and rate `offset_in_step_s` into step `step_index` of period
    /// `period_k` (a [`PieceSpan`]'s way of naming a time: exact at step boundaries, as the
    /// run's own quadrature takes it).
    pub fn imu_motion_in_step(
        &self,
        period_k: f64,
        step_index: usize,
        offset_in_step_s: f64,
    ) -> ImuMotion {
        let m = self.imu.initial_attitude_m();
        motion_in_step(
            &self.scheme,
            &self.vehicle,
            &m,
            period_k,
            step_index,
            offset_in_step_s,
        )
    }

    /// `eps^n(t)` (rad/s) at `n` evenly spaced times over `[t0_s, t1_s]`, for plotting.
    pub fn eps_n_series(&self, t0_s: f64, t1_s: f64, n: usize) -> Vec<(f64, Vector3<f64>)> {
        let sources = self.sources();
        let n = n.max(2);
        (0..n)
            .map(|i| {
                let t = t0_s + (t1_s - t0_s) * i as f64 / (n - 1) as f64;
                let motion = self
                    .vehicle
                    .imu_motion(&self.scheme.state_at(t), t, &sources.m);
                (t, sources.eps_and_nabla_n(&motion).0)
            })
            .collect()
    }
}

/// Runs the pipeline with about `max_samples` navigation samples (at least 2).
pub fn simulate(input: &SimulationInput, max_samples: usize) -> SimulationOutput {
    simulate_with(input, max_samples, PropagationOptions::default())
}

/// Runs the pipeline with explicit propagation options.
pub fn simulate_with(
    input: &SimulationInput,
    max_samples: usize,
    options: PropagationOptions,
) -> SimulationOutput {
    let mut periods = PeriodAccumulations::default();
    let run = simulate_streaming(input, max_samples, options, &mut periods);
    SimulationOutput::from_parts(run, periods)
}

/// Runs the pipeline, handing each whole period's `int eps^n dt` to `sink` in order instead of
/// keeping them (see [`RunObserver`]); everything else is returned as by [`simulate_with`].
pub fn simulate_streaming(
    input: &SimulationInput,
    max_samples: usize,
    options: PropagationOptions,
    sink: &mut dyn RunObserver,
) -> StreamedOutput {
    Propagation::new(input, max_samples, options).finish(sink)
}
