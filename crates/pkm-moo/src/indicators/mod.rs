//! Quality indicators: exact hypervolume and distance-based indicators (GD, GD+, IGD, IGD+),
//! written from the papers.

mod distance;
mod hypervolume;

pub use distance::{gd, gd_plus, igd, igd_plus};
pub use hypervolume::hypervolume;

use crate::error::{MooError, Result};

/// `value` if it is finite: the result of indicator `what` over finite points whose
/// differences overflow (points near `+-f64::MAX`) is an error, not `inf` or NaN.
///
/// # Errors
/// [`MooError::Overflow`] naming the indicator.
pub(crate) fn finite_result(what: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MooError::Overflow {
            what,
            index: 0,
            value,
        })
    }
}

/// Checks that every point has dimension `m` and finite values.
pub(crate) fn check_points<T: AsRef<[f64]>>(what: &'static str, pts: &[T], m: usize) -> Result<()> {
    for (i, p) in pts.iter().enumerate() {
        let p = p.as_ref();
        if p.len() != m {
            return Err(MooError::DimensionMismatch {
                what,
                expected: m,
                found: p.len(),
            });
        }
        if let Some(j) = p.iter().position(|v| !v.is_finite()) {
            return Err(MooError::NonFinite {
                what,
                index: i * m + j,
                value: p[j],
            });
        }
    }
    Ok(())
}
