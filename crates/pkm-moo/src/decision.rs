//! Decision aids on a front: pseudo-weights, achievement scalarizing function (ASF),
//! compromise programming, knee point, and the Pearson correlation matrix of scatter-matrix
//! figures (thesis figures 2.11 and 4.22).

use crate::error::{MooError, Result};
use crate::indicators::check_points;

fn ideal_nadir<T: AsRef<[f64]>>(front: &[T]) -> Result<(Vec<f64>, Vec<f64>)> {
    let first = front.first().ok_or(MooError::Empty { what: "front" })?;
    let m = first.as_ref().len();
    check_points("front", front, m)?;
    let mut lo = vec![f64::INFINITY; m];
    let mut hi = vec![f64::NEG_INFINITY; m];
    for p in front {
        for (j, &v) in p.as_ref().iter().enumerate() {
            lo[j] = lo[j].min(v);
            hi[j] = hi[j].max(v);
        }
    }
    Ok((lo, hi))
}

/// Objectives scaled to `[0, 1]` by the front's ideal and nadir points (an objective with
/// zero range maps to 0).
fn normalized<T: AsRef<[f64]>>(front: &[T]) -> Result<Vec<Vec<f64>>> {
    let (lo, hi) = ideal_nadir(front)?;
    Ok(front
        .iter()
        .map(|p| {
            p.as_ref()
                .iter()
                .zip(lo.iter().zip(&hi))
                .map(|(v, (l, h))| if h > l { (v - l) / (h - l) } else { 0.0 })
                .collect()
        })
        .collect())
}

/// Checks weights: `m` finite values, each `> 0` (or `>= 0` with a positive sum if
/// `allow_zero`).
fn check_weights(weights: &[f64], m: usize, allow_zero: bool) -> Result<()> {
    if weights.len() != m {
        return Err(MooError::DimensionMismatch {
            what: "weights",
            expected: m,
            found: weights.len(),
        });
    }
    let ok = |w: f64| w.is_finite() && (w > 0.0 || (allow_zero && w == 0.0));
    if let Some(i) = weights.iter().position(|&w| !ok(w)) {
        return Err(MooError::InvalidParameter {
            name: "weight",
            value: weights[i],
            reason: "must be finite and > 0 (>= 0 for pseudo-weights)",
        });
    }
    let sum: f64 = weights.iter().sum();
    if sum <= 0.0 {
        return Err(MooError::InvalidParameter {
            name: "sum of weights",
            value: sum,
            reason: "must be > 0",
        });
    }
    Ok(())
}

/// Pseudo-weights (Deb, *Multi-Objective Optimization Using Evolutionary Algorithms*, 2001,
/// eq. 8.3): `w_i = ((f_i^max - f_i) / (f_i^max - f_i^min)) / sum_j (...)`, the relative
/// importance each point gives to each objective. A point that is worst in every objective
/// gets equal weights.
pub fn pseudo_weights<T: AsRef<[f64]>>(front: &[T]) -> Result<Vec<Vec<f64>>> {
    let n = normalized(front)?;
    Ok(n.into_iter()
        .map(|p| {
            let w: Vec<f64> = p.iter().map(|v| 1.0 - v).collect();
            let s: f64 = w.iter().sum();
            if s > 0.0 {
                w.iter().map(|v| v / s).collect()
            } else {
                vec![1.0 / w.len() as f64; w.len()]
            }
        })
        .collect())
}

/// Index of the point whose pseudo-weights are closest (Euclidean) to `weights`.
pub fn pseudo_weight_choice<T: AsRef<[f64]>>(front: &[T], weights: &[f64]) -> Result<usize> {
    let pw = pseudo_weights(front)?;
    check_weights(weights, pw[0].len(), true)?;
    let s: f64 = weights.iter().sum();
    Ok(argmin(pw.iter().map(|p| {
        p.iter()
            .zip(weights)
            .map(|(a, b)| (a - b / s).powi(2))
            .sum()
    })))
}

/// Index of the point minimizing the achievement scalarizing function
/// `max_i f'_i / w_i` (Wierzbicki 1980) of the normalized objectives `f'` (ideal 0, nadir 1).
pub fn asf_choice<T: AsRef<[f64]>>(front: &[T], weights: &[f64]) -> Result<usize> {
    let n = normalized(front)?;
    check_weights(weights, n[0].len(), false)?;
    Ok(argmin(n.iter().map(|p| {
        p.iter()
            .zip(weights)
            .map(|(v, w)| v / w)
            .fold(f64::NEG_INFINITY, f64::max)
    })))
}

/// Index of the compromise-programming solution (Zeleny 1973): the point minimizing the
/// weighted `L_p` distance `(sum_i (w_i f'_i)^p)^(1/p)` to the ideal point in normalized
/// objectives; `p >= 1` (`p = inf` is the weighted Chebyshev distance).
pub fn compromise_choice<T: AsRef<[f64]>>(front: &[T], weights: &[f64], p: f64) -> Result<usize> {
    if p.is_nan() || p < 1.0 {
        return Err(MooError::InvalidParameter {
            name: "p",
            value: p,
            reason: "must be >= 1",
        });
    }
    let n = normalized(front)?;
    check_weights(weights, n[0].len(), false)?;
    Ok(argmin(n.iter().map(|q| {
        if p.is_infinite() {
            q.iter()
                .zip(weights)
                .map(|(v, w)| v * w)
                .fold(0.0, f64::max)
        } else {
            q.iter()
                .zip(weights)
                .map(|(v, w)| (v * w).powf(p))
                .sum::<f64>()
                .powf(1.0 / p)
        }
    })))
}

/// Index of the knee point: in normalized objectives, the point farthest below the
/// hyperplane `sum f' = 1` through the extreme points of the front (the unit vectors), i.e.
/// the one minimizing `sum_i f'_i` (Das 1999; Branke, Deb, Dierolf and Osswald 2004).
pub fn knee_point<T: AsRef<[f64]>>(front: &[T]) -> Result<usize> {
    let n = normalized(front)?;
    Ok(argmin(n.iter().map(|p| p.iter().sum())))
}

fn argmin(values: impl Iterator<Item = f64>) -> usize {
    let mut best = (0, f64::INFINITY);
    for (i, v) in values.enumerate() {
        if v < best.1 {
            best = (i, v);
        }
    }
    best.0
}

/// Pearson correlation matrix of the columns of `rows` (samples in rows, e.g. objectives and
/// variables of a front); a constant column has correlation NaN-free 0 with the others and 1
/// with itself.
pub fn correlation_matrix<T: AsRef<[f64]>>(rows: &[T]) -> Result<Vec<Vec<f64>>> {
    let first = rows.first().ok_or(MooError::Empty { what: "samples" })?;
    let m = first.as_ref().len();
    check_points("samples", rows, m)?;
    let n = rows.len() as f64;
    let mean: Vec<f64> = (0..m)
        .map(|j| rows.iter().map(|r| r.as_ref()[j]).sum::<f64>() / n)
        .collect();
    let mut c = vec![vec![0.0; m]; m];
    for r in rows {
        let r = r.as_ref();
        for a in 0..m {
            for b in a..m {
                c[a][b] += (r[a] - mean[a]) * (r[b] - mean[b]);
            }
        }
    }
    let sd: Vec<f64> = (0..m).map(|j| c[j][j].sqrt()).collect();
    let mut out = vec![vec![0.0; m]; m];
    for a in 0..m {
        for b in a..m {
            let v = if a == b {
                1.0
            } else if sd[a] > 0.0 && sd[b] > 0.0 {
                (c[a][b] / (sd[a] * sd[b])).clamp(-1.0, 1.0)
            } else {
                0.0
            };
            out[a][b] = v;
            out[b][a] = v;
        }
    }
    // columns of values near f64::MAX overflow their variances
    if let Some((index, &value)) = out
        .iter()
        .flatten()
        .enumerate()
        .find(|(_, v)| !v.is_finite())
    {
        return Err(MooError::Overflow {
            what: "correlation matrix",
            index,
            value,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn choices_on_a_convex_front() {
        // f2 = (1 - sqrt(f1))^2 ... use ZDT1-like f2 = 1 - sqrt(f1) sampled
        let front: Vec<[f64; 2]> = (0..=100)
            .map(|i| f64::from(i) / 100.0)
            .map(|f1| [f1, 1.0 - f1.sqrt()])
            .collect();
        // knee: minimize f1 + 1 - sqrt(f1) -> f1 = 1/4
        assert_eq!(knee_point(&front).unwrap(), 25);
        // ASF with equal weights: f1 = 1 - sqrt(f1) -> f1 = ((sqrt(5) - 1) / 2)^2 = 0.381966
        assert_eq!(asf_choice(&front, &[1.0, 1.0]).unwrap(), 38);
        // Chebyshev compromise equals the ASF choice
        assert_eq!(
            compromise_choice(&front, &[1.0, 1.0], f64::INFINITY).unwrap(),
            38
        );
        // pseudo-weights of the extremes
        let pw = pseudo_weights(&front).unwrap();
        assert_eq!(pw[0], vec![1.0, 0.0]);
        assert_eq!(pw[100], vec![0.0, 1.0]);
        assert_eq!(pseudo_weight_choice(&front, &[1.0, 0.0]).unwrap(), 0);
        assert!(asf_choice(&front, &[1.0, 0.0]).is_err());
    }

    #[test]
    fn pearson_of_linear_columns() {
        let rows: Vec<[f64; 4]> = (0..10)
            .map(f64::from)
            .map(|t| [t, -2.0 * t + 1.0, 3.0, (t - 4.5).powi(2)])
            .collect();
        let c = correlation_matrix(&rows).unwrap();
        assert!((c[0][1] + 1.0).abs() < 1e-12);
        assert_eq!(c[0][2], 0.0);
        assert_eq!(c[2][2], 1.0);
        // a parabola symmetric about the mean is uncorrelated with t
        assert!(c[0][3].abs() < 1e-12);
    }
}
