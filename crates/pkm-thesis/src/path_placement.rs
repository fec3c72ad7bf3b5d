//! The Orthoglide 3-axis study of thesis sec. 4.4 as library code: Table 4.4 (best and worst
//! placement energy of the rectangles `W x 2W`), Table 4.6 (the 4-objective run of (4.30) on
//! the 0.03 m x 0.06 m rectangle at 0.66 m/s, with fig. 4.22's correlations), the energy maps
//! of figs. 4.13-4.16, and a [`Report`] that sets our values beside the thesis' cell by cell;
//! then the part beyond the thesis ([`crate::beyond`]: stiffness along the path, a 5-axis
//! placement).
//!
//! Budgets, seed and an optional progress observer are parameters; [`StudyBudget::QUICK`]
//! runs in seconds, [`StudyBudget::THESIS`] uses the thesis' 4000 evaluations (Table 4.5).
//!
//! ```no_run
//! use pkm_thesis::path_placement::{StudyBudget, StudyParams, report, run};
//!
//! let params = StudyParams { budget: StudyBudget::QUICK, ..StudyParams::default() };
//! let results = run(&params, Some(&|p| eprintln!("{:?} {}/{}", p.stage, p.done, p.total)))?;
//! report(&results)?.write_atomically(std::path::Path::new("out/chapter4"), "README.md")?;
//! # Ok::<(), pkm_thesis::ThesisError>(())
//! ```

use std::fmt::Write;

use pkm_dynamics::OrthoglideDynamics;
use pkm_kinematics::ResourceLimits;
use pkm_moo::LocalOptions;
use pkm_report::explorer::{ColumnKind, Explorer};
use pkm_report::svg::{HeatMap, Plot, Series, Style, scatter_matrix};
use pkm_report::{Report, markdown_table, relative_difference};

use pkm_pathplace::orthoglide::{FEED_RATE, STUDY_REGENERATION, orthoglide_3axis_rectangle};
use pkm_pathplace::{
    Bound, MonoResult, MultiResult, Objective, PlacementProblem, PlacementReport,
    PlacementVariables, VARIABLE_NAMES, check_multi, check_scan, place_mono, place_multi, scan,
};

use crate::beyond::{self, BeyondResults};
use crate::drawings;
use crate::error::Result;
use crate::fitted_motor::{self, FittedMotorResults};
use pkm_moo::Sense;

/// Table 4.4 of the thesis: `(W, L, E_min, E_max, % gain)` (m, m, J, J, %).
pub const TABLE_4_4: [[f64; 5]; 7] = [
    [0.02, 0.04, 15.26, 44.46, 65.68],
    [0.03, 0.06, 22.88, 61.35, 62.71],
    [0.04, 0.08, 30.41, 76.31, 60.15],
    [0.05, 0.10, 38.55, 89.80, 57.07],
    [0.06, 0.12, 46.83, 102.11, 54.13],
    [0.07, 0.14, 56.82, 113.46, 49.92],
    [0.08, 0.16, 65.94, 121.17, 46.89],
];

/// One objective's row pair of Table 4.6: the placements `(x, y, z in m, phi in deg)` and
/// values at the maximum and the minimum, and the thesis' `%Delta`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThesisExtremes {
    /// The objective.
    pub objective: Objective,
    /// Placement and value at the maximum.
    pub max: ([f64; 4], f64),
    /// Placement and value at the minimum.
    pub min: ([f64; 4], f64),
    /// `%Delta` as printed.
    pub percent_variation: f64,
}

/// Table 4.6 of the thesis (0.03 m x 0.06 m at 0.66 m/s, Pareto set of 4000 evaluations).
pub const TABLE_4_6: [ThesisExtremes; 4] = [
    ThesisExtremes {
        objective: Objective::Energy,
        max: ([-0.0276, -0.0348, -0.0789, 37.2], 56.49),
        min: ([0.0141, -0.0044, 0.0097, 1.44], 22.94),
        percent_variation: 59.38,
    },
    ThesisExtremes {
        objective: Objective::ShakingVariation,
        max: ([-0.0204, -0.0693, -0.0019, 0.63], 2.445),
        min: ([0.0009, -0.0011, -0.0164, 45.0], 0.034),
        percent_variation: 98.60,
    },
    ThesisExtremes {
        objective: Objective::ShakingMax,
        max: ([0.0389, -0.0801, -0.1114, 40.1], 2.620),
        min: ([0.0009, -0.0011, -0.0164, 45.0], 2.164),
        percent_variation: 17.39,
    },
    ThesisExtremes {
        objective: Objective::MaxTorque,
        max: ([0.0381, -0.0056, 0.0714, 24.0], 1.135),
        min: ([0.0053, 0.0069, -0.1166, 42.0], 0.849),
        percent_variation: 25.24,
    },
];

/// Computing budgets of the study.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StudyBudget {
    /// Starts of each multi-start local search (Table 4.4).
    pub starts: usize,
    /// Evaluations of each local search.
    pub evaluations_per_start: usize,
    /// NSGA-III population (Table 4.6).
    pub population: usize,
    /// NSGA-III generations: `population x generations` evaluations.
    pub generations: usize,
    /// Grid points along each axis of the energy maps (>= 1).
    pub map_resolution: usize,
    /// The memory and work each search (a multi-start search, a map's scan) may spend; a
    /// search beyond them is refused before it starts.
    pub limits: ResourceLimits,
}

impl StudyBudget {
    /// Small budgets: the whole study in seconds (smoke runs and tests).
    pub const QUICK: Self = Self {
        starts: 3,
        evaluations_per_start: 150,
        population: 56,
        generations: 6,
        map_resolution: 9,
        limits: ResourceLimits::DEFAULT,
    };

    /// The thesis' budgets where it gives them: 4000 evaluations of the 4-objective run
    /// (Table 4.5: 40 x 100; here 56 x 72 = 4032 with the 56 Das-Dennis directions); 8
    /// starts of 600 evaluations per local search and 41-point maps are our choice.
    pub const THESIS: Self = Self {
        starts: 8,
        evaluations_per_start: 600,
        population: 56,
        generations: 72,
        map_resolution: 41,
        limits: ResourceLimits::DEFAULT,
    };
}

/// Parameters of the study.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyParams {
    /// Budgets.
    pub budget: StudyBudget,
    /// Seed of every random choice (the runs are reproducible).
    pub seed: u64,
    /// Rectangle widths `W` (m) of Table 4.4 (`L = 2W`).
    pub widths: Vec<f64>,
}

impl Default for StudyParams {
    /// The thesis' budgets, seed 1, the widths 0.02..0.08 m of Table 4.4.
    fn default() -> Self {
        Self {
            budget: StudyBudget::THESIS,
            seed: 1,
            widths: TABLE_4_4.iter().map(|r| r[0]).collect(),
        }
    }
}

/// The part of the study a [`Progress`] report is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Table 4.4: one step per rectangle.
    Table44,
    /// Table 4.6: the 4-objective run (one step).
    Table46,
    /// The energy maps: one step per map.
    Maps,
    /// Beyond the thesis ([`crate::beyond`]): one step.
    Beyond,
    /// Table 4.4 again with the fitted motor ([`crate::fitted_motor`]): one step per
    /// rectangle.
    FittedMotor,
}

/// A progress report: `done` of `total` steps of `stage` are finished.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Progress {
    /// The stage.
    pub stage: Stage,
    /// Steps done.
    pub done: usize,
    /// Steps of the stage.
    pub total: usize,
}

/// A progress observer (called from the calling thread, between steps).
pub type Observer<'a> = Option<&'a dyn Fn(Progress)>;

/// One row of Table 4.4: the best and worst placement of the rectangle `width x length`.
#[derive(Clone, Debug, PartialEq)]
pub struct Table44Row {
    /// `W` (m).
    pub width: f64,
    /// `L = 2W` (m).
    pub length: f64,
    /// Multi-start minimization of the energy.
    pub best: MonoResult,
    /// Multi-start maximization of the energy.
    pub worst: MonoResult,
    /// `E_min` and `E_max` (J) under the problem's regeneration mode, when both searches
    /// found a feasible placement.
    pub energies: Option<(f64, f64)>,
}

impl Table44Row {
    /// `% gain = (E_max - E_min) / E_max x 100` of Table 4.4.
    #[must_use]
    pub fn gain(&self) -> Option<f64> {
        self.energies.map(|(lo, hi)| 100.0 * (hi - lo) / hi)
    }
}

/// An energy map: `E_t` (J) over two placement variables, the others fixed.
#[derive(Clone, Debug, PartialEq)]
pub struct EnergyMap {
    /// File stem, e.g. `fig_4_14`.
    pub name: String,
    /// Title (which figure, which fixed values).
    pub title: String,
    /// Indices (into [`VARIABLE_NAMES`]) of the horizontal and vertical variables.
    pub axes: [usize; 2],
    /// Grid values of the horizontal variable (m or rad).
    pub xs: Vec<f64>,
    /// Grid values of the vertical variable (m or rad).
    pub ys: Vec<f64>,
    /// `energy[j][i]` (J) at `(xs[i], ys[j])`; `None` where the placement is infeasible or
    /// out of reach.
    pub energy: Vec<Vec<Option<f64>>>,
}

/// Everything the study computes.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyResults {
    /// The parameters used.
    pub params: StudyParams,
    /// Table 4.4, one row per width.
    pub table_4_4: Vec<Table44Row>,
    /// The 4-objective run of Table 4.6.
    pub table_4_6: MultiResult,
    /// Our model evaluated at each placement of Table 4.6 (`[max, min]` per objective, in
    /// the order of [`TABLE_4_6`]).
    pub at_thesis_placements: Vec<[PlacementReport; 2]>,
    /// The energy maps of figs. 4.13-4.16 (0.03 m x 0.06 m).
    pub maps: Vec<EnergyMap>,
    /// Beyond the thesis: stiffness along the path and a 5-axis placement.
    pub beyond: BeyondResults,
    /// Like with like: the energies with the motor resistance fitted on one cell, the other
    /// cells held out ([`crate::fitted_motor`]).
    pub fitted_motor: FittedMotorResults,
}

fn notify(observer: Observer<'_>, stage: Stage, done: usize, total: usize) {
    if let Some(f) = observer {
        f(Progress { stage, done, total });
    }
}

/// Table 4.4: for each width `W`, the multi-start minimization and maximization of the
/// energy of the rectangle `W x 2W` at 0.66 m/s with the cutting forces of sec. 4.3.2.
///
/// # Errors
/// Those of [`place_mono`] and the problem set-up.
pub fn table_4_4(
    widths: &[f64],
    budget: &StudyBudget,
    seed: u64,
    observer: Observer<'_>,
) -> Result<Vec<Table44Row>> {
    table_4_4_with(widths, budget, seed, (observer, Stage::Table44), |width| {
        Ok(orthoglide_3axis_rectangle(width, 2.0 * width, FEED_RATE)?)
    })
}

/// [`table_4_4`] on the problems `problem_of(W)` (e.g. with another motor), progress
/// reported to `observer` as its stage.
///
/// # Errors
/// Those of [`place_mono`] and of `problem_of`.
pub fn table_4_4_with(
    widths: &[f64],
    budget: &StudyBudget,
    seed: u64,
    (observer, stage): (Observer<'_>, Stage),
    problem_of: impl Fn(f64) -> Result<PlacementProblem<OrthoglideDynamics>>,
) -> Result<Vec<Table44Row>> {
    let options = LocalOptions {
        max_evaluations: budget.evaluations_per_start,
        ..LocalOptions::default()
    };
    let mut rows = Vec::with_capacity(widths.len());
    notify(observer, stage, 0, widths.len());
    for (k, &width) in widths.iter().enumerate() {
        let problem = problem_of(width)?.with_resource_limits(budget.limits);
        let mode = problem.regeneration();
        let mono = |sense, offset| -> Result<MonoResult> {
            Ok(place_mono(
                &problem,
                Objective::Energy,
                sense,
                budget.starts,
                options,
                seed.wrapping_add(offset),
            )?)
        };
        let best = mono(Sense::Minimize, 2 * k as u64)?;
        let worst = mono(Sense::Maximize, 2 * k as u64 + 1)?;
        let energies = match (&best.best, &worst.best) {
            (Some(b), Some(w)) => Some((b.total_energy(mode), w.total_energy(mode))),
            _ => None,
        };
        rows.push(Table44Row {
            width,
            length: 2.0 * width,
            best,
            worst,
            energies,
        });
        notify(observer, stage, k + 1, widths.len());
    }
    Ok(rows)
}

/// The placement `(x, y, z in m, phi in deg)` of the thesis as our six values.
pub(crate) fn thesis_placement(p: &[f64; 4]) -> [f64; 6] {
    [p[0], p[1], p[2], p[3].to_radians(), 0.0, 0.0]
}

/// The problem of Table 4.6 within `limits`.
fn table_4_6_problem(limits: ResourceLimits) -> Result<PlacementProblem<OrthoglideDynamics>> {
    Ok(orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)?.with_resource_limits(limits))
}

/// The evaluations of the run of Table 4.6: population times generations.
fn table_4_6_evaluations(budget: &StudyBudget) -> usize {
    budget.population.saturating_mul(budget.generations)
}

/// Table 4.6: the 4-objective run (4.30) on the 0.03 m x 0.06 m rectangle at 0.66 m/s, and
/// our model at the thesis' placements.
///
/// # Errors
/// Those of [`place_multi`] (the run within `budget.limits`) and of the evaluation (a thesis
/// placement out of reach).
pub fn table_4_6(
    budget: &StudyBudget,
    seed: u64,
) -> Result<(MultiResult, Vec<[PlacementReport; 2]>)> {
    let problem = table_4_6_problem(budget.limits)?;
    let multi = place_multi(
        &problem,
        budget.population,
        table_4_6_evaluations(budget),
        seed,
    )?;
    let at = TABLE_4_6
        .iter()
        .map(|t| {
            Ok([
                problem.evaluate(&thesis_placement(&t.max.0))?,
                problem.evaluate(&thesis_placement(&t.min.0))?,
            ])
        })
        .collect::<Result<Vec<_>>>()?;
    Ok((multi, at))
}

/// The maps of figs. 4.13-4.16 for the 0.03 m x 0.06 m rectangle at 0.66 m/s, on
/// `resolution x resolution` grids over the placement bounds: `(x, z)` at `y = 0, phi = 0`
/// (fig. 4.13), `(x, y)` at `z = 0, phi = 0` (fig. 4.14) and at `phi = 45 deg` (fig. 4.15),
/// `(x, phi)` at `y = z = 0` (fig. 4.16); each map's scan within `limits`.
///
/// # Errors
/// [`crate::ThesisError::Parameter`] for a zero resolution; a map beyond `limits`
/// ([`pkm_kinematics::KinematicsError::OverBudget`]); set-up errors.
pub fn energy_maps(
    resolution: usize,
    limits: ResourceLimits,
    observer: Observer<'_>,
) -> Result<Vec<EnergyMap>> {
    let problem = maps_rectangle(limits)?;
    let specs: [(&str, &str, [usize; 2], [f64; 6]); 4] = [
        (
            "fig_4_13",
            "Fig. 4.13: E_t over (x, z), y = 0, phi = 0",
            [0, 2],
            [0.0; 6],
        ),
        (
            "fig_4_14",
            "Fig. 4.14: E_t over (x, y), z = 0, phi = 0",
            [0, 1],
            [0.0; 6],
        ),
        (
            "fig_4_15",
            "Fig. 4.15: E_t over (x, y), z = 0, phi = 45 deg",
            [0, 1],
            [0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_4, 0.0, 0.0],
        ),
        (
            "fig_4_16",
            "Fig. 4.16: E_t over (x, phi), y = z = 0",
            [0, 3],
            [0.0; 6],
        ),
    ];
    notify(observer, Stage::Maps, 0, specs.len());
    let mut maps = Vec::with_capacity(specs.len());
    for (k, (name, title, axes, base)) in specs.into_iter().enumerate() {
        maps.push(energy_map(&problem, name, title, axes, base, resolution)?);
        notify(observer, Stage::Maps, k + 1, specs.len());
    }
    Ok(maps)
}

/// The problem of a map: the variables `axes` free within the bounds of `problem`, the
/// others fixed at `base`.
fn map_problem(
    problem: &PlacementProblem<OrthoglideDynamics>,
    axes: [usize; 2],
    base: [f64; 6],
) -> Result<PlacementProblem<OrthoglideDynamics>> {
    let bounds = problem.variables().bounds();
    let mut map_bounds = base.map(Bound::Fixed);
    for a in axes {
        map_bounds[a] = bounds[a];
    }
    Ok(problem
        .clone()
        .with_variables(PlacementVariables::new(map_bounds)?))
}

/// The maps' problem: the rectangle of figs. 4.13-4.16 within `limits`.
fn maps_rectangle(limits: ResourceLimits) -> Result<PlacementProblem<OrthoglideDynamics>> {
    Ok(orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)?.with_resource_limits(limits))
}

/// Checks, before any stage runs, that a map of `resolution` points per axis is within
/// `limits` ([`check_scan`] of one map: the four have two free variables each), so that a
/// resolution beyond them is refused before Table 4.4 is computed rather than after.
///
/// # Errors
/// Those of [`check_scan`].
pub fn check_maps(resolution: usize, limits: ResourceLimits) -> Result<()> {
    let problem = map_problem(&maps_rectangle(limits)?, [0, 2], [0.0; 6])?;
    check_scan(&problem, &[resolution, resolution])?;
    Ok(())
}

/// One map: the variables `axes` free within the problem's bounds, the others fixed at
/// `base`.
fn energy_map(
    problem: &PlacementProblem<OrthoglideDynamics>,
    name: &str,
    title: &str,
    axes: [usize; 2],
    base: [f64; 6],
    resolution: usize,
) -> Result<EnergyMap> {
    let problem = map_problem(problem, axes, base)?;
    let grid = scan(&problem, &[resolution, resolution])?;
    let mode = problem.regeneration();
    // the first axis varies slowest: grid[i * resolution + j] is (xs[i], ys[j])
    let xs: Vec<f64> = grid.iter().step_by(resolution).map(|(x, _)| x[0]).collect();
    let ys: Vec<f64> = grid.iter().take(resolution).map(|(x, _)| x[1]).collect();
    let energy = (0..ys.len())
        .map(|j| {
            (0..xs.len())
                .map(|i| match &grid[i * resolution + j].1 {
                    Ok(r) if r.is_feasible() => Some(r.total_energy(mode)),
                    _ => None,
                })
                .collect()
        })
        .collect();
    Ok(EnergyMap {
        name: name.to_owned(),
        title: title.to_owned(),
        axes,
        xs,
        ys,
        energy,
    })
}

/// The whole study: Table 4.4, Table 4.6, the maps, the part beyond the thesis
/// ([`crate::beyond::run`], with the local-search budget) and the energies with the fitted
/// motor resistance ([`crate::fitted_motor::run`], the same budget and seed).
///
/// # Errors
/// Those of [`check_maps`] and [`check_multi`] (before anything runs), [`table_4_4`], [`table_4_6`], [`energy_maps`], [`crate::beyond::run`] and
/// [`crate::fitted_motor::run`].
pub fn run(params: &StudyParams, observer: Observer<'_>) -> Result<StudyResults> {
    check_maps(params.budget.map_resolution, params.budget.limits)?;
    check_multi(
        &table_4_6_problem(params.budget.limits)?,
        params.budget.population,
        table_4_6_evaluations(&params.budget),
    )?;
    let table_4_4 = table_4_4(&params.widths, &params.budget, params.seed, observer)?;
    notify(observer, Stage::Table46, 0, 1);
    let (table_4_6, at_thesis_placements) = table_4_6(&params.budget, params.seed)?;
    notify(observer, Stage::Table46, 1, 1);
    let b = &params.budget;
    let maps = energy_maps(b.map_resolution, b.limits, observer)?;
    notify(observer, Stage::Beyond, 0, 1);
    let beyond = beyond::run(b, params.seed)?;
    notify(observer, Stage::Beyond, 1, 1);
    let fitted_motor = fitted_motor::run(
        &params.widths,
        &params.budget,
        params.seed,
        (observer, Stage::FittedMotor),
    )?;
    Ok(StudyResults {
        params: params.clone(),
        table_4_4,
        table_4_6,
        at_thesis_placements,
        maps,
        beyond,
        fitted_motor,
    })
}

/// `v` with `digits` decimals, or `-`.
pub(crate) fn cell(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".to_owned(), |v| format!("{v:.digits$}"))
}

/// `(x, y, z, phi)` (m, m, m, deg) of a placement.
pub(crate) fn placement_text(p: &[f64; 6]) -> String {
    format!(
        "({:.4}, {:.4}, {:.4}, {:.1})",
        p[0],
        p[1],
        p[2],
        p[3].to_degrees()
    )
}

/// Unit and name of an objective.
fn objective_label(o: Objective) -> &'static str {
    match o {
        Objective::Energy => "E_t [J]",
        Objective::ShakingVariation => "I_df [N]",
        Objective::ShakingMax => "I_f [N]",
        Objective::MaxTorque => "tau_max [N m]",
        Objective::Conditioning => "kappa_max [-]",
        Objective::Compliance => "1/k_min [m/N]",
        Objective::Deflection => "delta_max [m]",
    }
}

/// The study's report: Markdown with Tables 4.4 and 4.6 (ours beside the thesis, cell by
/// cell, with relative differences) and the files `table_4_4.csv`, `pareto_front.csv`,
/// `fig_4_13.svg` .. `fig_4_16.svg` (with their CSV grids), `fig_4_19_*.svg` (Pareto
/// projections) and `fig_4_22.svg` (scatter matrix with correlations).
///
/// # Errors
/// [`crate::ThesisError::Report`] for a file-name clash (a build defect).
pub fn report(results: &StudyResults) -> Result<Report> {
    let mut r = Report::new();
    let md = &mut r.markdown;
    let b = &results.params.budget;
    let _ = writeln!(
        md,
        "## Chapter 4: path placement on the Orthoglide 3-axis\n\nBudgets: {} starts x {} \
         evaluations per local search, NSGA-III {} x {} generations, {}-point maps; seed {}. \
         Motor electric constants are ASSUMED (pkm-motors catalogue): absolute energies are \
         illustrative, compare rankings and ratios.\n",
        b.starts,
        b.evaluations_per_start,
        b.population,
        b.generations,
        b.map_resolution,
        results.params.seed
    );
    let _ = writeln!(
        md,
        "### Table 4.4: best and worst placement energy (0.66 m/s)\n"
    );
    let rows: Vec<Vec<String>> = results
        .table_4_4
        .iter()
        .map(|row| {
            let thesis = TABLE_4_4.iter().find(|t| (t[0] - row.width).abs() < 1e-9);
            let pair = |ours: Option<f64>, k: usize| -> [String; 3] {
                let t = thesis.map(|t| t[k]);
                [
                    cell(t, 2),
                    cell(ours, 2),
                    match (ours, t) {
                        (Some(o), Some(t)) => relative_difference(o, t),
                        _ => "-".to_owned(),
                    },
                ]
            };
            let mut cells = vec![format!("{:.2}", row.width), format!("{:.2}", row.length)];
            cells.extend(pair(row.energies.map(|e| e.0), 2));
            cells.extend(pair(row.energies.map(|e| e.1), 3));
            cells.extend(pair(row.gain(), 4));
            cells.push(format!(
                "{}/{} ({})",
                row.best.n_agreeing,
                row.best.n_starts,
                cell(row.best.spread, 3)
            ));
            cells.push(
                row.best
                    .best
                    .as_ref()
                    .map_or_else(|| "-".to_owned(), |p| placement_text(&p.placement)),
            );
            cells
        })
        .collect();
    md.push_str(&markdown_table(
        &[
            "W [m]",
            "L [m]",
            "E_min thesis",
            "E_min ours",
            "diff",
            "E_max thesis",
            "E_max ours",
            "diff",
            "gain thesis [%]",
            "gain ours [%]",
            "diff",
            "starts agreeing (spread)",
            "best placement (x, y, z, phi deg)",
        ],
        &rows,
    ));
    let _ = writeln!(
        md,
        "\n### Table 4.6: extremes over the Pareto set (0.03 m x 0.06 m)\n"
    );
    let multi = &results.table_4_6;
    let mode = STUDY_REGENERATION;
    let mut rows = Vec::new();
    for (k, t) in TABLE_4_6.iter().enumerate() {
        let ours = multi.table.iter().find(|e| e.objective == t.objective);
        let at = results.at_thesis_placements.get(k);
        for (side, name, (tp, tv)) in [(0, "max", t.max), (1, "min", t.min)] {
            let ours = ours.map(|e| if side == 0 { e.max } else { e.min });
            let (op, ov) = (ours.map(|o| o.0), ours.map(|o| o.1));
            let at_value = at.map(|a| a[side].objectives(mode)[t.objective.index()]);
            rows.push(vec![
                format!("{} {name}", objective_label(t.objective)),
                format!("({:.4}, {:.4}, {:.4}, {:.2})", tp[0], tp[1], tp[2], tp[3]),
                format!("{tv}"),
                op.map_or_else(|| "-".to_owned(), |p| placement_text(&p)),
                cell(ov, 4),
                ov.map_or_else(|| "-".to_owned(), |o| relative_difference(o, tv)),
                cell(at_value, 4),
                at_value.map_or_else(|| "-".to_owned(), |o| relative_difference(o, tv)),
            ]);
        }
        rows.push(vec![
            format!("{} %Delta", objective_label(t.objective)),
            String::new(),
            format!("{}", t.percent_variation),
            String::new(),
            cell(ours.map(|e| e.percent_variation()), 2),
            String::new(),
            cell(
                at.map(|a| {
                    let o = |i: usize| a[i].objectives(mode)[t.objective.index()];
                    100.0 * (o(0) - o(1)) / o(0)
                }),
                2,
            ),
            String::new(),
        ]);
    }
    md.push_str(&markdown_table(
        &[
            "objective",
            "thesis placement (x, y, z, phi deg)",
            "thesis",
            "our placement",
            "ours",
            "diff",
            "ours at thesis placement",
            "diff",
        ],
        &rows,
    ));
    let _ = writeln!(
        md,
        "\n{} evaluations ({} failed), {} Pareto placements.\n",
        multi.n_evaluations,
        multi.n_failed,
        multi.front.len()
    );
    let energy_at_thesis = results.at_thesis_placements.first().map(|a| {
        let e = |k: usize| a[k].objectives(mode)[Objective::Energy.index()];
        (e(0), e(1))
    });
    r.markdown.push_str(&fitted_motor::markdown(
        &results.fitted_motor,
        energy_at_thesis,
        &results.table_4_4,
    ));
    figures(results, &mut r)?;
    r.markdown.push_str(&beyond::markdown(&results.beyond));
    Ok(r)
}

/// Names of the columns of the front: objectives, then the free variables.
const FRONT_COLUMNS: [&str; 8] = [
    "E_t", "I_df", "I_f", "tau_max", "x_Op", "y_Op", "z_Op", "phi",
];

/// The figure and data files of the report, linked from its Markdown.
fn figures(results: &StudyResults, r: &mut Report) -> Result<()> {
    let mode = STUDY_REGENERATION;
    // Table 4.4 as CSV
    let mut csv = String::from("width,length,e_min,e_max,gain,n_agreeing,n_starts,spread\n");
    for row in &results.table_4_4 {
        let (lo, hi) = row.energies.unzip();
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{}",
            row.width,
            row.length,
            cell(lo, 6),
            cell(hi, 6),
            cell(row.gain(), 4),
            row.best.n_agreeing,
            row.best.n_starts,
            cell(row.best.spread, 6)
        );
    }
    r.add_file("table_4_4.csv", csv)?;
    // the Pareto front
    let front = &results.table_4_6.front;
    let columns: Vec<Vec<f64>> = (0..FRONT_COLUMNS.len())
        .map(|c| {
            front
                .iter()
                .map(|p| {
                    if c < 4 {
                        p.objectives(mode)[c]
                    } else if c == 7 {
                        p.placement[3].to_degrees()
                    } else {
                        p.placement[c - 4]
                    }
                })
                .collect()
        })
        .collect();
    let mut csv = FRONT_COLUMNS.join(",");
    csv.push('\n');
    for k in 0..front.len() {
        let row: Vec<String> = columns.iter().map(|c| format!("{}", c[k])).collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    r.add_file("pareto_front.csv", csv)?;
    let mut md = String::from("### Figures\n\n");
    for (i, j) in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)] {
        let name = format!("fig_4_19_{}_{}.svg", FRONT_COLUMNS[i], FRONT_COLUMNS[j]);
        let plot = Plot {
            title: format!(
                "Fig. 4.19: Pareto set, {} vs {}",
                FRONT_COLUMNS[j], FRONT_COLUMNS[i]
            ),
            x_label: objective_label(Objective::ALL[i]).to_owned(),
            y_label: objective_label(Objective::ALL[j]).to_owned(),
            series: vec![Series {
                name: "Pareto set".to_owned(),
                points: columns[i]
                    .iter()
                    .zip(&columns[j])
                    .map(|(&x, &y)| [x, y])
                    .collect(),
                style: Style::Markers,
            }],
        };
        let _ = writeln!(md, "![{name}]({name})");
        r.add_file(name, plot.to_svg(640.0, 480.0))?;
    }
    if results.table_4_6.correlation.len() == FRONT_COLUMNS.len() {
        r.add_file(
            "fig_4_22.svg",
            scatter_matrix(
                &FRONT_COLUMNS,
                &columns,
                &results.table_4_6.correlation,
                110.0,
            ),
        )?;
        md.push_str("![fig_4_22.svg](fig_4_22.svg)\n");
    }
    for map in &results.maps {
        let label = |a: usize| {
            if a == 3 {
                "phi [deg]".to_owned()
            } else {
                format!("{} [m]", VARIABLE_NAMES[a])
            }
        };
        let shown = |a: usize, v: &[f64]| -> Vec<f64> {
            if a == 3 {
                v.iter().map(|x| x.to_degrees()).collect()
            } else {
                v.to_vec()
            }
        };
        let heat = HeatMap {
            title: map.title.clone(),
            x_label: label(map.axes[0]),
            y_label: label(map.axes[1]),
            value_label: "E_t [J]".to_owned(),
            xs: shown(map.axes[0], &map.xs),
            ys: shown(map.axes[1], &map.ys),
            values: map.energy.clone(),
        };
        let mut csv = format!(
            "{},{},energy\n",
            VARIABLE_NAMES[map.axes[0]], VARIABLE_NAMES[map.axes[1]]
        );
        for (j, row) in map.energy.iter().enumerate() {
            for (i, e) in row.iter().enumerate() {
                let _ = writeln!(csv, "{},{},{}", map.xs[i], map.ys[j], cell(*e, 6));
            }
        }
        r.add_file(format!("{}.csv", map.name), csv)?;
        r.add_file(format!("{}.svg", map.name), heat.to_svg(640.0, 520.0))?;
        let _ = writeln!(md, "![{0}]({0}.svg)", map.name);
    }
    placement_drawings(results, r, &mut md)?;
    if !results.table_4_6.front.is_empty() {
        r.add_file("explorer.html", explorer(results)?)?;
        md.push_str(
            "\nExplore the Pareto placements (scatter, parallel coordinates, each placement \
             drawn with its path): open [explorer.html](explorer.html) in a browser.\n",
        );
    }
    r.markdown.push_str(&md);
    Ok(())
}

/// The explorer page of the Pareto placements of Table 4.6: the placement, the four
/// objectives and the constraints (4.20) of each, and the Orthoglide at the start of the
/// placed path (top and isometric views: the four views of every placement would take the
/// page past 1 MB).
///
/// # Errors
/// Those of the problem's set-up and of the kinematics.
fn explorer(results: &StudyResults) -> Result<String> {
    let mode = STUDY_REGENERATION;
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)?;
    let robot = pkm_dynamics::BodyKinematics::mechanism(problem.dynamics());
    let mut e =
        Explorer::new("Orthoglide 3-axis: Pareto placements of Table 4.6 (0.03 m x 0.06 m)")
            .column("x_Op", "m", ColumnKind::Variable)
            .column("y_Op", "m", ColumnKind::Variable)
            .column("z_Op", "m", ColumnKind::Variable)
            .column("phi", "deg", ColumnKind::Variable);
    for (name, unit) in [
        ("E_t", "J"),
        ("I_df", "N"),
        ("I_f", "N"),
        ("tau_max", "N m"),
    ] {
        e = e.column(name, unit, ColumnKind::Objective);
    }
    let actuators = results
        .table_4_6
        .front
        .first()
        .map_or(0, |p| p.constraints.len() / 4);
    for i in 1..=actuators {
        for what in ["range low", "range high", "rate", "torque"] {
            e = e.column(&format!("q{i} {what}"), "", ColumnKind::Constraint);
        }
    }
    for (k, p) in results.table_4_6.front.iter().enumerate() {
        let values: Vec<f64> = [
            p.placement[0],
            p.placement[1],
            p.placement[2],
            p.placement[3].to_degrees(),
        ]
        .into_iter()
        .chain(p.objectives(mode))
        .chain(p.constraints.iter().copied())
        .collect();
        let name = format!("placement {}", k + 1);
        let title = format!("{name} at {}", placement_text(&p.placement));
        let d = drawings::placed_path(&title, robot, problem.path(), &p.placement)?;
        e = e.row(
            &name,
            &values,
            Some(d.to_svg_top_and_isometric(480.0, 300.0)),
        );
    }
    Ok(e.to_html())
}

/// Drawings `placement_best_energy.svg` and `placement_worst_energy.svg`: the Orthoglide at
/// the start of the path placed at the lowest- and highest-energy placements of our Pareto
/// set (Table 4.6, `E_t` rows), the placed path overlaid.
///
/// # Errors
/// Those of the problem's set-up and of the kinematics.
fn placement_drawings(results: &StudyResults, r: &mut Report, md: &mut String) -> Result<()> {
    let Some(extremes) = results
        .table_4_6
        .table
        .iter()
        .find(|e| e.objective == Objective::Energy)
    else {
        return Ok(());
    };
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)?;
    let robot = pkm_dynamics::BodyKinematics::mechanism(problem.dynamics());
    md.push_str("\nThe Orthoglide at the start of the path at the placements of lowest and highest energy of our Pareto set (actuated sliders in red):\n\n");
    for (name, label, (placement, energy)) in [
        ("placement_best_energy.svg", "lowest", extremes.min),
        ("placement_worst_energy.svg", "highest", extremes.max),
    ] {
        let title = format!(
            "Orthoglide 3-axis, {label} E_t = {energy:.2} J at {}",
            placement_text(&placement)
        );
        let d = drawings::placed_path(&title, robot, problem.path(), &placement)?;
        let _ = writeln!(md, "![{name}]({name})");
        r.add_file(name, d.to_svg(720.0, 640.0))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tiny run: the report has every table row and figure, each SVG holds its data.
    #[test]
    fn quick_study_reports_every_cell_and_figure() {
        let budget = StudyBudget {
            starts: 2,
            evaluations_per_start: 30,
            population: 20,
            generations: 3,
            map_resolution: 3,
            limits: ResourceLimits::DEFAULT,
        };
        let params = StudyParams {
            budget,
            seed: 3,
            widths: vec![0.02, 0.05],
        };
        let calls = std::sync::Mutex::new(Vec::new());
        let observer = |p: Progress| calls.lock().unwrap().push(p);
        let results = run(&params, Some(&observer)).unwrap();
        let calls = calls.into_inner().unwrap();
        assert!(calls.contains(&Progress {
            stage: Stage::Table44,
            done: 2,
            total: 2
        }));
        assert!(calls.contains(&Progress {
            stage: Stage::Maps,
            done: 4,
            total: 4
        }));
        assert_eq!(results.table_4_4.len(), 2);
        assert_eq!(results.at_thesis_placements.len(), 4);
        for map in &results.maps {
            assert_eq!((map.xs.len(), map.ys.len(), map.energy.len()), (3, 3, 3));
        }
        // fig. 4.14 at its centre is the placement (-0.027, -0.027, 0, 0), same as evaluated
        let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
        let centre = problem
            .evaluate(&[
                results.maps[1].xs[1],
                results.maps[1].ys[1],
                0.0,
                0.0,
                0.0,
                0.0,
            ])
            .unwrap();
        assert_eq!(
            results.maps[1].energy[1][1],
            Some(centre.total_energy(STUDY_REGENERATION))
        );
        let report = report(&results).unwrap();
        let md = &report.markdown;
        assert!(md.contains("| 0.02 | 0.04 | 15.26 |") && md.contains("| 0.05 | 0.10 | 38.55 |"));
        assert!(md.contains("I_df [N] min") && md.contains("59.38"));
        let file = |name: &str| {
            report
                .files
                .iter()
                .find(|f| f.name == name)
                .map(|f| f.contents.as_str())
                .unwrap_or_else(|| panic!("{name} missing"))
        };
        assert_eq!(
            file("fig_4_14.svg").matches("<rect class=\"cell").count(),
            9
        );
        assert_eq!(file("table_4_4.csv").lines().count(), 3);
        let front = results.table_4_6.front.len();
        assert_eq!(file("pareto_front.csv").lines().count(), front + 1);
        let pareto = file("fig_4_19_E_t_I_df.svg");
        assert_eq!(pareto.matches("<circle").count(), front);
        assert!(md.contains("(fig_4_16.svg)"));
        // the Orthoglide drawn at both energy extremes with its path, and one explorer row
        // (with its drawing) per Pareto placement
        for name in ["placement_best_energy.svg", "placement_worst_energy.svg"] {
            let svg = file(name);
            assert_eq!(
                pkm_report::drawing::read_joints(svg).len(),
                4 * 12,
                "{name}"
            );
            assert!(svg.contains("data-name=\"placed path\""));
        }
        let explorer = file("explorer.html");
        assert_eq!(explorer.matches("{\"label\":\"placement ").count(), front);
        assert_eq!(explorer.matches("<svg ").count(), front);
        // the page's budget (issue 20): under 15 kB per placement, so that a front of 60
        // placements (`pkm reproduce --quick` has 56) stays under 1 MB
        assert!(
            explorer.len() <= 15_000 * front,
            "{} bytes for {front} placements",
            explorer.len()
        );
        // beyond the thesis: both stiffness rows, the 5-axis rows with five motors, and the
        // reference row's total equal to a direct evaluation
        assert!(calls.contains(&Progress {
            stage: Stage::Beyond,
            done: 1,
            total: 1
        }));
        let beyond = &results.beyond;
        assert!(md.contains("| smallest energy | (") && md.contains("| smallest compliance | ("));
        assert_eq!(beyond.five_axis_reference.energy.len(), 5);
        let five = crate::beyond::five_axis_problem().unwrap();
        let direct = pkm_pathplace::Placement::evaluate(&five, &crate::beyond::FIVE_AXIS_REFERENCE)
            .unwrap()
            .total_energy(STUDY_REGENERATION);
        assert!(md.contains(&format!("| {direct:.2} | yes |")), "{md}");
        for mono in [&beyond.energy_optimum, &beyond.stiffness_optimum] {
            if let Some(best) = &mono.best {
                assert!(best.stiffness.is_some() && best.is_feasible());
            }
        }
        // the fitted motor: Table 4.4 searched again for both widths, every held-out row
        assert!(calls.contains(&Progress {
            stage: Stage::FittedMotor,
            done: 2,
            total: 2
        }));
        assert_eq!(results.fitted_motor.table_4_4.len(), 2);
        assert!(md.contains("| Table 4.6 E_max at its placement [J] | 56.49 |"));
        assert!(md.contains("| Table 4.4 W = 0.05 m % gain | 57.07 |"));
    }

    /// The study's result types can be sent to and shared between threads.
    #[test]
    fn results_are_send_and_sync() {
        fn check<T: Send + Sync>() {}
        check::<StudyResults>();
        check::<BeyondResults>();
        check::<crate::ThesisError>();
    }
}
