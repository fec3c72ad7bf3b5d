//! Deserializing a model validates its parameters as its constructor does (feature `serde`).
#![cfg(feature = "serde")]

use pkm_dynamics::{OrthoglideDynamics, OrthoglideMasses};
use pkm_kinematics::Orthoglide;
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::{Value, json};

/// The serialized form of `value`, after checking that it deserializes back to `value`.
fn round_trip<T: Serialize + DeserializeOwned + PartialEq + std::fmt::Debug>(value: &T) -> Value {
    let serialized = serde_json::to_value(value).unwrap();
    let back: T = serde_json::from_value(serialized.clone()).unwrap();
    assert_eq!(&back, value);
    serialized
}

/// `value` with the field at `path` replaced by `new`.
fn with(mut value: Value, path: &[&str], new: Value) -> Value {
    let mut field = &mut value;
    for key in path {
        field = &mut field[*key];
    }
    assert!(!field.is_null(), "no field {path:?}");
    *field = new;
    value
}

#[test]
fn orthoglide_round_trips_and_rejects_invalid_parameters() {
    let robot = Orthoglide::orthoglide_3axis().unwrap();
    let value = round_trip(&robot);
    for (path, bad) in [
        (&["link_length"][..], json!(-0.31)),
        (&["link_length"][..], json!(0.0)),
        (&["leg", "foot_length"][..], json!(-0.1)),
        (&["leg", "parallelogram_width"][..], json!(-0.08)),
        (&["limits", "min"][..], json!([0.5, 0.0, 0.0])),
    ] {
        let result = serde_json::from_value::<Orthoglide>(with(value.clone(), path, bad.clone()));
        assert!(result.is_err(), "{path:?} = {bad} accepted");
    }
}

#[test]
fn orthoglide_dynamics_round_trips_and_rejects_invalid_masses() {
    let model = OrthoglideDynamics::orthoglide_5axis().unwrap();
    let value = round_trip(&model);
    assert_eq!(
        serde_json::from_value::<OrthoglideDynamics>(value.clone())
            .unwrap()
            .masses(),
        &OrthoglideMasses::ORTHOGLIDE_5AXIS
    );
    let bad = with(value.clone(), &["masses", "bar"], json!(-1.8));
    assert!(serde_json::from_value::<OrthoglideDynamics>(bad).is_err());
    let bad = with(value, &["robot", "link_length"], json!(-0.7765));
    assert!(serde_json::from_value::<OrthoglideDynamics>(bad).is_err());
}

#[test]
fn a_rigid_body_with_a_negative_mass_does_not_deserialize() {
    let body = pkm_dynamics::RigidBody::point_mass(2.0, nalgebra::Vector3::zeros()).unwrap();
    let value = round_trip(&body);
    let bad = with(value.clone(), &["mass"], json!(-2.0));
    assert!(serde_json::from_value::<pkm_dynamics::RigidBody>(bad).is_err());
    let mut unknown = value;
    unknown["mas"] = json!(1.0);
    assert!(serde_json::from_value::<pkm_dynamics::RigidBody>(unknown).is_err());
}

#[test]
fn prr3_dynamics_rebuilds_its_bodies_from_its_masses() {
    use pkm_dynamics::{Prr3Dynamics, Prr3Masses};
    let robot = pkm_kinematics::Prr3::new(1.412, 0.319, 0.620).unwrap();
    let model =
        Prr3Dynamics::new(robot, Prr3Masses::new(0.026, 0.023, 7850.0, 0.34).unwrap()).unwrap();
    let value = round_trip(&model);
    // the bodies are not stored: a negative mass cannot be smuggled into one
    assert!(value.get("bodies").is_none());
    let bad = with(value.clone(), &["masses", "slider_mass"], json!(-0.34));
    assert!(serde_json::from_value::<Prr3Dynamics>(bad).is_err());
    let mut with_bodies = value;
    with_bodies["bodies"] = json!([]);
    assert!(serde_json::from_value::<Prr3Dynamics>(with_bodies).is_err());
}

#[test]
fn gravity_and_wrenches_deserialize_through_their_constructors() {
    use nalgebra::Vector3;
    use pkm_dynamics::{ExternalWrench, Gravity};
    let g = Gravity::down_z();
    assert_eq!(
        round_trip(&g),
        json!([0.0, 0.0, -pkm_dynamics::THESIS_GRAVITY])
    );
    assert!(serde_json::from_value::<Gravity>(json!([0.0, 0.0, 1e300])).is_err());
    let w = ExternalWrench::force_at(1, Vector3::x(), Vector3::new(1.0, 2.0, 3.0)).unwrap();
    let value = round_trip(&w);
    let bad = with(value.clone(), &["force"], json!([1e300, 0.0, 0.0]));
    assert!(serde_json::from_value::<ExternalWrench>(bad).is_err());
    let mut unknown = value;
    unknown["forse"] = json!([0.0, 0.0, 0.0]);
    assert!(serde_json::from_value::<ExternalWrench>(unknown).is_err());
}
