#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod body;
pub mod chain;
pub mod error;
pub mod inverse;
pub mod kinematics;
pub mod load;
pub mod mechanisms;
pub mod orienter;
pub mod state;
pub mod validation;

pub use nalgebra as na;

pub use body::RigidBody;
pub use chain::{ChainBody, ChainDynamics};
pub use error::{DynamicsError, Result};
pub use inverse::{DynamicsSample, InverseDynamics};
pub use kinematics::{BodyKinematics, BodyMotion};
pub use load::{CuttingForces, ExternalWrench, Gravity, THESIS_GRAVITY, cutting_wrench};
pub use mechanisms::{
    OrthoglideDynamics, OrthoglideDynamicsParams, OrthoglideMasses, OrthoglideSample, Prr3Dynamics,
    Prr3Masses, WristDynamics, WristDynamicsParams,
};
pub use orienter::OrienterDynamics;
pub use state::MotionState;
