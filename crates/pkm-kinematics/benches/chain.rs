//! Benchmarks of described mechanisms (`examples/mechanisms/*.toml`) against the hand-written
//! models, measured in the same run:
//!
//! * `chain_prr3/ik_j_kappa` vs `chain_prr3/hand_ik_j_kappa`: IK + `J` + `1/kappa` of the
//!   normalized Jacobian of the chain 3-PRR and of `Prr3` (target: within 3x);
//! * `chain_gough_stewart/ik_j`: one IK + Jacobian of the 6-UPS (target: under 2 us);
//! * `chain_passive/*`: the passive joints of every leg at an assembled configuration
//!   (`ChainMechanism::leg_coordinates`), closed form (Paden-Kahan) against the generic
//!   numeric solver (`ChainModel::without_closed_forms`), per mechanism;
//! * `chain_fk/*`: forward kinematics with every assembly mode found, per mechanism, and
//!   `chain_fk/wrist_hand`, the hand-written `SphericalWrist`'s closed form, for the wrist's.
//!
//! Run with `cargo bench -p pkm-kinematics --features serde --bench chain` on an idle machine.

use criterion::{Criterion, criterion_group, criterion_main};
use pkm_kinematics::na::Vector3;
use pkm_kinematics::{
    ChainMechanism, ChainModel, Mechanism, Prr3, SphericalWrist, Vector, WorkingMode,
    inverse_condition_number,
};
use std::hint::black_box;

fn chain<const N: usize>(name: &str) -> ChainMechanism<N> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../examples/mechanisms/{name}.toml"));
    let model = ChainModel::from_toml_file(&path).expect("valid description");
    ChainMechanism::new(model).expect("right dimension")
}

#[path = "common/prr3_poses.rs"]
mod prr3_poses;

fn ik_j_kappa<M: Mechanism<3>>(robot: &M, x: &Vector3<f64>) -> f64 {
    let mode = WorkingMode(0);
    let Ok(q) = robot.inverse_kinematics(x, mode) else {
        return f64::NAN;
    };
    robot
        .normalized_jacobian(x, &q)
        .map_or(0.0, |j| inverse_condition_number(&j))
}

fn prr3(c: &mut Criterion) {
    let (described, hand) = (
        chain::<3>("prr3"),
        Prr3::new(1.412, 0.319, 0.620).expect("valid design"),
    );
    let poses = prr3_poses::poses();
    let mut group = c.benchmark_group("chain_prr3");
    group.bench_function("ik_j_kappa", |b| {
        let mut k = 0;
        b.iter(|| {
            k = (k + 1) % poses.len();
            black_box(ik_j_kappa(&described, black_box(&poses[k])))
        })
    });
    group.bench_function("hand_ik_j_kappa", |b| {
        let mut k = 0;
        b.iter(|| {
            k = (k + 1) % poses.len();
            black_box(ik_j_kappa(&hand, black_box(&poses[k])))
        })
    });
    group.finish();
}

fn gough_stewart(c: &mut Criterion) {
    let robot = chain::<6>("gough_stewart");
    let home = Vector::<6>::from_column_slice(robot.model().home());
    let poses: Vec<Vector<6>> = (0..64)
        .map(|k| {
            let t = k as f64;
            home + Vector::<6>::from_fn(|j, _| 0.05 * (0.7 * t + j as f64).sin())
        })
        .collect();
    let mode = WorkingMode(63);
    c.bench_function("chain_gough_stewart/ik_j", |b| {
        let mut k = 0;
        b.iter(|| {
            k = (k + 1) % poses.len();
            let x = black_box(&poses[k]);
            let q = robot.inverse_kinematics(x, mode).expect("reachable");
            black_box(robot.jacobian(x, &q))
        })
    });
}

fn passive(c: &mut Criterion) {
    let mut group = c.benchmark_group("chain_passive");
    macro_rules! passive {
        ($name:literal, $n:literal, $mode:expr) => {
            let closed = chain::<$n>($name);
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(concat!(
                "../../examples/mechanisms/",
                $name,
                ".toml"
            ));
            let generic = ChainMechanism::<$n>::new(
                ChainModel::from_toml_file(&path)
                    .expect("valid description")
                    .without_closed_forms(),
            )
            .expect("right dimension");
            let home = Vector::<$n>::from_column_slice(closed.model().home());
            let q = closed
                .inverse_kinematics(&home, WorkingMode($mode))
                .expect("home reached");
            group.bench_function(concat!($name, "/closed_form"), |b| {
                b.iter(|| black_box(closed.leg_coordinates(black_box(&home), black_box(&q))))
            });
            group.bench_function(concat!($name, "/numeric"), |b| {
                b.iter(|| black_box(generic.leg_coordinates(black_box(&home), black_box(&q))))
            });
        };
    }
    passive!("prr3", 3, 0);
    passive!("orthoglide", 3, 0);
    passive!("delta", 3, 0);
    passive!("gough_stewart", 6, 63);
    passive!("wrist", 2, 1);
    group.finish();
}

fn forward(c: &mut Criterion) {
    let mut group = c.benchmark_group("chain_fk");
    group.sample_size(10);
    macro_rules! fk {
        ($name:literal, $n:literal, $mode:expr) => {
            let robot = chain::<$n>($name);
            let home = Vector::<$n>::from_column_slice(robot.model().home());
            let q = robot
                .inverse_kinematics(&home, WorkingMode($mode))
                .expect("home reached");
            group.bench_function($name, |b| {
                b.iter(|| black_box(robot.forward_kinematics(black_box(&q))))
            });
        };
    }
    fk!("prr3", 3, 0);
    fk!("rpr3", 3, 7);
    fk!("orthoglide", 3, 0);
    fk!("rrr3", 3, 0);
    fk!("delta", 3, 0);
    fk!("linear_delta", 3, 0);
    fk!("upu3", 3, 7);
    fk!("gough_stewart", 6, 63);
    fk!("wrist", 2, 1);
    // the hand-written wrist's closed form (two cones) at the same joints: mode 1 of the
    // description is the hand model's mode 0
    let hand = SphericalWrist::orthoglide();
    let home = Vector::<2>::new(-std::f64::consts::FRAC_PI_2, 0.0);
    let q = hand
        .inverse_kinematics(&home, WorkingMode(0))
        .expect("home reached");
    group.bench_function("wrist_hand", |b| {
        b.iter(|| black_box(hand.forward_kinematics(black_box(&q))))
    });
    group.finish();
}

criterion_group!(benches, prr3, gough_stewart, passive, forward);
criterion_main!(benches);
