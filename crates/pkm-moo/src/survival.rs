//! Environmental selection of NSGA-II (rank and crowding) and NSGA-III (reference directions).

use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

use crate::association::Directions;
use crate::problem::Individual;
use crate::sorting::{crowding_distance, non_dominated_sort, total_key};

/// The outcome of one survival: indices of the survivors in the merged population (the
/// next population, in this order), with the rank and crowding distance of each.
///
/// Rank 0 must mark exactly the feasible non-dominated survivors (the run's front and its
/// movement are read from it); infeasible survivors get rank `usize::MAX`. The crowding is
/// the algorithm's own secondary fitness (NSGA-II's crowding distance; 0 for NSGA-III).
#[derive(Clone, Debug, PartialEq)]
pub struct Selection {
    /// Index of each survivor in the merged population (an index may repeat).
    pub index: Vec<usize>,
    /// Non-dominated rank of each survivor among the feasible survivors.
    pub rank: Vec<usize>,
    /// Crowding (secondary fitness) of each survivor.
    pub crowding: Vec<f64>,
}

/// Splits into feasible and infeasible indices, the latter by increasing CV (stable),
/// as pymoo's `Survival(filter_infeasible=True)`.
pub(crate) fn split_by_feasibility(pop: &[Individual]) -> (Vec<usize>, Vec<usize>) {
    let (feas, mut infeas): (Vec<usize>, Vec<usize>) =
        (0..pop.len()).partition(|&i| pop[i].is_feasible());
    infeas.sort_by(|&a, &b| pop[a].cv.total_cmp(&pop[b].cv));
    (feas, infeas)
}

impl Selection {
    /// The survivors `index` of `pop`, with their non-dominated ranks among the feasible
    /// survivors (infeasible ones `usize::MAX`) and crowding 0.
    pub fn ranked(pop: &[Individual], index: Vec<usize>) -> Self {
        let feas: Vec<usize> = (0..index.len())
            .filter(|&k| pop[index[k]].is_feasible())
            .collect();
        let f: Vec<&[f64]> = feas.iter().map(|&k| pop[index[k]].f.as_slice()).collect();
        let mut rank = vec![usize::MAX; index.len()];
        for (r, front) in non_dominated_sort(&f).into_iter().enumerate() {
            for j in front {
                rank[feas[j]] = r;
            }
        }
        let crowding = vec![0.0; index.len()];
        Self {
            index,
            rank,
            crowding,
        }
    }

    /// The first `n` members of `pop` by feasibility, then non-dominated rank, then
    /// constraint violation (ties in index order), ranked as by [`ranked`](Self::ranked).
    pub fn best_ranked(pop: &[Individual], n: usize) -> Self {
        let (feas, infeas) = split_by_feasibility(pop);
        let f: Vec<&[f64]> = feas.iter().map(|&i| pop[i].f.as_slice()).collect();
        let mut index: Vec<usize> = non_dominated_sort(&f)
            .into_iter()
            .flatten()
            .map(|j| feas[j])
            .chain(infeas)
            .collect();
        index.truncate(n);
        Self::ranked(pop, index)
    }

    /// Unzips `(index, rank, crowding)` triples.
    fn from_chosen(chosen: Vec<(usize, usize, f64)>) -> Self {
        let mut out = Self {
            index: Vec::with_capacity(chosen.len()),
            rank: Vec::with_capacity(chosen.len()),
            crowding: Vec::with_capacity(chosen.len()),
        };
        for (i, r, c) in chosen {
            out.index.push(i);
            out.rank.push(r);
            out.crowding.push(c);
        }
        out
    }
}

/// Indices sorted by decreasing `values`, ties broken at random (pymoo's
/// `randomized_argsort`).
fn randomized_argsort_desc(values: &[f64], rng: &mut ChaCha8Rng) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..values.len()).collect();
    idx.shuffle(rng);
    // a stable sort of the shuffled indices by decreasing value, as (key, position) pairs
    let mut keyed: Vec<(u64, usize)> = idx
        .iter()
        .enumerate()
        .map(|(pos, &i)| (!total_key(values[i]), pos))
        .collect();
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, pos)| idx[pos]).collect()
}

/// NSGA-II survival (Deb et al. 2002): feasible points by non-dominated rank, the splitting
/// front by decreasing crowding distance; then infeasible points by increasing CV.
pub(crate) fn rank_and_crowding(
    pop: &[Individual],
    n_survive: usize,
    rng: &mut ChaCha8Rng,
) -> Selection {
    let (feas, infeas) = split_by_feasibility(pop);
    let f: Vec<&[f64]> = feas.iter().map(|&i| pop[i].f.as_slice()).collect();
    let mut chosen = Vec::with_capacity(n_survive);
    for (k, front) in non_dominated_sort(&f).into_iter().enumerate() {
        if chosen.len() >= n_survive {
            break;
        }
        let pts: Vec<&[f64]> = front.iter().map(|&j| f[j]).collect();
        let cd = crowding_distance(&pts);
        let room = n_survive - chosen.len();
        if front.len() > room {
            for j in randomized_argsort_desc(&cd, rng).into_iter().take(room) {
                chosen.push((feas[front[j]], k, cd[j]));
            }
        } else {
            chosen.extend(front.iter().zip(&cd).map(|(&j, &c)| (feas[j], k, c)));
        }
    }
    let room = n_survive.saturating_sub(chosen.len());
    chosen.extend(infeas.into_iter().take(room).map(|i| (i, usize::MAX, 0.0)));
    Selection::from_chosen(chosen)
}

/// The hyperplane normalization of NSGA-III, kept across generations (pymoo's
/// `HyperplaneNormalization`).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Normalization {
    /// Best value of each objective seen so far (the ideal point `z*`).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_float::vec"))]
    pub ideal: Vec<f64>,
    /// Worst value of each objective seen so far.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_float::vec"))]
    pub worst: Vec<f64>,
    /// The current extreme points (one per objective), if any.
    pub extremes: Option<Vec<Vec<f64>>>,
    /// The current nadir estimate (ideal + intercepts, with fallbacks).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_float::vec"))]
    pub nadir: Vec<f64>,
}

impl Normalization {
    pub(crate) fn new(m: usize) -> Self {
        Self {
            ideal: vec![f64::INFINITY; m],
            worst: vec![f64::NEG_INFINITY; m],
            extremes: None,
            nadir: vec![f64::NAN; m],
        }
    }

    /// Deb and Jain (2014), section IV-C, with pymoo 0.6.2's fallbacks: ideal and worst
    /// points over all generations; extreme points minimizing the ASF with weights 1 on the
    /// axis and 1e6 elsewhere (values within 1e-3 of the ideal treated as 0) among the first
    /// front and the previous extremes; intercepts of their hyperplane; if the linear system
    /// is singular, inaccurate, or an intercept is <= 1e-6, the worst of the first front;
    /// intercepts beyond the worst point clipped to it; ranges <= 1e-6 replaced by the
    /// worst of the population.
    pub(crate) fn update(&mut self, f: &[&[f64]], first_front: &[usize]) {
        let m = self.ideal.len();
        for p in f {
            for j in 0..m {
                self.ideal[j] = self.ideal[j].min(p[j]);
                self.worst[j] = self.worst[j].max(p[j]);
            }
        }
        let mut candidates: Vec<&[f64]> =
            self.extremes.iter().flatten().map(Vec::as_slice).collect();
        candidates.extend(first_front.iter().map(|&i| f[i]));
        let extremes: Vec<Vec<f64>> = (0..m)
            .map(|axis| {
                let asf = |p: &[f64]| {
                    (0..m).fold(0.0f64, |acc, j| {
                        let d = p[j] - self.ideal[j];
                        let d = if d < 1e-3 { 0.0 } else { d };
                        acc.max(if j == axis { d } else { d * 1e6 })
                    })
                };
                let mut best = 0;
                let mut best_v = f64::INFINITY;
                for (i, p) in candidates.iter().enumerate() {
                    let v = asf(p);
                    if v < best_v {
                        best_v = v;
                        best = i;
                    }
                }
                candidates[best].to_vec()
            })
            .collect();
        let worst_of = |idx: &mut dyn Iterator<Item = usize>| {
            let mut w = vec![f64::NEG_INFINITY; m];
            for i in idx {
                for j in 0..m {
                    w[j] = w[j].max(f[i][j]);
                }
            }
            w
        };
        let worst_pop = worst_of(&mut (0..f.len()));
        let worst_front = worst_of(&mut first_front.iter().copied());
        let mut nadir = match intercepts(&extremes, &self.ideal) {
            Some(nad) => nad
                .iter()
                .zip(&self.worst)
                .map(|(&n, &w)| if n > w { w } else { n })
                .collect(),
            None => worst_front,
        };
        for j in 0..m {
            if nadir[j] - self.ideal[j] <= 1e-6 {
                nadir[j] = worst_pop[j];
            }
        }
        self.extremes = Some(extremes);
        self.nadir = nadir;
    }
}

/// Nadir estimate `ideal + intercepts` of the hyperplane through the extreme points, or
/// `None` if it is degenerate (pymoo's `get_nadir_point` checks).
fn intercepts(extremes: &[Vec<f64>], ideal: &[f64]) -> Option<Vec<f64>> {
    let m = ideal.len();
    let a: Vec<Vec<f64>> = extremes
        .iter()
        .map(|e| e.iter().zip(ideal).map(|(x, z)| x - z).collect())
        .collect();
    let plane = solve(a.clone(), vec![1.0; m])?;
    for row in &a {
        let lhs: f64 = row.iter().zip(&plane).map(|(x, y)| x * y).sum();
        if (lhs - 1.0).abs() > 1e-8 + 1e-5 || !lhs.is_finite() {
            return None;
        }
    }
    let nadir: Vec<f64> = plane
        .iter()
        .zip(ideal)
        .map(|(&p, &z)| z + 1.0 / p)
        .collect();
    if plane.iter().any(|&p| 1.0 / p <= 1e-6 || p.is_nan()) {
        return None;
    }
    Some(nadir)
}

/// Gaussian elimination with partial pivoting; `None` if singular.
fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c] == 0.0 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let k = a[r][c] / a[c][c];
            let (top, bottom) = a.split_at_mut(r);
            for (x, y) in bottom[0][c..].iter_mut().zip(&top[c][c..]) {
                *x -= k * y;
            }
            b[r] -= k * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|j| a[r][j] * x[j]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    Some(x)
}

/// NSGA-III survival (Deb and Jain 2014, Algorithms 1-4, as pymoo 0.6): fronts up to the
/// splitting one, normalization, association to the closest reference line, and niching.
pub(crate) fn reference_directions(
    pop: &[Individual],
    n_survive: usize,
    ref_dirs: &[Vec<f64>],
    norm: &mut Normalization,
    rng: &mut ChaCha8Rng,
) -> Selection {
    let (feas, infeas) = split_by_feasibility(pop);
    let mut chosen: Vec<(usize, usize, f64)> = Vec::with_capacity(n_survive);
    if !feas.is_empty() {
        let n_feas_survive = n_survive.min(feas.len());
        let f: Vec<&[f64]> = feas.iter().map(|&i| pop[i].f.as_slice()).collect();
        let mut fronts = non_dominated_sort(&f);
        // keep the fronts until n_feas_survive are ranked
        let mut count = 0;
        let mut keep = 0;
        while count < n_feas_survive {
            count += fronts[keep].len();
            keep += 1;
        }
        fronts.truncate(keep);
        norm.update(&f, &fronts[0]);
        let denom: Vec<f64> = norm
            .nadir
            .iter()
            .zip(&norm.ideal)
            .map(|(n, z)| if n - z == 0.0 { 1e-12 } else { n - z })
            .collect();
        // association of every ranked point (index into f) to its niche
        let ranked: Vec<(usize, usize)> = fronts
            .iter()
            .enumerate()
            .flat_map(|(k, fr)| fr.iter().map(move |&j| (j, k)))
            .collect();
        let mut niche = vec![0usize; f.len()];
        let mut dist = vec![0.0; f.len()];
        let mut dirs = Directions::new(ref_dirs);
        let mut p = vec![0.0; denom.len()];
        for &(j, _) in &ranked {
            for (((p, x), z), d) in p.iter_mut().zip(f[j]).zip(&norm.ideal).zip(&denom) {
                *p = (x - z) / d;
            }
            (niche[j], dist[j]) = dirs.closest(&p);
        }
        let last = fronts.len() - 1;
        if count <= n_feas_survive {
            chosen.extend(ranked.iter().map(|&(j, k)| (feas[j], k, 0.0)));
        } else {
            let mut niche_count = vec![0usize; ref_dirs.len()];
            for &(j, k) in &ranked {
                if k < last {
                    niche_count[niche[j]] += 1;
                    chosen.push((feas[j], k, 0.0));
                }
            }
            let remaining = n_feas_survive - chosen.len();
            let last_front = &fronts[last];
            for s in niching(last_front, remaining, &mut niche_count, &niche, &dist, rng) {
                chosen.push((feas[last_front[s]], last, 0.0));
            }
        }
    }
    let room = n_survive.saturating_sub(chosen.len());
    chosen.extend(infeas.into_iter().take(room).map(|i| (i, usize::MAX, 0.0)));
    Selection::from_chosen(chosen)
}

/// Niche-preservation operation (Deb and Jain 2014, Algorithm 4): returns positions in
/// `last_front` of the `n_remaining` selected points.
fn niching(
    last_front: &[usize],
    n_remaining: usize,
    niche_count: &mut [usize],
    niche: &[usize],
    dist: &[f64],
    rng: &mut ChaCha8Rng,
) -> Vec<usize> {
    let mut survivors = Vec::with_capacity(n_remaining);
    let mut available = vec![true; last_front.len()];
    // the positions in `last_front` of each niche's members, in increasing order
    let mut by_niche: Vec<Vec<usize>> = vec![Vec::new(); niche_count.len()];
    for (i, &j) in last_front.iter().enumerate() {
        by_niche[niche[j]].push(i);
    }
    while survivors.len() < n_remaining {
        let n_select = n_remaining - survivors.len();
        // the niches with an available member, in increasing order
        let niches: Vec<usize> = (0..by_niche.len())
            .filter(|&w| by_niche[w].iter().any(|&i| available[i]))
            .collect();
        let Some(min_count) = niches.iter().map(|&w| niche_count[w]).min() else {
            break;
        };
        let mut next: Vec<usize> = niches
            .into_iter()
            .filter(|&w| niche_count[w] == min_count)
            .collect();
        next.shuffle(rng);
        next.truncate(n_select);
        for w in next {
            let mut members: Vec<usize> = by_niche[w]
                .iter()
                .copied()
                .filter(|&i| available[i])
                .collect();
            members.shuffle(rng);
            let pick = if niche_count[w] == 0 {
                members
                    .iter()
                    .copied()
                    .min_by(|&a, &b| dist[last_front[a]].total_cmp(&dist[last_front[b]]))
            } else {
                members.first().copied()
            };
            if let Some(i) = pick {
                available[i] = false;
                survivors.push(i);
                niche_count[w] += 1;
            }
        }
    }
    survivors
}
