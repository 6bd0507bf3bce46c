//! The trade-offs: the schemes no other beats on both the error and the gimbal travel (a cable
//! wrap's limit), and on both the error and the period (a longer period turns the gimbals less
//! often, so a longer one is the better there).

use super::objective::Evaluated;

/// Most schemes on each front.
pub const MAX_FRONT: usize = 24;

/// Which front a scheme is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fronts {
    /// No scheme has a smaller error and no more travel of either gimbal.
    pub travel: bool,
    /// No scheme has a smaller error and no shorter period.
    pub period: bool,
}

/// The schemes of `pool` on either front, smallest error first, each with its fronts; at most
/// [`MAX_FRONT`] a front (evenly thinned, its two ends kept).
pub fn pareto(pool: &[Evaluated]) -> Vec<(Evaluated, Fronts)> {
    let mut order: Vec<&Evaluated> = pool.iter().collect();
    order.sort_by(|a, b| {
        a.max_position_error_m_rms
            .total_cmp(&b.max_position_error_m_rms)
    });
    // Sorted by error, a scheme is on a front when no scheme before it is as good on the other
    // measures (ties in error go to the first).
    let mut travel_front: Vec<&Evaluated> = Vec::new();
    let mut period_front: Vec<&Evaluated> = Vec::new();
    for e in &order {
        let t = e.travel_deg();
        if !travel_front.iter().any(|f| {
            let ft = f.travel_deg();
            ft.outer <= t.outer && ft.inner <= t.inner
        }) {
            travel_front.push(e);
        }
        if !period_front.iter().any(|f| f.period_s() >= e.period_s()) {
            period_front.push(e);
        }
    }
    let travel_front = thin(travel_front);
    let period_front = thin(period_front);
    let mut out: Vec<(Evaluated, Fronts)> = Vec::new();
    for e in &order {
        let fronts = Fronts {
            travel: travel_front.iter().any(|f| std::ptr::eq(*f, *e)),
            period: period_front.iter().any(|f| std::ptr::eq(*f, *e)),
        };
        if fronts.travel || fronts.period {
            out.push(((*e).clone(), fronts));
        }
    }
    out
}

/// At most [`MAX_FRONT`] of `front`, evenly spaced, first and last kept.
fn thin(front: Vec<&Evaluated>) -> Vec<&Evaluated> {
    if front.len() <= MAX_FRONT {
        return front;
    }
    let last = front.len() - 1;
    (0..MAX_FRONT)
        .map(|k| front[k * last / (MAX_FRONT - 1)])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::optimise::space::{Shape, Travel};

    fn point(error: f64, outer: f64, inner: f64, period_s: f64) -> Evaluated {
        Evaluated {
            steps: Vec::new(),
            shape: Shape {
                period_s,
                travel_deg: Travel { outer, inner },
                max_rate_deg_s: 1.0,
                turns: 1,
            },
            max_position_error_m_rms: error,
            max_at_s: 0.0,
            final_position_error_m_rms: error,
        }
    }

    #[test]
    fn dominated_schemes_are_left_out() {
        let pool = vec![
            point(3.0, 180.0, 0.0, 100.0),
            point(1.0, 360.0, 360.0, 50.0),
            point(2.0, 360.0, 180.0, 40.0),
            point(4.0, 360.0, 360.0, 30.0),
            point(5.0, 0.0, 0.0, 200.0),
        ];
        let front = pareto(&pool);
        let errors: Vec<(f64, bool, bool)> = front
            .iter()
            .map(|(e, f)| (e.max_position_error_m_rms, f.travel, f.period))
            .collect();
        assert_eq!(
            errors,
            vec![
                (1.0, true, true),
                (2.0, true, false),
                (3.0, true, true),
                (5.0, true, true)
            ]
        );
    }
}
