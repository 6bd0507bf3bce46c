//! The closed form of a run whose scheme never returns to its start ([`ClosedForm`]): on a
//! vehicle at rest and without the gyro asymmetry, period `k`'s forcing is period 0's with the
//! gimbal angles turned on by `k` times the net turn of a period, and every error term is a
//! trigonometric polynomial of degree at most 2 in each gimbal angle (docs/model.md, "The
//! closed form of a scheme that never returns"). So the forced response of period `k` is
//! `sum_m G_m z_m^k` over at most 13 harmonics (and their conjugates), the sum over periods a
//! geometric series of the period map times the phase, and the run jumps from one sample's
//! period to the next in `O(log N)` products.

use super::*;
use nalgebra::Complex;

/// Highest harmonic order in one gimbal angle: `C_b^n` is of degree 1 in the cos and sin of
/// each angle, and no error term holds more than `C_b^n` and `C_n^b` once each.
const MAX_ORDER: i32 = 2;
/// Offsets of one angle that fix a trigonometric polynomial of degree [`MAX_ORDER`]: `2 * 2 + 1`
/// equally spaced samples, whose discrete Fourier transform is its coefficients exactly.
const OFFSETS: usize = 5;
/// Fewest whole periods for which the closed form is taken: it costs one period walked per
/// offset (up to 25) to set up, so a shorter run is walked.
pub(super) const MIN_CLOSED_FORM_PERIODS: usize = 2 * OFFSETS * OFFSETS;

/// Orders `(m_outer, m_inner)` of one harmonic `exp(i (m_outer alpha + m_inner beta))`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HarmonicOrder {
    /// The order in the outer gimbal angle.
    pub outer: i32,
    /// The order in the inner gimbal angle.
    pub inner: i32,
}

/// `exp(i m theta_k)` for the orders `-2..=2` of both angles at period `k`: two sines and
/// cosines, the rest by products.
struct Phases {
    outer: [Complex<f64>; 5],
    inner: [Complex<f64>; 5],
}

impl Phases {
    /// The phases of period `k` under a net turn of `net_rad` (outer, inner) per period: the
    /// angles `k * net` as the walk takes them ([`Scheme::state_in_step`]).
    fn at(net_rad: [f64; 2], k: f64) -> Self {
        let powers = |angle: f64| {
            let (s, c) = angle.sin_cos();
            let z = Complex::new(c, s);
            let z2 = z * z;
            [z2.conj(), z.conj(), Complex::new(1.0, 0.0), z, z2]
        };
        Self {
            outer: powers(k * net_rad[0]),
            inner: powers(k * net_rad[1]),
        }
    }

    fn z(&self, order: HarmonicOrder) -> Complex<f64> {
        let index = |m: i32| (m + MAX_ORDER) as usize;
        self.outer[index(order.outer)] * self.inner[index(order.inner)]
    }
}

/// The harmonics a scheme's forcing holds: orders `-2..=2` in each angle whose net turn per
/// period is not a whole number of turns (the other angle starts every period where it did), of
/// which only one of each conjugate pair `m`, `-m` is kept, weight 2 (1 for `(0, 0)`).
fn harmonic_orders(active: [bool; 2]) -> Vec<(HarmonicOrder, f64)> {
    let range = |on: bool| if on { -MAX_ORDER..=MAX_ORDER } else { 0..=0 };
    let mut orders = Vec::new();
    for outer in range(active[0]) {
        for inner in range(active[1]) {
            if outer > 0 || (outer == 0 && inner >= 0) {
                let weight = if outer == 0 && inner == 0 { 1.0 } else { 2.0 };
                orders.push((HarmonicOrder { outer, inner }, weight));
            }
        }
    }
    orders
}

/// A complex state vector, as its real and imaginary parts.
#[derive(Clone, Copy, Debug)]
struct ComplexState {
    re: StateVector,
    im: StateVector,
}

impl ComplexState {
    /// `Phi self` for a real `Phi`.
    fn transformed(&self, phi: &StateMatrix) -> Self {
        Self {
            re: phi * self.re,
            im: phi * self.im,
        }
    }

    /// `z self`.
    fn scaled(&self, z: Complex<f64>) -> Self {
        Self {
            re: self.re * z.re - self.im * z.im,
            im: self.re * z.im + self.im * z.re,
        }
    }

    /// `Re(z self)`.
    fn real_of_scaled(&self, z: Complex<f64>) -> StateVector {
        self.re * z.re - self.im * z.im
    }

    fn plus(&self, other: &Self) -> Self {
        Self {
            re: self.re + other.re,
            im: self.im + other.im,
        }
    }
}

/// The map of `2^j` periods from period `k`: `x -> phi x + sum_m w_m Re(z_m^k sums_m)`, with
/// `sums_m = sum_{i < 2^j} Phi^{2^j - 1 - i} z_m^i G_m`.
struct Jump {
    periods: usize,
    phi: StateMatrix,
    sums: Vec<ComplexState>,
}

/// The closed form of a run whose scheme never returns to its start, on a vehicle at rest and
/// without the asymmetry: the forced response of period `k` is `sum_m w_m Re(G_m z_m^k)`, and
/// the maps of `2^j` periods ([`Jump`]) take the walk from one sample's period to the next.
pub(super) struct ClosedForm {
    net_rad: [f64; 2],
    orders: Vec<(HarmonicOrder, f64)>,
    /// The maps of 1, 2, 4, ... periods.
    jumps: Vec<Jump>,
    /// `int eps^n dt` of each period, from the same harmonics.
    series: PeriodSeries,
}

/// Whether a run of `input` takes the closed form (under the default options): a scheme that
/// turns but does not jump whole cycles ([`jumps_after`]), on a vehicle that does not move,
/// without the gyro asymmetry, over at least [`MIN_CLOSED_FORM_PERIODS`] whole periods.
pub(super) fn closed_form_applies(input: &SimulationInput) -> bool {
    let scheme = &input.scheme;
    let periods = input.duration_s.max(0.0) / scheme.period_s();
    scheme.turns()
        && !input.vehicle.is_moving()
        && !input.gyro.has_asymmetry()
        && jumps_after(scheme, &input.vehicle).is_none()
        && periods >= MIN_CLOSED_FORM_PERIODS as f64
}

impl ClosedForm {
    /// The closed form of the run `quadrature` drives, its one period cut into `cycle`'s
    /// pieces, with jumps of up to `periods` periods: the forced response of one period walked
    /// at 5 (single axis) or 25 (both angles turning on) offsets of the gimbal angles, and its
    /// discrete Fourier transform.
    pub(super) fn new(quadrature: &Quadrature, cycle: &Cycle, periods: usize) -> Self {
        let net = quadrature.scheme.net_angles();
        let net_rad = [net.outer_rad, net.inner_rad];
        let active = net_rad.map(|a| !is_whole_turns(a));
        let orders = harmonic_orders(active);
        let counts = active.map(|on| if on { OFFSETS } else { 1 });
        let mut coefficients = vec![
            ComplexState {
                re: StateVector::zeros(),
                im: StateVector::zeros(),
            };
            orders.len()
        ];
        let scale = 1.0 / (counts[0] * counts[1]) as f64;
        for j_outer in 0..counts[0] {
            for j_inner in 0..counts[1] {
                let offsets = [
                    TAU * j_outer as f64 / counts[0] as f64,
                    TAU * j_inner as f64 / counts[1] as f64,
                ];
                let g = period_response(&offset_quadrature(quadrature, offsets), cycle);
                for (c, (order, _)) in coefficients.iter_mut().zip(&orders) {
                    let theta =
                        -(order.outer as f64 * offsets[0] + order.inner as f64 * offsets[1]);
                    let (s, cos) = theta.sin_cos();
                    c.re += g * (cos * scale);
                    c.im += g * (s * scale);
                }
            }
        }
        let phi = cycle.pieces.iter().fold(StateMatrix::identity(), |phi, p| {
            cycle.maps[p.map_index].transition * phi
        });
        let series = PeriodSeries::new(net_rad, &orders, &coefficients);
        let mut closed = Self {
            net_rad,
            orders,
            jumps: vec![Jump {
                periods: 1,
                phi,
                sums: coefficients,
            }],
            series,
        };
        closed.double_up_to(periods);
        closed
    }

    /// Adds the maps of `2^j` periods, each from the one before (`Phi_2n = Phi_n Phi_n`,
    /// `S_2n = Phi_n S_n + z^n S_n`), until they cover `periods`.
    fn double_up_to(&mut self, periods: usize) {
        while let Some(last) = self.jumps.last() {
            if last.periods.saturating_mul(2) > periods.max(1) {
                break;
            }
            let n = last.periods;
            let phases = Phases::at(self.net_rad, n as f64);
            let sums = last
                .sums
                .iter()
                .zip(&self.orders)
                .map(|(s, (order, _))| s.transformed(&last.phi).plus(&s.scaled(phases.z(*order))))
                .collect();
            let next = Jump {
                periods: 2 * n,
                phi: last.phi * last.phi,
                sums,
            };
            self.jumps.push(next);
        }
    }

    /// Takes `x` at the start of period `from` to the start of period `from + count`; returns
    /// the number of maps applied.
    pub(super) fn jump(&self, x: &mut StateVector, from: usize, count: usize) -> usize {
        let (mut k, mut left, mut applied) = (from, count, 0);
        for jump in self.jumps.iter().rev() {
            while left >= jump.periods {
                let phases = Phases::at(self.net_rad, k as f64);
                let mut next = jump.phi * *x;
                for (s, (order, weight)) in jump.sums.iter().zip(&self.orders) {
                    next += s.real_of_scaled(phases.z(*order)) * *weight;
                }
                *x = next;
                k += jump.periods;
                left -= jump.periods;
                applied += 1;
            }
        }
        applied
    }

    /// `int eps^n dt` of each period.
    pub(super) fn series(&self) -> &PeriodSeries {
        &self.series
    }
}

/// The run of `quadrature` with the gimbal angles turned on by `offsets_rad` (outer, inner):
/// the outer one as a vehicle heading that much further round (on a vehicle at rest,
/// `Rz(psi0 + a) Rz(alpha) = Rz(psi0) Rz(alpha + a)`, and `w_nb^n` turns with it), the inner
/// one as the IMU mounted turned that much about the inner axis (`Rx(beta) Rx(b) M`).
fn offset_quadrature(quadrature: &Quadrature, offsets_rad: [f64; 2]) -> Quadrature {
    let mut vehicle = quadrature.vehicle.clone();
    vehicle.heading_rad += offsets_rad[0];
    let mut sources = quadrature.sources;
    sources.m = rot_x(offsets_rad[1]) * sources.m;
    Quadrature::new(quadrature.scheme.clone(), vehicle, sources, quadrature.a)
}

/// The forced response of period 0 of `quadrature`'s run, its pieces `cycle`'s.
fn period_response(quadrature: &Quadrature, cycle: &Cycle) -> StateVector {
    cycle.pieces.iter().fold(StateVector::zeros(), |g, p| {
        let map = &cycle.maps[p.map_index];
        map.transition * g + quadrature.forced(map, 0.0, p)
    })
}

/// One harmonic of [`PeriodSeries`]: `weight Re((re + i im) z^k)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SeriesTerm {
    order: HarmonicOrder,
    weight: f64,
    re: Vector3<f64>,
    im: Vector3<f64>,
}

/// `int eps^n dt` over each period of a run whose scheme never returns to its start, in closed
/// form: period `k`'s is `sum_m w_m Re(c_m z_m^k)`, `z_m = exp(i (m_outer dAlpha + m_inner
/// dBeta))` with the net turns of a period (docs/model.md). A run of millions of periods keeps
/// a dozen coefficients.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodSeries {
    net_rad: [f64; 2],
    terms: Vec<SeriesTerm>,
}

impl PeriodSeries {
    fn new(net_rad: [f64; 2], orders: &[(HarmonicOrder, f64)], g: &[ComplexState]) -> Self {
        let terms = orders
            .iter()
            .zip(g)
            .map(|(&(order, weight), c)| SeriesTerm {
                order,
                weight,
                re: eps_integral_part(&c.re),
                im: eps_integral_part(&c.im),
            })
            .collect();
        Self { net_rad, terms }
    }

    /// `int eps^n dt` over period `k`, rad.
    pub fn at(&self, k: usize) -> Vector3<f64> {
        let phases = Phases::at(self.net_rad, k as f64);
        self.terms.iter().fold(Vector3::zeros(), |sum, t| {
            let z = phases.z(t.order);
            sum + (t.re * z.re - t.im * z.im) * t.weight
        })
    }

    /// `int eps^n dt` over periods `0..n` together, rad: each harmonic's geometric sum
    /// `sum_{k < n} z^k` by doubling (`s_2m = s_m (1 + z^m)`), exact at `z = 1` and near it.
    pub fn sum(&self, n: usize) -> Vector3<f64> {
        self.terms.iter().fold(Vector3::zeros(), |total, t| {
            let s = geometric_sum(self.net_rad, t.order, n);
            total + (t.re * s.re - t.im * s.im) * t.weight
        })
    }

    /// The harmonics' orders `(m_outer, m_inner)`, one of each conjugate pair.
    pub fn orders(&self) -> impl Iterator<Item = HarmonicOrder> + '_ {
        self.terms.iter().map(|t| t.order)
    }
}

/// `sum_{k < n} z^k` for the harmonic `order`, by binary doubling.
fn geometric_sum(net_rad: [f64; 2], order: HarmonicOrder, n: usize) -> Complex<f64> {
    let power = |k: usize| Phases::at(net_rad, k as f64).z(order);
    let one = Complex::new(1.0, 0.0);
    // `block`: the sum over `span` periods; `total`: over the `done` periods so far.
    let (mut block, mut span) = (one, 1usize);
    let (mut total, mut done) = (Complex::new(0.0, 0.0), 0usize);
    let mut left = n;
    while left > 0 {
        if left & 1 == 1 {
            total += power(done) * block;
            done += span;
        }
        left >>= 1;
        if left > 0 {
            block *= one + power(span);
            span *= 2;
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_geometric_sum_by_doubling_is_the_plain_sum() {
        let net = [2.1, -0.7];
        let order = HarmonicOrder {
            outer: 2,
            inner: -1,
        };
        for n in [0, 1, 2, 3, 7, 64, 1000] {
            let plain: Complex<f64> = (0..n).map(|k| Phases::at(net, k as f64).z(order)).sum();
            let doubled = geometric_sum(net, order, n);
            assert!(
                (plain - doubled).norm() < 1e-12 * (n as f64).max(1.0),
                "{n}"
            );
        }
        // At z = 1 the sum is n.
        let zero = HarmonicOrder { outer: 0, inner: 0 };
        assert_eq!(geometric_sum(net, zero, 12345), Complex::new(12345.0, 0.0));
    }

    #[test]
    fn single_axis_keeps_three_harmonics_and_dual_axis_thirteen() {
        assert_eq!(harmonic_orders([true, false]).len(), 3);
        assert_eq!(harmonic_orders([false, true]).len(), 3);
        assert_eq!(harmonic_orders([true, true]).len(), 13);
        let weights: f64 = harmonic_orders([true, true]).iter().map(|o| o.1).sum();
        assert_eq!(weights, 25.0);
    }
}
