//! Decimation of a dense series for drawing: where a series has more samples than pixel columns
//! (72 h of a dual-axis scheme is thousands of rotation cycles in ~1000 px), a line through
//! every sample zig-zags between the phases of neighbouring cycles and draws a moiré band in
//! which neither the trend nor the swing within a cycle can be read. [`decimate`] turns such a
//! series into one [`Column`] per pixel column (the least and largest sample in it, and their
//! mean): drawn as a band with the mean inside, the band's height is the swing, the mean line the
//! trend. It is recomputed for the range in view, so zooming in on a few cycles gives back the
//! real curve. Plain data, no egui: tests check it without a window.

/// Above this many samples per column on average a series is drawn as an envelope: at two or
/// fewer a line still shows each sample's place.
pub const DENSE_SAMPLES_PER_COLUMN: f64 = 2.0;

/// Most columns [`decimate`] makes (a guard against a degenerate width or range).
pub const MAX_COLUMNS: usize = 20_000;

/// One column of an envelope: every finite sample with `x_lo <= x < x_hi`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Column {
    /// The column's left edge.
    pub x_lo: f64,
    /// The column's right edge (the next column's left edge).
    pub x_hi: f64,
    /// The least sample.
    pub min: f64,
    /// The largest sample.
    pub max: f64,
    /// The mean of the samples.
    pub mean: f64,
    /// How many samples the column holds (0: a gap, `min`, `max` and `mean` are NaN).
    pub count: usize,
}

impl Column {
    /// Whether the column holds no sample (the series has a gap there or does not reach it).
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }
}

/// What to draw of a series.
#[derive(Clone, Debug, PartialEq)]
pub enum Decimated<'a> {
    /// Sparse enough: the series as it is.
    Line(&'a [[f64; 2]]),
    /// Dense: one column per column width over the range, in order, contiguous.
    Envelope(Vec<Column>),
}

/// The columns of width `column_width` that cover `x_range` (both ends inside): edges at whole
/// multiples of the width, so that a pan keeps each sample in the same column (the band does
/// not shimmer while the view moves). The first column's index and the number of columns;
/// `None` for an empty or non-finite range, or a width that would make more than
/// [`MAX_COLUMNS`].
fn column_edges(x_range: (f64, f64), column_width: f64) -> Option<(f64, usize)> {
    let (lo, hi) = x_range;
    if !(lo.is_finite() && hi.is_finite() && hi > lo && column_width.is_finite())
        || column_width <= 0.0
    {
        return None;
    }
    let first = (lo / column_width).floor();
    // `hi` inside the last column, not on its right edge.
    let count = (hi / column_width).floor() + 1.0 - first;
    if !(1.0..=MAX_COLUMNS as f64).contains(&count) {
        return None;
    }
    Some((first, count as usize))
}

/// Decimates `points` (`[x, y]`, in any order) over `x_range` into columns of `column_width`
/// (in x units: the plot's pixel width in x, or a few of them) when the series holds more than
/// [`DENSE_SAMPLES_PER_COLUMN`] finite samples per column inside the range; otherwise returns it
/// unchanged. Samples with a non-finite `x` or `y` are left out of every column. One pass over
/// the samples and one over the columns: O(n + columns), cheap enough for every frame.
pub fn decimate(points: &[[f64; 2]], x_range: (f64, f64), column_width: f64) -> Decimated<'_> {
    decimate_counting(points, x_range, column_width, &mut 0)
}

/// [`decimate`], adding to `work` one per sample looked at, per step that moves a sample to
/// its column and per column made: the cost a test bounds.
fn decimate_counting<'a>(
    points: &'a [[f64; 2]],
    x_range: (f64, f64),
    column_width: f64,
    work: &mut usize,
) -> Decimated<'a> {
    let Some((first, count)) = column_edges(x_range, column_width) else {
        return Decimated::Line(points);
    };
    // Each edge from its index, the same product everywhere: a sample is in the column whose
    // edges, as [`Column`] reports them, hold it.
    let edge = |k: usize| (first + k as f64) * column_width;
    let (left, right) = (edge(0), edge(count));
    // Per column: count, min, max, sum.
    let mut acc = vec![(0usize, f64::INFINITY, f64::NEG_INFINITY, 0.0f64); count];
    let mut inside = 0usize;
    for &[x, y] in points {
        *work += 1;
        if !(x.is_finite() && y.is_finite()) || x < left || x >= right {
            continue;
        }
        // `x >= left`, so the index is not negative; the division can round across an edge,
        // which the two loops undo.
        let mut k = ((x / column_width).floor() - first).clamp(0.0, (count - 1) as f64) as usize;
        while k > 0 && x < edge(k) {
            k -= 1;
            *work += 1;
        }
        while k + 1 < count && x >= edge(k + 1) {
            k += 1;
            *work += 1;
        }
        let Some(c) = acc.get_mut(k) else {
            continue;
        };
        c.0 += 1;
        c.1 = c.1.min(y);
        c.2 = c.2.max(y);
        c.3 += y;
        inside += 1;
    }
    // Counted over the columns the samples reach, not the whole range: a series that covers a
    // tenth of a wide view is as dense where it is drawn.
    *work += count;
    let occupied = acc.iter().filter(|c| c.0 > 0).count();
    if occupied == 0 || (inside as f64) <= DENSE_SAMPLES_PER_COLUMN * occupied as f64 {
        return Decimated::Line(points);
    }
    let columns = acc
        .into_iter()
        .enumerate()
        .map(|(k, (n, min, max, sum))| {
            let (x_lo, x_hi) = (edge(k), edge(k + 1));
            if n == 0 {
                Column {
                    x_lo,
                    x_hi,
                    min: f64::NAN,
                    max: f64::NAN,
                    mean: f64::NAN,
                    count: 0,
                }
            } else {
                Column {
                    x_lo,
                    x_hi,
                    min,
                    max,
                    // The mean of values inside [min, max] can round past them by an ulp.
                    mean: (sum / n as f64).clamp(min, max),
                    count: n,
                }
            }
        })
        .collect();
    Decimated::Envelope(columns)
}

/// The runs of non-empty columns, in order: each drawn as one band and one mean line (a gap in
/// the data stays a gap, not a band bridged across it).
pub fn runs(columns: &[Column]) -> impl Iterator<Item = &[Column]> {
    columns
        .split(Column::is_empty)
        .filter(|run| !run.is_empty())
}

/// A run as a staircase band: `(x, min, max)` at both edges of each column, so that the band
/// covers every sample of a column however the column is placed. With `window_columns` > 1 the
/// band at a column is the least and largest sample of every column a window that many columns
/// long, centred on it, touches: over a rotation cycle that is the swing within the cycle,
/// where a single column of a few samples of different phases catches only part of it and the
/// band would be ragged. Sliding-window extremes with a monotonic queue: O(columns).
pub fn band(run: &[Column], window_columns: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    band_counting(run, window_columns, &mut 0)
}

/// [`band`], adding to `work` one per queue push and pop.
fn band_counting(
    run: &[Column],
    window_columns: f64,
    work: &mut usize,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let reach = if window_columns.is_finite() && window_columns > 1.0 {
        // Columns either side that a window centred on a column's middle reaches into.
        ((0.5 * window_columns - 0.5).ceil() as usize).min(run.len())
    } else {
        0
    };
    let lows = sliding_extreme(run, reach, |c| c.min, |a, b| a <= b, work);
    let highs = sliding_extreme(run, reach, |c| c.max, |a, b| a >= b, work);
    let mut xs = Vec::with_capacity(2 * run.len());
    let mut lo = Vec::with_capacity(2 * run.len());
    let mut hi = Vec::with_capacity(2 * run.len());
    for ((c, l), h) in run.iter().zip(lows).zip(highs) {
        for x in [c.x_lo, c.x_hi] {
            xs.push(x);
            lo.push(l);
            hi.push(h);
        }
    }
    (xs, lo, hi)
}

/// At each column, the extreme of `value` over the columns within `reach` either side, where
/// `keeps(a, b)` says `a` is at least as extreme as `b`; `work` counts pushes and pops.
fn sliding_extreme(
    run: &[Column],
    reach: usize,
    value: impl Fn(&Column) -> f64,
    keeps: impl Fn(f64, f64) -> bool,
    work: &mut usize,
) -> Vec<f64> {
    let mut out = Vec::with_capacity(run.len());
    // Indices whose values are in extreme order, front the most extreme.
    let mut queue: std::collections::VecDeque<usize> = std::collections::VecDeque::new();
    let mut next = 0;
    for k in 0..run.len() {
        let end = (k + reach).min(run.len() - 1);
        while next <= end {
            let v = value(&run[next]);
            while queue.back().is_some_and(|&b| keeps(v, value(&run[b]))) {
                queue.pop_back();
                *work += 1;
            }
            queue.push_back(next);
            *work += 1;
            next += 1;
        }
        while queue.front().is_some_and(|&f| f + reach < k) {
            queue.pop_front();
            *work += 1;
        }
        out.push(queue.front().map_or(value(&run[k]), |&f| value(&run[f])));
    }
    out
}

/// A run's mean line: `[x, mean]` at each column's centre.
pub fn mean_line(run: &[Column]) -> Vec<[f64; 2]> {
    run.iter()
        .map(|c| [0.5 * (c.x_lo + c.x_hi), c.mean])
        .collect()
}

/// The trend of a run of columns: at each column the mean of the samples in a window
/// `window_columns` columns long centred on it (a window of a whole rotation cycle averages the
/// swing within the cycle out, what is left is the cycle-to-cycle trend; a column's own mean of
/// a few samples of different phases would wander inside the band). A column the window only
/// partly covers counts with the part covered, so that the window is a cycle long however the
/// cycle falls on the columns; at the run's ends the window is cut short. Prefix sums:
/// O(columns).
pub fn trend(run: &[Column], window_columns: f64) -> Vec<[f64; 2]> {
    // sums[k], counts[k]: the samples of the first k columns.
    let mut sums = Vec::with_capacity(run.len() + 1);
    let mut counts = Vec::with_capacity(run.len() + 1);
    let (mut s, mut n) = (0.0f64, 0.0f64);
    sums.push(s);
    counts.push(n);
    for c in run {
        s += c.mean * c.count as f64;
        n += c.count as f64;
        sums.push(s);
        counts.push(n);
    }
    let len = run.len() as f64;
    // The samples left of position `x` (in columns from the run's start), the column at `x`
    // counted with the part of it left of `x`.
    let upto = |table: &[f64], x: f64| -> f64 {
        let x = x.clamp(0.0, len);
        let k = (x.floor() as usize).min(run.len());
        let whole = table.get(k).copied().unwrap_or(0.0);
        let next = table.get(k + 1).copied().unwrap_or(whole);
        whole + (x - k as f64) * (next - whole)
    };
    let half = if window_columns.is_finite() {
        0.5 * window_columns.max(0.0)
    } else {
        0.0
    };
    run.iter()
        .enumerate()
        .map(|(k, c)| {
            let centre = k as f64 + 0.5;
            // At least the column itself: a window narrower than a column is its own mean.
            let h = half.max(0.5);
            let (a, b) = (centre - h, centre + h);
            let n = upto(&counts, b) - upto(&counts, a);
            let mean = if n > 0.0 {
                (upto(&sums, b) - upto(&sums, a)) / n
            } else {
                c.mean
            };
            [0.5 * (c.x_lo + c.x_hi), mean]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 72 h of a swing of +-5 around a slow trend, 2000 samples, the swing's phase moving by
    /// 0.81 of a cycle from one sample to the next (the dual-axis lessons' aliasing).
    fn dense_series() -> Vec<[f64; 2]> {
        (0..2000)
            .map(|i| {
                let t = 72.0 * i as f64 / 1999.0;
                let phase = 0.81 * i as f64 * std::f64::consts::TAU;
                [t, 0.5 * t + 5.0 * phase.sin()]
            })
            .collect()
    }

    fn envelope(d: Decimated<'_>) -> Vec<Column> {
        match d {
            Decimated::Envelope(c) => c,
            Decimated::Line(p) => panic!("a line of {} points, not an envelope", p.len()),
        }
    }

    #[test]
    fn every_sample_lies_in_its_columns_envelope() {
        let points = dense_series();
        // 72 h over 700 px.
        let width = 72.0 / 700.0;
        let columns = envelope(decimate(&points, (0.0, 72.0), width));
        for &[x, y] in &points {
            let inside: Vec<&Column> = columns
                .iter()
                .filter(|c| c.x_lo <= x && x < c.x_hi)
                .collect();
            assert_eq!(inside.len(), 1, "sample at {x} in {} columns", inside.len());
            let c = inside[0];
            assert!(c.min <= y && y <= c.max, "{y} outside {c:?}");
            assert!(c.min <= c.mean && c.mean <= c.max, "{c:?}");
        }
        // The band is the swing: +-5 around 0.5 t, of which three samples of different phases
        // catch most; never more than the swing and the trend's rise across a column.
        let total: usize = columns.iter().map(|c| c.count).sum();
        assert_eq!(total, points.len());
        let spreads: Vec<f64> = columns.iter().map(|c| c.max - c.min).collect();
        let widest = spreads.iter().copied().fold(0.0f64, f64::max);
        assert!(widest > 9.0 && widest <= 10.0 + 0.5 * width, "{widest}");
        // On average a column's three samples span more than half the swing.
        let mean_spread = spreads.iter().sum::<f64>() / spreads.len() as f64;
        assert!(mean_spread > 5.0, "{mean_spread}");
    }

    #[test]
    fn columns_partition_the_range_in_order() {
        let points = dense_series();
        let (lo, hi) = (10.3, 20.9);
        let width = 0.2;
        let columns = envelope(decimate(&points, (lo, hi), width));
        let first = columns.first().expect("columns");
        let last = columns.last().expect("columns");
        assert!(first.x_lo <= lo && lo < first.x_hi);
        assert!(last.x_lo < hi && hi <= last.x_hi);
        for pair in columns.windows(2) {
            assert_eq!(pair[0].x_hi, pair[1].x_lo, "contiguous");
            assert!((pair[0].x_hi - pair[0].x_lo - width).abs() < 1e-12);
        }
        // Whole multiples of the width: a pan keeps the edges.
        assert!((first.x_lo / width - (first.x_lo / width).round()).abs() < 1e-9);
        let panned = envelope(decimate(&points, (lo + 0.013, hi + 0.013), width));
        assert_eq!(panned[0].x_lo, first.x_lo);
        // Only the samples in the columns are counted: those in [x_lo of the first, x_hi of
        // the last).
        let in_range = points
            .iter()
            .filter(|p| p[0] >= first.x_lo && p[0] < last.x_hi)
            .count();
        assert_eq!(columns.iter().map(|c| c.count).sum::<usize>(), in_range);
    }

    #[test]
    fn a_sparse_series_and_a_zoomed_in_view_pass_through_unchanged() {
        let sparse: Vec<[f64; 2]> = (0..300).map(|i| [i as f64, (i as f64).sin()]).collect();
        // 300 samples over 700 columns.
        assert_eq!(
            decimate(&sparse, (0.0, 300.0), 300.0 / 700.0),
            Decimated::Line(&sparse)
        );
        // The dense series zoomed to two hours: 56 samples over 700 px, the real curve.
        let points = dense_series();
        assert_eq!(
            decimate(&points, (30.0, 32.0), 2.0 / 700.0),
            Decimated::Line(&points)
        );
        // A degenerate range or width: nothing to decimate.
        assert_eq!(decimate(&points, (5.0, 5.0), 0.1), Decimated::Line(&points));
        assert_eq!(
            decimate(&points, (0.0, 72.0), 0.0),
            Decimated::Line(&points)
        );
        assert_eq!(
            decimate(&points, (0.0, f64::NAN), 0.1),
            Decimated::Line(&points)
        );
        assert_eq!(
            decimate(&points, (0.0, 72.0), 1e-9),
            Decimated::Line(&points)
        );
    }

    #[test]
    fn non_finite_samples_are_skipped_and_gaps_split_the_band() {
        let mut points = dense_series();
        for p in points.iter_mut().skip(100).step_by(7) {
            p[1] = f64::NAN;
        }
        points[3][1] = f64::INFINITY;
        points[4][0] = f64::NEG_INFINITY;
        // A gap: no sample between 40 h and 50 h.
        for p in points.iter_mut().filter(|p| p[0] > 40.0 && p[0] < 50.0) {
            p[1] = f64::NAN;
        }
        let columns = envelope(decimate(&points, (0.0, 72.0), 0.2));
        for c in columns.iter().filter(|c| !c.is_empty()) {
            assert!(
                c.min.is_finite() && c.max.is_finite() && c.mean.is_finite(),
                "{c:?}"
            );
        }
        let finite = points
            .iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .count();
        assert_eq!(columns.iter().map(|c| c.count).sum::<usize>(), finite);
        let runs: Vec<&[Column]> = runs(&columns).collect();
        assert_eq!(runs.len(), 2, "the gap splits the band");
        assert!(runs[0].last().is_some_and(|c| c.x_hi <= 40.2));
        assert!(runs[1].first().is_some_and(|c| c.x_lo >= 49.8));
        let (xs, lo, hi) = band(runs[0], 0.0);
        assert_eq!(xs.len(), 2 * runs[0].len());
        assert!(lo.iter().zip(&hi).all(|(a, b)| a <= b));
        assert_eq!(mean_line(runs[1]).len(), runs[1].len());
    }

    #[test]
    fn the_trend_over_a_whole_cycle_is_the_slow_part() {
        // A swing of +-5 with a period of 1.0 around 0.5 t, sampled 40 times a cycle, in
        // columns of 0.07 (a cycle is 14.3 columns, not a whole number): the trend over a
        // window of one cycle is 0.5 t to within the sampling, while a column's own mean swings
        // by nearly +-5.
        let points: Vec<[f64; 2]> = (0..4000)
            .map(|i| {
                let t = i as f64 / 40.0;
                [t, 0.5 * t + 5.0 * (t * std::f64::consts::TAU).sin()]
            })
            .collect();
        let width = 0.07;
        let columns = envelope(decimate(&points, (0.0, 100.0), width));
        let run: Vec<&[Column]> = runs(&columns).collect();
        assert_eq!(run.len(), 1);
        let line = trend(run[0], 1.0 / width);
        assert_eq!(line.len(), run[0].len());
        // Away from the ends, where the window is cut short.
        for [x, y] in line.iter().filter(|p| p[0] > 1.0 && p[0] < 99.0) {
            assert!((y - 0.5 * x).abs() < 0.3, "trend {y} at {x}");
        }
        let own = mean_line(run[0]);
        assert!(own.iter().any(|[x, y]| (y - 0.5 * x).abs() > 4.0));
        // A window of zero: each column's own mean.
        for (a, b) in trend(run[0], 0.0).iter().zip(&own) {
            assert_eq!(a[0], b[0]);
            assert!((a[1] - b[1]).abs() < 1e-9, "{a:?} {b:?}");
        }
    }

    #[test]
    fn a_band_over_a_cycle_holds_the_whole_swing() {
        let points = dense_series();
        let width = 72.0 / 700.0;
        let columns = envelope(decimate(&points, (0.0, 72.0), width));
        let run: Vec<&[Column]> = runs(&columns).collect();
        let run = run[0];
        // A window of one column: each column's own extremes, at both of its edges.
        let (xs, lo, hi) = band(run, 1.0);
        for (k, c) in run.iter().enumerate() {
            assert_eq!((xs[2 * k], xs[2 * k + 1]), (c.x_lo, c.x_hi));
            assert_eq!((lo[2 * k], hi[2 * k]), (c.min, c.max));
        }
        // A window of five columns: the extremes of the two columns either side too, exactly
        // (the monotonic queue against the plain definition).
        let (_, lo, hi) = band(run, 5.0);
        for k in 0..run.len() {
            let near = &run[k.saturating_sub(2)..(k + 3).min(run.len())];
            let min = near.iter().map(|c| c.min).fold(f64::INFINITY, f64::min);
            let max = near.iter().map(|c| c.max).fold(f64::NEG_INFINITY, f64::max);
            assert_eq!((lo[2 * k], hi[2 * k]), (min, max), "column {k}");
        }
        // Now every column's band holds nearly the whole swing of +-5.
        assert!(
            (0..run.len()).all(|k| hi[2 * k] - lo[2 * k] > 9.0),
            "a ragged band"
        );
    }

    /// O(n): the work of a decimation is one step per sample and per column (plus the rare
    /// step across an edge a rounding needs), and a band's sliding extremes at most three steps
    /// per column (each pushed and popped once) whatever the window: counted, not timed, so
    /// that a loaded machine cannot fail it.
    #[test]
    fn the_cost_is_linear_in_the_samples_and_the_columns() {
        for n in [20_000usize, 200_000] {
            let points: Vec<[f64; 2]> = (0..n)
                .map(|i| [72.0 * i as f64 / n as f64, (i as f64 * 0.37).sin()])
                .collect();
            let columns = 1000;
            let mut work = 0;
            let d = decimate_counting(&points, (0.0, 72.0), 72.0 / columns as f64, &mut work);
            let Decimated::Envelope(cols) = d else {
                panic!("an envelope of {n} samples");
            };
            assert!(cols.len() <= columns + 1, "{}", cols.len());
            assert!(
                work <= n + n / 100 + cols.len(),
                "{work} steps for {n} samples"
            );
            for window in [1.0, 7.0, 300.0] {
                let mut work = 0;
                let (xs, _, _) = band_counting(&cols, window, &mut work);
                assert_eq!(xs.len(), 2 * cols.len());
                assert!(work <= 2 * 3 * cols.len(), "{work} steps, window {window}");
            }
        }
    }
}
