//! The walk of a run in slices ([`Propagation`]): cycle by cycle, jumping whole cycles where the
//! forcing repeats, the same run to the bit however it is sliced.

use super::*;

/// A run part way through: [`simulate_streaming`] cut into slices a caller can spread out. The
/// web app, which has no threads, walks a slow run a few milliseconds a frame with
/// [`Propagation::advance`] (the page stays live and shows [`Propagation::fraction_done`]);
/// [`Propagation::finish`] walks what is left and gives the run's output, the same to the bit
/// however the run was sliced (tested).
pub struct Propagation {
    pub(super) earth: EarthAtLatitude,
    pub(super) quadrature: Quadrature,
    pub(super) cycle: Cycle,
    /// Samples only at cycle ends ([`PropagationOptions::samples_at_cycle_ends`], when it
    /// applies).
    pub(super) strobe: bool,
    pub(super) exact_sample_times: bool,
    pub(super) sampler: Sampler,
    /// `int eps^n dt` of the period being walked, rad (the general path).
    pub(super) open_period_rad: Vector3<f64>,
    /// Periods handed to the observer so far (the general path).
    pub(super) recorded: usize,
    /// Whole periods in the run.
    pub(super) whole_periods: usize,
    /// The navigation error state where the walk is.
    pub(super) x: StateVector,
    /// The next cycle to walk.
    pub(super) next_cycle: usize,
    pub(super) period_s: f64,
    pub(super) duration_s: f64,
    pub(super) tolerance_s: f64,
    pub(super) rotates: bool,
    pub(super) closed_form_period_rad: Option<Vector3<f64>>,
    /// The closed form of a scheme that never returns ([`ClosedForm`]), when the run takes it:
    /// the walk then jumps to each sample's period and walks that period only.
    pub(super) closed: Option<ClosedForm>,
    /// Whether the walk has reached the run's end.
    pub(super) done: bool,
    /// The last cycle map learnt on a moving vehicle whose motion repeats with the cycle
    /// ([`Cycle::motion_repeats`]).
    pub(super) learnt: Option<LearntCycle>,
    /// The work units a walked piece counts ([`Propagation::advance`]): one, or under the
    /// gyro asymmetry the points of its rate scan (each piece's kinks are searched anew), so
    /// that a slice takes about the same time either way and a stopped run ends as soon.
    pub(super) piece_work: usize,
}

impl Propagation {
    /// The run of `input` at its start, with about `max_samples` navigation samples. Building it
    /// cuts one cycle into pieces (and, when the scheme returns to its start, integrates that
    /// cycle once): the cost of a few periods.
    pub fn new(input: &SimulationInput, max_samples: usize, options: PropagationOptions) -> Self {
        let earth = input.earth();
        let quadrature = Quadrature::new(
            input.scheme.clone(),
            input.vehicle.clone(),
            input.sources(),
            error_dynamics_matrix(&earth),
        );
        let period_s = input.scheme.period_s();
        let duration_s = input.duration_s.max(0.0);
        let tolerance_s = time_tolerance_s(period_s, duration_s);
        let cycle = Cycle::new(&quadrature, &options);
        let strobe = options.samples_at_cycle_ends && cycle.repeat.is_some();
        let mut sampler = Sampler::new(duration_s, max_samples, tolerance_s);
        let rotates = input.scheme.turns();
        let whole_periods = if rotates {
            // A run of exactly n periods holds n, whatever the rounding of n * period.
            ((duration_s / period_s) * (1.0 + 1e-12)).floor() as usize
        } else {
            0
        };
        let x = input.initial_state.to_vector();
        sampler.offer(0.0, &x, &earth);
        let closed =
            (options.use_periodicity && cycle.repeat.is_none() && closed_form_applies(input))
                .then(|| ClosedForm::new(&quadrature, &cycle, whole_periods + 1));
        Self {
            earth,
            quadrature,
            cycle,
            strobe,
            exact_sample_times: options.exact_sample_times,
            sampler,
            open_period_rad: Vector3::zeros(),
            recorded: 0,
            whole_periods,
            x,
            next_cycle: 0,
            period_s,
            duration_s,
            tolerance_s,
            rotates,
            closed_form_period_rad: input.closed_form_period_integral(),
            closed,
            done: false,
            learnt: None,
            // A piece under the asymmetry is scanned for its kinks: at rest, cut parts build
            // their own maps; on a moving deck, two samples more and the interpolant's scan.
            piece_work: if input.gyro.has_asymmetry() && !input.vehicle.is_moving() {
                1 + RATE_SCAN_POINTS
            } else if input.gyro.has_asymmetry() {
                2
            } else {
                1
            },
        }
    }

    /// Whether the walk has reached the run's end.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// How far the walk is, from 0 at the start to 1 at the end of the run.
    pub fn fraction_done(&self) -> f64 {
        if self.done || self.duration_s <= 0.0 {
            return 1.0;
        }
        (self.next_cycle as f64 * self.cycle.length_s / self.duration_s).clamp(0.0, 1.0)
    }

    /// The navigation samples taken so far, in time order (the run's end state comes only with
    /// [`Propagation::finish`]): what a caller can draw of a run part way through.
    pub fn samples_so_far(&self) -> &[NavSample] {
        &self.sampler.samples
    }

    /// Walks on by whole cycles until about `work` units are done (a unit is one quadrature
    /// piece walked or one cycle jumped, each about a microsecond natively) or the run ends;
    /// returns [`Propagation::is_done`]. A slice never ends inside a cycle, so
    /// a slice is at least one cycle (at most [`MAX_PIECES_PER_PERIOD`] pieces when the cycle is
    /// walked).
    pub fn advance(&mut self, sink: &mut dyn RunObserver, work: usize) -> bool {
        let mut done = 0usize;
        while !self.done && done < work {
            let c = self.next_cycle;
            let cycle_start_s = c as f64 * self.cycle.length_s;
            if cycle_start_s >= self.duration_s - self.tolerance_s {
                self.done = true;
                break;
            }
            if let Some(closed) = &self.closed {
                let to = self.next_walked_period(c);
                if to > c {
                    done += closed.jump(&mut self.x, c, to - c);
                    self.next_cycle = to;
                    continue;
                }
            }
            self.next_cycle += 1;
            done += self.walk_cycle(c, sink) * self.piece_work;
        }
        self.is_done()
    }

    /// Under the closed form, the next period from `c` on the walk must walk piece by piece:
    /// the one whose pieces hold the next sample wanted (its last piece, if the sample falls at
    /// its end), or the one the run ends in. The periods before it are jumped: no sample falls
    /// in them.
    pub(super) fn next_walked_period(&self, c: usize) -> usize {
        let period_s = self.cycle.length_s;
        let start_s = |k: usize| k as f64 * period_s;
        // The period the run ends in: the last whose start is before the end.
        let mut end = ((self.duration_s / period_s).ceil() as usize).max(1);
        while end > 0 && start_s(end) >= self.duration_s - self.tolerance_s {
            end -= 1;
        }
        while start_s(end + 1) < self.duration_s - self.tolerance_s {
            end += 1;
        }
        let sampler = &self.sampler;
        let to = if sampler.next < sampler.last {
            // The last period that starts before the sample time (a sample at a period's start
            // is taken at the end of the period before it, as the walk takes it).
            let t_s = sampler.grid_s(sampler.next) - self.tolerance_s;
            let mut k = ((t_s / period_s).floor().max(0.0)) as usize;
            while k > 0 && start_s(k) >= t_s {
                k -= 1;
            }
            while start_s(k + 1) < t_s {
                k += 1;
            }
            k.min(end)
        } else {
            end
        };
        to.max(c)
    }

    /// Walks cycle `c` (jumping it where its map repeats and no sample falls inside); returns
    /// the work done. Sets [`Propagation::done`] when the run ends inside the cycle.
    pub(super) fn walk_cycle(&mut self, c: usize, sink: &mut dyn RunObserver) -> usize {
        if let Some(work) = self.jump(c, sink) {
            return work;
        }
        let turned_rad = self.motion_key(c);
        let learnt = LearntCycle::map_for(&self.learnt, turned_rad);
        let mut learning = (turned_rad.is_some() && learnt.is_none())
            .then(|| Vec::with_capacity(self.cycle.pieces.len()));
        let cycle = &self.cycle;
        let cycle_start_s = c as f64 * cycle.length_s;
        let quadrature = &self.quadrature;
        for (j, piece) in cycle.pieces.iter().enumerate() {
            let t0_s = cycle_start_s + piece.start_in_cycle_s;
            let remaining_s = self.duration_s - t0_s;
            if remaining_s <= self.tolerance_s {
                self.done = true;
                return j + 1;
            }
            let period_k = (c * cycle.periods + piece.period_in_cycle) as f64;
            if remaining_s < piece.length_s - self.tolerance_s {
                // The run ends inside this piece: a one-off map for the part that is left.
                let map = IntervalMap::new(&quadrature.a, remaining_s);
                let g = quadrature.forced(&map, period_k, piece);
                self.x = map.transition * self.x + g;
                self.done = true;
                return j + 1;
            }
            if self.exact_sample_times && !self.strobe {
                let x0 = self.x;
                let state_at = |t_s: f64| {
                    let part = IntervalMap::new(&quadrature.a, t_s - t0_s);
                    part.transition * x0 + quadrature.forced(&part, period_k, piece)
                };
                let times = (t0_s, t0_s + piece.length_s);
                self.sampler.offer_inside(times, state_at, &self.earth);
            }
            let g = cycle.piece_forced(quadrature, j, period_k, learnt);
            if cycle.repeat.is_none() && self.closed.is_none() {
                if let Some(forced) = &mut learning {
                    forced.push(g);
                }
                // The general path: the period's integral is gathered piece by piece and
                // handed on as the period completes.
                self.open_period_rad += eps_integral_part(&g);
                if cycle.ends_period(j) {
                    let integral = std::mem::take(&mut self.open_period_rad);
                    hand_on(sink, &mut self.recorded, self.whole_periods, integral);
                }
            }
            self.x = cycle.maps[piece.map_index].transition * self.x + g;
            if !self.strobe {
                self.sampler
                    .offer(t0_s + piece.length_s, &self.x, &self.earth);
            }
        }
        if let (Some(forced), Some(turned_rad)) = (learning, turned_rad) {
            let map = self.cycle.map_of(forced);
            self.learnt = Some(LearntCycle { turned_rad, map });
        }
        self.cycle.pieces.len()
    }

    /// Jumps cycle `c` whole where its map is known (the scheme's repeat at rest, or the map
    /// learnt on a moving vehicle for the same heading) and no sample falls inside it (or only
    /// at its end, strobed); returns the work done, `None` when the cycle must be walked.
    fn jump(&mut self, c: usize, sink: &mut dyn RunObserver) -> Option<usize> {
        let cycle_end_s = c as f64 * self.cycle.length_s + self.cycle.length_s;
        let whole = cycle_end_s <= self.duration_s + self.tolerance_s;
        let wants_sample = self.sampler.wants_sample_before(cycle_end_s);
        if let Some(repeat) = &self.cycle.repeat {
            if whole && (self.strobe || !wants_sample) {
                self.x = repeat.phi * self.x + repeat.offset;
                if self.strobe {
                    self.sampler.offer(cycle_end_s, &self.x, &self.earth);
                }
                return Some(1);
            }
            return None;
        }
        let key = self.motion_key(c);
        let map = LearntCycle::map_for(&self.learnt, key).filter(|_| !wants_sample)?;
        self.x = map.phi * self.x + map.offset;
        for &integral in &map.period_integrals {
            hand_on(sink, &mut self.recorded, self.whole_periods, integral);
        }
        Some(1)
    }

    /// On a moving vehicle whose motion repeats with the cycle ([`Cycle::motion_repeats`]):
    /// the heading the course changes turned before cycle `c` when the cycle is whole and no
    /// course change touches it (its forcing is then a repeat of any other such cycle's with
    /// the same heading turned), else `None`.
    fn motion_key(&self, c: usize) -> Option<f64> {
        let start_s = c as f64 * self.cycle.length_s;
        let end_s = start_s + self.cycle.length_s;
        let whole = end_s <= self.duration_s + self.tolerance_s;
        (self.cycle.motion_repeats && whole)
            .then(|| {
                self.quadrature
                    .vehicle
                    .turned_between_changes(start_s, end_s)
            })
            .flatten()
    }

    /// Walks what is left of the run and gives its output; the periods went to `sink` (the same
    /// observer every slice was given).
    pub fn finish(mut self, sink: &mut dyn RunObserver) -> StreamedOutput {
        while !self.advance(sink, usize::MAX) {}
        let final_sample = NavSample::new(self.duration_s, &self.x, &self.earth);
        let samples = self.sampler.finish(final_sample);
        let period_count = match (&self.cycle.repeat, &self.closed) {
            (Some(repeat), _) => {
                sink.repeating(&repeat.period_integrals, self.whole_periods);
                self.whole_periods
            }
            (None, Some(closed)) => {
                sink.series(closed.series(), self.whole_periods);
                self.whole_periods
            }
            (None, None) => self.recorded,
        };
        StreamedOutput {
            period_s: self.period_s,
            rotation_period_s: self.rotates.then_some(self.period_s),
            period_count,
            closed_form_period_rad: self.closed_form_period_rad,
            samples,
            final_sample,
        }
    }
}

/// Hands a whole period's `int eps^n dt` to `sink` and counts it in `recorded`, while fewer
/// than the run's `whole_periods` went (the last piece can end a rounding past the run's end).
fn hand_on(
    sink: &mut dyn RunObserver,
    recorded: &mut usize,
    whole_periods: usize,
    integral_rad: Vector3<f64>,
) {
    if *recorded < whole_periods {
        sink.period(integral_rad);
        *recorded += 1;
    }
}

/// The accumulated angle `int eps^n dt` in a forced response: the accumulated-angle rows have
/// no dynamics, so their forced response is the plain integral of `eps^n` over the piece.
pub(super) fn eps_integral_part(x: &StateVector) -> Vector3<f64> {
    NavErrorState::from_vector(x).eps_integral_n
}
