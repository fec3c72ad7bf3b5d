#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod budget;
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

pub use budget::ResourceLimits;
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
pub use parameter::{
    ParameterError, ensure_acceleration, ensure_angle, ensure_density, ensure_force,
    ensure_inertia, ensure_length, ensure_length_or_zero, ensure_mass, ensure_modulus,
    ensure_non_negative, ensure_positive, ensure_speed, ensure_stiffness, ensure_time,
};
pub use workspace::{
    OrientationRange, RegularShape, RegularWorkspace, RegularWorkspaceSearch, regular_workspace,
};
