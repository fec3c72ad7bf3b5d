//! Stiffness of parallel kinematic machines (thesis sec. 2.2.6-2.2.7 and 2.3.5).
//!
//! * [`material`], [`section`], [`beam`]: materials (steel, aluminium), cross-sections
//!   (solid circle as in the thesis, tube, rectangle) and the cantilever compliance (2.35)
//!   with erratum 9 (`G = E / (2 (1 + nu))`, `I_x` the polar moment);
//! * [`vjm`]: the generic virtual joint method (Pashkevich et al. 2009): legs as chains of
//!   rigid transforms, actuated and passive joints and 1-dof or 6-dof virtual springs, their
//!   Jacobians from screw axes, the kinetostatic system (2.33) solved for each leg (2.36),
//!   legs summed (2.37);
//! * [`msa`]: matrix structural analysis, the independent second method;
//! * [`prr3`]: the 3-PRR model of fig. 2.5 and (2.32)-(2.34), with an allocation-free fast
//!   path for design loops;
//! * [`orthoglide`]: the Orthoglide 3-axis (P-R-Pa-R legs, overconstrained): matrix
//!   structural analysis of the whole machine as the reference and a closed-form virtual-joint
//!   fast path with the translational stiffness path placement needs (not in the thesis);
//! * [`accuracy`]: deflections (2.4) and the indices of (2.52)-(2.54);
//! * [`frequency`]: natural frequencies (2.9)-(2.11).
//!
//! Units are SI. 6-D vectors are `(translation; rotation)` for displacements and
//! `(force; moment)` for wrenches, in base-frame axes at the platform reference point.
//!
//! # Example
//! Stiffness of design I of Table 2.4 at the centre, checked against matrix structural
//! analysis, and its accuracy indices (2.54):
//! ```
//! use pkm_kinematics::{Mechanism, Prr3, WorkingMode, na::Vector3};
//! use pkm_stiffness::{AccuracyRequirements, Prr3Stiffness};
//!
//! let model = Prr3Stiffness::thesis(Prr3::new(1.412, 0.319, 0.620)?, 0.026, 0.023)?;
//! let x = Vector3::new(0.02, -0.01, 0.7);
//! let q = model.robot().inverse_kinematics(&x, WorkingMode(0))?;
//! let k = model.stiffness(&x, &q)?;
//! let (frame, platform) = model.msa_structure(&x, &q)?;
//! let k_msa = frame.condensed_stiffness(platform)?;
//! assert!((k - k_msa).norm() < 1e-6 * k.norm());
//! let indices = model.planar_stiffness(&x, &q)?;
//! let g = AccuracyRequirements::thesis().constraints(&indices);
//! assert!(g.iter().all(|v| v.is_finite()));
//! # Ok::<(), pkm_stiffness::StiffnessError>(())
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod accuracy;
pub mod beam;
pub mod error;
pub mod frequency;
pub mod material;
pub mod msa;
pub mod orthoglide;
pub mod prr3;
pub mod section;
pub mod vjm;

pub use nalgebra as na;

pub use accuracy::{
    AccuracyRequirements, PlanarStiffness, StiffnessRange, deflection, planar_stiffness,
    stiffness_range,
};
pub use beam::Beam;
pub use error::{Result, StiffnessError};
pub use frequency::{NaturalModes, natural_frequencies};
pub use material::{Material, MaterialSpec};
pub use msa::{FrameStructure, NodeId};
pub use orthoglide::{OrthoglideStiffness, OrthoglideStiffnessSpec, TranslationalStiffness};
pub use prr3::{ActuatorStiffness, Prr3Stiffness, Prr3StiffnessSpec};
pub use section::{CrossSection, SectionShape};
pub use vjm::{JointAxis, JointKind, Leg, LegElement, LegJacobians, VjmModel};

use pkm_kinematics::Vector;

/// A mechanism's Cartesian stiffness model.
pub trait StiffnessModel<const N: usize> {
    /// The 6x6 Cartesian stiffness matrix `K` (eq. 2.4, 2.37) at the assembled configuration
    /// `(x, q)` of a mechanism with `N` operational and joint coordinates: base axes, at the
    /// platform reference point, ordered `(x, y, z, rot_x, rot_y, rot_z)`.
    ///
    /// # Errors
    /// A model-specific [`StiffnessError`] (non-finite input, unassembled configuration, ...).
    fn cartesian_stiffness(&self, x: &Vector<N>, q: &Vector<N>) -> Result<nalgebra::Matrix6<f64>>;
}
