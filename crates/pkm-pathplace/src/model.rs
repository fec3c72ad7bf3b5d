//! What the evaluation needs from a machine: inverse dynamics, optional per-limb shaking
//! forces, drives, actuator limits and the process load.

use nalgebra::Vector3;
use pkm_dynamics::mechanisms::orthoglide::PLATFORM;
use pkm_dynamics::{
    CuttingForces, DynamicsError, DynamicsSample, ExternalWrench, InverseDynamics, MotionState,
    OrthoglideDynamics,
};
use pkm_kinematics::ParameterError;
use pkm_kinematics::Vector;
use pkm_stiffness::{StiffnessError, StiffnessModel, TranslationalStiffness};

use crate::error::{PathPlaceError, Result, ensure_positive};

/// A dynamic sample and, when the model splits it by limb, the shaking force of each limb
/// (N, base frame), eq. (4.25).
pub type PlacementSample = (DynamicsSample<3>, Option<[Vector3<f64>; 3]>);

/// A translational machine (operational coordinates = tool-tip position in `F_b`, m) with
/// inverse dynamics, as path placement needs it.
///
/// Only [`evaluate_placement`](Self::evaluate_placement) may be specialized: when a model
/// gives the shaking force of each limb (eq. 4.25), the indices (4.13)-(4.16) sum over the
/// limbs as the thesis does; otherwise the whole mechanism counts as one limb and its total
/// shaking force (4.24) is used.
pub trait PlacementDynamics: InverseDynamics<3> {
    /// The dynamic sample at `state` under `wrenches` and the shaking force transmitted to
    /// the base by each limb (N, base frame), eq. (4.25), or `None` when the model does not
    /// split it by limb. The default is [`InverseDynamics::evaluate`] without the split.
    ///
    /// # Errors
    /// Those of the dynamic model.
    fn evaluate_placement(
        &self,
        state: &MotionState<3>,
        wrenches: &[ExternalWrench],
    ) -> std::result::Result<PlacementSample, DynamicsError> {
        Ok((self.evaluate(state, wrenches)?, None))
    }
}

/// The Orthoglide 3-axis: one pass of [`OrthoglideDynamics::evaluate_with_leg_forces`],
/// per-leg forces of eq. (4.25) as printed (platform mass counted in every leg).
impl PlacementDynamics for OrthoglideDynamics {
    fn evaluate_placement(
        &self,
        state: &MotionState<3>,
        wrenches: &[ExternalWrench],
    ) -> std::result::Result<PlacementSample, DynamicsError> {
        let s = self.evaluate_with_leg_forces(state, wrenches)?;
        Ok((s.dynamics, Some(s.leg_shaking_forces)))
    }
}

/// A stiffness model of the machine, for the stiffness along the path (beyond the thesis,
/// its future work of sec. 4.5): the translational stiffness of the tool point at an
/// assembled configuration.
pub trait PlacementStiffness: Send + Sync + std::fmt::Debug {
    /// The translational stiffness of the tool point at the operational position `x` (m)
    /// and the joints `q`.
    ///
    /// # Errors
    /// Those of the stiffness model (e.g. a singular or unassembled configuration).
    fn translational_stiffness(
        &self,
        x: &Vector3<f64>,
        q: &Vector<3>,
    ) -> std::result::Result<TranslationalStiffness, StiffnessError>;
}

/// Every Cartesian stiffness model of `pkm-stiffness` for a translational machine (operational
/// coordinates = the tool point's position), e.g. `OrthoglideStiffness` (the closed-form VJM):
/// the translational stiffness of its 6x6 `K` ([`TranslationalStiffness::from_cartesian`]).
impl<T: StiffnessModel<3> + Send + Sync + std::fmt::Debug> PlacementStiffness for T {
    fn translational_stiffness(
        &self,
        x: &Vector3<f64>,
        q: &Vector<3>,
    ) -> std::result::Result<TranslationalStiffness, StiffnessError> {
        TranslationalStiffness::from_cartesian(&self.cartesian_stiffness(x, q)?)
    }
}

/// Actuator limits of constraint (4.20) beyond the joint range (which the mechanism's
/// [`joint_limits`](pkm_kinematics::Mechanism::joint_limits) gives).
///
/// With `serde`, the limits deserialize through [`ActuatorLimits::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "ActuatorLimitsFields")
)]
pub struct ActuatorLimits {
    rate: [f64; 3],
    torque: [f64; 3],
}

pkm_kinematics::deserialize_through!(
    ActuatorLimits,
    ActuatorLimitsFields {
        rate: [f64; 3],
        torque: [f64; 3],
    },
    PathPlaceError,
    |f| ActuatorLimits::new(f.rate, f.torque)
);

/// Checks the limits of (4.20) of a set of actuators, `names` = `[rate, torque]`: each
/// joint rate in [`SPEED_DOMAIN`](pkm_kinematics::parameter::SPEED_DOMAIN) (m/s or rad/s),
/// each motor torque positive and within
/// [`FORCE_DOMAIN`](pkm_kinematics::parameter::FORCE_DOMAIN) (N m).
///
/// # Errors
/// [`PathPlaceError::Parameter`] naming the first limit out of its domain.
pub(crate) fn ensure_limits(
    [rate_name, torque_name]: [&'static str; 2],
    rate: &[f64],
    torque: &[f64],
) -> Result<()> {
    for (&r, &t) in rate.iter().zip(torque) {
        pkm_kinematics::ensure_speed(rate_name, r)?;
        pkm_kinematics::ensure_force(torque_name, ensure_positive(torque_name, t)?)?;
    }
    Ok(())
}

impl ActuatorLimits {
    /// Largest joint rate `qdot_iu` (m/s or rad/s) and motor torque `tau_iu` (N m) of each
    /// actuator.
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] for a non-positive limit, a rate outside
    /// [`SPEED_DOMAIN`](pkm_kinematics::parameter::SPEED_DOMAIN) or a torque outside
    /// [`FORCE_DOMAIN`](pkm_kinematics::parameter::FORCE_DOMAIN).
    pub fn new(rate: [f64; 3], torque: [f64; 3]) -> Result<Self> {
        ensure_limits(["joint rate limit", "motor torque limit"], &rate, &torque)?;
        Ok(Self { rate, torque })
    }

    /// Table 4.2: `v_max = 1.00 m/s` and `tau_max = 1.274 N m` for the three actuators (the
    /// torque is the rated torque of the P30B06040D, used as the limit as the thesis does).
    pub const ORTHOGLIDE_3AXIS: Self = Self {
        rate: [1.0; 3],
        torque: [1.274; 3],
    };

    /// Joint rate limits.
    #[must_use]
    pub fn rate(&self) -> [f64; 3] {
        self.rate
    }

    /// Motor torque limits (N m).
    #[must_use]
    pub fn torque(&self) -> [f64; 3] {
        self.torque
    }
}

/// The force (N, base frame) of `forces` on the tool for the tool axis `axis` (unit, from
/// the workpiece to the spindle) and the feed along `feed` (the tool-tip velocity) at sample
/// `sample` (time `time`, s): [`CuttingForces::force`].
///
/// # Errors
/// [`PathPlaceError::NoFeedDirection`] when the tip does not move across the tool axis;
/// [`PathPlaceError::Dynamics`] for non-finite input.
pub(crate) fn feed_force(
    forces: &CuttingForces,
    axis: &Vector3<f64>,
    feed: &Vector3<f64>,
    sample: usize,
    time: f64,
) -> Result<Vector3<f64>> {
    let across = feed - axis * axis.dot(feed);
    if across.norm() <= 1e-12 * feed.norm() || across.norm() == 0.0 {
        return Err(PathPlaceError::NoFeedDirection { sample, time });
    }
    Ok(forces.force(axis, feed)?)
}

/// Cutting forces of sec. 4.3.2 applied at a point of a body, along the feed direction (the
/// tool-tip velocity) and a tool axis fixed in the path frame; the force is
/// [`CuttingForces::force`] of `pkm-dynamics`.
///
/// With `serde`, the load deserializes through [`CuttingLoad::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "CuttingLoadFields")
)]
pub struct CuttingLoad {
    forces: CuttingForces,
    body: usize,
    point: Vector3<f64>,
    tool_axis: Vector3<f64>,
}

pkm_kinematics::deserialize_through!(
    CuttingLoad,
    CuttingLoadFields {
        forces: CuttingForces,
        body: usize,
        point: Vector3<f64>,
        tool_axis: Vector3<f64>,
    },
    PathPlaceError,
    |f| CuttingLoad::new(f.forces, f.body, f.point, f.tool_axis)
);

impl CuttingLoad {
    /// `forces` (feed, axial, radial; N) at `point` (m, frame of body `body`), with the tool
    /// axis `tool_axis` given in the path frame `F_p` (normalized here).
    ///
    /// # Errors
    /// [`PathPlaceError::Parameter`] for a force component outside
    /// [`FORCE_DOMAIN`](pkm_kinematics::parameter::FORCE_DOMAIN), a non-finite point, or a
    /// tool axis of zero length.
    pub fn new(
        forces: CuttingForces,
        body: usize,
        point: Vector3<f64>,
        tool_axis: Vector3<f64>,
    ) -> Result<Self> {
        for f in [forces.feed, forces.axial, forces.radial] {
            pkm_kinematics::ensure_force("cutting force", f)?;
        }
        for v in &point {
            if !v.is_finite() {
                return Err(PathPlaceError::Parameter(ParameterError {
                    name: "cutting load point",
                    value: *v,
                    reason: "must be finite",
                }));
            }
        }
        let norm = ensure_positive("tool axis length", tool_axis.norm())?;
        Ok(Self {
            forces,
            body,
            point,
            tool_axis: tool_axis / norm,
        })
    }

    /// Sec. 4.3.2 on the Orthoglide 3-axis: `F_f = 10 N`, `F_a = 25 N`, `F_r = 215 N` at the
    /// tool tip `P` (the platform point), tool axis `Z_p`.
    pub const ORTHOGLIDE_SEC_4_3_2: Self = Self {
        forces: CuttingForces::SEC_4_3_2,
        body: PLATFORM,
        point: Vector3::new(0.0, 0.0, 0.0),
        tool_axis: Vector3::new(0.0, 0.0, 1.0),
    };

    /// The force components.
    #[must_use]
    pub fn forces(&self) -> CuttingForces {
        self.forces
    }

    /// Index of the loaded body.
    #[must_use]
    pub fn body(&self) -> usize {
        self.body
    }

    /// Point of application in the body frame (m).
    #[must_use]
    pub fn point(&self) -> Vector3<f64> {
        self.point
    }

    /// Unit tool axis in `F_p`.
    #[must_use]
    pub fn tool_axis(&self) -> Vector3<f64> {
        self.tool_axis
    }
}
