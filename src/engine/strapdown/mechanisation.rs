//! The navigation computer of the exact run: its state, its equations on the Earth of the
//! scenario (module doc of [`super`]), and one classical Runge-Kutta step of them.

use super::plan::{PlannedStep, Reading};
use crate::engine::earth::{EarthModel, EARTH_RATE_RAD_S, WGS84_A_M, WGS84_F};
use nalgebra::{Quaternion, SVector, UnitQuaternion, Vector3};

/// The integrated state: attitude quaternion `[w, i, j, k]` (body to computed navigation
/// frame), `v_E`, `v_N`, latitude, longitude, and the accumulated angle `int eps^n dt` (E, N, U).
pub(super) type State = SVector<f64, 11>;

pub(super) const Q: usize = 0;
pub(super) const V: usize = 4;
pub(super) const LAT: usize = 6;
pub(super) const LON: usize = 7;
pub(super) const ACC: usize = 8;

/// The Earth about a base latitude `L0`: what the navigation computer needs at a stage's
/// latitude `L0 + d`, from a Taylor series in `d`, re-based ([`LocalEarth`]) whenever `|d|`
/// passes [`REBASE_RAD`]. So the latitude's sine and cosine, a square root and three divisions
/// are taken about once in 64 m of latitude error, where each of a step's four stages took two,
/// one and five. The series' first left-out terms at `|d| = 1e-5`: `d^4 / 24` of the sine and
/// cosine (4e-22), about `3 e^2 d^2` of the reciprocal radii (2e-12 of them) and
/// `sec L (tan^2 L + sec^2 L) d^2 / 2` of the secant (2e-10 of it at 45 deg): the transport
/// rates `v / R` they scale are 1.6e-7 rad/s per m/s, so at most 1e-17 rad/s per m/s is left
/// out. (Holding the base latitude, the series' first term alone, is a first-order error: it
/// moved the 72 h position error by 1e-5 of itself.) The gravity is not needed: the height is
/// held, so the up component of the specific force is never integrated.
#[derive(Clone, Copy, Debug)]
pub(super) struct StepEarth {
    latitude_rad: f64,
    sin_l: f64,
    cos_l: f64,
    /// `1 / R_M`, `1 / R_N` and `sec L`, with their derivatives in `L`.
    inv_r_m: f64,
    inv_r_n: f64,
    sec_l: f64,
    d_inv_r_m: f64,
    d_inv_r_n: f64,
    d_sec_l: f64,
}

/// The Earth at one stage of a step: `sin L`, `cos L`, `1 / R_M`, `1 / R_N`, `sec L`.
#[derive(Clone, Copy, Debug)]
struct StageEarth {
    sin_l: f64,
    cos_l: f64,
    inv_r_m: f64,
    inv_r_n: f64,
    sec_l: f64,
}

impl StepEarth {
    fn at(model: EarthModel, latitude_rad: f64) -> Self {
        let (sin_l, cos_l) = latitude_rad.sin_cos();
        // R_N = a / w and R_M = a (1 - e2) / w^3, w = sqrt(1 - e2 sin^2 L), as in
        // `EarthModel::at_latitude`; so (1/R_N)' = (1/R_N) w'/w, (1/R_M)' = 3 (1/R_M) w'/w,
        // with w'/w = -e2 sin L cos L / w^2.
        let (inv_r_m, inv_r_n, dw_w) = match model {
            EarthModel::Sphere => (1.0 / WGS84_A_M, 1.0 / WGS84_A_M, 0.0),
            EarthModel::Wgs84 => {
                let e2 = WGS84_F * (2.0 - WGS84_F);
                let w2 = 1.0 - e2 * sin_l * sin_l;
                let w = w2.sqrt();
                (
                    w2 * w / (WGS84_A_M * (1.0 - e2)),
                    w / WGS84_A_M,
                    -e2 * sin_l * cos_l / w2,
                )
            }
        };
        let sec_l = 1.0 / cos_l;
        Self {
            latitude_rad,
            sin_l,
            cos_l,
            inv_r_m,
            inv_r_n,
            sec_l,
            d_inv_r_m: 3.0 * inv_r_m * dw_w,
            d_inv_r_n: inv_r_n * dw_w,
            d_sec_l: sec_l * sin_l * sec_l,
        }
    }

    /// The Earth at latitude `lat`, near the step's first.
    fn near(&self, lat: f64) -> StageEarth {
        let d = lat - self.latitude_rad;
        let half_d2 = 0.5 * d * d;
        let d_less = d * (1.0 - half_d2 / 3.0);
        StageEarth {
            sin_l: self.sin_l * (1.0 - half_d2) + self.cos_l * d_less,
            cos_l: self.cos_l * (1.0 - half_d2) - self.sin_l * d_less,
            inv_r_m: self.inv_r_m + self.d_inv_r_m * d,
            inv_r_n: self.inv_r_n + self.d_inv_r_n * d,
            sec_l: self.sec_l + self.d_sec_l * d,
        }
    }
}

/// The top two rows of the rotation matrix of the quaternion `[w, x, y, z]` after normalising
/// it (a stage's quaternion is off unit by about `(w h)^2`): the usual products over `|q|^2`.
/// Only E and N are integrated, so the third row is never needed.
fn east_north_rows_of(w: f64, x: f64, y: f64, z: f64) -> nalgebra::Matrix2x3<f64> {
    let s = 2.0 / (w * w + x * x + y * y + z * z);
    let (xx, yy, zz) = (x * x * s, y * y * s, z * z * s);
    let (xy, xz, yz) = (x * y * s, x * z * s, y * z * s);
    let (wx, wy, wz) = (w * x * s, w * y * s, w * z * s);
    nalgebra::Matrix2x3::new(
        1.0 - yy - zz,
        xy - wz,
        xz + wy,
        xy + wz,
        1.0 - xx - zz,
        yz - wx,
    )
}

/// The navigation computer's equations: the state's derivative for a reading, on the Earth at
/// the stage's own computed latitude (from the step's [`StepEarth`]).
fn derivative(x: &State, reading: &Reading, step_earth: &StepEarth) -> State {
    let q = Quaternion::new(x[Q], x[Q + 1], x[Q + 2], x[Q + 3]);
    let (v_e, v_n) = (x[V], x[V + 1]);
    let earth = step_earth.near(x[LAT]);
    let w_ie_n = Vector3::new(
        0.0,
        EARTH_RATE_RAD_S * earth.cos_l,
        EARTH_RATE_RAD_S * earth.sin_l,
    );
    let v_n_over_r_m = v_n * earth.inv_r_m;
    let v_e_over_r_n = v_e * earth.inv_r_n;
    let w_en_n = Vector3::new(
        -v_n_over_r_m,
        v_e_over_r_n,
        v_e_over_r_n * earth.sin_l * earth.sec_l,
    );
    let pure = |w: Vector3<f64>| Quaternion::from_parts(0.0, w);
    let q_dot = (q * pure(reading.w_ib_b) - pure(w_ie_n + w_en_n) * q) * 0.5;
    let f_en = east_north_rows_of(x[Q], x[Q + 1], x[Q + 2], x[Q + 3]) * reading.f_b;
    // (2 w_ie^n + w_en^n) x [v_E, v_N, 0], its E and N components.
    let w = 2.0 * w_ie_n + w_en_n;
    let mut dx = State::zeros();
    dx.fixed_rows_mut::<4>(Q)
        .copy_from(&q_dot.coords.xyzw_to_wxyz());
    dx[V] = f_en.x + w.z * v_n;
    dx[V + 1] = f_en.y - w.z * v_e;
    dx[LAT] = v_n_over_r_m;
    dx[LON] = v_e_over_r_n * earth.sec_l;
    dx.fixed_rows_mut::<3>(ACC).copy_from(&reading.eps_n);
    dx
}

/// `[i, j, k, w]` (nalgebra's storage) as `[w, i, j, k]`.
pub(super) trait WxyzOrder {
    fn xyzw_to_wxyz(&self) -> nalgebra::Vector4<f64>;
}

impl WxyzOrder for nalgebra::Vector4<f64> {
    fn xyzw_to_wxyz(&self) -> nalgebra::Vector4<f64> {
        nalgebra::Vector4::new(self[3], self[0], self[1], self[2])
    }
}

pub(super) fn quaternion_of(x: &State) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(x[Q], x[Q + 1], x[Q + 2], x[Q + 3]))
}

/// How far the computed latitude may move from [`StepEarth`]'s base before it is re-based, rad
/// (64 m).
pub(super) const REBASE_RAD: f64 = 1e-5;

/// The Earth the navigation computer takes its latitude's terms from: [`StepEarth`] about a
/// base latitude, re-based when the computed latitude has moved [`REBASE_RAD`] from it.
pub(super) struct LocalEarth {
    model: EarthModel,
    base: StepEarth,
}

impl LocalEarth {
    /// The Earth of `model` about `latitude_rad`.
    pub(super) fn new(model: EarthModel, latitude_rad: f64) -> Self {
        Self {
            model,
            base: StepEarth::at(model, latitude_rad),
        }
    }

    /// The series for a step starting at `latitude_rad` (a step moves it by about 1e-9 rad).
    fn around(&mut self, latitude_rad: f64) -> &StepEarth {
        if (latitude_rad - self.base.latitude_rad).abs() > REBASE_RAD {
            self.base = StepEarth::at(self.model, latitude_rad);
        }
        &self.base
    }
}

/// One classical Runge-Kutta step of the navigation computer over `step`, the quaternion
/// normalised after it.
pub(super) fn rk4_step(x: &mut State, step: &PlannedStep, local_earth: &mut LocalEarth) {
    let h = step.h_s;
    let earth = local_earth.around(x[LAT]);
    let k1 = derivative(x, &step.start, earth);
    let k2 = derivative(&(*x + k1 * (0.5 * h)), &step.middle, earth);
    let k3 = derivative(&(*x + k2 * (0.5 * h)), &step.middle, earth);
    let k4 = derivative(&(*x + k3 * h), &step.end, earth);
    *x += (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
    let q = quaternion_of(x);
    x.fixed_rows_mut::<4>(Q).copy_from(&q.coords.xyzw_to_wxyz());
}
