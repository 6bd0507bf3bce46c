//! What the exact run's IMU gives, step by step: the truth (the IMU on its gimbals on the
//! vehicle, and its sensors' errors), and the plan of update steps that never straddle a
//! boundary where a rate jumps, with each step's sensor increments and their coning and
//! sculling corrections ([`super::increments`]). The plan does not depend on what the
//! navigation computer integrates, so it can be made ahead, on another core
//! ([`super::ExactRun::advance`]).

use super::increments::{BodyStep, HalfIncrements, Planned, PlannedStep};
use super::turning::{SteadyFrame, SteadySensors, SteadyTurn};
use crate::engine::attitude::{rot_x, rot_z, GimbalState};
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
pub(super) struct Truth {
    scheme: crate::engine::scheme::Scheme,
    vehicle: VehicleMotion,
    m: Matrix3<f64>,
    pub(super) gyro: GyroErrors,
    pub(super) accel: AccelErrors,
    /// `dK_g + dC` and `dK_a + dA`, computed once.
    pub(super) gyro_linear: Matrix3<f64>,
    pub(super) accel_linear: Matrix3<f64>,
    pub(super) w_ie_n: Vector3<f64>,
    pub(super) f_n: Vector3<f64>,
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

    /// The sensors of a steady turn ([`SteadyTurn::of`]).
    pub(super) fn steady_sensors(&self) -> SteadySensors {
        SteadySensors {
            gyro_linear: self.gyro_linear,
            accel_linear: self.accel_linear,
            gyro_bias_rad_s: self.gyro.bias_rad_s,
            accel_bias_mps2: self.accel.bias_mps2,
            w_ie_n: self.w_ie_n,
            f_n: self.f_n,
        }
    }

    /// `C_b^n = A Rz(theta0 + w t) B` over `at` if one gimbal turns steadily there (or none
    /// does) on a still vehicle, and the gyros have no asymmetry ([`SteadyTurn`]); else `None`.
    pub(super) fn steady_frame(&self, at: &Segment) -> Option<SteadyFrame> {
        if self.vehicle.is_moving() || self.gyro.has_asymmetry() {
            return None;
        }
        let start = self.gimbals(at, 0.0);
        let end = self.gimbals(at, at.length_s);
        let (outer_w, inner_w) = (start.outer_rate_rad_s, start.inner_rate_rad_s);
        if outer_w != end.outer_rate_rad_s || inner_w != end.inner_rate_rad_s {
            return None;
        }
        let (c_v_n, g) = if self.vehicle.is_paper_case() {
            (Matrix3::identity(), start)
        } else {
            let vehicle = self.vehicle.state_from(at.t0_s, Side::After);
            (
                vehicle.c_v_n,
                self.vehicle.gimbals_on_deck(&start, &vehicle),
            )
        };
        let (alpha, beta) = (g.angles.outer_rad, g.angles.inner_rad);
        if inner_w == 0.0 {
            return Some(SteadyFrame {
                a_n: c_v_n,
                b_b: rot_x(beta) * self.m,
                theta0_rad: alpha,
                rate_rad_s: g.outer_rate_rad_s,
            });
        }
        if g.outer_rate_rad_s != 0.0 {
            return None;
        }
        // The cyclic permutation taking z to x: Rx(beta) = P Rz(beta) P^T.
        #[rustfmt::skip]
        let p = Matrix3::new(
            0.0, 0.0, 1.0,
            1.0, 0.0, 0.0,
            0.0, 1.0, 0.0,
        );
        Some(SteadyFrame {
            a_n: c_v_n * rot_z(alpha) * p,
            b_b: p.transpose() * self.m,
            theta0_rad: beta,
            rate_rad_s: inner_w,
        })
    }
}

/// A stretch of the run inside one scheme step and between course-change boundaries, walked in
/// `steps` equal update steps.
#[derive(Clone, Debug)]
pub(super) struct Segment {
    period_k: f64,
    step_index: usize,
    /// Offset of the segment's start into its scheme step, s.
    offset_in_step_s: f64,
    /// Run time of the segment's start, s.
    t0_s: f64,
    pub(super) length_s: f64,
    steps: usize,
    /// Steps done.
    done: usize,
    /// The closed-form sensors of a steady turn, where it is one.
    turn: Option<SteadyTurn>,
}

/// The run cut into update steps, with their increments, as far as planned.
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
    /// The sample grid ([`super::ExactRun::new`]): its spacing, its size, and the next sample
    /// (the first is the run's start).
    spacing_s: f64,
    max_samples: usize,
    next_sample: usize,
}

impl Planner {
    /// The plan of `input`'s first `duration_s` at `rate_hz` (at least one step per scheme
    /// step and course-change stretch), sampled on a grid of `max_samples` (at least 2).
    pub(super) fn new(
        input: &SimulationInput,
        rate_hz: f64,
        duration_s: f64,
        max_samples: usize,
    ) -> Self {
        Self {
            truth: Truth::new(input),
            rate_hz,
            duration_s,
            t_s: 0.0,
            segment: None,
            carried: None,
            next_step: (0, 0),
            done: duration_s <= 0.0,
            spacing_s: duration_s / (max_samples - 1) as f64,
            max_samples,
            next_sample: 1,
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
            turn: None,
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
                out.push(self.step(&mut segment));
                left -= 1;
            }
            if segment.done < segment.steps {
                self.segment = Some(segment);
            }
        }
    }

    /// Whether the navigation error is sampled at the planned time: the first step to pass
    /// the next grid time (the grid's last sample is the run's end, taken by
    /// [`super::ExactRun::finish`]).
    fn sample_due(&mut self) -> bool {
        let next = self.next_sample;
        let due = next + 1 < self.max_samples
            && self.t_s >= next as f64 * self.spacing_s - 1e-9 * self.spacing_s;
        if due {
            self.next_sample += 1;
        }
        due
    }

    /// The segment's next step.
    fn step(&mut self, segment: &mut Segment) -> PlannedStep {
        let h_s = segment.length_s / segment.steps as f64;
        let s0 = segment.done as f64 * h_s;
        let last = segment.done + 1 == segment.steps;
        let end_s = if last { segment.length_s } else { s0 + h_s };
        self.t_s = segment.t0_s + end_s;
        let sample = self.sample_due();
        let run_end = last && self.t_s >= self.duration_s - 1e-9 * self.duration_s;
        let wants_truth = sample || run_end;
        let (body, eps_n_dt, c_b_n_end) = match &mut segment.turn {
            Some(turn) => {
                // Every other step's coning and sculling terms are the navigation core's, whose
                // update is the lighter (about 330 instructions to the planner's 530).
                let lines = turn.step();
                let body = if segment.done % 2 == 1 {
                    Planned::Lines(lines)
                } else {
                    Planned::Motion(BodyStep::of(&lines.body_step()))
                };
                // The drift is summed over the steps, and handed on where it is sampled and
                // where the stretch ends.
                let eps_n_dt = if wants_truth || last {
                    turn.take_eps()
                } else {
                    Vector3::zeros()
                };
                (body, eps_n_dt, wants_truth.then(|| turn.attitude_at(end_s)))
            }
            None => {
                let (body, eps_n_dt, c_b_n_end) = self.read_step(segment, s0, end_s, h_s, last);
                (Planned::Motion(body), eps_n_dt, Some(c_b_n_end))
            }
        };
        segment.done += 1;
        PlannedStep {
            h_s,
            body,
            eps_n_dt,
            c_b_n_end: if wants_truth {
                c_b_n_end.map(Box::new)
            } else {
                None
            },
            sample,
            t_end_s: self.t_s,
        }
    }

    /// A step's motion from the sensors read at its start, its quarters, its middle and its
    /// end (the general path: any motion, any errors): two updates of half the step, each by
    /// the increments of its quarters ([`HalfIncrements::of_samples`]), so that the coning and
    /// sculling terms' fifth-order error, which a swaying, turning body makes 50 times that of
    /// a Runge-Kutta step on the same readings, is 16 times smaller. `int eps^n dt` by
    /// Simpson's rule on each half, and the true attitude at the end.
    fn read_step(
        &mut self,
        segment: &Segment,
        s0: f64,
        end_s: f64,
        h_s: f64,
        last: bool,
    ) -> (BodyStep, Vector3<f64>, Matrix3<f64>) {
        // The first step of a segment reads its start from the segment's side of a jump; inside
        // a segment a step starts where the last ended, whose reading is carried over.
        let start = match self.carried.take() {
            Some(r) if segment.done > 0 => r,
            _ => self.truth.reading(segment, s0, Side::After).1,
        };
        let read = |at: f64| self.truth.reading(segment, s0 + at * h_s, Side::After).1;
        let (first, middle, third) = (read(0.25), read(0.5), read(0.75));
        let (c_b_n_end, end) = self.truth.reading(segment, end_s, Side::Before);
        self.carried = (!last).then_some(end);
        let half = |r: [&Reading; 3]| {
            let increments = HalfIncrements::of_samples(
                0.5 * h_s,
                [&r[0].w_ib_b, &r[1].w_ib_b, &r[2].w_ib_b],
                [&r[0].f_b, &r[1].f_b, &r[2].f_b],
            );
            BodyStep::of(&increments.lines().body_step())
        };
        let body = half([&start, &first, &middle]).then(&half([&middle, &third, &end]));
        let eps = |r: [&Reading; 3]| r[0].eps_n + r[1].eps_n * 4.0 + r[2].eps_n;
        let eps_n_dt =
            (eps([&start, &first, &middle]) + eps([&middle, &third, &end])) * (h_s / 12.0);
        (body, eps_n_dt, c_b_n_end)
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
        let mut segment = Segment {
            period_k: k as f64,
            step_index: i,
            offset_in_step_s: t0_s - step_start_s,
            t0_s,
            length_s,
            steps: ((length_s * self.rate_hz).ceil() as usize).max(1),
            done: 0,
            turn: None,
        };
        // Where its gimbals turn steadily on a still vehicle and the gyros have no asymmetry
        // (whose `|w|` is not linear), the sensors in closed form.
        segment.turn = self.truth.steady_frame(&segment).map(|frame| {
            let h_s = segment.length_s / segment.steps as f64;
            SteadyTurn::of(frame, &self.truth.steady_sensors(), h_s)
        });
        Some(segment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::attitude::ImuMounting;
    use crate::engine::earth::EarthModel;
    use crate::engine::mounting::MountingAngles;
    use crate::engine::navigation::NavErrorState;
    use crate::engine::scheme::Scheme;

    /// Dual-axis-16 at rest, heading 0.5 rad (so `C_v^n` is no identity), with gyro and
    /// accelerometer bias, scale factor and mounting.
    fn at_rest() -> SimulationInput {
        let mut gyro = GyroErrors {
            bias_rad_s: Vector3::new(3e-8, -2e-8, 5e-8),
            scale_factor: Vector3::new(2e-5, -1e-5, 3e-5),
            ..GyroErrors::default()
        };
        gyro.mounting = MountingAngles::from_arcsec(10.0, -20.0, 15.0, 30.0, -12.0, 18.0);
        let accel = AccelErrors {
            bias_mps2: Vector3::new(5e-4, -3e-4, 2e-4),
            scale_factor: Vector3::new(4e-5, 1e-5, -2e-5),
            mounting: MountingAngles::from_arcsec(-8.0, 12.0, 5.0, -6.0, 9.0, -11.0),
        };
        SimulationInput {
            gyro,
            accel,
            imu: ImuMounting {
                heading_rad: 0.3,
                tilt_rad: 0.035,
                tilt_azimuth_rad: 0.5,
            },
            latitude_rad: 0.7,
            earth_model: EarthModel::Wgs84,
            scheme: Scheme::dual_axis_16(9f64.to_radians(), 30.0).expect("a valid scheme"),
            vehicle: VehicleMotion::at_rest(0.5),
            duration_s: 3600.0,
            initial_state: NavErrorState::default(),
        }
    }

    #[test]
    fn a_steady_turns_closed_form_is_the_integral_of_its_readings() {
        // The first six stretches (turns of either gimbal, and dwells) at 10 Hz: the lines
        // through the halves' increments and the drift's integral over three steps, in closed
        // form, against Simpson's rule on 64 readings a half step (exact to 1e-15 of them).
        let input = at_rest();
        let mut planner = Planner::new(&input, 10.0, input.duration_s, 10);
        for _ in 0..6 {
            let segment = planner.next_segment().expect("a stretch");
            let mut turn = segment.turn.clone().expect("a steady turn");
            let h_s = segment.length_s / segment.steps as f64;
            let truth = &planner.truth;
            let integral = |t0: f64, t1: f64, of: &dyn Fn(&Reading) -> Vector3<f64>| {
                super::super::simpson(t0, t1, 64, |t| {
                    of(&truth.reading(&segment, t, Side::After).1)
                })
            };
            let mut eps = Vector3::zeros();
            for j in 0..3 {
                let (t0, tm, t1) = (j as f64 * h_s, (j as f64 + 0.5) * h_s, (j + 1) as f64 * h_s);
                let halves = HalfIncrements {
                    d_theta_b: [
                        integral(t0, tm, &|r| r.w_ib_b),
                        integral(tm, t1, &|r| r.w_ib_b),
                    ],
                    d_v_b: [integral(t0, tm, &|r| r.f_b), integral(tm, t1, &|r| r.f_b)],
                };
                let (read, closed) = (halves.lines(), turn.step());
                // Each line against its closed form, on the scale of its pair's first.
                for (name, got, want, scale) in [
                    ("A", read.a_b, closed.a_b, read.a_b),
                    ("B", read.b_b, closed.b_b, read.a_b),
                    ("R", read.r_b, closed.r_b, read.r_b),
                    ("S", read.s_b, closed.s_b, read.r_b),
                ] {
                    let gap = (got - want).norm() / scale.norm();
                    assert!(gap < 1e-13, "{name} {got:?} {want:?}");
                }
                eps += integral(t0, t1, &|r| r.eps_n);
            }
            let closed = turn.take_eps();
            assert!(
                (eps - closed).norm() < 1e-11 * eps.norm(),
                "eps {eps:?} {closed:?}"
            );
            planner.t_s = segment.t0_s + segment.length_s;
        }
    }
}
