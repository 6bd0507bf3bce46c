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
//! **Integration.** Classical Runge-Kutta on the attitude quaternion, velocity and position, at
//! the update rate (100 Hz by default), with the sensor outputs evaluated exactly at the nodes:
//! its error per step is of fifth order in the turned angle (about 1e-17 rad at 10 deg/s and
//! 100 Hz), far below what a coning or sculling algorithm of real increments leaves. Steps never
//! straddle a scheme step's boundary, a ramped turn's corner (where the gimbal's acceleration
//! jumps) or a course change's start or end (where the rates jump), and at such a boundary the
//! rate of the side the step lies on is used.

use super::attitude::GimbalState;
use super::earth::{EarthAtLatitude, EarthModel, EARTH_RATE_RAD_S};
use super::navigation::NavErrorState;
use super::sensor_errors::{AccelErrors, GyroErrors};
use super::simulation::{NavSample, SimulationInput};
use super::vehicle::{Side, VehicleMotion};
use nalgebra::{Matrix3, Quaternion, Rotation3, SVector, UnitQuaternion, Vector2, Vector3};

/// The update rate the command line and the app use, Hz.
pub const DEFAULT_UPDATE_RATE_HZ: f64 = 100.0;

/// The integrated state: attitude quaternion `[w, i, j, k]` (body to computed navigation
/// frame), `v_E`, `v_N`, latitude, longitude, and the accumulated angle `int eps^n dt` (E, N, U).
type State = SVector<f64, 11>;

const Q: usize = 0;
const V: usize = 4;
const LAT: usize = 6;
const LON: usize = 7;
const ACC: usize = 8;

/// What the sensors read at one instant, and the truth the errors are measured against.
#[derive(Clone, Copy, Debug)]
struct Reading {
    /// Sensed `w_ib^b` (true plus error), rad/s.
    w_ib_b: Vector3<f64>,
    /// Sensed `f^b`, m/s^2.
    f_b: Vector3<f64>,
    /// The true drift `eps^n = C_b^n dw^b`, rad/s (for the accumulated angle).
    eps_n: Vector3<f64>,
}

/// The true IMU and its sensors.
struct Truth {
    scheme: super::scheme::Scheme,
    vehicle: VehicleMotion,
    m: Matrix3<f64>,
    gyro: GyroErrors,
    accel: AccelErrors,
    /// `dK_g + dC` and `dK_a + dA`, computed once.
    gyro_linear: Matrix3<f64>,
    accel_linear: Matrix3<f64>,
    w_ie_n: Vector3<f64>,
    f_n: Vector3<f64>,
}

impl Truth {
    fn new(input: &SimulationInput) -> Self {
        let earth = input.earth();
        Self {
            scheme: input.scheme.clone(),
            vehicle: input.vehicle.clone(),
            m: input.imu.initial_attitude_m(),
            gyro: input.gyro,
            accel: input.accel,
            gyro_linear: input.gyro.linear_matrix(),
            accel_linear: input.accel.linear_matrix(),
            w_ie_n: earth.w_ie_n(),
            f_n: earth.f_n(),
        }
    }

    fn gimbals(&self, at: &Segment, offset_s: f64) -> GimbalState {
        self.scheme
            .state_in_step(at.period_k, at.step_index, at.offset_in_step_s + offset_s)
    }

    /// `C_b^n` and the sensor readings `offset_s` into `at`, with the vehicle's rate from
    /// `side` where it jumps.
    fn reading(&self, at: &Segment, offset_s: f64, side: Side) -> (Matrix3<f64>, Reading) {
        let t_s = at.t0_s + offset_s;
        let motion = self
            .vehicle
            .imu_motion_from(&self.gimbals(at, offset_s), t_s, &self.m, side);
        let c_n_b = motion.c_b_n.transpose();
        let w_ib_b = c_n_b * (self.w_ie_n + motion.w_nb_n);
        let f_b = c_n_b * self.f_n;
        let dw_b = self.gyro.rate_error_b_with(&self.gyro_linear, &w_ib_b);
        let reading = Reading {
            w_ib_b: w_ib_b + dw_b,
            f_b: f_b + self.accel.force_error_b_with(&self.accel_linear, &f_b),
            eps_n: motion.c_b_n * dw_b,
        };
        (motion.c_b_n, reading)
    }
}

/// A stretch of the run inside one scheme step and between course-change boundaries, walked in
/// `steps` equal Runge-Kutta steps.
#[derive(Clone, Copy, Debug)]
struct Segment {
    period_k: f64,
    step_index: usize,
    /// Offset of the segment's start into its scheme step, s.
    offset_in_step_s: f64,
    /// Run time of the segment's start, s.
    t0_s: f64,
    length_s: f64,
    steps: usize,
    /// Steps done.
    done: usize,
}

/// The navigation computer's equations: the state's derivative for a reading, on the Earth at
/// the stage's own computed latitude. (Holding the step's first latitude for the whole step is
/// a first-order error: it moved the 72 h position error by 1e-5 of itself.)
fn derivative(x: &State, reading: &Reading, model: EarthModel) -> State {
    let q = Quaternion::new(x[Q], x[Q + 1], x[Q + 2], x[Q + 3]);
    let (v_e, v_n, lat) = (x[V], x[V + 1], x[LAT]);
    let earth = &model.at_latitude(lat);
    let (sin_l, cos_l) = lat.sin_cos();
    let w_ie_n = Vector3::new(0.0, EARTH_RATE_RAD_S * cos_l, EARTH_RATE_RAD_S * sin_l);
    let w_en_n = Vector3::new(
        -v_n / earth.r_m_m,
        v_e / earth.r_n_m,
        v_e * sin_l / cos_l / earth.r_n_m,
    );
    let pure = |w: Vector3<f64>| Quaternion::from_parts(0.0, w);
    let q_dot = (q * pure(reading.w_ib_b) - pure(w_ie_n + w_en_n) * q) * 0.5;
    // A stage's quaternion is off unit by about (w h)^2: normalised, it is a rotation.
    let c_b_n = UnitQuaternion::new_normalize(q).to_rotation_matrix();
    let v = Vector3::new(v_e, v_n, 0.0);
    let a_n = c_b_n * reading.f_b - (2.0 * w_ie_n + w_en_n).cross(&v)
        + Vector3::new(0.0, 0.0, -earth.g_mps2);
    let mut dx = State::zeros();
    dx.fixed_rows_mut::<4>(Q)
        .copy_from(&q_dot.coords.xyzw_to_wxyz());
    dx[V] = a_n.x;
    dx[V + 1] = a_n.y;
    dx[LAT] = v_n / earth.r_m_m;
    dx[LON] = v_e / (earth.r_n_m * cos_l);
    dx.fixed_rows_mut::<3>(ACC).copy_from(&reading.eps_n);
    dx
}

/// `[i, j, k, w]` (nalgebra's storage) as `[w, i, j, k]`.
trait WxyzOrder {
    fn xyzw_to_wxyz(&self) -> nalgebra::Vector4<f64>;
}

impl WxyzOrder for nalgebra::Vector4<f64> {
    fn xyzw_to_wxyz(&self) -> nalgebra::Vector4<f64> {
        nalgebra::Vector4::new(self[3], self[0], self[1], self[2])
    }
}

fn quaternion_of(x: &State) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(x[Q], x[Q + 1], x[Q + 2], x[Q + 3]))
}

/// An exact run part way through: walked in slices like the linear model's
/// [`super::simulation::Propagation`], so the app can draw its progress.
pub struct ExactRun {
    truth: Truth,
    model: EarthModel,
    earth: EarthAtLatitude,
    rate_hz: f64,
    duration_s: f64,
    x: State,
    /// The true attitude at the walk's time.
    c_true: Matrix3<f64>,
    t_s: f64,
    segment: Option<Segment>,
    /// The reading at the walk's time inside the current segment (the next step's first), if
    /// known.
    carried: Option<Reading>,
    /// The next scheme step to cut into segments: (period, step index).
    next_step: (usize, usize),
    spacing_s: f64,
    samples: Vec<NavSample>,
    max_samples: usize,
    done: bool,
}

impl ExactRun {
    /// The run of `input` at its start, updated at `rate_hz` (at least one step per scheme step
    /// and course-change stretch), with about `max_samples` samples.
    pub fn new(input: &SimulationInput, rate_hz: f64, max_samples: usize) -> Self {
        let truth = Truth::new(input);
        let earth = input.earth();
        let start = Segment {
            period_k: 0.0,
            step_index: 0,
            offset_in_step_s: 0.0,
            t0_s: 0.0,
            length_s: 0.0,
            steps: 0,
            done: 0,
        };
        let (c_true, _) = truth.reading(&start, 0.0, Side::After);
        let init = &input.initial_state;
        // The computed attitude of an initial misalignment: C(computed) = exp(-[phi x]) C(true).
        let c_computed = Rotation3::new(-init.phi_n) * Rotation3::from_matrix_unchecked(c_true);
        let q = UnitQuaternion::from_rotation_matrix(&c_computed);
        let mut x = State::zeros();
        x.fixed_rows_mut::<4>(Q).copy_from(&q.coords.xyzw_to_wxyz());
        x[V] = init.dv_n.x;
        x[V + 1] = init.dv_n.y;
        x[LAT] = input.latitude_rad + init.dlat_rad;
        x[LON] = init.dlon_rad;
        x.fixed_rows_mut::<3>(ACC).copy_from(&init.eps_integral_n);
        let duration_s = input.duration_s.max(0.0);
        let max_samples = max_samples.max(2);
        let mut run = Self {
            truth,
            model: input.earth_model,
            earth,
            rate_hz: if rate_hz.is_finite() && rate_hz > 0.0 {
                rate_hz
            } else {
                DEFAULT_UPDATE_RATE_HZ
            },
            duration_s,
            x,
            c_true,
            t_s: 0.0,
            segment: None,
            carried: None,
            next_step: (0, 0),
            spacing_s: duration_s / (max_samples - 1) as f64,
            samples: Vec::with_capacity(max_samples),
            max_samples,
            done: duration_s <= 0.0,
        };
        run.offer_sample();
        run
    }

    /// Whether the walk has reached the run's end.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// How far the walk is, from 0 to 1.
    pub fn fraction_done(&self) -> f64 {
        if self.done || self.duration_s <= 0.0 {
            return 1.0;
        }
        (self.t_s / self.duration_s).clamp(0.0, 1.0)
    }

    /// The navigation samples taken so far, in time order: what a caller can draw of a run part
    /// way through.
    pub fn samples_so_far(&self) -> &[NavSample] {
        &self.samples
    }

    /// Walks about `work` Runge-Kutta steps (or to the run's end); returns [`Self::is_done`].
    pub fn advance(&mut self, work: usize) -> bool {
        let mut left = work;
        while !self.done && left > 0 {
            let Some(mut segment) = self.segment.take().or_else(|| self.next_segment()) else {
                self.done = true;
                break;
            };
            while segment.done < segment.steps && left > 0 {
                self.rk4_step(&segment);
                segment.done += 1;
                left -= 1;
                self.offer_sample();
            }
            if segment.done < segment.steps {
                self.segment = Some(segment);
            }
        }
        self.done
    }

    /// Walks what is left and gives the samples (the last at the run's end).
    pub fn finish(mut self) -> Vec<NavSample> {
        while !self.advance(usize::MAX) {}
        let last = self.sample();
        match self.samples.last_mut() {
            Some(s) if (s.t_s - last.t_s).abs() <= 1e-9 * self.duration_s.max(1.0) => *s = last,
            _ => self.samples.push(last),
        }
        self.samples
    }

    /// The next stretch to walk: the rest of the current scheme step up to the next course
    /// change boundary or the run's end; `None` past the end.
    fn next_segment(&mut self) -> Option<Segment> {
        let scheme = &self.truth.scheme;
        let (k, i) = self.next_step;
        let step_start_s = k as f64 * scheme.period_s() + scheme.step_starts_s()[i];
        let step = &scheme.steps()[i];
        let step_end_s = step_start_s + step.duration_s();
        let t0_s = self.t_s;
        if t0_s >= self.duration_s - 1e-9 * self.duration_s {
            return None;
        }
        // A ramped turn's corners (its acceleration jumps) end a segment as a step's end does.
        let min_gap_s = 1e-9 * step.duration_s();
        let corner_s = step
            .stretches()
            .iter()
            .skip(1)
            .map(|stretch| step_start_s + stretch.start_s)
            .find(|&c| c > t0_s + min_gap_s)
            .unwrap_or(step_end_s);
        let jumps = self.truth.vehicle.rate_jumps_inside(t0_s, corner_s);
        let end_s = jumps
            .first()
            .copied()
            .unwrap_or(corner_s)
            .min(self.duration_s);
        if end_s >= step_end_s || end_s >= self.duration_s {
            self.next_step = if i + 1 < scheme.steps().len() {
                (k, i + 1)
            } else {
                (k + 1, 0)
            };
        }
        let length_s = (end_s - t0_s).max(0.0);
        Some(Segment {
            period_k: k as f64,
            step_index: i,
            offset_in_step_s: t0_s - step_start_s,
            t0_s,
            length_s,
            steps: ((length_s * self.rate_hz).ceil() as usize).max(1),
            done: 0,
        })
    }

    /// One classical Runge-Kutta step of the segment.
    fn rk4_step(&mut self, segment: &Segment) {
        let h = segment.length_s / segment.steps as f64;
        let s0 = segment.done as f64 * h;
        let last = segment.done + 1 == segment.steps;
        // The first step of a segment reads its start from the segment's side of a jump; inside
        // a segment a step starts where the last ended, whose reading is carried over.
        let r0 = match self.carried.take() {
            Some(r) if segment.done > 0 => r,
            _ => self.truth.reading(segment, s0, Side::After).1,
        };
        let (_, r_mid) = self.truth.reading(segment, s0 + 0.5 * h, Side::After);
        let end_s = if last { segment.length_s } else { s0 + h };
        let (c_end, r1) = self.truth.reading(segment, end_s, Side::Before);
        let earth = self.model;
        let x = &self.x;
        let k1 = derivative(x, &r0, earth);
        let k2 = derivative(&(x + k1 * (0.5 * h)), &r_mid, earth);
        let k3 = derivative(&(x + k2 * (0.5 * h)), &r_mid, earth);
        let k4 = derivative(&(x + k3 * h), &r1, earth);
        self.carried = (!last).then_some(r1);
        self.x += (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
        let q = quaternion_of(&self.x);
        self.x
            .fixed_rows_mut::<4>(Q)
            .copy_from(&q.coords.xyzw_to_wxyz());
        self.c_true = c_end;
        self.t_s = segment.t0_s + end_s;
    }

    /// The navigation error now.
    fn sample(&self) -> NavSample {
        let c_computed = quaternion_of(&self.x).to_rotation_matrix();
        let c_err = Rotation3::from_matrix_unchecked(self.c_true) * c_computed.inverse();
        let state = NavErrorState {
            phi_n: c_err.scaled_axis(),
            dv_n: Vector2::new(self.x[V], self.x[V + 1]),
            dlat_rad: self.x[LAT] - self.earth.latitude_rad,
            dlon_rad: self.x[LON],
            eps_integral_n: self.x.fixed_rows::<3>(ACC).into_owned(),
        };
        NavSample {
            t_s: self.t_s,
            state,
            position_error_m: state.position_error_m(&self.earth),
        }
    }

    /// Keeps a sample where the walk has passed the next grid time.
    fn offer_sample(&mut self) {
        let next = self.samples.len();
        if next + 1 >= self.max_samples {
            return;
        }
        if self.t_s >= next as f64 * self.spacing_s - 1e-9 * self.spacing_s {
            self.samples.push(self.sample());
        }
    }
}

/// The exact run of `input` at `rate_hz`: about `max_samples` samples, the last at the end.
pub fn simulate_exact(input: &SimulationInput, rate_hz: f64, max_samples: usize) -> Vec<NavSample> {
    ExactRun::new(input, rate_hz, max_samples).finish()
}
