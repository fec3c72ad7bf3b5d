//! Physical parameters outside their documented domains are refused where they enter,
//! with their own names (issue 19).

use nalgebra::{Matrix3, Vector3};
use pkm_dynamics::{
    DynamicsError, ExternalWrench, Gravity, OrthoglideDynamics, OrthoglideMasses, Prr3Masses,
    RigidBody,
};
use pkm_kinematics::Orthoglide;

fn name<T: std::fmt::Debug>(r: Result<T, DynamicsError>) -> &'static str {
    match r {
        Err(DynamicsError::Parameter(p)) => p.name,
        other => panic!("{other:?}"),
    }
}

#[test]
fn masses_inertias_gravity_and_loads_outside_their_domains_are_refused() {
    let zero = Vector3::zeros();
    assert_eq!(name(RigidBody::point_mass(f64::MAX, zero)), "mass");
    assert_eq!(
        name(RigidBody::new(1.0, zero, Matrix3::identity() * 1e300)),
        "inertia"
    );
    // the largest mass and inertia of the domains are accepted
    assert!(RigidBody::new(1e6, zero, Matrix3::identity() * 1e6).is_ok());
    assert_eq!(
        name(Gravity::new(Vector3::new(0.0, 0.0, -1e300))),
        "gravity"
    );
    assert_eq!(
        name(ExternalWrench::force_at(
            0,
            zero,
            Vector3::new(1e300, 0.0, 0.0)
        )),
        "force"
    );
    assert_eq!(
        name(ExternalWrench::new(
            0,
            zero,
            zero,
            Vector3::new(0.0, -2e9, 0.0)
        )),
        "moment"
    );
    assert_eq!(name(Prr3Masses::new(0.026, 0.023, 7850.0, 1e308)), "m_s");
    assert_eq!(name(Prr3Masses::new(0.026, 0.023, 1e300, 0.34)), "d");
    assert_eq!(name(Prr3Masses::new(1e300, 0.023, 7850.0, 0.34)), "r_j");
    let masses = OrthoglideMasses {
        platform: 1e308,
        ..OrthoglideMasses::ORTHOGLIDE_5AXIS
    };
    let robot = Orthoglide::orthoglide_5axis().unwrap();
    assert_eq!(name(OrthoglideDynamics::new(robot, masses)), "m_p");
}

#[cfg(feature = "serde")]
#[test]
fn a_wrist_model_deserializes_through_its_constructor() {
    use pkm_dynamics::WristDynamics;
    let model = WristDynamics::orthoglide().unwrap();
    let json = serde_json::to_value(model).unwrap();
    assert_eq!(
        serde_json::from_value::<WristDynamics>(json.clone()).unwrap(),
        model
    );
    // the bodies are not stored: they follow from the parameters
    assert!(json.get("bodies").is_none());
    // a hand-edited link of negative mass was used as is (a negative kinetic energy)
    let mut bad = json.clone();
    bad["params"]["terminal"]["mass"] = serde_json::json!(-1.0);
    let e = serde_json::from_value::<WristDynamics>(bad).unwrap_err();
    assert!(e.to_string().contains("mass"), "{e}");
    let mut typo = json;
    typo["gravty"] = serde_json::json!([0.0, 0.0, 0.0]);
    assert!(serde_json::from_value::<WristDynamics>(typo).is_err());
}
