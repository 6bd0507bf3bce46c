//! The exact reference beside the linear model (`docs/model.md`, "The exact strapdown"): the
//! full nonlinear strapdown mechanisation of the same moving IMU, fed by its exact sensor
//! outputs corrupted by the same error model.
//!
//! The truth is the IMU of [`SimulationInput`] at its fixed site: attitude `C_b^n(t)` (gimbals
//! on the vehicle), `w_ib^b = C_n^b (w_ie^n + w_nb^n)` and `f^b = C_n^b [0, 0, g]`. The sensors
//! read `w + dw^b(w)` and `f + df^b(f)` (the whole budget of [`super::sensor_errors`]). The
//! navigation computer integrates, on the Earth model of the scenario, with the height held (as
//! the linear model holds `dv_U = 0`):
//!
//! ```text
//! C'  = C [w_ib^b x] - [w_in^n x] C,     w_in^n = w_ie^n(L) + [-v_N / R_M, v_E / R_N, v_E tan L / R_N]
//! v'  = C f^b - (2 w_ie^n + w_en^n) x v + [0, 0, -g(L)]       (E and N; v_U = 0)
//! L'  = v_N / R_M(L),   lambda' = v_E / (R_N(L) cos L)
//! ```
//!
//! The errors are then exact: `phi` is the rotation vector of `C_b^n(true) C_b^n(computed)^T`
//! (the linear model's `C(computed) = (I - [phi x]) C(true)` to first order), `dv = v`,
//! `dL = L - L0`, `dlambda = lambda`.
//!
//! **Integration.** A strapdown computer's update by increments ([`increments`]), at the
//! update rate (100 Hz by default): each step the IMU gives its angle and velocity increments
//! over the step's two halves, and the computer turns the attitude once by the two-sample
//! coning-corrected rotation vector and adds the sculling- and rotation-corrected velocity
//! increment, with the Earth and transport rates and the Coriolis term at the step's middle
//! ([`mechanisation`]); fourth order in the step. Steps never straddle a scheme step's
//! boundary, a ramped turn's corner (where the gimbal's acceleration jumps) or a course
//! change's start or end (where the rates jump), and at such a boundary the rate of the side
//! the step lies on is used.
//!
//! **Speed.** The increments (and their coning and sculling terms) do not depend on what is
//! integrated, so natively one core plans them ([`plan`]) while the other integrates
//! ([`mechanisation`]), a batch of [`BATCH_STEPS`] ahead; on the web, which has no threads, one
//! follows the other. The numbers are the same either way, to the bit. While a gimbal turns
//! steadily on a still vehicle the increments are in closed form, the gimbal angle by
//! recurrence ([`turning`]); elsewhere the sensors are read at each step's start, quarters,
//! middle and end, and the step is two updates of half its length. The latitude's sine and
//! cosine and the radii are taken about once in 64 m of latitude error, a Taylor series about
//! them in between ([`mechanisation`]'s `StepEarth`).

mod increments;
mod mechanisation;
mod plan;
mod turning;

use super::earth::EarthAtLatitude;
use super::navigation::NavErrorState;
use super::simulation::{NavSample, SimulationInput};
use increments::PlannedStep;
use mechanisation::{attitude_of, update, LocalEarth, State};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector2};
use plan::Planner;

/// The update rate the command line and the app use, Hz.
pub const DEFAULT_UPDATE_RATE_HZ: f64 = 100.0;

/// Steps planned ahead at a time: large enough that handing a batch from core to core costs
/// nothing beside it (about 2 ms of readings), small enough to stay in the cache (1.5 MB).
pub const BATCH_STEPS: usize = 4096;

/// An exact run part way through: walked in slices like the linear model's
/// [`super::simulation::Propagation`], so the app can draw its progress.
pub struct ExactRun {
    planner: Planner,
    navigator: Navigator,
}

/// The navigation computer's state, and the errors it is sampled for.
struct Navigator {
    local_earth: LocalEarth,
    earth: EarthAtLatitude,
    duration_s: f64,
    x: State,
    /// The true attitude at the walk's time.
    c_true: Matrix3<f64>,
    t_s: f64,
    samples: Vec<NavSample>,
}

impl ExactRun {
    /// The run of `input` at its start, updated at `rate_hz` (at least one step per scheme step
    /// and course-change stretch), with about `max_samples` samples.
    pub fn new(input: &SimulationInput, rate_hz: f64, max_samples: usize) -> Self {
        let rate_hz = if rate_hz.is_finite() && rate_hz > 0.0 {
            rate_hz
        } else {
            DEFAULT_UPDATE_RATE_HZ
        };
        let duration_s = input.duration_s.max(0.0);
        let max_samples = max_samples.max(2);
        let planner = Planner::new(input, rate_hz, duration_s, max_samples);
        let c_true = planner.initial_attitude();
        let init = &input.initial_state;
        // The computed attitude of an initial misalignment: C(computed) = exp(-[phi x]) C(true).
        let c_computed = Rotation3::new(-init.phi_n) * Rotation3::from_matrix_unchecked(c_true);
        let x = State {
            q_b_n: UnitQuaternion::from_rotation_matrix(&c_computed).into_inner(),
            v_en_mps: Vector2::new(init.dv_n.x, init.dv_n.y),
            latitude_rad: input.latitude_rad + init.dlat_rad,
            longitude_rad: init.dlon_rad,
            acc_n_rad: init.eps_integral_n,
            dv_dt_en_mps2: Vector2::zeros(),
        };
        let mut navigator = Navigator {
            local_earth: LocalEarth::new(input.earth_model, x.latitude_rad),
            earth: input.earth(),
            duration_s,
            x,
            c_true,
            t_s: 0.0,
            samples: Vec::with_capacity(max_samples),
        };
        navigator.samples.push(navigator.sample());
        Self { planner, navigator }
    }

    /// Whether the walk has reached the run's end.
    pub fn is_done(&self) -> bool {
        self.planner.is_done()
    }

    /// How far the walk is, from 0 to 1.
    pub fn fraction_done(&self) -> f64 {
        let duration_s = self.navigator.duration_s;
        if self.is_done() || duration_s <= 0.0 {
            return 1.0;
        }
        (self.navigator.t_s / duration_s).clamp(0.0, 1.0)
    }

    /// The navigation samples taken so far, in time order: what a caller can draw of a run part
    /// way through.
    pub fn samples_so_far(&self) -> &[NavSample] {
        &self.navigator.samples
    }

    /// Walks about `work` update steps (or to the run's end); returns [`Self::is_done`].
    pub fn advance(&mut self, work: usize) -> bool {
        walk(&mut self.planner, &mut self.navigator, work);
        self.is_done()
    }

    /// Walks what is left and gives the samples (the last at the run's end).
    pub fn finish(mut self) -> Vec<NavSample> {
        while !self.advance(usize::MAX) {}
        let navigator = self.navigator;
        let last = navigator.sample();
        let mut samples = navigator.samples;
        match samples.last_mut() {
            Some(s) if (s.t_s - last.t_s).abs() <= 1e-9 * navigator.duration_s.max(1.0) => {
                *s = last
            }
            _ => samples.push(last),
        }
        samples
    }
}

/// Plans and integrates `work` steps, one batch at a time, on this core.
fn walk_here(planner: &mut Planner, navigator: &mut Navigator, work: usize) {
    let mut batch = Vec::with_capacity(work.min(BATCH_STEPS));
    let mut left = work;
    while left > 0 && !planner.is_done() {
        batch.clear();
        let n = left.min(BATCH_STEPS);
        planner.plan(n, &mut batch);
        navigator.walk(&batch);
        left -= n;
    }
}

/// Plans and integrates `work` steps: natively, a long walk plans on another core a batch
/// ahead of the integration (the same numbers as [`walk_here`]).
#[cfg(not(target_arch = "wasm32"))]
fn walk(planner: &mut Planner, navigator: &mut Navigator, work: usize) {
    use std::sync::mpsc;
    if work < 2 * BATCH_STEPS {
        return walk_here(planner, navigator, work);
    }
    let (full_tx, full_rx) = mpsc::sync_channel::<Vec<PlannedStep>>(1);
    let (empty_tx, empty_rx) = mpsc::channel::<Vec<PlannedStep>>();
    std::thread::scope(|scope| {
        scope.spawn(move || {
            let mut left = work;
            while left > 0 && !planner.is_done() {
                let mut batch = empty_rx
                    .try_recv()
                    .unwrap_or_else(|_| Vec::with_capacity(BATCH_STEPS));
                batch.clear();
                let n = left.min(BATCH_STEPS);
                planner.plan(n, &mut batch);
                left -= n;
                if full_tx.send(batch).is_err() {
                    break;
                }
            }
        });
        for batch in full_rx {
            navigator.walk(&batch);
            // The planner may have stopped: a buffer it no longer takes is dropped.
            let _ = empty_tx.send(batch);
        }
    });
}

/// On the web there are no threads: [`walk_here`].
#[cfg(target_arch = "wasm32")]
fn walk(planner: &mut Planner, navigator: &mut Navigator, work: usize) {
    walk_here(planner, navigator, work)
}

impl Navigator {
    /// Integrates the planned steps, sampling the errors where the plan says.
    fn walk(&mut self, steps: &[PlannedStep]) {
        for step in steps {
            update(&mut self.x, step, &mut self.local_earth);
            self.t_s = step.t_end_s;
            if let Some(c_b_n) = &step.c_b_n_end {
                self.c_true = **c_b_n;
            }
            if step.sample {
                self.samples.push(self.sample());
            }
        }
    }
    /// The navigation error now.
    fn sample(&self) -> NavSample {
        let c_computed = attitude_of(&self.x).to_rotation_matrix();
        let c_err = Rotation3::from_matrix_unchecked(self.c_true) * c_computed.inverse();
        let state = NavErrorState {
            phi_n: c_err.scaled_axis(),
            dv_n: self.x.v_en_mps,
            dlat_rad: self.x.latitude_rad - self.earth.latitude_rad,
            dlon_rad: self.x.longitude_rad,
            eps_integral_n: self.x.acc_n_rad,
        };
        NavSample {
            t_s: self.t_s,
            state,
            position_error_m: state.position_error_m(&self.earth),
        }
    }
}

/// The exact run of `input` at `rate_hz`: about `max_samples` samples, the last at the end.
pub fn simulate_exact(input: &SimulationInput, rate_hz: f64, max_samples: usize) -> Vec<NavSample> {
    ExactRun::new(input, rate_hz, max_samples).finish()
}
/// Simpson's rule for `f` on `(t0, t1)` in `pieces` (even) parts: the tests' reference
/// integral of readings.
#[cfg(test)]
fn simpson(
    t0: f64,
    t1: f64,
    pieces: usize,
    f: impl Fn(f64) -> nalgebra::Vector3<f64>,
) -> nalgebra::Vector3<f64> {
    let d = (t1 - t0) / pieces as f64;
    (0..=pieces).fold(nalgebra::Vector3::zeros(), |acc, i| {
        let weight = if i == 0 || i == pieces {
            1.0
        } else {
            2.0 + 2.0 * (i % 2) as f64
        };
        acc + f(t0 + i as f64 * d) * (weight * d / 3.0)
    })
}
