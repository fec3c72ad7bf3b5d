//! The Orthoglide 3-axis: power balance along Traj-I and II for both presets (Tables 3.11 and
//! 4.3) with the cutting forces of sec. 4.3.2, shaking forces (4.24-4.27), statics, time
//! derivatives, frame invariance.

mod common;

use common::{
    Rotated, mass_matrix_errors, orthoglide_states as states,
    orthoglide_trajectories as trajectories, power_balance_error, statics_error,
    time_derivative_errors,
};
use nalgebra::{Rotation3, Unit, Vector3};
use pkm_dynamics::inverse::virtual_work;
use pkm_dynamics::load::cutting_wrench;
use pkm_dynamics::mechanisms::orthoglide::{LEG_ELEMENTS, PLATFORM};
use pkm_dynamics::{
    BodyKinematics, CuttingForces, DynamicsSample, ExternalWrench, InverseDynamics, MotionState,
    OrthoglideDynamics,
};
use pkm_kinematics::trajectory::{ToolTrajectory, TrajectoryI, TrajectoryII};
use pkm_kinematics::{Vector, WorkingMode};

fn presets() -> [(OrthoglideDynamics, f64); 2] {
    // (model, trajectory radius): R = 0.2 m as in fig. 3.33 for the 5-axis arm, 0.05 m for
    // the smaller 3-axis (its cubic workspace has a 0.2 m edge)
    [
        (OrthoglideDynamics::orthoglide_5axis().unwrap(), 0.2),
        (OrthoglideDynamics::orthoglide_3axis().unwrap(), 0.05),
    ]
}

/// Traj-I of fig. 3.33 at 45 deg about the workspace centre.
fn traj_i_45(model: &OrthoglideDynamics, radius: f64) -> TrajectoryI {
    TrajectoryI::new(
        model.mechanism().workspace().centre(),
        radius,
        45f64.to_radians(),
        1.0,
    )
    .unwrap()
}

#[test]
fn power_balance_along_trajectories_with_cutting_forces() {
    for (model, radius) in presets() {
        for traj in trajectories(&model, radius) {
            for s in states(&model, traj.as_ref(), 100) {
                // the feed of sec. 4.3.2 is horizontal: at the top of Traj-I, use X_b
                let feed = if s.xdot().xy().norm() > 1e-6 {
                    *s.xdot()
                } else {
                    Vector3::x()
                };
                let cut = model
                    .cutting_wrench(&feed, &CuttingForces::SEC_4_3_2)
                    .unwrap();
                let err = power_balance_error(&model, &s, &[cut]);
                assert!(err < 1e-9, "power balance error {err:e}");
                let (eq, ex) = mass_matrix_errors(&model, &s);
                assert!(eq < 1e-10 && ex < 1e-8, "mass matrices {eq:e} {ex:e}");
            }
        }
    }
}

#[test]
fn energy_rate_and_shaking_force_are_time_derivatives() {
    for (model, radius) in presets() {
        let traj =
            TrajectoryII::new(model.mechanism().workspace().centre(), radius, 0.0, 1.0).unwrap();
        let path = |t: f64| {
            let s = traj.tool_state_at(t).unwrap();
            (s.tip.x, s.tip.xdot, s.tip.xddot)
        };
        for k in 1..20 {
            let t = traj.duration() * k as f64 / 20.0;
            let (e, f) = time_derivative_errors(&model, &path, WorkingMode(0), t, 1e-5);
            assert!(e < 1e-6, "dE/dt error {e:e} at t = {t}");
            assert!(f < 1e-6, "d(momentum)/dt error {f:e} at t = {t}");
        }
    }
}

#[test]
fn statics_equal_the_potential_gradient() {
    for (model, radius) in presets() {
        for s in states(
            &model,
            &TrajectoryII::new(model.mechanism().workspace().centre(), radius, 0.0, 1.0).unwrap(),
            5,
        ) {
            let err = statics_error(&model, &s, 1e-6);
            assert!(err < 1e-6, "statics error {err:e}");
        }
    }
}

#[test]
fn leg_shaking_forces_follow_eq_4_25_to_4_27() {
    for (model, radius) in presets() {
        let traj = traj_i_45(&model, radius);
        for s in states(&model, &traj, 20) {
            let legs = model.leg_shaking_forces(&s).unwrap();
            let (total, magnitudes) = model.thesis_shaking_forces(&s).unwrap();
            let whole = model.shaking_force(&s).unwrap();
            // (4.25) counts m_p in each leg: sum of legs = (4.24) + 2 m_p pddot
            let expected = whole + s.xddot() * (2.0 * model.masses().platform);
            assert!((total - expected).norm() <= 1e-12 * expected.norm().max(1.0));
            for (f, m) in legs.iter().zip(magnitudes) {
                assert!((f.norm() - m).abs() <= 1e-12 * m.max(1.0));
            }
        }
    }
}

#[test]
fn rotating_mechanism_and_gravity_leaves_forces_unchanged() {
    let (model, radius) = presets().into_iter().next().unwrap();
    let traj = TrajectoryII::new(model.mechanism().workspace().centre(), radius, 0.0, 1.0).unwrap();
    let rotation =
        Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(0.3, -0.5, 1.0)), 1.1);
    let rotated = Rotated {
        inner: &model,
        rotation,
    };
    for s in states(&model, &traj, 10) {
        let a = model.actuator_forces(&s, &[]).unwrap();
        let b = rotated.actuator_forces(&s, &[]).unwrap();
        assert!((a - b).norm() <= 1e-10 * a.norm());
    }
}

#[test]
fn cutting_force_direction() {
    let model = OrthoglideDynamics::orthoglide_3axis().unwrap();
    let w = model
        .cutting_wrench(&Vector3::new(2.0, 0.0, 0.5), &CuttingForces::SEC_4_3_2)
        .unwrap();
    assert_eq!(w.body(), PLATFORM);
    assert!((w.force() - Vector3::new(-10.0, 215.0, 25.0)).norm() < 1e-12);
    assert!(
        model
            .cutting_wrench(&Vector3::z(), &CuttingForces::SEC_4_3_2)
            .is_err()
    );
    // the feed component resists the motion: negative power at constant speed
    let x = model.mechanism().workspace().centre();
    let s = MotionState::from_operational(
        model.mechanism(),
        x,
        Vector3::new(0.66, 0.0, 0.0),
        Vector::<3>::zeros(),
        WorkingMode(0),
    )
    .unwrap();
    let w = model
        .cutting_wrench(s.xdot(), &CuttingForces::SEC_4_3_2)
        .unwrap();
    let sample = model.evaluate(&s, &[w]).unwrap();
    assert!((sample.external_power + 10.0 * 0.66).abs() < 1e-12);
}

#[test]
fn element_motions_agree_with_the_kinematics_crate() {
    // our analytic Annex B path against pkm_kinematics::Orthoglide::leg_kinematics
    use pkm_kinematics::mechanisms::LegElement;
    for (model, radius) in presets() {
        let traj = traj_i_45(&model, radius);
        for s in states(&model, &traj, 15) {
            let legs = model.legs(&s).unwrap();
            let motions = model.body_motions(&s).unwrap();
            for (i, leg) in legs.iter().enumerate() {
                for (j, element) in LEG_ELEMENTS.iter().enumerate() {
                    let (a, b) = (&motions[7 * i + j], leg.element(*element));
                    for (what, x, y) in [
                        ("position", a.origin, b.position),
                        ("velocity", a.linear_velocity, b.velocity),
                        ("acceleration", a.linear_acceleration, b.acceleration),
                        ("omega", a.angular_velocity, b.angular_velocity),
                        ("alpha", a.angular_acceleration, b.angular_acceleration),
                    ] {
                        let err = (x - y).norm() / (1.0 + y.norm());
                        assert!(err <= 1e-7, "leg {i} {element:?} {what}: {err:e}");
                    }
                }
            }
            assert!(
                (motions[PLATFORM].origin - legs[0].element(LegElement::EndEffector).position)
                    .norm()
                    < 1e-9
            );
        }
    }
}

#[test]
fn leg_kinematics_from_the_state_equal_those_from_the_pose() {
    let (model, radius) = presets().into_iter().nth(1).unwrap();
    let traj = TrajectoryII::new(model.mechanism().workspace().centre(), radius, 0.3, 1.0).unwrap();
    for s in states(&model, &traj, 7) {
        let from_state = model.legs(&s).unwrap();
        let from_pose = model
            .mechanism()
            .leg_kinematics(s.x(), s.xdot(), s.xddot(), WorkingMode(0))
            .unwrap();
        for (a, b) in from_state.iter().zip(&from_pose) {
            for (ea, eb) in a.elements.iter().zip(&b.elements) {
                let close =
                    |x: Vector3<f64>, y: Vector3<f64>| (x - y).norm() <= 1e-12 * (1.0 + y.norm());
                assert!(close(ea.position, eb.position) && close(ea.velocity, eb.velocity));
                assert!(close(ea.acceleration, eb.acceleration));
                assert!(close(ea.angular_acceleration, eb.angular_acceleration));
            }
        }
    }
}

/// Every field of two samples, relative to the largest term of its kind.
fn assert_same_sample(a: &DynamicsSample<3>, b: &DynamicsSample<3>, tol: f64) {
    let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= tol * scale.max(1e-9);
    let scale = b.actuator_forces.amax();
    for (x, y) in a.actuator_forces.iter().zip(b.actuator_forces.iter()) {
        assert!(close(*x, *y, scale), "actuator force {x} vs {y}");
    }
    let energy = b.kinetic_energy.abs() + b.potential_energy.abs();
    assert!(close(a.kinetic_energy, b.kinetic_energy, energy));
    assert!(close(a.potential_energy, b.potential_energy, energy));
    let power = b.energy_rate.abs() + b.external_power.abs();
    assert!(close(a.energy_rate, b.energy_rate, power));
    assert!(close(a.external_power, b.external_power, power));
    assert!((a.shaking_force - b.shaking_force).norm() <= tol * b.shaking_force.norm().max(1e-9));
    assert!(
        (a.linear_momentum - b.linear_momentum).norm() <= tol * b.linear_momentum.norm().max(1e-9)
    );
}

#[test]
fn fused_evaluation_agrees_with_the_generic_virtual_work() {
    for (model, radius) in presets() {
        let traj = traj_i_45(&model, radius);
        let v = Vector3::new(3.0, -1.0, 2.0);
        // a wrench on each kind of body: platform (cutting), a long side, a small side
        let bar = ExternalWrench::new(3, Vector3::new(0.05, 0.01, 0.0), v, v * 0.1).unwrap();
        let side = ExternalWrench::new(7 + 5, Vector3::new(0.0, 0.02, 0.01), -v, v).unwrap();
        for s in states(&model, &traj, 20) {
            let cut = model
                .cutting_wrench(&Vector3::new(1.0, 0.5, 0.2), &CuttingForces::SEC_4_3_2)
                .unwrap();
            for wrenches in [vec![], vec![cut], vec![cut, bar, side]] {
                let fused = model.evaluate_with_leg_forces(&s, &wrenches).unwrap();
                let generic = virtual_work(&model, &s, &wrenches).unwrap();
                assert_same_sample(&fused.dynamics, &generic, 1e-10);
                assert_eq!(model.evaluate(&s, &wrenches).unwrap(), fused.dynamics);
            }
            // (4.25) from the body motions: sum of m_j cddot_j over the leg, plus m_p pddot
            let fused = model.leg_shaking_forces(&s).unwrap();
            let mut legs = [s.xddot() * model.masses().platform; 3];
            for (index, motion) in model.body_motions(&s).unwrap().iter().enumerate() {
                if index < PLATFORM {
                    legs[index / LEG_ELEMENTS.len()] +=
                        motion.linear_acceleration * model.bodies()[index].mass();
                }
            }
            for (a, b) in fused.iter().zip(&legs) {
                assert!((a - b).norm() <= 1e-10 * b.norm().max(1e-9));
            }
        }
    }
}

#[test]
fn cutting_wrench_about_any_tool_axis() {
    let model = OrthoglideDynamics::orthoglide_3axis().unwrap();
    let feed = Vector3::new(0.3, -0.2, 0.7);
    let forces = CuttingForces::SEC_4_3_2;
    // the Z_b wrapper is the general function with the tool axis Z_b
    let z = model.cutting_wrench(&feed, &forces).unwrap();
    let general = cutting_wrench(
        PLATFORM,
        Vector3::zeros(),
        &(Vector3::z() * 3.0),
        &feed,
        &forces,
    )
    .unwrap();
    assert_eq!(z, general);
    // tool axis X_b: feed across it along (0, -0.2, 0.7), radial along X_b x t
    let w = cutting_wrench(PLATFORM, Vector3::zeros(), &Vector3::x(), &feed, &forces).unwrap();
    let t = Vector3::new(0.0, -0.2, 0.7).normalize();
    let expected = -t * 10.0 + Vector3::x() * 25.0 + Vector3::x().cross(&t) * 215.0;
    assert!((w.force() - expected).norm() < 1e-12);
    // the feed force opposes the motion, the axial one is along the axis, the radial across both
    assert!(w.force().dot(&t) < 0.0 && (w.force().dot(&Vector3::x()) - 25.0).abs() < 1e-12);
    assert!(
        cutting_wrench(
            PLATFORM,
            Vector3::zeros(),
            &Vector3::zeros(),
            &feed,
            &forces
        )
        .is_err()
    );
    assert!(cutting_wrench(PLATFORM, Vector3::zeros(), &feed, &(feed * 2.0), &forces).is_err());
}
