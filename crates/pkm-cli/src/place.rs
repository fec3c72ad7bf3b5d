//! `pkm place FILE.toml`: the Orthoglide 3-axis path placement study of chapter 4 (Table 4.4
//! for the user's rectangle widths, Table 4.6, the energy maps) with the user's budgets,
//! through `pkm_pathplace::study`.

use std::path::Path;

use pkm::kinematics::ResourceLimits;
use pkm_report::Report;
use pkm_thesis::path_placement::{self as study, Progress, StudyBudget, StudyParams, StudyResults};
use serde::Deserialize;

use crate::Settings;
use crate::config::{Checker, load};
use crate::error::Result;
use crate::progress;

/// The file `pkm place` reads.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaceConfig {
    /// Rectangles and budgets.
    pub study: PlaceStudyConfig,
}

/// Rectangles and budgets.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaceStudyConfig {
    /// Widths `W` (m) of the rectangles `W x 2W` (Table 4.4).
    pub widths_m: Vec<f64>,
    /// Starts of each multi-start local search.
    pub starts: i64,
    /// Evaluations of each local search.
    pub evaluations_per_start: i64,
    /// NSGA-III population (Table 4.6).
    pub population: i64,
    /// NSGA-III generations.
    pub generations: i64,
    /// Grid points per axis of the energy maps.
    pub map_resolution: i64,
}

/// Maps the file onto [`StudyParams`], each search within `limits`.
fn params(
    file: &Path,
    cfg: &PlaceConfig,
    seed: u64,
    limits: ResourceLimits,
) -> Result<StudyParams> {
    let c = Checker::new(file);
    let s = &cfg.study;
    Ok(StudyParams {
        budget: StudyBudget {
            starts: c.positive_int("study.starts", s.starts)?,
            evaluations_per_start: c
                .positive_int("study.evaluations_per_start", s.evaluations_per_start)?,
            population: c.positive_int("study.population", s.population)?,
            generations: c.positive_int("study.generations", s.generations)?,
            map_resolution: c.positive_int("study.map_resolution", s.map_resolution)?,
            limits,
        },
        seed,
        widths: c.list("study.widths_m", &s.widths_m, |f, v| c.positive(f, v))?,
    })
}

/// Runs the study of `params` with a progress bar per stage.
pub fn placement(params: &StudyParams, show_progress: bool) -> Result<StudyResults> {
    let bar = progress::bar(1, "path placement", show_progress);
    let observer = |p: Progress| {
        bar.set_message(format!("path placement: {:?}", p.stage));
        bar.set_length(p.total as u64);
        bar.set_position(p.done as u64);
    };
    let results = study::run(params, Some(&observer))?;
    bar.finish_and_clear();
    Ok(results)
}

/// The JSON summary of a placement study.
#[must_use]
pub fn summary(results: &StudyResults) -> serde_json::Value {
    let rows: Vec<serde_json::Value> = results
        .table_4_4
        .iter()
        .map(|r| {
            serde_json::json!({
                "width_m": r.width,
                "length_m": r.length,
                "energy_min_j": r.energies.map(|e| e.0),
                "energy_max_j": r.energies.map(|e| e.1),
                "gain_percent": r.gain(),
            })
        })
        .collect();
    let mode = pkm::pathplace::orthoglide::STUDY_REGENERATION;
    let best = |mono: &pkm::pathplace::MonoResult| {
        mono.best.as_ref().map(|r| {
            serde_json::json!({
                "placement": r.placement,
                "energy_j": r.total_energy(mode),
                "min_stiffness_n_per_m": r.stiffness.map(|s| s.min_stiffness),
                "max_deflection_m": r.stiffness.map(|s| s.max_deflection),
            })
        })
    };
    let beyond = &results.beyond;
    serde_json::json!({
        "table_4_4": rows,
        "pareto_placements": results.table_4_6.front.len(),
        "beyond_the_thesis": {
            "energy_optimum": best(&beyond.energy_optimum),
            "stiffness_optimum": best(&beyond.stiffness_optimum),
            "five_axis_optimum": best(&beyond.five_axis),
            "five_axis_reference_energy_j": beyond.five_axis_reference.total_energy(mode),
        },
    })
}

/// Result of `pkm place` with `settings`: the report and the JSON summary.
pub fn run(file: &Path, settings: Settings) -> Result<(Report, serde_json::Value)> {
    let cfg: PlaceConfig = load(file)?;
    let params = params(file, &cfg, settings.seed, settings.limits)?;
    let results = placement(&params, settings.progress)?;
    let mut report = Report::new();
    report.markdown = format!("# Path placement: {}\n\n", file.display());
    report.append(study::report(&results)?)?;
    Ok((report, summary(&results)))
}
