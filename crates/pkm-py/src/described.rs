//! `pkm.DescribedFamily`: the dimensional synthesis of a described mechanism over named
//! parameters of its description (`pkm_design::described::DescribedFamily`), evaluated over a
//! population of designs or optimized by pkm-moo's NSGA-II.
//!
//! The objectives are the mass of the description's bodies (kg, minimized) and its worst
//! translational stiffness over the given poses (N/m, maximized, from the chain VJM of the
//! same description); the constraint `poses_reached` is the share of poses the design does
//! not reach in the working mode (`g <= 0`: every pose reached).

use std::path::PathBuf;

use numpy::PyArray1;
use pkm::design::described::{DescribedFamily as Family, DesignParameter};
use pkm::design::{DesignError, DesignFamily, Synthesis};
use pkm::kinematics::chain::MAX_DESCRIPTION_BYTES;
use pkm::kinematics::{ChainModel, MechanismDescription, WorkingMode};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::design::{self, ObjectiveTuple};
use crate::error;
use crate::input::{self, ArrayArg, Rows};
use crate::output;
use crate::rows;

/// The families the bindings dispatch to: descriptions of 2, 3 and 6 operational
/// coordinates.
#[derive(Clone, Debug)]
enum Dof {
    /// 2 operational coordinates.
    D2(Synthesis<Family<2>>),
    /// 3 operational coordinates.
    D3(Synthesis<Family<3>>),
    /// 6 operational coordinates.
    D6(Synthesis<Family<6>>),
}

/// `$body` with `$s` bound to the synthesis of `$dof`, whatever its number of coordinates.
macro_rules! dispatch {
    ($dof:expr, $s:ident => $body:expr) => {
        match $dof {
            Dof::D2($s) => $body,
            Dof::D3($s) => $body,
            Dof::D6($s) => $body,
        }
    };
}

/// The synthesis of the family of `model` over `parameters` at the rows of `poses` (`N`
/// columns, checked by the caller) in `mode`.
fn synthesis<const N: usize>(
    model: ChainModel,
    parameters: Vec<DesignParameter>,
    poses: &Rows,
    mode: WorkingMode,
) -> Result<Synthesis<Family<N>>, DesignError> {
    let poses = (0..poses.len()).map(|i| poses.vector::<N>(i)).collect();
    Ok(Synthesis::new(Family::new(model, parameters, poses, mode)?))
}

/// The design parameters, each a sequence `(name, lower, upper)` (a tuple or a list, as JSON
/// gives them), checked: finite bounds in order, each name once (whether the description has
/// them is the Rust family's check).
fn design_parameters(items: &[Bound<'_, PyAny>]) -> PyResult<Vec<DesignParameter>> {
    let parameters = items
        .iter()
        .enumerate()
        .map(|(i, item)| {
            let wrong = || {
                error::input(format!(
                    "parameters[{i}] must be (name, lower, upper): a str and two floats"
                ))
            };
            let parts: Vec<Bound<'_, PyAny>> = item.extract().map_err(|_| wrong())?;
            match parts.as_slice() {
                [name, lower, upper] => Ok((
                    name.extract::<String>().map_err(|_| wrong())?,
                    lower.extract::<f64>().map_err(|_| wrong())?,
                    upper.extract::<f64>().map_err(|_| wrong())?,
                )),
                _ => Err(wrong()),
            }
        })
        .collect::<PyResult<Vec<_>>>()?;
    for (i, (name, lower, upper)) in parameters.iter().enumerate() {
        let at = format!("parameters[{i}] ({name:?})");
        if !(lower.is_finite() && upper.is_finite()) {
            return Err(error::input(format!(
                "{at}: bounds ({lower}, {upper}) must be finite"
            )));
        }
        if lower > upper {
            return Err(error::input(format!(
                "{at}: lower bound {lower} above the upper bound {upper}"
            )));
        }
        if parameters[..i].iter().any(|(other, _, _)| other == name) {
            return Err(error::input(format!("{at}: given twice")));
        }
    }
    Ok(parameters
        .into_iter()
        .map(|(name, lower, upper)| DesignParameter { name, lower, upper })
        .collect())
}

/// The synthesis of a described mechanism over named parameters of its description
/// (`pkm_design::described::DescribedFamily`): `DescribedFamily(path, parameters, poses,
/// mode=0)` reads the TOML description file `path` (as `Mechanism.from_file`),
/// `DescribedFamily.from_toml(text, ...)` its text.
///
/// `parameters` is a list of `(name, lower, upper)` (tuples or lists): the design variables, named parameters of
/// the description with their bounds (in the parameter's unit, m or rad for lengths and
/// angles). `poses` is an `(n, dof)` array of the poses (the description's operational
/// coordinates, SI) at which a design is assessed in working mode `mode`. The objectives are
/// `mass` (kg, minimized: the lumped masses and beams of every body) and `k_t_min` (N/m,
/// maximized: the smallest translational stiffness over the reached poses, 0 if none is
/// reached); the constraint `poses_reached` is the share of unreached poses (`g <= 0`: all
/// reached).
///
/// Raises `KinematicsError` for an unreadable or invalid description, `InputError` for poses
/// of the wrong shape or not finite and for bounds that are not finite, inverted or given
/// twice, and `DesignError` with the Rust message for a parameter the description does not
/// have, bounds it rejects, a missing section (a body the stiffness cannot read), a mode it
/// does not have, or no parameter or pose.
#[pyclass(module = "pkm._pkm", frozen)]
#[derive(Clone, Debug)]
pub struct DescribedFamily {
    family: Dof,
    /// The file's path, or the description's name for a text.
    name: String,
    /// The design parameters.
    parameters: Vec<DesignParameter>,
    /// The description's values of the design parameters.
    values: Vec<f64>,
}

impl DescribedFamily {
    /// The family of the checked `model` (named `name` in its repr).
    fn from_model(
        model: ChainModel,
        name: String,
        parameters: &[Bound<'_, PyAny>],
        poses: &ArrayArg<'_>,
        mode: u32,
    ) -> PyResult<Self> {
        let parameters = design_parameters(parameters)?;
        // the description's values of the parameters (`None` if one is missing, which the
        // family refuses below)
        let values: Option<Vec<f64>> = parameters
            .iter()
            .map(|p| model.description().parameters.get(&p.name).copied())
            .collect();
        let dof = model.space().dof();
        if ![2, 3, 6].contains(&dof) {
            return Err(error::kinematics(format!(
                "{name}: {dof} operational coordinates; the Python bindings handle 2, 3 and 6"
            )));
        }
        let poses = input::rows(poses, Some(dof), "poses")?;
        let (mode, p) = (WorkingMode(mode), parameters.clone());
        let family = match dof {
            2 => synthesis(model, p, &poses, mode).map(Dof::D2),
            3 => synthesis(model, p, &poses, mode).map(Dof::D3),
            _ => synthesis(model, p, &poses, mode).map(Dof::D6),
        }
        .map_err(error::design)?;
        let values = values.ok_or_else(|| error::design("a design parameter is missing"))?;
        Ok(Self {
            family,
            name,
            parameters,
            values,
        })
    }

    /// The number of operational coordinates.
    fn dof_count(&self) -> usize {
        match &self.family {
            Dof::D2(_) => 2,
            Dof::D3(_) => 3,
            Dof::D6(_) => 6,
        }
    }

    /// The checked population.
    fn population(&self, population: &ArrayArg<'_>) -> PyResult<Rows> {
        input::rows(population, Some(self.parameters.len()), "population")
    }
}

#[pymethods]
impl DescribedFamily {
    #[new]
    #[pyo3(signature = (path, parameters, poses, mode = 0))]
    fn new(
        path: PathBuf,
        parameters: Vec<Bound<'_, PyAny>>,
        poses: ArrayArg<'_>,
        mode: u32,
    ) -> PyResult<Self> {
        let model = ChainModel::from_toml_file(&path).map_err(error::kinematics)?;
        Self::from_model(model, path.display().to_string(), &parameters, &poses, mode)
    }

    /// The family of the TOML description `text` (at most 1 MiB, as a file); the other
    /// arguments as the constructor's.
    #[staticmethod]
    #[pyo3(signature = (text, parameters, poses, mode = 0))]
    fn from_toml(
        text: &str,
        parameters: Vec<Bound<'_, PyAny>>,
        poses: ArrayArg<'_>,
        mode: u32,
    ) -> PyResult<Self> {
        if text.len() as u64 > MAX_DESCRIPTION_BYTES {
            return Err(error::kinematics(format!(
                "description text of {} bytes, larger than {MAX_DESCRIPTION_BYTES}: not a \
                 description",
                text.len()
            )));
        }
        let model = MechanismDescription::from_toml_str(text)
            .and_then(ChainModel::new)
            .map_err(error::kinematics)?;
        let name = model.description().name.clone();
        Self::from_model(model, name, &parameters, &poses, mode)
    }

    /// The description file's path, or the description's name for `from_toml`.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// Number of operational coordinates of the description (2, 3 or 6): the columns of
    /// `poses`.
    #[getter]
    fn dof(&self) -> usize {
        self.dof_count()
    }

    /// Number of design variables (one per design parameter).
    #[getter]
    fn dimension(&self) -> usize {
        self.parameters.len()
    }

    /// The names of the design parameters, in the order of a design's columns.
    #[getter]
    fn parameter_names(&self) -> Vec<String> {
        self.parameters.iter().map(|p| p.name.clone()).collect()
    }

    /// The values the description gives the design parameters (the shipped design), in the
    /// units of the parameters.
    #[getter]
    fn description_values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        output::vec1(py, self.values.clone())
    }

    /// Lower and upper bounds of the design variables (the parameters' units).
    #[getter]
    fn bounds<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        dispatch!(&self.family, s => output::bounds(py, &s.family().variables()))
    }

    /// The objectives as `(name, unit, sense)`: `("mass", "kg", "minimize")` and
    /// `("k_t_min", "N/m", "maximize")`.
    #[getter]
    fn objectives(&self) -> Vec<ObjectiveTuple> {
        dispatch!(&self.family, s => design::objective_tuples(s.family()))
    }

    /// The names of the normalized constraints `g <= 0`: `["poses_reached"]`.
    #[getter]
    fn constraint_names(&self) -> Vec<&'static str> {
        dispatch!(&self.family, s => s.family().constraint_names())
    }

    fn __repr__(&self) -> String {
        format!(
            "DescribedFamily({:?}, parameters={:?}, dof={})",
            self.name,
            self.parameter_names(),
            self.dof_count()
        )
    }

    /// The physical evaluation (`DescribedFamily::evaluate`) of every design of `population`
    /// (`(n, dimension)`, one column per design parameter): a dict with `objectives` `(n, 2)`
    /// (`mass` in kg, `k_t_min` in N/m over the reached poses), `unreached` `(n,)` (poses not
    /// reached), the mask `ok` (False: the row is zero, the design could not be evaluated)
    /// and `errors` (the Rust message or None). `strict=True` raises `DesignError` for the
    /// first design that could not be evaluated.
    #[pyo3(signature = (population, strict = false))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        population: ArrayArg<'py>,
        strict: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let pop = self.population(&population)?;
        let family = &self.family;
        let results = py.detach(|| {
            rows::map(
                pop.len(),
                |i| dispatch!(family, s => s.family().evaluate(pop.row(i))),
            )
        });
        if let (true, Some((row, e))) = (strict, rows::first_error(&results)) {
            return Err(error::at_row(row, e, error::design));
        }
        let n = results.len();
        let mut objectives = Vec::with_capacity(2 * n);
        let mut unreached = Vec::with_capacity(n);
        let mut ok = Vec::with_capacity(n);
        let mut errors = Vec::with_capacity(n);
        for r in &results {
            let (f, u) = r.as_ref().map_or(([0.0; 2], 0), |&(f, u)| (f, u as u64));
            objectives.extend(f);
            unreached.push(u);
            ok.push(r.is_ok());
            errors.push(r.as_ref().err().map(ToString::to_string));
        }
        let dict = PyDict::new(py);
        dict.set_item("objectives", output::shaped(py, objectives, &[n, 2])?)?;
        dict.set_item("unreached", output::vec1(py, unreached))?;
        dict.set_item("ok", output::vec1(py, ok))?;
        dict.set_item("errors", errors)?;
        Ok(dict)
    }

    /// The assessment the optimizers see (`Synthesis::assess`) of every design of
    /// `population`: a dict with `objectives` `(n, 2)` (kg, N/m), `constraints` `(n, 1)`
    /// (the share of unreached poses; `g <= 0` holds when all are reached), the masks
    /// `assessed` (False: both rows are zero) and `feasible`, and `infeasibility` (the Rust
    /// reason or violated constraint, or None). `strict=True` raises `DesignError` for the
    /// first design that could not be assessed.
    #[pyo3(signature = (population, strict = false))]
    fn assess<'py>(
        &self,
        py: Python<'py>,
        population: ArrayArg<'py>,
        strict: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let pop = self.population(&population)?;
        dispatch!(&self.family, s => design::assess(py, s, &pop, strict))
    }

    /// pkm-moo's NSGA-II on the family (`Synthesis::run_nsga2`): a scrambled Sobol initial
    /// population of `pop_size` designs, `generations` generations (the initial one
    /// included), i.e. `pop_size * generations` evaluations; the result depends only on
    /// `seed`, not on the number of threads or processes. A dict with the feasible
    /// non-dominated designs `front_x` `(k, dimension)`, their `front_objectives` `(k, 2)`
    /// (kg, N/m) and `front_constraints` `(k, 1)`, and the counts `n_evaluations`,
    /// `n_failed`. Raises `DesignError` for settings the optimizer refuses.
    #[pyo3(signature = (pop_size, generations, seed))]
    fn run_nsga2<'py>(
        &self,
        py: Python<'py>,
        pop_size: usize,
        generations: usize,
        seed: u64,
    ) -> PyResult<Bound<'py, PyDict>> {
        dispatch!(&self.family, s => design::run_nsga2(py, s, pop_size, generations, seed))
    }
}
