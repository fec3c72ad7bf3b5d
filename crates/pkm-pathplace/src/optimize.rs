//! Mono-objective (4.21) and multiobjective (4.22)/(4.30) path placement on `pkm-moo`.

use pkm_kinematics::{KinematicsError, ParameterError};
use pkm_moo::{
    Evaluation, EvaluationError, Limits, LocalOptimizer, LocalOptions, Nsga3, Problem, Run, Sense,
    Termination, Variable, das_dennis, decision::correlation_matrix,
};
#[cfg(feature = "parallel")]
use rayon::prelude::*;

use crate::error::{PathPlaceError, Result};
use crate::evaluate::{Placement, PlacementReport};

/// The four objectives of sec. 4.2.2, in the order of (4.30).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Objective {
    /// `E_t` (J), eqs. (4.11)-(4.12).
    Energy,
    /// `I_delta_f` (N), eqs. (4.13)-(4.15).
    ShakingVariation,
    /// `I_f` (N), eqs. (4.16)-(4.17).
    ShakingMax,
    /// `tau_max` (N m), eqs. (4.18)-(4.19).
    MaxTorque,
    /// Beyond the thesis (its future work, sec. 4.5): the largest condition number `kappa`
    /// of the inverse kinematic Jacobian along the path (eq. 2.3),
    /// `1 / PlacementReport::min_inverse_condition`, >= 1: the worst kinematic isotropy met.
    Conditioning,
    /// Beyond the thesis (sec. 4.5): the worst translational compliance along the path,
    /// `1 / PathStiffness::min_stiffness` (m/N), minimized to keep the machine stiff.
    Compliance,
    /// Beyond the thesis: the largest deflection of the tool point under the cutting load
    /// along the path, `PathStiffness::max_deflection` (m).
    Deflection,
}

impl Objective {
    /// The four objectives in the order of (4.30).
    pub const ALL: [Self; 4] = [
        Self::Energy,
        Self::ShakingVariation,
        Self::ShakingMax,
        Self::MaxTorque,
    ];

    /// Position in [`PlacementReport::objectives`] (4, 5 and 6 for
    /// [`Objective::Conditioning`], [`Objective::Compliance`] and [`Objective::Deflection`],
    /// which are not among the four of (4.30)).
    #[must_use]
    pub fn index(self) -> usize {
        match self {
            Self::Energy => 0,
            Self::ShakingVariation => 1,
            Self::ShakingMax => 2,
            Self::MaxTorque => 3,
            Self::Conditioning => 4,
            Self::Compliance => 5,
            Self::Deflection => 6,
        }
    }

    /// The objective's value in `report`, the energy under `mode` (J, N, N, N m, the
    /// dimensionless `kappa`, m/N or m; `+inf` at a singular posture).
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] for [`Objective::Conditioning`] when the report
    /// has no conditioning (see
    /// [`PlacementProblem::with_conditioning`](crate::PlacementProblem::with_conditioning)),
    /// and for [`Objective::Compliance`] and [`Objective::Deflection`] when it has no
    /// stiffness (see
    /// [`PlacementProblem::with_stiffness`](crate::PlacementProblem::with_stiffness)).
    pub fn value(self, report: &PlacementReport, mode: pkm_motors::Regeneration) -> Result<f64> {
        let missing = |name, reason| {
            PathPlaceError::Parameter(ParameterError {
                name,
                value: self.index() as f64,
                reason,
            })
        };
        match self {
            Self::Energy | Self::ShakingVariation | Self::ShakingMax | Self::MaxTorque => {
                Ok(report.objectives(mode)[self.index()])
            }
            Self::Conditioning => report.min_inverse_condition.map(|c| 1.0 / c).ok_or(missing(
                "objective Conditioning",
                "needs a problem with conditioning on (PlacementProblem::with_conditioning)",
            )),
            Self::Compliance | Self::Deflection => {
                let s = report.stiffness.ok_or(missing(
                    "objective Compliance/Deflection",
                    "needs a problem with a stiffness model (PlacementProblem::with_stiffness)",
                ))?;
                Ok(match self {
                    Self::Compliance => 1.0 / s.min_stiffness,
                    _ => s.max_deflection,
                })
            }
        }
    }
}

/// One objective of a placement problem as a `pkm-moo` [`Problem`] with the constraints of
/// (4.20), four per actuator (normalized, see [`PlacementReport::constraints`]).
#[derive(Clone, Copy, Debug)]
pub struct SingleObjective<'a, P: ?Sized> {
    problem: &'a P,
    objective: Objective,
    sense: Sense,
}

impl<'a, P: Placement + ?Sized> SingleObjective<'a, P> {
    /// `objective` of `problem`, in the direction `sense`.
    pub fn new(problem: &'a P, objective: Objective, sense: Sense) -> Self {
        Self {
            problem,
            objective,
            sense,
        }
    }
}

impl<P: Placement + ?Sized> Problem for SingleObjective<'_, P> {
    fn variables(&self) -> Vec<Variable> {
        self.problem.variables().decision_variables()
    }
    fn n_objectives(&self) -> usize {
        1
    }
    fn n_constraints(&self) -> usize {
        4 * self.problem.actuator_count()
    }
    fn evaluate(&self, x: &[f64]) -> std::result::Result<Evaluation, EvaluationError> {
        let r = self.problem.evaluate_free(x)?;
        let f = self.objective.value(&r, self.problem.regeneration())?;
        Ok(Evaluation::new(
            vec![self.sense.to_minimized(f)],
            r.constraints,
        ))
    }
}

/// The four objectives of (4.30) as a `pkm-moo` [`Problem`] with the constraints (4.20).
#[derive(Clone, Copy, Debug)]
pub struct FourObjectives<'a, P: ?Sized> {
    problem: &'a P,
}

impl<'a, P: Placement + ?Sized> FourObjectives<'a, P> {
    /// The four objectives of `problem`.
    pub fn new(problem: &'a P) -> Self {
        Self { problem }
    }
}

impl<P: Placement + ?Sized> Problem for FourObjectives<'_, P> {
    fn variables(&self) -> Vec<Variable> {
        self.problem.variables().decision_variables()
    }
    fn n_objectives(&self) -> usize {
        4
    }
    fn n_constraints(&self) -> usize {
        4 * self.problem.actuator_count()
    }
    fn evaluate(&self, x: &[f64]) -> std::result::Result<Evaluation, EvaluationError> {
        let r = self.problem.evaluate_free(x)?;
        Ok(Evaluation::new(
            r.objectives(self.problem.regeneration()).to_vec(),
            r.constraints,
        ))
    }
}

/// Outcome of a multi-start mono-objective placement (4.21).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MonoResult {
    /// The best feasible placement over all starts, re-evaluated; `None` when no start found
    /// a feasible one (the optimizer never returns an infeasible point as optimal).
    pub best: Option<PlacementReport>,
    /// The optimum (decision vector) of each start that found a feasible point.
    pub start_optima: Vec<Vec<f64>>,
    /// Number of starts.
    pub n_starts: usize,
    /// Largest distance (in the decision variables scaled to their unit box) from a start's
    /// optimum to the best one whose objective is within 1 % of the best:
    /// small means the starts converge to the same placement. `None` without a feasible
    /// optimum.
    pub spread: Option<f64>,
    /// Number of starts whose optimum value is within 1 % of the best.
    pub n_agreeing: usize,
    /// Evaluations spent.
    pub n_evaluations: usize,
}

/// Mono-objective placement (4.21): the constrained local optimizer of `pkm-moo`
/// (augmented-Lagrangian Nelder-Mead, the role of `fmincon`) from `n_starts` Sobol' starts.
///
/// Before any start is drawn, the `n_starts * options.max_evaluations` placements and the
/// memory of the starts and their runs (a decision vector each, twice) are checked against
/// the problem's [`resource_limits`](Placement::resource_limits).
///
/// # Errors
/// [`PathPlaceError::Moo`] for bad options; [`PathPlaceError::Kinematics`] with
/// [`KinematicsError::OverBudget`] beyond the limits; [`PathPlaceError`] from the
/// re-evaluation.
pub fn place_mono<P: Placement + ?Sized>(
    problem: &P,
    objective: Objective,
    sense: Sense,
    n_starts: usize,
    options: LocalOptions,
    seed: u64,
) -> Result<MonoResult> {
    let limits = problem.resource_limits();
    let starts = n_starts as f64;
    limits.check_work(
        "placements of the multi-start search",
        starts * options.max_evaluations as f64,
    )?;
    limits.check_memory(
        "starts of the multi-start search (bytes)",
        2.0 * starts * decision_vector_bytes(problem.variables().free().len()),
    )?;
    let single = SingleObjective::new(problem, objective, sense);
    let (best, runs) = LocalOptimizer::new(options)?.multi_start(&single, n_starts, &[], seed)?;
    let vars = single.variables();
    let scaled = |x: &[f64]| -> Vec<f64> {
        x.iter()
            .zip(&vars)
            .map(|(v, b)| (v - b.lower) / (b.upper - b.lower).max(f64::MIN_POSITIVE))
            .collect()
    };
    let start_optima: Vec<(Vec<f64>, f64)> = runs
        .iter()
        .filter_map(|r| r.optimum.as_ref().map(|o| (o.x.clone(), o.f[0])))
        .collect();
    let (report, spread, n_agreeing) = match &best.optimum {
        Some(o) => {
            let b = scaled(&o.x);
            let close: Vec<&(Vec<f64>, f64)> = start_optima
                .iter()
                .filter(|(_, f)| (f - o.f[0]).abs() <= 0.01 * o.f[0].abs())
                .collect();
            let spread = close
                .iter()
                .map(|(x, _)| {
                    scaled(x)
                        .iter()
                        .zip(&b)
                        .map(|(a, c)| (a - c).powi(2))
                        .sum::<f64>()
                        .sqrt()
                })
                .fold(0.0, f64::max);
            (
                Some(problem.evaluate_free(&o.x)?),
                Some(spread),
                close.len(),
            )
        }
        None => (None, None, 0),
    };
    Ok(MonoResult {
        best: report,
        start_optima: start_optima.into_iter().map(|(x, _)| x).collect(),
        n_starts,
        spread,
        n_agreeing,
        n_evaluations: best.n_evaluations,
    })
}

/// The smallest and largest value of one objective over a Pareto set, with the placements:
/// one row pair of Table 4.6.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Extremes {
    /// The objective.
    pub objective: Objective,
    /// Placement `(x, y, z, phi, theta, psi)` and value at the minimum.
    pub min: ([f64; 6], f64),
    /// Placement and value at the maximum.
    pub max: ([f64; 6], f64),
}

impl Extremes {
    /// `%Delta = (max - min) / max * 100` of Table 4.6.
    #[must_use]
    pub fn percent_variation(&self) -> f64 {
        100.0 * (self.max.1 - self.min.1) / self.max.1
    }
}

/// Outcome of the multiobjective placement (4.30).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MultiResult {
    /// The feasible non-dominated placements.
    pub front: Vec<PlacementReport>,
    /// Table 4.6: extremes of each objective over the front (empty if the front is).
    pub table: Vec<Extremes>,
    /// Pearson correlation matrix (fig. 4.22) of the columns `E_t, I_delta_f, I_f, tau_max`
    /// then the free variables, over the front.
    pub correlation: Vec<Vec<f64>>,
    /// Evaluations spent.
    pub n_evaluations: usize,
    /// Evaluations that failed (placements out of reach).
    pub n_failed: usize,
}

/// The optimizer's limits of `problem`: its [`resource_limits`](Placement::resource_limits),
/// with the errors saying where they are raised.
fn moo_limits<P: Placement + ?Sized>(problem: &P) -> Limits {
    let limits = problem.resource_limits();
    Limits::new(
        limits.max_memory_bytes as f64,
        limits.max_work as f64,
        pkm_kinematics::budget::RAISE,
    )
}

/// The termination of [`place_multi`]: `evaluations` evaluations.
fn multi_termination(evaluations: usize) -> Termination {
    Termination::generations(usize::MAX).or_evaluations(evaluations)
}

/// Checks the setup of [`place_multi`] against the problem's
/// [`resource_limits`](Placement::resource_limits) without evaluating anything: the memory
/// of the populations of `pop_size` and the `evaluations`, so that a study can refuse them
/// before its other stages run.
///
/// # Errors
/// [`PathPlaceError::Moo`] with [`MooError::Budget`](pkm_moo::MooError::Budget) beyond the
/// limits, or for a zero population.
pub fn check_multi<P: Placement + ?Sized>(
    problem: &P,
    pop_size: usize,
    evaluations: usize,
) -> Result<()> {
    let four = FourObjectives::new(problem);
    let limits = moo_limits(problem);
    let n_values = four.variables().len() + four.n_objectives() + four.n_constraints();
    limits.check_memory(pop_size, n_values)?;
    limits.check_work(&multi_termination(evaluations), pop_size)?;
    Ok(())
}

/// Multiobjective placement (4.30) with NSGA-III (Das-Dennis directions, 4 objectives, 5
/// partitions: 56 directions) and a population of `pop_size`, for `evaluations` evaluations
/// (Table 4.5: 4000). The run is held to the problem's
/// [`resource_limits`](Placement::resource_limits) ([`check_multi`]): a population or a
/// number of evaluations beyond them is refused before anything is evaluated.
///
/// # Errors
/// [`PathPlaceError::Moo`] for bad settings (among them
/// [`MooError::Budget`](pkm_moo::MooError::Budget) beyond the limits); [`PathPlaceError`]
/// from the re-evaluation.
pub fn place_multi<P: Placement + ?Sized>(
    problem: &P,
    pop_size: usize,
    evaluations: usize,
    seed: u64,
) -> Result<MultiResult> {
    let four = FourObjectives::new(problem);
    let algorithm = Nsga3::new(das_dennis(4, 5)?, pop_size)?;
    let res = Run::start_with_limits(&four, algorithm, seed, moo_limits(problem))?
        .run_until(&multi_termination(evaluations), |_| {})?;
    let front = res
        .front
        .iter()
        .map(|i| problem.evaluate_free(&i.x))
        .collect::<Result<Vec<_>>>()?;
    let mode = problem.regeneration();
    let table =
        if front.is_empty() {
            Vec::new()
        } else {
            Objective::ALL
                .iter()
                .map(|&objective| {
                    let k = objective.index();
                    let value = |r: &PlacementReport| r.objectives(mode)[k];
                    let pick =
                        |better: fn(f64, f64) -> bool| {
                            front.iter().fold(&front[0], |b, r| {
                                if better(value(r), value(b)) { r } else { b }
                            })
                        };
                    let (lo, hi) = (pick(|a, b| a < b), pick(|a, b| a > b));
                    Extremes {
                        objective,
                        min: (lo.placement, value(lo)),
                        max: (hi.placement, value(hi)),
                    }
                })
                .collect()
        };
    let correlation = if front.len() < 2 {
        Vec::new()
    } else {
        let free = problem.variables().free().to_vec();
        let rows: Vec<Vec<f64>> = front
            .iter()
            .map(|r| {
                let mut row = r.objectives(mode).to_vec();
                row.extend(free.iter().map(|&k| r.placement[k]));
                row
            })
            .collect();
        correlation_matrix(&rows)?
    };
    Ok(MultiResult {
        front,
        table,
        correlation,
        n_evaluations: res.n_evaluations,
        n_failed: res.n_failed,
    })
}

/// The point count of the grid [`scan`] would evaluate, after the checks it makes before
/// allocating anything: `counts` matches the free variables, no count is zero, the point
/// count (an overflowing product is refused) within the work of the problem's
/// [`resource_limits`](Placement::resource_limits) and its memory (a decision vector and a
/// report per point) within their memory. A study calls it up front, before its other
/// stages, for the scans it will make.
///
/// # Errors
/// Those of [`scan`].
pub fn check_scan<P: Placement + ?Sized>(problem: &P, counts: &[usize]) -> Result<usize> {
    let vars = problem.variables().decision_variables();
    if counts.len() != vars.len() {
        return Err(PathPlaceError::DimensionMismatch {
            what: "scan counts",
            expected: vars.len(),
            found: counts.len(),
        });
    }
    if let Some(&c) = counts.iter().find(|&&c| c == 0) {
        return Err(PathPlaceError::Parameter(ParameterError {
            name: "scan count",
            value: c as f64,
            reason: "must be >= 1",
        }));
    }
    let limits = problem.resource_limits();
    let over = || KinematicsError::OverBudget {
        what: "placements of the scan",
        estimate: counts.iter().map(|&c| c as f64).product(),
        limit: limits.max_work,
        raise: pkm_kinematics::budget::RAISE,
    };
    let total = counts
        .iter()
        .try_fold(1usize, |n, &c| n.checked_mul(c))
        .ok_or_else(over)?;
    limits.check_work("placements of the scan", total as f64)?;
    let per_point =
        2.0 * decision_vector_bytes(vars.len()) + report_bytes(problem.actuator_count());
    limits.check_memory("scan results (bytes)", total as f64 * per_point)?;
    Ok(total)
}

/// Placements on a regular grid of the free variables, `counts[k]` points (>= 1; 1 takes the
/// midpoint) along the `k`-th free variable, the first one varying slowest: the dense scans
/// behind figs. 4.13-4.16. Each entry is the decision vector and the report, or the error
/// when the placement cannot be evaluated (out of reach). Runs in parallel (rayon).
///
/// The grid's size is checked before anything is allocated: its point count (an
/// overflowing product is refused) against the work of the problem's
/// [`resource_limits`](Placement::resource_limits), and its memory (a decision vector and a
/// report per point) against their memory.
///
/// # Errors
/// [`PathPlaceError::DimensionMismatch`] when `counts` does not match the free variables,
/// [`PathPlaceError::Parameter`] for a zero count, [`PathPlaceError::Kinematics`] with
/// [`KinematicsError::OverBudget`] beyond the limits (raise them with
/// [`PlacementProblem::with_resource_limits`](crate::PlacementProblem::with_resource_limits)).
pub fn scan<P: Placement + ?Sized>(
    problem: &P,
    counts: &[usize],
) -> Result<Vec<(Vec<f64>, Result<PlacementReport>)>> {
    let total = check_scan(problem, counts)?;
    let vars = problem.variables().decision_variables();
    let axes: Vec<Vec<f64>> = vars
        .iter()
        .zip(counts)
        .map(|(v, &c)| {
            if c == 1 {
                vec![0.5 * (v.lower + v.upper)]
            } else {
                (0..c)
                    .map(|k| v.lower + (v.upper - v.lower) * k as f64 / (c - 1) as f64)
                    .collect()
            }
        })
        .collect();
    let points: Vec<Vec<f64>> = (0..total)
        .map(|mut index| {
            let mut x = vec![0.0; axes.len()];
            for (k, axis) in axes.iter().enumerate().rev() {
                x[k] = axis[index % axis.len()];
                index /= axis.len();
            }
            x
        })
        .collect();
    // in parallel with the `parallel` feature; the order of the points either way
    #[cfg(feature = "parallel")]
    let points = points.into_par_iter();
    #[cfg(not(feature = "parallel"))]
    let points = points.into_iter();
    Ok(points
        .map(|x| {
            let report = problem.evaluate_free(&x);
            (x, report)
        })
        .collect())
}

/// Bytes of a decision vector of `n` values on the heap, with its header.
fn decision_vector_bytes(n: usize) -> f64 {
    (std::mem::size_of::<Vec<f64>>() + 8 * n) as f64
}

/// Bytes of a [`PlacementReport`] of `n` actuators (with its `Result`), with its vectors:
/// per actuator an energy breakdown, a joint range, a peak rate and torque and four
/// constraints (the violations are few and not counted).
fn report_bytes(n: usize) -> f64 {
    let per_actuator = std::mem::size_of::<pkm_motors::EnergyBreakdown>() + 16 + 8 + 8 + 4 * 8;
    (std::mem::size_of::<Result<PlacementReport>>() + n * per_actuator) as f64
}
