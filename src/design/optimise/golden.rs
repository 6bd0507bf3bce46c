//! One continuous parameter at a time (the rate, the dwell): golden-section search on an
//! interval, its two ends included, since the best rate or dwell often sits at a bound.

/// `(sqrt(5) - 1) / 2`: each step keeps this fraction of the bracket.
const INVERSE_PHI: f64 = 0.618_033_988_749_894_9;

/// The best `(x, f(x))` seen minimising `f` over `[lo, hi]`: both ends, then `interior` points
/// of a golden-section search (exact for a unimodal `f`, a local refinement otherwise). `f` gives
/// `None` where it cannot say (the search's budget is spent, or `x` is not allowed): the search
/// then stops, keeping what it has.
pub fn golden_section(
    lo: f64,
    hi: f64,
    interior: usize,
    mut f: impl FnMut(f64) -> Option<f64>,
) -> Option<(f64, f64)> {
    let mut best: Option<(f64, f64)> = None;
    let consider = |x: f64, y: Option<f64>, best: &mut Option<(f64, f64)>| {
        if let Some(y) = y {
            if best.is_none_or(|(_, b)| y < b) {
                *best = Some((x, y));
            }
        }
    };
    consider(lo, f(lo), &mut best);
    if hi <= lo {
        return best;
    }
    consider(hi, f(hi), &mut best);
    let (mut a, mut b) = (lo, hi);
    let mut c = b - INVERSE_PHI * (b - a);
    let mut d = a + INVERSE_PHI * (b - a);
    let mut fc = f(c);
    consider(c, fc, &mut best);
    let mut fd = f(d);
    consider(d, fd, &mut best);
    for _ in 2..interior {
        let (Some(yc), Some(yd)) = (fc, fd) else {
            break;
        };
        if yc <= yd {
            (b, d, fd) = (d, c, fc);
            c = b - INVERSE_PHI * (b - a);
            fc = f(c);
            consider(c, fc, &mut best);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + INVERSE_PHI * (b - a);
            fd = f(d);
            consider(d, fd, &mut best);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_minimum_of_a_parabola_and_an_end() {
        let mut calls = 0;
        let (x, y) = golden_section(0.0, 10.0, 30, |x| {
            calls += 1;
            Some((x - 3.7) * (x - 3.7) + 1.0)
        })
        .unwrap();
        assert!((x - 3.7).abs() < 1e-4, "{x}");
        assert!((y - 1.0).abs() < 1e-8);
        assert!(calls <= 33, "{calls} calls");
        // Monotone: the end wins.
        let (x, _) = golden_section(2.0, 5.0, 8, Some).unwrap();
        assert_eq!(x, 2.0);
        // Nothing can be evaluated: nothing found.
        assert!(golden_section(0.0, 1.0, 8, |_| None).is_none());
    }
}
