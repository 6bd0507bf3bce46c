//! The stationary navigation error model of `docs/model.md` (eq. 5, 6 for a vehicle at rest).
//!
//! The state is `phi` (platform misalignment, rad, E/N/U), `dv` (velocity error, m/s, E/N),
//! `dL` and `dlambda` (latitude and longitude error, rad), augmented with the accumulated angle
//! `int_0^t eps^n dt` (rad, E/N/U), the paper's "accumulated error angle". For a vehicle at rest
//! the model is linear and time-invariant, `x' = A x + b(t)`, so it is propagated exactly by
//! matrix exponentials; only the forcing `b(t)` needs quadrature.

use super::earth::EarthAtLatitude;
use nalgebra::{SMatrix, SVector, Vector2, Vector3};

/// Number of states: phi (3), dv (2), dL, dlambda, accumulated angle (3).
pub const STATE_DIM: usize = 10;
/// The state as a vector, in the order of [`NavErrorState`].
pub type StateVector = SVector<f64, STATE_DIM>;
/// A map between state vectors.
pub type StateMatrix = SMatrix<f64, STATE_DIM, STATE_DIM>;

const PHI: usize = 0;
const DV: usize = 3;
const DLAT: usize = 5;
const DLON: usize = 6;
const ACC: usize = 7;

/// The navigation error state at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NavErrorState {
    /// Platform misalignment `phi`, rad, East-North-Up.
    pub phi_n: Vector3<f64>,
    /// Velocity error `dv`, m/s, East-North (`dv_U` is held at zero).
    pub dv_n: Vector2<f64>,
    /// Latitude error `dL`, rad.
    pub dlat_rad: f64,
    /// Longitude error `dlambda`, rad.
    pub dlon_rad: f64,
    /// Accumulated error angle `int_0^t eps^n dt`, rad, East-North-Up. Note the sign: `phi`
    /// first grows like minus this.
    pub eps_integral_n: Vector3<f64>,
}

impl NavErrorState {
    /// Reads a state vector.
    pub fn from_vector(x: &StateVector) -> Self {
        Self {
            phi_n: x.fixed_rows::<3>(PHI).into_owned(),
            dv_n: x.fixed_rows::<2>(DV).into_owned(),
            dlat_rad: x[DLAT],
            dlon_rad: x[DLON],
            eps_integral_n: x.fixed_rows::<3>(ACC).into_owned(),
        }
    }

    /// Writes the state as a vector.
    pub fn to_vector(&self) -> StateVector {
        let mut x = StateVector::zeros();
        x.fixed_rows_mut::<3>(PHI).copy_from(&self.phi_n);
        x.fixed_rows_mut::<2>(DV).copy_from(&self.dv_n);
        x[DLAT] = self.dlat_rad;
        x[DLON] = self.dlon_rad;
        x.fixed_rows_mut::<3>(ACC).copy_from(&self.eps_integral_n);
        x
    }

    /// The `[north, east]` position error `[R_M dL, R_N cos L dlambda]`, m.
    pub fn position_ne_m(&self, earth: &EarthAtLatitude) -> Vector2<f64> {
        let scale = earth.metres_per_rad_north_east();
        Vector2::new(scale.x * self.dlat_rad, scale.y * self.dlon_rad)
    }

    /// Horizontal position error `sqrt((R_M dL)^2 + (R_N cos L dlambda)^2)`, m.
    pub fn position_error_m(&self, earth: &EarthAtLatitude) -> f64 {
        let ne = self.position_ne_m(earth);
        ne.x.hypot(ne.y)
    }
}

/// The system matrix `A` of the stationary error model, `x' = A x + b`:
///
/// ```text
/// phi'  = -w_ie^n x phi + dw_in^n - eps^n
/// dv'   =  f^n x phi - 2 w_ie^n x dv + nabla^n        (E, N; dv_U = 0)
/// dL'   =  dv_N / R_M,   dlambda' = dv_E / (R_N cos L)
/// dw_in^n = [0, -w_ie sin L dL, w_ie cos L dL] + [-dv_N/R_M, dv_E/R_N, dv_E tan L / R_N]
/// ```
pub fn error_dynamics_matrix(earth: &EarthAtLatitude) -> StateMatrix {
    let (sin_l, cos_l) = earth.latitude_rad.sin_cos();
    let w_ie_n = earth.w_ie_n();
    let (w_n, w_u) = (w_ie_n.y, w_ie_n.z);
    let (rm, rn, g) = (earth.r_m_m, earth.r_n_m, earth.g_mps2);
    let mut a = StateMatrix::zeros();
    // phi' = -w x phi: w = [0, w_n, w_u].
    a[(PHI, PHI + 1)] = w_u;
    a[(PHI, PHI + 2)] = -w_n;
    a[(PHI + 1, PHI)] = -w_u;
    a[(PHI + 2, PHI)] = w_n;
    // + dw_in^n.
    a[(PHI, DV + 1)] = -1.0 / rm;
    a[(PHI + 1, DLAT)] = -w_u;
    a[(PHI + 1, DV)] = 1.0 / rn;
    a[(PHI + 2, DLAT)] = w_n;
    a[(PHI + 2, DV)] = sin_l / cos_l / rn;
    // dv' = f x phi - 2 w x dv, f = [0, 0, g].
    a[(DV, PHI + 1)] = -g;
    a[(DV + 1, PHI)] = g;
    a[(DV, DV + 1)] = 2.0 * w_u;
    a[(DV + 1, DV)] = -2.0 * w_u;
    a[(DLAT, DV + 1)] = 1.0 / rm;
    a[(DLON, DV)] = 1.0 / (rn * cos_l);
    a
}

/// The forcing `b` for a drift `eps^n` (rad/s) and force error `nabla^n` (m/s^2): `-eps^n` into
/// `phi'`, the horizontal `nabla^n` into `dv'`, `+eps^n` into the accumulated angle.
pub fn forcing_vector(eps_n: &Vector3<f64>, nabla_n: &Vector3<f64>) -> StateVector {
    let mut b = StateVector::zeros();
    b.fixed_rows_mut::<3>(PHI).copy_from(&(-eps_n));
    b[DV] = nabla_n.x;
    b[DV + 1] = nabla_n.y;
    b.fixed_rows_mut::<3>(ACC).copy_from(eps_n);
    b
}

/// Gauss-Legendre nodes on [-1, 1], 8 points.
const GL_NODES: [f64; 8] = [
    -0.960_289_856_497_536_3,
    -0.796_666_477_413_626_7,
    -0.525_532_409_916_329,
    -0.183_434_642_495_649_8,
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
/// Gauss-Legendre weights matching [`GL_NODES`].
const GL_WEIGHTS: [f64; 8] = [
    0.101_228_536_290_376_3,
    0.222_381_034_453_374_5,
    0.313_706_645_877_887_3,
    0.362_683_783_378_362,
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];
/// Quadrature nodes per interval.
pub const NODES_PER_INTERVAL: usize = GL_NODES.len();

/// The exact propagation of the error model over an interval of length `h`:
/// `x(h) = e^{A h} x(0) + int_0^h e^{A (h - s)} b(s) ds`, the integral by 8-point
/// Gauss-Legendre quadrature.
#[derive(Clone, Debug)]
pub struct IntervalMap {
    /// Interval length, s.
    pub h_s: f64,
    /// `e^{A h}`.
    pub transition: StateMatrix,
    /// Offsets of the quadrature nodes from the interval start, s.
    pub node_offsets_s: [f64; NODES_PER_INTERVAL],
    /// `w_k e^{A (h - s_k)}`, the weight folded in.
    pub node_maps: [StateMatrix; NODES_PER_INTERVAL],
}

impl IntervalMap {
    /// Builds the map for `A` over `h_s`.
    pub fn new(a: &StateMatrix, h_s: f64) -> Self {
        let half = 0.5 * h_s;
        let node_offsets_s = GL_NODES.map(|x| half * (1.0 + x));
        let mut node_maps = [StateMatrix::zeros(); NODES_PER_INTERVAL];
        for (k, map) in node_maps.iter_mut().enumerate() {
            *map = (a * (h_s - node_offsets_s[k])).exp() * (GL_WEIGHTS[k] * half);
        }
        Self {
            h_s,
            transition: (a * h_s).exp(),
            node_offsets_s,
            node_maps,
        }
    }

    /// The forced part `int_0^h e^{A (h - s)} b(s) ds` for the forcing at the nodes.
    pub fn forced_response(
        &self,
        forcing_at_nodes: &[StateVector; NODES_PER_INTERVAL],
    ) -> StateVector {
        let mut g = StateVector::zeros();
        for (map, b) in self.node_maps.iter().zip(forcing_at_nodes) {
            g += map * b;
        }
        g
    }
}

/// `e^{A tau} v` by the Taylor series applied to the vector, summed until a term no longer
/// changes the sum: the cheap exponential a cut piece's parts need (a matrix exponential for
/// every part of every cut piece cost seconds on a swaying ship, whose body rates cross zero
/// several times a sway period). The error model's fastest mode is the Schuler frequency,
/// `1.24e-3` rad/s, so over a piece (at most 120 s) the terms fall at least as fast as
/// `0.15^k / k!`.
pub fn exp_times(a: &StateMatrix, tau_s: f64, v: &StateVector) -> StateVector {
    let mut sum = *v;
    let mut term = *v;
    for k in 1..MAX_TAYLOR_TERMS {
        term = a * term * (tau_s / k as f64);
        let before = sum;
        sum += term;
        if sum == before {
            break;
        }
    }
    sum
}

/// Most terms [`exp_times`] sums (it stops earlier as soon as a term adds nothing).
const MAX_TAYLOR_TERMS: usize = 40;

/// The powers `A^n` of the error model's matrix applied to a drift's forcing, for sums
/// `sum_j e^{A tau_j} b(eps_j)` over many nodes at once, where `b(eps) = E eps` is
/// [`forcing_vector`] of a drift alone (`-eps` into `phi'`, `+eps` into the accumulated angle):
/// `sum_n (A^n E) (sum_j tau_j^n / n! eps_j)`, one 10x3 product a term for all the nodes where
/// [`exp_times`] takes a 10x10 one a term for each node.
#[derive(Clone, Debug)]
pub struct TaylorPowers {
    powers: Vec<SMatrix<f64, STATE_DIM, 3>>,
}

impl TaylorPowers {
    /// `A^n E` for `n` in `0 .. MAX_TAYLOR_TERMS`.
    pub fn of(a: &StateMatrix) -> Self {
        let mut e = SMatrix::<f64, STATE_DIM, 3>::zeros();
        for i in 0..3 {
            e[(PHI + i, i)] = -1.0;
            e[(ACC + i, i)] = 1.0;
        }
        let mut powers = Vec::with_capacity(MAX_TAYLOR_TERMS);
        for _ in 0..MAX_TAYLOR_TERMS {
            powers.push(e);
            e = a * e;
        }
        Self { powers }
    }

    /// `sum_j e^{A tau_j} b(eps_j)` for the `(tau_j, eps_j)` of `nodes` (`eps_j` a drift, rad/s,
    /// times its quadrature weight), the series summed until a term no longer changes the sum
    /// (as [`exp_times`] does, whose terms fall as fast).
    pub fn sum_exp_times_drift(&self, nodes: &[(f64, Vector3<f64>)]) -> StateVector {
        let mut coefficients: smallvec::SmallVec<[f64; 32]> = smallvec::smallvec![1.0; nodes.len()];
        let mut sum = StateVector::zeros();
        for (n, power) in self.powers.iter().enumerate() {
            let mut moment = Vector3::zeros();
            for ((tau_s, eps), c) in nodes.iter().zip(&mut coefficients) {
                if n > 0 {
                    *c *= tau_s / n as f64;
                }
                moment += eps * *c;
            }
            let before = sum;
            sum += power * moment;
            if n > 0 && sum == before {
                break;
            }
        }
        sum
    }
}

/// The 8-point Gauss-Legendre rule on `(start_s, end_s)`: each node's time and weight, s.
pub fn gauss_legendre_on(start_s: f64, end_s: f64) -> [(f64, f64); NODES_PER_INTERVAL] {
    let half = 0.5 * (end_s - start_s);
    std::array::from_fn(|k| (start_s + half * (1.0 + GL_NODES[k]), GL_WEIGHTS[k] * half))
}

/// The forced response `int_0^h e^{A (h - s)} b(s) ds` of an interval whose forcing `b` has
/// kinks at `cuts` (offsets, sorted, strictly inside): 8-point Gauss-Legendre on each part
/// between kinks, `e^{A (h - s_k)}` applied by [`exp_times`], so no interval map is built.
pub fn forced_response_in_parts(
    a: &StateMatrix,
    h_s: f64,
    cuts: &[f64],
    mut forcing_at: impl FnMut(f64) -> StateVector,
) -> StateVector {
    let mut g = StateVector::zeros();
    let mut start_s = 0.0;
    for &end_s in cuts.iter().chain(std::iter::once(&h_s)) {
        let half = 0.5 * (end_s - start_s);
        for (x, w) in GL_NODES.iter().zip(GL_WEIGHTS) {
            let s = start_s + half * (1.0 + x);
            g += exp_times(a, h_s - s, &forcing_at(s)) * (w * half);
        }
        start_s = end_s;
    }
    g
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::earth::EarthModel;
    use approx::assert_relative_eq;

    #[test]
    fn gauss_legendre_weights_sum_to_two_and_integrate_x14() {
        assert_relative_eq!(GL_WEIGHTS.iter().sum::<f64>(), 2.0, epsilon = 1e-14);
        let x14: f64 = GL_NODES
            .iter()
            .zip(GL_WEIGHTS)
            .map(|(x, w)| w * x.powi(14))
            .sum();
        assert_relative_eq!(x14, 2.0 / 15.0, epsilon = 1e-14);
    }

    #[test]
    fn summed_taylor_powers_are_each_drift_node_propagated_by_the_matrix_exponential() {
        let a = error_dynamics_matrix(&EarthModel::Wgs84.at_latitude(0.7));
        let nodes: Vec<(f64, Vector3<f64>)> = (0..12)
            .map(|j| {
                let tau_s = 0.3 * j as f64;
                (
                    tau_s,
                    Vector3::new(1e-7, -2e-7 * tau_s, 3e-8 + 1e-9 * j as f64),
                )
            })
            .collect();
        let want: StateVector = nodes
            .iter()
            .map(|(tau_s, eps)| (a * *tau_s).exp() * forcing_vector(eps, &Vector3::zeros()))
            .sum();
        let got = TaylorPowers::of(&a).sum_exp_times_drift(&nodes);
        for i in 0..STATE_DIM {
            assert!(
                (got[i] - want[i]).abs() <= 1e-13 * want.amax(),
                "state {i}: {:e} vs {:e}",
                got[i],
                want[i]
            );
        }
        // The dv and position states are reached only through A: a sum that stopped at the
        // first term would leave them at zero.
        assert!(want[DV].abs() > 1e-12 * want.amax());
    }

    #[test]
    fn exp_times_is_the_matrix_exponential_over_a_piece() {
        let earth = EarthModel::Wgs84.at_latitude(0.7);
        let a = error_dynamics_matrix(&earth);
        let v =
            StateVector::from_fn(|i, _| (i as f64 + 1.0) * if i % 2 == 0 { 1e-6 } else { -3e-5 });
        for tau in [0.01, 3.0, 120.0] {
            let want = (a * tau).exp() * v;
            let got = exp_times(&a, tau, &v);
            for i in 0..STATE_DIM {
                assert!(
                    (got[i] - want[i]).abs() <= 1e-13 * want[i].abs() + 1e-25,
                    "tau {tau}, state {i}: {} vs {}",
                    got[i],
                    want[i]
                );
            }
        }
    }

    #[test]
    fn forced_response_in_parts_is_the_interval_maps_on_a_smooth_forcing() {
        let earth = EarthModel::Sphere.at_latitude(0.3);
        let a = error_dynamics_matrix(&earth);
        let b = |s: f64| StateVector::from_fn(|i, _| (0.05 * s + i as f64).sin() * 1e-7);
        let map = IntervalMap::new(&a, 20.0);
        let whole = map.forced_response(&map.node_offsets_s.map(b));
        let parts = forced_response_in_parts(&a, 20.0, &[3.0, 11.5], b);
        for i in 0..STATE_DIM {
            assert!(
                (parts[i] - whole[i]).abs() <= 1e-12 * whole.amax(),
                "state {i}"
            );
        }
    }

    #[test]
    fn dynamics_matrix_has_the_schuler_frequency() {
        let earth = EarthModel::Sphere.at_latitude(0.0);
        let a = error_dynamics_matrix(&earth);
        // East tilt drives North velocity, which drives the East tilt back: -g/R.
        assert_relative_eq!(a[(PHI, DV + 1)] * a[(DV + 1, PHI)], -9.80665 / 6_378_137.0);
    }
}
