//! The exact run's sensors while one gimbal turns at a constant rate (or both stand still) on
//! a vehicle that does not move: the sensor increments in closed form, the gimbal angle by
//! recurrence. This is most of a scheme's run at rest (its turns and dwells), and where the
//! readings of [`super::plan`]'s general path (two sines and cosines and a dozen products of
//! rotations a reading) cost most of a step.
//!
//! Then `C_b^n(t) = A Rz(theta(t)) B` with `A`, `B` constant over the stretch and
//! `theta = theta0 + w t` (the outer gimbal: `A = C_v^n`, `B = Rx(beta) M`; the inner one is
//! turned onto z by the cyclic permutation `P`: `A = C_v^n Rz(alpha) P`, `B = P^T M`). The true
//! rate is `w_ib^b = B^T g`, `g = Rz(theta)^T A^T w_ie^n + w [0, 0, 1]`, and the force
//! `f^b = B^T Rz(theta)^T A^T f^n`; the errors are linear in them (`dw^b = b_g + L_g w_ib^b`),
//! so the sensed rate is `(I + L_g) B^T g + b_g`. Over an interval of length `d` about the angle
//! `theta_m`, a vector turned by `Rz(theta)^T` integrates to `d Rz(theta_m)^T` of itself with
//! its x and y scaled by `sinc(w d / 2)` (`int cos = d cos(theta_m) sinc(w d / 2)`): each
//! half step's increment is one turn of a constant vector by the step's middle angle, so
//! `c K_c + s K_s + K_1` for constant vectors (`c`, `s` that angle's cosine and sine); so are
//! the lines through them ([`Lines`]). The drift `eps^n = A Rz(theta) (e0 + L' Rz(theta)^T
//! A^T w_ie^n)` is quadratic in `c` and `s`: its integral over any run of steps is constant
//! vectors times the sums of `c`, `s`, `c^2 - s^2` and `c s` over their middles, exactly (with
//! the sinc of the step's and of twice the step's turn), so those sums are all a step adds.

use super::increments::Lines;
use nalgebra::{Matrix3, Vector3};

/// What a steady turn's sensors are made of besides its frame: the sensor errors that are
/// linear in the truth, and the Earth's rate and the specific force in `n`.
pub(super) struct SteadySensors {
    /// `dK_g + dC` and `dK_a + dA`.
    pub(super) gyro_linear: Matrix3<f64>,
    pub(super) accel_linear: Matrix3<f64>,
    /// `b_g`, rad/s, and `b_a`, m/s^2.
    pub(super) gyro_bias_rad_s: Vector3<f64>,
    pub(super) accel_bias_mps2: Vector3<f64>,
    pub(super) w_ie_n: Vector3<f64>,
    pub(super) f_n: Vector3<f64>,
}

/// Steps between the gimbal angle's sine and cosine taken afresh: angle addition in between
/// (each adds a rounding of about 1e-16, so the pair drifts by about 1e-15 before it is
/// re-anchored).
const REANCHOR_STEPS: usize = 256;

/// A vector `c K_c + s K_s + K_1` of the step's middle angle `theta` (`c = cos theta`,
/// `s = sin theta`).
#[derive(Clone, Copy, Debug)]
struct Turning {
    k_c: Vector3<f64>,
    k_s: Vector3<f64>,
    k_1: Vector3<f64>,
}

impl Turning {
    /// `m Rz(theta)^T v` plus `fixed`.
    fn of(m: &Matrix3<f64>, v: &Vector3<f64>, fixed: Vector3<f64>) -> Self {
        // Rz^T v = c [vx, vy, 0] + s [vy, -vx, 0] + [0, 0, vz].
        Self {
            k_c: m * Vector3::new(v.x, v.y, 0.0),
            k_s: m * Vector3::new(v.y, -v.x, 0.0),
            k_1: m * Vector3::new(0.0, 0.0, v.z) + fixed,
        }
    }

    /// `p self + q other`.
    fn mix(&self, p: f64, other: &Self, q: f64) -> Self {
        Self {
            k_c: self.k_c * p + other.k_c * q,
            k_s: self.k_s * p + other.k_s * q,
            k_1: self.k_1 * p + other.k_1 * q,
        }
    }

    fn at(&self, (c, s): (f64, f64)) -> Vector3<f64> {
        self.k_c * c + self.k_s * s + self.k_1
    }
}

/// The sums over steps' middles that `int eps^n dt` over them is linear in: the count, and of
/// `c`, `s`, `c^2 - s^2`, `c s`.
#[derive(Clone, Copy, Debug, Default)]
struct MiddleSums {
    n: f64,
    c: f64,
    s: f64,
    d: f64,
    p: f64,
}

/// A stretch with one gimbal turning steadily on a still vehicle, walked in equal steps.
#[derive(Clone, Debug)]
pub(super) struct SteadyTurn {
    a_n: Matrix3<f64>,
    b_b: Matrix3<f64>,
    /// `theta` at the stretch's start and its rate, rad and rad/s.
    theta0_rad: f64,
    rate_rad_s: f64,
    h_s: f64,
    /// The lines `A`, `B` of the sensed rate and `R`, `S` of the sensed force.
    lines: [Turning; 4],
    /// `int eps^n dt` per unit of each of [`MiddleSums`]' sums, and the sums since the last
    /// [`Self::take_eps`].
    eps_per: [Vector3<f64>; 5],
    sums: MiddleSums,
    /// `cos` and `sin` of `w h`, and of the next step's middle angle.
    turn_cos_sin: (f64, f64),
    mid_cos_sin: (f64, f64),
    /// Steps done.
    done: usize,
}

/// `sin x / x`.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// `[vx, vy, 0]`, `[-vy, vx, 0]`, `[0, 0, vz]`: `Rz(theta) v = c` the first `+ s` the second `+`
/// the third.
fn split(v: &Vector3<f64>) -> [Vector3<f64>; 3] {
    [
        Vector3::new(v.x, v.y, 0.0),
        Vector3::new(-v.y, v.x, 0.0),
        Vector3::new(0.0, 0.0, v.z),
    ]
}

impl SteadyTurn {
    /// A stretch in `frame` walked in steps of `h_s`, with the sensors of `truth`.
    pub(super) fn of(frame: SteadyFrame, truth: &SteadySensors, h_s: f64) -> Self {
        let w = frame.rate_rad_s;
        let w_ie_a = frame.a_n.transpose() * truth.w_ie_n;
        let f_a = frame.a_n.transpose() * truth.f_n;
        let gyro = (Matrix3::identity() + truth.gyro_linear) * frame.b_b.transpose();
        let accel = (Matrix3::identity() + truth.accel_linear) * frame.b_b.transpose();
        let [a, b] = line_pair(
            &gyro,
            &(w_ie_a + Vector3::z() * w),
            &truth.gyro_bias_rad_s,
            w,
            h_s,
        );
        let [r, s] = line_pair(&accel, &f_a, &truth.accel_bias_mps2, w, h_s);
        let l_prime = frame.b_b * truth.gyro_linear * frame.b_b.transpose();
        let e0 = frame.b_b * truth.gyro_bias_rad_s + l_prime * (Vector3::z() * w);
        let mut turn = Self {
            a_n: frame.a_n,
            b_b: frame.b_b,
            theta0_rad: frame.theta0_rad,
            rate_rad_s: w,
            h_s,
            lines: [a, b, r, s],
            eps_per: eps_per(&(frame.a_n * h_s), &l_prime, &e0, &w_ie_a, w * h_s),
            sums: MiddleSums::default(),
            turn_cos_sin: {
                let (s, c) = (w * h_s).sin_cos();
                (c, s)
            },
            mid_cos_sin: (1.0, 0.0),
            done: 0,
        };
        turn.anchor();
        turn
    }

    /// The next step's middle angle's cosine and sine, taken afresh.
    fn anchor(&mut self) {
        let (s, c) = self.angle_at((self.done as f64 + 0.5) * self.h_s).sin_cos();
        self.mid_cos_sin = (c, s);
    }

    /// `theta` at `offset_s` into the stretch.
    fn angle_at(&self, offset_s: f64) -> f64 {
        self.theta0_rad + self.rate_rad_s * offset_s
    }

    /// The true `C_b^n` at `offset_s` into the stretch (`A Rz(theta) B`).
    pub(super) fn attitude_at(&self, offset_s: f64) -> Matrix3<f64> {
        let (s, c) = self.angle_at(offset_s).sin_cos();
        #[rustfmt::skip]
        let rz = Matrix3::new(
            c, -s, 0.0,
            s, c, 0.0,
            0.0, 0.0, 1.0,
        );
        self.a_n * rz * self.b_b
    }

    /// The next step's lines of the sensed rate and force; its drift joins the sums.
    pub(super) fn step(&mut self) -> Lines {
        let cs = self.mid_cos_sin;
        let [a, b, r, s] = &self.lines;
        let lines = Lines {
            a_b: a.at(cs),
            b_b: b.at(cs),
            r_b: r.at(cs),
            s_b: s.at(cs),
        };
        let (c, s) = cs;
        let sums = &mut self.sums;
        sums.n += 1.0;
        sums.c += c;
        sums.s += s;
        sums.d += c * c - s * s;
        sums.p += c * s;
        self.done += 1;
        if self.done % REANCHOR_STEPS == 0 {
            self.anchor();
        } else {
            let (dc, ds) = self.turn_cos_sin;
            self.mid_cos_sin = (c * dc - s * ds, s * dc + c * ds);
        }
        lines
    }

    /// `int eps^n dt` over the steps since the last call, rad.
    pub(super) fn take_eps(&mut self) -> Vector3<f64> {
        let m = std::mem::take(&mut self.sums);
        let [n, c, s, d, p] = &self.eps_per;
        n * m.n + c * m.c + s * m.s + d * m.d + p * m.p
    }
}

/// The lines ([`Lines`]) of the sensed `m Rz(theta)^T v + bias` over a step of `h_s` turning
/// `w h_s`, as [`Turning`]s of the step's middle angle. A half step `d = h / 2` integrates
/// `Rz(theta)^T v` to `Rz(theta_m)^T Rz(-+ w d / 2)^T`-turned `d [sinc vx, sinc vy, vz]`
/// (`sinc` of `w d / 2`), the first half `-`, the second `+`.
fn line_pair(
    m: &Matrix3<f64>,
    v: &Vector3<f64>,
    bias: &Vector3<f64>,
    w: f64,
    h_s: f64,
) -> [Turning; 2] {
    let half_s = 0.5 * h_s;
    let k = sinc(0.25 * w * h_s) * half_s;
    let scaled = Vector3::new(k * v.x, k * v.y, half_s * v.z);
    let [x, y, z] = split(&scaled);
    let (sq, cq) = (0.25 * w * h_s).sin_cos();
    let first = Turning::of(m, &(x * cq + y * sq + z), bias * half_s);
    let second = Turning::of(m, &(x * cq - y * sq + z), bias * half_s);
    [first.mix(3.0, &second, -1.0), second.mix(4.0, &first, -4.0)]
}

/// `int eps^n dt` per unit of each of [`MiddleSums`]' sums, for `eps^n = A Rz(theta) (e0 +
/// L' Rz(theta)^T w)` over steps of `h` turning `w h` (`a_h = A h`). With
/// `Rz^T w = c X + s Y + Z` and `Rz v = c Pc v + s Ps v + Pz v` ([`split`]), the drift is
/// `k_cc c^2 + k_cs c s + k_ss s^2 + k_c c + k_s s + k_1`, and over a step about `theta_m`
/// `c` integrates to `h sinc(w h / 2) c_m`, `c^2` to `h / 2 + h sinc(w h) (c_m^2 - s_m^2) / 2`,
/// `s^2` to `h / 2 - ...`, `c s` to `h sinc(w h) c_m s_m`.
fn eps_per(
    a_h: &Matrix3<f64>,
    l_prime: &Matrix3<f64>,
    e0: &Vector3<f64>,
    w: &Vector3<f64>,
    turn_rad: f64,
) -> [Vector3<f64>; 5] {
    let x = Vector3::new(w.x, w.y, 0.0);
    let y = Vector3::new(w.y, -w.x, 0.0);
    let z = Vector3::new(0.0, 0.0, w.z);
    let [lx, ly, lz] = [l_prime * x, l_prime * y, l_prime * z].map(|v| split(&v));
    let e = split(e0);
    // [Pc, Ps, Pz] of each: index 0, 1, 2.
    let k_cc = lx[0];
    let k_cs = lx[1] + ly[0];
    let k_ss = ly[1];
    let k_c = lx[2] + lz[0] + e[0];
    let k_s = ly[2] + lz[1] + e[1];
    let k_1 = lz[2] + e[2];
    let once = sinc(0.5 * turn_rad);
    let twice = sinc(turn_rad);
    [
        a_h * (k_1 + (k_cc + k_ss) * 0.5),
        a_h * (k_c * once),
        a_h * (k_s * once),
        a_h * ((k_cc - k_ss) * (0.5 * twice)),
        a_h * (k_cs * twice),
    ]
}

/// Where a steady turn stands: `C_b^n = A Rz(theta0 + w t) B`.
pub(super) struct SteadyFrame {
    pub(super) a_n: Matrix3<f64>,
    pub(super) b_b: Matrix3<f64>,
    pub(super) theta0_rad: f64,
    pub(super) rate_rad_s: f64,
}
