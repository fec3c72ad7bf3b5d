//! Serial composition of a translational positioner and a 2-dof tool orienter: the
//! Orthoglide 5-axis (thesis sec. 3.1) as the Orthoglide 3-axis carrying the spherical wrist.
//!
//! A 5-axis task is a tool-tip motion with a tool direction ([`ToolState`]). The positioner
//! (any translational [`Mechanism<3>`]) places the wrist centre `W = tip - l_tool v`; the
//! orienter (any [`DirectionMechanism`], e.g. the [`SphericalWrist`]) turns the tool to `v`,
//! expressed in its own base frame through a constant mounting rotation (the positioner's
//! platform only translates). No glue is written per pair of mechanisms.

use nalgebra::{Rotation3, Vector3};

use crate::error::{KinematicsError, Result, ensure_direction, ensure_finite};
use crate::linalg::Vector;
use crate::mechanism::{JointLimits, Mechanism, WorkingMode};
use crate::mechanisms::{Orthoglide, SphericalWrist, wrist::DirectionMotion};
use crate::trajectory::{CartesianState, JointProfile, JointSample, ToolState, joint_sample};

/// A 2-dof mechanism that orients a tool direction `v` (unit vector of its base frame).
///
/// Implemented by [`SphericalWrist`]; a researcher's own wrist implements these four
/// methods to be composed with any positioner.
///
/// # Why this is not a [`Mechanism<2>`]
/// A [`Mechanism<N>`] names its operational pose by `N` coordinates (a [`Vector<N>`]) and
/// its velocity model by `N x N` Jacobians `A xdot = B qdot` (eq. 1.5) that must exist at
/// every pose it reaches. A pointing direction is a point of the unit sphere, and no two
/// coordinates name every point of the sphere once and continuously: by the Borsuk-Ulam
/// theorem every continuous map from the sphere to the plane sends some pair of opposite
/// directions to the same point, so every 2-coordinate chart has a pole or a seam. The
/// pan/tilt angles (3.7-3.8), the chart on which [`SphericalWrist`] implements
/// `Mechanism<2>`, leave the pan angle undefined at `v = +-Z_1`, where a column of its `A`
/// vanishes whatever the joints (a test of this crate checks it at `v = +Z_1`). For the
/// spherical wrist these poles lie on its actuated axis `e_1`, a serial singularity of the
/// wrist itself, so it loses nothing there; but a chart is each orienter's choice, its poles
/// need not fall on the orienter's singularities, and a composition over any orienter would
/// inherit them. An operational space of pointing directions would need `x` to be a unit
/// 3-vector with two joints, which `Mechanism<N>` (square `N x N` Jacobians, `x` and `q` of
/// the same dimension) cannot express. This trait therefore takes and returns the unit
/// vector `v` itself, which needs no chart, and an orienter may implement `Mechanism<2>`
/// besides, on a chart of its choice, for the generic checks and indices of this crate (the
/// wrist does both).
pub trait DirectionMechanism: Send + Sync {
    /// Number of working modes (inverse kinematics branches).
    fn direction_mode_count(&self) -> u32;

    /// Actuated joint positions (rad) that point the tool along `v`, in working mode `mode`.
    ///
    /// # Errors
    /// A [`KinematicsError`] naming why `v` cannot be reached.
    fn inverse_direction(&self, v: &Vector3<f64>, mode: WorkingMode) -> Result<Vector<2>>;

    /// Joint rates and accelerations for the direction motion `(v, vdot, vddot)` at the
    /// assembled joints `q`.
    ///
    /// # Errors
    /// A [`KinematicsError`], e.g. at a serial singularity.
    fn direction_joint_motion(
        &self,
        v: &Vector3<f64>,
        vdot: &Vector3<f64>,
        vddot: &Vector3<f64>,
        q: &Vector<2>,
    ) -> Result<(Vector<2>, Vector<2>)>;

    /// Every tool direction compatible with the joints `q` (its assembly modes).
    ///
    /// # Errors
    /// A [`KinematicsError`], e.g. at a parallel singularity.
    fn forward_directions(&self, q: &Vector<2>) -> Result<Vec<Vector3<f64>>>;

    /// Bounds on the actuated joints (default: none).
    fn direction_joint_limits(&self) -> JointLimits<2> {
        JointLimits::unbounded()
    }
}

impl DirectionMechanism for SphericalWrist {
    fn direction_mode_count(&self) -> u32 {
        self.working_mode_count()
    }

    fn inverse_direction(&self, v: &Vector3<f64>, mode: WorkingMode) -> Result<Vector<2>> {
        self.inverse_kinematics_direction(v, mode)
    }

    fn direction_joint_motion(
        &self,
        v: &Vector3<f64>,
        vdot: &Vector3<f64>,
        vddot: &Vector3<f64>,
        q: &Vector<2>,
    ) -> Result<(Vector<2>, Vector<2>)> {
        let m = self.motion_at_joints(
            &DirectionMotion {
                v: *v,
                v_dot: *vdot,
                v_ddot: *vddot,
            },
            q,
        )?;
        Ok((
            Vector::<2>::new(m.theta_dot[0], m.theta_dot[1]),
            Vector::<2>::new(m.theta_ddot[0], m.theta_ddot[1]),
        ))
    }

    fn forward_directions(&self, q: &Vector<2>) -> Result<Vec<Vector3<f64>>> {
        self.forward_kinematics_directions(q)
    }

    fn direction_joint_limits(&self) -> JointLimits<2> {
        self.joint_limits()
    }
}

/// Working modes of both sub-mechanisms.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ComposedMode {
    /// Working mode of the positioner.
    pub positioner: WorkingMode,
    /// Working mode of the orienter.
    pub orienter: WorkingMode,
}

/// Joint positions of both sub-mechanisms.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ComposedJoints {
    /// Positioner joints (m for the Orthoglide).
    pub positioner: Vector<3>,
    /// Orienter joints (rad for the wrist).
    pub orienter: Vector<2>,
}

/// A 5-axis pose: tool tip (m) and unit tool direction, both in the positioner's base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ToolPose {
    /// Tool tip (m).
    pub tip: Vector3<f64>,
    /// Unit tool direction.
    pub direction: Vector3<f64>,
}

/// Joint motions of both sub-mechanisms along a tool trajectory.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ComposedProfile {
    /// Positioner joints, one sample per tool state.
    pub positioner: JointProfile<3>,
    /// Orienter joints, one sample per tool state.
    pub orienter: JointProfile<2>,
}

/// A positioner carrying an orienter (see the module doc).
///
/// # Example
/// The Orthoglide 5-axis following Traj-II (sec. 3.2.2) around the cube centre:
/// ```
/// use pkm_kinematics::composition::{ComposedMode, Orthoglide5};
/// use pkm_kinematics::trajectory::{ToolTrajectory, TrajectoryII};
///
/// let machine = Orthoglide5::orthoglide_5axis()?;
/// let c = machine.positioner().workspace().centre();
/// let traj = TrajectoryII::new(c, 0.1, 30f64.to_radians(), 1.0)?;
/// let profile = machine.joint_profile(&traj.sample_tool(200)?, ComposedMode::default())?;
/// assert!(profile.orienter.peak_rates().max() > 0.0);
/// # Ok::<(), pkm_kinematics::KinematicsError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ToolComposition<P, O> {
    positioner: P,
    orienter: O,
    mounting: Rotation3<f64>,
    tool_length: f64,
}

/// The Orthoglide 5-axis: the Orthoglide 3-axis carrying the 2-dof spherical wrist.
pub type Orthoglide5 = ToolComposition<Orthoglide, SphericalWrist>;

impl Orthoglide5 {
    /// The Orthoglide 5-axis of chapter 3: the arm of Table 3.11
    /// ([`Orthoglide::orthoglide_5axis`]), the wrist of Table 3.3
    /// ([`SphericalWrist::orthoglide`]) mounted with [`SphericalWrist::orthoglide_mounting`],
    /// and a zero tool length: as in the thesis (sec. 3.2-3.4), the trajectory point `P`
    /// drives both the arm and the wrist.
    ///
    /// # Errors
    /// None in practice (the parameters are valid).
    pub fn orthoglide_5axis() -> Result<Self> {
        Self::new(
            Orthoglide::orthoglide_5axis()?,
            SphericalWrist::orthoglide(),
            SphericalWrist::orthoglide_mounting(),
            0.0,
        )
    }
}

/// The geometry of the composition, which holds whatever the positioner and the orienter are:
/// mechanisms for the kinematic methods below, or models built on them (pkm-pathplace's 5-axis
/// placement composes a placement problem of the arm with the wrist's dynamics and drives).
impl<P, O> ToolComposition<P, O> {
    /// `positioner` carrying `orienter`, whose base frame is rotated by `mounting`
    /// (`v_orienter = mounting * v_base`), with the tool tip at `tool_length` (m) from the
    /// orienter's centre along the tool direction.
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for a tool length that is neither 0 nor within
    /// [`LENGTH_DOMAIN_M`](crate::parameter::LENGTH_DOMAIN_M).
    pub fn new(
        positioner: P,
        orienter: O,
        mounting: Rotation3<f64>,
        tool_length: f64,
    ) -> Result<Self> {
        crate::parameter::ensure_length_or_zero("l_tool", tool_length)?;
        Ok(Self {
            positioner,
            orienter,
            mounting,
            tool_length,
        })
    }

    /// The same composition with the positioner replaced by `f(positioner)` (mounting and
    /// tool length kept).
    #[must_use]
    pub fn map_positioner<Q>(self, f: impl FnOnce(P) -> Q) -> ToolComposition<Q, O> {
        ToolComposition {
            positioner: f(self.positioner),
            orienter: self.orienter,
            mounting: self.mounting,
            tool_length: self.tool_length,
        }
    }

    /// The translational positioner.
    pub fn positioner(&self) -> &P {
        &self.positioner
    }

    /// The orienter.
    pub fn orienter(&self) -> &O {
        &self.orienter
    }

    /// Rotation from the positioner's base frame to the orienter's base frame.
    pub fn mounting(&self) -> Rotation3<f64> {
        self.mounting
    }

    /// Distance from the orienter's centre to the tool tip (m).
    pub fn tool_length(&self) -> f64 {
        self.tool_length
    }

    /// The orienter's centre (the positioner's platform point) for a tool state:
    /// `W = tip - l_tool v` and its derivatives.
    pub fn platform_state(&self, tool: &ToolState) -> CartesianState {
        let l = self.tool_length;
        CartesianState {
            time: tool.tip.time,
            x: tool.tip.x - tool.direction * l,
            xdot: tool.tip.xdot - tool.direction_rate * l,
            xddot: tool.tip.xddot - tool.direction_acceleration * l,
        }
    }

    /// The tool direction of a tool state and its derivatives in the orienter's base frame:
    /// `mounting * (v, v_dot, v_ddot)` (the positioner's platform only translates, so the
    /// mounting is constant). The direction is used as given (unit for a checked state).
    pub fn orienter_motion(&self, tool: &ToolState) -> DirectionMotion {
        DirectionMotion {
            v: self.mounting * tool.direction,
            v_dot: self.mounting * tool.direction_rate,
            v_ddot: self.mounting * tool.direction_acceleration,
        }
    }
}

impl<P, O> ToolComposition<P, O>
where
    P: Mechanism<3>,
    O: DirectionMechanism,
{
    /// Joint positions of both sub-mechanisms for a tool pose, limits checked.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`], [`KinematicsError::InvalidDirection`] for a zero
    /// direction, and those of the sub-mechanisms' inverse kinematics (e.g.
    /// [`KinematicsError::JointLimit`], [`KinematicsError::Unreachable`],
    /// [`KinematicsError::DirectionUnreachable`]).
    pub fn inverse_kinematics(
        &self,
        pose: &ToolPose,
        mode: ComposedMode,
    ) -> Result<ComposedJoints> {
        let v = ensure_direction("tool direction", &pose.direction)?;
        ensure_finite("tool tip", pose.tip.as_slice())?;
        let positioner = self.positioner.inverse_kinematics_within_limits(
            &(pose.tip - v * self.tool_length),
            mode.positioner,
        )?;
        let orienter = self
            .orienter
            .inverse_direction(&(self.mounting * v), mode.orienter)?;
        self.orienter.direction_joint_limits().check(&orienter)?;
        Ok(ComposedJoints {
            positioner,
            orienter,
        })
    }

    /// Every tool pose compatible with the joints: each assembly mode of the positioner
    /// combined with each assembly mode of the orienter.
    ///
    /// # Errors
    /// Those of the sub-mechanisms' forward kinematics.
    pub fn forward_kinematics(&self, joints: &ComposedJoints) -> Result<Vec<ToolPose>> {
        let platforms = self.positioner.forward_kinematics(&joints.positioner)?;
        let directions = self.orienter.forward_directions(&joints.orienter)?;
        Ok(platforms
            .iter()
            .flat_map(|w| {
                directions.iter().map(move |d| {
                    let v = self.mounting.inverse_transform_vector(d);
                    ToolPose {
                        tip: w + v * self.tool_length,
                        direction: v,
                    }
                })
            })
            .collect())
    }

    /// Joint positions, rates and accelerations of both sub-mechanisms for one tool state.
    ///
    /// # Errors
    /// Those of [`inverse_kinematics`](Self::inverse_kinematics), of the positioner's joint
    /// rates and accelerations and of [`DirectionMechanism::direction_joint_motion`].
    pub fn joint_state(
        &self,
        tool: &ToolState,
        mode: ComposedMode,
    ) -> Result<(JointSample<3>, JointSample<2>)> {
        let v = ensure_direction("tool direction", &tool.direction)?;
        let positioner = joint_sample(
            &self.positioner,
            &self.platform_state(tool),
            mode.positioner,
        )?;
        let d = self.orienter_motion(&ToolState {
            direction: v,
            ..*tool
        });
        let q = self.orienter.inverse_direction(&d.v, mode.orienter)?;
        self.orienter.direction_joint_limits().check(&q)?;
        let (qdot, qddot) = self
            .orienter
            .direction_joint_motion(&d.v, &d.v_dot, &d.v_ddot, &q)?;
        Ok((
            positioner,
            JointSample {
                time: tool.tip.time,
                q,
                qdot,
                qddot,
            },
        ))
    }

    /// [`joint_state`](Self::joint_state) at every tool state of a sampled trajectory.
    ///
    /// # Errors
    /// [`KinematicsError::AtSample`] naming the first failing sample, its time and the cause
    /// (e.g. [`KinematicsError::JointLimit`] when the arm leaves its bounds).
    pub fn joint_profile(
        &self,
        states: &[ToolState],
        mode: ComposedMode,
    ) -> Result<ComposedProfile> {
        let mut positioner = Vec::with_capacity(states.len());
        let mut orienter = Vec::with_capacity(states.len());
        for (sample, tool) in states.iter().enumerate() {
            let (p, o) = self
                .joint_state(tool, mode)
                .map_err(|e| KinematicsError::AtSample {
                    sample,
                    time: tool.tip.time,
                    source: Box::new(e),
                })?;
            positioner.push(p);
            orienter.push(o);
        }
        Ok(ComposedProfile {
            positioner: JointProfile {
                samples: positioner,
            },
            orienter: JointProfile { samples: orienter },
        })
    }
}
