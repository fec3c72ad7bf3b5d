//! Beyond the thesis (its future work, sec. 4.5), as a part of the chapter-4 study
//! ([`crate::path_placement::run`]): the stiffness along the path of the 0.03 m x 0.06 m rectangle,
//! placed for the smallest energy and for the smallest compliance, and a 5-axis path, Traj-II
//! of sec. 3.2.2, placed for the smallest energy on the Orthoglide 5-axis with its wrist.
//!
//! The stiffness model's sections and actuator stiffness and the 5-axis motors' electric
//! constants are ASSUMED (see `pkm_stiffness::OrthoglideStiffnessSpec::assumed_3axis` and
//! [`pkm_pathplace::orthoglide::orthoglide_5axis_arm_drive`]).

use std::fmt::Write;

use nalgebra::Vector3;
use pkm_dynamics::{OrthoglideDynamics, WristDynamics};
use pkm_kinematics::trajectory::TrajectoryII;
use pkm_moo::LocalOptions;
use pkm_report::markdown_table;
use pkm_stiffness::OrthoglideStiffness;

use crate::error::Result;
use crate::path_placement::{StudyBudget, cell, placement_text};
use pkm_moo::Sense;
use pkm_pathplace::orthoglide::{
    FEED_RATE, SAMPLING_STEP, STUDY_REGENERATION, orthoglide_3axis_rectangle,
    orthoglide_5axis_problem,
};
use pkm_pathplace::{
    FiveAxisProblem, MonoResult, Objective, Placement, PlacementReport, ToolPath, place_mono,
};

/// Traj-II of the 5-axis case: radius (m), tool angle from the vertical (deg), speed (m/s)
/// and tool length (m).
pub const TRAJ_II: (f64, f64, f64, f64) = (0.05, 30.0, 0.3, 0.08);

/// The reference placement of the 5-axis case: the tip circle 0.05 m below the cube centre's
/// height, `phi = 0` (m, rad).
pub const FIVE_AXIS_REFERENCE: [f64; 6] = [0.0, 0.0, -0.05, 0.0, 0.0, 0.0];

/// The 5-axis case: Traj-II ([`TRAJ_II`], centred on `O_p`, sampled every
/// [`SAMPLING_STEP`]) on the Orthoglide 5-axis ([`orthoglide_5axis_problem`]).
///
/// # Errors
/// None in practice (the parameters are valid).
pub fn five_axis_problem() -> Result<FiveAxisProblem<OrthoglideDynamics, WristDynamics>> {
    let (radius, gamma, speed, tool_length) = TRAJ_II;
    let traj = TrajectoryII::new(Vector3::zeros(), radius, gamma.to_radians(), speed)?;
    Ok(orthoglide_5axis_problem(
        ToolPath::from_trajectory(&traj, SAMPLING_STEP)?,
        tool_length,
    )?)
}

/// What the beyond-the-thesis part of the study computes.
#[derive(Clone, Debug, PartialEq)]
pub struct BeyondResults {
    /// The 0.03 m x 0.06 m rectangle at 0.66 m/s placed for the smallest energy; reports
    /// with the stiffness along the path.
    pub energy_optimum: MonoResult,
    /// The same rectangle placed for the smallest compliance `1/k_min`
    /// ([`Objective::Compliance`]).
    pub stiffness_optimum: MonoResult,
    /// Traj-II ([`TRAJ_II`]) on the Orthoglide 5-axis placed for the smallest energy.
    pub five_axis: MonoResult,
    /// The 5-axis problem at [`FIVE_AXIS_REFERENCE`].
    pub five_axis_reference: PlacementReport,
}

/// Runs the three multi-start searches with the budget's starts, evaluations per start and
/// resource limits.
///
/// # Errors
/// Those of the problems' set-up, of [`place_mono`] and of the reference evaluation.
pub fn run(budget: &StudyBudget, seed: u64) -> Result<BeyondResults> {
    let starts = budget.starts;
    let options = LocalOptions {
        max_evaluations: budget.evaluations_per_start,
        ..LocalOptions::default()
    };
    let rectangle = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)?
        .with_stiffness(OrthoglideStiffness::assumed_3axis()?)
        .with_resource_limits(budget.limits);
    let five = five_axis_problem()?.with_resource_limits(budget.limits);
    Ok(BeyondResults {
        energy_optimum: place_mono(
            &rectangle,
            Objective::Energy,
            Sense::Minimize,
            starts,
            options,
            seed,
        )?,
        stiffness_optimum: place_mono(
            &rectangle,
            Objective::Compliance,
            Sense::Minimize,
            starts,
            options,
            seed.wrapping_add(1),
        )?,
        five_axis: place_mono(
            &five,
            Objective::Energy,
            Sense::Minimize,
            starts,
            options,
            seed.wrapping_add(2),
        )?,
        five_axis_reference: five.evaluate(&FIVE_AXIS_REFERENCE)?,
    })
}

/// The Markdown section of the results.
#[must_use]
pub fn markdown(results: &BeyondResults) -> String {
    let mode = STUDY_REGENERATION;
    let mut md = String::from(
        "### Beyond the thesis: stiffness along the path, and a 5-axis path\n\nThe 0.03 m x \
         0.06 m rectangle placed for the smallest energy and for the smallest compliance \
         `1/k_min` (the smallest eigenvalue `k_min` of the translational stiffness over the \
         path; `delta_max`, the largest deflection under the cutting force). The stiffness \
         model's sections and actuator stiffness are ASSUMED.\n\n",
    );
    let rows: Vec<Vec<String>> = [
        ("smallest energy", &results.energy_optimum),
        ("smallest compliance", &results.stiffness_optimum),
    ]
    .iter()
    .map(|(name, mono)| match &mono.best {
        Some(r) => vec![
            (*name).to_owned(),
            placement_text(&r.placement),
            format!("{:.2}", r.total_energy(mode)),
            cell(r.stiffness.map(|s| s.min_stiffness), 0),
            cell(r.stiffness.map(|s| s.max_deflection * 1e6), 1),
            format!("{} of {}", mono.n_agreeing, mono.n_starts),
        ],
        None => vec![
            (*name).to_owned(),
            "no feasible placement".to_owned(),
            "-".to_owned(),
            "-".to_owned(),
            "-".to_owned(),
            format!("0 of {}", mono.n_starts),
        ],
    })
    .collect();
    md.push_str(&markdown_table(
        &[
            "placement for",
            "(x, y, z, phi deg)",
            "E_t [J]",
            "k_min [N/m]",
            "delta_max [um]",
            "starts within 1 %",
        ],
        &rows,
    ));
    let (radius, gamma, speed, tool_length) = TRAJ_II;
    let _ = writeln!(
        md,
        "\nTraj-II (radius {radius} m, tool {gamma} deg from the vertical, {speed} m/s, tool \
         length {tool_length} m, cutting forces of sec. 4.3.2 at the tip) on the Orthoglide \
         5-axis, energy of each motor (arm X, Y, Z, then the wrist's two); the motors' \
         electric constants are ASSUMED.\n"
    );
    let five_rows: Vec<Vec<String>> = [
        ("reference", Some(&results.five_axis_reference)),
        ("smallest energy", results.five_axis.best.as_ref()),
    ]
    .iter()
    .map(|(name, r)| match r {
        Some(r) => {
            let mut row = vec![(*name).to_owned(), placement_text(&r.placement)];
            row.extend(r.energy.iter().map(|e| format!("{:.2}", e.total(mode))));
            row.push(format!("{:.2}", r.total_energy(mode)));
            row.push(if r.is_feasible() { "yes" } else { "no" }.to_owned());
            row
        }
        None => vec![(*name).to_owned(), "no feasible placement".to_owned()],
    })
    .collect();
    md.push_str(&markdown_table(
        &[
            "placement",
            "(x, y, z, phi deg)",
            "E_1 [J]",
            "E_2 [J]",
            "E_3 [J]",
            "E_4 [J]",
            "E_5 [J]",
            "E_t [J]",
            "feasible",
        ],
        &five_rows,
    ));
    let _ = writeln!(
        md,
        "\n{} of {} starts within 1 % of the best 5-axis placement.\n",
        results.five_axis.n_agreeing, results.five_axis.n_starts
    );
    md
}
