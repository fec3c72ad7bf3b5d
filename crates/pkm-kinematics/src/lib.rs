#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod chain;
mod checked;
pub mod composition;
pub mod error;
pub mod indices;
pub mod linalg;
pub mod mechanism;
pub mod mechanisms;
pub mod parameter;
pub mod skeleton;
pub mod trajectory;
pub mod validation;
pub mod workspace;

pub use nalgebra as na;

pub use chain::{ChainMechanism, ChainModel, MechanismDescription};
pub use error::{KinematicsError, Result, Singularity};
pub use indices::{
    SingularityDistance, condition_number, inverse_condition_number, manipulability,
    singularity_distance,
};
pub use linalg::{Matrix, Vector};
pub use mechanism::{
    CoordinateKind, Jacobians, JointLimits, Mechanism, NewtonSettings, WorkingMode,
    normalize_jacobian,
};
pub use mechanisms::wrist::{
    BodyRates, DirectionMotion, SphericalWrist, SphericalWristParams, WristBody, WristMotion,
};
pub use mechanisms::{Orthoglide, OrthoglideParams, Prr3, Prr3Leg, Prr3Params};
pub use parameter::{ParameterError, ensure_length, ensure_non_negative, ensure_positive};
pub use workspace::{
    OrientationRange, RegularShape, RegularWorkspace, RegularWorkspaceSearch, regular_workspace,
};
