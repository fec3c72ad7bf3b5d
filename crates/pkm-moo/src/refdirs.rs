//! Das-Dennis reference directions on the unit simplex (NSGA-III).

use crate::error::{MooError, Result};
use crate::limits::Limits;

/// The Das and Dennis (1998) structured points: every `w` in the unit simplex of dimension
/// `n_obj` whose coordinates are multiples of `1 / n_partitions`; there are
/// `C(n_obj + n_partitions - 1, n_partitions)` of them (91 for 3 objectives, 12 partitions).
/// Order is that of pymoo's `UniformReferenceDirectionFactory` (lexicographic in the
/// coordinates).
///
/// # Errors
/// [`MooError::InvalidParameter`] if `n_obj` is 0; [`MooError::Budget`] if the points would
/// hold more values than the default [`Limits`]' memory allows (`2^27` values, 1 GiB),
/// checked before anything is allocated.
pub fn das_dennis(n_obj: usize, n_partitions: usize) -> Result<Vec<Vec<f64>>> {
    if n_obj < 1 {
        return Err(MooError::InvalidParameter {
            name: "n_obj",
            value: n_obj as f64,
            reason: "must be >= 1",
        });
    }
    if n_partitions == 0 {
        return Ok(vec![vec![1.0 / n_obj as f64; n_obj]]);
    }
    let limits = Limits::default();
    let limit = limits.max_memory_bytes / 8.0;
    let count = simplex_points(n_obj, n_partitions)
        .filter(|&c| c as f64 * n_obj as f64 <= limit)
        .ok_or(MooError::Budget {
            what: "reference direction values",
            estimate: binomial_estimate(n_obj, n_partitions) * n_obj as f64,
            limit,
            raise: limits.raise,
        })?;
    let h = n_partitions;
    let mut out = Vec::with_capacity(count);
    // the compositions of h into n_obj parts in lexicographic order: the next one adds 1
    // to the last part but one that has something after it, and puts the rest, minus 1, last
    let mut cur = vec![0usize; n_obj];
    cur[n_obj - 1] = h;
    loop {
        out.push(cur.iter().map(|&c| c as f64 / h as f64).collect());
        let mut tail = cur[n_obj - 1];
        let Some(j) = (0..n_obj - 1).rev().find(|&j| {
            let found = tail > 0;
            if !found {
                tail += cur[j];
            }
            found
        }) else {
            break;
        };
        cur[j] += 1;
        cur[j + 1..].fill(0);
        cur[n_obj - 1] = tail - 1;
    }
    Ok(out)
}

/// `C(n_obj + h - 1, h)`, the number of Das-Dennis points, or `None` if it overflows.
fn simplex_points(n_obj: usize, h: usize) -> Option<usize> {
    let r = h.min(n_obj - 1) as u128;
    let n = (n_obj as u128).checked_add(h as u128)? - 1;
    let mut c: u128 = 1;
    for i in 1..=r {
        // c = C(n - r + i, i), exact at every step
        c = c.checked_mul(n - r + i)? / i;
    }
    usize::try_from(c).ok()
}

/// `C(n_obj + h - 1, h)` in floating point (through the log-gamma-free product), for the
/// error message when the exact count overflows.
fn binomial_estimate(n_obj: usize, h: usize) -> f64 {
    let r = h.min(n_obj - 1);
    let n = n_obj as f64 + h as f64 - 1.0;
    (1..=r).fold(1.0, |c, i| c * (n - r as f64 + i as f64) / i as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_simplex() {
        // C(3 + 12 - 1, 12) = 91; C(4 + 7 - 1, 7) = 120; C(2 + 99 - 1, 99) = 100
        for (m, p, n) in [(3, 12, 91), (4, 7, 120), (2, 99, 100), (5, 6, 210)] {
            let w = das_dennis(m, p).unwrap();
            assert_eq!(w.len(), n);
            assert!(
                w.iter()
                    .all(|v| (v.iter().sum::<f64>() - 1.0).abs() < 1e-12)
            );
            assert_eq!(simplex_points(m, p), Some(n));
        }
    }

    /// pymoo's order: lexicographic in the coordinates (written out for 3 objectives and 2
    /// partitions; one objective gives the single point 1).
    #[test]
    fn lexicographic_order() {
        let w = das_dennis(3, 2).unwrap();
        let expected = [
            [0, 0, 2],
            [0, 1, 1],
            [0, 2, 0],
            [1, 0, 1],
            [1, 1, 0],
            [2, 0, 0],
        ];
        let expected: Vec<Vec<f64>> = expected
            .iter()
            .map(|p| p.iter().map(|&c| f64::from(c) / 2.0).collect())
            .collect();
        assert_eq!(w, expected);
        assert_eq!(das_dennis(1, 5).unwrap(), vec![vec![1.0]]);
        let w = das_dennis(4, 7).unwrap();
        assert!(w.windows(2).all(|p| p[0] < p[1]), "sorted and distinct");
    }

    /// Counts that overflow memory or `usize` are refused before allocating.
    #[test]
    fn huge_counts_are_budget_errors() {
        for (m, p) in [(5, 1000), (100, 100), (1 << 20, 1), (3, usize::MAX)] {
            assert!(
                matches!(das_dennis(m, p), Err(MooError::Budget { .. })),
                "{m} objectives, {p} partitions"
            );
        }
    }
}
