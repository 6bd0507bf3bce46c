//! The navigation computer of the exact run: its state, and its update of it by one step's
//! coning- and sculling-corrected increments on the Earth of the scenario (module doc of
//! [`super`]).

use super::increments::{quaternion_of_rotation, rotate, PlannedStep};
use crate::engine::earth::{EarthModel, EARTH_RATE_RAD_S, WGS84_A_M, WGS84_F};
use nalgebra::{Quaternion, UnitQuaternion, Vector2, Vector3};

/// The navigation computer's state.
#[derive(Clone, Copy, Debug)]
pub(super) struct State {
    /// Body to computed navigation frame, unit.
    pub(super) q_b_n: Quaternion<f64>,
    /// `v_E`, `v_N`, m/s.
    pub(super) v_en_mps: Vector2<f64>,
    pub(super) latitude_rad: f64,
    pub(super) longitude_rad: f64,
    /// The accumulated angle `int eps^n dt` (E, N, U), rad.
    pub(super) acc_n_rad: Vector3<f64>,
    /// The last step's mean rate of `v_E`, `v_N`, m/s^2: the step's middle velocity is taken
    /// half a step on from its start at this rate.
    pub(super) dv_dt_en_mps2: Vector2<f64>,
}

/// The Earth about a base latitude `L0`: what the navigation computer needs at a step's
/// middle latitude `L0 + d`, from a Taylor series in `d`, re-based ([`LocalEarth`]) whenever
/// `|d|` passes [`REBASE_RAD`]. So the latitude's sine and cosine, a square root and three
/// divisions are taken about once in 64 m of latitude error, not at every step. The series' first left-out terms at `|d| = 1e-5`: `d^4 / 24` of the sine and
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

/// The Earth at one step's middle: `sin L`, `cos L`, `1 / R_M`, `1 / R_N`, `sec L`.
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

    /// The series for a step at `latitude_rad` (a step moves it by about 1e-9 rad).
    fn around(&mut self, latitude_rad: f64) -> &StepEarth {
        if (latitude_rad - self.base.latitude_rad).abs() > REBASE_RAD {
            self.base = StepEarth::at(self.model, latitude_rad);
        }
        &self.base
    }
}

/// One update of the navigation computer by `step` (`docs/model.md`, "The exact strapdown"):
///
/// ```text
/// zeta = w_in^n h,    q <- q(-zeta) q q_b      (q_b: the body's turn over the step)
/// v    <- v + (I - [zeta x] / 2) C dv^b - h (2 w_ie^n + w_en^n) x v      (E and N)
/// L    <- L + h (v_N + v_N') / (2 R_M),   lambda <- lambda + h (v_E + v_E') sec L / (2 R_N)
/// ```
///
/// with `C` the attitude at the step's start, the Earth and transport rates and the Coriolis
/// term at the step's middle (its velocity and latitude taken half a step on from the start at
/// the last step's rates), and the navigation frame's turn over the step, `zeta`, applied to
/// the velocity increment as `int (I - [zeta(t) x]) dt`'s first order (its second,
/// `zeta^2 / 6` of 1e-6 rad at 100 Hz, is about 1e-13 of the step's velocity increment).
pub(super) fn update(x: &mut State, step: &PlannedStep, local_earth: &mut LocalEarth) {
    let h = step.h_s;
    let v_mid = x.v_en_mps + x.dv_dt_en_mps2 * (0.5 * h);
    let base = local_earth.around(x.latitude_rad);
    let lat_mid = x.latitude_rad + 0.5 * h * v_mid.y * base.inv_r_m;
    let earth = base.near(lat_mid);
    let w_ie_n = Vector3::new(
        0.0,
        EARTH_RATE_RAD_S * earth.cos_l,
        EARTH_RATE_RAD_S * earth.sin_l,
    );
    let v_e_over_r_n = v_mid.x * earth.inv_r_n;
    let w_en_n = Vector3::new(
        -v_mid.y * earth.inv_r_m,
        v_e_over_r_n,
        v_e_over_r_n * earth.sin_l * earth.sec_l,
    );
    let zeta = (w_ie_n + w_en_n) * h;
    let body = step.body.motion();
    let f_n = rotate(&x.q_b_n, &body.dv_b);
    let f_n = f_n - zeta.cross(&f_n) * 0.5;
    // (2 w_ie^n + w_en^n) x [v_E, v_N, 0], its E and N components.
    let w_u = 2.0 * w_ie_n.z + w_en_n.z;
    let dv = Vector2::new(f_n.x + h * w_u * v_mid.y, f_n.y - h * w_u * v_mid.x);
    let v_mean = x.v_en_mps + dv * 0.5;
    x.v_en_mps += dv;
    x.dv_dt_en_mps2 = dv / h;
    x.latitude_rad += h * v_mean.y * earth.inv_r_m;
    x.longitude_rad += h * v_mean.x * earth.inv_r_n * earth.sec_l;
    let q = quaternion_of_rotation(&-zeta) * x.q_b_n * body.turn_b;
    // One Newton step to unit length: the products leave it off by about 1e-16.
    x.q_b_n = q * (1.5 - 0.5 * q.norm_squared());
    x.acc_n_rad += step.eps_n_dt;
}

/// The attitude of the state, as a unit quaternion.
pub(super) fn attitude_of(x: &State) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(x.q_b_n)
}
