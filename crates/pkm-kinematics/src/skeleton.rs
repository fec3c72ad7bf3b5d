//! Skeletons: the plain geometry of a mechanism at one configuration, for drawings.
//!
//! A [`Skeleton`] holds, for every leg from the base to the platform, where each joint is,
//! its kind ([`JointKind`]: R, P, U, S, C, Pa), its axis and whether it is actuated, plus the
//! platform outline and an optional tool segment. All points are in the base frame (m). It is
//! produced by the mechanisms that know their body poses ([`Skeletal`]): [`Prr3`], the
//! [`Orthoglide`] and every [`ChainMechanism`] (from the joint frames of its legs, so any
//! described mechanism can be drawn).
//!
//! [`Prr3`]: crate::Prr3
//! [`Orthoglide`]: crate::Orthoglide
//! [`ChainMechanism`]: crate::ChainMechanism
//!
//! # Example
//! ```
//! use pkm_kinematics::skeleton::{JointKind, Skeletal};
//! use pkm_kinematics::{Mechanism, Prr3, WorkingMode};
//! use pkm_kinematics::na::Vector3;
//!
//! let robot = Prr3::new(1.412, 0.319, 0.620)?; // design I of Table 2.4
//! let x = Vector3::new(0.05, -0.02, 1.0);
//! let q = robot.inverse_kinematics(&x, WorkingMode(0))?;
//! let skeleton = robot.skeleton(&x, &q)?;
//! assert!(skeleton.planar && skeleton.legs.len() == 3);
//! // leg 1: the actuated slider, then the two revolute joints B_1 and C_1
//! let kinds: Vec<_> = skeleton.legs[0].joints.iter().map(|j| j.kind).collect();
//! assert_eq!(kinds, [JointKind::P, JointKind::R, JointKind::R]);
//! assert!(skeleton.legs[0].joints[0].actuated);
//! # Ok::<(), pkm_kinematics::KinematicsError>(())
//! ```

use nalgebra::Vector3;

pub use crate::chain::JointKind;
use crate::error::Result;
use crate::linalg::Vector;

/// One joint of a skeleton leg, in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SkeletonJoint {
    /// Kind of the joint.
    pub kind: JointKind,
    /// Where the joint starts (m): the centre of an R, U, S or C joint (before the
    /// translation of C), the fixed end of a P joint's guide, the near side of a
    /// parallelogram.
    pub from: Vector3<f64>,
    /// Where the body after the joint starts (m): `from` for R, U and S, the slider of a P
    /// joint, the far side of a parallelogram, the end of a C joint's translation.
    pub to: Vector3<f64>,
    /// Unit axis: of R, P and C, the first axis of U, the hinges of Pa (normal to its
    /// plane); zero for S.
    pub axis: Vector3<f64>,
    /// Whether the joint is the leg's actuator.
    pub actuated: bool,
}

/// One leg of a skeleton: a chain of joints from the base mount to the platform.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SkeletonLeg {
    /// Base mount (m); the links run `base -> joints[0].from`, `joints[k].to ->
    /// joints[k + 1].from`, ..., `joints[last].to -> end`.
    pub base: Vector3<f64>,
    /// The joints from the base to the platform.
    pub joints: Vec<SkeletonJoint>,
    /// Attachment of the leg on the platform (m).
    pub end: Vector3<f64>,
}

/// A mechanism's geometry at one configuration (m, base frame).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Skeleton {
    /// Whether the mechanism moves in the base `x y` plane (drawn in a top view).
    pub planar: bool,
    /// The legs.
    pub legs: Vec<SkeletonLeg>,
    /// Platform outline (m), a closed polygon in order; a single point for a platform that
    /// is a point (all legs attached at the operational point).
    pub platform: Vec<Vector3<f64>>,
    /// A tool segment `[mount, tip]` (m), if the mechanism carries one.
    pub tool: Option<[Vector3<f64>; 2]>,
}

/// A mechanism whose skeleton is known at any assembled configuration.
pub trait Skeletal<const N: usize> {
    /// The skeleton at the assembled configuration `(x, q)` (operational and joint
    /// coordinates, as for [`Mechanism`](crate::Mechanism)).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite) for a non-finite
    /// input; a mechanism may return the errors of its leg solvers.
    fn skeleton(&self, x: &Vector<N>, q: &Vector<N>) -> Result<Skeleton>;
}

impl JointKind {
    /// The joint's letter as descriptions write it: `R`, `P`, `U`, `S`, `C`, `Pa`.
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Self::R => "R",
            Self::P => "P",
            Self::U => "U",
            Self::S => "S",
            Self::C => "C",
            Self::Pa => "Pa",
        }
    }
}

impl SkeletonJoint {
    /// A joint at one point (R, U, S): `from = to = at`.
    #[must_use]
    pub fn at(kind: JointKind, at: Vector3<f64>, axis: Vector3<f64>, actuated: bool) -> Self {
        Self {
            kind,
            from: at,
            to: at,
            axis,
            actuated,
        }
    }
}

/// A point of the base plane `z = 0` (m).
fn planar_point(p: nalgebra::Vector2<f64>) -> Vector3<f64> {
    Vector3::new(p.x, p.y, 0.0)
}

impl Skeletal<3> for crate::Prr3 {
    /// Leg `i`: the actuated slider from `A_i` to `B_i` along `a_i`, the revolute joints at
    /// `B_i` and `C_i` (axes `z`), attached at `C_i`; the platform is `C_1 C_2 C_3`
    /// (fig. 2.3, [`Prr3::legs`](crate::Prr3::legs)).
    fn skeleton(&self, x: &Vector<3>, q: &Vector<3>) -> Result<Skeleton> {
        crate::error::ensure_finite("pose", x.as_slice())?;
        crate::error::ensure_finite("joint position", q.as_slice())?;
        let z = Vector3::z();
        let legs = self.legs(x, q);
        Ok(Skeleton {
            planar: true,
            legs: legs
                .iter()
                .map(|leg| SkeletonLeg {
                    base: planar_point(leg.a_point),
                    joints: vec![
                        SkeletonJoint {
                            kind: JointKind::P,
                            from: planar_point(leg.a_point),
                            to: planar_point(leg.b_point),
                            axis: planar_point(leg.a),
                            actuated: true,
                        },
                        SkeletonJoint::at(JointKind::R, planar_point(leg.b_point), z, false),
                        SkeletonJoint::at(JointKind::R, planar_point(leg.c_point), z, false),
                    ],
                    end: planar_point(leg.c_point),
                })
                .collect(),
            platform: legs.iter().map(|leg| planar_point(leg.c_point)).collect(),
            tool: None,
        })
    }
}

impl Skeletal<3> for crate::Orthoglide {
    /// Leg `i` of the simplified model (fig. 3.28): the actuated slider along `e_i` from the
    /// far end of its stroke (`rho_max e_i`, where the motor sits) to `B_i = rho_i e_i`, a
    /// revolute joint at `B_i` about the direction of the parallelogram's small sides, the
    /// parallelogram from `B_i` to `P`, and a revolute joint at `P`; the platform is the
    /// point `P` (the offsets of fig. 4.6 are absorbed, as in the kinematics).
    fn skeleton(&self, x: &Vector<3>, q: &Vector<3>) -> Result<Skeleton> {
        use crate::Mechanism;
        crate::error::ensure_finite("pose", x.as_slice())?;
        crate::error::ensure_finite("joint position", q.as_slice())?;
        let p = Vector3::new(x[0], x[1], x[2]);
        let limits = self.joint_limits();
        let legs = (0..3)
            .map(|i| {
                let e = Vector3::ith(i, 1.0);
                // the small sides are along the leg frame's y axis, e_{i+2} (fig. 4.5)
                let side = Vector3::ith((i + 2) % 3, 1.0);
                let b = e * q[i];
                let u = p - b;
                let hinge = u.cross(&side);
                let hinge = if hinge.norm() > 0.0 {
                    hinge.normalize()
                } else {
                    e
                };
                let stroke_end = if limits.max[i].is_finite() {
                    limits.max[i].max(q[i])
                } else {
                    q[i] + self.link_length()
                };
                SkeletonLeg {
                    base: e * stroke_end,
                    joints: vec![
                        SkeletonJoint {
                            kind: JointKind::P,
                            from: e * stroke_end,
                            to: b,
                            axis: e,
                            actuated: true,
                        },
                        SkeletonJoint::at(JointKind::R, b, side, false),
                        SkeletonJoint {
                            kind: JointKind::Pa,
                            from: b,
                            to: p,
                            axis: hinge,
                            actuated: false,
                        },
                        SkeletonJoint::at(JointKind::R, p, side, false),
                    ],
                    end: p,
                }
            })
            .collect();
        Ok(Skeleton {
            planar: false,
            legs,
            platform: vec![p],
            tool: None,
        })
    }
}

impl<const N: usize> Skeletal<N> for crate::ChainMechanism<N> {
    /// Every leg's joints from its joint frames ([`Leg::frames`](crate::chain::Leg::frames))
    /// at the passive coordinates that close it
    /// ([`ChainMechanism::leg_coordinates`](crate::ChainMechanism::leg_coordinates)); the
    /// platform is the polygon of the legs' attachments, in leg order; planar when the
    /// operational space is.
    fn skeleton(&self, x: &Vector<N>, q: &Vector<N>) -> Result<Skeleton> {
        let coordinates = self.leg_coordinates(x, q)?;
        let legs: Vec<SkeletonLeg> = self
            .model()
            .legs()
            .iter()
            .zip(&coordinates)
            .map(|(leg, c)| leg.skeleton(c))
            .collect();
        Ok(Skeleton {
            planar: self.model().space() == crate::chain::OperationalSpace::Planar,
            platform: legs.iter().map(|l| l.end).collect(),
            legs,
            tool: None,
        })
    }
}
