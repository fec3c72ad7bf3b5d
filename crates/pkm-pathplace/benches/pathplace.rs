//! Benchmarks of path placement: one evaluation of the 0.03 m x 0.06 m rectangle at 0.66 m/s
//! sampled at 1 kHz (target < 0.3 ms), also with the stiffness along the path, against the
//! bare inverse dynamics along the same samples as a baseline; one 5-axis evaluation against
//! its arm's part; the mono-objective search, a 41 x 41 map and the 4-objective run.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use pkm_dynamics::{BodyKinematics, InverseDynamics, MotionState, OrthoglideDynamics};
use pkm_kinematics::WorkingMode;
use pkm_kinematics::na::Vector3;
use pkm_kinematics::trajectory::TrajectoryII;
use pkm_moo::LocalOptions;
use pkm_pathplace::orthoglide::{
    FEED_RATE, SAMPLING_STEP, orthoglide_3axis_rectangle, orthoglide_5axis_problem,
};
use pkm_pathplace::{
    Bound, Objective, Placement, PlacementVariables, Sense, ToolPath, place_mono, place_multi, scan,
};
use pkm_stiffness::OrthoglideStiffness;

fn evaluation(c: &mut Criterion) {
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    let placement = [0.01, -0.02, 0.0, 0.3, 0.0, 0.0];
    let mut group = c.benchmark_group("placement_evaluation");
    group.sample_size(50);
    group.bench_function("rectangle_0.03x0.06_1kHz", |b| {
        b.iter(|| problem.evaluate(black_box(&placement)).unwrap())
    });
    let stiff = problem
        .clone()
        .with_stiffness(OrthoglideStiffness::assumed_3axis().unwrap());
    group.bench_function("rectangle_with_stiffness", |b| {
        b.iter(|| stiff.evaluate(black_box(&placement)).unwrap())
    });
    let model = OrthoglideDynamics::orthoglide_3axis().unwrap();
    let states = problem.path().states().to_vec();
    group.bench_function("baseline_inverse_dynamics_only", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for s in &states {
                let st = MotionState::from_operational(
                    model.mechanism(),
                    s.x,
                    s.xdot,
                    s.xddot,
                    WorkingMode(0),
                )
                .unwrap();
                sum += model.actuator_forces(&st, &[]).unwrap()[0];
            }
            black_box(sum)
        })
    });
    group.finish();
}

/// One 5-axis evaluation (Traj-II, 0.05 m, 30 deg, 0.3 m/s, 1 kHz: 1049 samples, tool 0.08 m)
/// on the Orthoglide 5-axis, against its arm's part alone (the 3-axis pipeline on the
/// wrist-centre path) as the baseline.
fn five_axis(c: &mut Criterion) {
    let trajectory = TrajectoryII::new(Vector3::zeros(), 0.05, 30f64.to_radians(), 0.3).unwrap();
    let tool = ToolPath::from_trajectory(&trajectory, SAMPLING_STEP).unwrap();
    let problem = orthoglide_5axis_problem(tool, 0.08).unwrap();
    let placement = [0.02, -0.03, -0.05, 0.3, 0.0, 0.0];
    let mut group = c.benchmark_group("five_axis_evaluation");
    group.sample_size(20);
    group.bench_function("traj_ii_1kHz", |b| {
        b.iter(|| Placement::evaluate(&problem, black_box(&placement)).unwrap())
    });
    let arm = problem.arm();
    group.bench_function("baseline_arm_only", |b| {
        b.iter(|| arm.evaluate(black_box(&placement)).unwrap())
    });
    group.finish();
}

/// The searches of the targets: a mono-objective multi-start (4 starts x 300
/// evaluations), the 41 x 41 x 19 map of the cube (x, y, z; 31 939 placements) and the
/// 4-objective run of 4000 evaluations.
fn searches(c: &mut Criterion) {
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    let mut group = c.benchmark_group("placement_search");
    group.sample_size(10);
    let options = LocalOptions {
        max_evaluations: 300,
        ..LocalOptions::default()
    };
    group.bench_function("mono_energy_4x300", |b| {
        b.iter(|| place_mono(&problem, Objective::Energy, Sense::Minimize, 4, options, 1).unwrap())
    });
    let free = Bound::Free {
        lower: -0.127,
        upper: 0.073,
    };
    let cube = problem.clone().with_variables(
        PlacementVariables::new([
            free,
            free,
            free,
            Bound::Fixed(0.0),
            Bound::Fixed(0.0),
            Bound::Fixed(0.0),
        ])
        .unwrap(),
    );
    group.bench_function("map_41x41x19", |b| {
        b.iter(|| scan(&cube, &[41, 41, 19]).unwrap())
    });
    group.bench_function("nsga3_4000", |b| {
        b.iter(|| place_multi(&problem, 56, 4000, 7).unwrap())
    });
    group.finish();
}

criterion_group!(benches, evaluation, five_axis, searches);
criterion_main!(benches);
