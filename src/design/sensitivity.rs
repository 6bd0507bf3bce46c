//! Which error survives which scheme: one run per error term (alone, at a unit size) and
//! scheme. The paper's conclusions for every error at once: reversing removes the `dK_z`/`D'33`
//! rate term that one-way rotation keeps (conclusion 4), and a dual-axis scheme leaves almost
//! nothing of an orthogonal mounting error but keeps the skew part (eq. 26).

use super::compare::SchemeRun;
use super::run_list::{out_of_range, run_all, RunList};
use super::{DesignScheme, SchemeChoice};
use crate::scenario::{ErrorTable, ErrorTerm, FieldError, Scenario};
use nalgebra::Vector3;

/// The size each table's terms are set to, in the table's unit (editable in the apps): one
/// field a table, so that every table has a size by construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitSizes {
    gyro_mounting: f64,
    accel_mounting: f64,
    gyro_bias: f64,
    gyro_scale_factor: f64,
    gyro_scale_asymmetry: f64,
    accel_bias: f64,
    accel_scale_factor: f64,
}

impl Default for UnitSizes {
    /// 1", 0.01 deg/h, 10 ppm, 10 ug ([`ErrorTable::unit_size`]).
    fn default() -> Self {
        Self {
            gyro_mounting: ErrorTable::GyroMounting.unit_size(),
            accel_mounting: ErrorTable::AccelMounting.unit_size(),
            gyro_bias: ErrorTable::GyroBias.unit_size(),
            gyro_scale_factor: ErrorTable::GyroScaleFactor.unit_size(),
            gyro_scale_asymmetry: ErrorTable::GyroScaleAsymmetry.unit_size(),
            accel_bias: ErrorTable::AccelBias.unit_size(),
            accel_scale_factor: ErrorTable::AccelScaleFactor.unit_size(),
        }
    }
}

impl UnitSizes {
    /// The size of a table's terms.
    pub fn get(&self, table: ErrorTable) -> f64 {
        // One match names the fields (below); a copy of seven numbers reads it.
        let mut sizes = *self;
        *sizes.get_mut(table)
    }

    /// The size of a table's terms, to change.
    pub fn get_mut(&mut self, table: ErrorTable) -> &mut f64 {
        match table {
            ErrorTable::GyroMounting => &mut self.gyro_mounting,
            ErrorTable::AccelMounting => &mut self.accel_mounting,
            ErrorTable::GyroBias => &mut self.gyro_bias,
            ErrorTable::GyroScaleFactor => &mut self.gyro_scale_factor,
            ErrorTable::GyroScaleAsymmetry => &mut self.gyro_scale_asymmetry,
            ErrorTable::AccelBias => &mut self.accel_bias,
            ErrorTable::AccelScaleFactor => &mut self.accel_scale_factor,
        }
    }
}

/// The scenario with every error term zero but `term`, set to `size` (in its table's unit): the
/// IMU of one cell.
pub fn one_term_scenario(scenario: &Scenario, term: ErrorTerm, size: f64) -> Scenario {
    let mut s = scenario.without_errors();
    *s.value_mut(term) = size;
    s
}

/// One cell: what one term alone leaves under one scheme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// Position error at the end of the run, m.
    pub position_error_m: f64,
    /// The largest position error over the run, m.
    pub max_position_error_m: f64,
    /// The mean per-period residual drift, deg/h (E, N, U); `None` for a static IMU.
    pub residual_drift_deg_h: Option<Vector3<f64>>,
    /// `phi` at the end of the run, rad.
    pub final_phi_rad: Vector3<f64>,
}

/// The spec of one cell, which any thread (or frame) can run.
#[derive(Clone, Debug, PartialEq)]
pub struct CellSpec {
    /// Row: the term.
    pub term: ErrorTerm,
    /// Column: the scheme.
    pub choice: SchemeChoice,
    /// The one-term scenario under that scheme.
    pub scenario: Scenario,
}

impl CellSpec {
    /// Runs the cell.
    pub fn run(&self) -> Result<Cell, FieldError> {
        let run = SchemeRun::run(self.choice, self.scenario.clone())?;
        Ok(Cell {
            position_error_m: run.output.final_sample.position_error_m,
            max_position_error_m: run.max_position_error_m,
            residual_drift_deg_h: run.residual_drift_deg_h(),
            final_phi_rad: run.output.final_sample.state.phi_n,
        })
    }
}

/// The sensitivity matrix's runs: one per term and scheme, `C` the schemes as the caller keeps
/// them (choices on the command line, the apps' labelled and coloured columns).
pub struct SensitivityList<C = SchemeChoice> {
    /// The columns' schemes.
    pub columns: Vec<C>,
    /// The terms' sizes.
    pub sizes: UnitSizes,
    /// The cells, row by row.
    pub specs: Vec<CellSpec>,
}

impl<C: DesignScheme + Clone> SensitivityList<C> {
    /// Every cell of the matrix, row by row (terms in file order), each row across `columns`:
    /// the term alone at its table's size, the IMU under that column's scheme.
    pub fn new(scenario: &Scenario, columns: &[C], sizes: &UnitSizes) -> Self {
        let mut specs = Vec::with_capacity(ErrorTerm::all().len() * columns.len());
        for term in ErrorTerm::all() {
            let one = one_term_scenario(scenario, term, sizes.get(term.table));
            for column in columns {
                specs.push(CellSpec {
                    term,
                    choice: column.choice(),
                    scenario: column.apply(&one),
                });
            }
        }
        Self {
            columns: columns.to_vec(),
            sizes: *sizes,
            specs,
        }
    }
}

impl<C: DesignScheme> RunList for SensitivityList<C> {
    type Output = Cell;
    type Result = SensitivityMatrix;
    const LABEL: &'static str = "sensitivity";

    fn len(&self) -> usize {
        self.specs.len()
    }

    fn run(&self, index: usize) -> Result<Cell, FieldError> {
        self.specs
            .get(index)
            .ok_or_else(|| out_of_range(index))?
            .run()
    }

    fn finish(&self, outputs: &[Cell]) -> Result<SensitivityMatrix, FieldError> {
        let schemes: Vec<SchemeChoice> = self.columns.iter().map(C::choice).collect();
        SensitivityMatrix::from_cells(&schemes, &self.sizes, outputs.to_vec())
    }
}

/// The sensitivity matrix: `rows[i][j]` is term `terms[i]` under scheme `schemes[j]`.
#[derive(Clone, Debug, PartialEq)]
pub struct SensitivityMatrix {
    /// The rows' terms.
    pub terms: Vec<ErrorTerm>,
    /// The columns' schemes.
    pub schemes: Vec<SchemeChoice>,
    /// The sizes the terms were set to.
    pub sizes: UnitSizes,
    /// The cells, row by row.
    pub rows: Vec<Vec<Cell>>,
}

impl SensitivityMatrix {
    /// Assembles the matrix from the cells of a [`SensitivityList`], in their order; refused
    /// without a scheme, or with a cell count that is not one per term and scheme.
    pub fn from_cells(
        schemes: &[SchemeChoice],
        sizes: &UnitSizes,
        cells: Vec<Cell>,
    ) -> Result<SensitivityMatrix, FieldError> {
        let terms = ErrorTerm::all();
        let refused = |message: String| FieldError {
            key: "scheme".into(),
            message,
        };
        if schemes.is_empty() {
            return Err(refused("no scheme to compare".into()));
        }
        if cells.len() != terms.len() * schemes.len() {
            return Err(refused(format!(
                "{} cells for {} terms under {} schemes",
                cells.len(),
                terms.len(),
                schemes.len()
            )));
        }
        let rows = cells.chunks(schemes.len()).map(<[Cell]>::to_vec).collect();
        Ok(SensitivityMatrix {
            terms,
            schemes: schemes.to_vec(),
            sizes: *sizes,
            rows,
        })
    }
}

/// Computes the whole matrix (across the cores natively).
pub fn sensitivity_matrix(
    scenario: &Scenario,
    choices: &[SchemeChoice],
    sizes: &UnitSizes,
) -> Result<SensitivityMatrix, FieldError> {
    run_all(&SensitivityList::new(scenario, choices, sizes))
}
