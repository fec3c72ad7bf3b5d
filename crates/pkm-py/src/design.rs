//! `pkm.Prr3Study`: the 3-PRR dimensional synthesis study (thesis sec. 2.5, problem 2.55)
//! evaluated over a population of designs, and the parts of a design binding that do not
//! depend on the family (objectives, NSGA-II run, assessment), shared with
//! [`crate::described`].

use numpy::PyArray1;
use pkm::design::{DesignFamily, Prr3Study as Study, Prr3StudyParams, Synthesis};
use pkm::moo::Sense;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error;
use crate::input::{self, ArrayArg, Rows};
use crate::output;
use crate::rows;

/// The 3-PRR study (2.55) with its parameters: the defaults of `Prr3StudyParams`
/// (Table 2.2 bounds, the thesis' objectives `m_t` (kg, minimized) and `R_w` (m, maximized),
/// steel, the accuracy thresholds of sec. 2.5.5), or those of `params_json`: a JSON object
/// whose keys replace the default parameters' (the serde form of `Prr3StudyParams`).
///
/// A population is an `(n, d)` array of designs `[R, r, L_b, r_j, r_p]` (m), `d = 5`, or
/// `d = 6` with the working mode as a variable. Every design gets a row: an infeasible or
/// unassessable one is described by the masks and `infeasibility`, never by an exception.
#[pyclass(module = "pkm._pkm", frozen)]
#[derive(Clone, Debug)]
pub struct Prr3Study {
    synthesis: Synthesis<Study>,
}

impl Prr3Study {
    /// The checked population.
    fn population(&self, population: &ArrayArg<'_>) -> PyResult<Rows> {
        let dim = self.synthesis.family().dimension();
        input::rows(population, Some(dim), "population")
    }
}

/// `values` (all rows of equal `width`, or empty) as an `(n, width)` array, empty rows zero.
pub(crate) fn table<'py>(
    py: Python<'py>,
    rows: &[&[f64]],
    width: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let values = rows
        .iter()
        .flat_map(|r| {
            let fill = if r.len() == width {
                r.to_vec()
            } else {
                vec![0.0; width]
            };
            fill.into_iter()
        })
        .collect();
    output::shaped(py, values, &[rows.len(), width])
}

#[pymethods]
impl Prr3Study {
    #[new]
    #[pyo3(signature = (params_json = None))]
    fn new(params_json: Option<&str>) -> PyResult<Self> {
        let mut params = serde_json::to_value(Prr3StudyParams::default()).map_err(error::design)?;
        if let Some(text) = params_json {
            let overrides: serde_json::Value = serde_json::from_str(text)
                .map_err(|e| error::design(format!("params_json: {e}")))?;
            let serde_json::Value::Object(overrides) = overrides else {
                return Err(error::design("params_json must be a JSON object"));
            };
            if let serde_json::Value::Object(map) = &mut params {
                map.extend(overrides);
            }
        }
        let params: Prr3StudyParams = serde_json::from_value(params)
            .map_err(|e| error::design(format!("params_json: {e}")))?;
        let study = Study::new(params).map_err(error::design)?;
        Ok(Self {
            synthesis: Synthesis::new(study),
        })
    }

    /// Number of design variables (5, or 6 with the working mode).
    #[getter]
    fn dimension(&self) -> usize {
        self.synthesis.family().dimension()
    }

    /// Lower and upper bounds of the design variables (m; the mode is an integer in 0..=7).
    #[getter]
    fn bounds<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        output::bounds(py, &self.synthesis.family().variables())
    }

    /// The objectives as `(name, unit, sense)` with sense `"minimize"` or `"maximize"`.
    #[getter]
    fn objectives(&self) -> Vec<ObjectiveTuple> {
        objective_tuples(self.synthesis.family())
    }

    /// The names of the normalized constraints `g <= 0`.
    #[getter]
    fn constraint_names(&self) -> Vec<&'static str> {
        self.synthesis.family().constraint_names()
    }

    /// pkm-moo's NSGA-II on the study (`Synthesis::run_nsga2`): a scrambled Sobol initial
    /// population of `pop_size` designs, `generations` generations (the initial one
    /// included), i.e. `pop_size * generations` evaluations; the result depends only on
    /// `seed`, not on the number of threads. A dict with the feasible non-dominated designs
    /// `front_x` `(k, d)` (m), their physical `front_objectives` `(k, m)` and
    /// `front_constraints` `(k, c)`, and the counts `n_evaluations`, `n_failed`. Raises
    /// `DesignError` for settings the optimizer refuses (e.g. beyond the study's limits).
    #[pyo3(signature = (pop_size, generations, seed))]
    fn run_nsga2<'py>(
        &self,
        py: Python<'py>,
        pop_size: usize,
        generations: usize,
        seed: u64,
    ) -> PyResult<Bound<'py, PyDict>> {
        run_nsga2(py, &self.synthesis, pop_size, generations, seed)
    }

    /// The physical evaluation (`Prr3Study::evaluate`) of every design of `population`: a
    /// dict of `(n,)` arrays `moving_mass` (kg, `m_t`, eq. 2.45-2.46), `workspace_radius`
    /// (m, `R_w`), `poses_evaluated`, the masks `has_mass`, `has_workspace` (the value is
    /// zero where the mask is False) and `feasible`, `home` `(n, 3)` (m, m, rad; zero where
    /// `has_workspace` is False), `constraints` `(n, k)` (g1-g6, g7 with interference, at the
    /// home posture; zero rows where none were computed) and `infeasibility` (a list of the
    /// Rust reason or None).
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        population: ArrayArg<'py>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let pop = self.population(&population)?;
        let study = self.synthesis.family();
        let evals = py.detach(|| rows::map(pop.len(), |i| study.evaluate(pop.row(i))));
        let width = study.constraint_names().len();
        let dict = PyDict::new(py);
        let opt = |f: fn(&pkm::design::Prr3Evaluation) -> Option<f64>| {
            evals
                .iter()
                .map(|e| f(e).unwrap_or(0.0))
                .collect::<Vec<_>>()
        };
        dict.set_item("moving_mass", output::vec1(py, opt(|e| e.moving_mass)))?;
        dict.set_item(
            "has_mass",
            output::vec1(py, evals.iter().map(|e| e.moving_mass.is_some()).collect()),
        )?;
        dict.set_item(
            "workspace_radius",
            output::vec1(py, opt(|e| e.workspace_radius)),
        )?;
        dict.set_item(
            "has_workspace",
            output::vec1(
                py,
                evals.iter().map(|e| e.workspace_radius.is_some()).collect(),
            ),
        )?;
        let homes: Vec<Option<[f64; 3]>> = evals.iter().map(|e| e.home).collect();
        dict.set_item(
            "home",
            output::shaped(py, output::flatten(&homes), &[evals.len(), 3])?,
        )?;
        let constraints: Vec<&[f64]> = evals.iter().map(|e| e.constraints.as_slice()).collect();
        dict.set_item("constraints", table(py, &constraints, width)?)?;
        dict.set_item(
            "feasible",
            output::vec1(py, evals.iter().map(|e| e.is_feasible()).collect()),
        )?;
        dict.set_item(
            "poses_evaluated",
            output::vec1(py, evals.iter().map(|e| e.poses_evaluated as u64).collect()),
        )?;
        let reasons: Vec<Option<String>> = evals
            .iter()
            .map(|e| e.infeasibility.as_ref().map(ToString::to_string))
            .collect();
        dict.set_item("infeasibility", reasons)?;
        Ok(dict)
    }

    /// The assessment the optimizers see (`Synthesis::assess`) of every design of
    /// `population`: a dict with `objectives` `(n, m)` (physical values in the units of
    /// `objectives`), `constraints` `(n, k)` (normalized, `g <= 0` holds), the masks
    /// `assessed` (False: both rows are zero, the design could not be assessed) and
    /// `feasible`, and `infeasibility` (the Rust reason or violated constraint, or None).
    /// `strict=True` raises `DesignError` for the first design that could not be assessed.
    #[pyo3(signature = (population, strict = false))]
    fn assess<'py>(
        &self,
        py: Python<'py>,
        population: ArrayArg<'py>,
        strict: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let pop = self.population(&population)?;
        assess(py, &self.synthesis, &pop, strict)
    }
}

/// An objective as Python sees it: `(name, unit, "minimize" | "maximize")`.
pub(crate) type ObjectiveTuple = (&'static str, &'static str, &'static str);

/// The objectives of `family` as [`ObjectiveTuple`]s.
pub(crate) fn objective_tuples<F: DesignFamily>(family: &F) -> Vec<ObjectiveTuple> {
    family
        .objectives()
        .iter()
        .map(|o| {
            let sense = match o.sense {
                Sense::Minimize => "minimize",
                Sense::Maximize => "maximize",
            };
            (o.name, o.unit, sense)
        })
        .collect()
}

/// `Synthesis::run_nsga2` of `synthesis` with the GIL released, as the dict of the
/// bindings' `run_nsga2`: `front_x` `(k, d)`, `front_objectives` `(k, m)` (physical),
/// `front_constraints` `(k, c)`, `n_evaluations`, `n_failed`.
///
/// # Errors
/// `DesignError` with the Rust message for settings the optimizer refuses.
pub(crate) fn run_nsga2<'py, F: DesignFamily>(
    py: Python<'py>,
    synthesis: &Synthesis<F>,
    pop_size: usize,
    generations: usize,
    seed: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let result = py
        .detach(|| synthesis.run_nsga2(pop_size, generations, seed))
        .map_err(error::design)?;
    let family = synthesis.family();
    let (d, m, c) = (
        family.variables().len(),
        family.objectives().len(),
        family.constraint_names().len(),
    );
    let front = &result.front;
    let x: Vec<&[f64]> = front.iter().map(|r| r.x.as_slice()).collect();
    let f: Vec<&[f64]> = front.iter().map(|r| r.objectives.as_slice()).collect();
    let g: Vec<&[f64]> = front.iter().map(|r| r.constraints.as_slice()).collect();
    let dict = PyDict::new(py);
    dict.set_item("front_x", table(py, &x, d)?)?;
    dict.set_item("front_objectives", table(py, &f, m)?)?;
    dict.set_item("front_constraints", table(py, &g, c)?)?;
    dict.set_item("n_evaluations", result.optimization.n_evaluations)?;
    dict.set_item("n_failed", result.optimization.n_failed)?;
    Ok(dict)
}

/// `Synthesis::assess` of every row of `pop` with the GIL released, as the dict of the
/// bindings' `assess`: `objectives` `(n, m)`, `constraints` `(n, k)`, the masks `assessed`
/// and `feasible`, and `infeasibility`.
///
/// # Errors
/// With `strict`, `DesignError` for the first row that could not be assessed, prefixed by
/// its row.
pub(crate) fn assess<'py, F: DesignFamily>(
    py: Python<'py>,
    synthesis: &Synthesis<F>,
    pop: &Rows,
    strict: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let records = py.detach(|| rows::map(pop.len(), |i| synthesis.assess(pop.row(i))));
    if strict {
        if let Some((row, r)) = records
            .iter()
            .enumerate()
            .find(|(_, r)| r.objectives.is_empty())
        {
            let reason = r.infeasibility.as_deref().unwrap_or("design not assessed");
            return Err(error::at_row(row, reason, error::design));
        }
    }
    let family = synthesis.family();
    let (m, k) = (family.objectives().len(), family.constraint_names().len());
    let dict = PyDict::new(py);
    let objectives: Vec<&[f64]> = records.iter().map(|r| r.objectives.as_slice()).collect();
    let constraints: Vec<&[f64]> = records.iter().map(|r| r.constraints.as_slice()).collect();
    dict.set_item("objectives", table(py, &objectives, m)?)?;
    dict.set_item("constraints", table(py, &constraints, k)?)?;
    dict.set_item(
        "assessed",
        output::vec1(
            py,
            records.iter().map(|r| !r.objectives.is_empty()).collect(),
        ),
    )?;
    dict.set_item(
        "feasible",
        output::vec1(py, records.iter().map(|r| r.feasible).collect()),
    )?;
    let reasons: Vec<Option<String>> = records.iter().map(|r| r.infeasibility.clone()).collect();
    dict.set_item("infeasibility", reasons)?;
    Ok(dict)
}
