//! The error type of the crate.

use thiserror::Error;

/// Everything that can go wrong when setting up or running an optimization.
///
/// A failed *evaluation* of a problem is not an error: it becomes an infeasible individual
/// whose [`failure`](crate::Individual::failure) records the reason, and the run goes on.
/// The variants here are mistakes in the setup (raised once, by constructors or at the
/// start of a run) or inputs to the indicators that have no meaning.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum MooError {
    /// A numerical parameter is out of its domain (raised by constructors).
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Name of the parameter (e.g. `"eta"`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// Which condition it violates.
        reason: &'static str,
    },
    /// A variable has `lower > upper` or a non-finite bound.
    #[error("invalid bounds of variable {index}: [{lower}, {upper}]")]
    InvalidBounds {
        /// Index of the variable.
        index: usize,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// Two sizes that must agree do not (points of different dimension, a population of the
    /// wrong length, a problem with the wrong number of objectives for the algorithm).
    #[error("dimension mismatch in {what}: expected {expected}, got {found}")]
    DimensionMismatch {
        /// What was being checked.
        what: &'static str,
        /// The expected size.
        expected: usize,
        /// The size found.
        found: usize,
    },
    /// An input value is NaN or infinite where a finite value is required.
    #[error("non-finite value in {what}[{index}] = {value}")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// Flat index of the value.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A result is NaN or infinite although every input was finite: the inputs are so large
    /// that the computation overflows `f64`. `what` names the quantity (e.g. `"indicator value"`);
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
    /// An input set is empty where at least one element is required.
    #[error("empty input: {what}")]
    Empty {
        /// Which input.
        what: &'static str,
    },
    /// [`Run::tell`](crate::Run::tell) was called with no batch asked for.
    #[error("ask/tell out of order: {reason}")]
    AskTell {
        /// What was out of order.
        reason: &'static str,
    },
    /// A setup needs more than the run's [`Limits`](crate::Limits) allow (a population too
    /// large for the memory budget, a termination allowing too many evaluations). Nothing
    /// was allocated or evaluated; raise the limit where `raise` says (by default with
    /// [`Run::start_with_limits`](crate::Run::start_with_limits)) if the estimate is meant.
    #[error(
        "{what}: {estimate:.3e} needed, more than the limit of {limit} (if the size is \
         meant, raise the limit with {raise})"
    )]
    Budget {
        /// What was estimated.
        what: &'static str,
        /// The estimate.
        estimate: f64,
        /// The limit it exceeds.
        limit: f64,
        /// Where the limit is raised ([`Limits::raise`](crate::Limits::raise)).
        raise: &'static str,
    },
    /// A checkpoint does not belong to the problem it is resumed with.
    #[error("checkpoint does not match the problem: {reason}")]
    CheckpointMismatch {
        /// What differs.
        reason: &'static str,
    },
    /// A checkpoint is inconsistent in itself (e.g. hand-edited): an individual with the
    /// wrong number of values or a non-finite one, an empty population after the first
    /// generation, state of the wrong size.
    #[error("invalid checkpoint: {reason} (at {index})")]
    InvalidCheckpoint {
        /// What is wrong.
        reason: &'static str,
        /// Index of the offending element (member, vector or subproblem; 0 if none).
        index: usize,
    },
}

/// Result type of the crate.
pub type Result<T, E = MooError> = std::result::Result<T, E>;
