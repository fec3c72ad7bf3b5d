//! Hostile input (issue 19): serialized VJM models go through their checked constructors.
#![cfg(feature = "serde")]

use nalgebra::{Isometry3, Vector3};
use pkm_stiffness::{JointAxis, Leg, LegElement, VjmModel};
use serde_json::json;

/// A leg: a link of 0.5 m along x, then a revolute spring of 1e4 N m/rad about z.
fn leg() -> Leg {
    Leg::new(vec![
        LegElement::Fixed(Isometry3::translation(0.5, 0.0, 0.0)),
        LegElement::Spring1 {
            joint: JointAxis::revolute(Vector3::z_axis()),
            stiffness: 1e4,
        },
    ])
    .unwrap()
}

#[test]
fn a_leg_deserializes_through_its_constructor() {
    let leg = leg();
    let json = serde_json::to_value(&leg).unwrap();
    assert_eq!(serde_json::from_value::<Leg>(json.clone()).unwrap(), leg);
    // a negative spring stiffness was used as is
    let mut bad = json.clone();
    bad["elements"][1]["Spring1"]["stiffness"] = json!(-1e4);
    let e = serde_json::from_value::<Leg>(bad).unwrap_err();
    assert!(e.to_string().contains("spring stiffness"), "{e}");
    let mut typo = json;
    typo["element"] = json!([]);
    assert!(serde_json::from_value::<Leg>(typo).is_err());
}

#[test]
fn a_vjm_model_deserializes_through_its_constructor() {
    let model = VjmModel::new(vec![leg(), leg()]).unwrap();
    let json = serde_json::to_value(&model).unwrap();
    assert_eq!(
        serde_json::from_value::<VjmModel>(json.clone()).unwrap(),
        model
    );
    // no legs: refused by the constructor
    let e = serde_json::from_value::<VjmModel>(json!({ "legs": [] })).unwrap_err();
    assert!(e.to_string().contains("number of legs"), "{e}");
    // a second leg ending elsewhere: the legs must meet at the platform
    let mut apart = json;
    apart["legs"][1]["elements"][0]["Fixed"]["translation"] = json!([0.7, 0.0, 0.0]);
    let e = serde_json::from_value::<VjmModel>(apart).unwrap_err();
    assert!(e.to_string().contains("leg 1"), "{e}");
}

#[test]
fn a_cross_section_keeps_its_serialized_form_and_deserializes_through_its_constructor() {
    use pkm_stiffness::{CrossSection, SectionShape};
    // the form written before `SectionShape` became the descriptions' section type
    let written = json!({ "Tube": { "outer_radius": 0.03, "inner_radius": 0.02 } });
    let section = serde_json::from_value::<CrossSection>(written.clone()).unwrap();
    assert_eq!(
        section.shape(),
        SectionShape::Tube {
            outer_radius: 0.03,
            inner_radius: 0.02
        }
    );
    assert_eq!(serde_json::to_value(section).unwrap(), written);
    let circle = json!({ "SolidCircle": { "radius": 0.026 } });
    let section = serde_json::from_value::<CrossSection>(circle.clone()).unwrap();
    assert_eq!(serde_json::to_value(section).unwrap(), circle);
    // an inner radius above the outer one: refused by the constructor, naming it
    let bad = json!({ "Tube": { "outer_radius": 0.02, "inner_radius": 0.03 } });
    let e = serde_json::from_value::<CrossSection>(bad).unwrap_err();
    assert!(e.to_string().contains("inner_radius"), "{e}");
    // an unknown field
    let typo = json!({ "SolidCircle": { "radius": 0.026, "radiu": 0.01 } });
    assert!(serde_json::from_value::<CrossSection>(typo).is_err());
}
