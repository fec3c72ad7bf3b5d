//! The error type of the crate.

use thiserror::Error;

pub use crate::parameter::{ParameterError, ensure_non_negative, ensure_positive};

/// Which Jacobian of `A xdot = B qdot` (eq. 1.5, 2.27) lost rank.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Singularity {
    /// `A` is singular: a parallel (Type 2) singularity, where the platform gains a
    /// degree of freedom and forward kinematics branches meet.
    Parallel,
    /// `B` is singular: a serial (Type 1) singularity, where inverse kinematics branches meet
    /// and the platform loses a degree of freedom.
    Serial,
}

/// Everything that can go wrong in a kinematic computation.
///
/// Every variant names the offending value so that a caller (an optimizer, a path planner)
/// can record *why* a pose or a design was rejected. None of them is a bug of the caller's
/// program except [`KinematicsError::Parameter`], which is raised once, at construction.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum KinematicsError {
    /// A geometric or numerical parameter is out of its domain (raised by constructors).
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// An input value is NaN or infinite.
    #[error("non-finite input: {what}[{index}] = {value}")]
    NonFinite {
        /// Which input (e.g. `"pose"`, `"joint position"`).
        what: &'static str,
        /// Component index.
        index: usize,
        /// The value (NaN or +-inf).
        value: f64,
    },
    /// A result is NaN or infinite although every input was finite: the inputs are so large
    /// (or a Jacobian so close to singular) that the computation overflows `f64`. `what`
    /// names the quantity (e.g. `"joint rates"`); scale the inputs down or stay further from
    /// the singularity.
    #[error("{what}[{index}] = {value}: the computation overflows (finite inputs too large)")]
    Overflow {
        /// Which result (e.g. `"joint rates"`, `"Jacobian A"`).
        what: &'static str,
        /// Component index.
        index: usize,
        /// The value (NaN or +-inf).
        value: f64,
    },
    /// The pose cannot be reached by leg `leg`: its loop closure has no real solution.
    ///
    /// `deficit` measures by how much: for a leg closed by a link of length `L`, it is the
    /// distance (m) by which the link is too short (or too long), so that a caller can tell
    /// a pose just outside the workspace from one far away.
    #[error("pose unreachable by leg {leg} (deficit {deficit:.3e})")]
    Unreachable {
        /// Index of the leg (0-based).
        leg: usize,
        /// How far from reachable (length unit of the mechanism, m for the thesis mechanisms).
        deficit: f64,
    },
    /// A Jacobian is singular (or so ill conditioned that it cannot be inverted reliably).
    #[error("{kind:?} singularity (inverse condition number {inverse_condition:.3e})")]
    Singular {
        /// Which Jacobian lost rank.
        kind: Singularity,
        /// Inverse condition number (2-norm) of that Jacobian, in `[0, 1]`.
        inverse_condition: f64,
    },
    /// A joint position is outside its limits.
    #[error("joint {joint} at {value} is outside [{min}, {max}]")]
    JointLimit {
        /// Index of the joint (0-based).
        joint: usize,
        /// Its value (m or rad).
        value: f64,
        /// Lower limit.
        min: f64,
        /// Upper limit.
        max: f64,
    },
    /// An iterative solver (Newton forward kinematics) did not converge.
    #[error("no convergence after {iterations} iterations (residual {residual:.3e})")]
    NoConvergence {
        /// Iterations performed.
        iterations: usize,
        /// Norm of the final residual.
        residual: f64,
    },
    /// The requested working or assembly mode does not exist for this mechanism.
    #[error("mode {mode} does not exist (the mechanism has {count})")]
    InvalidMode {
        /// The requested mode index.
        mode: u32,
        /// Number of modes of the mechanism.
        count: u32,
    },
    /// A tool direction lies outside the cone that one chain of a spherical mechanism reaches
    /// (the spherical wrist of thesis sec. 3.3.1).
    ///
    /// Chain `chain` reaches the directions whose angle to its base axis lies in an interval
    /// fixed by its two arc angles; `deficit` (rad) is how far outside that interval the
    /// direction is, so a caller can tell a direction just off the reach from a far one.
    #[error("tool direction {direction:?} unreachable by chain {chain} (off by {deficit:.3e} rad)")]
    DirectionUnreachable {
        /// Index of the chain (0-based: 0 for actuator 1, 1 for actuator 2).
        chain: usize,
        /// The requested direction (unit vector, in the mechanism's base frame).
        direction: [f64; 3],
        /// Angle (rad) between the direction and the nearest reachable one.
        deficit: f64,
    },
    /// Joint positions given together with a pose do not assemble with it: the loop-closure
    /// residual exceeds the tolerance of the computation.
    #[error("configuration not assembled (loop-closure residual {residual:.3e} > {tolerance:.1e})")]
    NotAssembled {
        /// Norm of the loop-closure residual `f(x, q)`.
        residual: f64,
        /// The accepted residual.
        tolerance: f64,
    },
    /// A direction vector is zero, or not a unit vector where one is required.
    #[error("invalid direction {direction:?} (norm {norm}): {reason}")]
    InvalidDirection {
        /// The offending vector.
        direction: [f64; 3],
        /// Its Euclidean norm.
        norm: f64,
        /// Which condition it violates.
        reason: &'static str,
    },
    /// A path segment has zero (or non-finite) length, so no motion can be planned on it.
    #[error("path segment {segment} has length {length} (must be finite and > 0)")]
    DegeneratePath {
        /// Index of the segment (0-based).
        segment: usize,
        /// Its length (m).
        length: f64,
    },
    /// Two consecutive path segments do not meet: segment `segment` does not start where
    /// the previous one ends.
    #[error("path segment {segment} starts {gap:.3e} m away from the end of the previous one")]
    DiscontinuousPath {
        /// Index of the segment that does not connect (0-based, >= 1).
        segment: usize,
        /// Distance between the end of segment `segment - 1` and the start of `segment` (m).
        gap: f64,
    },
    /// A kinematic computation failed at one sample of a trajectory (for example the
    /// trajectory leaves the joint bounds: `source` is then a
    /// [`KinematicsError::JointLimit`] naming the joint and the limit).
    #[error("at trajectory sample {sample} (t = {time} s): {source}")]
    AtSample {
        /// Index of the sample (0-based).
        sample: usize,
        /// Time of the sample (s).
        time: f64,
        /// What went wrong there.
        source: Box<KinematicsError>,
    },
    /// A mechanism description (see [`crate::chain`]) is invalid. `leg` and `joint` are
    /// 0-based, after the expansion of symmetric copies; `field` names the entry (e.g.
    /// `"axis"`, `"parameters.L"`). Fix the description; nothing is computed from it.
    #[error("invalid mechanism description{}: {field}: {reason}", description_location(.file, .leg, .joint))]
    InvalidDescription {
        /// The file read, if the description came from one.
        file: Option<String>,
        /// Index of the leg concerned, if any.
        leg: Option<usize>,
        /// Index of the joint in that leg, if any.
        joint: Option<usize>,
        /// The offending entry.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A size the caller chose would need more work or memory than the limit allows (e.g.
    /// a trajectory sampled every picosecond, a workspace lattice of step `1e-9 R`). Nothing
    /// was allocated; if the size is meant, raise the limit where the call offers one:
    /// [`Trajectory::sample_every_within`] for trajectory samples, a
    /// [`ResourceLimits`](crate::ResourceLimits) for memory and work (the `pkm` command's
    /// `--limits` flag scales both).
    ///
    /// [`Trajectory::sample_every_within`]: crate::trajectory::Trajectory::sample_every_within
    #[error(
        "{what}: {estimate:.3e} needed, more than the limit of {limit} (if the size is meant, \
         raise the limit with {raise})"
    )]
    OverBudget {
        /// What is counted (e.g. `"trajectory samples"`).
        what: &'static str,
        /// The estimate for the requested size.
        estimate: f64,
        /// The limit in force.
        limit: usize,
        /// Where the limit is raised (e.g. ``"`Trajectory::sample_every_within`"``).
        raise: &'static str,
    },
    /// A description file cannot be read or is not valid TOML for a description (syntax,
    /// unknown or missing fields); `message` is the parser's, with the line and column.
    #[error("cannot read mechanism description{}: {message}", description_location(.file, &None, &None))]
    DescriptionSyntax {
        /// The file read, if any.
        file: Option<String>,
        /// What the reader or parser reports.
        message: String,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = KinematicsError> = std::result::Result<T, E>;

/// Checks that every component of `v` is finite.
///
/// # Errors
/// [`KinematicsError::NonFinite`] naming the first offending component.
pub fn ensure_finite(what: &'static str, v: &[f64]) -> Result<()> {
    match first_non_finite(v) {
        Some((index, value)) => Err(KinematicsError::NonFinite { what, index, value }),
        None => Ok(()),
    }
}

/// Checks that every component of the result `v` is finite.
///
/// # Errors
/// [`KinematicsError::Overflow`] naming `what` and the first offending component.
pub fn ensure_finite_result(what: &'static str, v: &[f64]) -> Result<()> {
    match first_non_finite(v) {
        Some((index, value)) => Err(KinematicsError::Overflow { what, index, value }),
        None => Ok(()),
    }
}

/// The index and value of the first component of `v` that is NaN or infinite (the check
/// behind [`ensure_finite`] and [`ensure_finite_result`], for the error types of other
/// crates).
#[must_use]
pub fn first_non_finite(v: &[f64]) -> Option<(usize, f64)> {
    v.iter().copied().enumerate().find(|(_, c)| !c.is_finite())
}

/// The unit vector along `v` (any non-zero length), as `what` (e.g. `"tool direction"`).
///
/// # Errors
/// [`KinematicsError::NonFinite`], or [`KinematicsError::InvalidDirection`] for a zero vector.
pub fn ensure_direction(
    what: &'static str,
    v: &nalgebra::Vector3<f64>,
) -> Result<nalgebra::Vector3<f64>> {
    ensure_finite(what, v.as_slice())?;
    let norm = v.norm();
    if norm > 0.0 {
        Ok(v / norm)
    } else {
        Err(KinematicsError::InvalidDirection {
            direction: [v.x, v.y, v.z],
            norm,
            reason: "a direction must be non-zero",
        })
    }
}

/// `" (file F, leg 2, joint 0)"` for the messages of the description errors.
fn description_location(
    file: &Option<String>,
    leg: &Option<usize>,
    joint: &Option<usize>,
) -> String {
    let mut parts = Vec::new();
    if let Some(file) = file {
        parts.push(format!("file {file}"));
    }
    if let Some(leg) = leg {
        parts.push(format!("leg {leg}"));
    }
    if let Some(joint) = joint {
        parts.push(format!("joint {joint}"));
    }
    if parts.is_empty() {
        String::new()
    } else {
        format!(" ({})", parts.join(", "))
    }
}
