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
//! on the other side of a zero, each with 8 nodes of its own, where `g_i` is taken between the
//! samples by Hermite interpolation ([`super::hermite`]) on its values and slopes there. The
//! slope comes from its two factors, the gyro axis `C_b^n e_i` and the rate `w_i`: the axis turns
//! as `d/dt C_b^n = [w_nb^n x] C_b^n`, and the rate as `d/dt w_ib^b = C_n^b (d/dt w_nb^n - w_nb^n
//! x w_ie^n)` with the body's angular acceleration from the vehicle's and the gimbals' motion
//! ([`crate::engine::vehicle::VehicleMotion::imu_motion_and_acceleration`]). (Interpolating
//! the product, rather than each factor, takes three sums a node where it took four; the 72 h
//! ship moves by 1e-11 of its smallest component.) No attitude is
//! computed beyond the piece's 10 samples. (A true attitude at each of those nodes cost 8 a
//! part, about 16 a piece beside the 10 samples on the ship of `benches/ship.toml`; the values
//! alone, without the slopes, miss a body rate, which carries the sway's harmonics twice over,
//! by 1e-8 of it, which moved the 72 h ship's small U component of the accumulated angle by
//! 3e-5 of itself.)
//!
//! The zeros of `w_i` come from its samples too: between two neighbouring samples it is the
//! cubic through their values and slopes, whose sign changes are found exactly (its turning
//! points cut it into monotone stretches), each then moved onto the degree-19 interpolant by a
//! Newton step. That replaced a scan of the interpolant on 32 even steps, which on pieces of half
//! a sway period moved a 72 h run's U accumulated angle by 1e-5 of itself (the cubics: 5e-8).
//!
//! Checked against the cut parts of the scan of [`RATE_SCAN_POINTS`] true attitudes (each sign
//! change bracketed on the true rate), with true attitudes at every node, to 1e-10 of the piece's
//! response, and against a brute-force integral to 1e-8 (its own error).

use super::*;
use crate::engine::drift::SplitForcing;
use crate::engine::navigation::{gauss_legendre_on, TaylorPowers};
use nalgebra::Matrix3;
use smallvec::SmallVec;

/// A piece's sign changes of one body rate, each with the sign after it.
type Zeros = SmallVec<[(f64, f64); 8]>;
/// A piece cut at a body rate's zeros: each part's start, end (fractions) and sign.
type SignedParts = SmallVec<[(f64, f64, f64); 8]>;

/// The fixed interpolation of a piece's samples (as fractions of the piece), and the powers of
/// `A` the minority parts are propagated with.
#[derive(Clone, Debug)]
pub(super) struct RateZeroRule {
    hermite: HermiteRule,
    powers: TaylorPowers,
}

/// One sample of a piece: the forcing taken apart, the gyro axes in `n` and the slopes of both.
struct Sample {
    split: SplitForcing,
    c_b_n: Matrix3<f64>,
    /// `d/dt C_b^n = [w_nb^n x] C_b^n`.
    c_b_n_dot: Matrix3<f64>,
    /// `d/dt w_ib^b`, rad/s^2.
    w_ib_b_dot: Vector3<f64>,
}

impl Sample {
    /// The sample of `motion` with the body's angular acceleration `w_nb_n_dot`:
    /// `d/dt w_ib^b = C_n^b (d/dt w_nb^n - w_nb^n x w_ie^n)` (`w_ie^n` is fixed in `n`).
    fn new(sources: &ErrorSources, motion: &ImuMotion, w_nb_n_dot: &Vector3<f64>) -> Self {
        let c_n_b = motion.c_b_n.transpose();
        Self {
            split: sources.split_at_rate_zeros(motion),
            c_b_n: motion.c_b_n,
            c_b_n_dot: motion.w_nb_n.cross_matrix() * motion.c_b_n,
            w_ib_b_dot: c_n_b * (w_nb_n_dot - motion.w_nb_n.cross(&sources.w_ie_n)),
        }
    }
}

impl RateZeroRule {
    /// The rule for the error model's matrix `a`.
    pub(super) fn new(a: &StateMatrix) -> Self {
        Self {
            hermite: HermiteRule::new(),
            powers: TaylorPowers::of(a),
        }
    }

    /// Where the interpolant of `data` changes sign, as fractions of the piece, sorted, each with
    /// the sign after it; and the sign the piece starts with.
    ///
    /// Between two neighbouring samples the function is taken as the cubic through their values
    /// and slopes, whose sign changes are found exactly (its turning points cut it into monotone
    /// stretches), and each zero is then moved onto the interpolant's by a Newton step. Over a
    /// gap of at most a fifth of the piece the cubic errs by its fourth derivative times the
    /// gap to the fourth over 384, about 2e-4 of a 10 s sway's rate over a third of its period:
    /// a zero moves by about 1e-4 of the piece before the step, and a dip of the rate shallower
    /// than that, which it misses, changes `|w_i|` by less than its depth over less than the gap.
    fn zeros_of(&self, data: &HermiteData) -> (Zeros, f64) {
        let sign_of = |v: f64| if v < 0.0 { -1.0 } else { 1.0 };
        let u = &self.hermite.fractions;
        let mut zeros = Zeros::new();
        for j in 0..SAMPLES - 1 {
            let gap = u[j + 1] - u[j];
            let (p0, p1) = (data[j], data[j + 1]);
            let (d0, d1) = (data[SAMPLES + j] * gap, data[SAMPLES + j + 1] * gap);
            // The cubic strays from its ends' values by at most 4/27 of each slope: none here.
            if (p0 < 0.0) == (p1 < 0.0) && p0.abs().min(p1.abs()) > 0.15 * (d0.abs() + d1.abs()) {
                continue;
            }
            let changes = cubic_hermite_sign_changes(p0, d0, p1, d1);
            let count = changes.len();
            for (k, t) in changes.into_iter().enumerate() {
                let z = self.newton_step(data, u[j] + t * gap, (u[j], u[j + 1]));
                // The sign after the zero: the next sample's if it is the last zero of the gap.
                let after = if (count - k) % 2 == 1 {
                    sign_of(p1)
                } else {
                    -sign_of(p1)
                };
                zeros.push((z, after));
            }
        }
        // A rate that starts at exactly 0 takes its sign from its slope there.
        let first = if data[0] != 0.0 {
            data[0]
        } else {
            data[SAMPLES]
        };
        (zeros, sign_of(first))
    }

    /// One Newton step from `u` toward the interpolant's zero, kept inside `bounds`.
    fn newton_step(&self, data: &HermiteData, u: f64, bounds: (f64, f64)) -> f64 {
        let value = dot(&self.hermite.coefficients_at(u), data);
        let slope = dot(&self.hermite.slope_coefficients_at(u), data);
        let next = u - value / slope;
        if next.is_finite() && next > bounds.0 && next < bounds.1 {
            next
        } else {
            u
        }
    }

    /// The samples of the piece of `h_s` starting at `at`: its start, its nodes and its end,
    /// whose rate is the limit from inside the piece (a course change may start or end there,
    /// and its rate jump belongs to the next piece).
    fn samples(
        &self,
        quadrature: &Quadrature,
        at: StepTime,
        map: &IntervalMap,
    ) -> [Sample; SAMPLES] {
        let h_s = map.h_s;
        let gimbal_accel = quadrature.gimbal_acceleration(at, h_s);
        let trig = quadrature.piece_angles(at, h_s);
        // The nodes at the map's own offsets: the smooth part is the map's quadrature.
        let mut times_s = [0.0; SAMPLES];
        times_s[1..=NODES_PER_INTERVAL].copy_from_slice(&map.node_offsets_s);
        times_s[SAMPLES - 1] = h_s;
        std::array::from_fn(|j| {
            let side = if j + 1 == SAMPLES {
                Side::Before
            } else {
                Side::After
            };
            let (motion, w_nb_n_dot) =
                quadrature.motion_and_acceleration(at.later(times_s[j]), gimbal_accel, side, &trig);
            Sample::new(&quadrature.sources, &motion, &w_nb_n_dot)
        })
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
        let samples = self.samples(quadrature, at, map);
        let mut node_eps: [Vector3<f64>; NODES_PER_INTERVAL] =
            std::array::from_fn(|k| samples[k + 1].split.smooth_eps_n);
        let mut minority: SmallVec<[(f64, Vector3<f64>); 4 * NODES_PER_INTERVAL]> = SmallVec::new();
        for axis in 0..3 {
            let asymmetry = quadrature.sources.gyro.scale_asymmetry[axis];
            if asymmetry == 0.0 {
                continue;
            }
            let mut rate = [0.0; 2 * SAMPLES];
            for (j, sample) in samples.iter().enumerate() {
                rate[j] = sample.split.w_ib_b[axis];
                rate[SAMPLES + j] = sample.w_ib_b_dot[axis] * h_s;
            }
            let parts = self.signed_parts(&rate);
            let majority = majority_sign(&parts);
            for (eps, s) in node_eps.iter_mut().zip(&samples[1..=NODES_PER_INTERVAL]) {
                *eps += s.split.asymmetry_n[axis] * majority;
            }
            if parts.len() == 1 {
                continue;
            }
            // `g_i / dKa_i`, the gyro axis in `n` times the rate, a component at a time, with
            // its slope `(C_b^n e_i)' w_i + C_b^n e_i w_i'`.
            let mut g_n = [[0.0; 2 * SAMPLES]; 3];
            for (j, sample) in samples.iter().enumerate() {
                for (row, data) in g_n.iter_mut().enumerate() {
                    let (axis, axis_slope) =
                        (sample.c_b_n[(row, axis)], sample.c_b_n_dot[(row, axis)]);
                    data[j] = axis * rate[j];
                    data[SAMPLES + j] = axis_slope * h_s * rate[j] + axis * rate[SAMPLES + j];
                }
            }
            for &(start, end, sign) in parts.iter().filter(|p| p.2 != majority) {
                for (t_s, w_s) in gauss_legendre_on(start * h_s, end * h_s) {
                    let c = self.hermite.coefficients_at(t_s / h_s);
                    let g_at = Vector3::from_fn(|row, _| dot(&c, &g_n[row]));
                    minority.push((h_s - t_s, g_at * (asymmetry * (sign - majority) * w_s)));
                }
            }
        }
        let b: [StateVector; NODES_PER_INTERVAL] =
            std::array::from_fn(|k| forcing_vector(&node_eps[k], &samples[k + 1].split.nabla_n));
        let smooth = map.forced_response(&b);
        if minority.is_empty() {
            smooth
        } else {
            smooth + self.powers.sum_exp_times_drift(&minority)
        }
    }

    /// The piece cut at the zeros of the interpolant of `rate`: each part's start and end (as
    /// fractions) and the sign of the rate over it.
    fn signed_parts(&self, rate: &HermiteData) -> SignedParts {
        let (zeros, mut sign) = self.zeros_of(rate);
        let mut parts = SignedParts::new();
        let mut start = 0.0;
        for (end, after) in zeros.into_iter().chain(std::iter::once((1.0, 0.0))) {
            parts.push((start, end, sign));
            (start, sign) = (end, after);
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
    /// true rate, and a course change's cuts) and each part integrated with its own 8 nodes at
    /// true attitudes, and every eighth against the brute force. Returns how many pieces had a
    /// rate zero.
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
