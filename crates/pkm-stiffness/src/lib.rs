#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod accuracy;
pub mod beam;
pub mod chain;
pub mod error;
pub mod frequency;
pub mod material;
pub mod msa;
pub mod orthoglide;
pub mod prr3;
pub mod section;
pub mod six_vector;
pub mod validation;
pub mod vjm;

pub use nalgebra as na;

pub use accuracy::{
    AccuracyRequirements, PlanarStiffness, StiffnessRange, deflection, planar_stiffness,
    stiffness_range,
};
pub use beam::Beam;
pub use chain::ChainStiffness;
pub use error::{Result, StiffnessError};
pub use frequency::{NaturalModes, natural_frequencies};
pub use material::{Material, MaterialSpec};
pub use msa::{FrameStructure, NodeId, SPARSE_FROM_DOF, Solver};
pub use orthoglide::{OrthoglideStiffness, OrthoglideStiffnessSpec, TranslationalStiffness};
pub use prr3::{ActuatorStiffness, Prr3Mesh, Prr3Stiffness, Prr3StiffnessSpec};
pub use section::{CrossSection, SectionShape};
pub use vjm::{JointAxis, JointKind, Leg, LegElement, LegJacobians, VjmModel};

use pkm_kinematics::Vector;

/// A mechanism's Cartesian stiffness model.
pub trait StiffnessModel<const N: usize> {
    /// The 6x6 Cartesian stiffness matrix `K` (eq. 2.4, 2.37) at the assembled configuration
    /// `(x, q)` of a mechanism with `N` operational and joint coordinates: base axes, at the
    /// platform reference point, ordered `(rot_x, rot_y, rot_z, x, y, z)` (angular first, see
    /// [`six_vector`]): units N m/rad, N/rad (couplings), N/m.
    ///
    /// # Errors
    /// A model-specific [`StiffnessError`] (non-finite input, unassembled configuration, ...).
    fn cartesian_stiffness(&self, x: &Vector<N>, q: &Vector<N>) -> Result<nalgebra::Matrix6<f64>>;
}
