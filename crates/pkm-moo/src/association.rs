//! Association of a normalized point with its closest reference line (NSGA-III, Deb and Jain
//! 2014, Algorithm 3; pymoo 0.6's `associate_to_niches`).

/// Directions per block of [`Directions::blocks`] (the dot products of a block stay in
/// registers while the coordinates are summed).
const BLOCK: usize = 8;

/// The reference directions laid out for [`Directions::closest`]: in blocks of [`BLOCK`]
/// directions, coordinate `j` of the block's directions side by side (so that the loops over
/// directions vectorize), each direction's squared norm and its reciprocal.
pub(crate) struct Directions {
    /// Blocks of `m` rows of `BLOCK` values: `blocks[(b * m + j) * BLOCK + k]` is coordinate
    /// `j` of direction `b * BLOCK + k` (0 past the last direction).
    blocks: Vec<f64>,
    /// `|w|^2` of each direction.
    norm2: Vec<f64>,
    /// `1 / |w|^2` (rounded) of each direction, for the screening only; 0 past the last
    /// direction, up to a whole block.
    inv_norm2: Vec<f64>,
    /// Whether the screening may be used: every `|w|^2` and its reciprocal are normal,
    /// finite numbers (a tiny direction whose squared norm underflows is never screened).
    screen: bool,
    /// Scratch: `p . w` of each direction for the point being associated (whole blocks).
    dot: Vec<f64>,
    /// Scratch: the largest `(p . w)^2 / |w|^2` (rounded) of each block for that point.
    block_max: Vec<f64>,
}

impl Directions {
    /// Lays out `ref_dirs` (`n` directions of one dimension `m`).
    pub(crate) fn new(ref_dirs: &[Vec<f64>]) -> Self {
        let (n, m) = (ref_dirs.len(), ref_dirs.first().map_or(0, Vec::len));
        let padded = n.div_ceil(BLOCK) * BLOCK;
        let mut blocks = vec![0.0; padded * m];
        for (w, dir) in ref_dirs.iter().enumerate() {
            let (b, k) = (w / BLOCK, w % BLOCK);
            for (j, &v) in dir.iter().enumerate() {
                blocks[(b * m + j) * BLOCK + k] = v;
            }
        }
        let norm2: Vec<f64> = ref_dirs
            .iter()
            .map(|w| w.iter().map(|x| x * x).sum())
            .collect();
        let mut inv_norm2: Vec<f64> = norm2.iter().map(|ww| 1.0 / ww).collect();
        let screen = norm2.iter().chain(&inv_norm2).all(|v| v.is_normal());
        inv_norm2.resize(padded, 0.0);
        Self {
            blocks,
            norm2,
            inv_norm2,
            screen,
            dot: vec![0.0; padded],
            block_max: vec![0.0; padded / BLOCK],
        }
    }

    /// The direction closest to `p` and the distance to it (the first one on ties of the
    /// distance): the perpendicular distance from `p` to the line along `w` is
    /// `d_w = |p - t w|` with `t = p . w / |w|^2`, each sum taken over the coordinates in
    /// their order (the values and ties of computing `d_w` for every direction).
    ///
    /// Only the directions that can be the closest are measured so: with `P_w = (p . w)^2 /
    /// |w|^2` (the squared length of the projection), `d_w^2 = |p|^2 - P_w` in exact
    /// arithmetic, so the closest direction has the largest `P_w`. The rounding errors of
    /// the computed `d_w^2` and `P_w` are each below `(2 sqrt(m) (m + 2) + 3 m + 7) eps
    /// |p|^2` (`eps = 2^-53`: `m + 2` roundings in each coordinate of `p - t w`, `m + 1` in
    /// each sum), and two directions whose computed roots tie differ by at most `4 eps d^2`;
    /// a direction whose computed `P_w` is more than `8 (m + 2)^2 eps |p|^2` below the
    /// largest one is therefore farther than the closest one, and is skipped. Non-finite
    /// values, or directions with a subnormal `|w|^2`, measure every direction.
    pub(crate) fn closest(&mut self, p: &[f64]) -> (usize, f64) {
        let m = p.len();
        let blocks = self.blocks.chunks_exact(m * BLOCK);
        let out = self.dot.chunks_exact_mut(BLOCK);
        let inv = self.inv_norm2.chunks_exact(BLOCK);
        for (((block, dot), inv), block_max) in blocks.zip(out).zip(inv).zip(&mut self.block_max) {
            let mut acc = [0.0; BLOCK];
            for (&pj, row) in p.iter().zip(block.chunks_exact(BLOCK)) {
                for (a, &w) in acc.iter_mut().zip(row) {
                    *a += pj * w;
                }
            }
            dot.copy_from_slice(&acc);
            let mut proj = [0.0; BLOCK];
            for ((s, &d), &inv) in proj.iter_mut().zip(&acc).zip(inv) {
                *s = d * d * inv;
            }
            *block_max = proj.into_iter().fold(f64::NEG_INFINITY, f64::max);
        }
        let largest = self
            .block_max
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let pp: f64 = p.iter().map(|x| x * x).sum();
        let mf = m as f64;
        let margin = 8.0 * (mf + 2.0) * (mf + 2.0) * f64::EPSILON / 2.0 * pp + f64::MIN_POSITIVE;
        let threshold = largest - margin;
        let screened = self.screen && pp.is_finite() && largest.is_finite();
        let n = self.norm2.len();
        let mut best = (0, f64::INFINITY);
        for (b, &block_max) in self.block_max.iter().enumerate() {
            // a block is skipped only if its largest projection is below the threshold
            // (the screening is off if a projection is not finite)
            if screened && block_max < threshold {
                continue;
            }
            for w in b * BLOCK..n.min((b + 1) * BLOCK) {
                let d = self.distance(p, w);
                if d < best.1 {
                    best = (w, d);
                }
            }
        }
        best
    }

    /// `|p - t w|` for direction `w`, with `t = (p . w) / |w|^2` from the scratch dot product.
    fn distance(&self, p: &[f64], w: usize) -> f64 {
        let m = p.len();
        let (b, k) = (w / BLOCK, w % BLOCK);
        let t = self.dot[w] / self.norm2[w];
        let rows = self.blocks[b * m * BLOCK..(b + 1) * m * BLOCK].chunks_exact(BLOCK);
        let mut d2 = 0.0;
        for (&pj, row) in p.iter().zip(rows) {
            let e = pj - t * row[k];
            d2 += e * e;
        }
        d2.sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// The association as computed before the screening: every direction measured.
    fn closest_by_all(dirs: &[Vec<f64>], p: &[f64]) -> (usize, f64) {
        let mut best = (0, f64::INFINITY);
        for (w, dir) in dirs.iter().enumerate() {
            let ww: f64 = dir.iter().map(|x| x * x).sum();
            let mut t = 0.0;
            for (a, b) in p.iter().zip(dir) {
                t += a * b;
            }
            t /= ww;
            let mut d2 = 0.0;
            for (a, b) in p.iter().zip(dir) {
                let e = a - t * b;
                d2 += e * e;
            }
            let d = f64::sqrt(d2);
            if d < best.1 {
                best = (w, d);
            }
        }
        best
    }

    fn same(a: (usize, f64), b: (usize, f64)) -> bool {
        a.0 == b.0 && a.1.to_bits() == b.1.to_bits()
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(
            std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(48)
        ))]
        #[test]
        fn screening_picks_what_measuring_all_picks(
            m in 2usize..9,
            partitions in 1usize..7,
            seed in 0u64..1000,
            scale_exp in -30i32..30,
        ) {
            // Das-Dennis directions (many exact ties for points on a direction or midway
            // between two), with copies and scaled copies of some (the same lines: equal
            // distances in exact arithmetic that rounding splits), and points drawn
            // continuously, on lattice points, or on or next to a direction
            let Ok(mut dirs) = crate::das_dennis(m, partitions.min(12 / m + 1)) else {
                return Ok(());
            };
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            for scale in [1.0, 3.0, 0.1, 7.0] {
                let w = dirs[rng.random_range(0..dirs.len())].clone();
                dirs.insert(rng.random_range(0..dirs.len()), w.iter().map(|v| v * scale).collect());
            }
            let mut lay = Directions::new(&dirs);
            let scale = 2f64.powi(scale_exp);
            for case in 0..200 {
                let p: Vec<f64> = match case % 3 {
                    0 => (0..m).map(|_| rng.random::<f64>() * scale).collect(),
                    1 => (0..m).map(|_| f64::from(rng.random_range(0..4u8)) * scale).collect(),
                    _ => {
                        let w = &dirs[rng.random_range(0..dirs.len())];
                        let jitter = if case % 2 == 0 { 0.0 } else { 1e-15 };
                        w.iter()
                            .map(|v| (v + jitter * rng.random::<f64>()) * scale * 3.0)
                            .collect()
                    }
                };
                let (got, want) = (lay.closest(&p), closest_by_all(&dirs, &p));
                proptest::prop_assert!(same(got, want), "{p:?}: {got:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn non_finite_and_tiny_inputs_fall_back_to_measuring_all() {
        let dirs = vec![vec![1e-200, 0.0], vec![0.0, 1.0], vec![1.0, 1.0]];
        let mut lay = Directions::new(&dirs);
        assert!(!lay.screen);
        for p in [[1.0, 0.0], [1e300, 1e300], [f64::NAN, 1.0], [0.0, 0.0]] {
            let (got, want) = (lay.closest(&p), closest_by_all(&dirs, &p));
            assert!(same(got, want), "{p:?}: {got:?} vs {want:?}");
        }
        let dirs = vec![vec![1.0, 0.0], vec![0.0, 1.0]];
        let mut lay = Directions::new(&dirs);
        for p in [
            [1e300, 1e300],
            [f64::INFINITY, 1.0],
            [f64::NAN, 1.0],
            [3.0, 3.0],
        ] {
            let (got, want) = (lay.closest(&p), closest_by_all(&dirs, &p));
            assert!(same(got, want), "{p:?}: {got:?} vs {want:?}");
        }
        // equidistant: the first direction wins
        assert_eq!(lay.closest(&[3.0, 3.0]).0, 0);
    }
}
