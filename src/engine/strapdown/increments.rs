//! What the exact run's IMU hands its navigation computer for one update step: the integrals
//! of its sensed rate and specific force over the step's two halves (a real IMU's angle and
//! velocity increments), and the computer's coning and sculling corrections of them
//! (`docs/model.md`, "The exact strapdown").

use nalgebra::Vector3;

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

/// The body's motion over one update step, from its increments: the rotation vector of
/// `C_{b(end)}^{b(start)}` (rad) and `int C_{b(t)}^{b(start)} f^b dt` (m/s).
#[derive(Clone, Copy, Debug)]
pub(super) struct BodyStep {
    pub(super) phi_b: Vector3<f64>,
    pub(super) dv_b: Vector3<f64>,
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
    /// fourth order (`(w h)^2 f h` and `(w h)^3 f h`: about 1e-5 and 1e-8 m/s a step at
    /// 10 deg/s and 10 Hz), so they are kept.
    pub(super) fn body_step(&self) -> BodyStep {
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
        BodyStep {
            phi_b: a + b * 0.5 + ab * (1.0 / 12.0),
            dv_b: r + s * 0.5 + first + beta + second_third,
        }
    }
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

        fn exact(&self, h: f64) -> BodyStep {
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
            BodyStep {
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
}
