//! The random sources of a run in discrete time (`docs/model.md`, "Random sensor errors"): over
//! each quadrature piece of the run (the pieces of [`PieceLayout`], split where a course change
//! starts or ends) every source's state `z = [x (10 navigation error states); b]` moves as
//!
//! ```text
//! z(h) = T z(0) + F n,    n ~ N(0, I_9),    so    P(h) = T P(0) T^T + F F^T,
//! ```
//!
//! exactly to the rounding of the piece's quadrature. The source couples into the error model
//! through `u(s) = e^{A (h - s)} B(s)`, `B(s) = G C_b^n(s) e_i` (`G` the columns of
//! `navigation::forcing_vector` for a unit drift or force error, `e_i` the source's body axis),
//! taken at the eight nodes `s_k` of the piece's [`IntervalMap`]:
//!
//! - white noise of PSD `q` (angle or velocity random walk): `T = diag(e^{A h}, 0)` and
//!   `F = sqrt(q) [sqrt(w_k) u_k]`, so `F F^T = q sum_k w_k u_k u_k^T`, the Gauss-Legendre
//!   value of `q int_0^h u u^T ds` (exact to rounding, as the forcing's is);
//! - a Gauss-Markov bias (steady-state `s`, correlation `tau`): `T = [[e^{A h}, Gamma],
//!   [0, e^{-h/tau}]]`, `Gamma = U g`, and `F = s diag(U, 1) R` with `R R^T = H`, the product
//!   integration weights of [`MarkovPieceWeights`] (`U = [u_1 .. u_8]`).
//!
//! For a white source the last state is unused and stays zero.

use super::markov_quadrature::{GaussLegendre, MarkovPieceWeights, MARKOV_NOISE_DIM, NODES};
use super::navigation::{
    error_dynamics_matrix, forcing_vector, IntervalMap, StateMatrix, STATE_DIM,
};
use super::random_errors::{
    NoiseSource, RandomErrors, RandomErrorsError, SourceStrength, MAX_DURATION_S,
};
use super::simulation::{time_tolerance_s, PieceLayout, PropagationOptions, SimulationInput};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// States of one source: the 10 navigation error states and its Gauss-Markov bias.
pub const AUG_DIM: usize = STATE_DIM + 1;
/// Index of the bias state.
pub const BIAS: usize = STATE_DIM;
/// A covariance or transition of one source's state.
pub type AugMatrix = SMatrix<f64, AUG_DIM, AUG_DIM>;
/// One source's state.
pub type AugVector = SVector<f64, AUG_DIM>;
/// The map from a piece's unit noise to one source's state.
pub type NoiseFactor = SMatrix<f64, AUG_DIM, MARKOV_NOISE_DIM>;
/// The coupling of one sensor triad into the error state at a node, one column per body axis.
type NodeCoupling = SMatrix<f64, STATE_DIM, 3>;

/// A stretch of the run within one scheme step: a piece, or the part of one.
#[derive(Clone, Copy, Debug)]
struct Stretch {
    /// The period it lies in.
    period_k: f64,
    step_index: usize,
    /// Its start's offset from the step's start, s.
    offset_in_step_s: f64,
    /// Its start in run time, s.
    t0_s: f64,
    length_s: f64,
}

/// One source's discrete-time equivalent over one part of the run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PieceNoise {
    /// `T`: the state's transition.
    pub transition: AugMatrix,
    /// `F`: what a unit normal noise vector adds (`F F^T` is the added covariance).
    pub factor: NoiseFactor,
}

impl PieceNoise {
    /// No transition, no noise.
    fn zero() -> Self {
        Self {
            transition: AugMatrix::zeros(),
            factor: NoiseFactor::zeros(),
        }
    }

    /// `T P T^T + F F^T` ([`congruence`] by blocks).
    pub fn propagate(&self, p: &AugMatrix) -> AugMatrix {
        congruence(&self.transition, p) + self.factor * self.factor.transpose()
    }
}

/// `T P T^T` for a transition of the form every piece and cycle has, `T = [[Phi, Gamma],
/// [0, d]]` (the navigation error does not drive the bias): by blocks, which saves a sixth of
/// the work of the full product.
pub fn congruence(t: &AugMatrix, p: &AugMatrix) -> AugMatrix {
    let phi = t.fixed_view::<STATE_DIM, STATE_DIM>(0, 0);
    let gamma = t.fixed_view::<STATE_DIM, 1>(0, BIAS);
    let d = t[(BIAS, BIAS)];
    let p_xx = p.fixed_view::<STATE_DIM, STATE_DIM>(0, 0);
    let p_xb = p.fixed_view::<STATE_DIM, 1>(0, BIAS);
    let p_bb = p[(BIAS, BIAS)];
    // [x; b] -> [Phi x + Gamma b; d b].
    let phi_p_xb = phi * p_xb;
    let cross = phi_p_xb + gamma * p_bb;
    let xx =
        phi * p_xx * phi.transpose() + phi_p_xb * gamma.transpose() + gamma * cross.transpose();
    let mut out = AugMatrix::zeros();
    out.fixed_view_mut::<STATE_DIM, STATE_DIM>(0, 0)
        .copy_from(&xx);
    let xb = cross * d;
    out.fixed_view_mut::<STATE_DIM, 1>(0, BIAS).copy_from(&xb);
    out.fixed_view_mut::<1, STATE_DIM>(BIAS, 0)
        .copy_from(&xb.transpose());
    out[(BIAS, BIAS)] = d * d * p_bb;
    out
}

/// `T_2 T_1` for two transitions of that form: `[[Phi_2 Phi_1, Phi_2 Gamma_1 + Gamma_2 d_1],
/// [0, d_2 d_1]]`.
pub fn compose(t2: &AugMatrix, t1: &AugMatrix) -> AugMatrix {
    let phi2 = t2.fixed_view::<STATE_DIM, STATE_DIM>(0, 0);
    let mut out = AugMatrix::zeros();
    out.fixed_view_mut::<STATE_DIM, STATE_DIM>(0, 0)
        .copy_from(&(phi2 * t1.fixed_view::<STATE_DIM, STATE_DIM>(0, 0)));
    let gamma = phi2 * t1.fixed_view::<STATE_DIM, 1>(0, BIAS)
        + t2.fixed_view::<STATE_DIM, 1>(0, BIAS) * t1[(BIAS, BIAS)];
    out.fixed_view_mut::<STATE_DIM, 1>(0, BIAS)
        .copy_from(&gamma);
    out[(BIAS, BIAS)] = t2[(BIAS, BIAS)] * t1[(BIAS, BIAS)];
    out
}

/// What a walk over the run is told, in order.
pub trait NoiseVisitor {
    /// The discrete equivalents of the next part of the run, one per source, in the order of
    /// [`NoiseDiscretisation::sources`].
    fn part(&mut self, noise: &[PieceNoise]);

    /// Piece `piece` of cycle `cycle` ended at run time `t_s` (not called for a last piece the
    /// run ends inside).
    fn piece_end(&mut self, cycle: usize, piece: usize, t_s: f64) {
        let _ = (cycle, piece, t_s);
    }
}

/// The maps of one part length: `e^{A h}`, `e^{A (h - s_k)} G` at the nodes, the node weights,
/// and the Gauss-Markov weights of each correlation time in use.
#[derive(Clone, Debug)]
struct LengthMaps {
    h_s: f64,
    transition: StateMatrix,
    node_offsets_s: [f64; NODES],
    gyro: [NodeCoupling; NODES],
    accel: [NodeCoupling; NODES],
    root_weights: [f64; NODES],
    /// The Gauss-Markov weights of each correlation time in use, once each.
    markov: Vec<MarkovPieceWeights>,
    /// Per source, its weights in `markov` (`None` for a white or zero one).
    markov_of: Vec<Option<usize>>,
}

/// The random sources of a run, ready to be discretised piece by piece.
pub struct NoiseDiscretisation {
    input: SimulationInput,
    rule: GaussLegendre,
    a: StateMatrix,
    g_gyro: NodeCoupling,
    g_accel: NodeCoupling,
    sources: Vec<(NoiseSource, SourceStrength)>,
    layout: PieceLayout,
    /// Index into `maps` of each piece of the layout.
    piece_maps: Vec<usize>,
    maps: Vec<LengthMaps>,
    duration_s: f64,
    tolerance_s: f64,
}

impl NoiseDiscretisation {
    /// The sources `sources` of `errors` (each checked, zero ones kept: they add nothing) on the
    /// run of `input`, cut into pieces as `options` says (the default: as the run's own).
    pub fn new(
        input: &SimulationInput,
        errors: &RandomErrors,
        sources: &[NoiseSource],
        options: &PropagationOptions,
    ) -> Result<Self, RandomErrorsError> {
        let duration_s = input.duration_s;
        if !(0.0..=MAX_DURATION_S).contains(&duration_s) {
            return Err(RandomErrorsError::BadDuration { duration_s });
        }
        let sources = sources
            .iter()
            .map(|&s| errors.strength(s).map(|strength| (s, strength)))
            .collect::<Result<Vec<_>, _>>()?;
        let a = error_dynamics_matrix(&input.earth());
        let unit = |j: usize| Vector3::ith(j, 1.0);
        let g_gyro = NodeCoupling::from_fn(|r, j| forcing_vector(&unit(j), &Vector3::zeros())[r]);
        let g_accel = NodeCoupling::from_fn(|r, j| forcing_vector(&Vector3::zeros(), &unit(j))[r]);
        let layout = PieceLayout::new(&input.scheme, &input.vehicle, options);
        let mut this = Self {
            input: input.clone(),
            rule: GaussLegendre::of_interval_map(),
            a,
            g_gyro,
            g_accel,
            sources,
            piece_maps: Vec::with_capacity(layout.pieces.len()),
            layout,
            maps: Vec::new(),
            duration_s,
            tolerance_s: time_tolerance_s(input.scheme.period_s(), duration_s),
        };
        for j in 0..this.layout.pieces.len() {
            let h_s = this.layout.pieces[j].length_s;
            let index = match this.maps.iter().position(|m| m.h_s == h_s) {
                Some(i) => i,
                None => {
                    this.maps.push(this.length_maps(h_s));
                    this.maps.len() - 1
                }
            };
            this.piece_maps.push(index);
        }
        Ok(this)
    }

    /// The sources, in the order every walk reports them.
    pub fn sources(&self) -> &[(NoiseSource, SourceStrength)] {
        &self.sources
    }

    /// The pieces of the run's cycle.
    pub fn layout(&self) -> &PieceLayout {
        &self.layout
    }

    /// The run's length, s.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// Times this close are the same time, s.
    pub fn tolerance_s(&self) -> f64 {
        self.tolerance_s
    }

    /// The run's navigation model at its site.
    pub fn input(&self) -> &SimulationInput {
        &self.input
    }

    /// The number of cycles that end within the run (the forcing repeats with each when
    /// [`PieceLayout::repeats`]).
    pub fn whole_cycles(&self) -> usize {
        let length_s = self.layout.length_s;
        if length_s.is_nan() || length_s <= 0.0 {
            return 0;
        }
        ((self.duration_s + self.tolerance_s) / length_s).floor() as usize
    }

    fn length_maps(&self, h_s: f64) -> LengthMaps {
        let map = IntervalMap::new(&self.a, h_s);
        let half = 0.5 * h_s;
        let weights = self.rule.weights.map(|w| w * half);
        // The node maps hold the weight; the coupling at a node is without it.
        let unweighted = |k: usize| {
            if weights[k] > 0.0 {
                map.node_maps[k] / weights[k]
            } else {
                StateMatrix::zeros()
            }
        };
        let gyro = std::array::from_fn(|k| unweighted(k) * self.g_gyro);
        let accel = std::array::from_fn(|k| unweighted(k) * self.g_accel);
        let mut markov: Vec<MarkovPieceWeights> = Vec::new();
        let markov_of = self
            .sources
            .iter()
            .map(|(_, strength)| match *strength {
                SourceStrength::Markov { tau_s, .. } if !strength.is_zero() => {
                    Some(match markov.iter().position(|w| w.tau_s == tau_s) {
                        Some(i) => i,
                        None => {
                            markov.push(MarkovPieceWeights::new(h_s, tau_s, &self.rule));
                            markov.len() - 1
                        }
                    })
                }
                _ => None,
            })
            .collect();
        LengthMaps {
            h_s,
            transition: map.transition,
            node_offsets_s: map.node_offsets_s,
            gyro,
            accel,
            root_weights: weights.map(|w| w.max(0.0).sqrt()),
            markov,
            markov_of,
        }
    }

    /// Walks the pieces of cycle `cycle` (period `cycle * periods + ...` of the run), telling
    /// `visitor` each part's discrete equivalents and each piece's end. Returns whether the run
    /// ended within the cycle.
    pub fn walk_cycle(&self, cycle: usize, visitor: &mut dyn NoiseVisitor) -> bool {
        let cycle_start_s = cycle as f64 * self.layout.length_s;
        let mut noise = vec![PieceNoise::zero(); self.sources.len()];
        for (j, piece) in self.layout.pieces.iter().enumerate() {
            let t0_s = cycle_start_s + piece.start_in_cycle_s;
            let remaining_s = self.duration_s - t0_s;
            if remaining_s <= self.tolerance_s {
                return true;
            }
            let at = Stretch {
                period_k: (cycle * self.layout.periods + piece.period_in_cycle) as f64,
                step_index: piece.step_index,
                offset_in_step_s: piece.offset_in_step_s,
                t0_s,
                length_s: piece.length_s,
            };
            if remaining_s < piece.length_s - self.tolerance_s {
                // The run ends inside this piece: one-off maps for the part that is left.
                let rest = Stretch {
                    length_s: remaining_s,
                    ..at
                };
                self.walk_parts(rest, None, &mut noise, visitor);
                return true;
            }
            self.walk_parts(
                at,
                Some(&self.maps[self.piece_maps[j]]),
                &mut noise,
                visitor,
            );
            visitor.piece_end(cycle, j, t0_s + piece.length_s);
        }
        cycle_start_s + self.layout.length_s >= self.duration_s - self.tolerance_s
    }

    /// The parts of `at`: the whole with `maps` where the forcing is smooth over it (one-off
    /// maps of its length without), else split where a course change starts or ends.
    fn walk_parts(
        &self,
        at: Stretch,
        maps: Option<&LengthMaps>,
        noise: &mut [PieceNoise],
        visitor: &mut dyn NoiseVisitor,
    ) {
        let cuts = self.kinks(at.t0_s, at.length_s);
        if cuts.is_empty() {
            let one_off;
            let maps = match maps {
                Some(m) => m,
                None => {
                    one_off = self.length_maps(at.length_s);
                    &one_off
                }
            };
            self.discretise(&at, maps, noise);
            visitor.part(noise);
            return;
        }
        let mut start_s = 0.0;
        for end_s in cuts.into_iter().chain(std::iter::once(at.length_s)) {
            let part = Stretch {
                offset_in_step_s: at.offset_in_step_s + start_s,
                t0_s: at.t0_s + start_s,
                length_s: end_s - start_s,
                ..at
            };
            self.discretise(&part, &self.length_maps(part.length_s), noise);
            visitor.part(noise);
            start_s = end_s;
        }
    }

    /// Where the vehicle's rate jumps (a course change starts or ends) within `length_s` of
    /// `t0_s`, as offsets, none closer than a billionth of the length to another or an end
    /// (as the run's own quadrature cuts them).
    fn kinks(&self, t0_s: f64, length_s: f64) -> Vec<f64> {
        if self.input.vehicle.turns.is_empty() {
            return Vec::new();
        }
        let min_part_s = 1e-9 * length_s;
        let mut kept: Vec<f64> = Vec::new();
        for t in self.input.vehicle.rate_jumps_inside(t0_s, t0_s + length_s) {
            let cut = t - t0_s;
            let after_last = kept.last().map_or(min_part_s, |&l| l + min_part_s);
            if cut > after_last && cut < length_s - min_part_s {
                kept.push(cut);
            }
        }
        kept
    }

    /// Every source's discrete equivalent over `at` (whose length `maps` is of).
    fn discretise(&self, at: &Stretch, maps: &LengthMaps, out: &mut [PieceNoise]) {
        let c_b_n: [Matrix3<f64>; NODES] = std::array::from_fn(|k| {
            let offset_s = at.offset_in_step_s + maps.node_offsets_s[k];
            self.input
                .imu_motion_in_step(at.period_k, at.step_index, offset_s)
                .c_b_n
        });
        let gyro: [NodeCoupling; NODES] = std::array::from_fn(|k| maps.gyro[k] * c_b_n[k]);
        let accel: [NodeCoupling; NODES] = std::array::from_fn(|k| maps.accel[k] * c_b_n[k]);
        for (i, ((source, strength), noise)) in self.sources.iter().zip(out.iter_mut()).enumerate()
        {
            let nodes = if source.kind.is_gyro() { &gyro } else { &accel };
            let axis = source.axis.index();
            let u = SMatrix::<f64, STATE_DIM, NODES>::from_fn(|r, k| nodes[k][(r, axis)]);
            let weights = maps.markov_of[i].and_then(|w| maps.markov.get(w));
            *noise = match (*strength, weights) {
                (SourceStrength::Markov { sigma, .. }, Some(weights)) => {
                    markov_piece(&maps.transition, &u, sigma, weights)
                }
                (SourceStrength::White { psd }, _) => {
                    white_piece(&maps.transition, &u, psd, &maps.root_weights)
                }
                // A zero Gauss-Markov source: no bias, no noise.
                (SourceStrength::Markov { .. }, None) => {
                    white_piece(&maps.transition, &u, 0.0, &maps.root_weights)
                }
            };
        }
    }
}

/// White noise of PSD `psd` over a part: `T = diag(e^{A h}, 0)`, `F = sqrt(psd) [sqrt(w_k) u_k]`.
fn white_piece(
    transition: &StateMatrix,
    u: &SMatrix<f64, STATE_DIM, NODES>,
    psd: f64,
    root_weights: &[f64; NODES],
) -> PieceNoise {
    let mut t = AugMatrix::zeros();
    t.fixed_view_mut::<STATE_DIM, STATE_DIM>(0, 0)
        .copy_from(transition);
    let root_psd = psd.max(0.0).sqrt();
    let mut f = NoiseFactor::zeros();
    for (k, root_weight) in root_weights.iter().enumerate() {
        f.fixed_view_mut::<STATE_DIM, 1>(0, k)
            .copy_from(&(u.column(k) * (root_psd * root_weight)));
    }
    PieceNoise {
        transition: t,
        factor: f,
    }
}

/// A Gauss-Markov bias of steady-state `sigma` over a part:
/// `T = [[e^{A h}, U g], [0, e^{-h/tau}]]`, `F = sigma diag(U, 1) R`.
fn markov_piece(
    transition: &StateMatrix,
    u: &SMatrix<f64, STATE_DIM, NODES>,
    sigma: f64,
    weights: &MarkovPieceWeights,
) -> PieceNoise {
    let mut t = AugMatrix::zeros();
    t.fixed_view_mut::<STATE_DIM, STATE_DIM>(0, 0)
        .copy_from(transition);
    t.fixed_view_mut::<STATE_DIM, 1>(0, BIAS)
        .copy_from(&(u * weights.coupling));
    t[(BIAS, BIAS)] = weights.decay;
    let r = &weights.noise_factor;
    let mut f = NoiseFactor::zeros();
    f.fixed_view_mut::<STATE_DIM, MARKOV_NOISE_DIM>(0, 0)
        .copy_from(&(u * r.fixed_view::<NODES, MARKOV_NOISE_DIM>(0, 0) * sigma));
    f.fixed_view_mut::<1, MARKOV_NOISE_DIM>(BIAS, 0)
        .copy_from(&(r.fixed_view::<1, MARKOV_NOISE_DIM>(NODES, 0) * sigma));
    PieceNoise {
        transition: t,
        factor: f,
    }
}

/// The initial covariance of one source's state: zero navigation error, a Gauss-Markov bias in
/// its steady state (`s^2`).
pub fn initial_covariance(strength: &SourceStrength) -> AugMatrix {
    let mut p = AugMatrix::zeros();
    if let SourceStrength::Markov { sigma, .. } = *strength {
        p[(BIAS, BIAS)] = sigma * sigma;
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_propagation_is_the_full_congruence() {
        // T = [[Phi, Gamma], [0, d]] as the pieces make it, P symmetric positive definite.
        let mut t = AugMatrix::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 / 11.0 - 0.4);
        for j in 0..BIAS {
            t[(BIAS, j)] = 0.0;
        }
        t[(BIAS, BIAS)] = 0.93;
        let a = AugMatrix::from_fn(|i, j| ((i * 5 + j * 2) % 13) as f64 / 13.0 - 0.5);
        let p = a * a.transpose() + AugMatrix::identity();
        let factor = NoiseFactor::from_fn(|i, j| ((i + 2 * j) % 5) as f64 - 2.0);
        let noise = PieceNoise {
            transition: t,
            factor,
        };
        let want = t * p * t.transpose() + factor * factor.transpose();
        let got = noise.propagate(&p);
        assert!((got - want).amax() < 1e-13 * want.amax());
        let t2 = congruence(&t, &AugMatrix::identity());
        let mut t2 = t2 * 0.1;
        for j in 0..BIAS {
            t2[(BIAS, j)] = 0.0;
        }
        assert!((compose(&t2, &t) - t2 * t).amax() < 1e-14 * (t2 * t).amax());
    }

    #[test]
    fn initial_covariance_is_zero_but_for_the_bias_steady_state() {
        let p = initial_covariance(&SourceStrength::Markov {
            sigma: 3.0,
            tau_s: 10.0,
        });
        assert_eq!(p[(BIAS, BIAS)], 9.0);
        assert_eq!(p.sum(), 9.0);
        assert_eq!(
            initial_covariance(&SourceStrength::White { psd: 2.0 }),
            AugMatrix::zeros()
        );
    }
}
