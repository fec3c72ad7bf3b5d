//! Resource limits of a run: the memory of its populations and the evaluations it may
//! spend, checked against estimates before anything is allocated or evaluated.

use crate::error::{MooError, Result};
use crate::termination::Termination;

/// Bytes per individual besides its values: three vector headers, the violation and the
/// failure reason (`3 x 24 + 8 + 24` on 64-bit targets).
const INDIVIDUAL_OVERHEAD: f64 = 104.0;

/// The resource budget of a [`Run`](crate::Run).
///
/// [`Run::start`](crate::Run::start), [`Run::new`](crate::Run::new),
/// [`Run::resume`](crate::Run::resume) and [`minimize`](crate::minimize) use
/// [`Limits::default`]: 1 GiB for the populations and 10^9 evaluations. A setup beyond them
/// is refused with [`MooError::Budget`], which states the estimate; raise the limits with
/// [`Run::start_with_limits`](crate::Run::start_with_limits) or
/// [`Run::resume_with_limits`](crate::Run::resume_with_limits). A library that runs the
/// optimizer for its users states in [`raise`](Self::raise) where they raise the limits
/// (a setting of its own, a command-line flag), and the error repeats it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Largest estimated memory of the populations, bytes (default `2^30`, 1 GiB).
    pub max_memory_bytes: f64,
    /// Largest number of evaluations a [`Termination`] may allow (default 10^9).
    pub max_evaluations: f64,
    /// Where the limits are raised, quoted by [`MooError::Budget`] (default:
    /// ``"`Limits` and `Run::start_with_limits`"``).
    pub raise: &'static str,
}

impl Default for Limits {
    fn default() -> Self {
        Self::new(
            (1u64 << 30) as f64,
            1e9,
            "`Limits` and `Run::start_with_limits`",
        )
    }
}

impl Limits {
    /// Limits of `max_memory_bytes` bytes and `max_evaluations` evaluations, raised where
    /// `raise` says.
    #[must_use]
    pub const fn new(max_memory_bytes: f64, max_evaluations: f64, raise: &'static str) -> Self {
        Self {
            max_memory_bytes,
            max_evaluations,
            raise,
        }
    }

    /// Estimated memory (bytes) of a run with populations of `pop_size` on a problem with
    /// `n_values = n_var + n_obj + n_con` values per individual: the merged population of
    /// the survival (parents and as many offspring, `2 pop_size` individuals) at
    /// `8 n_values` bytes plus 104 bytes of bookkeeping each.
    pub fn memory_estimate(pop_size: usize, n_values: usize) -> f64 {
        2.0 * pop_size as f64 * (8.0 * n_values as f64 + INDIVIDUAL_OVERHEAD)
    }

    /// Checks the memory estimate of [`memory_estimate`](Self::memory_estimate).
    ///
    /// # Errors
    /// [`MooError::Budget`] if it exceeds [`max_memory_bytes`](Self::max_memory_bytes).
    pub fn check_memory(&self, pop_size: usize, n_values: usize) -> Result<()> {
        let estimate = Self::memory_estimate(pop_size, n_values);
        self.within("population memory (bytes)", estimate, self.max_memory_bytes)
    }

    /// Checks the evaluations a termination allows with populations of `pop_size`: at most
    /// `pop_size` per generation for the generation limit, the evaluation limit plus one
    /// generation's overshoot; a time limit alone bounds the time, not the evaluations, and
    /// is accepted.
    ///
    /// # Errors
    /// [`MooError::Budget`] if the estimate exceeds [`max_evaluations`](Self::max_evaluations).
    pub fn check_work(&self, termination: &Termination, pop_size: usize) -> Result<()> {
        termination.evaluation_bound(pop_size).map_or(Ok(()), |e| {
            self.within("evaluations", e, self.max_evaluations)
        })
    }

    /// `Ok` if `estimate <= limit`, else the [`MooError::Budget`] of `what`.
    fn within(&self, what: &'static str, estimate: f64, limit: f64) -> Result<()> {
        if estimate > limit {
            return Err(MooError::Budget {
                what,
                estimate,
                limit,
                raise: self.raise,
            });
        }
        Ok(())
    }
}
