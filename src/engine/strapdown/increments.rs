//! What the exact run's IMU hands its navigation computer for one update step: the integrals
//! of its sensed rate and specific force over the step's two halves (a real IMU's angle and
//! velocity increments), and the computer's coning and sculling corrections of them
//! (`docs/model.md`, "The exact strapdown").

use nalgebra::{Matrix3, Quaternion, Vector3};

/// The sensor increments of one update step of length `h`, in body axes: the integrals of the
/// sensed `w_ib^b` (rad) and `f^b` (m/s) over `[0, h/2]` and `[h/2, h]`.
#[derive(Clone, Copy, Debug)]
pub(super) struct HalfIncrements {
    pub(super) d_theta_b: [Vector3<f64>; 2],
    pub(super) d_v_b: [Vector3<f64>; 2],
}

/// The lines through a step's half increments: `w h = A + B tau` and `f h = R + S tau`
/// (`tau = t / h` from 0 to 1) have the halves' integrals, so `A = 3 dtheta_1 - dtheta_2`,
/// `B = 4 (dtheta_2 - dtheta_1)` and `R`, `S` alike of `dv_1`, `dv_2`. They are the
/// least-squares lines of the true rate and force over the step: what the coning and
/// sculling terms are taken of ([`Lines::body_step`]).
#[derive(Clone, Copy, Debug)]
pub(super) struct Lines {
    pub(super) a_b: Vector3<f64>,
    pub(super) b_b: Vector3<f64>,
    pub(super) r_b: Vector3<f64>,
    pub(super) s_b: Vector3<f64>,
}

/// The body's motion over one update, from its increments: the rotation vector of
/// `C_{b(end)}^{b(start)}` (rad) and `int C_{b(t)}^{b(start)} f^b dt` (m/s).
#[derive(Clone, Copy, Debug)]
pub(super) struct BodyMotion {
    pub(super) phi_b: Vector3<f64>,
    pub(super) dv_b: Vector3<f64>,
}

/// The body's motion over one planned step, as the navigation computer takes it: the unit
/// quaternion of `C_{b(end)}^{b(start)}` and `int C_{b(t)}^{b(start)} f^b dt` (m/s).
#[derive(Clone, Copy, Debug)]
pub(super) struct BodyStep {
    pub(super) turn_b: Quaternion<f64>,
    pub(super) dv_b: Vector3<f64>,
}

/// A planned step's body motion, or the lines it is made of (`body_step` left to the
/// navigation core: [`super::plan`] leaves it every other step of a steady turn, which
/// balances the two cores' work).
#[derive(Clone, Copy, Debug)]
pub(super) enum Planned {
    Motion(BodyStep),
    Lines(Lines),
}

impl Planned {
    /// The body's motion over the step.
    pub(super) fn motion(&self) -> BodyStep {
        match self {
            Self::Motion(step) => *step,
            Self::Lines(lines) => BodyStep::of(&lines.body_step()),
        }
    }
}

impl BodyStep {
    /// One update's motion.
    pub(super) fn of(motion: &BodyMotion) -> Self {
        Self {
            turn_b: quaternion_of_rotation(&motion.phi_b),
            dv_b: motion.dv_b,
        }
    }

    /// This step followed by `next`: the turns composed, `next`'s velocity increment turned
    /// into this step's start axes.
    pub(super) fn then(&self, next: &Self) -> Self {
        Self {
            turn_b: self.turn_b * next.turn_b,
            dv_b: self.dv_b + rotate(&self.turn_b, &next.dv_b),
        }
    }
}

impl HalfIncrements {
    /// The increments of the quadratic through a rate's values at a step's start, middle and
    /// end (Simpson's rule split at the middle): each half is off by `h^4` times the rate's
    /// third derivative, their sum by `h^5` (the coning terms take the halves' difference, so
    /// the rotation vector is off by `h^5` too).
    pub(super) fn of_samples(h_s: f64, w: [&Vector3<f64>; 3], f: [&Vector3<f64>; 3]) -> Self {
        let k = h_s / 24.0;
        let halves = |x: [&Vector3<f64>; 3]| {
            [
                (x[0] * 5.0 + x[1] * 8.0 - x[2]) * k,
                (x[1] * 8.0 + x[2] * 5.0 - x[0]) * k,
            ]
        };
        Self {
            d_theta_b: halves(w),
            d_v_b: halves(f),
        }
    }

    /// The lines through the halves ([`Lines`]).
    pub(super) fn lines(&self) -> Lines {
        let [t1, t2] = self.d_theta_b;
        let [v1, v2] = self.d_v_b;
        Lines {
            a_b: t1 * 3.0 - t2,
            b_b: (t2 - t1) * 4.0,
            r_b: v1 * 3.0 - v2,
            s_b: (v2 - v1) * 4.0,
        }
    }
}

impl Lines {
    /// The coning- and sculling-corrected step, correct to fourth order in `h` (its error is
    /// of fifth order: `tests` below, and `docs/model.md`).
    ///
    /// Over the step the rate and the force are taken as their lines, `w h = A + B tau` and
    /// `f h = R + S tau`: a quadratic's remainder (a Legendre `P2`, orthogonal to lines) drops
    /// out of every term below to fourth order. With `alpha(tau)` the rate's
    /// integral and `beta = 1/2 int alpha x w` (Bortz), the rotation vector is
    /// `alpha + beta` (its `alpha x (alpha x w) / 12` and `beta x w / 2` terms cancel at `h^4`),
    /// `beta(1) = A x B / 12 = 2/3 dtheta_1 x dtheta_2`: the two-sample coning term. The
    /// velocity increment is `int exp([phi(t) x]) f dt`, expanded to `h^4`:
    ///
    /// ```text
    /// dv = nu + int alpha x f + int beta x f + 1/2 int alpha x (alpha x f) + 1/6 int alpha x (alpha x (alpha x f))
    /// ```
    ///
    /// whose first cross term is the rotation compensation `1/2 alpha x nu` plus the two-sample
    /// sculling term `2/3 (dtheta_1 x dv_2 + dv_1 x dtheta_2)`; the others are of third and
    /// fourth order (`(w h)^2 f h / 6` and `(w h)^3 f h / 24`: about 5e-5 and 2e-7 m/s a step
    /// at 10 deg/s and 10 Hz), so they are kept.
    pub(super) fn body_step(&self) -> BodyMotion {
        let Self {
            a_b: a,
            b_b: b,
            r_b: r,
            s_b: s,
        } = *self;
        let ab = a.cross(&b);
        let ar = a.cross(&r);
        let as_ = a.cross(&s);
        let br = b.cross(&r);
        let bs = b.cross(&s);
        // int alpha x f, int beta x f (beta = tau^3 A x B / 12), 1/2 int alpha x (alpha x f)
        // and 1/6 int alpha x (alpha x (alpha x f)), each to h^4.
        let first = ar * 0.5 + as_ * (1.0 / 3.0) + br * (1.0 / 6.0) + bs * 0.125;
        let beta = ab.cross(&(r * (1.0 / 48.0) + s * (1.0 / 60.0)));
        let inner =
            ar * (1.0 / 6.0) + as_ * 0.125 + br * (1.0 / 16.0) + a.cross(&ar) * (1.0 / 24.0);
        let second_third = a.cross(&inner) + b.cross(&ar) * (1.0 / 16.0);
        BodyMotion {
            phi_b: a + b * 0.5 + ab * (1.0 / 12.0),
            dv_b: r + s * 0.5 + first + beta + second_third,
        }
    }
}

/// One planned update step: its length, the body's coning- and sculling-corrected motion
/// over it, and the true drift's integral; at a sample time and at the run's end also the
/// true attitude.
#[derive(Clone, Debug)]
pub(super) struct PlannedStep {
    pub(super) h_s: f64,
    pub(super) body: Planned,
    /// `int eps^n dt` over the step, rad (or, in a steady turn, over the steps since it was
    /// last handed on: `SteadyTurn::take_eps`).
    pub(super) eps_n_dt: Vector3<f64>,
    /// The true `C_b^n` at the step's end, where the navigation computer needs it: at a
    /// sample ([`Self::sample`]) and at the run's end.
    /// (Boxed: it is there at about one step in ten thousand, and a step the navigation
    /// computer reads is copied twice.)
    pub(super) c_b_n_end: Option<Box<Matrix3<f64>>>,
    /// Whether the navigation error is sampled at the step's end.
    pub(super) sample: bool,
    /// Run time at the step's end, s.
    pub(super) t_end_s: f64,
}

/// The unit quaternion of the rotation vector `phi`: `[cos(|phi|/2), sin(|phi|/2) phi/|phi|]`,
/// by its series below 0.1 rad (the first left out, `|phi|^8 / 10^7`, is below 1e-22), and
/// its first three terms below 0.01 rad (`|phi|^6 / 46080` left out: 2e-17).
pub(super) fn quaternion_of_rotation(phi: &Vector3<f64>) -> Quaternion<f64> {
    const C: [f64; 3] = [1.0 / 8.0, 1.0 / 48.0, 1.0 / 120.0];
    const K: [f64; 3] = [1.0 / 48.0, 1.0 / 80.0, 1.0 / 168.0];
    let t2 = phi.norm_squared();
    let (c, k) = if t2 < 1e-4 {
        (
            1.0 - t2 * C[0] * (1.0 - t2 * C[1]),
            0.5 - t2 * K[0] * (1.0 - t2 * K[1]),
        )
    } else if t2 < 1e-2 {
        (
            1.0 - t2 * C[0] * (1.0 - t2 * C[1] * (1.0 - t2 * C[2])),
            0.5 - t2 * K[0] * (1.0 - t2 * K[1] * (1.0 - t2 * K[2])),
        )
    } else {
        let t = t2.sqrt();
        let (s, c) = (0.5 * t).sin_cos();
        (c, s / t)
    };
    Quaternion::from_parts(c, phi * k)
}

/// `v` turned by the unit quaternion `q` (`C(q) v`), by two cross products.
pub(super) fn rotate(q: &Quaternion<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let u = q.imag();
    let t = u.cross(v) * 2.0;
    v + t * q.w + u.cross(&t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Rotation3};

    /// A rate and a force cubic in time, with the body's exact motion over `[0, h]` by
    /// Runge-Kutta on 2000 sub-steps.
    struct Cubic {
        w: [Vector3<f64>; 4],
        f: [Vector3<f64>; 4],
    }

    impl Cubic {
        fn at(c: &[Vector3<f64>; 4], t: f64) -> Vector3<f64> {
            c[0] + c[1] * t + c[2] * (t * t) + c[3] * (t * t * t)
        }

        fn exact(&self, h: f64) -> BodyMotion {
            let n = 2000;
            let dt = h / n as f64;
            let mut c = Matrix3::identity();
            let mut u = Vector3::zeros();
            let d = |t: f64, c: &Matrix3<f64>| {
                (
                    c * Self::at(&self.w, t).cross_matrix(),
                    c * Self::at(&self.f, t),
                )
            };
            for i in 0..n {
                let t = i as f64 * dt;
                let k1 = d(t, &c);
                let k2 = d(t + dt / 2.0, &(c + k1.0 * (dt / 2.0)));
                let k3 = d(t + dt / 2.0, &(c + k2.0 * (dt / 2.0)));
                let k4 = d(t + dt, &(c + k3.0 * dt));
                c += (k1.0 + (k2.0 + k3.0) * 2.0 + k4.0) * (dt / 6.0);
                u += (k1.1 + (k2.1 + k3.1) * 2.0 + k4.1) * (dt / 6.0);
            }
            BodyMotion {
                phi_b: Rotation3::from_matrix(&c).scaled_axis(),
                dv_b: u,
            }
        }

        /// The halves' exact integrals (Simpson's rule is exact for cubics).
        fn increments(&self, h: f64) -> HalfIncrements {
            let half = |c: &[Vector3<f64>; 4], t0: f64| {
                let t1 = t0 + h / 2.0;
                let m = Self::at(c, 0.5 * (t0 + t1)) * 4.0;
                (Self::at(c, t0) + m + Self::at(c, t1)) * (h / 12.0)
            };
            HalfIncrements {
                d_theta_b: [half(&self.w, 0.0), half(&self.w, h / 2.0)],
                d_v_b: [half(&self.f, 0.0), half(&self.f, h / 2.0)],
            }
        }
    }

    #[test]
    fn the_corrected_step_is_off_by_the_fifth_power_of_the_step() {
        // A tumbling, jerking body (rates near 1 rad/s, g-sized forces): halving the step cuts
        // the rotation vector's and velocity's errors by about 32; without the coning and
        // sculling terms by about 8 (third order), and far larger.
        let v = |x: f64, y: f64, z: f64| Vector3::new(x, y, z);
        let body = Cubic {
            w: [
                v(0.9, -0.4, 0.6),
                v(-0.7, 1.1, 0.3),
                v(0.5, 0.2, -0.8),
                v(0.3, -0.6, 0.4),
            ],
            f: [
                v(1.0, -2.0, 9.8),
                v(0.6, 0.9, -1.2),
                v(-0.8, 0.4, 0.7),
                v(0.2, 0.5, -0.3),
            ],
        };
        let errors = |h: f64| {
            let exact = body.exact(h);
            let inc = body.increments(h);
            let step = inc.lines().body_step();
            let plain_phi = inc.d_theta_b[0] + inc.d_theta_b[1];
            // The rotation compensation alone: no sculling, no higher terms.
            let plain_dv =
                inc.d_v_b[0] + inc.d_v_b[1] + plain_phi.cross(&(inc.d_v_b[0] + inc.d_v_b[1])) * 0.5;
            [
                (step.phi_b - exact.phi_b).norm(),
                (step.dv_b - exact.dv_b).norm(),
                (plain_phi - exact.phi_b).norm(),
                (plain_dv - exact.dv_b).norm(),
            ]
        };
        let (coarse, fine) = (errors(0.1), errors(0.05));
        for (what, i) in [("phi", 0), ("dv", 1)] {
            let ratio = coarse[i] / fine[i];
            assert!(ratio > 26.0 && ratio < 40.0, "{what}: ratio {ratio}");
            let plain = coarse[i + 2] / fine[i + 2];
            assert!(
                plain > 6.0 && plain < 10.0,
                "{what} uncorrected: ratio {plain}"
            );
            assert!(coarse[i + 2] > 100.0 * coarse[i], "{what}: {coarse:?}");
        }
    }

    /// `theta` of the unit quaternion `q` (its rotation angle).
    fn angle_of(q: &nalgebra::Quaternion<f64>) -> f64 {
        2.0 * q.imag().norm().atan2(q.w.abs())
    }

    #[test]
    fn classical_coning_is_followed_to_its_closed_form_and_not_without_the_coning_term() {
        // The body cones at 2 deg half-angle at 1 Hz: q(t) = [cos b/2, sin b/2 (cos Wt, sin Wt,
        // 0)], w^b = (-W sin b sin Wt, W sin b cos Wt, -W (1 - cos b)), its increments exact.
        // After 10 s at 100 Hz the corrected update is within 3e-9 rad of q(t) (1.2e-9), and
        // 16 times closer at 200 Hz (fourth order); the plain sum of the increments is 2.5e-5
        // off (second order).
        let (b, w) = (2f64.to_radians(), std::f64::consts::TAU);
        let truth = |t: f64| {
            let s = (0.5 * b).sin();
            Quaternion::new((0.5 * b).cos(), s * (w * t).cos(), s * (w * t).sin(), 0.0)
        };
        let increment = |t0: f64, t1: f64| {
            Vector3::new(
                b.sin() * ((w * t1).cos() - (w * t0).cos()),
                b.sin() * ((w * t1).sin() - (w * t0).sin()),
                -w * (1.0 - b.cos()) * (t1 - t0),
            )
        };
        let error_after_10_s = |h: f64, coning: bool| {
            let n = (10.0 / h).round() as usize;
            let mut q = truth(0.0);
            for k in 0..n {
                let t0 = k as f64 * h;
                let halves = HalfIncrements {
                    d_theta_b: [increment(t0, t0 + h / 2.0), increment(t0 + h / 2.0, t0 + h)],
                    d_v_b: [Vector3::zeros(); 2],
                };
                let phi = if coning {
                    halves.lines().body_step().phi_b
                } else {
                    halves.d_theta_b[0] + halves.d_theta_b[1]
                };
                q *= quaternion_of_rotation(&phi);
            }
            angle_of(&(truth(n as f64 * h).conjugate() * q))
        };
        let (at_100, at_200) = (error_after_10_s(0.01, true), error_after_10_s(0.005, true));
        assert!(at_100 < 3e-9, "{at_100:e}");
        assert!(at_100 / at_200 > 12.0, "{at_100:e} then {at_200:e}");
        let plain = error_after_10_s(0.01, false);
        assert!(plain > 1e-5, "without the coning term: {plain:e}");
    }

    #[test]
    fn classical_sculling_is_followed_and_not_without_the_sculling_terms() {
        // The body rolls 2 deg at 1 Hz, theta = b sin Wt, while it is shaken 1 m/s^2 along the
        // reference y axis in phase: the true velocity change is (0, (1 - cos WT) / W, 0), and a
        // force and rate in phase rectify into z for an update without the sculling terms.
        // After 10 s at 100 Hz the corrected update is within 1e-8 m/s of it (5.5e-9), and 16
        // times closer at 200 Hz; with the rotation compensation alone it is 1.1e-4 m/s off.
        let (b, w) = (2f64.to_radians(), std::f64::consts::TAU);
        let roll =
            |t: f64| nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), b * (w * t).sin());
        let f_b = |t: f64| roll(t).inverse() * Vector3::new(0.0, (w * t).sin(), 0.0);
        // Simpson's rule on 32 pieces: 1e-15 of a half step's increment.
        let integral = |t0: f64, t1: f64| super::super::simpson(t0, t1, 32, f_b);
        let angle =
            |t0: f64, t1: f64| Vector3::new(b * ((w * t1).sin() - (w * t0).sin()), 0.0, 0.0);
        let error_after_10_s = |h: f64, sculling: bool| {
            let n = (10.0 / h).round() as usize;
            let mut v = Vector3::zeros();
            for k in 0..n {
                let t0 = k as f64 * h;
                let tm = t0 + h / 2.0;
                let halves = HalfIncrements {
                    d_theta_b: [angle(t0, tm), angle(tm, t0 + h)],
                    d_v_b: [integral(t0, tm), integral(tm, t0 + h)],
                };
                let dv_b = if sculling {
                    halves.lines().body_step().dv_b
                } else {
                    let (alpha, nu) = (
                        halves.d_theta_b[0] + halves.d_theta_b[1],
                        halves.d_v_b[0] + halves.d_v_b[1],
                    );
                    nu + alpha.cross(&nu) * 0.5
                };
                v += roll(t0) * dv_b;
            }
            let t = n as f64 * h;
            (v - Vector3::new(0.0, (1.0 - (w * t).cos()) / w, 0.0)).norm()
        };
        let (at_100, at_200) = (error_after_10_s(0.01, true), error_after_10_s(0.005, true));
        assert!(at_100 < 1e-8, "{at_100:e}");
        assert!(at_100 / at_200 > 12.0, "{at_100:e} then {at_200:e}");
        let plain = error_after_10_s(0.01, false);
        assert!(plain > 5e-5, "without the sculling terms: {plain:e}");
    }
}
