//! How far a computing run is and how long it still takes, in the words the progress line
//! uses: "computing... 12 % - about 40 s left".

/// How far a computing run is, and how long it has taken so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunProgress {
    /// How far the run is, 0 to 1.
    pub fraction: f64,
    /// Wall time since the run started, s.
    pub elapsed_s: f64,
}

/// The least wall time an estimate goes by, s: the first slices include building the run (and,
/// on the web, code the browser has not optimised yet). Not a least progress: a run of hours is
/// at a hundredth of a percent after a second, and its estimate is already the one to show.
const ESTIMATE_MIN_ELAPSED_S: f64 = 1.0;

impl RunProgress {
    /// The wall time left at the rate so far, s; `None` until there is enough to go by.
    pub fn remaining_s(&self) -> Option<f64> {
        let f = self.fraction;
        (f > 0.0 && f < 1.0 && self.elapsed_s >= ESTIMATE_MIN_ELAPSED_S)
            .then(|| self.elapsed_s * (1.0 - f) / f)
    }

    /// The progress line: "computing... 12 % - about 40 s left" (or "- estimating the time
    /// left" at first).
    pub fn text(&self) -> String {
        let left = match self.remaining_s() {
            Some(s) => format!("about {} left", duration_words(s)),
            None => "estimating the time left".to_owned(),
        };
        format!("computing... {:.0} % - {left}", 100.0 * self.fraction)
    }
}

/// A wall time in round words: "5 s", "40 s", "3 min", "1 h 20 min".
pub fn duration_words(s: f64) -> String {
    let s = s.max(0.0);
    if s < 10.0 {
        format!("{:.0} s", s.ceil().max(1.0))
    } else if s < 90.0 {
        // Tens of seconds are shown to 5 s: the estimate is no finer.
        format!("{:.0} s", (s / 5.0).round() * 5.0)
    } else if s < 3600.0 {
        format!("{:.0} min", (s / 60.0).round())
    } else {
        let min = (s / 60.0).round();
        format!("{:.0} h {:.0} min", (min / 60.0).floor(), min % 60.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_estimate_is_the_time_left_at_the_rate_so_far() {
        let p = RunProgress {
            fraction: 0.2,
            elapsed_s: 10.0,
        };
        assert_eq!(p.remaining_s(), Some(40.0));
        assert_eq!(p.text(), "computing... 20 % - about 40 s left");
        let early = RunProgress {
            fraction: 0.001,
            elapsed_s: 0.5,
        };
        let hours = RunProgress {
            fraction: 0.0001,
            elapsed_s: 1.2,
        };
        assert_eq!(hours.text(), "computing... 0 % - about 3 h 20 min left");
        assert_eq!(early.remaining_s(), None);
        assert_eq!(early.text(), "computing... 0 % - estimating the time left");
    }

    #[test]
    fn durations_read_in_round_words() {
        assert_eq!(duration_words(0.2), "1 s");
        assert_eq!(duration_words(7.3), "8 s");
        assert_eq!(duration_words(42.0), "40 s");
        assert_eq!(duration_words(200.0), "3 min");
        assert_eq!(duration_words(4800.0), "1 h 20 min");
    }
}
