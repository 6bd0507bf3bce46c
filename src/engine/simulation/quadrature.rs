//! The forcing over a piece: Gauss-Legendre quadrature of `e^{A (h - s)} b(s)`, cut at the
//! forcing's kinks (the asymmetry's `|w|` at a body rate's zero, a course change's boundaries).

use super::*;
use crate::engine::attitude::GimbalState;
use crate::engine::piece_angles::{PieceAngles, SinCos};

/// Where in the run a quadrature interval starts: `offset_in_step_s` into step `step_index` of
/// period `period_k`.
#[derive(Clone, Copy, Debug)]
pub(super) struct StepTime {
    pub(super) period_k: f64,
    pub(super) step_index: usize,
    pub(super) offset_in_step_s: f64,
}

impl StepTime {
    pub(super) fn of(period_k: f64, piece: &Piece) -> Self {
        Self {
            period_k,
            step_index: piece.step_index,
            offset_in_step_s: piece.offset_in_step_s,
        }
    }

    /// The same step, `dt_s` later.
    pub(super) fn later(self, dt_s: f64) -> Self {
        Self {
            offset_in_step_s: self.offset_in_step_s + dt_s,
            ..self
        }
    }
}

/// The forcing of the error model over pieces: the scheme, the vehicle and the error sources.
pub(super) struct Quadrature {
    pub(super) scheme: Scheme,
    pub(super) vehicle: VehicleMotion,
    pub(super) sources: ErrorSources,
    /// The system matrix `A` of the error model.
    pub(super) a: StateMatrix,
    /// How the asymmetry's kinks are taken on a moving deck (`None` elsewhere).
    pub(super) rate_zeros: Option<RateZeroRule>,
}

impl Quadrature {
    /// The forcing of `sources` on `scheme` and `vehicle`, under the error model `a`.
    pub(super) fn new(
        scheme: Scheme,
        vehicle: VehicleMotion,
        sources: ErrorSources,
        a: StateMatrix,
    ) -> Self {
        let rate_zeros =
            (vehicle.is_moving() && sources.gyro.has_asymmetry()).then(|| RateZeroRule::new(&a));
        Self {
            scheme,
            vehicle,
            sources,
            a,
            rate_zeros,
        }
    }

    /// The run time of `at`, s (the vehicle's motion is a function of it).
    pub(super) fn run_time_s(&self, at: StepTime) -> f64 {
        run_time_in_step_s(
            &self.scheme,
            at.period_k,
            at.step_index,
            at.offset_in_step_s,
        )
    }

    /// The scheme's gimbals at `at`.
    fn gimbals(&self, at: StepTime) -> GimbalState {
        self.scheme
            .state_in_step(at.period_k, at.step_index, at.offset_in_step_s)
    }

    /// The IMU's attitude and rate at `at` (the rate from `side` of it), and its angular
    /// acceleration `d/dt w_nb^n`, for gimbals accelerating at `gimbal_accel_rad_s2` (outer,
    /// inner) there.
    /// The sines and cosines come from `trig`.
    pub(super) fn motion_and_acceleration(
        &self,
        at: StepTime,
        gimbal_accel_rad_s2: (f64, f64),
        side: Side,
        trig: &impl SinCos,
    ) -> (ImuMotion, Vector3<f64>) {
        self.vehicle.imu_motion_and_acceleration(
            &self.gimbals(at),
            gimbal_accel_rad_s2,
            self.run_time_s(at),
            &self.sources.m,
            side,
            trig,
        )
    }

    /// The bases of angle addition for the piece of `length_s` from `at`: the deck's angles at
    /// its middle ([`crate::engine::piece_angles`]).
    pub(super) fn piece_angles(&self, at: StepTime, length_s: f64) -> PieceAngles {
        let middle = at.later(0.5 * length_s);
        self.vehicle
            .piece_angles(&self.gimbals(middle), self.run_time_s(middle))
    }

    /// [`Self::motion`] on a vehicle that is not the paper's, the sines and cosines from `trig`.
    fn motion_with(&self, at: StepTime, trig: &impl SinCos) -> ImuMotion {
        self.vehicle.imu_motion_with(
            &self.gimbals(at),
            self.run_time_s(at),
            &self.sources.m,
            Side::After,
            trig,
        )
    }

    /// The gimbals' angular accelerations (outer, inner) over the `length_s` from `at`, rad/s^2:
    /// constant there, since a piece never straddles a ramp's corner, so the rates at its ends
    /// give them (0 but in a ramp).
    pub(super) fn gimbal_acceleration(&self, at: StepTime, length_s: f64) -> (f64, f64) {
        let (start, end) = (self.gimbals(at), self.gimbals(at.later(length_s)));
        (
            (end.outer_rate_rad_s - start.outer_rate_rad_s) / length_s,
            (end.inner_rate_rad_s - start.inner_rate_rad_s) / length_s,
        )
    }

    /// The IMU's attitude and rate at `at`.
    pub(super) fn motion(&self, at: StepTime) -> ImuMotion {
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
    pub(super) fn forced(&self, map: &IntervalMap, period_k: f64, piece: &Piece) -> StateVector {
        let at = StepTime::of(period_k, piece);
        if let Some(rule) = &self.rate_zeros {
            if !self.has_turn_cut(at, map.h_s) {
                return rule.forced(self, map, at);
            }
        }
        let cuts = self.kinks(at, map.h_s);
        if cuts.is_empty() {
            return self.smooth_forced(map, at);
        }
        if self.vehicle.is_moving() {
            // Kinks are frequent on a moving deck (here: a piece a course change cuts): no
            // interval maps for the parts.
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

    /// Whether a course change starts or ends, or passes one of its cuts, within `length_s`
    /// of `at` (the forcing's rate jumps there, so a piece's samples cannot be interpolated
    /// across it).
    pub(super) fn has_turn_cut(&self, at: StepTime, length_s: f64) -> bool {
        if self.vehicle.turns.is_empty() {
            return false;
        }
        let t0_s = self.run_time_s(at);
        let mut cuts = Vec::new();
        self.vehicle
            .turn_cuts_inside(t0_s, t0_s + length_s, &mut cuts);
        !cuts.is_empty()
    }

    /// Where the forcing has a kink within `length_s` of `at`, as offsets from `at`, sorted,
    /// strictly inside, none closer than a billionth of the interval to another or to an end.
    pub(super) fn kinks(&self, at: StepTime, length_s: f64) -> Vec<f64> {
        let mut cuts = if self.sources.gyro.has_asymmetry() {
            // A ramped turn's rate is no constant: its body rate has no closed form in time.
            let ramps = self.scheme.steps()[at.step_index].ramp().is_some();
            if self.vehicle.is_moving() || ramps {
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
    /// On a moving deck the nodes take their sines and cosines by angle addition from the
    /// piece's middle ([`crate::engine::piece_angles`]); at rest, as always.
    pub(super) fn smooth_forced(&self, map: &IntervalMap, at: StepTime) -> StateVector {
        if !self.vehicle.is_moving() {
            return self.smooth_forced_with(map, at, |at| self.motion(at));
        }
        let trig = self.piece_angles(at, map.h_s);
        self.smooth_forced_with(map, at, |at| self.motion_with(at, &trig))
    }

    /// [`Self::smooth_forced`] with the IMU's motion from `motion_at`.
    fn smooth_forced_with(
        &self,
        map: &IntervalMap,
        at: StepTime,
        motion_at: impl Fn(StepTime) -> ImuMotion,
    ) -> StateVector {
        let mut b = [StateVector::zeros(); NODES_PER_INTERVAL];
        for (bk, s) in b.iter_mut().zip(map.node_offsets_s) {
            let (eps, nabla) = self.sources.eps_and_nabla_n(&motion_at(at.later(s)));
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
    pub(super) fn rate_sign_changes(&self, at: StepTime, length_s: f64) -> Vec<f64> {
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

    /// Where a component of `w_ib^b` changes sign within `length_s` of `at` on a moving vehicle
    /// or in a ramped turn, where the body rate has no closed form: sampled at
    /// [`RATE_SCAN_POINTS`] even steps (a piece is at most a third of a sway period and 30 deg of
    /// gimbal travel, and within a ramp the gimbal rate is linear in time, so a component
    /// changes sign at most once between samples), each sign change then bracketed to rounding.
    pub(super) fn rate_sign_changes_numeric(&self, at: StepTime, length_s: f64) -> Vec<f64> {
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
pub(super) fn motion_in_step(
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
pub(super) fn run_time_in_step_s(
    scheme: &Scheme,
    period_k: f64,
    step_index: usize,
    offset_in_step_s: f64,
) -> f64 {
    period_k * scheme.period_s() + scheme.step_starts_s()[step_index] + offset_in_step_s
}

/// Samples of the body rate per piece on a moving vehicle, in the search for the asymmetry's
/// kinks.
pub(super) const RATE_SCAN_POINTS: usize = 16;

/// The zero of `f` between `lo` and `hi` (each `(t, f(t))`, of opposite signs), by the Illinois
/// variant of regula falsi: superlinear on a smooth function, and never leaves the bracket.
pub(super) fn bracketed_zero(f: impl Fn(f64) -> f64, lo: (f64, f64), hi: (f64, f64)) -> f64 {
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
pub(super) fn sinusoid_zeros(c0: f64, c1: f64, c2: f64, x_lo: f64, x_hi: f64) -> Vec<f64> {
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
