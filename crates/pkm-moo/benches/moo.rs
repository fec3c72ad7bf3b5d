//! Criterion benchmarks of issue 7: ZDT1 NSGA-II at pymoo's budget on one thread (with the
//! bare evaluation cost as baseline), hypervolume of 1000 non-dominated points in 3-D and
//! 4-D, non-dominated sorting of 10 000 points in 2-4 objectives.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use pkm_moo::problems::Zdt;
use pkm_moo::sorting::non_dominated_sort;
use pkm_moo::{Nsga2, Problem, Termination, hypervolume, minimize};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[path = "common/inputs.rs"]
mod inputs;
use inputs::{sphere_points, uniform_points};

fn nsga2(c: &mut Criterion) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap_or_else(|e| panic!("{e}"));
    let p = Zdt::new(1, 30).unwrap_or_else(|e| panic!("{e}"));
    let mut g = c.benchmark_group("zdt1_nsga2_pop100_200gen_1thread");
    g.sample_size(20);
    g.bench_function("minimize", |b| {
        b.iter(|| {
            pool.install(|| {
                minimize(
                    &p,
                    Nsga2::new(100).unwrap_or_else(|e| panic!("{e}")),
                    &Termination::generations(200),
                    black_box(1),
                )
            })
        })
    });
    // baseline: the 20 000 evaluations alone
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let xs: Vec<Vec<f64>> = (0..20_000)
        .map(|_| (0..30).map(|_| rng.random::<f64>()).collect())
        .collect();
    g.bench_function("evaluations_only", |b| {
        b.iter(|| {
            xs.iter()
                .map(|x| {
                    p.evaluate(black_box(x))
                        .map(|e| e.objectives[1])
                        .unwrap_or(0.0)
                })
                .sum::<f64>()
        })
    });
    g.finish();
}

fn hv(c: &mut Criterion) {
    let mut g = c.benchmark_group("hypervolume_1000_nondominated");
    for m in [3, 4] {
        let pts = sphere_points(1000, m, 1);
        let r = vec![1.1; m];
        g.bench_function(format!("{m}d"), |b| {
            b.iter(|| hypervolume(black_box(&pts), &r))
        });
    }
    g.finish();
}

fn nds(c: &mut Criterion) {
    let mut g = c.benchmark_group("non_dominated_sort_10000_random");
    g.sample_size(20);
    for m in [2, 3, 4] {
        let pts = uniform_points(10_000, m);
        g.bench_function(format!("{m}obj"), |b| {
            b.iter(|| non_dominated_sort(black_box(&pts)))
        });
    }
    g.finish();
}

criterion_group!(benches, nsga2, hv, nds);
criterion_main!(benches);
