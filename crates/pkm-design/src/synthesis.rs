//! The generic dimensional-synthesis problem: a design family maps a design vector to its
//! physical objectives and normalized constraints, and [`Synthesis`] presents it to the
//! optimizers of `pkm-moo` while keeping the physical values.

use pkm_moo::{
    Evaluation, EvaluationError, Individual, Limits, Nsga2, OptimizationResult, Problem, Run,
    Sampling, Sense, Termination, Variable,
};

use pkm_kinematics::ResourceLimits;

use crate::error::Result;

/// Name, unit and sense of an objective.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ObjectiveSpec {
    /// Short name, e.g. `"m_t"`.
    pub name: &'static str,
    /// SI unit, e.g. `"kg"`.
    pub unit: &'static str,
    /// Minimized or maximized.
    pub sense: Sense,
}

/// What a design family says about one design vector.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Assessment {
    /// Physical objective values, in the order of [`DesignFamily::objectives`]; empty when
    /// the design could not be assessed at all (see `infeasibility`).
    pub objectives: Vec<f64>,
    /// Normalized constraint values `g <= 0`, in the order of
    /// [`DesignFamily::constraint_names`]; empty when `objectives` is.
    pub constraints: Vec<f64>,
    /// Why the design is infeasible, if it is.
    pub infeasibility: Option<String>,
}

/// A family of designs (one mechanism type with its models): the interface a synthesis
/// problem needs. Implementations must be pure functions of the design vector.
pub trait DesignFamily: Sync {
    /// The design variables (bounds and kinds).
    fn variables(&self) -> Vec<Variable>;
    /// The objectives.
    fn objectives(&self) -> Vec<ObjectiveSpec>;
    /// The names of the constraints `g_j <= 0`.
    fn constraint_names(&self) -> Vec<&'static str>;
    /// Assesses the design `x`. Never panics and never returns a NaN: an unusable design is
    /// an [`Assessment`] with `infeasibility` set.
    fn assess(&self, x: &[f64]) -> Assessment;
    /// The memory and evaluations a synthesis of the family may spend (default
    /// [`ResourceLimits::default`]): [`Synthesis::run_nsga2`] checks its population and
    /// generations against them before evaluating anything.
    fn resource_limits(&self) -> ResourceLimits {
        ResourceLimits::default()
    }
}

/// One design of a run with its physical values, ready for export.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DesignRecord {
    /// Design vector.
    pub x: Vec<f64>,
    /// Physical objective values (empty if the design could not be assessed).
    pub objectives: Vec<f64>,
    /// Normalized constraint values `g <= 0` (empty if the design could not be assessed).
    pub constraints: Vec<f64>,
    /// Whether every constraint holds.
    pub feasible: bool,
    /// Why the design is infeasible, if it is.
    pub infeasibility: Option<String>,
}

/// The result of a synthesis run: the optimizer's result and the physical records of its
/// final population and front.
#[derive(Clone, Debug)]
pub struct SynthesisResult {
    /// What the optimizer returned (minimized values).
    pub optimization: OptimizationResult,
    /// The feasible non-dominated designs, with physical objective values.
    pub front: Vec<DesignRecord>,
    /// The final population, with physical objective values.
    pub population: Vec<DesignRecord>,
}

/// A dimensional-synthesis problem over a [`DesignFamily`]; implements [`Problem`] with
/// maximized objectives negated.
#[derive(Clone, Debug)]
pub struct Synthesis<F> {
    family: F,
    senses: Vec<Sense>,
}

impl<F: DesignFamily> Synthesis<F> {
    /// The synthesis problem of `family`.
    pub fn new(family: F) -> Self {
        let senses = family.objectives().iter().map(|o| o.sense).collect();
        Self { family, senses }
    }

    /// The design family.
    pub fn family(&self) -> &F {
        &self.family
    }

    /// The physical record of an evaluated individual.
    #[must_use]
    pub fn record(&self, individual: &Individual) -> DesignRecord {
        let assessed = individual.failure.is_none();
        DesignRecord {
            x: individual.x.clone(),
            objectives: if assessed {
                individual
                    .f
                    .iter()
                    .zip(&self.senses)
                    .map(|(&f, s)| s.to_physical(f))
                    .collect()
            } else {
                Vec::new()
            },
            constraints: if assessed {
                individual.g.clone()
            } else {
                Vec::new()
            },
            feasible: individual.is_feasible(),
            infeasibility: individual
                .failure
                .clone()
                .or_else(|| self.violated(&individual.g)),
        }
    }

    /// The most violated constraint of `g`, named, if any is violated.
    fn violated(&self, g: &[f64]) -> Option<String> {
        let names = self.family.constraint_names();
        g.iter()
            .zip(names)
            .filter(|(v, _)| **v > 0.0)
            .max_by(|a, b| a.0.total_cmp(b.0))
            .map(|(v, name)| format!("constraint {name} violated (g = {v:.3e})"))
    }

    /// The physical record of the design `x`, assessed directly.
    #[must_use]
    pub fn assess(&self, x: &[f64]) -> DesignRecord {
        let a = self.family.assess(x);
        DesignRecord {
            x: x.to_vec(),
            feasible: a.infeasibility.is_none()
                && !a.constraints.is_empty()
                && a.constraints.iter().all(|&g| g <= 0.0),
            infeasibility: a.infeasibility.or_else(|| self.violated(&a.constraints)),
            objectives: a.objectives,
            constraints: a.constraints,
        }
    }

    /// Runs NSGA-II with a scrambled Sobol initial population of `pop_size` designs for
    /// `generations` generations (the initial one included), i.e. `pop_size * generations`
    /// evaluations: 30 x 200 = 6000 is the thesis' budget (Table 2.3). The result depends
    /// only on `seed`, not on the number of threads.
    ///
    /// # Errors
    /// [`DesignError::Moo`](crate::DesignError::Moo) if the optimizer rejects its settings,
    /// among them [`MooError::Budget`](pkm_moo::MooError::Budget) for a population or a number
    /// of generations beyond the family's
    /// [`resource_limits`](DesignFamily::resource_limits).
    pub fn run_nsga2(
        &self,
        pop_size: usize,
        generations: usize,
        seed: u64,
    ) -> Result<SynthesisResult> {
        self.run_nsga2_observed(pop_size, generations, seed, &mut |_, _| {})
    }

    /// [`Synthesis::run_nsga2`] calling `observer(generation, evaluations)` after the initial
    /// population and after every generation (e.g. for a progress bar); `generation` counts
    /// from 1 up to `generations`.
    ///
    /// # Errors
    /// Those of [`Synthesis::run_nsga2`].
    pub fn run_nsga2_observed(
        &self,
        pop_size: usize,
        generations: usize,
        seed: u64,
        observer: &mut dyn FnMut(usize, usize),
    ) -> Result<SynthesisResult> {
        let algorithm = Nsga2::new(pop_size)?.with_sampling(Sampling::Sobol);
        let limits = self.family.resource_limits();
        let limits = Limits::new(
            limits.max_memory_bytes as f64,
            limits.max_work as f64,
            pkm_kinematics::budget::RAISE,
        );
        let termination = Termination::generations(generations);
        limits.check_work(&termination, pop_size)?;
        let mut run = Run::start_with_limits(self, algorithm, seed, limits)?;
        run.step();
        observer(run.generation(), run.n_evaluations());
        let optimization = run.run_until(&termination, |r| {
            observer(r.generation(), r.n_evaluations());
        })?;
        let front = optimization.front.iter().map(|i| self.record(i)).collect();
        let population = optimization
            .population
            .iter()
            .map(|i| self.record(i))
            .collect();
        Ok(SynthesisResult {
            optimization,
            front,
            population,
        })
    }
}

/// An [`Assessment`] that could not produce values, as an optimizer error.
#[derive(Debug)]
struct Unassessed(String);

impl std::fmt::Display for Unassessed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Unassessed {}

impl<F: DesignFamily> Problem for Synthesis<F> {
    fn variables(&self) -> Vec<Variable> {
        self.family.variables()
    }

    fn n_objectives(&self) -> usize {
        self.senses.len()
    }

    fn n_constraints(&self) -> usize {
        self.family.constraint_names().len()
    }

    /// Infeasible designs that have values (e.g. violating the assembly condition) are
    /// returned with positive constraints, so the optimizer sees how far they are from
    /// feasibility; designs without values become failed individuals with the reason.
    fn evaluate(&self, x: &[f64]) -> std::result::Result<Evaluation, EvaluationError> {
        let a = self.family.assess(x);
        if a.objectives.is_empty() {
            let reason = a
                .infeasibility
                .unwrap_or_else(|| "design not assessed".to_string());
            return Err(Box::new(Unassessed(reason)));
        }
        let objectives = a
            .objectives
            .iter()
            .zip(&self.senses)
            .map(|(&v, s)| s.to_minimized(v))
            .collect();
        Ok(Evaluation::new(objectives, a.constraints))
    }
}
