//! The chain dynamics of the reference descriptions with bodies against the hand-written
//! models (issue 15 item 4): `prr3_dynamics.toml` against `Prr3Dynamics` (design I of Table
//! 2.4) at random states, `orthoglide_dynamics.toml` against `OrthoglideDynamics` (Table 4.3)
//! along the thesis trajectories Traj-I and Traj-II (fig. 3.33), to 1e-9 relative.

mod common;

use std::path::PathBuf;

use common::{orthoglide_states, orthoglide_trajectories};

use nalgebra::Vector3;
use pkm_dynamics::{
    BodyKinematics, ChainBody, ChainDynamics, DynamicsError, DynamicsSample, ExternalWrench,
    Gravity, InverseDynamics, MotionState, OrthoglideDynamics, Prr3Dynamics, Prr3Masses,
};
use pkm_kinematics::chain::{ChainMechanism, ChainModel, MechanismDescription};
use pkm_kinematics::validation::property_cases;
use pkm_kinematics::{Prr3, Vector, WorkingMode};
use proptest::prelude::*;

fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../examples/mechanisms/{name}.toml"))
}

fn chain<const N: usize>(name: &str, gravity: Gravity) -> ChainDynamics<N> {
    let model = ChainModel::from_toml_file(&path(name)).unwrap();
    ChainDynamics::new(ChainMechanism::new(model).unwrap(), gravity).unwrap()
}

fn vertical() -> Gravity {
    Gravity::new(Vector3::new(0.0, -9.81, 0.0)).unwrap()
}

/// Design I of Table 2.4 with 0.34 kg sliders, in a vertical plane.
fn prr3_hand() -> Prr3Dynamics {
    let robot = Prr3::new(1.412, 0.319, 0.620).unwrap();
    let masses = Prr3Masses::new(0.026, 0.023, 7850.0, 0.34).unwrap();
    Prr3Dynamics::new(robot, masses)
        .unwrap()
        .with_gravity(vertical())
}

/// Largest relative deviation of the actuator forces, energies and shaking force of `a`
/// from `b`, each relative to the largest magnitude of its kind in `b`.
fn deviation<const N: usize>(a: &DynamicsSample<N>, b: &DynamicsSample<N>) -> f64 {
    let rel = |d: f64, scale: f64| d / scale.max(1e-12);
    let force_scale = b.actuator_forces.amax();
    let energy_scale = b.kinetic_energy.abs().max(b.potential_energy.abs());
    [
        rel((a.actuator_forces - b.actuator_forces).amax(), force_scale),
        rel((a.kinetic_energy - b.kinetic_energy).abs(), energy_scale),
        rel(
            (a.potential_energy - b.potential_energy).abs(),
            energy_scale,
        ),
        rel(
            (a.shaking_force - b.shaking_force).amax(),
            b.shaking_force.amax(),
        ),
    ]
    .into_iter()
    .fold(0.0, f64::max)
}

#[test]
fn prr3_bodies_have_the_masses_of_the_hand_model() {
    let chain = chain::<3>("prr3_dynamics", vertical());
    let hand = prr3_hand();
    // 3 sliders, 3 bars, the platform
    assert_eq!(chain.bodies().len(), 7);
    assert!((chain.moving_mass() - hand.moving_mass()).abs() < 1e-12 * hand.moving_mass());
    assert_eq!(chain.body_list()[6], ChainBody::Platform);
    assert_eq!(
        chain.body_index(ChainBody::Link { leg: 1, joint: 1 }),
        Some(3)
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(property_cases(64)))]

    #[test]
    fn prr3_chain_equals_prr3_dynamics(
        px in -0.15..-0.05f64, py in -0.05..0.05f64, phi in 0.95..1.05f64,
        v in prop::array::uniform3(-1.0..1.0f64), a in prop::array::uniform3(-5.0..5.0f64),
    ) {
        let hand = prr3_hand();
        let chain = chain::<3>("prr3_dynamics", vertical());
        let x = Vector::<3>::new(px, py, phi);
        let state = MotionState::from_operational(
            hand.mechanism(), x, Vector::<3>::from(v), Vector::<3>::from(a), WorkingMode(0),
        ).unwrap();
        let expected = hand.evaluate(&state, &[]).unwrap();
        let got = chain.evaluate(&state, &[]).unwrap();
        prop_assert!(deviation(&got, &expected) < 1e-9, "{got:?}\n{expected:?}");
        // a force at a point of the platform, addressed by the chain's body index (both
        // platform frames are at P, turned by phi)
        let platform = chain.body_index(ChainBody::Platform).unwrap();
        let wrench = |body| {
            ExternalWrench::new(body, Vector3::new(0.1, 0.05, 0.0), Vector3::new(a[0], -v[1], 0.0) * 50.0, Vector3::new(0.0, 0.0, 3.0 * v[2])).unwrap()
        };
        let expected = hand.evaluate(&state, &[wrench(6)]).unwrap();
        let got = chain.evaluate(&state, &[wrench(platform)]).unwrap();
        prop_assert!(deviation(&got, &expected) < 1e-9, "{got:?}\n{expected:?}");
        prop_assert!((got.external_power - expected.external_power).abs() <= 1e-9 * expected.external_power.abs().max(1e-9));
        let (mc, mh) = (chain.joint_mass_matrix(&state).unwrap(), hand.joint_mass_matrix(&state).unwrap());
        prop_assert!((mc - mh).amax() < 1e-9 * mh.amax());
    }
}

#[test]
fn orthoglide_chain_equals_orthoglide_dynamics_along_the_thesis_trajectories() {
    let hand = OrthoglideDynamics::orthoglide_3axis().unwrap();
    let chain = chain::<3>("orthoglide_dynamics", Gravity::down_z());
    // per leg: actuator and foot, small side, two long sides, far small side; the platform
    assert_eq!(chain.bodies().len(), 3 * 5 + 1);
    let total: f64 = hand.bodies().iter().map(|b| b.mass()).sum();
    assert!((chain.moving_mass() - total).abs() < 1e-12 * total);
    let mut worst = 0.0f64;
    // the 3-axis' trajectories of tests/orthoglide.rs: R = 0.05 m about the workspace centre
    let states = orthoglide_trajectories(&hand, 0.05)
        .iter()
        .flat_map(|traj| orthoglide_states(&hand, traj.as_ref(), 40))
        .collect::<Vec<_>>();
    for state in states {
        let expected = hand.evaluate(&state, &[]).unwrap();
        let got = chain.evaluate(&state, &[]).unwrap();
        worst = worst.max(deviation(&got, &expected));
    }
    println!("chain Orthoglide vs OrthoglideDynamics: worst relative deviation {worst:.1e}");
    assert!(worst < 1e-9, "worst relative deviation {worst:e}");
}

#[test]
fn a_description_without_bodies_is_refused_naming_it() {
    let model = ChainModel::from_toml_file(&path("prr3")).unwrap();
    let err =
        ChainDynamics::<3>::new(ChainMechanism::new(model).unwrap(), Gravity::zero()).unwrap_err();
    assert!(matches!(&err, DynamicsError::NoInertia { mechanism } if mechanism == "3-PRR"));
    assert!(err.to_string().contains("link"));
}

#[test]
fn a_non_physical_link_is_refused_naming_its_leg_and_joint() {
    let text = std::fs::read_to_string(path("prr3_dynamics"))
        .unwrap()
        .replace(
            r#"link = { mass = "m_s" }"#,
            // principal moments 1, 1, 3: not a mass distribution
            r#"link = { mass = "m_s", inertia = [1, 1, 3, 0, 0, 0] }"#,
        );
    let model = ChainModel::new(MechanismDescription::from_toml_str(&text).unwrap()).unwrap();
    let err =
        ChainDynamics::<3>::new(ChainMechanism::new(model).unwrap(), Gravity::zero()).unwrap_err();
    match err {
        DynamicsError::InvalidBody { body, source } => {
            assert_eq!(body, ChainBody::Link { leg: 0, joint: 0 });
            assert!(matches!(*source, DynamicsError::TriangleInequality { .. }));
        }
        other => panic!("unexpected {other}"),
    }
}

#[test]
fn a_non_physical_platform_link_is_refused_naming_its_leg() {
    let text = std::fs::read_to_string(path("prr3_dynamics"))
        .unwrap()
        .replace(
            "platform_link = { beams",
            // principal moments 1, 1, 3: not a mass distribution
            "platform_link = { mass = 1, inertia = [1, 1, 3, 0, 0, 0], beams",
        );
    let model = ChainModel::new(MechanismDescription::from_toml_str(&text).unwrap()).unwrap();
    let err =
        ChainDynamics::<3>::new(ChainMechanism::new(model).unwrap(), Gravity::zero()).unwrap_err();
    assert!(
        err.to_string().starts_with("platform_link of leg 0: "),
        "{err}"
    );
    match err {
        DynamicsError::InvalidBody { body, source } => {
            assert_eq!(body, ChainBody::PlatformLink { leg: 0 });
            assert!(matches!(*source, DynamicsError::TriangleInequality { .. }));
        }
        other => panic!("unexpected {other}"),
    }
}

#[test]
fn chain_dynamics_is_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<ChainDynamics<3>>();
}

#[test]
fn singular_postures_give_the_singularity_errors() {
    // p = (0, 0, L), rho = 0: the link of leg X is along its y axis (the hand model's serial
    // singularity cos q3 = 0) and B_00 = u_0 . e_0 = 0
    let hand = OrthoglideDynamics::orthoglide_3axis().unwrap();
    let chain = chain::<3>("orthoglide_dynamics", Gravity::down_z());
    let zero = Vector::<3>::zeros();
    let state =
        MotionState::new(Vector3::new(0.0, 0.0, 0.31), zero, zero, zero, zero, zero).unwrap();
    let singular = |r: Result<DynamicsSample<3>, DynamicsError>| {
        matches!(
            r,
            Err(DynamicsError::Kinematics(
                pkm_kinematics::KinematicsError::Singular {
                    kind: pkm_kinematics::Singularity::Serial,
                    ..
                }
            ))
        )
    };
    assert!(singular(hand.evaluate(&state, &[])));
    assert!(singular(chain.evaluate(&state, &[])));
}
