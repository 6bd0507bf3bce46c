//! Where the navigation samples fall: the grid `k * duration / (n - 1)`, taken at piece ends.

use super::*;

/// Takes about `max_samples` navigation samples, one at (or just after, where the walk's steps
/// fall) each time of the grid `k * duration / (max_samples - 1)`.
pub(super) struct Sampler {
    pub(super) spacing_s: f64,
    /// Index of the next grid time wanted; the last one is the run's end, taken by `finish`.
    pub(super) next: usize,
    pub(super) last: usize,
    pub(super) tolerance_s: f64,
    pub(super) samples: Vec<NavSample>,
}

impl Sampler {
    pub(super) fn new(duration_s: f64, max_samples: usize, tolerance_s: f64) -> Self {
        let last = max_samples.max(2) - 1;
        Self {
            spacing_s: duration_s / last as f64,
            next: 0,
            last,
            tolerance_s,
            samples: Vec::with_capacity(last + 1),
        }
    }

    pub(super) fn grid_s(&self, k: usize) -> f64 {
        k as f64 * self.spacing_s
    }

    /// Whether a grid time before `t_s` is still to be sampled.
    pub(super) fn wants_sample_before(&self, t_s: f64) -> bool {
        self.next < self.last && self.grid_s(self.next) < t_s - self.tolerance_s
    }

    /// The next grid time still wanted if it falls strictly inside `(t0_s, t1_s)`.
    pub(super) fn next_grid_time_inside(&self, t0_s: f64, t1_s: f64) -> Option<f64> {
        let t_s = self.grid_s(self.next);
        (self.next < self.last && t_s > t0_s + self.tolerance_s && t_s < t1_s - self.tolerance_s)
            .then_some(t_s)
    }

    /// Offers the state at each grid time strictly inside `(t0_s, t1_s)`, from `state_at`.
    pub(super) fn offer_inside(
        &mut self,
        (t0_s, t1_s): (f64, f64),
        state_at: impl Fn(f64) -> StateVector,
        earth: &EarthAtLatitude,
    ) {
        while let Some(t_s) = self.next_grid_time_inside(t0_s, t1_s) {
            self.offer(t_s, &state_at(t_s), earth);
        }
    }

    /// The state at `t_s`: kept if it is at or past the next grid time. A time within the
    /// tolerance of a grid time is reported as that grid time, so a CSV reads 45, not
    /// 44.99999999999999.
    pub(super) fn offer(&mut self, t_s: f64, x: &StateVector, earth: &EarthAtLatitude) {
        if self.next >= self.last || t_s < self.grid_s(self.next) - self.tolerance_s {
            return;
        }
        let on_grid = (t_s / self.spacing_s).round();
        let t_s =
            if self.spacing_s > 0.0 && (t_s - on_grid * self.spacing_s).abs() <= self.tolerance_s {
                on_grid * self.spacing_s
            } else {
                t_s
            };
        self.samples.push(NavSample::new(t_s, x, earth));
        while self.next < self.last && self.grid_s(self.next) <= t_s + self.tolerance_s {
            self.next += 1;
        }
    }

    /// The samples, ending with the run's end state at the run's own end time.
    pub(super) fn finish(mut self, final_sample: NavSample) -> Vec<NavSample> {
        match self.samples.last_mut() {
            Some(last) if last.t_s >= final_sample.t_s - self.tolerance_s => *last = final_sample,
            _ => self.samples.push(final_sample),
        }
        self.samples
    }
}
