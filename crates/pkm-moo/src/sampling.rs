//! Initial populations: scrambled Sobol', Latin hypercube, uniform, or user supplied.

use rand::RngExt;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

use crate::error::{MooError, Result};
use crate::problem::Variable;
use crate::sobol::Sobol;

/// How the initial population is drawn. Points in the unit cube are mapped affinely to the
/// variable bounds; integer variables are rounded.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Sampling {
    /// Independent uniform points (pymoo's `FloatRandomSampling`, its default).
    Uniform,
    /// Latin hypercube: each variable's range cut into `n` strata, one point per stratum,
    /// uniformly placed inside it, strata paired by independent random permutations.
    LatinHypercube,
    /// Sobol' points with linear-matrix scrambling and digital shift, seeded from the run's
    /// RNG (the thesis' 30-design Sobol DOE of Tables 2.3 and 4.5); up to
    /// [`MAX_SOBOL_DIMENSION`](crate::sobol::MAX_SOBOL_DIMENSION) variables.
    Sobol,
    /// The given points first (a warm start, e.g. an earlier front), clamped into the bounds;
    /// if there are fewer than the population size the rest is drawn by scrambled Sobol',
    /// if more, the first ones are used.
    Given(Vec<Vec<f64>>),
}

impl Sampling {
    /// Draws `n` points for `vars`, using `rng` for every random choice.
    pub fn sample(
        &self,
        vars: &[Variable],
        n: usize,
        rng: &mut ChaCha8Rng,
    ) -> Result<Vec<Vec<f64>>> {
        let d = vars.len();
        let unit: Vec<Vec<f64>> = match self {
            Sampling::Uniform => (0..n)
                .map(|_| (0..d).map(|_| rng.random::<f64>()).collect())
                .collect(),
            Sampling::LatinHypercube => latin_hypercube(d, n, rng),
            Sampling::Sobol => Sobol::new(d, Some(rng.random()))?.points(n),
            Sampling::Given(points) => {
                let mut out = Vec::with_capacity(n);
                for (i, p) in points.iter().take(n).enumerate() {
                    if p.len() != d {
                        return Err(MooError::DimensionMismatch {
                            what: "given initial point",
                            expected: d,
                            found: p.len(),
                        });
                    }
                    if let Some(j) = p.iter().position(|v| !v.is_finite()) {
                        return Err(MooError::NonFinite {
                            what: "given initial points",
                            index: i * d + j,
                            value: p[j],
                        });
                    }
                    out.push(p.iter().zip(vars).map(|(&v, var)| var.repair(v)).collect());
                }
                if out.len() < n {
                    let rest = Sampling::Sobol.sample(vars, n - out.len(), rng)?;
                    out.extend(rest);
                }
                return Ok(out);
            }
        };
        Ok(unit.into_iter().map(|u| to_bounds(vars, &u)).collect())
    }
}

/// Maps a point of the unit cube to the variable bounds (rounding integer variables; the
/// integer range is widened by 1/2 on each side so that every integer is equally likely).
/// Real values are clamped too: `lower + u (upper - lower)` may round past `upper`, and the
/// operators rely on parents within the bounds.
pub fn to_bounds(vars: &[Variable], u: &[f64]) -> Vec<f64> {
    u.iter()
        .zip(vars)
        .map(|(&ui, v)| match v.kind {
            crate::problem::VariableKind::Real => v.repair(v.lower + ui * (v.upper - v.lower)),
            crate::problem::VariableKind::Integer => {
                v.repair(v.lower - 0.5 + ui * (v.upper - v.lower + 1.0))
            }
        })
        .collect()
}

/// `n` Latin-hypercube points in `[0, 1)^d`.
pub fn latin_hypercube(d: usize, n: usize, rng: &mut ChaCha8Rng) -> Vec<Vec<f64>> {
    let mut pts = vec![vec![0.0; d]; n];
    let mut perm: Vec<usize> = (0..n).collect();
    for j in 0..d {
        perm.shuffle(rng);
        for (p, &k) in pts.iter_mut().zip(&perm) {
            p[j] = (k as f64 + rng.random::<f64>()) / n as f64;
        }
    }
    pts
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn lhs_has_one_point_per_stratum_and_bounds_hold() {
        let vars = vec![
            Variable::real(-2.0, 3.0),
            Variable::integer(0, 2),
            Variable::real(1.0, 1.0),
        ];
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let u = latin_hypercube(3, 50, &mut rng);
        for j in 0..3 {
            let mut seen = [false; 50];
            for p in &u {
                seen[(p[j] * 50.0) as usize] = true;
            }
            assert!(seen.iter().all(|&s| s));
        }
        for s in [
            Sampling::Uniform,
            Sampling::LatinHypercube,
            Sampling::Sobol,
            Sampling::Given(vec![vec![9.0, 7.0, 0.0]]),
        ] {
            let pts = s.sample(&vars, 64, &mut rng).unwrap();
            assert_eq!(pts.len(), 64);
            for p in &pts {
                assert!((-2.0..=3.0).contains(&p[0]));
                assert!([0.0, 1.0, 2.0].contains(&p[1]));
                assert_eq!(p[2], 1.0);
            }
            let ones = pts.iter().filter(|p| p[1] == 1.0).count();
            assert!(
                ones > 10,
                "{s:?}: integer levels must be balanced, got {ones} of 64"
            );
        }
    }
}
