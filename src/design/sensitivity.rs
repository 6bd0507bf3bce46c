//! Which error survives which scheme: one run per error term (alone, at a unit size) and
//! scheme. The paper's conclusions for every error at once: reversing removes the `dK_z`/`D'33`
//! rate term that one-way rotation keeps (conclusion 4), and a dual-axis scheme leaves almost
//! nothing of an orthogonal mounting error but keeps the skew part (eq. 26).

use super::compare::SchemeRun;
use super::{max_position_error_m, par_map, run, SchemeChoice};
use crate::scenario::{ErrorTable, ErrorTerm, FieldError, Scenario};
use nalgebra::Vector3;

/// The size each table's terms are set to, in the table's unit (editable in the apps).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitSizes([f64; ErrorTable::ALL.len()]);

impl Default for UnitSizes {
    /// 1", 0.01 deg/h, 10 ppm, 10 ug ([`ErrorTable::unit_size`]).
    fn default() -> Self {
        Self(ErrorTable::ALL.map(ErrorTable::unit_size))
    }
}

impl UnitSizes {
    /// The size of a table's terms.
    pub fn get(&self, table: ErrorTable) -> f64 {
        self.0[table_index(table)]
    }

    /// The size of a table's terms, to change.
    pub fn get_mut(&mut self, table: ErrorTable) -> &mut f64 {
        &mut self.0[table_index(table)]
    }
}

fn table_index(table: ErrorTable) -> usize {
    ErrorTable::ALL
        .iter()
        .position(|&t| t == table)
        .unwrap_or_default()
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
        let output = run(&self.scenario)?;
        let scheme_run = SchemeRun {
            choice: self.choice,
            scenario: self.scenario.clone(),
            max_position_error_m: max_position_error_m(&output),
            output,
        };
        Ok(Cell {
            position_error_m: scheme_run.output.final_sample.position_error_m,
            max_position_error_m: scheme_run.max_position_error_m,
            residual_drift_deg_h: scheme_run.residual_drift_deg_h(),
            final_phi_rad: scheme_run.output.final_sample.state.phi_n,
        })
    }
}

/// Every cell of the matrix, row by row (terms in file order), each row across `choices`.
pub fn cell_specs(
    scenario: &Scenario,
    choices: &[SchemeChoice],
    sizes: &UnitSizes,
) -> Vec<CellSpec> {
    let mut specs = Vec::new();
    for term in ErrorTerm::all() {
        let one = one_term_scenario(scenario, term, sizes.get(term.table));
        for &choice in choices {
            specs.push(CellSpec {
                term,
                choice,
                scenario: choice.apply(&one),
            });
        }
    }
    specs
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
    /// Assembles the matrix from the cells of [`cell_specs`], in their order.
    pub fn from_cells(
        schemes: &[SchemeChoice],
        sizes: &UnitSizes,
        cells: Vec<Cell>,
    ) -> Option<SensitivityMatrix> {
        let terms = ErrorTerm::all();
        if schemes.is_empty() || cells.len() != terms.len() * schemes.len() {
            return None;
        }
        let rows = cells.chunks(schemes.len()).map(<[Cell]>::to_vec).collect();
        Some(SensitivityMatrix {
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
    let specs = cell_specs(scenario, choices, sizes);
    let cells = par_map(&specs, CellSpec::run)
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    SensitivityMatrix::from_cells(choices, sizes, cells).ok_or_else(|| FieldError {
        key: "scheme".into(),
        message: "no scheme to compare".into(),
    })
}
