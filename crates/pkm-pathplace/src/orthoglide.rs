//! The Orthoglide 3-axis study of sec. 4.3-4.4: drives, limits, rectangle paths and the
//! placement problem of (4.29)-(4.30).

use std::f64::consts::FRAC_PI_2;

use pkm_dynamics::OrthoglideDynamics;
use pkm_kinematics::WorkingMode;
use pkm_motors::{
    Actuator, BallScrew, BallScrewSpec, Catalogue, DriveChain, Regeneration, Transmission,
};

use crate::error::Result;
use crate::evaluate::PlacementProblem;
use crate::model::{ActuatorLimits, CuttingLoad};
use crate::path::PathSamples;
use crate::variables::PlacementVariables;

/// Feed rate of sec. 4.3.2 and Table 4.6: `V_p = 0.66 m/s` (40 m/min).
pub const FEED_RATE: f64 = 0.66;

/// How the study's energy objective treats regenerated energy: DISSIPATED, i.e. (4.10)
/// integrates the power each motor draws, `max(P_T, 0)`, and the power a braking motor
/// returns is lost (in a brake resistor), not passed to another motor.
///
/// The reading follows from the thesis' own results (docs/validation/pathplace.md): with the
/// signed integral, at the isotropic point (Jacobian about the identity) the Joule energy
/// is invariant under a rotation `phi` of the path (a sum of squared force components) and
/// the electromotive energy is the net work of the cutting forces, the same for every
/// placement, so the strong dependence on `phi` of figs. 4.15-4.16 and Table 4.6 (minimum
/// at 0 deg, maximum at 45 deg) could not appear. Counting only the drawn power, the
/// radial cutting force (215 N across the feed) costs energy wherever two actuators share
/// one side of the rectangle (one drives, the other brakes), which is that dependence.
pub const STUDY_REGENERATION: Regeneration = Regeneration::Dissipated;

/// Sampling step of the study: 1 ms (1 kHz; the thesis does not give its step).
pub const SAMPLING_STEP: f64 = 1e-3;

/// The drive of each Orthoglide 3-axis actuator (ASSUMED, the thesis does not give it): the
/// Sanyo Denki P30B06040D of Table 4.2 (electric constants assumed, see `pkm-motors`'
/// catalogue), coupled directly to a ball screw of the Orthoglide's Table 3.12 geometry
/// (0.025 m diameter, 0.800 m, 0.025 m lead) taken ideal: no friction moment and 100 %
/// efficiency, since the thesis' energy model (4.4)-(4.10) has no drive losses and the
/// 0.5 N m friction of Table 3.12 alone would use 40 % of the 1.274 N m torque limit. At
/// `v_max = 1 m/s` the motor turns at 2400 rpm, below its 3000 rpm rated speed.
///
/// # Errors
/// [`crate::PathPlaceError::Motors`] if the embedded catalogue cannot be read (a build
/// defect).
pub fn orthoglide_3axis_drive() -> Result<DriveChain> {
    let motor = Catalogue::embedded()?.motor("P30B06040D")?.clone();
    let screw = BallScrew::new(BallScrewSpec {
        friction_torque: 0.0,
        efficiency: 1.0,
        ..BallScrew::orthoglide().spec().clone()
    })?;
    Ok(DriveChain::new(
        motor,
        Transmission::direct(),
        Actuator::Linear(screw),
    )?)
}

/// The placement variables of sec. 4.3.2: `O_p` anywhere in the cubic workspace of Table
/// 4.1 (`[Q-, Q+]` on each axis, -0.127 to 0.073 m, erratum 7), `phi` in `[0, 90 deg]`,
/// `theta = psi = 0`. (A rectangle is unchanged by a half turn, and the thesis' Table 4.6
/// only reports angles between 0 and 45 deg; the range is an assumption.)
///
/// # Errors
/// None in practice (the bounds are valid).
pub fn orthoglide_3axis_variables(dynamics: &OrthoglideDynamics) -> Result<PlacementVariables> {
    use pkm_dynamics::BodyKinematics;
    let cube = dynamics.mechanism().workspace();
    PlacementVariables::planar(cube.min, cube.max, 0.0, FRAC_PI_2)
}

/// The placement problem (4.29)-(4.30) for the rectangle `width x length` (m) of sec. 4.3.2
/// at `speed` (m/s), sampled every [`SAMPLING_STEP`], with the cutting forces of sec. 4.3.2,
/// the limits of Table 4.2, the masses of Table 4.3, gravity along `-Z_b` (the default of
/// `pkm-dynamics`; the thesis does not give it) and the energy (4.10) read with
/// [`STUDY_REGENERATION`].
///
/// # Errors
/// [`crate::PathPlaceError::Kinematics`] for a non-positive size or speed.
pub fn orthoglide_3axis_rectangle(
    width: f64,
    length: f64,
    speed: f64,
) -> Result<PlacementProblem<OrthoglideDynamics>> {
    orthoglide_3axis_problem(
        OrthoglideDynamics::orthoglide_3axis()?,
        PathSamples::rectangle(length, width, speed, SAMPLING_STEP)?,
    )
}

/// The Orthoglide 3-axis placement problem of `dynamics` (e.g. without gravity) along
/// `path`, with the drives, limits, variables, cutting load and [`STUDY_REGENERATION`] of
/// the study.
///
/// # Errors
/// As [`orthoglide_3axis_drive`].
pub fn orthoglide_3axis_problem(
    dynamics: OrthoglideDynamics,
    path: PathSamples,
) -> Result<PlacementProblem<OrthoglideDynamics>> {
    let drive = orthoglide_3axis_drive()?;
    let variables = orthoglide_3axis_variables(&dynamics)?;
    Ok(PlacementProblem::new(
        dynamics,
        [drive.clone(), drive.clone(), drive],
        ActuatorLimits::TABLE_4_2,
        WorkingMode(0),
        path,
        variables,
    )?
    .with_cutting(CuttingLoad::ORTHOGLIDE_SEC_4_3_2)
    .with_regeneration(STUDY_REGENERATION))
}
