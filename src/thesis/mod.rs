//! The thesis' named presets and studies (Ur-Rehman 2009).
//!
//! Every preset is built from the numbers its crate already holds (the constructors cite the
//! thesis tables); this module only gives them one place and one name:
//!
//! | chapter | preset | built from |
//! |---|---|---|
//! | 2 | [`prr3_bounds`]: `R, r, L_b` in `[0.05, 4]` m, `r_j, r_p` in `[0, 0.1]` m (Table 2.2) | [`Prr3Bounds::thesis`] |
//! | 2 | [`prr3_material`]: steel, `E = 210 GPa`, `7850 kg/m^3` (sec. 2.5.5) | [`Material::steel`] |
//! | 2 | [`prr3_study`]: problem (2.55) with the gaps filled as documented | [`Prr3StudyParams::default`] |
//! | 3 | [`orthoglide_5axis`]: arm of Table 3.11 carrying the wrist of Table 3.3 | [`Orthoglide5::orthoglide_5axis`] |
//! | 3 | [`orthoglide_5axis_arm`]: the arm's dynamic model (Table 3.11 masses) | [`OrthoglideDynamics::orthoglide_5axis`] |
//! | 3 | [`wrist`], [`wrist_dynamics`]: arcs of Table 3.3, Tables 3.6-3.7 | [`SphericalWrist::orthoglide`], [`WristDynamics::orthoglide`] |
//! | 3 | [`catalogue`], [`table_3_13_motors`]: the FFA 20-80, M1-M4 of Table 3.13, the P30B06040D | [`Catalogue::embedded`] |
//! | 3 | [`orthoglide_ball_screw`]: Table 3.12 | [`BallScrew::orthoglide`] |
//! | 4 | [`orthoglide_3axis`]: Tables 4.1-4.3 | [`OrthoglideDynamics::orthoglide_3axis`] |
//!
//! and the chapter-3 study: [`motor_selection`] (sec. 3.4.3-3.4.4, Tables 3.15-3.17).

use pkm_design::{Prr3Bounds, Prr3StudyParams};
use pkm_dynamics::{OrthoglideDynamics, WristDynamics};
use pkm_kinematics::SphericalWrist;
use pkm_kinematics::composition::Orthoglide5;
use pkm_motors::{BallScrew, Catalogue, Motor, MotorsError};
use pkm_stiffness::Material;

pub mod error;
pub mod motor_selection;

pub use error::{Result, ThesisError};

/// Motors M1-M4 of Table 3.13, by their catalogue names.
pub const TABLE_3_13_MOTORS: [&str; 4] = ["MPP0921C", "MPP0922C", "MPP0923D", "MPP1002D"];

/// Bounds of the 3-PRR design variables `[R, r, L_b, r_j, r_p]` (m), Table 2.2.
#[must_use]
pub fn prr3_bounds() -> Prr3Bounds {
    Prr3Bounds::thesis()
}

/// Material of the 3-PRR bars and platform: steel (sec. 2.5.5; `nu = 0.3` assumed).
#[must_use]
pub fn prr3_material() -> Material {
    Material::steel()
}

/// Every parameter of the 3-PRR synthesis (2.55): Table 2.2 bounds, steel, the thresholds of
/// (2.49)-(2.54), and the values the thesis does not give as documented on
/// [`Prr3StudyParams::default`].
#[must_use]
pub fn prr3_study() -> Prr3StudyParams {
    Prr3StudyParams::default()
}

/// The Orthoglide 5-axis of chapter 3: the arm of Table 3.11 carrying the 2-dof spherical
/// wrist of Table 3.3 (a composition of the two mechanisms, zero tool length).
///
/// # Errors
/// None in practice (the table values are valid).
pub fn orthoglide_5axis() -> Result<Orthoglide5> {
    Ok(Orthoglide5::orthoglide_5axis()?)
}

/// Dynamic model of the Orthoglide 5-axis arm (masses of Table 3.11, the 22.86 kg wrist on
/// the platform, gravity along `-Z_b`).
///
/// # Errors
/// None in practice (the table values are valid).
pub fn orthoglide_5axis_arm() -> Result<OrthoglideDynamics> {
    Ok(OrthoglideDynamics::orthoglide_5axis()?)
}

/// The Orthoglide 3-axis of chapter 4 (Tables 4.1-4.3): geometry, joint limits, masses.
///
/// # Errors
/// None in practice (the table values are valid).
pub fn orthoglide_3axis() -> Result<OrthoglideDynamics> {
    Ok(OrthoglideDynamics::orthoglide_3axis()?)
}

/// The wrist of the Orthoglide 5-axis: all arcs `pi/2` (Table 3.3).
#[must_use]
pub fn wrist() -> SphericalWrist {
    SphericalWrist::orthoglide()
}

/// Dynamic model of the wrist: Tables 3.6-3.7 with errata 4-5.
///
/// # Errors
/// None in practice (the table values are physical).
pub fn wrist_dynamics() -> Result<WristDynamics> {
    Ok(WristDynamics::orthoglide()?)
}

/// The embedded motor catalogue: FFA 20-80 (Table 3.7), M1-M4 (Table 3.13), P30B06040D
/// (Table 4.2, electric constants assumed).
///
/// # Errors
/// None in practice (a test of `pkm-motors` parses the embedded file).
pub fn catalogue() -> Result<Catalogue> {
    Ok(Catalogue::embedded()?)
}

/// Motors M1-M4 of Table 3.13, in that order.
///
/// # Errors
/// Those of [`catalogue`].
pub fn table_3_13_motors() -> Result<Vec<Motor>> {
    let catalogue = catalogue()?;
    Ok(TABLE_3_13_MOTORS
        .iter()
        .map(|name| catalogue.motor(name).cloned())
        .collect::<Result<Vec<_>, MotorsError>>()?)
}

/// The Orthoglide ball screw of Table 3.12 (0.025 m diameter, 0.800 m, 0.025 m lead).
#[must_use]
pub fn orthoglide_ball_screw() -> BallScrew {
    BallScrew::orthoglide()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each preset builds, and the values that identify it are those of its table.
    #[test]
    fn presets_build_with_their_table_values() {
        assert_eq!(prr3_bounds().upper, [4.0, 4.0, 4.0, 0.1, 0.1]);
        assert!((prr3_material().density() - 7850.0).abs() < 1e-9);
        assert_eq!(prr3_study().bounds, prr3_bounds());
        assert!(orthoglide_5axis().is_ok());
        assert!(orthoglide_5axis_arm().is_ok());
        assert!(orthoglide_3axis().is_ok());
        assert!(wrist_dynamics().is_ok());
        let motors = table_3_13_motors().unwrap();
        let names: Vec<&str> = motors.iter().map(Motor::name).collect();
        assert_eq!(names, TABLE_3_13_MOTORS);
        // Table 3.13: M3 is rated 1600 W
        assert!((motors[2].rated_power() - 1600.0).abs() < 1e-9);
        assert!(orthoglide_ball_screw().lead() > 0.0);
        let _ = wrist();
    }
}
