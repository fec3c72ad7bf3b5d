//! Mechanisms described as legs of joints: [`MechanismDescription`] (serde, TOML),
//! checked into a [`ChainModel`], whose [`ChainMechanism`] implements [`Mechanism`] with
//! every model derived from the description.
//!
//! A description has named `parameters` (lengths in m, angles in rad), an `operational`
//! space ([`OperationalSpace`]: planar `x, y, phi`; translational `x, y, z`; a pointing
//! direction; a 6-D pose with Z-Y-X angles) and `legs`. A leg is a base mount, a chain of
//! joints (R, P, U, S, C and the parallelogram Pa; exactly one actuated, R or P) each with its
//! axis and the fixed placement `to_next` of the next joint, and its attachment on the
//! platform. Any number may be a formula of the parameters (see [`Value`]): `"R*cos(210deg)"`,
//! `"sqrt(2)*r"`, with `+ - * / ^`, parentheses, `sqrt abs sin cos tan asin acos atan`, the
//! constants `pi` and `deg`, and numbers in degrees as `210deg` (at most 1000 tokens and 64
//! levels of nesting per formula, so that a hostile file cannot exhaust the stack). A leg with a `symmetry`
//! stands for several copies turned about an axis.
//!
//! How each model is derived (loop closure, `A` and `B`, working modes, inverse and forward
//! kinematics) is documented on [`ChainMechanism`].
//!
//! [`Mechanism`]: crate::Mechanism
//!
//! # Reference descriptions
//! `examples/mechanisms/` describes the hand-written models too, and the tests
//! (`tests/chain_reference.rs`, the facade's `tests/chain_tutorial.rs`) check that each
//! description equals its model at random poses, to 1e-9 relative: IK in every working mode
//! (angles modulo `2 pi`), `A` and `B` (up to a scale per row), `J`, `1/kappa` of the
//! normalized Jacobian, and the assembly modes of the forward kinematics:
//! * `prr3.toml`: [`Prr3`](crate::Prr3), same working modes;
//! * `orthoglide.toml`: [`Orthoglide`](crate::Orthoglide) 3-axis with its parallelograms, same
//!   working modes (and its passive joints are those of Annex B);
//! * `wrist.toml`: the [`SphericalWrist`](crate::SphericalWrist) of the Orthoglide 5-axis
//!   (pointing space; two legs `R - R - R` whose joint axes meet at the wrist centre, the last
//!   one the pointing axis; the arcs `alpha_0..alpha_4` are parameters, and other arcs are
//!   checked too): mode `k` is the hand model's `k ^ 1`, and its passive joints are those of
//!   Annex A;
//! * `rpr3.toml`: the tutorial's 3-RPR, its single working mode being mode 7.
//!
//! The forward kinematics of the 3-PRR and the 3-RPR descriptions is complete (a sextic), and
//! so is the wrist's (two cones, in closed form, as the hand model's); the Orthoglide's is a
//! multistart that finds the hand model's modes at the tested poses without a proof (see
//! [`ChainMechanism`]).
//!
//! # Example
//! The 3-PRR of thesis sec. 2.3 (design I of Table 2.4), as `examples/mechanisms/prr3.toml`
//! describes it:
//! ```
//! # #[cfg(feature = "serde")] {
//! use pkm_kinematics::chain::{ChainMechanism, MechanismDescription};
//! use pkm_kinematics::na::Vector3;
//! use pkm_kinematics::{Mechanism, WorkingMode};
//!
//! let description = MechanismDescription::from_toml_str(r#"
//!     name = "3-PRR"
//!     parameters = { R = 1.412, r = 0.319, L = 0.620 }
//!     operational = { space = "planar", characteristic_length = "sqrt(2)*r" }
//!     [[legs]]
//!     base = { position = ["R*cos(210deg)", "R*sin(210deg)", 0] }
//!     platform = { position = ["r*cos(180deg)", "r*sin(180deg)", 0] }
//!     symmetry = { copies = 3, axis = [0, 0, 1], angle = "120deg" }
//!     joints = [
//!         { kind = "P", axis = [1, 0, 0], actuated = true, limits = [0, "sqrt(3)*R"] },
//!         { kind = "R", axis = [0, 0, 1], to_next = { position = ["L", 0, 0] } },
//!         { kind = "R", axis = [0, 0, 1] },
//!     ]
//! "#)?;
//! let robot = ChainMechanism::<3>::from_description(description)?;
//! let x = Vector3::new(0.05, -0.02, 1.0);
//! let q = robot.inverse_kinematics(&x, WorkingMode(0))?;
//! assert!(robot.loop_closure(&x, &q).norm() < 1e-10);
//! assert!(robot.forward_kinematics(&q)?.iter().any(|p| (p - x).norm() < 1e-9));
//! # }
//! # Ok::<(), pkm_kinematics::KinematicsError>(())
//! ```

mod arc;
mod description;
mod expr;
mod leg;
pub mod link;
mod mechanism;
mod model;
mod passive;
mod planar;
mod shortcut;
mod space;

pub use description::{
    AxisAngle, JointDescription, JointKind, LegDescription, MechanismDescription,
    OperationalDescription, OperationalSpace, Placement, Symmetry, Value, Vec3, zero3,
};
pub use leg::{Leg, LegCoordinates, Motion};
pub use link::{
    BeamDescription, Link, LinkBeam, LinkDescription, MaterialDescription, MaterialProperties,
    MaterialValues, ParallelogramBars, Section, SectionDescription,
};
pub use mechanism::{ChainMechanism, ChainMotion, LegFrames};
pub use model::{ChainModel, MAX_DESCRIPTION_BYTES, MAX_LEG_COORDINATES};
