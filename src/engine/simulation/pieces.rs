//! How a run is cut into quadrature pieces: the piece rules (gimbal travel, length, the
//! vehicle's sway), their one home [`PieceLayout`], and when a run may jump whole cycles.

use super::*;
use crate::engine::scheme::Stretch;

/// Longest gimbal travel in one quadrature piece, rad.
pub(super) const MAX_PIECE_ANGLE_RAD: f64 = PI / 6.0;
/// Longest quadrature piece, s.
pub(super) const MAX_PIECE_S: f64 = 120.0;
/// Times closer than this fraction of a period (or of the run, if shorter) are the same time:
/// the walk adds piece lengths, so its clock is off the exact step times by rounding only
/// (about 1e-16 relative per piece), far below this.
pub(super) const TIME_TOLERANCE: f64 = 1e-9;

/// Most quadrature pieces one period of a scheme may hold; the scenario files refuse more (a
/// piece costs about 130 bytes while its cycle is kept and a microsecond each time it is walked:
/// 10,000 steps of 600 deg each are 200,000 pieces).
pub const MAX_PIECES_PER_PERIOD: f64 = 200_000.0;
/// Most pieces a cycle may hold for the run to jump whole cycles (about 260 MB at most); a
/// longer cycle is walked period by period, as a scheme that never returns is, in the memory
/// of one period.
pub(super) const MAX_CYCLE_PIECES: f64 = 2_000_000.0;

/// How many quadrature pieces a step of `angle_rad` (0 for a dwell) lasting `duration_s` is
/// cut into: at most 30 deg of travel and 120 s each, at least one.
pub fn step_pieces(angle_rad: f64, duration_s: f64) -> f64 {
    (angle_rad.abs() / MAX_PIECE_ANGLE_RAD)
        .ceil()
        .max((duration_s / MAX_PIECE_S).ceil())
        .max(1.0)
}

/// How many quadrature pieces `step` is cut into on `vehicle`: [`step_pieces`], and pieces no
/// longer than the vehicle's motion allows ([`VehicleMotion::max_piece_s`]), for each of the
/// step's stretches of constant acceleration ([`Step::stretches`]: one unless the turn ramps).
pub fn step_pieces_on(step: &Step, vehicle: &VehicleMotion) -> f64 {
    step.stretches()
        .iter()
        .map(|stretch| stretch_pieces_on(stretch, vehicle))
        .sum()
}

/// How many quadrature pieces one stretch of a step is cut into on `vehicle`.
fn stretch_pieces_on(stretch: &Stretch, vehicle: &VehicleMotion) -> f64 {
    let pieces = step_pieces(stretch.travel_rad, stretch.duration_s);
    match vehicle.max_piece_s() {
        Some(max_s) => pieces.max((stretch.duration_s / max_s).ceil()),
        None => pieces,
    }
}

/// How many quadrature pieces one period of `scheme` is cut into on `vehicle`.
pub fn pieces_per_period(scheme: &Scheme, vehicle: &VehicleMotion) -> f64 {
    scheme
        .steps()
        .iter()
        .map(|step| step_pieces_on(step, vehicle))
        .sum()
}

/// After how many periods the run jumps whole cycles from its start: the scheme's return to
/// its start ([`cycle_periods`]), if its cycle is small enough to keep ([`MAX_CYCLE_PIECES`])
/// and the vehicle does not move; on a vehicle that sways but never changes course, the
/// motion's repeat ([`motion_repeats_after`]). (A course change breaks the repeat from the
/// start: the walk then learns the cycle between the changes, [`PieceLayout::walked`].)
pub(super) fn jumps_after(scheme: &Scheme, vehicle: &VehicleMotion) -> Option<usize> {
    if vehicle.is_moving() {
        return if vehicle.turns.is_empty() {
            motion_repeats_after(scheme, vehicle)
        } else {
            None
        };
    }
    cycle_periods(scheme)
        .filter(|&m| m as f64 * pieces_per_period(scheme, vehicle) <= MAX_CYCLE_PIECES)
}

/// Most pieces the cycle of a moving vehicle's repeating motion may hold. A slice of the walk
/// never ends inside a cycle, and a cycle is learnt in one (about 3 us a piece natively with the
/// asymmetry, twice that on the web): 50,000 keep that under about a third of a second, and the
/// learnt responses, 80 bytes a piece, under 4 MB.
pub(super) const MAX_MOTION_CYCLE_PIECES: f64 = 50_000.0;

/// How close to a whole number of sway periods a cycle must be for the motion to repeat with
/// it, relative: the phases then agree to 1e-13 of a cycle's sway turns, a rounding of the
/// ratio of the periods (which decimal inputs such as 7.3 s give to 1e-16), so that a jump of
/// a thousand cycles is off by less than 1e-9 rad of sway phase.
pub(super) const WHOLE_SWAYS_TOLERANCE: f64 = 1e-13;

/// After how many periods a moving vehicle's forcing repeats between its course changes: the
/// scheme's return to its start ([`cycle_periods`]) times the fewest such returns that hold a
/// whole number of each sway's periods, if that cycle has at most [`MAX_MOTION_CYCLE_PIECES`].
/// `None` on a vehicle at rest (its forcing repeats with the scheme: [`jumps_after`]) and where
/// the periods share no such cycle (a 7.3 s roll under an 800 s scheme repeats after 73
/// periods; a 10.1234567 s one, within the pieces allowed, never).
pub(super) fn motion_repeats_after(scheme: &Scheme, vehicle: &VehicleMotion) -> Option<usize> {
    if !vehicle.is_moving() {
        return None;
    }
    let returns = cycle_periods(scheme)?;
    let returns_s = returns as f64 * scheme.period_s();
    let pieces = returns as f64 * pieces_per_period(scheme, vehicle);
    let sway_periods_s: Vec<f64> = [vehicle.roll, vehicle.pitch, vehicle.yaw]
        .iter()
        .filter(|sway| !sway.is_still())
        .map(|sway| sway.period_s)
        .collect();
    let holds_whole_sways = |n: usize| {
        sway_periods_s.iter().all(|period_s| {
            let sways = n as f64 * returns_s / period_s;
            (sways - sways.round()).abs() <= WHOLE_SWAYS_TOLERANCE * sways
        })
    };
    (1..)
        .take_while(|&n| n as f64 * pieces <= MAX_MOTION_CYCLE_PIECES)
        .find(|&n| holds_whole_sways(n))
        .map(|n| n * returns)
}

/// How many quadrature pieces a run walks one by one when it cannot jump whole cycles (a
/// scheme that never returns to its start, with the asymmetry or on a moving vehicle: the
/// general path), `None` when it jumps (whole cycles, the repeats of a moving vehicle's motion
/// between its course changes, or the closed form of a scheme that never returns). The cost of
/// a run is about a microsecond a piece: callers warn when this is large.
pub fn general_path_pieces(input: &SimulationInput) -> Option<f64> {
    let (scheme, vehicle) = (&input.scheme, &input.vehicle);
    if jumps_after(scheme, vehicle).is_some()
        || motion_repeats_after(scheme, vehicle).is_some()
        || closed_form_applies(input)
    {
        return None;
    }
    let periods = (input.duration_s / input.scheme.period_s()).ceil();
    Some(pieces_per_period(&input.scheme, &input.vehicle) * periods)
}

/// How close two times of a run of `duration_s` under a scheme of period `period_s` may be and
/// still be the same time, s (a billionth of the period, or of the run if shorter).
pub fn time_tolerance_s(period_s: f64, duration_s: f64) -> f64 {
    TIME_TOLERANCE * period_s.min(duration_s.max(f64::MIN_POSITIVE))
}

/// One quadrature piece of a cycle as the run cuts it: part of one step of one period. The
/// engine's other walks over a run (`engine::covariance`) take the same pieces from
/// [`PieceLayout`], so the rules have one home.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PieceSpan {
    /// Period within the cycle.
    pub period_in_cycle: usize,
    /// Index of the scheme step the piece lies in.
    pub step_index: usize,
    /// Offset of the piece's start from its step's start, s.
    pub offset_in_step_s: f64,
    /// Start relative to the cycle's start, s.
    pub start_in_cycle_s: f64,
    /// Length, s.
    pub length_s: f64,
}

/// How a run is cut into quadrature pieces: the pieces of one cycle (sentences 1 and 2 of the
/// module doc). A piece never straddles a step boundary or a ramped turn's corner (the ends of
/// its [`Step::stretches`], where the acceleration jumps) and is at most 30 deg of gimbal
/// travel, 120 s and the vehicle's [`VehicleMotion::max_piece_s`]; a course change's start or
/// end inside a piece is a kink the walker splits the piece at
/// ([`VehicleMotion::rate_jumps_inside`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PieceLayout {
    /// Periods in the cycle: the periods after which the IMU is back at its start when the
    /// forcing repeats, else 1.
    pub periods: usize,
    /// The cycle's length, s.
    pub length_s: f64,
    /// Whether the forcing repeats with the cycle (the scheme returns to its start, the
    /// vehicle does not move or only sways with periods the cycle holds whole, and the cycle
    /// is small enough to keep), so a run may jump whole cycles.
    pub repeats: bool,
    /// The pieces in order.
    pub pieces: Vec<PieceSpan>,
}

impl PieceLayout {
    /// The layout of a run of `scheme` on `vehicle` under `options` (its periodicity and its
    /// refinement).
    pub fn new(scheme: &Scheme, vehicle: &VehicleMotion, options: &PropagationOptions) -> Self {
        let returns_after = if options.use_periodicity {
            jumps_after(scheme, vehicle)
        } else {
            None
        };
        Self::of_periods(scheme, vehicle, options, returns_after)
    }

    /// The layout the walk takes ([`super::Cycle`]): [`Self::new`]'s, but on a vehicle that
    /// changes course and whose motion repeats between the changes ([`motion_repeats_after`]),
    /// a cycle of that many periods, whose map the walk learns and jumps with between them;
    /// and whether it is such a cycle.
    pub(super) fn walked(
        scheme: &Scheme,
        vehicle: &VehicleMotion,
        options: &PropagationOptions,
    ) -> (Self, bool) {
        let learns = options.use_periodicity && !vehicle.turns.is_empty();
        let motion = learns
            .then(|| motion_repeats_after(scheme, vehicle))
            .flatten();
        match motion {
            Some(periods) => {
                // Not a repeat from the start: the course changes break it.
                let mut layout = Self::of_periods(scheme, vehicle, options, Some(periods));
                layout.repeats = false;
                (layout, true)
            }
            None => (Self::new(scheme, vehicle, options), false),
        }
    }

    /// The layout of cycles of `returns_after` periods (of one, and no repeat, for `None`).
    fn of_periods(
        scheme: &Scheme,
        vehicle: &VehicleMotion,
        options: &PropagationOptions,
        returns_after: Option<usize>,
    ) -> Self {
        let periods = returns_after.unwrap_or(1);
        let refinement = options.refinement.max(1) as f64;
        let mut pieces = Vec::new();
        for period_in_cycle in 0..periods {
            for (step_index, step) in scheme.steps().iter().enumerate() {
                let step_start_s =
                    period_in_cycle as f64 * scheme.period_s() + scheme.step_starts_s()[step_index];
                for stretch in step.stretches() {
                    let count = stretch_pieces_on(&stretch, vehicle) * refinement;
                    let length_s = stretch.duration_s / count;
                    for i in 0..count as usize {
                        // `start_s` is 0 for the only stretch of a step that does not ramp.
                        let offset_in_step_s = stretch.start_s + i as f64 * length_s;
                        pieces.push(PieceSpan {
                            period_in_cycle,
                            step_index,
                            offset_in_step_s,
                            start_in_cycle_s: step_start_s + offset_in_step_s,
                            length_s,
                        });
                    }
                }
            }
        }
        Self {
            periods,
            length_s: scheme.period_s() * periods as f64,
            repeats: returns_after.is_some(),
            pieces,
        }
    }
}

/// One quadrature piece of a cycle: part of one step of one period.
#[derive(Clone, Copy, Debug)]
pub(super) struct Piece {
    /// Period within the cycle.
    pub(super) period_in_cycle: usize,
    pub(super) step_index: usize,
    /// Offset of the piece's start from its step's start, s.
    pub(super) offset_in_step_s: f64,
    /// Start relative to the cycle's start, s.
    pub(super) start_in_cycle_s: f64,
    /// Length, s.
    pub(super) length_s: f64,
    /// Index of the piece's [`IntervalMap`] in [`Cycle::maps`] (pieces of one length share it).
    pub(super) map_index: usize,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::vehicle::Sway;

    fn rolling(period_s: f64) -> VehicleMotion {
        VehicleMotion {
            roll: Sway {
                amplitude_rad: 0.1,
                period_s,
            },
            ..VehicleMotion::default()
        }
    }

    #[test]
    fn a_moving_vehicles_motion_repeats_after_the_fewest_returns_holding_whole_sways() {
        // Dual-axis-16 at 9 deg/s with 30 s dwells: 800 s, back at its start every period.
        let scheme = Scheme::dual_axis_16(9f64.to_radians(), 30.0).expect("a valid scheme");
        assert_eq!(scheme.period_s(), 800.0);
        assert_eq!(motion_repeats_after(&scheme, &rolling(10.0)), Some(1));
        // 800 / 7.3 = 8000 / 73: 73 periods hold 8000 rolls.
        assert_eq!(motion_repeats_after(&scheme, &rolling(7.3)), Some(73));
        let mut three = rolling(10.0);
        three.pitch.amplitude_rad = 0.05;
        three.pitch.period_s = 7.0;
        three.yaw.amplitude_rad = 0.02;
        three.yaw.period_s = 3.0;
        assert_eq!(motion_repeats_after(&scheme, &three), Some(21));
        // No whole number within the pieces a cycle may hold, or no motion to repeat.
        assert_eq!(motion_repeats_after(&scheme, &rolling(10.123_456_7)), None);
        assert_eq!(
            motion_repeats_after(&scheme, &VehicleMotion::at_rest(0.3)),
            None
        );
        // A course change alone repeats with the scheme between the turns.
        let mut turning = VehicleMotion::at_rest(0.0);
        turning.turns.push(crate::engine::vehicle::CourseChange {
            start_s: 100.0,
            angle_rad: 1.0,
            speed_rad_s: 0.05,
        });
        assert_eq!(motion_repeats_after(&scheme, &turning), Some(1));
    }
}
