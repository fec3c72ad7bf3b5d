#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod error;
pub mod evaluate;
pub mod five_axis;
pub mod model;
pub mod optimize;
pub mod orthoglide;
pub mod path;
pub mod variables;

pub use error::{PathPlaceError, Result};
pub use evaluate::{PathStiffness, Placement, PlacementProblem, PlacementReport, Violation};
pub use five_axis::{FiveAxisProblem, Orienter, ToolPath};
pub use model::{
    ActuatorLimits, CuttingLoad, PlacementDynamics, PlacementSample, PlacementStiffness,
};
pub use optimize::{
    Extremes, FourObjectives, MonoResult, MultiResult, Objective, SingleObjective, check_multi,
    check_scan, place_mono, place_multi, scan,
};
pub use path::PathSamples;
/// The direction of an objective (defined in `pkm-moo`, re-exported for the studies here).
pub use pkm_moo::Sense;
pub use variables::{Bound, PlacementVariables, VARIABLE_NAMES, placement_of};
