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
        &OrthoglideMasses::TABLE_3_11
    );
    let bad = with(value.clone(), &["masses", "bar"], json!(-1.8));
    assert!(serde_json::from_value::<OrthoglideDynamics>(bad).is_err());
    let bad = with(value, &["robot", "link_length"], json!(-0.7765));
    assert!(serde_json::from_value::<OrthoglideDynamics>(bad).is_err());
}
