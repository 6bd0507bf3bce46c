//! The asymmetry's kinks on a moving deck, found and integrated from the piece's own samples.
//!
//! The asymmetry adds `C_b^n e_i dKa_i |w_i|` to `eps^n`: a kink wherever a body rate `w_i`
//! crosses zero, which on a swaying deck is several times a sway period. Cutting the piece
//! there and integrating each part with its own nodes costs a scan of the body rate and 8 new
//! attitudes a part. Here the piece is sampled once, at its ends and its 8 quadrature nodes
//! (which the smooth forcing needs anyway), and the forcing is taken apart
//! ([`crate::engine::drift::ErrorSources::split_at_rate_zeros`]):
//!
//! ```text
//! int e^{A (h - s)} b(s) ds = int e^{A (h - s)} [b_smooth + sum_i s_i g_i] ds                (8 nodes, the piece's map)
//!                           + sum_i sum_{parts where sign(w_i) != s_i} int e^{A (h - s)} (sign(w_i) - s_i) g_i ds
//! ```
//!
//! with `g_i = C_b^n e_i dKa_i w_i` smooth and `s_i` the sign `w_i` has over most of the piece.
//! The identity is exact for any `s_i`; the first integral's forcing is smooth, so the piece's
//! own map integrates it as the pieces without kinks are. The second runs over the short parts
//! on the other side of a zero, each with 8 nodes of its own (true attitudes: `g_i` carries the
//! attitude's harmonics twice over, which a polynomial through 10 samples misses by 1e-5).
//!
//! Only where the zeros are comes from the polynomial through the 10 samples of `w_i`, which errs
//! by about 1e-8 of it over a third of a 10 s sway: that moves a zero by about as much of the
//! piece, and the integral by its square. The sign is scanned on [`SCAN_INTERVALS`] even steps
//! of the polynomial, where the scan it replaces took [`RATE_SCAN_POINTS`] attitudes; a pair of
//! zeros closer than a step is a dip of `w_i` whose `|w_i|` differs from the smooth one by less
//! than `w_i''` times the step squared, a kink pair nothing downstream can see (both scans miss
//! it). Checked against the cut parts of that scan (1e-10) and a brute-force integral (1e-8).

use super::*;
use crate::engine::drift::SplitForcing;
use crate::engine::navigation::{gauss_legendre_on, TaylorPowers};

/// Samples per piece: its start, its 8 quadrature nodes, its end.
const SAMPLES: usize = NODES_PER_INTERVAL + 2;

/// Even steps of the piece on which the interpolant's sign is scanned.
pub(super) const SCAN_INTERVALS: usize = 32;

/// The fixed interpolation and scan of a piece's samples (as fractions of the piece), and the
/// powers of `A` the minority parts are propagated with.
#[derive(Clone, Debug)]
pub(super) struct RateZeroRule {
    /// The samples' times as fractions of the piece: 0, the quadrature nodes, 1.
    fractions: [f64; SAMPLES],
    /// Barycentric weights of [`Self::fractions`].
    weights: [f64; SAMPLES],
    /// The interpolant at scan point `m / SCAN_INTERVALS` is `sum_j scan[m][j] f_j`.
    scan: Vec<[f64; SAMPLES]>,
    powers: TaylorPowers,
}

impl RateZeroRule {
    /// The rule for the error model's matrix `a`.
    pub(super) fn new(a: &StateMatrix) -> Self {
        let mut fractions = [0.0; SAMPLES];
        for (f, (t, _)) in fractions[1..=NODES_PER_INTERVAL]
            .iter_mut()
            .zip(gauss_legendre_on(0.0, 1.0))
        {
            *f = t;
        }
        fractions[SAMPLES - 1] = 1.0;
        let weights = std::array::from_fn(|j| {
            let product: f64 = (0..SAMPLES)
                .filter(|&m| m != j)
                .map(|m| fractions[j] - fractions[m])
                .product();
            1.0 / product
        });
        let mut rule = Self {
            fractions,
            weights,
            scan: Vec::new(),
            powers: TaylorPowers::of(a),
        };
        rule.scan = (0..=SCAN_INTERVALS)
            .map(|m| rule.coefficients_at(m as f64 / SCAN_INTERVALS as f64))
            .collect();
        rule
    }

    /// The interpolation coefficients at fraction `u` of the piece: `p(u) = sum_j c_j f_j`
    /// (the barycentric formula; a sample's own point gives that sample).
    fn coefficients_at(&self, u: f64) -> [f64; SAMPLES] {
        let mut c = [0.0; SAMPLES];
        if let Some(j) = self.fractions.iter().position(|&f| f == u) {
            c[j] = 1.0;
            return c;
        }
        let mut total = 0.0;
        for (cj, (f, w)) in c.iter_mut().zip(self.fractions.iter().zip(&self.weights)) {
            *cj = w / (u - f);
            total += *cj;
        }
        c.map(|cj| cj / total)
    }

    /// The interpolant of `values` at fraction `u`.
    fn value_at(&self, values: &[f64; SAMPLES], u: f64) -> f64 {
        dot(&self.coefficients_at(u), values)
    }

    /// Where the interpolant of `values` changes sign, as fractions of the piece, sorted.
    ///
    /// Samples of one sign that all stand further from zero than half their spread have none:
    /// between samples a fifth of the piece apart or closer, the interpolant of a function this
    /// smooth (module doc) strays from them by about 1e-8 of the spread, not half of it.
    fn zeros_of(&self, values: &[f64; SAMPLES]) -> Vec<f64> {
        let (lo, hi) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        if lo > 0.5 * (hi - lo) || -hi > 0.5 * (hi - lo) {
            return Vec::new();
        }
        let mut zeros = Vec::new();
        let step = 1.0 / SCAN_INTERVALS as f64;
        let mut previous = values[0];
        for (m, row) in self.scan.iter().enumerate().skip(1) {
            let p = dot(row, values);
            if (previous < 0.0) != (p < 0.0) && previous != 0.0 && p != 0.0 {
                let (lo, hi) = ((m - 1) as f64 * step, m as f64 * step);
                let f = |u: f64| self.value_at(values, u);
                zeros.push(bracketed_zero(f, (lo, previous), (hi, p)));
            }
            previous = p;
        }
        zeros
    }

    /// The forced response over the piece of `map` starting at `at` on a moving deck, with the
    /// asymmetry's kinks (module doc). The piece holds no course change's start or end.
    pub(super) fn forced(
        &self,
        quadrature: &Quadrature,
        map: &IntervalMap,
        at: StepTime,
    ) -> StateVector {
        let h_s = map.h_s;
        let mut times_s = [0.0; SAMPLES];
        times_s[1..=NODES_PER_INTERVAL].copy_from_slice(&map.node_offsets_s);
        times_s[SAMPLES - 1] = h_s;
        // The end's rate is the limit from inside the piece: a course change may start or end
        // there, and its rate jump belongs to the next piece.
        let samples: [SplitForcing; SAMPLES] = std::array::from_fn(|j| {
            let motion = if j + 1 == SAMPLES {
                quadrature.motion_before(at.later(h_s))
            } else {
                quadrature.motion(at.later(times_s[j]))
            };
            quadrature.sources.split_at_rate_zeros(&motion)
        });
        let mut node_eps: [Vector3<f64>; NODES_PER_INTERVAL] =
            std::array::from_fn(|k| samples[k + 1].smooth_eps_n);
        let mut minority: Vec<(f64, StateVector)> = Vec::new();
        for axis in 0..3 {
            if quadrature.sources.gyro.scale_asymmetry[axis] == 0.0 {
                continue;
            }
            let rates: [f64; SAMPLES] = std::array::from_fn(|j| samples[j].w_ib_b[axis]);
            let parts = self.signed_parts(&rates);
            let majority = majority_sign(&parts);
            for (eps, s) in node_eps.iter_mut().zip(&samples[1..=NODES_PER_INTERVAL]) {
                *eps += s.asymmetry_n[axis] * majority;
            }
            for &(start, end, sign) in parts.iter().filter(|p| p.2 != majority) {
                for (t_s, w_s) in gauss_legendre_on(start * h_s, end * h_s) {
                    let motion = quadrature.motion(at.later(t_s));
                    let g = quadrature.sources.split_at_rate_zeros(&motion).asymmetry_n[axis];
                    let eps = g * ((sign - majority) * w_s);
                    minority.push((h_s - t_s, forcing_vector(&eps, &Vector3::zeros())));
                }
            }
        }
        let b: [StateVector; NODES_PER_INTERVAL] =
            std::array::from_fn(|k| forcing_vector(&node_eps[k], &samples[k + 1].nabla_n));
        let smooth = map.forced_response(&b);
        if minority.is_empty() {
            smooth
        } else {
            smooth + self.powers.sum_exp_times(&minority)
        }
    }

    /// The piece cut at the zeros of the interpolant of `rates`: each part's start and end (as
    /// fractions) and the sign of the rate over it.
    fn signed_parts(&self, rates: &[f64; SAMPLES]) -> Vec<(f64, f64, f64)> {
        let zeros = self.zeros_of(rates);
        let mut parts = Vec::with_capacity(zeros.len() + 1);
        let mut start = 0.0;
        for end in zeros.into_iter().chain(std::iter::once(1.0)) {
            let mid = self.value_at(rates, 0.5 * (start + end));
            parts.push((start, end, if mid < 0.0 { -1.0 } else { 1.0 }));
            start = end;
        }
        parts
    }
}

/// The sign the parts hold over most of the piece.
fn majority_sign(parts: &[(f64, f64, f64)]) -> f64 {
    let positive: f64 = parts.iter().filter(|p| p.2 > 0.0).map(|p| p.1 - p.0).sum();
    if positive >= 0.5 {
        1.0
    } else {
        -1.0
    }
}

fn dot(a: &[f64; SAMPLES], b: &[f64; SAMPLES]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::attitude::ImuMounting;
    use crate::engine::navigation::{exp_times, STATE_DIM};
    use crate::engine::vehicle::Sway;

    /// A dual-axis-16 IMU on a ship rolling 10 deg and pitching 3 deg (10 s), every constant
    /// gyro term on, the asymmetry too.
    fn swaying_ship() -> SimulationInput {
        let gyro = GyroErrors {
            bias_rad_s: Vector3::new(3e-8, -2e-8, 5e-8),
            scale_factor: Vector3::new(2e-5, -1e-5, 3e-5),
            scale_asymmetry: Vector3::new(1e-5, 2e-5, -1.5e-5),
            ..GyroErrors::default()
        };
        SimulationInput {
            gyro,
            accel: AccelErrors::default(),
            imu: ImuMounting {
                heading_rad: 0.3,
                tilt_rad: 0.035,
                tilt_azimuth_rad: 0.5,
            },
            latitude_rad: 0.7,
            earth_model: EarthModel::Wgs84,
            scheme: Scheme::dual_axis_16(9f64.to_radians(), 30.0).expect("a valid scheme"),
            vehicle: VehicleMotion {
                heading_rad: 0.5,
                roll: Sway {
                    amplitude_rad: 10f64.to_radians(),
                    period_s: 10.0,
                },
                pitch: Sway {
                    amplitude_rad: 3f64.to_radians(),
                    period_s: 10.0,
                },
                ..VehicleMotion::default()
            },
            duration_s: 3600.0,
            initial_state: NavErrorState::default(),
        }
    }

    /// `int_0^h e^{A (h - s)} b(s) ds` by 8-point Gauss-Legendre on `n` even parts, each node's
    /// forcing the whole `eps^n` with its `|w|`: converges as the parts shrink, kinks or not.
    fn brute_force(q: &Quadrature, at: StepTime, h_s: f64, n: usize) -> StateVector {
        let mut g = StateVector::zeros();
        for part in 0..n {
            let (a, b) = (
                part as f64 * h_s / n as f64,
                (part + 1) as f64 * h_s / n as f64,
            );
            for (t, w) in gauss_legendre_on(a, b) {
                let (eps, nabla) = q.sources.eps_and_nabla_n(&q.motion(at.later(t)));
                g += exp_times(&q.a, h_s - t, &forcing_vector(&eps, &nabla)) * w;
            }
        }
        g
    }

    fn assert_close(got: &StateVector, want: &StateVector, tolerance: f64, what: &str) {
        for i in 0..STATE_DIM {
            assert!(
                (got[i] - want[i]).abs() <= tolerance * want.amax(),
                "{what}, state {i}: {:e} vs {:e}",
                got[i],
                want[i]
            );
        }
    }

    /// Checks `q.forced` on `spans` (in period `period_k`) against the piece cut at each of its
    /// kinks ([`Quadrature::kinks`]: a scan of 16 attitudes, each sign change bracketed on the
    /// true rate, and a course change's cuts) and each part integrated with its own 8 nodes, and every eighth against the brute force.
    /// Returns how many pieces had a rate zero.
    fn check_pieces(q: &Quadrature, period_k: f64, spans: &[PieceSpan]) -> usize {
        let mut with_zeros = 0;
        for (n, span) in spans.iter().enumerate() {
            let at = StepTime {
                period_k,
                step_index: span.step_index,
                offset_in_step_s: span.offset_in_step_s,
            };
            let h_s = span.length_s;
            let piece = Piece {
                period_in_cycle: 0,
                step_index: span.step_index,
                offset_in_step_s: span.offset_in_step_s,
                start_in_cycle_s: span.start_in_cycle_s,
                length_s: h_s,
                map_index: 0,
            };
            let got = q.forced(&IntervalMap::new(&q.a, h_s), period_k, &piece);
            // The kinks the cut path takes: the scan's zeros and a course change's cuts.
            let cuts = q.kinks(at, h_s);
            with_zeros += usize::from(!q.rate_sign_changes_numeric(at, h_s).is_empty());
            let parts = forced_response_in_parts(&q.a, h_s, &cuts, |s| {
                let (eps, nabla) = q.sources.eps_and_nabla_n(&q.motion(at.later(s)));
                forcing_vector(&eps, &nabla)
            });
            let what = format!("piece at {} s", span.start_in_cycle_s);
            assert_close(&got, &parts, 1e-10, &what);
            if n % 8 == 0 {
                // Blind to the kinks: its error falls as the square of its parts' length.
                let brute = brute_force(q, at, h_s, 3200);
                assert_close(
                    &got,
                    &brute,
                    1e-8,
                    &format!("{what} against the brute force"),
                );
            }
        }
        with_zeros
    }

    fn quadrature_of(input: &SimulationInput) -> Quadrature {
        Quadrature::new(
            input.scheme.clone(),
            input.vehicle.clone(),
            input.sources(),
            error_dynamics_matrix(&input.earth()),
        )
    }

    #[test]
    fn a_swaying_piece_with_rate_zeros_matches_the_cut_parts_and_a_brute_force_integral() {
        let q = quadrature_of(&swaying_ship());
        assert!(q.rate_zeros.is_some(), "a moving deck with the asymmetry");
        let layout = PieceLayout::new(&q.scheme, &q.vehicle, &PropagationOptions::default());
        let spans: Vec<PieceSpan> = layout.pieces.iter().step_by(3).take(40).copied().collect();
        let with_zeros = check_pieces(&q, 3.0, &spans);
        assert!(
            with_zeros >= 20,
            "only {with_zeros} of 40 pieces had a rate zero"
        );
    }

    #[test]
    fn pieces_that_end_where_a_course_change_starts_or_ends_take_the_rate_of_their_side() {
        let mut input = swaying_ship();
        // 90 deg at 3 deg/s from 300 s: its start, end and 30 deg cuts fall on piece ends.
        input.vehicle.turns = vec![crate::engine::vehicle::CourseChange {
            start_s: 300.0,
            angle_rad: 90f64.to_radians(),
            speed_rad_s: 3f64.to_radians(),
        }];
        let q = quadrature_of(&input);
        let layout = PieceLayout::new(&q.scheme, &q.vehicle, &PropagationOptions::default());
        let spans: Vec<PieceSpan> = layout
            .pieces
            .iter()
            .filter(|p| (290.0..340.0).contains(&p.start_in_cycle_s))
            .copied()
            .collect();
        assert!(spans
            .iter()
            .any(|p| p.start_in_cycle_s + p.length_s == 300.0));
        assert!(check_pieces(&q, 0.0, &spans) >= 5);
    }
}
