//! `pkm motors FILE.toml`: motor and belt selection for the Orthoglide 5-axis arm along the
//! test trajectories of sec. 3.2 (the chapter-3 workflow of
//! [`pkm_thesis::motor_selection`] with the user's motors, ratios, screw and checks).

use std::path::Path;

use pkm::kinematics::parameter::{LENGTH_DOMAIN_M, MASS_DOMAIN_KG, SPEED_DOMAIN};
use pkm::kinematics::trajectory::MAX_SAMPLES;
use pkm::motors::{
    BallScrew, BallScrewSpec, Catalogue, Check, InertiaReflection, RATIO_DOMAIN, SizingCriteria,
};
use pkm_report::Report;
use pkm_thesis::motor_selection::{MotorStudyParams, ideal_screw, run as run_study};
use serde::Deserialize;

use crate::config::{Checker, load};
use crate::error::Result;

/// The file `pkm motors` reads.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorsConfig {
    /// The candidates.
    pub candidates: CandidatesConfig,
    /// The ball screw (default: Table 3.12 without friction, efficiency 1).
    pub screw: Option<ScrewConfig>,
    /// The sizing checks.
    #[serde(default)]
    pub criteria: CriteriaConfig,
    /// The test trajectories.
    pub trajectories: TrajectoriesConfig,
}

/// Motors and ratios to try.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CandidatesConfig {
    /// A catalogue file (TOML or CSV, pkm-motors' format), relative to this file; default:
    /// the embedded catalogue.
    pub catalogue: Option<String>,
    /// Motor names.
    pub motors: Vec<String>,
    /// Belt ratios `eta`.
    pub ratios: Vec<f64>,
    /// How the drive inertia enters the force: `"EnergyConsistent"` (default) or
    /// `"ThesisEq322"` (eq. 3.22 as printed), pkm-motors' [`InertiaReflection`].
    #[serde(default)]
    pub inertia_reflection: InertiaReflection,
}

/// A ball screw (Table 3.12 fields).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScrewConfig {
    /// Diameter (m).
    pub diameter_m: f64,
    /// Length (m).
    pub length_m: f64,
    /// Lead (m per revolution).
    pub lead_m: f64,
    /// Density (kg/m^3), default 7870.
    pub density_kg_per_m3: Option<f64>,
    /// Friction moment (N m), default 0.
    #[serde(default)]
    pub friction_torque_nm: f64,
    /// Efficiency in (0, 1], default 1.
    pub efficiency: Option<f64>,
}

/// The sizing checks.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriteriaConfig {
    /// Factor on the rotor inertia of (3.23), default 1.5.
    pub inertia_factor: Option<f64>,
    /// Checks, by the names of pkm-motors' [`Check`] (`ReflectedInertia`, `DirectInertia`,
    /// `OutputSpeed`, `MaxSpeed`, `PeakTorque`, `RmsTorque`, `PeakPower`); default those of
    /// the thesis.
    pub checks: Option<Vec<Check>>,
}

/// Traj-I and Traj-II of sec. 3.2.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoriesConfig {
    /// Radii (m).
    pub radii_m: Vec<f64>,
    /// Speed `V_p` (m/s); also the speed the drives must reach.
    pub speed_m_per_s: f64,
    /// Samples per trajectory.
    pub samples: i64,
    /// Mass added to the wrist (kg), default 0.
    #[serde(default)]
    pub extra_mass_kg: f64,
}

/// Maps the file onto [`MotorStudyParams`].
fn params(file: &Path, cfg: &MotorsConfig) -> Result<MotorStudyParams> {
    let c = Checker::new(file);
    let catalogue = match &cfg.candidates.catalogue {
        Some(path) => Catalogue::from_path(c.relative(path))?,
        None => Catalogue::embedded()?,
    };
    if cfg.candidates.motors.is_empty() {
        return Err(c.error("candidates.motors", "[]", "must not be empty"));
    }
    for (i, name) in cfg.candidates.motors.iter().enumerate() {
        if catalogue.motor(name).is_err() {
            return Err(c.error(
                &format!("candidates.motors[{i}]"),
                format!("{name:?}"),
                "no motor of that name in the catalogue",
            ));
        }
    }
    let ratios = c.list("candidates.ratios", &cfg.candidates.ratios, |f, v| {
        c.within(f, v, RATIO_DOMAIN)
    })?;
    let screw = match &cfg.screw {
        None => ideal_screw()?,
        Some(s) => BallScrew::new(BallScrewSpec {
            diameter: c.positive("screw.diameter_m", s.diameter_m)?,
            length: c.positive("screw.length_m", s.length_m)?,
            lead: c.positive("screw.lead_m", s.lead_m)?,
            density: c.positive(
                "screw.density_kg_per_m3",
                s.density_kg_per_m3.unwrap_or(7870.0),
            )?,
            friction_torque: c.non_negative("screw.friction_torque_nm", s.friction_torque_nm)?,
            efficiency: c.fraction("screw.efficiency", s.efficiency.unwrap_or(1.0))?,
        })?,
    };
    let t = &cfg.trajectories;
    let speed = c.within("trajectories.speed_m_per_s", t.speed_m_per_s, SPEED_DOMAIN)?;
    let samples = c.positive_int("trajectories.samples", t.samples)?;
    if samples < 2 {
        return Err(c.error("trajectories.samples", samples, "must be at least 2"));
    }
    if samples > MAX_SAMPLES {
        return Err(c.error(
            "trajectories.samples",
            samples,
            "must be at most 1000000 (the trajectory sampling budget)",
        ));
    }
    let defaults = pkm_thesis::motor_selection::criteria();
    let criteria = SizingCriteria {
        inertia_factor: c.positive(
            "criteria.inertia_factor",
            cfg.criteria
                .inertia_factor
                .unwrap_or(defaults.inertia_factor),
        )?,
        required_speed: Some(speed),
        checks: match &cfg.criteria.checks {
            Some(list) if list.is_empty() => {
                return Err(c.error("criteria.checks", "[]", "must not be empty"));
            }
            Some(list) => list.clone(),
            None => defaults.checks,
        },
    };
    Ok(MotorStudyParams {
        motors: MotorStudyParams::motors_from(&catalogue, &cfg.candidates.motors)?,
        ratios,
        screw,
        reflection: cfg.candidates.inertia_reflection,
        criteria,
        radii: c.list("trajectories.radii_m", &t.radii_m, |f, v| {
            c.within(f, v, LENGTH_DOMAIN_M)
        })?,
        speed,
        samples,
        // a change of the wrist mass, either sign, of at most the largest mass
        extra_mass: c.within(
            "trajectories.extra_mass_kg",
            t.extra_mass_kg,
            (-MASS_DOMAIN_KG.1, MASS_DOMAIN_KG.1),
        )?,
    })
}

/// Result of `pkm motors`: the report and the JSON summary.
pub fn run(file: &Path) -> Result<(Report, serde_json::Value)> {
    let cfg: MotorsConfig = load(file)?;
    let study = run_study(&params(file, &cfg)?)?;
    let mut report = Report::new();
    report.markdown = format!("# Motor selection: {}\n\n", file.display());
    report.append(study.report()?)?;
    let candidates: Vec<serde_json::Value> = study
        .selection
        .candidates
        .iter()
        .map(|c| {
            serde_json::json!({
                "label": c.label,
                "passed": c.passed(),
                "worst_margin": c.worst_margin(),
            })
        })
        .collect();
    let summary = serde_json::json!({
        "choice": study.selection.choice().map(|c| c.label.clone()),
        "candidates": candidates,
    });
    Ok((report, summary))
}
