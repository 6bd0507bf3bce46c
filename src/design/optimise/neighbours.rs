//! The local search's moves on a candidate's turns: swap two turns, turn one (or two, to stay
//! closed) the other way, reverse a block, retrace a block backwards, trade the axes of two turns,
//! add or drop a dwell, insert or remove a turn and its return, shift the start. Each keeps the
//! rate and the dwell time; the caller keeps only candidates that close and keep the constraints.

use super::rng::Rng;
use super::space::{Candidate, Move, MAX_MOVES};
use crate::engine::scheme::GimbalAxis;

/// Number of kinds of move [`neighbour`] draws from.
const KINDS: usize = 9;

/// A random neighbour of `c`, or `None` when the move drawn does not apply to it (or leaves the
/// gimbals off their start at the period's end).
pub fn neighbour(c: &Candidate, rng: &mut Rng) -> Option<Candidate> {
    let mut moves = c.moves.clone();
    let n = moves.len();
    if n == 0 {
        return None;
    }
    match rng.below(KINDS) {
        0 => swap(&mut moves, rng),
        1 => flip(&mut moves, rng)?,
        2 => {
            let (i, j) = block(n, rng);
            moves[i..=j].reverse();
        }
        3 => {
            // The block retraced: the same path backwards.
            let (i, j) = block(n, rng);
            moves[i..=j].reverse();
            for m in &mut moves[i..=j] {
                *m = m.negated();
            }
        }
        4 => trade_axes(&mut moves, rng)?,
        5 => {
            let i = rng.below(n);
            moves[i].dwell_after = !moves[i].dwell_after;
        }
        6 => insert_pair(&mut moves, rng)?,
        7 => remove_pair(&mut moves, rng)?,
        _ => {
            let k = 1 + rng.below(n.saturating_sub(1).max(1));
            moves.rotate_left(k % n);
        }
    }
    let next = Candidate { moves, ..c.clone() };
    (next.closes() && next.moves != c.moves).then_some(next)
}

/// Two turns trade places (neighbours half of the time).
fn swap(moves: &mut [Move], rng: &mut Rng) {
    let n = moves.len();
    let i = rng.below(n);
    let j = if rng.coin() {
        (i + 1) % n
    } else {
        rng.below(n)
    };
    moves.swap(i, j);
}

/// A half turn the other way (still closed: 360 deg apart), or two quarter turns of one gimbal.
fn flip(moves: &mut [Move], rng: &mut Rng) -> Option<()> {
    let i = rng.below(moves.len());
    moves[i] = moves[i].negated();
    if moves[i].quarters.abs() == 2 {
        return Some(());
    }
    let axis = moves[i].axis;
    let others: Vec<usize> = (0..moves.len())
        .filter(|&j| j != i && moves[j].axis == axis && moves[j].quarters.abs() == 1)
        .collect();
    let j = *others.get(rng.below(others.len()))?;
    moves[j] = moves[j].negated();
    Some(())
}

/// A block `i ..= j` of at least two turns.
fn block(n: usize, rng: &mut Rng) -> (usize, usize) {
    if n < 2 {
        return (0, 0);
    }
    let i = rng.below(n - 1);
    let j = i + 1 + rng.below(n - 1 - i);
    (i, j)
}

/// Two turns of the two gimbals each move to the other gimbal.
fn trade_axes(moves: &mut [Move], rng: &mut Rng) -> Option<()> {
    let i = rng.below(moves.len());
    let others: Vec<usize> = (0..moves.len())
        .filter(|&j| moves[j].axis != moves[i].axis)
        .collect();
    let j = *others.get(rng.below(others.len()))?;
    let (ai, aj) = (moves[i].axis, moves[j].axis);
    moves[i].axis = aj;
    moves[j].axis = ai;
    Some(())
}

/// A turn and, later, its return.
fn insert_pair(moves: &mut Vec<Move>, rng: &mut Rng) -> Option<()> {
    if moves.len() + 2 > MAX_MOVES {
        return None;
    }
    let axis = if rng.coin() {
        GimbalAxis::Outer
    } else {
        GimbalAxis::Inner
    };
    let q = if rng.coin() { 1 } else { 2 } * if rng.coin() { 1 } else { -1 };
    let m = Move::new(axis, q);
    let i = rng.below(moves.len() + 1);
    moves.insert(i, m);
    let j = i + 1 + rng.below(moves.len() - i);
    moves.insert(j, m.negated());
    Some(())
}

/// A turn and a later one that undoes it both go.
fn remove_pair(moves: &mut Vec<Move>, rng: &mut Rng) -> Option<()> {
    if moves.len() < 4 {
        return None;
    }
    let i = rng.below(moves.len());
    let m = moves[i];
    let others: Vec<usize> = (0..moves.len())
        .filter(|&j| j != i && moves[j].axis == m.axis && moves[j].quarters == -m.quarters)
        .collect();
    let j = *others.get(rng.below(others.len()))?;
    moves.remove(i.max(j));
    moves.remove(i.min(j));
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_neighbour_closes_and_differs() {
        let c = Candidate {
            moves: vec![
                Move::new(GimbalAxis::Outer, 2),
                Move::new(GimbalAxis::Inner, 1),
                Move::new(GimbalAxis::Outer, -2),
                Move::new(GimbalAxis::Inner, -1),
            ],
            rate_deg_s: 10.0,
            dwell_s: 30.0,
        };
        let mut rng = Rng::new(1);
        let mut found = 0;
        for _ in 0..2000 {
            if let Some(n) = neighbour(&c, &mut rng) {
                assert!(n.closes());
                assert_ne!(n.moves, c.moves);
                assert!(n.moves.len() <= MAX_MOVES);
                found += 1;
            }
        }
        assert!(found > 1000, "{found}");
    }
}
