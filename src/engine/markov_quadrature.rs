//! The in-piece integrals of a Gauss-Markov bias (`docs/model.md`, "Random sensor errors",
//! "Discretisation"), by product integration on the piece's Gauss-Legendre nodes.
//!
//! Over a piece `[0, h]` a bias `b' = -b / tau + w` (`w` of PSD `2 s^2 / tau`) drives the
//! navigation error through `u(s) = e^{A (h - s)} B(s)`. Its discrete-time equivalent is
//! (`Gamma` the coupling of `b(0)`, `Q` the covariance of what the in-piece noise adds):
//!
//! ```text
//! Gamma = int_0^h u(s) e^{-s/tau} ds
//! Q_xx  = s^2 int int u(s) u(r)^T (e^{-|s-r|/tau} - e^{-(s+r)/tau}) ds dr
//! Q_xb  = s^2 int u(s) (e^{-(h-s)/tau} - e^{-(h+s)/tau}) ds
//! Q_bb  = s^2 (1 - e^{-2h/tau})
//! ```
//!
//! `u` is smooth on a piece (that is what the pieces are cut for), the kernels are not
//! resolved by a fixed rule when `tau` is short (a boundary layer of width `tau`) and the
//! double integral has a kink on `s = r`. So `u` is replaced by its interpolant on the eight
//! nodes the forcing already uses, `u(s) = sum_k L_k(s) u_k`, and the kernels are integrated
//! against the Lagrange polynomials `L_k` exactly (in the Legendre basis, in closed form for
//! `h / tau >= 16` and by a composite rule with a Duffy transform of the diagonal otherwise).
//! The weights depend on `h` and `tau` only, so pieces of one length share them, and every
//! `tau`, however short, is exact with the pieces the forcing uses: no piece is cut for it.
//! The error is the interpolation error of `u` (about 1e-11 relative on a 30 deg piece).

use super::navigation::{IntervalMap, StateMatrix, NODES_PER_INTERVAL};
use nalgebra::{SMatrix, SVector};

/// Nodes of a piece's rule.
pub const NODES: usize = NODES_PER_INTERVAL;
/// An 8 x 8 matrix over the nodes (or the Legendre degrees 0 ..= 7).
pub type NodeMatrix = SMatrix<f64, NODES, NODES>;
/// A vector over the nodes.
pub type NodeVector = SVector<f64, NODES>;
/// Columns of a Gauss-Markov source's noise factor: one per node and one for the bias.
pub const MARKOV_NOISE_DIM: usize = NODES + 1;
/// The covariance of the in-piece noise in the basis of the nodes and the bias.
pub type MarkovNoiseMatrix = SMatrix<f64, MARKOV_NOISE_DIM, MARKOV_NOISE_DIM>;

/// Below this `a = h / (2 tau)` the moments are taken by the composite rule; at and above it in
/// closed form. The closed form's terms grow like `P_7^{(7)} / a^8 = 135135 / a^8` against
/// results of order `1e-2`: at `a = 4` that still costs three digits (2.6e-13 against the
/// composite rule), from `a = 8` on none.
const CLOSED_FORM_FROM_A: f64 = 8.0;
/// Sub-intervals of `[-1, 1]` of the composite rule: with `a < 8`, `a` times a sub-interval's
/// width is at most 0.5, where 8-point Gauss-Legendre of a degree-7 polynomial times the
/// exponential is exact to rounding (its 16th-derivative error term is below 1e-17).
const COMPOSITE_PARTS: usize = 32;

/// The 8-point Gauss-Legendre rule on `[-1, 1]`, read off an [`IntervalMap`] with `A = 0` on
/// `[0, 2]` (its node maps are then the weights times the identity) so the rule keeps its one
/// home in `navigation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaussLegendre {
    /// Nodes on `[-1, 1]`, ascending.
    pub nodes: [f64; NODES],
    /// Weights (summing to 2).
    pub weights: [f64; NODES],
}

impl GaussLegendre {
    /// The forcing's rule.
    pub fn of_interval_map() -> Self {
        let map = IntervalMap::new(&StateMatrix::zeros(), 2.0);
        Self {
            nodes: map.node_offsets_s.map(|s| s - 1.0),
            weights: map.node_maps.map(|m| m[(0, 0)]),
        }
    }
}

/// Monomial coefficients of the Legendre polynomials `P_0 ..= P_7` (row `n`, lowest power
/// first), from `(n + 1) P_{n+1} = (2n + 1) x P_n - n P_{n-1}`: dyadic rationals, exact in f64.
fn legendre_coefficients() -> [[f64; NODES]; NODES] {
    let mut c = [[0.0; NODES]; NODES];
    c[0][0] = 1.0;
    c[1][1] = 1.0;
    for n in 1..NODES - 1 {
        let nf = n as f64;
        for i in 0..NODES {
            let x_pn = if i > 0 { c[n][i - 1] } else { 0.0 };
            c[n + 1][i] = ((2.0 * nf + 1.0) * x_pn - nf * c[n - 1][i]) / (nf + 1.0);
        }
    }
    c
}

/// The `j`-th derivative of the polynomial with monomial coefficients `c` at `x`.
fn derivative_at(c: &[f64; NODES], j: usize, x: f64) -> f64 {
    let mut acc = 0.0;
    for i in (j..NODES).rev() {
        let falling: f64 = ((i - j + 1)..=i).map(|f| f as f64).product();
        acc = acc * x + c[i] * falling;
    }
    acc
}

/// `P_0(x) ..= P_7(x)`.
fn legendre_at(x: f64) -> NodeVector {
    let mut p = NodeVector::zeros();
    p[0] = 1.0;
    p[1] = x;
    for n in 1..NODES - 1 {
        let nf = n as f64;
        p[n + 1] = ((2.0 * nf + 1.0) * x * p[n] - nf * p[n - 1]) / (nf + 1.0);
    }
    p
}

/// `Lambda`, the Lagrange polynomials of the nodes in the Legendre basis:
/// `L_k = sum_n Lambda_kn P_n`, `Lambda_kn = W_k (2n + 1) / 2 P_n(x_k)` (the rule's discrete
/// orthogonality).
fn lagrange_in_legendre(rule: &GaussLegendre) -> NodeMatrix {
    let mut lambda = NodeMatrix::zeros();
    for k in 0..NODES {
        let p = legendre_at(rule.nodes[k]);
        for n in 0..NODES {
            lambda[(k, n)] = rule.weights[k] * (2.0 * n as f64 + 1.0) / 2.0 * p[n];
        }
    }
    lambda
}

/// The kernel's moments in the Legendre basis on `[-1, 1]` for `a = h / (2 tau)`:
/// `K'_nm = int int P_n(x) P_m(y) (e^{-a|x-y|} - e^{-a(2+x+y)}) dx dy` and
/// `gamma_n = int P_n(x) e^{-a(1+x)} dx`.
fn moments(a: f64, rule: &GaussLegendre) -> (NodeMatrix, NodeVector) {
    let (k, gamma) = if a >= CLOSED_FORM_FROM_A {
        moments_closed_form(a, rule)
    } else {
        moments_composite(a, rule)
    };
    (0.5 * (k + k.transpose()), gamma)
}

/// [`moments`] in closed form, by repeated integration by parts of polynomials against
/// exponentials (`a >= 8`). With `D_nj = P_n^{(j)}(1)` and `P_n^{(j)}(-1) = (-1)^{n+j} D_nj`:
///
/// ```text
/// gamma_n = sum_j a^{-(j+1)} ((-1)^{n+j} - e^{-2a}) D_nj
/// K_nm    = 2 sum_{j even} a^{-(j+1)} int P_n P_m^{(j)} - ((-1)^n + (-1)^m) gamma_n S_m,
///           S_m = sum_j a^{-(j+1)} D_mj,            K' = K - gamma gamma^T
/// ```
///
/// (`int P_n P_m^{(j)}` by the rule, exact: degree at most 14).
fn moments_closed_form(a: f64, rule: &GaussLegendre) -> (NodeMatrix, NodeVector) {
    let c = legendre_coefficients();
    let e2a = (-2.0 * a).exp();
    let inv_pow = |j: usize| a.powi(-(j as i32 + 1));
    let sign = |n: usize| if n % 2 == 0 { 1.0 } else { -1.0 };
    let d = |n: usize, j: usize| derivative_at(&c[n], j, 1.0);
    let mut gamma = NodeVector::zeros();
    let mut s = NodeVector::zeros();
    for n in 0..NODES {
        for j in 0..=n {
            gamma[n] += inv_pow(j) * (sign(n + j) - e2a) * d(n, j);
            s[n] += inv_pow(j) * d(n, j);
        }
    }
    let p_at_nodes: Vec<NodeVector> = rule.nodes.iter().map(|&x| legendre_at(x)).collect();
    let mut k = NodeMatrix::zeros();
    for n in 0..NODES {
        for m in 0..NODES {
            if (n + m) % 2 == 1 {
                continue;
            }
            let mut poly = 0.0;
            for j in (0..=m).step_by(2) {
                let integral: f64 = (0..NODES)
                    .map(|q| {
                        rule.weights[q] * p_at_nodes[q][n] * derivative_at(&c[m], j, rule.nodes[q])
                    })
                    .sum();
                poly += 2.0 * inv_pow(j) * integral;
            }
            k[(n, m)] = poly - (sign(n) + sign(m)) * gamma[n] * s[m];
        }
    }
    (k - gamma * gamma.transpose(), gamma)
}

/// [`moments`] by the composite rule (`a < 8`), the kernel taken in the cancellation-free form
/// `e^{-a(x-y)} (1 - e^{-2a(1+y)})` for `x > y` (the lower triangle; `K'` is it plus its
/// transpose). Off the diagonal the kernel separates, `e^{-a(x - c_J)} e^{-a(c_J - c_I)}
/// e^{a(y - c_I)}` for `y` in part `I` below part `J`, so those pairs are a running sum; each
/// diagonal part's triangle takes a Duffy transform `y = l + (x - l) v`, smooth in `(x, v)`.
fn moments_composite(a: f64, rule: &GaussLegendre) -> (NodeMatrix, NodeVector) {
    let width = 2.0 / COMPOSITE_PARTS as f64;
    let half = 0.5 * width;
    let decay_kernel = |y: f64| -(-2.0 * a * (1.0 + y)).exp_m1();
    let small = a < 1.0;
    let mut lower = NodeMatrix::zeros();
    let mut gamma = NodeVector::zeros();
    // sum over parts I below J of e^{-a (c_J - c_I)} G(I), and the last part's G.
    let mut below = NodeVector::zeros();
    let mut g_prev = NodeVector::zeros();
    for part in 0..COMPOSITE_PARTS {
        let lo = -1.0 + part as f64 * width;
        let centre = lo + half;
        if part > 0 {
            below = (below + g_prev) * (-a * width).exp();
        }
        let mut f = NodeVector::zeros();
        let mut g = NodeVector::zeros();
        for q in 0..NODES {
            let x = centre + half * rule.nodes[q];
            let w = half * rule.weights[q];
            let p = legendre_at(x);
            // gamma_n for n >= 1 is O(a) for a small a: there integrate e^{-a(1+x)} - 1 (the
            // 1 integrates to 2 delta_n0, added below) so the O(1) parts do not cancel.
            gamma += p
                * (w * if small {
                    (-a * (1.0 + x)).exp_m1()
                } else {
                    (-a * (1.0 + x)).exp()
                });
            f += p * (w * (-a * (x - centre)).exp());
            g += p * (w * (a * (x - centre)).exp() * decay_kernel(x));
            // The diagonal triangle y in [lo, x].
            for r in 0..NODES {
                let v = 0.5 * (1.0 + rule.nodes[r]);
                let y = lo + (x - lo) * v;
                let wy = 0.5 * rule.weights[r] * (x - lo);
                let kernel = (-a * (x - y)).exp() * decay_kernel(y);
                lower += p * legendre_at(y).transpose() * (w * wy * kernel);
            }
        }
        lower += f * below.transpose();
        g_prev = g;
    }
    if small {
        gamma[0] += 2.0;
    }
    (lower + lower.transpose(), gamma)
}

/// The Gauss-Markov weights of one piece length `h` and correlation time `tau`, in the basis of
/// the piece's nodes: with `U = [u_1 .. u_8]` (the coupling at the nodes),
/// `Gamma = U g`, and the in-piece noise has covariance `s^2 V H V^T`, `V = diag(U, 1)`.
#[derive(Clone, Debug, PartialEq)]
pub struct MarkovPieceWeights {
    /// Piece length, s.
    pub h_s: f64,
    /// Correlation time, s.
    pub tau_s: f64,
    /// `e^{-h/tau}`: the bias's own transition over the piece.
    pub decay: f64,
    /// `g_k = int_0^h L_k(s) e^{-s/tau} ds`, s.
    pub coupling: NodeVector,
    /// `H = [[E', m], [m^T, 1 - e^{-2h/tau}]]`: `E'_kl` the double integral of
    /// `L_k(s) L_l(r) (e^{-|s-r|/tau} - e^{-(s+r)/tau})`, `m_k` that of
    /// `L_k(s) (e^{-(h-s)/tau} - e^{-(h+s)/tau})`.
    pub noise: MarkovNoiseMatrix,
    /// A factor `R` of `H = R R^T` (the symmetric square root, negative rounding eigenvalues
    /// clipped to zero: `H` is positive semidefinite, not always definite).
    pub noise_factor: MarkovNoiseMatrix,
}

impl MarkovPieceWeights {
    /// The weights of a piece of `h_s` for a correlation time `tau_s` (both > 0 and finite; a
    /// nonpositive or non-finite one is taken as `tau -> infinity`, a bias that does not decay,
    /// so nothing downstream is NaN: the callers refuse such a `tau` before).
    pub fn new(h_s: f64, tau_s: f64, rule: &GaussLegendre) -> Self {
        let a = if h_s > 0.0 && tau_s > 0.0 && h_s.is_finite() && tau_s.is_finite() {
            0.5 * h_s / tau_s
        } else {
            0.0
        };
        let (k_prime, gamma) = moments(a, rule);
        let lambda = lagrange_in_legendre(rule);
        let half = 0.5 * h_s;
        let e_prime = lambda * k_prime * lambda.transpose() * (half * half);
        let coupling = lambda * gamma * half;
        // m = (h/2) Lambda ((-1)^n - e^{-2a}) gamma_n; 1 - e^{-2a} without cancellation.
        let one_minus = -(-2.0 * a).exp_m1();
        let mu = NodeVector::from_fn(|n, _| {
            let factor = if n % 2 == 0 {
                one_minus
            } else {
                -1.0 - (-2.0 * a).exp()
            };
            factor * gamma[n]
        });
        let m = lambda * mu * half;
        let mut noise = MarkovNoiseMatrix::zeros();
        noise
            .fixed_view_mut::<NODES, NODES>(0, 0)
            .copy_from(&e_prime);
        noise.fixed_view_mut::<NODES, 1>(0, NODES).copy_from(&m);
        noise
            .fixed_view_mut::<1, NODES>(NODES, 0)
            .copy_from(&m.transpose());
        noise[(NODES, NODES)] = -(-4.0 * a).exp_m1();
        Self {
            h_s,
            tau_s,
            decay: (-2.0 * a).exp(),
            coupling,
            noise_factor: psd_square_root(&noise),
            noise,
        }
    }
}

/// A square root `R R^T = H` of a symmetric positive semidefinite matrix, by its eigenvectors
/// with the eigenvalues clipped at zero (rounding can make a semidefinite matrix's zero
/// eigenvalues slightly negative, where a Cholesky factorisation would fail). `H` is scaled to
/// a unit diagonal first (`H = D S D`, `R = D R_S`): its entries span many orders of magnitude
/// (`E'` in s^2, the bias's `1 - e^{-2h/tau}` down to 1e-14 for a long `tau`), and each keeps
/// its own relative precision so. A matrix with a non-finite entry gives zero.
pub fn psd_square_root(h: &MarkovNoiseMatrix) -> MarkovNoiseMatrix {
    if !h.iter().all(|x| x.is_finite()) {
        return MarkovNoiseMatrix::zeros();
    }
    let d = h.diagonal().map(|x| x.max(0.0).sqrt());
    let inv = d.map(|x| if x > 0.0 { 1.0 / x } else { 0.0 });
    let scaled = MarkovNoiseMatrix::from_fn(|i, j| h[(i, j)] * inv[i] * inv[j]);
    let eigen = nalgebra::SymmetricEigen::new(scaled);
    let mut r = eigen.eigenvectors;
    for (j, lambda) in eigen.eigenvalues.iter().enumerate() {
        let root = lambda.max(0.0).sqrt();
        r.column_mut(j).scale_mut(root);
    }
    for (i, di) in d.iter().enumerate() {
        r.row_mut(i).scale_mut(*di);
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn the_rule_is_8_point_gauss_legendre() {
        let rule = GaussLegendre::of_interval_map();
        assert_relative_eq!(rule.weights.iter().sum::<f64>(), 2.0, epsilon = 1e-14);
        // P_8 vanishes at the nodes.
        let c = legendre_coefficients();
        for &x in &rule.nodes {
            let p = legendre_at(x);
            let p8 = (15.0 * x * p[7] - 7.0 * p[6]) / 8.0;
            assert!(p8.abs() < 1e-14, "P_8({x}) = {p8}");
            assert_relative_eq!(derivative_at(&c[7], 0, x), p[7], epsilon = 1e-14);
        }
    }

    #[test]
    fn legendre_derivatives_at_one_are_the_closed_form() {
        // P_n^{(j)}(1) = (n + j)! / (2^j j! (n - j)!).
        let c = legendre_coefficients();
        let fact = |n: usize| (1..=n).map(|f| f as f64).product::<f64>();
        for (n, coefficients) in c.iter().enumerate() {
            for j in 0..=n {
                let want = fact(n + j) / (2f64.powi(j as i32) * fact(j) * fact(n - j));
                assert_relative_eq!(
                    derivative_at(coefficients, j, 1.0),
                    want,
                    max_relative = 1e-14
                );
            }
        }
    }

    #[test]
    fn lagrange_basis_is_one_at_its_node_and_zero_at_the_others() {
        let rule = GaussLegendre::of_interval_map();
        let lambda = lagrange_in_legendre(&rule);
        for k in 0..NODES {
            for (j, &x) in rule.nodes.iter().enumerate() {
                let l = (lambda.row(k) * legendre_at(x))[(0, 0)];
                assert!((l - if j == k { 1.0 } else { 0.0 }).abs() < 1e-13);
            }
        }
    }

    #[test]
    fn closed_form_and_composite_moments_agree_where_both_hold() {
        let rule = GaussLegendre::of_interval_map();
        for a in [6.0, 7.999, 9.0, 12.0] {
            let (k1, g1) = moments_closed_form(a, &rule);
            let (k2, g2) = moments_composite(a, &rule);
            let scale = k2.amax();
            assert!(
                (k1 - k2).amax() < 1e-13 * scale,
                "a = {a}: {}",
                (k1 - k2).amax()
            );
            assert!((g1 - g2).amax() < 1e-14 * g2.amax(), "a = {a}");
        }
    }

    #[test]
    fn k00_and_gamma0_are_their_closed_forms() {
        // K_00 = int int e^{-a|x-y|} = 4/a - 2 (1 - e^{-2a}) / a^2,
        // gamma_0 = (1 - e^{-2a}) / a, K'_00 = K_00 - gamma_0^2.
        let rule = GaussLegendre::of_interval_map();
        for a in [0.3, 3.0, 5.0, 40.0, 1e5] {
            let (k, g) = moments(a, &rule);
            let g0 = -(-2.0 * a).exp_m1() / a;
            let k00 = 4.0 / a - 2.0 * g0 / a - g0 * g0;
            assert_relative_eq!(g[0], g0, max_relative = 1e-13);
            assert_relative_eq!(k[(0, 0)], k00, max_relative = 1e-12);
        }
        // For small a the closed form cancels; to first order K'_00 = a int int
        // (2 + x + y - |x - y|) = 16 a / 3.
        let a = 1e-6;
        let (k, _) = moments(a, &rule);
        assert_relative_eq!(k[(0, 0)], 16.0 * a / 3.0, max_relative = 1e-5);
    }

    /// The scalar augmented system `x' = u(t) b`, `b' = -b/tau + w` (`w` of PSD `2 s^2/tau`)
    /// from `P = diag(0, s^2)`, by fine-step RK4 of `P' = F P + P F^T + Q`: an independent
    /// check of `Gamma`, `H` and the decay for a polynomial `u` (which the interpolant holds
    /// exactly).
    fn rk4_scalar(u: impl Fn(f64) -> f64, h: f64, tau: f64, s: f64, steps: usize) -> [f64; 3] {
        let q = 2.0 * s * s / tau;
        let rhs = |t: f64, p: [f64; 3]| {
            // p = [xx, xb, bb]; F = [[0, u], [0, -1/tau]].
            let ut = u(t);
            [
                2.0 * ut * p[1],
                ut * p[2] - p[1] / tau,
                -2.0 * p[2] / tau + q,
            ]
        };
        let mut p = [0.0, 0.0, s * s];
        let dt = h / steps as f64;
        for i in 0..steps {
            let t = i as f64 * dt;
            let add = |p: [f64; 3], k: [f64; 3], f: f64| {
                [p[0] + f * k[0], p[1] + f * k[1], p[2] + f * k[2]]
            };
            let k1 = rhs(t, p);
            let k2 = rhs(t + 0.5 * dt, add(p, k1, 0.5 * dt));
            let k3 = rhs(t + 0.5 * dt, add(p, k2, 0.5 * dt));
            let k4 = rhs(t + dt, add(p, k3, dt));
            for j in 0..3 {
                p[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        p
    }

    #[test]
    fn piece_weights_agree_with_an_independent_integration_for_every_tau() {
        let rule = GaussLegendre::of_interval_map();
        let h = 10.0;
        let s = 0.7;
        let u = |t: f64| 1.0 - 0.4 * (t / h) + 0.9 * (t / h).powi(3) - 0.2 * (t / h).powi(7);
        for tau in [1e4, 60.0, 5.0, 1.25, 0.3, 0.01] {
            let w = MarkovPieceWeights::new(h, tau, &rule);
            let nodes: Vec<f64> = rule.nodes.iter().map(|x| 0.5 * h * (1.0 + x)).collect();
            let u_nodes = NodeVector::from_fn(|k, _| u(nodes[k]));
            let gamma = u_nodes.dot(&w.coupling);
            let mut v = SVector::<f64, MARKOV_NOISE_DIM>::zeros();
            v.fixed_rows_mut::<NODES>(0).copy_from(&u_nodes);
            // V H V^T for the scalar x and the bias: the 2 x 2 added covariance.
            let mut basis = SMatrix::<f64, 2, MARKOV_NOISE_DIM>::zeros();
            basis.row_mut(0).copy_from(&v.transpose());
            basis[(1, NODES)] = 1.0;
            let q = basis * w.noise * basis.transpose() * (s * s);
            let p_xx = gamma * gamma * s * s + q[(0, 0)];
            let p_xb = gamma * w.decay * s * s + q[(0, 1)];
            let p_bb = w.decay * w.decay * s * s + q[(1, 1)];
            let steps = ((h / tau) * 400.0).max(4000.0) as usize;
            let want = rk4_scalar(u, h, tau, s, steps);
            assert_relative_eq!(p_xx, want[0], max_relative = 1e-9);
            assert_relative_eq!(p_xb, want[1], max_relative = 1e-9, epsilon = 1e-14);
            // The bias stays in its steady state.
            assert_relative_eq!(p_bb, s * s, max_relative = 1e-14);
            assert_relative_eq!(want[2], s * s, max_relative = 1e-9);
            // And the factor reproduces H.
            let r = w.noise_factor;
            assert!((r * r.transpose() - w.noise).amax() < 1e-12 * w.noise.amax());
        }
    }

    #[test]
    fn a_long_tau_keeps_its_small_terms_accurate() {
        // For a -> 0, gamma_1 = int x e^{-a(1+x)} dx = -2a/3 (1 - a + ...), a cancellation of
        // O(1) terms if taken naively; and H, of entries O(a), stays positive semidefinite to
        // its own rounding.
        let rule = GaussLegendre::of_interval_map();
        let a = 5e-15;
        let (_, gamma) = moments(a, &rule);
        assert_relative_eq!(gamma[1], -2.0 * a / 3.0, max_relative = 1e-12);
        let w = MarkovPieceWeights::new(120.0, 1.2e16, &rule);
        let eigen = nalgebra::SymmetricEigen::new(w.noise);
        let largest = eigen.eigenvalues.max();
        assert!(
            eigen.eigenvalues.min() > -1e-12 * largest,
            "{:?}",
            eigen.eigenvalues
        );
        let r = w.noise_factor;
        for i in 0..MARKOV_NOISE_DIM {
            for j in 0..MARKOV_NOISE_DIM {
                let scale = (w.noise[(i, i)] * w.noise[(j, j)]).sqrt();
                assert!(((r * r.transpose())[(i, j)] - w.noise[(i, j)]).abs() < 1e-10 * scale);
            }
        }
    }

    #[test]
    fn a_short_tau_is_white_noise_of_psd_2_s2_tau() {
        // tau -> 0: E' -> 2 tau diag(W h/2) and the coupling and cross terms vanish.
        let rule = GaussLegendre::of_interval_map();
        let (h, tau) = (100.0, 1e-6);
        let w = MarkovPieceWeights::new(h, tau, &rule);
        for k in 0..NODES {
            let white = 2.0 * tau * rule.weights[k] * 0.5 * h;
            assert_relative_eq!(w.noise[(k, k)], white, max_relative = 1e-6);
            // g_k ~ tau L_k(0): the bias's start matters for a time tau only.
            assert!(w.coupling[k].abs() < 10.0 * tau);
        }
        assert_relative_eq!(w.noise[(NODES, NODES)], 1.0);
        assert_eq!(w.decay, 0.0);
    }

    #[test]
    fn degenerate_inputs_give_finite_weights() {
        let rule = GaussLegendre::of_interval_map();
        for (h, tau) in [
            (10.0, 0.0),
            (10.0, f64::NAN),
            (0.0, 5.0),
            (1e3, 1e-320),
            (1e-300, 1e300),
        ] {
            let w = MarkovPieceWeights::new(h, tau, &rule);
            assert!(w
                .noise
                .iter()
                .chain(w.coupling.iter())
                .all(|x| x.is_finite()));
            assert!(w.noise_factor.iter().all(|x| x.is_finite()));
            assert!(w.decay.is_finite());
        }
        let mut bad = MarkovNoiseMatrix::identity();
        bad[(3, 3)] = f64::NAN;
        assert_eq!(psd_square_root(&bad), MarkovNoiseMatrix::zeros());
    }
}
