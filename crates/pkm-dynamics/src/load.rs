//! Loads on a mechanism: the gravity field and external wrenches applied at a point of a body.

use nalgebra::Vector3;
use pkm_kinematics::ParameterError;

use crate::error::{DynamicsError, Result, ensure_finite};

/// Standard acceleration of gravity used by the thesis (m/s^2), eq. (A.1).
pub const THESIS_GRAVITY: f64 = 9.81;

/// A uniform gravity field `g` (m/s^2), in the base frame of the mechanism.
///
/// The direction is free: the thesis' wrist uses `g = (0, -9.81, 0)` in its frame `R_1`
/// (eq. A.1); the Orthoglide's direction is not given by the thesis (see the Orthoglide model).
///
/// With `serde`, a field is stored as its vector and deserializes through [`Gravity::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "Vector3<f64>", into = "Vector3<f64>")
)]
pub struct Gravity(Vector3<f64>);

impl TryFrom<Vector3<f64>> for Gravity {
    type Error = DynamicsError;
    fn try_from(g: Vector3<f64>) -> Result<Self> {
        Self::new(g)
    }
}

impl From<Gravity> for Vector3<f64> {
    fn from(g: Gravity) -> Self {
        g.0
    }
}

impl Gravity {
    /// The gravity field of acceleration `g` (m/s^2, base frame).
    ///
    /// # Errors
    /// [`DynamicsError::NonFinite`] for a non-finite component,
    /// [`DynamicsError::Parameter`] for a magnitude outside
    /// [`ACCELERATION_DOMAIN`](pkm_kinematics::parameter::ACCELERATION_DOMAIN).
    pub fn new(g: Vector3<f64>) -> Result<Self> {
        ensure_finite("gravity", g.as_slice())?;
        pkm_kinematics::ensure_acceleration("gravity", g.norm())?;
        Ok(Self(g))
    }

    /// No gravity (a horizontal planar mechanism, or inertial forces only).
    #[must_use]
    pub fn zero() -> Self {
        Self(Vector3::zeros())
    }

    /// Gravity of magnitude [`THESIS_GRAVITY`] pointing along `-z`.
    #[must_use]
    pub fn down_z() -> Self {
        Self(Vector3::new(0.0, 0.0, -THESIS_GRAVITY))
    }

    /// The acceleration vector `g` (m/s^2).
    #[must_use]
    pub fn vector(&self) -> Vector3<f64> {
        self.0
    }
}

/// An external wrench applied to one body of a mechanism: a force `force` (N) acting at the
/// point `point` fixed to the body, plus a pure moment `moment` (N m). The force and moment are
/// expressed in the base frame; the point in the body frame, so that it moves with the body
/// (e.g. the tool tip at distance `L_c` of the wrist centre, eq. 3.16-3.18).
///
/// Sign: the wrench acts *on* the mechanism; a cutting force is the force the workpiece
/// exerts on the tool.
///
/// With `serde`, a wrench deserializes through [`ExternalWrench::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "ExternalWrenchFields")
)]
pub struct ExternalWrench {
    body: usize,
    point: Vector3<f64>,
    force: Vector3<f64>,
    moment: Vector3<f64>,
}

pkm_kinematics::deserialize_through!(
    ExternalWrench,
    ExternalWrenchFields {
        body: usize,
        point: Vector3<f64>,
        force: Vector3<f64>,
        moment: Vector3<f64>,
    },
    DynamicsError,
    |f| ExternalWrench::new(f.body, f.point, f.force, f.moment)
);

impl ExternalWrench {
    /// The wrench `(force, moment)` (N, N m, base frame) applied at `point` (m, frame of body
    /// `body`, the index of [`BodyKinematics::bodies`](crate::BodyKinematics::bodies)).
    ///
    /// The body index is checked against the mechanism when the wrench is used.
    ///
    /// # Errors
    /// [`DynamicsError::NonFinite`] for a non-finite component,
    /// [`DynamicsError::Parameter`] for a force or moment component outside
    /// [`FORCE_DOMAIN`](pkm_kinematics::parameter::FORCE_DOMAIN).
    pub fn new(
        body: usize,
        point: Vector3<f64>,
        force: Vector3<f64>,
        moment: Vector3<f64>,
    ) -> Result<Self> {
        ensure_finite("wrench point", point.as_slice())?;
        ensure_finite("force", force.as_slice())?;
        ensure_finite("moment", moment.as_slice())?;
        for (&f, &m) in force.iter().zip(&moment) {
            pkm_kinematics::ensure_force("force", f)?;
            pkm_kinematics::ensure_force("moment", m)?;
        }
        Ok(Self {
            body,
            point,
            force,
            moment,
        })
    }

    /// A pure force `force` (N, base frame) at `point` (m, body frame) of body `body`.
    ///
    /// # Errors
    /// As [`ExternalWrench::new`].
    pub fn force_at(body: usize, point: Vector3<f64>, force: Vector3<f64>) -> Result<Self> {
        Self::new(body, point, force, Vector3::zeros())
    }

    /// Index of the body the wrench acts on.
    #[must_use]
    pub fn body(&self) -> usize {
        self.body
    }

    /// Point of application in the body frame (m).
    #[must_use]
    pub fn point(&self) -> Vector3<f64> {
        self.point
    }

    /// Force (N, base frame).
    #[must_use]
    pub fn force(&self) -> Vector3<f64> {
        self.force
    }

    /// Pure moment (N m, base frame).
    #[must_use]
    pub fn moment(&self) -> Vector3<f64> {
        self.moment
    }
}

/// The cutting forces of sec. 4.3.2 (groove milling, Majou et al. 2007): components along
/// the feed direction, the tool axis and the direction perpendicular to both (N).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CuttingForces {
    /// `F_f` (N), opposing the feed.
    pub feed: f64,
    /// `F_a` (N), along the tool axis, pushing the tool away from the workpiece.
    pub axial: f64,
    /// `F_r` (N), along `tool axis x feed` (the side of the groove the tool presses on).
    pub radial: f64,
}

impl CuttingForces {
    /// Sec. 4.3.2: `F_f = 10 N`, `F_a = 25 N`, `F_r = 215 N`.
    pub const SEC_4_3_2: Self = Self {
        feed: 10.0,
        axial: 25.0,
        radial: 215.0,
    };

    /// The force on the tool (N, base frame) for the tool axis `tool_axis` (any non-zero
    /// length; it points from the workpiece to the spindle) and a feed along `feed` (e.g. the
    /// tool-tip velocity, any non-zero length): `-F_f t + F_a a + F_r (a x t)`, with `a` the
    /// unit tool axis and `t` the unit feed direction across it (`feed` without its component
    /// along `a`).
    ///
    /// # Errors
    /// [`DynamicsError::NonFinite`] for a non-finite component, and
    /// [`DynamicsError::Parameter`] for a tool axis of zero length or a feed direction
    /// without a component across the tool axis.
    pub fn force(&self, tool_axis: &Vector3<f64>, feed: &Vector3<f64>) -> Result<Vector3<f64>> {
        ensure_finite("cutting forces", &[self.feed, self.axial, self.radial])?;
        ensure_finite("tool axis", tool_axis.as_slice())?;
        ensure_finite("feed direction", feed.as_slice())?;
        let length = tool_axis.norm();
        if length == 0.0 {
            return Err(DynamicsError::Parameter(ParameterError {
                name: "tool axis",
                value: length,
                reason: "must have a non-zero length",
            }));
        }
        let axis = tool_axis / length;
        let across = feed - axis * axis.dot(feed);
        let norm = across.norm();
        if norm <= 1e-12 * feed.norm() || norm == 0.0 {
            return Err(DynamicsError::Parameter(ParameterError {
                name: "feed direction",
                value: norm,
                reason: "must have a component orthogonal to the tool axis",
            }));
        }
        let t = across / norm;
        Ok(-t * self.feed + axis * self.axial + axis.cross(&t) * self.radial)
    }
}

/// The cutting forces `forces` applied at `point` (m, frame of body `body`) for the tool axis
/// `tool_axis` and the feed direction `feed` (base frame), see [`CuttingForces::force`].
///
/// # Errors
/// Those of [`CuttingForces::force`] and [`ExternalWrench::new`].
pub fn cutting_wrench(
    body: usize,
    point: Vector3<f64>,
    tool_axis: &Vector3<f64>,
    feed: &Vector3<f64>,
    forces: &CuttingForces,
) -> Result<ExternalWrench> {
    ExternalWrench::force_at(body, point, forces.force(tool_axis, feed)?)
}
