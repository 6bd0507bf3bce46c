//! The stretch of a run the walk repeats ([`Cycle`]): its pieces, its interval maps and, when
//! the IMU comes back to its start, the cycle's affine map.

use super::*;

/// The map `x -> Phi x + offset` of one whole cycle, when the forcing repeats with it.
pub(super) struct RepeatingCycle {
    /// Forced response of each piece of the cycle, in order.
    pub(super) forced: Vec<StateVector>,
    /// `Phi`, the cycle's transition.
    pub(super) phi: StateMatrix,
    /// The cycle's forced response.
    pub(super) offset: StateVector,
    /// `int eps^n dt` over each period of the cycle, rad.
    pub(super) period_integrals: Vec<Vector3<f64>>,
}

/// The stretch of a run the walk repeats: `periods` scheme periods after which the IMU is back
/// at its start, or one period of a scheme that never returns.
pub(super) struct Cycle {
    /// Periods in the cycle.
    pub(super) periods: usize,
    /// Length, s.
    pub(super) length_s: f64,
    /// The pieces in order.
    pub(super) pieces: Vec<Piece>,
    /// Interval maps, shared by pieces of equal length.
    pub(super) maps: Vec<IntervalMap>,
    /// `Some` when the forcing repeats with the cycle (the scheme returns to its start).
    pub(super) repeat: Option<RepeatingCycle>,
    /// Whether a moving vehicle's motion repeats with the cycle between its course changes
    /// ([`motion_repeats_after`]): the walk then learns the cycle's map ([`LearntCycle`]).
    pub(super) motion_repeats: bool,
}

/// The map of a cycle on a moving vehicle whose motion repeats with it, learnt on the walk from
/// a whole cycle free of course changes, with the heading the course changes had turned by
/// then: every later such cycle with the same heading turned has the same forcing.
pub(super) struct LearntCycle {
    /// The course changes' turn before the cycle, rad (a sum of whole turns: exactly the same
    /// number in every cycle between the same two course changes).
    pub(super) turned_rad: f64,
    /// The cycle's map.
    pub(super) map: RepeatingCycle,
}

impl LearntCycle {
    /// The map of `learnt` if it was learnt for the heading turned `key`.
    pub(super) fn map_for(
        learnt: &Option<LearntCycle>,
        key: Option<f64>,
    ) -> Option<&RepeatingCycle> {
        let learnt = learnt.as_ref()?;
        (Some(learnt.turned_rad) == key).then_some(&learnt.map)
    }
}

impl Cycle {
    pub(super) fn new(quadrature: &Quadrature, options: &PropagationOptions) -> Self {
        let (layout, motion_repeats) =
            PieceLayout::walked(&quadrature.scheme, &quadrature.vehicle, options);
        let mut cycle = Self {
            periods: layout.periods,
            length_s: layout.length_s,
            pieces: Vec::with_capacity(layout.pieces.len()),
            maps: Vec::new(),
            repeat: None,
            motion_repeats,
        };
        for span in &layout.pieces {
            let map_index = cycle.map_index_for(&quadrature.a, span.length_s);
            cycle.pieces.push(Piece {
                period_in_cycle: span.period_in_cycle,
                step_index: span.step_index,
                offset_in_step_s: span.offset_in_step_s,
                start_in_cycle_s: span.start_in_cycle_s,
                length_s: span.length_s,
                map_index,
            });
        }
        if layout.repeats {
            cycle.repeat = Some(cycle.repeating(quadrature));
        }
        cycle
    }

    pub(super) fn map_index_for(&mut self, a: &StateMatrix, length_s: f64) -> usize {
        if let Some(i) = self.maps.iter().position(|m| m.h_s == length_s) {
            return i;
        }
        self.maps.push(IntervalMap::new(a, length_s));
        self.maps.len() - 1
    }

    /// Whether piece `j` is the last of its period.
    pub(super) fn ends_period(&self, j: usize) -> bool {
        self.pieces
            .get(j + 1)
            .is_none_or(|q| q.period_in_cycle != self.pieces[j].period_in_cycle)
    }

    pub(super) fn repeating(&self, quadrature: &Quadrature) -> RepeatingCycle {
        let forced: Vec<StateVector> = self
            .pieces
            .iter()
            .map(|p| quadrature.forced(&self.maps[p.map_index], p.period_in_cycle as f64, p))
            .collect();
        self.map_of(forced)
    }

    /// The forced response of piece `j` in period `period_k`: the scheme's repeat's, the
    /// learnt map's (`learnt`), or the quadrature's.
    pub(super) fn piece_forced(
        &self,
        quadrature: &Quadrature,
        j: usize,
        period_k: f64,
        learnt: Option<&RepeatingCycle>,
    ) -> StateVector {
        if let Some(known) = self.repeat.as_ref().or(learnt) {
            return known.forced[j];
        }
        let piece = &self.pieces[j];
        quadrature.forced(&self.maps[piece.map_index], period_k, piece)
    }

    /// The cycle's map from the forced responses of its pieces, in order.
    pub(super) fn map_of(&self, forced: Vec<StateVector>) -> RepeatingCycle {
        let mut phi = StateMatrix::identity();
        let mut offset = StateVector::zeros();
        let mut period_integrals = vec![Vector3::zeros(); self.periods];
        for (p, g) in self.pieces.iter().zip(&forced) {
            let transition = &self.maps[p.map_index].transition;
            phi = transition * phi;
            offset = transition * offset + g;
            period_integrals[p.period_in_cycle] += eps_integral_part(g);
        }
        RepeatingCycle {
            forced,
            phi,
            offset,
            period_integrals,
        }
    }
}
