//! Pareto dominance, fast non-dominated sorting and crowding distance.

use std::cmp::Ordering;
use std::collections::BTreeMap;

/// Order-preserving map of a non-NaN `f64` to `u64` (for ordered maps keyed by floats;
/// `-0.0` and `0.0` share a key).
pub(crate) fn ordered_key(x: f64) -> u64 {
    total_key(x + 0.0)
}

/// Map of an `f64` to `u64` that orders as [`f64::total_cmp`] (`-0.0` before `0.0`, NaNs at
/// the ends): sorting `(total_key(v), i)` pairs without stability equals a stable sort of the
/// indices `i` by `v`, and is faster.
#[inline]
pub(crate) fn total_key(x: f64) -> u64 {
    let b = x.to_bits();
    if b >> 63 == 1 { !b } else { b | (1 << 63) }
}

/// The inverse of [`total_key`].
#[inline]
pub(crate) fn from_total_key(k: u64) -> f64 {
    f64::from_bits(if k >> 63 == 1 { k & !(1 << 63) } else { !k })
}

/// [`total_key`]s of `(a, b)` in one `u128` that orders the pairs lexicographically.
#[inline]
pub(crate) fn pair_key(a: f64, b: f64) -> u128 {
    (u128::from(total_key(a)) << 64) | u128::from(total_key(b))
}

/// `true` if `a` Pareto-dominates `b` (minimization): `a_i <= b_i` for all `i` and
/// `a_j < b_j` for some `j`.
#[inline]
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut strictly = false;
    for (x, y) in a.iter().zip(b) {
        if x > y {
            return false;
        }
        strictly |= x < y;
    }
    strictly
}

/// Lexicographic order with `-0.0` and `0.0` equal (as `<=` takes them in [`dominates`]).
fn lexicographic(a: &[f64], b: &[f64]) -> Ordering {
    for (x, y) in a.iter().zip(b) {
        match ordered_key(*x).cmp(&ordered_key(*y)) {
            Ordering::Equal => {}
            o => return o,
        }
    }
    Ordering::Equal
}

/// Sorts `points` into non-dominated fronts: `fronts[0]` holds the indices of the points no
/// other point dominates, `fronts[1]` those dominated only by points of `fronts[0]`, etc.
///
/// Efficient non-dominated sort with binary search over fronts (ENS-BS, Zhang, Tian, Cheng
/// and Jin, IEEE TEVC 19(2), 2015): points are visited in lexicographic order, so a point
/// can only be dominated by points already placed, and the front of each point is found by
/// a binary search (a point dominated by a member of front `k` is dominated by a member of
/// every front before `k`). Worst case `O(M N^2)`, typically `O(M N log N)`-like; equal
/// points share a front. With two objectives only the last member of a front can dominate a
/// later point (members have increasing `f1` and decreasing `f2`), so the sort is
/// `O(N log N)`; with three, each front keeps the 2-D staircase of its members' `(f2, f3)`
/// in a balanced tree and a dominance query is one predecessor search, `O(N log^2 N)`; with
/// four to eight, each front keeps a bucket k-d tree of its members' objectives `2..=M` with
/// subtree minima (after ENS-NDT, Gustavsson and Syberfeldt 2018), so that a query visits
/// only the subtrees that can hold a dominating point; more objectives scan the fronts.
/// All points must have the same number of objectives; values must not be NaN (infinities
/// are fine).
pub fn non_dominated_sort<T: AsRef<[f64]>>(points: &[T]) -> Vec<Vec<usize>> {
    let order = lexicographic_order(points);
    let pts = |p: usize| points[p].as_ref();
    match points.first().map(|p| p.as_ref().len()) {
        Some(2) => ens_bs(&order, Tails(Vec::new()), |p| {
            let p = pts(p);
            [p[0], p[1]]
        }),
        Some(3) => ens_bs(&order, Stairs3(Vec::new()), |p| {
            let p = pts(p);
            [p[0], p[1], p[2]]
        }),
        Some(4) => ens_bs(&order, DomTrees::<4>::default(), |p| array(pts(p))),
        Some(5) => ens_bs(&order, DomTrees::<5>::default(), |p| array(pts(p))),
        Some(6) => ens_bs(&order, DomTrees::<6>::default(), |p| array(pts(p))),
        Some(7) => ens_bs(&order, DomTrees::<7>::default(), |p| array(pts(p))),
        Some(8) => ens_bs(&order, DomTrees::<8>::default(), |p| array(pts(p))),
        _ => ens_bs(&order, Scan(Vec::new()), pts),
    }
}

/// The first `M` values of `p` (zeros past its end).
fn array<const M: usize>(p: &[f64]) -> [f64; M] {
    let mut a = [0.0; M];
    for (a, &v) in a.iter_mut().zip(p) {
        *a = v;
    }
    a
}

/// Indices of `points` in lexicographic order ([`f64::total_cmp`] in each objective, with
/// `-0.0` taken as `0.0`, so that a point comes after every point that dominates it), equal
/// points in index order: a sort on the first two objectives (keys and indices), then, with
/// more objectives, a stable lexicographic sort of each run of ties.
fn lexicographic_order<T: AsRef<[f64]>>(points: &[T]) -> Vec<usize> {
    let value = |i: usize, j: usize| points[i].as_ref().get(j).copied().unwrap_or(0.0) + 0.0;
    let mut keyed: Vec<(u128, usize)> = (0..points.len())
        .map(|i| (pair_key(value(i, 0), value(i, 1)), i))
        .collect();
    keyed.sort_unstable();
    let mut order: Vec<usize> = keyed.iter().map(|&(_, i)| i).collect();
    let more = points.first().is_some_and(|p| p.as_ref().len() > 2);
    let mut start = 0;
    while more && start < order.len() {
        let k = keyed[start].0;
        let end = start + keyed[start..].partition_point(|&(j, _)| j == k);
        if end - start > 1 {
            order[start..end]
                .sort_by(|&a, &b| lexicographic(points[a].as_ref(), points[b].as_ref()));
        }
        start = end;
    }
    order
}

/// Per-front data answering "does a member of front `k` dominate `p`" for points that come
/// in lexicographic order (every member precedes `p`, so has `f1 <= p1`).
trait Fronts<P> {
    /// `true` if a member of front `k` dominates `p`.
    fn dominated(&self, k: usize, p: &P) -> bool;
    /// Adds `p` to front `k` (`k` is at most the number of fronts so far).
    fn add(&mut self, k: usize, p: P);
}

/// ENS-BS (Zhang, Tian, Cheng and Jin, IEEE TEVC 19(2), 2015): visits the points in
/// lexicographic `order` and puts each in the first front none of whose members dominates
/// it, found by binary search (the predicate "front `k` dominates `p`" is monotone in `k`).
fn ens_bs<P, F: Fronts<P>>(
    order: &[usize],
    mut fronts: F,
    get: impl Fn(usize) -> P,
) -> Vec<Vec<usize>> {
    let mut out: Vec<Vec<usize>> = Vec::new();
    for &i in order {
        let p = get(i);
        let (mut lo, mut hi) = (0, out.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            if fronts.dominated(mid, &p) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        if lo == out.len() {
            out.push(Vec::new());
        }
        out[lo].push(i);
        fronts.add(lo, p);
    }
    out
}

/// Two objectives: a front's members have increasing `f1` and decreasing `f2`, so only the
/// last one can dominate a later point; this keeps the last member of each front.
struct Tails(Vec<[f64; 2]>);

impl Fronts<[f64; 2]> for Tails {
    fn dominated(&self, k: usize, p: &[f64; 2]) -> bool {
        dominates(&self.0[k], p)
    }
    fn add(&mut self, k: usize, p: [f64; 2]) {
        match self.0.get_mut(k) {
            Some(t) => *t = p,
            None => self.0.push(p),
        }
    }
}

/// Three objectives: the `(f2, f3)` staircase of each front in a balanced tree keyed by
/// `f2`. The member with the largest `f2 <= p2` has the smallest `f3` among those, so it
/// dominates `p` if any member does (an exact duplicate of `p` in the staircase implies that
/// no member dominates `p`).
struct Stairs3(Vec<BTreeMap<u64, [f64; 3]>>);

impl Fronts<[f64; 3]> for Stairs3 {
    fn dominated(&self, k: usize, p: &[f64; 3]) -> bool {
        self.0[k]
            .range(..=ordered_key(p[1]))
            .next_back()
            .is_some_and(|(_, q)| dominates(q, p))
    }
    fn add(&mut self, k: usize, p: [f64; 3]) {
        if k == self.0.len() {
            self.0.push(BTreeMap::new());
        }
        let s = &mut self.0[k];
        let k2 = ordered_key(p[1]);
        if s.range(..=k2)
            .next_back()
            .is_some_and(|(_, q)| q[2] <= p[2])
        {
            return;
        }
        while let Some((&key, q)) = s.range(k2..).next() {
            if q[2] >= p[2] {
                s.remove(&key);
            } else {
                break;
            }
        }
        s.insert(k2, p);
    }
}

/// Any number of objectives: a scan of the front's members, latest first.
struct Scan<'a>(Vec<Vec<&'a [f64]>>);

impl<'a> Fronts<&'a [f64]> for Scan<'a> {
    fn dominated(&self, k: usize, p: &&'a [f64]) -> bool {
        self.0[k].iter().rev().any(|q| dominates(q, p))
    }
    fn add(&mut self, k: usize, p: &'a [f64]) {
        if k == self.0.len() {
            self.0.push(Vec::new());
        }
        self.0[k].push(p);
    }
}

/// Leaf capacity of the dominance trees of [`DomTrees`].
const BUCKET: usize = 16;

/// A node of a [`DomTrees`] arena.
enum Node<const M: usize> {
    /// Points; `cap` is the size at which a split is next tried (it doubles when all the
    /// points are equal in every objective).
    Leaf { pts: Vec<[f64; M]>, cap: usize },
    /// An inner node.
    Split(Cut),
}

/// The split of an inner node: points with objective `dim` below `value` go `left`, the
/// others `right` (node indices).
struct Cut {
    dim: usize,
    value: f64,
    left: usize,
    right: usize,
}

/// Bucket k-d trees over the objectives `2..=M` (one tree per front, in one arena), each
/// node with the component-wise minimum of its points, answering "does a member dominate
/// `p`" by visiting only subtrees whose minimum is `<= p` (the idea of ENS-NDT, Gustavsson
/// and Syberfeldt, IEEE TEVC 22(2), 2018, with a plain k-d tree instead of their NDTree).
/// Objective 1 is not split on: members precede `p` in lexicographic order.
struct DomTrees<const M: usize> {
    nodes: Vec<Node<M>>,
    /// Component-wise minimum of each node's points (objective 1 unused).
    mins: Vec<[f64; M]>,
    /// Root node of each front.
    roots: Vec<usize>,
}

impl<const M: usize> Default for DomTrees<M> {
    fn default() -> Self {
        Self {
            nodes: Vec::new(),
            mins: Vec::new(),
            roots: Vec::new(),
        }
    }
}

/// `a <= b` in objectives `2..=M`.
#[inline]
fn weakly_below<const M: usize>(a: &[f64; M], b: &[f64; M]) -> bool {
    // without early exit: the comparisons are unpredictable, a branch per objective costs
    // more than the comparisons
    a[1..]
        .iter()
        .zip(&b[1..])
        .fold(true, |all, (x, y)| all & (x <= y))
}

impl<const M: usize> DomTrees<M> {
    fn leaf(&mut self, pts: Vec<[f64; M]>) -> usize {
        let mut min = [f64::INFINITY; M];
        for q in &pts {
            for (m, &v) in min.iter_mut().zip(q) {
                *m = m.min(v);
            }
        }
        self.mins.push(min);
        self.nodes.push(Node::Leaf { pts, cap: BUCKET });
        self.nodes.len() - 1
    }

    /// Splits leaf `at` at the median of the first objective (from `depth` on, cyclically
    /// over `2..=M`) in which its points differ; doubles its capacity if they differ in none.
    fn split(&mut self, at: usize, depth: usize) {
        let Node::Leaf { pts, cap } = &mut self.nodes[at] else {
            return;
        };
        let pts = std::mem::take(pts);
        let cap = *cap;
        for t in 0..M - 1 {
            let dim = 1 + (depth + t) % (M - 1);
            let mut vals: Vec<f64> = pts.iter().map(|q| q[dim]).collect();
            vals.sort_by(f64::total_cmp);
            let value = vals[vals.len() / 2];
            if value > vals[0] {
                let (lo, hi): (Vec<[f64; M]>, Vec<[f64; M]>) =
                    pts.iter().partition(|q| q[dim] < value);
                let left = self.leaf(lo);
                let right = self.leaf(hi);
                self.nodes[at] = Node::Split(Cut {
                    dim,
                    value,
                    left,
                    right,
                });
                return;
            }
        }
        self.nodes[at] = Node::Leaf { pts, cap: 2 * cap };
    }

    /// `true` if a point of the subtree `at` dominates `p`: it is `<= p` in objectives
    /// `2..=M` and is not an exact copy of `p`.
    fn subtree_dominates(&self, at: usize, p: &[f64; M]) -> bool {
        if !weakly_below(&self.mins[at], p) {
            return false;
        }
        match &self.nodes[at] {
            Node::Leaf { pts, .. } => pts.iter().any(|q| weakly_below(q, p) && q != p),
            Node::Split(c) => {
                self.subtree_dominates(c.left, p)
                    || (p[c.dim] >= c.value && self.subtree_dominates(c.right, p))
            }
        }
    }
}

impl<const M: usize> Fronts<[f64; M]> for DomTrees<M> {
    fn dominated(&self, k: usize, p: &[f64; M]) -> bool {
        self.subtree_dominates(self.roots[k], p)
    }

    fn add(&mut self, k: usize, p: [f64; M]) {
        if k == self.roots.len() {
            let root = self.leaf(Vec::new());
            self.roots.push(root);
        }
        let (mut at, mut depth) = (self.roots[k], 0);
        loop {
            for (m, v) in self.mins[at].iter_mut().zip(p) {
                *m = m.min(v);
            }
            match &mut self.nodes[at] {
                Node::Split(c) => {
                    at = if p[c.dim] < c.value { c.left } else { c.right };
                    depth += 1;
                }
                Node::Leaf { pts, cap } => {
                    pts.push(p);
                    if pts.len() > *cap {
                        self.split(at, depth);
                    }
                    return;
                }
            }
        }
    }
}

/// Rank (front index) of every point, from [`non_dominated_sort`].
pub fn ranks<T: AsRef<[f64]>>(points: &[T]) -> Vec<usize> {
    let mut rank = vec![0; points.len()];
    for (k, front) in non_dominated_sort(points).iter().enumerate() {
        for &i in front {
            rank[i] = k;
        }
    }
    rank
}

/// Indices of the non-dominated points of `points` (the first front).
pub fn non_dominated<T: AsRef<[f64]>>(points: &[T]) -> Vec<usize> {
    let mut front = non_dominated_sort(points)
        .into_iter()
        .next()
        .unwrap_or_default();
    front.sort_unstable();
    front
}

/// Crowding distance of each point of one front (Deb et al. 2002, as pymoo 0.6 computes it):
/// for each objective, the gap between the two neighbours divided by the objective's range,
/// summed and divided by the number of objectives; boundary points get `+inf`; an objective
/// with zero range adds nothing; fronts of one or two points are all `+inf`.
pub fn crowding_distance<T: AsRef<[f64]>>(front: &[T]) -> Vec<f64> {
    let n = front.len();
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let m = front[0].as_ref().len();
    let mut cd = vec![0.0; n];
    // (key of the value, index) sorted: the indices in increasing order of the objective,
    // ties in index order
    let mut sorted: Vec<(u64, usize)> = Vec::with_capacity(n);
    for j in 0..m {
        let v = |i: usize| front[i].as_ref()[j];
        sorted.clear();
        sorted.extend((0..n).map(|i| (total_key(v(i)), i)));
        sorted.sort_unstable();
        let (first, last) = (sorted[0].1, sorted[n - 1].1);
        let range = v(last) - v(first);
        if range <= 0.0 || !range.is_finite() {
            continue;
        }
        cd[first] = f64::INFINITY;
        cd[last] = f64::INFINITY;
        for w in sorted.windows(3) {
            cd[w[1].1] += (v(w[2].1) - v(w[0].1)) / range;
        }
    }
    for c in &mut cd {
        *c /= m as f64;
    }
    cd
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The textbook O(M N^2) sort of Deb et al. (2002), the independent second method.
    fn naive_ranks(p: &[Vec<f64>]) -> Vec<usize> {
        let n = p.len();
        let mut rank = vec![usize::MAX; n];
        let mut remaining: Vec<usize> = (0..n).collect();
        let mut k = 0;
        while !remaining.is_empty() {
            let front: Vec<usize> = remaining
                .iter()
                .copied()
                .filter(|&i| !remaining.iter().any(|&j| dominates(&p[j], &p[i])))
                .collect();
            for &i in &front {
                rank[i] = k;
            }
            remaining.retain(|i| !front.contains(i));
            k += 1;
        }
        rank
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(
            std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(48)
        ))]
        #[test]
        fn ens_equals_naive(m in 1usize..10, raw in proptest::collection::vec(0u8..6, 0..400)) {
            // coarse values give many ties and duplicates; 1 to 9 objectives cover every
            // front structure (tails, staircases, k-d trees, scans)
            let pts: Vec<Vec<f64>> = raw.chunks_exact(m).map(|c| c.iter().map(|&v| f64::from(v)).collect()).collect();
            proptest::prop_assert_eq!(ranks(&pts), naive_ranks(&pts));
        }

        #[test]
        fn tree_sort_equals_naive_on_large_sets(
            m in 3usize..7,
            n in 100usize..700,
            seed in 0u64..1000,
            levels in proptest::sample::select(vec![0u32, 2, 3, 10]),
        ) {
            // enough points for many k-d tree splits; continuous values, or a few levels
            // (ties and duplicates across the splitting planes)
            use rand::{RngExt, SeedableRng};
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let pts: Vec<Vec<f64>> = (0..n)
                .map(|_| {
                    (0..m)
                        .map(|_| {
                            if levels == 0 {
                                rng.random::<f64>()
                            } else {
                                f64::from(rng.random_range(0..levels))
                            }
                        })
                        .collect()
                })
                .collect();
            proptest::prop_assert_eq!(ranks(&pts), naive_ranks(&pts));
        }
    }

    #[test]
    fn negative_zero_is_zero() {
        // (0, 1, ..., 1) dominates (-0, 2, ..., 2); with -0 ordered before 0, the dominated
        // point was visited first and both were put in the first front
        for m in 2..10 {
            let p: Vec<f64> = std::iter::once(-0.0).chain(vec![2.0; m - 1]).collect();
            let q: Vec<f64> = std::iter::once(0.0).chain(vec![1.0; m - 1]).collect();
            let pts = [p, q];
            assert_eq!(ranks(&pts), vec![1, 0], "{m} objectives");
            assert_eq!(ranks(&pts), naive_ranks(&pts));
        }
    }

    #[test]
    fn total_key_orders_as_total_cmp() {
        let v = [
            f64::NEG_INFINITY,
            -1e300,
            -1.0,
            -f64::MIN_POSITIVE,
            -0.0,
            0.0,
            5e-324,
            1.0,
            f64::INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        for a in v {
            assert_eq!(from_total_key(total_key(a)).to_bits(), a.to_bits());
            for b in v {
                assert_eq!(
                    total_key(a).cmp(&total_key(b)),
                    a.total_cmp(&b),
                    "{a} vs {b}"
                );
                for c in v {
                    let lex = a.total_cmp(&b).then(c.total_cmp(&a));
                    assert_eq!(pair_key(a, c).cmp(&pair_key(b, a)), lex);
                }
            }
        }
    }

    #[test]
    fn crowding_of_a_line() {
        // points on f2 = 1 - f1 at 0, 0.25, 0.5, 1: interior gaps 0.5 and 0.75 per objective
        let f = [
            vec![0.0, 1.0],
            vec![0.25, 0.75],
            vec![0.5, 0.5],
            vec![1.0, 0.0],
        ];
        let cd = crowding_distance(&f);
        assert!(cd[0].is_infinite() && cd[3].is_infinite());
        assert!((cd[1] - 0.5).abs() < 1e-15);
        assert!((cd[2] - 0.75).abs() < 1e-15);
    }
}
