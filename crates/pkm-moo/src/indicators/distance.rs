use super::{check_points, finite_result};
use crate::error::{MooError, Result};

fn mean_min<A: AsRef<[f64]>, B: AsRef<[f64]>>(
    from: &[A],
    to: &[B],
    what_from: &'static str,
    what_to: &'static str,
    dist: impl Fn(&[f64], &[f64]) -> f64,
) -> Result<f64> {
    if from.is_empty() {
        return Err(MooError::Empty { what: what_from });
    }
    if to.is_empty() {
        return Err(MooError::Empty { what: what_to });
    }
    let m = from[0].as_ref().len();
    check_points(what_from, from, m)?;
    check_points(what_to, to, m)?;
    let total: f64 = from
        .iter()
        .map(|a| {
            to.iter()
                .map(|b| dist(a.as_ref(), b.as_ref()))
                .fold(f64::INFINITY, f64::min)
        })
        .sum();
    finite_result("distance indicator", total / from.len() as f64)
}

fn euclid(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// `d+(z, a) = || max(a - z, 0) ||`: the part of `a`'s distance to `z` where `a` is worse.
fn plus(z: &[f64], a: &[f64]) -> f64 {
    a.iter()
        .zip(z)
        .map(|(x, y)| (x - y).max(0.0).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// Generational distance (Van Veldhuizen and Lamont 1998, with `p = 1` as pymoo): the mean
/// Euclidean distance from each point of `approx` to the nearest point of `reference`.
pub fn gd<A: AsRef<[f64]>, B: AsRef<[f64]>>(approx: &[A], reference: &[B]) -> Result<f64> {
    mean_min(
        approx,
        reference,
        "approximation set",
        "reference front",
        euclid,
    )
}

/// GD+ (Ishibuchi et al. 2015): as [`gd`] with the distance `d+`.
pub fn gd_plus<A: AsRef<[f64]>, B: AsRef<[f64]>>(approx: &[A], reference: &[B]) -> Result<f64> {
    mean_min(
        approx,
        reference,
        "approximation set",
        "reference front",
        |a, z| plus(z, a),
    )
}

/// Inverted generational distance (Coello and Reyes Sierra 2004): the mean distance from each
/// point of `reference` to the nearest point of `approx`.
pub fn igd<A: AsRef<[f64]>, B: AsRef<[f64]>>(approx: &[A], reference: &[B]) -> Result<f64> {
    mean_min(
        reference,
        approx,
        "reference front",
        "approximation set",
        euclid,
    )
}

/// IGD+ (Ishibuchi, Masuda, Tanigaki and Nojima, EMO 2015): as [`igd`] with
/// `d+(z, a) = sqrt(sum max(a_i - z_i, 0)^2)`, weakly Pareto compliant.
pub fn igd_plus<A: AsRef<[f64]>, B: AsRef<[f64]>>(approx: &[A], reference: &[B]) -> Result<f64> {
    mean_min(
        reference,
        approx,
        "reference front",
        "approximation set",
        plus,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed() {
        // Ishibuchi et al. (2015) style example: Z = {(0,1),(1,0)}, A = {(0.5,1)}
        let z = [[0.0, 1.0], [1.0, 0.0]];
        let a = [[0.5, 1.0]];
        assert!((igd(&a, &z).unwrap() - (0.5 + 1.25f64.sqrt()) / 2.0).abs() < 1e-15);
        assert!((igd_plus(&a, &z).unwrap() - (0.5 + 1.0) / 2.0).abs() < 1e-15);
        assert!((gd(&a, &z).unwrap() - 0.5).abs() < 1e-15);
        assert!((gd_plus(&a, &z).unwrap() - 0.5).abs() < 1e-15);
        assert!(igd::<[f64; 2], _>(&[], &z).is_err());
        assert!(igd(&[[f64::NAN, 0.0]], &z).is_err());
    }
}
