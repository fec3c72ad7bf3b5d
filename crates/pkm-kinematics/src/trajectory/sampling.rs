//! Trajectories: a path plus a time law, sampled to time series of operational states.

use super::path::{Path, PathPoint};
use super::profile::{SpeedProfile, TimeLaw};
use crate::ParameterError;
use crate::error::{KinematicsError, Result, ensure_finite, ensure_finite_result, ensure_positive};
use crate::linalg::Vector;

/// Operational state at one time: position `x` (m, rad), velocity `xdot` and acceleration
/// `xddot`. Input of [`joint_profile`](super::joint_profile).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OperationalState<const N: usize> {
    /// Time (s).
    pub time: f64,
    /// Operational coordinates `x`.
    pub x: Vector<N>,
    /// Their first time derivative `xdot`.
    pub xdot: Vector<N>,
    /// Their second time derivative `xddot`.
    pub xddot: Vector<N>,
}

/// Cartesian state of a point: position (m), velocity (m/s), acceleration (m/s^2).
pub type CartesianState = OperationalState<3>;

impl<const N: usize> OperationalState<N> {
    /// The state if its velocity and acceleration are finite: speeds far beyond any machine's
    /// (1e154 m/s) overflow the acceleration, which is then an error naming it.
    ///
    /// # Errors
    /// [`KinematicsError::Overflow`](crate::KinematicsError::Overflow).
    pub(crate) fn checked(self) -> Result<Self> {
        ensure_finite_result("trajectory velocity", self.xdot.as_slice())?;
        ensure_finite_result("trajectory acceleration", self.xddot.as_slice())?;
        Ok(self)
    }
}

/// One piece of a trajectory traversed with one time law.
#[derive(Clone, Debug, PartialEq)]
struct Piece {
    /// Arc length at the start of the piece (m).
    s_start: f64,
    /// Time at the start of the piece (s).
    t_start: f64,
    law: TimeLaw,
}

/// A path traversed in time: `p(t) = path(s(t))`, with
/// `pdot = t s'` and `pddot = t s'' + kappa s'^2` (`t` the unit tangent, `kappa` the
/// curvature vector, `s'` the speed along the path).
///
/// The time law is planned either over the whole path ([`Trajectory::new`]) or per smooth
/// piece, resting at every corner ([`Trajectory::stop_at_corners`]).
///
/// # Example
/// The rectangular test path of sec. 4.3.2, 0.05 m x 0.10 m at 1 m/s, sampled every 1 ms:
/// ```
/// use pkm_kinematics::trajectory::{Path, SpeedProfile, Trajectory};
///
/// let path = Path::rectangle(0.10, 0.05)?;
/// let traj = Trajectory::new(path, SpeedProfile::constant(1.0)?)?;
/// assert!((traj.duration() - 0.30).abs() < 1e-12);
/// let samples = traj.sample_every(1e-3)?;
/// assert_eq!(samples.len(), 301);
/// # Ok::<(), pkm_kinematics::KinematicsError>(())
/// ```
///
/// With `serde`, a trajectory is stored as what it was made from (`path`, `profile` and
/// `rest_at_corners`) and deserializes through [`Trajectory::new`] or
/// [`Trajectory::stop_at_corners`], so its time law is always a planned one.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(into = "TrajectoryFields", try_from = "TrajectoryFields")
)]
pub struct Trajectory {
    path: Path,
    profile: SpeedProfile,
    rest_at_corners: bool,
    pieces: Vec<Piece>,
    duration: f64,
}

/// The serialized form of a [`Trajectory`], planned again on deserialization.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct TrajectoryFields {
    path: Path,
    profile: SpeedProfile,
    #[serde(default)]
    rest_at_corners: bool,
}

#[cfg(feature = "serde")]
impl TryFrom<TrajectoryFields> for Trajectory {
    type Error = KinematicsError;
    fn try_from(f: TrajectoryFields) -> Result<Self> {
        if f.rest_at_corners {
            Self::stop_at_corners(f.path, f.profile)
        } else {
            Self::new(f.path, f.profile)
        }
    }
}

#[cfg(feature = "serde")]
impl From<Trajectory> for TrajectoryFields {
    fn from(t: Trajectory) -> Self {
        Self {
            path: t.path,
            profile: t.profile,
            rest_at_corners: t.rest_at_corners,
        }
    }
}

impl Trajectory {
    /// `profile` over the whole path (with [`SpeedProfile::Constant`], the thesis' constant
    /// speed; with a rest-to-rest profile, the tangent jumps of a polyline still give
    /// velocity jumps: use [`Trajectory::stop_at_corners`] there).
    ///
    /// # Errors
    /// Those of [`SpeedProfile::plan`].
    pub fn new(path: Path, profile: SpeedProfile) -> Result<Self> {
        let law = profile.plan(path.length())?;
        let duration = law.duration();
        Ok(Self {
            path,
            profile,
            rest_at_corners: false,
            pieces: vec![Piece {
                s_start: 0.0,
                t_start: 0.0,
                law,
            }],
            duration,
        })
    }

    /// `profile` applied separately to each smooth piece of the path (consecutive segments
    /// whose tangents agree at the junction), so that with a rest-to-rest profile the
    /// motion stops at every corner and the velocity is continuous.
    ///
    /// # Errors
    /// Those of [`SpeedProfile::plan`].
    pub fn stop_at_corners(path: Path, profile: SpeedProfile) -> Result<Self> {
        let count = path.segments().len();
        let mut pieces = Vec::new();
        let mut first = 0;
        let mut t_start = 0.0;
        for k in 1..=count {
            if k == count || !path.is_smooth_at(k) {
                let s_start = path.segment_start(first);
                let law = profile
                    .plan(path.segment_start(k) - s_start)
                    .map_err(|e| match e {
                        KinematicsError::DegeneratePath { length, .. } => {
                            KinematicsError::DegeneratePath {
                                segment: first,
                                length,
                            }
                        }
                        other => other,
                    })?;
                let duration = law.duration();
                pieces.push(Piece {
                    s_start,
                    t_start,
                    law,
                });
                t_start += duration;
                first = k;
            }
        }
        Ok(Self {
            path,
            profile,
            rest_at_corners: true,
            pieces,
            duration: t_start,
        })
    }

    /// The geometric path.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Total time (s).
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Path point and speed/acceleration along the path at time `t`.
    fn local(&self, t: f64) -> Result<(PathPoint, f64, f64)> {
        ensure_finite("time", &[t])?;
        let t = t.clamp(0.0, self.duration);
        let k = self
            .pieces
            .partition_point(|p| p.t_start + p.law.duration() < t)
            .min(self.pieces.len() - 1);
        let piece = &self.pieces[k];
        let state = piece.law.at(t - piece.t_start);
        let point = self.path.point(piece.s_start + state.s)?;
        Ok((point, state.speed, state.acceleration))
    }

    /// Path point (position, unit tangent, curvature vector) reached at time `t` (s, clamped
    /// to `[0, duration]`).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] for a non-finite `t`.
    pub fn path_point_at(&self, t: f64) -> Result<PathPoint> {
        Ok(self.local(t)?.0)
    }

    /// Position, velocity and acceleration at time `t` (s, clamped to `[0, duration]`).
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] for a non-finite `t`.
    pub fn state_at(&self, t: f64) -> Result<CartesianState> {
        let (point, speed, acceleration) = self.local(t)?;
        CartesianState {
            time: t.clamp(0.0, self.duration),
            x: point.position,
            xdot: point.tangent * speed,
            xddot: point.tangent * acceleration + point.curvature * (speed * speed),
        }
        .checked()
    }

    /// `count >= 2` states equally spaced in time, from 0 to `duration` inclusive.
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for `count < 2`, [`KinematicsError::OverBudget`] for
    /// more than [`MAX_SAMPLES`].
    pub fn sample(&self, count: usize) -> Result<Vec<CartesianState>> {
        sample_times(self.duration, count, MAX_SAMPLES)?
            .map(|t| self.state_at(t))
            .collect()
    }

    /// States every `step` seconds from 0, plus the final state if `duration` is not a
    /// multiple of `step` (to 1e-9 of a step); at most [`MAX_SAMPLES`] of them.
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for a non-positive step,
    /// [`KinematicsError::OverBudget`] when the step would give more than [`MAX_SAMPLES`]
    /// states (checked before anything is allocated; see [`Self::sample_every_within`]).
    pub fn sample_every(&self, step: f64) -> Result<Vec<CartesianState>> {
        self.sample_every_within(step, MAX_SAMPLES)
    }

    /// As [`Self::sample_every`], with at most `max_samples` states instead of
    /// [`MAX_SAMPLES`] (each state is 80 bytes).
    ///
    /// # Errors
    /// As [`Self::sample_every`], with `max_samples` as the limit.
    pub fn sample_every_within(
        &self,
        step: f64,
        max_samples: usize,
    ) -> Result<Vec<CartesianState>> {
        times_every(self.duration, step, max_samples)?
            .map(|t| self.state_at(t))
            .collect()
    }
}

/// The default limit on the number of states one sampling call returns: one million
/// (80 MB of [`CartesianState`]s, e.g. 1000 s of motion every millisecond). Larger counts are
/// refused with [`KinematicsError::OverBudget`] before anything is allocated;
/// [`Trajectory::sample_every_within`] takes another limit.
pub const MAX_SAMPLES: usize = 1_000_000;

/// [`KinematicsError::OverBudget`] if `estimate` (not NaN) exceeds `limit`.
fn check_sample_budget(estimate: f64, limit: usize) -> Result<()> {
    if estimate <= limit as f64 {
        Ok(())
    } else {
        Err(KinematicsError::OverBudget {
            what: "trajectory samples",
            estimate,
            limit,
            raise: "`Trajectory::sample_every_within`",
        })
    }
}

/// The times `0, step, 2 step, ...` below `duration`, then `duration` itself (a last
/// interval shorter than `step` by less than 1e-9 of a step is absorbed).
///
/// # Errors
/// [`KinematicsError::Parameter`] for a non-positive step, [`KinematicsError::OverBudget`]
/// for more than `limit` times.
pub(crate) fn times_every(
    duration: f64,
    step: f64,
    limit: usize,
) -> Result<impl Iterator<Item = f64>> {
    let step = ensure_positive("time step", step)?;
    let intervals = (duration / step - 1e-9).ceil().max(1.0);
    check_sample_budget(intervals + 1.0, limit)?;
    let intervals = intervals as usize;
    Ok((0..intervals)
        .map(move |k| k as f64 * step)
        .chain(std::iter::once(duration)))
}

/// `count` times equally spaced over `[0, duration]`.
///
/// # Errors
/// [`KinematicsError::Parameter`] for `count < 2`, [`KinematicsError::OverBudget`] for
/// `count > limit`.
pub(crate) fn sample_times(
    duration: f64,
    count: usize,
    limit: usize,
) -> Result<impl Iterator<Item = f64>> {
    check_sample_budget(count as f64, limit)?;
    if count < 2 {
        return Err(KinematicsError::Parameter(ParameterError {
            name: "sample count",
            value: count as f64,
            reason: "at least two samples (both ends) are needed",
        }));
    }
    let dt = duration / (count - 1) as f64;
    Ok((0..count).map(move |k| {
        if k + 1 == count {
            duration
        } else {
            k as f64 * dt
        }
    }))
}
