//! The bodies of the thesis mechanisms: each type here implements
//! [`BodyKinematics`](crate::BodyKinematics) and [`InverseDynamics`](crate::InverseDynamics)
//! on a kinematic model of `pkm-kinematics`.

pub mod orthoglide;
mod prr3;
pub mod wrist;

pub use orthoglide::{
    CuttingForces, OrthoglideDynamics, OrthoglideDynamicsParams, OrthoglideMasses, OrthoglideSample,
};
pub use prr3::{Prr3Dynamics, Prr3Masses};
pub use wrist::{
    MomentBalance, NewtonEulerSolution, WristDynamics, WristDynamicsParams, WristLink,
};
