//! The vehicle's angular motion at a fixed site (`docs/model.md`, "The moving vehicle").
//!
//! The site stays put (no translation, no lever arm: `f^n = [0, 0, g]` and the navigation error
//! equations are those of a vehicle at rest); only the vehicle's attitude moves, and the
//! gimbals stand on it. The vehicle frame `v` has x starboard, y forward, z up; at zero attitude
//! x = East, y = North, z = Up, and
//!
//! ```text
//! C_v^n = Rz(psi) Rx(theta) Ry(gamma)            (PSINS's yaw-pitch-roll order)
//! psi(t)   = psi0 + A_yaw sin(2 pi t / T_yaw) + the course changes' progress
//! theta(t) = A_pitch sin(2 pi t / T_pitch),     gamma(t) = A_roll sin(2 pi t / T_roll)
//! w_nv^n   = psi' U + theta' Rz(psi) [1, 0, 0] + gamma' Rz(psi) Rx(theta) [0, 1, 0]
//! ```
//!
//! With heading isolation the outer gimbal also turns by `-(psi(t) - psi0)`, so on a level
//! vehicle the IMU moves in `n` by the scheme alone, whatever the vehicle's yaw does.

use super::attitude::GimbalState;
use super::piece_angles::{DeckAngle, Libm, PieceAngles, SinCos};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::{PI, TAU};

/// A sinusoidal sway of one attitude angle: `A sin(2 pi t / T)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sway {
    /// `A`, rad (0 for no sway).
    pub amplitude_rad: f64,
    /// `T`, s (> 0).
    pub period_s: f64,
}

impl Default for Sway {
    fn default() -> Self {
        Self {
            amplitude_rad: 0.0,
            period_s: 10.0,
        }
    }
}

impl Sway {
    /// Whether the angle moves at all.
    pub fn is_still(&self) -> bool {
        self.amplitude_rad == 0.0
    }

    /// The angle and its rate at `t_s`: `(A sin(w t), A w cos(w t))`, rad and rad/s.
    pub fn angle_and_rate(&self, t_s: f64) -> (f64, f64) {
        self.angle_and_rate_with(t_s, DeckAngle::PitchPhase, &Libm)
    }

    /// The phase `w t` at `t_s`, rad.
    pub fn phase_rad(&self, t_s: f64) -> f64 {
        TAU / self.period_s * t_s
    }

    /// [`Self::angle_and_rate`], the phase (the deck's angle `phase`) taken its sine and cosine
    /// by `trig`.
    fn angle_and_rate_with(&self, t_s: f64, phase: DeckAngle, trig: &impl SinCos) -> (f64, f64) {
        if self.is_still() {
            return (0.0, 0.0);
        }
        let w = TAU / self.period_s;
        let (s, c) = trig.sin_cos(phase, w * t_s);
        (self.amplitude_rad * s, self.amplitude_rad * w * c)
    }

    /// The angle's acceleration where the angle is `angle_rad`: `-w^2 A sin(w t)`, rad/s^2.
    pub fn acceleration(&self, angle_rad: f64) -> f64 {
        let w = TAU / self.period_s;
        -w * w * angle_rad
    }

    /// The angles and rates of two sways of one period, `self` and `other`, at `t_s`: what
    /// [`Self::angle_and_rate`] gives each, to the bit, the phase's sine and cosine taken once.
    /// `trig` takes the phase's sine and cosine (as `self`'s, the pitch's, when both sway).
    fn with_same_period(
        &self,
        other: &Sway,
        t_s: f64,
        trig: &impl SinCos,
    ) -> ((f64, f64), (f64, f64)) {
        if self.is_still() || other.is_still() {
            return (
                self.angle_and_rate_with(t_s, DeckAngle::PitchPhase, trig),
                other.angle_and_rate_with(t_s, DeckAngle::RollPhase, trig),
            );
        }
        let w = TAU / self.period_s;
        let (s, c) = trig.sin_cos(DeckAngle::PitchPhase, w * t_s);
        let of = |sway: &Sway| (sway.amplitude_rad * s, sway.amplitude_rad * w * c);
        (of(self), of(other))
    }
}

/// A course change: from `start_s`, the heading turns by the signed `angle_rad` at a constant
/// `|rate|`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CourseChange {
    /// When the turn starts, s from the run's start.
    pub start_s: f64,
    /// Signed turn angle, rad (positive: counterclockwise about U, as `psi`).
    pub angle_rad: f64,
    /// Turn rate magnitude, rad/s (> 0).
    pub speed_rad_s: f64,
}

impl CourseChange {
    /// How long the turn lasts, s.
    pub fn duration_s(&self) -> f64 {
        self.angle_rad.abs() / self.speed_rad_s
    }

    /// When the turn ends, s.
    pub fn end_s(&self) -> f64 {
        self.start_s + self.duration_s()
    }

    /// The heading turned so far and the turn's rate at `t_s`, rad and rad/s (the rate of the
    /// turn that starts at a boundary, none at its end).
    pub fn progress_and_rate(&self, t_s: f64) -> (f64, f64) {
        self.progress_and_rate_from(t_s, Side::After)
    }

    /// [`Self::progress_and_rate`] with the rate at a boundary taken from `side` of it.
    pub fn progress_and_rate_from(&self, t_s: f64, side: Side) -> (f64, f64) {
        let (not_started, ended) = match side {
            Side::After => (t_s < self.start_s, t_s >= self.end_s()),
            Side::Before => (t_s <= self.start_s, t_s > self.end_s()),
        };
        if not_started {
            (0.0, 0.0)
        } else if ended {
            (self.angle_rad, 0.0)
        } else {
            let rate = self.speed_rad_s.copysign(self.angle_rad);
            (rate * (t_s - self.start_s), rate)
        }
    }
}

/// Which side of an instant a rate is taken from where it jumps (a course change's start or
/// end): an integrator whose interval ends there needs the rate just before.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The limit from later times (the default: the rate of what starts at the instant).
    After,
    /// The limit from earlier times.
    Before,
}

/// The vehicle's attitude over the run. The default is a vehicle at rest, level, heading North:
/// the paper's case.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VehicleMotion {
    /// `psi0`: the initial yaw, counterclockwise about U from North, rad.
    pub heading_rad: f64,
    /// Roll `gamma(t)`, about the forward axis.
    pub roll: Sway,
    /// Pitch `theta(t)`, about the starboard axis.
    pub pitch: Sway,
    /// Yaw sway, added to `psi(t)`.
    pub yaw: Sway,
    /// Course changes, in time order, not overlapping.
    pub turns: Vec<CourseChange>,
    /// The outer gimbal takes out the vehicle's change of yaw `psi(t) - psi0`.
    pub isolate_heading: bool,
}

/// The vehicle's attitude and rate at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VehicleState {
    /// `C_v^n`, vehicle to navigation frame.
    pub c_v_n: Matrix3<f64>,
    /// `w_nv^n`, the vehicle's rate relative to `n` in `n` components, rad/s.
    pub w_nv_n: Vector3<f64>,
    /// `psi(t) - psi0`, rad.
    pub yaw_change_rad: f64,
    /// `psi'(t)`, rad/s.
    pub yaw_rate_rad_s: f64,
}

/// What the vehicle's angular acceleration is made of beside its [`VehicleState`]: the sways'
/// angles and rates and the axes the pitch and roll turn about, in `n`. Kept apart so that a
/// sample that needs no acceleration (every node but the asymmetry's) computes none.
#[derive(Clone, Copy, Debug)]
struct SwayParts {
    /// The yaw sway's angle, rad.
    yaw_sway_rad: f64,
    /// `theta`, `theta'`, rad and rad/s.
    pitch: (f64, f64),
    /// `gamma`, `gamma'`, rad and rad/s.
    roll: (f64, f64),
    /// `Rz(psi) [1, 0, 0]`.
    pitch_axis_n: Vector3<f64>,
    /// `Rz(psi) Rx(theta) [0, 1, 0]`.
    roll_axis_n: Vector3<f64>,
}

/// The IMU body's attitude and rate at one instant: what the sensor errors are taken of.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImuMotion {
    /// `C_b^n`, body to navigation frame.
    pub c_b_n: Matrix3<f64>,
    /// `w_nb^n`, the body's rate relative to `n`, in `n` components, rad/s.
    pub w_nb_n: Vector3<f64>,
}

impl ImuMotion {
    /// The IMU on gimbals that stand on a vehicle at rest, level and heading North (the paper's
    /// case): `C_b^n = Rz(alpha) Rx(beta) M`, `w_nb^n = alpha' U + beta' Rz(alpha) [1, 0, 0]`.
    pub fn on_level_ground(gimbals: &GimbalState, m: &Matrix3<f64>) -> Self {
        let (c_b_n, w_nb_n) = gimbals.c_b_n_and_w_nb_n(m);
        Self { c_b_n, w_nb_n }
    }
}

impl VehicleMotion {
    /// A vehicle at rest, level, with yaw `heading_rad`.
    pub fn at_rest(heading_rad: f64) -> Self {
        Self {
            heading_rad,
            ..Self::default()
        }
    }

    /// Whether the attitude changes over time (any sway or course change). A vehicle that does
    /// not move leaves the forcing periodic with the scheme.
    pub fn is_moving(&self) -> bool {
        let still = self.roll.is_still() && self.pitch.is_still() && self.yaw.is_still();
        !(still && self.turns.is_empty())
    }

    /// Whether the vehicle is the paper's: at rest, level, heading North (every output then is
    /// computed exactly as without a vehicle, to the bit).
    pub fn is_paper_case(&self) -> bool {
        !self.is_moving() && self.heading_rad == 0.0
    }

    /// The vehicle's attitude and rate at `t_s`.
    pub fn state_at(&self, t_s: f64) -> VehicleState {
        self.state_from(t_s, Side::After)
    }

    /// [`Self::state_at`] with the rate at a course change's start or end from `side` of it.
    pub fn state_from(&self, t_s: f64, side: Side) -> VehicleState {
        self.state_with(t_s, side, &Libm)
    }

    /// The yaw sway's angle and rate, and the course changes' heading turned so far and rate,
    /// at `t_s` (the rate at a course change's start or end from `side` of it).
    fn yaw_parts(&self, t_s: f64, side: Side, trig: &impl SinCos) -> ((f64, f64), (f64, f64)) {
        let yaw_sway = self.yaw.angle_and_rate_with(t_s, DeckAngle::YawPhase, trig);
        let (mut turned, mut turn_rate) = (0.0, 0.0);
        for turn in &self.turns {
            let (progress, rate) = turn.progress_and_rate_from(t_s, side);
            turned += progress;
            turn_rate += rate;
        }
        (yaw_sway, (turned, turn_rate))
    }

    /// [`Self::state_from`] with the sines and cosines from `trig`.
    pub fn state_with(&self, t_s: f64, side: Side, trig: &impl SinCos) -> VehicleState {
        self.state_and_sways(t_s, side, trig).0
    }

    /// [`Self::state_with`] and the parts its angular acceleration is made of.
    fn state_and_sways(
        &self,
        t_s: f64,
        side: Side,
        trig: &impl SinCos,
    ) -> (VehicleState, SwayParts) {
        let ((yaw_sway, yaw_sway_rate), (turned, turn_rate)) = self.yaw_parts(t_s, side, trig);
        let yaw_change_rad = yaw_sway + turned;
        let yaw_rate_rad_s = yaw_sway_rate + turn_rate;
        let psi = self.heading_rad + yaw_change_rad;
        let ((theta, theta_rate), (gamma, gamma_rate)) =
            if self.pitch.period_s == self.roll.period_s {
                self.pitch.with_same_period(&self.roll, t_s, trig)
            } else {
                (
                    self.pitch
                        .angle_and_rate_with(t_s, DeckAngle::PitchPhase, trig),
                    self.roll
                        .angle_and_rate_with(t_s, DeckAngle::RollPhase, trig),
                )
            };
        let (yaw, yaw_pitch, c_v_n) = yaw_pitch_roll(psi, theta, gamma, trig);
        let pitch_axis_n = yaw.column(0);
        let roll_axis_n = yaw_pitch.column(1);
        let w_nv_n =
            Vector3::z() * yaw_rate_rad_s + pitch_axis_n * theta_rate + roll_axis_n * gamma_rate;
        let state = VehicleState {
            c_v_n,
            w_nv_n,
            yaw_change_rad,
            yaw_rate_rad_s,
        };
        let sways = SwayParts {
            yaw_sway_rad: yaw_sway,
            pitch: (theta, theta_rate),
            roll: (gamma, gamma_rate),
            pitch_axis_n: pitch_axis_n.into_owned(),
            roll_axis_n: roll_axis_n.into_owned(),
        };
        (state, sways)
    }

    /// `d/dt w_nv^n`, the vehicle's angular acceleration in `n` components, rad/s^2, and
    /// `psi''`, of `state` and its `sways` (the sways'; a course change turns at a constant
    /// rate). Each sway's acceleration is `-w^2` times its angle; the pitch axis turns with the
    /// yaw, the roll axis with the yaw and the pitch.
    fn angular_acceleration(&self, state: &VehicleState, sways: &SwayParts) -> (Vector3<f64>, f64) {
        let (yaw_rate, (theta, theta_rate), (gamma, gamma_rate)) =
            (state.yaw_rate_rad_s, sways.pitch, sways.roll);
        let (pitch_axis_n, roll_axis_n) = (&sways.pitch_axis_n, &sways.roll_axis_n);
        let w_yaw_pitch_n = Vector3::z() * yaw_rate + pitch_axis_n * theta_rate;
        let yaw_accel_rad_s2 = self.yaw.acceleration(sways.yaw_sway_rad);
        let w_nv_n_dot = Vector3::z() * yaw_accel_rad_s2
            + pitch_axis_n * self.pitch.acceleration(theta)
            + Vector3::z().cross(pitch_axis_n) * (yaw_rate * theta_rate)
            + roll_axis_n * self.roll.acceleration(gamma)
            + w_yaw_pitch_n.cross(roll_axis_n) * gamma_rate;
        (w_nv_n_dot, yaw_accel_rad_s2)
    }

    /// The IMU's attitude and rate at `t_s` for gimbals in `gimbals` (the scheme's state then)
    /// and the initial attitude `M`:
    /// `C_b^n = C_v^n Rz(alpha) Rx(beta) M`,
    /// `w_nb^n = w_nv^n + C_v^n (alpha' [0, 0, 1] + beta' Rz(alpha) [1, 0, 0])`,
    /// with `alpha` less the change of yaw under heading isolation.
    pub fn imu_motion(&self, gimbals: &GimbalState, t_s: f64, m: &Matrix3<f64>) -> ImuMotion {
        self.imu_motion_from(gimbals, t_s, m, Side::After)
    }

    /// [`Self::imu_motion`] with the vehicle's rate at a course change's start or end from
    /// `side` of it.
    pub fn imu_motion_from(
        &self,
        gimbals: &GimbalState,
        t_s: f64,
        m: &Matrix3<f64>,
        side: Side,
    ) -> ImuMotion {
        if self.is_paper_case() {
            return ImuMotion::on_level_ground(gimbals, m);
        }
        self.imu_motion_with(gimbals, t_s, m, side, &Libm)
    }

    /// [`Self::imu_motion_from`] on a vehicle that is not the paper's, the sines and cosines
    /// from `trig`.
    pub fn imu_motion_with(
        &self,
        gimbals: &GimbalState,
        t_s: f64,
        m: &Matrix3<f64>,
        side: Side,
        trig: &impl SinCos,
    ) -> ImuMotion {
        let vehicle = self.state_with(t_s, side, trig);
        let on_deck = self.gimbals_on_deck(gimbals, &vehicle);
        let (c_b_v, w_vb_v) = gimbals_with(&on_deck, m, trig).0;
        ImuMotion {
            c_b_n: vehicle.c_v_n * c_b_v,
            w_nb_n: vehicle.w_nv_n + vehicle.c_v_n * w_vb_v,
        }
    }

    /// [`Self::imu_motion_from`] and the body's angular acceleration `d/dt w_nb^n`, rad/s^2,
    /// for gimbals turning with the accelerations `gimbal_accel_rad_s2` (outer, inner; 0 but in
    /// a ramp):
    /// `d/dt w_nb^n = d/dt w_nv^n + C_v^n d/dt w_vb^v + w_nv^n x C_v^n w_vb^v`, with
    /// `w_vb^v = alpha' U + beta' Rz(alpha) [1, 0, 0]` on the deck.
    /// The sines and cosines come from `trig`.
    pub fn imu_motion_and_acceleration(
        &self,
        gimbals: &GimbalState,
        gimbal_accel_rad_s2: (f64, f64),
        t_s: f64,
        m: &Matrix3<f64>,
        side: Side,
        trig: &impl SinCos,
    ) -> (ImuMotion, Vector3<f64>) {
        let (vehicle, sways) = self.state_and_sways(t_s, side, trig);
        let (w_nv_n_dot, yaw_accel_rad_s2) = self.angular_acceleration(&vehicle, &sways);
        let on_deck = self.gimbals_on_deck(gimbals, &vehicle);
        let ((c_b_v, w_vb_v), (s, c)) = gimbals_with(&on_deck, m, trig);
        let mut outer_accel = gimbal_accel_rad_s2.0;
        if self.isolate_heading {
            outer_accel -= yaw_accel_rad_s2;
        }
        let (inner_rate, inner_accel) = (on_deck.inner_rate_rad_s, gimbal_accel_rad_s2.1);
        let turning_inner = inner_rate * on_deck.outer_rate_rad_s;
        let w_vb_v_dot = Vector3::new(
            inner_accel * c - turning_inner * s,
            inner_accel * s + turning_inner * c,
            outer_accel,
        );
        let w_vb_n = vehicle.c_v_n * w_vb_v;
        let motion = ImuMotion {
            c_b_n: vehicle.c_v_n * c_b_v,
            w_nb_n: vehicle.w_nv_n + w_vb_n,
        };
        let w_nb_n_dot = w_nv_n_dot + vehicle.c_v_n * w_vb_v_dot + vehicle.w_nv_n.cross(&w_vb_n);
        (motion, w_nb_n_dot)
    }

    /// The bases of angle addition for a quadrature piece whose middle is at `t_s`, the
    /// scheme's gimbals there `gimbals` ([`crate::engine::piece_angles`]): each angle as the
    /// deck has it then, the pitch and roll from 0.
    pub fn piece_angles(&self, gimbals: &GimbalState, t_s: f64) -> PieceAngles {
        let ((yaw_sway, _), (turned, _)) = self.yaw_parts(t_s, Side::After, &Libm);
        let yaw_change_rad = yaw_sway + turned;
        let mut outer_rad = gimbals.angles.outer_rad;
        if self.isolate_heading {
            outer_rad -= yaw_change_rad;
        }
        PieceAngles::new(|angle| match angle {
            DeckAngle::PitchPhase => self.pitch.phase_rad(t_s),
            DeckAngle::RollPhase => self.roll.phase_rad(t_s),
            DeckAngle::YawPhase => self.yaw.phase_rad(t_s),
            DeckAngle::Heading => self.heading_rad + yaw_change_rad,
            DeckAngle::Pitch | DeckAngle::Roll => 0.0,
            DeckAngle::Outer => outer_rad,
            DeckAngle::Inner => gimbals.angles.inner_rad,
        })
    }

    /// The gimbals as they stand on the deck: the scheme's, less the vehicle's change of yaw
    /// about the outer axis under heading isolation.
    pub fn gimbals_on_deck(&self, gimbals: &GimbalState, vehicle: &VehicleState) -> GimbalState {
        let mut on_deck = *gimbals;
        if self.isolate_heading {
            on_deck.angles.outer_rad -= vehicle.yaw_change_rad;
            on_deck.outer_rate_rad_s -= vehicle.yaw_rate_rad_s;
        }
        on_deck
    }

    /// The heading the course changes have turned by over `(t0_s, t1_s)`, rad, when none is
    /// under way there (every turn ended by `t0_s` or not started by `t1_s`); `None` when one
    /// is. The turns' angles are summed in their order, so every stretch between the same two
    /// course changes gives the same number, to the bit.
    pub fn turned_between_changes(&self, t0_s: f64, t1_s: f64) -> Option<f64> {
        let mut turned_rad = 0.0;
        for turn in &self.turns {
            if turn.end_s() <= t0_s {
                turned_rad += turn.angle_rad;
            } else if turn.start_s < t1_s {
                return None;
            }
        }
        Some(turned_rad)
    }

    /// Times strictly inside `(t0_s, t1_s)` where the vehicle's rate jumps (a course change
    /// starts or ends), sorted: a quadrature interval must not straddle one.
    pub fn rate_jumps_inside(&self, t0_s: f64, t1_s: f64) -> Vec<f64> {
        let mut jumps: Vec<f64> = self
            .turns
            .iter()
            .flat_map(|turn| [turn.start_s, turn.end_s()])
            .filter(|&t| t > t0_s && t < t1_s)
            .collect();
        jumps.sort_by(f64::total_cmp);
        jumps.dedup();
        jumps
    }

    /// The longest quadrature piece the sway allows, s, or `None` when nothing sways: a third
    /// of the shortest sway period. (A course change is linear in time, like a gimbal's turn;
    /// the pieces it falls in are cut at every [`TURN_TRAVEL_PER_PIECE_RAD`] of it instead, so a
    /// short fast turn does not shorten the pieces of the whole run:
    /// [`Self::turn_cuts_inside`].)
    pub fn max_piece_s(&self) -> Option<f64> {
        [self.roll, self.pitch, self.yaw]
            .into_iter()
            .filter(|s| !s.is_still())
            .map(|s| s.period_s / SWAY_PIECES_PER_PERIOD)
            .reduce(f64::min)
    }

    /// Where a quadrature interval `(t0_s, t1_s)` must be cut for the course changes: at each
    /// start and end inside it (the rate jumps there) and every [`TURN_TRAVEL_PER_PIECE_RAD`]
    /// of a turn's travel, as run times, unsorted.
    pub fn turn_cuts_inside(&self, t0_s: f64, t1_s: f64, cuts: &mut Vec<f64>) {
        for turn in &self.turns {
            let (start_s, end_s) = (turn.start_s, turn.end_s());
            if end_s <= t0_s || start_s >= t1_s {
                continue;
            }
            let every_s = TURN_TRAVEL_PER_PIECE_RAD / turn.speed_rad_s;
            let first = ((t0_s - start_s) / every_s).floor().max(0.0) as u64;
            let mut k = first;
            loop {
                let t = (start_s + k as f64 * every_s).min(end_s);
                if t >= t1_s {
                    break;
                }
                if t > t0_s {
                    cuts.push(t);
                }
                if t >= end_s {
                    break;
                }
                k += 1;
            }
        }
    }
}

/// Quadrature pieces per sway period. 8-point Gauss-Legendre over a third of a period of a
/// sinusoid errs by about 1e-9 of it (and the few harmonics a 45 deg sway makes through the
/// attitude are small), far below the model's own accuracy; a test checks the run against
/// halved pieces (1e-8), and the pieces are what a run costs.
pub const SWAY_PIECES_PER_PERIOD: f64 = 3.0;

/// Most course-change travel inside one quadrature interval, rad (30 deg: the gimbals' rule).
pub const TURN_TRAVEL_PER_PIECE_RAD: f64 = PI / 6.0;

/// `Rz(psi)`, `Rz(psi) Rx(theta)` and `Rz(psi) Rx(theta) Ry(gamma)`, written out: each entry
/// the same products and sums as the matrix products', whose other terms are exact zeros (the
/// same numbers, to the bit, without the products' 36 multiplications by 0 and 1).
fn yaw_pitch_roll(
    psi: f64,
    theta: f64,
    gamma: f64,
    trig: &impl SinCos,
) -> (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>) {
    let (sp, cp) = trig.sin_cos(DeckAngle::Heading, psi);
    let (st, ct) = trig.sin_cos(DeckAngle::Pitch, theta);
    let (sg, cg) = trig.sin_cos(DeckAngle::Roll, gamma);
    let yaw = Matrix3::new(cp, -sp, 0.0, sp, cp, 0.0, 0.0, 0.0, 1.0);
    #[rustfmt::skip]
    let yaw_pitch = Matrix3::new(
        cp, -sp * ct, -sp * -st,
        sp, cp * ct, cp * -st,
        0.0, st, ct,
    );
    let (a, b) = (yaw_pitch.column(0), yaw_pitch.column(2));
    let first = a * cg + b * -sg;
    let third = a * sg + b * cg;
    let c_v_n = Matrix3::from_columns(&[first, yaw_pitch.column(1).into_owned(), third]);
    (yaw, yaw_pitch, c_v_n)
}

/// Right-handed rotation by `angle_rad` about the y axis.
pub fn rot_y(angle_rad: f64) -> Matrix3<f64> {
    let (s, c) = angle_rad.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// The gimbals' `C_b^v` and `w_vb^v` on the deck ([`GimbalState::c_b_n_and_w_nb_n`]), the
/// sines and cosines from `trig`, and the outer angle's sine and cosine.
fn gimbals_with(
    on_deck: &GimbalState,
    m: &Matrix3<f64>,
    trig: &impl SinCos,
) -> ((Matrix3<f64>, Vector3<f64>), (f64, f64)) {
    let outer = trig.sin_cos(DeckAngle::Outer, on_deck.angles.outer_rad);
    let inner = trig.sin_cos(DeckAngle::Inner, on_deck.angles.inner_rad);
    (on_deck.c_b_n_and_w_nb_n_from(m, outer, inner), outer)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::attitude::{rot_x, rot_z, GimbalAngles};
    use approx::assert_relative_eq;

    fn swaying() -> VehicleMotion {
        VehicleMotion {
            heading_rad: 0.3,
            roll: Sway {
                amplitude_rad: 0.2,
                period_s: 9.0,
            },
            pitch: Sway {
                amplitude_rad: 0.1,
                period_s: 7.0,
            },
            yaw: Sway {
                amplitude_rad: 0.05,
                period_s: 13.0,
            },
            turns: vec![CourseChange {
                start_s: 2.0,
                angle_rad: -0.5,
                speed_rad_s: 0.05,
            }],
            isolate_heading: false,
        }
    }

    #[test]
    fn vehicle_rate_is_the_derivative_of_its_attitude() {
        // w_nv^n x = C' C^T: compare with a central difference of C_v^n.
        let v = swaying();
        for t in [0.7, 3.3, 8.1] {
            let h = 1e-5;
            let dc = (v.state_at(t + h).c_v_n - v.state_at(t - h).c_v_n) / (2.0 * h);
            let c = v.state_at(t).c_v_n;
            let omega = dc * c.transpose();
            let w = v.state_at(t).w_nv_n;
            assert_relative_eq!(omega[(2, 1)], w.x, epsilon = 1e-8);
            assert_relative_eq!(omega[(0, 2)], w.y, epsilon = 1e-8);
            assert_relative_eq!(omega[(1, 0)], w.z, epsilon = 1e-8);
        }
    }

    #[test]
    fn a_pieces_samples_by_angle_addition_are_the_library_ones_to_rounding() {
        // A piece of a third of the shortest sway period (7 s), with a gimbal turning 30 deg
        // across it, the course change under way, with and without heading isolation.
        let m = rot_z(0.4) * rot_x(0.03);
        let (h, t_mid) = (7.0 / 3.0, 3.0);
        let gimbals_at = |t: f64| GimbalState {
            angles: GimbalAngles {
                outer_rad: 1234.5 + 0.2244 * t,
                inner_rad: -0.7,
            },
            outer_rate_rad_s: 0.2244,
            inner_rate_rad_s: 0.0,
        };
        for isolate_heading in [false, true] {
            let v = VehicleMotion {
                isolate_heading,
                ..swaying()
            };
            let angles = v.piece_angles(&gimbals_at(t_mid), t_mid);
            for k in 0..=20 {
                let t = t_mid + h * (k as f64 / 20.0 - 0.5);
                let (g, side) = (gimbals_at(t), Side::After);
                let (got, got_accel) =
                    v.imu_motion_and_acceleration(&g, (0.0, 0.0), t, &m, side, &angles);
                let (want, want_accel) =
                    v.imu_motion_and_acceleration(&g, (0.0, 0.0), t, &m, side, &Libm);
                assert_relative_eq!(got.c_b_n, want.c_b_n, epsilon = 2e-15);
                assert_relative_eq!(got.w_nb_n, want.w_nb_n, epsilon = 1e-16);
                assert_relative_eq!(got_accel, want_accel, epsilon = 1e-16);
                assert_eq!(want, v.imu_motion(&g, t, &m), "Libm is the plain path");
            }
        }
    }

    #[test]
    fn imu_angular_acceleration_is_the_derivative_of_its_rate() {
        let m = rot_x(0.2) * rot_z(0.4);
        // Both gimbals accelerate, as in a ramp: rate r0 + a t.
        let (outer_accel, inner_accel) = (0.02, -0.015);
        let gimbals_at = |t: f64| GimbalState {
            angles: GimbalAngles {
                outer_rad: 0.1 * t + 0.5 * outer_accel * t * t,
                inner_rad: -0.03 * t + 0.5 * inner_accel * t * t,
            },
            outer_rate_rad_s: 0.1 + outer_accel * t,
            inner_rate_rad_s: -0.03 + inner_accel * t,
        };
        for isolate_heading in [false, true] {
            let v = VehicleMotion {
                isolate_heading,
                ..swaying()
            };
            // 3 s is inside the course change, 20 s after it.
            for t in [3.0, 20.0] {
                let h = 1e-4;
                let w_at = |t: f64| v.imu_motion(&gimbals_at(t), t, &m).w_nb_n;
                let want = (w_at(t + h) - w_at(t - h)) / (2.0 * h);
                let (motion, got) = v.imu_motion_and_acceleration(
                    &gimbals_at(t),
                    (outer_accel, inner_accel),
                    t,
                    &m,
                    Side::After,
                    &Libm,
                );
                assert_eq!(motion, v.imu_motion(&gimbals_at(t), t, &m));
                assert_relative_eq!(got, want, epsilon = 1e-8 * want.norm());
                assert!(want.norm() > 1e-3, "{want}");
            }
        }
    }

    #[test]
    fn imu_rate_is_the_derivative_of_its_attitude_on_a_moving_deck() {
        let v = VehicleMotion {
            isolate_heading: true,
            ..swaying()
        };
        let m = rot_x(0.2) * rot_z(0.4);
        let gimbals_at = |t: f64| GimbalState {
            angles: GimbalAngles {
                outer_rad: 0.1 * t,
                inner_rad: -0.03 * t,
            },
            outer_rate_rad_s: 0.1,
            inner_rate_rad_s: -0.03,
        };
        for t in [2.5, 6.0] {
            let h = 1e-5;
            let c_at = |t: f64| v.imu_motion(&gimbals_at(t), t, &m).c_b_n;
            let omega = (c_at(t + h) - c_at(t - h)) / (2.0 * h) * c_at(t).transpose();
            let w = v.imu_motion(&gimbals_at(t), t, &m).w_nb_n;
            assert_relative_eq!(
                Vector3::new(omega[(2, 1)], omega[(0, 2)], omega[(1, 0)]),
                w,
                epsilon = 1e-8
            );
        }
    }

    #[test]
    fn zero_attitude_is_east_north_up_and_yaw_turns_forward_toward_west() {
        let v = VehicleMotion::at_rest(PI / 2.0);
        let forward_n = v.state_at(0.0).c_v_n * Vector3::y();
        assert_relative_eq!(forward_n, -Vector3::x(), epsilon = 1e-15);
        let roll_only = VehicleMotion {
            roll: Sway {
                amplitude_rad: 0.3,
                period_s: 4.0,
            },
            ..VehicleMotion::default()
        };
        // A quarter period in, the roll is at its amplitude, about the forward (North) axis.
        let c = roll_only.state_at(1.0).c_v_n;
        assert_relative_eq!(c * Vector3::y(), Vector3::y(), epsilon = 1e-15);
        assert_relative_eq!((c * Vector3::x()).z, -(0.3_f64.sin()), epsilon = 1e-15);
    }

    #[test]
    fn a_turn_progresses_linearly_and_stops_at_its_angle() {
        let turn = CourseChange {
            start_s: 10.0,
            angle_rad: -1.0,
            speed_rad_s: 0.1,
        };
        assert_eq!(turn.progress_and_rate(5.0), (0.0, 0.0));
        assert_relative_eq!(turn.progress_and_rate(15.0).0, -0.5, epsilon = 1e-15);
        assert_eq!(turn.progress_and_rate(15.0).1, -0.1);
        assert_eq!(turn.progress_and_rate(25.0), (-1.0, 0.0));
        let v = VehicleMotion {
            turns: vec![turn],
            ..VehicleMotion::default()
        };
        assert_eq!(v.rate_jumps_inside(0.0, 100.0), vec![10.0, 20.0]);
        assert_eq!(v.rate_jumps_inside(10.0, 15.0), Vec::<f64>::new());
    }

    #[test]
    fn isolation_leaves_a_yawing_level_vehicle_as_the_vehicle_at_rest() {
        let yawing = VehicleMotion {
            heading_rad: 0.4,
            yaw: Sway {
                amplitude_rad: 0.3,
                period_s: 11.0,
            },
            turns: swaying().turns,
            isolate_heading: true,
            ..VehicleMotion::default()
        };
        let at_rest = VehicleMotion::at_rest(0.4);
        let m = rot_x(0.1);
        let gimbals = GimbalState {
            angles: GimbalAngles {
                outer_rad: 1.2,
                inner_rad: 0.4,
            },
            outer_rate_rad_s: 0.2,
            inner_rate_rad_s: 0.0,
        };
        for t in [0.0, 3.0, 7.5, 30.0] {
            let a = yawing.imu_motion(&gimbals, t, &m);
            let b = at_rest.imu_motion(&gimbals, t, &m);
            assert_relative_eq!(a.c_b_n, b.c_b_n, epsilon = 1e-14);
            assert_relative_eq!(a.w_nb_n, b.w_nb_n, epsilon = 1e-15);
        }
    }
}
