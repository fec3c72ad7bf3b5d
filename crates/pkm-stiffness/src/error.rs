//! The error type of the crate.

use pkm_kinematics::KinematicsError;
use thiserror::Error;

pub(crate) use pkm_kinematics::ensure_positive;

/// Everything that can go wrong in a stiffness computation.
///
/// [`StiffnessError::Parameter`] is raised once, by constructors; the other variants
/// describe a configuration or a model that has no finite, regular answer, and name the value
/// that shows it, so that an optimizer can record why a design or a pose was rejected.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum StiffnessError {
    /// A physical or numerical parameter is out of its domain (raised by constructors).
    #[error(transparent)]
    Parameter(#[from] pkm_kinematics::ParameterError),
    /// An input matrix or vector contains NaN or an infinity.
    #[error("non-finite input: {what}[{index}] = {value}")]
    NonFinite {
        /// Which input (e.g. `"wrench"`, `"mass matrix"`).
        what: &'static str,
        /// Index of the first offending component (column-major for matrices).
        index: usize,
        /// The value.
        value: f64,
    },
    /// A result is NaN or infinite although every input was finite: the inputs are so large
    /// that the computation overflows `f64`. `what` names the quantity (e.g. `"planar stiffness"`);
    /// scale the inputs down.
    #[error("{what}[{index}] = {value}: the computation overflows (finite inputs too large)")]
    Overflow {
        /// Which result.
        what: &'static str,
        /// Index of the first non-finite component.
        index: usize,
        /// The value (NaN or +-inf).
        value: f64,
    },
    /// Two inputs that must have matching sizes do not.
    #[error("dimension mismatch in {what}: expected {expected}, got {found}")]
    DimensionMismatch {
        /// Which input.
        what: &'static str,
        /// Expected size.
        expected: usize,
        /// Size received.
        found: usize,
    },
    /// A matrix that must be symmetric positive definite is not (or is numerically singular).
    ///
    /// For a Cartesian stiffness matrix this means the structure is a mechanism in some
    /// direction (a singular posture, or legs whose passive joints leave a motion free); for a
    /// leg compliance it means the leg has a direction with no virtual spring (it is rigid
    /// there), which the virtual joint method cannot represent: add a spring.
    #[error("{what} is not positive definite (smallest pivot or eigenvalue {smallest:.3e})")]
    NotPositiveDefinite {
        /// Which matrix (e.g. `"Cartesian stiffness"`, `"leg 1 compliance S_theta"`).
        what: &'static str,
        /// Smallest pivot or eigenvalue found, relative to the largest diagonal term.
        smallest: f64,
    },
    /// The configuration `(x, q)` given for a mechanism does not close leg `leg`'s loop.
    #[error("configuration does not close leg {leg} (loop residual {residual:.3e} m)")]
    NotAssembled {
        /// Index of the leg (0-based).
        leg: usize,
        /// Length of the loop-closure error (m).
        residual: f64,
    },
    /// The legs of a virtual joint model do not end at the same point, so their Cartesian
    /// stiffness matrices (each expressed at its own end) cannot be summed (eq. 2.37).
    #[error("leg {leg} ends {distance:.3e} m away from leg 0")]
    LegsDisconnected {
        /// Index of the leg (0-based).
        leg: usize,
        /// Distance (m) between its end point and that of leg 0.
        distance: f64,
    },
    /// A node index that does not belong to the structure.
    #[error("node {node} does not exist (the structure has {count})")]
    UnknownNode {
        /// The index.
        node: usize,
        /// Number of nodes.
        count: usize,
    },
    /// The sparse solver of a large structure failed for a reason that is not a property of
    /// the structure (it could not allocate its factorization, or an index overflowed): use
    /// [`crate::Solver::Dense`] for a structure that fits in memory as a dense matrix, or
    /// mesh it more coarsely.
    #[error("{what}: {reason}")]
    SparseSolver {
        /// Which step (e.g. `"sparse Cholesky factorization of K_ff"`).
        what: &'static str,
        /// What went wrong.
        reason: &'static str,
    },
    /// The kinematics rejected the pose (unreachable, singular, non-finite, invalid mode).
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// A described mechanism asked for its stiffness lacks the elastic data of a body: a link
    /// with extent (a non-zero `to_next`), a leg's part of the platform or a parallelogram's
    /// long sides has neither a beam (a section) nor `rigid = true`.
    #[error("leg {leg}, {}: {what} needs beams (a section) or rigid = true", joint_name(*joint))]
    MissingSection {
        /// Index of the leg (0-based).
        leg: usize,
        /// Index of the described joint whose body it is; `None` for the leg's platform link.
        joint: Option<usize>,
        /// Which body (e.g. `"link"`, `"parallelogram bars"`, `"platform link"`).
        what: &'static str,
    },
    /// A described mechanism uses a body or a joint that the stiffness models of the chain do
    /// not support (e.g. a spring on a parallelogram, a half of a parallelogram without any
    /// elastic member).
    #[error("leg {leg}, {}: {what}", joint_name(*joint))]
    UnsupportedDescription {
        /// Index of the leg (0-based).
        leg: usize,
        /// Index of the described joint; `None` for the leg as a whole or its platform link.
        joint: Option<usize>,
        /// What is not supported.
        what: &'static str,
    },
}

/// `joint j` or `platform link`, for the messages of the description errors.
fn joint_name(joint: Option<usize>) -> String {
    joint.map_or_else(|| "platform link".to_string(), |j| format!("joint {j}"))
}

/// Shorthand for results of this crate.
pub type Result<T, E = StiffnessError> = std::result::Result<T, E>;

/// Checks that every component of `v` is finite.
///
/// # Errors
/// [`StiffnessError::NonFinite`] naming the first offending component.
pub(crate) fn ensure_finite(what: &'static str, v: &[f64]) -> Result<()> {
    match v.iter().position(|c| !c.is_finite()) {
        Some(index) => Err(StiffnessError::NonFinite {
            what,
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}

/// Checks that every component of the result `v` is finite.
///
/// # Errors
/// [`StiffnessError::Overflow`] naming `what` and the first offending component.
pub(crate) fn ensure_finite_result(what: &'static str, v: &[f64]) -> Result<()> {
    match pkm_kinematics::error::first_non_finite(v) {
        Some((index, value)) => Err(StiffnessError::Overflow { what, index, value }),
        None => Ok(()),
    }
}
