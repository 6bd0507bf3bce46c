//! Scenario files: one what-if in TOML, the same for the desktop app, the web app and the
//! command line (`docs/scenario-format.md` lists every table and key).
//!
//! Every key is optional. An unknown key, a wrong type, a value that is not finite or one out of
//! range is refused with the key's dotted path and its line in the file.

use crate::engine::attitude::ImuMounting;
use crate::engine::earth::EarthModel;
use crate::engine::mounting::{MountingAngle, MountingAngles};
use crate::engine::scheme::{GimbalAxis, Scheme, SchemeError, Step};
use crate::engine::sensor_errors::{AccelErrors, GyroErrors};
use crate::engine::simulation::{step_pieces, SimulationInput, MAX_PIECES_PER_PERIOD};
use crate::engine::units::{deg_h_to_rad_s, ppm_to_ratio, ug_to_mps2, S_PER_H};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Largest mounting angle accepted, arcsec.
pub const MAX_MOUNTING_ARCSEC: f64 = 3600.0;
/// Largest latitude magnitude accepted, deg.
pub const MAX_LATITUDE_DEG: f64 = 89.9;
/// Largest rotation rate magnitude accepted, deg/s.
pub const MAX_RATE_DEG_S: f64 = 1000.0;
/// Longest run accepted, h.
pub const MAX_DURATION_H: f64 = 720.0;
/// Longest dwell accepted, s (one day: a longer stop is not a rotation scheme).
pub const MAX_DWELL_S: f64 = 86_400.0;
/// Slowest rotation rate accepted, deg/s (a turn in 100 h; slower is a static IMU, and a
/// subnormal rate would make a period no float can hold).
pub const MIN_RATE_DEG_S: f64 = 1e-3;
/// Smallest rotation-step angle and shortest dwell accepted, deg and s.
pub const MIN_STEP: f64 = 1e-3;
/// Shortest scheme period accepted, s: the engine walks at least a step per period, so a
/// 720 h run of shorter periods would take longer than anyone waits (a 1000 deg/s turn is
/// 0.36 s).
pub const MIN_PERIOD_S: f64 = 0.1;
/// Largest gyro bias accepted, deg/h.
pub const MAX_GYRO_BIAS_DEG_H: f64 = 100.0;
/// Largest accelerometer bias accepted, micro-g.
pub const MAX_ACCEL_BIAS_UG: f64 = 10_000.0;
/// Largest scale-factor error (and asymmetry) accepted, ppm.
pub const MAX_SCALE_FACTOR_PPM: f64 = 10_000.0;
/// Most steps a custom scheme may have: the engine walks every step of every cycle, and a
/// sequence longer than this is a trajectory, not a rotation scheme.
pub const MAX_CUSTOM_STEPS: usize = 10_000;
/// Largest scenario file read, bytes (1 MiB). A scenario with every table and
/// [`MAX_CUSTOM_STEPS`] steps as the app writes it fits (a test checks); anything larger is not
/// a scenario, and is refused before it is read into memory.
pub const MAX_SCENARIO_BYTES: u64 = 1 << 20;

/// A scenario, as in `docs/scenario-format.md`. Angles in the file's units (deg, arcsec).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scenario {
    /// Free text.
    pub name: String,
    /// Latitude, deg, within +-89.9.
    pub latitude_deg: f64,
    /// Earth model.
    #[serde(with = "EarthModelSpelling")]
    pub earth: EarthModel,
    /// Gyro mounting angles `eta_ij` of eq. (8), arcsec.
    pub gyro_mounting_arcsec: MountingArcsec,
    /// Accelerometer mounting angles, arcsec.
    pub accel_mounting_arcsec: MountingArcsec,
    /// `b_g`, constant gyro bias per body axis, deg/h.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub gyro_bias_deg_h: AxesSpec,
    /// `dK_g`, gyro scale-factor error per axis, ppm.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub gyro_scale_factor_ppm: AxesSpec,
    /// `dKa_g`, gyro scale-factor asymmetry per axis, ppm (error `dKa_i |w_i|`).
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub gyro_scale_asymmetry_ppm: AxesSpec,
    /// `b_a`, accelerometer bias per axis, micro-g.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub accel_bias_ug: AxesSpec,
    /// `dK_a`, accelerometer scale-factor error per axis, ppm.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub accel_scale_factor_ppm: AxesSpec,
    /// 1-sigma of each gyro mounting angle, arcsec (the error budget; `simulate` ignores it).
    #[serde(skip_serializing_if = "MountingArcsec::is_zero")]
    pub gyro_mounting_arcsec_sigma: MountingArcsec,
    /// 1-sigma of each accelerometer mounting angle, arcsec.
    #[serde(skip_serializing_if = "MountingArcsec::is_zero")]
    pub accel_mounting_arcsec_sigma: MountingArcsec,
    /// 1-sigma of the gyro bias, deg/h.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub gyro_bias_deg_h_sigma: AxesSpec,
    /// 1-sigma of the gyro scale-factor error, ppm.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub gyro_scale_factor_ppm_sigma: AxesSpec,
    /// 1-sigma of the gyro asymmetry, ppm.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub gyro_scale_asymmetry_ppm_sigma: AxesSpec,
    /// 1-sigma of the accelerometer bias, micro-g.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub accel_bias_ug_sigma: AxesSpec,
    /// 1-sigma of the accelerometer scale-factor error, ppm.
    #[serde(skip_serializing_if = "AxesSpec::is_zero")]
    pub accel_scale_factor_ppm_sigma: AxesSpec,
    /// The IMU's attitude on the inner gimbal.
    pub imu: ImuSpec,
    /// The rotation scheme.
    pub scheme: SchemeSpec,
    /// The run.
    pub run: RunSpec,
}

impl Default for Scenario {
    fn default() -> Self {
        Self {
            name: "what-if".to_owned(),
            latitude_deg: 30.0,
            earth: EarthModel::Wgs84,
            gyro_mounting_arcsec: MountingArcsec::default(),
            accel_mounting_arcsec: MountingArcsec::default(),
            gyro_bias_deg_h: AxesSpec::default(),
            gyro_scale_factor_ppm: AxesSpec::default(),
            gyro_scale_asymmetry_ppm: AxesSpec::default(),
            accel_bias_ug: AxesSpec::default(),
            accel_scale_factor_ppm: AxesSpec::default(),
            gyro_mounting_arcsec_sigma: MountingArcsec::default(),
            accel_mounting_arcsec_sigma: MountingArcsec::default(),
            gyro_bias_deg_h_sigma: AxesSpec::default(),
            gyro_scale_factor_ppm_sigma: AxesSpec::default(),
            gyro_scale_asymmetry_ppm_sigma: AxesSpec::default(),
            accel_bias_ug_sigma: AxesSpec::default(),
            accel_scale_factor_ppm_sigma: AxesSpec::default(),
            imu: ImuSpec::default(),
            scheme: SchemeSpec::default(),
            run: RunSpec::default(),
        }
    }
}

/// How the file format spells the engine's enums: the file's words live here, not in the
/// physics.
pub trait Spelling: Sized + Copy + 'static {
    /// Every value, in menu order.
    const ALL: &'static [Self];
    /// The word in scenario files.
    fn name(self) -> &'static str;
}

impl Spelling for EarthModel {
    const ALL: &'static [Self] = &[EarthModel::Wgs84, EarthModel::Sphere];
    fn name(self) -> &'static str {
        match self {
            EarthModel::Sphere => "sphere",
            EarthModel::Wgs84 => "wgs84",
        }
    }
}

impl Spelling for GimbalAxis {
    const ALL: &'static [Self] = &[GimbalAxis::Outer, GimbalAxis::Inner];
    fn name(self) -> &'static str {
        match self {
            GimbalAxis::Outer => "outer",
            GimbalAxis::Inner => "inner",
        }
    }
}

/// The file's spelling of [`EarthModel`] for serde.
#[derive(Serialize, Deserialize)]
#[serde(remote = "EarthModel", rename_all = "lowercase")]
enum EarthModelSpelling {
    Sphere,
    Wgs84,
}

/// The file's spelling of [`GimbalAxis`] for serde.
#[derive(Serialize, Deserialize)]
#[serde(remote = "GimbalAxis", rename_all = "lowercase")]
enum GimbalAxisSpelling {
    Outer,
    Inner,
}

/// An optional gimbal axis in the file's spelling (serde's `remote` does not reach into `Option`).
mod optional_axis {
    use super::{GimbalAxis, GimbalAxisSpelling};
    use serde::{Deserialize, Deserializer};

    #[derive(Deserialize)]
    struct Wrapped(#[serde(with = "GimbalAxisSpelling")] GimbalAxis);

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<GimbalAxis>, D::Error> {
        Ok(Option::<Wrapped>::deserialize(d)?.map(|Wrapped(a)| a))
    }
}

/// Six mounting angles in arcsec, keyed as in eq. (8).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[allow(missing_docs)]
pub struct MountingArcsec {
    pub xy: f64,
    pub xz: f64,
    pub yx: f64,
    pub yz: f64,
    pub zx: f64,
    pub zy: f64,
}

impl MountingArcsec {
    /// The angles in radians.
    pub fn to_angles(&self) -> MountingAngles {
        MountingAngles::from_arcsec(self.xy, self.xz, self.yx, self.yz, self.zx, self.zy)
    }

    /// One angle, arcsec.
    pub fn get(&self, angle: MountingAngle) -> f64 {
        angle.pick([self.xy, self.xz, self.yx, self.yz, self.zx, self.zy])
    }

    /// One angle to change, arcsec.
    pub fn get_mut(&mut self, angle: MountingAngle) -> &mut f64 {
        angle.pick([
            &mut self.xy,
            &mut self.xz,
            &mut self.yx,
            &mut self.yz,
            &mut self.zx,
            &mut self.zy,
        ])
    }

    /// Whether every angle is zero (such a table is left out of a written file).
    pub fn is_zero(&self) -> bool {
        *self == Self::default()
    }
}

/// A per-axis table (`x`, `y`, `z` on the body axes) in the file's unit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[allow(missing_docs)]
pub struct AxesSpec {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl AxesSpec {
    /// The keys in file order.
    pub const KEYS: [&'static str; 3] = ["x", "y", "z"];

    /// Whether every value is zero (such a table is left out of a written file).
    pub fn is_zero(&self) -> bool {
        *self == Self::default()
    }

    /// The values as a vector, in the file's unit.
    pub fn to_vector(&self) -> Vector3<f64> {
        Vector3::new(self.x, self.y, self.z)
    }

    /// One value to change (0 = x, 1 = y, 2 = z).
    pub fn get_mut(&mut self, axis: usize) -> &mut f64 {
        match axis {
            0 => &mut self.x,
            1 => &mut self.y,
            _ => &mut self.z,
        }
    }
}

/// One table of sensor errors: what it is called in files, its keys, unit and range. The one
/// list of the error sources, for validation, the error budget, the docs and the controls.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ErrorTable {
    /// `[gyro_mounting_arcsec]`, `dC` of eq. (8).
    GyroMounting,
    /// `[accel_mounting_arcsec]`, `dA`.
    AccelMounting,
    /// `[gyro_bias_deg_h]`, `b_g`.
    GyroBias,
    /// `[gyro_scale_factor_ppm]`, `dK_g`.
    GyroScaleFactor,
    /// `[gyro_scale_asymmetry_ppm]`, `dKa_g`.
    GyroScaleAsymmetry,
    /// `[accel_bias_ug]`, `b_a`.
    AccelBias,
    /// `[accel_scale_factor_ppm]`, `dK_a`.
    AccelScaleFactor,
}

impl ErrorTable {
    /// Every table, in file order.
    pub const ALL: [ErrorTable; 7] = [
        ErrorTable::GyroMounting,
        ErrorTable::AccelMounting,
        ErrorTable::GyroBias,
        ErrorTable::GyroScaleFactor,
        ErrorTable::GyroScaleAsymmetry,
        ErrorTable::AccelBias,
        ErrorTable::AccelScaleFactor,
    ];

    /// The table's name in files.
    pub fn key(self) -> &'static str {
        match self {
            ErrorTable::GyroMounting => "gyro_mounting_arcsec",
            ErrorTable::AccelMounting => "accel_mounting_arcsec",
            ErrorTable::GyroBias => "gyro_bias_deg_h",
            ErrorTable::GyroScaleFactor => "gyro_scale_factor_ppm",
            ErrorTable::GyroScaleAsymmetry => "gyro_scale_asymmetry_ppm",
            ErrorTable::AccelBias => "accel_bias_ug",
            ErrorTable::AccelScaleFactor => "accel_scale_factor_ppm",
        }
    }

    /// The keys inside the table, in file order.
    pub fn components(self) -> &'static [&'static str] {
        const SIX: [&str; 6] = [
            MountingAngle::ALL[0].key(),
            MountingAngle::ALL[1].key(),
            MountingAngle::ALL[2].key(),
            MountingAngle::ALL[3].key(),
            MountingAngle::ALL[4].key(),
            MountingAngle::ALL[5].key(),
        ];
        match self {
            ErrorTable::GyroMounting | ErrorTable::AccelMounting => &SIX,
            _ => &AxesSpec::KEYS,
        }
    }

    /// The unit of the table's values.
    pub fn unit(self) -> &'static str {
        match self {
            ErrorTable::GyroMounting | ErrorTable::AccelMounting => "arcsec",
            ErrorTable::GyroBias => "deg/h",
            ErrorTable::GyroScaleFactor
            | ErrorTable::GyroScaleAsymmetry
            | ErrorTable::AccelScaleFactor => "ppm",
            ErrorTable::AccelBias => "ug",
        }
    }

    /// The "unit size" of a term of this table in the sensitivity matrix: 1 arcsec,
    /// 0.01 deg/h, 10 ppm, 10 ug (the size of a good navigation-grade residual).
    pub fn unit_size(self) -> f64 {
        match self {
            ErrorTable::GyroMounting | ErrorTable::AccelMounting => 1.0,
            ErrorTable::GyroBias => 0.01,
            ErrorTable::AccelBias => 10.0,
            ErrorTable::GyroScaleFactor
            | ErrorTable::GyroScaleAsymmetry
            | ErrorTable::AccelScaleFactor => 10.0,
        }
    }

    /// Short symbol of the table's terms, as the controls and plots label them.
    pub fn symbol(self) -> &'static str {
        match self {
            ErrorTable::GyroMounting => "η",
            ErrorTable::AccelMounting => "accel η",
            ErrorTable::GyroBias => "b_g",
            ErrorTable::GyroScaleFactor => "dK_g",
            ErrorTable::GyroScaleAsymmetry => "dKa_g",
            ErrorTable::AccelBias => "b_a",
            ErrorTable::AccelScaleFactor => "dK_a",
        }
    }

    /// The largest magnitude accepted.
    pub fn max_abs(self) -> f64 {
        match self {
            ErrorTable::GyroMounting | ErrorTable::AccelMounting => MAX_MOUNTING_ARCSEC,
            ErrorTable::GyroBias => MAX_GYRO_BIAS_DEG_H,
            ErrorTable::AccelBias => MAX_ACCEL_BIAS_UG,
            ErrorTable::GyroScaleFactor
            | ErrorTable::GyroScaleAsymmetry
            | ErrorTable::AccelScaleFactor => MAX_SCALE_FACTOR_PPM,
        }
    }
}

/// A table of error terms, whatever its layout: its terms by their index in
/// [`ErrorTable::components`].
trait TermTable {
    /// Term `c`'s value.
    fn component(&self, c: usize) -> f64;
    /// Term `c`'s value to change.
    fn component_mut(&mut self, c: usize) -> &mut f64;
}

impl TermTable for MountingArcsec {
    fn component(&self, c: usize) -> f64 {
        self.get(MountingAngle::ALL[c])
    }
    fn component_mut(&mut self, c: usize) -> &mut f64 {
        self.get_mut(MountingAngle::ALL[c])
    }
}

impl TermTable for AxesSpec {
    fn component(&self, c: usize) -> f64 {
        self.to_vector()[c]
    }
    fn component_mut(&mut self, c: usize) -> &mut f64 {
        self.get_mut(c)
    }
}

/// The field of the scenario `$s` that holds `$table`'s values (its 1-sigmas when `$sigma`), as
/// a `&dyn TermTable`, or a `&mut dyn TermTable` when given `mut`: the one map from the tables
/// to the scenario's fields, for reading and for changing (a macro, as no function is generic
/// over `&` and `&mut`).
macro_rules! term_table {
    ($s:expr, $table:expr, $sigma:expr $(, $m:tt)?) => {{
        let table: &$($m)? dyn TermTable = match ($table, $sigma) {
            (ErrorTable::GyroMounting, false) => &$($m)? $s.gyro_mounting_arcsec,
            (ErrorTable::GyroMounting, true) => &$($m)? $s.gyro_mounting_arcsec_sigma,
            (ErrorTable::AccelMounting, false) => &$($m)? $s.accel_mounting_arcsec,
            (ErrorTable::AccelMounting, true) => &$($m)? $s.accel_mounting_arcsec_sigma,
            (ErrorTable::GyroBias, false) => &$($m)? $s.gyro_bias_deg_h,
            (ErrorTable::GyroBias, true) => &$($m)? $s.gyro_bias_deg_h_sigma,
            (ErrorTable::GyroScaleFactor, false) => &$($m)? $s.gyro_scale_factor_ppm,
            (ErrorTable::GyroScaleFactor, true) => &$($m)? $s.gyro_scale_factor_ppm_sigma,
            (ErrorTable::GyroScaleAsymmetry, false) => &$($m)? $s.gyro_scale_asymmetry_ppm,
            (ErrorTable::GyroScaleAsymmetry, true) => &$($m)? $s.gyro_scale_asymmetry_ppm_sigma,
            (ErrorTable::AccelBias, false) => &$($m)? $s.accel_bias_ug,
            (ErrorTable::AccelBias, true) => &$($m)? $s.accel_bias_ug_sigma,
            (ErrorTable::AccelScaleFactor, false) => &$($m)? $s.accel_scale_factor_ppm,
            (ErrorTable::AccelScaleFactor, true) => &$($m)? $s.accel_scale_factor_ppm_sigma,
        };
        table
    }};
}

/// One error term: a table and one key in it (e.g. `gyro_bias_deg_h.z`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ErrorTerm {
    /// The table.
    pub table: ErrorTable,
    /// Index of the key in [`ErrorTable::components`].
    pub component: usize,
}

impl ErrorTerm {
    /// Every term, table by table in file order.
    pub fn all() -> Vec<ErrorTerm> {
        ErrorTable::ALL
            .iter()
            .flat_map(|&table| {
                (0..table.components().len()).map(move |component| ErrorTerm { table, component })
            })
            .collect()
    }

    /// The dotted name of the term's 1-sigma, `<table>_sigma.<key>`.
    pub fn sigma_name(self) -> String {
        format!(
            "{}_sigma.{}",
            self.table.key(),
            self.table.components()[self.component]
        )
    }

    /// The term's dotted name, `<table>.<key>`.
    pub fn name(self) -> String {
        format!(
            "{}.{}",
            self.table.key(),
            self.table.components()[self.component]
        )
    }
}

/// The `[imu]` table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ImuSpec {
    /// `theta0`, eq. (19), deg.
    pub heading_deg: f64,
    /// Angle between body z and the outer axis, deg, 0 ..= 90.
    pub tilt_deg: f64,
    /// `psi`: the body-horizontal axis the tilt turns about, from body x, deg.
    pub tilt_azimuth_deg: f64,
}

/// Named schemes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SchemePreset {
    /// One turn of +360 deg at `rate` (sign = direction).
    #[default]
    Continuous,
    /// +360 then -360 deg.
    Reversing,
    /// The four-position rotate-stop scheme.
    FourPosition,
    /// The dual-axis eight-position sequence ([`Scheme::dual_axis_8`]).
    #[serde(rename = "dual-axis-8")]
    DualAxis8,
    /// The dual-axis sixteen-position sequence ([`Scheme::dual_axis_16`]).
    #[serde(rename = "dual-axis-16")]
    DualAxis16,
    /// No rotation at all: the baseline of every comparison.
    Static,
    /// The steps of `scheme.steps`.
    Custom,
}

impl SchemePreset {
    /// Every preset, in menu order.
    pub const ALL: [SchemePreset; 7] = [
        SchemePreset::Static,
        SchemePreset::Continuous,
        SchemePreset::Reversing,
        SchemePreset::FourPosition,
        SchemePreset::DualAxis8,
        SchemePreset::DualAxis16,
        SchemePreset::Custom,
    ];

    /// The name used in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            SchemePreset::Continuous => "continuous",
            SchemePreset::Reversing => "reversing",
            SchemePreset::FourPosition => "four-position",
            SchemePreset::DualAxis8 => "dual-axis-8",
            SchemePreset::DualAxis16 => "dual-axis-16",
            SchemePreset::Static => "static",
            SchemePreset::Custom => "custom",
        }
    }

    /// Whether `dwell_s` applies to the preset.
    pub fn has_stops(self) -> bool {
        matches!(
            self,
            SchemePreset::FourPosition | SchemePreset::DualAxis8 | SchemePreset::DualAxis16
        )
    }

    /// Whether `rate_deg_s` applies to the preset (every one but `static` and `custom`).
    pub fn has_rate(self) -> bool {
        !matches!(self, SchemePreset::Static | SchemePreset::Custom)
    }
}

/// One custom step as written in a file.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawStep", untagged)]
pub enum StepSpec {
    /// Turn a gimbal.
    Rotate {
        /// `"outer"` or `"inner"`.
        #[serde(with = "GimbalAxisSpelling")]
        axis: GimbalAxis,
        /// Signed angle, deg: the sign is the direction.
        angle_deg: f64,
        /// Speed, deg/s, positive.
        rate_deg_s: f64,
    },
    /// Stop.
    Dwell {
        /// How long, s.
        dwell_s: f64,
    },
}

impl StepSpec {
    /// The signed gimbal turn (deg, 0 for a dwell) and how long the step lasts (s).
    fn turn_deg_and_duration_s(&self) -> (f64, f64) {
        match *self {
            StepSpec::Rotate {
                angle_deg,
                rate_deg_s,
                ..
            } => (angle_deg, angle_deg.abs() / rate_deg_s),
            StepSpec::Dwell { dwell_s } => (0.0, dwell_s),
        }
    }
}

/// A file step as the engine's: degrees to radians. The file's words and units for a step
/// live here, both ways.
impl From<StepSpec> for Step {
    fn from(step: StepSpec) -> Self {
        match step {
            StepSpec::Rotate {
                axis,
                angle_deg,
                rate_deg_s,
            } => Step::Rotate {
                axis,
                angle_rad: angle_deg.to_radians(),
                speed_rad_s: rate_deg_s.to_radians(),
            },
            StepSpec::Dwell { dwell_s } => Step::Dwell {
                duration_s: dwell_s,
            },
        }
    }
}

/// An engine step as the file writes it (a preset's steps seed the custom editor).
impl From<Step> for StepSpec {
    fn from(step: Step) -> Self {
        match step {
            Step::Rotate {
                axis,
                angle_rad,
                speed_rad_s,
            } => StepSpec::Rotate {
                axis,
                angle_deg: angle_rad.to_degrees(),
                rate_deg_s: speed_rad_s.to_degrees(),
            },
            Step::Dwell { duration_s } => StepSpec::Dwell {
                dwell_s: duration_s,
            },
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStep {
    #[serde(default, with = "optional_axis")]
    axis: Option<GimbalAxis>,
    angle_deg: Option<f64>,
    rate_deg_s: Option<f64>,
    dwell_s: Option<f64>,
}

impl TryFrom<RawStep> for StepSpec {
    type Error = String;
    fn try_from(raw: RawStep) -> Result<Self, String> {
        match raw {
            RawStep {
                axis: Some(axis),
                angle_deg: Some(angle_deg),
                rate_deg_s: Some(rate_deg_s),
                dwell_s: None,
            } => Ok(StepSpec::Rotate {
                axis,
                angle_deg,
                rate_deg_s,
            }),
            RawStep {
                axis: None,
                angle_deg: None,
                rate_deg_s: None,
                dwell_s: Some(dwell_s),
            } => Ok(StepSpec::Dwell { dwell_s }),
            _ => Err("a step is either { axis, angle_deg, rate_deg_s } or { dwell_s }".to_owned()),
        }
    }
}

/// The `[scheme]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SchemeSpec {
    /// Which scheme.
    pub preset: SchemePreset,
    /// Presets: rotation rate, deg/s, sign = direction.
    pub rate_deg_s: f64,
    /// Presets with stops: the dwell at each stop, s.
    pub dwell_s: f64,
    /// `custom`: the steps.
    pub steps: Vec<StepSpec>,
}

impl Default for SchemeSpec {
    fn default() -> Self {
        Self {
            preset: SchemePreset::Continuous,
            rate_deg_s: 6.0,
            dwell_s: 0.0,
            steps: Vec::new(),
        }
    }
}

/// The `[run]` table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunSpec {
    /// Run length, h, > 0 and <= 720.
    pub duration_h: f64,
}

impl Default for RunSpec {
    fn default() -> Self {
        Self { duration_h: 24.0 }
    }
}

/// A value that breaks a rule, before any file line is attached.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldError {
    /// Dotted path of the key, e.g. `scheme.steps[1].rate_deg_s`.
    pub key: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.message)
    }
}

/// Why a scenario was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {reason}")]
    Io {
        /// The path given.
        path: String,
        /// The operating system's reason.
        reason: String,
    },
    /// The file is larger than [`MAX_SCENARIO_BYTES`].
    #[error("{source_name}: {bytes} bytes is too large for a scenario (at most {MAX_SCENARIO_BYTES} bytes)")]
    TooLarge {
        /// File name or other label.
        source_name: String,
        /// Its size (or a lower bound of it), bytes.
        bytes: u64,
    },
    /// The file is not UTF-8 text.
    #[error("{source_name}: not a text file (invalid UTF-8 at byte {byte})")]
    NotText {
        /// File name or other label.
        source_name: String,
        /// Offset of the first bad byte.
        byte: usize,
    },
    /// TOML syntax error, unknown key or wrong type.
    #[error("{source_name}:{line}: {key}{message}")]
    Parse {
        /// File name or other label.
        source_name: String,
        /// 1-based line, 0 if unknown.
        line: usize,
        /// The key path followed by ": ", or empty when the error is not at a key.
        key: String,
        /// The parser's message.
        message: String,
    },
    /// A value out of range, not finite, or inconsistent.
    #[error("{source_name}:{line}: {field}")]
    Invalid {
        /// File name or other label.
        source_name: String,
        /// 1-based line of the key, 0 if it is not in the file.
        line: usize,
        /// The key and what is wrong with it.
        field: FieldError,
    },
}

/// The bytes of a scenario file, refusing one larger than [`MAX_SCENARIO_BYTES`] before
/// reading it (a path to a disk image or `/dev/zero` must not fill memory).
pub fn read_scenario_bytes(path: &std::path::Path) -> Result<Vec<u8>, ScenarioError> {
    use std::io::Read;
    let name = path.display().to_string();
    let io = |e: std::io::Error| ScenarioError::Io {
        path: name.clone(),
        reason: e.to_string(),
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    // One byte more than the limit tells "too large" from "exactly the limit" (metadata's
    // length is not enough: devices and pipes report 0).
    file.take(MAX_SCENARIO_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_SCENARIO_BYTES {
        let on_disk = std::fs::metadata(path).map_or(0, |m| m.len());
        return Err(ScenarioError::TooLarge {
            source_name: name,
            bytes: on_disk.max(bytes.len() as u64),
        });
    }
    Ok(bytes)
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, ScenarioError> {
        let bytes = read_scenario_bytes(path)?;
        Self::from_bytes(&bytes, &path.display().to_string())
    }

    /// Parses and validates scenario bytes; `source_name` labels the messages.
    pub fn from_bytes(bytes: &[u8], source_name: &str) -> Result<Self, ScenarioError> {
        if bytes.len() as u64 > MAX_SCENARIO_BYTES {
            return Err(ScenarioError::TooLarge {
                source_name: source_name.to_owned(),
                bytes: bytes.len() as u64,
            });
        }
        let text = std::str::from_utf8(bytes).map_err(|e| ScenarioError::NotText {
            source_name: source_name.to_owned(),
            byte: e.valid_up_to(),
        })?;
        Self::from_toml_str(text, source_name)
    }

    /// Parses and validates scenario text; `source_name` labels the messages.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self, ScenarioError> {
        let deserializer = toml::Deserializer::new(text);
        let scenario: Scenario = serde_path_to_error::deserialize(deserializer).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            let line = inner.span().map_or(0, |s| line_of_offset(text, s.start));
            let key = if path.is_empty() || path == "." {
                String::new()
            } else {
                format!("{path}: ")
            };
            ScenarioError::Parse {
                source_name: source_name.to_owned(),
                line,
                key,
                // Multi-line parser messages read better on one line of standard error.
                message: Some(
                    inner
                        .message()
                        .lines()
                        .map(str::trim)
                        .filter(|l| !l.is_empty())
                        .collect::<Vec<_>>()
                        .join(": "),
                )
                .filter(|m| !m.is_empty())
                .unwrap_or_else(|| "not valid TOML".to_owned()),
            }
        })?;
        scenario
            .validate()
            .map_err(|field| ScenarioError::Invalid {
                source_name: source_name.to_owned(),
                line: line_of_key(text, &field.key).unwrap_or(0),
                field,
            })?;
        Ok(scenario)
    }

    /// The scenario as TOML text that [`Scenario::from_toml_str`] reads back to the same value.
    pub fn to_toml_string(&self) -> String {
        // Serialising plain numbers, strings and tables cannot fail; keep a readable fallback.
        toml::to_string_pretty(self).unwrap_or_else(|e| format!("# cannot write scenario: {e}\n"))
    }

    /// Checks every value against the ranges of `docs/scenario-format.md`; the first broken rule is returned.
    pub fn validate(&self) -> Result<(), FieldError> {
        let fail = |key: String, message: String| Err(FieldError { key, message });
        check_range(
            "latitude_deg",
            self.latitude_deg,
            -MAX_LATITUDE_DEG,
            MAX_LATITUDE_DEG,
        )?;
        for term in ErrorTerm::all() {
            let max = term.table.max_abs();
            check_range(&term.name(), self.value(term), -max, max)?;
        }
        for term in ErrorTerm::all() {
            let key = term.sigma_name();
            let sigma = self.sigma(term);
            check_finite(&key, sigma)?;
            if sigma < 0.0 {
                return fail(
                    key,
                    format!("{sigma} is negative: a 1-sigma is zero or more"),
                );
            }
            check_range(&key, sigma, 0.0, term.table.max_abs())?;
        }
        check_finite("imu.heading_deg", self.imu.heading_deg)?;
        check_range("imu.tilt_deg", self.imu.tilt_deg, 0.0, 90.0)?;
        check_finite("imu.tilt_azimuth_deg", self.imu.tilt_azimuth_deg)?;
        let s = &self.scheme;
        if s.preset == SchemePreset::Custom {
            if s.steps.is_empty() {
                return fail(
                    "scheme.steps".into(),
                    "preset \"custom\" needs at least one step".into(),
                );
            }
            if s.steps.len() > MAX_CUSTOM_STEPS {
                return fail(
                    "scheme.steps".into(),
                    format!(
                        "{} steps is too many: at most {MAX_CUSTOM_STEPS}",
                        s.steps.len()
                    ),
                );
            }
            for (i, step) in s.steps.iter().enumerate() {
                let key = |k: &str| format!("scheme.steps[{i}].{k}");
                match *step {
                    StepSpec::Rotate {
                        angle_deg,
                        rate_deg_s,
                        ..
                    } => {
                        check_finite(&key("angle_deg"), angle_deg)?;
                        if angle_deg == 0.0 {
                            return fail(
                                key("angle_deg"),
                                "a rotation step must turn (nonzero angle)".into(),
                            );
                        }
                        if angle_deg.abs() < MIN_STEP {
                            return fail(
                                key("angle_deg"),
                                format!(
                                    "{angle_deg} deg is too small a turn: at least {MIN_STEP} deg"
                                ),
                            );
                        }
                        check_rate(&key("rate_deg_s"), rate_deg_s)?;
                        if rate_deg_s < 0.0 {
                            return fail(
                                key("rate_deg_s"),
                                format!("{rate_deg_s} is negative: a step's rate is a speed; give the direction by the sign of angle_deg"),
                            );
                        }
                    }
                    StepSpec::Dwell { dwell_s } => {
                        check_range(&key("dwell_s"), dwell_s, 0.0, MAX_DWELL_S)?;
                        if dwell_s == 0.0 {
                            return fail(
                                key("dwell_s"),
                                "a dwell step must last (dwell_s > 0)".into(),
                            );
                        }
                        if dwell_s < MIN_STEP {
                            return fail(
                                key("dwell_s"),
                                format!("{dwell_s} s is too short a dwell: at least {MIN_STEP} s"),
                            );
                        }
                    }
                }
            }
            let period_s: f64 = s
                .steps
                .iter()
                .map(|st| st.turn_deg_and_duration_s().1)
                .sum();
            if period_s < MIN_PERIOD_S {
                return fail(
                    "scheme.steps".into(),
                    format!(
                        "the steps last {period_s:.3e} s in all: a scheme period of at least {MIN_PERIOD_S} s"
                    ),
                );
            }
            let pieces: f64 = s
                .steps
                .iter()
                .map(|st| {
                    let (turn_deg, duration_s) = st.turn_deg_and_duration_s();
                    step_pieces(turn_deg.to_radians(), duration_s)
                })
                .sum();
            if pieces > MAX_PIECES_PER_PERIOD {
                return fail(
                    "scheme.steps".into(),
                    format!(
                        "the steps are too long to simulate: one period is {pieces:.3e} pieces of at most 30 deg or 120 s each, at most {MAX_PIECES_PER_PERIOD:.0} (fewer steps or smaller angles)"
                    ),
                );
            }
        } else {
            if s.preset.has_rate() {
                check_rate("scheme.rate_deg_s", s.rate_deg_s)?;
            } else {
                // `static` does not turn: its rate is not read, but a file still holds numbers.
                check_range(
                    "scheme.rate_deg_s",
                    s.rate_deg_s,
                    -MAX_RATE_DEG_S,
                    MAX_RATE_DEG_S,
                )?;
            }
            check_range("scheme.dwell_s", s.dwell_s, 0.0, MAX_DWELL_S)?;
            if !s.steps.is_empty() {
                return fail(
                    "scheme.steps".into(),
                    format!(
                        "steps are only read with preset = \"custom\", not \"{}\"",
                        s.preset.name()
                    ),
                );
            }
        }
        check_range("run.duration_h", self.run.duration_h, 0.0, MAX_DURATION_H)?;
        if self.run.duration_h == 0.0 {
            return fail(
                "run.duration_h".into(),
                "the run must last (duration_h > 0)".into(),
            );
        }
        Ok(())
    }

    /// The value of one error term, in its table's unit.
    pub fn value(&self, term: ErrorTerm) -> f64 {
        term_table!(self, term.table, false).component(term.component)
    }

    /// One error term's value to change, in its table's unit.
    pub fn value_mut(&mut self, term: ErrorTerm) -> &mut f64 {
        term_table!(self, term.table, false, mut).component_mut(term.component)
    }

    /// The 1-sigma of one error term, in its table's unit.
    pub fn sigma(&self, term: ErrorTerm) -> f64 {
        term_table!(self, term.table, true).component(term.component)
    }

    /// One error term's 1-sigma to change, in its table's unit.
    pub fn sigma_mut(&mut self, term: ErrorTerm) -> &mut f64 {
        term_table!(self, term.table, true, mut).component_mut(term.component)
    }

    /// Every error term set to zero (the sigmas kept): the IMU without its errors.
    pub fn without_errors(&self) -> Scenario {
        let mut s = self.clone();
        for term in ErrorTerm::all() {
            *s.value_mut(term) = 0.0;
        }
        s
    }

    /// The gyro errors in SI.
    pub fn gyro_errors(&self) -> GyroErrors {
        GyroErrors {
            bias_rad_s: self.gyro_bias_deg_h.to_vector().map(deg_h_to_rad_s),
            scale_factor: self.gyro_scale_factor_ppm.to_vector().map(ppm_to_ratio),
            scale_asymmetry: self.gyro_scale_asymmetry_ppm.to_vector().map(ppm_to_ratio),
            mounting: self.gyro_mounting_arcsec.to_angles(),
        }
    }

    /// The accelerometer errors in SI.
    pub fn accel_errors(&self) -> AccelErrors {
        AccelErrors {
            bias_mps2: self.accel_bias_ug.to_vector().map(ug_to_mps2),
            scale_factor: self.accel_scale_factor_ppm.to_vector().map(ppm_to_ratio),
            mounting: self.accel_mounting_arcsec.to_angles(),
        }
    }

    /// The scheme the scenario describes.
    pub fn build_scheme(&self) -> Result<Scheme, SchemeError> {
        let s = &self.scheme;
        let rate = s.rate_deg_s.to_radians();
        match s.preset {
            SchemePreset::Continuous => Scheme::continuous(rate),
            SchemePreset::Reversing => Scheme::reversing(rate),
            SchemePreset::FourPosition => Scheme::four_position(rate, s.dwell_s),
            SchemePreset::DualAxis8 => Scheme::dual_axis_8(rate, s.dwell_s),
            SchemePreset::DualAxis16 => Scheme::dual_axis_16(rate, s.dwell_s),
            SchemePreset::Static => Ok(Scheme::stationary()),
            SchemePreset::Custom => Scheme::new(s.steps.iter().copied().map(Step::from).collect()),
        }
    }

    /// Validates the scenario and turns it into the engine's input.
    pub fn to_input(&self) -> Result<SimulationInput, FieldError> {
        self.validate()?;
        let scheme = self.build_scheme().map_err(|e| FieldError {
            key: "scheme".into(),
            message: e.to_string(),
        })?;
        Ok(SimulationInput {
            gyro: self.gyro_errors(),
            accel: self.accel_errors(),
            imu: ImuMounting {
                heading_rad: self.imu.heading_deg.to_radians(),
                tilt_rad: self.imu.tilt_deg.to_radians(),
                tilt_azimuth_rad: self.imu.tilt_azimuth_deg.to_radians(),
            },
            latitude_rad: self.latitude_deg.to_radians(),
            earth_model: self.earth,
            scheme,
            vehicle: Default::default(),
            duration_s: self.run.duration_h * S_PER_H,
            initial_state: Default::default(),
        })
    }
}

fn check_finite(key: &str, v: f64) -> Result<(), FieldError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(FieldError {
            key: key.to_owned(),
            message: format!("{v} is not a finite number"),
        })
    }
}

fn check_range(key: &str, v: f64, lo: f64, hi: f64) -> Result<(), FieldError> {
    check_finite(key, v)?;
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(FieldError {
            key: key.to_owned(),
            message: format!("{v} is out of range {lo} ..= {hi}"),
        })
    }
}

fn check_rate(key: &str, v: f64) -> Result<(), FieldError> {
    check_range(key, v, -MAX_RATE_DEG_S, MAX_RATE_DEG_S)?;
    if v == 0.0 {
        return Err(FieldError {
            key: key.to_owned(),
            message: "the rate must be nonzero".to_owned(),
        });
    }
    if v.abs() < MIN_RATE_DEG_S {
        return Err(FieldError {
            key: key.to_owned(),
            message: format!("{v} deg/s is too slow: at least {MIN_RATE_DEG_S} deg/s (use the static preset for no rotation)"),
        });
    }
    Ok(())
}

/// 1-based line of a byte offset.
fn line_of_offset(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// 1-based line where a dotted key path (with `[i]` indices) is written, if it is in the file.
fn line_of_key(text: &str, key: &str) -> Option<usize> {
    use toml_edit::{Item, TableLike, Value};
    let doc = toml_edit::ImDocument::parse(text).ok()?;
    let mut table: &dyn TableLike = doc.as_table();
    let mut span = None;
    for segment in key.split('.') {
        let (name, index) = match segment.split_once('[') {
            Some((n, rest)) => (n, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (segment, None),
        };
        let Some((k, item)) = table.get_key_value(name) else {
            break;
        };
        span = k.span().or(span);
        let next: Option<&dyn TableLike> = match (item, index) {
            (Item::ArrayOfTables(a), Some(i)) => a.get(i).map(|t| {
                span = t.span().or(span.clone());
                t as &dyn TableLike
            }),
            (Item::Value(Value::Array(a)), Some(i)) => a.get(i).and_then(|v| {
                span = v.span().or(span.clone());
                v.as_inline_table().map(|t| t as &dyn TableLike)
            }),
            (item, None) => item.as_table_like(),
            _ => None,
        };
        match next {
            Some(t) => table = t,
            None => break,
        }
    }
    span.map(|s| line_of_offset(text, s.start))
}
