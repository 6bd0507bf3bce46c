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
//!    is computed once and the run jumps a cycle at a time; a scheme that never returns, or a
//!    vehicle that moves, takes the general path, piece by piece.
//! 3. **Sampling.** The pieces are walked only where the [`Sampler`] wants a sample and for the
//!    final part cycle; samples fall on the grid `k * duration / (n - 1)` (to rounding).

use super::attitude::{rot_z, ImuMounting};
use super::drift::{bias_period_integral, closed_form_period_integral, delta_prime, ErrorSources};
use super::earth::{EarthAtLatitude, EarthModel};
use super::navigation::{
    error_dynamics_matrix, forced_response_in_parts, forcing_vector, IntervalMap, NavErrorState,
    StateMatrix, StateVector, NODES_PER_INTERVAL,
};
use super::scheme::{Scheme, Step};
use super::sensor_errors::{AccelErrors, GyroErrors};
use super::vehicle::{ImuMotion, VehicleMotion};
use nalgebra::Vector3;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

pub use super::scheme::{cycle_periods, MAX_CYCLE_PERIODS};

/// Longest gimbal travel in one quadrature piece, rad.
const MAX_PIECE_ANGLE_RAD: f64 = PI / 6.0;
/// Longest quadrature piece, s.
const MAX_PIECE_S: f64 = 120.0;
/// Times closer than this fraction of a period (or of the run, if shorter) are the same time:
/// the walk adds piece lengths, so its clock is off the exact step times by rounding only
/// (about 1e-16 relative per piece), far below this.
const TIME_TOLERANCE: f64 = 1e-9;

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

/// The navigation error at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavSample {
    /// Time, s.
    pub t_s: f64,
    /// The error state.
    pub state: NavErrorState,
    /// Horizontal position error, m.
    pub position_error_m: f64,
}

impl NavSample {
    fn new(t_s: f64, x: &StateVector, earth: &EarthAtLatitude) -> Self {
        let state = NavErrorState::from_vector(x);
        Self {
            t_s,
            state,
            position_error_m: state.position_error_m(earth),
        }
    }
}

/// What watches a run as it goes. It gets the per-period accumulations in order as they become
/// known: a scheme that never returns to its start completes them one by one as the walk goes
/// ([`Self::period`]); one that returns gives its cycle's pattern once, with how many periods
/// the run holds ([`Self::repeating`]). [`PeriodAccumulations`] keeps them; the command line
/// writes them out as they come, so its memory does not grow with the number of periods. (A
/// caller that wants to stop a run walks it in slices, [`Propagation::advance`], and stops
/// calling.)
pub trait RunObserver {
    /// `int eps^n dt` over the next whole period, rad.
    fn period(&mut self, eps_integral_rad: Vector3<f64>);

    /// The run's periods are `pattern` repeated, `count` periods in all (by default passed on
    /// one by one).
    fn repeating(&mut self, pattern: &[Vector3<f64>], count: usize) {
        if pattern.is_empty() {
            return;
        }
        for k in 0..count {
            self.period(pattern[k % pattern.len()]);
        }
    }
}

/// `int eps^n dt` over each whole period of the run, stored as one cycle repeated when the
/// scheme returns to its start (a 720 h run at 1000 deg/s has millions of identical periods).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PeriodAccumulations {
    pattern: Vec<Vector3<f64>>,
    count: usize,
}

impl RunObserver for PeriodAccumulations {
    fn period(&mut self, eps_integral_rad: Vector3<f64>) {
        self.pattern.push(eps_integral_rad);
        self.count += 1;
    }

    fn repeating(&mut self, pattern: &[Vector3<f64>], count: usize) {
        self.pattern = pattern.to_vec();
        self.count = count;
    }
}

impl PeriodAccumulations {
    /// Number of whole periods in the run.
    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether the run holds no whole period.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// `int eps^n dt` over period `k` (rad), if it ends within the run.
    pub fn get(&self, k: usize) -> Option<Vector3<f64>> {
        (k < self.count).then(|| self.pattern[k % self.pattern.len()])
    }

    /// All periods in order.
    pub fn iter(&self) -> impl Iterator<Item = Vector3<f64>> + '_ {
        (0..self.count).map(|k| self.pattern[k % self.pattern.len()])
    }
}

/// What a run produces besides its per-period accumulations, which went to a [`RunObserver`]
/// ([`simulate_streaming`]).
#[derive(Clone, Debug, PartialEq)]
pub struct StreamedOutput {
    /// The scheme's repeat period, s (for a static IMU, the dwell the engine walks by).
    pub period_s: f64,
    /// The rotation period as a user means it, s: `None` when the scheme never turns a gimbal.
    pub rotation_period_s: Option<f64>,
    /// How many whole periods went to the observer.
    pub period_count: usize,
    /// The closed form where it applies, rad ([`SimulationInput::closed_form_period_integral`]).
    pub closed_form_period_rad: Option<Vector3<f64>>,
    /// The navigation error at about the resolution asked for, from `t = 0` to the end.
    pub samples: Vec<NavSample>,
    /// The navigation error at the end of the run.
    pub final_sample: NavSample,
}

/// What a run produces.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationOutput {
    /// The scheme's repeat period, s (for a static IMU, the dwell the engine walks by).
    pub period_s: f64,
    /// The rotation period as a user means it, s: `None` when the scheme never turns a gimbal
    /// (a static IMU has no period and no per-period accumulations).
    pub rotation_period_s: Option<f64>,
    /// `int eps^n dt` over each whole period, rad (none for a static IMU).
    pub periods: PeriodAccumulations,
    /// The closed form where it applies, rad ([`SimulationInput::closed_form_period_integral`]).
    pub closed_form_period_rad: Option<Vector3<f64>>,
    /// The navigation error at about the resolution asked for, from `t = 0` to the end.
    pub samples: Vec<NavSample>,
    /// The navigation error at the end of the run.
    pub final_sample: NavSample,
}

/// How the run is propagated; the defaults are what the app and the command line use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PropagationOptions {
    /// Jump whole cycles when the scheme returns to its start.
    pub use_periodicity: bool,
    /// Divide the default piece lengths by this (a convergence check).
    pub refinement: usize,
    /// Take the navigation samples only where a whole cycle ends (the IMU back at its start),
    /// for schemes that return: the secular trend without the swing within each cycle, which a
    /// plot of a few thousand points over hours would alias. Ignored when the scheme never
    /// returns to its start (see [`cycle_periods`]).
    pub samples_at_cycle_ends: bool,
    /// Take each sample exactly at its grid time `k * duration / (n - 1)`, propagating to it
    /// inside its piece (a one-off map per sample: about a millisecond per 100 samples), instead
    /// of at the first piece end past it. For exports, where a reader expects an even grid.
    pub exact_sample_times: bool,
}

impl Default for PropagationOptions {
    fn default() -> Self {
        Self {
            use_periodicity: true,
            refinement: 1,
            samples_at_cycle_ends: false,
            exact_sample_times: false,
        }
    }
}

/// Most quadrature pieces one period of a scheme may hold; the scenario files refuse more (a
/// piece costs about 130 bytes while its cycle is kept and a microsecond each time it is walked:
/// 10,000 steps of 600 deg each are 200,000 pieces).
pub const MAX_PIECES_PER_PERIOD: f64 = 200_000.0;
/// Most pieces a cycle may hold for the run to jump whole cycles (about 260 MB at most); a
/// longer cycle is walked period by period, as a scheme that never returns is, in the memory
/// of one period.
const MAX_CYCLE_PIECES: f64 = 2_000_000.0;

/// How many quadrature pieces a step of `angle_rad` (0 for a dwell) lasting `duration_s` is
/// cut into: at most 30 deg of travel and 120 s each, at least one.
pub fn step_pieces(angle_rad: f64, duration_s: f64) -> f64 {
    (angle_rad.abs() / MAX_PIECE_ANGLE_RAD)
        .ceil()
        .max((duration_s / MAX_PIECE_S).ceil())
        .max(1.0)
}

/// How many quadrature pieces `step` is cut into on `vehicle`: [`step_pieces`], and pieces no
/// longer than the vehicle's motion allows ([`VehicleMotion::max_piece_s`]).
pub fn step_pieces_on(step: &Step, vehicle: &VehicleMotion) -> f64 {
    let angle_rad = match *step {
        Step::Rotate { angle_rad, .. } => angle_rad,
        Step::Dwell { .. } => 0.0,
    };
    let duration_s = step.duration_s();
    let pieces = step_pieces(angle_rad, duration_s);
    match vehicle.max_piece_s() {
        Some(max_s) => pieces.max((duration_s / max_s).ceil()),
        None => pieces,
    }
}

/// How many quadrature pieces one period of `scheme` is cut into on `vehicle`.
pub fn pieces_per_period(scheme: &Scheme, vehicle: &VehicleMotion) -> f64 {
    scheme
        .steps()
        .iter()
        .map(|step| step_pieces_on(step, vehicle))
        .sum()
}

/// After how many periods the run jumps whole cycles: the scheme's return to its start
/// ([`cycle_periods`]), if its cycle is small enough to keep ([`MAX_CYCLE_PIECES`]) and the
/// vehicle does not move (a swaying or turning vehicle makes the forcing aperiodic).
fn jumps_after(scheme: &Scheme, vehicle: &VehicleMotion) -> Option<usize> {
    if vehicle.is_moving() {
        return None;
    }
    cycle_periods(scheme)
        .filter(|&m| m as f64 * pieces_per_period(scheme, vehicle) <= MAX_CYCLE_PIECES)
}

/// How many quadrature pieces a run walks one by one when it cannot jump whole cycles (a
/// scheme that never returns to its start: the general path), `None` when it jumps. The cost
/// of a run is about a microsecond a piece: callers warn when this is large.
pub fn general_path_pieces(input: &SimulationInput) -> Option<f64> {
    if jumps_after(&input.scheme, &input.vehicle).is_some() {
        return None;
    }
    let periods = (input.duration_s / input.scheme.period_s()).ceil();
    Some(pieces_per_period(&input.scheme, &input.vehicle) * periods)
}

/// How close two times of a run of `duration_s` under a scheme of period `period_s` may be and
/// still be the same time, s (a billionth of the period, or of the run if shorter).
pub fn time_tolerance_s(period_s: f64, duration_s: f64) -> f64 {
    TIME_TOLERANCE * period_s.min(duration_s.max(f64::MIN_POSITIVE))
}

/// One quadrature piece of a cycle as the run cuts it: part of one step of one period. The
/// engine's other walks over a run (`engine::covariance`) take the same pieces from
/// [`PieceLayout`], so the rules have one home.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PieceSpan {
    /// Period within the cycle.
    pub period_in_cycle: usize,
    /// Index of the scheme step the piece lies in.
    pub step_index: usize,
    /// Offset of the piece's start from its step's start, s.
    pub offset_in_step_s: f64,
    /// Start relative to the cycle's start, s.
    pub start_in_cycle_s: f64,
    /// Length, s.
    pub length_s: f64,
}

/// How a run is cut into quadrature pieces: the pieces of one cycle (sentences 1 and 2 of the
/// module doc). A piece never straddles a step boundary and is at most 30 deg of gimbal
/// travel, 120 s and the vehicle's [`VehicleMotion::max_piece_s`]; a course change's start or
/// end inside a piece is a kink the walker splits the piece at
/// ([`VehicleMotion::rate_jumps_inside`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PieceLayout {
    /// Periods in the cycle: the periods after which the IMU is back at its start when the
    /// forcing repeats, else 1.
    pub periods: usize,
    /// The cycle's length, s.
    pub length_s: f64,
    /// Whether the forcing repeats with the cycle (the scheme returns to its start, the
    /// vehicle does not move and the cycle is small enough to keep), so a run may jump whole
    /// cycles.
    pub repeats: bool,
    /// The pieces in order.
    pub pieces: Vec<PieceSpan>,
}

impl PieceLayout {
    /// The layout of a run of `scheme` on `vehicle` under `options` (its periodicity and its
    /// refinement).
    pub fn new(scheme: &Scheme, vehicle: &VehicleMotion, options: &PropagationOptions) -> Self {
        let returns_after = if options.use_periodicity {
            jumps_after(scheme, vehicle)
        } else {
            None
        };
        let periods = returns_after.unwrap_or(1);
        let refinement = options.refinement.max(1) as f64;
        let mut pieces = Vec::new();
        for period_in_cycle in 0..periods {
            for (step_index, step) in scheme.steps().iter().enumerate() {
                let count = step_pieces_on(step, vehicle) * refinement;
                let length_s = step.duration_s() / count;
                let step_start_s =
                    period_in_cycle as f64 * scheme.period_s() + scheme.step_starts_s()[step_index];
                for i in 0..count as usize {
                    pieces.push(PieceSpan {
                        period_in_cycle,
                        step_index,
                        offset_in_step_s: i as f64 * length_s,
                        start_in_cycle_s: step_start_s + i as f64 * length_s,
                        length_s,
                    });
                }
            }
        }
        Self {
            periods,
            length_s: scheme.period_s() * periods as f64,
            repeats: returns_after.is_some(),
            pieces,
        }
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

impl SimulationOutput {
    /// A streamed run and the periods its observer kept, as one output.
    pub fn from_parts(run: StreamedOutput, periods: PeriodAccumulations) -> Self {
        Self {
            period_s: run.period_s,
            rotation_period_s: run.rotation_period_s,
            periods,
            closed_form_period_rad: run.closed_form_period_rad,
            samples: run.samples,
            final_sample: run.final_sample,
        }
    }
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

/// A run part way through: [`simulate_streaming`] cut into slices a caller can spread out. The
/// web app, which has no threads, walks a slow run a few milliseconds a frame with
/// [`Propagation::advance`] (the page stays live and shows [`Propagation::fraction_done`]);
/// [`Propagation::finish`] walks what is left and gives the run's output, the same to the bit
/// however the run was sliced (tested).
pub struct Propagation {
    earth: EarthAtLatitude,
    quadrature: Quadrature,
    cycle: Cycle,
    /// Samples only at cycle ends ([`PropagationOptions::samples_at_cycle_ends`], when it
    /// applies).
    strobe: bool,
    exact_sample_times: bool,
    sampler: Sampler,
    /// `int eps^n dt` of the period being walked, rad (the general path).
    open_period_rad: Vector3<f64>,
    /// Periods handed to the observer so far (the general path).
    recorded: usize,
    /// Whole periods in the run.
    whole_periods: usize,
    /// The navigation error state where the walk is.
    x: StateVector,
    /// The next cycle to walk.
    next_cycle: usize,
    period_s: f64,
    duration_s: f64,
    tolerance_s: f64,
    rotates: bool,
    closed_form_period_rad: Option<Vector3<f64>>,
    /// Whether the walk has reached the run's end.
    done: bool,
}

impl Propagation {
    /// The run of `input` at its start, with about `max_samples` navigation samples. Building it
    /// cuts one cycle into pieces (and, when the scheme returns to its start, integrates that
    /// cycle once): the cost of a few periods.
    pub fn new(input: &SimulationInput, max_samples: usize, options: PropagationOptions) -> Self {
        let earth = input.earth();
        let quadrature = Quadrature {
            scheme: input.scheme.clone(),
            vehicle: input.vehicle.clone(),
            sources: input.sources(),
            a: error_dynamics_matrix(&earth),
        };
        let period_s = input.scheme.period_s();
        let duration_s = input.duration_s.max(0.0);
        let tolerance_s = time_tolerance_s(period_s, duration_s);
        let cycle = Cycle::new(&quadrature, &options);
        let strobe = options.samples_at_cycle_ends && cycle.repeat.is_some();
        let mut sampler = Sampler::new(duration_s, max_samples, tolerance_s);
        let rotates = input.scheme.turns();
        let whole_periods = if rotates {
            // A run of exactly n periods holds n, whatever the rounding of n * period.
            ((duration_s / period_s) * (1.0 + 1e-12)).floor() as usize
        } else {
            0
        };
        let x = input.initial_state.to_vector();
        sampler.offer(0.0, &x, &earth);
        Self {
            earth,
            quadrature,
            cycle,
            strobe,
            exact_sample_times: options.exact_sample_times,
            sampler,
            open_period_rad: Vector3::zeros(),
            recorded: 0,
            whole_periods,
            x,
            next_cycle: 0,
            period_s,
            duration_s,
            tolerance_s,
            rotates,
            closed_form_period_rad: input.closed_form_period_integral(),
            done: false,
        }
    }

    /// Whether the walk has reached the run's end.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// How far the walk is, from 0 at the start to 1 at the end of the run.
    pub fn fraction_done(&self) -> f64 {
        if self.done || self.duration_s <= 0.0 {
            return 1.0;
        }
        (self.next_cycle as f64 * self.cycle.length_s / self.duration_s).clamp(0.0, 1.0)
    }

    /// Walks on by whole cycles until about `work` units are done (a unit is one quadrature
    /// piece walked or one cycle jumped, each about a microsecond natively) or the run ends;
    /// returns [`Propagation::is_done`]. A slice never ends inside a cycle, so
    /// a slice is at least one cycle (at most [`MAX_PIECES_PER_PERIOD`] pieces when the cycle is
    /// walked).
    pub fn advance(&mut self, sink: &mut dyn RunObserver, work: usize) -> bool {
        let mut done = 0usize;
        while !self.done && done < work {
            let c = self.next_cycle;
            let cycle_start_s = c as f64 * self.cycle.length_s;
            if cycle_start_s >= self.duration_s - self.tolerance_s {
                self.done = true;
                break;
            }
            self.next_cycle += 1;
            done += self.walk_cycle(c, sink);
        }
        self.is_done()
    }

    /// Walks cycle `c` (jumping it where its map repeats and no sample falls inside); returns
    /// the work done. Sets [`Propagation::done`] when the run ends inside the cycle.
    fn walk_cycle(&mut self, c: usize, sink: &mut dyn RunObserver) -> usize {
        let cycle = &self.cycle;
        let cycle_start_s = c as f64 * cycle.length_s;
        let cycle_end_s = cycle_start_s + cycle.length_s;
        if let Some(repeat) = &cycle.repeat {
            let whole = cycle_end_s <= self.duration_s + self.tolerance_s;
            if whole && (self.strobe || !self.sampler.wants_sample_before(cycle_end_s)) {
                self.x = repeat.phi * self.x + repeat.offset;
                if self.strobe {
                    self.sampler.offer(cycle_end_s, &self.x, &self.earth);
                }
                return 1;
            }
        }
        let quadrature = &self.quadrature;
        for (j, piece) in cycle.pieces.iter().enumerate() {
            let t0_s = cycle_start_s + piece.start_in_cycle_s;
            let remaining_s = self.duration_s - t0_s;
            if remaining_s <= self.tolerance_s {
                self.done = true;
                return j + 1;
            }
            let period_k = (c * cycle.periods + piece.period_in_cycle) as f64;
            if remaining_s < piece.length_s - self.tolerance_s {
                // The run ends inside this piece: a one-off map for the part that is left.
                let map = IntervalMap::new(&quadrature.a, remaining_s);
                let g = quadrature.forced(&map, period_k, piece);
                self.x = map.transition * self.x + g;
                self.done = true;
                return j + 1;
            }
            let map = &cycle.maps[piece.map_index];
            if self.exact_sample_times && !self.strobe {
                let t1_s = t0_s + piece.length_s;
                while let Some(t_s) = self.sampler.next_grid_time_inside(t0_s, t1_s) {
                    let part = IntervalMap::new(&quadrature.a, t_s - t0_s);
                    let x_at = part.transition * self.x + quadrature.forced(&part, period_k, piece);
                    self.sampler.offer(t_s, &x_at, &self.earth);
                }
            }
            let g = match &cycle.repeat {
                Some(repeat) => repeat.forced[j],
                None => {
                    let g = quadrature.forced(map, period_k, piece);
                    // The general path: the period's integral is gathered piece by piece and
                    // handed on as the period completes (never more than the run's whole
                    // periods: the last piece can end a rounding past the run's end).
                    self.open_period_rad += eps_integral_part(&g);
                    if cycle.ends_period(j) {
                        if self.recorded < self.whole_periods {
                            sink.period(self.open_period_rad);
                            self.recorded += 1;
                        }
                        self.open_period_rad = Vector3::zeros();
                    }
                    g
                }
            };
            self.x = map.transition * self.x + g;
            if !self.strobe {
                self.sampler
                    .offer(t0_s + piece.length_s, &self.x, &self.earth);
            }
        }
        cycle.pieces.len()
    }

    /// Walks what is left of the run and gives its output; the periods went to `sink` (the same
    /// observer every slice was given).
    pub fn finish(mut self, sink: &mut dyn RunObserver) -> StreamedOutput {
        while !self.advance(sink, usize::MAX) {}
        let final_sample = NavSample::new(self.duration_s, &self.x, &self.earth);
        let samples = self.sampler.finish(final_sample);
        let period_count = match &self.cycle.repeat {
            Some(repeat) => {
                sink.repeating(&repeat.period_integrals, self.whole_periods);
                self.whole_periods
            }
            None => self.recorded,
        };
        StreamedOutput {
            period_s: self.period_s,
            rotation_period_s: self.rotates.then_some(self.period_s),
            period_count,
            closed_form_period_rad: self.closed_form_period_rad,
            samples,
            final_sample,
        }
    }
}

/// The accumulated angle `int eps^n dt` in a forced response: the accumulated-angle rows have
/// no dynamics, so their forced response is the plain integral of `eps^n` over the piece.
fn eps_integral_part(x: &StateVector) -> Vector3<f64> {
    NavErrorState::from_vector(x).eps_integral_n
}

/// One quadrature piece of a cycle: part of one step of one period.
#[derive(Clone, Copy, Debug)]
struct Piece {
    /// Period within the cycle.
    period_in_cycle: usize,
    step_index: usize,
    /// Offset of the piece's start from its step's start, s.
    offset_in_step_s: f64,
    /// Start relative to the cycle's start, s.
    start_in_cycle_s: f64,
    /// Length, s.
    length_s: f64,
    /// Index of the piece's [`IntervalMap`] in [`Cycle::maps`] (pieces of one length share it).
    map_index: usize,
}

/// Where in the run a quadrature interval starts: `offset_in_step_s` into step `step_index` of
/// period `period_k`.
#[derive(Clone, Copy, Debug)]
struct StepTime {
    period_k: f64,
    step_index: usize,
    offset_in_step_s: f64,
}

impl StepTime {
    fn of(period_k: f64, piece: &Piece) -> Self {
        Self {
            period_k,
            step_index: piece.step_index,
            offset_in_step_s: piece.offset_in_step_s,
        }
    }

    /// The same step, `dt_s` later.
    fn later(self, dt_s: f64) -> Self {
        Self {
            offset_in_step_s: self.offset_in_step_s + dt_s,
            ..self
        }
    }
}

/// The forcing of the error model over pieces: the scheme, the vehicle and the error sources.
struct Quadrature {
    scheme: Scheme,
    vehicle: VehicleMotion,
    sources: ErrorSources,
    /// The system matrix `A` of the error model.
    a: StateMatrix,
}

impl Quadrature {
    /// The run time of `at`, s (the vehicle's motion is a function of it).
    fn run_time_s(&self, at: StepTime) -> f64 {
        run_time_in_step_s(
            &self.scheme,
            at.period_k,
            at.step_index,
            at.offset_in_step_s,
        )
    }

    /// The IMU's attitude and rate at `at`.
    fn motion(&self, at: StepTime) -> ImuMotion {
        motion_in_step(
            &self.scheme,
            &self.vehicle,
            &self.sources.m,
            at.period_k,
            at.step_index,
            at.offset_in_step_s,
        )
    }

    /// The forced response `int_0^h e^{A (h - s)} b(s) ds` of `piece` in period `period_k`,
    /// with the piece's map (of the piece's length, or of the part of it the run still has).
    /// Where the forcing has a kink inside the piece (the asymmetry's `|w|` at a body rate's
    /// zero, or a course change starting or ending), the piece is split there and the parts
    /// chained: `g = T_2 g_1 + g_2`.
    fn forced(&self, map: &IntervalMap, period_k: f64, piece: &Piece) -> StateVector {
        let at = StepTime::of(period_k, piece);
        let cuts = self.kinks(at, map.h_s);
        if cuts.is_empty() {
            return self.smooth_forced(map, at);
        }
        if self.vehicle.is_moving() {
            // Kinks are frequent on a moving deck: no interval maps for the parts.
            return forced_response_in_parts(&self.a, map.h_s, &cuts, |s| {
                let (eps, nabla) = self.sources.eps_and_nabla_n(&self.motion(at.later(s)));
                forcing_vector(&eps, &nabla)
            });
        }
        let mut g = StateVector::zeros();
        let mut start_s = 0.0;
        for end_s in cuts.into_iter().chain(std::iter::once(map.h_s)) {
            let part = IntervalMap::new(&self.a, end_s - start_s);
            g = part.transition * g + self.smooth_forced(&part, at.later(start_s));
            start_s = end_s;
        }
        g
    }

    /// Where the forcing has a kink within `length_s` of `at`, as offsets from `at`, sorted,
    /// strictly inside, none closer than a billionth of the interval to another or to an end.
    fn kinks(&self, at: StepTime, length_s: f64) -> Vec<f64> {
        let mut cuts = if self.sources.gyro.has_asymmetry() {
            if self.vehicle.is_moving() {
                self.rate_sign_changes_numeric(at, length_s)
            } else {
                self.rate_sign_changes(at, length_s)
            }
        } else {
            Vec::new()
        };
        if !self.vehicle.turns.is_empty() {
            let t0_s = self.run_time_s(at);
            let before = cuts.len();
            self.vehicle
                .turn_cuts_inside(t0_s, t0_s + length_s, &mut cuts);
            for t in &mut cuts[before..] {
                *t -= t0_s;
            }
        }
        if cuts.is_empty() {
            return cuts;
        }
        cuts.sort_by(f64::total_cmp);
        // Parts shorter than this add nothing a quadrature could see; drop the cut.
        let min_part_s = 1e-9 * length_s;
        let mut kept: Vec<f64> = Vec::with_capacity(cuts.len());
        for t in cuts {
            let after_last = kept.last().map_or(min_part_s, |&l| l + min_part_s);
            if t > after_last && t < length_s - min_part_s {
                kept.push(t);
            }
        }
        kept
    }

    /// The forced response over an interval where the forcing is smooth.
    fn smooth_forced(&self, map: &IntervalMap, at: StepTime) -> StateVector {
        let mut b = [StateVector::zeros(); NODES_PER_INTERVAL];
        for (bk, s) in b.iter_mut().zip(map.node_offsets_s) {
            let (eps, nabla) = self.sources.eps_and_nabla_n(&self.motion(at.later(s)));
            *bk = forcing_vector(&eps, &nabla);
        }
        map.forced_response(&b)
    }

    /// Where a component of the body rate `w_ib^b` changes sign within `length_s` of `at` on a
    /// vehicle that does not move, as offsets from `at`.
    ///
    /// Within a rotation step each component is `c0 + c1 sin(x) + c2 cos(x)` in the turned angle
    /// `x = w t` (`C_n^b` turns the constant `w_ie^n` and the constant gimbal rate through one
    /// gimbal angle; a vehicle at rest turns them by a constant more), so three samples a
    /// quarter turn apart give the coefficients exactly and the zeros follow in closed form; in
    /// a dwell the body rate is constant.
    fn rate_sign_changes(&self, at: StepTime, length_s: f64) -> Vec<f64> {
        let rate_rad_s = match self.scheme.steps()[at.step_index] {
            Step::Rotate {
                angle_rad,
                speed_rad_s,
                ..
            } => speed_rad_s.copysign(angle_rad),
            Step::Dwell { .. } => return Vec::new(),
        };
        let w_at = |dt_s: f64| self.sources.w_ib_b(&self.motion(at.later(dt_s)));
        let f0 = w_at(0.0);
        let f_quarter = w_at(FRAC_PI_2 / rate_rad_s);
        let f_half = w_at(PI / rate_rad_s);
        let x_end = rate_rad_s * length_s;
        let (x_lo, x_hi) = (x_end.min(0.0), x_end.max(0.0));
        let mut cuts = Vec::new();
        for i in 0..3 {
            let c0 = 0.5 * (f0[i] + f_half[i]);
            let c2 = 0.5 * (f0[i] - f_half[i]);
            let c1 = f_quarter[i] - c0;
            for x in sinusoid_zeros(c0, c1, c2, x_lo, x_hi) {
                cuts.push(x / rate_rad_s);
            }
        }
        cuts
    }

    /// Where a component of `w_ib^b` changes sign within `length_s` of `at` on a moving vehicle,
    /// where the body rate has no closed form: sampled at [`RATE_SCAN_POINTS`] even steps
    /// (a piece is at most a third of a sway period, so a component changes sign at most
    /// once between samples), each sign change then bracketed to rounding.
    fn rate_sign_changes_numeric(&self, at: StepTime, length_s: f64) -> Vec<f64> {
        let w_at = |dt_s: f64| self.sources.w_ib_b(&self.motion(at.later(dt_s)));
        let step_s = length_s / RATE_SCAN_POINTS as f64;
        let mut cuts = Vec::new();
        let mut t_prev = 0.0;
        let mut w_prev = w_at(0.0);
        for k in 1..=RATE_SCAN_POINTS {
            let t = k as f64 * step_s;
            let w = w_at(t);
            for i in 0..3 {
                if (w_prev[i] < 0.0) != (w[i] < 0.0) && w_prev[i] != 0.0 && w[i] != 0.0 {
                    let f = |dt_s: f64| w_at(dt_s)[i];
                    cuts.push(bracketed_zero(f, (t_prev, w_prev[i]), (t, w[i])));
                }
            }
            (t_prev, w_prev) = (t, w);
        }
        cuts
    }
}

/// The IMU's attitude and rate `offset_in_step_s` into step `step_index` of period `period_k`:
/// the scheme's gimbals there on the vehicle at that run time, with initial attitude `m`.
fn motion_in_step(
    scheme: &Scheme,
    vehicle: &VehicleMotion,
    m: &nalgebra::Matrix3<f64>,
    period_k: f64,
    step_index: usize,
    offset_in_step_s: f64,
) -> ImuMotion {
    let gimbals = scheme.state_in_step(period_k, step_index, offset_in_step_s);
    if vehicle.is_paper_case() {
        return ImuMotion::on_level_ground(&gimbals, m);
    }
    let t_s = run_time_in_step_s(scheme, period_k, step_index, offset_in_step_s);
    vehicle.imu_motion(&gimbals, t_s, m)
}

/// The run time `offset_in_step_s` into step `step_index` of period `period_k`, s.
fn run_time_in_step_s(
    scheme: &Scheme,
    period_k: f64,
    step_index: usize,
    offset_in_step_s: f64,
) -> f64 {
    period_k * scheme.period_s() + scheme.step_starts_s()[step_index] + offset_in_step_s
}

/// Samples of the body rate per piece on a moving vehicle, in the search for the asymmetry's
/// kinks.
const RATE_SCAN_POINTS: usize = 16;

/// The zero of `f` between `lo` and `hi` (each `(t, f(t))`, of opposite signs), by the Illinois
/// variant of regula falsi: superlinear on a smooth function, and never leaves the bracket.
fn bracketed_zero(f: impl Fn(f64) -> f64, lo: (f64, f64), hi: (f64, f64)) -> f64 {
    let ((mut a, mut fa), (mut b, mut fb)) = (lo, hi);
    let tolerance = 1e-12 * (b - a).abs().max(f64::MIN_POSITIVE);
    let mut side = 0;
    for _ in 0..100 {
        let c = (a * fb - b * fa) / (fb - fa);
        if !c.is_finite() || c <= a.min(b) || c >= a.max(b) || (b - a).abs() <= tolerance {
            break;
        }
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if (fc < 0.0) == (fb < 0.0) {
            (b, fb) = (c, fc);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            (a, fa) = (c, fc);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (a + b)
}

/// The zeros of `c0 + c1 sin(x) + c2 cos(x)` strictly inside `(x_lo, x_hi)` where the function
/// changes sign (a tangency, `|c0| = hypot(c1, c2)`, is no kink of `|f|` worth a cut).
fn sinusoid_zeros(c0: f64, c1: f64, c2: f64, x_lo: f64, x_hi: f64) -> Vec<f64> {
    // c1 sin x + c2 cos x = r sin(x + phi), r = hypot(c1, c2), phi = atan2(c2, c1).
    let r = c1.hypot(c2);
    if r <= c0.abs() || r == 0.0 {
        return Vec::new();
    }
    let phi = c2.atan2(c1);
    let a = (-c0 / r).asin();
    let mut zeros = Vec::new();
    for base in [a - phi, PI - a - phi] {
        let first = ((x_lo - base) / TAU).ceil() as i64;
        let last = ((x_hi - base) / TAU).floor() as i64;
        for n in first..=last {
            let x = base + n as f64 * TAU;
            if x > x_lo && x < x_hi {
                zeros.push(x);
            }
        }
    }
    zeros
}

/// The map `x -> Phi x + offset` of one whole cycle, when the forcing repeats with it.
struct RepeatingCycle {
    /// Forced response of each piece of the cycle, in order.
    forced: Vec<StateVector>,
    /// `Phi`, the cycle's transition.
    phi: StateMatrix,
    /// The cycle's forced response.
    offset: StateVector,
    /// `int eps^n dt` over each period of the cycle, rad.
    period_integrals: Vec<Vector3<f64>>,
}

/// The stretch of a run the walk repeats: `periods` scheme periods after which the IMU is back
/// at its start, or one period of a scheme that never returns.
struct Cycle {
    /// Periods in the cycle.
    periods: usize,
    /// Length, s.
    length_s: f64,
    /// The pieces in order.
    pieces: Vec<Piece>,
    /// Interval maps, shared by pieces of equal length.
    maps: Vec<IntervalMap>,
    /// `Some` when the forcing repeats with the cycle (the scheme returns to its start).
    repeat: Option<RepeatingCycle>,
}

impl Cycle {
    fn new(quadrature: &Quadrature, options: &PropagationOptions) -> Self {
        let layout = PieceLayout::new(&quadrature.scheme, &quadrature.vehicle, options);
        let mut cycle = Self {
            periods: layout.periods,
            length_s: layout.length_s,
            pieces: Vec::with_capacity(layout.pieces.len()),
            maps: Vec::new(),
            repeat: None,
        };
        for span in &layout.pieces {
            let map_index = cycle.map_index_for(&quadrature.a, span.length_s);
            cycle.pieces.push(Piece {
                period_in_cycle: span.period_in_cycle,
                step_index: span.step_index,
                offset_in_step_s: span.offset_in_step_s,
                start_in_cycle_s: span.start_in_cycle_s,
                length_s: span.length_s,
                map_index,
            });
        }
        if layout.repeats {
            cycle.repeat = Some(cycle.repeating(quadrature));
        }
        cycle
    }

    fn map_index_for(&mut self, a: &StateMatrix, length_s: f64) -> usize {
        if let Some(i) = self.maps.iter().position(|m| m.h_s == length_s) {
            return i;
        }
        self.maps.push(IntervalMap::new(a, length_s));
        self.maps.len() - 1
    }

    /// Whether piece `j` is the last of its period.
    fn ends_period(&self, j: usize) -> bool {
        self.pieces
            .get(j + 1)
            .is_none_or(|q| q.period_in_cycle != self.pieces[j].period_in_cycle)
    }

    fn repeating(&self, quadrature: &Quadrature) -> RepeatingCycle {
        let forced: Vec<StateVector> = self
            .pieces
            .iter()
            .map(|p| quadrature.forced(&self.maps[p.map_index], p.period_in_cycle as f64, p))
            .collect();
        let mut phi = StateMatrix::identity();
        let mut offset = StateVector::zeros();
        let mut period_integrals = vec![Vector3::zeros(); self.periods];
        for (p, g) in self.pieces.iter().zip(&forced) {
            let transition = &self.maps[p.map_index].transition;
            phi = transition * phi;
            offset = transition * offset + g;
            period_integrals[p.period_in_cycle] += eps_integral_part(g);
        }
        RepeatingCycle {
            forced,
            phi,
            offset,
            period_integrals,
        }
    }
}

/// Takes about `max_samples` navigation samples, one at (or just after, where the walk's steps
/// fall) each time of the grid `k * duration / (max_samples - 1)`.
struct Sampler {
    spacing_s: f64,
    /// Index of the next grid time wanted; the last one is the run's end, taken by `finish`.
    next: usize,
    last: usize,
    tolerance_s: f64,
    samples: Vec<NavSample>,
}

impl Sampler {
    fn new(duration_s: f64, max_samples: usize, tolerance_s: f64) -> Self {
        let last = max_samples.max(2) - 1;
        Self {
            spacing_s: duration_s / last as f64,
            next: 0,
            last,
            tolerance_s,
            samples: Vec::with_capacity(last + 1),
        }
    }

    fn grid_s(&self, k: usize) -> f64 {
        k as f64 * self.spacing_s
    }

    /// Whether a grid time before `t_s` is still to be sampled.
    fn wants_sample_before(&self, t_s: f64) -> bool {
        self.next < self.last && self.grid_s(self.next) < t_s - self.tolerance_s
    }

    /// The next grid time still wanted if it falls strictly inside `(t0_s, t1_s)`.
    fn next_grid_time_inside(&self, t0_s: f64, t1_s: f64) -> Option<f64> {
        let t_s = self.grid_s(self.next);
        (self.next < self.last && t_s > t0_s + self.tolerance_s && t_s < t1_s - self.tolerance_s)
            .then_some(t_s)
    }

    /// The state at `t_s`: kept if it is at or past the next grid time. A time within the
    /// tolerance of a grid time is reported as that grid time, so a CSV reads 45, not
    /// 44.99999999999999.
    fn offer(&mut self, t_s: f64, x: &StateVector, earth: &EarthAtLatitude) {
        if self.next >= self.last || t_s < self.grid_s(self.next) - self.tolerance_s {
            return;
        }
        let on_grid = (t_s / self.spacing_s).round();
        let t_s =
            if self.spacing_s > 0.0 && (t_s - on_grid * self.spacing_s).abs() <= self.tolerance_s {
                on_grid * self.spacing_s
            } else {
                t_s
            };
        self.samples.push(NavSample::new(t_s, x, earth));
        while self.next < self.last && self.grid_s(self.next) <= t_s + self.tolerance_s {
            self.next += 1;
        }
    }

    /// The samples, ending with the run's end state at the run's own end time.
    fn finish(mut self, final_sample: NavSample) -> Vec<NavSample> {
        match self.samples.last_mut() {
            Some(last) if last.t_s >= final_sample.t_s - self.tolerance_s => *last = final_sample,
            _ => self.samples.push(final_sample),
        }
        self.samples
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sinusoid_zeros_are_zeros_and_none_is_missed() {
        let (c0, c1, c2) = (0.3, -0.7, 0.5);
        let f = |x: f64| c0 + c1 * x.sin() + c2 * x.cos();
        let zeros = sinusoid_zeros(c0, c1, c2, -10.0, 10.0);
        for &x in &zeros {
            assert!(f(x).abs() < 1e-12, "f({x}) = {}", f(x));
        }
        // Count the sign changes on a fine grid.
        let n = 200_000;
        let changes = (0..n)
            .filter(|&i| {
                let a = -10.0 + 20.0 * i as f64 / n as f64;
                let b = -10.0 + 20.0 * (i + 1) as f64 / n as f64;
                f(a).signum() != f(b).signum()
            })
            .count();
        assert_eq!(zeros.len(), changes);
        assert!(sinusoid_zeros(2.0, 1.0, 1.0, -10.0, 10.0).is_empty());
    }
}
