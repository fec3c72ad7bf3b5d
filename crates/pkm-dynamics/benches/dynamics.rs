//! Criterion benchmarks of the inverse dynamics at one sample, with the kinematics alone as a
//! baseline measured in the same run.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
use pkm_dynamics::inverse::virtual_work;
use pkm_dynamics::{
    BodyKinematics, ChainDynamics, CuttingForces, Gravity, InverseDynamics, MotionState,
    OrthoglideDynamics, WristDynamics,
};
use pkm_kinematics::Mechanism;
use pkm_kinematics::chain::{ChainMechanism, ChainModel};
use pkm_kinematics::mechanisms::wrist::DirectionMotion;
use pkm_kinematics::trajectory::{ToolTrajectory, TrajectoryII};
use pkm_kinematics::{SphericalWrist, WorkingMode};

fn orthoglide(c: &mut Criterion) {
    let model = OrthoglideDynamics::orthoglide_3axis().unwrap();
    let traj = TrajectoryII::new(model.mechanism().workspace().centre(), 0.05, 0.0, 1.0).unwrap();
    // a fixed (seeded) sample of the trajectory
    let tip = traj.tool_state_at(0.37 * traj.duration()).unwrap().tip;
    let state = MotionState::from_operational(
        model.mechanism(),
        tip.x,
        tip.xdot,
        tip.xddot,
        WorkingMode(0),
    )
    .unwrap();
    let mut group = c.benchmark_group("orthoglide_3axis");
    group.bench_function("motion_state_from_operational (baseline)", |b| {
        b.iter(|| {
            MotionState::from_operational(
                model.mechanism(),
                black_box(tip.x),
                tip.xdot,
                tip.xddot,
                WorkingMode(0),
            )
        })
    });
    group.bench_function("leg_kinematics_at_joints (baseline)", |b| {
        b.iter(|| model.legs(black_box(&state)))
    });
    group.bench_function("for_each_body_motion (no-op visitor)", |b| {
        b.iter(|| {
            model.for_each_body_motion(black_box(&state), &mut |_, m| {
                black_box(m);
            })
        })
    });
    group.bench_function("evaluate (forces + energies + shaking force)", |b| {
        b.iter(|| model.evaluate(black_box(&state), &[]))
    });
    group.bench_function("leg_shaking_forces (4.25)", |b| {
        b.iter(|| model.leg_shaking_forces(black_box(&state)))
    });
    group.bench_function("evaluate_with_leg_forces (fused: all of the above)", |b| {
        b.iter(|| model.evaluate_with_leg_forces(black_box(&state), &[]))
    });
    let cut = model
        .cutting_wrench(&tip.xdot, &CuttingForces::SEC_4_3_2)
        .unwrap();
    group.bench_function("evaluate_with_leg_forces + cutting wrench", |b| {
        b.iter(|| model.evaluate_with_leg_forces(black_box(&state), &[cut]))
    });
    group.bench_function(
        "generic virtual work (evaluate over for_each_body_motion)",
        |b| b.iter(|| virtual_work(&model, black_box(&state), &[])),
    );
    group.finish();
}

/// The chain Orthoglide (`examples/mechanisms/orthoglide_dynamics.toml`) against
/// `OrthoglideDynamics` at the same state (issue 15: within 3x per sample).
fn chain_orthoglide(c: &mut Criterion) {
    let hand = OrthoglideDynamics::orthoglide_3axis().unwrap();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/mechanisms/orthoglide_dynamics.toml"
    );
    let model = ChainModel::from_toml_file(std::path::Path::new(path)).unwrap();
    let chain = ChainDynamics::new(ChainMechanism::new(model).unwrap(), Gravity::down_z()).unwrap();
    let traj = TrajectoryII::new(hand.mechanism().workspace().centre(), 0.05, 0.0, 1.0).unwrap();
    let tip = traj.tool_state_at(0.37 * traj.duration()).unwrap().tip;
    let state =
        MotionState::from_operational(hand.mechanism(), tip.x, tip.xdot, tip.xddot, WorkingMode(0))
            .unwrap();
    let mut group = c.benchmark_group("chain_orthoglide");
    group.bench_function("OrthoglideDynamics::evaluate (baseline)", |b| {
        b.iter(|| hand.evaluate(black_box(&state), &[]))
    });
    group.bench_function("OrthoglideDynamics generic virtual work", |b| {
        b.iter(|| virtual_work(&hand, black_box(&state), &[]))
    });
    group.bench_function("ChainDynamics::evaluate", |b| {
        b.iter(|| chain.evaluate(black_box(&state), &[]))
    });
    group.bench_function("ChainDynamics generic virtual work", |b| {
        b.iter(|| virtual_work(&chain, black_box(&state), &[]))
    });
    let mechanism = chain.mechanism();
    group.bench_function(
        "ChainMechanism::motion (leg coordinates, rates, accelerations)",
        |b| {
            b.iter(|| {
                mechanism.motion(black_box(state.x()), state.q(), state.xdot(), state.xddot())
            })
        },
    );
    group.bench_function("ChainMechanism::leg_coordinates (passive solve)", |b| {
        b.iter(|| mechanism.leg_coordinates(black_box(state.x()), state.q()))
    });
    group.bench_function("ChainMechanism::jacobians", |b| {
        b.iter(|| mechanism.jacobians(black_box(state.x()), state.q()))
    });
    group.finish();
}

fn wrist(c: &mut Criterion) {
    let model = WristDynamics::orthoglide().unwrap();
    let traj = TrajectoryII::new(Vector3::zeros(), 0.15, 45f64.to_radians(), 1.0).unwrap();
    let s = traj.tool_state_at(0.37 * traj.duration()).unwrap();
    let m = SphericalWrist::orthoglide_mounting();
    let d = DirectionMotion {
        v: m * s.direction,
        v_dot: m * s.direction_rate,
        v_ddot: m * s.direction_acceleration,
    };
    let state = model.state(&d, WorkingMode(0)).unwrap();
    let mut group = c.benchmark_group("wrist");
    group.bench_function("motion (baseline)", |b| {
        b.iter(|| model.motion(black_box(&state)))
    });
    group.bench_function("evaluate (virtual work)", |b| {
        b.iter(|| model.evaluate(black_box(&state), &[]))
    });
    group.bench_function(
        "evaluate_direction (inverse kinematics + virtual work)",
        |b| b.iter(|| model.evaluate_direction(black_box(&d), WorkingMode(0), &[])),
    );
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = orthoglide, chain_orthoglide, wrist
}
criterion_main!(benches);
