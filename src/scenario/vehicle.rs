//! The `[vehicle]` table as the file writes it: the vehicle's angular motion at a fixed site
//! (its heading, three sways and its course changes), in the file's units (deg, s, h), and its
//! conversion to the engine's [`VehicleMotion`].

use crate::engine::units::S_PER_H;
use crate::engine::vehicle::{CourseChange, Sway, VehicleMotion};
use serde::{Deserialize, Serialize};

/// The `[vehicle]` table. The default is the paper's vehicle: at rest, level, heading North
/// (a file without the table, and the table left out of a written file).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleSpec {
    /// `psi0`: the initial yaw, counterclockwise about U from North, deg, within +-360.
    pub heading_deg: f64,
    /// Roll `gamma(t) = A sin(2 pi t / T)`: `A`, deg, 0 ..= 45.
    pub roll_amplitude_deg: f64,
    /// The roll's period `T`, s.
    pub roll_period_s: f64,
    /// Pitch `theta(t)`, the same form: its amplitude, deg, 0 ..= 45.
    pub pitch_amplitude_deg: f64,
    /// The pitch's period, s.
    pub pitch_period_s: f64,
    /// The yaw sway added to `psi(t)`, the same form: its amplitude, deg, 0 ..= 45.
    pub yaw_amplitude_deg: f64,
    /// The yaw sway's period, s.
    pub yaw_period_s: f64,
    /// The outer gimbal takes out the vehicle's change of yaw.
    pub isolate_heading: bool,
    /// Course changes, in any order; they may not overlap in time.
    pub turns: Vec<TurnSpec>,
}

impl Default for VehicleSpec {
    fn default() -> Self {
        Self {
            heading_deg: 0.0,
            roll_amplitude_deg: 0.0,
            roll_period_s: 10.0,
            pitch_amplitude_deg: 0.0,
            pitch_period_s: 10.0,
            yaw_amplitude_deg: 0.0,
            yaw_period_s: 10.0,
            isolate_heading: false,
            turns: Vec::new(),
        }
    }
}

impl VehicleSpec {
    /// Whether the table holds only defaults (it is then left out of a written file).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// The three sways as `(name, amplitude_deg, period_s)`, in file order; `name` is the
    /// keys' prefix (`roll` for `roll_amplitude_deg` and `roll_period_s`).
    pub fn sways(&self) -> [(&'static str, f64, f64); 3] {
        [
            ("roll", self.roll_amplitude_deg, self.roll_period_s),
            ("pitch", self.pitch_amplitude_deg, self.pitch_period_s),
            ("yaw", self.yaw_amplitude_deg, self.yaw_period_s),
        ]
    }
}

/// One course change, `{ start_h, angle_deg, rate_deg_s }`: every key is needed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TurnSpec {
    /// When the turn starts, h from the run's start, 0 or more.
    pub start_h: f64,
    /// Signed turn angle, deg: positive turns counterclockwise about U (as `psi`).
    pub angle_deg: f64,
    /// Turn rate, deg/s: its size is the speed (the sign is not read; the angle's is the
    /// direction).
    pub rate_deg_s: f64,
}

/// A file's course change as the engine's: hours to seconds, degrees to radians, the rate's
/// size as the speed (the angle's sign is the direction).
impl From<TurnSpec> for CourseChange {
    fn from(turn: TurnSpec) -> Self {
        CourseChange {
            start_s: turn.start_h * S_PER_H,
            angle_rad: turn.angle_deg.to_radians(),
            speed_rad_s: turn.rate_deg_s.abs().to_radians(),
        }
    }
}

/// The file's vehicle as the engine's, its course changes in time order (a file may list them
/// in any order).
impl From<&VehicleSpec> for VehicleMotion {
    fn from(v: &VehicleSpec) -> Self {
        let sway = |amplitude_deg: f64, period_s: f64| Sway {
            amplitude_rad: amplitude_deg.to_radians(),
            period_s,
        };
        let mut turns: Vec<CourseChange> =
            v.turns.iter().copied().map(CourseChange::from).collect();
        // Stable: turns that start together keep the file's order (the validator refuses them).
        turns.sort_by(|a, b| a.start_s.total_cmp(&b.start_s));
        VehicleMotion {
            heading_rad: v.heading_deg.to_radians(),
            roll: sway(v.roll_amplitude_deg, v.roll_period_s),
            pitch: sway(v.pitch_amplitude_deg, v.pitch_period_s),
            yaw: sway(v.yaw_amplitude_deg, v.yaw_period_s),
            turns,
            isolate_heading: v.isolate_heading,
        }
    }
}
