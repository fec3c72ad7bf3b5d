//! `pkm.OrthoglidePlacement`: the path placement of a rectangle by the Orthoglide 3-axis
//! (thesis sec. 4.3.2, problem 4.29-4.30) evaluated over a population of placements.

use numpy::PyArray1;
use pkm::dynamics::OrthoglideDynamics;
use pkm::pathplace::orthoglide::{FEED_RATE, orthoglide_3axis_rectangle};
use pkm::pathplace::{Placement, PlacementProblem};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error;
use crate::input;
use crate::input::ArrayArg;
use crate::output;
use crate::rows;

/// Objectives `[E_t, I_delta_f, I_f, tau_max]` (J, N, N, N m), eq. (4.30), and the
/// constraints of (4.20) and placement of one evaluation.
const OBJECTIVES: usize = 4;

/// The Orthoglide 3-axis placement problem (`orthoglide_3axis_rectangle`): a rectangle of
/// `width x length` (m) followed at `speed` (m/s; default the feed rate of sec. 4.3.2),
/// the cutting forces, limits and masses of the study. The free placement variables are
/// `(x, y, z, phi)` (m, m, m, rad) of the path frame.
///
/// A population is an `(n, 4)` array; a placement that cannot be evaluated (a sample out of
/// reach) gets `ok` False, zero rows and its Rust message in `errors`.
#[pyclass(module = "pkm._pkm", frozen)]
pub struct OrthoglidePlacement {
    problem: PlacementProblem<OrthoglideDynamics>,
}

#[pymethods]
impl OrthoglidePlacement {
    #[new]
    #[pyo3(signature = (width = 0.03, length = 0.06, speed = FEED_RATE))]
    fn new(width: f64, length: f64, speed: f64) -> PyResult<Self> {
        Ok(Self {
            problem: orthoglide_3axis_rectangle(width, length, speed).map_err(error::placement)?,
        })
    }

    /// Number of free placement variables.
    #[getter]
    fn dimension(&self) -> usize {
        self.problem.variables().free().len()
    }

    /// Lower and upper bounds of the free variables (m, rad).
    #[getter]
    fn bounds<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        output::bounds(py, &self.problem.variables().decision_variables())
    }

    /// Number of constraints of (4.20): 4 per actuator.
    #[getter]
    fn constraint_count(&self) -> usize {
        4 * self.problem.actuator_count()
    }

    /// `Placement::evaluate_free` of every row of `population` (`(n, dimension)`): a dict
    /// with `objectives` `(n, 4)` = `[E_t, I_delta_f, I_f, tau_max]` (J, N, N, N m, all
    /// minimized, eq. 4.30, energy under the study's regeneration mode), `constraints`
    /// `(n, 12)` (normalized `g <= 0` of 4.20), `placement` `(n, 6)` = `(x, y, z, phi, theta,
    /// psi)` (m, rad), the masks `ok` (evaluated) and `feasible`, and `errors` (the Rust
    /// message for rows not evaluated, else None).
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        population: ArrayArg<'py>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let pop = input::rows(&population, Some(self.dimension()), "population")?;
        let problem = &self.problem;
        let reports = py.detach(|| {
            rows::map(pop.len(), |i| {
                problem.evaluate_free(pop.row(i)).map_err(|e| e.to_string())
            })
        });
        let (n, k) = (reports.len(), self.constraint_count());
        let mode = problem.regeneration();
        let mut objectives = Vec::with_capacity(n * OBJECTIVES);
        let mut constraints = Vec::with_capacity(n * k);
        let mut placement = Vec::with_capacity(n * 6);
        for r in &reports {
            match r {
                Ok(r) if r.constraints.len() == k => {
                    objectives.extend(r.objectives(mode));
                    constraints.extend(&r.constraints);
                    placement.extend(r.placement);
                }
                _ => {
                    objectives.extend([0.0; OBJECTIVES]);
                    constraints.extend(std::iter::repeat_n(0.0, k));
                    placement.extend([0.0; 6]);
                }
            }
        }
        let dict = PyDict::new(py);
        dict.set_item(
            "objectives",
            output::shaped(py, objectives, &[n, OBJECTIVES])?,
        )?;
        dict.set_item("constraints", output::shaped(py, constraints, &[n, k])?)?;
        dict.set_item("placement", output::shaped(py, placement, &[n, 6])?)?;
        let ok: Vec<bool> = reports.iter().map(Result::is_ok).collect();
        dict.set_item("ok", output::vec1(py, ok))?;
        let feasible: Vec<bool> = reports
            .iter()
            .map(|r| r.as_ref().is_ok_and(|r| r.is_feasible()))
            .collect();
        dict.set_item("feasible", output::vec1(py, feasible))?;
        let errors: Vec<Option<String>> =
            reports.iter().map(|r| r.as_ref().err().cloned()).collect();
        dict.set_item("errors", errors)?;
        Ok(dict)
    }
}
