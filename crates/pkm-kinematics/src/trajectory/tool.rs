//! Tool trajectories: a tool-tip motion together with the tool direction, for 5-axis tasks.

use crate::deserialize_through;
use nalgebra::Vector3;

use super::sampling::{CartesianState, MAX_SAMPLES, Trajectory, sample_times, times_every};
use crate::error::{Result, ensure_direction, ensure_finite_result};

/// Tool-tip state and tool direction `v` (unit vector, fig. 3.6-3.7) with its first and
/// second time derivatives, at one time (`tip.time`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ToolState {
    /// Tool tip `P`: position (m), velocity (m/s), acceleration (m/s^2).
    pub tip: CartesianState,
    /// Unit tool direction `v`.
    pub direction: Vector3<f64>,
    /// `dv/dt` (1/s), orthogonal to `v`.
    pub direction_rate: Vector3<f64>,
    /// `d^2v/dt^2` (1/s^2).
    pub direction_acceleration: Vector3<f64>,
}

impl ToolState {
    /// The state if its direction's rates are finite: tool angles or speeds far beyond a
    /// machine's overflow them, which is then an error naming them.
    ///
    /// # Errors
    /// [`KinematicsError::Overflow`](crate::KinematicsError::Overflow).
    pub(crate) fn checked(self) -> Result<Self> {
        ensure_finite_result("tool direction rate", self.direction_rate.as_slice())?;
        ensure_finite_result(
            "tool direction acceleration",
            self.direction_acceleration.as_slice(),
        )?;
        Ok(self)
    }

    /// Angular velocity `omega = v x vdot` (rad/s) of the tool axis, the one without a
    /// component about `v` (a 2-dof wrist cannot spin the tool about its axis).
    #[must_use]
    pub fn axis_angular_velocity(&self) -> Vector3<f64> {
        self.direction.cross(&self.direction_rate)
    }
}

/// A motion of a tool: tip position and tool direction as functions of time.
pub trait ToolTrajectory: Send + Sync {
    /// Total time (s).
    fn duration(&self) -> f64;

    /// The tool state at time `t` (s), clamped to `[0, duration]`.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite)(crate::KinematicsError::NonFinite) for a non-finite `t`.
    fn tool_state_at(&self, t: f64) -> Result<ToolState>;

    /// `count >= 2` tool states equally spaced in time, from 0 to `duration` inclusive.
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`](crate::KinematicsError::Parameter) for
    /// `count < 2`, [`KinematicsError::OverBudget`](crate::KinematicsError::OverBudget)
    /// for more than [`MAX_SAMPLES`].
    fn sample_tool(&self, count: usize) -> Result<Vec<ToolState>> {
        sample_times(self.duration(), count, MAX_SAMPLES)?
            .map(|t| self.tool_state_at(t))
            .collect()
    }

    /// Tool states every `step` seconds from 0, plus the final state (as
    /// [`Trajectory::sample_every`]).
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`](crate::KinematicsError::Parameter) for a
    /// non-positive step, [`KinematicsError::OverBudget`](crate::KinematicsError::OverBudget)
    /// for more than [`MAX_SAMPLES`] states.
    fn sample_tool_every(&self, step: f64) -> Result<Vec<ToolState>> {
        times_every(self.duration(), step, MAX_SAMPLES)?
            .map(|t| self.tool_state_at(t))
            .collect()
    }
}

/// A tip [`Trajectory`] with a constant unit tool direction, e.g. the rectangular pocket of
/// sec. 4.3.2 milled with a vertical tool by a 5-axis machine.
///
/// With `serde`, it deserializes through [`ConstantToolDirection::new`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "ConstantToolFields")
)]
pub struct ConstantToolDirection {
    trajectory: Trajectory,
    direction: Vector3<f64>,
}

deserialize_through!(
    ConstantToolDirection,
    ConstantToolFields {
        trajectory: Trajectory,
        direction: Vector3<f64>,
    },
    |f| ConstantToolDirection::new(f.trajectory, f.direction)
);

impl ConstantToolDirection {
    /// `trajectory` with the tool along `direction` (any non-zero length; normalized).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`](crate::KinematicsError::NonFinite), [`KinematicsError::InvalidDirection`](crate::KinematicsError::InvalidDirection) for a zero vector.
    pub fn new(trajectory: Trajectory, direction: Vector3<f64>) -> Result<Self> {
        Ok(Self {
            trajectory,
            direction: ensure_direction("tool direction", &direction)?,
        })
    }

    /// The tip trajectory.
    #[must_use]
    pub fn trajectory(&self) -> &Trajectory {
        &self.trajectory
    }
}

impl ToolTrajectory for ConstantToolDirection {
    fn duration(&self) -> f64 {
        self.trajectory.duration()
    }

    fn tool_state_at(&self, t: f64) -> Result<ToolState> {
        Ok(ToolState {
            tip: self.trajectory.state_at(t)?,
            direction: self.direction,
            direction_rate: Vector3::zeros(),
            direction_acceleration: Vector3::zeros(),
        })
    }
}
