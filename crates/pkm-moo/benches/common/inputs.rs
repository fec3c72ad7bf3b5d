//! Seeded benchmark inputs shared by `benches/moo.rs` and `examples/timing.rs`.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// `n` points on the positive unit sphere in `m` dimensions (mutually non-dominated), seeded.
pub fn sphere_points(n: usize, m: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            // |N(0,1)| by Box-Muller, normalized
            let v: Vec<f64> = (0..m)
                .map(|_| {
                    let (u1, u2): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
                    ((-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()).abs()
                })
                .collect();
            let r = v.iter().map(|a| a * a).sum::<f64>().sqrt();
            v.iter().map(|a| a / r).collect()
        })
        .collect()
}

/// `n` uniform random points in the unit cube of dimension `m`, seeded by `m`.
pub fn uniform_points(n: usize, m: usize) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(m as u64);
    (0..n)
        .map(|_| (0..m).map(|_| rng.random::<f64>()).collect())
        .collect()
}
