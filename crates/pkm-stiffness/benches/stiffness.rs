//! Criterion benchmarks of the 3-PRR stiffness at one pose: the fast path against the generic
//! virtual joint method and matrix structural analysis on the same model, and the inverse
//! kinematics as a baseline of what a design loop already pays per pose. The same for the
//! Orthoglide 3-axis (closed form against MSA, with the inverse kinematics and kinematic
//! Jacobian as the baseline a path-placement sample already pays). And the MSA condensation
//! at scale: the 3-PRR with every beam meshed into `n` elements, from 33 to about 10 000
//! unknowns, dense (nalgebra) against sparse (faer) in the same run. And the stiffness of the
//! described 3-PRR (`examples/mechanisms/prr3_stiffness.toml`, `ChainStiffness`) against the
//! hand model's fast path and generic VJM, in the same run.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
use pkm_kinematics::chain::{ChainMechanism, MechanismDescription};
use pkm_kinematics::{Mechanism, Prr3, WorkingMode};
use pkm_stiffness::{
    ActuatorStiffness, ChainStiffness, CrossSection, Material, OrthoglideStiffness, Prr3Mesh,
    Prr3Stiffness, Prr3StiffnessSpec, Solver, StiffnessModel,
};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;

fn poses(model: &Prr3Stiffness) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    let mut out = Vec::new();
    while out.len() < 64 {
        let x = Vector3::new(
            rng.random_range(-0.1..0.1),
            rng.random_range(-0.1..0.1),
            rng.random_range(0.4..1.0),
        );
        if let Ok(q) = model.robot().inverse_kinematics(&x, WorkingMode(0)) {
            out.push((x, q));
        }
    }
    out
}

/// Design I of Table 2.4, with a compliant actuator so that every spring of (2.34) is present.
fn prr3_model() -> Prr3Stiffness {
    Prr3Stiffness::new(Prr3StiffnessSpec {
        robot: Prr3::new(1.412, 0.319, 0.620).expect("valid design"),
        leg_section: CrossSection::solid_circle(0.026).expect("valid radius"),
        platform_section: CrossSection::solid_circle(0.023).expect("valid radius"),
        material: Material::steel(),
        actuator: ActuatorStiffness::Spring { stiffness: 1e8 },
    })
    .expect("valid model")
}

fn bench(c: &mut Criterion) {
    let model = prr3_model();
    let poses = poses(&model);
    let mut group = c.benchmark_group("prr3_stiffness_one_pose");
    let mut i = 0;
    let mut next = || {
        i = (i + 1) % poses.len();
        poses[i]
    };
    group.bench_function("fast_path", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(model.stiffness(black_box(&x), black_box(&q)))
        })
    });
    group.bench_function("fast_path_plus_indices_2_54", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(model.planar_stiffness(black_box(&x), black_box(&q)))
        })
    });
    group.bench_function("baseline_inverse_kinematics", |b| {
        b.iter(|| {
            let (x, _) = next();
            black_box(
                model
                    .robot()
                    .inverse_kinematics(black_box(&x), WorkingMode(0)),
            )
        })
    });
    group.bench_function("generic_vjm", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(
                model
                    .vjm_model(&x, &q)
                    .and_then(|m| m.cartesian_stiffness()),
            )
        })
    });
    group.sample_size(20);
    group.bench_function("msa", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(
                model
                    .msa_structure(&x, &q)
                    .and_then(|(frame, node)| frame.condensed_stiffness(node)),
            )
        })
    });
    group.finish();
}

fn bench_orthoglide(c: &mut Criterion) {
    let model = OrthoglideStiffness::assumed_3axis().expect("valid model");
    let robot = *model.robot();
    let cube = robot.workspace();
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    let poses: Vec<(Vector3<f64>, Vector3<f64>)> = (0..64)
        .map(|_| {
            let p = Vector3::from_fn(|_, _| rng.random_range(cube.min..cube.max));
            let rho = robot
                .inverse_kinematics(&p, WorkingMode(0))
                .expect("the cube is reachable");
            (p, rho)
        })
        .collect();
    let mut group = c.benchmark_group("orthoglide_stiffness_one_posture");
    let mut i = 0;
    let mut next = || {
        i = (i + 1) % poses.len();
        poses[i]
    };
    group.bench_function("baseline_inverse_kinematics_and_jacobian", |b| {
        b.iter(|| {
            let (p, _) = next();
            black_box(
                robot
                    .inverse_kinematics(black_box(&p), WorkingMode(0))
                    .and_then(|rho| robot.jacobians(&p, &rho))
                    .and_then(|j| j.inverse_kinematic()),
            )
        })
    });
    group.bench_function("leg_kinematics_at_joints", |b| {
        let zero = Vector3::zeros();
        b.iter(|| {
            let (p, rho) = next();
            black_box(robot.leg_kinematics_at_joints(
                (black_box(&p), &zero, &zero),
                (black_box(&rho), &zero, &zero),
            ))
        })
    });
    group.bench_function("fast_6x6", |b| {
        b.iter(|| {
            let (p, rho) = next();
            black_box(model.stiffness(black_box(&p), black_box(&rho)))
        })
    });
    group.bench_function("fast_translational", |b| {
        b.iter(|| {
            let (p, rho) = next();
            black_box(model.translational(black_box(&p), black_box(&rho)))
        })
    });
    group.sample_size(20);
    group.bench_function("msa", |b| {
        b.iter(|| {
            let (p, rho) = next();
            black_box(
                model
                    .msa_structure(&p, &rho)
                    .and_then(|(frame, node)| frame.condensed_stiffness(node)),
            )
        })
    });
    group.finish();
}

/// Largest structure the dense path is run on: its `K` alone is `8 n^2` bytes (72 MB at
/// 3 000 unknowns, 800 MB at 10 000, which a shared machine cannot spare) and its Cholesky
/// `n^3 / 3` flops.
const DENSE_MAX_DOF: usize = 3_100;

fn bench_msa_scale(c: &mut Criterion) {
    let model = prr3_model();
    let x = Vector3::new(0.02, 0.05, 0.6);
    let q = model
        .robot()
        .inverse_kinematics(&x, WorkingMode(0))
        .expect("reachable");
    let mut group = c.benchmark_group("msa_condensation");
    group.sample_size(10);
    // 33 + 36 (n - 1) unknowns: 33, 105, 141, 177, 321, 1005, 3021, 10005
    for elements in [1, 3, 4, 5, 9, 28, 84, 278] {
        let (frame, node) = model
            .msa_structure_meshed(&x, &q, Prr3Mesh::rigid_base(elements))
            .expect("valid structure");
        let dof = frame.dof_count();
        for (name, solver) in [("dense", Solver::Dense), ("sparse", Solver::Sparse)] {
            if solver == Solver::Dense && dof > DENSE_MAX_DOF {
                continue;
            }
            group.bench_function(format!("{name}_{dof}_dof"), |b| {
                b.iter(|| black_box(frame.condensed_stiffness_with(black_box(node), solver)))
            });
        }
    }
    group.finish();
}

/// The chain 3-PRR (design I, actuators of 1e8 N/m as in [`bench`]) against the hand model.
fn bench_chain(c: &mut Criterion) {
    let hand = prr3_model();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/mechanisms/prr3_stiffness.toml"
    );
    let text = std::fs::read_to_string(path)
        .expect("shipped description")
        .replace("actuated = true,", "actuated = true, stiffness = 1e8,");
    let description = MechanismDescription::from_toml_str(&text).expect("valid description");
    let chain = ChainStiffness::new(
        ChainMechanism::<3>::from_description(description).expect("valid mechanism"),
    )
    .expect("described sections");
    let poses = poses(&hand);
    let mut group = c.benchmark_group("prr3_chain_stiffness_one_pose");
    let mut i = 0;
    let mut next = || {
        i = (i + 1) % poses.len();
        poses[i]
    };
    group.bench_function("hand_fast_path", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(hand.stiffness(black_box(&x), black_box(&q)))
        })
    });
    group.bench_function("hand_generic_vjm", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(hand.vjm_model(&x, &q).and_then(|m| m.cartesian_stiffness()))
        })
    });
    group.bench_function("chain_leg_coordinates", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(chain.robot().leg_coordinates(black_box(&x), black_box(&q)))
        })
    });
    group.bench_function("chain_vjm", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(chain.cartesian_stiffness(black_box(&x), black_box(&q)))
        })
    });
    group.bench_function("chain_generic_vjm", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(
                chain
                    .vjm_model(&x, &q)
                    .and_then(|m| m.cartesian_stiffness()),
            )
        })
    });
    group.bench_function("chain_msa", |b| {
        b.iter(|| {
            let (x, q) = next();
            black_box(
                chain
                    .msa_structure(&x, &q)
                    .and_then(|(frame, platform)| frame.condensed_stiffness(platform)),
            )
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    bench,
    bench_orthoglide,
    bench_msa_scale,
    bench_chain
);
criterion_main!(benches);
