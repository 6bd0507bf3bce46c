//! The error-term registry: the one list of the error sources (their tables, keys, units and
//! limits) for validation, the error budget, the docs and the controls, and the map from a term
//! to the scenario's field that holds it.

use super::axes::{AxesSpec, Axis, MountingArcsec};
use super::limits::{Limit, ACCEL_BIAS_UG, GYRO_BIAS_DEG_H, MOUNTING_ARCSEC, SCALE_FACTOR_PPM};
use super::spec::Scenario;
use crate::engine::mounting::MountingAngle;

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

    /// The values each term of the table accepts, in the table's unit.
    pub fn limit(self) -> Limit {
        match self {
            ErrorTable::GyroMounting | ErrorTable::AccelMounting => MOUNTING_ARCSEC,
            ErrorTable::GyroBias => GYRO_BIAS_DEG_H,
            ErrorTable::AccelBias => ACCEL_BIAS_UG,
            ErrorTable::GyroScaleFactor
            | ErrorTable::GyroScaleAsymmetry
            | ErrorTable::AccelScaleFactor => SCALE_FACTOR_PPM,
        }
    }

    /// The unit of the table's values.
    pub fn unit(self) -> &'static str {
        self.limit().unit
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
        self.limit().max
    }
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

/// A table of error terms, whatever its layout: its terms by their index in
/// [`ErrorTable::components`]. An index past the table's keys is a term that does not exist,
/// as for [`ErrorTable::components`] itself (only [`ErrorTerm::all`] makes terms here).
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
        self.get(Axis::ALL[c])
    }
    fn component_mut(&mut self, c: usize) -> &mut f64 {
        self.get_mut(Axis::ALL[c])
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

impl Scenario {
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
}
