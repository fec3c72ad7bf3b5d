//! The error type of the crate.

use pkm_kinematics::KinematicsError;
use thiserror::Error;

pub(crate) use pkm_kinematics::{ensure_non_negative, ensure_positive};

/// Everything that can go wrong in a dynamic computation.
///
/// The parameter variants ([`Parameter`](Self::Parameter),
/// [`InertiaNotSymmetric`](Self::InertiaNotSymmetric),
/// [`InertiaNotPositive`](Self::InertiaNotPositive),
/// [`TriangleInequality`](Self::TriangleInequality)) are raised once, by constructors: fix the
/// parameter set. The others depend on the state asked for (an unreachable or singular pose, a
/// non-finite input, a wrench on a body that does not exist) and can be recorded by a caller
/// that sweeps many states.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// A kinematic computation failed (unreachable pose, singularity, joint limit...).
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// A scalar parameter is out of its domain.
    #[error(transparent)]
    Parameter(#[from] pkm_kinematics::ParameterError),
    /// An inertia tensor is not symmetric (relative tolerance 1e-9 of its largest entry).
    #[error(
        "inertia tensor not symmetric: I[{row}][{col}] = {upper} but I[{col}][{row}] = {lower}"
    )]
    InertiaNotSymmetric {
        /// Row of the upper-triangle entry.
        row: usize,
        /// Column of the upper-triangle entry.
        col: usize,
        /// `I[row][col]` (kg m^2).
        upper: f64,
        /// `I[col][row]` (kg m^2).
        lower: f64,
    },
    /// An inertia tensor has a negative principal moment (it is not positive semi-definite).
    #[error("inertia tensor not positive semi-definite: principal moment {moment} kg m^2")]
    InertiaNotPositive {
        /// The most negative principal moment (kg m^2).
        moment: f64,
    },
    /// The principal moments violate the triangle inequality `I_a + I_b >= I_c`, which every
    /// physical mass distribution satisfies.
    #[error("principal moments {moments:?} kg m^2 violate the triangle inequality")]
    TriangleInequality {
        /// The principal moments, ascending (kg m^2).
        moments: [f64; 3],
    },
    /// An input value is NaN or infinite.
    #[error("non-finite input: {what}[{index}] = {value}")]
    NonFinite {
        /// Which input (e.g. `"force"`, `"gravity"`).
        what: &'static str,
        /// Component index.
        index: usize,
        /// The value (NaN or +-inf).
        value: f64,
    },
    /// A result is NaN or infinite although every input was finite: the inputs are so large
    /// that the computation overflows `f64`. `what` names the quantity (e.g. `"actuator forces"`);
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
    /// An external wrench names a body the mechanism does not have.
    #[error("external wrench on body {body}, but the mechanism has {count} bodies")]
    NoSuchBody {
        /// The requested body index.
        body: usize,
        /// Number of bodies of the mechanism.
        count: usize,
    },
    /// A described mechanism asked for its dynamics has no body with a mass or an inertia:
    /// give a joint a `link` (a `mass` or `beams`), a parallelogram its `width` and `bars`, a
    /// leg a `platform_link` or the mechanism a `platform` body.
    #[error(
        "mechanism `{mechanism}` has no body with a mass: give a joint a `link` (a `mass` or \
         `beams`), a parallelogram its `width` and `bars`, a leg a `platform_link` or the \
         mechanism a `platform`"
    )]
    NoInertia {
        /// The description's name.
        mechanism: String,
    },
    /// A body of a description is not a physical rigid body (fix its link in the
    /// description).
    #[error("{body}: {source}")]
    InvalidBody {
        /// Which body (the leg and joint of a link or a bar, the leg of a platform link).
        body: crate::chain::ChainBody,
        /// What is wrong with it.
        source: Box<DynamicsError>,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = DynamicsError> = std::result::Result<T, E>;

/// Checks that every component of `v` is finite.
///
/// # Errors
/// [`DynamicsError::NonFinite`] naming the first offending component.
pub(crate) fn ensure_finite(what: &'static str, v: &[f64]) -> Result<()> {
    match v.iter().position(|c| !c.is_finite()) {
        Some(index) => Err(DynamicsError::NonFinite {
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
/// [`DynamicsError::Overflow`] naming `what` and the first offending component.
pub(crate) fn ensure_finite_result(what: &'static str, v: &[f64]) -> Result<()> {
    match pkm_kinematics::error::first_non_finite(v) {
        Some((index, value)) => Err(DynamicsError::Overflow { what, index, value }),
        None => Ok(()),
    }
}
