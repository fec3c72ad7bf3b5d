//! The stiffness of the described 3-PRR and Orthoglide (`examples/mechanisms/*_stiffness.toml`)
//! equals the hand-written models `Prr3Stiffness` and `OrthoglideStiffness` (issue 15, item 4),
//! both as `cartesian_stiffness` (block inverse of 2.33) and as the generic VJM model
//! (null-space form), and descriptions without sections are refused naming the body; on every
//! shipped `*_stiffness.toml`, `cartesian_stiffness` (the structure compiled once) equals the
//! generic VJM model and the MSA of the same description.

use std::path::PathBuf;

use nalgebra::{Matrix6, Vector3};
use pkm_kinematics::chain::{ChainMechanism, ChainModel, MechanismDescription};
use pkm_kinematics::{Mechanism, Prr3, WorkingMode};
use pkm_stiffness::{
    ActuatorStiffness, ChainStiffness, OrthoglideStiffness, Prr3Stiffness, Prr3StiffnessSpec,
    StiffnessError, StiffnessModel,
};
use proptest::prelude::*;

fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../examples/mechanisms/{name}.toml"))
}

fn text(name: &str) -> String {
    std::fs::read_to_string(path(name)).unwrap()
}

/// The stiffness model of the description `text` (which must be a valid mechanism).
fn try_chain(text: &str) -> pkm_stiffness::Result<ChainStiffness<3>> {
    let model = ChainModel::new(MechanismDescription::from_toml_str(text).unwrap()).unwrap();
    ChainStiffness::new(ChainMechanism::new(model).unwrap())
}

fn chain(text: &str) -> ChainStiffness<3> {
    try_chain(text).unwrap()
}

fn relative(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

/// The 3-PRR with actuators of stiffness `k` (N/m) in both models.
fn prr3_with_actuators(k: f64) -> (ChainStiffness<3>, Prr3Stiffness) {
    let description = text("prr3_stiffness").replace(
        "actuated = true,",
        &format!("actuated = true, stiffness = {k:e},"),
    );
    let hand =
        Prr3Stiffness::thesis(Prr3::new(1.412, 0.319, 0.620).unwrap(), 0.026, 0.023).unwrap();
    let hand = Prr3Stiffness::new(Prr3StiffnessSpec {
        actuator: ActuatorStiffness::Spring { stiffness: k },
        ..*hand.spec()
    })
    .unwrap();
    (chain(&description), hand)
}

/// The chain's stiffness at `(x, q)`, as `cartesian_stiffness` and as the generic VJM model,
/// equals `expected` to 1e-9 relative.
fn assert_chain_is(
    chain: &ChainStiffness<3>,
    x: &Vector3<f64>,
    q: &Vector3<f64>,
    expected: &Matrix6<f64>,
    mode: u32,
) -> Result<(), TestCaseError> {
    let fast = chain.cartesian_stiffness(x, q).unwrap();
    let generic = chain
        .vjm_model(x, q)
        .unwrap()
        .cartesian_stiffness()
        .unwrap();
    for (what, k) in [("cartesian_stiffness", fast), ("generic VJM", generic)] {
        let error = relative(&k, expected);
        prop_assert!(error < 1e-9, "{what}, mode {mode}: {error}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(pkm_kinematics::validation::property_cases(12)))]

    /// Design I of Table 2.4 (`r_j = 26 mm`, `r_p = 23 mm`, steel, rigid actuators, as
    /// `Prr3Stiffness::thesis`), and the same with actuator springs, in every working mode.
    #[test]
    fn prr3_chain_stiffness_is_the_hand_model(
        px in -0.15..0.15f64, py in -0.15..0.15f64, phi in 0.8..1.2f64, k in 1e6..1e9f64,
    ) {
        let rigid = (
            chain(&text("prr3_stiffness")),
            Prr3Stiffness::thesis(Prr3::new(1.412, 0.319, 0.620).unwrap(), 0.026, 0.023).unwrap(),
        );
        let x = Vector3::new(px, py, phi);
        let mut tested = 0;
        for (chain, hand) in [rigid, prr3_with_actuators(k)] {
            for mode in 0..8 {
                let Ok(q) = hand.robot().inverse_kinematics(&x, WorkingMode(mode)) else {
                    continue;
                };
                assert_chain_is(&chain, &x, &q, &hand.stiffness(&x, &q).unwrap(), mode)?;
                tested += 1;
            }
        }
        prop_assert!(tested > 0);
    }

    /// The assumed Orthoglide 3-axis (`OrthoglideStiffnessSpec::assumed_3axis`) in its cubic
    /// workspace, in every working mode.
    #[test]
    fn orthoglide_chain_stiffness_is_the_hand_model(
        p in proptest::collection::vec(-1.0..1.0f64, 3),
    ) {
        let hand = OrthoglideStiffness::assumed_3axis().unwrap();
        let chain = chain(&text("orthoglide_stiffness"));
        let cube = hand.robot().workspace();
        let x = cube.centre() + Vector3::new(p[0], p[1], p[2]) * (0.5 * cube.edge());
        for mode in 0..8 {
            let q = hand.robot().inverse_kinematics(&x, WorkingMode(mode)).unwrap();
            assert_chain_is(&chain, &x, &q, &hand.stiffness(&x, &q).unwrap(), mode)?;
        }
    }
}

#[test]
fn chain_and_hand_kinematics_agree_for_the_stiffness_descriptions() {
    // the bodies and the shifted base of orthoglide_stiffness.toml leave the kinematics of
    // orthoglide.toml: the chain's IK is the hand model's
    let hand = OrthoglideStiffness::assumed_3axis().unwrap();
    let chain = chain(&text("orthoglide_stiffness"));
    let x = Vector3::new(0.02, -0.05, 0.03);
    for mode in 0..8 {
        let q = hand
            .robot()
            .inverse_kinematics(&x, WorkingMode(mode))
            .unwrap();
        let q_chain = chain
            .robot()
            .inverse_kinematics(&x, WorkingMode(mode))
            .unwrap();
        assert!((q - q_chain).norm() < 1e-9, "{q} vs {q_chain}");
    }
}

#[test]
fn a_link_without_section_is_refused_naming_leg_and_joint() {
    let description = text("prr3_stiffness");
    let start = description.find("      link = {").unwrap();
    let end = start + description[start..].find("] } },").unwrap() + "] } },".len();
    let stripped = format!(
        "{} }},{}",
        &description[..start].trim_end_matches(['\n', ' ']),
        &description[end..]
    );
    assert_eq!(
        try_chain(&stripped).unwrap_err(),
        StiffnessError::MissingSection {
            leg: 0,
            joint: Some(1),
            what: "link"
        }
    );
    // rigid = true is accepted in its place (the bar is then rigid)
    let rigid = stripped.replace(
        "to_next = { position = [\"L\", 0, 0] }, },",
        "to_next = { position = [\"L\", 0, 0] }, link = { rigid = true } },",
    );
    assert_ne!(rigid, stripped);
    assert!(try_chain(&rigid).is_ok());
}

#[test]
fn a_platform_link_without_section_is_refused() {
    let description = text("prr3_stiffness");
    let line = description
        .lines()
        .find(|l| l.starts_with("platform_link"))
        .unwrap();
    let stripped = description.replace(line, "");
    assert_eq!(
        try_chain(&stripped).unwrap_err(),
        StiffnessError::MissingSection {
            leg: 0,
            joint: None,
            what: "platform link"
        }
    );
}

/// A 6-UPS whose pistons end in a steel rod of 0.1 m (a beam) before the spherical joint, with
/// actuators of 1e7 N/m: its two legs of each pair at the angles `-+alpha` on the base and
/// `-+beta` on the platform.
fn ups6() -> String {
    let leg = |sign: &str| {
        format!(
            r#"
[[legs]]
base = {{ position = ["Rb*cos({sign}alpha)", "Rb*sin({sign}alpha)", 0] }}
platform = {{ position = ["rp*cos({sign}beta)", "rp*sin({sign}beta)", 0] }}
symmetry = {{ copies = 3, axis = [0, 0, 1], angle = "120deg" }}
joints = [
    {{ kind = "U", axis = [1, 0, 0], second_axis = [0, 1, 0] }},
    {{ kind = "P", axis = [0, 0, 1], actuated = true, stiffness = 1e7, limits = [0.4, 1.2], to_next = {{ position = [0, 0, 0.1] }},
      link = {{ beams = [{{ section = {{ shape = "circle", radius = 0.01 }}, material = "steel" }}] }} }},
    {{ kind = "S" }},
]"#
        )
    };
    format!(
        r#"
name = "6-UPS with rods"
parameters = {{ Rb = 0.5, rp = 0.3, alpha = 0.2, beta = 0.8 }}
operational = {{ space = "pose", characteristic_length = "rp", home = [0, 0, 0.8, 0, 0, 0], search_radius = "rp" }}
platform = {{ rigid = true }}
{}{}"#,
        leg("-"),
        leg("")
    )
}

#[test]
fn a_leg_ending_in_a_spherical_joint_transmits_one_force() {
    let model = ChainModel::new(MechanismDescription::from_toml_str(&ups6()).unwrap()).unwrap();
    let stiffness = ChainStiffness::new(ChainMechanism::<6>::new(model).unwrap()).unwrap();
    let x = pkm_kinematics::Vector::<6>::from_column_slice(&[0.02, -0.01, 0.85, 0.05, -0.03, 0.1]);
    let q = stiffness
        .robot()
        .inverse_kinematics(&x, WorkingMode(0))
        .unwrap();
    let vjm = stiffness.vjm_model(&x, &q).unwrap();
    for leg in vjm.legs() {
        // U (2) and S (3) leave one wrench: the force along the leg, so K_i has rank 1
        let eigen = leg.cartesian_stiffness().unwrap().symmetric_eigenvalues();
        let largest = eigen.amax();
        let significant = eigen.iter().filter(|v| v.abs() > 1e-9 * largest).count();
        assert_eq!(significant, 1, "{eigen}");
    }
    // and the six legs hold the platform: the VJM equals the MSA
    let k = stiffness.cartesian_stiffness(&x, &q).unwrap();
    let (frame, platform) = stiffness.msa_structure(&x, &q).unwrap();
    let k_msa = frame.condensed_stiffness(platform).unwrap();
    assert!(relative(&k, &k_msa) < 1e-9, "{}", relative(&k, &k_msa));
    assert!(k.cholesky().is_some());
}

/// Every `*_stiffness.toml` shipped in `examples/mechanisms/` (all of them 3-dof).
fn shipped_stiffness_descriptions() -> Vec<(String, String)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/mechanisms");
    let mut shipped: Vec<(String, String)> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|entry| {
            let path = entry.unwrap().path();
            let name = path.file_stem()?.to_str()?.to_owned();
            name.ends_with("_stiffness")
                .then(|| (name, std::fs::read_to_string(&path).unwrap()))
        })
        .collect();
    shipped.sort();
    shipped
}

#[test]
fn the_compiled_stiffness_is_the_vjm_model_and_the_msa_of_every_shipped_description() {
    // the structure compiled in `new` and evaluated in `cartesian_stiffness` against the
    // generic VJM model (null-space form of 2.33) and the condensed MSA of the same
    // description at the same configurations: neither shares the block inverse
    let shipped = shipped_stiffness_descriptions();
    assert!(shipped.len() >= 3, "{shipped:?}");
    for (name, text) in &shipped {
        let stiffness = chain(text);
        let configurations =
            pkm_stiffness::validation::sample_configurations(stiffness.robot(), 6, 0.15, 11);
        assert!(
            configurations.len() >= 4,
            "{name}: {}",
            configurations.len()
        );
        for (index, (x, q)) in configurations.iter().enumerate() {
            let (frame, platform) = stiffness.msa_structure(x, q).unwrap();
            let msa = frame.condensed_stiffness(platform).unwrap();
            // `mode` in the message is the configuration's index here
            #[allow(
                clippy::cast_possible_truncation,
                reason = "a handful of configurations"
            )]
            assert_chain_is(&stiffness, x, q, &msa, index as u32)
                .unwrap_or_else(|e| panic!("{name} at {x}, against the MSA: {e}"));
        }
    }
}

#[test]
fn the_chain_stiffness_is_send_and_sync() {
    // it holds the compiled legs beside the mechanism: a design sweep shares one model
    fn check<T: Send + Sync>() {}
    check::<ChainStiffness<3>>();
    check::<ChainStiffness<6>>();
}
