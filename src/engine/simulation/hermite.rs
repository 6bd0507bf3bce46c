//! Hermite interpolation on a piece's samples: a function known by its value and its slope at
//! the piece's ends and its 8 quadrature nodes, as the polynomial of degree 19 through all 20
//! (what [`super::rate_zeros`] takes a body rate and a gyro axis between samples from).
//!
//! With `l_j` the Lagrange basis of the sample points `u_j` (fractions of the piece),
//!
//! ```text
//! p(u) = sum_j [1 - 2 (u - u_j) l_j'(u_j)] l_j(u)^2 f_j  +  (u - u_j) l_j(u)^2 f'_j
//! ```
//!
//! where `f'_j` is the slope with respect to the fraction `u` (the time slope times the piece's
//! length). The value alone through 10 points misses a sinusoid of a third of its period over
//! the piece by about 1e-8 of it, and a harmonic of twice the frequency by 1e-5; with the slopes
//! the error falls with the 20th power of the piece's length instead of the 10th.

use super::*;
use crate::engine::navigation::gauss_legendre_on;
use smallvec::SmallVec;

/// Samples per piece: its start, its 8 quadrature nodes, its end.
pub(super) const SAMPLES: usize = NODES_PER_INTERVAL + 2;

/// The data of one function on a piece: its `SAMPLES` values, then its `SAMPLES` slopes (per
/// unit fraction of the piece).
pub(super) type HermiteData = [f64; 2 * SAMPLES];

/// The fixed sample points of a piece and what interpolating on them needs.
#[derive(Clone, Debug)]
pub(super) struct HermiteRule {
    /// The samples' times as fractions of the piece: 0, the quadrature nodes, 1.
    pub(super) fractions: [f64; SAMPLES],
    /// Barycentric weights of [`Self::fractions`]: `1 / prod_{m != j} (u_j - u_m)`.
    weights: [f64; SAMPLES],
    /// `l_j'(u_j) = sum_{m != j} 1 / (u_j - u_m)`.
    own_slopes: [f64; SAMPLES],
}

impl HermiteRule {
    /// The rule on a piece's ends and its 8 Gauss-Legendre nodes.
    pub(super) fn new() -> Self {
        let mut fractions = [0.0; SAMPLES];
        for (f, (t, _)) in fractions[1..=NODES_PER_INTERVAL]
            .iter_mut()
            .zip(gauss_legendre_on(0.0, 1.0))
        {
            *f = t;
        }
        fractions[SAMPLES - 1] = 1.0;
        let others = |j: usize| (0..SAMPLES).filter(move |&m| m != j);
        let weights = std::array::from_fn(|j| {
            1.0 / others(j)
                .map(|m| fractions[j] - fractions[m])
                .product::<f64>()
        });
        let own_slopes =
            std::array::from_fn(|j| others(j).map(|m| 1.0 / (fractions[j] - fractions[m])).sum());
        Self {
            fractions,
            weights,
            own_slopes,
        }
    }

    /// The coefficients at fraction `u`: `p(u) = sum_k c_k data_k` for any [`HermiteData`].
    pub(super) fn coefficients_at(&self, u: f64) -> HermiteData {
        let mut c = [0.0; 2 * SAMPLES];
        if let Some(j) = self.fractions.iter().position(|&f| f == u) {
            c[j] = 1.0;
            return c;
        }
        // l_j(u) = w_j L(u) / (u - u_j), L(u) = prod_m (u - u_m).
        let big_l: f64 = self.fractions.iter().map(|f| u - f).product();
        for j in 0..SAMPLES {
            let d = u - self.fractions[j];
            let l = self.weights[j] * big_l / d;
            let l2 = l * l;
            c[j] = (1.0 - 2.0 * d * self.own_slopes[j]) * l2;
            c[SAMPLES + j] = d * l2;
        }
        c
    }
}

impl HermiteRule {
    /// The coefficients of the slope (per unit fraction) at `u`: `p'(u) = sum_k c_k data_k`.
    pub(super) fn slope_coefficients_at(&self, u: f64) -> HermiteData {
        let mut c = [0.0; 2 * SAMPLES];
        if let Some(j) = self.fractions.iter().position(|&f| f == u) {
            c[SAMPLES + j] = 1.0;
            return c;
        }
        let big_l: f64 = self.fractions.iter().map(|f| u - f).product();
        let inverse_sum: f64 = self.fractions.iter().map(|f| 1.0 / (u - f)).sum();
        for j in 0..SAMPLES {
            let d = u - self.fractions[j];
            let l = self.weights[j] * big_l / d;
            // l_j'(u) = l_j(u) sum_{m != j} 1 / (u - u_m).
            let dl = l * (inverse_sum - 1.0 / d);
            let a = 1.0 - 2.0 * d * self.own_slopes[j];
            c[j] = -2.0 * self.own_slopes[j] * l * l + a * 2.0 * l * dl;
            c[SAMPLES + j] = l * l + 2.0 * d * l * dl;
        }
        c
    }
}

/// The cubic through `(0, p0)` and `(1, p1)` with slopes `d0` and `d1` (per unit of its
/// parameter) at `t`.
fn cubic_hermite(p0: f64, d0: f64, p1: f64, d1: f64, t: f64) -> f64 {
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * p0
        + (t3 - 2.0 * t2 + t) * d0
        + (-2.0 * t3 + 3.0 * t2) * p1
        + (t3 - t2) * d1
}

/// Where the cubic through `(0, p0)` and `(1, p1)` with slopes `d0` and `d1` changes sign in
/// `(0, 1)`, in order: it is cut at its turning points (the zeros of its quadratic slope), and
/// each monotone stretch whose ends differ in sign holds one zero, bracketed to rounding.
pub(super) fn cubic_hermite_sign_changes(p0: f64, d0: f64, p1: f64, d1: f64) -> SmallVec<[f64; 3]> {
    let q = |t: f64| cubic_hermite(p0, d0, p1, d1, t);
    // q'(t) = a t^2 + b t + c.
    let a = 6.0 * p0 + 3.0 * d0 - 6.0 * p1 + 3.0 * d1;
    let b = -6.0 * p0 - 4.0 * d0 + 6.0 * p1 - 2.0 * d1;
    let c = d0;
    let mut cuts = [0.0, 1.0, 1.0, 1.0];
    let mut n = 1;
    let discriminant = b * b - 4.0 * a * c;
    if a != 0.0 && discriminant > 0.0 {
        // The stable pair of roots: q = -(b + sign(b) sqrt(D)) / 2.
        let root = -0.5 * (b + discriminant.sqrt().copysign(b));
        let mut turns = [root / a, if root != 0.0 { c / root } else { 0.0 }];
        turns.sort_by(f64::total_cmp);
        for t in turns.into_iter().filter(|t| *t > 0.0 && *t < 1.0) {
            cuts[n] = t;
            n += 1;
        }
    } else if a == 0.0 && b != 0.0 && -c / b > 0.0 && -c / b < 1.0 {
        cuts[n] = -c / b;
        n += 1;
    }
    cuts[n] = 1.0;
    // A cubic changes sign at most three times: the list never leaves the stack.
    let mut zeros = SmallVec::new();
    for pair in cuts[..=n].windows(2) {
        let (lo, hi) = ((pair[0], q(pair[0])), (pair[1], q(pair[1])));
        if (lo.1 < 0.0) != (hi.1 < 0.0) && lo.1 != 0.0 && hi.1 != 0.0 {
            zeros.push(bracketed_zero(q, lo, hi));
        }
    }
    zeros
}

/// `sum_k a_k b_k`.
pub(super) fn dot(a: &HermiteData, b: &HermiteData) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The data of a function from its values and its time slopes at the samples of a piece of
    /// `h_s` seconds.
    fn hermite_data(values: [f64; SAMPLES], slopes_per_s: [f64; SAMPLES], h_s: f64) -> HermiteData {
        std::array::from_fn(|k| {
            if k < SAMPLES {
                values[k]
            } else {
                slopes_per_s[k - SAMPLES] * h_s
            }
        })
    }

    #[test]
    fn a_cubic_hermite_piece_changes_sign_at_its_zeros_and_nowhere_else() {
        // q(t) = (t - 0.3) (t + 1) (t - 2) = t^3 - 1.3 t^2 - 1.7 t + 0.6: q(0) = 0.6,
        // q(1) = -1.4, q'(0) = -1.7, q'(1) = -1.3.
        let zeros = cubic_hermite_sign_changes(0.6, -1.7, -1.4, -1.3);
        assert_eq!(zeros.len(), 1);
        assert!((zeros[0] - 0.3).abs() < 1e-12, "{zeros:?}");
        // (t - 0.2) (t - 0.6) (t - 0.9): two turning points inside, three zeros. A dip between
        // ends of one sign: (t - 0.4)^2 + 0.01 has none, (t - 0.4)^2 - 0.01 two.
        let cubic = |r: [f64; 3]| {
            let q = |t: f64| (t - r[0]) * (t - r[1]) * (t - r[2]);
            let dq = |t: f64| {
                (t - r[1]) * (t - r[2]) + (t - r[0]) * (t - r[2]) + (t - r[0]) * (t - r[1])
            };
            cubic_hermite_sign_changes(q(0.0), dq(0.0), q(1.0), dq(1.0))
        };
        let three = cubic([0.2, 0.6, 0.9]);
        assert_eq!(three.len(), 3);
        for (got, want) in three.iter().zip([0.2, 0.6, 0.9]) {
            assert!((got - want).abs() < 1e-12, "{three:?}");
        }
        let dip = |depth: f64| {
            let q = |t: f64| (t - 0.4) * (t - 0.4) + depth;
            let dq = |t: f64| 2.0 * (t - 0.4);
            cubic_hermite_sign_changes(q(0.0), dq(0.0), q(1.0), dq(1.0))
        };
        assert!(dip(0.01).is_empty());
        let two = dip(-0.01);
        assert_eq!(two.len(), 2);
        assert!(
            (two[0] - 0.3).abs() < 1e-12 && (two[1] - 0.5).abs() < 1e-12,
            "{two:?}"
        );
    }

    #[test]
    fn hermite_interpolation_reproduces_a_degree_19_polynomial_and_a_swaying_rate() {
        let rule = HermiteRule::new();
        // Degree 19: exact to rounding.
        let p = |u: f64| {
            (0..20)
                .map(|k| (k as f64 - 9.5) * 0.1 * u.powi(k))
                .sum::<f64>()
        };
        let dp = |u: f64| {
            (1..20)
                .map(|k| (k as f64 - 9.5) * 0.1 * k as f64 * u.powi(k - 1))
                .sum::<f64>()
        };
        let data = hermite_data(rule.fractions.map(p), rule.fractions.map(dp), 1.0);
        for u in [0.013, 0.37, 0.5, 0.91, 1.0] {
            assert!((dot(&rule.coefficients_at(u), &data) - p(u)).abs() < 1e-13);
        }
        // A rate with a harmonic of twice the sway's frequency over half a 10 s sway period:
        // values alone miss it by about 1e-5, values and slopes by less than 1e-10.
        let (w, h_s) = (std::f64::consts::TAU / 10.0, 5.0);
        let f = |t: f64| (w * t).cos() + 0.2 * (2.0 * w * t + 0.3).sin();
        let df = |t: f64| -w * (w * t).sin() + 0.4 * w * (2.0 * w * t + 0.3).cos();
        let times = rule.fractions.map(|u| 17.0 + u * h_s);
        let data = hermite_data(times.map(f), times.map(df), h_s);
        let worst = (0..=100)
            .map(|i| i as f64 / 100.0)
            .map(|u| (dot(&rule.coefficients_at(u), &data) - f(17.0 + u * h_s)).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-10, "worst {worst:e}");
        let lagrange = |u: f64| -> f64 {
            (0..SAMPLES)
                .map(|j| {
                    let l: f64 = (0..SAMPLES)
                        .filter(|&m| m != j)
                        .map(|m| (u - rule.fractions[m]) / (rule.fractions[j] - rule.fractions[m]))
                        .product();
                    l * data[j]
                })
                .sum()
        };
        let worst_values_only = (0..=100)
            .map(|i| i as f64 / 100.0)
            .map(|u| (lagrange(u) - f(17.0 + u * h_s)).abs())
            .fold(0.0, f64::max);
        assert!(
            worst_values_only > 1e-6,
            "values only: {worst_values_only:e}"
        );
        for u in [0.0, 0.2, 0.77, 1.0] {
            let got = dot(&rule.slope_coefficients_at(u), &data) / h_s;
            assert!(
                (got - df(17.0 + u * h_s)).abs() < 1e-9,
                "slope at {u}: {got}"
            );
        }
    }
}
