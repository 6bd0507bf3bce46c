//! Structured symmetric sequences the search starts from: the rotate-stop sequences of the
//! literature as bases, and the constructions that double a sequence so that its second half
//! cancels what the first leaves (the 8-, 16-, 32- and 64-position dual-axis schemes are built so).
//!
//! - mirrored: the sequence, then the same with every turn the other way (the project's
//!   `dual-axis-16` is the mirrored `dual-axis-8`);
//! - reversed: the sequence, then the same turns in reverse order;
//! - odd-symmetric: the sequence, then retraced (reverse order, every turn the other way), so
//!   the gimbal angles are symmetric about the period's middle;
//! - pair-swapped: the second half's neighbouring turns traded, as PSINS's "improved-16"
//!   reorders rows 9-16 of its 16-position table (`demos/test_RSINS_2_axis.m`,
//!   `paras(9:16,:) = paras([10,9,12,11,14,13,16,15],:)`).

use super::space::{Move, MAX_MOVES};
use crate::engine::scheme::GimbalAxis;

fn outer(quarters: i8) -> Move {
    Move::new(GimbalAxis::Outer, quarters)
}

fn inner(quarters: i8) -> Move {
    Move::new(GimbalAxis::Inner, quarters)
}

/// The bases, each a closed sequence: single-axis rotate-stop (two and four positions, PSINS's
/// one-axis demo), the project's dual-axis eight, PSINS's two-axis demo's first eight rows
/// (as gimbal turns: a turn about body z with the inner gimbal at 180 deg is the outer gimbal
/// the other way), a dual-axis four and a quarter-turn dual-axis eight.
pub fn bases() -> Vec<Vec<Move>> {
    vec![
        vec![outer(2), outer(-2)],
        vec![outer(2), outer(1), outer(-2), outer(-1)],
        vec![outer(2), outer(-2), outer(-2), outer(2)],
        vec![inner(2), outer(2), inner(-2), outer(-2)],
        vec![
            outer(2),
            inner(2),
            outer(-2),
            inner(-2),
            inner(-2),
            outer(-2),
            inner(2),
            outer(2),
        ],
        vec![
            outer(2),
            inner(-2),
            outer(-2),
            inner(-2),
            inner(-2),
            outer(-2),
            inner(-2),
            outer(2),
        ],
        vec![
            outer(1),
            inner(2),
            outer(1),
            inner(-2),
            outer(-1),
            inner(2),
            outer(-1),
            inner(-2),
        ],
    ]
}

/// The sequence, then the same with every turn the other way.
pub fn mirrored(s: &[Move]) -> Vec<Move> {
    s.iter()
        .copied()
        .chain(s.iter().map(|m| m.negated()))
        .collect()
}

/// The sequence, then its turns in reverse order.
pub fn reversed(s: &[Move]) -> Vec<Move> {
    s.iter().copied().chain(s.iter().rev().copied()).collect()
}

/// The sequence, then retraced: reverse order, every turn the other way.
pub fn odd_symmetric(s: &[Move]) -> Vec<Move> {
    s.iter()
        .copied()
        .chain(s.iter().rev().map(|m| m.negated()))
        .collect()
}

/// The second half's neighbouring turns traded (PSINS's improved-16 reordering).
pub fn pair_swapped(s: &[Move]) -> Vec<Move> {
    let mut v = s.to_vec();
    let half = v.len() / 2;
    for pair in v[half..].chunks_exact_mut(2) {
        pair.swap(0, 1);
    }
    v
}

/// Every doubling of `s` that fits [`MAX_MOVES`]: mirrored, reversed and odd-symmetric, each
/// also pair-swapped.
pub fn doublings(s: &[Move]) -> Vec<Vec<Move>> {
    if 2 * s.len() > MAX_MOVES {
        return Vec::new();
    }
    let mut v = Vec::new();
    for d in [mirrored(s), reversed(s), odd_symmetric(s)] {
        v.push(pair_swapped(&d));
        v.push(d);
    }
    v.dedup();
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::optimise::space::Candidate;

    #[test]
    fn the_mirrored_project_eight_is_dual_axis_16_and_every_doubling_closes() {
        let eight = &bases()[4];
        let sixteen = mirrored(eight);
        let engine = crate::engine::scheme::Scheme::dual_axis_16(1.0, 1.0).unwrap();
        let rotations: Vec<(GimbalAxis, f64)> = engine
            .steps()
            .iter()
            .filter_map(|s| match *s {
                crate::engine::scheme::Step::Rotate {
                    axis, angle_rad, ..
                } => Some((axis, angle_rad.to_degrees().round())),
                _ => None,
            })
            .collect();
        let ours: Vec<(GimbalAxis, f64)> = sixteen
            .iter()
            .map(|m| (m.axis, 90.0 * f64::from(m.quarters)))
            .collect();
        assert_eq!(ours, rotations);
        for base in bases() {
            for d in doublings(&base) {
                let c = Candidate {
                    moves: d.clone(),
                    rate_deg_s: 1.0,
                    dwell_s: 0.0,
                };
                assert!(c.closes(), "{d:?}");
                assert_eq!(d.len(), 2 * base.len());
            }
        }
    }
}
