//! Resource limits: the memory and the work a call may spend, checked against an estimate
//! before anything is allocated or evaluated.
//!
//! Every size a user chooses (lattice steps, orientation samples, grid counts, starts of a
//! multi-start search) is turned into an estimate of the bytes it allocates and of the
//! model evaluations it costs, and compared with a [`ResourceLimits`] before the work
//! begins. Beyond the limits the call returns [`KinematicsError::OverBudget`], which states
//! the estimate, the limit and where to raise it; the crates above this one (design, path
//! placement) use the same type and error. The trajectory samplers keep their own count
//! limit, [`MAX_SAMPLES`](crate::trajectory::MAX_SAMPLES), with
//! [`Trajectory::sample_every_within`](crate::trajectory::Trajectory::sample_every_within).

use crate::error::{KinematicsError, Result};

/// The memory and work a call may spend.
///
/// [`ResourceLimits::default`] allows 1 GiB and `10^9` model evaluations (poses checked,
/// placements evaluated): minutes to hours of work on one core, far beyond the thesis'
/// studies (a 3-PRR workspace search at step `R/50` is below `10^5` poses, the path
/// placement study below `10^5` placements). A call beyond them is refused; a caller who
/// means the size raises the limits with [`scaled`](Self::scaled) or by setting the fields.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct ResourceLimits {
    /// Largest estimated memory of one call (bytes; default `2^30`, 1 GiB).
    pub max_memory_bytes: usize,
    /// Largest estimated number of model evaluations of one call (default `10^9`).
    pub max_work: usize,
}

impl Default for ResourceLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl ResourceLimits {
    /// The default limits, usable in constants: 1 GiB and `10^9` evaluations.
    pub const DEFAULT: Self = Self {
        max_memory_bytes: 1 << 30,
        max_work: 1_000_000_000,
    };

    /// Both limits multiplied by `factor` (`> 0`; saturating at `usize::MAX`, and at least
    /// 1 each), e.g. `ResourceLimits::default().scaled(100.0)` for a long run.
    #[must_use]
    pub fn scaled(self, factor: f64) -> Self {
        // `as` saturates: NaN gives 0 (then 1), +inf gives usize::MAX
        let scale = |limit: usize| ((limit as f64 * factor) as usize).max(1);
        Self {
            max_memory_bytes: scale(self.max_memory_bytes),
            max_work: scale(self.max_work),
        }
    }

    /// Checks an estimate of `bytes` allocated for `what`.
    ///
    /// # Errors
    /// [`KinematicsError::OverBudget`] if `bytes` exceeds
    /// [`max_memory_bytes`](Self::max_memory_bytes) (or is NaN).
    pub fn check_memory(&self, what: &'static str, bytes: f64) -> Result<()> {
        within(what, bytes, self.max_memory_bytes)
    }

    /// Checks an estimate of `evaluations` model evaluations for `what`.
    ///
    /// # Errors
    /// [`KinematicsError::OverBudget`] if `evaluations` exceeds
    /// [`max_work`](Self::max_work) (or is NaN).
    pub fn check_work(&self, what: &'static str, evaluations: f64) -> Result<()> {
        within(what, evaluations, self.max_work)
    }
}

/// Where a [`ResourceLimits`] is raised, as the errors say.
pub const RAISE: &str = "the call's `ResourceLimits` (the `pkm` command: `--limits FACTOR`)";

/// `Ok` if `estimate <= limit`, else the [`KinematicsError::OverBudget`] of `what`.
fn within(what: &'static str, estimate: f64, limit: usize) -> Result<()> {
    if estimate <= limit as f64 {
        Ok(())
    } else {
        Err(KinematicsError::OverBudget {
            what,
            estimate,
            limit,
            raise: RAISE,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An estimate at the limit passes, one above it (or NaN) is refused with the estimate
    /// and the limit; scaling multiplies both limits and saturates.
    #[test]
    fn estimates_beyond_the_limits_are_refused_with_the_figures() {
        let l = ResourceLimits {
            max_memory_bytes: 1000,
            max_work: 10,
        };
        assert!(l.check_memory("m", 1000.0).is_ok());
        assert!(l.check_work("w", 10.0).is_ok());
        assert_eq!(
            l.check_work("w", 11.0),
            Err(KinematicsError::OverBudget {
                what: "w",
                estimate: 11.0,
                limit: 10,
                raise: RAISE,
            })
        );
        assert!(l.check_memory("m", f64::NAN).is_err());
        assert!(l.check_memory("m", f64::INFINITY).is_err());
        let big = l.scaled(3.0);
        assert_eq!((big.max_memory_bytes, big.max_work), (3000, 30));
        assert_eq!(l.scaled(f64::INFINITY).max_work, usize::MAX);
        assert_eq!(l.scaled(0.0).max_work, 1);
    }
}
