//! The bodies of a description (links, parallelogram bars, platform links, stiffnesses): what
//! the model evaluates, and the errors that name the field at fault.
#![cfg(feature = "serde")]

use pkm_kinematics::KinematicsError;
use pkm_kinematics::chain::{ChainModel, MaterialProperties, MechanismDescription, Section};

/// The 3-PRR of `examples/mechanisms/prr3.toml` with the joint fields `extra` on its first R
/// joint and `leg_extra` on its leg.
fn prr3(extra: &str, leg_extra: &str) -> Result<ChainModel, KinematicsError> {
    let text = format!(
        r#"
        name = "3-PRR"
        parameters = {{ R = 1.412, r = 0.319, L = 0.620, r_j = 0.026 }}
        operational = {{ space = "planar", characteristic_length = "sqrt(2)*r", home = [0, 0, 1.0] }}
        [[legs]]
        base = {{ position = ["R*cos(210deg)", "R*sin(210deg)", 0] }}
        platform = {{ position = ["r*cos(180deg)", "r*sin(180deg)", 0] }}
        symmetry = {{ copies = 3, axis = [0, 0, 1], angle = "120deg" }}
        {leg_extra}
        joints = [
            {{ kind = "P", axis = [1, 0, 0], actuated = true, stiffness = 2e7, link = {{ mass = 0.34 }} }},
            {{ kind = "R", axis = [0, 0, 1], to_next = {{ position = ["L", 0, 0] }} {extra} }},
            {{ kind = "R", axis = [0, 0, 1] }},
        ]
        "#
    );
    ChainModel::new(MechanismDescription::from_toml_str(&text)?)
}

fn field_of(error: KinematicsError) -> (Option<usize>, String) {
    match error {
        KinematicsError::InvalidDescription { joint, field, .. } => (joint, field),
        other => panic!("not a description error: {other}"),
    }
}

#[test]
fn links_are_evaluated_in_si_units_with_default_beam_ends() {
    let model = prr3(
        r#", link = { beams = [{ section = { shape = "circle", radius = "r_j" }, material = "steel" }] }"#,
        r#"platform_link = { beams = [{ section = { shape = "tube", outer_radius = 0.03, inner_radius = 0.02 }, material = { youngs_modulus = 7e10, poisson_ratio = 0.25, density = 2000 } }] }"#,
    )
    .unwrap();
    for leg in model.legs() {
        assert_eq!(leg.joint_count(), 3);
        assert_eq!(leg.coordinates_of_joint(1), 1..2);
        assert_eq!(leg.joint_stiffness(0), Some(2e7));
        assert_eq!(leg.joint_stiffness(1), None);
        assert_eq!(leg.link(0).unwrap().mass, 0.34);
        assert!(leg.link(2).is_none());
        let bar = leg.link(1).unwrap().beams[0];
        // the default end is the next joint's origin, L along x
        assert!((bar.to - nalgebra::Vector3::new(0.620, 0.0, 0.0)).norm() < 1e-15);
        assert_eq!(bar.section, Section::SolidCircle { radius: 0.026 });
        assert_eq!(bar.material, MaterialProperties::STEEL);
        assert!(bar.section_y.dot(&(bar.to - bar.from)).abs() < 1e-15);
        // the platform link's beam ends at the platform origin: length r
        let link = leg.platform_link().unwrap().beams[0];
        assert!((link.length() - 0.319).abs() < 1e-12);
        assert!((link.material.shear_modulus - 7e10 / 2.5).abs() < 1e-3);
    }
}

/// Bodies that a model refuses, each with the field it names (below the body's own field).
const BAD_BODIES: [(&str, &str); 6] = [
    ("{ mass = -1 }", "mass"),
    (
        r#"{ beams = [{ section = { shape = "circle", radius = 0.01 }, material = "cheese" }] }"#,
        "beams[0].material",
    ),
    (
        r#"{ beams = [{ to = [0, 0, 0], section = { shape = "circle", radius = 0.01 }, material = "steel" }] }"#,
        "beams[0].to",
    ),
    (
        r#"{ beams = [{ section = { shape = "circle", radius = -0.01 }, material = "steel" }] }"#,
        "beams[0].section.radius",
    ),
    (
        r#"{ beams = [{ section = { shape = "tube", outer_radius = 0.01, inner_radius = 0.02 }, material = "steel" }] }"#,
        "beams[0].section.inner_radius",
    ),
    (r#"{ inertia = [1, 1, 1, "1/0", 0, 0] }"#, "inertia"),
];

#[test]
fn bad_bodies_are_refused_naming_the_field() {
    let links =
        BAD_BODIES.map(|(body, field)| (format!(", link = {body}"), format!("link.{field}")));
    let others = [(", stiffness = 0", "stiffness"), (", width = 0.1", "width")]
        .map(|(extra, field)| (extra.to_string(), field.to_string()));
    for (extra, field) in links.into_iter().chain(others) {
        let error = prr3(&extra, "").expect_err(&extra);
        assert_eq!(field_of(error), (Some(1), field), "{extra}");
    }
}

/// The 3-PRR of [`prr3`] with its third leg written on its own (the first two are symmetric
/// copies), carrying the leg fields `third_extra`.
fn prr3_third_leg(third_extra: &str) -> Result<ChainModel, KinematicsError> {
    let joints = r#"joints = [
            { kind = "P", axis = [1, 0, 0], actuated = true },
            { kind = "R", axis = [0, 0, 1], to_next = { position = ["L", 0, 0] } },
            { kind = "R", axis = [0, 0, 1] },
        ]"#;
    let text = format!(
        r#"
        name = "3-PRR"
        parameters = {{ R = 1.412, r = 0.319, L = 0.620 }}
        operational = {{ space = "planar", characteristic_length = "sqrt(2)*r", home = [0, 0, 1.0] }}
        [[legs]]
        base = {{ position = ["R*cos(210deg)", "R*sin(210deg)", 0] }}
        platform = {{ position = ["r*cos(180deg)", "r*sin(180deg)", 0] }}
        symmetry = {{ copies = 2, axis = [0, 0, 1], angle = "120deg" }}
        {joints}
        [[legs]]
        base = {{ position = ["R*cos(450deg)", "R*sin(450deg)", 0], rotation = {{ axis = [0, 0, 1], angle = "240deg" }} }}
        platform = {{ position = ["r*cos(420deg)", "r*sin(420deg)", 0], rotation = {{ axis = [0, 0, 1], angle = "240deg" }} }}
        {third_extra}
        {joints}
        "#
    );
    ChainModel::new(MechanismDescription::from_toml_str(&text)?)
}

#[test]
fn a_bad_platform_link_is_refused_naming_its_leg_and_the_field() {
    // the description is valid without the bad platform link
    prr3_third_leg("").unwrap();
    for (body, field) in BAD_BODIES {
        let (extra, field) = (
            format!("platform_link = {body}"),
            format!("platform_link.{field}"),
        );
        let error = prr3_third_leg(&extra).expect_err(&extra);
        let message = error.to_string();
        match error {
            KinematicsError::InvalidDescription {
                leg,
                joint,
                field: f,
                ..
            } => assert_eq!(
                (leg, joint, f.as_str()),
                (Some(2), None, field.as_str()),
                "{extra}"
            ),
            other => panic!("not a description error: {other}"),
        }
        assert!(
            message.contains("(leg 2)") && message.contains(&field),
            "{message}"
        );
    }
}
