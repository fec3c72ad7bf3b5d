use std::collections::BTreeMap;

use super::{check_points, finite_result};
use crate::error::{MooError, Result};

/// Exact hypervolume (Lebesgue measure) of the region dominated by `points` and bounded by
/// `reference` (minimization). Points that do not strictly dominate the reference point
/// contribute nothing; dominated and repeated points are allowed.
///
/// Algorithms, chosen by the dimension `d`:
/// * `d = 2`: sort and sum rectangles, `O(n log n)`;
/// * `d = 3`: the sweep of Beume, Fonseca, Lopez-Ibanez, Paquete and Vahrenhold (IEEE TEVC
///   13(5), 2009) over the third objective with a balanced tree (`BTreeMap`) holding the 2-D
///   staircase, `O(n log n)`;
/// * `d = 4`: a sweep over the fourth objective that adds each point's exclusive 3-D
///   contribution to the running 3-D volume (the idea of HV4D, Guerreiro, Fonseca and
///   Emmerich, CCCG 2012, and HV4D+, Guerreiro and Fonseca, IEEE TEVC 22(3), 2018). The
///   3-D set keeps only its mutually non-dominated points, in two vectors sorted by x and
///   by z; a contribution is the point's (x, y) box minus the staircase of the points below
///   it in z (built in one pass in x order, which also finds a dominated point), then a
///   sweep in z over the points above, stopped at the first one that covers the box, which
///   also counts the points to drop: one linear pass per point, `O(n^2)` comparisons in
///   all, plus a binary search and a move of the staircase's tail per swept point and a
///   move of each vector's tail per inserted point;
/// * `d >= 5`: WFG (While, Bradstreet and Barone, IEEE TEVC 16(1), 2012), each point's
///   exclusive contribution computed in one dimension less from its non-dominated limit
///   set, down to the 4-D routine.
///
/// # Example
/// ```
/// // two boxes of 2 x 1 and 1 x 2 overlapping in 1 x 1: 3
/// let hv = pkm_moo::hypervolume(&[[0.0, 1.0], [1.0, 0.0]], &[2.0, 2.0])?;
/// assert_eq!(hv, 3.0);
/// # Ok::<(), pkm_moo::MooError>(())
/// ```
pub fn hypervolume<T: AsRef<[f64]>>(points: &[T], reference: &[f64]) -> Result<f64> {
    let d = reference.len();
    if d == 0 {
        return Err(MooError::Empty {
            what: "reference point",
        });
    }
    check_points("reference point", &[reference], d)?;
    check_points("hypervolume points", points, d)?;
    let pts: Vec<&[f64]> = points
        .iter()
        .map(AsRef::as_ref)
        .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
        .collect();
    finite_result("hypervolume", hv(pts, reference))
}

fn hv(pts: Vec<&[f64]>, r: &[f64]) -> f64 {
    if pts.is_empty() {
        return 0.0;
    }
    match r.len() {
        1 => r[0] - pts.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min),
        2 => hv2(pts, r),
        3 => hv3(pts, r),
        4 => hv4(pts, r),
        _ => wfg(pts, r),
    }
}

/// WFG (While, Bradstreet and Barone, IEEE TEVC 16(1), 2012) for `d >= 5`: with the points
/// sorted by decreasing last objective, the part of the union that `p_k` dominates and no
/// later point does is a slab `[p_k,d, r_d]` over `p_k`'s exclusive (d-1)-D contribution
/// with respect to the later points, i.e. its box minus the hypervolume of the limit set
/// `{max(p_k, p_j) : j > k}` (reduced to its non-dominated points), computed recursively
/// (HV4 at `d - 1 = 4`).
fn wfg(mut pts: Vec<&[f64]>, r: &[f64]) -> f64 {
    let d = r.len();
    pts.sort_by(|a, b| b[d - 1].total_cmp(&a[d - 1]));
    let (rl, zr) = (&r[..d - 1], r[d - 1]);
    let mut vol = 0.0;
    let mut limit: Vec<f64> = Vec::with_capacity(pts.len() * (d - 1));
    for (k, p) in pts.iter().enumerate() {
        let p = &p[..d - 1];
        let boxed: f64 = p.iter().zip(rl).map(|(a, b)| b - a).product();
        limit.clear();
        for q in &pts[k + 1..] {
            limit.extend(p.iter().zip(*q).map(|(a, b)| a.max(*b)));
        }
        let rows: Vec<&[f64]> = limit.chunks_exact(d - 1).collect();
        let kept: Vec<&[f64]> = crate::sorting::non_dominated(&rows)
            .into_iter()
            .map(|i| rows[i])
            .collect();
        vol += (zr - pts[k][d - 1]) * (boxed - hv(kept, rl));
    }
    vol
}

fn hv2(pts: Vec<&[f64]>, r: &[f64]) -> f64 {
    // the points in lexicographic order, as sortable keys (equal keys are equal points)
    let mut keys: Vec<u128> = pts.iter().map(|p| pair_key(p[0], p[1])).collect();
    keys.sort_unstable();
    let mut y = r[1];
    let mut area = 0.0;
    for k in keys {
        let (px, py) = (from_total_key((k >> 64) as u64), from_total_key(k as u64));
        if py < y {
            area += (r[0] - px) * (y - py);
            y = py;
        }
    }
    area
}

use crate::sorting::{from_total_key, ordered_key as key, pair_key};

/// A 2-D staircase of mutually non-dominated points (x ascending, y descending) with the
/// area it dominates inside the box `[.., rx] x [.., ry]`.
trait Staircase {
    /// Point with the largest x <= `x`.
    fn pred(&self, x: f64) -> Option<(f64, f64)>;
    /// Point with the smallest x >= `x`.
    fn succ(&self, x: f64) -> Option<(f64, f64)>;
    fn remove(&mut self, x: f64);
    fn put(&mut self, x: f64, y: f64);

    /// Inserts `(px, py)` unless it is weakly dominated; returns the area added.
    fn insert(&mut self, px: f64, py: f64, rx: f64, ry: f64) -> f64 {
        let pred = self.pred(px);
        if pred.is_some_and(|(_, qy)| qy <= py) {
            return 0.0;
        }
        let (mut cx, mut ch) = (px, pred.map_or(ry, |(_, qy)| qy));
        let mut added = 0.0;
        loop {
            match self.succ(cx) {
                Some((sx, sy)) if sy >= py => {
                    added += (sx - cx) * (ch - py);
                    self.remove(sx);
                    cx = sx;
                    ch = sy;
                }
                Some((sx, _)) => {
                    added += (sx - cx) * (ch - py);
                    break;
                }
                None => {
                    added += (rx - cx) * (ch - py);
                    break;
                }
            }
        }
        self.put(px, py);
        added
    }
}

/// Tree staircase for the 3-D sweep.
#[derive(Default)]
struct TreeStairs(BTreeMap<u64, (f64, f64)>);

impl Staircase for TreeStairs {
    fn pred(&self, x: f64) -> Option<(f64, f64)> {
        self.0.range(..=key(x)).next_back().map(|(_, &v)| v)
    }
    fn succ(&self, x: f64) -> Option<(f64, f64)> {
        self.0.range(key(x)..).next().map(|(_, &v)| v)
    }
    fn remove(&mut self, x: f64) {
        self.0.remove(&key(x));
    }
    fn put(&mut self, x: f64, y: f64) {
        self.0.insert(key(x), (x, y));
    }
}

/// Vector staircase (x ascending) for the short-lived clipped staircases of the 4-D sweep.
#[derive(Default)]
struct VecStairs(Vec<(f64, f64)>);

impl VecStairs {
    /// [`Staircase::insert`] with one binary search and at most one move of the tail.
    fn insert(&mut self, px: f64, py: f64, rx: f64, ry: f64) -> f64 {
        let v = &mut self.0;
        let i = v.partition_point(|&(a, _)| a < px);
        let pred = match v.get(i) {
            Some(&q) if q.0 == px => Some(q),
            _ => i.checked_sub(1).map(|k| v[k]),
        };
        if pred.is_some_and(|(_, qy)| qy <= py) {
            return 0.0;
        }
        let (mut cx, mut ch) = (px, pred.map_or(ry, |(_, qy)| qy));
        let mut j = i;
        let mut added = 0.0;
        while let Some(&(sx, sy)) = v.get(j).filter(|q| q.1 >= py) {
            added += (sx - cx) * (ch - py);
            (cx, ch) = (sx, sy);
            j += 1;
        }
        added += (v.get(j).map_or(rx, |q| q.0) - cx) * (ch - py);
        if j == i {
            v.insert(i, (px, py));
        } else {
            v[i] = (px, py);
            v.drain(i + 1..j);
        }
        added
    }
}

fn hv3(mut pts: Vec<&[f64]>, r: &[f64]) -> f64 {
    pts.sort_by(|a, b| a[2].total_cmp(&b[2]));
    let mut stairs = TreeStairs::default();
    let (mut area, mut vol) = (0.0, 0.0);
    for i in 0..pts.len() {
        area += stairs.insert(pts[i][0], pts[i][1], r[0], r[1]);
        let next = if i + 1 < pts.len() {
            pts[i + 1][2]
        } else {
            r[2]
        };
        vol += area * (next - pts[i][2]);
    }
    vol
}

/// Exclusive 3-D contribution of `p` to the points `s`, mutually non-dominated (no point
/// weakly dominates another) and given sorted by increasing z (`by_z`) and by increasing x
/// (`by_x`): `None` if a point of `s` weakly dominates `p` (the contribution is then 0).
///
/// The points below `p` in z are clipped to `p`'s (x, y) box and reduced to their staircase
/// in one pass in x order, stopped once the staircase reaches `p`'s y; the points above are
/// then swept in z, each inserted into the staircase, until one of them covers `p`'s box
/// (its x and y are at most `p`'s) or the reference is reached. A point `q` that `p`
/// dominates and that lies above `p` is met before the covering point `c`: were it after it,
/// `c` would weakly dominate `q`. So the sweep, and the points level with `p` in z, count all
/// of them (were `s` not mutually non-dominated, the count could only be short, which would
/// leave redundant points in the set but not change any volume).
fn contribution3(
    p: &[f64],
    by_z: &[[f64; 3]],
    by_x: &[[f64; 3]],
    r: &[f64],
    stairs: &mut VecStairs,
) -> Option<Contribution> {
    let st = &mut stairs.0;
    st.clear();
    // the lowest y among the points below p with x <= p's x: p is dominated if this y is
    // at most p's, else it is also the lowest clipped y (the inputs are finite: plain
    // comparisons, without branches, as their outcomes are unpredictable)
    let rest = by_x.partition_point(|q| q[0] <= p[0]);
    let low = |y: f64, q: &[f64; 3]| if (q[2] <= p[2]) & (q[1] < y) { q[1] } else { y };
    // four independent minima, so that consecutive points do not wait on each other
    let mut lanes = [r[1]; 4];
    let chunks = by_x[..rest].chunks_exact(4);
    let tail = chunks.remainder();
    for c in chunks {
        for (y, q) in lanes.iter_mut().zip(c) {
            *y = low(*y, q);
        }
    }
    let y = lanes[0].min(lanes[1]).min(lanes[2].min(lanes[3]));
    let mut y = tail.iter().fold(y, low);
    if y <= p[1] {
        return None;
    }
    if y < r[1] {
        st.push((p[0], y));
    }
    for q in &by_x[rest..] {
        if y == p[1] {
            break;
        }
        if (q[2] <= p[2]) & (q[1] < y) {
            y = if q[1] > p[1] { q[1] } else { p[1] };
            match st.last_mut() {
                Some(last) if last.0 == q[0] => last.1 = y,
                _ => st.push((q[0], y)),
            }
        }
    }
    let covered: f64 = st
        .iter()
        .enumerate()
        .map(|(k, &(x, y))| (st.get(k + 1).map_or(r[0], |n| n.0) - x) * (r[1] - y))
        .sum();
    let mut free = (r[0] - p[0]) * (r[1] - p[1]) - covered;
    let above = by_z.partition_point(|q| q[2] <= p[2]);
    let in_box = |q: &&[f64; 3]| q[0] >= p[0] && q[1] >= p[1];
    let mut dominated = by_z[..above]
        .iter()
        .rev()
        .take_while(|q| q[2] == p[2])
        .filter(in_box)
        .count();
    let found = |volume, dominated| Contribution {
        volume,
        dominated,
        at_x: rest,
        at_z: above,
    };
    let (mut z, mut c) = (p[2], 0.0);
    for q in &by_z[above..] {
        c += free * (q[2] - z);
        dominated += usize::from(in_box(&q));
        if q[0] <= p[0] && q[1] <= p[1] {
            return Some(found(c, dominated));
        }
        z = q[2];
        free -= stairs.insert(q[0].max(p[0]), q[1].max(p[1]), r[0], r[1]);
    }
    Some(found(c + free * (r[2] - z), dominated))
}

/// What [`contribution3`] finds for a point that no point of the 3-D set dominates.
struct Contribution {
    /// Exclusive 3-D contribution, units of the objectives cubed.
    volume: f64,
    /// Number of points of the set that the point weakly dominates.
    dominated: usize,
    /// Index after the points with x at most the point's in the list sorted by x.
    at_x: usize,
    /// Index after the points with z at most the point's in the list sorted by z.
    at_z: usize,
}

/// Removes from `list` (sorted by coordinate `k`) the `dominated` points that `p` weakly
/// dominates and inserts `p` after its equals in coordinate `k`, at index `at` if nothing
/// is removed. Only points with `q[k] >= p[k]` can be dominated, so the scan starts there
/// and stops at the last of them.
fn replace_dominated(list: &mut Vec<[f64; 3]>, p: [f64; 3], k: usize, dominated: usize, at: usize) {
    if dominated > 0 {
        let len = list.len();
        let mut kept = list.partition_point(|q| q[k] < p[k]);
        let mut read = kept;
        let mut gone = 0;
        while gone < dominated && read < len {
            let q = list[read];
            if p[0] <= q[0] && p[1] <= q[1] && p[2] <= q[2] {
                gone += 1;
            } else {
                list[kept] = q;
                kept += 1;
            }
            read += 1;
        }
        list.copy_within(read.., kept);
        list.truncate(len - gone);
    }
    let at = if dominated > 0 {
        list.partition_point(|q| q[k] <= p[k])
    } else {
        at
    };
    list.insert(at, p);
}

fn hv4(mut pts: Vec<&[f64]>, r: &[f64]) -> f64 {
    pts.sort_by(|a, b| a[3].total_cmp(&b[3]));
    let mut by_z: Vec<[f64; 3]> = Vec::with_capacity(pts.len());
    let mut by_x: Vec<[f64; 3]> = Vec::with_capacity(pts.len());
    let mut stairs = VecStairs::default();
    let (mut v3, mut vol) = (0.0, 0.0);
    for i in 0..pts.len() {
        let p = pts[i];
        // a point weakly dominated in (x, y, z) adds nothing now or later, and the 3-D union
        // is unchanged by dropping the points that p weakly dominates
        if let Some(c) = contribution3(p, &by_z, &by_x, r, &mut stairs) {
            v3 += c.volume;
            let p3 = [p[0], p[1], p[2]];
            replace_dominated(&mut by_z, p3, 2, c.dominated, c.at_z);
            replace_dominated(&mut by_x, p3, 0, c.dominated, c.at_x);
        }
        let next = if i + 1 < pts.len() {
            pts[i + 1][3]
        } else {
            r[3]
        };
        vol += v3 * (next - p[3]);
    }
    vol
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// Inclusion-exclusion over all subsets: the slow, obviously correct second method.
    fn inclusion_exclusion(pts: &[Vec<f64>], r: &[f64]) -> f64 {
        let n = pts.len();
        let mut total = 0.0;
        for mask in 1u32..(1 << n) {
            let mut corner = vec![f64::NEG_INFINITY; r.len()];
            for (i, p) in pts.iter().enumerate() {
                if mask >> i & 1 == 1 {
                    for j in 0..r.len() {
                        corner[j] = corner[j].max(p[j]);
                    }
                }
            }
            let vol: f64 = corner
                .iter()
                .zip(r)
                .map(|(c, r)| (r - c).max(0.0))
                .product();
            total += if mask.count_ones() % 2 == 1 {
                vol
            } else {
                -vol
            };
        }
        total
    }

    #[test]
    fn hand_computed_cases() {
        let r3 = [1.0, 1.0, 1.0];
        // one point at the origin: the unit cube
        assert_eq!(hypervolume(&[[0.0, 0.0, 0.0]], &r3).unwrap(), 1.0);
        // three unit-axis half boxes: 3 * 0.5 - 3 * 0.25 + 0.125
        let three = [[0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 0.5]];
        assert!((hypervolume(&three, &r3).unwrap() - 0.875).abs() < 1e-15);
        // a point outside the reference box, a duplicate, a dominated point
        let messy = [
            [0.5, 0.5, 0.5],
            [0.5, 0.5, 0.5],
            [0.7, 0.6, 0.9],
            [2.0, 0.0, 0.0],
        ];
        assert!((hypervolume(&messy, &r3).unwrap() - 0.125).abs() < 1e-15);
        // 4-D and 5-D: the same construction along the axes
        let four: Vec<Vec<f64>> = (0..4)
            .map(|i| (0..4).map(|j| if i == j { 0.5 } else { 0.0 }).collect())
            .collect();
        // 1 - P(all coordinates in upper half at least ... ): inclusion-exclusion by hand
        // sum_k (-1)^(k+1) C(4,k) 0.5^k = 1 - 0.5^4 = 0.9375
        assert!((hypervolume(&four, &[1.0; 4]).unwrap() - 0.9375).abs() < 1e-15);
        let five: Vec<Vec<f64>> = (0..5)
            .map(|i| (0..5).map(|j| if i == j { 0.5 } else { 0.0 }).collect())
            .collect();
        assert!((hypervolume(&five, &[1.0; 5]).unwrap() - (1.0 - 0.5f64.powi(5))).abs() < 1e-15);
        assert_eq!(hypervolume::<[f64; 2]>(&[], &[1.0, 1.0]).unwrap(), 0.0);
        assert!(hypervolume(&[[0.0, f64::NAN]], &[1.0, 1.0]).is_err());
        assert!(hypervolume(&[[0.0, 0.0, 0.0]], &[1.0, 1.0]).is_err());
    }

    /// Hypervolume by slicing objectives (While, Hingston, Barone and Huband 2006) down to a
    /// 1-D segment: a second, slow method for sets too large for inclusion-exclusion.
    fn slicing(pts: &[Vec<f64>], r: &[f64]) -> f64 {
        let d = r.len();
        let mut live: Vec<&Vec<f64>> = pts
            .iter()
            .filter(|p| p.iter().zip(r).all(|(a, b)| a < b))
            .collect();
        if live.is_empty() {
            return 0.0;
        }
        if d == 1 {
            return r[0] - live.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
        }
        live.sort_by(|a, b| a[d - 1].total_cmp(&b[d - 1]));
        let mut vol = 0.0;
        for i in 0..live.len() {
            let top = live.get(i + 1).map_or(r[d - 1], |q| q[d - 1]);
            let slice: Vec<Vec<f64>> = live[..=i].iter().map(|p| p[..d - 1].to_vec()).collect();
            vol += slicing(&slice, &r[..d - 1]) * (top - live[i][d - 1]);
        }
        vol
    }

    /// Random points in the unit cube: continuous, or on a coarse grid (ties, duplicates),
    /// or on the unit sphere (mutually non-dominated).
    fn random_set(
        rng: &mut rand_chacha::ChaCha8Rng,
        n: usize,
        d: usize,
        kind: usize,
    ) -> Vec<Vec<f64>> {
        (0..n)
            .map(|_| {
                let p: Vec<f64> = (0..d)
                    .map(|_| match kind {
                        0 => f64::from(rng.random_range(0..4u8)) / 4.0,
                        _ => rng.random::<f64>(),
                    })
                    .collect();
                if kind == 2 {
                    let norm = p.iter().map(|a| a * a).sum::<f64>().sqrt().max(1e-300);
                    p.iter().map(|a| a / norm).collect()
                } else {
                    p
                }
            })
            .collect()
    }

    #[test]
    fn equals_slicing_on_larger_sets() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
        for (d, n) in [(3, 150), (4, 70), (5, 24), (6, 12)] {
            for kind in 0..3 {
                let pts = random_set(&mut rng, n, d, kind);
                let r = vec![1.1; d];
                let slow = slicing(&pts, &r);
                let fast = hypervolume(&pts, &r).unwrap();
                assert!(
                    (slow - fast).abs() <= 1e-12 * slow.max(1.0),
                    "d = {d}, n = {n}, kind {kind}: {slow} vs {fast}"
                );
            }
        }
    }

    #[test]
    fn equals_inclusion_exclusion_on_random_sets() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for d in 2..=6 {
            for trial in 0..60 {
                let n = 1 + trial % 12;
                // a mix of continuous and coarse (tied) coordinates
                let pts: Vec<Vec<f64>> = (0..n)
                    .map(|_| {
                        (0..d)
                            .map(|_| {
                                if trial % 3 == 0 {
                                    f64::from(rng.random_range(0..4u8)) / 4.0
                                } else {
                                    rng.random::<f64>()
                                }
                            })
                            .collect()
                    })
                    .collect();
                let r = vec![1.0; d];
                let exact = inclusion_exclusion(&pts, &r);
                let fast = hypervolume(&pts, &r).unwrap();
                assert!(
                    (exact - fast).abs() <= 1e-12,
                    "d = {d}, n = {n}: {exact} vs {fast}"
                );
            }
        }
    }

    #[test]
    fn contribution3_counts_the_points_it_dominates() {
        // a: level with p in z and dominated by it; b: above and dominated; c: not dominated
        let (a, b, c) = ([0.5, 0.6, 0.5], [0.6, 0.5, 0.8], [0.1, 0.9, 0.9]);
        let (by_z, by_x) = (vec![a, b, c], vec![c, a, b]);
        let (p, r) = ([0.4, 0.4, 0.5], [1.0; 3]);
        let mut stairs = VecStairs::default();
        let found = contribution3(&p, &by_z, &by_x, &r, &mut stairs).unwrap();
        assert_eq!(found.dominated, 2);
        assert_eq!((found.at_x, found.at_z), (1, 1));
        // the exclusive contribution by the 3-D sweep: hv(set + p) - hv(set)
        let with = hypervolume(&[a, b, c, p], &r).unwrap();
        let without = hypervolume(&[a, b, c], &r).unwrap();
        assert!((found.volume - (with - without)).abs() < 1e-15);
        // a point that a dominates contributes nothing and is reported as dominated
        let q = [0.7, 0.7, 0.9];
        assert!(contribution3(&q, &by_z, &by_x, &r, &mut stairs).is_none());
    }
}
