//! Fuzz of pkm-moo: the algorithms' and operators' constructors, `minimize` on tiny
//! budgets over a problem with adversarial bounds and objective values, terminations, the
//! local optimizer, reference directions, indicators, non-dominated sorting and the decision
//! aids. Each call: no panic, no hang, finite-or-error.

mod common;

use pkm_fuzz::strategies::{float, near, positive, size, small_size};
use pkm_fuzz::{check, check_value, config};
use pkm_moo::decision::{
    asf_choice, compromise_choice, correlation_matrix, knee_point, pseudo_weights,
};
use pkm_moo::indicators::{gd, gd_plus, igd, igd_plus};
use pkm_moo::sorting::{crowding_distance, non_dominated_sort};
use pkm_moo::{
    Algorithm, Decomposition, Evaluation, EvaluationError, LocalOptimizer, Moead, Nsga2, Nsga3,
    OptimizationResult, PolynomialMutation, Problem, Sbx, SmsEmoa, Termination, Variable,
    das_dennis, hypervolume, minimize,
};
use proptest::prelude::*;

/// Two objectives `scale * (x0, 1 - x0 + sum x_i^2)` over bounds that may be adversarial,
/// with one constraint `x0 - limit <= 0`: the values overflow or vanish with the scale.
#[derive(Clone, Debug)]
struct Scaled {
    lower: f64,
    upper: f64,
    n_var: usize,
    scale: f64,
    limit: f64,
}

impl Problem for Scaled {
    fn variables(&self) -> Vec<Variable> {
        vec![Variable::real(self.lower, self.upper); self.n_var]
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, EvaluationError> {
        let rest: f64 = x.iter().skip(1).map(|v| v * v).sum();
        Ok(Evaluation::new(
            vec![self.scale * x[0], self.scale * (1.0 - x[0] + rest)],
            vec![x[0] - self.limit],
        ))
    }
}

fn scaled() -> impl Strategy<Value = Scaled> {
    (float(), positive(), 1_usize..4, near(1.0), float()).prop_map(
        |(lower, width, n_var, scale, limit)| Scaled {
            lower,
            upper: lower + width,
            n_var,
            scale,
            limit,
        },
    )
}

/// The front of a run and its counts: a caller reads these. Failed members of the final
/// population may hold the non-finite values that made them fail, with the reason.
type Front = (Vec<(Vec<f64>, Vec<f64>, Vec<f64>)>, usize, usize);

fn front(result: OptimizationResult) -> Front {
    let front = result.front.into_iter().map(|i| (i.x, i.f, i.g)).collect();
    (front, result.n_evaluations, result.n_failed)
}

/// A tiny termination: a few generations, optionally with a stagnation criterion.
fn termination() -> impl Strategy<Value = Termination> {
    (1_usize..4, prop::option::of((0_usize..4, float()))).prop_map(|(n, stagnation)| {
        let t = Termination::generations(n);
        match stagnation {
            Some((window, tol)) => t.or_stagnation(window, tol),
            None => t,
        }
    })
}

/// `minimize` with `algorithm` on `problem` (seed 1).
fn run<A>(
    entry: &str,
    problem: Scaled,
    algorithm: A,
    termination: Termination,
) -> Result<(), TestCaseError>
where
    A: Algorithm + std::fmt::Debug + Send + 'static,
{
    let input = (
        problem.clone(),
        format!("{algorithm:?}"),
        termination.clone(),
    );
    check(entry, &input, move || {
        minimize(&problem, algorithm, &termination, 1).map(front)
    })
}

type Indicator = fn(&[Vec<f64>], &[Vec<f64>]) -> pkm_moo::Result<f64>;

proptest! {
    #![proptest_config(config())]

    #[test]
    fn operator_and_algorithm_constructors(
        pop in size(),
        eta in float(),
        probs in [float(), float()],
        n_obj in small_size(5),
        partitions in small_size(8),
        theta in float(),
        neighbours in size(),
    ) {
        check("Sbx::new", &(eta, probs), move || Sbx::new(eta, probs[0], probs[1]))?;
        check("PolynomialMutation::new", &(eta, probs), move || {
            PolynomialMutation::new(eta, Some(probs[0]))?.with_prob(probs[1])
        })?;
        check("Nsga2::new", &pop, move || Nsga2::new(pop).map(|a| a.pop_size()))?;
        check("SmsEmoa::new", &pop, move || SmsEmoa::new(pop).map(|a| a.pop_size()))?;
        check("das_dennis", &(n_obj, partitions), move || das_dennis(n_obj, partitions))?;
        check("Nsga3::new", &(n_obj, partitions, pop), move || {
            Nsga3::new(das_dennis(n_obj, partitions)?, pop).map(|a| a.ref_dirs().to_vec())
        })?;
        check("Moead::new", &(n_obj, partitions, theta, neighbours), move || {
            Moead::new(das_dennis(n_obj, partitions)?, Decomposition::Pbi { theta })?
                .with_neighbors(neighbours)
                .map(|a| a.pop_size())
        })?;
    }

    #[test]
    fn minimize_on_tiny_budgets(
        problem in scaled(),
        pop in 1_usize..8,
        algorithm in 0_usize..4,
        termination in termination(),
    ) {
        let dirs = das_dennis(2, pop.max(2)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        match algorithm {
            0 => if let Ok(a) = Nsga2::new(pop) {
                run("minimize(Nsga2)", problem, a, termination)?;
            },
            1 => if let Ok(a) = Nsga3::new(dirs, pop) {
                run("minimize(Nsga3)", problem, a, termination)?;
            },
            2 => if let Ok(a) = Moead::new(dirs, Decomposition::Tchebycheff) {
                run("minimize(Moead)", problem, a, termination)?;
            },
            _ => if let Ok(a) = SmsEmoa::new(pop.max(2)) {
                run("minimize(SmsEmoa)", problem, a, termination)?;
            },
        }
    }

    #[test]
    fn local_optimizer(
        problem in scaled(),
        options in common::local_options(200, 5),
        x0 in prop::collection::vec(float(), 1..4),
        starts in small_size(3),
    ) {
        let summary = |r: pkm_moo::LocalResult| {
            (r.optimum.map(|i| (i.x, i.f, i.g)), r.n_evaluations, r.n_failed)
        };
        let (p, x) = (problem.clone(), x0.clone());
        check("LocalOptimizer::minimize", &(&problem, options, &x0), move || {
            LocalOptimizer::new(options)?.minimize(&p, &x).map(summary)
        })?;
        let p = problem.clone();
        check("LocalOptimizer::multi_start", &(&problem, options, starts), move || {
            LocalOptimizer::new(options)?
                .multi_start(&p, starts, &[x0], 1)
                .map(|(best, _)| summary(best))
        })?;
    }

    #[test]
    fn indicators_sorting_and_decisions(
        points in prop::collection::vec(prop::collection::vec(float(), 2..=2), 0..12),
        uneven in prop::collection::vec(prop::collection::vec(float(), 0..4), 0..4),
        reference in prop::collection::vec(float(), 0..4),
        weights in prop::collection::vec(float(), 0..4),
        p in float(),
    ) {
        let (pts, r) = (points.clone(), reference.clone());
        check("hypervolume", &(&points, &reference), move || hypervolume(&pts, &r))?;
        let pts = uneven.clone();
        check("hypervolume (ragged)", &uneven, move || hypervolume(&pts, &[1.0, 1.0]))?;
        let indicators: [(&str, Indicator); 4] = [
            ("gd", gd::<Vec<f64>, Vec<f64>>),
            ("gd_plus", gd_plus::<Vec<f64>, Vec<f64>>),
            ("igd", igd::<Vec<f64>, Vec<f64>>),
            ("igd_plus", igd_plus::<Vec<f64>, Vec<f64>>),
        ];
        for (name, indicator) in indicators {
            let (a, b) = (points.clone(), uneven.clone());
            check(name, &(&points, &uneven), move || indicator(&a, &b))?;
        }
        let pts = points.clone();
        check_value("non_dominated_sort", &points, move || non_dominated_sort(&pts))?;
        let finite: Vec<Vec<f64>> =
            points.iter().filter(|p| p.iter().all(|v| v.is_finite())).cloned().collect();
        let pts = finite.clone();
        check_value("crowding_distance (finite points)", &finite, move || {
            // the boundary points' distance is infinite by definition; the others must not be
            crowding_distance(&pts)
                .into_iter()
                .map(|d| if d == f64::INFINITY { 0.0 } else { d })
                .collect::<Vec<_>>()
        })?;
        let pts = points.clone();
        check("pseudo_weights", &points, move || pseudo_weights(&pts))?;
        let (pts, w) = (points.clone(), weights.clone());
        check("asf_choice", &(&points, &weights), move || asf_choice(&pts, &w))?;
        let (pts, w) = (points.clone(), weights.clone());
        check("compromise_choice", &(&points, &weights, p), move || compromise_choice(&pts, &w, p))?;
        let pts = points.clone();
        check("knee_point", &points, move || knee_point(&pts))?;
        let rows = uneven.clone();
        check("correlation_matrix", &uneven, move || correlation_matrix(&rows))?;
    }
}
