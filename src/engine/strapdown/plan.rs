//! What the exact run's sensors read, step by step: the truth (the IMU on its gimbals on the
//! vehicle, and its sensors' errors), and the plan of Runge-Kutta steps that never straddle a
//! boundary where a rate jumps. The plan does not depend on what the navigation computer
//! integrates, so it can be made ahead, on another core ([`super::ExactRun::advance`]).

use crate::engine::attitude::GimbalState;
use crate::engine::sensor_errors::{AccelErrors, GyroErrors};
use crate::engine::simulation::SimulationInput;
use crate::engine::vehicle::{Side, VehicleMotion};
use nalgebra::{Matrix3, Vector3};

/// What the sensors read at one instant, and the truth the errors are measured against.
#[derive(Clone, Copy, Debug)]
pub(super) struct Reading {
    /// Sensed `w_ib^b` (true plus error), rad/s.
    pub(super) w_ib_b: Vector3<f64>,
    /// Sensed `f^b`, m/s^2.
    pub(super) f_b: Vector3<f64>,
    /// The true drift `eps^n = C_b^n dw^b`, rad/s (for the accumulated angle).
    pub(super) eps_n: Vector3<f64>,
}

/// The true IMU and its sensors.
struct Truth {
    scheme: crate::engine::scheme::Scheme,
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

/// One planned Runge-Kutta step: its length and the sensor readings at its start, middle and
/// end, with the true attitude at its end.
#[derive(Clone, Copy, Debug)]
pub(super) struct PlannedStep {
    pub(super) h_s: f64,
    pub(super) start: Reading,
    pub(super) middle: Reading,
    pub(super) end: Reading,
    /// The true `C_b^n` at the step's end.
    pub(super) c_b_n_end: Matrix3<f64>,
    /// Run time at the step's end, s.
    pub(super) t_end_s: f64,
}

/// The run cut into Runge-Kutta steps, with their readings, as far as planned.
pub(super) struct Planner {
    truth: Truth,
    rate_hz: f64,
    duration_s: f64,
    /// Run time planned to, s.
    t_s: f64,
    segment: Option<Segment>,
    /// The reading at the planned time inside the current segment (the next step's start).
    carried: Option<Reading>,
    /// The next scheme step to cut into segments: (period, step index).
    next_step: (usize, usize),
    done: bool,
}

impl Planner {
    /// The plan of `input`'s first `duration_s` at `rate_hz` (at least one step per scheme
    /// step and course-change stretch).
    pub(super) fn new(input: &SimulationInput, rate_hz: f64, duration_s: f64) -> Self {
        Self {
            truth: Truth::new(input),
            rate_hz,
            duration_s,
            t_s: 0.0,
            segment: None,
            carried: None,
            next_step: (0, 0),
            done: duration_s <= 0.0,
        }
    }

    /// The true `C_b^n` at the run's start.
    pub(super) fn initial_attitude(&self) -> Matrix3<f64> {
        let start = Segment {
            period_k: 0.0,
            step_index: 0,
            offset_in_step_s: 0.0,
            t0_s: 0.0,
            length_s: 0.0,
            steps: 0,
            done: 0,
        };
        self.truth.reading(&start, 0.0, Side::After).0
    }

    /// Whether the plan has reached the run's end.
    pub(super) fn is_done(&self) -> bool {
        self.done
    }

    /// Plans up to `steps` more steps into `out` (fewer where the run ends).
    pub(super) fn plan(&mut self, steps: usize, out: &mut Vec<PlannedStep>) {
        let mut left = steps;
        while !self.done && left > 0 {
            let Some(mut segment) = self.segment.take().or_else(|| self.next_segment()) else {
                self.done = true;
                break;
            };
            while segment.done < segment.steps && left > 0 {
                out.push(self.step(&segment));
                segment.done += 1;
                left -= 1;
            }
            if segment.done < segment.steps {
                self.segment = Some(segment);
            }
        }
    }

    /// The readings of the segment's next step.
    fn step(&mut self, segment: &Segment) -> PlannedStep {
        let h_s = segment.length_s / segment.steps as f64;
        let s0 = segment.done as f64 * h_s;
        let last = segment.done + 1 == segment.steps;
        // The first step of a segment reads its start from the segment's side of a jump; inside
        // a segment a step starts where the last ended, whose reading is carried over.
        let start = match self.carried.take() {
            Some(r) if segment.done > 0 => r,
            _ => self.truth.reading(segment, s0, Side::After).1,
        };
        let (_, middle) = self.truth.reading(segment, s0 + 0.5 * h_s, Side::After);
        let end_s = if last { segment.length_s } else { s0 + h_s };
        let (c_b_n_end, end) = self.truth.reading(segment, end_s, Side::Before);
        self.carried = (!last).then_some(end);
        self.t_s = segment.t0_s + end_s;
        PlannedStep {
            h_s,
            start,
            middle,
            end,
            c_b_n_end,
            t_end_s: self.t_s,
        }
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
}
