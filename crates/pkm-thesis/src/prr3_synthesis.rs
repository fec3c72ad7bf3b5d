//! The whole 3-PRR study of thesis chapter 2 as one call: NSGA-II with a Sobol initial
//! population on problem (2.55), the three designs of Table 2.4 under our model, every Pareto
//! design re-checked on a grid twice as fine, the hypervolumes of our front and of the Table 2.4
//! designs with the same reference point, and the correlations of fig. 2.11; then
//! [`prr3_report`] turns the outcome into a [`Report`] (Markdown, figs. 2.8, 2.9 and 2.11 as
//! SVG, the front as CSV and JSON).
//!
//! # Example
//! ```
//! use pkm_thesis::prr3_synthesis::{Budget, prr3_report, run_prr3_study};
//! use pkm_design::Prr3StudyParams;
//!
//! let params = Prr3StudyParams { relative_step: 1.0 / 10.0, orientation_samples: 3, ..Default::default() };
//! let mut progress = |generation: usize, evaluations: usize| assert!(evaluations >= generation);
//! let outcome = run_prr3_study(&params, Budget { population: 8, generations: 3 }, 1, Some(&mut progress))?;
//! let report = prr3_report(&outcome)?;
//! assert!(report.files.iter().any(|f| f.name == "fig_2_8.svg"));
//! # Ok::<(), pkm_thesis::ThesisError>(())
//! ```

use std::fmt::Write;

use pkm_moo::decision::correlation_matrix;
use pkm_moo::hypervolume;
use pkm_report::explorer::{ColumnKind, Explorer};
use pkm_report::svg::{Plot, Series, Style, scatter_matrix};
use pkm_report::{Report, markdown_table, relative_difference};

use pkm_design::export::{to_csv, to_json};
use pkm_design::prr3::{
    Prr3Evaluation, Prr3Objective, Prr3Study, Prr3StudyParams, VARIABLE_NAMES, WorkingModeChoice,
};
use pkm_design::{DesignError, DesignFamily, DesignRecord, Synthesis};

use crate::drawings;
use crate::error::Result;
use pkm_kinematics::na::Vector3;
use pkm_kinematics::{Prr3, WorkingMode};

/// One design of thesis Table 2.4: name, `[R, r, L_b, r_j, r_p]` (m), `m_t` (kg), `R_w` (m).
pub type ThesisDesign = (&'static str, [f64; 5], f64, f64);

/// Table 2.4: the three designs the thesis picks on its Pareto front.
pub const TABLE_2_4: [ThesisDesign; 3] = [
    ("I", [1.412, 0.319, 0.620, 0.026, 0.023], 44.5, 0.110),
    ("II", [3.066, 1.283, 1.896, 0.036, 0.056], 484.8, 1.207),
    ("III", [3.872, 1.947, 1.977, 0.039, 0.096], 1545.6, 1.609),
];

/// Hypervolume reference point `(m_t, R_w)` = (2000 kg, 0 m), i.e. `(2000, -0)` in the
/// minimized space `(m_t, -R_w)`; every design of Table 2.4 lies inside it.
pub const REFERENCE: [f64; 2] = [2000.0, 0.0];

/// The thesis' correlation coefficient of `m_t` and `R_w` on its front (sec. 2.5.6, fig. 2.11).
pub const THESIS_CORRELATION_MT_RW: f64 = 0.907;

/// Names of the columns of the fig. 2.11 scatter matrix: the two objectives, then the design
/// variables.
pub const SCATTER_NAMES: [&str; 7] = ["m_t", "R_w", "R", "r", "L_b", "r_j", "r_p"];

/// Optimizer budget: population size and number of generations (the initial one included),
/// i.e. `population * generations` evaluations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Budget {
    /// Designs per generation.
    pub population: usize,
    /// Generations, the initial population included.
    pub generations: usize,
}

impl Budget {
    /// The thesis' budget, Table 2.3: 30 designs x 200 generations = 6000 evaluations.
    #[must_use]
    pub fn thesis() -> Self {
        Self {
            population: 30,
            generations: 200,
        }
    }
}

/// A design of Table 2.4 evaluated under our model.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ThesisComparison {
    /// The thesis' row.
    pub name: &'static str,
    /// `[R, r, L_b, r_j, r_p]` (m).
    pub x: [f64; 5],
    /// The thesis' `m_t` (kg).
    pub thesis_moving_mass: f64,
    /// The thesis' `R_w` (m).
    pub thesis_workspace_radius: f64,
    /// Our evaluation (all physical values, the limiting constraint, the reason if infeasible).
    pub ours: Prr3Evaluation,
}

/// Everything the study computes.
#[derive(Clone, Debug)]
pub struct Prr3StudyOutcome {
    /// The study parameters.
    pub params: Prr3StudyParams,
    /// The budget.
    pub budget: Budget,
    /// The seed.
    pub seed: u64,
    /// Evaluations spent.
    pub n_evaluations: usize,
    /// Evaluations that failed (no values, e.g. out of bounds).
    pub n_failed: usize,
    /// Wall-clock time of the optimization (s).
    pub elapsed_seconds: f64,
    /// Names of the objectives, in the order of [`DesignRecord::objectives`].
    pub objective_names: Vec<&'static str>,
    /// Names of the constraints, in the order of [`DesignRecord::constraints`].
    pub constraint_names: Vec<&'static str>,
    /// The feasible non-dominated designs, sorted by the first objective.
    pub front: Vec<DesignRecord>,
    /// The final population.
    pub population: Vec<DesignRecord>,
    /// Table 2.4 under our model.
    pub thesis_designs: Vec<ThesisComparison>,
    /// Number of front designs that stay feasible on a grid twice as fine
    /// ([`Prr3Study::verify`] with `refine = 2`).
    pub verified: usize,
    /// Hypervolume of our front in `(m_t, -R_w)` with [`REFERENCE`] (kg m); `None` when the
    /// objectives are not `m_t` and `R_w`.
    pub hypervolume_ours: Option<f64>,
    /// Hypervolume of the feasible Table 2.4 designs under our model, same reference (kg m).
    pub hypervolume_thesis: Option<f64>,
    /// Pearson correlation matrix of [`SCATTER_NAMES`] on the front (fig. 2.11); `None` with
    /// fewer than two front designs or without the `m_t`, `R_w` objectives.
    pub correlation: Option<Vec<Vec<f64>>>,
}

impl Prr3StudyOutcome {
    /// Fraction of the front that stays feasible on the grid twice as fine (1 for an empty
    /// front).
    #[must_use]
    pub fn verified_fraction(&self) -> f64 {
        if self.front.is_empty() {
            1.0
        } else {
            self.verified as f64 / self.front.len() as f64
        }
    }

    /// `(m_t, R_w)` of a front record, when both are objectives.
    fn mass_radius(&self, d: &DesignRecord) -> Option<[f64; 2]> {
        let (m, r) = mass_radius_indices(&self.params)?;
        Some([*d.objectives.get(m)?, *d.objectives.get(r)?])
    }
}

/// Positions of `m_t` and `R_w` among the study's objectives.
fn mass_radius_indices(params: &Prr3StudyParams) -> Option<(usize, usize)> {
    let find = |o| params.objectives.iter().position(|&p| p == o);
    Some((
        find(Prr3Objective::MovingMass)?,
        find(Prr3Objective::WorkspaceRadius)?,
    ))
}

/// Runs the chapter-2 study: NSGA-II with a Sobol initial population at `budget` from `seed`
/// on the study `params` (deterministic for a fixed seed, whatever the thread count), calling
/// `observer(generation, evaluations)` after each generation when given; then evaluates
/// Table 2.4, re-checks the front on a grid twice as fine, and computes hypervolumes and
/// correlations.
///
/// # Errors
/// [`ThesisError::Design`](crate::ThesisError::Design) for invalid study parameters,
/// [`ThesisError::Moo`](crate::ThesisError::Moo) if the optimizer rejects the budget (e.g. a population below 4).
pub fn run_prr3_study(
    params: &Prr3StudyParams,
    budget: Budget,
    seed: u64,
    observer: Option<&mut dyn FnMut(usize, usize)>,
) -> Result<Prr3StudyOutcome> {
    let study = Prr3Study::new(params.clone())?;
    let problem = Synthesis::new(study);
    let mut no_observer = |_: usize, _: usize| {};
    let observer = observer.unwrap_or(&mut no_observer);
    let result =
        problem.run_nsga2_observed(budget.population, budget.generations, seed, observer)?;
    let study = problem.family();
    let mut front = result.front;
    front.sort_by(|a, b| {
        let first = |d: &DesignRecord| d.objectives.first().copied().unwrap_or(f64::NAN);
        first(a).total_cmp(&first(b))
    });
    let verified = front.iter().filter(|d| study.verify(&d.x, 2)).count();
    let thesis_designs: Vec<ThesisComparison> = TABLE_2_4
        .iter()
        .map(|&(name, x, m_t, r_w)| ThesisComparison {
            name,
            x,
            thesis_moving_mass: m_t,
            thesis_workspace_radius: r_w,
            ours: study.evaluate(&with_mode(&x, params)),
        })
        .collect();
    let mut outcome = Prr3StudyOutcome {
        params: params.clone(),
        budget,
        seed,
        n_evaluations: result.optimization.n_evaluations,
        n_failed: result.optimization.n_failed,
        elapsed_seconds: result.optimization.elapsed_seconds,
        objective_names: study.objectives().iter().map(|o| o.name).collect(),
        constraint_names: study.constraint_names(),
        front,
        population: result.population,
        thesis_designs,
        verified,
        hypervolume_ours: None,
        hypervolume_thesis: None,
        correlation: None,
    };
    if mass_radius_indices(params).is_some() {
        let ours: Vec<[f64; 2]> = outcome
            .front
            .iter()
            .filter_map(|d| outcome.mass_radius(d).map(|[m, r]| [m, -r]))
            .collect();
        let thesis: Vec<[f64; 2]> = outcome
            .thesis_designs
            .iter()
            .filter(|t| t.ours.is_feasible())
            .filter_map(|t| Some([t.ours.moving_mass?, -t.ours.workspace_radius?]))
            .collect();
        let hv = |p: &[[f64; 2]]| -> Result<f64> {
            Ok(if p.is_empty() {
                0.0
            } else {
                hypervolume(p, &REFERENCE)?
            })
        };
        outcome.hypervolume_ours = Some(hv(&ours)?);
        outcome.hypervolume_thesis = Some(hv(&thesis)?);
        let rows: Vec<Vec<f64>> = outcome
            .front
            .iter()
            .filter_map(|d| {
                let [m, r] = outcome.mass_radius(d)?;
                Some(
                    [m, r]
                        .into_iter()
                        .chain(d.x.iter().take(5).copied())
                        .collect(),
                )
            })
            .collect();
        if rows.len() >= 2 {
            outcome.correlation = Some(correlation_matrix(&rows)?);
        }
    }
    Ok(outcome)
}

/// A correlation coefficient for a table: three decimals, or "n/a" where it is undefined
/// (a constant column or too few designs).
fn correlation_cell(value: f64) -> String {
    if value.is_finite() {
        format!("{value:.3}")
    } else {
        "n/a".to_string()
    }
}

/// The design vector of a Table 2.4 row for the study: the working mode is appended (mode 0)
/// when it is a design variable.
fn with_mode(x: &[f64; 5], params: &Prr3StudyParams) -> Vec<f64> {
    let mut v = x.to_vec();
    if params.working_mode == WorkingModeChoice::DesignVariable {
        v.push(0.0);
    }
    v
}

/// `value` with `digits` decimals, or `-` for `None`.
fn show(value: Option<f64>, digits: usize) -> String {
    value.map_or_else(|| "-".to_string(), |v| format!("{v:.digits$}"))
}

/// The study as a report: a Markdown section (Table 2.4 ours beside the thesis with relative
/// differences, hypervolumes, fine-grid fraction, correlations) and the files `fig_2_8.svg`
/// (front and Table 2.4), `fig_2_9.svg` (design variables against `R_w`), `fig_2_11.svg`
/// (scatter matrix with correlations), `front.csv`, `front.json` and `table_2_4.csv`.
///
/// # Errors
/// [`ThesisError::Report`](crate::ThesisError::Report) if a file cannot be added (never for the fixed names used here).
pub fn prr3_report(outcome: &Prr3StudyOutcome) -> Result<Report> {
    let mut md = String::new();
    let b = outcome.budget;
    let _ = writeln!(
        md,
        "## 3-PRR dimensional synthesis (thesis ch. 2, problem 2.55)\n\n\
         NSGA-II, Sobol initial population, {} x {} (seed {}): {} evaluations ({} failed) \
         in {:.1} s; {} Pareto designs.\n",
        b.population,
        b.generations,
        outcome.seed,
        outcome.n_evaluations,
        outcome.n_failed,
        outcome.elapsed_seconds,
        outcome.front.len()
    );
    md.push_str("### Table 2.4 under our model\n\n");
    let rows: Vec<Vec<String>> = outcome
        .thesis_designs
        .iter()
        .map(|t| {
            let e = &t.ours;
            let why = e
                .infeasibility
                .as_ref()
                .map(ToString::to_string)
                .or(e.limited_by.map(|f| f.to_string()))
                .unwrap_or_default();
            vec![
                t.name.to_string(),
                format!("{:.1}", t.thesis_moving_mass),
                show(e.moving_mass, 1),
                e.moving_mass.map_or_else(
                    || "n/a".to_string(),
                    |m| relative_difference(m, t.thesis_moving_mass),
                ),
                format!("{:.3}", t.thesis_workspace_radius),
                show(e.workspace_radius, 3),
                e.workspace_radius.map_or_else(
                    || "n/a".to_string(),
                    |r| relative_difference(r, t.thesis_workspace_radius),
                ),
                show(e.home.map(|h| h[2].to_degrees()), 1),
                why,
            ]
        })
        .collect();
    md.push_str(&markdown_table(
        &[
            "design",
            "m_t thesis [kg]",
            "m_t ours [kg]",
            "diff",
            "R_w thesis [m]",
            "R_w ours [m]",
            "diff",
            "phi_c [deg]",
            "limited by / infeasible",
        ],
        &rows,
    ));
    md.push('\n');
    if let (Some(ours), Some(thesis)) = (outcome.hypervolume_ours, outcome.hypervolume_thesis) {
        let _ = writeln!(
            md,
            "Hypervolume in (m_t, R_w), reference point ({} kg, {} m): ours {ours:.2} kg m, \
             Table 2.4 designs under our model {thesis:.2} kg m ({}).\n",
            REFERENCE[0],
            REFERENCE[1],
            if ours >= thesis {
                "ours is at least theirs"
            } else {
                "ours is SMALLER"
            }
        );
    }
    if outcome.front.is_empty() {
        md.push_str(
            "The Pareto set is empty (no feasible design within the budget): nothing to \
             re-evaluate on a finer grid, no correlations.\n\n",
        );
    } else {
        let _ = writeln!(
            md,
            "Re-evaluated on a grid twice as fine: {} of {} Pareto designs stay feasible \
             ({:.1} %).\n",
            outcome.verified,
            outcome.front.len(),
            100.0 * outcome.verified_fraction()
        );
    }
    let mut report = Report::new();
    if let Some(c) = &outcome.correlation {
        let _ = writeln!(
            md,
            "Correlation of m_t and R_w on our front: {} (thesis, fig. 2.11: {THESIS_CORRELATION_MT_RW}).\n",
            correlation_cell(c[0][1])
        );
        let rows: Vec<Vec<String>> = SCATTER_NAMES
            .iter()
            .zip(c)
            .map(|(n, row)| {
                std::iter::once((*n).to_string())
                    .chain(row.iter().map(|v| correlation_cell(*v)))
                    .collect()
            })
            .collect();
        let mut header = vec![""];
        header.extend(SCATTER_NAMES);
        md.push_str(&markdown_table(&header, &rows));
        md.push('\n');
    }
    md.push_str(
        "Files: [fig. 2.8](fig_2_8.svg), [fig. 2.9](fig_2_9.svg), [fig. 2.11](fig_2_11.svg), \
         [front.csv](front.csv), [front.json](front.json), [table_2_4.csv](table_2_4.csv).\n",
    );
    for (name, svg) in figures(outcome)? {
        report.add_file(name, svg)?;
    }
    let drawings = design_drawings(outcome)?;
    if !drawings.is_empty() {
        md.push_str("\nThe Table 2.4 designs at their home posture under our model (actuated sliders in red, the regular workspace shaded):\n\n");
        for (name, svg) in drawings {
            let _ = writeln!(md, "![{name}]({name})");
            report.add_file(name, svg)?;
        }
    }
    let vars = &VARIABLE_NAMES[..];
    let (obj, con) = (&outcome.objective_names, &outcome.constraint_names);
    report.add_file("front.csv", to_csv(&outcome.front, vars, obj, con))?;
    report.add_file("front.json", to_json(&outcome.front, vars, obj, con))?;
    let study = Prr3Study::new(outcome.params.clone())?;
    let problem = Synthesis::new(study);
    let table: Vec<DesignRecord> = outcome
        .thesis_designs
        .iter()
        .map(|t| problem.assess(&with_mode(&t.x, &outcome.params)))
        .collect();
    report.add_file("table_2_4.csv", to_csv(&table, vars, obj, con))?;
    if !outcome.front.is_empty() {
        let _ = writeln!(
            md,
            "\nExplore the Pareto set (scatter, parallel coordinates, each design drawn at its \
             home posture): open [explorer.html](explorer.html) in a browser.\n"
        );
        report.add_file("explorer.html", explorer(outcome, problem.family())?)?;
    }
    report.markdown = md;
    Ok(report)
}

/// The explorer page of the Pareto set: the design variables, the objectives and the
/// constraints of each design, and its drawing at its home posture with its regular workspace.
///
/// # Errors
/// Those of the kinematics (none for a design whose home posture was found admissible).
fn explorer(outcome: &Prr3StudyOutcome, study: &Prr3Study) -> Result<String> {
    let mut e = Explorer::new("3-PRR Pareto set (thesis ch. 2, problem 2.55)");
    let n_x = outcome.front.first().map_or(0, |d| d.x.len());
    for k in 0..n_x {
        e = match VARIABLE_NAMES.get(k) {
            Some(name) => e.column(name, "m", ColumnKind::Variable),
            None => e.column("working mode", "", ColumnKind::Variable),
        };
    }
    for o in study.objectives() {
        e = e.column(o.name, o.unit, ColumnKind::Objective);
    }
    for name in &outcome.constraint_names {
        e = e.column(name, "", ColumnKind::Constraint);
    }
    for (i, d) in outcome.front.iter().enumerate() {
        let values: Vec<f64> =
            d.x.iter()
                .chain(&d.objectives)
                .chain(&d.constraints)
                .copied()
                .collect();
        let name = format!("design {}", i + 1);
        let drawing = design_drawing(&name, &d.x, &study.evaluate(&d.x))?;
        e = e.row(&name, &values, drawing.map(|d| d.to_svg(480.0, 420.0)));
    }
    Ok(e.to_html())
}

/// The drawing of the design `x` (`[R, r, L_b, ...]`) evaluated as `evaluation`, at its home
/// posture in its working mode with its regular workspace; `None` without a home posture.
///
/// # Errors
/// Those of the kinematics.
fn design_drawing(
    name: &str,
    x: &[f64],
    evaluation: &Prr3Evaluation,
) -> Result<Option<pkm_report::drawing::Drawing>> {
    let (Some(home), [big_r, r, l_b, ..]) = (evaluation.home, x) else {
        return Ok(None);
    };
    let robot = Prr3::new(*big_r, *r, *l_b)?;
    let title = format!(
        "{name} at home (x_c, y_c, phi_c) = ({:.3} m, {:.3} m, {:.1} deg)",
        home[0],
        home[1],
        home[2].to_degrees()
    );
    let mut d = drawings::drawing_at(
        &title,
        &robot,
        &Vector3::from(home),
        WorkingMode(evaluation.working_mode),
    )?;
    if let Some(r_w) = evaluation.workspace_radius {
        d.overlays.push(drawings::circle(
            &format!("regular workspace, R_w = {r_w:.3} m"),
            [home[0], home[1]],
            r_w,
        ));
    }
    Ok(Some(d))
}

/// Drawings `design_I.svg`, ... of the Table 2.4 designs that have a home posture under our
/// model, at that posture in their working mode, with the regular workspace (the disc of
/// radius `R_w` about the home position) overlaid.
///
/// # Errors
/// Those of the kinematics (none for a design whose home posture was found admissible).
fn design_drawings(outcome: &Prr3StudyOutcome) -> Result<Vec<(String, String)>> {
    let mut out = Vec::new();
    for t in &outcome.thesis_designs {
        let name = format!("Design {} of Table 2.4", t.name);
        if let Some(d) = design_drawing(&name, &t.x, &t.ours)? {
            out.push((format!("design_{}.svg", t.name), d.to_svg(640.0, 560.0)));
        }
    }
    Ok(out)
}

/// Figures 2.8, 2.9 and 2.11 as `(file name, SVG)`.
fn figures(outcome: &Prr3StudyOutcome) -> Result<Vec<(&'static str, String)>> {
    let points: Vec<([f64; 2], &DesignRecord)> = outcome
        .front
        .iter()
        .filter_map(|d| Some((outcome.mass_radius(d)?, d)))
        .collect();
    let fig_2_8 = Plot {
        title: "Pareto front of the 3-PRR (fig. 2.8)".to_string(),
        x_label: "m_t [kg]".to_string(),
        y_label: "R_w [m]".to_string(),
        series: vec![
            Series {
                name: "our front".to_string(),
                points: points.iter().map(|p| p.0).collect(),
                style: Style::Markers,
            },
            Series {
                name: "Table 2.4 (thesis values)".to_string(),
                points: TABLE_2_4.iter().map(|t| [t.2, t.3]).collect(),
                style: Style::Highlight,
            },
            Series {
                name: "Table 2.4 under our model".to_string(),
                points: outcome
                    .thesis_designs
                    .iter()
                    .filter_map(|t| Some([t.ours.moving_mass?, t.ours.workspace_radius?]))
                    .collect(),
                style: Style::Highlight,
            },
        ],
    };
    let fig_2_9 = Plot {
        title: "Design variables against R_w (fig. 2.9)".to_string(),
        x_label: "R_w [m]".to_string(),
        y_label: "variable [m]".to_string(),
        series: VARIABLE_NAMES
            .iter()
            .enumerate()
            .map(|(k, name)| {
                let mut pts: Vec<[f64; 2]> = points
                    .iter()
                    .filter_map(|(p, d)| Some([p[1], *d.x.get(k)?]))
                    .collect();
                pts.sort_by(|a, b| a[0].total_cmp(&b[0]));
                Series {
                    name: (*name).to_string(),
                    points: pts,
                    style: Style::Line,
                }
            })
            .collect(),
    };
    let columns: Vec<Vec<f64>> = (0..SCATTER_NAMES.len())
        .map(|j| {
            points
                .iter()
                .map(|(p, d)| {
                    if j < 2 {
                        p[j]
                    } else {
                        d.x.get(j - 2).copied().unwrap_or(f64::NAN)
                    }
                })
                .collect()
        })
        .collect();
    let empty = vec![vec![f64::NAN; SCATTER_NAMES.len()]; SCATTER_NAMES.len()];
    let correlation = outcome.correlation.as_ref().unwrap_or(&empty);
    if correlation.len() != SCATTER_NAMES.len() {
        return Err(DesignError::DimensionMismatch {
            expected: SCATTER_NAMES.len(),
            found: correlation.len(),
        }
        .into());
    }
    Ok(vec![
        ("fig_2_8.svg", fig_2_8.to_svg(720.0, 480.0)),
        ("fig_2_9.svg", fig_2_9.to_svg(720.0, 480.0)),
        (
            "fig_2_11.svg",
            scatter_matrix(&SCATTER_NAMES, &columns, correlation, 110.0),
        ),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A study whose front is emptied says so in its report: no "0 of 0 ... (100.0 %)"
    /// sentence, no NaN correlation, and the figures still render.
    #[test]
    fn an_empty_front_is_reported_as_empty() -> Result<()> {
        let params = Prr3StudyParams {
            relative_step: 1.0 / 10.0,
            orientation_samples: 3,
            ..Default::default()
        };
        let budget = Budget {
            population: 8,
            generations: 2,
        };
        let mut outcome = run_prr3_study(&params, budget, 1, None)?;
        outcome.front.clear();
        outcome.verified = 0;
        outcome.correlation = None;
        let report = prr3_report(&outcome)?;
        assert!(report.markdown.contains("The Pareto set is empty"));
        assert!(!report.markdown.contains("0 of 0"));
        assert!(!report.markdown.contains("NaN"));
        let fig = report
            .files
            .iter()
            .find(|f| f.name == "fig_2_11.svg")
            .map(|f| f.contents.as_str());
        assert!(fig.is_some_and(|svg| svg.contains("empty set") && !svg.contains(">NaN<")));
        Ok(())
    }

    #[test]
    fn an_undefined_correlation_prints_as_not_available() {
        assert_eq!(correlation_cell(f64::NAN), "n/a");
        assert_eq!(correlation_cell(-0.9714), "-0.971");
    }
}
