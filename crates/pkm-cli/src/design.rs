//! `pkm design FILE.toml`: a 3-PRR dimensional synthesis (problem 2.55) with the user's
//! budget, bounds, material and model settings, through `pkm_thesis::prr3_synthesis`.

use std::path::Path;

use pkm::design::{MIN_INVERSE_CONDITION_DOMAIN, Prr3Bounds, Prr3StudyParams, WorkingModeChoice};
use pkm::kinematics::ResourceLimits;
use pkm::kinematics::parameter::{
    ANGLE_DOMAIN_RAD, DENSITY_DOMAIN_KG_PER_M3, LENGTH_DOMAIN_M, MASS_DOMAIN_KG, MODULUS_DOMAIN_PA,
};
use pkm::stiffness::Material;
use pkm_report::Report;
use pkm_thesis::prr3_synthesis::{Budget, Prr3StudyOutcome, prr3_report, run_prr3_study};
use serde::Deserialize;

use crate::Settings;
use crate::config::{Checker, load};
use crate::error::Result;
use crate::progress;

/// The file `pkm design` reads.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignConfig {
    /// The optimizer's budget.
    pub study: StudyConfig,
    /// Model settings (default: the thesis', [`Prr3StudyParams::default`]).
    #[serde(default)]
    pub model: ModelConfig,
    /// Bounds of `[R, r, L_b, r_j, r_p]` (default: Table 2.2).
    pub bounds: Option<BoundsConfig>,
    /// Material (default: steel).
    pub material: Option<MaterialConfig>,
}

/// The budget of NSGA-II.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyConfig {
    /// Designs per generation.
    pub population: i64,
    /// Generations.
    pub generations: i64,
}

/// Model settings; every field is optional.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelConfig {
    /// Lattice step of the workspace search as a fraction of `R`.
    pub relative_step: Option<f64>,
    /// Orientation samples over `Delta phi`.
    pub orientation_samples: Option<i64>,
    /// `Delta phi` (deg).
    pub orientation_range_deg: Option<f64>,
    /// Smallest admissible `1/kappa(J~)`.
    pub min_inverse_condition: Option<f64>,
    /// Slider mass `m_s` (kg).
    pub slider_mass_kg: Option<f64>,
    /// A fixed working mode `0..=7`.
    pub working_mode: Option<i64>,
    /// The working mode as a sixth design variable instead.
    #[serde(default)]
    pub working_mode_as_variable: bool,
}

/// Design-variable bounds (m).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoundsConfig {
    /// Lower bounds of `[R, r, L_b, r_j, r_p]` (m).
    pub lower_m: [f64; 5],
    /// Upper bounds (m).
    pub upper_m: [f64; 5],
}

/// An isotropic material.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialConfig {
    /// Young modulus `E` (Pa).
    pub youngs_modulus_pa: f64,
    /// Poisson ratio `nu`.
    pub poisson_ratio: f64,
    /// Density (kg/m^3).
    pub density_kg_per_m3: f64,
}

/// Maps the file onto the study parameters (within `limits`) and the budget.
fn params(
    file: &Path,
    cfg: &DesignConfig,
    limits: ResourceLimits,
) -> Result<(Prr3StudyParams, Budget)> {
    let c = Checker::new(file);
    let budget = Budget {
        population: c.positive_int("study.population", cfg.study.population)?,
        generations: c.positive_int("study.generations", cfg.study.generations)?,
    };
    let mut p = pkm::design::Prr3StudyParams {
        limits,
        ..Prr3StudyParams::default()
    };
    let m = &cfg.model;
    if let Some(v) = m.relative_step {
        p.relative_step = c.fraction("model.relative_step", v)?;
    }
    if let Some(v) = m.orientation_samples {
        p.orientation_samples = c.positive_int("model.orientation_samples", v)?;
    }
    if let Some(v) = m.orientation_range_deg {
        // the angle domain of the study's `orientation_range`, in degrees
        let max_deg = ANGLE_DOMAIN_RAD.1.to_degrees();
        p.orientation_range = c
            .within("model.orientation_range_deg", v, (0.0, max_deg))?
            .to_radians();
    }
    if let Some(v) = m.min_inverse_condition {
        p.min_inverse_condition = c.within(
            "model.min_inverse_condition",
            v,
            MIN_INVERSE_CONDITION_DOMAIN,
        )?;
    }
    if let Some(v) = m.slider_mass_kg {
        p.slider_mass = c.within("model.slider_mass_kg", v, MASS_DOMAIN_KG)?;
    }
    if let Some(v) = m.working_mode {
        let mode = u32::try_from(v)
            .ok()
            .filter(|&v| v <= 7)
            .ok_or_else(|| c.error("model.working_mode", v, "must be an integer in 0..=7"))?;
        p.working_mode = WorkingModeChoice::Fixed(mode);
    }
    if m.working_mode_as_variable {
        p.working_mode = WorkingModeChoice::DesignVariable;
    }
    if let Some(b) = &cfg.bounds {
        for k in 0..5 {
            let lo = c.non_negative(&format!("bounds.lower_m[{k}]"), b.lower_m[k])?;
            let hi = c.within(
                &format!("bounds.upper_m[{k}]"),
                b.upper_m[k],
                LENGTH_DOMAIN_M,
            )?;
            if hi <= lo {
                return Err(c.error(
                    &format!("bounds.upper_m[{k}]"),
                    hi,
                    "must be above bounds.lower_m",
                ));
            }
        }
        p.bounds = Prr3Bounds {
            lower: b.lower_m,
            upper: b.upper_m,
        };
    }
    if let Some(mat) = &cfg.material {
        let nu = mat.poisson_ratio;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(c.error("material.poisson_ratio", nu, "must lie in (-1, 0.5)"));
        }
        p.material = Material::new(
            c.within(
                "material.youngs_modulus_pa",
                mat.youngs_modulus_pa,
                MODULUS_DOMAIN_PA,
            )?,
            nu,
            c.within(
                "material.density_kg_per_m3",
                mat.density_kg_per_m3,
                DENSITY_DOMAIN_KG_PER_M3,
            )?,
        )
        .map_err(|e| c.error("material", "(table)", &e.to_string()))?;
    }
    Ok((p, budget))
}

/// Runs the synthesis of `params` at `budget` with a progress bar over the generations.
pub fn synthesis(
    params: &Prr3StudyParams,
    budget: Budget,
    seed: u64,
    show_progress: bool,
) -> Result<Prr3StudyOutcome> {
    let bar = progress::bar(
        budget.generations,
        "3-PRR synthesis (NSGA-II)",
        show_progress,
    );
    let mut observer = |generation: usize, _evaluations: usize| bar.set_position(generation as u64);
    let outcome = run_prr3_study(params, budget, seed, Some(&mut observer))?;
    bar.finish_and_clear();
    Ok(outcome)
}

/// The JSON summary of a synthesis.
#[must_use]
pub fn summary(outcome: &Prr3StudyOutcome) -> serde_json::Value {
    serde_json::json!({
        "evaluations": outcome.n_evaluations,
        "failed": outcome.n_failed,
        "pareto_designs": outcome.front.len(),
        "verified_fraction": outcome.verified_fraction(),
        "hypervolume": outcome.hypervolume_ours,
        "elapsed_s": outcome.elapsed_seconds,
    })
}

/// Result of `pkm design` with `settings`: the report and the JSON summary.
pub fn run(file: &Path, settings: Settings) -> Result<(Report, serde_json::Value)> {
    let cfg: DesignConfig = load(file)?;
    let (params, budget) = params(file, &cfg, settings.limits)?;
    let outcome = synthesis(&params, budget, settings.seed, settings.progress)?;
    let mut report = Report::new();
    report.markdown = format!("# 3-PRR synthesis: {}\n\n", file.display());
    report.append(prr3_report(&outcome)?)?;
    Ok((report, summary(&outcome)))
}
