//! The description of a mechanism as it is written (in Rust or in a TOML file): parameters,
//! operational space, legs of joints. [`ChainModel::new`](super::ChainModel::new) checks it.

use std::collections::BTreeMap;

use super::link::LinkDescription;
#[cfg(feature = "serde")]
use crate::error::KinematicsError;
use crate::error::Result;

/// A length (m) or an angle (rad): a number, or a formula of the description's named
/// parameters (grammar in [`crate::chain`]: `"R*cos(210deg)"`, `"sqrt(2)*r"`).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(untagged)
)]
pub enum Value {
    /// A plain number.
    Number(f64),
    /// A formula of parameters.
    Formula(String),
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Self::Number(v)
    }
}

impl From<&str> for Value {
    fn from(text: &str) -> Self {
        Self::Formula(text.to_string())
    }
}

/// A vector of three [`Value`]s (m for positions; any length for directions).
pub type Vec3 = [Value; 3];

/// The zero vector.
#[must_use]
pub fn zero3() -> Vec3 {
    [Value::Number(0.0), Value::Number(0.0), Value::Number(0.0)]
}

/// A rotation by `angle` (rad) about `axis` (any non-zero length).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct AxisAngle {
    /// Rotation axis.
    pub axis: Vec3,
    /// Rotation angle (rad).
    pub angle: Value,
}

/// A rigid placement: first the rotation, then the translation (`T = Trans(position) Rot`),
/// expressed in the frame it is attached to.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Placement {
    /// Origin of the placed frame (m).
    #[cfg_attr(feature = "serde", serde(default = "zero3"))]
    pub position: Vec3,
    /// Orientation of the placed frame (none: the same axes).
    #[cfg_attr(feature = "serde", serde(default))]
    pub rotation: Option<AxisAngle>,
}

impl Default for Placement {
    fn default() -> Self {
        Self {
            position: zero3(),
            rotation: None,
        }
    }
}

impl Placement {
    /// A pure translation.
    #[must_use]
    pub fn at(position: Vec3) -> Self {
        Self {
            position,
            rotation: None,
        }
    }
}

/// Kind of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum JointKind {
    /// Revolute: a rotation `q` (rad) about `axis` through the joint origin.
    R,
    /// Prismatic: a translation `q` (m) along `axis`.
    P,
    /// Universal: a rotation about `axis`, then one about `second_axis` (expressed in the frame
    /// turned by the first); two coordinates.
    U,
    /// Spherical, centred on the joint origin. Only as the last joint of a leg: it is then the
    /// cut joint, where only the position of its centre is constrained to the platform.
    S,
    /// Cylindrical: a rotation about `axis`, then a translation along it; two coordinates.
    C,
    /// Planar parallelogram loop, one coordinate `q` (rad): the far side translates without
    /// rotating, by `Rot(axis, q) bar`, where `axis` is normal to the plane of the
    /// parallelogram (its hinges' direction) and `bar` is the long side at `q = 0`.
    Pa,
}

/// One joint of a leg and the fixed transform to the next one.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct JointDescription {
    /// Kind of joint.
    pub kind: JointKind,
    /// Joint axis in the joint frame (R, P, C, the first of U, the hinges of Pa); ignored by
    /// S, whose three rotations are free.
    #[cfg_attr(feature = "serde", serde(default))]
    pub axis: Option<Vec3>,
    /// Second axis of a universal joint, in the frame turned by the first rotation.
    #[cfg_attr(feature = "serde", serde(default))]
    pub second_axis: Option<Vec3>,
    /// Long side of a parallelogram at `q = 0` (m), perpendicular to `axis`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub bar: Option<Vec3>,
    /// Whether this joint is the leg's actuator (exactly one per leg, R or P).
    #[cfg_attr(feature = "serde", serde(default))]
    pub actuated: bool,
    /// Bounds `[min, max]` of the actuated coordinate (m or rad); none: unbounded.
    #[cfg_attr(feature = "serde", serde(default))]
    pub limits: Option<[Value; 2]>,
    /// Fixed placement of the next joint's frame in the frame moved by this joint.
    #[cfg_attr(feature = "serde", serde(default))]
    pub to_next: Placement,
    /// The body this joint carries up to the next joint (for dynamics and stiffness; see
    /// [`link`](super::link)).
    #[cfg_attr(feature = "serde", serde(default))]
    pub link: Option<LinkDescription>,
    /// Stiffness of the actuator (actuated joint) or of a joint spring (passive joint), per
    /// coordinate (N/m or N m/rad); none: a rigid actuator, a free passive joint.
    #[cfg_attr(feature = "serde", serde(default))]
    pub stiffness: Option<Value>,
    /// Distance between the two long sides of a parallelogram along its small sides (m; see
    /// [`link`](super::link) for their direction).
    #[cfg_attr(feature = "serde", serde(default))]
    pub width: Option<Value>,
    /// The body of each long side of a parallelogram (needs `width`).
    #[cfg_attr(feature = "serde", serde(default))]
    pub bars: Option<LinkDescription>,
}

impl JointDescription {
    /// A joint of kind `kind` with axis `axis` and nothing else.
    #[must_use]
    pub fn new(kind: JointKind, axis: Vec3) -> Self {
        Self {
            kind,
            axis: Some(axis),
            second_axis: None,
            bar: None,
            actuated: false,
            limits: None,
            to_next: Placement::default(),
            link: None,
            stiffness: None,
            width: None,
            bars: None,
        }
    }
}

/// Copies of a leg turned about an axis through the base origin (and, for the platform
/// attachment, through the platform origin): copy `k` (from 0) is turned by `k * angle`.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Symmetry {
    /// Number of copies, including the leg itself (>= 1).
    pub copies: usize,
    /// Axis of the rotation between copies.
    pub axis: Vec3,
    /// Angle between consecutive copies (rad).
    pub angle: Value,
}

/// A leg: a serial chain of joints from a base mount to a platform attachment.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct LegDescription {
    /// A name for reports (optional).
    #[cfg_attr(feature = "serde", serde(default))]
    pub name: Option<String>,
    /// Frame of the first joint in the base frame.
    #[cfg_attr(feature = "serde", serde(default))]
    pub base: Placement,
    /// The joints from the base to the platform.
    pub joints: Vec<JointDescription>,
    /// Frame of the leg's end (the frame after the last joint, or the centre of a final
    /// spherical joint) in the platform frame.
    #[cfg_attr(feature = "serde", serde(default))]
    pub platform: Placement,
    /// Symmetric copies of this leg (none: one leg).
    #[cfg_attr(feature = "serde", serde(default))]
    pub symmetry: Option<Symmetry>,
    /// The part of the platform that the leg's end carries (in the leg's end frame; see
    /// [`link`](super::link)).
    #[cfg_attr(feature = "serde", serde(default))]
    pub platform_link: Option<LinkDescription>,
}

/// The operational coordinates `x` of the platform frame in the base frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum OperationalSpace {
    /// `x = (x, y, phi)` (m, m, rad): platform origin at `(x, y, 0)`, rotated by `phi` about
    /// the base `z` axis.
    Planar,
    /// `x = (x, y, z)` (m): platform origin at `(x, y, z)`, axes parallel to the base axes.
    Translational,
    /// `x = (pan, tilt)` (rad): platform origin fixed at the base origin, orientation
    /// `Rz(pan) Ry(-tilt)`, so that the platform `x` axis points along
    /// `(cos pan cos tilt, sin pan cos tilt, sin tilt)` (the tool direction of eq. 3.7).
    ///
    /// The coordinates name a direction, and the frame fixes a spin about it: legs attached
    /// to the platform frame must close on that spin too, unless their last joint is a
    /// revolute about the pointing axis (the platform `x` axis), which leaves the spin free,
    /// as the wrist's legs do (`examples/mechanisms/wrist.toml`). Then `(pan, tilt)` and
    /// `(pan + pi, pi - tilt)`, the same direction with the frame turned by `pi` about it,
    /// are one configuration, and the forward kinematics returns it with `tilt` in
    /// `[-pi/2, pi/2]`. The coordinates are singular on the poles `tilt = +-pi/2`.
    Pointing,
    /// `x = (x, y, z, roll, pitch, yaw)` (m, rad): platform origin at `(x, y, z)`, orientation
    /// `Rz(yaw) Ry(pitch) Rx(roll)` (Z-Y-X Tait-Bryan angles, about the base axes: roll first).
    Pose,
}

impl OperationalSpace {
    /// Number of operational coordinates.
    #[must_use]
    pub fn dof(self) -> usize {
        match self {
            Self::Planar | Self::Translational => 3,
            Self::Pointing => 2,
            Self::Pose => 6,
        }
    }
}

/// The operational space and the scales of a mechanism.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct OperationalDescription {
    /// The operational coordinates.
    pub space: OperationalSpace,
    /// Characteristic length `l_ch` (m) of the normalized Jacobian (eq. 2.31).
    pub characteristic_length: Value,
    /// The home pose (default: zeros); forward kinematics searches around it.
    #[cfg_attr(feature = "serde", serde(default))]
    pub home: Option<Vec<Value>>,
    /// Half-width (m) of the box of linear coordinates around `home` searched by the forward
    /// kinematics (default: a bound on the reach of the legs).
    #[cfg_attr(feature = "serde", serde(default))]
    pub search_radius: Option<Value>,
}

/// A complete mechanism description: named parameters, operational space, legs.
///
#[cfg_attr(
    feature = "serde",
    doc = "Read one from TOML with [`MechanismDescription::from_toml_str`] or \
           [`ChainModel::from_toml_file`](super::ChainModel::from_toml_file) (feature `serde`); \
           check it with [`ChainModel::new`](super::ChainModel::new)."
)]
#[cfg_attr(
    not(feature = "serde"),
    doc = "Read one from TOML with `MechanismDescription::from_toml_str` or \
           `ChainModel::from_toml_file` (feature `serde`); check it with \
           [`ChainModel::new`](super::ChainModel::new)."
)]
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct MechanismDescription {
    /// Name of the mechanism.
    pub name: String,
    /// Geometric parameters, referenced by name in the formulas (a design vector sets them).
    #[cfg_attr(feature = "serde", serde(default))]
    pub parameters: BTreeMap<String, f64>,
    /// Operational space and scales.
    pub operational: OperationalDescription,
    /// The legs, in order (a leg with a [`Symmetry`] counts as its copies, consecutively).
    pub legs: Vec<LegDescription>,
    /// The platform's own body, in the platform frame (see [`link`](super::link)).
    #[cfg_attr(feature = "serde", serde(default))]
    pub platform: Option<LinkDescription>,
}

impl MechanismDescription {
    /// The same description with parameter `name` set to `value` (the parameter must exist).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidDescription`](crate::KinematicsError::InvalidDescription)
    /// for an unknown parameter.
    pub fn with_parameter(mut self, name: &str, value: f64) -> Result<Self> {
        match self.parameters.get_mut(name) {
            Some(slot) => {
                *slot = value;
                Ok(self)
            }
            None => Err(crate::error::KinematicsError::InvalidDescription {
                file: None,
                leg: None,
                joint: None,
                field: format!("parameters.{name}"),
                reason: "unknown parameter".into(),
            }),
        }
    }
}

#[cfg(feature = "serde")]
impl MechanismDescription {
    /// Parses a TOML description (unknown fields are rejected). The result is not yet
    /// checked: pass it to [`ChainModel::new`](super::ChainModel::new).
    ///
    /// # Errors
    /// [`KinematicsError::DescriptionSyntax`] with the parser's message (line and column).
    pub fn from_toml_str(text: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| KinematicsError::DescriptionSyntax {
            file: None,
            message: e.to_string(),
        })
    }
}
